"""The IPOPT NLP's parameter layout: named fields, no hand offsets; the packed vector is what the NLP reads."""

from __future__ import annotations

import itertools

import casadi as ca
import numpy as np
import pytest

from swivel import load_model
from swivel.solvers.numeric.chain import chain_forward, chain_from_model
from swivel.solvers.numeric.ipopt_input import AxisTolerance, IpoptIKInput
from swivel.solvers.numeric.ipopt_problem import (
    PARAMETER_FIELDS,
    REGULARISER,
    ParameterLayout,
    parameters,
    problem,
)


@pytest.mark.parametrize("dof", [6, 7, 10])
def test_layout_tiles_the_vector(dof):
    layout = ParameterLayout(dof)
    slices = list(layout.slices.values())
    assert [name for name, _ in PARAMETER_FIELDS] == list(layout.slices)
    assert slices[0].start == 0 and slices[-1].stop == layout.size
    assert all(a.stop == b.start for a, b in itertools.pairwise(slices))
    assert layout.size == 3 + 9 + 2 + dof + 2 + 2 + dof + 1 + 9
    assert layout.shape("reference_q") == (dof,) and layout.shape("error_frame") == (3, 3)


def test_pack_and_split_round_trip():
    layout = ParameterLayout(7)
    rng = np.random.default_rng(0)
    values = {name: rng.normal(size=layout.shape(name)) for name, _ in PARAMETER_FIELDS}
    packed = layout.pack(values)
    p = ca.SX.sym("p", layout.size)
    fields = layout.split(p)
    for name, value in values.items():
        evaluated = np.array(ca.Function("f", [p], [fields[name]])(packed)).reshape(value.shape, order="F")
        np.testing.assert_array_equal(evaluated, value)  # matrices column-major, both ways
    moved = layout.with_field(packed, "start_q", np.arange(7.0))
    np.testing.assert_array_equal(moved[layout.slices["start_q"]], np.arange(7.0))
    np.testing.assert_array_equal(
        np.delete(moved, np.r_[layout.slices["start_q"]]), np.delete(packed, np.r_[layout.slices["start_q"]])
    )


def test_pack_refuses_missing_or_misshapen_fields():
    layout = ParameterLayout(7)
    values = {name: np.zeros(layout.shape(name)) for name, _ in PARAMETER_FIELDS}
    with pytest.raises(ValueError, match="missing or unknown"):
        layout.pack({k: v for k, v in values.items() if k != "margin_weight"})
    with pytest.raises(ValueError, match="reference_q must have shape"):
        layout.pack({**values, "reference_q": np.zeros(6)})


def test_request_parameters_reach_the_cost():
    """The cost at the target's own configuration is 0 for a pose request and equals the preference terms."""
    chain = chain_from_model(load_model("kuka-iiwa14"))
    q = np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.9, 0.2])
    target = chain_forward(chain, q)
    nlp = problem(chain, "free").nlp
    cost = ca.Function("cost", [nlp["x"], nlp["p"]], [nlp["f"]])
    spec = IpoptIKInput(reference_q=np.zeros(7), reference_weight=2.0).validated(chain)
    assert float(cost(q, parameters(chain, target, spec, preferences=False))) == pytest.approx(0.0, abs=1e-20)
    with_preferences = float(cost(q, parameters(chain, target, spec, preferences=True)))
    assert with_preferences == pytest.approx(2.0 * float(q @ q), rel=1e-12)
    boxes = IpoptIKInput(axis_tolerance=AxisTolerance(frame="world")).validated(chain)
    packed = parameters(chain, target, boxes, preferences=True)
    layout = ParameterLayout(7)
    assert packed[layout.slices["regulariser"]][0] == REGULARISER
    assert packed[layout.slices["position_weight"]][0] == 0.0
    np.testing.assert_array_equal(packed[layout.slices["error_frame"]], target[:3, :3].ravel(order="F"))


def test_casadi_phi_is_the_kinematics_phi():
    """The NLP's phi constraint at phi_c = 0 is (sin phi, cos phi) of swivel.kinematics' phi, at random q."""
    from swivel import forward_kinematics
    from swivel.solvers.numeric.ipopt_problem import _phi_constraint

    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    layout = ParameterLayout(7)
    q, p = ca.SX.sym("q", 7), ca.SX.sym("p", layout.size)
    constraint = ca.Function("g", [q, p], [_phi_constraint(chain, q, layout.split(p))])
    values = {name: np.zeros(layout.shape(name)) for name, _ in PARAMETER_FIELDS}
    packed = layout.pack({**values, "cos_phi_centre": 1.0})
    rng = np.random.default_rng(1)
    for row in rng.uniform(model.lower, model.upper, (20, 7)):
        fk = forward_kinematics(model, row)
        assert fk.phi_defined[0] and not fk.phi_fallback[0]
        sine, cosine = np.array(constraint(row, packed)).ravel()
        assert np.arctan2(sine, cosine) == pytest.approx(float(fk.phi[0]), abs=1e-9)
