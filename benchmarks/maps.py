"""Workspace-map benchmarks: cells/s in this process (no Dask, the baseline) and on LocalClusters of 1 and 2
worker processes (and 2 threads), and the speed-up of 2 workers over 1, all in the same run; each cluster's
answer must equal the in-process one. The machine's own parallel speed-up at that moment (two plain processes,
no Dask, each mapping half the cells) is the yardstick for the Dask one: on a shared machine it can be far
below 2."""

from __future__ import annotations

import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from swivel import load_model
from swivel.maps import compute_map, dask_client, default_grid, map_cells, map_in_process, super_fibonacci

Row = tuple[str, str, str, str]

#: kuka-iiwa14 over its reach: 11^3 = 1,331 cells x 32 orientations = 42,592 hand poses.
MODEL_ID = "kuka-iiwa14"
POINTS = 11
ORIENTATIONS = 32


def _equal(a, b) -> bool:  # type: ignore[no-untyped-def]
    return all(np.array_equal(a[name].values, b[name].values, equal_nan=True) for name in a.data_vars)


def _half(part: int) -> float:
    """Map half the benchmark's cells in this (pool) process; its compute time [s]."""
    model = load_model(MODEL_ID)
    positions, quaternions = default_grid(model, POINTS).positions(), super_fibonacci(ORIENTATIONS)
    map_cells(model, positions[:1], quaternions)  # warm-up: kernels loaded
    half = positions.shape[0] // 2
    start = time.perf_counter()
    map_cells(model, positions[:half] if part == 0 else positions[half:], quaternions)
    return time.perf_counter() - start


def _plain_processes_speedup(seconds_alone: float) -> float:
    """In-process time over the slower of two spawned processes mapping one half each, at the same time."""
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        return seconds_alone / max(pool.map(_half, (0, 1)))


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
    plain = _plain_processes_speedup(reference.seconds)
    rates = {}
    for workers, processes in ((1, False), (2, False), (1, True), (2, True)):
        start = time.perf_counter()
        with dask_client(workers=workers, processes=processes) as client:
            started = time.perf_counter() - start
            compute_map(model, default_grid(model, 3), ORIENTATIONS, client=client)  # warm-up: every worker
            run = compute_map(model, grid, ORIENTATIONS, client=client)
        rates[workers, processes] = grid.cells / run.seconds
        same = "equal to in-process" if _equal(run.dataset, reference.dataset) else "DIFFERS from in-process"
        kind = "process(es)" if processes else "thread(s) in this process"
        rows.append(
            (
                f"  LocalCluster, {workers} worker {kind}, {run.chunks} chunks",
                f"{run.seconds:.2f} s",
                f"{rates[workers, processes]:.0f} cells/s",
                f"{same}; cluster start-up {started:.1f} s",
            )
        )
    for processes, kind in ((False, "threads (the default)"), (True, "processes")):
        rows.append(
            (
                f"  speed-up, 2 workers over 1, {kind}",
                "",
                f"{rates[2, processes] / rates[1, processes]:.2f}x",
                f"1 worker / in process {rates[1, processes] * reference.seconds / grid.cells:.2f}x",
            )
        )
    rows.append(
        (
            "  yardstick: 2 plain processes, half the cells each, no Dask",
            "",
            f"{plain:.2f}x",
            f"over in process; load average {load:.1f} on {os.cpu_count()} cores at the start",
        )
    )
    return rows


if __name__ == "__main__":
    for row in map_rows():
        print("  ".join(row))
