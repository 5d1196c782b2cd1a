"""Schema ``lhb_coach``: the LHB light-weight broad-gauge coach of seed 001 and its five suspension arrangements.

The seed gives each arrangement as a *specific deflection* (static deflection per tonne-force of coach weight,
cm per MP) and its primary : secondary split (sec. 9.5); with the coach weight this fixes the static
deflection and the stiffness of each stage. Geometry from Plates I-II; what the seed does not give (bogie mass,
bogie-centre distance, inertia, damping) is assumed with a reason in the parameter file.

Lateral: the bolster (laminated springs, or coil springs on a spring plank) hangs from the bogie frame on
shackles, a pendulum of lateral stiffness ``W / l`` for the weight ``W`` it carries (seed 001, 4.2.2, eq. 1);
coil springs add their lateral shear stiffness in series. The ``[lateral]`` block is the coach's
``bogie_vehicle_lateral`` set (arrangement A2, :class:`~raildyn.params.schemas.lateral.BogieVehicleLateralParams`;
``params.load("lhb_coach").part("lateral")``) from which the case derives the 17-DOF lateral model of every
arrangement: one file for the vertical and the lateral analyses (issue 13). ``lateral_params`` may name another
``bogie_vehicle_lateral`` set (name or path) instead.

Rail joints (``joint_*``): a periodic train of dipped joints every ``rail_length`` in each rail
(:class:`raildyn.track.joints.JointTrain`), square or staggered, with a lateral kink of the same shape.
"""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field, PrivateAttr, model_validator

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import Block, RigidBody
from raildyn.params.schemas.lateral import BogieVehicleLateralParams

__all__ = ["LHBArrangement", "LHBCoachParams"]


class LHBArrangement(Schema):
    """One suspension arrangement (A1, B1, A2, A3, B4)."""

    name: str = Field(description="arrangement name, e.g. 'A3'")
    specific_deflection: Quantity("m/N", gt=0, doc="total static deflection per unit coach weight (cm/t)")
    primary_share: float = Field(gt=0, lt=1, description="primary part of the static deflection (20 : 80 -> 0.2)")
    coach_mass: Quantity("kg", gt=0, doc="coach mass in the trials (tare 25 t, upper class 31 t)")
    bolster_springs: Literal["coil", "laminated"] = Field(description="'coil' or 'laminated'")
    shackles: Literal["short", "long"] = Field(description="shackles (swing links) of the bolster in the trials "
                                                           "simulated: 'short' or 'long'")


class LHBBogie(RigidBody.variant("_LHBBogie", required=("roll_inertia", "pitch_inertia"),
                                 informational=("yaw_inertia",))):
    """The sprung part of one bogie (frame and bolster) on the primary springs, for the vertical model
    (:class:`~raildyn.params.schemas.blocks.RigidBody`: mass, roll and pitch inertia about its centre of mass).
    No height (vertical model); the lateral model's bogie, with its heights, is ``[lateral.bogie]``."""


@register_schema("lhb_coach")
class LHBCoachParams(Block):
    """Coach, bogie and track data of seed 001's LHB trials, with the coach's lateral (17-DOF) set as a part."""

    #: the bogie's flat keys of earlier versions, read with a DeprecationWarning
    RENAMED = {"bogie_mass": "bogie.mass", "bogie_roll_inertia": "bogie.roll_inertia",
               "bogie_pitch_inertia": "bogie.pitch_inertia"}

    #: sub-tables that are parameter sets of their own schema (ParameterSet.part)
    PARTS: ClassVar[dict] = {"lateral": "bogie_vehicle_lateral"}
    _parts: dict = PrivateAttr(default_factory=dict)

    arrangements: list[LHBArrangement] = Field(min_length=1)
    bogie: LHBBogie
    unsprung_mass: Quantity("kg", ge=0, doc="wheelsets and axle boxes of one bogie")
    body_length: Quantity("m", gt=0, doc="carbody length (pitch and roll inertia as a uniform box)")
    body_width: Quantity("m", gt=0, doc="carbody width")
    body_height: Quantity("m", gt=0, doc="carbody height")
    bogie_distance: Quantity("m", gt=0, doc="distance between bogie centres")
    wheelbase: Quantity("m", gt=0, doc="bogie wheelbase")
    wheel_diameter: Quantity("m", gt=0, doc="wheel diameter")
    primary_base: Quantity("m", gt=0, doc="lateral distance between primary spring centres")
    secondary_base: Quantity("m", gt=0, doc="lateral distance between bolster spring centres")
    half_gauge: Quantity("m", gt=0, doc="half the distance between the rolling circles")
    conicity: float = Field(gt=0, lt=1, description="tread conicity [-]")
    rail_length: Quantity("m", gt=0, doc="rail length of the jointed test track")
    primary_damping_ratio: float = Field(ge=0, lt=1, description="primary damping ratio of the bogie bounce [-]")
    secondary_damping_ratio: float = Field(ge=0, lt=1, description="secondary damping ratio of the body bounce [-]")
    track_quality: str = Field(description="ORE B176 level: 'low' (good track) or 'high' (poor track)")
    speed_min: Quantity("m/s", gt=0, doc="lowest running speed of the simulated ride index")
    speed_max: Quantity("m/s", gt=0, doc="highest running speed")
    speed_step: Quantity("m/s", gt=0, doc="speed step")
    shackle_length_short: Quantity("m", gt=0, doc="effective pendulum length of the short shackles")
    shackle_length_long: Quantity("m", gt=0, doc="effective pendulum length of the long shackles")
    coil_lateral_ratio: float = Field(gt=0, description="lateral (shear) to vertical stiffness of the coil "
                                                        "bolster springs [-]")
    joint_dip_depth: Quantity("m", ge=0, doc="dip of the running surface at each rail joint (0: no joints)")
    joint_dip_length: Quantity("m", gt=0, doc="length of the dip, centred on the joint")
    joint_shape: Literal["versine", "cusp"] = Field("cusp", description="dip shape: 'versine' or 'cusp' "
                                                                       "(raildyn.track.joints)")
    joint_stagger: float = Field(0.0, ge=0, lt=1, description="offset of the right rail's joints in rail lengths "
                                                              "(0 square, 0.5 fully staggered) [-]")
    joint_lateral_kink: Quantity("m", ge=0, doc="lateral misalignment (kink) of the rail ends at each joint, same "
                                                "shape and length as the dip")
    lateral: BogieVehicleLateralParams | None = Field(None, description="the coach's bogie_vehicle_lateral set "
                                                      "(arrangement A2) for the 17-DOF lateral model")
    lateral_params: str | None = Field(None, description="another bogie_vehicle_lateral parameter set of "
                                                         "arrangement A2 (name or path) instead of the [lateral] "
                                                         "block")

    @model_validator(mode="after")
    def _lateral_agrees(self):
        """The ``[lateral]`` block repeats some of the coach's own values in the 17-DOF model's form (one file per
        vehicle, two views of it): each copy must equal the value it repeats, so that the vertical and the lateral
        analyses describe the same coach. A copy that differs is an error naming both keys (rel. 1e-6)."""
        lat = self.lateral
        if lat is None:
            return self
        pairs = [("bogie.mass", self.bogie.mass, "lateral.bogie.mass", lat.bogie.mass, 1.0),
                 ("bogie.roll_inertia", self.bogie.roll_inertia, "lateral.bogie.roll_inertia",
                  lat.bogie.roll_inertia, 1.0),
                 ("unsprung_mass", self.unsprung_mass, "lateral.wheelset.mass", lat.wheelset.mass, 2.0),
                 ("bogie_distance", self.bogie_distance, "lateral.carbody.pivot_half_distance",
                  lat.carbody.pivot_half_distance, 2.0),
                 ("wheelbase", self.wheelbase, "lateral.bogie.half_wheelbase", lat.bogie.half_wheelbase, 2.0),
                 ("primary_base", self.primary_base, "lateral.primary.half_base", lat.primary.half_base, 2.0),
                 ("secondary_base", self.secondary_base, "lateral.secondary.half_base", lat.secondary.half_base,
                  2.0)]
        a2 = [a for a in self.arrangements if a.name == "A2"]
        if a2:
            pairs.append(("arrangements A2 coach_mass - 2 (bogie.mass + unsprung_mass)",
                          a2[0].coach_mass - 2 * (self.bogie.mass + self.unsprung_mass), "lateral.carbody.mass",
                          lat.carbody.mass, 1.0))
        bad = [f"{lk} = {lv:g} (x {f:g} = {f * lv:g}) does not agree with {k} = {v:g}" if f != 1 else
               f"{lk} = {lv:g} does not agree with {k} = {v:g}"
               for k, v, lk, lv, f in pairs if abs(f * lv - v) > 1e-6 * max(abs(v), abs(f * lv))]
        if bad:
            raise ValueError("the [lateral] block repeats values of the coach in the 17-DOF model's form, and they "
                             "must agree (change both): " + "; ".join(bad))
        return self
