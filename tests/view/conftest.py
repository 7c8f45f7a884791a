"""A viewer serving a small synthetic map on a free loopback port, stopped after the test."""

from __future__ import annotations

import io
import threading
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from romap.io import write_map
from romap.view import ViewerServer, open_session
from tests.evaluation.synthetic import synthetic_hallway


@dataclass
class Running:
    """A started viewer: its server, map path and log."""

    server: ViewerServer
    path: Path
    log: io.StringIO

    @property
    def port(self) -> int:
        return self.server.server_address[1]


def labelled_map(path: Path) -> Path:
    """A map file with predictions (so no model is needed) and no true labels."""
    seg_map = synthetic_hallway(np.random.default_rng(5))
    truth = seg_map.true_labels.copy()
    seg_map.labels = truth
    rng = np.random.default_rng(6)
    marginals = rng.dirichlet(np.ones(3), size=len(seg_map))
    seg_map.marginals = marginals
    seg_map.true_labels[:] = -1
    write_map(seg_map, path)
    return path


@pytest.fixture
def viewer(tmp_path: Path) -> Iterator[Running]:
    path = labelled_map(tmp_path / "mine.json")
    (tmp_path / "secret.txt").write_text("do not serve me\n")
    log = io.StringIO()
    server = ViewerServer(open_session(path), 0, log=log)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield Running(server, path, log)
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)
