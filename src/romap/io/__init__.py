"""Readers and writers of segment maps and robot logs."""
