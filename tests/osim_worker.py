"""OpenSim, run in a child process: ``python tests/osim_worker.py COMMAND request.json answer.json``.

``import opensim`` puts its own directory on LD_LIBRARY_PATH and loads its own libcasadi (3.7), after which
CasADi 3.8 (Swivel's numeric IK) no longer imports in that process or in any process it starts. So the tests
that ask OpenSim questions ask them here, in a process of their own, and compare the answers with Swivel's.

Commands (angles in radians, lengths in metres; see tests/test_osim.py):
    markers:  {"osim", "q": [[7]...], "markers": [names]} -> {"coordinates": [...], "markers", "hand_frame"}
    play:     {"osim", "mot", "markers"} -> {"in_degrees", "labels", "markers"}
    ik:       {"osim", "trc", "mot", "markers", "start", "end"} -> {"ok", "time", "labels", "q"}
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

osim: Any = None  # the opensim module, imported only in the child process (below)


def ask(command: str, request: dict[str, Any], directory: Path) -> dict[str, Any]:
    """Run ``command`` on ``request`` in a child process with OpenSim; its answer (raises on failure)."""
    request_path, answer_path = directory / f"{command}-request.json", directory / f"{command}-answer.json"
    request_path.write_text(json.dumps(request))
    done = subprocess.run(
        [sys.executable, str(Path(__file__).resolve()), command, str(request_path), str(answer_path)],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=directory,
    )
    if done.returncode != 0:
        raise RuntimeError(f"OpenSim worker failed ({command}):\n{done.stdout}\n{done.stderr}")
    answer: dict[str, Any] = json.loads(answer_path.read_text())
    return answer


def _set(model: Any, state: Any, q: list[float]) -> None:
    coordinates = model.getCoordinateSet()
    for i, value in enumerate(q):
        coordinates.get(i).setValue(state, float(value), False)
    model.realizePosition(state)


def _markers(model: Any, state: Any, names: list[str]) -> list[list[float]]:
    return [list(model.getMarkerSet().get(name).getLocationInGround(state).to_numpy()) for name in names]


def markers(request: dict[str, Any]) -> dict[str, Any]:
    model = osim.Model(request["osim"])
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    described = [
        {
            "name": coordinates.get(i).getName(),
            "range": [coordinates.get(i).getRangeMin(), coordinates.get(i).getRangeMax()],
            "default": coordinates.get(i).getDefaultValue(),
            "clamped": coordinates.get(i).getDefaultClamped(),
        }
        for i in range(coordinates.getSize())
    ]
    frame = osim.PhysicalOffsetFrame.safeDownCast(model.getBodySet().get("link7").getComponent("hand_frame"))
    points, frames = [], []
    for q in request["q"]:
        _set(model, state, q)
        points.append(_markers(model, state, request["markers"]))
        transform = frame.getTransformInGround(state)
        rotation = [[transform.R().get(i, j) for j in range(3)] for i in range(3)]
        frames.append({"rotation": rotation, "origin": list(transform.p().to_numpy())})
    return {"coordinates": described, "markers": points, "hand_frame": frames}


def play(request: dict[str, Any]) -> dict[str, Any]:
    model = osim.Model(request["osim"])
    state = model.initSystem()
    storage = osim.Storage(request["mot"])  # what the GUI's File > Load Motion reads
    in_degrees = storage.isInDegrees()
    model.getSimbodyEngine().convertDegreesToRadians(storage)
    labels = storage.getColumnLabels()
    points = []
    for k in range(storage.getSize()):
        row = storage.getStateVector(k).getData()
        _set(model, state, [row.get(i) for i in range(row.getSize())])
        points.append(_markers(model, state, request["markers"]))
    return {
        "in_degrees": in_degrees,
        "labels": [labels.get(i) for i in range(labels.getSize())],
        "markers": points,
    }


def ik(request: dict[str, Any]) -> dict[str, Any]:
    model = osim.Model(request["osim"])  # kept referenced while the tool runs: the tool does not own it
    tool = osim.InverseKinematicsTool()
    tool.setModel(model)
    tool.setMarkerDataFileName(request["trc"])
    tool.setStartTime(request["start"])
    tool.setEndTime(request["end"])
    tool.setOutputMotionFileName(request["mot"])
    tool.set_accuracy(1e-10)
    tool.set_report_errors(False)
    for name in request["markers"]:
        task = osim.IKMarkerTask()
        task.setName(name)
        task.setWeight(1.0)
        tool.getIKTaskSet().cloneAndAppend(task)
    ok = bool(tool.run())
    table = osim.TimeSeriesTable(request["mot"])
    labels = list(table.getColumnLabels())
    return {
        "ok": ok,
        "in_degrees": table.getTableMetaDataAsString("inDegrees"),
        "time": list(table.getIndependentColumn()),
        "labels": labels,
        "q": [list(table.getDependentColumn(name).to_numpy()) for name in labels],
    }


if __name__ == "__main__":
    import opensim as osim

    osim.Logger.setLevelString("error")  # OpenSim logs every model it loads
    osim.Logger.removeFileSink()  # and would write opensim.log into the working directory
    command, request_path, answer_path = sys.argv[1:4]
    with open(request_path) as handle:
        answer = {"markers": markers, "play": play, "ik": ik}[command](json.load(handle))
    with open(answer_path, "w") as handle:
        json.dump(answer, handle)
