"""Shared fixtures and helpers: models, the seed's test poses, a live uvicorn server."""

from __future__ import annotations

import contextlib
import io
import os
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import numpy as np
import pytest

from swivel import load_model, seed_arm

PROBLEM = "application/problem+json"


def assert_problem(response, status, kind):  # type: ignore[no-untyped-def]
    """An RFC 9457 problem of type ``/problems/{kind}`` with ``status``, a title and a detail; its body."""
    assert response.status_code == status, response.text
    assert response.headers["content-type"].startswith(PROBLEM)
    body = response.json()
    assert body["type"] == f"/problems/{kind}" and body["status"] == status
    assert body["title"] and body["detail"]
    return body


#: Modules that measure latency (p99, fps, /healthz stalls, elapsed time): `make test` runs them in a serial step of
#: their own after the parallel one, so that no CPU-heavy test shares the two cores with them (`pytest -m serial`;
#: the rest: `-m "not serial"`).
SERIAL_MODULES = ("test_fault.py", "test_hardening.py", "test_viewer_browser.py")
#: Single tests elsewhere that assert a time bound (a deadline kept within 0.15-3 s, /healthz during a batch).
SERIAL_TESTS = (
    "test_numeric_api.py::test_deadline",
    "test_numeric_ipopt.py::test_deadline_honoured",
    "test_service.py::test_healthz_answers_while_a_ten_thousand_pose_batch_runs",
    "test_service.py::test_past_the_deadline_the_answer_is_a_504assert_problem",
    "test_service.py::test_shutdown_lets_in_flight_requests_finish",
)


def pytest_collection_modifyitems(config, items):  # type: ignore[no-untyped-def]
    for item in items:
        if item.path.name in SERIAL_MODULES or f"{item.path.name}::{item.originalname}" in SERIAL_TESTS:
            item.add_marker(pytest.mark.serial)


def pytest_sessionstart(session):  # type: ignore[no-untyped-def]
    """Under pytest-xdist, the controller runs the main kernels once before the workers start: on a cold numba cache
    (a new kernel source) it compiles them once instead of in both workers and both workers' live servers at once;
    on a warm one it loads them in about a second."""
    if hasattr(session.config, "workerinput") or not session.config.getoption("numprocesses", None):
        return
    from swivel import forward_kinematics, limits_for, plan_waypoints, resolve, sample_joint_trajectory, solve_at_phi

    for model_id in BUILTIN_IDS:
        model = load_model(model_id)
        pose = forward_kinematics(model, np.clip(np.zeros(model.dof), model.lower, model.upper)).pose
        solve_at_phi(model, pose, np.zeros(1))
        resolve(model, pose)
        unit = np.ones(model.dof)
        sample_joint_trajectory(plan_waypoints([unit * 0.0, unit * 0.01], limits_for(model, unit, unit, unit)), 10.0)


def run_cli(*args: str, process: bool = False) -> subprocess.CompletedProcess[str]:
    """``swivel ARGS`` as a CompletedProcess: ``swivel.cli.main`` (the console script's entry point) in this process,
    or with ``process=True`` a real ``python -m swivel.cli`` (each pays 2-3 s of imports: keep those for tests of
    the process itself, its exit code and streams)."""
    if process:
        return subprocess.run([sys.executable, "-m", "swivel.cli", *args], capture_output=True, text=True, timeout=120)
    from swivel.cli import main

    # Text streams over bytes, as a process has them: commands that write bytes use sys.stdout.buffer.
    out_bytes, err_bytes = io.BytesIO(), io.BytesIO()
    out = io.TextIOWrapper(out_bytes, encoding="utf-8", write_through=True)
    err = io.TextIOWrapper(err_bytes, encoding="utf-8", write_through=True)
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exit_:  # argparse's usage errors and --help exit as the console script would
            code = exit_.code if isinstance(exit_.code, int) else int(exit_.code is not None)
    out.flush(), err.flush()
    return subprocess.CompletedProcess(list(args), code, out_bytes.getvalue().decode(), err_bytes.getvalue().decode())


BUILTIN_IDS = ("human-arm-left", "human-arm-right", "human-arm-seed", "kuka-iiwa7", "kuka-iiwa14")

#: Seed 004 test case A (digest 5.3), lengths 100/80/20 scaled by 1/100 (angles are scale-free).
THESIS_LENGTHS = {"upper_arm": 1.0, "forearm": 0.8, "hand": 0.2}
CASE_A = np.array([[0, 0, 1, 1.5], [-1, 0, 0, 0.4], [0, -1, 0, 0.2], [0, 0, 0, 1.0]])
CASE_B = np.array([[0, 1, 0, 0.8], [1, 0, 0, 1.0], [0, 0, -1, -0.2], [0, 0, 0, 1.0]])


def thesis_arm():
    """The seed chain (``human-arm-seed``) with the thesis's lengths and no joint limits."""
    return seed_arm(lengths=THESIS_LENGTHS)


def angle_difference(a, b):
    """Smallest signed difference a - b of angles [rad], elementwise."""
    return np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))


@pytest.fixture(params=BUILTIN_IDS)
def builtin(request):
    return load_model(request.param)


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class Server:
    """The real app served by uvicorn in a subprocess (``swivel serve``), with extra environment settings."""

    def __init__(self, **env: str) -> None:
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = Path(tempfile.mkstemp(prefix="swivel-server-", suffix=".log")[1])
        self._log = self.log_path.open("wb")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "swivel.cli", "serve", "--host", "127.0.0.1", "--port", str(self.port)],
            env={**os.environ, "PYTHONUNBUFFERED": "1", **env},
            stdout=self._log,
            stderr=subprocess.STDOUT,
        )
        deadline = time.monotonic() + 600  # a cold start compiles every kernel (minutes)
        while True:
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.stop()
                raise RuntimeError(f"server did not start:\n{self.log()}")
            time.sleep(0.1)

    def log(self) -> str:
        """Everything the server printed so far (uvicorn's lines and the JSON access log)."""
        return self.log_path.read_text(errors="replace")

    def stop(self) -> int | None:
        self.process.terminate()
        try:
            self.process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self._log.close()
        return self.process.returncode


@pytest.fixture(scope="session")
def server() -> Iterator[Server]:
    """The app with default settings; stopped at the end of the session."""
    running = Server()
    yield running
    running.stop()


@pytest.fixture(scope="session")
def server_url(server: Server) -> str:
    return server.url


@pytest.fixture(scope="session")
def client(server_url) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=server_url, timeout=30) as http:
        yield http


@pytest.fixture(scope="session")
def dask_cluster_client():  # type: ignore[no-untyped-def]
    """A Dask LocalCluster of 2 single-thread workers for the workspace-map tests (swivel.maps).

    Worker threads in this process (processes=False) start in well under a second, where worker processes take
    ~10 s each on this shared machine (each imports swivel, numba and scipy); over ``tcp`` (not the in-process
    transport) every task, the scattered model and every result still go through distributed's serialisation
    and a socket, as on a real cluster, and the scheduler has an address a CLI subprocess can connect to.
    """
    from distributed import Client, LocalCluster

    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=False, protocol="tcp", dashboard_address=":0"
        ) as cluster,
        Client(cluster) as dask_client,
    ):
        yield dask_client
