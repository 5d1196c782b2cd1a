"""Set-up shared by the vehicle benchmarks (``bench_coach003``, ``bench_gondola``): the runs they time, the
same-run baseline, and the timing itself.

Every run is timed as a real-time factor, simulated seconds per second, twice: over wall-clock time (what a user
waits for on this machine at its load) and over the CPU time of this process (``time.process_time``; the runs are
single-threaded with BLAS pinned by ``run.py``, so this is the work of one core, which a loaded machine inflates
much less than the wall clock, though not at all: a busy neighbour on the other hyperthread or a shared cache
still slows it). Compilation is excluded by a short warm-up run; the best of ``repeats`` runs is kept. The load
average before and after is recorded by the benchmarks beside the figures.

The baseline of every vehicle benchmark is the two-axle Hbbills 311 preset (``FreightWagon("hbbills311")``) on
its R = 300 m curve entry at 15 m/s (the run of ``bench_freight_wagon`` and ``bench_assembly``), timed in the
same process: the ratio vehicle / baseline is what carries over to another machine or another load.
"""

from __future__ import annotations

import os
import time

__all__ = ["realtime_factor", "coach003_curve", "coach003_ride", "gondola000_ride", "baseline_two_axle",
           "load_average"]


def load_average() -> list:
    """The 1, 5 and 15 min load averages of the machine, rounded to 0.01."""
    return [round(v, 2) for v in os.getloadavg()]


def realtime_factor(model, track, speed, duration, repeats=2, **kwargs) -> dict:
    """Best real-time factors of ``raildyn.simulate(model, track, speed, duration, dt_out=0.01, **kwargs)`` over
    ``repeats`` runs after a 0.3 s warm-up (compilation): ``{"wall", "cpu", "status", "stats", "cpu_s"}``
    (``stats``: steps, rejected steps and right-hand-side evaluations of the last run; ``cpu_s``: CPU seconds
    of the best run)."""
    from raildyn import simulate

    simulate(model, track, speed, 0.3, **kwargs)
    best_wall, best_cpu, status, stats = 0.0, 0.0, "", {}
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        r = simulate(model, track, speed, duration, dt_out=0.01, **kwargs)
        best_wall = max(best_wall, duration / (time.perf_counter() - t0))
        best_cpu = max(best_cpu, duration / (time.process_time() - c0))
        status, stats = r.status, r.stats
    return {"wall": best_wall, "cpu": best_cpu, "status": status, "stats": stats, "cpu_s": duration / best_cpu}


def coach003_curve():
    """The seed 003 coach in full (vehicle file ``coach003``, Polach creep) and its curve run: R = 1000 m curve
    entry (50 mm cant, 50 m tangent, 60 m transition, 800 m curve) at 40 m/s. Returns (model, track, speed)."""
    from raildyn.assembly import assemble
    from raildyn.track.layout import TrackLayout

    coach = assemble("coach003")
    if coach.creep_law != "polach":
        raise RuntimeError(f"bench: coach003 is expected with Polach creep, has {coach.creep_law!r}")
    return coach, TrackLayout.curve_entry(1000.0, 0.05, tangent=50.0, transition=60.0, curve=800.0), 40.0


def coach003_ride():
    """The coach on tangent track with ORE B176 low-level alignment at 160 km/h. Returns (model, track, speed)."""
    from raildyn.track.irregularity import OREB176
    from raildyn.track.layout import TrackLayout

    coach, _, _ = coach003_curve()
    ride = TrackLayout().tangent(1000.0)
    ride.irregularities = {"alignment": OREB176("alignment", "low")}
    return coach, ride, 160 / 3.6


def gondola000_ride():
    """The seed 000 gondola on friction-wedge bogies (``gondola000_wagon``) on tangent track with ORE B176 low-level
    vertical, cross-level and alignment irregularities (seed 1) at 60 km/h. Returns (model, track, speed)."""
    from raildyn.assembly import assemble
    from raildyn.track.irregularity import OREB176
    from raildyn.track.layout import TrackLayout

    gond = assemble("gondola000_wagon")
    lay = TrackLayout().tangent(600.0)
    lay.irregularities = {k: OREB176(k, "low") for k in ("vertical", "crosslevel", "alignment")}
    lay.seed = 1
    return gond, lay, 60 / 3.6


def baseline_two_axle():
    """The same-run baseline: ``FreightWagon("hbbills311")`` on the R = 300 m curve entry (150 mm cant) at
    15 m/s. Returns (model, track, speed)."""
    from raildyn.models import FreightWagon
    from raildyn.track.layout import TrackLayout

    lay = TrackLayout.curve_entry(300.0, 0.15, tangent=50.0, transition=60.0, curve=500.0)
    return FreightWagon("hbbills311"), lay, 15.0
