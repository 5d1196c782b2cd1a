"""The fused track kernels (one cell look-up for the whole stencil: ``frame_at``, ``irregularity_at``) against the
per-function interpolations they replace (``interp_track``, ``phi_hermite``, ``dcant``, ``ddcant``, ``dkappa``),
evaluated one by one: the same values to rounding, inside the table, near and beyond its ends."""

import numpy as np

from raildyn.track.irregularity import OREB176
from raildyn.track.kernels import dcant, ddcant, dkappa, frame_at, interp_track, irregularity_at, phi_hermite
from raildyn.track.layout import TrackLayout


def _table():
    lay = TrackLayout.curve_entry(300.0, 0.15, tangent=20.0, transition=30.0, curve=60.0)
    lay.irregularities = {k: OREB176(k, "low") for k in ("vertical", "crosslevel", "alignment")}
    t = lay.tabulate(ds=0.25, s_min=-10.0, s_max=150.0)
    return t.packed(), float(t.s[0]), float(t.ds), t.s


def test_frame_at_is_the_per_function_interpolation():
    T, s0, ds, s = _table()
    rng = np.random.default_rng(3)
    pts = np.concatenate([rng.uniform(s[0] - 2.0, s[-1] + 2.0, 400), s[:4], s[-4:], s[10:14] + 0.5 * ds,
                          [s[0] - 1.0, s[0] + 0.1, s[-1] - 0.1, s[-1] + 1.0]])
    out = np.zeros(7)
    V, Vdot = 30.0, -0.4
    for si in pts:
        frame_at(T, s0, ds, si, V, Vdot, 1.0, out)
        dph = dcant(T, s0, ds, si)
        ref = [interp_track(T, s0, ds, si, 0), interp_track(T, s0, ds, si, 1), interp_track(T, s0, ds, si, 2),
               phi_hermite(T, s0, ds, si), dph, V * V * ddcant(T, s0, ds, si) + Vdot * dph, dkappa(T, s0, ds, si)]
        scale = np.maximum(np.abs(ref), [1e-3, 1e-2, 1e-2, 1.0, 1e-3, 1e-2, 1e-4])
        assert np.all(np.abs(out - ref) <= 1e-9 * scale), (si, out, ref)
        frame_at(T, s0, ds, si, V, Vdot, 0.0, out)
        assert out[5] == 0.0


def test_irregularity_at_is_the_per_function_interpolation():
    T, s0, ds, s = _table()
    rng = np.random.default_rng(4)
    for si in np.concatenate([rng.uniform(s[0] - 2.0, s[-1] + 2.0, 400), s[:3], s[-3:]]):
        got = irregularity_at(T, s0, ds, si)
        h = 0.5 * ds
        ref = [interp_track(T, s0, ds, si, r) for r in (4, 5, 6)]
        ref += [(interp_track(T, s0, ds, si + h, r) - interp_track(T, s0, ds, si - h, r)) / ds for r in (4, 5, 6)]
        assert np.allclose(got, ref, rtol=1e-9, atol=1e-15), (si, got, ref)
