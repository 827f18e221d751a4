"""The bulk codec of ``POST /v1/ik/batch``: JSON and NDJSON poses into arrays, answers out of arrays, no per-pose
pydantic model on either side.

Request side: :func:`fast_poses` turns a decoded list of poses of one form (all ``{"matrix"}`` or all
``{"position", "quaternion"}``) into (N, 4, 4) ``transform_hand_to_world`` [m] after checking, in bulk, what the
request schema would check (exact keys, arrays of exact lengths, numbers and not booleans or strings, finite);
the pose checks of the core (orthonormal rotation, unit quaternion, last row, distance) are the vectorised
:mod:`swivel.kinematics.pose` ones. Anything else (a mixed batch, anatomical poses, any doubt) answers ``None``
and the caller validates through the schema models, so bad input gets exactly the problem details and error
locations of the schema path.

Answer side: :class:`BatchColumns` holds the answers as columns (one array per field); :func:`json_answer`,
:func:`ndjson_chunks` and :func:`npy_answer` write them with orjson (the bytes of the schema models' own
``model_dump_json``: same keys, order and float text) or as a NumPy structured array.
"""

from __future__ import annotations

import io
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from itertools import chain
from operator import attrgetter
from typing import Any

import numpy as np
import orjson

from swivel.ik import IKAnswer
from swivel.kinematics.pose import poses_from_matrices, poses_from_positions_quaternions
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import BRANCHES

_NUMBERS = {int, float}
#: The key sets of the pose forms the fast path takes, and the (field, length) pairs of each.
_FORMS: dict[frozenset[str], tuple[tuple[str, int], ...]] = {
    frozenset({"position", "quaternion"}): (("position", 3), ("quaternion", 4)),
    frozenset({"matrix"}): (("matrix", 4),),
}


def _lists_of(items: list[Any], length: int) -> bool:
    """Whether every item is a list (a JSON array) of ``length`` items."""
    return set(map(type, items)) == {list} and set(map(len, items)) == {length}


def _column(poses: list[dict[str, Any]], name: str, length: int) -> FloatArray | None:
    """One field of every pose as a float array (N, length) or (N, 4, 4) for ``matrix``; None when one of them
    is not what the schema takes (exact lengths, JSON numbers: int or float, not bool, finite)."""
    values = [pose[name] for pose in poses]
    if not _lists_of(values, length):
        return None
    flat = list(chain.from_iterable(values))
    if name == "matrix":  # 4 rows of 4 numbers
        if not _lists_of(flat, 4):
            return None
        flat = list(chain.from_iterable(flat))
    if not set(map(type, flat)) <= _NUMBERS:
        return None
    try:
        array = np.array(flat, dtype=float)
    except OverflowError:  # an integer past the float range
        return None
    if not np.isfinite(array).all():
        return None
    return array.reshape(len(poses), 4, 4) if name == "matrix" else array.reshape(len(poses), length)


def fast_poses(poses: object) -> FloatArray | None:
    """(N, 4, 4) validated poses from decoded JSON poses of one form; None where the schema path must decide.

    Args:
        poses: The decoded ``poses`` value of a request (a list of dicts from the JSON parser).

    Returns:
        ``transform_hand_to_world`` [m], shape (N, 4, 4); or None (not a non-empty list of dicts of one of the
        forms of ``_FORMS`` with well-typed finite arrays).

    Raises:
        InvalidInputError: A well-formed pose that is not a pose (a non-rotation, a non-unit quaternion, ...),
            named by its index, as the schema path names it.
    """
    if not isinstance(poses, list) or not poses or set(map(type, poses)) != {dict}:
        return None
    forms = set(map(frozenset, poses))
    if len(forms) != 1 or (fields := _FORMS.get(forms.pop())) is None:
        return None
    columns = [_column(poses, name, length) for name, length in fields]
    if any(column is None for column in columns):
        return None
    if len(columns) == 1:
        return poses_from_matrices(columns[0])
    return poses_from_positions_quaternions(columns[0], columns[1])


def decode(body: bytes) -> Any:
    """``body`` decoded by orjson; None when orjson refuses it (the caller's own parser then names the error)."""
    try:
        return orjson.loads(body)
    except orjson.JSONDecodeError:
        return None


#: The branch labels as the answers write them (index as ``BRANCHES``).
_BRANCH_DICTS = tuple({"shoulder": s, "elbow": e, "wrist": w} for s, e, w in BRANCHES)


@dataclass(frozen=True, slots=True)
class BatchColumns:
    """A batch's answers as columns (row i is pose i); NaN, branch -1 and empty flags where not ``ok``.

    Attributes:
        status: Per pose ``ok``, ``unreachable`` or ``infeasible``.
        q: Joint values [rad], shape (N, dof).
        phi: Swivel angle [rad], (N,).
        limit_margin: Normalised limit margin, (N,).
        position_error: [m], (N,).
        orientation_error: [rad], (N,).
        branch: Index into ``BRANCHES``, (N,).
        within_limits: (N,) bools.
        singular: Per pose the singularity flags met.
        detail: Per pose why it did not solve (None where ``ok``).
    """

    status: list[str]
    q: FloatArray
    phi: FloatArray
    limit_margin: FloatArray
    position_error: FloatArray
    orientation_error: FloatArray
    branch: np.ndarray
    within_limits: np.ndarray
    singular: list[tuple[str, ...]]
    detail: list[str | None]

    @property
    def ok(self) -> np.ndarray:
        """Which rows solved, (N,) bools."""
        return self.branch >= 0


_SCALARS = ("phi", "limit_margin", "position_error", "orientation_error")
_FIELDS = attrgetter(*_SCALARS, "branch", "within_limits")


def columns_of(answers: Sequence[IKAnswer], dof: int, details: bool = True) -> BatchColumns:
    """The best solution of every answer, as columns (see :class:`BatchColumns`).

    Args:
        answers: From :func:`swivel.ik.solve_ik_batch`.
        dof: Joints of the model.
        details: Say why each unsolved pose did not solve (the JSON answers do; ``.npy`` has no such field).
    """
    count = len(answers)
    best = [answer.solutions[0] if answer.status == "ok" else None for answer in answers]
    rows = [i for i, solution in enumerate(best) if solution is not None]
    solved = [solution for solution in best if solution is not None]
    q = np.full((count, dof), np.nan)
    scalars = np.full((count, len(_SCALARS) + 2), np.nan)
    if solved:
        q[rows] = np.concatenate([s.q for s in solved]).reshape(len(solved), dof)
        fields = np.fromiter(chain.from_iterable(map(_FIELDS, solved)), float, count=scalars.shape[1] * len(solved))
        scalars[rows] = fields.reshape(len(solved), scalars.shape[1])
    branch = np.where(np.isnan(scalars[:, -2]), -1, scalars[:, -2]).astype(np.int64)
    return BatchColumns(
        status=[answer.status for answer in answers],
        q=q,
        branch=branch,
        within_limits=scalars[:, -1] == 1.0,
        singular=[s.singular if s is not None else () for s in best],
        detail=[
            None if s is not None or not details else answer.reason() for s, answer in zip(best, answers, strict=True)
        ],
        **{name: np.ascontiguousarray(scalars[:, k]) for k, name in enumerate(_SCALARS)},
    )


#: One solved row of the answer, as ``BatchResult.model_dump_json`` writes it (``%b``: the values' JSON text).
_OK_ROW = (
    b'{"status":"ok","solution":{"q":[%b],"limit_margin":%b,"phi":%b,"branch":%b,"within_limits":%b,'
    b'"position_error":%b,"orientation_error":%b,"singular":%b}%b}'
)
_BRANCH_TEXTS = tuple(orjson.dumps(label) for label in _BRANCH_DICTS)
_BOOL_TEXTS = (b"false", b"true")


def _texts(values: np.ndarray) -> list[bytes]:
    """The JSON text of each number of a 1-D float array (orjson's float text: the schema models' too)."""
    return orjson.dumps(values, option=orjson.OPT_SERIALIZE_NUMPY)[1:-1].split(b",")


def _row_texts(columns: BatchColumns, start: int, stop: int, exclude_none: bool) -> list[bytes]:
    """Rows ``start:stop`` as ``BatchResult`` JSON texts (without null fields with ``exclude_none``)."""
    part = slice(start, stop)
    q = orjson.dumps(np.ascontiguousarray(columns.q[part]), option=orjson.OPT_SERIALIZE_NUMPY)[2:-2].split(b"],[")
    margin, phi = _texts(columns.limit_margin[part]), _texts(columns.phi[part])
    position, orientation = _texts(columns.position_error[part]), _texts(columns.orientation_error[part])
    branch, within = columns.branch[part].tolist(), columns.within_limits[part].tolist()
    tail = b"" if exclude_none else b',"detail":null'
    singular: dict[tuple[str, ...], bytes] = {}
    out: list[bytes] = []
    for k, row in enumerate(range(start, stop)):
        if branch[k] < 0:
            failed = {"status": columns.status[row], "solution": None, "detail": columns.detail[row]}
            out.append(orjson.dumps({k: v for k, v in failed.items() if v is not None} if exclude_none else failed))
            continue
        flags = columns.singular[row]
        if flags not in singular:
            singular[flags] = orjson.dumps(flags)
        values = (q[k], margin[k], phi[k], _BRANCH_TEXTS[branch[k]], _BOOL_TEXTS[within[k]], position[k])
        out.append(_OK_ROW % (*values, orientation[k], singular[flags], tail))
    return out


def json_answer(columns: BatchColumns) -> bytes:
    """The ``BatchResponse`` JSON document (what ``BatchResponse.model_dump_json()`` writes)."""
    return b'{"results":[' + b",".join(_row_texts(columns, 0, len(columns.status), exclude_none=False)) + b"]}"


def ndjson_chunks(columns: BatchColumns, per_chunk: int = 1000) -> Iterator[bytes]:
    """One ``BatchResult`` per line without its null fields, ``per_chunk`` lines a chunk (a sync iterator:
    Starlette runs it in a worker thread)."""
    count = len(columns.status)
    for start in range(0, count, per_chunk):
        yield b"\n".join(_row_texts(columns, start, min(count, start + per_chunk), exclude_none=True)) + b"\n"


def npy_answer(columns: BatchColumns) -> bytes:
    """A structured ``.npy`` array, one record per pose: status, q [rad], phi [rad], limit_margin,
    position_error [m], orientation_error [rad], shoulder, elbow, wrist (NaN and zero signs where not ``ok``)."""
    dof = columns.q.shape[1]
    dtype = [("status", "U11"), ("q", "<f8", (dof,)), ("phi", "<f8"), ("limit_margin", "<f8")]
    dtype += [("position_error", "<f8"), ("orientation_error", "<f8")]
    dtype += [("shoulder", "i1"), ("elbow", "i1"), ("wrist", "i1")]
    out = np.zeros(len(columns.status), dtype=dtype)
    out["status"] = columns.status
    for name in ("q", "phi", "limit_margin", "position_error", "orientation_error"):
        out[name] = getattr(columns, name)
    ok = columns.ok
    signs = np.asarray(BRANCHES, dtype=np.int8)[columns.branch[ok]]
    for k, name in enumerate(("shoulder", "elbow", "wrist")):
        out[name][ok] = signs[:, k]
    buffer = io.BytesIO()
    np.save(buffer, out, allow_pickle=False)
    return buffer.getvalue()


@dataclass
class StageTimes:
    """Wall and thread-CPU time of a request's stages, for its ``Server-Timing`` header ([ms] there)."""

    stages: dict[str, tuple[float, float]] = field(default_factory=dict)

    @contextmanager
    def stage(self, name: str) -> Iterator[None]:
        """Time the block as stage ``name`` (wall [s] and the CPU of the thread running it [s])."""
        wall, cpu = time.perf_counter(), time.thread_time()
        yield
        self.stages[name] = (time.perf_counter() - wall, time.thread_time() - cpu)

    def header(self) -> str:
        """``parse;dur=1.2, parse-cpu;dur=1.1, solve;dur=...`` (RFC-style ``Server-Timing``, durations in ms)."""
        return ", ".join(
            f"{name};dur={1e3 * wall:.2f}, {name}-cpu;dur={1e3 * cpu:.2f}" for name, (wall, cpu) in self.stages.items()
        )
