"""Nose-wheel steering: angle command in, wheel steering angle out (rad, positive = nose left/right
as the caller's convention), with the two architectures the paper names.

* ``rack_pinion`` (A320, A340): hydraulic actuator pistons drive a rack meshing with a pinion on
  the steering tube; torque = F·r_p, independent of angle.
* ``push_pull`` (A330, A380, Boeing): two actuators on a steering collar, moment arm d·cos θ each;
  beyond the switching angle one actuator is past its dead-centre region and is switched to
  bypass, leaving one: T = 2·F·d·cos θ for |θ| ≤ θ_sw, F·d·cos θ beyond.

Both are driven by the same actuator law: first-order response toward the (angle-limited) command
with time constant τ, rate-limited to ω_max, the rate reduced by an opposing self-aligning moment
M like a valve-controlled hydraulic actuator (flow ∝ √(pressure margin)):

    ω_lim = ω_max·√(max(0, 1 − M_opp/T_max(θ)))
"""
from __future__ import annotations

import math
from typing import ClassVar, Protocol

from gear_plugin.components.base import Component, ComponentError, register


class Steering(Protocol):
    """Steering interface.

    step(angle_cmd_rad, dt, aligning_moment_nm=0.0) -> float
        angle_cmd_rad       commanded wheel angle, rad (clipped to ±max_angle)
        dt                  s
        aligning_moment_nm  tyre self-aligning moment about the steering axis, N·m, positive in
                            the direction of positive angle (optional)
        returns the wheel angle, rad (|angle| ≤ max_angle, |rate| ≤ max_rate)
    torque_capacity(angle_rad) -> float   steering torque available at that angle, N·m
    reset()                               wheel centred
    """

    angle_rad: float

    def step(self, angle_cmd_rad: float, dt: float, aligning_moment_nm: float = 0.0) -> float: ...

    def torque_capacity(self, angle_rad: float) -> float: ...

    def reset(self) -> None: ...


_ACTUATOR_PARAMETERS = {
    "max_angle": "rad",
    "max_rate": "rad/s",
    "time_constant": "s",
    "actuator_force": "N",
}


class _SteeringBase(Component):
    """First-order, rate-limited steering actuator; subclasses give the torque capacity."""

    POSITIVE: ClassVar[tuple[str, ...]] = tuple(_ACTUATOR_PARAMETERS)
    INPUTS = {"angle_cmd_rad": "rad", "aligning_moment_nm": "N*m"}
    OUTPUTS = {"angle_rad": "rad", "torque_capacity_nm": "N*m"}

    def __init__(self, parameters):
        super().__init__(parameters)
        for name in self.POSITIVE:
            self._require(name, self.p[name] > 0.0, "> 0")
        self._require("max_angle", self.p["max_angle"] < math.pi / 2, "< pi/2 rad")
        self.reset()

    def _require(self, name: str, ok: bool, allowed: str) -> None:
        if not ok:
            raise ComponentError(
                f"steering model '{self.model}': parameter '{name}' = {self.p[name]!r}; allowed: {allowed}")

    def torque_capacity(self, angle_rad: float) -> float:
        raise NotImplementedError

    def reset(self) -> None:
        self.angle_rad = 0.0
        self.rate_rad_s = 0.0

    def _rate_limit(self, direction: float, aligning_moment_nm: float) -> float:
        """ω_max, reduced when the aligning moment opposes motion in ``direction``."""
        opposing = max(-direction * aligning_moment_nm, 0.0)
        margin = 1.0 - opposing / self.torque_capacity(self.angle_rad)
        return self.p["max_rate"] * math.sqrt(max(margin, 0.0))

    def step(self, angle_cmd_rad: float, dt: float, aligning_moment_nm: float = 0.0) -> float:
        """θ ← θ + clip((θ_c − θ)(1 − e^(−dt/τ)), ±ω_lim·dt): exact for the exponential and for the
        rate-limited segment alone, never passes the command."""
        if not (math.isfinite(dt) and dt >= 0.0 and math.isfinite(angle_cmd_rad) and math.isfinite(aligning_moment_nm)):
            raise ComponentError(
                f"steering step: angle_cmd_rad = {angle_cmd_rad!r}, dt = {dt!r}, aligning_moment_nm = "
                f"{aligning_moment_nm!r}; allowed: finite, dt >= 0")
        limit = self.p["max_angle"]
        target = min(max(angle_cmd_rad, -limit), limit)
        error = target - self.angle_rad
        if error == 0.0:   # at the command: the update below would give move = 0 exactly
            self.rate_rad_s = 0.0
            return self.angle_rad
        move = -error * math.expm1(-dt / self.p["time_constant"])
        max_move = self._rate_limit(math.copysign(1.0, error), aligning_moment_nm) * dt
        move = min(max(move, -max_move), max_move)
        self.angle_rad = min(max(self.angle_rad + move, -limit), limit)
        self.rate_rad_s = move / dt if dt > 0.0 else 0.0
        return self.angle_rad


@register("steering", "rack_pinion")
class RackPinionSteering(_SteeringBase):
    """Rack and pinion: T_max = F·r_p (N·m), constant with angle."""

    PARAMETERS = {**_ACTUATOR_PARAMETERS, "pinion_radius": "m"}
    POSITIVE = (*_ACTUATOR_PARAMETERS, "pinion_radius")

    def torque_capacity(self, angle_rad: float) -> float:
        return self.p["actuator_force"] * self.p["pinion_radius"]


@register("steering", "push_pull")
class PushPullSteering(_SteeringBase):
    """Dual push-pull actuators: T_max = n(θ)·F·d·cos θ, n = 2 for |θ| ≤ θ_sw, else 1 (N·m)."""

    PARAMETERS = {**_ACTUATOR_PARAMETERS, "arm_length": "m", "switch_angle": "rad"}
    POSITIVE = (*_ACTUATOR_PARAMETERS, "arm_length", "switch_angle")

    def torque_capacity(self, angle_rad: float) -> float:
        active = 2.0 if abs(angle_rad) <= self.p["switch_angle"] else 1.0
        return active * self.p["actuator_force"] * self.p["arm_length"] * math.cos(angle_rad)
