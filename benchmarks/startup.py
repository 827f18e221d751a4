"""Start-up of ``swivel --help`` and ``swivel fk``: an old tree beside this one, alternating, warm numba cache.

    git archive 0a1914b | tar -x -C /tmp/old   # the baseline, once
    python benchmarks/startup.py /tmp/old 5    # (run each tree's ``swivel fk`` once first: it compiles)

Prints the wall and CPU medians of each and the new/old ratios (CPU time is the fairer number on a busy machine).
"""

import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

COMMANDS = {"--help": ["--help"], "fk": ["fk", "--q", "0", "0.5", "0", "1", "0", "0", "0"]}


def main() -> None:
    trees = {"old": sys.argv[1], "new": str(Path(__file__).resolve().parent.parent)}
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    wall = {(t, c): [] for t in trees for c in COMMANDS}
    cpu = {(t, c): [] for t in trees for c in COMMANDS}
    for _ in range(runs):
        for tree, path in trees.items():
            for name, argv in COMMANDS.items():
                env = {**os.environ, "PYTHONPATH": path}
                before, start = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
                command = [sys.executable, "-m", "swivel.cli", *argv]
                subprocess.run(command, env=env, cwd=path, check=True, stdout=subprocess.DEVNULL)
                wall[(tree, name)].append(time.perf_counter() - start)
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu[(tree, name)].append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    for (tree, name), values in wall.items():
        print(
            f"{tree} swivel {name:7s} wall median {statistics.median(values):.3f} s; "
            f"CPU median {statistics.median(cpu[(tree, name)]):.3f} s (n={runs})"
        )
    for name in COMMANDS:
        old, new = (statistics.median(cpu[(t, name)]) for t in trees)
        print(f"swivel {name}: CPU new/old = {new / old:.2f}")


if __name__ == "__main__":
    main()
