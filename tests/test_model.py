"""Model validation and the SRS check."""

import numpy as np
import pytest

from swivel import ArmModel, InvalidModelError, Joint, load_model


def _joints(**change):
    rows = [Joint(f"j{i}", 0.0, np.pi / 2 if i else 0.0, 0.3 if i in (2, 4) else 0.0) for i in range(7)]
    for index, joint in change.items():
        rows[int(index[1:])] = joint
    return tuple(rows)


def test_a_valid_inline_chain_is_srs():
    model = ArmModel("toy", "modified", _joints())
    assert model.srs is not None and model.srs_problem is None


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"joints": _joints()[:6]}, "exactly 7 joints"),
        ({"joints": (*_joints()[:6], Joint("j0", 0, 0, 0))}, "distinct"),
        ({"joints": _joints(j3=Joint("j3", np.nan, 0, 0))}, "a must be finite"),
        ({"joints": _joints(j3=Joint("j3", 0, 0, 0, lower=1.0, upper=0.5))}, "admit nothing"),
        ({"joints": _joints(j3=Joint("j3", 0, 0, 0, velocity=-1.0))}, "velocity"),
        ({"dh_convention": "craig"}, "dh_convention"),
        ({"base": np.eye(3)}, "base matrix must be 4x4"),
        ({"tool": np.diag([1.0, 1.0, -1.0, 1.0])}, "reflection"),
        ({"tool": np.diag([1.0, 1.5, 1.0, 1.0])}, "not orthonormal"),
        ({"up": np.zeros(3)}, "up must be"),
        ({"joints": _joints(j3=Joint("j3", 0, 0, 1e308))}, r"\|d\| = 1e\+308 m exceeds 1000 m"),
        ({"joints": _joints(j5=Joint("j5", -1001.0, 0, 0))}, r"\|a\| = 1001 m exceeds"),
        ({"base": np.eye(4) + np.eye(4, k=3) * 2e7}, r"base position \[20000000.0, 0.0, 0.0\] m is beyond 1e\+07 m"),
        ({"joints": _joints(j2=Joint("j2", 0, 1001.0, 0))}, r"\|alpha\| = 1001 rad exceeds 1000 rad"),
        ({"joints": _joints(j2=Joint("j2", 0, 0, 0, lower=-2e3, upper=0))}, "limit -2000 rad exceeds 1000 in size"),
    ],
)
def test_malformed_models_are_rejected(kwargs, message):
    args = {"name": "bad", "dh_convention": "modified", "joints": _joints()} | kwargs
    with pytest.raises(InvalidModelError, match=message):
        ArmModel(**args)


def test_offset_shoulder_is_not_srs():
    model = ArmModel("offset", "modified", _joints(j1=Joint("j1", 0.05, np.pi / 2, 0.0)))
    assert model.srs is None
    assert "shoulder axes 1-3 do not meet" in model.srs_problem


@pytest.mark.parametrize("model_id", ["kuka-iiwa7", "kuka-iiwa14"])
def test_kuka_limits_and_geometry(model_id):
    model = load_model(model_id)
    np.testing.assert_allclose(np.degrees(model.upper), [170, 120, 170, 120, 170, 120, 175])
    np.testing.assert_allclose(model.lower, -model.upper)
    assert model.srs.upper_arm == pytest.approx(0.42 if model_id == "kuka-iiwa14" else 0.40)
    assert model.srs.forearm == pytest.approx(0.40)
    np.testing.assert_allclose(model.srs.shoulder, [0, 0, 0.36 if model_id == "kuka-iiwa14" else 0.34], atol=1e-15)


def test_a_model_is_a_chain():
    """One chain representation: the model's chain has its joints, limits and FK (swivel.kinematics.chain)."""
    from swivel import forward_kinematics, load_model
    from swivel.kinematics.chain import Chain, chain_forward

    model = load_model("kuka-iiwa14")
    chain = model.chain
    assert isinstance(chain, Chain) and chain is model.chain and not hasattr(chain, "arm")  # no back-pointer
    assert chain.joint_names == tuple(model.joint_names) and chain.srs is model.srs is not None
    np.testing.assert_array_equal(chain.up, model.up)
    np.testing.assert_array_equal(chain.lower, model.lower)
    np.testing.assert_array_equal(chain.axes, np.tile([0.0, 0.0, 1.0], (7, 1)))
    q = np.array([0.3, -0.6, 0.4, -1.2, 0.5, 0.9, -0.2])
    np.testing.assert_allclose(chain_forward(chain, q), forward_kinematics(model, q).pose[0], atol=1e-12)
