"""The trajectory answer (build + JSON) of the shared builder (swivel/plan_answer.py, via the route's
``answer``) against the route's previous one, in one run, on the endpoints' examples at 1 kHz; and whether the
two give the same bytes. ``python -m benchmarks.plan_answer``; process CPU time, medians."""

from __future__ import annotations

import copy
import statistics
import time
from collections.abc import Callable
from typing import Any

from benchmarks.baseline import old_trajectory_answer
from swivel.api import trajectory_routes as routes
from swivel.api import trajectory_schemas as ts

REPEATS = 15


def _median_cpu(*works: Callable[[], Any]) -> list[float]:
    """Median process CPU time [s] of each of ``works``, run in turn (so that load on the machine hits all)."""
    runs: list[list[float]] = [[] for _ in works]
    for _ in range(REPEATS):
        for work, times in zip(works, runs, strict=True):
            start = time.process_time()
            work()
            times.append(time.process_time() - start)
    return [statistics.median(times) for times in runs]


def rows() -> list[tuple[str, str, str, str]]:
    cases = [
        ("joint, phi + hand_pose", ts.JointTrajectoryRequest, routes.plan_joint_request, ["phi", "hand_pose"]),
        ("cartesian, phi", ts.CartesianTrajectoryRequest, routes.plan_cartesian_request, ["phi"]),
    ]
    out = []
    for name, schema, plan_request, include in cases:
        body = copy.deepcopy(schema.model_config["json_schema_extra"]["examples"][0])
        plan = plan_request(schema.model_validate({**body, "include": include, "sample_rate": 1000}))  # type: ignore[operator]
        new, old = _median_cpu(
            lambda: routes.answer(plan).model_dump_json(),  # noqa: B023
            lambda: old_trajectory_answer.answer(plan).model_dump_json(),  # noqa: B023
        )
        same = routes.answer(plan).model_dump_json() == old_trajectory_answer.answer(plan).model_dump_json()
        samples = f"{plan.samples.t.size} samples"
        timing = f"{new * 1e3:.2f} ms (before {old * 1e3:.2f})"
        out.append((f"answer {name}", samples, timing, f"x{new / old:.2f}, same bytes: {same}"))
    return out


if __name__ == "__main__":
    for row in rows():
        print(" | ".join(row))
