"""Vicon Nexus "Trajectories" CSV export: a section header, the rate, subject:marker names, X/Y/Z, units.

Layout (comma-separated)::

    Trajectories
    100
    ,,Subject:LHF,,,Subject:LTT,,,
    Frame,Sub Frame,X,Y,Z,X,Y,Z
    ,,mm,mm,mm,mm,mm,mm
    1,0,12.5,803.1,410.0,...

Empty cells are gaps; the section ends at a blank line or the end of the file.
"""

from __future__ import annotations

import io
import math

import numpy as np

from swivel.errors import InvalidInputError
from swivel.motion.markers import MarkerData, unit_scale

SECTION = "Trajectories"


def is_vicon_csv(text: str) -> bool:
    return SECTION in text[:4096].splitlines()[:50] or text.lstrip().startswith(SECTION)


def _cell(value: str, where: str) -> float:
    value = value.strip()
    if not value:
        return math.nan
    try:
        return float(value)
    except ValueError as exc:
        raise InvalidInputError(f"Vicon CSV {where}: {value!r} is not a number") from exc


def parse_vicon_csv(text: str) -> MarkerData:
    """Markers from the "Trajectories" section of a Vicon CSV export, in metres (units from the units row).

    Raises:
        InvalidInputError: no Trajectories section, a malformed header, or a non-numeric cell.
    """
    lines = text.splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.strip().strip(",") == SECTION)
        rate = float(lines[start + 1].split(",")[0])
        name_cells = lines[start + 2].split(",")
        unit_cells = lines[start + 4].split(",")
    except (StopIteration, IndexError, ValueError) as exc:
        raise InvalidInputError("not a Vicon CSV export: no 'Trajectories' section with a rate and names") from exc
    names = tuple(c.strip().split(":")[-1] for c in name_cells[2::3] if c.strip())
    units = next((u.strip() for u in unit_cells[2:] if u.strip()), "mm")
    scale = unit_scale(units)
    count = 3 * len(names)
    rows = []
    for number in range(start + 5, len(lines)):
        line = lines[number]
        if not line.strip(", \t"):
            break
        cells = (line.split(",") + [""] * (2 + count))[2 : 2 + count]
        rows.append([_cell(c, f"line {number + 1}") for c in cells])
    if not names or not rows:
        raise InvalidInputError("Vicon CSV: the Trajectories section has no markers or no frames")
    first = int(_cell(lines[start + 5].split(",")[0], f"line {start + 6}") or 1)
    positions = np.array(rows).reshape(len(rows), len(names), 3) * scale
    return MarkerData(names, positions, rate, units, first)


def format_vicon_csv(markers: MarkerData, subject: str = "Subject", units: str = "mm") -> str:
    """A Vicon-style Trajectories CSV (17 significant digits, gaps as empty cells)."""
    scale = unit_scale(units)
    out = io.StringIO()
    out.write(f"{SECTION}\n{markers.rate:.17g}\n")
    out.write(",," + ",".join(f"{subject}:{n},," for n in markers.names) + "\n")
    out.write("Frame,Sub Frame," + ",".join("X,Y,Z" for _ in markers.names) + "\n")
    out.write(",," + ",".join(f"{units},{units},{units}" for _ in markers.names) + "\n")
    for frame, values in enumerate(markers.positions / scale):
        cells = ["" if math.isnan(v) else f"{v:.17g}" for v in values.ravel()]
        out.write(f"{markers.first_frame + frame},0," + ",".join(cells) + "\n")
    return out.getvalue()
