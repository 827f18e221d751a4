"""Batch phi-optimised IK (``max_margin``) against the implementation of commit 6f8fbfd, in one run.

The old package is extracted from git (``git archive``) under the user's cache and run in a child process
on the same poses (its kernels load from the content-keyed numba cache when that commit's kernels were
compiled before; otherwise that process compiles them once). Old and new runs alternate (``ROUNDS`` each);
both sides report process CPU time (the medians) and their answers, which are compared: every branch's
intervals, optimum phi and cost, and the best branch. The floor is the 8-branch closed form at a fixed phi
(``solve_at_phi``, residuals included) on the same poses.

``python -m benchmarks.batch`` alone, or as part of ``make bench``. ``SWIVEL_BENCH_BATCH_POSES`` sets the batch
size (default 10,000).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from swivel import forward_kinematics, load_model, solve_at_phi
from swivel.solvers.redundancy import Resolution, resolve

OLD_COMMIT = "6f8fbfd"
SEED = 20261214
ROOT = Path(__file__).resolve().parent.parent
TIGHT_IIWA14 = {
    "id": "kuka-iiwa14",
    "limits": [[-np.radians(a), np.radians(a)] for a in (170, 120, 170, 120, 45, 45, 175)],
}
MODELS: tuple[tuple[str, object], ...] = (
    ("human-arm-left", "human-arm-left"),
    ("kuka-iiwa14", "kuka-iiwa14"),
    ("iiwa14, A5/A6 +-45 deg", TIGHT_IIWA14),
)
HEADER = ("batch max_margin, poses/s (CPU)", "new", f"old ({OLD_COMMIT})", "ratio / check")
#: Alternated runs of the old and the new code per model (the medians are reported).
ROUNDS = 5
#: Fields of a Resolution the comparison reads.
FIELDS = ("interval_array", "interval_count", "best_phi", "best_cost", "best_branch")
#: The child process: time the old ``resolve`` on the poses in ``argv[1]`` for the model spec ``argv[2]``.
CHILD = """
import json, sys, time
import numpy as np
from swivel import load_model
from swivel.solvers.redundancy import resolve
poses = np.load(sys.argv[1])
model = load_model(json.loads(sys.argv[2]))
resolve(model, poses[:10])
start = time.process_time()
answer = resolve(model, poses)
seconds = time.process_time() - start
fields = {name: getattr(answer, name) for name in sys.argv[4].split(",")}
np.savez(sys.argv[3], seconds=seconds, **fields)
"""


def old_tree() -> Path:
    """The ``swivel`` package of :data:`OLD_COMMIT`, extracted once under the user's cache."""
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "swivel" / "baseline" / OLD_COMMIT
    if not (base / "swivel" / "__init__.py").exists():
        base.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(["git", "archive", OLD_COMMIT, "swivel"], cwd=ROOT, capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", str(base)], input=archive.stdout, check=True)
    return base


def old_resolve(poses: np.ndarray, spec: object) -> tuple[float, dict[str, np.ndarray]]:
    """CPU seconds of one run of :data:`OLD_COMMIT`'s ``resolve`` on ``poses`` and its answer's fields."""
    with tempfile.TemporaryDirectory() as folder:
        poses_file, answer_file = Path(folder, "poses.npy"), Path(folder, "answer.npz")
        np.save(poses_file, poses)
        env = {**os.environ, "PYTHONPATH": str(old_tree())}
        command = [sys.executable, "-c", CHILD, str(poses_file), json.dumps(spec), str(answer_file), ",".join(FIELDS)]
        subprocess.run(command, env=env, check=True, cwd=folder)
        with np.load(answer_file) as answer:
            return float(answer["seconds"]), {name: answer[name] for name in FIELDS}


def _cpu_seconds(call: Callable[[], object], runs: int = 3) -> float:
    samples = []
    for _ in range(runs):
        start = time.process_time()
        call()
        samples.append(time.process_time() - start)
    return float(np.median(samples))


def _agree(new: Resolution, old: dict[str, np.ndarray]) -> str:
    """How far the answers are apart: interval ends, optimum phi [rad] and cost, and whether the interval counts,
    the feasible branches and the best branch are the same."""
    same = np.array_equal(new.interval_count, old["interval_count"]) and np.array_equal(
        new.best_branch, old["best_branch"]
    )
    mask = np.arange(new.interval_array.shape[2]) < new.interval_count[..., None]
    ends = np.abs(np.where(mask[..., None], new.interval_array - old["interval_array"], 0.0)).max(initial=0.0)
    finite = np.isfinite(new.best_cost)
    same = same and np.array_equal(finite, np.isfinite(old["best_cost"]))
    cost = np.abs(new.best_cost[finite] - old["best_cost"][finite]).max(initial=0.0)
    phi = np.abs(np.angle(np.exp(1j * (new.best_phi[finite] - old["best_phi"][finite])))).max(initial=0.0)
    return (
        f"{'same' if same else 'DIFFERENT'} branches; ends {ends:.1e}, phi {phi:.1e}, cost {cost:.1e}"
        f"; success {(new.best_branch >= 0).mean() * 100:.1f}%"
    )


def batch_rows() -> list[tuple[str, str, str, str]]:
    count = int(os.environ.get("SWIVEL_BENCH_BATCH_POSES", "10000"))
    rows: list[tuple[str, str, str, str]] = []
    for label, spec in MODELS:
        model = load_model(spec)  # type: ignore[arg-type]
        rng = np.random.default_rng(SEED)
        fk = forward_kinematics(model, rng.uniform(model.lower, model.upper, (count, 7)))
        poses = fk.pose
        resolve(model, poses[:10])  # compile or load the kernels
        old_runs, new_runs = [], []
        for _ in range(ROUNDS):  # alternated: the load of this shared machine drifts between runs
            seconds, old_answer = old_resolve(poses, spec)
            old_runs.append(seconds)
            new_runs.append(_cpu_seconds(lambda m=model, p=poses: resolve(m, p), runs=1))
        old_seconds, new_seconds = float(np.median(old_runs)), float(np.median(new_runs))
        check = _agree(resolve(model, poses), old_answer)
        rows.append(
            (
                f"{label}, {count:,} poses",
                f"{count / new_seconds:,.0f}",
                f"{count / old_seconds:,.0f}",
                f"{old_seconds / new_seconds:.2f}x; {check}",
            )
        )
        phis = fk.phi
        solve_at_phi(model, poses[:10], phis[:10])
        floor = _cpu_seconds(lambda m=model, p=poses, f=phis: solve_at_phi(m, p, f))
        rows.append((f"  floor: 8 branches at a fixed phi ({label})", f"{count / floor:,.0f}", "", ""))
    return rows


def main() -> None:
    rows = batch_rows()
    widths = [max(len(r[i]) for r in [*rows, HEADER]) for i in range(4)]
    for row in (HEADER, *rows):
        print("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)))


if __name__ == "__main__":
    main()
