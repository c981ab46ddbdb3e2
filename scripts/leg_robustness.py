"""Random-torque robustness runs of Leg.fmu (fmu-leg/README.md, "Solvers").

Each run: earth gravity, 1 ms communication steps, human torques drawn uniformly from
[-AMPLITUDE, AMPLITUDE] N.m on every joint and held for 0.2 s, for SECONDS. Prints per solver
how many runs broke a joint and how many ended in an fmi2DoStep error.

usage: .venv/bin/python scripts/leg_robustness.py [RUNS] [AMPLITUDE] [SECONDS]
       (defaults 20, 60, 5; run `cargo xtask dist` first)
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

if __name__ == "__main__":  # under the project's Python, whichever python3 started this file
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts" / "lib"))
    import use_venv

    use_venv.reexec(__file__)

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FMU = Path(__file__).resolve().parents[1] / "dist" / "Leg.fmu"


def run(unzipped: str, md, solver: int, seed: int, amplitude: float, seconds: float) -> tuple[bool, bool]:
    """(failed, broke) of one run."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="Leg", instanceName="robustness")
    s.instantiate(loggingOn=False)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["gravity[2]"]], [-9.81])
    s.setInteger([vr["solver"]], [solver])
    s.exitInitializationMode()
    rng = np.random.default_rng(seed)
    taus = [vr[f"tau_human[{i + 1}]"] for i in range(8)]
    failed = False
    steps = int(round(seconds / 1e-3))
    for k in range(steps):
        if k % 200 == 0:
            s.setReal(taus, list(rng.uniform(-amplitude, amplitude, 8)))
        try:
            s.doStep(k * 1e-3, 1e-3)
        except Exception:  # fmpy raises on fmi2Error
            failed = True
            break
    broke = any(s.getBoolean([vr[f"broken[{i + 1}]"] for i in range(8)]))
    if not failed:
        s.terminate()
    s.freeInstance()
    return failed, broke


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    amplitude = float(sys.argv[2]) if len(sys.argv) > 2 else 60.0
    seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 5.0
    md = read_model_description(str(FMU))
    unzipped = extract(str(FMU))
    try:
        for solver in (1, 2):
            results = [run(unzipped, md, solver, seed, amplitude, seconds) for seed in range(runs)]
            failed = sum(f for f, _ in results)
            broke = sum(b for _, b in results)
            print(f"solver {solver}: {runs} runs of {seconds:g} s, torques up to {amplitude:g} N.m: "
                  f"{broke} broke a joint, {failed} failed")
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)


if __name__ == "__main__":
    main()
