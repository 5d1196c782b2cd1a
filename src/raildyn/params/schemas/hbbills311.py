"""Schema ``freight_wagon_2axle``: the nonlinear two-axle freight wagon with UIC suspension of seed 002.

Bodies (seed 002, Table 2): carbody and two wheelsets. Suspension per axle box (four units): a UIC leaf spring
(eqs. 1-3), a UIC double link (eqs. 4-5, Table 1, normalised by the vertical load), an axle guard (stiffness
with clearance). Coupling between wagons (train): buffers and draw gear (eqs. 6-15, Table 3). Contact: wheel
and rail profiles (S1002 / UIC60 at 1:20), creep law, friction coefficient. Heights are above the top of rail,
lateral positions from the centre line, longitudinal from the carbody centre. See
``raildyn.models.freight_wagon`` for how each value enters the equations.
"""

from __future__ import annotations

from pydantic import model_validator

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import (
    AxleGuardLaw,
    BuffersLaw,
    ContactBlock,
    DrawGearLaw,
    LeafSpringLaw,
    RigidBody,
    WheelsetInertia,
)


class Carbody(RigidBody.variant("_Carbody", required=("roll_inertia", "pitch_inertia", "yaw_inertia"))):
    """The carbody (:class:`~raildyn.params.schemas.blocks.RigidBody`), its centre of mass ``cog_height`` above
    the top of rail."""

    cog_height: Quantity("m", gt=0, doc="height of the carbody centre of mass above the top of rail")
    half_length: Quantity("m", gt=0, doc="half the length over buffers (buffer heads at +/- this from the centre)")


class Wheelset(WheelsetInertia.variant("_Wheelset", required=("roll_inertia", "yaw_inertia", "spin_inertia"))):
    """A wheelset (:class:`~raildyn.params.schemas.blocks.WheelsetInertia`; spin inertia = the paper's pitch),
    its axle at ``nominal_radius`` above the top of rail."""

    nominal_radius: Quantity("m", gt=0.2, lt=0.8, doc="nominal rolling radius")


class Suspension(Schema):
    spring_spacing: Quantity("m", gt=0, doc="lateral distance between the left and right axle-box suspensions")
    link_height: Quantity("m", gt=0, doc="height above the top of rail at which the link and guard forces act")


class LeafSpringP(LeafSpringLaw):
    """UIC leaf spring of the axle-box suspension (seed 002, eqs. 1-3)."""


class UICLinkP(Schema):
    lateral_k: Quantity("1/m", gt=0, doc="normalised lateral pendulum stiffness k_y (Table 1)")
    lateral_k1: Quantity("1/m", gt=0, doc="normalised lateral friction-element stiffness k_1y (Table 1)")
    lateral_T0: Quantity("1", gt=0, doc="normalised lateral slip threshold T_01 (Table 1)")
    bracket_k: Quantity("1/m", gt=0, doc="normalised suspension-bracket stiffness k_sb (= k_1y, sec. 2.1.2)")
    bracket_clearance: Quantity("m", ge=0, doc="lateral clearance dl_y0 before the bracket engages (eq. 4)")
    longitudinal_k: Quantity("1/m", gt=0, doc="normalised longitudinal pendulum stiffness k_z (Table 1)")
    longitudinal_ki: list[Quantity("1/m", gt=0, doc="normalised stiffness k_iz (Table 1)")]
    longitudinal_T0i: list[Quantity("1", gt=0, doc="normalised slip threshold T_0iz (Table 1)")]

    @model_validator(mode="after")
    def _same_length(self):
        if len(self.longitudinal_ki) != len(self.longitudinal_T0i):
            raise ValueError(f"uic_link.longitudinal_ki has {len(self.longitudinal_ki)} values but "
                             f"uic_link.longitudinal_T0i has {len(self.longitudinal_T0i)}: give one threshold "
                             "per element")
        return self


class AxleGuardP(AxleGuardLaw):
    """Axle guard of the axle boxes (:class:`~raildyn.params.schemas.blocks.AxleGuardLaw`), acting at
    ``suspension.link_height`` above the top of rail."""


class ContactP(ContactBlock):
    """The shared wheel-rail contact block (:class:`raildyn.params.schemas.blocks.ContactBlock`: profiles, rail
    inclination, gauge, friction, steel, table range, creep law, yaw table, normal damping) and the wagon's
    flange-back distance (the vehicle schema gives it per wheelset)."""

    flange_back: Quantity("m", gt=1.0, lt=1.8, doc="flange-back distance of the wheelset")


class TrackP(Schema):
    cant: Quantity("m", ge=0, lt=0.25, doc="cant of the full curve (outer-rail super-elevation)")
    tangent: Quantity("m", gt=0, doc="tangent length before the transition")
    transition: Quantity("m", gt=0, doc="transition (clothoid and linear cant ramp) length")


class StudyP(Schema):
    """One operating point of the A_y map (case ``hbbills311-curve`` with ``extra = {"grid": "point"}``), so
    that a sweep (``raildyn sweep``) can vary the radius and the speed as parameters."""

    radius: Quantity("m", gt=0, doc="radius of the full curve of the map point") = 300.0
    ncla: Quantity("m/s**2", gt=-1.0, lt=2.5, doc="non-compensated lateral acceleration of the map point "
                   "(sets the speed with the track cant; the paper maps -0.8 to 0.8, its R = 300 m ramp reaches "
                   "2.0)") = 0.0
    settle: Quantity("s", gt=2, doc="time simulated in the full curve; A_y over its last 4 s") = 20.0


class BuffersP(BuffersLaw):
    """Buffers between wagons (:class:`~raildyn.params.schemas.blocks.BuffersLaw`), their axes ``height`` above
    the top of rail."""

    height: Quantity("m", gt=0, doc="height of the buffer axes above the top of rail")


class DrawGearP(DrawGearLaw):
    """Draw gear (:class:`~raildyn.params.schemas.blocks.DrawGearLaw`, coefficients as printed in Table 3) and the
    factor applied to them."""

    scale: Quantity("1", gt=0, doc="factor applied to the printed coefficients (see the reference note)")


class NumericsP(Schema):
    bouc_wen_n: Quantity("1", gt=1, doc="Bouc-Wen exponent of the stick-slip elements (larger: closer to ideal)")
    dead_band_eps: Quantity("m", ge=0, doc="smoothing length of dead bands (0: ideal corner)")
    creep_speed_floor: Quantity("m/s", gt=0, doc="speed below which creepages use this speed (start from rest)")


@register_schema("freight_wagon_2axle")
class FreightWagon2Axle(Schema):
    wheelbase: Quantity("m", gt=0, doc="distance between the two wheelsets")
    carbody: Carbody
    wheelset: Wheelset
    suspension: Suspension
    leaf_spring: LeafSpringP
    uic_link: UICLinkP
    axle_guard: AxleGuardP
    contact: ContactP
    track: TrackP
    buffers: BuffersP
    draw_gear: DrawGearP
    numerics: NumericsP
    study: StudyP = StudyP()

    @model_validator(mode="after")
    def _checks(self):
        if self.leaf_spring.c_x < self.leaf_spring.c_h:
            raise ValueError(f"leaf_spring.c_x ({self.leaf_spring.c_x:g} N/m) must be >= leaf_spring.c_h "
                             f"({self.leaf_spring.c_h:g} N/m): the additional leaf stiffens the spring")
        if 2 * self.carbody.half_length <= self.wheelbase:
            raise ValueError(f"carbody.half_length ({self.carbody.half_length} m) must exceed half the wheelbase "
                             f"({self.wheelbase / 2} m)")
        return self
