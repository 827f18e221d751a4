"""``make bench``: closed-form IK timing with its round-trip check, against baselines run in the same process.

Single thread (BLAS pinned to one thread). Prints a table; the numbers go into closing notes and the README.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

from benchmarks import batch, coupled, motion, trajectories, wrist_region  # noqa: E402
from benchmarks.maps import map_rows  # noqa: E402
from benchmarks.numeric_ik import HEADER as NUMERIC_HEADER  # noqa: E402
from benchmarks.numeric_ik import numeric_rows  # noqa: E402
from benchmarks.service import service_rows  # noqa: E402
from benchmarks.thesis_algorithm import thesis_ik  # noqa: E402
from swivel import forward_kinematics, load_model, solve_at_phi  # noqa: E402
from swivel.solvers.redundancy import resolve  # noqa: E402

TIGHT_IIWA14 = {
    "id": "kuka-iiwa14",
    "limits": [[-np.radians(a), np.radians(a)] for a in (170, 120, 170, 120, 45, 45, 175)],
}

SEED = 20261214


def _timings(call: Callable[[int], object], count: int) -> np.ndarray:
    samples = np.empty(count)
    for i in range(count):
        start = time.perf_counter()
        call(i)
        samples[i] = time.perf_counter() - start
    return samples


def _targets(model_id: str, count: int) -> tuple[np.ndarray, np.ndarray]:
    model = load_model(model_id)
    rng = np.random.default_rng(SEED)
    fk = forward_kinematics(model, rng.uniform(model.lower, model.upper, (count, 7)))
    return fk.pose, fk.phi


def _print(rows: list[tuple[str, str, str, str]], header: tuple[str, str, str, str]) -> None:
    widths = [max(len(r[i]) for r in [*rows, header]) for i in range(4)]
    print("  ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)))
    print("  ".join("-" * w for w in widths))
    for row in rows:
        print("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)))
    print()


def _exact_success(model, poses, resolution) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A solution within limits whose FK matches the pose to 1e-9 m and 1e-9 rad."""
    ok = resolution.best_branch >= 0
    rows = np.flatnonzero(ok)
    branch = resolution.best_branch[rows]
    closed = solve_at_phi(model, poses[rows], resolution.best_phi[rows, branch])
    picked = np.arange(rows.size)
    good = (
        closed.within_limits[picked, branch]
        & (closed.position_error[picked, branch] <= 1e-9)
        & (closed.orientation_error[picked, branch] <= 1e-9)
    )
    ok[rows] = good
    return ok


def _sampled(model, poses, samples: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Baseline: phi sampled at ``samples`` points, success if any branch at any sample is within limits."""
    phis = np.linspace(-np.pi, np.pi, samples, endpoint=False)
    n = poses.shape[0]
    result = solve_at_phi(model, np.repeat(poses, samples, 0), np.tile(phis, n))
    return result.within_limits.reshape(n, samples * 8).any(axis=1)


def redundancy_rows() -> list[tuple[str, str, str, str]]:
    rows: list[tuple[str, str, str, str]] = []
    for label, spec in (
        ("human-arm-left", "human-arm-left"),
        ("kuka-iiwa14", "kuka-iiwa14"),
        ("iiwa14, A5/A6 +-45 deg", TIGHT_IIWA14),
    ):
        model = load_model(spec)  # type: ignore[arg-type]
        rng = np.random.default_rng(SEED)
        poses = forward_kinematics(model, rng.uniform(model.lower, model.upper, (1000, 7))).pose
        resolve(model, poses[:1])  # warm-up
        times = _timings(lambda i, m=model, p=poses: resolve(m, p[i : i + 1]), 1000)
        resolution = resolve(model, poses)
        success = _exact_success(model, poses, resolution)
        rows.append(
            (
                f"exact phi, max_margin ({label})",
                f"{np.median(times) * 1e6:.0f} us median",
                f"p99 {np.percentile(times, 99) * 1e6:.0f} us",
                f"success {success.mean() * 100:.1f}% of 1000",
            )
        )
        for samples in (16, 64):
            start = time.perf_counter()
            for i in range(1000):
                _sampled(model, poses[i : i + 1], samples)
            per_pose = (time.perf_counter() - start) / 1000
            found = _sampled(model, poses, samples)
            rows.append(
                (
                    f"  baseline: {samples} sampled phi ({label})",
                    f"{per_pose * 1e6:.0f} us mean",
                    "",
                    f"success {found.mean() * 100:.1f}% of 1000",
                )
            )
        batch = forward_kinematics(model, rng.uniform(model.lower, model.upper, (10_000, 7))).pose
        elapsed_runs = []
        for _ in range(3):  # the median of three: one run on this shared machine varies by +-10%
            start = time.perf_counter()
            resolution = resolve(model, batch)
            elapsed_runs.append(time.perf_counter() - start)
        elapsed = float(np.median(elapsed_runs))
        rows.append(
            (
                f"batch 10,000 poses ({label}), median of 3",
                f"{elapsed:.3f} s",
                f"{10_000 / elapsed:.0f} poses/s",
                f"success {_exact_success(model, batch, resolution).mean() * 100:.1f}%",
            )
        )
    return rows


def closed_form_rows() -> list[tuple[str, str, str, str]]:
    rows: list[tuple[str, str, str, str]] = []

    # Single pose, all 8 branches at one phi, residuals included.
    for model_id in ("human-arm-left", "kuka-iiwa14"):
        model = load_model(model_id)
        poses, phis = _targets(model_id, 2000)
        solve_at_phi(model, poses[:1], phis[:1])  # warm-up
        times = _timings(lambda i, m=model, p=poses, f=phis: solve_at_phi(m, p[i : i + 1], f[i : i + 1]), 2000)
        rows.append(
            (
                f"single pose, 8 branches ({model_id})",
                f"{np.median(times) * 1e6:.1f} us median",
                f"p99 {np.percentile(times, 99) * 1e6:.1f} us",
                "",
            )
        )
        if model_id == "human-arm-left":
            single_median = float(np.median(times))

    # Baseline: the thesis algorithm, one branch, scalar Python (same poses, thesis-length arm scaled).
    arm = load_model("human-arm-left")
    l1, l2, l3 = arm.srs.upper_arm, arm.srs.forearm, float(arm.tool[2, 3])
    poses, phis = _targets("human-arm-left", 2000)
    pose_lists = [p.tolist() for p in poses]
    times = _timings(lambda i: thesis_ik(l1, l2, l3, pose_lists[i], float(phis[i])), 2000)
    thesis_median = float(np.median(times))
    rows.append(
        (
            "baseline: thesis algorithm, 1 branch, scalar",
            f"{thesis_median * 1e6:.1f} us median",
            f"p99 {np.percentile(times, 99) * 1e6:.1f} us",
            f"ours per branch {single_median / 8 / thesis_median:.2f}x its time",
        )
    )

    # Batch of 100,000 poses with the FK round-trip error as the check.
    for model_id in ("human-arm-left", "kuka-iiwa14"):
        model = load_model(model_id)
        poses, phis = _targets(model_id, 100_000)
        start = time.perf_counter()
        result = solve_at_phi(model, poses, phis)
        elapsed = time.perf_counter() - start
        back = forward_kinematics(model, result.q[:, 0])
        defined = back.phi_defined
        phi_error = float(np.abs(np.angle(np.exp(1j * (back.phi[defined] - phis[defined])))).max())
        rate = result.q.shape[0] * result.q.shape[1] / elapsed
        rows.append(
            (
                f"batch 100,000 poses ({model_id})",
                f"{elapsed:.3f} s",
                f"{rate / 1e6:.2f} M branch-solutions/s",
                f"max err {result.position_error.max():.1e} m, {result.orientation_error.max():.1e} rad, "
                f"phi {phi_error:.1e} rad",
            )
        )
        if model_id == "human-arm-left":
            rows.append(
                ("  vs single-pose calls (same poses)", "", f"{single_median * 100_000 / elapsed:.0f}x faster", "")
            )

    return rows


def main() -> None:
    _print(closed_form_rows(), ("closed-form IK at a given phi", "time", "rate / p99", "check / ratio"))
    _print(redundancy_rows(), ("IK with phi optimised (no phi given)", "time", "p99 / rate", "success"))
    _print(batch.batch_rows(), batch.HEADER)  # batch max_margin against 6f8fbfd's, and the fixed-phi floor
    _print(coupled.coupled_rows(), coupled.HEADER)  # coupled limits in the kernel vs the old Python path
    _print(wrist_region.wrist_rows(), wrist_region.HEADER)  # the wrist region vs the box (6f8fbfd)
    trajectory_rows = (
        trajectories.waypoint_rows()
        + trajectories.toppra_rows()
        + trajectories.point_to_point_rows()
        + trajectories.cartesian_optimality_rows()
        + trajectories.cartesian_rows()
    )
    _print(trajectory_rows, ("trajectories", "compute", "result", "check / ratio"))
    _print(numeric_rows(), NUMERIC_HEADER)  # IPOPT / mink vs TRAC-IK (size: SWIVEL_BENCH_POSES)
    _print(service_rows(), ("service, whole app in-process", "per request", "baseline", "ratio / check"))
    _print(map_rows(), ("workspace maps on Dask", "compute", "rate", "check / ratio"))
    _print(motion.sara_rows() + motion.c3d_rows(), motion.HEADER)  # motion capture vs plain numpy


if __name__ == "__main__":
    main()
