"""CLI verbs, one module each; :mod:`romap.cli` registers every module found here."""
