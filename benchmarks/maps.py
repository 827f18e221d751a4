"""Workspace-map benchmarks: cells/s in this process (no Dask, the baseline) and on LocalClusters of 1 and 2
worker processes, and the speed-up of 2 workers over 1, all in the same run; each cluster's answer must equal
the in-process one."""

from __future__ import annotations

import time

import numpy as np

from swivel import load_model
from swivel.maps import compute_map, dask_client, default_grid, map_in_process

Row = tuple[str, str, str, str]

#: kuka-iiwa14 over its reach: 11^3 = 1,331 cells x 32 orientations = 42,592 hand poses.
MODEL_ID = "kuka-iiwa14"
POINTS = 11
ORIENTATIONS = 32


def _equal(a, b) -> bool:  # type: ignore[no-untyped-def]
    return all(np.array_equal(a[name].values, b[name].values, equal_nan=True) for name in a.data_vars)


def map_rows() -> list[Row]:
    model = load_model(MODEL_ID)
    grid = default_grid(model, POINTS)
    label = f"{MODEL_ID}, {grid.cells:,} cells x {ORIENTATIONS} orientations"
    map_in_process(model, default_grid(model, 1), ORIENTATIONS)  # warm-up: kernels loaded
    reference = map_in_process(model, grid, ORIENTATIONS)
    rows: list[Row] = [
        (
            f"map in process, no Dask ({label})",
            f"{reference.seconds:.2f} s",
            f"{grid.cells / reference.seconds:.0f} cells/s",
            "baseline",
        )
    ]
    rates = {}
    for workers in (1, 2):
        start = time.perf_counter()
        with dask_client(workers=workers) as client:
            started = time.perf_counter() - start
            compute_map(model, default_grid(model, 3), ORIENTATIONS, client=client)  # warm-up: every worker
            run = compute_map(model, grid, ORIENTATIONS, client=client)
        rates[workers] = grid.cells / run.seconds
        same = "equal to in-process" if _equal(run.dataset, reference.dataset) else "DIFFERS from in-process"
        rows.append(
            (
                f"  LocalCluster, {workers} worker process(es), {run.chunks} chunks",
                f"{run.seconds:.2f} s",
                f"{rates[workers]:.0f} cells/s",
                f"{same}; start-up {started:.1f} s",
            )
        )
    rows.append(
        (
            "  speed-up, 2 workers over 1",
            "",
            f"{rates[2] / rates[1]:.2f}x",
            f"1 worker / in process: {rates[1] * reference.seconds / grid.cells:.2f}x",
        )
    )
    return rows


if __name__ == "__main__":
    for row in map_rows():
        print("  ".join(row))
