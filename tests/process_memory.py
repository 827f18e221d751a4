"""Memory of a live server and its worker processes, for the memory-bound tests (test_hardening, test_fault).

The expensive routes run in worker processes (swivel/service/workers.py): measuring the server process alone would
miss their memory. ``tree_rss`` sums the resident memory of the server and every descendant (growth over one
request: any process's growth counts); ``tree_pss`` sums their proportional set sizes, which share the pages the
forked workers have in common with the forkserver among the processes instead of counting them once per process
(an absolute total of the service's memory).
"""

from __future__ import annotations

import contextlib

import psutil


def _tree(pid: int) -> list[psutil.Process]:
    process = psutil.Process(pid)
    return [process, *process.children(recursive=True)]


def tree_rss(pid: int) -> int:
    """Resident memory [bytes] of process ``pid`` and all its descendants, summed."""
    total = 0
    for process in _tree(pid):
        with contextlib.suppress(psutil.NoSuchProcess):  # a worker replaced during the measurement
            total += process.memory_info().rss
    return total


def tree_pss(pid: int) -> int:
    """Proportional set size [bytes] of process ``pid`` and all its descendants, summed (shared pages split)."""
    total = 0
    for process in _tree(pid):
        with contextlib.suppress(psutil.NoSuchProcess):
            total += process.memory_full_info().pss
    return total
