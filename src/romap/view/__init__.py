"""``romap view``: a local web page to look at a labelled map and correct its true labels.

:func:`open_session` reads the map and prepares predictions and suggestions;
:class:`ViewerServer` serves it on 127.0.0.1 (see :mod:`romap.view.server` for the routes and
the checks every request passes).
"""

from romap.view.server import HOST, ViewerServer
from romap.view.session import MapSession, SaveRefusedError, backup_path
from romap.view.start import open_session

__all__ = ["HOST", "MapSession", "SaveRefusedError", "ViewerServer", "backup_path", "open_session"]
