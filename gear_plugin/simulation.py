"""One scenario run: JSBSim aircraft + engines + a procedure + a gear mode, stepped to its end.

Per JSBSim step k (dt = 1/rate):
    1. read the aircraft state (raw JSBSim values, stored as they are: fdm/state.py converts the
       whole run to SI afterwards);
    2. procedure (gear_plugin/procedures, the Procedure interface): its commands — engines,
       spoilers, reversers, pilot orders — and the brake demand (the paper's: the RTO autobrake);
    3. gear mode (gear_plugin/gear_modes, the GearMode interface): apply the demand (``jsbsim``:
       JSBSim brake commands; ``detailed``: tyre forces) and record its channels;
    4. fdm.run().
The run ends at the procedure's end condition (an RTO: full stop) or at the time limit, and says which.
"""
from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from tqdm import tqdm

from gear_plugin import extremes, units
from gear_plugin.checks import evaluate_checks
from gear_plugin.errors import SimulationError
from gear_plugin.explain import explain_checks
from gear_plugin.extremes import RunSeries, series_abs_max, series_max
from gear_plugin.fdm import reuse
from gear_plugin.fdm.model import AircraftModel
from gear_plugin.fdm.state import TIME, VG, AircraftState
from gear_plugin.gear_modes import GearMode, make_gear_mode
from gear_plugin.gear_system import braked_weight_share
from gear_plugin.procedures import Procedure, make_procedure
from gear_plugin.provenance import meta_block
from gear_plugin.scenario import Scenario, ScenarioError
from gear_plugin.unit_names import slug

# memory a run keeps per recorded value (row table, SI series, summary, CSV writing), bytes; measured:
# rto_eha detailed at 2000 Hz, 185 MB more for 40 000 more rows of 115 values (4.6 kB a row)
BYTES_PER_VALUE = 40
RECORD_BUDGET_BYTES = 128 * 2**20   # a record larger than this is kept at a lower rate (simulation.record_rate_hz)


# unit of a time-series column by the end of its name (SI; README "Outputs")
UNIT_SUFFIXES = (("_mps2", "m/s^2"), ("_mps", "m/s"), ("_radps", "rad/s"), ("_rad", "rad"), ("_deg", "deg"),
                 ("_nm", "N*m"), ("_n", "N"), ("_m", "m"), ("_s", "s"), ("_k", "K"), ("_w", "W"), ("_a", "A"),
                 ("_j", "J"))


def column_unit(name: str) -> str:
    """The unit of time-series column ``name`` from its suffix (``_mps`` → m/s); ``1`` for a ratio."""
    return next((unit for suffix, unit in UNIT_SUFFIXES if name.endswith(suffix)), "1")


@dataclass
class Result:
    """What a run produced: the scenario, the time series (SI, one array per channel), the summary.

    Wheels are named in outputs ``<unit>_<i>`` in lower case (``right_main_0``: wheel 0 of the scenario's
    unit ``RIGHT_MAIN``, the JSBSim contact name); :meth:`to_pandas` and :meth:`to_xarray` give the time
    series as a table indexed by ``time_s``."""

    scenario: Scenario
    timeseries: dict[str, np.ndarray]
    summary: dict
    end_reason: str = field(default="")

    def to_pandas(self):
        """The time series as a ``pandas.DataFrame`` indexed by ``time_s`` (s); one column per channel, SI
        (``pip install 'gear_plugin[dataframe]'``)."""
        pd = _optional("pandas")
        frame = pd.DataFrame({k: v for k, v in self.timeseries.items() if k != "time_s"},
                             index=pd.Index(self.timeseries["time_s"], name="time_s"))
        frame.attrs.update(scenario=self.scenario.name, units={k: column_unit(k) for k in frame.columns})
        return frame

    def to_xarray(self):
        """The time series as an ``xarray.Dataset`` on the dimension ``time_s``, each variable with its
        ``units`` attribute; the summary's single figures as the dataset's attributes
        (``pip install 'gear_plugin[dataframe]'``)."""
        xr = _optional("xarray")
        t = self.timeseries["time_s"]
        data = {k: ("time_s", v, {"units": column_unit(k)}) for k, v in self.timeseries.items() if k != "time_s"}
        figures = {k: v for k, v in self.summary.items() if isinstance(v, (int, float, str)) and not isinstance(v, bool)}
        return xr.Dataset(data, coords={"time_s": ("time_s", t, {"units": "s"})},
                          attrs={"scenario": self.scenario.name, **figures})


def _optional(module: str):
    """Import an optional dependency, or ImportError in one line saying how to install it."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(f"{module} is not installed; pip install 'gear_plugin[dataframe]' (pandas, xarray)") from None


class RowStore:
    """Rows of floats in one array of ``capacity`` rows (pages untouched until written), doubled
    when full: no allocation per step, and :meth:`array` is a view, not a copy. :attr:`used`: the rows
    given so far (``len``; an attribute, read every step)."""

    def __init__(self, width: int, capacity: int = 4096):
        self._rows = np.empty((max(capacity, 1), width))
        self.used = 0

    def next(self) -> np.ndarray:
        """The next (uninitialised) row, a view to fill."""
        if self.used == self._rows.shape[0]:
            grown = np.empty((2 * self.used, self._rows.shape[1]))
            grown[:self.used] = self._rows
            self._rows = grown
        self.used += 1
        return self._rows[self.used - 1]

    def __len__(self) -> int:
        return self.used

    def drop_last(self) -> None:
        """Give back the row :meth:`next` gave last."""
        self.used -= 1

    def keep(self, mask: np.ndarray) -> None:
        """Keep only the rows where ``mask`` (one bool per row) holds, in order, in place."""
        kept = self._rows[:self.used][mask]
        self._rows[:len(kept)] = kept
        self.used = len(kept)

    def array(self) -> np.ndarray:
        """All rows so far, (len × width), a view."""
        return self._rows[:self.used]


class Simulation:
    """Build the aircraft and its gear mode for ``scenario``; :meth:`run` returns a :class:`Result`.

    Step by step, from the user's own loop (docs/api.md)::

        sim = Simulation(scenario)          # or Simulation(scenario, fdm=jsbsim.FGFDMExec(root)): your instance
        sim.start()
        while sim.step():                   # one JSBSim step of the coupled model: procedure, gear, fdm.run()
            sim.fdm["fcs/rudder-cmd-norm"] = ...   # anything between two steps: the FGFDMExec is sim.fdm
        result = sim.finish()               # summary, checks and time series of the steps taken
        sim.close()

    ``fdm``: a JSBSim ``FGFDMExec`` with no aircraft loaded, into which the run loads its aircraft copy
    (``load_model_with_paths``) instead of making its own.
    """

    def __init__(self, scenario: Scenario, fdm=None):
        self.scenario = scenario
        self.gear: GearMode = make_gear_mode(scenario)
        self.aircraft = AircraftModel(scenario, self.gear.edits(), fdm=fdm)
        self._run: _RunState | None = None
        try:
            self.gear.attach(self.aircraft)
            self.engines = self.aircraft.engines
            self.t0 = self.aircraft.time_s()
            self.engines.configure(scenario.engines, self.t0, f"scenario {scenario.name}")
            self.aircraft.set_rudder_deg(scenario.controls.rudder_deg)
            self.state = AircraftState(self.aircraft, self.gear.state_properties())
            self.gear.bind_state(self.state.columns(self.gear.state_properties()))
            self.left_main = slug(self.aircraft.left_main().name)
            self.procedure: Procedure = make_procedure(scenario)
            self.procedure.bind(self.aircraft, self.gear, self.t0)
        except BaseException:
            self.close()
            raise

    @property
    def fdm(self):
        """The JSBSim ``FGFDMExec`` of the run (read or set any property between two :meth:`step` calls)."""
        return self.aircraft.fdm

    @property
    def time_s(self) -> float:
        """Time after brake release of the next step, s."""
        return self.aircraft.time_s() - self.t0

    def run(self, progress: bool | None = None) -> Result:
        """The whole run: :meth:`start`, :meth:`step` to the end, :meth:`finish`."""
        self.start(progress)
        try:
            while self.step():
                pass
        finally:
            self._run.bar.close()
        result = self.finish()
        self._reusable = True   # driven by the run alone: its loaded aircraft may serve the next run
        return result

    def start(self, progress: bool | None = False) -> None:
        """Allocate the record of the run (refused, one line, if it could not fit in memory); ``progress``:
        a progress bar on stderr (None: when stderr is a terminal), shown after 2 s."""
        s = self.scenario.simulation
        names, proc_names = self.gear.channel_names(), self.procedure.channel_names()
        width = self.state.width
        at_proc = width + 2 + len(names)
        full = at_proc + len(proc_names)   # a row: the state, the two brake demands, the gear's and the procedure's channels
        steps = math.ceil((s.time_limit_s + s.hold_after_stop_s) * s.rate_hz) + 2
        every = 1 if s.record_rate_hz is None else round(s.rate_hz / s.record_rate_hz)
        row_limit = max(RECORD_BUDGET_BYTES // (full * BYTES_PER_VALUE), 16)
        capacity = min(steps // every + 4, row_limit)   # the kept rows, the stop and the last step
        self._check_memory(capacity, full)
        if progress is None:
            progress = sys.stderr.isatty()
        bar = tqdm(total=round(s.time_limit_s), unit="s", desc=self.scenario.name, disable=not progress, leave=False,
                   delay=2.0)  # shown for a run that lasts more than 2 s (simulated seconds against the time limit)
        thinned = every > 1 or steps // every + 4 > row_limit   # some steps' rows may not be kept: track the extremes
        lo, hi = extremes.new_extremes(full) if thinned else (None, None)
        self._run = _RunState(RowStore(full, capacity), names, proc_names, width, at_proc,
                              s.time_limit_s, bar, every=every, row_limit=row_limit, dt=1.0 / s.rate_hz,
                              hold=s.hold_after_stop_s,
                              scratch=np.empty(full), spare=np.empty(full),
                              read=self.state.reader.read, plan=self.state.reader.plan, run=self.aircraft.fdm.run,
                              lo=lo, hi=hi)

    def step(self) -> bool:
        """One JSBSim step of the coupled model at :attr:`time_s`: read the state, the procedure's
        commands and brake demand, the gear mode's forces, ``fdm.run()``; False (and nothing done) once
        the run has ended (the procedure's end condition, the hold after it, or the time limit).
        Every ``every``-th step's row is kept (simulation.record_rate_hz), the others are written in a
        scratch row, which is kept too when it is the stop's or the last step's; a record reaching its
        row limit (RECORD_BUDGET_BYTES) is thinned (:meth:`_thin`)."""
        r = self._run
        if r.done:
            return False
        keep = r.k % r.every == 0
        row = r.rows.next() if keep and r.rows.used < r.row_limit else r.spare
        r.read(r.plan, row)   # the state into row[:width], one compiled call
        t = float(row[TIME]) - self.t0
        if t > r.t_end:   # not taken: the row read is given back
            if row is not r.spare:
                r.rows.drop_last()
            self._end()
            return False
        if row is r.spare:
            row = self._kept_when_full(row) if keep else self._swap_scratch()
        speed = float(row[VG]) * units.FT   # vg ft/s → m/s (the SI series' ground_speed_mps, fdm/state.py derive)
        r.last_kept = keep
        demand = self.procedure.step(t, row, speed, row[r.at_proc:])
        row[r.width], row[r.width + 1] = demand   # (two scalar stores: cheaper than a slice)
        self.gear.apply(demand, r.dt, row, row[r.width + 2:r.at_proc])
        if r.lo is not None:   # a record that keeps fewer than every step: its peaks over every step
            extremes.update(row, r.lo, r.hi)
        if not math.isfinite(speed):
            raise SimulationError(f"aircraft state diverged (ground speed NaN) at t = {t:.3f} s" + self._origin())
        r.k += 1
        if r.n_stop is None and self.procedure.ended(t, speed):
            self._keep_last()
            r.reason, r.n_stop = self.procedure.end_reason, len(r.rows)
            if r.lo is not None:
                r.at_stop = r.lo.copy(), r.hi.copy()
            r.t_end = t + r.hold  # keep the brakes on: held at rest?
            if r.hold == 0.0:
                r.done = True
                return False
        r.run()
        if t >= r.shown + 1.0:
            r.bar.update(int(t) - r.shown)
            r.shown = int(t)
        return True

    def _origin(self) -> str:
        """Where the run's aircraft came from, for a divergence message: '' when loaded for this run."""
        if not self.aircraft.reused:
            return ""
        return f" (aircraft reused from an earlier run in this process; {reuse.NO_REUSE_ENV}=1 loads it afresh)"

    def _thin(self) -> None:
        """Halve the record's rate: keep the rows of the steps that are multiples of twice ``every`` (and
        the stop's), from now on every 2·``every``-th step (a run longer than its memory budget)."""
        r = self._run
        table = r.rows.array()
        steps = np.rint((table[:, TIME] - table[0, TIME]) / r.dt).astype(np.int64)
        r.every *= 2
        mask = steps % r.every == 0
        if r.n_stop is not None:
            mask[r.n_stop - 1] = True
            r.n_stop = int(np.count_nonzero(mask[:r.n_stop]))
        r.rows.keep(mask)

    def _kept_when_full(self, row: np.ndarray) -> np.ndarray:
        """A step to keep with the record at its row limit: the record thinned, then the step's
        row (read into ``row``) appended; returns the appended row."""
        self._thin()
        kept = self._run.rows.next()
        kept[:self._run.width] = row[:self._run.width]
        return kept

    def _swap_scratch(self) -> np.ndarray:
        """A step not kept: its row (read into the spare) becomes the scratch row, the old scratch
        the spare; the scratch always holds the last step taken (:meth:`_keep_last`)."""
        r = self._run
        r.scratch, r.spare = r.spare, r.scratch
        return r.scratch

    def _keep_last(self) -> None:
        """The step just taken is kept in the record (the scratch row appended if it was not)."""
        r = self._run
        if not r.last_kept:
            r.rows.next()[:] = r.scratch
            r.last_kept = True

    def _end(self) -> None:
        """The run is over (time limit or hold): its last step kept."""
        self._keep_last()
        self._run.done = True

    def finish(self) -> Result:
        """The :class:`Result` of the steps taken: time series (SI), summary, checks, provenance."""
        r, s = self._run, self.scenario.simulation
        self._keep_last()
        table, width, at_proc, n_stop = r.rows.array(), r.width, r.at_proc, r.n_stop
        series = RunSeries({**self.state.derive(table[:, :width], self.t0), "brake_demand": table[:, width],
                            "brake_demand_right": table[:, width + 1], **dict(zip(r.names, table[:, width + 2:at_proc].T)),
                            **dict(zip(r.proc_names, table[:, at_proc:].T))}, extremes=self._extremes(r.lo, r.hi))
        series.update(self.gear.derived_series(series))
        to_stop = series
        if n_stop:
            to_stop = RunSeries({k: v[:n_stop] for k, v in series.items()}, extremes=self._extremes(*r.at_stop))
        proc = self.procedure
        summary = summarise(self.scenario, to_stop, r.reason, proc.events(), proc.cut_times_s(), self.left_main)
        summary.update(proc.summary())
        summary["record_rate_hz"] = s.rate_hz / r.every
        if n_stop and s.hold_after_stop_s > 0.0:
            summary["drift_after_stop_m"] = max(  # of the contact patches: the body may still pitch
                float(np.max(np.hypot(series[f"along_{g}_m"][n_stop - 1:] - series[f"along_{g}_m"][n_stop - 1],
                                      series[f"cross_{g}_m"][n_stop - 1:] - series[f"cross_{g}_m"][n_stop - 1])))
                for g in self.state.gears)
        summary.update(self.gear.summary(series))
        summary["mass_kg"] = self.aircraft.props.get("inertia/mass-slugs") * units.SLUG
        summary.update(aircraft=self.aircraft.copy.model, ground_start=self.aircraft.ground_start,
                       aircraft_notes=self.aircraft.notes)
        share = braked_weight_share(self.aircraft.copy.tree.getroot())
        summary["checks"] = evaluate_checks(self.scenario, summary, to_stop, share)
        explain_checks(self.scenario, summary, to_stop)
        summary["meta"] = meta_block(self.scenario.model_dump(), self.aircraft.source, self.aircraft.copy.tree.getroot())
        return Result(self.scenario, series, summary, r.reason)

    def _extremes(self, lo: np.ndarray | None, hi: np.ndarray | None) -> dict[str, tuple[float, float]]:
        """The run's extremes over every step (gear_plugin.extremes) per SI channel of one column: the
        state's single-column channels, the brake demands, the gear's and the procedure's channels."""
        if lo is None:
            return {}
        r = self._run
        columns = {**self.state.single_columns(), "brake_demand": (r.width, 1.0), "brake_demand_right": (r.width + 1, 1.0),
                   **{name: (r.width + 2 + k, 1.0) for k, name in enumerate(r.names)},
                   **{name: (r.at_proc + k, 1.0) for k, name in enumerate(r.proc_names)}}
        return extremes.si_extremes(lo, hi, columns)

    def _check_memory(self, rows: int, width: int) -> None:
        """A run whose record could not fit in the memory available is refused before it starts (one line)."""
        need, available = rows * width * BYTES_PER_VALUE, available_memory_bytes()
        if available is not None and need > available:
            s = self.scenario.simulation
            raise ScenarioError(
                f"scenario {self.scenario.name}: simulation.time_limit_s = {s.time_limit_s:g} s (+ hold_after_stop_s "
                f"{s.hold_after_stop_s:g} s) at simulation.rate_hz = {s.rate_hz:g} Hz records {rows} steps of {width} "
                f"values, about {need / 1e9:.1f} GB, and {available / 1e9:.1f} GB of memory is available; allowed: "
                "a shorter time limit or a lower rate")

    def close(self) -> None:
        """Free the run's resources; after :meth:`run` the loaded aircraft is kept for the next run of the
        same aircraft (fdm/reuse.py), after user stepping (which may set any property) it is not."""
        self.gear.close()
        self.aircraft.close(keep=getattr(self, "_reusable", False))


@dataclass
class _RunState:
    """What a run being stepped keeps between :meth:`Simulation.step` calls."""

    rows: RowStore
    names: list[str]
    proc_names: list[str]
    width: int
    at_proc: int
    t_end: float
    bar: tqdm
    every: int = 1          # a row kept every this many steps
    row_limit: int = 1 << 62   # rows kept at most (thinned beyond)
    dt: float = 0.005       # JSBSim step, s
    hold: float = 0.0       # simulation.hold_after_stop_s
    scratch: np.ndarray | None = None   # the row of the last step taken and not kept
    spare: np.ndarray | None = None     # the row a step is read into when it may not be kept
    read: Callable = None               # the state reader (AircraftState.reader): read(plan, row)
    plan: object = None
    run: Callable = None                # the FGFDMExec's run (bound once)
    lo: np.ndarray | None = None        # running extremes of the row (gear_plugin.extremes), None: every step kept
    hi: np.ndarray | None = None
    at_stop: tuple = (None, None)       # (lo, hi) at the stop
    reason: str = "time_limit"
    n_stop: int | None = None
    done: bool = False
    shown: int = 0          # whole seconds shown on the progress bar
    k: int = 0              # steps taken
    last_kept: bool = True  # the last step's row is in the record


def available_memory_bytes() -> int | None:
    """Memory the system can give a process without swapping (Linux MemAvailable), bytes; None: unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def summarise(sc: Scenario, ts: dict[str, np.ndarray], reason: str, events: dict[str, float | None],
              cuts: list[float | None], left_main: str) -> dict:
    """The summary figures (SI) from the time series and the procedure's events (times, s) and
    engine cut times. Definitions are in README.md."""
    t, v, along = ts["time_s"], ts["ground_speed_mps"], ts["along_cg_m"]
    onset_s, first_action = events["brakes"], events["first_action"]
    v1 = float(np.interp(first_action, t, v)) if first_action is not None else None
    stopped = reason == "stopped"
    asd = float(along[-1] - along[0])
    gears = sorted({k[len("cross_"):-2] for k in ts if k.startswith("cross_") and k != "cross_cg_m"})
    half_width = sc.runway.width_m / 2.0
    lm_dev = ts[f"cross_{left_main}_m"] - ts[f"cross_{left_main}_m"][0]  # deviation from its release line
    max_cross = max(float(np.max(np.abs(ts[f"cross_{g}_m"]))) for g in gears)
    max_along = max(float(np.max(ts[f"along_{g}_m"])) for g in gears)
    out = {
        "scenario": sc.name,
        "aircraft": sc.aircraft.model,
        "gear_model": sc.gear.model,
        "left_main_gear": left_main,
        "end_reason": reason,
        "stopped": stopped,
        "engine_cut_times_s": cuts,
        "v_at_cut_mps": [None if c is None or c > t[-1] else float(np.interp(c, t, v)) for c in cuts],  # None: not reached
        "v1_ground_mps": v1,
        "first_action_time_s": first_action,
        "brake_onset_time_s": onset_s,
        "stop_time_s": float(t[-1]) if stopped else None,
        "accelerate_stop_distance_m": asd if stopped else None,
        "far_asd_m": asd + 2.0 * v1 if stopped and v1 is not None else None,
        "braking_distance_m": None,
        "mean_decel_mps2": None,
        "cross_track_left_main_m": float(lm_dev[-1]),
        "max_abs_cross_track_left_main_m": float(np.max(np.abs(lm_dev))),
        "cross_position_left_main_m": float(ts[f"cross_{left_main}_m"][-1]),
        "cross_track_cg_m": float(ts["cross_cg_m"][-1]),
        "max_abs_cross_track_any_gear_m": max_cross,
        "max_abs_lateral_accel_cg_mps2": series_abs_max(ts, "lateral_accel_cg_mps2"),
        "max_speed_mps": series_max(ts, "ground_speed_mps"),
        "runway_excursion": bool(max_cross > half_width or max_along > sc.runway.length_m),
    }
    if stopped and onset_s is not None:
        along_on, v_on = float(np.interp(onset_s, t, along)), float(np.interp(onset_s, t, v))
        out["braking_distance_m"] = float(along[-1]) - along_on
        if float(t[-1]) > onset_s:  # a stop at the brakes' onset (already below the stop speed) has no mean
            out["mean_decel_mps2"] = (v_on - float(v[-1])) / (float(t[-1]) - onset_s)
    return out
