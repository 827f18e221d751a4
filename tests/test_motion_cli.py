"""swivel axis / swivel centre on real files: the table, --json (the API's answer), --plot, and one-line errors."""

import json

import numpy as np
import pytest

from swivel.cli import main
from swivel.motion import synthetic_trial, write_markers
from tests.motion_helpers import angle_between

CLUSTERS = ["--proximal", "P1,P2,P3,P4", "--distal", "D1,D2,D3,D4"]


@pytest.fixture(scope="module")
def trial_file(tmp_path_factory):
    trial = synthetic_trial("hinge", frames=400, noise=1e-4, suspended=True, seed=7)
    path = tmp_path_factory.mktemp("motion") / "hinge.c3d"
    write_markers(path, trial.markers, units="mm")
    return trial, path


def test_axis_table_json_and_plot(trial_file, tmp_path, capsys):
    trial, path = trial_file
    plot = tmp_path / "axis.png"
    assert main(["axis", str(path), *CLUSTERS, "--plot", str(plot), "--half-width", "40", "--degrees"]) == 0
    out = capsys.readouterr().out
    assert "sara axis, hinge.c3d: frames 21-380 (360) at 100 Hz" in out and "d_eff" in out and "A (y = +h)" in out
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and plot.stat().st_size > 20_000
    assert main(["axis", str(path), *CLUSTERS, "--json"]) == 0
    answer = json.loads(capsys.readouterr().out)
    assert answer["units"] == "mm" and answer["dispersion"]["d_eff"] < 0.1
    used = slice(answer["frames_used"]["first"] - 1, answer["frames_used"]["last"])
    errors = angle_between(np.array(answer["axis_lab"]["directions"]), trial.truth.direction_lab[used])
    assert errors.max() < np.radians(0.2)


def test_centre_and_helical_methods(trial_file, capsys):
    _, path = trial_file
    assert main(["centre", str(path), *CLUSTERS, "--method", "sara"]) == 0
    assert "hinge-like: no unique centre" in capsys.readouterr().out
    assert main(["axis", str(path), *CLUSTERS, "--method", "fha", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["method"] == "fha"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--proximal", "P1,P2", "--distal", "D1,D2,D3"], "at least 3 marker names"),
        (["--proximal", "P1,P2,P3", "--distal", "D1,D2,X9"], "X9 not in the trial"),
        ([*CLUSTERS, "--plot", "axis.gif"], "--plot must end in .png or .svg"),
        ([*CLUSTERS, "--cutoff", "80"], "cutoff must lie"),
    ],
)
def test_errors_are_one_line_and_exit_2(trial_file, capsys, argv, message):
    _, path = trial_file
    assert main(["axis", str(path), *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("swivel: error: ") and message in err and err.count("\n") == 1


def test_a_file_that_is_not_markers(tmp_path, capsys):
    path = tmp_path / "notes.txt"
    path.write_text("hello")
    assert main(["centre", str(path), *CLUSTERS]) == 2
    assert "not a C3D, TRC or Vicon CSV" in capsys.readouterr().err
