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
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.responses import StreamingResponse
from pydantic import TypeAdapter, ValidationError
from starlette.exceptions import HTTPException

from swivel.api import schemas
from swivel.api.batch_codec import (
    StageTimes,
    columns_of,
    decode,
    fast_poses,
    json_answer,
    ndjson_chunks,
    npy_answer,
)
from swivel.api.limits import check_count, max_batch_poses
from swivel.api.poses import parse_poses
from swivel.api.routes import ERRORS, objective_of, resolve_model
from swivel.api.work import BODY_MODELS, Work, _read_body, guarded
from swivel.errors import InvalidInputError
from swivel.ik import solve_ik_batch
from swivel.kinematics.pose import poses_from_matrices, poses_from_positions_quaternions
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import require_srs

router = APIRouter()

JSON, NDJSON, NPY = "application/json", "application/x-ndjson", "application/x-npy"
_POSES = TypeAdapter(list[schemas.Pose])
#: The request schema's own cap on ``poses`` (past it the schema path answers, whatever the service's cap).
_SCHEMA_MAX_POSES = next(
    m.max_length for m in schemas.BatchRequest.model_fields["poses"].metadata if hasattr(m, "max_length")
)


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
    data = decode(body)
    if isinstance(data, dict) and isinstance(poses := data.get("poses"), list):
        check_count("poses", len(poses), max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
        fast = _fast_batch({k: v for k, v in data.items() if k != "poses"}, poses)
        if fast is not None:
            return fast
    return _json_batch_checked(request, body)


def _json_batch_checked(request: Request, body: bytes) -> tuple[schemas.BatchRequest, FloatArray]:
    """The schema path: every pose through its pydantic model (what bad input's problem details come from)."""
    try:
        data = json.loads(body)
    except (ValueError, RecursionError) as error:
        raise _invalid((), str(error), "json_invalid") from None
    poses = data.get("poses") if isinstance(data, dict) else None
    if isinstance(poses, list):  # the cap before the full validation: 100,001 poses are a 413, not a 422
        check_count("poses", len(poses), max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
    batch = _validated(schemas.BatchRequest, data)
    return batch, parse_poses(batch.poses, resolve_model(batch.model))


def _fast_batch(options: Any, poses: list[Any]) -> tuple[schemas.BatchRequest, FloatArray] | None:
    """The bulk path (:mod:`swivel.api.batch_codec`) for options and decoded poses the schema would take as they
    are; None sends the request down the schema path (which names what is wrong)."""
    if len(poses) > _SCHEMA_MAX_POSES:
        return None
    try:
        parsed = BatchOptions.model_validate(options)
    except ValidationError:
        return None
    resolve_model(parsed.model)  # first, as on the schema path: an unknown model is named before a bad pose
    array = fast_poses(poses)
    if array is None:
        return None
    return schemas.BatchRequest.model_construct(**dict(parsed), poses=[]), array


def _ndjson_lines_of(request: Request, body: bytes) -> list[bytes]:
    lines = [line for line in body.split(b"\n") if line.strip()]
    if len(lines) < 2:
        raise _invalid((), "an NDJSON batch is an options line, then one pose per line: got fewer than 2 lines")
    check_count("poses", len(lines) - 1, max_batch_poses(request), "SWIVEL_MAX_BATCH_POSES")
    return lines


def _ndjson_batch(request: Request, body: bytes) -> tuple[schemas.BatchRequest, FloatArray]:
    lines = _ndjson_lines_of(request, body)
    header, poses = decode(lines[0]), decode(b"[" + b",".join(lines[1:]) + b"]")
    fast = _fast_batch(header, poses) if isinstance(header, dict) and isinstance(poses, list) else None
    return fast if fast is not None else _ndjson_batch_checked(lines)


def _ndjson_batch_checked(lines: list[bytes]) -> tuple[schemas.BatchRequest, FloatArray]:
    """The schema path of an NDJSON batch (see :func:`_json_batch_checked`)."""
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


Parsed = tuple[schemas.BatchRequest, FloatArray, StageTimes]


def _timed_parse(parser: Any, request: Request, body: bytes) -> Parsed:
    times = StageTimes()
    with times.stage("parse"):
        options, poses = parser(request, body)
    return options, poses, times


async def batch_body(request: Request) -> Parsed:
    """The request's options and (N, 4, 4) poses, parsed and validated in a worker thread (and how long it took)."""
    media_type = (request.headers.get("content-type") or "").split(";")[0].strip().lower()
    parser = PARSERS.get(JSON if media_type.endswith("+json") else media_type)
    if parser is None:
        raise HTTPException(415, f"the body must be {', '.join(PARSERS)}, not {media_type or 'none'}")
    return await run_in_threadpool(_timed_parse, parser, request, await _read_body(request))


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
        "headers": {
            "Server-Timing": {
                "description": "wall and CPU ms of the stages: parse, parse-cpu, solve, solve-cpu, shape, shape-cpu",
                "schema": {"type": "string"},
            }
        },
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
    parsed: Annotated[Parsed, Depends(batch_body)],
    http: Request,
) -> Response:
    """One result per pose: ``ok`` with the best solution, ``unreachable`` or ``infeasible`` with a detail.

    With ``sequence``, each pose after the first minimises the joint distance to the previous answer, so a
    sequence of poses gives a continuous arm motion. At most ``SWIVEL_MAX_BATCH_POSES`` poses (default 10,000):
    more is a 413 ``too-large`` naming the cap (checked before the poses are validated). Large batches: send
    NDJSON (an options line, then a pose per line) or a ``.npy`` array (``?model=...``) and ask for NDJSON or
    ``.npy`` back with ``Accept`` (see the request and answer media types). The ``Server-Timing`` header gives
    the wall and CPU milliseconds of the parse, the solve and the shaping of the answer (an NDJSON answer's lines
    are written while it streams, after the header).
    """
    request, poses, times = parsed
    with times.stage("solve"):
        model = resolve_model(request.model)
        require_srs(model)
        objective = objective_of(request.objective)
        answers = solve_ik_batch(model, poses, objective, sequence=request.sequence, deadline=work.deadline)
        work.deadline.check()
    answer = wanted(http)
    with times.stage("shape"):  # in the worker thread, not on the event loop
        columns = columns_of(answers, model.dof, details=answer != NPY)
        body = None if answer == NDJSON else npy_answer(columns) if answer == NPY else json_answer(columns)
    headers = {"Server-Timing": times.header()}
    if body is None:
        return StreamingResponse(ndjson_chunks(columns), media_type=NDJSON, headers=headers)
    return Response(body, media_type=answer, headers=headers)
