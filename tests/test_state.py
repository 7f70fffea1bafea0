"""The raw per-step state and its conversion to SI (gear_plugin/fdm/state.py), and the row store of
the run loop, against closed forms: rigid-body placement of the contact patches, F·v, block layout."""
from __future__ import annotations

import math

import numpy as np
import pytest

from gear_plugin import load_scenario
from gear_plugin.fdm import state as st
from gear_plugin.paths import data_dir
from gear_plugin.simulation import RowStore, Simulation

FT, LBF = 0.3048, 4.4482216152605


@pytest.fixture(scope="module")
def sim():
    s = Simulation(load_scenario(data_dir("scenarios") / "rto_calm_jsbsim.toml", ["runway.heading_deg=30"]))
    yield s
    s.close()


def _rows(state, psi_rad, n_ft=100.0, e_ft=-40.0):
    raw = np.array([state.read(), state.read()])
    raw[:, [st.PHI, st.THETA]] = 0.0
    raw[:, st.PSI] = psi_rad
    raw[:, st.N], raw[:, st.E] = n_ft, e_ft
    return raw


@pytest.mark.parametrize("turn_deg", [0.0, 90.0])
def test_contact_patch_is_cg_plus_rotated_arm(sim, turn_deg):
    """Level aircraft at heading runway + turn: along/cross offsets of each patch from the CG are the
    body arm rotated by the turn (turn 0: (arm_x, arm_y); turn 90°: (−arm_y, arm_x))."""
    state = sim.state
    raw = _rows(state, math.radians(30.0 + turn_deg))
    out = state.derive(raw, t0=raw[0, st.TIME])
    c30, s30 = math.cos(math.radians(30)), math.sin(math.radians(30))
    assert out["along_cg_m"][0] == pytest.approx(FT * (100.0 * c30 - 40.0 * s30), rel=1e-12)
    assert out["cross_cg_m"][0] == pytest.approx(FT * (-100.0 * s30 - 40.0 * c30), rel=1e-12)
    for k, gear in enumerate(state.gears):
        gx, gy, gz, comp = raw[0, state.gear_at + 4 * k: state.gear_at + 4 * k + 4]
        arm_x, arm_y = -(gx - raw[0, st.CGX]) / 12 * FT, (gy - raw[0, st.CGY]) / 12 * FT
        d_along = out[f"along_{gear}_m"][0] - out["along_cg_m"][0]
        d_cross = out[f"cross_{gear}_m"][0] - out["cross_cg_m"][0]
        expect = (arm_x, arm_y) if turn_deg == 0.0 else (-arm_y, arm_x)
        assert (d_along, d_cross) == pytest.approx(expect, abs=1e-9)
    assert out["heading_deg"][0] == pytest.approx((30.0 + turn_deg) % 360.0)
    assert out["time_s"][0] == 0.0


def test_aero_power_is_force_dot_velocity(sim):
    raw = _rows(sim.state, 0.0)
    raw[:, [st.U, st.V, st.W, st.FX, st.FY, st.FZ]] = 200.0, 3.0, -1.0, -5_000.0, 100.0, 20_000.0
    out = sim.state.derive(raw, 0.0)
    expect = (-5_000.0 * 200.0 + 100.0 * 3.0 - 20_000.0) * LBF * FT
    assert out["aero_power_w"][0] == pytest.approx(expect, rel=1e-12)
    assert out["u_body_mps"][0] == pytest.approx(200.0 * FT)


def test_row_store_keeps_rows_when_it_grows():
    rows = RowStore(3, capacity=4)
    n = 4 * 4 + 5                       # grows three times
    for k in range(n):
        rows.next()[:] = (k, 2 * k, -k)
        assert len(rows) == k + 1
    table = rows.array()
    assert table.shape == (n, 3)
    assert np.array_equal(table[:, 0], np.arange(n)) and np.array_equal(table[:, 2], -np.arange(n))
    assert RowStore(2).array().shape == (0, 2)


def test_extra_properties_are_read_once_and_found_by_name(sim):
    """A gear mode's per-step properties: those the state reads anyway are not read twice."""
    aircraft = sim.aircraft
    extra = ("velocities/p-rad_sec", "velocities/u-fps", "velocities/r-rad_sec")
    state = st.AircraftState(aircraft, extra)
    assert state.width == sim.state.width + 2
    raw = state.read()
    assert tuple(raw[c] for c in state.columns(extra)) == tuple(aircraft.props.get(q) for q in extra)
    assert state.columns(extra[1:2]) == (st.U,)
    assert state.columns(()) == ()
