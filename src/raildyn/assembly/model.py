"""Compile a vehicle description (schema ``vehicle``) into the tables of the compiled right-hand side
(:mod:`raildyn.assembly.rhs`) and offer it through the model protocol of :func:`raildyn.simulate`.

>>> from raildyn.assembly import assemble
>>> bogie = assemble("bogie_wagon")                     # doctest: +SKIP  (a bundled vehicle file)
>>> bogie.state_names[:3]                               # doctest: +SKIP
['carbody.y', 'carbody.z', 'carbody.phi_x']

Before anything runs the description is checked as a whole, every problem at once, each naming the file and
the key: connections to bodies that do not exist, points outside their body's box, profiles that are neither
bundled nor files, a vehicle that is not held (no path of connections from some body and direction to the
wheelsets or the track). Negative stiffnesses are refused by the schema.

Static equilibrium: the vertical elements (spring-dampers' z stiffness, leaf springs' first stage, friction
wedges' springs) share the weight of the sprung bodies as a linear statically indeterminate structure on rigid
wheelsets (:meth:`AssembledVehicle.static_loads`); their preloads are set to these loads, so that the nominal
geometry of the file is the equilibrium, and the wheels start at the Hertz penetration of their static loads.
"""

from __future__ import annotations

import difflib
import math
from pathlib import Path

import numpy as np

from raildyn.assembly import rhs as R
from raildyn.units import G0

__all__ = ["AssembledVehicle", "assemble", "run_scenario"]

_AXIS = {"x": 0, "y": 1, "z": 2, "roll": 3, "pitch": 4, "yaw": 5}
_COORD_OF_AXIS = {0: None, 1: "y", 2: "z", 3: "phi_x", 4: "phi_y", 5: "psi"}


def assemble(description, **kwargs) -> AssembledVehicle:
    """An :class:`AssembledVehicle` from a ``vehicle`` parameter set, a bundled name or a file path."""
    return AssembledVehicle(description, **kwargs)


def _profile_problem(name, base: Path | None):
    from raildyn.contact.profiles import BUNDLED_PROFILES

    if str(name).lower() in {k.lower() for k in BUNDLED_PROFILES}:
        return None
    p = Path(name)
    if not p.is_absolute() and base is not None:
        p = base / p
    if p.is_file():
        return None
    close = difflib.get_close_matches(str(name), list(BUNDLED_PROFILES), n=1)
    hint = f"did you mean '{close[0]}'? " if close else ""
    return (f"profile {name!r} is neither a bundled profile nor a file; {hint}bundled: "
            f"{', '.join(BUNDLED_PROFILES)} (or give a path to a profile file)")


def resolve_profile(name, base: Path | None = None) -> str:
    """A bundled name as is, else the file path (relative to ``base``); raises ValueError listing the bundled
    profiles if it is neither."""
    problem = _profile_problem(name, base)
    if problem:
        raise ValueError(problem)
    from raildyn.contact.profiles import BUNDLED_PROFILES

    if str(name).lower() in {k.lower() for k in BUNDLED_PROFILES}:
        return str(name)
    p = Path(name)
    return str(p if p.is_absolute() or base is None else base / p)


class AssembledVehicle:
    """A vehicle compiled from its description: body, element and wheelset tables and one right-hand side.

    Parameters
    ----------
    description : ParameterSet (schema ``vehicle``), bundled name or path
    creep_law : "polach", "fastsim" or "shen", optional
        Overrides the contact block's creep law.
    out_of_plane : bool, optional
        Use the second contact table at ``contact.yaw_table`` (default: when ``yaw_table > 0``).
    geometry : ContactGeometry, optional
        One contact geometry for every wheelset instead of the tables of the profiles (tests, stand-ins).

    The model protocol (contracts): :attr:`bodies`, :attr:`state_names`, :meth:`initial_state`,
    :meth:`wheel_names`, :attr:`params`, :attr:`n_states`; for :func:`raildyn.simulate`: :meth:`rhs_args`,
    :attr:`rhs`, :meth:`state_scales`, :attr:`diagnostics`, :meth:`track_extent`, :meth:`describe_status`.
    """

    rhs = staticmethod(R.rhs)

    def __init__(self, description, *, creep_law: str | None = None, out_of_plane: bool | None = None,
                 geometry=None, notes=None, params=None):
        from raildyn import params as _params

        self.description = _params.load(description) if not hasattr(description, "values") else description
        if self.description.schema != "vehicle":
            raise ValueError(f"{self.description.source}: an assembled vehicle needs schema 'vehicle', got "
                             f"{self.description.schema!r}")
        self.params = params if params is not None else self.description
        self.notes: list[str] = list(notes or [])
        v = self.description.values
        src = self.description.source
        self._base = Path(src).parent if src and not src.startswith("bundled:") else None
        self.creep_law = v.contact.creep_law if creep_law is None else creep_law
        from raildyn.elements.creep_law import creep_law_code

        try:
            self._creep_code = creep_law_code(self.creep_law)
        except ValueError as exc:
            raise ValueError(f"{src}: {exc}") from None
        self.out_of_plane = (v.contact.yaw_table > 0) if out_of_plane is None else bool(out_of_plane)
        self._check(geometry)
        self._build_bodies()
        self._build_elements()
        self._statics()
        self._build_contact(geometry)
        self._build_states()

    # ------------------------------------------------------------------ checks
    def _check(self, geometry):
        v = self.description.values
        problems = []
        names = {}
        for i, b in enumerate(v.bodies):
            if b.name in names or b.name == "track":
                problems.append(f"bodies.{i}.name: {b.name!r} is used twice or reserved ('track')")
            names[b.name] = ("body", i)
        for i, w in enumerate(v.wheelsets):
            if w.name in names or w.name == "track":
                problems.append(f"wheelsets.{i}.name: {w.name!r} is used twice or reserved")
            names[w.name] = ("wheelset", i)
        if not v.wheelsets:
            problems.append("wheelsets: a vehicle needs at least one wheelset")
        conn_names = set()
        leafs = {c.name for c in v.connections if c.type == "leaf_spring"}
        for i, c in enumerate(v.connections):
            if c.name in conn_names:
                problems.append(f"connections.{i}.name: {c.name!r} is used twice")
            conn_names.add(c.name)
            for end in ("a", "b"):
                pt = getattr(c, end)
                key = f"connections.{i}.{end}.body"
                if pt.body == "track":
                    if end == "a":
                        problems.append(f"{key}: end a must be a body (the track may only be end b) in "
                                        f"connection {c.name!r}")
                    continue
                if pt.body not in names:
                    close = difflib.get_close_matches(pt.body, list(names), n=1)
                    hint = f"; did you mean '{close[0]}'?" if close else ""
                    problems.append(f"{key}: connection {c.name!r} refers to body {pt.body!r}, which does not "
                                    f"exist{hint} (bodies: {', '.join(names)}, or 'track')")
                    continue
                kind, j = names[pt.body]
                box = self._box(kind, j)
                inside = all(lo - 1e-9 <= val <= hi + 1e-9 for val, (lo, hi) in zip((pt.x, pt.y, pt.z), box))
                if not inside:
                    problems.append(f"connections.{i}.{end}: point ({pt.x:g}, {pt.y:g}, {pt.z:g}) m of connection "
                                    f"{c.name!r} lies outside body {pt.body!r} (its box x {box[0]}, y {box[1]}, "
                                    f"z {box[2]} m); allowed: a point within the box of the body it names")
            if c.type in ("buffers", "draw_gear") and c.b.body == "track":
                problems.append(f"connections.{i}.b.body: {c.type} connect two bodies, not a body and the track")
            if c.type == "uic_link":
                ref = c.load if c.load != "static" else c.load_spring
                if ref is None or ref not in leafs:
                    problems.append(f"connections.{i}.load: uic_link {c.name!r} needs the name of a leaf_spring "
                                    f"connection (or load = 'static' with load_spring), got {ref!r}; leaf springs: "
                                    f"{', '.join(sorted(leafs)) or 'none'}")
        if geometry is None:
            seen = set()
            for key, name in [("contact.wheel_profile", v.contact.wheel_profile),
                              ("contact.rail_profile", v.contact.rail_profile)] + [
                    (f"wheelsets.{i}.wheel_profile", w.wheel_profile) for i, w in enumerate(v.wheelsets)
                    if w.wheel_profile]:
                if (key, name) in seen:
                    continue
                seen.add((key, name))
                pr = _profile_problem(name, self._base)
                if pr:
                    problems.append(f"{key}: {pr}")
        if problems:
            from raildyn.params import ParameterError

            raise ParameterError(self.description.source, problems)

    def _box(self, kind, j):
        v = self.description.values
        if kind == "body":
            b = v.bodies[j].box
            return [tuple(b.x), tuple(b.y), tuple(b.z)]
        w = v.wheelsets[j]
        return [(w.x - w.nominal_radius, w.x + w.nominal_radius), (-w.half_length, w.half_length),
                (0.0, 2 * w.nominal_radius)]

    # ------------------------------------------------------------------ tables
    def _build_bodies(self):
        v = self.description.values
        self.bodies: list[str] = [b.name for b in v.bodies] + [w.name for w in v.wheelsets]
        nb = len(self.bodies)
        B = np.zeros((nb, R.NBCOL))
        self._cog = np.zeros((nb, 3))
        for i, b in enumerate(v.bodies):
            I = b.inertia.matrix()
            B[i, R.B_MASS] = b.mass
            B[i, R.B_H] = b.cog[2]
            B[i, R.B_X] = b.cog[0]
            B[i, R.B_Y] = b.cog[1]
            B[i, R.B_I:R.B_I + 9] = I.ravel()
            B[i, R.B_IINV:R.B_IINV + 9] = np.linalg.inv(I).ravel()
            self._cog[i] = b.cog
        for k, w in enumerate(v.wheelsets):
            i = len(v.bodies) + k
            I = np.diag([w.roll_inertia, w.spin_inertia, w.yaw_inertia])
            B[i, R.B_MASS] = w.mass
            B[i, R.B_H] = w.nominal_radius
            B[i, R.B_X] = w.x
            B[i, R.B_WS] = 1.0
            B[i, R.B_R0] = w.nominal_radius
            B[i, R.B_ISPIN] = w.spin_inertia
            B[i, R.B_I:R.B_I + 9] = I.ravel()
            B[i, R.B_IINV:R.B_IINV + 9] = np.diag(1.0 / np.diag(I)).ravel()
            self._cog[i] = (w.x, 0.0, w.nominal_radius)
        self.B = B
        self.is_wheelset = B[:, R.B_WS] > 0

    def _rel(self, pt):
        """Body index and point relative to its centre of mass (track: -1 and the absolute point)."""
        if pt.body == "track":
            return -1, np.array([pt.x, pt.y, pt.z])
        i = self.bodies.index(pt.body)
        return i, np.array([pt.x, pt.y, pt.z]) - self._cog[i]

    def _build_elements(self):
        v = self.description.values
        rows, geo, par = [], [], []
        self.element_names: list[str] = []
        self.element_kinds: list[str] = []
        self._elem_of_conn: dict[str, list[int]] = {}
        self._state_names: list[str] = []
        self._state_scale: list[float] = []
        self._pending_links = []
        self._vertical: list[tuple[int, float]] = []  # (element, linear vertical stiffness) for statics
        self._holding: list[tuple[int, float]] = []  # (element, stiffness) that hold a body (connectivity)
        nstate = 0

        def add(conn, suffix, typ, axis, params, nst=0, frame=0, state_names=(), scale=1.0, kind=None):
            nonlocal nstate
            a, pa = self._rel(conn.a)
            b, pb = self._rel(conn.b)
            e = len(rows)
            rows.append([R.ELEMENT_TYPES[typ], a, b, axis, sum(len(p) for p in par), nstate, -1, 0,
                         frame if b >= 0 else 1, -1])
            geo.append([*pa, *pb])
            par.append([float(x) for x in params])
            name = conn.name + (f".{suffix}" if suffix else "")
            self.element_names.append(name)
            self.element_kinds.append(kind or typ)
            self._elem_of_conn.setdefault(conn.name, []).append(e)
            for sn in state_names:
                self._state_names.append(f"{name}.{sn}")
                self._state_scale.append(scale)
            nstate += nst
            return e

        for c in v.connections:
            t = c.type
            if t == "spring_damper":
                for j, ax in enumerate(("x", "y", "z")):
                    if c.k[j] > 0 or c.c[j] > 0:
                        e = add(c, ax, "spring", j, [c.k[j], c.c[j], 0.0])
                        if j == 2 and c.k[j] > 0:
                            self._vertical.append((e, c.k[j]))
                        if c.k[j] > 0:
                            self._holding.append((e, c.k[j]))
                for j, ax in enumerate(("roll", "pitch", "yaw")):
                    if c.k_rot[j] > 0 or c.c_rot[j] > 0:
                        e = add(c, ax, "spring", 3 + j, [c.k_rot[j], c.c_rot[j], 0.0])
                        if c.k_rot[j] > 0:
                            self._holding.append((e, c.k_rot[j]))
            elif t == "damper":
                curve = [] if c.curve is None else list(c.curve.v) + list(c.curve.F)
                n = 0 if c.curve is None else len(c.curve.v)
                add(c, "", "damper_series", _AXIS[c.axis], [c.k_series, c.c, n, *curve], 1,
                    state_names=("u",), scale=1.0)
            elif t == "bump_stop":
                e = add(c, "", "bump_stop", _AXIS[c.axis], [c.k, c.clearance])
                self._holding.append((e, c.k))
            elif t == "friction":
                add(c, "", "friction", _AXIS[c.axis], [c.force, c.v_eps])
            elif t == "leaf_spring":
                e = add(c, "", "leaf_spring", 2, [c.c_h, c.c_x, c.mu0, c.dl0, c.F_r, c.alpha, 0.0], 1,
                        state_names=("F",), scale=-1.0)  # scale set from the static load
                self._vertical.append((e, c.c_h))
                self._holding.append((e, c.c_h))
            elif t == "uic_link":
                n = len(c.k_i)
                axis = 1 if c.direction == "lateral" else 0
                e = add(c, "", "uic_link", axis, [c.k, c.bracket_k, c.bracket_clearance, 0.0,
                                                  1.0 if c.load == "static" else 0.0, n, *c.k_i, *c.T0_i], n,
                        state_names=[f"T{m + 1}" for m in range(n)], scale=-1.0)
                self._pending_links.append((e, c))
                self._holding.append((e, 1.0))
            elif t == "axle_guard":
                e = add(c, "lateral", "bump_stop", 1, [c.k, c.clearance_lateral], kind="axle_guard")
                add(c, "longitudinal", "bump_stop", 0, [c.k, c.clearance_longitudinal], kind="axle_guard")
                self._holding.append((e, c.k))
            elif t == "buffers":
                add(c, "", "buffers", 0, [*c.k, c.r0, c.r1, c.head_radius, c.friction, c.half_spacing], 2,
                    frame=1, state_names=("xi_left", "xi_right"), scale=1.0)
            elif t == "draw_gear":
                add(c, "", "draw_gear", 0, [*c.k, c.r0, c.r1], frame=1)
            elif t == "friction_wedge":
                stick = c.k_stick is not None and c.k_stick > 0
                # [k, F0 (statics), mu, v_eps, k_stick, lift_off, lift_off_eps, delta (statics)]
                e = add(c, "", "friction_wedge", _AXIS[c.axis], [c.k, 0.0, c.mu, c.v_eps, c.k_stick or 0.0,
                                                                 1.0 if c.lift_off else 0.0, c.lift_off_eps, 0.0],
                        1 if stick else 0, state_names=(("T_ratio" if c.lift_off else "T"),) if stick else (),
                        scale=1.0)
                if c.axis == "z":
                    self._vertical.append((e, c.k))
                self._holding.append((e, c.k))
        self.EI = np.array(rows, dtype=np.int64).reshape(-1, R.NECOL)
        self.EG = np.array(geo, float).reshape(-1, 6)
        # pairs of ends shared by several elements (their point motions are computed once per call)
        pairs: dict = {}
        first = []
        for e in range(len(rows)):
            if self.EI[e, R.E_TYPE] in (R.T_BUFFERS, R.T_DRAW):
                continue
            key = (int(self.EI[e, R.E_A]), int(self.EI[e, R.E_B]), int(self.EI[e, R.E_FRAME]),
                   *np.round(self.EG[e], 12))
            if key not in pairs:
                pairs[key] = len(first)
                first.append(e)
            self.EI[e, R.E_PAIR] = pairs[key]
        self.PI = np.array(first, dtype=np.int64)
        self._par = par
        self.n_internal = nstate
        for e, c in self._pending_links:
            ref = c.load if c.load != "static" else c.load_spring
            self.EI[e, R.E_REF] = self._elem_of_conn[ref][0]
        # diagnostics: wheels first, then two values per element
        from raildyn.contact.wheelset_contact import NDIAG_WHEEL

        nw = len(self.description.values.wheelsets)
        self._diag_wheels = 2 * NDIAG_WHEEL * nw
        self.EI[:, R.E_DIAG] = self._diag_wheels + 2 * np.arange(len(rows))
        self.diag_size = self._diag_wheels + 2 * len(rows)

    # ------------------------------------------------------------------ statics
    def _jac(self, e, axis=None, end_only=None):
        """Row of d(P_a - P_b)[axis] / d(positions) on tangent track at rest (5 per body)."""
        nb = len(self.bodies)
        J = np.zeros(5 * nb)
        axis = self.EI[e, R.E_AXIS] if axis is None else axis
        for b, p, sgn in ((self.EI[e, R.E_A], self.EG[e, 0:3], 1.0), (self.EI[e, R.E_B], self.EG[e, 3:6], -1.0)):
            if b < 0:
                continue
            o = 5 * b
            ws = self.is_wheelset[b]
            px, py, pz = p
            if axis == 0:
                if not ws:
                    J[o + 3] += sgn * pz
                J[o + 4] += -sgn * py
            elif axis == 1:
                J[o] += sgn
                J[o + 4] += sgn * px
                J[o + 2] += -sgn * pz
            elif axis == 2:
                J[o + 1] += sgn
                J[o + 2] += sgn * py
                if not ws:
                    J[o + 3] += -sgn * px
            else:
                if not (ws and axis == 4):
                    J[o + 2 + axis - 3] += sgn
        return J

    def _statics(self):
        """Static loads of the vertical elements (preloads), of the links and of the wheels; checks that the
        vehicle is held in every direction."""
        nb = len(self.bodies)
        sprung = [i for i in range(nb) if not self.is_wheelset[i]]
        src = self.description.source
        # held? unit connectivity over the sprung bodies' 5 coordinates (wheelsets held by the track)
        dofs = [5 * i + k for i in sprung for k in range(5)]
        Kc = np.zeros((5 * nb, 5 * nb))
        for e, _ in self._holding:
            axes = [self.EI[e, R.E_AXIS]]
            if self.element_kinds[e] == "uic_link":
                axes = [self.EI[e, R.E_AXIS]]
            for ax in axes:
                J = self._jac(e, ax)
                Kc += np.outer(J, J)
        if dofs:
            Ks = Kc[np.ix_(dofs, dofs)]
            scale = np.sqrt(np.maximum(np.diag(Ks), 1e-300))
            Kn = Ks / np.outer(scale, scale)
            w, vecs = np.linalg.eigh(Kn)
            if w[0] < 1e-9 or np.any(np.diag(Ks) == 0):
                from raildyn.params import ParameterError

                bad = []
                zero = [d for d in dofs if Kc[d, d] == 0]
                if zero:
                    for d in zero:
                        bad.append((d // 5, d % 5))
                else:
                    vec = vecs[:, 0] / scale
                    k = int(np.argmax(np.abs(vec)))
                    bad.append((dofs[k] // 5, dofs[k] % 5))
                msgs = [f"connections: body {self.bodies[b]!r} is not held in {R.COORDS[c]} (no path of springs, "
                        "links, bump stops or wedges from it to a wheelset or the track in that direction); add a "
                        "connection that restrains it" for b, c in bad]
                raise ParameterError(src, msgs)
        # vertical statics on rigid wheelsets
        vd = [5 * i + k for i in sprung for k in (1, 2, 3)]
        K = np.zeros((5 * nb, 5 * nb))
        for e, k in self._vertical:
            J = self._jac(e, 2)
            K += k * np.outer(J, J)
        F = np.zeros(5 * nb)
        for i in sprung:
            F[5 * i + 1] = -self.B[i, R.B_MASS] * G0
        q = np.zeros(5 * nb)
        if vd:
            Kvv = K[np.ix_(vd, vd)]
            try:
                q[vd] = np.linalg.solve(Kvv, F[vd])
            except np.linalg.LinAlgError:
                from raildyn.params import ParameterError

                raise ParameterError(src, ["connections: the sprung bodies are not held vertically (the vertical "
                                           "springs, leaf springs and wedges leave a body free in z, roll or "
                                           "pitch)"]) from None
        self.static_element_force = np.zeros(len(self.element_names))
        from raildyn.elements import LeafSpring

        for e, k in self._vertical:
            f = -k * float(self._jac(e, 2) @ q)
            self.static_element_force[e] = f
            p = self._par[e]
            kind = self.element_kinds[e]
            if kind == "spring":
                p[2] = f
            elif kind == "leaf_spring":
                p[6] = LeafSpring(*p[:6]).static_compression(f) if f > 0 else f / p[0]
            elif kind == "friction_wedge":
                p[1] = f
                if p[5] > 0:  # lift-off: the static preload must compress the spring set
                    if not f > 30.0 * p[6] * p[0]:
                        from raildyn.params import ParameterError

                        raise ParameterError(src, [
                            f"connections: friction_wedge {self.element_names[e]!r} has lift_off = true but its "
                            f"static deflection is {f / p[0] * 1e3:.4g} mm (static force {f:.4g} N): a spring set "
                            f"that carries compression only needs a static deflection above 30 lift_off_eps "
                            f"({30 * p[6] * 1e3:.4g} mm); set lift_off = false or a smaller lift_off_eps"])
                    p[7] = p[2] * f / p[4] if p[4] > 0 else 0.0  # pre-sliding displacement mu F0 / k_stick
        for e, c in self._pending_links:
            ref = self.EI[e, R.E_REF]
            self._par[e][3] = self.static_element_force[ref]
            if self._par[e][3] <= 0:
                from raildyn.params import ParameterError

                raise ParameterError(src, [f"connections: uic_link {c.name!r} hangs on a spring without static "
                                           f"load ({self.element_names[ref]!r})"])
        self._static_q = q
        # wheel loads: the elements' static forces on each wheelset plus its weight, split by the roll moment
        v = self.description.values
        nwb = len(v.bodies)
        self._ws_load = np.zeros((len(v.wheelsets), 2))
        for k, w in enumerate(v.wheelsets):
            i = nwb + k
            Fz, Mx = -w.mass * G0, 0.0
            for e, _ in self._vertical:
                f = self.static_element_force[e]
                for b, p, sgn in ((self.EI[e, R.E_A], self.EG[e, 0:3], 1.0),
                                  (self.EI[e, R.E_B], self.EG[e, 3:6], -1.0)):
                    if b == i:
                        Fz += sgn * f
                        Mx += sgn * f * p[1]
            self._ws_load[k] = (-Fz, -Mx)  # load on the wheelset (down) and its roll moment (left +)

    # ------------------------------------------------------------------ contact
    def _build_contact(self, geometry):
        from raildyn.contact import creep_coefficients, hertz  # noqa: F401
        from raildyn.contact.wheelset_contact import (
            CP_CN,
            CP_CREEP,
            CP_FSN,
            CP_GMOD,
            CP_MU,
            CP_R0,
            CP_YAW1,
            CP_YAWMAX,
            NCP,
            NDIAG_WHEEL,
        )
        from raildyn.contact.wheelset_tables import ContactGeometry, cached_table

        v = self.description.values
        c = v.contact
        geos, keys = [], []
        self.wheelset_geometry = []
        for w in v.wheelsets:
            if geometry is not None:
                key = ("given",)
            else:
                wp = resolve_profile(w.wheel_profile or c.wheel_profile, self._base)
                rp = resolve_profile(c.rail_profile, self._base)
                key = (wp, rp, c.table_halfwidth, c.gauge, w.flange_back, w.nominal_radius, c.rail_inclination)
            if key not in keys:
                if geometry is not None:
                    g = geometry
                else:
                    ds = cached_table(*key)
                    dsy = cached_table(*key, yaw=c.yaw_table) if (self.out_of_plane and c.yaw_table > 0) else None
                    g = ContactGeometry.from_table(ds, w.nominal_radius, yawed=dsy)
                    self.notes.append(f"contact geometry of {w.name}: raildyn.contact.contact_table, {key[0]} on "
                                      f"{key[1]}, inclination {c.rail_inclination:g}"
                                      + (f", out-of-plane effect from the table at yaw {c.yaw_table:g} rad"
                                         if dsy is not None else ", zero yaw only"))
                keys.append(key)
                geos.append(g)
            self.wheelset_geometry.append(geos[keys.index(key)])
        ref = geos[0]
        for g in geos[1:]:
            if len(g.y) != len(ref.y) or not np.allclose(g.y, ref.y):
                raise ValueError(f"{self.description.source}: every wheelset's contact table needs the same y grid")
        self.geometry = ref
        packs = [g.packed(young=c.young, poisson=c.poisson) for g in geos]
        npnt = max(p[0].shape[3] for p in packs)
        Gs = np.full((len(packs), 2, len(ref.y), 2, npnt, packs[0][0].shape[4]), np.nan)
        Ks = np.zeros((len(packs), 2, len(ref.y), 2))
        for t, (Gp, Kp) in enumerate(packs):
            Gs[t, :, :, :, :Gp.shape[3], :] = Gp
            Ks[t] = Kp
        self.G, self.K = np.ascontiguousarray(Gs), np.ascontiguousarray(Ks)
        nw = len(v.wheelsets)
        self.WI = np.zeros((nw, 3), dtype=np.int64)
        self.WC = np.zeros((nw, NCP))
        self.Q0 = np.zeros(2 * nw)
        self._z0 = np.zeros(nw)
        nwb = len(v.bodies)
        Gmod = c.young / (2 * (1 + c.poisson))
        for k, w in enumerate(v.wheelsets):
            g = self.wheelset_geometry[k]
            t = keys.index(("given",) if geometry is not None else (
                resolve_profile(w.wheel_profile or c.wheel_profile, self._base),
                resolve_profile(c.rail_profile, self._base), c.table_halfwidth, c.gauge, w.flange_back,
                w.nominal_radius, c.rail_inclination))
            i0 = int(np.argmin(np.abs(g.y)))
            pL = int(g.first_point(0)[i0])
            e_half = float(g.e[i0, 0, pL])
            Fz, Mx = self._ws_load[k]
            QL = Fz / 2 + Mx / (2 * e_half)
            QR = Fz / 2 - Mx / (2 * e_half)
            self.Q0[2 * k], self.Q0[2 * k + 1] = QL, QR
            Qm = 0.5 * (QL + QR)
            h = hertz(Qm, 1 / w.nominal_radius, 1 / 0.3, young=c.young, poisson=c.poisson)
            kN = float(h.stiffness)
            self.WI[k] = (nwb + k, t, 2 * NDIAG_WHEEL * k)
            self.WC[k, CP_R0] = w.nominal_radius
            self.WC[k, CP_CN] = c.normal_damping * 2 * math.sqrt(kN * w.mass / 2)  # fraction of critical, Hertz spring
            self.WC[k, CP_MU] = c.friction
            self.WC[k, CP_GMOD] = Gmod
            self.WC[k, CP_CREEP] = self._creep_code
            self.WC[k, CP_FSN] = c.fastsim_grid
            self.WC[k, CP_YAW1] = g.yaw_ref if g.yawed is not None else 0.0
            self.WC[k, CP_YAWMAX] = 2.0 * g.yaw_ref if g.yawed is not None else 0.0
            self._z0[k] = self._rest_height(t, i0, Qm, pL)
        self.contact_stiffness = kN
        self.friction_coefficient = c.friction
        num = v.numerics
        self.GL = np.array([G0, num.creep_speed_floor, 1.0 if num.cant_acceleration else 0.0, num.bouc_wen_n,
                            num.dead_band_eps])

    def _rest_height(self, t, i0, Q, p_first):
        """Height z [m] of a wheelset at y = 0 at which the normal forces of its touching points
        (``C_H delta^1.5``, ``delta = -z cos(gamma) - gap`` on the left wheel) sum to the static wheel load Q."""
        from scipy.optimize import brentq

        from raildyn.contact.wheelset_tables import C_CH, C_GAM, C_GAP

        rows = [self.G[t, 0, i0, 0, p] for p in range(self.G.shape[4]) if np.isfinite(self.G[t, 0, i0, 0, p, 0])]
        c0 = float(self.G[t, 0, i0, 0, p_first, C_CH])
        g0 = float(self.G[t, 0, i0, 0, p_first, C_GAM])
        z1 = -(Q / c0) ** (2 / 3) / math.cos(g0)  # the first point alone carries Q

        def excess(z):
            tot = 0.0
            for r in rows:
                d = -z * math.cos(r[C_GAM]) - r[C_GAP]
                if d > 0:
                    tot += r[C_CH] * d ** 1.5
            return tot - Q

        if excess(z1) <= 1e-9 * Q:
            return z1
        return brentq(excess, z1, 0.0, xtol=1e-15, rtol=1e-14)

    # ------------------------------------------------------------------ states
    def _build_states(self):
        nb = len(self.bodies)
        names = [f"{b}.{c}" for b in self.bodies for c in R.COORDS]
        names += [f"{b}.{c}:vel" for b in self.bodies for c in R.COORDS]
        self.state_names = names + self._state_names + ["track.s"]
        self.n_states = len(self.state_names)
        self.EP = np.array([x for p in self._par for x in p], float) if self._par else np.zeros(1)
        # state scales: m and rad for positions (wheelset spin 1000x), 10x for velocities, forces 10x the load
        sc = np.ones(self.n_states)
        for i in range(nb):
            if self.is_wheelset[i]:
                sc[5 * i + 3] = 1e3
                sc[5 * nb + 5 * i + 3] = 1e4
        sc[5 * nb:10 * nb] *= np.where(np.arange(5 * nb) % 5 == 3, 1.0, 10.0)
        k = 10 * nb
        for e in range(len(self.element_names)):
            kind = self.element_kinds[e]
            nst = {"damper_series": 1, "leaf_spring": 1, "buffers": 2}.get(kind, 0) + self._wedge_states(e)
            if kind == "friction_wedge" and nst:
                sc[k] = 10.0 if self._par[e][5] > 0 else 10.0 * max(
                    self._par[e][2] * abs(self.static_element_force[e]), 1.0)  # lift-off: z = T / (mu F_s)
            if kind == "uic_link":
                nst = int(self._par[e][5])
                ref = self.EI[e, R.E_REF]
                sc[k:k + nst] = 10.0 * self.static_element_force[ref]
            elif kind == "leaf_spring":
                sc[k] = 10.0 * self.static_element_force[e]
            k += nst
        sc[-1] = 1e3
        self._scales = sc
        self.lateral_indices = np.array([5 * i for i in range(nb)], dtype=np.int64)

    def _wedge_states(self, e) -> int:
        """1 for a friction wedge with a stick stiffness (its friction force is a state), else 0."""
        return int(self.element_kinds[e] == "friction_wedge" and self._par[e][4] > 0)

    # ------------------------------------------------------------------ protocol
    @property
    def n_wheelsets(self) -> int:
        return len(self.WI)

    def wheel_names(self) -> list[str]:
        return [f"{self.bodies[self.WI[k, 0]]}.{side}" for k in range(len(self.WI)) for side in ("left", "right")]

    def state_index(self, name: str) -> int:
        try:
            return self.state_names.index(name)
        except ValueError:
            close = difflib.get_close_matches(name, self.state_names, n=1)
            raise KeyError(f"no state {name!r}" + (f"; did you mean {close[0]!r}?" if close else "")) from None

    def wheelset_positions(self) -> dict[str, float]:
        """Longitudinal position [m] of every wheelset ahead of the vehicle's reference point (where the
        simulation's ``s`` is measured; positive forwards)."""
        return {self.bodies[int(self.WI[k, 0])]: float(self.B[int(self.WI[k, 0]), R.B_X]) for k in range(len(self.WI))}

    def state_units(self) -> list[str]:
        """Unit of each state, in state order: positions m / rad, velocities m/s / rad/s, internal element
        states N (leaf-spring force ``F``, link friction forces ``T<i>``), m (damper elongation ``u``, buffer
        compressions ``xi_*``) or 1 (a lift-off wedge's friction over its threshold, ``T_ratio``), the travelled
        distance m."""
        units = []
        for name in self.state_names:
            head, _, last = name.rpartition(".")
            if name == "track.s":
                units.append("m")
            elif last.endswith(":vel") or last in R.COORDS:
                c = last.removesuffix(":vel")
                base = "m" if c in ("x", "y", "z") else "rad"
                units.append(base + ("/s" if last.endswith(":vel") else ""))
            elif last in ("F", "T") or (last.startswith("T") and last[1:].isdigit()):
                units.append("N")
            elif last == "T_ratio":  # a lift-off wedge's friction force over its threshold mu F_s
                units.append("1")
            else:
                units.append("m")
        return units

    def state_scales(self) -> np.ndarray:
        """Size of each state (m, rad, m/s, N): the absolute tolerance of :func:`raildyn.simulate` is
        ``1e-6 * scale * rtol / 1e-5``."""
        return self._scales.copy()

    def initial_state(self, y_offset: float = 0.0) -> np.ndarray:
        """Static equilibrium on tangent track (preloaded elements at their static loads, wheels at the Hertz
        penetration of their static loads), with an optional lateral offset [m] of every body."""
        nb = len(self.bodies)
        x = np.zeros(self.n_states)
        # wheelsets at their penetration; the sprung bodies follow with zero change of the vertical deflections
        qw = np.zeros(5 * nb)
        for k in range(len(self.WI)):
            qw[5 * self.WI[k, 0] + 1] = self._z0[k]
        sprung = [i for i in range(nb) if not self.is_wheelset[i]]
        vd = [5 * i + kk for i in sprung for kk in (1, 2, 3)]
        if vd:
            Kmat = np.zeros((5 * nb, 5 * nb))
            for e, kk in self._vertical:
                J = self._jac(e, 2)
                Kmat += kk * np.outer(J, J)
            wd = [5 * int(self.WI[k, 0]) + 1 for k in range(len(self.WI))]
            rhs = -Kmat[np.ix_(vd, wd)] @ qw[wd]
            qw[vd] = np.linalg.solve(Kmat[np.ix_(vd, vd)], rhs)
        x[:5 * nb] = qw
        for i in range(nb):
            x[5 * i] = y_offset
        k = 10 * nb
        for e in range(len(self.element_names)):
            kind = self.element_kinds[e]
            if kind == "leaf_spring":
                x[k] = self.static_element_force[e]
            k += {"damper_series": 1, "leaf_spring": 1, "buffers": 2}.get(kind, 0) + (
                int(self._par[e][5]) if kind == "uic_link" else 0) + self._wedge_states(e)
        return x

    def track_extent(self) -> tuple[float, float]:
        """Longitudinal extent (min, max) [m] of the bodies' frames and anchors about the reference point."""
        xs = list(self.B[:, R.B_X]) + [0.0]
        return float(min(xs)), float(max(xs))

    def rhs_args(self, table, speed_t, speed_v) -> tuple:
        """The arguments of :func:`raildyn.assembly.rhs.rhs` for a track table and a speed programme."""
        return (table.packed(), float(table.s[0]), float(table.ds), np.asarray(speed_t, float),
                np.asarray(speed_v, float), self.B, self.EI, self.EG, self.EP, self.WI, self.WC, self.G, self.K,
                float(self.geometry.y[0]), float(self.geometry.y[1] - self.geometry.y[0]), self.GL, self.PI)

    @property
    def diagnostics(self) -> dict:
        """Named layout of the diagnostics vector: ``"wheels"`` -> (offset, per-wheel names), ``"elements"`` ->
        (offset, element names, kinds); two values per element (deflection [m or rad] and force [N or N m];
        buffers: the left and right buffer forces; draw gear: elongation and force)."""
        from raildyn.contact.wheelset_contact import WHEEL_DIAG

        return {"wheels": (0, WHEEL_DIAG), "elements": (self._diag_wheels, list(self.element_names),
                                                        list(self.element_kinds))}

    def describe_status(self, status: int, t: float, x, V: float, table=None) -> tuple[str, str]:
        """Status name and message for a status code of the right-hand side at time ``t`` with state ``x`` (the
        state at the event: for a wheelset that left the contact table, the state the right-hand side refused).
        With the track ``table`` the lateral displacement is given relative to the track (minus the alignment
        irregularity at the wheelset, what the table is entered with) and the position along the track."""
        if status == 0:
            return "ok", "completed"
        if status >= 1000:
            k = status - 1000
            b = int(self.WI[k, 0])
            y = float(x[5 * b]) if x is not None else float("nan")
            where = ""
            if table is not None and x is not None:
                sb = float(x[self.state_names.index("track.s")]) + float(self.B[b, R.B_X])
                y -= float(np.interp(sb, table.s, table.alignment))
                where = f" at s = {sb:.2f} m"
            return ("left the contact table",
                    f"at t = {t:.4f} s (V = {V:.2f} m/s) {self.bodies[b]}{where} reached y = {y * 1e3:.2f} mm "
                    f"relative to the track, beyond the contact table (+/-{self.geometry.halfwidth * 1e3:.1f} mm): "
                    "flange climb / derailment, or widen the table (contact.table_halfwidth); results kept up to "
                    "that time")
        if status == 2:
            return ("diverged", f"at t = {t:.3f} s (V = {V:.2f} m/s) the state became non-finite or a body moved "
                    "more than 0.5 m: reduce rtol or max_step, or check the parameters; results kept up to that "
                    "time")
        return ("diverged", f"at t = {t:.3f} s the step size collapsed below 1e-9 s: the model is too stiff for "
                "the tolerances (try a larger rtol or a smoother dead band, numerics.dead_band_eps)")

    # ------------------------------------------------------------------ evaluation and linearisation
    def evaluate(self, x, speed: float = 0.0, t: float = 0.0, track=None):
        """``(dx, diag, status)`` of the right-hand side at state ``x`` on ``track`` (default tangent)."""
        from raildyn.track.layout import TrackLayout

        if track is None:
            track = self._tangent_table()
        args = self.rhs_args(track, [0.0], [float(speed)])
        dx = np.zeros(self.n_states)
        d = np.zeros(self.diag_size)
        st = R.rhs(float(t), np.asarray(x, float), args, dx, d)
        del TrackLayout
        return dx, d, int(st)

    def _tangent_table(self):
        from raildyn.track.layout import TrackLayout

        lo, hi = self.track_extent()
        return TrackLayout().tangent(5000.0).tabulate(ds=1.0, s_min=lo - 100.0)

    def jacobian(self, speed: float, x0=None, eps: float = 1e-7, *, friction: str = "stuck"):
        """Central-difference Jacobian of the right-hand side on tangent track at ``speed`` [m/s] about ``x0``
        (default the static equilibrium; ``"running"``: :meth:`running_state`), without the distance state:
        ``(J, names)``. ``friction``: how friction is linearised (:meth:`linear_system`)."""
        args = self.rhs_args(self._tangent_table(), [0.0], [float(speed)])
        if friction != "stuck":
            args = args[:8] + (self._friction_parameters(friction),) + args[9:]
        x0 = self._linearisation_point(speed, x0)
        return rhs_jacobian(args, x0, self.diag_size, eps), self.state_names[:len(x0) - 1]

    def running_state(self, speed: float, duration: float = 4.0) -> np.ndarray:
        """The state after ``duration`` [s] of centred running on tangent track at ``speed`` [m/s] from the
        static equilibrium (``rtol = 1e-8``): the wheelsets then roll at ``V / r`` with ``r`` the contact table's
        rolling radius at y = 0, not the nominal ``r0`` of the static state, so no longitudinal creepage is left
        (see tests/test_bifurcation.py: for the Hbbills 311 wagon this moves the linear critical speed from 66.6
        to 56.4 m/s)."""
        from raildyn.simulate import simulate
        from raildyn.track.layout import TrackLayout

        lo, hi = self.track_extent()
        run = simulate(self, TrackLayout().tangent(speed * duration + 200.0 + hi - lo), float(speed), duration,
                       rtol=1e-8, outputs=("states",))
        if run.status != "ok":
            raise RuntimeError(f"{self.description.source}: the running state at {speed:g} m/s could not be "
                               f"found: {run.message}")
        return np.asarray(run.dataset["x"].values[-1], float)

    def _linearisation_point(self, speed, x0):
        if x0 is None:
            return self.initial_state()
        if isinstance(x0, str):
            if x0 == "running":
                return self.running_state(speed)
            if x0 == "static":
                return self.initial_state()
            raise ValueError(f"x0 must be a state vector, 'static' or 'running', got {x0!r}")
        x0 = np.asarray(x0, float)
        if x0.shape != (self.n_states,):
            raise ValueError(f"x0 must have {self.n_states} entries (model.state_names), got shape {x0.shape}")
        return x0

    def _friction_parameters(self, friction: str) -> np.ndarray:
        """Element parameters with the friction of every element taken out (``friction = "sliding"``):
        Coulomb friction elements and the wedges' friction coefficient zero, the leaf springs' lag ``alpha``
        zero (the force then follows the envelope, whose central-difference slope is the mean ``c_h`` of the
        loading and unloading branches), the links' stick stiffnesses zero (their friction forces freeze), the
        buffers' plate friction zero."""
        if friction not in ("stuck", "sliding"):
            raise ValueError(f"friction must be 'stuck' (friction elements linearised at rest, through their "
                             f"regularisation) or 'sliding' (friction taken out), got {friction!r}")
        EP = self.EP.copy()
        for e in range(len(self.element_names)):
            p = int(self.EI[e, R.E_PAR])
            t = int(self.EI[e, R.E_TYPE])
            if t == R.T_FRICTION:
                EP[p] = 0.0
            elif t == R.T_WEDGE:
                EP[p + 2] = 0.0
            elif t == R.T_LEAF:
                EP[p + 5] = 0.0
            elif t == R.T_LINK:
                nel = int(EP[p + 5])
                EP[p + 6:p + 6 + nel] = 0.0
            elif t == R.T_BUFFERS:
                EP[p + 8] = 0.0
        return EP

    def linearise(self, speed: float, x0=None, eps: float = 1e-7):
        """``(J, eigenvalues)`` of :meth:`jacobian` (the 'linearised model from the contact tables')."""
        J, _ = self.jacobian(speed, x0, eps)
        return J, np.linalg.eigvals(J)

    def mass_matrix(self) -> np.ndarray:
        """Mass matrix [kg, kg m^2] over the positions (5 per body, :data:`~raildyn.assembly.rhs.COORDS`)."""
        nb = len(self.bodies)
        M = np.zeros((5 * nb, 5 * nb))
        for i in range(nb):
            o = 5 * i
            M[o, o] = M[o + 1, o + 1] = self.B[i, R.B_MASS]
            M[o + 2:o + 5, o + 2:o + 5] = self.B[i, R.B_I:R.B_I + 9].reshape(3, 3)
        return M

    def linear_system(self, speed: float, x0=None, eps: float = 1e-7, *, contact="tables", friction: str = "stuck"):
        """Linearisation on tangent track at ``speed`` [m/s] about the static equilibrium (or ``x0``: a state,
        ``"static"`` or ``"running"``, :meth:`running_state`), as a :class:`~raildyn.system.LinearSystem` over
        the positions ``"<body>.<coord>"`` and, for elements with a state of their own, the internal states.

        ``K`` and ``C`` are ``-M`` times the position and velocity blocks of the central-difference Jacobian of
        the compiled right-hand side (:meth:`jacobian`): suspension from the element laws, contact from the
        contact tables (Hertz stiffness of every point, gravitational stiffness of the contact angles, creep
        forces at vanishing creepage, i.e. the creep law's initial slopes from the local Hertz ellipse and
        Kalker's coefficients), gyroscopic terms. Internal states (damper elongations ``u``, leaf-spring forces
        ``F``, link friction forces ``T<i>``, buffer compressions) stay first-order states of the LinearSystem
        (``M q'' + C q' + K q + Kr r = 0``, ``r' = Rq q + Rv q' + Rr r``, :mod:`raildyn.system`): no
        condensation, so its eigenvalues are those of the Jacobian and a damper with series stiffness keeps its
        frequency dependence.

        ``friction``: ``"stuck"`` (default) linearises every friction law at rest through its regularisation,
        the limit of small perturbations: Coulomb friction and wedges as dampers ``F / v_eps``, leaf springs
        with the slope after a reversal ``(F_env,load - F_env,unload) / (2 alpha)``, link friction elements with
        their stick stiffness; ``"sliding"`` takes the friction out (:meth:`_friction_parameters`). Internal
        states whose rate is identically zero at the linearisation point (frozen friction forces) are constants
        and are left out.

        ``contact``: ``"tables"`` (default, as above) or an
        :class:`~raildyn.assembly.linear_contact.EquivalentContact`: the contact of every wheelset replaced by
        the linear equivalent-conicity forces of that object (conicity, creep coefficients, gravitational
        stiffness; :mod:`raildyn.assembly.linear_contact`), e.g. a hand-written linear model's assumptions (for
        vehicles without internal element states)."""
        if not (isinstance(contact, str) and contact == "tables"):
            from raildyn.assembly.linear_contact import equivalent_linear_system

            if self.n_internal:
                raise ValueError(f"{self.description.source}: linear_system(contact=EquivalentContact) needs a "
                                 "vehicle without internal element states; use contact='tables' for this one")
            return equivalent_linear_system(self, speed, contact, x0=x0, eps=eps)
        J, _ = self.jacobian(speed, x0, eps, friction=friction)
        return _linear_system_from_jacobian(self, J, speed)


def rhs_jacobian(args, x0, diag_size: int, eps: float = 1e-7) -> np.ndarray:
    """Central-difference Jacobian of the compiled right-hand side :func:`raildyn.assembly.rhs.rhs` with the
    arguments ``args`` (:meth:`AssembledVehicle.rhs_args`) about the state ``x0`` at t = 0, without the last
    state (the distance along the track, on which nothing depends on tangent track): ``J[i, k] = (f_i(x0 + h e_k)
    - f_i(x0 - h e_k)) / (2 h)`` with ``h = eps max(1, |x0_k|)``, shape ``(n - 1, n - 1)``. Used by
    :meth:`AssembledVehicle.jacobian` and :func:`raildyn.assembly.linear_contact.jacobian_without_contact`."""
    x0 = np.asarray(x0, float)
    n = len(x0)
    d = np.zeros(diag_size)
    J = np.zeros((n, n))
    fp, fm = np.zeros(n), np.zeros(n)
    for k in range(n - 1):
        h = eps * max(1.0, abs(x0[k]))
        xp, xm = x0.copy(), x0.copy()
        xp[k] += h
        xm[k] -= h
        fp[:] = 0.0
        fm[:] = 0.0
        R.rhs(0.0, xp, args, fp, d)
        R.rhs(0.0, xm, args, fm, d)
        J[:, k] = (fp - fm) / (2 * h)
    return J[:n - 1, :n - 1]


def _linear_system_from_jacobian(model, J, speed):
    """A LinearSystem from the first-order Jacobian ``J`` of an assembled vehicle over ``[q, q', r]``:
    ``K = -M J_vq``, ``C = -M J_vv``, ``Kr = -M J_vr`` and the rows of the internal states ``Rq, Rv, Rr``
    (rows and columns of states with an identically zero rate are dropped)."""
    from raildyn.system import LinearSystem

    nb = len(model.bodies)
    npos = 5 * nb
    M = model.mass_matrix()
    nr = J.shape[0] - 2 * npos
    keep = [k for k in range(nr) if np.any(J[2 * npos + k] != 0.0)]
    ir = [2 * npos + k for k in keep]
    K = -M @ J[npos:2 * npos, :npos]
    C = -M @ J[npos:2 * npos, npos:2 * npos]
    Kr = -M @ J[npos:2 * npos][:, ir]
    Rq = J[np.ix_(ir, range(npos))]
    Rv = J[np.ix_(ir, range(npos, 2 * npos))]
    Rr = J[np.ix_(ir, ir)]
    dofs = [f"{b}.{c}" for b in model.bodies for c in R.COORDS]
    units = ["m" if c in ("y", "z") else "rad" for b in model.bodies for c in R.COORDS]
    su = model.state_units()
    return LinearSystem(M=M, C=C, K=K, dofs=dofs, dof_units=units, speed=float(speed),
                        internal=[model.state_names[k] for k in ir], internal_units=[su[k] for k in ir],
                        Kr=Kr, Rq=Rq, Rv=Rv, Rr=Rr,
                        name=f"{model.description.name or 'vehicle'} at {speed:g} m/s (linearised)")


def run_scenario(scenario, **simulate_options):
    """Run a ``scenario`` parameter set (bundled name, path or ParameterSet): assemble its vehicle, build its
    track and speed programme, and return :func:`raildyn.simulate`'s SimulationResult."""
    from raildyn import params as _params
    from raildyn.simulate import SpeedProfile, simulate
    from raildyn.track.irregularity import OREB176
    from raildyn.track.layout import TrackLayout

    sc = _params.load(scenario) if not hasattr(scenario, "values") else scenario
    if sc.schema != "scenario":
        raise ValueError(f"{sc.source}: run_scenario needs schema 'scenario', got {sc.schema!r}")
    v = sc.values
    veh = v.vehicle
    if sc.source and not sc.source.startswith("bundled:") and not Path(veh).is_absolute() and veh.endswith(".toml"):
        veh = str(Path(sc.source).parent / veh)
    model = assemble(veh)
    segs = [{k: val for k, val in seg.model_dump().items() if val is not None} for seg in v.track.segments]
    lay = TrackLayout.from_dict({"segments": segs, "rail_centres": v.track.rail_centres})
    if v.track.irregularities:
        lay.irregularities = {i.kind: OREB176(i.kind, i.quality) for i in v.track.irregularities}
        lay.seed = v.track.seed
    if v.track.measured is not None:
        from raildyn.track import measured as _measured

        rec = v.track.measured.recording
        if (sc.source and not sc.source.startswith("bundled:") and rec.endswith(".csv")
                and not Path(rec).is_absolute()):
            rec = str(Path(sc.source).parent / rec)
        try:
            lay.irregularities = _measured.load(rec).layout_irregularities(offset=v.track.measured.offset)
        except (OSError, ValueError) as exc:
            raise ValueError(f"{sc.source}: track.measured.recording = {v.track.measured.recording!r}: {exc}") \
                from exc
    s = v.speed
    speed = s.constant if s.constant is not None else SpeedProfile.ramp(s.ramp_from, s.ramp_to, s.rate, s.hold)
    return simulate(model, lay, speed, v.duration, dt_out=v.dt_out, outputs=tuple(v.outputs), **simulate_options)
