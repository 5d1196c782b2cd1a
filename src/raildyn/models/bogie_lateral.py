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
seed's ``lambda``, ``alignment_creep="relative"`` uses ``phi`` so that the lateral creepage depends on the
wheelset's motion relative to the rails only, ``phi (y_o' - zeta')/V - alpha_o``. The homogeneous equations,
hence the modes and the critical speed, are the same for both.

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
            m_c=cb.mass, J_xc=cb.roll_inertia, J_zc=cb.yaw_inertia, h_c=cb.cog_height, h_p=cb.floor_depth,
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
