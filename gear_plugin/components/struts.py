"""Shock-absorber struts: stroke and stroke rate in, axial force out (compression positive).

Model ``oleo_pneumatic``: single-chamber oleo-pneumatic strut with a polytropic gas spring, a
quadratic orifice damper (separate compression and recoil orifices) and stiff end stops.
"""
from __future__ import annotations

from typing import Protocol

from gear_plugin.components.base import Component, ComponentError, register


class Strut(Protocol):
    """Strut interface (stroke s: 0 = fully extended, compression positive).

    force(stroke_m, stroke_rate_mps) -> float   axial strut force, N (compression positive)
    static_stroke(load_n) -> float              stroke at which the static force equals load_n, m
    force_table(n) -> list[(stroke_m, force_n)] n points of the static force over the stroke,
                                                usable as a JSBSim strut table (convert units)
    """

    def force(self, stroke_m: float, stroke_rate_mps: float) -> float: ...

    def static_stroke(self, load_n: float) -> float: ...

    def force_table(self, n: int) -> list[tuple[float, float]]: ...


@register("strut", "oleo_pneumatic")
class OleoPneumaticStrut(Component):
    """Oleo-pneumatic strut.

    Gas spring (polytropic, p0 absolute at full extension, net of atmosphere on the piston):
        F_gas(s) = A·(p0·(V0/(V0 − A·s))^n − p_atm)                      [N]
    Orifice damping (A_h hydraulic area, a_o orifice area, C_d discharge coefficient):
        F_d(ṡ) = ρ·A_h³/(2·C_d²·a_o²) · ṡ·|ṡ|,  a_o = compression orifice for ṡ > 0, recoil for ṡ < 0
    End stops (stiffness k_stop): + k_stop·(s − s_max) for s > s_max, + k_stop·s for s < 0
    (F_gas is evaluated at clip(s, 0, s_max)).
    Static inversion (closed form, s in [0, s_max]):
        s = (V0/A)·(1 − ((F/A + p_atm)/p0)^(−1/n))
    """

    PARAMETERS = {
        "piston_area": "m^2",
        "gas_volume": "m^3",
        "gas_pressure": "Pa",
        "polytropic_index": "1",
        "atmospheric_pressure": "Pa",
        "hydraulic_area": "m^2",
        "fluid_density": "kg/m^3",
        "discharge_coefficient": "1",
        "orifice_area": "m^2",
        "recoil_orifice_area": "m^2",
        "max_stroke": "m",
        "stop_stiffness": "N/m",
    }
    INPUTS = {"stroke_m": "m", "stroke_rate_mps": "m/s"}
    OUTPUTS = {"force_n": "N"}

    def __init__(self, parameters):
        super().__init__(parameters)
        p = self.p
        for name in ("piston_area", "gas_volume", "gas_pressure", "hydraulic_area", "fluid_density",
                     "orifice_area", "recoil_orifice_area", "max_stroke", "stop_stiffness"):
            self._require(name, p[name] > 0.0, "> 0")
        self._require("polytropic_index", 1.0 <= p["polytropic_index"] <= 1.67, "1 <= value <= 1.67")
        self._require("atmospheric_pressure", 0.0 <= p["atmospheric_pressure"] < p["gas_pressure"],
                      f"0 <= value < gas_pressure ({p['gas_pressure']})")
        self._require("discharge_coefficient", 0.0 < p["discharge_coefficient"] <= 1.0, "0 < value <= 1")
        self._require("max_stroke", p["piston_area"] * p["max_stroke"] < p["gas_volume"],
                      f"< gas_volume/piston_area = {p['gas_volume'] / p['piston_area']} (gas must not vanish)")
        base = p["fluid_density"] * p["hydraulic_area"] ** 3 / (2.0 * p["discharge_coefficient"] ** 2)
        self._c_compression = base / p["orifice_area"] ** 2
        self._c_recoil = base / p["recoil_orifice_area"] ** 2

    def _require(self, name: str, ok: bool, allowed: str) -> None:
        if not ok:
            raise ComponentError(
                f"strut model '{self.model}': parameter '{name}' = {self.p[name]!r}; allowed: {allowed}")

    def gas_force(self, stroke_m: float) -> float:
        """F_gas at clip(s, 0, s_max), N."""
        p = self.p
        s = min(max(stroke_m, 0.0), p["max_stroke"])
        ratio = p["gas_volume"] / (p["gas_volume"] - p["piston_area"] * s)
        return p["piston_area"] * (p["gas_pressure"] * ratio ** p["polytropic_index"] - p["atmospheric_pressure"])

    def damping_force(self, stroke_rate_mps: float) -> float:
        """F_d = c·ṡ·|ṡ| with the compression or recoil orifice coefficient, N."""
        c = self._c_compression if stroke_rate_mps > 0.0 else self._c_recoil
        return c * stroke_rate_mps * abs(stroke_rate_mps)

    def stop_force(self, stroke_m: float) -> float:
        p = self.p
        if stroke_m > p["max_stroke"]:
            return p["stop_stiffness"] * (stroke_m - p["max_stroke"])
        return p["stop_stiffness"] * min(stroke_m, 0.0)

    def force(self, stroke_m: float, stroke_rate_mps: float) -> float:
        return self.gas_force(stroke_m) + self.damping_force(stroke_rate_mps) + self.stop_force(stroke_m)

    def static_stroke(self, load_n: float) -> float:
        """Stroke of static equilibrium with load_n (N): closed-form gas-spring inversion.

        Below the extended preload F_gas(0) the strut stays topped out (0); above F_gas(s_max)
        the compression stop deflects: s_max + (F − F_gas(s_max))/k_stop.
        """
        p = self.p
        if load_n <= self.gas_force(0.0):
            return 0.0
        f_max = self.gas_force(p["max_stroke"])
        if load_n >= f_max:
            return p["max_stroke"] + (load_n - f_max) / p["stop_stiffness"]
        pressure_ratio = (load_n / p["piston_area"] + p["atmospheric_pressure"]) / p["gas_pressure"]
        return p["gas_volume"] / p["piston_area"] * (1.0 - pressure_ratio ** (-1.0 / p["polytropic_index"]))

    def force_table(self, n: int) -> list[tuple[float, float]]:
        """n ≥ 2 equally spaced (stroke m, static force N) points from 0 to max_stroke."""
        if not (isinstance(n, int) and n >= 2):
            raise ComponentError(f"strut force_table: n = {n!r}; allowed: integer >= 2")
        s_max = self.p["max_stroke"]
        return [(s_max * k / (n - 1), self.gas_force(s_max * k / (n - 1))) for k in range(n)]
