"""Gear mode ``jsbsim``: JSBSim's own brakes and tyres, the baseline every result can be put beside.

JSBSim's brake law (FGLGear, read in the 1.3.3 source): μ_brake = μ_roll + cmd·(μ_static − μ_roll),
no torque, no actuator, no wheel dynamics. The brake demand goes to fcs/left|right-brake-cmd-norm.
JSBSim has no runway surface: on a wet runway the static and dynamic friction coefficients of every
BOGEY are multiplied, every step, by μ_t/g,max(V)/WET_REFERENCE_MU: the FAR 25.109(c)(1) maximum
wet braking coefficient at the ground speed V and the checks' tyre pressure (gear_plugin.far25_wet,
the law of the checks and of the wet tyre variants) over the dry peak it replaces. On a grooved / PFC
wet runway (``wet_grooved``, FAR 25.109(d)(1)) they are set once to GROOVED_DRY_FRACTION (0.70) × dry.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import numpy as np

from gear_plugin import units
from gear_plugin.far25_wet import grooved_braking_coefficient, wet_mu_max_kernel
from gear_plugin.fdm.model import AircraftModel

if TYPE_CHECKING:
    from lxml import etree

    from gear_plugin.scenario import Scenario

WET_REFERENCE_MU = 0.8  # the BOGEYs' static_friction in aircraft/gp_a320/gp_a320.xml: the dry peak, as coulomb_wet.toml


class JsbsimGear:
    """Baseline: write the brake demand to JSBSim's brake commands."""

    name = "jsbsim"

    def __init__(self, scenario: Scenario):
        self.sc = scenario

    def edits(self) -> list[Callable[[etree._Element], None]]:
        return []

    def attach(self, aircraft: AircraftModel) -> None:
        p = aircraft.props
        self._wet = []    # (node, dry value) of every BOGEY friction coefficient on a wet runway
        if self.sc.runway.surface in ("wet", "wet_grooved"):
            self._wet = [(p.node(path), p.get(path)) for c in aircraft.bogeys()
                         for path in (f"gear/unit[{c.index}]/{k}" for k in ("static_friction_coeff", "dynamic_friction_coeff"))]
        if self.sc.runway.surface == "wet_grooved":   # constant factor: set once, nothing per step
            for node, dry in self._wet:
                node.set_double_value(grooved_braking_coefficient(dry))
            self._wet = []
        self._cmd_setters = [p.node(f"fcs/{side}-brake-cmd-norm", create=True).set_double_value for side in ("left", "right")]

    def state_properties(self) -> tuple[str, ...]:
        return ("velocities/vg-fps",) if self._wet else ()

    def bind_state(self, columns: tuple[int, ...]) -> None:
        self._vg_at = columns[0] if columns else None

    def apply(self, demand: tuple[float, float], dt: float, raw: np.ndarray, record: np.ndarray) -> None:
        """Set the left / right brake demand (0..1) for the next JSBSim step (no channels to record)."""
        left, right = self._cmd_setters   # (two calls: cheaper per step than a loop)
        left(demand[0])
        right(demand[1])
        if self._wet:
            factor = wet_mu_max_kernel(raw[self._vg_at] * units.FT, self.sc.checks.tyre_pressure_psi) / WET_REFERENCE_MU
            for node, dry in self._wet:
                node.set_double_value(dry * factor)

    def channel_names(self) -> list[str]:
        return []

    def derived_series(self, series: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {}

    def summary(self, series: dict[str, np.ndarray]) -> dict:
        return {}

    def close(self) -> None:
        pass
