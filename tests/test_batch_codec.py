"""The bulk codec of /v1/ik/batch (swivel.api.batch_codec) against the schema models it replaces: the same poses in,
the same bytes out, and every doubtful body left to the schema path."""

from __future__ import annotations

import io
import json
import re

import numpy as np
import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import TypeAdapter, ValidationError

from swivel import load_model
from swivel.api import schemas
from swivel.api.batch_codec import columns_of, fast_poses, json_answer, ndjson_chunks, npy_answer
from swivel.api.poses import parse_poses
from swivel.api.routes import batch_result
from swivel.errors import InvalidInputError
from swivel.ik import solve_ik_batch
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.rotations import matrix_to_quaternion
from swivel.solvers.closed_form import BRANCHES

POSES = TypeAdapter(list[schemas.Pose])


def _random_poses(model_id: str, count: int, seed: int) -> np.ndarray:
    """Poses of random configurations (reachable), some moved out of reach, some at random orientations (often
    excluded by the limits for every phi)."""
    model = load_model(model_id)
    rng = np.random.default_rng(seed)
    lower, upper = np.nan_to_num(model.lower, nan=-np.pi), np.nan_to_num(model.upper, nan=np.pi)
    q = rng.uniform(np.maximum(lower, -np.pi), np.minimum(upper, np.pi), size=(count, 7))
    poses = forward_kinematics(model, q).pose.copy()
    poses[::7, :3, 3] *= 4.0  # out of reach
    rotations = np.linalg.qr(rng.normal(size=(count, 3, 3)))[0]
    rotations *= np.sign(np.linalg.det(rotations))[:, None, None]
    poses[1::3, :3, :3] = rotations[1::3]
    return poses


@pytest.fixture(scope="module", params=["kuka-iiwa14", "human-arm-left"])
def solved(request):  # type: ignore[no-untyped-def]
    model = load_model(request.param)
    answers = solve_ik_batch(model, _random_poses(request.param, 300, seed=3))
    assert {a.status for a in answers} == {"ok", "unreachable", "infeasible"}  # every kind of row is compared
    return model, answers


def test_json_answer_is_the_schema_models_bytes(solved):
    model, answers = solved
    expected = schemas.BatchResponse(results=[batch_result(a) for a in answers]).model_dump_json()
    assert json_answer(columns_of(answers, model.dof)) == expected.encode()


def test_ndjson_answer_is_the_schema_models_lines(solved):
    model, answers = solved
    expected = "".join(batch_result(a).model_dump_json(exclude_none=True) + "\n" for a in answers)
    chunks = list(ndjson_chunks(columns_of(answers, model.dof), per_chunk=128))
    assert len(chunks) == 3 and b"".join(chunks) == expected.encode()


def test_npy_answer_holds_the_json_values(solved):
    model, answers = solved
    records = np.load(io.BytesIO(npy_answer(columns_of(answers, model.dof))), allow_pickle=False)
    assert records.dtype.names == (
        *("status", "q", "phi", "limit_margin", "position_error", "orientation_error"),
        *("shoulder", "elbow", "wrist"),
    )
    for record, answer in zip(records, answers, strict=True):
        assert record["status"] == answer.status
        if answer.status != "ok":
            assert np.isnan(record["q"]).all() and np.isnan(record["phi"])
            assert (record["shoulder"], record["elbow"], record["wrist"]) == (0, 0, 0)
            continue
        best = answer.solutions[0]
        assert np.array_equal(record["q"], best.q) and record["phi"] == best.phi
        assert record["limit_margin"] == best.limit_margin
        assert (record["shoulder"], record["elbow"], record["wrist"]) == BRANCHES[best.branch]


def _pose_dicts(poses: np.ndarray, form: str) -> list[dict[str, object]]:
    if form == "matrix":
        return [{"matrix": p.tolist()} for p in poses]
    return [{"position": p[:3, 3].tolist(), "quaternion": matrix_to_quaternion(p[:3, :3]).tolist()} for p in poses]


@pytest.mark.parametrize("form", ["matrix", "position_quaternion"])
def test_fast_poses_equal_the_schema_paths(form):
    decoded = orjson.loads(json.dumps(_pose_dicts(_random_poses("kuka-iiwa14", 200, seed=5), form)))
    assert np.array_equal(fast_poses(decoded), parse_poses(POSES.validate_python(decoded)))


GOOD = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}


@pytest.mark.parametrize(
    "bad",
    [
        {"position": [0.5, True, 0.5], "quaternion": [0, 1, 0, 0]},  # a boolean is not a number
        {"position": [0.5, "0.1", 0.5], "quaternion": [0, 1, 0, 0]},  # nor is a string
        {"position": [0.5, None, 0.5], "quaternion": [0, 1, 0, 0]},
        {"position": [0.5, 0.1], "quaternion": [0, 1, 0, 0]},
        {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0], "phi": 0.1},  # an unknown field
        {"position": [0.5, 0.1, 0.5]},
        {"position": [0.5, 0.1, 0.5], "palm_normal": [1, 0, 0], "fingers": [0, 0, 1]},  # anatomical: schema path
        {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]},  # mixed forms, and 3 rows
        {"position": (0.5, 0.1, 0.5), "quaternion": [0, 1, 0, 0]},  # not a JSON array
        [0.5, 0.1, 0.5],
    ],
)
def test_doubtful_poses_go_down_the_schema_path(bad):
    assert fast_poses([GOOD, bad, GOOD]) is None
    assert fast_poses([]) is None and fast_poses("poses") is None


def test_fast_path_rejects_an_infinite_number():
    assert fast_poses([{"position": [0.5, 1e308 * 10, 0.5], "quaternion": [0, 1, 0, 0]}]) is None


def test_a_non_rotation_is_named_as_the_schema_path_names_it():
    bad = [GOOD, {"position": [0.5, 0.1, 0.5], "quaternion": [0, 2, 0, 0]}]
    with pytest.raises(InvalidInputError) as fast:
        fast_poses(bad)
    with pytest.raises(InvalidInputError) as schema:
        parse_poses(POSES.validate_python(bad))
    assert str(fast.value) == str(schema.value) and "poses[1]" in str(fast.value)


_ODD = st.sampled_from([True, None, "0.1", float("inf"), [0.1], 10**400])


@st.composite
def _pose_like(draw: st.DrawFn, form: str) -> dict[str, object]:
    """A pose of ``form`` (unit or not quite unit quaternion, rotation or not quite one), mostly well formed, at
    times with one odd value, a missing or an extra number, or an extra field."""
    numbers = st.floats(-1, 1, allow_nan=False) | st.integers(-1, 1)
    if form == "matrix":
        rotation = np.linalg.qr(np.array(draw(st.lists(st.floats(-1, 1), min_size=9, max_size=9))).reshape(3, 3))[0]
        matrix = np.eye(4)
        matrix[:3, :3] = rotation * draw(st.sampled_from([1.0, 1.0, -1.0, 1.01]))
        matrix[:3, 3] = draw(st.lists(numbers, min_size=3, max_size=3))
        pose: dict[str, object] = {"matrix": matrix.tolist()}
        rows: list[list[object]] = pose["matrix"]  # type: ignore[assignment]
    else:
        quaternion = np.array(draw(st.lists(st.floats(-1, 1), min_size=4, max_size=4))) + np.array([1e-3, 0, 0, 0])
        scale = draw(st.sampled_from([1.0, 1.0, 1.5]))
        pose = {
            "position": draw(st.lists(numbers, min_size=3, max_size=3)),
            "quaternion": (scale * quaternion / np.linalg.norm(quaternion)).tolist(),
        }
        rows = [pose["position"], pose["quaternion"]]  # type: ignore[list-item]
    change = draw(st.sampled_from(["none"] * 4 + ["odd", "drop", "add", "field"]))
    row = draw(st.sampled_from(rows))
    if change == "odd":
        row[draw(st.integers(0, len(row) - 1))] = draw(_ODD)
    elif change == "drop":
        row.pop()
    elif change == "add":
        row.append(0.0)
    elif change == "field":
        pose["extra"] = 1
    return pose


@settings(max_examples=150, deadline=None)
@given(
    st.sampled_from(["matrix", "position_quaternion"]).flatmap(
        lambda f: st.lists(_pose_like(f), min_size=1, max_size=4)
    )
)
def test_fast_path_takes_only_what_the_schema_takes_and_answers_alike(poses):
    """Whatever the fast path takes, the schema takes and turns into the same poses (or the same error)."""
    try:
        fast = fast_poses(poses)
    except InvalidInputError as error:
        fast = error
    if fast is None:
        return
    try:
        validated = POSES.validate_python(poses)
    except ValidationError as error:
        pytest.fail(f"the fast path took {poses} that the schema refuses: {error}")
    if isinstance(fast, InvalidInputError):
        with pytest.raises(InvalidInputError, match="^" + re.escape(str(fast)) + "$"):
            parse_poses(validated)
    else:
        assert np.array_equal(fast, parse_poses(validated))
