"""NDJSON trajectory answers (swivel.api.streaming): a header line, then one line per sample, equal to the JSON."""

from __future__ import annotations

import json

from fastapi.testclient import TestClient

from swivel.service import create_app
from swivel.service.settings import Settings

BODY = {
    "model": "kuka-iiwa14",
    "waypoints": [[0.0] * 7, [0.2] * 7],
    "limits": {"acceleration": [5] * 7, "jerk": [50] * 7},
    "sample_rate": 50,
    "include": ["phi"],
}


def test_ndjson_trajectory_is_the_json_one_line_per_sample():
    app = create_app(Settings(worker_processes=0, access_log=False))
    app.state.ready = True
    client = TestClient(app)
    whole = client.post("/v1/trajectories/joint", json=BODY).json()
    response = client.post("/v1/trajectories/joint", json=BODY, headers={"accept": "application/x-ndjson"})
    assert response.status_code == 200 and response.headers["content-type"].startswith("application/x-ndjson")
    header, *rows = [json.loads(line) for line in response.text.splitlines()]
    assert header == {k: v for k, v in whole.items() if k != "samples"}
    samples = whole["samples"]
    assert len(rows) == len(samples["t"]) > 10
    for i in (0, len(rows) // 2, len(rows) - 1):
        assert rows[i] == {k: samples[k][i] for k in ("t", "q", "qd", "qdd", "qddd", "phi")}
