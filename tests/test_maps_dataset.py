"""swivel.maps.dataset and swivel.maps.plot: the Zarr file round-trips with its metadata; the slice plots."""

from __future__ import annotations

import io

import numpy as np
import pytest
import xarray as xr
import zarr
from PIL import Image

import swivel
from swivel import load_model
from swivel.errors import InvalidInputError
from swivel.maps import VARIABLES, map_in_process, open_map, parse_grid, slice_plot, write_map


@pytest.fixture(scope="module")
def small_map():  # type: ignore[no-untyped-def]
    return map_in_process(load_model("kuka-iiwa14"), parse_grid("-0.6:0.6:5,-0.6:0.6:5,0.1:0.6:3"), 6).dataset


def test_zarr_round_trip(tmp_path, small_map):
    path = write_map(small_map, tmp_path / "map.zarr")
    back = open_map(path)
    xr.testing.assert_identical(back, small_map)
    for name in VARIABLES:
        assert back[name].dtype == small_map[name].dtype
    # a plain Zarr v3 store that other tools read without Swivel
    group = zarr.open_group(str(path), mode="r")
    assert group.metadata.zarr_format == 3
    np.testing.assert_array_equal(group["reachable_fraction"][:], small_map["reachable_fraction"].values)
    np.testing.assert_array_equal(group["x"][:], small_map["x"].values)


def test_metadata(small_map):
    attrs = small_map.attrs
    assert attrs["model_id"] == "kuka-iiwa14" and attrs["orientation_count"] == 6
    assert len(attrs["orientations_wxyz"]) == 6 and attrs["orientation_set"].startswith("super-Fibonacci")
    assert attrs["software"]["swivel"] == swivel.__version__ and attrs["software"]["zarr"] == zarr.__version__
    assert attrs["units"]["x"] == "m" and attrs["units"]["phi_measure_mean"] == "rad"
    assert attrs["joint_limits_rad"][0] == pytest.approx([-np.radians(170), np.radians(170)])
    assert attrs["shoulder_m"] == pytest.approx([0.0, 0.0, 0.36])
    assert all(small_map[axis].attrs["units"] == "m" for axis in ("x", "y", "z"))
    assert small_map["phi_measure_max"].attrs["units"] == "rad" and small_map["margin_max"].attrs["long_name"]


def test_an_unlimited_joint_is_recorded_as_null(tmp_path):
    model = load_model({"id": "kuka-iiwa14", "limits": [[-3, 3]] * 6 + [[-np.inf, np.inf]]})
    dataset = map_in_process(model, parse_grid("0.4:0.5:2,0:0:1,0.5:0.5:1"), 2).dataset
    assert dataset.attrs["joint_limits_rad"][6] == [None, None]
    xr.testing.assert_identical(open_map(write_map(dataset, tmp_path / "m.zarr")), dataset)


def test_write_replaces_a_map_but_nothing_else(tmp_path, small_map):
    write_map(small_map, tmp_path / "map.zarr")
    smaller = small_map.isel(z=slice(0, 1))
    xr.testing.assert_identical(open_map(write_map(smaller, tmp_path / "map.zarr")), smaller)
    folder = tmp_path / "results"
    folder.mkdir()
    (folder / "notes.txt").write_text("keep me")
    with pytest.raises(InvalidInputError, match="is not a Zarr store; not overwriting it"):
        write_map(small_map, folder)
    assert (folder / "notes.txt").read_text() == "keep me"
    with pytest.raises(InvalidInputError, match="is not a Zarr store"):
        open_map(folder)


def test_slice_plot_planes_through_the_shoulder(small_map):
    svg = slice_plot(small_map, "svg").decode()  # text kept as text: the labels can be read back
    assert svg.count("<svg") == 1 and "plane z = 0.350 m" in svg  # the grid plane nearest the shoulder (z 0.36)
    assert "plane y = 0.000 m" in svg and "plane x = 0.000 m" in svg
    assert all(label in svg for label in ("x [m]", "y [m]", "z [m]", "reachable fraction", "kuka-iiwa14"))


def test_slice_plot_of_a_plane_and_of_a_line():
    model = load_model("human-arm-left")
    plane = map_in_process(model, parse_grid("-0.5:0.5:4,-0.5:0.5:4,0:0:1"), 2).dataset
    image = Image.open(io.BytesIO(slice_plot(plane)))
    assert image.format == "PNG" and image.size[0] < 1.6 * image.size[1]  # one panel: the only plane there is
    line = map_in_process(model, parse_grid("-0.5:0.5:4,0:0:1,0:0:1"), 2).dataset
    with pytest.raises(InvalidInputError, match="at least two grid points along two axes"):
        slice_plot(line)
