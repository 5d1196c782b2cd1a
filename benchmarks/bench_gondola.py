"""The seed 000 gondola on friction-wedge bogies (issue 13): simulated seconds per second, one core.

The bundled vehicle ``gondola000_wagon`` (carbody with freight, two bolsters, four side frames, four wheelsets,
eight friction wedges with stick stiffness, Polach creep, 119 states) runs 10 s over ORE B176 low-level
irregularities (vertical, cross level, alignment) on tangent track at 60 km/h (``_vehicle_runs``). Target >= 10x
real time.

Baseline in the same run: the two-axle Hbbills 311 wagon (``FreightWagon("hbbills311")``, the run of
bench_freight_wagon: R = 300 m curve entry at 15 m/s); the ratio gondola / wagon is what a loaded machine does
not change much. The load average is recorded beside. Compilation is excluded by a warm-up run of each.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _vehicle_runs as vr  # noqa: E402


def main() -> dict:
    load0 = vr.load_average()
    model, track, speed = vr.gondola000_ride()
    g = vr.realtime_factor(model, track, speed, 10.0)
    w = vr.realtime_factor(*vr.baseline_two_axle(), 10.0)
    return {"gondola_realtime_factor (wall)": g["wall"], "gondola_realtime_factor (cpu)": g["cpu"],
            "hbbills311_wagon_realtime_factor (wall, baseline)": w["wall"],
            "hbbills311_wagon_realtime_factor (cpu, baseline)": w["cpu"],
            "ratio_gondola_over_wagon (cpu)": g["cpu"] / w["cpu"],
            "gondola_steps_per_simulated_s": g["stats"]["steps"] / 10.0,
            "gondola_rhs_evaluations": g["stats"]["rhs_evaluations"], "n_states": model.n_states,
            "status": [g["status"], w["status"]], "load_average_1_5_15_before": load0,
            "load_average_1_5_15_after": vr.load_average(),
            "targets": {"gondola >= 10x real time (cpu)": g["cpu"] >= 10}}


if __name__ == "__main__":
    print(json.dumps(main(), indent=2))
