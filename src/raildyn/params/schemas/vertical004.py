"""Schemas of seed 004's vertical models: a rigid plate on springs, a two-axle vehicle, a 9-DOF bogie vehicle.

Frame (all three): x forward (along the vehicle), y to the left, z up, origin at the *geometric* centre (the
centre of the spring layout). A body's centre of mass sits at ``(e_x, e_y)`` from it (seed 004, Figs. 1, 5, 6);
its deviation moment ``D_xy = integral x y dm`` [kg m^2] about its own centre of mass turns the principal axes
of inertia away from x, y and couples roll and pitch through the mass matrix (seed 004, eq. 8, s23 = -Dyx/Jx).

Bodies and wheelsets are the shared blocks (:mod:`raildyn.params.schemas.blocks`: ``mass``, ``roll_inertia``,
``pitch_inertia``, ``yaw_inertia``; the seed's ``Jx``, ``Jy``, ``Jz`` are still read, with a DeprecationWarning).
Heights: a body has no height of its own in these vertical models (``added_masses.z`` is measured from the body's
centre of mass); springs act along z.

A body is given either by its moments of inertia ``roll_inertia``, ``pitch_inertia`` (J_x, J_y about axes
through its centre of mass) or as a
uniform box of ``size`` = [length, width, height]; ``added_masses`` (counterweights, payload blocks) are fixed
to it with the parallel-axis theorem (:func:`raildyn.inertia.combine`), which moves the centre of mass and
creates ``D_xy`` the way the laboratory counterweights of seed 004 do.
"""

from __future__ import annotations

from pydantic import Field, model_validator

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import HertzNormalContact, Mass, RigidBody, SpringDamper1D, WheelsetInertia

#: seed 004's notation of the moments of inertia, accepted as deprecated keys (the shared blocks' names)
_J_RENAMED = {"Jx": "roll_inertia", "Jy": "pitch_inertia", "Jz": "yaw_inertia"}

__all__ = ["BodySpec", "AddedMass", "PlateSupport", "RigidPlateParams", "TwoAxleVerticalParams",
           "BogieVertical9Params"]


class AddedMass(Mass):
    """A mass fixed to a body (:class:`~raildyn.params.schemas.blocks.Mass`): a point mass, or a uniform box when
    ``size`` is given; its height ``z`` above the body's centre of mass."""

    name: str = ""
    x: Quantity("m", doc="x of its centre of mass from the geometric centre (forward +)")
    y: Quantity("m", doc="y of its centre of mass from the geometric centre (left +)")
    z: Quantity("m", doc="height of its centre of mass above the body's centre of mass") = 0.0
    size: list[Quantity("m", ge=0, doc="edge of the block")] | None = Field(
        default=None, description="[length, width, height] of a uniform block (omit: point mass)")

    @model_validator(mode="after")
    def _size3(self):
        if self.size is not None and len(self.size) != 3:
            raise ValueError(f"size needs 3 edges [length, width, height], got {len(self.size)}")
        return self


class BodySpec(RigidBody.variant("_BodySpec", informational=("yaw_inertia",))):
    """A rigid body in vertical motion (w, phi_x, phi_y about its centre of mass): the shared
    :class:`~raildyn.params.schemas.blocks.RigidBody` (``roll_inertia``, ``pitch_inertia``, or a box ``size``;
    ``yaw_inertia`` informational; ``mass`` without the added masses), with the offsets of its centre of mass
    from the geometric centre."""

    RENAMED = _J_RENAMED

    size: list[Quantity("m", gt=0, doc="edge of the box")] | None = Field(
        default=None, description="[length, width, height] of a uniform box, instead of roll_inertia, "
        "pitch_inertia")
    Dxy: Quantity("kg*m**2", doc="deviation moment integral x y dm about the centre of mass") = 0.0
    e_x: Quantity("m", doc="centre of mass ahead of the geometric centre") = 0.0
    e_y: Quantity("m", doc="centre of mass left of the geometric centre") = 0.0
    added_masses: list[AddedMass] = Field(default_factory=list,
                                          description="counterweights / payload fixed to the body")

    @model_validator(mode="after")
    def _inertia_given(self):
        if self.size is not None:
            if len(self.size) != 3:
                raise ValueError(f"size needs 3 edges [length, width, height], got {len(self.size)}")
            if self.roll_inertia is not None or self.pitch_inertia is not None:
                raise ValueError("give either size (a uniform box) or roll_inertia and pitch_inertia (Jx, Jy), "
                                 "not both")
        elif self.roll_inertia is None or self.pitch_inertia is None:
            raise ValueError("give the moments of inertia roll_inertia and pitch_inertia (Jx, Jy), or size = "
                             "[length, width, height]")
        return self


class PlateSupport(SpringDamper1D):
    """A vertical spring-damper under the plate at (x, y) (:class:`~raildyn.params.schemas.blocks.SpringDamper1D`)."""

    name: str = Field(min_length=1, description="designation of the support (wheel A, B, C, D)")
    x: Quantity("m", doc="x of the spring from the geometric centre")
    y: Quantity("m", doc="y of the spring from the geometric centre")


def _unique_names(items, what):
    names = [s.name for s in items]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"{what} names must be unique, repeated: {', '.join(dup)}")


@register_schema("rigid_plate")
class RigidPlateParams(Schema):
    """Rigid plate on N >= 3 vertical spring-dampers (seed 004, Figs. 1 and 5; eq. 2)."""

    body: BodySpec
    supports: list[PlateSupport] = Field(min_length=3, description="the springs A, B, C, D, ...")
    drop_height: Quantity("m", gt=0, doc="height h of the wedge the springs drop from (seed 004, Figs. 2-4)")
    duration: Quantity("s", gt=0, doc="simulated time after the drop") = 2.0

    @model_validator(mode="after")
    def _names(self):
        _unique_names(self.supports, "support")
        return self


class Corner(SpringDamper1D):
    """The suspension at one corner of a two-axle vehicle (:class:`~raildyn.params.schemas.blocks.SpringDamper1D`:
    vertical stiffness ``k`` and damping ``c`` at this corner)."""

    name: str = Field(description="axle and side: 1L, 1R (leading axle), 2L, 2R")


class WheelsetSpec(WheelsetInertia.variant("_WheelsetSpec", required=("roll_inertia",),
                                           informational=("yaw_inertia", "spin_inertia"))):
    """A wheelset as an unsprung mass with its axle boxes: bounce w and roll phi_x
    (:class:`~raildyn.params.schemas.blocks.WheelsetInertia`; ``Jx`` is the deprecated name of ``roll_inertia``)."""

    RENAMED = _J_RENAMED


class ContactSpec(HertzNormalContact):
    """Linearised Hertz wheel-rail contact, one spring under each wheel
    (:class:`~raildyn.params.schemas.blocks.HertzNormalContact`)."""


class Excitation(Schema):
    """The obstacle the vehicle runs over and the speeds of the study."""

    obstacle_height: Quantity("m", gt=0, doc="height of a versine (1 - cos) bump on the rail")
    obstacle_length: Quantity("m", gt=0, doc="length of the bump along the rail")
    speed: Quantity("m/s", gt=0, doc="speed of the time responses")
    speeds: list[Quantity("m/s", gt=0, doc="speed")] = Field(min_length=1, description="speeds of the random "
                                                             "response and the loss-of-contact sweep")
    track_quality: str = Field("low", pattern="^(low|high)$", description="ORE B176 level: low or high")
    drop_height: Quantity("m", gt=0, doc="height of the wedges of the standing drop test (seed 004, Figs. 2-4); "
                      "default: the obstacle height") | None = None


@register_schema("two_axle_vertical")
class TwoAxleVerticalParams(Schema):
    """Two-axle vehicle: asymmetric carbody on four corner suspensions, two wheelsets on Hertz contacts
    (seed 004, Fig. 5)."""

    carbody: BodySpec
    wheelset: WheelsetSpec
    suspension: list[Corner] = Field(min_length=4, max_length=4, description="corners 1L, 1R, 2L, 2R")
    contact: ContactSpec
    wheelbase: Quantity("m", gt=0, doc="distance 2a between the axles")
    spring_spacing: Quantity("m", gt=0, doc="lateral distance 2b_s between left and right suspension")
    contact_spacing: Quantity("m", gt=0, doc="lateral distance 2b between the wheel-rail contacts") = 1.5
    excitation: Excitation

    @model_validator(mode="after")
    def _corners(self):
        names = sorted(c.name for c in self.suspension)
        if names != ["1L", "1R", "2L", "2R"]:
            raise ValueError(f"suspension corners must be exactly 1L, 1R, 2L, 2R, got {', '.join(names)}")
        return self


class BogieSpring(SpringDamper1D):
    """A vertical spring-damper of a bogie vehicle (:class:`~raildyn.params.schemas.blocks.SpringDamper1D`),
    placed relative to its bogie's centre."""

    name: str = Field(min_length=1, description="designation, e.g. 1L1 (bogie 1, left, first axle)")
    bogie: int = Field(ge=1, le=2, description="bogie 1 (leading) or 2")
    x: Quantity("m", doc="x from the bogie centre (forward +)")
    y: Quantity("m", doc="y from the vehicle centre line (left +)")


class BogieFrame(RigidBody.variant("_BogieFrame", required=("roll_inertia", "pitch_inertia"),
                                   informational=("yaw_inertia",))):
    """A bogie frame (:class:`~raildyn.params.schemas.blocks.RigidBody`, sprung by the primary suspension):
    symmetric mass, centre of mass at its geometric centre."""

    RENAMED = _J_RENAMED


@register_schema("bogie_vertical9")
class BogieVertical9Params(Schema):
    """Carbody and two bogie frames, each w, phi_x, phi_y (9 DOF), primary springs at the wheels, secondary
    springs per bogie (seed 004, Figs. 6-7, eq. 13); optional wheelsets on Hertz contacts."""

    carbody: BodySpec
    bogie: BogieFrame
    bogie_distance: Quantity("m", gt=0, doc="distance 2a_c between the bogie centres")
    primary: list[BogieSpring] = Field(min_length=6, description="springs between wheels and bogie frames")
    secondary: list[BogieSpring] = Field(min_length=4, description="springs between bogie frames and carbody")
    wheelset: WheelsetSpec | None = None
    contact: ContactSpec | None = None
    contact_spacing: Quantity("m", gt=0, doc="lateral distance 2b between the wheel-rail contacts") = 1.5
    excitation: Excitation

    @model_validator(mode="after")
    def _springs(self):
        _unique_names(self.primary, "primary spring")
        _unique_names(self.secondary, "secondary spring")
        for kind, springs, least in (("primary", self.primary, 3), ("secondary", self.secondary, 2)):
            for b in (1, 2):
                n = sum(s.bogie == b for s in springs)
                if n < least:
                    raise ValueError(f"bogie {b} needs at least {least} {kind} springs to be held, got {n}")
        if (self.wheelset is None) != (self.contact is None):
            raise ValueError("give both wheelset and contact (unsprung wheelsets) or neither (9 DOF)")
        return self
