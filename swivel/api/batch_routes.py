"""``POST /v1/ik/batch``: many poses in one call, as JSON, NDJSON or a NumPy ``.npy`` array, answered in kind.

Request bodies (``Content-Type``):

- ``application/json``: a :class:`~swivel.api.schemas.BatchRequest`.
- ``application/x-ndjson``: the options on the first line (``{"model": ..., "objective": ..., "sequence": ...}``),
  then one pose per line (any pose form of the JSON request).
- ``application/x-npy``: a ``.npy`` float array of ``(N, 4, 4)`` matrices (``transform_hand_to_world`` [m]) or
  ``(N, 7)`` rows ``x, y, z [m], w, qx, qy, qz``; the options as query parameters (``model``, ``sequence``).

Answers (``Accept``): ``application/json`` (default), ``application/x-ndjson`` (one result per line, streamed),
``application/x-npy`` (a structured array, one record per pose: status, q [rad], phi [rad], limit_margin,
position_error [m], orientation_error [rad]; NaN where the status is not ``ok``). Every body is parsed in a
worker thread, not on the event loop, and counted against ``SWIVEL_MAX_BATCH_POSES`` before it is validated.
"""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.responses import StreamingResponse
from pydantic import TypeAdapter, ValidationError
from starlette.exceptions import HTTPException

from swivel.api import schemas
from swivel.api.limits import check_count, max_batch_poses
from swivel.api.poses import parse_poses
from swivel.api.routes import ERRORS, batch_result, json_response, objective_of, resolve_model
from swivel.api.work import BODY_MODELS, Work, _read_body, guarded
from swivel.errors import InvalidInputError
from swivel.ik import IKAnswer, solve_ik_batch
from swivel.kinematics.model import ArmModel
from swivel.kinematics.pose import poses_from_matrices, poses_from_positions_quaternions
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import BRANCHES, require_srs

router = APIRouter()

JSON, NDJSON, NPY = "application/json", "application/x-ndjson", "application/x-npy"
_POSES = TypeAdapter(list[schemas.Pose])


class BatchOptions(schemas.Strict):
    """The first line of an NDJSON batch: everything of a JSON batch but its poses."""

    model: schemas.ModelRef
    objective: schemas.ObjectiveSpec | None = None
    sequence: bool = False


# Listed in the OpenAPI components (swivel.service.contract): the request body refers to them by name.
BODY_MODELS[BatchOptions.__name__] = BatchOptions
BODY_MODELS[schemas.BatchRequest.__name__] = schemas.BatchRequest


def _invalid(loc: tuple[Any, ...], message: str, kind: str = "value_error") -> RequestValidationError:
    return RequestValidationError([{"type": kind, "loc": ("body", *loc), "msg": message}])


def _validated(model: Any, data: Any, loc: tuple[Any, ...] = ()) -> Any:
    try:
        return model.model_validate(data) if hasattr(model, "model_validate") else model.validate_python(data)
    except ValidationError as error:
        raise RequestValidationError(
            [{**e, "loc": ("body", *loc, *e["loc"])} for e in error.errors(include_url=False)]
        ) from None


def _json_batch(request: Request, body: bytes) -> tuple[schemas.BatchRequest, FloatArray]:
    try:
        data = json.loads(body)
    except (ValueError, RecursionError) as error:
        raise _invalid((), str(error), "json_invalid") from None
    poses = data.get("poses") if isinstance(data, dict) else None
    if isinstance(poses, list):  # the cap before the full validation: 100,001 poses are a 413, not a 422
        check_count("poses", len(poses), max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
    batch = _validated(schemas.BatchRequest, data)
    return batch, parse_poses(batch.poses, resolve_model(batch.model))


def _ndjson_batch(request: Request, body: bytes) -> tuple[schemas.BatchRequest, FloatArray]:
    lines = [line for line in body.split(b"\n") if line.strip()]
    if len(lines) < 2:
        raise _invalid((), "an NDJSON batch is an options line, then one pose per line: got fewer than 2 lines")
    check_count("poses", len(lines) - 1, max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
    try:
        header = json.loads(lines[0])
        poses = json.loads(b"[" + b",".join(lines[1:]) + b"]")
    except (ValueError, RecursionError) as error:
        raise _invalid((), f"not NDJSON (one JSON value per line): {error}", "json_invalid") from None
    options = _validated(BatchOptions, header, (0,))
    parsed = _validated(_POSES, poses, ("poses",))
    batch = schemas.BatchRequest.model_construct(**dict(options), poses=parsed)
    return batch, parse_poses(parsed, resolve_model(options.model))


def _npy_batch(request: Request, body: bytes) -> tuple[schemas.BatchRequest, FloatArray]:
    try:
        array = np.load(io.BytesIO(body), allow_pickle=False)
    except (ValueError, OSError, EOFError) as error:
        raise _invalid((), f"not a .npy array: {error}") from None
    if not isinstance(array, np.ndarray) or array.dtype.kind not in "fi" or array.ndim not in (2, 3):
        raise _invalid((), f"expected a float array of (N, 4, 4) or (N, 7), got {getattr(array, 'dtype', '?')}")
    if array.shape[1:] not in ((4, 4), (7,)) or len(array) == 0:
        raise _invalid((), f"expected (N, 4, 4) matrices or (N, 7) [x, y, z, w, qx, qy, qz] rows, got {array.shape}")
    check_count("poses", len(array), max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
    array = array.astype(np.float64, copy=False)
    if not np.isfinite(array).all():
        raise _invalid((), "the array has NaN or infinite values")
    options = _validated(BatchOptions, _query_options(request))
    try:
        poses = (
            poses_from_matrices(array)
            if array.ndim == 3
            else poses_from_positions_quaternions(array[:, :3], array[:, 3:])
        )
    except InvalidInputError as error:
        raise _invalid((), str(error)) from None
    return schemas.BatchRequest.model_construct(**dict(options), poses=[]), poses


def _query_options(request: Request) -> dict[str, Any]:
    query = request.query_params
    options: dict[str, Any] = {"model": query.get("model")}
    if "sequence" in query:
        if query["sequence"] not in ("true", "false"):
            raise _invalid(("sequence",), "sequence is true or false")
        options["sequence"] = query["sequence"] == "true"
    return options


PARSERS = {JSON: _json_batch, NDJSON: _ndjson_batch, NPY: _npy_batch}


async def batch_body(request: Request) -> tuple[schemas.BatchRequest, FloatArray]:
    """The request's options and (N, 4, 4) poses, parsed and validated in a worker thread."""
    media_type = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
    parser = PARSERS.get(JSON if media_type.endswith("+json") else media_type)
    if parser is None:
        raise HTTPException(415, f"the body must be {', '.join(PARSERS)}, not {media_type or 'none'}")
    return await run_in_threadpool(parser, request, await _read_body(request))


def _results(answers: list[IKAnswer]) -> list[schemas.BatchResult]:
    return [batch_result(answer) for answer in answers]


def _ndjson_lines(results: list[schemas.BatchResult], per_chunk: int = 1000) -> Iterator[bytes]:
    """One result per line, ``per_chunk`` lines per chunk (a sync iterator: Starlette runs it in a thread)."""
    for start in range(0, len(results), per_chunk):
        chunk = results[start : start + per_chunk]
        yield "".join(r.model_dump_json(exclude_none=True) + "\n" for r in chunk).encode()


def _npy_answer(model: ArmModel, answers: list[IKAnswer]) -> bytes:
    """A structured array, one record per pose (NaN and zero branch signs where the status is not ``ok``)."""
    dtype = [("status", "U11"), ("q", "<f8", (model.dof,)), ("phi", "<f8"), ("limit_margin", "<f8")]
    dtype += [("position_error", "<f8"), ("orientation_error", "<f8")]
    dtype += [("shoulder", "i1"), ("elbow", "i1"), ("wrist", "i1")]
    out = np.zeros(len(answers), dtype=dtype)
    out["status"] = [answer.status for answer in answers]
    for name in ("q", "phi", "limit_margin", "position_error", "orientation_error"):
        out[name] = np.nan
    for row, answer in enumerate(answers):
        if answer.status != "ok":
            continue
        best = answer.solutions[0]
        out["q"][row] = best.q
        out["phi"][row] = best.phi
        out["limit_margin"][row] = best.limit_margin
        out["position_error"][row] = best.position_error
        out["orientation_error"][row] = best.orientation_error
        out["shoulder"][row], out["elbow"][row], out["wrist"][row] = BRANCHES[best.branch]
    buffer = io.BytesIO()
    np.save(buffer, out, allow_pickle=False)
    return buffer.getvalue()


def wanted(request: Request) -> str:
    """The answer's media type from ``Accept`` (JSON unless NDJSON or .npy is asked for)."""
    accept = request.headers.get("accept", "")
    return NPY if NPY in accept else NDJSON if NDJSON in accept else JSON


_POSE_LINE = '{"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}'
_NDJSON_EXAMPLE = f'{{"model": "kuka-iiwa14", "sequence": true}}\n{_POSE_LINE}\n{_POSE_LINE}\n'
_BODY_DOC: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "content": {
            JSON: {"schema": {"$ref": "#/components/schemas/BatchRequest"}},
            NDJSON: {
                "schema": {"type": "string", "description": "options line (BatchOptions), then one Pose per line"},
                "example": _NDJSON_EXAMPLE,
            },
            NPY: {
                "schema": {"type": "string", "format": "binary"},
                "description": "float (N, 4, 4) or (N, 7) [x, y, z, w, qx, qy, qz]; ?model=ID&sequence=true|false",
            },
        },
    },
    "parameters": [
        {"name": "model", "in": "query", "required": False, "schema": {"type": "string"}, "example": "kuka-iiwa14"},
        {"name": "sequence", "in": "query", "required": False, "schema": {"type": "boolean"}},
    ],
}
_ANSWERS: dict[int | str, dict[str, Any]] = {
    **ERRORS,
    200: {
        "description": "JSON; or with Accept: application/x-ndjson one BatchResult per line (streamed); or with "
        "Accept: application/x-npy a structured array (status, q, phi, limit_margin, position_error, "
        "orientation_error, shoulder, elbow, wrist)",
        "content": {
            NDJSON: {
                "schema": {"type": "string"},
                "example": '{"status": "ok", "solution": {"q": [0.1, 0.2, 0.0, -1.2, 0.0, 1.1, 0.3], "...": "..."}}\n'
                '{"status": "unreachable", "solution": null, "detail": "the wrist centre is 0.2 m outside ..."}\n',
            },
            NPY: {"schema": {"type": "string", "format": "binary"}},
        },
    },
}


@router.post(
    "/v1/ik/batch",
    response_model=schemas.BatchResponse,
    tags=["kinematics"],
    summary="IK with phi optimised, for many poses (vectorised); JSON, NDJSON or .npy in and out",
    responses=_ANSWERS,
    openapi_extra=_BODY_DOC,
)
def ik_batch(
    work: Annotated[Work, Depends(guarded("batch"))],  # first: a slot before the body is parsed
    parsed: Annotated[tuple[schemas.BatchRequest, FloatArray], Depends(batch_body)],
    http: Request,
) -> Response:
    """One result per pose: ``ok`` with the best solution, ``unreachable`` or ``infeasible`` with a detail.

    With ``sequence``, each pose after the first minimises the joint distance to the previous answer, so a
    sequence of poses gives a continuous arm motion. At most ``SWIVEL_MAX_BATCH_POSES`` poses (default 10,000):
    more is a 413 ``too-large`` naming the cap (checked before the poses are validated). Large batches: send
    NDJSON (an options line, then a pose per line) or a ``.npy`` array (``?model=...``) and ask for NDJSON or
    ``.npy`` back with ``Accept`` (see the request and answer media types).
    """
    request, poses = parsed
    model = resolve_model(request.model)
    require_srs(model)
    objective = objective_of(request.objective)
    answers = solve_ik_batch(model, poses, objective, sequence=request.sequence, deadline=work.deadline)
    work.deadline.check()
    answer = wanted(http)
    if answer == NPY:
        return Response(_npy_answer(model, answers), media_type=NPY)
    results = _results(answers)
    if answer == NDJSON:
        return StreamingResponse(_ndjson_lines(results), media_type=NDJSON)
    return json_response(schemas.BatchResponse(results=results))  # serialised here, in the worker thread
