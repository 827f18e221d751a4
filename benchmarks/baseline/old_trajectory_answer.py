"""The trajectory endpoints' answer before ``swivel/plan_answer.py`` (kept for the benchmark's comparison): the
samples unvalidated, but each hand pose a validated ``PoseOut`` and the top level a validated response."""

from __future__ import annotations

import numpy as np

from swivel.api import trajectory_schemas as ts
from swivel.api.routes import pose_out
from swivel.plan import Plan


def answer(plan: Plan) -> ts.TrajectoryResponse:
    phi, hand, samples = plan.sample_phi, plan.sample_hand, plan.samples
    out = ts.SamplesOut.model_construct(
        t=samples.t.tolist(),
        q=samples.q.tolist(),
        qd=samples.qd.tolist(),
        qdd=samples.qdd.tolist(),
        qddd=samples.qddd.tolist(),
        phi=None if phi is None else [None if np.isnan(v) else v for v in phi.tolist()],
        hand_pose=None if hand is None else [pose_out(m) for m in hand],
    )
    return ts.TrajectoryResponse(
        duration=plan.duration,
        waypoint_times=plan.waypoint_times.tolist(),
        joint_names=plan.model.joint_names,
        samples=out,
        stop_and_go_duration=plan.stop_and_go_duration,
        minimum_duration=plan.minimum_duration,
        branch=plan.branch,
    )
