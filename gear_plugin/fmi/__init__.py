"""FMI for gear_plugin: FMUs in component slots (import, FMPy) and components as FMUs (export, PythonFMU).

* Import: a variant string ``"fmu:<mapping.toml>"`` in any actuator, brake or tyre slot (scenario
  ``gear.actuator``, ``gear.units.<UNIT>.actuator``, or the gear-system description) builds an
  FMU-backed component (:func:`build_fmu_component`); the mapping file is described in
  :mod:`gear_plugin.fmi.mapping`.
* Export: :func:`gear_plugin.fmi.export.export_fmu` / ``gear-plugin export-fmu VARIANT --out FILE.fmu``.

FMPy and PythonFMU are optional dependencies (``pip install 'gear_plugin[fmi]'``); this package
imports them only when an FMU is used. See docs/fmi.md.
"""
from __future__ import annotations

from gear_plugin.fmi.mapping import FMU_PREFIX, FmuError, load_mapping, parse_variant


def is_fmu_variant(variant: object) -> bool:
    """True for a variant string ``fmu:<mapping.toml>``."""
    return isinstance(variant, str) and variant.startswith(FMU_PREFIX)


def build_fmu_component(kind: str, variant: str, overrides=None, instance_name: str | None = None):
    """The FMU-backed component of ``kind`` for ``fmu:<mapping.toml>`` (see fmu_component.py)."""
    from gear_plugin.fmi.fmu_component import build_fmu_component as _build

    return _build(kind, variant, overrides, instance_name)


__all__ = ["FMU_PREFIX", "FmuError", "build_fmu_component", "is_fmu_variant", "load_mapping", "parse_variant"]
