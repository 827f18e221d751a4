"""The wrist region's cost: phi-optimised IK (``resolve``, max_margin) on both human arms, old against new.

The old code is the whole ``swivel`` package of :data:`OLD_COMMIT` (the wrist as a q6 x q7 box), exported with
``git archive`` into a temporary folder; each side runs in its own subprocess (its own compiled kernels, cached
by content) on the same random in-limit configurations, one after the other, and reports process CPU time
(``time.process_time``): the median of single-pose calls and one batch. Run ``python -m benchmarks.wrist_region``
(also in ``make bench``); ``SWIVEL_BENCH_WRIST_POSES`` sets the single-pose count (default 300).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

OLD_COMMIT = "6f8fbfd"
ROOT = Path(__file__).resolve().parent.parent
HEADER = ("wrist region, resolve (max_margin)", "new (region)", f"old (box, {OLD_COMMIT})", "ratio new / old")

_CHILD = r"""
import json, statistics, sys, time
import numpy as np
from swivel import forward_kinematics, load_model
from swivel.solvers.redundancy import resolve
singles, out = int(sys.argv[1]), {}
for model_id in ("human-arm-left", "human-arm-right"):
    model = load_model(model_id)
    rng = np.random.default_rng(20261218)
    poses = forward_kinematics(model, rng.uniform(model.lower, model.upper, (1000, 7))).pose
    resolve(model, poses[:2])  # compiled kernels loaded
    times = []
    for k in range(singles):
        start = time.process_time()
        resolve(model, poses[k : k + 1])
        times.append(time.process_time() - start)
    start = time.process_time()
    batch = resolve(model, poses)
    out[model_id] = {
        "single": statistics.median(times),
        "batch": time.process_time() - start,
        "feasible": int(sum(s == "ok" for s in batch.status)),
    }
print(json.dumps(out))
"""


def _run(source_root: Path, singles: int) -> dict[str, dict[str, float]]:
    env = dict(os.environ, PYTHONPATH=str(source_root))
    result = subprocess.run(
        [sys.executable, "-c", _CHILD, str(singles)], env=env, capture_output=True, text=True, check=True
    )
    return dict(json.loads(result.stdout.strip().splitlines()[-1]))


def wrist_rows() -> list[tuple[str, str, str, str]]:
    """Single-pose median and 1,000-pose batch CPU time, new against old, for both human arms."""
    singles = int(os.environ.get("SWIVEL_BENCH_WRIST_POSES", "300"))
    with tempfile.TemporaryDirectory(prefix="swivel_old_wrist_") as folder:
        archive = subprocess.run(["git", "archive", OLD_COMMIT, "swivel"], cwd=ROOT, capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", folder], input=archive.stdout, check=True)
        old = _run(Path(folder), singles)
    new = _run(ROOT, singles)
    rows = []
    for model_id in ("human-arm-left", "human-arm-right"):
        n, o = new[model_id], old[model_id]
        rows.append(
            (
                f"single pose ({model_id}), median of {singles}",
                f"{n['single'] * 1e6:.0f} us",
                f"{o['single'] * 1e6:.0f} us",
                f"{n['single'] / o['single']:.2f}",
            )
        )
        rows.append(
            (
                f"batch 1,000 poses ({model_id}); feasible new / old",
                f"{n['batch'] * 1e3:.0f} ms ({n['feasible']})",
                f"{o['batch'] * 1e3:.0f} ms ({o['feasible']})",
                f"{n['batch'] / o['batch']:.2f}",
            )
        )
    return rows


if __name__ == "__main__":
    print(" | ".join(HEADER))
    for row in wrist_rows():
        print(" | ".join(row))
