"""POST /v1/joint-angles and the OpenSim model routes, on the live server."""

import numpy as np
import pytest

from swivel import load_model
from swivel.anatomy import ISB_NAMES, MOBL_NAMES, anatomical_angles
from swivel.osim import MARKER_NAMES, marker_trajectories
from tests.conftest import assert_problem
from tests.osim_worker import ask

Q_DEG = [10, 80, 20, 40, 45, 10, 0]


def test_joint_angles_of_one_and_many_configurations(client):
    arm = load_model("human-arm-left")
    expected = anatomical_angles(arm, np.radians(Q_DEG))
    body = client.post("/v1/joint-angles", json={"model": "human-arm-left", "q": np.radians(Q_DEG).tolist()}).json()
    assert body["side"] == "left" and body["degrees"] is False
    (configuration,) = body["configurations"]
    assert list(configuration["isb"]) == list(ISB_NAMES) and list(configuration["mobl_arms"]) == list(MOBL_NAMES)
    np.testing.assert_allclose(list(configuration["isb"].values()), expected.isb[0], atol=1e-12)
    np.testing.assert_allclose(list(configuration["mobl_arms"].values()), expected.mobl_arms[0], atol=1e-12)
    assert configuration["singular"] == [] and "inverse" not in configuration
    many = client.post(
        "/v1/joint-angles", json={"model": "human-arm-left", "qs": [Q_DEG, [0] * 7], "degrees": True}
    ).json()
    first, hanging = many["configurations"]
    np.testing.assert_allclose(list(first["isb"].values()), np.degrees(expected.isb[0]), atol=1e-9)
    # The anatomical arms' joints are the ISB angles; MoBL-ARMS shoulder_rot is theta1 + theta3 (10 + 20).
    assert first["isb"]["plane_of_elevation"] == pytest.approx(10) and first["mobl_arms"][
        "shoulder_rot"
    ] == pytest.approx(30)
    assert hanging["isb"]["elevation"] == pytest.approx(0) and hanging["isb"]["pronation"] == pytest.approx(0)
    assert set(hanging["singular"]) == {"shoulder", "elbow"}


def test_the_inverse_returns_the_configuration(client):
    forward = client.post("/v1/joint-angles", json={"model": "human-arm-left", "q": Q_DEG, "degrees": True}).json()
    mobl = forward["configurations"][0]["mobl_arms"]
    back = client.post("/v1/joint-angles", json={"model": "human-arm-left", "mobl_arms": mobl, "degrees": True}).json()
    (configuration,) = back["configurations"]
    np.testing.assert_allclose(configuration["q"], Q_DEG, atol=1e-9)
    assert configuration["inverse"]["position_residual"] < 1e-12 and configuration["inverse"]["within_limits"]
    isb = forward["configurations"][0]["isb"]
    again = client.post("/v1/joint-angles", json={"model": "human-arm-left", "isb": isb, "degrees": True}).json()
    np.testing.assert_allclose(again["configurations"][0]["q"], Q_DEG, atol=1e-9)


def test_joint_angles_bad_input(client):
    q = [0.0] * 7
    body = assert_problem(client.post("/v1/joint-angles", json={"model": "kuka-iiwa14", "q": q}), 422, "validation")
    assert "side" in body["detail"]
    assert client.post("/v1/joint-angles", json={"model": "kuka-iiwa14", "q": q, "side": "right"}).status_code == 200
    assert_problem(client.post("/v1/joint-angles", json={"model": "human-arm-left"}), 422, "validation")
    both = {"model": "human-arm-left", "q": q, "qs": [q]}
    assert "exactly one" in assert_problem(client.post("/v1/joint-angles", json=both), 422, "validation")["detail"]
    assert_problem(client.post("/v1/joint-angles", json={"model": "human-arm-left", "q": [0] * 6}), 422, "validation")
    assert_problem(client.post("/v1/joint-angles", json={"model": "nope", "q": q}), 404, "unknown-model")
    too_many = {"model": "human-arm-left", "qs": [q] * 10_001}
    assert_problem(client.post("/v1/joint-angles", json=too_many), 413, "too-large")


def _check_markers(text, arm, tmp_path):
    path = tmp_path / "model.osim"
    path.write_text(text)
    q = np.random.default_rng(5).uniform(arm.lower, arm.upper, size=(3, 7))
    answer = ask("markers", {"osim": str(path), "q": q.tolist(), "markers": MARKER_NAMES}, tmp_path)
    np.testing.assert_allclose(answer["markers"], marker_trajectories(arm, q), rtol=0, atol=1e-9)


def test_osim_of_a_builtin_and_of_an_inline_model(client, tmp_path):
    response = client.get("/v1/models/human-arm-right/osim")
    assert response.status_code == 200 and response.headers["content-type"].startswith("application/xml")
    assert 'filename="human-arm-right.osim"' in response.headers["content-disposition"]
    _check_markers(response.text, load_model("human-arm-right"), tmp_path)
    assert "<clamped>true</clamped>" in client.get("/v1/models/kuka-iiwa7/osim?clamped=true").text
    assert_problem(client.get("/v1/models/nope/osim"), 404, "unknown-model")
    spec = {"id": "human-arm-left", "height": 1.62}
    response = client.post("/v1/models/osim", json={"model": spec})
    assert response.status_code == 200
    _check_markers(response.text, load_model(spec), tmp_path)
    assert_problem(
        client.post("/v1/models/osim", json={"model": {"id": "kuka-iiwa14", "height": 2}}), 422, "invalid-model"
    )
