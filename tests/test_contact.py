"""Contact kinematics at the JSBSim boundary (gear_plugin/fdm/contact.py) against closed forms:
rigid-body velocity of a contact point, wheel-axes rotation, force placement, load share, screen."""
from __future__ import annotations

import math

import numpy as np
import pytest

from gear_plugin.fdm import contact as c

FT, LBF = 0.3048, 4.4482216152605


def _arrays(x_in=700.0, y_in=-150.0, z_in=-120.0, share=0.5, side=0.0, full_a=12.0, radius=0.58):
    ctx = c.new_context(1)
    ctx[c.DEMAND_L], ctx[c.DEMAND_R], ctx[c.MAX_FZ], ctx[c.MARGIN] = 0.6, 0.9, 1e7, 20.0
    ctx[c.CGX], ctx[c.CGY], ctx[c.CGZ] = 650.0, 0.0, -10.0
    ctx[c.STRUT], ctx[c.STRUT + 1] = 0.5, -30_000.0     # compression ft, strut z force lbf
    tab = np.zeros((1, c.COLUMNS))
    tab[0, :c.DELTA] = x_in, y_in, z_in, share, side, full_a, 0, radius
    return ctx, tab


@pytest.mark.parametrize("psi_deg", [0.0, 37.0, 90.0, 211.0])
def test_yaw_rate_at_rest_gives_omega_cross_arm(psi_deg):
    """v = r × arm in body axes, whatever the heading: vx = −r·arm_y, vy = r·arm_x (level)."""
    ctx, tab = _arrays()
    ctx[c.R], ctx[c.PSI] = 0.2, math.radians(psi_deg)
    inp = np.zeros((1, 5))
    c.wheel_inputs(ctx, tab, inp)
    arm_x, arm_y = -(700.0 - 650.0) / 12.0 * FT, -150.0 / 12.0 * FT     # m, body axes (x forward, y right)
    assert inp[0, 1] == pytest.approx(-0.2 * arm_y, abs=1e-12)
    assert inp[0, 2] == pytest.approx(0.2 * arm_x, abs=1e-12)
    assert inp[0, 4] == inp[0, 1]


@pytest.mark.parametrize("delta_deg", [-20.0, 0.0, 7.5])
def test_steered_wheel_sees_the_ground_velocity_rotated(delta_deg):
    """Forward speed u, wheel steered by δ: vx = u cos δ, vy = −u sin δ; contact z = gear z + 12·compression."""
    ctx, tab = _arrays()
    ctx[c.U], ctx[c.PSI] = 100.0, math.radians(123.0)
    tab[0, c.DELTA] = math.radians(delta_deg)
    inp = np.zeros((1, 5))
    c.wheel_inputs(ctx, tab, inp)
    d = math.radians(delta_deg)
    assert inp[0, 1] == pytest.approx(100.0 * FT * math.cos(d), rel=1e-12)
    assert inp[0, 2] == pytest.approx(-100.0 * FT * math.sin(d), abs=1e-12)
    assert tab[0, c.ZC] == pytest.approx(-120.0 + 12.0 * 0.5)
    assert tab[0, c.COS] == pytest.approx(math.cos(math.radians(123.0) + d))
    assert tab[0, c.SIN] == pytest.approx(math.sin(math.radians(123.0) + d))
    assert ctx[c.DCM:c.DCM + 9] == pytest.approx(_dcm(0.0, 0.0, math.radians(123.0)).ravel(), abs=1e-15)   # for resultant


def test_load_share_and_brake_current_by_side():
    ctx, tab = _arrays(side=1.0)
    inp = np.zeros((1, 5))
    c.wheel_inputs(ctx, tab, inp)
    assert inp[0, 0] == pytest.approx(30_000.0 * LBF * 0.5, rel=1e-12)
    assert inp[0, 3] == pytest.approx(0.9 * 12.0)          # right-side demand × current at full demand


def test_force_back_in_ned_keeps_magnitude_and_heading():
    """(F_N, F_E) = R(ψ_w)·(fx, fy) / LBF: |F| preserved, fx alone points along the wheel heading."""
    ctx, tab = _arrays()
    ctx[c.PSI] = math.radians(250.0)
    inp = np.zeros((1, 5))
    c.wheel_inputs(ctx, tab, inp)
    out = np.array([[-80_000.0, 5_000.0, 0.0, 0.0, 0.0]])
    assert c.wheel_forces(ctx, tab, inp, out) == -1
    f_n, f_e = tab[0, c.F_N], tab[0, c.F_E]
    assert math.hypot(f_n, f_e) == pytest.approx(math.hypot(-80_000.0, 5_000.0) / LBF, rel=1e-12)
    out[0, 1] = 0.0
    c.wheel_forces(ctx, tab, inp, out)
    assert math.degrees(math.atan2(-tab[0, c.F_E], -tab[0, c.F_N])) % 360.0 == pytest.approx(250.0)


@pytest.mark.parametrize("column, value", [(0, math.nan), (4, 500.0), (1, -math.inf)])
def test_screen_flags_nan_and_runaway(column, value):
    ctx, tab = _arrays()
    ctx[c.U], ctx[c.PSI] = 30.0, 0.3
    inp = np.zeros((2, 5))
    tab = np.vstack([tab, tab])
    c.wheel_inputs(ctx, tab, inp)
    out = np.array([[0.0, 0.0, 0.0, 0.0, 30.0 * FT / 0.58]] * 2)
    assert c.wheel_forces(ctx, tab, inp, out) == -1
    out[1, column] = value
    assert c.wheel_forces(ctx, tab, inp, out) == 1


def _dcm(phi, theta, psi):
    """Body → NED direction cosines (3-2-1), written out independently of fdm.model.body_to_ned."""
    rz = np.array([[math.cos(psi), -math.sin(psi), 0], [math.sin(psi), math.cos(psi), 0], [0, 0, 1]])
    ry = np.array([[math.cos(theta), 0, math.sin(theta)], [0, 1, 0], [-math.sin(theta), 0, math.cos(theta)]])
    rx = np.array([[1, 0, 0], [0, math.cos(phi), -math.sin(phi)], [0, math.sin(phi), math.cos(phi)]])
    return rz @ ry @ rx


@pytest.mark.parametrize("tyre_moment", [0.0, 1.0])
def test_resultant_gives_the_moment_about_the_cg_of_one_force_per_patch(tyre_moment):
    """JSBSim moves the resultant from the structural origin to the CG, adding (origin − CG) × F:
    the moment about the CG must equal Σ (P_k − CG) × F_k + t·M_k e_down (body axes), with the
    vertical force only on the detailed strut's wheels and F, M rotated to body axes by C_bnᵀ."""
    rng = np.random.default_rng(7)
    ctx = c.new_context(2)
    ctx[c.strut_block(2, 1)] = 1.0                       # unit 1: a detailed strut
    ctx[c.PHI], ctx[c.THETA], ctx[c.PSI] = 0.03, -0.05, 2.1
    ctx[c.TYRE_MOMENT] = tyre_moment
    ctx[c.DCM:c.DCM + 9] = _dcm(ctx[c.PHI], ctx[c.THETA], ctx[c.PSI]).ravel()   # as wheel_inputs leaves it
    cg = np.array([640.0, 2.0, -30.0])
    tab = np.zeros((3, c.COLUMNS))
    tab[:, c.GX], tab[:, c.GY], tab[:, c.ZC] = [200.0, 700.0, 700.0], [0.0, -150.0, 160.0], [-120.0, -110.0, -112.0]
    tab[:, c.UNIT] = [0, 1, 1]
    tab[:, [c.F_N, c.F_E, c.F_D, c.MZ]] = rng.normal(size=(3, 4)) * [3e4, 1e4, 5e4, 2e3]
    c.resultant(ctx, tab)
    dcm = _dcm(ctx[c.PHI], ctx[c.THETA], ctx[c.PSI])
    to_body = lambda p: np.array([-(p[0] - cg[0]), p[1] - cg[1], -(p[2] - cg[2])]) / 12.0   # structural in → body ft
    expect, local = np.zeros(3), np.zeros(3)
    for k in range(3):
        f_n = np.array([tab[k, c.F_N], tab[k, c.F_E], tab[k, c.F_D] if k > 0 else 0.0])
        local += f_n
        expect += np.cross(to_body(tab[k, [c.GX, c.GY, c.ZC]]), dcm.T @ f_n) + tyre_moment * tab[k, c.MZ] * dcm.T @ [0, 0, 1]
    force = ctx[[c.F_X, c.F_Y, c.F_Z]]
    assert force == pytest.approx(dcm.T @ local, rel=1e-12)
    about_cg = ctx[[c.M_ROLL, c.M_PITCH, c.M_YAW]] + np.cross(to_body(np.zeros(3)), force)
    assert about_cg == pytest.approx(expect, rel=1e-10, abs=1e-6)


def test_strut_is_stepped_one_step_ahead_of_the_read_penetration():
    """The load set from step k acts with JSBSim's forces of step k+1: on a penetration moving at a
    constant rate, the strut must see δ_{k+1} = 2δ_k − δ_{k−1} exactly (its record keeps δ_k), so
    its stroke and load equal those of a strut stepped on δ_{k+1} directly."""
    from gear_plugin.components import build
    from gear_plugin.components.struts import StrutS

    def ctx_with(strut, delta_ft):
        ctx = c.new_context(1)
        b = c.strut_block(1, 0)
        ctx[b], ctx[b + 1:b + 1 + c.STRUT_PARAMS], ctx[c.DT] = 1.0, strut._pv, 0.005
        strut.bind_state(ctx[b + 1 + c.STRUT_PARAMS:b + c.STRUT_BLOCK])
        ctx[c.STRUT + 2 + 1] = delta_ft * FT      # the last read penetration δ_{k−1}, m (record slot)
        return ctx

    lagged, direct = build("strut", "a320_nose"), build("strut", "a320_nose")
    lagged.reset(0.30), direct.reset(0.30)
    ctx, ref = ctx_with(lagged, 0.30 / FT), ctx_with(direct, 0.30 / FT)
    rate = 0.4 * 0.005                            # m per step
    for k in range(1, 40):
        ctx[c.STRUT] = (0.30 + rate * k) / FT     # δ_k, ft
        c.strut_loads(ctx, 1)
        ref[c.STRUT] = (0.30 + rate * (k + 1)) / FT
        ref[c.STRUT + 2 + 1] = ref[c.STRUT] * FT  # no extrapolation: δ* = δ_{k+1}
        c.strut_loads(ref, 1)
    assert lagged._s[StrutS.stroke] == pytest.approx(direct._s[StrutS.stroke], rel=1e-12)
    assert ctx[c.STRUT + 1] == pytest.approx(ref[c.STRUT + 1], rel=1e-12)
    assert ctx[c.STRUT + 2 + 1] == pytest.approx(0.30 + rate * 39, rel=1e-12)   # the record: δ_k as read
