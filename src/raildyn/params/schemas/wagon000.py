"""Schema ``freight_wagon_vertical``: a wagon body with (asymmetric) freight on four spring sets (seed 000).

Frame: x forward (towards the front bogie, spring sets 1 and 2), y to the left (sets 2 and 4), z up; origin
at the centre of mass of the empty body, which is taken to lie on the body's axes of symmetry. The freight's
centre of mass is offset by ``x0`` (along), ``b0`` (across) and ``z0`` (vertically) from it (seed 000, sec. 2
and Fig. 1).

Keys (SI unless a unit is given in the file; seed 000's technical units ``t/m``, ``t*s/m``, ``t*s**2/m`` are
read with ``t`` as the tonne-force):

- ``body.mass`` [kg], ``body.length``, ``body.width``, ``body.height`` [m]: the empty body as a uniform box.
- ``freight.mass`` [kg], ``freight.x0``, ``freight.b0``, ``freight.z0`` [m]: freight mass and the offsets of its
  centre of mass; ``freight.length``, ``freight.width``, ``freight.height`` [m]: the freight as a uniform
  block (its own inertia).
- ``suspension.stiffness`` [N/m]: vertical stiffness S of one spring set (seed 000: 100-1 000 t/m).
- ``suspension.damping`` [N s/m]: equivalent viscous resistance k of the friction damper of one set
  (seed 000: 1-8 t s/m).
- ``geometry.bogie_centre_distance`` [m]: 2 l, distance between the bogie centres (the wagon's base).
- ``geometry.spring_set_spacing`` [m]: B, lateral distance between the left and right spring sets of a bogie.
- ``geometry.bogie_wheelbase`` [m]: distance between the two axles of a bogie (only for wheel inputs).
"""

from __future__ import annotations

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import Mass, Payload, SpringSet

__all__ = ["WagonBody", "Freight", "Suspension", "WagonGeometry", "FreightWagonVertical"]


class WagonBody(Mass):
    """The empty body (:class:`~raildyn.params.schemas.blocks.Mass`: sprung, without the bogies) as a uniform
    box; its centre of mass is the origin of the schema's frame (no height above rail in this vertical model)."""

    length: Quantity("m", gt=0, doc="length of the body box (along x)")
    width: Quantity("m", gt=0, doc="width of the body box (along y)")
    height: Quantity("m", gt=0, doc="height of the body box (along z)")


class Freight(Payload):
    """The freight (:class:`~raildyn.params.schemas.blocks.Payload`, 0 for an empty wagon) as a uniform block;
    height reference: ``z0`` is measured from the empty body's centre of mass (up positive)."""

    x0: Quantity("m", doc="longitudinal offset of the freight's centre of mass (> 0 towards the front bogie)")
    b0: Quantity("m", doc="lateral offset of the freight's centre of mass (> 0 to the left)")
    z0: Quantity("m", doc="vertical offset of the freight's centre of mass from the body's (> 0 up)")
    length: Quantity("m", gt=0, doc="length of the freight block (along x)")
    width: Quantity("m", gt=0, doc="width of the freight block (along y)")
    height: Quantity("m", gt=0, doc="height of the freight block (along z)")


class Suspension(SpringSet):
    """One of the four spring sets (:class:`~raildyn.params.schemas.blocks.SpringSet`), vertical."""


class WagonGeometry(Schema):
    bogie_centre_distance: Quantity("m", gt=0, doc="distance 2l between the bogie centres")
    spring_set_spacing: Quantity("m", gt=0, doc="lateral distance B between the spring sets of a bogie")
    bogie_wheelbase: Quantity("m", gt=0, doc="distance between the axles of a bogie")


@register_schema("freight_wagon_vertical")
class FreightWagonVertical(Schema):
    """A wagon body with freight on four vertical spring sets with friction dampers (seed 000)."""

    body: WagonBody
    freight: Freight
    suspension: Suspension
    geometry: WagonGeometry
