"""The ground-roll pilot: keeps the aircraft on the runway centreline with pedals and tiller.

A pursuit (look-ahead) law, as in driver models: the pilot aims at the centreline point a preview
distance L = max(V·T_p, L_min) ahead and turns the nose towards it, damping with the yaw rate:

    ψ_aim = −atan2(y, L)                      heading of the line to the aim point (runway frame), rad
    e     = ψ_aim − ψ_e                       pursuit error, rad
    u     = K_ψ·e + K_I·∫e dt − K_r·r          lateral order, + right, -
    y cross-track of the CG (+ right of the centreline), ψ_e = ψ − ψ_runway (wrapped), r yaw rate.

The integral is the pilot's trim of a steady yaw moment (an engine out, a crosswind): without it the
pursuit law holds a steady moment only with a steady error, y = −u_0 L / K_ψ (u_0 the pedal the
moment needs; 0.5 pedal at L = 240 m, K_ψ = 8: 15 m off the centreline). It is the low-frequency
lag-lead (integral) equalisation of McRuer's precision model of the human operator (McRuer & Krendel,
AGARDograph 188, 1974), which a pilot adopts on a controlled element with a steady disturbance.
Anti-windup: the integral's share K_I·∫e is held within ±pedal_limit, and it does not grow while
the limbs are saturated (|x| ≥ pedal_limit) in the direction the error pushes, nor while the
proportional order alone is (|K_ψ e| ≥ pedal_limit: a large correction is flown, not trimmed) —
conditional integration: after a rudder-limited phase the pilot does not overshoot the centreline.

Crossover gains (optional, ``pilot.crossover_rad_s`` = ω_c): McRuer's crossover model — the human
operator adapts his gain so that the open loop near crossover is ω_c e^{−τ s}/s whatever the
controlled element. On the yaw-acceleration element a_ψ/s² (a_ψ = (N_δ/q̄)·q̄/I_zz per unit pedal,
N_δ/q̄ the rudder power derived by JSBSim, fdm/derived.py) the law above is a lead K_r (s + K_ψ/K_r)
with crossover ω_c ≈ K_r a_ψ, so the pilot scales K_ψ, K_I and K_r by
    g = 1 + w(V) (clip(ω_c / (K_r a_ψ), 1, crossover_gain_max) − 1)     every step (q̄ = aero/qbar-psf)
(lead and integral time kept). The rudder is the effector only where the pedals' nose-wheel
steering has faded: w(V) rises linearly from 0 at crossover_from_mps to 1 at crossover_full_mps
(defaults: the A320 pedal steering's 40 kt and 130 kt, components/data/steering); below, the fixed
gains, which suit the steering-dominated low speeds; g at most crossover_gain_max, the operator's
gain range. With the fixed gains gp_a320's yaw
loop crosses over at only K_r a_ψ = 0.63 rad/s at 60 m/s (docs/takeoff_bfl.md).

The order reaches the limbs after the reaction time τ (pure delay) and a neuromuscular lag τ_n
(first order, implicit step x ← (x + u·dt/τ_n)/(1 + dt/τ_n)). The limb position x drives:
    pedals  = clip(x, ±pedal_limit)  → nose-wheel steering through the steering system's speed-
              scheduled pedal authority, and the rudder: δ_r = δ_r,fixed − pedals·δ_r,max (JSBSim
              sign + trailing edge left; full pedal = full rudder);
    tiller  = clip(k_t·x, ±tiller_limit) below tiller_below_mps (the tiller's own speed schedule
              fades it further), else 0;
    optional differential braking: the brake on the side away from the turn is released by
              k_db·|pedals| of the demand.

Written in Python inside the procedure layer, not as a JSBSim <system>: its inputs are already in the
run's per-step state row, its outputs are the steering system's orders in the compiled steering row
(gear_modes/detailed.py) and the brake demand the loop hands the gear — a JSBSim system would need
property round trips both ways for the same ten multiplications. Cost: about 5 µs per step
(docs/procedures.md).
"""
from __future__ import annotations

import math
from collections import deque

import numpy as np

from gear_plugin import units
from gear_plugin.fdm.derived import derive
from gear_plugin.fdm.state import E, N, PSI
from gear_plugin.scenario import Scenario, ScenarioError


class GroundPilot:
    """Centreline and heading tracking for the ground roll (see module docstring)."""

    CHANNELS = ["pilot_pedals", "pilot_tiller", "rudder_deg"]

    def __init__(self, scenario: Scenario):
        self.sc, self.p = scenario, scenario.pilot
        dt = 1.0 / scenario.simulation.rate_hz
        self._dt, self._lag = dt, dt / scenario.pilot.neuromuscular_s
        self._delay: deque[float] = deque([0.0] * max(round(scenario.pilot.reaction_s / dt), 1),
                                          maxlen=max(round(scenario.pilot.reaction_s / dt), 1))
        self._x, self._integral = 0.0, 0.0
        self._psi_rwy = math.radians(scenario.runway.heading_deg)

    def bind(self, aircraft, gear) -> None:
        if not hasattr(gear, "set_steering_orders"):
            raise ScenarioError(f"scenario {self.sc.name}: pilot.mode = on steers through the steering system; "
                                f"needs gear.model = 'detailed' (is '{self.sc.gear.model}')")
        self._gear, self._props = gear, aircraft.props
        self.rudder_max_deg, self.rudder_max_source = rudder_limit_deg(self.sc, aircraft.props)
        self._rudder = aircraft.props.node("fcs/rudder-cmd-norm")
        self._r = aircraft.props.node("velocities/r-rad_sec")
        self._frame = aircraft.runway
        self._rudder_fixed = self.sc.controls.rudder_deg / self.rudder_max_deg
        self._gain = 1.0
        if self.p.crossover_rad_s is not None:   # rudder yaw acceleration per pedal and per psf, rad/s² / psf
            izz = aircraft.props.get("inertia/izz-slugs_ft2") * units.SLUG_FT2
            self._yaw_per_psf = derive(self.sc).rudder_yaw_m3 * (units.LBF / units.FT ** 2) / izz
            self._qbar = aircraft.props.node("aero/qbar-psf")

    def channel_names(self) -> list[str]:
        return list(self.CHANNELS)

    def error(self, cross_m: float, heading_err_rad: float, speed_mps: float) -> float:
        """The pursuit error e = ψ_aim − ψ_e, rad."""
        p = self.p
        return -math.atan2(cross_m, max(speed_mps * p.preview_s, p.preview_min_m)) - heading_err_rad

    def order(self, cross_m: float, heading_err_rad: float, yaw_rate_rad_s: float, speed_mps: float) -> float:
        """The lateral order u (+ right, -) of the pursuit law with the integral so far, before delay and lag."""
        return self._order(self.error(cross_m, heading_err_rad, speed_mps), yaw_rate_rad_s)

    def _order(self, e: float, yaw_rate_rad_s: float) -> float:
        p = self.p
        return self._gain * (p.heading_gain * e + p.heading_integral_gain * self._integral - p.yaw_rate_gain * yaw_rate_rad_s)

    def _crossover_gain(self, speed_mps: float) -> float:
        """g of the crossover gains (module docstring), -."""
        p = self.p
        w = min(max((speed_mps - p.crossover_from_mps) / (p.crossover_full_mps - p.crossover_from_mps), 0.0), 1.0)
        if w == 0.0:
            return 1.0
        a = self._yaw_per_psf * self._qbar.get_double_value()
        g = p.crossover_gain_max if a * p.yaw_rate_gain * p.crossover_gain_max <= p.crossover_rad_s else \
            max(1.0, p.crossover_rad_s / (p.yaw_rate_gain * a))
        return 1.0 + w * (g - 1.0)

    def _integrate(self, e: float) -> None:
        """∫e dt with the anti-windup of the module docstring."""
        p = self.p
        if p.heading_integral_gain == 0.0 or abs(self._gain * p.heading_gain * e) >= p.pedal_limit or (
                abs(self._x) >= p.pedal_limit and e * self._x > 0.0):
            return
        bound = p.pedal_limit / (self._gain * p.heading_integral_gain)
        self._integral = min(max(self._integral + e * self._dt, -bound), bound)

    def step(self, t: float, raw: np.ndarray, speed: float, demand: float, record: np.ndarray) -> tuple[float, float]:
        """Set pedals, tiller and rudder for the next step; return the (left, right) brake demand."""
        p = self.p
        _, cross = self._frame.along_cross(units.ft_to_m(raw[N]), units.ft_to_m(raw[E]))
        psi_e = math.remainder(raw[PSI] - self._psi_rwy, math.tau)
        e = self.error(cross, psi_e, speed)
        if p.crossover_rad_s is not None:
            self._gain = self._crossover_gain(speed)
        u = self._order(e, self._r.get_double_value())
        self._integrate(e)
        delayed = self._delay[0]
        self._delay.append(u)
        self._x = (self._x + delayed * self._lag) / (1.0 + self._lag)
        pedals = min(max(self._x, -p.pedal_limit), p.pedal_limit)
        tiller = min(max(p.tiller_gain * self._x, -p.tiller_limit), p.tiller_limit) if speed < p.tiller_below_mps else 0.0
        self._gear.set_steering_orders(tiller, pedals)
        rudder = min(max(self._rudder_fixed - pedals, -1.0), 1.0)
        self._rudder.set_double_value(rudder)
        record[0], record[1], record[2] = pedals, tiller, rudder * self.rudder_max_deg
        release = p.differential_braking * abs(pedals) * demand
        if pedals > 0.0:
            return demand - release, demand   # turning right: release the left brake
        return demand, demand - release


def rudder_limit_deg(scenario: Scenario, props) -> tuple[float, str]:
    """Full rudder deflection at full pedal, deg, and where it comes from: the aircraft's property
    gp/rudder-max-deg (systems/gp_controls.xml) if it has one, else derived from its flight control
    system by JSBSim (fdm/derived.py)."""
    if props.has("gp/rudder-max-deg"):
        return props.get("gp/rudder-max-deg"), "aircraft property gp/rudder-max-deg"
    return derive(scenario).rudder_max_deg, "derived: fcs/rudder-pos-rad at fcs/rudder-cmd-norm = ±1 (fdm/derived.py)"


def pilot_on(scenario: Scenario) -> bool:
    """pilot.mode: on, off, or auto = on in the FAR procedures, off in the paper's scheduled one."""
    mode = scenario.pilot.mode
    return mode == "on" or (mode == "auto" and scenario.procedure.kind != "scheduled")

