"""Oleo-pneumatic strut against the closed-form gas spring and orifice law written out here."""
from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gear_plugin.components import ComponentError, build, load_variant

G0 = 9.80665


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


@pytest.mark.parametrize("variant, share", [("a320_main", 0.46), ("a320_nose", 0.08)])
def test_static_at_mtow_is_near_mid_stroke(variant, share):
    """73.5 t, 8 % on the nose gear, 46 % on each main gear (docs)."""
    strut = build("strut", variant)
    s = strut.static_stroke(share * 73_500 * G0)
    assert 0.4 < s / strut.p["max_stroke"] < 0.6
    if variant == "a320_main":
        assert strut.p["max_stroke"] == pytest.approx(0.47)


def test_damping_sign_and_v_squared_scaling():
    v = values("a320_main")
    strut = build("strut", "a320_main")
    s, rate = 0.2, 0.8
    base = strut.force(s, 0.0)
    c = v["fluid_density"] * v["hydraulic_area"] ** 3 / (2 * v["discharge_coefficient"] ** 2 * v["orifice_area"] ** 2)
    assert strut.force(s, rate) - base == pytest.approx(c * rate * rate, rel=1e-12)
    assert strut.force(s, 2 * rate) - base == pytest.approx(4 * (strut.force(s, rate) - base), rel=1e-12)
    c_recoil = c * (v["orifice_area"] / v["recoil_orifice_area"]) ** 2
    assert strut.force(s, -rate) - base == pytest.approx(-c_recoil * rate * rate, rel=1e-12)


def test_end_stops():
    v = values("a320_main")
    strut = build("strut", "a320_main")
    s_max, k = v["max_stroke"], v["stop_stiffness"]
    assert strut.force(s_max + 0.01, 0.0) == pytest.approx(gas(v, s_max) + 0.01 * k, rel=1e-12)
    assert strut.force(-0.01, 0.0) == pytest.approx(gas(v, 0.0) - 0.01 * k, rel=1e-12)
    assert strut.static_stroke(gas(v, s_max) + 1e6) == pytest.approx(s_max + 1e6 / k)


def test_force_table_is_the_static_curve():
    v = values("a320_main")
    table = build("strut", "a320_main").force_table(11)
    assert len(table) == 11 and table[0][0] == 0.0 and table[-1][0] == pytest.approx(v["max_stroke"])
    for s, f in table:
        assert f == pytest.approx(gas(v, s), rel=1e-12)
    assert all(b[1] > a[1] for a, b in zip(table, table[1:]))
    with pytest.raises(ComponentError, match="n = 1"):
        build("strut", "a320_main").force_table(1)


@settings(max_examples=100, deadline=None)
@given(s=st.floats(-0.05, 0.52), ds=st.floats(1e-6, 0.05), rate=st.floats(-5.0, 5.0))
def test_property_finite_and_monotone_in_stroke(s, ds, rate):
    strut = build("strut", "a320_main")
    f = strut.force(s, rate)
    assert math.isfinite(f)
    assert strut.force(s + ds, rate) > f


def test_bad_parameters_raise_clear_errors():
    with pytest.raises(ComponentError, match="max_stroke") as exc:
        build("strut", "a320_main", {"max_stroke": 0.7})         # A·s_max > V0
    assert "0.7" in str(exc.value) and "allowed" in str(exc.value)
    with pytest.raises(ComponentError, match="polytropic_index"):
        build("strut", "a320_main", {"polytropic_index": 0.5})
