"""A test-only case for the sweep and report tests: a 1-DOF mass-spring-damper under a harmonic force.

Imported by reference (``case = "sweep_toycase:CASE"`` in a sweep file), so worker processes and Dask workers need
this directory on their ``sys.path`` (local workers inherit it; the tests set PYTHONPATH for Dask's commands).

Closed form (any vibration textbook, e.g. Thomson & Dahlgren, Theory of Vibration, sec. 3.1)::

    f_n = sqrt(k / m) / (2 pi)                    natural frequency [Hz]
    zeta = c / (2 sqrt(k m))                      damping ratio [-]
    max_f k |H(f)| = 1 / (2 zeta sqrt(1 - zeta^2))  peak dynamic amplification, zeta < 1/sqrt(2)

The case computes the peak *numerically* (frequency scan of ``H = 1 / (k - m w^2 + i c w)`` refined by a
parabola through the three best points) so that the tests can compare it with the closed form.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
import xarray as xr

from raildyn.cases import Case
from raildyn.params import Quantity, Schema, register_schema
from raildyn.params.schema import REGISTRY
from raildyn.results import CaseResult

SCHEMA = "sweep_toy_oscillator"

if SCHEMA in REGISTRY:  # imported twice under different names (should not happen, but keep it harmless)
    ToyOscillator = REGISTRY[SCHEMA]
else:

    @register_schema(SCHEMA)
    class ToyOscillator(Schema):
        """1-DOF oscillator of the sweep tests."""

        mass: Quantity("kg", gt=0, doc="oscillating mass")
        stiffness: Quantity("N/m", gt=0, doc="spring stiffness")
        damping: Quantity("N*s/m", ge=0, doc="viscous damping coefficient")
        fail_stiffness: Quantity("N/m", ge=0, doc="the case raises at exactly this stiffness (0: never)") = 0.0
        sleep: Quantity("s", ge=0, doc="wall time the case waits (to test killing a sweep)") = 0.0


PARAMS = __file__.removesuffix(".py") + ".toml"  # the base parameter set of the tests


def run(p, options) -> CaseResult:
    v = p.values
    log = os.environ.get("RAILDYN_TOY_CALL_LOG")
    if log:  # one line per execution, so tests can see which cases were (re)computed
        with open(log, "a") as fh:
            fh.write(f"{v.stiffness!r} {v.damping!r}\n")
    env_log = os.environ.get("RAILDYN_TOY_ENV_LOG")
    if env_log:  # the output limit this worker's simulations would have (raildyn sweep --max-output)
        from raildyn.simulate import _max_output_bytes

        with open(env_log, "a") as fh:
            fh.write(f"{_max_output_bytes(None)!r}\n")
    if v.sleep:
        time.sleep(v.sleep)
    if v.fail_stiffness and math.isclose(v.stiffness, v.fail_stiffness, rel_tol=1e-12):
        raise RuntimeError(f"deliberate failure at stiffness {v.stiffness:g} N/m")
    fn = math.sqrt(v.stiffness / v.mass) / (2 * math.pi)
    f = np.linspace(0.01 * fn, 3 * fn, 300 if options.quick else 3000)
    w = 2 * math.pi * f
    amp = np.abs(v.stiffness / (v.stiffness - v.mass * w**2 + 1j * v.damping * w))
    i = int(np.clip(np.argmax(amp), 1, len(f) - 2))
    y0, y1, y2 = amp[i - 1 : i + 2]
    shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    peak = y1 - 0.25 * (y0 - y2) * shift
    ds = xr.Dataset({"amplification": ("frequency", amp, {"units": "1", "long_name": "k |H(f)|"})},
                    coords={"frequency": ("frequency", f, {"units": "Hz"})})
    figures = {}
    if options.figures:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots()
        ax.plot(f, amp, label="k |H(f)|")
        ax.set(xlabel="frequency [Hz]", ylabel="dynamic amplification [-]", title="Toy oscillator response")
        ax.grid(True)
        ax.legend()
        figures["amplification"] = fig
    summary = {
        "natural_frequency [Hz]": fn,
        "damping_ratio [1]": v.damping / (2 * math.sqrt(v.stiffness * v.mass)),
        "peak_amplification [m/m]": float(peak),
        "peak_frequency [Hz]": float(f[i] + shift * (f[1] - f[0])),
        "label": "not a number, not collected",
    }
    return CaseResult(name="toy", summary=summary, datasets={"response": ds}, figures=figures)


CASE = Case(name="sweep-toy", description="1-DOF oscillator (tests only)", params=None, seed="none", runner=run,
            in_demo=False)
