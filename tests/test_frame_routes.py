"""POST /v1/fk/frames against the live server: the joint frames agree with /v1/fk, margins follow their definition."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_problem

from swivel import load_model
from swivel.api.frame_routes import MAX_CONFIGURATIONS


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_frames_agree_with_fk(client, model_id):
    model = load_model(model_id)
    rng = np.random.default_rng(7)
    q = rng.uniform(model.lower, model.upper, size=(3, 7))
    answer = client.post("/v1/fk/frames", json={"model": model_id, "q": q.tolist()})
    assert answer.status_code == 200, answer.text
    body = answer.json()
    assert [j["name"] for j in body["joints"]] == model.joint_names
    assert np.allclose(body["base"], model.base) and np.allclose(body["up"], model.up)
    for row, configuration in zip(q, body["configurations"], strict=True):
        fk = client.post("/v1/fk", json={"model": model_id, "q": row.tolist()}).json()
        assert np.abs(np.array(configuration["pose"]) - fk["pose"]["matrix"]).max() < 1e-12
        for name, point in fk["points"].items():
            assert np.abs(np.array(configuration["points"][name]) - point).max() < 1e-12
        assert configuration["phi"] == pytest.approx(fk["phi"], abs=1e-12)
        frames = np.array(configuration["frames"])
        assert frames.shape == (7, 4, 4)
        for frame, expected in zip(frames, model.joint_frames_at(row), strict=True):
            assert np.abs(frame - expected).max() < 1e-12
            assert np.abs(frame[:3, :3].T @ frame[:3, :3] - np.eye(3)).max() < 1e-12
        half = (model.upper - model.lower) / 2
        expected_margins = np.minimum(row - model.lower, model.upper - row) / half
        counted = half < np.pi  # a range of a turn or more (the anatomical arms' axial rotation) has no margin
        margins = configuration["margins"]
        assert [m is None for m in margins] == list(~counted)
        assert np.allclose(np.array(margins, dtype=float)[counted], expected_margins[counted], atol=1e-12)


def test_margins_are_null_for_unlimited_joints_and_negative_outside(client):
    limits = [[-1.0, 1.0]] * 6 + [[-4.0, 4.0]]  # the last joint's range is more than a turn: no margin
    model = {"id": "kuka-iiwa14", "limits": limits}
    body = client.post("/v1/fk/frames", json={"model": model, "q": [[1.5, 0.5, 0, -1, 0, 0.5, 3.0]]}).json()
    margins = body["configurations"][0]["margins"]
    assert margins[0] == pytest.approx(-0.5) and margins[1] == pytest.approx(0.5)
    assert margins[6] is None


def test_bad_requests_are_problems(client):
    q = [[0.0] * 7]
    assert_problem(client.post("/v1/fk/frames", json={"model": "nope", "q": q}), 404, "unknown-model")
    assert_problem(client.post("/v1/fk/frames", json={"model": "kuka-iiwa14", "q": [[0.0] * 6]}), 422, "validation")
    assert_problem(client.post("/v1/fk/frames", json={"model": "kuka-iiwa14", "q": []}), 422, "validation")
    many = q * (MAX_CONFIGURATIONS + 1)
    assert_problem(client.post("/v1/fk/frames", json={"model": "kuka-iiwa14", "q": many}), 422, "validation")
