"""``raildyn sweep FILE --out DIR``: run a parameter study (a thin layer over :func:`raildyn.sweep.run_sweep`)."""

from __future__ import annotations

import warnings
from pathlib import Path

import typer


def sweep_cmd(
    file: Path = typer.Argument(..., help="Sweep file (TOML; see docs/sweeps.md)."),
    out: Path = typer.Option(..., "--out", "-o", help="Sweep folder: created, or resumed if an earlier sweep wrote "
                             "it; a folder holding other files is refused."),
    workers: int = typer.Option(None, "--workers", "-w", help="Local worker processes [default: number of cores]."),
    scheduler: str = typer.Option(None, "--scheduler", help="Dask scheduler address (tcp://HOST:8786, tls://...) "
                                  "or scheduler file; the cluster runs the cases."),
    tls_ca_file: Path = typer.Option(None, "--tls-ca-file", help="CA certificate (PEM) of the Dask cluster."),
    tls_cert: Path = typer.Option(None, "--tls-cert", help="Client certificate (PEM) for the Dask cluster."),
    tls_key: Path = typer.Option(None, "--tls-key", help="Client private key (PEM) for the Dask cluster."),
    quick: bool = typer.Option(None, "--quick/--full", help="Override the file's 'quick' setting."),
    retry_failed: bool = typer.Option(False, "--retry-failed", help="Run again the cases that failed before."),
    set_: list[str] = typer.Option(None, "--set", help="Override a parameter of the base set: KEY=VALUE, as for "
                                   "'raildyn run' (a value with a dimension states its unit)."),
    max_output: str = typer.Option(None, "--max-output", help="Largest memory one simulation's samples may take in a "
                                   "local worker, e.g. '4 GB' (default 1 GB, or the environment variable "
                                   "RAILDYN_MAX_OUTPUT_BYTES); a longer case fails before it runs. A Dask cluster's "
                                   "workers read their own environment."),
):
    """Run every case of a sweep not already finished in DIR; collect DIR/results.nc.

    Warning: a sweep file with case = "package.module:ATTR" is code, not data: checking it imports that module,
    which runs whatever the module runs at import. Use such files only from sources you trust.

    DIR must be new, empty or an earlier sweep's folder (marked by .raildyn-output.json): raildyn never deletes
    or overwrites files it did not write.

    A case whose simulation would hold more samples than the output limit (--max-output) fails before it runs,
    with what to change, in DIR/failures.log.

    Exit status: 0 all cases ok, 1 some cases failed or were lost (see DIR/failures.log), 2 bad input.
    """
    from raildyn import progress
    from raildyn.sweep import InsecureSchedulerWarning, StoreLocked, SweepError, SweepReport, run_sweep

    if (tls_ca_file or tls_cert or tls_key) and not scheduler:
        typer.echo("error: --tls-ca-file, --tls-cert and --tls-key apply to a Dask cluster: give --scheduler too "
                   "(local workers need no TLS)", err=True)
        raise typer.Exit(2)
    overrides = {}
    for s in set_ or []:
        k, eq, v = s.partition("=")
        if not eq or not k.strip():
            typer.echo(f"error: --set {s!r}: expected KEY=VALUE, e.g. --set suspension.damping='2 t*s/m'", err=True)
            raise typer.Exit(2)
        overrides[k.strip()] = v.strip()
    if max_output is not None:
        if scheduler:
            typer.echo("error: --max-output sets the limit of local workers; a Dask cluster's workers read their own "
                       "environment: start them with RAILDYN_MAX_OUTPUT_BYTES set (e.g. '4 GB')", err=True)
            raise typer.Exit(2)
        import os

        from raildyn.simulate import _max_output_bytes

        try:
            # spawned local workers inherit the environment, so every case of the sweep sees the limit
            os.environ["RAILDYN_MAX_OUTPUT_BYTES"] = repr(_max_output_bytes(max_output))
        except ValueError as exc:  # UnitError included
            typer.echo(f"error: --max-output {max_output!r}: {exc}", err=True)
            raise typer.Exit(2) from None
    report = SweepReport(0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", InsecureSchedulerWarning)
        try:
            ds = run_sweep(file, out, workers=workers, scheduler=scheduler, tls_ca_file=tls_ca_file,
                           tls_cert=tls_cert, tls_key=tls_key, quick=quick, retry_failed=retry_failed,
                           report=report, overrides=overrides)
        except (SweepError, StoreLocked) as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(2) from None
        except OSError as exc:  # scheduler unreachable and the like
            typer.echo(f"error: {type(exc).__name__}: {exc}", err=True)
            raise typer.Exit(2) from None
        finally:
            for msg in dict.fromkeys(str(w.message) for w in caught):
                typer.echo(f"warning: {msg}", err=True)
    progress.echo(f"[green]{file}[/green]: {report.ran} run, {report.reused} reused, {report.failed} failed, "
                  f"{ds.attrs['n_missing']} missing -> {out / 'results.nc'}")
    if report.failed or ds.attrs["n_failed"] or ds.attrs["n_missing"]:
        raise typer.Exit(1)


def register(app: typer.Typer) -> None:
    app.command("sweep")(sweep_cmd)
