"""Swivel motions as OpenSim marker trajectories (.trc): the FK points of every sample as virtual markers.

Markers as in ``swivel.osim.model``: ``shoulder``, ``elbow``, ``wrist``, ``hand``, and ``hand_x``, ``hand_y`` (the
hand point moved :data:`~swivel.osim.model.AXIS_MARKER_OFFSET` along the hand frame's x and y axes), in the
model's world frame [m]. Layout: OpenSim's tab-separated TRC (``PathFileType 4 (X/Y/Z)``, the rate line, a
names line with each name followed by two empty cells, the ``X1 Y1 Z1 ...`` line, a blank line, then
``Frame#``, ``Time`` and the coordinates), units ``m``, so OpenSim's inverse kinematics tool takes it with the
exported model.
"""

from __future__ import annotations

import io

import numpy as np

from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.osim.model import AXIS_MARKER_OFFSET, MARKER_NAMES


def marker_trajectories(model: ArmModel, q: object) -> FloatArray:
    """Marker positions (N, 6, 3) [m] in :data:`MARKER_NAMES` order for configurations ``q`` (N, 7) [rad]."""
    fk = forward_kinematics(model, q)
    hand_x = fk.hand + AXIS_MARKER_OFFSET * fk.pose[:, :3, 0]
    hand_y = fk.hand + AXIS_MARKER_OFFSET * fk.pose[:, :3, 1]
    return np.stack([fk.shoulder, fk.elbow, fk.wrist, fk.hand, hand_x, hand_y], axis=1)


def to_trc(model: ArmModel, t: FloatArray, q: FloatArray, name: str = "swivel.trc") -> str:
    """TRC text of the markers of configurations ``q`` (N, 7) [rad] at times ``t`` (N,) [s]."""
    t = np.asarray(t, dtype=float)
    markers = marker_trajectories(model, q)
    frames = t.size
    rate = (frames - 1) / (t[-1] - t[0]) if frames > 1 and t[-1] > t[0] else 1.0
    count = len(MARKER_NAMES)
    lines = [
        f"PathFileType\t4\t(X/Y/Z)\t{name}",
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames",
        f"{rate:.10g}\t{rate:.10g}\t{frames}\t{count}\tm\t{rate:.10g}\t1\t{frames}",
        "\t".join(["Frame#", "Time", *(f"{marker}\t\t" for marker in MARKER_NAMES)]).rstrip("\t"),
        "\t\t" + "\t".join(f"X{i}\tY{i}\tZ{i}" for i in range(1, count + 1)),
        "",
    ]
    rows = np.hstack([np.arange(1, frames + 1)[:, None], t[:, None], markers.reshape(frames, -1)])
    buffer = io.StringIO()
    buffer.write("\n".join(lines) + "\n")
    np.savetxt(buffer, rows, delimiter="\t", fmt=["%d", "%.10g", *["%.12f"] * (3 * count)])
    return buffer.getvalue()
