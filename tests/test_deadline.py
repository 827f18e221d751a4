"""swivel.deadline.Deadline: expiry, cancellation, remaining time; and the core stopping on it."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from swivel import load_model
from swivel.deadline import Deadline, check
from swivel.errors import DeadlineExceeded, SwivelError
from swivel.kinematics.fk import forward_kinematics
from swivel.solvers.redundancy import RESOLVE_CHUNK, resolve
from swivel.solvers.sweep import sweep_phi
from swivel.trajectories import limits_for, plan_waypoints


def test_a_deadline_expires_after_its_seconds():
    deadline = Deadline(0.05)
    deadline.check()
    assert 0 < deadline.remaining() <= 0.05 and not deadline.expired()
    time.sleep(0.06)
    assert deadline.expired() and deadline.remaining() == 0.0
    with pytest.raises(DeadlineExceeded, match=r"within its deadline of 0\.05 s"):
        deadline.check()


def test_cancel_makes_every_check_raise_with_the_reason():
    deadline = Deadline(None)
    assert deadline.remaining() == math.inf
    deadline.check()
    deadline.cancel("the client disconnected")
    assert deadline.cancelled and deadline.remaining() == 0.0
    with pytest.raises(DeadlineExceeded, match="cancelled: the client disconnected"):
        deadline.check()
    assert issubclass(DeadlineExceeded, SwivelError)
    check(None)  # no deadline: nothing to check


@pytest.mark.parametrize("seconds", [-1.0, math.nan, math.inf])
def test_a_deadline_needs_finite_seconds(seconds):
    with pytest.raises(ValueError, match="finite seconds"):
        Deadline(seconds)


def test_the_core_stops_on_a_cancelled_deadline():
    model = load_model("kuka-iiwa14")
    cancelled = Deadline(None)
    cancelled.cancel()
    pose = forward_kinematics(model, np.full(7, 0.3)).pose
    with pytest.raises(DeadlineExceeded):
        resolve(model, np.repeat(pose, 2 * RESOLVE_CHUNK, 0), deadline=cancelled)
    with pytest.raises(DeadlineExceeded):
        sweep_phi(model, pose[0], 0.01, deadline=cancelled)
    unit = np.ones(7)
    waypoints = [np.full(7, 0.01 * k) for k in range(5)]
    with pytest.raises(DeadlineExceeded):
        plan_waypoints(waypoints, limits_for(model, unit, unit, unit), deadline=cancelled)


def test_chunked_sequences_equal_one_kernel_call():
    """With a deadline, a sequence is solved in chunks; each chunk starts from the previous chunk's answer."""
    model = load_model("kuka-iiwa14")
    rng = np.random.default_rng(4)
    q = np.cumsum(rng.normal(0, 0.02, (3 * RESOLVE_CHUNK + 7, 7)), axis=0) + 0.3
    poses = forward_kinematics(model, q).pose
    whole = resolve(model, poses, sequence=True)
    chunked = resolve(model, poses, sequence=True, deadline=Deadline(60))
    np.testing.assert_array_equal(whole.best_branch, chunked.best_branch)
    np.testing.assert_allclose(whole.best_q, chunked.best_q, atol=1e-12)
