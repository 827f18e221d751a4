"""The service layer against real uvicorn servers: limits, auth, CORS, request ids, metrics, probes, deadline,
the event loop staying free during a large batch, graceful shutdown, and the OpenAPI contract."""

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time

import httpx
import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from tests.conftest import PROBLEM, Server, _free_port, assert_problem

POSE = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}
IK = {"model": "kuka-iiwa14", "pose": POSE}


@pytest.fixture(scope="module")
def guarded():
    """Keys, CORS, and small caps, so that each limit is cheap to reach."""
    running = Server(
        SWIVEL_API_KEYS="key-one, key-two",
        SWIVEL_CORS_ORIGINS="https://app.example",
        SWIVEL_MAX_BODY_BYTES="65536",
        SWIVEL_MAX_BATCH_POSES="5",
    )
    yield running
    running.stop()


def _batch_body(n: int) -> bytes:
    model = load_model("kuka-iiwa14")
    q = np.random.default_rng(0).uniform(model.lower, model.upper, (n, 7))
    return json.dumps(
        {"model": "kuka-iiwa14", "poses": [{"matrix": m.tolist()} for m in forward_kinematics(model, q).pose]}
    ).encode()


# ------------------------------------------------------------------------------------------------- limits
def test_a_declared_length_over_the_cap_is_refused_before_the_body_is_sent(server):
    """Only the headers go out: an answer proves the server did not wait for the 9 MiB it was promised."""
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as sock:
        sock.sendall(
            b"POST /v1/ik/batch HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: %d\r\n\r\n" % (9 * 1024 * 1024)
        )
        answer = b""
        while chunk := sock.recv(65536):  # the server closes the connection after its answer
            answer += chunk
    head = answer.decode()
    assert head.startswith("HTTP/1.1 413 ")
    assert f"content-type: {PROBLEM}" in head.lower()
    assert "/problems/too-large" in head and "8388608 bytes" in head


def test_a_chunked_body_over_the_cap_is_refused(guarded):
    def chunks():
        for _ in range(20):
            yield b" " * 8192  # 160 KiB of whitespace, over the 64 KiB cap, with no Content-Length

    response = httpx.post(
        f"{guarded.url}/v1/fk",
        content=chunks(),
        headers={"content-type": "application/json", "authorization": "Bearer key-one"},
    )
    assert "65536 bytes" in assert_problem(response, 413, "too-large")["detail"]


def test_the_batch_cap_is_a_setting_and_named(guarded):
    headers = {"authorization": "Bearer key-one", "content-type": "application/json"}
    ok = httpx.post(f"{guarded.url}/v1/ik/batch", content=_batch_body(5), headers=headers)
    assert ok.status_code == 200 and len(ok.json()["results"]) == 5
    over = httpx.post(f"{guarded.url}/v1/ik/batch", content=_batch_body(6), headers=headers)
    assert (
        assert_problem(over, 413, "too-large")["detail"]
        == "poses: 6 exceeds the cap of 5 (SWIVEL_MAX_BATCH_POSES raises it)"
    )


def test_the_default_batch_cap_is_ten_thousand(client):
    body = {"model": "kuka-iiwa14", "poses": [POSE] * 10_001}
    assert "cap of 10000" in assert_problem(client.post("/v1/ik/batch", json=body), 413, "too-large")["detail"]


def test_a_body_that_is_not_json_is_an_unsupported_media_type(client):
    response = client.post("/v1/ik", content=json.dumps(IK), headers={"content-type": "text/plain"})
    assert "application/json" in assert_problem(response, 415, "unsupported-media-type")["detail"]


@pytest.mark.parametrize(
    "slug", ["validation", "unknown-model", "unreachable", "infeasible", "deadline", "too-large", "unauthorised"]
)
def test_every_problem_kind_is_documented(client, slug):
    body = client.get(f"/problems/{slug}").json()
    assert body["type"] == f"/problems/{slug}" and body["title"] and body["description"]


# ------------------------------------------------------------------------------------------------ security
def test_v1_needs_a_key_when_keys_are_set(guarded):
    missing = httpx.get(f"{guarded.url}/v1/models")
    assert assert_problem(missing, 401, "unauthorised")["detail"].startswith("missing Authorization")
    assert missing.headers["www-authenticate"] == 'Bearer realm="swivel"'
    wrong = httpx.get(f"{guarded.url}/v1/models", headers={"authorization": "Bearer key-three"})
    assert_problem(wrong, 401, "unauthorised")
    assert 'error="invalid_token"' in wrong.headers["www-authenticate"]
    basic = httpx.get(f"{guarded.url}/v1/models", headers={"authorization": "Basic a2V5LW9uZQ=="})
    assert_problem(basic, 401, "unauthorised")
    for key in ("key-one", "key-two"):
        response = httpx.get(f"{guarded.url}/v1/models", headers={"authorization": f"Bearer {key}"})
        assert response.status_code == 200
    unknown = httpx.get(f"{guarded.url}/v1/nothing")  # no key: 401, not a hint of which routes exist
    assert_problem(unknown, 401, "unauthorised")


def test_probes_metrics_and_docs_stay_open(guarded):
    for path in ("/healthz", "/readyz", "/metrics", "/docs", "/openapi.json", "/problems/unauthorised"):
        assert httpx.get(f"{guarded.url}{path}").status_code == 200, path


def test_cors_allows_only_the_configured_origins(guarded, client):
    preflight = {"origin": "https://app.example", "access-control-request-method": "POST"}
    allowed = httpx.options(f"{guarded.url}/v1/ik", headers=preflight)
    assert allowed.status_code == 200
    assert allowed.headers["access-control-allow-origin"] == "https://app.example"
    refused = httpx.options(f"{guarded.url}/v1/ik", headers={**preflight, "origin": "https://evil.example"})
    assert "access-control-allow-origin" not in refused.headers
    # Default settings: closed, no CORS headers at all.
    response = client.get("/v1/models", headers={"origin": "https://app.example"})
    assert response.status_code == 200 and "access-control-allow-origin" not in response.headers


# ---------------------------------------------------------------------------------------------- observability
def test_request_ids_are_echoed_or_generated_and_logged(server, client):
    echoed = client.get("/v1/models", headers={"x-request-id": "trace-42.a"})
    assert echoed.headers["x-request-id"] == "trace-42.a"
    insane = client.get("/v1/models", headers={"x-request-id": 'a b"c' + "x" * 200})
    generated = insane.headers["x-request-id"]
    assert len(generated) == 32 and int(generated, 16) >= 0
    failed = client.post("/v1/ik", json={**IK, "model": "nope"}, headers={"x-request-id": "trace-43"})
    assert failed.json()["request_id"] == "trace-43"
    time.sleep(0.2)  # the access line is written after the response
    lines = [json.loads(line) for line in server.log().splitlines() if line.startswith("{")]
    by_id = {line["request_id"]: line for line in lines}
    assert by_id["trace-42.a"]["route"] == "/v1/models" and by_id["trace-42.a"]["status"] == 200
    assert by_id["trace-43"]["status"] == 404 and by_id["trace-43"]["problem"] == "unknown-model"
    assert by_id[generated]["duration_ms"] > 0


def _sample(text: str, name: str, **labels: str) -> float:
    """The value of one Prometheus sample (0 when absent)."""
    for line in text.splitlines():
        if line.startswith(name + " ") and not labels:
            return float(line.rsplit(" ", 1)[1])
        if line.startswith(name + "{"):
            inside = line[len(name) + 1 : line.rfind("}")]
            found = dict(part.split("=", 1) for part in inside.split(","))
            if all(found.get(k) == f'"{v}"' for k, v in labels.items()):
                return float(line.rsplit(" ", 1)[1])
    return 0.0


def test_metrics_count_requests_latency_and_solver_outcomes(client):
    before = client.get("/metrics").text
    client.post("/v1/ik", json=IK)
    client.post("/v1/ik", json={**IK, "pose": {"position": [3, 0, 0], "quaternion": [1, 0, 0, 0]}})
    client.get("/v1/models/no-such-model")
    after = client.get("/metrics")
    assert after.headers["content-type"].startswith("text/plain")
    text = after.text

    def grew(name, **labels):
        return _sample(text, name, **labels) - _sample(before, name, **labels)

    assert grew("swivel_http_requests_total", method="POST", route="/v1/ik", status="200") == 1
    assert grew("swivel_http_requests_total", method="POST", route="/v1/ik", status="422") == 1
    assert grew("swivel_http_request_duration_seconds_count", method="POST", route="/v1/ik", status="200") == 1
    assert grew("swivel_solver_outcomes_total", route="/v1/ik", outcome="ok") == 1
    assert grew("swivel_solver_outcomes_total", route="/v1/ik", outcome="unreachable") == 1
    assert grew("swivel_solver_outcomes_total", route="/v1/models/{model_id}", outcome="unknown-model") == 1
    assert grew("swivel_solver_duration_seconds_count", route="/v1/ik") == 2
    assert _sample(text, "swivel_http_requests_in_flight") >= 1  # this scrape itself


def test_readyz_reports_the_warm_models(client):
    body = client.get("/readyz").json()
    models = ["human-arm-left", "human-arm-right", "human-arm-seed", "kuka-iiwa7", "kuka-iiwa14"]
    assert body == {"status": "ready", "models": models}


# ------------------------------------------------------------------------------------------ work off the loop
def test_healthz_answers_while_a_ten_thousand_pose_batch_runs(server):
    body = _batch_body(10_000)
    result = {}

    def batch():
        response = httpx.post(
            f"{server.url}/v1/ik/batch", content=body, headers={"content-type": "application/json"}, timeout=120
        )
        result["status"] = response.status_code
        result["done"] = time.monotonic()

    worker = threading.Thread(target=batch)
    worker.start()
    times = []
    with httpx.Client(base_url=server.url, timeout=10) as http:
        while worker.is_alive():
            start = time.monotonic()
            assert http.get("/healthz").status_code == 200
            times.append((start, time.monotonic() - start))
            time.sleep(0.05)
    worker.join()
    during = [duration for start, duration in times if start < result["done"]]
    assert result["status"] == 200
    assert len(during) >= 5, "the batch finished too fast to overlap with the probes"
    assert max(during) < 0.5, during


@pytest.fixture(scope="module")
def hurried():
    running = Server(SWIVEL_REQUEST_TIMEOUT="0.3")
    yield running
    running.stop()


def test_past_the_deadline_the_answer_is_a_504assert_problem(hurried):
    start = time.monotonic()
    response = httpx.post(
        f"{hurried.url}/v1/ik/batch",
        content=_batch_body(10_000),
        headers={"content-type": "application/json"},
        timeout=60,
    )
    assert "0.3 s" in assert_problem(response, 504, "deadline")["detail"]
    assert time.monotonic() - start < 3  # well before the ~2-4 s the batch needs
    assert httpx.get(f"{hurried.url}/healthz").status_code == 200
    assert httpx.post(f"{hurried.url}/v1/ik", json=IK).status_code == 200


def test_shutdown_lets_in_flight_requests_finish():
    running = Server()
    body = _batch_body(10_000)
    result = {}

    def batch():
        response = httpx.post(
            f"{running.url}/v1/ik/batch", content=body, headers={"content-type": "application/json"}, timeout=60
        )
        result["status"] = response.status_code
        result["results"] = len(response.json()["results"])

    worker = threading.Thread(target=batch)
    worker.start()
    time.sleep(0.5)  # the request is in flight (the batch takes seconds)
    running.process.send_signal(signal.SIGTERM)
    worker.join(timeout=60)
    assert result == {"status": 200, "results": 10_000}
    # uvicorn re-raises the signal once it has shut down cleanly, hence -SIGTERM rather than 0
    assert running.process.wait(timeout=30) in (0, -signal.SIGTERM)
    log = running.log()
    running.stop()
    assert "Waiting for connections to close" in log and "Finished server process" in log


# ------------------------------------------------------------------------------------------------- contract
def test_every_operation_documents_its_problem_answers(client):
    spec = client.get("/openapi.json").json()
    assert "HTTPValidationError" not in spec["components"]["schemas"]
    for path, operations in spec["paths"].items():
        for method, operation in operations.items():
            responses = operation["responses"]
            assert "200" in responses and "504" in responses, (method, path)
            for status, response in responses.items():
                if status[0] in "45":
                    assert list(response["content"]) == [PROBLEM], (method, path, status)
                    assert response["content"][PROBLEM]["schema"] == {"$ref": "#/components/schemas/Problem"}
            if method == "post":
                assert {"400", "413", "415", "422"} <= set(responses), (method, path)
            if path.startswith("/v1/"):
                assert "401" in responses and operation["security"], (method, path)
            documents_json = "application/json" in responses["200"].get("content", {})  # not the .osim XML
            assert "$ref" in json.dumps(responses["200"]) or not documents_json or path in ("/healthz", "/metrics"), (
                method,
                path,
            )


def test_field_descriptions_carry_units(client):
    schemas = client.get("/openapi.json").json()["components"]["schemas"]
    assert "[rad]" in schemas["IKRequest"]["properties"]["phi"]["description"]
    assert "[m]" in schemas["IKSolution"]["properties"]["position_error"]["description"]
    assert "[rad]" in schemas["IKSolution"]["properties"]["q"]["description"]
    assert "[m]" in schemas["PositionQuaternionPose"]["properties"]["position"]["description"]


def test_the_shapes_clients_rely_on(client):
    """Example-based: the exact keys of the answers robot controllers and pipelines parse."""
    ik = client.post("/v1/ik", json={**IK, "phi": 0.3, "respect_limits": False}).json()
    assert set(ik) == {"solutions"} and len(ik["solutions"]) == 8
    assert set(ik["solutions"][0]["branch"]) == {"shoulder", "elbow", "wrist"}
    optimised = client.post("/v1/ik", json=IK).json()
    assert set(optimised) == {"solutions", "feasible_phi"} and len(optimised["feasible_phi"]) == 8
    assert set(optimised["feasible_phi"][0]) == {"branch", "intervals"}
    batch = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": [POSE, POSE]}).json()
    assert [set(r) for r in batch["results"]] == [{"status", "solution", "detail"}] * 2
    problem = client.post("/v1/ik", json={**IK, "model": "nope"}).json()
    assert set(problem) == {"type", "title", "status", "detail", "instance", "request_id"}


def test_a_client_gone_before_its_body_is_counted_as_499(server):
    """Not as a 500 (which would feed error-rate alerts): the client closed the request, nginx's 499."""
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as sock:
        head = b"POST /v1/ik HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 400\r\n\r\n"
        sock.sendall(head + b"{")
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        metrics = httpx.get(server.url + "/metrics").text
        if 'swivel_http_requests_total{method="POST",route="/v1/ik",status="499"}' in metrics:
            break
        time.sleep(0.1)
    else:
        raise AssertionError("no 499 counted for /v1/ik")
    assert 'route="/v1/ik",status="500"' not in metrics


MOUNTED = """
import sys, uvicorn
from starlette.applications import Starlette
from starlette.routing import Mount
from swivel.service import create_app
uvicorn.run(Starlette(routes=[Mount("/api", app=create_app())]), host="127.0.0.1", port=int(sys.argv[1]))
"""


def test_a_mounted_app_still_guards_its_v1_routes(tmp_path):
    """Under a mount (root_path /api) the key check and the readiness gate see /v1/..., not /api/v1/..."""
    port = _free_port()
    env = {**os.environ, "SWIVEL_API_KEYS": "key-one"}
    process = subprocess.Popen([sys.executable, "-c", MOUNTED, str(port)], env=env, stderr=subprocess.DEVNULL)
    try:
        url = f"http://127.0.0.1:{port}/api"
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline and process.poll() is None, "mounted server did not start"
            time.sleep(0.1)
        assert_problem(httpx.post(url + "/v1/ik", json=IK), 401, "unauthorised")
        # Starlette runs no lifespan for a mounted app, so it never warms up: the gate answers.
        keyed = httpx.post(url + "/v1/ik", json=IK, headers={"authorization": "Bearer key-one"})
        assert_problem(keyed, 503, "not-ready")
    finally:
        process.terminate()
        process.wait(timeout=15)


def test_requests_answered_by_the_workers_carry_their_route_in_the_metrics(client):
    # the offloaded routes run in worker processes; the access log and the metrics still name their route
    client.post("/v1/trajectories/joint", json={"model": "kuka-iiwa14", "waypoints": [[0.0] * 7, [0.1] * 7]})
    metrics = client.get("/metrics").text
    assert 'route="/v1/trajectories/joint",status="422"' in metrics
