"""Antiskid efficiency of a braked wheel: the braking coefficient it used against the most its tyre offers.

Peak braking coefficient of a tyre model (any ``tyre`` component, from its own kernels) at normal load
fz (N), ground speed v (m/s), straight running (vy = 0):

    μ_peak(fz, v) = max over the slip ratio λ ∈ [−1, 0] of −fx_ss(λ)/fz,   ω = (1 + λ)·v/R

fx_ss the steady-state longitudinal force: the tyre's states x (``derivative``) driven to rest at the
fixed inputs by Newton's method on dx/dt = 0 (finite-difference Jacobian; until the residual is below
1e-9 of the first one; the brush and LuGre state equations are affine in x, one step solves them),
then ``evaluate``. The maximum: a grid in λ (geometric towards λ = 0, where the peaks of aircraft
tyres lie, and linear to lock), refined by a golden-section search between the neighbours of the best
grid point. Both are written once, in templates/tyre_peak.py: compiled over the model's kernels for a
built-in tyre, interpreted over the object's methods for any other (a plug-in, an FMU).

Efficiency over the braking phase (samples with the wheel's brake demand > 0 and the ground speed above
its antiskid's cut-out) where the antiskid regulates (its current below the demanded current, i.e. the
tyre, not the brake torque, limits the braking; NASA TN D-8202 and FAR 25.109(c)(2) rate the antiskid
on friction-limited braking):

    η = mean μ_used / mean μ_peak,   μ_used = −fx/fz (the recorded ``mu``), μ_peak at the sample's fz and v

and the same ratio over the whole phase (``utilisation``, including brake-torque-limited braking).

μ_peak is evaluated on a grid of speeds across the phase at the wheel's mean load (to 3 significant
digits, so that wheels of similar load share it) and interpolated linearly in v (the peak of the built-in models is independent of fz: their forces scale with fz).
FAR 25.109(c)(2) credits 0.30 (on-off), 0.50 (quasi-modulating), 0.80 (fully modulating) unless a
higher value is demonstrated.
"""
from __future__ import annotations

import functools
from types import ModuleType
from typing import Any

import numpy as np

from gear_plugin.components import _station_interpreted
from gear_plugin.jit import jit_enabled
from gear_plugin.jit.codegen import compiled_module, interpreted_module
from gear_plugin.paths import package_path

N_SLIPS = 24         # grid points in λ (the golden-section search refines between the best one's neighbours)
N_SPEEDS = 8         # grid points in v across the braking phase
TEMPLATE = package_path("components", "templates", "tyre_peak.py")
_SLIP_GRID = -np.unique(np.concatenate([np.geomspace(1e-4, 0.3, N_SLIPS // 2), np.linspace(0.3, 1.0, N_SLIPS // 2)]))


@functools.cache
def _compiled(evaluate, rates) -> ModuleType:
    """templates/tyre_peak.py over a model's ``evaluate`` and ``rates`` kernels, compiled."""
    return compiled_module("gp_tyre_peak", TEMPLATE, {"tyre_evaluate": evaluate, "tyre_rates": rates},
                           ("steady_fx", "slip_mu", "peak_mu"))


@functools.cache
def _interpreted() -> ModuleType:
    """templates/tyre_peak.py over the tyre object's methods (``_station_interpreted``)."""
    return interpreted_module("gear_plugin.components.templates.tyre_peak", TEMPLATE,
                              {"tyre_evaluate": _station_interpreted.tyre_evaluate,
                               "tyre_rates": _station_interpreted.tyre_rates})


def _bound(tyre: Any) -> tuple[Any, ...]:
    """(module, p, n_states, x0, x1) for the template's functions on ``tyre``: its kernels compiled when it
    has them (and compilation is on), else its methods; x the start of the Newton iteration (its initial state)."""
    x = np.zeros(2)
    start = np.asarray(tyre.initial_state(), dtype=float)
    if start.size > 2:
        raise ValueError(f"tyre {type(tyre).__name__}: {start.size} states; μ_peak takes at most 2 (as the wheel station)")
    x[:start.size] = start
    kernels = getattr(type(tyre), "KERNELS", None)
    if jit_enabled() and isinstance(kernels, dict) and {"evaluate", "rates"} <= kernels.keys():
        return _compiled(kernels["evaluate"], kernels["rates"]), np.asarray(tyre.kernel_parameters(), dtype=float), \
            start.size, x[0], x[1]
    return _interpreted(), tyre, start.size, x[0], x[1]


def steady_fx(tyre, fz: float, vx: float, omega: float, radius: float) -> float:
    """Steady-state longitudinal force of ``tyre`` at fz N, vx m/s, ω rad/s, R m (vy = 0), N."""
    mod, p, n, x0, x1 = _bound(tyre)
    return float(mod.steady_fx(p, n, x0, x1, float(fz), float(vx), float(omega), float(radius)))


def peak_braking_mu(tyre, fz: float, v: float, radius: float) -> float:
    """μ_peak(fz, v) (module docstring): the largest steady braking coefficient over slip, -."""
    return _peak_mu(_bound(tyre), fz, v, radius)


def _peak_mu(bound: tuple[Any, ...], fz: float, v: float, radius: float) -> float:
    """:func:`peak_braking_mu` with the tyre's :func:`_bound` made once by the caller."""
    mod, p, n, x0, x1 = bound
    return float(mod.peak_mu(p, n, x0, x1, float(fz), float(v), float(radius), _SLIP_GRID))


def _tyre_key(tyre) -> tuple | None:
    """What identifies a built-in tyre's force law: its class and parameter values (None: unknown, an FMU)."""
    p = getattr(tyre, "p", None)
    return (type(tyre), tuple(sorted(p.items()))) if isinstance(p, dict) else None


def braking_efficiency(tyre, radius: float, mu_used: np.ndarray, fz: np.ndarray, speed: np.ndarray,
                       regulated: np.ndarray, peaks: dict | None = None) -> dict:
    """Over the braking-phase samples given: η (mean μ_used / mean μ_peak) over the ``regulated`` ones
    (the antiskid holding the current below the demand: friction-limited braking), the same ratio
    over all (``utilisation``: also where the brake torque, not the tyre, limits), the regulated
    fraction of the samples, and the means. ``peaks``: a dict shared by the calls of one run, so that
    wheels with the same tyre, load and speeds (twin wheels) compute μ_peak once."""
    if mu_used.size == 0:
        return {"efficiency": None, "utilisation": None, "regulated_fraction": 0.0}
    # the speed range out to 0.1 m/s, so that wheels braking over the same phase share their grid
    v_grid = np.linspace(np.floor(10.0 * np.min(speed)) / 10.0, np.ceil(10.0 * np.max(speed)) / 10.0, N_SPEEDS)
    # the mean load to 3 significant digits (±0.5 %): wheels of one gear, and of both sides of a symmetric
    # stop, share their μ_peak; the built-in models' μ_peak does not depend on the load at all
    load, key, known = float(f"{float(np.mean(fz)):.3g}"), _tyre_key(tyre), {} if peaks is None else peaks
    bound = None
    for v in v_grid:
        k = (key, load, float(v), radius)
        if key is None or k not in known:
            bound = _bound(tyre) if bound is None else bound
            known[k] = _peak_mu(bound, load, float(v), radius)
    mu_peak = np.interp(speed, v_grid, [known[(key, load, float(v), radius)] for v in v_grid])
    ratio = float(np.mean(mu_used[regulated]) / np.mean(mu_peak[regulated])) if regulated.any() else None
    return {"efficiency": ratio, "utilisation": float(np.mean(mu_used) / np.mean(mu_peak)),
            "regulated_fraction": float(np.mean(regulated)), "mean_mu_used": float(np.mean(mu_used)),
            "mean_mu_peak": float(np.mean(mu_peak))}
