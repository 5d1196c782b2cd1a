"""Compiled track-frame kernels: the tabulated track layout at a distance ``s`` and the speed programme.

The track table ``T`` (:meth:`raildyn.track.layout.TrackTable.packed`) has rows 0 curvature [1/m], 1 cant angle
[rad], 2 heading theta [rad], 3 lateral position Phi [m] of the centreline (from the tangent's line), 4 lateral
alignment [m], 5 vertical level [m], 6 cross-level angle [rad], on a uniform grid ``s0 + i ds``. Every body of
an assembled vehicle follows its own frame on the centreline at its distance (small motions about it).
"""

from __future__ import annotations

import math

from raildyn.jit import njit

__all__ = ["interp_track", "phi_hermite", "dcant", "ddcant", "dkappa", "speed_at", "frame_at", "irregularity_at"]


@njit
def interp_track(T, s0, ds, s, row):
    x = (s - s0) / ds
    i = int(math.floor(x))
    n = T.shape[1]
    if i < 0:
        return T[row, 0]
    if i >= n - 1:
        return T[row, n - 1]
    f = x - i
    return T[row, i] * (1.0 - f) + T[row, i + 1] * f


@njit
def phi_hermite(T, s0, ds, s):
    """Phi(s) by cubic Hermite interpolation (values Phi, slopes theta): the chord offsets stay accurate."""
    x = (s - s0) / ds
    n = T.shape[1]
    i = int(math.floor(x))
    if i < 0:
        i = 0
    if i > n - 2:
        i = n - 2
    f = x - i
    p0, p1 = T[3, i], T[3, i + 1]
    m0, m1 = T[2, i] * ds, T[2, i + 1] * ds
    f2, f3 = f * f, f * f * f
    return (2 * f3 - 3 * f2 + 1) * p0 + (f3 - 2 * f2 + f) * m0 + (-2 * f3 + 3 * f2) * p1 + (f3 - f2) * m1


@njit
def dcant(T, s0, ds, s):
    """d(phi)/ds [rad/m] from the tabulated cant angle (central difference)."""
    return (interp_track(T, s0, ds, s + 0.5 * ds, 1) - interp_track(T, s0, ds, s - 0.5 * ds, 1)) / ds


@njit
def ddcant(T, s0, ds, s):
    """d^2(phi)/ds^2 [rad/m^2] from the tabulated cant angle (second difference over one table step: the kink
    of a linear cant ramp becomes a pulse of the right area, the jump of d(phi)/ds)."""
    return (interp_track(T, s0, ds, s + ds, 1) - 2.0 * interp_track(T, s0, ds, s, 1)
            + interp_track(T, s0, ds, s - ds, 1)) / (ds * ds)


@njit
def dkappa(T, s0, ds, s):
    return (interp_track(T, s0, ds, s + 0.5 * ds, 0) - interp_track(T, s0, ds, s - 0.5 * ds, 0)) / ds


@njit
def speed_at(tv, vv, t):
    """Piecewise-linear speed V(t) [m/s] and dV/dt."""
    n = tv.shape[0]
    if n == 1 or t <= tv[0]:
        return vv[0], 0.0
    if t >= tv[n - 1]:
        return vv[n - 1], 0.0
    for k in range(n - 1):
        if t < tv[k + 1]:
            a = (vv[k + 1] - vv[k]) / (tv[k + 1] - tv[k])
            return vv[k] + a * (t - tv[k]), a
    return vv[n - 1], 0.0



@njit
def _lin(T, row, i, f):
    """Row ``row`` of the table linearly interpolated in cell ``i`` at fraction ``f`` (no bounds check)."""
    return T[row, i] * (1.0 - f) + T[row, i + 1] * f


@njit
def _cells(T, s0, ds, s):
    """Cell and fraction of ``s`` and of ``s -+ ds / 2`` (the stencil of the central differences): ``(i, f, i_dn,
    i_up, g)`` with ``s - ds/2`` in cell ``i_dn`` and ``s + ds/2`` in cell ``i_up``, both at fraction ``g``; ``i = -1``
    if the stencil ``s - ds ... s + ds`` does not lie inside the table (the caller then takes the clamped path)."""
    x = (s - s0) / ds
    i = int(math.floor(x))
    if i < 1 or i > T.shape[1] - 3:
        return -1, 0.0, 0, 0, 0.0
    f = x - i
    if f >= 0.5:
        return i, f, i, i + 1, f - 0.5
    return i, f, i - 1, i, f + 0.5


@njit
def frame_at(T, s0, ds, s, V, Vdot, cant_acc, out):
    """The track frame at ``s`` [m] for speed ``V`` [m/s] and ``dV/dt``: fills ``out`` with curvature kappa
    [1/m], cant phi [rad], heading theta [rad], Phi [m], dphi/ds [rad/m], the cant acceleration
    ``phi'' = V^2 d2phi/ds2 + V' dphi/ds`` [rad/s^2] (times ``cant_acc``, 0 or 1) and dkappa/ds [1/m^2].

    The same values as :func:`interp_track`, :func:`phi_hermite`, :func:`dcant`, :func:`ddcant` and
    :func:`dkappa` at ``s`` (to rounding), with the table's cell found once for the whole stencil."""
    i, f, idn, iup, g = _cells(T, s0, ds, s)
    if i < 0:  # near an end of the table: the clamped interpolation of each function
        dph = dcant(T, s0, ds, s)
        out[0] = interp_track(T, s0, ds, s, 0)
        out[1] = interp_track(T, s0, ds, s, 1)
        out[2] = interp_track(T, s0, ds, s, 2)
        out[3] = phi_hermite(T, s0, ds, s)
        out[4] = dph
        out[5] = (V * V * ddcant(T, s0, ds, s) + Vdot * dph) * cant_acc
        out[6] = dkappa(T, s0, ds, s)
        return
    c = _lin(T, 1, i, f)
    dph = (_lin(T, 1, iup, g) - _lin(T, 1, idn, g)) / ds
    out[0] = _lin(T, 0, i, f)
    out[1] = c
    out[2] = _lin(T, 2, i, f)
    f2, f3 = f * f, f * f * f
    out[3] = ((2 * f3 - 3 * f2 + 1) * T[3, i] + (f3 - 2 * f2 + f) * T[2, i] * ds + (-2 * f3 + 3 * f2) * T[3, i + 1]
              + (f3 - f2) * T[2, i + 1] * ds)
    out[4] = dph
    if cant_acc != 0.0:
        dd = (_lin(T, 1, i + 1, f) - 2.0 * c + _lin(T, 1, i - 1, f)) / (ds * ds)
        out[5] = (V * V * dd + Vdot * dph) * cant_acc
    else:
        out[5] = 0.0
    out[6] = (_lin(T, 0, iup, g) - _lin(T, 0, idn, g)) / ds


@njit
def irregularity_at(T, s0, ds, s):
    """Lateral alignment [m], vertical level [m] and cross-level angle [rad] at ``s`` (rows 4, 5, 6, linear
    interpolation) and their slopes d/ds by the central difference over ``s -+ ds / 2`` (what the wheel-rail
    contact sees): ``(y, z, phi, dy/ds, dz/ds, dphi/ds)``; the same values as :func:`interp_track` (to rounding)."""
    i, f, idn, iup, g = _cells(T, s0, ds, s)
    if i < 0:
        h = 0.5 * ds
        return (interp_track(T, s0, ds, s, 4), interp_track(T, s0, ds, s, 5), interp_track(T, s0, ds, s, 6),
                (interp_track(T, s0, ds, s + h, 4) - interp_track(T, s0, ds, s - h, 4)) / ds,
                (interp_track(T, s0, ds, s + h, 5) - interp_track(T, s0, ds, s - h, 5)) / ds,
                (interp_track(T, s0, ds, s + h, 6) - interp_track(T, s0, ds, s - h, 6)) / ds)
    return (_lin(T, 4, i, f), _lin(T, 5, i, f), _lin(T, 6, i, f),
            (_lin(T, 4, iup, g) - _lin(T, 4, idn, g)) / ds, (_lin(T, 5, iup, g) - _lin(T, 5, idn, g)) / ds,
            (_lin(T, 6, iup, g) - _lin(T, 6, idn, g)) / ds)
