"""Schema ``vehicle``: any rail vehicle as bodies, wheelsets and connections (issue 12).

A vehicle file lists its rigid bodies (mass, inertia, centre of mass, extent), its wheelsets (profiles,
nominal radius, flange-back spacing) and its connections: each between a point of one body (end ``a``) and a
point of another body or of the track frame (end ``b``), of one of the types of :data:`CONNECTION_TYPES`,
with the deflection ``P_a - P_b`` measured in the track frame of end ``b``. The contact block gives the
wheel-rail contact of every wheelset. Track, speed, duration and outputs are not part of it (a scenario,
``schema = "scenario"``). ``docs/vehicles.md`` explains every element with its equation and units;
:func:`raildyn.assembly.assemble` compiles a file into a model.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import (
    AxleGuardLaw,
    Body,
    BuffersLaw,
    Connection,
    ContactBlock,
    DrawGearLaw,
    LeafSpringLaw,
    Numerics,
    Wheelset,
)

AXES = ("x", "y", "z", "roll", "pitch", "yaw")


_Conn = Connection  # the shared block (blocks.Connection: name, end points a and b)


class SpringDamper(_Conn):
    """Linear spring-damper along and about the axes of end b's track frame."""

    type: Literal["spring_damper"]
    k: list[Quantity("N/m", ge=0, doc="stiffness along x, y, z")] = [0.0, 0.0, 0.0]
    c: list[Quantity("N*s/m", ge=0, doc="damping along x, y, z")] = [0.0, 0.0, 0.0]
    k_rot: list[Quantity("N*m/rad", ge=0, doc="stiffness about x, y, z")] = [0.0, 0.0, 0.0]
    c_rot: list[Quantity("N*m*s/rad", ge=0, doc="damping about x, y, z")] = [0.0, 0.0, 0.0]

    @model_validator(mode="after")
    def _three(self):
        for k in ("k", "c", "k_rot", "c_rot"):
            if len(getattr(self, k)) != 3:
                raise ValueError(f"{k} needs 3 values (x, y, z), got {len(getattr(self, k))}")
        return self


class Curve(Schema):
    v: list[Quantity("m/s", doc="damper velocity")]
    F: list[Quantity("N", doc="damper force")]

    @model_validator(mode="after")
    def _monotonic(self):
        import numpy as np

        if len(self.v) != len(self.F) or len(self.v) < 2 or np.any(np.diff(self.v) <= 0) or np.any(
                np.diff(self.F) <= 0):
            raise ValueError("curve: v and F need the same number (>= 2) of strictly increasing values")
        return self


class Damper(_Conn):
    """Damper with series stiffness along one axis (yaw, lateral, vertical dampers)."""

    type: Literal["damper"]
    axis: Literal["x", "y", "z"]
    c: Quantity("N*s/m", gt=0, doc="damping coefficient (unless a curve is given)") = 1.0
    k_series: Quantity("N/m", gt=0, doc="series stiffness (rubber bushes, oil)")
    curve: Curve | None = None


class BumpStop(_Conn):
    type: Literal["bump_stop"]
    axis: Literal["x", "y", "z"]
    k: Quantity("N/m", gt=0, doc="stiffness beyond the clearance")
    clearance: Quantity("m", ge=0, doc="free travel either way")


class Friction(_Conn):
    type: Literal["friction"]
    axis: Literal["x", "y", "z"]
    force: Quantity("N", gt=0, doc="Coulomb friction force")
    v_eps: Quantity("m/s", gt=0, doc="regularisation speed (tanh)") = 0.01


class LeafSpring(_Conn, LeafSpringLaw):
    """UIC leaf spring (seed 002, eqs. 1-3), vertical; end a above end b."""

    type: Literal["leaf_spring"]


class UICLink(_Conn):
    """UIC double link (seed 002, eqs. 4-5, Table 1 normalised by the vertical load)."""

    type: Literal["uic_link"]
    direction: Literal["lateral", "longitudinal"]
    k: Quantity("1/m", gt=0, doc="normalised pendulum stiffness")
    k_i: list[Quantity("1/m", gt=0, doc="normalised friction-element stiffness")]
    T0_i: list[Quantity("1", gt=0, doc="normalised slip threshold")]
    bracket_k: Quantity("1/m", ge=0, doc="normalised bracket stiffness beyond the clearance") = 0.0
    bracket_clearance: Quantity("m", ge=0, doc="clearance before the bracket engages") = 0.0
    load: str = Field(description="the leaf spring whose force is the vertical load N, or 'static' (tare load "
                      "on that spring)")
    load_spring: str | None = Field(None, description="with load = 'static': the spring whose static load is N")

    @model_validator(mode="after")
    def _pairs(self):
        if len(self.k_i) != len(self.T0_i) or not self.k_i:
            raise ValueError(f"k_i ({len(self.k_i)}) and T0_i ({len(self.T0_i)}) need one threshold per element")
        return self


class AxleGuard(_Conn, AxleGuardLaw):
    type: Literal["axle_guard"]


class Buffers(_Conn, BuffersLaw):
    """Buffer pair (seed 002, eqs. 6-14): a = rear buffer plane of the front vehicle, b = front buffer plane
    of the rear vehicle (both on the centre line; the buffers at +/- half_spacing)."""

    type: Literal["buffers"]


class DrawGear(_Conn, DrawGearLaw):
    type: Literal["draw_gear"]


class FrictionWedge(_Conn):
    """Spring set with a friction wedge (TsNII-Kh3, seed 000): friction force ``mu_w |F_spring|`` against the
    relative velocity along ``axis`` of the spring."""

    type: Literal["friction_wedge"]
    axis: Literal["x", "y", "z"] = "z"
    k: Quantity("N/m", gt=0, doc="spring-set stiffness")
    mu: Quantity("1", ge=0, lt=1, doc="friction force / spring force (relative friction coefficient)")
    v_eps: Quantity("m/s", gt=0, doc="regularisation speed (tanh)") = 0.01
    k_stick: Quantity("N/m", ge=0, doc="stick stiffness: > 0 makes the friction force a state, a Jenkins "
                      "element (stiffness k_stick in series with a slider of threshold mu |F_spring|, "
                      "Bouc-Wen law) instead of the tanh law; 0: tanh law") = 0.0
    lift_off: bool = Field(False, description="true: the spring set carries compression only (the bolster lifts "
                           "off its springs when the deflection exceeds the static deflection F0 / k; spring force "
                           "and friction then zero), softplus-smoothed over lift_off_eps; false: a linear spring "
                           "that can pull (elements/friction_wedge.py)")
    lift_off_eps: Quantity("m", ge=0, doc="numerics: smoothing length of the lift-off ramp (softplus; the force at "
                           "zero compression is k lift_off_eps ln 2; 0: the ideal ramp)") = 5e-4

    @model_validator(mode="after")
    def _lift_off_vertical(self):
        if self.lift_off and self.axis != "z":
            raise ValueError(f"lift_off = true needs axis = 'z' (a spring set under its load, whose static "
                             f"preload comes from the vertical statics), got axis = {self.axis!r}")
        return self


Connection = Annotated[SpringDamper | Damper | BumpStop | Friction | LeafSpring | UICLink | AxleGuard | Buffers
                       | DrawGear | FrictionWedge, Field(discriminator="type")]
CONNECTION_TYPES = ("spring_damper", "damper", "bump_stop", "friction", "leaf_spring", "uic_link", "axle_guard",
                    "buffers", "draw_gear", "friction_wedge")


@register_schema("vehicle")
class Vehicle(Schema):
    bodies: list[Body]
    wheelsets: list[Wheelset]
    connections: list[Connection]
    contact: ContactBlock
    numerics: Numerics = Numerics()
