"""``swivel ik --method ipopt|mink``: in-process through ``swivel.cli.main`` (tests/conftest.py's ``run_cli``), and the
errors also as a real subprocess."""

import json

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.models.franka import FRANKA_PANDA_SPEC
from swivel.solvers.numeric.chain import pose_errors
from tests.conftest import run_cli as swivel


@pytest.mark.parametrize("method", ["ipopt", "mink"])
def test_numeric_ik_json_round_trip(method):
    model = load_model(FRANKA_PANDA_SPEC)
    q = np.array([0.2, -0.3, 0.1, -2.0, 0.2, 1.9, 0.4])
    pose = forward_kinematics(model, q).pose[0]
    flat = [str(v) for v in pose.ravel()]
    q0 = [str(v) for v in np.degrees(q + 0.1)]
    result = swivel(
        "ik", "--model", json.dumps(FRANKA_PANDA_SPEC), "--matrix", *flat, "--method", method, "--json",
        "--degrees", "--q0", *q0,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["method"] == method
    solution = np.radians(out["solutions"][0]["q"])
    position, orientation = pose_errors(forward_kinematics(model, solution).pose[0], pose)
    assert position <= 1e-6 and orientation <= 1e-6


def test_numeric_ik_errors_are_one_line():
    # --max-time 10: every start runs even on a busy machine (at the 1 s default the message says max_time instead)
    result = swivel("ik", "--model", "kuka-iiwa14", "--position", "2", "0", "0.4", "--quaternion", "1", "0", "0", "0",
                    "--method", "ipopt", "--max-time", "10")  # fmt: skip
    assert result.returncode == 2
    assert result.stderr.startswith("swivel: error: ipopt found no solution") and result.stderr.count("\n") == 1
    result = swivel("ik", "--model", "kuka-iiwa14", "--position", "0.5", "0", "0.4", "--quaternion", "1", "0", "0",
                    "0", "--method", "mink", "--q0", "0", "0", process=True)  # fmt: skip
    assert result.returncode == 2 and "q0 must have 7 values" in result.stderr


def test_closed_form_stays_the_default():
    result = swivel("ik", "--model", "kuka-iiwa14", "--position", "0.5", "0.1", "0.5", "--quaternion", "0", "1", "0",
                    "0", "--json")  # fmt: skip
    assert result.returncode == 0 and "feasible_phi" in json.loads(result.stdout)
