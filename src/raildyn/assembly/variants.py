"""Variants of a vehicle description, derived from it for comparisons (the description itself is not changed).

- :func:`wedges_as_dampers`: every friction wedge replaced by a linear spring-damper of the same stiffness
  with an equivalent viscous resistance (seed 000's model of the friction damper), so that the dry friction's
  effect can be told apart from the rest of the multibody model.
"""

from __future__ import annotations

__all__ = ["wedges_as_dampers"]


def wedges_as_dampers(description, damping: float, *, source: str | None = None):
    """The vehicle ``description`` (a ``vehicle`` ParameterSet, bundled name or path) with every
    ``friction_wedge`` connection replaced by a ``spring_damper`` along its axis: the same stiffness ``k``
    and the viscous resistance ``damping`` [N s/m] per wedge (seed 000: the friction damper as an equivalent
    viscous resistance k_i, 1-8 t s/m per spring set). Returns a new ParameterSet (units and provenance kept,
    the damping's provenance ``source``)."""
    import tomli_w

    from raildyn import params as _params

    p = _params.load(description) if not hasattr(description, "values") else description
    if p.schema != "vehicle":
        raise ValueError(f"{p.source}: wedges_as_dampers needs schema 'vehicle', got {p.schema!r}")
    if not damping >= 0:
        raise ValueError(f"wedges_as_dampers: damping must be >= 0 N s/m, got {damping!r}")
    raw = p.to_dict()
    src = source or "user: equivalent viscous resistance replacing the friction wedge"
    n = 0
    for c in raw.get("connections", []):
        if c.get("type") != "friction_wedge":
            continue
        axis = c.get("axis", "z")
        if isinstance(axis, dict):
            axis = axis["value"]
        j = "xyz".index(axis)
        zero_k = {"value": "0 N/m", "source": "derived: the wedge acts along its axis only"}
        zero_c = {"value": "0 N*s/m", "source": "derived: the wedge acts along its axis only"}
        k = [dict(zero_k) for _ in range(3)]
        cc = [dict(zero_c) for _ in range(3)]
        k[j] = c["k"]
        cc[j] = {"value": f"{float(damping)!r} N*s/m", "source": src}
        for key in ("axis", "mu", "v_eps", "k_stick", "lift_off", "lift_off_eps"):
            c.pop(key, None)
        c["type"] = "spring_damper"
        c["k"], c["c"] = k, cc
        n += 1
    if n == 0:
        raise ValueError(f"{p.source}: the vehicle has no friction_wedge connection to replace")
    return _params.loads(tomli_w.dumps(raw), source=f"{p.source} (wedges as dampers)", name=p.name)
