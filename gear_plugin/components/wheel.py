"""Wheel (kind ``wheel``) and the wheel station: tyre + wheel + brake + actuator + antiskid.

Sign convention of the wheel spin (SI):
    I·dω/dt = −fx·R + τ,     τ = friction torque of brake and rolling resistance, |τ| ≤ T_b + T_rr,
with ω > 0 rolling forward, fx the ground force on the tyre along the heading (= the force on the
aircraft, negative when braking), so −fx is the force the tyre puts on the ground and −fx·R spins the
wheel up when braking. The friction torque opposes ω (Coulomb): τ = −(T_b + T_rr)·sign(ω) while the
wheel turns, and any |τ| ≤ T_b + T_rr that holds ω = 0 while it is stuck. T_b = brake torque
capacity (from the clamp force), T_rr = c_rr·fz·R (rolling resistance as a torque at the axle).

Energy (single wheel, vehicle velocity = contact velocity, d/dt ½m|v|² = fx·vx + fy·vy):
    d/dt(½m|v|² + ½Iω²) = fx·vx + fy·vy + ω·(−fx·R + τ) = fx·(vx − ωR) + fy·vy + ω·τ
                        = −P_slip − T_b·|ω| − T_rr·|ω|,   P_slip = −[fx·(vx − ωR) + fy·vy]
so  ½m v0² + ½I ω0² − (½m v² + ½I ω²) = W_brake + W_slip + W_roll  exactly in continuous time, with
    W_brake = ∫ T_b|ω| dt,  W_roll = ∫ T_rr|ω| dt,  W_slip = ∫ −[fx·(vx − ωR) + fy·vy] dt
(W_slip is the work done on the tyre by slip; for the dynamic tyres it includes the change of the
elastic energy stored in the tread, which is zero between undeflected states).
"""
from __future__ import annotations

import math
from typing import Any

from gear_plugin.components.base import Component, ComponentError, register
from gear_plugin.components.tyres import Tyre


@register("wheel", "rigid_wheel")
class RigidWheel(Component):
    """Rigid wheel with its rotating parts: inertia I (kg·m², incl. tyre and brake rotors), effective
    rolling radius R (m), rolling-resistance coefficient c_rr (-): T_rr = c_rr·fz·R (N·m)."""

    PARAMETERS = {"inertia": "kg*m^2", "radius": "m", "rolling_resistance": "1"}
    INPUTS = {"fx": "N", "fz": "N", "friction_torque": "N*m"}
    OUTPUTS = {"omega": "rad/s"}

    def __init__(self, parameters):
        super().__init__(parameters)
        for name in ("inertia", "radius"):
            if not self.p[name] > 0.0:
                raise ComponentError(f"wheel model 'rigid_wheel': parameter '{name}' = {self.p[name]!r}; must be > 0")
        if self.p["rolling_resistance"] < 0.0:
            raise ComponentError("wheel model 'rigid_wheel': parameter 'rolling_resistance' must be >= 0")

    @property
    def inertia(self) -> float:
        return self.p["inertia"]

    @property
    def radius(self) -> float:
        return self.p["radius"]

    def rolling_torque(self, fz: float) -> float:
        """Rolling-resistance torque capacity T_rr = c_rr·max(fz, 0)·R, N·m."""
        return self.p["rolling_resistance"] * max(fz, 0.0) * self.p["radius"]

    def angular_acceleration(self, fx: float, friction_torque: float) -> float:
        """dω/dt = (−fx·R + τ)/I, rad/s²."""
        return (-fx * self.p["radius"] + friction_torque) / self.p["inertia"]


def _inverse(m: list[list[float]]) -> list[list[float]]:
    """Inverse of a 1×1, 2×2 or 3×3 matrix by cofactors (the implicit-step matrices are that small)."""
    n = len(m)
    if n == 1:
        return [[1.0 / m[0][0]]]
    if n == 2:
        (a, b), (c, d) = m
        det = a * d - b * c
        return [[d / det, -b / det], [-c / det, a / det]]
    (a, b, c), (d, e, f), (g, h, i) = m
    co = [[e * i - f * h, c * h - b * i, b * f - c * e],
          [f * g - d * i, a * i - c * g, c * d - a * f],
          [d * h - e * g, b * g - a * h, a * e - b * d]]
    det = a * co[0][0] + b * co[1][0] + c * co[2][0]
    return [[x / det for x in row] for row in co]


ERROR_TOLERANCE = 1e-3   # local error of ω per step, as a fraction of (|vx| + ERROR_SPEED)/R
ERROR_SPEED = 1.0        # m/s, speed floor of that tolerance
MAX_HALVINGS = 6         # a sub-step is split into at most 2**6 = 64 pieces


class WheelStation:
    """One wheel's components stepped together (not a registered kind: a composition).

    Per sub-step h = dt/n_sub, with fz, vx, vy held over the step:
      1. current  i = antiskid.current(i_demand, ωR, v_ref, h)   (pass-through without antiskid)
      2. clamp force F = actuator.step(i, h);  brake capacity T_b = brake.torque_capacity(F)
      3. linearly implicit Euler (one Newton step of backward Euler) on y = [ω, tyre states]:
             (I − hJ)·Δy = h·(G(y) + e_ω·τ/I)
         G = [−fx·R/I, tyre derivative], J = ∂G/∂y by forward differences, positive diagonal entries of
         J (the falling branch of μ(λ), a physical instability) clipped to 0 so that they are treated
         explicitly. Δy = a + b·τ is linear in the friction torque τ; stick if the τ that gives
         ω⁺ = 0 has |τ| ≤ T_b + T_rr (ω held exactly at 0), otherwise τ = −(T_b + T_rr)·sign(ω + a_ω).
         The brake can therefore stop the wheel but never turn it backwards.
         Error control: the step is halved (recursively, at most MAX_HALVINGS times) while
         ½h·|dω/dt(y⁺) − (the scheme's linear prediction of it)| > ERROR_TOLERANCE·(|vx| + 1 m/s)/R,
         which catches steps across the μ(λ) peak and onto its (explicitly treated) falling branch.
      4. brake.absorb(T_b·|ω⁺|, h); energy accumulators (see module docstring), forces at the new state.
    ``step`` returns the forces averaged over dt (the impulse over dt divided by dt).
    """

    def __init__(self, tyre: Tyre, wheel: RigidWheel, brake: Any = None, actuator: Any = None,
                 antiskid: Any = None):
        if not 0 <= tyre.n_states <= 2:
            raise ComponentError(f"wheel station: tyre with {tyre.n_states} states; supported: 0, 1 or 2")
        if (brake is None) != (actuator is None):
            raise ComponentError("wheel station: a brake needs an actuator and an actuator a brake")
        if antiskid is not None and brake is None:
            raise ComponentError("wheel station: antiskid given for an unbraked wheel")
        self.tyre, self.wheel, self.brake, self.actuator, self.antiskid = tyre, wheel, brake, actuator, antiskid
        self.reset(0.0)

    def reset(self, omega0: float) -> None:
        """Wheel spin ω0 (rad/s), undeflected tyre, zero energies, components reset."""
        self.omega = float(omega0)
        self.state = [float(x) for x in self.tyre.initial_state()]
        for c in (self.brake, self.actuator, self.antiskid):
            if c is not None:
                c.reset()
        self.brake_heat_j = self.slip_work_j = self.rolling_work_j = 0.0
        self.fx = self.fy = self.mz = self.slip = self.slip_angle = self.mu = 0.0
        self.brake_torque = self.clamp_force = self.current = 0.0
        self.temperature = self.brake.temperature_k if self.brake is not None else math.nan

    @property
    def kinetic_energy_j(self) -> float:
        """½Iω², J."""
        return 0.5 * self.wheel.inertia * self.omega ** 2

    def step(self, fz: float, vx: float, vy: float, brake_current_a: float, reference_speed_mps: float,
             dt: float, n_sub: int) -> tuple[float, float, float]:
        """Advance dt (s) in n_sub sub-steps; return the mean (fx, fy, mz) in N, N, N·m."""
        if not (dt > 0.0 and n_sub >= 1):
            raise ValueError(f"wheel station: need dt > 0 and n_sub >= 1, got dt={dt!r}, n_sub={n_sub!r}")
        fz = max(fz, 0.0)
        h = dt / n_sub
        self._impulse = [0.0, 0.0, 0.0]
        self._t_roll = self.wheel.rolling_torque(fz)
        self._tol = ERROR_TOLERANCE * (abs(vx) + ERROR_SPEED) / self.wheel.radius
        base = self._rates(self.omega, self.state, fz, vx, vy)
        for _ in range(n_sub):
            t_brake = self._brake_capacity(brake_current_a, reference_speed_mps, h)
            base = self._advance(base, fz, vx, vy, h, t_brake, 0)
        self._record(base[1], fz)
        return self._impulse[0] / dt, self._impulse[1] / dt, self._impulse[2] / dt

    def _advance(self, base, fz: float, vx: float, vy: float, h: float, t_brake: float, depth: int):
        """One implicit step of length h, halved recursively (≤ MAX_HALVINGS) while its error
        estimate ½h·|dω/dt(y⁺) − linear prediction| exceeds the tolerance; then book-keeping."""
        saved = self.omega, self.state
        new, tau, err = self._implicit_step(base, fz, vx, vy, h, t_brake)
        if err > self._tol and depth < MAX_HALVINGS:
            self.omega, self.state = saved
            mid = self._advance(base, fz, vx, vy, 0.5 * h, t_brake, depth + 1)
            return self._advance(mid, fz, vx, vy, 0.5 * h, t_brake, depth + 1)
        self._account(new[1], tau, vx, vy, h, t_brake)
        return new

    def _account(self, out, tau: float, vx: float, vy: float, h: float, t_brake: float) -> None:
        """Brake heat, rolling work, slip work and force impulse of one accepted step (at y⁺)."""
        fx, fy, mz = out[0], out[1], out[2]
        w = abs(self.omega)
        t_cap = t_brake + self._t_roll
        self.brake_torque = abs(tau) * t_brake / t_cap if t_cap > 0.0 else 0.0
        if self.brake is not None:
            self.brake.absorb(t_brake * w, h)
        self.brake_heat_j += t_brake * w * h
        self.rolling_work_j += self._t_roll * w * h
        self.slip_work_j -= (fx * (vx - self.omega * self.wheel.radius) + fy * vy) * h
        self._impulse[0] += fx * h
        self._impulse[1] += fy * h
        self._impulse[2] += mz * h

    def _brake_capacity(self, demand_a: float, v_ref: float, h: float) -> float:
        """Antiskid -> actuator -> brake torque capacity T_b, N·m (0 without a brake)."""
        if self.brake is None:
            return 0.0
        i = demand_a
        if self.antiskid is not None:
            i = self.antiskid.current(demand_a, self.omega * self.wheel.radius, v_ref, h)
        self.current = i
        self.clamp_force = self.actuator.step(i, h)
        return max(self.brake.torque_capacity(self.clamp_force), 0.0)

    def _rates(self, omega: float, state: list[float], fz: float, vx: float, vy: float):
        """(G = [dω/dt without friction, tyre state rates], tyre outputs) at (ω, state)."""
        r = self.wheel.radius
        out = self.tyre.evaluate(state, fz, vx, vy, omega, r)
        g = [-out[0] * r / self.wheel.inertia]
        if state:
            g.extend(float(d) for d in self.tyre.derivative(state, fz, vx, vy, omega, r))
        return g, out

    def _implicit_step(self, base, fz, vx, vy, h, t_brake):
        """One linearly implicit Euler step with stick/slip friction; returns (new base, τ, error)."""
        y = [self.omega] + self.state
        g0 = base[0]
        n = len(y)
        m = [[0.0] * n for _ in range(n)]
        for j in range(n):
            d = 1e-6 * (1.0 + abs(y[j])) if j == 0 else 1e-7 + 1e-6 * abs(y[j])
            yp = y[:]
            yp[j] += d
            gj = self._rates(yp[0], yp[1:], fz, vx, vy)[0]
            k = h / d
            for i in range(n):
                m[i][j] = -k * (gj[i] - g0[i])
            m[j][j] = 1.0 + max(m[j][j], 0.0)  # M = I − hJ, diagonal of J clipped to <= 0
        inv = _inverse(m)
        a = [h * sum(r * g for r, g in zip(row, g0)) for row in inv]
        b = [row[0] * h / self.wheel.inertia for row in inv]
        w_free = y[0] + a[0]
        t_cap = t_brake + self._t_roll
        if b[0] <= 0.0:
            raise FloatingPointError("wheel station: implicit step lost the wheel's positive compliance")
        tau = -w_free / b[0]
        stick = abs(tau) <= t_cap
        if not stick:
            tau = -math.copysign(t_cap, w_free)
        dy = [ai + bi * tau for ai, bi in zip(a, b)]
        # the scheme's linearised friction-free rate at y⁺: G(y) + J_used·Δy = Δy/h − e_ω·τ/I
        predicted = dy[0] / h - tau / self.wheel.inertia
        y = [yi + di for yi, di in zip(y, dy)]
        if stick:
            y[0] = 0.0
        self.omega, self.state = y[0], y[1:]
        new = self._rates(self.omega, self.state, fz, vx, vy)
        err = 0.0 if stick else 0.5 * h * abs(new[0][0] - predicted)
        return new, tau, err

    def _record(self, out, fz: float) -> None:
        self.fx, self.fy, self.mz, self.slip, self.slip_angle = out
        self.mu = self.fx / fz if fz > 0.0 else 0.0
        if self.brake is not None:
            self.temperature = self.brake.temperature_k
