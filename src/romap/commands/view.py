"""``romap view MAP.json [--model M] [--port N] [--no-browser]``: look at a map, correct labels.

Serves a page on 127.0.0.1 (see :mod:`romap.view`), opens it in the browser unless
``--no-browser``, and runs until Ctrl-C; then prints what the saves changed.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
import webbrowser

from romap.commands._common import add_quiet, add_seed, add_verb
from romap.errors import RomapError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_verb(subparsers, "view", "look at a map in the browser and edit its true labels",
                      "Serve a local page (127.0.0.1 only) drawing MAP: segments coloured by "
                      "prediction with the true label beside, uncertainty, hallway outlines. "
                      "Select segments and press W, D, O (N clears) to set true labels; Save "
                      "writes MAP atomically and keeps the previous file as MAP.json.bak.")
    parser.add_argument("map", metavar="MAP.json", help="romap JSON map to view and edit")
    parser.add_argument("--model", "-m", default=None,
                        help="model labelling a map that has no marginals (shown, not saved); "
                        "None: the default model")
    parser.add_argument("--refresh", action="store_true",
                        help="label with the model even when the map holds marginals")
    parser.add_argument("--port", type=int, default=0,
                        help="port on 127.0.0.1; 0 picks a free one")
    parser.add_argument("--no-browser", action="store_true", help="do not open a browser")
    add_seed(parser)
    add_quiet(parser)
    parser.set_defaults(func=run)


def _ctrl_c_stops() -> None:
    """Make Ctrl-C (SIGINT) stop the server even when this process inherited it ignored or
    blocked (a parent that ignores SIGINT, e.g. a shell's background job, passes that on)."""
    if threading.current_thread() is not threading.main_thread():
        return
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def run(args: argparse.Namespace) -> int:
    from romap.view import ViewerServer, open_session  # noqa: PLC0415 - server only here

    if not 0 <= args.port <= 65535:
        msg = f"--port must be in 0..65535, got {args.port}"
        raise RomapError(msg)
    session = open_session(args.map, args.model, seed=args.seed, refresh=args.refresh,
                           progress=True)
    try:
        server = ViewerServer(session, args.port)
    except OSError as err:
        msg = f"cannot listen on 127.0.0.1:{args.port}: {err.strerror or err}"
        raise RomapError(msg) from err
    print(f"romap view: serving {args.map} at {server.url} (Ctrl-C stops)", file=sys.stderr,
          flush=True)
    if not args.no_browser:
        threading.Thread(target=webbrowser.open, args=(server.url,), daemon=True).start()
    _ctrl_c_stops()
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    if not args.quiet:
        print(f"romap view: stopped; {session.log.summary(session.path)}")
    return 0
