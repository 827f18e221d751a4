"""Per-request deadline: past it the client gets a 504 ``deadline`` problem at once.

A handler running in a worker thread cannot be interrupted (numpy and numba offer no cancellation points),
so it is left to finish and its late response is dropped; the thread pool's size bounds how much such work
can pile up. Per request this costs one timer, not a task (the hot path stays cheap).
"""

from __future__ import annotations

import asyncio
import logging

from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import problem_response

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
