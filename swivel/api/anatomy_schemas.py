"""Schemas of the anatomy routes: anatomical angles (ISB, MoBL-ARMS) and the OpenSim model export."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from swivel.api.schemas import JointVector, ModelRef, Strict, _examples

Angle = Annotated[float, Field(ge=-1e4, le=1e4, description="[rad], or [deg] with degrees")]


class ISBAngles(Strict):
    """ISB angles (Wu et al. 2005); conventions in ``swivel/anatomy/angles.py`` and docs/opensim.md."""

    plane_of_elevation: Angle = Field(description="thoracohumeral Y-X-Y first angle: 0 abduction, +90 deg flexion")
    elevation: Angle = Field(description="0 hanging, 90 deg horizontal, 180 deg overhead")
    axial_rotation: Angle = Field(description="Y-X-Y third angle, internal rotation positive")
    elbow_flexion: Angle = Field(description="0 fully extended")
    pronation: Angle = Field(description="0 at neutral (thumb up), pronation positive, supination negative")
    wrist_flexion: Angle = Field(description="toward the palm positive, extension negative")
    wrist_deviation: Angle = Field(description="ulnar positive, radial negative")


class MoBLAngles(Strict):
    """MoBL-ARMS coordinates (Saul et al. 2015) on the model's nominal axes."""

    elv_angle: Angle
    shoulder_elv: Angle
    shoulder_rot: Angle = Field(description="axial rotation measured with the plane of elevation undone")
    elbow_flexion: Angle
    pro_sup: Angle = Field(description="0 at neutral, pronation positive")
    deviation: Angle = Field(description="ulnar positive")
    flexion: Angle = Field(description="palmar flexion positive")


class JointAnglesRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {"model": "human-arm-left", "q": [0.1745, 1.3963, 0.3491, 0.6981, 0.7854, 0.1745, 0.0]},
            {"model": "human-arm-right", "qs": [[0, 0, 0, 0, 0, 0, 0], [0, 90, 0, 90, 90, 0, 0]], "degrees": True},
            {
                "model": "human-arm-left",
                "mobl_arms": {
                    "elv_angle": 80,
                    "shoulder_elv": 80,
                    "shoulder_rot": 10,
                    "elbow_flexion": 40,
                    "pro_sup": -45,
                    "deviation": 0,
                    "flexion": 10,
                },
                "degrees": True,
            },
        )
    )

    model: ModelRef
    q: JointVector | None = Field(None, description="one configuration [rad, or deg with degrees]")
    qs: Annotated[list[JointVector], Field(min_length=1, max_length=100_000)] | None = Field(
        None, description="many configurations (at most SWIVEL_MAX_BATCH_POSES)"
    )
    isb: ISBAngles | None = Field(None, description="inverse: the joint values that give these ISB angles")
    mobl_arms: MoBLAngles | None = Field(None, description="inverse: the joint values that give these coordinates")
    side: Literal["left", "right"] | None = Field(
        None, description="the arm's side; from the model for the built-in human arms, required for other models"
    )
    degrees: bool = Field(False, description="every angle in and out in degrees")

    @model_validator(mode="after")
    def _one_input(self) -> JointAnglesRequest:
        given = [name for name in ("q", "qs", "isb", "mobl_arms") if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of q, qs, isb, mobl_arms (got {', '.join(given) or 'none'})")
        return self


class InverseOut(BaseModel):
    position_residual: float = Field(description="largest distance [m] of the elbow, wrist, hand from the posture's")
    orientation_residual: float = Field(description="hand-frame angle to the posture's [rad, or deg with degrees]")
    within_limits: bool


class JointAnglesOut(BaseModel):
    q: list[float] = Field(description="joint values [rad, or deg with degrees]: given, or solved (inverse)")
    isb: ISBAngles
    mobl_arms: MoBLAngles
    singular: list[Literal["shoulder", "elbow", "wrist"]] = Field(
        description="shoulder: elevation 0 or 180 deg (plane of elevation set to 0); elbow: straight (the humerus's "
        "rotation from the chain's elbow axis); wrist: flexion +-90 deg (deviation set to 0)"
    )
    inverse: InverseOut | None = Field(None, description="with isb or mobl_arms: how exactly q realises them")


class JointAnglesResponse(BaseModel):
    side: Literal["left", "right"]
    degrees: bool
    configurations: list[JointAnglesOut]


class OsimRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples({"model": {"id": "human-arm-right", "height": 1.68}}, {"model": "kuka-iiwa14"})
    )

    model: ModelRef
    clamped: bool = Field(False, description="have OpenSim clamp the coordinates to their ranges")
