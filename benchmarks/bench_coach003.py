"""The seed 003 coach in full (vehicle file ``coach003``: carbody, two bogies, four wheelsets, 71 states) with
Polach's creep law on one core (issue 13; target >= 10x real time).

Runs (``_vehicle_runs``): R = 1000 m curve entry at 40 m/s (10 s) and tangent track with ORE B176 alignment at
160 km/h (10 s). Real-time factor = simulated time / elapsed time, as wall clock and as this process's CPU time
(the CPU figure is what one core gives when the machine is shared). Baseline in the same run: the two-axle
Hbbills 311 preset (``FreightWagon``) on its R = 300 m curve entry at 15 m/s, 10 s; the ratio coach / baseline
carries over to other machines. The load average is recorded. Compilation is excluded by a warm-up run of each.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _vehicle_runs as vr  # noqa: E402


def main() -> dict:
    load0 = vr.load_average()
    c = vr.realtime_factor(*vr.coach003_curve(), 10.0)
    r = vr.realtime_factor(*vr.coach003_ride(), 10.0)
    b = vr.realtime_factor(*vr.baseline_two_axle(), 10.0)
    return {"coach003_curve_realtime_factor_wall": c["wall"], "coach003_curve_realtime_factor_cpu": c["cpu"],
            "coach003_ride_realtime_factor_wall": r["wall"], "coach003_ride_realtime_factor_cpu": r["cpu"],
            "baseline_two_axle_realtime_factor_wall": b["wall"], "baseline_two_axle_realtime_factor_cpu": b["cpu"],
            "ratio_coach_curve_over_baseline_cpu": c["cpu"] / b["cpu"],
            "ratio_coach_ride_over_baseline_cpu": r["cpu"] / b["cpu"],
            "coach003_curve_steps_per_simulated_s": c["stats"]["steps"] / 10.0,
            "coach003_ride_steps_per_simulated_s": r["stats"]["steps"] / 10.0,
            "load_average_1_5_15_before": load0, "load_average_1_5_15_after": vr.load_average(),
            "status": [c["status"], r["status"], b["status"]],
            "targets": {"coach >= 10x real time on one core (CPU)": min(c["cpu"], r["cpu"]) >= 10}}


if __name__ == "__main__":
    print(json.dumps(main(), indent=2))
