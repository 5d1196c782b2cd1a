"""Case ``s1002-uic60``: wheel-rail contact of an S1002 wheelset on UIC60 rails at 1:40 and 1:20.

Manchester Contact Benchmark set-up (gauge 1 435 mm at 14 mm below the top, flange back 1 360 mm, nominal
radius 460 mm, the benchmark's profiles). For each rail inclination: the contact table over the wheelset's
lateral shift (contact points on wheel and rail, rolling radii, contact angles, curvatures, roll), the
rolling-radius difference, the equivalent conicity against amplitude (EN 15302 harmonic linearisation), the Hertz
contact ellipse along y at the seed 002 tare wheel load, Kalker's linear creep coefficients, and creep-force
curves by FASTSIM and Polach (longitudinal, lateral, lateral with spin) at the centred position.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from raildyn.cases import Case
from raildyn.contact import (
    WheelRailGeometry,
    creep_coefficients,
    equivalent_conicity,
    fastsim,
    hertz,
    kalker_coefficients,
    kalker_linear,
    polach,
)
from raildyn.results import CaseResult


def _label(inc):
    return f"1:{round(1 / inc):d}" if inc else "0"


def _hertz_along_y(ds, load, young, nu):
    """Hertz ellipse of every touching point at the wheel load (one point carries the load)."""
    out = {k: np.full(ds.radius.shape, np.nan) for k in ("a", "b", "p0", "penetration")}
    kx = ds.curvature_x.values
    ky = ds.curvature_wheel.values + ds.curvature_rail.values
    ok = np.isfinite(kx) & np.isfinite(ky) & (ky > 0) & (ds.gap.values == 0.0)
    ok[..., 1:] = False  # the load on the touching point (multi-Hertz sharing needs the elastic approach)
    if np.any(ok):
        n_normal = load / np.cos(ds.angle.values[ok])  # normal force carrying the vertical wheel load
        h = hertz(n_normal, kx[ok], ky[ok], young=young, poisson=nu)
        out["a"][ok], out["b"][ok], out["p0"][ok], out["penetration"][ok] = h.a, h.b, h.max_pressure, h.penetration
    units = {"a": "m", "b": "m", "p0": "Pa", "penetration": "m"}
    names = {"a": "semi-axis along the rolling direction", "b": "lateral semi-axis", "p0": "maximum pressure",
             "penetration": "normal approach"}
    return xr.Dataset({k: (("y", "side", "point"), v, {"units": units[k], "long_name": names[k]})
                       for k, v in out.items()}, coords=ds.coords)


def _creep_curves(a, b, load, mu, young, nu, n):
    xi = np.linspace(0, 0.01, n)
    G = young / (2 * (1 + nu))
    zero = np.zeros_like(xi)
    data = {}
    for name, law in (("fastsim", fastsim), ("polach", polach)):
        fx = law(xi, zero, zero, a, b, load, mu, G=G, nu=nu)[0]
        fy = law(zero, xi, zero, a, b, load, mu, G=G, nu=nu)[1]
        fys = law(zero, xi, zero + 0.5, a, b, load, mu, G=G, nu=nu)[1]
        data[f"Fx_{name}"] = ("creepage", fx, {"units": "N", "long_name": f"longitudinal force, {name}"})
        data[f"Fy_{name}"] = ("creepage", fy, {"units": "N", "long_name": f"lateral force, {name}"})
        data[f"Fy_spin_{name}"] = ("creepage", fys, {"units": "N",
                                                     "long_name": f"lateral force with spin 0.5 1/m, {name}"})
    lin = kalker_linear(xi, xi, zero, a, b, G=G, nu=nu)
    data["Fx_kalker"] = ("creepage", lin[0], {"units": "N", "long_name": "Kalker linear theory"})
    data["Fy_kalker"] = ("creepage", lin[1], {"units": "N", "long_name": "Kalker linear theory"})
    return xr.Dataset(data, coords={"creepage": ("creepage", xi, {"units": "-"})},
                      attrs={"a": a, "b": b, "normal_force": load, "mu": mu})


def run(p, options) -> CaseResult:
    v = p.values
    step = max(v.y_step, 0.5e-3) if options.quick else v.y_step
    y = np.round(np.arange(-v.y_max, v.y_max + 0.5 * step, step) / step) * step
    amps = np.array(v.amplitudes)
    summary, datasets, figures, tables, geos = {}, {}, {}, {}, {}
    for inc in v.inclinations:
        lab = _label(inc)
        geo = WheelRailGeometry(v.wheel_profile, v.rail_profile, gauge=v.gauge, gauge_height=v.gauge_height,
                                flange_back=v.flange_back, nominal_radius=v.nominal_radius, inclination=inc,
                                wheel_origin=v.wheel_origin, file_inclination=v.file_inclination)
        ds = geo.table(y)
        key = lab.replace(":", "_")
        tables[lab], geos[lab] = ds, geo
        datasets[f"contact_table_{key}"] = ds
        lam = equivalent_conicity(ds, amps)
        for A, L in zip(amps, lam):
            summary[f"conicity_{key}_at_{1e3 * A:g}mm [-]"] = float(L)
        ang = ds.angle.sel(side="left", point=0).values
        flange = ds.y.values[(ds.y.values > 0) & (ang > np.radians(45))]
        summary[f"flange_contact_from_{key} [mm]"] = float(1e3 * flange[0]) if len(flange) else None
        i0 = int(np.argmin(np.abs(ds.y.values)))
        c0 = ds.sel(side="left", point=0).isel(y=i0)
        summary[f"centred_radius_{key} [mm]"] = float(1e3 * c0.radius)
        summary[f"centred_contact_angle_{key} [deg]"] = float(np.degrees(c0.angle))
        summary[f"centred_y_wheel_{key} [mm]"] = float(1e3 * c0.y_wheel)
        summary[f"table_failures_{key} [-]"] = int(ds.attrs["failed"])
        hz = _hertz_along_y(ds, v.wheel_load, v.young, v.poisson)
        datasets[f"hertz_{key}"] = hz
        h0 = hz.sel(side="left", point=0).isel(y=i0)
        summary[f"centred_hertz_a_{key} [mm]"] = float(1e3 * h0.a)
        summary[f"centred_hertz_b_{key} [mm]"] = float(1e3 * h0.b)
        summary[f"centred_hertz_p0_{key} [MPa]"] = float(1e-6 * h0.p0)
        c = kalker_coefficients(float(h0.a / h0.b), v.poisson)
        f = creep_coefficients(float(h0.a), float(h0.b), nu=v.poisson, young=v.young)
        for name in ("C11", "C22", "C23", "C33"):
            summary[f"centred_{name}_{key} [-]"] = float(c[name])
        summary[f"centred_f11_{key} [MN]"] = float(f.f11 * 1e-6)
        summary[f"centred_f22_{key} [MN]"] = float(f.f22 * 1e-6)
        summary[f"centred_f23_{key} [kN*m]"] = float(f.f23 * 1e-3)
    datasets["conicity"] = xr.Dataset(
        {"conicity": (("inclination", "amplitude"), np.array([equivalent_conicity(tables[k], amps) for k in tables]),
                      {"units": "-", "long_name": "equivalent conicity (EN 15302 harmonic linearisation)"})},
        coords={"inclination": list(tables), "amplitude": ("amplitude", amps, {"units": "m"})})
    # creep curves at the centred 1:40 contact
    first = next(iter(tables))
    h0 = datasets[f"hertz_{first.replace(':', '_')}"].sel(side="left", point=0).isel(
        y=int(np.argmin(np.abs(y))))
    normal = v.wheel_load / np.cos(float(tables[first].angle.sel(side="left", point=0).isel(
        y=int(np.argmin(np.abs(y))))))
    creep = _creep_curves(float(h0.a), float(h0.b), normal, v.friction, v.young, v.poisson,
                          41 if options.quick else 201)
    datasets["creep_curves"] = creep
    k1 = int(np.argmin(np.abs(creep.creepage.values - 2e-3)))
    summary["Fx_fastsim_at_0.2% [kN]"] = float(-1e-3 * creep.Fx_fastsim[k1])
    summary["Fx_polach_at_0.2% [kN]"] = float(-1e-3 * creep.Fx_polach[k1])
    summary["mu_N [kN]"] = float(1e-3 * v.friction * normal)
    if options.figures:
        figures.update(_plots(tables, geos, datasets, amps, v))
    return CaseResult(name="s1002-uic60", summary=summary, datasets=datasets, figures=figures)


def _plots(tables, geos, datasets, amps, v):
    import matplotlib.pyplot as plt

    figs = {}
    # 1. profiles with contact points (left wheel on left rail), 1:40
    lab = next(iter(tables))
    ds, geo = tables[lab], geos[lab]
    fig, ax = plt.subplots(figsize=(8, 5))
    colors = plt.cm.viridis(np.linspace(0, 0.9, 4))
    for yy, col in zip((0.0, 3e-3, 6e-3, 8e-3), colors):
        i = int(np.argmin(np.abs(ds.y.values - yy)))
        row = ds.isel(y=i)
        pl = geo.placed(float(row.y), float(row["roll"]), float(row.z_axle))
        Yw, Zw = pl["wheel_left"]
        ax.plot(1e3 * Yw, 1e3 * Zw, color=col, lw=1, label=f"wheel, y = {1e3 * float(row.y):.1f} mm")
        pts = row.sel(side="left")
        ax.plot(1e3 * pts.Y.values, 1e3 * pts.Z.values, "o", color=col, ms=5)
    Yr, Zr = pl["rail_left"]
    ax.plot(1e3 * Yr, 1e3 * Zr, "k", lw=1.5, label=f"UIC60 rail {lab}")
    ax.set(xlabel="lateral position Y from track centre [mm]", ylabel="height Z above top of rail [mm]",
           title=f"S1002 on UIC60 {lab}: left wheel and rail with contact points (dots)", ylim=(-20, 30),
           xlim=(675, 800))
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8, loc="upper left")
    figs["profiles_contact_points"] = fig
    # 2. Delta r and 3. contact angle
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, t in tables.items():
        ax.plot(1e3 * t.y, 1e3 * t.delta_r, label=f"UIC60 {k}")
    ax.set(xlabel="wheelset lateral displacement y [mm]", ylabel=r"$\Delta r = r_{left} - r_{right}$ [mm]",
           title="Rolling radius difference, S1002 / UIC60, gauge 1435 mm, flange back 1360 mm")
    ax.grid(True, alpha=0.4)
    ax.legend()
    figs["delta_r"] = fig
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, t in tables.items():
        for pt, ls in ((0, "-"), (1, ":")):
            ax.plot(1e3 * t.y, np.degrees(t.angle.sel(side="left", point=pt)), ls,
                    label=f"UIC60 {k}, {'touching point' if pt == 0 else 'second point (gap <= 1 mm)'}")
    ax.set(xlabel="wheelset lateral displacement y [mm]", ylabel="contact angle, left wheel [deg]",
           title="Contact angle of the left wheel (flange contact above about 45 deg)")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8)
    figs["contact_angle"] = fig
    # 4. conicity
    con = datasets["conicity"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    a_fine = np.linspace(0.5e-3, min(v.y_max, 10e-3), 60)
    for k, t in tables.items():
        ax.plot(1e3 * a_fine, equivalent_conicity(t, a_fine), label=f"UIC60 {k}")
    for i in range(con.sizes["inclination"]):
        ax.plot(1e3 * amps, con.conicity.values[i], "o", color=f"C{i}")
    ax.set(xlabel="wheelset amplitude $\\hat y$ [mm]", ylabel="equivalent conicity $\\lambda_e$ [-]",
           title="Equivalent conicity, S1002 / UIC60 (EN 15302 harmonic linearisation)")
    ax.grid(True, alpha=0.4)
    ax.legend()
    figs["conicity"] = fig
    # 5. Hertz ellipse along y
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, k in enumerate(tables):
        hz = datasets[f"hertz_{k.replace(':', '_')}"].sel(side="left", point=0)
        ax.plot(1e3 * hz.y, 1e3 * hz.a, "-", color=f"C{i}", label=f"a (rolling), UIC60 {k}")
        ax.plot(1e3 * hz.y, 1e3 * hz.b, "--", color=f"C{i}", label=f"b (lateral), UIC60 {k}")
    ax.set(xlabel="wheelset lateral displacement y [mm]", ylabel="Hertz semi-axis [mm]",
           title=f"Hertz contact ellipse of the left wheel, vertical wheel load {v.wheel_load / 1e3:.1f} kN")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8)
    figs["hertz_ellipse"] = fig
    # 6. creep curves
    cr = datasets["creep_curves"]
    muN = cr.attrs["mu"] * cr.attrs["normal_force"]
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    x = 100 * cr.creepage
    for name, ls in (("fastsim", "-"), ("polach", "--")):
        axs[0].plot(x, -cr[f"Fx_{name}"] / muN, ls, label=f"{name.capitalize()}")
        axs[1].plot(x, -cr[f"Fy_{name}"] / muN, ls, label=f"{name.capitalize()}, no spin")
        axs[1].plot(x, -cr[f"Fy_spin_{name}"] / muN, ls, label=f"{name.capitalize()}, spin 0.5 1/m")
    axs[0].plot(x, -cr.Fx_kalker / muN, "k:", label="Kalker linear")
    axs[1].plot(x, -cr.Fy_kalker / muN, "k:", label="Kalker linear, no spin")
    for a_, t in zip(axs, ("longitudinal creepage $\\xi_x$ [%]", "lateral creepage $\\xi_y$ [%]")):
        a_.set(xlabel=t, ylim=(0, 1.3))
        a_.grid(True, alpha=0.4)
        a_.legend(fontsize=8)
    axs[0].set(ylabel="creep force / ($\\mu$ N) [-]", title="Longitudinal creep force")
    axs[1].set(title="Lateral creep force, with and without spin")
    fig.suptitle(f"Creep forces, centred S1002 / UIC60 {lab} contact: a = {1e3 * cr.attrs['a']:.2f} mm, "
                 f"b = {1e3 * cr.attrs['b']:.2f} mm, N = {cr.attrs['normal_force'] / 1e3:.1f} kN, "
                 f"$\\mu$ = {cr.attrs['mu']:g}")
    figs["creep_curves"] = fig
    return figs


#: What to look for in each figure (shown under it in the report); names or patterns of every figure it writes.
CAPTIONS = {
    "profiles_contact_points": (
        "The S1002 left wheel placed on the UIC60 rail (1:40) at wheelset displacements y = 0, 3, 6 and 8 mm, "
        "with the contact point of each (dots): the contact walks from the tread (3.2 mm outboard of the tape "
        "circle when centred) towards the gauge corner, and at y = 8 mm it is on the flange (flange contact "
        "from y = 6.3 mm)."),
    "delta_r": (
        "Rolling-radius difference r_left - r_right against the wheelset's lateral displacement at 1:40 (blue) "
        "and 1:20 (orange): nearly flat within about +-5 mm, at 1:20 almost exactly zero (the contact sits on "
        "S1002's flat outer tread), then the jump of about 15 mm at y = 6 mm where the flange takes over. The "
        "slope near the centre is what conicity.png linearises."),
    "contact_angle": (
        "Contact angle of the left wheel against y: 1-2 deg on the tread, a jump to about 70 deg at y = 6.3 mm "
        "(flange contact), then falling along the flange to about 30 deg at 15 mm. Dotted: a second point "
        "within 1 mm gap, the two-point contact just before the flange at 1:40."),
    "conicity": (
        "Equivalent conicity (EN 15302 harmonic linearisation) against the wheelset amplitude: at 1:40 it falls "
        "from 0.37 at 1 mm to 0.17 at 4 mm and rises with flange contact from 6 mm; at 1:20 it stays about 0.01 "
        "up to 5 mm, the 'low conicity' seed 002 names as a cause of its wagon's poor running. Dots: the "
        "amplitudes of the case page's table (1, 2, 3, 4, 6 mm); the Klingel check agrees within 3 %."),
    "hertz_ellipse": (
        "Hertz semi-axes a (rolling, solid) and b (lateral, dashed) of the left wheel at the 37.2 kN tare wheel "
        "load against y: centred a = 3.8 mm, b = 8.9 mm at 1:40 and a = 6.0 mm, b = 2.2 mm at 1:20 (on the "
        "rail's smaller crown radius). Breaks in the lines are jumps of the contact point; beyond y = 8 mm the "
        "ellipse is that of the flange contact."),
    "creep_curves": (
        "Creep force over mu N against creepage for the centred 1:40 contact (ellipse and load in the title): "
        "left longitudinal, right lateral. FASTSIM and Polach follow Kalker's linear law (dotted) at small "
        "creepage and saturate at mu N from about 0.3 %; a spin of 0.5 1/m gives a lateral force at zero "
        "lateral creepage and lowers it at large creepage (Polach's spin curve lowest)."),
}


CASE = Case(
    name="s1002-uic60",
    description="S1002 / UIC60 wheel-rail contact at 1:40 and 1:20: tables, conicity, Hertz, creep curves",
    params="s1002_uic60",
    seed="002",
    runner=run,
    captions=CAPTIONS,
)
