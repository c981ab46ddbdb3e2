"""Plots and summaries of a finished study (``[study] report = "<name>"``).

Every study gets ``summary.md`` (design, counts, failures, the table's first rows); a study
naming a report here also gets that report's plots and tables.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from .names import LEG_JOINT_LABELS
from .study import Study


def _md_table(df: pd.DataFrame, max_rows: int = 20, floatfmt: str = "{:.4g}") -> list[str]:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---:" for _ in cols) + "|"]
    for row in df.head(max_rows).itertuples(index=False):
        cells = []
        for v in row:
            if isinstance(v, float):
                cells.append(floatfmt.format(v))
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    if len(df) > max_rows:
        lines.append(f"| ... {len(df) - max_rows} more rows in results.csv |" + " |" * (len(cols) - 1))
    return lines


def generic(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
    """The summary every study gets."""
    ok = df["status"] == "ok"
    lines = [
        f"# Study `{study.name}`",
        "",
        study.description.strip(),
        "",
        f"Design `{study.design}`, {len(df)} cases, {int(ok.sum())} ok, {int((~ok).sum())} failed. "
        "Table: `results.parquet` / `results.csv` (one row per case); per-case run time: `timing.csv`; "
        "the run (mode, cases per second): `run.json`.",
        "",
        "Factors: "
        + ", ".join(
            f"`{f.name}`"
            + (f" [{f.unit}]" if f.unit else "")
            + (f" ({' '.join(f.description.split())})" if f.description else "")
            for f in study.factors
        ),
        "",
    ]
    if (~ok).any():
        lines += ["## Failed cases", ""]
        for r in df.loc[~ok, ["case", "error"]].itertuples(index=False):
            lines.append(f"- case {r.case}: {r.error}")
        lines.append("")
    return lines, []


def report(study: Study, df: pd.DataFrame, out: Path) -> list[Path]:
    """Writes ``summary.md`` and the study's report files; returns the paths written."""
    out.mkdir(parents=True, exist_ok=True)
    lines, files = generic(study, df, out)
    if study.report:
        fn = REPORTS.get(study.report)
        if fn is None:
            raise ValueError(f"study.report: unknown report {study.report!r} (known: {', '.join(REPORTS)})")
        more, mfiles = fn(study, df, out)
        lines += more
        files += mfiles
    else:
        lines += ["## Results (first rows)", "", *_md_table(df.drop(columns=["error"])), ""]
    summary = out / "summary.md"
    summary.write_text("\n".join(lines) + "\n")
    return [*files, summary]


REPORTS: dict[str, Callable[[Study, pd.DataFrame, Path], tuple[list[str], list[Path]]]] = {}


def _register(name: str):
    def deco(fn):
        REPORTS[name] = fn
        return fn

    return deco


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


_ = np  # numpy is used by the study reports below


def _heat(
    ax,
    data: pd.DataFrame,
    title: str,
    fmt: str = "{:.2f}",
    cmap: str = "RdYlGn",
    vmin=None,
    vmax=None,
    marks: pd.DataFrame | None = None,
):
    """A heat-map of ``data`` (rows = y, columns = x) with the values written in the cells."""
    arr = data.to_numpy(dtype=float)
    im = ax.imshow(arr, origin="lower", aspect="auto", cmap=cmap, vmin=vmin, vmax=vmax)
    ax.set_xticks(range(data.shape[1]), [f"{c:g}" if isinstance(c, float) else str(c) for c in data.columns])
    ax.set_yticks(range(data.shape[0]), [f"{r:g}" if isinstance(r, float) else str(r) for r in data.index])
    for i in range(arr.shape[0]):
        for j in range(arr.shape[1]):
            if np.isfinite(arr[i, j]):
                label = fmt.format(arr[i, j])
                if marks is not None and isinstance(marks.iat[i, j], str) and marks.iat[i, j]:
                    label += "\n" + marks.iat[i, j]
                ax.text(j, i, label, ha="center", va="center", fontsize=7)
    ax.set_title(title, fontsize=9)
    return im


@_register("leg_safety")
def leg_safety(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
    """Safety envelope of the leg: margins to the break torque, limits, breaks; heat-maps."""
    plt = _plt()
    ok = df[df["status"] == "ok"].copy()
    files: list[Path] = []
    lines = ["## Safety envelope", ""]
    if ok.empty:
        return lines + ["No case succeeded: nothing to report.", ""], files
    joints = sorted(int(c.split("[")[1][:-1]) for c in ok.columns if c.startswith("break_margin["))
    names = LEG_JOINT_LABELS

    pj = _peaks_by_joint(ok, joints, names)
    pj.to_csv(out / "peaks_by_joint.csv", index=False, float_format="%.6g")
    files.append(out / "peaks_by_joint.csv")

    # envelope over the plotted factors (study.plot, else the first two), worst over the rest
    ratio = pd.DataFrame({j: ok[f"break_margin[{j}]"] / ok[f"break_torque[{j}]"] for j in joints})
    ok["worst_joint"] = ratio.idxmin(axis=1).astype(int)
    shown = study.plotted()
    fx, fy = shown[0], (shown[1] if len(shown) > 1 else None)
    x, y = fx.name, (fy.name if fy else None)
    env = _envelope(ok, [x] + ([y] if y else []))
    env.to_csv(out / "envelope.csv", index=False, float_format="%.6g")
    files.append(out / "envelope.csv")

    _plot_envelope(plt, study, ok, env, ratio, joints, names, fx, fy, out / "envelope.png")
    files.append(out / "envelope.png")

    worst = ok.loc[ok["min_margin_ratio"].idxmin()]
    wj = int(worst["worst_joint"])
    fac = ", ".join(
        f"{f.name} = {worst[f.name]:g} {f.unit if f.unit != '1' else ''}".rstrip() for f in study.factors
    )
    lines += [
        f"Worst case: case {int(worst['case'])} ({fac}): " + joint_verdict(worst, wj, names),
        "",
        f"- cases with a range-of-motion limit reached: {int(ok['any_limit'].astype(bool).sum())} of {len(ok)}",
        f"- cases with a broken joint: {int(ok['any_broken'].astype(bool).sum())} of {len(ok)}",
        f"- cases where the CCU's safety stop would latch (torque threshold or limit): "
        f"{int(ok['ccu_would_stop'].astype(bool).sum())} of {len(ok)}",
        "",
        "Per joint over all cases (`peaks_by_joint.csv`, N.m):",
        "",
        *_md_table(pj, max_rows=len(pj)),
        "",
        f"Envelope over {x}" + (f" and {y}" if y else "") + " (worst over the other factors; `envelope.csv`, "
        "`envelope.png`):",
        "",
        *_md_table(env, max_rows=40),
        "",
        *device_forces(study, ok),
    ]
    return lines, files


def _peaks_by_joint(ok: pd.DataFrame, joints: list[int], names) -> pd.DataFrame:
    """Per joint over the cases ``ok``: its break torque, the largest peak torques (wall,
    elastic wall, device, human, passive), the smallest break margin, how many cases reached
    a limit or broke it, and the earliest break (N.m, s)."""
    per_joint = []
    for j in joints:
        m = ok[f"break_margin[{j}]"]
        per_joint.append(
            {
                "joint": j,
                "name": names[j - 1] if j <= len(names) else "",
                "break_torque": float(ok[f"break_torque[{j}]"].max()),
                "max_peak_tau_wall": float(ok[f"peak_tau_wall[{j}]"].max()),
                **(
                    {"max_peak_tau_wall_elastic": float(ok[f"peak_tau_wall_elastic[{j}]"].max())}
                    if f"peak_tau_wall_elastic[{j}]" in ok.columns
                    else {}
                ),
                "max_peak_tau_device": float(ok[f"peak_tau_device[{j}]"].max()),
                "max_peak_tau_human": float(ok[f"peak_tau_human[{j}]"].max()),
                "max_peak_tau_passive": float(ok[f"peak_tau_passive[{j}]"].max()),
                "min_break_margin": float(m.min()),
                "cases_limit_reached": int(ok[f"limit_reached[{j}]"].astype(bool).sum()),
                "cases_broken": int(ok[f"broken[{j}]"].astype(bool).sum()),
                **(
                    {"earliest_break_time": float(ok[f"break_time[{j}]"].min())}
                    if f"break_time[{j}]" in ok.columns
                    else {}
                ),
            }
        )
    return pd.DataFrame(per_joint)


def _envelope(ok: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Per value (pair) of the factors ``keys``: the smallest margin ratio, whether any case
    reached a limit, broke a joint or would latch the CCU's stop, and how many cases."""
    return (
        ok.groupby(keys)
        .agg(
            min_margin_ratio=("min_margin_ratio", "min"),
            any_limit=("any_limit", "max"),
            any_broken=("any_broken", "max"),
            ccu_would_stop=("ccu_would_stop", "max"),
            cases=("case", "count"),
        )
        .reset_index()
    )


def _plot_envelope(plt, study: Study, ok: pd.DataFrame, env: pd.DataFrame, ratio: pd.DataFrame, joints: list[int], names, fx, fy, path: Path) -> None:
    """``envelope.png``: the smallest margin ratio over the plotted factors ``fx`` (and
    ``fy``: a heat-map, else a curve), broken and limited cells marked; beside it, per joint
    against ``fx``."""
    x, y = fx.name, (fy.name if fy else None)

    def unit(f) -> str:
        return f" [{f.unit}]" if f.unit and f.unit != "1" else ""

    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    title = "min over joints and other factors of\n(break torque - peak elastic wall torque) / break torque"
    if y:
        grid = env.pivot(index=y, columns=x, values="min_margin_ratio")
        marks = env.assign(
            m=np.where(
                env["any_broken"].astype(bool), "BROKEN", np.where(env["any_limit"].astype(bool), "limit", "")
            )
        ).pivot(index=y, columns=x, values="m")
        im = _heat(axes[0], grid, title, vmin=0.0, vmax=1.0, marks=marks)
        axes[0].set_xlabel(f"{x}{unit(fx)}")
        axes[0].set_ylabel(f"{y}{unit(fy)}")
        fig.colorbar(im, ax=axes[0], label="margin ratio (0 = breaks)")
    else:
        # one factor: the margin ratio against it, a broken or limited point marked
        axes[0].plot(env[x], env["min_margin_ratio"], "o-", color="C0")
        for _, e in env.iterrows():
            mark = "BROKEN" if bool(e["any_broken"]) else "limit" if bool(e["any_limit"]) else ""
            if mark:
                axes[0].annotate(mark, (e[x], e["min_margin_ratio"]), xytext=(0, 6), textcoords="offset points",
                                 ha="center", fontsize=8)
        axes[0].set_ylim(0.0, 1.05)
        axes[0].set_title(title, fontsize=9)
        axes[0].set_xlabel(f"{x}{unit(fx)}")
        axes[0].set_ylabel("margin ratio (0 = breaks)")
        axes[0].grid(alpha=0.3)
    per = pd.DataFrame({x: ok[x], **{j: ratio[j] for j in joints}}).groupby(x).min().T
    per.index = [f"{j} {names[j - 1]}" for j in per.index]
    im2 = _heat(axes[1], per, "min margin ratio per joint (over the other factors)", vmin=0.0, vmax=1.0)
    axes[1].set_xlabel(f"{x}{unit(fx)}")
    fig.colorbar(im2, ax=axes[1], label="margin ratio")
    fig.suptitle(f"{study.name}: {len(ok)} cases; 'limit' = a range-of-motion wall was reached", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


#: Study outputs ``peak_<place>_force``: the largest force of the leg device on the leg at a place.
_DEVICE_FORCE = re.compile(r"^peak_((?:sebs|eapb|alas)_\w+)_force$")


def device_forces(study: Study, ok: pd.DataFrame) -> list[str]:
    """The leg reports' section on the device's forces on the leg (Markdown lines): per place
    the device acts on, the largest of the outputs ``peak_<place>_force`` over the cases of
    ``ok``, the case it came from and that case's factors; no lines when the study has no
    such output."""
    rows = []
    for c in ok.columns:
        m = _DEVICE_FORCE.match(c)
        if not m:
            continue
        k = ok[c].idxmax()
        top = ok.loc[k]
        rows.append(
            {
                "place": m.group(1),
                "max_force_N": float(top[c]),
                "case": int(top["case"]),
                **{f.name: top[f.name] for f in study.factors},
            }
        )
    if not rows:
        return []
    return [
        "Forces of the device on the leg (the largest over each case's run, then over the cases; N):",
        "",
        *_md_table(pd.DataFrame(rows), max_rows=len(rows)),
        "",
    ]


def joint_verdict(row: pd.Series, j: int, names) -> str:
    """The leg reports' sentence on joint ``j`` (1-based; ``names`` its labels, e.g.
    :data:`LEG_JOINT_LABELS`) in the case ``row``: when it broke and the other broken joints
    (a broken joint has no margin), or the margin it kept to its break torque."""
    label = f"joint {j} ({names[j - 1]})"
    brk = float(row[f"break_torque[{j}]"])
    elastic = row.get(f"peak_tau_wall_elastic[{j}]")
    if bool(row.get(f"broken[{j}]", False)):
        t = row.get(f"break_time[{j}]")
        when = f" at t = {float(t):.3f} s" if t is not None and np.isfinite(float(t)) else ""
        others = [
            f"{k} ({names[k - 1]}" + (f", t = {float(row[f'break_time[{k}]']):.3f} s" if f"break_time[{k}]" in row.index else "") + ")"
            for k in range(1, len(names) + 1)
            if k != j and bool(row.get(f"broken[{k}]", False))
        ]
        return (
            f"{label} broke{when}: its elastic wall torque passed its break torque of {brk:.1f} N.m "
            f"(a broken wall holds nothing, so it has no margin); peak wall torque "
            f"{float(row[f'peak_tau_wall[{j}]']):.1f} N.m."
            + (f" Also broken: joints {', '.join(others)}." if others else "")
        )
    return (
        f"{label} keeps a margin of {float(row[f'break_margin[{j}]']):.1f} N.m to its break torque "
        f"({float(row['min_margin_ratio']) * 100:.1f} % of its {brk:.1f} N.m); peak wall torque "
        f"{float(row[f'peak_tau_wall[{j}]']):.1f} N.m"
        + (f", of which elastic (what breaks a wall) {float(elastic):.1f} N.m." if elastic is not None else ".")
    )


FINGERS = ["thumb", "index", "middle", "ring", "little"]


@_register("hand_sizing")
def hand_sizing(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
    """Required tendon force per finger against the factors; the worst case named."""
    plt = _plt()
    ok = df[df["status"] == "ok"].copy()
    files: list[Path] = []
    lines = ["## Required tendon force for 90 % closure", ""]
    if ok.empty:
        return lines + ["No case succeeded: nothing to report.", ""], files
    fnames = [f.name for f in study.factors]
    cols = {f"required_force[{i + 1}]": FINGERS[i] for i in range(5)}
    tab = ok[["case", *fnames, *cols]].rename(columns=cols)
    tab.to_csv(out / "required_force.csv", index=False, float_format="%.6g")
    files.append(out / "required_force.csv")
    ramp_end = float(ok["ramp_end_force"].min())

    stats = []
    for name in FINGERS:
        v = tab[name]
        r = v.dropna()
        stats.append(
            {
                "finger": name,
                "cases_reaching_90%": f"{len(r)} of {len(v)}",
                "min_N": float(r.min()) if len(r) else np.nan,
                "median_N": float(r.median()) if len(r) else np.nan,
                "max_N": float(r.max()) if len(r) else np.nan,
                "median_N_for_80%": float(ok[f"force_80[{FINGERS.index(name) + 1}]"].median())
                if f"force_80[{FINGERS.index(name) + 1}]" in ok
                else np.nan,
                "median_closure_at_ramp_end": float(ok[f"closure_final[{FINGERS.index(name) + 1}]"].median()),
            }
        )
    st = pd.DataFrame(stats)

    fig, axes = plt.subplots(1, len(fnames), figsize=(5 * len(fnames), 4.5), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, f in zip(axes, study.factors, strict=True):
        for i, name in enumerate(FINGERS):
            ax.plot(tab[f.name], tab[name], "o", ms=4, label=name, color=f"C{i}")
            miss = tab[name].isna()
            if miss.any():
                ax.plot(tab.loc[miss, f.name], np.full(int(miss.sum()), ramp_end), "x", color=f"C{i}", ms=7)
        ax.set_xlabel(f"{f.name}" + (f" [{f.unit}]" if f.unit and f.unit != "1" else ""))
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("tendon force for 90 % closure [N]")
    axes[0].axhline(ramp_end, color="k", ls=":", lw=0.8)
    axes[-1].legend(fontsize=8)
    fig.suptitle(
        f"{study.name}: required tendon force per finger ({len(ok)} cases; x at the dotted line: "
        f"not reached by {ramp_end:.0f} N)",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(out / "required_force.png", dpi=120)
    plt.close(fig)
    files.append(out / "required_force.png")

    def describe(row) -> str:
        return ", ".join(
            f"{f.name} = {row[f.name]:.4g}" + (f" {f.unit}" if f.unit and f.unit != "1" else "")
            for f in study.factors
        )

    long = tab.melt(id_vars=["case", *fnames], value_vars=FINGERS, var_name="finger", value_name="force")
    missing = long[long["force"].isna()]
    reached = long.dropna(subset=["force"])
    if not reached.empty:
        w = reached.loc[reached["force"].idxmax()]
        lines.append(
            f"Worst case reached: the **{w['finger']}** in case {int(w['case'])} ({describe(w)}) needs "
            f"**{w['force']:.0f} N**."
        )
    if not missing.empty:
        lines.append("")
        lines.append(
            f"Not reached within the ramp (more than {ramp_end:.0f} N needed, or the finger's geometry "
            f"cannot close that far): {len(missing)} finger-cases; by finger: "
            + ", ".join(
                f"{k} {v}"
                for k, v in missing["finger"].value_counts().reindex(FINGERS).dropna().astype(int).items()
            )
            + "."
        )
        m = missing.sort_values(fnames).iloc[0]
        lines.append(f"For example the {m['finger']} in case {int(m['case'])} ({describe(m)}).")
    lines += [
        "",
        "Per finger over the cases (`required_force.csv`, `required_force.png`):",
        "",
        *_md_table(st, max_rows=5),
        "",
    ]
    # sensitivities: least-squares slope of force on each factor (standardised), fingers that reach
    sens = []
    for name in FINGERS:
        sub = tab.dropna(subset=[name])
        if len(sub) < len(fnames) + 2:
            continue
        X = np.column_stack([np.ones(len(sub))] + [(sub[f] - sub[f].mean()) / sub[f].std() for f in fnames])
        coef, *_ = np.linalg.lstsq(X, sub[name].to_numpy(), rcond=None)
        sens.append(
            {"finger": name, **{f"{f} (N per sd)": float(c) for f, c in zip(fnames, coef[1:], strict=True)}}
        )
    if sens:
        lines += [
            "Linear sensitivity of the required force (least squares on the cases that reach 90 %; "
            "N per standard deviation of the factor in the sample):",
            "",
            *_md_table(pd.DataFrame(sens), max_rows=5),
            "",
        ]
    lines += _pip_lock(study, ok, out, files, plt)
    return lines, files


LONG_FINGERS = FINGERS[1:]


def _pip_lock(study: Study, ok: pd.DataFrame, out: Path, files: list[Path], plt) -> list[str]:
    """Where the PIP of each long finger stops following the tendon force, against the bearing
    height (the paper's "distance of the bearings" effect), if the study records it."""
    if "pip_lock_force[1]" not in ok or "bearing_height" not in ok:
        return []
    cols = {}
    for i, name in enumerate(LONG_FINGERS, start=1):
        cols[f"pip_lock_force[{i}]"] = f"{name}_lock_N"
        cols[f"pip_max[{i}]"] = f"{name}_pip_max_deg"
        cols[f"pip_locked_before_limit[{i}]"] = f"{name}_before_limit"
        cols[f"pip_fall[{i}]"] = f"{name}_pip_fall_deg"
    fnames = [f.name for f in study.factors]
    tab = ok[["case", *fnames, *cols]].rename(columns=cols).sort_values("bearing_height")
    tab.to_csv(out / "pip_lock.csv", index=False, float_format="%.6g")
    files.append(out / "pip_lock.csv")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for i, name in enumerate(LONG_FINGERS):
        before = tab[f"{name}_before_limit"].astype(bool)
        for ax, col in ((axes[0], f"{name}_lock_N"), (axes[1], f"{name}_pip_max_deg")):
            ax.plot(tab.loc[before, "bearing_height"] * 1e3, tab.loc[before, col], "o", ms=4, color=f"C{i + 1}",
                    label=f"{name} (locks before its limit)")
            ax.plot(tab.loc[~before, "bearing_height"] * 1e3, tab.loc[~before, col], "s", ms=4, mfc="none",
                    color=f"C{i + 1}", label=f"{name} (at its Table IV limit)")
    axes[0].set_ylabel("tendon force where the PIP stops [N]")
    axes[1].set_ylabel("largest PIP angle of the ramp [deg]")
    for ax in axes:
        ax.set_xlabel("bearing height [mm]")
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=7)
    fig.suptitle(f"{study.name}: where the PIP locks, against the distance of the bearings ({len(tab)} cases)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "pip_lock.png", dpi=120)
    plt.close(fig)
    files.append(out / "pip_lock.png")
    lo = tab["bearing_height"] <= tab["bearing_height"].median()
    rows = []
    for name in LONG_FINGERS:
        rows.append(
            {
                "finger": name,
                **{
                    f"{label}: cases locking before the limit": f"{int(tab.loc[m, f'{name}_before_limit'].astype(bool).sum())} of {int(m.sum())}"
                    for label, m in (("low half", lo), ("high half", ~lo))
                },
                "median lock force, low half [N]": float(tab.loc[lo, f"{name}_lock_N"].median()),
                "median lock force, high half [N]": float(tab.loc[~lo, f"{name}_lock_N"].median()),
                "median PIP max, low half [deg]": float(tab.loc[lo, f"{name}_pip_max_deg"].median()),
                "median PIP max, high half [deg]": float(tab.loc[~lo, f"{name}_pip_max_deg"].median()),
                "largest PIP fall [deg]": float(tab[f"{name}_pip_fall_deg"].max()),
            }
        )
    split = tab["bearing_height"].median() * 1e3
    return [
        "## Where the PIP locks (`pip_lock.csv`, `pip_lock.png`)",
        "",
        f"Per long finger, split at the median bearing height of the sample ({split:.1f} mm): how many cases "
        "have the PIP stop below its Table IV limit (the tendon, not the end stop, holds it), the tendon force "
        "at which the PIP comes within 1 deg of where it stops (its largest angle or its limit, whichever is "
        "smaller), its largest angle, and the largest fall of the PIP after its peak.",
        "",
        *_md_table(pd.DataFrame(rows), max_rows=4),
        "",
    ]


def _wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion k / n."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


@_register("leg_population")
def leg_population(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
    """Monte Carlo over the population: how often each joint reaches a limit or breaks (with
    95 % intervals), the distribution of the smallest margin ratio, its sensitivity to each
    factor, and the worst case; ``population.png`` plots the margin ratio against every factor."""
    plt = _plt()
    ok = df[df["status"] == "ok"].copy()
    files: list[Path] = []
    lines = ["## Population safety envelope", ""]
    if ok.empty:
        return lines + ["No case succeeded: nothing to report.", ""], files
    names = LEG_JOINT_LABELS
    joints = sorted(int(c.split("[")[1][:-1]) for c in ok.columns if c.startswith("break_margin["))
    n = len(ok)
    rows = []
    for j in joints:
        kb = int(ok[f"broken[{j}]"].astype(bool).sum())
        kl = int(ok[f"limit_reached[{j}]"].astype(bool).sum())
        lo, hi = _wilson(kb, n)
        ratio = ok[f"break_margin[{j}]"] / ok[f"break_torque[{j}]"]
        rows.append(
            {
                "joint": f"{j} {names[j - 1]}",
                "break torque [N.m]": float(ok[f"break_torque[{j}]"].max()),
                "cases limit reached": kl,
                "cases broken": kb,
                "broken: 95 % interval [%]": f"{100 * lo:.2f} to {100 * hi:.2f}",
                "margin ratio 1st percentile": float(np.percentile(ratio, 1)),
                "margin ratio median": float(ratio.median()),
                "earliest break [s]": float(ok[f"break_time[{j}]"].min()) if f"break_time[{j}]" in ok.columns else float("nan"),
            }
        )
    pj = pd.DataFrame(rows)
    pj.to_csv(out / "population_by_joint.csv", index=False, float_format="%.6g")
    files.append(out / "population_by_joint.csv")

    fnames = [f.name for f in study.factors]
    r = ok["min_margin_ratio"].to_numpy(dtype=float)
    z = np.column_stack([(ok[f] - ok[f].mean()) / ok[f].std(ddof=0) for f in fnames])
    coef, *_ = np.linalg.lstsq(np.column_stack([np.ones(n), z]), r, rcond=None)
    broken = ok["any_broken"].astype(bool).to_numpy()
    limit = ok["any_limit"].astype(bool).to_numpy()

    cols = min(3, len(fnames) + 1)
    nrows = int(np.ceil((len(fnames) + 1) / cols))
    fig, axes = plt.subplots(nrows, cols, figsize=(4.3 * cols, 3.4 * nrows), squeeze=False)
    for k, f in enumerate(study.factors):
        ax = axes.flat[k]
        x = ok[f.name].to_numpy(dtype=float)
        ax.scatter(x[~limit], r[~limit], s=5, c="C2", label="no limit reached")
        ax.scatter(x[limit & ~broken], r[limit & ~broken], s=5, c="C0", label="a limit reached")
        ax.scatter(x[broken], r[broken], s=14, c="C3", marker="x", label="a joint broke")
        ax.set_xlabel(f"{f.name}" + (f" [{f.unit}]" if f.unit and f.unit != "1" else ""))
        ax.set_ylabel("smallest margin ratio")
        ax.set_ylim(-0.02, 1.02)
        ax.set_title(f"{coef[k + 1]:+.3f} per SD", fontsize=8)
    ax = axes.flat[len(fnames)]
    ax.hist(r, bins=40, color="C7")
    ax.set_xlabel("smallest margin ratio (0 = a joint broke)")
    ax.set_ylabel("cases")
    for k in range(len(fnames) + 1, nrows * cols):
        axes.flat[k].axis("off")
    axes.flat[0].legend(fontsize=7, loc="lower right")
    fig.suptitle(
        f"{study.name}: {n} Monte Carlo cases; smallest (break torque - peak elastic wall torque) / break torque "
        "over the joints",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(out / "population.png", dpi=110)
    plt.close(fig)
    files.append(out / "population.png")

    worst = ok.loc[ok["min_margin_ratio"].idxmin()]
    ratio = pd.DataFrame({j: worst[f"break_margin[{j}]"] / worst[f"break_torque[{j}]"] for j in joints}, index=[0])
    wj = int(ratio.idxmin(axis=1).iloc[0])
    fac = ", ".join(f"{f.name} = {worst[f.name]:.4g}" + (f" {f.unit}" if f.unit and f.unit != "1" else "") for f in study.factors)
    kb = int(broken.sum())
    lo, hi = _wilson(kb, n)
    lines += [
        f"{n} cases ok. A joint broke in {kb} of {n} cases ({100 * kb / n:.1f} %, 95 % interval "
        f"{100 * lo:.1f} to {100 * hi:.1f} %); a range-of-motion limit was reached in {int(limit.sum())}. "
        f"Smallest margin ratio: 1st percentile {np.percentile(r, 1):.3f}, 5th {np.percentile(r, 5):.3f}, "
        f"median {np.median(r):.3f}.",
        "",
        f"Worst case: case {int(worst['case'])} ({fac}): " + joint_verdict(worst, wj, names),
        "",
        "Linear sensitivity of the smallest margin ratio (change per standard deviation of the factor in the "
        "sample): " + ", ".join(f"{f} {c:+.4f}" for f, c in zip(fnames, coef[1:], strict=True)) + ".",
        "",
        "Per joint (`population_by_joint.csv`; margin ratio = (break torque - peak elastic wall torque) / "
        "break torque, 0 for a broken joint):",
        "",
        *_md_table(pj, max_rows=len(pj)),
        "",
    ]
    return lines, files


@_register("sensitivity")
def sensitivity(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
    """The analysis step of a ``morris`` / ``sobol`` study: ``indices.csv`` (every outcome's
    index of every factor, with the counts of failed and answerless cases), ``sensitivity.png``
    (their weights) and the summary's table (:mod:`sweeplib.sensitivity`)."""
    from .sensitivity import analyse, plot, summary_lines

    idx = analyse(study, df)
    files = [out / "indices.csv"]
    idx.to_csv(files[0], index=False, float_format="%.6g")
    files.append(plot(idx, out / "sensitivity.png", f"{study.name}: weight of each factor on each outcome ({study.design})"))
    return summary_lines(study, idx), files


# --- The answer by stature percentile, for a study with a [population] (sweeplib.population):
# appended to the leg_population and hand_sizing reports. ---

#: Half width (m) of the stature window around each landmark whose cases the table summarises.
STATURE_WINDOW = 0.02


def by_stature(
    study: Study, df: pd.DataFrame, outcomes: dict[str, str], body: tuple[str, ...] = ("body_height", "body_mass")
) -> pd.DataFrame:
    """Per landmark (the 5th-percentile woman to the 95th-percentile man, by stature): the
    cases within +-:data:`STATURE_WINDOW` of its stature (how many, the outcome's median and
    worst) and the least-squares fit of each outcome on the factors and the body, evaluated at
    the landmark's stature and median mass with the other factors at their sample means.
    ``outcomes``: column -> "min" or "max", the worst direction; ``body``: the person's columns
    the model reads (the Hand reads no mass). NaN outcomes (no answer) are left out of the fit
    and counted."""
    from .population import landmarks

    ok = df[df["status"] == "ok"]
    names = [f.name for f in study.factors] + list(body)
    xs = ok[names].to_numpy(dtype=float)
    mean, sd = xs.mean(axis=0), xs.std(axis=0)
    sd[sd == 0] = 1.0
    rows = []
    for lm in landmarks(study.population.population):
        h = lm["stature"]
        near = ok[(ok["body_height"] - h).abs() <= STATURE_WINDOW]
        at = mean.copy()
        person = {"body_height": h, "body_mass": lm["median_mass"]}
        for k, b in enumerate(body):
            at[len(study.factors) + k] = person[b]
        row = {
            "landmark": lm["label"],
            "stature [m]": h,
            "median mass [kg]": lm["median_mass"],
            "cases within 2 cm": len(near),
        }
        for col, worst in outcomes.items():
            y = pd.to_numeric(ok[col], errors="coerce").to_numpy(dtype=float)
            keep = np.isfinite(y)
            fit = np.nan
            if keep.sum() > len(names) + 1:
                x = np.column_stack([np.ones(int(keep.sum())), (xs[keep] - mean) / sd])
                coef, *_ = np.linalg.lstsq(x, y[keep], rcond=None)
                fit = float(coef[0] + ((at - mean) / sd) @ coef[1:])
            v = pd.to_numeric(near[col], errors="coerce")
            row[f"{col}: fit"] = fit
            row[f"{col}: median"] = float(v.median()) if v.notna().any() else np.nan
            row[f"{col}: worst"] = float(v.min() if worst == "min" else v.max()) if v.notna().any() else np.nan
            row[f"{col}: no answer"] = int(v.isna().sum())
        rows.append(row)
    return pd.DataFrame(rows)


def _stature_section(
    study: Study, df: pd.DataFrame, out: Path, outcomes: dict[str, str], label: str, body: tuple[str, ...]
) -> tuple[list[str], list[Path]]:
    ok = df[df["status"] == "ok"]
    if study.population is None or ok.empty:
        return [], []
    plt = _plt()
    tab = by_stature(study, df, outcomes, body)
    tab.to_csv(out / "by_stature.csv", index=False, float_format="%.6g")
    fig, axes = plt.subplots(1, len(outcomes), figsize=(4.2 * len(outcomes), 3.6), squeeze=False)
    man = ok["sex"].to_numpy(dtype=float) > 0.5
    for ax, col in zip(axes.flat, outcomes, strict=True):
        y = pd.to_numeric(ok[col], errors="coerce").to_numpy(dtype=float)
        h = ok["body_height"].to_numpy(dtype=float)
        ax.plot(h[~man], y[~man], "o", ms=3, color="C1", label="women")
        ax.plot(h[man], y[man], "o", ms=3, color="C0", label="men")
        for r in tab.itertuples(index=False):
            ax.axvline(r[1], color="grey", lw=0.6, ls=":")
        ax.set_xlabel("body height [m]")
        ax.set_title(col, fontsize=8)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    pop = study.population
    fig.suptitle(
        f"{study.name}: {label} against stature ({pop.population.name}, {100 * pop.women:.0f} % women); "
        "dotted: 5th/50th/95th-percentile woman and man",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(out / "by_stature.png", dpi=110)
    plt.close(fig)
    show = ["landmark", "stature [m]", "median mass [kg]", "cases within 2 cm"]
    cells = tab[show].copy()
    def g(v: float) -> str:
        return "-" if not np.isfinite(v) else f"{v:.0f}" if abs(v) >= 100 else f"{v:.3g}"

    for col in outcomes:
        cells[col] = [
            f"{g(r[f'{col}: fit'])} ({g(r[f'{col}: median'])} / {g(r[f'{col}: worst'])}"
            + (f", {r[f'{col}: no answer']} no answer" if r[f"{col}: no answer"] else "")
            + ")"
            for _, r in tab.iterrows()
        ]
    names = [f.name for f in study.factors] + list(body)
    sens = []
    for col in outcomes:
        y = pd.to_numeric(ok[col], errors="coerce").to_numpy(dtype=float)
        keep = np.isfinite(y)
        sub = ok.loc[keep, names].to_numpy(dtype=float)
        if keep.sum() <= len(names) + 1:
            continue
        sd = sub.std(axis=0)
        sd[sd == 0] = 1.0
        coef, *_ = np.linalg.lstsq(np.column_stack([np.ones(len(sub)), (sub - sub.mean(axis=0)) / sd]), y[keep], rcond=None)
        sens.append({"outcome": col, **{f"{n} (per SD)": float(c) for n, c in zip(names, coef[1:], strict=True)}})
    lines = [
        "## By stature percentile (`by_stature.csv`, `by_stature.png`)",
        "",
        f"The population: {pop.population.source}; {100 * pop.women:.0f} % women. From the 5th-percentile "
        "woman to the 95th-percentile man (the range NASA designs for), per outcome: the least-squares fit "
        f"on the factors and the body ({', '.join(body)}) at the landmark's stature"
        + (" and median mass" if "body_mass" in body else "")
        + ", the other factors at their "
        f"sample means; in brackets the median / worst of the cases within +-{100 * STATURE_WINDOW:.0f} cm "
        "of that stature.",
        "",
        *_md_table(cells, max_rows=len(cells)),
        "",
        "Linear sensitivity, with the body (least squares on the cases with an answer; change of the outcome "
        "per standard deviation of each factor in the sample):",
        "",
        *_md_table(pd.DataFrame(sens), max_rows=len(sens)),
        "",
    ]
    return lines, [out / "by_stature.csv", out / "by_stature.png"]


def _with_stature(name: str, outcomes: Callable[[pd.DataFrame], dict[str, str]], label: str, body: tuple[str, ...]) -> None:
    base = REPORTS[name]

    def fn(study: Study, df: pd.DataFrame, out: Path) -> tuple[list[str], list[Path]]:
        lines, files = base(study, df, out)
        more, mfiles = _stature_section(study, df, out, outcomes(df), label, body)
        return lines + more, files + mfiles

    fn.__doc__ = base.__doc__
    REPORTS[name] = fn


_with_stature("leg_population", lambda df: {"min_margin_ratio": "min", "peak_tau_human[4]": "max", "peak_tau_device[4]": "max"}, "smallest margin ratio, knee torques", ("body_height", "body_mass"))
_with_stature("hand_sizing", lambda df: {f"required_force[{i + 1}]": "max" for i in range(5)}, "tendon force for 90 % closure", ("body_height",))
