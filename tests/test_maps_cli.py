"""``swivel map``: end to end in a subprocess on its own local cluster, on a given scheduler, and bad input."""

from __future__ import annotations

import subprocess
import sys

import pytest
import xarray as xr

from swivel import load_model
from swivel.cli import main
from swivel.maps import map_in_process, open_map, parse_grid

GRID = "0.1:0.5:3,-0.2:0.2:3,-0.1:0.3:2"


def test_map_end_to_end_on_a_local_cluster(tmp_path):
    out, plot = tmp_path / "map.zarr", tmp_path / "map.png"
    args = ["map", "human-arm-left", "--grid", GRID, "--orientations", "6", "--workers", "2", "-o", out, "--plot", plot]
    result = subprocess.run(
        [sys.executable, "-m", "swivel.cli", *map(str, args)], capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == f"human-arm-left: 18 cells x 6 orientations = 108 hand poses; grid {GRID}"
    assert lines[1].startswith("computed on 2 worker(s) at inproc://") and "cells/s" in lines[1]
    assert lines[-1] == f"map -> {out}; slice plot -> {plot}"
    expected = map_in_process(load_model("human-arm-left"), parse_grid(GRID), 6).dataset
    xr.testing.assert_identical(open_map(out), expected)
    assert plot.read_bytes().startswith(b"\x89PNG")


def test_map_on_a_running_scheduler(tmp_path, capsys, dask_cluster_client):
    address = dask_cluster_client.scheduler.address
    out = tmp_path / "map.zarr"
    assert (
        main(["map", "kuka-iiwa14", "--grid", GRID, "--orientations", "4", "--scheduler", address, "-o", str(out)]) == 0
    )
    assert f"computed on 2 worker(s) at {address}" in capsys.readouterr().out
    xr.testing.assert_identical(open_map(out), map_in_process(load_model("kuka-iiwa14"), parse_grid(GRID), 4).dataset)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--grid", "0:1:2,0:1:2"], "grid must be xmin:xmax:n,ymin:ymax:n,zmin:zmax:n, got '0:1:2,0:1:2'"),
        (["--grid", "0:1:0,0:1:2,0:1:2"], "grid axis x: n (points) must be a whole number >= 1, got '0'"),
        (["--grid", "0:1:200,0:1:100,0:1:100"], "grid cells: 2000000 exceeds the cap of 1000000"),
        (["--orientations", "0"], "orientations must be at least 1, got 0"),
        (
            ["--grid", "0:1:100,0:1:100,0:1:100", "--orientations", "101"],
            "hand poses (grid cells x orientations): 101000000 exceeds the cap of 100000000",
        ),
        (["--orientations", "5000"], "orientations: 5000 exceeds the cap of 4096"),
        (["--scheduler", "localhost:8786"], "scheduler must be tcp://HOST:PORT, got 'localhost:8786'"),
        (["--workers", "0"], "workers must be 1 to 64, got 0"),
        (["--plot", "map.gif"], "--plot must end in .png or .svg, got 'map.gif'"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, message):
    assert main(["map", "human-arm-left", "-o", str(tmp_path / "m.zarr"), *args]) == 2
    captured = capsys.readouterr()
    assert captured.err == f"swivel: error: {message}\n" and captured.out == ""
    assert not (tmp_path / "m.zarr").exists()


def test_bad_model_and_output(tmp_path, capsys):
    cases = [
        (["map", "no-such-arm", "-o", str(tmp_path / "m.zarr")], "unknown model 'no-such-arm'; built-in models are"),
        (["map", "human-arm-left", "-o", str(tmp_path / "missing" / "m.zarr")], "its folder does not exist"),
        (["map", "human-arm-left", "-o", str(tmp_path)], "exists and is not a Zarr store; not overwriting it"),
    ]
    for argv, message in cases:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.startswith("swivel: error: ") and message in err and err.count("\n") == 1


def test_an_unreachable_scheduler(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr("swivel.maps.compute.CONNECT_TIMEOUT", 1.0)
    argv = ["map", "human-arm-left", "--grid", GRID, "--scheduler", "tcp://127.0.0.1:9", "-o", str(tmp_path / "m")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert (
        err.startswith("swivel: error: cannot reach the Dask scheduler at tcp://127.0.0.1:9") and err.count("\n") == 1
    )


def test_the_parser_sizes_are_the_maps_own():
    # maps_cli writes them out so that building the parser does not load the map stack; they must agree.
    from swivel import maps_cli
    from swivel.maps.grid import DEFAULT_POINTS, MAX_CELLS
    from swivel.maps.orientations import DEFAULT_ORIENTATIONS, MAX_ORIENTATIONS

    assert (maps_cli.DEFAULT_POINTS, maps_cli.MAX_CELLS) == (DEFAULT_POINTS, MAX_CELLS)
    assert (maps_cli.DEFAULT_ORIENTATIONS, maps_cli.MAX_ORIENTATIONS) == (DEFAULT_ORIENTATIONS, MAX_ORIENTATIONS)
