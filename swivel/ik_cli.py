"""``swivel fk``, ``swivel ik`` and ``swivel sweep``: translate flags to the core's input and its answers to
tables or JSON in the user's units (the IK itself is :mod:`swivel.ik`, shared with POST /v1/ik)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swivel.cli_io import (
    CLIError,
    NoSolution,
    angle_in,
    angle_out,
    model_from_spec,
    phi_in,
    plot_format,
    pose_from_args,
    scalar_out,
    table,
)

if TYPE_CHECKING:
    from swivel.ik import IKAnswer, Solution
    from swivel.kinematics.model import ArmModel
    from swivel.solvers.redundancy import Objective

SIGNS = ("shoulder", "elbow", "wrist")


def _branch(index: int) -> dict[str, int]:
    from swivel.solvers.closed_form import BRANCHES

    return dict(zip(SIGNS, BRANCHES[index], strict=True))


def _signs(branch: dict[str, int]) -> str:
    return "/".join(f"{v:+d}" for v in branch.values())


def cmd_fk(args: argparse.Namespace) -> int:
    from swivel.kinematics.fk import forward_kinematics
    from swivel.kinematics.limit_check import degrees_hint, describe, violations

    model = model_from_spec(args.model)
    q = angle_in(args.q, args.degrees)
    result = forward_kinematics(model, q)
    phi = float(result.phi[0]) if result.phi_defined[0] else None
    points = {name: getattr(result, name)[0].tolist() for name in ("shoulder", "elbow", "wrist", "hand")}
    outside = violations(model, q[0] if q.ndim == 2 else q)
    out: dict[str, Any] = {
        "pose": {"matrix": result.pose[0].tolist()},
        "points": points,
        "phi": scalar_out(phi, args.degrees),
        "within_limits": not outside,
        "outside": [
            {
                "name": v.name,
                "joint": v.joint,
                **{k: scalar_out(getattr(v, k), args.degrees) for k in ("value", "lower", "upper")},
            }
            for v in outside
        ],
    }
    hint = degrees_hint(q)
    if args.anatomical:
        from swivel.anatomy_cli import fk_anatomical

        out["anatomical"] = fk_anatomical(model, q, args.side, args.degrees)
    if args.json:
        print(json.dumps(out))
        return 0
    if outside:
        print(f"outside the limits: {describe(outside, args.degrees)}")
    if hint:
        print(f"hint: {hint}")
    _print_fk(model, result.pose[0], points, out["phi"], args.degrees)
    if args.anatomical:
        from swivel.anatomy_cli import print_anatomical

        print_anatomical(out["anatomical"], args.degrees)
    return 0


def _print_fk(model: ArmModel, pose: Any, points: dict[str, list[float]], phi: float | None, degrees: bool) -> None:
    print(f"model: {model.id or model.name}")
    print("hand pose (transform_hand_to_world) [m]:")
    for row in pose:
        print("  " + "  ".join(f"{v:10.6f}" for v in row))
    rows = [[name, *(f"{v:.6f}" for v in coords)] for name, coords in points.items()]
    print(table(["point", "x [m]", "y [m]", "z [m]"], rows))
    unit = "deg" if degrees else "rad"
    print(f"phi: {'undefined (straight arm)' if phi is None else f'{phi:.6f} {unit}'}")


def objective_from_args(args: argparse.Namespace) -> Objective:
    """The core objective of ``--objective`` (with ``--prefer-phi`` or ``--q-ref``)."""
    from swivel.solvers.redundancy import Objective

    if args.objective == "closest_phi":
        if args.prefer_phi is None:
            raise CLIError("--objective closest_phi needs --prefer-phi")
        return Objective("closest_phi", phi=float(angle_in([args.prefer_phi], args.degrees)[0]))
    if args.objective == "closest_q":
        if args.q_ref is None:
            raise CLIError("--objective closest_q needs --q-ref")
        return Objective("closest_q", q=tuple(angle_in(args.q_ref, args.degrees).tolist()))
    return Objective(args.objective)


def _solution_rows(solutions: list[Solution], degrees: bool) -> list[dict[str, Any]]:
    return [
        {
            "q": angle_out(s.q, degrees),
            "phi": scalar_out(s.phi, degrees),
            "branch": _branch(s.branch),
            "within_limits": s.within_limits,
            "position_error": s.position_error,
            "orientation_error": s.orientation_error,
        }
        for s in solutions
    ]


def _print_solutions(model: ArmModel, solutions: list[dict[str, Any]], degrees: bool) -> None:
    unit = "deg" if degrees else "rad"
    header = [
        "branch s/e/w",
        f"phi [{unit}]",
        *(f"{n} [{unit}]" for n in model.joint_names),
        "in limits",
        "pos err [m]",
    ]
    rows = [
        [
            _signs(s["branch"]),
            f"{s['phi']:.4f}",
            *(f"{v:.4f}" for v in s["q"]),
            "yes" if s["within_limits"] else "no",
            f"{s['position_error']:.1e}",
        ]
        for s in solutions
    ]
    print(table(header, rows))


def _feasible_rows(intervals: list[list[tuple[float, float]]], degrees: bool) -> list[dict[str, Any]]:
    return [
        {"branch": _branch(b), "intervals": [angle_out(np.array(i), degrees) for i in spans]}
        for b, spans in enumerate(intervals)
    ]


def cmd_ik(args: argparse.Namespace) -> int:
    from swivel.ik import solve_ik

    model = model_from_spec(args.model)
    if args.method != "closed_form":
        from swivel.numeric_cli import ik_numeric

        return ik_numeric(args, model, pose_from_args(args))
    from swivel.solvers.closed_form import require_srs

    require_srs(model)
    pose = pose_from_args(args)
    if args.phi is not None:
        phi = phi_in(args.phi, args.degrees)
        return _ik_at_phi(args, phi, solve_ik(model, pose, phi, respect_limits=not args.all))
    answer = solve_ik(model, pose, objective=objective_from_args(args))
    if answer.status == "infeasible":
        raise NoSolution(answer.reason(args.degrees))
    solutions = _solution_rows(answer.solutions, args.degrees)
    feasible = _feasible_rows(answer.feasible_phi or [], args.degrees)
    if args.json:
        print(json.dumps({"solutions": solutions, "feasible_phi": feasible}))
        return 0
    print(f"objective: {args.objective} (best first, then the best of each other feasible branch)")
    _print_solutions(model, solutions, args.degrees)
    print(f"feasible phi [{'deg' if args.degrees else 'rad'}]:")
    for entry in feasible:
        if entry["intervals"]:
            text = ", ".join(f"[{lo:.4f}, {hi:.4f}]" for lo, hi in entry["intervals"])
            print(f"  {_signs(entry['branch'])}: {text}")
    return 0


def _ik_at_phi(args: argparse.Namespace, phi: float, answer: IKAnswer) -> int:
    from swivel.kinematics.limit_check import describe

    unit = "deg" if args.degrees else "rad"
    solved = scalar_out(answer.phi, args.degrees)
    if abs(phi) > np.pi and not args.json:
        print(f"phi {args.phi:g} {unit} wrapped to {solved:.6g} {unit}")
    solutions = _solution_rows(answer.solutions, args.degrees)
    if args.json:
        print(json.dumps({"solutions": solutions}))
    elif solutions:
        _print_solutions(answer.model, solutions, args.degrees)
    if solutions:
        return 0
    closest = (answer.outside or [[]])[answer.closest_branch]
    spans = [
        f"[{lo:.4f}, {hi:.4f}]"
        for b in answer.feasible_phi or []
        for lo, hi in (angle_out(np.array(i), args.degrees) for i in b)
    ]
    where = f"feasible phi [{unit}] on some branch: {', '.join(spans)}" if spans else "no phi is feasible"
    raise NoSolution(
        f"no branch within the joint limits at phi = {solved:.6g} {unit}; the closest breaks "
        f"{describe(closest, args.degrees)}; {where} (--all shows all eight branches)"
    )


def cmd_sweep(args: argparse.Namespace) -> int:
    from swivel.plots import sweep_plot
    from swivel.solvers.closed_form import BRANCHES, check_reachable, require_srs
    from swivel.solvers.sweep import sweep_phi

    model = model_from_spec(args.model)
    require_srs(model)
    pose = pose_from_args(args)
    step = np.radians(1.0) if args.step is None else float(angle_in([args.step], args.degrees)[0])
    if not 1e-4 < step <= 0.5:
        raise CLIError("--step must be between 1e-4 and 0.5 rad")
    sweep = sweep_phi(model, pose, step)
    check_reachable(model, sweep)
    if args.plot:
        image_format = plot_format(args.plot)
        try:
            Path(args.plot).write_bytes(sweep_plot(model, sweep, image_format))
        except OSError as exc:
            raise CLIError(f"cannot write {Path(args.plot)}: {exc.strerror}") from exc
    out: dict[str, Any] = {
        "phi": angle_out(sweep.phi, args.degrees),
        "branches": [
            {
                "branch": _branch(b),
                "q": [angle_out(row, args.degrees) for row in sweep.q_unwrapped[:, b]],
                "intervals": [angle_out(np.array(i), args.degrees) for i in sweep.intervals[b]],
            }
            for b in range(len(BRANCHES))
        ],
    }
    if args.json:
        print(json.dumps(out))
        return 0
    print(f"{len(sweep.phi)} swivel angles; feasible phi [{'deg' if args.degrees else 'rad'}] per branch:")
    for entry in out["branches"]:
        text = ", ".join(f"[{lo:.4f}, {hi:.4f}]" for lo, hi in entry["intervals"]) or "none"
        print(f"  {_signs(entry['branch'])}: {text}")
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0
