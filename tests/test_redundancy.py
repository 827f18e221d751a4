"""Redundancy resolution: exact feasible phi intervals against a dense grid, the objectives, infeasibility."""

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from swivel import forward_kinematics, load_model, solve_at_phi
from swivel.errors import InvalidInputError
from swivel.solvers.coupled import coupled_margins
from swivel.solvers.redundancy import Objective, Resolution, blocking_message, resolve
from swivel.solvers.redundancy_kernel import best_of
from tests.conftest import angle_difference

TIGHT_IIWA = {
    "id": "kuka-iiwa14",
    "limits": [
        [-2.967, 2.967],
        [-2.094, 2.094],
        [-2.967, 2.967],
        [-2.094, 2.094],
        [-0.785, 0.785],
        [-0.785, 0.785],
        [-3.054, 3.054],
    ],
}
MODELS = ["human-arm-left", "human-arm-right", "kuka-iiwa14", TIGHT_IIWA]
GRID = np.arange(-np.pi, np.pi, 1e-4)


def _membership(intervals, phis):
    inside = np.zeros(phis.shape, dtype=bool)
    near_end = np.zeros(phis.shape, dtype=bool)
    for lo, hi in intervals:
        inside |= (phis >= lo) & (phis <= hi)
        near_end |= (np.abs(phis - lo) < 1e-6) | (np.abs(phis - hi) < 1e-6)
    return inside, near_end


def _random_pose(model, seed):
    """FK of a random configuration inside every limit (the human arms' coupled limits too)."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(model.lower, model.upper)
    while not model.within_limits(q):
        q = rng.uniform(model.lower, model.upper)
    return forward_kinematics(model, q)


@pytest.mark.parametrize("spec", MODELS, ids=["left", "right", "iiwa14", "iiwa14-tight"])
@pytest.mark.parametrize("seed", range(4))
def test_intervals_agree_with_a_fine_grid(spec, seed):
    model = load_model(spec)
    fk = _random_pose(model, seed)
    resolution = resolve(model, fk.pose)
    grid = solve_at_phi(model, np.repeat(fk.pose, GRID.size, 0), GRID)
    for branch in range(8):
        inside, near_end = _membership(resolution.intervals_of(0)[branch], GRID)
        disagree = (inside != grid.within_limits[:, branch]) & ~near_end
        assert not disagree.any(), (branch, GRID[disagree][:5], resolution.intervals_of(0)[branch])
    # the configuration the pose came from is feasible, so its branch has an interval containing its phi
    assert resolution.status == ["ok"]


def test_intervals_are_sorted_disjoint_and_within_pi():
    model = load_model("kuka-iiwa14")
    fk = _random_pose(model, 11)
    for intervals in resolve(model, fk.pose).intervals_of(0):
        flat = np.ravel(intervals)
        assert np.all(np.diff(flat) >= 0) and (flat.size == 0 or (flat[0] >= -np.pi and flat[-1] <= np.pi))


PROPERTY = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@pytest.mark.parametrize("spec", MODELS, ids=["left", "right", "iiwa14", "iiwa14-tight"])
@PROPERTY
@given(seed=st.integers(0, 2**31))
def test_best_solution_is_exact_and_within_limits(spec, seed):
    model = load_model(spec)
    fk = _random_pose(model, seed)
    resolution = resolve(model, fk.pose)
    assert resolution.status == ["ok"]
    for branch in resolution.ranked_branches(0):
        q = resolution.best_q[0, branch]
        assert model.within_limits(q)
        back = forward_kinematics(model, q)
        np.testing.assert_allclose(back.pose[0], fk.pose[0], atol=1e-9)
        if back.phi_defined[0]:
            assert abs(angle_difference(back.phi[0], resolution.best_phi[0, branch])) < 1e-8
    best = resolution.best_branch[0]
    assert resolution.best_cost[0, best] <= min(resolution.best_cost[0]) + 1e-12  # ties go to the earlier branch


def _grid_margins(model, pose):
    """max_margin's objective on GRID for every branch (-inf outside the limits)."""
    half = 0.5 * (model.upper - model.lower)
    grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
    # the elbow angle is the same for every phi and is left out, as is a joint free over a whole turn
    counted = [j for j in (0, 1, 2, 4, 5, 6) if half[j] < np.pi]
    margins = np.min(
        (np.minimum(grid.q - model.lower, model.upper - grid.q) / half)[..., counted], axis=-1, initial=1.0
    )
    if model.coupled_limits:  # the human arms' humeral rotation counts in the margin too
        margins = np.minimum(margins, coupled_margins(model, grid.q).min(axis=-1))
    return np.where(grid.within_limits, margins, -np.inf)


# Hard cases stored as poses (q of a model; how each was found is in the file): max_margin poses whose cell of the
# former coarse grid held two local maxima (a local refinement ended on the lower one, up to 0.047 below the best),
# and closest_q cases whose optimum sits at an end of a feasible interval.
HARD_CASES = json.loads((Path(__file__).parent / "data" / "redundancy_hard_cases.json").read_text())
HARD_MAX_MARGIN = [(HARD_CASES["model"], None, case["q"]) for case in HARD_CASES["max_margin"]]


@pytest.mark.parametrize(
    ("spec", "seed", "stored_q"), [(spec, seed, None) for spec in MODELS for seed in range(3)] + HARD_MAX_MARGIN
)
def test_max_margin_of_every_branch_beats_every_grid_point(spec, seed, stored_q):
    model = load_model(spec)
    q = np.random.default_rng(seed).uniform(model.lower, model.upper, (1, 7))[0] if stored_q is None else stored_q
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose)
    margins = _grid_margins(model, pose)
    for branch in range(8):
        if np.isfinite(margins[:, branch]).any():
            assert -resolution.best_cost[0, branch] >= margins[:, branch].max() - 1e-9, branch
        else:  # no grid point inside: at most a sliver, which the exact intervals may still hold
            assert not np.isfinite(resolution.best_cost[0, branch]) or resolution.interval_count[0, branch] > 0


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_max_margin_is_global_under_random_limits(seed):
    """Random limit boxes around a random configuration (some joints free): each branch's optimum is at least
    the best of a 1e-4 rad grid, also where full-circle windows and narrow arcs occur."""
    rng = np.random.default_rng(seed)
    base = load_model("kuka-iiwa14")
    q = rng.uniform(base.lower, base.upper)
    below, above = rng.uniform(0.05, 2.5, 7), rng.uniform(0.05, 2.5, 7)
    limits = [[float(q[j] - below[j]), float(q[j] + above[j])] for j in range(7)]
    for j in np.flatnonzero(rng.random(7) < 0.15):
        limits[j] = [-np.pi, np.pi]  # a full turn: no margin, no crossings
    model = load_model({"id": "kuka-iiwa14", "limits": limits})
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose)
    assert resolution.status == ["ok"]
    margins = _grid_margins(model, pose)
    for branch in range(8):
        if np.isfinite(margins[:, branch]).any():
            assert -resolution.best_cost[0, branch] >= margins[:, branch].max() - 1e-9, branch


# closest_q cases (stored, see HARD_CASES): the reference lies outside, and a grid without the ends missed the
# optimum by up to 3 rad^2.
BOUNDARY_CASES = [(case["q"], case["reference"]) for case in HARD_CASES["closest_q"]]


@pytest.mark.parametrize(("q", "reference"), BOUNDARY_CASES)
def test_closest_q_finds_optima_at_interval_ends(q, reference):
    model = load_model(HARD_CASES["model"])
    reference = np.asarray(reference)
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose, Objective("closest_q", q=tuple(reference)))
    grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
    cost = np.where(grid.within_limits, (angle_difference(grid.q, reference) ** 2).sum(axis=-1), np.inf)
    for branch in range(8):
        if np.isfinite(cost[:, branch]).any():
            assert resolution.best_cost[0, branch] <= cost[:, branch].min() + 1e-9, branch


def test_closest_phi_is_exact():
    model = load_model("human-arm-left")
    fk = _random_pose(model, 2)
    resolution = resolve(model, fk.pose, Objective("closest_phi", phi=float(fk.phi[0])))
    assert abs(angle_difference(resolution.best_phi[0, resolution.best_branch[0]], fk.phi[0])) < 1e-12
    outside = resolve(model, fk.pose, Objective("closest_phi", phi=float(fk.phi[0]) + np.pi))
    best = outside.best_branch[0]
    ends = [e for interval in outside.intervals_of(0)[best] for e in interval]
    assert min(abs(angle_difference(outside.best_phi[0, best], e)) for e in ends) < 1e-12 or np.isclose(
        outside.best_cost[0, best], 0
    )


def test_closest_q_returns_the_reference_when_feasible():
    model = load_model("kuka-iiwa14")
    q = np.array([0.3, -0.8, 0.4, 1.2, -0.5, 0.7, 0.2])
    fk = forward_kinematics(model, q)
    resolution = resolve(model, fk.pose, Objective("closest_q", q=tuple(q)))
    np.testing.assert_allclose(resolution.best_q[0, resolution.best_branch[0]], q, atol=1e-6)


def test_weighted_objective_between_its_terms():
    model = load_model("kuka-iiwa14")
    fk = _random_pose(model, 9)
    target = float(fk.phi[0])
    margin_only = resolve(model, fk.pose)
    phi_only = resolve(model, fk.pose, Objective("closest_phi", phi=target))
    mixed = resolve(model, fk.pose, Objective("weighted", margin_weight=1.0, phi_weight=0.5, phi=target))
    b = mixed.best_branch[0]
    distance = abs(angle_difference(mixed.best_phi[0, b], target))
    assert distance <= abs(angle_difference(margin_only.best_phi[0, margin_only.best_branch[0]], target)) + 1e-9
    assert distance >= abs(angle_difference(phi_only.best_phi[0, phi_only.best_branch[0]], target)) - 1e-9


def test_sequence_gives_a_continuous_motion():
    model = load_model("kuka-iiwa14")
    t = np.linspace(0, 1, 200)[:, None]
    q_path = np.array([0.2, -0.6, 0.3, 1.1, -0.4, 0.6, 0.1]) + t * np.array([0.5, 0.4, -0.3, 0.3, 0.6, -0.4, 0.5])
    poses = forward_kinematics(model, q_path).pose
    resolution = resolve(model, poses, sequence=True)
    chosen = resolution.best_q[np.arange(len(poses)), resolution.best_branch]
    assert len(set(resolution.best_branch.tolist())) == 1
    assert np.abs(angle_difference(chosen[1:], chosen[:-1])).max() < 0.05


def _resolution_with_costs(costs):
    """A one-pose Resolution whose branch costs are ``costs`` (8,) and whose best branch is the kernel's."""
    costs = np.array(costs, dtype=float)[None]
    return Resolution(
        interval_array=np.zeros((1, 8, 1, 2)),
        interval_count=np.isfinite(costs).astype(np.int64),
        best_phi=np.zeros((1, 8)),
        best_q=np.zeros((1, 8, 7)),
        best_cost=costs,
        best_branch=np.array([best_of(costs[0])]),
        reachable=np.array([True]),
        reach_excess=np.zeros(1),
        joint_ever_within=np.ones((1, 7), dtype=bool),
        closest_q=np.zeros((1, 7)),
        closest_phi=np.zeros(1),
        closest_violation=np.zeros(1),
    )


def test_one_tie_rule_for_the_best_and_the_ranked_branches():
    # issue 14: with these costs best_branch was 0 but ranked_branches()[0] was 3 (two rules: a relative
    # tolerance and rounding to 12 decimals); weighted objectives reach such costs.
    inf = np.inf
    resolution = _resolution_with_costs([1000.0000000004, inf, inf, 1000.0, inf, inf, inf, inf])
    assert resolution.best_branch[0] == 0
    assert resolution.ranked_branches(0) == [0, 3]
    # outside the tolerance the lower cost wins; a chain of near-ties ranks against the lowest left each time
    assert _resolution_with_costs([1000.01, inf, inf, 1000.0, inf, inf, inf, inf]).ranked_branches(0) == [3, 0]
    chain = _resolution_with_costs([1.0, 1.0 - 6e-13, 1.0 - 1.2e-12, inf, inf, inf, inf, -2.0])
    assert chain.ranked_branches(0) == [7, 1, 2, 0]
    assert best_of(np.full(8, inf)) == -1


@pytest.mark.parametrize("objective", [Objective(), Objective("closest_phi", phi=0.3)])
def test_best_branch_heads_the_ranking(objective):
    # the kernel's pick (also the reference of a sequence) and the ranking agree on real resolutions
    model = load_model("kuka-iiwa14")
    rng = np.random.default_rng(5)
    poses = forward_kinematics(model, rng.uniform(model.lower, model.upper, (40, 7))).pose
    resolution = resolve(model, poses, objective)
    for row in range(40):
        ranked = resolution.ranked_branches(row)
        assert ranked[:1] == ([int(resolution.best_branch[row])] if resolution.best_branch[row] >= 0 else [])


def test_infeasible_pose_names_the_blocking_joint():
    model = load_model("human-arm-left")
    fk = forward_kinematics(model, np.radians([20, 60, 30, 90, 0, 0, 0]))
    limited = load_model(
        {
            "id": "human-arm-left",
            "limits": [
                [np.radians(lo), np.radians(hi)]
                for lo, hi in [(-40, 130), (0, 180), (-90, 160), (100, 150), (-80, 80), (-70, 80), (-30, 30)]
            ],
        }
    )
    resolution = resolve(limited, fk.pose)
    assert resolution.status == ["infeasible"]
    message = blocking_message(limited, resolution, 0)
    assert "joint 4 (elbow_flexion) limits exclude every phi on every branch" in message
    assert resolution.closest_violation[0] == pytest.approx(np.radians(10) / np.radians(25), rel=1e-6)


def test_unreachable_pose_status():
    model = load_model("human-arm-left")
    pose = np.eye(4)
    pose[0, 3] = 2.0
    assert resolve(model, pose[None]).status == ["unreachable"]


def test_status_of_one_pose_agrees_with_the_list():
    model = load_model("human-arm-left")
    far, limited = np.eye(4), load_model({"id": "human-arm-left", "limits": [[0.0, 0.01]] * 7})
    far[0, 3] = 2.0
    poses = np.stack([forward_kinematics(model, 0.5 * (model.lower + model.upper)).pose[0], far, np.eye(4)])
    poses[2, :3, 3] = [0.2, 0.2, -0.3]
    for arm in (model, limited):
        resolution = resolve(arm, poses)
        assert [resolution.status_of(row) for row in range(3)] == resolution.status
    assert resolve(limited, poses).status == ["infeasible", "unreachable", "infeasible"]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"kind": "closest_phi"},
        {"kind": "closest_q"},
        {"kind": "weighted"},
        {"kind": "weighted", "phi_weight": 1.0},
        {"kind": "closest_q", "q": (0.0,) * 6},
    ],
)
def test_bad_objectives(kwargs):
    with pytest.raises(InvalidInputError):
        Objective(**kwargs)


def test_unlimited_joints_make_every_phi_feasible():
    kuka = load_model("kuka-iiwa14")
    spec = {
        "name": "unlimited iiwa",
        "dh_convention": "standard",
        "tool": {"matrix": kuka.tool.tolist()},
        "joints": [{"name": j.name, "a": j.a, "alpha": j.alpha, "d": j.d} for j in kuka.joints],
    }
    model = load_model(spec)
    fk = forward_kinematics(model, np.array([0.3, -0.8, 0.4, 1.2, -0.5, 0.7, 0.2]))
    resolution = resolve(model, fk.pose)
    for intervals in resolution.intervals_of(0):
        assert intervals == [(-np.pi, np.pi)]


def test_limit_touching_a_stationary_point():
    # theta2 of the human arm is extremal in phi (symmetric about the reference plane): put a limit exactly at
    # its maximum so that the crossing is a double root; membership must still match a fine grid.
    base = load_model("human-arm-left")
    fk = forward_kinematics(base, np.radians([10, 80, 20, 40, 45, 10, 0]))
    phis = np.arange(-np.pi, np.pi, 1e-4)
    sweep = solve_at_phi(base, np.repeat(fk.pose, phis.size, 0), phis)
    peak = float(sweep.q[:, 0, 1].max())
    limits = [[lo, hi] for lo, hi in zip(base.lower, base.upper, strict=True)]
    limits[1] = [0.0, peak]
    limits[6] = [-np.pi, np.pi]  # free the hand roll so that theta2 decides
    limits[4] = [-np.pi, np.pi]
    model = load_model({"id": "human-arm-left", "limits": limits})
    resolution = resolve(model, fk.pose)
    grid = solve_at_phi(model, np.repeat(fk.pose, phis.size, 0), phis)
    inside, near_end = _membership(resolution.intervals_of(0)[0], phis)
    assert not ((inside != grid.within_limits[:, 0]) & ~near_end).any()


KERNEL_MODULES = (
    "swivel.kinematics.angles",
    "swivel.kinematics.rotations",
    "swivel.kinematics.kernels",
    "swivel.kinematics.rotation_kernel",
    "swivel.solvers.closed_form_kernel",
    "swivel.solvers.coupled_kernel",
    "swivel.solvers.wrist_kernel",
    "swivel.solvers.branch_kernel",
    "swivel.solvers.interval_kernel",
    "swivel.solvers.brent_kernel",
    "swivel.solvers.margin_kernel",
    "swivel.solvers.optimise_kernel",
    "swivel.solvers.redundancy_kernel",
    "swivel.trajectories.sampling_kernel",
    "swivel.solvers.numeric.newton_kernel",
)


def test_every_compiled_kernel_releases_the_gil():
    # the service runs solvers in worker threads: a kernel holding the GIL would stall every other request.
    # Inlined helpers are compiled into their callers (which release it); every other kernel must say nogil.
    import importlib

    from numba.core.registry import CPUDispatcher

    from swivel._numba_cache import _KERNELS

    assert sorted(m.removeprefix("swivel.").replace(".", "/") + ".py" for m in KERNEL_MODULES) == sorted(_KERNELS)
    holding = []
    for name in KERNEL_MODULES:
        module = importlib.import_module(name)
        for attribute, value in vars(module).items():
            if isinstance(value, CPUDispatcher) and value.__module__ == name:
                options = value.targetoptions
                if options.get("inline", "never") != "always" and not options.get("nogil"):
                    holding.append(f"{name}.{attribute}")
    assert holding == []
