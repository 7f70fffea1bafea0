"""Shock-absorber struts with the tyre in series: aircraft-side penetration in, tyre load out.

Model ``oleo_pneumatic``: a single-chamber oleo-pneumatic strut (stroke s, 0 = fully extended,
compression positive) carrying ``tyres`` identical tyres in series below it.

Strut force (compression positive), N:
    F_s(s, ṡ) = F_gas(s) + F_stop(s) + F_d(ṡ) + F_f(ṡ) + F_b(s, ṡ, Q)
    F_gas(s)  = A·(p0·(V0/(V0 − A·ŝ))^n − p_atm),  ŝ = clip(s, 0, s_max)     polytropic gas spring
    F_stop(s) = k_stop·(s − s_max) for s > s_max,  k_stop·s for s < 0         bottom-out / top-out stops
    F_d(ṡ)    = c·ṡ·|ṡ|,  c = ρ·A_h³/(2·C_d²·a²),  a = a_comp (ṡ > 0), a_rec (ṡ < 0)   orifice
    F_f(ṡ)    = F_seal·tanh(ṡ/v_f)                                             seal friction (smooth Coulomb)
    F_b       = μ_b·(|N_u| + |N_l|)·tanh(ṡ/v_f)                                 bearing friction under load Q
Bearing friction of a cantilevered telescopic strut (Milwitzky & Cook, NACA Report 1154, 1953): the
transverse load Q at the axle (drag and side, Q = √(F_drag² + F_side²)) bends the sliding piston
against the lower bearing (fixed to the cylinder's bottom) and the upper bearing (fixed to the
piston's top); with the axle l below the lower bearing and the bearings d apart, moment and force
balance of the piston give
    N_u = Q·l/d,   N_l = Q·(l + d)/d,    l = l0 − ŝ,  d = d0 + ŝ
(compressing moves the piston's upper bearing up, away from the lower one, and the axle towards it).
In :func:`strut_step` Q is the load the caller holds over the step and l, d are taken at the stroke
at the step's start (the force is then a function of ṡ alone over the step: R stays monotone).
Tyre (vertical load–deflection of NASA TR R-64, Smiley & Horne, linear above its offset), N:
    F_t(d)    = N_t·k_t·max(d − d0, 0),   d = δ − s  the tyre deflection,
with δ the penetration of the undeflected tyre into the ground along the strut axis (JSBSim's
``compression-ft``). The unsprung parts are massless: F_s(s, ṡ) = F_t(δ − s) fixes ṡ for given
(s, δ). :func:`strut_step` integrates s with backward Euler over a step h (one monotone scalar
equation, safeguarded Newton): unconditionally stable, also where ṡ = ±√(ΔF/c) is infinitely stiff
at ΔF = 0.

Energy (continuous time, exact): the work of the load on the gear ∫F_t dδ goes into
    E_spring(s) + E_tyre(δ − s) + W_d + W_f + W_b,
    E_spring(s) = ∫₀ˢ (F_gas + F_stop) ds'   (closed form below),  E_tyre(d) = ½N_t k_t (d − d0)²,
    W_d = ∫F_d·ṡ dt ≥ 0,  W_f = ∫F_f·ṡ dt ≥ 0,  W_b = ∫F_b·ṡ dt ≥ 0 (accumulated by the step).
Closed-form gas-spring energy (V = V0 − A·ŝ):
    n ≠ 1: p0·V0/(n − 1)·((V0/V)^(n−1) − 1) − p_atm·A·ŝ;   n = 1: p0·V0·ln(V0/V) − p_atm·A·ŝ
Static equilibrium with load F (closed form, s in [0, s_max]):
    s = (V0/A)·(1 − ((F/A + p_atm)/p0)^(−1/n)),   d = d0 + F/(N_t·k_t)
"""
from __future__ import annotations

import math
from typing import Protocol

import numpy as np

from gear_plugin.components.base import Component, ComponentError, register
from gear_plugin.jit import kernel, state_field
from gear_plugin.components.params import Param, Parameters, Rule, layout, vector
from gear_plugin.memo import remembered


class Strut(Protocol):
    """Strut interface (stroke s: 0 = fully extended, compression positive; SI).

    step(penetration_m, dt, lateral_load_n=0) -> float   tyre load on the ground, N, after a step of
                                           dt (s) with the gear's penetration δ (m) at its end and the
                                           transverse axle load Q (N) held over it; advances the stroke
    static(load_n) -> (stroke_m, tyre_deflection_m)   static equilibrium with load_n
    static_load(penetration_m) -> float    static load at penetration δ (strut and tyre in series), N
    stroke_m, tyre_deflection_m, force_n   state after the last step
    damping_work_j, friction_work_j, bearing_work_j   dissipated so far (orifice, seals, bearings), J
    stored_energy_j()                      E_spring(s) + E_tyre(d), J
    reset(penetration_m)                   static state at δ, accumulators zeroed
    """

    def step(self, penetration_m: float, dt: float) -> float: ...

    def static(self, load_n: float) -> tuple[float, float]: ...

    def static_load(self, penetration_m: float) -> float: ...

    def stored_energy_j(self) -> float: ...

    def reset(self, penetration_m: float) -> None: ...


_STRUT = Parameters({
    "piston_area": Param("m^2", "A, gas-piston area", gt=0),
    "gas_volume": Param("m^3", "V0, gas volume at full extension", gt=0),
    "gas_pressure": Param("Pa", "p0, absolute gas pressure at full extension", gt=0),
    "polytropic_index": Param("1", "n, polytropic index of the gas", ge=1.0, le=1.67),
    "atmospheric_pressure": Param("Pa", "p_atm, outside pressure on the piston", ge=0),
    "hydraulic_area": Param("m^2", "A_h, area displacing oil through the orifice", gt=0),
    "fluid_density": Param("kg/m^3", "ρ, hydraulic oil density", gt=0),
    "discharge_coefficient": Param("1", "C_d, orifice discharge coefficient", gt=0, le=1),
    "orifice_area": Param("m^2", "a_comp, net orifice area in compression", gt=0),
    "recoil_orifice_area": Param("m^2", "a_rec, net orifice area in extension (recoil)", gt=0),
    "max_stroke": Param("m", "s_max, stroke from full extension to the bottom-out stop", gt=0),
    "stop_stiffness": Param("N/m", "k_stop, stiffness of the end stops", gt=0),
    "seal_friction": Param("N", "F_seal, Coulomb friction of the seals (independent of the load)", ge=0),
    "friction_velocity": Param("m/s", "v_f, stroke rate of the tanh regularisation of F_seal and F_b", gt=0),
    "bearing_friction": Param("1", "μ_b, friction coefficient of the upper and lower bearings", ge=0, le=1),
    "bearing_arm": Param("m", "l0, axle below the lower bearing at full extension", gt=0),
    "bearing_spacing": Param("m", "d0, upper-to-lower bearing spacing at full extension", gt=0),
    "tyres": Param("1", "N_t, tyres under the strut (in parallel, in series with the strut)", ge=1, integer=True),
    "tyre_stiffness": Param("N/m", "k_t, vertical stiffness of one tyre above its offset", gt=0),
    "tyre_offset": Param("m", "d0, deflection intercept of the tyre's linear load–deflection law", ge=0),
}, rules=(
    Rule("atmospheric_pressure", lambda p: p["atmospheric_pressure"] < p["gas_pressure"], "< gas_pressure"),
    Rule("max_stroke", lambda p: p["piston_area"] * p["max_stroke"] < p["gas_volume"],
         lambda p: f"< gas_volume/piston_area = {p['gas_volume'] / p['piston_area']} (gas must not vanish)"),
    Rule("bearing_arm", lambda p: p["bearing_arm"] > p["max_stroke"],
         lambda p: f"> max_stroke = {p['max_stroke']} (the axle stays below the lower bearing)"),
))
StrutP = layout("StrutP", _STRUT, "c_compression", "c_recoil")


StrutS = layout("StrutS", "stroke", "rate", "damping_work", "friction_work", "force", "penetration",
                "bearing_work")   # state vector


NEWTON_ITERATIONS = 60
STROKE_TOLERANCE = 1e-11   # m, Newton step at which the stroke counts as converged
NEWTON_BEFORE_BISECTION = 12   # iterations after which a two-sided bracket is bisected: Newton can cycle across
                               # the kink of the travel stop at s = 0 without closing in (estimate; normal steps take < 8)
_STATIC_TABLES: dict[tuple[bytes, int, float], list[tuple[float, float]]] = {}   # (parameters, n, max load) -> table
TABLES_KEPT = 16   # static tables kept at most (gear_plugin.memo), here and as trim-table text (gear_modes/struts.py), -


@kernel
def gas_force(p, s):
    """F_gas at clip(s, 0, s_max), N."""
    sc = min(max(s, 0.0), p[StrutP.max_stroke])
    a, v0 = p[StrutP.piston_area], p[StrutP.gas_volume]
    return a * (p[StrutP.gas_pressure] * (v0 / (v0 - a * sc)) ** p[StrutP.polytropic_index]
                - p[StrutP.atmospheric_pressure])


@kernel
def spring_force(p, s):
    """F_gas(s) + F_stop(s), N, and its slope dF/ds, N/m."""
    a, v0, n, s_max = p[StrutP.piston_area], p[StrutP.gas_volume], p[StrutP.polytropic_index], p[StrutP.max_stroke]
    k = p[StrutP.stop_stiffness]
    sc = min(max(s, 0.0), s_max)
    vol = v0 - a * sc
    pressure = p[StrutP.gas_pressure] * (v0 / vol) ** n
    f = a * (pressure - p[StrutP.atmospheric_pressure])
    if s > s_max:
        return f + k * (s - s_max), k
    if s < 0.0:
        return f + k * s, k
    return f, n * a * a * pressure / vol


@kernel
def spring_energy(p, s):
    """E_spring(s) = ∫₀ˢ (F_gas + F_stop) ds', J."""
    a, v0, n, p0 = p[StrutP.piston_area], p[StrutP.gas_volume], p[StrutP.polytropic_index], p[StrutP.gas_pressure]
    s_max, k = p[StrutP.max_stroke], p[StrutP.stop_stiffness]
    sc = min(max(s, 0.0), s_max)
    ratio = v0 / (v0 - a * sc)
    if n == 1.0:
        e = p0 * v0 * math.log(ratio)
    else:
        e = p0 * v0 / (n - 1.0) * (ratio ** (n - 1.0) - 1.0)
    e -= p[StrutP.atmospheric_pressure] * a * sc
    if s > s_max:
        e += gas_force(p, s_max) * (s - s_max) + 0.5 * k * (s - s_max) ** 2
    elif s < 0.0:
        e += gas_force(p, 0.0) * s + 0.5 * k * s * s
    return e


@kernel
def tyre_force(p, d):
    """F_t(d) = N_t·k_t·max(d − d0, 0), N, and its slope, N/m."""
    k = p[StrutP.tyres] * p[StrutP.tyre_stiffness]
    x = d - p[StrutP.tyre_offset]
    if x <= 0.0:
        return 0.0, 0.0
    return k * x, k


@kernel
def tyre_energy(p, d):
    """E_tyre(d) = ½·N_t·k_t·max(d − d0, 0)², J."""
    x = max(d - p[StrutP.tyre_offset], 0.0)
    return 0.5 * p[StrutP.tyres] * p[StrutP.tyre_stiffness] * x * x


@kernel
def bearing_load(p, s, q):
    """|N_u| + |N_l| = |Q|·(2l + d)/d, N, the bearings' normal forces under the transverse axle load
    q (N) at stroke s (module docstring; l = l0 − ŝ, d = d0 + ŝ, ŝ = clip(s, 0, s_max))."""
    sc = min(max(s, 0.0), p[StrutP.max_stroke])
    arm, spacing = p[StrutP.bearing_arm] - sc, p[StrutP.bearing_spacing] + sc
    return abs(q) * (2.0 * arm + spacing) / spacing


@kernel
def rate_force(p, v, bearing):
    """F_d(ṡ) + F_f(ṡ) + F_b(ṡ), N, and its slope d/dṡ, N·s/m; ``bearing`` = μ_b·(|N_u| + |N_l|), N."""
    c = p[StrutP.c_compression] if v > 0.0 else p[StrutP.c_recoil]
    vf = p[StrutP.friction_velocity]
    th = math.tanh(v / vf)
    coulomb = p[StrutP.seal_friction] + bearing
    return c * v * abs(v) + coulomb * th, 2.0 * c * abs(v) + coulomb * (1.0 - th * th) / vf


@kernel
def _residual(p, s, s0, delta, h, bearing):
    """R(s) = F_s(s, (s − s0)/h) − F_t(δ − s) (increasing in s) and dR/ds; ``bearing`` = μ_b·(|N_u| + |N_l|)
    at s0, N."""
    fs, ks = spring_force(p, s)
    fr, cr = rate_force(p, (s - s0) / h, bearing)
    ft, kt = tyre_force(p, delta - s)
    return fs + fr - ft, ks + cr / h + kt


@kernel
def strut_step(p, x, delta, h, lateral):
    """One backward-Euler step of the stroke to the penetration ``delta`` (m) over ``h`` (s) with the
    transverse axle load ``lateral`` (N) held: solves R(s) = 0 (see module docstring) by Newton from
    s0 + ṡ_last·h (the last rate held), safeguarded inside the bracket the signs of R give (R increases
    with s: one root) by false position, or bisection where that falls on the bracket's edge, and by
    bisection alone after NEWTON_BEFORE_BISECTION iterations (Newton cycles across the stop's kink at s = 0,
    the bracket closing in by less than half a step, and 60 iterations ended 4e-5 m off the root); a Newton
    step out of the bracket happens in the knee of the friction's tanh (|ṡ| ≲ v_f), where bisection
    alone took ≈ 30 iterations. Converged when the step is below STROKE_TOLERANCE. Accumulates the
    dissipated work and returns the tyre load, N. ``x`` is the state vector (StrutS layout), updated in place."""
    s0 = x[StrutS.stroke]
    bearing = p[StrutP.bearing_friction] * bearing_load(p, s0, lateral)
    lo, hi, r_lo, r_hi = -math.inf, math.inf, 0.0, 0.0
    s = s0 + x[StrutS.rate] * h
    for i in range(NEWTON_ITERATIONS):
        r, dr = _residual(p, s, s0, delta, h, bearing)
        if r > 0.0:
            hi, r_hi = s, r
        else:
            lo, r_lo = s, r
        nxt = s - r / dr
        if i >= NEWTON_BEFORE_BISECTION and not (math.isinf(lo) or math.isinf(hi)):
            nxt = 0.5 * (lo + hi)
        elif not (lo < nxt < hi):   # Newton left the bracket: false position (or step out of a one-sided one)
            if math.isinf(lo):
                nxt = hi - 2.0 * max(hi - nxt, 1e-3)
            elif math.isinf(hi):
                nxt = lo + 2.0 * max(nxt - lo, 1e-3)
            else:
                nxt = (lo * r_hi - hi * r_lo) / (r_hi - r_lo)
                if not (lo < nxt < hi):
                    nxt = 0.5 * (lo + hi)
        if abs(nxt - s) <= STROKE_TOLERANCE:
            s = nxt
            break
        s = nxt
    v = (s - s0) / h
    c = p[StrutP.c_compression] if v > 0.0 else p[StrutP.c_recoil]
    x[StrutS.damping_work] += c * v * v * abs(v) * h
    th = math.tanh(v / p[StrutP.friction_velocity])
    x[StrutS.friction_work] += p[StrutP.seal_friction] * th * v * h
    x[StrutS.bearing_work] += bearing * th * v * h
    x[StrutS.stroke], x[StrutS.rate], x[StrutS.penetration] = s, v, delta
    f = tyre_force(p, delta - s)[0]
    x[StrutS.force] = f
    return f


@register("strut", "oleo_pneumatic")
class OleoPneumaticStrut(Component):
    """Oleo-pneumatic strut with its tyres in series (equations in the module docstring)."""

    PARAMETERS = _STRUT
    INPUTS = {"penetration_m": "m"}
    OUTPUTS = {"force_n": "N", "stroke_m": "m"}

    def __init__(self, parameters):
        super().__init__(parameters)
        self._pv = np.array(self.kernel_parameters())
        self._s = np.zeros(len(StrutS))

    def derived(self) -> dict[str, float]:
        """Orifice coefficients c = ρ·A_h³/(2·C_d²·a²), N·s²/m²."""
        p = self.p
        base = p["fluid_density"] * p["hydraulic_area"] ** 3 / (2.0 * p["discharge_coefficient"] ** 2)
        return {"c_compression": base / p["orifice_area"] ** 2, "c_recoil": base / p["recoil_orifice_area"] ** 2}

    def kernel_parameters(self) -> list[float]:
        return vector(StrutP, {**self.p, **self.derived()})

    # -- the model's forces and energies (Python callers) ------------------------------------------
    def gas_force(self, stroke_m: float) -> float:
        return float(gas_force(self._pv, stroke_m))

    def spring_force(self, stroke_m: float) -> float:
        """F_gas + F_stop, N."""
        return float(spring_force(self._pv, stroke_m)[0])

    def damping_force(self, stroke_rate_mps: float) -> float:
        """F_d + F_f, N."""
        return float(rate_force(self._pv, stroke_rate_mps, 0.0)[0])

    def bearing_force(self, stroke_m: float, stroke_rate_mps: float, lateral_load_n: float) -> float:
        """F_b = μ_b·(|N_u| + |N_l|)·tanh(ṡ/v_f) under the transverse axle load Q, N."""
        bearing = self.p["bearing_friction"] * float(bearing_load(self._pv, stroke_m, lateral_load_n))
        return bearing * math.tanh(stroke_rate_mps / self.p["friction_velocity"])

    def force(self, stroke_m: float, stroke_rate_mps: float, lateral_load_n: float = 0.0) -> float:
        """Axial strut force F_s(s, ṡ, Q), N."""
        return (self.spring_force(stroke_m) + self.damping_force(stroke_rate_mps)
                + self.bearing_force(stroke_m, stroke_rate_mps, lateral_load_n))

    def tyre_force(self, deflection_m: float) -> float:
        return float(tyre_force(self._pv, deflection_m)[0])

    def spring_energy(self, stroke_m: float) -> float:
        return float(spring_energy(self._pv, stroke_m))

    def tyre_energy(self, deflection_m: float) -> float:
        return float(tyre_energy(self._pv, deflection_m))

    # -- statics ----------------------------------------------------------------------------------
    def static_stroke(self, load_n: float) -> float:
        """Stroke of static equilibrium with load_n (N): the closed-form gas-spring inversion; below the
        extended preload F_gas(0) the strut stays topped out (0), above F_gas(s_max) the stop deflects."""
        p = self.p
        if load_n <= self.gas_force(0.0):
            return 0.0
        f_max = self.gas_force(p["max_stroke"])
        if load_n >= f_max:
            return p["max_stroke"] + (load_n - f_max) / p["stop_stiffness"]
        ratio = (load_n / p["piston_area"] + p["atmospheric_pressure"]) / p["gas_pressure"]
        return p["gas_volume"] / p["piston_area"] * (1.0 - ratio ** (-1.0 / p["polytropic_index"]))

    def tyre_deflection(self, load_n: float) -> float:
        """d = d0 + F/(N_t·k_t) for F > 0, else 0 (no contact), m."""
        if load_n <= 0.0:
            return 0.0
        return self.p["tyre_offset"] + load_n / (self.p["tyres"] * self.p["tyre_stiffness"])

    def static(self, load_n: float) -> tuple[float, float]:
        """(stroke, tyre deflection) of static equilibrium with load_n, m."""
        return self.static_stroke(load_n), self.tyre_deflection(load_n)

    def static_load(self, penetration_m: float) -> float:
        """Static load at penetration δ (strut and tyre in series): the F with s(F) + d(F) = δ, N
        (bisection on the increasing s(F) + d(F))."""
        if penetration_m <= self.p["tyre_offset"]:
            return 0.0
        lo, hi = 0.0, self.p["tyres"] * self.p["tyre_stiffness"] * (penetration_m - self.p["tyre_offset"])
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if sum(self.static(mid)) < penetration_m:
                lo = mid
            else:
                hi = mid
            if hi - lo <= 1e-10 * hi:
                break
        return 0.5 * (lo + hi)

    def static_table(self, n: int, max_load_n: float) -> list[tuple[float, float]]:
        """The static curve as n ≥ 2 (penetration m, load N) points, loads equally spaced from 0 to
        max_load_n: δ = s(F) + d(F) in closed form (strictly increasing in F)."""
        if not (isinstance(n, int) and n >= 2 and max_load_n > 0.0):
            raise ComponentError(f"strut static_table: n = {n!r}, max_load_n = {max_load_n!r}; "
                                 "allowed: integer n >= 2, max_load_n > 0")
        table = remembered(_STATIC_TABLES, (self._pv.tobytes(), n, max_load_n),   # the same strut in every run of a study
                           lambda: [(sum(self.static(f)), f) for f in (max_load_n * k / (n - 1) for k in range(n))], TABLES_KEPT)
        return list(table)

    # -- dynamics ---------------------------------------------------------------------------------
    def reset(self, penetration_m: float) -> None:
        """Static state at penetration δ (m), accumulators zeroed."""
        load = self.static_load(penetration_m)
        s = self.static_stroke(load) if load > 0.0 else min(0.0, -self.gas_force(0.0) / self.p["stop_stiffness"])
        self._s[:] = 0.0
        self._s[StrutS.stroke], self._s[StrutS.penetration] = s, penetration_m
        self._s[StrutS.force] = self.tyre_force(penetration_m - s)

    def step(self, penetration_m: float, dt: float, lateral_load_n: float = 0.0) -> float:
        """Advance the stroke over dt (s) to the penetration δ (m) with the transverse axle load Q (N)
        held; returns the tyre load, N."""
        if not dt > 0.0:
            raise ValueError(f"strut step: dt = {dt!r}; allowed: > 0")
        return float(strut_step(self._pv, self._s, float(penetration_m), float(dt), float(lateral_load_n)))

    stroke_m = state_field(StrutS.stroke, doc="stroke s, m")
    stroke_rate_mps = state_field(StrutS.rate, doc="stroke rate ṡ of the last step, m/s")
    force_n = state_field(StrutS.force, doc="tyre load of the last step, N")
    damping_work_j = state_field(StrutS.damping_work, doc="orifice damping work, J")
    friction_work_j = state_field(StrutS.friction_work, doc="seal friction work W_f, J")
    bearing_work_j = state_field(StrutS.bearing_work, doc="bearing friction work W_b, J")

    @property
    def tyre_deflection_m(self) -> float:
        return float(self._s[StrutS.penetration] - self._s[StrutS.stroke])

    def stored_energy_j(self) -> float:
        """E_spring(s) + E_tyre(δ − s), J."""
        return self.spring_energy(self.stroke_m) + self.tyre_energy(self.tyre_deflection_m)
