"""simulation.record_rate_hz: the time series kept at rate_hz / n is the full-rate series at every n-th
step, plus the stop's step (independent reference: the same run recorded at every step)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from gear_plugin import load_scenario
from gear_plugin.paths import data_dir
from gear_plugin.simulation import BYTES_PER_VALUE, Simulation

PAPER = data_dir("scenarios") / "paper" / "rto_eha.toml"
SHORT = ["engines.cut_times_s=[12.0, 12.0]", "simulation.time_limit_s=30"]   # an RTO from ~29 m/s


def _run(overrides):
    sim = Simulation(load_scenario(PAPER, [*SHORT, *overrides]))
    try:
        return sim.run(progress=False)
    finally:
        sim.close()


@pytest.mark.parametrize("every", [4, 7])
def test_a_decimated_record_is_every_nth_row_of_the_full_one_and_the_stop(every):
    full, kept = _run([]), _run([f"simulation.record_rate_hz={200.0 / every!r}"])
    n = len(full.timeseries["time_s"])
    rows = sorted(set(range(0, n, every)) | {n - 1})   # the stop is the last step of an RTO
    assert kept.summary["stopped"] and kept.summary["record_rate_hz"] == pytest.approx(200.0 / every)
    for name, series in full.timeseries.items():
        assert np.array_equal(kept.timeseries[name], series[rows], equal_nan=True), name
    for key in ("accelerate_stop_distance_m", "stop_time_s", "brake_onset_time_s", "first_action_time_s"):
        assert kept.summary[key] == full.summary[key]   # from the rows kept in both


def _peaks(summary: dict) -> dict:
    """The summary's peaks of recorded channels (gear_plugin.extremes): speed, lateral acceleration,
    brake temperatures, gear loads, actuator power, request and winding temperature."""
    actuators = {w: (a["peak_power_w"], a["peak_request_w"], a["peak_winding_temperature_k"])
                 for w, a in summary["brake_actuators"].items()}
    loads = {u: {k: v for k, v in d.items() if k != "vertical_load_factor"} for u, d in summary["gear_peak_loads_n"].items()}
    return {"speed": summary["max_speed_mps"], "lateral": summary["max_abs_lateral_accel_cg_mps2"],
            "temperature": summary["peak_brake_temperature_k"], "loads": loads, "actuators": actuators}


@pytest.mark.parametrize("every", [10])
def test_a_decimated_record_summarises_the_peaks_of_every_step(every):
    """The paper RTO recorded at 20 Hz gives the same peaks, bit for bit, as the run recorded at every
    step (the reference), although its kept rows miss the lateral-acceleration peak."""
    full = _run([])
    kept = _run([f"simulation.record_rate_hz={200.0 / every!r}"])
    assert _peaks(kept.summary) == _peaks(full.summary)
    from_rows = float(np.max(np.abs(kept.timeseries["lateral_accel_cg_mps2"])))
    assert from_rows < full.summary["max_abs_lateral_accel_cg_mps2"]   # what the rows alone would say


def test_a_record_reaching_its_budget_is_thinned_to_every_other_row(monkeypatch):
    """With the budget cut to B = n // 3 rows of a run of n steps, the record is thinned twice (at steps
    ~B and ~2B; the next would be at ~4B > n): the rows kept are the full record's at every 4th step,
    plus the stop's."""
    from gear_plugin import simulation

    full = _run([])
    n = len(full.timeseries["time_s"])
    sim = Simulation(load_scenario(PAPER, SHORT))
    width = sim.state.width + 2 + len(sim.gear.channel_names()) + len(sim.procedure.channel_names())
    sim.close()
    monkeypatch.setattr(simulation, "RECORD_BUDGET_BYTES", (n // 3) * width * BYTES_PER_VALUE)
    thinned = _run([])
    every = round(200.0 / thinned.summary["record_rate_hz"])
    assert every == 4
    rows = sorted(set(range(0, n, every)) | {n - 1})
    for name, series in full.timeseries.items():
        assert np.array_equal(thinned.timeseries[name], series[rows], equal_nan=True), name
    assert thinned.summary["accelerate_stop_distance_m"] == full.summary["accelerate_stop_distance_m"]
    assert _peaks(thinned.summary) == _peaks(full.summary)


def test_the_longest_run_allowed_allocates_no_more_than_the_budget():
    """3,600 s + 600 s held at 5,000 Hz (21 M steps, ~4 GB at every step) allocates a record within
    RECORD_BUDGET_BYTES: it is thinned as it runs instead of being refused."""
    from gear_plugin import simulation

    sim = Simulation(load_scenario(PAPER, ["simulation.time_limit_s=3600", "simulation.hold_after_stop_s=600",
                                           "simulation.rate_hz=5000"]))
    try:
        sim.start()
        rows = sim._run.rows
        assert rows._rows.shape[0] == sim._run.row_limit
        assert rows._rows.nbytes * simulation.BYTES_PER_VALUE / 8 <= simulation.RECORD_BUDGET_BYTES
    finally:
        sim.close()


def test_a_record_rate_that_does_not_divide_the_step_rate_is_refused_in_one_line():
    out = subprocess.run([sys.executable, "-m", "gear_plugin.cli", "run", str(PAPER), "--set",
                          "simulation.record_rate_hz=30", "--out", "unused"], capture_output=True, text=True)
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
    assert "simulation.record_rate_hz" in out.stderr and "30" in out.stderr and "50 Hz" in out.stderr
