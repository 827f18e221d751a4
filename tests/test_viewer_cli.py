"""``swivel view``: opens the viewer on a running server, or starts one; bad models and foreign ports are one line."""

from __future__ import annotations

import http.server
import json
import os
import signal
import subprocess
import sys
import threading
import time
from urllib.parse import unquote

import httpx
from conftest import _free_port

VIEW = [sys.executable, "-m", "swivel.cli", "view"]


def run_view(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*VIEW, *args, "--no-browser"], capture_output=True, text=True, timeout=60)


def test_opens_the_running_server(server):
    done = run_view("kuka-iiwa14", "--port", str(server.port))
    assert done.returncode == 0, done.stderr
    url = done.stdout.strip().removeprefix("viewer: ")
    assert url == f"{server.url}/viewer?model=kuka-iiwa14"
    assert httpx.get(url).status_code == 200


def test_a_json_model_goes_in_the_fragment(server, tmp_path):
    spec = {"id": "human-arm-left", "height": 1.8}
    path = tmp_path / "subject.json"
    path.write_text(json.dumps(spec))
    done = run_view(str(path), "--port", str(server.port))
    assert done.returncode == 0, done.stderr
    url = done.stdout.strip().removeprefix("viewer: ")
    assert json.loads(unquote(url.split("#model=", 1)[1])) == spec


def test_bad_model_and_foreign_port_are_one_line_errors():
    done = run_view("no-such-arm")
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "no-such-arm" in done.stderr
    foreign = http.server.HTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
    threading.Thread(target=foreign.serve_forever, daemon=True).start()
    try:
        done = run_view("kuka-iiwa14", "--port", str(foreign.server_address[1]))
    finally:
        foreign.shutdown()
    assert done.returncode == 2 and "not a Swivel server" in done.stderr and done.stderr.count("\n") == 1


def test_starts_a_server_when_none_runs():
    port = _free_port()
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    process = subprocess.Popen(
        [*VIEW, "human-arm-right", "--port", str(port), "--no-browser"], stdout=subprocess.PIPE, text=True, env=env
    )
    try:
        assert process.stdout is not None
        lines = [process.stdout.readline(), process.stdout.readline()]  # "starting ...", then the address
        assert lines[0].startswith(f"starting a Swivel server on http://127.0.0.1:{port}")
        url = lines[1].strip().removeprefix("viewer: ")
        assert url == f"http://127.0.0.1:{port}/viewer?model=human-arm-right"
        assert httpx.get(url).status_code == 200
    finally:
        process.send_signal(signal.SIGINT)  # Ctrl-C: the server it started stops with it
        assert process.wait(timeout=30) == 0
    time.sleep(0.2)
    try:
        httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1)
        raise AssertionError("the server outlived swivel view")
    except httpx.ConnectError:
        pass
