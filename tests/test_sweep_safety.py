"""Sweeps and the mistakes of issue 11: an unguarded run_sweep in a script, dead workers, the log of a sweep."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from raildyn.sweep import Store, load_spec, run_point, run_sweep
from raildyn.sweep.runner import WORKER_DIED, _exit_reason

TESTS = Path(__file__).resolve().parent
TOY = TESTS / "sweep_toycase.toml"
SWEEP = f'case = "sweep_toycase:CASE"\nparams = "{TOY}"\n[parameters.stiffness]\nvalues = ["1 MN/m", "2 MN/m"]\n'


def _script(tmp_path, body):
    (tmp_path / "sw.toml").write_text(SWEEP)
    f = tmp_path / "study.py"
    f.write_text("from raildyn.sweep import run_sweep\n" + body)
    return f


def _python(script, tmp_path, log):
    env = {**os.environ, "PYTHONPATH": str(TESTS), "RAILDYN_TOY_CALL_LOG": str(log), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=600)


def test_a_top_level_run_sweep_in_a_script_is_refused_before_any_worker_starts(tmp_path):
    log = tmp_path / "calls.log"
    r = _python(_script(tmp_path, 'run_sweep("sw.toml", "out", workers=2)\n'), tmp_path, log)
    assert r.returncode != 0
    assert "study.py: 1 problem" in r.stderr and "calls run_sweep at its top level" in r.stderr
    assert 'if __name__ == "__main__":' in r.stderr
    assert not log.exists() and not (tmp_path / "out").exists()


def test_a_script_that_starts_the_sweep_at_import_gets_a_true_message_and_a_rerun_computes_it(tmp_path):
    """The call hidden in a function defeats the source check: every worker re-imports the script and dies.
    The sweep must say so (not 'out of memory?'), record nothing as the cases' failure, and a corrected
    script must compute every case."""
    log = tmp_path / "calls.log"
    bad = _script(tmp_path, 'def main():\n    return run_sweep("sw.toml", "out", workers=1)\nmain()\n')
    r = _python(bad, tmp_path, log)
    text = (tmp_path / "out" / "failures.log").read_text()
    assert f"the {WORKER_DIED} 3 times" in text and "exit code 1" in text and "__main__" in text
    assert "out of memory" not in text
    assert not log.exists()  # no case ever ran
    assert not list((tmp_path / "out" / "cases").glob("*.json"))  # nothing recorded as a case failure
    assert r.returncode == 0 or "Traceback" not in r.stderr.splitlines()[0]
    good = _script(tmp_path, 'if __name__ == "__main__":\n    ds = run_sweep("sw.toml", "out", workers=1)\n'
                              '    assert int(ds.attrs["n_ok"]) == 2, ds.attrs\n')
    r = _python(good, tmp_path, log)
    assert r.returncode == 0, r.stderr[-2000:]
    assert len(log.read_text().splitlines()) == 2


def test_a_recorded_dead_worker_is_not_reused(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(TESTS))
    log = tmp_path / "calls.log"
    monkeypatch.setenv("RAILDYN_TOY_CALL_LOG", str(log))
    spec_file = tmp_path / "sw.toml"
    spec_file.write_text(SWEEP)
    run_sweep(spec_file, tmp_path / "out", workers=1)
    assert len(log.read_text().splitlines()) == 2
    spec = load_spec(spec_file)
    p = spec.points()[0]
    Store(tmp_path / "out").write(p.key, fingerprint=spec.fingerprint(), point={"stiffness": 1.0}, label=p.label,
                                  status="failed", summary={}, error=f"the {WORKER_DIED} 3 times (out of memory?)")
    ds = run_sweep(spec_file, tmp_path / "out", workers=1)
    assert len(log.read_text().splitlines()) == 3 and int(ds.attrs["n_ok"]) == 2


def test_exit_reasons_say_what_happened():
    assert "SIGKILL (killed: out of memory, or by hand)" in _exit_reason([-9])
    assert "SIGSEGV (a crash in compiled code)" in _exit_reason([-11, None])
    assert "exit code 1" in _exit_reason([1]) and "__main__" in _exit_reason([1])


def test_the_log_of_a_sweep_shows_the_sweeps_progress_only(tmp_path, monkeypatch, capsys):
    """Not on a terminal: plain lines of the sweep's own progress; a case's progress bars stay in the worker."""
    from raildyn import progress

    monkeypatch.setattr(progress, "_QUIET", False)
    mod = tmp_path / "barcase.py"
    mod.write_text(
        "import sweep_toycase  # noqa: F401 (its schema)\n"
        "from raildyn import progress\nfrom raildyn.cases import Case\nfrom raildyn.results import CaseResult\n"
        "def run(p, options):\n"
        "    for _ in progress.track(range(3), description='R x V map'):\n        pass\n"
        "    return CaseResult(name='barcase', summary={'k [N/m]': p.get('stiffness')})\n"
        "CASE = Case('barcase', 'a case with a progress bar', None, '-', run)\n")
    monkeypatch.syspath_prepend(str(TESTS))
    monkeypatch.syspath_prepend(str(tmp_path))
    spec = load_spec_text(tmp_path, 'case = "barcase:CASE"\nparams = "' + str(TOY) + '"\n'
                          '[parameters.stiffness]\nvalues = ["1 MN/m", "2 MN/m", "3 MN/m"]\n')
    task = {"key": "k", "label": "l", "case": "barcase:CASE", "base_toml": spec.base_toml,
            "base_source": "toy", "base_name": "toy", "changes": {"stiffness": 1e6}, "quick": True, "extra": {},
            "keep_datasets": False}
    out = run_point(task)
    assert out["ok"], out["error"]
    assert "R x V map" not in capsys.readouterr().err
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(tmp_path), str(TESTS)]))
    run_sweep(spec, tmp_path / "out", workers=1)
    err = capsys.readouterr().err
    assert "R x V map" not in err
    lines = [ln for ln in err.splitlines() if "cases done" in ln]
    assert lines and lines[-1].startswith("sweep <string>: 3/3 cases done, 0 failed")


def load_spec_text(tmp_path, text):
    from raildyn.sweep import loads_spec

    return loads_spec(text, base_dir=tmp_path)


def test_sweep_set_changes_the_base_set_like_run_set(tmp_path, capsys, monkeypatch):
    from raildyn.cli import EXIT_BAD_INPUT, main
    from raildyn.params import loads
    from raildyn.results import read_netcdf

    monkeypatch.syspath_prepend(str(TESTS))
    f = tmp_path / "sw.toml"
    f.write_text(SWEEP)
    code = main(["sweep", str(f), "--out", str(tmp_path / "a"), "--set", "damping=6000"])
    assert code == EXIT_BAD_INPUT and "number without a unit" in capsys.readouterr().err
    code = main(["sweep", str(f), "--out", str(tmp_path / "a"), "--set", "stiffness=3 MN/m"])
    assert code == EXIT_BAD_INPUT and "stiffness is swept by" in capsys.readouterr().err
    assert not (tmp_path / "a").exists()
    code = main(["-q", "sweep", str(f), "--out", str(tmp_path / "b"), "-w", "1", "--set", "damping=3 kN*s/m"])
    assert code == 0, capsys.readouterr().err
    base = loads((tmp_path / "b" / "parameters.toml").read_text())
    assert base.get("damping") == 3000.0 and base.provenance["damping"] == "user: --set on the command line"
    assert read_netcdf(tmp_path / "b" / "results.nc").attrs["n_ok"] == 2


def test_sweep_max_output_reaches_every_local_worker_and_bad_values_are_refused(tmp_path, capsys, monkeypatch):
    """`raildyn sweep --max-output` (issue 11): the limit of `raildyn run --max-output`, seen by the spawned
    workers' simulations; a value that is not a memory size, or a Dask cluster (whose workers have their own
    environment), is bad input before anything runs."""
    from raildyn.cli import EXIT_BAD_INPUT, main

    monkeypatch.syspath_prepend(str(TESTS))
    monkeypatch.setenv("PYTHONPATH", str(TESTS))
    monkeypatch.setenv("RAILDYN_MAX_OUTPUT_BYTES", "1 GB")  # restored after the test: the CLI sets it
    env_log = tmp_path / "env.log"
    monkeypatch.setenv("RAILDYN_TOY_ENV_LOG", str(env_log))
    f = tmp_path / "sw.toml"
    f.write_text(SWEEP)
    code = main(["-q", "sweep", str(f), "--out", str(tmp_path / "bad"), "--max-output", "2 kg"])
    assert code == EXIT_BAD_INPUT and "--max-output '2 kg'" in capsys.readouterr().err
    code = main(["-q", "sweep", str(f), "--out", str(tmp_path / "bad"), "--max-output", "2 GB",
                 "--scheduler", "tcp://127.0.0.1:1"])
    assert code == EXIT_BAD_INPUT and "RAILDYN_MAX_OUTPUT_BYTES" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists() and not env_log.exists()
    code = main(["-q", "sweep", str(f), "--out", str(tmp_path / "ok"), "-w", "1", "--max-output", "3 GB"])
    assert code == 0, capsys.readouterr().err
    assert [float(x) for x in env_log.read_text().split()] == [3e9, 3e9]
