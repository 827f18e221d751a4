"""The starts of an IPOPT IK search, in order (see ``swivel.solvers.numeric.ipopt``): ``q0``; for SRS models
the closed-form solutions; the nearest configuration of the seed library; the limits' centre; the next library
configurations; then seeded uniform random configurations. Lazy: a search that ends early never computes the
later ones."""

from __future__ import annotations

import itertools
from collections.abc import Iterator

import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain
from swivel.solvers.numeric.ipopt_input import IpoptIKInput
from swivel.solvers.numeric.result import StartKind, wrap_into_limits
from swivel.solvers.numeric.seeds import nearest_seeds

#: How many of the seed library's nearest configurations are tried (``swivel.solvers.numeric.seeds``).
LIBRARY_STARTS = 6


def _closed_form_starts(chain: Chain, target: FloatArray, spec: IpoptIKInput) -> list[FloatArray]:
    """Closed-form solutions (SRS models): at phi (or the interval's centre), else the resolved optimum per branch."""
    from swivel.solvers.closed_form import solve_at_phi
    from swivel.solvers.redundancy import resolve

    phi = spec.phi
    if phi is None and spec.phi_interval is not None:
        phi = 0.5 * (spec.phi_interval[0] + spec.phi_interval[1])
    if phi is not None:
        result = solve_at_phi(chain, target[None], np.array([phi]))
        order = np.argsort(~result.within_limits[0], kind="stable")  # branches inside the limits first
        return [result.q[0, b] for b in order]
    resolution = resolve(chain, target[None])
    ranked = resolution.ranked_branches(0)
    if ranked:
        return [resolution.best_q[0, b] for b in ranked]
    return [resolution.closest_q[0]] if resolution.reachable[0] else []


def starts(chain: Chain, target: FloatArray, spec: IpoptIKInput) -> Iterator[tuple[StartKind, FloatArray]]:
    """The starts in order (module docstring), at most ``spec.starts``; lazy, so that a search that ends early
    never computes the later ones."""

    def all_starts() -> Iterator[tuple[StartKind, FloatArray]]:
        if spec.q0 is not None:
            yield "q0", spec.q0
        if chain.srs is not None and spec.closed_form_start:
            closed_q = _closed_form_starts(chain, target, spec)
            closed = list(wrap_into_limits(chain, np.array(closed_q))) if closed_q else []
            q0 = spec.q0
            if q0 is not None:  # nearest to the caller's guess first
                closed.sort(key=lambda q: float(np.abs(q - q0).max()))
            for q in closed:
                yield "closed_form", q
        free_rotation = spec.axis_tolerance is not None and bool(np.any(spec.axis_tolerance.boxes()[3:] >= np.pi))
        library = nearest_seeds(chain, target, LIBRARY_STARTS, spec.orientation_weight == 0 or free_rotation)
        yield "library", library[0]
        yield "centre", chain.centre()
        for q in library[1:]:
            yield "library", q
        rng = np.random.default_rng(spec.seed)
        low, high = chain.sample_bounds()
        while True:
            yield "random", rng.uniform(low, high)

    return itertools.islice(all_starts(), spec.starts)
