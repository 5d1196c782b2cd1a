"""Rigid plate on N vertical spring-dampers (seed 004, Figs. 1 and 5; seed 000's wagon body on four sets)."""

from __future__ import annotations

from dataclasses import dataclass

from raildyn.inertia import RigidBody
from raildyn.models.vertical import VerticalAssembly
from raildyn.system import LinearSystem

__all__ = ["Support", "RigidPlate"]


@dataclass(frozen=True)
class Support:
    """A vertical spring-damper to the ground at ``(x, y)`` [m] (same frame as the body's centre of mass),
    stiffness ``k`` [N/m], damping ``c`` [N s/m]; its base is the kinematic input ``support.<name>``."""

    x: float
    y: float
    k: float
    c: float = 0.0
    name: str = ""


class RigidPlate:
    """A rigid body with 3 DOF (``plate.z``, ``plate.phi_x``, ``plate.phi_y``) about its centre of mass on
    vertical spring-dampers at arbitrary points (seed 004, eqs. 2 and 8).

    The eccentricity of the centre of mass from the supports' centre and the deviation moment ``D_xy`` of
    ``body`` couple the three motions; a symmetric plate (centre of mass at the supports' centroid, symmetric
    supports, ``D_xy = 0``) decouples exactly.

    Parameters
    ----------
    body : RigidBody
    supports : list of Support
        Unnamed supports are called A, B, C, D, ... in the order given.
    name : str
        Prefix of the DOF names (default ``"plate"``).
    """

    def __init__(self, body: RigidBody, supports, name: str = "plate", points: dict | None = None):
        if len(supports) < 3:
            raise ValueError(f"a plate needs at least 3 supports to be held, got {len(supports)}")
        self.body = body
        self.name = name
        letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
        self.supports = [s if s.name else Support(s.x, s.y, s.k, s.c, letters[i]) for i, s in enumerate(supports)]
        # points 1..N above the supports unless given
        self.points = points if points is not None else {
            str(i + 1): (s.x, s.y) for i, s in enumerate(self.supports)}

    @classmethod
    def from_params(cls, pset, name: str = "plate") -> RigidPlate:
        """A plate from a ``rigid_plate`` parameter set (:mod:`raildyn.params.schemas.vertical004`): the body
        block (mass, roll_inertia / pitch_inertia or box size, e_x, e_y, D_xy, added counterweights) and the
        supports A, B, C, ... with their x, y [m], k [N/m], c [N s/m]."""
        from raildyn.models.body_params import body_from_params

        v = getattr(pset, "values", pset)
        body = body_from_params(v.body, name)
        supports = [Support(s.x, s.y, s.k, s.c, s.name) for s in v.supports]
        return cls(body, supports, name=name)

    def assembly(self) -> VerticalAssembly:
        a = VerticalAssembly()
        a.add_body(self.name, self.body)
        for s in self.supports:
            a.add_spring(s.name, s.k, s.c, upper=(self.name, (s.x, s.y)), input=f"support.{s.name}")
        for p, xy in self.points.items():
            a.add_point(p, self.name, xy)
        return a

    def linear_system(self) -> LinearSystem:
        """Mass, damping and stiffness matrices with inputs ``support.<name>`` and outputs
        ``force.<name>`` (support force, dynamic part; static part from gravity), ``deflection.<name>``
        and ``point.<i>`` (vertical displacement of point i)."""
        # all supports dropped together: the "all" excitation (no delays: a plate does not run)
        sys = self.assembly().build(name=f"RigidPlate({self.name})")
        from dataclasses import replace

        import numpy as np

        return replace(sys, excitations={"all": np.ones(sys.m)})
