"""Shared checks of the motion tests: line-to-line errors that do not lose digits near zero."""

from __future__ import annotations

import numpy as np


def angle_between(a, b):
    """Unsigned angle [rad] between the lines of directions a and b (sign-free), per row; atan2, not arccos."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    cross = np.linalg.norm(np.cross(a, b), axis=-1)
    dot = np.abs(np.einsum("...i,...i->...", a, b))
    return np.arctan2(cross, dot)


def point_line_distance(points, line_points, line_directions):
    """Distance [m] of each point to its line (unit or not), per row."""
    n = np.atleast_2d(line_directions) / np.linalg.norm(np.atleast_2d(line_directions), axis=-1, keepdims=True)
    offset = np.atleast_2d(points) - np.atleast_2d(line_points)
    return np.linalg.norm(offset - np.einsum("...i,...i->...", offset, n)[..., None] * n, axis=-1)


def axis_errors(analysis, truth):
    """Max direction error [rad] and max distance [m] of the estimated lab axis to the true lab axis."""
    angle = angle_between(analysis.direction_lab, truth.direction_lab[analysis.prepared.frames]).max()
    distance = point_line_distance(
        analysis.point_lab, truth.point_lab[analysis.prepared.frames], truth.direction_lab[analysis.prepared.frames]
    ).max()
    return float(angle), float(distance)
