"""Errors that end a run; their messages are meant for the user."""
from __future__ import annotations


class SimulationError(RuntimeError):
    """The simulation diverged or could not continue; the message names the component, quantity and time."""
