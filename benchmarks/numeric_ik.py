"""Numeric IK benchmark: IPOPT and mink against TRAC-IK (pytracik) on the same poses, in the same process.

Poses: uniform random configurations inside the limits (fixed seed), so every pose is reachable. Success: a
configuration inside the limits (to 1e-6 rad, for pytracik's float32 limits) whose FK (Swivel's, not the
solver's) matches the pose to 1e-6 m and 1e-6 rad. The solvers take turns on each pose.
Times are wall time per pose, one thread. ``SWIVEL_BENCH_POSES`` sets the number of poses (default 1000).

Run alone with ``python -m benchmarks.numeric_ik``; ``make bench`` includes it.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402

from swivel import forward_kinematics, load_model  # noqa: E402
from swivel.kinematics.rotations import matrix_to_quaternion  # noqa: E402
from swivel.models.franka import FRANKA_PANDA_SPEC  # noqa: E402
from swivel.solvers.numeric import ipopt_problem  # noqa: E402
from swivel.solvers.numeric.chain import Chain, chain_forward, chain_from_model, pose_errors  # noqa: E402
from swivel.solvers.numeric.ipopt import IpoptIKInput, solve_ipopt  # noqa: E402
from swivel.solvers.numeric.mink_ik import solve_mink  # noqa: E402
from swivel.solvers.numeric.urdf import chain_urdf  # noqa: E402
from swivel.solvers.redundancy import resolve  # noqa: E402

SEED = 20261214
TOLERANCE = 1e-6
#: TRAC-IK's own default timeout [s]; its eps is set below our tolerance so that its answers can pass our check.
TRACIK_TIMEOUTS = (0.005, 0.05)
TRACIK_EPS = 1e-7
#: Limit tolerance [rad] of the success check (see _success).
LIMIT_TOLERANCE = 1e-6

Row = tuple[str, str, str, str]


def pose_count() -> int:
    return int(os.environ.get("SWIVEL_BENCH_POSES", "1000"))


def _success(chain: Chain, q: np.ndarray | None, pose: np.ndarray) -> bool:
    if q is None or not np.all(np.isfinite(q)):
        return False
    # pytracik keeps the URDF limits as float32 (off by up to 1.2e-7 rad) and returns solutions on those: judge
    # every method's limits to LIMIT_TOLERANCE (ours are inside exactly).
    inside = bool(np.all((q >= chain.lower - LIMIT_TOLERANCE) & (q <= chain.upper + LIMIT_TOLERANCE)))
    position, orientation = pose_errors(chain_forward(chain, q), pose)
    return inside and position <= TOLERANCE and orientation <= TOLERANCE


def _run_interleaved(
    chain: Chain, poses: np.ndarray, solvers: dict[str, Callable[[np.ndarray], np.ndarray | None]]
) -> dict[str, tuple[float, np.ndarray]]:
    """Success rate and per-pose times [s] of each solver (pose -> q or None). The solvers take turns on each
    pose, so that load from other processes on a shared machine falls on all of them alike."""
    for solve in solvers.values():
        solve(poses[0])  # warm-up (solver construction, caches)
    times = {name: np.empty(len(poses)) for name in solvers}
    ok = {name: np.zeros(len(poses), dtype=bool) for name in solvers}
    for i, pose in enumerate(poses):
        for name, solve in solvers.items():
            start = time.perf_counter()
            q = solve(pose)
            times[name][i] = time.perf_counter() - start
            ok[name][i] = _success(chain, q, pose)
    return {name: (float(ok[name].mean()), times[name]) for name in solvers}


def _row(label: str, success: float, times: np.ndarray, note: str = "") -> Row:
    return (
        label,
        f"{success * 100:.1f}%",
        f"{np.median(times) * 1e3:.2f} ms median, p99 {np.percentile(times, 99) * 1e3:.1f} ms",
        note,
    )


def _ipopt(chain: Chain, closed_form: bool, presolve: bool = True) -> Callable[[np.ndarray], np.ndarray | None]:
    def solve(pose: np.ndarray) -> np.ndarray | None:
        result = solve_ipopt(chain, pose, IpoptIKInput(closed_form_start=closed_form, presolve=presolve))
        return result.solutions[0].q if result.solutions else None

    return solve


def _mink(chain: Chain) -> Callable[[np.ndarray], np.ndarray | None]:
    def solve(pose: np.ndarray) -> np.ndarray | None:
        result = solve_mink(chain, pose)
        return result.solutions[0].q if result.solutions else None

    return solve


def _tracik(chain: Chain, timeout: float) -> tuple[Callable[[np.ndarray], np.ndarray | None] | None, str]:
    """TRAC-IK from a URDF of the same chain, seeded at the limits' centre; (None, why) if unavailable."""
    try:
        import pytracik
    except ImportError as exc:
        return None, f"pytracik not importable: {exc}"
    solver = pytracik.TRAC_IK("base_link", "hand", chain_urdf(chain), timeout, TRACIK_EPS, pytracik.SolveType.Speed)
    seed = chain.centre()

    def solve(pose: np.ndarray) -> np.ndarray | None:
        w, x, y, z = matrix_to_quaternion(pose[:3, :3])
        out = np.asarray(pytracik.ik(solver, seed, *pose[:3, 3], x, y, z, w))
        return out[1:] if out[0] >= 0 else None  # out[0]: TRAC-IK's return code (< 0: no solution)

    return solve, f"Speed, timeout {timeout * 1e3:.0f} ms, eps {TRACIK_EPS:g}"


def _closed_form(model_spec: str) -> Callable[[np.ndarray], np.ndarray | None]:
    model = load_model(model_spec)

    def solve(pose: np.ndarray) -> np.ndarray | None:
        resolution = resolve(model, pose[None])
        branch = int(resolution.best_branch[0])
        return None if branch < 0 else resolution.best_q[0, branch]

    return solve


def _jit_rows(chain: Chain, poses: np.ndarray) -> list[Row]:
    """One IPOPT solve from the limits' centre, with and without CasADi's JIT (C code compiled by gcc)."""
    nlp = ipopt_problem.problem(chain, "free").nlp
    spec = IpoptIKInput().validated(chain)
    rows: list[Row] = []
    for label, extra in (
        ("IPOPT, 1 start, SX virtual machine", {}),
        ("IPOPT, 1 start, CasADi JIT (gcc -O2)", {"jit": True, "compiler": "shell", "jit_options": {"flags": ["-O2"]}}),
    ):
        options = {**ipopt_problem.ipopt_options(10.0), **extra}
        start = time.perf_counter()
        try:
            solver = ca.nlpsol("bench", "ipopt", nlp, options)
        except RuntimeError as exc:  # no C compiler
            rows.append((label, "-", "-", f"unavailable: {str(exc).splitlines()[0][:60]}"))
            continue
        build = time.perf_counter() - start
        times, evaluation = [], []
        for pose in poses:
            parameters = ipopt_problem.parameters(chain, pose, spec, True)
            begin = time.perf_counter()
            solver(x0=chain.centre(), p=parameters, lbx=chain.lower, ubx=chain.upper)
            times.append(time.perf_counter() - begin)
            stats = solver.stats()
            evaluation.append(sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_")))
        rows.append(
            (
                label,
                "",
                f"{np.median(times) * 1e3:.2f} ms median",
                f"build {build:.2f} s; function evaluations {np.median(evaluation) * 1e3:.2f} ms of it",
            )
        )
    return rows


def numeric_rows() -> list[Row]:
    count = pose_count()
    rows: list[Row] = []
    models: tuple[tuple[str, str | dict[str, object]], ...] = (
        ("kuka-iiwa14", "kuka-iiwa14"),
        ("Franka Panda", FRANKA_PANDA_SPEC),
    )
    for label, spec in models:
        model = load_model(spec)  # type: ignore[arg-type]
        chain = chain_from_model(model)
        rng = np.random.default_rng(SEED)
        poses = forward_kinematics(model, rng.uniform(model.lower, model.upper, (count, 7))).pose
        solvers: dict[str, Callable[[np.ndarray], np.ndarray | None]] = {
            "ipopt method (Newton presolve + IPOPT)": _ipopt(chain, closed_form=False),
            "IPOPT alone (presolve off)": _ipopt(chain, closed_form=False, presolve=False),
        }
        notes = {
            "ipopt method (Newton presolve + IPOPT)": "32 starts at most, 1 s",
            "IPOPT alone (presolve off)": "same starts",
        }
        if model.srs is not None:
            solvers["ipopt method, closed-form starts"] = _ipopt(chain, closed_form=True)
            solvers["closed form + phi optimisation"] = _closed_form(spec)  # type: ignore[arg-type]
            notes["closed form + phi optimisation"] = "resolve(), max_margin"
        solvers["mink from the limits' centre"] = _mink(chain)
        notes["mink from the limits' centre"] = "one start, dt 0.5 s"
        missing = ""
        for timeout in TRACIK_TIMEOUTS:
            tracik, tracik_note = _tracik(chain, timeout)
            if tracik is None:
                missing = tracik_note
                break
            solvers[f"TRAC-IK (pytracik), {timeout * 1e3:.0f} ms"] = tracik
            notes[f"TRAC-IK (pytracik), {timeout * 1e3:.0f} ms"] = tracik_note
        for name, (success, times) in _run_interleaved(chain, poses, solvers).items():
            rows.append(_row(f"{label}: {name}", success, times, notes.get(name, "")))
        if missing:
            rows.append((f"{label}: TRAC-IK", "-", "-", missing))
    iiwa = chain_from_model(load_model("kuka-iiwa14"))
    rng = np.random.default_rng(SEED + 1)
    jit_poses = forward_kinematics(load_model("kuka-iiwa14"), rng.uniform(iiwa.lower, iiwa.upper, (200, 7))).pose
    rows += _jit_rows(iiwa, jit_poses[: max(20, min(200, count))])
    return rows


HEADER: Row = ("numeric IK, random reachable poses", "success", "time per pose", "notes")


def main() -> None:
    from benchmarks.__main__ import _print

    print(f"{pose_count()} poses per model, success = within limits and residual <= 1e-6 m and 1e-6 rad")
    _print(numeric_rows(), HEADER)


if __name__ == "__main__":
    main()
