"""Carbon brake: torque law, two-node heat sink + rim, fuse plug, forecast, against numbers computed here."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import expm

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
    """~45-50 kN·m per wheel at the actuators' max force; 4 brakes give ~0.45 g on 73.5 t.

    Target (docs §1): 0.45 g at MTOW needs 73 500·0.45·g0/4·R = 45.4 kN·m per brake."""
    brake = build("brake", "carbon")
    for actuator in ("ema", "eha", "hydraulic"):
        act = build("actuator", actuator)
        torque = brake.torque_capacity(act.steady_force(act.max_current_a))
        assert 45e3 <= torque <= 50e3
        decel_g = 4 * torque / ROLLING_RADIUS_M / MASS_KG / G0
        assert 0.44 <= decel_g <= 0.51


def two_node_matrices(v: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """C = diag(C_hs, C_rim) and K (conductances) of C θ' = −K θ + (P, 0), written out here."""
    c = np.diag([v["heat_sink_mass"] * v["specific_heat"], v["rim_mass"] * v["rim_specific_heat"]])
    g, gh, gr = v["rim_conductance"], v["cooling_conductance"], v["rim_cooling_conductance"]
    return c, np.array([[g + gh, -g], [-g, g + gr]])


def rto_stop(brake, energy: float = 40e6, duration: float = 30.0, dt: float = 0.01) -> None:
    """A constant-deceleration stop: power falling linearly from 2E/t_s to 0 (midpoint sampled)."""
    p0 = 2.0 * energy / duration
    for k in range(round(duration / dt)):
        brake.absorb(p0 * (1.0 - (k + 0.5) * dt / duration), dt)


def test_heat_sink_alone_rises_by_energy_over_heat_capacity():
    """Rim decoupled (G = 0) and no cooling: the single-node law ΔT = E/(m c_p)."""
    v = values()
    brake = build("brake", "carbon", {"cooling_conductance": 0.0, "rim_conductance": 0.0})
    power, dt, steps = 2.0e6, 0.01, 500          # 10 MJ
    for _ in range(steps):
        brake.absorb(power, dt)
    energy = power * dt * steps
    assert brake.energy_j == pytest.approx(energy, rel=1e-12)
    assert brake.temperature_k - v["initial_temperature"] == pytest.approx(
        energy / (v["heat_sink_mass"] * v["specific_heat"]), rel=1e-9)
    assert brake.rim_temperature_k == pytest.approx(v["initial_temperature"], abs=1e-9)


@pytest.mark.parametrize("dt", [0.01, 1.0, 100.0])
def test_two_nodes_conserve_energy_without_cooling(dt):
    """No cooling to ambient: heat in = C_hs ΔT_hs + C_rim ΔT_rim, during and long after the stop."""
    v = values()
    brake = build("brake", "carbon", {"cooling_conductance": 0.0, "rim_cooling_conductance": 0.0})
    rto_stop(brake, 40e6, 30.0, dt=min(dt, 0.1))
    c_hs, c_rim = brake.heat_capacity, brake.rim_heat_capacity
    t0 = v["initial_temperature"]

    def stored() -> float:
        return c_hs * (brake.temperature_k - t0) + c_rim * (brake.rim_temperature_k - t0)

    assert stored() == pytest.approx(40e6, rel=1e-9)
    assert brake.rim_temperature_k > t0 + 1.0          # heat already flowing into the rim
    for _ in range(round(7200.0 / dt)):
        brake.absorb(0.0, dt)
    assert stored() == pytest.approx(40e6, rel=1e-9)
    mixed = t0 + 40e6 / (c_hs + c_rim)                 # equalised after 2 h ≫ 1/|λ2| ≈ 5 min
    assert brake.temperature_k == pytest.approx(mixed, rel=1e-6)
    assert brake.rim_temperature_k == pytest.approx(mixed, rel=1e-6)


def test_eigenvalues_and_rim_response_match_the_linear_analysis():
    """Eigenvalues of −C⁻¹K (numpy) and the rim trajectory exp(−C⁻¹K t)·θ0 (scipy expm) vs the model."""
    v = values()
    c, k = two_node_matrices(v)
    a = -np.linalg.solve(c, k)
    lam = sorted(np.linalg.eigvals(a).real, reverse=True)
    brake = build("brake", "carbon")
    assert brake.eigenvalues() == pytest.approx(lam, rel=1e-12)
    tau_slow, tau_fast = brake.time_constants()
    assert tau_slow == pytest.approx(-1.0 / lam[0], rel=1e-12)
    assert tau_fast == pytest.approx(-1.0 / lam[1], rel=1e-12)
    assert 200.0 < tau_fast < 600.0                    # heat sink/rim equalisation: minutes
    assert 3600.0 < tau_slow < 3 * 3600.0              # final cool-down: hours
    # heat sink hot (as right after a stop), rim at ambient; no heat input; steps of 10 s
    hot = 700.0
    brake.temperature_k = hot
    theta0 = np.array([hot - v["ambient_temperature"], v["initial_temperature"] - v["ambient_temperature"]])
    for n in range(1, 181):
        brake.absorb(0.0, 10.0)
        expected = expm(a * 10.0 * n) @ theta0 + v["ambient_temperature"]
        assert brake.temperature_k == pytest.approx(expected[0], rel=1e-10)
        assert brake.rim_temperature_k == pytest.approx(expected[1], rel=1e-10)


def test_exponential_cooling_of_the_decoupled_heat_sink():
    v = values()
    hot = 700.0
    over = {"initial_temperature": hot, "rim_conductance": 0.0}
    tau = v["heat_sink_mass"] * v["specific_heat"] / v["cooling_conductance"]
    brake = build("brake", "carbon", over)
    brake.absorb(0.0, tau)                         # one exact step
    expected = v["ambient_temperature"] + (hot - v["ambient_temperature"]) / math.e
    assert brake.temperature_k == pytest.approx(expected, rel=1e-12)
    fine = build("brake", "carbon", over)
    for _ in range(1000):
        fine.absorb(0.0, tau / 1000)
    assert fine.temperature_k == pytest.approx(expected, rel=1e-9)


def test_update_is_exact_for_any_step():
    """Constant power: one step of 600 s equals 60 000 steps of 10 ms (exact, not just stable)."""
    one, many = build("brake", "carbon"), build("brake", "carbon")
    one.absorb(3e4, 600.0)
    for _ in range(60000):
        many.absorb(3e4, 0.01)
    assert one.temperature_k == pytest.approx(many.temperature_k, rel=1e-10)
    assert one.rim_temperature_k == pytest.approx(many.rim_temperature_k, rel=1e-10)


def test_constant_power_tends_to_conductive_equilibrium():
    """Steady state K θ = (P, 0): θ_hs = P (G + G_r)/det, θ_rim = P G/det, det = G G_h + G G_r + G_h G_r."""
    v = values()
    brake = build("brake", "carbon")
    power = 5e3
    g, gh, gr = v["rim_conductance"], v["cooling_conductance"], v["rim_cooling_conductance"]
    det = g * gh + g * gr + gh * gr
    brake.absorb(power, 1e6)
    assert brake.temperature_k == pytest.approx(v["ambient_temperature"] + power * (g + gr) / det, rel=1e-12)
    assert brake.rim_temperature_k == pytest.approx(v["ambient_temperature"] + power * g / det, rel=1e-12)


def test_fuse_plug_flips_on_the_rim_not_on_the_heat_sink():
    fuse_k = 183.0 + 273.15
    brake = build("brake", "carbon")
    assert brake.p["fuse_temperature"] == pytest.approx(fuse_k)
    rto_stop(brake, 40e6, 30.0)
    assert brake.temperature_k > fuse_k + 200.0        # heat sink far above 183 °C at the stop ...
    assert brake.rim_temperature_k < fuse_k and not brake.fuse_plug_blown   # ... the plugs intact
    t, dt, last_rim = 0.0, 1.0, brake.rim_temperature_k
    while not brake.fuse_plug_blown:
        last_rim = brake.rim_temperature_k
        brake.absorb(0.0, dt)
        t += dt
        assert t < 3600.0
    assert last_rim < fuse_k <= brake.rim_temperature_k    # flipped in the step the rim crossed 183 °C
    assert 120.0 < t < 1200.0                          # minutes after the stop
    brake.absorb(0.0, 3e4)                             # cooled down again: the melted plug stays blown
    assert brake.rim_temperature_k < fuse_k and brake.fuse_plug_blown
    brake.reset()
    assert not brake.fuse_plug_blown and brake.energy_j == 0.0
    assert brake.rim_temperature_k == brake.p["initial_temperature"]


def test_forecast_matches_a_fine_integration():
    """Closed-form peak rim temperature, its time and the fuse time vs stepping absorb(0, 0.5 s)."""
    brake = build("brake", "carbon")
    rto_stop(brake, 40e6, 30.0)
    f = brake.forecast()
    h5 = brake.temperatures_after(300.0)
    t, dt, peak, t_peak, t_fuse = 0.0, 0.5, brake.rim_temperature_k, 0.0, math.inf
    while t < 4000.0:
        brake.absorb(0.0, dt)
        t += dt
        if brake.rim_temperature_k > peak:
            peak, t_peak = brake.rim_temperature_k, t
        if brake.fuse_plug_blown and math.isinf(t_fuse):
            t_fuse = t
        if t == 300.0:
            assert (brake.temperature_k, brake.rim_temperature_k) == pytest.approx(h5, rel=1e-10)
    assert f.peak_rim_temperature_k == pytest.approx(peak, rel=1e-7)   # parabola at the top: δT ~ (dt)²
    assert f.time_to_peak_s == pytest.approx(t_peak, abs=dt)
    assert t_fuse - dt <= f.time_to_fuse_release_s <= t_fuse + 1e-3
    assert 600.0 < f.time_to_peak_s < 1200.0           # design: rim peaks 10-20 min after the stop
    assert f.peak_rim_temperature_k > brake.p["fuse_temperature"]


def test_forecast_edge_cases():
    cold = build("brake", "carbon").forecast()        # nothing to heat the rim
    assert cold.peak_rim_temperature_k == pytest.approx(288.15) and cold.time_to_peak_s == 0.0
    assert math.isinf(cold.time_to_fuse_release_s)
    small = build("brake", "carbon")
    rto_stop(small, 5e6, 20.0)                         # a normal landing's share: plugs stay intact
    f = small.forecast()
    assert f.peak_rim_temperature_k < small.p["fuse_temperature"] and math.isinf(f.time_to_fuse_release_s)
    adiabatic = build("brake", "carbon", {"cooling_conductance": 0.0, "rim_cooling_conductance": 0.0})
    rto_stop(adiabatic, 40e6, 30.0)
    f = adiabatic.forecast()                           # no cooling: the rim tends to the mixed temperature
    mixed = 288.15 + 40e6 / (adiabatic.heat_capacity + adiabatic.rim_heat_capacity)
    assert math.isinf(f.time_to_peak_s) and f.peak_rim_temperature_k == pytest.approx(mixed, rel=1e-9)
    assert 0.0 < f.time_to_fuse_release_s < 1200.0
    adiabatic.absorb(0.0, f.time_to_fuse_release_s - 0.01)
    assert not adiabatic.fuse_plug_blown
    adiabatic.absorb(0.0, 0.02)
    assert adiabatic.fuse_plug_blown and adiabatic.forecast().time_to_fuse_release_s == 0.0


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
        assert math.isfinite(brake.rim_temperature_k) and brake.rim_temperature_k >= ambient - 1e-9
        assert brake.energy_j >= energy
        energy = brake.energy_j
    stored = (brake.heat_capacity * (brake.temperature_k - ambient)
              + brake.rim_heat_capacity * (brake.rim_temperature_k - ambient))
    assert stored <= energy * (1 + 1e-9) + 1e-6          # cooling only removes heat
    assert brake.temperature_k <= ambient + energy / brake.heat_capacity + 1e-6


@pytest.mark.parametrize("name, bad", [("effectiveness", 1.2), ("friction_faces", 0.0), ("heat_sink_mass", -70.0),
                                      ("rim_mass", 0.0), ("rim_conductance", -1.0)])
def test_bad_parameter_raises_clear_error(name, bad):
    with pytest.raises(ComponentError, match=name) as exc:
        build("brake", "carbon", {name: bad})
    assert repr(bad) in str(exc.value) and "allowed" in str(exc.value)


@pytest.mark.parametrize("power, dt", [(math.nan, 0.1), (-1.0, 0.1), (1.0, -0.1)])
def test_bad_absorb_input_raises(power, dt):
    with pytest.raises(ComponentError, match="power_w"):
        build("brake", "carbon").absorb(power, dt)
