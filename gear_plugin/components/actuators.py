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

Kernels (kernels.py): each model's step is one function ``_<model>_step(p, s, current_a, dt) -> force_n``
over its parameter vector ``p`` (``kernel_parameters()``, order written above each kernel) and its
state array ``s`` (the model's state attributes are views of ``s``); ``step`` calls it, a compiled
wheel station compiles it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gear_plugin.components.base import Component, ComponentError, register
from gear_plugin.components.kernels import kernel, state_field

TWO_PI = 2.0 * math.pi
# RK4 is run with internal steps h <= RK4_STEP_FRACTION / |λ|max (λ: fastest linear eigenvalue
# bound of the model, computed from its parameters), i.e. well inside RK4's stability region.
RK4_STEP_FRACTION = 0.2
ROOT_TOLERANCE_PA = 1e-3   # pressure root bracket width of the hydraulic implicit step


class Actuator(Protocol):
    """Brake actuator interface.

    Inputs   current_a   motor (or servo-valve) current command, A; > 0 applies, < 0 releases.
    Outputs  force_n     clamp force on the heat-sink stack, N (≥ 0).
    Methods  reset()                      released, at rest, zero force.
             step(current_a, dt) -> float advance dt seconds with the current held; returns force_n.
    Attribute max_current_a                rated current, A (the command is clipped to ±max_current_a).
    """

    force_n: float

    @property
    def max_current_a(self) -> float: ...

    def reset(self) -> None: ...

    def step(self, current_a: float, dt: float) -> float: ...


def _require(comp: Component, name: str, ok: bool, allowed: str) -> None:
    """Raise ComponentError naming the parameter, its value and the allowed range."""
    if not ok:
        raise ComponentError(
            f"{comp.kind} model '{comp.model}': parameter '{name}' = {comp.p[name]!r}; allowed: {allowed}"
        )


def _require_positive(comp: Component, names: tuple[str, ...]) -> None:
    for name in names:
        _require(comp, name, comp.p[name] > 0.0, "> 0")


def _require_nonnegative(comp: Component, names: tuple[str, ...]) -> None:
    for name in names:
        _require(comp, name, comp.p[name] >= 0.0, ">= 0")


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
    """Parameter vector, state array and ``step`` through the model's kernel."""

    def _init_kernel(self, n_state: int) -> None:
        self._pv = [float(v) for v in self.kernel_parameters()]
        self._s = np.zeros(n_state)

    def kernel_parameters(self) -> list[float]:
        raise NotImplementedError

    @property
    def max_current_a(self) -> float:
        return self.p["max_current_a"]

    def step(self, current_a: float, dt: float) -> float:
        _substeps(dt, self._h_max)   # validates dt
        return type(self).KERNELS["step"](self._pv, self._s, current_a, dt)


# EMA p: ElectroMechanicalActuator.PARAMETERS order (0-11), then r 12, k_unit 13, θ_gap 14, θ_stop 15, h_max 16
# s: θ, ω, force_n
@kernel
def _ema_rhs(p, current_a, theta, omega):
    k_t, inv_j, b_v, k_w, i_max, eta = p[1], 1.0 / p[2], p[3], p[4], p[0], p[7]
    r, k_unit, theta_gap = p[12], p[13], p[14]
    t_load = k_unit * r * max(theta - theta_gap, 0.0) * (r / eta)
    return omega, (_drive_torque(k_t, k_w, i_max, current_a, omega) - b_v * omega - t_load) * inv_j


@kernel
def _ema_stops(p, theta, omega):
    """Ram end stops: fully retracted (θ = 0) and θ_stop, where the motor stops."""
    if theta <= 0.0 and omega <= 0.0:
        return 0.0, 0.0
    if theta >= p[15] and omega >= 0.0:
        return p[15], 0.0
    return theta, omega


@kernel
def _ema_step(p, s, current_a, dt):
    theta, omega = _rk4(_ema_rhs, _ema_stops, p, current_a, float(s[0]), float(s[1]), dt, p[16])
    force = p[8] * (p[13] * p[12] * max(theta - p[14], 0.0))
    s[0], s[1], s[2] = theta, omega, force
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

    PARAMETERS = {
        "max_current_a": "A",
        "torque_constant": "N*m/A",
        "rotor_inertia": "kg*m^2",
        "viscous_friction": "N*m*s/rad",
        "damping_gain": "A*s/rad",
        "gear_ratio": "1",
        "screw_lead": "m",
        "transmission_efficiency": "1",
        "n_units": "1",
        "stack_stiffness": "N/m",
        "running_clearance": "m",
        "max_force": "N",
    }
    INPUTS = {"current_a": "A"}
    OUTPUTS = {"force_n": "N"}

    def __init__(self, parameters):
        super().__init__(parameters)
        _require_positive(self, ("max_current_a", "torque_constant", "rotor_inertia", "gear_ratio",
                                 "screw_lead", "stack_stiffness", "max_force"))
        _require_nonnegative(self, ("viscous_friction", "damping_gain", "running_clearance"))
        eta = self.p["transmission_efficiency"]
        _require(self, "transmission_efficiency", 0.0 < eta <= 1.0, "0 < value <= 1")
        n = self.p["n_units"]
        _require(self, "n_units", n >= 1 and n == int(n), "integer >= 1")
        p = self.p
        self._r = p["screw_lead"] / (TWO_PI * p["gear_ratio"])      # ram m per motor rad
        self._k_unit = p["stack_stiffness"] / n
        self._theta_gap = p["running_clearance"] / self._r
        self._theta_stop = (p["running_clearance"] + p["max_force"] / p["stack_stiffness"]) / self._r
        self._h_max = RK4_STEP_FRACTION / (self.total_damping() / p["rotor_inertia"] + self.natural_frequency())
        self._init_kernel(3)
        self.reset()

    KERNELS = {"step": _ema_step}
    theta = state_field(0, doc="motor angle θ, rad")
    omega = state_field(1, doc="motor speed ω, rad/s")
    force_n = state_field(2, doc="clamp force, N")

    def kernel_parameters(self) -> list[float]:
        return [self.p[n] for n in self.PARAMETERS] + [self._r, self._k_unit, self._theta_gap, self._theta_stop,
                                                       self._h_max]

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

    def _unit_force(self, theta: float) -> float:
        return self._k_unit * self._r * max(theta - self._theta_gap, 0.0)


# piston kernels: p[o:o+7] = area, preload, k_return, k_stack, gap, volume, bulk_modulus (_BrakePiston.vector)
@kernel
def _piston_travel(p, o, pres):
    area, preload, k_return, k_stack, gap = p[o], p[o + 1], p[o + 2], p[o + 3], p[o + 4]
    f = pres * area - preload
    if f <= 0.0:
        return 0.0
    if f <= k_return * gap:
        return f / k_return
    return gap + (f - k_return * gap) / (k_return + k_stack)


@kernel
def _piston_clamp_force(p, o, pres):
    return p[o + 3] * max(_piston_travel(p, o, pres) - p[o + 4], 0.0)


@kernel
def _piston_stored_volume(p, o, pres):
    return pres * p[o + 5] / p[o + 6] + p[o] * _piston_travel(p, o, pres)


@kernel
def _piston_compliance(p, o, pres):
    area, preload, k_return, k_stack, gap = p[o], p[o + 1], p[o + 2], p[o + 3], p[o + 4]
    f = pres * area - preload
    if f <= 0.0:
        stiffness = math.inf
    elif f <= k_return * gap:
        stiffness = k_return
    else:
        stiffness = k_return + k_stack
    return p[o + 5] / p[o + 6] + area * area / stiffness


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
        """(area, preload, k_return, k_stack, gap, volume, bulk_modulus): the piston kernels' parameters."""
        return [self.area, self.preload, self.k_return, self.k_stack, self.gap, self.volume, self.bulk_modulus]

    def travel(self, p: float) -> float:
        return _piston_travel(self.vector(), 0, p)

    def clamp_force(self, p: float) -> float:
        return _piston_clamp_force(self.vector(), 0, p)

    def stored_volume(self, p: float) -> float:
        return _piston_stored_volume(self.vector(), 0, p)

    def compliance(self, p: float) -> float:
        return _piston_compliance(self.vector(), 0, p)

    def contact_compliance(self) -> float:
        """C after contact: V0/β + A²/(k_r + k_s), m³/Pa."""
        return self.volume / self.bulk_modulus + self.area**2 / (self.k_return + self.k_stack)


_PISTON_PARAMETERS = {
    "piston_area": "m^2",
    "chamber_volume": "m^3",
    "bulk_modulus": "Pa",
    "return_spring_preload": "N",
    "return_spring_stiffness": "N/m",
    "stack_stiffness": "N/m",
    "running_clearance": "m",
}


def _make_piston(comp: Component) -> _BrakePiston:
    _require_positive(comp, ("piston_area", "chamber_volume", "bulk_modulus", "return_spring_stiffness",
                             "stack_stiffness"))
    _require_nonnegative(comp, ("return_spring_preload", "running_clearance"))
    p = comp.p
    return _BrakePiston(p["piston_area"], p["return_spring_preload"], p["return_spring_stiffness"],
                        p["stack_stiffness"], p["running_clearance"], p["chamber_volume"], p["bulk_modulus"])


# EHA p: ElectroHydrostaticActuator.PARAMETERS order (0-15), then q 16, h_max 17, piston vector 18-24
# s: ω, pressure_pa, force_n
_EHA_PISTON = 18


@kernel
def _eha_rhs(p, current_a, omega, pres):
    i_max, k_t, inv_j, b_v, k_w, eta, c_l, q = p[0], p[1], 1.0 / p[2], p[3], p[4], p[6], p[7], p[16]
    torque_per_pa = q / eta
    domega = (_drive_torque(k_t, k_w, i_max, current_a, omega) - b_v * omega - pres * torque_per_pa) * inv_j
    return domega, (q * omega - c_l * pres) / _piston_compliance(p, _EHA_PISTON, pres)


@kernel
def _eha_relief(p, omega, pres):
    """0 ≤ p ≤ p_relief (replenishing check valve, relief valve)."""
    return omega, min(max(pres, 0.0), p[8])


@kernel
def _eha_step(p, s, current_a, dt):
    omega, pres = _rk4(_eha_rhs, _eha_relief, p, current_a, float(s[0]), float(s[1]), dt, p[17])
    force = _piston_clamp_force(p, _EHA_PISTON, pres)
    s[0], s[1], s[2] = omega, pres, force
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

    PARAMETERS = {
        "max_current_a": "A",
        "torque_constant": "N*m/A",
        "rotor_inertia": "kg*m^2",
        "viscous_friction": "N*m*s/rad",
        "damping_gain": "A*s/rad",
        "pump_displacement": "m^3/rev",
        "pump_efficiency": "1",
        "leakage_coefficient": "m^3/(s*Pa)",
        "relief_pressure": "Pa",
        **_PISTON_PARAMETERS,
    }
    INPUTS = {"current_a": "A"}
    OUTPUTS = {"force_n": "N", "pressure_pa": "Pa"}

    def __init__(self, parameters):
        super().__init__(parameters)
        _require_positive(self, ("max_current_a", "torque_constant", "rotor_inertia", "pump_displacement",
                                 "relief_pressure"))
        _require_nonnegative(self, ("viscous_friction", "damping_gain", "leakage_coefficient"))
        eta = self.p["pump_efficiency"]
        _require(self, "pump_efficiency", 0.0 < eta <= 1.0, "0 < value <= 1")
        self.piston = _make_piston(self)
        p = self.p
        self._q = p["pump_displacement"] / TWO_PI
        c_min = p["chamber_volume"] / p["bulk_modulus"]
        rate = (self.total_damping() / p["rotor_inertia"] + p["leakage_coefficient"] / c_min
                + math.sqrt(self._q**2 / (eta * p["rotor_inertia"] * c_min)))
        self._h_max = RK4_STEP_FRACTION / rate
        self._init_kernel(3)
        self.reset()

    KERNELS = {"step": _eha_step}
    omega = state_field(0, doc="motor/pump speed ω, rad/s")
    pressure_pa = state_field(1, doc="chamber pressure, Pa")
    force_n = state_field(2, doc="clamp force, N")

    def kernel_parameters(self) -> list[float]:
        return [self.p[n] for n in self.PARAMETERS] + [self._q, self._h_max] + self.piston.vector()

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


# hydraulic p: HydraulicServoActuator.PARAMETERS order (0-11), then flow gain 12, h_max 13, piston vector 14-20
# s: pressure_pa, force_n
_HYD_PISTON = 14


@kernel
def _hydraulic_flow(p, u_cmd, pres):
    """Valve flow Q(u_cmd, p), m³/s."""
    p_s, flow_gain = p[1], p[12]
    u = min(max(u_cmd - pres / p_s, -1.0), 1.0)
    head = p_s - pres if u >= 0.0 else pres
    return flow_gain * u * math.sqrt(max(head, 0.0))


@kernel
def _hydraulic_residual(p, u_cmd, w_k, h, p_next):
    """g(p) = W(p) − W(p_k) − h·Q(p), m³ (increasing in p)."""
    return _piston_stored_volume(p, _HYD_PISTON, p_next) - w_k - h * _hydraulic_flow(p, u_cmd, p_next)


@kernel
def _hydraulic_implicit_step(p, u_cmd, pres, h):
    """Backward Euler: the root of g in [0, p_s] by the Illinois method (modified regula falsi),
    falling back to bisection if the secant point is not strictly inside the bracket."""
    p_s = p[1]
    w_k = _piston_stored_volume(p, _HYD_PISTON, pres)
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
    i_max, h_max = p[0], p[13]
    u_cmd = min(max(current_a, -i_max), i_max) / i_max
    n = _n_substeps(dt, h_max)
    h = dt / n
    pres = float(s[0])
    for _ in range(n):
        pres = _hydraulic_implicit_step(p, u_cmd, pres, h)
    force = _piston_clamp_force(p, _HYD_PISTON, pres)
    s[0], s[1] = pres, force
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

    PARAMETERS = {
        "max_current_a": "A",
        "supply_pressure": "Pa",
        "fluid_density": "kg/m^3",
        "discharge_coefficient": "1",
        "valve_max_area": "m^2",
        **_PISTON_PARAMETERS,
    }
    INPUTS = {"current_a": "A"}
    OUTPUTS = {"force_n": "N", "pressure_pa": "Pa"}

    def __init__(self, parameters):
        super().__init__(parameters)
        _require_positive(self, ("max_current_a", "supply_pressure", "fluid_density", "valve_max_area"))
        cd = self.p["discharge_coefficient"]
        _require(self, "discharge_coefficient", 0.0 < cd <= 1.0, "0 < value <= 1")
        self.piston = _make_piston(self)
        p = self.p
        self._flow_gain = cd * p["valve_max_area"] * math.sqrt(2.0 / p["fluid_density"])
        c_min = p["chamber_volume"] / p["bulk_modulus"]
        self._h_max = 0.1 * self.time_constant(0.0, c_min)
        self._init_kernel(2)
        self.reset()

    KERNELS = {"step": _hydraulic_step}
    pressure_pa = state_field(0, doc="chamber pressure, Pa")
    force_n = state_field(1, doc="clamp force, N")

    def kernel_parameters(self) -> list[float]:
        return [self.p[n] for n in self.PARAMETERS] + [self._flow_gain, self._h_max] + self.piston.vector()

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
