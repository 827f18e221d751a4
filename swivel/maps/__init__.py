"""Workspace and reachability maps: per cell of a grid of hand positions, over a set of hand orientations, the
fraction reachable inside the joint limits, the feasible swivel-angle measure and the best limit margin;
computed in chunks on a Dask ``distributed`` cluster, stored as an xarray Dataset in Zarr, drawn as slices.

    >>> import swivel, swivel.maps as maps
    >>> arm = swivel.load_model("human-arm-left")
    >>> run = maps.compute_map(arm, maps.parse_grid("-0.6:0.6:13,-0.6:0.6:13,0:0:1"), 32, workers=2)
    >>> maps.write_map(run.dataset, "map.zarr"); png = maps.slice_plot(run.dataset)

The local cluster's workers are threads of this process (the kernels release the GIL) unless
``processes=True``; a script that starts worker processes must do it under ``if __name__ == "__main__":``
(they re-import the main module). ``client=`` takes an existing ``distributed.Client``.
"""

from swivel.maps.cells import VARIABLES, map_cells
from swivel.maps.compute import MapRun, compute_map, dask_client, map_in_process, orientation_set
from swivel.maps.dataset import map_dataset, open_map, write_map
from swivel.maps.grid import MAX_CELLS, MAX_POSES, Grid, default_grid, hand_reach, parse_grid
from swivel.maps.orientations import MAX_ORIENTATIONS, super_fibonacci
from swivel.maps.plot import slice_plot

__all__ = [
    "MAX_CELLS",
    "MAX_ORIENTATIONS",
    "MAX_POSES",
    "VARIABLES",
    "Grid",
    "MapRun",
    "compute_map",
    "dask_client",
    "default_grid",
    "hand_reach",
    "map_cells",
    "map_dataset",
    "map_in_process",
    "open_map",
    "orientation_set",
    "parse_grid",
    "slice_plot",
    "super_fibonacci",
    "write_map",
]
