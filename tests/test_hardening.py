"""The findings of issue 12 against the live server, each now a bounded answer: status, time and server RSS measured.

Budgets (answer size, sweep grid, path length, numeric iterations) are checked before the work; the numeric
solvers' three 500s are answers; requests are strict about JSON types; small contract items (405 Allow, HEAD,
unknown problem types, long ids, 499). The fault and slow-client tests are in tests/test_fault.py.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time

import httpx
import numpy as np
import pytest

from tests.conftest import assert_problem
from tests.process_memory import tree_rss

MIB = 1024 * 1024
IIWA14_LOWER = [-2.967, -2.094, -2.967, -2.094, -2.967, -2.094, -3.054]
IIWA14_UPPER = [2.967, 2.094, 2.967, 2.094, 2.967, 2.094, 3.054]


def rss(server) -> int:  # type: ignore[no-untyped-def]
    """Resident memory [bytes] of the server and its worker processes (and the forkserver that starts them)."""
    return tree_rss(server.process.pid)


def bounded(client, server, method, path, **kwargs):  # type: ignore[no-untyped-def]
    """The response, its time [s] and the server's RSS growth [bytes] over the request."""
    before = rss(server)
    start = time.perf_counter()
    response = client.request(method, path, **kwargs)
    elapsed = time.perf_counter() - start
    return response, elapsed, rss(server) - before


def test_the_337_byte_trajectory_of_499900_samples_is_a_413_naming_its_budget(client, server):
    body = {
        "model": "kuka-iiwa14",
        "waypoints": [IIWA14_LOWER, IIWA14_UPPER],
        "limits": {"acceleration": [0.0102] * 7, "jerk": [0.0102] * 7},
        "sample_rate": 10000,
    }
    for include in ([], ["phi", "hand_pose"]):
        response, elapsed, growth = bounded(
            client, server, "POST", "/v1/trajectories/joint", json=body | {"include": include}
        )
        problem = assert_problem(response, 413, "too-large")
        assert "SWIVEL_MAX_ANSWER_VALUES" in problem["detail"] and "per sample" in problem["detail"]
        assert elapsed < 5 and growth < 200 * MIB  # was 11.8 s, 179 MB of JSON and +1.2 GiB


def test_999_equal_waypoints_to_stretch_are_a_quick_422(client, server):
    """Found by the contract fuzz (a 504 after 31 s): the plan's segment loop rebuilt the (M, dof) state arrays
    per segment (quadratic in the waypoints) and the waypoint search checked its time only after a full pass."""
    limits = {"acceleration": [5] * 7, "jerk": [50] * 7, "velocity": [1.48, 1.48, 1.75, 1.31, 2.27, 2.36, 2.36]}
    body = {"model": "kuka-iiwa14", "waypoints": [[0.0] * 7] * 999, "limits": limits, "duration": 5e-324}
    response, elapsed, growth = bounded(client, server, "POST", "/v1/trajectories/joint", json=body)
    assert "no motion" in assert_problem(response, 422, "validation")["detail"]
    assert elapsed < 10 and growth < 200 * MIB  # was 39 s of CPU


def test_a_trajectory_within_the_budget_is_answered_and_phi_is_null_where_undefined(client, server):
    straight = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]  # theta4 = 0: a straight arm, phi undefined
    body = {
        "model": "kuka-iiwa14",
        "waypoints": [straight, [0.1, 0.1, 0.0, 0.2, 0.0, 0.1, 0.0]],
        "limits": {"acceleration": [5] * 7, "jerk": [50] * 7},
        "sample_rate": 100,
        "include": ["phi"],
    }
    response, elapsed, growth = bounded(client, server, "POST", "/v1/trajectories/joint", json=body)
    assert response.status_code == 200, response.text
    phi = response.json()["samples"]["phi"]
    assert phi[0] is None and all(isinstance(v, float) for v in phi[1:])
    assert elapsed < 5 and growth < 200 * MIB


def test_a_sweep_at_the_smallest_step_is_a_413_and_a_huge_limit_plot_is_quick(client, server):
    pose = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}
    response, elapsed, growth = bounded(
        client, server, "POST", "/v1/ik/sweep", json={"model": "kuka-iiwa14", "pose": pose, "step": 0.00010001}
    )
    assert "SWIVEL_MAX_SWEEP_POINTS" in assert_problem(response, 413, "too-large")["detail"]
    assert elapsed < 2 and growth < 200 * MIB  # was 73 MB of JSON
    wide = {"id": "kuka-iiwa14", "limits": [[-1000, 1000]] * 7}
    response, elapsed, growth = bounded(
        client, server, "POST", "/v1/ik/sweep?format=png", json={"model": wide, "pose": pose, "step": 0.001}
    )
    assert response.status_code == 200 and response.headers["content-type"] == "image/png"
    assert elapsed < 15 and growth < 200 * MIB  # was ~28 s of CPU: a band per 2 pi shift of a 2000 rad range


def test_a_cartesian_path_of_550_alternating_poses_is_a_413_before_any_work(client, server):
    a = {"position": [0.5, 0.2, 0.4], "quaternion": [0, 1, 0, 0]}
    b = {"position": [0.5, -0.2, 0.6], "quaternion": [0, 1, 0, 0]}
    body = {
        "model": "kuka-iiwa14",
        "poses": [a, b] * 275,
        "limits": {"acceleration": [5] * 7, "jerk": [50] * 7},
    }
    response, elapsed, growth = bounded(client, server, "POST", "/v1/trajectories/cartesian", json=body)
    assert "SWIVEL_MAX_PATH_GRID_POINTS" in assert_problem(response, 413, "too-large")["detail"]
    assert elapsed < 2 and growth < 200 * MIB  # was ~28 s of CPU


IIWA_POSE = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}


def test_numeric_mink_with_a_fixed_joint_is_answered(client):
    limits = [[-2.9, 2.9], [0.5, 0.5], [-2.9, 2.9], [-2.0, 2.0], [-2.9, 2.9], [-2.0, 2.0], [-3.0, 3.0]]
    body = {"model": {"id": "kuka-iiwa14", "limits": limits}, "pose": IIWA_POSE, "method": "mink"}
    response = client.post("/v1/ik/numeric", json=body)
    if response.status_code == 200:
        assert response.json()["solutions"][0]["q"][1] == 0.5
    else:
        assert_problem(response, 422, "not-converged")  # was a 500 (MuJoCo: range[0] < range[1])


@pytest.mark.parametrize("weights", [{"position": 1e6}, {"orientation": 1e6}, {"position": 1e3, "orientation": 1e-3}])
def test_numeric_mink_with_extreme_weights_converges_or_is_not_converged(client, weights):
    response = client.post(
        "/v1/ik/numeric", json={"model": "kuka-iiwa14", "pose": IIWA_POSE, "method": "mink", "weights": weights}
    )
    assert response.status_code in (200, 422, 504), response.text  # was a 500 (mink.NoSolutionFound)
    if response.status_code != 200:  # slow convergence of the cheap task: max_time's 504 with the best residual
        assert_problem(response, response.status_code, "not-converged" if response.status_code == 422 else "deadline")


def test_urdf_limits_of_1e308_are_an_invalid_model(client):
    joints = "".join(
        f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
        f'<origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 {i % 2} {1 - i % 2}"/>'
        f'<limit lower="-1e308" upper="1e308" effort="1" velocity="1"/></joint>'
        for i in range(7)
    )
    links = "".join(f'<link name="l{i}"/>' for i in range(8))
    urdf = f'<robot name="r">{links}{joints}</robot>'
    body = {"model": {"urdf": urdf, "base_link": "l0", "tip_link": "l7"}, "pose": IIWA_POSE}
    problem = assert_problem(client.post("/v1/ik/numeric", json=body), 422, "invalid-model")
    assert "1000" in problem["detail"]  # was a 500 (OverflowError in the start sampler)


def test_100001_poses_are_a_413_before_validation(client, server):
    poses = [IIWA_POSE] * 100_001
    response, elapsed, _ = bounded(
        client, server, "POST", "/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": poses}
    )
    assert "SWIVEL_MAX_BATCH_POSES" in assert_problem(response, 413, "too-large")["detail"]  # was a 422
    assert elapsed < 5


@pytest.mark.parametrize(
    ("path", "body"),
    [
        ("/v1/fk", {"model": "kuka-iiwa14", "q": [False, 0, 0, 0, 0, 0, 0]}),
        ("/v1/fk", {"model": "kuka-iiwa14", "q": ["0.1", 0, 0, 0, 0, 0, 0]}),
        ("/v1/ik", {"model": "kuka-iiwa14", "pose": IIWA_POSE, "phi": 0.1, "respect_limits": "off"}),
        ("/v1/ik/batch", {"model": "kuka-iiwa14", "poses": [IIWA_POSE], "sequence": 1}),
    ],
)
def test_json_types_are_not_coerced(client, path, body):
    assert_problem(client.post(path, json=body), 422, "validation")


def test_small_contract_items(client):
    response = client.get("/v1/ik")
    assert_problem(response, 405, "method-not-allowed")
    assert response.headers["allow"] == "POST"
    assert client.head("/healthz").status_code == 200
    assert_problem(client.get("/problems/no-such-kind"), 404, "not-found")
    long_id = "x" * 7_000_000
    response = client.post("/v1/fk", json={"model": long_id, "q": [0] * 7})
    assert len(assert_problem(response, 404, "unknown-model")["detail"]) < 400  # was the 7 MB id echoed back
    assert "7000000 characters" in response.json()["detail"]


def test_a_client_gone_mid_body_is_logged_as_499(server):
    with socket.create_connection(("127.0.0.1", server.port)) as sock:
        sock.sendall(
            b"POST /v1/ik/batch HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b'X-Request-ID: gone-mid-body-12\r\nContent-Length: 1000\r\n\r\n{"model": '
        )
        time.sleep(0.2)
    deadline = time.monotonic() + 5
    while '"gone-mid-body-12"' not in server.log() and time.monotonic() < deadline:
        time.sleep(0.05)
    line = next(line for line in server.log().splitlines() if '"gone-mid-body-12"' in line)
    assert '"status": 499' in line, line  # was 400 malformed-json


def test_a_500_carries_the_request_id_and_is_not_counted_ok():
    """In process (a route that raises stands in for a bug; the middleware under test is the real one)."""
    from fastapi.testclient import TestClient

    from swivel.service import Settings, create_app

    app = create_app(Settings(fast_lane=False))

    @app.post("/v1/broken")
    def broken() -> None:
        raise RuntimeError("a bug")

    app.state.ready = True
    with TestClient(app, raise_server_exceptions=False) as http:
        response = http.post("/v1/broken", headers={"x-request-id": "bug-report-1"})
        assert_problem(response, 500, "internal")
        assert response.headers["x-request-id"] == "bug-report-1"
        metrics = http.get("/metrics").text
    assert 'swivel_solver_outcomes_total{outcome="internal",route="/v1/broken"} 1.0' in metrics
    assert 'outcome="ok",route="/v1/broken"' not in metrics


@pytest.mark.parametrize(
    "env",
    [
        {"SWIVEL_API_KEYS": " , "},
        {"SWIVEL_PORT": "eighty"},
        {"SWIVEL_LOG_LEVEL": "loud"},
        {"SWIVEL_BULKHEAD_SWEEP": "99"},
    ],
)
def test_configuration_errors_refuse_to_start(env):
    done = subprocess.run(
        [sys.executable, "-m", "swivel.cli", "serve"], env={**os.environ, **env}, capture_output=True, timeout=60
    )
    assert done.returncode == 2
    lines = done.stderr.decode().strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("swivel: error: configuration:"), lines


def test_the_numeric_budget_counts_starts_times_iterations(client):
    body = {"model": "kuka-iiwa14", "pose": IIWA_POSE, "starts": 64, "phi": 0.3}
    response = client.post("/v1/ik/numeric", json=body)
    assert response.status_code in (200, 422, 504)  # 64 x 150 is the default budget exactly: allowed


def test_healthz_answers_while_eight_8mb_bodies_are_parsed(client, server):
    """The batch body is parsed and validated in a worker thread: the event loop stays free."""
    import threading

    poses = [IIWA_POSE] * 10_000
    body = httpx.Request("POST", "/", json={"model": "kuka-iiwa14", "poses": poses}).content
    latencies = []

    def send() -> None:
        with httpx.Client(base_url=server.url, timeout=60) as http:
            http.post("/v1/ik/batch", content=body, headers={"content-type": "application/json"})

    threads = [threading.Thread(target=send) for _ in range(8)]
    for thread in threads:
        thread.start()
    while any(t.is_alive() for t in threads):
        start = time.perf_counter()
        assert client.get("/healthz").status_code == 200
        latencies.append(time.perf_counter() - start)
        time.sleep(0.02)
    for thread in threads:
        thread.join()
    assert max(latencies) < 1.0, np.percentile(latencies, [50, 99, 100])  # was a 4.3 s stall
