"""OpenSim ``.trc`` marker files (tab-separated; PathFileType 4, (X/Y/Z)): read and write."""

from __future__ import annotations

import io
import math

import numpy as np

from swivel.errors import InvalidInputError
from swivel.motion.markers import MarkerData, unit_scale

TRC_MAGIC = "PathFileType"


def _number(cell: str) -> float:
    cell = cell.strip()
    if not cell:
        return math.nan
    return float(cell)


def parse_trc(text: str) -> MarkerData:
    """Markers from the text of a ``.trc`` file: names from line 4, rate and units from line 3, empty or NaN
    cells as gaps, positions converted to metres.

    Raises:
        InvalidInputError: the text is not a TRC file, or a row is malformed (the message gives the line).
    """
    lines = text.splitlines()
    if len(lines) < 5 or not lines[0].startswith(TRC_MAGIC):
        raise InvalidInputError("not a TRC file: the first line must start with 'PathFileType'")
    keys = lines[1].split("\t")
    values = lines[2].split("\t")
    header = {k.strip(): v.strip() for k, v in zip(keys, values, strict=False)}
    try:
        rate = float(header.get("DataRate") or header["CameraRate"])
        markers = int(header["NumMarkers"])
        first = int(header.get("OrigDataStartFrame") or 1)
    except (KeyError, ValueError) as exc:
        raise InvalidInputError("TRC header: DataRate, NumMarkers and Units must be given on line 3") from exc
    units = header.get("Units", "mm")
    scale = unit_scale(units)
    names = [n.strip() for n in lines[3].split("\t")[2:] if n.strip()]
    if len(names) != markers:
        raise InvalidInputError(f"TRC header: NumMarkers is {markers} but line 4 names {len(names)} markers")
    rows = []
    for number, line in enumerate(lines[5:], start=6):
        if not line.strip():
            continue
        cells = line.split("\t")
        coords = (cells + [""] * (2 + 3 * markers))[2 : 2 + 3 * markers]
        try:
            rows.append([_number(c) for c in coords])
        except ValueError as exc:
            raise InvalidInputError(f"TRC line {number}: a coordinate is not a number") from exc
    if not rows:
        raise InvalidInputError("TRC file has no data rows")
    positions = np.array(rows, dtype=float).reshape(len(rows), markers, 3) * scale
    return MarkerData(tuple(names), positions, rate, units, first)


def read_trc(path: str) -> MarkerData:
    """Markers from a ``.trc`` file (see :func:`parse_trc`)."""
    with open(path, encoding="utf-8", errors="replace") as handle:
        return parse_trc(handle.read())


def format_trc(markers: MarkerData, units: str = "mm", name: str = "markers.trc") -> str:
    """The text of a ``.trc`` file; coordinates in ``units`` with 17 significant digits (exact round trip),
    gaps as empty cells."""
    scale = unit_scale(units)
    frames, count = markers.frames, len(markers.names)
    out = io.StringIO()
    out.write(f"{TRC_MAGIC}\t4\t(X/Y/Z)\t{name}\n")
    out.write("DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n")
    rate = f"{markers.rate:.17g}"
    out.write(f"{rate}\t{rate}\t{frames}\t{count}\t{units}\t{rate}\t{markers.first_frame}\t{frames}\n")
    out.write("Frame#\tTime\t" + "\t\t\t".join(markers.names) + "\t\t\n")
    out.write("\t\t" + "\t".join(f"X{i}\tY{i}\tZ{i}" for i in range(1, count + 1)) + "\n\n")
    values = markers.positions / scale
    for frame in range(frames):
        cells = ["" if math.isnan(v) else f"{v:.17g}" for v in values[frame].ravel()]
        time = (frame) / markers.rate
        out.write(f"{markers.first_frame + frame}\t{time:.17g}\t" + "\t".join(cells) + "\n")
    return out.getvalue()


def write_trc(path: str, markers: MarkerData, units: str = "mm") -> None:
    """Write ``markers`` to a ``.trc`` file (see :func:`format_trc`)."""
    text = format_trc(markers, units, name=path.rsplit("/", 1)[-1])  # first: a bad unit leaves no empty file
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)
