"""No traceback reaches the user: every CLI command, given bad input, ends with a message and exit status 2.

The commands are discovered from the typer app (a command added later is tested too). Each parameter of each
command gets, in turn, a set of bad values while the others hold good ones (chosen from the parameter's name or
the unit its help states); every such call must exit 2 ("bad input", raildyn.cli.EXIT_BAD_INPUT) with an
"error:" line, never 3 (an internal error) and never with a traceback. The named mistakes of issue 11 are
tested one by one below, with the text of their messages.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import typer

from raildyn import params
from raildyn.cli import EXIT_BAD_INPUT, app, main

REPO = Path(__file__).resolve().parents[1]


def _commands():
    def walk(cmd, path):
        if hasattr(cmd, "commands"):
            for name, sub in sorted(cmd.commands.items()):
                yield from walk(sub, [*path, name])
        else:
            yield path, cmd

    return list(walk(typer.main.get_command(app), []))


COMMANDS = _commands()

#: A good value for a quantity option, by the unit its help text states in brackets.
GOOD_BY_UNIT = {"m": "1 m", "mm": "10 mm", "kg": "1000 kg", "kg*m**2": "1e5 kg*m**2", "N/m": "1e6 N/m",
                "N*s/m": "1e4 N*s/m", "N": "1e4 N", "Hz": "2 Hz", "m/s": "20 m/s", "-": "0.1", "mrad": "1 mrad",
                "s": "1 s"}


@pytest.fixture
def files(tmp_path):
    binary = tmp_path / "binary.toml"
    binary.write_bytes(bytes(range(256)) * 8)
    foreign = tmp_path / "thesis"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("\\documentclass{article}")
    sweep = tmp_path / "sweep.toml"
    sweep.write_text('case = "plate004"\nquick = true\n[parameters.mass]\npath = "body.mass"\nvalues = ["100 kg"]\n')
    pfile = tmp_path / "plate.toml"
    pfile.write_text(params.load("plate004").to_toml())
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 3000 + "]" * 3000 + "\n")
    return {"binary": binary, "foreign": foreign, "sweep": sweep, "pfile": pfile, "deep": deep,
            "missing": tmp_path / "missing.toml", "dir": tmp_path, "tmp": tmp_path}


def _good(cmd_path, param, files):
    name = param.name
    special = {
        "target": "plate004", "files": str(files["pfile"]), "name": "plate004", "directory": str(files["dir"]),
        "file": str(files["sweep"]), "wheel": "S1002", "rail": "UIC60",
        "out": str(files["tmp"] / ("t.nc" if cmd_path[0] == "contact" else "new-out")),
    }
    if name in special:
        return special[name]
    return None  # optional: left at its default


def _good_required(param):
    m = re.search(r"\[([^\]]+)\]", param.help or "")
    unit = m.group(1) if m else "-"
    return GOOD_BY_UNIT.get(unit, "1")


def _bad_values(cmd_path, param, files):
    name = param.name
    if name == "out":
        return [str(files["binary"]), str(files["foreign"]), "/proc/raildyn-not-writable/x"]
    if name in ("target", "files", "file", "directory", "name", "wheel", "rail", "tls_ca_file", "tls_cert",
                "tls_key"):
        return [str(files["binary"]), str(files["missing"]), str(files["deep"]), "", "nan"]
    if name == "workers":
        return ["0", "-2"]
    if name == "set_":
        return ["nonsense", "body.mass=nan kg", "body.mass=3", "=3", "body.mass=1e300 kg"]
    return ["nan", "inf", "-1e999", "abc", "1e300 kg", ""]


def _argv(cmd_path, cmd, values):
    argv = list(cmd_path)
    for p in cmd.params:
        if p.name not in values:
            continue
        v = values[p.name]
        if p.param_type_name == "argument":
            argv.append(v)
        else:
            argv += [p.opts[0], v]
    return argv


def _cases(files):
    out = []
    for cmd_path, cmd in COMMANDS:
        params_ = [p for p in cmd.params if not getattr(p, "is_flag", False) and p.name not in ("scheduler",)]
        base = {}
        for p in params_:
            g = _good(cmd_path, p, files)
            if g is None and p.required:
                g = _good_required(p)
            if g is not None:
                base[p.name] = g
        for p in params_:
            for bad in _bad_values(cmd_path, p, files):
                out.append(_argv(cmd_path, cmd, {**base, p.name: bad}))
        out.append([*cmd_path, "--no-such-option"])
    return out


def test_every_command_is_discovered_and_takes_quiet():
    names = {" ".join(p) for p, _ in COMMANDS}
    assert {"run", "validate", "params", "cases", "sweep", "report", "contact table", "design pendulum"} <= names
    for path, cmd in COMMANDS:
        opts = {o for p in cmd.params for o in getattr(p, "opts", [])}
        assert "--quiet" in opts and "-q" in opts, path


def test_every_command_with_bad_input_gives_a_message_not_a_traceback(files, capsys, monkeypatch):
    monkeypatch.chdir(files["tmp"])
    problems = []
    cases = _cases(files)
    assert len(cases) > 200
    for argv in cases:
        code = main(["--quiet", *argv])
        cap = capsys.readouterr()
        text = cap.out + cap.err
        if "Traceback" in text or code != EXIT_BAD_INPUT or not ("error" in text.lower() or "problem" in text):
            problems.append(f"raildyn {' '.join(argv)!s} -> exit {code}: {text.strip()[-300:]}")
    assert not problems, f"{len(problems)} of {len(cases)} calls:\n" + "\n".join(p[:400] for p in problems[:60])


# ----------------------------------------------------------------------------------- the named mistakes
def _run(capsys, *argv):
    code = main(list(argv))
    cap = capsys.readouterr()
    assert "Traceback" not in cap.out + cap.err
    return code, cap.out + cap.err


def test_validate_reports_a_binary_file_and_still_checks_the_files_after_it(files, capsys):
    good = REPO / "src/raildyn/data/params/gondola000.toml"
    code, text = _run(capsys, "validate", str(files["binary"]), str(files["deep"]), str(good))
    assert code == EXIT_BAD_INPUT
    assert f"{files['binary']}: 1 problem" in text and "not a text file" in text
    assert f"{files['deep']}: 1 problem" in text and "nested" in text
    assert f"{good}: ok, schema freight_wagon_vertical" in text


def test_sweep_file_with_case_of_the_wrong_type(tmp_path, capsys):
    f = tmp_path / "s.toml"
    f.write_text('case = 5\n[parameters.k]\npath = "suspension.stiffness"\nvalues = ["100 t/m"]\n')
    code, text = _run(capsys, "sweep", str(f), "--out", str(tmp_path / "o"))
    assert code == EXIT_BAD_INPUT
    assert f"{f}: 1 problem" in text and "key 'case': given 5" in text and "bundled case name" in text
    assert not (tmp_path / "o").exists()


def test_printed_parameter_set_run_as_a_file_names_the_case_and_schema(tmp_path, capsys):
    code, text = _run(capsys, "params", "lhb_coach_lateral")
    assert code == 0
    f = tmp_path / "f.toml"
    f.write_text(text)
    code, text = _run(capsys, "run", str(f), "--quick", "--out", str(tmp_path / "o"))
    assert code == EXIT_BAD_INPUT
    assert "key 'case'" in text and "'lhb-coach'" in text and "schema 'bogie_vehicle_lateral'" in text
    assert 'case = "dumitriu2015"' in text  # what to do


def test_unwritable_out_is_refused_before_computing(tmp_path, capsys, monkeypatch):
    from raildyn import cases

    calls = []
    monkeypatch.setattr(cases.Case, "run", lambda *a, **k: calls.append(a))
    code, text = _run(capsys, "run", "plate004", "--out", "/proc/raildyn/x")
    assert code == EXIT_BAD_INPUT and "--out /proc/raildyn/x: cannot write in /proc" in text
    assert not calls


def test_contact_table_out_a_directory_and_step_zero(tmp_path, capsys):
    code, text = _run(capsys, "contact", "table", "S1002", "UIC60", "--out", str(tmp_path))
    assert code == EXIT_BAD_INPUT and f"--out {tmp_path}: is a folder" in text
    code, text = _run(capsys, "contact", "table", "S1002", "UIC60", "--out", str(tmp_path / "t.nc"), "--step", "0")
    assert code == EXIT_BAD_INPUT and "--step '0': allowed 0.001 to 50 mm" in text
    code, text = _run(capsys, "contact", "table", "S1002", "UIC60", "--out", str(tmp_path / "t.nc"), "--step",
                      "3 kg")
    assert code == EXIT_BAD_INPUT and "--step '3 kg'" in text and "[mass]" in text


def test_contact_table_takes_units_and_keeps_bare_millimetres(tmp_path, capsys):
    import xarray as xr

    a, b = tmp_path / "a.nc", tmp_path / "b.nc"
    assert _run(capsys, "-q", "contact", "table", "S1002", "UIC60", "--out", str(a), "--y-max", "4 mm", "--step",
                "0.5 mm", "--gauge", "1.435 m", "--yaw", "1 mrad")[0] == 0
    assert _run(capsys, "-q", "contact", "table", "S1002", "UIC60", "--out", str(b), "--y-max", "4", "--step",
                "0.5", "--gauge", "1435", "--yaw", "1")[0] == 0
    with xr.open_dataset(a) as da, xr.open_dataset(b) as db:
        assert da.sizes["y"] == db.sizes["y"] == 17
        xr.testing.assert_allclose(da["delta_r"], db["delta_r"])
        assert float(da.attrs["gauge"]) == pytest.approx(1.435) and float(da.attrs["yaw"]) == pytest.approx(1e-3)
    # a table raildyn wrote may be replaced; a foreign file of that name is not
    assert _run(capsys, "-q", "contact", "table", "S1002", "UIC60", "--out", str(a), "--y-max", "1 mm")[0] == 0
    foreign = tmp_path / "mine.nc"
    foreign.write_bytes(b"not netCDF")
    code, text = _run(capsys, "contact", "table", "S1002", "UIC60", "--out", str(foreign))
    assert code == EXIT_BAD_INPUT and "never overwrites" in text and foreign.read_bytes() == b"not netCDF"


def test_an_internal_error_is_one_line_with_exit_3(capsys, monkeypatch):
    from raildyn import cases

    def boom():
        raise ZeroDivisionError("deliberate")

    monkeypatch.setattr(cases, "available", boom)
    monkeypatch.setattr(cases, "listing", boom)  # what `raildyn cases` reads (from the sources, no imports)
    code, text = _run(capsys, "cases")
    assert code == 3 and "internal error, a bug in raildyn (ZeroDivisionError: deliberate)" in text
