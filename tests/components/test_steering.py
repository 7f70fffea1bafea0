"""Nose-wheel steering: limits, first-order response, torque relation of the two architectures."""
from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gear_plugin.components import ComponentError, build, load_variant

VARIANTS = ("rack_pinion", "push_pull")


def values(variant: str) -> dict[str, float]:
    return load_variant("steering", variant).values()


@pytest.mark.parametrize("variant", VARIANTS)
def test_rate_and_angle_limits(variant):
    v = values(variant)
    s = build("steering", variant)
    dt, previous = 0.01, 0.0
    for _ in range(1000):
        angle = s.step(3.0, dt)                    # beyond the angle limit
        assert angle - previous <= v["max_rate"] * dt * (1 + 1e-12)
        previous = angle
    assert angle == pytest.approx(v["max_angle"], abs=1e-6) and angle <= v["max_angle"]
    assert build("steering", variant).step(1.0, 0.5) == pytest.approx(v["max_rate"] * 0.5)


@pytest.mark.parametrize("variant", VARIANTS)
def test_small_command_first_order_time_constant(variant):
    v = values(variant)
    s = build("steering", variant)
    cmd, dt = 0.01, 1e-3                            # initial rate cmd/τ below the rate limit
    n = round(v["time_constant"] / dt)
    for _ in range(n):
        angle = s.step(cmd, dt)
    assert angle == pytest.approx(cmd * (1 - math.exp(-1.0)), rel=1e-9)


def test_push_pull_versus_rack_pinion_torque():
    rp, pp = values("rack_pinion"), values("push_pull")
    rack, push = build("steering", "rack_pinion"), build("steering", "push_pull")
    f, d, sw = pp["actuator_force"], pp["arm_length"], pp["switch_angle"]
    for angle in (0.0, 0.3, -0.5, sw, -sw):
        assert rack.torque_capacity(angle) == pytest.approx(rp["actuator_force"] * rp["pinion_radius"])
        assert push.torque_capacity(angle) == pytest.approx(2 * f * d * math.cos(angle))
    for angle in (sw + 0.01, -1.2):
        assert push.torque_capacity(angle) == pytest.approx(f * d * math.cos(angle))
    ratio_at_centre = 2 * pp["actuator_force"] * pp["arm_length"] / (rp["actuator_force"] * rp["pinion_radius"])
    assert push.torque_capacity(0.0) / rack.torque_capacity(0.0) == pytest.approx(ratio_at_centre)
    assert ratio_at_centre > 1.0                   # paper: push-pull gives more torque


@pytest.mark.parametrize("variant", VARIANTS)
def test_aligning_moment_slows_and_stalls_the_actuator(variant):
    v = values(variant)
    t_max = build("steering", variant).torque_capacity(0.0)
    dt = 0.01
    opposed = build("steering", variant).step(1.0, dt, aligning_moment_nm=-0.75 * t_max)
    assert opposed == pytest.approx(0.5 * v["max_rate"] * dt)     # √(1 − 0.75) = 0.5
    assert build("steering", variant).step(1.0, dt, aligning_moment_nm=-1.1 * t_max) == 0.0
    assert build("steering", variant).step(1.0, dt, aligning_moment_nm=+t_max) == pytest.approx(v["max_rate"] * dt)


@settings(max_examples=50, deadline=None)
@given(variant=st.sampled_from(VARIANTS),
       steps=st.lists(st.tuples(st.floats(-3.0, 3.0), st.floats(-3e4, 3e4)), min_size=1, max_size=40),
       dt=st.floats(1e-4, 0.1))
def test_property_limits_always_hold(variant, steps, dt):
    s = build("steering", variant)
    v = values(variant)
    previous = 0.0
    for cmd, moment in steps:
        angle = s.step(cmd, dt, moment)
        assert math.isfinite(angle) and abs(angle) <= v["max_angle"]
        assert abs(angle - previous) <= v["max_rate"] * dt * (1 + 1e-9)
        previous = angle


def test_bad_parameter_raises_clear_error():
    with pytest.raises(ComponentError, match="max_angle") as exc:
        build("steering", "rack_pinion", {"max_angle": 2.0})
    assert "2.0" in str(exc.value) and "allowed" in str(exc.value)
    with pytest.raises(ComponentError, match="dt"):
        build("steering", "push_pull").step(0.1, -1.0)
