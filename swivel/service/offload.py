"""The expensive routes answered by a worker process (``swivel.service.workers``), bounded from the server.

Per request, on the event loop: the body is read (under the body cap), a slot of the route's bulkhead is taken
(a full queue: 503 ``overloaded`` with ``Retry-After``, as in-process), an idle worker is borrowed, and the
worker's answer relayed as it comes (a streamed NDJSON answer stays streamed). When the request's deadline
passes (the deadline middleware has answered 504) or the client disconnects, the worker is killed and replaced
at once: the slot, the CPU and the memory of that work are free within milliseconds, whatever the work was
doing. Every other route runs in the server process as before.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
from typing import Any, NamedTuple

from starlette.exceptions import HTTPException
from starlette.requests import ClientDisconnect, Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import problem_response
from swivel.api.work import DEADLINE_SCOPE_KEY, RETRY_AFTER, _bulkhead, request_deadline
from swivel.deadline import Deadline
from swivel.errors import DeadlineExceeded
from swivel.service.workers import SCOPE_KEYS, Worker, WorkerPool

#: The routes answered by workers, with their bulkhead kind.
OFFLOADED = {
    "/v1/trajectories/joint": "trajectory",
    "/v1/trajectories/cartesian": "trajectory",
    "/v1/ik/sweep": "sweep",
    "/v1/ik/numeric": "numeric",
}
#: How often a wait for a worker's next message looks at the deadline [s].
POLL = 0.02


class OffloadedRoute(NamedTuple):
    """What the access log and the metrics read from ``scope["route"]`` for a request answered by a worker."""

    path: str


class OffloadMiddleware:
    """Sends POSTs to :data:`OFFLOADED` paths to ``app.state.workers`` (a :class:`WorkerPool`)."""

    def __init__(self, app: ASGIApp, state: Any) -> None:
        self.app, self.state = app, state

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        pool: WorkerPool | None = getattr(self.state, "workers", None)
        path = scope.get("path") if scope["type"] == "http" else None
        if pool is None or path not in OFFLOADED or scope["method"] != "POST":
            await self.app(scope, receive, send)
            return
        # the access log's and the metrics' route label: the router never sees these requests (their routes run
        # in the workers), and each offloaded path is its own template
        scope["route"] = OffloadedRoute(path)
        request = Request(scope, receive)
        try:
            body = await request.body()
        except HTTPException as error:  # the body cap
            await problem_response("too-large", str(error.detail), request, headers=error.headers)(scope, receive, send)
            return
        except ClientDisconnect:
            return
        deadline = request_deadline(request)
        last: list[Message] = []  # the answer's last message, sent once the slot is free (a client's next request
        try:  # of the same kind must find it free)
            async with _bulkhead(request, OFFLOADED[path], None).slot(deadline):
                await _relay(pool, scope, body, receive, send, deadline, last)
            for message in last:
                await send(message)
        except HTTPException as error:  # a full bulkhead
            answer = problem_response(
                "overloaded", str(error.detail), request, headers={"retry-after": str(RETRY_AFTER)}
            )
            await answer(scope, receive, send)
        except DeadlineExceeded as error:  # waited out, or the work was stopped: a 504 (dropped if one was sent)
            await problem_response("deadline", _deadline_detail(error, deadline), request)(scope, receive, send)


def _deadline_detail(error: DeadlineExceeded, deadline: Deadline) -> str:
    if deadline.seconds is None or deadline.cancelled:
        return str(error)
    return f"the request did not finish within {deadline.seconds:g} s (SWIVEL_REQUEST_TIMEOUT)"


async def _relay(
    pool: WorkerPool, scope: Scope, body: bytes, receive: Receive, send: Send, deadline: Deadline, last: list[Message]
) -> None:
    remaining = deadline.remaining()
    try:
        worker = await pool.checkout(remaining)
    except TimeoutError:
        deadline.check()
        raise
    watcher = asyncio.ensure_future(_watch_disconnect(receive, deadline))
    try:
        outcome = await _exchange(worker, scope, body, send, deadline, last)
    finally:
        watcher.cancel()
    if outcome == "idle":
        pool.give_back(worker)
    else:
        pool.replace(worker)  # killed (deadline, disconnect, died) or retired (memory)
    if outcome == "stopped":
        deadline.check()


async def _watch_disconnect(receive: Receive, deadline: Deadline) -> None:
    while (await receive())["type"] != "http.disconnect":
        pass
    deadline.cancel("the client disconnected")


async def _exchange(
    worker: Worker, scope: Scope, body: bytes, send: Send, deadline: Deadline, last: list[Message]
) -> str:
    """Send the request, relay the answer; ``idle``, ``retire``, ``stopped`` (deadline or disconnect), ``cut``
    (a disconnect mid-answer) or ``lost``."""
    job = {key: scope[key] for key in SCOPE_KEYS if key in scope}
    job.update({k: v for k, v in scope.items() if k.startswith("swivel.") and isinstance(v, str | bool | int)})
    remaining = deadline.remaining()
    job["swivel.remaining"] = None if remaining == math.inf else remaining
    job.pop(DEADLINE_SCOPE_KEY, None)
    loop = asyncio.get_running_loop()
    try:
        worker.connection.send((job, body))
    except OSError:
        return "lost"
    started = False
    while True:
        pending = loop.run_in_executor(None, _receive, worker)
        while not pending.done():
            await asyncio.wait({pending}, timeout=POLL)
            # Before the answer starts, the deadline stops the work; once it streams, only a disconnect does (as
            # in-process: an answer on its way is let finish; the budgets bound its size).
            if not pending.done() and (deadline.cancelled or (not started and deadline.expired())):
                worker.kill()  # unblocks the pending read (EOF)
                await asyncio.wait({pending})
                return "cut" if started else "stopped"
        message = pending.result()
        if message is None:
            await _lost(scope, send)
            return "lost"
        kind = message[0]
        if kind == "start":
            started = True
            await send({"type": "http.response.start", "status": message[1], "headers": message[2]})
        elif kind == "body":
            answer = {"type": "http.response.body", "body": message[1], "more_body": message[2]}
            await (send(answer) if message[2] else _hold(last, answer))
        else:  # done
            scope.update(message[1])
            return "retire" if message[2] else "idle"


async def _hold(last: list[Message], message: Message) -> None:
    last.append(message)


def _receive(worker: Worker) -> Any:
    try:
        return worker.connection.recv()
    except (EOFError, OSError):
        return None


async def _lost(scope: Scope, send: Send) -> None:
    """The worker died mid-request: a 500 problem (if nothing was sent yet), never a hang."""
    detail = "the worker process answering this request died; it has been replaced"
    response = problem_response("internal", detail, Request(scope))
    with contextlib.suppress(RuntimeError):  # the answer had started: the connection is closed by the server
        await response(scope, _never, send)


async def _never() -> Message:
    await asyncio.Event().wait()
    return {"type": "http.disconnect"}
