"""The one compiled right-hand side of every assembled vehicle: it interprets the body, element and wheelset
tables of :mod:`raildyn.assembly.tables`.

State vector (``n = 10 nb + n_internal + 1``): positions of every body (5 per body, in the order of
:data:`COORDS`: ``y``, ``z``, ``phi_x``, ``phi_y``, ``psi``), their velocities, the internal states of the
elements (leaf-spring forces, friction elements, damper elongations, buffer compressions), and the travelled
distance ``s`` of the vehicle's reference point (``ds/dt = V(t)``).

Kinematics (seed 002, sec. 2; small motions about a frame following the track): body ``k`` moves about the track
frame at ``s_k = s + x_k`` (curvature kappa, cant phi, heading theta, lateral position Phi). A point
``p = (p_x, p_y, p_z)`` of body ``k`` (relative to its centre of mass, ``h_k`` the height of the centre above
the rail plane) expressed in the reference frame at ``s_r`` of an element::

    psi_t = psi_k + theta_k - theta_r,   d_phi = phi_k - phi_r
    X = (s_k + p_x - s_r) + phi_y p_z - psi_k p_y - (theta_k - theta_r) (c_k + p_y)
    Y = Phi_k - Phi_r - (s_k - s_r) theta_r + c_k + y_k + psi_t p_x - phi_x p_z + p_y + (h_k + p_z) d_phi
    Z = z_k + phi_x p_y - phi_y p_x - (c_k + p_y) d_phi + (h_k + p_z)

(``c_k`` the lateral position of the body's centre of mass in the vehicle, 0 on the centre line; the body
turns about its centre of mass, the frames about the track's centre line; the roll acceleration of the frame
adds ``m c_k phi''`` to the vertical force)

(the frame at ``s`` rolls by ``-phi`` about its x axis, as in the equations of motion below: positive cant
raises the right rail, so frame ``k`` seen from frame ``r`` is rolled by ``-d_phi``; the roll of the point in
frame ``r`` is ``phi_x - d_phi``)

(a wheelset's ``phi_y`` is its spin perturbation: it does not move the axle boxes) and the time derivatives
with ``d(Phi)/dt = V theta``, ``d(theta)/dt = V kappa``, ``d(phi)/dt = V dphi/ds``. An element's deflection is
``P_a - P_b`` in the frame of its end ``b`` (or, for a track anchor and for buffers, the frame at that end's
point); its force acts on ``a`` at ``p_a`` and the opposite force on ``b`` at ``p_b``, giving the generalised
forces ``F_y``, ``F_z``, ``M_x = p_y F_z - p_z F_y``, ``M_y = p_z F_x - p_x F_z``, ``M_z = p_x F_y - p_y F_x``
with the arm ``p`` turned with the body (``p + theta x p``, theta the body's own angles about its own frame), so
that preloaded springs give their geometric stiffness (``m g h`` of a body on springs ``h`` below it).

Equations of motion of body ``k`` (frame accelerations as inertial terms)::

    m (y'' + V^2 kappa cos(phi) + h phi'') = F_y + m g sin(phi)
    m (z'' + V^2 kappa sin(phi))         = F_z - m g cos(phi)
    I (phi_x'', phi_y'', psi'')          = M + I (phi'', 0, -d(V kappa)/dt)  [+ gyroscopic terms of a wheelset]

with the gyroscopic moments ``-I_spin Omega (phi_x' - phi')`` about z and ``I_spin Omega (psi' + V kappa)``
about x and the spin ``I_spin phi_y'' = M_y - I_spin dOmega/dt`` of a wheelset (``Omega = V / r0``).
"""

from __future__ import annotations

import math

import numpy as np

from raildyn.contact.wheelset_contact import wheelset_contact
from raildyn.elements.axle_guard import dead_band_force
from raildyn.elements.buffers import buffer_state_rate, polynomial_force, smoothed_coulomb
from raildyn.elements.friction_wedge import (
    lift_off_stick_rate,
    lift_off_wedge_force,
    unilateral_spring_force,
    wedge_force,
    wedge_stick_rate,
)
from raildyn.elements.leaf_spring import leaf_spring_rate
from raildyn.elements.uic_link import friction_rate
from raildyn.jit import njit
from raildyn.track.kernels import frame_at, irregularity_at, speed_at

__all__ = ["rhs", "COORDS", "ELEMENT_TYPES"]

#: coordinates of every body, in state order
COORDS = ("y", "z", "phi_x", "phi_y", "psi")

# body table columns
(B_MASS, B_H, B_X, B_WS, B_R0, B_ISPIN) = range(6)
B_I = 6  # 9 values: inertia tensor about the centre of mass (row-major, axes x, y, z)
B_IINV = 15  # 9 values: its inverse
B_Y = 24  # lateral position of the centre of mass in the vehicle (0 for a body on the centre line)
NBCOL = 25

# element integer table columns
(E_TYPE, E_A, E_B, E_AXIS, E_PAR, E_STATE, E_REF, E_DIAG, E_FRAME, E_PAIR) = range(10)
NECOL = 10
# element geometry columns: point on a, point on b (relative to the centres of mass; track: absolute)
(G_XA, G_YA, G_ZA, G_XB, G_YB, G_ZB) = range(6)

#: element type codes
ELEMENT_TYPES = {"spring": 0, "damper_series": 1, "bump_stop": 2, "friction": 3, "leaf_spring": 4,
                 "uic_link": 5, "buffers": 6, "draw_gear": 7, "friction_wedge": 8}
T_SPRING, T_DAMPER, T_BUMP, T_FRICTION, T_LEAF, T_LINK, T_BUFFERS, T_DRAW, T_WEDGE = range(9)

# global parameters
(GL_G, GL_VFLOOR, GL_CANTACC, GL_BWN, GL_EPS) = range(5)
NGL = 5

# wheelset integer table: body, contact table, diagnostics offset
(W_BODY, W_TABLE, W_DIAG) = range(3)


@njit
def _point(x, npos, B, b, px, py, pz, frb, sb, frr, sr, V, out):
    """Position (X, Y, Z), velocity and total angles (roll, pitch, yaw) with rates of point ``p`` of body ``b``
    in the frame ``frr`` at ``sr`` (see the module docstring). Fills ``out`` (12 values)."""
    q = 5 * b
    v = npos + 5 * b
    y, z, rx, ry, rz = x[q], x[q + 1], x[q + 2], x[q + 3], x[q + 4]
    vy, vz, vrx, vry, vrz = x[v], x[v + 1], x[v + 2], x[v + 3], x[v + 4]
    if B[b, B_WS] > 0.0:
        ry = 0.0
        vry = 0.0
    dph = frb[1] - frr[1]
    ddph = V * (frb[4] - frr[4])
    psi_t = rz + frb[2] - frr[2]
    dpsi_t = vrz + V * (frb[0] - frr[0])
    h_abs = B[b, B_H] + pz
    y_abs = B[b, B_Y] + py  # the frames turn the point about the centre line, the body about its centre of mass
    a = sb - sr
    out[0] = (a + px) + ry * pz - rz * py - (frb[2] - frr[2]) * y_abs
    out[1] = frb[3] - frr[3] - a * frr[2] + B[b, B_Y] + y + psi_t * px - rx * pz + py + h_abs * dph
    out[2] = z + rx * py - ry * px - y_abs * dph + h_abs
    out[3] = vry * pz - vrz * py - V * (frb[0] - frr[0]) * y_abs
    out[4] = V * (frb[2] - frr[2]) - V * a * frr[0] + vy + dpsi_t * px - vrx * pz + h_abs * ddph
    out[5] = vz + vrx * py - vry * px - y_abs * ddph
    out[6] = rx - dph
    out[7] = ry
    out[8] = psi_t
    out[9] = vrx - ddph
    out[10] = vry
    out[11] = dpsi_t


@njit
def _anchor(px, py, pz, frr, out):
    """A point fixed in the track frame at the reference frame's own distance (a track anchor)."""
    out[0] = 0.0
    out[1] = py
    out[2] = pz
    for k in range(3, 12):
        out[k] = 0.0


@njit
def _apply(GF, B, b, px, py, pz, fx, fy, fz):
    """Add the force (fx, fy, fz) [N] at point p of body b to its generalised forces."""
    if b < 0:
        return
    GF[b, 0] += fy
    GF[b, 1] += fz
    GF[b, 2] += py * fz - pz * fy
    if B[b, B_WS] == 0.0:
        GF[b, 3] += pz * fx - px * fz
    GF[b, 4] += px * fy - py * fx


@njit
def _apply_rotated(GF, B, b, px, py, pz, rx, ry, rz, fx, fy, fz):
    """Add the force (fx, fy, fz) [N] at point p of body b, whose arm has turned with the body by its own angles
    (rx, ry, rz) [rad] (relative to the body's own track frame; the headings and cants of the frames themselves
    do not turn the arm): the moment is ``(p + theta x p) x F``. At a preloaded element this is the geometric
    stiffness of the preload (e.g. a carbody on vertical springs ``h`` below its centre of mass:
    ``M_x = m g h phi_x``, the term ``-m_c g h_c phi_c`` of seed 003, eq. 2). A wheelset's ``ry`` is its spin
    perturbation and does not turn its arms (pass 0)."""
    _apply(GF, B, b, px + ry * pz - rz * py, py + rz * px - rx * pz, pz + rx * py - ry * px, fx, fy, fz)


@njit
def _apply_moment(GF, B, b, mx, my, mz):
    if b < 0:
        return
    GF[b, 2] += mx
    if B[b, B_WS] == 0.0:
        GF[b, 3] += my
    GF[b, 4] += mz


@njit
def _curve_velocity(EP, p, n, F):
    """Damper velocity [m/s] at the force F [N] from a monotonic force-velocity curve (v at EP[p:p+n], F at
    EP[p+n:p+2n]) by linear interpolation, extrapolated with the end slopes."""
    if F <= EP[p + n]:
        i = 0
    elif F >= EP[p + 2 * n - 1]:
        i = n - 2
    else:
        i = 0
        while i < n - 2 and F > EP[p + n + i + 1]:
            i += 1
    F0, F1 = EP[p + n + i], EP[p + n + i + 1]
    v0, v1 = EP[p + i], EP[p + i + 1]
    return v0 + (v1 - v0) * (F - F0) / (F1 - F0)


@njit(cache=True)
def rhs(t, x, args, dx, diag):
    """Right-hand side of an assembled vehicle: fills ``dx`` and the diagnostics ``diag``; returns a status
    (0 ok; 1000 + wheelset index: that wheelset left its contact table). ``args``: :meth:`AssembledVehicle.
    rhs_args` (track table, speed programme, body, element and wheelset tables, contact tables, globals)."""
    (T, s0, dsT, tv, vv, B, EI, EG, EP, WI, WC, G, K, y0g, dyg, GL, PI) = args
    n = x.shape[0]
    nb = B.shape[0]
    npos = 5 * nb
    V, Vdot = speed_at(tv, vv, t)
    Vc = max(V, GL[GL_VFLOOR])
    s = x[n - 1]
    dx[n - 1] = V
    cant_acc = GL[GL_CANTACC]
    g = GL[GL_G]
    fr = np.empty((nb, 7))
    for b in range(nb):
        frame_at(T, s0, dsT, s + B[b, B_X], V, Vdot, cant_acc, fr[b])
    GF = np.zeros((nb, 5))
    # gravity and the accelerations of the frames
    for b in range(nb):
        m = B[b, B_MASS]
        kap, phi, ddphi = fr[b, 0], fr[b, 1], fr[b, 5]
        yawacc = Vdot * kap + V * V * fr[b, 6]
        GF[b, 0] += m * g * math.sin(phi) - m * V * V * kap * math.cos(phi) - m * B[b, B_H] * ddphi
        GF[b, 1] += -m * g * math.cos(phi) - m * V * V * kap * math.sin(phi) + m * B[b, B_Y] * ddphi
        for r in range(3):
            GF[b, 2 + r] += B[b, B_I + 3 * r] * ddphi - B[b, B_I + 3 * r + 2] * yawacc
        if B[b, B_WS] > 0.0:
            Isp = B[b, B_ISPIN]
            r0 = B[b, B_R0]
            Om = V / r0
            v = npos + 5 * b
            GF[b, 4] += -Isp * Om * (x[v + 2] - V * fr[b, 4] * cant_acc)
            GF[b, 3] = -Isp * Vdot / r0
            GF[b, 2] += Isp * Om * (x[v + 4] + V * kap)
    # motions of the connection points: once per pair of ends shared by several elements
    frr = np.empty(7)
    npair = PI.shape[0]
    PA = np.empty((npair, 12))
    PB = np.empty((npair, 12))
    for pr in range(npair):
        e = PI[pr]
        a = EI[e, E_A]
        bb = EI[e, E_B]
        sa = s + B[a, B_X]
        if EI[e, E_FRAME] == 0 and bb >= 0:
            sr = s + B[bb, B_X]
            for k in range(7):
                frr[k] = fr[bb, k]
        else:
            sr = sa + EG[e, G_XA]
            frame_at(T, s0, dsT, sr, V, Vdot, cant_acc, frr)
        _point(x, npos, B, a, EG[e, G_XA], EG[e, G_YA], EG[e, G_ZA], fr[a], sa, frr, sr, V, PA[pr])
        if bb >= 0:
            _point(x, npos, B, bb, EG[e, G_XB], EG[e, G_YB], EG[e, G_ZB], fr[bb], s + B[bb, B_X], frr, sr, V, PB[pr])
        else:
            _anchor(EG[e, G_XB], EG[e, G_YB], EG[e, G_ZB], frr, PB[pr])
    # elements: each adds its force (axis 0-2) or moment (axis 3-5) to its pair's sum, applied once per pair below
    PF = np.zeros((npair, 6))
    eps = GL[GL_EPS]
    bwn = GL[GL_BWN]
    sbase = 2 * npos
    for e in range(EI.shape[0]):
        typ = EI[e, E_TYPE]
        a = EI[e, E_A]
        bb = EI[e, E_B]
        axis = EI[e, E_AXIS]
        p = EI[e, E_PAR]
        st = sbase + EI[e, E_STATE]
        dg = EI[e, E_DIAG]
        if typ == T_BUFFERS or typ == T_DRAW:
            xa, za = EG[e, G_XA], EG[e, G_ZA]
            xb, zb = EG[e, G_XB], EG[e, G_ZB]
            sa = s + B[a, B_X]
            sr = sa + xa
            frame_at(T, s0, dsT, sr, V, Vdot, cant_acc, frr)
            _coupling(e, typ, x, dx, npos, st, B, EP, p, a, bb, xa, za, xb, zb, fr, frr, s, sr, V, GF, diag, dg)
            continue
        pa = PA[EI[e, E_PAIR]]
        pb = PB[EI[e, E_PAIR]]
        if axis < 3:
            d = pa[axis] - pb[axis]
            vd = pa[3 + axis] - pb[3 + axis]
        else:
            d = pa[6 + axis - 3] - pb[6 + axis - 3]
            vd = pa[9 + axis - 3] - pb[9 + axis - 3]
        f = 0.0
        if typ == T_SPRING:
            f = EP[p + 2] - EP[p] * d - EP[p + 1] * vd
        elif typ == T_DAMPER:
            # series spring k_s and damper: tension T = k_s (d - u) = c u' (or T = F_curve(u'))
            u = x[st]
            tension = EP[p] * (d - u)
            f = -tension
            nc = int(EP[p + 2])
            if nc > 1:
                dx[st] = _curve_velocity(EP, p + 3, nc, tension)
            else:
                dx[st] = tension / EP[p + 1]
        elif typ == T_BUMP:
            f = dead_band_force(d, EP[p], EP[p + 1], eps)
        elif typ == T_FRICTION:
            f = smoothed_coulomb(EP[p], vd, 1.0, EP[p + 1])
        elif typ == T_LEAF:
            F = x[st]
            dl = EP[p + 6] - d
            dx[st] = leaf_spring_rate(F, dl, -vd, EP[p], EP[p + 1], EP[p + 2], EP[p + 3], EP[p + 4], EP[p + 5])
            f = F
        elif typ == T_LINK:
            Nst = EP[p + 3]
            if EP[p + 4] > 0.0 or EI[e, E_REF] < 0:
                Nl = Nst
            else:
                Nl = max(x[sbase + EI[EI[e, E_REF], E_STATE]], 0.05 * Nst)
            nel = int(EP[p + 5])
            f = -EP[p] * Nl * d
            for m in range(nel):
                Tm = x[st + m]
                dx[st + m] = friction_rate(Tm, vd, EP[p + 6 + m] * Nl, EP[p + 6 + nel + m] * Nl, bwn)
                f += Tm
            if EP[p + 1] > 0.0:
                f += dead_band_force(d, EP[p + 1] * Nl, EP[p + 2], eps)
        elif typ == T_WEDGE:
            if EP[p + 5] > 0.0:  # lift-off: compression only, friction ~ F_s (state z = T / (mu F_s))
                fs = unilateral_spring_force(d, EP[p], EP[p + 1], EP[p + 6])
                stick = EP[p + 4] > 0.0
                z = 0.0
                if stick:
                    z = x[st]
                    dx[st] = lift_off_stick_rate(z, vd, EP[p + 7], bwn)
                f = lift_off_wedge_force(fs, vd, z, EP[p + 2], EP[p + 3], stick)
            elif EP[p + 4] > 0.0:  # stick stiffness: the friction force is the element's state
                fs = EP[p + 1] - EP[p] * d
                dx[st] = wedge_stick_rate(x[st], vd, EP[p + 4], fs, EP[p + 2], bwn)
                f = fs + x[st]
            else:
                f = wedge_force(d, vd, EP[p], EP[p + 1], EP[p + 2], EP[p + 3])
        diag[dg] = d
        diag[dg + 1] = f
        PF[EI[e, E_PAIR], axis] += f
    # the forces of each pair on its two ends (the elements of a pair share bodies, points and frame)
    for pr in range(npair):
        e = PI[pr]
        a = EI[e, E_A]
        bb = EI[e, E_B]
        fx, fy, fz = PF[pr, 0], PF[pr, 1], PF[pr, 2]
        if fx != 0.0 or fy != 0.0 or fz != 0.0:
            _apply_rotated(GF, B, a, EG[e, G_XA], EG[e, G_YA], EG[e, G_ZA], x[5 * a + 2],
                           x[5 * a + 3] * (1.0 - B[a, B_WS]), x[5 * a + 4], fx, fy, fz)
            if bb >= 0:
                _apply_rotated(GF, B, bb, EG[e, G_XB], EG[e, G_YB], EG[e, G_ZB], x[5 * bb + 2],
                               x[5 * bb + 3] * (1.0 - B[bb, B_WS]), x[5 * bb + 4], -fx, -fy, -fz)
        mx, my, mz = PF[pr, 3], PF[pr, 4], PF[pr, 5]
        if mx != 0.0 or my != 0.0 or mz != 0.0:
            _apply_moment(GF, B, a, mx, my, mz)
            _apply_moment(GF, B, bb, -mx, -my, -mz)
    # wheel-rail contact
    status = 0
    cbuf = np.empty((3, G.shape[5]))
    for w in range(WI.shape[0]):
        b = WI[w, W_BODY]
        ti = WI[w, W_TABLE]
        q = 5 * b
        v = npos + 5 * b
        si = s + B[b, B_X]
        # the irregularities under the wheelset and their rates (the contact sees motions relative to the rails:
        # the normal damping and the contact-point velocities)
        # the wheelset's yaw is taken relative to the rails too (psi - d(alignment)/ds), with its lateral velocity
        # relative to them: the lateral creepage (y' - V psi) / V of a wheelset on stationary rails is then the
        # same in both (a wheelset rolling straight along skewed rails feels no lateral creep force; seed 003
        # eq. 7 as printed)
        yal, zal, cl, dyal, dzal, dcl = irregularity_at(T, s0, dsT, si)
        psi_al = dyal
        dyal *= V
        dzal *= V
        dcl *= V
        Fl, Fu, Mx, My, Mz, stc = wheelset_contact(WC[w], G[ti], K[ti], y0g, dyg, x[q] - yal, x[q + 1] - zal,
                                                   x[q + 2] - cl, x[v] - dyal, x[v + 1] - dzal, x[v + 4], x[v + 3],
                                                   x[v + 2] - dcl, x[q + 4] - psi_al, V, Vc, fr[b, 0], diag,
                                                   WI[w, W_DIAG], cbuf)
        if stc != 0 and status == 0:
            status = 1000 + w
        GF[b, 0] += Fl
        GF[b, 1] += Fu
        GF[b, 2] += Mx
        GF[b, 3] += My
        GF[b, 4] += Mz
    # accelerations
    for b in range(nb):
        q = 5 * b
        v = npos + 5 * b
        for k in range(5):
            dx[q + k] = x[v + k]
        m = B[b, B_MASS]
        dx[v] = GF[b, 0] / m
        dx[v + 1] = GF[b, 1] / m
        for r in range(3):
            acc = 0.0
            for c in range(3):
                acc += B[b, B_IINV + 3 * r + c] * GF[b, 2 + c]
            dx[v + 2 + r] = acc
    return status


@njit
def _coupling(e, typ, x, dx, npos, st, B, EP, p, a, bb, xa, za, xb, zb, fr, frr, s, sr, V, GF, diag, dg):
    """Buffers (seed 002, eqs. 6-14) or draw gear (eq. 15) between the rear of body a (front vehicle, point
    ``xa`` on its centre line) and the front of body b (point ``xb``); frame at a's point."""
    pa = np.empty(12)
    pb = np.empty(12)
    sa = s + B[a, B_X]
    sb = s + B[bb, B_X]
    if typ == T_BUFFERS:
        R1 = EP[p + 7]
        half = EP[p + 9]
        for j in range(2):
            lat = half if j == 0 else -half
            # uncompressed sphere centres: R1 inside each buffer plane
            _point(x, npos, B, a, xa + R1, lat, za, fr[a], sa, frr, sr, V, pa)
            _point(x, npos, B, bb, xb - R1, lat, zb, fr[bb], sb, frr, sr, V, pb)
            d0z = pb[0] - pa[0]
            d0y = pb[1] - pa[1]
            ps1, dps1, ps2, dps2 = pa[8], pa[11], pb[8], pb[11]
            ez, ey = -math.cos(ps1), -math.sin(ps1)
            epz, epy = -math.cos(ps2), -math.sin(ps2)
            edz, edy = math.sin(ps1) * dps1, -math.cos(ps1) * dps1
            epdz, epdy = math.sin(ps2) * dps2, -math.cos(ps2) * dps2
            xi = x[st + j]
            xid, eta, Fn = buffer_state_rate(xi, d0y, d0z, pb[4] - pa[4], pb[3] - pa[3], ey, ez, epy, epz, edy, edz,
                                             epdy, epdz, R1, EP[p], EP[p + 1], EP[p + 2], EP[p + 3], EP[p + 4],
                                             EP[p + 5], EP[p + 6])
            dx[st + j] = xid
            if Fn > 0.0:
                cz = d0z + xi * ez + eta * epz
                cy = d0y + xi * ey + eta * epy
                L = math.sqrt(cz * cz + cy * cy)
                uz, uy = cz / L, cy / L
                tz, ty = -uy, uz
                vt = (pb[3] - pa[3]) * tz + (pb[4] - pa[4]) * ty
                Ftan = smoothed_coulomb(Fn, vt, EP[p + 8], 0.01)
                f1z = -Fn * uz - Ftan * tz  # on the front body (longitudinal, lateral)
                f1y = -Fn * uy - Ftan * ty
                _apply(GF, B, a, xa, lat, za, f1z, f1y, 0.0)
                _apply(GF, B, bb, xb, lat, zb, -f1z, -f1y, 0.0)
            diag[dg + j] = Fn
    else:
        _point(x, npos, B, a, xa, 0.0, za, fr[a], sa, frr, sr, V, pa)
        _point(x, npos, B, bb, xb, 0.0, zb, fr[bb], sb, frr, sr, V, pb)
        el = pa[0] - pb[0]
        vel = pa[3] - pb[3]
        Fg = polynomial_force(el, vel, EP[p], EP[p + 1], EP[p + 2], EP[p + 3], EP[p + 4], EP[p + 5], EP[p + 6])
        if Fg < 0.0:
            Fg = 0.0
        _apply(GF, B, a, xa, 0.0, za, -Fg, 0.0, 0.0)
        _apply(GF, B, bb, xb, 0.0, zb, Fg, 0.0, 0.0)
        diag[dg] = el
        diag[dg + 1] = Fg
