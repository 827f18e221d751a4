"""Count caps of list inputs, from the service settings (``app.state.settings``) so each deployment sets them."""

from __future__ import annotations

from fastapi import Request

from swivel.errors import TooLargeError

DEFAULT_MAX_BATCH_POSES = 10_000


def max_batch_poses(request: Request) -> int:
    """Dependency: the batch cap of the app serving this request."""
    settings = getattr(request.app.state, "settings", None)
    return int(getattr(settings, "max_batch_poses", DEFAULT_MAX_BATCH_POSES))


def check_count(what: str, count: int, cap: int, setting: str | None = None) -> None:
    """A 413 ``too-large`` problem naming the cap (and the ``setting`` that raises it) when ``count`` exceeds it."""
    if count > cap:
        raise TooLargeError(what, count, cap, setting=setting)
