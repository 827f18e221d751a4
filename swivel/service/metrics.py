"""Prometheus metrics: requests and latency per route template and status, solver time and outcomes.

One registry per app (not the process-global one), so several apps in one process (tests) do not collide.
With several uvicorn workers each worker has its own counters: scrape each, or run one worker per container.
"""

from __future__ import annotations

import time

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, disable_created_metrics, generate_latest
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from swivel.api.problems import PROBLEM_SCOPE_KEY
from swivel.service.request_id import NO_ANSWER, answered_status, route_template

# The *_created series double the output and no dashboard of ours reads them.
disable_created_metrics()  # type: ignore[no-untyped-call]
CONTENT_TYPE = "text/plain; version=0.0.4; charset=utf-8"
# Seconds: single IK requests take ~1 ms, 10,000-pose batches ~1 s.
LATENCY_BUCKETS = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0)

_Children = tuple[Counter, Histogram, Counter | None, Histogram | None]


def outcome_of(status: int, problem: str | None) -> str:
    """The outcome label: the problem's slug, ``ok`` for a success only (a bare 500 is ``internal``, a request
    the client abandoned ``client-closed``)."""
    if problem is not None:
        return problem
    if status < 400:
        return "ok"
    return "client-closed" if status == 499 else "internal" if status >= 500 else f"status-{status}"


class Metrics:
    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        self.requests = Counter(
            "swivel_http_requests", "HTTP requests answered", ["method", "route", "status"], registry=self.registry
        )
        self.latency = Histogram(
            "swivel_http_request_duration_seconds",
            "Time from request start to the last response byte",
            ["method", "route", "status"],
            buckets=LATENCY_BUCKETS,
            registry=self.registry,
        )
        self._children: dict[tuple[str, str, int, str | None], _Children] = {}
        self.in_flight = Gauge("swivel_http_requests_in_flight", "Requests being served", registry=self.registry)
        self.solver_time = Histogram(
            "swivel_solver_duration_seconds",
            "From the last request byte received to the response start: validation, the core's work, encoding",
            ["route"],
            buckets=LATENCY_BUCKETS,
            registry=self.registry,
        )
        self.outcomes = Counter(
            "swivel_solver_outcomes",
            "Answers of the /v1 routes: ok, or the problem type's slug",
            ["route", "outcome"],
            registry=self.registry,
        )

    def record(self, method: str, route: str, status: int, problem: str | None, duration: float, work: float) -> None:
        """One answered request: its count and ``duration`` [s] by method, route template and status; on /v1
        routes also its outcome (``problem`` slug or ok) and ``work`` [s]. The labelled children are cached
        (prometheus' ``labels`` costs ~3 us a call in checks and locks); label sets are few: the HTTP parser's
        fixed methods x route templates x statuses x problem slugs."""
        key = (method, route, status, problem)
        children = self._children.get(key)
        if children is None:
            labels = (method, route, str(status))
            per_route = route.startswith("/v1/")
            children = self._children[key] = (
                self.requests.labels(*labels),
                self.latency.labels(*labels),
                self.outcomes.labels(route, outcome_of(status, problem)) if per_route else None,
                self.solver_time.labels(route) if per_route else None,
            )
        requests, latency, outcomes, solver_time = children
        requests.inc()
        latency.observe(duration)
        if outcomes is not None and solver_time is not None:
            outcomes.inc()
            solver_time.observe(work)

    def render(self) -> bytes:
        return generate_latest(self.registry)


class MetricsMiddleware:
    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start = received = time.perf_counter()
        status = NO_ANSWER
        work = 0.0

        async def observed_receive() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request" and not message.get("more_body", False):
                received = time.perf_counter()
            return message

        async def observed_send(message: Message) -> None:
            nonlocal status, work
            if message["type"] == "http.response.start":
                status = message["status"]
                work = time.perf_counter() - received
            await send(message)

        self.metrics.in_flight.inc()
        try:
            await self.app(scope, observed_receive, observed_send)
        finally:
            status = answered_status(status)
            self.metrics.in_flight.dec()
            duration, problem = time.perf_counter() - start, scope.get(PROBLEM_SCOPE_KEY)
            self.metrics.record(scope["method"], route_template(scope), status, problem, duration, work)
