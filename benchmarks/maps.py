"""Workspace-map benchmarks: cells/s in this process (no Dask, the baseline) and on LocalClusters of 1 and 2
worker processes, and the speed-up of 2 workers over 1, all in the same run; each cluster's answer must equal
the in-process one."""

from __future__ import annotations

import os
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
    load = os.getloadavg()[0]
    rates = {}
    for workers, processes in ((1, True), (2, True), (2, False)):
        start = time.perf_counter()
        with dask_client(workers=workers, processes=processes) as client:
            started = time.perf_counter() - start
            compute_map(model, default_grid(model, 3), ORIENTATIONS, client=client)  # warm-up: every worker
            run = compute_map(model, grid, ORIENTATIONS, client=client)
        rates[workers, processes] = grid.cells / run.seconds
        same = "equal to in-process" if _equal(run.dataset, reference.dataset) else "DIFFERS from in-process"
        kind = "process(es)" if processes else "threads in one process"
        rows.append(
            (
                f"  LocalCluster, {workers} worker {kind}, {run.chunks} chunks",
                f"{run.seconds:.2f} s",
                f"{rates[workers, processes]:.0f} cells/s",
                f"{same}; cluster start-up {started:.1f} s",
            )
        )
    rows.append(
        (
            "  speed-up, 2 worker processes over 1",
            "",
            f"{rates[2, True] / rates[1, True]:.2f}x",
            f"1 worker / in process {rates[1, True] * reference.seconds / grid.cells:.2f}x; "
            f"load average {load:.1f} on {os.cpu_count()} cores at the start",
        )
    )
    return rows


if __name__ == "__main__":
    for row in map_rows():
        print("  ".join(row))
