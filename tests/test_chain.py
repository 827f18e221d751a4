"""The one chain type (swivel.kinematics.chain): SRS structure detected from the geometry, the z-form, couplings."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from swivel import InvalidModelError, NotSRSError, forward_kinematics, load_model
from swivel.kinematics.chain import Chain, Coupling, axis_frames, chain_forward, chain_forward_batch


def _rotated_axes_copy(chain: Chain, seed: int) -> Chain:
    """The same arm with every joint axis expressed in a randomly rotated frame (R(a, t) = A Rz(t) A^T)."""
    rng = np.random.default_rng(seed)
    rotations = Rotation.random(chain.dof, random_state=rng).as_matrix()
    fixed = np.array(chain.fixed)
    for i, rotation in enumerate(rotations):
        fixed[i, :, :3] = fixed[i, :, :3] @ rotation.T
        fixed[i + 1, :3, :] = rotation @ fixed[i + 1, :3, :]
    fields = {f: getattr(chain, f) for f in ("name", "joint_names", "offsets", "lower", "upper", "velocity", "up")}
    return Chain(**fields, fixed=fixed, axes=rotations @ np.array([0.0, 0.0, 1.0]))


@pytest.mark.parametrize("model_id", ["kuka-iiwa7", "human-arm-left", "human-arm-seed"])
def test_srs_is_detected_whatever_the_axis_frames(model_id):
    model = load_model(model_id)
    chain = _rotated_axes_copy(model.chain, 3)
    q = np.random.default_rng(4).uniform(-1.5, 1.5, (20, 7))
    np.testing.assert_allclose(chain_forward_batch(chain, q), forward_kinematics(model, q).pose, atol=1e-12)
    np.testing.assert_allclose(forward_kinematics(chain, q).pose, forward_kinematics(model, q).pose, atol=1e-12)
    assert chain.srs is not None
    assert chain.srs.upper_arm == pytest.approx(model.srs.upper_arm, abs=1e-12)
    np.testing.assert_allclose(forward_kinematics(chain, q).phi, forward_kinematics(model, q).phi, atol=1e-12)


def test_axis_frames_take_z_to_each_axis():
    axes = np.array([[0, 0, 1.0], [0, 0, -1.0], [0, 1.0, 0], [0.6, 0, 0.8], [-0.48, 0.6, -0.64]])
    frames = axis_frames(axes)
    assert frames is not None
    np.testing.assert_allclose(frames @ np.array([0.0, 0.0, 1.0]), axes, atol=1e-15)
    np.testing.assert_allclose(frames @ np.swapaxes(frames, 1, 2), np.tile(np.eye(3), (5, 1, 1)), atol=1e-15)
    np.testing.assert_allclose(np.linalg.det(frames), 1.0, atol=1e-15)
    assert axis_frames(np.tile([0.0, 0.0, 1.0], (3, 1))) is None  # DH chains: the z-form is the chain itself


def test_a_chain_that_is_not_srs_says_why():
    model = load_model("kuka-iiwa14")
    fixed = np.array(model.chain.fixed)
    fixed[2, 0, 3] += 0.05  # joint 3's axis no longer meets axes 1 and 2
    fields = {f: getattr(model.chain, f) for f in ("name", "joint_names", "axes", "offsets", "lower", "upper")}
    chain = Chain(**fields, fixed=fixed, velocity=model.chain.velocity)
    assert chain.srs is None and "shoulder axes 1-3 do not meet" in str(chain.srs_problem)
    from swivel.solvers.closed_form import solve_at_phi

    with pytest.raises(NotSRSError, match="shoulder axes"):
        solve_at_phi(chain, np.eye(4)[None], np.zeros(1))


# ------------------------------------------------------------------------------------------------ couplings
def _knee_chain(couplings: tuple[Coupling, ...]) -> Chain:
    """A small 6-joint chain (hip 3, knee 2, ankle 1) whose joint 4 may follow joint 3 (a four-bar-like knee)."""
    fixed = np.tile(np.eye(4), (7, 1, 1))
    fixed[3, 2, 3] = -0.4  # thigh
    fixed[5, 2, 3] = -0.4  # shank
    fixed[6, 0, 3] = 0.1  # foot
    axes = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [0, 1.0, 0], [1.0, 0, 0], [0, 1.0, 0]])
    return Chain(
        name="leg",
        joint_names=("hip_flexion", "hip_adduction", "hip_rotation", "knee", "knee_rotation", "ankle"),
        fixed=fixed,
        axes=axes,
        offsets=np.zeros(6),
        lower=np.full(6, -2.0),
        upper=np.full(6, 2.0),
        velocity=np.ones(6),
        couplings=couplings,
    )


def test_fk_honours_a_coupling():
    coupling = Coupling(joint=4, source=3, coefficients=(0.05, 0.2, -0.1))
    coupled, free = _knee_chain((coupling,)), _knee_chain(())
    rng = np.random.default_rng(8)
    q = rng.uniform(-1.5, 1.5, (10, 6))
    expected = q.copy()
    expected[:, 4] = 0.05 + 0.2 * q[:, 3] - 0.1 * q[:, 3] ** 2  # the documented polynomial
    np.testing.assert_allclose(chain_forward_batch(coupled, q), chain_forward_batch(free, expected), atol=1e-15)
    np.testing.assert_allclose(chain_forward(coupled, q[0]), chain_forward(free, expected[0]), atol=1e-15)
    changed = q.copy()
    changed[:, 4] += 0.7  # the driven joint's own entry is ignored
    np.testing.assert_array_equal(chain_forward_batch(coupled, changed), chain_forward_batch(coupled, q))
    assert not np.allclose(chain_forward_batch(free, changed), chain_forward_batch(free, q))


@pytest.mark.parametrize(
    ("coupling", "message"),
    [
        (Coupling(joint=6, source=3, coefficients=(0.0, 1.0)), "indices below 6"),
        (Coupling(joint=3, source=3, coefficients=(0.0, 1.0)), "must be a free joint"),
        (Coupling(joint=4, source=3, coefficients=()), "1 to 8 finite coefficients"),
        (Coupling(joint=4, source=3, coefficients=(float("nan"),)), "1 to 8 finite coefficients"),
    ],
)
def test_couplings_are_validated(coupling, message):
    with pytest.raises(InvalidModelError, match=message):
        _knee_chain((coupling,))


def test_couplings_cannot_chain_or_repeat():
    with pytest.raises(InvalidModelError, match="must be a free joint"):
        _knee_chain((Coupling(4, 3, (0.0, 1.0)), Coupling(3, 2, (0.0, 1.0))))
    with pytest.raises(InvalidModelError, match="one coupling only"):
        _knee_chain((Coupling(4, 3, (0.0, 1.0)), Coupling(4, 2, (0.0, 1.0))))


def test_solvers_refuse_a_coupled_chain_clearly():
    from swivel.solvers.numeric.ipopt import solve_ipopt
    from swivel.solvers.numeric.mink_ik import solve_mink
    from swivel.solvers.numeric.newton import damped_newton_batch

    chain = _knee_chain((Coupling(joint=4, source=3, coefficients=(0.0, 0.3)),))
    target = chain_forward(chain, np.full(6, 0.2))
    for solve in (solve_ipopt, solve_mink):
        with pytest.raises(InvalidModelError, match="coupled joints"):
            solve(chain, target)
    with pytest.raises(InvalidModelError, match="does not support coupled joints"):
        damped_newton_batch(chain, target, np.zeros((1, 6)), 1.0, 1.0, 1e-6, 1e-6)
    assert chain.srs is None and chain.srs_problem is not None
