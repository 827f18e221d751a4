"""A workspace map as an xarray Dataset, and its Zarr file.

Layout: coordinates ``x``, ``y``, ``z`` [m, the model's world frame]; one (x, y, z) variable per entry of
:data:`swivel.maps.cells.VARIABLES`, each with ``units`` and ``long_name``; ``quaternion`` (orientation,
component) holds the orientations used, ``[w, x, y, z]`` of ``transform_hand_to_world``. The attributes name the
model (id, name, joint names and limits [rad]), the shoulder point and hand reach [m], the orientation set, the
grid and the software versions, so a map file says how it was made.
"""

from __future__ import annotations

from importlib.metadata import version
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.maps.cells import VARIABLES
from swivel.maps.grid import AXES, Grid, hand_reach
from swivel.solvers.closed_form import require_srs

if TYPE_CHECKING:
    import xarray as xr

ORIENTATION_SET = "super-Fibonacci spiral on SO(3) (Alexa, CVPR 2022)"


def _finite_or_none(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None  # JSON attributes hold no infinities


def _attributes(model: ArmModel, grid: Grid, quaternions: FloatArray) -> dict[str, Any]:
    from swivel import __version__  # here: swivel's package imports this module's package

    software = {"swivel": __version__} | {name: version(name) for name in ("dask", "distributed", "xarray", "zarr")}
    return {
        "title": f"Swivel workspace map of {model.id or model.name}",
        "model_id": model.id or "",
        "model_name": model.name,
        "joint_names": model.joint_names,
        "joint_limits_rad": [[_finite_or_none(j.lower), _finite_or_none(j.upper)] for j in model.joints],
        "frame": "the model's world frame (its base frame); positions of the hand (tool) point",
        "shoulder_m": [float(v) for v in require_srs(model).shoulder],
        "hand_reach_m": hand_reach(model),
        "grid": grid.spec(),
        "orientation_set": ORIENTATION_SET,
        "orientation_count": int(quaternions.shape[0]),
        "orientations_wxyz": quaternions.tolist(),
        "objective": "max_margin: the largest smallest normalised distance of a phi-dependent joint to its limit",
        "units": {name: spec[1] for name, spec in VARIABLES.items()} | {axis: "m" for axis in AXES},
        "software": software,
    }


def map_dataset(model: ArmModel, grid: Grid, quaternions: FloatArray, values: dict[str, np.ndarray]) -> xr.Dataset:
    """The Dataset of a map from the per-cell ``values`` (each (cells,), C order of x, y, z)."""
    import xarray as xr

    coords = {
        axis: (axis, coordinate, {"units": "m", "long_name": f"hand position {axis}", "axis": axis.upper()})
        for axis, coordinate in zip(AXES, (grid.x, grid.y, grid.z), strict=True)
    }
    data: dict[str, Any] = {
        name: (AXES, np.asarray(values[name], dtype=dtype).reshape(grid.shape), {"units": unit, "long_name": text})
        for name, (dtype, unit, text) in VARIABLES.items()
    }
    data["quaternion"] = (
        ("orientation", "component"),
        quaternions,
        {"units": "1", "long_name": "hand orientations used: components w, x, y, z of transform_hand_to_world"},
    )
    return xr.Dataset(data, coords=coords, attrs=_attributes(model, grid, quaternions))


def _is_zarr_store(path: Path) -> bool:
    return (path / "zarr.json").is_file() or (path / ".zgroup").is_file()


def check_target(path: str | Path) -> Path:
    """``path`` as a Path if a map may be written there: new, or an existing Zarr store (replaced).

    Raises:
        InvalidInputError: ``path`` exists and is not a Zarr store (nothing else is ever overwritten).
    """
    target = Path(path)
    if target.exists() and not _is_zarr_store(target):
        raise InvalidInputError(f"{target} exists and is not a Zarr store; not overwriting it")
    return target


def write_map(dataset: xr.Dataset, path: str | Path) -> Path:
    """Write ``dataset`` to a Zarr store at ``path`` (see :func:`check_target`)."""
    target = check_target(path)
    encoding = {name: {"chunks": tuple(min(n, 64) for n in dataset[name].shape)} for name in VARIABLES}
    dataset.to_zarr(target, mode="w", encoding=encoding, consolidated=False, zarr_format=3)
    return target


def open_map(path: str | Path) -> xr.Dataset:
    """A map written by :func:`write_map`, loaded into memory."""
    import xarray as xr

    target = Path(path)
    if not _is_zarr_store(target):
        raise InvalidInputError(f"{target} is not a Zarr store")
    with xr.open_zarr(target, consolidated=False) as dataset:
        loaded: xr.Dataset = dataset.load()
    return loaded
