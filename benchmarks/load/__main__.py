"""``python -m benchmarks.load``: start ``swivel serve`` on loopback, drive it with wrk, print a Markdown table.

For each scenario and connection count: requests/s, p50, p99, errors (connect, read, write, timeout and non-2xx
answers); the server's resident memory (all its processes) before and after. ``--soak SECONDS`` instead runs
one scenario for that long and samples the memory every 10 s (the zero-errors and flat-memory check).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

from benchmarks.load.scenarios import SCENARIOS, Scenario

LUA = Path(__file__).with_name("post.lua")
MIB = 1024 * 1024


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _rss(pid: int) -> int:
    """Resident bytes of the process and its children (uvicorn's workers)."""
    total = 0
    pids = [pid]
    children = Path(f"/proc/{pid}/task/{pid}/children")
    if children.exists():
        pids += [int(p) for p in children.read_text().split()]
    for p in pids:
        for line in Path(f"/proc/{p}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                total += int(line.split()[1]) * 1024
    return total


class Served:
    def __init__(self, workers: int) -> None:
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log = tempfile.NamedTemporaryFile(prefix="swivel-load-", suffix=".log", delete=False)  # noqa: SIM115
        command = [sys.executable, "-m", "swivel.cli", "serve", "--port", str(self.port), "--workers", str(workers)]
        self.process = subprocess.Popen(command, stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            if self.process.poll() is not None:
                break
            time.sleep(0.2)
        self.stop()
        raise SystemExit(f"server did not become ready; log in {self.log.name}")

    def stop(self) -> None:
        self.process.send_signal(signal.SIGTERM)
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()


def _wrk_command(url: str, connections: int, seconds: int) -> list[str]:
    threads = 1  # two cores here: one for the server, one for wrk
    command = ["wrk", "-t", str(threads), "-c", str(connections), "-d", f"{seconds}s", "--timeout", "10s"]
    return [*command, "-s", str(LUA), url]


def _result(out: str) -> dict[str, int]:
    line = next(line for line in out.splitlines() if line.startswith("SWIVEL_RESULT "))
    result: dict[str, int] = json.loads(line.removeprefix("SWIVEL_RESULT "))
    return result


def wrk(url: str, body_file: Path, connections: int, seconds: int) -> dict[str, int]:
    env = {**os.environ, "SWIVEL_LOAD_BODY": str(body_file)}
    out = subprocess.run(_wrk_command(url, connections, seconds), env=env, capture_output=True, text=True, check=True)
    return _result(out.stdout)


def _errors(result: dict[str, int]) -> int:
    return sum(result[k] for k in ("connect", "read", "write", "status", "timeout"))


def _body_file(scenario: Scenario, folder: Path) -> Path:
    path = folder / (scenario.name.replace(" ", "_").replace(",", "").replace("/", "_") + ".json")
    path.write_text(json.dumps(scenario.body()))
    return path


def table(served: Served, workers: int, seconds: int, connections: list[int]) -> None:
    folder = Path(tempfile.mkdtemp(prefix="swivel-load-bodies-"))
    rss_before = _rss(served.process.pid)
    print(f"workers: {workers}; {seconds} s per cell; wrk on loopback; {os.cpu_count()} cores shared with wrk\n")
    print("| scenario | connections | requests/s | p50 [ms] | p99 [ms] | errors |")
    print("|---|---:|---:|---:|---:|---:|")
    for scenario in SCENARIOS:
        body = _body_file(scenario, folder)
        wrk(served.url + scenario.path, body, 4, 2)  # warm-up, not reported
        for c in connections:
            r = wrk(served.url + scenario.path, body, c, seconds)
            rate = r["requests"] / (r["duration_us"] / 1e6)
            print(
                f"| {scenario.name} | {c} | {rate:,.0f} | {r['p50_us'] / 1000:.2f} | {r['p99_us'] / 1000:.2f} "
                f"| {_errors(r)} |",
                flush=True,
            )
    rss_after = _rss(served.process.pid)
    print(f"\nRSS of the server: {rss_before / MIB:.0f} MiB before, {rss_after / MIB:.0f} MiB after")
    shutil.rmtree(folder)


def soak(served: Served, seconds: int, connections: int) -> int:
    """One long run of the first scenario; memory sampled as it goes. Non-zero exit when a target is missed."""
    folder = Path(tempfile.mkdtemp(prefix="swivel-load-bodies-"))
    scenario = SCENARIOS[0]
    body = _body_file(scenario, folder)
    wrk(served.url + scenario.path, body, connections, 10)  # warm-up: allocator and caches settle
    baseline = _rss(served.process.pid)
    samples = [baseline]
    run = subprocess.Popen(
        _wrk_command(served.url + scenario.path, connections, seconds),
        env={**os.environ, "SWIVEL_LOAD_BODY": str(body)},
        stdout=subprocess.PIPE,
        text=True,
    )
    while run.poll() is None:
        time.sleep(10)
        samples.append(_rss(served.process.pid))
    r = _result(run.stdout.read() if run.stdout else "")
    rate = r["requests"] / (r["duration_us"] / 1e6)
    growth = max(samples) / baseline - 1
    print(f"soak: {scenario.name}, {connections} connections, {seconds} s")
    print(
        f"requests: {r['requests']:,} ({rate:,.0f}/s), p50 {r['p50_us'] / 1000:.2f} ms, p99 {r['p99_us'] / 1000:.2f} ms"
    )
    print(f"errors: {_errors(r)}")
    print(f"RSS [MiB] every 10 s: {' '.join(f'{s / MIB:.0f}' for s in samples)}")
    print(f"RSS growth over the warm baseline: {100 * growth:+.1f}% (target within 10%)")
    shutil.rmtree(folder)
    return 0 if _errors(r) == 0 and growth <= 0.10 and max(samples) <= 400 * MIB else 1


def main() -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.load")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--seconds", type=int, default=10, help="per cell of the table")
    parser.add_argument("--connections", default="1,8,32")
    parser.add_argument("--soak", type=int, default=0, help="instead: one run of this many seconds")
    args = parser.parse_args()
    if shutil.which("wrk") is None:
        raise SystemExit("wrk is not installed (make load installs it with apt-get)")
    served = Served(args.workers)
    try:
        if args.soak:
            return soak(served, args.soak, 32)
        table(served, args.workers, args.seconds, [int(c) for c in args.connections.split(",")])
        return 0
    finally:
        served.stop()


if __name__ == "__main__":
    sys.exit(main())
