"""Marker trajectories in memory: names, positions [m] in the lab frame, rate [Hz], gaps as NaN."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

#: [m] larger coordinates are refused: sums of their squares must stay finite (no lab is that large).
MAX_COORDINATE = 1e7
#: Length units accepted in files and requests, as metres per unit.
UNIT_SCALE = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}


def unit_scale(units: str) -> float:
    """Metres per ``units`` ("m", "cm" or "mm"; case-insensitive)."""
    scale = UNIT_SCALE.get(units.strip().lower())
    if scale is None:
        raise InvalidInputError(f"unknown length unit {units!r}: expected one of {', '.join(UNIT_SCALE)}")
    return scale


@dataclass(frozen=True)
class MarkerData:
    """Marker positions of one trial.

    Attributes:
        names: one name per marker.
        positions: [m] lab-frame positions, shape (frames, markers, 3); NaN where a marker was not seen.
        rate: sampling rate [Hz].
        units: the length unit of the source (file or request), echoed in answers.
        first_frame: number of the first frame in the source (1 in TRC and Vicon CSV).
    """

    names: tuple[str, ...]
    positions: FloatArray
    rate: float
    units: str = "m"
    first_frame: int = 1

    def __post_init__(self) -> None:
        shape = self.positions.shape
        if self.positions.ndim != 3 or shape[2] != 3 or shape[1] != len(self.names):
            raise InvalidInputError(
                f"marker positions must have shape (frames, {len(self.names)}, 3), got {tuple(shape)}"
            )
        if not (np.isfinite(self.rate) and self.rate > 0):
            raise InvalidInputError(f"the sampling rate must be positive and finite, got {self.rate}")
        if len(set(self.names)) != len(self.names):
            raise InvalidInputError("marker names must be unique")
        check_coordinates(self.positions, "markers")

    @property
    def frames(self) -> int:
        return int(self.positions.shape[0])

    def select(self, names: Sequence[str], what: str = "cluster") -> FloatArray:
        """Positions of the named markers, shape (frames, len(names), 3) [m]; a missing name is an error."""
        index = {name: i for i, name in enumerate(self.names)}
        missing = [n for n in names if n not in index]
        if missing:
            raise InvalidInputError(
                f"{what}: marker(s) {', '.join(missing)} not in the trial (it has {', '.join(self.names)})"
            )
        return self.positions[:, [index[n] for n in names], :]


def check_coordinates(positions: FloatArray, what: str) -> None:
    """Raise unless every coordinate is NaN (a gap) or finite within ±1e7 m."""
    magnitude = np.abs(positions[~np.isnan(positions)])
    if magnitude.size and not magnitude.max() <= MAX_COORDINATE:
        raise InvalidInputError(f"{what}: coordinates must be finite and within 1e7 m of the lab origin")


def as_marker_array(values: object, units: str = "m", what: str = "markers") -> FloatArray:
    """A (frames, markers, 3) float array [m] from nested lists in ``units``; NaN/None allowed for gaps."""
    try:
        array = np.array(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidInputError(f"{what}: expected a frames x markers x 3 array of numbers") from exc
    if array.ndim != 3 or array.shape[2] != 3:
        raise InvalidInputError(f"{what}: expected shape (frames, markers, 3), got {array.shape}")
    array = array * unit_scale(units)
    check_coordinates(array, what)
    return array
