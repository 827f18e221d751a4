"""Warm-up, in one place: run every kernel and build every solver a first request would otherwise pay for.

The numba kernels compile on first use (or load from numba's disk cache, up to a second), the IPOPT solvers are
built per chain (about 0.2 s each). The service calls :func:`warm_up` before it says it is ready; a library
user may call it to make the first call as fast as the later ones.
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.fk import forward_kinematics
from swivel.models import BUILTIN_MODEL_IDS, load_model


def warm_up(model_ids: tuple[str, ...] = BUILTIN_MODEL_IDS, warmed: list[str] | None = None) -> list[str]:
    """Load each built-in model, run the closed-form, redundancy and trajectory kernels once, then build the
    IPOPT solvers of the built-ins.

    Args:
        model_ids: The built-in models to warm.
        warmed: Appended to as each model is done (the service reports it while warming).

    Returns:
        ``warmed``: the model ids done.
    """
    from swivel.solvers.closed_form import solve_at_phi
    from swivel.solvers.numeric.chain import chain_from_model
    from swivel.solvers.numeric.ipopt import warm_up as warm_up_ipopt
    from swivel.solvers.redundancy import resolve
    from swivel.trajectories import limits_for, plan_waypoints, sample_joint_trajectory

    done = [] if warmed is None else warmed
    for model_id in model_ids:
        model = load_model(model_id)
        middle = 0.5 * (model.lower + model.upper)
        pose = forward_kinematics(model, np.where(np.isfinite(middle), middle, 0.0)).pose  # unlimited joints: 0
        solve_at_phi(model, pose, np.zeros(1))
        resolve(model, pose)
        rest, unit = np.zeros(model.dof), np.ones(model.dof)
        sample_joint_trajectory(plan_waypoints([rest, rest + 0.01], limits_for(model, unit, unit, unit)), 10.0)
        done.append(model_id)
    for model_id in BUILTIN_MODEL_IDS:  # the IPOPT solvers of the built-ins
        warm_up_ipopt(chain_from_model(load_model(model_id)))
    return done
