"""What every ``swivel`` subcommand shares: its errors, reading JSON and models, angles in the user's units,
poses from flags, tables and writing files. Light to import (numpy and the core load on first use), so that
``swivel --help`` stays fast."""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from swivel.errors import SwivelError

if TYPE_CHECKING:
    import argparse

    from swivel.kinematics.model import ArmModel
    from swivel.kinematics.rotations import FloatArray


class CLIError(SwivelError):
    """A user error to report in one line (exit status 2)."""


class NoSolution(Exception):
    """Nothing solves (exit status 1): the reason, in the user's units."""


def read_json(text_or_path: str, what: str) -> Any:
    """Inline JSON (starting with ``{`` or ``[``) or the JSON in a file; ``what`` names it in errors."""
    try:
        if text_or_path.lstrip().startswith(("{", "[")):
            return json.loads(text_or_path)
        return json.loads(Path(text_or_path).read_text())
    except OSError as exc:
        raise CLIError(f"cannot read {what} file {text_or_path!r}: {exc.strerror}") from exc
    except json.JSONDecodeError as exc:
        raise CLIError(f"{what} is not valid JSON: {exc}") from exc


def model_from_spec(spec: str) -> ArmModel:
    """A built-in id, a JSON model file or inline JSON as a model."""
    from swivel.models import BUILTIN_MODEL_IDS, load_model

    if spec in BUILTIN_MODEL_IDS or not (spec.lstrip().startswith("{") or Path(spec).suffix == ".json"):
        return load_model(spec)
    return load_model(read_json(spec, "model"))


def angle_in(values: Sequence[float], degrees: bool) -> FloatArray:
    """Angles from the command line in radians."""
    import numpy as np

    array = np.asarray(values, dtype=float)
    return np.radians(array) if degrees else array


def angle_out(values: FloatArray, degrees: bool) -> list[float]:
    """Angles [rad] in the user's unit, as floats."""
    import numpy as np

    return [float(v) for v in (np.degrees(values) if degrees else np.asarray(values))]


def scalar_out(value: float | None, degrees: bool) -> float | None:
    """One angle [rad] (or None) in the user's unit."""
    import numpy as np

    return None if value is None else (float(np.degrees(value)) if degrees else float(value))


def phi_in(value: float, degrees: bool) -> float:
    """A swivel angle from the command line [rad]: at most 1000 rad in size (else a unit mistake)."""
    import numpy as np

    from swivel.kinematics.model import MAX_ANGLE

    phi = float(angle_in([value], degrees)[0])
    if not np.isfinite(phi) or abs(phi) > MAX_ANGLE:
        limit = f"{np.degrees(MAX_ANGLE):.6g} deg" if degrees else f"{MAX_ANGLE:g} rad"
        raise CLIError(f"--phi must be finite and at most {limit} in size, got {value:g}")
    return phi


def _pose_from_file(path: str) -> FloatArray:
    from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
    from swivel.kinematics.pose import pose_from_matrix, pose_from_position_quaternion

    data = read_json(path, "pose")
    if isinstance(data, dict) and "pose" in data:
        data = data["pose"]
    if isinstance(data, dict) and "matrix" in data:
        return pose_from_matrix(data["matrix"])
    if isinstance(data, dict) and "position" in data and "quaternion" in data:
        return pose_from_position_quaternion(data["position"], data["quaternion"])
    if isinstance(data, dict) and {"position", "palm_normal", "fingers"} <= set(data):
        return pose_from_hand_vectors(data["position"], data["palm_normal"], data["fingers"])
    raise CLIError(
        'pose file must hold {"matrix": 4x4}, {"position": [3], "quaternion": [4]} or '
        '{"position": [3], "palm_normal": [3], "fingers": [3]}'
    )


def pose_from_args(args: argparse.Namespace) -> FloatArray:
    """The hand pose (4, 4) [m] given one way: --position/--quaternion, --position/--palm-normal/--fingers,
    --matrix or --pose-file."""
    import numpy as np

    from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
    from swivel.kinematics.pose import pose_from_matrix, pose_from_position_quaternion

    anatomical = args.palm_normal is not None or args.fingers is not None
    given = [
        args.pose_file is not None,
        args.matrix is not None,
        args.position is not None or args.quaternion is not None or anatomical,
    ]
    if sum(given) > 1 or (anatomical and args.quaternion is not None):
        raise CLIError(
            "give the pose one way only: --position/--quaternion, --position/--palm-normal/--fingers, --matrix, "
            "or --pose-file"
        )
    if args.pose_file:
        return _pose_from_file(args.pose_file)
    if args.matrix is not None:
        return pose_from_matrix(np.asarray(args.matrix, dtype=float).reshape(4, 4))
    if args.position is not None and args.quaternion is not None:
        return pose_from_position_quaternion(args.position, args.quaternion)
    if args.position is not None and args.palm_normal is not None and args.fingers is not None:
        return pose_from_hand_vectors(args.position, args.palm_normal, args.fingers)
    raise CLIError(
        "give the pose as --position and --quaternion, --position --palm-normal --fingers, --matrix, or --pose-file"
    )


def table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Right-aligned columns."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(header, widths, strict=True))]
    lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths, strict=True)) for row in rows]
    return "\n".join(lines)


def write(target: str | None, data: bytes) -> None:
    """``data`` to the file ``target``, or to stdout when it is None or ``-``."""
    if target is None or target == "-":
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return
    try:
        Path(target).write_bytes(data)
    except OSError as exc:
        raise CLIError(f"cannot write {target}: {exc.strerror}") from exc


def plot_format(path: str, default: str = "png") -> str:
    """The image format of a ``--plot`` file from its suffix: png or svg (no suffix: ``default``)."""
    from swivel.plots import PLOT_MEDIA_TYPES

    image_format = Path(path).suffix.lstrip(".").lower() or default
    if image_format not in PLOT_MEDIA_TYPES:
        raise CLIError(f"--plot must end in .png or .svg, got {Path(path).name!r}")
    return image_format
