"""URDF in and out: the serial chain between a named base and tip link, as a :class:`Chain`; and a URDF of any
chain (for tools such as TRAC-IK that read URDF).

Parsing is safe: ``defusedxml`` refuses DOCTYPE declarations, entities and external references (no billion
laughs, no file or network access), and the text is capped at :data:`MAX_URDF_BYTES`. Revolute and continuous
joints become chain joints (continuous: unlimited); fixed joints are folded into the constant transforms;
any other joint type on the path (prismatic, floating, planar) or a mimic joint is rejected.

URDF kinematics: a joint's ``origin`` (xyz [m], rpy [rad] = ``Rz(yaw) Ry(pitch) Rx(roll)``) places the joint
frame in the parent link's frame; the child link's frame is the joint frame rotated about ``axis`` by q.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from xml.etree.ElementTree import Element

import defusedxml
import defusedxml.ElementTree as SafeET
import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import DEFAULT_VELOCITY, Chain, axis_rotation

#: Largest URDF accepted [bytes].
MAX_URDF_BYTES = 2_000_000


def rpy_matrix(roll: float, pitch: float, yaw: float) -> FloatArray:
    """URDF's fixed-axis roll-pitch-yaw rotation ``Rz(yaw) Ry(pitch) Rx(roll)`` (3, 3)."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def matrix_rpy(rotation: FloatArray) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] with ``rpy_matrix(*matrix_rpy(R)) == R`` (at pitch = +-pi/2 roll takes it all)."""
    pitch = float(np.arctan2(-rotation[2, 0], np.hypot(rotation[0, 0], rotation[1, 0])))
    if np.hypot(rotation[0, 0], rotation[1, 0]) < 1e-12:  # gimbal: only roll -+ yaw is defined
        return float(np.arctan2(-rotation[1, 2], rotation[1, 1])), pitch, 0.0
    return float(np.arctan2(rotation[2, 1], rotation[2, 2])), pitch, float(np.arctan2(rotation[1, 0], rotation[0, 0]))


def _floats(text: str | None, count: int, default: tuple[float, ...], what: str) -> FloatArray:
    if text is None:
        return np.array(default, dtype=float)
    try:
        values = np.array([float(v) for v in text.split()])
    except ValueError as exc:
        raise InvalidModelError(f"{what}: {text!r} is not {count} numbers") from exc
    if values.shape != (count,) or not np.all(np.isfinite(values)):
        raise InvalidModelError(f"{what}: {text!r} is not {count} finite numbers")
    return values


def _origin(joint: Element, name: str) -> FloatArray:
    origin = joint.find("origin")
    xyz = _floats(None if origin is None else origin.get("xyz"), 3, (0.0, 0.0, 0.0), f"joint {name} origin xyz")
    rpy = _floats(None if origin is None else origin.get("rpy"), 3, (0.0, 0.0, 0.0), f"joint {name} origin rpy")
    out = np.eye(4)
    out[:3, :3] = rpy_matrix(*rpy)
    out[:3, 3] = xyz
    return out


@dataclass(frozen=True)
class _Joint:
    name: str
    kind: str
    parent: str
    child: str
    origin: FloatArray
    element: Element


def _joints(root: Element) -> dict[str, _Joint]:
    """Joints keyed by their child link."""
    by_child: dict[str, _Joint] = {}
    for element in root.iter("joint"):
        if element.find("parent") is None or element.find("child") is None:
            continue  # e.g. transmission <joint> references
        name = element.get("name") or "?"
        parent, child = element.find("parent"), element.find("child")
        assert parent is not None and child is not None
        joint = _Joint(
            name,
            element.get("type", ""),
            parent.get("link", ""),
            child.get("link", ""),
            _origin(element, name),
            element,
        )
        if joint.child in by_child:
            raise InvalidModelError(f"link {joint.child!r} is the child of two joints: the URDF is not a tree")
        by_child[joint.child] = joint
    return by_child


def _path(by_child: dict[str, _Joint], base_link: str, tip_link: str, links: set[str]) -> list[_Joint]:
    for link in (base_link, tip_link):
        if link not in links:
            raise InvalidModelError(f"the URDF has no link {link!r}")
    path: list[_Joint] = []
    link = tip_link
    while link != base_link:
        joint = by_child.get(link)
        if joint is None:
            raise InvalidModelError(f"link {tip_link!r} does not descend from link {base_link!r}")
        path.append(joint)
        link = joint.parent
        if len(path) > len(by_child):
            raise InvalidModelError("the URDF's joints form a cycle")
    return path[::-1]


def _limits(joint: _Joint) -> tuple[float, float, float]:
    limit = joint.element.find("limit")
    velocity = DEFAULT_VELOCITY
    if limit is not None and limit.get("velocity") is not None:
        velocity = float(_floats(limit.get("velocity"), 1, (0.0,), f"joint {joint.name} velocity")[0])
        if velocity <= 0:
            velocity = DEFAULT_VELOCITY  # URDFs often write 0 for "unknown"
    if joint.kind == "continuous":
        return -np.inf, np.inf, velocity
    if limit is None:
        raise InvalidModelError(f"revolute joint {joint.name!r} has no <limit>")
    lower = float(_floats(limit.get("lower"), 1, (0.0,), f"joint {joint.name} lower")[0])
    upper = float(_floats(limit.get("upper"), 1, (0.0,), f"joint {joint.name} upper")[0])
    if lower > upper:
        raise InvalidModelError(f"joint {joint.name!r}: lower limit {lower} exceeds upper limit {upper}")
    return lower, upper, velocity


@lru_cache(maxsize=16)
def chain_from_urdf(urdf: str, base_link: str, tip_link: str) -> Chain:
    """The revolute chain from ``base_link`` to ``tip_link`` of a URDF text (cached per text and links).

    The world frame is ``base_link``'s frame; the hand frame is ``tip_link``'s.

    Raises:
        InvalidModelError: unsafe or malformed XML, missing links, unsupported joints, or not 6 to 10 joints.
    """
    if len(urdf.encode()) > MAX_URDF_BYTES:
        raise InvalidModelError(f"the URDF exceeds {MAX_URDF_BYTES} bytes")
    try:
        root = SafeET.fromstring(urdf, forbid_dtd=True)
    except defusedxml.DefusedXmlException as exc:
        raise InvalidModelError(f"the URDF is refused: {type(exc).__name__} (DOCTYPE/ENTITY are not allowed)") from exc
    except SafeET.ParseError as exc:
        raise InvalidModelError(f"the URDF is not well-formed XML: {exc}") from exc
    if root.tag != "robot":
        raise InvalidModelError(f"a URDF's root element is <robot>, got <{root.tag}>")
    links = {link.get("name", "") for link in root.iter("link")}
    path = _path(_joints(root), base_link, tip_link, links)
    fixed, axes, lower, upper, velocity, names = [np.eye(4)], [], [], [], [], []
    for joint in path:
        if joint.element.find("mimic") is not None:
            raise InvalidModelError(f"joint {joint.name!r} is a mimic joint: not supported")
        if joint.kind == "fixed":
            fixed[-1] = fixed[-1] @ joint.origin
            continue
        if joint.kind not in ("revolute", "continuous"):
            raise InvalidModelError(
                f"joint {joint.name!r} is {joint.kind or 'untyped'}: only revolute chains are supported"
            )
        axis_element = joint.element.find("axis")
        axis = _floats(
            None if axis_element is None else axis_element.get("xyz"), 3, (1.0, 0.0, 0.0), f"joint {joint.name} axis"
        )
        if np.linalg.norm(axis) < 1e-9:
            raise InvalidModelError(f"joint {joint.name!r} has a zero axis")
        fixed[-1] = fixed[-1] @ joint.origin
        fixed.append(np.eye(4))
        axes.append(axis / np.linalg.norm(axis))
        lo, hi, v = _limits(joint)
        lower.append(lo)
        upper.append(hi)
        velocity.append(v)
        names.append(joint.name)
    return Chain(
        name=root.get("name") or "URDF chain",
        joint_names=tuple(names),
        fixed=np.stack(fixed),
        axes=np.array(axes).reshape(-1, 3),
        offsets=np.zeros(len(names)),
        lower=np.array(lower),
        upper=np.array(upper),
        velocity=np.array(velocity),
    )


def _origin_xml(transform: FloatArray) -> str:
    xyz = " ".join(repr(float(v)) for v in transform[:3, 3])
    rpy = " ".join(repr(v) for v in matrix_rpy(transform[:3, :3]))
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


def chain_urdf(chain: Chain, base_link: str = "base_link", tip_link: str = "hand") -> str:
    """A URDF of ``chain``: links ``base_link``, ``link1..n``, ``tip_link`` (fixed at the hand frame).

    The joint offsets are folded into the origins, so the URDF's joint values equal the chain's.
    Unlimited joints become ``continuous``.
    """
    lines = [f'<robot name="{_xml_text(chain.name)}">', f'  <link name="{base_link}"/>']
    parent = base_link
    for i in range(chain.dof):
        origin = chain.fixed[i] @ axis_rotation(chain.axes[i], float(chain.offsets[i]))
        limited = np.isfinite(chain.lower[i]) and np.isfinite(chain.upper[i])
        kind = "revolute" if limited else "continuous"
        limit = (
            f'<limit lower="{float(chain.lower[i])!r}" upper="{float(chain.upper[i])!r}" effort="100" '
            f'velocity="{float(chain.velocity[i])!r}"/>'
            if limited
            else f'<limit effort="100" velocity="{float(chain.velocity[i])!r}"/>'
        )
        axis = " ".join(repr(float(v)) for v in chain.axes[i])
        lines += [
            f'  <link name="link{i + 1}"/>',
            f'  <joint name="joint{i + 1}" type="{kind}">',
            f'    <parent link="{parent}"/>',
            f'    <child link="link{i + 1}"/>',
            f"    {_origin_xml(origin)}",
            f'    <axis xyz="{axis}"/>',
            f"    {limit}",
            "  </joint>",
        ]
        parent = f"link{i + 1}"
    lines += [
        f'  <link name="{tip_link}"/>',
        '  <joint name="hand_fixed" type="fixed">',
        f'    <parent link="{parent}"/>',
        f'    <child link="{tip_link}"/>',
        f"    {_origin_xml(chain.fixed[chain.dof])}",
        "  </joint>",
        "</robot>",
    ]
    return "\n".join(lines)


def _xml_text(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")
