"""The ``swivel`` command line: serve, models, fk, ik, sweep, plan, view (and map, axis, centre). Same core as
the HTTP API; the commands live in their modules (``ik_cli``, ``numeric_cli``, ``anatomy_cli``, ``maps_cli``,
``motion_cli``) and are imported when they run, so that ``swivel --help`` answers at once.

Errors print one line on stderr (``swivel: error: ...``) and exit with status 2; when nothing solves (no
branch within the limits at --phi, or an infeasible pose) ``swivel: no solution: ...`` and status 1.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from collections.abc import Callable, Sequence
from typing import Any

from swivel.cli_io import CLIError, NoSolution, model_from_spec, table
from swivel.cli_io import read_json as _read_json
from swivel.errors import SwivelError

__all__ = ["CLIError", "NoSolution", "build_parser", "main"]


def _lazy(module: str, name: str) -> Callable[[argparse.Namespace], int]:
    """The command ``name`` of ``module``, imported when it runs (not when the parser is built)."""

    def run(args: argparse.Namespace) -> int:
        return int(getattr(importlib.import_module(module), name)(args))

    return run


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
    from swivel.models import BUILTIN_MODEL_IDS, load_model

    models = [load_model(i) for i in BUILTIN_MODEL_IDS]
    if args.json:
        print(json.dumps([{"id": m.id, "name": m.name, "dof": m.dof, "srs": m.srs is not None} for m in models]))
        return 0
    rows = [[m.id or "", m.name, str(m.dof), "yes" if m.srs else "no"] for m in models]
    print(table(["id", "name", "dof", "closed form"], rows))
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from swivel.models import BUILTIN_MODEL_IDS
    from swivel.viewer.launch import view

    model = model_from_spec(args.model)  # a bad model is one line here, not an error page
    spec = args.model if args.model in BUILTIN_MODEL_IDS else _read_json(args.model, "model")
    if model.dof != 7:
        raise CLIError(f"the viewer draws 7-joint models; {args.model!r} has {model.dof}")
    return view(spec, args.host, args.port, browser=not args.no_browser)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--model",
        default="human-arm-left",
        help="built-in id, a JSON model file, or inline JSON (default human-arm-left)",
    )
    p.add_argument("--degrees", action="store_true", help="angles in and out in degrees (default radians)")
    p.add_argument("--json", action="store_true", help="machine-readable output")


def _pose_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--position", type=float, nargs=3, metavar=("X", "Y", "Z"), help="hand position [m]")
    p.add_argument("--quaternion", type=float, nargs=4, metavar=("W", "X", "Y", "Z"))
    p.add_argument(
        "--palm-normal", type=float, nargs=3, metavar=("X", "Y", "Z"), help="human models: outward palm normal"
    )
    p.add_argument("--fingers", type=float, nargs=3, metavar=("X", "Y", "Z"), help="human models: wrist-to-fingertips")
    p.add_argument("--matrix", type=float, nargs=16, metavar="M", help="4x4 pose, row major")
    p.add_argument("--pose-file", help='JSON file with {"matrix"} or {"position", "quaternion"}')


def _add_service_parsers(sub: Any) -> None:
    """serve, models."""
    serve = sub.add_parser("serve", help="serve the HTTP API (env HOST, PORT)")
    serve.add_argument("--host", default=None)
    serve.add_argument("--port", type=int, default=None)
    serve.add_argument("--workers", type=int, default=None, help="worker processes (env SWIVEL_WORKERS, default 1)")
    serve.set_defaults(func=cmd_serve)

    models = sub.add_parser("models", help="list the built-in models")
    models.add_argument("--json", action="store_true")
    models.set_defaults(func=cmd_models)


def _add_kinematics_parsers(sub: Any) -> None:
    """fk, export-osim, ik, sweep."""
    fk = sub.add_parser("fk", help="forward kinematics")
    _common(fk)
    fk.add_argument("--q", type=float, nargs=7, required=True, metavar="Q", help="7 joint values")
    fk.add_argument("--anatomical", action="store_true", help="also the ISB angles and MoBL-ARMS coordinates")
    fk.add_argument("--side", choices=("left", "right"), help="--anatomical: the arm's side (non-human models)")
    fk.set_defaults(func=_lazy("swivel.ik_cli", "cmd_fk"))

    export = sub.add_parser("export-osim", help="the model as an OpenSim 4 model (.osim), or a motion as markers")
    export.add_argument("model", help="built-in id, a JSON model file, or inline JSON")
    export.add_argument("-o", "--output", help="output file (default stdout)")
    export.add_argument("--format", choices=("osim", "trc"), default="osim", help="osim (default) or trc markers")
    export.add_argument("--motion", help="--format trc: an OpenSim .mot/.sto with the model's joint columns")
    export.add_argument("--clamped", action="store_true", help="osim: OpenSim clamps coordinates to their ranges")
    export.set_defaults(func=_lazy("swivel.anatomy_cli", "cmd_export_osim"))

    ik = sub.add_parser("ik", help="closed-form IK: at --phi, or with phi optimised against the limits")
    _common(ik)
    _pose_flags(ik)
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
    ik.set_defaults(func=_lazy("swivel.ik_cli", "cmd_ik"))

    sweep = sub.add_parser("sweep", help="joint angles as functions of phi, with the exact feasible intervals")
    _common(sweep)
    _pose_flags(sweep)
    sweep.add_argument("--step", type=float, help="phi step (rad, or deg with --degrees; default 1 deg)")
    sweep.add_argument("--plot", help="write the plot to this .png or .svg file")
    sweep.set_defaults(func=_lazy("swivel.ik_cli", "cmd_sweep"))


def _add_plan_and_view_parsers(sub: Any) -> None:
    """plan (``swivel.plan_cli``), view."""
    from swivel.plan_cli import add_plan_parser  # here: it imports the CLI's shared helpers

    add_plan_parser(sub)
    view = sub.add_parser("view", help="open the 3D viewer in a browser (starts a local server if none runs)")
    view.add_argument(
        "model", nargs="?", default="human-arm-left", help="built-in id, a JSON model file, or inline JSON"
    )
    view.add_argument("--host", default="127.0.0.1")
    view.add_argument("--port", type=int, default=8000)
    view.add_argument("--no-browser", action="store_true", help="print the address only")
    view.set_defaults(func=cmd_view)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="swivel", description="IK and trajectories for 7-DOF arms.")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_service_parsers(sub)
    _add_kinematics_parsers(sub)
    _add_plan_and_view_parsers(sub)
    from swivel.maps_cli import add_map_parser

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
