"""Issue 14's kinematic core beside the code it replaced (commit 0a1914b), in one process: FK of the one chain
definition (numpy single and batch, CasADi) against the old modules, answers and CPU time.

Run: ``python -m benchmarks.kinematic_core`` (needs git and the repository's history). CPU time of the
process (not wall time: the shared machine's wall clock is noisy), best of 21 interleaved runs.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from swivel import load_model
from swivel.kinematics import chain as new_chain
from swivel.solvers.numeric import casadi_chain as new_casadi

BASE = "0a1914b"
OLD_MODULES = ("chain", "casadi_chain")


def _old_modules(folder: Path) -> None:
    """The numeric chain modules of BASE, importable as old_chain and old_casadi_chain."""
    for name in OLD_MODULES:
        text = subprocess.run(
            ["git", "show", f"{BASE}:swivel/solvers/numeric/{name}.py"], check=True, capture_output=True, text=True
        ).stdout
        for other in OLD_MODULES:
            text = text.replace(f"swivel.solvers.numeric.{other} import", f"old_{other} import")
        (folder / f"old_{name}.py").write_text(text)
    sys.path.insert(0, str(folder))


def _best(call: Callable[..., object], *args: object) -> float:
    start = time.process_time()
    call(*args)
    return time.process_time() - start


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        _old_modules(Path(folder))
        import old_casadi_chain  # type: ignore[import-not-found]
        import old_chain  # type: ignore[import-not-found]

        chain = load_model("kuka-iiwa14").chain
        q = np.random.default_rng(0).uniform(chain.lower, chain.upper, (2000, 7))
        print("| | old | new | new/old | max difference |\n|---|---|---|---|---|")
        cases = (
            ("`chain_forward`, 2,000 single calls", old_chain.chain_forward, new_chain.chain_forward, True),
            (
                "`chain_forward_batch`, 2,000 at once",
                old_chain.chain_forward_batch,
                new_chain.chain_forward_batch,
                False,
            ),
        )
        for label, old, new, single in cases:

            def run(f: Callable[..., np.ndarray], single: bool = single) -> np.ndarray:
                return np.array([f(chain, row) for row in q]) if single else f(chain, q)

            difference = float(np.abs(run(old) - run(new)).max())
            pairs = [(_best(run, old), _best(run, new)) for _ in range(21)]
            t_old, t_new = min(p[0] for p in pairs), min(p[1] for p in pairs)
            print(f"| {label} | {t_old * 1e3:.1f} ms | {t_new * 1e3:.1f} ms | {t_new / t_old:.2f} | {difference:.1g} |")
        old_fk = old_casadi_chain.casadi_chain(chain).fk
        new_fk = new_casadi.casadi_chain(chain).fk
        difference = max(float(np.abs(np.array(old_fk(row)) - np.array(new_fk(row))).max()) for row in q[:200])
        print(f"| CasADi FK graph, 200 configurations | | | | {difference:.1g} |")


if __name__ == "__main__":
    main()
