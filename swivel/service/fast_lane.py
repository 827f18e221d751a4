"""A lean path for the hot single-pose routes (``POST /v1/ik``, ``POST /v1/fk``).

On these routes FastAPI's routing, dependency solving and body parsing cost more than the endpoint's own work
(`make bench`'s service rows measure both paths). Here a JSON body that validates is
parsed by pydantic straight from its bytes and handed to the same endpoint function, whose ``Response`` is sent
as it is. Everything else (no declared Content-Length, a Transfer-Encoding, another media type, a body that
does not validate) is replayed to the full app, so every validation answer is FastAPI's own and the contract
stays one. The service middleware (request id, metrics, auth, body cap, readiness, deadline) runs outside.
"""

from __future__ import annotations

import typing
from collections.abc import Collection, Sequence
from dataclasses import dataclass

from fastapi.routing import APIRoute
from pydantic import BaseModel, ValidationError
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import Response
from starlette.routing import BaseRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import http_error_response, swivel_error_response
from swivel.errors import SwivelError
from swivel.service.auth import app_path


@dataclass(frozen=True)
class Lane:
    route: APIRoute  # put in the scope, as the router would: metrics and the access log label by its path
    body_model: type[BaseModel]


def lane_of(route: APIRoute) -> Lane:
    """The lane of an async endpoint whose one parameter is its whole JSON body and that returns a ``Response``.

    Anything FastAPI would do besides parsing that body (dependencies, other parameters, an embedded body) the
    lane would skip, so such a route is refused here, at start-up.
    """
    dependant = route.dependant
    others = (dependant.path_params, dependant.query_params, dependant.header_params, dependant.cookie_params)
    hints = typing.get_type_hints(route.endpoint)
    body_model = hints.get(dependant.body_params[0].name) if len(dependant.body_params) == 1 else None
    if (
        dependant.dependencies
        or any(others)
        or route.dependencies
        or not (isinstance(body_model, type) and issubclass(body_model, BaseModel))
        or getattr(dependant.body_params[0].field_info, "embed", False)
        or hints.get("return") is not Response
    ):
        raise TypeError(f"{route.path}: a fast-lane endpoint is `async def f(request: <BaseModel>) -> Response`")
    return Lane(route, body_model)


def _takes_json_body(headers: Sequence[tuple[bytes, bytes]]) -> bool:
    """A declared Content-Length (the body cap has already checked it), no Transfer-Encoding, and
    ``application/json``; of repeated headers the first counts, as in Starlette."""
    length = media_type = None
    for name, value in headers:
        if name == b"content-length" and length is None:
            length = value
        elif name == b"content-type" and media_type is None:
            media_type = value.partition(b";")[0].strip().lower()
        elif name == b"transfer-encoding":
            return False
    return length is not None and media_type == b"application/json"


def _replay(body: bytes, receive: Receive) -> Receive:
    """``receive`` with the already-read body served first."""
    pending = [{"type": "http.request", "body": body, "more_body": False}]

    async def replayed() -> Message:
        return pending.pop() if pending else await receive()

    return replayed


class FastLane:
    """Innermost ASGI layer: serves the POST routes at ``paths`` on the lean path, the rest through ``app``."""

    def __init__(
        self, app: ASGIApp, routes: Sequence[BaseRoute], paths: Collection[str], app_dependencies: Sequence[object] = ()
    ) -> None:
        if app_dependencies:
            raise TypeError("the fast lane would skip the app's dependencies")
        self.app = app
        posts = [r for r in routes if isinstance(r, APIRoute) and "POST" in (r.methods or ())]
        self.lanes = {r.path: lane_of(r) for r in posts if r.path in paths}
        if missing := set(paths) - set(self.lanes):
            raise ValueError(f"no POST route for the fast lane at {sorted(missing)}")

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        lane = self.lanes.get(app_path(scope)) if scope["type"] == "http" and scope["method"] == "POST" else None
        if lane is None or not _takes_json_body(scope["headers"]):
            await self.app(scope, receive, send)
            return
        scope["route"] = lane.route
        chunks = []
        try:
            while True:
                message = await receive()
                if message["type"] != "http.request":
                    return  # the client went away before sending its body: nobody to answer
                chunks.append(message.get("body", b""))
                if not message.get("more_body", False):
                    break
        except HTTPException as error:  # the body cap, raised from inside the read
            await http_error_response(Request(scope), error)(scope, receive, send)
            return
        body = b"".join(chunks)
        try:
            request = lane.body_model.model_validate_json(body)
        except ValidationError:
            del scope["route"]  # the router sets its own
            await self.app(scope, _replay(body, receive), send)  # FastAPI's own 400 / 422 answer
            return
        try:
            response: Response = await lane.route.endpoint(request)
        except SwivelError as error:
            response = swivel_error_response(Request(scope), error)
        await response(scope, receive, send)
