"""The service's own cost per request: the whole ASGI app in-process (no sockets), fast lane vs full path.

Both apps are built by ``create_app`` with the same settings but ``fast_lane``; requests alternate between them
in rounds so that the host's drift hits both alike. The access log is off in both (it would write to the
terminal). ``make load`` measures the real server over loopback.
"""

from __future__ import annotations

import asyncio
import json
import time
from typing import Any

import numpy as np

from benchmarks.load.scenarios import SCENARIOS
from swivel.service.app import create_app
from swivel.service.settings import Settings

ROUNDS = 7
PER_ROUND = 400
FK_BODY = {"model": "human-arm-left", "q": [0.3, 0.4, -0.2, 1.1, 0.2, -0.3, 0.1]}


def _bodies() -> list[tuple[str, str, bytes]]:
    by_name = {s.name: s for s in SCENARIOS}
    return [
        ("/v1/ik, phi given", "/v1/ik", json.dumps(by_name["ik, phi given"].body()).encode()),
        ("/v1/ik, phi optimised", "/v1/ik", json.dumps(by_name["ik, phi optimised"].body()).encode()),
        ("/v1/fk", "/v1/fk", json.dumps(FK_BODY).encode()),
    ]


def _scope(path: str, body: bytes) -> dict[str, Any]:
    headers = [(b"host", b"bench"), (b"content-type", b"application/json"), (b"content-length", b"%d" % len(body))]
    return {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": "POST",
        "scheme": "http",
        "path": path,
        "raw_path": path.encode(),
        "query_string": b"",
        "root_path": "",
        "headers": headers,
        "client": ("127.0.0.1", 1),
        "server": ("127.0.0.1", 8000),
        "state": {},
    }


async def _request(app: Any, path: str, body: bytes) -> tuple[int, bytes]:
    """One request through the app; its status and body."""
    sent: list[dict[str, Any]] = []

    async def receive() -> dict[str, Any]:
        return {"type": "http.request", "body": body, "more_body": False}

    async def send(message: dict[str, Any]) -> None:
        sent.append(message)

    await app(_scope(path, body), receive, send)
    return sent[0]["status"], b"".join(m.get("body", b"") for m in sent[1:])


async def _per_request(app: Any, path: str, body: bytes, count: int) -> float:
    start = time.perf_counter()
    for _ in range(count):
        await _request(app, path, body)
    return (time.perf_counter() - start) / count


async def _rows() -> list[tuple[str, str, str, str]]:
    apps = {lane: create_app(Settings(fast_lane=lane, access_log=False)) for lane in (True, False)}
    for app in apps.values():
        app.state.ready = True  # the kernels compile (or load from cache) on the warm-up requests below
    rows = []
    for name, path, body in _bodies():
        answers = {lane: await _request(app, path, body) for lane, app in apps.items()}
        for app in apps.values():
            await _per_request(app, path, body, 200)
        times: dict[bool, list[float]] = {True: [], False: []}
        for _ in range(ROUNDS):
            for lane, app in apps.items():
                times[lane].append(await _per_request(app, path, body, PER_ROUND))
        fast, full = (float(np.median(times[lane])) for lane in (True, False))
        same = "same answer" if answers[True] == answers[False] and answers[True][0] == 200 else "ANSWERS DIFFER"
        rows.append((f"{name}: fast lane", f"{fast * 1e6:.0f} µs", f"full path {full * 1e6:.0f} µs", ""))
        rows.append(("  full path / fast lane", "", f"{full / fast:.2f}x", same))
    return rows


def service_rows() -> list[tuple[str, str, str, str]]:
    """Per-request time of the whole app in-process, median of rounds, and the ratio to the full path."""
    return asyncio.run(_rows())
