"""One scenario run: JSBSim aircraft + engines + autobrake + a gear mode, stepped to full stop.

Per JSBSim step k (dt = 1/rate):
    1. read the aircraft state (SI) and record it;
    2. autobrake: brake demand from total thrust and ground speed;
    3. gear mode: apply the demand (``jsbsim``: JSBSim brake commands; ``detailed``: tyre forces);
    4. fdm.run().
The run ends at full stop (ground speed < stop speed once braking or cut-off has begun) or at the
time limit, and says which.
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field

import numpy as np
from tqdm import tqdm

from gear_plugin import units
from gear_plugin.checks import evaluate_checks
from gear_plugin.components.autobrake import RtoAutobrake
from gear_plugin.errors import SimulationError
from gear_plugin.fdm.engines import AutomatonEngines
from gear_plugin.fdm.jsbsim_gear import JsbsimGear
from gear_plugin.fdm.model import AircraftModel, body_arm_ft, body_to_ned, slug
from gear_plugin.gear_system import braked_weight_share
from gear_plugin.scenario import Scenario


@dataclass
class Result:
    """What a run produced: the scenario, the time series (SI, one array per channel), the summary."""

    scenario: Scenario
    timeseries: dict[str, np.ndarray]
    summary: dict
    end_reason: str = field(default="")


def make_gear(scenario: Scenario):
    if scenario.gear.model == "jsbsim":
        return JsbsimGear()
    from gear_plugin.coupling import DetailedGear  # the detailed mode needs the component library

    return DetailedGear(scenario)


class Simulation:
    """Build the aircraft and its gear mode for ``scenario``; :meth:`run` returns a :class:`Result`."""

    def __init__(self, scenario: Scenario):
        self.scenario = scenario
        self.gear = make_gear(scenario)
        self.aircraft = AircraftModel(scenario, self.gear.edits())
        try:
            self.gear.attach(self.aircraft)
            self.engines = AutomatonEngines(self.aircraft.props, scenario.aircraft.model)
            self.t0 = self.aircraft.time_s()
            self.engines.configure(scenario.engines, self.t0)
            self.aircraft.set_rudder_deg(scenario.controls.rudder_deg)
            self._bind()
        except BaseException:
            self.close()
            raise
        ab = scenario.autobrake
        self.autobrake = RtoAutobrake(ab.thrust_drop_fraction, ab.arm_speed_mps, ab.demand, ab.mode == "rto")

    def _bind(self) -> None:
        p = self.aircraft.props
        self._n = p.node("position/from-start-neu-n-ft")
        self._e = p.node("position/from-start-neu-e-ft")
        self._vg = p.node("velocities/vg-fps")
        self._psi = p.node("attitude/psi-rad")
        self._ny = p.node("accelerations/Ny")
        self._cgx, self._cgy = p.node("inertia/cg-x-in"), p.node("inertia/cg-y-in")
        self._gears = [
            (f"along_{slug(c.name)}_m", f"cross_{slug(c.name)}_m",
             [p.node(f"gear/unit[{c.index}]/{a}-position") for a in "xyz"], p.node(f"gear/unit[{c.index}]/compression-ft"))
            for c in self.aircraft.bogeys()
        ]
        self._euler = [p.node(f"attitude/{a}-rad") for a in ("phi", "theta")]
        self._cgz = p.node("inertia/cg-z-in")
        self.left_main = slug(self.aircraft.left_main().name)
        self._uvw = [p.node(f"velocities/{a}-fps") for a in "uvw"]
        self._f_aero = [p.node(f"forces/fb{a}-aero-lbs") for a in "xyz"]

    def state(self) -> dict[str, float]:
        """The aircraft state in SI, runway frame."""
        n, e = units.ft_to_m(self._n.get_double_value()), units.ft_to_m(self._e.get_double_value())
        psi = self._psi.get_double_value()
        dcm = body_to_ned(self._euler[0].get_double_value(), self._euler[1].get_double_value(), psi)
        rwy = self.aircraft.runway
        along, cross = rwy.along_cross(n, e)
        row = {"along_cg_m": along, "cross_cg_m": cross}
        cg = (self._cgx.get_double_value(), self._cgy.get_double_value(), self._cgz.get_double_value())
        for along_key, cross_key, pos, comp in self._gears:
            gx, gy, gz = (q.get_double_value() for q in pos)
            r = body_arm_ft((gx, gy, gz + 12.0 * comp.get_double_value()), cg)  # to the contact patch
            d_n, d_e = (units.ft_to_m(sum(dcm[k][j] * r[j] for j in range(3))) for k in (0, 1))
            row[along_key], row[cross_key] = rwy.along_cross(n + d_n, e + d_e)
        row["ground_speed_mps"] = units.ft_to_m(self._vg.get_double_value())
        row["heading_deg"] = math.degrees(psi) % 360.0
        row["lateral_accel_cg_mps2"] = self._ny.get_double_value() * units.G0
        # power of the aerodynamic forces on the aircraft, F_aero·v (body axes, Earth-relative velocity)
        row["aero_power_w"] = units.lbf_to_n(units.ft_to_m(
            sum(f.get_double_value() * v.get_double_value() for f, v in zip(self._f_aero, self._uvw))))
        row["u_body_mps"] = units.ft_to_m(self._uvw[0].get_double_value())
        return row

    def run(self, progress: bool | None = None) -> Result:
        s = self.scenario.simulation
        dt = 1.0 / s.rate_hz
        fdm = self.aircraft.fdm
        if progress is None:
            progress = sys.stderr.isatty()
        rows: list[dict[str, float]] = []
        first_cut = min(self.scenario.engines.cut_times_s)
        reason, n_stop, t_end = "time_limit", None, s.time_limit_s
        bar = tqdm(total=round(s.time_limit_s), unit="s", desc=self.scenario.name, disable=not progress, leave=False)
        try:
            t = 0.0
            while t <= t_end:
                row = {"time_s": t, **self.state()}
                thrust = self.engines.thrust_n()
                row["thrust_left_n"], row["thrust_right_n"] = thrust
                demand = self.autobrake.update(t, sum(thrust), row["ground_speed_mps"])
                row["brake_demand"] = demand
                self.gear.apply((demand, demand), dt)
                row.update(self.gear.channels())
                rows.append(row)
                if not math.isfinite(row["ground_speed_mps"]):
                    raise SimulationError(f"aircraft state diverged (ground speed NaN) at t = {t:.3f} s")
                stopping = self.autobrake.engaged_at_s is not None or t >= first_cut
                if n_stop is None and stopping and row["ground_speed_mps"] < s.stop_speed_mps:
                    reason, n_stop = "stopped", len(rows)
                    t_end = t + s.hold_after_stop_s  # keep the brakes on: is the aircraft held at rest?
                    if s.hold_after_stop_s == 0.0:
                        break
                fdm.run()
                t = self.aircraft.time_s() - self.t0
                bar.update(round(t) - bar.n)
        finally:
            bar.close()
        series = {k: np.array([r[k] for r in rows]) for k in rows[0]}
        to_stop = {k: v[:n_stop] for k, v in series.items()} if n_stop else series
        summary = summarise(self.scenario, to_stop, reason, self.autobrake.engaged_at_s, self.left_main)
        if n_stop and s.hold_after_stop_s > 0.0:
            gear = [k[len("along_"):] for k in series if k.startswith("along_") and k != "along_cg_m"]
            summary["drift_after_stop_m"] = max(  # of the contact patches: the body may still pitch
                float(np.max(np.hypot(series[f"along_{g}"][n_stop - 1:] - series[f"along_{g}"][n_stop - 1],
                                      series[f"cross_{g}"][n_stop - 1:] - series[f"cross_{g}"][n_stop - 1])))
                for g in gear)
        summary.update(self.gear.summary())
        summary["mass_kg"] = self.aircraft.props.get("inertia/mass-slugs") * units.SLUG
        share = braked_weight_share(self.aircraft.copy.tree.getroot())
        summary["checks"] = evaluate_checks(self.scenario, summary, to_stop, share)
        return Result(self.scenario, series, summary, reason)

    def close(self) -> None:
        self.gear.close()
        self.aircraft.close()


def summarise(sc: Scenario, ts: dict[str, np.ndarray], reason: str, onset_s: float | None, left_main: str) -> dict:
    """The summary figures (SI) from the time series. Definitions are in README.md."""
    t, v, along = ts["time_s"], ts["ground_speed_mps"], ts["along_cg_m"]
    cuts = list(sc.engines.cut_times_s)
    first_action = min([*cuts, onset_s] if onset_s is not None else cuts)
    v1 = float(np.interp(first_action, t, v))
    stopped = reason == "stopped"
    asd = float(along[-1] - along[0])
    gears = sorted({k[len("cross_"):-2] for k in ts if k.startswith("cross_") and k != "cross_cg_m"})
    half_width = sc.runway.width_m / 2.0
    lm_dev = ts[f"cross_{left_main}_m"] - ts[f"cross_{left_main}_m"][0]  # deviation from its release line
    max_cross = max(float(np.max(np.abs(ts[f"cross_{g}_m"]))) for g in gears)
    max_along = max(float(np.max(ts[f"along_{g}_m"])) for g in gears)
    out = {
        "scenario": sc.name,
        "aircraft": sc.aircraft.model,
        "gear_model": sc.gear.model,
        "left_main_gear": left_main,
        "end_reason": reason,
        "stopped": stopped,
        "engine_cut_times_s": cuts,
        "v_at_cut_mps": [float(np.interp(c, t, v)) for c in cuts],
        "v1_mps": v1,
        "first_action_time_s": first_action,
        "brake_onset_time_s": onset_s,
        "stop_time_s": float(t[-1]) if stopped else None,
        "accelerate_stop_distance_m": asd if stopped else None,
        "far_asd_m": asd + 2.0 * v1 if stopped else None,
        "braking_distance_m": None,
        "mean_decel_mps2": None,
        "cross_track_left_main_m": float(lm_dev[-1]),
        "max_abs_cross_track_left_main_m": float(np.max(np.abs(lm_dev))),
        "cross_position_left_main_m": float(ts[f"cross_{left_main}_m"][-1]),
        "cross_track_cg_m": float(ts["cross_cg_m"][-1]),
        "max_abs_cross_track_any_gear_m": max_cross,
        "max_abs_lateral_accel_cg_mps2": float(np.max(np.abs(ts["lateral_accel_cg_mps2"]))),
        "max_speed_mps": float(np.max(v)),
        "runway_excursion": bool(max_cross > half_width or max_along > sc.runway.length_m),
    }
    if stopped and onset_s is not None:
        along_on, v_on = float(np.interp(onset_s, t, along)), float(np.interp(onset_s, t, v))
        out["braking_distance_m"] = float(along[-1]) - along_on
        out["mean_decel_mps2"] = (v_on - float(v[-1])) / (float(t[-1]) - onset_s)
    return out
