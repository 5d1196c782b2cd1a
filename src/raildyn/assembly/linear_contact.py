"""Linearisation of an assembled vehicle with an equivalent (linear) wheel-rail contact instead of its tables.

:meth:`raildyn.assembly.AssembledVehicle.linear_system` with ``contact=EquivalentContact(...)`` linearises the
suspension, inertia and gyroscopic terms from the compiled right-hand side (central differences, contact
switched off) and adds the contact of every wheelset as the linear forces of the classical equivalent-conicity
model (Wickens; seed 003, eqs. 7-8), so that an assembled vehicle can be compared with a hand-written linear model
under the same contact assumptions.

Contact forces on one wheelset (generalised forces on its lateral ``y``, yaw ``psi``, vertical ``z``, roll
``phi_x`` and spin ``phi_y`` coordinates, both wheels together; creep coefficients per wheel)::

    F_y   = -2 phi f22 y' / V - 2 f23 psi' / V + 2 f22 psi - k_g y
    M_z   = -2 f11 e0 (gamma_e / r0) y - 2 f11 e0^2 psi' / V - I_spin V (Lambda / r0) y'
            [+ 2 f23 (y' / V - psi) - 2 f33 psi' / V     with spin_in_yaw]
    F_z   = -2 k_N z - 2 c_N z'
    M_x   = -2 k_N e0^2 phi_x - 2 c_N e0^2 phi_x'
    M_y   = -2 f11 r0^2 phi_y' / V

with V the speed [m/s], ``gamma_e`` the equivalent conicity [-], ``e0`` half the distance of the contact points
[m], ``r0`` the rolling radius [m], ``f11``, ``f22`` [N], ``f23`` [N m], ``f33`` [N m^2] Kalker's creep
coefficients per wheel (``f11 = G a b C11``, ``f22 = G a b C22``, ``f23 = G (a b)^1.5 C23``,
``f33 = G (a b)^2 C33``), ``k_g`` the gravitational (and spin-corrected) lateral stiffness of the wheelset [N/m],
``phi`` the factor of the lateral creepage's ``y'`` term (seed 003 eq. 9: ``e0 / (e0 - r0 gamma0)``; 1 in the
textbook model), ``Lambda`` the wheelset roll per lateral displacement times r0 (seed 003 eq. 8 uses its
``lambda``; the gyroscopic yaw moment ``I_spin Omega phi_x'`` with ``Omega = V / r0`` and
``phi_x = Lambda y / r0``), ``k_N`` and ``c_N`` the normal stiffness [N/m] and damping [N s/m] of one wheel.

The wheelset's roll follows its lateral displacement only through the gyroscopic term (as in seed 003); its roll
and vertical motion are held by the normal contact springs, its spin perturbation by longitudinal creep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

__all__ = ["EquivalentContact", "jacobian_without_contact", "equivalent_contact_matrices",
           "equivalent_linear_system"]


@dataclass(frozen=True)
class EquivalentContact:
    """Linear equivalent wheel-rail contact (module docstring for the equations). SI units throughout.

    conicity : gamma_e [-]; f11, f22 : creep coefficients per wheel [N]; f23 [N m]; f33 [N m^2];
    gravitational_stiffness : k_g per wheelset [N/m]; contact_half_distance : e0 [m];
    rolling_radius : r0 [m]; lateral_creep_factor : phi [-]; gyroscopic_roll : Lambda [-];
    spin_in_yaw : add the spin-creep yaw moments (f23, f33), which seed 003's eq. 8 leaves out;
    normal_stiffness, normal_damping : per wheel [N/m], [N s/m] (None: the vehicle's own Hertz spring and
    damping of its contact block); source : where the values come from (kept in the LinearSystem's name).
    """

    conicity: float
    f11: float
    f22: float
    f23: float
    gravitational_stiffness: float
    contact_half_distance: float
    rolling_radius: float
    f33: float = 0.0
    lateral_creep_factor: float = 1.0
    gyroscopic_roll: float = 0.0
    spin_in_yaw: bool = False
    normal_stiffness: float | None = None
    normal_damping: float | None = None
    source: str = "user"

    def __post_init__(self):
        for name in ("conicity", "f11", "f22", "f23", "f33", "gravitational_stiffness", "contact_half_distance",
                     "rolling_radius", "lateral_creep_factor", "gyroscopic_roll"):
            val = getattr(self, name)
            if not (isinstance(val, (int, float)) and math.isfinite(val)):
                raise ValueError(f"EquivalentContact.{name} must be a finite number (SI), got {val!r}")
        for name in ("f11", "f22", "contact_half_distance", "rolling_radius"):
            if getattr(self, name) <= 0:
                raise ValueError(f"EquivalentContact.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("normal_stiffness", "normal_damping"):
            val = getattr(self, name)
            if val is not None and not (math.isfinite(val) and val >= 0):
                raise ValueError(f"EquivalentContact.{name} must be None or a finite number >= 0, got {val!r}")

    @classmethod
    def from_kalker(cls, *, conicity, a, b, normal_force, gravitational_stiffness, contact_half_distance,
                    rolling_radius, young=2.1e11, poisson=0.3, **kw) -> EquivalentContact:
        """Creep coefficients from the contact ellipse semi-axes ``a`` (rolling direction), ``b`` [m] and Kalker's
        C_ij (:func:`raildyn.contact.kalker.kalker_coefficients`):
        ``f11 = G a b C11``, ``f22 = G a b C22``, ``f23 = G (a b)^1.5 C23``, ``f33 = G (a b)^2 C33`` with
        ``G = E / (2 (1 + nu))``. ``normal_force`` [N] is only checked (> 0) and recorded."""
        from raildyn.contact.kalker import kalker_coefficients

        if not (a > 0 and b > 0 and normal_force > 0):
            raise ValueError(f"EquivalentContact.from_kalker needs a, b, normal_force > 0, got a = {a!r} m, "
                             f"b = {b!r} m, normal_force = {normal_force!r} N")
        G = young / (2 * (1 + poisson))
        c = kalker_coefficients(a / b, poisson)
        ab = a * b
        kw.setdefault("source", f"Kalker C_ij, ellipse a = {a * 1e3:.2f} mm, b = {b * 1e3:.2f} mm, "
                                f"N = {normal_force:.0f} N")
        return cls(conicity=conicity, f11=float(G * ab * c["C11"]), f22=float(G * ab * c["C22"]),
                   f23=float(G * ab**1.5 * c["C23"]), f33=float(G * ab**2 * c["C33"]),
                   gravitational_stiffness=gravitational_stiffness, contact_half_distance=contact_half_distance,
                   rolling_radius=rolling_radius, **kw)

    @classmethod
    def from_bogie_lateral(cls, model="dumitriu2015", **kw) -> EquivalentContact:
        """The contact assumptions of the 17-DOF model (:class:`raildyn.models.BogieVehicleLateral`, seed 003
        eqs. 7-10): ``f11 = chi_x Q``, ``f22 = chi_y Q``, ``f23 = chi_s r0 Q``, ``k_g = 2 Q eps_s (1 - chi_s
        eps_o) / e0``, ``phi`` and ``Lambda = lambda`` of eq. (9), conicity ``gamma_e``; ``model`` a
        BogieVehicleLateral or its parameter set / bundled name."""
        from raildyn.models import BogieVehicleLateral

        m = model if isinstance(model, BogieVehicleLateral) else BogieVehicleLateral(model)
        v, nt = m.values, m.notations
        kw.setdefault("source", f"17-DOF model {m.params.name or m.params.source} (seed 003 eqs. 7-10)")
        return cls(conicity=v.gamma_e, f11=v.chi_x * v.Q_o, f22=v.chi_y * v.Q_o, f23=v.chi_s * v.r_o * v.Q_o,
                   gravitational_stiffness=m._gravitational_stiffness(), contact_half_distance=v.e_o,
                   rolling_radius=v.r_o, lateral_creep_factor=nt["phi"], gyroscopic_roll=nt["lambda"], **kw)

    def with_values(self, **changes) -> EquivalentContact:
        return replace(self, **changes)


def jacobian_without_contact(model, speed: float, x0=None, eps: float = 1e-7):
    """Central-difference Jacobian of the compiled right-hand side on tangent track at ``speed`` [m/s] about
    ``x0`` (default the static equilibrium) with the wheel-rail contact switched off (no wheelset rows), without
    the distance state: suspension, inertia, gravity and gyroscopic terms only (the difference loop is
    :func:`raildyn.assembly.model.rhs_jacobian`, shared with :meth:`AssembledVehicle.jacobian`)."""
    from raildyn.assembly.model import rhs_jacobian

    args = list(model.rhs_args(model._tangent_table(), [0.0], [float(speed)]))
    args[9] = np.zeros((0, model.WI.shape[1]), dtype=model.WI.dtype)  # WI: no wheelset contact
    x0 = model.initial_state() if x0 is None else np.asarray(x0, float)
    return rhs_jacobian(tuple(args), x0, model.diag_size, eps)


def equivalent_contact_matrices(model, contact: EquivalentContact, speed: float):
    """``(Kc, Cc)``: stiffness and damping matrices [SI] over the positions (5 per body) of the equivalent
    contact of every wheelset (module docstring; the forces are ``-Kc q - Cc q'``)."""
    from raildyn.assembly import rhs as R

    V = float(speed)
    if not (V > 0 and math.isfinite(V)):
        raise ValueError(f"the equivalent contact needs a speed > 0 m/s (creep terms scale with 1/V), got {speed!r}")
    nb = len(model.bodies)
    K = np.zeros((5 * nb, 5 * nb))
    C = np.zeros((5 * nb, 5 * nb))
    c = contact
    e0, r0 = c.contact_half_distance, c.rolling_radius
    kN = model.contact_stiffness if c.normal_stiffness is None else c.normal_stiffness
    from raildyn.contact.wheelset_contact import CP_CN

    for w in range(model.WI.shape[0]):
        b = int(model.WI[w, 0])
        cN = float(model.WC[w, CP_CN]) if c.normal_damping is None else c.normal_damping
        Isp = float(model.B[b, R.B_ISPIN])
        y, z, rx, ry, rz = (5 * b + k for k in range(5))
        # lateral: F_y = -2 phi f22 y'/V - 2 f23 psi'/V + 2 f22 psi - k_g y
        C[y, y] += 2 * c.lateral_creep_factor * c.f22 / V
        C[y, rz] += 2 * c.f23 / V
        K[y, rz] += -2 * c.f22
        K[y, y] += c.gravitational_stiffness
        # yaw: M_z = -2 f11 e0 gamma_e / r0 y - 2 f11 e0^2 psi'/V - I_spin V Lambda / r0^2 y'
        K[rz, y] += 2 * c.f11 * e0 * c.conicity / r0
        C[rz, rz] += 2 * c.f11 * e0**2 / V
        C[rz, y] += Isp * V * c.gyroscopic_roll / r0**2
        if c.spin_in_yaw:
            C[rz, y] += -2 * c.f23 / V
            K[rz, rz] += 2 * c.f23
            C[rz, rz] += 2 * c.f33 / V
        # normal contact: vertical and roll
        K[z, z] += 2 * kN
        C[z, z] += 2 * cN
        K[rx, rx] += 2 * kN * e0**2
        C[rx, rx] += 2 * cN * e0**2
        # spin perturbation: longitudinal creep of both wheels
        C[ry, ry] += 2 * c.f11 * r0**2 / V
    return K, C


def equivalent_linear_system(model, speed: float, contact: EquivalentContact, x0=None, eps: float = 1e-7):
    """:class:`~raildyn.system.LinearSystem` of an assembled vehicle at ``speed`` [m/s] with the equivalent
    contact ``contact``: ``K = -M J_qq + Kc``, ``C = -M J_vv + Cc`` with ``J`` from
    :func:`jacobian_without_contact` and ``(Kc, Cc)`` from :func:`equivalent_contact_matrices`."""
    from raildyn.assembly import rhs as R
    from raildyn.system import LinearSystem

    if not isinstance(contact, EquivalentContact):
        raise TypeError(f"contact must be 'tables' or an EquivalentContact, got {contact!r}")
    if model.n_internal:
        raise ValueError(f"{model.description.source}: the equivalent-contact linearisation needs a vehicle "
                         "without internal element states (leaf springs, friction elements, series dampers, "
                         "buffers)")
    nb = len(model.bodies)
    npos = 5 * nb
    J = jacobian_without_contact(model, speed, x0, eps)
    M = model.mass_matrix()
    Kc, Cc = equivalent_contact_matrices(model, contact, speed)
    K = -M @ J[npos:2 * npos, :npos] + Kc
    C = -M @ J[npos:2 * npos, npos:2 * npos] + Cc
    dofs = [f"{b}.{c}" for b in model.bodies for c in R.COORDS]
    units = ["m" if c in ("y", "z") else "rad" for b in model.bodies for c in R.COORDS]
    return LinearSystem(M=M, C=C, K=K, dofs=dofs, dof_units=units, speed=float(speed),
                        name=f"{model.description.name or 'vehicle'} at {speed:g} m/s (linearised, equivalent "
                        f"contact: {contact.source})")
