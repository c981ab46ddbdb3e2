"""Leg extension as the paper ran it (its Figs. 7 and 8): Leg.fmu + LegCCU.fmu + Astronaut.fmu.

Section IV-A: earth gravity (the astronaut stands, the leg hangs along -y), 50 N.m on hip
flexion (joint 3) until steady state; the device is turned on at level 1 (40 N); "the human
applied torques go from 0 to 14 Nm" at the knee ("as the human increases the knee joint torque,
the angle increases and the device applies a higher compression force"); then the commanded
force goes to 60 N and 80 N ("the device applies a higher torque on the knee joint producing
an angle decrease"); finally the device is turned off and the SMA actuators cool down.

Our schedule (the paper gives the order, not the times):

- 0-30 s: hip torque ramped in over 3 s (a 50 N.m step overshoots into the 120 deg wall with
  6 % damping), the leg settles: the steady state;
- 30 s: level 1 (40 N). 32-44 s: the human knee torque ramps linearly 0 -> 14 N.m (extension,
  +q4). It starts once the SMA has heated (the wire model's force reaches 99 % of the 40 N
  command 1.0 s after switch-on), is
  linear because the paper gives only its end points, and is slow (12 s, against the leg's
  natural periods of about 1-2 s) so that the knee follows it quasi-statically; then held;
- 50 s: level 2 (60 N); 60 s: level 3 (80 N); 70 s: off; 95 s: end (the cooling tail).

The joint stiffnesses are the paper's seven on joints 1-7 (Leg.fmu's defaults) and
TOE_STIFFNESS (15 N.m/rad, inside the paper's 9.5-15) on the toe, whatever Leg.fmu's own toe
default is. The springs' rest is 0 on every joint and the paper's relaxed pose [0, 0, 0, 0, 0, 0, -18, 0]
deg is only the start pose: the paper's steady state has 0 on joints 5 and 7, which a spring
resting at -18 deg on joint 7 could not give (no torque acts there).

The steady state before the device differs from the paper's [0, 0, 47, -38, 0, -27, 0, 0] deg.
The script computes, with the model's own gravity torques g(q) (the gradient of Leg.fmu's
potential energy E_pot with springs and walls off, by central differences), the joint
stiffnesses that would hold the paper's pose, k_i = (tau_i - g_i(q*)) / (q*_i - rest_i), and
checks them by a run with those stiffnesses (a computation, not an outcome). Fig. 7's force
shares are read off Leg.fmu at the paper's steady pose with the knee moved (``fig7_study``).
Every outcome row carries the values it is judged on; its verdict is computed from them.

Runs with fmpy's master loop and with libcosimpy from ``scripts/ssp/leg_coupling.ssd``. Writes
to out/leg_extension/: ``fig8.png`` (as the paper's Fig. 8: torques on top, joint angles
below, over time, the paper's steady state marked), ``band.png`` (as its Fig. 7: band force over
command against the leg's extension, the paper's two poses marked), each titled with the
ledger's verdicts, ``timeseries.csv`` (fmpy, every 10 ms),
``phases.csv``, ``fidelity.json`` and ``summary.md``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path


import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from stamas import fidelity
from stamas.experiments import leg_cosim as lc
from stamas.masters.fmpy_driver import Slave
from stamas.sweeplib.names import LEG_JOINT_LABELS

OUT = lc.REPO / "out" / "leg_extension"
# What this experiment writes, relative to out/ (a folder: many files; tests/test_readme_outputs.py
# checks it against this source, docs/setup.md and, for those the tests run, the files written).
WRITES = (
    "leg_extension/band.png",
    "leg_extension/fidelity.json",
    "leg_extension/fig8.png",
    "leg_extension/numbers.json",
    "leg_extension/phases.csv",
    "leg_extension/summary.md",
    "leg_extension/timeseries.csv",
    "leg_extension/timeseries.viewer.json",
)
PAPER = [0, 0, 47, -38, 0, -27, 0, 0]  # steady state under 50 N.m at the hip (deg)
PAPER_STIFFNESS = [15.0, 15.0, 15.0, 9.5, 11.0, 15.0, 15.0]  # section IV-A (N.m/rad)
RELAXED = [0, 0, 0, 0, 0, 0, -18, 0]  # deg
HIP_TORQUE = 50.0
KNEE_TORQUE = 14.0
LEVEL_FORCE = [40.0, 60.0, 80.0]
# The toe spring of this experiment (N.m/rad). Section IV-A lists seven stiffnesses for eight
# joints, all within 9.5-15 N.m/rad; the toe (joint 8, 0.2166 kg, the OpenSim gait2392 toes)
# gets 15, the value of its neighbours (ankle joints 6, 7), so that it is inside the paper's
# range whatever Leg.fmu's own default for it is.
TOE_STIFFNESS = 15.0
# Fig. 7's "50 % of the full extension" is read on the paper's steady pose with the knee moved
# (hip 47 deg, ankle -27 deg), the knee half way through its range of motion; "almost fully
# extended" at the run's straightest pose, with the share at the knee 5 deg short of straight
# on the paper's pose given beside it.
FIG7_ALMOST_STRAIGHT_DEG = -5.0


@dataclass(frozen=True)
class Timing:
    """The run's schedule (s)."""

    t_steady: float = 30.0  # end of the steady-state phase; level 1 from here
    knee_ramp: tuple[float, float] = (32.0, 12.0)  # start, duration of the knee-torque ramp
    phases: tuple[tuple[float, int], ...] = ((30.0, 1), (50.0, 2), (60.0, 3), (70.0, 0))
    t_end: float = 95.0
    hip_ramp: float = 3.0


FULL = Timing()
# A short version for the tests: the same sequence, compressed (not settled).
QUICK = Timing(
    t_steady=4.0, knee_ramp=(4.5, 1.5), phases=((4.0, 1), (6.5, 2), (7.5, 3), (8.5, 0)), t_end=10.0, hip_ramp=1.0
)
T_STEADY = FULL.t_steady
KNEE_RAMP = FULL.knee_ramp
PHASES = list(FULL.phases)
T_END = FULL.t_end
NAMES = list(LEG_JOINT_LABELS)


def run_stiffness(stiffness: list[float] | None = None) -> list[float]:
    """The joint stiffnesses of the run: Leg.fmu's defaults (the paper's seven values on joints
    1-7) and TOE_STIFFNESS on the toe, unless a full list is given."""
    if stiffness is not None:
        return list(stiffness)
    return lc_default_stiffness()[:7] + [TOE_STIFFNESS]


def leg_params(stiffness: list[float] | None = None) -> dict[str, float]:
    p = {"gravity[2]": -9.81}
    for i in range(1, 9):
        p[f"q_relaxed[{i}]"] = 0.0
        p[f"q_start[{i}]"] = math.radians(RELAXED[i - 1])
    for i, k in enumerate(run_stiffness(stiffness), start=1):
        p[f"stiffness[{i}]"] = k
    return p


def scenario(
    t_end: float = T_END,
    every: int = 10,
    knee_ramp: tuple[float, float] = KNEE_RAMP,
    phases: list[tuple[float, int]] = PHASES,
    stiffness: list[float] | None = None,
    hip_ramp: float = FULL.hip_ramp,
) -> lc.Scenario:
    """The extension run (leg_params: earth gravity, springs resting at 0, the stiffnesses of
    run_stiffness(``stiffness``)): the hip torque ramped in over ``hip_ramp`` s, the knee torque
    ramp ``knee_ramp`` (start, duration; s), the exercise levels at ``phases`` ((time, level),
    those before ``t_end``), every ``every``-th 1 ms sample recorded."""
    rec = []
    for i in range(1, 9):
        rec += [("leg", f"q[{i}]"), ("leg", f"tau_device[{i}]"), ("leg", f"tau_passive[{i}]")]
        rec += [("leg", f"tau_wall[{i}]"), ("astronaut", f"tau_human[{i}]")]
    rec += [
        ("leg", "band_length"),
        ("leg", "band_extension"),
        ("leg", "band_force"),
        ("leg", "sma_force"),
        ("ccu", "band_force_command"),
        ("ccu", "safety_stop"),
        ("leg", "E_kin"),
    ]
    return lc.Scenario(
        t_end=t_end,
        h=0.001,
        params={
            "leg": leg_params(stiffness),
            # The astronaut holds hip ab/adduction and rotation (fmu-leg/README: the planar
            # pose is a saddle of gravity for those two joints once the hip flexes).
            "astronaut": {
                "mode": 2,
                "ramp_time": hip_ramp,
                "tau_constant[3]": HIP_TORQUE,
                "tau_ramp[4]": KNEE_TORQUE,
                "tau_ramp_start": knee_ramp[0],
                "tau_ramp_duration": knee_ramp[1],
                "hold_kp[1]": 200.0,
                "hold_kd[1]": 10.0,
                "hold_kp[2]": 200.0,
                "hold_kd[2]": 10.0,
            },
            # The human's knee torque straightens the knee to its 2 deg extension limit: the
            # CCU's stop on limit contacts would end the exercise there, while the paper's run
            # goes on to 60 and 80 N. It still stops on breaks and device torques.
            "ccu": {
                **{f"level_force[{k}]": f for k, f in enumerate(LEVEL_FORCE, start=1)},
                "stop_on_limit": False,
            },
        },
        schedule=[(t, "ccu", "exercise_level", lvl) for t, lvl in phases if t < t_end],
        record=lc.viewer_record(rec),
        every=every,
    )


# --- The model's gravity torques, through Leg.fmu ------------------------------------------


class StaticLeg:
    """Leg.fmu alone, for static quantities: ``E_pot`` at a pose with the joint springs, the
    walls and the EAP band's elasticity off is the gravity potential, and its gradient is the
    gravity torque vector g(q) of the paper's equation (1). (The EAP band is slack at 0 V
    whenever the knee is flexed, so it plays no part at the poses of this experiment.)"""

    def __init__(self, dist: Path = lc.DIST):
        self.slave = Slave(dist / "Leg.fmu", "static")
        self.md, self.fmu = self.slave.md, self.slave.fmu
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.first = True

    def close(self) -> None:
        self.slave.close()

    def evaluate(self, q: np.ndarray, names: list[str], gravity: float = -9.81) -> list[float]:
        """Outputs `names` after initialization at pose q (springs, walls and the EAP band's
        elasticity off)."""
        f = self.fmu
        if not self.first:
            f.reset()
        self.first = False
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setBoolean([self.vr["limits_enabled"]], [False])
        keys = ["gravity[2]"] + [f"stiffness[{i}]" for i in range(1, 9)]
        keys += [f"q_start[{i}]" for i in range(1, 9)]
        vals = [gravity] + [0.0] * 8 + [float(x) for x in q]
        if "eapb.stiffness" in self.vr:
            keys.append("eapb.stiffness")
            vals.append(0.0)
        f.setReal([self.vr[n] for n in keys], vals)
        f.exitInitializationMode()
        return [float(x) for x in f.getReal([self.vr[n] for n in names])]

    def potential(self, q: np.ndarray, gravity: float = -9.81) -> float:
        return self.evaluate(q, ["E_pot"], gravity)[0]

    def force_ratio(self, q: np.ndarray) -> float:
        """Band force over the SMA force at pose q: the band's extension clamped to [0, 1] (the
        band law of Leg.fmu, checked in every sample of the run: row fig7-band-law)."""
        return float(np.clip(self.evaluate(q, ["band_extension"])[0], 0.0, 1.0))

    def gravity_torques(self, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
        """g(q) = dE_pot/dq by central differences (N.m)."""
        g = np.zeros(8)
        for i in range(8):
            d = np.zeros(8)
            d[i] = eps
            g[i] = (self.potential(q + d) - self.potential(q - d)) / (2 * eps)
        return g


def required_stiffness(g: np.ndarray, q_star: np.ndarray, tau: np.ndarray, rest: np.ndarray):
    """Stiffness k_i that holds q* at rest: tau_i - k_i (q*_i - rest_i) = g_i(q*), for every
    joint with q*_i != rest_i (None elsewhere)."""
    k = []
    for i in range(8):
        dq = q_star[i] - rest[i]
        k.append(None if abs(dq) < 1e-12 else float((tau[i] - g[i]) / dq))
    return k


def window_mean(res, name, t0, t1):
    t = res["time"]
    m = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    return float(np.mean(res[name][m]))


def at(res, name, t):
    return float(np.interp(t, res["time"], res[name]))


def analyse(a: dict[str, np.ndarray], tm: Timing = FULL) -> dict:
    """Numbers of one run (from fmpy's result)."""
    deg = np.degrees
    r = {}
    T_STEADY, KNEE_RAMP, PHASES, T_END = tm.t_steady, tm.knee_ramp, list(tm.phases), tm.t_end
    r["steady"] = [float(deg(window_mean(a, f"leg.q[{i}]", T_STEADY - 1.0, T_STEADY))) for i in range(1, 9)]
    ramp0 = KNEE_RAMP[0]
    r["knee_ramp"] = {
        "knee_before_deg": float(deg(window_mean(a, "leg.q[4]", ramp0 - 1.0, ramp0))),
        "knee_after_deg": float(deg(window_mean(a, "leg.q[4]", PHASES[1][0] - 1.0, PHASES[1][0]))),
        "band_force_before_N": window_mean(a, "leg.band_force", ramp0 - 1.0, ramp0),
        "band_force_after_N": window_mean(a, "leg.band_force", PHASES[1][0] - 1.0, PHASES[1][0]),
        "ext_before": window_mean(a, "leg.band_extension", ramp0 - 1.0, ramp0),
        "ext_after": window_mean(a, "leg.band_extension", PHASES[1][0] - 1.0, PHASES[1][0]),
        "tau_dev_knee_before": window_mean(a, "leg.tau_device[4]", ramp0 - 1.0, ramp0),
        "tau_dev_knee_after": window_mean(a, "leg.tau_device[4]", PHASES[1][0] - 1.0, PHASES[1][0]),
        "tau_human_knee_max": float(np.max(a["astronaut.tau_human[4]"])),
    }
    # Where the knee first comes within 1 deg of its extension limit during the ramp.
    t = a["time"]
    near = np.nonzero((t >= ramp0) & (np.degrees(a["leg.q[4]"]) >= 1.0))[0]
    r["knee_ramp"]["straight_at_s"] = float(t[near[0]]) if len(near) else None
    r["knee_ramp"]["straight_at_Nm"] = float(a["astronaut.tau_human[4]"][near[0]]) if len(near) else None
    # Each level's numbers over the last second before the next phase starts.
    lv = []
    for t1, f in zip([p[0] for p in PHASES[1:]], LEVEL_FORCE):
        lv.append(
            {
                "command_N": f,
                "q_deg": [float(deg(window_mean(a, f"leg.q[{i}]", t1 - 1.0, t1))) for i in range(1, 9)],
                "band_force_N": window_mean(a, "leg.band_force", t1 - 1.0, t1),
                "sma_force_N": window_mean(a, "leg.sma_force", t1 - 1.0, t1),
                "extension": window_mean(a, "leg.band_extension", t1 - 1.0, t1),
                "tau_dev_knee": window_mean(a, "leg.tau_device[4]", t1 - 1.0, t1),
                "tau_dev_hip": window_mean(a, "leg.tau_device[3]", t1 - 1.0, t1),
                "tau_wall_knee": window_mean(a, "leg.tau_wall[4]", t1 - 1.0, t1),
            }
        )
    r["levels"] = lv
    # Cooling: SMA force after switch-off.
    t_off = PHASES[-1][0]
    t = a["time"]
    sma = a["leg.sma_force"]
    f_off = at(a, "leg.sma_force", t_off)
    after = t >= t_off
    below = np.nonzero(after & (sma <= 0.1 * f_off))[0]
    half = np.nonzero(after & (sma <= 0.5 * f_off))[0]
    r["cooling"] = {
        "sma_at_off_N": f_off,
        "t_half_s": float(t[half[0]] - t_off) if len(half) else None,
        "t_10pct_s": float(t[below[0]] - t_off) if len(below) else None,
        "q_end_deg": [float(deg(window_mean(a, f"leg.q[{i}]", T_END - 1.0, T_END))) for i in range(1, 9)],
        "sma_end_N": float(sma[-1]),
    }
    # Fig. 7: band force / SMA force against the band's extension (the SMA force is a state,
    # so the relation holds at every sample where it is not negligible).
    steady_sma = a["leg.sma_force"] > 1.0
    if steady_sma.any():
        ratio = a["leg.band_force"][steady_sma] / a["leg.sma_force"][steady_sma]
        ext = a["leg.band_extension"][steady_sma]
        r["fig7"] = {
            "ext_min": float(np.min(ext)),
            "ext_max": float(np.max(ext)),
            "ratio_minus_ext_max": float(np.max(np.abs(ratio - np.clip(ext, 0, 1)))),
        }
    r["safety_stop"] = int(np.max(a["ccu.safety_stop"]))
    r["max_band_force_N"] = float(np.max(a["leg.band_force"]))
    r["broken"] = [int(np.max(a[f"leg.broken[{i}]"])) for i in range(1, 9)]
    return r


# The paper's steady-state values marked on fig8.png: (joint, what of row fig8-steady-state).
FIG8_MARKS = ((3, "hip flexion q3"), (4, "knee q4"), (6, "ankle flexion q6"))


def plot(a: dict[str, np.ndarray], rows: list[dict], r: dict, fig7: dict | None, tm: Timing = FULL) -> None:
    """fig8.png (the paper's Fig. 8: torques above, joint angles below, over time, with the
    paper's steady state marked) and band.png (its Fig. 7: the band's force over the command
    against the leg's extension, with the paper's two poses marked); each title says whether
    the ledger's outcomes for that figure agree, from ``rows``; ``r`` is :func:`analyse`'s."""
    T_STEADY, KNEE_RAMP, PHASES = tm.t_steady, tm.knee_ramp, list(tm.phases)
    t = a["time"]
    fig, ax = plt.subplots(2, 1, figsize=(12, 8.5), sharex=True)
    ax[0].plot(t, a["astronaut.tau_human[3]"], "C0", label="human, hip flexion (q3)")
    ax[0].plot(t, a["astronaut.tau_human[4]"], "C1", label="human, knee (q4)")
    ax[0].plot(t, a["leg.tau_device[3]"], "C0--", label="device, hip flexion")
    ax[0].plot(t, a["leg.tau_device[4]"], "C1--", label="device, knee")
    ax[0].plot(t, a["leg.tau_device[6]"], "C2--", label="device, ankle flexion")
    ax[0].set_ylabel("torque (N.m)")
    fig.suptitle(
        "Leg extension (paper Fig. 8): 50 N.m hip, knee torque 0 -> 14 N.m, device 40 / 60 / 80 N, off\n"
        + fidelity.verdict(rows, ["fig8-steady-state", "fig8-knee-ramp", "fig8-levels", "fig8-cooling"], 130),
        fontsize=9, x=0.01, ha="left",
    )
    # Legends outside the axes: nothing of the curves (the hip-torque rise) under them.
    ax[0].legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=8)
    for i, c in ((3, "C0"), (4, "C1"), (6, "C2"), (7, "C3")):
        label = f"q4 knee ({lc.KNEE_SIGN})" if i == 4 else f"q{i} {NAMES[i - 1]}"
        ax[1].plot(t, np.degrees(a[f"leg.q[{i}]"]), c, label=label)
    # The paper's steady state, at the end of the steady phase, from the ledger's row.
    for i, what in FIG8_MARKS:
        v = fidelity.outcome_value(rows, "fig8-steady-state", what)
        c = {3: "C0", 4: "C1", 6: "C2"}[i]
        t_mark = T_STEADY - 0.05 * (T_STEADY - t[0])
        ax[1].plot([t_mark], [v["paper"]], "D", color=c, mec="k", ms=7, zorder=5)
        ax[1].annotate(f"paper {v['paper']:g}", (t_mark, v["paper"]), xytext=(-6, 0), textcoords="offset points",
                       ha="right", va="center", fontsize=8, color=c)
    ax[1].plot([], [], "D", color="0.6", mec="k", label="the paper's steady state")
    ax[1].set_ylabel(f"joint angle (deg)\nknee q4 {lc.KNEE_SIGN}")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=8)
    # The schedule: the knee ramp shaded, the level changes as lines named above the axes.
    for x in ax:
        x.axvspan(KNEE_RAMP[0], KNEE_RAMP[0] + KNEE_RAMP[1], color="C1", alpha=0.07, lw=0, zorder=0)
    marks = [(T_STEADY, "40 N")] + [(tp, f"{LEVEL_FORCE[lvl - 1]:.0f} N" if lvl else "off") for tp, lvl in PHASES[1:]]
    for tp, lab in marks:
        for x in ax:
            x.axvline(tp, color="0.75", lw=0.8, zorder=0)
        ax[0].annotate(lab, (tp, 1.01), xycoords=("data", "axes fraction"), fontsize=8, ha="center", va="bottom")
    ax[0].annotate(f"knee torque 0 -> {KNEE_TORQUE:g} N.m", (KNEE_RAMP[0] + KNEE_RAMP[1] / 2, 0.62),
                   xycoords=("data", "axes fraction"), fontsize=8, ha="center", va="top", color="C1")
    fig.tight_layout()
    fidelity.save_figure(fig, OUT / "fig8.png")
    plt.close(fig)

    if fig7 is None:
        return
    lo, hi = fig7["knee_range_deg"]

    def extension(knee_deg):
        return 100.0 * (np.asarray(knee_deg) - lo) / (hi - lo)

    fig, ax = plt.subplots(figsize=(10, 6))
    ax.plot(extension(fig7["knees_deg"]), fig7["ratios"], "C5", lw=2,
            label="model, the paper's steady pose with the knee moved (hip 47, ankle -27 deg)")
    cmd = a["ccu.band_force_command"]
    heated = (cmd > 0) & (a["leg.sma_force"] >= 0.99 * np.maximum(cmd, 1e-9))
    ax.plot(extension(np.degrees(a["leg.q[4]"][heated])), a["leg.band_force"][heated] / cmd[heated], ".",
            color="C4", ms=2, label="model, the Fig. 8 run (every level, SMA at its command)")
    half = fidelity.outcome_value(rows, "fig7-half-force", f"force / command, knee at {fig7['mid_knee_deg']:.0f} deg")
    full = fidelity.outcome_value(rows, "fig7-full-force", "force / command at the end of the knee ramp")
    # row fig7-full-force's pose: the end of the knee-torque ramp
    x_full = float(extension(r["knee_ramp"]["knee_after_deg"]))
    for x, v, text in ((50.0, half, "paper: about half the force at about 50 % extension"),
                       (x_full, full, "paper: the complete force, almost fully extended")):
        ax.fill_between([x - 3, x + 3], v["lo"], v["hi"], color="k", alpha=0.08, lw=0)
        ax.plot([x], [v["paper"]], "D", color="k", ms=8, zorder=5)
        ax.plot([x], [v["model"]], "o", color="C3", ms=7, zorder=6)
        ax.annotate(text, (x, v["paper"]), xytext=(-12, 8),
                    textcoords="offset points", ha="right", fontsize=8)
    ax.plot([], [], "D", color="k", label="the paper's two poses (shaded: the band that counts as reproduced)")
    ax.plot([], [], "o", color="C3", label="the model there (the ledger's value)")
    ax.set_xlim(0, 102)
    ax.set_ylim(0, 1.08)
    ax.set_xlabel(f"leg extension (%): the knee through its range of motion, {lo:.0f} deg = 0 %, {hi:+.0f} deg = 100 %")
    ax.set_ylabel("band force / commanded force")
    ax.set_title("The band's force against the leg's extension (paper Fig. 7)\n"
                 + fidelity.verdict(rows, ["fig7-half-force", "fig7-full-force"], 110), fontsize=9, loc="left")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fidelity.save_figure(fig, OUT / "band.png")
    plt.close(fig)


def stiffness_study(required: list[float | None], tm: Timing = FULL) -> dict:
    """Runs the steady-state phase with the stiffnesses that hold the paper's pose on joints 3,
    4, 6 (the others as in the run) and returns the pose reached."""
    from_leg = run_stiffness()
    ks = [required[i] if i in (2, 3, 5) and required[i] is not None else from_leg[i] for i in range(8)]
    sc = scenario(t_end=tm.t_steady, every=10, phases=[], stiffness=ks, hip_ramp=tm.hip_ramp)
    sc.params["astronaut"]["tau_ramp[4]"] = 0.0
    a = lc.run_fmpy(sc)
    t1 = tm.t_steady
    return {
        "stiffness": ks,
        "q_deg": [float(np.degrees(window_mean(a, f"leg.q[{i}]", t1 - 1.0, t1))) for i in range(1, 9)],
    }


def mass_study(factor: float, tm: Timing = FULL) -> dict:
    """The steady state with the lower leg's and the foot's masses scaled by ``factor`` (the
    paper's stiffnesses): does more weight further out give the paper's pose?"""
    sv = leg_start_values()
    sc = scenario(t_end=tm.t_steady, every=10, phases=[], hip_ramp=tm.hip_ramp)
    sc.params["astronaut"]["tau_ramp[4]"] = 0.0
    for i in (4, 7):
        sc.params["leg"][f"mass[{i}]"] = factor * float(sv[f"mass[{i}]"])
    a = lc.run_fmpy(sc)
    t1 = tm.t_steady
    return {
        "factor": factor,
        "q_deg": [float(np.degrees(window_mean(a, f"leg.q[{i}]", t1 - 1.0, t1))) for i in range(1, 9)],
    }


def lc_default_stiffness() -> list[float]:
    from fmpy import read_model_description

    md = read_model_description(str(lc.DIST / "Leg.fmu"))
    s = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("stiffness[")}
    return [s[f"stiffness[{i}]"] for i in range(1, 9)]


def leg_start_values() -> dict[str, str]:
    from fmpy import read_model_description

    md = read_model_description(str(lc.DIST / "Leg.fmu"))
    return {v.name: v.start for v in md.modelVariables if v.start is not None}


def fmt_vec(x, nd=1):
    return "[" + ", ".join(f"{v:.{nd}f}" for v in x) + "]"


def fig8_force_to_bend(x: dict) -> float:
    """Band force (N) at which the band's knee torque (at the level's moment arm) would take over
    the wall's share of the knee torque: F = (tau_device + tau_wall) / (tau_device / F_band)."""
    arm = x["tau_dev_knee"] / max(x["band_force_N"], 1e-9)
    return (x["tau_dev_knee"] + x["tau_wall_knee"]) / arm if arm < 0 else float("inf")


def fig7_study(leg: StaticLeg) -> dict:
    """Band force over command against the knee angle, on the paper's steady pose with the knee
    moved: at the middle of the knee's range of motion, almost straight, where it is one half,
    and its smallest value over the knee angles of the paper's leg extension (its steady state's
    -38 deg to the straight knee)."""
    sv = leg_start_values()
    lo, hi = math.degrees(float(sv["q_lower[4]"])), math.degrees(float(sv["q_upper[4]"]))

    def ratio(knee_deg: float) -> float:
        q = np.radians(PAPER).astype(float)
        q[3] = math.radians(knee_deg)
        return leg.force_ratio(q)

    knees = np.arange(math.ceil(lo), math.floor(hi) + 1, 1.0)
    ratios = np.array([ratio(k) for k in knees])
    half = None
    for k in range(len(knees) - 1):
        if (ratios[k] - 0.5) * (ratios[k + 1] - 0.5) <= 0 and ratios[k] != ratios[k + 1]:
            half = float(knees[k] + (0.5 - ratios[k]) * (knees[k + 1] - knees[k]) / (ratios[k + 1] - ratios[k]))
            break
    mid = 0.5 * (lo + hi)
    run = (knees >= PAPER[3]) & (knees <= hi)
    return {
        "rest_length_m": float(sv["sebs.rest_length"]),
        "full_length_m": float(sv["sebs.full_length"]),
        "knee_range_deg": [lo, hi],
        "mid_knee_deg": mid,
        "ratio_mid": ratio(mid),
        "almost_straight_deg": FIG7_ALMOST_STRAIGHT_DEG,
        "ratio_almost_straight": ratio(FIG7_ALMOST_STRAIGHT_DEG),
        "knee_at_half_deg": half,
        "ratio_min_paper_run": float(np.min(ratios[run])),
        "knees_deg": knees.tolist(),
        "ratios": ratios.tolist(),
    }


def _outcome(id, statement, paper, model, explanation, reading, values, agrees="values") -> dict:
    """An outcome row of docs/fidelity.md, its verdict computed from its values unless ``agrees``
    is given (None: a statement compared with nothing)."""
    return fidelity.row(id, statement, paper, model, fidelity.within(values) if agrees == "values" else agrees,
                        explanation, kind="outcome", reading=reading, values=values)


def _computation(id, statement, paper, model, explanation) -> dict:
    """A computation row of docs/fidelity.md (no verdict)."""
    return fidelity.row(id, statement, paper, model, None, explanation, kind="computation")


def _input(id, statement, paper, model, agrees, explanation) -> dict:
    """An input row of docs/fidelity.md: a setup statement of the paper against what the run sets."""
    return fidelity.row(id, statement, paper, model, agrees, explanation, kind="input")


def _steady_state_row(s: list[float], g: list[float], k: list[float]) -> dict:
    """fig8-steady-state: the pose before the device is on against the paper's, joint by joint."""
    k_used = run_stiffness()
    V = fidelity.value
    tol = 2.0
    rest4 = [0, 1, 4, 6]
    return _outcome(
        "fig8-steady-state",
        "Steady state under 50 N.m on hip flexion (section IV-A): [0, 0, 47, -38, 0, -27, 0, 0] deg",
        "[0, 0, 47, -38, 0, -27, 0, 0] deg",
        f"{fmt_vec(s)} deg (springs resting at 0, stiffnesses {fmt_vec(k_used, 1)} N.m/rad)",
        "Equilibrium tau - k (q - rest) = g(q). At the paper's pose the model's gravity torques "
        f"(gradient of Leg.fmu's E_pot) are g3 = {g[2]:.2f}, g4 = {g[3]:.2f}, g6 = {g[5]:.3f} N.m, "
        f"so holding it needs k3 = (50 - g3) / 47 deg = {k[2]:.1f}, k4 = -g4 / -38 deg = {k[3]:.2f}, "
        f"k6 = -g6 / -27 deg = {k[5]:.2f} N.m/rad instead of the stated 15, 9.5, 15 (computation "
        "fig8-required-stiffness). With the stated ones the hip flexes further (the leg's weight "
        "moment is too small against 50 N.m), the knee hangs less (9.5 N.m/rad against the shank's "
        "and foot's weight) and the ankle barely moves (the foot weighs "
        f"{abs(g[5]):.2f} N.m about the ankle at the paper's pose).",
        f"As printed: the pose the leg settles in under 50 N.m on hip flexion before the device is on; "
        f"each joint within {tol:g} deg (the paper prints whole degrees).",
        [V("hip flexion q3", "deg", PAPER[2], s[2], PAPER[2] - tol, PAPER[2] + tol),
         V("knee q4", "deg", PAPER[3], s[3], PAPER[3] - tol, PAPER[3] + tol),
         V("ankle flexion q6", "deg", PAPER[5], s[5], PAPER[5] - tol, PAPER[5] + tol),
         V("toes q8", "deg", PAPER[7], s[7], PAPER[7] - tol, PAPER[7] + tol),
         V("largest of q1, q2, q5, q7", "deg", 0.0, max((s[i] for i in rest4), key=abs), -tol, tol)],
    )


def _steady_joint_rows(s: list[float], g: list[float], k: list[float]) -> list[dict]:
    """fig8-steady-*: why each joint of the steady state lands where it does (gravity torque,
    stiffness, the stiffness that would hold the paper's angle)."""
    k_used = run_stiffness()
    out = []
    for i, name in ((2, "hip flexion"), (3, "knee"), (5, "ankle flexion")):
        out.append(_computation(
            f"fig8-steady-q{i + 1}",
            f"Steady state, {name} (joint {i + 1})",
            f"{PAPER[i]} deg",
            f"{s[i]:.1f} deg",
            f"The model's gravity torque at the paper's pose is g{i + 1} = {g[i]:.3f} N.m; with the "
            f"stated {k_used[i]:g} N.m/rad the balance lands at {s[i]:.1f} deg; {k[i]:.2f} N.m/rad "
            "would hold the paper's angle.",
        ))
    out.append(_computation(
        "fig8-steady-toe",
        "Steady state, toes (joint 8)",
        "0 deg",
        f"{s[7]:.2f} deg on a toe spring of {k_used[7]:g} N.m/rad",
        f"The paper's seven stiffnesses stop at joint 7, all within 9.5-15 N.m/rad; this run gives the toe "
        f"{k_used[7]:g} N.m/rad, like the ankle joints next to it. The toes' weight moment about their joint "
        f"is g8 = {g[7]:.3f} N.m at the paper's pose (0.2166 kg, the OpenSim gait2392 toes), so they hang "
        f"by about {math.degrees(abs(g[7]) / k_used[7]) if k_used[7] > 0 else float('inf'):.2f} deg "
        "(small-angle estimate). Table II has no toe segment.",
    ))
    out.append(_computation(
        "fig8-steady-q5-q7",
        "Steady state, joints 1, 2, 5, 7 at 0 (joint 7 starting from the relaxed -18 deg)",
        "0, 0, 0, 0 deg",
        f"{s[0]:.1f}, {s[1]:.1f}, {s[4]:.1f}, {s[6]:.1f} deg",
        "The springs rest at 0 and the relaxed pose is only the start pose, so joint 7 returns "
        "from -18 deg to 0 (no torque acts there); joints 1 and 2 are held by the astronaut "
        "(the planar pose is a saddle of gravity for them beyond about 35 deg of hip flexion, "
        "fmu-leg/README.md).",
    ))
    return out


def _required_stiffness_row(k: list[float], g: list[float]) -> dict:
    """fig8-required-stiffness: the stiffnesses that would hold the paper's steady pose."""
    return _computation(
        "fig8-required-stiffness",
        "Joint stiffnesses [15, 15, 15, 9.5, 11, 15, 15] N.m/rad (section IV-A) and the steady state",
        "hip 15, knee 9.5, ankle flexion 15 N.m/rad",
        f"hip {k[2]:.1f}, knee {k[3]:.2f}, ankle flexion {k[5]:.2f} N.m/rad would hold "
        "[0, 0, 47, -38, 0, -27, 0, 0] deg",
        "k_i = (tau_i - g_i(q*)) / (q*_i - rest_i) with q* the paper's pose, rest 0, tau = 50 N.m "
        f"on the hip and 0 elsewhere, g(q*) = {fmt_vec(g, 3)} N.m from the model (Table I/II "
        "masses and centres). The paper states none of these stiffnesses; no gravity direction, "
        "spring rest or band pre-tension gives its pose with the stated ones.",
    )


def _required_gravity_row(g: list[float], masses: dict | None) -> dict:
    """fig8-required-gravity: the gravity torques the paper's pose needs with its stated
    stiffnesses, against the model's, and what heavier distal segments do."""
    qs_ = np.radians(PAPER)
    need = [HIP_TORQUE - PAPER_STIFFNESS[2] * qs_[2], -PAPER_STIFFNESS[3] * qs_[3], -PAPER_STIFFNESS[5] * qs_[5]]
    have = [g[2], g[3], g[5]]
    return _computation(
        "fig8-required-gravity",
        "The paper's steady state with its stated stiffnesses: the gravity it needs",
        "[0, 0, 47, -38, 0, -27, 0, 0] deg with k = 15, 9.5, 15 N.m/rad",
        "gravity torques needed " + " / ".join(f"{x:.2f}" for x in need) + " N.m (hip / knee / ankle), "
        "the model's " + " / ".join(f"{x:.2f}" for x in have) + " N.m: x"
        + " / x".join(f"{n / h:.2f}" for n, h in zip(need, have)),
        "g_i = tau_i - k_i q*_i at the paper's pose. No one scaling of Table II's masses or "
        f"centres gives all three: the hip needs {need[0] / have[0]:.2f} times the leg's weight "
        f"moment, the knee {need[1] / have[1]:.2f} times the shank's and foot's, the ankle "
        f"{need[2] / have[2]:.1f} times the foot's."
        + (
            f" Heavier distal segments (lower leg and foot masses x{masses['factor']:.2f}, the knee's "
            f"factor) settle at hip {masses['q_deg'][2]:.1f}, knee {masses['q_deg'][3]:.1f}, ankle "
            f"{masses['q_deg'][5]:.1f} deg: they load the hip too, which then flexes far less than 47 deg, "
            "so 'more weight further out' does not explain the pose."
            if masses
            else ""
        ),
    )


def _required_check_row(study: dict, tm: Timing) -> dict:
    """fig8-required-stiffness-check: the pose a run with the required stiffnesses gives."""
    q = study["q_deg"]
    return _computation(
        "fig8-required-stiffness-check",
        "The stiffnesses of fig8-required-stiffness, run: the pose they give",
        "[0, 0, 47, -38, 0, -27, 0, 0] deg",
        f"{fmt_vec(q)} deg with stiffness {fmt_vec(study['stiffness'], 2)} N.m/rad",
        f"A {tm.t_steady:g} s run of the same scenario with k3, k4, k6 replaced by the computed values; "
        f"largest difference from the paper's pose on joints 1-7: "
        f"{max(abs(m - p) for m, p in zip(q[:7], PAPER[:7])):.1f} deg. A check of the computation (the "
        "stiffnesses were fitted to this pose), not a result to compare with the paper.",
    )


def _knee_ramp_row(r: dict, tm: Timing) -> dict:
    """fig8-knee-ramp: the knee and the device's knee torque under the human's torque ramp at 40 N."""
    V = fidelity.value
    kr = r["knee_ramp"]
    d_knee = kr["knee_after_deg"] - kr["knee_before_deg"]
    d_band = kr["band_force_after_N"] - kr["band_force_before_N"]
    d_tau = abs(kr["tau_dev_knee_after"]) - abs(kr["tau_dev_knee_before"])
    arm_before = 100 * abs(kr["tau_dev_knee_before"]) / max(kr["band_force_before_N"], 1e-9)
    arm_after = 100 * abs(kr["tau_dev_knee_after"]) / max(kr["band_force_after_N"], 1e-9)
    return _outcome(
        "fig8-knee-ramp",
        "Fig. 7 caption: \"as the human applies a higher torque, the knee angle increases (the leg "
        "stretches) and with it the torque produced by the exercising device\"; Fig. 8: \"the device "
        "applies a higher compression force, thus increasing the torque in the joint\" (human torques 0 to 14 N.m)",
        "knee angle and the device's knee torque rise with the human knee torque 0 -> 14 N.m",
        f"knee {kr['knee_before_deg']:.1f} -> {kr['knee_after_deg']:.1f} deg, band force "
        f"{kr['band_force_before_N']:.1f} -> {kr['band_force_after_N']:.1f} N (extension "
        f"{kr['ext_before']:.2f} -> {kr['ext_after']:.2f}), device knee torque "
        f"{kr['tau_dev_knee_before']:.2f} -> {kr['tau_dev_knee_after']:.2f} N.m, at 40 N",
        f"Linear knee-torque ramp {tm.knee_ramp[0]:g}-{tm.knee_ramp[0] + tm.knee_ramp[1]:g} s (the "
        "paper gives only 0 and 14 N.m). "
        + (
            f"The knee reaches its 2 deg extension limit at {kr['straight_at_Nm']:.1f} N.m of human "
            "torque (its 9.5 N.m/rad spring and the shank's weight resist less than 14 N.m). "
            if kr.get("straight_at_Nm") is not None
            else ""
        )
        + f"The band force {'rises' if d_band > 0 else 'falls'} with the band's extension, while the band's "
        f"moment arm about the knee goes from {arm_before:.1f} to {arm_after:.1f} cm as the knee straightens "
        f"(the band lies behind the knee axis), so the device's knee torque "
        f"{'falls' if d_tau < 0 else 'rises'} by {abs(d_tau):.2f} N.m.",
        "Judged on the device's knee torque, as the paper says (\"and with it the torque produced by the "
        "exercising device\"): its size must rise (by more than 0.1 N.m) while the knee extends; the knee "
        "angle and the band force are shown beside it.",
        [V("knee angle change", "deg", None, d_knee, 1.0, None),
         V("band force change", "N", None, d_band, 0.1, None),
         V("device knee torque, change of its size", "N.m", None, d_tau, 0.1, None)],
    )


def _levels_row(r: dict) -> dict:
    """fig8-levels: the device's knee torque and the knee angle from level to level (40, 60, 80 N)."""
    V = fidelity.value
    lv = r["levels"]
    knees = [x["q_deg"][3] for x in lv]
    d_knee_lv = knees[-1] - knees[0]
    d_tau_lv = abs(lv[-1]["tau_dev_knee"]) - abs(lv[0]["tau_dev_knee"])
    return _outcome(
        "fig8-levels",
        "Fig. 8: \"once the commanded force is increased, the device applies a higher torque on "
        "the knee joint producing an angle decrease\" (40, 60, 80 N)",
        "higher device knee torque, knee angle decreases from level to level",
        "knee " + " / ".join(f"{x:.1f}" for x in knees) + " deg, band force "
        + " / ".join(f"{x['band_force_N']:.1f}" for x in lv) + " N, device knee torque "
        + " / ".join(f"{x['tau_dev_knee']:.2f}" for x in lv) + " N.m at 40 / 60 / 80 N",
        "Means over the last second of each level, with the human's 14 N.m held. The band "
        "force stays below the command because the band is not at full extension: extension "
        + " / ".join(f"{x['extension']:.2f}" for x in lv) + "."
        + (
            " The knee rests on its 2 deg extension wall, which carries "
            + " / ".join(f"{-x['tau_wall_knee']:.1f}" for x in lv)
            + " N.m: to hold the knee off the wall the band's knee torque would have to be "
            + " / ".join(f"{x['tau_dev_knee'] + x['tau_wall_knee']:.1f}" for x in lv)
            + " N.m (negative: flexing), a moment arm about the knee of "
            + " / ".join(f"{100 * (x['tau_wall_knee'] + x['tau_dev_knee']) / max(x['band_force_N'], 1e-9):+.0f}" for x in lv)
            + " cm at these band forces; the model's band has "
            + " / ".join(f"{100 * x['tau_dev_knee'] / max(x['band_force_N'], 1e-9):+.1f}" for x in lv)
            + " cm there (negative: flexing). "
            + (
                "It extends the straight knee, so more force cannot bend it."
                if lv[-1]["tau_dev_knee"] > 0
                else "It flexes the knee, but by less than the wall's share; at that moment arm "
                f"the knee would leave the wall above about {fig8_force_to_bend(lv[-1]):.0f} N of band force."
            )
            if max(knees) > 1.0
            else ""
        ),
        "Both halves of the sentence: from level 1 to level 3 the size of the device's knee torque must "
        "rise (by more than 0.1 N.m) and the knee angle fall (flex) by more than 1 deg.",
        [V("device knee torque 40 -> 80 N, change of its size", "N.m", None, d_tau_lv, 0.1, None),
         V("knee angle change 40 -> 80 N", "deg", None, d_knee_lv, None, -1.0)],
    )


def _cooling_row(r: dict, tm: Timing) -> dict:
    """fig8-cooling: the SMA force's decay after the device is turned off."""
    V = fidelity.value
    c = r["cooling"]
    t_end_after = tm.t_end - tm.phases[-1][0]
    left = c["sma_end_N"] / c["sma_at_off_N"] if c["sma_at_off_N"] > 0 else float("nan")
    return _outcome(
        "fig8-cooling",
        "Fig. 8 / section IV-A: \"the actuators need a certain time to cool down and to return to their "
        "original form\"; \"the SMA actuators start to cool down and gradually decrease the applied force\"",
        "gradual decay after switch-off (no time given)",
        f"SMA force {c['sma_at_off_N']:.1f} N at switch-off, half after "
        + (f"{c['t_half_s']:.1f} s" if c["t_half_s"] is not None else "more than the run")
        + ", 10 % after "
        + (f"{c['t_10pct_s']:.1f} s" if c["t_10pct_s"] is not None else "more than the run")
        + f", {100 * left:.1f} % left {t_end_after:g} s after; knee {c['q_end_deg'][3]:.1f} deg at the end",
        "Leg.fmu's SMA wire model (limb::sma, docs/fidelity/sma.md): the force is held while the wire "
        "cools to its martensite start temperature, then released; the paper gives no time.",
        "\"Gradually\" and \"a certain time\": the force must take at least 0.5 s (500 communication steps) "
        "to fall to half, and must fall (below 10 % of its switch-off value by the end of the run); the "
        "paper gives no time, so no duration is compared.",
        [V("time to half force after switch-off", "s", None, c["t_half_s"], 0.5, None),
         V("force left at the end / at switch-off", "", None, left, None, 0.1)],
    )


def _band_law_row(f7: dict) -> dict:
    """fig7-band-law: the band force over the SMA force equals the band's extension in the run."""
    return _computation(
        "fig7-band-law",
        "Fig. 7: the band's force is a share of the commanded force that depends on the leg's pose",
        "force / command depends on the extension",
        f"band force / SMA force equals the band's extension to {f7['ratio_minus_ext_max']:.1e} in every "
        f"sample; the run spans extensions {f7['ext_min']:.2f} .. {f7['ext_max']:.2f}",
        "The model's band law F = F_sma clamp((L - L_rest) / (L_full - L_rest), 0, 1): the extension is "
        "the model's own variable (rest length 0.50 m, our routing), so this checks the model, not the paper.",
    )


def _half_force_row(fig7: dict) -> dict:
    """fig7-half-force: the band force over the command at half the knee's range of motion."""
    V = fidelity.value
    lo, hi = fig7["knee_range_deg"]
    half = fig7["knee_at_half_deg"]
    return _outcome(
        "fig7-half-force",
        "Fig. 7: \"in the left figure, the leg is approximately 50 % of the full extension ... the applied "
        "force by the device is about half of the force\"",
        "about half the commanded force at 50 % of the full extension",
        f"band force / command {fig7['ratio_mid']:.2f} with the knee at {fig7['mid_knee_deg']:.0f} deg "
        "(hip 47, ankle -27 deg); "
        + (f"one half needs the knee at {half:.0f} deg" if half is not None else "never one half")
        + f"; over the paper's extension (knee -38 deg to straight) at least {fig7['ratio_min_paper_run']:.2f}",
        "The band's path shortens only by its moment arm times the knee angle, so with the paper's "
        f"{fig7['rest_length_m']:.2f} m rest length on our {fig7['full_length_m']:.3f} m path (the straight "
        "leg's) most of the stretch remains at any flexion the paper's run reaches. The paper gives no band "
        "routing (ours: fmu-leg/README.md, The device).",
        f"\"50 % of the full extension\" read as the leg's extension, i.e. the knee half way through its "
        f"range of motion ({lo:.0f} to {hi:+.0f} deg: {fig7['mid_knee_deg']:.0f} deg), on the paper's steady "
        "pose; \"about half\" as 0.4-0.6 of the command. Not the model's band extension: that is our "
        "variable (our routing and the 0.50 m rest length), not the paper's words. No other reading helps: "
        "Fig. 7 shows \"two stages during the leg extension\" of the Fig. 8 run, whose knee lies between the "
        "steady state's -38 deg and straight, and there the ratio never falls near one half.",
        [V(f"force / command, knee at {fig7['mid_knee_deg']:.0f} deg", "", 0.5, fig7["ratio_mid"], 0.4, 0.6)],
    )


def _full_force_row(r: dict, fig7: dict) -> dict:
    """fig7-full-force: the band force over the command with the leg almost fully extended."""
    V = fidelity.value
    kr7 = r["knee_ramp"]
    straight = float(np.clip(kr7["ext_after"], 0.0, 1.0))
    return _outcome(
        "fig7-full-force",
        "Fig. 7: \"on the right, the leg is almost fully extended ... [the applied force] reaches the "
        "complete commanded force\"",
        "the complete commanded force almost fully extended",
        f"band force / command {straight:.3f} at the end of the knee-torque ramp (knee "
        f"{kr7['knee_after_deg']:.1f} deg, hip {r['levels'][0]['q_deg'][2]:.1f} deg, 40 N); on the paper's steady "
        f"pose with the knee at {fig7['almost_straight_deg']:.0f} deg: {fig7['ratio_almost_straight']:.3f}",
        "At the straight knee the band reaches nearly its full-extension length; the hip's flexion shortens "
        "the path a little, so the share stays just below 1.",
        "Fig. 7 shows \"two stages during the leg extension\" of the Fig. 8 run: \"almost fully extended\" "
        "read as the run's straightest pose, the end of the knee-torque ramp (the knee at its extension "
        "limit), \"the complete commanded force\" as at least 95 % of it. The share a little short of straight "
        f"(knee {fig7['almost_straight_deg']:.0f} deg on the paper's pose) is given beside it"
        + (": it is close to the 95 % line, so this verdict rests on the reading of \"almost\"."
           if abs(fig7["ratio_almost_straight"] - 0.95) < 0.02 else "."),
        [V("force / command at the end of the knee ramp", "", 1.0, straight, 0.95, 1.0)],
    )


def _sizing_row(r: dict) -> dict:
    """leg-150N: the paper's 150 N for the leg device, beside the run's largest band force (not judged)."""
    return _outcome(
        "leg-150N",
        "Section V: the simulations determined forces of up to 150 N for the leg exercising "
        "device, \"which would be needed for perfectly executing the planned tasks\"",
        "150 N",
        f"largest band force in the Fig. 8 run {r['max_band_force_N']:.1f} N (command up to 80 N); "
        "150 N is the model's saturation sebs.max_force and the CCU's max_band_force",
        "Not judged: none of the paper's leg experiments as described commands more than 80 N, and the "
        "paper does not say which task needs 150 N; the walking rows (fig10-resistance-*) give the band "
        "forces the model would need for the paper's resistance factors.",
        "A sizing result of the paper with no experiment behind it in the text: compared with nothing.",
        [],
        agrees=None,
    )


def _masters_row(qdiff: float) -> dict:
    """fig8-masters: the largest joint-angle difference between fmpy's loop and libcosim."""
    return _computation(
        "fig8-masters",
        "Co-simulation: fmpy master loop and libcosimpy (SSP) give the same run",
        "n/a (Simulink)",
        f"largest joint-angle difference {qdiff:.2g} rad",
        "Both masters delay every connection by one 1 ms communication step.",
    )


def _setup_rows() -> list[dict]:
    """setup-*: the setup statements of section IV-A against Leg.fmu's start values and what the run sets."""
    k_used = run_stiffness()
    sv = leg_start_values()
    default = lc_default_stiffness()
    zeta = [float(sv[f"damping_ratio[{i}]"]) for i in range(1, 9)]
    rest = float(sv["sebs.rest_length"])
    qs = [math.degrees(float(sv[f"q_start[{i}]"])) for i in range(1, 9)]
    qr = [math.degrees(float(sv[f"q_relaxed[{i}]"])) for i in range(1, 9)]
    return [
        _input(
            "setup-stiffness",
            "Section IV-A: joint stiffnesses [15, 15, 15, 9.5, 11, 15, 15] N.m/rad",
            "[15, 15, 15, 9.5, 11, 15, 15] N.m/rad (seven values for eight joints)",
            f"run: {fmt_vec(k_used, 1)} N.m/rad (joints 1-7 Leg.fmu's defaults, the toe set by the experiment; "
            f"Leg.fmu's default toe stiffness {default[7]:g} N.m/rad)",
            k_used[:7] == PAPER_STIFFNESS,
            "Joints 1-7 as the paper; the paper's list stops at seven, all within 9.5-15 N.m/rad, so the run "
            f"gives the toe {TOE_STIFFNESS:g} N.m/rad, like the ankle joints next to it (the toes weigh 0.2166 kg, "
            "the OpenSim gait2392 toes).",
        ),
        _input(
            "setup-damping",
            "Section IV-A: damping 6 % of the critical damping",
            "6 %",
            "damping_ratio " + ", ".join(f"{z * 100:g} %" for z in zeta) + ", d_i = zeta 2 sqrt(k_i M_ii(q_start))",
            all(abs(z - 0.06) < 1e-12 for z in zeta),
            "M_ii is taken at the start pose (the paper does not say at which pose).",
        ),
        _input(
            "setup-band-length",
            "Section IV-A: the initial elastic band length has been set to 0.50 m",
            "0.50 m",
            f"sebs.rest_length {rest:.2f} m (slack below it)",
            abs(rest - 0.5) < 1e-12,
            "Read as the band's rest length.",
        ),
        _input(
            "setup-relaxed-pose",
            "Section IV-A: leg joint angles start in the relaxed configuration [0, 0, 0, 0, 0, 0, -18, 0] deg",
            "[0, 0, 0, 0, 0, 0, -18, 0] deg",
            f"Leg.fmu defaults: q_start {fmt_vec(qs, 0)}, q_relaxed (spring rest) {fmt_vec(qr, 0)} deg; "
            "the Fig. 8 run starts there with the springs resting at 0",
            [round(x) for x in qs] == RELAXED,
            "As a spring rest the -18 deg on joint 7 contradicts the paper's steady state (0 there, "
            "no torque on that joint), so the Fig. 8 run rests the springs at 0.",
        ),
    ]


def fidelity_rows(
    r: dict, grav: dict, study: dict, qdiff: float, tm: Timing = FULL, masses: dict | None = None,
    fig7: dict | None = None,
) -> list[dict]:
    """The rows of docs/fidelity.md: outcomes (judged on their values), computations, inputs."""
    s, k, g = r["steady"], grav["required"], grav["g"]
    rows = [
        _steady_state_row(s, g, k),
        *_steady_joint_rows(s, g, k),
        _required_stiffness_row(k, g),
        _required_gravity_row(g, masses),
        _required_check_row(study, tm),
        _knee_ramp_row(r, tm),
        _levels_row(r),
        _cooling_row(r, tm),
    ]
    if "fig7" in r:
        rows.append(_band_law_row(r["fig7"]))
    if fig7 is not None:
        rows += [_half_force_row(fig7), _full_force_row(r, fig7)]
    return rows + [_sizing_row(r), _masters_row(qdiff), *_setup_rows()]


def _masters_difference(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> tuple[float, int]:
    """The largest joint-angle difference (rad, over the eight joints) between two runs over
    their common samples, and how many samples they share."""
    ta, tb = np.round(a["time"], 9), np.round(b["time"], 9)
    common = np.intersect1d(ta, tb)
    ia, ib = np.searchsorted(ta, common), np.searchsorted(tb, common)
    qdiff = max(float(np.max(np.abs(a[f"leg.q[{i}]"][ia] - b[f"leg.q[{i}]"][ib]))) for i in range(1, 9))
    return qdiff, len(common)


def _gravity_studies(r: dict, tm: Timing) -> tuple[dict, dict, dict, dict]:
    """What the paper's steady pose needs: the model's gravity torques at it and at the run's
    steady pose, the stiffnesses that would hold it and their run (``study``), the run with the
    lower leg and foot heavier (``masses``), and Fig. 7's force shares on it (``fig7``)."""
    leg = StaticLeg()
    try:
        q_star = np.radians(PAPER).astype(float)
        g = leg.gravity_torques(q_star)
        g_model = leg.gravity_torques(np.radians(r["steady"]))
        fig7 = fig7_study(leg)
    finally:
        leg.close()
    tau = np.zeros(8)
    tau[2] = HIP_TORQUE
    k_req = required_stiffness(g, q_star, tau, np.zeros(8))
    grav = {"g": g.tolist(), "g_model_pose": g_model.tolist(), "required": k_req}
    study = stiffness_study(k_req, tm)
    qs_ = np.radians(PAPER)
    masses = mass_study(-PAPER_STIFFNESS[3] * qs_[3] / g[3], tm)
    return grav, study, masses, fig7


def _write_phases(r: dict) -> None:
    """phases.csv: the pose, the band and the device's knee torque at the end of each phase."""
    with open(OUT / "phases.csv", "w") as fh:
        fh.write("phase," + ",".join(f"q{i}_deg" for i in range(1, 9)) + ",band_force_N,extension,tau_device_knee_Nm\n")
        fh.write("steady (device off)," + ",".join(f"{x:.3f}" for x in r["steady"]) + ",0,0,0\n")
        for x in r["levels"]:
            fh.write(
                f"{x['command_N']:.0f} N," + ",".join(f"{v:.3f}" for v in x["q_deg"])
                + f",{x['band_force_N']:.3f},{x['extension']:.4f},{x['tau_dev_knee']:.3f}\n"
            )
        fh.write("off (end)," + ",".join(f"{v:.3f}" for v in r["cooling"]["q_end_deg"]) + ",,,\n")


def _phase_lines(r: dict, tm: Timing) -> list[str]:
    """summary.md's head: the schedule, and the table of the phases."""
    T_STEADY, KNEE_RAMP, PHASES, T_END = tm.t_steady, tm.knee_ramp, list(tm.phases), tm.t_end
    s = r["steady"]
    lines = [
        "# Leg extension as the paper ran it (Figs. 7, 8)",
        "",
        f"Earth gravity along -y (the leg hangs), springs resting at 0 (stiffnesses {fmt_vec(run_stiffness(), 1)} "
        "N.m/rad: the paper's seven and the toe's), start in the relaxed pose "
        "[0, 0, 0, 0, 0, 0, -18, 0] deg; 50 N.m on hip flexion ramped in over 3 s (the astronaut "
        "holds hip ab/adduction and rotation with 200 N.m/rad, 10 N.m.s/rad); level 1 (40 N) at "
        f"{T_STEADY:.0f} s; human knee torque 0 -> {KNEE_TORQUE:.0f} N.m linearly over "
        f"{KNEE_RAMP[0]:.0f}-{KNEE_RAMP[0] + KNEE_RAMP[1]:.0f} s, then held; 60 N at {PHASES[1][0]:.0f} s, "
        f"80 N at {PHASES[2][0]:.0f} s, off at {PHASES[3][0]:.0f} s, end at {T_END:.0f} s. 1 ms steps, "
        "fmpy master loop and libcosimpy from `scripts/ssp/leg_coupling.ssd`.",
        "",
        "| phase | hip flexion q3 (deg) | knee q4 (deg) | ankle flexion q6 (deg) | band force (N) | extension | device knee torque (N.m) |",
        "|---|---|---|---|---|---|---|",
        f"| steady state, device off (paper: 47 / -38 / -27) | {s[2]:.1f} | {s[3]:.1f} | {s[5]:.1f} | 0 | - | 0 |",
    ]
    kr = r["knee_ramp"]
    lines.append(
        f"| 40 N, knee torque 0 (before the ramp) | | {kr['knee_before_deg']:.1f} | | {kr['band_force_before_N']:.1f} | "
        f"{kr['ext_before']:.2f} | {kr['tau_dev_knee_before']:.2f} |"
    )
    for x in r["levels"]:
        q = x["q_deg"]
        lines.append(
            f"| {x['command_N']:.0f} N, knee torque 14 N.m | {q[2]:.1f} | {q[3]:.1f} | {q[5]:.1f} | "
            f"{x['band_force_N']:.1f} | {x['extension']:.2f} | {x['tau_dev_knee']:.2f} |"
        )
    qe = r["cooling"]["q_end_deg"]
    lines.append(f"| off, {T_END - PHASES[-1][0]:.0f} s later | {qe[2]:.1f} | {qe[3]:.1f} | {qe[5]:.1f} | | | |")
    return lines


def _stiffness_lines(r: dict, grav: dict, study: dict, qdiff: float, n_common: int, masters: bool) -> list[str]:
    """summary.md's end: the steady state against the paper's, the stiffnesses that would hold
    the paper's pose, the CCU's safety stop and the two masters, the files."""
    s, g, k_req = r["steady"], grav["g"], grav["required"]
    return [
        "",
        "Steady state, all joints (deg): model " + fmt_vec(s) + ", paper " + str(PAPER) + ".",
        "",
        "## Stiffnesses the paper's steady state needs",
        "",
        "Gravity torques of the model at the paper's pose (gradient of Leg.fmu's potential energy): "
        f"g = {fmt_vec(g, 3)} N.m. Holding that pose with 50 N.m on the hip and springs resting at "
        f"0 needs k3 = {k_req[2]:.2f}, k4 = {k_req[3]:.2f}, k6 = {k_req[5]:.2f} N.m/rad (paper: 15, 9.5, 15). "
        "A run with those: " + fmt_vec(study["q_deg"]) + " deg.",
        "",
        f"CCU safety stop during the run: {'yes' if r['safety_stop'] else 'no'}; broken joints: "
        f"{[i + 1 for i, x in enumerate(r['broken']) if x] or 'none'}. "
        + (f"fmpy vs libcosim: largest joint-angle difference {qdiff:.3g} rad over {n_common} samples."
           if masters else "libcosim not run (short version)."),
        "",
        "Every comparison with the paper: `fidelity.json` (folded into docs/fidelity.md).",
        "",
        "Files: `fig8.png`, `band.png`, `timeseries.csv`, `phases.csv`, `numbers.json`, `fidelity.json`.",
    ]


def main(out: Path = OUT, tm: Timing = FULL, masters: bool = True) -> None:
    """The experiment; ``tm = QUICK, masters = False`` is the tests' short version (fmpy only)."""
    global OUT
    OUT = out
    OUT.mkdir(parents=True, exist_ok=True)
    sc = scenario(t_end=tm.t_end, knee_ramp=tm.knee_ramp, phases=list(tm.phases), hip_ramp=tm.hip_ramp)
    a = lc.run_fmpy(sc)
    b = lc.run_libcosim(sc) if masters else a
    lc.write_csv(OUT / "timeseries.csv", a)
    # the viewer page (zz_viewer_pages) opens its plot strip on the knee, the joint extended
    (OUT / "timeseries.viewer.json").write_text('{"main_joint": 4}\n')
    qdiff, n_common = _masters_difference(a, b)
    r = analyse(a, tm)
    grav, study, masses, fig7 = _gravity_studies(r, tm)

    rows = fidelity_rows(r, grav, study, qdiff if masters else float("nan"), tm, masses, fig7)
    fidelity.write(OUT, "leg_extension", "Fig. 8", rows)
    plot(a, rows, r, fig7, tm)
    _write_phases(r)
    (OUT / "numbers.json").write_text(json.dumps({"run": r, "gravity": grav, "stiffness_study": study, "mass_study": masses, "fig7": fig7}, indent=1))

    lines = _phase_lines(r, tm) + _stiffness_lines(r, grav, study, qdiff, n_common, masters)
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
