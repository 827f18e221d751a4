"""The compiled kernels are cached by content: a copy of the package at a new path, with new mtimes, loads them
from the cache without compiling (swivel/_numba_cache.py)."""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import swivel
from swivel import _numba_cache

PACKAGE = Path(swivel.__file__).resolve().parent

# Runs the closed-form IK and the swivel-angle resolution once, then prints, for every cached
# kernel of swivel that ran, where it was loaded from and its cache hits and misses (numba's dispatcher stats).
USE_AND_REPORT = """
import json, sys
import numpy as np
import swivel
from swivel import forward_kinematics, load_model, resolve, solve_at_phi

model = load_model("kuka-iiwa14")
pose = forward_kinematics(model, np.array([0.2, 0.5, 0.1, -0.5, 0.1, 0.3, 0.0])).pose
solve_at_phi(model, pose, np.zeros(1))
resolve(model, pose)
report = {"package": swivel.__file__, "kernels": {}}
for name, module in list(sys.modules.items()):
    if name.startswith("swivel.") and "kernel" in name.rsplit(".", 1)[-1]:
        for attr, value in vars(module).items():
            stats = getattr(value, "stats", None)
            if stats is not None and (stats.cache_hits or stats.cache_misses):
                report["kernels"][f"{name}.{attr}"] = {
                    "path": stats.cache_path,
                    "hits": sum(stats.cache_hits.values()),
                    "misses": sum(stats.cache_misses.values()),
                }
print(json.dumps(report))
"""


def _run(pythonpath: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(pythonpath)}
    result = subprocess.run(
        [sys.executable, "-c", USE_AND_REPORT], capture_output=True, text=True, timeout=600, env=env, cwd=pythonpath
    )
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_a_copy_at_a_new_path_with_new_mtimes_loads_the_kernels_without_compiling(tmp_path):
    here = _run(PACKAGE.parent)  # compiles into the cache, or (usually) loads from it
    assert here["kernels"], "no cached kernel ran"
    elsewhere = tmp_path / "another checkout"
    shutil.copytree(PACKAGE, elsewhere / "swivel", ignore=shutil.ignore_patterns("__pycache__"))
    for source in (elsewhere / "swivel").rglob("*.py"):
        os.utime(source, (1e9, 1e9))  # 2001: other mtimes than the original files'
    there = _run(elsewhere)
    assert Path(there["package"]).resolve().is_relative_to(elsewhere.resolve())
    assert there["kernels"].keys() == here["kernels"].keys()
    for name, kernel in there["kernels"].items():
        assert kernel["misses"] == 0 and kernel["hits"] >= 1, (name, kernel)
        assert kernel["path"] == here["kernels"][name]["path"], name  # the same cache files, not a new directory
        assert kernel["path"].startswith(_numba_cache.CACHE_DIR)


def test_the_cache_directory_changes_with_any_kernel_source(tmp_path):
    """numba invalidates a function only when its own file changes: an edited helper in another kernel module
    must move every kernel to a new directory (no stale callers)."""
    copy = tmp_path / "edited" / "swivel"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    kernel = copy / "kinematics" / "kernels.py"
    kernel.write_text(kernel.read_text() + "\n# an edit\n")
    spec = importlib.util.spec_from_file_location("edited_numba_cache", copy / "_numba_cache.py")
    assert spec is not None and spec.loader is not None
    edited = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(edited)  # numba is loaded here: registering again is a no-op
    assert edited.CACHE_DIR != _numba_cache.CACHE_DIR
    assert Path(edited.CACHE_DIR).parent == Path(_numba_cache.CACHE_DIR).parent
