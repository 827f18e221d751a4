"""A per-chain library of configurations covering the joint space, and the ones whose hand poses are nearest a
target: better first guesses for numeric IK than the limits' centre (fewer Newton steps and IPOPT iterations,
fewer failed starts). Halton points, not random ones: an even, deterministic cover, unrelated to any random
stream a caller samples poses from.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain, chain_forward_batch

#: Configurations per chain.
LIBRARY_SIZE = 4096
#: Length [m] that weighs orientation against position when choosing the nearest library poses.
LIBRARY_ROTATION_SCALE = 0.2


@dataclass(frozen=True, eq=False)
class SeedLibrary:
    """Halton configurations inside the limits and their hand poses: the nearest ones to a target are better
    first guesses than the limits' centre (fewer IPOPT iterations, fewer failed starts).

    The distance ``|p - p*|^2 + s^2 (3 - trace(R^T R*))`` is ``offset - 2 features . (p*, R*)`` + const, one
    matrix-vector product over the library (s = :data:`LIBRARY_ROTATION_SCALE`).
    """

    q: FloatArray  # (N, n) [rad]
    features: FloatArray  # (N, 12): position, s^2 / 2 * rotation (row-major)
    offset: FloatArray  # (N,): |position|^2
    position_features: FloatArray  # (N, 3): position only (position-only targets)


_PRIMES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29)


def halton(count: int, dimension: int, skip: int = 20) -> FloatArray:
    """The Halton low-discrepancy sequence in [0, 1)^dimension (points ``skip`` .. ``skip + count - 1``): an
    even, deterministic cover of the joint space (and unrelated to any random stream a caller samples from)."""
    index = np.arange(skip + 1, skip + count + 1)
    out = np.zeros((count, dimension))
    for d in range(dimension):
        base, n, scale = _PRIMES[d], index.copy(), 1.0
        while np.any(n > 0):
            scale /= base
            out[:, d] += scale * (n % base)
            n //= base
    return out


@lru_cache(maxsize=64)
def seed_library(chain: Chain) -> SeedLibrary:
    low, high = chain.sample_bounds()
    q = low + halton(LIBRARY_SIZE, chain.dof) * (high - low)
    poses = chain_forward_batch(chain, q)
    position = poses[:, :3, 3]
    rotation = poses[:, :3, :3].reshape(-1, 9)
    features = np.ascontiguousarray(np.hstack([position, 0.5 * LIBRARY_ROTATION_SCALE**2 * rotation]))
    return SeedLibrary(
        q=q,
        features=features,
        offset=np.sum(position**2, axis=1),
        position_features=np.ascontiguousarray(position),
    )


def nearest_seeds(chain: Chain, target: FloatArray, count: int, position_only: bool) -> list[FloatArray]:
    """The ``count`` library configurations whose hand poses are nearest to ``target``."""
    library = seed_library(chain)
    if position_only:
        distance = library.offset - 2.0 * (library.position_features @ target[:3, 3])
    else:
        distance = library.offset - 2.0 * (library.features @ np.concatenate([target[:3, 3], target[:3, :3].ravel()]))
    nearest = np.argpartition(distance, count)[:count] if count < distance.size else np.arange(distance.size)
    return [library.q[i] for i in nearest[np.argsort(distance[nearest])]]
