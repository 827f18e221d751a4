"""Computing a workspace map in chunks on a Dask ``distributed`` cluster, or in this process.

The grid's cells are cut into chunks of whole cells (about ``CHUNK_POSES`` hand poses each, a few seconds of
work); each chunk is one task, :func:`swivel.maps.cells.map_cells`, so the workers need ``swivel`` importable
(installed, or on their ``PYTHONPATH``). The model and the orientations are scattered to every worker once.
Results are gathered to the client, which builds the Dataset: the Zarr file is written where the client runs,
so a remote cluster needs no shared file system. A cell's values depend on that cell alone, so any chunking
and any number of workers give the same numbers as :func:`map_in_process`.
"""

from __future__ import annotations

import logging
import math
import os
import re
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from swivel.errors import ClusterError, InvalidInputError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.maps.cells import VARIABLES, map_cells
from swivel.maps.dataset import map_dataset
from swivel.maps.grid import Grid, check_size
from swivel.maps.orientations import super_fibonacci
from swivel.solvers.closed_form import require_srs

if TYPE_CHECKING:
    import xarray as xr
    from distributed import Client

#: Hand poses per task: a few seconds of work here, and enough tasks to balance the workers and show progress.
CHUNK_POSES = 16_384
#: Fewest chunks per worker when the grid allows (the last chunks finish while the others still run).
CHUNKS_PER_WORKER = 4
#: Most workers of a local cluster.
MAX_LOCAL_WORKERS = 64
#: How long to wait for a scheduler given by address [s].
CONNECT_TIMEOUT = 10.0

_ADDRESS = re.compile(r"^tcp://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(\d{1,5})$")

#: ``progress(cells_done, cells_total)`` after each chunk.
Progress = Callable[[int, int], None]


@dataclass(frozen=True)
class MapRun:
    """A computed map and how it was computed.

    Attributes:
        dataset: The map (see :mod:`swivel.maps.dataset`).
        workers: Workers of the cluster (1 for :func:`map_in_process`).
        scheduler: The scheduler's address, or ``"in-process"``.
        seconds: Wall time of the computation [s], cluster start-up excluded.
        chunks: Tasks the grid was cut into.
    """

    dataset: xr.Dataset
    workers: int
    scheduler: str
    seconds: float
    chunks: int


def orientation_set(orientations: int | FloatArray) -> FloatArray:
    """Unit quaternions (N, 4): the super-Fibonacci set of that size, or given quaternions, normalised."""
    if isinstance(orientations, int | np.integer):
        return super_fibonacci(int(orientations))
    quaternions = np.asarray(orientations, dtype=float)
    if quaternions.ndim != 2 or quaternions.shape[1] != 4 or quaternions.shape[0] < 1:
        raise InvalidInputError(f"orientations must be a count or quaternions (N, 4), got shape {quaternions.shape}")
    norms = np.linalg.norm(quaternions, axis=1, keepdims=True)
    if not np.all(np.isfinite(quaternions)) or np.any(np.abs(norms - 1.0) > 1e-3):
        raise InvalidInputError("orientation quaternions must be finite unit quaternions [w, x, y, z]")
    return np.asarray(quaternions / norms)


def chunk_slices(cells: int, orientations: int, workers: int = 1, chunk_poses: int = CHUNK_POSES) -> list[slice]:
    """Consecutive runs of whole cells: at most about ``chunk_poses`` poses each (at least one cell), and at least
    ``CHUNKS_PER_WORKER`` chunks per worker when there are cells enough (balance: cells differ in cost)."""
    per_chunk = max(1, min(chunk_poses // orientations, math.ceil(cells / (CHUNKS_PER_WORKER * workers))))
    return [slice(start, min(start + per_chunk, cells)) for start in range(0, cells, per_chunk)]


def check_scheduler_address(address: str) -> str:
    """``address`` if it is ``tcp://HOST:PORT`` with a port in 1..65535, else InvalidInputError."""
    match = _ADDRESS.match(address)
    if match is None or not 1 <= int(match.group(2)) <= 65535:
        raise InvalidInputError(f"scheduler must be tcp://HOST:PORT, got {address!r}")
    return address


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None, processes: bool = False) -> Iterator[Client]:
    """A Client of the scheduler at ``scheduler``, else of a new LocalCluster of ``workers`` workers (default:
    one per CPU core of this process) of one thread each, in this process, or each in its own process with
    ``processes``; closed on exit."""
    from distributed import Client, LocalCluster

    if scheduler is not None and workers is not None:
        raise InvalidInputError("give either a scheduler address or a number of local workers, not both")
    if scheduler is not None:
        address = check_scheduler_address(scheduler)
        try:
            client = Client(address, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError) as exc:
            raise ClusterError(f"cannot reach the Dask scheduler at {address}: {exc}") from exc
        with client:
            yield client
        return
    count = len(os.sched_getaffinity(0)) if workers is None else workers
    if not 1 <= count <= MAX_LOCAL_WORKERS:
        raise InvalidInputError(f"workers must be 1 to {MAX_LOCAL_WORKERS}, got {count}")
    # Threads by default: the compiled kernels release the GIL, the cluster starts at once (worker processes each
    # import swivel, numba and scipy: 10-30 s on this shared machine) and scripts need no __main__ guard; the
    # README's bench rows compare both. The scheduler's HTTP server on a free port: a fixed one would clash
    # between concurrent runs on one machine.
    cluster = LocalCluster(
        n_workers=count,
        threads_per_worker=1,
        processes=processes,
        dashboard_address=":0",
        silence_logs=logging.ERROR,
    )
    with cluster, Client(cluster) as client:
        yield client


def _gather(client: Client, model: ArmModel, grid: Grid, quaternions: FloatArray, progress: Progress | None) -> Any:
    from distributed import as_completed

    positions = grid.positions()
    threads = max(1, sum(client.nthreads().values()))  # a remote cluster may still be gaining workers
    slices = chunk_slices(grid.cells, quaternions.shape[0], threads)
    model_future, quaternion_future = client.scatter([model, quaternions], broadcast=True, hash=False)
    futures = [client.submit(map_cells, model_future, positions[s], quaternion_future, pure=False) for s in slices]
    where = {future.key: s for future, s in zip(futures, slices, strict=True)}
    values = {name: np.empty(grid.cells, dtype=spec[0]) for name, spec in VARIABLES.items()}
    done = 0
    for future in as_completed(futures):
        block, part = where[future.key], future.result()
        for name in VARIABLES:
            values[name][block] = part[name]
        done += block.stop - block.start
        if progress is not None:
            progress(done, grid.cells)
    return values, len(slices)


def compute_map(
    model: ArmModel,
    grid: Grid,
    orientations: int | FloatArray = 32,
    *,
    client: Client | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    processes: bool = False,
    progress: Progress | None = None,
) -> MapRun:
    """A workspace map of ``model`` over ``grid`` computed on a Dask cluster.

    Args:
        model: An SRS arm model.
        grid: Hand positions [m, world frame].
        orientations: A count (the super-Fibonacci set) or quaternions (N, 4) [w, x, y, z].
        client: An existing Dask Client to use (left open); else ``scheduler`` (``tcp://HOST:PORT``) or a new
            LocalCluster of ``workers`` workers (default one per core): threads in this process, or processes
            with ``processes`` (then a script must start it under ``if __name__ == "__main__":``).
        progress: Called as ``progress(cells_done, cells_total)`` after each chunk.

    Returns:
        The :class:`MapRun`; raises ClusterError when no cluster can be reached.
    """
    require_srs(model)
    quaternions = orientation_set(orientations)
    check_size(grid, quaternions.shape[0])
    if client is not None:
        return _run(client, model, grid, quaternions, progress)
    with dask_client(scheduler, workers, processes) as own:
        return _run(own, model, grid, quaternions, progress)


def _run(client: Client, model: ArmModel, grid: Grid, quaternions: FloatArray, progress: Progress | None) -> MapRun:
    start = time.perf_counter()
    values, chunks = _gather(client, model, grid, quaternions, progress)
    seconds = time.perf_counter() - start
    workers = len(client.nthreads())
    dataset = map_dataset(model, grid, quaternions, values)
    return MapRun(dataset, workers, str(client.scheduler_info(n_workers=0)["address"]), seconds, chunks)


def map_in_process(model: ArmModel, grid: Grid, orientations: int | FloatArray = 32) -> MapRun:
    """The same map computed in this process, without Dask (the reference the cluster's result must equal)."""
    require_srs(model)
    quaternions = orientation_set(orientations)
    check_size(grid, quaternions.shape[0])
    start = time.perf_counter()
    values = map_cells(model, grid.positions(), quaternions)
    seconds = time.perf_counter() - start
    return MapRun(map_dataset(model, grid, quaternions, values), 1, "in-process", seconds, 1)
