"""Path timing by sequential LPs: on a straight joint path it is close to the exact 1-D jerk-limited optimum,
never faster, and the dense check keeps it inside every limit."""

import numpy as np
import pytest

from swivel import load_model
from swivel.trajectories import KinematicLimits, limits_for
from swivel.trajectories.path_check import limit_excess
from swivel.trajectories.path_timing import PathDerivatives, optimal_timing
from swivel.trajectories.segments import SegmentPlanner

IIWA = load_model("kuka-iiwa14")
LIMITS = limits_for(IIWA, None, [5.0] * 7, [50.0] * 7)


def _straight(direction: np.ndarray, length: float) -> PathDerivatives:
    s = np.linspace(0.0, length, 401)
    d1 = np.tile(direction, (s.size, 1))
    zeros = np.zeros_like(d1)
    hand = np.tile([1.0, 0.0, 0.0], (s.size, 1))
    return PathDerivatives(s, d1, zeros, zeros, hand, np.zeros_like(hand))


def _one_dimensional_optimum(direction: np.ndarray, length: float, limits: KinematicLimits) -> float:
    scale = np.abs(direction)
    moving = scale > 0
    bound = [float(np.min(b[moving] / scale[moving])) for b in (limits.velocity, limits.acceleration, limits.jerk)]
    one = KinematicLimits(np.zeros(1), np.array([length]), *(np.array([b]) for b in bound), ("s",))
    return SegmentPlanner(one).segment((np.zeros(1),) * 3, (np.array([length]), np.zeros(1), np.zeros(1))).duration


@pytest.mark.parametrize("length", [0.05, 0.4, 2.0])
def test_a_straight_joint_path_is_timed_within_a_few_percent_of_the_exact_optimum(length):
    direction = np.array([1.0, -0.5, 0.2, 0.0, 0.8, 0.1, -0.3])
    path = _straight(direction, length)
    timing = optimal_timing(path, LIMITS)
    stretched = timing.slowed(limit_excess(path, timing, LIMITS))
    optimum = _one_dimensional_optimum(direction, length, LIMITS)
    assert limit_excess(path, stretched, LIMITS) <= 1.0 + 1e-9
    assert optimum * (1 - 1e-6) <= stretched.duration <= 1.05 * optimum
    end = stretched.at(np.array([stretched.duration]))[0]
    np.testing.assert_allclose(end, [length, 0.0, 0.0, end[3]], atol=1e-9)


def test_the_hand_speed_bound_holds():
    path = _straight(np.array([1.0, 0, 0, 0, 0, 0, 0]), 0.5)
    timing = optimal_timing(path, LIMITS, speed=0.2)
    stretched = timing.slowed(limit_excess(path, timing, LIMITS, 0.2))
    times = np.linspace(0, stretched.duration, 2001)
    assert stretched.at(times)[:, 1].max() <= 0.2 * (1 + 1e-9)
    assert stretched.duration >= 0.5 / 0.2
