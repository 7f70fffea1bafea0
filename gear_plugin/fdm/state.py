"""The aircraft state at the JSBSim boundary: read raw per step, converted to SI after the run.

Per step :attr:`AircraftState.reader` writes the raw JSBSim values (ft, lbf, rad, in) of a fixed list
of properties into the run's row, in one compiled call (fdm/native.py); the run stores them as they are. :meth:`AircraftState.derive`
turns the stored columns into the SI channels of the time series, vectorised over the whole run:

    along, cross of the CG         runway frame (RunwayFrame) of (n, e) from brake release, m
    along_<gear>, cross_<gear>     the same for each BOGEY's contact patch: CG + C_bn·r, r = CG → patch
                                   in body axes (gear z + compression, ft), C_bn = body → NED (φ, θ, ψ)
    ground_speed_mps               vg
    heading_deg                    ψ in [0, 360)
    lateral_accel_cg_mps2          Ny·g0
    aero_power_w                   F_aero·v (body axes, Earth-relative velocity), W
    u_body_mps                     u
    thrust_<name>_n                thrust per engine (engines/base.py: names), N
    thrust_left_n, thrust_right_n  the sum of each side's engines (a centre engine counts half to each), N

Row layout: the scalars, each engine's power setting and thrust (lbf; SETTINGS_AT on), 4 per BOGEY
(:attr:`AircraftState.gear_at` on), the extras.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from gear_plugin import units
from gear_plugin.fdm.model import AircraftModel, body_arm_ft, body_to_ned
from gear_plugin.fdm.native import NodeReader
from gear_plugin.unit_names import slug

_SCALARS = ("simulation/sim-time-sec", "position/from-start-neu-n-ft", "position/from-start-neu-e-ft",
            "velocities/vg-fps", "attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad",
            "accelerations/Ny", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in",
            "velocities/u-fps", "velocities/v-fps", "velocities/w-fps",
            "forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs")
(TIME, N, E, VG, PHI, THETA, PSI, NY, CGX, CGY, CGZ, U, V, W, FX, FY, FZ) = range(len(_SCALARS))
SETTINGS_AT = len(_SCALARS)   # the engines' power settings (lbf), then their thrusts, in the row
_PER_GEAR = ("x-position", "y-position", "z-position", "compression-ft")


class AircraftState:
    """The raw per-step read of ``aircraft`` and its conversion to SI channels.

    ``extra``: further properties someone else needs every step (the gear mode's); they are read
    in the same pass, once, after the state's own, and :meth:`columns` says where they are.
    """

    def __init__(self, aircraft: AircraftModel, extra: Sequence[str] = ()):
        self.aircraft = aircraft
        self.gears = [slug(c.name) for c in aircraft.bogeys()]
        engines = aircraft.engines
        self.engine_names, self.engine_sides = engines.names, [e.side for e in engines.specs]
        self.gear_at = SETTINGS_AT + 2 * len(engines.names)
        paths = [*_SCALARS, *engines.setting_properties, *engines.thrust_properties,
                 *(f"gear/unit[{c.index}]/{q}" for c in aircraft.bogeys() for q in _PER_GEAR)]
        paths += [q for q in dict.fromkeys(extra) if q not in paths]
        self._index = {path: i for i, path in enumerate(paths)}
        self.reader = NodeReader(aircraft.props, paths)
        self.width = len(paths)

    def read(self) -> np.ndarray:
        """The raw values, a new array: :data:`_SCALARS`, settings and thrusts (lbf), 4 per BOGEY
        (x, y, z in, compression ft), the extras (the run loop calls :attr:`reader` into its row instead)."""
        out = np.empty(self.width)
        self.reader.read(self.reader.plan, out)
        return out

    def columns(self, paths: Sequence[str]) -> tuple[int, ...]:
        """Where the values of ``paths`` (read, or extras given) are in a :meth:`read` row."""
        return tuple(self._index[q] for q in paths)

    @staticmethod
    def thrust_setting_n(raw: np.ndarray, n_engines: int) -> float:
        """Total thrust of the engines' power settings without the speed lapse, N (the autobrake's input)."""
        total = 0.0
        for lbf in raw[SETTINGS_AT:SETTINGS_AT + n_engines].tolist():   # (Python floats: cheaper per step than numpy's)
            total += lbf * units.LBF   # = units.lbf_to_n(lbf)
        return total

    def derive(self, raw: np.ndarray, t0: float) -> dict[str, np.ndarray]:
        """SI channels (see module docstring) from the stored raw rows (steps × width)."""
        c = raw.T
        rwy = self.aircraft.runway
        n, e = units.ft_to_m(c[N]), units.ft_to_m(c[E])
        out = {"time_s": c[TIME] - t0}
        out["along_cg_m"], out["cross_cg_m"] = rwy.along_cross(n, e)
        dcm = body_to_ned(c[PHI], c[THETA], c[PSI])
        for k, gear in enumerate(self.gears):
            gx, gy, gz, comp = c[self.gear_at + 4 * k: self.gear_at + 4 * k + 4]
            r = body_arm_ft(gx, gy, gz + units.IN_PER_FT * comp, c[CGX], c[CGY], c[CGZ])  # CG → contact patch
            d_n, d_e = (units.ft_to_m(row[0] * r[0] + row[1] * r[1] + row[2] * r[2]) for row in dcm[:2])
            out[f"along_{gear}_m"], out[f"cross_{gear}_m"] = rwy.along_cross(n + d_n, e + d_e)
        out["ground_speed_mps"] = units.ft_to_m(c[VG])
        out["heading_deg"] = np.degrees(c[PSI]) % 360.0
        out["lateral_accel_cg_mps2"] = c[NY] * units.G0
        out["aero_power_w"] = units.lbf_to_n(units.ft_to_m(c[FX] * c[U] + c[FY] * c[V] + c[FZ] * c[W]))
        out["u_body_mps"] = units.ft_to_m(c[U])
        out.update(self._thrusts(c[SETTINGS_AT + len(self.engine_names):self.gear_at]))
        return out

    def single_columns(self) -> dict[str, tuple[int, float]]:
        """The SI channels of :meth:`derive` that are one raw column times a positive factor, name →
        (column, factor): their peaks over every step follow from the column's (gear_plugin.extremes)."""
        out = {"ground_speed_mps": (VG, units.FT), "lateral_accel_cg_mps2": (NY, units.G0), "u_body_mps": (U, units.FT)}
        thrust_at = SETTINGS_AT + len(self.engine_names)
        out.update({f"thrust_{name}_n": (thrust_at + k, units.LBF) for k, name in enumerate(self.engine_names)})
        return out

    def _thrusts(self, lbf: np.ndarray) -> dict[str, np.ndarray]:
        """thrust_<name>_n per engine and the side sums thrust_left_n, thrust_right_n, N."""
        per = {name: units.lbf_to_n(col) for name, col in zip(self.engine_names, lbf)}
        out = {f"thrust_{name}_n": col for name, col in per.items()}
        for side in ("left", "right"):
            if f"thrust_{side}_n" not in out:
                weights = [{side: 1.0, "centre": 0.5}.get(s, 0.0) for s in self.engine_sides]
                out[f"thrust_{side}_n"] = sum((w * col for w, col in zip(weights, per.values())), np.zeros(lbf.shape[1]))
        return out


def record_every(t: np.ndarray, rate_hz: float) -> int:
    """The JSBSim steps between two recorded rows of a time series ``t`` (s) of a run at ``rate_hz``
    (simulation.record_rate_hz: rate_hz / this), from its first two rows."""
    return max(1, round((t[1] - t[0]) * rate_hz)) if len(t) > 1 else 1
