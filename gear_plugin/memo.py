"""Bounded memo tables: a value made once per key and kept among the most recent few.

A study repeats the same inputs run after run (the same strut, the same tables), so start-up work
keyed by them is done once; a study that varies them makes a new key per run, and the table keeps
only the ``most`` newest, so memory stays bounded.
"""
from __future__ import annotations

from typing import Callable, Hashable, TypeVar

T = TypeVar("T")


def remembered(table: dict, key: Hashable, make: Callable[[], T], most: int) -> T:
    """``table[key]``, made by ``make()`` when absent; beyond ``most`` entries the oldest made is dropped."""
    if key in table:
        return table[key]
    if len(table) >= most:
        del table[next(iter(table))]
    table[key] = value = make()
    return value
