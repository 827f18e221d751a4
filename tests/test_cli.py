"""The ``swivel`` command line: in-process through ``swivel.cli.main`` (the console script's entry point), and as a
real subprocess where the test is about the process (its exit code, stdout and stderr)."""

import json

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from tests.conftest import run_cli


def swivel(*args, check=True, process=False):
    result = run_cli(*args, process=process)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def test_models_table_and_json():
    assert "human-arm-left" in swivel("models", process=True).stdout
    ids = [m["id"] for m in json.loads(swivel("models", "--json").stdout)]
    assert ids == ["human-arm-left", "human-arm-right", "human-arm-seed", "kuka-iiwa7", "kuka-iiwa14"]


def test_fk_in_degrees():
    args = ("fk", "--model", "human-arm-seed", "--q", "90", "90", "90", "90", "90", "90", "90", "--degrees", "--json")
    out = json.loads(swivel(*args).stdout)
    srs = load_model("human-arm-seed").srs
    tool = load_model("human-arm-seed").tool[2, 3]
    np.testing.assert_allclose(out["pose"]["matrix"][0][3], srs.forearm, atol=1e-12)  # test case B: (l2, l1, -l3)
    np.testing.assert_allclose(out["points"]["hand"], [srs.forearm, srs.upper_arm, -tool], atol=1e-12)
    assert "phi:" in swivel("fk", "--q", "0", "1", "0", "1", "0", "0", "0").stdout


def test_ik_roundtrip_with_pose_file(tmp_path):
    q = np.array([0.3, 1.1, 0.4, 1.3, 0.2, 0.3, 0.1])
    fk = forward_kinematics(load_model("human-arm-left"), q)
    pose_file = tmp_path / "pose.json"
    pose_file.write_text(json.dumps({"matrix": fk.pose[0].tolist()}))
    out = json.loads(swivel("ik", "--pose-file", str(pose_file), "--phi", str(fk.phi[0]), "--json").stdout)
    assert any(np.allclose(s["q"], q, atol=1e-9) for s in out["solutions"])
    table = swivel("ik", "--pose-file", str(pose_file), "--phi", str(np.degrees(fk.phi[0])), "--degrees").stdout
    assert "elbow_flexion [deg]" in table and f"{np.degrees(q[3]):.4f}" in table


def test_ik_by_position_and_quaternion_all_branches():
    out = json.loads(
        swivel(
            "ik",
            "--model",
            "kuka-iiwa14",
            "--position",
            "0.5",
            "0.1",
            "0.6",
            "--quaternion",
            "0",
            "1",
            "0",
            "0",
            "--phi",
            "0.3",
            "--all",
            "--json",
        ).stdout
    )
    assert len(out["solutions"]) == 8 and all(s["position_error"] < 1e-9 for s in out["solutions"])


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["fk", "--model", "nope", "--q", *["0"] * 7], "unknown model"),
        (["ik", "--position", "3", "0", "0", "--quaternion", "1", "0", "0", "0", "--phi", "0"], "out of reach"),
        (["ik", "--position", "0.3", "0", "0", "--quaternion", "1", "1", "0", "0", "--phi", "0"], "unit quaternion"),
        (["ik", "--phi", "0"], "give the pose"),
        (["ik", "--matrix", *["0"] * 16, "--position", "0", "0", "0", "--phi", "0"], "one way only"),
        (["ik", "--pose-file", "/nonexistent.json", "--phi", "0"], "cannot read"),
        (["fk", "--model", "{not json", "--q", *["0"] * 7], "not valid JSON"),
    ],
)
def test_errors_are_one_line_and_nonzero(args, fragment):
    result = swivel(*args, check=False)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("swivel: error:") and fragment in lines[0], result.stderr


def test_ik_without_phi_optimises(tmp_path):
    q = np.array([0.3, 1.1, 0.4, 1.3, 0.2, 0.3, 0.1])
    fk = forward_kinematics(load_model("human-arm-left"), q)
    pose_file = tmp_path / "pose.json"
    pose_file.write_text(json.dumps({"pose": {"matrix": fk.pose[0].tolist()}}))
    out = json.loads(swivel("ik", "--pose-file", str(pose_file), "--json").stdout)
    assert out["solutions"][0]["within_limits"] and len(out["feasible_phi"]) == 8
    closest = json.loads(
        swivel(
            "ik", "--pose-file", str(pose_file), "--objective", "closest_q", "--q-ref", *map(str, q), "--json"
        ).stdout
    )
    np.testing.assert_allclose(closest["solutions"][0]["q"], q, atol=1e-6)
    table = swivel("ik", "--pose-file", str(pose_file), "--degrees", "--objective", "natural").stdout
    assert "objective: natural" in table and "feasible phi [deg]" in table
    result = swivel("ik", "--pose-file", str(pose_file), "--objective", "closest_phi", check=False)
    assert result.returncode == 2 and "--prefer-phi" in result.stderr


def test_sweep_writes_a_plot(tmp_path):
    plot = tmp_path / "sweep.png"
    out = swivel(
        "sweep",
        "--model",
        "kuka-iiwa14",
        "--position",
        "0.5",
        "0.1",
        "0.5",
        "--quaternion",
        "0",
        "1",
        "0",
        "0",
        "--plot",
        str(plot),
    )
    assert "feasible phi" in out.stdout and plot.read_bytes()[:4] == b"\x89PNG"
    data = json.loads(
        swivel(
            "sweep",
            "--position",
            "0.3",
            "0.1",
            "-0.1",
            "--quaternion",
            "1",
            "0",
            "0",
            "0",
            "--degrees",
            "--step",
            "10",
            "--json",
        ).stdout
    )
    assert len(data["phi"]) == 36 and len(data["branches"]) == 8
    bad = swivel(
        "sweep",
        "--position",
        "0.3",
        "0",
        "0",
        "--quaternion",
        "1",
        "0",
        "0",
        "0",
        "--plot",
        str(tmp_path / "x.gif"),
        check=False,
    )
    assert bad.returncode == 2 and ".png or .svg" in bad.stderr


TYPING = [
    "--position",
    "0.3529",
    "-0.1284",
    "-0.3272",
    "--palm-normal",
    "0",
    "0",
    "-1",
    "--fingers",
    "0.9397",
    "-0.342",
    "0",
]


def test_anatomical_pose_input_and_no_solution_exit_1_in_degrees():
    out = swivel("ik", "--model", "human-arm-left", *TYPING, "--json")
    solutions = json.loads(out.stdout)["solutions"]
    assert solutions and solutions[0]["within_limits"]
    wrapped = swivel("ik", "--model", "human-arm-left", "--degrees", *TYPING, "--phi", "400", check=False, process=True)
    assert wrapped.returncode == 1
    assert "wrapped to 40 deg" in wrapped.stdout
    line = wrapped.stderr.strip()
    assert line.startswith("swivel: no solution:") and "\n" not in line
    assert "at phi = 40 deg" in line and "deg" in line.split("breaks")[1] and "feasible phi [deg]" in line


def test_phi_bound_and_bad_hand_vectors_are_errors():
    too_big = swivel("ik", "--model", "human-arm-left", *TYPING, "--phi", "1e6", check=False, process=True)
    assert too_big.returncode == 2 and "at most 1000 rad" in too_big.stderr
    skew = [*TYPING[:8], "--fingers", "0.9397", "-0.342", "0.5"]
    bad = swivel("ik", "--model", "human-arm-left", *skew, "--phi", "0", check=False)
    assert bad.returncode == 2 and "fingers must be a unit vector" in bad.stderr


def test_fk_says_which_joint_is_outside_in_the_users_units():
    out = swivel("fk", "--model", "human-arm-left", "--degrees", "--q", "0", "0", "0", "90", "90", "0", "0")
    assert "forearm_pronation = 90 outside [-80, 80] deg" in out.stdout
    data = json.loads(swivel("fk", "--q", "10", "80", "0", "0", "0", "0", "0", "--json").stdout)
    assert not data["within_limits"] and [v["name"] for v in data["outside"]][:2] == [
        "shoulder_plane",
        "shoulder_elevation",
    ]
