"""Inverse-kinematics solvers: closed form for SRS arms at a swivel angle (``closed_form``), redundancy
resolution over phi (``redundancy``, ``coupled``, ``natural``), phi sweeps (``sweep``), and numeric IK
for any chain (``numeric``: IPOPT, mink, the Newton kernel)."""

from swivel.solvers.closed_form import BRANCHES, ClosedFormIK, solve_at_phi

__all__ = ["BRANCHES", "ClosedFormIK", "solve_at_phi"]
