"""POST /v1/ik/numeric on the real uvicorn server: contract, phi, URDF and inline models, problems for bad input,
unreachable targets and deadlines, and the request examples shown in /docs."""

from __future__ import annotations

import time

import numpy as np
import pytest

from swivel import forward_kinematics, load_model, solve_at_phi
from swivel.models.franka import FRANKA_PANDA_SPEC, franka_panda
from swivel.solvers.numeric.chain import chain_from_model, pose_errors
from swivel.solvers.numeric.urdf import chain_urdf
from tests.conftest import assert_problem

IIWA_Q = [0.3, 0.6, -0.4, -1.2, 0.5, 0.9, 0.2]
URL = "/v1/ik/numeric"


def _iiwa_pose():
    fk = forward_kinematics(load_model("kuka-iiwa14"), np.array(IIWA_Q))
    return fk.pose[0], float(fk.phi[0])


def _check(model, body, pose, tol=1e-6):
    assert body["solutions"], body
    for solution in body["solutions"]:
        assert set(solution) == {
            "q",
            "within_limits",
            "position_error",
            "orientation_error",
            "phi",
            "status",
            "iterations",
            "start",
            "axis_errors",
        }
        assert solution["axis_errors"] is None
        q = np.array(solution["q"])
        assert solution["within_limits"] and np.all(q >= model.lower) and np.all(q <= model.upper)
        position, orientation = pose_errors(forward_kinematics(model, q).pose[0], pose)
        assert position <= tol and orientation <= tol


@pytest.mark.parametrize("method", ["ipopt", "mink"])
def test_contract_and_round_trip(client, method):
    pose, _ = _iiwa_pose()
    q0 = (np.array(IIWA_Q) + 0.2).tolist()
    response = client.post(
        URL, json={"model": "kuka-iiwa14", "pose": {"matrix": pose.tolist()}, "method": method, "q0": q0}
    )
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["method"] == method and body["starts_tried"] >= 1 and body["elapsed"] > 0
    _check(load_model("kuka-iiwa14"), body, pose)


def test_phi_target_and_all(client):
    pose, phi = _iiwa_pose()
    target = phi + 0.3
    body = client.post(
        URL, json={"model": "kuka-iiwa14", "pose": {"matrix": pose.tolist()}, "phi": target, "all": True}
    ).json()
    _check(load_model("kuka-iiwa14"), body, pose)
    # Every closed-form branch inside the limits at that phi is found (they are distinct solutions).
    closed = solve_at_phi(load_model("kuka-iiwa14"), pose[None], np.array([target]))
    assert len(body["solutions"]) >= int(closed.within_limits[0].sum()) >= 1
    for solution in body["solutions"]:
        assert abs(np.angle(np.exp(1j * (solution["phi"] - target)))) <= 1e-6


def test_franka_panda_inline_and_urdf(client):
    model = franka_panda()
    pose = forward_kinematics(model, np.array([0.2, -0.3, 0.1, -2.0, 0.2, 1.9, 0.4])).pose[0]
    body = client.post(URL, json={"model": FRANKA_PANDA_SPEC, "pose": {"matrix": pose.tolist()}}).json()
    _check(model, body, pose)
    urdf = {"urdf": chain_urdf(chain_from_model(model)), "base_link": "base_link", "tip_link": "hand"}
    body = client.post(URL, json={"model": urdf, "pose": {"matrix": pose.tolist()}, "method": "ipopt"}).json()
    _check(model, body, pose)
    assert body["solutions"][0]["phi"] is not None  # a 7-joint chain has a phi, whether DH or URDF describes it
    # The closed-form routes answer the non-SRS Panda with the existing not-srs problem.
    assert_problem(
        client.post("/v1/ik", json={"model": FRANKA_PANDA_SPEC, "pose": {"matrix": pose.tolist()}}), 422, "not-srs"
    )
    # phi has no meaning for a non-SRS chain here either.
    response = client.post(URL, json={"model": FRANKA_PANDA_SPEC, "pose": {"matrix": pose.tolist()}, "phi": 0.0})
    assert_problem(response, 422, "not-srs")


def test_unreachable_gives_the_best_residual(client):
    pose = {"position": [2.0, 0.0, 0.4], "quaternion": [1, 0, 0, 0]}
    for method in ("ipopt", "mink"):
        body = assert_problem(
            client.post(URL, json={"model": "kuka-iiwa14", "pose": pose, "method": method}), 422, "not-converged"
        )
        assert body["best"]["position_error"] > 0.5 and len(body["best"]["q"]) == 7


def test_deadline(client):
    pose = {"position": [1.5, 0.0, 0.4], "quaternion": [1, 0, 0, 0]}
    request = {"model": "kuka-iiwa14", "pose": pose, "max_time": 0.02, "starts": 64}
    # The first numeric request a worker process serves spends ~40 ms before its first start (an open defect, in
    # the README): one request per worker first, so that the timed one measures the deadline, not that.
    for _ in range(2):
        client.post(URL, json=request)
    start = time.monotonic()
    response = client.post(URL, json=request)
    assert time.monotonic() - start < 0.5
    # The client's own max_time ran out: the solve did not converge (a 422), not a server timeout (504).
    body = assert_problem(response, 422, "not-converged")
    assert "max_time" in body["detail"]
    assert body["best"]["position_error"] > 0.1  # the best residual reached before the deadline


@pytest.mark.parametrize(
    ("change", "kind", "fragment"),
    [
        ({"q0": [0.0] * 6}, "validation", "q0 must have 7 values"),
        ({"method": "newton"}, "validation", "method"),
        ({"max_time": 60}, "validation", "max_time"),
        ({"max_time": 0}, "validation", "max_time"),
        ({"weights": {"position": -1}}, "validation", "weights.position"),
        ({"tolerance": {"position": 0}}, "validation", "tolerance.position"),
        ({"method": "mink", "phi": 0.1}, "validation", "ipopt only"),
        ({"method": "mink", "axis_tolerance": {"orientation": [1e-6, 1e-6, None]}}, "validation", "ipopt only"),
        ({"axis_tolerance": {"position": [-1e-3, 1e-3, 1e-3]}}, "validation", "axis_tolerance.position"),
        ({"axis_tolerance": {"orientation": [0, 1e-3, 1e-3]}}, "validation", "axis_tolerance.orientation"),
        ({"axis_tolerance": {"position": [1e-3, 1e-3]}}, "validation", "axis_tolerance.position"),
        ({"axis_tolerance": {"frame": "tool"}}, "validation", "axis_tolerance.frame"),
        ({"axis_tolerance": {"extra": 1}}, "validation", "extra"),
        ({"phi_interval": [1.0, 0.0]}, "validation", "phi_interval"),
        ({"extra": 1}, "validation", "extra"),
        (
            {"model": {"urdf": "<!DOCTYPE x [<!ENTITY a 'b'>]><robot/>", "base_link": "a", "tip_link": "b"}},
            "invalid-model",
            "DOCTYPE",
        ),
        ({"model": "nope"}, "unknown-model", "nope"),
    ],
)
def test_bad_input(client, change, kind, fragment):
    pose, _ = _iiwa_pose()
    body = {"model": "kuka-iiwa14", "pose": {"matrix": pose.tolist()}, **change}
    response = client.post(URL, json=body)
    status = 404 if kind == "unknown-model" else 422
    assert fragment in assert_problem(response, status, kind)["detail"]


def test_nan_is_a_validationassert_problem(client):
    text = '{"model": "kuka-iiwa14", "pose": {"position": [0.5, 0, 0.5], "quaternion": [0, 1, 0, 0]}, "phi": NaN}'
    response = client.post(URL, content=text, headers={"content-type": "application/json"})
    assert_problem(response, 422, "validation")


def test_docs_examples_answer(client):
    schema = client.get("/openapi.json").json()["components"]["schemas"]["NumericIKRequest"]
    assert len(schema["examples"]) == 7
    for example in schema["examples"][:4]:
        response = client.post(URL, json=example)
        assert response.status_code == 200, (example, response.text)
    for example in schema["examples"][4:]:  # mink with a fixed joint and extreme costs, URDF chains: for the fuzzer
        response = client.post(URL, json=example)
        assert response.status_code in (200, 422), (example, response.text)


def test_problem_types_documented(client):
    for kind, status in (("not-converged", 422), ("deadline", 504)):
        assert client.get(f"/problems/{kind}").json()["status"] == status


def test_axis_tolerance_symmetric_tool(client):
    """Any rotation about the tool z axis: each solution's per-axis errors are reported and hold against FK."""
    model = load_model("kuka-iiwa14")
    pose, _ = _iiwa_pose()
    spin = np.eye(4)
    spin[:2, :2] = [[np.cos(1.2), -np.sin(1.2)], [np.sin(1.2), np.cos(1.2)]]
    target = pose @ spin
    boxes = {"position": [1e-6, 1e-6, 1e-6], "orientation": [1e-6, 1e-6, None], "frame": "target"}
    request = {"model": "kuka-iiwa14", "pose": {"matrix": target.tolist()}, "axis_tolerance": boxes}
    response = client.post(URL, json=request)
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["solutions"]
    for solution in body["solutions"]:
        hand = forward_kinematics(model, np.array(solution["q"])).pose[0]
        errors = solution["axis_errors"]
        assert errors["frame"] == "target" and solution["within_limits"]
        position = target[:3, :3].T @ (hand[:3, 3] - target[:3, 3])
        np.testing.assert_allclose(errors["position"], position, atol=1e-12)
        assert np.abs(position).max() <= 1e-6 and np.abs(errors["orientation"][:2]).max() <= 1e-6
        assert hand[:3, 2] @ target[:3, 2] >= np.cos(1.5e-6)  # the z axes agree


def test_axis_tolerance_unreachable_gives_the_best_boxes(client):
    pose = {"position": [2.0, 0.0, 0.4], "quaternion": [1, 0, 0, 0]}
    boxes = {"position": [1e-3, 1e-3, 1e-3], "orientation": [1e-3, 1e-3, 1e-3], "frame": "world"}
    response = client.post(URL, json={"model": "kuka-iiwa14", "pose": pose, "axis_tolerance": boxes, "starts": 3})
    body = assert_problem(response, 422, "not-converged")
    assert "outside the boxes" in body["detail"]
    assert body["best"]["axis_errors"]["frame"] == "world" and abs(body["best"]["axis_errors"]["position"][0]) > 0.5
