"""The wrist region (quarter-ellipse cones of the forearm axis seen from the hand): its predicate against an
independent one from FK, the AAOS ranges on its axes, exact intervals against a dense grid refined to 1e-9,
the max-margin optimum, the infeasible wrist postures it names, inline models, the mirror, the quartic."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import InvalidModelError, forward_kinematics, load_model, solve_at_phi
from swivel.kinematics.limit_check import violations
from swivel.solvers.redundancy import resolve
from swivel.solvers.wrist import region_margins, region_within
from swivel.solvers.wrist_kernel import quartic_real_roots

LEFT, RIGHT = load_model("human-arm-left"), load_model("human-arm-right")
#: AAOS [deg]: flexion 80, extension 70, ulnar deviation 30, radial deviation 20 (q6 +, q6 -, q7 +, q7 -).
FLEX, EXT, ULNAR, RADIAL = 80.0, 70.0, 30.0, 20.0
GRID = np.arange(-np.pi, np.pi, 2e-4)


def _forearm_axis_in_hand(model, q):
    """The axis of joint 5 in joint frame 7, from the FK joint frames (independent of the kernels)."""
    frames = model.joint_frames_at(q)
    return frames[6, :3, :3].T @ frames[4, :3, 2]


def _reference_frame(model):
    """Region frame by central differences of the FK direction at q6 = q7 = 0: z neutral, x along +q6, y +q7
    (accurate to ~1e-10)."""
    q, h = np.zeros(7), 1e-5
    z = _forearm_axis_in_hand(model, q)
    x = _forearm_axis_in_hand(model, q + h * np.eye(7)[5]) - _forearm_axis_in_hand(model, q - h * np.eye(7)[5])
    y = _forearm_axis_in_hand(model, q + h * np.eye(7)[6]) - _forearm_axis_in_hand(model, q - h * np.eye(7)[6])
    return np.stack([x / np.linalg.norm(x), y / np.linalg.norm(y), z])


def _reference_inside(model, q):
    """The region predicate of the issue: (x / tan F)^2 + (y / tan D)^2 <= z^2 with z > 0; also the form's
    value (its distance from the boundary)."""
    x, y, z = _reference_frame(model) @ _forearm_axis_in_hand(model, q)
    f = np.radians(FLEX if x >= 0 else EXT)
    d = np.radians(ULNAR if y >= 0 else RADIAL)
    value = (x / np.tan(f)) ** 2 + (y / np.tan(d)) ** 2 - z**2
    return bool(value <= 0 and z > 0), value


def _in_box(model):
    lower, upper = np.maximum(model.lower, -3.0), np.minimum(model.upper, 3.0)
    return st.lists(st.floats(0.0, 1.0), min_size=7, max_size=7).map(lambda u: lower + np.asarray(u) * (upper - lower))


@settings(max_examples=150, deadline=None)
@given(q=_in_box(LEFT), side=st.sampled_from(["left", "right"]))
def test_region_predicate_agrees_with_the_fk_direction(q, side):
    model = LEFT if side == "left" else RIGHT
    inside, value = _reference_inside(model, q)
    if abs(value) > 1e-7:
        assert bool(region_within(model, q)) == inside
        assert (region_margins(model, q) > 0) == inside


@pytest.mark.parametrize(
    ("joint", "bound_deg"), [(5, FLEX), (5, -EXT), (6, ULNAR), (6, -RADIAL)], ids=["flex", "ext", "ulnar", "radial"]
)
def test_on_the_axes_the_region_is_the_aaos_range(joint, bound_deg):
    for fraction in (0.0, 0.25, 0.5, 0.9, 1.0, 1.05):
        q = np.zeros(7)
        q[joint] = np.radians(bound_deg * fraction)
        # the margin is the angle over its range: 1 - f / F
        assert region_margins(LEFT, q) == pytest.approx(1.0 - fraction, abs=1e-12)
    q = np.zeros(7)
    q[joint] = np.radians(bound_deg)
    assert region_within(LEFT, q, tolerance=1e-12)  # a pure flexion of 80 deg is on the boundary


def test_combined_flexion_and_ulnar_deviation_inside_the_box_outside_the_region_is_refused():
    q = np.radians([40.0, 30.0, 0.0, 90.0, 0.0, 70.0, 28.0])  # inside the q6, q7 box (80, 30)
    assert np.all((q >= LEFT.lower) & (q <= LEFT.upper))
    assert not _reference_inside(LEFT, q)[0]
    assert not LEFT.within_limits(q)
    assert [v.name for v in violations(LEFT, q)] == ["wrist_region"]
    fk = forward_kinematics(LEFT, q)
    phi = float(fk.phi[0])
    # at this configuration's own swivel angle no branch is inside the limits; with the box only one is
    at_phi = solve_at_phi(LEFT, fk.pose, np.array([phi]))
    assert not at_phi.within_limits.any()
    assert solve_at_phi(replace(LEFT, wrist_region=None), fk.pose, np.array([phi])).within_limits.any()
    # and the exact feasible intervals leave this phi out, on every branch
    for branch in resolve(LEFT, fk.pose).intervals_of(0):
        assert not any(lo - 1e-9 <= phi <= hi + 1e-9 for lo, hi in branch)


def _crossings(model, pose, branch, inside):
    """The phi where the grid's membership changes, refined by bisection on the exact predicate to 1e-12."""
    out = []
    for k in np.flatnonzero(inside[1:] != inside[:-1]):
        lo, hi, state = GRID[k], GRID[k + 1], inside[k]
        while hi - lo > 1e-12:
            mid = 0.5 * (lo + hi)
            if bool(solve_at_phi(model, pose, np.array([mid])).within_limits[0, branch]) == state:
                lo = mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi))
    return np.array(out)


@pytest.mark.parametrize("model", [LEFT, RIGHT], ids=["left", "right"])
@pytest.mark.parametrize("seed", range(4))
def test_intervals_equal_a_refined_dense_grid(model, seed):
    rng = np.random.default_rng(700 + seed)
    q = rng.uniform(model.lower, model.upper)
    q[5:7] = np.radians([60.0, 18.0]) * rng.choice([-1, 1], 2) * [0.9 if rng.random() < 0.5 else 1.1, 1.0]
    pose = forward_kinematics(model, q).pose
    resolution = resolve(model, pose)
    grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
    for branch in range(8):
        inside = grid.within_limits[:, branch]
        ends = np.sort([e for lo, hi in resolution.intervals_of(0)[branch] for e in (lo, hi) if -np.pi < e < np.pi])
        found = _crossings(model, pose, branch, inside)
        assert found.size == ends.size, (branch, found, ends)
        assert np.max(np.abs(found - ends), initial=0.0) < 1e-9


def test_the_wrist_region_does_cut_intervals():
    """Some pose whose feasible set the region narrows compared with the box alone."""
    boxed = replace(LEFT, wrist_region=None)
    rng = np.random.default_rng(5)
    narrowed = 0
    for _ in range(20):
        q = rng.uniform(LEFT.lower, LEFT.upper)
        q[5:7] = np.radians([65.0, 22.0])
        pose = forward_kinematics(LEFT, q).pose
        width = sum(hi - lo for row in resolve(LEFT, pose).intervals_of(0) for lo, hi in row)
        width_box = sum(hi - lo for row in resolve(boxed, pose).intervals_of(0) for lo, hi in row)
        narrowed += width < width_box - 1e-6
    assert narrowed > 0


@settings(max_examples=60, deadline=None)
@given(q=_in_box(LEFT))
def test_mirror_identity_holds_with_the_region(q):
    assert region_margins(RIGHT, q) == pytest.approx(region_margins(LEFT, q), abs=1e-12)
    assert bool(RIGHT.within_limits(q)) == bool(LEFT.within_limits(q))


def _inline_iiwa_with_region():
    base = load_model("kuka-iiwa14")
    joints = [
        {"name": j.name, "a": j.a, "alpha": j.alpha, "d": j.d, "theta_offset": j.theta_offset}
        | {"lower": j.lower, "upper": j.upper}
        for j in base.joints
    ]
    joints[5]["theta_offset"] = np.pi / 2  # at q6 = 0 joints 5, 6, 7 mutually perpendicular: a "straight" wrist
    return {
        "name": "iiwa with a wrist region",
        "dh_convention": base.dh_convention,
        "joints": joints,
        "base": {"matrix": base.base.tolist()},
        "tool": {"matrix": base.tool.tolist()},
        "wrist_region": {"name": "tilt", "flexion": [-1.2, 1.0], "deviation": [-0.5, 0.7]},
    }


def test_inline_model_declares_a_wrist_region_and_its_intervals_are_exact():
    model = load_model(_inline_iiwa_with_region())
    assert model.wrist_region is not None and model.wrist_region.name == "tilt"
    q = np.array([0.2, 0.4, -0.3, -1.2, 0.5, 0.9, 0.6])  # q6, q7 within their own boxes, outside the region
    assert not model.within_limits(q)
    assert model.within_limits(q * [1, 1, 1, 1, 1, 0.3, 0.3])
    rng = np.random.default_rng(3)
    for _ in range(2):
        q = rng.uniform(np.maximum(model.lower, -2), np.minimum(model.upper, 2))
        pose = forward_kinematics(model, q).pose
        resolution = resolve(model, pose)
        grid = solve_at_phi(model, np.repeat(pose, GRID.size, 0), GRID)
        for branch in range(8):
            inside = np.zeros(GRID.size, dtype=bool)
            for lo, hi in resolution.intervals_of(0)[branch]:
                inside |= ((lo <= GRID) & (hi >= GRID)) | ((lo <= GRID + 2 * np.pi) & (hi >= GRID + 2 * np.pi))
            disagree = inside != grid.within_limits[:, branch]
            assert disagree.sum() <= 2 * len(resolution.intervals_of(0)[branch])  # only at the ends


def test_a_region_on_a_wrist_it_does_not_fit_is_refused():
    spec = _inline_iiwa_with_region()
    spec["joints"][5]["theta_offset"] = 0.0  # the iiwa's own zero: joint 7 along joint 5 at q6 = 0
    model = load_model(spec)
    with pytest.raises(InvalidModelError, match="perpendicular"):
        resolve(model, forward_kinematics(model, np.zeros(7)).pose)


@pytest.mark.parametrize("bad", [[-1.2, 1.6], [0.1, 1.0], [-1.2, 0.0]])
def test_region_bounds_outside_a_quarter_turn_are_refused(bad):
    spec = _inline_iiwa_with_region()
    spec["wrist_region"]["flexion"] = bad
    with pytest.raises(InvalidModelError, match="flexion"):
        load_model(spec)


@settings(max_examples=200, deadline=None)
@given(
    roots=st.lists(st.floats(-50, 50), min_size=4, max_size=4),
    lead=st.floats(0.01, 100) | st.floats(-100, -0.01),
)
def test_quartic_roots_are_the_real_roots(roots, lead):
    r = np.sort(roots)
    coefficients = lead * np.poly(r)[::-1]  # c[i]: of t^i
    out, scratch = np.empty(4), np.empty((9, 8))
    n = quartic_real_roots(np.ascontiguousarray(coefficients), out, scratch)
    found = np.sort(out[:n])
    # every simple root is found (a double root is a tangency, no sign change: it may be missed, harmlessly,
    # as the arcs on either side are classified the same); nothing else is
    for root in r:
        if np.sum(np.abs(r - root) < 1e-3) == 1:
            assert np.min(np.abs(found - root)) < 1e-8 * max(1.0, abs(root))
    for value in found:  # a root to round-off (a multiple root is found only to its conditioning)
        size = np.polyval(np.abs(coefficients[::-1]), max(1.0, abs(value)))
        assert abs(np.polyval(coefficients[::-1], value)) <= 1e-12 * size


def test_the_api_takes_an_inline_wrist_region_and_refuses_a_bad_one(client):
    spec = _inline_iiwa_with_region()
    q = [0.2, 0.4, -0.3, -1.2, 0.5, 0.9, 0.6]  # outside the region, inside the boxes
    body = client.post("/v1/fk", json={"model": spec, "q": q}).json()
    assert body["within_limits"] is False
    assert [v["name"] for v in body["outside"]] == ["tilt"]
    spec["wrist_region"]["flexion"] = [0.1, 1.0]
    response = client.post("/v1/fk", json={"model": spec, "q": q})
    assert response.status_code == 422
    assert "flexion" in response.json()["detail"]


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-1.6, 1.6), min_size=2, max_size=2),
    st.sampled_from([0.0, 0.05, 0.3]),
    st.sampled_from(["human-arm-left", "human-arm-right"]),
)
def test_the_numpy_predicate_agrees_with_the_compiled_margin(wrist, tolerance, model_id):
    # kinematics' region_inside (scaled ranges) and the kernels' margin (1 - s*) are one definition
    model = LEFT if model_id == "human-arm-left" else RIGHT
    q = np.zeros(7)
    q[5:7] = wrist
    margin = float(region_margins(model, q))
    if abs(margin + tolerance) > 1e-9:  # away from the boundary, where round-off may decide either way
        assert bool(region_within(model, q, tolerance)) == (margin >= -tolerance)


def test_the_model_answer_lists_the_wrist_region(client):
    left = client.get("/v1/models/human-arm-left").json()["wrist_region"]
    assert left["name"] == "wrist_region"
    np.testing.assert_allclose(np.degrees(left["flexion"]), [-EXT, FLEX], atol=1e-9)
    np.testing.assert_allclose(np.degrees(left["deviation"]), [-RADIAL, ULNAR], atol=1e-9)
    assert client.get("/v1/models/human-arm-right").json()["wrist_region"] == left  # the same anatomical angles
    assert client.get("/v1/models/kuka-iiwa14").json()["wrist_region"] is None
