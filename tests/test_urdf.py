"""URDF chains: FK equals the DH model's FK, safe parsing, unsupported joints, IK on a URDF chain."""

from __future__ import annotations

import numpy as np
import pytest

from swivel import InvalidModelError, forward_kinematics, load_model
from swivel.models.franka import franka_panda
from swivel.solvers.numeric.chain import chain_forward, chain_from_model
from swivel.solvers.numeric.ipopt import IpoptIKInput, solve_ipopt
from swivel.solvers.numeric.mujoco_model import mujoco_hand_pose
from swivel.solvers.numeric.urdf import chain_from_urdf, chain_urdf, matrix_rpy, rpy_matrix

HALF_PI = "1.5707963267948966"

# The Panda as its makers' URDF describes it (origins in xyz/rpy, all axes z), written by hand here: an
# independent description of the arm that franka_panda() gives by DH rows.
PANDA_URDF = f"""<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link0"/> <link name="panda_link1"/> <link name="panda_link2"/> <link name="panda_link3"/>
  <link name="panda_link4"/> <link name="panda_link5"/> <link name="panda_link6"/> <link name="panda_link7"/>
  <link name="panda_link8"/>
  <joint name="panda_joint1" type="revolute"><parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint2" type="revolute"><parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint3" type="revolute"><parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint4" type="revolute"><parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint5" type="revolute"><parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/></joint>
  <joint name="panda_joint6" type="revolute"><parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/></joint>
  <joint name="panda_joint7" type="revolute"><parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="{HALF_PI} 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/></joint>
  <joint name="panda_joint8" type="fixed"><parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/></joint>
</robot>
"""


def test_handwritten_panda_urdf_fk_equals_the_dh_model():
    chain = chain_from_urdf(PANDA_URDF, "panda_link0", "panda_link8")
    model = franka_panda()
    assert chain.dof == 7 and chain.joint_names[0] == "panda_joint1"
    np.testing.assert_allclose(chain.lower, model.lower)
    np.testing.assert_allclose(chain.upper, model.upper)
    rng = np.random.default_rng(3)
    for q in rng.uniform(model.lower, model.upper, (50, 7)):
        np.testing.assert_allclose(chain_forward(chain, q), forward_kinematics(model, q).pose[0], atol=1e-12)


@pytest.mark.parametrize("model_id", ["kuka-iiwa14", "human-arm-right"])
def test_generated_urdf_round_trip(model_id):
    """DH model -> URDF text -> chain: the same FK (offsets, base and tool folded into the origins)."""
    model = load_model(model_id)
    chain = chain_from_urdf(chain_urdf(chain_from_model(model)), "base_link", "hand")
    rng = np.random.default_rng(4)
    for q in rng.uniform(model.lower, model.upper, (30, 7)):
        np.testing.assert_allclose(chain_forward(chain, q), forward_kinematics(model, q).pose[0], atol=1e-12)
        np.testing.assert_allclose(mujoco_hand_pose(chain, q), forward_kinematics(model, q).pose[0], atol=1e-12)


# The KUKA LBR iiwa 14 R820 as ROS-Industrial's kuka_experimental URDF describes it (every frame aligned with the
# base at q = 0, joint axes along z, +y, -y: not DH), written by hand here: an independent description of the arm
# that load_model("kuka-iiwa14") gives by DH rows.
IIWA14_URDF = """<?xml version="1.0"?>
<robot name="lbr_iiwa_14_r820">
  <link name="base_link"/> <link name="link_1"/> <link name="link_2"/> <link name="link_3"/> <link name="link_4"/>
  <link name="link_5"/> <link name="link_6"/> <link name="link_7"/> <link name="tool0"/>
  <joint name="joint_a1" type="revolute"><parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835298641951802"/></joint>
  <joint name="joint_a2" type="revolute"><parent link="link_1"/><child link="link_2"/>
    <origin xyz="0 0 0.2025" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835298641951802"/></joint>
  <joint name="joint_a3" type="revolute"><parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.2045" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453292519943295"/></joint>
  <joint name="joint_a4" type="revolute"><parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089969389957472"/></joint>
  <joint name="joint_a5" type="revolute"><parent link="link_4"/><child link="link_5"/>
    <origin xyz="0 0 0.1845" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2689280275926285"/></joint>
  <joint name="joint_a6" type="revolute"><parent link="link_5"/><child link="link_6"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.356194490192345"/></joint>
  <joint name="joint_a7" type="revolute"><parent link="link_6"/><child link="link_7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.356194490192345"/></joint>
  <joint name="joint_a7-tool0" type="fixed"><parent link="link_7"/><child link="tool0"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/></joint>
</robot>
"""


def test_urdf_iiwa14_is_detected_srs_with_the_dh_closed_form():
    """SRS structure is detected from the axes, not assumed from DH: the URDF iiwa gets the closed form and phi,
    and its answers equal the DH model's."""
    from swivel.solvers.closed_form import solve_at_phi
    from swivel.solvers.redundancy import resolve

    model = load_model("kuka-iiwa14")
    chain = chain_from_urdf(IIWA14_URDF, "base_link", "tool0")
    assert not np.allclose(chain.axes, [0.0, 0.0, 1.0])  # y axes: the z-form is a real transformation
    assert chain.srs is not None and chain.srs_problem is None
    np.testing.assert_allclose(chain.srs.shoulder, model.srs.shoulder, atol=1e-15)
    for length in ("upper_arm", "forearm", "max_reach", "min_reach"):
        assert getattr(chain.srs, length) == pytest.approx(getattr(model.srs, length), abs=1e-12)
    rng = np.random.default_rng(11)
    q = rng.uniform(model.lower, model.upper, (40, 7))
    dh, urdf = forward_kinematics(model, q), forward_kinematics(chain, q)
    np.testing.assert_allclose(urdf.pose, dh.pose, atol=1e-12)
    np.testing.assert_allclose(urdf.phi, dh.phi, atol=1e-12)
    closed_dh, closed_urdf = solve_at_phi(model, dh.pose, dh.phi), solve_at_phi(chain, dh.pose, dh.phi)
    np.testing.assert_allclose(closed_urdf.q, closed_dh.q, atol=1e-12)
    np.testing.assert_array_equal(closed_urdf.within_limits, closed_dh.within_limits)
    assert np.abs(closed_dh.q - q[:, None]).max(axis=2).min(axis=1).max() < 1e-9  # the input is among them
    resolved_dh, resolved_urdf = resolve(model, dh.pose), resolve(chain, dh.pose)
    np.testing.assert_array_equal(resolved_urdf.interval_count, resolved_dh.interval_count)
    np.testing.assert_allclose(resolved_urdf.interval_array, resolved_dh.interval_array, atol=1e-12)
    np.testing.assert_allclose(resolved_urdf.best_cost, resolved_dh.best_cost, atol=1e-12)


def test_urdf_iiwa14_ipopt_reports_phi():
    model = load_model("kuka-iiwa14")
    chain = chain_from_urdf(IIWA14_URDF, "base_link", "tool0")
    pose = forward_kinematics(model, np.array([0.3, 0.6, -0.2, -1.1, 0.4, 0.8, 0.1])).pose[0]
    result = solve_ipopt(chain, pose, IpoptIKInput(phi=0.5))
    assert result.converged
    assert result.solutions[0].start == "closed_form"  # the closed form seeds it, as for the DH model
    assert result.solutions[0].phi == pytest.approx(0.5, abs=1e-6)


def test_rpy_round_trip():
    rng = np.random.default_rng(5)
    for roll, pitch, yaw in rng.uniform(-3, 3, (50, 3)) * [1, 0.5, 1]:
        rotation = rpy_matrix(roll, pitch, yaw)
        np.testing.assert_allclose(rpy_matrix(*matrix_rpy(rotation)), rotation, atol=1e-12)
    gimbal = rpy_matrix(0.3, np.pi / 2, -0.2)
    np.testing.assert_allclose(rpy_matrix(*matrix_rpy(gimbal)), gimbal, atol=1e-12)


def test_ipopt_on_the_urdf_chain():
    chain = chain_from_urdf(PANDA_URDF, "panda_link0", "panda_link8")
    model = franka_panda()
    pose = forward_kinematics(model, np.array([0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5])).pose[0]
    result = solve_ipopt(chain, pose, IpoptIKInput(starts=16))
    assert result.converged
    assert result.solutions[0].position_error <= 1e-6 and result.solutions[0].orientation_error <= 1e-6
    # A 7-joint chain has arm points and a phi whatever describes it (as the DH Panda): geometry, not origin.
    assert result.solutions[0].phi == pytest.approx(forward_kinematics(model, result.solutions[0].q).phi[0], abs=1e-12)


def test_sub_chain_and_continuous_joints():
    text = PANDA_URDF.replace(
        'type="revolute"><parent link="panda_link6"', 'type="continuous"><parent link="panda_link6"'
    )
    chain = chain_from_urdf(text, "panda_link1", "panda_link8")  # joints 2..7: 6 joints
    assert chain.dof == 6 and chain.joint_names[0] == "panda_joint2"
    assert np.isinf(chain.lower[-1]) and np.isinf(chain.upper[-1])


@pytest.mark.parametrize(
    ("text", "base", "tip", "message"),
    [
        ('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><robot name="x">&a;</robot>', "a", "b", "refused"),
        ("<robot><link name='a'/>", "a", "b", "well-formed"),
        ("<model/>", "a", "b", "root element"),
        (PANDA_URDF, "panda_link0", "nowhere", "no link 'nowhere'"),
        (PANDA_URDF, "panda_link8", "panda_link0", "does not descend"),
        (PANDA_URDF, "panda_link3", "panda_link8", "6 to 10 revolute joints, got 4"),
        (
            PANDA_URDF.replace(
                'type="revolute"><parent link="panda_link3"', 'type="prismatic"><parent link="panda_link3"'
            ),
            "panda_link0",
            "panda_link8",
            "only revolute",
        ),
    ],
)
def test_rejected(text, base, tip, message):
    with pytest.raises(InvalidModelError, match=message):
        chain_from_urdf(text, base, tip)
