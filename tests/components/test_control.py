"""Antiskid controllers on a simple slip-curve fake wheel (all wheel physics written out here)."""
from __future__ import annotations

import math
import statistics

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gear_plugin.components import ComponentError, build, load_variant

R_M, INERTIA, LOAD_N = 0.56, 25.0, 1.0e5      # fake wheel: rolling radius, kg·m², normal load
T_DEMAND = 35e3                                # brake torque at full demand, N·m (locks this wheel)
MU_PEAK, SLIP_PEAK, SHAPE = 0.5, 0.15, 1.65    # wet-ish μ(λ) = μp·sin(C·atan(Bλ)), peak at 0.15


def mu(slip: float) -> float:
    b = math.tan(math.pi / (2 * SHAPE)) / SLIP_PEAK
    return MU_PEAK * math.sin(SHAPE * math.atan(b * slip))


def simulate(antiskid, v0: float = 60.0, decel: float = 3.0, t_end: float = 5.0, dt: float = 1e-3,
             lag_s: float = 0.05):
    """Wheel I·dω/dt = μ(λ)·N·R − T_b, T_b a first-order lag of T_demand·i/i_demand; v_ref ramps down."""
    w, v, torque, out = v0 / R_M, v0, 0.0, []
    for k in range(round(t_end / dt)):
        i = antiskid.current(1.0, w * R_M, v, dt)
        torque += (T_DEMAND * i - torque) * -math.expm1(-dt / lag_s)
        for _ in range(20):
            lam = (v - w * R_M) / max(v, 1.0)
            w = max(w + dt / 20 * (mu(lam) * LOAD_N * R_M - torque) / INERTIA, 0.0)
        v = max(v - decel * dt, 0.0)
        out.append(((k + 1) * dt, v, (v - w * R_M) / max(v, 1.0), i))
    return out


def test_fake_wheel_locks_without_antiskid():
    out = simulate(build("antiskid", "none"), t_end=2.0)
    assert out[-1][2] == pytest.approx(1.0)


def test_modulating_converges_to_target_slip():
    target = load_variant("antiskid", "modulating").values()["target_slip"]
    out = simulate(build("antiskid", "modulating"))
    settled = [lam for t, _, lam, _ in out if t > 2.0]
    assert statistics.mean(settled) == pytest.approx(target, abs=0.005)
    assert max(abs(lam - target) for lam in settled) < 0.01
    assert max(lam for _, _, lam, _ in out) < 0.5            # never near lock
    other = build("antiskid", "modulating", {"target_slip": 0.06})
    assert statistics.mean(lam for t, _, lam, _ in simulate(other) if t > 2.0) == pytest.approx(0.06, abs=0.005)


def test_modulating_anti_windup_recovers_quickly():
    c = build("antiskid", "modulating")
    for _ in range(10_000):                        # 10 s with a locked wheel
        c.current(10.0, 0.0, 50.0, 1e-3)
    assert c.integrator == 1.0
    outs = [c.current(10.0, 50.0, 50.0, 1e-3) for _ in range(200)]   # wheel spun up again
    assert outs[-1] == 10.0                        # full demand within 0.2 s, not after ~90 s


def test_below_cutout_speed_demand_passes_through():
    for variant in ("modulating", "on_off"):
        c = build("antiskid", variant)
        cutout = c.p["cutout_speed"]
        assert c.current(7.0, 0.0, 0.99 * cutout, 1e-3) == 7.0          # locked but slow
        assert c.current(7.0, 0.0, 1.5 * cutout, 1e-3) < 7.0


def test_on_off_hysteresis_sequence():
    v = load_variant("antiskid", "on_off").values()
    c = build("antiskid", "on_off")
    ref = 50.0
    lo, hi = v["reapply_slip"], v["release_slip"]
    mid = 0.5 * (lo + hi)
    sequence = [(mid, 5.0), (hi + 0.01, 0.0), (mid, 0.0), (lo - 0.01, 5.0), (mid, 5.0)]
    for lam, expected in sequence:
        assert c.current(5.0, ref * (1 - lam), ref, 1e-3) == expected


def test_on_off_cycles_on_the_fake_wheel():
    out = simulate(build("antiskid", "on_off"), t_end=3.0)
    released = [i == 0.0 for _, _, _, i in out]
    releases = sum(1 for a, b in zip(released, released[1:]) if b and not a)
    assert releases >= 3
    assert max(lam for t, _, lam, _ in out if t > 0.5) < 0.999   # cycles instead of locking


def test_none_passes_through():
    c = build("antiskid", "none")
    for demand, wheel, ref in [(3.0, 0.0, 70.0), (0.0, 10.0, 10.0), (-1.0, 5.0, 0.0)]:
        assert c.current(demand, wheel, ref, 1e-3) == demand


@settings(max_examples=60, deadline=None)
@given(variant=st.sampled_from(("modulating", "on_off", "none")),
       steps=st.lists(st.tuples(st.floats(0.0, 20.0), st.floats(0.0, 100.0), st.floats(0.0, 100.0)),
                      min_size=1, max_size=50),
       dt=st.floats(1e-4, 0.05))
def test_property_output_between_zero_and_demand(variant, steps, dt):
    c = build("antiskid", variant, {"cutout_speed": 0.0} if variant != "none" else None)
    for demand, wheel, ref in steps:
        i = c.current(demand, wheel, ref, dt)
        assert math.isfinite(i) and 0.0 <= i <= demand


@pytest.mark.parametrize("variant, overrides, name", [
    ("on_off", {"reapply_slip": 0.3}, "reapply_slip"),
    ("modulating", {"target_slip": 1.2}, "target_slip"),
    ("modulating", {"regularisation_speed": 0.0}, "regularisation_speed"),
])
def test_bad_parameter_raises_clear_error(variant, overrides, name):
    with pytest.raises(ComponentError, match=name) as exc:
        build("antiskid", variant, overrides)
    assert "allowed" in str(exc.value)
