"""RFC 9457 problem details: one stable ``type`` per error kind, served as application/problem+json."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from swivel.errors import (
    DeadlineError,
    DeadlineExceeded,
    InfeasibleError,
    InvalidInputError,
    InvalidModelError,
    NotConvergedError,
    NotSRSError,
    PathError,
    SwivelError,
    TooLargeError,
    UnknownModelError,
    UnreachableError,
)

PROBLEM_MEDIA_TYPE = "application/problem+json"
#: ASGI scope keys shared with the service middleware: the problem slug answered, the request id.
PROBLEM_SCOPE_KEY = "swivel.problem"
REQUEST_ID_SCOPE_KEY = "swivel.request_id"
#: Set by the body cap when the client disconnected while its body was read.
DISCONNECTED_SCOPE_KEY = "swivel.disconnected"


@dataclass(frozen=True)
class ProblemKind:
    slug: str
    title: str
    status: int
    description: str

    @property
    def type(self) -> str:
        return f"/problems/{self.slug}"


KINDS = {
    kind.slug: kind
    for kind in (
        ProblemKind(
            "validation",
            "Invalid request",
            422,
            "A field is missing, has the wrong shape or type, is "
            "not finite, or violates a documented constraint (e.g. a non-orthonormal rotation).",
        ),
        ProblemKind("malformed-json", "Malformed JSON", 400, "The request body is not valid JSON."),
        ProblemKind("unknown-model", "Unknown model", 404, "The model id names no built-in model."),
        ProblemKind("invalid-model", "Invalid model", 422, "The model definition or its overrides are malformed."),
        ProblemKind(
            "not-srs",
            "Closed form not applicable",
            422,
            "The model is not spherical-revolute-spherical, so the closed-form solver does not apply.",
        ),
        ProblemKind(
            "unreachable",
            "Unreachable pose",
            422,
            "The target lies outside the arm's workspace; the detail says by how much.",
        ),
        ProblemKind(
            "infeasible",
            "Joint limits exclude the pose",
            422,
            "The pose is reachable but the joint "
            "limits exclude it for every swivel angle on every branch; the detail names the blocking "
            "joints and `closest` gives the configuration with the smallest limit violation.",
        ),
        ProblemKind(
            "path-blocked",
            "Path cannot be followed",
            422,
            "The Cartesian path leaves the workspace, is blocked by the joint limits, or crosses a "
            "singularity; `fraction` (0 = first pose, 1 = last) and `pose` say where.",
        ),
        ProblemKind(
            "too-large",
            "Request too large",
            413,
            "The body exceeds the size cap, or a list (e.g. the poses of a batch) exceeds its count cap; the "
            "detail names the cap (see the settings in the README).",
        ),
        ProblemKind(
            "unauthorised",
            "Unauthorised",
            401,
            "API keys are configured and the request carries no valid `Authorization: Bearer <key>`.",
        ),
        ProblemKind(
            "not-converged",
            "Numeric IK did not converge",
            422,
            "No start of the numeric solver reached the tolerance inside the joint limits (the pose may be out of "
            "reach), or the request's `max_time` ran out first; `best` gives the smallest residual reached.",
        ),
        ProblemKind(
            "deadline",
            "Deadline exceeded",
            504,
            "The request took longer than the server's deadline (SWIVEL_REQUEST_TIMEOUT); its work was stopped. "
            "Retry with less work.",
        ),
        ProblemKind("not-ready", "Not ready", 503, "The service is still loading models and compiling its kernels."),
        ProblemKind(
            "overloaded",
            "Overloaded",
            503,
            "Every slot for this kind of work (trajectories, sweeps, numeric IK, batches) is taken and its queue is "
            "full (SWIVEL_BULKHEAD_*); retry after `Retry-After` seconds.",
        ),
        ProblemKind(
            "headers-too-large",
            "Headers too large",
            431,
            "The request line and headers exceed SWIVEL_MAX_HEADER_BYTES; the connection is closed.",
        ),
        ProblemKind(
            "header-timeout",
            "Headers too slow",
            408,
            "The request's headers did not arrive within SWIVEL_HEADER_TIMEOUT; the connection is closed.",
        ),
        ProblemKind(
            "unsupported-media-type",
            "Unsupported media type",
            415,
            "The body must be sent as `Content-Type: application/json`.",
        ),
        ProblemKind("not-found", "Not found", 404, "No such route."),
        ProblemKind("method-not-allowed", "Method not allowed", 405, "The route exists but not for this method."),
        ProblemKind("internal", "Internal error", 500, "A bug: please report it with the request id."),
    )
}


def problem_response(
    slug: str, detail: str, request: Request, headers: Mapping[str, str] | None = None, **extra: Any
) -> JSONResponse:
    kind = KINDS[slug]
    body: dict[str, Any] = {
        "type": kind.type,
        "title": kind.title,
        "status": kind.status,
        "detail": detail,
        "instance": request.url.path,
    }
    request_id = request.scope.get(REQUEST_ID_SCOPE_KEY)
    if request_id:
        body["request_id"] = request_id
    body.update({k: v for k, v in extra.items() if v is not None})
    request.scope[PROBLEM_SCOPE_KEY] = slug  # read by the metrics middleware (outcome label)
    return JSONResponse(body, status_code=kind.status, media_type=PROBLEM_MEDIA_TYPE, headers=headers)


def _slug_for(error: SwivelError) -> str:
    if isinstance(error, UnknownModelError):
        return "unknown-model"
    if isinstance(error, UnreachableError):
        return "unreachable"
    if isinstance(error, NotSRSError):
        return "not-srs"
    if isinstance(error, InfeasibleError):
        return "infeasible"
    if isinstance(error, PathError):
        return "path-blocked"
    if isinstance(error, DeadlineExceeded):
        return "deadline"
    if isinstance(error, DeadlineError):  # the request's own max_time ran out: not converged, not a server timeout
        return "not-converged"
    if isinstance(error, NotConvergedError):
        return "not-converged"
    if isinstance(error, InvalidModelError):
        return "invalid-model"
    if isinstance(error, TooLargeError):
        return "too-large"
    if isinstance(error, InvalidInputError):
        return "validation"
    return "internal"


def swivel_error_response(request: Request, error: SwivelError) -> JSONResponse:
    """The problem answer to one of the core's errors, with its extra members."""
    extra: dict[str, Any] = {}
    if isinstance(error, UnreachableError) and error.distance is not None:
        extra["distance"] = error.distance
    if isinstance(error, InfeasibleError):
        extra["closest"] = error.closest
    if isinstance(error, PathError):
        extra.update(fraction=error.fraction, pose=error.pose)
    if isinstance(error, NotConvergedError):
        extra["best"] = error.best
    return problem_response(_slug_for(error), str(error), request, **extra)


_SLUG_BY_STATUS = {401: "unauthorised", 413: "too-large", 415: "unsupported-media-type", 503: "overloaded"}


def http_error_response(request: Request, error: StarletteHTTPException) -> JSONResponse:
    """The problem answer to an HTTP exception: Starlette's 404 and 405, FastAPI's 400 for a body it cannot read
    (not UTF-8, nested too deeply, a number too long), the service middleware's 401, 413 and 415."""
    if error.status_code == 404:
        return problem_response("not-found", f"no route {request.method} {request.url.path}", request)
    if error.status_code == 405:  # Starlette's exception carries the Allow header
        detail = f"{request.method} is not allowed on {request.url.path}"
        return problem_response("method-not-allowed", detail, request, headers=error.headers)
    if error.status_code == 400 and request.scope.get(DISCONNECTED_SCOPE_KEY):
        # FastAPI reports a client gone mid-body as a body it could not parse: nobody reads this answer, and the
        # log and metrics count it as nginx's 499 (client closed request).
        request.scope[PROBLEM_SCOPE_KEY] = "client-closed"
        return JSONResponse(None, status_code=499)
    if error.status_code == 400:
        detail = "the request body could not be read as JSON (not UTF-8, nested too deeply, or a number too long)"
        return problem_response("malformed-json", detail, request)
    slug = _SLUG_BY_STATUS.get(error.status_code)
    if slug is not None:  # raised by the service middleware (body cap, auth) from inside the app
        return problem_response(slug, str(error.detail), request, headers=error.headers)
    body = {
        "type": "about:blank",
        "title": str(error.detail),
        "status": error.status_code,
        "detail": str(error.detail),
        "instance": request.url.path,
    }
    return JSONResponse(body, status_code=error.status_code, media_type=PROBLEM_MEDIA_TYPE)


def _body_not_json(request: Request, errors: Sequence[Any]) -> bool:
    """FastAPI leaves a non-JSON body as bytes, which then fails as "not an object": say what is wrong."""
    media_type = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
    is_json = media_type == "application/json" or media_type.endswith("+json")
    parsed = media_type in ("application/x-ndjson", "application/x-npy")  # /v1/ik/batch reads these too
    return not (is_json or parsed) and any(tuple(e.get("loc", ())) == ("body",) for e in errors)


def _location(loc: tuple[Any, ...]) -> str:
    return ".".join(str(part) for part in loc if part != "body") or "body"


def install_problem_handlers(app: FastAPI) -> None:
    """Route every error (ours, FastAPI's validation, unknown routes, bugs) to a problem response."""

    @app.exception_handler(SwivelError)
    async def swivel_error(request: Request, error: SwivelError) -> JSONResponse:
        return swivel_error_response(request, error)

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, error: RequestValidationError) -> JSONResponse:
        errors = error.errors()
        if any(e.get("type") == "json_invalid" for e in errors):
            return problem_response("malformed-json", "the request body is not valid JSON", request)
        if _body_not_json(request, errors):
            media_type = request.headers.get("content-type") or "none"
            return problem_response(
                "unsupported-media-type", f"the body must be application/json, not {media_type}", request
            )
        compact = [
            {"loc": _location(tuple(e.get("loc", ()))), "msg": e.get("msg", ""), "type": e.get("type", "")}
            for e in errors[:20]
        ]
        first = compact[0] if compact else {"loc": "body", "msg": "invalid request"}
        detail = f"{first['loc']}: {first['msg']}"
        if len(errors) > 1:
            detail += f" (and {len(errors) - 1} more)"
        return problem_response("validation", detail, request, errors=compact)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, error: StarletteHTTPException) -> JSONResponse:
        return http_error_response(request, error)

    @app.exception_handler(Exception)
    async def internal_error(request: Request, error: Exception) -> JSONResponse:
        return problem_response("internal", f"unexpected {type(error).__name__}", request)
