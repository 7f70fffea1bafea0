"""The aircraft level: build the JSBSim FGFDMExec from a scenario and step it.

This module and :mod:`gear_plugin.units` are the JSBSim boundary: everything that leaves here is SI.
"""
from __future__ import annotations

import ctypes
import io
import math
import os
import re
import shutil
import sys
import tempfile
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import jsbsim
import numpy as np
from lxml import etree

from gear_plugin import units
from gear_plugin.jit import kernel
from gear_plugin.fdm.aircraft_copy import (AircraftCopy, AircraftError, check_aircraft_xml, resolve_aircraft,
                                           unique_contact_names)
from gear_plugin.fdm import reuse
from gear_plugin.fdm.airborne import start_airborne
from gear_plugin import engines as engine_models
from gear_plugin.paths import data_dir
from gear_plugin.scenario import Scenario, check_whole, resolve_units

GEAR_CLEARANCE_FT = 0.05  # initial gap between the lowest contact and the runway before the ground trim
# Ground start when JSBSim's ground trim fails: settle on the gear, brakes on, until at rest
SETTLE_LIMIT_S = 60.0        # longest settling, s (estimate: light aircraft settle in 2-5 s)
SETTLE_REST_S = 1.0          # at rest this long ends the settling, s
SETTLE_REST_SPEED_FPS = 0.02  # at rest: vertical speed below this, ft/s (6 mm/s)
SETTLE_REST_RATE_RAD_S = 1e-3  # and every body rate below this, rad/s
AUTOMATON_THRUST = "gp/engine/thrust-max-lbf"  # systems/gp_engines.xml, per engine
SETTLE_RATES = ("velocities/v-down-fps", "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec")
MAX_UNDEFINED_PROPERTIES = 20   # properties created for an aircraft that reads undefined ones (reloads), -
FLIGHTGEAR_GEAR_DOWN = "/controls/gear/gear-down"   # FlightGear's gear lever (true on the ground), and variants
BRAKE_COMMANDS = ("fcs/left-brake-cmd-norm", "fcs/right-brake-cmd-norm", "fcs/center-brake-cmd-norm")
# the state property each initial-condition quantity is re-initialised from (AircraftModel._reinitialise)
_IC_STATE = {"lat-geod-deg": "position/lat-geod-deg", "long-gc-deg": "position/long-gc-deg",
             "h-agl-ft": "position/h-agl-ft", "theta-deg": "attitude/theta-deg", "phi-deg": "attitude/phi-deg",
             "psi-true-deg": "attitude/psi-deg"}
# Absolute property paths in an aircraft's XML are FlightGear's tree (JSBSim runs under /fdm/jsbsim there)
_ABSOLUTE_PROPERTY = re.compile(r"(?<![\w.\-/])-?(/[A-Za-z_][\w\-]*(?:\[\d+\])?(?:/[A-Za-z_][\w\-]*(?:\[\d+\])?)+)")
_ANSI = re.compile(r"\x1b\[[0-9;]*m")  # JSBSim colours its messages


@dataclass(frozen=True)
class Contact:
    """One JSBSim contact unit, as declared in the aircraft XML (index = gear/unit[index])."""

    index: int
    name: str
    kind: str
    brake_group: str


class Props:
    """Cached property-node handles: ~40 ns a read instead of ~60-450 ns for fdm['path']."""

    def __init__(self, fdm: jsbsim.FGFDMExec):
        self._pm = fdm.get_property_manager()
        self._nodes: dict[str, object] = {}
        self.created: list[object] = []   # the nodes made here (not there before): fdm/reuse.py resets them

    def node(self, path: str, create: bool = False):
        if path not in self._nodes:
            new = create and not self._pm.hasNode(path)
            node = self._pm.get_node(path, create)
            if node is None:
                raise AircraftError(f"JSBSim property '{path}' does not exist for this aircraft")
            self._nodes[path] = node
            if new:
                self.created.append(node)
        return self._nodes[path]

    def has(self, path: str) -> bool:
        return self._pm.hasNode(path)

    def get(self, path: str) -> float:
        return self.node(path).get_double_value()

    def set(self, path: str, value: float) -> None:
        self.node(path, create=True).set_double_value(float(value))

    def wrapper(self, path: str):
        """A new Python wrapper of the (existing) node ``path``, not the cached one (fdm/native.py's check)."""
        return self._pm.get_node(path)


@kernel
def body_to_ned(phi, theta, psi):
    """Direction cosine matrix body → NED (3-2-1 Euler angles ψ, θ, φ in rad), rows N, E, D.
    Floats or numpy arrays (one matrix per element); compilable (a kernel)."""
    cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    return ((ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp),
            (ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp),
            (-st, sf * ct, cf * ct))


@kernel
def body_arm_ft(px_in, py_in, pz_in, cgx_in, cgy_in, cgz_in):
    """Vector CG → point in body axes (x forward, y right, z down), ft, from structural-frame
    coordinates in inches (x aft, y right, z up). Floats or numpy arrays; compilable (a kernel)."""
    return -(px_in - cgx_in) / units.IN_PER_FT, (py_in - cgy_in) / units.IN_PER_FT, -(pz_in - cgz_in) / units.IN_PER_FT


class RunwayFrame:
    """Runway frame: origin at brake release, ``along`` the runway heading, ``cross`` to its right.

    along = n·cos ψ_rwy + e·sin ψ_rwy,   cross = −n·sin ψ_rwy + e·cos ψ_rwy   (n, e in m)
    """

    def __init__(self, heading_deg: float):
        self.c, self.s = math.cos(math.radians(heading_deg)), math.sin(math.radians(heading_deg))

    def along_cross(self, n_m: float, e_m: float) -> tuple[float, float]:
        return n_m * self.c + e_m * self.s, -n_m * self.s + e_m * self.c


class AircraftModel:
    """A loaded, initialised JSBSim aircraft at brake release on the scenario's runway."""

    def __init__(self, scenario: Scenario, edits: list[Callable[[etree._Element], None]] = (), fdm=None):
        """``fdm``: a user's ``jsbsim.FGFDMExec`` with no model loaded, used instead of a new one."""
        check_whole(scenario, f"scenario {scenario.name}")   # in-place edits since loading (scenario.check_whole)
        self.scenario = scenario
        self._given_fdm = fdm
        self.source = resolve_aircraft(scenario.aircraft.model, scenario.aircraft.path)
        self.copy = AircraftCopy(self.source.name, self.source.folder)
        self.notes: list[str] = []   # what the run did to make the aircraft load and start (the run log)
        self.airborne_start: dict = {}   # a landing's start figures (fdm/airborne.py), SI
        try:
            self.copy.strip_io()
            self.notes += unique_contact_names(self.copy.tree.getroot())
            resolve_units(scenario, [c.get("name") for c in self.copy.tree.getroot().findall("./ground_reactions/contact")],
                          f"scenario {scenario.name}")
            if scenario.aircraft.mass_kg is not None:
                self.copy.scale_mass(scenario.aircraft.mass_kg)
            for edit in (engine_models.aircraft_edit(scenario.engines, self.source, self.notes), *edits):
                self.copy.edit(edit)
            check_aircraft_xml(self.copy.tree.getroot(), self.source, scenario.aircraft.file_roots)
            self.contacts = _contacts(self.copy.tree.getroot())
            self.runway = RunwayFrame(scenario.runway.heading_deg)
            self._key = None if fdm is not None or scenario.procedure.kind == "landing" else reuse.key(
                self.copy, [self.source.systems_dir, data_dir("systems"), self.source.engine_dir],
                scenario.simulation.rate_hz)
            self._loaded = reuse.take(self._key)
            self.reused = self._loaded is not None   # (named in a divergence message)
            if self._loaded is None:
                self.copy.write()
                self._load_and_initialise()
            else:
                self._resume()
            self.engines = engine_models.make_engines(self.fdm, self.props, self.copy.tree.getroot(), self.source,
                                                      scenario.engines)
        except BaseException:
            self.copy.cleanup()
            raise

    # -- construction -----------------------------------------------------------------------
    def _load_and_initialise(self) -> None:
        """Load and initialise; when the initial condition reads a property that nothing defines
        (f104: systems/radar/range), load again with it created at 0 (a JSBSim instance does not
        survive the failed initial condition), at most MAX_UNDEFINED_PROPERTIES times."""
        base, provided = list(self.notes), []
        while True:
            self.notes = list(base)
            self.fdm = self._load()
            self.props = Props(self.fdm)
            for path in provided:
                self.props.set(path, 0.0)
            if provided:
                self.notes.append("properties read by the aircraft and defined by nothing, created with value 0: "
                                  + ", ".join(provided))
            self._loaded = reuse.Loaded.snapshot(self.fdm, self.props, self.notes[len(base):])
            try:
                self._initialise()
                return
            except _UndefinedProperty as exc:
                if exc.path in provided or len(provided) >= MAX_UNDEFINED_PROPERTIES:
                    raise AircraftError(f"aircraft '{self.copy.model}': JSBSim initial condition failed: property "
                                        f"{exc.path} does not exist") from None
                provided.append(exc.path)

    def _resume(self) -> None:
        """Start from a kept loaded aircraft (fdm/reuse.py, restored to its state after the load): its
        FDM, property handles and load notes; the copy made for this run needs no folder."""
        self.fdm, self.props = self._loaded.fdm, self._loaded.props
        self.notes += self._loaded.notes
        self._initialise()

    def _load(self) -> jsbsim.FGFDMExec:
        root = Path(jsbsim.get_default_root_dir())
        systems = self._merged("systems", root / "systems", self.source.systems_dir, data_dir("systems"))
        engine = self._merged("engine", root / "engine", self.source.engine_dir) if self.source.engine_dir else root / "engine"
        os.environ.setdefault("JSBSIM_DEBUG", "0")
        fdm = self._given_fdm if self._given_fdm is not None else jsbsim.FGFDMExec(str(root), None)
        self._given_fdm = None  # a user's instance serves the first load only (a reload needs a fresh one)
        fdm.set_debug_level(0)
        with _output_captured() as said:   # JSBSim prints its reasons on the process's stdout or stderr
            try:
                ok = fdm.load_model_with_paths(self.copy.model, str(self.copy.aircraft_dir), str(engine), str(systems), True)
            except jsbsim.BaseError as exc:   # e.g. a value it cannot read as a number
                ok = False
                said.append(str(exc))
        if ok:
            sys.stdout.write("".join(said))   # its notes on a good load: shown as before
        else:
            lines = dict.fromkeys(_ANSI.sub("", line).replace(str(self.copy.xml_path), f"{self.source.xml} (as edited)")
                                  .replace(str(self.copy.root), "<copy>").strip() for t in said for line in t.splitlines())
            why = " ".join(" ".join(lines).split())[:400]
            raise AircraftError(f"JSBSim could not load aircraft '{self.copy.model}' from {self.copy.source}"
                                + (f": {why}" if why else ""))
        fdm.set_dt(1.0 / self.scenario.simulation.rate_hz)
        self._provide_flightgear_properties(fdm, systems)
        return fdm

    def _merged(self, name: str, *sources: Path | None) -> Path:
        """One search folder ``name`` in the copy: the ``sources`` copied in order (later ones win)."""
        target = self.copy.root / name
        for src in sources:
            if src is not None:
                shutil.copytree(src, target, dirs_exist_ok=True)
        return target

    def _provide_flightgear_properties(self, fdm: jsbsim.FGFDMExec, systems: Path) -> None:
        """Create, with the neutral value 0, every absolute property (FlightGear's tree: controls,
        pushback, ...) that the aircraft's XML or its systems read and that JSBSim alone does not
        define, so the aircraft runs outside FlightGear; the gear-down commands (``/controls/gear/
        gear-down*``, created or declared by the aircraft) are set to 1, FlightGear's value for an
        aircraft on the ground. Each one is listed in :attr:`notes`."""
        pm = fdm.get_property_manager()
        used = self._absolute_properties(systems)
        missing = sorted(p for p in used if not pm.hasNode(p))
        for path in missing:
            pm.get_node(path, True).set_double_value(0.0)
        if missing:
            self.notes.append("FlightGear properties created with value 0: " + ", ".join(missing))
        gear_down = sorted(p for p in used if p.startswith(FLIGHTGEAR_GEAR_DOWN))
        for path in gear_down:
            pm.get_node(path, True).set_double_value(1.0)
        if gear_down:
            self.notes.append("gear down on the ground (FlightGear): set to 1: " + ", ".join(gear_down))

    def _run_ic(self) -> None:
        """fdm.run_ic(); 'The property P does not exist' (read by the aircraft, defined by nothing)
        becomes _UndefinedProperty(P), any other failure a one-line AircraftError."""
        try:
            self.fdm.run_ic()
        except RuntimeError as exc:
            found = re.search(r"The property (\S+) does not exist", str(exc))
            if found is not None:
                raise _UndefinedProperty(found.group(1)) from None
            raise AircraftError(f"aircraft '{self.copy.model}': JSBSim initial condition failed "
                                f"({str(exc).strip().splitlines()[0]})") from None

    def _absolute_properties(self, systems: Path) -> set[str]:
        """Absolute property paths in the aircraft XML, the XML files of its folder and of its
        subfolders (Systems/, Engines/, ...) and its <system> files."""
        root = self.copy.tree.getroot()
        folder = self.copy.aircraft_dir / self.copy.model
        files = [*folder.glob("*.xml"), *folder.glob("*/*.xml")]
        files += [systems / f"{s.get('file')}.xml" for s in root.iter("system") if s.get("file")]
        texts = [e.text or "" for e in root.iter() if isinstance(e.tag, str)]
        texts += [f.read_text(errors="replace") for f in files if f.is_file() and f != self.copy.xml_path]
        return {m.group(1) for text in texts for m in _ABSOLUTE_PROPERTY.finditer(text)}

    def _initialise(self) -> None:
        s, fdm = self.scenario, self.fdm
        ic = {
            "ic/lat-geod-deg": s.runway.latitude_deg,
            "ic/long-gc-deg": s.runway.longitude_deg,
            "ic/terrain-elevation-ft": units.m_to_ft(s.runway.elevation_m),
            "ic/h-agl-ft": 30.0,
            "ic/psi-true-deg": (s.runway.heading_deg + s.initial.misalignment_deg) % 360.0,
            "ic/theta-deg": 0.0,
            "ic/phi-deg": 0.0,
            "ic/vg-kts": units.mps_to_kt(s.initial.ground_speed_mps),
        }
        for path, value in ic.items():
            fdm[path] = value
        fdm["atmosphere/delta-T"] = s.atmosphere.isa_delta_t_k / units.RANKINE
        if s.controls.flaps is not None:   # the ground trim moves the flaps to the lever at once
            fdm["fcs/flap-cmd-norm"] = s.controls.flaps
        self._run_ic()
        engine_models.shut_down_native_engines(fdm)   # no thrust while the aircraft comes to rest
        if s.procedure.kind == "landing":
            self.airborne_start = start_airborne(self)
            self.ground_start = "airborne"
        else:
            self._start_on_ground()
        # run_ic() resets the wind: set it after the initial condition (NED, the direction it blows TO)
        wind_to = math.radians(s.wind.from_deg + 180.0)
        fdm["atmosphere/wind-north-fps"] = units.m_to_ft(s.wind.speed_mps * math.cos(wind_to))
        fdm["atmosphere/wind-east-fps"] = units.m_to_ft(s.wind.speed_mps * math.sin(wind_to))

    def _start_on_ground(self) -> None:
        """At brake release on the gear: JSBSim's ground trim, or settling when it fails; then the
        initial yaw rate (or the initial speed of a settled start)."""
        s, fdm = self.scenario, self.fdm
        fdm["ic/h-agl-ft"] = self._gear_height_ft() + GEAR_CLEARANCE_FT
        fdm.run_ic()
        try:
            fdm.do_trim(2)  # ground trim: altitude, pitch and roll so the struts carry the weight
            self.ground_start = "trim"
        except RuntimeError as exc:
            self._settle_on_gear(str(exc))
        if s.initial.yaw_rate_dps != 0.0 or (self.ground_start == "settled" and (
                s.initial.ground_speed_mps > 0.0 or self.fdm["velocities/vg-fps"] > SETTLE_REST_SPEED_FPS)):
            self._start_yawing(math.radians(s.initial.yaw_rate_dps))

    def _settle_on_gear(self, trim_error: str) -> None:
        """The ground start when JSBSim's ground trim fails: from first contact at rest, brakes on and
        no thrust, integrate on JSBSim's gear with kinetic damping (dynamic relaxation: whenever the
        kinetic energy E = m|v|² + Ixx p² + Iyy q² + Izz r² has passed a peak, the aircraft is
        re-initialised at rest where it is) until the vertical speed and the body rates have stayed
        below their rest thresholds for SETTLE_REST_S; brakes and thrust restored. A start at speed,
        or one that drifts on frictionless replaced units (gear mode detailed, before the tyres
        attach), is re-initialised at the settled height and attitude by the caller; a start from
        rest goes on from the settled state (the brake release time is the settled time)."""
        fdm, props = self.fdm, self.props
        held = {cmd: 1.0 for cmd in BRAKE_COMMANDS}
        if props.has(AUTOMATON_THRUST):   # no thrust while settling; the engines are configured afterwards
            held[AUTOMATON_THRUST] = 0.0
        restore = {path: fdm[path] for path in held}
        for path, value in held.items():
            fdm[path] = value
        dt, rest_s, t, energy = fdm.get_delta_t(), 0.0, 0.0, 0.0
        while rest_s < SETTLE_REST_S:
            if t > SETTLE_LIMIT_S:
                raise AircraftError(f"aircraft '{self.copy.model}': JSBSim ground trim failed ({trim_error}) and the aircraft "
                                    f"did not come to rest on its gear within {SETTLE_LIMIT_S:.0f} s")
            fdm.run()
            t += dt
            values = [props.get(r) for r in SETTLE_RATES]
            if not all(math.isfinite(v) for v in values):
                raise AircraftError(f"aircraft '{self.copy.model}': settling on the gear diverged at t = {t:.2f} s")
            previous, energy = energy, self._kinetic_energy()
            if energy < previous:
                self._reinitialise_at_rest()
                energy = 0.0
            speed_ok = abs(values[0]) < SETTLE_REST_SPEED_FPS
            rate_ok = max(abs(v) for v in values[1:]) < SETTLE_REST_RATE_RAD_S
            rest_s = rest_s + dt if speed_ok and rate_ok else 0.0
        for path, value in restore.items():
            fdm[path] = value
        self.ground_start = "settled"
        self.notes.append(f"JSBSim ground trim failed ({trim_error}); settled on the gear with brakes on in {t:.1f} s")

    def _kinetic_energy(self) -> float:
        """2 × kinetic energy in body axes (products of inertia left out), slug·ft²/s²."""
        p = self.props
        m = p.get("inertia/mass-slugs")
        return (m * sum(p.get(f"velocities/{c}-fps") ** 2 for c in "uvw")
                + sum(p.get(f"inertia/i{a}{a}-slugs_ft2") * p.get(f"velocities/{r}-rad_sec") ** 2
                      for a, r in zip("xyz", "pqr")))

    def _reinitialise(self, kept: tuple[str, ...], values: dict[str, float]) -> None:
        """Initial condition = the current state of the ``kept`` quantities (names in _IC_STATE, in
        that order) and the given ``values`` (ic/<name> → value), then run_ic()."""
        fdm = self.fdm
        for ic in kept:
            fdm[f"ic/{ic}"] = fdm[_IC_STATE[ic]]
        for ic, value in values.items():
            fdm[f"ic/{ic}"] = value
        fdm.run_ic()

    def _reinitialise_at_rest(self) -> None:
        """Initial condition = the current position and attitude, all velocities and rates zero."""
        self._reinitialise(("lat-geod-deg", "long-gc-deg", "h-agl-ft", "theta-deg", "phi-deg", "psi-true-deg"),
                           {"vg-kts": 0.0, "p-rad_sec": 0.0, "q-rad_sec": 0.0, "r-rad_sec": 0.0})

    def _start_yawing(self, r_rad_s: float) -> None:
        """Re-initialise at the trimmed height and attitude with yaw rate r (the ground trim zeroes
        the body rates and does not write its result back into the initial condition)."""
        self._reinitialise(("h-agl-ft", "theta-deg", "phi-deg"),
                           {"vg-kts": units.mps_to_kt(self.scenario.initial.ground_speed_mps), "r-rad_sec": r_rad_s})

    def _gear_height_ft(self) -> float:
        """Height of the CG above the lowest contact point, ft (level attitude)."""
        cg_z = self.fdm["inertia/cg-z-in"]
        lowest = min(self.fdm[f"gear/unit[{c.index}]/z-position"] for c in self.bogeys())
        return (cg_z - lowest) / units.IN_PER_FT

    def set_rudder_deg(self, rudder_deg: float) -> None:
        """Hold the rudder at ``rudder_deg`` (JSBSim sign: + trailing edge left) via its FCS command."""
        if rudder_deg == 0.0:
            return
        if not self.props.has("gp/rudder-max-deg"):
            raise AircraftError(
                f"aircraft '{self.copy.model}': controls.rudder_deg needs property gp/rudder-max-deg "
                "(systems/gp_controls.xml) to map degrees onto fcs/rudder-cmd-norm"
            )
        self.props.set("fcs/rudder-cmd-norm", rudder_deg / self.props.get("gp/rudder-max-deg"))

    # -- queries ------------------------------------------------------------------------------
    def time_s(self) -> float:
        return self.props.get("simulation/sim-time-sec")

    def bogeys(self) -> list[Contact]:
        """The wheeled contact units (JSBSim publishes positions for these only)."""
        return [c for c in self.contacts if c.kind == "BOGEY"]

    def left_main(self) -> Contact:
        """The left main gear: the left-most BOGEY of brake group LEFT."""
        lefts = [c for c in self.bogeys() if c.brake_group == "LEFT"]
        if not lefts:
            raise AircraftError(f"aircraft '{self.copy.model}' has no BOGEY contact with brake group LEFT")
        return min(lefts, key=lambda c: self.fdm[f"gear/unit[{c.index}]/y-position"])

    def close(self, keep: bool = False) -> None:
        """Free the aircraft; ``keep``: hand the loaded aircraft to the next run of the same one
        (fdm/reuse.py) instead, once (for a run whose properties only gear_plugin has set)."""
        loaded, self._loaded = getattr(self, "_loaded", None), None
        if loaded is not None and keep:
            reuse.give(self._key, loaded)
        self.copy.cleanup()


@contextmanager
def _output_captured() -> Iterator[list[str]]:
    """Within: what is written on stdout and stderr, by C or C++ code on file descriptors 1 and 2 or by
    Python (JSBSim's Python logger) on sys.stdout and sys.stderr, is kept; at the end its text is the
    first item of the list yielded (which the block may extend)."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    said: list[str] = []
    python = io.StringIO()
    with tempfile.TemporaryFile(mode="w+b") as capture, redirect_stdout(python), redirect_stderr(python):
        for fd in saved:
            os.dup2(capture.fileno(), fd)
        try:
            yield said
        finally:
            _flush_c_stdio()
            for fd, copy in saved.items():
                os.dup2(copy, fd)
                os.close(copy)
            capture.seek(0)
            said.insert(0, capture.read().decode("utf-8", "replace") + python.getvalue())


def _flush_c_stdio() -> None:
    """fflush(NULL): C and C++ output still in the C library's buffers reaches its file now."""
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):  # pragma: no cover - no C library to ask
        pass


class _UndefinedProperty(Exception):
    """The initial condition read property ``path``, which nothing defines."""

    def __init__(self, path: str):
        super().__init__(path)
        self.path = path


def _contacts(root: etree._Element) -> list[Contact]:
    units_ = root.findall("./ground_reactions/contact")
    return [
        Contact(i, u.get("name", f"unit{i}"), u.get("type", "BOGEY").upper(),
                (u.findtext("brake_group") or "NONE").strip().upper())
        for i, u in enumerate(units_)
    ]
