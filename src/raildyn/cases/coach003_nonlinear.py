"""Case ``coach003-nonlinear``: the seed 003 coach as a full nonlinear vehicle (vehicle file ``coach003``).

The 17-DOF linear model of seed 003 (case ``dumitriu2015``) and the same coach assembled in full (carbody, two
bogie frames, four wheelsets, 5 coordinates each; S1002 wheels on UIC60 rails, multi-point Hertz contact,
Polach's creep law):

1. Linear cross-check: the full vehicle linearised with the 17-DOF model's contact assumptions
   (:class:`raildyn.assembly.linear_contact.EquivalentContact`) against the 17-DOF model; and linearised from
   its contact tables (1:40, and 1:20 in the full mode).
2. Nonlinear critical speed on tangent track: a ramp down from a kicked hunting motion (:func:`raildyn.analysis.
   ramp`), a ramp up from a small kick, and constant-speed continuation down the limit-cycle branch to its fold
   (:func:`raildyn.analysis.continuation`); the bifurcation diagram (A_y of each wheelset and the carbody).
3. Curving: R = 600, 1000, 3000 m at cant deficiencies 0, 100, 150 mm (cant 50 mm): wheelset offsets, attack
   angles, wheel forces, in the steady curve.
4. Ride over ORE B176 alignment (low level) at 160 and 200 km/h: lateral carbody floor accelerations, Sperling's
   Wz and the Wd-weighted RMS of EN 12299 from the nonlinear run, beside the 17-DOF random response (PSD route)
   on the same spectrum and wavelength band, and beside the same coach linearised from its contact tables with
   the track inputs of its right-hand side (random response, and time response over the same track), which
   splits the difference into input kinematics, contact and statistical scatter.

Options: ``quick`` (tests: the smallest grids), default (a few minutes), ``extra["full"] = True`` (all grids).
"""

from __future__ import annotations

import math

import numpy as np

from raildyn.cases import Case
from raildyn.results import CaseResult
from raildyn.units import G0

KMH = 3.6
#: lateral kick [m/s] of the wheelsets (alternating signs) that puts the coach on its hunting attractor
KICK = {"wheelset1.y:vel": 0.3, "wheelset2.y:vel": -0.3, "wheelset3.y:vel": 0.3, "wheelset4.y:vel": -0.3}
#: the same, small: a perturbation of the stationary solution for the ramp up
SMALL_KICK = {k: v / 30 for k, v in KICK.items()}
WHEELSETS = ("wheelset1", "wheelset2", "wheelset3", "wheelset4")
BODIES = ("carbody", *WHEELSETS)
#: cant of the curves [m] (the deficiencies are reached by the speed)
CANT = 0.05
#: floor points of the 17-DOF model (dumitriu2015 carbody.pivot_half_distance, floor_depth)
FLOOR_X = {"centre": 0.0, "front": 9.5, "rear": -9.5}
#: threshold [m] of A_y above which a window counts as hunting
HUNT = 1e-3


# ------------------------------------------------------------------------------------------ vehicles
def vehicle(p, inclination: float | None = None):
    """The coach assembled from the vehicle file ``p`` (ParameterSet), optionally at another rail
    inclination [-] (e.g. 1/20)."""
    from raildyn.assembly import assemble

    if inclination is not None:
        p = p.with_values({"contact.rail_inclination": inclination}, source="user: case coach003-nonlinear variant")
    return assemble(p)


def linear_critical_speeds(model, reference, *, rng=(100 / KMH, 350 / KMH)) -> dict:
    """Linear critical speeds [km/h] and frequencies [Hz]: the 17-DOF model, the full model with the 17-DOF
    contact (EquivalentContact.from_bogie_lateral) and the full model from its contact tables."""
    from raildyn.analysis.stability import critical_speed
    from raildyn.assembly.linear_contact import EquivalentContact

    ec = EquivalentContact.from_bogie_lateral(reference)
    out = {}
    for name, m in (("17-DOF model", reference),
                    ("full model, 17-DOF contact", lambda V: model.linear_system(V, contact=ec)),
                    ("full model, contact tables", model)):
        cs = critical_speed(m, rng, n_bracket=8)
        out[name] = {"speed_kmh": cs.speed_kmh, "frequency_hz": cs.frequency, "mode": cs.mode, "status": cs.status}
    return out


# ------------------------------------------------------------------------------------------ stability
def tangent():
    from raildyn.track.layout import TrackLayout

    return TrackLayout().tangent(40000.0)


def stability(model, *, down=(80.0, 40.0), up=(66.0, 80.0), rate=1.0, up_rate=0.5,
              speeds=(80, 75, 70, 65, 60, 55, 50, 45), hold=6.0, window=2.0):
    """Ramp down (``rate`` [m/s^2]) from a kicked hunting motion, ramp up (``up_rate``) from a small kick just
    below the linear critical speed, continuation down the branch. Returns (ramp down, ramp up or None,
    continuation)."""
    from raildyn.analysis import continuation, ramp

    tr = tangent()
    rd = ramp(model, tr, down, rate=rate, hold=3.0, kick=KICK, window=1.0, bodies=list(BODIES))
    ru = ramp(model, tr, up, rate=up_rate, hold=2.0, kick=SMALL_KICK, window=1.0,
              bodies=list(BODIES)) if up else None
    co = continuation(model, tr, list(speeds), kick=KICK, settle=4.0, hold=hold, window=window, bodies=list(BODIES))
    return rd, ru, co


def stability_summary(rd, ru, co) -> dict:
    out = {}
    lo, hi = rd.speed_range(HUNT, "wheelset1")
    out["ramp_down_hunting_ends [km/h]"] = lo * KMH
    if ru is not None:
        out["ramp_up_departure [km/h]"] = ru.departure(HUNT, "wheelset1") * KMH
        out["ramp_up_stability_limit [km/h]"] = ru.stability_limit("wheelset1") * KMH
    last, off = co.fold("wheelset1", threshold=HUNT)
    out["continuation_last_on_branch [km/h]"] = last * KMH
    out["continuation_first_off_branch [km/h]"] = off * KMH
    a = co.to_xarray()["A_y"].sel(body="wheelset1").values
    out["continuation_A_y_wheelset1 [mm]"] = [float(x) * 1e3 for x in a]
    out["continuation_speeds [km/h]"] = [float(v) * KMH for v in co.to_xarray()["speed"].values]
    out["continuation_status"] = co.status
    return out


# ------------------------------------------------------------------------------------------ curving
def curving_speed(radius, deficiency, cant=CANT):
    """Speed [m/s] at which a curve of ``radius`` [m] and ``cant`` [m] has the cant deficiency
    ``deficiency`` [m]: ``V^2 / R = g (cant + deficiency) / b_r`` (b_r rail-centre distance)."""
    from raildyn.track.layout import RAIL_CENTRES

    return math.sqrt(radius * G0 * (cant + deficiency) / RAIL_CENTRES)


def curving(model, radii=(600.0, 1000.0, 3000.0), deficiencies=(0.0, 0.10, 0.15), *, settle=3.0, average=1.5):
    """Steady curving: curve entry (20 m tangent, 40 m transition) then ``settle`` [s] in the full curve; the
    means over the last ``average`` [s]. Returns an xarray Dataset over (radius, deficiency, wheelset / wheel)."""
    import xarray as xr

    from raildyn import simulate
    from raildyn.track.layout import TrackLayout

    nr, nd = len(radii), len(deficiencies)
    wheels = model.wheel_names()
    y = np.full((nr, nd, 4), np.nan)
    psi = np.full((nr, nd, 4), np.nan)
    Q = np.full((nr, nd, len(wheels)), np.nan)
    Y = np.full_like(Q, np.nan)
    ang = np.full_like(Q, np.nan)
    speed = np.full((nr, nd), np.nan)
    status = np.full((nr, nd), "", dtype=object)
    for i, R in enumerate(radii):
        for j, d in enumerate(deficiencies):
            V = curving_speed(R, d)
            speed[i, j] = V
            lay = TrackLayout.curve_entry(R, CANT, tangent=20.0, transition=40.0, curve=V * (settle + 2.0) + 40.0)
            dur = (20.0 + 40.0 + 10.0) / V + settle
            r = simulate(model, lay, V, dur, outputs=("bodies", "wheels"), dt_out=0.01)
            status[i, j] = r.status
            if r.status != "ok":
                continue
            ds = r.dataset
            m = ds["time"] >= ds["time"].values[-1] - average
            y[i, j] = ds["y"].sel(body=list(WHEELSETS)).where(m).mean("time").values
            psi[i, j] = ds["psi"].sel(body=list(WHEELSETS)).where(m).mean("time").values
            Q[i, j] = ds["Q"].where(m).mean("time").values
            Y[i, j] = ds["Y"].where(m).mean("time").values
            ang[i, j] = ds["contact_angle"].where(m).mean("time").values
    return xr.Dataset(
        {"y": (("radius", "deficiency", "wheelset"), y, {"units": "m", "long_name": "wheelset lateral offset"}),
         "psi": (("radius", "deficiency", "wheelset"), psi, {"units": "rad", "long_name": "attack angle"}),
         "Q": (("radius", "deficiency", "wheel"), Q, {"units": "N"}),
         "Y": (("radius", "deficiency", "wheel"), Y, {"units": "N"}),
         "contact_angle": (("radius", "deficiency", "wheel"), ang, {"units": "rad"}),
         "speed": (("radius", "deficiency"), speed, {"units": "m/s"}),
         "status": (("radius", "deficiency"), status.astype(str))},
        coords={"radius": list(radii), "deficiency": list(deficiencies), "wheelset": list(WHEELSETS),
                "wheel": wheels},
        attrs={"cant_m": CANT, "settle_s": settle, "average_s": average,
               "description": "steady curving, means over the last seconds in the full curve"})


# ------------------------------------------------------------------------------------------ ride
def floor_acceleration(ds, x, h_p):
    """Lateral floor acceleration [m/s^2] of the carbody at ``x`` [m] ahead of its centre and ``h_p`` [m] below
    its centre of mass, ``a = y'' + x psi'' + h_p phi_x''`` (the 17-DOF model's floor point), from the sampled
    velocities (central differences)."""
    t = ds["time"].values
    c = ds.sel(body="carbody")
    v = c["y_dot"].values + x * c["psi_dot"].values + h_p * c["phi_x_dot"].values
    return np.gradient(v, t)


def ride(model, reference, speeds_kmh=(160.0, 200.0), *, duration=100.0, skip=4.0, quality="low", seed=3,
         scale=1.0):
    """Ride over ORE B176 alignment (``quality`` level times ``scale`` in amplitude, i.e. its level constant ``A``
    times ``scale^2``; 3-100 m, the layout's synthesis) at each speed: the
    nonlinear run's lateral floor accelerations (centre, above the bogies), Sperling Wz (lateral) and the
    Wd-weighted RMS (EN 12299), beside

    - the 17-DOF model's random response to the same spectrum and band (``reference``, its ``alignment_creep``
      as given, and the same model with the other convention: ``rms_17dof_other``);
    - the random response of the same coach linearised from its contact tables about the running state, with
      the track inputs of the compiled right-hand side (:func:`raildyn.assembly.track_inputs.with_track_inputs`;
      ``rms_linear``): what the nonlinear run tends to for small amplitudes and long records;
    - that linearisation's exact time response over the same realisation and window (``rms_linear_record``):
      the nonlinear run without its contact nonlinearity, with the same statistical scatter."""
    import xarray as xr

    from raildyn import simulate
    from raildyn.analysis import random_response
    from raildyn.analysis.time import time_response
    from raildyn.assembly.track_inputs import with_track_inputs
    from raildyn.comfort.iso2631 import weighted_rms
    from raildyn.comfort.sperling import sperling, sperling_from_psd
    from raildyn.comfort.weighting import weighting_response
    from raildyn.models import BogieVehicleLateral
    from raildyn.track.irregularity import OREB176
    from raildyn.track.layout import TrackLayout

    spec = OREB176("alignment", quality)
    if scale != 1.0:
        spec = OREB176("alignment", quality, A=spec.meta["A"] * scale**2)
    h_p = reference.values.h_p
    other = BogieVehicleLateral(reference.params, gravity=reference.gravity,
                                alignment_creep="relative" if reference.alignment_creep == "printed" else "printed")
    pts = list(FLOOR_X)
    points = {f"floor.{p}": ("carbody", FLOOR_X[p], -h_p) for p in pts}
    n = len(speeds_kmh)
    keys = ("rms_nl", "rms_17", "rms_17o", "rms_lin", "rms_rec", "wz_nl", "wz_17", "wd_nl", "wd_17")
    out = {k: np.full((n, len(pts)), np.nan) for k in keys}
    ymax = np.full((n, 4), np.nan)
    angmax = np.full(n, np.nan)
    status = []
    psd_f, psd_nl, psd_17, psd_lin = [], [], [], []
    lo, hi = model.track_extent()
    for i, vk in enumerate(speeds_kmh):
        V = vk / KMH
        lay = TrackLayout().tangent(V * (duration + 5.0) + 200.0)
        lay.irregularities = {"alignment": spec}
        lay.seed = seed
        r = simulate(model, lay, V, duration, outputs=("bodies", "wheels"), dt_out=0.005)
        status.append(r.status)
        wl = lay.wavelengths
        freqs = np.geomspace(V / max(wl), V / min(wl), 600)
        acc = [f"floor.{p}:acc" for p in pts]
        rr = random_response(reference.linear_system(V), {"track.alignment": spec}, V, freqs, acc)
        rro = random_response(other.linear_system(V), {"track.alignment": spec}, V, freqs, acc)
        lin = with_track_inputs(model, V, x0="running", points=points)
        rrl = random_response(lin, {"track.alignment": spec}, V, freqs, acc)
        for k, p in enumerate(pts):
            ps = rr.psd[:, k]
            out["rms_17"][i, k] = rr.rms[f"floor.{p}:acc"]
            out["rms_17o"][i, k] = rro.rms[f"floor.{p}:acc"]
            out["rms_lin"][i, k] = rrl.rms[f"floor.{p}:acc"]
            out["wz_17"][i, k] = sperling_from_psd(freqs, ps, "lateral").wz
            out["wd_17"][i, k] = float(np.sqrt(np.trapezoid(ps * np.abs(weighting_response("Wd", freqs)) ** 2,
                                                            freqs)))
        # the linearisation over the same track as the run (simulate's table: ds 0.25 m from s_min)
        tab = lay.tabulate(ds=0.25, s_min=min(lo, 0.0) - 50.0,
                           s_max=max(V * duration + max(hi, 0.0) + 200.0, lay.length + 50.0))
        tl = np.arange(0.0, duration + 1e-9, 0.005)
        u = np.column_stack([np.interp(V * tl + x, tab.s, tab.alignment) for x in model.wheelset_positions().values()])
        yl = time_response(lin, u, tl, outputs=acc).y[tl >= skip]
        out["rms_rec"][i] = np.sqrt(np.mean((yl - yl.mean(axis=0)) ** 2, axis=0))
        if r.status != "ok":
            continue
        ds = r.dataset
        t = ds["time"].values
        keep = t >= skip
        fs = 1.0 / float(t[1] - t[0])
        for k, p in enumerate(pts):
            a = floor_acceleration(ds, FLOOR_X[p], h_p)[keep]
            a = a - a.mean()
            out["rms_nl"][i, k] = float(np.sqrt(np.mean(a**2)))
            out["wz_nl"][i, k] = sperling(a, fs, "lateral").wz
            out["wd_nl"][i, k] = weighted_rms(a, fs, "Wd")
            if p == "centre":
                res = sperling(a, fs, "lateral")
                psd_f.append(res.freqs)
                psd_nl.append(res.psd)
                psd_17.append(np.interp(res.freqs, freqs, rr.psd[:, k], left=np.nan, right=np.nan))
                psd_lin.append(np.interp(res.freqs, freqs, rrl.psd[:, k], left=np.nan, right=np.nan))
        ymax[i] = np.abs(ds["y"].sel(body=list(WHEELSETS)).values[keep]).max(axis=0)
        angmax[i] = float(np.abs(ds["contact_angle"].values[keep]).max())
    unit = {"units": "m/s^2"}
    ds = xr.Dataset(
        {"rms_nonlinear": (("speed", "point"), out["rms_nl"], unit),
         "rms_17dof": (("speed", "point"), out["rms_17"],
                       {**unit, "alignment_creep": reference.alignment_creep}),
         "rms_17dof_other": (("speed", "point"), out["rms_17o"], {**unit, "alignment_creep": other.alignment_creep}),
         "rms_linear": (("speed", "point"), out["rms_lin"],
                        {**unit, "long_name": "random response of the coach linearised from its contact tables"}),
         "rms_linear_record": (("speed", "point"), out["rms_rec"],
                               {**unit, "long_name": "that linearisation over the same track and window"}),
         "wz_nonlinear": (("speed", "point"), out["wz_nl"]), "wz_17dof": (("speed", "point"), out["wz_17"]),
         "wd_rms_nonlinear": (("speed", "point"), out["wd_nl"], unit),
         "wd_rms_17dof": (("speed", "point"), out["wd_17"], unit),
         "wheelset_y_max": (("speed", "wheelset"), ymax, {"units": "m"}),
         "contact_angle_max": ("speed", angmax, {"units": "rad"}),
         "status": ("speed", np.array(status, dtype=str))},
        coords={"speed": ("speed", np.asarray(speeds_kmh, float), {"units": "km/h"}), "point": pts,
                "wheelset": list(WHEELSETS)},
        attrs={"spectrum": spec.name, "wavelengths_m": str(tuple(TrackLayout().wavelengths)), "duration_s": duration,
               "skip_s": skip, "seed": seed, "floor_depth_m": h_p, "amplitude_scale": scale})
    spectra = (psd_f, psd_nl, psd_17, psd_lin)
    return ds, spectra


# ------------------------------------------------------------------------------------------ figures
def plot_bifurcation_with_linear(rd, ru, co, linear: dict, variant=None):
    fig = co.plot(*(x for x in (rd, ru) if x is not None), bodies=list(BODIES),
                  title="coach003 on tangent track (S1002 / UIC60 1:40): A_y against speed")
    colours = {"full model, contact tables": "k", "17-DOF model": "tab:red"}
    for ax in fig.axes:
        for name, c in colours.items():
            v = linear[name]["speed_kmh"] / KMH
            if math.isfinite(v):
                ax.axvline(v, color=c, ls="--", lw=1, label=f"linear critical speed, {name}")
        if variant is not None and math.isfinite(variant):
            ax.axvline(variant / KMH, color="tab:green", ls=":", lw=1, label="linear, contact tables 1:20")
    fig.axes[0].legend(fontsize=6, loc="upper left")
    return fig


def plot_curving(ds):
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(14, 4.2))
    d_mm = ds["deficiency"].values * 1e3
    for R in ds["radius"].values:
        c = ds.sel(radius=R)
        axs[0].plot(d_mm, c["y"].sel(wheelset="wheelset1") * 1e3, "o-", label=f"R {R:g} m, wheelset 1")
        axs[0].plot(d_mm, c["y"].sel(wheelset="wheelset2") * 1e3, "s--", label=f"R {R:g} m, wheelset 2")
        axs[1].plot(d_mm, c["psi"].sel(wheelset="wheelset1") * 1e3, "o-", label=f"R {R:g} m, wheelset 1")
        axs[1].plot(d_mm, c["psi"].sel(wheelset="wheelset2") * 1e3, "s--", label=f"R {R:g} m, wheelset 2")
        axs[2].plot(d_mm, c["Y"].sel(wheel="wheelset1.right") * 1e-3, "o-", label=f"R {R:g} m, Y outer")
        axs[2].plot(d_mm, c["Q"].sel(wheel="wheelset1.right") * 1e-3, "^:", label=f"R {R:g} m, Q outer")
    for ax, lab in zip(axs, ("wheelset lateral offset [mm]", "attack angle [mrad]",
                             "leading outer wheel force [kN]")):
        ax.set_xlabel("cant deficiency [mm]")
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    fig.suptitle(f"Steady curving of coach003 (cant {CANT * 1e3:g} mm; curves to the left, outer = right wheel)")
    fig.tight_layout()
    return fig


def plot_ride(ds, spectra):
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2))
    f, pn, p17, plin = spectra
    for k, vk in enumerate(ds["speed"].values[:len(f)]):
        axs[0].semilogy(f[k], pn[k], lw=0.8, label=f"nonlinear, {vk:g} km/h")
        axs[0].semilogy(f[k], p17[k], "--", lw=1.2, label=f"17-DOF PSD, {vk:g} km/h")
        axs[0].semilogy(f[k], plin[k], ":", lw=1.2, label=f"linearised from the tables, {vk:g} km/h")
    axs[0].set_xlim(0, 10)
    axs[0].set_ylim(1e-8, 1e-1)
    axs[0].set_xlabel("frequency [Hz]")
    axs[0].set_ylabel("lateral floor acceleration PSD, centre [(m/s^2)^2/Hz]")
    axs[0].grid(True, which="both", alpha=0.3)
    axs[0].legend(fontsize=7)
    pts = list(ds["point"].values)
    w = 0.2
    xs = np.arange(len(pts))
    for k, vk in enumerate(ds["speed"].values):
        axs[1].bar(xs + (2 * k - 1) * w - w / 2, ds["wz_nonlinear"][k], w, label=f"nonlinear {vk:g} km/h")
        axs[1].bar(xs + (2 * k - 1) * w + w / 2, ds["wz_17dof"][k], w, label=f"17-DOF {vk:g} km/h", alpha=0.6)
    axs[1].set_xticks(xs, pts)
    axs[1].set_ylabel("Sperling Wz, lateral [-]")
    axs[1].legend(fontsize=7)
    axs[1].grid(True, axis="y", alpha=0.3)
    fig.suptitle(f"Ride over {ds.attrs['spectrum']}, wavelengths {ds.attrs['wavelengths_m']} m")
    fig.tight_layout()
    return fig


# ------------------------------------------------------------------------------------------ the case
def run(p, options) -> CaseResult:
    from raildyn.models import BogieVehicleLateral

    full = bool(options.extra.get("full", False))
    quick = options.quick and not full
    res = CaseResult("coach003-nonlinear")
    reference = BogieVehicleLateral("dumitriu2015")
    model = vehicle(p)
    s = res.summary
    s["mode"] = "full" if full else ("quick" if quick else "default")
    s["creep_law"] = model.creep_law
    linear = linear_critical_speeds(model, reference)
    for k, v in linear.items():
        s[f"linear_critical_speed, {k} [km/h]"] = v["speed_kmh"]
        s[f"linear_critical_frequency, {k} [Hz]"] = v["frequency_hz"]
    variant = float("nan")
    if full:
        from raildyn.analysis.stability import critical_speed

        m20 = vehicle(p, 1 / 20)
        cs20 = critical_speed(m20, (60 / KMH, 400 / KMH), n_bracket=10)
        variant = cs20.speed_kmh
        s["linear_critical_speed, full model, contact tables 1:20 [km/h]"] = variant
    # stability
    if quick:
        rd, ru, co = stability(model, down=(75.0, 60.0), up=None, rate=3.0, speeds=(75, 65), hold=3.0, window=1.0)
    elif full:
        rd, ru, co = stability(model, speeds=(80, 75, 70, 67, 65, 64, 63, 62, 61, 60, 55))
    else:
        rd, ru, co = stability(model, down=(80.0, 40.0), up=None, rate=2.0, speeds=(80, 67, 64, 60), hold=5.0)
    s.update(stability_summary(rd, ru, co))
    res.datasets["bifurcation_continuation"] = co.to_xarray()
    res.datasets["bifurcation_ramp_down"] = rd.to_xarray()
    if ru is not None:
        res.datasets["bifurcation_ramp_up"] = ru.to_xarray()
    if full:
        rd20, _, co20 = stability(m20, down=(80.0, 30.0), up=None, speeds=(80, 70, 60, 50, 45, 40, 35))
        s.update({k.replace("[", "1:20 ["): v for k, v in stability_summary(rd20, None, co20).items()})
        res.datasets["bifurcation_continuation_1to20"] = co20.to_xarray()
    # curving
    if quick:
        cu = curving(model, radii=(1000.0,), deficiencies=(0.10,), settle=1.5, average=0.5)
    elif full:
        cu = curving(model)
    else:
        cu = curving(model, radii=(1000.0,), settle=2.0, average=1.0)
    res.datasets["curving"] = cu
    for R in cu["radius"].values:
        for d in cu["deficiency"].values:
            c = cu.sel(radius=R, deficiency=d)
            key = f"R {R:g} m, deficiency {d * 1e3:g} mm"
            s[f"curving {key}: wheelset1 y [mm]"] = float(c["y"].sel(wheelset="wheelset1")) * 1e3
            s[f"curving {key}: wheelset1 attack angle [mrad]"] = float(c["psi"].sel(wheelset="wheelset1")) * 1e3
            s[f"curving {key}: wheelset1 outer Y [kN]"] = float(c["Y"].sel(wheel="wheelset1.right")) * 1e-3
            s[f"curving {key}: wheelset1 outer Q [kN]"] = float(c["Q"].sel(wheel="wheelset1.right")) * 1e-3
    # ride
    if quick:
        rds, spectra = ride(model, reference, (160.0,), duration=6.0, skip=2.0)
    else:
        rds, spectra = ride(model, reference, (160.0, 200.0), duration=300.0 if full else 100.0)
    res.datasets["ride"] = rds
    for k, vk in enumerate(rds["speed"].values):
        for pt in rds["point"].values:
            for var, lab in (("wz", "Wz lateral [-]"), ("wd_rms", "Wd RMS [m/s^2]")):
                nl = float(rds[f"{var}_nonlinear"].sel(point=pt)[k])
                li = float(rds[f"{var}_17dof"].sel(point=pt)[k])
                s[f"ride {vk:g} km/h, {pt}: {lab}, nonlinear / 17-DOF"] = [nl, li]
            c = {v: float(rds[v].sel(point=pt)[k]) for v in ("rms_nonlinear", "rms_17dof", "rms_17dof_other",
                                                              "rms_linear", "rms_linear_record")}
            s[f"ride {vk:g} km/h, {pt}: a_y RMS [m/s^2], nonlinear / 17-DOF"] = [c["rms_nonlinear"], c["rms_17dof"]]
            s[f"ride {vk:g} km/h, {pt}: a_y RMS [m/s^2], 17-DOF {rds['rms_17dof_other'].attrs['alignment_creep']} "
              "alignment creep / linearised from the tables (random) / linearised, same track and window"] = [
                c["rms_17dof_other"], c["rms_linear"], c["rms_linear_record"]]
            s[f"ride {vk:g} km/h, {pt}: a_y RMS ratio nonlinear / linearised same track (contact nonlinearity)"] = \
                c["rms_nonlinear"] / c["rms_linear_record"]
            s[f"ride {vk:g} km/h, {pt}: a_y RMS ratio linearised same track / random (scatter of the record)"] = \
                c["rms_linear_record"] / c["rms_linear"]
            s[f"ride {vk:g} km/h, {pt}: a_y RMS ratio linearised (tables) / 17-DOF"] = c["rms_linear"] / c["rms_17dof"]
        s[f"ride {vk:g} km/h: max |wheelset y| [mm]"] = float(np.nanmax(rds["wheelset_y_max"][k])) * 1e3
    bad = [str(x) for x in list(co.to_xarray()["status"].values) + list(cu["status"].values.ravel())
           + list(rds["status"].values) if str(x) not in ("ok", "not run")]
    if rd.status != "ok":
        bad.append(f"ramp down: {rd.status}")
    if bad:
        res.status = "some runs ended early: " + "; ".join(bad)
    if options.figures:
        res.figures["bifurcation"] = plot_bifurcation_with_linear(rd, ru, co, linear, variant)
        res.captions["bifurcation"] = (
            "Lines with markers: constant-speed continuation down the hunting branch (fold shaded); dots: ramps "
            "(1 s windows). Dashed: linear critical speeds from the contact tables (black) and of the 17-DOF "
            "model (red). Hunting that survives below the linear critical speed is a subcritical Hopf "
            "bifurcation: between the fold and the linear critical speed both the stationary solution and the "
            "limit cycle are stable.")
        res.figures["curving"] = plot_curving(cu)
        res.captions["curving"] = (
            "Means over the last second(s) in the full curve (negative offsets: towards the outer rail). On "
            "R = 600 m and 1000 m the leading wheelset runs at its flange (about -6 mm) at every cant deficiency, "
            "with a large attack angle and lateral force; the outer wheel load Q grows with the deficiency.")
        res.figures["ride"] = plot_ride(rds, spectra)
        res.captions["ride"] = (
            "Lateral floor acceleration at the carbody centre: periodogram of the nonlinear run (thin), the "
            "17-DOF model's PSD on the same ORE B176 alignment spectrum and band (dashed) and the PSD of the coach "
            "linearised from its contact tables with the track inputs of the nonlinear right-hand side (dotted); "
            "right: Sperling Wz at the three floor points of seed 003.")
    return res


#: What to look for in each figure (the runner's own captions, with this run's numbers, take precedence).
CAPTIONS = {
    "bifurcation": (
        "Hunting bifurcation of the seed 003 coach on S1002 / UIC60: A_y of the wheelsets and the carbody against "
        "speed from constant-speed continuation (lines) and ramps (dots), with the linear critical speeds from the "
        "contact tables and of the 17-DOF model (dashed). Hunting below the linear critical speed means a "
        "subcritical Hopf bifurcation with two stable attractors."),
    "curving": (
        "Quasi-static curving on R = 600, 1000 and 3000 m at several cant deficiencies: mean wheelset offsets, "
        "attack angles, lateral forces and wheel loads in the full curve. Look for the leading wheelset at its "
        "flange on the tight radii and the outer wheel load growing with the deficiency."),
    "ride": (
        "Ride over ORE B176 alignment: lateral floor acceleration spectra of the nonlinear run beside the 17-DOF "
        "model's random response on the same spectrum, and Sperling Wz at the three floor points of seed 003; "
        "the two models should agree where the contact stays on the tread."),
}

CASE = Case(
    name="coach003-nonlinear",
    description="the seed 003 coach in full, nonlinear: linear cross-check with the 17-DOF model, hunting "
                "bifurcation (ramp, continuation), curving, ride over ORE B176 (seed 003)",
    params="coach003",
    seed="003",
    runner=run,
    in_demo=False,
    captions=CAPTIONS,
)
