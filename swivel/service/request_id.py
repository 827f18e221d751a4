"""Request ids (``X-Request-ID``, echoed; a client's own when sane) and one JSON access-log line per request."""

from __future__ import annotations

import itertools
import json
import logging
import re
import secrets
import sys
import time
from typing import Any

from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import PROBLEM_SCOPE_KEY, REQUEST_ID_SCOPE_KEY, problem_response

HEADER = "x-request-id"
log = logging.getLogger("swivel.service")
#: The status logged and counted for a request that got no answer: 0 while none has started; nginx's 499
#: ("client closed request") when the client went away before it (e.g. during its body).
NO_ANSWER, CLIENT_CLOSED = 0, 499


def answered_status(status: int) -> int:
    """The status to log and count, from a ``finally``: the one sent; if none was, 500 when the app raised (the
    server's error handler answers it), else :data:`CLIENT_CLOSED`."""
    if status != NO_ANSWER:
        return status
    return 500 if isinstance(sys.exc_info()[1], Exception) else CLIENT_CLOSED


# Sane: short, printable, no spaces or quotes, so it is safe to echo in a header and a log line.
_SANE = re.compile(r"[A-Za-z0-9._:/+=-]{1,128}")


class AccessLog:
    """One JSON line per request, written straight to stderr: logging's record, lock and handler layers cost
    about a tenth of a small request's time under load, and these lines need none of them."""

    def __init__(self) -> None:
        self.enabled = True

    def configure(self, level: str) -> None:
        """Lines are written at ``info`` and below (``debug``), not at ``warning`` and above."""
        self.enabled = logging.getLevelNamesMapping().get(level.upper(), logging.INFO) <= logging.INFO

    def write(self, line: dict[str, Any]) -> None:
        sys.stderr.write(json.dumps(line) + "\n")


access_log = AccessLog()


# New ids: a random per-process prefix and a counter (32 hex digits, unique without a syscall per request).
_ID_PREFIX = secrets.token_hex(10)
_ID_COUNTER = itertools.count()


def request_id_of(headers: list[tuple[bytes, bytes]]) -> str:
    """The client's id when it is sane, else a new random one."""
    for name, value in headers:
        if name == b"x-request-id":
            text = value.decode("latin-1")
            if _SANE.fullmatch(text):
                return text
            break
    return f"{_ID_PREFIX}{next(_ID_COUNTER):012x}"


def route_template(scope: Scope) -> str:
    """The matched route's template (``/v1/models/{model_id}``), bounded for labels: unmatched is one value."""
    route = scope.get("route")
    path = getattr(route, "path", None)
    return path if isinstance(path, str) else "<unmatched>"


class RequestIdMiddleware:
    """Outermost: tags the request, echoes the id, logs the line after the response."""

    def __init__(self, app: ASGIApp, access_log: bool = True) -> None:
        self.app = app
        self.access_log = access_log

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        request_id = request_id_of(scope["headers"])
        scope[REQUEST_ID_SCOPE_KEY] = request_id
        start = time.perf_counter()
        status = NO_ANSWER
        sent = 0

        async def tagged_send(message: Message) -> None:
            nonlocal status, sent
            if message["type"] == "http.response.start":
                status = message["status"]
                message["headers"] = [*message.get("headers", []), (b"x-request-id", request_id.encode())]
            elif message["type"] == "http.response.body":
                sent += len(message.get("body", b""))
            await send(message)

        try:
            await self.app(scope, receive, tagged_send)
        except Exception:
            if status != NO_ANSWER:
                raise  # an answer is on its way: the server ends the connection
            # A bug: answered here, not by Starlette's outer error handler, so the 500 carries the request id.
            log.exception("request %s %s failed", request_id, scope.get("path"))
            status = 500
            answer = problem_response("internal", "unexpected error; quote the request id", Request(scope))
            await answer(scope, receive, tagged_send)
        finally:
            status = answered_status(status)
            if self.access_log and access_log.enabled:
                line: dict[str, Any] = {
                    "ts": round(time.time(), 3),
                    "request_id": request_id,
                    "method": scope["method"],
                    "path": scope["path"],
                    "route": route_template(scope),
                    "status": status,
                    "duration_ms": round(1000 * (time.perf_counter() - start), 3),
                    "bytes": sent,
                    "client": scope["client"][0] if scope.get("client") else None,
                }
                if scope.get(PROBLEM_SCOPE_KEY):
                    line["problem"] = scope[PROBLEM_SCOPE_KEY]
                access_log.write(line)
