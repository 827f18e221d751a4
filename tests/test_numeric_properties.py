"""Property test of the numeric solvers (IPOPT and mink) over random chains, weights, limits and poses.

Whatever valid input comes, the answer is a solution (within its limits and tolerances) or one of the
documented errors (not converged, deadline, invalid model or input): never another exception. This is what
found the three 500s of /v1/ik/numeric (mink and a fixed joint, mink and costs 1e6 apart, URDF limits of 1e308).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from swivel import InvalidModelError, load_model
from swivel.errors import InvalidInputError, NotConvergedError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.pose import pose_from_position_quaternion
from swivel.solvers.numeric.chain import Chain, chain_forward, chain_from_model, pose_errors
from swivel.solvers.numeric.result import check_converged
from swivel.solvers.numeric.solve import NumericIKInput, solve_numeric
from swivel.solvers.numeric.urdf import chain_from_urdf

# Weights from 0 to 1e6 (log-uniform above 1e-3): mink's QP failed at 1e3 apart.
weights = st.one_of(st.just(0.0), st.floats(-3, 6).map(lambda e: float(10**e)))
# A limit: ordinary, one point (a fixed joint) or wide; one joint's may be huge (refused).
limit_kind = st.sampled_from(["ordinary", "ordinary", "fixed", "wide"])
huge_joint = st.one_of(st.none(), st.none(), st.none(), st.integers(0, 6))


def _limits(kinds: list[str], rng: np.random.Generator) -> list[tuple[float, float]]:
    out = []
    for kind in kinds:
        centre = float(rng.uniform(-1, 1))
        if kind == "fixed":
            out.append((centre, centre))
        elif kind == "wide":
            out.append((-500.0, 500.0))
        elif kind == "huge":
            out.append((-1e308, 1e308))
        else:
            out.append((centre - 1.5, centre + 1.5))
    return out


def _urdf(limits: list[tuple[float, float]], rng: np.random.Generator) -> str:
    joints = []
    for i, (lower, upper) in enumerate(limits):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        xyz = " ".join(f"{v:.4f}" for v in rng.uniform(-0.2, 0.2, 3))
        rpy = " ".join(f"{v:.4f}" for v in rng.uniform(-np.pi, np.pi, 3))
        joints.append(
            f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{" ".join(f"{a:.6f}" for a in axis)}"/>'
            f'<limit lower="{lower!r}" upper="{upper!r}" effort="1" velocity="2"/></joint>'
        )
    links = "".join(f'<link name="l{i}"/>' for i in range(len(limits) + 1))
    return f'<robot name="random">{links}{"".join(joints)}</robot>'


def _chain(source: str, limits: list[tuple[float, float]], rng: np.random.Generator) -> Chain:
    if source == "urdf":
        return chain_from_urdf(_urdf(limits, rng), "l0", f"l{len(limits)}")
    return chain_from_model(chain_model(source, limits))


def chain_model(model_id: str, limits: list[tuple[float, float]]):  # type: ignore[no-untyped-def]
    return load_model({"id": model_id, "limits": [list(pair) for pair in limits]})


@settings(max_examples=30, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
@given(
    source=st.sampled_from(["kuka-iiwa14", "human-arm-left", "urdf"]),
    kinds=st.lists(limit_kind, min_size=7, max_size=7),
    huge=huge_joint,
    method=st.sampled_from(["ipopt", "mink"]),
    position_weight=weights.filter(lambda w: w > 0),
    orientation_weight=weights,
    posture_weight=weights,
    reachable=st.booleans(),
    seed=st.integers(0, 2**16),
)
def test_numeric_ik_answers_a_solution_or_a_documented_error(
    source, kinds, huge, method, position_weight, orientation_weight, posture_weight, reachable, seed
):
    rng = np.random.default_rng(seed)
    if huge is not None:
        kinds = [*kinds[:huge], "huge", *kinds[huge + 1 :]]
    limits = _limits(kinds, rng)
    try:
        chain = _chain(source, limits, rng)
    except InvalidModelError as error:  # limits beyond 1000 rad, or too wide for the human arm's coupled limit
        assert "huge" in kinds or "coupled limit" in str(error), error
        return
    assert "huge" not in kinds
    low, high = chain.sample_bounds()
    if reachable:
        target = chain_forward(chain, rng.uniform(low, high))
    else:
        quaternion = rng.normal(size=4) + np.array([0.01, 0, 0, 0])
        target = pose_from_position_quaternion(rng.uniform(-3, 3, 3), quaternion / np.linalg.norm(quaternion))
    spec = NumericIKInput(
        method=method,
        position_weight=position_weight,
        orientation_weight=orientation_weight,
        posture_weight=posture_weight,
        max_time=0.2,
        starts=4,
    )
    try:
        result = solve_numeric(chain, target, spec)
        check_converged(result)
    except NotConvergedError:  # DeadlineError (max_time) included: a 422 not-converged problem with the best residual
        return
    except InvalidInputError as error:  # documented option errors
        pytest.fail(f"valid options refused: {error}")
    for solution in result.solutions:
        assert np.all((solution.q >= chain.lower) & (solution.q <= chain.upper))
        position, orientation = pose_errors(chain_forward(chain, solution.q), target)
        assert position <= spec.position_tolerance * 1.0001
        if orientation_weight > 0:
            assert orientation <= spec.orientation_tolerance * 1.0001


def test_mink_holds_a_fixed_joint_at_its_value():
    """A joint whose lower limit equals its upper (MuJoCo refuses such a range) is fixed: it does not move."""
    limits = [(-2.9, 2.9), (0.5, 0.5), (-2.9, 2.9), (-2.0, 2.0), (-2.9, 2.9), (-2.0, 2.0), (-3.0, 3.0)]
    model = chain_model("kuka-iiwa14", limits)
    target = forward_kinematics(model, np.array([0.2, 0.5, 0.1, -0.5, 0.1, 0.3, 0.0])).pose[0]
    result = solve_numeric(chain_from_model(model), target, NumericIKInput(method="mink"))
    assert result.converged and result.solutions[0].q[1] == 0.5


def test_mink_costs_six_decades_apart_converge_or_report_not_converged():
    model = load_model("kuka-iiwa14")
    target = forward_kinematics(model, np.array([0.2, 0.5, 0.1, -0.5, 0.1, 0.3, 0.0])).pose[0]
    spec = NumericIKInput(method="mink", position_weight=1e6, orientation_weight=1.0)
    result = solve_numeric(chain_from_model(model), target, spec)  # was mink.NoSolutionFound
    assert result.converged or (result.best is not None and result.best.status in ("stalled", "qp_failed"))


def test_urdf_limits_beyond_1000_rad_are_an_invalid_model():
    rng = np.random.default_rng(0)
    limits = [(-1.0, 1.0)] * 6 + [(-1e308, 1e308)]
    with pytest.raises(InvalidModelError, match="exceeds 1000"):
        chain_from_urdf(_urdf(limits, rng), "l0", "l7")
