"""Carbon brake: torque law, lumped heat sink, fuse plug, against numbers computed here."""
from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gear_plugin.components import ComponentError, build, load_variant

G0 = 9.80665
MASS_KG = 73_500.0          # paper: MTOW
ROLLING_RADIUS_M = 0.56     # brief: 46x17R20 effective rolling radius


def values(variant: str = "carbon") -> dict[str, float]:
    return load_variant("brake", variant).values()


def test_torque_is_mu_faces_radius_force():
    v = values()
    brake = build("brake", "carbon")
    for force in (0.0, 1e3, 5e4, 7e4):
        expected = v["effectiveness"] * v["pad_friction"] * v["friction_faces"] * v["effective_radius"] * force
        assert brake.torque_capacity(force) == pytest.approx(expected, rel=1e-12)
    assert brake.torque_capacity(-1e3) == 0.0


def test_worn_brake_gives_95_percent_of_new_torque():
    new, worn = build("brake", "carbon"), build("brake", "carbon_worn")
    for force in (1e3, 3.3e4, 7e4):
        assert worn.torque_capacity(force) == pytest.approx(0.95 * new.torque_capacity(force), rel=1e-12)
    assert build("brake", "carbon", {"effectiveness": 0.9}).torque_capacity(1e4) == pytest.approx(
        0.9 * new.torque_capacity(1e4))


def test_design_torque_and_rto_deceleration_at_full_actuator_force():
    """~25-35 kN·m per wheel at the actuators' max force; 4 brakes give ~0.3-0.5 g on 73.5 t."""
    brake = build("brake", "carbon")
    for actuator in ("ema", "eha", "hydraulic"):
        act = build("actuator", actuator)
        torque = brake.torque_capacity(act.steady_force(act.max_current_a))
        assert 25e3 <= torque <= 35e3
        decel_g = 4 * torque / ROLLING_RADIUS_M / MASS_KG / G0
        assert 0.3 <= decel_g <= 0.5


def test_temperature_rise_is_energy_over_heat_capacity_without_cooling():
    v = values()
    brake = build("brake", "carbon", {"cooling_conductance": 0.0})
    power, dt, steps = 2.0e6, 0.01, 500          # 10 MJ
    for _ in range(steps):
        brake.absorb(power, dt)
    energy = power * dt * steps
    assert brake.energy_j == pytest.approx(energy, rel=1e-12)
    assert brake.temperature_k - v["initial_temperature"] == pytest.approx(
        energy / (v["heat_sink_mass"] * v["specific_heat"]), rel=1e-9)


def test_exponential_cooling_time_constant():
    v = values()
    hot = 700.0
    tau = v["heat_sink_mass"] * v["specific_heat"] / v["cooling_conductance"]
    brake = build("brake", "carbon", {"initial_temperature": hot})
    brake.absorb(0.0, tau)                         # one exact step
    expected = v["ambient_temperature"] + (hot - v["ambient_temperature"]) / math.e
    assert brake.temperature_k == pytest.approx(expected, rel=1e-12)
    fine = build("brake", "carbon", {"initial_temperature": hot})
    for _ in range(1000):
        fine.absorb(0.0, tau / 1000)
    assert fine.temperature_k == pytest.approx(expected, rel=1e-9)
    assert 1800.0 < tau < 3 * 3600.0               # of the order of an hour


def test_constant_power_tends_to_convective_equilibrium():
    v = values()
    brake = build("brake", "carbon")
    brake.absorb(5e3, 1e6)
    assert brake.temperature_k == pytest.approx(v["ambient_temperature"] + 5e3 / v["cooling_conductance"])


def test_fuse_plug_flips_at_183_celsius_and_latches():
    brake = build("brake", "carbon", {"cooling_conductance": 0.0})
    capacity = brake.heat_capacity
    fuse_k = 183.0 + 273.15
    brake.absorb((fuse_k - 0.01 - brake.temperature_k) * capacity, 1.0)
    assert not brake.fuse_plug_blown
    brake.absorb(0.02 * capacity, 1.0)
    assert brake.temperature_k >= fuse_k and brake.fuse_plug_blown
    brake.reset()
    assert not brake.fuse_plug_blown and brake.energy_j == 0.0
    cooling = build("brake", "carbon")
    cooling.absorb((fuse_k + 50.0 - cooling.temperature_k) * capacity, 1.0)
    cooling.absorb(0.0, 3e4)                       # cooled down again: the melted plug stays blown
    assert cooling.temperature_k < fuse_k and cooling.fuse_plug_blown


def test_rated_energy_heats_the_sink_moderately():
    v = values()
    brake = build("brake", "carbon", {"cooling_conductance": 0.0})
    brake.absorb(v["rated_energy"], 1.0)
    assert not brake.rated_energy_exceeded
    assert 300.0 < brake.temperature_k - v["initial_temperature"] < 700.0
    brake.absorb(1.0, 1.0)
    assert brake.rated_energy_exceeded


@settings(max_examples=50, deadline=None)
@given(powers=st.lists(st.floats(0.0, 2e7), min_size=1, max_size=40), dt=st.floats(1e-4, 10.0))
def test_property_temperature_finite_and_energy_monotone(powers, dt):
    brake = build("brake", "carbon")
    ambient, energy = brake.p["ambient_temperature"], 0.0
    for p in powers:
        brake.absorb(p, dt)
        assert math.isfinite(brake.temperature_k) and brake.temperature_k >= ambient - 1e-9
        assert brake.energy_j >= energy
        energy = brake.energy_j
    assert brake.temperature_k <= ambient + energy / brake.heat_capacity + 1e-6


@pytest.mark.parametrize("name, bad", [("effectiveness", 1.2), ("friction_faces", 0.0), ("heat_sink_mass", -70.0)])
def test_bad_parameter_raises_clear_error(name, bad):
    with pytest.raises(ComponentError, match=name) as exc:
        build("brake", "carbon", {name: bad})
    assert repr(bad) in str(exc.value) and "allowed" in str(exc.value)


@pytest.mark.parametrize("power, dt", [(math.nan, 0.1), (-1.0, 0.1), (1.0, -0.1)])
def test_bad_absorb_input_raises(power, dt):
    with pytest.raises(ComponentError, match="power_w"):
        build("brake", "carbon").absorb(power, dt)
