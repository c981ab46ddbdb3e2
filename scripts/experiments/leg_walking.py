"""Walking with the leg device as the paper ran it (its Figs. 9, 10): one run, levels stepped up.

Section IV-A: "joints are commanded an oscillating pattern similar to the one joints would
perform while walking ... Once the model is walking, the exercising level is consecutively
increased from one to three, resulting in actuator forces of 40 N, 50 N and 60 N." Fig. 10:
"The curves exhibit a relative displacement in the x-axis depending on the actuator force."

A displaced curve needs a compliant walker: a stiff tracker (the Astronaut's mode 1, knee
200 N.m/rad) absorbs the band's few N.m and the curves lie on top of each other. So the
Astronaut walks in its mode 3: the feed-forward torque pattern of the device-off walk (the
human torques of mode 1 with the device off, a Fourier series in ``astronaut.toml``) plus
``compliant_gain`` (0.3) of the PD gains tracking the gait. Microgravity; period 0.987 s
(Winter's gait); blended in over 1 s.

One run: device off for cycles 0-5, then level 1 (40 N) for cycles 6-11, level 2 (50 N) for
12-17, level 3 (60 N) for 18-23; each level starts at a heel strike (phi = 0). Statistics over
the last two cycles of each block (the SMA has heated, 0.5 s time constant, and the gait has
settled after four cycles).

- Shift of the knee curve (ms): the lag that maximises the cross-correlation of the block's
  knee angle against the device-off block's over the same phase (two cycles, 1 ms samples,
  parabolic interpolation between samples); positive = later.
- Peak flexion change (deg): largest knee flexion of the block minus the device-off one.
- Resistance factor: the work per gait cycle that the knee's loads take out of its motion,
  relative to device off: (W_joint + W_device) / W_joint,off, with W_x = integral
  max(0, -tau_x qd[4]) dt per cycle, the work a load does against the knee's motion where it
  opposes it (joint: spring, damper and wall, tau_passive[4] + tau_wall[4]; device: the band,
  tau_device[4]). Why: the paper's levels "were chosen to increase the resistance for
  walking", a property of the device and the leg, not of how the walker controls its
  muscles; work against the motion is what the walker must supply to keep walking; each load
  is counted where it opposes the motion (a muscle pays for work against either, and gets
  nothing back from a spring). Beside it, the walker-side measures: the RMS of the human's
  knee torque tau_human[4] relative to device off (the paper: the astronaut "is impelled to
  apply higher torque to the knee joint") and the human's absolute knee work per cycle
  (integral of |tau_human[4] qd[4]|).

``--fit-torque-pattern`` runs the device-off walk in mode 1 (stiff PD, 6 s), fits 10-harmonic
Fourier series to the human torques of joints 3, 4, 6 over its last two cycles and prints the
``astronaut.toml`` lines (the shipped pattern was made so; a test checks it still fits).

Runs with fmpy's master loop and with libcosimpy from ``scripts/ssp/leg_coupling.ssd``. Writes
to out/leg_walking/: ``fig10.png`` (as the paper's Fig. 10: the knee angle over the gait cycle
for the four conditions, green / blue / red / magenta, with the human knee torque below; the
knee as q4, negative when flexed, as in every leg plot; titled with the ledger's verdicts),
``run.png`` (the whole run over time), ``blocks.csv``, ``timeseries.csv`` (fmpy, every 5 ms),
``fidelity.json`` and ``summary.md``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from stamas import fidelity
from stamas.experiments import leg_cosim as lc

OUT = lc.REPO / "out" / "leg_walking"
# What this experiment writes, relative to out/ (a folder: many files; tests/test_readme_outputs.py
# checks it against this source, docs/setup.md and, for those the tests run, the files written).
WRITES = (
    "leg_walking/blocks.csv",
    "leg_walking/fidelity.json",
    "leg_walking/fig10.png",
    "leg_walking/numbers.json",
    "leg_walking/run.png",
    "leg_walking/summary.md",
    "leg_walking/timeseries.csv",
    "leg_walking/timeseries.viewer.json",
)
PERIOD = 0.987
CYCLES_PER_BLOCK = 6
LEVELS = [(0, "device off"), (1, "40 N"), (2, "50 N"), (3, "60 N")]
LEVEL_FORCE = [40.0, 50.0, 60.0]
PAPER_FACTOR = [2.0, 2.5, 3.0]
COLORS = ["green", "blue", "red", "magenta"]  # as the paper's Fig. 10
HARMONICS = 10
GAIN_STUDY = [0.1, 0.3, 1.0]  # compliant_gain values of the sensitivity runs (60 N)
GAIT_JOINTS = (3, 4, 6)  # hip flexion, knee, ankle flexion


def block_start(b: int, cycles: int = CYCLES_PER_BLOCK) -> float:
    return b * cycles * PERIOD


def scenario(
    cycles: int = CYCLES_PER_BLOCK,
    mode: int = 3,
    levels: list[int] = [0, 1, 2, 3],
    every: int = 1,
    viewer: bool = True,
) -> lc.Scenario:
    """The walking run: ``cycles`` gait cycles per entry of ``levels`` (exercise levels, 0 off),
    the Astronaut in ``mode`` (3 compliant, 1 stiff), every ``every``-th 1 ms sample recorded
    (with the viewer's columns if ``viewer``)."""
    rec = [("leg", f"q[{i}]") for i in (3, 4, 6)] + [("leg", "qd[4]")]
    rec += [("astronaut", f"q_ref[{i}]") for i in (3, 4, 6)]
    rec += [("astronaut", f"tau_human[{i}]") for i in (3, 4, 6)]
    rec += [("leg", f"tau_device[{i}]") for i in (3, 4, 6)]
    rec += [("leg", f"tau_passive[{i}]") for i in (3, 4, 6)]
    rec += [("leg", "tau_wall[4]"), ("leg", "band_force"), ("leg", "band_length"), ("leg", "sma_force")]
    rec += [("ccu", "band_force_command"), ("ccu", "safety_stop")]
    t_end = len(levels) * cycles * PERIOD
    return lc.Scenario(
        t_end=round(t_end, 3),
        h=0.001,
        params={
            "astronaut": {"mode": mode, "period": PERIOD, "ramp_time": 1.0},
            # The gait's heel strike brings the knee to its 2 deg extension limit: the CCU
            # stops on breaks and torques here, not on limit contacts.
            "ccu": {
                **{f"level_force[{k}]": f for k, f in enumerate(LEVEL_FORCE, start=1)},
                "stop_on_limit": False,
            },
        },
        schedule=[(round(block_start(b, cycles), 3), "ccu", "exercise_level", lvl) for b, lvl in enumerate(levels)],
        record=lc.viewer_record(rec) if viewer else rec,
        every=every,
    )


def window(res, t0: float, t1: float):
    t = res["time"]
    return (t >= t0 - 1e-9) & (t < t1 - 1e-9)


def last_cycles(res, b: int, cycles: int = CYCLES_PER_BLOCK, n: int = 2):
    """Mask of the last n cycles of block b."""
    t1 = block_start(b + 1, cycles)
    return window(res, t1 - n * PERIOD, t1)


def lag_ms(x: np.ndarray, y: np.ndarray, dt: float, max_lag: int = 150) -> float:
    """Lag of x against y (ms, positive: x later), cross-correlation peak with parabolic
    interpolation."""
    n = min(len(x), len(y))
    x = x[:n] - x[:n].mean()
    y = y[:n] - y[:n].mean()
    lags = np.arange(-max_lag, max_lag + 1)
    cc = np.array([np.dot(x[max(0, k):n - max(0, -k)], y[max(0, -k):n - max(0, k)]) for k in lags])
    i = int(np.argmax(cc))
    frac = 0.0
    if 0 < i < len(cc) - 1:
        a, b, c = cc[i - 1], cc[i], cc[i + 1]
        den = a - 2 * b + c
        frac = 0.5 * (a - c) / den if den != 0 else 0.0
    return float((lags[i] + frac) * dt * 1000.0)


def falling_crossings(x: np.ndarray, level: float, dt: float) -> np.ndarray:
    """Times (s, from the window's start, linearly interpolated) where x falls through level."""
    k = np.nonzero((x[:-1] >= level) & (x[1:] < level))[0]
    return (k + (x[k] - level) / (x[k] - x[k + 1])) * dt


def crossing_shift_ms(knee: np.ndarray, knee_off: np.ndarray, dt: float, level: float = 30.0) -> float:
    """Mean delay (ms) of the swing's extension through `level` deg of flexion (terminal swing,
    where the band resists the extension) against the device-off curve."""
    a = falling_crossings(knee, level, dt)
    b = falling_crossings(knee_off, level, dt)
    n = min(len(a), len(b))
    return float(np.mean(a[:n] - b[:n]) * 1000.0) if n else float("nan")


def blocks(res, cycles: int = CYCLES_PER_BLOCK, labels=None) -> list[dict]:
    """One row per condition (``labels``: (level, label) of each block, LEVELS by default) over
    its last two cycles: knee range, shift and peak change against the first block, the human's
    and the device's knee torques, the opposing work and the factors against the first block."""
    t = res["time"]
    dt = float(t[1] - t[0])
    off = last_cycles(res, 0, cycles)
    knee_off = -np.degrees(res["leg.q[4]"][off])
    rows = []
    for b, (level, label) in enumerate(labels or LEVELS):
        m = last_cycles(res, b, cycles)
        knee = -np.degrees(res["leg.q[4]"][m])
        ref = -np.degrees(res["astronaut.q_ref[4]"][m])
        tau = res["astronaut.tau_human[4]"][m]
        qd = res["leg.qd[4]"][m]
        tdev = res["leg.tau_device[4]"][m]
        joint = res["leg.tau_passive[4]"][m] + res["leg.tau_wall[4]"][m]
        i_peak = int(np.argmax(knee))
        rows.append(
            {
                "level": level,
                "device": label,
                "knee_min_deg": float(knee.min()),
                "knee_max_deg": float(knee.max()),
                "knee_peak_phase": float(((t[m][i_peak]) / PERIOD) % 1.0),
                "shift_ms": lag_ms(knee, knee_off, dt),
                "extension_shift_ms": crossing_shift_ms(knee, knee_off, dt),
                "tracking_rms_deg": float(np.sqrt(np.mean((knee - ref) ** 2))),
                "tau_knee_rms_Nm": float(np.sqrt(np.mean(tau**2))),
                "tau_knee_peak_Nm": float(np.max(np.abs(tau))),
                "knee_work_abs_J_per_cycle": float(np.sum(np.abs(tau * qd)) * dt / 2.0),
                "tau_device_knee_rms_Nm": float(np.sqrt(np.mean(tdev**2))),
                "tau_device_knee_peak_Nm": float(np.max(np.abs(tdev))),
                # Work per cycle each load takes out of the knee's motion, counted where it opposes
                # the motion: W = integral max(0, -tau qd) dt (two cycles, halved).
                "opp_work_joint_J": float(np.sum(np.maximum(0.0, -joint * qd)) * dt / 2.0),
                "opp_work_device_J": float(np.sum(np.maximum(0.0, -tdev * qd)) * dt / 2.0),
                "band_force_peak_N": float(np.max(res["leg.band_force"][m])),
                "band_force_mean_N": float(np.mean(res["leg.band_force"][m])),
                "moment_arm_cm": float(
                    100.0 * np.sum(np.abs(tdev)) / max(np.sum(res["leg.band_force"][m]), 1e-12)
                ),
            }
        )
    for r in rows:
        r["peak_change_deg"] = r["knee_max_deg"] - rows[0]["knee_max_deg"]
        r["torque_factor"] = r["tau_knee_rms_Nm"] / rows[0]["tau_knee_rms_Nm"]
        r["work_factor"] = r["knee_work_abs_J_per_cycle"] / rows[0]["knee_work_abs_J_per_cycle"]
        r["resistance_factor"] = (r["opp_work_joint_J"] + r["opp_work_device_J"]) / rows[0]["opp_work_joint_J"]
    rows[0]["safety_stop"] = int(np.max(res["ccu.safety_stop"]))
    rows[0]["broken"] = [i for i in range(1, 9) if f"leg.broken[{i}]" in res and np.max(res[f"leg.broken[{i}]"]) > 0]
    return rows


def fit_torque_pattern(res, t0: float, t1: float, harmonics: int = HARMONICS) -> dict[int, np.ndarray]:
    """Least-squares Fourier coefficients [a0, a1, b1, ...] (N.m) of the human torques of the
    gait joints over [t0, t1) (a whole number of periods)."""
    m = window(res, t0, t1)
    t = res["time"][m]
    cols = [np.ones_like(t)]
    for k in range(1, harmonics + 1):
        w = 2 * np.pi * k / PERIOD
        cols += [np.cos(w * t), np.sin(w * t)]
    A = np.column_stack(cols)
    out = {}
    for j in GAIT_JOINTS:
        y = res[f"astronaut.tau_human[{j}]"][m]
        c, *_ = np.linalg.lstsq(A, y, rcond=None)
        out[j] = c
        out[-j] = float(np.sqrt(np.mean((A @ c - y) ** 2)))
    return out


def device_off_stiff_walk() -> dict[str, np.ndarray]:
    """The documented run the torque pattern comes from: mode 1, device off, 6 s (fmpy)."""
    sc = scenario(cycles=6, mode=1, levels=[0], every=1, viewer=False)
    sc.t_end = 6.0
    return lc.run_fmpy(sc)


def torque_pattern_lines(coef: dict[int, np.ndarray]) -> list[str]:
    names = {3: "hip_torque_fourier", 4: "knee_torque_fourier", 6: "ankle_torque_fourier"}
    return [f"{names[j]} = [" + ", ".join(f"{x:.4f}" for x in coef[j]) + "]" for j in GAIT_JOINTS]


def fit_main() -> None:
    res = device_off_stiff_walk()
    coef = fit_torque_pattern(res, 6.0 - 2 * PERIOD, 6.0 - 1e-9)
    for line in torque_pattern_lines(coef):
        print(line)
    print("# fit residual RMS (N.m): " + ", ".join(f"joint {j} {coef[-j]:.3f}" for j in GAIT_JOINTS))


def plot(res, ledger: list[dict], cycles: int = CYCLES_PER_BLOCK) -> None:
    """fig10.png (the paper's Fig. 10, titled with the verdicts of ``ledger``, the rows of
    fidelity.json) and run.png (the whole run over time)."""
    fig, ax = plt.subplots(2, 1, figsize=(11, 9), sharex=True)
    for b, ((_, label), c) in enumerate(zip(LEVELS, COLORS)):
        m = last_cycles(res, b, cycles)
        ph = (res["time"][m] - (block_start(b + 1, cycles) - 2 * PERIOD)) / PERIOD
        ax[0].plot(ph, np.degrees(res["leg.q[4]"][m]), color=c, label=label)
        ax[1].plot(ph, res["astronaut.tau_human[4]"][m], color=c, label=label)
    m = last_cycles(res, 0, cycles)
    ph = (res["time"][m] - (block_start(1, cycles) - 2 * PERIOD)) / PERIOD
    ax[0].plot(ph, np.degrees(res["astronaut.q_ref[4]"][m]), "k:", label="gait pattern (reference)")
    ax[0].set_ylabel(lc.KNEE_AXIS)
    fig.suptitle(
        "Walking with the leg device (paper Fig. 10): knee angle, compliant walker, one run, levels stepped up\n"
        + fidelity.verdict(ledger, ["fig10-shift", "fig10-higher-torque"] + [f"fig10-resistance-{f}N" for f in (40, 50, 60)], 120),
        fontsize=9, x=0.01, ha="left",
    )
    ax[0].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.005, 1.0))
    ax[1].set_ylabel("human knee torque tau_human[4] (N.m)")
    ax[1].set_xlabel("gait cycles (0 = heel strike), last two of each condition")
    fig.tight_layout()
    fidelity.save_figure(fig, OUT / "fig10.png")
    plt.close(fig)

    t = res["time"]
    fig, ax = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    ax[0].plot(t, np.degrees(res["leg.q[4]"]), "C1", lw=0.8, label="knee q4")
    ax[0].plot(t, np.degrees(res["astronaut.q_ref[4]"]), "k:", lw=0.8, label="reference")
    ax[0].set_ylabel(lc.KNEE_AXIS)
    ax[0].legend(fontsize=8, loc="upper left")
    ax[1].plot(t, res["astronaut.tau_human[4]"], "C1", lw=0.8, label="human knee torque")
    ax[1].plot(t, res["leg.tau_device[4]"], "C4", lw=0.8, label="device knee torque")
    ax[1].set_ylabel("torque (N.m)")
    ax[1].legend(fontsize=8, loc="upper left")
    ax[2].plot(t, res["ccu.band_force_command"], "k--", lw=0.8, label="command")
    ax[2].plot(t, res["leg.band_force"], "C5", lw=0.8, label="band force")
    ax[2].set_ylabel("force (N)")
    ax[2].set_xlabel("time (s)")
    ax[2].legend(fontsize=8, loc="upper left")
    for b in range(1, len(LEVELS)):
        for x in ax:
            x.axvline(block_start(b, cycles), color="0.8", lw=0.8)
    fig.tight_layout()
    fig.savefig(OUT / "run.png", dpi=110)
    plt.close(fig)


VISIBLE_SHIFT = 0.01  # of the gait cycle: the smallest displacement read as visible in Fig. 10


def _outcome(id, statement, paper, model, explanation, reading, values) -> dict:
    """An outcome row of docs/fidelity.md, its verdict computed from its values."""
    return fidelity.row(id, statement, paper, model, fidelity.within(values), explanation,
                        kind="outcome", reading=reading, values=values)


def _computation(id, statement, paper, model, explanation) -> dict:
    """A computation row of docs/fidelity.md (no verdict)."""
    return fidelity.row(id, statement, paper, model, None, explanation, kind="computation")


def _shift_row(rows) -> dict:
    """fig10-shift: how far each level's knee curve lies along the time axis from the device-off
    one, against the smallest shift a plot of the gait shows."""
    dev = rows[1:]
    V = fidelity.value
    visible_ms = VISIBLE_SHIFT * PERIOD * 1000.0
    shifts = [r["shift_ms"] for r in dev]
    return _outcome(
        "fig10-shift",
        "Fig. 10: \"the curves exhibit a relative displacement in the x-axis depending on the "
        "actuator force\" (device off, 40, 50, 60 N)",
        "a displacement one can see, growing with the force (no number in the text)",
        "knee curve later by " + " / ".join(f"{x:.1f}" for x in shifts) + f" ms at 40 / 50 / 60 N "
        f"({100 * max(abs(x) for x in shifts) / (PERIOD * 1000):.2f} % of the {PERIOD * 1000:.0f} ms cycle at most)",
        "Cross-correlation lag of the last two cycles of each level against the device-off "
        "cycles, compliant walker (feed-forward device-off torques plus 0.3 of the PD gains). "
        "The band's few N.m at the knee change the curve's shape (computation fig10-peak: the peak flexion "
        "rises by " + " / ".join(f"{r['peak_change_deg']:.1f}" for r in dev) + " deg) but do not move it along "
        "the time axis. Locally, where the band resists the swing's extension, the curve passes 30 deg of "
        "flexion " + " / ".join(f"{r['extension_shift_ms']:.1f}" for r in dev) + " ms later (computation "
        "fig10-shift-swing): part of that change of shape, where the curves also differ in height, not a "
        "displacement of the curves.",
        f"\"A relative displacement in the x-axis\" (time) read as a shift of the whole curve that one can see "
        f"in a plot of the gait: at least {100 * VISIBLE_SHIFT:g} % of the cycle ({visible_ms:.1f} ms; "
        f"{80 * VISIBLE_SHIFT:.1f} mm on a plot of one cycle 8 cm wide) at every level, and \"depending on the actuator force\" as larger "
        "at 60 N than at 40 N. Measured as the lag that best aligns each curve with the device-off one.",
        [V(f"shift at {f:.0f} N", "ms", None, x, visible_ms, None) for f, x in zip(LEVEL_FORCE, shifts)]
        + [V("shift at 60 N minus at 40 N", "ms", None, shifts[-1] - shifts[0], 1e-3, None)],
    )


def _resistance_rows(rows) -> list[dict]:
    """fig10-resistance-<force>N: each level's resistance factor (work against the knee's motion)
    against the paper's factor."""
    out: list[dict] = []
    dev = rows[1:]
    V = fidelity.value
    for r, p, f in zip(dev, PAPER_FACTOR, LEVEL_FORCE):
        out.append(_outcome(
            f"fig10-resistance-{f:.0f}N",
            f"Section IV-A: level {r['level']} ({f:.0f} N) increases the resistance for walking by a factor of {p:g}",
            f"x{p:g}",
            f"x{r['resistance_factor']:.2f} (work against the knee's motion per cycle: device "
            f"{r['opp_work_device_J']:.2f} J + joint {r['opp_work_joint_J']:.2f} J, device off "
            f"{rows[0]['opp_work_joint_J']:.2f} J); human knee torque RMS x{r['torque_factor']:.2f}, "
            f"human knee work x{r['work_factor']:.2f}",
            f"A factor of {p:g} needs the device to take {(p - 1) * rows[0]['opp_work_joint_J']:.2f} J per "
            f"cycle out of the knee's motion; it takes {r['opp_work_device_J']:.2f} J (and the joint "
            f"{r['opp_work_joint_J'] - rows[0]['opp_work_joint_J']:+.2f} J more than device off). "
            f"On the walker's side the band adds {r['tau_device_knee_rms_Nm']:.2f} N.m RMS at the knee (mean band force "
            f"{r['band_force_mean_N']:.1f} N on a mean moment arm of {r['moment_arm_cm']:.1f} cm about "
            f"the knee) against {rows[0]['tau_knee_rms_Nm']:.2f} N.m of device-off human torque RMS; a "
            f"factor of {p:g} needs the human's RMS to rise by {(p - 1) * rows[0]['tau_knee_rms_Nm']:.1f} N.m, "
            f"it rises by {r['tau_knee_rms_Nm'] - rows[0]['tau_knee_rms_Nm']:.2f}"
            + (
                f"; extrapolated linearly at that rise per newton of mean band force, about "
                f"{(p - 1) * rows[0]['tau_knee_rms_Nm'] / ((r['tau_knee_rms_Nm'] - rows[0]['tau_knee_rms_Nm']) / r['band_force_mean_N']):.0f} N "
                "of mean band force would be needed."
                if r["tau_knee_rms_Nm"] > rows[0]["tau_knee_rms_Nm"] and r["band_force_mean_N"] > 1.0
                else "."
            ),
            "\"The resistance for walking\" read as the work per gait cycle that the knee's loads (the joint's "
            "spring, damper and wall, and the device) take out of its motion, over the device-off walk's: a "
            "property of the device and the leg, not of how the walker drives its muscles. Within 10 % of the "
            "paper's factor.",
            [V("resistance factor", "", p, r["resistance_factor"], 0.9 * p, 1.1 * p)],
        ))
    return out


def _higher_torque_row(rows) -> dict:
    """fig10-higher-torque: the human's knee torque RMS must rise from each level to the next."""
    V = fidelity.value
    rms = [r["tau_knee_rms_Nm"] for r in rows]
    return _outcome(
        "fig10-higher-torque",
        "Section IV-A: \"as the exercise level increases the astronaut is impelled to apply "
        "higher torque to the knee joint to reach the same position\"",
        "higher knee torque with the level",
        "human knee torque RMS " + " / ".join(f"{x:.2f}" for x in rms)
        + " N.m, peak " + " / ".join(f"{r['tau_knee_peak_Nm']:.1f}" for r in rows) + " N.m (off, 40, 50, 60 N)",
        "With the compliant walker the knee does not quite reach the same position (computation fig10-peak); "
        "the rise is small: 60 N takes the RMS up by "
        f"{100 * (rms[-1] / rms[0] - 1):.0f} % (the paper's factor 3 would be +200 %, rows fig10-resistance-*).",
        "\"Higher torque\" read as the RMS of the human's knee torque over a gait cycle: it must rise from "
        "each level to the next (device off, 40, 50, 60 N); by how much the paper does not say here.",
        [V(f"RMS rise {a} -> {b}", "N.m", None, rms[k + 1] - rms[k], 1e-3, None)
         for k, (a, b) in enumerate((("off", "40 N"), ("40", "50 N"), ("50", "60 N")))],
    )


def _shift_swing_row(rows) -> dict:
    """fig10-shift-swing: the local delay where the swing extends through 30 deg of flexion."""
    dev = rows[1:]
    return _computation(
        "fig10-shift-swing",
        "Fig. 10: displacement of the knee curve in the x-axis, at the swing's extension",
        "displacement grows with the force (no number in the text)",
        "the swing extends through 30 deg of flexion later by "
        + " / ".join(f"{r['extension_shift_ms']:.1f}" for r in dev) + " ms at 40 / 50 / 60 N",
        "Mean delay of the falling crossings of 30 deg flexion (terminal swing, where the band "
        "resists the extension most) against the device-off cycles: a local delay where the curves also "
        "differ in height (fig10-peak), not a displacement of the whole curve (outcome fig10-shift).",
    )


def _stiff_walker_row(stiff_rows) -> dict:
    """fig10-stiff-walker: the same run with the stiff PD walker, for comparison."""
    sd = stiff_rows[1:]
    return _computation(
        "fig10-stiff-walker",
        "Fig. 10 with a stiff walker: does the commanded walking pattern let the device move the leg?",
        "displaced curves",
        "stiff PD walker (Astronaut mode 1, knee 200 N.m/rad), same run: shift "
        + " / ".join(f"{r['shift_ms']:.1f}" for r in sd) + " ms (correlation), "
        + " / ".join(f"{r['extension_shift_ms']:.1f}" for r in sd) + " ms (swing), peak flexion "
        + " / ".join(f"{r['peak_change_deg']:+.1f}" for r in sd) + " deg, human torque RMS x"
        + " / x".join(f"{r['torque_factor']:.2f}" for r in sd),
        "The stiff tracker absorbs the band's few N.m in its torque, so the angle barely moves; "
        "the compliant walker (outcome fig10-shift) lets the band move the knee more. The paper does not "
        "say how its pattern was commanded.",
    )


def _peak_row(rows) -> dict:
    """fig10-peak: the change of the knee's peak flexion with the force."""
    dev = rows[1:]
    return _computation(
        "fig10-peak",
        "Fig. 10: knee angle while walking with the device (peak flexion)",
        "curves differ with the force (no number in the text)",
        f"peak flexion {rows[0]['knee_max_deg']:.1f} deg off, "
        + " / ".join(f"{r['peak_change_deg']:+.1f}" for r in dev) + " deg at 40 / 50 / 60 N",
        "The band's knee torque (peak " + " / ".join(f"{r['tau_device_knee_peak_Nm']:.1f}" for r in dev)
        + " N.m) pulls the knee into flexion while the compliant tracker lets it: a change of height, "
        "not of time.",
    )


def _resistance_law_row(rows) -> dict:
    """fig10-resistance-law: the paper's factors against a resistance linear in the force."""
    dev = rows[1:]
    lin = [1 + (f / LEVEL_FORCE[0]) * (PAPER_FACTOR[0] - 1) for f in LEVEL_FORCE]
    return _computation(
        "fig10-resistance-law",
        "Section IV-A: factors 2, 2.5, 3 for 40, 50, 60 N",
        "2 : 2.5 : 3 = 40 : 50 : 60",
        "model factors " + " / ".join(f"{r['resistance_factor']:.2f}" for r in dev)
        + " (device work per cycle " + " / ".join(f"{r['opp_work_device_J']:.2f}" for r in dev) + " J)",
        "The paper's factors are the forces over 20 N. If the resistance were the device-off "
        "resistance R0 plus a part proportional to the force, a factor of 2 at 40 N would give "
        + " / ".join(f"{x:.2f}" for x in lin)
        + " at 40 / 50 / 60 N; 2.5 and 3 need the resistance proportional to the force alone, "
        "i.e. the device-off walk counted as a 20 N band.",
    )


def _stances_row(rows, fit_rms, off_match) -> dict:
    """fig9-stances: the gait pattern walked and how well the torque pattern reproduces it."""
    return _computation(
        "fig9-stances",
        "Fig. 9: three stances while walking (\"an oscillating pattern similar to the one joints "
        "would perform while walking\")",
        "walking pattern (no numbers)",
        f"Winter's gait (period {PERIOD} s): knee flexion {rows[0]['knee_min_deg']:.1f} .. "
        f"{rows[0]['knee_max_deg']:.1f} deg device off, tracking RMS {rows[0]['tracking_rms_deg']:.2f} deg",
        "The pattern is ours (a Fourier fit to Winter (2009) Appendix A, physics.md), so reaching it is not "
        "a result of the paper's; the feed-forward torque pattern "
        f"(fit residual RMS hip / knee / ankle {fit_rms[0]:.2f} / {fit_rms[1]:.2f} / {fit_rms[2]:.2f} N.m) "
        f"reproduces the stiff walker's device-off knee curve to {off_match:.2f} deg RMS.",
    )


def _masters_row(qdiff) -> dict:
    """fig10-masters: the largest knee-angle difference between fmpy's loop and libcosim."""
    return _computation(
        "fig10-masters",
        "Co-simulation: fmpy master loop and libcosimpy (SSP) give the same run",
        "n/a (Simulink)",
        f"largest knee-angle difference {qdiff:.2g} rad",
        "Both masters delay every connection by one 1 ms communication step.",
    )


def fidelity_rows(rows, fit_rms, off_match, qdiff, stiff_rows=None) -> list[dict]:
    """The rows of docs/fidelity.md: outcomes (judged on their values), computations."""
    out = [_shift_row(rows), *_resistance_rows(rows), _higher_torque_row(rows), _shift_swing_row(rows)]
    if stiff_rows:
        out.append(_stiff_walker_row(stiff_rows))
    return out + [_peak_row(rows), _resistance_law_row(rows), _stances_row(rows, fit_rms, off_match), _masters_row(qdiff)]


def _masters_difference(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> tuple[float, int]:
    """The largest knee-angle difference (rad) between two runs over their common samples, and
    how many samples they share."""
    ta, tb = np.round(a["time"], 9), np.round(b["time"], 9)
    common = np.intersect1d(ta, tb)
    ia, ib = np.searchsorted(ta, common), np.searchsorted(tb, common)
    return float(np.max(np.abs(a["leg.q[4]"][ia] - b["leg.q[4]"][ib]))), len(common)


def _torque_pattern_check(a: dict[str, np.ndarray], cycles: int) -> tuple[list[float], float, float]:
    """The torque pattern's source run (the stiff walker, device off): its fit residual RMS per
    gait joint (N.m), how far the compliant walker's device-off knee curve in ``a`` lies from its
    knee curve (deg RMS), and its knee torque RMS (N.m)."""
    stiff = device_off_stiff_walk()
    coef = fit_torque_pattern(stiff, 6.0 - 2 * PERIOD, 6.0 - 1e-9)
    fit_rms = [coef[-j] for j in GAIT_JOINTS]
    # Both windows start at a heel strike: cycles 4 and 5 of each run.
    ms = window(stiff, 4 * PERIOD, 6 * PERIOD)
    m0 = last_cycles(a, 0, cycles)
    k_stiff = -np.degrees(stiff["leg.q[4]"][ms])
    k_comp = -np.degrees(a["leg.q[4]"][m0])
    n = min(len(k_stiff), len(k_comp))
    off_match = float(np.sqrt(np.mean((k_stiff[:n] - k_comp[:n]) ** 2)))
    stiff_tau_rms = float(np.sqrt(np.mean(stiff["astronaut.tau_human[4]"][ms] ** 2)))
    return fit_rms, off_match, stiff_tau_rms


def _gain_study(cycles: int) -> list[dict]:
    """How the 60 N result depends on compliant_gain: device off, then 60 N, one fmpy run per
    value of GAIN_STUDY."""
    gain_rows = []
    for gain in GAIN_STUDY:
        sc_g = scenario(cycles=cycles, levels=[0, 3], viewer=False)
        sc_g.params["astronaut"]["compliant_gain"] = gain
        bg = blocks(lc.run_fmpy(sc_g), cycles, labels=[LEVELS[0], LEVELS[3]])
        gain_rows.append({"gain": gain, **{k: bg[1][k] for k in (
            "shift_ms", "extension_shift_ms", "peak_change_deg", "torque_factor", "resistance_factor")}})
    return gain_rows


def _write_blocks(rows: list[dict]) -> None:
    """blocks.csv: one row per condition (floats to 4 decimals, commas in text dropped)."""
    keys = list(rows[0])
    with open(OUT / "blocks.csv", "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[k]:.4f}" if isinstance(r.get(k), float) else str(r.get(k, "")).replace(",", " ") for k in keys) + "\n")


def _write_timeseries(a: dict[str, np.ndarray]) -> None:
    """timeseries.csv (the fmpy run, every 5th sample: 5 ms) and the viewer's settings for it."""
    five = {k: v[::5] for k, v in a.items()}
    lc.write_csv(OUT / "timeseries.csv", five)
    # the viewer page opens its plot strip on the knee (Fig. 10's curves)
    (OUT / "timeseries.viewer.json").write_text('{"main_joint": 4}\n')


def _compliant_lines(rows: list[dict], cycles: int) -> list[str]:
    """summary.md's head: the run, and the compliant walker's table, condition by condition."""
    lines = [
        "# Walking with the leg device as the paper ran it (Figs. 9, 10)",
        "",
        f"Microgravity; one run of {len(LEVELS) * cycles} gait cycles (period {PERIOD} s): device off, "
        f"then 40, 50, 60 N, {cycles} cycles each, each level switched on at a heel strike. "
        "The Astronaut walks compliantly (mode 3): the device-off torque pattern as feed-forward plus "
        "0.3 of the PD gains (knee 60 N.m/rad). Statistics over the last two cycles of each level.",
        "",
        "| device | knee flexion min..max (deg) | peak change (deg) | shift vs off, correlation / swing (ms) | human knee torque RMS / peak (N.m) | "
        "human torque factor | human work factor | resistance factor (opposing work) | device knee torque RMS (N.m) | peak band force (N) | paper factor |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r, p in zip(rows, [1.0] + PAPER_FACTOR):
        lines.append(
            f"| {r['device']} | {r['knee_min_deg']:.1f}..{r['knee_max_deg']:.1f} | {r['peak_change_deg']:+.1f} | "
            f"{r['shift_ms']:.1f} / {r['extension_shift_ms']:.1f} | {r['tau_knee_rms_Nm']:.2f} / {r['tau_knee_peak_Nm']:.1f} | "
            f"x{r['torque_factor']:.2f} | x{r['work_factor']:.2f} | x{r['resistance_factor']:.2f} | "
            f"{r['tau_device_knee_rms_Nm']:.2f} | "
            f"{r['band_force_peak_N']:.1f} | x{p:g} |"
        )
    return lines


def _stiff_lines(stiff_rows: list[dict]) -> list[str]:
    """summary.md's table of the same run with the stiff walker."""
    return [
        "",
        "The same run with the stiff walker (mode 1, knee kp 200 N.m/rad):",
        "",
        "| device | peak change (deg) | shift, correlation / swing (ms) | human knee torque RMS (N.m) | human torque factor | resistance factor (opposing work) |",
        "|---|---|---|---|---|---|",
    ] + [
        f"| {r['device']} | {r['peak_change_deg']:+.1f} | {r['shift_ms']:.1f} / {r['extension_shift_ms']:.1f} | "
        f"{r['tau_knee_rms_Nm']:.2f} | x{r['torque_factor']:.2f} | x{r['resistance_factor']:.2f} |"
        for r in stiff_rows
    ]


def _gain_lines(gain_rows: list[dict]) -> list[str]:
    """summary.md's table of the compliant_gain study."""
    return [
        "",
        "60 N against device off for other compliant_gain values (separate runs, same schedule):",
        "",
        "| compliant_gain | peak change (deg) | shift, correlation / swing (ms) | human torque factor | resistance factor (opposing work) |",
        "|---|---|---|---|---|",
    ] + [
        f"| {g['gain']:g} | {g['peak_change_deg']:+.1f} | {g['shift_ms']:.1f} / {g['extension_shift_ms']:.1f} | "
        f"x{g['torque_factor']:.2f} | x{g['resistance_factor']:.2f} |"
        for g in gain_rows
    ]


def _closing_lines(rows: list[dict], pattern: tuple[list[float], float, float], qdiff: float, n_common: int,
                   masters: bool) -> list[str]:
    """summary.md's end: the torque pattern's fit, the CCU's safety stop, the two masters, the files."""
    fit_rms, off_match, stiff_tau_rms = pattern
    return [
        "",
        f"Torque pattern: fit to the stiff walker's device-off human torques (residual RMS hip / knee / "
        f"ankle {fit_rms[0]:.2f} / {fit_rms[1]:.2f} / {fit_rms[2]:.2f} N.m); the compliant walker's device-off knee "
        f"curve differs from the stiff walker's by {off_match:.2f} deg RMS. The stiff walker's device-off knee "
        f"torque RMS: {stiff_tau_rms:.2f} N.m.",
        "",
        f"CCU safety stop: {'yes' if rows[0]['safety_stop'] else 'no'}; broken joints: "
        f"{rows[0]['broken'] or 'none'}. "
        + (f"fmpy vs libcosim: largest knee-angle difference {qdiff:.3g} rad over {n_common} samples."
           if masters else "libcosim not run (short version)."),
        "",
        "Every comparison with the paper: `fidelity.json` (folded into docs/fidelity.md).",
        "",
        "Files: `fig10.png`, `run.png`, `blocks.csv`, `timeseries.csv` (every 5 ms), `numbers.json`, `fidelity.json`.",
    ]


def main(out: Path | None = None, cycles: int = CYCLES_PER_BLOCK, masters: bool = True) -> None:
    """The experiment; ``cycles = 2, masters = False`` is the tests' short version (fmpy only)."""
    global OUT
    OUT = out or OUT
    OUT.mkdir(parents=True, exist_ok=True)
    sc = scenario(cycles=cycles)
    a = lc.run_fmpy(sc)
    b = lc.run_libcosim(sc) if masters else a
    qdiff, n_common = _masters_difference(a, b)
    rows = blocks(a, cycles)
    pattern = _torque_pattern_check(a, cycles)
    fit_rms, off_match, stiff_tau_rms = pattern
    # The same run with the stiff walker (mode 1), for comparison (fmpy only).
    stiff_rows = blocks(lc.run_fmpy(scenario(cycles=cycles, mode=1, viewer=False)), cycles)
    gain_rows = _gain_study(cycles)

    ledger = fidelity_rows(rows, fit_rms, off_match, qdiff if masters else float("nan"), stiff_rows)
    fidelity.write(OUT, "leg_walking", "Fig. 10", ledger)
    plot(a, ledger, cycles)
    _write_blocks(rows)
    (OUT / "numbers.json").write_text(
        json.dumps({"blocks": rows, "stiff_blocks": stiff_rows, "gain_study": gain_rows, "fit_rms_Nm": fit_rms, "off_match_deg": off_match,
                    "stiff_off_tau_knee_rms_Nm": stiff_tau_rms, "masters_max_diff_rad": qdiff}, indent=1)
    )
    _write_timeseries(a)

    lines = (_compliant_lines(rows, cycles) + _stiff_lines(stiff_rows) + _gain_lines(gain_rows)
             + _closing_lines(rows, pattern, qdiff, n_common, masters))
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if "--fit-torque-pattern" in sys.argv[1:]:
        fit_main()
    else:
        main()
