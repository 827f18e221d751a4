"""Acceptance: everyday tasks stated in world terms with the anatomical pose input, on both built-in arms.

Each task is a hand position and the directions of the palm normal and the fingers in the left arm's base
frame (X forward, Y left = lateral, Z up), scaled to the model's segments; the right arm gets the mirror image
(y -> -y). Feasible tasks must have a positive limit margin at the max-margin optimum and, with the ``natural``
objective, an elbow below the shoulder-wrist line where a person's would be. Impossible ones must be
infeasible with the blocking joint named.
"""

import numpy as np
import pytest

from swivel import Objective, forward_kinematics, load_model, pose_from_hand_vectors, resolve
from swivel.solvers.coupled import total_margin
from swivel.solvers.redundancy import blocking_message

ARMS = {"left": 1.0, "right": -1.0}


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def task(model, name):
    """(position [m], palm_normal, fingers) of task ``name`` for the left arm of ``model``'s size."""
    g = model.srs
    l1, l2, l3 = g.upper_arm, g.forearm, float(np.linalg.norm(model.tool[:3, 3]))
    s = l1 / 0.327  # distances to the face and the other shoulder scale with the person (0.327 m: 1.759 m)
    forward, down, up, medial = np.eye(3)[0], -np.eye(3)[2], np.eye(3)[2], -np.eye(3)[1]
    elbow_at_side = np.array([0.0, 0.0, -l1])
    inward = unit([np.cos(np.radians(20)), -np.sin(np.radians(20)), 0])  # forearm 20 deg toward the midline
    outward = unit([np.cos(np.radians(30)), np.sin(np.radians(30)), 0])  # hand turned 30 deg out
    to_mouth = unit([0.0, -0.8, 0.6])
    tasks = {
        # elbow at the side flexed 90 deg, palm down, fingers forward (toward the keyboard's middle)
        "typing": (elbow_at_side + (l2 + l3) * inward, down, inward),
        # elbow at the side flexed 90 deg, thumb up: the palm faces the midline
        "handshake": (elbow_at_side + (l2 + l3) * forward, medial, forward),
        # elbow at the side, palm up, the hand turned out a little as a waiter's
        "carrying a tray": (elbow_at_side + np.array([0.05, 0, 0]) + (l2 + l3) * outward, up, outward),
        # at shoulder height, elbow nearly straight, palm down
        "reaching forward palm down": ((0.9 * (l1 + l2) + l3) * forward, down, forward),
        # the hand in front of the mouth, fingers toward it, palm toward the face
        "hand to mouth": (np.array([0.18, -0.13, 0.05]) * s, -forward, to_mouth),
        # the hand behind the head, palm on the hair, fingers toward the midline
        "combing the back of the head": (np.array([-0.06, -0.14, 0.24]) * s, forward, medial),
        # the hand on the front of the other shoulder, palm down
        "reaching to the opposite shoulder": (np.array([0.10, -0.30, -0.02]) * s, down, unit([-0.4, -0.9, 0])),
        # impossible: thumb turned down and in, palm up and out (about 135 deg of supination)
        "forearm rotated past its range": (elbow_at_side + (l2 + l3) * forward, unit([0, 1, 1]), forward),
        # impossible: reaching forward with the hand bent back 90 deg (fingers up, palm forward)
        "wrist bent back past extension": ((l1 + l2 - 0.02) * forward + l3 * up, forward, up),
    }
    return tasks[name]


FEASIBLE = [
    "typing",
    "handshake",
    "carrying a tray",
    "reaching forward palm down",
    "hand to mouth",
    "combing the back of the head",
    "reaching to the opposite shoulder",
]
ELBOW_DOWN = [name for name in FEASIBLE if name != "combing the back of the head"]  # the comb lifts the elbow
IMPOSSIBLE = {"forearm rotated past its range": "forearm_pronation", "wrist bent back past extension": "wrist_flexion"}


def pose_of(model, side, name):
    position, palm, fingers = task(model, name)
    mirror = np.array([1.0, ARMS[side], 1.0])
    return pose_from_hand_vectors(position * mirror, palm * mirror, fingers * mirror)[None]


@pytest.mark.parametrize("side", ARMS)
@pytest.mark.parametrize("name", FEASIBLE)
def test_everyday_task_is_feasible_with_a_margin(side, name):
    model = load_model(f"human-arm-{side}")
    resolution = resolve(model, pose_of(model, side, name))
    assert resolution.status == ["ok"], blocking_message(model, resolution, 0)
    q = resolution.best_q[0, resolution.best_branch[0]]
    assert model.within_limits(q)
    assert total_margin(model, q, skip_elbow=False) > 0.02


@pytest.mark.parametrize("side", ARMS)
@pytest.mark.parametrize("name", ELBOW_DOWN)
def test_natural_elbow_is_below_the_shoulder_wrist_line(side, name):
    model = load_model(f"human-arm-{side}")
    resolution = resolve(model, pose_of(model, side, name), Objective("natural"))
    assert resolution.status == ["ok"]
    fk = forward_kinematics(model, resolution.best_q[0, resolution.best_branch[0]])
    shoulder, elbow, wrist = fk.shoulder[0], fk.elbow[0], fk.wrist[0]
    axis = unit(wrist - shoulder)
    foot = shoulder + ((elbow - shoulder) @ axis) * axis
    assert (elbow - foot)[2] < -0.02  # at least 2 cm below the line


@pytest.mark.parametrize("side", ARMS)
@pytest.mark.parametrize("name", IMPOSSIBLE)
def test_impossible_task_is_infeasible_naming_the_blocking_joint(side, name):
    model = load_model(f"human-arm-{side}")
    resolution = resolve(model, pose_of(model, side, name))
    assert resolution.status == ["infeasible"]
    assert IMPOSSIBLE[name] in blocking_message(model, resolution, 0)


@pytest.mark.parametrize("side", ARMS)
def test_elbow_hyperextension_is_outside_the_limits(side):
    # No hand pose needs a hyperextended elbow (the same wrist distance has a flexed solution), so the
    # hyperextended configuration itself is checked: FK reports it outside, naming the elbow.
    from swivel.kinematics.limit_check import violations

    model = load_model(f"human-arm-{side}")
    q = np.radians([0, 60, 0, -15, 0, 0, 0])
    assert not model.within_limits(q)
    assert [v.name for v in violations(model, q)] == ["elbow_flexion"]


@pytest.mark.parametrize("side", ARMS)
def test_wrist_bent_back_names_the_wrist_region(side):
    model = load_model(f"human-arm-{side}")
    resolution = resolve(model, pose_of(model, side, "wrist bent back past extension"))
    assert "wrist region wrist_region (joints 6 and 7)" in blocking_message(model, resolution, 0)
