"""``POST /v1/viewer/phi-grid`` on the live server: every grid configuration is the API's own exact solution.

Each grid point is what ``POST /v1/ik`` answers at that phi (the same joint values), its hand pose is the target
to 1e-9, FK's phi is the grid's phi, its frames and margins are those of ``POST /v1/fk/frames``, and the feasible
intervals are those of ``POST /v1/ik`` without phi. Bad input is a problem, never a 500.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import angle_difference, assert_problem
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from swivel.viewer.routes import MAX_POINTS

ROUTE = "/v1/viewer/phi-grid"
TOLERANCE = 1e-9
BRANCH = {"shoulder": 1, "elbow": 1, "wrist": 1}


def target_of(client, model: str, q: list[float]) -> list[list[float]]:
    return client.post("/v1/fk", json={"model": model, "q": q}).json()["pose"]["matrix"]


def grid_of(client, model, target, branch=BRANCH, points=None) -> dict:
    body = {"model": model, "pose": {"matrix": target}, "branch": branch}
    if points is not None:
        body["points"] = points
    answer = client.post(ROUTE, json=body)
    assert answer.status_code == 200, answer.text
    return answer.json()


def four_by_four(rows) -> np.ndarray:
    """The answer's top three rows of a transform, completed with 0 0 0 1."""
    rows = np.asarray(rows)
    bottom = np.zeros((*rows.shape[:-2], 1, 4))
    bottom[..., 0, 3] = 1.0
    return np.concatenate([rows, bottom], axis=-2)


@pytest.mark.parametrize("model", ["human-arm-left", "kuka-iiwa14"])
def test_grid_points_are_the_ik_answers_at_their_phi(client, model):
    q0 = [0.4, 1.1, 0.3, 1.2, 0.2, 0.3, 0.1] if model.startswith("human") else [0.3, 0.6, 0.2, -1.1, 0.4, 0.9, 0.1]
    target = target_of(client, model, q0)
    branch = client.post("/v1/ik", json={"model": model, "pose": {"matrix": target}}).json()["solutions"][0]["branch"]
    grid = grid_of(client, model, target, branch, points=360)
    n = 360
    assert grid["branch"] == branch and len(grid["phi"]) == n and grid["step"] == pytest.approx(2 * np.pi / n)
    expected = -np.pi + 2 * np.pi * np.arange(n) / n
    expected[0] = np.pi  # in (-pi, pi], like POST /v1/ik
    np.testing.assert_allclose(grid["phi"], expected, rtol=0, atol=1e-15)
    poses = four_by_four(grid["pose"])
    assert np.abs(poses - np.asarray(target)).max() < TOLERANCE  # every grid point keeps the hand on the target
    assert np.abs(angle_difference(grid["fk_phi"], grid["phi"])).max() < 1e-8
    picks = [0, 1, n // 4, n // 2, 3 * n // 4, n - 1]
    frames = client.post("/v1/fk/frames", json={"model": model, "q": [grid["q"][k] for k in picks]}).json()
    for row, k in enumerate(picks):
        at = client.post(
            "/v1/ik", json={"model": model, "pose": {"matrix": target}, "phi": grid["phi"][k], "respect_limits": False}
        ).json()
        solution = next(s for s in at["solutions"] if s["branch"] == branch)
        assert solution["q"] == grid["q"][k]  # the same joint values as a solve at that phi, bit for bit
        assert solution["within_limits"] == grid["within_limits"][k]
        shown = frames["configurations"][row]
        np.testing.assert_allclose(four_by_four(grid["frames"][k]), shown["frames"], rtol=0, atol=1e-12)
        assert grid["margins"][k] == pytest.approx(shown["margins"], abs=1e-12)
        for name in ("shoulder", "elbow", "wrist", "hand"):
            np.testing.assert_allclose(grid["points"][name][k], shown["points"][name], rtol=0, atol=1e-12)
    free = client.post("/v1/ik", json={"model": model, "pose": {"matrix": target}}).json()
    assert grid["feasible_phi"] == free["feasible_phi"]


def test_smallest_margins_cover_every_branch_and_match_the_feasible_set(client):
    target = target_of(client, "kuka-iiwa14", [0.3, 0.6, 0.2, -1.1, 0.4, 0.9, 0.1])
    grid = grid_of(client, "kuka-iiwa14", target)
    smallest = np.array(grid["min_margin"], dtype=float)
    assert smallest.shape == (8, 720)
    chosen = next(i for i, f in enumerate(grid["feasible_phi"]) if f["branch"] == BRANCH)
    margins = np.array(grid["margins"], dtype=float)
    np.testing.assert_allclose(smallest[chosen], np.nanmin(margins, axis=1), rtol=0, atol=0)
    # inside the limits exactly where the smallest margin is not negative (the iiwa has no coupled limits)
    assert ((smallest[chosen] >= 0) == np.array(grid["within_limits"])).all()
    for branch, entry in enumerate(grid["feasible_phi"]):
        phi = np.array(grid["phi"])
        inside = np.zeros(phi.size, dtype=bool)
        for low, high in entry["intervals"]:
            inside |= (phi > low + 1e-9) & (phi < high - 1e-9)
        assert (smallest[branch][inside] >= -1e-9).all(), entry


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    q=st.lists(st.floats(-1.0, 1.0), min_size=7, max_size=7),
    branch=st.tuples(*[st.sampled_from([1, -1])] * 3),
)
def test_every_grid_point_reaches_the_target(client, q, branch):
    q[3] = 0.4 + abs(q[3])  # a bent elbow: phi is defined
    target = target_of(client, "kuka-iiwa7", q)
    labels = dict(zip(("shoulder", "elbow", "wrist"), branch, strict=True))
    grid = grid_of(client, "kuka-iiwa7", target, labels, points=90)
    assert np.abs(four_by_four(grid["pose"]) - np.asarray(target)).max() < TOLERANCE
    assert np.abs(angle_difference(grid["fk_phi"], grid["phi"])).max() < 1e-8


def test_bad_requests_are_problems(client):
    target = target_of(client, "kuka-iiwa14", [0.3, 0.6, 0.2, -1.1, 0.4, 0.9, 0.1])
    far = [[1, 0, 0, 5.0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    body = {"model": "kuka-iiwa14", "pose": {"matrix": far}, "branch": BRANCH}
    assert "outside the reachable shell" in assert_problem(client.post(ROUTE, json=body), 422, "unreachable")["detail"]
    body = {"model": "kuka-iiwa14", "pose": {"matrix": target}, "branch": BRANCH, "points": MAX_POINTS + 1}
    assert_problem(client.post(ROUTE, json=body), 422, "validation")
    body = {"model": "kuka-iiwa14", "pose": {"matrix": target}, "branch": {"shoulder": 2, "elbow": 1, "wrist": 1}}
    assert_problem(client.post(ROUTE, json=body), 422, "validation")
    body = {"model": "nope", "pose": {"matrix": target}, "branch": BRANCH}
    assert_problem(client.post(ROUTE, json=body), 404, "unknown-model")
    nan = [[float("nan")] * 4] * 3 + [[0, 0, 0, 1]]
    answer = client.post(
        ROUTE,
        content=f'{{"model": "kuka-iiwa14", "pose": {{"matrix": {nan}}}, "branch": {{"shoulder": 1, "elbow": 1,'
        f' "wrist": 1}}}}'.replace("nan", "NaN"),
        headers={"content-type": "application/json"},
    )
    assert 400 <= answer.status_code < 500, answer.text
