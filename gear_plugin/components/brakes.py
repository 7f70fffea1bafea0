"""Wheel brakes: clamp force -> friction torque capacity, absorbed power -> heat-sink temperature.

Model ``carbon_disc``: multi-disc carbon-carbon heat sink (rotors keyed to the wheel, stators to
the torque tube), lumped into one thermal node. Parameter derivations: docs/brakes_actuators.md.
"""
from __future__ import annotations

import math
from typing import Protocol

from gear_plugin.components.base import Component, ComponentError, register


class Brake(Protocol):
    """Brake interface.

    torque_capacity(clamp_force_n) -> float
        Largest friction torque the stack can transmit, N·m (≥ 0); the wheel model applies
        min(capacity, torque needed to hold the wheel) against the wheel's rotation.
    absorb(power_w, dt)
        Heat the sink with the dissipated friction power P = |T·ω| ≥ 0 (W) held for dt seconds.
    reset()
        Cold brake: temperature = initial temperature, no energy, fuse plug intact.
    Attributes
        temperature_k    heat-sink bulk temperature, K
        energy_j         cumulative absorbed energy ∫P dt, J
        fuse_plug_blown  True once temperature_k ≥ fuse temperature (latched until reset)
    """

    temperature_k: float
    energy_j: float
    fuse_plug_blown: bool

    def torque_capacity(self, clamp_force_n: float) -> float: ...

    def absorb(self, power_w: float, dt: float) -> None: ...

    def reset(self) -> None: ...


@register("brake", "carbon_disc")
class CarbonDiscBrake(Component):
    """Multi-disc carbon brake with a lumped heat sink.

    Torque:  T = ε·μ_pad·n_faces·r_eff·max(F, 0)                         [N·m]
             ε = effectiveness = 1 − wear loss (paper: worn brake 5 % less effective, ε = 0.95)
    Heat:    m·c_p·dT/dt = P − G·(T − T_amb),  G = h·A                  [W]
             exact update over dt for constant P: with τ = m·c_p/G and T_eq = T_amb + P/G,
             T(t+dt) = T_eq + (T − T_eq)·e^(−dt/τ);  G = 0 gives T += P·dt/(m·c_p).
    Fuse:    fuse_plug_blown latches when T ≥ T_fuse. This lumped model puts the plug at the
             heat-sink temperature; the real plug is in the wheel rim and lags it by minutes.
    """

    PARAMETERS = {
        "pad_friction": "1",
        "friction_faces": "1",
        "effective_radius": "m",
        "effectiveness": "1",
        "heat_sink_mass": "kg",
        "specific_heat": "J/(kg*K)",
        "cooling_conductance": "W/K",
        "ambient_temperature": "K",
        "initial_temperature": "K",
        "fuse_temperature": "K",
        "rated_energy": "J",
    }
    INPUTS = {"clamp_force_n": "N", "power_w": "W"}
    OUTPUTS = {"torque_capacity_nm": "N*m", "temperature_k": "K", "energy_j": "J", "fuse_plug_blown": "1"}

    def __init__(self, parameters):
        super().__init__(parameters)
        p = self.p
        for name in ("pad_friction", "effective_radius", "heat_sink_mass", "specific_heat",
                     "ambient_temperature", "initial_temperature", "fuse_temperature", "rated_energy"):
            self._require(name, p[name] > 0.0, "> 0")
        self._require("friction_faces", p["friction_faces"] >= 1 and p["friction_faces"] == int(p["friction_faces"]),
                      "integer >= 1")
        self._require("effectiveness", 0.0 <= p["effectiveness"] <= 1.0, "0 <= value <= 1")
        self._require("cooling_conductance", p["cooling_conductance"] >= 0.0, ">= 0")
        self._torque_per_newton = p["effectiveness"] * p["pad_friction"] * p["friction_faces"] * p["effective_radius"]
        self.reset()

    def _require(self, name: str, ok: bool, allowed: str) -> None:
        if not ok:
            raise ComponentError(
                f"brake model '{self.model}': parameter '{name}' = {self.p[name]!r}; allowed: {allowed}")

    @property
    def heat_capacity(self) -> float:
        """m·c_p, J/K."""
        return self.p["heat_sink_mass"] * self.p["specific_heat"]

    @property
    def cooling_time_constant(self) -> float:
        """τ = m·c_p/G, s (infinite without cooling)."""
        g = self.p["cooling_conductance"]
        return self.heat_capacity / g if g > 0.0 else math.inf

    @property
    def rated_energy_exceeded(self) -> bool:
        return self.energy_j > self.p["rated_energy"]

    def reset(self) -> None:
        self.temperature_k = self.p["initial_temperature"]
        self.energy_j = 0.0
        self.fuse_plug_blown = self.temperature_k >= self.p["fuse_temperature"]

    def torque_capacity(self, clamp_force_n: float) -> float:
        return self._torque_per_newton * max(clamp_force_n, 0.0)

    def absorb(self, power_w: float, dt: float) -> None:
        if not (math.isfinite(power_w) and power_w >= 0.0 and math.isfinite(dt) and dt >= 0.0):
            raise ComponentError(
                f"brake absorb: power_w = {power_w!r}, dt = {dt!r}; allowed: finite, power_w >= 0 (|T·ω|), dt >= 0")
        tau = self.cooling_time_constant
        dt_eff = dt if math.isinf(tau) else -tau * math.expm1(-dt / tau)   # τ(1 − e^(−dt/τ))
        net = power_w - self.p["cooling_conductance"] * (self.temperature_k - self.p["ambient_temperature"])
        self.temperature_k += net * dt_eff / self.heat_capacity
        self.energy_j += power_w * dt
        self.fuse_plug_blown = self.fuse_plug_blown or self.temperature_k >= self.p["fuse_temperature"]
