"""Locate the data folders (aircraft/, systems/, scenarios/) however the package is installed.

A wheel carries them in ``gear_plugin/_data/``; an editable install or a source checkout has them
at the repository root, one level above the package.
"""
from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    """Return the folder ``name`` (``aircraft``, ``systems`` or ``scenarios``)."""
    for candidate in (_PACKAGE / "_data" / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"gear_plugin data folder '{name}' not found next to {_PACKAGE}")
