"""uvicorn configured for the open internet: what ``swivel serve`` (and so ``make serve`` and the Docker image) runs.

uvicorn alone bounds neither a request's header size (httptools parses a 256 MiB header, for 88 s) nor the time a
client may take to send its headers (a connection that sends one header line and stops is kept for ever; 21,000
of them used up the file descriptors). :class:`GuardedHttpToolsProtocol` adds both: past
``SWIVEL_MAX_HEADER_BYTES`` of request line and headers a 431 and the connection closed, past
``SWIVEL_HEADER_TIMEOUT`` without complete headers a 408 and the connection closed. The rest is uvicorn's own:
keep-alive timeout, a connection limit (503 past it), graceful shutdown. A reverse proxy in front is still the
better place for TLS, per-client rate limits and slow bodies (README, "Serving on the internet").
"""

from __future__ import annotations

import asyncio
import functools
import json
import resource
from typing import Any

from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

from swivel.service.settings import Settings

#: File descriptors kept beyond the connection limit (logs, the thread pool's files, numba's cache).
SPARE_DESCRIPTORS = 64


def _problem_bytes(status: int, reason: str, slug: str, title: str, detail: str) -> bytes:
    body = json.dumps({"type": f"/problems/{slug}", "title": title, "status": status, "detail": detail}).encode()
    head = (
        f"HTTP/1.1 {status} {reason}\r\ncontent-type: application/problem+json\r\n"
        f"content-length: {len(body)}\r\nconnection: close\r\n\r\n"
    )
    return head.encode("ascii") + body


class GuardedHttpToolsProtocol(HttpToolsProtocol):
    """uvicorn's httptools protocol with a cap on the request line and headers and a deadline for them.

    The bytes received while a request's headers are incomplete are counted (a chunk is at most 256 KiB, so
    the parser holds at most that beyond the cap); the header timer runs from the connection's start, and from
    the first byte of every later request on it, until the headers are complete.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.max_header_bytes, self.header_timeout = _header_limits()
        self._header_bytes = 0
        self._reading_headers = True
        self._header_timer: asyncio.TimerHandle | None = None

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm_header_timer()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm_header_timer()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        if self._reading_headers:
            self._header_bytes += len(data)
        super().data_received(data)
        if self._reading_headers and self._header_bytes > self.max_header_bytes and not self.transport.is_closing():
            detail = f"the request line and headers exceed {self.max_header_bytes} bytes (SWIVEL_MAX_HEADER_BYTES)"
            self._refuse(431, "Request Header Fields Too Large", "headers-too-large", "Headers too large", detail)

    def on_message_begin(self) -> None:
        super().on_message_begin()
        self._reading_headers = True
        self._arm_header_timer()

    def on_headers_complete(self) -> None:
        self._reading_headers = False
        self._header_bytes = 0
        self._disarm_header_timer()
        super().on_headers_complete()

    def _arm_header_timer(self) -> None:
        if self._header_timer is None:
            self._header_timer = self.loop.call_later(self.header_timeout, self._headers_timed_out)

    def _disarm_header_timer(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _headers_timed_out(self) -> None:
        self._header_timer = None
        if self._reading_headers and not self.transport.is_closing():
            detail = f"the request headers did not arrive within {self.header_timeout:g} s (SWIVEL_HEADER_TIMEOUT)"
            self._refuse(408, "Request Timeout", "header-timeout", "Headers too slow", detail)

    def _refuse(self, status: int, reason: str, slug: str, title: str, detail: str) -> None:
        self._disarm_header_timer()
        self.transport.write(_problem_bytes(status, reason, slug, title, detail))
        self.transport.close()


@functools.cache
def _header_limits() -> tuple[int, float]:
    """This process's header cap [bytes] and timeout [s] (from the environment, as every worker reads it)."""
    settings = Settings()
    return settings.max_header_bytes, settings.header_timeout


def raise_descriptor_limit(connections: int) -> int:
    """Raise the soft file-descriptor limit toward the hard one so ``connections`` fit; the soft limit after.

    Raises:
        ValueError: the hard limit is too low for the connection limit (a configuration error: refuse to start).
    """
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    needed = connections + SPARE_DESCRIPTORS
    if hard != resource.RLIM_INFINITY and hard < needed:
        raise ValueError(
            f"SWIVEL_MAX_CONNECTIONS={connections} needs {needed} file descriptors, the hard limit is {hard} "
            "(raise it with ulimit -Hn, or lower SWIVEL_MAX_CONNECTIONS)"
        )
    if soft != resource.RLIM_INFINITY and soft < needed:
        resource.setrlimit(resource.RLIMIT_NOFILE, (needed if hard == resource.RLIM_INFINITY else hard, hard))
    return resource.getrlimit(resource.RLIMIT_NOFILE)[0]


def uvicorn_options(settings: Settings) -> dict[str, Any]:
    """Keyword arguments of ``uvicorn.run`` for the app factory (everything but host, port and workers)."""
    return {
        "factory": True,
        "log_level": settings.log_level,
        "http": f"{__name__}:GuardedHttpToolsProtocol",  # by name: worker processes import it too
        "timeout_keep_alive": settings.keep_alive_timeout,
        "limit_concurrency": settings.max_connections,  # counts open connections: a 503 past it
        "backlog": min(settings.max_connections, 4096),
        "timeout_graceful_shutdown": settings.graceful_shutdown,  # in-flight requests finish, then exit
        "access_log": False,  # swivel.service.request_id logs one JSON line per request instead
        "server_header": False,
    }
