"""Hypothesis strategies of ``POST /v1/ik/numeric`` bodies that reach every option the generic contract fuzz misses.

Schemathesis draws from the OpenAPI document, whose model is a string or an object with free-form text: it almost
never builds a URDF that parses, limit pairs that are equal, or weights six decades apart. These strategies do:
built-in ids, built-ins with limit overrides (ordinary, equal: a fixed joint, wide, 1e308, inverted), inline
DH models, and inline URDF chains of 5 to 11 revolute or continuous joints with fixed joints between them; methods
ipopt and mink; weights from 0 to 1e300; tolerances, q0, phi, phi intervals, per-axis boxes, starts and seeds.
The pose is reached by the chain (FK of a random q, computed here) or random. Used by tests/test_contract_fuzz.py.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from swivel import load_model
from swivel.errors import SwivelError
from swivel.solvers.numeric.chain import chain_forward, chain_from_model
from swivel.solvers.numeric.urdf import chain_from_urdf

BUILTIN_IDS = ("kuka-iiwa14", "kuka-iiwa7", "human-arm-left", "human-arm-right", "human-arm-seed")
GOOD_KINDS = ("ordinary", "ordinary", "ordinary", "fixed", "wide", "continuous")
BAD_KINDS = ("huge", "inverted")

# 0, 1e-6 .. 1e12 log-uniform, or a value near the largest float.
weight = st.one_of(
    st.just(0.0),
    *[st.floats(-6, 12).map(lambda e: float(10.0**e))] * 3,
    st.sampled_from([1e300, 1.7e308]),
)
small_float = st.floats(-3.5, 3.5, allow_nan=False)


def _limit(kind: str, rng: np.random.Generator) -> tuple[float, float] | None:
    centre = float(rng.uniform(-1, 1))
    return {
        "ordinary": (centre - 1.5, centre + 1.5),
        "fixed": (centre, centre),
        "wide": (-500.0, 500.0),
        "huge": (-1e308, 1e308),
        "inverted": (centre + 0.5, centre - 0.5),
        "continuous": None,
    }[kind]


def urdf_text(kinds: list[str], fixed_after: list[bool], rng: np.random.Generator) -> tuple[str, int]:
    """A URDF chain l0 -> l{n} and its n: one revolute (or continuous) joint per kind, a fixed joint after those
    marked."""
    links, joints, link = ["<link name='l0'/>"], [], 0
    for i, kind in enumerate(kinds):
        limit = _limit(kind, rng)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        xyz = " ".join(f"{v:.4f}" for v in rng.uniform(-0.25, 0.25, 3))
        rpy = " ".join(f"{v:.4f}" for v in rng.uniform(-np.pi, np.pi, 3))
        joint_type = "continuous" if limit is None else "revolute"
        limit_xml = (
            "" if limit is None else f'<limit lower="{limit[0]!r}" upper="{limit[1]!r}" effort="1" velocity="2"/>'
        )
        joints.append(
            f'<joint name="j{i}" type="{joint_type}"><parent link="l{link}"/><child link="l{link + 1}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{" ".join(f"{a:.6f}" for a in axis)}"/>{limit_xml}</joint>'
        )
        link += 1
        links.append(f"<link name='l{link}'/>")
        if fixed_after[i]:
            joints.append(
                f'<joint name="f{i}" type="fixed"><parent link="l{link}"/><child link="l{link + 1}"/>'
                f'<origin xyz="0 0 {rng.uniform(0.01, 0.2):.4f}"/></joint>'
            )
            link += 1
            links.append(f"<link name='l{link}'/>")
    return f'<robot name="fuzz">{"".join(links)}{"".join(joints)}</robot>', link


def _chance(draw: st.DrawFn, probability: float) -> bool:
    """True with ``probability``, as drawn (hypothesis favours 0 and the first choice: ``integers(0, 9) == 0`` or
    ``sampled_from`` would pick the rare case far more often than its share)."""
    return bool(np.random.default_rng(draw(st.integers(0, 2**32 - 1))).random() < probability)


@st.composite
def limit_kinds(draw: st.DrawFn, count: int, continuous: bool = True, wide: bool = True) -> list[str]:
    """``count`` joints' limit kinds; one in eight lists has one refused kind (1e308 or lower > upper)."""
    good = tuple(kind for kind in GOOD_KINDS if (continuous or kind != "continuous") and (wide or kind != "wide"))
    kinds = draw(st.lists(st.sampled_from(good), min_size=count, max_size=count))
    if _chance(draw, 1 / 8):
        kinds[draw(st.integers(0, count - 1))] = draw(st.sampled_from(BAD_KINDS))
    return kinds


@st.composite
def model_refs(draw: st.DrawFn) -> tuple[Any, int, bool]:
    """A request's ``model``, its joint count (7 for DH models) and whether it is SRS (the built-ins)."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    source = draw(st.sampled_from(["id", "override", "override", "inline", "urdf", "urdf", "urdf"]))
    if source == "id":
        return draw(st.sampled_from(BUILTIN_IDS)), 7, True
    if source == "override":
        model_id = draw(st.sampled_from(BUILTIN_IDS))
        # a human arm's coupled shoulder limit needs its three shoulder joints within a turn: no wide limits there
        kinds = draw(limit_kinds(7, continuous=False, wide=not model_id.startswith("human")))
        limits = [list(_limit(kind, rng) or ()) for kind in kinds]
        return {"id": model_id, "limits": limits}, 7, True
    if source == "inline":
        joints = []
        for i, kind in enumerate(draw(limit_kinds(7))):
            limit = _limit(kind, rng)
            joint = {
                "name": f"j{i}",
                "alpha": float(rng.choice([0, np.pi / 2, -np.pi / 2])),
                "d": float(rng.uniform(0, 0.4)),
            }
            if limit is not None:
                joint |= {"lower": limit[0], "upper": limit[1]}
            joints.append(joint)
        return {"dh_convention": draw(st.sampled_from(["modified", "standard"])), "joints": joints}, 7, False
    count = int(rng.choice([5, 6, 7, 7, 7, 7, 8, 9, 10, 11]))  # 6 to 10 revolute joints are served
    kinds = draw(limit_kinds(count))
    fixed_after = draw(st.lists(st.booleans(), min_size=count, max_size=count))
    urdf, tip = urdf_text(kinds, fixed_after, rng)
    return {"urdf": urdf, "base_link": "l0", "tip_link": f"l{tip}"}, count, False


def _reached_pose(model: Any, rng: np.random.Generator) -> dict[str, Any] | None:
    """The pose of a random q within the chain's sampling bounds, or None for a model the server refuses."""
    try:
        if isinstance(model, dict) and "urdf" in model:
            chain = chain_from_urdf(model["urdf"], model["base_link"], model["tip_link"])
        else:
            chain = chain_from_model(load_model(model))
    except (SwivelError, ValueError, OverflowError):
        return None
    low, high = chain.sample_bounds()
    return {"matrix": chain_forward(chain, rng.uniform(low, high)).tolist()}


def _random_pose(rng: np.random.Generator) -> dict[str, list[float]]:
    quaternion = rng.normal(size=4) + np.array([0.01, 0, 0, 0])
    return {
        "position": rng.uniform(-2, 2, 3).tolist(),
        "quaternion": (quaternion / np.linalg.norm(quaternion)).tolist(),
    }


#: The deliberate mistakes, one per refused body: an IPOPT-only option with mink, phi and phi_interval together,
#: a swivel angle on a chain that is not SRS, a reference weight without q0, a q0 of the wrong size.
MISTAKES = ("mink-phi", "mink-all", "mink-axis", "phi-and-interval", "phi-not-srs", "reference-no-q0", "q0-size")


def _axis_tolerance(draw: st.DrawFn) -> dict[str, Any]:
    bound = st.one_of(st.none(), st.floats(1e-9, 4.0))
    return {
        "position": draw(st.lists(bound, min_size=3, max_size=3)),
        "orientation": draw(st.lists(bound, min_size=3, max_size=3)),
        "frame": draw(st.sampled_from(["target", "world"])),
    }


def _ipopt_options(draw: st.DrawFn, srs: bool) -> dict[str, Any]:
    """IPOPT's own options, consistent: one swivel target at most (phi or an interval, on SRS chains only)."""
    options: dict[str, Any] = {}
    swivel = draw(st.sampled_from(["none", "none", "phi", "interval"])) if srs else "none"
    if swivel == "phi":
        options["phi"] = draw(small_float)
    elif swivel == "interval":
        options["phi_interval"] = sorted(draw(st.lists(small_float, min_size=2, max_size=2)))
    if draw(st.integers(0, 3)) == 0:
        options["axis_tolerance"] = _axis_tolerance(draw)
    options["starts"] = draw(st.integers(1, 6))
    options["all"] = draw(st.booleans())
    options["seed"] = draw(st.integers(0, 2**32 - 1))
    return options


def _with_mistake(draw: st.DrawFn, body: dict[str, Any], dof: int) -> dict[str, Any]:
    """``body`` with one deliberate mistake (MISTAKES), refused with a 422."""
    mistake = MISTAKES[int(np.random.default_rng(draw(st.integers(0, 2**32 - 1))).integers(len(MISTAKES)))]
    phi = draw(small_float)
    changes: dict[str, Any] = {
        "mink-phi": {"method": "mink", "phi": phi},
        "mink-all": {"method": "mink", "all": True},
        "mink-axis": {"method": "mink", "axis_tolerance": _axis_tolerance(draw)},
        "phi-and-interval": {"method": "ipopt", "phi": phi, "phi_interval": [phi - 0.5, phi + 0.5]},
        "phi-not-srs": {"method": "ipopt", "phi": phi} if isinstance(body["model"], dict) else {},
        "reference-no-q0": {"weights": {**body.get("weights", {}), "reference": 1.0}},
        "q0-size": {"q0": [0.1] * (dof + 1)},
    }[mistake]
    body = body | changes
    if mistake == "reference-no-q0":
        body.pop("q0", None)
    if mistake == "phi-not-srs" and changes:
        body.pop("phi_interval", None)
    return body


@st.composite
def numeric_bodies(draw: st.DrawFn) -> dict[str, Any]:
    """A ``/v1/ik/numeric`` body: valid options for its method and model (the solver is reached unless the model
    has a refused limit), with the edge values above; one body in ten has one deliberate mistake (a 422)."""
    model, dof, srs = draw(model_refs())
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    pose = _reached_pose(model, rng) if draw(st.booleans()) else None
    method = draw(st.sampled_from(["ipopt", "mink"]))
    body: dict[str, Any] = {
        "model": model,
        "pose": pose or _random_pose(rng),
        "method": method,
        "max_time": draw(st.floats(0.02, 0.3)),
    }
    if draw(st.booleans()):
        value = st.one_of(*[small_float] * 9, st.sampled_from([1e300, -1e300]))
        body["q0"] = draw(st.lists(value, min_size=dof, max_size=dof))
    if draw(st.booleans()):
        names = ["position", "orientation", "margin", "posture"] + (["reference"] if "q0" in body else [])
        body["weights"] = {key: draw(weight) for key in draw(st.sets(st.sampled_from(names)))}
    if draw(st.booleans()):
        body["tolerance"] = {"position": draw(st.floats(1e-9, 0.1)), "orientation": draw(st.floats(1e-9, 1.0))}
    if method == "ipopt":
        body |= _ipopt_options(draw, srs)
    return _with_mistake(draw, body, dof) if _chance(draw, 1 / 10) else body
