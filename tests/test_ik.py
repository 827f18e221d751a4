"""The IK use case (swivel.ik): one answer for the API and the CLI, checked against the core it assembles."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel.errors import InfeasibleError, NotSRSError, UnreachableError
from swivel.ik import joint_margins, solve_ik, solve_ik_batch
from swivel.kinematics.fk import forward_kinematics
from swivel.models import load_model
from swivel.solvers.closed_form import solve_at_phi
from swivel.solvers.coupled import box_margin, total_margin
from swivel.solvers.redundancy import Objective, resolve

ARM_Q = np.array([0.3, 1.1, 0.4, 1.3, 0.2, 0.3, 0.1])
ARM = load_model("human-arm-left")
IIWA = load_model("kuka-iiwa14")
#: The left arm with an elbow range that no phi can satisfy at ARM_Q's pose (elbow flexion 1.3 rad < 1.8).
LIMITED_ELBOW = load_model(
    {
        "id": "human-arm-left",
        "limits": [[-0.7, 2.27], [0, 3.14], [-1.57, 2.79], [1.8, 2.6], [-1.4, 1.4], [-1.2, 1.4], [-0.5, 0.5]],
    }
)


def _pose(model=ARM, q=ARM_Q):
    return forward_kinematics(model, q).pose[0]


def test_optimised_answer_is_the_resolution_ranked_and_solved():
    pose = _pose()
    answer = solve_ik(ARM, pose)
    resolution = resolve(ARM, pose[None])
    assert answer.status == "ok" and answer.reason() is None
    assert [s.branch for s in answer.solutions] == resolution.ranked_branches(0)
    assert answer.feasible_phi == resolution.intervals_of(0)
    for solution in answer.solutions:
        assert solution.phi == pytest.approx(resolution.best_phi[0, solution.branch], abs=1e-12)
        np.testing.assert_allclose(forward_kinematics(ARM, solution.q).pose[0], pose, atol=1e-9)
        assert solution.within_limits and solution.position_error < 1e-9
        assert solution.limit_margin == pytest.approx(float(total_margin(ARM, solution.q, skip_elbow=False)))


def test_an_objective_changes_the_best_phi():
    pose = _pose()
    target = solve_ik(ARM, pose).solutions[0].phi + 0.3
    answer = solve_ik(ARM, pose, objective=Objective("closest_phi", phi=target))
    assert answer.solutions[0].phi == pytest.approx(target, abs=1e-9)


def test_at_phi_returns_the_branches_inside_the_limits_and_all_eight_on_request():
    pose = _pose()
    phi = float(forward_kinematics(ARM, ARM_Q).phi[0])
    inside = solve_ik(ARM, pose, phi)
    everything = solve_ik(ARM, pose, phi, respect_limits=False)
    closed = solve_at_phi(ARM, pose[None], np.array([phi]))
    assert [s.branch for s in inside.solutions] == [b for b in range(8) if closed.within_limits[0, b]]
    assert [s.branch for s in everything.solutions] == list(range(8))
    assert inside.phi_requested is None and inside.phi == pytest.approx(phi)
    assert any(np.allclose(s.q, ARM_Q, atol=1e-9) for s in inside.solutions)


def test_a_phi_outside_the_range_is_wrapped_and_echoed():
    pose = _pose()
    phi = float(forward_kinematics(ARM, ARM_Q).phi[0])
    answer = solve_ik(ARM, pose, phi + 4 * np.pi, respect_limits=False)
    assert answer.phi_requested == phi + 4 * np.pi
    assert answer.phi == pytest.approx(phi, abs=1e-9) and -np.pi < answer.phi <= np.pi


def test_at_an_infeasible_phi_the_answer_says_which_limits_and_where_phi_is_feasible():
    pose = _pose()
    feasible = solve_ik(ARM, pose).feasible_phi
    covered = [(lo, hi) for spans in feasible for lo, hi in spans]
    grid = np.linspace(-np.pi, np.pi, 721)[1:]
    blocked = next(p for p in grid if not any(lo <= p <= hi for lo, hi in covered))
    answer = solve_ik(ARM, pose, float(blocked))
    assert answer.status == "outside_limits" and answer.solutions == []
    assert answer.feasible_anywhere and answer.feasible_phi == feasible
    assert len(answer.outside) == 8 and all(answer.outside)
    fewest = min(len(v) for v in answer.outside)
    assert len(answer.outside[answer.closest_branch]) == fewest


def test_an_infeasible_pose_is_an_answer_with_the_blocking_reason():
    answer = solve_ik(LIMITED_ELBOW, _pose())
    assert answer.status == "infeasible" and answer.solutions == []
    assert "elbow_flexion" in answer.reason()
    error = answer.infeasible_error()
    assert isinstance(error, InfeasibleError) and error.closest["violation"] > 0 and len(error.closest["q"]) == 7


def test_unreachable_and_non_srs_are_errors():
    far = np.eye(4)
    far[:3, 3] = [3.0, 0, 0]
    with pytest.raises(UnreachableError):
        solve_ik(ARM, far)
    six = load_model(
        {
            "name": "planar",
            "dh_convention": "standard",
            "joints": [{"name": f"j{i}", "a": 0.3} for i in range(7)],
        }
    )
    with pytest.raises(NotSRSError):
        solve_ik(six, np.eye(4))


def test_batch_agrees_with_one_pose_at_a_time():
    good, far = _pose(), np.eye(4)
    far[:3, 3] = [3.0, 0, 0]
    answers = solve_ik_batch(ARM, np.array([good, far, _pose(q=ARM_Q + 0.05)]))
    assert [a.status for a in answers] == ["ok", "unreachable", "ok"]
    assert "outside the reachable shell" in answers[1].reason()
    for answer, pose in ((answers[0], good), (answers[2], _pose(q=ARM_Q + 0.05))):
        single = solve_ik(ARM, pose).solutions[0]
        (best,) = answer.solutions
        assert best.branch == single.branch and best.phi == pytest.approx(single.phi, abs=1e-12)
        np.testing.assert_allclose(best.q, single.q, atol=1e-12)
    (infeasible,) = solve_ik_batch(LIMITED_ELBOW, good[None])
    assert infeasible.status == "infeasible" and "elbow_flexion" in infeasible.reason()


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-3.0, 3.0), min_size=7, max_size=7))
def test_the_per_joint_margins_are_the_resolutions_margin(q):
    # One margin: the smallest per-joint margin (capped at 1) is the redundancy resolution's box margin.
    for model in (ARM, IIWA):
        q_array = np.array(q)
        per_joint = joint_margins(model, q_array)
        expected = float(box_margin(model, q_array, skip_elbow=False))
        assert min(float(np.nanmin(per_joint)), 1.0) == pytest.approx(expected, abs=1e-12)
