"""Per-request deadline: past it the client gets a 504 ``deadline`` problem at once, and the work stops.

A handler running in a worker thread cannot be interrupted from outside, so each request carries a
:class:`~swivel.deadline.Deadline` in its scope (``swivel.api.work``): the planners, the sweep, the numeric
solvers and the batch resolve check it in their loops, and the 504 cancels it, so the thread is free soon
after (their checks are at most a few tens of ms apart). Its late response is dropped. Per request this costs
one timer and one small object, not a task (the hot path stays cheap).
"""

from __future__ import annotations

import asyncio
import logging

from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import problem_response
from swivel.api.work import DEADLINE_SCOPE_KEY
from swivel.deadline import Deadline

log = logging.getLogger("swivel.service")


class DeadlineMiddleware:
    def __init__(self, app: ASGIApp, timeout: float) -> None:
        self.app = app
        self.timeout = timeout
        self._answers: set[asyncio.Task[None]] = set()  # strong references to the 504s being sent

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False
        expired = False
        deadline = scope[DEADLINE_SCOPE_KEY] = Deadline(self.timeout)

        async def guarded_send(message: Message) -> None:
            nonlocal started
            if expired:
                return  # the client already has its 504
            started = True
            await send(message)

        def expire() -> None:
            nonlocal expired
            if started:  # a response is already on its way: let it finish
                return
            expired = True
            deadline.cancel(f"the request was answered 504 after {self.timeout:g} s")
            detail = f"the request did not finish within {self.timeout:g} s (SWIVEL_REQUEST_TIMEOUT)"
            answer = asyncio.ensure_future(problem_response("deadline", detail, Request(scope))(scope, receive, send))
            self._answers.add(answer)
            answer.add_done_callback(self._answers.discard)

        timer = asyncio.get_running_loop().call_later(self.timeout, expire)
        try:
            await self.app(scope, receive, guarded_send)
        except Exception:
            if not expired:
                raise
            log.exception("request %s failed after its deadline", scope.get("path"))
        finally:
            timer.cancel()
            if expired:  # let the 504 finish before the server sees this request as done
                await asyncio.gather(*self._answers, return_exceptions=True)
