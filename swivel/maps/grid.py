"""The grid of hand positions a workspace map is computed on: three evenly spaced axes [m, world frame].

A grid is written ``xmin:xmax:n,ymin:ymax:n,zmin:zmax:n`` (metres, n points per axis, both ends included; n = 1
puts the single point at min, which must then equal max). The default grid is a cube centred on the model's
shoulder point with a half-width of the hand's largest reach from it, an odd number of points per axis so that
the planes through the shoulder are grid planes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError, TooLargeError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.kinematics.pose import MAX_POSITION
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import require_srs

#: Most cells in one map: bounds the time (about a minute per 10,000 cells per core at 32 orientations here) and
#: the memory of the gathered result (under 100 bytes a cell).
MAX_CELLS = 1_000_000
#: Most hand poses (cells x orientations) in one map: about 4 core-hours here.
MAX_POSES = 100_000_000
#: Points per axis of the default grid: 21^3 = 9,261 cells, 296,352 hand poses at 32 orientations (times in README).
DEFAULT_POINTS = 21

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Grid:
    """Evenly spaced hand positions [m] in the model's world frame.

    Attributes:
        x, y, z: The axes' coordinates [m], each increasing, 1-D.
    """

    x: FloatArray
    y: FloatArray
    z: FloatArray

    @property
    def shape(self) -> tuple[int, int, int]:
        return (self.x.size, self.y.size, self.z.size)

    @property
    def cells(self) -> int:
        return math.prod(self.shape)

    def positions(self) -> FloatArray:
        """Every cell's position [m], shape (cells, 3), in C order of (x, y, z)."""
        mesh = np.meshgrid(self.x, self.y, self.z, indexing="ij")
        return np.stack([m.ravel() for m in mesh], axis=1)

    def spec(self) -> str:
        """The grid in the ``xmin:xmax:n,...`` syntax (round-trips through :func:`parse_grid`)."""
        return ",".join(f"{a[0]:.9g}:{a[-1]:.9g}:{a.size}" for a in (self.x, self.y, self.z))


def _axis(text: str, name: str) -> FloatArray:
    parts = text.split(":")
    if len(parts) != 3:
        raise InvalidInputError(f"grid axis {name} must be min:max:n, got {text!r}")
    try:
        lo, hi, n_float = float(parts[0]), float(parts[1]), float(parts[2])
    except ValueError as exc:
        raise InvalidInputError(f"grid axis {name} must be min:max:n with numbers, got {text!r}") from exc
    if not (math.isfinite(lo) and math.isfinite(hi)) or max(abs(lo), abs(hi)) > MAX_POSITION:
        raise InvalidInputError(f"grid axis {name}: min and max must be finite and at most {MAX_POSITION:g} m")
    if not math.isfinite(n_float) or n_float != int(n_float) or n_float < 1:
        raise InvalidInputError(f"grid axis {name}: n (points) must be a whole number >= 1, got {parts[2]!r}")
    n = int(n_float)
    if n > MAX_CELLS:
        raise TooLargeError(f"grid axis {name} points", n, MAX_CELLS)
    if hi < lo or (n == 1 and hi != lo) or (n > 1 and hi == lo):
        raise InvalidInputError(f"grid axis {name}: need min < max for n > 1 (min = max for n = 1), got {text!r}")
    return np.linspace(lo, hi, n)


def parse_grid(text: str) -> Grid:
    """A :class:`Grid` from ``xmin:xmax:n,ymin:ymax:n,zmin:zmax:n`` [m].

    Raises:
        InvalidInputError: Malformed syntax, non-finite or empty axes; TooLargeError over :data:`MAX_CELLS`.
    """
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise InvalidInputError(f"grid must be xmin:xmax:n,ymin:ymax:n,zmin:zmax:n, got {text!r}")
    grid = Grid(*(_axis(part, name) for part, name in zip(parts, AXES, strict=True)))
    check_size(grid)
    return grid


def check_size(grid: Grid, orientations: int = 1) -> None:
    """Raise TooLargeError over :data:`MAX_CELLS` cells or :data:`MAX_POSES` cells x ``orientations``."""
    if grid.cells > MAX_CELLS:
        raise TooLargeError("grid cells", grid.cells, MAX_CELLS)
    if grid.cells * orientations > MAX_POSES:
        raise TooLargeError("hand poses (grid cells x orientations)", grid.cells * orientations, MAX_POSES)


def hand_reach(model: ArmModel) -> float:
    """Largest distance [m] of the hand point from the shoulder point: wrist reach plus wrist-to-hand length."""
    geometry = require_srs(model)
    fk = forward_kinematics(model, np.zeros((1, model.dof)))
    wrist_to_hand = float(np.linalg.norm(fk.hand[0] - fk.wrist[0]))
    return geometry.max_reach + wrist_to_hand


def default_grid(model: ArmModel, points: int = DEFAULT_POINTS) -> Grid:
    """A cube of ``points``^3 cells centred on the shoulder, half-width :func:`hand_reach` (``points`` odd)."""
    if points < 1 or points % 2 == 0:
        raise InvalidInputError(f"default grid points per axis must be odd and positive, got {points}")
    centre = require_srs(model).shoulder
    half = hand_reach(model)
    axes = [np.linspace(c - half, c + half, points) if points > 1 else np.array([c]) for c in centre]
    return Grid(*axes)
