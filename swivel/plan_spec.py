"""A plan spec (plain JSON data: a trajectory endpoint's body plus ``"type": "joint" | "cartesian"``) read into
the use case's input types (:mod:`swivel.plan`), without the HTTP schemas.

It accepts what the endpoints accept, as strictly: unknown fields, missing required fields, values of another
JSON type (``true`` or ``"0.1"`` is no number, ``"off"`` no boolean), NaN, Infinity and out-of-range sizes are
an :class:`~swivel.errors.InvalidInputError` of one line, ``invalid spec: <where>: <what>``, the place written
as a dotted path (``limits.jerk.3``, ``poses.0.quaternion``).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping
from typing import Any

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
from swivel.kinematics.model import MAX_ANGLE, MAX_LENGTH, ArmModel
from swivel.kinematics.pose import poses_from_matrices, poses_from_positions_quaternions
from swivel.kinematics.rotations import FloatArray
from swivel.models import HUMAN_MODEL_IDS, load_model
from swivel.plan import CartesianPlanInput, Include, JointPlanInput
from swivel.solvers.closed_form import require_srs
from swivel.trajectories import CartesianLimits, KinematicLimits, PhiPolicy, limits_for

#: The endpoints' size bounds (a larger request is a mistake or an attack, refused before any work).
MAX_WAYPOINTS = 1_000
MAX_POSES = 100_000
MAX_SAMPLE_RATE = 10_000.0  # [Hz]
MAX_DURATION = 1e6  # [s]
JOINTS = 7
_INCLUDES: dict[str, Include] = {"phi": "phi", "hand_pose": "hand_pose"}
_JOINT_FIELDS = {"model", "waypoints", "limits", "start", "target", "optimise", "duration", "sample_rate", "include"}
_CARTESIAN_FIELDS = {
    "model", "poses", "interpolation", "phi_policy", "q0", "limits", "cartesian_limits", "sample_rate", "include"
}  # fmt: skip
_PHI_FIELDS = {"fixed": {"phi"}, "interpolate": {"phis"}, "closest_q": set(), "max_margin": set()}


def _invalid(where: str, what: str) -> InvalidInputError:
    return InvalidInputError(f"invalid spec: {where or 'spec'}: {what}")


def _type_name(value: object) -> str:
    return (
        "null"
        if value is None
        else {bool: "boolean", str: "string", list: "array", dict: "object"}.get(
            type(value), "number" if isinstance(value, int | float) else type(value).__name__
        )
    )


def _fields(value: object, where: str, allowed: Collection[str], required: Collection[str] = ()) -> Mapping[str, Any]:
    """``value`` as a JSON object with only ``allowed`` fields, the ``required`` ones present."""
    if not isinstance(value, dict):
        raise _invalid(where, f"expected an object, got {_type_name(value)}")
    for key in value:
        if key not in allowed:
            raise _invalid(_at(where, key), f"unknown field (allowed: {', '.join(sorted(allowed))})")
    for key in sorted(required):
        if key not in value:
            raise _invalid(_at(where, key), "field required")
    return value


def _at(where: str, key: object) -> str:
    return f"{where}.{key}" if where else str(key)


def _number(value: object, where: str, gt: float | None = None, bound: float | None = None) -> float:
    """A finite JSON number (an integer is one), ``> gt`` and ``|value| <= bound`` when given."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _invalid(where, f"expected a number, got {_type_name(value)}")
    number = float(value)
    if not math.isfinite(number):
        raise _invalid(where, "expected a finite number, got NaN or Infinity")
    if gt is not None and not number > gt:
        raise _invalid(where, f"must be greater than {gt:g}, got {number:g}")
    if bound is not None and abs(number) > bound:
        raise _invalid(where, f"must be at most {bound:g} in size, got {number:g}")
    return number


def _array(value: object, where: str, lo: int, hi: int) -> list[Any]:
    if not isinstance(value, list):
        raise _invalid(where, f"expected an array, got {_type_name(value)}")
    if not lo <= len(value) <= hi:
        size = f"{lo} items" if lo == hi else f"{lo} to {hi} items"
        raise _invalid(where, f"expected {size}, got {len(value)}")
    return value


def _vector(value: object, where: str, size: int, gt: float | None = None, bound: float | None = None) -> list[float]:
    return [_number(v, _at(where, i), gt, bound) for i, v in enumerate(_array(value, where, size, size))]


def _joint_vector(value: object, where: str) -> list[float] | None:
    return None if value is None else _vector(value, where, JOINTS)


_COUPLED_FIELDS = {"name", "coefficients", "lower", "upper"}
_JOINT_NUMBERS = {"a": MAX_LENGTH, "alpha": None, "d": MAX_LENGTH, "theta_offset": None, "lower": None, "upper": None}


def _string(value: object, where: str, longest: int) -> None:
    if not isinstance(value, str) or not 1 <= len(value) <= longest:
        raise _invalid(where, f"expected a string of 1 to {longest} characters, got {_type_name(value)}")


def _matrix(value: object, where: str) -> None:
    pose = _fields(value, where, {"matrix"}, {"matrix"})
    for r, row in enumerate(_array(pose["matrix"], f"{where}.matrix", 4, 4)):
        _vector(row, f"{where}.matrix.{r}", 4)


def _inline_joint(value: object, where: str) -> None:
    joint = _fields(value, where, {"name", "velocity", *_JOINT_NUMBERS}, {"name"})
    _string(joint["name"], f"{where}.name", 64)
    for key, bound in _JOINT_NUMBERS.items():
        if joint.get(key) is not None:
            _number(joint[key], f"{where}.{key}", bound=bound)
    if joint.get("velocity") is not None:
        _number(joint["velocity"], f"{where}.velocity", gt=0)


def _inline_model(spec: Mapping[str, Any]) -> None:
    """The structure the endpoints' inline model schema enforces (the registry checks the geometry)."""
    keys = {"name", "dh_convention", "joints", "coupled_limits", "wrist_region", "base", "tool", "up"}
    spec = _fields(spec, "model", keys, {"dh_convention", "joints"})
    if "name" in spec:
        _string(spec["name"], "model.name", 128)
    if spec["dh_convention"] not in ("modified", "standard"):
        raise _invalid("model.dh_convention", f"expected modified or standard, got {spec['dh_convention']!r}")
    for i, joint in enumerate(_array(spec["joints"], "model.joints", JOINTS, JOINTS)):
        _inline_joint(joint, f"model.joints.{i}")
    for i, limit in enumerate(_array(spec.get("coupled_limits") or [], "model.coupled_limits", 0, 8)):
        where = f"model.coupled_limits.{i}"
        limit = _fields(limit, where, _COUPLED_FIELDS, _COUPLED_FIELDS)
        _string(limit["name"], f"{where}.name", 64)
        _vector(limit["coefficients"], f"{where}.coefficients", JOINTS)
        _number(limit["lower"], f"{where}.lower", bound=MAX_ANGLE)
        _number(limit["upper"], f"{where}.upper", bound=MAX_ANGLE)
    if spec.get("wrist_region") is not None:
        bounds = {"flexion", "deviation"}
        region = _fields(spec["wrist_region"], "model.wrist_region", {"name", *bounds}, bounds)
        if "name" in region:
            _string(region["name"], "model.wrist_region.name", 64)
        for key in ("flexion", "deviation"):
            _vector(region[key], f"model.wrist_region.{key}", 2)
    for key in ("base", "tool"):
        if spec.get(key) is not None:
            _matrix(spec[key], f"model.{key}")
    if spec.get("up") is not None:
        _vector(spec["up"], "model.up", 3)


def _builtin_override(spec: Mapping[str, Any]) -> None:
    spec = _fields(spec, "model", {"id", "height", "lengths", "limits"}, {"id"})
    _string(spec["id"], "model.id", 1_000)
    if spec.get("height") is not None:
        _number(spec["height"], "model.height", gt=0)
    if spec.get("lengths") is not None:
        lengths = _fields(spec["lengths"], "model.lengths", {"upper_arm", "forearm", "hand"})
        for key, value in lengths.items():
            if value is not None:
                _number(value, f"model.lengths.{key}", gt=0)
    if spec.get("limits") is not None:
        for i, pair in enumerate(_array(spec["limits"], "model.limits", JOINTS, JOINTS)):
            _vector(pair, f"model.limits.{i}", 2)


def _model(value: object) -> ArmModel:
    """The model of a built-in id, a built-in with overrides or an inline definition: its structure checked as
    the endpoints' schemas check it, its geometry by the registry."""
    if isinstance(value, dict):
        (_inline_model if "joints" in value else _builtin_override)(value)
    elif not isinstance(value, str):
        raise _invalid("model", f"expected a model id or an object, got {_type_name(value)}")
    try:
        return load_model(value)
    except (TypeError, ValueError, KeyError, AttributeError, IndexError) as exc:
        if isinstance(exc, InvalidInputError):
            raise
        raise _invalid("model", f"malformed model definition: {exc}") from exc


def _limits(model: ArmModel, value: object) -> KinematicLimits:
    spec = _fields(value, "limits", {"velocity", "acceleration", "jerk"}, {"acceleration", "jerk"})
    velocity = spec.get("velocity")
    return limits_for(
        model,
        None if velocity is None else _vector(velocity, "limits.velocity", JOINTS, gt=0),
        _vector(spec["acceleration"], "limits.acceleration", JOINTS, gt=0),
        _vector(spec["jerk"], "limits.jerk", JOINTS, gt=0),
    )


def _common(spec: Mapping[str, Any]) -> tuple[float, tuple[Include, ...]]:
    """The sample rate [Hz] and the extra per-sample outputs."""
    rate = _number(spec.get("sample_rate", 100.0), "sample_rate", gt=0, bound=MAX_SAMPLE_RATE)
    include = []
    for i, item in enumerate(_array(spec.get("include", []), "include", 0, MAX_POSES)):
        if not isinstance(item, str) or item not in _INCLUDES:
            raise _invalid(f"include.{i}", f"expected one of {', '.join(_INCLUDES)}, got {item!r}")
        include.append(_INCLUDES[item])
    return rate, tuple(include)


def _boolean(value: object, where: str) -> bool:
    if not isinstance(value, bool):
        raise _invalid(where, f"expected a boolean, got {_type_name(value)}")
    return value


def joint_plan_input(spec: Mapping[str, Any]) -> JointPlanInput:
    """A joint plan's input from its spec (the joint endpoint's body).

    Raises:
        InvalidInputError: The spec is malformed (where and what), or the model is invalid.
    """
    spec = _fields(spec, "", _JOINT_FIELDS, {"model", "waypoints", "limits"})
    model = _model(spec["model"])
    rows = _array(spec["waypoints"], "waypoints", 2, MAX_WAYPOINTS)
    waypoints = [_vector(w, f"waypoints.{i}", JOINTS) for i, w in enumerate(rows)]
    ends = {}
    for end in ("start", "target"):
        state = spec.get(end)
        state = {} if state is None else _fields(state, end, {"velocity", "acceleration"})
        ends[end] = [_joint_vector(state.get(k), f"{end}.{k}") for k in ("velocity", "acceleration")]
    duration = spec.get("duration")
    rate, include = _common(spec)
    return JointPlanInput(
        model=model,
        waypoints=waypoints,
        limits=_limits(model, spec["limits"]),
        start_velocity=ends["start"][0],
        start_acceleration=ends["start"][1],
        target_velocity=ends["target"][0],
        target_acceleration=ends["target"][1],
        optimise=_boolean(spec.get("optimise", True), "optimise"),
        duration=None if duration is None else _number(duration, "duration", gt=0, bound=MAX_DURATION),
        sample_rate=rate,
        include=include,
    )


def _anatomical_pose(pose: Mapping[str, Any], model: ArmModel, where: str) -> FloatArray:
    if model.id not in HUMAN_MODEL_IDS:
        raise InvalidInputError(
            f"{where}: palm_normal and fingers describe a human hand; model {model.id or model.name!r} is not a "
            "human arm (give a matrix or a position and quaternion)"
        )
    vectors = [_vector(pose[k], _at(where, k), 3) for k in ("position", "palm_normal", "fingers")]
    try:
        return pose_from_hand_vectors(*vectors)
    except InvalidInputError as exc:
        raise InvalidInputError(f"{where}: {exc}") from exc


def _poses(value: object, model: ArmModel) -> FloatArray:
    """(N, 4, 4) ``transform_hand_to_world`` from matrices, positions and quaternions, or hand vectors."""
    items = _array(value, "poses", 2, MAX_POSES)
    out = np.empty((len(items), 4, 4))
    matrices: dict[int, list[list[float]]] = {}
    quaternions: dict[int, tuple[list[float], list[float]]] = {}
    for i, item in enumerate(items):
        where = f"poses.{i}"
        if isinstance(item, dict) and "matrix" in item:
            pose = _fields(item, where, {"matrix"}, {"matrix"})
            rows = _array(pose["matrix"], f"{where}.matrix", 4, 4)
            matrices[i] = [_vector(row, f"{where}.matrix.{r}", 4) for r, row in enumerate(rows)]
        elif isinstance(item, dict) and ("palm_normal" in item or "fingers" in item):
            keys = {"position", "palm_normal", "fingers"}
            out[i] = _anatomical_pose(_fields(item, where, keys, keys), model, f"poses[{i}]")
        else:
            pose = _fields(item, where, {"position", "quaternion"}, {"position", "quaternion"})
            position = _vector(pose["position"], f"{where}.position", 3)
            quaternions[i] = (position, _vector(pose["quaternion"], f"{where}.quaternion", 4))
    if matrices:
        out[list(matrices)] = poses_from_matrices(list(matrices.values()))
    if quaternions:
        positions, rotations = zip(*quaternions.values(), strict=True)
        out[list(quaternions)] = poses_from_positions_quaternions(list(positions), list(rotations))
    return out


def _phi_policy(value: object) -> PhiPolicy:
    if not isinstance(value, dict) or value.get("type") not in _PHI_FIELDS:
        raise _invalid("phi_policy", f"expected an object with type one of {', '.join(_PHI_FIELDS)}")
    kind = value["type"]
    spec = _fields(value, f"phi_policy[{kind}]", {"type", *_PHI_FIELDS[kind]}, {"type", *_PHI_FIELDS[kind]})
    if kind == "fixed":
        return PhiPolicy(kind="fixed", phi=_number(spec["phi"], "phi_policy.phi", bound=MAX_ANGLE))
    if kind == "interpolate":
        phis = _array(spec["phis"], "phi_policy.phis", 2, MAX_POSES)
        values = tuple(_number(p, f"phi_policy.phis.{i}", bound=MAX_ANGLE) for i, p in enumerate(phis))
        return PhiPolicy(kind="interpolate", phis=values)
    return PhiPolicy(kind=kind)


def cartesian_plan_input(spec: Mapping[str, Any]) -> CartesianPlanInput:
    """A Cartesian plan's input from its spec (the Cartesian endpoint's body; the model must be an SRS arm).

    Raises:
        InvalidInputError: The spec or a pose is malformed (where and what), or the model is invalid.
        NotSRSError: The model is not an SRS arm.
    """
    spec = _fields(spec, "", _CARTESIAN_FIELDS, {"model", "poses", "limits"})
    model = _model(spec["model"])
    interpolation = spec.get("interpolation", "linear")
    if interpolation not in ("linear", "none"):
        raise _invalid("interpolation", f"expected linear or none, got {interpolation!r}")
    policy = _phi_policy(spec.get("phi_policy", {"type": "closest_q"}))
    require_srs(model)
    bounds = spec.get("cartesian_limits")
    bounds = {} if bounds is None else _fields(bounds, "cartesian_limits", {"speed", "acceleration"})
    speed, acceleration = (bounds.get(k) for k in ("speed", "acceleration"))
    rate, include = _common(spec)
    return CartesianPlanInput(
        model=model,
        poses=_poses(spec["poses"], model),
        limits=_limits(model, spec["limits"]),
        interpolation=interpolation,
        phi_policy=policy,
        q0=_joint_vector(spec.get("q0"), "q0"),
        cartesian_limits=CartesianLimits(
            speed=None if speed is None else _number(speed, "cartesian_limits.speed", gt=0),
            acceleration=None if acceleration is None else _number(acceleration, "cartesian_limits.acceleration", gt=0),
        ),
        sample_rate=rate,
        include=include,
    )


def plan_input(spec: object) -> JointPlanInput | CartesianPlanInput:
    """The use case's input of a plan spec: an endpoint's body plus ``"type": "joint" | "cartesian"``.

    Raises:
        InvalidInputError: Not such an object, or malformed (``invalid spec: <where>: <what>``).
    """
    if not isinstance(spec, dict) or spec.get("type") not in ("joint", "cartesian"):
        raise InvalidInputError('the spec must be a JSON object with "type": "joint" or "cartesian"')
    body = {k: v for k, v in spec.items() if k != "type"}
    return joint_plan_input(body) if spec["type"] == "joint" else cartesian_plan_input(body)
