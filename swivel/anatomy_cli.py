"""The CLI's anatomy and OpenSim parts: ``swivel fk --anatomical``, ``swivel export-osim``, and the MoBL-ARMS
columns and .trc markers of ``swivel plan`` (same core as POST /v1/joint-angles and /v1/models/.../osim)."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Any

import numpy as np

from swivel.anatomy import ISB_NAMES, MOBL_NAMES, AnatomicalAngles, anatomical_angles
from swivel.cli_io import CLIError, model_from_spec, write
from swivel.errors import InvalidInputError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.osim import osim_model, to_trc
from swivel.osim.motion import read_mot
from swivel.trajectories.samples import Samples

COORDINATE_SETS = ("model", "mobl-arms")


def angles_out(angles: AnatomicalAngles, degrees: bool) -> dict[str, Any]:
    """The first configuration's angles as JSON-ready data, in degrees or radians."""
    scale = np.degrees if degrees else np.asarray
    flags = (angles.shoulder_gimbal[0], angles.elbow_straight[0], angles.wrist_gimbal[0])
    return {
        "side": angles.side,
        "isb": dict(zip(ISB_NAMES, scale(angles.isb[0]).tolist(), strict=True)),
        "mobl_arms": dict(zip(MOBL_NAMES, scale(angles.mobl_arms[0]).tolist(), strict=True)),
        "singular": [n for n, f in zip(("shoulder", "elbow", "wrist"), flags, strict=True) if f],
    }


def print_anatomical(out: dict[str, Any], degrees: bool) -> None:
    """The ``swivel fk --anatomical`` table: ISB angles beside the MoBL-ARMS coordinates."""
    unit = "deg" if degrees else "rad"
    print(f"anatomical angles ({out['side']} arm, ISB = Wu et al. 2005; MoBL-ARMS coordinates) [{unit}]:")
    width = max(len(n) for n in ISB_NAMES)
    for (isb_name, isb_value), (mobl_name, mobl_value) in zip(
        out["isb"].items(), out["mobl_arms"].items(), strict=True
    ):
        print(f"  {isb_name:>{width}} {isb_value:11.6f}    {mobl_name:>13} {mobl_value:11.6f}")
    if out["singular"]:
        print(f"  degenerate: {', '.join(out['singular'])} (see docs/opensim.md)")


def fk_anatomical(model: ArmModel, q: FloatArray, side: str | None, degrees: bool) -> dict[str, Any]:
    """The anatomical angles of ``swivel fk --anatomical``."""
    return angles_out(anatomical_angles(model, q, side), degrees)


def export_osim(model: ArmModel, out_format: str, motion: str | None, name: str, clamped: bool = False) -> bytes:
    """``swivel export-osim``: the .osim model, or (``trc``) the markers of a motion file's configurations."""
    if out_format == "osim":
        if motion is not None:
            raise InvalidInputError("--motion applies to --format trc")
        return osim_model(model, clamped=clamped).encode()
    if motion is None:
        raise InvalidInputError("--format trc needs --motion FILE.mot (the model's joint columns)")
    t, q = read_mot(motion, model.joint_names)
    return to_trc(model, t, q, name=name).encode()


def plan_columns(model: ArmModel, samples: Samples, coordinates: str) -> tuple[list[str], Samples]:
    """Column names and samples of ``swivel plan``: the model's joints, or the MoBL-ARMS coordinates."""
    if coordinates == "model":
        return model.joint_names, samples
    mobl = anatomical_angles(model, samples.q).mobl_arms
    return list(MOBL_NAMES), dataclasses.replace(samples, q=np.unwrap(mobl, axis=0))


def plan_trc(model: ArmModel, samples: Samples, name: str) -> str:
    """``swivel plan --format trc``: the FK points of every sample as OpenSim markers."""
    return to_trc(model, samples.t, samples.q, name=name)


def cmd_export_osim(args: argparse.Namespace) -> int:
    """``swivel export-osim``: the model as .osim, or a motion as TRC markers."""
    model = model_from_spec(args.model)
    motion = None
    if args.motion is not None:
        try:
            motion = Path(args.motion).read_text()
        except OSError as exc:
            raise CLIError(f"cannot read motion file {args.motion!r}: {exc.strerror}") from exc
    write(args.output, export_osim(model, args.format, motion, Path(args.output or "motion.trc").name, args.clamped))
    if args.output:
        print(f"{args.format} of {model.id or model.name} -> {args.output}", file=sys.stderr)
    return 0
