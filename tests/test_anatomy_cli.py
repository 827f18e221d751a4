"""``swivel fk --anatomical``, ``swivel export-osim`` and ``swivel plan --format trc | --coordinates mobl-arms``
(in-process: ``swivel.cli.main`` is the console script's entry point)."""

import json
from pathlib import Path

import numpy as np
import pytest

from swivel import load_model
from swivel.anatomy import MOBL_NAMES, anatomical_angles
from swivel.cli import main
from swivel.osim import MARKER_NAMES, marker_trajectories, osim_model
from swivel.osim.motion import read_mot
from tests.osim_worker import ask

EXAMPLES = Path(__file__).resolve().parent.parent / "docs" / "examples"
Q_DEG = ["10", "80", "20", "40", "45", "10", "0"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_fk_anatomical_table_and_json(capsys):
    code, out, _ = run(capsys, "fk", "--degrees", "--q", *Q_DEG, "--anatomical")
    assert code == 0 and "anatomical angles (left arm" in out
    # The anatomical arms' joints are the ISB angles (plane of elevation = theta1 = 10 deg).
    assert any(line.split()[:2] == ["plane_of_elevation", "10.000000"] for line in out.splitlines())
    _, out, _ = run(capsys, "fk", "--degrees", "--q", *Q_DEG, "--anatomical", "--json")
    anatomical = json.loads(out)["anatomical"]
    expected = anatomical_angles(load_model("human-arm-left"), np.radians([float(v) for v in Q_DEG]))
    np.testing.assert_allclose(list(anatomical["mobl_arms"].values()), np.degrees(expected.mobl_arms[0]), atol=1e-9)
    code, _, err = run(capsys, "fk", "--model", "kuka-iiwa14", "--q", *["0"] * 7, "--anatomical")
    assert code == 2 and err.startswith("swivel: error: anatomical angles need the arm's side")
    assert run(capsys, "fk", "--model", "kuka-iiwa14", "--q", *["0"] * 7, "--anatomical", "--side", "left")[0] == 0


def test_export_osim_to_a_file_and_to_stdout(capsys, tmp_path):
    target = tmp_path / "arm.osim"
    code, _, err = run(capsys, "export-osim", "human-arm-right", "-o", str(target))
    assert code == 0 and "human-arm-right" in err
    assert target.read_text() == osim_model(load_model("human-arm-right"))
    spec = json.dumps({"id": "human-arm-left", "height": 1.62})
    code, out, _ = run(capsys, "export-osim", spec, "--clamped")
    assert code == 0 and out == osim_model(load_model({"id": "human-arm-left", "height": 1.62}), clamped=True)
    assert run(capsys, "export-osim", "nope")[2].startswith("swivel: error: unknown model")
    assert "needs --motion" in run(capsys, "export-osim", "kuka-iiwa14", "--format", "trc")[2]


def test_plan_writes_mobl_columns_and_trc_markers(capsys, tmp_path):
    spec = str(EXAMPLES / "reach-line.json")
    mot, mobl, trc = tmp_path / "reach.mot", tmp_path / "reach-mobl.mot", tmp_path / "reach.trc"
    assert run(capsys, "plan", spec, "-o", str(mot), "--quiet")[0] == 0
    assert run(capsys, "plan", spec, "-o", str(mobl), "--coordinates", "mobl-arms", "--quiet")[0] == 0
    assert run(capsys, "plan", spec, "-o", str(trc), "--quiet")[0] == 0
    arm = load_model("human-arm-left")
    t, q = read_mot(mot.read_text(), arm.joint_names)
    t_mobl, coordinates = read_mot(mobl.read_text(), MOBL_NAMES)
    np.testing.assert_allclose(t_mobl, t)
    expected = anatomical_angles(arm, q).mobl_arms
    np.testing.assert_allclose(np.angle(np.exp(1j * (coordinates - expected))), 0, atol=1e-9)
    # The same motion's .trc through the exported model in OpenSim and back: .mot -> trc via export-osim agrees.
    from_mot = tmp_path / "from-mot.trc"
    assert (
        run(capsys, "export-osim", "human-arm-left", "--format", "trc", "--motion", str(mot), "-o", str(from_mot))[0]
        == 0
    )
    rows = [line.split("\t") for line in trc.read_text().splitlines()[6:] if line]
    rows_from_mot = [line.split("\t") for line in from_mot.read_text().splitlines()[6:] if line]
    np.testing.assert_allclose(np.array(rows_from_mot, float), np.array(rows, float), atol=1e-9)
    markers = np.array(rows, float)[:, 2:].reshape(len(rows), 6, 3)
    np.testing.assert_allclose(markers, marker_trajectories(arm, q), atol=1e-9)
    code, _, err = run(capsys, "plan", spec, "--format", "json", "--coordinates", "mobl-arms")
    assert code == 2 and "--coordinates mobl-arms applies to" in err


def test_an_exported_robot_model_opens_in_opensim(capsys, tmp_path):
    model_path = tmp_path / "iiwa.osim"
    assert run(capsys, "export-osim", "kuka-iiwa14", "-o", str(model_path))[0] == 0
    arm = load_model("kuka-iiwa14")
    q = np.random.default_rng(8).uniform(arm.lower, arm.upper, size=(4, 7))
    answer = ask("markers", {"osim": str(model_path), "q": q.tolist(), "markers": MARKER_NAMES}, tmp_path)
    np.testing.assert_allclose(answer["markers"], marker_trajectories(arm, q), atol=1e-9)


@pytest.mark.parametrize("text", ["no header\n1 2 3\n", "x\nendheader\nt\ta\n", "x\nendheader\ntime\tA1\n0\tnan\n"])
def test_bad_motion_files_are_one_line_errors(capsys, tmp_path, text):
    path = tmp_path / "bad.mot"
    path.write_text(text)
    code, _, err = run(capsys, "export-osim", "kuka-iiwa14", "--format", "trc", "--motion", str(path))
    assert code == 2 and err.startswith("swivel: error: ") and err.count("\n") == 1
