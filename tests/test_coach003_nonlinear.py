"""Ride of the seed 003 coach over ORE B176 alignment: why the nonlinear run's RMS accelerations differ from the
17-DOF random response, one step at a time (case coach003-nonlinear, docs/cases/coach003-nonlinear.md).

References: the independent hand-written 17-DOF model (raildyn.models.BogieVehicleLateral, seed 003 eqs. 1-10,
random response eqs. 26-29); a second method for the nonlinear run, the same vehicle linearised from its contact
tables with its track inputs taken from the compiled right-hand side (raildyn.assembly.track_inputs) and driven
by the same track (exact modal time response) or by the spectrum (random response); and an invariance of rigid
motion (a vehicle rolling along straight rails laid at a small angle to the centre line feels the same forces
as on straight rails along it)."""

import numpy as np
import pytest

from raildyn.analysis import random_response
from raildyn.assembly import assemble
from raildyn.assembly import rhs as R
from raildyn.assembly.linear_contact import EquivalentContact
from raildyn.assembly.track_inputs import track_inputs, with_track_inputs
from raildyn.models import BogieVehicleLateral
from raildyn.track.irregularity import OREB176
from raildyn.track.layout import TrackLayout

KMH = 3.6
SPEC = OREB176("alignment", "low")
H_P = 0.1  # dumitriu2015 carbody.floor_depth
POINTS = {f"floor.{p}": ("carbody", x, -H_P) for p, x in (("centre", 0.0), ("front", 9.5), ("rear", -9.5))}
OUTS = [f"{p}:acc" for p in POINTS]


@pytest.fixture(scope="module")
def coach():
    return assemble("coach003")


def _rms(system, V, outputs=OUTS):
    f = np.geomspace(V / 100, V / 3, 1500)  # the ride's wavelength band, 3-100 m
    rr = random_response(system, {"track.alignment": SPEC}, V, f, outputs)
    return np.array([rr.rms[o] for o in outputs])


@pytest.mark.parametrize("creep", ["printed", "relative"])
def test_equivalent_contact_alignment_input_reproduces_the_17dof_random_response(coach, creep):
    # the assembled coach with the 17-DOF model's contact and its alignment input (seed 003 eqs. 7-8, kappa as
    # printed or relative) against the hand-written 17-DOF model: two codes of one linear vehicle, 0.5 %
    V = 160 / KMH
    ref = BogieVehicleLateral("dumitriu2015", alignment_creep=creep)
    ec = EquivalentContact.from_bogie_lateral(ref)
    full = _rms(with_track_inputs(coach, V, contact=ec, alignment_creep=creep, points=POINTS), V)
    r17 = _rms(ref.linear_system(V), V, [f"floor.{p}:acc" for p in ("centre", "front", "rear")])
    np.testing.assert_allclose(full, r17, rtol=0.005)


def test_printed_and_relative_alignment_creep_differ_by_11_percent(coach):
    # the size of the input-kinematics effect (docs table): kappa = phi instead of phi - 1 lowers the floor RMS
    # at 160 km/h by 10.5-12 % (all three points); the tolerance only asks for more than 8 %
    V = 160 / KMH
    pr = _rms(BogieVehicleLateral("dumitriu2015", alignment_creep="printed").linear_system(V), V,
              [f"floor.{p}:acc" for p in ("centre", "front", "rear")])
    rel = _rms(BogieVehicleLateral("dumitriu2015", alignment_creep="relative").linear_system(V), V,
               [f"floor.{p}:acc" for p in ("centre", "front", "rear")])
    assert np.all(rel / pr < 0.92), rel / pr


def test_track_inputs_are_translation_invariant(coach):
    # shifting the rails by delta under every wheelset is shifting the whole vehicle by -delta: the suspension
    # does not see it, so sum_j Ku_j = K e_y with e_y the lateral translation of every body (central differences)
    V = 160 / KMH
    sys = coach.linear_system(V)
    Ku, _ = track_inputs(coach, V, "alignment")
    e = np.array([1.0 if d.endswith(".y") else 0.0 for d in sys.dofs])
    ref = sys.K @ e
    np.testing.assert_allclose(Ku.sum(axis=1), ref, atol=2e-4 * np.abs(ref).max())


def test_track_inputs_reject_a_perturbation_reaching_the_next_wheelset(coach):
    with pytest.raises(ValueError, match="reaches the next wheelset"):
        track_inputs(coach, 40.0, half=2.0)
    with pytest.raises(ValueError, match="must be one of"):
        track_inputs(coach, 40.0, "gauge")


def test_rolling_along_skewed_rails_gives_the_forces_of_straight_rails(coach):
    # rails laid straight at the angle eps to the centre line (alignment zeta = eps s) and the coach rolling
    # along them (every body at y = eps x_b, yawed by eps, moving laterally at V eps): a rigid motion of the
    # whole system, so every acceleration is that of the coach on straight rails along the centre line
    V, eps = 160 / KMH, 2e-4
    x0 = coach.initial_state()
    lo, hi = coach.track_extent()
    lay = TrackLayout().tangent(400.0)
    tab = lay.tabulate(ds=0.25, s_min=lo - 50.0, s_max=hi + 100.0)
    nb = len(coach.bodies)
    d = np.zeros(coach.diag_size)

    def acc(x, table):
        out = np.zeros(len(x))
        R.rhs(0.0, x, coach.rhs_args(table, [0.0], [V]), out, d)
        return out[5 * nb:10 * nb]

    a0 = acc(x0.copy(), tab)
    skew = lay.tabulate(ds=0.25, s_min=lo - 50.0, s_max=hi + 100.0)
    skew.alignment[:] = eps * skew.s
    x = x0.copy()
    for b in range(nb):
        xb = float(coach.B[b, R.B_X])
        x[5 * b] += eps * xb
        x[5 * b + 4] += eps
        x[5 * nb + 5 * b] += V * eps
    a1 = acc(x, skew)
    ws = [5 * int(coach.WI[w, 0]) for w in range(coach.WI.shape[0])]
    f22 = EquivalentContact.from_bogie_lateral("dumitriu2015").f22
    scale = 2 * f22 * eps / float(coach.B[int(coach.WI[0, 0]), R.B_MASS])  # the spurious creep acceleration
    assert np.abs(a1[ws] - a0[ws]).max() < 0.02 * scale, (a1[ws] - a0[ws]) / scale


# ------------------------------------------------------------------------------------------ the nonlinear ride
@pytest.fixture(scope="module")
def long_ride(coach):
    # 300 s per speed: the line spectrum of the 300-harmonic synthesis is then resolved (1/T below the harmonics'
    # spacing of 0.0054 Hz at the 0.46 Hz carbody mode), so the record's RMS scatter is below 2 % (40 records of
    # 36 s scatter by 7-10 %; docs); about 11 s of CPU per speed
    from raildyn.cases.coach003_nonlinear import ride

    ds, _ = ride(coach, BogieVehicleLateral("dumitriu2015"), (160.0, 200.0), duration=300.0)
    assert list(ds["status"].values) == ["ok", "ok"]
    return ds


@pytest.mark.slow
def test_nonlinear_ride_matches_its_linearisation(long_ride):
    # second method: the coach linearised from its contact tables about the running state, with the track inputs
    # of the same right-hand side (track_inputs), over the same 296 s of track (exact modal time response) and as
    # a random response. Contact on the treads: contact angles below 0.3 rad (S1002 / UIC60 tread about 0.06 rad,
    # flange about 1.2 rad).
    ds = long_ride
    assert float(ds["contact_angle_max"].max()) < 0.3
    rec = ds["rms_nonlinear"] / ds["rms_linear_record"]
    # 3 % (observed 0.982-1.008) except the carbody centre at 200 km/h (below)
    ok = rec.values.copy()
    ok[1, 0] = 1.0
    np.testing.assert_allclose(ok, 1.0, atol=0.03)
    # the centre at 200 km/h is carried by the bogies' kinematic mode (5.1 Hz, 8 % damped from the tables at
    # 80 % of the linear critical speed): the contact's nonlinearity damps it, 0.89 (0.84-0.94 allowed)
    assert 0.84 < float(rec[1, 0]) < 0.94
    # the record against the random response of the same linearisation: scatter of a 296 s record, 3 %
    np.testing.assert_allclose((ds["rms_linear_record"] / ds["rms_linear"]).values, 1.0, atol=0.03)


@pytest.mark.slow
def test_centre_at_200kmh_is_linear_at_a_twentieth_of_the_amplitude(coach):
    # the -11 % of the centre at 200 km/h is amplitude-dependent contact: at 0.05 x the ORE B176 amplitude
    # (wheelsets below 0.3 mm) the nonlinear run is its linearisation over the same track within 2 % (observed
    # 1.001 / 0.999 / 0.999)
    from raildyn.cases.coach003_nonlinear import ride

    ds, _ = ride(coach, BogieVehicleLateral("dumitriu2015"), (200.0,), duration=60.0, scale=0.05)
    assert float(ds["wheelset_y_max"].max()) < 0.3e-3
    np.testing.assert_allclose((ds["rms_nonlinear"] / ds["rms_linear_record"]).values, 1.0, atol=0.02)


@pytest.mark.slow
def test_nonlinear_ride_within_10_percent_of_the_17dof_random_response(long_ride):
    # issue 13: within 10 % where the contact stays on the tread (seed 003's printed alignment creep)
    ds = long_ride
    assert ds["rms_17dof"].attrs["alignment_creep"] == "printed"
    np.testing.assert_allclose((ds["rms_nonlinear"] / ds["rms_17dof"]).values, 1.0, atol=0.10)
