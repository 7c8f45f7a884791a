"""Allow ``python -m romap``."""

from romap.cli import main

raise SystemExit(main())
