"""``swivel ik --method ipopt|mink``: numeric IK from the command line (same core as POST /v1/ik/numeric)."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from swivel.cli_io import angle_in, angle_out, table
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import chain_from_model
from swivel.solvers.numeric.result import check_converged
from swivel.solvers.numeric.solve import NumericIKInput, solve_numeric


def ik_numeric(args: argparse.Namespace, model: ArmModel, transform_hand_to_world: FloatArray) -> int:
    """Solve and print (a table, or JSON with ``--json``); errors raise SwivelError (one line, exit 2)."""
    phi = None if args.phi is None else float(angle_in([args.phi], args.degrees)[0])
    q0 = None if args.q0 is None else angle_in(args.q0, args.degrees)
    result = solve_numeric(
        chain_from_model(model),
        transform_hand_to_world,
        NumericIKInput(method=args.method, q0=q0, phi=phi, max_time=args.max_time, all_solutions=args.all),
    )
    check_converged(result)
    solutions: list[dict[str, Any]] = [
        {
            "q": angle_out(s.q, args.degrees),
            "phi": None if s.phi is None else angle_out(np.array([s.phi]), args.degrees)[0],
            "within_limits": s.within_limits,
            "position_error": s.position_error,
            "orientation_error": s.orientation_error,
            "status": s.status,
            "iterations": s.iterations,
        }
        for s in result.solutions
    ]
    if args.json:
        print(json.dumps({"method": result.method, "solutions": solutions, "elapsed": result.elapsed}))
        return 0
    unit = "deg" if args.degrees else "rad"
    header = [*(f"{n} [{unit}]" for n in model.joint_names), f"phi [{unit}]", "pos err [m]", "rot err [rad]", "status"]
    rows = [
        [
            *(f"{v:.4f}" for v in s["q"]),
            "-" if s["phi"] is None else f"{s['phi']:.4f}",
            f"{s['position_error']:.1e}",
            f"{s['orientation_error']:.1e}",
            str(s["status"]),
        ]
        for s in solutions
    ]
    print(f"method: {result.method} ({result.starts_tried} start(s), {result.elapsed * 1e3:.1f} ms)")
    print(table(header, rows))
    return 0
