"""Coupled limits in the compiled kernel against the Python path they replaced, in one process.

The old path (commit 0a1914b) solved the per-joint intervals in the kernel, then cut them by the coupled
limits and searched each branch's optimum again in Python (``swivel/solvers/coupled.py`` and
``coupled_resolve.py`` of that commit). Its two modules are loaded from git (``git show``) into a temporary
directory and run on the same kernel (per-joint limits only), exactly as that commit did. Same poses, same
objective (``max_margin``); the check column compares the answers: the intervals' ends and the optimum.

``python -m benchmarks.coupled`` alone, or as part of ``make bench``. ``SWIVEL_BENCH_COUPLED_POSES`` sets the
number of single-pose calls (default 200; the old path takes tens of milliseconds each).
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from types import ModuleType

import numpy as np

from swivel import forward_kinematics, load_model
from swivel.kinematics.model import ArmModel
from swivel.solvers.redundancy import Objective, Resolution, _kernel_objective, resolve

OLD_COMMIT = "0a1914b"
SEED = 20261214
ROOT = Path(__file__).resolve().parent.parent
HEADER = ("coupled limits, max_margin", "new (kernel)", "old (Python, 0a1914b)", "ratio / check")


def _old_modules() -> tuple[ModuleType, ModuleType]:
    """``coupled`` and ``coupled_resolve`` of :data:`OLD_COMMIT`, the second importing the first."""
    folder = Path(tempfile.mkdtemp(prefix="swivel_old_coupled_"))
    modules = []
    for name in ("coupled", "coupled_resolve"):
        source = subprocess.run(
            ["git", "show", f"{OLD_COMMIT}:swivel/solvers/{name}.py"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        source = source.replace("from swivel.solvers.coupled import", "from old_coupled import")
        path = folder / f"old_{name}.py"
        path.write_text(source)
        spec = importlib.util.spec_from_file_location(f"old_{name}", path)
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[f"old_{name}"] = module
        spec.loader.exec_module(module)
        modules.append(module)
    return modules[0], modules[1]


def old_resolve(
    old_resolve_module: ModuleType, model: ArmModel, boxed_model: ArmModel, poses: np.ndarray
) -> tuple[object, Resolution]:
    """The old path: the kernel on the per-joint limits (``boxed_model``: ``model`` without its coupled limits),
    then the coupled limits in Python (0a1914b's ``redundancy._with_coupled``)."""
    boxed = resolve(boxed_model, poses)
    n = poses.shape[0]
    lists = [boxed.intervals_of(r) for r in range(n)]
    feasible = [r for r in range(n) if boxed.interval_count[r].any()]
    objectives = old_resolve_module.Objectives(*_kernel_objective(model, poses, Objective())[1:])
    outcome = old_resolve_module.resolve_coupled(
        model, poses, objectives, False, lists, feasible, np.flatnonzero(boxed.reachable).tolist()
    )
    return outcome, boxed


def _compare(new: Resolution, outcome: object) -> tuple[float, float, int]:
    """Largest difference of interval ends [rad], largest margin the old optimum beats the new by (<= 0: the
    new one is as good or better), and the number of branches whose feasibility differs."""
    end_error, old_better, differ = 0.0, -np.inf, 0
    for row in range(new.best_cost.shape[0]):
        for branch, old_list in enumerate(outcome.intervals[row]):  # type: ignore[attr-defined]
            new_list = new.intervals_of(row)[branch]
            if len(new_list) != len(old_list):
                differ += 1
                continue
            if new_list:
                end_error = max(end_error, float(np.abs(np.array(new_list) - np.array(old_list)).max()))
    old_cost = outcome.best_cost  # type: ignore[attr-defined]
    both = np.isfinite(new.best_cost) & np.isfinite(old_cost)
    differ += int((np.isfinite(new.best_cost) != np.isfinite(old_cost)).sum())
    if both.any():
        old_better = float((new.best_cost[both] - old_cost[both]).max())
    return end_error, old_better, differ


def _median_single(call, poses: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    call(poses[:1])  # warm-up
    times = []
    for i in range(poses.shape[0]):
        start = time.perf_counter()
        call(poses[i : i + 1])
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def coupled_rows() -> list[tuple[str, str, str, str]]:
    """Single-pose median and batch rate, new against old, for both human arms (random in-limit q)."""
    _, old_module = _old_modules()
    singles = int(os.environ.get("SWIVEL_BENCH_COUPLED_POSES", "200"))
    rows: list[tuple[str, str, str, str]] = []
    for model_id in ("human-arm-left", "human-arm-right"):
        model = replace(load_model(model_id), wrist_region=None)  # 0a1914b had no wrist region
        boxed_model = replace(model, coupled_limits=())
        rng = np.random.default_rng(SEED)
        q = rng.uniform(model.lower, model.upper, (max(singles, 1000), 7))
        poses = forward_kinematics(model, q).pose
        new_single = _median_single(lambda p, m=model: resolve(m, p), poses[:singles])
        old_single = _median_single(lambda p, m=model, b=boxed_model: old_resolve(old_module, m, b, p), poses[:singles])
        rows.append(
            (
                f"single pose ({model_id}), median of {singles}",
                f"{new_single * 1e6:.0f} us",
                f"{old_single * 1e6:.0f} us",
                f"{old_single / new_single:.0f}x faster",
            )
        )
        batch = poses[:1000]
        start = time.perf_counter()
        new = resolve(model, batch)
        new_time = time.perf_counter() - start
        start = time.perf_counter()
        outcome, _ = old_resolve(old_module, model, boxed_model, batch)
        old_time = time.perf_counter() - start
        end_error, old_better, differ = _compare(new, outcome)
        rows.append(
            (
                f"batch 1,000 poses ({model_id})",
                f"{1000 / new_time:.0f} poses/s",
                f"{1000 / old_time:.0f} poses/s",
                f"{old_time / new_time:.0f}x; interval ends within {end_error:.1e} rad, "
                f"{differ} branch(es) differ, old optimum better by at most {max(old_better, 0.0):.1e}",
            )
        )
    return rows


def main() -> None:
    from benchmarks.__main__ import _print

    _print(coupled_rows(), HEADER)


if __name__ == "__main__":
    main()
