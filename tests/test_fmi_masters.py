"""Two FMUs coupled output -> input, run by two different masters: a plain fmpy Jacobi loop
and libcosim (libcosimpy). Both delay the connection by one communication step (B reads
A's output of the previous communication point), so the same coupling gives the same
numbers, bit for bit."""

from __future__ import annotations

import math

import fmi2c
from fmi2c import run_in_child

STEPS = 500
H = 0.01


def test_oscillators_coupled_fmpy_equals_libcosim(fmu_path):
    fmu = str(fmu_path("Oscillator"))
    # A's position drives B's force (N per m: a unit gain, inside force's range).
    args = (fmu, "x", "force", "x", STEPS, H)
    ref = run_in_child(fmi2c.sc_couple_fmpy, *args)
    cos = run_in_child(fmi2c.sc_couple_libcosim, *args)
    assert cos["connect_rc"] == 0 and cos["ok"]
    assert len(ref["a"]) == len(ref["b"]) == STEPS + 1
    assert len(cos["a"]) == len(cos["b"]) == STEPS + 1, (len(cos["a"]), cos["a_steps"][:3])
    # Time points of libcosim's observer are k * H in nanoseconds.
    assert cos["a_t"][:3] == [0, int(H * 1e9), int(2 * H * 1e9)]
    fa = [float.fromhex(x) for x in ref["a"]]
    fb = [float.fromhex(x) for x in ref["b"]]
    # The coupling is live: B, at rest alone, is driven by A.
    assert max(abs(x) for x in fb) > 0.05
    assert all(math.isfinite(x) for x in fa + fb)
    assert cos["a"] == ref["a"], "A (uncoupled) differs between the masters"
    first = next((k for k, (p, q) in enumerate(zip(cos["b"], ref["b"], strict=True)) if p != q), None)
    assert first is None, (
        f"B differs from step {first}: libcosim {float.fromhex(cos['b'][first])} "
        f"vs fmpy {float.fromhex(ref['b'][first])}"
    )
