"""``swivel plan``: a trajectory from a JSON spec (an endpoint's body plus ``"type": "joint" | "cartesian"``),
written as CSV, JSON, OpenSim .mot or .trc, with an optional plot. It reads the spec with
:mod:`swivel.plan_spec`, calls the use case :mod:`swivel.plan` and writes the answer of :mod:`swivel.plan_answer`
(the endpoints' answer builder too): no HTTP layer is loaded.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from swivel.cli_io import CLIError, read_json, write


def add_plan_parser(sub: Any) -> None:
    """The ``plan`` subcommand on the ``swivel`` parser's subparsers."""
    plan = sub.add_parser(
        "plan", help='plan a trajectory from a JSON spec (an endpoint\'s body plus "type": joint|cartesian)'
    )
    plan.add_argument("spec", help="spec file (or inline JSON)")
    plan.add_argument(
        "--format", choices=("csv", "json", "mot", "trc"), help="output format (default: from -o, else json)"
    )
    plan.add_argument(
        "--coordinates",
        choices=("model", "mobl-arms"),
        default="model",
        help="csv/mot columns: the model's joints (default) or the MoBL-ARMS coordinates of each sample",
    )
    plan.add_argument("-o", "--output", help="output file (default stdout)")
    plan.add_argument(
        "--plot",
        help="also write q, qd, qdd against time with the limits (Cartesian: and hand speed, phi) to a .png or .svg",
    )
    plan.add_argument("--degrees", action="store_true", help="CSV angles in degrees (.mot is always degrees)")
    plan.add_argument("--derivatives", action="store_true", help="CSV: add qd, qdd, qddd columns")
    plan.add_argument(
        "--duration", type=float, help="joint plans: total time [s], at least the minimum (the plan is stretched)"
    )
    plan.add_argument("--quiet", action="store_true", help="no progress bar")
    plan.set_defaults(func=cmd_plan)


def cmd_plan(args: argparse.Namespace) -> int:
    from swivel.plan import JointPlanInput, plan_joint, plan_path
    from swivel.plan_answer import plan_answer, without_none
    from swivel.plan_spec import plan_input
    from swivel.plots import PLOT_MEDIA_TYPES, trajectory_plot
    from swivel.trajectories.export import FORMATS, to_csv, to_json, to_mot

    spec = read_json(args.spec, "spec")
    if args.duration is not None:
        if not isinstance(spec, dict) or spec.get("type") != "joint":
            raise CLIError('--duration applies to joint plans (a spec with "type": "joint")')
        spec = {**spec, "duration": args.duration}
    request = plan_input(spec)  # the spec's own validation, as strict as the endpoints' (one-line errors)
    kind = "joint" if isinstance(request, JointPlanInput) else "cartesian"
    out_format = args.format or (Path(args.output).suffix.lstrip(".").lower() if args.output else "json")
    if out_format not in (*FORMATS, "trc"):
        raise CLIError(f"--format must be one of {', '.join(FORMATS)}, trc, got {out_format!r}")
    if args.coordinates != "model" and (out_format not in ("csv", "mot") or args.derivatives):
        raise CLIError("--coordinates mobl-arms applies to --format csv or mot, without --derivatives")
    image_format = Path(args.plot).suffix.lstrip(".").lower() if args.plot else None
    if image_format is not None and image_format not in PLOT_MEDIA_TYPES:
        raise CLIError(f"--plot must end in .png or .svg, got {Path(args.plot).name!r}")
    show_progress = sys.stderr.isatty() and not args.quiet
    bar = None
    if show_progress:
        from tqdm import tqdm

        bar = tqdm(total=100, desc=f"planning {kind}", unit="%", file=sys.stderr, leave=False)

    def progress(fraction: float) -> None:
        if bar is not None:
            bar.update(round(100 * fraction) - bar.n)

    planned = plan_joint(request) if isinstance(request, JointPlanInput) else plan_path(request, progress=progress)
    progress(1.0)
    if bar is not None:
        bar.close()
    from swivel.anatomy_cli import plan_columns, plan_trc

    names = planned.model.joint_names
    columns, values = plan_columns(planned.model, planned.samples, args.coordinates)
    if out_format == "csv":
        text = to_csv(columns, values, degrees=args.degrees, derivatives=args.derivatives)
    elif out_format == "mot":
        text = to_mot(columns, values, title=planned.model.name)
    elif out_format == "trc":
        text = plan_trc(planned.model, planned.samples, Path(args.output or "motion.trc").name)
    else:
        text = to_json(without_none(plan_answer(planned)))  # the endpoint's answer, its nulls left out
    write(args.output, text.encode())
    if image_format is not None:
        plot = trajectory_plot(names, planned.samples, planned.limits, image_format, planned.phi, planned.hand_speed)
        write(args.plot, plot)
    if args.output:
        print(
            f"{kind} trajectory: {planned.duration:.4f} s, {planned.samples.t.size} samples -> {args.output}",
            file=sys.stderr,
        )
    return 0
