"""Case ``gondola000-nonlinear``: the gondola of seed 000 as a full multibody vehicle on friction-wedge bogies.

The vehicle is the bundled file ``gondola000_wagon`` (schema ``vehicle``): the 12-132 gondola with the offset
freight of seed 000 (x0 = 1.0 m, b0 = 0.1 m; carbody and freight as one body, centre of mass and inertia tensor
from :func:`raildyn.inertia.combine` of the ``gondola000`` body and freight), two bolsters, four side frames,
four wheelsets, and each spring set as two halves with a friction wedge whose friction force is proportional to
the spring force (seed 000; ``friction_wedge`` with a stick stiffness, :mod:`raildyn.elements.friction_wedge`).

What it computes
----------------
- **Bounce and galloping against frequency** (:func:`raildyn.analysis.harmonic.harmonic_sweep`): the first
  harmonic of the carbody's bounce ``z`` and pitch ``phi_y`` per metre of a harmonic vertical track level at
  60 km/h, at several amplitudes, beside seed 000's equivalent viscous model (the ``gondola000`` case's
  :class:`~raildyn.models.wagon000.FreightWagonVertical`, k = 1.7 t s/m per spring set, wheel inputs with the
  same wheelbase delays) and beside the same multibody vehicle with the wedges replaced by that viscous
  resistance (:func:`raildyn.assembly.variants.wedges_as_dampers`), which separates the dry friction from the
  rest of the model. The wedge deflection per metre of input shows the lock-up; the closed-form lock-up
  amplitude is ``A_lock = mu g / (2 pi f)^2`` (the wedges stick while the sprung mass's acceleration stays
  below ``mu g``: the friction of all sets is ``mu`` times the weight they carry).
- **Static wheel loads** of the offset freight (the assembly's statics, ``model.Q0``; checked against a hand
  calculation in ``tests/test_gondola000_nonlinear.py``) and the loads at rest after a run.
- **Dynamic wheel loads** over ORE B176 irregularities (low level: vertical, cross level, alignment) on tangent
  track and through a curve (R = 600 m, cant 100 mm), assessed with :func:`raildyn.assessment.assess`.

- **Lift-off of the spring sets** (``lift_off = true`` on the vehicle file's wedges: the spring sets carry
  compression only): at large inputs near the bounce resonance the wedge friction cannot bound the response
  (``A_unbounded``, Den Hartog's bound for Coulomb friction), the bolsters lift off their springs and the
  response is bounded by the loss of contact. Where the front-left spring set's deflection swings by more than
  half its static deflection, one more run gives the loss of contact (``summary["lift_off"]["points"]``:
  fraction of time each spring set is unloaded, how far the bolster rises above the springs' free length, wheel
  loads and the time a wheel is off the rail, the force balance). Beside it the amplitude at which the viscous
  (linear) multibody vehicle's springs would reach zero force, from its deflection gain.

Options: ``quick`` (two frequencies, short runs); ``extra``: ``full`` (True: the full grid, 10 frequencies x 4
amplitudes, settling 16 periods and fitting 8, about 15 min on one core; ``examples/sweeps/gondola000-nonlinear.toml``
spreads it), ``frequencies`` [Hz] and ``amplitudes`` [mm] (lists, override the grid), ``settle_periods`` and
``fit_periods`` (3 and 4, full grid 16 and 8), ``speed_kmh`` (60).
"""

from __future__ import annotations

import numpy as np

from raildyn.cases import Case
from raildyn.results import CaseResult
from raildyn.units import G0, to_si

TSPM = to_si("1 t*s/m", "N*s/m")
LINEAR = "gondola000"
OUT = (("carbody", "z"), ("carbody", "phi_y"))
GRIDS = {  # frequencies [Hz], amplitudes [mm]
    "quick": ([1.5, 3.2], [2.0, 10.0]),
    "default": ([1.5, 2.2, 3.2], [2.0, 10.0]),
    "full": ([1.0, 1.5, 2.0, 2.2, 2.5, 2.8, 3.2, 3.6, 4.0, 5.0], [1.0, 3.0, 10.0, 20.0]),
}
#: periods to settle after the last wheelset reaches the full amplitude, and periods fitted. Friction wedges:
#: near the amplitude above which the friction cannot bound the resonance (``A_unbounded``) the response builds
#: up slowly (2.2 Hz, 10 mm: bounce gain 1.34 after 3 periods, 2.59 after 16, 4.05 after 40, 4.855 after 80 and
#: 160); where the spring sets lift off (20 mm) it beats for about 20 periods (2.0 Hz: 3.30 after 3, 3.45 after
#: 40 and 80). The viscous vehicle (3 % damped) settles within 40 (2.2 Hz: 9.04 after 16, 8.93 after 40 and 80).
PERIODS = {"quick": (3.0, 4.0), "default": (80.0, 16.0), "full": (80.0, 16.0)}
VISCOUS_PERIODS = (40.0, 8.0)
#: harmonic track input (as harmonic_sweep): the harmonic starts at this distance [m], over one wavelength
START, RAMP_WAVELENGTHS = 5.0, 1.0


def _wedges(model):
    return [n for n, k in zip(model.element_names, model.element_kinds) if k == "friction_wedge"]


def _linear_gain(wagon, speed, freqs):
    """|FRF| of the carbody's bounce [m/m] and pitch [rad/m] to the vertical level (seed 000's model, wheel
    inputs with the wheelbase delays), over ``freqs`` [Hz]."""
    from raildyn.analysis import frequency_response

    sys = wagon.linear_system(speed=speed, axes="frame", inputs="wheels")
    r = frequency_response(sys, freqs, inputs=["track.vertical"], outputs=["carbody.z", "carbody.phi_y"])
    return np.abs(r["carbody.z", "track.vertical"]), np.abs(r["carbody.phi_y", "track.vertical"])


def _dynamic_loads(model, speed, duration, curve: bool, seed: int = 1):
    from raildyn.assessment import assess
    from raildyn.simulate import simulate
    from raildyn.track.irregularity import OREB176
    from raildyn.track.layout import TrackLayout

    if curve:
        lay = TrackLayout.curve_entry(600.0, 0.10, tangent=20.0, transition=40.0, curve=speed * duration + 100.0)
    else:
        lay = TrackLayout().tangent(speed * duration + 200.0)
    lay.irregularities = {k: OREB176(k, "low") for k in ("vertical", "crosslevel", "alignment")}
    lay.seed = seed
    res = simulate(model, lay, speed, duration, dt_out=0.005)
    if res.status != "ok":
        raise RuntimeError(f"gondola000-nonlinear: the ORE B176 run ({'curve' if curve else 'tangent'}) did not "
                           f"complete: {res.status}: {res.message}")
    ds = res.dataset
    s = ds["s"].values
    # past the transition (curve), and past the first 1.5 s: the run starts from the equilibrium on level rails,
    # so the wheels meet the irregularity's level at t = 0 with a transient impact
    sel = (s >= (80.0 if curve else 20.0)) & (ds["time"].values >= 1.5)
    ds = ds.isel(time=np.nonzero(sel)[0])
    Q = ds["Q"].values
    Q0 = ds["Q0"].values
    stats = {"Q_max [kN]": (Q.max(axis=0) / 1e3).tolist(), "Q_min [kN]": (Q.min(axis=0) / 1e3).tolist(),
             "Q_mean [kN]": (Q.mean(axis=0) / 1e3).tolist(), "Q_std [kN]": (Q.std(axis=0) / 1e3).tolist(),
             "unloading_max [-]": float(np.max(1 - Q / Q0)), "Q_over_Q0_max [-]": float(np.max(Q / Q0))}
    try:
        a = assess(ds, model=model, freight=True)
        stats["assessment"] = a.summary()
    except Exception as exc:  # the section may be too short for a statistic: say so, keep the rest
        stats["assessment"] = f"not assessed: {exc}"
    return ds, stats


def run(p, options) -> CaseResult:
    import xarray as xr

    from raildyn.analysis.harmonic import harmonic_sweep
    from raildyn.assembly import assemble
    from raildyn.assembly.variants import wedges_as_dampers
    from raildyn.models.wagon000 import FreightWagonVertical

    extra = dict(options.extra or {})
    mode = "full" if extra.get("full") else ("quick" if options.quick else "default")
    freqs, amps_mm = GRIDS[mode]
    freqs = [float(f) for f in extra.get("frequencies", freqs)]
    amps = [float(a) * 1e-3 for a in extra.get("amplitudes", amps_mm)]
    settle, fit = (float(extra.get("settle_periods", PERIODS[mode][0])),
                   float(extra.get("fit_periods", PERIODS[mode][1])))
    V = float(extra.get("speed_kmh", 60.0)) / 3.6
    res = CaseResult("gondola000-nonlinear")
    s = res.summary
    s["mode"] = mode
    s["speed [km/h]"] = V * 3.6

    model = assemble(p)
    wagon = FreightWagonVertical.from_params(LINEAR)
    k_set = wagon.damping  # seed 000's equivalent viscous resistance of one spring set [N s/m]
    wedges = _wedges(model)
    mu = float(next(c.mu for c in p.values.connections if c.type == "friction_wedge"))
    s["wedge_mu [-]"] = mu
    s["equivalent_viscous_k [t s/m]"] = k_set / TSPM
    s["n_states"] = model.n_states
    s["bodies"] = list(model.bodies)

    # ---------------------------------------------------------------- static wheel loads
    names = model.wheel_names()
    Q0 = np.asarray(model.Q0, float)
    s["static_wheel_loads [kN]"] = {n: float(q) / 1e3 for n, q in zip(names, Q0)}
    s["static_total [kN]"] = float(Q0.sum()) / 1e3
    s["bogie_load_ratio front/rear [-]"] = float(Q0[:4].sum() / Q0[4:].sum())
    s["side_load_ratio left/right [-]"] = float(Q0[0::2].sum() / Q0[1::2].sum())

    # ---------------------------------------------------------------- harmonic response against frequency
    fine = np.linspace(0.5, 6.0, 221)
    lin_z, lin_p = _linear_gain(wagon, V, fine)
    sweep = dict(start=START, ramp_wavelengths=RAMP_WAVELENGTHS, settle_periods=settle, fit_periods=fit)
    nl = harmonic_sweep(model, V, freqs, amps, outputs=OUT, elements=wedges, **sweep)
    visc_model = assemble(wedges_as_dampers(p, 0.5 * k_set, source="paper: seed 000, k = 1.7 t s/m per spring "
                                                                   "set, half per wedge"))
    # linear: one (small) amplitude; the deflections of the springs that replace the wedges give the amplitude
    # at which their dynamic force would reach the static preload (where a spring set would lift off)
    visc_springs = [f"{w}.z" for w in wedges]
    a_visc = min(min(amps), 0.002)  # small: the viscous vehicle's springs pull (and its wheels lift) from ~5 mm
    visc = harmonic_sweep(visc_model, V, freqs, [a_visc], outputs=OUT, elements=visc_springs,
                          **{**sweep, "settle_periods": min(settle, VISCOUS_PERIODS[0]),
                             "fit_periods": min(fit, VISCOUS_PERIODS[1])})
    xs_visc = _static_deflections(visc_model, visc_springs)
    s["lift_off"] = {
        "option": "friction_wedge lift_off = true: the spring sets carry compression only (elements/friction_wedge.py)",
        "static_deflection [mm]": dict(zip(wedges, (_static_deflections(model, wedges) * 1e3).tolist())),
    }
    lz, lp = _linear_gain(wagon, V, np.asarray(freqs))
    res.datasets["harmonic_response"] = nl
    res.datasets["harmonic_response_viscous"] = visc
    res.datasets["linear_seed000"] = xr.Dataset(
        {"bounce": ("frequency", lin_z, {"units": "m/m"}), "pitch": ("frequency", lin_p, {"units": "rad/m"})},
        coords={"frequency": ("frequency", fine, {"units": "Hz"})},
        attrs={"model": "gondola000 FreightWagonVertical, frame axes, wheel inputs with delays",
               "speed_m_per_s": V})
    nat = wagon.natural_frequencies(axes="frame")
    s["linear_bounce_frequency [Hz]"] = nat["bounce"][0]
    s["linear_galloping_frequency [Hz]"] = nat["galloping"][0]
    table = []
    for j, f in enumerate(freqs):
        row = {"f [Hz]": f, "linear_bounce [m/m]": float(lz[j]), "linear_pitch [rad/m]": float(lp[j]),
               "viscous_multibody_bounce [m/m]": float(visc["gain"].values[0, j, 0]),
               "viscous_multibody_pitch [rad/m]": float(visc["gain"].values[0, j, 1]),
               "A_lock [mm]": float(mu * G0 / (2 * np.pi * f) ** 2 * 1e3),
               "A_unbounded [mm]": float(_den_hartog_bound(mu, f, V, model) * 1e3),
               "A_liftoff_viscous [mm]": float(np.min(xs_visc / visc["gain"].values[0, j, len(OUT):]) * 1e3)}
        for i, A in enumerate(amps):
            row[f"wedge_bounce_A{A * 1e3:g}mm [m/m]"] = float(nl["gain"].values[i, j, 0])
            row[f"wedge_pitch_A{A * 1e3:g}mm [rad/m]"] = float(nl["gain"].values[i, j, 1])
            row[f"wedge_deflection_A{A * 1e3:g}mm [m/m]"] = float(nl["gain"].values[i, j, 2])
        table.append(row)
    s["harmonic_table"] = table
    failed = [str(m) for m in np.ravel(nl["failures"].values) if m] + [
        f"viscous: {m}" for m in np.ravel(visc["failures"].values) if m]
    s["harmonic_failures"] = failed  # e.g. the spring sets unloading completely at large inputs near resonance
    s["lock_up_rule"] = "A_lock = mu g / (2 pi f)^2: below it the wedges stick (sprung acceleration < mu g)"
    s["unbounded_rule"] = ("A_unbounded = (4 / pi) A_lock / |cos(2 pi L / lambda) cos(2 pi a / lambda)|: above it "
                           "the wedge friction cannot bound a resonant bounce (Den Hartog 1931; L, a half the bogie "
                           "base and wheelbase: the bounce input of the four wheels)")
    s["liftoff_viscous_rule"] = ("A_liftoff_viscous: amplitude at which the viscous multibody vehicle's first "
                                 "spring set would leave its static deflection (static deflection / its "
                                 "deflection gain): above it the linear model's springs pull")
    # loss of contact where a spring set's deflection swings by more than half its static deflection
    xs_w = np.array([s["lift_off"]["static_deflection [mm]"][w] * 1e-3 for w in wedges])
    details = []
    for i, A in enumerate(amps):
        for j, f in enumerate(freqs):
            hr = nl["half_range"].values[i, j, len(OUT):] * A
            if np.all(np.isfinite(hr)) and np.any(hr > 0.5 * xs_w):
                details.append(_contact_loss(model, V, f, A, settle, fit, wedges,
                                             float(nl["gain"].values[i, j, 0])))
    s["lift_off"]["points"] = details

    # ---------------------------------------------------------------- dynamic wheel loads on ORE B176 track
    dur = {"quick": 3.0, "default": 6.0, "full": 20.0}[mode]
    dyn = {}
    runs = {}
    for key, curve in (("tangent", False), ("curve_R600", True)):
        r, st = _dynamic_loads(model, V, dur + (4.0 if curve else 0.0), curve)
        dyn[key] = st
        runs[key] = r
    s["dynamic_wheel_loads"] = dyn
    s["wheel_names"] = names
    res.datasets["wheel_loads_tangent"] = runs["tangent"][["Q", "Y", "Q0", "s"]]
    res.datasets["wheel_loads_curve"] = runs["curve_R600"][["Q", "Y", "Q0", "s"]]

    if options.figures:
        res.figures["harmonic_response"] = _fig_harmonic(nl, visc, fine, lin_z, lin_p, mu)
        res.figures["wedge_lockup"] = _fig_lockup(nl, mu)
        res.figures["wheel_loads"] = _fig_wheels(names, Q0, dyn)
        f_b, f_g = nat["bounce"][0], nat["galloping"][0]
        res.captions.update({
            "harmonic_response": f"Carbody bounce and pitch per metre of harmonic track level at {V * 3.6:g} km/h: "
                                 f"the viscous multibody vehicle follows seed 000's linear model (resonances "
                                 f"{f_b:.2f} and {f_g:.2f} Hz); with friction wedges the small amplitudes ride "
                                 "locked (gain near the rigid-body value, no resonance), larger ones slip, and above "
                                 "the friction's bound near resonance the bolsters lift off their springs.",
            "wedge_lockup": "Wedge deflection per metre of input: near zero where the input is below the "
                            "lock-up amplitude mu g / (2 pi f)^2 (dashed), growing where the wedges slip.",
            "wheel_loads": "Static wheel loads of the offset freight (front-left wheels heaviest) and the range "
                           "of the dynamic loads over ORE B176 low-level irregularities, tangent and R = 600 m.",
        })
    return res


def _static_deflections(model, elements):
    """Static deflection [m] of vertical spring elements (friction wedges, or the ``<connection>.z`` springs of
    :func:`~raildyn.assembly.variants.wedges_as_dampers`): static force over the connection's stiffness."""
    conns = {c.name: c for c in model.description.values.connections}
    out = []
    for e in elements:
        c = conns[e] if e in conns else conns[e.rsplit(".", 1)[0]]
        k = c.k if c.type == "friction_wedge" else c.k[2]
        out.append(model.static_element_force[model.element_names.index(e)] / k)
    return np.array(out)


def _den_hartog_bound(mu, f, V, model):
    """Track amplitude [m] above which the wedges' friction cannot bound a resonant bounce: the friction of all
    sets is mu times the sprung weight, and a Coulomb force F bounds the resonance of a forced oscillator only
    while F > (pi / 4) P0 (Den Hartog, Forced vibrations with combined Coulomb and viscous friction, Trans. ASME
    53, 1931; P0 = m w^2 A_eff for base motion), ``A_eff = A |cos(2 pi L / lambda) cos(2 pi a / lambda)|`` the
    bounce input of the four wheels (``L``, ``a`` half the bogie-centre distance and half the wheelbase)."""
    x = np.sort(list(model.wheelset_positions().values()))
    L = 0.25 * (x[-1] + x[-2] - x[0] - x[1])
    a = 0.25 * (x[-1] - x[-2] + x[1] - x[0])
    lam = V / f
    filt = abs(np.cos(2 * np.pi * L / lam) * np.cos(2 * np.pi * a / lam))
    return 4.0 / np.pi * mu * G0 / (2 * np.pi * f) ** 2 / max(filt, 1e-9)


def _contact_loss(model, V, f, A, settle, fit, wedges, gain_sweep):
    """One harmonic run (the track of harmonic_sweep) at frequency ``f`` [Hz] and amplitude ``A`` [m], and the
    loss of contact over the fitted periods: per spring set the fraction of time it carries less than 1 % of its
    static force and how far the bolster rises above the springs' free length; per wheel the smallest and
    largest Q / Q0 and the fraction of time below 1 % of Q0 (off the rail); the force balance (mean total wheel
    load over whole periods against the vehicle's weight)."""
    from raildyn.analysis.harmonic import first_harmonic
    from raildyn.simulate import simulate
    from raildyn.track.irregularity import HarmonicIrregularity
    from raildyn.track.layout import TrackLayout

    lo, hi = model.track_extent()
    lam = V / f
    irr = HarmonicIrregularity(float(A), float(lam), start=START, ramp=RAMP_WAVELENGTHS * lam)
    t_fit = (START + RAMP_WAVELENGTHS * lam - lo) / V + settle / f
    duration = t_fit + fit / f
    lay = TrackLayout().tangent(V * duration + hi + 200.0)
    lay.irregularities = {"vertical": irr}
    dt = min(0.001, 1.0 / (200 * f))  # fine enough for the impacts of the landing bolster in the wheel loads
    res = simulate(model, lay, V, duration, dt_out=dt, outputs=("bodies", "wheels", "suspension", "states"))
    out = {"f [Hz]": f, "A [mm]": A * 1e3, "status": res.status}
    if res.status != "ok":
        out["message"] = res.message
        return out
    ds = res.dataset
    t = ds["time"].values
    m = t >= t_fit - 1e-9
    F0 = model.static_element_force[[model.element_names.index(w) for w in wedges]]
    xs = _static_deflections(model, wedges)
    F = ds["force"].sel(element=wedges).values[m]
    D = ds["deflection"].sel(element=wedges).values[m]
    Q = ds["Q"].values[m]
    Q0 = ds["Q0"].values
    W = float(np.sum(model.B[:, 0])) * G0
    z = ds["z"].sel(body="carbody").values[m]
    out.update({
        "bounce_gain [m/m]": abs(first_harmonic(t[m], z, f)) / A,
        "bounce_gain_sweep [m/m]": gain_sweep,
        "carbody_z_max [mm]": float(z.max() * 1e3), "carbody_z_min [mm]": float(z.min() * 1e3),
        "spring_unloaded_fraction [-]": {w: float(np.mean(F[:, k] < 0.01 * F0[k])) for k, w in enumerate(wedges)},
        "lift_above_free_length_max [mm]": {w: float(max(0.0, (D[:, k] - xs[k]).max()) * 1e3)
                                            for k, w in enumerate(wedges)},
        "spring_force_max / F0 [-]": {w: float(F[:, k].max() / F0[k]) for k, w in enumerate(wedges)},
        "wheel_Q_min / Q0 [-]": float((Q / Q0).min()), "wheel_Q_max / Q0 [-]": float((Q / Q0).max()),
        "wheel_off_rail_fraction [-]": dict(zip(model.wheel_names(), np.mean(Q < 0.01 * Q0, axis=0).tolist())),
        "force_balance [-]": _force_balance(model, t[m], Q, ds["x"].values[m], W),
    })
    return out


def _force_balance(model, t, Q, x, W):
    """Vertical momentum balance of the whole vehicle over ``t`` [s]: ``(int sum Q dt - W T - dp) / (W T)``
    [-], ``dp`` the change of the bodies' vertical momentum ``sum m_i z_i'`` over the interval, ``W`` [N] the
    weight: zero for a right-hand side whose contact and gravity forces balance (tangent, level track)."""
    nb = len(model.bodies)
    masses = model.B[:, 0]
    p = x[:, 5 * nb + 1:10 * nb:5] @ masses  # vertical velocities of every body
    T = t[-1] - t[0]
    return float((np.trapezoid(Q.sum(axis=1), t) - W * T - (p[-1] - p[0])) / (W * T))


def _fig_harmonic(nl, visc, fine, lin_z, lin_p, mu):
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    f = nl["frequency"].values
    for ax, k, lin, unit, title in ((axs[0], 0, lin_z, "m/m", "bounce z"), (axs[1], 1, lin_p, "rad/m",
                                                                           "galloping (pitch) phi_y")):
        ax.plot(fine, lin, "k-", lw=1.2, label="seed 000 linear model (k = 1.7 t s/m)")
        ax.plot(f, visc["gain"].values[0, :, k], "ks", mfc="none", ms=7, label="multibody, viscous wedges")
        for i, A in enumerate(nl["amplitude"].values):
            ax.plot(f, nl["gain"].values[i, :, k], "o-", ms=5, label=f"friction wedges, A = {A * 1e3:g} mm")
        ax.set_xlabel("frequency f = V / wavelength [Hz]")
        ax.set_ylabel(f"|first harmonic| / A [{unit}]")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Response to a harmonic vertical track level, {nl.attrs['speed_m_per_s'] * 3.6:g} km/h "
                 f"(wedge mu = {mu:g})")
    fig.tight_layout()
    return fig


def _fig_lockup(nl, mu):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2))
    f = nl["frequency"].values
    for i, A in enumerate(nl["amplitude"].values):
        ax.plot(f, nl["gain"].values[i, :, 2], "o-", label=f"A = {A * 1e3:g} mm")
    ax2 = ax.twinx()
    ff = np.linspace(max(0.5, f.min() * 0.8), f.max() * 1.2, 100)
    ax2.plot(ff, mu * G0 / (2 * np.pi * ff) ** 2 * 1e3, "k--", lw=1, label="A_lock = mu g / (2 pi f)^2")
    ax2.set_ylabel("lock-up amplitude [mm]")
    ax2.legend(fontsize=7, loc="upper right")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("wedge deflection / A [m/m]")
    ax.set_title(f"Friction-wedge motion ({nl['output'].values[2]})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig


def _fig_wheels(names, Q0, dyn):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.2))
    x = np.arange(len(names))
    ax.bar(x, Q0 / 1e3, 0.5, color="0.8", label="static (assembly statics)")
    for k, (key, st) in enumerate(dyn.items()):
        lo, hi = np.asarray(st["Q_min [kN]"]), np.asarray(st["Q_max [kN]"])
        ax.errorbar(x + (k - 0.5) * 0.25, 0.5 * (lo + hi), yerr=0.5 * (hi - lo), fmt="none", capsize=4, lw=2,
                    color=f"C{k}", label=f"dynamic range, {key.replace('_', ' ')}")
    ax.set_xticks(x, [n.replace("wheelset", "ws") for n in names], rotation=30, fontsize=8)
    ax.set_ylabel("wheel load Q [kN]")
    ax.set_title("Wheel loads with the offset freight (x0 = 1.0 m, b0 = 0.1 m)")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


#: What to look for in each figure (the runner's own captions, with this run's numbers, take precedence).
CAPTIONS = {
    "harmonic_response": (
        "Carbody bounce and pitch (galloping) per metre of harmonic vertical track input against frequency, at "
        "several amplitudes, beside seed 000's equivalent viscous model: the viscous multibody vehicle follows "
        "it; with friction wedges small amplitudes lock the springs (no resonance), larger ones slip, and near "
        "resonance above Den Hartog's bound the bolsters lift off their springs (loss of contact in the summary)."),
    "wedge_lockup": (
        "Deflection of the friction-wedge spring sets per metre of input against frequency: near zero below the "
        "lock-up amplitude mu g / (2 pi f)^2 (dashed), where the wedges stick, and growing once they slip."),
    "wheel_loads": (
        "Static wheel loads with the offset freight of seed 000 (x0, b0: the front-left wheels heaviest) and the "
        "range of the dynamic wheel loads over ORE B176 irregularities on tangent track and in the R = 600 m "
        "curve, against the static values."),
}

CASE = Case(
    name="gondola000-nonlinear",
    description="the seed 000 gondola on friction-wedge bogies as a multibody vehicle: bounce and galloping "
                "against frequency and amplitude beside the equivalent viscous model, static and dynamic wheel "
                "loads with the offset freight",
    params="gondola000_wagon",
    seed="000",
    runner=run,
    captions=CAPTIONS,
)
