"""Gear mode ``detailed``: the co-simulation layer between JSBSim and the landing-gear components.

The only code that talks to both sides. Per JSBSim step, for every wheel of every replaced unit:

1. kinematics (JSBSim → SI): contact-point velocity v_c = v_b + ω_b × r_c (body axes, Earth-relative),
   rotated to the local NED frame with the Euler angles, then to the wheel frame of heading
   ψ_w = ψ + δ_steer:  vx = v_N cos ψ_w + v_E sin ψ_w,  vy = −v_N sin ψ_w + v_E cos ψ_w;
   normal load of the unit: its oleo-pneumatic strut + tyres, stroke stepped to JSBSim's penetration
   (gear.struts = detailed, gear_modes/struts.py), or JSBSim's own spring force −F_z,body (jsbsim, or
   no strut variant); per wheel fz = load / n_wheels;
2. the wheel station (antiskid → actuator → brake → implicit wheel + tyre update, sub-stepped)
   returns the tyre forces (fx, fy) on the aircraft, mean over the step;
3. forces (SI → JSBSim): per wheel the LOCAL (NED) force F_N = fx cos ψ_w − fy sin ψ_w,
   F_E = fx sin ψ_w + fy cos ψ_w, with a detailed strut also the vertical F_D = −fz, acting at the
   contact patch (gear z + compression, wheel centre offset laterally), and the tyre's self-aligning
   moment; JSBSim gets their resultant as one ``<external_reactions>`` force (at the structural origin)
   and one moment (about that origin: Σ arm × force + tyre moments), in body axes with the attitude
   the wheels were stepped at: the same force and moment about the CG as one force per wheel at its
   patch (fdm/contact.py), for six property writes a step. The force set after step k acts during step k+1 (co-simulation lag).

Steps 1-3 for all wheels are one compiled call (``WheelBank.program`` with the kernels of
fdm/contact.py); this class reads and writes the JSBSim properties around it.

JSBSim's friction, brakes and rolling resistance are switched off on the replaced units in the
generated aircraft copy. The divergence guard stops the run on NaN, wheel-speed runaway or a normal
load far beyond the aircraft weight, naming the wheel, the quantity and the time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lxml import etree

from gear_plugin import units
from gear_plugin.components.actuators.sizing import actuator_mass
from gear_plugin.components.antiskid_efficiency import braking_efficiency
from gear_plugin.components.base import ComponentError, build, load_variant
from gear_plugin.components.gear_leg import ForeAftLeg
from gear_plugin.components.steering import ANGLE, TORQUE, SteeringModel
from gear_plugin.components.wheel import WheelBank, WheelStation
from gear_plugin.electrical import brake_supply, shares
from gear_plugin.errors import SimulationError as DivergenceError
from gear_plugin.extremes import series_abs_max, series_max, series_min, series_nanmax
from gear_plugin.far25_wet import ANTISKID_EFFICIENCY, tyre_surface
from gear_plugin.fmi import build_fmu_component, is_fmu_variant
from gear_plugin.fdm import contact
from gear_plugin.fdm.model import AircraftModel
from gear_plugin.fdm.native import NodeWriter
from gear_plugin.fdm.state import record_every
from gear_plugin.gear_modes.struts import GearStruts
from gear_plugin.gear_system import GearSystem, UnitSpec, lever_rule_loads, load_gear_system
from gear_plugin.scenario import Scenario, ScenarioError
from gear_plugin.unit_names import slug

RUNAWAY_MARGIN_RADPS = 20.0   # ω above 1.5·(largest |v_contact| so far)/R + this is a runaway (fdm/contact.py)
OVERLOAD_FACTOR = 5.0         # fz of one unit above this × aircraft weight is divergence
GEAR_FORCE, GEAR_MOMENT = "gp_gear_force", "gp_gear_moment"   # the resultant's <external_reactions> elements
RECORDED = ("omega", "slip", "mu", "fx", "fy", "brake_torque", "clamp_force", "current", "temperature",
            "actuator_power", "actuator_request", "winding_temperature")
RECORD_UNITS = dict(omega="radps", slip="", mu="", fx="n", fy="n", brake_torque="nm", clamp_force="n",
                    current="a", temperature="k", actuator_power="w", actuator_request="w", winding_temperature="k")
AVAILABLE = "brake_power_available_w"   # the channel of the bus's power for the brakes (with a supply limit)


@dataclass
class Wheel:
    """One wheel of a replaced unit: its station and its JSBSim handles."""

    name: str
    unit: UnitSpec
    index: int                 # JSBSim gear/unit[index]
    offset_in: float           # lateral offset of the wheel centre from the contact, in
    station: WheelStation


def _direction(elem: etree._Element) -> None:
    """A zero ``<direction>`` of an external force or moment (its components are set every step)."""
    direction = etree.SubElement(elem, "direction")
    for axis in "xyz":
        etree.SubElement(direction, axis).text = "0"


def unit_variant(sc: Scenario, unit: UnitSpec, kind: str) -> str | None:
    """Variant of ``kind`` for ``unit``: per-unit override > scenario-wide override > description."""
    over = sc.gear.units.get(unit.contact)
    value = getattr(over, kind, None) if over else None
    braked_kind = kind in ("actuator", "antiskid", "brake")
    if value is None and (kind == "tyre" or (braked_kind and unit.brake is not None)):
        value = getattr(sc.gear, kind)  # scenario-wide: every unit, brake chain only on braked units
    value = value if value is not None else getattr(unit, kind)
    if kind == "tyre" and not is_fmu_variant(value):
        value = f"{value}_{tyre_surface(sc.runway.surface)[0]}"
    return value


def _component(sc: Scenario, unit: UnitSpec, kind: str, name: str | None = None):
    variant = unit_variant(sc, unit, kind)
    if variant is None:
        return None
    over = sc.gear.units.get(unit.contact)
    overrides = {**unit.parameters_for(kind, variant), **((over.parameters.get(kind) or {}) if over else {})} or None
    factor = tyre_surface(sc.runway.surface)[1]
    if kind == "tyre" and factor != 1.0 and not is_fmu_variant(variant):  # FAR 25.109(d)(1): 0.70 × the dry tyre
        dry = {**load_variant(kind, variant).values(), **(overrides or {})}["mu_scale"]
        overrides = {**(overrides or {}), "mu_scale": factor * dry}
    if is_fmu_variant(variant):  # FMI hook: "fmu:<mapping.toml>" fills the slot with an FMU (gear_plugin/fmi)
        return build_fmu_component(kind, variant, overrides, instance_name=name and f"{name}_{kind}")
    return build(kind, variant, overrides)


class DetailedGear:
    """The ``detailed`` gear mode (see module docstring)."""

    name = "detailed"

    def __init__(self, scenario: Scenario):
        self.sc = scenario
        self.system: GearSystem | None = None
        self.wheels: list[Wheel] = []
        self._closeable: list = []   # components holding resources (FMU instances), freed by close()

    # -- generated aircraft copy ------------------------------------------------------------------
    def edits(self):
        return [self._edit_xml]

    def _edit_xml(self, root: etree._Element) -> None:
        """Switch off JSBSim friction on replaced units; add the gear's resultant force and moment."""
        self.system = load_gear_system(self.sc.gear.system, root)
        unknown = sorted(set(self.sc.gear.units) - {u.contact for u in self.system.units})
        if unknown:
            raise ScenarioError(f"scenario {self.sc.name}: gear.units names {unknown}, not units of the gear system; "
                                f"allowed: {[u.contact for u in self.system.units]}")
        contacts = {c.get("name"): c for c in root.findall("./ground_reactions/contact")}
        ext = root.find("external_reactions")
        if ext is None:
            ext = etree.SubElement(root, "external_reactions")
        for unit in self.system.units:
            contact = contacts[unit.contact]
            for tag in ("static_friction", "dynamic_friction", "rolling_friction"):
                elem = contact.find(tag)
                if elem is None:
                    elem = etree.SubElement(contact, tag)
                elem.text = "0.0"
        force = etree.SubElement(ext, "force", name=GEAR_FORCE, frame="BODY")   # at the structural origin
        loc = etree.SubElement(force, "location", unit="IN")
        for axis in "xyz":
            etree.SubElement(loc, axis).text = "0.0"
        _direction(force)
        _direction(etree.SubElement(ext, "moment", name=GEAR_MOMENT, frame="BODY"))
        self.struts = self._build_struts(root)
        self.struts.edit(root)

    def _build_struts(self, root: etree._Element) -> GearStruts:
        """The detailed struts (gear.struts = detailed: the units with a strut variant), by JSBSim unit index."""
        index = {c.get("name"): i for i, c in enumerate(root.findall("./ground_reactions/contact"))}
        names = {index[u.contact]: u.contact for u in self.system.units}
        wheels = {index[u.contact]: u.wheels for u in self.system.units}
        if self.sc.gear.struts != "detailed":
            return GearStruts({}, names, wheels)
        built = {index[u.contact]: self._part(u, "strut", slug(u.contact)) for u in self.system.units}
        return GearStruts({i: s for i, s in built.items() if s is not None}, names, wheels)

    # -- run time -----------------------------------------------------------------------------------
    def attach(self, aircraft: AircraftModel) -> None:
        self.ac = aircraft
        index = {c.name: c.index for c in aircraft.contacts}
        self.weight_n = units.lbf_to_n(aircraft.fdm["inertia/weight-lbs"])
        self._at_onset: dict[str, float] | None = None
        self._steering: list[tuple[object, int, int]] = []   # one steering system per unit: its wheels first:end
        speed = 0.0 if aircraft.ground_start == "airborne" else self.sc.initial.ground_speed_mps   # airborne: still
        for unit in self.system.units:
            first = len(self.wheels)
            for k, offset in enumerate(unit.wheel_offsets_m()):
                name = f"{slug(unit.contact)}_{k}"
                station = WheelStation(*(self._part(unit, kind, name)
                                         for kind in ("tyre", "wheel", "brake", "actuator", "antiskid")))
                station.reset(speed / station.wheel.radius)  # rolling at the initial speed, still at an airborne start
                self.wheels.append(Wheel(name, unit, index[unit.contact], offset / units.INCH, station))
            steering = self._part(unit, "steering", slug(unit.contact))
            if steering is not None:
                self._steering.append((steering, first, len(self.wheels)))
        self.bank = WheelBank([w.station for w in self.wheels])
        self._bind(aircraft.props)
        self._bind_supply(aircraft)

    def _bind_supply(self, aircraft: AircraftModel) -> None:
        """The electrical supply's limit (scenario section ``electrical``; gear_plugin/electrical.py) over
        the electric actuators (those with a ``power_cap_w``): where their requests sit in a step's
        records, and their caps."""
        self.supply = brake_supply(self.sc.electrical, aircraft.engines, f"scenario {self.sc.name}")
        self._t0 = aircraft.time_s()
        self._capped = [(k, w.station.actuator) for k, w in enumerate(self.wheels)   # the electric actuators
                        if hasattr(w.station.actuator, "power_cap_w")]
        n = len(self.wheels)
        self._request_at = np.array([RECORDED.index("actuator_request") * n + k for k, _ in self._capped], dtype=np.int64)
        self._caps = np.full(len(self._capped), math.inf)

    def _share_power(self, record: np.ndarray) -> None:
        """Cap each electric actuator to its share of the power available now (from the next step on:
        the requests are this step's); record the available power."""
        available = self.supply.available_w(self.ac.time_s() - self._t0)
        record[-1] = available
        shares(available, record[self._request_at], self._caps)
        for (_, act), cap in zip(self._capped, self._caps.tolist()):
            act.power_cap_w = cap

    def _part(self, unit: UnitSpec, kind: str, name: str):
        """Build one component of wheel (or unit) ``name``; remember those with a close() (FMU instances)."""
        comp = _component(self.sc, unit, kind, name)
        if hasattr(comp, "close"):
            self._closeable.append(comp)
        return comp

    def _bind(self, p) -> None:
        """Node handles, the contact arrays (fdm/contact.py layout) and the bank program; the constant
        force locations (x, y) are set here."""
        gr = self.ac.fdm.get_ground_reactions()
        units_ = sorted({w.index for w in self.wheels})
        self._state_paths = (*contact.BODY_PROPERTIES, *(f"gear/unit[{i}]/compression-ft" for i in units_))
        self._units, self._slugs = units_, {w.index: slug(w.unit.contact) for w in self.wheels}
        jsbsim_struts = [(j, i) for j, i in enumerate(units_) if i not in self.struts.by_index]
        self._strut_units = [gr.get_gear_unit(i) for _, i in jsbsim_struts]   # JSBSim's strut force read each step
        self._strut_at = np.array([contact.STRUT + len(units_) + j for j, _ in jsbsim_struts], dtype=np.int64)
        self._ctx = contact.new_context(len(units_), len(self._steering))
        self._ctx[contact.MAX_FZ], self._ctx[contact.MARGIN] = OVERLOAD_FACTOR * self.weight_n, RUNAWAY_MARGIN_RADPS
        g = self.sc.gear   # the antiskid reference (contact.reference_update), starting at the initial ground speed
        self._ctx[[contact.REF_MODE, contact.REF_DECEL, contact.V_REF]] = (
            contact.REFERENCE_MODES.index(g.antiskid_reference), g.antiskid_reference_decel_mps2,
            self.sc.initial.ground_speed_mps)
        self._ctx[contact.TYRE_MOMENT] = float(self.sc.gear.tyre_moment)
        self._tab = tab = np.zeros((len(self.wheels), contact.COLUMNS))
        for k, w in enumerate(self.wheels):
            gx, gy, gz = (p.get(f"gear/unit[{w.index}]/{a}-position") for a in "xyz")
            tab[k, :contact.DELTA] = (gx, gy + w.offset_in, gz, 1.0 / w.unit.wheels,
                                      0.0 if w.unit.brake_command == "left" else 1.0, self._current_at_full(w.station),
                                      units_.index(w.index), w.station.wheel.radius)
            tab[k, contact.YAXIS] = w.offset_in * units.INCH
        # the resultant (ctx[contact.GEAR_FORCE]): direction vectors scaled by unit magnitudes
        p.set(f"external_reactions/{GEAR_FORCE}/magnitude", 1.0)
        p.set(f"external_reactions/{GEAR_MOMENT}/magnitude-lbsft", 1.0)
        self._resultant = self._ctx[contact.GEAR_FORCE]   # (a view made once: slicing per step costs 0.1 µs)
        forces = NodeWriter(p, [f"external_reactions/{GEAR_FORCE}/{a}" for a in "xyz"] +
                            [f"external_reactions/{GEAR_MOMENT}/{a}" for a in "lmn"])
        self._write_forces, self._forces_plan = forces.write, forces.plan
        self.struts.bind(self._ctx, units_, p)
        self._bind_legs(units_)
        self._substeps = self.sc.gear.substeps
        self._bind_steering()
        self.ac.fdm["fcs/steer-cmd-norm"] = 0.0

    def _bind_legs(self, units_: list[int]) -> None:
        """The leg blocks (fdm/contact.py layout) of the units with a leg variant when gear.legs =
        compliant: flag, kernel vector, the leg's state bound to the block (undeflected at the start);
        the static load of every unit (two-group lever rule about the CG) for its load factor."""
        m, self.legs = len(units_), {}
        by_index = {w.index: w.unit for w in self.wheels}
        for i, unit in by_index.items():
            leg = self._part(unit, "leg", slug(unit.contact)) if self.sc.gear.legs == "compliant" else None
            if leg is None:
                continue
            if not isinstance(leg, ForeAftLeg):
                raise ScenarioError(f"scenario {self.sc.name}: leg of {unit.contact} is {type(leg).__name__}; "
                                    "allowed: a built-in leg model (spring_mass_damper)")
            b = contact.leg_block(m, units_.index(i))
            self._ctx[b] = 1.0
            self._ctx[b + 1:b + 1 + contact.LEG_PARAMS] = leg._pv
            leg.reset()
            leg.bind_state(self._ctx[b + 1 + contact.LEG_PARAMS:b + contact.LEG_BLOCK])
            self.legs[i] = leg
        x = {i: self.ac.props.get(f"gear/unit[{i}]/x-position") for i in units_}   # structural, in: aft +
        cg_x = self.ac.props.get("inertia/cg-x-in")
        fore = [i for i in units_ if x[i] < cg_x]          # the units ahead of the CG and those behind it
        aft = [i for i in units_ if i not in fore]         # (W/n each when the CG is not between them)
        self._static_n = lever_rule_loads(x, *((fore, aft) if fore else (aft, [])), cg_x, self.weight_n)

    def _bind_steering(self) -> None:
        """The steering rows (fdm/contact.py layout): each unit's kernel vector, its state (the
        component's state array becomes a view of the row) and the scenario's fixed command."""
        c = self.sc.controls
        self._steer = contact.steering_rows(self._ctx)
        self._ctx[contact.N_SUB] = self.sc.gear.substeps
        for j, (steering, first, end) in enumerate(self._steering):
            if not isinstance(steering, SteeringModel):
                raise ScenarioError(f"scenario {self.sc.name}: steering of {self.wheels[first].unit.contact} is "
                                    f"{type(steering).__name__}; allowed: a built-in steering model")
            row = self._steer[j]
            row[:contact.STEER_STATE] = steering._pv
            steering.bind_state(row[contact.STEER_STATE:contact.STEER_FIRST])
            row[contact.STEER_FIRST:] = (first, end, 1.0 if c.nose_wheel_steering == "on" else 0.0,
                                         math.radians(c.nose_steering_deg), c.tiller, c.pedals)
        # the steering channels (angle, torque of each unit) and then the strut channels, from ctx
        rows = np.arange(len(self._steering)) * contact.STEER_COLUMNS + (self._ctx.shape[0] - self._steer.size)
        angle_torque = (rows[:, None] + contact.STEER_STATE + np.array([ANGLE, TORQUE])).ravel()
        struts, legs = self.struts.records, contact.leg_records(len(self._units))
        self._ctx_records = np.concatenate([angle_torque, np.arange(struts.start, struts.stop),
                                            np.arange(legs, legs + contact.N_LEG_RECORDS * len(self._units))]
                                           ).astype(np.int64)

    def set_steering_orders(self, tiller: float, pedals: float) -> None:
        """The pilot's tiller and pedal orders (fractions of full, + right) for every steered unit,
        from the next step on (in place of controls.tiller / controls.pedals)."""
        for row in self._steer:   # scalar stores: cheaper than two column slices for one or two units
            row[contact.STEER_TILLER] = tiller
            row[contact.STEER_PEDALS] = pedals

    @property
    def steering_systems(self) -> list[tuple[object, list[Wheel]]]:
        """Each steered unit's steering component with the wheels it steers."""
        return [(steering, self.wheels[first:end]) for steering, first, end in self._steering]

    def state_properties(self) -> tuple[str, ...]:
        """The JSBSim properties ``apply`` needs each step (the run reads them with its own)."""
        return self._state_paths

    def bind_state(self, columns: tuple[int, ...]) -> None:
        """The columns of the run's raw row holding :meth:`state_properties`: the compiled per-step
        update of all wheels copies them into ctx itself, and writes the steering, strut and leg records
        after the wheels' (bench/rto_speed.py times ``wheel_program`` on its own)."""
        gather = [(col, contact.BODY + q) for q, col in enumerate(columns)]
        self.wheel_program = self.bank.program(contact.wheel_inputs, contact.wheel_forces, RECORDED,
                                               gather, self._ctx_records)

    def apply(self, demand: tuple[float, float], dt: float, raw: np.ndarray, record: np.ndarray) -> None:
        """Step every wheel over dt with the current aircraft state (``raw``: the run's raw row, the
        values of :meth:`state_properties` at the columns given to :meth:`bind_state`), write this
        step's channels (as :meth:`channel_names`) into ``record``, set the forces for the next JSBSim step."""
        ctx, tab = self._ctx, self._tab
        ctx[contact.DEMAND_L], ctx[contact.DEMAND_R] = demand
        ctx[contact.DT] = dt
        if self._strut_units:
            ctx[self._strut_at] = [u.get_body_z_force() for u in self._strut_units]
        if self._at_onset is None and (demand[0] > 0.0 or demand[1] > 0.0):
            self._at_onset = self._energies()
        bad = self.wheel_program(ctx, tab, dt, self._substeps, record, raw)
        if bad >= 0:
            inp = self.bank.inputs
            self._guard(self.wheels[bad], float(inp[bad, 0]), float(tab[bad, contact.V_PEAK]), self.ac.time_s())
        if self.supply is not None:
            self._share_power(record)
        self._write_forces(self._forces_plan, self._resultant)   # the resultant: six writes, one compiled call

    def _current_at_full(self, station: WheelStation) -> float:
        if station.actuator is None:
            return 0.0
        i = self.sc.gear.brake_current_a
        return station.actuator.max_current_a if i is None else i

    def _guard(self, wheel: Wheel, fz: float, v_peak: float, t: float) -> None:
        st = wheel.station
        for quantity, value in (("wheel speed", st.omega), ("fx", st.fx), ("fy", st.fy), ("normal load", fz)):
            if not math.isfinite(value):
                raise DivergenceError(f"wheel {wheel.name}: {quantity} is {value} at t = {t:.3f} s")
        limit = 1.5 * v_peak / st.wheel.radius + RUNAWAY_MARGIN_RADPS
        if abs(st.omega) > limit:
            raise DivergenceError(f"wheel {wheel.name}: wheel speed runaway, {st.omega:.1f} rad/s "
                                  f"> {limit:.1f} rad/s at t = {t:.3f} s")
        if fz > OVERLOAD_FACTOR * self.weight_n:
            raise DivergenceError(f"wheel {wheel.name}: normal load {fz:.0f} N > {OVERLOAD_FACTOR} × aircraft "
                                  f"weight at t = {t:.3f} s")

    # -- records ------------------------------------------------------------------------------------
    def channel_names(self) -> list[str]:
        """Per-step channels, wheel-minor: ``<wheel>_<quantity>_<unit>`` for RECORDED; then per steered
        unit ``<unit>_steering_angle_rad`` and ``<unit>_steering_torque_nm`` (actuator torque); the
        strut channels (gear_modes/struts.py); per unit ``<unit>_drag_load_n`` (the fore-aft load the
        gear passes to the airframe, aft +: −F̄_leg, or −Σfx for a rigid leg), ``<unit>_side_load_n``
        (Σ fy, to the right +) and ``<unit>_leg_deflection_m`` (axle fore-aft, forward +; 0 rigid); with an
        electrical supply limit last ``brake_power_available_w``."""
        wheels = [f"{w.name}_{q}" + (f"_{RECORD_UNITS[q]}" if RECORD_UNITS[q] else "")
                  for q in RECORDED for w in self.wheels]
        steered = [f"{slug(self.wheels[first].unit.contact)}_steering_{q}"
                   for _, first, _ in self._steering for q in ("angle_rad", "torque_nm")]
        legs = [f"{self._slugs[i]}_{q}" for q in contact.LEG_RECORDS for i in self._units]
        supply = [AVAILABLE] if self.supply is not None else []
        return wheels + steered + self.struts.channel_names(self._units, self._slugs) + legs + supply

    def derived_series(self, series: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Per wheel ``<wheel>_bus_current_a`` = its actuator's power / its bus voltage (A; NaN without a
        motor drive); ``brake_power_w`` and ``brake_power_requested_w``, the sums over all brakes (W)."""
        braked = [w for w in self.wheels if w.station.brake is not None]
        out = {f"{w.name}_bus_current_a": series[f"{w.name}_actuator_power_w"] / self._bus_voltage(w) for w in self.wheels}
        for channel, q in (("brake_power_w", "actuator_power_w"), ("brake_power_requested_w", "actuator_request_w")):
            out[channel] = np.sum([series[f"{w.name}_{q}"] for w in braked], axis=0) if braked else \
                np.zeros_like(series["time_s"])
        return out

    @staticmethod
    def _bus_voltage(w: Wheel) -> float:
        """The DC bus voltage of the wheel's actuator drive, V (NaN: no motor drive)."""
        return getattr(w.station.actuator, "p", {}).get("bus_voltage", math.nan)

    def summary(self, series: dict[str, np.ndarray]) -> dict:
        """Components, brake energies and peak temperatures (from the recorded ``series``), energies,
        the actuators' supply (:meth:`_actuators`), the brake system's mass (:meth:`_brake_mass`)."""
        braked = [w for w in self.wheels if w.station.brake is not None]
        peaks: dict = {}   # μ_peak of the efficiency figures, shared by twin wheels
        summary = {
            "gear_system": self.sc.gear.system,
            "gear_system_parameters": self.system.parameter_entries(),   # the description's own (auto: derived) values
            "wheels": {w.name: {
                "tyre": unit_variant(self.sc, w.unit, "tyre"), "brake": unit_variant(self.sc, w.unit, "brake"),
                "actuator": unit_variant(self.sc, w.unit, "actuator"), "antiskid": unit_variant(self.sc, w.unit, "antiskid"),
            } for w in self.wheels},
            "brake_energy_j": {w.name: w.station.brake.energy_j for w in braked},
            "brake_rated_energy_j": {w.name: w.station.brake.p["rated_energy"] for w in braked},
            "peak_brake_temperature_k": {w.name: series_max(series, f"{w.name}_temperature_k") for w in braked},
            "brake_thermal": {w.name: w.station.brake.after_stop() for w in braked if hasattr(w.station.brake, "after_stop")},
            "antiskid_reference": self.sc.gear.antiskid_reference,
            "antiskid_efficiency": {w.name: self._efficiency(w, series, peaks) for w in braked},
            "energy_j": self._energies(),
            "energy_after_onset_j": self._since_onset(),
            "gear_peak_loads_n": self._peak_loads(series),
            **self._actuators(braked, series),
        }
        summary.update(self._brake_mass(braked, summary["actuator_mass_kg"]))
        return summary

    @staticmethod
    def _brake_mass(braked: list[Wheel], actuator_mass: float | None) -> dict:
        """The brake system's design mass: the heat sinks (new: each brake's ``heat_sink_mass``, kg) and
        m_brakes = Σ heat sinks + Σ actuators (None where a model declares no mass, e.g. an FMU)."""
        heat = [w.station.brake.p.get("heat_sink_mass") if hasattr(w.station.brake, "p") else None for w in braked]
        sinks = float(sum(heat)) if braked and None not in heat else None
        total = sinks + actuator_mass if sinks is not None and actuator_mass is not None else None
        return {"heat_sink_mass_kg": sinks, "brake_system_mass_kg": total}

    def _actuators(self, braked: list[Wheel], series: dict[str, np.ndarray]) -> dict:
        """Per brake (``brake_actuators``): energy drawn from its supply (and at the supply's source), peak
        power, what the supply's limit shed, RMS bus current, peak winding temperature, the energy sinks and
        the balance residual (drawn − losses − stored)/drawn; per run: energy of all brakes, peak total
        power (all brakes; electric ones: the bus), peak winding temperature, energy shed, time limited, the
        actuators' mass (components/actuators/sizing.py)."""
        per = {w.name: actuator_record(w.station.actuator, series, w.name) for w in braked}
        total = series["brake_power_w"]
        electric = [self.wheels[k].name for k, _ in self._capped]   # the actuators on the electrical bus
        bus = np.sum([series[f"{n}_actuator_power_w"] for n in electric], axis=0) if electric else np.zeros(1)
        windings = [r["peak_winding_temperature_k"] for r in per.values() if r["peak_winding_temperature_k"] is not None]
        limited = None
        if self.supply is not None:
            short = series["brake_power_requested_w"] > series[AVAILABLE] * (1.0 + 1e-9)
            rate = self.sc.simulation.rate_hz   # rows of the record per second: rate / every
            limited = float(np.sum(short) * record_every(series["time_s"], rate) / rate)
        masses = [r["mass_kg"] for r in per.values()]
        return {
            "brake_actuators": per,
            "actuator_mass_kg": float(sum(masses)) if None not in masses else None,
            "brake_actuation_energy_j": float(sum(r["energy_j"] for r in per.values())),
            "peak_brake_power_w": float(np.max(total)) if total.size else 0.0,
            "peak_bus_power_w": float(np.max(bus)),
            "peak_winding_temperature_k": max(windings) if windings else None,
            "brake_power_shed_j": float(sum(r["energy_shed_j"] for r in per.values())),
            "brake_power_limited_s": limited,
        }

    def _efficiency(self, w: Wheel, series: dict[str, np.ndarray], peaks: dict) -> dict:
        """Antiskid efficiency of braked wheel ``w`` (components/antiskid_efficiency.py) over its braking
        phase (brake demand of its side > 0, ground speed above its antiskid's cut-out, tyre loaded),
        regulated where its current is below the demanded current; and the FAR 25.109(c)(2) credit of its
        antiskid class (None for a class the rule does not rate, e.g. none or an FMU)."""
        st = w.station
        demand = series["brake_demand" if w.unit.brake_command == "left" else "brake_demand_right"]
        mu, fx, speed = series[f"{w.name}_mu"], series[f"{w.name}_fx_n"], series["ground_speed_mps"]
        cutout = getattr(st.antiskid, "p", {}).get("cutout_speed", 0.0)
        on = (demand > 0.0) & (speed > cutout) & (mu != 0.0)
        regulated = series[f"{w.name}_current_a"][on] < (1.0 - 1e-9) * demand[on] * self._current_at_full(st)
        credit = ANTISKID_EFFICIENCY.get(unit_variant(self.sc, w.unit, "antiskid"))   # what FAR 25.109(c)(2) credits its class
        return {**braking_efficiency(st.tyre, st.wheel.radius, -mu[on], fx[on] / mu[on], speed[on], regulated, peaks),
                "far_25_109_c2_credit": credit}

    def _energies(self) -> dict[str, float]:
        """Energy accumulators summed over all wheels, J, and the wheels' spin energy ½ΣIω²."""
        st = [w.station for w in self.wheels]
        return {
            "brake_heat_j": sum(s.brake_heat_j for s in st),
            "tyre_slip_work_j": sum(s.slip_work_j for s in st),
            "rolling_work_j": sum(s.rolling_work_j for s in st),
            "wheel_kinetic_j": sum(s.kinetic_energy_j for s in st),
            "tyre_moment_work_j": float(np.sum(self._tab[:, contact.MZ_WORK])) if self.sc.gear.tyre_moment else 0.0,
            "steering_damper_heat_j": sum(s.damper_heat_j for s, _, _ in self._steering),
            "steering_actuator_work_j": sum(s.actuator_work_j for s, _, _ in self._steering),
            **self.struts.energies(self.weight_n, units.ft_to_m(self.ac.props.get("position/h-agl-ft"))),
            "leg_damper_heat_j": sum(g.damper_heat_j for g in self.legs.values()),
            "leg_stored_j": sum(g.stored_energy_j() for g in self.legs.values()),
        }

    def _peak_loads(self, series: dict[str, np.ndarray]) -> dict[str, dict[str, float]]:
        """Per unit, N: the largest spin-up / braking drag load (aft), spring-back load (forward),
        side load (either way) and vertical load of the run, and the vertical load factor = peak
        vertical / the unit's static share of the weight (units ahead of / behind the CG, gear_system.lever_rule_loads)."""
        out = {}
        for i in self._units:
            u = self._slugs[i]
            drag, vertical = f"{u}_drag_load_n", series_max(series, f"{u}_gear_load_n")
            out[u] = {"drag": max(series_max(series, drag), 0.0), "spring_back": max(-series_min(series, drag), 0.0),
                      "side": series_abs_max(series, f"{u}_side_load_n"), "vertical": vertical,
                      "static": self._static_n[i], "vertical_load_factor": vertical / self._static_n[i]}
        return out

    def _since_onset(self) -> dict[str, float] | None:
        """Energies from brake onset to the end of the run (J), and the wheels' spin energy at onset."""
        if self._at_onset is None:
            return None
        now = self._energies()
        out = {k: now[k] - self._at_onset[k] for k in ("brake_heat_j", "tyre_slip_work_j", "rolling_work_j",
                                                         "tyre_moment_work_j", "steering_damper_heat_j",
                                                         "steering_actuator_work_j", "strut_damping_j",
                                                         "strut_friction_j", "strut_stored_j")}
        out["potential_drop_j"] = self._at_onset["potential_j"] - now["potential_j"]
        out["wheel_kinetic_at_onset_j"] = self._at_onset["wheel_kinetic_j"] - now["wheel_kinetic_j"]
        return out

    def close(self) -> None:
        """Free the FMU instances (also after a failed run or a failed attach); idempotent."""
        while self._closeable:
            self._closeable.pop().close()


def actuator_record(act, series: dict[str, np.ndarray], wheel: str) -> dict:
    """The summary entry of one brake's actuator (see DetailedGear._actuators); None where the
    actuator does not tell (an FMU or a plug-in without ``supply``)."""
    supply = getattr(act, "supply", None)
    drawn, requested = supply()[:2] if supply is not None else (0.0, 0.0)
    record = {"energy_j": float(drawn), "energy_shed_j": float(requested - drawn),
              "peak_power_w": series_max(series, f"{wheel}_actuator_power_w"),
              "peak_request_w": series_max(series, f"{wheel}_actuator_request_w"),
              "peak_winding_temperature_k": series_nanmax(series, f"{wheel}_winding_temperature_k"),
              "rms_bus_current_a": None, "source_energy_j": None, "losses_j": None, "stored_j": None,
              "balance_residual": None, "mass_kg": None, "mass_breakdown_kg": None}
    voltage = getattr(act, "p", {}).get("bus_voltage")
    if voltage is not None:
        record["rms_bus_current_a"] = float(np.sqrt(np.mean((series[f"{wheel}_actuator_power_w"] / voltage) ** 2)))
    try:                                     # the built-in models' mass (an FMU or a plug-in: None)
        record["mass_kg"], record["mass_breakdown_kg"], _ = actuator_mass(act)
    except ComponentError:
        pass
    if hasattr(act, "losses_j"):
        losses, stored = act.losses_j(), act.stored_energy_j()
        record.update(source_energy_j=act.source_energy_j(), losses_j=losses, stored_j=stored,
                      balance_residual=(drawn - sum(losses.values()) - stored) / drawn if drawn > 0.0 else 0.0)
    return record
