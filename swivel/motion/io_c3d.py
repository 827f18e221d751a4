"""C3D marker files through ezc3d (the pyomeca reader/writer): POINT data, labels, rate, units.

C3D stores coordinates as 32-bit floats (or scaled 16-bit integers): a round trip keeps about 7 significant
digits, e.g. 6e-5 mm at 1 m from the lab origin. Gaps (a negative residual) read as NaN.

The header counts frames in 16 bits. Longer trials carry their length in POINT:LONG_FRAMES (a float, the
convention of Vicon and Motion Analysis files), which the writer sets; ezc3d 1.7 stops at 65,535 frames, so the
reader takes the frames beyond from the float point block itself.
"""

from __future__ import annotations

import os
import struct
import tempfile

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.motion.markers import MarkerData, unit_scale

#: The second byte of every C3D file (the parameter-section key of the header block).
C3D_KEY_BYTE = 0x50
HEADER_FRAMES = 65_535


def is_c3d(data: bytes) -> bool:
    return len(data) >= 512 and data[1] == C3D_KEY_BYTE


def read_c3d(path: str) -> MarkerData:
    """Markers from a C3D file: POINT:LABELS (stripped), POINT:RATE, POINT:UNITS (default mm), converted to m.

    Raises:
        InvalidInputError: ezc3d cannot read the file, or it holds no 3D points.
    """
    import ezc3d

    try:
        c3d = ezc3d.c3d(path)
    except (RuntimeError, ValueError, OSError) as exc:
        raise InvalidInputError(f"not a readable C3D file: {exc}") from exc
    point = c3d["parameters"]["POINT"]
    labels = tuple(str(label).strip() for label in point["LABELS"]["value"])
    positions = np.asarray(c3d["data"]["points"], dtype=float)[:3]  # (3, markers, frames)
    if not labels or positions.shape[1] == 0:
        raise InvalidInputError("the C3D file holds no 3D points")
    units_value = point.get("UNITS", {}).get("value") or ["mm"]
    units = str(units_value[0]).strip() or "mm"
    scale = unit_scale(units)
    rate = float(c3d["header"]["points"]["frame_rate"])
    first = int(c3d["header"]["points"]["first_frame"]) + 1  # ezc3d counts from 0, the file from 1
    frames = positions.transpose(2, 1, 0)
    long_frames = point.get("LONG_FRAMES", {}).get("value")
    if long_frames is not None and len(long_frames) and int(long_frames[0]) > frames.shape[0]:
        frames = _float_points(path, int(long_frames[0]))
    return MarkerData(labels[: frames.shape[1]], frames * scale, rate, units, first)


def _float_points(path: str, frames: int) -> FloatArray:
    """All ``frames`` of a float, Intel-order C3D's point block (frames, points, 3) in the file's units."""
    with open(path, "rb") as handle:
        header = handle.read(512)
        points, analogs = struct.unpack_from("<HH", header, 2)
        scale, data_start = struct.unpack_from("<fH", header, 12)
        handle.seek((header[0] - 1) * 512 + 3)
        intel = handle.read(1) == b"\x54"  # the processor type of the parameter section: 84 = Intel
        per_frame = 4 * points + analogs
        handle.seek((data_start - 1) * 512)
        body = np.fromfile(handle, dtype="<f4", count=frames * per_frame)
    if scale >= 0 or not intel or body.size < frames * per_frame:
        raise InvalidInputError(
            f"the C3D file declares {frames} frames (POINT:LONG_FRAMES); past 65,535 frames only Intel float files "
            "holding them all are read"
        )
    values = body.reshape(frames, per_frame)[:, : 4 * points].reshape(frames, points, 4)
    xyz = values[:, :, :3].astype(float)
    xyz[values[:, :, 3] < 0] = np.nan
    return xyz


def parse_c3d(data: bytes) -> MarkerData:
    """Markers from the bytes of a C3D file (an upload): ezc3d reads files, so through a temporary one."""
    if not is_c3d(data):
        raise InvalidInputError("not a C3D file: its header block lacks the C3D key byte 0x50")
    handle, path = tempfile.mkstemp(suffix=".c3d")
    try:
        with os.fdopen(handle, "wb") as file:
            file.write(data)
        return read_c3d(path)
    finally:
        os.unlink(path)


def write_c3d(path: str, markers: MarkerData, units: str = "mm") -> None:
    """Write ``markers`` as a float C3D file (POINT:UNITS ``units``; gaps stored as invalid points)."""
    import ezc3d

    scale = unit_scale(units)
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [float(markers.rate)]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = tuple(markers.names)
    c3d["parameters"]["POINT"]["UNITS"]["value"] = [units]
    if markers.frames > HEADER_FRAMES:
        c3d.add_parameter("POINT", "LONG_FRAMES", [float(markers.frames)])
    points = np.ones((4, len(markers.names), markers.frames))
    points[:3] = markers.positions.transpose(2, 1, 0) / scale
    c3d["data"]["points"] = points
    c3d.write(path)
