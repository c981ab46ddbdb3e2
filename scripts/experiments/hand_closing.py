"""Hand experiment 1 (paper Fig. 11-12): closing the middle finger with the tendon.

The astronaut holds small torques [0, 1.5, 1.0, 0.8] N.m on MCP3.1, MCP3.2, PIP3, DIP3; the
glove (Table V, suit pressure 29.6 kPa) is active and the hand starts relaxed at
[0, 14, 20, 20] deg. After 2 s of settling (the paper's steady-state start), the middle
tendon's force command ramps at 20 N/s up to 300 N and is held.

Run twice, with the same result expected:

- a plain fmpy master loop (``fmpy.fmi2.FMU2Slave``), the command set before every step;
- libcosimpy from the SSP ``scripts/ssp/hand_closing/SystemStructure.ssd`` (Hand.fmu with the
  experiment's start values), the command applied through a libcosim override manipulator.

Writes out/hand_closing/: closing.png (Fig. 12: angles against tendon force, torques by
source), poses.png (Fig. 11: the finger at three instants), closing.csv, masters.csv and
summary.md. Run from the repo root with dist/ built (``scripts/demo`` does both).
"""

from __future__ import annotations

import csv
import shutil
import sys
from pathlib import Path

import numpy as np

FMU = Path("dist/Hand.fmu")
CCU = Path("dist/HandCCU.fmu")
SSP_DIR = Path("scripts/ssp")
OUT = Path("out/hand_closing")

MIDDLE = [10, 11, 12, 13]  # MCP3.1, MCP3.2, PIP3, DIP3 (1-based FMI indices)
NAMES = ["MCP3.1", "MCP3.2", "PIP3", "DIP3"]
HUMAN = [0.0, 1.5, 1.0, 0.8]
H = 0.01  # communication step (s); the FMU integrates at its own 1 ms inside
SETTLE = 2.0
RATE = 20.0  # N/s
F_TOP = 300.0
STOP = SETTLE + F_TOP / RATE + 2.0
SOURCES = ["tau_human_total", "tau_device", "tau_glove", "tau_pressure", "tau_wall"]

RECORD = (
    ["tendon_force_command[3]", "tendon_force[3]", "tendon_length[3]", "torque_residual"]
    + [f"q[{j}]" for j in MIDDLE]
    + [f"{s}[{j}]" for s in SOURCES for j in MIDDLE]
    + [f"origin[{j},{k}]" for j in MIDDLE for k in (1, 2, 3)]
    + [f"tip_position[3,{k}]" for k in (1, 2, 3)]
)
RECORD_BOOL = [f"limit_active[{j}]" for j in MIDDLE]


def command(t: float, settle: float = SETTLE, rate: float = RATE, top: float = F_TOP) -> float:
    """Tendon force command of the closing run (N)."""
    return float(min(top, max(0.0, rate * (t - settle))))


def start_values() -> dict[str, float]:
    """The experiment's start values on Hand.fmu (inputs; parameters keep the defaults)."""
    return {f"tau_human[{j}]": h for j, h in zip(MIDDLE, HUMAN, strict=True)}


# ----------------------------------------------------------------------------- fmpy


class Slave:
    """A co-simulation slave through fmpy's FMU2Slave, addressed by variable names."""

    def __init__(self, path: Path, name: str, start: dict[str, float] | None = None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        self.dir = extract(str(path))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (start or {}).items():
            self.set(k, v)
        self.fmu.exitInitializationMode()

    def set(self, name: str, value) -> None:
        if self.type[name] == "Boolean":
            self.fmu.setBoolean([self.vr[name]], [bool(value)])
        else:
            self.fmu.setReal([self.vr[name]], [float(value)])

    def reals(self, names: list[str]) -> list[float]:
        return self.fmu.getReal([self.vr[n] for n in names])

    def bools(self, names: list[str]) -> list[bool]:
        return self.fmu.getBoolean([self.vr[n] for n in names])

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_fmpy(stop: float = STOP, h: float = H, rate: float = RATE) -> dict[str, np.ndarray]:
    """The closing run with a plain fmpy loop; returns time series of RECORD (after each step)."""
    hand = Slave(FMU, "hand", start_values())
    n = int(round(stop / h))
    rows, rows_b, times = [], [], []
    for i in range(n):
        t = i * h
        hand.set("tendon_force_command[3]", command(t, rate=rate))
        hand.step(t, h)
        times.append(t + h)
        rows.append(hand.reals(RECORD))
        rows_b.append(hand.bools(RECORD_BOOL))
    hand.close()
    out = {"time": np.array(times)}
    arr = np.array(rows)
    for k, name in enumerate(RECORD):
        out[name] = arr[:, k]
    arr_b = np.array(rows_b, dtype=bool)
    for k, name in enumerate(RECORD_BOOL):
        out[name] = arr_b[:, k]
    return out


# ----------------------------------------------------------------------------- libcosimpy


def ssp_dir(name: str) -> Path:
    """The checked-in SSD of an experiment, with the FMUs it names copied next to it."""
    src = SSP_DIR / name
    dst = OUT.parent / "ssp" / name
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
    (dst / "resources").mkdir(exist_ok=True)
    for fmu in (FMU, CCU):
        shutil.copy(fmu, dst / "resources" / fmu.name)
    return dst


def cosim_run(ssp: Path, h: float, stop: float, inputs, record_real, record_bool, slave_name="hand"):
    """Runs an SSP with libcosimpy, applying `inputs(t) -> {name: value}` to `slave_name` by
    an override manipulator before each step, and recording variables of `slave_name`."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    step_ns = int(round(h * 1e9))
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=step_ns)
    slaves = {s.name.decode(): s.index for s in ex.slave_infos()}
    idx = slaves[slave_name]
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    man = CosimManipulator.create_override()
    ex.add_manipulator(man)
    n = int(round(stop / h))
    times, rows, rows_b = [], [], []
    rr = [refs[x] for x in record_real]
    rb = [refs[x] for x in record_bool]
    for i in range(n):
        t = i * h
        for name, value in inputs(t).items():
            man.slave_real_values(idx, [refs[name]], [float(value)])
        if not ex.step():
            raise RuntimeError(f"libcosim step failed at t = {t}")
        times.append((i + 1) * h)
        rows.append(obs.last_real_values(idx, rr))
        rows_b.append(obs.last_boolean_values(idx, rb) if rb else [])
    out = {"time": np.array(times)}
    arr = np.array(rows)
    for k, name in enumerate(record_real):
        out[name] = arr[:, k]
    arr_b = np.array(rows_b, dtype=bool)
    for k, name in enumerate(record_bool):
        out[name] = arr_b[:, k]
    return out


def run_cosim(stop: float = STOP, h: float = H, rate: float = RATE) -> dict[str, np.ndarray]:
    """The closing run from the SSP with libcosimpy."""
    ssp = ssp_dir("hand_closing")
    return cosim_run(
        ssp, h, stop, lambda t: {"tendon_force_command[3]": command(t, rate=rate)}, RECORD, RECORD_BOOL
    )


# ----------------------------------------------------------------------------- report


def write_csv(path: Path, series: dict[str, np.ndarray], names: list[str]) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        w.writerows(zip(*(series[n].astype(float) for n in names), strict=True))


def deg(x):
    return np.degrees(x)


def at_force(r, force: float, key: str) -> float:
    """Value of `key` when the actual tendon force first reaches `force`."""
    i = int(np.argmax(r["tendon_force[3]"] >= force))
    return float(r[key][i])


def plots(r) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = r["time"]
    fig = plt.figure(figsize=(11, 8))
    ax = fig.add_subplot(3, 1, 1)
    for j, n in zip(MIDDLE, NAMES, strict=True):
        ax.plot(r["tendon_force[3]"], deg(r[f"q[{j}]"]), label=n)
    ax.axvline(180.0, color="k", ls=":", lw=1)
    ax.set_xlabel("tendon force [N]")
    ax.set_ylabel("joint angle [deg]")
    ax.set_title("Hand.fmu, middle finger closed by its tendon (cf. paper Fig. 12)")
    ax.legend(ncol=4, fontsize=8)
    for k, (j, n) in enumerate(zip(MIDDLE, NAMES, strict=True)):
        ax = fig.add_subplot(3, 2, 3 + k)
        for s in SOURCES:
            ax.plot(t, r[f"{s}[{j}]"], label=s.replace("tau_", ""))
        ax.set_title(n, fontsize=9)
        ax.set_ylabel("torque [N.m]")
        if k >= 2:
            ax.set_xlabel("time [s]")
        if k == 0:
            ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(OUT / "closing.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 5))
    for force, style in ((0.0, "o-"), (90.0, "s-"), (180.0, "^-")):
        i = int(np.argmax(r["tendon_force[3]"] >= force)) if force > 0 else int(np.argmax(t >= SETTLE))
        xs = [r[f"origin[{j},1]"][i] for j in MIDDLE[1:]] + [r["tip_position[3,1]"][i]]
        zs = [r[f"origin[{j},3]"][i] for j in MIDDLE[1:]] + [r["tip_position[3,3]"][i]]
        ax.plot(np.array(xs) * 1e3, np.array(zs) * 1e3, style, label=f"T = {r['tendon_force[3]'][i]:.0f} N")
    ax.set_aspect("equal")
    ax.set_xlabel("x (distal) [mm]")
    ax.set_ylabel("z (dorsal) [mm]")
    ax.set_title("Middle finger in the palm frame, side view (cf. Fig. 11)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "poses.png", dpi=110)
    plt.close(fig)


def main() -> int:
    for p in (FMU, CCU):
        if not p.is_file():
            print(f"{p} not found: run `cargo xtask dist` first (scripts/demo does)", file=sys.stderr)
            return 1
    OUT.mkdir(parents=True, exist_ok=True)
    r = run_fmpy()
    c = run_cosim()
    names = ["time"] + RECORD + RECORD_BOOL
    write_csv(OUT / "closing.csv", r, names)
    diff = {k: float(np.max(np.abs(r[k] - c[k]))) for k in [f"q[{j}]" for j in MIDDLE] + ["tendon_force[3]"]}
    with (OUT / "masters.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variable", "max_abs_difference_fmpy_vs_libcosim"])
        w.writerows(diff.items())
    plots(r)

    q = {n: deg(r[f"q[{j}]"]) for j, n in zip(MIDDLE, NAMES, strict=True)}
    f = r["tendon_force[3]"]
    i180 = int(np.argmax(f >= 180.0))
    iend = len(f) - 1
    ranges = {"MCP3.2": 1.483, "PIP3": 2.017, "DIP3": 1.515}
    closure = {n: float(np.radians(q[n][i180]) / ranges[n]) for n in ranges}
    pip_peak = int(np.argmax(q["PIP3"]))
    limits = [n for j, n in zip(MIDDLE, NAMES, strict=True) if r[f"limit_active[{j}]"].any()]
    first_limit = {
        n: float(f[int(np.argmax(r[f"limit_active[{j}]"]))])
        for j, n in zip(MIDDLE, NAMES, strict=True)
        if r[f"limit_active[{j}]"].any()
    }
    lines = [
        "# Hand experiment 1: closing the middle finger (paper Fig. 11-12)",
        "",
        "Hand.fmu alone; human torques [0, 1.5, 1.0, 0.8] N.m on MCP3.1, MCP3.2, PIP3, DIP3, "
        "relaxed pose [0, 14, 20, 20] deg, glove (Table V) and suit pressure 29.6 kPa active; "
        f"after {SETTLE:g} s the tendon command ramps at {RATE:g} N/s to {F_TOP:g} N "
        f"(communication step {H * 1e3:g} ms, fmpy master). Plots: `closing.png` (Fig. 12), "
        "`poses.png` (Fig. 11); data: `closing.csv`.",
        "",
        "| joint | start (deg) | at 180 N (deg) | at 300 N (deg) | range max (deg) |",
        "|---|---|---|---|---|",
    ]
    i0 = int(np.argmax(r["time"] >= SETTLE))
    for j, n in zip(MIDDLE, NAMES, strict=True):
        hi = {"MCP3.1": 0.152, "MCP3.2": 1.483, "PIP3": 2.017, "DIP3": 1.515}[n]
        lines.append(f"| {n} | {q[n][i0]:.1f} | {q[n][i180]:.1f} | {q[n][iend]:.1f} | {np.degrees(hi):.1f} |")
    change = max(abs(q[n][iend] - q[n][i180]) for n in NAMES)
    lines += [
        "",
        "## Beside the paper's statements",
        "",
        f"- *Nearly closed at 180 N.* Model: at 180 N the flexion joints are at "
        + ", ".join(f"{n} {100 * v:.0f} %" for n, v in closure.items())
        + " of their Table IV range; "
        + (
            "joints at a limit by then: "
            + ", ".join(f"{n} (from {first_limit[n]:.0f} N)" for n in first_limit if first_limit[n] <= 180.0)
            if any(v <= 180.0 for v in first_limit.values())
            else "no joint at a limit yet"
        )
        + ".",
        f"- *No further change above 180 N.* Model: from 180 to 300 N the angles change by at most "
        f"{change:.1f} deg (PIP3 {q['PIP3'][iend] - q['PIP3'][i180]:+.1f}, MCP3.2 "
        f"{q['MCP3.2'][iend] - q['MCP3.2'][i180]:+.1f}, DIP3 {q['DIP3'][iend] - q['DIP3'][i180]:+.1f} deg).",
        f"- *The PIP angle falls at some point.* Model: PIP3 peaks at {q['PIP3'][pip_peak]:.1f} deg at "
        f"{f[pip_peak]:.0f} N and ends at {q['PIP3'][iend]:.1f} deg "
        + ("(it falls)." if q["PIP3"][iend] < q["PIP3"][pip_peak] - 0.05 else "(it does not fall: it levels off)."),
        "",
        "## Why the model differs",
        "",
        "The closing stops where the joints reach their Table IV limits (the one-sided walls "
        f"hold them: joints that touched a limit: {', '.join(limits) or 'none'}) and where the "
        "tendon's lever arms shrink: with the bearings a fixed distance from the bones, the "
        "tendon segment across a strongly flexed joint cuts the corner, so its moment arm about "
        "that joint falls as the joint closes, and a further force rise goes mostly into the "
        "MCP, which still has room. The bearing geometry (12 mm from the bone axis, "
        "mid-phalanx), the glove's pressure torque and the metacarpal placement are "
        "placeholders (fmu-hand/README.md): the paper gives none of them, so the forces at which "
        "joints saturate are the model's, not the paper's. In this geometry the tendon's torque on "
        f"PIP3 stays positive (it ends at {r['tau_device[12]'][iend]:.2f} N.m, balanced by the glove), "
        "so PIP3 levels off where the paper sees it fall. The paper gives no bearing positions, so "
        "we cannot check whether its decrease comes from a routing in which the tendon across the "
        "blocked DIP pulls the middle phalanx back; with Table V's linear glove stiffness and this "
        "routing the effect does not appear.",
        "",
        "## Two masters",
        "",
        "The same run from the SSP `scripts/ssp/hand_closing/SystemStructure.ssd` with libcosimpy "
        "0.0.6 (command applied by an override manipulator before each step) agrees with the fmpy "
        "loop: max |difference| "
        + ", ".join(f"{k} {v:.2e}" for k, v in diff.items())
        + " (`masters.csv`).",
        "",
        f"Balance check: max torque_residual over the run {float(np.max(r['torque_residual'])):.1e} N.m.",
    ]
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
