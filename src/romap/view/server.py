"""The viewer's HTTP server: standard library, 127.0.0.1 only, a fixed table of routes.

Routes (nothing else exists; a request path is only ever compared with this table, never
joined to a folder, so ``/../``, ``%2e%2e`` and other traversal forms reach no file):

* ``GET /`` the page (the session's token written into it);
* ``GET /static/viewer.js``, ``/static/viewer.css`` the page's script and style (package data);
* ``GET /api/map`` the map document (:func:`romap.view.payload.map_payload`);
* ``POST /api/save`` ``{"base": FINGERPRINT, "labels": {id: "W"|"D"|"O"|null}}``.

A save must carry the session token in ``X-Romap-Token`` (another web site open in the same
browser cannot post to the viewer), a JSON content type and a ``Content-Length`` of at most
:func:`max_body` bytes. The ``Host`` header must name the loopback address (DNS rebinding).
Every refusal is a JSON ``{"error": ...}`` with a 4xx status, and one line in the log.
"""

from __future__ import annotations

import json
import secrets
import sys
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from typing import Any, ClassVar, TextIO

from romap.errors import RomapError
from romap.view.payload import map_payload
from romap.view.session import MapSession, SaveRefusedError

HOST = "127.0.0.1"
_STATIC = {"/static/viewer.js": ("viewer.js", "text/javascript; charset=utf-8"),
           "/static/viewer.css": ("viewer.css", "text/css; charset=utf-8")}


def static_text(name: str) -> str:
    """A file of the page shipped in ``romap/view/static``."""
    return (resources.files("romap.view") / "static" / name).read_text(encoding="utf-8")


def max_body(n_segments: int) -> int:
    """Largest accepted save body: room for every id with a label, plus slack (bytes)."""
    return 4096 + 256 * n_segments


class ViewerServer(ThreadingHTTPServer):
    """A threading HTTP server bound to 127.0.0.1 that serves one :class:`MapSession`."""

    daemon_threads = True

    def __init__(self, session: MapSession, port: int = 0, log: TextIO | None = None) -> None:
        super().__init__((HOST, port), ViewerHandler)
        self.session = session
        self.token = secrets.token_urlsafe(24)
        self.log = log if log is not None else sys.stderr

    @property
    def url(self) -> str:
        """The page's address."""
        return f"http://{HOST}:{self.server_address[1]}/"


class ViewerHandler(BaseHTTPRequestHandler):
    """Routes of the viewer (see the module docstring)."""

    server: ViewerServer
    server_version = "romap-view"
    sys_version = ""
    _GET_ROUTES: ClassVar[tuple[str, ...]] = ("/", "/index.html", "/api/map", *_STATIC)

    def log_message(self, format: str, *args: Any) -> None:
        print(f"romap view: {self.address_string()} {format % args}", file=self.server.log,
              flush=True)

    # ----- routing ----------------------------------------------------------------------
    def do_GET(self) -> None:
        if not self._host_ok():
            return
        path = self.path.split("?", 1)[0]
        if path == "/favicon.ico":
            self._send(HTTPStatus.NO_CONTENT, b"", "image/x-icon")
        elif path not in self._GET_ROUTES:
            self._error(HTTPStatus.NOT_FOUND, f"no such page {path[:80]!r}")
        elif path in ("/", "/index.html"):
            page = static_text("index.html").replace("__ROMAP_TOKEN__", self.server.token)
            self._send(HTTPStatus.OK, page.encode(), "text/html; charset=utf-8")
        elif path == "/api/map":
            s = self.server.session
            doc = map_payload(s.seg_map, s.predicted, s.suggestions, name=s.path.name,
                              fingerprint=s.fingerprint)
            self._json(HTTPStatus.OK, doc)
        else:
            name, kind = _STATIC[path]
            self._send(HTTPStatus.OK, static_text(name).encode(), kind)

    def do_POST(self) -> None:
        if not self._host_ok():
            return
        if self.path != "/api/save":
            self._error(HTTPStatus.NOT_FOUND, f"no such page {self.path[:80]!r}")
            return
        body = self._read_body()
        if body is None:
            return
        try:
            doc = json.loads(body)
        except (UnicodeDecodeError, json.JSONDecodeError) as err:
            self._error(HTTPStatus.BAD_REQUEST, f"save body is not valid JSON: {err}")
            return
        if not isinstance(doc, dict) or set(doc) != {"base", "labels"}:
            self._error(HTTPStatus.BAD_REQUEST,
                        "save body must be an object with exactly \"base\" and \"labels\"")
            return
        try:
            result = self.server.session.save(doc["labels"], doc["base"])
        except SaveRefusedError as err:
            self._error(HTTPStatus(err.status), str(err))
            return
        except RomapError as err:
            self._error(HTTPStatus.INTERNAL_SERVER_ERROR, f"save failed: {err}")
            return
        self.log_message("saved %s: %d segment(s) changed", self.server.session.path,
                         result["changed"])
        self._json(HTTPStatus.OK, result)

    def do_PUT(self) -> None:
        self._error(HTTPStatus.METHOD_NOT_ALLOWED, "only GET and POST /api/save are served")

    do_DELETE = do_PATCH = do_PUT  # noqa: N815 - http.server handler names

    # ----- checks -----------------------------------------------------------------------
    def _host_ok(self) -> bool:
        port = self.server.server_address[1]
        host = self.headers.get("Host", "")
        if host not in (f"{HOST}:{port}", f"localhost:{port}"):
            self._error(HTTPStatus.FORBIDDEN, f"Host {host[:60]!r} is not this viewer")
            return False
        return True

    def _read_body(self) -> bytes | None:
        """The save request's body after the token, type and size checks; None if refused."""
        if not secrets.compare_digest(self.headers.get("X-Romap-Token", ""),
                                      self.server.token):
            self._error(HTTPStatus.FORBIDDEN, "missing or wrong X-Romap-Token: reload the page")
            return None
        if not self.headers.get("Content-Type", "").startswith("application/json"):
            self._error(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "save body must be application/json")
            return None
        raw = self.headers.get("Content-Length")
        if raw is None or not raw.isdigit():
            self._error(HTTPStatus.LENGTH_REQUIRED, "save needs a Content-Length")
            return None
        limit = max_body(len(self.server.session.seg_map))
        if int(raw) > limit:
            self._error(HTTPStatus.REQUEST_ENTITY_TOO_LARGE,
                        f"save body of {raw} bytes is over the limit of {limit}")
            return None
        return self.rfile.read(int(raw))

    # ----- replies ----------------------------------------------------------------------
    def _error(self, status: HTTPStatus, message: str) -> None:
        print(f"romap view: error: {status.value} {message}", file=self.server.log, flush=True)
        self.close_connection = True
        self._json(status, {"error": message})

    def _json(self, status: HTTPStatus, doc: dict[str, Any]) -> None:
        self._send(status, json.dumps(doc).encode(), "application/json")

    def _send(self, status: HTTPStatus, body: bytes, kind: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy",
                         "default-src 'self'; style-src 'self'; script-src 'self'")
        self.end_headers()
        self.wfile.write(body)
