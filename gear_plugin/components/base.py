"""Component kinds, their standard interfaces, and the registry of models and variants.

Vocabulary
----------
kind     one function of the landing gear (``tyre``, ``wheel``, ``brake``, ``actuator``,
         ``antiskid``, ``strut``, ``steering``). All models of a kind share one interface.
model    a class implementing a kind (``lugre``, ``ema``...). Registered with :func:`register`.
variant  a parameter set for a model, one TOML file in ``components/data/<kind>/<variant>.toml``,
         chosen by name in a scenario (``actuator = "eha"``).

Every model declares ``PARAMETERS``, ``INPUTS`` and ``OUTPUTS``: dicts of name -> unit string (SI).
These are the named real values that can later be mapped onto an FMI model. Parameter values come
only from variant files (or explicit overrides), never from defaults in code.

Variant file format::

    kind = "actuator"
    model = "eha"
    description = "..."
    [parameters]
    piston_area = { value = 2.0e-3, unit = "m^2", source = "estimate: ..." }

The loader checks that the file's ``kind`` matches, that every declared parameter is present,
that no unknown parameter is given, that each unit string equals the declared unit, and that each
value is a finite number. Errors name the file, the field, the value and what is allowed.
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, ClassVar, Mapping, TypeVar

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

DATA_DIR = Path(__file__).resolve().parent / "data"

KINDS = ("tyre", "wheel", "brake", "actuator", "antiskid", "strut", "steering")


class ComponentError(ValueError):
    """A variant file or parameter set is invalid. The message is meant for the user."""


@dataclass(frozen=True)
class Parameter:
    """One parameter value with its unit and where it comes from."""

    value: float
    unit: str
    source: str


class Component:
    """Base class of every model: declared ports and parameters, and the parameter mapping.

    Subclasses set the class attributes and read their parameters from ``self.p`` (a dict of
    name -> float, SI units as declared in ``PARAMETERS``).
    """

    kind: ClassVar[str] = ""
    model: ClassVar[str] = ""
    PARAMETERS: ClassVar[Mapping[str, str]] = {}
    INPUTS: ClassVar[Mapping[str, str]] = {}
    OUTPUTS: ClassVar[Mapping[str, str]] = {}

    def __init__(self, parameters: Mapping[str, float]):
        missing = sorted(set(self.PARAMETERS) - set(parameters))
        unknown = sorted(set(parameters) - set(self.PARAMETERS))
        if missing or unknown:
            raise ComponentError(
                f"{self.kind} model '{self.model}': missing parameters {missing}, unknown {unknown}; "
                f"allowed: {sorted(self.PARAMETERS)}"
            )
        self.p: dict[str, float] = {k: float(v) for k, v in parameters.items()}


C = TypeVar("C", bound=type[Component])
_MODELS: dict[tuple[str, str], type[Component]] = {}


def register(kind: str, model: str) -> Callable[[C], C]:
    """Class decorator: make ``cls`` available as ``model`` of ``kind``."""

    def deco(cls: C) -> C:
        if kind not in KINDS:
            raise ValueError(f"unknown component kind '{kind}', allowed: {KINDS}")
        cls.kind, cls.model = kind, model
        _MODELS[(kind, model)] = cls
        return cls

    return deco


def model_class(kind: str, model: str) -> type[Component]:
    _import_builtin_models()
    try:
        return _MODELS[(kind, model)]
    except KeyError:
        allowed = sorted(m for k, m in _MODELS if k == kind)
        raise ComponentError(f"unknown {kind} model '{model}', allowed: {allowed}") from None


def variant_path(kind: str, variant: str) -> Path:
    return DATA_DIR / kind / f"{variant}.toml"


def available_variants(kind: str) -> list[str]:
    return sorted(p.stem for p in (DATA_DIR / kind).glob("*.toml"))


@dataclass(frozen=True)
class Variant:
    """A parsed variant file."""

    kind: str
    name: str
    model: str
    description: str
    parameters: dict[str, Parameter]
    path: Path

    def values(self) -> dict[str, float]:
        return {k: p.value for k, p in self.parameters.items()}


def load_variant(kind: str, variant: str) -> Variant:
    """Parse and validate ``data/<kind>/<variant>.toml``."""
    _import_builtin_models()
    path = variant_path(kind, variant)
    if not path.is_file():
        raise ComponentError(
            f"{kind} variant '{variant}': no file {path}; allowed: {available_variants(kind)}"
        )
    try:
        doc = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ComponentError(f"{path}: not valid TOML ({exc})") from None
    if doc.get("kind") != kind:
        raise ComponentError(f"{path}: field 'kind' is {doc.get('kind')!r}, expected {kind!r}")
    cls = model_class(kind, str(doc.get("model")))
    raw = doc.get("parameters", {})
    params = {name: _parse_parameter(path, name, entry, cls) for name, entry in raw.items()}
    missing = sorted(set(cls.PARAMETERS) - set(params))
    if missing:
        raise ComponentError(f"{path}: missing parameters {missing} for model '{cls.model}'")
    return Variant(kind, variant, cls.model, str(doc.get("description", "")), params, path)


def _parse_parameter(path: Path, name: str, entry: Any, cls: type[Component]) -> Parameter:
    field = f"parameters.{name}"
    if name not in cls.PARAMETERS:
        raise ComponentError(
            f"{path}: field '{field}' is not a parameter of model '{cls.model}'; "
            f"allowed: {sorted(cls.PARAMETERS)}"
        )
    if not isinstance(entry, dict) or set(entry) != {"value", "unit", "source"}:
        raise ComponentError(f"{path}: field '{field}' = {entry!r}; expected {{value, unit, source}}")
    value, unit = entry["value"], entry["unit"]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ComponentError(f"{path}: field '{field}.value' = {value!r}; expected a finite number")
    if unit != cls.PARAMETERS[name]:
        raise ComponentError(
            f"{path}: field '{field}.unit' = {unit!r}; model '{cls.model}' expects {cls.PARAMETERS[name]!r}"
        )
    return Parameter(float(value), unit, str(entry["source"]))


def build(kind: str, variant: str, overrides: Mapping[str, float] | None = None) -> Component:
    """Instantiate ``variant`` of ``kind``, with optional parameter overrides (SI, same names)."""
    v = load_variant(kind, variant)
    values = v.values()
    for name, value in (overrides or {}).items():
        if name not in values:
            raise ComponentError(
                f"{kind} variant '{variant}': override '{name}' is not a parameter; "
                f"allowed: {sorted(values)}"
            )
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ComponentError(
                f"{kind} variant '{variant}': override '{name}' = {value!r}; expected a finite number"
            )
        values[name] = float(value)
    return model_class(kind, v.model)(values)


def _import_builtin_models() -> None:
    """Import the modules that register the built-in models (idempotent)."""
    from gear_plugin.components import _builtin  # noqa: F401
