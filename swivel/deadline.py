"""A time budget for long computations: planners call :meth:`Deadline.check` in their loops."""

from __future__ import annotations

import time

from swivel.errors import DeadlineExceeded


class Deadline:
    """Expires ``seconds`` after creation (never when ``seconds`` is None), or when cancelled.

    Args:
        seconds: Budget [s] from now, or None for no time limit (cancellation still works).
    """

    def __init__(self, seconds: float | None) -> None:
        self._end = None if seconds is None else time.monotonic() + float(seconds)
        self._cancelled = False

    def cancel(self) -> None:
        """Make every later :meth:`check` raise."""
        self._cancelled = True

    def remaining(self) -> float:
        """Seconds left [s] (inf without a time limit, 0 when expired or cancelled)."""
        if self._cancelled:
            return 0.0
        if self._end is None:
            return float("inf")
        return max(0.0, self._end - time.monotonic())

    def check(self) -> None:
        """Raise DeadlineExceeded if the deadline has passed or was cancelled."""
        if self._cancelled:
            raise DeadlineExceeded("the computation was cancelled")
        if self._end is not None and time.monotonic() > self._end:
            raise DeadlineExceeded("the computation ran past its deadline")
