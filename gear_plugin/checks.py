"""Certification checks on a run's summary, each naming the rule it implements.

A check is ``{name, rule, value, limit, unit, passed}``; ``passed`` is None when the run gives no
value (for example no full stop within the time limit, which fails the accelerate-stop check).
"""
from __future__ import annotations

from typing import Callable

from gear_plugin import units
from gear_plugin.scenario import Scenario

MIN_MEAN_DECEL_MPS2 = 6.0 * units.FT  # 6 ft/s²: 25.735(f)(2) / TSO-C135 RTO minimum (data.md [M])


def _check(name: str, rule: str, value: float | None, limit: float, unit: str,
           ok: Callable[[float, float], bool]) -> dict:
    passed = False if value is None else bool(ok(value, limit))
    return {"name": name, "rule": rule, "value": value, "limit": limit, "unit": unit, "passed": passed}


def evaluate_checks(sc: Scenario, summary: dict) -> list[dict]:
    """The FAR checks of one run."""
    return [
        _check("accelerate_stop_distance", "FAR 25.109(a): accelerate-stop distance + 2 s at V1 ≤ runway length",
               summary["far_asd_m"], sc.runway.length_m, "m", lambda v, lim: v <= lim),
        _check("mean_deceleration", "FAR 25.735(f)(2) / TSO-C135: mean deceleration brake onset → stop ≥ 6 ft/s²",
               summary["mean_decel_mps2"], MIN_MEAN_DECEL_MPS2, "m/s^2", lambda v, lim: v >= lim),
        _check("lateral_excursion", "runway lateral excursion: max |cross-track| of any gear ≤ runway half-width",
               summary["max_abs_cross_track_any_gear_m"], sc.runway.width_m / 2.0, "m", lambda v, lim: v <= lim),
    ]
