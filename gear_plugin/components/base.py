"""Component kinds, their models and variants: the registry, variant files and plug-ins.

Vocabulary
----------
kind     one function of the landing gear (``tyre``, ``wheel``, ``brake``, ``actuator``,
         ``antiskid``, ``strut``, ``steering``). All models of a kind share one interface.
model    a class implementing a kind (``lugre``, ``ema``...), registered with :func:`register`. It
         declares its parameters once, ``PARAMETERS = Parameters({...})`` (see
         :mod:`gear_plugin.components.params`: unit, default or required, bounds, description).
variant  a parameter set for a model, one TOML file ``data/<kind>/<variant>.toml`` of this package
         (or of a plug-in package), chosen by name in a scenario (``actuator = "eha"``).

Variant file format::

    kind = "actuator"
    model = "eha"
    description = "..."
    [parameters]
    piston_area = { value = 49.48, unit = "cm^2", source = "estimate: ..." }

A variant may instead be sized from requirements: ``sizing = "<rule>"`` names a sizing rule of the kind
(:func:`register_sizing`; the actuators' are in ``actuators/sizing.py``, one per model), which derives
every parameter from the requirements, each with ``source = "derived: <rule>"``. The requirements come
from a shared file ``data/<kind>/requirements/<name>.toml`` (its ``[requirements]`` table) named by
``requirements_file = "<name>"``, then from the variant's own ``[requirements]`` table (which overrides
the shared file's entries), each ``{value, unit, source}`` and checked against the rule's declaration
like parameters; entries in ``[parameters]`` still override any derived value by hand::

    kind = "actuator"
    model = "ema"
    sizing = "ema"
    requirements_file = "a320_carbon"
    [requirements]
    force_bandwidth = { value = 20.0, unit = "Hz", source = "..." }

The loader checks that the file's ``kind`` matches, that each entry is ``{value, unit, source}``
with a finite number, that the unit converts to the declared one (converted at load time), that
every required parameter is present and none unknown, and the declared bounds and rules. Errors
name the file, the field, the value and what is allowed.

Plug-ins
--------
Another installed package adds models and variants through the entry-point group
``gear_plugin.components`` (as FAST-OAD does for its plug-ins). In its ``pyproject.toml``::

    [project.entry-points."gear_plugin.components"]
    my_tyres = "my_package.tyres"

The entry point names a module; importing it runs its ``@register`` decorators. Its variant files
are the ``data/<kind>/*.toml`` of that module's package (``importlib.resources``). A plug-in model
or variant is then selected by name like a built-in one (``gear.tyre = "my_tyre"``); a name that
is already taken is an error naming both.
"""
from __future__ import annotations

import importlib
import math
import os
import sys
import time
from dataclasses import dataclass, field
from enum import IntEnum
from importlib import metadata, resources
from typing import TYPE_CHECKING, Any, Callable, ClassVar, Mapping, TypeVar

from gear_plugin.components.kinds import KINDS as KIND_SPECS
from gear_plugin.components.params import ComponentError, Parameters, convert, layout, vector
from gear_plugin.files import read_toml

if TYPE_CHECKING:
    from importlib.abc import Traversable

ENTRY_POINT_GROUP = "gear_plugin.components"
# the modules of this package that register built-in models (imported on first use of the registry,
# by name: the models import this module, so it must not import them)
BUILTIN_MODULES = ("actuators", "brakes", "control", "gear_leg", "steering", "struts", "tyres", "wheel")
KINDS = tuple(KIND_SPECS)

# the modules that register built-in sizing rules (imported by name after the models, as BUILTIN_MODULES)
SIZING_MODULES = ("actuators.sizing",)
REQUIREMENTS_FOLDER = "requirements"   # data/<kind>/requirements/<name>.toml: shared requirements files

__all__ = ["ComponentError", "Component", "Parameter", "Sizing", "Variant", "available_variants", "build",
           "load_variant", "model_class", "models", "register", "register_sizing", "sizings"]


@dataclass(frozen=True)
class Parameter:
    """One parameter value (in the declared SI unit) with its unit and where it comes from."""

    value: float
    unit: str
    source: str


class Component:
    """Base class of every model: its declared parameters, checked, in ``self.p`` (name -> float, SI).

    ``INPUTS``/``OUTPUTS`` (name -> SI unit) are set by :func:`register` from the kind
    (``kinds.py``): the kind's inputs, its required outputs and the ``OPTIONAL_OUTPUTS`` the model has.
    A model with kernels names its kernel parameter vector by ``LAYOUT`` (``params.layout``: declared
    parameters and the values ``derived()`` computes from them), filled by :meth:`kernel_parameters`.
    """

    kind: ClassVar[str] = ""
    model: ClassVar[str] = ""
    PARAMETERS: ClassVar[Parameters] = Parameters({})
    OPTIONAL_OUTPUTS: ClassVar[tuple[str, ...]] = ()
    INPUTS: ClassVar[Mapping[str, str]] = {}
    OUTPUTS: ClassVar[Mapping[str, str]] = {}
    LAYOUT: ClassVar[type[IntEnum]] = layout("NoKernels")

    def __init__(self, parameters: Mapping[str, float]):
        self.p: dict[str, float] = self.PARAMETERS.check(parameters, f"{self.kind} model '{self.model}'")

    def derived(self) -> dict[str, float]:
        """Values computed from the parameters that the kernels read (named in ``LAYOUT``)."""
        return {}

    def kernel_parameters(self) -> list[float]:
        """The kernels' parameter vector, in ``LAYOUT`` order."""
        return vector(self.LAYOUT, {**self.p, **self.derived()})

    def bind_state(self, storage: Any) -> None:
        """Keep the state array ``_s`` (of a model with kernels) in ``storage`` from now on: a float64
        array of the same length, e.g. a view into a wheel station's row; the current state is copied there."""
        storage[:] = self._s
        self._s = storage


C = TypeVar("C", bound=type[Component])
_MODELS: dict[tuple[str, str], type[Component]] = {}


def register(kind: str, model: str) -> Callable[[C], C]:
    """Class decorator: make ``cls`` available as ``model`` of ``kind``."""

    def deco(cls: C) -> C:
        if kind not in KINDS:
            raise ValueError(f"unknown component kind '{kind}', allowed: {KINDS}")
        taken = _MODELS.get((kind, model))
        if taken is not None and taken.__qualname__ != cls.__qualname__:
            raise ComponentError(f"{kind} model '{model}' of {cls.__module__}.{cls.__qualname__} is already "
                                 f"registered by {taken.__module__}.{taken.__qualname__}")
        cls.kind, cls.model = kind, model
        cls.INPUTS, cls.OUTPUTS = _ports(cls, KIND_SPECS[kind])
        if not isinstance(cls.PARAMETERS, Parameters):
            raise TypeError(f"{cls.__qualname__}.PARAMETERS must be a components.params.Parameters declaration")
        _MODELS[(kind, model)] = cls
        return cls

    return deco


def _ports(cls: type[Component], spec) -> tuple[dict[str, str], dict[str, str]]:
    """The model's (inputs, outputs) from its kind. A model that lists ports itself (a plug-in
    written against an older interface) must list the kind's inputs and a subset of its outputs
    that holds the required ones, with the kind's units."""
    outputs = spec.model_outputs(cls.OPTIONAL_OUTPUTS)
    own_in, own_out = cls.__dict__.get("INPUTS"), cls.__dict__.get("OUTPUTS")
    if own_out is not None:
        outputs = spec.model_outputs([n for n in own_out if n not in spec.required_outputs])
    bad = [(name, dict(own), ports) for name, own, ports in (("INPUTS", own_in, spec.inputs), ("OUTPUTS", own_out, outputs))
           if own is not None and dict(own) != dict(ports)]
    if bad:
        raise ValueError(f"{cls.__module__}.{cls.__qualname__}: {bad[0][0]} {bad[0][1]} differ from the ports of kind "
                         f"'{spec.name}' (components/kinds.py): {bad[0][2]}")
    return dict(spec.inputs), outputs


def model_class(kind: str, model: str) -> type[Component]:
    _load_models()
    try:
        return _MODELS[(kind, model)]
    except KeyError:
        raise ComponentError(f"unknown {kind} model '{model}', allowed: {models(kind)}") from None


def models(kind: str) -> list[str]:
    """The registered model names of ``kind`` (built-in and plug-in)."""
    _load_models()
    return sorted(m for k, m in _MODELS if k == kind)


# -- variant files: this package's data folder and the plug-ins' ----------------------------------------
_DATA_ROOTS: list[tuple[str, Traversable]] = []     # (origin, folder holding <kind>/<variant>.toml)
_LOADED = False


def _load_models() -> None:
    """Import the built-in models and the plug-ins of the entry-point group (once)."""
    global _LOADED
    if _LOADED:
        return
    _LOADED = True
    for module in BUILTIN_MODULES + SIZING_MODULES:   # their @register / register_sizing calls run on import
        importlib.import_module(f"gear_plugin.components.{module}")

    _DATA_ROOTS[:] = [("gear_plugin", resources.files("gear_plugin.components") / "data")]
    for ep in sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        where = f"plug-in '{ep.name}' ({ENTRY_POINT_GROUP} entry point = {ep.value!r})"
        try:
            obj = ep.load()
        except Exception as exc:
            _LOADED = False
            raise ComponentError(f"{where}: import failed ({type(exc).__name__}: {exc})") from None
        module = getattr(obj, "__name__", "") if isinstance(obj, type(sys)) else getattr(obj, "__module__", "")
        package = (sys.modules[module].__package__ or module) if module in sys.modules else module
        if callable(obj) and not isinstance(obj, type(sys)):
            obj()
        data = resources.files(package) / "data"
        if data.is_dir():
            _DATA_ROOTS.append((where, data))


# kind -> (the folders' modification times, its variant files): a run builds ~30 components, and
# listing their folders each time was a tenth of a run's start-up (issue 28); a file added, removed or
# renamed changes its folder's time, and the list is made again
_LISTED: dict[str, tuple[tuple, dict[str, tuple[Traversable, str]]]] = {}
RACY_NS = 2_000_000_000   # a folder modified less than this before its listing is listed again next time, ns


def _folder_times(kind: str) -> tuple | None:
    """(folder, st_mtime_ns) of each data root's ``kind`` folder; None if one is not a folder on disk."""
    out = []
    for _, root in _DATA_ROOTS:
        try:
            out.append((str(root / kind), os.stat(root / kind).st_mtime_ns))
        except FileNotFoundError:
            out.append((str(root / kind), None))
        except (TypeError, OSError):
            return None
    return tuple(out)


def _variant_files(kind: str) -> dict[str, tuple[Traversable, str]]:
    """variant name -> (file, origin) of every variant of ``kind``; a name defined twice is an error."""
    _load_models()
    times = _folder_times(kind)
    listed = _LISTED.get(kind)
    if listed is not None and times is not None and listed[0] == times:
        return listed[1]
    out = _list_variant_files(kind)
    recent = times is None or any(t is not None and time.time_ns() - t < RACY_NS for _, t in times)
    if not recent:   # (a folder changed within the clock's granularity of now could change again unseen)
        _LISTED[kind] = (times, out)
    return out


def _list_variant_files(kind: str) -> dict[str, tuple[Traversable, str]]:
    """The variant files of ``kind`` in every data root (see :func:`_variant_files`)."""
    out: dict[str, tuple[Traversable, str]] = {}
    for origin, root in _DATA_ROOTS:
        folder = root / kind
        if not folder.is_dir():
            continue
        for f in folder.iterdir():
            if not f.name.endswith(".toml"):
                continue
            name = f.name[:-5]
            if name in out:
                raise ComponentError(f"{kind} variant '{name}' is defined twice: {out[name][0]} ({out[name][1]}) "
                                     f"and {f} ({origin})")
            out[name] = (f, origin)
    return out


def available_variants(kind: str) -> list[str]:
    return sorted(_variant_files(kind))


@dataclass(frozen=True)
class Sizing:
    """A rule that derives every parameter of ``model`` (of ``kind``) from requirements:
    ``derive(values)`` takes the requirement values (SI, checked against ``requirements``) and returns
    name -> an object with ``value``, ``unit`` and ``how`` (wheel_sizing.Derived)."""

    kind: str
    name: str
    model: str
    requirements: Parameters
    derive: Callable[[Mapping[str, float]], Mapping[str, Any]]


_SIZINGS: dict[tuple[str, str], Sizing] = {}


def register_sizing(sizing: Sizing) -> None:
    """Make ``sizing`` selectable as ``sizing = "<name>"`` in variant files of its kind."""
    key = (sizing.kind, sizing.name)
    if key in _SIZINGS and _SIZINGS[key] is not sizing:
        raise ComponentError(f"{sizing.kind} sizing '{sizing.name}' is registered twice")
    _SIZINGS[key] = sizing


def sizings(kind: str) -> dict[str, Sizing]:
    """name -> sizing rule of ``kind``."""
    _load_models()
    return {name: s for (k, name), s in _SIZINGS.items() if k == kind}


@dataclass(frozen=True)
class Variant:
    """A parsed variant file: parameter values in the declared SI units (and, for a sized variant, the
    requirements it was sized from and the sizing rule's name)."""

    kind: str
    name: str
    model: str
    description: str
    parameters: dict[str, Parameter]
    path: Any
    origin: str = "gear_plugin"
    requirements: dict[str, Parameter] = field(default_factory=dict)
    sizing: str = ""

    def values(self) -> dict[str, float]:
        return {k: p.value for k, p in self.parameters.items()}


# (kind, variant, file) -> (signature of the files it was read from, Variant): a run builds ~30 components
# from a few variants; parsing their TOML again each time was most of a run's start-up (issue 28)
_PARSED: dict[tuple[str, str, str], tuple[tuple, Variant]] = {}


def _signature(*paths: Any) -> tuple | None:
    """The content of these files, (path, bytes) each (a read and a comparison cost ~1 % of a parse);
    None when one is not a plain file on disk (then nothing is kept)."""
    out = []
    for path in paths:
        try:
            with open(path, "rb") as f:
                out.append((str(path), f.read()))
        except (TypeError, OSError):
            return None
    return tuple(out)


def load_variant(kind: str, variant: str) -> Variant:
    """Parse and validate the variant file of ``kind`` named ``variant`` (kept, and read again only
    when the file or its shared requirements file changes on disk)."""
    files = _variant_files(kind)
    if variant not in files:
        raise ComponentError(f"{kind} variant '{variant}': no such variant file; allowed: {sorted(files)}")
    key = (kind, variant, str(files[variant][0]))
    kept = _PARSED.get(key)
    if kept is not None and _signature(*(f for f, _ in kept[0])) == kept[0]:
        return kept[1]
    v, read = _parse_variant(kind, variant, *files[variant])
    signature = _signature(*read)
    if signature is not None:
        _PARSED[key] = (signature, v)
    return v


def _parse_variant(kind: str, variant: str, path: Any, origin: str) -> tuple[Variant, list[Any]]:
    """The variant file ``path`` of ``kind`` parsed and validated (see the module docstring), and the
    files read for it (the variant's, its shared requirements file)."""
    doc = read_toml(path, "variant file", ComponentError)
    if doc.get("kind") != kind:
        raise ComponentError(f"{path}: field 'kind' is {doc.get('kind')!r}, expected {kind!r}")
    cls = model_class(kind, str(doc.get("model")))
    decl = cls.PARAMETERS
    raw = doc.get("parameters", {})
    if not isinstance(raw, dict):
        raise ComponentError(f"{path}: field 'parameters' = {raw!r}; expected a table of {{value, unit, source}}")
    unknown = sorted(set(raw) - set(decl))
    if unknown:
        raise ComponentError(f"{path}: field 'parameters.{unknown[0]}' is not a parameter of model '{cls.model}'; "
                             f"allowed: {sorted(decl)}")
    derived, requirements = _sized(path, kind, doc, cls.model)
    entries = {**{n: (convert(d.value, d.unit, decl[n].unit), f"derived: {d.how}") for n, d in derived.items()},
               **{name: _parse_entry(path, f"parameters.{name}", entry, decl[name].unit) for name, entry in raw.items()}}
    values = decl.check({n: v for n, (v, _) in entries.items()}, str(path), lambda n: f"field 'parameters.{n}.value'")
    params = {n: Parameter(values[n], decl[n].unit, entries[n][1] if n in entries else f"default: {decl[n].source}")
              for n in decl}
    read = [path] + ([_requirements_file(path, kind, doc["requirements_file"])] if "requirements_file" in doc else [])
    return Variant(kind, variant, cls.model, str(doc.get("description", "")), params, path, origin, requirements,
                   str(doc.get("sizing", ""))), read


def _sized(path: Any, kind: str, doc: Mapping[str, Any], model: str) -> tuple[Mapping[str, Any], dict[str, Parameter]]:
    """(name -> derived value, requirements) of a variant with ``sizing``; ({}, {}) without it."""
    if "sizing" not in doc:
        extra = [k for k in ("requirements", "requirements_file") if k in doc]
        if extra:
            raise ComponentError(f"{path}: field '{extra[0]}' needs field 'sizing'; allowed: "
                                 f"sizing = one of {sorted(sizings(kind))}")
        return {}, {}
    rules = {n: s for n, s in sizings(kind).items() if s.model == model}
    rule = rules.get(doc["sizing"]) if isinstance(doc["sizing"], str) else None
    if rule is None:
        raise ComponentError(f"{path}: field 'sizing' = {doc['sizing']!r}; allowed for model '{model}': {sorted(rules)}")
    decl = rule.requirements
    entries: dict[str, tuple[float, str]] = {}
    if "requirements_file" in doc:
        shared = _requirements_file(path, kind, doc["requirements_file"])
        entries.update(_requirement_entries(shared, read_toml(shared, "requirements file", ComponentError), decl))
    entries.update(_requirement_entries(path, doc, decl))
    values = decl.check({n: v for n, (v, _) in entries.items()}, str(path), lambda n: f"field 'requirements.{n}.value'")
    try:
        derived = rule.derive(values)
    except ComponentError as exc:
        raise ComponentError(f"{path}: {exc}") from None
    requirements = {n: Parameter(values[n], decl[n].unit, entries[n][1] if n in entries else f"default: {decl[n].source}")
                    for n in decl}
    return derived, requirements


def _requirements_file(path: Any, kind: str, name: Any) -> Any:
    """The shared requirements file ``data/<kind>/requirements/<name>.toml`` (first data root that has it)."""
    found = {f.name[:-5]: f for _, root in reversed(_DATA_ROOTS) if (root / kind / REQUIREMENTS_FOLDER).is_dir()
             for f in (root / kind / REQUIREMENTS_FOLDER).iterdir() if f.name.endswith(".toml")}
    if not isinstance(name, str) or name not in found:
        raise ComponentError(f"{path}: field 'requirements_file' = {name!r}; allowed: {sorted(found)}")
    return found[name]


def _requirement_entries(path: Any, doc: Mapping[str, Any], decl: Parameters) -> dict[str, tuple[float, str]]:
    """name -> (value in the declared unit, source) of the ``[requirements]`` table of ``doc`` (file ``path``)."""
    raw = doc.get("requirements", {})
    if not isinstance(raw, dict):
        raise ComponentError(f"{path}: field 'requirements' = {raw!r}; expected a table of {{value, unit, source}}")
    unknown = sorted(set(raw) - set(decl))
    if unknown:
        raise ComponentError(f"{path}: field 'requirements.{unknown[0]}' is not a requirement; allowed: {sorted(decl)}")
    return {n: _parse_entry(path, f"requirements.{n}", e, decl[n].unit) for n, e in raw.items()}


def _parse_entry(path: Any, at: str, entry: Any, unit: str) -> tuple[float, str]:
    """(value in the declared unit, source) of the ``{value, unit, source}`` entry at ``at``."""
    if not isinstance(entry, dict) or set(entry) != {"value", "unit", "source"}:
        raise ComponentError(f"{path}: field '{at}' = {entry!r}; expected {{value, unit, source}}")
    value, given = entry["value"], entry["unit"]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ComponentError(f"{path}: field '{at}.value' = {value!r}; expected a finite number")
    if not isinstance(given, str):
        raise ComponentError(f"{path}: field '{at}.unit' = {given!r}; expected a unit string such as {unit!r}")
    try:
        return convert(float(value), given, unit), str(entry["source"])
    except ValueError as exc:
        raise ComponentError(f"{path}: field '{at}.unit' = {given!r}; expected {unit!r} or a unit convertible "
                             f"to it ({exc})") from None


def build(kind: str, variant: str, overrides: Mapping[str, float] | None = None) -> Component:
    """Instantiate ``variant`` of ``kind``, with optional overrides (SI, declared names): parameters,
    and for a variant sized from requirements also requirements, which re-run its sizing (the derived
    parameters follow; those the variant file gives by hand stay) before the parameter overrides apply."""
    v = load_variant(kind, variant)
    cls = model_class(kind, v.model)
    values = v.values()
    if overrides:
        where = f"{kind} variant '{variant}' ({v.path}) with overrides {sorted(overrides)}"
        unknown = sorted(set(overrides) - set(cls.PARAMETERS) - set(v.requirements))
        if unknown and v.requirements:
            raise ComponentError(f"{where}: override '{unknown[0]}' is neither a parameter nor a requirement; "
                                 f"allowed: {sorted(cls.PARAMETERS)} or {sorted(v.requirements)}")
        required = {n: x for n, x in overrides.items() if n in v.requirements}
        if required:
            values.update(_resized(v, required, where))
        values.update({n: x for n, x in overrides.items() if n not in required})
        values = cls.PARAMETERS.check(values, where, lambda n: f"override '{n}'")
    return cls(values)


def _resized(v: Variant, required: Mapping[str, float], where: str) -> dict[str, float]:
    """The derived parameters of sized variant ``v`` with the requirements ``required`` overridden
    (SI), in the declared units; the parameters its file gives by hand are left out (they stay)."""
    rule = sizings(v.kind)[v.sizing]
    requirements = rule.requirements.check({**{n: p.value for n, p in v.requirements.items()}, **required}, where,
                                           lambda n: f"override '{n}'")
    try:
        derived = rule.derive(requirements)
    except ComponentError as exc:
        raise ComponentError(f"{where}: {exc}") from None
    decl = model_class(v.kind, v.model).PARAMETERS
    return {n: convert(d.value, d.unit, decl[n].unit) for n, d in derived.items()
            if v.parameters[n].source.startswith("derived:")}
