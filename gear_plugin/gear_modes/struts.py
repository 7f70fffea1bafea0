"""The struts of the ``detailed`` gear mode: oleo-pneumatic struts with their tyres in the loop.

With ``gear.struts = "detailed"`` every replaced unit whose description names a ``strut`` variant
carries the vertical load itself (components/struts.py); the other units, and all units with
``gear.struts = "jsbsim"``, keep JSBSim's linear spring and damper of the aircraft XML.

Sequence:
1. aircraft copy (:meth:`GearStruts.edit`): the unit's spring and damper are replaced by
   ``<strut_force>`` = −gate × (the strut's static load table of the penetration) (aircraft_copy.
   gate_strut), the gate property being 1: JSBSim's ground trim then finds the static equilibrium of
   our strut + tyre curve;
2. after the trim (:meth:`GearStruts.bind`): gate = 0 — JSBSim's strut force of the unit is zero
   from then on (its ``compression-ft`` stays the geometric penetration δ of the undeflected tyre,
   along the strut axis: FGLGear computes it before and independently of the strut force) — and each
   strut starts at its static state at the trimmed δ;
3. per JSBSim step, inside the compiled wheel program (fdm/contact.py :func:`strut_loads`): the stroke
   advances over dt to the new δ (backward Euler, massless unsprung parts), the tyre load
   F = F_t(δ − s) is the unit's normal load, shared by its wheels, and each wheel's external force
   gets the vertical component −F/n_wheels (LOCAL frame, up) at its contact patch.

Records per replaced unit (SI): ``<unit>_gear_load_n`` (the normal load, also for JSBSim struts),
``<unit>_compression_m`` (δ), ``<unit>_strut_stroke_m`` and ``<unit>_tyre_deflection_m`` (NaN for a
JSBSim strut). Energies (J): damping and friction work of the struts (friction: seals and bearings,
the bearings' share also on its own), their stored spring + tyre energy, and the aircraft's potential
energy m·g·h_cg (for the run's energy balance). The bearings carry the unit's drag and side load of
the previous step (fdm/contact.py :func:`strut_loads`); ``bearing_friction = 0`` turns them off.
"""
from __future__ import annotations

import math

import numpy as np
from lxml import etree

from gear_plugin import units
from gear_plugin.components.struts import TABLES_KEPT, OleoPneumaticStrut
from gear_plugin.fdm import contact
from gear_plugin.fdm.aircraft_copy import gate_strut, table_data
from gear_plugin.memo import remembered
from gear_plugin.scenario import ScenarioError

GATE = "gp/struts/trim"     # 1: JSBSim's strut_force = our static curve (ground trim); 0: the run
TABLE_POINTS = 401          # static-curve table of the trim, points


_GATE_TABLES: dict[tuple, str] = {}   # strut model and parameters → its trim table's text (≈ 16 kB; 0.6 ms to make)


def _gate_table(strut) -> str:
    """The trim table of ``strut`` (aircraft_copy.table_data): its static curve, TABLE_POINTS loads from 0 to
    1.2 × its gas force at full stroke, in ft and lbf (formatted once per strut parameters)."""
    def make() -> str:
        top = 1.2 * strut.gas_force(strut.p["max_stroke"])
        return table_data([(units.m_to_ft(d), f / units.LBF) for d, f in strut.static_table(TABLE_POINTS, top)])
    return remembered(_GATE_TABLES, (type(strut), tuple(sorted(strut.p.items()))), make, TABLES_KEPT)


class GearStruts:
    """The detailed struts of one run: ``by_index`` maps JSBSim unit index -> strut component (its
    ``tyres`` must be the unit's ``wheels``); ``names``, ``wheels``: contact name and wheel count by index."""

    def __init__(self, by_index: dict[int, OleoPneumaticStrut], names: dict[int, str], wheels: dict[int, int]):
        for i, strut in by_index.items():
            if not isinstance(strut, OleoPneumaticStrut):
                raise ScenarioError(f"strut of unit {names[i]} is {type(strut).__name__}; allowed: a built-in "
                                    "strut model (oleo_pneumatic)")
            if strut.p["tyres"] != wheels[i]:
                raise ScenarioError(f"strut of unit {names[i]}: parameter 'tyres' = {strut.p['tyres']:g}; allowed: "
                                    f"the unit's wheels, {wheels[i]}")
        self.by_index, self.names = by_index, names

    def edit(self, root: etree._Element) -> None:
        """Gate the springs of the strut units onto their static curves (sequence step 1)."""
        for i, strut in self.by_index.items():
            gate_strut(root, i, _gate_table(strut), GATE)

    def bind(self, ctx: np.ndarray, indices: list[int], props) -> None:
        """Fill the strut segment of ``ctx`` (fdm/contact.py :func:`new_context`) for the units ``indices`` (ctx
        order), start each strut at its static state at the trimmed penetration, open the gate."""
        m = len(indices)
        rec = contact.STRUT + 2 * m
        ctx[rec + 2 * m:rec + 4 * m] = math.nan          # stroke and tyre deflection of JSBSim struts
        for j, i in enumerate(indices):
            ctx[rec + m + j] = units.ft_to_m(props.get(f"gear/unit[{i}]/compression-ft"))   # δ_{k−1} of the first step
            strut = self.by_index.get(i)
            if strut is None:
                continue
            b = contact.strut_block(m, j)
            strut.reset(ctx[rec + m + j])
            ctx[b] = 1.0
            ctx[b + 1:b + 1 + contact.STRUT_PARAMS] = strut._pv
            strut.bind_state(ctx[b + 1 + contact.STRUT_PARAMS:b + contact.STRUT_BLOCK])   # the strut's state is the block
        if self.by_index:
            props.set(GATE, 0.0)
        self._records = slice(rec, rec + len(contact.STRUT_RECORDS) * m)

    @property
    def records(self) -> slice:
        """The slice of ctx holding this step's strut records (channel order)."""
        return self._records

    def channel_names(self, indices: list[int], slugs: dict[int, str]) -> list[str]:
        return [f"{slugs[i]}_{q}" for q in contact.STRUT_RECORDS for i in indices]

    def energies(self, weight_n: float, cg_height_m: float) -> dict[str, float]:
        """Strut damping and friction work (seals + bearings; the bearings' part also alone), stored
        spring + tyre energy (J), and m·g·h_cg (J)."""
        st = list(self.by_index.values())
        return {
            "strut_damping_j": sum(s.damping_work_j for s in st),
            "strut_friction_j": sum(s.friction_work_j + s.bearing_work_j for s in st),
            "strut_bearing_friction_j": sum(s.bearing_work_j for s in st),
            "strut_stored_j": sum(s.stored_energy_j() for s in st),
            "potential_j": weight_n * cg_height_m,
        }
