"""/v1/ik/batch at 10,000 poses: the overhead of each body format (parse + validation + answer shaping +
serialisation), apart from the solve, old (6f8fbfd) against new in the same run.

``python -m benchmarks.batch_formats [--poses N] [--repeats R] [--no-http]``

1. In process, process CPU: the old route's parse and answer functions (its module from ``git show
   6f8fbfd:swivel/api/batch_routes.py``, imported) against the new ones, on the same bodies and the same answers.
2. End to end through the real app: ``swivel serve`` (uvicorn, loopback) of the old tree (``git archive 6f8fbfd``)
   and of this one side by side, an httpx client, their calls alternating. Per format: the client's wall time,
   the server process's CPU (psutil) and, for the new route, its ``Server-Timing`` (the solve's CPU, and the
   parse + shape CPU: the overhead apart from the solve; an NDJSON answer's lines are written after the header).

Poses: FK of random configurations inside 90% of the joint ranges (all reachable), kuka-iiwa14 and
human-arm-left. Every number is a median over the repeats.
"""

from __future__ import annotations

import argparse
import importlib.util
import io
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from types import ModuleType, SimpleNamespace

import httpx
import numpy as np
import psutil
from starlette.requests import Request

from swivel import load_model
from swivel.api import batch_routes, schemas
from swivel.api.batch_codec import columns_of, json_answer, ndjson_chunks, npy_answer
from swivel.ik import solve_ik_batch
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.rotations import matrix_to_quaternion
from swivel.service.settings import Settings

OLD = "6f8fbfd"
ROOT = Path(__file__).resolve().parent.parent
MODELS = ("kuka-iiwa14", "human-arm-left")
#: (name, request media type, answer media type)
FORMATS = (
    ("json -> json", "application/json", "application/json"),
    ("ndjson -> ndjson", "application/x-ndjson", "application/x-ndjson"),
    ("npy -> npy", "application/x-npy", "application/x-npy"),
    ("npy -> json", "application/x-npy", "application/json"),
)


def poses_of(model_id: str, count: int, seed: int = 1) -> np.ndarray:
    """FK of random configurations inside 90% of the joint ranges: (count, 4, 4) [m]."""
    model = load_model(model_id)
    lower = np.maximum(np.nan_to_num(model.lower, nan=-np.pi), -np.pi)
    upper = np.minimum(np.nan_to_num(model.upper, nan=np.pi), np.pi)
    middle, half = 0.5 * (lower + upper), 0.45 * (upper - lower)
    q = np.random.default_rng(seed).uniform(middle - half, middle + half, size=(count, model.dof))
    return np.asarray(forward_kinematics(model, q).pose)


def bodies(model_id: str, poses: np.ndarray) -> dict[str, bytes]:
    """The request bodies by media type: JSON and NDJSON with position and quaternion, .npy (N, 7) rows."""
    rows = np.array([np.r_[p[:3, 3], matrix_to_quaternion(p[:3, :3])] for p in poses])
    dicts = [{"position": r[:3].tolist(), "quaternion": r[3:].tolist()} for r in rows]
    buffer = io.BytesIO()
    np.save(buffer, rows)
    return {
        "application/json": json.dumps({"model": model_id, "poses": dicts}).encode(),
        "application/x-ndjson": "".join(json.dumps(d) + "\n" for d in [{"model": model_id}, *dicts]).encode(),
        "application/x-npy": buffer.getvalue(),
    }


def median_cpu(run: Callable[[], object], repeats: int) -> float:
    """Median process CPU [s] of ``run``."""
    times = []
    for _ in range(repeats):
        start = time.process_time()
        run()
        times.append(time.process_time() - start)
    return float(np.median(times))


def _old_routes() -> ModuleType:
    source = subprocess.run(
        ["git", "-C", str(ROOT), "show", f"{OLD}:swivel/api/batch_routes.py"], capture_output=True, check=True
    ).stdout
    path = Path(tempfile.mkdtemp(prefix="swivel-old-batch-")) / "old_batch_routes.py"
    path.write_bytes(source)
    spec = importlib.util.spec_from_file_location("old_batch_routes", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its annotations (pydantic) resolve in its own namespace
    spec.loader.exec_module(module)
    return module


def _request(model_id: str) -> Request:
    app = SimpleNamespace(state=SimpleNamespace(settings=Settings(max_batch_poses=100_000)))
    query = f"model={model_id}".encode()
    return Request({"type": "http", "method": "POST", "path": "/", "headers": [], "query_string": query, "app": app})


def codec_rows(model_id: str, count: int, repeats: int, old: ModuleType) -> Iterator[str]:
    """Part 1: parse and answer CPU [ms] per format, old against new, in this process."""
    model, poses = load_model(model_id), poses_of(model_id, count)
    body, request = bodies(model_id, poses), _request(model_id)
    answers = solve_ik_batch(model, poses)
    solve = median_cpu(lambda: solve_ik_batch(model, poses), repeats)
    unsolved = [a for a in answers if a.status != "ok"]
    details = median_cpu(lambda: [a.reason() for a in unsolved], repeats)
    yield (
        f"{model_id}: {count} poses, solve_ik_batch {1e3 * solve:.0f} ms CPU; {len(unsolved)} not ok, whose detail "
        f"texts (IKAnswer.reason, in both JSON answers, old and new) take {1e3 * details:.1f} ms"
    )
    parse_old = {m: old.PARSERS[m] for m in body}
    parse_new = {m: batch_routes.PARSERS[m] for m in body}

    def answer_old(media: str) -> object:
        if media == "application/x-npy":
            return old._npy_answer(model, answers)
        results = old._results(answers)
        if media == "application/x-ndjson":
            return b"".join(old._ndjson_lines(results))
        return schemas.BatchResponse(results=results).model_dump_json()

    def answer_new(media: str) -> object:
        columns = columns_of(answers, model.dof, details=media != "application/x-npy")
        if media == "application/x-npy":
            return npy_answer(columns)
        return b"".join(ndjson_chunks(columns)) if media == "application/x-ndjson" else json_answer(columns)

    for name, request_type, answer_type in FORMATS:
        ms = [
            1e3 * median_cpu(lambda f=f, a=a: f(a), repeats)  # type: ignore[misc]
            for f, a in (
                (lambda m: parse_old[m](request, body[m]), request_type),
                (lambda m: parse_new[m](request, body[m]), request_type),
                (answer_old, answer_type),
                (answer_new, answer_type),
            )
        ]
        yield (
            f"  {name:17s} parse {ms[0]:7.1f} -> {ms[1]:6.1f} ms ({ms[0] / ms[1]:5.1f}x), answer {ms[2]:7.1f} -> "
            f"{ms[3]:6.1f} ms ({ms[2] / ms[3]:5.1f}x); overhead {ms[0] + ms[2]:7.1f} -> {ms[1] + ms[3]:6.1f} ms"
        )


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@contextmanager
def serve(tree: Path) -> Iterator[tuple[str, psutil.Process]]:
    """``swivel serve`` of the package in ``tree`` on loopback (no worker processes: the batch route runs in the
    server process); its URL and process."""
    port = _free_port()
    env = {**os.environ, "PYTHONPATH": str(tree), "SWIVEL_ACCESS_LOG": "false", "SWIVEL_REQUEST_TIMEOUT": "600"}
    env["SWIVEL_WORKER_PROCESSES"] = "0"
    command = [sys.executable, "-m", "swivel.cli", "serve", "--host", "127.0.0.1", "--port", str(port)]
    process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    try:
        for _ in range(600):
            try:
                if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            time.sleep(0.5)
        else:
            raise RuntimeError(f"the server of {tree} did not become ready")
        yield url, psutil.Process(process.pid)
    finally:
        process.terminate()
        process.wait(timeout=30)


def _cpu(process: psutil.Process) -> float:
    times = [process.cpu_times(), *(child.cpu_times() for child in process.children(recursive=True))]
    return sum(t.user + t.system for t in times)


def _timing(response: httpx.Response) -> dict[str, float]:
    """The ``Server-Timing`` entries of an answer [s] (the new route's; none from the old one)."""
    out = {}
    for item in response.headers.get("server-timing", "").split(","):
        name, _, value = item.strip().partition(";dur=")
        if value:
            out[name] = float(value) / 1e3
    return out


def _post(client: httpx.Client, process: psutil.Process, model_id: str, body: bytes, media: tuple[str, str]):  # type: ignore[no-untyped-def]
    """One batch call: (wall [s], server process CPU [s], Server-Timing entries [s])."""
    query = f"?model={model_id}" if media[0] == "application/x-npy" else ""
    cpu, wall = _cpu(process), time.perf_counter()
    response = client.post(f"/v1/ik/batch{query}", content=body, headers={"content-type": media[0], "accept": media[1]})
    wall, cpu = time.perf_counter() - wall, _cpu(process) - cpu
    assert response.status_code == 200, response.text[:300]
    return wall, cpu, _timing(response)


def http_rows(trees: dict[str, Path], cases: dict[str, dict[str, bytes]], repeats: int) -> Iterator[str]:
    """Part 2: the old and the new server side by side, their calls alternating (so the machine's load falls on
    both alike); per model and format the medians of wall, server CPU and the new route's parse + shape CPU."""
    with serve(trees["old"]) as old, serve(trees["new"]) as new:
        clients = {"old": (httpx.Client(base_url=old[0], timeout=600), old[1])}
        clients["new"] = (httpx.Client(base_url=new[0], timeout=600), new[1])
        for model_id, body in cases.items():
            for name, request_type, answer_type in FORMATS:
                runs: dict[str, list[tuple[float, float, dict[str, float]]]] = {"old": [], "new": []}
                for _ in range(repeats):
                    for label, (client, process) in clients.items():
                        runs[label].append(
                            _post(client, process, model_id, body[request_type], (request_type, answer_type))
                        )
                wall = {k: 1e3 * float(np.median([r[0] for r in v])) for k, v in runs.items()}
                cpu = {k: 1e3 * float(np.median([r[1] for r in v])) for k, v in runs.items()}
                stages = [r[2] for r in runs["new"]]
                overhead = 1e3 * float(np.median([t["parse-cpu"] + t["shape-cpu"] for t in stages]))
                solve = 1e3 * float(np.median([t["solve-cpu"] for t in stages]))
                yield (
                    f"  {model_id:15s} {name:17s} wall {wall['old']:6.0f} -> {wall['new']:6.0f} ms, server CPU "
                    f"{cpu['old']:6.0f} -> {cpu['new']:6.0f} ms (saved {cpu['old'] - cpu['new']:5.0f}); new: solve "
                    f"{solve:5.0f} ms CPU, parse + shape {overhead:5.1f} ms CPU (Server-Timing)"
                )


def _old_tree() -> Path:
    tree = Path(tempfile.mkdtemp(prefix="swivel-old-tree-"))
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", OLD, "swivel"], capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(tree)], input=archive.stdout, check=True)
    return tree


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=10_000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-http", action="store_true", help="only the in-process part")
    args = parser.parse_args()
    old = _old_routes()
    print(f"part 1, in process: parse and answer CPU per format, old ({OLD}) -> new, medians of {args.repeats}")
    for model_id in MODELS:
        for line in codec_rows(model_id, args.poses, args.repeats, old):
            print(line, flush=True)
    if args.no_http:
        return
    cases = {model_id: bodies(model_id, poses_of(model_id, args.poses)) for model_id in MODELS}
    print(f"part 2, end to end (swivel serve, uvicorn, loopback, httpx): {args.poses} poses, medians of {args.repeats}")
    for line in http_rows({"old": _old_tree(), "new": ROOT}, cases, args.repeats):
        print(line, flush=True)


if __name__ == "__main__":
    main()
