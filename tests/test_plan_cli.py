"""``swivel plan`` (swivel.plan_cli): spec files in, CSV / .mot / JSON / plots out, one-line errors."""

import copy
import json

import numpy as np
import pytest

from swivel import load_model
from tests.test_cli import swivel


def _example(kind):
    from swivel.api.trajectory_schemas import CartesianTrajectoryRequest, JointTrajectoryRequest

    schema = JointTrajectoryRequest if kind == "joint" else CartesianTrajectoryRequest
    return copy.deepcopy(schema.model_config["json_schema_extra"]["examples"][0])


def _plan_spec(tmp_path, kind="joint", **changes):
    spec = {"type": kind, **_example(kind), **changes}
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


@pytest.mark.parametrize("text", ['{"type": "circle", "model": "kuka-iiwa14"}', "[1, 2]", '"joint"'])
def test_a_spec_of_no_known_type_is_one_line_and_exit_2(tmp_path, text):
    path = tmp_path / "spec.json"
    path.write_text(text)
    result = swivel("plan", str(path), "-o", str(tmp_path / "out.csv"), check=False)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and '"type": "joint" or "cartesian"' in result.stderr


def _without_none(value):
    """A JSON answer without its null fields (what ``swivel plan`` leaves out; null list items stay)."""
    if isinstance(value, dict):
        return {k: _without_none(v) for k, v in value.items() if v is not None}
    return value


@pytest.mark.parametrize(
    ("kind", "changes"),
    [
        ("joint", {"include": ["phi", "hand_pose"]}),
        ("cartesian", {}),
        ("cartesian", {"phi_policy": {"type": "max_margin"}}),
    ],
    ids=["joint", "cartesian", "cartesian-max-margin"],
)
def test_plan_json_is_the_http_answer(client, tmp_path, kind, changes):
    spec, path = _plan_spec(tmp_path, kind, **changes)
    body = {k: v for k, v in spec.items() if k != "type"}
    response = client.post(f"/v1/trajectories/{kind}", json=body)
    assert response.status_code == 200, response.text
    http = response.json()
    cli = json.loads(swivel("plan", str(path), "--format", "json").stdout)
    assert cli == _without_none(http)  # every number exactly equal (both are shortest round-trip floats)
    assert len(cli["samples"]["t"]) > 10 and ("branch" in cli) == (kind == "cartesian")
    if "include" in changes:
        assert len(cli["samples"]["phi"]) == len(cli["samples"]["hand_pose"]) == len(cli["samples"]["t"])


#: Bad specs (changes to an endpoint's example) that the endpoint refuses (422; 404 for an unknown model) and
#: ``swivel plan`` with one line on stderr and exit status 2, and what that line says.
BAD_SPECS = [
    ("joint", {"waypoints": [[0] * 7]}, "invalid spec: waypoints: expected 2 to 1000 items, got 1"),
    ("joint", {"waypoints": [[0] * 6, [0] * 7]}, "invalid spec: waypoints.0: expected 7 items, got 6"),
    ("joint", {"waypoints": [[0] * 7, [0, True] + [0] * 5]}, "waypoints.1.1: expected a number, got boolean"),
    ("joint", {"waypoints": [[0] * 7, ["0.1"] + [0] * 6]}, "waypoints.1.0: expected a number, got string"),
    ("joint", {"waypoints": [[0] * 7, [float("nan")] + [0] * 6]}, "waypoints.1.0: expected a finite number"),
    ("joint", {"speed": 3}, "invalid spec: speed: unknown field"),
    ("joint", {"limits": {"jerk": [50] * 7}}, "invalid spec: limits.acceleration: field required"),
    ("joint", {"limits": {"acceleration": [5] * 7, "jerk": [50] * 6 + [0]}}, "limits.jerk.6: must be greater than 0"),
    ("joint", {"optimise": "off"}, "invalid spec: optimise: expected a boolean, got string"),
    ("joint", {"sample_rate": 20_000}, "invalid spec: sample_rate: must be at most 10000"),
    ("joint", {"include": ["speed"]}, "invalid spec: include.0: expected one of phi, hand_pose"),
    ("joint", {"start": {"velocity": [0] * 8}}, "invalid spec: start.velocity: expected 7 items, got 8"),
    ("joint", {"model": 7}, "invalid spec: model: expected a model id or an object, got number"),
    ("joint", {"model": "no-such-arm"}, "no-such-arm"),
    ("joint", {"model": {"id": "kuka-iiwa14", "colour": "orange"}}, "invalid spec: model.colour: unknown field"),
    ("joint", {"model": {"id": "human-arm-left", "height": "1.8"}}, "model.height: expected a number, got string"),
    ("joint", {"model": {"dh_convention": "modified", "joints": [{"name": "j"}] * 6}}, "model.joints: expected 7"),
    ("joint", {"model": {"dh_convention": "dh", "joints": []}}, "model.dh_convention: expected modified or standard"),
    ("joint", {"waypoints": [[0] * 7, [9] + [0] * 6]}, "waypoint 1: joint 1 (A1)"),
    ("cartesian", {"poses": [{"position": [0.3, 0, 0.2]}] * 2}, "invalid spec: poses.0.quaternion: field required"),
    ("cartesian", {"poses": [{"matrix": [[1, 0, 0, 0]] * 3}] * 2}, "invalid spec: poses.0.matrix: expected 4 items"),
    ("cartesian", {"phi_policy": {"type": "fixed"}}, "invalid spec: phi_policy[fixed].phi: field required"),
    ("cartesian", {"phi_policy": {"type": "fixed", "phi": 2000}}, "phi_policy.phi: must be at most 1000"),
    ("cartesian", {"phi_policy": {"type": "spiral"}}, "invalid spec: phi_policy: expected an object with type"),
    ("cartesian", {"interpolation": "cubic"}, "invalid spec: interpolation: expected linear or none"),
    ("cartesian", {"cartesian_limits": {"speed": -1}}, "cartesian_limits.speed: must be greater than 0"),
    ("cartesian", {"q0": [0] * 3}, "invalid spec: q0: expected 7 items, got 3"),
]


@pytest.mark.parametrize(("kind", "changes", "message"), BAD_SPECS)
def test_a_bad_spec_is_refused_by_the_cli_in_one_line_and_by_the_endpoint(client, tmp_path, kind, changes, message):
    spec, path = _plan_spec(tmp_path, kind, **changes)
    result = swivel("plan", str(path), "-o", str(tmp_path / "out.csv"), check=False)
    assert result.returncode == 2, result.stdout
    assert result.stderr.count("\n") == 1 and message in result.stderr, result.stderr
    if "nan" not in json.dumps(changes).lower():  # JSON has no NaN: the HTTP client cannot send one
        body = {k: v for k, v in spec.items() if k != "type"}
        assert client.post(f"/v1/trajectories/{kind}", json=body).status_code in (404, 422)  # 404: unknown model


def test_the_documented_example_specs_are_read_by_the_cli():
    from pathlib import Path

    from swivel.plan import CartesianPlanInput, JointPlanInput
    from swivel.plan_spec import plan_input

    paths = sorted(Path(__file__).parent.parent.joinpath("docs", "examples").glob("*.json"))
    kinds = {type(plan_input(json.loads(p.read_text()))) for p in paths}
    assert kinds == {JointPlanInput, CartesianPlanInput}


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


def test_plan_loads_no_http_layer(tmp_path):
    # A fresh interpreter: planning from a spec loads neither the HTTP API nor its validation library.
    import subprocess
    import sys

    _, path = _plan_spec(tmp_path)
    code = (
        "import sys; from swivel.cli import main; "
        f"sys.argv = ['swivel', 'plan', {str(path)!r}, '-o', {str(tmp_path / 'out.csv')!r}]; main(); "
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('fastapi', 'pydantic', 'starlette') "
        "or m.startswith('swivel.api')))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=300)
    assert out.stdout.strip() == "[]", out.stdout
    assert (tmp_path / "out.csv").read_text().startswith("time,")
