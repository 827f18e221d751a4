"""What the worker processes' forkserver imports once (``swivel.service.workers``): Swivel, with every kernel run.

Importing this module warms the kernels (a few seconds from numba's cache): it is meant for the forkserver only,
so that each forked worker starts ready. Nothing else imports it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from swivel.kinematics.fk import forward_kinematics
from swivel.models import BUILTIN_MODEL_IDS, load_model
from swivel.plots import sweep_plot
from swivel.service.app import create_app
from swivel.service.settings import Settings
from swivel.solvers.sweep import sweep_phi
from swivel.warm import warm_up

warm_up(BUILTIN_MODEL_IDS, [])
_model = load_model("kuka-iiwa14")
sweep_plot(_model, sweep_phi(_model, forward_kinematics(_model, np.full(7, 0.3)).pose[0], 0.1), "png")  # matplotlib


def worker_app() -> Any:
    """The service's app without its middleware (the server process runs that): routes, validation, problems."""
    app = create_app(Settings())
    app.user_middleware.clear()
    app.state.ready = True
    return app
