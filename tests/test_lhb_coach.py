"""Bundled case lhb-coach (seed 001): parameter set, design figures, measured tables, simulated ride index."""

import numpy as np
import pytest

from raildyn import cases, comfort, design, params
from raildyn.analysis import frequency_response, modes
from raildyn.cases import lhb_coach as lhb
from raildyn.cases.lhb_coach import arrangement_design, lateral_params, load_wz_tables, secondary_lateral_stiffness
from raildyn.comfort.sperling import K_SPECTRAL
from raildyn.models import BogieVehicleLateral
from raildyn.units import G0

MPH = 0.44704


@pytest.fixture(scope="module")
def quick_result():
    return cases.run("lhb-coach", quick=True, figures=False)


def test_parameter_set_has_provenance_and_five_arrangements():
    p = params.load("lhb_coach")
    assert p.missing_provenance() == []
    assert [a.name for a in p.values.arrangements] == ["A1", "B1", "A2", "A3", "B4"]
    # seed 001, 9.5 (iv): A3 0.83 cm per tonne-force
    assert p.values.arrangements[3].specific_deflection == pytest.approx(0.0083 / (1000 * G0))


def test_design_figures_consistent():
    p = params.load("lhb_coach").values
    a3 = arrangement_design(p, p.arrangements[3])
    # total static deflection 0.83 cm/t x 31 t = 25.73 cm, split 20 : 80 (seed 001, 9.5 (iv))
    assert a3["static_deflection_primary [m]"] + a3["static_deflection_secondary [m]"] == pytest.approx(0.2573)
    # the body bounce of the two-stage model lies near the single-deflection estimate sqrt(g/d)/2pi (within 5 %)
    assert a3["body_bounce_frequency [Hz]"] == pytest.approx(a3["deflection_frequency [Hz]"], rel=0.05)
    # softer arrangements bounce lower: A1 (0.42 cm/t) above A3 (0.83 cm/t)
    a1 = arrangement_design(p, p.arrangements[0])
    assert a1["body_bounce_frequency [Hz]"] > a3["body_bounce_frequency [Hz]"]


def test_case_quick_runs_and_reports(quick_result):
    """The simulated vertical Wz (ORE B176 track, no rail joints) against seed 001's measured vertical Wz at the
    same speed (mean of the test-track runs, appendices 1-5; A1 was not run at 70 mph): below it, since the
    model leaves out what raised the trials' index (the case's own diagnostic needs 7-12 mm joint dips to match,
    docs/cases/lhb-coach.md; wheel defects), and by less than one step of the Sperling scale (1.0; measured
    0.33-0.84)."""
    res = quick_result
    s = res.summary
    assert res.status == "ok"
    assert s["totals_power_mean_mean_abs_error [-]"] < 0.03 < s["totals_eq32_mean_abs_error [-]"]
    rows = load_wz_tables()
    compared = 0
    for nm in ("A1", "B1", "A2", "A3", "B4"):
        for mph in (40, 70):
            w = s[f"{nm}.simulated_Wz_vertical_{mph}mph [-]"]
            assert s[f"{nm}.simulated_Wz_vertical_{mph}mph label"] == comfort.sperling_label(w)
            meas = [r["wz_vertical"] for r in rows if r["arrangement"] == nm and r["speed_mph"] == mph
                    and r["appendix"] in ("1", "2", "3", "4", "5") and np.isfinite(r["wz_vertical"])]
            if meas:
                compared += 1
                assert np.mean(meas) - 1.0 < w < np.mean(meas), (nm, mph, w, meas)
    assert compared == 9
    # the softest arrangement rides best at 70 mph, as measured (seed 001, 16.7-16.9)
    assert s["A3.simulated_Wz_vertical_70mph [-]"] < s["A1.simulated_Wz_vertical_70mph [-]"]
    assert set(res.datasets) == {"design", "simulated", "measured", "joint_resonance"}
    assert not res.figures


def test_tables_loaded():
    rows = load_wz_tables()
    assert {r["arrangement"] for r in rows} >= {"A1", "B1", "A2", "A3", "B4"}
    assert np.isnan(rows[2]["wz_total"])  # appendix 1, 60 mph: no total in the seed text


def test_bad_parameter_reported():
    with pytest.raises(params.ParameterError, match="primary_share"):
        params.load("lhb_coach").with_values({"arrangements.0.primary_share": 1.5})


# ------------------------------------------------------------------------------------------------ lateral part
def test_lateral_parameter_set_has_provenance_and_seed_data():
    p = params.load("lhb_coach").part("lateral")
    assert p.schema == "bogie_vehicle_lateral"
    assert p.missing_provenance() == []
    v = p.values
    # seed 001: Plates I-II (wheelbase 9 ft 6 in, wheel 3 ft 7 in, spring bases 7 ft 4 in), 4.5.1 (2s = 68 in)
    assert v.bogie.half_wheelbase == pytest.approx(2.896 / 2)
    assert v.contact.rolling_radius == pytest.approx(1.092 / 2)
    assert v.contact.contact_half_distance == pytest.approx(34 * 0.0254)
    assert v.secondary.half_base == v.primary.half_base == pytest.approx(2.235 / 2)
    # seed 001, 4.4.2 (iv): radius of gyration about x 3.75 ft
    assert np.sqrt(v.carbody.roll_inertia / v.carbody.mass) == pytest.approx(3.75 * 0.3048, rel=1e-3)
    # new 1:20 treads: effective conicity 0.05 from the contact angle and profile radii (seed 003, Table 2 form)
    veh = BogieVehicleLateral(p)
    assert veh.values.gamma_e == pytest.approx(0.05, rel=1e-3)
    assert veh.creep_source == "Hertz + Kalker"


def test_lateral_params_of_A2_reproduce_the_bundled_set():
    # the case derives every arrangement from lhb_coach and its [lateral] block; for A2 it must give the block
    c = params.load("lhb_coach").values
    a2 = c.arrangements[2]
    derived = lateral_params(c, a2, arrangement_design(c, a2)).values
    bundled = params.load("lhb_coach").part("lateral").values
    for key in ("carbody.mass", "carbody.roll_inertia", "carbody.yaw_inertia", "carbody.pivot_half_distance",
                "bogie.mass", "bogie.yaw_inertia", "wheelset.mass", "secondary.ky", "secondary.kz", "secondary.cz",
                "primary.kz", "primary.cz", "contact.contact_angle"):
        sect, name = key.split(".")
        assert getattr(getattr(derived, sect), name) == pytest.approx(getattr(getattr(bundled, sect), name),
                                                                      rel=2e-3), key


def test_secondary_lateral_stiffness_pendulum_and_series():
    c = params.load("lhb_coach").values
    a1, a2 = c.arrangements[0], c.arrangements[2]
    m, c2 = 15000.0, 750e3
    # laminated springs on short shackles: a pendulum carrying half the body, W / l (seed 001, 4.2.2, eq. 1)
    assert secondary_lateral_stiffness(c, a1, m, c2) == pytest.approx(m * G0 / 2 / c.shackle_length_short)
    # coil springs on long shackles: pendulum in series with the coil shear, softer than either
    kp, ks = m * G0 / 2 / c.shackle_length_long, c.coil_lateral_ratio * c2
    assert secondary_lateral_stiffness(c, a2, m, c2) == pytest.approx(kp * ks / (kp + ks))
    # the body on pendulum links alone swings at sqrt(g / l) / 2 pi whatever its mass (eq. 1)
    k = secondary_lateral_stiffness(c, a1, m, c2)
    assert np.sqrt(2 * k / m) / (2 * np.pi) == pytest.approx(design.pendulum_frequency(c.shackle_length_short))


def test_17dof_body_sway_matches_borgeaud_with_rigid_bogies():
    # Second method: with rigid primary suspension, no damping and the wheelsets held by the creep forces at
    # crawling speed, the carbody's lateral-roll pair of the 17-DOF model (seed 003, eqs. 1-8) is Borgeaud's
    # sway pair (seed 001, eqs. 4-9, corrected as in raildyn.design.sway_frequencies) and its yaw mode the
    # nosing frequency of eq. (3). Tolerance 0.1 %.
    base = params.load("lhb_coach").part("lateral")
    rigid = base.with_values({"primary.ky": 1e12, "primary.kz": 1e12, "primary.kx": 1e12, "secondary.cz": 0.0,
                              "secondary.cx": 0.0, "damping_ratios.zeta_yc": 1e-9})
    f = modes(BogieVehicleLateral(rigid).linear_system(0.1)).frequencies
    body = np.sort(f[(f > 0.1) & (f < 10)])
    b = base.values
    lo, hi = design.sway_frequencies(b.carbody.mass, np.sqrt(b.carbody.roll_inertia / b.carbody.mass),
                                     4 * b.secondary.ky, 4 * b.secondary.kz, b.secondary.half_base,
                                     b.carbody.cog_above_secondary)
    fn = design.nosing_frequency(b.carbody.pivot_half_distance, 2 * b.secondary.ky, b.carbody.yaw_inertia)
    np.testing.assert_allclose(body, sorted([lo, fn, hi]), rtol=1e-3)
    # and the case's design figure for A2 is the same Borgeaud pair
    c = params.load("lhb_coach").values
    d = arrangement_design(c, c.arrangements[2])
    assert (d["sway_frequency_lower [Hz]"], d["sway_frequency_upper [Hz]"]) == pytest.approx((lo, hi), rel=2e-3)


def test_case_lateral_values_finite_and_plausible(quick_result):
    s = quick_result.summary
    for nm in ("A1", "B1", "A2", "A3", "B4"):
        # stable well above the trial speeds (the linear critical speed of the 17-DOF model)
        assert s[f"{nm}.lateral_critical_speed [m/s]"] > 70 * MPH * 1.5
        for mph in (40, 70):
            wl, wv = s[f"{nm}.simulated_Wz_lateral_{mph}mph [-]"], s[f"{nm}.simulated_Wz_vertical_{mph}mph [-]"]
            wt, n = s[f"{nm}.simulated_Wz_total_{mph}mph [-]"], s[f"{nm}.simulated_N_MV_{mph}mph [-]"]
            assert np.all(np.isfinite([wl, wt, n]))
            # the total is the power mean of the two indices, as the seed's "Total" columns (seed 001, App. 1-8;
            # eq. 32 without its factor 1/2 would exceed both)
            assert wt == pytest.approx(((wl**10 + wv**10) / 2) ** 0.1, rel=1e-9)
            assert n > 0 and s[f"{nm}.simulated_N_MV_{mph}mph label"]
            assert s[f"{nm}.simulated_Wz_lateral_{mph}mph label"] == comfort.sperling_label(wl)
        # ride index rises with speed, as in every test-track table (seed 001, appendices 1-5)
        assert s[f"{nm}.simulated_Wz_lateral_70mph [-]"] > s[f"{nm}.simulated_Wz_lateral_40mph [-]"]
        # the model lies below the measured lateral index (no joints, worn tyres, guide clearance; docs)
        assert s[f"{nm}.simulated_Wz_lateral_70mph [-]"] < s[f"{nm}.measured_Wz_lateral_mean [-]"]
    # short shackles (A1, seed 001 appendix 1) ride worse laterally at speed than long ones (A3, appendix 4)
    assert s["A1.simulated_Wz_lateral_70mph [-]"] > s["A3.simulated_Wz_lateral_70mph [-]"]
    ds = quick_result.datasets["simulated"]
    assert {"Wz_lateral", "Wz_total", "N_MV", "a_YP95", "a_ZP95"} <= set(ds.data_vars)
    # N_MV = 6 sqrt(a_YP95^2 + a_ZP95^2): the longitudinal channel counts as zero (EN 12299, standard method)
    np.testing.assert_allclose(ds.N_MV, 6 * np.sqrt(ds.a_YP95**2 + ds.a_ZP95**2), rtol=1e-12)


def test_appendix7_totals_follow_power_mean():
    # seed 001, Appendix 7 (Kotri-Karachi, 37 entries): Total = ((H^10 + V^10) / 2)^(1/10) within the
    # two-decimal rounding of the table (max 0.06), eq. (32) as printed misses by about 0.2
    rows = [r for r in load_wz_tables() if r["appendix"] == "7"]
    assert len(rows) == 37 and {r["arrangement"] for r in rows} == {"A2", "old LHB B"}
    h, v, t = (np.array([r[k] for r in rows]) for k in ("wz_horizontal", "wz_vertical", "wz_total"))
    e = np.abs(comfort.sperling_combined(h, v, method="power_mean") - t)
    assert e.mean() < 0.025 and e.max() < 0.06
    assert np.abs(comfort.sperling_combined(h, v, method="eq32") - t).mean() > 0.15


def test_one_file_per_vehicle_and_the_deprecated_alias():
    """Issue 13: the coach is one file; its [lateral] block is the 17-DOF set, validated with the file (an error
    names the key under 'lateral'); the old name still loads that block, with a DeprecationWarning saying where
    the values went."""
    p = params.load("lhb_coach")
    lat = p.part("lateral")
    assert lat.schema == "bogie_vehicle_lateral" and lat.source == "bundled:lhb_coach [lateral]"
    assert lat.values == p.values.lateral  # the same values, validated once with the file
    with pytest.warns(DeprecationWarning, match=r"\[lateral\] block of 'lhb_coach'.*part\('lateral'\)"):
        old = params.load("lhb_coach_lateral")
    assert old == lat
    with pytest.raises(params.ParameterError, match=r"lateral\.bogie\.mass"):
        p.with_values({"lateral.bogie.mass": "-1 kg"})
    # a change of the block reaches the part (and so the case's lateral model)
    q = p.with_values({"lateral.primary.ky": "3 MN/m"})
    assert q.part("lateral").values.primary.ky == pytest.approx(3e6)


def test_bad_shackles_and_lateral_set_reported():
    with pytest.raises(params.ParameterError, match=r"arrangements\.0\.shackles.*'short' or 'long'"):
        params.load("lhb_coach").with_values({"arrangements.0.shackles": "medium"})
    p = params.load("lhb_coach").with_values({"lateral_params": "gondola000"})
    with pytest.raises(params.ParameterError, match="key 'lateral_params'.*bogie_vehicle_lateral"):
        arrangement_design(p.values, p.values.arrangements[0])


# --- rail joints (raildyn.track.joints in the case) ---------------------------------------------------------


def test_joints_add_power_and_vanish_with_zero_depth(quick_result):
    s = quick_result.summary
    for nm in ("A1", "A3"):
        for mph in (40, 70):
            assert s[f"{nm}.simulated_jointed_Wz_vertical_{mph}mph [-]"] > s[f"{nm}.simulated_Wz_vertical_{mph}mph [-]"]
            assert (s[f"{nm}.simulated_jointed_Wz_lateral_{mph}mph [-]"]
                    >= s[f"{nm}.simulated_Wz_lateral_{mph}mph [-]"] - 1e-12)
    p = params.load("lhb_coach").with_values({"joint_dip_depth": 0.0, "joint_lateral_kink": 0.0}).values
    a = p.arrangements[0]
    dz = arrangement_design(p, a)
    r = lhb._simulate(p, a, dz, np.array([25.0]), "high", np.linspace(0.3, 30, 200), nmv=False)
    assert r["wz_vj"] == pytest.approx(r["wz_v"], rel=1e-12) and r["wz_lj"] == pytest.approx(r["wz_l"], rel=1e-12)


def test_joint_resonance_speed_matches_eq18():
    # seed 001, eq. (18): the joints excite the body bounce at V = f lambda; with lambda = L (one dip per rail
    # length in each rail) the lightly damped bounce peak of the 9-DOF model lies within 2 % of f_bounce L
    p = params.load("lhb_coach").values
    for a in (p.arrangements[0], p.arrangements[3]):
        dz = arrangement_design(p, a)
        pred = design.jointed_track_resonance_speed(dz["body_bounce_frequency [Hz]"], p.rail_length)
        jr = lhb.joint_resonance(p, a, dz, np.linspace(0.7 * pred, 1.3 * pred, 61))
        assert len(jr["bounce_peaks"]) == 1
        assert jr["bounce_peaks"][0] == pytest.approx(pred, rel=0.02)


def test_quick_case_reports_resonance_and_fitted_depth(quick_result):
    s = quick_result.summary
    for nm in ("A1", "B1", "A2", "A3", "B4"):
        pred = s[f"{nm}.joint_resonance_bounce_eq18_lambda_L [m/s]"]
        assert s[f"{nm}.joint_resonance_bounce_eq18_as_printed [m/s]"] == pytest.approx(2 * pred)
        assert s[f"{nm}.joint_resonance_bounce_model_peak [m/s]"] == pytest.approx(pred, rel=0.08)  # 5 mph grid
        assert 0.0 < s[f"{nm}.joint_dip_depth_matching_measured_vertical [m]"] < 0.05


def test_fitted_depth_reproduces_measured_vertical_wz():
    # the diagnostic depth d_fit solves a_w^2(d) = a_target^2 with line powers ~ d^2: run at d_fit, compare
    p0 = params.load("lhb_coach")
    v = p0.values
    a = v.arrangements[3]
    dz = arrangement_design(v, a)
    V = 60 * MPH
    f = np.linspace(0.3, 30, 300)
    r = lhb._simulate(v, a, dz, np.array([V]), "high", f, nmv=False)
    meas = np.mean([x["wz_vertical"] for x in load_wz_tables() if x["arrangement"] == "A3"
                    and x["appendix"] in ("1", "2", "3", "4", "5") and x["speed_mph"] == 60])
    target = meas ** (1 / 0.15) / K_SPECTRAL
    d_fit = v.joint_dip_depth * np.sqrt((target - r["aw_v"][0] ** 2) / (r["aw_vj"][0] ** 2 - r["aw_v"][0] ** 2))
    v2 = p0.with_values({"joint_dip_depth": float(d_fit)}).values
    r2 = lhb._simulate(v2, v2.arrangements[3], dz, np.array([V]), "high", f, nmv=False)
    assert r2["wz_vj"][0] == pytest.approx(meas, rel=1e-9)


def test_staggered_joints_roll_the_17dof_model():
    p0 = params.load("lhb_coach")
    v = p0.values
    a = v.arrangements[0]
    dz = arrangement_design(v, a)
    lat = BogieVehicleLateral(lateral_params(v, a, dz))
    aug = lhb.lateral_system_with_crosslevel(lat, 20.0)
    base = lat.linear_system(20.0)
    f = np.array([0.5, 1.5, 4.0])
    h0 = frequency_response(base, f, inputs="track.alignment", outputs=["floor.rear"]).H
    h1 = frequency_response(aug, f, inputs="track.alignment", outputs=["floor.rear"]).H
    assert np.allclose(h0, h1, rtol=1e-10, atol=0)  # the alignment path is untouched
    lv = lat.values
    assert aug.Ku[aug.dofs.index("bogie1.phi_x"), 4] == pytest.approx(2 * lv.k_zb * lv.b_b**2)
    assert aug.Ku[aug.dofs.index("bogie2.phi_x"), 7] == pytest.approx(2 * lv.k_zb * lv.b_b**2)
    # square joints leave the lateral Wz untouched except for the small kink; staggered ones raise it at 40 mph
    f = np.linspace(0.3, 30, 200)
    sq = lhb._simulate(v, a, dz, np.array([40 * MPH]), "high", f, nmv=False)
    v2 = p0.with_values({"joint_stagger": 0.5}).values
    st = lhb._simulate(v2, v2.arrangements[0], dz, np.array([40 * MPH]), "high", f, nmv=False)
    assert sq["wz_lj"][0] - sq["wz_l"][0] < 0.01 < st["wz_lj"][0] - st["wz_l"][0]


def test_bad_joint_parameters_reported():
    with pytest.raises(params.ParameterError, match=r"joint_shape.*'versine' or 'cusp'"):
        params.load("lhb_coach").with_values({"joint_shape": "square"})
    with pytest.raises(params.ParameterError, match="joint_stagger"):
        params.load("lhb_coach").with_values({"joint_stagger": 1.0})
    with pytest.raises(params.ParameterError, match="joint_dip_depth"):
        params.load("lhb_coach").with_values({"joint_dip_depth": "-2 mm"})


def test_every_reported_ride_value_has_an_interpretation_label():
    # issue 4: the interpretation scales (seed 001 sec. 7.10; EN 12299) as labels on every reported value
    from raildyn import cases

    res = cases.get("lhb-coach").run(options=cases.CaseOptions(quick=True, figures=False))
    values = [k for k in res.summary if ("Wz_" in k or "N_MV" in k) and k.endswith("[-]")]
    assert values
    missing = [k for k in values if k.replace(" [-]", " label") not in res.summary]
    assert not missing, missing[:5]


def test_the_lateral_block_must_agree_with_the_values_it_repeats(tmp_path, capsys):
    """One file per vehicle (issue 13): lhb_coach's [lateral] block repeats the bogie mass, the wheelset mass,
    the bases, ... in the 17-DOF model's form; a copy that no longer agrees is an error naming both keys (from
    Python and from the CLI), and changing both is accepted."""
    from raildyn.cli import EXIT_BAD_INPUT, main

    p = params.load("lhb_coach")
    with pytest.raises(params.ParameterError, match=r"lateral.bogie.mass = 2600 does not agree with bogie.mass = "
                                                    r"3000") as err:
        p.with_values({"bogie.mass": 3000.0})
    assert "lateral.carbody.mass = 15000 does not agree" in str(err.value)  # A2's carbody is the tare less bogies
    with pytest.raises(params.ParameterError, match=r"lateral.wheelset.mass = 1200 \(x 2 = 2400\) does not agree "
                                                    r"with unsprung_mass = 2600"):
        p.with_values({"unsprung_mass": 2600.0})
    q = p.with_values({"bogie.mass": 3000.0, "lateral.bogie.mass": 3000.0, "lateral.carbody.mass": 14200.0})
    assert q.values.bogie.mass == q.part("lateral").values.bogie.mass == 3000.0
    code = main(["--quiet", "run", "lhb-coach", "--quick", "--set", "wheelbase=3 m", "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err
    assert code == EXIT_BAD_INPUT and "lateral.bogie.half_wheelbase = 1.448 (x 2 = 2.896) does not agree with " \
                                      "wheelbase = 3" in err, err
    assert not (tmp_path / "x").exists()
