"""Blocks reused by every vehicle schema: rigid-body mass and inertia, wheelset inertia, linear suspension stages
and elements, connection points, the laws of the nonlinear elements, the wheel-rail contact and the numerical
regularisations. A schema's sub-model that describes a body, a wheelset, a suspension stage or element, or a
wheel-rail contact derives from one of these blocks (the rule is checked for every registered schema by
``tests/test_schema_blocks.py`` and stated in ``docs/vehicles.md``, "Shared blocks"): a quantity is declared
once, with its unit, bounds, meaning and height reference, and a schema only chooses which fields it requires
(:meth:`Block.variant`).

Coordinates of a vehicle description (schema ``vehicle``): x forward from the vehicle's reference point (the
first carbody's centre), y to the left from the centre line, z up from the top of rail (ARCHITECTURE.md,
conventions). Each block says which height it refers to; blocks without a height say so.

Renamed keys: a block (or a schema's sub-model) lists the keys it used to have in ``RENAMED`` (old -> new); a
file that still uses an old key loads unchanged, with a :class:`DeprecationWarning` naming the new key, and the
old attribute name still reads the value.
"""

from __future__ import annotations

import copy
import warnings
from typing import ClassVar, Literal

from pydantic import Field, create_model, model_validator
from pydantic_core import PydanticUndefined

from raildyn.params.schema import Quantity, Schema

__all__ = ["Block", "Mass", "Payload", "RigidBody", "WheelsetInertia", "LinearStage", "SpringDamper1D",
           "SpringSet", "Inertia", "Box", "Body", "Wheelset", "Point", "Connection", "ContactMaterial",
           "WheelRailProfiles", "HertzNormalContact", "ContactBlock", "Numerics", "LeafSpringLaw", "AxleGuardLaw",
           "BuffersLaw", "DrawGearLaw", "CREEP_LAWS", "BLOCKS"]

CREEP_LAWS = ("polach", "fastsim", "shen")


class Block(Schema):
    """Base of the shared blocks: deprecated key aliases (``RENAMED``) and :meth:`variant`."""

    #: keys this block (or a sub-model deriving from it) used to have: old name -> new name
    RENAMED: ClassVar[dict[str, str]] = {}

    @model_validator(mode="before")
    @classmethod
    def _renamed_keys(cls, data):
        if not (cls.RENAMED and isinstance(data, dict)):
            return data
        data = dict(data)
        for old, new in cls.RENAMED.items():
            if old not in data:
                continue
            head, _, tail = new.partition(".")  # a dotted new name moves a flat key into a sub-table
            node = data
            if tail:
                node = data[head] = dict(data[head]) if isinstance(data.get(head), dict) else {}
            if (tail or head) in node:
                raise ValueError(f"key '{old}' and key '{new}' both given: '{old}' is the deprecated name of "
                                 f"'{new}'; give '{new}' only")
            warnings.warn(f"parameter key '{old}' ({cls.__name__}) is deprecated: it is now '{new}' (same value, "
                          f"same unit); rename it in the file", DeprecationWarning, stacklevel=2)
            node[tail or head] = data.pop(old)
        return data

    def __getattr__(self, item):
        new = type(self).RENAMED.get(item) if not item.startswith("_") else None
        if new is not None:
            warnings.warn(f"{type(self).__name__}.{item} is deprecated: use .{new}", DeprecationWarning,
                          stacklevel=2)
            obj = self
            for part in new.split("."):
                obj = getattr(obj, part)
            return obj
        return super().__getattr__(item)

    @classmethod
    def variant(cls, name: str, *, required=(), informational=()):
        """A subclass of this block in which the fields ``required`` have no default (a file must give them)
        and the fields ``informational`` are marked informational (the schema's models do not use them). Only
        the required-ness changes: unit, bounds and meaning stay those of the block."""
        fields = {}
        for f in (*required, *informational):
            if f not in cls.model_fields:
                raise KeyError(f"{cls.__name__} has no field {f!r}")
        for f in dict.fromkeys((*required, *informational)):
            info = copy.copy(cls.model_fields[f])
            if f in required:
                info.default = PydanticUndefined
            if f in informational:
                extra = dict(info.json_schema_extra or {})
                extra["informational"] = True
                info.json_schema_extra = extra
                info.description = (info.description or "") + " (informational: no model uses it)"
            fields[f] = (info.annotation, info)
        return create_model(name, __base__=cls, __module__=__name__, __doc__=cls.__doc__, **fields)


# ---------------------------------------------------------------------------------------------- bodies
#: the moments of inertia of a rigid body, declared once (used by RigidBody and WheelsetInertia)
ROLL = Quantity("kg*m**2", gt=0, doc="moment of inertia about the longitudinal axis x through the centre of mass "
                "(roll)")
PITCH = Quantity("kg*m**2", gt=0, doc="moment of inertia about the lateral axis y through the centre of mass "
                 "(pitch)")
YAW = Quantity("kg*m**2", gt=0, doc="moment of inertia about the vertical axis z through the centre of mass (yaw)")


class Mass(Block):
    """The mass of a rigid body (carbody, bogie frame, wheelset, freight block). No height: where its centre of
    mass lies is given by the schema that uses the block, which states its height reference."""

    mass: Quantity("kg", gt=0, doc="mass of the rigid body")


class Payload(Block):
    """A payload (freight) fixed to a body: its mass, 0 for none. No height here: the schema gives the offsets of
    its centre of mass and their reference."""

    mass: Quantity("kg", ge=0, doc="mass of the payload (0: none, an empty vehicle)")


class RigidBody(Mass):
    """Mass and principal moments of inertia of a rigid body about axes through its centre of mass parallel to
    the vehicle axes (x forward, y left, z up). Each moment is optional here; a schema requires the ones its
    model uses (``RigidBody.variant(..., required=(...))``). No height: the schema states where the centre of
    mass lies and from what it measures its height (top of rail, a suspension plane)."""

    roll_inertia: ROLL = None
    pitch_inertia: PITCH = None
    yaw_inertia: YAW = None


class WheelsetInertia(Mass):
    """Mass and moments of inertia of a wheelset (with its axle boxes where the schema says so) about its centre
    of mass, which is the axle centre at the rolling radius above the top of rail. The moment about the axle is
    ``spin_inertia`` (the wheelset's pitch inertia); optional fields are required by the schemas that use them."""

    roll_inertia: ROLL = None
    yaw_inertia: YAW = None
    spin_inertia: Quantity("kg*m**2", ge=0, doc="moment of inertia about the axle (spin; gyroscopic terms)") = None


# ---------------------------------------------------------------------------------------------- suspension
class LinearStage(Block):
    """A linear suspension stage between two bodies: a pair of Kelvin-Voigt elements, one per side at
    y = +/- ``half_base``, each with stiffness and viscous damping along x, y and z (values per element, not per
    stage). The height of the stage's plane is the schema's (it states it, e.g. the primary at axle height);
    the block has none. A damper left out is None (not given: a schema may derive it, e.g. from a damping
    ratio, or require it)."""

    kx: Quantity("N/m", ge=0, doc="longitudinal stiffness of one element")
    ky: Quantity("N/m", ge=0, doc="lateral stiffness of one element")
    kz: Quantity("N/m", ge=0, doc="vertical stiffness of one element")
    cx: Quantity("N*s/m", ge=0, doc="longitudinal viscous damping of one element") = None
    cy: Quantity("N*s/m", ge=0, doc="lateral viscous damping of one element") = None
    cz: Quantity("N*s/m", ge=0, doc="vertical viscous damping of one element") = None
    half_base: Quantity("m", gt=0, doc="half the lateral distance between the two elements of the stage")


class SpringDamper1D(Block):
    """One linear spring-damper along one axis (vertical in the schemas that use it): stiffness ``k`` and a
    parallel viscous damper ``c``. Its position is the schema's; it has no height (vertical models)."""

    k: Quantity("N/m", gt=0, doc="stiffness")
    c: Quantity("N*s/m", ge=0, doc="viscous damping of the parallel damper") = 0.0


class SpringSet(Block):
    """A vertical spring set with a friction damper replaced by its equivalent viscous resistance (seed 000):
    stiffness and damping of one set. No height (vertical model)."""

    stiffness: Quantity("N/m", gt=0, doc="vertical stiffness of one spring set")
    damping: Quantity("N*s/m", ge=0, doc="equivalent viscous resistance of the friction damper of one spring set")


class Inertia(Schema):
    """Moments of inertia about the centre of mass: principal moments ``roll``, ``pitch``, ``yaw`` about the
    axes ``axes`` (rows: the principal axes as unit vectors in vehicle axes; default the vehicle axes), or a
    full ``tensor`` (3 x 3, vehicle axes) instead."""

    roll: Quantity("kg*m**2", gt=0, doc="principal moment about the first axis (roll, x)") = 0.0
    pitch: Quantity("kg*m**2", gt=0, doc="principal moment about the second axis (pitch, y)") = 0.0
    yaw: Quantity("kg*m**2", gt=0, doc="principal moment about the third axis (yaw, z)") = 0.0
    axes: list[list[float]] | None = Field(None, description="principal axes, 3 unit row vectors")
    tensor: list[list[Quantity("kg*m**2", doc="inertia tensor entry")]] | None = Field(
        None, description="inertia tensor about the centre of mass, vehicle axes (symmetric, positive definite)")

    @model_validator(mode="after")
    def _one_form(self):
        import numpy as np

        if self.tensor is not None:
            t = np.asarray(self.tensor, float)
            if t.shape != (3, 3) or not np.allclose(t, t.T) or np.any(np.linalg.eigvalsh(t) <= 0):
                raise ValueError("inertia.tensor must be a symmetric positive definite 3 x 3 matrix [kg m^2]")
        elif min(self.roll, self.pitch, self.yaw) <= 0:
            raise ValueError("inertia needs roll, pitch and yaw (> 0 kg m^2), or a tensor")
        if self.axes is not None:
            a = np.asarray(self.axes, float)
            if a.shape != (3, 3) or not np.allclose(a @ a.T, np.eye(3), atol=1e-6):
                raise ValueError("inertia.axes must be 3 orthonormal row vectors")
        return self

    def matrix(self):
        """The tensor [kg m^2] in vehicle axes."""
        import numpy as np

        if self.tensor is not None:
            return np.asarray(self.tensor, float)
        R = np.eye(3) if self.axes is None else np.asarray(self.axes, float)
        return R.T @ np.diag([self.roll, self.pitch, self.yaw]) @ R


class Box(Schema):
    """Extent of a body (vehicle coordinates) in which its connection points must lie: a check of the file
    (a point outside is an error naming it), not a term of the equations of motion (informational)."""

    x: list[Quantity("m", doc="longitudinal extent (min, max); checks the connection points", informational=True)]
    y: list[Quantity("m", doc="lateral extent (min, max); checks the connection points", informational=True)]
    z: list[Quantity("m", doc="vertical extent above rail (min, max); checks the connection points",
                     informational=True)]

    @model_validator(mode="after")
    def _pairs(self):
        for k in ("x", "y", "z"):
            v = getattr(self, k)
            if len(v) != 2 or v[0] > v[1]:
                raise ValueError(f"box.{k} must be [min, max] with min <= max, got {v}")
        return self


class Body(Mass):
    """A rigid body of a vehicle description: mass, centre of mass ``cog`` (x, y, and z above the top of rail),
    inertia about the centre of mass (:class:`Inertia`: principal moments or tensor) and extent."""

    name: str = Field(description="body name, unique (e.g. 'carbody', 'bogie1')")
    cog: list[Quantity("m", doc="centre of mass (x, y, z above rail)")] = Field(description="centre of mass")
    inertia: Inertia
    box: Box

    @model_validator(mode="after")
    def _cog(self):
        if len(self.cog) != 3:
            raise ValueError(f"cog needs 3 coordinates (x, y, z), got {len(self.cog)}")
        return self


class Wheelset(WheelsetInertia.variant("_WheelsetRequired", required=("roll_inertia", "yaw_inertia",
                                                                       "spin_inertia"))):
    """A wheelset of a vehicle description: :class:`WheelsetInertia` (all three moments required, the spin
    inertia > 0), its axle at the nominal rolling radius above the top of rail, profile and flange-back
    spacing."""

    name: str = Field(description="wheelset name, unique (e.g. 'wheelset1')")
    x: Quantity("m", doc="longitudinal position of the axle")
    nominal_radius: Quantity("m", gt=0.2, lt=0.8, doc="nominal rolling radius r0 (axle height above rail)")
    flange_back: Quantity("m", gt=1.0, lt=1.8, doc="flange-back spacing")
    wheel_profile: str | None = Field(None, description="wheel profile (bundled name or file); default the contact "
                                      "block's")
    half_length: Quantity("m", gt=0.5, lt=1.5, doc="half the axle length (connection points within it)") = 1.1

    @model_validator(mode="after")
    def _spin(self):
        if not self.spin_inertia > 0:
            raise ValueError(f"spin_inertia must be > 0 kg m^2 (the wheelset's rotation about its axle is a "
                             f"degree of freedom of the assembly), got {self.spin_inertia:g}")
        return self


class Point(Block):
    """A point of a body (vehicle coordinates) or of the track frame (``body = "track"``)."""

    body: str = Field(description="a body or wheelset name, or 'track'")
    x: Quantity("m", doc="longitudinal position")
    y: Quantity("m", doc="lateral position (left positive)")
    z: Quantity("m", doc="height above the top of rail")
    source: str | None = Field(None, description="provenance of the three coordinates")


class Connection(Block):
    """An element between a point ``a`` of one body and a point ``b`` of another body or of the track frame
    (heights of both points above the top of rail, :class:`Point`); the element types of the ``vehicle`` schema
    derive from it together with their law."""

    name: str = Field(description="connection name, unique")
    a: Point
    b: Point


# ---------------------------------------------------------------------------------------------- contact
class ContactMaterial(Block):
    """The elastic constants of wheel and rail steel (Hertz ellipse, Kalker's creep coefficients). No height."""

    young: Quantity("Pa", gt=0, doc="Young's modulus of wheel and rail steel") = 210e9
    poisson: Quantity("1", gt=0, lt=0.5, doc="Poisson's ratio of wheel and rail steel") = 0.3


class WheelRailProfiles(ContactMaterial):
    """The wheel-rail pair: profiles (bundled names or files), track gauge measured between the gauge points
    (on the rails, at the depth below the top of rail that the schema or EN 13848-1 fixes, 14 mm), friction
    coefficient and the steel (:class:`ContactMaterial`)."""

    wheel_profile: str = Field(description="wheel profile: a bundled name (S1002, ...) or a file")
    rail_profile: str = Field(description="rail profile: a bundled name (UIC60, ...) or a file")
    gauge: Quantity("m", gt=0.5, lt=2.0, doc="track gauge between the gauge points")
    friction: Quantity("1", ge=0, le=1.5, doc="wheel-rail friction coefficient (0: frictionless, no creep forces)")


class HertzNormalContact(Block):
    """The linearised Hertz normal contact under each wheel of a vertical model: ``delta = G N^(2/3)``
    linearised at the wheel's static load (:mod:`raildyn.contact.hertz`), or a given stiffness, and a damper. The
    wheel's rolling radius is its axle height above the top of rail."""

    wheel_radius: Quantity("m", gt=0, doc="nominal rolling radius (sets the Hertz coefficient)")
    hertz_coefficient: Quantity("m/N**(2/3)", gt=0, doc="G in delta = G N^(2/3)") | None = None
    stiffness: Quantity("N/m", gt=0, doc="contact stiffness, instead of linearising Hertz") | None = None
    c: Quantity("N*s/m", ge=0, doc="contact damping per wheel") = 0.0


class ContactBlock(WheelRailProfiles):
    """The wheel-rail contact of a vehicle description: :class:`WheelRailProfiles` on a rail inclination, and
    how the contact tables and creep forces are computed. Heights above the top of rail."""

    rail_inclination: Quantity("1", ge=0, lt=0.1, doc="rail inclination (1:20 = 0.05)")
    table_halfwidth: Quantity("m", gt=0, doc="lateral range of the contact tables (+/-)") = 0.012
    creep_law: Literal["polach", "fastsim", "shen"] = Field("polach", description="creep-force law per point")
    yaw_table: Quantity("rad", ge=0, le=0.05, doc="yaw of the second contact table (out-of-plane effect); 0: "
                        "zero-yaw geometry only") = 0.02
    fastsim_grid: Quantity("1", ge=2, le=50, doc="FASTSIM elements per direction") = 10
    normal_damping: Quantity("1", ge=0, lt=1, doc="damping of each wheel's normal contact as a fraction of "
                             "critical on its linearised Hertz spring (0.1: a small damping that ends the "
                             "wheelsets' contact vibration)") = 0.1


class Numerics(Block):
    bouc_wen_n: Quantity("1", gt=1, doc="Bouc-Wen exponent of stick-slip elements") = 20.0
    dead_band_eps: Quantity("m", ge=0, doc="smoothing length of dead bands (bump stops, guards)") = 5e-5
    creep_speed_floor: Quantity("m/s", gt=0, doc="speed below which creepages use this speed") = 1.0
    cant_acceleration: bool = Field(True, description="include the frames' cant acceleration (False only to "
                                    "measure its effect)")


class LeafSpringLaw(Block):
    """The six values of the UIC leaf-spring law (seed 002, eqs. 1-3), shared by every schema that holds one."""

    c_h: Quantity("N/m", gt=0, doc="stiffness with the additional leaf inactive (eq. 2)")
    c_x: Quantity("N/m", gt=0, doc="stiffness with the additional leaf active (eq. 2)")
    mu0: Quantity("1", ge=0, lt=1, doc="friction parameter (eq. 2)")
    dl0: Quantity("m", gt=0, doc="compression at which the additional leaf engages (eq. 2)")
    F_r: Quantity("N", ge=0, doc="residual spring force (eq. 2)")
    alpha: Quantity("m", ge=0, doc="decay constant (eq. 1); 0: the lag-free limit, with mu0 = 0 and F_r = 0 an "
                    "elastic (two-stage) spring without hysteresis, e.g. for energy checks")

    @model_validator(mode="after")
    def _elastic_limit(self):
        if self.alpha == 0 and (self.mu0 != 0 or self.F_r != 0):
            raise ValueError(f"leaf_spring.alpha = 0 (the lag-free, elastic limit of eq. 1) needs mu0 = 0 and "
                             f"F_r = 0, got mu0 = {self.mu0:g}, F_r = {self.F_r:g} N: set both to 0, or alpha > 0")
        return self


class AxleGuardLaw(Block):
    """Axle guard: a stiffness that acts beyond a clearance of the axle box, laterally and longitudinally (the
    height at which it acts is the schema's: the connection point, or ``suspension.link_height``)."""

    k: Quantity("N/m", gt=0, doc="stiffness beyond the clearance")
    clearance_lateral: Quantity("m", ge=0, doc="lateral clearance")
    clearance_longitudinal: Quantity("m", ge=0, doc="longitudinal clearance")


def _five_coefficients(k, what: str, eq: int) -> None:
    """The force polynomials of seed 002 (buffers eq. 11, draw gear eq. 15) have the five coefficients k0..k4."""
    if len(k) != 5:
        raise ValueError(f"{what} k needs the 5 coefficients k0..k4 of eq. ({eq}), got {len(k)}")


class BuffersLaw(Block):
    """A buffer pair (seed 002, eqs. 6-14): force polynomial, damping, head radius, friction across the heads,
    lateral spacing (the height of the buffer axes is the schema's: the connection points, or
    ``buffers.height``)."""

    k: list[Quantity("1", doc="polynomial coefficients k0 [N/m] .. k4 [N/m^5] (eq. 11, Table 3), SI")]
    r0: Quantity("N*s/m", gt=0, doc="regularising linear damping")
    r1: Quantity("N*s/m**2", ge=0, doc="damping r1 (eq. 11)")
    head_radius: Quantity("m", gt=0, doc="buffer head radius R1")
    friction: Quantity("1", ge=0, doc="friction coefficient across the buffer heads (smoothed Coulomb)")
    half_spacing: Quantity("m", gt=0, doc="half the lateral distance between the buffers")

    @model_validator(mode="after")
    def _five(self):
        _five_coefficients(self.k, "buffers", 11)
        return self


class DrawGearLaw(Block):
    """Draw gear (seed 002, eq. 15): force polynomial and damping (no height of its own)."""

    k: list[Quantity("1", doc="polynomial coefficients k0 .. k4 of eq. (15), SI")]
    r0: Quantity("N*s/m", ge=0, doc="damping r0 (eq. 15)")
    r1: Quantity("N*s/m**2", ge=0, doc="damping r1 (eq. 15)")

    @model_validator(mode="after")
    def _five(self):
        _five_coefficients(self.k, "draw gear", 15)
        return self


#: the blocks a schema's sub-model of each kind derives from (tests/test_schema_blocks.py, docs/vehicles.md)
BLOCKS = {
    "body": (Mass, Payload),
    "wheelset": (WheelsetInertia,),
    "suspension": (LinearStage, SpringDamper1D, SpringSet, Connection, LeafSpringLaw, AxleGuardLaw, BuffersLaw,
                   DrawGearLaw),
    "contact": (ContactMaterial, HertzNormalContact),
}
