"""What limits the step size of a vehicle benchmark run: the stability of the explicit DOPRI5 on the linearised
right-hand side, against the steps the run actually takes.

Usage: ``python benchmarks/step_limits.py {coach-curve,coach-ride,gondola} [--duration 3] [--spin-inertia-factor F]``

1. Runs the benchmark's run (``_vehicle_runs``) for ``duration`` seconds and reports its steps per simulated
   second (the mean step).
2. At a few samples of that run, linearises the right-hand side by forward differences (``J[:, j] = (f(x + h e_j)
   - f(x)) / h``, ``h = 1e-7 max(|x_j|, 1e-3 scale_j)``), computes its eigenvalues ``lambda``, and for each the
   largest step ``h_max`` with ``|R(h lambda)| <= 1``, ``R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 + z^5/120 + z^6/600``
   the stability function of DOPRI5 (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.5 / IV.2). It prints the
   modes with the smallest ``h_max`` and the state with the largest share in each mode.

If the mean step is close to the smallest ``h_max``, the run is stability-limited; if much below it, the error
control (accuracy) limits it. ``--spin-inertia-factor F`` multiplies the wheelsets' moment of inertia about the
axle in the equation of the spin perturbation by ``F`` (an experiment that moves the spin-creep mode, by ``1/F``,
to see what limits the step next; it changes the model and is no option of the library).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _vehicle_runs as vr  # noqa: E402

RUNS = {"coach-curve": vr.coach003_curve, "coach-ride": vr.coach003_ride, "gondola": vr.gondola000_ride}
_R = np.array([1.0, 1.0, 1 / 2, 1 / 6, 1 / 24, 1 / 120, 1 / 600])


def dopri5_stability(z):
    """|R(z)| of DOPRI5 (its stability function, the degree-6 polynomial above)."""
    return np.abs(np.polyval(_R[::-1], z))


def h_max(lam: complex, h_hi: float = 0.05) -> float:
    """Largest step [s] with ``|R(h lam)| <= 1`` on ``(0, h]`` (scan of 20 000 points up to ``h_hi``)."""
    hs = np.linspace(h_hi / 20000, h_hi, 20000)
    bad = np.nonzero(dopri5_stability(hs * lam) > 1.0 + 1e-12)[0]
    return float(hs[bad[0] - 1]) if len(bad) and bad[0] > 0 else (0.0 if len(bad) else h_hi)


def jacobian(model, args, t, x):
    """Forward-difference Jacobian of ``model.rhs`` at ``(t, x)``."""
    n = len(x)
    d = np.zeros(model.diag_size)
    f0 = np.zeros(n)
    model.rhs(t, x, args, f0, d)
    sc = model.state_scales()
    J = np.zeros((n, n))
    for j in range(n):
        xp = x.copy()
        h = 1e-7 * max(abs(x[j]), 1e-3 * sc[j])
        xp[j] += h
        fp = np.zeros(n)
        model.rhs(t, xp, args, fp, d)
        J[:, j] = (fp - f0) / h
    return J


def main(argv=None) -> int:
    from raildyn import simulate
    from raildyn.assembly.rhs import B_IINV, B_WS
    from raildyn.simulate import _prepare

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", choices=sorted(RUNS))
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--samples", type=int, default=4)
    ap.add_argument("--spin-inertia-factor", type=float, default=1.0)
    a = ap.parse_args(argv)
    model, track, speed = RUNS[a.run]()
    if a.spin_inertia_factor != 1.0:
        ws = model.B[:, B_WS] > 0
        model.B[ws, B_IINV + 4] /= a.spin_inertia_factor  # (I_yy)^-1 of a wheelset: its spin equation only
    r = simulate(model, track, speed, a.duration, dt_out=0.01, outputs=("states",))
    print(f"{a.run}: {r.stats['steps'] / a.duration:.0f} steps per simulated s (mean step "
          f"{a.duration / r.stats['steps']:.3g} s), {r.stats['rejected']} rejected, status {r.status}")
    table, prof = _prepare(model, track, speed, a.duration, 0.0)
    args = model.rhs_args(table, prof.t, prof.V)
    X, T = r.dataset["x"].values, r.dataset["time"].values
    for it in np.linspace(len(T) // 4, len(T) - 1, a.samples).astype(int):
        ev, vec = np.linalg.eig(jacobian(model, args, float(T[it]), X[it].copy()))
        hm = np.array([h_max(lam) for lam in ev])
        order = [i for i in np.argsort(hm) if ev[i].imag >= 0][:6]
        print(f"  t = {T[it]:.2f} s: smallest h_max {hm[order[0]]:.3g} s")
        for i in order:
            dom = model.state_names[int(np.argmax(np.abs(vec[:, i])))]
            print(f"    lambda = {ev[i].real:9.1f} {ev[i].imag:+9.1f}j 1/s  h_max {hm[i]:.3g} s  ({dom})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
