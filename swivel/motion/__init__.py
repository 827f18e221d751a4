"""Motion capture in: marker files, filtering, rigid-cluster poses, segment frames, functional joint axes and
centres (SARA, SCoRE, instantaneous and finite helical axes), mean axes with dispersion, and the subtalar
joint models. Joint-agnostic; SI units (metres, radians, seconds) inside."""

from swivel.motion.analysis import AxisAnalysis, Options, Prepared, functional_axis, functional_centre, prepare
from swivel.motion.cluster import ClusterPoses, fit_poses, relative_poses, template_from
from swivel.motion.files import parse_markers, read_markers, write_markers
from swivel.motion.filtering import LowPass, effective_cutoff, lowpass
from swivel.motion.fixed_axis import FixedAxisTest, fixed_axis_test
from swivel.motion.frames import SegmentFrames, segment_frames
from swivel.motion.helical import HelicalAxes, angle_step_pairs, finite_axes, instantaneous_axes
from swivel.motion.markers import MarkerData
from swivel.motion.mean_axis import MeanAxis, PlaneCrossings, mean_axis, plane_crossings
from swivel.motion.sara import JointFit, sara, score
from swivel.motion.subtalar import SubtalarJoint, travel_limit
from swivel.motion.subtalar_fit import PhiFit, identify_phi
from swivel.motion.synthetic import SyntheticTrial, synthetic_trial

__all__ = [
    "AxisAnalysis",
    "ClusterPoses",
    "FixedAxisTest",
    "HelicalAxes",
    "JointFit",
    "LowPass",
    "MarkerData",
    "MeanAxis",
    "Options",
    "PhiFit",
    "PlaneCrossings",
    "Prepared",
    "SegmentFrames",
    "SubtalarJoint",
    "SyntheticTrial",
    "angle_step_pairs",
    "effective_cutoff",
    "finite_axes",
    "fit_poses",
    "fixed_axis_test",
    "functional_axis",
    "functional_centre",
    "identify_phi",
    "instantaneous_axes",
    "lowpass",
    "mean_axis",
    "parse_markers",
    "plane_crossings",
    "prepare",
    "read_markers",
    "relative_poses",
    "sara",
    "score",
    "segment_frames",
    "synthetic_trial",
    "template_from",
    "travel_limit",
    "write_markers",
]
