"""A run on a reused loaded aircraft (gear_plugin/fdm/reuse.py) is bit-identical to a run on a fresh load.

Independent reference: the same scenario run with reuse off (``GEAR_PLUGIN_NO_REUSE=1``), which loads
JSBSim's aircraft from its files. Each case runs on an aircraft that served a disturbing run before it
(every command and setting a run can leave behind changed: rudder, steering, flaps, wind, yaw rate,
wet friction, spoilers, reversers, a landing's airborne start), and its whole time series and summary
must equal the fresh run's to the last bit. The cases vary a field of every scenario section a study
can vary.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from gear_plugin import load_scenario
from gear_plugin.errors import SimulationError
from gear_plugin.fdm import reuse
from gear_plugin.fdm.state import VG
from gear_plugin.paths import data_dir
from gear_plugin.simulation import Simulation

PAPER = data_dir("scenarios") / "paper" / "rto_eha.toml"
SHORT = ["engines.cut_times_s=[12.0, 12.0]", "simulation.time_limit_s=30"]   # a short RTO: braking from ~29 m/s to a stop
DISTURB = ["controls.rudder_deg=4", "controls.tiller=0.3", "controls.flaps=0.5", "wind.speed_mps=12",
           "wind.from_deg=270", "initial.yaw_rate_dps=1.5", "runway.surface=\"wet\"", "engines.spoilers=true",
           "engines.reverser=true", "atmosphere.isa_delta_t_k=25", "initial.misalignment_deg=-5"]
CASES = {
    "base": [],
    "initial": ["initial.misalignment_deg=3", "initial.ground_speed_mps=10"],
    "wind_atmosphere": ["wind.speed_mps=8", "wind.from_deg=90", "atmosphere.isa_delta_t_k=-15"],
    "runway": ["runway.surface=\"wet\"", "runway.elevation_m=1600", "runway.heading_deg=270", "runway.latitude_deg=40"],
    "controls": ["controls.rudder_deg=-3", "controls.nose_steering_deg=2", "controls.nose_wheel_steering=\"off\""],
    "engines": ["engines.thrust_max_n=95000", "engines.cut_to=\"idle\"", "engines.spoilers=true"],
    "autobrake": ["autobrake.demand=0.6", "autobrake.arm_speed_mps=10"],
    "gear": ["gear.actuator=\"ema\"", "gear.brake=\"carbon\"", "gear.substeps=2", "gear.legs=\"rigid\""],
    "parameters": ["gear.units.RIGHT_MAIN.parameters.brake.effectiveness=0.9"],
    "pilot": ["pilot.mode=\"on\""],
    "jsbsim_gear_wet": ["gear.model=\"jsbsim\"", "runway.surface=\"wet\""],
    "mass": ["aircraft.mass_kg=64000"],
    "far_rto": ["procedure.kind=\"rto\"", "procedure.v_ef_mps=30", "simulation.time_limit_s=40"],
}
OTHER_FILES = {   # cases on another file: (file, overrides); the disturbing run adds DISTURB
    "takeoff": ("takeoff/a320_oei.toml", ["simulation.time_limit_s=12"]),
    "shipped_aircraft": ("rto_calm_jsbsim.toml", ["aircraft.model=\"737\"", "aircraft.mass_kg=52000",
                                                   "simulation.time_limit_s=12"]),
}


def _run(overrides: list[str], path=PAPER, short=SHORT):
    sim = Simulation(load_scenario(path, [*short, *overrides]))
    try:
        return sim.run(progress=False)
    finally:
        sim.close()


def _same(a, b) -> tuple[list[str], bool]:
    """(channels that differ in any bit, whether the summaries without the meta block are equal)."""
    differ = [k for k in a.timeseries if not np.array_equal(a.timeseries[k], b.timeseries[k], equal_nan=True)]
    strip = [json.dumps({k: v for k, v in r.summary.items() if k != "meta"}, sort_keys=True, default=str) for r in (a, b)]
    return differ, strip[0] == strip[1]


@pytest.mark.parametrize("case", sorted(CASES))
def test_reused_aircraft_run_is_bit_identical_to_a_fresh_load(case, monkeypatch):
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "1")
    fresh = _run(CASES[case])
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0")
    reuse.clear()
    disturb = DISTURB if case != "far_rto" else [  # an RTO's reversers are the procedure's
        *(d for d in DISTURB if not d.startswith("engines.")), "procedure.reversers=true"]
    _run([*CASES[case], *disturb])          # loads the aircraft and leaves it disturbed, kept
    kept = sum(len(v) for v in reuse._IDLE.values())
    reused = _run(CASES[case])              # takes that aircraft (same edited XML)
    assert kept == 1 and sum(len(v) for v in reuse._IDLE.values()) == 1   # taken and given back: reused
    assert _same(fresh, reused) == ([], True)


@pytest.mark.parametrize("case", sorted(OTHER_FILES))
def test_a_take_off_or_a_shipped_aircraft_after_a_disturbed_run_is_bit_identical(case, monkeypatch):
    """A continued take-off, and a JSBSim aircraft on JSBSim's gear, on an aircraft a disturbed run used."""
    path, overrides = data_dir("scenarios") / OTHER_FILES[case][0], OTHER_FILES[case][1]
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "1")
    fresh = _run(overrides, path, [])
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0")
    reuse.clear()
    disturb = [d for d in DISTURB if case != "shipped_aircraft" or "rudder" not in d]   # (a JSBSim aircraft: no gp/rudder-max-deg)
    _run([*overrides, *disturb, "procedure.kind=\"scheduled\"", "simulation.time_limit_s=14"], path, [])
    reused = _run(overrides, path, [])
    assert sum(len(v) for v in reuse._IDLE.values()) == 1   # the same aircraft: taken, then given back
    assert _same(fresh, reused) == ([], True)


def test_a_landing_neither_takes_nor_keeps_a_loaded_aircraft(monkeypatch):
    """Landings load fresh (fdm/reuse.py: JSBSim's initial-condition object keeps round-off of the last
    airborne start): two landings in turn are each bit-identical to a fresh one."""
    path = data_dir("scenarios") / "landing" / "med_dry.toml"
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "1")
    fresh = _run(["simulation.time_limit_s=12"], path, [])
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0")
    reuse.clear()
    _run(["simulation.time_limit_s=12", "landing.flaps=\"1+F\"", "wind.speed_mps=10"], path, [])
    again = _run(["simulation.time_limit_s=12"], path, [])
    assert not reuse._IDLE
    assert _same(fresh, again) == ([], True)


def test_a_changed_aircraft_is_loaded_not_reused(monkeypatch):
    """A different edited XML (another mass) is another key: nothing is taken from the other's aircraft."""
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0")
    reuse.clear()
    _run([])
    _run(["aircraft.mass_kg=60000"])
    assert len(reuse._IDLE) == 2


def test_user_stepping_does_not_hand_back_its_aircraft(monkeypatch):
    """A run stepped from user code may set any property: its aircraft is not kept."""
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0")
    reuse.clear()
    sim = Simulation(load_scenario(PAPER, SHORT))
    sim.start()
    while sim.step():
        sim.fdm["fcs/rudder-cmd-norm"] = 0.5
    sim.finish()
    sim.close()
    assert not reuse._IDLE


@pytest.mark.parametrize("reused", [False, True])
def test_a_divergence_says_whether_the_aircraft_was_reused(monkeypatch, reused):
    """The divergence message names the quantity and the time, and a reused aircraft with the switch that
    loads it afresh (a run that diverges only there points at the reuse, not at the physics)."""
    calm = data_dir("scenarios") / "rto_calm_jsbsim.toml"
    short = ["simulation.time_limit_s=0.1"]
    monkeypatch.setenv(reuse.NO_REUSE_ENV, "0" if reused else "1")
    reuse.clear()
    _run([], calm, short)
    sim = Simulation(load_scenario(calm, short))
    try:
        sim.start()
        read = sim._run.read

        def nan_speed(plan, row):   # the state read with the ground speed made NaN
            read(plan, row)
            row[VG] = np.nan
        sim._run.read = nan_speed
        with pytest.raises(SimulationError, match=r"ground speed NaN\) at t = 0\.000 s") as err:
            sim.step()
        assert sim.aircraft.reused is reused and (reuse.NO_REUSE_ENV in str(err.value)) is reused
    finally:
        sim.close()
