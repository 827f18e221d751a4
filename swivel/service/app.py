"""The FastAPI application factory."""

from __future__ import annotations

import numpy as np
from fastapi import FastAPI

import swivel
from swivel.api import numeric_routes
from swivel.api.problems import install_problem_handlers
from swivel.api.routes import router
from swivel.kinematics.fk import forward_kinematics
from swivel.models import BUILTIN_MODEL_IDS, load_model
from swivel.solvers.closed_form import solve_at_phi
from swivel.solvers.redundancy import resolve

DESCRIPTION = """
Inverse kinematics for 7-DOF arms with a spherical shoulder, a revolute elbow and a spherical wrist:
the human arm of Bazaine Zea (1999), left and right and scalable, and SRS robots such as the KUKA LBR iiwa.

Units: metres and radians. Poses are `transform_hand_to_world` in the model's world frame (for the human
arms: origin at the shoulder centre, X forward, Y left, Z up). The swivel angle phi is the elbow's
right-handed rotation about the shoulder->wrist line, 0 when the elbow is on the `up` side.
Every error is an RFC 9457 problem (`application/problem+json`) whose `type` is documented at
`/problems/{kind}`.
"""


def create_app() -> FastAPI:
    """A ready app: routes, problem handlers, and the built-in models' geometry computed up front."""
    app = FastAPI(title="Swivel", version=swivel.__version__, description=DESCRIPTION)
    install_problem_handlers(app)
    app.include_router(router)
    app.include_router(numeric_routes.router)
    for model_id in BUILTIN_MODEL_IDS:  # warm the model cache and the compiled kernels up front
        model = load_model(model_id)
        pose = forward_kinematics(model, 0.5 * (model.lower + model.upper)).pose
        solve_at_phi(model, pose, np.zeros(1))
        resolve(model, pose)
    numeric_routes.warm_up_builtins()
    return app
