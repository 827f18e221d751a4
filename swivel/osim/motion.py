"""Reading OpenSim motion files (.mot/.sto, Storage layout): Swivel's own exports and OpenSim's IK results."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

#: Largest motion file read [bytes].
MAX_MOTION_BYTES = 64 * 1024 * 1024


def read_mot(text: str, names: Sequence[str]) -> tuple[FloatArray, FloatArray]:
    """Times (K,) [s] and the columns ``names`` (K, len(names)) [rad] of a motion file's text.

    The header ends at ``endheader``; ``inDegrees=yes`` converts from degrees. A missing column is an
    :class:`InvalidInputError` naming it.
    """
    lines = text.splitlines()
    try:
        end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    except StopIteration as exc:
        raise InvalidInputError("not an OpenSim motion file: no 'endheader' line") from exc
    header = dict(line.split("=", 1) for line in lines[:end] if "=" in line)
    labels = lines[end + 1].split("\t") if end + 1 < len(lines) else []
    if not labels or labels[0].strip() != "time":
        raise InvalidInputError("motion file: the first column after 'endheader' must be 'time'")
    labels = [label.strip() for label in labels]
    missing = [name for name in names if name not in labels]
    if missing:
        raise InvalidInputError(f"motion file has no column(s) {', '.join(missing)}; it has {', '.join(labels[1:])}")
    try:
        data = np.array([line.split() for line in lines[end + 2 :] if line.strip()], dtype=float)
    except ValueError as exc:
        raise InvalidInputError(f"motion file: a data row is not numeric ({exc})") from exc
    if data.ndim != 2 or data.shape[1] != len(labels) or not np.all(np.isfinite(data)):
        raise InvalidInputError(f"motion file: every row needs {len(labels)} finite numbers")
    values = data[:, [labels.index(name) for name in names]]
    in_degrees = header.get("inDegrees", "no").strip().lower() == "yes"
    return data[:, 0], np.radians(values) if in_degrees else values
