"""Landing (procedure.kind = landing): from a few metres above the runway to a full stop.

    start           airborne (fdm/airborne.py): VREF + ΔV, the sink rate, landing flaps, the attitude
                    at which lift = weight (or a given one), trimmed elevator u_0; engines at idle
                    from the start (engines.throttles_idle long before it: no spool-down transient);
    attitude        one pitch-attitude controller on the elevator (as procedures/takeoff.py):
                        u_e = u_0 − [K_θ e + K_i ∫e dt + K_q (q_c − q)],  e = θ_c − θ
                    air phase: θ_c = θ_0, q_c = 0 (attitude hold); with a start above the flare
                    height h_f, below it the flare: commanded sink rate w_c = w_TD + (w_f − w_TD) h/h_f
                    (flare_law = linear; w_f the sink at h_f, h the lowest wheel's height), or
                    w_c = √(w_TD² + 2 (n − 1) g h) from h_f = (w² − w_TD²)/(2 (n − 1) g) (load_factor:
                    the constant-load-factor arc of Raymer §17.9, n = 1.2), and θ_c = min(θ_0 + K_w (w − w_c),
                    10°), q_c = dθ_c/dt (a backward difference); derotation from t_TD + t_d:
                    θ_c = θ_TD − θ̇_d (t − t_TD − t_d), q_c = −θ̇_d; after nose-gear contact the
                    order relaxes to neutral, u_e ← u_e (1 − dt/τ_r), τ_r = RELAX_S;
                    wings level with the ailerons: u_a = −K_φ φ;
    touchdown       the first step with a main-gear contact on the ground (gear/unit[i]/WOW);
                    nose touchdown likewise for the other wheeled units;
    spoilers        armed: extend at touchdown, linearly to full in t_sp (fcs/spoiler-cmd-norm);
    reversers       none / idle / max, commanded t_rev after touchdown (engines.deploy_reversers: the
                    automaton's reverse term f·T_max (1 − e^(−(t − t_rev)/τ)), systems/gp_engines.xml);
                    max (the model's own f) goes to the reverse-idle fraction below
                    reverser_idle_below_mps (CAS), the reverser time kept;
    braking         LO / MED: components/autobrake.py DecelerationAutobrake from the spoiler
                    extension + its delay (LO 4 s, MED 2 s); MAX: full demand from the spoiler
                    extension + max_delay_s; manual: the pedal demand from touchdown + pedals_after_s;
                    the ground-roll pilot (procedures/pilot.py) keeps the centreline in the air and on
                    the ground;
    end             full stop (ground speed < simulation.stop_speed_mps after touchdown).
Summary: touchdown speeds, sink rate and attitude; landing distance = CG along-runway distance
from main-gear touchdown to the stop; with a start at or above 50 ft (FAR 25.125) also the distance
from the lowest wheel passing 50 ft to the stop and the air distance; the autobrake's target and its
deviation once established.
"""
from __future__ import annotations

import math

import numpy as np

from gear_plugin import units
from gear_plugin.components.autobrake import DecelerationAutobrake
from gear_plugin.fdm.airborne import contact_arms_m, lowest_depth_m
from gear_plugin.fdm.state import E, N, PHI, THETA
from gear_plugin.procedures.pilot import GroundPilot
from gear_plugin.procedures.timeline import Timeline
from gear_plugin.scenario import Scenario, ScenarioError

EVENTS = ("flare", "touchdown", "nose_touchdown", "derotation", "spoilers", "reversers", "reverse_idle", "brakes", "first_action",
          "stop")
IDLE_SINCE_S = 1000.0   # engines at idle: their cut-off this long before the start, s (e^(−1000/τ) = 0)
RELAX_S = 1.0           # elevator back to neutral after nose-gear contact, time constant, s (estimate)
ESTABLISHED_S = 1.0     # the autobrake's deviation counts from this long after its target ramp ends, s
ESTABLISHED_MIN_MPS = 20.0   # ... down to this ground speed (the brakes release at the stop), m/s
SCREEN_M = 50.0 * units.FT   # FAR 25.125: the landing distance counts from 50 ft above the runway, m
MAX_FLARE_PITCH_RAD = math.radians(10.0)   # flare attitude limit (estimate: A320 tail strike 11.7 deg compressed)


class Landing:
    """Touchdown, derotation, spoilers, reversers, braking to a stop (module docstring)."""

    name = "landing"
    end_reason = "stopped"
    CHANNELS = ["theta_cmd_deg", "theta_deg", "elevator_cmd", "decel_mps2", "decel_target_mps2"]

    def __init__(self, scenario: Scenario, pilot: GroundPilot | None = None):
        self.sc, self.pilot, self.p = scenario, pilot, scenario.landing
        if self.p.braking in ("lo", "med") and not self.p.spoilers:
            raise ScenarioError(f"scenario {scenario.name}: landing.braking = '{self.p.braking}' starts after the "
                                "ground-spoiler extension; needs landing.spoilers = true")
        self.timeline = Timeline(EVENTS)
        self._dt = 1.0 / scenario.simulation.rate_hz
        target = {"lo": self.p.lo_decel_mps2, "med": self.p.med_decel_mps2}.get(self.p.braking, math.nan)
        self.autobrake = DecelerationAutobrake(target, self.p.onset_s, self.p.autobrake_gain,
                                               self.p.autobrake_integral_gain, self.p.decel_filter_s, self._dt)
        self._demand, self._integral = 0.0, 0.0
        self._t_td = self._theta_td = self._spoiler_t = self._t_rev = None
        self._nose_down = False
        self._v: dict[str, float] = {}
        self._flare = scenario.landing.start_height_m > scenario.landing.flare_height_m or scenario.landing.flare_law == "load_factor"
        self._w_flare: float | None = None   # sink rate at the flare's start, m/s
        self._theta_c_prev: float | None = None   # last step's θ_c (its rate is q_c in the air), rad
        self._along, self._along_50 = 0.0, None
        self._dev: list[float] = []

    def bind(self, aircraft, gear, t0: float) -> None:
        p = aircraft.props
        self.props, self.t0, self.engines = p, t0, aircraft.engines
        self.engines.take_off_thrust()   # no automatic spoilers or reversers: the procedure commands them
        self.engines.throttles_idle(-IDLE_SINCE_S)   # idle from the start
        p.set("fcs/spoiler-cmd-norm", 0.0)
        n = [p.node(k) for k in ("velocities/vc-fps", "velocities/q-rad_sec", "velocities/v-down-fps",
                                 "fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm", "fcs/spoiler-cmd-norm")]
        self._cas, self._q, self._vd, self._elevator, self._aileron, self._spoiler = n
        self._frame, self._h_agl = aircraft.runway, p.node("position/h-agl-ft")
        self._arms = contact_arms_m(aircraft)
        bogeys = aircraft.bogeys()
        self._main = [p.node(f"gear/unit[{c.index}]/WOW") for c in bogeys if c.brake_group != "NONE"]
        self._nose = [p.node(f"gear/unit[{c.index}]/WOW") for c in bogeys if c.brake_group == "NONE"]
        start = aircraft.airborne_start
        self._v.update(start)
        self._trim = start.get("elevator_cmd", 0.0)
        self._theta0 = math.radians(start["start_pitch_deg"])
        self._elevator.set_double_value(self._trim)
        if self.pilot is not None:
            self.pilot.bind(aircraft, gear)

    def channel_names(self) -> list[str]:
        return list(self.CHANNELS) + (self.pilot.channel_names() if self.pilot is not None else [])

    def step(self, t: float, raw: np.ndarray, speed: float, record: np.ndarray) -> tuple[float, float]:
        self._along = self._frame.along_cross(units.ft_to_m(raw.item(N)), units.ft_to_m(raw.item(E)))[0]
        height = self._height_m(raw) if self._t_td is None else 0.0
        if self._along_50 is None and self.p.start_height_m >= SCREEN_M and height <= SCREEN_M:
            self._along_50 = self._along
        if self._t_td is None and any(w.get_double_value() for w in self._main):
            self._touchdown(t, raw, speed)
        if self._t_td is not None and not self._nose_down and any(w.get_double_value() for w in self._nose):
            self._nose_down = True
            self.timeline.record("nose_touchdown", t)
        if t >= self.timeline.next_s:
            self.timeline.due(t)
        if self._spoiler_t is not None:
            self._extend_spoilers(t)
        if self._t_rev is not None and self.p.reversers == "max" and \
                units.ft_to_m(self._cas.get_double_value()) < self.p.reverser_idle_below_mps:
            self.engines.deploy_reversers(self._t_rev, self.p.reverser_idle_fraction)   # reverse idle
            self.timeline.record("reverse_idle", t)
            self._t_rev = None
        theta_c = self._pitch(t, raw, height)
        ab = self.autobrake
        braked = ab.update(t, speed)   # measures the deceleration every step; 0 until engaged
        demand = braked if ab.engaged_at_s is not None else self._demand
        decel = ab.measured_mps2
        if ab.engaged_at_s is not None and t >= ab.engaged_at_s + self.p.onset_s + ESTABLISHED_S \
                and speed > ESTABLISHED_MIN_MPS:
            self._dev.append(decel - ab.command_mps2)
        record[0], record[1] = math.degrees(theta_c), math.degrees(raw[THETA])
        record[2], record[3] = self._elevator.get_double_value(), decel
        record[4] = self.autobrake.command_mps2 if self.autobrake.engaged_at_s is not None else math.nan
        if self.pilot is None:
            return demand, demand
        return self.pilot.step(t, raw, speed, demand, record[len(self.CHANNELS):])

    def _touchdown(self, t: float, raw: np.ndarray, speed: float) -> None:
        """Main-gear contact: record it, schedule derotation, spoilers, reversers and brakes."""
        self._t_td, self._theta_td = t, raw.item(THETA)
        self.timeline.record("touchdown", t)
        self.timeline.record("first_action", t)
        self._v.update(touchdown_time_s=t, touchdown_ground_speed_mps=speed,
                       touchdown_cas_mps=units.ft_to_m(self._cas.get_double_value()),
                       touchdown_sink_rate_mps=units.ft_to_m(self._vd.get_double_value()),
                       touchdown_pitch_deg=math.degrees(raw[THETA]), touchdown_along_m=self._along)
        p, tl = self.p, self.timeline
        tl.schedule("derotation", t + p.derotation_after_s, lambda _t: None)
        if p.spoilers:
            tl.schedule("spoilers", t, self._spoilers_out)
        if p.reversers != "none":
            tl.schedule("reversers", t + p.reversers_after_s, self._reversers)
        if p.braking == "manual":
            tl.schedule("brakes", t + p.pedals_after_s, self._pedals)
        elif p.braking in ("lo", "med", "max"):
            delay = {"lo": p.lo_delay_s, "med": p.med_delay_s, "max": p.max_delay_s}[p.braking]
            tl.schedule("brakes", t + p.spoiler_extension_s + delay,
                        self._full_brakes if p.braking == "max" else self.autobrake.engage)

    def _spoilers_out(self, t: float) -> None:
        self._spoiler_t = t

    def _extend_spoilers(self, t: float) -> None:
        """Ground spoilers: linear extension to full in landing.spoiler_extension_s."""
        ext = self.p.spoiler_extension_s
        pos = 1.0 if ext == 0.0 else min((t - self._spoiler_t) / ext, 1.0)
        self._spoiler.set_double_value(pos)
        if pos == 1.0:
            self._spoiler_t = None

    def _reversers(self, t: float) -> None:
        """Reverse thrust from now (max: the engine model's own fraction until reverse idle)."""
        self._t_rev = t
        self.engines.deploy_reversers(t, self.p.reverser_idle_fraction if self.p.reversers == "idle" else None)

    def _pedals(self, t: float) -> None:
        self._demand = self.p.pedal_demand

    def _full_brakes(self, t: float) -> None:
        self._demand = 1.0

    def _height_m(self, raw: np.ndarray) -> float:
        """Height of the lowest wheel (strut extended) above the runway, m (wings level)."""
        return units.ft_to_m(self._h_agl.get_double_value()) - lowest_depth_m(self._arms, raw[THETA])

    def _air_attitude(self, t: float, height: float) -> float:
        """θ_c in the air: the start attitude, or in the flare (module docstring) θ_0 + K_w (w − w_c)."""
        p = self.p
        w = units.ft_to_m(self._vd.get_double_value())
        if p.flare_law == "load_factor":
            height -= w * p.flare_anticipation_s   # the height predicted τ_a ahead (the path's lag)
        if not self._flare or (self._w_flare is None and height > self._flare_height_m(w)):
            return self._theta0
        if self._w_flare is None:
            self._w_flare = w
            self.timeline.record("flare", t)
        return min(self._theta0 + p.flare_gain * (w - self._sink_command(height)), MAX_FLARE_PITCH_RAD)

    def _flare_height_m(self, w: float) -> float:
        """Where the flare starts, m: flare_height_m (linear law), or for the load-factor law the height at which a
        constant vertical deceleration a = (n − 1) g brings the sink w to w_TD at the ground, h_f = (w² − w_TD²)/(2 a)."""
        p = self.p
        if p.flare_law == "linear":
            return p.flare_height_m
        return max(w**2 - p.flare_sink_mps**2, 0.0) / (2.0 * (p.flare_load_factor - 1.0) * units.G0)

    def _sink_command(self, height: float) -> float:
        """w_c(h), m/s: linear w_TD + (w_f − w_TD) h/h_f, or the load-factor law's w_c = √(w_TD² + 2 (n − 1) g h)."""
        p, h = self.p, max(height, 0.0)
        if p.flare_law == "linear":
            return p.flare_sink_mps + (self._w_flare - p.flare_sink_mps) * h / p.flare_height_m
        return math.sqrt(p.flare_sink_mps**2 + 2.0 * (p.flare_load_factor - 1.0) * units.G0 * h)

    def _pitch(self, t: float, raw: np.ndarray, height: float) -> float:
        """Elevator and aileron orders (module docstring); returns θ_c, rad."""
        p = self.p
        if self._nose_down:
            self._elevator.set_double_value(self._elevator.get_double_value() * (1.0 - self._dt / RELAX_S))
            return raw[THETA]
        start = None if self._t_td is None else self._t_td + p.derotation_after_s
        if start is None or t < start:
            theta_c = self._air_attitude(t, height) if self._t_td is None else self._theta_td
            flaring = self._t_td is None and self._w_flare is not None and self._theta_c_prev is not None
            q_c = (theta_c - self._theta_c_prev) / self._dt if flaring else 0.0
        else:
            rate = math.radians(p.derotation_rate_dps)
            theta_c, q_c = self._theta_td - rate * (t - start), -rate
        self._theta_c_prev = theta_c
        err = theta_c - raw[THETA]
        self._integral += err * self._dt
        u = self._trim - (p.pitch_gain * err + p.pitch_integral_gain * self._integral
                          + p.pitch_rate_gain * (q_c - self._q.get_double_value()))
        self._elevator.set_double_value(min(max(u, -1.0), 1.0))
        self._aileron.set_double_value(min(max(-p.roll_gain * raw[PHI], -1.0), 1.0))
        return theta_c

    def ended(self, t: float, speed: float) -> bool:
        if self._t_td is not None and speed < self.sc.simulation.stop_speed_mps:
            self.timeline.record("stop", t)
            self._v["landing_distance_m"] = self._along - self._v["touchdown_along_m"]
            if self._along_50 is not None:
                self._v["landing_distance_from_50ft_m"] = self._along - self._along_50
                self._v["air_distance_m"] = self._v["touchdown_along_m"] - self._along_50
            return True
        return False

    def events(self) -> dict[str, float | None]:
        return dict(self.timeline.times)

    def cut_times_s(self) -> list[float]:
        return []

    def summary(self) -> dict:
        p = self.p
        out = {"procedure": self.name, "events_s": self.events(), "landing": p.model_dump(), **self._v,
               "v1_ground_mps": None, "far_asd_m": None, "accelerate_stop_distance_m": None}
        out.setdefault("landing_distance_m", None)
        if p.braking in ("lo", "med"):
            dev = np.array(self._dev) if self._dev else np.array([math.nan])
            out.update(autobrake_target_mps2=self.autobrake.target_mps2,
                       autobrake_max_abs_deviation_mps2=float(np.max(np.abs(dev))),
                       autobrake_mean_deviation_mps2=float(np.mean(dev)))
        if self.pilot is not None:
            out["pilot"] = self.sc.pilot.model_dump()
        return out
