"""Running extremes of a run's rows: the summary's peaks over every step when the record keeps fewer.

A decimated record (``simulation.record_rate_hz``, or a record thinned to its memory budget) keeps
every n-th step, so a peak between two kept rows would be lost. The run loop therefore updates, every
step, over the whole row (raw state, brake demands, gear and procedure channels)

    lo_i ← min(lo_i, row_i),   hi_i ← max(hi_i, row_i)       (NaN ignored)

in one compiled call (:func:`update`), and keeps a copy at the stop. :class:`RunSeries` carries them
beside the time series, in SI, for every channel that is one recorded column times a positive factor;
the summary's peaks (:func:`series_max`, :func:`series_min`, :func:`series_abs_max`) read them. Peaks
of channels computed from several columns after the run (the contact patches' positions, the total
brake power) come from the kept rows.
"""
from __future__ import annotations

import numpy as np

from gear_plugin.jit import jit_enabled


class RunSeries(dict):
    """A run's time series, name → array (SI), and :attr:`extremes`, name → (min, max) over every step
    of the run (or up to its stop), for the channels whose peaks the kept rows may miss; empty when
    every step is kept (the arrays are then the whole truth)."""

    def __init__(self, *args, extremes: dict[str, tuple[float, float]] | None = None, **kwargs):
        super().__init__(*args, **kwargs)
        self.extremes = extremes or {}


def _extreme(series, name: str, which: int) -> float | None:
    ext = getattr(series, "extremes", {}).get(name)
    return None if ext is None else ext[which]


def series_max(series, name: str) -> float:
    """The largest value of channel ``name`` over every step (NaN if the channel holds a NaN)."""
    kept, ext = float(np.max(series[name])), _extreme(series, name, 1)
    return kept if ext is None or not np.isfinite(kept) else max(kept, ext)


def series_min(series, name: str) -> float:
    """The smallest value of channel ``name`` over every step (NaN if the channel holds a NaN)."""
    kept, ext = float(np.min(series[name])), _extreme(series, name, 0)
    return kept if ext is None or not np.isfinite(kept) else min(kept, ext)


def series_nanmax(series, name: str) -> float | None:
    """The largest finite value of channel ``name`` over every step; None if it has none."""
    values = series[name]
    if not np.any(np.isfinite(values)):
        return None
    kept, ext = float(np.nanmax(values)), _extreme(series, name, 1)
    return kept if ext is None else max(kept, ext)


def series_abs_max(series, name: str) -> float:
    """max |x| of channel ``name`` over every step."""
    return max(abs(series_max(series, name)), abs(series_min(series, name)))


def _update_python(row: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    """lo = min(lo, row), hi = max(hi, row) elementwise, NaN ignored (the interpreted path)."""
    np.fmin(lo, row, out=lo)
    np.fmax(hi, row, out=hi)


def _update_loop(row, lo, hi):
    """The same, one pass (compiled): a NaN compares false and changes nothing."""
    for i in range(row.size):
        v = row[i]
        if v < lo[i]:
            lo[i] = v
        if v > hi[i]:
            hi[i] = v


def _compiled():
    try:
        from numba import njit
    except ImportError:  # pragma: no cover
        return _update_python
    return njit(cache=True, _nrt=False)(_update_loop)


update = _compiled() if jit_enabled() else _update_python


def new_extremes(width: int) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) before the first step: +inf and −inf."""
    return np.full(width, np.inf), np.full(width, -np.inf)


def si_extremes(lo: np.ndarray, hi: np.ndarray, columns: dict[str, tuple[int, float]]) -> dict[str, tuple[float, float]]:
    """name → (min, max) in SI of each channel given as (column, factor > 0): the raw extremes times the
    factor; a column that never held a number gives (NaN, NaN)."""
    out = {}
    for name, (col, factor) in columns.items():
        a, b = float(lo[col]), float(hi[col])
        out[name] = (a * factor, b * factor) if a <= b else (np.nan, np.nan)
    return out
