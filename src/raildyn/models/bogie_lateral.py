"""Linear lateral model of a four-axle bogie vehicle with 17 degrees of freedom (seed 003, eqs. 1-10).

Bodies and degrees of freedom (seed 003, Figs. 1-2; names used by :class:`raildyn.system.LinearSystem`):

=====================  ==============================================  =====================================
body                   DOFs                                            seed symbols
=====================  ==============================================  =====================================
carbody                ``carbody.y``, ``carbody.phi_x``, ``carbody.psi``  y_c, phi_c, alpha_c
bogie i = 1 (front), 2 ``bogie<i>.y``, ``bogie<i>.phi_x``, ``bogie<i>.psi``  y_bi, phi_bi, alpha_bi
wheelset j = 1..4      ``wheelset<j>.y``, ``wheelset<j>.psi``           y_oj, alpha_oj
=====================  ==============================================  =====================================

Bogie 1 leads at x = +a_c, wheelsets 1, 2 at x = a_c +/- a_b, 3, 4 at -a_c +/- a_b (x forward, positive yaw
turns the front to +y). A point at depth h below a body's centre of mass moves laterally by ``y + h phi``.

Suspension (Kelvin-Voigt elements, each force acting on both bodies it joins)
----------------------------------------------------------------------------
With the deflections (carbody minus bogie, bogie minus wheelset)

    d_ci = y_c + h_c phi_c + s_i a_c alpha_c - (y_bi - h_b2 phi_bi)            (secondary lateral, s_1 = +1, s_2 = -1)
    d_ij = y_bi + h_b1 phi_bi + t_j a_b alpha_bi - y_oj                         (primary lateral, t = +1 leading)

the potential energy is

    V = sum_i [k_yc d_ci^2 + (k_phi_c + 2 k_zc b_c^2)(phi_c - phi_bi)^2 / 2 + k_xc b_c^2 (alpha_c - alpha_bi)^2
              + 2 k_zb b_b^2 phi_bi^2]
      + sum_ij [k_yb d_ij^2 + k_xb b_b^2 (alpha_bi - alpha_oj)^2]
      - m_c g h_c phi_c^2 / 2 - sum_i g (h_12 m_c / 2 + h_b1 m_b) phi_bi^2 / 2,     h_12 = h_b1 + h_b2

and the dissipation function the same with ``c`` for ``k`` and one lateral secondary damper per bogie
(``c_yc d_ci'^2 / 2``). Lagrange's equations of V give eqs. (1)-(6) of seed 003 term by term (a test
transcribes eqs. 1-4 and 6 and compares); eq. (5), garbled in the seed's text, is rebuilt from the same
elements:

    J_xb phi_bi'' + 2 c_zc b_c^2 (phi_bi' - phi_c') + c_yc h_b2 d_ci' + 2 c_yb h_b1 [2 (y_bi' + h_b1 phi_bi')
      - (y_oj' + y_o(j+1)')] + 4 c_zb b_b^2 phi_bi' + (k_phi_c + 2 k_zc b_c^2)(phi_bi - phi_c) + 2 k_yc h_b2 d_ci
      + 2 k_yb h_b1 [2 (y_bi + h_b1 phi_bi) - (y_oj + y_o(j+1))] + [4 k_zb b_b^2 - g (h_12 m_c / 2 + h_b1 m_b)]
      phi_bi = 0                                                                                          (5)

Wheel-rail forces (seed 003, eqs. 7-10), per wheelset, with track alignment zeta_j under wheelset j
------------------------------------------------------------------------------------------------------

    m_o y_o'' + [primary] + 2 phi chi_y Q_o / V y_o' + 2 chi_s r_o Q_o / V alpha_o'
      + 2 Q_o eps_s (1 - chi_s eps_o) / e_o y_o - 2 chi_y Q_o alpha_o
      = 2 kappa chi_y Q_o / V zeta' + 2 Q_o eps_s (1 - chi_s eps_o) / e_o zeta                               (7)
    J_zo alpha_o'' + [primary] + J_yo V lambda / r_o^2 y_o' + 2 chi_x Q_o (e_o gamma_e / r_o y_o + e_o^2 / V alpha_o')
      = J_yo V lambda / r_o^2 zeta' + 2 chi_x Q_o e_o gamma_e / r_o zeta                                      (8)

with the notations of eq. (9) (:func:`contact_notations`) and the creep coefficients of eq. (10)
(:func:`kalker_creep_coefficients`). In eq. (7) the seed prints ``kappa = lambda`` on the right-hand side
while the left-hand side carries ``phi = 1 + lambda``; ``alignment_creep="printed"`` (default) keeps the
seed's ``lambda``, ``alignment_creep="relative"`` uses ``phi``, ``phi (y_o' - zeta')/V - alpha_o``. The printed
form is the kinematically right one: the rails do not move, so the wheel's lateral slip is ``y_o' - V alpha_o``
whatever their direction, and only the contact-angle part ``lambda (y_o' - zeta')/V`` depends on the motion
relative to the rails; "relative" mixes a velocity relative to the rails with a yaw relative to the centre line
and puts a creep force ``2 chi_y Q_o zeta'`` on a wheelset rolling along skewed rails (kept to measure that
error: docs/cases/coach003-nonlinear.md, ride). The homogeneous equations, hence the modes and the critical
speed, are the same for both.

The matrices are not symmetric (creep forces): use general eigen-solvers (:mod:`raildyn.analysis`).

References
----------
M. Dumitriu, Influence of the longitudinal and lateral suspension damping on the vibration behaviour in the
railway vehicles, Archive of Mechanical Engineering 62(1), 2015, 115-140 (seed 003).
J.J. Kalker, On the rolling contact of two elastic bodies in the presence of dry friction, Delft, 1967.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from raildyn import params as _params
from raildyn.system import LinearSystem, Output
from raildyn.units import G0

__all__ = [
    "BogieVehicleLateral",
    "contact_notations",
    "effective_conicity",
    "kalker_creep_coefficients",
    "hertz_semi_axes",
    "dampers_from_ratios",
    "damping_ratios",
    "LATERAL_DOFS",
    "lateral_params_from_vehicle",
]

#: DOF names in the order of the matrices.
LATERAL_DOFS = (
    "carbody.y", "carbody.phi_x", "carbody.psi",
    "bogie1.y", "bogie1.phi_x", "bogie1.psi",
    "bogie2.y", "bogie2.phi_x", "bogie2.psi",
    "wheelset1.y", "wheelset1.psi", "wheelset2.y", "wheelset2.psi",
    "wheelset3.y", "wheelset3.psi", "wheelset4.y", "wheelset4.psi",
)
#: unit of each DOF: lateral displacements y [m], roll phi_x and yaw psi [rad]
LATERAL_DOF_UNITS = tuple("m" if d.endswith(".y") else "rad" for d in LATERAL_DOFS)
_IDX = {d: i for i, d in enumerate(LATERAL_DOFS)}


# ------------------------------------------------------------------------------------------ contact functions
def contact_notations(r_o, e_o, gamma_o, rho_w, rho_r) -> dict:
    """The wheel-rail notations of seed 003, eq. (9).

    Parameters
    ----------
    r_o : rolling radius in the central position [m].
    e_o : half the lateral distance between the contact points [m].
    gamma_o : contact angle in the central position [rad].
    rho_w, rho_r : transverse radii of the wheel (hollow) and rail profiles [m], rho_w > rho_r.

    Returns
    -------
    dict with ``lambda``, ``phi``, ``eps_s``, ``eps_o`` [-]:

        lambda = r_o gamma_o / (e_o - r_o gamma_o),   phi = e_o / (e_o - r_o gamma_o),
        eps_s = e_o / (rho_w - rho_r) (e_o + rho_w gamma_o) / (e_o - r_o gamma_o),
        eps_o = (e_o + rho_r gamma_o) / (e_o + rho_w gamma_o).
    """
    if rho_w <= rho_r:
        raise ValueError(f"eq. (9) needs rho_w > rho_r (hollow wheel on a rail head), got rho_w = {rho_w} m, "
                         f"rho_r = {rho_r} m")
    den = e_o - r_o * gamma_o
    if den <= 0:
        raise ValueError(f"eq. (9) needs e_o > r_o gamma_o, got e_o = {e_o} m, r_o gamma_o = {r_o * gamma_o} m")
    return {
        "lambda": r_o * gamma_o / den,
        "phi": e_o / den,
        "eps_s": e_o / (rho_w - rho_r) * (e_o + rho_w * gamma_o) / den,
        "eps_o": (e_o + rho_r * gamma_o) / (e_o + rho_w * gamma_o),
    }


def effective_conicity(gamma_o, rho_w, rho_r) -> float:
    """Effective conicity of two circular-arc profiles, ``gamma_e = rho_w gamma_o / (rho_w - rho_r)`` [-]
    (seed 003, Table 2: 0.0495 with rho_w = 0.5 m, rho_r = 0.3 m gives 0.1237).

    gamma_o [rad]: contact angle; rho_w, rho_r [m]: wheel and rail transverse profile radii (rho_w > rho_r).
    """
    if rho_w <= rho_r:
        raise ValueError(f"effective conicity needs rho_w > rho_r, got rho_w = {rho_w} m, rho_r = {rho_r} m")
    return rho_w * gamma_o / (rho_w - rho_r)


def hertz_semi_axes(wheel_load, r_o, rho_w, rho_r, *, young=2.1e11, poisson=0.3):
    """Hertz contact ellipse semi-axes (a along the rolling direction, b lateral) [m] of a wheel on a rail.

    Relative curvatures: 1/r_o in the rolling plane (straight rail), 1/rho_r - 1/rho_w across (hollow wheel
    tread of radius rho_w on a rail head of radius rho_r), Hertz theory by :func:`raildyn.contact.hertz.hertz`.

    Parameters
    ----------
    wheel_load : normal force N [N]; r_o : rolling radius [m]; rho_w, rho_r : profile radii [m];
    young : Young's modulus [Pa]; poisson : Poisson's ratio [-].
    """
    from raildyn.contact.hertz import hertz

    h = hertz(wheel_load, 1.0 / r_o, 1.0 / rho_r - 1.0 / rho_w, young=young, poisson=poisson)
    return float(h.a), float(h.b)


def kalker_creep_coefficients(a, b, normal_force, r_o, *, shear_modulus=None, young=2.1e11, poisson=0.3):
    """Creep coefficients of seed 003, eq. (10), from Kalker's linear theory.

        chi_x = G a b C11 / N,   chi_y = G a b C22 / N,   chi_s = G (a b)^1.5 C23 / (r_o N)

    Parameters
    ----------
    a, b : contact ellipse semi-axes along and across the rolling direction [m].
    normal_force : N ~ Q_o, the wheel load [N].
    r_o : rolling radius [m].
    shear_modulus : G [Pa] (default E / (2 (1 + nu))).
    young : E [Pa]; poisson : nu [-] (Kalker's C_ij depend on a/b and nu).

    Returns
    -------
    (chi_x, chi_y, chi_s) [-], with C11, C22, C23 from :func:`raildyn.contact.kalker.kalker_coefficients`.
    """
    from raildyn.contact.kalker import kalker_coefficients

    G = young / (2 * (1 + poisson)) if shear_modulus is None else shear_modulus
    c = kalker_coefficients(a / b, poisson)
    ab = a * b
    return (float(G * ab * c["C11"] / normal_force), float(G * ab * c["C22"] / normal_force),
            float(G * ab**1.5 * c["C23"] / (r_o * normal_force)))


# ------------------------------------------------------------------------------------------ damping ratios
def damping_ratios(*, c_xc, c_yc, k_xc, k_yc, m_c, b_c, i_zc, c_xb, c_yb, k_xb, k_yb, m_b, b_b, i_zb) -> dict:
    """Damping ratios of seed 003, eqs. (30)-(31) [-], from per-element values.

        zeta_xc = 4 c_xc / (2 sqrt(4 k_xc m_c)) b_c / i_zc,   zeta_yc = 2 c_yc / (2 sqrt(4 k_yc m_c))
        zeta_xb = 4 c_xb / (2 sqrt(4 k_xb m_b)) b_b / i_zb,   zeta_yb = 4 c_yb / (2 sqrt(4 k_yb m_b))

    c [N s/m], k [N/m], m [kg], b, i (gyration radii about the vertical axis) [m]. A ratio whose stiffness is
    zero (no spring in that direction) is undefined: ``inf`` with a damper, ``nan`` without one.
    """

    def ratio(n_c, c, k, m):
        crit = 2 * math.sqrt(4 * k * m)
        if crit == 0.0:
            return math.inf if c > 0 else math.nan
        return n_c * c / crit

    return {
        "zeta_xc": ratio(4, c_xc, k_xc, m_c) * b_c / i_zc,
        "zeta_yc": ratio(2, c_yc, k_yc, m_c),
        "zeta_xb": ratio(4, c_xb, k_xb, m_b) * b_b / i_zb,
        "zeta_yb": ratio(4, c_yb, k_yb, m_b),
    }


def dampers_from_ratios(*, k_xc, k_yc, m_c, b_c, i_zc, k_xb, k_yb, m_b, b_b, i_zb, zeta_xc=None, zeta_yc=None,
                        zeta_xb=None, zeta_yb=None) -> dict:
    """Dampers [N s/m] that give the damping ratios of eqs. (30)-(31) (the inverse of :func:`damping_ratios`);
    only the ratios given are returned (keys ``c_xc``, ``c_yc``, ``c_xb``, ``c_yb``)."""
    out = {}
    if zeta_xc is not None:
        out["c_xc"] = zeta_xc * 2 * math.sqrt(4 * k_xc * m_c) * i_zc / (4 * b_c)
    if zeta_yc is not None:
        out["c_yc"] = zeta_yc * 2 * math.sqrt(4 * k_yc * m_c) / 2
    if zeta_xb is not None:
        out["c_xb"] = zeta_xb * 2 * math.sqrt(4 * k_xb * m_b) * i_zb / (4 * b_b)
    if zeta_yb is not None:
        out["c_yb"] = zeta_yb * 2 * math.sqrt(4 * k_yb * m_b) / 4
    return out


# ------------------------------------------------------------------------------------------ the model
@dataclass(frozen=True)
class _Values:
    """Resolved per-element values in SI (what enters eqs. 1-8)."""

    m_c: float
    J_xc: float
    J_zc: float
    h_c: float
    h_p: float
    a_c: float
    m_b: float
    J_xb: float
    J_zb: float
    h_b1: float
    h_b2: float
    a_b: float
    m_o: float
    J_zo: float
    J_yo: float
    k_xc: float
    k_yc: float
    k_zc: float
    c_xc: float
    c_yc: float
    c_zc: float
    b_c: float
    k_phi: float
    k_xb: float
    k_yb: float
    k_zb: float
    c_xb: float
    c_yb: float
    c_zb: float
    b_b: float
    Q_o: float
    r_o: float
    e_o: float
    gamma_o: float
    gamma_e: float
    rho_w: float
    rho_r: float
    chi_x: float
    chi_y: float
    chi_s: float
    g: float


class BogieVehicleLateral:
    """The 17-DOF linear lateral model of a four-axle bogie vehicle (seed 003, eqs. 1-10; module docstring).

    Parameters
    ----------
    params : ParameterSet, str or path
        A ``bogie_vehicle_lateral`` parameter set (e.g. the bundled ``"dumitriu2015"``).
    alignment_creep : {"printed", "relative"}
        Factor of the track-alignment velocity in the lateral creep force of eq. (7): the seed's ``lambda``
        ("printed", default) or ``phi`` ("relative": creepage from the motion relative to the rails).
    gravity : float
        Gravitational acceleration g [m/s^2] in the gravity terms of eqs. (2), (5) and the default wheel load.

    Attributes
    ----------
    values : the resolved per-element values (dampers from damping ratios, creep coefficients from Kalker).
    creep_source : how chi_x, chi_y, chi_s were obtained ("given", "ellipse + Kalker", "Hertz + Kalker").
    notations : eq. (9) notations (lambda, phi, eps_s, eps_o).

    Examples
    --------
    >>> from raildyn.models import BogieVehicleLateral
    >>> veh = BogieVehicleLateral("dumitriu2015")
    >>> sys = veh.linear_system(200 / 3.6)          # LinearSystem at 200 km/h
    >>> sys.dofs[:3]
    ('carbody.y', 'carbody.phi_x', 'carbody.psi')
    """

    dofs = LATERAL_DOFS

    def __init__(self, params="dumitriu2015", *, alignment_creep: str = "printed", gravity: float = G0):
        if alignment_creep not in ("printed", "relative"):
            raise ValueError(f"alignment_creep must be 'printed' or 'relative', got {alignment_creep!r}")
        pset = _params.load(params)
        if pset.schema != "bogie_vehicle_lateral":
            raise _params.ParameterError(
                pset.source, [f"key 'schema': {pset.schema!r} is not a lateral bogie vehicle; "
                              "BogieVehicleLateral needs schema = \"bogie_vehicle_lateral\""])
        self.params = pset
        self.alignment_creep = alignment_creep
        self.gravity = float(gravity)
        self.values, self.creep_source = self._resolve(pset)
        v = self.values
        self.notations = contact_notations(v.r_o, v.e_o, v.gamma_o, v.rho_w, v.rho_r)
        self._M, self._C0, self._C1, self._C2, self._K = self._assemble()

    # ------------------------------------------------------------------ parameters
    def _resolve(self, pset):
        p = pset.values
        cb, bg, ws, sec, pri, ct, dr = (p.carbody, p.bogie, p.wheelset, p.secondary, p.primary, p.contact,
                                        p.damping_ratios)
        g = self.gravity
        i_zc = dr.carbody_yaw_radius or math.sqrt(cb.yaw_inertia / cb.mass)
        i_zb = dr.bogie_yaw_radius or math.sqrt(bg.yaw_inertia / bg.mass)
        c = dampers_from_ratios(k_xc=sec.kx, k_yc=sec.ky, m_c=cb.mass, b_c=sec.half_base, i_zc=i_zc,
                                k_xb=pri.kx, k_yb=pri.ky, m_b=bg.mass, b_b=pri.half_base, i_zb=i_zb,
                                zeta_xc=dr.zeta_xc, zeta_yc=dr.zeta_yc, zeta_xb=dr.zeta_xb, zeta_yb=dr.zeta_yb)
        if dr.zeta_xc is not None and sec.kx == 0:
            raise _params.ParameterError(pset.source, ["key 'damping_ratios.zeta_xc': eq. (30) needs "
                                                       "secondary.kx > 0"])
        Q = ct.wheel_load or (cb.mass + 2 * bg.mass + 4 * ws.mass) * g / 8
        gamma_e = ct.effective_conicity or effective_conicity(ct.contact_angle, ct.wheel_profile_radius,
                                                              ct.rail_profile_radius)
        if ct.chi_x is not None:
            chi = (ct.chi_x, ct.chi_y, ct.chi_s)
            source = "given"
        else:
            if ct.semi_axis_a is not None:
                a, b = ct.semi_axis_a, ct.semi_axis_b
                source = "ellipse + Kalker"
            else:
                a, b = hertz_semi_axes(Q, ct.rolling_radius, ct.wheel_profile_radius, ct.rail_profile_radius,
                                       young=ct.young, poisson=ct.poisson)
                source = "Hertz + Kalker"
            chi = kalker_creep_coefficients(a, b, Q, ct.rolling_radius, young=ct.young,
                                            poisson=ct.poisson)
            self.semi_axes = (a, b)
        vals = _Values(
            m_c=cb.mass, J_xc=cb.roll_inertia, J_zc=cb.yaw_inertia, h_c=cb.cog_above_secondary, h_p=cb.floor_depth,
            a_c=cb.pivot_half_distance, m_b=bg.mass, J_xb=bg.roll_inertia, J_zb=bg.yaw_inertia,
            h_b1=bg.cog_above_primary, h_b2=bg.cog_below_secondary, a_b=bg.half_wheelbase, m_o=ws.mass,
            J_zo=ws.yaw_inertia, J_yo=ws.spin_inertia, k_xc=sec.kx, k_yc=sec.ky, k_zc=sec.kz,
            c_xc=c["c_xc"] if "c_xc" in c else sec.cx, c_yc=c["c_yc"] if "c_yc" in c else sec.cy, c_zc=sec.cz,
            b_c=sec.half_base, k_phi=sec.anti_roll, k_xb=pri.kx, k_yb=pri.ky, k_zb=pri.kz,
            c_xb=c["c_xb"] if "c_xb" in c else pri.cx, c_yb=c["c_yb"] if "c_yb" in c else pri.cy, c_zb=pri.cz,
            b_b=pri.half_base, Q_o=Q, r_o=ct.rolling_radius,
            e_o=ct.contact_half_distance, gamma_o=ct.contact_angle, gamma_e=gamma_e,
            rho_w=ct.wheel_profile_radius, rho_r=ct.rail_profile_radius, chi_x=chi[0], chi_y=chi[1],
            chi_s=chi[2], g=g,
        )
        self.yaw_radii = (i_zc, i_zb)
        return vals, source

    @classmethod
    def from_vehicle(cls, vehicle, contact, *, floor_depth: float, wheel_load: float | None = None,
                     **options) -> BogieVehicleLateral:
        """The 17-DOF model of a four-axle bogie vehicle described by a ``vehicle`` file (one file per vehicle:
        e.g. ``"coach003"``) with the linear contact ``contact`` (an
        :class:`~raildyn.assembly.linear_contact.EquivalentContact` or a ``[contact]`` table of this schema):
        :func:`lateral_params_from_vehicle` derives the parameter set; ``options`` go to the constructor."""
        gravity = options.get("gravity", G0)
        return cls(lateral_params_from_vehicle(vehicle, contact, floor_depth=floor_depth, wheel_load=wheel_load,
                                               gravity=gravity), **options)

    def damping_ratios(self) -> dict:
        """Damping ratios zeta_xc, zeta_yc, zeta_xb, zeta_yb of eqs. (30)-(31) of the resolved dampers [-]."""
        v = self.values
        i_zc, i_zb = self.yaw_radii
        return damping_ratios(c_xc=v.c_xc, c_yc=v.c_yc, k_xc=v.k_xc, k_yc=v.k_yc, m_c=v.m_c, b_c=v.b_c, i_zc=i_zc,
                              c_xb=v.c_xb, c_yb=v.c_yb, k_xb=v.k_xb, k_yb=v.k_yb, m_b=v.m_b, b_b=v.b_b, i_zb=i_zb)

    def with_values(self, changes: dict) -> BogieVehicleLateral:
        """A new model with parameter changes ``{"dotted.key": value}`` (units allowed), e.g.
        ``{"damping_ratios.zeta_yb": 0.4}``."""
        return BogieVehicleLateral(self.params.with_values(changes), alignment_creep=self.alignment_creep,
                                   gravity=self.gravity)

    # ------------------------------------------------------------------ geometry
    @property
    def wheelset_positions(self) -> np.ndarray:
        """Longitudinal positions of wheelsets 1-4 from the carbody centre [m] (forward positive)."""
        v = self.values
        return np.array([v.a_c + v.a_b, v.a_c - v.a_b, -v.a_c + v.a_b, -v.a_c - v.a_b])

    @property
    def floor_points(self) -> dict:
        """Reference points of eqs. (20)-(21): name -> x [m] along the carbody at floor depth h_p."""
        a_c = self.values.a_c
        return {"centre": 0.0, "front": a_c, "rear": -a_c}

    # ------------------------------------------------------------------ assembly
    def _assemble(self):
        v = self.values
        n = len(LATERAL_DOFS)
        M = np.zeros((n, n))
        K = np.zeros((n, n))
        C0 = np.zeros((n, n))  # speed-independent damping
        C1 = np.zeros((n, n))  # times 1/V (creep damping)
        C2 = np.zeros((n, n))  # times V (gyroscopic)

        def row(**coef):
            r = np.zeros(n)
            for name, val in coef.items():
                body, dof = name.split("_", 1)
                r[_IDX[f"{body}.{dof}"]] += val
            return r

        def element(k, c, r):
            K[:] += k * np.outer(r, r)
            C0[:] += c * np.outer(r, r)

        for nm, val in (("carbody.y", v.m_c), ("carbody.phi_x", v.J_xc), ("carbody.psi", v.J_zc)):
            M[_IDX[nm], _IDX[nm]] = val
        for i in (1, 2):
            for d, val in (("y", v.m_b), ("phi_x", v.J_xb), ("psi", v.J_zb)):
                M[_IDX[f"bogie{i}.{d}"], _IDX[f"bogie{i}.{d}"]] = val
        for j in (1, 2, 3, 4):
            M[_IDX[f"wheelset{j}.y"], _IDX[f"wheelset{j}.y"]] = v.m_o
            M[_IDX[f"wheelset{j}.psi"], _IDX[f"wheelset{j}.psi"]] = v.J_zo

        for i, s in ((1, 1.0), (2, -1.0)):
            b = f"bogie{i}"
            # secondary lateral: two springs k_yc, the bogie's lateral damping c_yc (eqs. 1, 3, 4, 5)
            r = row(carbody_y=1.0, carbody_phi_x=v.h_c, carbody_psi=s * v.a_c)
            r += -row(**{f"{b}_y": 1.0, f"{b}_phi_x": -v.h_b2})
            element(2 * v.k_yc, v.c_yc, r)
            # secondary vertical springs/dampers at +/- b_c and anti-roll bar: relative roll (eqs. 2, 5)
            r = row(carbody_phi_x=1.0, **{f"{b}_phi_x": -1.0})
            element(v.k_phi + 2 * v.k_zc * v.b_c**2, 2 * v.c_zc * v.b_c**2, r)
            # secondary longitudinal springs and anti-yaw dampers at +/- b_c: relative yaw (eqs. 3, 6)
            r = row(carbody_psi=1.0, **{f"{b}_psi": -1.0})
            element(2 * v.k_xc * v.b_c**2, 2 * v.c_xc * v.b_c**2, r)
            for j, t in ((2 * i - 1, 1.0), (2 * i, -1.0)):
                w = f"wheelset{j}"
                # primary lateral: two axle-box elements (eqs. 4-7)
                r = row(**{f"{b}_y": 1.0, f"{b}_phi_x": v.h_b1, f"{b}_psi": t * v.a_b, f"{w}_y": -1.0})
                element(2 * v.k_yb, 2 * v.c_yb, r)
                # primary vertical at +/- b_b: bogie roll (eq. 5; wheelsets do not roll)
                r = row(**{f"{b}_phi_x": 1.0})
                element(2 * v.k_zb * v.b_b**2, 2 * v.c_zb * v.b_b**2, r)
                # primary longitudinal at +/- b_b: relative yaw (eqs. 6, 8)
                r = row(**{f"{b}_psi": 1.0, f"{w}_psi": -1.0})
                element(2 * v.k_xb * v.b_b**2, 2 * v.c_xb * v.b_b**2, r)
            # gravity (eq. 5)
            K[_IDX[f"{b}.phi_x"], _IDX[f"{b}.phi_x"]] -= v.g * ((v.h_b1 + v.h_b2) * v.m_c / 2 + v.h_b1 * v.m_b)
        K[_IDX["carbody.phi_x"], _IDX["carbody.phi_x"]] -= v.m_c * v.g * v.h_c  # eq. (2)

        # wheel-rail forces, eqs. (7)-(8)
        nt = self.notations
        kg = self._gravitational_stiffness()
        for j in (1, 2, 3, 4):
            y, a = _IDX[f"wheelset{j}.y"], _IDX[f"wheelset{j}.psi"]
            C1[y, y] += 2 * nt["phi"] * v.chi_y * v.Q_o
            C1[y, a] += 2 * v.chi_s * v.r_o * v.Q_o
            K[y, y] += kg
            K[y, a] += -2 * v.chi_y * v.Q_o
            C2[a, y] += v.J_yo * nt["lambda"] / v.r_o**2
            K[a, y] += 2 * v.chi_x * v.Q_o * v.e_o * v.gamma_e / v.r_o
            C1[a, a] += 2 * v.chi_x * v.Q_o * v.e_o**2
        return M, C0, C1, C2, K

    def _gravitational_stiffness(self) -> float:
        """Lateral stiffness of the wheel-rail contact per wheelset, 2 Q_o eps_s (1 - chi_s eps_o) / e_o [N/m]
        (seed 003, eq. 7: gravitational stiffness with the spin-creep correction)."""
        v, nt = self.values, self.notations
        return 2 * v.Q_o * nt["eps_s"] * (1 - v.chi_s * nt["eps_o"]) / v.e_o

    def matrices(self, speed: float):
        """(M, C, K) [SI] at ``speed`` [m/s]: ``C = C0 + C1 / V + C2 V`` (creep damping and gyroscopic term)."""
        V = _check_speed(speed)
        return self._M.copy(), self._C0 + self._C1 / V + self._C2 * V, self._K.copy()

    def input_matrices(self, speed: float):
        """(Ku, Cu) (17, 4): generalised forces per unit track alignment zeta_j and its rate (eqs. 7-8)."""
        V = _check_speed(speed)
        v, nt = self.values, self.notations
        kappa = nt["lambda"] if self.alignment_creep == "printed" else nt["phi"]
        kg = self._gravitational_stiffness()
        Ku = np.zeros((17, 4))
        Cu = np.zeros((17, 4))
        for j in range(4):
            y, a = _IDX[f"wheelset{j + 1}.y"], _IDX[f"wheelset{j + 1}.psi"]
            Cu[y, j] = 2 * kappa * v.chi_y * v.Q_o / V
            Ku[y, j] = kg
            Cu[a, j] = v.J_yo * V * nt["lambda"] / v.r_o**2
            Ku[a, j] = 2 * v.chi_x * v.Q_o * v.e_o * v.gamma_e / v.r_o
        return Ku, Cu

    def linear_system(self, speed: float) -> LinearSystem:
        """The model at ``speed`` [m/s] as a :class:`~raildyn.system.LinearSystem`.

        Inputs ``alignment.1`` ... ``alignment.4``: lateral track alignment [m] under wheelsets 1-4, at
        positions :attr:`wheelset_positions` (the wheelbase delays of eqs. 11-16); excitation
        ``"track.alignment"`` drives all four with one profile. Outputs:

        - ``floor.centre``, ``floor.front``, ``floor.rear``: lateral carbody displacement at floor depth h_p at
          the centre and above the bogies, ``y_c + x alpha_c + h_p phi_c`` [m] (eqs. 19-21; use ``:acc`` for
          eq. 22);
        - ``relative.<j>``: wheelset-track lateral displacement ``y_oj - zeta_j`` [m] (Table 3);
        - ``creepage_x.<j>``: longitudinal creepage ``gamma_e (y_oj - zeta_j) / r_o + e_o alpha_oj' / V`` [-];
        - ``creepage_y.<j>``: lateral creepage ``(phi y_oj' - kappa zeta_j') / V - alpha_oj`` [-] (kappa as in
          eq. 7, see ``alignment_creep``);
        - ``creepage_spin.<j>``: spin creepage ``alpha_oj' / V - eps_s eps_o (y_oj - zeta_j) / (e_o r_o)`` [1/m]
          (the two chi_s terms of eq. 7: yaw rate and the change of contact angle).

        The creepages are those whose products with the creep coefficients give the creep forces of eqs. (7)-(8):
        per wheel, the lateral force is ``-Q_o (chi_y creepage_y + chi_s r_o creepage_spin)`` on both wheels and
        the longitudinal ``chi_x Q_o creepage_x`` with opposite signs on the two wheels (their yaw moment is
        eq. 8's ``2 chi_x Q_o e_o creepage_x``), so ``creepage_x`` is the magnitude per wheel.
        """
        V = _check_speed(speed)
        M, C, K = self.matrices(V)
        Ku, Cu = self.input_matrices(V)
        v, nt = self.values, self.notations
        kappa = nt["lambda"] if self.alignment_creep == "printed" else nt["phi"]
        n, m = 17, 4
        outputs = {}
        zu = np.zeros(m)
        for name, x in self.floor_points.items():
            dq = np.zeros(n)
            dq[_IDX["carbody.y"]] = 1.0
            dq[_IDX["carbody.psi"]] = x
            dq[_IDX["carbody.phi_x"]] = v.h_p
            outputs[f"floor.{name}"] = Output(dq, np.zeros(n), zu, zu, "m",
                                              f"carbody lateral displacement at the floor, x = {x:g} m")
        for j in range(4):
            y, a = _IDX[f"wheelset{j + 1}.y"], _IDX[f"wheelset{j + 1}.psi"]
            e = np.zeros(m)
            e[j] = 1.0
            dq = np.zeros(n)
            dq[y] = 1.0
            outputs[f"relative.{j + 1}"] = Output(dq, np.zeros(n), -e, zu, "m",
                                                  f"lateral displacement of wheelset {j + 1} relative to the track")
            dq = np.zeros(n)
            dq[y] = v.gamma_e / v.r_o
            dv = np.zeros(n)
            dv[a] = v.e_o / V
            outputs[f"creepage_x.{j + 1}"] = Output(dq, dv, -v.gamma_e / v.r_o * e, zu, "1",
                                                    f"longitudinal creepage of wheelset {j + 1}")
            dq = np.zeros(n)
            dq[a] = -1.0
            dv = np.zeros(n)
            dv[y] = nt["phi"] / V
            outputs[f"creepage_y.{j + 1}"] = Output(dq, dv, zu, -kappa / V * e, "1",
                                                    f"lateral creepage of wheelset {j + 1}")
            ks = nt["eps_s"] * nt["eps_o"] / (v.e_o * v.r_o)
            dq = np.zeros(n)
            dq[y] = -ks
            dv = np.zeros(n)
            dv[a] = 1.0 / V
            outputs[f"creepage_spin.{j + 1}"] = Output(dq, dv, ks * e, zu, "1/m",
                                                       f"spin creepage of wheelset {j + 1}")
        return LinearSystem(
            M, C, K, LATERAL_DOFS, Ku, Cu,
            inputs=tuple(f"alignment.{j}" for j in (1, 2, 3, 4)),
            input_positions=self.wheelset_positions,
            excitations={"track.alignment": np.ones(4)},
            outputs=outputs, speed=V, name=f"BogieVehicleLateral({self.params.name or self.params.source})",
            dof_units=LATERAL_DOF_UNITS,
        )


def _check_speed(speed) -> float:
    try:
        V = float(speed)
    except (TypeError, ValueError):
        raise ValueError(f"speed must be a number in m/s, got {speed!r}") from None
    if not (V > 0 and math.isfinite(V)):
        raise ValueError(f"speed must be a finite number > 0 m/s (the creep terms of eqs. 7-8 scale with 1/V), "
                         f"got {speed!r}")
    return V


# ------------------------------------------------------------------------------------------ from a vehicle file
def _contact_from_equivalent(ec, Q: float) -> dict:
    """The 17-DOF contact keys (seed 003, eqs. 7-10) of an equivalent contact ``ec``
    (:class:`raildyn.assembly.linear_contact.EquivalentContact`) at the wheel load ``Q`` [N]:

    - ``chi_x = f11 / Q``, ``chi_y = f22 / Q``, ``chi_s = f23 / (r0 Q)``;
    - the contact angle from the creep factor of eq. (9), ``phi = e0 / (e0 - r0 gamma_o)``:
      ``gamma_o = e0 (1 - 1 / phi) / r0`` (and eq. 9's ``lambda = phi - 1`` must be the gyroscopic roll);
    - the profile radii rho_w > rho_r from the two remaining equations, the effective conicity
      ``gamma_e = rho_w gamma_o / (rho_w - rho_r)`` (Table 2) and the gravitational stiffness
      ``k_g = 2 Q eps_s (1 - chi_s eps_o) / e0`` (eq. 7), solved for ``d = rho_w - rho_r`` by Brent's method
      (with ``gamma_o = 0``, eq. 7 gives ``d = 2 Q (1 - chi_s) / k_g`` and rho_w is not fixed: then
      ``rho_w = 2 d`` is taken; nothing in eqs. 1-8 depends on it).
    """
    from scipy.optimize import brentq

    if ec.spin_in_yaw:
        raise ValueError("the 17-DOF model (seed 003, eq. 8) has no spin-creep yaw moment: give an EquivalentContact "
                         "with spin_in_yaw=False")
    e0, r0, phi = ec.contact_half_distance, ec.rolling_radius, ec.lateral_creep_factor
    if not (1.0 <= phi < 10.0):
        raise ValueError(f"EquivalentContact.lateral_creep_factor = {phi!r}: eq. (9) of seed 003 needs "
                         "phi = e0 / (e0 - r0 gamma_o) >= 1")
    lam = phi - 1.0
    if not math.isclose(ec.gyroscopic_roll, lam, rel_tol=1e-9, abs_tol=1e-12):
        raise ValueError(f"EquivalentContact.gyroscopic_roll = {ec.gyroscopic_roll!r} but eq. (9) of seed 003 ties "
                         f"it to the lateral creep factor: lambda = phi - 1 = {lam!r}")
    chi_x, chi_y, chi_s = ec.f11 / Q, ec.f22 / Q, ec.f23 / (r0 * Q)
    g_o = e0 * (1.0 - 1.0 / phi) / r0
    ge, kg = ec.conicity, ec.gravitational_stiffness
    if not kg > 0:
        raise ValueError(f"EquivalentContact.gravitational_stiffness = {kg!r} N/m: the 17-DOF model's eq. (7) needs "
                         "k_g > 0 (hollow wheel on a rail head)")

    def kg_of(d):
        rho_w = ge * d / g_o
        rho_r = rho_w - d
        nt = contact_notations(r0, e0, g_o, rho_w, rho_r)
        return 2 * Q * nt["eps_s"] * (1 - chi_s * nt["eps_o"]) / e0

    if g_o == 0.0:
        d = 2 * Q * (1 - chi_s) / kg
        rho_w = 2 * d
    else:
        if not ge > g_o:
            raise ValueError(f"EquivalentContact.conicity = {ge!r} must exceed the contact angle {g_o!r} rad that its "
                             "lateral creep factor gives (rho_w gamma_o / (rho_w - rho_r) > gamma_o)")
        lo, hi = 1e-6, 1e3
        flo, fhi = kg_of(lo) - kg, kg_of(hi) - kg
        if flo * fhi > 0:
            raise ValueError(f"no profile radii reproduce the gravitational stiffness {kg:.6g} N/m with conicity "
                             f"{ge:g} and contact angle {g_o:.6g} rad (seed 003, eqs. 7 and 9)")
        d = brentq(lambda d: kg_of(d) - kg, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=200)
        rho_w = ge * d / g_o
    return {"wheel_load": Q, "rolling_radius": r0, "contact_half_distance": e0, "contact_angle": g_o,
            "wheel_profile_radius": rho_w, "rail_profile_radius": rho_w - d, "effective_conicity": ge,
            "chi_x": chi_x, "chi_y": chi_y, "chi_s": chi_s}


def lateral_params_from_vehicle(vehicle, contact, *, floor_depth: float, wheel_load: float | None = None,
                                gravity: float = G0):
    """The ``bogie_vehicle_lateral`` parameter set (seed 003's 17-DOF model) of a four-axle bogie vehicle
    described by a ``vehicle`` file, with the linear contact ``contact``.

    Parameters
    ----------
    vehicle : ParameterSet, bundled name or path of schema ``vehicle``
        One carbody, two bogie frames, four wheelsets; linear ``spring_damper`` connections only: two per wheelset
        between its bogie and it (primary) at y = +/- b_b, two per bogie between the carbody and it (secondary) at
        y = +/- b_c, every element of a stage alike.
    contact : EquivalentContact or dict
        An :class:`~raildyn.assembly.linear_contact.EquivalentContact` (converted by
        :func:`_contact_from_equivalent`), or the ``[contact]`` table of a ``bogie_vehicle_lateral`` set (keys
        and units of that schema).
    floor_depth : float
        h_p [m], the floor's depth below the carbody's centre of mass (outputs of eqs. 20-21; a vehicle file
        has no floor).
    wheel_load : float, optional
        Q_o [N] per wheel (default: the vehicle's weight over its 8 wheels, ``sum m g / 8``).
    gravity : float
        g [m/s^2] of the default wheel load.

    How the 17-DOF keys come from the file (heights above the top of rail there, relative to the suspension
    planes in the 17-DOF schema): ``carbody.cog_above_secondary = z_carbody - z_secondary``, ``bogie.cog_above_primary =
    z_bogie - z_primary``, ``bogie.cog_below_secondary = z_secondary - z_bogie``; ``pivot_half_distance = |x_bogie
    - x_carbody|``, ``half_wheelbase = |x_wheelset - x_bogie|``; per-element ``kx, ky, kz, cx, cz`` of each stage
    and ``half_base = |y|`` of its elements; ``secondary.cy`` the lateral damping of the whole bogie (sum over its
    elements); ``secondary.anti_roll`` the sum of the elements' roll stiffness ``k_rot[0]``; roll and yaw inertia
    the diagonal of each body's tensor. Anything the 17-DOF model cannot represent (other element types, track
    connections, asymmetry, roll-yaw products of inertia, rotational stiffness other than the roll bar) is an
    error naming the connection or body.
    """
    from raildyn.assembly.linear_contact import EquivalentContact

    vp = _params.load(vehicle)
    src = vp.source
    if vp.schema != "vehicle":
        raise _params.ParameterError(src, [f"key 'schema': {vp.schema!r}; lateral_params_from_vehicle needs a "
                                           "vehicle description (schema = \"vehicle\")"])
    v = vp.values

    def fail(msg):
        raise _params.ParameterError(src, [msg])

    bodies = {b.name: b for b in v.bodies}
    wsets = {w.name: w for w in v.wheelsets}
    if len(wsets) != 4:
        fail(f"key 'wheelsets': the 17-DOF model has 4 wheelsets, the file has {len(wsets)}")
    other = [c.name for c in v.connections if c.type != "spring_damper"]
    if other:
        fail(f"connections {', '.join(other)}: the 17-DOF model has linear spring-dampers only (type = "
             "\"spring_damper\")")
    track = [c.name for c in v.connections if "track" in (c.a.body, c.b.body)]
    if track:
        fail(f"connections {', '.join(track)}: the 17-DOF model has no connection to the track")
    prim, sec = [], []
    for c in v.connections:
        ends = {c.a.body, c.b.body}
        if ends & set(wsets):
            prim.append(c)
        else:
            sec.append(c)
    bogies = sorted({e for c in prim for e in (c.a.body, c.b.body) if e in bodies},
                    key=lambda n: -bodies[n].cog[0])
    carb = sorted(set(bodies) - set(bogies))
    if len(bogies) != 2 or len(carb) != 1:
        fail(f"key 'bodies': the 17-DOF model has one carbody and two bogies holding the wheelsets; the file's "
             f"wheelsets hang from {bogies or 'no body'}, other bodies: {carb}")
    cb, (b1, b2) = bodies[carb[0]], (bodies[n] for n in bogies)

    def one(values, what, rel=1e-9):
        vals = [float(x) for x in values]
        if any(not math.isclose(x, vals[0], rel_tol=rel, abs_tol=1e-12) for x in vals):
            fail(f"{what} differ ({', '.join(f'{x:g}' for x in vals)}): the 17-DOF model needs a symmetric "
                 "vehicle")
        return vals[0]

    def diag(body, name):
        J = body.inertia.matrix()
        if abs(J[0, 2]) > 1e-9 * max(J[0, 0], J[2, 2]):
            fail(f"bodies '{name}'.inertia: a roll-yaw product of inertia ({J[0, 2]:g} kg m^2), which the 17-DOF "
                 "model (diagonal mass matrix) has not")
        return float(J[0, 0]), float(J[2, 2])

    def stage(conns, what, n_expected):
        if len(conns) != n_expected:
            fail(f"{what}: {n_expected} spring-dampers expected (two per {'wheelset' if n_expected == 8 else 'bogie'}"
                 f"), the file has {len(conns)}: {', '.join(c.name for c in conns)}")
        for c in conns:
            if (c.a.x, c.a.y, c.a.z) != (c.b.x, c.b.y, c.b.z):
                fail(f"connection '{c.name}': its ends a and b are at different points; the 17-DOF model's elements "
                     "join coincident points")
            if any(c.k_rot[1:]) or any(c.c_rot):
                fail(f"connection '{c.name}': rotational stiffness about y, z or rotational damping, which the "
                     "17-DOF model has not (only an anti-roll bar, k_rot[0], in the secondary)")
        if what == "primary" and any(c.k_rot[0] for c in conns):
            fail("primary connections: rotational stiffness k_rot, which the 17-DOF model has not")
        k = [one([c.k[i] for c in conns], f"{what} stiffnesses k[{i}]") for i in range(3)]
        cc = [one([c.c[i] for c in conns], f"{what} dampings c[{i}]") for i in range(3)]
        b = one([abs(c.a.y) for c in conns], f"{what} lateral positions |y|")
        z = one([c.a.z for c in conns], f"{what} heights z")
        for side in (1, -1):
            if sum(1 for c in conns if c.a.y * side > 0) != n_expected // 2:
                fail(f"{what}: one element each side (y = +/- b) per {'wheelset' if n_expected == 8 else 'bogie'} "
                     "expected")
        return k, cc, b, z, sum(c.k_rot[0] for c in conns) / (n_expected // 2)

    (kxb, kyb, kzb), (cxb, cyb, czb), b_b, z_p, _ = stage(prim, "primary", 8)
    (kxc, kyc, kzc), (cxc, cyc, czc), b_c, z_s, k_phi = stage(sec, "secondary", 4)
    m_b = one([b1.mass, b2.mass], "bogie masses")
    J_xb = one([diag(b1, b1.name)[0], diag(b2, b2.name)[0]], "bogie roll inertias")
    J_zb = one([diag(b1, b1.name)[1], diag(b2, b2.name)[1]], "bogie yaw inertias")
    J_xc, J_zc = diag(cb, cb.name)
    z_b = one([b1.cog[2], b2.cog[2]], "bogie centre-of-mass heights")
    a_c = one([b1.cog[0] - cb.cog[0], cb.cog[0] - b2.cog[0]], "bogie pivot distances from the carbody centre")
    ws_by_bogie = {n: sorted({e for c in prim if n in (c.a.body, c.b.body) for e in (c.a.body, c.b.body)
                              if e in wsets}) for n in bogies}
    a_b = one([abs(wsets[w].x - bodies[n].cog[0]) for n, ws in ws_by_bogie.items() for w in ws],
              "wheelset distances from their bogie centres")
    m_o = one([w.mass for w in wsets.values()], "wheelset masses")
    J_zo = one([w.yaw_inertia for w in wsets.values()], "wheelset yaw inertias")
    J_yo = one([w.spin_inertia for w in wsets.values()], "wheelset spin inertias")
    if any(abs(b.cog[1]) > 1e-12 for b in (cb, b1, b2)):
        fail("bodies: a centre of mass off the centre line (cog y != 0), which the 17-DOF model has not")
    h_c, h_b1, h_b2 = cb.cog[2] - z_s, z_b - z_p, z_s - z_b
    for key, val in (("carbody centre of mass above the secondary springs", h_c),
                     ("bogie centre of mass above the primary springs", h_b1),
                     ("bogie centre of mass below the secondary springs", h_b2)):
        if val < 0:
            fail(f"{key}: {val:g} m < 0 (heights of the bodies' cog and of the connection points)")

    Q = wheel_load if wheel_load is not None else (cb.mass + 2 * m_b + 4 * m_o) * gravity / 8
    if isinstance(contact, EquivalentContact):
        ct = _contact_from_equivalent(contact, Q)
        csrc = f"derived: equivalent contact ({contact.source}), seed 003 eqs. 7-10 inverted"
    elif isinstance(contact, dict):
        ct = dict(contact)
        csrc = None
    else:
        raise TypeError(f"contact must be an EquivalentContact or a bogie_vehicle_lateral [contact] table, got "
                        f"{contact!r}")
    name = vp.name or src

    def d(value, how):
        return {"value": float(value), "source": f"derived: {name} {how}"}

    raw = {
        "schema": "bogie_vehicle_lateral",
        "description": f"The 17-DOF lateral model's parameters derived from the vehicle file {src} "
                       "(raildyn.models.bogie_lateral.lateral_params_from_vehicle)",
        "carbody": {"mass": d(cb.mass, f"bodies.{cb.name}.mass"),
                    "roll_inertia": d(J_xc, f"bodies.{cb.name}.inertia (xx)"),
                    "yaw_inertia": d(J_zc, f"bodies.{cb.name}.inertia (zz)"),
                    "cog_above_secondary": d(h_c, f"bodies.{cb.name}.cog z minus the secondary connections' z"),
                    "floor_depth": {"value": float(floor_depth), "source": "user: floor_depth argument"},
                    "pivot_half_distance": d(a_c, "bogie cog x from the carbody cog x")},
        "bogie": {"mass": d(m_b, "bogie bodies' mass"), "roll_inertia": d(J_xb, "bogie bodies' inertia (xx)"),
                  "yaw_inertia": d(J_zb, "bogie bodies' inertia (zz)"),
                  "cog_above_primary": d(h_b1, "bogie cog z minus the primary connections' z"),
                  "cog_below_secondary": d(h_b2, "secondary connections' z minus the bogie cog z"),
                  "half_wheelbase": d(a_b, "wheelset x from their bogie's cog x")},
        "wheelset": {"mass": d(m_o, "wheelsets' mass"), "yaw_inertia": d(J_zo, "wheelsets' yaw_inertia"),
                     "spin_inertia": d(J_yo, "wheelsets' spin_inertia")},
        "secondary": {"kx": d(kxc, "secondary connections' k[0]"), "ky": d(kyc, "secondary connections' k[1]"),
                      "kz": d(kzc, "secondary connections' k[2]"), "cx": d(cxc, "secondary connections' c[0]"),
                      "cy": d(2 * cyc, "secondary connections' c[1], both sides of a bogie"),
                      "cz": d(czc, "secondary connections' c[2]"),
                      "half_base": d(b_c, "secondary connections' |y|"),
                      "anti_roll": d(k_phi, "secondary connections' k_rot[0], both sides of a bogie")},
        "primary": {"kx": d(kxb, "primary connections' k[0]"), "ky": d(kyb, "primary connections' k[1]"),
                    "kz": d(kzb, "primary connections' k[2]"), "cx": d(cxb, "primary connections' c[0]"),
                    "cy": d(cyb, "primary connections' c[1]"), "cz": d(czb, "primary connections' c[2]"),
                    "half_base": d(b_b, "primary connections' |y|")},
        "contact": ({k: {"value": float(val), "source": csrc} for k, val in ct.items()} if csrc else ct),
    }
    if csrc and wheel_load is None:
        raw["contact"]["wheel_load"]["source"] = f"derived: {name} weight over 8 wheels, g = {gravity:g} m/s^2"
    return _params._build(raw, f"{src} (17-DOF lateral parameters)", name=f"{name}-lateral")
