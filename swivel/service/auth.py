"""Optional API keys: with ``SWIVEL_API_KEYS`` set, every ``/v1`` route needs ``Authorization: Bearer <key>``.

Probes (``/healthz``, ``/readyz``), ``/metrics``, the docs and ``/problems`` stay open: orchestrators and
scrapers call them without secrets, and they reveal nothing a client could not read in the README.
"""

from __future__ import annotations

import hmac

from starlette.requests import Request
from starlette.types import ASGIApp, Receive, Scope, Send

from swivel.api.problems import problem_response

PROTECTED_PREFIX = "/v1"
CHALLENGE = 'Bearer realm="swivel"'


def app_path(scope: Scope) -> str:
    """The path inside this app: without the ``root_path`` a mount or a proxy prefix puts in front of it."""
    path: str = scope.get("path", "")
    root: str = scope.get("root_path", "")
    return path[len(root) :] if root and path.startswith(root) else path


def bearer_token(scope: Scope) -> bytes | None:
    for name, value in scope["headers"]:
        if name == b"authorization":
            scheme, _, token = value.partition(b" ")
            return token.strip() if scheme.lower() == b"bearer" and token.strip() else None
    return None


def key_matches(token: bytes, keys: tuple[bytes, ...]) -> bool:
    """Constant-time against each key, and every key is compared, so timing says nothing about which matched."""
    found = False
    for key in keys:
        found |= hmac.compare_digest(token, key)
    return found


class ApiKeyMiddleware:
    def __init__(self, app: ASGIApp, keys: tuple[str, ...]) -> None:
        self.app = app
        self.keys = tuple(key.encode() for key in keys)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        path = app_path(scope)  # under a mount at /api, /api/v1/ik is protected too
        protected = path == PROTECTED_PREFIX or path.startswith(PROTECTED_PREFIX + "/")
        if scope["type"] != "http" or not protected or scope["method"] == "OPTIONS":
            await self.app(scope, receive, send)
            return
        token = bearer_token(scope)
        if token is not None and key_matches(token, self.keys):
            await self.app(scope, receive, send)
            return
        detail = "missing Authorization: Bearer <key>" if token is None else "the API key is not valid"
        headers = {"www-authenticate": CHALLENGE if token is None else CHALLENGE + ', error="invalid_token"'}
        await problem_response("unauthorised", detail, Request(scope), headers=headers)(scope, receive, send)
