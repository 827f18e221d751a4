"""Trajectory files: CSV and OpenSim .mot read back with the numbers written."""

import csv
import io

import numpy as np

from swivel import load_model
from swivel.trajectories import limits_for, plan_waypoints, sample_joint_trajectory
from swivel.trajectories.export import to_csv, to_mot

ARM = load_model("human-arm-left")
LIMITS = limits_for(ARM, [1.0] * 7, [4.0] * 7, [40.0] * 7)


def _samples():
    q0 = 0.5 * (ARM.lower + ARM.upper)
    return sample_joint_trajectory(plan_waypoints([q0, q0 + 0.2, q0 + 0.3], LIMITS), 100.0)


def test_csv_header_positions_and_derivatives():
    samples = _samples()
    rows = list(csv.reader(io.StringIO(to_csv(ARM.joint_names, samples, derivatives=True))))
    assert rows[0][:8] == ["time", *ARM.joint_names]
    assert rows[0][8] == "shoulder_plane_qd" and rows[0][-1] == "wrist_deviation_qddd"
    values = np.array(rows[1:], dtype=float)
    np.testing.assert_allclose(values[:, 0], samples.t, atol=1e-9)
    np.testing.assert_allclose(values[:, 1:8], samples.q, atol=1e-9)
    np.testing.assert_allclose(values[:, 8:15], samples.qd, atol=1e-9)
    degrees = np.array(list(csv.reader(io.StringIO(to_csv(ARM.joint_names, samples, degrees=True))))[1:], dtype=float)
    np.testing.assert_allclose(degrees[:, 1:], np.degrees(samples.q), rtol=1e-9)


def test_mot_is_opensim_storage_in_degrees():
    samples = _samples()
    lines = to_mot(ARM.joint_names, samples, title="arm").splitlines()
    end = lines.index("endheader")
    header = dict(line.split("=", 1) for line in lines[1:end] if "=" in line)
    assert lines[0] == "arm"
    assert header["inDegrees"] == "yes" and header["DataType"] == "double"
    assert int(header["nRows"]) == samples.t.size and int(header["nColumns"]) == 8
    assert lines[end + 1].split("\t") == ["time", *ARM.joint_names]
    data = np.array([line.split("\t") for line in lines[end + 2 :]], dtype=float)
    assert data.shape == (samples.t.size, 8)
    np.testing.assert_allclose(data[:, 1:], np.degrees(samples.q), atol=1e-9)
