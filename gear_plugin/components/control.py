"""Antiskid controllers: brake demand current in, modulated actuator current out.

Slip (braking positive), regularised so that it stays bounded at low speed:

    λ = (v_ref − v_w) / max(v_ref, v_reg),   v_w = ω·R (wheel speed), v_ref = ground speed at the gear

Below the cut-out speed (≈ 10 kt) every controller stops regulating and passes the demand, as
real antiskid systems do to allow the aircraft to be held and taxied. FAR 25.109(c)(2) rates the
classes: on-off 0.30, quasi-modulating 0.50, fully modulating 0.80 antiskid efficiency.

Kernels (kernels.py): each controller's law is ``_<model>_current(p, s, demand, wheel speed, reference
speed, dt)`` over its parameter vector (PARAMETERS order) and state array ``_s``; ``current`` calls it,
a compiled wheel station compiles it.
"""
from __future__ import annotations

import math
from typing import ClassVar, Protocol

import numpy as np

from gear_plugin.components.base import Component, ComponentError, register
from gear_plugin.components.kernels import kernel, state_field


class Antiskid(Protocol):
    """Antiskid interface.

    current(demand_current_a, wheel_speed_mps, reference_speed_mps, dt) -> float
        demand_current_a     current the brake command asks for, A
        wheel_speed_mps      ω·R, m/s
        reference_speed_mps  aircraft ground speed at this gear, m/s
        dt                   time since the previous call, s
        returns the actuator current, A, between 0 and the demand (same sign as the demand).
    reset()  forget the controller state (integrator, release latch).
    """

    def current(self, demand_current_a: float, wheel_speed_mps: float, reference_speed_mps: float,
                dt: float) -> float: ...

    def reset(self) -> None: ...


def _require(comp: Component, name: str, ok: bool, allowed: str) -> None:
    if not ok:
        raise ComponentError(
            f"antiskid model '{comp.model}': parameter '{name}' = {comp.p[name]!r}; allowed: {allowed}")


@kernel
def slip(wheel_speed_mps: float, reference_speed_mps: float, regularisation_speed_mps: float) -> float:
    """λ = (v_ref − v_w)/max(v_ref, v_reg), dimensionless."""
    return (reference_speed_mps - wheel_speed_mps) / max(reference_speed_mps, regularisation_speed_mps)


def _check_dt(dt: float) -> None:
    if not (math.isfinite(dt) and dt >= 0.0):
        raise ComponentError(f"antiskid current: dt = {dt!r}; allowed: finite, >= 0")


_SPEED_PARAMETERS = {"cutout_speed": "m/s", "regularisation_speed": "m/s"}


def _check_speeds(comp: Component) -> None:
    _require(comp, "cutout_speed", comp.p["cutout_speed"] >= 0.0, ">= 0")
    _require(comp, "regularisation_speed", comp.p["regularisation_speed"] > 0.0, "> 0")


class _KernelAntiskid(Component):
    """Parameter vector (PARAMETERS order), state array and ``current`` through the model's kernel."""

    N_STATE: ClassVar[int] = 0

    def __init__(self, parameters):
        super().__init__(parameters)
        self._pv = [self.p[name] for name in self.PARAMETERS]
        self._s = np.zeros(self.N_STATE)

    def kernel_parameters(self) -> list[float]:
        return list(self._pv)

    def current(self, demand_current_a: float, wheel_speed_mps: float, reference_speed_mps: float,
                dt: float) -> float:
        _check_dt(dt)
        return type(self).KERNELS["current"](self._pv, self._s, demand_current_a, wheel_speed_mps,
                                             reference_speed_mps, dt)


# p: target_slip, proportional_gain, integral_gain, cutout_speed, regularisation_speed; s: integrator, release fraction
@kernel
def _modulating_current(p, s, demand_current_a, wheel_speed_mps, reference_speed_mps, dt):
    if reference_speed_mps < p[3]:
        s[0], s[1] = 0.0, 0.0
        return demand_current_a
    e = slip(wheel_speed_mps, reference_speed_mps, p[4]) - p[0]
    integrator = min(max(float(s[0]) + p[2] * e * dt, 0.0), 1.0)
    release = min(max(p[1] * e + integrator, 0.0), 1.0)
    s[0], s[1] = integrator, release
    return demand_current_a * (1.0 - release)


# p: release_slip, reapply_slip, cutout_speed, regularisation_speed; s: released (0/1)
@kernel
def _on_off_current(p, s, demand_current_a, wheel_speed_mps, reference_speed_mps, dt):
    if reference_speed_mps < p[2]:
        s[0] = 0.0
        return demand_current_a
    lam = slip(wheel_speed_mps, reference_speed_mps, p[3])
    if lam > p[0]:
        s[0] = 1.0
    elif lam < p[1]:
        s[0] = 0.0
    return 0.0 if s[0] != 0.0 else demand_current_a


@kernel
def _pass_current(p, s, demand_current_a, wheel_speed_mps, reference_speed_mps, dt):
    return demand_current_a


@register("antiskid", "modulating")
class ModulatingAntiskid(_KernelAntiskid):
    """Fully modulating slip regulator (PI on slip, acting as a release fraction).

        e = λ − λ*                       slip excess over the target slip λ*
        r_I ← clip(r_I + K_i·e·dt, 0, 1) integrator with clamping anti-windup (the "bias")
        r   = clip(K_p·e + r_I, 0, 1)    release fraction
        i   = i_demand·(1 − r)

    The gains act on a fraction of the demand, so the same tuning serves any actuator's current
    range. Linearised wheel (v fixed): dλ/dt = −a·δλ − b·δr with a = R²·N·μ'(λ)/(I·v) and
    b = R·T_demand/(I·v); closed loop s² + (a + b·K_p)s + b·K_i = 0 is stable for K_p, K_i > 0
    while a + b·K_p > 0, i.e. also beyond the friction peak (μ' < 0) if b·K_p > |a|.
    """

    PARAMETERS = {
        "target_slip": "1",
        "proportional_gain": "1",
        "integral_gain": "1/s",
        **_SPEED_PARAMETERS,
    }
    INPUTS = {"demand_current_a": "A", "wheel_speed_mps": "m/s", "reference_speed_mps": "m/s"}
    OUTPUTS = {"current_a": "A", "release_fraction": "1"}
    KERNELS = {"current": _modulating_current}
    N_STATE = 2
    integrator = state_field(0, doc="integrator (bias) of the release fraction, -")
    release_fraction = state_field(1, doc="release fraction r, -")

    def __init__(self, parameters):
        super().__init__(parameters)
        _require(self, "target_slip", 0.0 < self.p["target_slip"] < 1.0, "0 < value < 1")
        _require(self, "proportional_gain", self.p["proportional_gain"] >= 0.0, ">= 0")
        _require(self, "integral_gain", self.p["integral_gain"] >= 0.0, ">= 0")
        _check_speeds(self)
        self.reset()

    def reset(self) -> None:
        self.integrator = 0.0
        self.release_fraction = 0.0


@register("antiskid", "on_off")
class OnOffAntiskid(_KernelAntiskid):
    """On-off (bang-bang) antiskid with hysteresis.

    Release (i = 0) when λ > λ_release; re-apply (i = i_demand) once the wheel has spun up,
    λ < λ_reapply (< λ_release); in between keep the previous state.
    """

    PARAMETERS = {"release_slip": "1", "reapply_slip": "1", **_SPEED_PARAMETERS}
    INPUTS = {"demand_current_a": "A", "wheel_speed_mps": "m/s", "reference_speed_mps": "m/s"}
    OUTPUTS = {"current_a": "A", "released": "1"}
    KERNELS = {"current": _on_off_current}
    N_STATE = 1
    released = state_field(0, bool, doc="brake released (latched between the slip thresholds)")

    def __init__(self, parameters):
        super().__init__(parameters)
        _require(self, "release_slip", 0.0 < self.p["release_slip"] < 1.0, "0 < value < 1")
        _require(self, "reapply_slip", 0.0 <= self.p["reapply_slip"] < self.p["release_slip"],
                 f"0 <= value < release_slip ({self.p['release_slip']})")
        _check_speeds(self)
        self.reset()

    def reset(self) -> None:
        self.released = False


@register("antiskid", "none")
class NoAntiskid(_KernelAntiskid):
    """No antiskid: the demand passes unchanged."""

    PARAMETERS: ClassVar[dict[str, str]] = {}
    INPUTS = {"demand_current_a": "A", "wheel_speed_mps": "m/s", "reference_speed_mps": "m/s"}
    OUTPUTS = {"current_a": "A"}
    KERNELS = {"current": _pass_current}

    def reset(self) -> None:
        """Stateless."""
