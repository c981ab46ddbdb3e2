"""Hand experiment 1 (paper Fig. 11-12): closing the middle finger with the tendon.

The astronaut holds small torques [0, 1.5, 1.0, 0.8] N.m on MCP3.1, MCP3.2, PIP3, DIP3; the
glove (Table V, suit pressure 29.6 kPa) is active and the hand starts relaxed at
[0, 14, 20, 20] deg. After 2 s of settling (the paper's steady-state start), the middle
tendon's force command ramps at 20 N/s up to 300 N and is held.

Run twice, with the same result expected:

- a plain fmpy master loop (``fmpy.fmi2.FMU2Slave``), the command set before every step;
- libcosimpy from the SSP ``scripts/ssp/hand_closing/SystemStructure.ssd`` (Hand.fmu with the
  experiment's start values), the command applied through a libcosim override manipulator.

Two more runs put the result beside the paper's statements:

- the same closing at bearing heights 8 to 16 mm (the paper's "distance of the bearings to
  the finger"), to show where the PIP locks (bearings.png, bearings.csv);
- the passive hand (no astronaut torque): every tendon ramped at 30 N/s, the force at which
  each finger reaches 90 % closure (passive.csv), as in scripts/studies/hand_sizing.toml.

Writes out/hand_closing/: closing.png (Fig. 12: the flexion angles against the tendon force
with the paper's 180 N marked, the torques by source, titled with the ledger's verdicts), poses.png (Fig. 11: the finger at three instants), bearings.png, closing.csv,
bearings.csv, passive.csv, masters.csv, summary.md and fidelity.json (the paper's statements
beside the model's numbers). Runs from any folder once dist/ is built (``scripts/demo`` does
both).
"""

from __future__ import annotations

import csv
import math
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stamas import fidelity
from stamas.masters.fmpy_driver import Slave
from stamas.masters.libcosim_driver import Execution

REPO = Path(__file__).resolve().parents[2]  # the repository root, wherever this is started
FMU = REPO / "dist" / "Hand.fmu"
CCU = REPO / "dist" / "HandCCU.fmu"
SSP_DIR = REPO / "scripts" / "ssp"
OUT = REPO / "out" / "hand_closing"
# What this experiment writes, relative to out/ (a folder: many files; tests/test_readme_outputs.py
# checks it against this source, docs/setup.md and, for those the tests run, the files written).
WRITES = (
    "hand_closing/bearings.csv",
    "hand_closing/bearings.png",
    "hand_closing/closing.csv",
    "hand_closing/closing.png",
    "hand_closing/closing.viewer.json",
    "hand_closing/fidelity.json",
    "hand_closing/masters.csv",
    "hand_closing/passive.csv",
    "hand_closing/poses.png",
    "hand_closing/summary.md",
    "ssp/hand_closing/",
)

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


def run_fmpy(
    stop: float = STOP,
    h: float = H,
    rate: float = RATE,
    extra: dict[str, float] | None = None,
    record: list[str] = RECORD,
    record_bool: list[str] = RECORD_BOOL,
) -> dict[str, np.ndarray]:
    """The closing run with a plain fmpy loop (`extra`: more start values, e.g. parameters);
    returns time series of `record` (after each step)."""
    hand = Slave(FMU, "hand").start({**start_values(), **(extra or {})})
    n = int(round(stop / h))
    rows, rows_b, times = [], [], []
    for i in range(n):
        t = i * h
        hand.set("tendon_force_command[3]", command(t, rate=rate))
        hand.step(t, h)
        times.append(t + h)
        rows.append(hand.get_real(record))
        rows_b.append(hand.get_boolean(record_bool))
    hand.close()
    out = {"time": np.array(times)}
    arr = np.array(rows)
    for k, name in enumerate(record):
        out[name] = arr[:, k]
    arr_b = np.array(rows_b, dtype=bool)
    for k, name in enumerate(record_bool):
        out[name] = arr_b[:, k]
    return out


# ----------------------------------------------------------------------------- paper's statements

BEARING_HEIGHTS = [0.008, 0.010, 0.012, 0.014, 0.016]  # m; the model's default is 0.012
FLEX = {  # flexion joints per finger (1-based FMI indices), as in the hand sizing study
    "thumb": [2, 4, 5],
    "index": [7, 8, 9],
    "middle": [11, 12, 13],
    "ring": [15, 16, 17],
    "little": [20, 21, 22],
}
PASSIVE_RATE = 30.0  # N/s, as scripts/studies/hand_sizing.toml
PASSIVE_STOP = 66.0


def closure(q: dict[str, np.ndarray], rest: dict[str, float], qmax: dict[str, float], joints: list[int]):
    """closure = sum_j (q_j - q_relaxed_j) / sum_j (q_upper_j - q_relaxed_j) over the flexion joints."""
    num = sum(q[f"q[{j}]"] - rest[f"q_relaxed[{j}]"] for j in joints)
    den = sum(qmax[f"q_upper[{j}]"] - rest[f"q_relaxed[{j}]"] for j in joints)
    return num / den


def start_of(names: list[str]) -> dict[str, float]:
    """Start values of Hand.fmu's parameters (from its modelDescription)."""
    from fmpy import read_model_description

    md = read_model_description(str(FMU))
    v = {x.name: x.start for x in md.modelVariables}
    return {n: float(v[n]) for n in names}


def pip_lock(force: np.ndarray, pip: np.ndarray, limit: float) -> dict[str, float | bool]:
    """Where the PIP stops following the force: the force at which it first comes within 1 deg of
    where it stops (the smaller of its largest angle and its limit: the walls are compliant, so a
    PIP at its limit creeps on into the wall), its largest angle, whether that stays below the
    limit, and how far it falls after its peak."""
    top = float(np.max(pip))
    i = int(np.argmax(pip >= min(top, limit) - np.radians(1.0)))
    return {
        "lock_force": float(force[i]),
        "pip_max_deg": float(np.degrees(top)),
        "before_limit": bool(top < limit - np.radians(0.5)),
        "fall_deg": float(np.degrees(top - pip[-1])),
    }


def run_bearings() -> list[dict]:
    """The closing run at each bearing height: where PIP3 locks."""
    rec = ["tendon_force[3]", "q[11]", "q[12]", "q[13]"]
    rows = []
    for bh in BEARING_HEIGHTS:
        r = run_fmpy(extra={"tendon.bearing_height": bh}, record=rec, record_bool=[])
        f = r["tendon_force[3]"]
        i180 = int(np.argmax(f >= 180.0))
        lock = pip_lock(f, r["q[12]"], 2.017)
        rows.append(
            {
                "bearing_height_mm": bh * 1e3,
                **{f"{n}_at_180N_deg": float(np.degrees(r[f"q[{j}]"][i180])) for j, n in zip(MIDDLE[1:], NAMES[1:], strict=True)},
                **{f"{n}_at_300N_deg": float(np.degrees(r[f"q[{j}]"][-1])) for j, n in zip(MIDDLE[1:], NAMES[1:], strict=True)},
                "pip3_lock_force_N": lock["lock_force"],
                "pip3_max_deg": lock["pip_max_deg"],
                "pip3_locks_before_limit": lock["before_limit"],
                "pip3_fall_deg": lock["fall_deg"],
                "_force": f,
                "_pip": r["q[12]"],
            }
        )
    return rows


def run_passive() -> dict[str, float]:
    """The passive hand (no astronaut torque), every tendon ramped at 30 N/s: the force at which
    each finger reaches 90 % closure (NaN: not by 1980 N). Settings of the hand sizing study."""
    from fmpy import read_model_description

    md = read_model_description(str(FMU))
    rest = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("q_relaxed[")}
    qmax = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("q_upper[")}
    hand = Slave(FMU, "passive").start({"tendon.max_force": 2000.0, "max_step": 0.0005,
                                        **{f"glove_damping[{j}]": 0.1 for j in range(1, 23)}})
    names = [f"q[{j}]" for j in range(1, 23)] + [f"tendon_force[{f}]" for f in range(1, 6)]
    n = int(round(PASSIVE_STOP / H))
    rows = []
    for i in range(n):
        t = i * H
        for f in range(1, 6):
            hand.set(f"tendon_force_command[{f}]", PASSIVE_RATE * t)
        hand.step(t, H)
        rows.append(hand.get_real(names))
    hand.close()
    arr = np.array(rows)
    series = {nm: arr[:, k] for k, nm in enumerate(names)}
    out = {}
    for k, (finger, joints) in enumerate(FLEX.items(), start=1):
        c = closure(series, rest, qmax, joints)
        out[finger] = float(series[f"tendon_force[{k}]"][int(np.argmax(c >= 0.9))]) if (c >= 0.9).any() else float("nan")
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
    ex = Execution(h, ssp)
    ex.add_last_value_observer()
    ex.add_override()
    n = int(round(stop / h))
    times, rows, rows_b = [], [], []
    for i in range(n):
        t = i * h
        for name, value in inputs(t).items():
            ex.override(slave_name, name, value)
        try:
            ex.step()
        except RuntimeError as e:
            raise RuntimeError(f"libcosim step failed at t = {t}") from e
        times.append((i + 1) * h)
        rows.append(ex.last_real(slave_name, record_real))
        rows_b.append(ex.last_boolean(slave_name, record_bool) if record_bool else [])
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


def plots(r, rows: list[dict]) -> None:
    """closing.png (Fig. 12: the flexion angles against the tendon force with the paper's 180 N
    and our force for 90 % closure, from the ledger's row; the torques on each flexion joint
    over time; titled with the ledger's verdicts, ``rows``) and poses.png (Fig. 11). MCP3.1, the
    ab/adduction, is left out: nothing drives it (its torques are rounding noise, 1e-16 N.m)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = r["time"]
    fig = plt.figure(figsize=(12, 8.5))
    ax = fig.add_subplot(2, 1, 1)
    for j, n in zip(MIDDLE[1:], NAMES[1:], strict=True):
        ax.plot(r["tendon_force[3]"], deg(r[f"q[{j}]"]), label=n, color=f"C{MIDDLE.index(j)}")
    v = fidelity.outcome_value(rows, "nearly-closed-180N", "force for 90 % closure")
    ax.axvline(v["paper"], color="k", ls=":", lw=1.2)
    ax.annotate(f"paper: nearly completely closed at {v['paper']:g} N", (v["paper"], 0.03),
                xycoords=("data", "axes fraction"), xytext=(-4, 0), textcoords="offset points", ha="right",
                fontsize=8)
    if v["model"] is not None and math.isfinite(v["model"]):
        ax.axvline(v["model"], color="C3", ls="--", lw=1)
        ax.annotate(f"ours: 90 % closed at {v['model']:.0f} N", (v["model"], 0.03),
                    xycoords=("data", "axes fraction"), xytext=(4, 0), textcoords="offset points", ha="left",
                    fontsize=8, color="C3")
    ax.set_xlabel("tendon force [N]")
    ax.set_ylabel("flexion angle [deg]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=8)
    fig.suptitle(
        "Hand.fmu, middle finger closed by its tendon (paper Fig. 12; MCP3.1, the ab/adduction, stays at 0)\n"
        + fidelity.verdict(rows, ["nearly-closed-180N", "no-change-above-180N", "pip-falls-fig12"], 120),
        fontsize=9, x=0.01, ha="left",
    )
    for k, (j, n) in enumerate(zip(MIDDLE[1:], NAMES[1:], strict=True)):
        ax = fig.add_subplot(2, 3, 4 + k)
        for s in SOURCES:
            ax.plot(t, r[f"{s}[{j}]"], label=s.replace("tau_", ""))
        ax.set_title(f"torques on {n}", fontsize=9)
        ax.set_ylabel("torque [N.m]")
        ax.set_xlabel("time [s]")
        if k == 2:
            ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    fig.tight_layout()
    fidelity.save_figure(fig, OUT / "closing.png")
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


@dataclass(frozen=True)
class _Closing:
    """The closing run's numbers that the summary and the ledger read."""

    q: dict[str, np.ndarray]  # the middle finger's angles by joint name (deg)
    i0: int  # the sample where the settling ends
    i180: int  # the first sample with the tendon force at 180 N
    iend: int  # the last sample (300 N, held)
    par: dict[str, float]  # Hand.fmu's start values read (SI units)
    hi: dict[str, float]  # each joint's upper limit by name (rad)
    closure_180: float  # the middle finger's closure at 180 N (0 relaxed, 1 at its limits)
    closure_end: float  # and at the end
    i90: int | None  # the first sample at 90 % closure, None if never
    force_90: float  # the tendon force there (N; nan if never)
    frac: dict[str, float]  # each flexion joint's share of its range at 180 N
    lock: dict[str, float | bool]  # where PIP3 stops (pip_lock)
    limits: list[str]  # the joints that touched a limit during the run
    first_limit: dict[str, float]  # the tendon force where each of them first did (N)
    change: dict[str, float]  # each flexion joint's move from 180 to 300 N (deg)


def _missing_fmu() -> Path | None:
    """The first of Hand.fmu and HandCCU.fmu that dist/ lacks, None if both are built."""
    return next((p for p in (FMU, CCU) if not p.is_file()), None)


def _write_run(r: dict[str, np.ndarray], c: dict[str, np.ndarray]) -> dict[str, float]:
    """closing.csv and closing.viewer.json from the fmpy run ``r``, and masters.csv: the largest
    difference of each compared variable between it and the libcosim run ``c`` (returned)."""
    names = ["time"] + RECORD + RECORD_BOOL
    write_csv(OUT / "closing.csv", r, names)
    # the viewer page opens its plot strip on PIP3, the joint Fig. 12 follows
    (OUT / "closing.viewer.json").write_text('{"main_joint": "PIP3"}\n')
    diff = {k: float(np.max(np.abs(r[k] - c[k]))) for k in [f"q[{j}]" for j in MIDDLE] + ["tendon_force[3]"]}
    with (OUT / "masters.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variable", "max_abs_difference_fmpy_vs_libcosim"])
        w.writerows(diff.items())
    return diff


def _closing_numbers(r: dict[str, np.ndarray]) -> _Closing:
    """The closing run's numbers: the middle finger at the end of settling, at 180 N and at the
    end, its closure and the force for 90 %, where PIP3 locks and which joints reach a limit."""
    q = {n: deg(r[f"q[{j}]"]) for j, n in zip(MIDDLE, NAMES, strict=True)}
    f = r["tendon_force[3]"]
    i180 = int(np.argmax(f >= 180.0))
    iend = len(f) - 1
    i0 = int(np.argmax(r["time"] >= SETTLE))
    par = start_of(
        [f"q_relaxed[{j}]" for j in MIDDLE] + [f"q_upper[{j}]" for j in MIDDLE] + [f"glove_stiffness[{j}]" for j in MIDDLE]
        + ["hand_length", "length.PP3", "length.PM3", "length.PD3", "tendon.bearing_height"]
    )
    hi = {n: par[f"q_upper[{j}]"] for j, n in zip(MIDDLE, NAMES, strict=True)}
    rest = {k: v for k, v in par.items() if k.startswith("q_relaxed")}
    qmax = {k: v for k, v in par.items() if k.startswith("q_upper")}
    c_mid = closure(r, rest, qmax, FLEX["middle"])
    i90 = int(np.argmax(c_mid >= 0.9)) if (c_mid >= 0.9).any() else None
    ranges = {n: hi[n] for n in NAMES[1:]}
    return _Closing(
        q=q, i0=i0, i180=i180, iend=iend, par=par, hi=hi,
        closure_180=float(c_mid[i180]), closure_end=float(c_mid[iend]),
        i90=i90, force_90=float(f[i90]) if i90 is not None else float("nan"),
        frac={n: float(np.radians(q[n][i180]) / ranges[n]) for n in ranges},
        lock=pip_lock(f, r["q[12]"], hi["PIP3"]),
        limits=[n for j, n in zip(MIDDLE, NAMES, strict=True) if r[f"limit_active[{j}]"].any()],
        first_limit={
            n: float(f[int(np.argmax(r[f"limit_active[{j}]"]))])
            for j, n in zip(MIDDLE, NAMES, strict=True)
            if r[f"limit_active[{j}]"].any()
        },
        change={n: float(q[n][iend] - q[n][i180]) for n in NAMES[1:]},
    )


def _write_bearings(bearings: list[dict]) -> None:
    """bearings.csv: one row per bearing height (the series behind bearings.png left out)."""
    with (OUT / "bearings.csv").open("w", newline="") as fh:
        keys = [k for k in bearings[0] if not k.startswith("_")]
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows({k: b[k] for k in keys} for b in bearings)


def _write_passive(passive: dict[str, float]) -> None:
    """passive.csv: each finger's tendon force for 90 % closure of the passive hand."""
    with (OUT / "passive.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["finger", "tendon_force_for_90pct_closure_N"])
        w.writerows(passive.items())


def _setup_lines(n: _Closing) -> list[str]:
    """summary.md's head: the run's setup and the middle finger's angles, joint by joint."""
    par, q = n.par, n.q
    lines = [
        "# Hand experiment 1: closing the middle finger (paper Fig. 11-12)",
        "",
        "Hand.fmu alone (hand length "
        f"{par['hand_length'] * 1e3:.0f} mm: PP3 {par['length.PP3'] * 1e3:.1f}, PM3 {par['length.PM3'] * 1e3:.1f}, "
        f"PD3 {par['length.PD3'] * 1e3:.1f} mm; bearings {par['tendon.bearing_height'] * 1e3:.0f} mm from the bone); "
        "human torques [0, 1.5, 1.0, 0.8] N.m on MCP3.1, MCP3.2, PIP3, DIP3, "
        "relaxed pose [0, 14, 20, 20] deg, glove (Table V) and suit pressure 29.6 kPa active; "
        f"after {SETTLE:g} s the tendon command ramps at {RATE:g} N/s to {F_TOP:g} N "
        f"(communication step {H * 1e3:g} ms, fmpy master). Plots: `closing.png` (Fig. 12), "
        "`poses.png` (Fig. 11), `bearings.png`; data: `closing.csv`, `bearings.csv`, `passive.csv`; "
        "the comparison with the paper: `fidelity.json`.",
        "",
        "| joint | start (deg) | at 180 N (deg) | at 300 N (deg) | range max (deg) |",
        "|---|---|---|---|---|",
    ]
    for name in NAMES:
        lines.append(f"| {name} | {q[name][n.i0]:.1f} | {q[name][n.i180]:.1f} | {q[name][n.iend]:.1f} | "
                     f"{np.degrees(n.hi[name]):.1f} |")
    return lines


def _paper_lines(n: _Closing, bearings: list[dict], passive: dict[str, float]) -> list[str]:
    """summary.md's "Beside the paper's statements": the model's numbers for each statement."""
    first_limit, lock = n.first_limit, n.lock
    limit_text = (
        "joints at a limit by then: "
        + ", ".join(f"{j} (from {first_limit[j]:.0f} N)" for j in first_limit if first_limit[j] <= 180.0)
        if any(v <= 180.0 for v in first_limit.values())
        else "no joint at a limit yet"
    )
    bearing_text = (
        "; ".join(
            f"{b['bearing_height_mm']:.0f} mm: PIP3 stops at {b['pip3_max_deg']:.1f} deg from {b['pip3_lock_force_N']:.0f} N"
            + (" (below its limit)" if b["pip3_locks_before_limit"] else " (at its limit)")
            for b in bearings
        )
    )
    return [
        "",
        "## Beside the paper's statements",
        "",
        f"- *Nearly closed at 180 N.* Model: closure {n.closure_180:.2f} at 180 N (flexion joints "
        + ", ".join(f"{j} {100 * v:.0f} %" for j, v in n.frac.items())
        + f" of their Table IV range; {limit_text}); 90 % closure at "
        + (f"{n.force_90:.0f} N." if n.i90 is not None
           else f"more than {F_TOP:g} N (closure {n.closure_end:.2f} at 300 N)."),
        "- *No further change above 180 N.* Model: from 180 to 300 N "
        + ", ".join(f"{j} {v:+.1f} deg" for j, v in n.change.items())
        + ".",
        f"- *The PIP angle falls at some point.* Model: PIP3 stops at {lock['pip_max_deg']:.1f} deg from "
        f"{lock['lock_force']:.0f} N ({'below' if lock['before_limit'] else 'at'} its limit of "
        f"{np.degrees(n.hi['PIP3']):.1f} deg) and falls back by {lock['fall_deg']:.2f} deg by 300 N.",
        f"- *Because of the given distance of the bearings to the finger* (`bearings.png`): {bearing_text}.",
        "- *The devices need up to about 180 N* (conclusions). Passive hand (no astronaut torque, every "
        "tendon ramped at 30 N/s, settings of the hand sizing study), force for 90 % closure: "
        + ", ".join(f"{k} {v:.0f} N" for k, v in passive.items())
        + ".",
    ]


def _why_lines(r: dict[str, np.ndarray], n: _Closing, bearings: list[dict]) -> list[str]:
    """summary.md's "Why the model differs": the placeholders, the limits and the bearings."""
    b_lock = [b for b in bearings if b["pip3_locks_before_limit"]]
    b_wall = [b for b in bearings if not b["pip3_locks_before_limit"]]
    return [
        "",
        "## Why the model differs",
        "",
        "The bearing geometry (heights, the palm bearings, the anchors), the glove's pressure torque and the "
        "metacarpal placement are placeholders (fmu-hand/README.md): the paper gives none of them; Table IV's "
        "lengths are used as the bearings' positions along the bones. The closing stops where the joints reach "
        f"their Table IV limits (joints that touched a limit: {', '.join(n.limits) or 'none'}) and where the "
        "tendon's lever arms shrink: with the bearings a fixed distance from the bones, the tendon segment across "
        "a strongly flexed joint cuts the corner, so its moment arm about that joint falls as the joint closes. "
        "The further the bearings stand from the bone, the earlier that happens at the PIP "
        f"({len(b_lock)} of {len(bearings)} bearing heights stop PIP3 below its limit, {len(b_wall)} drive it into "
        "the limit). The force rise then goes into the MCP, which still has room, so the finger as a whole keeps "
        "closing above 180 N, and the PIP does not fall: with Table V's linear glove stiffness the tendon's torque "
        f"on PIP3 stays positive (it ends at {r['tau_device[12]'][n.iend]:.2f} N.m).",
    ]


def _masters_lines(r: dict[str, np.ndarray], diff: dict[str, float]) -> list[str]:
    """summary.md's "Two masters" (fmpy against libcosim) and the balance check."""
    return [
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


def main() -> int:
    """The experiment: the closing with both masters, the bearing heights and the passive hand;
    writes out/hand_closing/ and prints the summary. 1 if dist/ lacks an FMU."""
    missing = _missing_fmu()
    if missing is not None:
        print(f"{missing.relative_to(REPO)} not found: run `cargo xtask dist` first (scripts/demo does)", file=sys.stderr)
        return 1
    OUT.mkdir(parents=True, exist_ok=True)
    r = run_fmpy()
    c = run_cosim()
    diff = _write_run(r, c)
    n = _closing_numbers(r)
    bearings = run_bearings()
    _write_bearings(bearings)
    passive = run_passive()
    _write_passive(passive)
    lines = _setup_lines(n) + _paper_lines(n, bearings, passive) + _why_lines(r, n, bearings) + _masters_lines(r, diff)
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    rows = fidelity_rows(
        n.closure_180, n.closure_end, n.force_90, n.frac, n.change, n.lock, bearings, passive, n.par, n.first_limit
    )
    fidelity.write(OUT, "hand_closing", "Fig. 12", rows)
    plots(r, rows)
    bearing_plot(bearings, rows)
    print("\n".join(lines))
    return 0


def bearing_plot(bearings: list[dict], rows: list[dict]) -> None:
    """bearings.png, titled with the verdict of row bearing-distance-locks-pip (of ``rows``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, b in enumerate(bearings):
        ax.plot(b["_force"], np.degrees(b["_pip"]), color=f"C{k}", label=f"bearings {b['bearing_height_mm']:.0f} mm")
        ax.plot(b["pip3_lock_force_N"], b["pip3_max_deg"], "o", color=f"C{k}")
    ax.axhline(np.degrees(2.017), color="k", ls=":", lw=1, label="PIP3 limit (Table IV)")
    ax.axvline(180.0, color="k", ls="--", lw=0.8)
    ax.set_xlabel("tendon force [N]")
    ax.set_ylabel("PIP3 angle [deg]")

    ax.set_title("Where the PIP locks against the distance of the bearings (dots: within 1 deg of its top)\n"
                 + fidelity.verdict(rows, ["bearing-distance-locks-pip"], 90), fontsize=9, loc="left")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fidelity.save_figure(fig, OUT / "bearings.png")
    plt.close(fig)


TABLE_V = [6.4, 5.2, 3.2, 2.8]  # Table V's glove stiffness, MCP1, MCP2, PIP, DIP (N.m/rad)


def _outcome(id, statement, paper, model, explanation, reading, values) -> dict:
    """An outcome row of docs/fidelity.md, its verdict computed from its values."""
    return fidelity.row(id, statement, paper, model, fidelity.within(values), explanation,
                        kind="outcome", reading=reading, values=values)


def _nearly_closed_row(closure_180, force_90, frac, par, first_limit) -> dict:
    """nearly-closed-180N: the middle finger's closure at 180 N and the force for 90 %."""
    V = fidelity.value
    return _outcome(
        "nearly-closed-180N",
        "Section IV-B: \"for a tendon force of 180 N, the hand is nearly completely closed\" (the middle "
        "finger; section V: \"forces of up to 180 N for the hand exoskeleton\")",
        "nearly completely closed at 180 N",
        f"closure {closure_180:.2f} at 180 N (MCP3.2 {100 * frac['MCP3.2']:.0f} %, PIP3 "
        f"{100 * frac['PIP3']:.0f} %, DIP3 {100 * frac['DIP3']:.0f} % of the Table IV range); 90 % at "
        + (f"{force_90:.0f} N" if force_90 == force_90 else "more than 300 N"),
        (f"PIP3 is at its limit from {first_limit['PIP3']:.0f} N; " if "PIP3" in first_limit else "")
        + f"the MCP still has {np.degrees(par['q_upper[11]']) * (1 - frac['MCP3.2']):.0f} deg to go: the tendon's "
        "moment arm about the MCP (bearing height on the placeholder palm bearing) and Table V's MCP stiffness "
        "5.2 N.m/rad decide how far it gets; the paper gives neither its bearing positions nor its palm.",
        "The middle finger under the paper's conditions (the astronaut's [0, 1.5, 1, 0.8] N.m held, Table V's "
        "glove). \"Nearly completely closed\" read as a closure (flexion from the relaxed pose over the flexion "
        "range, MCP3.2, PIP3, DIP3) of at least 0.85 at 180 N, and so the force for 90 % closure within 10 % "
        "of 180 N.",
        [V("closure at 180 N", "", None, closure_180, 0.85, None),
         V("force for 90 % closure", "N", 180.0, force_90 if force_90 == force_90 else None, 162.0, 198.0)],
    )


def _no_change_row(change, lock) -> dict:
    """no-change-above-180N: how far each flexion joint still moves from 180 to 300 N."""
    V = fidelity.value
    moves = {n: v for n, v in change.items() if abs(v) >= 3.0}
    largest = max(change.values(), key=abs)
    return _outcome(
        "no-change-above-180N",
        "Section IV-B: \"a further increase in the force does not lead to a further change of position, "
        "because of the given distance of the bearings to the finger\"",
        "no change of position above 180 N",
        "from 180 to 300 N: " + ", ".join(f"{n} {v:+.1f} deg" for n, v in change.items()),
        (
            "Moving: " + ", ".join(f"{n} {v:+.1f} deg" for n, v in moves.items()) + ". "
            if moves
            else ""
        )
        + f"PIP3 stops at {lock['pip_max_deg']:.1f} deg from {lock['lock_force']:.0f} N; the force rise goes "
        "into the joints that still have room (the MCP).",
        "\"No further change of position\" read as no flexion joint of the middle finger moving by 3 deg or "
        "more from 180 to 300 N (our ramp's top).",
        [V("largest joint change 180 -> 300 N", "deg", 0.0, largest, -3.0, 3.0)],
    )


def _pip_falls_row(lock) -> dict:
    """pip-falls-fig12: how far PIP3 falls back after its peak."""
    V = fidelity.value
    return _outcome(
        "pip-falls-fig12",
        "Fig. 12: \"there is a point where even though the force is increase[d] the joint angles will not "
        "increase and for the case of the PIP angle it will decrease\"",
        "PIP angle decreases at high force",
        f"PIP3 peaks at {lock['pip_max_deg']:.1f} deg ({lock['lock_force']:.0f} N) and falls back by "
        f"{lock['fall_deg']:.2f} deg by 300 N",
        "With Table V's linear glove stiffness and bearings at a fixed height the tendon's torque on the PIP "
        "stays positive; a fall would need the tendon across the blocked DIP to pull the middle phalanx back, a "
        "routing the paper does not describe.",
        "\"Will decrease\" read as PIP3 falling back by more than 0.5 deg from its peak while the force still "
        "rises (to 300 N).",
        [V("PIP3 fall after its peak", "deg", None, lock["fall_deg"], 0.5, None)],
    )


def _bearing_distance_row(lock, bearings, par) -> dict:
    """bearing-distance-locks-pip: whether the bearings' geometry, not PIP3's limit, stops the
    closing at the default bearing height; the other heights reported."""
    V = fidelity.value
    b_lock = [b for b in bearings if b["pip3_locks_before_limit"]]
    pip_limit = float(np.degrees(par["q_upper[12]"]))
    bh = par["tendon.bearing_height"] * 1e3
    return _outcome(
        "bearing-distance-locks-pip",
        "Section IV-B: no further change of position \"because of the given distance of the bearings to the "
        "finger\"",
        "the bearing distance, not the joint's limit, stops the closing",
        f"at the default {bh:.0f} mm: PIP3 stops at {lock['pip_max_deg']:.1f} deg from {lock['lock_force']:.0f} N "
        f"({'below' if lock['before_limit'] else 'at'} its {pip_limit:.1f} deg limit). Other heights: "
        + "; ".join(
            f"{b['bearing_height_mm']:.0f} mm: {b['pip3_max_deg']:.1f} deg from {b['pip3_lock_force_N']:.0f} N"
            + (" (below its limit)" if b["pip3_locks_before_limit"] else " (at its limit)")
            for b in bearings
        ),
        f"{len(b_lock)} of {len(bearings)} bearing heights from {bearings[0]['bearing_height_mm']:.0f} to "
        f"{bearings[-1]['bearing_height_mm']:.0f} mm stop PIP3 below its Table IV limit: the tendon segment "
        "across the flexed PIP cuts the corner and its moment arm shrinks, more so the further the bearings "
        "stand from the bone. The height is a placeholder (the paper gives no value).",
        f"Judged at the model's default bearing height ({bh:.0f} mm): the closing must stop because of the "
        "bearings' geometry, i.e. PIP3 must stop at least 0.5 deg short of its Table IV limit (else the limit "
        "stops it). The other heights are reported, not judged: the paper's bearings are at one distance.",
        [V(f"PIP3 limit minus its peak, {bh:.0f} mm bearings", "deg", None, pip_limit - lock["pip_max_deg"], 0.5, None)],
    )


def _fingers_similar_row(passive) -> dict:
    """fingers-similar: the spread of the passive hand's forces for 90 % closure over the fingers."""
    V = fidelity.value
    forces = [x for x in passive.values() if x == x]
    spread = max(forces) / min(forces) if len(forces) == len(passive) else None
    return _outcome(
        "fingers-similar",
        "Section IV-B: \"as the results are similar for each finger, this section only presents the "
        "simulation for the middle finger\"",
        "similar results for each finger",
        "force for 90 % closure, passive hand: "
        + ", ".join(f"{k} {v:.0f} N" if v == v else f"{k} not reached" for k, v in passive.items())
        + (f" (largest / smallest {spread:.2f})" if spread else ""),
        "The fingers' forces differ by their lengths, Table V's stiffnesses against their moment arms, and "
        "the placeholder bearing geometry and palm placement (fmu-hand/README.md).",
        "Compared like with like: all five fingers under the same conditions (the passive hand, every tendon "
        "ramped at 30 N/s; the paper gives the astronaut's torques for the middle finger only). \"Similar\" "
        "read as the largest force for 90 % closure at most 1.5 times the smallest.",
        [V("largest / smallest force for 90 % closure", "", 1.0, spread, None, 1.5)],
    )


def _table_v_row(par) -> dict:
    """table-v-stiffness (input): the glove stiffness the run uses against Table V's."""
    ours_k = [par[f"glove_stiffness[{j}]"] for j in MIDDLE]
    return fidelity.row(
        "table-v-stiffness",
        "Table V: stiffness MCP1 6.4, MCP2 5.2, PIP 3.2, DIP 2.8 Nm/rad (adapted from Favetto).",
        "6.4, 5.2, 3.2, 2.8 N.m/rad",
        "MCP3.1, MCP3.2, PIP3, DIP3: " + ", ".join(f"{k:g}" for k in ours_k) + " N.m/rad",
        bool(np.allclose(ours_k, TABLE_V)),
        "Table V's rows MCP1 and MCP2 are the MCP ab/adduction and flexion of a long finger "
        "(the experiment's joint list is [MCP3.1, MCP3.2, PIP3, DIP3]); used as printed.",
        kind="input",
    )


def _setup_start_row(par) -> dict:
    """setup-start (input): the human torques and the start pose against the paper's."""
    ours_rest = [par[f"q_relaxed[{j}]"] for j in MIDDLE]
    return fidelity.row(
        "setup-start",
        "Section IV-B: the user applies a small torque in the joints [0, 1.5, 1, 0.8] Nm; the "
        "joint angles correspond to the relaxed hand position [0, 14, 20, 20] deg.",
        "[0, 1.5, 1, 0.8] N.m; [0, 14, 20, 20] deg",
        "tau_human on MCP3.1, MCP3.2, PIP3, DIP3: [" + ", ".join(f"{x:g}" for x in HUMAN)
        + "] N.m; q_relaxed (the start pose): [" + ", ".join(f"{np.degrees(rest_q):.0f}" for rest_q in ours_rest)
        + "] deg",
        bool(np.allclose(HUMAN, [0.0, 1.5, 1.0, 0.8])
             and np.allclose(np.degrees(ours_rest), [0.0, 14.0, 20.0, 20.0], atol=0.01)),
        "Used as printed (the pose to the 4 decimals of rad in hand.toml, within 0.003 deg): the human torques "
        "are held from the start, and the relaxed pose is the glove's rest pose and the start pose; the run "
        "settles for 2 s before the tendon force rises.",
        kind="input",
    )


def _passive_row(passive, par) -> dict:
    """force-90-passive (computation): each finger's force for 90 % closure of the passive hand."""
    bh = par["tendon.bearing_height"] * 1e3
    return fidelity.row(
        "force-90-passive",
        "Forces for 90 % closure of each finger of the passive hand (no astronaut torque)",
        "not in the paper (its 180 N is the middle finger with the astronaut's torques: nearly-closed-180N)",
        ", ".join(f"{k} {v:.0f} N" if v == v else f"{k} not reached by 1980 N" for k, v in passive.items()),
        None,
        "Every tendon ramped at 30 N/s, the settings of scripts/studies/hand_sizing.toml: the worst case for "
        "sizing (the astronaut applies no torque). Set by Table V's glove stiffness against the tendon's "
        f"moment arms, i.e. by the placeholder bearing geometry ({bh:.0f} mm) and the anatomical lengths. Not the "
        "paper's conditions, so not compared with its 180 N.",
        kind="computation",
    )


def fidelity_rows(closure_180, closure_end, force_90, frac, change, lock, bearings, passive, par, first_limit):
    """The paper's statements on the hand (section IV-B, Fig. 12, Table V, conclusions) beside ours:
    outcomes judged on their values (the middle finger under the paper's conditions), inputs
    (Table V, the start), and the passive hand's forces as a computation (not the paper's
    conditions). ``closure_end`` is not read: the summary reports it."""
    return [
        _nearly_closed_row(closure_180, force_90, frac, par, first_limit),
        _no_change_row(change, lock),
        _pip_falls_row(lock),
        _bearing_distance_row(lock, bearings, par),
        _fingers_similar_row(passive),
        _table_v_row(par),
        _setup_start_row(par),
        _passive_row(passive, par),
    ]


if __name__ == "__main__":
    sys.exit(main())
