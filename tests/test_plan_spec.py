"""swivel.plan_spec (a plan spec read into the use case's inputs without the HTTP layer) and
swivel.plan_answer (the one answer builder): they agree with the trajectory endpoints' schemas and routes."""

import copy
import json
from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.api import trajectory_routes as routes
from swivel.api import trajectory_schemas as ts
from swivel.errors import InvalidInputError, NotSRSError
from swivel.plan import plan_joint
from swivel.plan_answer import plan_answer, without_none
from swivel.plan_spec import cartesian_plan_input, joint_plan_input, plan_input

EXAMPLES = Path(__file__).parent.parent / "docs" / "examples"


def _example(schema):
    return copy.deepcopy(schema.model_config["json_schema_extra"]["examples"][0])


def _assert_same_input(ours, theirs):
    assert type(ours) is type(theirs)
    for field in fields(ours):
        a, b = getattr(ours, field.name), getattr(theirs, field.name)
        if field.name == "limits":
            for name in ("lower", "upper", "velocity", "acceleration", "jerk"):
                np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
        elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
            np.testing.assert_array_equal(a, b)
        elif field.name == "model" and a is not b:  # an inline model: the route's spec has its defaults filled in
            assert (a.name, a.dh_convention, a.joints, a.coupled_limits) == (
                b.name,
                b.dh_convention,
                b.joints,
                b.coupled_limits,
            )
            for part in ("base", "tool", "up"):
                np.testing.assert_array_equal(getattr(a, part), getattr(b, part))
        else:
            assert a == b, field.name


def _inline_iiwa():
    """The iiwa 14 as an inline definition, with every optional part of one."""
    model = load_model("kuka-iiwa14")
    joints = [
        {
            "name": j.name,
            "a": j.a,
            "alpha": j.alpha,
            "d": j.d,
            "lower": j.lower,
            "upper": j.upper,
            "velocity": j.velocity,
        }
        for j in model.joints
    ]
    coupled = [{"name": "sum13", "coefficients": [1, 0, 1, 0, 0, 0, 0], "lower": -3.0, "upper": 3.0}]
    return {
        "name": "iiwa inline",
        "dh_convention": model.dh_convention,
        "joints": joints,
        "coupled_limits": coupled,
        "base": {"matrix": model.base.tolist()},
        "tool": {"matrix": model.tool.tolist()},
        "up": model.up.tolist(),
    }


def _specs():
    bodies = [("joint", _example(ts.JointTrajectoryRequest)), ("cartesian", _example(ts.CartesianTrajectoryRequest))]
    bodies.append(("joint", {**_example(ts.JointTrajectoryRequest), "model": _inline_iiwa()}))
    override = {"id": "human-arm-left", "height": 1.62}
    bodies.append(("cartesian", {**_example(ts.CartesianTrajectoryRequest), "model": override}))
    for path in sorted(EXAMPLES.glob("*.json")):
        spec = json.loads(path.read_text())
        bodies.append((spec.pop("type"), spec))
    return bodies


@pytest.mark.parametrize(("kind", "body"), _specs())
def test_a_spec_reads_into_the_input_the_route_makes_of_the_same_body(kind, body):
    if kind == "joint":
        expected = routes.joint_input(ts.JointTrajectoryRequest.model_validate(body))
    else:
        expected = routes.cartesian_input(ts.CartesianTrajectoryRequest.model_validate(body))
    _assert_same_input(plan_input({"type": kind, **body}), expected)


def test_poses_of_every_kind_in_one_spec():
    body = _example(ts.CartesianTrajectoryRequest)
    model = load_model(body["model"])
    hand = forward_kinematics(model, np.array(body["q0"])).pose.reshape(4, 4)
    anatomical = {
        "position": hand[:3, 3].tolist(),
        "palm_normal": hand[:3, 0].tolist(),
        "fingers": hand[:3, 2].tolist(),
    }
    body["poses"] = [{"matrix": hand.tolist()}, body["poses"][0], anatomical]
    poses = cartesian_plan_input(body).poses
    np.testing.assert_allclose(poses[0], hand, atol=1e-12)
    np.testing.assert_allclose(poses[2], hand, atol=1e-9)
    expected = routes.cartesian_input(ts.CartesianTrajectoryRequest.model_validate(body)).poses
    np.testing.assert_array_equal(poses, expected)


def test_hand_vectors_need_a_human_arm_and_the_closed_form_an_srs_one():
    body = _example(ts.CartesianTrajectoryRequest)
    body["model"] = "kuka-iiwa14"
    body["poses"][0] = {"position": [0.5, 0, 0.5], "palm_normal": [1, 0, 0], "fingers": [0, 0, 1]}
    with pytest.raises(InvalidInputError, match=r"poses\[0\]: palm_normal and fingers describe a human hand"):
        cartesian_plan_input(body)
    inline = load_model("kuka-iiwa14")
    joints = [{"name": j.name, "a": 0.1 * (i == 1), "d": j.d, "alpha": j.alpha} for i, j in enumerate(inline.joints)]
    body["model"] = {"name": "offset", "dh_convention": inline.dh_convention, "joints": joints}
    with pytest.raises(NotSRSError):
        cartesian_plan_input(body)


@pytest.mark.parametrize(
    "model",
    [{"id": "human-arm-left", "lengths": "long"}, {"id": "human-arm-left", "height": "tall"}, {"joints": 3}],
)
def test_a_malformed_model_is_an_invalid_input_not_a_crash(model):
    body = {**_example(ts.JointTrajectoryRequest), "model": model}
    with pytest.raises(InvalidInputError):
        joint_plan_input(body)


def test_the_answer_builder_is_the_routes_and_drops_only_null_fields():
    body = {**_example(ts.JointTrajectoryRequest), "include": ["phi"], "waypoints": [[0] * 7, [0.5] + [0] * 6]}
    plan = plan_joint(joint_plan_input(body))
    answer = plan_answer(plan)
    assert json.loads(routes.answer(plan).model_dump_json()) == answer
    assert answer["branch"] is None and answer["samples"]["hand_pose"] is None
    assert None in answer["samples"]["phi"]  # a straight arm at the start: phi undefined
    trimmed = without_none(answer)
    assert "branch" not in trimmed and "hand_pose" not in trimmed["samples"]
    assert trimmed["samples"]["phi"] == answer["samples"]["phi"]
