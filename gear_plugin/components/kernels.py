"""Compiled hot path: model kernels, the per-combination compiled wheel-station module, and a timing script.

Nothing here registers a model (``_builtin`` imports this module like any other).

Kernels
-------
Every built-in model's equations live in small functions over (parameter vector, state, scalar
inputs), decorated with :func:`kernel` (numba's ``register_jitable``): a kernel is an ordinary
Python function, called as such by the model's methods (``evaluate``, ``step``, ``absorb``, ...),
and numba compiles it only when a compiled caller uses it. A model offers its kernels with

    KERNELS = {"evaluate": f, "rates": g}                      tyre
    KERNELS = {"step": f}                                      actuator     f(p, s, current_a, dt) -> force_n
    KERNELS = {"capacity": f, "absorb": g, "temperature": h}   brake        f(p, s, clamp_n) -> N·m; g(p, s, power_w, dt) -> status;
                                                                            h(p, s) -> heat-sink temperature, K
    KERNELS = {"current": f}                                   antiskid     f(p, s, demand_a, wheel_mps, ref_mps, dt) -> A

(tyre: ``evaluate(p, x0, x1, fz, vx, vy, omega, radius) -> (fx, fy, mz, slip, slip_angle)``,
``rates(p, x0, x1, fz, vx, vy, omega, radius) -> (dx0, dx1)``; unused states are 0), a
``kernel_parameters()`` list of floats ``p`` and a float64 state array ``_s`` (its attributes are
properties on it, see :func:`state_field`). A model without ``KERNELS`` (a user plug-in, an FMU) still
works: its wheel station runs the same algorithm interpreted.

Compiled station
----------------
The station algorithm is written once, in ``_station.py``, with seven *kernel slots* whose default
bindings call the component objects' methods (that module, as is, is the interpreted station). For a
combination of kernel models, :func:`station_module` writes a copy of ``_station.py`` whose slot block
imports the models' kernels instead, into a cache folder (named by a hash of every source it
depends on, so an edited model never meets a stale cache), and compiles its functions with
``numba.njit(cache=True)``; numba caches the machine code next to it.
"""
from __future__ import annotations

import hashlib
import importlib.util
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable

try:  # numba is a dependency; without it everything runs interpreted
    from numba.extending import register_jitable as _register_jitable
except ImportError:  # pragma: no cover
    _register_jitable = None

HAVE_NUMBA = _register_jitable is not None
SLOTS = ("tyre_evaluate", "tyre_rates", "actuator_step", "brake_capacity", "brake_absorb", "brake_temperature",
         "antiskid_current")
_SLOT_BEGIN, _SLOT_END = "# <kernel-slots>", "# </kernel-slots>"
_DISABLE_ENV = "GEAR_PLUGIN_NO_JIT"     # =1: never compile (every station interpreted)
_CACHE_ENV = "GEAR_PLUGIN_CACHE_DIR"    # folder of the generated station modules (+ numba's cache)


def kernel(fn: Callable) -> Callable:
    """Mark ``fn`` as a model kernel: unchanged for Python callers, compilable by numba callers."""
    return _register_jitable(fn) if HAVE_NUMBA else fn


def state_field(index: int, cast: Callable[[float], Any] = float, doc: str = "") -> property:
    """A model attribute stored in element ``index`` of the model's state array ``self._s``."""

    def get(self):
        return cast(self._s[index])

    def set(self, value):
        self._s[index] = float(value)

    return property(get, set, doc=doc)


@kernel
def hypot(x: float, y: float) -> float:
    """√(x² + y²) by one square root, the same bits interpreted and compiled (CPython's math.hypot
    and the C library's hypot, which numba calls, may differ in the last bit). Kernels use this."""
    return math.sqrt(x * x + y * y)


# -- no-op kernels for the slots of an unbraked wheel / a wheel without antiskid (never called) ---------
@kernel
def no_actuator_step(p, s, current_a, dt):
    return 0.0


@kernel
def no_brake_capacity(p, s, clamp_force_n):
    return 0.0


@kernel
def no_brake_absorb(p, s, power_w, dt):
    return 0


@kernel
def no_brake_temperature(p, s):
    return math.nan


@kernel
def no_antiskid_current(p, s, demand_current_a, wheel_speed_mps, reference_speed_mps, dt):
    return demand_current_a


_NONE_KERNELS = {"actuator_step": no_actuator_step, "brake_capacity": no_brake_capacity,
                 "brake_absorb": no_brake_absorb, "brake_temperature": no_brake_temperature,
                 "antiskid_current": no_antiskid_current}
_KIND_SLOTS = {"tyre": ("evaluate", "rates"), "actuator": ("step",), "brake": ("capacity", "absorb", "temperature"),
               "antiskid": ("current",)}


def has_kernels(component: Any, kind: str) -> bool:
    """True if ``component`` (or None: an absent component) can run in a compiled station."""
    if component is None:
        return kind != "tyre"
    k = getattr(type(component), "KERNELS", None)
    return isinstance(k, dict) and all(name in k for name in _KIND_SLOTS[kind]) and hasattr(component, "_s")


def jit_enabled() -> bool:
    return HAVE_NUMBA and os.environ.get(_DISABLE_ENV, "") not in ("1", "true", "yes")


def _bindings(tyre: Any, actuator: Any, brake: Any, antiskid: Any) -> dict[str, Callable]:
    """Slot name -> kernel function for this combination of components."""
    out: dict[str, Callable] = {}
    for kind, comp in (("tyre", tyre), ("actuator", actuator), ("brake", brake), ("antiskid", antiskid)):
        for name in _KIND_SLOTS[kind]:
            slot = f"{kind}_{name}"
            out[slot] = _NONE_KERNELS[slot] if comp is None else type(comp).KERNELS[name]
    return out


def _cache_dir() -> Path:
    env = os.environ.get(_CACHE_ENV)
    candidates = [Path(env)] if env else []
    xdg = os.environ.get("XDG_CACHE_HOME")
    candidates.append((Path(xdg) if xdg else Path.home() / ".cache") / "gear_plugin" / "stations")
    candidates.append(Path(tempfile.gettempdir()) / f"gear_plugin_stations_{os.getuid() if hasattr(os, 'getuid') else 0}")
    for c in candidates:
        try:
            c.mkdir(parents=True, exist_ok=True)
            probe = c / f".probe{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return c
        except OSError:
            continue
    raise OSError("gear_plugin: no writable cache folder for the compiled wheel stations")


_MODULES: dict[tuple, Any] = {}


def _code_bytes(code: Any) -> bytes:
    """Bytecode, names and constants of a code object (nested ones included); not marshal, whose
    output depends on reference counts."""
    consts = [(_code_bytes(c) if hasattr(c, "co_code") else repr(c).encode()) for c in code.co_consts]
    return b"|".join([code.co_code, " ".join(code.co_names).encode(), *consts])


def _fingerprint(module: Any) -> bytes:
    """The code as loaded (not as on disk) of the module's functions and its constants: numba inlines
    kernels and freezes global constants into the station's machine code, so they name its cache."""
    parts = []
    for name, value in sorted(vars(module).items()):
        code = getattr(value, "__code__", None)
        if code is not None and getattr(value, "__module__", None) == module.__name__:
            parts.append(name.encode() + _code_bytes(code))
        elif isinstance(value, (int, float, str, tuple)) and not name.startswith("__"):
            parts.append(f"{name}={value!r}".encode())
    return b"\0".join(parts)


def _jit_line(name: str, inline: bool = False) -> str:
    """The line compiling ``name`` in a generated module: cached machine code; IEEE division (x/0 gives
    ±inf or NaN, which the divergence guards report, instead of a ZeroDivisionError check on every
    division); ``inline``: inlined into its compiled callers (no call and array-view overhead)."""
    options = "cache=True, error_model='numpy'" + (", inline='always'" if inline else "")
    return f"{name} = _njit({options})({name})\n"


def station_module(tyre: Any, actuator: Any, brake: Any, antiskid: Any):
    """The compiled station module for this combination of kernel models (generated and cached)."""
    bind = _bindings(tyre, actuator, brake, antiskid)
    key = tuple((s, f.__module__, f.__qualname__) for s, f in bind.items())
    mod = _MODULES.get(key)
    if mod is not None:
        return mod
    from gear_plugin.components import _station

    src = Path(_station.__file__).read_text()
    begin, end = src.index(_SLOT_BEGIN), src.index(_SLOT_END) + len(_SLOT_END)
    imports = [f"from {f.__module__} import {f.__qualname__} as {slot}" for slot, f in bind.items()]
    for slot, f in bind.items():
        if getattr(sys.modules[f.__module__], f.__qualname__, None) is not f:
            raise ValueError(f"kernel {f.__qualname__} of slot {slot} is not a module-level name of {f.__module__}")
    body = (src[:begin] + "\n".join(imports) + "\n" + src[end:] + "\n\nfrom numba import njit as _njit\n"
            + "".join(_jit_line(n, n in _station.INLINED) for n in _station.COMPILED))
    header = f'"""Generated by gear_plugin.components.kernels from _station.py for {sorted(set(key))}; do not edit."""\n'
    mod = _generated("gp_station", header + body, {f.__module__ for f in bind.values()} | {__name__})
    _MODULES[key] = mod
    return mod


def _generated(prefix: str, source: str, dependencies: set[str]):
    """Import the generated module ``source`` from the cache folder, named by a hash of it, of the code
    of the ``dependencies`` (module names) and of the numba version; written there if new."""
    import numba

    digest = hashlib.sha256(source.encode())
    for name in sorted(dependencies):
        digest.update(_fingerprint(sys.modules[name]))
    digest.update(numba.__version__.encode())
    name = f"{prefix}_{digest.hexdigest()[:20]}"
    path = _cache_dir() / f"{name}.py"
    if not path.is_file():
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(source)
        os.replace(tmp, path)
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def _kernel_modules(fn: Callable) -> set[str]:
    """The module of ``fn`` and those of the functions it names (the kernels numba inlines into it)."""
    names = {fn.__module__}
    for n in fn.__code__.co_names:
        g = fn.__globals__.get(n)
        if hasattr(g, "__code__") and getattr(g, "__module__", None) in sys.modules:
            names.add(g.__module__)
    return names


def program_module(groups: list[tuple[Any, int, bool, bool, tuple, tuple]], cols: tuple, before: Callable,
                   after: Callable):
    """The compiled *bank program* for these station groups, records and hooks: one call per step doing

        before(ctx, tab, inp); every group's bank_step (in order); records; after(ctx, tab, inp, out)

    ``groups``: (station module, n_states, has_brake, has_antiskid, row layout, wheel indices) per
    group, frozen into the code with ``cols`` (the row columns recorded); ``before``/``after``:
    module-level kernels. The generated ``program(ctx, tab, inp, out, W_0, W_1, ..., dt, n_sub, dst)``
    returns (0, −1) when all went well, (1, j) when wheel j's station failed (its status is
    out[j, 3]), (2, k) when ``after`` returned k ≥ 0; it writes dst[q·n + j] = W_g[row of j, cols[q]]
    for every wheel j (the records of the step, name-major).
    """
    key = (tuple((m.__name__, *rest) for m, *rest in groups), cols, before.__module__, before.__qualname__,
           after.__module__, after.__qualname__)
    mod = _MODULES.get(key)
    if mod is not None:
        return mod
    ws = ", ".join(f"W{g}" for g in range(len(groups)))
    lines = [f'"""Generated by gear_plugin.components.kernels.program_module for {key}; do not edit."""',
             "from numba import njit as _njit",
             f"from {before.__module__} import {before.__qualname__} as _before",
             f"from {after.__module__} import {after.__qualname__} as _after"]
    lines += [f"from {m.__name__} import bank_step as _bank{g}" for g, (m, *_) in enumerate(groups)]
    lines += [f"_COLS = {cols!r}"]
    lines += [f"_LAY{g}, _IDX{g} = {lay!r}, {idx!r}" for g, (*_, lay, idx) in enumerate(groups)]
    lines += ["", "", f"def program(ctx, tab, inp, out, {ws}, dt, n_sub, dst):",
              "    _before(ctx, tab, inp)", "    n = inp.shape[0]"]
    for g, (_, ns, hb, ha, _, _) in enumerate(groups):
        lines += [f"    bad = _bank{g}(W{g}, _LAY{g}, {ns}, {hb}, {ha}, _IDX{g}, inp, dt, n_sub, out)",
                  "    if bad >= 0:", f"        return 1, _IDX{g}[bad]",
                  f"    for k in range(W{g}.shape[0]):", f"        for q in range({len(cols)}):",
                  f"            dst[q * n + _IDX{g}[k]] = W{g}[k, _COLS[q]]"]
    lines += ["    bad = _after(ctx, tab, inp, out)", "    if bad >= 0:", "        return 2, bad", "    return 0, -1",
              "", "", _jit_line("program")]
    mod = _generated("gp_program", "\n".join(lines), _kernel_modules(before) | _kernel_modules(after))
    _MODULES[key] = mod
    return mod


# -- timing script ------------------------------------------------------------------------------------
def _bench(argv: list[str] | None = None) -> int:
    """``python -m gear_plugin.components.kernels [--interpreted]``: µs per JSBSim step of the gp_a320 gear.

    2 nose wheels (brush, unbraked) and 4 mains (lugre, carbon, eha, modulating) braking from 70 to 1 m/s
    at 200 Hz with n_sub = 1 (the benchmark scenario's settings), stepped one station at a time and as a
    WheelBank (one compiled call per model combination).
    """
    import argparse
    import time

    from gear_plugin.components.base import build
    from gear_plugin.components.wheel import WheelBank, WheelStation

    ap = argparse.ArgumentParser(description=_bench.__doc__.splitlines()[0])
    ap.add_argument("--interpreted", action="store_true", help="force the interpreted station")
    ap.add_argument("--steps", type=int, default=2760)
    args = ap.parse_args(argv)
    compiled = False if args.interpreted else None
    t0 = time.perf_counter()
    nose = [WheelStation(build("tyre", "brush_dry"), build("wheel", "a320_nose"), compiled=compiled) for _ in range(2)]
    mains = [WheelStation(build("tyre", "lugre_dry"), build("wheel", "a320_main"), build("brake", "carbon"),
                          build("actuator", "eha"), build("antiskid", "modulating"), compiled=compiled)
             for _ in range(4)]
    st = nose + mains
    bank = WheelBank(st)
    import numpy as np

    fz = np.array([40e3] * 2 + [150e3] * 4)
    vy = np.array([0.05 * (j - 2.5) for j in range(6)])
    cur = np.array([0.0] * 2 + [12.0] * 4)
    dt = 1 / 200
    for s in st:   # first calls: numba loads the machine code from its cache, or compiles it
        s.step(fz[0], 70.0, 0.0, 0.0, 70.0, dt, 1)
    bank.step(fz, np.full(6, 70.0), vy, cur, np.full(6, 70.0), dt, 1)
    t1 = time.perf_counter()
    print(f"start-up (build 6 stations + bank, first calls: load or compile): {t1 - t0:.3f} s; "
          f"compiled: {[s.compiled for s in st]}")

    def by_station():
        for s in st:
            s.reset(70.0 / s.wheel.radius)
        t = time.perf_counter()
        for k in range(args.steps):
            v = 70.0 - 0.025 * k
            for j, s in enumerate(st):
                s.step(fz[j], v, vy[j], cur[j], v, dt, 1)
        return (time.perf_counter() - t) / args.steps * 1e6

    def by_bank():
        for s in st:
            s.reset(70.0 / s.wheel.radius)
        vx = np.empty(6)
        t = time.perf_counter()
        for k in range(args.steps):
            vx[:] = 70.0 - 0.025 * k
            bank.step(fz, vx, vy, cur, vx, dt, 1)
        return (time.perf_counter() - t) / args.steps * 1e6

    by_station()
    us_station = by_station()
    om_station = [s.omega for s in st]
    us_bank = by_bank()
    om_bank = [s.omega for s in st]
    print(f"6 wheels, WheelStation.step each: {us_station:.1f} µs per JSBSim step")
    print(f"6 wheels, WheelBank.step:         {us_bank:.1f} µs per JSBSim step")
    print(f"final omega station {om_station}\nfinal omega bank    {om_bank}")
    return 0 if all(math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12) for a, b in zip(om_station, om_bank)) else 1


if __name__ == "__main__":
    sys.exit(_bench())
