"""Fault and slow-client tests of the live server (issue 12's acceptance), each a few seconds.

Fault: eight concurrent expensive requests (trajectories, sweep plots, numeric IK) while a stream of cheap
requests (/v1/ik, 1-pose batches) goes on: the cheap ones answer in under 100 ms p99, the expensive ones are
bounded (answered, 503 by their bulkhead or 504 at the deadline), and after a 504 the work stops: its bulkhead
slot (and thread) is free within 1 s. Slow clients: 2,000 half-open connections and a 64 MiB header while
/healthz answers within 0.5 s and the server stays under 500 MiB; the half-open ones are closed by the header
timeout.
"""

from __future__ import annotations

import contextlib
import os
import resource
import socket
import threading
import time

import httpx
import numpy as np
import psutil
import pytest

from tests.conftest import Server
from tests.process_memory import tree_pss

MIB = 1024 * 1024
IIWA_POSE = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}
TIMEOUT = 2.0  # the fault server's SWIVEL_REQUEST_TIMEOUT [s]


GUARDED = {
    "SWIVEL_REQUEST_TIMEOUT": str(TIMEOUT),
    "SWIVEL_HEADER_TIMEOUT": "3",
    "SWIVEL_BULKHEAD_TRAJECTORY": "1",
    "SWIVEL_BULKHEAD_NUMERIC": "1",
    "SWIVEL_BULKHEAD_QUEUE": "0",
    "SWIVEL_ACCESS_LOG": "false",
}


@pytest.fixture(scope="module")
def guarded_server():
    """Short deadline and header timeout, so that the tests see them in seconds; one trajectory at a time."""
    running = Server(**GUARDED)
    yield running
    running.stop()


@pytest.fixture
def fresh_server():
    """The same settings in a new process: the slow-client test measures that attack's memory alone, not what the
    fault tests' sweeps and plots left behind."""
    running = Server(**GUARDED)
    yield running
    running.stop()


def _long_path() -> dict:
    """A Cartesian path within the sub-section budget that takes longer than TIMEOUT to plan."""
    a = {"position": [0.5, 0.1, 0.45], "quaternion": [0, 1, 0, 0]}
    b = {"position": [0.5, -0.1, 0.55], "quaternion": [0, 1, 0, 0]}  # ~9 s of planning in-process, 708 sub-sections
    return {"model": "kuka-iiwa14", "poses": [a, b] * 30, "limits": {"acceleration": [5] * 7, "jerk": [50] * 7}}


def _expensive(i: int) -> tuple[str, dict]:
    wide = {"id": "kuka-iiwa14", "limits": [[-1000, 1000]] * 7}
    kinds = [
        ("/v1/trajectories/cartesian", _long_path()),
        ("/v1/ik/sweep?format=png", {"model": wide, "pose": IIWA_POSE, "step": 0.0004}),
        (
            "/v1/ik/numeric",
            {
                "model": "kuka-iiwa14",
                "pose": {"position": [3, 0, 0], "quaternion": [1, 0, 0, 0]},
                "starts": 64,
                "all": True,
                "max_time": 10,
            },
        ),
        (
            "/v1/trajectories/joint",
            {
                "model": "kuka-iiwa14",
                "waypoints": [[0.001 * k] * 7 for k in range(1000)],
                "limits": {"acceleration": [5] * 7, "jerk": [50] * 7},
                "sample_rate": 1000,
            },
        ),
    ]
    return kinds[i % len(kinds)]


def _cheap_latencies(url: str, seconds: float) -> list[float]:
    """Alternating /v1/ik and 1-pose batches for ``seconds``: each one's time [s]."""
    cheap: list[float] = []
    ik = {"model": "kuka-iiwa14", "pose": IIWA_POSE}
    batch = {"model": "kuka-iiwa14", "poses": [IIWA_POSE]}
    with httpx.Client(base_url=url, timeout=30) as http:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            for path, body in (("/v1/ik", ik), ("/v1/ik/batch", batch)):
                start = time.perf_counter()
                assert http.post(path, json=body).status_code == 200
                cheap.append(time.perf_counter() - start)
    return cheap


def test_cheap_requests_stay_fast_while_eight_expensive_ones_are_bounded(guarded_server):
    quiet = _cheap_latencies(guarded_server.url, 3)  # the same stream alone first: what the machine gives today
    stop = threading.Event()
    statuses: list[int] = []
    durations: list[float] = []

    def expensive(i: int) -> None:
        path, body = _expensive(i)
        with httpx.Client(base_url=guarded_server.url, timeout=30) as http:
            while not stop.is_set():
                start = time.perf_counter()
                response = http.post(path, json=body)
                statuses.append(response.status_code)
                durations.append(time.perf_counter() - start)
                if response.status_code == 503:  # as a client should: wait Retry-After seconds
                    stop.wait(float(response.headers["retry-after"]))

    workers = [threading.Thread(target=expensive, args=(i,)) for i in range(8)]
    for worker in workers:
        worker.start()
    time.sleep(0.5)
    cheap = _cheap_latencies(guarded_server.url, 5)
    stop.set()
    for worker in workers:
        worker.join()
    p50, p99 = np.percentile(cheap, [50, 99])
    quiet50, quiet99 = np.percentile(quiet, [50, 99])
    print(
        f"cheap alone: {len(quiet)} requests, p50 {1000 * quiet50:.1f} ms, p99 {1000 * quiet99:.1f} ms; beside eight"
        f" expensive: {len(cheap)}, p50 {1000 * p50:.1f} ms, p99 {1000 * p99:.1f} ms; expensive: {statuses};"
        f" load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
    )
    assert set(statuses) <= {200, 413, 422, 503, 504}, statuses
    assert max(durations) < TIMEOUT + 1.0  # bounded by the deadline (or refused at once by a full bulkhead)
    # By construction (swivel.service.workers): the expensive routes run in worker processes at a lower CPU
    # priority, killed at their deadline, so neither their threads nor the GIL are the cheap routes'.
    assert p99 < 0.1, f"cheap requests p99 {1000 * p99:.0f} ms"


def test_after_a_504_the_work_stops_within_a_second(guarded_server):
    """One trajectory at a time, no queue: a second plan is a 503 while the first holds the slot; once the first
    has its 504, the slot (and its worker thread) must be free within 1 s, not after the work would have ended."""
    small = {
        "model": "kuka-iiwa14",
        "waypoints": [[0.0] * 7, [0.1] * 7],
        "limits": {"acceleration": [5] * 7, "jerk": [50] * 7},
    }
    with httpx.Client(base_url=guarded_server.url, timeout=30) as http:
        waited = time.monotonic() + 10  # the slot may still be held by an earlier test's work, for <= 1 s
        while http.post("/v1/trajectories/joint", json=small).status_code == 503 and time.monotonic() < waited:
            time.sleep(0.05)
        response = http.post("/v1/trajectories/cartesian", json=_long_path())
        assert response.status_code == 504, response.text[:300]
        answered = time.monotonic()
        while (status := http.post("/v1/trajectories/joint", json=small).status_code) == 503:
            assert time.monotonic() - answered < 1.0, "the abandoned plan still holds its slot"
            time.sleep(0.02)
        assert status == 200
        print(f"slot free {1000 * (time.monotonic() - answered):.0f} ms after the 504")
    # The work stopped: the worker that planned it was killed and replaced (none runs past its deadline).
    process = psutil.Process(guarded_server.process.pid)
    busy = [c for c in process.children(recursive=True) if c.name().startswith("python") and c.cpu_percent(0.2) > 50]
    assert len(busy) <= 1, busy  # at most the one planning the last 200 (a short plan), never the abandoned one


def _raise_descriptor_limit(needed: int) -> None:
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < needed:
        if hard != resource.RLIM_INFINITY and hard < needed:
            pytest.skip(f"the hard file-descriptor limit {hard} is below the {needed} this test needs")
        resource.setrlimit(resource.RLIMIT_NOFILE, (needed, hard))


def test_half_open_connections_and_a_64_mib_header_do_not_stall_healthz(fresh_server):
    _raise_descriptor_limit(2_300)
    process = psutil.Process(fresh_server.process.pid)
    half_open = []
    for _ in range(2_000):
        sock = socket.create_connection(("127.0.0.1", fresh_server.port))
        sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ")  # and never more
        half_open.append(sock)
    big_answer: list[bytes] = []

    def huge_header() -> None:
        with socket.create_connection(("127.0.0.1", fresh_server.port)) as sock:
            sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: ")
            chunk = b"a" * MIB
            try:
                for _ in range(64):
                    sock.sendall(chunk)
            except OSError:
                pass  # the server closed it: the point
            sock.settimeout(5)
            try:
                big_answer.append(sock.recv(200))
            except OSError:
                big_answer.append(b"")

    sender = threading.Thread(target=huge_header)
    latencies, memory, tree = [], [], []  # the server's RSS; its and its workers' summed PSS
    measuring = threading.Event()

    def measure_tree() -> None:  # reading every process's smaps takes a while: beside the /healthz loop, not in it
        while not measuring.wait(0.2):
            tree.append(tree_pss(fresh_server.process.pid))

    sampler = threading.Thread(target=measure_tree)
    sender.start(), sampler.start()
    end = time.monotonic() + 2.0
    while time.monotonic() < end or sender.is_alive():
        start = time.perf_counter()
        assert httpx.get(f"{fresh_server.url}/healthz", timeout=5).status_code == 200
        latencies.append(time.perf_counter() - start)
        memory.append(process.memory_info().rss)
        time.sleep(0.05)
    sender.join()
    measuring.set(), sampler.join()
    tree.append(tree_pss(fresh_server.process.pid))
    p50, p99 = np.percentile(latencies, [50, 99])
    print(
        f"healthz: {len(latencies)} requests, p50 {1000 * p50:.1f} ms, p99 {1000 * p99:.1f} ms, max"
        f" {1000 * max(latencies):.1f} ms (slowest at {int(np.argmax(latencies))}); server RSS max"
        f" {max(memory) / MIB:.0f} MiB, with its worker processes (summed PSS) max {max(tree) / MIB:.0f} MiB"
    )
    assert max(latencies) < 0.5
    assert max(memory) < 500 * MIB and max(tree) < 500 * MIB
    # A 431 (or, when the close beat the client's reads, a reset): refused, not parsed.
    assert big_answer and (big_answer[0].startswith(b"HTTP/1.1 431") or big_answer[0] == b""), big_answer
    # The header timeout (3 s here) closes the half-open ones, with a 408.
    time.sleep(max(0.0, 3.5 - 2.0))
    closed = 0
    for sock in half_open:
        sock.settimeout(2)
        with contextlib.suppress(OSError):
            closed += sock.recv(100).startswith(b"HTTP/1.1 408")
        sock.close()
    assert closed == len(half_open)
