"""Long runs and interruption (issue 11): the output size is estimated and a run above the limit refused before
anything is computed; the compiled integrator runs in chunks, so that Ctrl-C stops a run between two chunks and
keeps what was computed (status "interrupted", exit 130 from the CLI), and a chunked run is the same, step for
step, as one run in one call; a wheelset that leaves the contact table is reported with the state that left it.
"""

from __future__ import annotations

import importlib
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from raildyn import params
from raildyn.models import FreightWagon
from raildyn.simulate import OutputTooLargeError, estimate_output, simulate
from raildyn.track.layout import TrackLayout

REPO = Path(__file__).resolve().parents[1]
simulate_module = importlib.import_module("raildyn.simulate")  # the module (raildyn.simulate is also callable)


@pytest.fixture(scope="module")
def wagon():
    return FreightWagon("hbbills311")


def _no_integration(monkeypatch):
    """Any attempt to tabulate the track or integrate fails the test (the refusal must come first)."""
    import raildyn.integrator

    def boom(*a, **k):
        raise AssertionError("the run was started although it should have been refused")

    monkeypatch.setattr(raildyn.integrator, "dopri5_start", boom)
    monkeypatch.setattr(simulate_module, "_prepare", boom)


def test_a_1e5_s_run_is_refused_before_anything_is_computed(wagon, monkeypatch):
    _no_integration(monkeypatch)
    monkeypatch.delenv("RAILDYN_MAX_OUTPUT_BYTES", raising=False)
    with pytest.raises(OutputTooLargeError) as e:
        simulate(wagon, TrackLayout.curve_entry(300.0, 0.05), 15.0, 1e5)
    msg = str(e.value)
    est = estimate_output(wagon, 1e5, 0.01)
    assert est["samples"] == 10_000_001
    assert f"{est['samples']:,} samples" in msg and "GB" in msg and "limit of 1 GB" in msg
    for advice in ("larger dt_out", "fewer outputs", "shorter duration", "max_output_bytes",
                   "RAILDYN_MAX_OUTPUT_BYTES"):
        assert advice in msg, advice
    # the dt_out it proposes does fit, and a little less does not
    dt_ok = float(re.search(r"dt_out \(>= ([0-9.e+-]+) s fits\)", msg).group(1))
    assert estimate_output(wagon, 1e5, dt_ok * 1.001)["bytes"] <= 1e9
    assert estimate_output(wagon, 1e5, dt_ok * 0.9)["bytes"] > 1e9


def test_the_limit_is_settable_by_keyword_and_environment(wagon, monkeypatch):
    _no_integration(monkeypatch)
    est = estimate_output(wagon, 100.0, 0.01)
    lay = TrackLayout.curve_entry(300.0, 0.05)
    with pytest.raises(OutputTooLargeError):
        simulate(wagon, lay, 15.0, 100.0, max_output_bytes=est["bytes"] * 0.99)
    with pytest.raises(OutputTooLargeError):
        simulate(wagon, lay, 15.0, 100.0, max_output_bytes=f"{est['bytes'] * 0.99 / 1e6} MB")
    monkeypatch.setenv("RAILDYN_MAX_OUTPUT_BYTES", f"{est['bytes'] * 0.99:.0f}")
    with pytest.raises(OutputTooLargeError):
        simulate(wagon, lay, 15.0, 100.0)
    # fewer outputs are smaller (only what is asked for counts beside the integrator's buffers)
    assert estimate_output(wagon, 100.0, 0.01, ("bodies",))["bytes"] < est["bytes"]
    # under the limit it starts (and reaches the integrator, refused here by the test's stub)
    with pytest.raises(AssertionError, match="was started"):
        simulate(wagon, lay, 15.0, 100.0, max_output_bytes=est["bytes"] * 1.01)
    for bad in ("abc", "4 kg", float("nan"), -1.0):
        with pytest.raises(ValueError, match="max_output_bytes|RAILDYN_MAX_OUTPUT_BYTES"):
            simulate(wagon, lay, 15.0, 1.0, max_output_bytes=bad)


def test_estimate_counts_what_the_run_keeps(wagon):
    """The estimate's dataset part against what xarray reports for the dataset of a real (short) run."""
    res = simulate(wagon, TrackLayout.curve_entry(300.0, 0.05), 15.0, 0.2, dt_out=0.01)
    ds = res.dataset
    kept = sum(v.nbytes for v in ds.data_vars.values() if "time" in v.dims)
    est = estimate_output(wagon, 0.2, 0.01)
    assert est["samples"] == ds.sizes["time"] == 21
    assert est["dataset_bytes"] == pytest.approx(kept, rel=0.02)
    buffers = 8 * 21 * (1 + wagon.n_states + wagon.diag_size)
    assert est["bytes"] == pytest.approx(est["dataset_bytes"] + buffers, rel=1e-12)


def test_chunked_run_is_the_same_as_one_call(wagon, monkeypatch):
    """Chunks of 7 step attempts against a single chunk and against the one-call integrator dopri5: the same
    samples, bit for bit, and the same step counts (the integrator's whole state is carried between chunks)."""
    from raildyn.integrator import TABLEAU, dopri5

    lay = TrackLayout.curve_entry(300.0, 0.15, tangent=5.0, transition=20.0, curve=100.0)
    monkeypatch.setattr(simulate_module, "_chunk_budget", lambda steps, seconds: 7)
    small = simulate(wagon, lay, 15.0, 1.5, dt_out=0.01, outputs=("bodies", "wheels", "states"))
    monkeypatch.setattr(simulate_module, "_chunk_budget", lambda steps, seconds: 2 ** 40)
    big = simulate(wagon, lay, 15.0, 1.5, dt_out=0.01, outputs=("bodies", "wheels", "states"))
    assert small.status == big.status == "ok"
    assert small.stats == big.stats and small.stats["steps"] > 100
    for v in ("x", "Q", "Y"):
        assert np.array_equal(small.dataset[v].values, big.dataset[v].values), v
    # one call of the whole-run integrator on the same problem
    table, prof = simulate_module._prepare(wagon, lay, 15.0, 1.5, 0.0)
    x0 = wagon.initial_state()
    n, nout = wagon.n_states, 151
    out_t, out_x, out_d = np.zeros(nout), np.zeros((nout, n)), np.zeros((nout, wagon.diag_size))
    A, B, C, E = TABLEAU
    st, k, *_ , nsteps, nrej, nfev = dopri5(
        wagon.rhs, wagon.rhs_args(table, prof.t, prof.V), x0, 0.0, 1.5, 0.01, 1e-5,
        simulate_module.absolute_tolerances(wagon, 1e-5), 0.01, A, B, C, E, out_t, out_x, out_d,
        np.asarray(wagon.lateral_indices, dtype=np.int64), 0.5)
    assert st == 0 and k == nout and nsteps == small.stats["steps"] and nfev == small.stats["rhs_evaluations"]
    assert np.array_equal(out_x, small.dataset["x"].values)


def test_leaving_the_table_reports_the_state_that_left_it():
    """The message gives the refused state (beyond the table), not the last stored sample (inside it)."""
    p = params.load("hbbills311").with_values({"contact.table_halfwidth": "5 mm"})
    w = FreightWagon(p)
    lay = TrackLayout.curve_entry(300.0, 0.15, tangent=5.0, transition=20.0, curve=500.0)
    res = simulate(w, lay, 12.0, 10.0, dt_out=0.05)
    assert res.status == "left the contact table"
    m = re.search(r"at t = ([0-9.]+) s .*?(wheelset\d) at s = ([0-9.]+) m reached y = (-?[0-9.]+) mm relative to "
                  r"the track, beyond the contact table \(\+/-5\.0 mm\)", res.message)
    assert m, res.message
    t_ev, body, s_ev, y_ev = float(m.group(1)), m.group(2), float(m.group(3)), float(m.group(4))
    ds = res.dataset
    y_last = float(ds["y"].sel(body=body).values[-1]) * 1e3
    # the reported state is the one at the table's edge (the integrator narrows the step to < 1e-7 s there),
    # not the last stored sample, which is inside the table
    assert abs(abs(y_ev) - 5.0) < 0.01, (y_ev, y_last)
    assert abs(y_last) < abs(y_ev) - 0.02, (y_ev, y_last)
    # the event lies after the last sample and before the next one (dt_out = 0.05 s)
    assert res.t_end <= t_ev < res.t_end + 0.05
    x_body = w.wheelset_positions()[body]
    assert float(ds["s"].values[-1]) + x_body <= s_ev < float(ds["s"].values[-1]) + x_body + 12.0 * 0.05


def test_ctrl_c_while_compiling_is_kept_for_the_first_chunk(wagon, monkeypatch):
    """Ctrl-C that arrives before the first chunk (while numba compiles, where a KeyboardInterrupt would be lost in
    its ctypes callbacks) is remembered and stops the run at the first chunk boundary; the handler is restored."""
    import raildyn.integrator

    real = raildyn.integrator.dopri5_start

    def start_then_ctrl_c(*a):
        real(*a)
        os.kill(os.getpid(), signal.SIGINT)

    monkeypatch.setattr(raildyn.integrator, "dopri5_start", start_then_ctrl_c)
    before = signal.getsignal(signal.SIGINT)
    res = simulate(wagon, TrackLayout.curve_entry(300.0, 0.05), 15.0, 5.0, on_interrupt="return")
    assert res.status == "interrupted" and "interrupted (Ctrl-C) at t = 0.000 s of 5 s" in res.message
    assert res.dataset.sizes["time"] == 1 and res.t_end == 0.0
    assert signal.getsignal(signal.SIGINT) is before
    with pytest.raises(simulate_module.SimulationInterrupted) as e:
        simulate(wagon, TrackLayout.curve_entry(300.0, 0.05), 15.0, 5.0)
    assert isinstance(e.value, KeyboardInterrupt) and e.value.result.status == "interrupted"


SCRIPT = """
import signal
import sys
signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal, even if the test runner ignores it
import numpy as np
from raildyn.models import FreightWagon
from raildyn.results import write_netcdf
from raildyn.simulate import simulate
from raildyn.track.layout import TrackLayout

wagon = FreightWagon("hbbills311")
lay = TrackLayout.curve_entry(1000.0, 0.05, curve=20000.0)
simulate(wagon, lay, 20.0, 0.05)                       # compile first
print("ready", flush=True)
res = simulate(wagon, lay, 20.0, 900.0, dt_out=0.01, on_interrupt="return")
write_netcdf(res.dataset, sys.argv[1])
print("status", res.status, "t_end", res.t_end, "|", res.message, flush=True)
"""


def _start_and_interrupt(argv, ready, tmp_path, after=2.0, wait=None):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path, env=env)
    lines = []
    for line in proc.stdout:
        lines.append(line)
        if ready(line):
            break
    else:
        proc.wait(timeout=30)
        pytest.fail(f"the process ended before it was ready: {''.join(lines)} {proc.stderr.read()}")
    time.sleep(after if wait is None else wait(lines[-1]))
    proc.send_signal(signal.SIGINT)
    try:
        # generous (no timing is asserted): it stops at the next chunk (~0.1 s), writes what it has and exits, which
        # on this 2-core machine shared by many jobs can take 15 s; the whole 900 s run would take minutes
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        pytest.fail(f"Ctrl-C did not stop the run within 60 s: {out} {err}")
    return proc.returncode, "".join(lines) + out, err


def test_ctrl_c_stops_a_long_simulate_and_keeps_the_samples(tmp_path):
    import xarray as xr

    script = tmp_path / "long.py"
    script.write_text(textwrap.dedent(SCRIPT))
    nc = tmp_path / "partial.nc"
    code, out, err = _start_and_interrupt([sys.executable, str(script), str(nc)], lambda s: s.startswith("ready"),
                                          tmp_path)
    assert code == 0, err
    m = re.search(r"status interrupted t_end ([0-9.]+) \| interrupted \(Ctrl-C\) at t = ([0-9.]+) s of 900 s", out)
    assert m, out + err
    t_end = float(m.group(1))
    assert 0.0 < t_end < 900.0
    with xr.open_dataset(nc) as ds:
        assert ds.attrs["status"] == "interrupted"
        assert float(ds["time"].values[-1]) == pytest.approx(t_end)
        assert np.all(np.isfinite(ds["y"].values))
        assert ds.sizes["time"] == round(t_end / 0.01) + 1


def test_ctrl_c_in_raildyn_run_writes_the_partial_run_and_exits_130(tmp_path):
    """`raildyn run` of a scenario interrupted during its simulation: exit 130, the samples so far written
    (atomically, as a raildyn output with status "interrupted"), a message saying where."""
    import json

    import xarray as xr

    out_dir = tmp_path / "run"
    script = tmp_path / "cli.py"
    script.write_text(textwrap.dedent(f"""
        import signal
        import sys
        signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal
        import time
        from raildyn import params
        from raildyn.assembly import assemble, run_scenario
        from raildyn.cli import main

        run_scenario(params.load("bogie_coach_curve").with_values({{"duration": "0.05 s"}}))   # compile first
        t0 = time.perf_counter()
        assemble("coach003")
        print("ready", time.perf_counter() - t0, flush=True)   # what the run takes before its simulation starts
        sys.exit(main(["run", "scenario", "--set", "duration=900 s", "--out", {str(out_dir)!r}]))
    """))
    # Ctrl-C well after the run's simulation has started: three times the assembly it does first, plus 3 s
    code, out, err = _start_and_interrupt([sys.executable, str(script)], lambda s: s.startswith("ready"), tmp_path,
                                          wait=lambda line: 3.0 + 3.0 * float(line.split()[1]))
    assert code == 130, out + err
    assert "interrupted (Ctrl-C) while running scenario" in err and str(out_dir) in err, err
    summary = json.loads((out_dir / "summary.json").read_text())
    assert summary["status"] == "interrupted" and 0 < summary["t_end [s]"] < 900
    marker = json.loads((out_dir / ".raildyn-output.json").read_text())
    assert "simulation_interrupted.nc" in marker["files"]
    with xr.open_dataset(out_dir / "simulation_interrupted.nc") as ds:
        assert ds.attrs["status"] == "interrupted"
        assert float(ds["time"].values[-1]) == pytest.approx(summary["t_end [s]"])
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]  # nothing half-written left


def test_raildyn_run_refuses_a_too_long_scenario_before_it_runs(tmp_path, capsys):
    from raildyn.cli import EXIT_BAD_INPUT, main

    out_dir = tmp_path / "long"
    code = main(["--quiet", "run", "scenario", "--set", "duration=1e5 s", "--out", str(out_dir)])
    err = capsys.readouterr().err
    assert code == EXIT_BAD_INPUT, err
    assert "samples" in err and "above the limit of 1 GB" in err and "--max-output" in err
    assert not out_dir.exists()
    code = main(["--quiet", "run", "scenario", "--max-output", "2 kg", "--out", str(out_dir)])
    assert code == EXIT_BAD_INPUT and "--max-output" in capsys.readouterr().err
