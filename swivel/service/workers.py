"""A small pool of worker processes for the expensive routes (trajectories, sweeps, numeric IK).

Why processes: a thread running a planner cannot be stopped from outside, and C code (CasADi/IPOPT, numba
kernels, ruckig) holds the GIL, so abandoned work in the server's thread pool delayed every cheap request behind
it. A worker process runs the same FastAPI app (its routes, validation and problem answers, without the service
middleware) on one request at a time; at the request's deadline or the client's disconnect it is killed and a
fresh one forked in its place, so the CPU and the GIL of the server process are free at once. Workers run at a
lower CPU priority (``nice``), so the in-process cheap routes (/v1/ik, /v1/fk, batches) win the cores, and a
worker whose memory grew past ``SWIVEL_WORKER_MAX_RSS`` retires after its request.

Workers fork from a ``forkserver`` that imported Swivel and ran every kernel once (``swivel.service._preload``),
so a replacement is ready in tens of milliseconds, not the seconds a cold import and the numba cache take.

The wire (a ``multiprocessing`` pipe per worker): the server sends ``(scope, body)``; the worker answers with
``("start", status, headers)``, ``("body", bytes, more)`` messages (1 MiB at most each, so the server relays a
large or streamed answer as it comes), then ``("done", scope_updates, retiring)``.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import multiprocessing
import os
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from typing import Any

log = logging.getLogger("swivel.service")

#: Largest body message a worker sends [bytes]: the server relays it without holding the event loop long.
CHUNK = 1024 * 1024
#: Scope keys a worker gets (plain data) and may send back (what the middleware and the access log read).
SCOPE_KEYS: tuple[str, ...] = ("type", "http_version", "method", "scheme", "path", "raw_path", "query_string")
SCOPE_KEYS += ("root_path", "headers", "client", "server")
RETURNED_PREFIX = "swivel."


class WorkerLost(RuntimeError):
    """The worker process died during a request (killed by the OS, or crashed)."""


def _context() -> Any:
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["swivel.service._preload"])
    return context


class Worker:
    """One worker process and the server's end of its pipe."""

    def __init__(self, context: Any, nice: int, max_rss: int) -> None:
        self.connection, child = context.Pipe(duplex=True)
        self.process: BaseProcess = context.Process(
            target=_worker_main, args=(child, nice, max_rss), daemon=True, name="swivel-worker"
        )
        self.process.start()
        child.close()

    def kill(self) -> None:
        """SIGKILL: its work stops now, whatever C code it is in (reap it with :meth:`reap`, in a thread)."""
        with contextlib.suppress(ProcessLookupError, ValueError, AttributeError):
            self.process.kill()
        self.connection.close()

    def reap(self) -> None:
        with contextlib.suppress(ValueError, AssertionError):
            self.process.join(timeout=5)


class WorkerPool:
    """``size`` worker processes; :meth:`checkout` lends an idle one, :meth:`give_back` or :meth:`replace`.

    Lives on the event loop. Starting processes (a fork from the forkserver, which at the first start imports
    Swivel and warms the kernels for a few seconds) happens in a thread.

    Args:
        size: Worker processes (``SWIVEL_WORKER_PROCESSES``).
        nice: Added CPU niceness of the workers (``SWIVEL_WORKER_NICE``).
        max_rss: A worker past this resident memory after a request is replaced [bytes].
    """

    def __init__(self, size: int, nice: int = 10, max_rss: int = 1024 * 1024 * 1024) -> None:
        self.size, self.nice, self.max_rss = size, nice, max_rss
        self._context = _context()
        self._idle: asyncio.Queue[Worker] = asyncio.Queue()
        self._all: set[Worker] = set()
        self.replaced = 0  # killed at a deadline or a disconnect, or retired for memory

    async def start(self) -> None:
        """Start every worker (returns when they are up)."""
        loop = asyncio.get_running_loop()
        workers = await asyncio.gather(*(loop.run_in_executor(None, self._spawn) for _ in range(self.size)))
        for worker in workers:
            self._idle.put_nowait(worker)

    def _spawn(self) -> Worker:
        worker = Worker(self._context, self.nice, self.max_rss)
        self._all.add(worker)
        return worker

    async def checkout(self, timeout: float) -> Worker:
        """An idle worker, waiting at most ``timeout`` seconds (``TimeoutError`` then)."""
        return await asyncio.wait_for(self._idle.get(), timeout=None if timeout == float("inf") else timeout)

    def give_back(self, worker: Worker) -> None:
        self._idle.put_nowait(worker)

    def replace(self, worker: Worker) -> None:
        """Kill ``worker`` now and start another in its place (in a thread; idle when it is up)."""
        worker.kill()
        self._all.discard(worker)
        self.replaced += 1
        loop = asyncio.get_running_loop()
        loop.run_in_executor(None, worker.reap)

        def spawned(future: asyncio.Future[Worker]) -> None:
            if future.exception() is None:
                self._idle.put_nowait(future.result())
            else:
                log.error("could not start a worker process: %s", future.exception())

        loop.run_in_executor(None, self._spawn).add_done_callback(spawned)

    def pids(self) -> list[int]:
        return [w.process.pid for w in self._all if w.process.pid is not None]

    def close(self) -> None:
        for worker in list(self._all):
            worker.kill()
            worker.reap()
        self._all.clear()


# ---- the worker process ----------------------------------------------------------------------------------------


def _resident_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _worker_main(connection: Connection, nice: int, max_rss: int) -> None:
    """Serve requests from ``connection`` until it closes, or until memory grew past ``max_rss``."""
    from swivel.service._preload import worker_app

    os.nice(nice)
    app = worker_app()
    loop = asyncio.new_event_loop()
    while True:
        try:
            scope, body = connection.recv()
        except (EOFError, OSError):
            return
        updates = loop.run_until_complete(_serve_one(app, connection, scope, body))
        retiring = _resident_bytes() > max_rss
        connection.send(("done", updates, retiring))
        if retiring:
            return


async def _serve_one(app: Any, connection: Connection, scope: dict[str, Any], body: bytes) -> dict[str, Any]:
    from swivel.api.work import DEADLINE_SCOPE_KEY
    from swivel.deadline import Deadline

    remaining = scope.pop("swivel.remaining", None)
    scope = {**scope, "app": app, "state": {}, DEADLINE_SCOPE_KEY: Deadline(remaining)}
    sent_body = False
    forever = asyncio.Event()  # the server watches the client; here a disconnect never comes

    async def receive() -> dict[str, Any]:
        nonlocal sent_body
        if not sent_body:
            sent_body = True
            return {"type": "http.request", "body": body, "more_body": False}
        await forever.wait()
        return {"type": "http.disconnect"}

    async def send(message: dict[str, Any]) -> None:
        if message["type"] == "http.response.start":
            connection.send(("start", message["status"], list(message.get("headers", []))))
        elif message["type"] == "http.response.body":
            data, more = bytes(message.get("body", b"")), bool(message.get("more_body", False))
            for offset in range(0, max(len(data), 1), CHUNK):
                last = offset + CHUNK >= len(data)
                connection.send(("body", data[offset : offset + CHUNK], more or not last))

    with contextlib.suppress(Exception):  # the app's ServerErrorMiddleware has answered 500 and logged it
        await app(scope, receive, send)
    return {k: v for k, v in scope.items() if k.startswith(RETURNED_PREFIX) and isinstance(v, str | bool | int)}
