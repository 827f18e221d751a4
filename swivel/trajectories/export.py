"""Trajectory files: CSV, JSON and OpenSim motion (.mot).

CSV: a header row ``time,<joint names>`` then positions [rad] (``degrees``: [deg]); with ``derivatives``
the columns ``<name>_qd``, ``<name>_qdd``, ``<name>_qddd`` follow. .mot: OpenSim's Storage layout (name line,
``version=1``, ``nRows``, ``nColumns`` counting time, ``inDegrees=yes``, ``DataType=double``, ``endheader``,
then tab-separated ``time`` and one column per joint in degrees), readable by the legacy Storage reader and
the OpenSim 4 table adapters.
"""

from __future__ import annotations

import io
import json
from collections.abc import Sequence
from typing import Any

import numpy as np

from swivel.trajectories.samples import Samples

FORMATS = ("csv", "json", "mot")


def to_csv(names: Sequence[str], samples: Samples, degrees: bool = False, derivatives: bool = False) -> str:
    """CSV text of the samples (positions, optionally derivatives; radians unless ``degrees``)."""
    scale = np.degrees(1.0) if degrees else 1.0
    columns = [samples.t[:, None], samples.q * scale]
    header = ["time", *names]
    if derivatives:
        for suffix, values in (("qd", samples.qd), ("qdd", samples.qdd), ("qddd", samples.qddd)):
            columns.append(values * scale)
            header += [f"{name}_{suffix}" for name in names]
    buffer = io.StringIO()
    buffer.write(",".join(header) + "\n")
    np.savetxt(buffer, np.hstack(columns), delimiter=",", fmt="%.10g")
    return buffer.getvalue()


def to_mot(names: Sequence[str], samples: Samples, title: str = "Coordinates") -> str:
    """OpenSim motion text: time [s] and each joint in degrees."""
    rows = np.hstack([samples.t[:, None], np.degrees(samples.q)])
    header = [
        title,
        "version=1",
        f"nRows={rows.shape[0]}",
        f"nColumns={rows.shape[1]}",
        "inDegrees=yes",
        "DataType=double",
        "",
        "Units are S.I. units (second, meters, Newtons, ...)",
        "Angles are in degrees.",
        "",
        "endheader",
        "\t".join(["time", *names]),
    ]
    buffer = io.StringIO()
    buffer.write("\n".join(header) + "\n")
    np.savetxt(buffer, rows, delimiter="\t", fmt="%.10f")
    return buffer.getvalue()


def to_json(body: dict[str, Any]) -> str:
    """The response body of the trajectory endpoints, as JSON text."""
    return json.dumps(body, separators=(",", ":")) + "\n"
