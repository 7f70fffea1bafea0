"""Wheel contact kinematics and tyre-force placement at the JSBSim boundary: the two kernels the
coupling runs around the wheel bank each step (compiled into one call with it, see
``WheelBank.program``; plain Python when compilation is off).

Arrays (JSBSim units in, SI to the stations, JSBSim units out; conversions with the constants of
:mod:`gear_plugin.units`):
    ctx  1-D: demand left, demand right (0..1), normal-load limit N, runaway margin rad/s, step dt s,
         number m of replaced units, number of steered units, steering sub-steps; the antiskid reference:
         mode (0 ideal, 1 estimated), ramp deceleration a_ref m/s², estimated reference v_ref m/s (see
         :func:`reference_update`); tyre moment applied (1) or not (0); written by :func:`wheel_forces`:
         the gear's resultant force X, Y, Z lbf and moment L, M, N lbf·ft (body axes, about the
         structural origin); the step's C_bn(φ, θ, ψ), row-major (written by :func:`wheel_inputs`, read
         by :func:`resultant`); body velocities u, v, w ft/s; rates p, q, r rad/s; Euler angles φ, θ, ψ
         rad; CG x, y, z in; then for the m replaced units j: compression ft (ctx[STRUT + j]),
         strut body z force lbf (ctx[STRUT + m + j]; written by :func:`strut_loads` for a detailed
         strut), then the strut segment: records (STRUT_RECORDS × m, quantity-major) and one block per
         unit at :func:`strut_block` (flag 1 = detailed strut, its kernel vector StrutP, its state StrutS),
         the leg segment: records (LEG_RECORDS × m, quantity-major, at :func:`leg_records`) and one
         block per unit at :func:`leg_block` (flag 1 = compliant leg, its kernel vector LegP, its
         state LegS; :func:`leg_loads`), and last the steering rows (STEER_COLUMNS each, :func:`steering_rows`)
    tab  n × 20, one row per wheel: x, y (wheel centre), z of the gear (structural, in); 1 / wheels
         of its unit; brake side (0 left, 1 right); current at full demand A; unit j; radius m;
         steering angle rad — then, written here: cos ψ_w, sin ψ_w, force F_N lbf, F_E lbf, contact z in,
         tyre moment about the local vertical lbf·ft — then the steering's: contact-patch velocity
         from the swivel rate Δvx, Δvy m/s (wheel axes), offset y_k of the wheel from its unit's
         steering axis m, moment work ∫−mz·(r + δ̇)dt J (see :func:`steering_update`); the vertical force
         F_D lbf (LOCAL down, applied for the wheels of a detailed strut)

:func:`wheel_inputs`, per wheel k of unit j:
    contact patch (structural, in)    P = (x_k, y_k, z_k + 12·compression_j)
    arm CG → P (body, ft)             r = body_arm_ft(P, CG)
    contact velocity (body, ft/s)     v_c = v_b + ω_b × r
    NED (m/s)                         (v_N, v_E) = rows N, E of C_bn(φ, θ, ψ) · v_c · FT (m/ft)
    wheel heading ψ_w = ψ + δ_k       vx = v_N cos ψ_w + v_E sin ψ_w + Δvx (+ ẋ_j, the fore-aft rate of a
                                      compliant leg),  vy = −v_N sin ψ_w + v_E cos ψ_w + Δvy
    normal load (N)                   fz = −F_z,body(strut j)·LBF / n_wheels(j)   (after :func:`strut_loads`)
    current (A)                       i = demand[side_k]·i_full,k
    antiskid reference speed (m/s)    vx (mode ideal: the true ground speed at the wheel), or v_ref (estimated)
:func:`wheel_forces`, first per unit (:func:`leg_loads`) its leg stepped with F_x,j = Σ fx of its wheels,
  then per wheel, with fx' = fx + (F̄_leg,j − F_x,j)/n_wheels(j) for a compliant leg (else fx' = fx):
    LOCAL (NED) force (lbf)           F_N = (fx' cos ψ_w − fy sin ψ_w)/LBF,  F_E = (fx' sin ψ_w + fy cos ψ_w)/LBF
    LOCAL moment about down (lbf·ft)  M = mz/(LBF·FT)   (the tyre's self-aligning moment)
    LOCAL vertical force (lbf)        F_D = −fz/LBF   (applied for the wheels of detailed struts)
  and the resultant of all wheels, the one force and one moment JSBSim is given (ctx[GEAR_FORCE]),
  in body axes with the attitude the wheels were stepped at:
    force at the structural origin    F = Σ_k C_bnᵀ (F_N, F_E, s_k·F_D)_k   (lbf; s_k = 1 for a
                                                                          detailed strut, else 0)
    moment about that origin          M = Σ_k a_k × C_bnᵀ F_k + t·M_k C_bnᵀ e_down   (lbf·ft)
    with a_k = body_arm_ft(P_k, origin) the arm of wheel k's contact patch P_k, t = ctx[TYRE_MOMENT];
    JSBSim adds (origin − CG) × F, so the moment about the CG is Σ_k (P_k − CG) × F_k + t·M_k, the
    same as one force per wheel at its patch.
    the estimated antiskid reference (:func:`reference_update`, mode estimated),
    and the divergence screen: returns the first wheel with a non-finite value, |ω| > 1.5·v_peak/R +
    margin (v_peak = tab[V_PEAK], the largest |vx| of its contact point so far: a wheel that leaves the
    ground spins on at its lift-off speed — the tail wheel of a tail-dragger whose tail rises under
    braking — and no faster, while a numerical runaway grows without bound) or fz > the limit (the
    caller's guard then names it and the quantity), else −1.
"""
from __future__ import annotations

import math

import numpy as np

from gear_plugin import units
from gear_plugin.components.gear_leg import LegP, LegS, leg_quasi_static, leg_step
from gear_plugin.components.struts import StrutP, StrutS, strut_step
from gear_plugin.components.steering import N_STATE, RATE, SteerP, scheduled_command, steering_step
from gear_plugin.jit import kernel
from gear_plugin.fdm.model import body_arm_ft, body_to_ned

FT, LBF = units.FT, units.LBF
DEMAND_L, DEMAND_R, MAX_FZ, MARGIN, DT, N_UNITS, N_STEERED, N_SUB, REF_MODE, REF_DECEL, V_REF, TYRE_MOMENT, \
    F_X, F_Y, F_Z, M_ROLL, M_PITCH, M_YAW, DCM = range(19)
U, V, W, P, Q, R, PHI, THETA, PSI, CGX, CGY, CGZ, STRUT = range(DCM + 9, DCM + 22)
BODY = U   # BODY_PROPERTIES and then the units' compressions (STRUT) are one gathered block
GEAR_FORCE = slice(F_X, M_YAW + 1)   # the gear's resultant in body axes: force lbf, moment lbf·ft (see wheel_forces)
REFERENCE_MODES = ("ideal", "estimated")   # ctx[REF_MODE] = index
STRUT_RECORDS = ("gear_load_n", "compression_m", "strut_stroke_m", "tyre_deflection_m")
N_STRUT_RECORDS, STRUT_PARAMS, STRUT_STATE = len(STRUT_RECORDS), len(StrutP), len(StrutS)
STRUT_BLOCK = 1 + STRUT_PARAMS + STRUT_STATE
LEG_RECORDS = ("drag_load_n", "side_load_n", "leg_deflection_m")
N_LEG_RECORDS, LEG_PARAMS, LEG_STATE = len(LEG_RECORDS), len(LegP), len(LegS)
LEG_BLOCK = 1 + LEG_PARAMS + LEG_STATE
BODY_PROPERTIES = ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps", "velocities/p-rad_sec",
                   "velocities/q-rad_sec", "velocities/r-rad_sec", "attitude/phi-rad", "attitude/theta-rad",
                   "attitude/psi-rad", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in")
GX, GY, GZ, SHARE, SIDE, FULL_CURRENT, UNIT, RADIUS, DELTA, COS, SIN, F_N, F_E, ZC, MZ, DVX, DVY, YAXIS, MZ_WORK, F_D, \
    V_PEAK = range(21)
COLUMNS = 21


def new_context(m: int, steered: int = 0) -> np.ndarray:
    """A zero ctx for m replaced units (every strut JSBSim's until a block is filled) and ``steered``
    steering rows, N_UNITS, N_STEERED set, one steering sub-step."""
    ctx = np.zeros(STRUT + (2 + N_STRUT_RECORDS + STRUT_BLOCK + N_LEG_RECORDS + LEG_BLOCK) * m
                   + steered * STEER_COLUMNS)
    ctx[N_UNITS], ctx[N_STEERED], ctx[N_SUB] = m, steered, 1
    return ctx


def steering_rows(ctx: np.ndarray) -> np.ndarray:
    """The steering rows of ``ctx``, a (N_STEERED × STEER_COLUMNS) view."""
    n = int(ctx[N_STEERED])
    return ctx[ctx.shape[0] - n * STEER_COLUMNS:].reshape(n, STEER_COLUMNS)


@kernel
def strut_block(m, j):
    """Index in ctx of the strut block of unit j (of m)."""
    return STRUT + (2 + N_STRUT_RECORDS) * m + j * STRUT_BLOCK


@kernel
def leg_records(m):
    """Index in ctx of the leg records of m units (after the strut blocks)."""
    return STRUT + (2 + N_STRUT_RECORDS + STRUT_BLOCK) * m


@kernel
def leg_block(m, j):
    """Index in ctx of the leg block of unit j (of m)."""
    return leg_records(m) + N_LEG_RECORDS * m + j * LEG_BLOCK


@kernel
def strut_loads(ctx, m):
    """Per unit j with a detailed strut: stroke over dt to the penetration predicted for the step the
    load acts in, the tyre load F → ctx[STRUT + m + j] = −F/LBF (as JSBSim's body z force); every
    unit's records: load N, δ m, stroke m, tyre deflection m (the last two stay as set, NaN, for a
    JSBSim strut).

    JSBSim steps its state first and then evaluates its forces, ours among them, at the new state: the
    load set from the state read at step k acts with JSBSim's own forces of state k+1. A load of the
    read penetration δ_k would lag the motion by one step, a negative damping of ω·dt/2 on the gear's
    modes (measured: the pitch mode's damping ratio 0.018 at 200 Hz against 0.045 at 800 Hz). So the
    strut is stepped to δ* = 2δ_k − δ_{k−1} (linear extrapolation one step ahead, δ_{k−1} the last
    record; its error O(δ̈·dt²)), δ = JSBSim's compression of the unit, m.

    The strut's bearings carry the transverse axle load Q = √(drag² + side²) of the unit's leg records
    (:func:`leg_loads`), i.e. of the previous step: this step's tyre forces need this step's normal
    load. Stable at 200 Hz: Q enters the next step's tyre load with a gain of at most μ_b·(2l0 + d0)/d0
    (0.35 main, 0.59 nose) times the tyres' |∂F_x,y/∂F_z| ≤ μ (≤ 0.8), a loop gain below 1 per step."""
    rec, legs = STRUT + 2 * m, leg_records(m)
    for j in range(m):
        b = strut_block(m, j)
        delta = FT * ctx[STRUT + j]
        if ctx[b] == 1.0:
            x = ctx[b + 1 + STRUT_PARAMS:b + STRUT_BLOCK]
            ahead = 2.0 * delta - ctx[rec + m + j]
            lateral = math.hypot(ctx[legs + j], ctx[legs + m + j])
            ctx[STRUT + m + j] = -strut_step(ctx[b + 1:b + 1 + STRUT_PARAMS], x, ahead, ctx[DT], lateral) / LBF
            ctx[rec + 2 * m + j] = x[StrutS.stroke]
            ctx[rec + 3 * m + j] = ahead - x[StrutS.stroke]
        ctx[rec + j] = -LBF * ctx[STRUT + m + j]
        ctx[rec + m + j] = delta


@kernel
def wheel_inputs(ctx, tab, inp):
    """Fill ``inp`` (n × 5: fz N, vx m/s, vy m/s, current A, reference speed m/s) and the heading
    and contact z of ``tab`` for every wheel."""
    m = int(ctx[N_UNITS])
    strut_loads(ctx, m)
    dcm = body_to_ned(ctx[PHI], ctx[THETA], ctx[PSI])
    for i in range(3):
        for j in range(3):
            ctx[DCM + 3 * i + j] = dcm[i][j]
    psi = ctx[PSI]
    cos_psi, sin_psi = math.cos(psi), math.sin(psi)
    for k in range(tab.shape[0]):
        j = STRUT + int(tab[k, UNIT])
        zc = tab[k, GZ] + units.IN_PER_FT * ctx[j]
        rx, ry, rz = body_arm_ft(tab[k, GX], tab[k, GY], zc, ctx[CGX], ctx[CGY], ctx[CGZ])
        vcx = ctx[U] + ctx[Q] * rz - ctx[R] * ry
        vcy = ctx[V] + ctx[R] * rx - ctx[P] * rz
        vcz = ctx[W] + ctx[P] * ry - ctx[Q] * rx
        v_n = FT * (dcm[0][0] * vcx + dcm[0][1] * vcy + dcm[0][2] * vcz)
        v_e = FT * (dcm[1][0] * vcx + dcm[1][1] * vcy + dcm[1][2] * vcz)
        delta = tab[k, DELTA]   # (an unsteered wheel: ψ_w = ψ + 0 = ψ, its cosine and sine as ψ's)
        c, sn = (cos_psi, sin_psi) if delta == 0.0 else (math.cos(psi + delta), math.sin(psi + delta))
        vx = v_n * c + v_e * sn + tab[k, DVX]
        lb = leg_block(m, int(tab[k, UNIT]))
        if ctx[lb] == 1.0:   # compliant leg: the contact patch moves fore-aft with the axle
            vx += ctx[lb + 1 + LEG_PARAMS + LegS.rate]
        inp[k, 0] = -LBF * ctx[j + m] * tab[k, SHARE]
        inp[k, 1] = vx
        inp[k, 2] = -v_n * sn + v_e * c + tab[k, DVY]
        inp[k, 3] = ctx[DEMAND_L if tab[k, SIDE] == 0.0 else DEMAND_R] * tab[k, FULL_CURRENT]
        inp[k, 4] = vx if ctx[REF_MODE] == 0.0 else ctx[V_REF]
        tab[k, COS], tab[k, SIN], tab[k, ZC] = c, sn, zc


@kernel
def wheel_forces(ctx, tab, inp, out):
    """Fill the forces of ``tab`` from the stations' ``out`` (n × 5: fx, fy, mz, status, ω); return
    the first suspect wheel (see module docstring) or −1."""
    bad = -1
    m = leg_loads(ctx, tab, inp, out)
    for k in range(out.shape[0]):
        fx, fy, omega = out[k, 0], out[k, 1], out[k, 4]
        lb = leg_block(m, int(tab[k, UNIT]))
        if ctx[lb] == 1.0:   # the leg passes F̄_leg to the airframe, not the tyres' F_x (its wheels share it)
            fx += (ctx[lb + 1 + LEG_PARAMS + LegS.force] - ctx[lb + 1 + LEG_PARAMS + LegS.axle_force]) * tab[k, SHARE]
        c, sn = tab[k, COS], tab[k, SIN]
        tab[k, F_N] = (fx * c - fy * sn) / LBF
        tab[k, F_E] = (fx * sn + fy * c) / LBF
        tab[k, MZ] = out[k, 2] / (LBF * FT)
        tab[k, F_D] = -inp[k, 0] / LBF
        tab[k, V_PEAK] = max(tab[k, V_PEAK], abs(inp[k, 1]))
        ok = (math.isfinite(fx) and math.isfinite(fy) and math.isfinite(omega) and inp[k, 0] <= ctx[MAX_FZ]
              and abs(omega) <= 1.5 * tab[k, V_PEAK] / tab[k, RADIUS] + ctx[MARGIN])
        if bad < 0 and not ok:
            bad = k
    resultant(ctx, tab)
    if ctx[REF_MODE] != 0.0:
        reference_update(ctx, tab, out)
    steering_update(ctx, tab, inp, out)
    return bad


@kernel
def leg_loads(ctx, tab, inp, out):
    """Per unit j, from the stations' ``out``: F_x,j = Σ fx and Σ fy of its wheels (N, along its
    heading and to its right); a compliant leg (flag 1) stepped over dt with F_x,j held
    (components/gear_leg.py) gives F̄_leg,j — statically below its quasi-static speed, compared with
    the unit's mean contact speed |vx|. Records: drag load −F̄_leg,j (aft +; −F_x,j for a rigid leg),
    side load Σ fy, leg deflection x m (0 rigid; its slot holds Σ|vx| meanwhile). Returns m."""
    m = int(ctx[N_UNITS])
    rec = leg_records(m)
    for j in range(m):
        ctx[rec + j] = 0.0
        ctx[rec + m + j] = 0.0
        ctx[rec + 2 * m + j] = 0.0    # Σ|vx| of the unit's wheels until its leg is stepped
    for k in range(out.shape[0]):
        j = int(tab[k, UNIT])
        ctx[rec + j] -= out[k, 0]
        ctx[rec + m + j] += out[k, 1]
        ctx[rec + 2 * m + j] += abs(inp[k, 1]) * tab[k, SHARE]
    for j in range(m):
        b = leg_block(m, j)
        speed, ctx[rec + 2 * m + j] = ctx[rec + 2 * m + j], 0.0
        if ctx[b] == 1.0:
            p, s = ctx[b + 1:b + 1 + LEG_PARAMS], ctx[b + 1 + LEG_PARAMS:b + LEG_BLOCK]
            if speed < p[LegP.quasi_static_speed]:
                ctx[rec + j] = -leg_quasi_static(p, s, -ctx[rec + j])
            else:
                ctx[rec + j] = -leg_step(p, s, -ctx[rec + j], ctx[DT])
            ctx[rec + 2 * m + j] = s[LegS.deflection]
    return m


@kernel
def resultant(ctx, tab):
    """ctx[GEAR_FORCE] = the resultant force (lbf) at the structural origin and moment (lbf·ft) about
    it, body axes, of every wheel's tab forces (module docstring)."""
    m = int(ctx[N_UNITS])
    dcm = ((ctx[DCM], ctx[DCM + 1], ctx[DCM + 2]), (ctx[DCM + 3], ctx[DCM + 4], ctx[DCM + 5]),
           (ctx[DCM + 6], ctx[DCM + 7], ctx[DCM + 8]))   # C_bn of wheel_inputs (the same attitude)
    f_x = f_y = f_z = m_x = m_y = m_z = 0.0
    for k in range(tab.shape[0]):
        down = tab[k, F_D] if ctx[strut_block(m, int(tab[k, UNIT]))] == 1.0 else 0.0
        fn, fe = tab[k, F_N], tab[k, F_E]
        bx = dcm[0][0] * fn + dcm[1][0] * fe + dcm[2][0] * down   # C_bnᵀ F: body axes
        by = dcm[0][1] * fn + dcm[1][1] * fe + dcm[2][1] * down
        bz = dcm[0][2] * fn + dcm[1][2] * fe + dcm[2][2] * down
        ax, ay, az = body_arm_ft(tab[k, GX], tab[k, GY], tab[k, ZC], 0.0, 0.0, 0.0)
        mz = ctx[TYRE_MOMENT] * tab[k, MZ]
        f_x += bx
        f_y += by
        f_z += bz
        m_x += ay * bz - az * by + mz * dcm[2][0]
        m_y += az * bx - ax * bz + mz * dcm[2][1]
        m_z += ax * by - ay * bx + mz * dcm[2][2]
    ctx[F_X], ctx[F_Y], ctx[F_Z] = f_x, f_y, f_z
    ctx[M_ROLL], ctx[M_PITCH], ctx[M_YAW] = m_x, m_y, m_z


@kernel
def reference_update(ctx, tab, out):
    """The estimated antiskid reference after the wheels' step (used by every braked wheel's antiskid
    in the next step): the fastest braked wheel's circumferential speed, or the previous reference
    lowered along the deceleration ramp when every braked wheel is slower (a skid, or all braked):

        v_ref ← max(max_k ω_k·R_k, v_ref − a_ref·dt, 0)      m/s

    over the braked wheels k (a brake current at full demand > 0, tab FULL_CURRENT), ω_k at the end of
    the step (``out``), a_ref = ctx[REF_DECEL], dt = ctx[DT]. One reference for the aircraft, as the
    A320's BSCU without inertial data (the greater of either main gear's wheel speeds, A320 FCOM
    DSC-32-30-10)."""
    v = ctx[V_REF] - ctx[REF_DECEL] * ctx[DT]
    for k in range(out.shape[0]):
        if tab[k, FULL_CURRENT] > 0.0:
            v = max(v, out[k, 4] * tab[k, RADIUS])
    ctx[V_REF] = max(v, 0.0)


# steering rows (one per steered unit): the model's kernel vector (SteerP), its state (N_STATE), then
# its wheels first:end in tab, powered (1) or castoring (0), and the fixed command: angle rad, tiller
# and pedals (-1..1)
STEER_STATE = len(SteerP)
STEER_FIRST, STEER_END, STEER_POWERED, STEER_ANGLE, STEER_TILLER, STEER_PEDALS = range(
    STEER_STATE + N_STATE, STEER_STATE + N_STATE + 6)
STEER_COLUMNS = STEER_STATE + N_STATE + 6


@kernel
def steering_update(ctx, tab, inp, out):
    """After the wheels' step (called by :func:`wheel_forces`): the tyre moment work of every wheel,
    then every steered unit (its row in ctx) over dt = ctx[DT] in ctx[N_SUB] sub-steps.

    Moment work (J), per wheel: MZ_WORK −= dt·mz·(r + δ̇), r the body yaw rate, δ̇ the swivel rate
    during the step (0 unsteered). Per steered unit with wheels k (``out``: fx, fy, mz of this step):
        tyre moment about the steering axis  M_t = Σ_k (mz_k − e·fy_k − y_k·fx_k)
        speed of the gear                    V = mean_k vx_k
        δ = steering_step(δ_c(V), M_t),      and for its wheels DELTA = δ, Δvx = −δ̇·y_k, Δvy = −δ̇·e
    (the swivel moves the contact patches, see components/steering.py), used in the next step."""
    dt, n_sub, n = ctx[DT], int(ctx[N_SUB]), int(ctx[N_STEERED])
    for k in range(out.shape[0]):
        tab[k, MZ_WORK] -= dt * out[k, 2] * ctx[R]
    at = ctx.shape[0] - n * STEER_COLUMNS
    for j in range(n):
        row = ctx[at + j * STEER_COLUMNS:at + (j + 1) * STEER_COLUMNS]
        p, s = row[:STEER_STATE], row[STEER_STATE:STEER_STATE + N_STATE]
        first, end, trail = int(row[STEER_FIRST]), int(row[STEER_END]), p[SteerP.mechanical_trail]
        moment, speed = 0.0, 0.0
        for k in range(first, end):
            moment += out[k, 2] - trail * out[k, 1] - tab[k, YAXIS] * out[k, 0]
            speed += inp[k, 1]
            tab[k, MZ_WORK] -= dt * out[k, 2] * s[RATE]
        target = scheduled_command(p, row[STEER_ANGLE], row[STEER_TILLER], row[STEER_PEDALS], speed / (end - first))
        delta = steering_step(p, s, target, row[STEER_POWERED], moment, dt, n_sub)
        for k in range(first, end):
            tab[k, DELTA], tab[k, DVX], tab[k, DVY] = delta, -s[RATE] * tab[k, YAXIS], -s[RATE] * trail
