"""Motion-capture HTTP API on the real server: JSON and uploaded files to an axis or a centre, the mean axis,
segment poses, the /docs examples, and every bad input a 4xx problem."""

import numpy as np
import pytest

from swivel.api.motion_schemas import AxisRequest, CentreRequest, MeanAxisRequest, SegmentPosesRequest
from swivel.motion import MarkerData, synthetic_trial, write_markers
from tests.conftest import Server, assert_problem
from tests.motion_helpers import angle_between, point_line_distance


def _body(trial, method="sara", units="mm", **extra):
    scale = 1e3 if units == "mm" else 1.0
    positions = trial.markers.positions * scale
    return {
        "method": method,
        "units": units,
        "filter": None,
        "proximal": {"markers": positions[:, :4].tolist()},
        "distal": {"markers": positions[:, 4:].tolist()},
        **extra,
    }


def _check_axis(answer, trial, scale):
    points, directions = np.array(answer["axis_lab"]["points"]) * scale, np.array(answer["axis_lab"]["directions"])
    used = slice(answer["frames_used"]["first"] - 1, answer["frames_used"]["last"])
    assert angle_between(directions, trial.truth.direction_lab[used]).max() < 1e-8
    assert point_line_distance(points, trial.truth.point_lab[used], trial.truth.direction_lab[used]).max() < 1e-9


@pytest.mark.parametrize("suspended", [False, True])
def test_axis_through_json_is_exact(client, suspended):
    trial = synthetic_trial("hinge", frames=300, suspended=suspended)
    response = client.post("/v1/motion/axis", json=_body(trial, half_width=40))
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["units"] == "mm" and answer["method"] == "sara" and answer["frames_used"]["count"] == 300
    _check_axis(answer, trial, 1e-3)
    assert len(answer["singular_values"]) == 6 and answer["dispersion"]["d_eff"] < 1e-9
    assert answer["crossings"]["positive"][1] == pytest.approx(40) and answer["effective_cutoff"] is None


def test_centre_through_json_in_metres(client):
    trial = synthetic_trial("ball", frames=300, suspended=True)
    answer = client.post("/v1/motion/centre", json=_body(trial, "score", units="m")).json()
    assert answer["kind"] == "centre" and answer["units"] == "m"
    assert np.linalg.norm(np.array(answer["centre_lab"]) - trial.truth.point_lab, axis=1).max() < 1e-9


@pytest.mark.parametrize("suffix", [".trc", ".c3d"])
def test_axis_and_centre_from_an_uploaded_file(client, tmp_path, suffix):
    trial = synthetic_trial("hinge", frames=300, suspended=True)
    path = tmp_path / f"trial{suffix}"
    write_markers(path, trial.markers, units="mm")
    form = {"proximal": "P1,P2,P3,P4", "distal": "D1, D2, D3, D4", "method": "sara", "filter": "false"}
    with path.open("rb") as handle:
        response = client.post("/v1/motion/axis/file", data=form, files={"file": (path.name, handle)})
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["units"] == "mm"
    if suffix == ".trc":
        _check_axis(answer, trial, 1e-3)
    else:  # float32 coordinates: ~1e-7 rad
        used = slice(0, 300)
        assert angle_between(np.array(answer["axis_lab"]["directions"]), trial.truth.direction_lab[used]).max() < 1e-5
    with path.open("rb") as handle:
        centre = client.post(
            "/v1/motion/centre/file", data={**form, "method": "sara"}, files={"file": (path.name, handle)}
        ).json()
    assert centre["kind"] == "axis"  # a hinge: SARA's rank decision says so


def test_mean_axis_and_segment_poses_examples_answer(client):
    for path, model in (
        ("/v1/motion/axis", AxisRequest),
        ("/v1/motion/centre", CentreRequest),
        ("/v1/motion/mean-axis", MeanAxisRequest),
        ("/v1/motion/segment-poses", SegmentPosesRequest),
    ):
        for example in model.model_json_schema()["examples"]:
            response = client.post(path, json=example)
            assert response.status_code == 200, (path, response.text)
    tilted = client.post(
        "/v1/motion/mean-axis",
        json={
            "axes": [
                {"point": [0, 0, 0], "direction": [np.sin(0.1), np.cos(0.1), 0]},
                {"point": [0, 0, 0], "direction": [np.sin(0.1), -np.cos(0.1), 0]},  # -0.1 rad, sign flipped
            ]
        },
    ).json()
    assert tilted["chi_eff"] == pytest.approx(0.1) and tilted["d_eff"] == pytest.approx(0, abs=1e-12)


def test_segment_poses_of_a_cluster_are_rigid_fits(client):
    trial = synthetic_trial("hinge", frames=20, suspended=True)
    answer = client.post(
        "/v1/motion/segment-poses", json={"units": "m", "markers": trial.markers.positions[:, :4].tolist()}
    ).json()
    rotation = np.array(answer["rotation"])
    np.testing.assert_allclose(np.linalg.det(rotation), 1, atol=1e-12)
    relative = rotation @ rotation[0].T  # the template is the cluster at its first pose
    truth = trial.proximal_rotation @ trial.proximal_rotation[0].T
    np.testing.assert_allclose(relative, truth, atol=1e-12)
    assert max(answer["rms"]) < 1e-12


def _bad(client, path, body, status, kind, match):
    response = client.post(path, json=body)
    problem = assert_problem(response, status, kind)
    assert match in problem["detail"], problem["detail"]


def test_bad_json_inputs_are_named_problems(client):
    trial = synthetic_trial("hinge", frames=100)
    body = _body(trial)
    _bad(client, "/v1/motion/axis", {**body, "method": "magic"}, 422, "validation", "method")
    two = {**body, "proximal": {"markers": (trial.markers.positions[:, :2] * 1e3).tolist()}}
    _bad(client, "/v1/motion/axis", two, 422, "validation", "at least 3 markers")
    p = trial.markers.positions[:, :3] * 1e3
    line = np.stack([p[:, 0], p[:, 1], 2 * p[:, 1] - p[:, 0]], axis=1)
    _bad(client, "/v1/motion/axis", {**body, "distal": {"markers": line.tolist()}}, 422, "validation", "collinear")
    still = synthetic_trial("hinge", frames=100, range_of_motion=0.0)
    _bad(client, "/v1/motion/axis", _body(still), 422, "validation", "not enough relative rotation")
    _bad(client, "/v1/motion/centre", _body(trial, "score"), 422, "validation", "no unique centre")
    ragged = {**body, "distal": {"markers": body["distal"]["markers"][:50]}}
    _bad(client, "/v1/motion/axis", ragged, 422, "validation", "100 and 50 frames")
    nulls = [[[None, None, None]] * 4] * 100
    _bad(client, "/v1/motion/axis", {**body, "proximal": {"markers": nulls}}, 422, "validation", "only 0 frame")
    _bad(client, "/v1/motion/axis", {**body, "filter": {"cutoff": 80}}, 422, "validation", "cutoff must lie")
    _bad(
        client,
        "/v1/motion/mean-axis",
        {"axes": [{"point": [0, 0, 0], "direction": [0, 0, 0]}]},
        422,
        "validation",
        "zero vector",
    )
    _bad(
        client,
        "/v1/motion/mean-axis",
        {"axes": [{"point": [0, 0, 0], "direction": [1, 0, 0]}], "half_width": 4},
        422,
        "validation",
        "parallel to the planes",
    )
    response = client.post(
        "/v1/motion/axis",
        content=b'{"method": "sara", "proximal": {"markers": [[[NaN',
        headers={"content-type": "application/json"},
    )
    assert_problem(response, 400, "malformed-json")


def test_bad_uploads_are_named_problems(client, tmp_path):
    trial = synthetic_trial("hinge", frames=100)
    path = tmp_path / "t.trc"
    write_markers(path, trial.markers)
    form = {"proximal": "P1,P2,P3", "distal": "D1,D2,NOPE", "method": "sara"}
    response = client.post("/v1/motion/axis/file", data=form, files={"file": ("t.trc", path.read_bytes())})
    assert "NOPE not in the trial" in assert_problem(response, 422, "validation")["detail"]
    response = client.post(
        "/v1/motion/axis/file", data={**form, "distal": "D1,D2,D3"}, files={"file": ("x.txt", b"just some text")}
    )
    assert "not a C3D, TRC or Vicon CSV" in assert_problem(response, 422, "validation")["detail"]
    response = client.post(
        "/v1/motion/axis/file", data={**form, "distal": "D1,D2"}, files={"file": ("t.trc", path.read_bytes())}
    )
    assert "at least 3 marker names" in assert_problem(response, 422, "validation")["detail"]
    response = client.post("/v1/motion/axis/file", data={"proximal": "P1,P2,P3"}, files={"file": ("t.trc", b"")})
    assert_problem(response, 422, "validation")


def test_caps_are_413_naming_the_setting(tmp_path):
    server = Server(SWIVEL_MAX_MOTION_FRAMES="50", SWIVEL_MAX_BODY_BYTES="200000")
    try:
        import httpx

        with httpx.Client(base_url=server.url, timeout=30) as http:
            trial = synthetic_trial("hinge", frames=60)
            problem = assert_problem(http.post("/v1/motion/axis", json=_body(trial)), 413, "too-large")
            assert "SWIVEL_MAX_MOTION_FRAMES" in problem["detail"]
            path = tmp_path / "t.trc"
            write_markers(path, MarkerData(trial.markers.names, trial.markers.positions, 100.0))
            form = {"proximal": "P1,P2,P3", "distal": "D1,D2,D3", "method": "sara"}
            response = http.post("/v1/motion/axis/file", data=form, files={"file": ("t.trc", path.read_bytes())})
            assert "SWIVEL_MAX_MOTION_FRAMES" in assert_problem(response, 413, "too-large")["detail"]
            big = synthetic_trial("hinge", frames=1500)
            write_markers(path, big.markers)
            response = http.post("/v1/motion/axis/file", data=form, files={"file": ("t.trc", path.read_bytes())})
            assert "SWIVEL_MAX_BODY_BYTES" in assert_problem(response, 413, "too-large")["detail"]
    finally:
        server.stop()


def test_axis_with_static_templates_in_the_body(client):
    from swivel.motion.synthetic import DISTAL_TEMPLATE, PROXIMAL_TEMPLATE

    trial = synthetic_trial("hinge", frames=200, suspended=True)
    body = _body(trial)
    body["proximal"]["template"] = (PROXIMAL_TEMPLATE * 1e3).tolist()
    body["distal"]["template"] = (DISTAL_TEMPLATE * 1e3).tolist()
    answer = client.post("/v1/motion/axis", json=body).json()
    np.testing.assert_allclose(abs(np.array(answer["axis"]["direction"]) @ trial.truth.direction), 1, atol=1e-12)
    assert (
        point_line_distance(np.array(answer["axis"]["point"]) * 1e-3, trial.truth.point, trial.truth.direction)[0]
        < 1e-9
    )  # in the proximal segment's own frame, since the template is it
    body["distal"]["template"] = body["distal"]["template"][:3]
    assert "shape" in assert_problem(client.post("/v1/motion/axis", json=body), 422, "validation")["detail"]
