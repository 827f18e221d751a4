"""A deadline and cancellation token for long work: the planners, the sweep, the numeric solvers and the batch
resolve call :meth:`Deadline.check` in their loops, so work whose answer nobody waits for any more stops.

The core knows nothing of HTTP: the service makes one per request, and cancels it when the request's deadline
answers 504 or the client disconnects (``swivel.service.deadline``); a library caller passes its own or none.
Numba kernels cannot check it, so long vectorised work is cut into chunks with a check between them.
"""

from __future__ import annotations

import math
import time

from swivel.errors import DeadlineExceeded


class Deadline:
    """Expires ``seconds`` after it is made (never with ``None``), or at once when :meth:`cancel` is called.

    Safe to share between threads: one thread cancels, another checks (setting a bool is atomic in CPython).

    Args:
        seconds: Time allowed from now [s]; ``None``: no time limit (it can still be cancelled).
    """

    def __init__(self, seconds: float | None = None) -> None:
        if seconds is not None and not (seconds >= 0 and math.isfinite(seconds)):
            raise ValueError(f"a deadline needs finite seconds >= 0 or None, got {seconds!r}")
        self.seconds = seconds
        self._expires = math.inf if seconds is None else time.monotonic() + seconds
        self._cancelled: str | None = None

    def cancel(self, reason: str = "cancelled") -> None:
        """Make every later :meth:`check` raise (e.g. the client went away); ``reason`` goes in the error."""
        self._cancelled = reason

    @property
    def cancelled(self) -> bool:
        return self._cancelled is not None

    def remaining(self) -> float:
        """Seconds left [s]: 0 when expired or cancelled, ``inf`` without a time limit."""
        if self._cancelled is not None:
            return 0.0
        return max(0.0, self._expires - time.monotonic())

    def expired(self) -> bool:
        """Cancelled, or past its time."""
        return self._cancelled is not None or time.monotonic() >= self._expires

    def check(self) -> None:
        """Raise :class:`~swivel.errors.DeadlineExceeded` when expired or cancelled (about 0.1 us otherwise).

        Raises:
            DeadlineExceeded: saying whether the time ran out or the work was cancelled, and why.
        """
        if self._cancelled is not None:
            raise DeadlineExceeded(f"the work was cancelled: {self._cancelled}")
        if time.monotonic() >= self._expires:
            raise DeadlineExceeded(f"the work did not finish within its deadline of {self.seconds:g} s")


def check(deadline: Deadline | None) -> None:
    """:meth:`Deadline.check` when a deadline is given (the optional ``deadline`` keyword of the core)."""
    if deadline is not None:
        deadline.check()
