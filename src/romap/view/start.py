"""Opening a map for viewing: predictions from the file, or from a model when it has none."""

from __future__ import annotations

from pathlib import Path

from romap.active.suggest import rank_segments
from romap.errors import InputError
from romap.view.session import MapSession


def open_session(path: str | Path, model: str | None = None, *, seed: int = 0,
                 refresh: bool = False, progress: bool = False) -> MapSession:
    """A session on the JSON map ``path``.

    The page shows the labels and marginals stored in the file; when it has none (or with
    ``refresh``) the model (``model`` file, or the shipped default) labels the map in memory:
    predictions are shown, never written. Suggestions are :func:`rank_segments` of them;
    ``progress`` shows a bar (stderr) while the model labels the map.
    """
    if Path(path).suffix.lower() != ".json":
        raise InputError(path, "romap view edits romap JSON maps (.json); convert it first "
                         "with 'romap convert'")
    session = MapSession(path)
    seg_map = session.seg_map
    predicted = seg_map
    if refresh or seg_map.marginals is None:
        from romap.labeler import Labeler  # noqa: PLC0415 - only when the map needs labelling
        from romap.learning.defaults import default_model  # noqa: PLC0415
        from romap.pipeline import label_hallways  # noqa: PLC0415

        labeler = Labeler.load(model) if model is not None else default_model()
        labeler.seed = seed
        predicted = label_hallways(seg_map, labeler, progress=progress)
    session.predicted = predicted
    session.suggestions = [seg_map.ids[i] for i in rank_segments(predicted)]
    return session
