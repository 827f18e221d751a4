"""Request body cap: a declared Content-Length over it is refused before reading; a chunked body when it passes."""

from __future__ import annotations

from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import DISCONNECTED_SCOPE_KEY, problem_response


def _declared_length(scope: Scope) -> int | None:
    for name, value in scope["headers"]:
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None  # the HTTP parser rejects these before we run
    return None


class BodyLimitMiddleware:
    def __init__(self, app: ASGIApp, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = max_bytes

    def _detail(self) -> str:
        return f"the request body exceeds the cap of {self.max_bytes} bytes (SWIVEL_MAX_BODY_BYTES)"

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = _declared_length(scope)
        if declared is not None and declared > self.max_bytes:
            # Answer without reading the body; uvicorn then closes the connection (the body is left unread).
            response = problem_response("too-large", self._detail(), Request(scope), headers={"connection": "close"})
            await response(scope, receive, send)
            return
        received = 0

        async def capped_receive() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.disconnect":
                scope[DISCONNECTED_SCOPE_KEY] = True  # the app's 400 for the body becomes a 499 (client closed)
            elif message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.max_bytes:
                    # Raised inside the app's body read: FastAPI re-raises it, the problem handler answers 413.
                    raise HTTPException(413, self._detail(), headers={"connection": "close"})
            return message

        await self.app(scope, capped_receive, send)
