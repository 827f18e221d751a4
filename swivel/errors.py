"""Exception hierarchy of the kinematics core.

Every error the core raises derives from :class:`SwivelError`; the HTTP layer maps each subclass to one
problem-details ``type`` and status, the CLI to one line on stderr and a non-zero exit.
"""

from __future__ import annotations


class SwivelError(Exception):
    """Base class of every error raised by Swivel."""


class InvalidInputError(SwivelError, ValueError):
    """An input has the wrong shape, a non-finite number, or violates a documented constraint."""


class InvalidModelError(InvalidInputError):
    """A model definition (DH rows, limits, transforms) is malformed."""


class UnknownModelError(SwivelError, KeyError):
    """A model id names no built-in model."""

    def __str__(self) -> str:  # KeyError quotes its argument; we want the plain message.
        return str(self.args[0]) if self.args else "unknown model"


class NotSRSError(SwivelError):
    """The closed-form solver needs a spherical-revolute-spherical chain and this model is not one."""


class UnreachableError(SwivelError):
    """A target lies outside the workspace; ``distance`` says by how much [m]."""

    def __init__(self, message: str, distance: float | None = None) -> None:
        super().__init__(message)
        self.distance = distance


class InfeasibleError(SwivelError):
    """A reachable target that the joint limits exclude for every swivel angle on every branch.

    ``closest`` describes the evaluated configuration with the smallest limit violation.
    """

    def __init__(self, message: str, closest: dict[str, object] | None = None) -> None:
        super().__init__(message)
        self.closest = closest


class PathError(SwivelError):
    """A Cartesian path the arm cannot follow: unreachable, blocked by joint limits, or a singular crossing.

    ``fraction`` says where along the path (0 = first pose, 1 = last) and ``pose`` the hand pose there.
    """

    def __init__(self, message: str, fraction: float, pose: list[list[float]] | None = None) -> None:
        super().__init__(message)
        self.fraction = fraction
        self.pose = pose


class TooLargeError(InvalidInputError):
    """An input exceeds a size cap (e.g. the poses of one batch); the message names the cap."""

    def __init__(self, what: str, count: int, cap: int) -> None:
        super().__init__(f"{what}: {count} exceeds the cap of {cap}")
        self.count = count
        self.cap = cap


class NotConvergedError(SwivelError):
    """A numeric IK solve found no configuration within the tolerance (and the limits, and phi).

    ``best`` describes the smallest residual reached (q [rad], position_error [m], orientation_error [rad]).
    """

    def __init__(self, message: str, best: dict[str, object] | None = None) -> None:
        super().__init__(message)
        self.best = best


class DeadlineError(NotConvergedError):
    """A numeric IK solve ran out of its time budget (``max_time``) before meeting the tolerance."""


class DeadlineExceeded(SwivelError):
    """A computation ran past its deadline or was cancelled (see :class:`swivel.deadline.Deadline`)."""
