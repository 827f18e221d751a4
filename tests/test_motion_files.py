"""Marker files: TRC, C3D (ezc3d) and Vicon CSV read what was written, gaps as NaN, units to metres."""

import numpy as np
import pytest

from swivel.errors import InvalidInputError
from swivel.motion import MarkerData, parse_markers, read_markers, synthetic_trial, write_markers
from swivel.motion.io_csv import format_vicon_csv
from swivel.motion.io_trc import format_trc


def _markers(frames=30):
    trial = synthetic_trial("hinge", frames=frames, noise=0.001, seed=3)
    positions = trial.markers.positions.copy()
    positions[min(5, frames - 1), 2] = np.nan  # one marker unseen for one frame
    return MarkerData(trial.markers.names, positions, 120.0, "m")


def test_trc_round_trip_is_exact(tmp_path):
    markers = _markers()
    path = tmp_path / "trial.trc"
    write_markers(path, markers, units="mm")
    back = read_markers(path)
    assert back.names == markers.names and back.rate == 120.0 and back.units == "mm"
    np.testing.assert_array_equal(np.isnan(back.positions), np.isnan(markers.positions))
    finite = np.isfinite(markers.positions)
    assert np.abs(back.positions[finite] - markers.positions[finite]).max() < 1e-15


def test_trc_header_layout_is_opensims():
    lines = format_trc(_markers(3), units="mm").splitlines()
    assert lines[0].startswith("PathFileType\t4\t(X/Y/Z)")
    assert lines[1].split("\t")[:5] == ["DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units"]
    assert lines[3].split("\t")[:3] == ["Frame#", "Time", "P1"] and lines[4].split("\t")[2:5] == ["X1", "Y1", "Z1"]
    assert lines[5] == ""


def test_c3d_round_trip_keeps_float32_precision(tmp_path):
    markers = _markers()
    path = tmp_path / "trial.c3d"
    write_markers(path, markers, units="mm")
    back = read_markers(path)
    assert back.names == markers.names and back.rate == pytest.approx(120.0) and back.units == "mm"
    np.testing.assert_array_equal(np.isnan(back.positions), np.isnan(markers.positions))
    finite = np.isfinite(markers.positions)
    expected = (markers.positions[finite] * 1e3).astype(np.float32).astype(float) * 1e-3
    np.testing.assert_allclose(back.positions[finite], expected, rtol=0, atol=1e-15)
    assert parse_markers(path.read_bytes()).names == markers.names  # the upload path: bytes


def test_c3d_longer_than_the_16_bit_header(tmp_path):
    """POINT:LONG_FRAMES carries the length; ezc3d alone stops at 65,535 frames."""
    trial = synthetic_trial("hinge", frames=70_000, seed=4)
    positions = trial.markers.positions[:, :3].copy()
    positions[69_000, 1] = np.nan
    markers = MarkerData(trial.markers.names[:3], positions, 100.0)
    write_markers(tmp_path / "long.c3d", markers)
    back = read_markers(tmp_path / "long.c3d")
    assert back.frames == 70_000 and np.isnan(back.positions[69_000, 1]).all()
    assert np.nanmax(np.abs(back.positions - positions)) < 1e-7  # float32 of mm


def test_vicon_csv_reads_names_units_and_gaps():
    markers = _markers(10)
    text = format_vicon_csv(markers, subject="Laura", units="mm")
    assert text.splitlines()[2].startswith(",,Laura:P1,,,Laura:P2")
    back = parse_markers(text.encode())
    assert back.names == markers.names and back.rate == 120.0
    np.testing.assert_array_equal(np.isnan(back.positions), np.isnan(markers.positions))
    np.testing.assert_allclose(back.positions, markers.positions, atol=1e-15)


def test_vicon_csv_section_after_other_sections():
    text = "Devices\n1000\n,,\n\n" + format_vicon_csv(_markers(5))
    assert parse_markers(text.encode()).frames == 5


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"hello world, not markers", "not a C3D, TRC or Vicon CSV"),
        (b"PathFileType\t4\n", "not a TRC file"),
        (b"Trajectories\nabc\n", "no 'Trajectories' section"),
    ],
)
def test_unknown_or_malformed_files_say_which(data, message):
    with pytest.raises(InvalidInputError, match=message):
        parse_markers(data)


def test_bad_number_in_a_trc_row_names_the_line():
    lines = format_trc(_markers(3)).splitlines()
    cells = lines[6].split("\t")
    cells[3] = "oops"
    lines[6] = "\t".join(cells)
    with pytest.raises(InvalidInputError, match="TRC line 7"):
        parse_markers("\n".join(lines).encode())


def test_missing_marker_name_is_named():
    with pytest.raises(InvalidInputError, match=r"marker\(s\) NOPE not in the trial"):
        _markers(3).select(["P1", "NOPE"], "proximal")


def test_unknown_unit_and_write_suffix(tmp_path):
    with pytest.raises(InvalidInputError, match="unknown length unit"):
        write_markers(tmp_path / "x.trc", _markers(3), units="inch")
    assert not (tmp_path / "x.trc").exists()
    with pytest.raises(InvalidInputError, match=r"use \.c3d or \.trc"):
        write_markers(tmp_path / "x.csv", _markers(3))
