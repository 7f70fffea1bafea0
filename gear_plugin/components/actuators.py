"""Brake actuators: motor current (A) in, clamp force on the brake stack (N) out.

All models share one interface (:class:`Actuator`) so that they are interchangeable in a wheel
station, as in the paper ("EMA and EHA have current as input and force as output"):

* ``ema``       electro-mechanical: motor -> gear train -> ball screw -> ram -> stack.
* ``eha``       electro-hydrostatic: motor -> fixed-displacement pump -> piston chamber -> stack.
* ``hydraulic`` conventional: pressure-control servo valve (current) fed from the aircraft supply
                -> line and piston chamber -> stack.

Common contact law (all models): the rams/pistons first take up the running clearance ``g``; after
contact the stack (discs, torque tube, housing) is a linear spring,

    F_clamp = k_stack · max(x − g, 0)                                   [N]

with x the ram/piston travel (m). Derivations of the parameter values and of the time constants
are in ``docs/brakes_actuators.md``.

Drive model (EMA, EHA; a documented choice): the motor inverter runs a fast current loop
(bandwidth ≳ 1 kHz, so the electrical time constant L/R ≈ 1 ms is not resolved) and the motor
torque is k_t·i_m with the phase current

    i_m = clip(i_cmd − K_ω·ω_m, −i_max, +i_max)                         [A]

K_ω (A·s/rad) is the drive's resolver speed feedback ("active damping"); it vanishes at standstill,
so it does not change any steady force, and it is sized so that the stack contact mode is critically
damped. Without it the current-driven rotor on the stiff stack is a lightly damped oscillator.

Parameters are declared once per model (``Parameters``: unit, bounds, meaning). Kernels (gear_plugin.jit, slots in components/_station_code.py):
each model's step is one function ``_<model>_step(p, s, current_a, dt) -> force_n`` over its
parameter vector ``p`` (``kernel_parameters()``, read by name through the model's layout, e.g.
``p[EmaP.screw_lead]``) and its state array ``s`` (named by the state layout, e.g. ``s[EmaS.theta]``;
the model's state attributes are views of ``s``); ``step`` calls it, a compiled wheel station compiles it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum
from typing import ClassVar

import numpy as np

from gear_plugin.components.base import Component, ComponentError, register
from gear_plugin.components.params import Param, Parameters, layout, vector
from gear_plugin.jit import kernel, state_field

TWO_PI = 2.0 * math.pi
# RK4 is run with internal steps h <= RK4_STEP_FRACTION / |λ|max (λ: fastest linear eigenvalue
# bound of the model, computed from its parameters), i.e. well inside RK4's stability region.
RK4_STEP_FRACTION = 0.2
ROOT_TOLERANCE_PA = 1e-3   # pressure root bracket width of the hydraulic implicit step


# the motor drive of the EMA and the EHA
_DRIVE = {
    "max_current_a": Param("A", "i_max, rated current (the command is clipped to ±i_max)", gt=0),
    "torque_constant": Param("N*m/A", "k_t, motor torque per phase current", gt=0),
    "rotor_inertia": Param("kg*m^2", "J, rotating inertia at the motor shaft", gt=0),
    "viscous_friction": Param("N*m*s/rad", "b, viscous loss at the motor shaft", ge=0),
    "damping_gain": Param("A*s/rad", "K_ω, drive speed feedback (active damping)", ge=0),
}


@kernel
def _rk4(rhs, limit, p, current_a, y0, y1, dt, h_max):
    """(y0, y1) after dt: n = ⌈dt/h_max⌉ classical Runge-Kutta steps of y' = rhs(p, i, y0, y1) with the
    current i held, each followed by the (idempotent) end stops ``limit(p, y0, y1)``.
    At an equilibrium (both slopes exactly 0 at the start of a step) every later stage and step
    returns the same state, so the loop ends there with the identical result."""
    n = _n_substeps(dt, h_max)
    h = dt / n
    for _ in range(n):
        a0, a1 = rhs(p, current_a, y0, y1)
        if a0 == 0.0 and a1 == 0.0:
            break
        b0, b1 = rhs(p, current_a, y0 + 0.5 * h * a0, y1 + 0.5 * h * a1)
        c0, c1 = rhs(p, current_a, y0 + 0.5 * h * b0, y1 + 0.5 * h * b1)
        d0, d1 = rhs(p, current_a, y0 + h * c0, y1 + h * c1)
        y0, y1 = limit(p, y0 + h / 6.0 * (a0 + 2.0 * b0 + 2.0 * c0 + d0), y1 + h / 6.0 * (a1 + 2.0 * b1 + 2.0 * c1 + d1))
    return y0, y1


@kernel
def _drive_torque(k_t, k_omega, i_max, i_cmd, omega):
    """Current-commanded motor torque with speed-feedback damping and current limit:
    T_m = k_t · clip(i_cmd − K_ω ω, −i_max, i_max), N·m."""
    i_m = min(max(i_cmd - k_omega * omega, -i_max), i_max)
    return k_t * i_m


@kernel
def _n_substeps(dt, h_max):
    """Number of equal steps no longer than h_max in dt."""
    return max(1, int(math.ceil(dt / h_max)))


def _substeps(dt: float, h_max: float) -> tuple[int, float]:
    """Split dt into n equal steps no longer than h_max."""
    if not (dt >= 0.0 and math.isfinite(dt)):
        raise ComponentError(f"actuator step: dt = {dt!r}; allowed: finite, >= 0")
    n = _n_substeps(dt, h_max)
    return n, dt / n


class _KernelActuator(Component):
    """Parameter vector (``Component.kernel_parameters``), state array (layout ``STATE``) and ``step``
    through the model's kernel."""

    STATE: ClassVar[type[IntEnum]]

    def _init_kernel(self) -> None:
        self._pv = self.kernel_parameters()
        self._s = np.zeros(len(self.STATE))


    @property
    def max_current_a(self) -> float:
        return self.p["max_current_a"]

    def step(self, current_a: float, dt: float) -> float:
        _substeps(dt, self._h_max)   # validates dt
        return type(self).KERNELS["step"](self._pv, self._s, current_a, dt)


_EMA = Parameters({
    **_DRIVE,
    "gear_ratio": Param("1", "N, gear train reduction motor -> screw", gt=0),
    "screw_lead": Param("m", "ball-screw lead (ram travel per screw turn)", gt=0),
    "transmission_efficiency": Param("1", "η, gear × screw efficiency", gt=0, le=1),
    "n_units": Param("1", "n, identical EMAs on the brake", ge=1, integer=True),
    "stack_stiffness": Param("N/m", "k_stack, heat-sink stack (discs, torque tube, housing)", gt=0),
    "running_clearance": Param("m", "g, ram travel before stack contact", ge=0),
    "max_force": Param("N", "F_max, clamp force at the ram over-travel stop", gt=0),
})
# derived: r ram m per motor rad, k_unit stack per unit, θ at contact and at the stop, 1/J, the
# reflected stack stiffness K = k_unit·r²/η (reflected_stiffness), RK4 step bound
EmaP = layout("EmaP", _EMA, "r", "k_unit", "theta_gap", "theta_stop", "inv_inertia", "k_reflected", "h_max")
EmaS = layout("EmaS", "theta", "omega", "force_n")


@kernel
def _ema_rhs(p, current_a, theta, omega):
    k_t, inv_j, b_v = p[EmaP.torque_constant], p[EmaP.inv_inertia], p[EmaP.viscous_friction]
    k_w, i_max = p[EmaP.damping_gain], p[EmaP.max_current_a]
    t_load = p[EmaP.k_reflected] * max(theta - p[EmaP.theta_gap], 0.0)
    return omega, (_drive_torque(k_t, k_w, i_max, current_a, omega) - b_v * omega - t_load) * inv_j


@kernel
def _ema_stops(p, theta, omega):
    """Ram end stops: fully retracted (θ = 0) and θ_stop, where the motor stops."""
    if theta <= 0.0 and omega <= 0.0:
        return 0.0, 0.0
    if theta >= p[EmaP.theta_stop] and omega >= 0.0:
        return p[EmaP.theta_stop], 0.0
    return theta, omega


@kernel
def _ema_step(p, s, current_a, dt):
    theta, omega = _rk4(_ema_rhs, _ema_stops, p, current_a, float(s[EmaS.theta]), float(s[EmaS.omega]), dt,
                        p[EmaP.h_max])
    force = p[EmaP.n_units] * (p[EmaP.k_unit] * p[EmaP.r] * max(theta - p[EmaP.theta_gap], 0.0))
    s[EmaS.theta], s[EmaS.omega], s[EmaS.force_n] = theta, omega, force
    return force


@register("actuator", "ema")
class ElectroMechanicalActuator(_KernelActuator):
    """n identical EMAs on one brake, each receiving the same current command.

    State per unit: motor angle θ (rad, 0 = ram fully retracted) and speed ω (rad/s).
    Ram travel x = θ·lead/(2π·N) (m); per-unit stack force f = (k_stack/n)·max(x − g, 0).

        J·dω/dt = T_m − b·ω − f·lead/(2π·N·η)                          [N·m]

    (η = gear × screw efficiency, applied as a constant reflection factor in both directions.)
    End stops: x ∈ [0, g + F_max/k_stack] (fully retracted / ram over-travel stop); at a stop the
    rotor is held (ω = 0). Steady clamp force (ω = 0, no stop):

        F = n · k_t · i · N · η · 2π / lead                              [N]

    Linearised contact mode: J θ'' + (b + k_t K_ω) θ' + K θ = k_t i with
    K = (k_stack/n)·(lead/(2πN))²/η; ω_n = √(K/J), ζ = (b + k_t K_ω)/(2√(KJ)).
    """

    PARAMETERS = _EMA
    LAYOUT, STATE = EmaP, EmaS

    def __init__(self, parameters):
        super().__init__(parameters)
        p = self.p
        n = p["n_units"]
        self._r = p["screw_lead"] / (TWO_PI * p["gear_ratio"])      # ram m per motor rad
        self._k_unit = p["stack_stiffness"] / n
        self._theta_gap = p["running_clearance"] / self._r
        self._theta_stop = (p["running_clearance"] + p["max_force"] / p["stack_stiffness"]) / self._r
        self._h_max = RK4_STEP_FRACTION / (self.total_damping() / p["rotor_inertia"] + self.natural_frequency())
        self._init_kernel()
        self.reset()

    KERNELS = {"step": _ema_step}
    theta = state_field(EmaS.theta, doc="motor angle θ, rad")
    omega = state_field(EmaS.omega, doc="motor speed ω, rad/s")
    force_n = state_field(EmaS.force_n, doc="clamp force, N")

    def derived(self) -> dict[str, float]:
        return {"r": self._r, "k_unit": self._k_unit, "theta_gap": self._theta_gap, "theta_stop": self._theta_stop,
                "inv_inertia": 1.0 / self.p["rotor_inertia"], "k_reflected": self.reflected_stiffness(),
                "h_max": self._h_max}

    def reflected_stiffness(self) -> float:
        """K = (k_stack/n)·(lead/(2πN))²/η, N·m/rad: the stack seen at the motor shaft."""
        return self._k_unit * self._r**2 / self.p["transmission_efficiency"]

    def total_damping(self) -> float:
        """b + k_t·K_ω, N·m·s/rad."""
        return self.p["viscous_friction"] + self.p["torque_constant"] * self.p["damping_gain"]

    def natural_frequency(self) -> float:
        """ω_n = √(K/J) of the stack contact mode, rad/s."""
        return math.sqrt(self.reflected_stiffness() / self.p["rotor_inertia"])

    def steady_force(self, current_a: float) -> float:
        """F = n·k_t·i·N·η·2π/lead (N), current clipped to [0, i_max], force to max_force."""
        p = self.p
        i = min(max(current_a, 0.0), p["max_current_a"])
        f = p["n_units"] * p["torque_constant"] * i * p["transmission_efficiency"] / self._r
        return min(f, p["max_force"])

    def reset(self) -> None:
        self.theta, self.omega, self.force_n = 0.0, 0.0, 0.0


_PISTON = {
    "piston_area": Param("m^2", "A, total piston area of the brake housing", gt=0),
    "chamber_volume": Param("m^3", "V0, oil volume under pressure at contact", gt=0),
    "bulk_modulus": Param("Pa", "β, effective bulk modulus of oil and lines", gt=0),
    "return_spring_preload": Param("N", "F0, return-spring preload", ge=0),
    "return_spring_stiffness": Param("N/m", "k_r, return-spring stiffness", gt=0),
    "stack_stiffness": Param("N/m", "k_s, heat-sink stack stiffness", gt=0),
    "running_clearance": Param("m", "g, piston travel before stack contact", ge=0),
}
# the piston kernels read the first seven entries of a vector whose layout starts with PistonP
PistonP = layout("PistonP", "piston_area", "return_spring_preload", "return_spring_stiffness", "stack_stiffness",
                 "running_clearance", "chamber_volume", "bulk_modulus")


@kernel
def _piston_travel(p, pres):
    area, preload = p[PistonP.piston_area], p[PistonP.return_spring_preload]
    k_return, k_stack, gap = p[PistonP.return_spring_stiffness], p[PistonP.stack_stiffness], \
        p[PistonP.running_clearance]
    f = pres * area - preload
    if f <= 0.0:
        return 0.0
    if f <= k_return * gap:
        return f / k_return
    return gap + (f - k_return * gap) / (k_return + k_stack)


@kernel
def _piston_clamp_force(p, pres):
    return p[PistonP.stack_stiffness] * max(_piston_travel(p, pres) - p[PistonP.running_clearance], 0.0)


@kernel
def _piston_stored_volume(p, pres):
    return pres * p[PistonP.chamber_volume] / p[PistonP.bulk_modulus] + p[PistonP.piston_area] * _piston_travel(p, pres)


@kernel
def _piston_range(p, pres):
    """Where the pistons are at pressure ``pres``: 0 free (p·A ≤ F0), 1 on the return springs
    (p·A − F0 ≤ k_r·g), 2 against the stack."""
    f = pres * p[PistonP.piston_area] - p[PistonP.return_spring_preload]
    if f <= 0.0:
        return 0
    if f <= p[PistonP.return_spring_stiffness] * p[PistonP.running_clearance]:
        return 1
    return 2


@kernel
def _piston_compliance(p, pres):
    area, k_return = p[PistonP.piston_area], p[PistonP.return_spring_stiffness]
    stiffness = (math.inf, k_return, k_return + p[PistonP.stack_stiffness])[_piston_range(p, pres)]
    return p[PistonP.chamber_volume] / p[PistonP.bulk_modulus] + area * area / stiffness


@dataclass(frozen=True)
class _BrakePiston:
    """Massless brake pistons against return springs and the stack (static balance at every p).

        p·A = F0 + k_r·x + k_s·max(x − g, 0)      (x = 0 while p·A ≤ F0)
        F_clamp = k_s·max(x − g, 0)

    Oil stored under pressure: W(p) = p·V0/β + A·x(p)  (m³), compliance C = dW/dp.
    """

    area: float
    preload: float
    k_return: float
    k_stack: float
    gap: float
    volume: float
    bulk_modulus: float

    def vector(self) -> list[float]:
        """The piston kernels' parameters (layout PistonP)."""
        return vector(PistonP, {"piston_area": self.area, "return_spring_preload": self.preload,
                                "return_spring_stiffness": self.k_return, "stack_stiffness": self.k_stack,
                                "running_clearance": self.gap, "chamber_volume": self.volume,
                                "bulk_modulus": self.bulk_modulus})

    def travel(self, p: float) -> float:
        return _piston_travel(self.vector(), p)

    def clamp_force(self, p: float) -> float:
        return _piston_clamp_force(self.vector(), p)

    def compliance(self, p: float) -> float:
        return _piston_compliance(self.vector(), p)

    def contact_compliance(self) -> float:
        """C after contact: V0/β + A²/(k_r + k_s), m³/Pa."""
        return self.volume / self.bulk_modulus + self.area**2 / (self.k_return + self.k_stack)


def _make_piston(comp: Component) -> _BrakePiston:
    p = comp.p
    return _BrakePiston(p["piston_area"], p["return_spring_preload"], p["return_spring_stiffness"],
                        p["stack_stiffness"], p["running_clearance"], p["chamber_volume"], p["bulk_modulus"])


_EHA = Parameters({
    **_DRIVE,
    "pump_displacement": Param("m^3/rev", "D, fixed pump displacement", gt=0),
    "pump_efficiency": Param("1", "η_p, pump mechanical (torque) efficiency", gt=0, le=1),
    "leakage_coefficient": Param("m^3/(s*Pa)", "C_L, laminar internal leakage per pressure", ge=0),
    "relief_pressure": Param("Pa", "p_relief, relief-valve pressure", gt=0),
    **_PISTON,
})
# derived: q = D/(2π) in m³/rad, 1/J, q/η_p, 1/C of the three piston ranges (_eha_inverse_compliance),
# RK4 step bound; the reciprocals keep the divisions out of the RK4 stages (the three 1/C consecutive,
# indexed by _piston_range)
EhaP = layout("EhaP", PistonP, _EHA, "q", "inv_inertia", "torque_per_pa", "inv_c_free", "inv_c_return",
              "inv_c_contact", "h_max")
EhaS = layout("EhaS", "omega", "pressure_pa", "force_n")


@kernel
def _eha_inverse_compliance(p, pres):
    """1/C(p), Pa/m³, of :func:`_piston_compliance` from the precomputed reciprocals of its three ranges."""
    return p[EhaP.inv_c_free + _piston_range(p, pres)]


@kernel
def _eha_rhs(p, current_a, omega, pres):
    i_max, k_t, inv_j = p[EhaP.max_current_a], p[EhaP.torque_constant], p[EhaP.inv_inertia]
    b_v, k_w = p[EhaP.viscous_friction], p[EhaP.damping_gain]
    c_l, q = p[EhaP.leakage_coefficient], p[EhaP.q]
    domega = (_drive_torque(k_t, k_w, i_max, current_a, omega) - b_v * omega - pres * p[EhaP.torque_per_pa]) * inv_j
    return domega, (q * omega - c_l * pres) * _eha_inverse_compliance(p, pres)


@kernel
def _eha_relief(p, omega, pres):
    """0 ≤ p ≤ p_relief (replenishing check valve, relief valve)."""
    return omega, min(max(pres, 0.0), p[EhaP.relief_pressure])


@kernel
def _eha_step(p, s, current_a, dt):
    omega, pres = _rk4(_eha_rhs, _eha_relief, p, current_a, float(s[EhaS.omega]), float(s[EhaS.pressure_pa]), dt,
                       p[EhaP.h_max])
    force = _piston_clamp_force(p, pres)
    s[EhaS.omega], s[EhaS.pressure_pa], s[EhaS.force_n] = omega, pres, force
    return force


@register("actuator", "eha")
class ElectroHydrostaticActuator(_KernelActuator):
    """Motor -> fixed-displacement pump -> brake piston chamber (closed circuit, local to the brake).

    States: motor/pump speed ω (rad/s), chamber pressure p (Pa, gauge over the reservoir).
    q = D/(2π) (m³/rad):

        J·dω/dt  = T_m − b·ω − p·q/η_p                                  [N·m]
        C(p)·dp/dt = q·ω − C_L·p                                        [m³/s]

    0 ≤ p ≤ p_relief (replenishing check valve / ideal relief valve); clamp force from
    :class:`_BrakePiston`. Steady state (ω_ss = C_L p/q feeds the leakage):

        p_ss = k_t·i / (q/η_p + (b + k_t K_ω)·C_L/q)  ≈ 2π·η_p·k_t·i/D,   F ≈ p_ss·A − F0 − k_r·x
    """

    PARAMETERS = _EHA
    LAYOUT, STATE = EhaP, EhaS
    OPTIONAL_OUTPUTS = ("pressure_pa",)

    def __init__(self, parameters):
        super().__init__(parameters)
        eta = self.p["pump_efficiency"]
        self.piston = _make_piston(self)
        p = self.p
        self._q = p["pump_displacement"] / TWO_PI
        c_min = p["chamber_volume"] / p["bulk_modulus"]
        rate = (self.total_damping() / p["rotor_inertia"] + p["leakage_coefficient"] / c_min
                + math.sqrt(self._q**2 / (eta * p["rotor_inertia"] * c_min)))
        self._h_max = RK4_STEP_FRACTION / rate
        self._init_kernel()
        self.reset()

    KERNELS = {"step": _eha_step}
    omega = state_field(EhaS.omega, doc="motor/pump speed ω, rad/s")
    pressure_pa = state_field(EhaS.pressure_pa, doc="chamber pressure, Pa")
    force_n = state_field(EhaS.force_n, doc="clamp force, N")

    def derived(self) -> dict[str, float]:
        p, piston = self.p, self.piston
        free = piston.volume / piston.bulk_modulus
        return {"q": self._q, "inv_inertia": 1.0 / p["rotor_inertia"], "torque_per_pa": self._q / p["pump_efficiency"],
                "inv_c_free": 1.0 / free, "inv_c_return": 1.0 / (free + piston.area ** 2 / piston.k_return),
                "inv_c_contact": 1.0 / piston.contact_compliance(), "h_max": self._h_max}

    def total_damping(self) -> float:
        """b + k_t·K_ω, N·m·s/rad."""
        return self.p["viscous_friction"] + self.p["torque_constant"] * self.p["damping_gain"]

    def reflected_stiffness(self) -> float:
        """K = q²/(η_p·C_contact), N·m/rad: oil column + stack seen at the motor shaft."""
        return self._q**2 / (self.p["pump_efficiency"] * self.piston.contact_compliance())

    def natural_frequency(self) -> float:
        """ω_n = √(K/J) of the pressurised contact mode, rad/s."""
        return math.sqrt(self.reflected_stiffness() / self.p["rotor_inertia"])

    def steady_pressure(self, current_a: float) -> float:
        """p_ss = k_t i / (q/η_p + (b + k_t K_ω) C_L / q), limited to [0, p_relief]."""
        p = self.p
        i = min(max(current_a, 0.0), p["max_current_a"])
        denom = self._q / p["pump_efficiency"] + self.total_damping() * p["leakage_coefficient"] / self._q
        return min(p["torque_constant"] * i / denom, p["relief_pressure"])

    def steady_force(self, current_a: float) -> float:
        return self.piston.clamp_force(self.steady_pressure(current_a))

    def reset(self) -> None:
        self.omega, self.pressure_pa, self.force_n = 0.0, 0.0, 0.0


_HYDRAULIC = Parameters({
    "max_current_a": Param("A", "i_max, servo-valve rated current (full spool opening)", gt=0),
    "supply_pressure": Param("Pa", "p_s, aircraft hydraulic supply pressure", gt=0),
    "fluid_density": Param("kg/m^3", "ρ, hydraulic fluid density", gt=0),
    "discharge_coefficient": Param("1", "C_d, valve orifice discharge coefficient", gt=0, le=1),
    "valve_max_area": Param("m^2", "A_v, valve orifice area at full opening", gt=0),
    **_PISTON,
})
# derived: flow gain C_d·A_v·√(2/ρ), backward-Euler step bound
HydraulicP = layout("HydraulicP", PistonP, _HYDRAULIC, "flow_gain", "h_max")
HydraulicS = layout("HydraulicS", "pressure_pa", "force_n")


@kernel
def _hydraulic_flow(p, u_cmd, pres):
    """Valve flow Q(u_cmd, p), m³/s."""
    p_s, flow_gain = p[HydraulicP.supply_pressure], p[HydraulicP.flow_gain]
    u = min(max(u_cmd - pres / p_s, -1.0), 1.0)
    head = p_s - pres if u >= 0.0 else pres
    return flow_gain * u * math.sqrt(max(head, 0.0))


@kernel
def _hydraulic_residual(p, u_cmd, w_k, h, p_next):
    """g(p) = W(p) − W(p_k) − h·Q(p), m³ (increasing in p)."""
    return _piston_stored_volume(p, p_next) - w_k - h * _hydraulic_flow(p, u_cmd, p_next)


@kernel
def _hydraulic_implicit_step(p, u_cmd, pres, h):
    """Backward Euler: the root of g in [0, p_s] by the Illinois method (modified regula falsi),
    falling back to bisection if the secant point is not strictly inside the bracket."""
    p_s = p[HydraulicP.supply_pressure]
    w_k = _piston_stored_volume(p, pres)
    lo, hi = 0.0, p_s
    g_lo, g_hi = _hydraulic_residual(p, u_cmd, w_k, h, lo), _hydraulic_residual(p, u_cmd, w_k, h, hi)
    if g_lo >= 0.0:
        return 0.0
    if g_hi <= 0.0:
        return p_s
    side = 0
    while hi - lo > ROOT_TOLERANCE_PA:
        x = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        if not lo < x < hi:
            x = 0.5 * (lo + hi)
        gx = _hydraulic_residual(p, u_cmd, w_k, h, x)
        if gx < 0.0:
            lo, g_lo = x, gx
            g_hi = 0.5 * g_hi if side == -1 else g_hi
            side = -1
        elif gx > 0.0:
            hi, g_hi = x, gx
            g_lo = 0.5 * g_lo if side == 1 else g_lo
            side = 1
        else:
            return x
    return 0.5 * (lo + hi)


@kernel
def _hydraulic_step(p, s, current_a, dt):
    i_max, h_max = p[HydraulicP.max_current_a], p[HydraulicP.h_max]
    u_cmd = min(max(current_a, -i_max), i_max) / i_max
    n = _n_substeps(dt, h_max)
    h = dt / n
    pres = float(s[HydraulicS.pressure_pa])
    for _ in range(n):
        pres = _hydraulic_implicit_step(p, u_cmd, pres, h)
    force = _piston_clamp_force(p, pres)
    s[HydraulicS.pressure_pa], s[HydraulicS.force_n] = pres, force
    return force


@register("actuator", "hydraulic")
class HydraulicServoActuator(_KernelActuator):
    """Pressure-control servo valve fed by the aircraft hydraulic supply, line, brake pistons.

    Spool opening (pressure feedback on the spool, static spool: its ~100 Hz dynamics are not
    resolved) u = clip(i/i_max − p/p_s, −1, 1). Orifice flow (p gauge over the return line):

        u ≥ 0:  Q = C_d·A_v·u·√(2(p_s − p)/ρ)        (supply -> chamber)
        u < 0:  Q = C_d·A_v·u·√(2p/ρ)                (chamber -> return)
        C(p)·dp/dt = Q

    so p ≤ p_s always and p_ss = p_s·i/i_max; at i_max, F = p_s·A − F0 − k_r·x. Integrated with
    backward Euler on the stored oil volume, W(p_{k+1}) − W(p_k) = h·Q(p_{k+1}) (monotone in p,
    one root in [0, p_s], found by the Illinois method). Linearised at p0 (u = 0): τ = C·p_s / (C_d A_v √(2(p_s − p0)/ρ)).
    """

    PARAMETERS = _HYDRAULIC
    LAYOUT, STATE = HydraulicP, HydraulicS
    OPTIONAL_OUTPUTS = ("pressure_pa",)

    def __init__(self, parameters):
        super().__init__(parameters)
        cd = self.p["discharge_coefficient"]
        self.piston = _make_piston(self)
        p = self.p
        self._flow_gain = cd * p["valve_max_area"] * math.sqrt(2.0 / p["fluid_density"])
        c_min = p["chamber_volume"] / p["bulk_modulus"]
        self._h_max = 0.1 * self.time_constant(0.0, c_min)
        self._init_kernel()
        self.reset()

    KERNELS = {"step": _hydraulic_step}
    pressure_pa = state_field(HydraulicS.pressure_pa, doc="chamber pressure, Pa")
    force_n = state_field(HydraulicS.force_n, doc="clamp force, N")

    def derived(self) -> dict[str, float]:
        return {"flow_gain": self._flow_gain, "h_max": self._h_max}

    def time_constant(self, pressure_pa: float, compliance: float | None = None) -> float:
        """τ = C·p_s/(C_d A_v √(2(p_s − p)/ρ)) at the operating pressure (contact compliance by default), s."""
        c = self.piston.contact_compliance() if compliance is None else compliance
        p_s = self.p["supply_pressure"]
        return c * p_s / (self._flow_gain * math.sqrt(max(p_s - pressure_pa, 0.0)))

    def steady_force(self, current_a: float) -> float:
        p_s, i_max = self.p["supply_pressure"], self.p["max_current_a"]
        return self.piston.clamp_force(p_s * min(max(current_a, 0.0), i_max) / i_max)

    def reset(self) -> None:
        self.pressure_pa, self.force_n = 0.0, 0.0
