"""An OpenSim 4 model (.osim) of any Swivel chain: the DH chain as bodies and pin joints, with marker points.

The chain ``F_0 Rz(t_1 + o_1) F_1 ... Rz(t_7 + o_7) F_7`` (``swivel.kinematics.model``) becomes, for each joint i,
a body ``link<i>`` whose frame is joint frame J_i and a ``PinJoint`` (rotation about the common z axis) from
``link<i-1>`` (``ground`` for i = 1) with the parent offset frame ``F_{i-1} Rz(o_i)`` (the DH transform, with the
model's base in F_0) and no child offset. Each joint's coordinate carries the Swivel joint's name, its limits as
the range (clamped; an unlimited joint gets [-2 pi, 2 pi], unclamped) and its default value (0, or the nearest
limit when 0 is outside). OpenSim's ground is the model's world frame, so the coordinates, the markers and
Swivel's FK agree exactly (tested with the ``opensim`` package to 1e-9 m).

Markers: ``shoulder`` (on link2), ``elbow`` (link4), ``wrist`` (link6), ``hand`` (link7) at Swivel's FK points,
and ``hand_x``, ``hand_y`` a short distance (:data:`AXIS_MARKER_OFFSET`) along the hand frame's x and y axes,
which fix the hand's rotation about its own axis for OpenSim's inverse kinematics. A ``hand_frame``
(PhysicalOffsetFrame on link7) is the tool frame. The bodies carry placeholder inertia (:data:`LINK_MASS`): the
model is for kinematics (playing motions, IK), not dynamics.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray, homogeneous

#: OpenSim document version written (4.0: readable by every OpenSim 4).
DOCUMENT_VERSION = "40000"
#: Distance [m] of the hand_x and hand_y markers from the hand point, along the hand frame's axes.
AXIS_MARKER_OFFSET = 0.05
#: Placeholder mass [kg] and principal moments of inertia [kg m^2] of every link.
LINK_MASS = 0.1
LINK_INERTIA = 1e-4
#: Range of an unlimited coordinate [rad].
UNLIMITED_RANGE = 2 * np.pi
#: The markers, in the order of .trc files; where each sits is :func:`marker_locations`.
MARKER_NAMES = ("shoulder", "elbow", "wrist", "hand", "hand_x", "hand_y")


def _number(value: float) -> str:
    return repr(float(value))


def _vector(values: FloatArray) -> str:
    return " ".join(_number(v) for v in values)


def body_fixed_xyz(rotation: FloatArray) -> FloatArray:
    """Angles (a, b, c) [rad] of ``R = Rx(a) Ry(b) Rz(c)``, OpenSim's frame orientation (body-fixed X-Y-Z)."""
    b = np.arctan2(rotation[0, 2], np.hypot(rotation[0, 0], rotation[0, 1]))
    if np.hypot(rotation[0, 0], rotation[0, 1]) < 1e-12:  # gimbal: c = 0 and a takes the whole rotation
        return np.array([np.arctan2(rotation[2, 1], rotation[1, 1]), b, 0.0])
    a = np.arctan2(-rotation[1, 2], rotation[2, 2])
    c = np.arctan2(-rotation[0, 1], rotation[0, 0])
    return np.array([a, b, c])


def joint_offsets(model: ArmModel) -> FloatArray:
    """Parent offset frames ``F_{i-1} Rz(o_i)`` (7, 4, 4): joint i's frame in link i-1 (ground for i = 1)."""
    fused = model.fused_transforms
    return np.stack(
        [
            fused[i] @ homogeneous(np.array([[np.cos(o), -np.sin(o), 0], [np.sin(o), np.cos(o), 0], [0, 0, 1.0]]))
            for i, o in enumerate(model.theta_offsets)
        ]
    )


def marker_locations(model: ArmModel) -> dict[str, tuple[int, FloatArray]]:
    """Each marker's link (1..7) and position in that link's frame [m]."""
    points = model.points
    tool = model.fused_transforms[-1]
    return {
        "shoulder": (2, points.shoulder_in_j2),
        "elbow": (4, points.elbow_in_j4),
        "wrist": (6, points.wrist_in_j6),
        "hand": (7, tool[:3, 3]),
        "hand_x": (7, tool[:3, 3] + AXIS_MARKER_OFFSET * tool[:3, 0]),
        "hand_y": (7, tool[:3, 3] + AXIS_MARKER_OFFSET * tool[:3, 1]),
    }


def _sub(parent: ET.Element, tag: str, text: str | None = None, **attributes: str) -> ET.Element:
    element = ET.SubElement(parent, tag, attributes)
    if text is not None:
        element.text = text
    return element


def _offset_frame(parent: ET.Element, name: str, socket: str, transform: FloatArray) -> None:
    frame = _sub(parent, "PhysicalOffsetFrame", name=name)
    _sub(frame, "socket_parent", socket)
    _sub(frame, "translation", _vector(transform[:3, 3]))
    _sub(frame, "orientation", _vector(body_fixed_xyz(transform[:3, :3])))


def _coordinate(parent: ET.Element, model: ArmModel, index: int, clamped: bool) -> None:
    joint = model.joints[index]
    limited = bool(np.isfinite(joint.lower) and np.isfinite(joint.upper))
    lower = joint.lower if np.isfinite(joint.lower) else -UNLIMITED_RANGE
    upper = joint.upper if np.isfinite(joint.upper) else UNLIMITED_RANGE
    coordinate = _sub(parent, "Coordinate", name=joint.name)
    _sub(coordinate, "default_value", _number(min(max(0.0, lower), upper)))
    _sub(coordinate, "range", f"{_number(lower)} {_number(upper)}")
    _sub(coordinate, "clamped", "true" if clamped and limited else "false")


def _bodies(model_element: ET.Element, model: ArmModel) -> None:
    objects = _sub(_sub(model_element, "BodySet", name="bodyset"), "objects")
    for i in range(1, model.dof + 1):
        body = _sub(objects, "Body", name=f"link{i}")
        _sub(body, "mass", _number(LINK_MASS))
        _sub(body, "mass_center", "0 0 0")
        _sub(body, "inertia", f"{LINK_INERTIA} {LINK_INERTIA} {LINK_INERTIA} 0 0 0")
        if i == model.dof:
            components = _sub(body, "components")
            _offset_frame(components, "hand_frame", "..", model.fused_transforms[-1])


def _joints(model_element: ET.Element, model: ArmModel, clamped: bool) -> None:
    objects = _sub(_sub(model_element, "JointSet", name="jointset"), "objects")
    for i, offset in enumerate(joint_offsets(model)):
        parent = "/ground" if i == 0 else f"/bodyset/link{i}"
        joint = _sub(objects, "PinJoint", name=f"{model.joints[i].name}_joint")
        _sub(joint, "socket_parent_frame", f"link{i}_offset" if i else "ground_offset")
        _sub(joint, "socket_child_frame", f"link{i + 1}_frame")
        _coordinate(_sub(joint, "coordinates"), model, i, clamped)
        frames = _sub(joint, "frames")
        _offset_frame(frames, f"link{i}_offset" if i else "ground_offset", parent, offset)
        _offset_frame(frames, f"link{i + 1}_frame", f"/bodyset/link{i + 1}", np.eye(4))


def _markers(model_element: ET.Element, model: ArmModel) -> None:
    objects = _sub(_sub(model_element, "MarkerSet", name="markerset"), "objects")
    for name, (link, location) in marker_locations(model).items():
        marker = _sub(objects, "Marker", name=name)
        _sub(marker, "socket_parent_frame", f"/bodyset/link{link}")
        _sub(marker, "location", _vector(location))
        _sub(marker, "fixed", "true")


def osim_model(model: ArmModel, clamped: bool = False) -> str:
    """The OpenSim 4 model document (XML text) of ``model`` (see the module docstring).

    Args:
        model: Any Swivel chain.
        clamped: Have OpenSim clamp each limited coordinate to its range.

    Returns:
        The .osim XML text.
    """
    document = ET.Element("OpenSimDocument", Version=DOCUMENT_VERSION)
    element = _sub(document, "Model", name=model.id or model.name)
    _sub(element, "credits", "Exported by Swivel from the model's Denavit-Hartenberg chain")
    _sub(element, "length_units", "meters")
    _sub(element, "force_units", "N")
    _sub(element, "gravity", "0 0 -9.8066499999999994")
    _bodies(element, model)
    _joints(element, model, clamped)
    _markers(element, model)
    ET.indent(document, space="\t")
    return '<?xml version="1.0" encoding="UTF-8" ?>\n' + ET.tostring(document, encoding="unicode") + "\n"
