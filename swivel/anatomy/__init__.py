"""Anatomical readings of arm configurations (ISB and MoBL-ARMS angles) and the bridge to OpenSim."""

from swivel.anatomy.angles import (
    ISB_NAMES,
    MOBL_NAMES,
    AnatomicalAngles,
    anatomical_angles,
    angles_from_geometry,
    isb_to_mobl,
    mobl_to_isb,
    model_side,
)
from swivel.anatomy.inverse import InverseAngles, configuration_from_angles

__all__ = [
    "ISB_NAMES",
    "MOBL_NAMES",
    "AnatomicalAngles",
    "InverseAngles",
    "anatomical_angles",
    "angles_from_geometry",
    "configuration_from_angles",
    "isb_to_mobl",
    "mobl_to_isb",
    "model_side",
]
