"""Wheel contact kinematics and tyre-force placement at the JSBSim boundary, for all wheels in one call.

Compiled with numba per process (cached on disk) when compilation is enabled (``compiled``), else
plain Python; the same code either way. Inputs are JSBSim's raw values; outputs are SI for the wheel
stations and JSBSim units for the forces — the conversions use the constants of
:mod:`gear_plugin.units`.

:func:`wheel_inputs`, per wheel k of unit j:
    contact patch (structural, in)    P = (x_k, y_k, z_k + 12·compression_j)   (y_k: wheel centre offset)
    arm CG → P (body, ft)             r = body_arm_ft(P, CG)
    contact velocity (body, ft/s)     v_c = v_b + ω_b × r
    NED (m/s)                         (v_N, v_E) = rows N, E of C_bn(φ, θ, ψ) · v_c · 0.3048
    wheel heading ψ_w = ψ + δ_k       vx = v_N cos ψ_w + v_E sin ψ_w,  vy = −v_N sin ψ_w + v_E cos ψ_w
    normal load (N)                   fz = −F_z,body(strut j)·LBF / n_wheels(j)
    current (A)                       i = demand[side_k]·i_full,k;   antiskid reference speed = vx
:func:`wheel_forces`, per wheel:
    LOCAL (NED) force (lbf)           F_N = (fx cos ψ_w − fy sin ψ_w)/LBF,  F_E = (fx sin ψ_w + fy cos ψ_w)/LBF
    and the divergence screen: the first wheel with a non-finite value, |ω| > 1.5·|vx|/R + margin or
    fz > the overload limit (the caller's guard then names it and the quantity).
"""
from __future__ import annotations

import math

import numpy as np

from gear_plugin import units
from gear_plugin.components.kernels import compiled
from gear_plugin.fdm.model import body_arm_ft, body_to_ned

FT, LBF = units.FT, units.LBF
# state vector s (JSBSim units): body velocities ft/s, rates rad/s, Euler angles rad, CG in; then for
# the m replaced units j: s[STRUT + j] = compression ft, s[STRUT + m + j] = body z force of the strut, lbf
U, V, W, P, Q, R, PHI, THETA, PSI, CGX, CGY, CGZ = range(12)
STRUT = 12
BODY_PROPERTIES = ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps", "velocities/p-rad_sec",
                   "velocities/q-rad_sec", "velocities/r-rad_sec", "attitude/phi-rad", "attitude/theta-rad",
                   "attitude/psi-rad", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in")
# wheel table columns: x, y (wheel centre), z of the gear (structural, in); 1 / wheels of its unit;
# brake side (0 left, 1 right); current at full demand A; unit j; wheel radius m; steering angle rad
GX, GY, GZ, SHARE, SIDE, FULL_CURRENT, UNIT, RADIUS, DELTA = range(9)
# per-step placement columns: cos ψ_w, sin ψ_w, then the force written to JSBSim: F_N lbf, F_E lbf, contact z in
COS, SIN, F_N, F_E, ZC = range(5)


def wheel_inputs(s, wheels, demand_left, demand_right, inp, place):
    """Fill ``inp`` (n × 5: fz N, vx m/s, vy m/s, current A, reference speed m/s) and the heading and
    contact z of ``place`` for every wheel."""
    dcm = body_to_ned(s[PHI], s[THETA], s[PSI])
    m = (s.shape[0] - STRUT) // 2
    for k in range(wheels.shape[0]):
        j = STRUT + int(wheels[k, UNIT])
        zc = wheels[k, GZ] + 12.0 * s[j]
        rx, ry, rz = body_arm_ft(wheels[k, GX], wheels[k, GY], zc, s[CGX], s[CGY], s[CGZ])
        vcx = s[U] + s[Q] * rz - s[R] * ry
        vcy = s[V] + s[R] * rx - s[P] * rz
        vcz = s[W] + s[P] * ry - s[Q] * rx
        v_n = FT * (dcm[0][0] * vcx + dcm[0][1] * vcy + dcm[0][2] * vcz)
        v_e = FT * (dcm[1][0] * vcx + dcm[1][1] * vcy + dcm[1][2] * vcz)
        c, sn = math.cos(s[PSI] + wheels[k, DELTA]), math.sin(s[PSI] + wheels[k, DELTA])
        vx = v_n * c + v_e * sn
        inp[k, 0] = -LBF * s[j + m] * wheels[k, SHARE]
        inp[k, 1] = vx
        inp[k, 2] = -v_n * sn + v_e * c
        inp[k, 3] = (demand_left if wheels[k, SIDE] == 0.0 else demand_right) * wheels[k, FULL_CURRENT]
        inp[k, 4] = vx
        place[k, COS], place[k, SIN], place[k, ZC] = c, sn, zc


def wheel_forces(out, inp, wheels, place, max_fz_n, runaway_margin_radps):
    """Fill the forces of ``place`` from the stations' ``out`` (n × 5: fx, fy, mz, status, ω); return
    the first suspect wheel (see module docstring) or −1."""
    bad = -1
    for k in range(out.shape[0]):
        fx, fy, omega = out[k, 0], out[k, 1], out[k, 4]
        c, sn = place[k, COS], place[k, SIN]
        place[k, F_N] = (fx * c - fy * sn) / LBF
        place[k, F_E] = (fx * sn + fy * c) / LBF
        ok = (math.isfinite(fx) and math.isfinite(fy) and math.isfinite(omega) and inp[k, 0] <= max_fz_n
              and abs(omega) <= 1.5 * abs(inp[k, 1]) / wheels[k, RADIUS] + runaway_margin_radps)
        if bad < 0 and not ok:
            bad = k
    return bad


class ContactKernels:
    """The two functions above (compiled when compilation is enabled) and their arrays: ``s`` to fill
    per step, ``wheels`` (n × 9, the table above; DELTA per step), ``place`` (n × 5)."""

    def __init__(self, wheels: np.ndarray, n_units: int):
        self.wheels = wheels
        self.s = np.zeros(STRUT + 2 * n_units)
        self.place = np.zeros((wheels.shape[0], 5))
        self.inputs, self.forces = compiled(wheel_inputs), compiled(wheel_forces)
