"""swivel.maps.compute: a map on a Dask cluster equals the single-process map; cluster options and errors."""

from __future__ import annotations

import os

import numpy as np
import pytest
import xarray as xr
from distributed import get_task_stream

from swivel import load_model
from swivel.errors import ClusterError, InvalidInputError, NotSRSError
from swivel.maps import compute_map, dask_client, map_in_process, parse_grid
from swivel.models.franka import FRANKA_PANDA_SPEC


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_two_workers_give_the_single_process_map(dask_cluster_client, model_id):
    model = load_model(model_id)
    grid = parse_grid("-0.5:0.6:5,-0.4:0.5:4,-0.2:0.7:3")
    seen = []
    with get_task_stream(dask_cluster_client) as stream:
        run = compute_map(model, grid, 8, client=dask_cluster_client, progress=lambda done, total: seen.append(done))
    reference = map_in_process(model, grid, 8)
    xr.testing.assert_identical(run.dataset, reference.dataset)  # values, coordinates and attributes, exactly
    assert run.workers == 2 and run.chunks >= 8 and run.scheduler.startswith("tcp://")
    assert seen == sorted(seen) and seen[-1] == grid.cells and len(seen) == run.chunks
    chunk_workers = {task["worker"] for task in stream.data if "map_cells" in task["key"]}
    assert len(chunk_workers) == 2  # both workers computed chunks
    assert 0 < float(run.dataset["reachable_fraction"].max()) <= 1


def test_given_quaternions_are_used_and_recorded(dask_cluster_client):
    model = load_model("kuka-iiwa14")
    quaternions = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])
    run = compute_map(model, parse_grid("0.3:0.5:3,0:0:1,0.5:0.7:2"), quaternions, client=dask_cluster_client)
    np.testing.assert_array_equal(run.dataset["quaternion"].values, quaternions)
    assert run.dataset.attrs["orientations_wxyz"] == quaternions.tolist()
    xr.testing.assert_identical(
        run.dataset, map_in_process(model, parse_grid(run.dataset.attrs["grid"]), quaternions).dataset
    )


def test_a_local_cluster_of_worker_processes():
    """``processes=True`` (``swivel map --processes``): workers in processes of their own, same answer."""
    model, grid = load_model("human-arm-left"), parse_grid("0.1:0.4:2,0.1:0.3:2,-0.3:0:2")
    with dask_client(workers=1, processes=True) as client:
        assert os.getpid() not in client.run(os.getpid).values()
        run = compute_map(model, grid, 4, client=client)
    xr.testing.assert_identical(run.dataset, map_in_process(model, grid, 4).dataset)


def test_cluster_options_are_checked():
    grid, model = parse_grid("0:0.1:2,0:0.1:2,0:0.1:2"), load_model("human-arm-left")
    with pytest.raises(InvalidInputError, match="scheduler must be tcp://HOST:PORT"):
        compute_map(model, grid, 4, scheduler="localhost:8786")
    with pytest.raises(InvalidInputError, match="not both"):
        compute_map(model, grid, 4, scheduler="tcp://localhost:8786", workers=2)
    with pytest.raises(InvalidInputError, match="workers must be 1 to 64"):
        compute_map(model, grid, 4, workers=0)
    with pytest.raises(NotSRSError):
        compute_map(load_model(FRANKA_PANDA_SPEC), grid, 4, workers=1)


def test_an_unreachable_scheduler_is_a_cluster_error(monkeypatch):
    monkeypatch.setattr("swivel.maps.compute.CONNECT_TIMEOUT", 1.0)
    with pytest.raises(ClusterError, match=r"cannot reach the Dask scheduler at tcp://127.0.0.1:9"):
        compute_map(load_model("human-arm-left"), parse_grid("0:0.1:2,0:0:1,0:0:1"), 4, scheduler="tcp://127.0.0.1:9")
