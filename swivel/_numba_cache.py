"""Where numba caches the compiled kernels: a directory keyed by a hash of all kernel sources.

numba invalidates a cached function only when *its own* file changes, so an edited helper in another kernel
module would leave callers running stale machine code. Keying the cache directory on every kernel file makes
any change recompile everything. ``swivel/__init__.py`` imports this module first, before anything loads numba.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

_KERNELS = (
    "kinematics/kernels.py",
    "kinematics/rotation_kernel.py",
    "solvers/closed_form_kernel.py",
    "solvers/redundancy_kernel.py",
    "solvers/coupled_kernel.py",
    "solvers/branch_kernel.py",
    "solvers/interval_kernel.py",
    "solvers/brent_kernel.py",
    "solvers/margin_kernel.py",
    "solvers/optimise_kernel.py",
    "trajectories/sampling_kernel.py",
    "solvers/numeric/newton_kernel.py",
)


def _cache_dir() -> str:
    package = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for name in _KERNELS:
        digest.update((package / name).read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "swivel"
    return str(base / f"numba-{digest.hexdigest()[:16]}")


os.environ.setdefault("NUMBA_CACHE_DIR", _cache_dir())
