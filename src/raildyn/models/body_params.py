"""Rigid bodies from parameter blocks (:class:`raildyn.params.schemas.vertical004.BodySpec`).

A body block gives the mass, the centre of mass ``(e_x, e_y)`` from the geometric centre, and either the
moments ``roll_inertia``, ``pitch_inertia`` (Jx, Jy; with an optional deviation moment ``Dxy = integral x y dm``)
or a uniform box ``size``;
added masses (counterweights, payload) are combined with it by the parallel-axis theorem (seed 000, eqs. 1-5;
seed 004, Fig. 1: counterweights placed on the plate shift the centre of mass from C to T).
"""

from __future__ import annotations

import numpy as np

from raildyn.inertia import RigidBody, combine

__all__ = ["body_from_params"]


def body_from_params(spec, name: str = "") -> RigidBody:
    """The :class:`~raildyn.inertia.RigidBody` [kg, m, kg m^2] described by a ``BodySpec`` block.

    Inertia tensor of the base body about its centre of mass ``(e_x, e_y, 0)``:
    ``[[Jx, -Dxy, 0], [-Dxy, Jy, 0], [0, 0, Jz]]`` with ``Jx, Jy, Jz`` = ``roll_inertia``, ``pitch_inertia``,
    ``yaw_inertia`` (``Jz`` defaults to ``Jx + Jy``, a flat body; vertical models
    do not use it), or the uniform box ``m/12 (b^2 + c^2, a^2 + c^2, a^2 + b^2)`` with ``-Dxy`` off the
    diagonal. Each added mass is a point or a uniform block at ``(x, y, z)``; the result is
    :func:`raildyn.inertia.combine` of all of them.
    """
    cog = (spec.e_x, spec.e_y, 0.0)
    if spec.size is not None:
        base = RigidBody.box(spec.mass, spec.size, cog)
        J = base.inertia.copy()
    else:
        jx, jy, jz = spec.roll_inertia, spec.pitch_inertia, spec.yaw_inertia
        J = np.diag([jx, jy, jz if jz is not None else jx + jy])
    J[0, 1] = J[1, 0] = -spec.Dxy
    parts = [RigidBody(spec.mass, cog, J, name=name or "body")]
    for a in spec.added_masses:
        pos = (a.x, a.y, a.z)
        if a.size is not None:
            parts.append(RigidBody.box(a.mass, a.size, pos, name=a.name))
        else:
            parts.append(RigidBody.point(a.mass, pos, name=a.name))
    if len(parts) == 1:
        return parts[0]
    return combine(parts, name=name)
