"""Oleo-pneumatic strut with tyres in series against closed forms written out here, the drop rig
against the energy conservation law, the tyre data against TR R-64 as tyre_properties.py writes it."""
from __future__ import annotations

import math

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from gear_plugin.components import ComponentError, build, load_variant
from gear_plugin.components.drop_rig import LIMIT_SINK_MPS, MAIN_SHARE, MLW_KG, drop
from gear_plugin.components.tyre_properties import A320_MAIN, A320_NOSE

G0 = 9.80665
W = 73_500 * G0
STATIC = {"a320_main": W * (1 - (17.71 - 16.582) / 12.64) / 2, "a320_nose": W * (17.71 - 16.582) / 12.64}


def values(variant: str) -> dict[str, float]:
    return load_variant("strut", variant).values()


def gas(v: dict[str, float], s: float) -> float:
    a = v["piston_area"]
    return a * (v["gas_pressure"] * (v["gas_volume"] / (v["gas_volume"] - a * s)) ** v["polytropic_index"]
                - v["atmospheric_pressure"])


@pytest.mark.parametrize("variant", ["a320_main", "a320_nose"])
def test_static_stroke_closed_form_and_round_trip(variant):
    v = values(variant)
    strut = build("strut", variant)
    for s in (0.05, 0.2, 0.35):
        load = gas(v, s)
        assert strut.static_stroke(load) == pytest.approx(s, rel=1e-9)
        assert strut.force(strut.static_stroke(load), 0.0) == pytest.approx(load, rel=1e-9)
    assert strut.static_stroke(0.5 * gas(v, 0.0)) == 0.0


@pytest.mark.parametrize("variant", ["a320_main", "a320_nose"])
def test_static_at_mtow_inside_the_stroke_at_the_design_pressure_ratio(variant):
    """Currey's sizing: static pressure = 4 x extended; the static point lies inside the stroke."""
    v, strut = values(variant), build("strut", variant)
    s, d = strut.static(STATIC[variant])
    assert 0.0 < s < v["max_stroke"] and 0.0 < d < 0.3 * v["tyre_offset"] / 0.03   # < 30 % of the section width
    volume = v["gas_volume"] - v["piston_area"] * s
    pressure = v["gas_pressure"] * (v["gas_volume"] / volume) ** v["polytropic_index"]
    assert pressure / v["gas_pressure"] == pytest.approx(4.0, rel=0.01)
    assert strut.static_load(s + d) == pytest.approx(STATIC[variant], rel=1e-8)


@pytest.mark.parametrize("variant, tyre", [("a320_main", A320_MAIN), ("a320_nose", A320_NOSE)])
def test_tyre_in_series_is_tr_r64_at_the_static_load(variant, tyre):
    """The strut's linear tyre is the large-deflection line of TR R-64 eq. 24 (tyre_properties.py)."""
    strut = build("strut", variant)
    per_tyre = STATIC[variant] / strut.p["tyres"]
    assert strut.tyre_deflection(STATIC[variant]) == pytest.approx(tyre.deflection(per_tyre), rel=0.02)


def test_damping_sign_and_v_squared_scaling():
    v = values("a320_main")
    strut = build("strut", "a320_main")
    s, rate = 0.2, 0.8
    friction = v["seal_friction"] * math.tanh(rate / v["friction_velocity"])
    base = strut.force(s, 0.0)
    c = v["fluid_density"] * v["hydraulic_area"] ** 3 / (2 * v["discharge_coefficient"] ** 2 * v["orifice_area"] ** 2)
    assert strut.force(s, rate) - base == pytest.approx(c * rate * rate + friction, rel=1e-12)
    c_recoil = c * (v["orifice_area"] / v["recoil_orifice_area"]) ** 2
    assert strut.force(s, -rate) - base == pytest.approx(-c_recoil * rate * rate - friction, rel=1e-12)


def test_end_stops():
    v = values("a320_main")
    strut = build("strut", "a320_main")
    s_max, k = v["max_stroke"], v["stop_stiffness"]
    assert strut.force(s_max + 0.01, 0.0) == pytest.approx(gas(v, s_max) + 0.01 * k, rel=1e-12)
    assert strut.force(-0.01, 0.0) == pytest.approx(gas(v, 0.0) - 0.01 * k, rel=1e-12)
    assert strut.static_stroke(gas(v, s_max) + 1e6) == pytest.approx(s_max + 1e6 / k)


@pytest.mark.parametrize("s", [-0.01, 0.0, 0.1, 0.3, 0.4, 0.42])
def test_spring_energy_is_the_integral_of_the_spring_force(s):
    strut = build("strut", "a320_main")
    n = 20000
    h = s / n
    integral = sum(strut.spring_force((k + 0.5) * h) for k in range(n)) * h   # midpoint rule
    assert strut.spring_energy(s) == pytest.approx(integral, rel=1e-6, abs=1e-6)


@settings(max_examples=100, deadline=None)
@given(s=st.floats(-0.05, 0.45), ds=st.floats(1e-6, 0.05), rate=st.floats(-5.0, 5.0))
def test_property_finite_and_monotone_in_stroke(s, ds, rate):
    strut = build("strut", "a320_main")
    f = strut.force(s, rate)
    assert math.isfinite(f)
    assert strut.force(s + ds, rate) > f


def test_step_settles_on_the_static_curve():
    """Held at a penetration, the stroke relaxes to the closed-form static equilibrium."""
    strut = build("strut", "a320_main")
    strut.reset(0.2)
    target = 0.42
    for _ in range(4000):
        strut.step(target, 0.005)
    assert strut.force_n == pytest.approx(strut.static_load(target), rel=1e-4)
    assert strut.stroke_m == pytest.approx(strut.static_stroke(strut.static_load(target)), abs=1e-5)


def test_drop_test_limit_sink_energy_balance_and_stroke():
    """CS 25.473 limit case: one main gear's share of the MLW at 3.05 m/s, lift = weight."""
    strut = build("strut", "a320_main")
    m = MAIN_SHARE * MLW_KG
    res = drop(strut, m, LIMIT_SINK_MPS)
    assert res.energy_residual < 0.01
    assert 0.0 < res.max_stroke_m < strut.p["max_stroke"]
    # all the kinetic energy went into the gear at the deepest point (v = 0 there)
    k = int(res.penetration_m.argmax())
    assert abs(res.velocity_mps[k]) < 0.01 * LIMIT_SINK_MPS
    assert 0.5 < res.gear_efficiency < 1.0 and 0.5 < res.strut_efficiency < 1.0
    assert res.peak_force_n * res.penetration_m[k] * res.gear_efficiency == pytest.approx(
        0.5 * m * LIMIT_SINK_MPS ** 2, rel=0.01)


def test_drop_without_damping_returns_the_energy():
    """No orifice losses, no friction: the mass leaves the ground at its sink speed (conservative)."""
    strut = build("strut", "a320_main", {"orifice_area": 1.0, "recoil_orifice_area": 1.0, "seal_friction": 0.0})
    res = drop(strut, 29_000.0, 2.0, duration_s=1.5)
    off = res.force_n == 0.0
    later = off & (res.time_s > res.time_s[res.penetration_m.argmax()])
    assert later.any()
    assert -res.velocity_mps[later][0] == pytest.approx(2.0, rel=0.01)


@pytest.mark.parametrize("variant", ["a320_main", "a320_nose"])
def test_bearing_friction_against_the_cantilever_closed_form(variant):
    """F_b = μ_b·(N_u + N_l)·tanh(ṡ/v_f) with the bearing reactions of the piston as a beam on two
    supports: moment about the lower bearing N_u·d = Q·l, force balance N_l = Q + N_u; l = l0 − s,
    d = d0 + s (the upper bearing rides up with the piston)."""
    v, strut = values(variant), build("strut", variant)
    for s in (0.0, 0.15, 0.3):
        for q in (5.0e4, -2.0e5):
            for rate in (0.3, -0.05, 0.002):
                arm, spacing = v["bearing_arm"] - s, v["bearing_spacing"] + s
                upper = abs(q) * arm / spacing
                lower = abs(q) + upper
                assert lower * spacing == pytest.approx(abs(q) * (arm + spacing), rel=1e-12)   # moment about N_u
                expected = v["bearing_friction"] * (upper + lower) * math.tanh(rate / v["friction_velocity"])
                assert strut.bearing_force(s, rate, q) == pytest.approx(expected, rel=1e-12)
                assert strut.force(s, rate, q) - strut.force(s, rate) == pytest.approx(expected, rel=1e-9)
    assert strut.bearing_force(0.2, 0.5, 0.0) == 0.0


def test_step_under_drag_load_solves_the_force_balance_and_books_the_bearing_work():
    """One backward-Euler step with Q held: the tyre load equals F_gas + F_d + (F_seal + F_b)·tanh at the
    new stroke rate, the bearings' lever arms taken at the step's start; W_b grows by F_b·ṡ·h."""
    v, strut = values("a320_main"), build("strut", "a320_main")
    strut.reset(0.35)
    s0, h, q = strut.stroke_m, 0.005, 1.5e5
    f = strut.step(0.35 + 0.004, h, q)
    s = strut.stroke_m
    rate = (s - s0) / h
    th = math.tanh(rate / v["friction_velocity"])
    arm, spacing = v["bearing_arm"] - s0, v["bearing_spacing"] + s0
    bearing = v["bearing_friction"] * q * (2.0 * arm + spacing) / spacing
    c = v["fluid_density"] * v["hydraulic_area"] ** 3 / (2 * v["discharge_coefficient"] ** 2 * v["orifice_area"] ** 2)
    assert rate > 0.0
    assert f == pytest.approx(gas(v, s) + c * rate * rate + (v["seal_friction"] + bearing) * th, rel=1e-9)
    assert strut.bearing_work_j == pytest.approx(bearing * th * rate * h, rel=1e-12)
    assert strut.friction_work_j == pytest.approx(v["seal_friction"] * th * rate * h, rel=1e-12)


def _balance(s: float, v: dict[str, float], s0: float, delta: float, h: float, q: float) -> float:
    """The backward-Euler force balance written out: F_gas(clip(s)) + F_stop + c·ṡ|ṡ| + (F_seal + F_b)·tanh(ṡ/v_f)
    − N_t·k_t·max(δ − s − d0, 0), ṡ = (s − s0)/h, the bearings' arms at s0 (clipped to the stroke)."""
    s_max, k = v["max_stroke"], v["stop_stiffness"]
    f = gas(v, min(max(s, 0.0), s_max)) + (k * (s - s_max) if s > s_max else k * s if s < 0.0 else 0.0)
    rate = (s - s0) / h
    orifice = v["orifice_area"] if rate > 0.0 else v["recoil_orifice_area"]
    c = v["fluid_density"] * v["hydraulic_area"] ** 3 / (2 * v["discharge_coefficient"] ** 2 * orifice ** 2)
    sc = min(max(s0, 0.0), s_max)
    arm, spacing = v["bearing_arm"] - sc, v["bearing_spacing"] + sc
    coulomb = v["seal_friction"] + v["bearing_friction"] * abs(q) * (2.0 * arm + spacing) / spacing
    tyre = v["tyres"] * v["tyre_stiffness"] * max(delta - s - v["tyre_offset"], 0.0)
    return f + c * rate * abs(rate) + coulomb * math.tanh(rate / v["friction_velocity"]) - tyre


@settings(max_examples=300, deadline=None)
@example(variant="a320_nose", s0=0.0, last_rate=0.1875, move=0.0, q=1385.0)   # false position stalled at 4.2e-5 m
@given(variant=st.sampled_from(["a320_main", "a320_nose"]), s0=st.floats(0.0, 1.0), last_rate=st.floats(-1.0, 1.0),
       move=st.floats(-4e-3, 4e-3), q=st.floats(-2e5, 2e5))
def test_step_lands_on_the_root_of_the_balance_from_any_start(variant, s0, last_rate, move, q):
    """Whatever last rate the Newton start s0 + ṡ_last·h is taken from, also in the knee of the friction's
    tanh (small |ṡ|, where Newton leaves the bracket), the step's stroke is the root of the balance
    above as scipy's brentq finds it (to 1e-13 m) within 1e-9 m."""
    from scipy.optimize import brentq

    v, strut = values(variant), build("strut", variant)
    s_start = s0 * v["max_stroke"]
    strut.reset(0.2)
    strut._s[:] = 0.0
    strut.stroke_m, strut.stroke_rate_mps = s_start, last_rate
    h = 0.005
    delta = s_start + strut.tyre_deflection(strut.gas_force(s_start)) + move
    strut.step(delta, h, q)
    root = brentq(_balance, s_start - 0.2, s_start + 0.2, args=(v, s_start, delta, h, q), xtol=1e-13, rtol=1e-15)
    assert strut.stroke_m == pytest.approx(root, abs=1e-9)


def test_bearing_friction_off_is_the_strut_without_drag_load():
    """μ_b = 0 under any load steps bit for bit as Q = 0 (the setting that reproduces the earlier runs)."""
    on, off = build("strut", "a320_main", {"bearing_friction": 0.0}), build("strut", "a320_main")
    on.reset(0.3)
    off.reset(0.3)
    for k in range(200):
        target = 0.3 + 0.05 * math.sin(0.05 * k)
        assert on.step(target, 0.005, 3.0e5) == off.step(target, 0.005, 0.0)
    assert on.stroke_m == off.stroke_m and on.bearing_work_j == 0.0 == off.bearing_work_j


def test_touchdown_energy_balance_with_bearing_friction():
    """Spin-up touchdown (70 m/s, compliant leg): the bearings load with |F_leg| of the previous step;
    the vertical energy balance closes with W_b (< 1e-3 of the energy put in, W_b itself ~10 %), and
    W_b is the sum of μ_b·|F_leg,k−1|·(2l + d)/d·tanh(ṡ_k/v_f)·ṡ_k·h rebuilt from the records."""
    import numpy as np

    from gear_plugin.components.drop_rig import touchdown
    from gear_plugin.components.wheel import WheelStation

    v, strut = values("a320_main"), build("strut", "a320_main")
    stations = [WheelStation(build("tyre", "lugre_dry"), build("wheel", "a320_main")) for _ in range(2)]
    dt = 1e-4
    td = touchdown(strut, stations, build("leg", "a320_main"), MAIN_SHARE * MLW_KG, LIMIT_SINK_MPS, 70.0,
                   dt=dt, duration_s=0.5)
    res = td.drop
    e_in = float(np.max(res.energy_in_j))
    assert res.energy_residual < 1e-3
    assert strut.bearing_work_j > 0.05 * e_in
    s = np.clip(res.stroke_m, 0.0, v["max_stroke"])
    rate = np.diff(res.stroke_m) / dt
    arm, spacing = v["bearing_arm"] - s[:-1], v["bearing_spacing"] + s[:-1]
    rebuilt = np.sum(v["bearing_friction"] * np.abs(td.leg_force[:-1]) * (2 * arm + spacing) / spacing
                     * np.tanh(rate / v["friction_velocity"]) * rate * dt)
    assert strut.bearing_work_j == pytest.approx(rebuilt, rel=1e-9)


def test_bad_parameters_raise_clear_errors():
    with pytest.raises(ComponentError, match="max_stroke") as exc:
        build("strut", "a320_main", {"max_stroke": 0.7})         # A·s_max > V0
    assert "0.7" in str(exc.value) and "allowed" in str(exc.value)
    with pytest.raises(ComponentError, match="polytropic_index"):
        build("strut", "a320_main", {"polytropic_index": 0.5})
    with pytest.raises(ComponentError, match="bearing_arm") as exc:
        build("strut", "a320_main", {"bearing_arm": 0.3})        # axle above the lower bearing at full stroke
    assert "0.3" in str(exc.value) and "max_stroke" in str(exc.value)
    with pytest.raises(ComponentError, match="drop rig"):
        drop(build("strut", "a320_main"), -1.0, 3.0)


def test_static_table_is_the_static_curve():
    """The trim table (penetration, load): strictly increasing, each point on the static curve."""
    strut = build("strut", "a320_main")
    table = strut.static_table(21, 1.0e6)
    assert table[0] == (0.0, 0.0) and table[-1][1] == pytest.approx(1.0e6)
    assert all(b[0] > a[0] for a, b in zip(table, table[1:]))
    for d, f in table[1:]:
        assert strut.static_load(d) == pytest.approx(f, rel=1e-8)
    with pytest.raises(ComponentError, match="static_table"):
        strut.static_table(1, 1.0e6)


def test_drop_rig_command_prints_and_plots(tmp_path, capsys):
    from gear_plugin.components.drop_rig import main

    png = tmp_path / "drop.png"
    assert main(["--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "efficiency" in capsys.readouterr().out
    assert main(["--strut", "nope"]) == 2



def test_the_trim_tables_kept_are_bounded_and_each_is_its_struts_gas_curve(monkeypatch):
    """gear_modes/struts.py keeps the trim table of each strut parameter set (a study repeats them), and
    components/struts.py the static table under it, each at most TABLES_KEPT (gear_plugin.memo). Each
    table's row (penetration, load) above the preload is the closed-form gas force at the stroke
    left after the tyre's deflection."""
    from gear_plugin import units
    from gear_plugin.components import struts as component
    from gear_plugin.gear_modes import struts

    monkeypatch.setattr(struts, "_GATE_TABLES", {})
    monkeypatch.setattr(component, "_STATIC_TABLES", {})
    v = values("a320_main")
    for k in range(component.TABLES_KEPT + 4):
        p = {**v, "gas_pressure": v["gas_pressure"] * (1.0 + 0.01 * k)}
        strut = build("strut", "a320_main", {"gas_pressure": p["gas_pressure"]})
        text = struts._gate_table(strut)
        assert len(struts._GATE_TABLES) <= component.TABLES_KEPT and len(component._STATIC_TABLES) <= component.TABLES_KEPT
        rows = [tuple(map(float, line.split())) for line in text.split("\n") if line]
        assert len(rows) == struts.TABLE_POINTS
        for x_ft, f_lbf in rows[100:400:100]:   # loads between the preload gas(p, 0) and gas(p, max_stroke)
            load = f_lbf * units.LBF
            assert gas(p, x_ft * units.FT - strut.tyre_deflection(load)) == pytest.approx(load, rel=1e-7)
