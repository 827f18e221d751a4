"""``swivel axis`` and ``swivel centre``: a functional joint axis or centre from a C3D / TRC / Vicon CSV file
(same pipeline and JSON answer as POST /v1/motion/axis/file and /v1/motion/centre/file)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from swivel.cli_io import CLIError, table, write


def add_parsers(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the two commands to the ``swivel`` parser."""
    for name, methods, help_text in (
        ("axis", ("sara", "iha", "fha"), "functional joint axis from a marker file (SARA, IHA, FHA)"),
        ("centre", ("score", "sara"), "functional joint centre from a marker file (SCoRE, SARA)"),
    ):
        p = sub.add_parser(name, help=help_text)
        p.add_argument("trial", help="a .c3d, .trc or Vicon Trajectories .csv file")
        p.add_argument("--proximal", required=True, help="comma-separated marker names of the proximal cluster")
        p.add_argument("--distal", required=True, help="comma-separated marker names of the distal cluster")
        p.add_argument("--method", default=methods[0], choices=methods, help=f"default {methods[0]}")
        p.add_argument("--no-filter", action="store_true", help="no low-pass (default order 4, 7 Hz, trim 20)")
        p.add_argument("--cutoff", type=float, default=7.0, help="low-pass design cut-off [Hz]")
        p.add_argument("--order", type=int, default=4)
        p.add_argument("--trim", type=int, default=20, help="frames dropped at each end after filtering")
        p.add_argument("--gaps", choices=("longest", "mask"), default="longest", help="frames with missing markers")
        p.add_argument("--json", action="store_true", help="the HTTP API's JSON answer")
        p.add_argument("--quiet", action="store_true", help="no progress bar")
        if name == "axis":
            p.add_argument("--min-speed", type=float, default=0.1745, help="IHA: |omega| threshold [rad/s]")
            p.add_argument("--min-angle", type=float, default=0.0873, help="FHA: rotation between poses [rad]")
            p.add_argument("--half-width", type=float, help="crossings with the planes y = +-h [file units]")
            p.add_argument("--plot", help="write the axis bundle, mean axis and frames to this .png or .svg")
            p.add_argument("--degrees", action="store_true", help="print chi_eff in degrees (JSON stays radians)")
        p.set_defaults(func=cmd_axis if name == "axis" else cmd_centre)


class _Stages:
    """A progress bar over the pipeline's stages (long files), on a terminal only."""

    def __init__(self, quiet: bool, total: int) -> None:
        self.bar = None
        if sys.stderr.isatty() and not quiet:
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="stage", file=sys.stderr, leave=False)

    def step(self, label: str) -> None:
        if self.bar is not None:
            self.bar.set_description(label)
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _prepare(args: argparse.Namespace, stages: _Stages):  # type: ignore[no-untyped-def]
    from swivel.motion import LowPass, Options, prepare, read_markers
    from swivel.motion_answers import answer_units, marker_names

    stages.step(f"reading {Path(args.trial).name}")
    markers = read_markers(args.trial)
    proximal = markers.select(marker_names(args.proximal, "--proximal"), "--proximal")
    distal = markers.select(marker_names(args.distal, "--distal"), "--distal")
    options = Options(
        lowpass=None if args.no_filter else LowPass(args.cutoff, args.order, args.trim),
        gaps=args.gaps,
        min_speed=getattr(args, "min_speed", 0.1745),
        min_angle=getattr(args, "min_angle", 0.0873),
    )
    stages.step("filtering, cluster poses")
    units = answer_units(markers)
    return markers, prepare(proximal, distal, markers.rate, options), options, units


def _vector(values: list[float]) -> str:
    return "(" + ", ".join(f"{v:.4f}" for v in values) + ")"


def cmd_axis(args: argparse.Namespace) -> int:
    from swivel.motion import functional_axis
    from swivel.motion.plot import axis_plot
    from swivel.motion_answers import axis_answer, without_none

    image_format = Path(args.plot).suffix.lstrip(".").lower() if args.plot else None
    if image_format is not None and image_format not in ("png", "svg"):
        raise CLIError(f"--plot must end in .png or .svg, got {Path(args.plot).name!r}")
    stages = _Stages(args.quiet, 4 if args.plot else 3)
    markers, prepared, options, units = _prepare(args, stages)
    stages.step(args.method)
    analysis = functional_axis(prepared, args.method, options)
    answer = axis_answer(analysis, units, args.half_width, markers.first_frame)
    if args.plot:
        stages.step("plot")
        write(args.plot, axis_plot(analysis, units, image_format or "png"))
    stages.close()
    if args.json:
        print(json.dumps(without_none(answer), separators=(",", ":")))
        return 0
    spread = answer["dispersion"]
    chi, chi_unit = (math.degrees(spread["chi_eff"]), "deg") if args.degrees else (spread["chi_eff"], "rad")
    used = answer["frames_used"]
    print(
        f"{args.method} axis, {Path(args.trial).name}: frames {used['first']}-{used['last']} ({used['count']}) at "
        f"{markers.rate:g} Hz"
        + (f", filter -3 dB at {answer['effective_cutoff']:.2f} Hz" if answer["effective_cutoff"] else ", no filter")
    )
    print(
        f"in the proximal cluster frame [{units}]: point {_vector(answer['axis']['point'])}, direction "
        f"{_vector(answer['axis']['direction'])}"
    )
    rows = [
        ["d_eff", f"{spread['d_eff']:.4g}", units],
        ["chi_eff", f"{chi:.4g}", chi_unit],
        ["axes", str(spread["count"]), ""],
    ]
    if answer["singular_values"] is not None and answer["residual_rms"] is not None:
        s = answer["singular_values"]
        rows += [
            ["sigma6/sigma5", f"{s[5] / s[4]:.3g}", ""],
            ["joint residual RMS", f"{answer['residual_rms']:.4g}", units],
        ]
    rows += [[f"{k} cluster fit RMS", f"{v:.4g}", units] for k, v in answer["cluster_rms"].items()]
    if answer["crossings"] is not None:
        rows += [
            ["A (y = +h)", _vector(answer["crossings"]["positive"]), units],
            ["B (y = -h)", _vector(answer["crossings"]["negative"]), units],
        ]
    print(table(["quantity", "value", "unit"], rows))
    if args.plot:
        print(f"plot -> {args.plot}", file=sys.stderr)
    return 0


def cmd_centre(args: argparse.Namespace) -> int:
    from swivel.motion_answers import centre_answer, without_none

    stages = _Stages(args.quiet, 3)
    markers, prepared, _, units = _prepare(args, stages)
    stages.step(args.method)
    answer = centre_answer(prepared, args.method, units, markers.first_frame)
    stages.close()
    if args.json:
        print(json.dumps(without_none(answer)))
        return 0
    used = answer["frames_used"]
    what = "centre" if answer["kind"] == "centre" else "axis point (the trial is hinge-like: no unique centre)"
    print(f"{args.method} {what}, {Path(args.trial).name}: frames {used['first']}-{used['last']} ({used['count']})")
    s = answer["singular_values"]
    print(
        table(
            ["quantity", "value", "unit"],
            [
                ["in the proximal frame", _vector(answer["centre_proximal"]), units],
                ["in the distal frame", _vector(answer["centre_distal"]), units],
                ["residual RMS", f"{answer['residual_rms']:.4g}", units],
                ["sigma6/sigma5", f"{s[5] / s[4]:.3g}", ""],
            ],
        )
    )
    return 0
