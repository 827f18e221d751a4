"""``swivel map``: a workspace map from the command line (the core is :mod:`swivel.maps`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from swivel.cli_io import CLIError, model_from_spec, plot_format, write

#: The map's sizes as swivel.maps.grid and swivel.maps.orientations define them, written out here so that building
#: the parser does not load the map stack (numba, Dask); tests/test_maps_cli.py checks that they agree.
DEFAULT_POINTS, MAX_CELLS = 21, 1_000_000
DEFAULT_ORIENTATIONS, MAX_ORIENTATIONS = 32, 4096


def add_map_parser(sub: Any) -> None:
    """The ``map`` subcommand on the ``swivel`` parser's subparsers."""
    p = sub.add_parser(
        "map",
        help="workspace map on Dask: per grid cell, the fraction of hand orientations reachable in the limits",
    )
    p.add_argument("model", help="built-in id, a JSON model file, or inline JSON (an SRS arm)")
    p.add_argument(
        "--grid",
        help=f"xmin:xmax:n,ymin:ymax:n,zmin:zmax:n [m, world frame], at most {MAX_CELLS:,} cells (default: a "
        f"{DEFAULT_POINTS}^3 cube over the hand's reach, centred on the shoulder); write --grid=-1:... when it "
        "starts with a minus",
    )
    p.add_argument(
        "--orientations",
        type=int,
        default=DEFAULT_ORIENTATIONS,
        help=f"hand orientations per cell, a super-Fibonacci set (default {DEFAULT_ORIENTATIONS}, "
        f"at most {MAX_ORIENTATIONS})",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, help="local cluster workers (default: one per core)")
    where.add_argument("--scheduler", help="a running Dask scheduler, tcp://HOST:PORT")
    p.add_argument(
        "--processes",
        action="store_true",
        help="local workers in their own processes (default: threads in this process; the kernels release the GIL)",
    )
    p.add_argument("-o", "--output", required=True, help="the Zarr store to write (e.g. map.zarr)")
    p.add_argument("--plot", help="also write slice plots through the shoulder to this .png or .svg")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_map)


def _check_outputs(args: argparse.Namespace) -> str | None:
    """Fail before the computation, not after it: the output folder and the plot's format."""
    from swivel.maps.dataset import check_target

    check_target(args.output)
    for target in (args.output, args.plot):
        if target is not None and not Path(target).resolve().parent.is_dir():
            raise CLIError(f"cannot write {target}: its folder does not exist")
    if args.plot is None:
        return None
    return plot_format(args.plot, default="")


def _summary(run: Any, seconds: float) -> list[str]:
    import numpy as np

    dataset = run.dataset
    cells, count = int(np.prod(dataset["reachable_fraction"].shape)), dataset.attrs["orientation_count"]
    fraction = dataset["reachable_fraction"]
    best = np.unravel_index(int(np.argmax(fraction.values)), fraction.shape)
    where = ", ".join(f"{float(dataset[a][i]):.3f}" for a, i in zip(("x", "y", "z"), best, strict=True))
    name = dataset.attrs["model_id"] or dataset.attrs["model_name"]
    return [
        f"{name}: {cells:,} cells x {count} orientations = {cells * count:,} hand poses; grid {dataset.attrs['grid']}",
        f"computed on {run.workers} worker(s) at {run.scheduler} in {run.seconds:.1f} s "
        f"({cells / run.seconds:,.0f} cells/s; {seconds:.1f} s with the cluster's start-up)",
        f"reachable inside the limits: {int((fraction.values > 0).sum()):,} of {cells:,} cells; largest fraction "
        f"{float(fraction.max()):.3f} at ({where}) m; mean phi measure up to "
        f"{float(dataset['phi_measure_mean'].max()):.3f} rad",
    ]


def cmd_map(args: argparse.Namespace) -> int:
    import time

    from swivel.maps import compute_map, default_grid, parse_grid, slice_plot, write_map
    from swivel.solvers.closed_form import require_srs

    image_format = _check_outputs(args)
    model = model_from_spec(args.model)
    require_srs(model)
    grid = default_grid(model) if args.grid is None else parse_grid(args.grid)
    bar = None
    if sys.stderr.isatty() and not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=grid.cells, desc="map", unit="cell", file=sys.stderr, leave=False)

    def progress(done: int, total: int) -> None:
        if bar is not None:
            bar.update(done - bar.n)

    start = time.perf_counter()
    try:
        run = compute_map(
            model,
            grid,
            args.orientations,
            scheduler=args.scheduler,
            workers=args.workers,
            processes=args.processes,
            progress=progress,
        )
    except KeyboardInterrupt as exc:
        raise CLIError("interrupted; nothing written") from exc
    finally:
        if bar is not None:
            bar.close()
    seconds = time.perf_counter() - start
    write_map(run.dataset, args.output)
    lines = [*_summary(run, seconds), f"map -> {args.output}"]
    if image_format is not None:
        write(args.plot, slice_plot(run.dataset, image_format))
        lines[-1] += f"; slice plot -> {args.plot}"
    print("\n".join(lines))
    return 0
