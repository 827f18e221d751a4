"""Built-in models and model specifications (a built-in id, a built-in with overrides, or an inline model).

A specification is plain data, as it arrives from JSON:

* ``"human-arm-left"``
* ``{"id": "human-arm-left", "height": 1.80}``, ``{"id": ..., "lengths": {"upper_arm": 0.3, ...}}``,
  ``{"id": ..., "limits": [[lower, upper], ...7]}`` [m, rad]
* ``{"name": ..., "dh_convention": "modified" | "standard", "joints": [{"name", "a", "alpha", "d",
  "theta_offset", "lower", "upper"}, ...7], "base": {"matrix": 4x4}, "tool": {"matrix": 4x4}, "up": [3],
  "coupled_limits": [{"name", "coefficients": [7], "lower", "upper"}],
  "wrist_region": {"name", "flexion": [lower, upper], "deviation": [lower, upper]}}`` (joints 6, 7)
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import replace
from functools import lru_cache
from typing import Any

import numpy as np

from swivel.errors import InvalidModelError, UnknownModelError
from swivel.kinematics.model import ArmModel, CoupledLimit, Joint, WristRegion
from swivel.models.human_arm import human_arm, seed_arm
from swivel.models.kuka import KUKA_IDS, kuka_iiwa

_HUMAN_IDS = {"human-arm-left": "left", "human-arm-right": "right", "human-arm-seed": "seed"}
#: Human models: their hand frame is anatomical (z toward the fingertips, x out of the palm).
HUMAN_MODEL_IDS: tuple[str, ...] = tuple(_HUMAN_IDS)
BUILTIN_MODEL_IDS: tuple[str, ...] = (*_HUMAN_IDS, *KUKA_IDS)

#: An unknown id is echoed in the error up to this many characters (a 7 MB id was echoed whole).
MAX_ECHOED_ID = 64


def _builtin_factory(model_id: str) -> Callable[..., ArmModel]:
    if model_id in _HUMAN_IDS:
        side = _HUMAN_IDS[model_id]
        if side == "seed":
            return seed_arm
        return lambda **kw: human_arm(side=side, **kw)
    if model_id in KUKA_IDS:
        return lambda **kw: kuka_iiwa(model_id)
    shown = (
        repr(model_id)
        if len(model_id) <= MAX_ECHOED_ID
        else f"{model_id[:MAX_ECHOED_ID]!r}... ({len(model_id)} characters)"
    )
    raise UnknownModelError(f"unknown model {shown}; built-in models are {', '.join(BUILTIN_MODEL_IDS)}")


def _limits(value: Any, dof: int) -> list[tuple[float, float]]:
    try:
        pairs = [(float(lo), float(hi)) for lo, hi in value]
    except (TypeError, ValueError) as exc:
        raise InvalidModelError("limits must be a list of [lower, upper] pairs [rad]") from exc
    if len(pairs) != dof:
        raise InvalidModelError(f"limits must have {dof} [lower, upper] pairs, got {len(pairs)}")
    for index, (lo, hi) in enumerate(pairs, start=1):
        if np.isnan(lo) or np.isnan(hi) or not lo <= hi:
            raise InvalidModelError(f"joint {index}: limits [{lo}, {hi}] admit nothing")
    return pairs


def builtin_model(
    model_id: str,
    height: float | None = None,
    lengths: dict[str, float] | None = None,
    limits: list[tuple[float, float]] | None = None,
) -> ArmModel:
    """A built-in model, optionally scaled (human arms only) or with replaced joint limits [rad]."""
    factory = _builtin_factory(model_id)
    if (height is not None or lengths is not None) and model_id not in _HUMAN_IDS:
        raise InvalidModelError(f"height and lengths apply to the human arms only, not {model_id!r}")
    kwargs: dict[str, Any] = {}
    if model_id in _HUMAN_IDS:
        kwargs = {"height": height, "lengths": lengths}
    model = factory(**kwargs)
    if limits is None:
        return model
    pairs = _limits(limits, model.dof)
    joints = tuple(replace(j, lower=lo, upper=hi) for j, (lo, hi) in zip(model.joints, pairs, strict=True))
    return replace(model, joints=joints)


def _matrix(value: Any, label: str) -> np.ndarray:
    matrix = value.get("matrix") if isinstance(value, dict) else value
    array = np.asarray(matrix, dtype=float)
    if array.shape != (4, 4):
        raise InvalidModelError(f'{label} must be {{"matrix": 4x4}}, got shape {array.shape}')
    return array


def inline_model(spec: dict[str, Any]) -> ArmModel:
    """An :class:`ArmModel` from an inline definition (see module docstring)."""
    try:
        joints = tuple(
            Joint(
                name=str(j["name"]),
                a=float(j.get("a", 0.0)),
                alpha=float(j.get("alpha", 0.0)),
                d=float(j.get("d", 0.0)),
                theta_offset=float(j.get("theta_offset", 0.0)),
                lower=float(j.get("lower", -np.inf)),
                upper=float(j.get("upper", np.inf)),
                velocity=None if j.get("velocity") is None else float(j["velocity"]),
            )
            for j in spec["joints"]
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise InvalidModelError(f"inline model joints are malformed: {exc}") from exc
    coupled = _coupled_limits(spec.get("coupled_limits") or [])
    region = _wrist_region(spec.get("wrist_region"))
    base = _matrix(spec["base"], "base") if spec.get("base") is not None else np.eye(4)
    tool = _matrix(spec["tool"], "tool") if spec.get("tool") is not None else np.eye(4)
    up = np.asarray(spec["up"], dtype=float) if spec.get("up") is not None else np.array([0.0, 0.0, 1.0])
    return ArmModel(
        name=str(spec.get("name") or "inline model"),
        dh_convention=spec.get("dh_convention", "modified"),
        joints=joints,
        base=base,
        tool=tool,
        up=up,
        coupled_limits=coupled,
        wrist_region=region,
    )


def _wrist_region(spec: Any) -> WristRegion | None:
    """A wrist region from ``{"name", "flexion": [lower, upper], "deviation": [lower, upper]}`` [rad]."""
    if spec is None:
        return None
    try:
        (f_lo, f_hi), (d_lo, d_hi) = spec["flexion"], spec["deviation"]
        return WristRegion(str(spec.get("name") or "wrist_region"), float(f_lo), float(f_hi), float(d_lo), float(d_hi))
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise InvalidModelError(
            f"wrist_region is malformed (need flexion and deviation [lower, upper]): {exc}"
        ) from exc


def _coupled_limits(specs: Any) -> tuple[CoupledLimit, ...]:
    """Coupled limits from ``[{"name", "coefficients": [7], "lower", "upper"}]`` [rad]."""
    try:
        return tuple(
            CoupledLimit(
                name=str(c.get("name") or f"coupled_{i + 1}"),
                coefficients=tuple(float(v) for v in c["coefficients"]),
                lower=float(c["lower"]),
                upper=float(c["upper"]),
            )
            for i, c in enumerate(specs)
        )
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise InvalidModelError(f"coupled_limits are malformed (need coefficients, lower, upper): {exc}") from exc


@lru_cache(maxsize=512)
def _model_from_json(canonical: str) -> ArmModel:
    spec = json.loads(canonical)
    if isinstance(spec, str):
        return builtin_model(spec)
    if "joints" in spec:
        return inline_model(spec)
    if "id" in spec:
        return builtin_model(spec["id"], spec.get("height"), spec.get("lengths"), spec.get("limits"))
    raise InvalidModelError('a model is a built-in id, {"id": ...} with overrides, or an inline definition')


def load_model(spec: str | dict[str, Any]) -> ArmModel:
    """Resolve a model specification (cached: repeated specifications share one model and its geometry)."""
    try:
        canonical = json.dumps(spec, sort_keys=True, allow_nan=True)
    except (TypeError, ValueError) as exc:
        raise InvalidModelError(f"model specification is not plain data: {exc}") from exc
    return _model_from_json(canonical)
