"""The landing-gear system level: component kinds, models and variants (SI units, no JSBSim)."""
from gear_plugin.components.base import ComponentError, available_variants, build, load_variant, register

__all__ = ["ComponentError", "available_variants", "build", "load_variant", "register"]
