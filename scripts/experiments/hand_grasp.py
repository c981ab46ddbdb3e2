"""Hand experiment 3: a whole-hand grasp, the five fingers closing together (for the viewer).

The astronaut holds small flexion torques on every finger (the closing experiment's
[0, 1.5, 1.0, 0.8] N.m on MCP.1, MCP.2, PIP, DIP, and 1.5, 1.0, 0.8 N.m on CMC1.2, MCP1.2, IP1
for the thumb); the glove (Table V, suit pressure 29.6 kPa) is active. After 1 s at rest every
finger's tendon force command (HEMS, one SMA actuator per finger) ramps at 40 N/s to the
actuator's largest force (tendon.max_force, 300 N) and is held to the end.

Records every Real and Boolean output of Hand.fmu after each 10 ms step (origins, link
orientations, fingertips, tendon attack points and forces, angles, torques by source, limit
flags), so the viewer page poses the whole hand with its 19 tendon arrows.

Writes out/hand_grasp/: grasp.csv (the run), grasp.viewer.json (the viewer's plot strip opens
on PIP3, the middle finger's PIP) and summary.md (each finger's closure at the end). Runs from
any folder once dist/ is built (``scripts/demo`` does both; its last step writes
out/hand_grasp/viewer.html).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path


from stamas.experiments.hand_closing import FLEX, REPO
from stamas.masters.fmpy_driver import Slave

FMU = REPO / "dist" / "Hand.fmu"
OUT = REPO / "out" / "hand_grasp"
# What this experiment writes, relative to out/ (a folder: many files; tests/test_readme_outputs.py
# checks it against this source, docs/setup.md and, for those the tests run, the files written).
WRITES = (
    "hand_grasp/grasp.csv",
    "hand_grasp/grasp.viewer.json",
    "hand_grasp/summary.md",
)
H = 0.01  # communication step (s); the FMU integrates at its own 1 ms inside
START = 1.0  # s at rest before the ramp
RATE = 40.0  # N/s
STOP = 10.0
MAIN_JOINT = "PIP3"
#: Astronaut torques (N.m) per finger on its joints in chain order (thumb: CMC1.1 .. IP1).
HUMAN = {
    "thumb": {1: 0.0, 2: 1.5, 4: 1.0, 5: 0.8},
    "index": {6: 0.0, 7: 1.5, 8: 1.0, 9: 0.8},
    "middle": {10: 0.0, 11: 1.5, 12: 1.0, 13: 0.8},
    "ring": {14: 0.0, 15: 1.5, 16: 1.0, 17: 0.8},
    "little": {19: 0.0, 20: 1.5, 21: 1.0, 22: 0.8},
}


def command(t: float, top: float) -> float:
    """Tendon force command of every finger (N): 0 until START, then RATE per second up to top."""
    return float(min(top, max(0.0, RATE * (t - START))))


def run(fmu: Path = FMU, stop: float = STOP, h: float = H) -> tuple[list[str], list[list[float]], dict[str, float]]:
    """The grasp: (column names, rows, parameter starts q_relaxed/q_upper/tendon.max_force)."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    starts = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith(("q_relaxed[", "q_upper[", "tendon.max_force"))}
    outs = [v for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Boolean")]
    reals = [v.name for v in outs if v.type == "Real"]
    bools = [v.name for v in outs if v.type == "Boolean"]
    human = {f"tau_human[{j}]": tau for f in HUMAN.values() for j, tau in f.items()}
    hand = Slave(fmu, "grasp").start(human)
    top = starts["tendon.max_force"]
    cmds = [f"tendon_force_command[{f}]" for f in range(1, 6)]
    names = ["time", *cmds, *reals, *bools]
    rows = []
    n = int(round(stop / h))
    try:
        for i in range(n + 1):
            t = i * h
            u = command(t, top)
            for c in cmds:
                hand.set(c, u)
            rows.append([t, *([u] * 5), *hand.get_real(reals), *(int(b) for b in hand.get_boolean(bools))])
            if i < n:
                hand.step(t, h)
    finally:
        hand.close()
    return names, rows, starts


def closures(names: list[str], row: list[float], starts: dict[str, float]) -> dict[str, float]:
    """Closure of each finger in a row: sum_j (q_j - q_relaxed_j) / sum_j (q_upper_j - q_relaxed_j)
    over the finger's flexion joints (hand_closing.FLEX, as in the hand sizing study)."""
    k = {n: i for i, n in enumerate(names)}
    out = {}
    for finger, joints in FLEX.items():
        num = sum(row[k[f"q[{j}]"]] - starts[f"q_relaxed[{j}]"] for j in joints)
        den = sum(starts[f"q_upper[{j}]"] - starts[f"q_relaxed[{j}]"] for j in joints)
        out[finger] = num / den
    return out


def write(out: Path, names: list[str], rows: list[list[float]], starts: dict[str, float]) -> dict[str, float]:
    out.mkdir(parents=True, exist_ok=True)
    with (out / "grasp.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        w.writerows(rows)
    (out / "grasp.viewer.json").write_text(json.dumps({"main_joint": MAIN_JOINT}) + "\n")
    first = closures(names, rows[0], starts)
    last = closures(names, rows[-1], starts)
    lines = [
        "# Hand grasp: the five fingers closing together",
        "",
        f"Hand.fmu, every tendon command ramped at {RATE:g} N/s from t = {START:g} s to {starts['tendon.max_force']:g} N "
        f"(tendon.max_force), held to t = {rows[-1][0]:g} s; astronaut torques {HUMAN['middle'][11]:g} / "
        f"{HUMAN['middle'][12]:g} / {HUMAN['middle'][13]:g} N.m on each finger's MCP.2 / PIP / DIP (thumb: CMC1.2 / "
        "MCP1.2 / IP1); glove on. Closure = sum over the finger's flexion joints of (q - q_relaxed) / (q_upper - q_relaxed).",
        "",
        "| finger | closure at t = 0 | closure at the end |",
        "| --- | --- | --- |",
        *[f"| {f} | {first[f]:.2f} | {last[f]:.2f} |" for f in FLEX],
        "",
        f"{len(rows)} rows x {len(names)} columns in grasp.csv; the viewer page (viewer.html, written by "
        f"zz_viewer_pages) opens its plot strip on {MAIN_JOINT}.",
        "",
    ]
    (out / "summary.md").write_text("\n".join(lines))
    return last


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=FMU)
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--stop", type=float, default=STOP, help="stop time, s (> 0)")
    a = ap.parse_args(argv)
    if not a.stop > 0:
        ap.error(f"--stop is {a.stop}; allowed: > 0 s")
    if not a.fmu.is_file():
        print(f"{a.fmu}: missing; run `cargo xtask dist` first (scripts/demo does)", file=sys.stderr)
        return 2
    names, rows, starts = run(a.fmu, a.stop)
    last = write(a.out, names, rows, starts)
    print("closure at the end: " + ", ".join(f"{f} {c:.2f}" for f, c in last.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
