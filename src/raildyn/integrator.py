"""Dormand-Prince 5(4) integrator, compiled, for any right-hand side ``rhs(t, x, args, dx, diag)``.

Coefficients: Dormand & Prince (1980); Hairer, Norsett & Wanner, Solving ODEs I, Table 5.2. Step-size control
by the PI controller of Hairer & Wanner II.4 (beta = 0.04), error norm ``rtol |x| + atol_i`` per state.
:func:`dopri5` takes the right-hand side as an argument (a numba function), so it integrates every assembled
vehicle. :func:`raildyn.simulate` runs it in chunks (:func:`dopri5_start`, then :func:`dopri5_chunk` for a
budget of steps at a time, the whole state of the integrator kept in arrays between calls): Python sees Ctrl-C
between chunks, and a chunked run is the same step for step as one call.
"""

from __future__ import annotations

import math

import numpy as np

from raildyn.jit import njit

__all__ = ["dopri5", "dopri5_start", "dopri5_chunk", "TABLEAU"]

# DOPRI5 coefficients (Dormand & Prince 1980; Hairer, Norsett & Wanner, Solving ODEs I, Table 5.2)
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.zeros((7, 7))
_A[1, 0] = 1 / 5
_A[2, :2] = [3 / 40, 9 / 40]
_A[3, :3] = [44 / 45, -56 / 15, 32 / 9]
_A[4, :4] = [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729]
_A[5, :5] = [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]
_A[6, :6] = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]
_B = _A[6].copy()
_E = np.array([71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])


@njit(cache=False)
def dopri5_start(rhs, args, x0, t0, hmax, out_t, out_x, out_d, x, k, d, ctl, cnt, x_event):
    """Start a run: ``x = x0``, first stage ``k[0] = f(t0, x0)``, sample 0 stored, controller state in ``ctl``
    (t, h, fac_old, event time) and ``cnt`` (samples stored, steps, rejected, evaluations, status);
    ``x_event`` = ``x0`` (the state of the event if the first evaluation already stops the run)."""
    for i in range(x0.shape[0]):
        x[i] = x0[i]
        x_event[i] = x0[i]
    st = rhs(t0, x, args, k[0], d)
    out_t[0] = t0
    out_x[0] = x
    out_d[0] = d
    ctl[0] = t0
    ctl[1] = min(1e-4, hmax)
    ctl[2] = 1e-4
    ctl[3] = t0
    cnt[0] = 1
    cnt[1] = 0
    cnt[2] = 0
    cnt[3] = 1
    cnt[4] = st


@njit(cache=False)
def dopri5_chunk(rhs, args, t0, dt_out, rtol, atol, hmax, A, B, C, E, out_t, out_x, out_d, check, limit,
                 x, k, d, ctl, cnt, x_event, max_steps):
    """Continue a run started by :func:`dopri5_start` for at most ``max_steps`` step attempts (accepted or
    rejected), or until every sample is stored or the run stops. Everything the next chunk needs is in ``x``,
    ``k`` (``k[0]`` = f(t, x), first-same-as-last), ``ctl`` and ``cnt``, so a run cut into chunks is the same,
    step for step, as one run in one call. ``x_event``: the state at which the run stopped (the stage state the
    right-hand side refused, or the accepted state that diverged), at time ``ctl[3]``."""
    n = x.shape[0]
    xs = np.zeros(n)
    ev = np.zeros(n)  # the error estimate sum_m E[m] k[m]
    t = ctl[0]
    h = ctl[1]
    fac_old = ctl[2]
    nout = out_t.shape[0]
    iout = cnt[0]
    nsteps = cnt[1]
    nrej = cnt[2]
    nfev = cnt[3]
    status = cnt[4]
    attempts = 0
    while iout < nout and status == 0 and attempts < max_steps:
        attempts += 1
        t_next = t0 + iout * dt_out
        hh = min(h, t_next - t, hmax)
        last = hh >= t_next - t - 1e-14
        # stages
        bad = 0
        tbad = t
        for j in range(1, 7):
            # xs = x + hh sum_m A[j, m] k[m], one contiguous pass per stage (vectorised; zero entries skipped)
            for i in range(n):
                xs[i] = x[i]
            for m in range(j):
                a = hh * A[j, m]
                if a != 0.0:
                    km = k[m]
                    for i in range(n):
                        xs[i] += a * km[i]
            stj = rhs(t + C[j] * hh, xs, args, k[j], d)
            nfev += 1
            if stj != 0:
                bad = stj
                tbad = t + C[j] * hh
                break
        if bad != 0:
            if hh < 1e-7:
                status = bad
                ctl[3] = tbad
                for i in range(n):
                    x_event[i] = xs[i]
                break
            h = 0.25 * hh
            nrej += 1
            continue
        # xs holds the 5th-order solution (FSAL: stage 7 evaluated at it)
        for i in range(n):
            ev[i] = 0.0
        for m in range(7):
            em = E[m]
            if em != 0.0:
                km = k[m]
                for i in range(n):
                    ev[i] += em * km[i]
        err = 0.0
        for i in range(n):
            sc = atol[i] + rtol * max(abs(x[i]), abs(xs[i]))
            r = hh * ev[i] / sc
            err += r * r
        err = math.sqrt(err / n)
        if not math.isfinite(err):
            err = 1e10
        if err <= 1.0:
            t = t_next if last else t + hh
            for i in range(n):
                x[i] = xs[i]
                k[0, i] = k[6, i]
            nsteps += 1
            # PI controller (Hairer & Wanner II.4, beta = 0.04)
            fac = 0.9 * err ** (-0.7 / 5) * fac_old ** (0.4 / 5) if err > 0 else 5.0
            fac = min(5.0, max(0.2, fac))
            fac_old = max(err, 1e-4)
            if not last:
                h = hh * fac
            else:
                h = max(h, hh * fac) if hh < h else hh * fac
            if last:
                # diagnostics at the output time (recompute with the accepted state)
                rhs(t, x, args, xs, d)
                nfev += 1
                out_t[iout] = t
                out_x[iout] = x
                out_d[iout] = d
                iout += 1
            # divergence checks
            for i in range(n):
                if not math.isfinite(x[i]):
                    status = 2
            for b in range(check.shape[0]):
                if abs(x[check[b]]) > limit:
                    status = 2
            if status != 0:
                ctl[3] = t
                for i in range(n):
                    x_event[i] = x[i]
        else:
            nrej += 1
            h = hh * max(0.2, 0.9 * err ** (-0.2))
            if h < 1e-9:
                status = 3
                ctl[3] = t
                for i in range(n):
                    x_event[i] = x[i]
                break
    ctl[0] = t
    ctl[1] = h
    ctl[2] = fac_old
    cnt[0] = iout
    cnt[1] = nsteps
    cnt[2] = nrej
    cnt[3] = nfev
    cnt[4] = status
    return status


@njit(cache=False)
def dopri5(rhs, args, x0, t0, t_end, dt_out, rtol, atol, hmax, A, B, C, E, out_t, out_x, out_d, check, limit):
    """Integrate ``x' = f(t, x)`` from ``t0`` and store the state every ``dt_out`` [s] until ``t_end``, in one
    call (:func:`raildyn.simulate` drives :func:`dopri5_start` and :func:`dopri5_chunk` itself, in chunks of
    well under a second of wall time, so that Ctrl-C is seen between them).

    ``rhs(t, x, args, dx, diag) -> status`` (a numba function: fills ``dx`` and the diagnostics ``diag``,
    returns 0 or a model status code, which stops the run); ``args``: the model's tuple of tables; ``atol``
    per state; ``hmax`` the largest step; ``A, B, C, E`` the tableau (:data:`TABLEAU`); ``out_t``, ``out_x``,
    ``out_d`` preallocated outputs (their length sets the number of samples; ``t_end`` is
    ``t0 + (len(out_t) - 1) dt_out``); ``check``: indices of states whose magnitude beyond ``limit`` counts as
    divergence. Steps are clipped so that outputs fall on the sampling times; diagnostics are recomputed there
    with the accepted state.

    Returns ``(status, n_out, t, x_at_t, steps, rejected, evaluations)``: status 0 ok, the model's code, 2
    diverged (non-finite state or a checked state beyond ``limit``), 3 step size collapsed; ``t`` and
    ``x_at_t`` the time and state of the last accepted step.
    """
    n = x0.shape[0]
    x = np.zeros(n)
    k = np.zeros((7, n))
    d = np.zeros(out_d.shape[1])
    ctl = np.zeros(4)
    cnt = np.zeros(5, dtype=np.int64)
    x_event = np.zeros(n)
    dopri5_start(rhs, args, x0, t0, hmax, out_t, out_x, out_d, x, k, d, ctl, cnt, x_event)
    dopri5_chunk(rhs, args, t0, dt_out, rtol, atol, hmax, A, B, C, E, out_t, out_x, out_d, check, limit,
                 x, k, d, ctl, cnt, x_event, 2 ** 62)
    return cnt[4], cnt[0], ctl[0], x, cnt[1], cnt[2], cnt[3]


#: (A, B, C, E) of DOPRI5
TABLEAU = (_A, _B, _C, _E)
