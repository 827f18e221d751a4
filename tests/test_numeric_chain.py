"""The general chain and its CasADi functions: FK equals Swivel's DH FK, the Jacobian equals finite
differences, the arm points equal FK's, validation, caching."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import InvalidModelError, forward_kinematics, load_model
from swivel.models.franka import franka_panda
from swivel.solvers.numeric.casadi_chain import casadi_chain
from swivel.solvers.numeric.chain import Chain, chain_forward, chain_from_model, pose_errors
from swivel.solvers.numeric.result import wrap_into_limits

MODELS = {
    "kuka-iiwa14": load_model("kuka-iiwa14"),
    "human-arm-left": load_model("human-arm-left"),
    "panda": franka_panda(),
}
unit = st.floats(0.0, 1.0)


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(sorted(MODELS)), fractions=st.lists(unit, min_size=7, max_size=7))
def test_fk_equals_dh_fk(name, fractions):
    model = MODELS[name]
    q = model.lower + np.array(fractions) * (model.upper - model.lower)
    chain = chain_from_model(model)
    expected = forward_kinematics(model, q).pose[0]
    np.testing.assert_allclose(chain_forward(chain, q), expected, atol=1e-12)
    np.testing.assert_allclose(np.array(casadi_chain(chain).fk(q)), expected, atol=1e-12)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_jacobian_equals_finite_differences(name):
    model = MODELS[name]
    chain = chain_from_model(model)
    jacobian = casadi_chain(chain).jacobian
    rng = np.random.default_rng(0)
    step = 1e-6
    for q in rng.uniform(model.lower, model.upper, (5, 7)):
        J = np.array(jacobian(q))
        base = chain_forward(chain, q)
        for i in range(7):
            dq = np.zeros(7)
            dq[i] = step
            moved = chain_forward(chain, q + dq)
            np.testing.assert_allclose((moved[:3, 3] - base[:3, 3]) / step, J[:3, i], atol=1e-5)
            # angular velocity: vee(dR R^T) / dt
            skew = (moved[:3, :3] - base[:3, :3]) / step @ base[:3, :3].T
            np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], J[3:, i], atol=1e-5)


def test_arm_points_equal_fk_points():
    model = MODELS["kuka-iiwa14"]
    points = casadi_chain(chain_from_model(model)).arm_points
    q = np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.9, 0.2])
    fk = forward_kinematics(model, q)
    for value, expected in zip(points(q), (fk.shoulder, fk.elbow, fk.wrist), strict=True):
        np.testing.assert_allclose(np.array(value).ravel(), expected[0], atol=1e-12)


def test_built_once_per_model():
    model = load_model("kuka-iiwa14")
    assert chain_from_model(model) is chain_from_model(load_model("kuka-iiwa14"))
    assert casadi_chain(chain_from_model(model)) is casadi_chain(chain_from_model(model))


def test_pose_errors_are_exact_for_small_angles():
    pose = np.eye(4)
    turned = np.eye(4)
    angle = 1e-9
    turned[:3, :3] = [[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]]
    turned[:3, 3] = [3e-7, 0, 4e-7]
    position, orientation = pose_errors(turned, pose)
    assert position == pytest.approx(5e-7, rel=1e-12) and orientation == pytest.approx(angle, rel=1e-6)


def test_wrap_into_limits():
    chain = chain_from_model(MODELS["kuka-iiwa14"])
    q = np.array([3.0 - 2 * np.pi, 0.0, 0.0, 0.0, 0.0, 0.0, 2 * np.pi + 0.1])
    wrapped = wrap_into_limits(chain, q)
    assert wrapped[0] == pytest.approx(3.0 - 2 * np.pi)  # already inside: unchanged
    assert wrapped[6] == pytest.approx(0.1)


def test_validation():
    chain = chain_from_model(MODELS["panda"])
    fields = {k: getattr(chain, k) for k in ("name", "joint_names", "fixed", "axes", "offsets", "lower", "upper")}
    with pytest.raises(InvalidModelError, match="6 to 10"):
        Chain(**{**fields, "joint_names": ("a",) * 5}, velocity=chain.velocity)
    with pytest.raises(InvalidModelError, match="unit"):
        Chain(**{**fields, "axes": chain.axes * 2}, velocity=chain.velocity)
    with pytest.raises(InvalidModelError, match="lower <= upper"):
        Chain(**{**fields, "lower": chain.upper + 1}, velocity=chain.velocity)
