"""/v1/ik/batch in its three body formats (JSON, NDJSON, .npy), in and out: the same answers, and clear refusals."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient

from swivel.service import create_app
from swivel.service.settings import Settings
from tests.conftest import assert_problem

POSES = [
    {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]},
    {"position": [0.5, 0.15, 0.45], "quaternion": [0, 1, 0, 0]},
    {"position": [3.0, 0.0, 0.0], "quaternion": [1, 0, 0, 0]},  # out of reach
]
NDJSON, NPY = "application/x-ndjson", "application/x-npy"


@pytest.fixture(scope="module")
def client():
    """The app in-process (no worker processes: the batch route runs in the server process anyway)."""
    app = create_app(Settings(worker_processes=0, max_batch_poses=100, access_log=False))
    app.state.ready = True  # the kernels compile on first use here instead of at start-up
    return TestClient(app)


def _ndjson(*values: object) -> bytes:
    return "".join(json.dumps(v) + "\n" for v in values).encode()


def _npy(array: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array)
    return buffer.getvalue()


def _rows() -> np.ndarray:
    return np.array([p["position"] + p["quaternion"] for p in POSES], dtype=float)


@pytest.fixture(scope="module")
def json_answer(client):
    response = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": POSES})
    assert response.status_code == 200, response.text
    return response.json()["results"]


def test_ndjson_request_gives_the_json_answer(client, json_answer):
    body = _ndjson({"model": "kuka-iiwa14"}, *POSES)
    response = client.post("/v1/ik/batch", content=body, headers={"content-type": NDJSON})
    assert response.status_code == 200, response.text
    assert response.json()["results"] == json_answer
    assert [r["status"] for r in json_answer] == ["ok", "ok", "unreachable"]


def test_ndjson_answer_is_one_result_per_line(client, json_answer):
    body = {"model": "kuka-iiwa14", "poses": POSES}
    response = client.post("/v1/ik/batch", json=body, headers={"accept": NDJSON})
    assert response.status_code == 200 and response.headers["content-type"].startswith(NDJSON)
    lines = [json.loads(line) for line in response.text.splitlines()]
    assert lines == [{k: v for k, v in r.items() if v is not None} for r in json_answer]


@pytest.mark.parametrize("form", ["rows", "matrices"])
def test_npy_request_and_answer_match_json(client, json_answer, form):
    from swivel.kinematics.pose import poses_from_positions_quaternions

    rows = _rows()
    array = rows if form == "rows" else poses_from_positions_quaternions(rows[:, :3], rows[:, 3:])
    response = client.post(
        "/v1/ik/batch?model=kuka-iiwa14", content=_npy(array), headers={"content-type": NPY, "accept": NPY}
    )
    assert response.status_code == 200, response.text
    answer = np.load(io.BytesIO(response.content), allow_pickle=False)
    assert list(answer["status"]) == [r["status"] for r in json_answer]
    for record, result in zip(answer, json_answer, strict=True):
        if result["status"] != "ok":
            assert np.isnan(record["q"]).all()
            continue
        solution = result["solution"]
        np.testing.assert_allclose(record["q"], solution["q"], atol=1e-9)
        assert record["phi"] == pytest.approx(solution["phi"], abs=1e-9)
        assert record["limit_margin"] == pytest.approx(solution["limit_margin"], abs=1e-9)
        branch = solution["branch"]
        assert (record["shoulder"], record["elbow"], record["wrist"]) == (
            branch["shoulder"],
            branch["elbow"],
            branch["wrist"],
        )


@pytest.mark.parametrize(
    ("body", "query", "status", "kind"),
    [
        (b"not an array", "?model=kuka-iiwa14", 422, "validation"),
        (_npy(np.zeros((3, 5))), "?model=kuka-iiwa14", 422, "validation"),
        (_npy(np.full((2, 7), np.nan)), "?model=kuka-iiwa14", 422, "validation"),
        (_npy(np.array(["a", "b"])), "?model=kuka-iiwa14", 422, "validation"),
        (_npy(np.tile(_rows()[:1], (101, 1))), "?model=kuka-iiwa14", 413, "too-large"),
        (_npy(_rows()), "", 422, "validation"),  # no model
        (_npy(_rows()), "?model=no-such-arm", 404, "unknown-model"),
        (_npy(_rows()), "?model=kuka-iiwa14&sequence=yes", 422, "validation"),
    ],
)
def test_bad_npy_bodies_are_clear_problems(client, body, query, status, kind):
    response = client.post(f"/v1/ik/batch{query}", content=body, headers={"content-type": NPY})
    assert_problem(response, status, kind)


def test_bad_ndjson_bodies_are_clear_problems(client):
    def post(body: bytes):  # type: ignore[no-untyped-def]
        return client.post("/v1/ik/batch", content=body, headers={"content-type": NDJSON})

    assert_problem(post(_ndjson({"model": "kuka-iiwa14"})), 422, "validation")  # no pose
    assert_problem(post(b'{"model": "kuka-iiwa14"}\n{"position": [0.5'), 400, "malformed-json")
    bad = assert_problem(post(_ndjson({"model": "kuka-iiwa14"}, POSES[0], {"position": [1, 2]})), 422, "validation")
    assert "poses.1" in json.dumps(bad["errors"])  # names the pose
    assert_problem(post(_ndjson({"model": "kuka-iiwa14"}, *[POSES[0]] * 101)), 413, "too-large")
    response = client.post("/v1/ik/batch", content=b"x", headers={"content-type": "text/csv"})
    assert_problem(response, 415, "unsupported-media-type")


def test_openapi_documents_the_formats_with_examples(client):
    operation = client.get("/openapi.json").json()["paths"]["/v1/ik/batch"]["post"]
    assert {"application/json", NDJSON, NPY} <= set(operation["requestBody"]["content"])
    assert operation["requestBody"]["content"][NDJSON]["example"].count("\n") == 3
    assert {NDJSON, NPY} <= set(operation["responses"]["200"]["content"])
    assert "Server-Timing" in operation["responses"]["200"]["headers"]


def test_bad_json_poses_are_named_as_before(client):
    """The bulk path leaves doubtful bodies to the schema models: their problem details and error locations."""

    def post(poses: list[object], model: str = "kuka-iiwa14"):  # type: ignore[no-untyped-def]
        return client.post("/v1/ik/batch", json={"model": model, "poses": poses})

    bad = assert_problem(
        post([POSES[0], {"position": [0.5, True, 0.5], "quaternion": [0, 1, 0, 0]}]), 422, "validation"
    )
    assert [e["loc"] for e in bad["errors"]] == ["poses.1.position_quaternion.position.1"]
    unit = assert_problem(
        post([POSES[0], {"position": [0.5, 0.1, 0.5], "quaternion": [0, 2, 0, 0]}]), 422, "validation"
    )
    assert "poses[1]" in unit["detail"]
    assert_problem(
        post([{"position": [0.5, 0.1, 0.5], "quaternion": [0, 2, 0, 0]}], "no-such-arm"), 404, "unknown-model"
    )
    assert_problem(
        client.post(
            "/v1/ik/batch",
            content=b'{"model": "kuka-iiwa14", "poses": [{"position": [NaN, 0, 0], "quaternion": [1, 0, 0, 0]}]}',
            headers={"content-type": "application/json"},
        ),
        422,
        "validation",
    )


def test_a_mixed_batch_answers_like_its_parts(client, json_answer):
    from swivel.kinematics.pose import pose_from_position_quaternion

    matrix = pose_from_position_quaternion(POSES[1]["position"], POSES[1]["quaternion"]).tolist()
    mixed = [POSES[0], {"matrix": matrix}, POSES[2]]
    response = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": mixed})
    assert response.status_code == 200, response.text
    results = response.json()["results"]
    assert [r["status"] for r in results] == [r["status"] for r in json_answer]
    np.testing.assert_allclose(results[1]["solution"]["q"], json_answer[1]["solution"]["q"], atol=1e-9)


@pytest.mark.parametrize("accept", ["application/json", NDJSON, NPY])
def test_server_timing_names_parse_solve_and_shape(client, accept):
    response = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": POSES}, headers={"accept": accept})
    assert response.status_code == 200, response.text
    entries = dict(item.strip().split(";dur=") for item in response.headers["server-timing"].split(","))
    assert set(entries) == {f"{stage}{kind}" for stage in ("parse", "solve", "shape") for kind in ("", "-cpu")}
    assert all(float(value) >= 0 for value in entries.values())
