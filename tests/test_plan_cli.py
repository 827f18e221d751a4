"""``swivel plan`` (swivel.plan_cli): spec files in, CSV / .mot / JSON / plots out, one-line errors."""

import json

import numpy as np
import pytest

from swivel import load_model
from tests.test_cli import swivel


def _plan_spec(tmp_path, **changes):
    from swivel.api.trajectory_schemas import JointTrajectoryRequest

    spec = {"type": "joint", **JointTrajectoryRequest.model_config["json_schema_extra"]["examples"][0], **changes}
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(spec))
    return spec, path


def test_plan_exports_csv_mot_json_and_plot(tmp_path):
    spec, path = _plan_spec(tmp_path)
    csv_out, mot_out, json_out, png = (tmp_path / name for name in ("t.csv", "t.mot", "t.json", "t.png"))
    swivel("plan", str(path), "-o", str(csv_out), "--plot", str(png))
    swivel("plan", str(path), "-o", str(mot_out))
    swivel("plan", str(path), "--format", "json", "-o", str(json_out))
    body = json.loads(json_out.read_text())
    names = load_model("kuka-iiwa14").joint_names
    csv_lines = csv_out.read_text().splitlines()
    assert csv_lines[0] == ",".join(["time", *names])
    assert len(csv_lines) - 1 == len(body["samples"]["t"])
    np.testing.assert_allclose([float(v) for v in csv_lines[-1].split(",")[1:]], spec["waypoints"][-1], atol=1e-9)
    mot = mot_out.read_text().splitlines()
    assert "inDegrees=yes" in mot and mot[mot.index("endheader") + 1] == "\t".join(["time", *names])
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"type": "circle"}, '"type": "joint" or "cartesian"'),
        ({"waypoints": [[0] * 7]}, "invalid spec: waypoints"),
        ({"waypoints": [[0] * 7, [9] + [0] * 6]}, "waypoint 1: joint 1 (A1)"),
    ],
)
def test_plan_bad_spec_is_one_line_and_exit_2(tmp_path, changes, message):
    _, path = _plan_spec(tmp_path, **changes)
    result = swivel("plan", str(path), "-o", str(tmp_path / "out.csv"), check=False)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and message in result.stderr


def test_plan_duration_stretches_and_a_too_short_one_says_the_minimum(tmp_path):
    _, path = _plan_spec(tmp_path)
    fastest = json.loads(swivel("plan", str(path), "--format", "json").stdout)
    slow = json.loads(swivel("plan", str(path), "--format", "json", "--duration", "4.0").stdout)
    assert slow["duration"] == pytest.approx(4.0, abs=1e-9)
    assert slow["minimum_duration"] == pytest.approx(fastest["duration"])
    result = swivel("plan", str(path), "--format", "json", "--duration", "0.5", check=False)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and f"shorter than the minimum {fastest['duration']:.6g} s" in result.stderr


def test_plan_cli_imports_the_use_case_not_the_routes_for_planning():
    import ast
    from pathlib import Path

    import swivel.plan_cli as plan_cli

    tree = ast.parse(Path(plan_cli.__file__).read_text())
    top_level = [node for node in tree.body if isinstance(node, ast.Import | ast.ImportFrom)]
    modules = {node.module for node in top_level if isinstance(node, ast.ImportFrom)}
    assert not any(m and m.startswith("swivel.api") for m in modules)
    command = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "cmd_plan")
    planned_with = {n.module for n in ast.walk(command) if isinstance(n, ast.ImportFrom)}
    assert "swivel.plan" in planned_with  # loaded when the command runs, so `swivel --help` stays fast
