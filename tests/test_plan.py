"""The planning use case (swivel.plan): core inputs in, the same plan as the planners, budgets known before."""

import numpy as np

from swivel import forward_kinematics, load_model
from swivel.plan import CartesianPlanInput, JointPlanInput, path_grid_points, plan_joint, plan_path
from swivel.trajectories import CartesianLimits, limits_for, plan_waypoints

IIWA = load_model("kuka-iiwa14")
LIMITS = limits_for(IIWA, None, [5.0] * 7, [50.0] * 7)
WAYPOINTS = np.array([[0.0] * 7, [0.4, 0.3, -0.2, -1.0, 0.1, 0.5, 0.0], [0.8, 0.1, 0.0, -1.4, 0.2, 0.2, 0.3]])


def test_joint_plan_is_the_planners_plan_with_the_included_outputs():
    plan = plan_joint(JointPlanInput(IIWA, WAYPOINTS, LIMITS, sample_rate=200.0, include=("phi", "hand_pose")))
    assert plan.kind == "joint" and plan.duration == plan_waypoints(WAYPOINTS, LIMITS).duration
    np.testing.assert_allclose(plan.samples.q[[0, -1]], WAYPOINTS[[0, -1]], atol=1e-12)
    fk = forward_kinematics(IIWA, plan.samples.q)
    np.testing.assert_allclose(plan.sample_hand, fk.pose)
    assert plan.sample_phi is not None and plan.sample_phi.shape == plan.samples.t.shape
    bare = plan_joint(JointPlanInput(IIWA, WAYPOINTS, LIMITS))
    assert bare.sample_phi is None and bare.sample_hand is None and bare.minimum_duration == bare.duration


def test_cartesian_plan_follows_the_hand_path_and_its_grid_is_counted_before():
    q0 = np.array([0.3, 0.7, 0.2, -1.3, 0.4, 0.3, 0.2])
    start = forward_kinematics(IIWA, q0).pose[0]
    end = start.copy()
    end[:3, 3] += [0.0, 0.05, -0.03]
    poses = np.stack([start, end])
    plan = plan_path(
        CartesianPlanInput(IIWA, poses, LIMITS, q0=q0, cartesian_limits=CartesianLimits(speed=0.2), include=("phi",))
    )
    assert plan.kind == "cartesian" and plan.branch is not None and plan.sample_hand is None
    np.testing.assert_allclose(forward_kinematics(IIWA, plan.samples.q[-1]).pose[0], end, atol=1e-9)
    assert plan.hand_speed is not None and plan.hand_speed.max() <= 0.2 * (1 + 1e-9)
    longer = np.stack([start, end, start])
    assert path_grid_points(longer, "linear") > path_grid_points(poses, "linear") >= 65
