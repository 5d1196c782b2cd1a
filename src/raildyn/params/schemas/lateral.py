"""Schema ``bogie_vehicle_lateral``: a four-axle bogie vehicle for the 17-DOF linear lateral model (seed 003).

The vehicle is the one of seed 003 (Dumitriu 2015, Figs. 1-2): a carbody (lateral y, roll phi_x, yaw psi), two
bogie frames (y, phi_x, psi) and four wheelsets (y, psi), joined by the primary and secondary suspension. Values
are per element as they enter eqs. (1)-(8) of the seed; the factors printed in the seed's Table 1 (4c_zc,
2k_yc, ...) are the numbers of such elements:

- secondary suspension, per bogie: two springs at +/- ``secondary.half_base`` (stiffnesses ``kx``, ``ky``,
  ``kz`` each), two vertical dampers ``cz`` and two longitudinal (anti-yaw) dampers ``cx`` at the same lateral
  positions, the lateral damping ``cy`` of the whole bogie (one damper in the seed), an anti-roll bar
  ``anti_roll`` [N m/rad];
- primary suspension, per wheelset: two axle-box elements at +/- ``primary.half_base`` with ``kx, ky, kz``
  and ``cx, cy, cz`` each.

Wheel-rail contact (seed 003, eqs. 7-10): rolling radius r_o, half the distance of the contact points e_o,
contact angle gamma_o, wheel and rail profile radii rho_w > rho_r, effective conicity gamma_e (default
``rho_w gamma_o / (rho_w - rho_r)``, Table 2), and the creep coefficients chi_x, chi_y, chi_s given in one of
three ways:

1. directly (``chi_x``, ``chi_y``, ``chi_s``, as the seed's Table 2 does);
2. from the contact ellipse semi-axes ``semi_axis_a`` (rolling direction) and ``semi_axis_b`` (lateral) with
   Kalker's C11, C22, C23 (eq. 10);
3. from neither: the Hertz ellipse of the wheel load on the profile radii (longitudinal curvature 1/r_o,
   lateral 1/rho_r - 1/rho_w), then Kalker (eq. 10).

``young`` (formerly ``young_modulus``, still accepted with a DeprecationWarning) and ``poisson`` give the material
(shear modulus G = E / (2 (1 + nu))).

Dampers may instead be given through the damping ratios of eqs. (30)-(31) (``[damping_ratios]``); a ratio
that is given overrides the damper it defines (``zeta_xc`` -> ``secondary.cx``, ``zeta_yc`` ->
``secondary.cy``, ``zeta_xb`` -> ``primary.cx``, ``zeta_yb`` -> ``primary.cy``).
"""

from __future__ import annotations

from pydantic import Field, field_validator, model_validator

from raildyn.params.schema import Quantity, Schema, register_schema
from raildyn.params.schemas.blocks import ContactMaterial, LinearStage, RigidBody, WheelsetInertia

__all__ = ["BogieVehicleLateralParams"]


class Carbody(RigidBody.variant("_Carbody", required=("roll_inertia", "yaw_inertia"),
                                informational=("pitch_inertia",))):
    """The carbody (:class:`~raildyn.params.schemas.blocks.RigidBody`: mass m_c, J_xc, J_zc; no pitch in the
    lateral model). Height reference: ``cog_above_secondary`` is measured from the **secondary suspension
    plane** up (not from the top of rail; the vehicle schema's ``cog`` is above the top of rail: secondary plane
    height + cog_above_secondary), ``floor_depth`` from the centre of mass down. ``cog_height``, the key's old
    name, is still read (DeprecationWarning): other schemas' ``cog_height`` is above the top of rail."""

    RENAMED = {"cog_height": "cog_above_secondary"}

    cog_above_secondary: Quantity("m", ge=0, doc="height h_c of the carbody centre of mass above the secondary "
                                                 "suspension plane")
    floor_depth: Quantity("m", doc="distance h_p from the carbody centre of mass down to the floor (seed 003, "
                                   "eqs. 20-21; negative if the floor is above the centre of mass)")
    pivot_half_distance: Quantity("m", gt=0, doc="half the bogie pivot distance a_c (2a_c in the seed)")


class Bogie(RigidBody.variant("_Bogie", required=("roll_inertia", "yaw_inertia"),
                              informational=("pitch_inertia",))):
    """A bogie frame (:class:`~raildyn.params.schemas.blocks.RigidBody`: m_b, J_xb, J_zb). Height reference:
    its centre of mass lies ``cog_above_primary`` above the **primary suspension plane** (at axle height) and
    ``cog_below_secondary`` below the **secondary suspension plane**."""

    cog_above_primary: Quantity("m", ge=0, doc="height h_b1 of the bogie centre of mass above the primary "
                                               "suspension plane")
    cog_below_secondary: Quantity("m", ge=0, doc="distance h_b2 of the bogie centre of mass below the "
                                                 "secondary suspension plane")
    half_wheelbase: Quantity("m", gt=0, doc="half the bogie wheelbase a_b (2a_b in the seed)")


class Wheelset(WheelsetInertia.variant("_Wheelset", required=("yaw_inertia", "spin_inertia"),
                                       informational=("roll_inertia",))):
    """A wheelset (:class:`~raildyn.params.schemas.blocks.WheelsetInertia`: m_o, J_zo and the spin inertia J_yo
    of the gyroscopic term of eq. 8; no roll in the lateral model, so ``roll_inertia`` is not used). Its axle is
    at the rolling radius ``contact.rolling_radius`` above the top of rail, the primary suspension plane."""


def _held_by(cls, v):
    if not v > 0:
        raise ValueError("must be > 0 N/m: the 17-DOF model's bodies are held only by these springs")
    return v


class Secondary(LinearStage.variant("_Secondary", required=("cz",))):
    """The secondary suspension of one bogie (:class:`~raildyn.params.schemas.blocks.LinearStage`, values per
    element: two springs k_xc, k_yc, k_zc at +/- b_c = ``half_base``, two vertical dampers c_zc, two
    longitudinal (anti-yaw) dampers c_xc (or ``damping_ratios.zeta_xc``)), with the lateral damping ``cy`` =
    c_yc of the **whole bogie** (one damper in the seed; or ``damping_ratios.zeta_yc``) and an anti-roll bar.
    Height reference: the secondary plane lies ``bogie.cog_below_secondary`` above the bogie's centre of mass and
    ``carbody.cog_above_secondary`` below the carbody's."""

    anti_roll: Quantity("N*m/rad", ge=0, doc="roll stiffness of the anti-roll bar of one bogie k_phi_c") = 0.0

    _held = field_validator("ky", "kz")(_held_by)


class Primary(LinearStage.variant("_Primary", required=("cz",))):
    """The primary suspension of one wheelset (:class:`~raildyn.params.schemas.blocks.LinearStage`, values per
    axle-box element, two per wheelset at +/- b_b = ``half_base``: k_xb, k_yb, k_zb, c_xb (or
    ``damping_ratios.zeta_xb``), c_yb (or ``damping_ratios.zeta_yb``), c_zb). Height reference: the primary
    plane is at axle height, ``bogie.cog_above_primary`` below the bogie's centre of mass."""

    _held = field_validator("kx", "ky", "kz")(_held_by)


_CHI = ("chi_x", "chi_y", "chi_s")
_AXES = ("semi_axis_a", "semi_axis_b")


class Contact(ContactMaterial):
    """Wheel-rail contact of the 17-DOF model (seed 003, eqs. 7-10), on the shared steel constants
    (:class:`~raildyn.params.schemas.blocks.ContactMaterial`: ``young``, formerly ``young_modulus``, and
    ``poisson``). Height reference: the rolling radius r_o is the axle height above the contact points."""

    RENAMED = {"young_modulus": "young"}

    wheel_load: Quantity("N", gt=0, doc="static wheel load Q_o (default: (m_c + 2 m_b + 4 m_o) g / 8)") = None
    rolling_radius: Quantity("m", gt=0, doc="rolling radius r_o of the wheelset in its central position")
    contact_half_distance: Quantity("m", gt=0, doc="half the lateral distance of the contact points e_o")
    contact_angle: Quantity("rad", ge=0, lt=1.0, doc="contact angle gamma_o in the central position")
    wheel_profile_radius: Quantity("m", gt=0, doc="transverse radius rho_w of the (hollow) wheel profile")
    rail_profile_radius: Quantity("m", gt=0, doc="transverse radius rho_r of the rail head profile")
    effective_conicity: Quantity("1", gt=0, lt=1.0, doc="effective conicity gamma_e (default "
                                                        "rho_w gamma_o / (rho_w - rho_r))") = None
    chi_x: Quantity("1", ge=0, doc="longitudinal creep coefficient chi_x = f11 / N (seed 003, eq. 10)") = None
    chi_y: Quantity("1", ge=0, doc="lateral creep coefficient chi_y = f22 / N") = None
    chi_s: Quantity("1", ge=0, doc="spin-lateral creep coefficient chi_s = f23 / (r_o N)") = None
    semi_axis_a: Quantity("m", gt=0, doc="contact ellipse semi-axis a along the rolling direction") = None
    semi_axis_b: Quantity("m", gt=0, doc="contact ellipse semi-axis b across the rolling direction") = None

    @model_validator(mode="after")
    def _one_creep_source(self):
        chi = [k for k in _CHI if getattr(self, k) is not None]
        axes = [k for k in _AXES if getattr(self, k) is not None]
        if chi and len(chi) < 3:
            missing = [k for k in _CHI if k not in chi]
            raise ValueError(f"creep coefficients: give all of contact.chi_x, contact.chi_y, contact.chi_s or "
                             f"none of them; missing: {', '.join('contact.' + k for k in missing)}")
        if axes and len(axes) < 2:
            missing = [k for k in _AXES if k not in axes]
            raise ValueError(f"contact ellipse: give both contact.semi_axis_a and contact.semi_axis_b or neither; "
                             f"missing: contact.{missing[0]}")
        if chi and axes:
            raise ValueError("creep coefficients given twice: give either contact.chi_x/chi_y/chi_s (seed 003, "
                             "Table 2) or contact.semi_axis_a/semi_axis_b (Kalker, eq. 10), not both")
        if self.wheel_profile_radius <= self.rail_profile_radius:
            raise ValueError(f"contact.wheel_profile_radius ({self.wheel_profile_radius:g} m) must be larger than "
                             f"contact.rail_profile_radius ({self.rail_profile_radius:g} m): eq. (9) of seed 003 "
                             "is for a hollow wheel tread on a rail head (rho_w > rho_r)")
        return self


class DampingRatios(Schema):
    zeta_xc: float | None = Field(None, gt=0, le=2, description="longitudinal secondary damping ratio (eq. 30); "
                                  "overrides secondary.cx")
    zeta_yc: float | None = Field(None, gt=0, le=2, description="lateral secondary damping ratio (eq. 30); "
                                  "overrides secondary.cy")
    zeta_xb: float | None = Field(None, gt=0, le=2, description="longitudinal primary damping ratio (eq. 31); "
                                  "overrides primary.cx")
    zeta_yb: float | None = Field(None, gt=0, le=2, description="lateral primary damping ratio (eq. 31); "
                                  "overrides primary.cy")
    carbody_yaw_radius: Quantity("m", gt=0, doc="gyration radius i_zc used in eq. (30) (default "
                                                "sqrt(J_zc / m_c))") = None
    bogie_yaw_radius: Quantity("m", gt=0, doc="gyration radius i_zb used in eq. (31) (default "
                                              "sqrt(J_zb / m_b))") = None


@register_schema("bogie_vehicle_lateral")
class BogieVehicleLateralParams(Schema):
    """A four-axle bogie vehicle for :class:`raildyn.models.BogieVehicleLateral` (module docstring)."""

    carbody: Carbody
    bogie: Bogie
    wheelset: Wheelset
    secondary: Secondary
    primary: Primary
    contact: Contact
    damping_ratios: DampingRatios = DampingRatios()

    @model_validator(mode="after")
    def _each_damper_given_once(self):
        r = self.damping_ratios
        missing = [f"{body}.{c} (or damping_ratios.{z})" for body, c, z in
                   (("secondary", "cx", "zeta_xc"), ("secondary", "cy", "zeta_yc"), ("primary", "cx", "zeta_xb"),
                    ("primary", "cy", "zeta_yb"))
                   if getattr(getattr(self, body), c) is None and getattr(r, z) is None]
        if missing:
            raise ValueError(f"damping not given: {', '.join(missing)}")
        return self
