"""Continued take-off (procedure.kind = takeoff): FAR 25.111 / 25.113, one engine inoperative from V_EF.

    engine failure  at V_EF (calibrated airspeed; procedure.engine_failure, none: all engines): the
                    failed engine fails (engines.fail: spools down from take-off thrust, then windmills; no
                    reverser); the others keep take-off thrust;
    ground roll     the ground-roll pilot (procedures/pilot.py) holds the centreline with rudder and
                    nose-wheel steering, before and after the failure and in the air;
    rotation        at VR (takeoff.v_r_mps, calibrated airspeed): a pitch-attitude controller on the
                    elevator follows θ_c(t) = min(θ_0 + θ̇ (t − t_R), θ_target), θ_0 = θ at VR:
                        u_e = −[K_θ e + K_i ∫e dt + K_q (q_c − q)],  e = θ_c − θ,
                        q_c = θ̇ while θ_c < θ_target, else 0 (the integral from VR: the trim of the climb;
                        conditional anti-windup: it does not grow while the order is beyond ±1 in
                        the direction the error drives it — a heavy aircraft rotating on its stop
                        does not overshoot θ_target by the wound-up integral)
                    (fcs/elevator-cmd-norm, clipped to ±1; + = trailing edge down, nose down);
                    wings level with the ailerons: u_a = −K_φ φ (fcs/aileron-cmd-norm);
    lift-off        the first step with no wheel on the ground (gear/unit[i]/WOW); summary
                    ``max_ground_deviation_m``: the CG's largest lateral deviation from its
                    brake-release line before it (FAR 25.149(e): ≤ 30 ft at VMCG);
    end             the lowest wheel at the screen height (takeoff.screen_height_m, 35 ft) above the
                    runway: h_w = h_CG − n_z·r, r the body-axis arm CG → wheel of the extended gear,
                    n_z the body-to-NED row of the down axis. Take-off distance = the CG's horizontal
                    distance along the runway from brake release to there (FAR 25.113(a)(1)); the
                    all-engines distance is taken × 1.15 by bfl.py (25.113(a)(2)).
"""
from __future__ import annotations

import math

import numpy as np

from gear_plugin import units
from gear_plugin.fdm.model import body_to_ned
from gear_plugin.fdm.state import E, N, PHI, PSI, THETA
from gear_plugin.procedures.pilot import GroundPilot
from gear_plugin.procedures.timeline import Timeline
from gear_plugin.scenario import Scenario

EVENTS = ("engine_failure", "rotation", "lift_off", "screen_height", "first_action", "brakes")


class ContinuedTakeoff:
    """Engine failure at V_EF, rotation at VR, lift-off, climb to the screen height (module docstring)."""

    name = "takeoff"
    end_reason = "screen_height"
    CHANNELS = ["theta_cmd_deg", "theta_deg", "elevator_cmd", "lowest_wheel_height_m"]

    def __init__(self, scenario: Scenario, pilot: GroundPilot | None = None):
        self.sc, self.pilot, self.p, self.to = scenario, pilot, scenario.procedure, scenario.takeoff
        self.timeline = Timeline(EVENTS)
        self._failed: int | None = None
        self._rate = math.radians(self.to.rotation_rate_dps)
        self._theta_target = math.radians(self.to.pitch_target_deg)
        self._t_r = self._theta0 = None
        self._integral, self._dt = 0.0, 1.0 / scenario.simulation.rate_hz
        self._v: dict[str, float] = {}
        self._done, self._deviation = False, 0.0

    def bind(self, aircraft, gear, t0: float) -> None:
        p = aircraft.props
        self.props, self.t0, self.engines = p, t0, aircraft.engines
        if self.p.engine_failure != "none":
            self._failed = self.engines.critical(self.p.engine_failure)
        self.engines.take_off_thrust()
        n = [p.node(k) for k in ("velocities/vc-fps", "velocities/q-rad_sec", "position/h-agl-ft",
                                 "fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm")]
        self._cas, self._q, self._h_agl, self._elevator, self._aileron = n
        self._frame, self._x0 = aircraft.runway, None
        self._wow = [p.node(f"gear/unit[{c.index}]/WOW") for c in aircraft.bogeys()]
        self._arms = [_arm_m(p, c.index) for c in aircraft.bogeys()]
        self._elevator.set_double_value(0.0)
        if self.pilot is not None:
            self.pilot.bind(aircraft, gear)

    def channel_names(self) -> list[str]:
        return list(self.CHANNELS) + (self.pilot.channel_names() if self.pilot is not None else [])

    def step(self, t: float, raw: np.ndarray, speed: float, record: np.ndarray) -> tuple[float, float]:
        cas = units.ft_to_m(self._cas.get_double_value())
        along, cross = self._frame.along_cross(units.ft_to_m(raw.item(N)), units.ft_to_m(raw.item(E)))
        if self._x0 is None:
            self._x0, self._y0 = along, cross
        if self.timeline.times["lift_off"] is None:   # FAR 25.149(e): the deviation on the ground
            self._deviation = max(self._deviation, abs(cross - self._y0))
        if self._failed is not None and self.timeline.times["engine_failure"] is None and cas >= self.p.v_ef_mps:
            self._fail(t, cas)
        if self._t_r is None and cas >= self.to.v_r_mps:
            self._t_r, self._theta0 = t, raw.item(THETA)
            self._v["v_r_cas_mps"], self._v["v_r_ground_mps"] = cas, speed
            self.timeline.record("rotation", t)
        theta_c = self._pitch(t, raw) if self._t_r is not None else raw[THETA]
        height = self._lowest_wheel_m(raw)
        if self.timeline.times["lift_off"] is None and not any(w.get_double_value() for w in self._wow):
            self.timeline.record("lift_off", t)
            self._v["v_lof_cas_mps"], self._v["v_lof_ground_mps"] = cas, speed
            self._v["lift_off_distance_m"] = along - self._x0
        if self.timeline.times["lift_off"] is not None and height >= self.to.screen_height_m:
            self.timeline.record("screen_height", t)
            self._v["v_screen_cas_mps"] = cas   # V2 (the speed at 35 ft)
            self._v["takeoff_distance_m"] = along - self._x0
            self._done = True
        record[0], record[1] = math.degrees(theta_c), math.degrees(raw[THETA])
        record[2], record[3] = self._elevator.get_double_value(), height
        if self.pilot is None:
            return 0.0, 0.0
        return self.pilot.step(t, raw, speed, 0.0, record[len(self.CHANNELS):])

    def _fail(self, t: float, cas: float) -> None:
        """The failed engine fails now (spool-down, then windmilling drag; its reverser unavailable)."""
        self.engines.fail(self._failed, t)
        self.timeline.record("engine_failure", t)
        self._v["v_ef_cas_mps"] = cas

    def _pitch(self, t: float, raw: np.ndarray) -> float:
        """Elevator and aileron orders of the attitude controller; returns θ_c, rad."""
        ramp = self._theta0 + self._rate * (t - self._t_r)
        theta_c, q_c = (ramp, self._rate) if ramp < self._theta_target else (self._theta_target, 0.0)
        err, q = theta_c - raw[THETA], self._q.get_double_value()
        integral = self._integral + err * self._dt
        u = self._elevator_order(err, integral, q_c - q)
        if abs(u) <= 1.0 or u * err > 0.0:   # anti-windup: no integration while the elevator is at its stop
            self._integral = integral
        else:
            u = self._elevator_order(err, self._integral, q_c - q)
        self._elevator.set_double_value(min(max(u, -1.0), 1.0))
        self._aileron.set_double_value(min(max(-self.to.roll_gain * raw[PHI], -1.0), 1.0))
        return theta_c

    def _elevator_order(self, err: float, integral: float, q_err: float) -> float:
        """u_e = −[K_θ e + K_i ∫e dt + K_q (q_c − q)] before the ±1 clip, -."""
        to = self.to
        return -(to.pitch_gain * err + to.pitch_integral_gain * integral + to.pitch_rate_gain * q_err)

    def _lowest_wheel_m(self, raw: np.ndarray) -> float:
        """Height of the lowest wheel of the extended gear above the runway, m (module docstring)."""
        down = body_to_ned(raw[PHI], raw[THETA], raw[PSI])[2]
        offset = max(down[0] * r[0] + down[1] * r[1] + down[2] * r[2] for r in self._arms)
        return units.ft_to_m(self._h_agl.get_double_value()) - offset

    def ended(self, t: float, speed: float) -> bool:
        return self._done

    def events(self) -> dict[str, float | None]:
        return dict(self.timeline.times)

    def cut_times_s(self) -> list[float]:
        t = self.timeline.times["engine_failure"]
        return [] if t is None else [t]

    def summary(self) -> dict:
        out = {"procedure": self.name, "events_s": self.events(), "takeoff": self.to.model_dump(), **self._v,
               "max_ground_deviation_m": self._deviation}
        if self.pilot is not None:
            out["pilot"] = self.sc.pilot.model_dump()
        return out


def _arm_m(props, index: int) -> tuple[float, float, float]:
    """Body-axis arm (x fwd, y right, z down) from the CG to contact ``index`` with its strut extended, m."""
    dx, dy, dz = (props.get(f"gear/unit[{index}]/{a}-position") - props.get(f"inertia/cg-{a}-in") for a in "xyz")
    return -dx * units.INCH, dy * units.INCH, -dz * units.INCH
