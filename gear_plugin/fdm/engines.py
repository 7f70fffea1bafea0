"""Engines at the JSBSim boundary: the two-state automaton of systems/gp_engines.xml.

Our aircraft carry the automaton (running → shut down at its cut-off time, first-order spool-down)
as a JSBSim <system> that drives two external thrust forces. This adapter writes its parameters in
SI and reads the thrust back in N.
"""
from __future__ import annotations

from gear_plugin import units
from gear_plugin.fdm.aircraft_copy import AircraftError
from gear_plugin.fdm.model import Props
from gear_plugin.scenario import EnginesSection

SIDES = ("left", "right")


class AutomatonEngines:
    """Two engines driven by systems/gp_engines.xml (properties under gp/)."""

    def __init__(self, props: Props, model: str):
        if not props.has("gp/engine-left/cutoff-time-s"):
            raise AircraftError(
                f"aircraft '{model}' has no gp engine automaton (systems/gp_engines.xml, property "
                "gp/engine-left/cutoff-time-s)"
            )
        self.props = props
        self._thrust = [props.node(f"gp/engine-{s}/thrust-lbf") for s in SIDES]

    def configure(self, engines: EnginesSection, release_time_s: float) -> None:
        """Write thrust, spool-down, options and the cut-off times (relative to brake release)."""
        p = self.props
        p.set("gp/engine/thrust-max-lbf", units.n_to_lbf(engines.thrust_max_n))
        p.set("gp/engine/spool-tau-s", engines.spool_down_tau_s)
        p.set("gp/reverser/enabled", float(engines.reverser))
        p.set("gp/spoilers/enabled", float(engines.spoilers))
        for side, cut in zip(SIDES, engines.cut_times_s):
            p.set(f"gp/engine-{side}/cutoff-time-s", release_time_s + cut)

    def thrust_n(self) -> tuple[float, float]:
        return tuple(units.lbf_to_n(n.get_double_value()) for n in self._thrust)
