"""IPOPT IK: round trips on random reachable poses, limits, phi targets and intervals, agreement with the
closed form, unreachable targets, deadlines, a non-SRS arm (Franka Panda), per-axis tolerances."""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from swivel import InvalidInputError, NotSRSError, forward_kinematics, load_model, solve_at_phi
from swivel.errors import DeadlineError, NotConvergedError
from swivel.models.franka import franka_panda
from swivel.solvers.numeric.chain import chain_forward, chain_from_model, pose_errors
from swivel.solvers.numeric.ipopt import AxisTolerance, IpoptIKInput, solve_ipopt
from swivel.solvers.numeric.ipopt_problem import solver as _solver
from swivel.solvers.numeric.result import check_converged
from swivel.solvers.numeric.solve import NumericIKInput, solve_numeric
from tests.conftest import angle_difference

TOL = 1e-6


def _random_poses(model, count, seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(model.lower, model.upper, (count, model.dof))
    fk = forward_kinematics(model, q)
    return q, fk.pose, fk.phi


def _assert_solution(chain, pose, solution, tol=TOL):
    assert solution.success
    assert np.all(solution.q >= chain.lower) and np.all(solution.q <= chain.upper)
    position, orientation = pose_errors(chain_forward(chain, solution.q), pose)
    assert position <= tol and orientation <= tol
    assert solution.position_error == pytest.approx(position, abs=1e-15)


@pytest.mark.parametrize("model_id", ["kuka-iiwa14", "human-arm-left"])
def test_round_trip_without_closed_form_start(model_id):
    """Pure IPOPT (random and centre starts only): FK(IK(x)) = x to 1e-6 inside the limits."""
    model = load_model(model_id)
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 15, seed=4)
    for pose in poses:
        result = solve_ipopt(chain, pose, IpoptIKInput(closed_form_start=False, starts=12, max_time=5.0))
        assert result.converged, result.best
        _assert_solution(chain, pose, result.solutions[0])
        assert result.solutions[0].start in ("library", "centre", "random")


def test_franka_panda_round_trip():
    model = franka_panda()
    assert model.srs is None
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 15, seed=5)
    for pose in poses:
        result = solve_ipopt(chain, pose, IpoptIKInput(starts=16, max_time=5.0))
        assert result.converged, result.best
        _assert_solution(chain, pose, result.solutions[0])


def test_closed_form_start_is_exact_and_first():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 5, seed=6)
    for pose in poses:
        result = solve_ipopt(chain, pose)
        assert result.solutions[0].start == "closed_form"
        _assert_solution(chain, pose, result.solutions[0], tol=1e-9)


def test_phi_target_honoured_by_the_nlp():
    """Without the closed-form start the phi constraint alone must put the elbow at the requested phi."""
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, phis = _random_poses(model, 6, seed=7)
    checked = 0
    for pose, phi in zip(poses, phis, strict=True):
        target = float(phi + 0.2)  # a different swivel angle than the sampled configuration's
        closed = solve_at_phi(model, pose[None], np.array([target]))
        if not closed.within_limits[0].any():
            continue
        result = solve_ipopt(chain, pose, IpoptIKInput(phi=target, closed_form_start=False, starts=16, max_time=5))
        assert result.converged, result.best
        solution = result.solutions[0]
        _assert_solution(chain, pose, solution)
        measured = forward_kinematics(model, solution.q).phi[0]
        assert abs(angle_difference(measured, target)) <= 1e-6
        # The closed form at that phi has the same solution on one of its branches.
        assert np.abs(angle_difference(closed.q[0], solution.q)).max(axis=1).min() < 1e-5
        checked += 1
    assert checked >= 4


def test_phi_interval_honoured():
    model = load_model("human-arm-left")
    chain = chain_from_model(model)
    _, poses, phis = _random_poses(model, 4, seed=8)
    checked = 0
    for pose, phi in zip(poses, phis, strict=True):
        interval = (float(phi) + 0.05, float(phi) + 0.25)
        result = solve_ipopt(chain, pose, IpoptIKInput(phi_interval=interval, closed_form_start=False, starts=16))
        if not result.converged:  # the limits may exclude that window; the best then says why
            assert result.best is not None
            continue
        measured = forward_kinematics(model, result.solutions[0].q).phi[0]
        centre = 0.5 * (interval[0] + interval[1])
        assert abs(angle_difference(measured, centre)) <= 0.1 + 1e-6
        checked += 1
    assert checked >= 2


def test_agrees_with_closed_form_at_its_phi():
    """A closed-form solution as q0 is returned unchanged; IPOPT reaches one of the 8 branches at that phi."""
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, phis = _random_poses(model, 5, seed=9)
    for pose, phi in zip(poses, phis, strict=True):
        result = solve_ipopt(chain, pose, IpoptIKInput(phi=float(phi), closed_form_start=False, starts=16))
        assert result.converged
        closed = solve_at_phi(model, pose[None], np.array([phi]))
        assert np.abs(angle_difference(closed.q[0], result.solutions[0].q)).max(axis=1).min() < 1e-5


def test_position_only():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 3, seed=10)
    for pose in poses:
        rotated = pose.copy()
        rotated[:3, :3] = pose[:3, :3] @ np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
        result = solve_ipopt(chain, rotated, IpoptIKInput(orientation_weight=0.0, closed_form_start=False))
        assert result.converged
        assert result.solutions[0].position_error <= TOL


def test_all_solutions_are_distinct_and_exact():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 1, seed=11)
    result = solve_ipopt(chain, poses[0], IpoptIKInput(all_solutions=True, starts=12))
    assert len(result.solutions) >= 2
    for a in range(len(result.solutions)):
        _assert_solution(chain, poses[0], result.solutions[a])
        for b in range(a):
            assert np.abs(result.solutions[a].q - result.solutions[b].q).max() > 1e-3


def test_reference_q_picks_the_nearest_exact_solution():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    q, poses, _ = _random_poses(model, 1, seed=12)
    spec = IpoptIKInput(q0=q[0] + 0.05, reference_weight=1e-2, closed_form_start=False)
    result = solve_ipopt(chain, poses[0], spec)
    assert result.converged
    _assert_solution(chain, poses[0], result.solutions[0])
    assert np.abs(result.solutions[0].q - q[0]).max() < 0.2


def test_unreachable_reports_best_residual():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    pose = np.eye(4)
    pose[:3, 3] = [2.0, 0.0, 0.5]  # the iiwa reaches about 1.3 m from its shoulder
    result = solve_ipopt(chain, pose, IpoptIKInput(starts=3))
    assert not result.converged and not result.deadline_exceeded
    assert result.best is not None and result.best.position_error > 0.5
    with pytest.raises(NotConvergedError) as caught:
        check_converged(result)
    assert caught.value.best["position_error"] == result.best.position_error


def test_deadline_honoured():
    model = franka_panda()
    chain = chain_from_model(model)
    pose = np.eye(4)
    pose[:3, 3] = [1.5, 0.0, 0.5]  # out of reach: every start runs to its limit
    # The chain's NLP is built once (~0.1 s of CasADi, cached per chain) before any start can run; the deadline
    # bounds the search, so the first call builds it and the second is timed.
    solve_ipopt(chain, pose, IpoptIKInput(starts=1, max_time=0.03))
    start = time.monotonic()
    result = solve_ipopt(chain, pose, IpoptIKInput(starts=50, max_time=0.03))
    assert time.monotonic() - start < 0.15
    assert result.deadline_exceeded
    with pytest.raises(DeadlineError):
        check_converged(result)


def test_bad_input():
    chain = chain_from_model(load_model("kuka-iiwa14"))
    pose = np.eye(4)
    with pytest.raises(InvalidInputError, match="q0 must have 7 values"):
        solve_ipopt(chain, pose, IpoptIKInput(q0=np.zeros(6)))
    with pytest.raises(InvalidInputError, match="non-finite"):
        solve_ipopt(chain, pose, IpoptIKInput(q0=np.array([np.nan] * 7)))
    with pytest.raises(InvalidInputError, match="max_time"):
        solve_ipopt(chain, pose, IpoptIKInput(max_time=0.0))
    with pytest.raises(NotSRSError):
        solve_ipopt(chain_from_model(franka_panda()), pose, IpoptIKInput(phi=0.0))


def test_seeded_starts_are_deterministic():
    model = franka_panda()
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 1, seed=13)
    a = solve_ipopt(chain, poses[0], IpoptIKInput(seed=3))
    b = solve_ipopt(chain, poses[0], IpoptIKInput(seed=3))
    np.testing.assert_array_equal(a.solutions[0].q, b.solutions[0].q)


# Per-axis tolerances (boxes as constraints).

AXIS_TOL = 1e-6


def _spin_z(angle):
    """4x4 rotation about z by ``angle`` [rad]."""
    out = np.eye(4)
    out[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
    return out


def _rotvec(rotation):
    return Rotation.from_matrix(rotation).as_rotvec()


def test_axis_tolerance_symmetric_tool():
    """Free rotation about the tool z axis: the hand's z axis and position match the target's to the boxes while
    the rotation about z is whatever IPOPT reached (the targets are spun about z, so the exact pose is not what
    the boxes ask for)."""
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 5, seed=21)
    boxes = AxisTolerance(position=(AXIS_TOL,) * 3, orientation=(AXIS_TOL, AXIS_TOL, np.inf))
    spins = []
    for k, pose in enumerate(poses):
        target = pose @ _spin_z(0.7 * k - 1.4)
        result = solve_ipopt(chain, target, IpoptIKInput(axis_tolerance=boxes, closed_form_start=False, max_time=5))
        assert result.converged, result.best
        solution = result.solutions[0]
        hand = chain_forward(chain, solution.q)
        assert solution.within_limits and np.all(solution.q >= chain.lower) and np.all(solution.q <= chain.upper)
        # Independent check (scipy, target frame): position and the x, y rotation-vector components in the boxes.
        position = target[:3, :3].T @ (hand[:3, 3] - target[:3, 3])
        rotvec = _rotvec(target[:3, :3].T @ hand[:3, :3])
        assert np.abs(position).max() <= AXIS_TOL and np.abs(rotvec[:2]).max() <= AXIS_TOL
        tilt = np.arccos(np.clip(hand[:3, 2] @ target[:3, 2], -1, 1))  # angle between the z axes
        assert tilt <= np.hypot(AXIS_TOL, AXIS_TOL) * (1 + 1e-6)
        errors = solution.axis_errors
        assert errors is not None and errors.frame == "target" and errors.violation == 0
        np.testing.assert_allclose(errors.position, position, atol=1e-15)
        np.testing.assert_allclose(errors.orientation, rotvec, atol=1e-12)
        spins.append(abs(rotvec[2]))
    assert max(spins) > 0.1  # the rotation about z was left free, not forced to the target's


def test_axis_tolerance_world_frame_free_along_a_direction():
    """Free position along world x (e.g. a path direction), everything else held: y, z and the orientation hold."""
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 3, seed=22)
    boxes = AxisTolerance(position=(np.inf, AXIS_TOL, AXIS_TOL), orientation=(AXIS_TOL,) * 3, frame="world")
    for pose in poses:
        target = pose.copy()
        target[0, 3] += 0.05
        result = solve_ipopt(chain, target, IpoptIKInput(axis_tolerance=boxes, max_time=5))
        assert result.converged, result.best
        hand = chain_forward(chain, result.solutions[0].q)
        assert np.abs(hand[1:3, 3] - target[1:3, 3]).max() <= AXIS_TOL
        rotvec = _rotvec(hand[:3, :3] @ target[:3, :3].T)  # world frame
        assert np.abs(rotvec).max() <= AXIS_TOL
        np.testing.assert_allclose(result.solutions[0].axis_errors.orientation, rotvec, atol=1e-12)


def test_axis_tolerance_with_phi():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, phis = _random_poses(model, 2, seed=23)
    boxes = AxisTolerance(orientation=(AXIS_TOL, AXIS_TOL, np.inf))
    for pose, phi in zip(poses, phis, strict=True):
        target = pose @ _spin_z(0.5)
        result = solve_ipopt(
            chain, target, IpoptIKInput(axis_tolerance=boxes, phi=float(phi), closed_form_start=False, max_time=5)
        )
        assert result.converged, result.best
        solution = result.solutions[0]
        assert abs(angle_difference(forward_kinematics(model, solution.q).phi[0], phi)) <= TOL
        assert solution.axis_errors is not None and np.abs(solution.axis_errors.position).max() <= TOL


def test_axis_tolerance_infeasible_box_reports_best():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    pose = np.eye(4)
    pose[:3, 3] = [2.0, 0.0, 0.5]  # out of reach
    boxes = AxisTolerance(position=(1e-3,) * 3, orientation=(1e-3,) * 3)
    result = solve_ipopt(chain, pose, IpoptIKInput(axis_tolerance=boxes, starts=3))
    assert not result.converged and not result.deadline_exceeded
    assert result.best is not None and result.best.axis_errors is not None
    assert result.best.axis_errors.violation > 0.5
    with pytest.raises(NotConvergedError, match="outside the boxes") as caught:
        check_converged(result)
    assert caught.value.best["axis_errors"]["frame"] == "target"
    assert len(caught.value.best["axis_errors"]["position"]) == 3


def test_axis_tolerance_solver_is_cached():
    """Per (chain, mode, time limit), like the other modes: a second request builds nothing."""
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    _, poses, _ = _random_poses(model, 2, seed=24)
    spec = IpoptIKInput(axis_tolerance=AxisTolerance(orientation=(AXIS_TOL, AXIS_TOL, np.inf)), max_time=5)
    solve_ipopt(chain, poses[0] @ _spin_z(1.0), spec)
    built = _solver.cache_info().misses
    solve_ipopt(chain, poses[1] @ _spin_z(1.0), spec)
    assert _solver.cache_info().misses == built


@pytest.mark.parametrize(
    "boxes",
    [
        AxisTolerance(position=(-1e-3, 1e-3, 1e-3)),
        AxisTolerance(orientation=(0.0, 1e-3, 1e-3)),
        AxisTolerance(orientation=(np.nan, 1e-3, 1e-3)),
        AxisTolerance(position=(1e-3, 1e-3)),
        AxisTolerance(frame="tool"),
    ],
)
def test_axis_tolerance_bad_input(boxes):
    chain = chain_from_model(load_model("kuka-iiwa14"))
    with pytest.raises(InvalidInputError, match="axis_tolerance"):
        solve_ipopt(chain, np.eye(4), IpoptIKInput(axis_tolerance=boxes))


def test_axis_tolerance_not_for_mink():
    chain = chain_from_model(load_model("kuka-iiwa14"))
    spec = NumericIKInput(method="mink", axis_tolerance=AxisTolerance())
    with pytest.raises(InvalidInputError, match="ipopt only"):
        solve_numeric(chain, np.eye(4), spec)
