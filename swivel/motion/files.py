"""One entry point for marker files: C3D, OpenSim TRC or Vicon CSV, told apart by their content."""

from __future__ import annotations

from pathlib import Path

from swivel.errors import InvalidInputError
from swivel.motion.io_c3d import is_c3d, parse_c3d, read_c3d, write_c3d
from swivel.motion.io_csv import is_vicon_csv, parse_vicon_csv
from swivel.motion.io_trc import TRC_MAGIC, parse_trc, write_trc
from swivel.motion.markers import MarkerData

FORMATS = ("c3d", "trc", "csv")


def parse_markers(data: bytes, filename: str = "upload") -> MarkerData:
    """Markers from a file's bytes: C3D by its key byte, TRC by 'PathFileType', Vicon CSV by 'Trajectories'.

    Raises:
        InvalidInputError: the bytes are none of the three formats (the message names them), or malformed.
    """
    if is_c3d(data):
        return parse_c3d(data)
    text = data.decode("utf-8", errors="replace")
    if text.startswith(TRC_MAGIC):
        return parse_trc(text)
    if is_vicon_csv(text):
        return parse_vicon_csv(text)
    raise InvalidInputError(f"{filename}: not a C3D, TRC or Vicon CSV (Trajectories) marker file")


def read_markers(path: str | Path) -> MarkerData:
    """Markers from a file on disk (format from its content, see :func:`parse_markers`)."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InvalidInputError(f"cannot read {path}: {exc.strerror}") from exc
    if is_c3d(data):
        return read_c3d(str(path))
    return parse_markers(data, path.name)


def write_markers(path: str | Path, markers: MarkerData, units: str = "mm") -> None:
    """Write ``.c3d`` or ``.trc`` (by the suffix) in ``units``."""
    suffix = Path(path).suffix.lower()
    if suffix == ".c3d":
        write_c3d(str(path), markers, units)
    elif suffix == ".trc":
        write_trc(str(path), markers, units)
    else:
        raise InvalidInputError(f"cannot write {suffix or 'files without a suffix'}: use .c3d or .trc")
