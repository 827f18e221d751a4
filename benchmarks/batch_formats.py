"""/v1/ik/batch at 10,000 iiwa14 poses: parse and answer-shaping time per format, against the solve itself.

``python -m benchmarks.batch_formats``: in-process (the ASGI app through Starlette's test client, no sockets);
each row is the median of 3 runs; "overhead" is the end-to-end time minus the solve (resolve) time.
"""

from __future__ import annotations

import io
import json
import time

import numpy as np
from fastapi.testclient import TestClient

from swivel import load_model
from swivel.kinematics.fk import forward_kinematics
from swivel.service import create_app
from swivel.service.settings import Settings
from swivel.solvers.redundancy import resolve

N = 10_000


def _median(run, repeats: int = 3) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main() -> None:
    model = load_model("kuka-iiwa14")
    rng = np.random.default_rng(1)
    q = rng.uniform(model.lower * 0.9, model.upper * 0.9, size=(N, 7))
    poses = forward_kinematics(model, q).pose
    from swivel.kinematics.rotations import matrix_to_quaternion

    rows = np.array([np.r_[p[:3, 3], matrix_to_quaternion(p[:3, :3])] for p in poses])
    pose_dicts = [{"position": r[:3].tolist(), "quaternion": r[3:].tolist()} for r in rows]
    json_body = json.dumps({"model": "kuka-iiwa14", "poses": pose_dicts}).encode()
    ndjson_body = ("".join(json.dumps(d) + "\n" for d in [{"model": "kuka-iiwa14"}, *pose_dicts])).encode()
    buffer = io.BytesIO()
    np.save(buffer, rows)
    npy_body = buffer.getvalue()
    app = create_app(Settings(worker_processes=0, access_log=False, request_timeout=120))
    app.state.ready = True
    client = TestClient(app)
    solve = _median(lambda: resolve(model, poses))
    print(f"solve (resolve) of {N} poses: {1000 * solve:.0f} ms")
    cases = [
        ("json -> json", json_body, "application/json", "application/json", ""),
        ("ndjson -> ndjson", ndjson_body, "application/x-ndjson", "application/x-ndjson", ""),
        ("npy -> npy", npy_body, "application/x-npy", "application/x-npy", "?model=kuka-iiwa14"),
        ("npy -> json", npy_body, "application/x-npy", "application/json", "?model=kuka-iiwa14"),
    ]
    for name, body, content_type, accept, query in cases:

        def call(body=body, content_type=content_type, accept=accept, query=query) -> None:  # type: ignore[no-untyped-def]
            response = client.post(
                f"/v1/ik/batch{query}", content=body, headers={"content-type": content_type, "accept": accept}
            )
            assert response.status_code == 200, response.text[:200]

        total = _median(call)
        print(
            f"{name:18s} {len(body) / 1e6:5.2f} MB in: end to end {1000 * total:5.0f} ms,"
            f" overhead (parse + shape) {1000 * (total - solve):5.0f} ms"
        )


if __name__ == "__main__":
    main()
