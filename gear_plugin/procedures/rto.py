"""Rejected take-off procedures: the paper's time-scheduled RTO and the FAR 25.109 / AC 25-7 RTO.

``ScheduledRto`` (procedure.kind = scheduled; the paper): the engines are cut at the scenario's cut
times (engines.cut_times_s, to idle or shut down), the RTO autobrake engages on the fall of the
thrust setting (components/autobrake.py), ground spoilers and reversers follow the engine automaton's
own timing (systems/gp_engines.xml) when enabled. Exactly the run loop of earlier versions.

``FarRto`` (procedure.kind = rto), FAR 25.109(a) and AC 25-7D §25.109:
    engine failure   at V_EF (calibrated airspeed): the failed engine shuts down (spooling down from its
                     thrust, then windmilling: engines.fail; no reverser);
    first action     at t_EF + recognition time (AC 25-7D / AMC 25.101(h)(3): the demonstrated Δt_act1,
                     not less than 1 s); the ground speed then is V1;
                     all-engines RTO (engine_failure = none): at V1 (calibrated airspeed);
    throttles idle   the live engines to idle thrust (not zero: the automaton's idle table), maximum
                     braking at the first action + their delays (the 2 s at V1 covers up to three
                     crew actions, brakes - throttles - spoilers, AMC 25.101(h)(3));
    ground spoilers  the A320 logic (procedures/ground_spoilers.py): armed, extending when the levers
                     reach idle above 72 kt, or not armed, on reverse selection; a linear ramp; with
                     braking = autobrake the RTO autobrake instead, armed when the throttles reach idle
                     (A320: the RTO mode engages on thrust-lever retard; the failure's thrust loss
                     alone does not brake) and engaging on the fall of the thrust setting;
    reversers        selectable: deploy with the throttles at idle after the automaton's reverser delay;
                     FAR 25.109(f): credited on a wet runway only (summary ``reverse_thrust_credited``);
    end              full stop (ground speed < simulation.stop_speed_mps after the first action).
The 2 s at V1 of 25.109(a)(1) is added in the summary (far_asd_m = ASD + 2 s × V1), not flown.

Both carry the optional ground-roll pilot (procedures/pilot.py).
"""
from __future__ import annotations

import numpy as np

from gear_plugin import units
from gear_plugin.components.autobrake import RtoAutobrake
from gear_plugin.fdm.state import AircraftState
from gear_plugin.procedures.ground_spoilers import GroundSpoilers
from gear_plugin.procedures.pilot import GroundPilot
from gear_plugin.procedures.timeline import Timeline
from gear_plugin.scenario import Scenario, ScenarioError

EVENTS = ("engine_failure", "first_action", "throttles_idle", "brakes", "spoilers", "reversers", "stop")


class _Rto:
    """What both RTOs share: the pilot, the events, the stop test, the brake command source."""

    name = ""
    end_reason = "stopped"

    def __init__(self, scenario: Scenario, pilot: GroundPilot | None):
        self.sc, self.pilot = scenario, pilot
        self.timeline = Timeline(EVENTS)
        ab = scenario.autobrake
        self.autobrake = RtoAutobrake(ab.thrust_drop_fraction, ab.arm_speed_mps, ab.demand, ab.mode == "rto")
        self._stop_speed = scenario.simulation.stop_speed_mps

    def bind(self, aircraft, gear, t0: float) -> None:
        self.props, self.t0, self.engines = aircraft.props, t0, aircraft.engines
        self._n_engines = len(self.engines.specs)
        if self.pilot is not None:
            self.pilot.bind(aircraft, gear)

    def channel_names(self) -> list[str]:
        return self.pilot.channel_names() if self.pilot is not None else []

    def _command(self, t: float, raw: np.ndarray, speed: float, demand: float,
                 record: np.ndarray) -> tuple[float, float]:
        if self.pilot is None:
            return demand, demand
        return self.pilot.step(t, raw, speed, demand, record)

    def _stopping(self, t: float) -> bool:
        """Has the stop begun (the end condition counts from here)?"""
        raise NotImplementedError

    def ended(self, t: float, speed: float) -> bool:
        if self._stopping(t) and speed < self._stop_speed:
            self.timeline.record("stop", t)
            return True
        return False

    def events(self) -> dict[str, float | None]:
        return dict(self.timeline.times)

    def summary(self) -> dict:
        out = {"procedure": self.name, "events_s": self.events()}
        if self.pilot is not None:
            out["pilot"] = self.sc.pilot.model_dump()
        return out


class ScheduledRto(_Rto):
    """The paper's RTO: cuts at fixed times, autobrake on the thrust fall (see module docstring)."""

    name = "scheduled"

    def __init__(self, scenario: Scenario, pilot: GroundPilot | None = None):
        super().__init__(scenario, pilot)
        self._first_cut = min(scenario.engines.cut_times_s)
        self._t = 0.0  # the last step's time: a cut scheduled after it has not happened

    def bind(self, aircraft, gear, t0: float) -> None:
        super().bind(aircraft, gear, t0)
        e, engines, tl = self.sc.engines, self.engines, self.timeline
        for i, cut in enumerate(engines.cuts):
            tl.schedule("throttles_idle" if cut.to_idle else "engine_failure", cut.time_s,
                        lambda at, i=i: engines.cut_due(i, at))
        if e.spoilers:
            tl.schedule("spoilers", self._first_cut + engines.spoilers_delay_s, _nothing)
        if e.reverser:
            tl.schedule("reversers", self._first_cut + engines.reverser_delay_s, _nothing)

    def step(self, t: float, raw: np.ndarray, speed: float, record: np.ndarray) -> tuple[float, float]:
        self._t = t
        if t >= self.timeline.next_s:
            self.timeline.due(t)
        demand = self.autobrake.update(t, AircraftState.thrust_setting_n(raw, self._n_engines), speed)
        return self._command(t, raw, speed, demand, record)

    def _stopping(self, t: float) -> bool:
        return self.autobrake.engaged_at_s is not None or t >= self._first_cut

    def events(self) -> dict[str, float | None]:
        out = super().events()
        out["brakes"] = onset = self.autobrake.engaged_at_s
        reached = [c for c in self.cut_times_s() if c is not None]
        out["first_action"] = min([*reached, *([onset] if onset is not None else [])], default=None)
        return out

    def cut_times_s(self) -> list[float | None]:
        """Each engine's cut time; None for a cut scheduled after the end of the run (not reached)."""
        return [c.time_s if c.time_s <= self._t else None for c in self.engines.cuts]


class FarRto(_Rto):
    """FAR 25.109 / AC 25-7 RTO triggered by speed, with or without an engine failure (module docstring)."""

    name = "rto"

    def __init__(self, scenario: Scenario, pilot: GroundPilot | None = None):
        super().__init__(scenario, pilot)
        self.p = scenario.procedure
        e = scenario.engines
        if e.reverser or e.spoilers:   # the automaton's own timing would act at the procedure's cuts too
            raise ScenarioError(f"scenario {scenario.name}: engines.reverser / engines.spoilers belong to procedure.kind = "
                                "'scheduled'; with 'rto' use procedure.reversers and procedure.ground_spoilers")
        self._failed: int | None = None
        self._trigger_mps = self.p.v_ef_mps if self.p.engine_failure != "none" else self.p.v1_mps
        self._brake, self._speed = 0.0, 0.0
        self._v_cas: dict[str, float] = {}
        self.spoilers = GroundSpoilers(self.p.ground_spoilers, self.p.spoiler_arm_speed_mps, self.p.spoiler_extension_s)

    def bind(self, aircraft, gear, t0: float) -> None:
        super().bind(aircraft, gear, t0)
        if self.p.engine_failure != "none":
            self._failed = self.engines.critical(self.p.engine_failure)
        self.engines.take_off_thrust()   # the procedure cuts the engines, not the scenario's cut times
        self.engines.select_reversers(self.p.reversers)
        self._cas = self.props.node("velocities/vc-fps")
        self._spoiler = self.props.node("fcs/spoiler-cmd-norm")
        self._spoiler.set_double_value(0.0)

    def step(self, t: float, raw: np.ndarray, speed: float, record: np.ndarray) -> tuple[float, float]:
        self._speed = speed
        if self._trigger_mps is not None:
            self._watch_speed(t)
        if t >= self.timeline.next_s:
            self.timeline.due(t)
        if self.spoilers.deployed_at_s is not None:
            self.timeline.record("spoilers", self.spoilers.deployed_at_s)
            self._spoiler.set_double_value(self.spoilers.position(t))
        if self.p.braking == "autobrake":   # armed by the throttles at idle, not by the failure's thrust loss
            idle = self.timeline.times["throttles_idle"] is not None
            demand = self.autobrake.update(t, AircraftState.thrust_setting_n(raw, self._n_engines), speed) if idle else 0.0
        else:
            demand = self._brake
        return self._command(t, raw, speed, demand, record)

    def _watch_speed(self, t: float) -> None:
        """Engine failure at V_EF (then the first action after the recognition time), or first action at V1."""
        cas = units.ft_to_m(self._cas.get_double_value())
        if cas < self._trigger_mps:
            return
        self._trigger_mps = None
        if self._failed is not None:
            self._v_cas["v_ef_cas_mps"] = cas
            self.engines.fail(self._failed, t)
            self.timeline.record("engine_failure", t)
            self.timeline.schedule("first_action", t + self.p.recognition_s, self._first_action)
        else:
            self._first_action(t)
            self.timeline.record("first_action", t)

    def _first_action(self, t: float) -> None:
        self._v_cas["v1_cas_mps"] = units.ft_to_m(self._cas.get_double_value())
        p, tl = self.p, self.timeline
        tl.schedule("throttles_idle", t + p.throttles_idle_after_s, self._levers_idle)
        if p.braking == "manual":
            tl.schedule("brakes", t + p.brakes_after_s, self._full_brakes)
        if p.ground_spoilers == "at_time":
            tl.schedule("spoilers", t + p.spoilers_after_s, self.spoilers.deploy)
        if p.reversers:
            tl.schedule("reversers", t + p.throttles_idle_after_s + self.engines.reverser_delay_s,
                        self.engines.reversers_due)

    def crew_actions(self) -> list[str]:
        """The crew's actions to the braking configuration (automatic ones excluded: the A320's armed spoilers,
        the RTO autobrake). The 2 s at V1 covers up to three (AMC 25.101(h)(3)); each further one adds 1 s."""
        p = self.p
        return ["throttles_idle", *(["brakes"] if p.braking == "manual" else []),
                *(["spoilers"] if p.ground_spoilers == "at_time" else []), *(["reversers"] if p.reversers else [])]

    def _levers_idle(self, t: float) -> None:
        """Thrust levers to idle (to reverse with reversers selected): the live engines at idle thrust, and
        the ground-spoiler logic sees the lever move at this step's wheel speed."""
        self.engines.throttles_idle(t)
        self.spoilers.condition(t, self._speed, True, self.p.reversers)

    def _full_brakes(self, t: float) -> None:
        self._brake = 1.0

    def _stopping(self, t: float) -> bool:
        return self.timeline.times["first_action"] is not None

    def events(self) -> dict[str, float | None]:
        out = super().events()
        if self.p.braking == "autobrake":
            out["brakes"] = self.autobrake.engaged_at_s
        return out

    def cut_times_s(self) -> list[float]:
        return [c for c in self.engines.cut_at_s if c is not None]

    def summary(self) -> dict:
        out = super().summary()
        out.update(self._v_cas)
        out["ground_spoilers"] = self.spoilers.summary()
        out["crew_actions"] = actions = self.crew_actions()
        out["crew_action_allowance_s"] = float(max(len(actions) - 3, 0))   # AMC 25.101(h)(3): 1 s per action beyond the third
        out["reverse_thrust_selected"] = self.p.reversers
        out["reverse_thrust_credited"] = self.p.reversers and self.sc.runway.surface != "dry"  # FAR 25.109(f)
        return out


def _nothing(t: float) -> None:
    """An event without a command of the procedure's own (the automaton acts at that time by itself)."""
