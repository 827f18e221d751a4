"""The bridge to OpenSim: the model of a chain (.osim) and marker trajectories (.trc)."""

from swivel.osim.markers import marker_trajectories, to_trc
from swivel.osim.model import MARKER_NAMES, osim_model

__all__ = ["MARKER_NAMES", "marker_trajectories", "osim_model", "to_trc"]
