"""The answer of a plan as plain data: what the trajectory endpoints return and ``swivel plan`` writes as JSON
(one builder, so that the two stay the same)."""

from __future__ import annotations

from typing import Any

import numpy as np

from swivel.kinematics.rotations import FloatArray, matrix_to_quaternion
from swivel.plan import Plan


def pose_answers(matrices: FloatArray) -> list[dict[str, list[Any]]]:
    """4x4 ``transform_hand_to_world`` (N, 4, 4) as their matrix, position [m] and quaternion [w, x, y, z]
    (converted in one batch: the answer's bulk when hand poses are included)."""
    quaternions = matrix_to_quaternion(matrices[:, :3, :3]).tolist()
    positions = matrices[:, :3, 3].tolist()
    return [
        {"matrix": m, "position": p, "quaternion": q}
        for m, p, q in zip(matrices.tolist(), positions, quaternions, strict=True)
    ]


def samples_answer(plan: Plan) -> dict[str, Any]:
    """t [s], q [rad], qd, qdd, qddd per sample, and phi [rad] (None where undefined) and hand poses when
    included (else None)."""
    samples, phi, hand = plan.samples, plan.sample_phi, plan.sample_hand
    return {
        "t": samples.t.tolist(),
        "q": samples.q.tolist(),
        "qd": samples.qd.tolist(),
        "qdd": samples.qdd.tolist(),
        "qddd": samples.qddd.tolist(),
        "phi": None if phi is None else [None if np.isnan(v) else v for v in phi.tolist()],
        "hand_pose": None if hand is None else pose_answers(hand),
    }


def plan_answer(plan: Plan) -> dict[str, Any]:
    """The answer of a plan: duration [s], waypoint times [s], joint names, samples, and (None when they do not
    apply) the stop-and-go and minimum durations [s] of joint plans and the branch of Cartesian plans."""
    return {
        "duration": float(plan.duration),
        "waypoint_times": plan.waypoint_times.tolist(),
        "joint_names": list(plan.model.joint_names),
        "samples": samples_answer(plan),
        "stop_and_go_duration": _optional_float(plan.stop_and_go_duration),
        "minimum_duration": _optional_float(plan.minimum_duration),
        "branch": None if plan.branch is None else int(plan.branch),
    }


def without_none(answer: dict[str, Any]) -> dict[str, Any]:
    """``answer`` without its None fields (at any depth; None items of lists, like an undefined phi, stay)."""
    return {k: without_none(v) if isinstance(v, dict) else v for k, v in answer.items() if v is not None}


def _optional_float(value: float | None) -> float | None:
    return None if value is None else float(value)
