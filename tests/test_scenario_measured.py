"""A measured track recording as the irregularities of a scenario, from a file alone and from the CLI (issue 15:
'the measured track as input to any simulation').

The reference is the recording itself: under the leading wheelset of a vehicle run at constant speed the
cross level that the contact is given (the irregularity of the layout) is the recording's cross level at that
position (read_csv's channels, converted by pint), and the lateral response is zero only on ideal track.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from raildyn import params
from raildyn.track import measured

SCENARIO = """
schema = "scenario"
description = "bundled coach on tangent track over the bundled synthetic recording"
vehicle = {{ value = "coach003", source = "user: the bundled vehicle file" }}
duration = {{ value = "{duration}", source = "user: a short run" }}
dt_out = {{ value = "0.01 s", source = "user" }}

[track]
segments = [{{ tangent = {{ value = "3000 m", source = "user" }} }}]
{measured}

[speed]
constant = {{ value = "30 m/s", source = "user" }}
"""

MEASURED = """[track.measured]
recording = { value = "synthetic_b176", source = "user: the bundled synthetic recording" }
offset = { value = "20 m", source = "user: the recording starts 20 m ahead of the vehicle" }
"""


def _write(tmp_path, duration="1.5 s", measured_block=MEASURED):
    p = tmp_path / "scn.toml"
    p.write_text(textwrap.dedent(SCENARIO.format(duration=duration, measured=measured_block)))
    return p


def test_layout_irregularities_are_the_recordings_signals(tmp_path):
    sc = params.load(_write(tmp_path))
    rec = measured.load("synthetic_b176")
    irr = rec.layout_irregularities(offset=20.0)
    assert sc.values.track.measured.offset == pytest.approx(20.0)
    s = np.array([25.0, 80.0, 400.0])
    for kind in ("vertical", "alignment", "crosslevel"):
        ref = np.interp(s - 20.0 + rec.s[0], rec.s, rec.signal(kind))
        np.testing.assert_allclose(irr[kind].sample(s), ref, rtol=1e-12)


def test_spectra_and_recording_together_are_refused(tmp_path):
    both = MEASURED + '\n[[track.irregularities]]\nkind = "alignment"\n'
    with pytest.raises(params.ParameterError, match="either 'irregularities'.*or 'measured'"):
        params.load(_write(tmp_path, measured_block=both))


def test_a_missing_recording_names_the_key_and_the_bundled_ones(tmp_path):
    from raildyn.assembly import run_scenario

    bad = MEASURED.replace('"synthetic_b176"', '"synthetic_b177"')
    with pytest.raises(ValueError, match=r"track.measured.recording = 'synthetic_b177'.*synthetic_b176"):
        run_scenario(_write(tmp_path, measured_block=bad))


def test_raildyn_run_on_a_measured_track_from_the_cli(tmp_path):
    """`raildyn run scn.toml`: the coach runs over the recording; on ideal track the same run stays centred,
    over the recording the wheelsets move laterally (the alignment has a standard deviation of about 1 mm)."""
    out = tmp_path / "out"
    p = _write(tmp_path)
    r = subprocess.run([sys.executable, "-m", "raildyn", "--quiet", "run", str(p), "--out", str(out)],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    summ = json.loads((out / "summary.json").read_text())
    assert summ["status"] == "ok"
    import xarray as xr

    ds = xr.open_dataset(out / "simulation.nc")
    y_ws = np.abs(ds["y"].sel(body="wheelset1").values).max()
    ds.close()
    assert y_ws > 1e-4  # > 0.1 mm lateral motion over a recording with alignment of about 1 mm standard deviation
    ideal = tmp_path / "ideal"
    r = subprocess.run([sys.executable, "-m", "raildyn", "--quiet", "run", str(_write(tmp_path, measured_block="")),
                        "--out", str(ideal)], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    ds = xr.open_dataset(ideal / "simulation.nc")
    y_ideal = np.abs(ds["y"].sel(body="wheelset1").values).max()
    ds.close()
    assert y_ideal < 1e-6
