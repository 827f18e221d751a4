"""The OpenSim bridge checked by OpenSim itself (the ``opensim`` package): the exported model's markers against
Swivel's FK, an exported .mot played through it, and OpenSim's inverse kinematics tool on an exported .trc."""

import numpy as np
import opensim as osim
import pytest

from swivel import limits_for, load_model, plan_waypoints, sample_joint_trajectory
from swivel.kinematics.fk import forward_kinematics
from swivel.osim import MARKER_NAMES, marker_trajectories, osim_model, to_trc
from swivel.trajectories.export import to_mot

osim.Logger.setLevelString("error")  # OpenSim logs every model it loads
osim.Logger.removeFileSink()  # and writes opensim.log into the working directory


def _load(arm, tmp_path, **kwargs):
    path = tmp_path / "arm.osim"
    path.write_text(osim_model(arm, **kwargs))
    model = osim.Model(str(path))
    return model, model.initSystem()


def _set(model, state, arm, q):
    coordinates = model.getCoordinateSet()
    for name, value in zip(arm.joint_names, q, strict=True):
        coordinates.get(name).setValue(state, float(value), False)
    model.realizePosition(state)


def _markers(model, state):
    markers = model.getMarkerSet()
    return np.array([markers.get(name).getLocationInGround(state).to_numpy() for name in MARKER_NAMES])


def _transform(frame, state):
    transform = frame.getTransformInGround(state)
    rotation = np.array([[transform.R().get(i, j) for j in range(3)] for i in range(3)])
    return rotation, transform.p().to_numpy()


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_markers_and_hand_frame_match_fk(model_id, tmp_path):
    arm = load_model(model_id)
    model, state = _load(arm, tmp_path)
    coordinates = model.getCoordinateSet()
    assert [coordinates.get(i).getName() for i in range(coordinates.getSize())] == arm.joint_names
    for i, joint in enumerate(arm.joints):
        coordinate = coordinates.get(i)
        assert coordinate.getRangeMin() == joint.lower and coordinate.getRangeMax() == joint.upper
        assert joint.lower <= coordinate.getDefaultValue() <= joint.upper
    q = np.random.default_rng(3).uniform(arm.lower, arm.upper, size=(25, 7))
    expected = marker_trajectories(arm, q)
    poses = forward_kinematics(arm, q).pose
    hand_frame = model.getBodySet().get("link7").getComponent("hand_frame")
    worst_point = worst_rotation = 0.0
    for k in range(len(q)):
        _set(model, state, arm, q[k])
        worst_point = max(worst_point, np.abs(_markers(model, state) - expected[k]).max())
        rotation, origin = _transform(osim.PhysicalOffsetFrame.safeDownCast(hand_frame), state)
        worst_point = max(worst_point, np.abs(origin - poses[k, :3, 3]).max())
        worst_rotation = max(worst_rotation, np.abs(rotation - poses[k, :3, :3]).max())
    assert worst_point < 1e-9 and worst_rotation < 1e-9


def test_an_inline_model_with_offsets_and_a_base_exports_exactly(tmp_path):
    spec = {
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
    arm = load_model(spec)
    model, state = _load(arm, tmp_path)
    q = np.random.default_rng(4).uniform(-3, 3, size=(10, 7))
    expected = marker_trajectories(arm, q)
    for k in range(len(q)):
        _set(model, state, arm, q[k])
        np.testing.assert_allclose(_markers(model, state), expected[k], atol=1e-9)


def _motion(arm):
    limits = limits_for(arm, [1.0] * 7, [4.0] * 7, [40.0] * 7)
    q0 = np.radians([30, 60, 20, 70, 20, 40, 10]) if arm.id and "human" in arm.id else 0.5 * (arm.lower + arm.upper)
    return sample_joint_trajectory(plan_waypoints([q0, q0 + 0.3, q0 - 0.2], limits), 50.0)


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_an_exported_mot_plays_through_the_model(model_id, tmp_path):
    arm = load_model(model_id)
    model, state = _load(arm, tmp_path)
    samples = _motion(arm)
    path = tmp_path / "motion.mot"
    path.write_text(to_mot(arm.joint_names, samples, title=arm.name))
    storage = osim.Storage(str(path))  # what the GUI's File > Load Motion reads
    assert storage.isInDegrees()
    model.getSimbodyEngine().convertDegreesToRadians(storage)
    column_labels = storage.getColumnLabels()
    labels = [column_labels.get(i) for i in range(column_labels.getSize())]
    assert labels == ["time", *arm.joint_names]
    expected = marker_trajectories(arm, samples.q)
    assert storage.getSize() == samples.t.size
    for k in range(storage.getSize()):
        row = storage.getStateVector(k).getData()
        _set(model, state, arm, [row.get(i) for i in range(7)])
        np.testing.assert_allclose(_markers(model, state), expected[k], atol=1e-9)  # .mot keeps 1e-10 deg


def test_opensim_inverse_kinematics_recovers_q_from_an_exported_trc(tmp_path):
    arm = load_model("human-arm-left")
    model, _ = _load(arm, tmp_path)
    samples = _motion(arm)
    trc = tmp_path / "motion.trc"
    trc.write_text(to_trc(arm, samples.t, samples.q))
    tool = osim.InverseKinematicsTool()
    tool.setModel(model)
    tool.setMarkerDataFileName(str(trc))
    tool.setStartTime(float(samples.t[0]))
    tool.setEndTime(float(samples.t[-1]))
    tool.setOutputMotionFileName(str(tmp_path / "ik.mot"))
    tool.set_accuracy(1e-10)
    tool.set_report_errors(False)
    for name in MARKER_NAMES:
        task = osim.IKMarkerTask()
        task.setName(name)
        task.setWeight(1.0)
        tool.getIKTaskSet().cloneAndAppend(task)
    assert tool.run()
    table = osim.TimeSeriesTable(str(tmp_path / "ik.mot"))
    assert table.getNumRows() == samples.t.size
    recovered = np.radians(np.array([table.getDependentColumn(name).to_numpy() for name in arm.joint_names]).T)
    np.testing.assert_allclose(table.getIndependentColumn(), samples.t, atol=1e-8)
    np.testing.assert_allclose(recovered, samples.q, atol=1e-6)  # the tool writes 8 decimals of a degree
