"""Continued take-off procedure (gear_plugin/procedures/takeoff.py) on the 6-DoF aircraft."""
from __future__ import annotations

import json

import numpy as np
import pytest

from gear_plugin.paths import data_dir
from gear_plugin.reference.point_mass import Atmosphere, Phase, PointMass, PointMassAircraft, accelerate
from gear_plugin.scenario import load_scenario
from gear_plugin.simulation import Simulation

TAKEOFF = data_dir("scenarios") / "takeoff"


def _run(name: str, sets: list[str]):
    sim = Simulation(load_scenario(TAKEOFF / name, sets))
    try:
        return sim.run(progress=False)
    finally:
        sim.close()


@pytest.fixture(scope="module")
def aeo():
    """All engines, JSBSim's gear (no asymmetry: no pilot needed), the paper's elevation."""
    return _run("a320_oei_jsbsim.toml", ["procedure.engine_failure=none"])


def test_rotation_lift_off_and_screen_height(aeo):
    s, ts = aeo.summary, aeo.timeseries
    ev = s["events_s"]
    assert aeo.end_reason == "screen_height" and not s["stopped"]
    assert ev["rotation"] < ev["lift_off"] < ev["screen_height"]
    assert s["v_r_cas_mps"] == pytest.approx(72.0, abs=0.1)          # rotation at VR (CAS)
    assert s["v_lof_cas_mps"] > s["v_r_cas_mps"]
    h = ts["lowest_wheel_height_m"]
    assert h[-1] >= 10.668 > h[-2]                                     # ends at the 35 ft screen
    t, theta = ts["time_s"], ts["theta_deg"]
    ramp = (theta > 2.0) & (theta < 8.0) & (t > ev["rotation"])
    rate = np.polyfit(t[ramp], theta[ramp], 1)[0]
    assert rate == pytest.approx(3.0, rel=0.15)                        # the commanded 3 deg/s
    assert np.max(theta) < 12.5 + 1.0                                  # no overshoot of the target beyond 1 deg
    checks = {c["name"]: c for c in s["checks"]}                       # the take-off's own checks, not the RTO's
    assert set(checks) == {"takeoff_distance", "ground_lateral_excursion"}
    assert checks["takeoff_distance"]["value"] == s["takeoff_distance_m"] and checks["takeoff_distance"]["passed"]


def test_distances_are_the_cg_track_as_plain_floats(aeo):
    """The take-off distance is the CG's along-track travel from brake release to the screen, as the
    time series' runway frame gives it (fdm/state.py derive, vectorised), and a Python float: a numpy
    scalar from the state row would make the BFL's comparisons numpy booleans, which JSON refuses."""
    s, along = aeo.summary, aeo.timeseries["along_cg_m"]
    assert s["takeoff_distance_m"] == pytest.approx(along[-1] - along[0], rel=1e-12)
    assert type(s["takeoff_distance_m"]) is float and type(s["lift_off_distance_m"]) is float
    assert type(s["takeoff_distance_m"] <= 2500.0) is bool
    json.dumps(s, allow_nan=False)


def test_ground_roll_to_vr_matches_point_mass(aeo):
    """Distance from brake release to VR: the 6-DoF against the point-mass model on its coefficients."""
    s, ts = aeo.summary, aeo.timeseries
    i = int(np.argmax(ts["time_s"] >= s["events_s"]["rotation"]))
    pm = PointMass(PointMassAircraft.from_jsbsim_xml(data_dir("aircraft") / "gp_a320" / "gp_a320.xml", 73_500.0),
                   Atmosphere.isa(200.0))
    _, (x_pm, _), _ = accelerate(pm, s["v_r_cas_mps"], Phase(cuts=[None, None]))
    assert ts["along_cg_m"][i] - ts["along_cg_m"][0] == pytest.approx(x_pm, rel=0.02)


def test_engine_failure_lengthens_the_take_off(aeo):
    """One engine out at V_EF with the pilot on the centreline (detailed gear): the failed engine's
    thrust goes to zero, lift-off and the screen come later and further than with all engines."""
    oei = _run("a320_oei.toml", ["procedure.v_ef_mps=68.0"])
    s, ts = oei.summary, oei.timeseries
    assert s["v_ef_cas_mps"] == pytest.approx(68.0, abs=0.1)
    assert ts["thrust_right_n"][-1] < 1.0 < ts["thrust_left_n"][-1]
    assert s["takeoff_distance_m"] > aeo.summary["takeoff_distance_m"]
    assert s["lift_off_distance_m"] > aeo.summary["lift_off_distance_m"]
