"""What one request may cost: its deadline, a slot of its kind's bulkhead, and work budgets known before the work.

A route doing expensive work takes one dependency, which waits for a slot of its kind's bulkhead (a full queue
is a 503 ``overloaded`` with ``Retry-After``), hands the route the request's :class:`~swivel.deadline.Deadline`
(cancelled by the service when it answers 504 or the client disconnects) and frees the slot when the work ends::

    from swivel.api.work import Budget, Work, guarded

    @router.post("/v1/thing")
    def thing(request: ThingRequest, work: Annotated[Work, Depends(guarded("thing"))]) -> Response:
        work.budget.check("thing samples", request.count, work.budget.answer_values, "SWIVEL_MAX_ANSWER_VALUES")
        return json_response(core_thing(..., deadline=work.deadline))  # serialised here, in the worker thread

The route stays ``def`` (FastAPI runs it in the thread pool). Kinds with a ``SWIVEL_BULKHEAD_<KIND>`` setting
take their size from it; others pass ``guarded("thing", limit=2)``.
"""

from __future__ import annotations

import asyncio
import collections
import json
import math
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from dataclasses import dataclass
from typing import Any, TypeVar

from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from pydantic import BaseModel, ValidationError
from starlette.exceptions import HTTPException
from starlette.requests import ClientDisconnect, Request

from swivel.deadline import Deadline
from swivel.errors import DeadlineExceeded, TooLargeError

M = TypeVar("M", bound=BaseModel)

#: ASGI scope key of the request's Deadline (made by swivel.service.deadline.DeadlineMiddleware).
DEADLINE_SCOPE_KEY = "swivel.deadline"
#: Seconds a client is told to wait after a 503 ``overloaded``.
RETRY_AFTER = 2


@dataclass(frozen=True)
class Budget:
    """Work budgets of one request (``SWIVEL_MAX_*``), each checked before the work it bounds.

    Attributes:
        answer_values: Numbers in one trajectory or sweep answer (samples x fields).
        sweep_points: Swivel angles of one sweep.
        path_grid_points: Grid points (0.5 mm apart) of one Cartesian path, whose IK and timing grow with them.
        numeric_iterations: Numeric IK starts x iterations per start.
    """

    answer_values: int = 2_000_000
    sweep_points: int = 20_000
    path_grid_points: int = 80_000
    numeric_iterations: int = 64 * 150

    @staticmethod
    def check(what: str, amount: int, cap: int, setting: str) -> None:
        """A 413 ``too-large`` naming the budget and the setting that raises it when ``amount`` exceeds ``cap``."""
        if amount > cap:
            raise TooLargeError(what, amount, cap, setting=setting)


def budget_of(settings: object) -> Budget:
    """The budgets of a deployment's settings (the defaults for an app without them)."""
    defaults = Budget()
    return Budget(
        **{
            name: int(getattr(settings, f"max_{name}", getattr(defaults, name)))
            for name in ("answer_values", "sweep_points", "path_grid_points", "numeric_iterations")
        }
    )


class Bulkhead:
    """At most ``limit`` requests of one kind at work and ``queue`` waiting; past that a 503 at once.

    Lives on the event loop (no locks): a released slot is handed to the oldest waiter.
    """

    def __init__(self, kind: str, limit: int, queue: int) -> None:
        self.kind, self.limit, self.queue = kind, limit, queue
        self.running = 0
        self._waiters: collections.deque[asyncio.Future[None]] = collections.deque()

    @asynccontextmanager
    async def slot(self, deadline: Deadline) -> AsyncIterator[None]:
        """Hold a slot for the body of the ``async with``.

        Raises:
            HTTPException: 503 when every slot is taken and the queue is full.
            DeadlineExceeded: the deadline passed while waiting.
        """
        await self._acquire(deadline)
        try:
            yield
        finally:
            self._release()

    async def _acquire(self, deadline: Deadline) -> None:
        if self.running < self.limit:
            self.running += 1
            return
        if len(self._waiters) >= self.queue:
            setting = f"SWIVEL_BULKHEAD_{self.kind.upper()}"
            raise HTTPException(
                503,
                f"{self.running} {self.kind} requests are at work and {len(self._waiters)} waiting, the most this "
                f"server takes ({setting}, SWIVEL_BULKHEAD_QUEUE); retry in {RETRY_AFTER} s",
                headers={"retry-after": str(RETRY_AFTER)},
            )
        waiter: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        self._waiters.append(waiter)
        try:
            remaining = deadline.remaining()
            await asyncio.wait_for(asyncio.shield(waiter), timeout=None if remaining == math.inf else remaining)
        except BaseException:
            if waiter.done() and not waiter.cancelled():
                self._release()  # handed a slot just as we gave up: pass it on
            else:
                waiter.cancel()
                self._waiters.remove(waiter)
            if isinstance(deadline_error := _waited_out(deadline), DeadlineExceeded):
                raise deadline_error from None
            raise

    def _release(self) -> None:
        while self._waiters:
            waiter = self._waiters.popleft()
            if not waiter.done():
                waiter.set_result(None)  # the slot goes to it: running stays the same
                return
        self.running -= 1


def _waited_out(deadline: Deadline) -> DeadlineExceeded | None:
    try:
        deadline.check()
    except DeadlineExceeded as error:
        return error
    return None


@dataclass(frozen=True)
class Work:
    """What a guarded route gets: the request's deadline (pass it to the core) and the budgets."""

    deadline: Deadline
    budget: Budget


def _bulkhead(request: Request, kind: str, limit: int | None) -> Bulkhead:
    state = request.app.state
    heads: dict[str, Bulkhead] | None = getattr(state, "bulkheads", None)
    if heads is None:
        heads = state.bulkheads = {}
    if kind not in heads:
        settings = getattr(state, "settings", None)
        size = getattr(settings, f"bulkhead_{kind}", None) or limit or 1
        heads[kind] = Bulkhead(kind, int(size), int(getattr(settings, "bulkhead_queue", 4)))
    return heads[kind]


def request_deadline(request: Request) -> Deadline:
    """The request's deadline (the service middleware's), or one of SWIVEL_REQUEST_TIMEOUT when there is none."""
    deadline = request.scope.get(DEADLINE_SCOPE_KEY)
    if deadline is None:
        timeout = getattr(getattr(request.app.state, "settings", None), "request_timeout", None)
        deadline = request.scope[DEADLINE_SCOPE_KEY] = Deadline(timeout)
    return deadline


async def _cancel_on_disconnect(request: Request, deadline: Deadline) -> None:
    """The body has been read: the next message is the client's disconnect (or the end of the answer)."""
    while (await request.receive())["type"] != "http.disconnect":
        pass
    deadline.cancel("the client disconnected")


async def _read_body(request: Request) -> bytes:
    try:
        return await request.body()
    except ClientDisconnect:  # as FastAPI does: a 400, which the service logs as 499 (nobody reads it)
        raise HTTPException(400, "the client disconnected during the body") from None


def guarded(kind: str, limit: int | None = None) -> Callable[[Request], AsyncIterator[Work]]:
    """A FastAPI dependency for a route of expensive work of ``kind`` (see the module docstring).

    Args:
        kind: The bulkhead: ``trajectory``, ``sweep``, ``numeric``, ``batch`` (sized by their settings) or new.
        limit: Size of a new kind's bulkhead (ignored when ``SWIVEL_BULKHEAD_<KIND>`` exists).
    """

    async def dependency(request: Request) -> AsyncIterator[Work]:
        deadline = request_deadline(request)
        # The whole body first (cached on the request; FastAPI has read it already for a declared body): a slot is
        # not held while a slow client sends it, and the disconnect watcher below must not take body messages.
        await _read_body(request)
        async with _bulkhead(request, kind, limit).slot(deadline):
            watcher = asyncio.ensure_future(_cancel_on_disconnect(request, deadline))
            try:
                yield Work(deadline, budget_of(getattr(request.app.state, "settings", None)))
            finally:
                watcher.cancel()

    dependency.__name__ = f"guarded_{kind}"
    return dependency


def fields_per_sample(dof: int, include: Any) -> int:
    """Numbers per trajectory sample: t, q, qd, qdd, qddd, and phi (1) and hand_pose (16 + 3 + 4) if included."""
    return 1 + 4 * dof + (1 if "phi" in include else 0) + (23 if "hand_pose" in include else 0)


#: Request schemas read by :func:`json_body` (the OpenAPI document lists them: swivel.service.contract).
BODY_MODELS: dict[str, type[BaseModel]] = {}


def json_body(
    model: type[M], precheck: Callable[[Request, Any], None] | None = None
) -> Callable[[Request], Awaitable[M]]:
    """A FastAPI dependency that parses and validates a JSON body of ``model`` in a worker thread, not on the event
    loop (an 8 MB body is ~0.5 s of pydantic), after ``precheck(request, parsed_json)`` (e.g. a count cap, before
    the full validation). Errors are the same problems as FastAPI's (malformed JSON, validation, media type).

    The route declares the body for OpenAPI with ``openapi_extra=body_schema(model)``.
    """

    def parse(request: Request, body: bytes) -> M:
        try:
            data = json.loads(body)
        except (ValueError, RecursionError) as error:
            raise RequestValidationError([{"type": "json_invalid", "loc": ("body",), "msg": str(error)}]) from None
        if precheck is not None:
            precheck(request, data)
        try:
            return model.model_validate(data)
        except ValidationError as error:
            raise RequestValidationError(error.errors(include_url=False)) from None

    async def dependency(request: Request) -> M:
        media_type = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
        if media_type != "application/json" and not media_type.endswith("+json"):
            raise HTTPException(415, f"the body must be application/json, not {media_type or 'none'}")
        return await run_in_threadpool(parse, request, await _read_body(request))

    BODY_MODELS[model.__name__] = model
    return dependency


def body_schema(model: type[BaseModel]) -> dict[str, Any]:
    """``openapi_extra`` of a route whose body :func:`json_body` reads."""
    schema = {"$ref": f"#/components/schemas/{model.__name__}"}
    return {"requestBody": {"required": True, "content": {"application/json": {"schema": schema}}}}
