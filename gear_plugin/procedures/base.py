"""The procedure interface: what the run loop (gear_plugin/simulation.py) asks of a procedure.

A procedure is what the crew and the aircraft's automation do during a run: it owns every command
that is not the gear's own (engine cuts and throttles, brake demand, spoilers, reversers, rudder and
steering orders through its pilot) and the run's end condition. The aircraft and the gear are the
same for every procedure; a rejected take-off, a continued take-off and a landing differ only here.

Order of the calls (t: s after brake release; ``raw``: the aircraft state row, fdm/state.py, a float64
array: a value kept for the summary is taken as a Python float, ``raw.item(i)``, since numpy
scalars compare to numpy booleans, which JSON does not write):

1. ``bind(aircraft, gear, t0)`` once the aircraft, its engines and the gear mode are built;
2. per JSBSim step: ``step(t, raw, speed, record) -> (left, right)`` brake demand (0..1); writes
   this step's channels (``channel_names()``) into ``record`` and sets its JSBSim commands for the
   next step; then ``ended(t, speed)``: has the procedure's end condition been reached?
3. after the run: ``events()`` — each event's name and time, s (None: did not happen), in the
   order they can happen; ``cut_times_s()`` — when each engine's thrust was cut, s;
   ``summary()`` — the procedure's entries of the run summary (its name, settings, events).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:
    from gear_plugin.fdm.model import AircraftModel
    from gear_plugin.gear_modes import GearMode


@runtime_checkable
class Procedure(Protocol):
    """A procedure (see the module docstring for the order of the calls)."""

    name: str
    end_reason: str   # the run's end_reason once ``ended`` holds ("stopped": an RTO; "screen_height": a take-off)

    def bind(self, aircraft: AircraftModel, gear: GearMode, t0: float) -> None:
        """Take property handles and write the initial commands (before the first step)."""

    def channel_names(self) -> list[str]:
        """Names (with their SI unit suffix) of the per-step channels ``step`` records."""

    def step(self, t: float, raw: np.ndarray, speed: float, record: np.ndarray) -> tuple[float, float]:
        """Commands of this step: the left/right brake demand (0..1) returned, the rest set in JSBSim."""

    def ended(self, t: float, speed: float) -> bool:
        """True once the procedure's end condition holds (an RTO: full stop after its first action)."""

    def events(self) -> dict[str, float | None]:
        """Event name → time after brake release, s (None: not reached in this run)."""

    def cut_times_s(self) -> list[float | None]:
        """Time each engine's (left, right) thrust was cut (failure or throttle retard), s (None: not reached)."""

    def summary(self) -> dict:
        """The procedure's entries of the run summary."""
