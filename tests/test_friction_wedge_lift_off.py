"""Lift-off of a spring set (``friction_wedge`` with ``lift_off = true``, :mod:`raildyn.elements.friction_wedge`)
against closed forms that do not come from the code:

- **drop on a spring that carries compression only** (a mass falling from a height h onto a linear spring, no
  friction): energy balance ``m g (h + c_max) = k c_max^2 / 2`` and the contact time
  ``(pi + 2 arcsin(x_s / R)) / w_n`` of half a free oscillation about the static deflection ``x_s`` plus its two
  arcs (e.g. Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, 4th ed., Wiley 1974, sec. 1.3-1.4,
  the free vibration of a mass on a spring with gravity); the rebound reaches the height it fell from (the
  softplus spring is conservative);
- **the same drop with wedge friction proportional to the spring force** (seed 000: the friction force is
  ``mu F_s``; sliding throughout): the spring acts with ``k (1 + mu)`` while it is compressed and ``k (1 - mu)``
  while it extends, so ``c_max`` and the rebound height follow from two energy balances;
- **lift-off under harmonic base motion**: a mass on a unilateral spring and a viscous damper (the damper acting
  both ways) stays on the spring while the linear dynamic spring force ``k |H_rel(w)| A`` is below the static
  preload ``m g``, ``|H_rel| = r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2)``, ``r = w / w_n``, the
  relative-displacement FRF of the base-excited oscillator (Den Hartog, *Mechanical Vibrations*, 4th ed.,
  McGraw-Hill 1956, sec. 2.7; Timoshenko et al. 1974, sec. 1.10); above it the spring force reaches zero and
  stays at zero (not tensile) for part of each period.

The first two run through the assembly (a vehicle file with a block on four lift-off wedges on track anchors),
the third through the element functions and scipy's integrator (a second method).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from raildyn import params
from raildyn.elements.friction_wedge import (
    drop_compression,
    drop_contact_time,
    lift_off_stick_rate,
    lift_off_wedge_force,
    pre_sliding_displacement,
    unilateral_spring_force,
)
from raildyn.units import G0

M_BLOCK = 4000.0  # kg
K_SET = 2e5  # N/m per spring set (four sets: static deflection m g / 4k = 49 mm)


# ------------------------------------------------------------------ the element law
def test_unilateral_spring_force_is_compression_only_and_exact_when_compressed():
    k, F0, eps = 2e6, 9e4, 5e-4
    xs = F0 / k
    for d in (-0.03, 0.0, 0.02, xs - 30 * eps):
        assert unilateral_spring_force(d, k, F0, eps) == pytest.approx(F0 - k * d, rel=1e-12)  # the linear law
    assert unilateral_spring_force(xs, k, F0, eps) == pytest.approx(k * eps * math.log(2.0), rel=1e-12)
    for lift in (0.005, 0.05, 0.5):  # above the free length: no tension, vanishing like k eps exp(-lift / eps)
        f = unilateral_spring_force(xs + lift, k, F0, eps)
        assert 0.0 <= f <= k * eps * math.exp(-lift / eps) * 1.0001
    assert unilateral_spring_force(xs + 1e-3, k, F0, 0.0) == 0.0  # eps = 0: the ideal ramp
    assert unilateral_spring_force(xs - 1e-3, k, F0, 0.0) == pytest.approx(k * 1e-3)


def test_lift_off_friction_vanishes_with_the_spring_force():
    """The wedge force is F_s (1 + mu z) (stick form) or F_s (1 - mu tanh(v / v_eps)): zero with F_s for any
    friction state and rate; a stuck wedge at its static load has the stick stiffness k_stick (dz/dt
    = -v / delta, T = mu F0 z, so dT/dt = -k_stick v)."""
    mu, F0, ks = 0.1, 9e4, 1e7
    for z in (-1.0, 0.3, 1.0):
        assert lift_off_wedge_force(0.0, 0.4, z, mu, 0.01, True) == 0.0
    assert lift_off_wedge_force(0.0, -0.4, 0.0, mu, 0.01, False) == 0.0
    assert lift_off_wedge_force(F0, -0.4, 0.0, mu, 1e-3, False) == pytest.approx(F0 * (1 + mu), rel=1e-9)
    delta = pre_sliding_displacement(mu, F0, ks)
    assert delta == pytest.approx(mu * F0 / ks)
    v = 0.01
    assert mu * F0 * lift_off_stick_rate(0.0, v, delta, 20.0) == pytest.approx(-ks * v, rel=1e-12)
    assert lift_off_stick_rate(-1.0, v, delta, 20.0) == pytest.approx(0.0, abs=1e-12)  # at the threshold: slip
    with pytest.raises(ValueError, match="k_stick"):
        pre_sliding_displacement(mu, F0, 0.0)


# ------------------------------------------------------------------ through the assembly: drop tests
def _block(mu: float, k_stick: float = 0.0) -> str:
    corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
    wedges = "".join(f"""
[[connections]]
name = "w{i + 1}"
type = "friction_wedge"
a = {{ body = "block", x = {x}, y = {y}, z = 0.5 }}
b = {{ body = "track", x = {x}, y = {y}, z = 0.5 }}
k = "{K_SET} N/m"
mu = "{mu}"
v_eps = "0.01 m/s"
k_stick = "{k_stick} N/m"
lift_off = true
lift_off_eps = "2e-4 m"
""" for i, (x, y) in enumerate(corners))
    return f"""
schema = "vehicle"
description = "test: a block of {M_BLOCK:g} kg on four lift-off spring sets anchored to the track, and a wheelset"

[[bodies]]
name = "block"
mass = "{M_BLOCK} kg"
cog = [0.0, 0.0, 1.0]
[bodies.inertia]
roll = "4000 kg*m**2"
pitch = "4000 kg*m**2"
yaw = "4000 kg*m**2"
[bodies.box]
x = [-1.5, 1.5]
y = [-1.5, 1.5]
z = [0.4, 1.6]

[[wheelsets]]
name = "ws"
x = "0 m"
mass = "1400 kg"
roll_inertia = "700 kg*m**2"
spin_inertia = "110 kg*m**2"
yaw_inertia = "700 kg*m**2"
nominal_radius = "0.46 m"
flange_back = "1.360 m"
{wedges}
[[connections]]
name = "guide"
type = "spring_damper"
a = {{ body = "block", x = 0.0, y = 0.0, z = 1.0 }}
b = {{ body = "track", x = 0.0, y = 0.0, z = 1.0 }}
k = ["1e6 N/m", "1e6 N/m", "0 N/m"]
k_rot = ["0 N*m/rad", "0 N*m/rad", "1e6 N*m/rad"]

[contact]
wheel_profile = "S1002"
rail_profile = "UIC60"
rail_inclination = 0.025
gauge = 1.435
friction = 0.4
"""


def _drop(mu: float, h: float, k_stick: float = 0.0, duration: float = 0.75):
    from raildyn.assembly import assemble
    from raildyn.simulate import simulate
    from raildyn.track.layout import TrackLayout

    m = assemble(params.loads(_block(mu, k_stick), source="test: block on lift-off wedges"))
    F0 = m.static_element_force[m.element_names.index("w1")]
    assert F0 == pytest.approx(M_BLOCK * G0 / 4, rel=1e-9)
    xs = F0 / K_SET
    x0 = m.initial_state()
    x0[m.state_index("block.z")] += xs + h  # the springs at their free length, the block h above
    res = simulate(m, TrackLayout().tangent(100.0), 1.0, duration, x0=x0, dt_out=2e-4, rtol=1e-7)
    assert res.status == "ok", res.message
    ds = res.dataset
    t = ds["time"].values
    z = ds["z"].sel(body="block").values - xs  # height above the free length of the springs
    return t, z, ds["force"].sel(element="w1").values, xs


def test_drop_on_lift_off_springs_energy_and_contact_time_closed_form():
    h = 0.1
    t, z, F, xs = _drop(0.0, h)
    k = 4 * K_SET
    assert xs == pytest.approx(M_BLOCK * G0 / k)
    # largest compression: m g (h + c) = k c^2 / 2 (the softplus ramp's stored energy differs by O(k eps^2))
    assert -z.min() == pytest.approx(drop_compression(M_BLOCK, k, h), rel=3e-5)
    assert drop_compression(M_BLOCK, k, h) == pytest.approx(xs + math.sqrt(xs ** 2 + 2 * xs * h))
    # contact: from the landing (z = 0 going down) to the lift-off (z = 0 going up)
    on = np.flatnonzero((z[:-1] > 0) & (z[1:] <= 0))
    off = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
    assert len(on) >= 1 and len(off) >= 1 and off[0] > on[0]
    t_contact = t[off[0]] - t[on[0]]
    assert t_contact == pytest.approx(drop_contact_time(M_BLOCK, k, h), abs=4e-4)  # 2 output samples of 0.2 ms
    # in the air the spring set pulls nothing: the block flies freely (z'' = -g) and rebounds to h
    air = (t > t[off[0]]) & (z > 0.01)
    assert np.all(F[air] >= 0.0) and np.max(F[air]) < 1e-6 * M_BLOCK * G0
    assert z[off[0]:].max() == pytest.approx(h, rel=1e-4)
    # impact velocity sqrt(2 g h) at the free length, from the motion before the landing
    assert (z[on[0] - 5] - z[on[0] + 5]) / (t[on[0] + 5] - t[on[0] - 5]) == pytest.approx(math.sqrt(2 * G0 * h),
                                                                                        rel=2e-3)


@pytest.mark.parametrize("k_stick", [0.0, 2e7], ids=["tanh", "stick"])
def test_drop_with_wedge_friction_proportional_to_the_spring_force(k_stick):
    """Sliding throughout (seed 000's friction mu F_s): compression with k (1 + mu), extension with k (1 - mu);
    energy balances give the largest compression and the rebound height. The stick form's pre-sliding travel
    (delta = mu F0 / k_stick = 0.05 mm) and the tanh form's v_eps make the errors, both small against c_max."""
    mu, h = 0.1, 0.1
    t, z, F, xs = _drop(mu, h, k_stick=k_stick)
    k = 4 * K_SET
    W = M_BLOCK * G0
    x1 = W / (k * (1 + mu))
    c_max = x1 + math.sqrt(x1 ** 2 + 2 * x1 * h)  # W (h + c) = k (1 + mu) c^2 / 2
    rebound = 0.5 * k * (1 - mu) * c_max ** 2 / W - c_max  # k (1 - mu) c^2 / 2 - W c = W h'
    assert -z.min() == pytest.approx(c_max, rel=1e-4)
    off = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
    assert len(off) >= 1
    assert z[off[0]:].max() == pytest.approx(rebound, rel=2e-3)
    assert rebound < 0.6 * h  # the friction took energy: the check has teeth against a friction-free rebound
    air = (t > t[off[0]]) & (z > 0.005)
    assert np.max(np.abs(F[air])) < 1e-6 * W  # no friction without the spring force


# ------------------------------------------------------------------ lift-off under harmonic base motion (second method)
def _base_excited(A, w, m, k, c, eps, periods=40):
    """Mass m on a unilateral spring (the element function) and a viscous damper c to a base u = A sin(w t),
    integrated by solve_ivp; returns the time, the spring force and the mass's absolute displacement over the
    last 5 periods."""
    F0 = m * G0

    def f(t, y):
        x, v = y
        u, du = A * math.sin(w * t), A * w * math.cos(w * t)
        d = x - u  # deflection of the upper end relative to the base (0 at the static position)
        fs = unilateral_spring_force(d, k, F0, eps)
        return [v, (fs - c * (v - du)) / m - G0]

    T = 2 * math.pi / w
    sol = solve_ivp(f, (0.0, periods * T), [0.0, 0.0], method="LSODA", rtol=1e-9, atol=[1e-10, 1e-9],
                    max_step=T / 200, dense_output=True)
    t = np.linspace((periods - 5) * T, periods * T, 5001)
    x = sol.sol(t)[0]
    fs = np.array([unilateral_spring_force(xi - A * math.sin(w * ti), k, F0, eps) for ti, xi in zip(t, x)])
    return t, fs, x


def test_lift_off_onset_under_harmonic_base_motion_from_the_linear_frf():
    m, k, zeta, eps = 1000.0, 4e5, 0.1, 5e-4  # f_n = 3.18 Hz, static deflection 24.5 mm
    wn = math.sqrt(k / m)
    c = 2 * zeta * math.sqrt(k * m)
    w = 0.9 * wn
    r = w / wn
    H_rel = r ** 2 / math.sqrt((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2)
    A_on = m * G0 / (k * H_rel)  # the dynamic spring force k |H_rel| A reaches the preload m g
    # below the onset: always in contact, and the linear steady state (spring force amplitude k |H_rel| A)
    t, fs, _ = _base_excited(0.9 * A_on, w, m, k, c, eps)
    assert fs.min() > 0.05 * m * G0
    assert 0.5 * np.ptp(fs) == pytest.approx(k * H_rel * 0.9 * A_on, rel=2e-4)
    # above it: the spring force reaches zero (no tension) for part of every period
    t, fs, _ = _base_excited(1.1 * A_on, w, m, k, c, eps)
    assert fs.min() >= 0.0
    assert fs.min() < 1e-3 * m * G0
    lifted = np.mean(fs < 1e-3 * m * G0)
    assert 0.01 < lifted < 0.5
    # the linear (bilateral) spring would have pulled: its force k |H_rel| A - m g below zero
    assert k * H_rel * 1.1 * A_on - m * G0 > 0.05 * m * G0
    # the onset itself, with a short smoothing length (1e-5 m, against 24.5 mm of static deflection): within 2 %
    _, fs, _ = _base_excited(0.98 * A_on, w, m, k, c, 1e-5)
    assert fs.min() > 0.01 * m * G0
    _, fs, _ = _base_excited(1.02 * A_on, w, m, k, c, 1e-5)
    assert fs.min() < 1e-4 * m * G0
