"""How exactly Swivel's MoBL-ARMS coordinates pose the MoBL-ARMS model itself (Saul et al. 2015), in OpenSim.

Not part of ``make bench``: it needs a MoBL-ARMS .osim, which Swivel does not ship (its own licence). Usage:

    python -m benchmarks.mobl_arms_mapping PATH/TO/MoBL_ARMS.osim [N]

For N random postures of the right arm (ISB angles inside MoBL's ranges) it sets the coordinates Swivel reports
(``swivel.anatomy``) on the MoBL model, and compares the orientation of MoBL's humerus, radius and hand bodies
in its thorax (relative to their orientation at all-zero coordinates) with the segment frames Swivel's angles
describe (relative to theirs at zero): the angle of the rotation between the two, per segment. Run in a child
process of its own because ``import opensim`` breaks CasADi (see tests/osim_worker.py).
"""

from __future__ import annotations

import sys

import numpy as np

from swivel.anatomy import MOBL_NAMES, mobl_to_isb
from swivel.anatomy.angles import posture_frames
from swivel.anatomy.euler import rotations
from swivel.kinematics.rotations import rotation_angle

RANGES_DEG = {  # MoBL-ARMS coordinate ranges, a little inside (domain references section 1.4)
    "elv_angle": (-80, 120),
    "shoulder_elv": (10, 150),
    "shoulder_rot": (-80, 15),
    "elbow_flexion": (5, 125),
    "pro_sup": (-80, 80),
    "deviation": (-8, 22),
    "flexion": (-60, 60),
}
#: Coordinates the model at hand may hold fixed: the OpenSim copy of MoBL-ARMS measured here keeps ``deviation``
#: and ``flexion`` at 0 through assembly (the wrist has no free coordinates), so its postures keep them at 0.
FIXED = ("deviation", "flexion")
BODIES = ("humerus", "radius", "hand")


def _rotation(body, state):  # type: ignore[no-untyped-def]
    r = body.getTransformInGround(state).R()
    return np.array([[r.get(i, j) for j in range(3)] for i in range(3)])


def measure(path: str, count: int) -> dict[str, np.ndarray]:
    import opensim as osim

    osim.Logger.setLevelString("error")
    osim.Logger.removeFileSink()
    model = osim.Model(path)
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    thorax = model.getBodySet().get("thorax")

    def pose(values: np.ndarray) -> dict[str, np.ndarray]:
        for name, value in zip(MOBL_NAMES, values, strict=True):
            coordinates.get(name).setLocked(state, False)
            coordinates.get(name).setValue(state, float(value), False)
        model.assemble(state)
        model.realizePosition(state)
        base = _rotation(thorax, state)
        return {b: base.T @ _rotation(model.getBodySet().get(b), state) for b in BODIES}

    zero = pose(np.zeros(7))
    rng = np.random.default_rng(2015)
    low, high = (np.radians([RANGES_DEG[n][k] for n in MOBL_NAMES]) for k in (0, 1))
    mobl = rng.uniform(low, high, size=(count, 7))
    mobl[:, [MOBL_NAMES.index(n) for n in FIXED]] = 0.0
    isb, isb0 = mobl_to_isb(mobl), mobl_to_isb(np.zeros((1, 7)))
    humerus, forearm, hand = posture_frames(isb)
    _, forearm0, hand0 = posture_frames(isb0)
    radius = forearm @ rotations("y", isb[:, 4] + np.pi / 2)  # the forearm frame turned by the pronation
    radius0 = forearm0 @ rotations("y", isb0[:, 4] + np.pi / 2)
    ours = {"humerus": humerus, "radius": radius @ radius0[0].T, "hand": hand @ hand0[0].T}
    errors = {b: np.empty(count) for b in BODIES}
    for k in range(count):
        theirs = pose(mobl[k])
        held = [abs(coordinates.get(n).getValue(state) - mobl[k, MOBL_NAMES.index(n)]) for n in MOBL_NAMES]
        assert max(held) < 1e-6, f"the model did not take the coordinates {dict(zip(MOBL_NAMES, held, strict=True))}"
        for b in BODIES:
            errors[b][k] = rotation_angle(theirs[b] @ zero[b].T, ours[b][k])
    return errors


if __name__ == "__main__":
    errors = measure(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 200)
    for body, values in errors.items():
        deg = np.degrees(values)
        median, high = np.median(deg), np.percentile(deg, 95)
        print(f"{body:8s} orientation error [deg]: median {median:.2f}, 95th pct {high:.2f}, max {deg.max():.2f}")
