"""Bogie vehicle in vertical motion: carbody and two bogie frames, each ``z``, ``phi_x``, ``phi_y`` (9 DOF),
primary springs at the wheels and secondary springs per bogie, each with its own stiffness and damping
(seed 004, Figs. 6-7 and eqs. 9-13); optionally with unsprung wheelsets on Hertz contacts (9 + 2 per axle DOF).

Geometry: origin at the vehicle's geometric centre, bogie 1 (leading) centred at ``x = +a_c``, bogie 2 at
``-a_c``. The carbody's centre of mass sits at ``(e_x, e_y)`` with deviation moment ``D_xy`` (its principal
axes turned); the bogie frames are symmetric masses (seed 004: "for chassis models symmetry of mass
distribution is considered"), but every spring has its own position, ``k`` and ``c``. A spring's force follows
from the vertical displacements ``z_P = z + y phi_x - x phi_y`` of its two end points (seed 004, eqs. 10a-c), and
Lagrange's equations give ``M q'' + C q' + K q = Ku h + Cu h'`` (eq. 13) with the rail inputs ``h``.

Without wheelsets the wheel force is the primary spring force, ``R = R_s + k (h - z) + c (h' - z')``
(seed 004, eq. 8, "neglecting the influence of unsprung masses"); the rail input of each primary spring is named
``wheel.<spring>``. With wheelsets the wheel forces are the contact forces ``force.wheel.<axle><L|R>``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from raildyn.contact.hertz import hertz_coefficient as _hertz_G
from raildyn.inertia import RigidBody
from raildyn.models.vertical import VerticalAssembly
from raildyn.models.wheels import add_wheelset, linearised_contacts, track_excitations
from raildyn.system import LinearSystem

__all__ = ["BogieVehicleVertical", "BogieSpring"]


@dataclass(frozen=True)
class BogieSpring:
    """A vertical spring-damper of bogie ``bogie`` (1 or 2) at ``x`` [m] from the bogie centre (forward +) and
    ``y`` [m] from the centre line (left +), stiffness ``k`` [N/m], damping ``c`` [N s/m]."""

    name: str
    bogie: int
    x: float
    y: float
    k: float
    c: float = 0.0


class BogieVehicleVertical:
    """Carbody on two bogies, 9 DOF (seed 004, Fig. 6), optionally with wheelsets.

    Parameters
    ----------
    carbody : RigidBody
        Carbody mass [kg], centre of mass [m] from the geometric centre, inertia [kg m^2] about it.
    bogie_mass, bogie_Jx, bogie_Jy : float
        Mass [kg] and roll / pitch inertia [kg m^2] of one bogie frame.
    bogie_distance : float
        Distance ``2 a_c`` between the bogie centres [m].
    primary, secondary : list of BogieSpring
        Primary springs (wheel or wheelset to frame, at least 3 per bogie) and secondary springs (frame to
        carbody, at least 2 per bogie).
    wheelset : (mass [kg], Jx [kg m^2]), optional
        Add an unsprung wheelset under every distinct primary-spring ``x`` of a bogie, on Hertz contacts.
    contact_spacing : float
        Lateral distance ``2b`` of the wheel-rail contacts [m] (only with wheelsets).
    hertz_coefficient, contact_stiffness, contact_damping : float, optional
        As in :class:`raildyn.models.TwoAxleVehicle` (only with wheelsets).
    """

    def __init__(self, carbody: RigidBody, *, bogie_mass: float, bogie_Jx: float, bogie_Jy: float,
                 bogie_distance: float, primary, secondary, wheelset=None, contact_spacing: float = 1.5,
                 hertz_coefficient: float | None = None, contact_stiffness: float | None = None,
                 contact_damping: float = 0.0):
        for nm, v in (("bogie_mass", bogie_mass), ("bogie_Jx", bogie_Jx), ("bogie_Jy", bogie_Jy),
                      ("bogie_distance", bogie_distance)):
            if not v > 0:
                raise ValueError(f"{nm} must be > 0, got {v!r}")
        self.primary = [s if isinstance(s, BogieSpring) else BogieSpring(**s) for s in primary]
        self.secondary = [s if isinstance(s, BogieSpring) else BogieSpring(**s) for s in secondary]
        for kind, springs, least in (("primary", self.primary, 3), ("secondary", self.secondary, 2)):
            bad = [s.name for s in springs if s.bogie not in (1, 2)]
            if bad:
                raise ValueError(f"{kind} spring(s) {bad}: bogie must be 1 or 2")
            for b in (1, 2):
                if sum(s.bogie == b for s in springs) < least:
                    raise ValueError(f"bogie {b} needs at least {least} {kind} springs")
        self.carbody = carbody
        self.a_c = 0.5 * float(bogie_distance)
        self.bogie = (float(bogie_mass), float(bogie_Jx), float(bogie_Jy))
        self.wheelset = wheelset
        self.b = 0.5 * float(contact_spacing)
        self.contact_damping = float(contact_damping)
        if wheelset is None:
            self.axles = []
            self.wheel_forces = [f"force.primary.{s.name}" for s in self.primary]
            self.wheel_positions = {f"force.primary.{s.name}": (self._xb(s.bogie) + s.x, s.y)
                                    for s in self.primary}
            self.contact_stiffness = {}
            self._system = self._build({})
        else:
            xs = sorted({round(self._xb(s.bogie) + s.x, 9) for s in self.primary}, reverse=True)
            self.axles = [(str(i + 1), x) for i, x in enumerate(xs)]
            self.wheel_forces = [f"force.wheel.{a}{side}" for a, _ in self.axles for side in "LR"]
            self.wheel_positions = {f"force.wheel.{a}{side}": (x, self.b if side == "L" else -self.b)
                                    for a, x in self.axles for side in "LR"}
            if contact_stiffness is not None:
                self.contact_stiffness = dict.fromkeys(self.wheel_forces, float(contact_stiffness))
                self._system = self._build(self.contact_stiffness)
            else:
                if hertz_coefficient is None:
                    raise ValueError("with wheelsets give contact_stiffness [N/m] or hertz_coefficient")
                self.contact_stiffness, self._system = linearised_contacts(self._build, self.wheel_forces,
                                                                           float(hertz_coefficient))

    def _xb(self, bogie: int) -> float:
        return self.a_c if bogie == 1 else -self.a_c

    @classmethod
    def from_params(cls, pset, *, unsprung: bool | None = None) -> BogieVehicleVertical:
        """A vehicle from a ``bogie_vertical9`` parameter set (:mod:`raildyn.params.schemas.vertical004`).

        ``unsprung``: ``None`` uses the wheelsets if the set gives them, ``False`` builds the 9-DOF model of
        seed 004 regardless, ``True`` requires them."""
        from raildyn.models.body_params import body_from_params

        v = getattr(pset, "values", pset)

        def springs(lst):
            return [BogieSpring(s.name, s.bogie, s.x, s.y, s.k, s.c) for s in lst]

        kw = {}
        if unsprung and v.wheelset is None:
            raise ValueError(f"{getattr(pset, 'source', 'parameter set')}: unsprung=True needs the blocks "
                             "'wheelset' and 'contact'")
        if v.wheelset is not None and unsprung is not False:
            kw = dict(wheelset=(v.wheelset.mass, v.wheelset.roll_inertia), contact_spacing=v.contact_spacing,
                      hertz_coefficient=v.contact.hertz_coefficient or float(_hertz_G(v.contact.wheel_radius)),
                      contact_stiffness=v.contact.stiffness, contact_damping=v.contact.c)
        return cls(body_from_params(v.carbody, "carbody"), bogie_mass=v.bogie.mass, bogie_Jx=v.bogie.roll_inertia,
                   bogie_Jy=v.bogie.pitch_inertia, bogie_distance=v.bogie_distance, primary=springs(v.primary),
                   secondary=springs(v.secondary), **kw)

    def assembly(self, contact_k: dict) -> VerticalAssembly:
        asm = VerticalAssembly()
        asm.add_body("carbody", self.carbody)
        m, jx, jy = self.bogie
        for b in (1, 2):
            asm.add_body(f"bogie{b}", RigidBody(m, (self._xb(b), 0.0, 0.0), np.diag([jx, jy, jx + jy])))
        axle_of = {}
        for label, x in self.axles:
            ks = (contact_k[f"force.wheel.{label}L"], contact_k[f"force.wheel.{label}R"])
            add_wheelset(asm, f"ws{label}", x, self.wheelset[0], self.wheelset[1], half_gauge=self.b,
                         contact_k=ks, contact_c=self.contact_damping, label=label)
            axle_of[round(x, 9)] = f"ws{label}"
        for s in self.primary:
            xy = (self._xb(s.bogie) + s.x, s.y)
            if self.axles:
                asm.add_spring(f"primary.{s.name}", s.k, s.c, upper=(f"bogie{s.bogie}", xy),
                               lower=(axle_of[round(xy[0], 9)], xy))
            else:
                asm.add_spring(f"primary.{s.name}", s.k, s.c, upper=(f"bogie{s.bogie}", xy),
                               input=f"wheel.{s.name}", x_input=xy[0])
        for s in self.secondary:
            xy = (self._xb(s.bogie) + s.x, s.y)
            asm.add_spring(f"secondary.{s.name}", s.k, s.c, upper=("carbody", xy), lower=(f"bogie{s.bogie}", xy))
            asm.add_point(f"body.{s.name}", "carbody", xy)
        return asm

    def _build(self, contact_k: dict) -> LinearSystem:
        asm = self.assembly(contact_k)
        if self.axles:
            ys = [self.b if nm.endswith("L") else -self.b for nm in self.wheel_forces]
        else:
            ys = [s.y for s in self.primary]
        # the assembly's inputs follow the order of the springs: the wheel forces' order
        inputs = [w[len("force."):] if self.axles else f"wheel.{w.split('.')[-1]}" for w in self.wheel_forces]
        exc = track_excitations(inputs, ys)
        sys = asm.build(excitations=exc, name="BogieVehicleVertical")
        if list(sys.inputs) != inputs:
            raise RuntimeError(f"unexpected input order {sys.inputs} (expected {inputs})")
        return sys

    def linear_system(self, speed: float | None = None) -> LinearSystem:
        """The :class:`~raildyn.system.LinearSystem` (9 DOF, or 9 + 2 per axle with wheelsets); inputs at the
        wheels with their ``x`` (wheelbase delays at ``speed`` [m/s]); excitations ``track.vertical``,
        ``track.crosslevel``, ``rail.left``, ``rail.right``."""
        return replace(self._system, speed=speed)
