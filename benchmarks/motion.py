"""Motion-capture benchmarks, each against a plain-numpy baseline in the same run:

- SARA on 10,000 frames of two 4-marker clusters (0.1 mm noise): Swivel's pipeline (mean templates, batched
  Söderkvist-Wedin poses, one SVD of the 30,000 x 6 system) vs a per-frame loop (one 3x3 SVD per frame and
  cluster, template from the first frame) with the same stacked SVD; the axes must agree.
- Reading a 100,000-frame, 8-marker float C3D: ``read_markers`` (ezc3d) vs a numpy reader of the float
  layout (header words, 4 float32 per point and frame); the coordinates must agree exactly.
"""

from __future__ import annotations

import struct
import tempfile
import time
from pathlib import Path

import numpy as np

from swivel.motion import LowPass, Options, functional_axis, prepare, read_markers, synthetic_trial, write_markers

Row = tuple[str, str, str, str]
RUNS = 3


def _best(call):  # type: ignore[no-untyped-def]
    times, result = [], None
    for _ in range(RUNS):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    return min(times), result


def _loop_sara(proximal: np.ndarray, distal: np.ndarray) -> np.ndarray:
    """Baseline: per-frame 3x3 SVD poses against the first frame, then the stacked SVD; the axis direction in
    the lab at frame 0."""
    poses = []
    for cluster in (proximal, distal):
        template = cluster[0] - cluster[0].mean(axis=0)
        rotations, translations = [], []
        for frame in cluster:
            centroid = frame.mean(axis=0)
            u, _, vt = np.linalg.svd((frame - centroid).T @ template)
            rotation = u @ np.diag([1.0, 1.0, np.linalg.det(u @ vt)]) @ vt
            rotations.append(rotation)
            translations.append(centroid)
        poses.append((np.array(rotations), np.array(translations)))
    (r1, _), (r2, _) = poses
    matrix = np.concatenate([r1, -r2], axis=2).reshape(-1, 6)
    _, _, vt = np.linalg.svd(matrix, full_matrices=False)
    n1 = vt[5, :3] / np.linalg.norm(vt[5, :3])
    return np.asarray(r1[0] @ n1)


def sara_rows() -> list[Row]:
    trial = synthetic_trial("hinge", frames=10_000, noise=1e-4, suspended=True, seed=1)
    proximal, distal = trial.markers.select(trial.proximal), trial.markers.select(trial.distal)
    options = Options(lowpass=LowPass(), template="mean")
    ours_time, analysis = _best(lambda: functional_axis(prepare(proximal, distal, 100.0, options), "sara", options))
    first = Options(lowpass=None, template="first")
    first_time, first_analysis = _best(lambda: functional_axis(prepare(proximal, distal, 100.0, first), "sara", first))
    loop_time, loop_direction = _best(lambda: _loop_sara(proximal, distal))
    agree = np.degrees(
        np.arctan2(
            np.linalg.norm(np.cross(first_analysis.direction_lab[0], loop_direction)),
            abs(first_analysis.direction_lab[0] @ loop_direction),
        )
    )
    truth = trial.truth.direction_lab[analysis.prepared.frames[0]]
    error = np.degrees(
        np.arctan2(np.linalg.norm(np.cross(analysis.direction_lab[0], truth)), abs(analysis.direction_lab[0] @ truth))
    )
    return [
        (
            "SARA, 10,000 frames x 2 clusters of 4 (filter, mean templates)",
            f"{ours_time * 1e3:.0f} ms",
            f"{ours_time / loop_time:.2f}x the loop's time",
            f"axis error {error:.4f} deg vs truth",
        ),
        (
            "SARA, same frames, no filter, first-frame templates",
            f"{first_time * 1e3:.0f} ms",
            f"{loop_time / first_time:.1f}x faster than the loop",
            f"axes agree to {agree:.1e} deg",
        ),
        ("  baseline: per-frame 3x3 SVD loop + stacked SVD (numpy)", f"{loop_time * 1e3:.0f} ms", "", ""),
    ]


def _numpy_c3d(path: Path, frames: int) -> tuple[np.ndarray, float]:
    """Baseline reader of a float, Intel-order C3D of ``frames`` frames: header words 1-12 and the point block."""
    data = path.read_bytes()
    points, analogs = struct.unpack_from("<HH", data, 2)
    data_start = struct.unpack_from("<H", data, 16)[0]
    scale, rate = struct.unpack_from("<f", data, 12)[0], struct.unpack_from("<f", data, 20)[0]
    assert scale < 0, "integer C3D: the baseline reads floats only"
    per_frame = 4 * points + analogs
    body = np.frombuffer(data, dtype="<f4", offset=(data_start - 1) * 512)
    values = body[: frames * per_frame].reshape(frames, per_frame)[:, : 4 * points].reshape(frames, points, 4)
    xyz = values[:, :, :3].astype(float)
    xyz[values[:, :, 3] < 0] = np.nan
    return xyz * 1e-3, rate


def c3d_rows() -> list[Row]:
    trial = synthetic_trial("hinge", frames=100_000, noise=1e-4, seed=2)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "long.c3d"
        write_markers(path, trial.markers, units="mm")
        size = path.stat().st_size
        ours_time, markers = _best(lambda: read_markers(path))
        numpy_time, (baseline, rate) = _best(lambda: _numpy_c3d(path, 100_000))
    difference = float(np.nanmax(np.abs(markers.positions - baseline)))
    return [
        (
            f"read C3D, 100,000 frames x 8 markers ({size / 1e6:.1f} MB), ezc3d",
            f"{ours_time * 1e3:.0f} ms",
            f"{ours_time / numpy_time:.1f}x the numpy reader's time",
            f"{markers.frames} frames, max diff {difference:.1e} m, rate {rate:g} Hz",
        ),
        ("  baseline: numpy reader of the float layout", f"{numpy_time * 1e3:.0f} ms", "", ""),
    ]


HEADER: Row = ("motion capture", "time (best of 3)", "ratio", "check")
