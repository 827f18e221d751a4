"""The API with the anatomical human arms: anatomical pose input, what is wrong, phi validation (served)."""

import numpy as np

from swivel import forward_kinematics, load_model
from tests.conftest import assert_problem

TYPING = {"position": [0.3529, -0.1284, -0.3272], "palm_normal": [0, 0, -1], "fingers": [0.9397, -0.342, 0]}


def test_anatomical_pose_solves_and_matches_the_hand_frame(client):
    body = client.post("/v1/ik", json={"model": "human-arm-left", "pose": TYPING}).json()
    best = body["solutions"][0]
    assert best["within_limits"] and best["limit_margin"] > 0
    pose = forward_kinematics(load_model("human-arm-left"), best["q"]).pose[0]
    np.testing.assert_allclose(pose[:3, 0], TYPING["palm_normal"], atol=2e-4)  # x: palm normal
    np.testing.assert_allclose(pose[:3, 2], TYPING["fingers"], atol=2e-4)  # z: fingers
    np.testing.assert_allclose(pose[:3, 3], TYPING["position"], atol=1e-9)
    mirrored = {k: [v[0], -v[1], v[2]] for k, v in TYPING.items()}
    right = client.post("/v1/ik", json={"model": "human-arm-right", "pose": mirrored}).json()["solutions"][0]
    np.testing.assert_allclose(right["q"], best["q"], atol=1e-7)  # the same angles on the mirrored task


def test_bad_hand_vectors_are_422_saying_which(client):
    skew = {**TYPING, "fingers": [0.6, 0.0, -0.8]}  # 37 deg from the palm normal
    assert (
        "orthogonal"
        in assert_problem(client.post("/v1/ik", json={"model": "human-arm-left", "pose": skew}), 422, "validation")[
            "detail"
        ]
    )
    long = {**TYPING, "palm_normal": [0, 0, -1.1]}
    detail = assert_problem(client.post("/v1/ik", json={"model": "human-arm-left", "pose": long}), 422, "validation")[
        "detail"
    ]
    assert "palm_normal must be a unit vector" in detail
    robot = client.post("/v1/ik", json={"model": "kuka-iiwa14", "pose": TYPING})
    assert "not a human arm" in assert_problem(robot, 422, "validation")["detail"]


def test_fk_reports_the_joints_outside(client):
    body = client.post("/v1/fk", json={"model": "human-arm-left", "q": [10, 80, 0, 0, 0, 0, 0]}).json()
    assert body["within_limits"] is False and "degrees" in body["hint"]
    names = [v["name"] for v in body["outside"]]
    assert names == ["shoulder_plane", "shoulder_elevation", "humeral_rotation"]
    assert body["outside"][0] == {
        "name": "shoulder_plane",
        "joint": 1,
        "value": 10.0,
        "lower": -np.pi / 2,
        "upper": np.radians(130),
    }
    inside = client.post("/v1/fk", json={"model": "human-arm-left", "q": [0, 0.3, 0, 1.5, 0, 0, 0]}).json()
    assert inside["within_limits"] and inside["outside"] == [] and inside["hint"] is None


def test_phi_is_bounded_wrapped_and_explained(client):
    too_big = client.post("/v1/ik", json={"model": "human-arm-left", "pose": TYPING, "phi": 1e6})
    assert "less than or equal to 1000" in assert_problem(too_big, 422, "validation")["detail"]
    at_seven = client.post("/v1/ik", json={"model": "human-arm-left", "pose": TYPING, "phi": 7.0}).json()
    assert at_seven["phi_requested"] == 7.0 and at_seven["solutions"] == []
    assert "no branch is within the joint limits at phi = 0.716815 rad" in at_seven["detail"]
    assert len(at_seven["outside"]) == 8 and all(b["outside"] for b in at_seven["outside"])
    intervals = [i for b in at_seven["feasible_phi"] for i in b["intervals"]]
    assert intervals and all(lo <= hi for lo, hi in intervals)
    inside = (intervals[0][0] + intervals[0][1]) / 2
    solved = client.post("/v1/ik", json={"model": "human-arm-left", "pose": TYPING, "phi": inside + 2 * np.pi}).json()
    assert solved["solutions"] and abs(solved["solutions"][0]["phi"] - inside) < 1e-9
    assert solved["phi_requested"] == inside + 2 * np.pi


def test_inline_coupled_limits_and_model_detail(client):
    detail = client.get("/v1/models/human-arm-left").json()
    assert detail["coupled_limits"][0]["name"] == "humeral_rotation"
    assert detail["joints"][4]["name"] == "forearm_pronation"
    bad = {
        "name": "x",
        "dh_convention": "modified",
        "joints": detail["joints"],
        "coupled_limits": [{"name": "c", "coefficients": [0, 0, 0, 0, 0, 1, 1], "lower": -1, "upper": 1}],
    }
    for j in bad["joints"]:
        j.pop("velocity", None)
    answer = client.post(
        "/v1/ik", json={"model": bad, "pose": {"position": [0.3, 0, -0.3], "quaternion": [1, 0, 0, 0]}}
    )
    assert "joints 1 and 3 or on joints 5 and 7" in assert_problem(answer, 422, "invalid-model")["detail"]
