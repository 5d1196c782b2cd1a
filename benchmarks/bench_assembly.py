"""Assembled vehicles (issue 12): real-time factors in one run.

1. Two-axle Hbbills 311 wagon, R = 300 m curve entry at 15 m/s, 20 s (the run of bench_freight_wagon), with
   the assembly (``FreightWagon``, a preset of it) and with the hand-coded model it replaced, loaded at
   benchmark time from git history (``git show 035b197:src/raildyn/models/freight_wagon.py`` and its
   ``simulate.py``, into a temporary directory, never committed): ratio new / old. Target >= 0.8.
2. A four-wheelset vehicle (the bundled ``coach003``, the seed 003 coach: carbody, two bogies, four wheelsets)
   with Polach creep, R = 600 m curve entry at 30 m/s, 20 s, on one core. Target >= 10x real time.

Compilation is excluded by a warm-up run of each; the two two-axle models are timed in turn (best of three each).
Each factor is given twice: simulated time over wall-clock time
(``*_realtime_factor``, what a user waits on this machine, at its load) and over the process's CPU time
(``*_cpu_realtime_factor``: the cost on one core, which a loaded machine inflates much less: the runs are
single-threaded, so CPU time is the one core's work). The load average is recorded with them.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BASE = "035b197"
ROOT = Path(__file__).resolve().parent.parent


def _old_modules(tmp: Path):
    def show(path):
        return subprocess.run(["git", "show", f"{BASE}:{path}"], capture_output=True, text=True, cwd=ROOT,
                              check=True).stdout

    (tmp / "fw_old.py").write_text(show("src/raildyn/models/freight_wagon.py"))
    (tmp / "sim_old.py").write_text(show("src/raildyn/simulate.py").replace(
        "from raildyn.models import freight_wagon as fw", "import fw_old as fw"))
    sys.path.insert(0, str(tmp))
    import fw_old
    import sim_old

    return fw_old, sim_old


def _rtf(sim, model, lay, v, dur, repeats=2):
    """(best wall-clock real-time factor, best CPU-time real-time factor, status)."""
    return _interleaved([(sim, model, lay, v, dur)], repeats)[0]


def _interleaved(runs, repeats):
    """Best-of-``repeats`` real-time factors of several runs timed in turn (A B A B ...), so that a change of
    the machine's load during the benchmark affects each alike: [(wall, cpu, status), ...]."""
    for sim, model, lay, v, _ in runs:
        sim(model, lay, v, 0.5)
    best = [[0.0, 0.0, ""] for _ in runs]
    for _ in range(repeats):
        for k, (sim, model, lay, v, dur) in enumerate(runs):
            t0, c0 = time.perf_counter(), time.process_time()
            r = sim(model, lay, v, dur, dt_out=0.01)
            best[k][0] = max(best[k][0], dur / (time.perf_counter() - t0))
            best[k][1] = max(best[k][1], dur / (time.process_time() - c0))
            best[k][2] = r.status
    return [tuple(b) for b in best]


def main() -> dict:
    import os

    from raildyn import simulate
    from raildyn.assembly import assemble
    from raildyn.models import FreightWagon
    from raildyn.track.layout import TrackLayout

    load = os.getloadavg()
    lay = TrackLayout.curve_entry(300.0, 0.15, tangent=50.0, transition=60.0, curve=500.0)
    with tempfile.TemporaryDirectory() as d:
        fw_old, sim_old = _old_modules(Path(d))
        (new, new_cpu, st_new), (old, old_cpu, st_old) = _interleaved(
            [(simulate, FreightWagon("hbbills311"), lay, 15.0, 20.0),
             (sim_old.simulate, fw_old.FreightWagon("hbbills311"), lay, 15.0, 20.0)], repeats=3)
    coach = assemble("coach003")
    lay4 = TrackLayout.curve_entry(600.0, 0.10, tangent=50.0, transition=60.0, curve=800.0)
    four, four_cpu, st4 = _rtf(simulate, coach, lay4, 30.0, 20.0)
    return {"two_axle_assembled_realtime_factor": new, "two_axle_hand_coded_realtime_factor": old,
            "two_axle_ratio_new_over_old": new / old, "four_wheelset_polach_realtime_factor": four,
            "two_axle_assembled_cpu_realtime_factor": new_cpu, "two_axle_hand_coded_cpu_realtime_factor": old_cpu,
            "two_axle_cpu_ratio_new_over_old": new_cpu / old_cpu, "four_wheelset_polach_cpu_realtime_factor": four_cpu,
            "four_wheelset_over_two_axle_assembled_cpu": four_cpu / new_cpu,
            "load_average_1_5_15_min": [load, os.getloadavg()],
            "status": [st_new, st_old, st4],
            "targets": {"ratio >= 0.8": new / old >= 0.8, "four-wheelset >= 10 (CPU time, one core)": four_cpu >= 10}}


if __name__ == "__main__":
    print(json.dumps(main(), indent=2))
