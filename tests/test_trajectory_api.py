"""The trajectory endpoints on the live server: contracts, limits, and problem answers."""

import copy

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.api.trajectory_schemas import CartesianTrajectoryRequest, JointTrajectoryRequest
from tests.conftest import assert_problem


def _example(schema):
    return copy.deepcopy(schema.model_config["json_schema_extra"]["examples"][0])


@pytest.mark.parametrize("schema", [JointTrajectoryRequest, CartesianTrajectoryRequest], ids=["joint", "cartesian"])
def test_examples_plan_within_their_limits(client, schema):
    body = _example(schema)
    kind = "joint" if schema is JointTrajectoryRequest else "cartesian"
    response = client.post(f"/v1/trajectories/{kind}", json=body)
    assert response.status_code == 200, response.text
    out = response.json()
    samples = {k: np.array(v) for k, v in out["samples"].items() if v is not None and k != "hand_pose"}
    model = load_model(body["model"])
    assert out["joint_names"] == model.joint_names
    assert samples["t"][0] == 0 and samples["t"][-1] == pytest.approx(out["duration"])
    assert set(out["waypoint_times"]) <= set(samples["t"].tolist())
    limits = body["limits"]
    velocity = limits.get("velocity") or [j.velocity for j in model.joints]
    assert np.all(np.abs(samples["qd"]) <= np.array(velocity) * (1 + 1e-9))
    assert np.all(np.abs(samples["qdd"]) <= np.array(limits["acceleration"]) * (1 + 1e-9))
    assert np.all(np.abs(samples["qddd"]) <= np.array(limits["jerk"]) * (1 + 1e-9))
    assert np.all((samples["q"] >= model.lower - 1e-9) & (samples["q"] <= model.upper + 1e-9))
    if kind == "joint":
        at = np.searchsorted(samples["t"], out["waypoint_times"])
        np.testing.assert_allclose(samples["q"][at], body["waypoints"], atol=1e-9)
        assert out["duration"] < out["stop_and_go_duration"]
    else:
        fk = forward_kinematics(model, samples["q"])
        hand = np.array([p["position"] for p in out["samples"]["hand_pose"]])
        np.testing.assert_allclose(fk.pose[:, :3, 3], hand, atol=1e-6)
        np.testing.assert_allclose(fk.phi, samples["phi"], atol=1e-6)
        np.testing.assert_allclose(hand[[0, -1]], [p["position"] for p in body["poses"]], atol=1e-3)


def test_waypoint_outside_limits_names_waypoint_and_joint(client):
    body = _example(JointTrajectoryRequest)
    body["waypoints"][1][3] = 2.5
    detail = assert_problem(client.post("/v1/trajectories/joint", json=body), 422, "validation")["detail"]
    assert "waypoint 1: joint 4 (A4)" in detail


@pytest.mark.parametrize("bad", [[0, 5, 5, 5, 5, 5, 5], [5, 5, 5], [-1, 5, 5, 5, 5, 5, 5]])
def test_limits_must_be_positive_with_seven_values(client, bad):
    body = _example(JointTrajectoryRequest)
    body["limits"]["acceleration"] = bad
    assert_problem(client.post("/v1/trajectories/joint", json=body), 422, "validation")


@pytest.mark.parametrize(
    "limits",
    [
        {"velocity": [1e-6] * 7, "acceleration": [1] * 7, "jerk": [10] * 7},  # a 14-hour motion
        {"velocity": [1e-300] * 7, "acceleration": [1] * 7, "jerk": [10] * 7},
        {"velocity": [1e308] * 7, "acceleration": [1e308] * 7, "jerk": [1e308] * 7},
    ],
    ids=["slow", "tiny", "huge"],
)
def test_limits_beyond_ruckigs_range_are_refused_clearly(client, limits):
    """These were 500s: ruckig answered a result code its bindings do not know, or a plain error."""
    body = {"model": "kuka-iiwa14", "waypoints": [[0] * 7, [0.5] * 7], "limits": limits}
    response = client.post("/v1/trajectories/joint", json=body)
    assert "ruckig finds no jerk-limited motion" in assert_problem(response, 422, "validation")["detail"]


def test_human_arm_without_velocity_limits_needs_them(client):
    body = _example(CartesianTrajectoryRequest)
    del body["limits"]["velocity"]
    assert (
        "limits.velocity is required"
        in assert_problem(client.post("/v1/trajectories/cartesian", json=body), 422, "validation")["detail"]
    )


def test_unfollowable_path_says_where(client):
    body = _example(CartesianTrajectoryRequest)
    body["poses"][1]["position"] = [1.2, 0.3, 0.0]
    problem = assert_problem(client.post("/v1/trajectories/cartesian", json=body), 422, "path-blocked")
    assert 0 <= problem["fraction"] <= 1 and len(problem["pose"]) == 4
    assert "% of the path" in problem["detail"]


def test_joint_plan_includes_phi_and_hand_pose(client):
    body = _example(JointTrajectoryRequest)
    body["include"] = ["phi", "hand_pose"]
    out = client.post("/v1/trajectories/joint", json=body).json()
    q = np.array(out["samples"]["q"])
    fk = forward_kinematics(load_model(body["model"]), q)
    phi = np.array([np.nan if v is None else v for v in out["samples"]["phi"]])  # null: undefined (straight arm)
    np.testing.assert_allclose(phi, np.where(fk.phi_defined, fk.phi, np.nan), atol=1e-12)
    np.testing.assert_allclose([p["matrix"] for p in out["samples"]["hand_pose"]], fk.pose, atol=1e-12)


def test_examples_in_docs_are_valid_specs():
    import json
    from pathlib import Path

    paths = sorted(Path(__file__).parent.parent.joinpath("docs", "examples").glob("*.json"))
    kinds = {json.loads(path.read_text()).get("type") for path in paths}
    assert kinds == {"joint", "cartesian"}, f"docs/examples must hold a joint and a Cartesian spec, found {kinds}"
    for path in paths:
        spec = json.loads(path.read_text())
        schema = JointTrajectoryRequest if spec.pop("type") == "joint" else CartesianTrajectoryRequest
        schema.model_validate(spec)


def test_joint_duration_option_and_a_too_short_one_is_a_422_with_the_minimum(client):
    body = _example(JointTrajectoryRequest)
    fastest = client.post("/v1/trajectories/joint", json=body).json()
    body["duration"] = 2 * fastest["duration"]
    slow = client.post("/v1/trajectories/joint", json=body)
    assert slow.status_code == 200, slow.text
    out = slow.json()
    assert out["duration"] == pytest.approx(2 * fastest["duration"], rel=1e-12)
    assert out["samples"]["t"][-1] == pytest.approx(out["duration"])
    assert out["minimum_duration"] == pytest.approx(fastest["duration"])
    body["duration"] = 0.5 * fastest["duration"]
    detail = assert_problem(client.post("/v1/trajectories/joint", json=body), 422, "validation")["detail"]
    assert f"shorter than the minimum {fastest['duration']:.6g} s" in detail
