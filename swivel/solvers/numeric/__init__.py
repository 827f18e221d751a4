"""Numeric IK for any revolute chain (6 to 10 joints; DH models or URDF): IPOPT via CasADi, and mink's
differential IK on a MuJoCo model of the chain. Modules: ``chain`` (pose errors; the chain itself is
``swivel.kinematics.chain``), ``casadi_chain`` (FK and Jacobian as CasADi functions), ``seeds`` (start
library), ``newton`` and ``newton_kernel`` (the presolve), ``ipopt`` (the search) with ``ipopt_input`` (the
request), ``ipopt_problem`` (the NLP and its parameter layout) and ``ipopt_starts``, ``mujoco_model``,
``mink_ik``, ``urdf``, ``result``, ``solve`` (method dispatch)."""

from swivel.solvers.numeric.chain import Chain, chain_forward, chain_from_model, pose_errors
from swivel.solvers.numeric.ipopt import AxisTolerance, IpoptIKInput, solve_ipopt
from swivel.solvers.numeric.mink_ik import MinkIKInput, differential_step, solve_mink
from swivel.solvers.numeric.result import AxisErrors, NumericIKResult, NumericSolution, check_converged
from swivel.solvers.numeric.solve import NumericIKInput, solve_numeric
from swivel.solvers.numeric.urdf import chain_from_urdf, chain_urdf

__all__ = [
    "AxisErrors",
    "AxisTolerance",
    "Chain",
    "IpoptIKInput",
    "MinkIKInput",
    "NumericIKInput",
    "NumericIKResult",
    "NumericSolution",
    "chain_forward",
    "chain_from_model",
    "chain_from_urdf",
    "chain_urdf",
    "check_converged",
    "differential_step",
    "pose_errors",
    "solve_ipopt",
    "solve_mink",
    "solve_numeric",
]
