"""What the load test sends: one entry per scenario (add ``/v1/trajectories/joint`` as one more entry)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from swivel import forward_kinematics, load_model

SEED = 20261214


@dataclass(frozen=True)
class Scenario:
    name: str
    path: str
    body: Callable[[], dict[str, Any]]


def _poses(count: int) -> list[dict[str, Any]]:
    """Reachable, limit-feasible poses of the left human arm (FK of random in-limit joint values)."""
    model = load_model("human-arm-left")
    rng = np.random.default_rng(SEED)
    q = model.lower + rng.uniform(0.2, 0.8, (count, 7)) * (model.upper - model.lower)
    return [{"matrix": m.tolist()} for m in forward_kinematics(model, q).pose]


def _ik_at_phi() -> dict[str, Any]:
    return {"model": "human-arm-left", "pose": _poses(1)[0], "phi": -2.7958}


def _ik_optimised() -> dict[str, Any]:
    return {"model": "human-arm-left", "pose": _poses(1)[0]}


def _ik_batch() -> dict[str, Any]:
    return {"model": "human-arm-left", "poses": _poses(100)}


def _joint_trajectory() -> dict[str, Any]:
    from swivel.api.trajectory_schemas import JointTrajectoryRequest

    example = JointTrajectoryRequest.model_config["json_schema_extra"]["examples"][0]
    return dict(example)


SCENARIOS = [
    Scenario("ik, phi given", "/v1/ik", _ik_at_phi),
    Scenario("ik, phi optimised", "/v1/ik", _ik_optimised),
    Scenario("ik/batch, 100 poses", "/v1/ik/batch", _ik_batch),
    Scenario("trajectories/joint, 3 waypoints, 100 Hz", "/v1/trajectories/joint", _joint_trajectory),
]
