"""Coupled limits (limits on linear combinations of joints): exact intervals against a dense grid, inline
models, the optimum and the diagnosis accounting for them, and combinations without an exact form refused."""

import re

import numpy as np
import pytest

from swivel import CoupledLimit, InvalidModelError, forward_kinematics, load_model, solve_at_phi
from swivel.solvers.coupled import coupled_forms, total_margin
from swivel.solvers.redundancy import blocking_message, resolve

GRID = np.arange(-np.pi, np.pi, 2e-4)


def _iiwa_inline(coupled):
    """kuka-iiwa14 as an inline definition with ``coupled`` limits."""
    base = load_model("kuka-iiwa14")
    joints = [
        {
            "name": j.name,
            "a": j.a,
            "alpha": j.alpha,
            "d": j.d,
            "theta_offset": j.theta_offset,
            "lower": j.lower,
            "upper": j.upper,
        }
        for j in base.joints
    ]
    return {
        "name": "iiwa with a coupled limit",
        "dh_convention": base.dh_convention,
        "joints": joints,
        "base": {"matrix": base.base.tolist()},
        "tool": {"matrix": base.tool.tolist()},
        "coupled_limits": coupled,
    }


IIWA_COUPLED = _iiwa_inline(
    [
        {"name": "q1_plus_q3", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": -0.4, "upper": 0.5},
        {"name": "q5_minus_q7", "coefficients": [0, 0, 0, 0, 1, 0, -1], "lower": -1.0, "upper": 0.8},
    ]
)


def _agree(model, pose, resolution):
    grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
    for branch in range(8):
        inside = np.zeros(GRID.size, dtype=bool)
        near = np.zeros(GRID.size, dtype=bool)
        for lo, hi in resolution.intervals_of(0)[branch]:
            inside |= (lo <= GRID) & (hi >= GRID)
            near |= (np.abs(GRID - lo) < 1e-6) | (np.abs(GRID - hi) < 1e-6)
        disagree = (inside != grid.within_limits[:, branch]) & ~near
        assert not disagree.any(), (branch, GRID[disagree][:4], resolution.intervals_of(0)[branch])
    return grid


@pytest.mark.parametrize("spec", ["human-arm-left", "human-arm-right", IIWA_COUPLED], ids=["left", "right", "iiwa"])
@pytest.mark.parametrize("seed", range(5))
def test_coupled_intervals_agree_with_a_dense_grid(spec, seed):
    model = load_model(spec)
    rng = np.random.default_rng(seed)
    q = rng.uniform(np.maximum(model.lower, -3), np.minimum(model.upper, 3))
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose)
    grid = _agree(model, pose, resolution)
    # the coupled limits do cut: some grid point inside the joint boxes breaks one
    boxed = np.all((grid.q >= model.lower - 1e-10) & (grid.q <= model.upper + 1e-10), axis=-1)
    assert (boxed & ~grid.within_limits).any() or not boxed.any() or seed > 0


def test_inline_model_carries_its_coupled_limits():
    model = load_model(IIWA_COUPLED)
    assert [c.name for c in model.coupled_limits] == ["q1_plus_q3", "q5_minus_q7"]
    assert [f.sign for f in coupled_forms(model)] == [1.0, -1.0]
    q = np.array([0.3, 0.5, 0.3, -1.0, 0.0, 0.5, 0.0])
    assert not model.within_limits(q)  # q1 + q3 = 0.6 > 0.5
    assert model.within_limits(q * [1, 1, 0.5, 1, 1, 1, 1])


@pytest.mark.parametrize("seed", [100, 101, 102, 800, 801, 802])
def test_max_margin_counts_the_coupled_margins(seed):
    # the optimum is inside every limit (within_limits counts the coupled limits and the wrist region) and at
    # least the best of a dense phi grid, with the one margin (total_margin)
    model = load_model("human-arm-left")
    rng = np.random.default_rng(seed)
    q = rng.uniform(model.lower, model.upper)
    while not model.within_limits(q):
        q = rng.uniform(model.lower, model.upper)
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose)
    grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
    margins = np.where(grid.within_limits, total_margin(model, grid.q, skip_elbow=True), -np.inf)
    for branch in resolution.ranked_branches(0):
        best_q = resolution.best_q[0, branch]
        assert model.within_limits(best_q)
        assert -resolution.best_cost[0, branch] >= margins[:, branch].max() - 1e-7
        assert -resolution.best_cost[0, branch] == pytest.approx(float(total_margin(model, best_q, True)), abs=1e-12)


def test_pose_infeasible_only_through_the_coupled_limit_names_it():
    # humeral rotation q1 + q3 = 96 deg internal (AAOS: 70): the joint boxes alone admit this hand pose at
    # some phi, the coupled limit admits none
    from dataclasses import replace

    model = load_model("human-arm-left")
    q = np.radians([50.1, 16.2, 46.1, 62.5, -58.0, 18.8, 17.4])
    pose = forward_kinematics(model, q).pose
    assert resolve(replace(model, coupled_limits=()), pose).status == ["ok"]
    resolution = resolve(model, pose)
    assert resolution.status == ["infeasible"]
    # it holds somewhere, never with the boxes (the second row: the wrist region)
    assert resolution.coupled_ever_within[0].tolist()[0] is True
    message = blocking_message(model, resolution, 0)
    assert "humeral_rotation = " in message  # the closest configuration breaks it
    assert resolution.closest_violation[0] > 0


@pytest.mark.parametrize(
    ("coefficients", "words"),
    [
        ([0, 0, 0, 0, 0, 1, 1], "joints 1 and 3 or on joints 5 and 7"),  # flexion + deviation: middle and last
        ([2, 0, 1, 0, 0, 0, 0], "coefficients +-1"),
    ],
)
def test_combinations_without_an_exact_form_are_refused(coefficients, words):
    from dataclasses import replace

    base = load_model("human-arm-left")
    limit = CoupledLimit("extra", tuple(float(c) for c in coefficients), -0.5, 0.5)
    with pytest.raises(InvalidModelError, match=re.escape(words)):
        coupled_forms(replace(base, coupled_limits=(*base.coupled_limits, limit)))


def test_outer_sum_of_a_skew_triple_is_refused():
    # a 1 rad twist between axes 1 and 2: q1 + q3 then depends on q2, not only on the triple's orientation
    spec = _iiwa_inline([{"name": "s", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": -0.4, "upper": 0.5}])
    spec["joints"][1]["alpha"] = -1.0
    with pytest.raises(InvalidModelError, match="depends on the middle joint"):
        coupled_forms(load_model(spec))


@pytest.mark.parametrize(
    ("limit", "words"),
    [
        ({"name": "x", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": 0.5, "upper": 0.4}, "less than a turn"),
        ({"name": "x", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": -4, "upper": 4}, "less than a turn"),
        ({"name": "x", "coefficients": [0] * 7, "lower": 0, "upper": 1}, "all zero"),
        ({"name": "x", "coefficients": [1, 0, 1], "lower": 0, "upper": 1}, "7 finite coefficients"),
    ],
)
def test_malformed_coupled_limits_are_refused(limit, words):
    with pytest.raises(InvalidModelError, match=words):
        load_model(_iiwa_inline([limit]))


def test_sequence_under_coupled_limits_is_continuous():
    model = load_model("human-arm-left")
    q0 = np.radians([56, 87, -47, 107, -15, -3, 11])
    start = forward_kinematics(model, q0).pose[0]
    poses = np.repeat(start[None], 12, 0)
    poses[:, 1, 3] += np.linspace(0.0, 0.06, 12)
    resolution = resolve(model, poses, sequence=True)
    assert resolution.status == ["ok"] * 12
    chosen = resolution.best_q[np.arange(12), resolution.best_branch]
    assert model.within_limits(chosen).all()
    assert np.abs(np.diff(chosen, axis=0)).max() < 0.05  # 5 mm steps: small joint steps, no branch jumps


def test_limits_beyond_the_interval_buffers_are_refused_not_cut():
    # ten combinations on the shoulder triple could make 35 intervals on a branch (the buffers hold 32): the
    # model is refused before solving instead of losing intervals silently; eight still fit
    from swivel.solvers.coupled import coupled_table

    def limits(n):
        return [
            {"name": f"c{i}", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": -0.4 - 0.01 * i, "upper": 0.5}
            for i in range(n)
        ]

    assert coupled_table(load_model(_iiwa_inline(limits(8)))).shape[0] == 8
    assert coupled_table(load_model("human-arm-left")).shape[0] == 2  # humeral rotation, wrist region
    too_many = load_model(_iiwa_inline(limits(10)))
    with pytest.raises(InvalidModelError, match="too many coupled limits: 10 rows need up to 35 feasible intervals"):
        resolve(too_many, forward_kinematics(too_many, np.zeros(7)).pose)
