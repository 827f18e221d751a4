"""The FastAPI application factory: routes, problem handlers, the service middleware, warm-up."""

from __future__ import annotations

import gc
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

import anyio
import anyio.to_thread
from fastapi import FastAPI
from fastapi.telemetry import TelemetryConfig
from starlette.middleware.cors import CORSMiddleware

import swivel
from swivel.api import anatomy_routes, batch_routes, frame_routes, motion_routes, numeric_routes
from swivel.api.problems import install_problem_handlers
from swivel.api.routes import router
from swivel.api.trajectory_routes import router as trajectory_router
from swivel.models import BUILTIN_MODEL_IDS
from swivel.service import probes
from swivel.service.auth import ApiKeyMiddleware
from swivel.service.contract import install_contract
from swivel.service.deadline import DeadlineMiddleware
from swivel.service.fast_lane import FastLane
from swivel.service.limits import BodyLimitMiddleware
from swivel.service.metrics import Metrics, MetricsMiddleware
from swivel.service.offload import OffloadMiddleware
from swivel.service.request_id import RequestIdMiddleware, access_log
from swivel.service.settings import Settings
from swivel.service.viewer import install_viewer
from swivel.service.workers import WorkerPool
from swivel.warm import warm_up as warm_kernels

DESCRIPTION = """
Inverse kinematics for 7-DOF arms with a spherical shoulder, a revolute elbow and a spherical wrist:
the human arm of Bazaine Zea (1999), left and right and scalable, and SRS robots such as the KUKA LBR iiwa.

Units: metres and radians. Poses are `transform_hand_to_world` in the model's world frame (for the human
arms: origin at the shoulder centre, X forward, Y left, Z up). The swivel angle phi is the elbow's
right-handed rotation about the shoulder->wrist line, 0 when the elbow is on the `up` side.
Every error is an RFC 9457 problem (`application/problem+json`) whose `type` is documented at
`/problems/{kind}`. When the server sets `SWIVEL_API_KEYS`, every `/v1` route needs
`Authorization: Bearer <key>`. Every response carries an `X-Request-ID` (the client's own when sane).
"""

log = logging.getLogger("swivel.service")
#: The single-pose routes served by the fast lane (swivel/service/fast_lane.py): most of the traffic, least work.
FAST_LANE_PATHS = ("/v1/fk", "/v1/ik")
# FastAPI's native OpenTelemetry asks the global providers on every request; this service exports Prometheus.
NO_TELEMETRY: TelemetryConfig = {"tracing": False, "metrics": False, "logs": False}


@asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: Settings = app.state.settings
    # Sync handlers run in anyio's default thread pool; its size bounds concurrent CPU work.
    anyio.to_thread.current_default_thread_limiter().total_tokens = settings.thread_pool_size
    async with anyio.create_task_group() as tasks:

        async def warm_up() -> None:
            async with anyio.create_task_group() as starting:
                if settings.worker_processes:  # the expensive routes' processes (swivel.service.offload)
                    pool = WorkerPool(settings.worker_processes, settings.worker_nice, settings.worker_max_rss)
                    starting.start_soon(pool.start)
                    app.state.workers = pool
                await anyio.to_thread.run_sync(warm_kernels, BUILTIN_MODEL_IDS, app.state.warmed)
            # Everything loaded so far (numba, matplotlib, the models) lives as long as the process: moving it
            # out of the collector's generations keeps full collections short (they were p99 spikes of ~50 ms).
            gc.collect()
            gc.freeze()
            app.state.ready = True
            log.info("ready: %s", ", ".join(app.state.warmed))

        tasks.start_soon(warm_up)  # /healthz answers meanwhile; /readyz says 503 until it is done
        try:
            yield
        finally:
            tasks.cancel_scope.cancel()
            if getattr(app.state, "workers", None) is not None:
                app.state.workers.close()


def create_app(settings: Settings | None = None) -> FastAPI:
    """A ready app for the given settings (default: from the environment)."""
    settings = settings or Settings()
    app = FastAPI(
        title="Swivel",
        version=swivel.__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
        telemetry=NO_TELEMETRY,
        docs_url=None,  # served from bundled files by install_viewer (no CDN)
        redoc_url=None,
    )
    app.state.settings = settings
    app.state.ready = False
    app.state.warmed = []
    app.state.metrics = Metrics()
    install_problem_handlers(app)
    app.include_router(router)
    app.include_router(batch_routes.router)  # /v1/ik/batch: JSON, NDJSON, .npy
    app.include_router(trajectory_router)
    app.include_router(numeric_routes.router)
    app.include_router(frame_routes.router)
    app.include_router(motion_routes.router)
    app.include_router(anatomy_routes.router)
    app.include_router(probes.router)
    install_contract(app)
    install_viewer(app)  # /viewer, /docs, /redoc
    access_log.configure(settings.log_level)
    # add_middleware wraps: the last added is the outermost. Order, outside in: request id and access log,
    # metrics, CORS (so refusals carry its headers and preflights need no key), auth, body cap, readiness,
    # deadline, fast lane.
    if settings.fast_lane:
        # The routes as declared (the router is included without a prefix or dependencies).
        app.add_middleware(
            FastLane, routes=router.routes, paths=FAST_LANE_PATHS, app_dependencies=app.router.dependencies
        )
    app.add_middleware(OffloadMiddleware, state=app.state)  # inside the deadline: it stops them
    app.add_middleware(DeadlineMiddleware, timeout=settings.request_timeout)
    app.add_middleware(probes.ReadinessGate, state=app.state)
    app.add_middleware(BodyLimitMiddleware, max_bytes=settings.max_body_bytes)
    if settings.api_key_list:
        app.add_middleware(ApiKeyMiddleware, keys=settings.api_key_list)
    if settings.cors_origin_list:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=list(settings.cors_origin_list),
            allow_methods=["GET", "POST"],
            allow_headers=["authorization", "content-type", "x-request-id"],
            expose_headers=["x-request-id"],
        )
    app.add_middleware(MetricsMiddleware, metrics=app.state.metrics)
    app.add_middleware(RequestIdMiddleware, access_log=settings.access_log)
    return app
