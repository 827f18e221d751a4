"""The fast lane (swivel/service/fast_lane.py) answers exactly as FastAPI's full path does.

Two real servers, one with ``SWIVEL_FAST_LANE=false``; every request goes to both and the answers must agree
byte for byte apart from the request id: successes, core errors, and every kind of bad body.
"""

import json

import httpx
import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.kinematics.rotations import matrix_to_quaternion
from tests.conftest import Server

MODEL = load_model("kuka-iiwa14")
Q = np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.8, -0.2])
MATRIX = forward_kinematics(MODEL, Q).pose[0].tolist()
POSE = {"matrix": MATRIX}
TILTED = {"matrix": [[*row[:3], row[3]] for row in np.diag([1.0, 1.0, 1.1, 1.0]).tolist()]}
JSON = {"content-type": "application/json"}
HUMAN = load_model("human-arm-right")
_HUMAN_HAND = forward_kinematics(HUMAN, 0.5 * (HUMAN.lower + HUMAN.upper)).pose[0]
HUMAN_POSITION, HUMAN_QUATERNION = _HUMAN_HAND[:3, 3].tolist(), matrix_to_quaternion(_HUMAN_HAND[:3, :3]).tolist()


def _json(body: object) -> bytes:
    return json.dumps(body).encode()


# (path, body bytes, headers): each a request other programs send, or get wrong.
CASES = {
    "ik at phi": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4}), JSON),
    "ik at phi, all branches": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4, "respect_limits": False}),
        JSON,
    ),
    "ik optimised": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": POSE}), JSON),
    "ik closest_q": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": POSE, "objective": {"type": "closest_q", "q": [0.0] * 7}}),
        JSON,
    ),
    "ik human, position + quaternion": (
        "/v1/ik",
        _json({"model": "human-arm-right", "pose": {"position": HUMAN_POSITION, "quaternion": HUMAN_QUATERNION}}),
        JSON,
    ),
    "ik charset parameter": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4}),
        {"content-type": "Application/JSON; charset=utf-8"},
    ),
    "ik numeric string": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": POSE, "phi": "0.4"}), JSON),
    "ik huge exponent": ("/v1/ik", b'{"model": "kuka-iiwa14", "pose": %s, "phi": 1e400}' % _json(POSE), JSON),
    "ik NaN": ("/v1/ik", b'{"model": "kuka-iiwa14", "pose": %s, "phi": NaN}' % _json(POSE), JSON),
    "ik duplicate key": ("/v1/ik", b'{"model": "nope", "model": "kuka-iiwa14", "pose": %s}' % _json(POSE), JSON),
    "ik unknown model": ("/v1/ik", _json({"model": "kuka-iiwa99", "pose": POSE}), JSON),
    "ik unreachable": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": {"position": [3.0, 0, 0], "quaternion": [1, 0, 0, 0]}, "phi": 0}),
        JSON,
    ),
    "ik infeasible": (
        "/v1/ik",
        _json({"model": {"id": "kuka-iiwa14", "limits": [[-0.01, 0.01]] * 7}, "pose": POSE}),
        JSON,
    ),
    "ik not orthonormal": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": TILTED}), JSON),
    "ik wrong size": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": {"matrix": MATRIX[:3]}}), JSON),
    "ik extra field": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": POSE, "elbow": "up"}), JSON),
    "ik malformed": ("/v1/ik", b'{"model": "kuka-iiwa14", "pose": ', JSON),
    "ik empty body": ("/v1/ik", b"", JSON),
    "ik null": ("/v1/ik", b"null", JSON),
    "ik a list": ("/v1/ik", b"[1, 2]", JSON),
    "ik not UTF-8": ("/v1/ik", b'{"model": "\xff\xfe"}', JSON),
    "ik text/plain": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4}),
        {"content-type": "text/plain"},
    ),
    "ik no content type": ("/v1/ik", _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4}), {}),
    "fk": ("/v1/fk", _json({"model": "kuka-iiwa14", "q": Q.tolist()}), JSON),
    "fk human": ("/v1/fk", _json({"model": "human-arm-left", "q": [0.1] * 7}), JSON),
    "fk six joints": ("/v1/fk", _json({"model": "kuka-iiwa14", "q": [0.0] * 6}), JSON),
    "fk infinity": ("/v1/fk", b'{"model": "kuka-iiwa14", "q": [Infinity, 0, 0, 0, 0, 0, 0]}', JSON),
}


@pytest.fixture(scope="module")
def full_path():
    running = Server(SWIVEL_FAST_LANE="false")
    yield running
    running.stop()


def _answer(url: str, path: str, body: bytes, headers: dict[str, str]) -> tuple[int, str, object]:
    response = httpx.post(url + path, content=body, headers=headers, timeout=30)
    payload = response.json()
    if isinstance(payload, dict):
        payload.pop("request_id", None)
    return response.status_code, response.headers["content-type"], payload


@pytest.mark.parametrize("case", CASES)
def test_the_fast_lane_answers_as_the_full_path(server, full_path, case):
    path, body, headers = CASES[case]
    fast = _answer(server.url, path, body, headers)
    assert fast == _answer(full_path.url, path, body, headers)
    assert fast[0] < 500


def test_a_chunked_body_takes_the_full_path_and_gets_the_same_answer(server, full_path):
    path, body, headers = CASES["ik at phi"]
    chunked = httpx.post(server.url + path, content=iter([body[:10], body[10:]]), headers=headers, timeout=30)
    assert "content-length" not in chunked.request.headers
    assert chunked.status_code == 200
    assert chunked.json() == _answer(full_path.url, path, body, headers)[2]


def test_fast_lane_requests_are_labelled_by_their_route(server):
    httpx.post(server.url + "/v1/fk", content=CASES["fk"][1], headers=JSON, timeout=30).raise_for_status()
    metrics = httpx.get(server.url + "/metrics", timeout=30).text
    assert 'swivel_http_requests_total{method="POST",route="/v1/fk",status="200"}' in metrics
    assert 'swivel_solver_outcomes_total{outcome="ok",route="/v1/fk"}' in metrics
