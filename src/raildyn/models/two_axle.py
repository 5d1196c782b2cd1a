"""Two-axle vehicle in vertical motion: an asymmetric carbody on four corner suspensions, two unsprung
wheelsets on linearised Hertz contacts (seed 004, Fig. 5 and eq. 8).

Degrees of freedom (7): ``carbody.z``, ``carbody.phi_x``, ``carbody.phi_y`` about the carbody's centre of mass
``(e_x, e_y)``; ``ws1.z``, ``ws1.phi_x`` (leading axle at ``x = +a``), ``ws2.z``, ``ws2.phi_x`` (``x = -a``).
A corner suspension ``1L`` joins the carbody and wheelset 1 at ``(a, +b_s)``; the contacts sit at
``(+/-a, +/-b)``. The equations of motion follow from Lagrange's equations with the vertical displacement of a
point ``z_P = z + y phi_x - x phi_y`` (seed 004, eq. 1, and :mod:`raildyn.models.vertical`); the carbody mass
matrix carries ``-D_xy`` between roll and pitch (seed 004, eq. 8).

Outputs: ``force.wheel.<1L|1R|2L|2R>`` (wheel-rail force, compressive; static part from gravity),
``force.susp.<corner>``, ``deflection.*``, ``point.body.<corner>`` (carbody floor above each corner).
"""

from __future__ import annotations

from dataclasses import replace

from raildyn.contact.hertz import hertz_coefficient as _hertz_G
from raildyn.inertia import RigidBody
from raildyn.models.vertical import VerticalAssembly
from raildyn.models.wheels import add_wheelset, linearised_contacts, track_excitations
from raildyn.system import LinearSystem

__all__ = ["TwoAxleVehicle"]

CORNERS = ("1L", "1R", "2L", "2R")


class TwoAxleVehicle:
    """Two-axle vehicle with unsprung masses (seed 004, Fig. 5).

    Parameters
    ----------
    carbody : RigidBody
        Sprung mass [kg], centre of mass ``(e_x, e_y, .)`` [m] from the geometric centre, inertia [kg m^2]
        about it (``-D_xy`` off the diagonal couples roll and pitch).
    wheelset_mass : float
        Unsprung mass of one wheelset [kg].
    wheelset_Jx : float
        Roll inertia of one wheelset [kg m^2].
    wheelbase : float
        Axle distance ``2a`` [m].
    spring_spacing : float
        Lateral distance ``2b_s`` between left and right suspension [m].
    suspension : dict
        ``{"1L": (k [N/m], c [N s/m]), "1R": ..., "2L": ..., "2R": ...}``.
    contact_spacing : float
        Lateral distance ``2b`` between the wheel-rail contact points [m] (1.5 m on standard gauge).
    contact_stiffness : float or dict, optional
        Contact stiffness [N/m] (one value or per wheel ``"1L"`` ...); by default Hertz contact linearised at
        each wheel's static load with ``hertz_coefficient``.
    hertz_coefficient : float, optional
        ``G`` [m/N^(2/3)] of ``delta = G N^(2/3)`` (see :mod:`raildyn.contact.hertz`).
    contact_damping : float
        Damping of each contact [N s/m].
    """

    def __init__(self, carbody: RigidBody, *, wheelset_mass: float, wheelset_Jx: float, wheelbase: float,
                 spring_spacing: float, suspension: dict, contact_spacing: float = 1.5, contact_stiffness=None,
                 hertz_coefficient: float | None = None, contact_damping: float = 0.0):
        missing = [c for c in CORNERS if c not in suspension]
        extra = [c for c in suspension if c not in CORNERS]
        if missing or extra:
            raise ValueError(f"suspension needs exactly the corners {', '.join(CORNERS)}; "
                             f"missing: {missing or 'none'}, unknown: {extra or 'none'}")
        for nm, v in (("wheelset_mass", wheelset_mass), ("wheelset_Jx", wheelset_Jx), ("wheelbase", wheelbase),
                      ("spring_spacing", spring_spacing), ("contact_spacing", contact_spacing)):
            if not v > 0:
                raise ValueError(f"{nm} must be > 0, got {v!r}")
        if contact_stiffness is None and hertz_coefficient is None:
            raise ValueError("give contact_stiffness [N/m] or hertz_coefficient [m/N^(2/3)]")
        self.carbody = carbody
        self.wheelset_mass = float(wheelset_mass)
        self.wheelset_Jx = float(wheelset_Jx)
        self.a = 0.5 * float(wheelbase)
        self.b_s = 0.5 * float(spring_spacing)
        self.b = 0.5 * float(contact_spacing)
        self.suspension = {c: (float(suspension[c][0]), float(suspension[c][1])) for c in CORNERS}
        self.contact_damping = float(contact_damping)
        self.wheel_forces = [f"force.wheel.{c}" for c in CORNERS]
        self.wheel_positions = {f"force.wheel.{c}": self._xy(c, self.b) for c in CORNERS}
        if contact_stiffness is not None:
            ks = contact_stiffness if isinstance(contact_stiffness, dict) else dict.fromkeys(CORNERS,
                                                                                              contact_stiffness)
            self.contact_stiffness = {f"force.wheel.{c}": float(ks[c]) for c in CORNERS}
            self._system = self._build(self.contact_stiffness)
        else:
            self.contact_stiffness, self._system = linearised_contacts(self._build, self.wheel_forces,
                                                                       float(hertz_coefficient))

    def _xy(self, corner: str, half: float):
        return (self.a if corner[0] == "1" else -self.a, half if corner[1] == "L" else -half)

    @classmethod
    def from_params(cls, pset) -> TwoAxleVehicle:
        """A vehicle from a ``two_axle_vertical`` parameter set (:mod:`raildyn.params.schemas.vertical004`)."""
        from raildyn.models.body_params import body_from_params

        v = getattr(pset, "values", pset)
        G = v.contact.hertz_coefficient or float(_hertz_G(v.contact.wheel_radius))
        return cls(body_from_params(v.carbody, "carbody"), wheelset_mass=v.wheelset.mass,
                   wheelset_Jx=v.wheelset.roll_inertia, wheelbase=v.wheelbase, spring_spacing=v.spring_spacing,
                   suspension={c.name: (c.k, c.c) for c in v.suspension}, contact_spacing=v.contact_spacing,
                   contact_stiffness=v.contact.stiffness, hertz_coefficient=G, contact_damping=v.contact.c)

    def assembly(self, contact_k: dict) -> VerticalAssembly:
        asm = VerticalAssembly()
        asm.add_body("carbody", self.carbody)
        for axle, x in (("1", self.a), ("2", -self.a)):
            ks = (contact_k[f"force.wheel.{axle}L"], contact_k[f"force.wheel.{axle}R"])
            add_wheelset(asm, f"ws{axle}", x, self.wheelset_mass, self.wheelset_Jx, half_gauge=self.b,
                         contact_k=ks, contact_c=self.contact_damping, label=axle)
        for c in CORNERS:
            k, cc = self.suspension[c]
            xy = self._xy(c, self.b_s)
            asm.add_spring(f"susp.{c}", k, cc, upper=("carbody", xy), lower=(f"ws{c[0]}", xy))
            asm.add_point(f"body.{c}", "carbody", xy)
        return asm

    def _build(self, contact_k: dict) -> LinearSystem:
        asm = self.assembly(contact_k)
        inputs = [f"wheel.{c}" for c in CORNERS]
        exc = track_excitations(inputs, [self._xy(c, self.b)[1] for c in CORNERS])
        sys = asm.build(excitations=exc, name="TwoAxleVehicle")
        if list(sys.inputs) != inputs:  # the assembly orders inputs as the springs were added
            raise RuntimeError(f"unexpected input order {sys.inputs}")
        return sys

    def linear_system(self, speed: float | None = None) -> LinearSystem:
        """The 7-DOF :class:`~raildyn.system.LinearSystem`; inputs ``wheel.1L`` ... at ``x = +/-a`` (wheelbase
        delays at ``speed`` [m/s]), excitations ``track.vertical``, ``track.crosslevel`` (``+/-b`` per rad),
        ``rail.left``, ``rail.right``."""
        return replace(self._system, speed=speed)
