"""RTO autobrake: the command source of the brakes in a rejected take-off.

As in the paper (section 3.2): it engages when it detects the thrust starting to fall and holds the
brakes until the aircraft stops. Detection: total thrust T(t) < (1 − f_drop)·max_{τ≤t} T(τ) while
the ground speed is above the arming speed. Output: brake demand in [0, 1] (fraction of maximum).
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class RtoAutobrake:
    """Latching RTO autobrake.

    thrust_drop_fraction  f_drop, -   (engage when thrust falls by this fraction of its peak)
    arm_speed_mps         m/s         (no engagement below this ground speed)
    demand                -           (brake demand once engaged, 1 = maximum braking)
    enabled               False: the autobrake is off and never engages
    """

    thrust_drop_fraction: float
    arm_speed_mps: float
    demand: float
    enabled: bool = True
    engaged_at_s: float | None = field(default=None, init=False)
    _peak_thrust_n: float = field(default=0.0, init=False)

    def update(self, time_s: float, total_thrust_n: float, ground_speed_mps: float) -> float:
        """Return the brake demand for this step."""
        self._peak_thrust_n = max(self._peak_thrust_n, total_thrust_n)
        falling = total_thrust_n < (1.0 - self.thrust_drop_fraction) * self._peak_thrust_n
        if self.enabled and self.engaged_at_s is None and falling and ground_speed_mps > self.arm_speed_mps:
            self.engaged_at_s = time_s
        return self.demand if self.engaged_at_s is not None else 0.0
