"""Operational routes: readiness and Prometheus metrics (liveness, ``/healthz``, is in the API router)."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Request, Response
from pydantic import BaseModel, Field
from starlette.datastructures import State
from starlette.types import ASGIApp, Receive, Scope, Send

from swivel.api.problems import problem_response
from swivel.service.auth import app_path
from swivel.service.metrics import CONTENT_TYPE, Metrics

router = APIRouter(tags=["service"])


class Readiness(BaseModel):
    status: Literal["ready"]
    models: list[str] = Field(description="built-in models loaded, with their kernels compiled and run once")


@router.get(
    "/readyz",
    summary="Readiness: models loaded and kernels warm",
    response_model=Readiness,
    responses={503: {"description": "`/problems/not-ready`: still warming up"}},
)
def readyz(request: Request) -> Response | Readiness:
    warmed: list[str] = list(request.app.state.warmed)
    if not request.app.state.ready:
        return problem_response("not-ready", f"warming up; ready so far: {', '.join(warmed) or 'none'}", request)
    return Readiness(status="ready", models=warmed)


@router.get(
    "/metrics",
    summary="Prometheus metrics (text format)",
    response_class=Response,
    responses={200: {"content": {CONTENT_TYPE.split(";")[0]: {"schema": {"type": "string"}}}}},
)
def metrics(request: Request) -> Response:
    registry: Metrics = request.app.state.metrics
    return Response(registry.render(), media_type=CONTENT_TYPE)


class ReadinessGate:
    """Until the warm-up is done, /v1 requests get a 503 ``not-ready`` (with Retry-After) instead of compiling
    kernels on the event loop; the probes, docs and metrics answer meanwhile."""

    def __init__(self, app: ASGIApp, state: State) -> None:
        self.app = app
        self.state = state

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and not self.state.ready and app_path(scope).startswith("/v1/"):
            response = problem_response("not-ready", "warming up; retry shortly", Request(scope))
            response.headers["retry-after"] = "2"
            await response(scope, receive, send)
            return
        await self.app(scope, receive, send)
