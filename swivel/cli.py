"""The ``swivel`` command line: serve, models, fk, ik, sweep, plan, view. Same core as the HTTP API.

Errors print one line on stderr (``swivel: error: ...``) and exit with status 2; when nothing solves (no
branch within the limits at --phi, or an infeasible pose) ``swivel: no solution: ...`` and status 1.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from swivel.errors import SwivelError
from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.limit_check import degrees_hint, describe, violations
from swivel.kinematics.model import MAX_ANGLE, ArmModel
from swivel.kinematics.pose import pose_from_matrix, pose_from_position_quaternion
from swivel.kinematics.rotations import FloatArray
from swivel.models import BUILTIN_MODEL_IDS, load_model
from swivel.plots import sweep_plot
from swivel.solvers.closed_form import BRANCHES, ClosedFormIK, check_reachable, require_srs, solve_at_phi
from swivel.solvers.redundancy import Objective, blocking_message, resolve
from swivel.solvers.sweep import PLOT_MEDIA_TYPES, sweep_phi


class CLIError(SwivelError):
    """A user error to report in one line (a SwivelError, so that it is caught under ``python -m swivel.cli`` too,
    where the subcommand modules raise ``swivel.cli``'s class and ``main`` runs in ``__main__``)."""


class NoSolution(Exception):
    """Nothing solves (exit status 1): the reason, in the user's units."""


def _read_json(text_or_path: str, what: str) -> Any:
    try:
        if text_or_path.lstrip().startswith(("{", "[")):
            return json.loads(text_or_path)
        return json.loads(Path(text_or_path).read_text())
    except OSError as exc:
        raise CLIError(f"cannot read {what} file {text_or_path!r}: {exc.strerror}") from exc
    except json.JSONDecodeError as exc:
        raise CLIError(f"{what} is not valid JSON: {exc}") from exc


def _model(spec: str) -> ArmModel:
    if spec in BUILTIN_MODEL_IDS or not (spec.lstrip().startswith("{") or Path(spec).suffix == ".json"):
        return load_model(spec)
    return load_model(_read_json(spec, "model"))


def _angle_in(values: Sequence[float], degrees: bool) -> FloatArray:
    array = np.asarray(values, dtype=float)
    return np.radians(array) if degrees else array


def _angle_out(values: FloatArray, degrees: bool) -> list[float]:
    return [float(v) for v in (np.degrees(values) if degrees else np.asarray(values))]


def _scalar_out(value: float | None, degrees: bool) -> float | None:
    return None if value is None else (float(np.degrees(value)) if degrees else float(value))


def _phi_in(value: float, degrees: bool) -> float:
    """A swivel angle from the command line [rad]: at most 1000 rad in size (else a unit mistake)."""
    phi = float(_angle_in([value], degrees)[0])
    if not np.isfinite(phi) or abs(phi) > MAX_ANGLE:
        limit = f"{np.degrees(MAX_ANGLE):.6g} deg" if degrees else f"{MAX_ANGLE:g} rad"
        raise CLIError(f"--phi must be finite and at most {limit} in size, got {value:g}")
    return phi


def _pose(args: argparse.Namespace) -> FloatArray:
    anatomical = args.palm_normal is not None or args.fingers is not None
    given = [
        args.pose_file is not None,
        args.matrix is not None,
        args.position is not None or args.quaternion is not None or anatomical,
    ]
    if sum(given) > 1 or (anatomical and args.quaternion is not None):
        raise CLIError(
            "give the pose one way only: --position/--quaternion, --position/--palm-normal/--fingers, --matrix, "
            "or --pose-file"
        )
    if args.pose_file:
        data = _read_json(args.pose_file, "pose")
        if isinstance(data, dict) and "pose" in data:
            data = data["pose"]
        if isinstance(data, dict) and "matrix" in data:
            return pose_from_matrix(data["matrix"])
        if isinstance(data, dict) and "position" in data and "quaternion" in data:
            return pose_from_position_quaternion(data["position"], data["quaternion"])
        if isinstance(data, dict) and {"position", "palm_normal", "fingers"} <= set(data):
            return pose_from_hand_vectors(data["position"], data["palm_normal"], data["fingers"])
        raise CLIError(
            'pose file must hold {"matrix": 4x4}, {"position": [3], "quaternion": [4]} or '
            '{"position": [3], "palm_normal": [3], "fingers": [3]}'
        )
    if args.matrix is not None:
        return pose_from_matrix(np.asarray(args.matrix, dtype=float).reshape(4, 4))
    if args.position is not None and args.quaternion is not None:
        return pose_from_position_quaternion(args.position, args.quaternion)
    if args.position is not None and args.palm_normal is not None and args.fingers is not None:
        return pose_from_hand_vectors(args.position, args.palm_normal, args.fingers)
    raise CLIError(
        "give the pose as --position and --quaternion, --position --palm-normal --fingers, --matrix, or --pose-file"
    )


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(header, widths, strict=True))]
    lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths, strict=True)) for row in rows]
    return "\n".join(lines)


def cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn
    from pydantic import ValidationError

    from swivel.service.server import raise_descriptor_limit, uvicorn_options
    from swivel.service.settings import Settings

    try:  # a configuration error refuses to start, in one line
        settings = Settings()
        raise_descriptor_limit(settings.max_connections)
    except (ValidationError, ValueError) as error:
        errors = error.errors() if isinstance(error, ValidationError) else []
        message = "; ".join(str(e["msg"]) for e in errors) if errors else str(error)
        print(f"swivel: error: configuration: {message}", file=sys.stderr)
        return 2
    uvicorn.run(
        "swivel.service.app:create_app",
        host=args.host or settings.host,
        port=args.port or settings.port,
        workers=args.workers or settings.workers,
        **uvicorn_options(settings),  # header cap and timeout, keep-alive, connection limit, graceful shutdown
    )
    return 0


def cmd_models(args: argparse.Namespace) -> int:
    models = [load_model(i) for i in BUILTIN_MODEL_IDS]
    if args.json:
        print(json.dumps([{"id": m.id, "name": m.name, "dof": m.dof, "srs": m.srs is not None} for m in models]))
        return 0
    rows = [[m.id or "", m.name, str(m.dof), "yes" if m.srs else "no"] for m in models]
    print(_table(["id", "name", "dof", "closed form"], rows))
    return 0


def cmd_fk(args: argparse.Namespace) -> int:
    model = _model(args.model)
    q = _angle_in(args.q, args.degrees)
    result = forward_kinematics(model, q)
    phi = float(result.phi[0]) if result.phi_defined[0] else None
    points = {name: getattr(result, name)[0].tolist() for name in ("shoulder", "elbow", "wrist", "hand")}
    out: dict[str, Any] = {
        "pose": {"matrix": result.pose[0].tolist()},
        "points": points,
        "phi": None if phi is None else (float(np.degrees(phi)) if args.degrees else phi),
    }
    outside = violations(model, q[0] if q.ndim == 2 else q)
    out["within_limits"] = not outside
    out["outside"] = [
        {
            "name": v.name,
            "joint": v.joint,
            **{k: _scalar_out(getattr(v, k), args.degrees) for k in ("value", "lower", "upper")},
        }
        for v in outside
    ]
    hint = degrees_hint(q)
    if args.anatomical:
        from swivel.anatomy_cli import fk_anatomical

        out["anatomical"] = fk_anatomical(model, q, args.side, args.degrees)
    if args.json:
        print(json.dumps(out))
        return 0
    unit = "deg" if args.degrees else "rad"
    if outside:
        print(f"outside the limits: {describe(outside, args.degrees)}")
    if hint:
        print(f"hint: {hint}")
    print(f"model: {model.id or model.name}")
    print("hand pose (transform_hand_to_world) [m]:")
    for row in result.pose[0]:
        print("  " + "  ".join(f"{v:10.6f}" for v in row))
    print(
        _table(
            ["point", "x [m]", "y [m]", "z [m]"],
            [[name, *(f"{v:.6f}" for v in coords)] for name, coords in points.items()],
        )
    )
    phi_text = "undefined (straight arm)" if out["phi"] is None else f"{out['phi']:.6f} {unit}"
    print(f"phi: {phi_text}")
    if args.anatomical:
        from swivel.anatomy_cli import print_anatomical

        print_anatomical(out["anatomical"], args.degrees)
    return 0


def _objective(args: argparse.Namespace) -> Objective:
    if args.objective == "closest_phi":
        if args.prefer_phi is None:
            raise CLIError("--objective closest_phi needs --prefer-phi")
        return Objective("closest_phi", phi=float(_angle_in([args.prefer_phi], args.degrees)[0]))
    if args.objective == "closest_q":
        if args.q_ref is None:
            raise CLIError("--objective closest_q needs --q-ref")
        return Objective("closest_q", q=tuple(_angle_in(args.q_ref, args.degrees).tolist()))
    return Objective(args.objective)


def _solution_rows(
    model: ArmModel, result: ClosedFormIK, pairs: list[tuple[int, int]], degrees: bool
) -> list[dict[str, Any]]:
    return [
        {
            "q": _angle_out(result.q[row, branch], degrees),
            "phi": _angle_out(result.phi[row : row + 1], degrees)[0],
            "branch": dict(zip(("shoulder", "elbow", "wrist"), BRANCHES[branch], strict=True)),
            "within_limits": bool(result.within_limits[row, branch]),
            "position_error": float(result.position_error[row, branch]),
            "orientation_error": float(result.orientation_error[row, branch]),
        }
        for row, branch in pairs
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
            "/".join(f"{v:+d}" for v in s["branch"].values()),
            f"{s['phi']:.4f}",
            *(f"{v:.4f}" for v in s["q"]),
            "yes" if s["within_limits"] else "no",
            f"{s['position_error']:.1e}",
        ]
        for s in solutions
    ]
    print(_table(header, rows))


def cmd_ik(args: argparse.Namespace) -> int:
    model = _model(args.model)
    if args.method != "closed_form":
        from swivel.numeric_cli import ik_numeric

        return ik_numeric(args, model, _pose(args))
    require_srs(model)
    pose = _pose(args)[None]
    if args.phi is not None:
        return _ik_at_phi(args, model, pose)
    resolution = resolve(model, pose, _objective(args))
    check_reachable(model, resolution)
    if resolution.status_of(0) == "infeasible":
        raise NoSolution(blocking_message(model, resolution, 0, args.degrees))
    ranked = resolution.ranked_branches(0)
    result = solve_at_phi(model, np.repeat(pose, len(ranked), 0), resolution.best_phi[0, ranked])
    solutions = _solution_rows(model, result, list(enumerate(ranked)), args.degrees)
    feasible: list[dict[str, Any]] = [
        {
            "branch": dict(zip(("shoulder", "elbow", "wrist"), BRANCHES[b], strict=True)),
            "intervals": [_angle_out(np.array(i), args.degrees) for i in intervals],
        }
        for b, intervals in enumerate(resolution.intervals_of(0))
    ]
    if args.json:
        print(json.dumps({"solutions": solutions, "feasible_phi": feasible}))
        return 0
    print(f"objective: {args.objective} (best first, then the best of each other feasible branch)")
    _print_solutions(model, solutions, args.degrees)
    unit = "deg" if args.degrees else "rad"
    print(f"feasible phi [{unit}]:")
    for entry in feasible:
        if entry["intervals"]:
            text = ", ".join(f"[{lo:.4f}, {hi:.4f}]" for lo, hi in entry["intervals"])
            print(f"  {'/'.join(f'{v:+d}' for v in entry['branch'].values())}: {text}")
    return 0


def _ik_at_phi(args: argparse.Namespace, model: ArmModel, pose: FloatArray) -> int:
    phi = _phi_in(args.phi, args.degrees)
    result = solve_at_phi(model, pose, np.array([phi]))
    check_reachable(model, result)
    unit = "deg" if args.degrees else "rad"
    solved = _angle_out(result.phi, args.degrees)[0]
    if abs(phi) > np.pi and not args.json:
        print(f"phi {args.phi:g} {unit} wrapped to {solved:.6g} {unit}")
    pairs = [(0, b) for b in range(len(BRANCHES)) if result.within_limits[0, b] or args.all]
    solutions = _solution_rows(model, result, pairs, args.degrees)
    if args.json:
        print(json.dumps({"solutions": solutions}))
    elif solutions:
        _print_solutions(model, solutions, args.degrees)
    if solutions:
        return 0
    outside = [violations(model, result.q[0, b]) for b in range(len(BRANCHES))]
    closest = min(outside, key=len)
    feasible = resolve(model, pose).intervals_of(0)
    spans = [f"[{lo:.4f}, {hi:.4f}]" for b in feasible for lo, hi in (_angle_out(np.array(i), args.degrees) for i in b)]
    where = f"feasible phi [{unit}] on some branch: {', '.join(spans)}" if spans else "no phi is feasible"
    raise NoSolution(
        f"no branch within the joint limits at phi = {solved:.6g} {unit}; the closest breaks "
        f"{describe(closest, args.degrees)}; {where} (--all shows all eight branches)"
    )


def cmd_sweep(args: argparse.Namespace) -> int:
    model = _model(args.model)
    require_srs(model)
    pose = _pose(args)
    step = np.radians(1.0) if args.step is None else float(_angle_in([args.step], args.degrees)[0])
    if not 1e-4 < step <= 0.5:
        raise CLIError("--step must be between 1e-4 and 0.5 rad")
    sweep = sweep_phi(model, pose, step)
    check_reachable(model, sweep)
    if args.plot:
        path = Path(args.plot)
        image_format = path.suffix.lstrip(".").lower() or "png"
        if image_format not in PLOT_MEDIA_TYPES:
            raise CLIError(f"--plot must end in .png or .svg, got {path.name!r}")
        try:
            path.write_bytes(sweep_plot(model, sweep, image_format))
        except OSError as exc:
            raise CLIError(f"cannot write {path}: {exc.strerror}") from exc
    out: dict[str, Any] = {
        "phi": _angle_out(sweep.phi, args.degrees),
        "branches": [
            {
                "branch": dict(zip(("shoulder", "elbow", "wrist"), BRANCHES[b], strict=True)),
                "q": [_angle_out(row, args.degrees) for row in sweep.q_unwrapped[:, b]],
                "intervals": [_angle_out(np.array(i), args.degrees) for i in sweep.intervals[b]],
            }
            for b in range(len(BRANCHES))
        ],
    }
    if args.json:
        print(json.dumps(out))
    else:
        unit = "deg" if args.degrees else "rad"
        print(f"{len(sweep.phi)} swivel angles; feasible phi [{unit}] per branch:")
        for entry in out["branches"]:
            text = ", ".join(f"[{lo:.4f}, {hi:.4f}]" for lo, hi in entry["intervals"]) or "none"
            print(f"  {'/'.join(f'{v:+d}' for v in entry['branch'].values())}: {text}")
        if args.plot:
            print(f"plot written to {args.plot}")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from swivel.viewer.launch import view

    model = _model(args.model)  # a bad model is one line here, not an error page
    spec = args.model if args.model in BUILTIN_MODEL_IDS else _read_json(args.model, "model")
    if model.dof != 7:
        raise CLIError(f"the viewer draws 7-joint models; {args.model!r} has {model.dof}")
    return view(spec, args.host, args.port, browser=not args.no_browser)


def cmd_export_osim(args: argparse.Namespace) -> int:
    from swivel.anatomy_cli import export_osim

    model = _model(args.model)
    motion = None
    if args.motion is not None:
        try:
            motion = Path(args.motion).read_text()
        except OSError as exc:
            raise CLIError(f"cannot read motion file {args.motion!r}: {exc.strerror}") from exc
    _write(args.output, export_osim(model, args.format, motion, Path(args.output or "motion.trc").name, args.clamped))
    if args.output:
        print(f"{args.format} of {model.id or model.name} -> {args.output}", file=sys.stderr)
    return 0


def _write(target: str | None, data: bytes) -> None:
    if target is None or target == "-":
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return
    try:
        Path(target).write_bytes(data)
    except OSError as exc:
        raise CLIError(f"cannot write {target}: {exc.strerror}") from exc


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="swivel", description="IK and trajectories for 7-DOF arms.")
    sub = parser.add_subparsers(dest="command", required=True)

    serve = sub.add_parser("serve", help="serve the HTTP API (env HOST, PORT)")
    serve.add_argument("--host", default=None)
    serve.add_argument("--port", type=int, default=None)
    serve.add_argument("--workers", type=int, default=None, help="worker processes (env SWIVEL_WORKERS, default 1)")
    serve.set_defaults(func=cmd_serve)

    models = sub.add_parser("models", help="list the built-in models")
    models.add_argument("--json", action="store_true")
    models.set_defaults(func=cmd_models)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--model",
            default="human-arm-left",
            help="built-in id, a JSON model file, or inline JSON (default human-arm-left)",
        )
        p.add_argument("--degrees", action="store_true", help="angles in and out in degrees (default radians)")
        p.add_argument("--json", action="store_true", help="machine-readable output")

    fk = sub.add_parser("fk", help="forward kinematics")
    common(fk)
    fk.add_argument("--q", type=float, nargs=7, required=True, metavar="Q", help="7 joint values")
    fk.add_argument("--anatomical", action="store_true", help="also the ISB angles and MoBL-ARMS coordinates")
    fk.add_argument("--side", choices=("left", "right"), help="--anatomical: the arm's side (non-human models)")
    fk.set_defaults(func=cmd_fk)

    export = sub.add_parser("export-osim", help="the model as an OpenSim 4 model (.osim), or a motion as markers")
    export.add_argument("model", help="built-in id, a JSON model file, or inline JSON")
    export.add_argument("-o", "--output", help="output file (default stdout)")
    export.add_argument("--format", choices=("osim", "trc"), default="osim", help="osim (default) or trc markers")
    export.add_argument("--motion", help="--format trc: an OpenSim .mot/.sto with the model's joint columns")
    export.add_argument("--clamped", action="store_true", help="osim: OpenSim clamps coordinates to their ranges")
    export.set_defaults(func=cmd_export_osim)

    def pose_flags(p: argparse.ArgumentParser) -> None:
        p.add_argument("--position", type=float, nargs=3, metavar=("X", "Y", "Z"), help="hand position [m]")
        p.add_argument("--quaternion", type=float, nargs=4, metavar=("W", "X", "Y", "Z"))
        p.add_argument(
            "--palm-normal", type=float, nargs=3, metavar=("X", "Y", "Z"), help="human models: outward palm normal"
        )
        p.add_argument(
            "--fingers", type=float, nargs=3, metavar=("X", "Y", "Z"), help="human models: wrist-to-fingertips"
        )
        p.add_argument("--matrix", type=float, nargs=16, metavar="M", help="4x4 pose, row major")
        p.add_argument("--pose-file", help='JSON file with {"matrix"} or {"position", "quaternion"}')

    ik = sub.add_parser("ik", help="closed-form IK: at --phi, or with phi optimised against the limits")
    common(ik)
    pose_flags(ik)
    ik.add_argument("--phi", type=float, help="swivel angle (rad, or deg with --degrees); omit to optimise")
    ik.add_argument("--all", action="store_true", help="with --phi: also show branches outside the limits")
    ik.add_argument(
        "--objective",
        default="max_margin",
        choices=["max_margin", "closest_phi", "closest_q", "natural"],
        help="without --phi: how to choose phi (default max_margin)",
    )
    ik.add_argument("--prefer-phi", type=float, help="the preferred phi of --objective closest_phi")
    ik.add_argument("--q-ref", type=float, nargs=7, metavar="Q", help="the reference q of --objective closest_q")
    ik.add_argument(
        "--method",
        default="closed_form",
        choices=["closed_form", "ipopt", "mink"],
        help="closed_form (default, SRS models), or numeric IK for any model: ipopt or mink",
    )
    ik.add_argument("--q0", type=float, nargs="+", metavar="Q", help="ipopt/mink: initial guess")
    ik.add_argument("--max-time", type=float, default=1.0, help="ipopt/mink: deadline [s] (default 1)")
    ik.set_defaults(func=cmd_ik)

    sweep = sub.add_parser("sweep", help="joint angles as functions of phi, with the exact feasible intervals")
    common(sweep)
    pose_flags(sweep)
    sweep.add_argument("--step", type=float, help="phi step (rad, or deg with --degrees; default 1 deg)")
    sweep.add_argument("--plot", help="write the plot to this .png or .svg file")
    sweep.set_defaults(func=cmd_sweep)

    view = sub.add_parser("view", help="open the 3D viewer in a browser (starts a local server if none runs)")
    view.add_argument(
        "model", nargs="?", default="human-arm-left", help="built-in id, a JSON model file, or inline JSON"
    )
    view.add_argument("--host", default="127.0.0.1")
    view.add_argument("--port", type=int, default=8000)
    view.add_argument("--no-browser", action="store_true", help="print the address only")
    view.set_defaults(func=cmd_view)

    from swivel.plan_cli import add_plan_parser  # here: it imports this module

    add_plan_parser(sub)

    from swivel.maps_cli import add_map_parser  # here: it imports this module

    add_map_parser(sub)

    from swivel.motion_cli import add_parsers  # swivel axis, swivel centre (motion capture)

    add_parsers(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except NoSolution as exc:
        print(f"swivel: no solution: {exc}", file=sys.stderr)
        return 1
    except (SwivelError, CLIError) as exc:
        print(f"swivel: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. head: stop quietly
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
