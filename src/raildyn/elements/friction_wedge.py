"""Spring set with a friction wedge (TsNII-Kh3 / 18-100 bogie, seed 000): dry friction proportional to the
spring force.

Seed 000 (sec. 1 and 2): "the friction dampers are designed so that the normal pressure between the rubbing
surfaces is proportional to the amount of compression of the elastic elements of the spring suspension". With
the spring force ``F_s = F0 - k d`` [N] (``F0`` the static preload, ``d`` [m] the deflection of the upper end
against the lower one, compression negative) the friction force is bounded by ``mu |F_s|``, ``mu`` [-] the
relative friction coefficient (friction force over spring force; 0.08-0.12 for the 18-100 bogie,
../shared/reference/wagon-gondola-000.md). Two forms of the slider:

- regularised Coulomb (``k_stick = 0``): ``F = F_s - mu |F_s| tanh(v / v_eps)``, ``v = d'`` [m/s]. Below
  ``v_eps`` the wedge is a viscous damper of ``mu |F_s| / v_eps`` [N s/m] (its "lock-up");
- stick stiffness (``k_stick > 0``): ``F = F_s + T`` with the friction force ``T`` [N] an internal state, a
  Jenkins element (spring ``k_stick`` [N/m] in series with the slider) through the Bouc-Wen law of
  :func:`raildyn.elements.uic_link.friction_rate` with the threshold ``mu |F_s|``: it sticks elastically
  (stiffness ``k_stick``, the compliance of wedge, its contact and the frame) and slips at ``|T| = mu |F_s|``.

Closed forms the tests check (:func:`dissipated_per_cycle`, :func:`hysteresis_jump`): a deflection
``d = A sin(w t)`` with ``k A < F0`` and ``w A >> v_eps`` dissipates ``4 mu F0 A`` per cycle (the ``k d`` part of
``mu |F_s|`` cancels over the two strokes), and the force jumps by ``2 mu |F_s|`` when the motion reverses.

Lift-off (option ``lift_off = true`` of the connection)
-------------------------------------------------------
The spring set is not fixed to the bolster: it carries compression only. When the upper end rises by more than
the static deflection ``F0 / k`` [m] the bolster lifts off its springs, the spring force is zero (not tensile)
and so is the wedge's friction, whose normal force comes from the spring. With ``c = F0 / k - d`` [m] the
compression of the spring set from its free length (``F0`` [N] the static preload from the assembly's statics,
so ``F0 / k`` is the static deflection)::

    F_s = k * r_eps(c),   r_eps(c) = eps * ln(1 + exp(c / eps))   [N]                       (unilateral spring)

``r_eps`` is the softplus ramp of :func:`raildyn.elements.axle_guard.dead_band` (C-infinity, so that an adaptive
integrator steps through lift-off and landing): ``F_s >= 0`` always, ``F_s = k c`` to within ``k eps e^(-c/eps)``
once ``c >> eps`` (the static preload is exact for ``F0 / k > 30 eps``), ``k eps ln 2`` at ``c = 0`` and
``k eps e^(c/eps)`` in the air. ``eps`` [m] is the smoothing length (connection key ``lift_off_eps``, a numerics
value like ``numerics.dead_band_eps``; 0 gives the ideal, non-smooth ramp ``max(c, 0)``). The wedge force is then

- tanh form (``k_stick = 0``): ``F = F_s (1 - mu tanh(v / v_eps))``;
- stick form (``k_stick > 0``): ``F = F_s (1 + mu z)``, the friction force ``T = mu F_s z`` [N] with the
  dimensionless state ``z = T / (mu F_s)`` [-] (``|z| <= 1``: the friction force over its threshold)::

      dz/dt = -(v / delta) [1 - H(-z v) |z|^n],   delta = mu F0 / k_stick   [m]

  the Bouc-Wen law of :func:`raildyn.elements.uic_link.friction_rate` for a Jenkins element whose pre-sliding
  displacement ``delta`` (the travel from stick to slip) is constant: its stick stiffness is
  ``k_stick F_s / F0``, proportional to the normal force (assumed: the tangential stiffness of rough rubbing
  faces grows with the normal load; at the static load it is ``k_stick``). The threshold ``mu F_s`` and the
  stick stiffness then vanish together at lift-off and the state stays bounded; with a fixed ``k_stick`` the
  slip travel ``mu F_s / k_stick`` would go to zero and the friction state's rate (about
  ``n k_stick |v| / (mu F_s)`` near the threshold) become unbounded: an explicit integrator's step would have to
  shrink with the spring force.

Closed forms the tests check (``tests/test_friction_wedge_lift_off.py``): a mass on a unilateral spring dropped
from a height ``h`` compresses it by ``c_max = x_s + sqrt(x_s^2 + 2 x_s h)`` (``x_s = m g / k``, energy balance)
and stays on it for ``(pi + 2 arcsin(x_s / R)) / w_n``, ``R = sqrt(x_s^2 + 2 g h / w_n^2)``; under harmonic base
motion it leaves the spring when the linear dynamic spring force reaches the preload,
``k |H_rel(w)| A = m g`` (``H_rel`` the relative-motion FRF of the base-excited oscillator).
"""

from __future__ import annotations

import math

from raildyn.elements.axle_guard import _ramp
from raildyn.elements.uic_link import friction_rate
from raildyn.jit import njit

__all__ = ["wedge_force", "wedge_stick_rate", "unilateral_spring_force", "lift_off_wedge_force",
           "lift_off_stick_rate", "pre_sliding_displacement", "dissipated_per_cycle", "hysteresis_jump",
           "drop_compression", "drop_contact_time"]


@njit(cache=True)
def wedge_force(d, v, k, F0, mu, v_eps):
    """Force [N] of the spring set on its upper end (regularised Coulomb slider):
    ``F = F_s - mu |F_s| tanh(v / v_eps)``, ``F_s = F0 - k d``.

    ``d`` [m] deflection (upper minus lower end), ``v`` [m/s] its rate, ``k`` [N/m] spring-set stiffness,
    ``F0`` [N] static preload, ``mu`` [-] friction force over spring force, ``v_eps`` [m/s] regularisation speed.
    """
    fs = F0 - k * d
    return fs - mu * abs(fs) * math.tanh(v / v_eps)


@njit(cache=True)
def wedge_stick_rate(T, v, k_stick, fs, mu, n):
    """Rate ``dT/dt`` [N/s] of the wedge's friction force ``T`` [N] (stick stiffness form): a Jenkins element
    of stiffness ``k_stick`` [N/m] and threshold ``mu |fs|`` [N] (``fs`` [N] the spring force), Bouc-Wen
    exponent ``n`` (:func:`raildyn.elements.uic_link.friction_rate`); ``v`` [m/s] the deflection rate."""
    T0 = mu * abs(fs)
    if T0 < 1e-9:
        T0 = 1e-9
    return friction_rate(T, v, k_stick, T0, n)


@njit(cache=True)
def unilateral_spring_force(d, k, F0, eps):
    """Force [N] of a spring set that carries compression only (lift-off form):
    ``F_s = k r_eps(F0 / k - d)``, ``r_eps`` the softplus ramp of smoothing length ``eps`` [m] (0: ``max``).

    ``d`` [m] deflection (upper minus lower end, compression negative), ``k`` [N/m] stiffness, ``F0`` [N] static
    preload (``F0 / k`` [m] the static deflection). Never negative: zero (to ``k eps e^(c/eps)``) once the upper
    end has risen by more than the static deflection."""
    return k * _ramp(F0 / k - d, eps)


@njit(cache=True)
def lift_off_wedge_force(fs, v, z, mu, v_eps, stick):
    """Force [N] of a lift-off wedge on its upper end from its spring force ``fs`` [N] (>= 0,
    :func:`unilateral_spring_force`): stick form (``stick`` true) ``fs (1 + mu z)`` with the friction state
    ``z`` [-]; tanh form ``fs (1 - mu tanh(v / v_eps))`` (``v`` [m/s] the deflection rate, ``v_eps`` [m/s])."""
    if stick:
        return fs * (1.0 + mu * z)
    return fs * (1.0 - mu * math.tanh(v / v_eps))


@njit(cache=True)
def lift_off_stick_rate(z, v, delta, n):
    """Rate ``dz/dt`` [1/s] of a lift-off wedge's friction state ``z = T / (mu F_s)`` [-]: a Jenkins element of
    constant pre-sliding displacement ``delta`` [m] (:func:`pre_sliding_displacement`), Bouc-Wen exponent ``n``:
    ``-(v / delta) [1 - H(-z v) |z|^n]`` (``v`` [m/s] the deflection rate). ``delta <= 0`` (no friction):
    the state stays where it is."""
    if delta <= 0.0:
        return 0.0
    return friction_rate(z, v, 1.0 / delta, 1.0, n)


def pre_sliding_displacement(mu: float, F0: float, k_stick: float) -> float:
    """Travel [m] from stick to slip of a lift-off wedge at its static load: ``delta = mu F0 / k_stick``
    (``mu`` [-], ``F0`` [N] static spring force, ``k_stick`` [N/m] stick stiffness at that load)."""
    if not k_stick > 0:
        raise ValueError(f"pre_sliding_displacement: k_stick must be > 0 N/m, got {k_stick!r}")
    return mu * F0 / k_stick


def drop_compression(m: float, k: float, h: float, g: float = 9.80665) -> float:
    """Largest compression [m] of a linear spring ``k`` [N/m] carrying compression only when a mass ``m``
    [kg] lands on it from a free fall of height ``h`` [m] (energy balance ``m g (h + c) = k c^2 / 2``):
    ``c_max = x_s + sqrt(x_s^2 + 2 x_s h)``, ``x_s = m g / k``."""
    xs = m * g / k
    return xs + math.sqrt(xs * xs + 2.0 * xs * h)


def drop_contact_time(m: float, k: float, h: float, g: float = 9.80665) -> float:
    """Time [s] a mass ``m`` [kg] landing from a free fall of height ``h`` [m] stays on a spring ``k`` [N/m]
    that carries compression only: ``(pi + 2 arcsin(x_s / R)) / w_n``, ``w_n = sqrt(k / m)``,
    ``x_s = m g / k``, ``R = sqrt(x_s^2 + 2 g h / w_n^2)`` (half a free oscillation about the static
    deflection, plus the arcs above and below it)."""
    wn = math.sqrt(k / m)
    xs = m * g / k
    R = math.sqrt(xs * xs + 2.0 * g * h / wn ** 2)
    return (math.pi + 2.0 * math.asin(xs / R)) / wn


def dissipated_per_cycle(mu: float, F0: float, amplitude: float) -> float:
    """Energy [J] the wedge dissipates over one cycle of ``d = A sin(w t)`` (sliding throughout,
    ``k A < F0``): ``4 mu F0 A`` (``mu`` [-], ``F0`` [N], ``A`` [m])."""
    return 4.0 * mu * F0 * amplitude


def hysteresis_jump(mu: float, spring_force: float) -> float:
    """Jump [N] of the wedge's force when the sliding reverses at spring force ``F_s`` [N]: ``2 mu |F_s|``."""
    return 2.0 * mu * abs(spring_force)
