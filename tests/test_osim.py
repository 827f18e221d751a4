"""The OpenSim bridge checked by OpenSim itself (the ``opensim`` package, in a child process: tests/osim_worker.py):
the exported model's markers against Swivel's FK, an exported .mot played through it, and OpenSim's inverse
kinematics tool on an exported .trc."""

import numpy as np
import pytest

from swivel import limits_for, load_model, plan_waypoints, sample_joint_trajectory
from swivel.kinematics.fk import forward_kinematics
from swivel.osim import MARKER_NAMES, marker_trajectories, osim_model, to_trc
from swivel.trajectories.export import to_mot
from tests.osim_worker import ask

INLINE = {
    "name": "tilted",
    "dh_convention": "modified",
    "base": {"matrix": [[0, -1, 0, 0.1], [1, 0, 0, 0.2], [0, 0, 1, 0.3], [0, 0, 0, 1]]},
    "tool": {"matrix": [[1, 0, 0, 0.01], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]]},
    "joints": [
        {"name": f"j{i}", "a": a, "alpha": alpha, "d": d, "theta_offset": offset}
        for i, (a, alpha, d, offset) in enumerate(
            [
                (0, 0, 0, 0.3),
                (0.05, 1.2, 0, 0),
                (0, -1.5708, 0.3, -0.2),
                (0.02, 1.5708, 0, 0.1),
                (0, -1.5708, 0.25, 0),
                (0, 1.5708, 0, 0.5),
                (0, -1.5708, 0, 0),
            ]
        )
    ],
}


def _write_model(arm, tmp_path, **kwargs):
    path = tmp_path / "arm.osim"
    path.write_text(osim_model(arm, **kwargs))
    return str(path)


@pytest.mark.parametrize("spec", ["human-arm-left", "kuka-iiwa14", INLINE], ids=["human", "iiwa14", "inline"])
def test_markers_and_hand_frame_match_fk(spec, tmp_path):
    arm = load_model(spec)
    lower, upper = np.maximum(arm.lower, -3.0), np.minimum(arm.upper, 3.0)
    q = np.random.default_rng(3).uniform(lower, upper, size=(25, 7))
    answer = ask("markers", {"osim": _write_model(arm, tmp_path), "q": q.tolist(), "markers": MARKER_NAMES}, tmp_path)
    coordinates = answer["coordinates"]
    assert [c["name"] for c in coordinates] == arm.joint_names
    for coordinate, joint in zip(coordinates, arm.joints, strict=True):
        if np.isfinite(joint.lower):
            assert coordinate["range"] == [joint.lower, joint.upper]
        assert coordinate["range"][0] <= coordinate["default"] <= coordinate["range"][1]
        assert coordinate["clamped"] is False
    np.testing.assert_allclose(answer["markers"], marker_trajectories(arm, q), rtol=0, atol=1e-9)
    poses = forward_kinematics(arm, q).pose
    np.testing.assert_allclose([f["rotation"] for f in answer["hand_frame"]], poses[:, :3, :3], rtol=0, atol=1e-9)
    np.testing.assert_allclose([f["origin"] for f in answer["hand_frame"]], poses[:, :3, 3], rtol=0, atol=1e-9)


def test_clamped_coordinates_on_request(tmp_path):
    arm = load_model("human-arm-left")
    request = {"osim": _write_model(arm, tmp_path, clamped=True), "q": [], "markers": []}
    assert all(c["clamped"] for c in ask("markers", request, tmp_path)["coordinates"])


def _motion(arm):
    limits = limits_for(arm, [1.0] * 7, [4.0] * 7, [40.0] * 7)
    q0 = np.radians([30, 60, 20, 70, 20, 40, 10]) if "human" in (arm.id or "") else 0.5 * (arm.lower + arm.upper)
    return sample_joint_trajectory(plan_waypoints([q0, q0 + 0.3, q0 - 0.2], limits), 50.0)


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_an_exported_mot_plays_through_the_model(model_id, tmp_path):
    arm = load_model(model_id)
    samples = _motion(arm)
    mot = tmp_path / "motion.mot"
    mot.write_text(to_mot(arm.joint_names, samples, title=arm.name))
    request = {"osim": _write_model(arm, tmp_path), "mot": str(mot), "markers": MARKER_NAMES}
    answer = ask("play", request, tmp_path)
    assert answer["in_degrees"] and answer["labels"] == ["time", *arm.joint_names]
    # The .mot keeps 1e-10 deg: the markers agree to well under 1e-9 m.
    np.testing.assert_allclose(answer["markers"], marker_trajectories(arm, samples.q), rtol=0, atol=1e-9)


def test_opensim_inverse_kinematics_recovers_q_from_an_exported_trc(tmp_path):
    arm = load_model("human-arm-left")
    samples = _motion(arm)
    trc = tmp_path / "motion.trc"
    trc.write_text(to_trc(arm, samples.t, samples.q))
    request = {
        "osim": _write_model(arm, tmp_path),
        "trc": str(trc),
        "mot": str(tmp_path / "ik.mot"),
        "markers": MARKER_NAMES,
        "start": float(samples.t[0]),
        "end": float(samples.t[-1]),
    }
    answer = ask("ik", request, tmp_path)
    assert answer["ok"] and answer["in_degrees"] == "yes" and answer["labels"] == arm.joint_names
    np.testing.assert_allclose(answer["time"], samples.t, atol=1e-8)
    # OpenSim writes its IK result with 8 decimals of a degree (1.7e-10 rad).
    np.testing.assert_allclose(np.radians(np.array(answer["q"]).T), samples.q, rtol=0, atol=1e-7)


def test_trc_layout(tmp_path):
    arm = load_model("human-arm-left")
    samples = _motion(arm)
    lines = to_trc(arm, samples.t, samples.q, name="reach.trc").split("\n")
    assert lines[0].split("\t") == ["PathFileType", "4", "(X/Y/Z)", "reach.trc"]
    header = dict(zip(lines[1].split("\t"), lines[2].split("\t"), strict=True))
    assert header["NumFrames"] == str(samples.t.size) and header["NumMarkers"] == "6" and header["Units"] == "m"
    assert lines[3].split("\t")[2::3] == list(MARKER_NAMES)
    assert lines[4].split("\t")[2:5] == ["X1", "Y1", "Z1"] and lines[5] == ""
    data = np.array([line.split("\t") for line in lines[6:] if line], dtype=float)
    np.testing.assert_array_equal(data[:, 0], np.arange(1, samples.t.size + 1))
    np.testing.assert_allclose(data[:, 2:].reshape(-1, 6, 3), marker_trajectories(arm, samples.q), atol=1e-12)
