"""Wagon body with an asymmetrically placed freight on four spring sets (seed 000).

The sprung mass (empty body plus freight, both rigid) moves in three degrees of freedom about its combined
centre of mass: bounce (the seed's xi, DOF ``z`` [m], vertical), galloping (theta, DOF ``phi_y`` [rad], rotation
about the principal axis of inertia nearest to y) and side roll (psi, DOF ``phi_x`` [rad], about the principal
axis nearest to x; ARCHITECTURE.md's vocabulary, so ``psi`` stays the yaw of every model). It rests on four
spring sets of stiffness S [N/m] with friction dampers taken as an equivalent viscous resistance k [N s/m]
(seed 000, sec. 2). Spring sets, in the paper's order:

    1 front right (x = +l, y = -B/2)     2 front left (x = +l, y = +B/2)
    3 rear right  (x = -l, y = -B/2)     4 rear left  (x = -l, y = +B/2)

with 2 l the bogie-centre distance and B the lateral spring-set spacing; x is forward (towards the front bogie),
y to the left, z up, and the origin is the centre of mass of the empty body (its axes of symmetry).

Equations (seed 000)
--------------------
- Principal moments I_1, I_2, I_3 and axes e_1, e_2, e_3 of the combined inertia tensor (eqs. 1-5), computed by
  :func:`raildyn.inertia.principal_axes`; alpha_1, beta_2, gamma_3 are the angles of e_1, e_2, e_3 with x, y, z
  (Table 1).
- Displacement of the upper supporting surface of spring set i at (x_i, y_i), with (r_x, r_y) = (x_i - x_c,
  y_i - y_c) measured from the combined centre of mass (eq. 6 with the small rotation ``theta e_2 + psi e_1``)::

      z_i = xi + (r_y cos(alpha_2) - r_x cos(beta_2)) theta + (r_y cos(alpha_1) - r_x cos(beta_1)) psi

  The seed prints these with cos(alpha) multiplying the longitudinal and cos(beta) the lateral lever in both
  rotations and with the freight offset x0 in place of the centre-of-mass offset; the form above is the
  rigid-body kinematics those equations stand for (``cos beta_1`` and ``cos alpha_2`` are the small terms the
  seed neglects; they are kept here).
- Spring and damper forces on the body (eqs. 7-11): ``P_i = S (H_0i - z_i) + S f_i`` and
  ``F_i = k (H_0i' - z_i')`` with H_0i the displacement of the lower supporting surface (the spring base) and f_i
  the static deflection.
- Kinetic energy in the principal axes is ``(m xi'^2 + I_2 theta'^2 + I_1 psi'^2) / 2`` (diagonal mass matrix,
  the reason the seed takes these coordinates); the potential energy ``sum S z_i^2 / 2`` couples them when the
  load is asymmetric.

Which principal axes (``linear_system(axes=...)``):

- ``"principal"`` (default): e_1, e_2 are the principal axes of the inertia about *horizontal* axes through the
  centre of mass (the x-y block of the tensor; tilt ``tan 2 phi = 2 D_xy / (I_x - I_y)``). The body's yaw is
  held by the bogies, so it can only rotate about horizontal axes; this is the frame model below in diagonal
  coordinates (same frequencies and responses, exactly).
- ``"principal3d"``: the seed's literal choice, e_1 and e_2 of the full tensor (eqs. 1-5), which tilt out of the
  horizontal plane when the freight sits low or high (D_xz, D_yz). For a long body I_2 and I_3 are nearly equal
  (they differ by ``m (c^2 - b^2) / 12`` for a box), so e_2 can tilt by tens of degrees towards z for a light
  offset load and the rotation about it then includes a yaw the bogies do not allow; the galloping lever arms
  shrink by ``cos beta_2``. Coincides with ``"principal"`` when the freight has no vertical offset (plane case).
- ``"frame"``: rotations ``phi_x``, ``phi_y`` about the frame axes (the :class:`~raildyn.models.VerticalAssembly`
  form: DOFs ``w``, ``phi_x``, ``phi_y``, the deviation moment D_xy in the mass matrix).

Static loads: the lever rule of eq. (7) splits a weight Q at (x0, b0) between the bogies and then between the
sides of each bogie, ``Q (0.5 +- x0 / L) (1 +- b0 / h) / n`` (L = 2 l the base, h = B/2, n = 2 sets per bogie).
A rigid body on four equal springs gives the same loads when only one offset is non-zero; with both it cannot
carry the product term ``Q x0 b0 / (n L h)`` (its four deflections must stay in one plane, z_1 + z_4 = z_2 + z_3),
which the lever rule implies for a torsionally flexible body. :meth:`FreightWagonVertical.static_loads` gives the
rigid-body loads, :func:`lever_rule_loads` those of eq. (7).

References
----------
Seed 000: "The question of drawing a design scheme of a wagon with a non-symmetrically located freight",
eqs. 1-11, Table 1, Figs. 2-8 (../shared/seeds/000_*.txt); public data of the 12-132 gondola and the 18-100
bogie in ../shared/reference/wagon-gondola-000.md.
"""

from __future__ import annotations

import itertools

import numpy as np

from raildyn.inertia import RigidBody, axis_angles, combine, principal_axes
from raildyn.models.vertical import VerticalAssembly
from raildyn.system import LinearSystem, Output
from raildyn.units import G0

__all__ = [
    "FreightWagonVertical",
    "spring_set_positions",
    "lever_rule_loads",
    "lever_rule_deflections",
    "principal_angles",
    "freight_block",
    "principal_angle_table",
    "dms",
    "vertical_parameters",
]

#: Spring-set names in the seed's order (1 front right, 2 front left, 3 rear right, 4 rear left).
SETS = ("1", "2", "3", "4")
#: Names of the seed's generalised coordinates in the principal axes.
DOFS = ("z", "phi_y", "phi_x")  # the seed's xi, theta, psi
DOF_UNITS = ("m", "rad", "rad")
#: Which response each amplitude-frequency excitation is for.
AFC_DOF = {"bounce": "z", "galloping": "phi_y", "roll": "phi_x"}


def spring_set_positions(bogie_centre_distance: float, spring_set_spacing: float) -> np.ndarray:
    """Positions (x, y) [m] of spring sets 1-4 (front right, front left, rear right, rear left).

    Parameters
    ----------
    bogie_centre_distance : float
        2 l, distance between the bogie centres [m].
    spring_set_spacing : float
        B, lateral distance between the spring sets of a bogie [m].

    Returns
    -------
    ndarray (4, 2)
        ``(+l, -B/2), (+l, +B/2), (-l, -B/2), (-l, +B/2)`` [m].
    """
    l, h = 0.5 * bogie_centre_distance, 0.5 * spring_set_spacing
    return np.array([[l, -h], [l, h], [-l, -h], [-l, h]], dtype=float)


def lever_rule_loads(weight: float, x0: float, b0: float, base: float, half_spacing: float,
                     n_sets: int = 2) -> np.ndarray:
    """Static loads of spring sets 1-4 from a weight placed off-centre, by the lever rule (seed 000, eq. 7).

    ``P = Q (0.5 +- x0 / L) (1 +- b0 / h) / n``, "+" on the side of the overloaded bogie (front for x0 > 0) and
    of the overloaded side (left for b0 > 0).

    Parameters
    ----------
    weight : float
        Q, the weight [N] (e.g. the freight's, ``m g``).
    x0 : float
        Longitudinal offset of its centre of mass from the wagon's transverse axis of symmetry [m], > 0 forward.
    b0 : float
        Lateral offset from the longitudinal axis of symmetry [m], > 0 to the left.
    base : float
        L, the wagon's base (bogie-centre distance 2 l) [m]; the seed's ``l_m``.
    half_spacing : float
        h, half the lateral distance between the spring sets [m].
    n_sets : int
        Number of spring sets per bogie (2).

    Returns
    -------
    ndarray (4,)
        Loads [N] of sets 1 (front right), 2 (front left), 3 (rear right), 4 (rear left).
    """
    fx = 0.5 + np.array([1.0, 1.0, -1.0, -1.0]) * x0 / base
    fy = 1.0 + np.array([-1.0, 1.0, -1.0, 1.0]) * b0 / half_spacing
    return weight * fx * fy / n_sets


def lever_rule_deflections(stiffness: float, freight_weight: float, x0: float, b0: float, base: float,
                           half_spacing: float, tare_deflection: float, n_sets: int = 2) -> np.ndarray:
    """Static deflections of spring sets 1-4 with an offset freight (seed 000, eq. 7).

    ``f_cm = Q_cp (0.5 +- x0 / l_m) (1 +- b0 / h) / (S n) + f_k``

    Parameters
    ----------
    stiffness : float
        S, stiffness of one spring set [N/m].
    freight_weight : float
        Q_cp, weight of the freight [N].
    x0, b0 : float
        Longitudinal and lateral offsets of the freight's centre of mass [m] (see :func:`lever_rule_loads`).
    base : float
        l_m, the wagon's base (bogie-centre distance) [m].
    half_spacing : float
        h, half the lateral spring-set spacing [m] (the seed's "half the distance between the wheel circles").
    tare_deflection : float
        f_k, static deflection from the tare (empty body) weight [m].
    n_sets : int
        n, spring sets per bogie.

    Returns
    -------
    ndarray (4,)
        Deflections [m] of sets 1-4.
    """
    return lever_rule_loads(freight_weight, x0, b0, base, half_spacing, n_sets) / stiffness + tare_deflection


def principal_angles(inertia) -> dict:
    """The angles of Table 1 (seed 000): alpha_1, beta_2, gamma_3 [rad] between the principal axes e_1, e_2,
    e_3 (each matched to the nearest of x, y, z) and x, y, z, from the inertia tensor [kg m^2] (eqs. 1-5)."""
    _, axes = principal_axes(inertia)
    A = axis_angles(axes)
    return {"alpha1": float(A[0, 0]), "beta2": float(A[1, 1]), "gamma3": float(A[2, 2])}


def freight_block(mass: float, x0: float, b0: float, z0: float, size) -> RigidBody:
    """The freight as a uniform block of ``size`` = (length, width, height) [m] and ``mass`` [kg] with its
    centre of mass at (x0, b0, z0) [m] (seed 000, Fig. 1: the freight's axes parallel to the body's)."""
    return RigidBody.box(mass, size, (x0, b0, z0), name="freight")


def dms(angle: float) -> str:
    """An angle [rad] as degrees and minutes, the way Table 1 prints it (``0°13'``)."""
    total = round(abs(np.degrees(angle)) * 60.0)
    sign = "-" if angle < 0 and total else ""
    return f"{sign}{total // 60}°{total % 60:02d}'"


def principal_angle_table(body: RigidBody, body_size, masses, x0s, b0s, *, density: float = 7850.0):
    """The documented version of seed 000's Table 1: the angles alpha_1, beta_2, gamma_3 for each freight mass
    and offset.

    For each row the freight is a uniform block of ``density`` standing on the floor of the body: the largest
    block that fits with its centre of mass at (x0, b0), ``length = a - 2|x0|``, ``width = b - 2|b0|``,
    ``height = m / (density length width)``, ``z0 = -c/2 + height/2``, with (a, b, c) = ``body_size`` the body
    box (its centre of mass at mid-height). The printed Table 1 cannot be recomputed: the body's inertia and the
    freight's shape and height are not given, and its angles grow faster than an offset allows (see
    ../shared/reference/wagon-gondola-000.md).

    Parameters
    ----------
    body : RigidBody
        The empty body, centre of mass at the origin [kg, m, kg m^2].
    body_size : (a, b, c)
        Length, width, height of the body box [m] (the floor footprint and the floor level).
    masses : array_like
        Freight masses [kg].
    x0s, b0s : array_like
        Longitudinal and lateral offsets of the freight's centre of mass [m].
    density : float
        Density of the freight [kg/m^3] (default steel, 7 850 kg/m^3, so that 70 t fits the smallest footprint).

    Returns
    -------
    xarray.Dataset
        ``angle`` [deg] over (mass [t], x0 [m], b0 [m], which = alpha1/beta2/gamma3), the principal ``moment``
        [kg m^2] over (mass, x0, b0, axis), and the freight block ``height`` and ``z0`` [m].
    """
    import xarray as xr

    a, b, c = (float(s) for s in body_size)
    masses, x0s, b0s = (np.atleast_1d(np.asarray(v, float)) for v in (masses, x0s, b0s))
    ang = np.zeros((len(masses), len(x0s), len(b0s), 3))
    mom = np.zeros_like(ang)
    hgt = np.zeros(ang.shape[:3])
    z0s = np.zeros(ang.shape[:3])
    for (i, m), (j, x0), (k, b0) in itertools.product(enumerate(masses), enumerate(x0s), enumerate(b0s)):
        length, width = a - 2 * abs(x0), b - 2 * abs(b0)
        if length <= 0 or width <= 0:
            raise ValueError(f"freight offset x0 = {x0:g} m, b0 = {b0:g} m leaves no floor for the block "
                             f"(body floor {a:g} m x {b:g} m)")
        h = m / (density * length * width)
        z0 = -0.5 * c + 0.5 * h
        J = combine([body, freight_block(m, x0, b0, z0, (length, width, h))]).inertia
        moments, _ = principal_axes(J)
        pa = principal_angles(J)
        ang[i, j, k] = np.degrees([pa["alpha1"], pa["beta2"], pa["gamma3"]])
        mom[i, j, k] = moments
        hgt[i, j, k], z0s[i, j, k] = h, z0
    dims = ("mass", "x0", "b0")
    return xr.Dataset(
        {
            "angle": ((*dims, "which"), ang, {"units": "deg", "long_name": "angle between principal and frame axis"}),
            "moment": ((*dims, "axis"), mom, {"units": "kg m^2", "long_name": "principal moment of inertia"}),
            "height": (dims, hgt, {"units": "m", "long_name": "height of the freight block"}),
            "z0": (dims, z0s, {"units": "m", "long_name": "vertical offset of the freight's centre of mass"}),
        },
        coords={
            "mass": ("mass", masses / 1000.0, {"units": "t", "long_name": "freight mass"}),
            "x0": ("x0", x0s, {"units": "m"}),
            "b0": ("b0", b0s, {"units": "m"}),
            "which": ["alpha1", "beta2", "gamma3"],
            "axis": ["1", "2", "3"],
        },
        attrs={"density_kg_per_m3": density, "source": "seed 000, eqs. 1-5 and Table 1 (documented version)"},
    )


class FreightWagonVertical:
    """Wagon body with (asymmetric) freight on four spring sets with friction dampers (seed 000).

    Parameters
    ----------
    body : RigidBody
        The empty body [kg, m, kg m^2]; frame origin at the centre of the spring sets.
    freight : RigidBody or None
        The freight (None for an empty wagon).
    stiffness : float
        S, vertical stiffness of one spring set [N/m].
    damping : float
        k, equivalent viscous resistance of the friction damper of one set [N s/m].
    bogie_centre_distance : float
        2 l, the wagon's base [m].
    spring_set_spacing : float
        B, lateral distance between the spring sets of a bogie [m].
    bogie_wheelbase : float
        Distance between the axles of a bogie [m] (for ``inputs="wheels"``).
    name : str
        Prefix of the DOF names (``"carbody"``: ``carbody.z``, ``carbody.phi_y``, ``carbody.phi_x``).
    source : str
        Where the values came from (used in error messages).

    Raises
    ------
    ValueError
        If a value is out of range, or the combined centre of mass lies outside the spring sets so that a set
        would carry no static load (the linear model assumes every spring set stays compressed).
    """

    def __init__(self, body: RigidBody, freight: RigidBody | None = None, *, stiffness: float, damping: float,
                 bogie_centre_distance: float, spring_set_spacing: float, bogie_wheelbase: float = 1.85,
                 name: str = "carbody", source: str = "FreightWagonVertical", _check_loads: bool = True):
        for key, val, ok, allowed in (
            ("suspension.stiffness", stiffness, stiffness > 0, "> 0 N/m"),
            ("suspension.damping", damping, damping >= 0, ">= 0 N*s/m"),
            ("geometry.bogie_centre_distance", bogie_centre_distance, bogie_centre_distance > 0, "> 0 m"),
            ("geometry.spring_set_spacing", spring_set_spacing, spring_set_spacing > 0, "> 0 m"),
            ("geometry.bogie_wheelbase", bogie_wheelbase, 0 < bogie_wheelbase < bogie_centre_distance,
             "> 0 m and < the bogie-centre distance"),
        ):
            if not ok:
                raise ValueError(f"{source}: {key} = {val!r} is not allowed ({allowed})")
        self.body = body
        self.freight = freight
        self.stiffness = float(stiffness)
        self.damping = float(damping)
        self.bogie_centre_distance = float(bogie_centre_distance)
        self.spring_set_spacing = float(spring_set_spacing)
        self.bogie_wheelbase = float(bogie_wheelbase)
        self.name = name
        self.source = source
        self.combined = combine([body, freight], name="sprung mass") if freight is not None else body
        loads = self.static_loads() if _check_loads else np.ones(4)
        if np.any(loads <= 0):
            xc, yc = self.combined.cog[:2]
            bad = ", ".join(f"set {s}: {P / 1e3:.1f} kN" for s, P in zip(SETS, loads) if P <= 0)
            raise ValueError(
                f"{source}: the centre of mass of body and freight at x = {xc:.3f} m, y = {yc:.3f} m leaves "
                f"spring sets without static load ({bad}); reduce freight.x0 / freight.b0 (the combined centre "
                f"must lie well inside |x| < {self.l:g} m, |y| < {self.spring_set_spacing / 2:g} m)")

    # ------------------------------------------------------------------ construction from a parameter set
    @classmethod
    def from_params(cls, p="gondola000", name: str = "carbody") -> FreightWagonVertical:
        """Build from a ``freight_wagon_vertical`` parameter set (a :class:`~raildyn.params.ParameterSet`, a
        bundled name or a path)."""
        from raildyn import params

        p = params.load(p)
        if p.schema != "freight_wagon_vertical":
            raise ValueError(f"{p.source}: schema {p.schema!r} is not 'freight_wagon_vertical'")
        v = p.values
        body = RigidBody.box(v.body.mass, (v.body.length, v.body.width, v.body.height), name="body")
        f = v.freight
        freight = (freight_block(f.mass, f.x0, f.b0, f.z0, (f.length, f.width, f.height)) if f.mass > 0 else None)
        g = v.geometry
        return cls(body, freight, stiffness=v.suspension.stiffness, damping=v.suspension.damping,
                   bogie_centre_distance=g.bogie_centre_distance, spring_set_spacing=g.spring_set_spacing,
                   bogie_wheelbase=g.bogie_wheelbase, name=name, source=p.source)

    # ------------------------------------------------------------------ geometry and inertia
    @property
    def l(self) -> float:  # noqa: E743
        """Half the bogie-centre distance [m]."""
        return 0.5 * self.bogie_centre_distance

    @property
    def mass(self) -> float:
        """Sprung mass m [kg] (body plus freight)."""
        return self.combined.mass

    @property
    def spring_positions(self) -> np.ndarray:
        """(x, y) [m] of spring sets 1-4."""
        return spring_set_positions(self.bogie_centre_distance, self.spring_set_spacing)

    @property
    def principal(self) -> tuple[np.ndarray, np.ndarray]:
        """Principal moments [kg m^2] and axes (columns) of the combined inertia tensor (eqs. 1-5)."""
        return principal_axes(self.combined.inertia)

    @property
    def principal_horizontal(self) -> tuple[np.ndarray, np.ndarray]:
        """Principal moments [kg m^2] and axes of the inertia about horizontal axes (the x-y block of the tensor,
        D_xz and D_yz dropped): e_1, e_2 horizontal, e_3 = z."""
        J = np.array(self.combined.inertia)
        J[0, 2] = J[2, 0] = J[1, 2] = J[2, 1] = 0.0
        return principal_axes(J)

    @property
    def angles(self) -> dict:
        """alpha_1, beta_2, gamma_3 [rad] (Table 1)."""
        return principal_angles(self.combined.inertia)

    def with_suspension(self, stiffness: float | None = None, damping: float | None = None) -> FreightWagonVertical:
        """The same wagon with another spring-set stiffness [N/m] and/or damper resistance [N s/m]."""
        return FreightWagonVertical(self.body, self.freight,
                            stiffness=self.stiffness if stiffness is None else stiffness,
                            damping=self.damping if damping is None else damping,
                            bogie_centre_distance=self.bogie_centre_distance,
                            spring_set_spacing=self.spring_set_spacing, bogie_wheelbase=self.bogie_wheelbase,
                            name=self.name, source=self.source, _check_loads=False)  # loads do not depend on S, k

    # ------------------------------------------------------------------ statics
    def static_loads(self) -> np.ndarray:
        """Static loads [N] of spring sets 1-4 of the rigid body on four equal springs, ``S f_i`` with
        ``K q = -m g`` (compression positive)."""
        sysf = self._frame_system()
        return np.array([sysf.static_outputs([f"force.{s}"])[f"force.{s}"] for s in SETS])

    def static_deflections(self) -> np.ndarray:
        """Static deflections f_i [m] of spring sets 1-4 (rigid body)."""
        return self.static_loads() / self.stiffness

    def lever_rule_loads(self) -> np.ndarray:
        """Static loads [N] of sets 1-4 by the lever rule of eq. (7), each of body and freight split at its own
        centre of mass."""
        h = 0.5 * self.spring_set_spacing
        parts = [self.body] + ([self.freight] if self.freight is not None else [])
        return sum(lever_rule_loads(b.mass * G0, b.cog[0], b.cog[1], self.bogie_centre_distance, h) for b in parts)

    # ------------------------------------------------------------------ linear system
    def assembly(self) -> VerticalAssembly:
        """The body on its four spring sets as a :class:`VerticalAssembly` (frame axes, inputs ``base.1..4``)."""
        a = VerticalAssembly()
        a.add_body(self.name, self.combined)
        for s, (x, y) in zip(SETS, self.spring_positions):
            a.add_spring(s, self.stiffness, self.damping, upper=(self.name, (x, y)), input=f"base.{s}", x_input=x)
        return a

    def _frame_system(self) -> LinearSystem:
        return self.assembly().build(excitations={}, name="FreightWagonVertical (frame axes)")

    def linear_system(self, speed: float | None = None, *, axes: str = "principal",
                      inputs: str = "spring_sets") -> LinearSystem:
        """The linear equations of motion ``M q'' + C q' + K q = Ku u + Cu u' + f`` (seed 000, eqs. 6-11).

        Parameters
        ----------
        speed : float, optional
            Running speed V [m/s]: input i sees the track with the delay ``(x_lead - x_i) / V`` (the rear bogie
            ``2 l / V`` behind the front one).
        axes : {"principal", "principal3d", "frame"}
            ``"principal"`` (seed 000, yaw held): DOFs ``<name>.z`` [m] (xi), ``<name>.phi_y`` [rad] about e_2
            (theta), ``<name>.phi_x`` [rad] about e_1 (psi), e_1 and e_2 the principal axes nearest to x and y
            (tilted from them by the principal angle in the horizontal plane), diagonal mass
            matrix ``diag(m, I_2, I_1)``; ``"principal3d"``: the same with the principal axes of the full tensor
            (the seed's literal eqs. 1-6); ``"frame"``: ``<name>.z``, ``<name>.phi_x``, ``<name>.phi_y`` about
            the frame axes (mass matrix with D_xy). See the module docstring.
        inputs : {"spring_sets", "wheels"}
            ``"spring_sets"``: the displacements H_01R, H_01L, H_02R, H_02L of the spring bases, inputs
            ``base.1`` .. ``base.4``; ``"wheels"``: the eight wheel displacements ``wheel.<axle><R|L>`` (axle 1
            leading) with each base the mean of its bogie's two wheels on that side (seed 000, sec. 2).

        Returns
        -------
        LinearSystem
            With excitations ``track.vertical`` (one profile under every input [m]), ``track.crosslevel``
            (cross-level angle [rad]: left +B/2, right -B/2 per rad), and, for amplitude-frequency
            characteristics without delays (use ``speed=None``), ``afc.bounce`` (all bases +1),
            ``afc.galloping`` (front +1, rear -1) and ``afc.roll`` (left +1, right -1). Outputs per set i:
            ``z.i`` (upper supporting surface [m], eq. 6), ``P.i`` (spring force [N]), ``F.i`` (damper force [N]),
            ``force.i`` = P.i + F.i (support force) and ``deflection.i`` [m]; ``static_outputs`` adds ``S f_i``.
        """
        if axes not in ("principal", "principal3d", "frame"):
            raise ValueError(f"axes must be 'principal', 'principal3d' or 'frame', got {axes!r}")
        if inputs not in ("spring_sets", "wheels"):
            raise ValueError(f"inputs must be 'spring_sets' or 'wheels', got {inputs!r}")
        sysf = self._frame_system()
        n = sysf.n
        if axes != "frame":
            moments, E = self.principal_horizontal if axes == "principal" else self.principal
            # q_frame = (z, phi_x, phi_y) = T (xi, theta, psi): rotation theta e_2 + psi e_1
            T = np.array([[1.0, 0.0, 0.0], [0.0, E[0, 1], E[0, 0]], [0.0, E[1, 1], E[1, 0]]])
            M = np.diag([self.mass, moments[1], moments[0]])
            dofs = tuple(f"{self.name}.{d}" for d in DOFS)
            units = DOF_UNITS
        else:
            T = np.eye(n)
            M = sysf.M
            dofs = sysf.dofs
            units = sysf.dof_units
        K, C = T.T @ sysf.K @ T, T.T @ sysf.C @ T
        Ku, Cu, load = T.T @ sysf.Ku, T.T @ sysf.Cu, T.T @ sysf.load
        # base inputs -> chosen inputs: u_base = W u
        B2 = 0.5 * self.spring_set_spacing
        side = np.array([-1.0, 1.0, -1.0, 1.0])  # right -, left +
        end = np.array([1.0, 1.0, -1.0, -1.0])  # front +, rear -
        if inputs == "spring_sets":
            W = np.eye(4)
            names = tuple(f"base.{s}" for s in SETS)
            x_in = self.spring_positions[:, 0]
            side_in, end_in = side, end
        else:
            a2 = 0.5 * self.bogie_wheelbase
            names, x_in, rows, side_in, end_in = [], [], [], [], []
            for axle, x in zip((1, 2, 3, 4), (self.l + a2, self.l - a2, -self.l + a2, -self.l - a2)):
                for sd, sgn in (("R", -1.0), ("L", 1.0)):
                    names.append(f"wheel.{axle}{sd}")
                    x_in.append(x)
                    side_in.append(sgn)
                    end_in.append(1.0 if axle <= 2 else -1.0)
                    rows.append((0 if axle <= 2 else 2) + (1 if sd == "L" else 0))
            W = np.zeros((4, 8))
            for j, r in enumerate(rows):
                W[r, j] = 0.5
            names, x_in = tuple(names), np.array(x_in)
            side_in, end_in = np.array(side_in), np.array(end_in)
        Ku, Cu = Ku @ W, Cu @ W
        m_in = W.shape[1]
        outputs = {}
        zero_n, zero_m = np.zeros(n), np.zeros(m_in)
        for s in SETS:
            d = sysf.outputs[f"deflection.{s}"]  # compression = u_base - z
            Gq = -d.dq @ T  # z_i = Gq q
            Gu = d.du @ W  # u_base,i = Gu u
            outputs[f"z.{s}"] = Output(Gq, zero_n, zero_m, zero_m, "m",
                                       f"displacement of the upper supporting surface of spring set {s} (eq. 6)")
            outputs[f"deflection.{s}"] = Output(-Gq, zero_n, Gu, zero_m, "m", f"compression of spring set {s}")
            outputs[f"P.{s}"] = Output(-self.stiffness * Gq, zero_n, self.stiffness * Gu, zero_m, "N",
                                       f"spring force of set {s} on the body, S (H_0 - z) (eqs. 7-8)")
            outputs[f"F.{s}"] = Output(zero_n, -self.damping * Gq, zero_m, self.damping * Gu, "N",
                                       f"damper force of set {s} on the body, k (H_0' - z') (eqs. 9-11)")
            outputs[f"force.{s}"] = Output(-self.stiffness * Gq, -self.damping * Gq, self.stiffness * Gu,
                                           self.damping * Gu, "N", f"support force of spring set {s}, P + F")
        excitations = {
            "track.vertical": np.ones(m_in),
            "track.crosslevel": B2 * side_in,
            "afc.bounce": np.ones(m_in),
            "afc.galloping": end_in.copy(),
            "afc.roll": side_in.copy(),
        }
        return LinearSystem(M, C, K, dofs, Ku, Cu, names, np.asarray(x_in, float), excitations, outputs,
                            load=load, speed=speed, name=f"FreightWagonVertical ({axes} axes)", dof_units=units)

    # ------------------------------------------------------------------ modes and amplitude-frequency response
    def natural_frequencies(self, axes: str = "principal") -> dict:
        """Undamped natural frequency [Hz] and damping ratio [-] of the bounce, galloping and roll modes:
        ``{"bounce": (f, zeta), ...}``, each mode named by its dominant motion at the spring sets (xi, l theta,
        B/2 psi compared)."""
        from raildyn.analysis import modes

        sys = self.linear_system(axes=axes)
        res = modes(sys)
        scale = np.array([1.0, self.l, 0.5 * self.spring_set_spacing])
        if axes == "frame":  # (z, phi_x, phi_y) -> (bounce, galloping, roll) order
            shapes = np.abs(res.shapes[[0, 2, 1], :]) * scale[:, None]
        else:
            shapes = np.abs(res.shapes) * scale[:, None]
        shapes = shapes / shapes.max(axis=0, keepdims=True)
        perms = itertools.permutations(range(shapes.shape[1]), 3)
        best = max(perms, key=lambda p: sum(shapes[i, p[i]] for i in range(3)))
        kinds = ("bounce", "galloping", "roll")
        return {kinds[i]: (float(res.frequencies[best[i]]), float(res.damping_ratios[best[i]])) for i in range(3)}

    def afc(self, freqs, axes: str = "principal"):
        """Amplitude-frequency characteristics (seed 000, Figs. 2-7): the complex response of xi, theta, psi to
        the unit excitations ``afc.bounce`` [m/m], ``afc.galloping`` [rad/m] and ``afc.roll`` [rad/m] at
        ``freqs`` [Hz], without the wheelbase delay (the seed leaves the coefficient of non-simultaneity out)."""
        from raildyn.analysis import frequency_response

        sys = self.linear_system(axes=axes)
        return frequency_response(sys, freqs, inputs=["afc.bounce", "afc.galloping", "afc.roll"],
                                  outputs=list(sys.dofs))

    def afc_peak(self, kind: str = "bounce", *, axes: str = "principal", fmax: float | None = None):
        """(frequency [Hz], peak |H|) of the amplitude-frequency characteristic of ``kind`` (bounce [m/m],
        galloping [rad/m], roll [rad/m]): ``|H| = |[(K - w^2 M + i w C)^-1 (Ku + i w Cu) u]_dof|`` with ``u`` the
        excitation's weights, on a grid up to ``fmax`` [Hz] (default three times the highest undamped natural
        frequency), refined by a bounded scalar search."""
        from scipy.optimize import minimize_scalar

        if kind not in AFC_DOF:
            raise ValueError(f"kind must be one of {', '.join(AFC_DOF)}, got {kind!r}")
        if axes == "frame":
            raise ValueError("afc_peak needs principal coordinates (axes='principal' or 'principal3d')")
        sys = self.linear_system(axes=axes)
        out, inp = f"{self.name}.{AFC_DOF[kind]}", f"afc.{kind}"
        iq, u = sys.dof_index(out), sys.excitations[inp]
        K, C, M, bK, bC = sys.K, sys.C, sys.M, sys.Ku @ u, sys.Cu @ u
        if fmax is None:  # three times the highest undamped natural frequency
            fmax = 3.0 * np.sqrt(np.max(np.linalg.eigvals(np.linalg.solve(M, K)).real)) / (2 * np.pi)
        f = np.linspace(0.0, fmax, 401)[1:]
        w = 2 * np.pi * f
        Z = K[None] - w[:, None, None] ** 2 * M[None] + 1j * w[:, None, None] * C[None]
        rhs = bK[None, :] + 1j * w[:, None] * bC[None, :]
        mag = np.abs(np.linalg.solve(Z, rhs[..., None])[:, iq, 0])
        i = int(np.argmax(mag))
        if i == len(f) - 1:
            return float(f[i]), float(mag[i])
        lo, hi = f[max(i - 1, 0)], f[i + 1]

        def neg(x):
            wx = 2 * np.pi * x
            return -abs(np.linalg.solve(K - wx * wx * M + 1j * wx * C, bK + 1j * wx * bC)[iq])

        r = minimize_scalar(neg, bounds=(lo, hi), method="bounded", options={"xatol": 1e-7 * hi})
        return (float(r.x), float(-r.fun)) if -r.fun >= mag[i] else (float(f[i]), float(mag[i]))


# ---------------------------------------------------------------------- the linear set from the vehicle file
def _vertical_spring_sets(v, source: str):
    """The vertical spring sets of a vehicle description: connections grouped by their pair of bodies, for
    each pair that holds a friction wedge (the spring set of a three-piece bogie: bolster on side frame).
    Returns a list of ``(bodies, stiffness [N/m], (x, y) [m])``: the sum of the vertical stiffnesses of the
    pair's connections (wedge ``k`` along z, a spring-damper's ``k[2]``) and the mean point of its wedges."""
    groups: dict = {}
    for c in v.connections:
        groups.setdefault(frozenset((c.a.body, c.b.body)), []).append(c)
    sets = []
    for pair, conns in groups.items():
        wedges = [c for c in conns if c.type == "friction_wedge"]
        if not wedges:
            continue
        bad = [c.name for c in wedges if c.axis != "z"]
        if bad:
            raise ValueError(f"{source}: connections {bad}: friction wedges along {wedges[0].axis!r}; the linear "
                             "model of seed 000 has vertical spring sets only (axis = 'z')")
        k = sum(c.k for c in wedges) + sum(c.k[2] for c in conns if c.type == "spring_damper")
        xy = np.mean([[0.5 * (c.a.x + c.b.x), 0.5 * (c.a.y + c.b.y)] for c in wedges], axis=0)
        sets.append((tuple(sorted(pair)), float(k), xy))
    return sets


def vertical_parameters(vehicle="gondola000_wagon", *, body: dict, damping, carbody: str = "carbody",
                        freight_z0=None):
    """The ``freight_wagon_vertical`` set (the linear model of seed 000, :class:`FreightWagonVertical`) of a
    bogie wagon described by a vehicle file (``schema = "vehicle"``), e.g. the bundled ``gondola000_wagon``.

    The vehicle file carries body and freight as one rigid ``carbody`` (mass m, centre of mass c, inertia tensor
    J about c, vehicle axes) on bogies whose spring sets are friction wedges. What the linear model needs beyond
    it, and is given here:

    - ``body``: the empty body as a uniform box, the ``[body]`` block of a ``freight_wagon_vertical`` file
      (``mass``, ``length``, ``width``, ``height``, values with units and sources, e.g.
      ``params.load("gondola000").raw["body"]``); its centre is taken at the centre of the spring-set pattern in
      plan (x, y) (the body's axes of symmetry, as the linear model's frame);
    - ``damping``: the equivalent viscous resistance of the friction damper of one spring set [N s/m] (a value
      with a unit, or ``{value, source}``): the vehicle's wedges are dry friction, whose equivalent viscous
      resistance depends on amplitude and frequency (``c_eq = 4 mu F / (pi A omega)`` per set), so it is the
      linear model's own value (seed 000: 1.7 t s/m).

    Derived (each value's source says how):

    - freight mass ``m_f = m - m_b``; with ``r_b`` the body centre relative to c, the freight's
      ``r_f = -(m_b / m_f) r_b``, so its offset from the body centre is ``(x0, b0, z0) = -(m / m_f) r_b``.
      ``r_b`` in plan is ``-c`` (x, y); its height follows from the products of inertia: body box and freight
      block have no products about their own centres, so ``J_xz = -(m_b m / m_f) r_bx r_bz`` (and ``J_yz`` with
      ``r_by``; the larger of the two levers is used). ``freight_z0`` [m] gives z0 instead when the centre of
      mass lies on the body's axes (then the products vanish);
    - freight block ``length, width, height``: its own tensor ``J_f = J - J_box - m_b S(r_b) - m_f S(r_f)``
      (``S(d) = |d|^2 I - d d^T``, parallel-axis theorem) is diagonal for a block, ``length^2 = 6 (J_f,yy +
      J_f,zz - J_f,xx) / m_f`` and so on;
    - ``suspension.stiffness``: the vertical stiffness of one spring set, the sum over the connections between
      the set's two bodies (wedge halves and spring nest), equal for the four sets;
    - ``geometry``: ``bogie_centre_distance`` and ``spring_set_spacing`` from the spring sets' positions (at
      ``(+-l, +-B/2)`` about the body centre), ``bogie_wheelbase`` from the wheelsets' ``x`` of each bogie.

    The linear model leaves out what the vehicle file has besides: bolsters and side frames (their masses are
    not on the springs), the centre bowls (rigid), wheelset contact.

    Returns
    -------
    ParameterSet
        Schema ``freight_wagon_vertical``, validated like a file; ``FreightWagonVertical.from_params`` builds
        the model. ``tests/test_gondola000_derived.py``: derived from ``gondola000_wagon`` it equals the bundled
        ``gondola000`` set (relative 2e-4).

    Raises
    ------
    ValueError
        Naming the vehicle file and what does not fit the linear model: no such carbody, not four spring sets of
        equal stiffness at ``(+-l, +-B/2)``, a freight mass <= 0, a carbody tensor that is not that of a box body
        plus an axis-parallel block, or a centre of mass on the body's axes without ``freight_z0``.
    """
    import tomli_w

    from raildyn import params

    if not isinstance(body, dict):
        raise TypeError(f"vertical_parameters: body must be the [body] table of a freight_wagon_vertical file (mass, "
                        f"length, width, height with units and sources, e.g. params.load('gondola000').raw['body']), "
                        f"got {type(body).__name__}")
    p = params.load(vehicle)
    src, v = p.source, p.values
    if p.schema != "vehicle":
        raise ValueError(f"{src}: schema {p.schema!r} is not 'vehicle' (a vehicle description)")
    names = [b.name for b in v.bodies]
    if carbody not in names:
        raise ValueError(f"{src}: no body {carbody!r} (the sprung body and its freight); bodies: {', '.join(names)}")
    cb = v.bodies[names.index(carbody)]
    m, c, J = float(cb.mass), np.asarray(cb.cog, float), np.asarray(cb.inertia.matrix(), float)

    # spring sets and geometry
    sets = _vertical_spring_sets(v, src)
    if len(sets) != 4:
        raise ValueError(f"{src}: {len(sets)} spring sets with friction wedges (pairs of bodies: "
                         f"{[s[0] for s in sets]}); the linear model of seed 000 has four")
    ks = np.array([s[1] for s in sets])
    if not np.allclose(ks, ks[0], rtol=1e-9):
        raise ValueError(f"{src}: spring-set stiffnesses {[f'{k:.6g} N/m' for k in ks]} differ; the linear model "
                         "has four equal spring sets")
    xy = np.array([s[2] for s in sets])
    centre = xy.mean(axis=0)
    half = np.abs(xy - centre)
    if not (np.allclose(half[:, 0], half[0, 0], rtol=1e-9) and np.allclose(half[:, 1], half[0, 1], rtol=1e-9)
            and len({(np.sign(d[0]), np.sign(d[1])) for d in xy - centre}) == 4):
        raise ValueError(f"{src}: spring sets at (x, y) = {xy.round(4).tolist()} m are not at (+-l, +-B/2) about a "
                         "centre, as the linear model places them")
    l, hB = float(half[0, 0]), float(half[0, 1])
    wx = np.array(sorted(w.x for w in v.wheelsets))
    front, rear = wx[wx > centre[0]], wx[wx < centre[0]]
    if len(front) != 2 or len(rear) != 2 or not np.isclose(np.ptp(front), np.ptp(rear), rtol=1e-9):
        raise ValueError(f"{src}: wheelsets at x = {wx.tolist()} m are not two equal two-axle bogies about "
                         f"x = {centre[0]:g} m")

    # body and freight: the given body and damping read (units, checks) by the schema, the rest placeholders
    bp = params.loads(tomli_w.dumps({"schema": "freight_wagon_vertical", "body": body,
                                     "freight": {"mass": 0.0, "x0": 0.0, "b0": 0.0, "z0": 0.0, "length": 1.0,
                                                 "width": 1.0, "height": 1.0},
                                     "suspension": {"stiffness": 1e6, "damping": damping},
                                     "geometry": {"bogie_centre_distance": 8.0, "spring_set_spacing": 2.0,
                                                  "bogie_wheelbase": 1.8}}), source="vertical_parameters(body=...)")
    mb, size = bp.values.body.mass, (bp.values.body.length, bp.values.body.width, bp.values.body.height)
    mf = m - mb
    if not mf > 0:
        raise ValueError(f"{src}: carbody mass {m:g} kg is not more than the empty body's {mb:g} kg: no freight")
    rb = np.array([centre[0] - c[0], centre[1] - c[1], 0.0])
    k = mb * m / mf
    ax = 0 if abs(rb[0]) >= abs(rb[1]) else 1
    if freight_z0 is not None:
        rb[2] = mf / m * float(freight_z0)
        how_z = "given (freight_z0)"
    elif abs(rb[ax]) > 1e-9:
        rb[2] = -J[ax, 2] / (k * rb[ax])
        how_z = f"from the product of inertia J_{'xy'[ax]}z = -(m_b m / m_f) r_b{'xy'[ax]} r_bz"
    else:
        raise ValueError(f"{src}: the carbody's centre of mass lies on the body's axes (x, y = {c[0]:g}, {c[1]:g} m): "
                         "the freight's height cannot be told from the inertia tensor; give freight_z0")
    rf = -(mb / mf) * rb
    d = rf - rb  # freight centre relative to the body centre
    Jf = (J - RigidBody.box(mb, size).inertia - mb * (rb @ rb * np.eye(3) - np.outer(rb, rb))
          - mf * (rf @ rf * np.eye(3) - np.outer(rf, rf)))
    off = np.abs(Jf - np.diag(np.diag(Jf))).max()
    tr = np.trace(Jf)
    sq = 6.0 / mf * np.array([Jf[1, 1] + Jf[2, 2] - Jf[0, 0], Jf[0, 0] + Jf[2, 2] - Jf[1, 1],
                              Jf[0, 0] + Jf[1, 1] - Jf[2, 2]])
    if off > 1e-3 * tr or np.any(sq <= 0):
        raise ValueError(f"{src}: the carbody's inertia tensor less the empty body's box is not that of an "
                         f"axis-parallel freight block (products {off:.4g} kg m^2 of trace {tr:.4g}; squared sizes "
                         f"{sq.round(4).tolist()} m^2): the linear model needs body box plus freight block")
    dims = np.sqrt(sq)

    how = f"derived: {src} (raildyn.models.wagon000.vertical_parameters)"
    q = lambda x, unit, why: {"value": f"{float(x)!r} {unit}", "source": f"{how}: {why}"}  # noqa: E731
    raw = {
        "schema": "freight_wagon_vertical",
        "description": f"The linear model of seed 000 derived from the vehicle file {src}: its carbody (body and "
                       "freight as one rigid body) split by the given empty body, its spring sets and bogies.",
        "references": [f"{src}: the vehicle file"],
        "body": body,
        "freight": {
            "mass": q(mf, "kg", f"{carbody}.mass minus body.mass"),
            "x0": q(d[0], "m", f"{carbody}.cog less the body centre, times m / m_f"),
            "b0": q(d[1], "m", f"{carbody}.cog less the body centre, times m / m_f"),
            "z0": q(d[2], "m", f"body centre {how_z}, times m / m_f"),
            "length": q(dims[0], "m", f"{carbody}.inertia less body box and parallel-axis terms, uniform block"),
            "width": q(dims[1], "m", f"{carbody}.inertia less body box and parallel-axis terms, uniform block"),
            "height": q(dims[2], "m", f"{carbody}.inertia less body box and parallel-axis terms, uniform block"),
        },
        "suspension": {
            "stiffness": q(ks[0], "N/m", "sum of the vertical stiffnesses between the two bodies of a spring set "
                                         f"({sets[0][0][0]} - {sets[0][0][1]}: wedge halves and spring nest)"),
            "damping": damping,
        },
        "geometry": {
            "bogie_centre_distance": q(2 * l, "m", "spring sets at x = +-l about the body centre"),
            "spring_set_spacing": q(2 * hB, "m", "spring sets at y = +-B/2"),
            "bogie_wheelbase": q(np.ptp(front), "m", "wheelsets' x in each bogie"),
        },
    }
    return params.loads(tomli_w.dumps(raw), source=f"derived from {src}", name=f"{p.name}_vertical")
