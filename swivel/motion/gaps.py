"""Gaps in marker data: which frames have every marker of interest, and the longest run of such frames."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

GapPolicy = Literal["longest", "mask"]


def valid_frames(*clusters: FloatArray) -> NDArray[np.bool_]:
    """Frames where every marker of every cluster (each (frames, markers, 3)) is finite."""
    masks = [np.isfinite(c).all(axis=(1, 2)) for c in clusters]
    return np.asarray(np.logical_and.reduce(masks), dtype=bool)


def longest_run(mask: NDArray[np.bool_]) -> slice:
    """The longest run of True in ``mask`` as a slice (the first one on ties); empty slice if none."""
    padded = np.concatenate(([False], mask, [False])).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    if edges.size == 0:
        return slice(0, 0)
    starts, stops = edges[::2], edges[1::2]
    best = int(np.argmax(stops - starts))
    return slice(int(starts[best]), int(stops[best]))


@dataclass(frozen=True)
class GapSelection:
    """Frames kept: ``frames`` indexes the input; ``contiguous`` says they form one run (filterable)."""

    frames: NDArray[np.intp]
    contiguous: bool


def select_frames(mask: NDArray[np.bool_], policy: GapPolicy, minimum: int) -> GapSelection:
    """The frames a method uses: the longest gap-free window, or every valid frame (``mask``).

    Raises:
        InvalidInputError: fewer than ``minimum`` frames remain (the message says how many).
    """
    if policy == "longest":
        run = longest_run(mask)
        frames = np.arange(run.start, run.stop)
        contiguous = True
    else:
        frames = np.flatnonzero(mask)
        contiguous = bool(frames.size == 0 or frames[-1] - frames[0] + 1 == frames.size)
    if frames.size < minimum:
        raise InvalidInputError(
            f"only {frames.size} frame(s) with every cluster marker visible ({policy} policy); at least "
            f"{minimum} needed"
        )
    return GapSelection(frames, contiguous)
