"""Forward kinematics is defined once (``swivel.kinematics.chain.chain_forward_batch``); every other form is
tested against it here, on random chains (z axes as DH gives them, and arbitrary axes), random DH models
(modified and standard) and URDF round trips, to 1e-12: the numpy single-configuration form, the DH numba
kernel (run on any chain's z-form), the Newton kernel, the CasADi graph and ``forward_kinematics``. The rotation
angle likewise has one definition (``rotation_angle_of_parts``), checked here in its numpy and compiled forms."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from swivel.kinematics.chain import Chain, chain_forward, chain_forward_batch
from swivel.kinematics.fk import forward_kinematics, joint_frames
from swivel.kinematics.model import ArmModel, Joint


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    return Rotation.from_rotvec(rng.normal(size=3)).as_matrix()


def _random_chain(seed: int, dof: int, z_axes: bool) -> Chain:
    rng = np.random.default_rng(seed)
    fixed = np.tile(np.eye(4), (dof + 1, 1, 1))
    for transform in fixed:
        transform[:3, :3] = _random_rotation(rng)
        transform[:3, 3] = rng.uniform(-0.4, 0.4, 3)
    axes = np.tile([0.0, 0.0, 1.0], (dof, 1)) if z_axes else rng.normal(size=(dof, 3))
    return Chain(
        name="random",
        joint_names=tuple(f"j{i}" for i in range(dof)),
        fixed=fixed,
        axes=axes / np.linalg.norm(axes, axis=1)[:, None],
        offsets=rng.uniform(-np.pi, np.pi, dof),
        lower=np.full(dof, -np.pi),
        upper=np.full(dof, np.pi),
        velocity=np.ones(dof),
    )


def _random_dh_model(seed: int, convention: str) -> ArmModel:
    rng = np.random.default_rng(seed)
    joints = tuple(
        Joint(f"j{i}", a=rng.uniform(-0.3, 0.3), alpha=rng.uniform(-3, 3), d=rng.uniform(-0.3, 0.3),
              theta_offset=rng.uniform(-3, 3))
        for i in range(7)
    )  # fmt: skip
    base, tool = np.eye(4), np.eye(4)
    base[:3, :3], base[:3, 3] = _random_rotation(rng), rng.uniform(-1, 1, 3)
    tool[:3, :3], tool[:3, 3] = _random_rotation(rng), rng.uniform(-0.2, 0.2, 3)
    return ArmModel(name="random DH", dh_convention=convention, joints=joints, base=base, tool=tool)  # type: ignore[arg-type]


def _chains(seed: int, dof: int, kind: str) -> Chain:
    from swivel.solvers.numeric.urdf import chain_from_urdf, chain_urdf

    if kind == "dh-modified" or kind == "dh-standard":
        return _random_dh_model(seed, kind.removeprefix("dh-")).chain
    chain = _random_chain(seed, dof, z_axes=kind == "z")
    return chain_from_urdf(chain_urdf(chain), "base_link", "hand") if kind == "urdf" else chain


def _dh_kernel(chain: Chain, q: np.ndarray) -> np.ndarray:
    from swivel.kinematics.kernels import forward_kinematics_batch

    poses, frames = np.empty((q.shape[0], 4, 4)), np.empty((q.shape[0], 0, 4, 4))
    forward_kinematics_batch(q, np.ascontiguousarray(chain.z_form), chain.offsets, np.zeros(0, np.int64), poses, frames)
    return poses


@settings(max_examples=30, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    dof=st.integers(6, 10),
    kind=st.sampled_from(["z", "axes", "urdf", "dh-modified", "dh-standard"]),
)
def test_every_fk_form_agrees_with_the_definition(seed, dof, kind):
    from swivel.solvers.numeric.casadi_chain import casadi_chain
    from swivel.solvers.numeric.newton_kernel import _forward_and_jacobian

    chain = _chains(seed, dof, kind)
    q = np.random.default_rng(seed + 1).uniform(-4.0, 4.0, (3, chain.dof))
    expected = chain_forward_batch(chain, q)
    functions = casadi_chain(chain)
    for row, pose in zip(q, expected, strict=True):
        np.testing.assert_allclose(chain_forward(chain, row), pose, atol=1e-12)
        np.testing.assert_allclose(np.array(functions.fk(row)), pose, atol=1e-12)
        transform, jacobian = np.empty((4, 4)), np.empty((6, chain.dof))
        _forward_and_jacobian(chain.fixed, chain.axes, chain.offsets, row, transform, jacobian)
        np.testing.assert_allclose(transform, pose, atol=1e-12)
        np.testing.assert_allclose(jacobian, np.array(functions.jacobian(row)), atol=1e-12)
    np.testing.assert_allclose(_dh_kernel(chain, q), expected, atol=1e-12)  # the DH kernel on the z-form
    if chain.dof == 7:
        fk = forward_kinematics(chain, q)
        np.testing.assert_allclose(fk.pose, expected, atol=1e-12)
        # The z-form's joint frames have each joint's axis as z: the world axis R_i a_i of the definition.
        frames = joint_frames(chain, q)
        np.testing.assert_allclose(fk.hand, expected[:, :3, 3], atol=1e-12)
        world_axes = _definition_axes(chain, q)
        np.testing.assert_allclose(frames[:, :, :3, 2], world_axes, atol=1e-12)
    assert not np.allclose(expected[0], expected[1])  # the configurations differ: the check can fail


def _definition_axes(chain: Chain, q: np.ndarray) -> np.ndarray:
    """World joint axes (N, n, 3) straight from the definition's partial products."""
    from swivel.kinematics.chain import axis_rotations

    out = np.empty((q.shape[0], chain.dof, 3))
    transform = np.broadcast_to(chain.fixed[0], (q.shape[0], 4, 4))
    for i in range(chain.dof):
        transform = transform @ axis_rotations(chain.axes[i], q[:, i] + chain.offsets[i])
        out[:, i] = transform[:, :3, :3] @ chain.axes[i]
        transform = transform @ chain.fixed[i + 1]
    return out


def test_dh_models_chain_is_the_dh_product():
    """The DH rows themselves (T_{i-1,i} per convention) against the chain a model builds."""
    from swivel.kinematics.rotations import homogeneous, rot_x

    def rz(t: float) -> np.ndarray:
        return homogeneous(np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1.0]]))

    q = np.linspace(-1.2, 1.4, 7)
    for convention in ("modified", "standard"):
        model = _random_dh_model(5, convention)
        expected = model.base
        for joint, value in zip(model.joints, q, strict=True):
            twist = homogeneous(rot_x(joint.alpha), np.array([joint.a, 0.0, 0.0]))
            turn = rz(value + joint.theta_offset) @ homogeneous(translation=np.array([0.0, 0.0, joint.d]))
            expected = expected @ (twist @ turn if convention == "modified" else turn @ twist)
        expected = expected @ model.tool
        np.testing.assert_allclose(chain_forward(model.chain, q), expected, atol=1e-12)


def test_definition_is_the_product_of_axis_rotations():
    """The definition itself, against scipy's rotations (not our Rodrigues)."""
    chain = _random_chain(3, 7, z_axes=False)
    q = np.linspace(-1.0, 1.0, 7)
    expected = chain.fixed[0]
    for i in range(7):
        rotation = np.eye(4)
        rotation[:3, :3] = Rotation.from_rotvec(chain.axes[i] * (q[i] + chain.offsets[i])).as_matrix()
        expected = expected @ rotation @ chain.fixed[i + 1]
    np.testing.assert_allclose(chain_forward(chain, q), expected, atol=1e-13)


@pytest.mark.parametrize("angle", [0.0, 1e-9, 1e-4, 0.7, 2.0, np.pi - 1e-7, np.pi])
def test_rotation_angle_forms_agree(angle):
    """numpy, the compiled kernel (closed-form residuals) and scipy, near 0 and pi too."""
    from swivel.kinematics.kernels import rotation_angle as kernel_angle
    from swivel.kinematics.rotations import rotation_angle

    rng = np.random.default_rng(int(angle * 1e6))
    start = _random_rotation(rng)
    axis = rng.normal(size=3)
    end = start @ Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).as_matrix()
    assert float(rotation_angle(start, end)) == pytest.approx(angle, abs=1e-12)
    assert kernel_angle(start, end, np.empty((3, 3))) == float(rotation_angle(start, end))
