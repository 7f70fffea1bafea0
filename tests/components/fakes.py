"""Small stand-ins for brake, actuator and antiskid with the agreed interfaces, and a built-in tyre
without its analytic Jacobian (test-only)."""
from __future__ import annotations

import math

from gear_plugin.components import build, load_variant


class FakeActuator:
    """First-order clamp force: dF/dt = (gain·i − F)/tau, exact update; F ≥ 0."""

    def __init__(self, gain_n_per_a: float = 2_000.0, tau_s: float = 0.05, max_current_a: float = 100.0):
        self.gain, self.tau, self.max_current_a = gain_n_per_a, tau_s, max_current_a
        self.force_n = 0.0

    def reset(self) -> None:
        self.force_n = 0.0

    def step(self, current_a: float, dt: float) -> float:
        target = self.gain * min(max(current_a, 0.0), self.max_current_a)
        self.force_n = target + (self.force_n - target) * math.exp(-dt / self.tau)
        return self.force_n


class FakeBrake:
    """T = k·F; lumped heat sink with no cooling: temperature = T0 + E/(m c)."""

    def __init__(self, torque_per_force_m: float = 0.5, heat_capacity_j_per_k: float = 100.0 * 1420.0):
        self.k, self.c = torque_per_force_m, heat_capacity_j_per_k
        self.reset()

    def reset(self) -> None:
        self.energy_j, self.temperature_k, self.fuse_plug_blown = 0.0, 288.15, False

    def torque_capacity(self, clamp_force_n: float) -> float:
        return self.k * max(clamp_force_n, 0.0)

    def absorb(self, power_w: float, dt: float) -> None:
        self.energy_j += power_w * dt
        self.temperature_k = 288.15 + self.energy_j / self.c


class FakeAntiskid:
    """PI slip controller: u = clip(u_i + kp·e, 0, 1), du_i/dt = ki·e, e = s − s_target, s = (ωR − v)/v."""

    def __init__(self, target_slip: float = -0.12, kp: float = 8.0, ki: float = 80.0):
        self.target, self.kp, self.ki = target_slip, kp, ki
        self.reset()

    def reset(self) -> None:
        self.ui = 1.0

    def current(self, demand_current_a: float, wheel_speed_mps: float, reference_speed_mps: float,
                dt: float) -> float:
        if reference_speed_mps < 2.0:
            return demand_current_a
        e = (wheel_speed_mps - reference_speed_mps) / reference_speed_mps - self.target
        self.ui = min(max(self.ui + self.ki * e * dt, 0.0), 1.0)
        return demand_current_a * min(max(self.ui + self.kp * e, 0.0), 1.0)


def tyre_without_jacobian(variant: str):
    """The variant's tyre as a model whose KERNELS lack "jacobian" (the station's forward-difference fallback)."""
    cls = type(build("tyre", variant))
    sub = type(f"NoJacobian{cls.__name__}", (cls,), {"KERNELS": {k: f for k, f in cls.KERNELS.items() if k != "jacobian"}})
    return sub(load_variant("tyre", variant).values())
