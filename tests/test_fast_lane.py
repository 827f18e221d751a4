"""The fast lane (swivel/service/fast_lane.py) answers exactly as FastAPI's full path does.

Two real servers, one with ``SWIVEL_FAST_LANE=false``; every request goes to both and the answers must agree
byte for byte apart from the request id: successes, core errors, and every kind of bad body. Then the lane on
its own, in-process in front of a recording app: which requests it serves, which it hands on, and the routes
it refuses at start-up.
"""

import asyncio
import json

import httpx
import numpy as np
import pytest
from fastapi import APIRouter, Body, Depends, Response
from starlette.exceptions import HTTPException

from swivel import forward_kinematics, load_model
from swivel.api import schemas
from swivel.api.routes import router
from swivel.kinematics.rotations import matrix_to_quaternion
from swivel.service.app import FAST_LANE_PATHS
from swivel.service.fast_lane import FastLane
from tests.conftest import Server

MODEL = load_model("kuka-iiwa14")
Q = np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.8, -0.2])
MATRIX = forward_kinematics(MODEL, Q).pose[0].tolist()
POSE = {"matrix": MATRIX}
TILTED = {"matrix": np.diag([1.0, 1.0, 1.1, 1.0]).tolist()}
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
    "ik two content types, text first": (
        "/v1/ik",
        _json({"model": "kuka-iiwa14", "pose": POSE, "phi": 0.4}),
        [("content-type", "text/plain"), ("content-type", "application/json")],
    ),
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


#: Headers that differ between any two answers (the problem bodies carry the request id, hence their length).
VARYING = {"date", "x-request-id", "content-length"}


def _answer(url: str, path: str, body: bytes, headers: object) -> tuple[int, dict[str, str], object]:
    """Status, the headers that do not vary per request, and the body without its request id."""
    response = httpx.post(url + path, content=body, headers=headers, timeout=30)
    payload = response.json()
    if isinstance(payload, dict):
        payload.pop("request_id", None)
    return response.status_code, {k: v for k, v in response.headers.items() if k not in VARYING}, payload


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


# ------------------------------------------------------------------------------------------- the lane alone
class Recorder:
    """The app behind the lane: records what it is handed and answers 299."""

    def __init__(self) -> None:
        self.bodies: list[bytes] = []

    async def __call__(self, scope, receive, send):  # type: ignore[no-untyped-def]
        message = await receive()
        self.bodies.append(message.get("body", b""))
        await send({"type": "http.response.start", "status": 299, "headers": []})
        await send({"type": "http.response.body", "body": b""})


def _through_lane(headers, chunks):  # type: ignore[no-untyped-def]
    """One POST /v1/ik through a lane in front of a Recorder: (status sent or None, recorder, scope)."""
    recorder = Recorder()
    lane = FastLane(recorder, routes=router.routes, paths=FAST_LANE_PATHS)
    scope = {"type": "http", "method": "POST", "path": "/v1/ik", "headers": headers, "query_string": b""}
    scope |= {"scheme": "http", "server": ("127.0.0.1", 80), "root_path": "", "client": ("127.0.0.1", 1)}
    pending = list(chunks)
    sent = []

    async def receive():  # type: ignore[no-untyped-def]
        item = pending.pop(0) if pending else {"type": "http.disconnect"}
        if isinstance(item, Exception):
            raise item
        return item

    async def send(message):  # type: ignore[no-untyped-def]
        sent.append(message)

    asyncio.run(lane(scope, receive, send))
    return (sent[0]["status"] if sent else None), recorder, scope


BODY = CASES["ik at phi"][1]
LENGTH = (b"content-length", b"%d" % len(BODY))
WHOLE = [{"type": "http.request", "body": BODY, "more_body": False}]


def test_the_lane_serves_a_json_body_itself():
    status, recorder, scope = _through_lane([(b"content-type", b"application/json"), LENGTH], WHOLE)
    assert status == 200 and recorder.bodies == []
    assert scope["route"].path == "/v1/ik"  # what metrics and the access log label by


@pytest.mark.parametrize(
    "headers",
    [
        [(b"content-type", b"text/plain"), LENGTH],
        [(b"content-type", b"text/plain"), (b"content-type", b"application/json"), LENGTH],  # the first counts
        [(b"content-type", b"application/json")],  # no declared length
        [(b"content-type", b"application/json"), LENGTH, (b"transfer-encoding", b"chunked")],
    ],
    ids=["text/plain", "two content types", "no length", "transfer-encoding"],
)
def test_the_lane_hands_on_what_it_does_not_take(headers):
    status, recorder, _ = _through_lane(headers, WHOLE)
    assert status == 299 and recorder.bodies == [BODY]


def test_an_invalid_body_is_replayed_whole_to_the_full_path():
    invalid = b'{"model": "kuka-iiwa14"}'
    headers = [(b"content-type", b"application/json"), (b"content-length", b"%d" % len(invalid))]
    first, rest = invalid[:5], invalid[5:]
    chunks = [{"type": "http.request", "body": first, "more_body": True}, {"type": "http.request", "body": rest}]
    status, recorder, scope = _through_lane(headers, chunks)
    assert status == 299 and recorder.bodies == [invalid]
    assert "route" not in scope  # the router sets its own


def test_the_body_cap_tripped_while_reading_is_a_413_problem():
    cap = HTTPException(413, "the request body exceeds the cap", headers={"connection": "close"})
    status, recorder, _ = _through_lane([(b"content-type", b"application/json"), LENGTH], [cap])
    assert status == 413 and recorder.bodies == []


def test_a_client_gone_before_its_body_gets_nothing():
    status, recorder, scope = _through_lane([(b"content-type", b"application/json"), LENGTH], [])
    assert status is None and recorder.bodies == []
    assert scope["route"].path == "/v1/ik"


async def _deny() -> None:
    raise HTTPException(403)


async def _ik(request: schemas.IKRequest) -> Response:
    return Response()


def _routes_of(endpoint, **options):  # type: ignore[no-untyped-def]
    """The routes of a router with ``endpoint`` at POST /v1/ik."""
    one = APIRouter()
    one.post("/v1/ik", **options)(endpoint)
    return one.routes


async def _with_query(request: schemas.IKRequest, verbose: bool = False) -> Response:
    return Response()


async def _embedded(request: schemas.IKRequest = Body(embed=True)) -> Response:  # noqa: B008
    return Response()


@pytest.mark.parametrize(
    "routes",
    [_routes_of(_ik, dependencies=[Depends(_deny)]), _routes_of(_with_query), _routes_of(_embedded)],
    ids=["dependency", "query parameter", "embedded body"],
)
def test_the_lane_refuses_routes_it_would_serve_differently(routes):
    with pytest.raises(TypeError, match="fast-lane endpoint"):
        FastLane(Recorder(), routes=routes, paths=["/v1/ik"])


def test_the_lane_refuses_an_app_with_dependencies():
    with pytest.raises(TypeError, match="app's dependencies"):
        FastLane(Recorder(), routes=router.routes, paths=FAST_LANE_PATHS, app_dependencies=[Depends(_deny)])
