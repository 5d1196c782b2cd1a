"""Case ``lhb-coach`` (seed 001): the five LHB prototype suspension arrangements, their design figures, the
measured ride indices of the appendices, and a simulated vertical ride index over ORE B176 track.

1. Design figures per arrangement (A1, B1, A2, A3, B4) from the specific deflection and its split
   (seed 001, 9.5): static deflections, stiffnesses, bounce and pitch frequencies (6.8, corrected), roll
   stiffness (eq. 12) and roll angle under 0.1 g (eq. 13), kinematic frequencies (eqs. 10-11) and the
   jointed-track resonance speed of the body bounce (eq. 18) - all by :mod:`raildyn.design`.
2. The measured Wz tables (``raildyn/data/lhb_wz_tables.csv``): Wz against speed per arrangement, and the
   "Total" column recomputed by eq. (32) as printed and by the power mean (:func:`sperling_combined`).
3. Simulated ride index: the 9-DOF vertical bogie vehicle (:class:`raildyn.models.BogieVehicleVertical`) over
   ORE B176 vertical level and the 17-DOF lateral model (:class:`raildyn.models.BogieVehicleLateral`, seed 003,
   parameter set :func:`lateral_params`) over ORE B176 alignment at 40-70 mph. The carbody floor acceleration
   above the rear bogie (where the trials' accelerometers stood, seed 001 sec. 14) gives the vertical and lateral
   Wz (spectral method, :func:`raildyn.comfort.sperling_from_psd`), their power-mean total, and the EN 12299
   mean comfort N_MV = 6 sqrt(a_YP95^2 + a_ZP95^2) from 5 min realisations of the two accelerations
   (longitudinal channel not simulated: a_XP95 = 0).
4. Rail joints (:mod:`raildyn.track.joints`): the 42 ft rails of the test track (seed 001, sec. 12) with assumed
   dipped joints (:func:`joint_trains`) add lines at ``k V / L`` to the random spectrum; Wz and N_MV with and
   without joints, Wz from ``a_w^2 = int B^2 G df + sum B(f_k)^2 P_k``; staggered joints also roll the 17-DOF
   model (:func:`lateral_system_with_crosslevel`); the bounce and pitch peaks of the body on the joints alone
   against eq. (18) (:func:`joint_resonance`).

The lateral secondary suspension of each arrangement is its shackles as a pendulum (seed 001, eq. 1), in series
with the shear of the coil bolster springs (:func:`secondary_lateral_stiffness`); tare and vertical spring
stiffnesses (roll) come from the design figures, so the arrangements differ laterally as well.
"""

from __future__ import annotations

import csv
from importlib import resources

import numpy as np

from raildyn import comfort, design
from raildyn import params as _params
from raildyn.analysis import random_response
from raildyn.analysis.stability import critical_speed
from raildyn.cases import Case
from raildyn.comfort.sperling import BAND as SPERLING_BAND
from raildyn.comfort.sperling import K_SPECTRAL
from raildyn.inertia import RigidBody
from raildyn.models import BogieVehicleLateral, BogieVehicleVertical
from raildyn.models.bogie_vertical import BogieSpring
from raildyn.results import CaseResult
from raildyn.system import LinearSystem, Output
from raildyn.track import OREB176
from raildyn.track.joints import JointTrain, line_response, mixed_mean_square
from raildyn.units import G0

MPH = 0.44704
ROLL_HEIGHT = 5.8 * 0.3048  # seed 001, 4.4.2 (iii): CoG above the point of rotation, passenger coaches


def load_wz_tables() -> list[dict]:
    """The measured Wz rows of seed 001's appendices (``raildyn/data/lhb_wz_tables.csv``), numbers as floats."""
    text = (resources.files("raildyn") / "data" / "lhb_wz_tables.csv").read_text(encoding="utf-8")
    rows = list(csv.DictReader(ln for ln in text.splitlines() if not ln.startswith("#")))
    for r in rows:
        for k in ("weight_t", "speed_mph", "wz_horizontal", "wz_vertical", "wz_total"):
            r[k] = float(r[k]) if r[k] else np.nan
    return rows


def secondary_lateral_stiffness(v, arr, body_mass, secondary_stiffness):
    """Lateral stiffness of the secondary suspension of one bogie [N/m].

    The bolster hangs from the frame on shackles of length ``l`` (``v.shackle_length_short`` / ``_long`` by
    ``arr.shackles``): a pendulum carrying half the body weight, ``k_p = (m_c g / 2) / l`` (seed 001, 4.2.2:
    the swing link is a pendulum, eq. 1, f = sqrt(g / l) / 2 pi). Coil bolster springs (A2, A3, B4) sit on a
    spring plank hung from the shackles and add their shear stiffness ``k_s = r c_2`` in series
    (``r = v.coil_lateral_ratio``, ``c_2`` the vertical secondary stiffness of the bogie); laminated springs
    (A1, B1) are stiff across and leave the pendulum alone::

        k_y = 1 / (1 / k_p + 1 / k_s)   (coil),      k_y = k_p   (laminated)

    Parameters
    ----------
    v : LHBCoachParams values; arr : LHBArrangement.
    body_mass : carbody mass m_c [kg].
    secondary_stiffness : vertical secondary stiffness of one bogie c_2 [N/m].
    """
    length = v.shackle_length_short if arr.shackles == "short" else v.shackle_length_long
    kp = body_mass * G0 / 2 / length
    if arr.bolster_springs == "laminated":
        return kp
    ks = v.coil_lateral_ratio * secondary_stiffness
    return 1.0 / (1.0 / kp + 1.0 / ks)


def _lateral_base(v):
    """The coach's ``bogie_vehicle_lateral`` set: the ``[lateral]`` block of the ``lhb_coach`` file, or the set
    named by ``v.lateral_params`` (ParameterError naming the key if neither)."""
    if v.lateral_params is None:
        if "lateral" in v._parts:
            return v._parts["lateral"]
        raise _params.ParameterError("lhb_coach", [
            "key 'lateral': the lateral model needs the coach's [lateral] block (a bogie_vehicle_lateral set, as "
            "in the bundled lhb_coach.toml) or key 'lateral_params' naming such a set"])
    base = _params.load(v.lateral_params)
    if base.schema != "bogie_vehicle_lateral":
        raise _params.ParameterError(base.source, [
            f"key 'lateral_params' of lhb_coach: {v.lateral_params!r} has schema {base.schema!r}; the lateral model "
            "needs a set with schema = \"bogie_vehicle_lateral\" (e.g. the [lateral] block of the bundled lhb_coach)"])
    return base


def arrangement_design(v, arr, lateral_base=None) -> dict:
    """Design figures of one arrangement (SI; keys carry units).

    ``lateral_base``: the ``bogie_vehicle_lateral`` set of ``v.lateral_params`` (loaded if not given); its body
    radius of gyration about x and centre-of-mass height above the secondary suspension enter Borgeaud's sway
    frequencies (eqs. 4-9).
    """
    lat = (lateral_base or _lateral_base(v)).values
    m2 = arr.coach_mass - 2 * (v.bogie.mass + v.unsprung_mass)
    W = arr.coach_mass * G0
    d1, d2 = design.split_deflection(arr.specific_deflection * W, arr.primary_share)
    c2 = design.stiffness_from_deflection(m2 * G0 / 2, d2)
    c1 = design.stiffness_from_deflection((m2 / 2 + v.bogie.mass) * G0, d1)
    J = m2 * (v.body_length**2 + v.body_height**2) / 12
    a = v.bogie_distance / 2
    fb = design.bounce_frequencies(m2, v.bogie.mass, c1, c2)
    fp = design.pitch_frequencies(J, v.bogie.mass, c1, c2, a)
    ca, cb = design.roll_stiffness(c1, v.primary_base), design.roll_stiffness(c2, v.secondary_base)
    ct = design.series_roll_stiffness(ca, cb)
    beta = design.roll_angle(0.1 * m2 * G0, ROLL_HEIGHT, ct, m2 * G0)
    R = v.wheel_diameter / 2
    ky = secondary_lateral_stiffness(v, arr, m2, c2)
    i_x = np.sqrt(lat.carbody.roll_inertia / lat.carbody.mass)
    sway = design.sway_frequencies(m2, i_x, 2 * ky, 2 * c2, v.secondary_base / 2, lat.carbody.cog_above_secondary)
    return {
        "carbody_mass [kg]": m2,
        "static_deflection_primary [m]": d1,
        "static_deflection_secondary [m]": d2,
        "primary_stiffness_per_bogie [N/m]": c1,
        "secondary_stiffness_per_bogie [N/m]": c2,
        "deflection_frequency [Hz]": design.deflection_frequency(d1 + d2),
        "body_bounce_frequency [Hz]": fb[0],
        "bogie_bounce_frequency [Hz]": fb[1],
        "body_pitch_frequency [Hz]": fp[0],
        "bogie_pitch_frequency [Hz]": fp[1],
        "primary_roll_stiffness [N*m/rad]": ca,
        "secondary_roll_stiffness [N*m/rad]": cb,
        "series_roll_stiffness [N*m/rad]": ct,
        "roll_angle_0.1g [rad]": beta,
        "kinematic_frequency_wheelset_60mph [Hz]": design.klingel_frequency(60 * MPH, R, v.conicity, v.half_gauge),
        "kinematic_frequency_bogie_60mph [Hz]": design.bogie_kinematic_frequency(60 * MPH, R, v.conicity,
                                                                                  v.half_gauge, v.wheelbase),
        "jointed_track_resonance_speed_bounce [m/s]": design.jointed_track_resonance_speed(fb[0], v.rail_length),
        "secondary_lateral_stiffness_per_bogie [N/m]": ky,
        "shackle_pendulum_frequency [Hz]": design.pendulum_frequency(
            v.shackle_length_short if arr.shackles == "short" else v.shackle_length_long),
        "sway_frequency_lower [Hz]": sway[0],
        "sway_frequency_upper [Hz]": sway[1],
        "nosing_frequency [Hz]": design.nosing_frequency(v.bogie_distance / 2, ky,
                                                         m2 * (v.body_length**2 + v.body_width**2) / 12),
    }


def vehicle(v, arr, dz: dict) -> BogieVehicleVertical:
    """The 9-DOF vertical model of one arrangement (damping from the assumed damping ratios)."""
    m2 = dz["carbody_mass [kg]"]
    c1, c2 = dz["primary_stiffness_per_bogie [N/m]"], dz["secondary_stiffness_per_bogie [N/m]"]
    p1 = design.damping_for_ratio(v.primary_damping_ratio, v.bogie.mass, c1)
    p2 = design.damping_for_ratio(v.secondary_damping_ratio, m2 / 2, c2)
    hw, h1, h2 = v.wheelbase / 2, v.primary_base / 2, v.secondary_base / 2
    prim, sec = [], []
    for b in (1, 2):
        for sx, tag in ((hw, "f"), (-hw, "r")):
            for sy, side in ((h1, "L"), (-h1, "R")):
                prim.append(BogieSpring(f"p{b}{tag}{side}", b, sx, sy, c1 / 4, p1 / 4))
        for sy, side in ((h2, "L"), (-h2, "R")):
            sec.append(BogieSpring(f"s{b}{side}", b, 0.0, sy, c2 / 2, p2 / 2))
    body = RigidBody.box(m2, (v.body_length, v.body_width, v.body_height))
    return BogieVehicleVertical(body, bogie_mass=v.bogie.mass, bogie_Jx=v.bogie.roll_inertia,
                                bogie_Jy=v.bogie.pitch_inertia, bogie_distance=v.bogie_distance,
                                primary=prim, secondary=sec)


def lateral_params(v, arr, dz: dict, base=None):
    """The ``bogie_vehicle_lateral`` parameter set of one arrangement, derived from ``v.lateral_params`` (A2).

    Taken from the arrangement (design figures ``dz``, :func:`arrangement_design`): carbody mass (tare less
    bogies and wheelsets), its roll inertia ``m_c i^2`` (the base set's radius of gyration, seed 001 4.4.2) and
    yaw inertia (uniform box of ``body_length`` x ``body_width``), the vertical spring stiffnesses per element
    (secondary ``c_2 / 2``, primary ``c_1 / 4``) and dampers (the vertical damping ratios), the lateral secondary
    stiffness per element (:func:`secondary_lateral_stiffness` / 2). Taken from the ``lhb_coach`` set (so the
    two sets cannot disagree): bogie and wheelset masses, bogie roll inertia and yaw inertia (roll + pitch, a
    flat frame), half wheelbase, half bogie-centre distance, spring half bases, rolling radius, half distance
    of the rolling circles, and the contact angle that gives ``v.conicity`` with the base set's profile radii.
    Everything else (heights, primary lateral and longitudinal stiffness, damping ratios, contact material) is
    the base set's. For A2 this reproduces the ``[lateral]`` block of the bundled ``lhb_coach.toml`` (a test checks it).
    """
    base = base or _lateral_base(v)
    b = base.values
    m2 = dz["carbody_mass [kg]"]
    c1, c2 = dz["primary_stiffness_per_bogie [N/m]"], dz["secondary_stiffness_per_bogie [N/m]"]
    i_x2 = b.carbody.roll_inertia / b.carbody.mass
    rw, rr = b.contact.wheel_profile_radius, b.contact.rail_profile_radius
    changes = {
        "carbody.mass": m2,
        "carbody.roll_inertia": m2 * i_x2,
        "carbody.yaw_inertia": m2 * (v.body_length**2 + v.body_width**2) / 12,
        "carbody.pivot_half_distance": v.bogie_distance / 2,
        "bogie.mass": v.bogie.mass,
        "bogie.roll_inertia": v.bogie.roll_inertia,
        "bogie.yaw_inertia": v.bogie.roll_inertia + v.bogie.pitch_inertia,
        "bogie.half_wheelbase": v.wheelbase / 2,
        "wheelset.mass": v.unsprung_mass / 2,
        "secondary.ky": dz["secondary_lateral_stiffness_per_bogie [N/m]"] / 2,
        "secondary.kz": c2 / 2,
        "secondary.cz": design.damping_for_ratio(v.secondary_damping_ratio, m2 / 2, c2) / 2,
        "secondary.half_base": v.secondary_base / 2,
        "primary.kz": c1 / 4,
        "primary.cz": design.damping_for_ratio(v.primary_damping_ratio, v.bogie.mass, c1) / 4,
        "primary.half_base": v.primary_base / 2,
        "contact.rolling_radius": v.wheel_diameter / 2,
        "contact.contact_half_distance": v.half_gauge,
        "contact.contact_angle": v.conicity * (rw - rr) / rw,
    }
    return base.with_values(changes, source=f"derived: lhb-coach arrangement {arr.name} (lhb_coach.lateral_params)")


def _realisation(f, G, T, fs, seed, lines=None):
    """A stationary record of duration T [s] at fs [Hz] with one-sided PSD G(f) (random phases), plus the
    deterministic ``lines = (f_k, P_k)`` (one-sided powers) as cosines ``sqrt(2 P_k) cos(2 pi f_k t + phi_k)``."""
    n = int(T * fs)
    fk = np.fft.rfftfreq(n, 1 / fs)
    Gk = np.interp(fk, f, G, left=0.0, right=0.0)
    amp = np.sqrt(2 * Gk * fs / n) * n / 2  # |X_k| so that each harmonic has variance G df
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0, 2 * np.pi, fk.size)
    x = np.fft.irfft(amp * np.exp(1j * phase), n)
    if lines is not None:
        t = np.arange(n) / fs
        for fl, P, ph in zip(*lines, rng.uniform(0, 2 * np.pi, len(lines[0])), strict=True):
            if fl < fs / 2:
                x += np.sqrt(2 * P) * np.cos(2 * np.pi * fl * t + ph)
    return x


#: Highest joint harmonic kept [Hz] (the Sperling band ends at 30 Hz).
JOINT_FMAX = 40.0


def joint_trains(v) -> tuple[JointTrain, JointTrain]:
    """The vertical dip train of both rails and the lateral kink train (alignment) of the jointed track.

    Vertical: :class:`raildyn.track.joints.JointTrain` with ``v.rail_length`` (42 ft, seed 001 sec. 12),
    ``v.joint_dip_depth``, ``v.joint_dip_length``, ``v.joint_shape``, ``v.joint_stagger``. Lateral: the track
    centre line deviates by ``v.joint_lateral_kink`` at every joint, with the same shape and length, always to the
    same side (the periodic, coherent part of the joints' misalignment; an upper estimate of it).
    """
    dips = JointTrain(v.rail_length, v.joint_dip_depth, v.joint_dip_length, v.joint_shape, v.joint_stagger)
    kink = JointTrain(v.rail_length, v.joint_lateral_kink, v.joint_dip_length, v.joint_shape, 0.0)
    return dips, kink


def _wz_mixed(freqs, G, lines, direction):
    """Sperling Wz and a_w [m/s^2] of a continuous PSD plus lines (raildyn.track.joints module docstring):
    ``a_w^2 = int B^2 G df + sum B(f_k)^2 P_k`` over 0.5-30 Hz, ``Wz = (2e4 a_w^2)^0.15``."""
    aw2 = mixed_mean_square(lambda f: comfort.sperling_weighting(f, direction), freqs=freqs, psd=G,
                            line_freqs=None if lines is None else lines[0],
                            line_power=None if lines is None else lines[1], band=SPERLING_BAND)
    return (K_SPECTRAL * aw2) ** 0.15, np.sqrt(aw2)


def lateral_system_with_crosslevel(lat: BogieVehicleLateral, speed: float) -> LinearSystem:
    """The 17-DOF lateral model at ``speed`` [m/s] with a cross-level input under each wheelset.

    :meth:`BogieVehicleLateral.linear_system` is driven by alignment only. Here each wheelset also rolls with the
    track's cross-level angle ``theta_j`` [rad] (inputs ``crosslevel.1..4``, excitation ``track.crosslevel``,
    same positions and delays as the alignment): the primary vertical springs and dampers at ``+/- b_b`` then
    load the bogie roll with ``2 k_zb b_b^2 (theta_j - phi_bi) + 2 c_zb b_b^2 (theta_j' - phi_bi')`` (the roll
    element of seed 003, eq. 5, with a rolling wheelset), i.e. columns ``Ku[bogie_i.phi_x, j] = 2 k_zb b_b^2``,
    ``Cu = 2 c_zb b_b^2`` for the wheelsets ``j = 2i-1, 2i`` of bogie ``i``. Left out: the lateral shift of the
    axle boxes (``r_o theta_j``) and the gravity component of the tilted contact plane on the wheelsets. The
    sign of ``theta`` relative to the model's roll is taken as ``(z_L - z_R) / 2 b``; it matters only for the
    phase against the (small) alignment kink lines.
    """
    sy = lat.linear_system(speed)
    v = lat.values
    n = sy.n
    Ku = np.hstack([sy.Ku, np.zeros((n, 4))])
    Cu = np.hstack([sy.Cu, np.zeros((n, 4))])
    for j in range(4):
        row = sy.dofs.index(f"bogie{j // 2 + 1}.phi_x")
        Ku[row, 4 + j] = 2 * v.k_zb * v.b_b**2
        Cu[row, 4 + j] = 2 * v.c_zb * v.b_b**2
    z4 = np.zeros(4)
    outputs = {k: Output(o.dq, o.dv, np.concatenate([o.du, z4]), np.concatenate([o.dud, z4]), o.unit,
                         o.description) for k, o in sy.outputs.items()}
    exc = {"track.alignment": np.r_[np.ones(4), z4], "track.crosslevel": np.r_[z4, np.ones(4)]}
    return LinearSystem(sy.M, sy.C, sy.K, sy.dofs, Ku, Cu, inputs=sy.inputs + tuple(f"crosslevel.{j}" for j in
                                                                                     (1, 2, 3, 4)),
                        input_positions=np.r_[sy.input_positions, sy.input_positions], excitations=exc,
                        outputs=outputs, speed=speed, name=sy.name + " + cross level", dof_units=sy.dof_units)


def _simulate(v, arr, dz, speeds, quality, freqs, nmv: bool, lateral_base=None):
    """Vertical and lateral floor acceleration above the rear bogie at each speed: PSD of the random track,
    lines of the joints; Wz without and with joints, and N_MV."""
    veh = vehicle(v, arr, dz)
    lat = BogieVehicleLateral(lateral_params(v, arr, dz, lateral_base))
    track_z, track_y = OREB176("vertical", quality), OREB176("alignment", quality)
    dips, kink = joint_trains(v)
    keys = ("wz_v", "wz_l", "aw_v", "aw_l", "wz_vj", "wz_lj", "aw_vj", "aw_lj", "n_mv", "n_mvj", "a95_y", "a95_z")
    out = {k: [] for k in keys}
    for V in speeds:
        sz, sy = veh.linear_system(V), lateral_system_with_crosslevel(lat, V)
        Gz = random_response(sz, {"track.vertical": track_z}, V, freqs, outputs=["point.body.s2L:acc"]).psd[:, 0]
        Gy = random_response(sy, {"track.alignment": track_y}, V, freqs, outputs=["floor.rear:acc"]).psd[:, 0]
        lz = line_response(sz, dips.line_spectrum(V, fmax=JOINT_FMAX), outputs=["point.body.s2L:acc"])
        lat_lines = kink.line_spectrum(V, fmax=JOINT_FMAX, excitations={"track.alignment": "left"})
        if dips.stagger > 0:  # staggered dips: cross level rolls the wheelsets (square joints: none)
            lat_lines.coefficients["track.crosslevel"] = dips.coefficients(len(lat_lines.freqs), "crosslevel",
                                                                           half_gauge=v.half_gauge)
        ly = line_response(sy, lat_lines, outputs=["floor.rear:acc"])
        lines_z, lines_y = (lz.freqs, lz.power[:, 0]), (ly.freqs, ly.power[:, 0])
        for tag, Lz, Ly in (("", None, None), ("j", lines_z, lines_y)):
            wv, av = _wz_mixed(freqs, Gz, Lz, "vertical")
            wl, al = _wz_mixed(freqs, Gy, Ly, "lateral")
            out[f"wz_v{tag}"].append(wv)
            out[f"aw_v{tag}"].append(av)
            out[f"wz_l{tag}"].append(wl)
            out[f"aw_l{tag}"].append(al)
        if nmv:
            for tag, Lz, Ly in (("", None, None), ("j", lines_z, lines_y)):
                az = _realisation(freqs, Gz, 300.0, 128.0, seed=int(V * 10), lines=Lz)
                ay = _realisation(freqs, Gy, 300.0, 128.0, seed=int(V * 10) + 1, lines=Ly)
                mc = comfort.mean_comfort(ay=ay, az=az, fs=128.0)  # ax not simulated: counts as zero
                out[f"n_mv{tag}"].append(mc.value)
                if not tag:
                    out["a95_y"].append(float(mc.a95["y"][0]))
                    out["a95_z"].append(float(mc.a95["z"][0]))
        else:
            for k in ("n_mv", "n_mvj", "a95_y", "a95_z"):
                out[k].append(np.nan)
    res = {k: np.array(val) for k, val in out.items()}
    res["wz_t"] = comfort.sperling_combined(res["wz_l"], res["wz_v"], method="power_mean")
    res["wz_tj"] = comfort.sperling_combined(res["wz_lj"], res["wz_vj"], method="power_mean")
    res["critical_speed"] = float(critical_speed(lat, (5.0, 150.0)).speed)  # NaN: stable up to 150 m/s
    return res


def joint_resonance(v, arr, dz, speeds) -> dict:
    """Response of the body to the joints alone over a speed sweep, and its peaks.

    Line RMS (:func:`raildyn.track.joints.line_response`) of the carbody bounce ``carbody.z`` and pitch
    ``carbody.phi_y`` at the centre, and the Sperling Wz of the floor above the rear bogie from the joint lines
    alone, at each of ``speeds`` [m/s]; the speeds of the local maxima of the bounce and pitch RMS (parabolic
    refinement on the grid) to set against seed 001, eq. (18) (:func:`raildyn.design.jointed_track_resonance_speed`).
    """
    veh = vehicle(v, arr, dz)
    dips, _ = joint_trains(v)
    w, p, wz = [], [], []
    for V in speeds:
        lr = line_response(veh.linear_system(V), dips.line_spectrum(V, fmax=JOINT_FMAX),
                           outputs=["carbody.z", "carbody.phi_y", "point.body.s2L:acc"])
        w.append(lr.rms["carbody.z"])
        p.append(lr.rms["carbody.phi_y"])
        wz.append(_wz_mixed(None, None, (lr.freqs, lr.power[:, 2]), "vertical")[0] if dips.depth > 0 else 0.0)
    w, p = np.array(w), np.array(p)
    return {"bounce_rms": w, "pitch_rms": p, "wz": np.array(wz),
            "bounce_peaks": _peaks(speeds, w), "pitch_peaks": _peaks(speeds, p)}


def _peaks(x, y):
    """Abscissae of the interior local maxima of y(x), refined by a parabola through the three points."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    out = []
    for i in range(1, len(y) - 1):
        if y[i] > y[i - 1] and y[i] >= y[i + 1]:
            den = y[i - 1] - 2 * y[i] + y[i + 1]
            shift = 0.5 * (y[i - 1] - y[i + 1]) / den if den != 0 else 0.0
            out.append(float(x[i] + shift * (x[i + 1] - x[i])))
    return out


_MAINLINE = {"6": ("A3", "Lahore-Lala Musa (App. 6)", "v", "tab:purple"),
             "7": ("A2", "Kotri-Karachi (App. 7)", "^", "tab:orange"),
             "8": ("A2", "Kotri-Karachi (App. 8)", "v", "tab:green")}


def _figures(names, rows, speeds_mph, sim, quality, jr, sweep_mph, dz, v):
    import matplotlib.pyplot as plt

    figs = {}
    n = len(names)
    fig, axes = plt.subplots(2, n, figsize=(3.3 * n, 7.6), sharey=True, sharex=True, squeeze=False)
    for col, nm in enumerate(names):
        test = [r for r in rows if r["arrangement"] == nm and r["appendix"] in ("1", "2", "3", "4", "5")]
        for row, (key, direction, skey) in enumerate((("wz_horizontal", "lateral", "wz_l"),
                                                       ("wz_vertical", "vertical", "wz_v"))):
            ax = axes[row, col]
            ax.plot([r["speed_mph"] for r in test], [r[key] for r in test], "o", ms=4, alpha=0.6, color="tab:blue",
                    label="measured, test track (App. 1-5)")
            for app, (arr, lab, mk, colour) in _MAINLINE.items():
                sel = [r for r in rows if r["appendix"] == app and r["arrangement"] == arr == nm]
                if sel:
                    ax.plot([r["speed_mph"] for r in sel], [r[key] for r in sel], mk, color=colour,
                            mfc="none", ms=5, alpha=0.8, label=f"measured, {lab}")
            if nm == "A2":
                old = [r for r in rows if r["arrangement"] == "old LHB B"]
                ax.plot([r["speed_mph"] for r in old], [r[key] for r in old], "x", color="0.4", ms=5,
                        label="old LHB B bogie, Kotri-Karachi (App. 7)")
            ax.plot(speeds_mph, sim[nm][skey], "k-", lw=1.8, label=f"simulated (ORE B176 {quality} level)")
            ax.plot(speeds_mph, sim[nm][skey + "j"], "k--", lw=1.8,
                    label=f"simulated, ORE B176 + rail joints ({v.joint_dip_depth * 1e3:g} mm {v.joint_shape})")
            ax.axhspan(3.0, 3.25, color="red", alpha=0.1, label="passenger limit 3-3.25 (7.10.2)")
            ax.set_title(f"LHB {nm}: {direction}")
            ax.grid(True, alpha=0.3)
            if row == 1:
                ax.set_xlabel("speed [mph]")
            if col == 0:
                ax.set_ylabel(f"{direction} Sperling Wz [-]")
    handles = {}
    for ax in axes.flat:
        for hd, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, hd)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("Seed 001: measured lateral (top) and vertical (bottom) Wz against speed, floor above the rear "
                 "bogie, with the simulated Wz (17-DOF lateral, 9-DOF vertical model), without and with rail joints")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    figs["wz_vs_speed"] = fig

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.5, 4.8))
    for nm in names:
        line, = a1.plot(speeds_mph, sim[nm]["wz_t"], "-o", ms=3, label=f"{nm}")
        a1.plot(speeds_mph, sim[nm]["wz_tj"], "--s", ms=3, color=line.get_color())
        a2.plot(speeds_mph, sim[nm]["n_mvj"], "--s", ms=3, color=line.get_color())
        meas = [r for r in rows if r["arrangement"] == nm and r["appendix"] in ("1", "2", "3", "4", "5")
                and np.isfinite(r["wz_total"])]
        a1.plot([r["speed_mph"] for r in meas], [r["wz_total"] for r in meas], ".", color=line.get_color(),
                alpha=0.5)
        a2.plot(speeds_mph, sim[nm]["n_mv"], "-o", ms=3, color=line.get_color())
    a1.plot([], [], "k.", alpha=0.5, label="measured total (App. 1-5)")
    a1.plot([], [], "k-o", ms=3, label="simulated, ORE B176")
    a1.plot([], [], "k--s", ms=3, label="simulated, + rail joints")
    a1.set_xlabel("speed [mph]")
    a1.set_ylabel("total Wz, power mean of lateral and vertical [-]")
    a1.set_title("Total Wz: simulated (lines), measured (dots)")
    a1.grid(True, alpha=0.3)
    for lo, lab in ((1.0, "comfortable"), (2.0, "medium")):
        a2.axhline(lo, color="0.6", lw=0.8, ls="--")
        a2.text(speeds_mph[0], lo, f" {lab} above", fontsize=7, va="bottom")
    a2.set_xlabel("speed [mph]")
    a2.set_ylabel("mean comfort N_MV [-]")
    a2.set_title("EN 12299 N_MV from y and z (x not simulated)")
    a2.grid(True, alpha=0.3)
    fig.legend(*a1.get_legend_handles_labels(), loc="lower center", ncol=7, fontsize=8, frameon=False)
    fig.suptitle(f"Simulated ride indices of the five arrangements, floor above the rear bogie, ORE B176 {quality} "
                 "level")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    figs["simulated_indices"] = fig

    fig, (b1, b2) = plt.subplots(1, 2, figsize=(11.5, 4.8))
    for nm in names:
        line, = b1.plot(sweep_mph, jr[nm]["bounce_rms"] * 1e3, "-", label=f"{nm}")
        b2.plot(sweep_mph, jr[nm]["wz"], "-", color=line.get_color(), label=f"{nm}")
        vr = design.jointed_track_resonance_speed(dz[nm]["body_bounce_frequency [Hz]"], v.rail_length) / MPH
        for ax in (b1, b2):
            ax.axvline(vr, color=line.get_color(), ls=":", lw=1.2)
    b1.plot([], [], "k:", label="eq. (18), V = f_bounce L")
    b1.set_xlabel("speed [mph]")
    b1.set_ylabel("carbody bounce RMS from the joints alone [mm]")
    b1.set_title("Body bounce on jointed track: model peaks vs eq. (18)")
    b2.set_xlabel("speed [mph]")
    b2.set_ylabel("vertical Wz from the joints alone [-]")
    b2.set_title("Vertical Wz above the rear bogie, joints only")
    for ax in (b1, b2):
        ax.grid(True, alpha=0.3)
    b1.legend(fontsize=8)
    fig.suptitle(f"Rail joints every {v.rail_length:.2f} m ({v.rail_length / 0.3048:.0f} ft), "
                 f"{v.joint_shape} dip {v.joint_dip_depth * 1e3:g} mm over {v.joint_dip_length:g} m, "
                 f"stagger {v.joint_stagger:g}")
    fig.tight_layout()
    figs["joint_resonance"] = fig

    ok = [r for r in rows if np.isfinite(r["wz_total"])]
    h = np.array([r["wz_horizontal"] for r in ok])
    vv = np.array([r["wz_vertical"] for r in ok])
    t = np.array([r["wz_total"] for r in ok])
    fig, ax = plt.subplots(figsize=(5.2, 5))
    for m, mk in (("eq32", "x"), ("power_mean", "o")):
        c = comfort.sperling_combined(h, vv, method=m)
        ax.plot(t, c, mk, ms=4, alpha=0.7, label=f"{m}: mean |error| {np.mean(np.abs(c - t)):.3f}")
    a7 = np.array([r["appendix"] == "7" for r in ok])
    c7 = comfort.sperling_combined(h[a7], vv[a7], method="power_mean")
    ax.plot(t[a7], c7, "o", mfc="none", mec="k", ms=6, label=f"of which App. 7 ({a7.sum()} rows)")
    lim = [2.0, 4.2]
    ax.plot(lim, lim, "k--", lw=0.8, label="equal")
    ax.set_xlim(lim)
    ax.set_ylim(lim)
    ax.set_xlabel("total Wz as tabulated [-]")
    ax.set_ylabel("total Wz recomputed from lateral and vertical [-]")
    ax.set_title(f"Seed 001 appendices 1-8: eq. (32) vs power mean ({len(ok)} rows)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    figs["totals_check"] = fig
    return figs


def run(pset, options) -> CaseResult:
    import xarray as xr

    v = pset.values
    names = [a.name for a in v.arrangements]
    base = _lateral_base(v)
    dz = {a.name: arrangement_design(v, a, base) for a in v.arrangements}
    summary = {}
    for nm, d in dz.items():
        for k, val in d.items():
            summary[f"{nm}.{k}"] = float(val)

    rows = load_wz_tables()
    ok = [r for r in rows if np.isfinite(r["wz_total"])]
    h, vv, t = (np.array([r[k] for r in ok]) for k in ("wz_horizontal", "wz_vertical", "wz_total"))
    for m in ("eq32", "power_mean"):
        e = np.abs(comfort.sperling_combined(h, vv, method=m) - t)
        summary[f"totals_{m}_mean_abs_error [-]"] = float(e.mean())
        summary[f"totals_{m}_max_abs_error [-]"] = float(e.max())
    summary["totals_rows [-]"] = len(ok)

    # quick: only the two ends of the speed range (never finer than the parameter file's step)
    step = max(v.speed_step, v.speed_max - v.speed_min) if options.quick else v.speed_step
    speeds = np.arange(v.speed_min, v.speed_max + 1e-6, step)
    freqs = np.linspace(0.3, 30.0, 300 if options.quick else 900)
    sim, jr = {}, {}
    test_track = ("1", "2", "3", "4", "5")
    sweep = np.arange(15.0, 90.01, 5.0 if options.quick else 1.0) * MPH  # joint resonance sweep, 15-90 mph
    for a in v.arrangements:
        r = sim[a.name] = _simulate(v, a, dz[a.name], speeds, v.track_quality, freqs, nmv=True,
                                    lateral_base=base)
        summary[f"{a.name}.lateral_critical_speed [m/s]"] = r["critical_speed"]
        for i, V in enumerate(speeds):
            mph = round(V / MPH)
            for key, lab, func in (("wz_v", "Wz_vertical", comfort.sperling_label),
                                   ("wz_l", "Wz_lateral", comfort.sperling_label),
                                   ("wz_t", "Wz_total", comfort.sperling_label),
                                   ("n_mv", "N_MV", comfort.mean_comfort_label)):
                summary[f"{a.name}.simulated_{lab}_{mph}mph [-]"] = float(r[key][i])
                summary[f"{a.name}.simulated_{lab}_{mph}mph label"] = str(func(float(r[key][i])))
            for key, lab, func in (("wz_vj", "Wz_vertical", comfort.sperling_label),
                                   ("wz_lj", "Wz_lateral", comfort.sperling_label),
                                   ("wz_tj", "Wz_total", comfort.sperling_label),
                                   ("n_mvj", "N_MV", comfort.mean_comfort_label)):
                summary[f"{a.name}.simulated_jointed_{lab}_{mph}mph [-]"] = float(r[key][i])
                summary[f"{a.name}.simulated_jointed_{lab}_{mph}mph label"] = str(func(float(r[key][i])))
        for key, lab in (("wz_vertical", "vertical"), ("wz_horizontal", "lateral"), ("wz_total", "total")):
            meas = [x[key] for x in rows if x["arrangement"] == a.name and x["appendix"] in test_track
                    and np.isfinite(x[key])]
            summary[f"{a.name}.measured_Wz_{lab}_mean [-]"] = float(np.mean(meas))
            summary[f"{a.name}.measured_Wz_{lab}_mean label"] = str(comfort.sperling_label(float(np.mean(meas))))
        # diagnostic, not used: the dip depth that would bring the vertical Wz to the measured mean at each speed
        # (line powers scale with depth^2: a_w^2(d) = a_r^2 + (d / d0)^2 (a_j^2(d0) - a_r^2))
        fits = []
        for i, V in enumerate(speeds):
            meas = [x["wz_vertical"] for x in rows if x["arrangement"] == a.name and x["appendix"] in test_track
                    and x["speed_mph"] == round(V / MPH) and np.isfinite(x["wz_vertical"])]
            dj2 = r["aw_vj"][i] ** 2 - r["aw_v"][i] ** 2
            if meas and dj2 > 0:
                target = np.mean(meas) ** (1 / 0.15) / K_SPECTRAL
                fits.append(v.joint_dip_depth * np.sqrt(max(target - r["aw_v"][i] ** 2, 0.0) / dj2))
        summary[f"{a.name}.joint_dip_depth_matching_measured_vertical [m]"] = float(np.mean(fits)) if fits \
            else float("nan")
        jr[a.name] = joint_resonance(v, a, dz[a.name], sweep)
        fb, fp = dz[a.name]["body_bounce_frequency [Hz]"], dz[a.name]["body_pitch_frequency [Hz]"]
        for tag, f0, pk in (("bounce", fb, jr[a.name]["bounce_peaks"]), ("pitch", fp, jr[a.name]["pitch_peaks"])):
            pred = design.jointed_track_resonance_speed(f0, v.rail_length)
            summary[f"{a.name}.joint_resonance_{tag}_eq18_lambda_L [m/s]"] = float(pred)
            summary[f"{a.name}.joint_resonance_{tag}_eq18_as_printed [m/s]"] = float(
                design.jointed_track_resonance_speed(f0, v.rail_length, wavelength_factor=2.0))
            near = min(pk, key=lambda s_: abs(s_ - pred)) if pk else float("nan")
            summary[f"{a.name}.joint_resonance_{tag}_model_peak [m/s]"] = float(near)

    keys = list(next(iter(dz.values())))
    ds_design = xr.Dataset({k.split(" [")[0]: ("arrangement", [dz[n][k] for n in names],
                                               {"units": k.split("[")[-1].rstrip("]")}) for k in keys},
                           coords={"arrangement": names})
    ds_design["lateral_critical_speed"] = ("arrangement", [sim[n]["critical_speed"] for n in names],
                                           {"units": "m/s", "model": "17-DOF BogieVehicleLateral"})

    def grid(key):
        return (("arrangement", "speed"), np.array([sim[n][key] for n in names]))

    ds_sim = xr.Dataset({"Wz_vertical": grid("wz_v"), "Wz_lateral": grid("wz_l"),
                         "Wz_vertical_jointed": grid("wz_vj"), "Wz_lateral_jointed": grid("wz_lj"),
                         "Wz_total_jointed": grid("wz_tj"), "N_MV_jointed": grid("n_mvj"),
                         "Wz_total": grid("wz_t") + ({"method": "power mean ((Wl^10 + Wv^10)/2)^(1/10)"},),
                         "N_MV": grid("n_mv") + ({"channels": "y (Wd), z (Wb); x not simulated (zero)"},),
                         "a_YP95": grid("a95_y") + ({"units": "m/s^2"},),
                         "a_ZP95": grid("a95_z") + ({"units": "m/s^2"},),
                         "a_w_sperling_vertical": grid("aw_v") + ({"units": "m/s^2"},),
                         "a_w_sperling_lateral": grid("aw_l") + ({"units": "m/s^2"},)},
                        coords={"arrangement": names, "speed": ("speed", speeds, {"units": "m/s"}),
                                "speed_mph": ("speed", speeds / MPH)},
                        attrs={"track": f"ORE B176 vertical level and alignment, {v.track_quality} level, "
                                        "uncorrelated",
                               "output": "carbody floor above the rear bogie (vertical: left secondary spring; "
                                         "lateral: floor.rear of the 17-DOF model)",
                               "N_MV": "EN 12299 standard method from 5 min realisations; longitudinal channel "
                                       "not simulated (a_XP95 = 0)",
                               "joints": (f"*_jointed: plus rail joints every {v.rail_length:.3f} m, "
                                          f"{v.joint_shape} dip {v.joint_dip_depth * 1e3:g} mm over "
                                          f"{v.joint_dip_length:g} m, stagger {v.joint_stagger:g}, lateral kink "
                                          f"{v.joint_lateral_kink * 1e3:g} mm (raildyn.track.joints); Wz from "
                                          "the continuous PSD plus the lines")})
    ds_joint = xr.Dataset({"bounce_rms": (("arrangement", "speed"), np.array([jr[n]["bounce_rms"] for n in names]),
                                          {"units": "m", "long_name": "carbody bounce RMS from the joints alone"}),
                           "pitch_rms": (("arrangement", "speed"), np.array([jr[n]["pitch_rms"] for n in names]),
                                         {"units": "rad", "long_name": "carbody pitch RMS from the joints alone"}),
                           "Wz_vertical_joints_only": (("arrangement", "speed"),
                                                       np.array([jr[n]["wz"] for n in names])),
                           "resonance_speed_eq18": ("arrangement", [design.jointed_track_resonance_speed(
                               dz[n]["body_bounce_frequency [Hz]"], v.rail_length) for n in names],
                               {"units": "m/s", "formula": "V = f_bounce L (seed 001 eq. 18 with lambda = L)"})},
                          coords={"arrangement": names, "speed": ("speed", sweep, {"units": "m/s"}),
                                  "speed_mph": ("speed", sweep / MPH)})
    cols = ["appendix", "arrangement", "condition", "speed_mph", "wz_horizontal", "wz_vertical", "wz_total"]
    ds_meas = xr.Dataset({c: ("row", np.array([r[c] for r in rows])) for c in cols[2:]}
                         | {"appendix": ("row", np.array([r["appendix"] for r in rows])),
                            "arrangement": ("row", np.array([r["arrangement"] for r in rows]))},
                         attrs={"source": "paper: seed 001, appendices 1-8"})
    ds_meas["wz_total_power_mean"] = ("row", comfort.sperling_combined(ds_meas.wz_horizontal.values,
                                                                      ds_meas.wz_vertical.values, "power_mean"))
    ds_meas["wz_total_eq32"] = ("row", comfort.sperling_combined(ds_meas.wz_horizontal.values,
                                                                ds_meas.wz_vertical.values, "eq32"))
    figures = _figures(names, rows, speeds / MPH, sim, v.track_quality, jr, sweep / MPH, dz, v) \
        if options.figures else {}
    return CaseResult("lhb-coach", summary, {"design": ds_design, "simulated": ds_sim, "measured": ds_meas,
                                             "joint_resonance": ds_joint}, figures)


#: What to look for in each figure (shown under it in the report); names or patterns of every figure it writes.
CAPTIONS = {
    "wz_vs_speed": (
        "Sperling Wz against speed for each arrangement (columns A1, B1, A2, A3, B4), lateral (top row) and "
        "vertical (bottom row), floor above the rear bogie. Dots and markers: seed 001's measured values (test "
        "track, App. 1-5, and the main-line runs); lines: raildyn (solid ORE B176 high level, dashed with the "
        "42 ft rail joints); pink band: the passenger limit 3-3.25. Look at the gap: the simulated indices are "
        "low by about 0.5-0.7 vertically and 0.8-1.5 laterally, while the ranking of the arrangements agrees."),
    "simulated_indices": (
        "Simulated totals of the five arrangements against speed: left the total Wz (power mean of lateral and "
        "vertical; dots the measured totals of App. 1-5), right EN 12299 N_MV with its 'comfortable' (1) and "
        "'medium' (2) bounds; solid ORE B176 alone, dashed with the rail joints. The soft all-coil A3 and B4 "
        "(red, purple) ride best and the stiff-shackle A1 and B1 worst, as in the 1964-65 trials."),
    "joint_resonance": (
        "Rail joints alone (every 12.80 m = 42 ft, 3 mm cusp dip over 3 m): left the carbody bounce RMS, right "
        "the vertical Wz, against speed; dotted the resonance speed of eq. (18), V = f_bounce L, of each "
        "arrangement. The model's peaks sit at the eq. (18) speeds (about 29 mph for A3 and B4, 40-45 mph for "
        "A1, B1, A2): the softer the suspension, the lower the speed at which the joints excite the bounce."),
    "totals_check": (
        "Seed 001's tabulated total Wz (horizontal) against the total recomputed from its own lateral and "
        "vertical indices (145 rows of appendices 1-8): eq. (32) as printed, (Wl^10 + Wv^10)^(1/10) (crosses), "
        "lies above the diagonal by 0.21 on average; the power mean ((Wl^10 + Wv^10)/2)^(1/10) (dots) lies on "
        "it (mean error 0.02), so the tables were computed with the power mean."),
}


CASE = Case(
    name="lhb-coach",
    description=("LHB coach, five suspension arrangements: design figures, measured and simulated lateral and "
                 "vertical Wz and N_MV (seed 001)"),
    params="lhb_coach",
    seed="001",
    runner=run,
    captions=CAPTIONS,
)
