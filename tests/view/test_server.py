"""The viewer's server on loopback: pages, saves, and every refusal of item 6 of issue 12."""

from __future__ import annotations

import http.client
import json
import threading
from pathlib import Path

import pytest

from romap.errors import InputError
from romap.io import read_map
from romap.labels import Label
from romap.view import backup_path
from romap.view.server import max_body
from tests.view.conftest import Running


def request(run: Running, method: str, path: str, body: bytes | None = None,
            headers: dict[str, str] | None = None) -> tuple[int, bytes]:
    """One raw HTTP request (path sent exactly as given)."""
    conn = http.client.HTTPConnection("127.0.0.1", run.port, timeout=10)
    try:
        conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        sent = {"Host": f"127.0.0.1:{run.port}", **(headers or {})}
        if body is not None and "Content-Length" not in sent:
            sent["Content-Length"] = str(len(body))
        for key, value in sent.items():
            conn.putheader(key, value)
        conn.endheaders()
        if body is not None:
            conn.send(body)
        reply = conn.getresponse()
        return reply.status, reply.read()
    finally:
        conn.close()


def save(run: Running, labels: object, base: str | None = None,
         token: str | None = None) -> tuple[int, dict]:
    doc = {"base": run.server.session.fingerprint if base is None else base, "labels": labels}
    status, body = request(run, "POST", "/api/save", json.dumps(doc).encode(), {
        "Content-Type": "application/json",
        "X-Romap-Token": run.server.token if token is None else token})
    return status, json.loads(body)


def folder(run: Running) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(run.path.parent.iterdir())}


def test_page_and_map(viewer: Running) -> None:
    status, page = request(viewer, "GET", "/")
    assert status == 200 and viewer.server.token.encode() in page
    status, js = request(viewer, "GET", "/static/viewer.js")
    assert status == 200 and b"/api/save" in js
    status, body = request(viewer, "GET", "/api/map")
    doc = json.loads(body)
    assert status == 200 and doc["name"] == "mine.json"
    assert len(doc["segments"]) == len(read_map(viewer.path))
    assert doc["outlines"] and doc["outlines"][0]["kind"] == "hallway"
    assert sorted(doc["suggestions"]) == sorted(s["id"] for s in doc["segments"])


def test_save_writes_map_and_backup(viewer: Running) -> None:
    before = viewer.path.read_bytes()
    status, reply = save(viewer, {"0": "D", "1": "W", "2": "O"})
    assert status == 200 and reply["changed"] == 3 and reply["labelled"] == 3
    saved = read_map(viewer.path)
    assert list(saved.true_labels[:3]) == [Label.DOOR, Label.WALL, Label.OTHER]
    assert backup_path(viewer.path).read_bytes() == before
    assert sorted(folder(viewer)) == ["mine.json", "mine.json.bak", "secret.txt"]
    status, reply = save(viewer, {"0": None})
    assert status == 200 and read_map(viewer.path).true_labels[0] == -1
    summary = viewer.server.session.log.summary(viewer.path)
    assert "2 save(s)" in summary and "3 segment(s) changed" in summary and "1 cleared" in summary


@pytest.mark.parametrize("path", [
    "/../secret.txt", "/static/../../secret.txt", "/static/%2e%2e/%2e%2e/secret.txt",
    "/%2e%2e%2fsecret.txt", "/static/..%2f..%2fsecret.txt", "/static/viewer.js/../../secret.txt",
    "//secret.txt", "/static/..%5c..%5csecret.txt", "/secret.txt", "/mine.json",
    "/static/index.html%00.js", "/api/map/../../secret.txt",
])
def test_traversal_reaches_no_file(viewer: Running, path: str) -> None:
    status, body = request(viewer, "GET", path)
    assert status == 404 and b"do not serve me" not in body
    assert "error" in json.loads(body)
    assert "romap view: error: 404" in viewer.log.getvalue()


def test_foreign_host_and_methods(viewer: Running) -> None:
    status, _ = request(viewer, "GET", "/api/map", headers={"Host": "evil.example:80"})
    assert status == 403
    status, _ = request(viewer, "PUT", "/api/save", b"{}")
    assert status == 405
    status, _ = request(viewer, "POST", "/api/elsewhere", b"{}")
    assert status == 404


def test_bad_saves_write_nothing(viewer: Running) -> None:
    untouched = folder(viewer)
    token = {"Content-Type": "application/json", "X-Romap-Token": viewer.server.token}
    cases = [
        (save(viewer, {"0": "D"}, token="wrong"), 403, "X-Romap-Token"),
        (save(viewer, {"0": "X"}), 400, "not one of W, D, O"),
        (save(viewer, {"0": 5}), 400, "not one of W, D, O"),
        (save(viewer, {"0": "wall"}), 400, "not one of W, D, O"),
        (save(viewer, {"no-such-id": "W"}), 400, "unknown segment id"),
        (save(viewer, ["0", "D"]), 400, "must be an object"),
        (save(viewer, {"0": "D"}, base="stale"), 409, "changed on disk"),
    ]
    for (status, reply), want, text in cases:
        assert status == want and text in reply["error"], (status, reply)
    status, body = request(viewer, "POST", "/api/save", b"{not json", token)
    assert status == 400 and "not valid JSON" in json.loads(body)["error"]
    status, body = request(viewer, "POST", "/api/save", b"\xff\xfe", token)
    assert status == 400
    status, body = request(viewer, "POST", "/api/save", b'{"labels": {}}', token)
    assert status == 400 and "exactly" in json.loads(body)["error"]
    status, body = request(viewer, "POST", "/api/save", b"{}",
                           {"Content-Type": "text/plain", "X-Romap-Token": viewer.server.token})
    assert status == 415
    huge = max_body(len(viewer.server.session.seg_map)) + 1
    status, body = request(viewer, "POST", "/api/save", b"",
                           {**token, "Content-Length": str(huge)})
    assert status == 413 and "over the limit" in json.loads(body)["error"]
    status, body = request(viewer, "POST", "/api/save", b"",
                           {**token, "Content-Length": "-1"})
    assert status == 411
    assert folder(viewer) == untouched
    assert viewer.log.getvalue().count("romap view: error:") >= 13


def test_map_changed_on_disk_is_refused(viewer: Running) -> None:
    edited = viewer.path.read_text().replace('"true_label": null', '"true_label": "W"', 1)
    viewer.path.write_text(edited)
    status, reply = save(viewer, {"0": "D"})
    assert status == 409 and "changed on disk" in reply["error"]
    assert viewer.path.read_text() == edited
    assert not backup_path(viewer.path).exists()


def test_two_saves_at_once(viewer: Running) -> None:
    untouched = folder(viewer)
    with viewer.server.session.save_lock:  # a save in progress
        status, reply = save(viewer, {"0": "D"})
    assert status == 409 and "another save is in progress" in reply["error"]
    assert folder(viewer) == untouched
    results: list[int] = []
    threads = [threading.Thread(target=lambda: results.append(save(viewer, {"0": "W"})[0]))
               for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # whatever the interleaving: one save wins, the rest are refused or see a changed base
    assert results.count(200) >= 1 and set(results) <= {200, 409}
    assert read_map(viewer.path).true_labels[0] == Label.WALL


def test_failed_write_keeps_the_map_whole(viewer: Running,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    import romap.view.session as session_module  # noqa: PLC0415

    real = session_module.atomic_write_bytes
    before = viewer.path.read_bytes()

    def failing(path: Path, data: bytes) -> None:
        if Path(path) == viewer.path:
            raise InputError(path, "cannot write: No space left on device")
        real(path, data)

    monkeypatch.setattr(session_module, "atomic_write_bytes", failing)
    status, reply = save(viewer, {"0": "D"})
    assert status == 500 and "No space left" in reply["error"]
    assert viewer.path.read_bytes() == before
    assert sorted(folder(viewer)) == ["mine.json", "mine.json.bak", "secret.txt"]
