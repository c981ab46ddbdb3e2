"""Walking with the leg device (the paper's Fig. 10): Leg.fmu + LegCCU.fmu + Astronaut.fmu.

The astronaut walks (gait pattern of the Fourier fit to Winter's data, period 0.987 s, blended
in over 1 s, tracked by the Astronaut's PD control) in microgravity, in four runs: device off,
then exercise levels 1, 2, 3 (the CCU's 40, 50, 60 N). Each run is co-simulated with fmpy's
master loop and with libcosimpy from ``scripts/ssp/leg_coupling.ssd``.

Writes to out/leg_walking/: ``knee.png`` (knee angle of the four runs over the last two gait
cycles, with the human knee torque), ``runs.csv`` (per run: knee range, delay of the knee
flexion peak against the device-off run, RMS and peak human knee torque, peak band force),
``timeseries.csv`` (fmpy, every 5 ms, all runs) and ``summary.md``.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import leg_cosim as lc  # noqa: E402

OUT = lc.REPO / "out" / "leg_walking"
PERIOD = 0.987
T_END = 6.0
LEVELS = [(0, "device off"), (1, "40 N"), (2, "50 N"), (3, "60 N")]
COLORS = ["green", "blue", "red", "magenta"]  # as the paper's Fig. 10


def scenario(level: int, t_end: float = T_END, every: int = 5) -> lc.Scenario:
    rec = [
        ("leg", "q[3]"),
        ("leg", "q[4]"),
        ("leg", "q[6]"),
        ("astronaut", "q_ref[4]"),
        ("astronaut", "tau_human[3]"),
        ("astronaut", "tau_human[4]"),
        ("astronaut", "tau_human[6]"),
        ("leg", "tau_device[4]"),
        ("leg", "band_force"),
        ("leg", "band_length"),
        ("leg", "sma_force"),
        ("ccu", "safety_stop"),
    ]
    return lc.Scenario(
        t_end=t_end,
        h=0.001,
        params={
            "astronaut": {"mode": 1, "period": PERIOD, "ramp_time": 1.0},
            # The gait's heel strike brushes the knee's 2 deg extension limit at every step
            # (the PD tracking overshoots by about a degree): the CCU stops on breaks and
            # torques here, not on limit contacts, or the device would go off at the first
            # step.
            "ccu": {
                "level_force[1]": 40.0,
                "level_force[2]": 50.0,
                "level_force[3]": 60.0,
                "stop_on_limit": False,
            },
        },
        schedule=[(0.0, "ccu", "exercise_level", level)],
        record=lc.viewer_record(rec),
        every=every,
    )


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    runs, diffs = [], []
    for level, _label in LEVELS:
        sc = scenario(level)
        a = lc.run_fmpy(sc)
        b = lc.run_libcosim(sc)
        ta, tb = np.round(a["time"], 9), np.round(b["time"], 9)
        common = np.intersect1d(ta, tb)
        ia, ib = np.searchsorted(ta, common), np.searchsorted(tb, common)
        diffs.append(float(np.max(np.abs(a["leg.q[4]"][ia] - b["leg.q[4]"][ib]))))
        runs.append(a)

    # Last two gait cycles.
    t = runs[0]["time"]
    win = t >= T_END - 2 * PERIOD
    off_knee = -np.degrees(runs[0]["leg.q[4]"][win])
    rows = []
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    ref = -np.degrees(runs[0]["astronaut.q_ref[4]"][win])
    ax[0].plot(t[win], ref, "k:", label="reference (gait pattern)")
    for (level, label), res, c in zip(LEVELS, runs, COLORS):
        knee = -np.degrees(res["leg.q[4]"][win])
        tau = res["astronaut.tau_human[4]"][win]
        ax[0].plot(t[win], knee, color=c, label=label)
        ax[1].plot(t[win], tau, color=c, label=label)
        # Delay of the knee curve against the device-off run (cross-correlation peak).
        dt = t[1] - t[0]
        x = knee - knee.mean()
        y = off_knee - off_knee.mean()
        lags = np.arange(-100, 101)
        cc = [np.dot(x[max(0, -k) : len(x) - max(0, k)], y[max(0, k) : len(y) - max(0, -k)]) for k in lags]
        delay = float(lags[int(np.argmax(cc))] * dt) * -1.0
        rows.append(
            {
                "level": level,
                "device": label,
                "knee_min_deg": float(knee.min()),
                "knee_max_deg": float(knee.max()),
                "knee_delay_s": delay,
                "tracking_rms_deg": float(np.sqrt(np.mean((knee - ref) ** 2))),
                "tau_knee_rms_Nm": float(np.sqrt(np.mean(tau**2))),
                "tau_knee_peak_Nm": float(np.max(np.abs(tau))),
                "band_force_peak_N": float(np.max(res["leg.band_force"][win])),
                "safety_stop": int(np.max(res["ccu.safety_stop"])),
            }
        )
    ax[0].set_ylabel("knee flexion (deg)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("Walking with the leg device: knee angle, last two gait cycles")
    ax[1].set_ylabel("human knee torque tau_human[4] (N.m)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "knee.png", dpi=110)
    plt.close(fig)

    keys = list(rows[0])
    with open(OUT / "runs.csv", "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[k]:.4f}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    cols = {"time": runs[0]["time"]}
    for (level, _), res in zip(LEVELS, runs):
        for k, v in res.items():
            if k != "time":
                cols[f"level{level}.{k}"] = v
    lc.write_csv(OUT / "timeseries.csv", cols)

    lines = [
        "# Walking with the leg device (paper Fig. 10)",
        "",
        f"Microgravity; the Astronaut walks (period {PERIOD} s, Winter's gait, PD tracking), "
        "the CCU's stop on limit contacts off (the heel strike brushes the knee's 2 deg "
        "extension limit), "
        f"{T_END:.0f} s per run at 1 ms steps, device off and at 40, 50, 60 N. "
        "Statistics over the last two gait cycles.",
        "",
        "| device | knee flexion min..max (deg) | delay of the knee curve vs off (s) | "
        "knee tracking RMS (deg) | human knee torque RMS / peak (N.m) | peak band force (N) | "
        "safety stop |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['device']} | {r['knee_min_deg']:.1f}..{r['knee_max_deg']:.1f} | "
            f"{r['knee_delay_s']:.3f} | {r['tracking_rms_deg']:.2f} | "
            f"{r['tau_knee_rms_Nm']:.2f} / {r['tau_knee_peak_Nm']:.2f} | "
            f"{r['band_force_peak_N']:.1f} | {'yes' if r['safety_stop'] else 'no'} |"
        )
    lines += [
        "",
        f"As the exercise level grows, the band resists knee extension more and the human needs a "
        f"larger knee torque to follow the same gait pattern: RMS {rows[0]['tau_knee_rms_Nm']:.1f} "
        f"(off) to {rows[-1]['tau_knee_rms_Nm']:.1f} N.m (60 N), peak flexion "
        f"{rows[0]['knee_max_deg']:.1f} to {rows[-1]['knee_max_deg']:.1f} deg, largest shift of "
        f"the knee curve against the device-off run "
        f"{max(abs(r['knee_delay_s']) for r in rows) * 1000:.0f} ms (sampling 5 ms). The curves "
        "move much less than the paper's Fig. 10 because the astronaut's PD tracking is stiff "
        "(kp = 200 N.m/rad at the knee): the device's effect shows in the torque more than in "
        "the angle. See fmu-leg/README.md.",
        "",
        "fmpy vs libcosim, largest knee-angle difference per run: "
        + ", ".join(f"{d:.3g} rad" for d in diffs)
        + ".",
        "",
        "Files: `knee.png`, `runs.csv`, `timeseries.csv`.",
    ]
    (OUT / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
