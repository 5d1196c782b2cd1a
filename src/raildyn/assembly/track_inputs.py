"""Track inputs for the linearisation of an assembled vehicle, so that its LinearSystem can be driven by track
spectra (:func:`raildyn.analysis.random_response`) and track histories (:func:`raildyn.analysis.time.
time_response`).

:meth:`raildyn.assembly.AssembledVehicle.linear_system` gives ``M q'' + C q' + K q = 0`` on ideal tangent track.
The track irregularities enter the compiled right-hand side only through the wheel-rail contact, as the
irregularity ``zeta`` under each wheelset and its rate ``zeta' = V dzeta/ds`` (:mod:`raildyn.assembly.rhs`). Per
wheelset ``j`` and irregularity kind the input columns are

    Ku[:, j] = M d(q'')/d(zeta_j),      Cu[:, j] = M d(q'')/d(zeta_j'),

so that ``M q'' + C q' + K q = Ku u + Cu u'`` with ``u_j = zeta(s + x_j)``. :func:`track_inputs` obtains them by
central differences of the right-hand side at the linearisation point on a finely tabulated track whose
irregularity is perturbed only near wheelset ``j``: a plateau ``+-delta`` (``zeta_j = +-delta``, no slope under
the wheelset) for ``Ku``, a ramp ``+-delta (s - s_j)`` (``zeta_j = 0``, ``zeta_j' = +-V delta``) for ``Cu``.
They are therefore what the nonlinear model does with the irregularities, whatever its contact kinematics.

:func:`equivalent_alignment_inputs` gives the alignment input of the linear equivalent contact of
:mod:`raildyn.assembly.linear_contact` (seed 003, eqs. 7-8): the contact forces depend on the wheelset's
lateral displacement relative to the rails ``y - zeta``, so ``Ku`` is the contact stiffness column of ``y``; of
the lateral creepage ``(phi y' - kappa zeta') / V - psi`` the rigid-body part ``y' / V - psi`` is absolute (the
rail material does not move, and the yaw ``psi`` is measured from the track centre line) and only the
contact-angle part ``(phi - 1)(y' - zeta') / V`` is relative: ``kappa = phi - 1`` (``alignment_creep =
"printed"``, seed 003's printed ``lambda``). ``alignment_creep = "relative"`` (``kappa = phi``) takes the whole
lateral velocity relative to the rails with the yaw still from the centre line; it puts a lateral creep force
``2 f22 dzeta/ds`` on a wheelset that rolls exactly along skewed rails (``y = zeta``, ``psi = dzeta/ds``) and is
kept to reproduce a model that does so.
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["track_inputs", "equivalent_alignment_inputs", "with_track_inputs", "lateral_point_output", "KINDS"]

#: irregularity kinds and their row in the packed track table (:meth:`raildyn.track.layout.TrackTable.packed`)
KINDS = {"alignment": 4, "vertical": 5, "crosslevel": 6}


def _check_kind(kind):
    if kind not in KINDS:
        raise ValueError(f"track input kind must be one of {sorted(KINDS)}, got {kind!r}")


def track_inputs(model, speed: float, kind: str = "alignment", x0=None, *, delta: float = 1e-6,
                 ds: float = 0.01, half: float = 0.05):
    """``(Ku, Cu)`` (n_positions, n_wheelsets) of the irregularity ``kind`` under each wheelset, from central
    differences of the compiled right-hand side (module docstring) at ``speed`` [m/s] about ``x0`` (as
    :meth:`~raildyn.assembly.AssembledVehicle.linear_system`: None / ``"static"``, ``"running"`` or a state).

    ``delta`` [m or rad]: size of the perturbation; ``ds`` [m]: step of the track table; ``half`` [m]: half
    length of the perturbed stretch around each wheelset (must not reach the next wheelset)."""
    from raildyn.assembly import rhs as R
    from raildyn.track.layout import TrackLayout

    _check_kind(kind)
    V = float(speed)
    if not (V > 0 and np.isfinite(V)):
        raise ValueError(f"track_inputs: speed must be a finite number > 0 m/s, got {speed!r}")
    x = np.asarray(model._linearisation_point(V, x0), float)
    nb = len(model.bodies)
    npos = 5 * nb
    nw = model.WI.shape[0]
    xw = np.array([float(model.B[int(model.WI[w, 0]), R.B_X]) for w in range(nw)])
    gaps = np.diff(np.sort(xw))
    if len(gaps) and half >= 0.5 * gaps.min():
        raise ValueError(f"track_inputs: half = {half} m reaches the next wheelset (closest wheelsets "
                         f"{gaps.min():g} m apart); use half < {0.5 * gaps.min():g} m")
    if not 2 * ds < half:
        raise ValueError(f"track_inputs: the table step ds = {ds} m must be below half / 2 = {half / 2} m")
    s_pos = float(x[-1])
    lo, hi = model.track_extent()
    lay = TrackLayout().tangent(max(s_pos, 0.0) + hi - min(lo, 0.0) + 200.0)
    base = lay.tabulate(ds=ds, s_min=s_pos + min(lo, 0.0) - 20.0, s_max=s_pos + max(hi, 0.0) + 20.0)
    row = KINDS[kind]
    M = model.mass_matrix()
    d = np.zeros(model.diag_size)

    def accel(T):
        args = model.rhs_args(base, [0.0], [V])
        args = (T,) + args[1:]
        out = np.zeros(len(x))
        R.rhs(0.0, x.copy(), args, out, d)
        return out[npos:]

    Ku = np.zeros((npos, nw))
    Cu = np.zeros((npos, nw))
    P0 = base.packed()
    for w in range(nw):
        sj = s_pos + xw[w]
        near = np.abs(base.s - sj) < half
        cols = []
        for shape in (np.ones(int(near.sum())), base.s[near] - sj):
            f = []
            for sgn in (1.0, -1.0):
                T = P0.copy()
                T[row, near] = sgn * delta * shape
                f.append(accel(T))
            cols.append(0.5 * (f[0] - f[1]))
        for c in cols:
            if np.any(np.abs(c[npos:]) > 1e-9 * max(np.abs(c[:npos]).max(), 1e-300)):
                raise RuntimeError(f"track_inputs: the {kind} under {model.bodies[int(model.WI[w, 0])]} changes "
                                   "the rate of an internal element state; the LinearSystem has no input for it")
        Ku[:, w] = M @ cols[0][:npos] / delta
        Cu[:, w] = M @ cols[1][:npos] / (delta * V)
    return Ku, Cu


def equivalent_alignment_inputs(model, contact, speed: float, alignment_creep: str = "printed"):
    """``(Ku, Cu)`` (n_positions, n_wheelsets) of the track alignment under each wheelset for the equivalent
    contact ``contact`` (:class:`~raildyn.assembly.linear_contact.EquivalentContact`) at ``speed`` [m/s]:
    ``Ku`` the contact stiffness column of each wheelset's ``y``, ``Cu`` its damping column with the lateral
    creep term ``2 kappa f22 / V``, ``kappa = phi - 1`` (``"printed"``, seed 003 eq. 7) or ``phi``
    (``"relative"``); module docstring."""
    from raildyn.assembly.linear_contact import equivalent_contact_matrices

    if alignment_creep not in ("printed", "relative"):
        raise ValueError(f"alignment_creep must be 'printed' (kappa = phi - 1, seed 003 eq. 7) or 'relative' "
                         f"(kappa = phi), got {alignment_creep!r}")
    V = float(speed)
    Kc, Cc = equivalent_contact_matrices(model, contact, V)
    nw = model.WI.shape[0]
    Ku = np.zeros((Kc.shape[0], nw))
    Cu = np.zeros_like(Ku)
    phi = contact.lateral_creep_factor
    kappa = phi - 1.0 if alignment_creep == "printed" else phi
    for w in range(nw):
        y = 5 * int(model.WI[w, 0])
        Ku[:, w] = Kc[:, y]
        Cu[:, w] = Cc[:, y]
        Cu[y, w] = 2 * kappa * contact.f22 / V
    return Ku, Cu


def lateral_point_output(system, body: str, x: float, z: float):
    """The :class:`~raildyn.system.Output` of the lateral displacement [m] of the point ``x`` [m] ahead of and
    ``z`` [m] above the centre of mass of ``body`` (small rotations): ``y + x psi - z phi_x``."""
    from raildyn.system import Output

    n, m = len(system.dofs), len(system.inputs)
    dq = np.zeros(n)
    for c, k in (("y", 1.0), ("psi", x), ("phi_x", -z)):
        name = f"{body}.{c}"
        if name not in system.dofs:
            raise KeyError(f"lateral_point_output: the system has no DOF {name!r}")
        dq[system.dofs.index(name)] = k
    return Output(dq, np.zeros(n), np.zeros(m), np.zeros(m), "m",
                  f"lateral displacement of {body} at x = {x:g} m, z = {z:g} m")


def with_track_inputs(model, speed: float, *, contact="tables", kinds=("alignment",), x0=None,
                      alignment_creep: str = "printed", points=None, system=None):
    """The LinearSystem of ``model`` at ``speed`` [m/s] (:meth:`~raildyn.assembly.AssembledVehicle.
    linear_system` with ``contact`` and ``x0``, or ``system`` if given) with track inputs ``"<kind>.<j>"`` per
    wheelset ``j = 1 ..`` at the wheelsets' positions and the excitations ``"track.<kind>"`` (every wheelset,
    weight 1, delayed by its position): from :func:`track_inputs` for ``contact="tables"``, from
    :func:`equivalent_alignment_inputs` (``alignment`` only, with ``alignment_creep``) for an
    EquivalentContact. ``points``: optional ``{output name: (body, x, z)}`` lateral point outputs
    (:func:`lateral_point_output`); they replace the system's own outputs. ``x0 = "running"`` is simulated
    once for the system and its inputs."""
    tab = isinstance(contact, str) and contact == "tables"
    for k in kinds:
        _check_kind(k)
        if not tab and k != "alignment":
            raise ValueError(f"with_track_inputs: the equivalent contact has an alignment input only, got {k!r}")
    if isinstance(x0, str):
        x0 = model._linearisation_point(speed, x0)
    if system is None:
        system = model.linear_system(speed, x0=x0, contact=contact)
    Ku, Cu, names, pos = [], [], [], []
    ws = model.wheelset_positions()
    for k in kinds:
        ku, cu = track_inputs(model, speed, k, x0) if tab else equivalent_alignment_inputs(model, contact, speed,
                                                                                        alignment_creep)
        Ku.append(ku)
        Cu.append(cu)
        names += [f"{k}.{j + 1}" for j in range(ku.shape[1])]
        pos += list(ws.values())
    n = len(system.dofs)
    Ku = np.hstack(Ku)
    Cu = np.hstack(Cu)
    if Ku.shape[0] != n:  # internal states: no track input on their rows
        raise ValueError(f"with_track_inputs: {Ku.shape[0]} position rows, the system has {n} DOFs")
    nw = len(ws)
    exc = {}
    for i, k in enumerate(kinds):
        wgt = np.zeros(len(names))
        wgt[i * nw:(i + 1) * nw] = 1.0
        exc[f"track.{k}"] = wgt
    sys = dataclasses.replace(system, Ku=Ku, Cu=Cu, inputs=tuple(names), input_positions=np.array(pos),
                              excitations=exc, outputs={})
    outs = {}
    for name, (body, x, z) in (points or {}).items():
        outs[name] = lateral_point_output(sys, body, x, z)
    return dataclasses.replace(sys, outputs=outs)
