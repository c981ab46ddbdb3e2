"""docs/sizing.md: the forces each device needs (the paper's goal 2), with their uncertainty.

The answers come from the two placeholder sensitivity studies (scripts/studies/
hand_sensitivity.toml and leg_sensitivity.toml, Morris designs over every value without a
source in its plausible range, scripts/studies/placeholders.toml): each answer's median and
90 % interval over the studies' cases, and the placeholders it rests on (their Morris weights).
A third, leg_extension_sensitivity.toml, shows how far the placeholders move the paper's Fig. 8.

    .venv/bin/python scripts/sizing.py           # docs/sizing.md and its plots from the committed results
    .venv/bin/python scripts/sizing.py --run     # run the three studies first (scripts/sweep), then
                                       # commit-ready results into docs/sizing/<study>/ and the page
    .venv/bin/python scripts/sizing.py --run --hand-cases 20 --leg-cases 20 --extension-cases 4 --workers 2
    .venv/bin/python scripts/sizing.py --run --only leg_extension_sensitivity

The page is written from docs/sizing/<study>/{results.csv, indices.csv, run.json} (compact:
factors, outcomes, status); it prints the headline line. Failed cases (solver or FMU errors)
are no answers: they are counted and left out. A case without an answer (a finger that does
not reach 90 % by the end of the ramp) counts as a force above the ramp's end.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from stamas import placeholders
from stamas.fidelity import PAPER_LINE

REPO = Path(__file__).resolve().parents[1]

RESULTS = REPO / "docs" / "sizing"
PAGE = REPO / "docs" / "sizing.md"
FINGERS = ["thumb", "index", "middle", "ring", "little"]
FACTORS = [2.0, 2.5, 3.0]
PAPER_LEVELS = [40.0, 50.0, 60.0]
PAPER_HAND = 180.0
HAND_RAMP_END = 1800.0
#: Committed sample sizes (Morris trajectories) of `--run`.
HAND_CASES = 20
LEG_CASES = 20
EXT_CASES = 4
#: Latin hypercube sizes of the answer runs (the answers' medians and intervals).
ANSWER_CASES = {"hand_sensitivity": 100, "leg_sensitivity": 100}
STUDY_CASES = {"hand_sensitivity": HAND_CASES, "leg_sensitivity": LEG_CASES, "leg_extension_sensitivity": EXT_CASES}


def run_studies(cases: dict[str, int], workers: int) -> None:
    env = {**os.environ}
    env.setdefault("PYTHON", sys.executable)
    for name, n in cases.items():
        out = REPO / "out" / "sweep" / name
        cmd = [str(REPO / "scripts" / "sweep"), str(REPO / "scripts" / "studies" / f"{name}.toml"), "--cases", str(n),
               "--workers", str(workers), "--out", str(out), "--no-progress", "--allow-failures"]
        print("+", " ".join(cmd[1:]), flush=True)
        subprocess.run(cmd, check=True, env=env)
        keep(name, out)


def answer_study(name: str, cases: int) -> str:
    """The sensitivity study as a Latin hypercube over the same factors and ranges (its cases
    are a uniform sample of the placeholders' box, for the answers' medians and intervals)."""
    text = (REPO / "scripts" / "studies" / f"{name}.toml").read_text()
    text = text[: text.index("\n[sensitivity]")] + "\n"
    lines = []
    section = ""
    for line in text.splitlines():
        if line.startswith("["):
            section = line.strip()
        if section != "[study]":
            lines.append(line)
            continue
        if line.startswith("design = "):
            line = 'design = "lhs"'
        elif line.startswith("cases = "):
            line = f"cases = {cases}"
        elif line.startswith("report = "):
            continue
        elif line.startswith("name = "):
            line = f'name = "{name}_answer"'
        lines.append(line)
    return "\n".join(lines) + "\n"


def run_answers(cases: dict[str, int], workers: int) -> None:
    """The answer runs: each sensitivity study as a Latin hypercube (answer_study)."""
    env = {**os.environ}
    env.setdefault("PYTHON", sys.executable)
    for name, n in cases.items():
        out = REPO / "out" / "sweep" / f"{name}_answer"
        out.mkdir(parents=True, exist_ok=True)
        study = out / "study.toml"
        study.write_text(answer_study(name, n))
        cmd = [str(REPO / "scripts" / "sweep"), str(study), "--workers", str(workers), "--out", str(out),
               "--root", str(REPO), "--no-progress", "--allow-failures", "--no-report"]
        print("+", " ".join(cmd[1:]), flush=True)
        subprocess.run(cmd, check=True, env=env)
        from stamas.sweeplib.study import load

        s = load(study)
        df = pd.read_csv(out / "results.csv", keep_default_na=False, na_values=[""])
        outs = [c for c in df.columns if c.split("[")[0] in s.outputs]
        dest = RESULTS / name
        dest.mkdir(parents=True, exist_ok=True)
        df[["case", *_case_columns(s, df), *outs, "status", "error"]].to_csv(dest / "answer.csv", index=False, float_format="%.6g")
        run = json.loads((out / "run.json").read_text())
        (dest / "answer_run.json").write_text(json.dumps(run, indent=1) + "\n")


def keep(name: str, out: Path) -> None:
    """Copies a run's compact results (factors, outcomes, status) into docs/sizing/<name>/."""
    from stamas.sweeplib.study import load

    s = load(REPO / "scripts" / "studies" / f"{name}.toml")
    df = pd.read_csv(out / "results.csv", keep_default_na=False, na_values=[""])
    outs = [c for c in df.columns if c.split("[")[0] in s.outputs]
    dest = RESULTS / name
    dest.mkdir(parents=True, exist_ok=True)
    df[["case", *_case_columns(s, df), *outs, "status", "error"]].to_csv(dest / "results.csv", index=False, float_format="%.6g")
    shutil.copy(out / "indices.csv", dest / "indices.csv")
    shutil.copy(out / "sensitivity.png", dest / "sensitivity.png")
    run = json.loads((out / "run.json").read_text())
    (dest / "run.json").write_text(json.dumps(run, indent=1) + "\n")


def _case_columns(s, df: pd.DataFrame) -> list[str]:
    """A study's factor columns and, with a [population], the person's (its uniform numbers in
    a Morris design, and sex, body height and mass, stature percentile)."""
    from stamas.sweeplib import population

    extra = (*population.UNIT_NAMES, *population.COLUMNS) if s.population is not None else ()
    return [f.name for f in s.factors] + [c for c in extra if c in df.columns]


def _dims(name: str) -> int:
    """The number of dimensions of a study's Morris design (its factors, and the person's three
    uniform numbers with a [population])."""
    from stamas.sweeplib.study import load, salib_problem

    return salib_problem(load(REPO / "scripts" / "studies" / f"{name}.toml"))["num_vars"]


def by_stature_lines(
    name: str, df: pd.DataFrame, cols: dict[str, str], labels: dict[str, str], unit: str, body: tuple[str, ...]
) -> list[str]:
    """The answers at the 5th-percentile woman ... 95th-percentile man (sweeplib.reports.by_stature)
    of a study run over the population: the fit at each, and the median of the cases near it."""
    from stamas.sweeplib.reports import STATURE_WINDOW, by_stature
    from stamas.sweeplib.study import load

    s = load(REPO / "scripts" / "studies" / f"{name}.toml")
    if s.population is None or "body_height" not in df.columns:
        return []
    tab = by_stature(s, df, cols, body)
    head = "| person | stature (m) | median mass (kg) | cases within 2 cm | " + " | ".join(labels[c] for c in cols) + " |"
    lines = [head, "|---|---:|---:|---:|" + "---:|" * len(cols)]
    for _, r in tab.iterrows():
        cells = [f"{_n(r[f'{c}: fit'])} ({_n(r[f'{c}: median'])})" for c in cols]
        lines.append(
            f"| {r['landmark']} | {r['stature [m]']:.3f} | {r['median mass [kg]']:.1f} | {int(r['cases within 2 cm'])} | " + " | ".join(cells) + " |"
        )
    return [
        f"By stature percentile ({unit}: the least-squares fit on the factors and the body ({', '.join(body)}) at the",
        "person's stature" + (" and median mass" if "body_mass" in body else "") + ", the placeholders at their sample means; in brackets the median of the cases within",
        f"{100 * STATURE_WINDOW:.0f} cm of that stature; a case without an answer is left out of both):",
        "",
        *lines,
        "",
    ]


def _load(name: str):
    """(answers' table, indices, run): the Latin hypercube's cases when committed, else the
    Morris design's."""
    d = RESULTS / name
    f = d / "answer.csv" if (d / "answer.csv").is_file() else d / "results.csv"
    df = pd.read_csv(f, keep_default_na=False, na_values=[""])
    idx = pd.read_csv(d / "indices.csv")
    run = json.loads((d / ("answer_run.json" if f.name == "answer.csv" else "run.json")).read_text())
    return df, idx, run


def stats(v: pd.Series, no_answer_as: float = np.inf) -> dict:
    """Median and 90 % interval; a missing answer counts as ``no_answer_as`` (above any)."""
    x = pd.to_numeric(v, errors="coerce").to_numpy(dtype=float)
    n_nan = int((~np.isfinite(x)).sum())
    if np.isnan(no_answer_as):
        x = x[np.isfinite(x)]
    else:
        # above every answer: a large stand-in, so that the interpolation stays finite
        x = np.where(np.isfinite(x), x, 1e300)
    q = np.quantile(x, [0.05, 0.5, 0.95], method="linear") if len(x) else [np.nan] * 3
    q = [float(no_answer_as) if v > 1e299 else v for v in q]
    return {"lo": float(q[0]), "median": float(q[1]), "hi": float(q[2]), "n": len(x), "no_answer": n_nan}


def _n(v: float, above: float | None = None) -> str:
    """A value for the page, to whole units (the page's forces: N); no answer (not finite) as
    "> above" when ``above`` (where the search stopped) is given, else "n/a"."""
    if not np.isfinite(v):
        return f"> {above:.0f}" if above is not None else "n/a"
    return f"{v:.0f}"


def rests_on(idx: pd.DataFrame, outcome: str, k: int = 3) -> str:
    g = idx[idx["outcome"] == outcome].sort_values("weight", ascending=False)
    g = g[np.isfinite(g["weight"])]
    if g.empty:
        return "no indices (too few whole trajectories)"
    return ", ".join(f"`{r.factor}` {r.weight:.2f} (mu* {r.mu_star:.3g})" for r in g.head(k).itertuples())


def no_answer_cause(df: pd.DataFrame, col: str, factors: list[str]) -> str:
    """Where the cases without an answer concentrate: the quarter of a factor's range (or, on a
    Morris grid, the level) that holds most of them."""
    na = ~np.isfinite(pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float))
    if not na.any():
        return ""
    best = None
    for f in factors:
        x = df[f].to_numpy(dtype=float)
        lo, hi = float(np.min(x)), float(np.max(x))
        if not hi > lo:
            continue
        q = np.minimum(((x - lo) / (hi - lo) * 4).astype(int), 3)
        for b in range(4):
            at = q == b
            if not at.any():
                continue
            share = na[at].mean()
            cover = na[at].sum() / na.sum()
            key = (cover * share, f, b, share, cover)
            if best is None or key > best:
                best = key
    _, f, b, share, cover = best
    x = df[f].to_numpy(dtype=float)
    lo, hi = float(np.min(x)), float(np.max(x))
    a, c = lo + b * (hi - lo) / 4, lo + (b + 1) * (hi - lo) / 4
    return f"{100 * cover:.0f} % of them with `{f}` in [{a:.4g}, {c:.4g}] (where {100 * share:.0f} % of the cases fail to reach 90 %)"


def _plot_hand(ok: pd.DataFrame, path: Path) -> Path:
    """The hand's plot: the tendon force for 90 % closure per finger over the cases ``ok`` (box and
    every case; no answer drawn on the ramp's end), the paper's 180 N marked. Returns ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    data = []
    for i in range(5):
        x = pd.to_numeric(ok[f"required_force[{i + 1}]"], errors="coerce").to_numpy(dtype=float)
        data.append(np.where(np.isfinite(x), x, HAND_RAMP_END))
    ax.boxplot(data, whis=(5, 95), showfliers=True, tick_labels=FINGERS)
    for i, x in enumerate(data):
        jitter = np.random.default_rng(i).uniform(-0.12, 0.12, len(x))
        ax.plot(np.full(len(x), i + 1) + jitter, x, ".", ms=3, alpha=0.35, color=f"C{i}")
    ax.axhline(PAPER_HAND, color="k", ls="--", lw=1)
    ax.text(5.45, PAPER_HAND, "paper: 180 N", va="bottom", ha="right", fontsize=8)
    ax.axhline(HAND_RAMP_END, color="grey", ls=":", lw=1)
    ax.text(0.55, HAND_RAMP_END, f"on this line: 90 % not reached by {HAND_RAMP_END:.0f} N", va="bottom", ha="left", fontsize=7, color="grey")
    ax.set_ylim(0, HAND_RAMP_END * 1.07)
    ax.set_ylabel("tendon force for 90 % closure (N)")
    ax.set_title("Hand: tendon force per finger over the placeholders' ranges\n(box: median, quartiles; whiskers 5-95 %)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _plot_leg(ok: pd.DataFrame, path: Path) -> Path:
    """The leg's plot: the band force each of the paper's resistance factors needs over the cases
    ``ok`` (left; the paper's levels and the device's rating marked), and every case's resistance
    factor against the force with the median and the paper's points (right). Returns ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    ax = axes[0]
    data = [pd.to_numeric(ok[f"force_needed[{k + 1}]"], errors="coerce").dropna().to_numpy() for k in range(3)]
    ax.boxplot(data, whis=(5, 95), tick_labels=[f"x{p:g}" for p in FACTORS])
    for k, x in enumerate(data):
        jitter = np.random.default_rng(k).uniform(-0.12, 0.12, len(x))
        ax.plot(np.full(len(x), k + 1) + jitter, x, ".", ms=3, alpha=0.35, color=f"C{k}")
        ax.plot([k + 0.7, k + 1.3], [PAPER_LEVELS[k]] * 2, "k--", lw=1.2)
    ax.plot([], [], "k--", label="paper: 40 / 50 / 60 N")
    ax.axhline(150.0, color="r", ls=":", lw=1, label="device rating 150 N")
    ax.set_ylabel("band force needed (N)")
    ax.set_xlabel("resistance factor for walking")
    ax.legend(fontsize=8)
    ax.set_title("Leg: band force for the paper's factors", fontsize=9)
    ax = axes[1]
    forces = [0.0, 40.0, 50.0, 60.0, 120.0]
    for _, r in ok.iterrows():
        ys = [1.0] + [r[f"resistance[{k}]"] for k in range(1, 5)]
        ax.plot(forces, ys, "-", color="C0", alpha=0.15, lw=0.8)
    med = [1.0] + [float(pd.to_numeric(ok[f"resistance[{k}]"], errors="coerce").median()) for k in range(1, 5)]
    ax.plot(forces, med, "o-", color="C0", lw=2, label="model, median")
    ax.plot(PAPER_LEVELS, FACTORS, "ks", label="paper")
    ax.set_xlabel("band force command (N)")
    ax.set_ylabel("resistance factor (opposing work at the knee)")
    ax.legend(fontsize=8)
    ax.set_title("Resistance against band force, every case", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


@dataclass(frozen=True)
class _Study:
    """One study's committed results as the page reads them (:func:`_load`)."""

    df: pd.DataFrame  # every case of the answers' table
    ok: pd.DataFrame  # the cases with status ok (the others are no answers)
    idx: pd.DataFrame  # the Morris indices
    run: dict  # the run's record (design, cases, time)


def _study(name: str) -> _Study:
    """The study's answers' table, its ok cases, its indices and its run record."""
    df, idx, run = _load(name)
    return _Study(df, df[df["status"] == "ok"], idx, run)


def _counts(st: _Study) -> str:
    """The cases behind a study's answers: its design, how many, how many failed."""
    df, run = st.df, st.run
    ok = int((df["status"] == "ok").sum())
    what = "the answers from a Latin hypercube of its factors" if run.get("design") == "lhs" else "the answers from its Morris design"
    return f"{what}, {len(df)} cases, {ok} ok, {len(df) - ok} failed (solver or FMU errors, left out)"


def _hand_forces(hok: pd.DataFrame) -> list[dict]:
    """Each finger's tendon force for 90 % closure (median, interval; no answer above the ramp)."""
    return [stats(hok[f"required_force[{i + 1}]"]) for i in range(5)]


def _leg_forces(lok: pd.DataFrame) -> list[dict]:
    """The band force each of the paper's resistance factors needs (median, interval)."""
    return [stats(lok[f"force_needed[{k + 1}]"]) for k in range(3)]


def _findings(hok: pd.DataFrame, lok: pd.DataFrame, hs: list[dict], ls: list[dict]) -> list[str]:
    """The page's "What follows" paragraph: what the answers say against the paper's numbers,
    with Fig. 8's knee change when the leg extension study is committed."""
    mid180 = stats(hok["closure_180[3]"], np.nan)
    long180 = max(float(pd.to_numeric(hok[f"closure_180[{i}]"], errors="coerce").max()) for i in (2, 3, 4, 5))
    findings = [
        "**What follows.** "
        f"(1) The paper's 180 N nearly closes no long finger here: at 180 N the middle finger's closure is "
        f"{mid180['median']:.2f} [{mid180['lo']:.2f}, {mid180['hi']:.2f}], at most {long180:.2f} for any long finger in any case; "
        f"90 % needs {_n(hs[2]['median'], HAND_RAMP_END)} N (median) for the middle finger and the answer is decided by "
        "where the palm bearing sits (`tendon.metacarpal_fraction`) and how far the bearings stand from the bones: values "
        "no source gives. (2) The walking levels need more band force than the paper's 40 / 50 / 60 N for the factors "
        f"2 / 2.5 / 3 (medians {_n(ls[0]['median'])} / {_n(ls[1]['median'])} / {_n(ls[2]['median'])} N); the band's routing and "
        "how compliant the walker is decide by how much, and x3 lies beyond the device's 150 N in "
        f"{int((pd.to_numeric(lok['force_needed[3]'], errors='coerce') > 150).sum())} of {len(lok)} cases.",
    ]
    if (RESULTS / "leg_extension_sensitivity" / "results.csv").is_file():
        e = pd.read_csv(RESULTS / "leg_extension_sensitivity" / "results.csv")
        e = e[e["status"] == "ok"]
        kc = stats(e["knee_change"], np.nan)
        findings[0] += (
            f" (3) Fig. 8's \"angle decrease\" from 40 to 80 N: the knee moves by {kc['median']:+.1f} deg "
            f"[{kc['lo']:+.1f}, {kc['hi']:+.1f}] over the placeholders; the guides' distance behind the knee decides "
            "whether the band can pull the knee off its extension wall (below)."
        )
    return findings


def _headline(hs: list[dict], ls: list[dict]) -> str:
    """The one line `scripts/sizing.py` prints: every finger's force and every factor's."""
    return (
        "Sizing (median [90 % interval] over the placeholders' ranges): tendon force for 90 % closure "
        + ", ".join(f"{f} {_n(s['median'], HAND_RAMP_END)} [{_n(s['lo'], HAND_RAMP_END)}, {_n(s['hi'], HAND_RAMP_END)}] N" for f, s in zip(FINGERS, hs))
        + f" (paper: up to {PAPER_HAND:.0f} N); band force for walking resistance "
        + ", ".join(f"x{p:g} {_n(s['median'])} [{_n(s['lo'])}, {_n(s['hi'])}] N" for p, s in zip(FACTORS, ls))
        + " (paper: 40 / 50 / 60 N)"
    )


def _intro_lines(headline: str, findings: list[str]) -> list[str]:
    """The page's title, what it answers and how, its headline and findings."""
    return [
        "# Sizing: the forces each device needs, with their uncertainty",
        "",
        PAPER_LINE,
        "",
        "Generated by `scripts/sizing.py` from the committed study results in `docs/sizing/` (`scripts/demo`",
        "writes it and prints its headline); do not edit by hand.",
        "",
        "The paper's goal 2 is to \"determine the required actuator forces for each targeted application\";",
        "its answers are \"forces of up to 180 N for the hand exoskeleton\" and, for walking, band forces of",
        "40, 50 and 60 N \"chosen to increase the resistance for walking by a factor of 2, 2.5 and 3\".",
        "Our FMUs answer the same questions, but the answers rest on values no source gives",
        "([placeholders.md](placeholders.md), the register `scripts/studies/placeholders.toml`). So each",
        "answer here is a distribution over those values' plausible ranges: its median and 90 % interval",
        "(5th to 95th percentile) over a Latin hypercube that samples every placeholder uniformly over its",
        "range (`docs/sizing/*/answer.csv`: the sensitivity study's run with `design = \"lhs\"`), and beside",
        "it the placeholders it rests on: their weight mu* / max mu* from the study's Morris design (SALib;",
        "1: the strongest; the full tables in `docs/sizing/*/indices.csv`, the heat maps below). The",
        "Morris design's own points are no uniform sample (4 levels per factor, one factor moved at a",
        "time): two such designs of the same ranges gave medians up to 270 N apart for the little finger. Values with a source (the paper's Tables I-V, Winter's gait, the ANSUR II",
        "median hand, the cadaver knee and ankle moments, the Dynalloy wire) stay at their values.",
        "",
        "**Headline.** " + headline + ".",
        "",
        *findings,
        "",
    ]


def _hand_lines(hand: _Study, hs: list[dict]) -> list[str]:
    """The hand's section: each finger's force for 90 % closure, its closure at 180 N and at the
    ramp's end, where the cases without an answer lie, by stature, the PIP fall, the plots."""
    hdf, hok, hidx = hand.df, hand.ok, hand.idx
    c180 = [stats(hok[f"closure_180[{i + 1}]"], no_answer_as=np.nan) for i in range(5)]
    lines = [
        "## Hand: tendon force for 90 % closure",
        "",
        f"`scripts/studies/hand_sensitivity.toml`: {_counts(hand)}. The passive astronaut (no finger",
        "torque, the worst case for the actuator) in the EVA glove at 29.6 kPa, every tendon ramped from 0",
        f"at 60 N/s to {HAND_RAMP_END:.0f} N; the force is the tendon's when the finger's flexion joints",
        "have travelled 90 % of the way from the relaxed pose to Table IV's limits. "
        + ("The hands of ANSUR II's women and men (the population below)." if "body_height" in hdf.columns else "Median hand (0.193 m)."),
        "",
        "A finger that does not reach 90 % by the ramp's end has no force for 90 %: it counts as more",
        "than 1800 N in the median and interval (shown as \"> 1800\"), and the Morris indices of the force",
        "leave its trajectory out; the closure at 1800 N is defined in every case, so its indices use all.",
        "",
        "| finger | median (N) | 90 % interval (N) | no 90 % by 1800 N | the paper | rests on (Morris weight, mu* in N) | closure at 180 N, median [90 %] | closure at 1800 N, median [90 %]; rests on |",
        "|---|---:|---|---:|---|---|---|---|",
    ]
    hfactors = [c for c in hdf.columns if c.startswith("hand_")]
    causes = []
    for i, f in enumerate(FINGERS):
        s, c = hs[i], c180[i]
        ce = stats(hok[f"closure_end[{i + 1}]"], np.nan) if f"closure_end[{i + 1}]" in hok else None
        cetxt = f"{ce['median']:.2f} [{ce['lo']:.2f}, {ce['hi']:.2f}]; {rests_on(hidx, f'closure_end[{i + 1}]', 2)}" if ce else "n/a"
        lines.append(
            f"| {f} | {_n(s['median'], HAND_RAMP_END)} | {_n(s['lo'], HAND_RAMP_END)} to {_n(s['hi'], HAND_RAMP_END)} | {s['no_answer']} of {s['n']} | "
            f"up to 180 N (middle finger shown) | {rests_on(hidx, f'required_force[{i + 1}]')} | {c['median']:.2f} [{c['lo']:.2f}, {c['hi']:.2f}] | {cetxt} |"
        )
        cause = no_answer_cause(hok, f"required_force[{i + 1}]", hfactors)
        if cause:
            causes.append(f"{f} {s['no_answer']} ({cause})")
    if causes:
        lines += ["", "Cases that never reach 90 % closure: " + "; ".join(causes) + "."]
    return lines + [
        "",
        *by_stature_lines("hand_sensitivity", hdf, {f"required_force[{i + 1}]": "max" for i in range(5)},
                          {f"required_force[{i + 1}]": f"{f} (N)" for i, f in enumerate(FINGERS)}, "tendon force for 90 % closure",
                          ("body_height",)),
        "![Hand: tendon force per finger](sizing/hand_forces.png)",
        "",
        "PIP fall back by the end of the ramp (Fig. 12, \"for the case of the PIP angle it will decrease\"), deg:",
        ", ".join(
            f"{f} {stats(hok[f'pip_fall[{k + 1}]'], np.nan)['median']:.1f} [{stats(hok[f'pip_fall[{k + 1}]'], np.nan)['lo']:.1f}, "
            f"{stats(hok[f'pip_fall[{k + 1}]'], np.nan)['hi']:.1f}] (rests on {rests_on(hidx, f'pip_fall[{k + 1}]', 2)})"
            for k, f in enumerate(FINGERS[1:])
        )
        + ".",
        "",
        "![Hand: weight of each placeholder on each outcome](sizing/hand_sensitivity/sensitivity.png)",
        "",
    ]


def _leg_lines(leg: _Study, ls: list[dict]) -> list[str]:
    """The leg's section: the band force for each of the paper's resistance factors, by stature,
    the rise of the human's knee torque, the plots."""
    ldf, lok, lidx = leg.df, leg.ok, leg.idx
    rise = [stats(lok[f"torque_rms_rise[{k + 1}]"], no_answer_as=np.nan) for k in range(3)]
    extra = [int(pd.to_numeric(lok[f"force_extrapolated[{k + 1}]"].replace({"True": 1, "False": 0}), errors="coerce").fillna(0).sum())
             for k in range(3)]
    lines = [
        "## Leg: band force for the paper's resistance factors",
        "",
        f"`scripts/studies/leg_sensitivity.toml`: {_counts(leg)}. The paper's walk (Fig. 9/10):",
        "the compliant walker (Astronaut.fmu mode 3: the device-off walk's feed-forward torques plus",
        "`compliant_gain` of the PD gains) in microgravity, the band command stepped at heel strikes",
        "from device off to 40, 50, 60 and 120 N. The resistance factor is",
        "`scripts/experiments/leg_walking.py`'s: the work per gait cycle the knee's loads take out of its",
        "motion, relative to device off. The force each factor needs is interpolated between the levels",
        "(beyond 120 N extrapolated along the 60-120 N segment).",
        "",
        "| resistance factor | the paper's force | median (N) | 90 % interval (N) | cases extrapolated beyond 120 N | rests on (Morris weight) |",
        "|---|---:|---:|---|---:|---|",
    ]
    for k, p in enumerate(FACTORS):
        s = ls[k]
        lines.append(
            f"| x{p:g} | {PAPER_LEVELS[k]:.0f} N | {_n(s['median'])} | {_n(s['lo'])} to {_n(s['hi'])} | {extra[k]} of {s['n']} | "
            f"{rests_on(lidx, f'force_needed[{k + 1}]')} |"
        )
    return lines + [
        "",
        *by_stature_lines("leg_sensitivity", ldf, {f"force_needed[{k + 1}]": "max" for k in range(3)},
                          {f"force_needed[{k + 1}]": f"x{p:g} (N)" for k, p in enumerate(FACTORS)}, "band force for the factor",
                          ("body_height", "body_mass")),
        "Rise of the human's knee torque RMS (the paper: the astronaut \"is impelled to apply higher torque",
        "to the knee joint\") at the paper's forces: "
        + ", ".join(
            f"{PAPER_LEVELS[k]:.0f} N {100 * rise[k]['median']:+.1f} % [{100 * rise[k]['lo']:+.1f}, {100 * rise[k]['hi']:+.1f}] "
            f"(rests on {rests_on(lidx, f'torque_rms_rise[{k + 1}]', 2)})"
            for k in range(3)
        )
        + f"; at 120 N {100 * stats(lok['torque_rms_rise[4]'], np.nan)['median']:+.1f} % "
        f"[{100 * stats(lok['torque_rms_rise[4]'], np.nan)['lo']:+.1f}, {100 * stats(lok['torque_rms_rise[4]'], np.nan)['hi']:+.1f}]. "
        "Read as the walker's torque, the paper's factors of 2 to 3 are far out of reach of the device's "
        "150 N; the resistance factor above is the measure the levels can meet.",
        "",
        "![Leg: band force for the paper's factors](sizing/leg_forces.png)",
        "",
        "![Leg: weight of each placeholder on each outcome](sizing/leg_sensitivity/sensitivity.png)",
        "",
    ]


#: The Fig. 8 study's table: label, outcome column, what the paper says.
_EXTENSION_ROWS = [
    ("steady state, hip flexion (deg)", "steady_state[1]", "47"),
    ("steady state, knee (deg)", "steady_state[2]", "-38"),
    ("steady state, ankle flexion (deg)", "steady_state[3]", "-27"),
    ("steady state, toes (deg)", "steady_state[4]", "0"),
    ("knee at 40 N, human 14 N.m (deg)", "knee_angle[1]", "leg almost fully extended (Fig. 7 right)"),
    ("knee at 80 N (deg)", "knee_angle[3]", "lower than at 40 N"),
    ("knee change 40 -> 80 N (deg)", "knee_change", "negative (\"an angle decrease\")"),
    ("band force at 40 N (N)", "band_force[1]", "about the command, almost fully extended"),
    ("band force at 80 N (N)", "band_force[3]", "about the command"),
    ("device knee torque at 40 N (N.m)", "device_knee_torque[1]", "not given"),
    ("device knee torque at 80 N (N.m)", "device_knee_torque[3]", "higher than at 40 N"),
]


def _extension_lines(ext: _Study) -> list[str]:
    """The leg extension study's section: how far the placeholders move Fig. 8's outcomes."""
    lines = [
        "## Leg: the paper's leg extension (Fig. 8) over the placeholders",
        "",
        f"`scripts/studies/leg_extension_sensitivity.toml`: {_counts(ext)}. The run of",
        "`scripts/experiments/leg_extension.py`, compressed (steady state at 20 s under 50 N.m at the hip in",
        "earth gravity, then 40 N with the human's knee torque ramped to 14 N.m, 60 N, 80 N; no cooling",
        "tail). Not a sizing answer: how much of Fig. 8 the placeholders can move.",
        "",
        "| outcome | median [90 % interval] | the paper | rests on (Morris weight) |",
        "|---|---|---|---|",
    ]
    for label, col, paper in _EXTENSION_ROWS:
        st = stats(ext.ok[col], np.nan)
        lines.append(f"| {label} | {st['median']:.2f} [{st['lo']:.2f}, {st['hi']:.2f}] | {paper} | {rests_on(ext.idx, col)} |")
    return lines + [
        "",
        "![Leg extension: weight of each placeholder on each outcome](sizing/leg_extension_sensitivity/sensitivity.png)",
        "",
    ]


def _rests_on_lines(studies: list[tuple[str, pd.DataFrame]]) -> list[str]:
    """The placeholders each study's answers rest on, ranked by their largest Morris weight."""
    lines = [
        "## What the answers rest on",
        "",
    ]
    answers = {"hand_sensitivity": "required_force", "leg_sensitivity": "force_needed"}
    lines += [
        "The placeholders ranked by their largest weight on the study's sizing answers (the hand's",
        "tendon forces for 90 % closure, the leg's band forces for the factors; the Fig. 8 study: on",
        "any of its outcomes). mu* is in the outcome's unit (N, deg) per the factor's whole range.",
        "",
    ]
    for name, idx in studies:
        if name in answers:
            idx = idx[idx["outcome"].str.startswith(answers[name])]
        top = idx.groupby("factor")["weight"].max().sort_values(ascending=False)
        lines.append(
            f"- `{name}`: "
            + ", ".join(f"`{f}` {w:.2f}" for f, w in top.items() if np.isfinite(w))
            + "."
        )
    return lines + [
        "",
        "A placeholder with a large weight decides the answer as much as anything the paper gives: it",
        "is where a source (a measurement of the HEMS or the SEBS, a glove test) would narrow the",
        "interval most. [placeholders.md](placeholders.md) lists for each what was searched for.",
        "",
    ]


def _reproduce_lines() -> list[str]:
    """The commands that rebuild the page and its studies, and what the committed runs took."""
    runs = {n: json.loads((RESULTS / n / "run.json").read_text()) for n in STUDY_CASES if (RESULTS / n / "run.json").is_file()}
    answer_runs = {
        n: json.loads((RESULTS / n / "answer_run.json").read_text()) for n in ANSWER_CASES if (RESULTS / n / "answer_run.json").is_file()
    }
    return [
        "## How to reproduce",
        "",
        "```sh",
        ".venv/bin/python scripts/sizing.py         # this page from the committed results (scripts/demo runs it)",
        f"scripts/sweep scripts/studies/hand_sensitivity.toml --cases {HAND_CASES}   # one study, into out/sweep/",
        f".venv/bin/python scripts/sizing.py --run   # the three studies at the committed sizes, then this page",
        "```",
        "",
        "Committed runs (Morris trajectories N, cases N (d + 1), the time the cases took; 2 Dask workers on",
        "the 2-core machine, shared with other jobs at the time, so an idle machine is faster):",
        "",
        *[
            f"- `{n}`: N = {r.get('cases', 0) // (_dims(n) + 1)}, {r.get('cases')} cases in {r.get('seconds_cases', float('nan')):.0f} s ({r.get('cases_per_second', float('nan')):.2f} cases/s)"
            for n, r in runs.items()
        ],
        *[
            f"- `{n}` as a Latin hypercube (the answers): {r.get('cases')} cases in {r.get('seconds_cases', float('nan')):.0f} s "
            f"({r.get('cases_per_second', float('nan')):.2f} cases/s); `.venv/bin/python scripts/sizing.py --answers` reruns these"
            for n, r in answer_runs.items()
        ],
        "",
    ]


def _population_lines(hdf: pd.DataFrame, ldf: pd.DataFrame) -> list[str]:
    """Which studies draw their astronauts from ANSUR II's population, and what that covers."""
    drawn = [n for n, d in (("hand", hdf), ("leg", ldf)) if "body_height" in d.columns]
    if not drawn:
        return [
            "**The astronaut population (to come).** These answers are for the median male hand (0.193 m)",
            "and Table I/II's leg.",
            "",
        ]
    return [
        "**The astronaut population.** "
        + (
            "Both studies draw"
            if len(drawn) == 2
            else f"The {drawn[0]} study draws"
        )
        + " one person per case from ANSUR II's women and men, half of each",
        "(`[population]`; docs/sweep.md, \"Populations\": body height and mass jointly), and the FMUs",
        "scale themselves from them (`scaling` = `from_body`: the Hand its hand length, the Leg its",
        "segments and the band's attachment points). In the Morris designs the person's three uniform",
        "numbers are factors (`population_sex`, `population_stature`, `population_mass`, with weights of",
        "their own above), in the answers' Latin hypercubes three more strata: the intervals cover the",
        "population as well as the placeholders."
        + ("" if len(drawn) == 2 else (
            " The hand's answers are still for the median male hand (0.193 m)." if drawn == ["leg"]
            else " The leg's answers are still for Table I/II's leg.")),
        "",
    ]


def page(plots: bool = True) -> tuple[str, str]:
    """(docs/sizing.md, headline line); with ``plots``, also writes the page's two plots."""
    hand, leg = _study("hand_sensitivity"), _study("leg_sensitivity")
    if plots:
        _plot_hand(hand.ok, RESULTS / "hand_forces.png")
        _plot_leg(leg.ok, RESULTS / "leg_forces.png")
    hs, ls = _hand_forces(hand.ok), _leg_forces(leg.ok)
    headline = _headline(hs, ls)
    lines = _intro_lines(headline, _findings(hand.ok, leg.ok, hs, ls)) + _hand_lines(hand, hs) + _leg_lines(leg, ls)
    studies = [("hand_sensitivity", hand.idx), ("leg_sensitivity", leg.idx)]
    if (RESULTS / "leg_extension_sensitivity" / "results.csv").is_file():
        ext = _study("leg_extension_sensitivity")
        studies.append(("leg_extension_sensitivity", ext.idx))
        lines += _extension_lines(ext)
    lines += _rests_on_lines(studies) + _reproduce_lines() + _population_lines(hand.df, leg.df)
    return "\n".join(lines), headline


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", action="store_true", help="run both studies first (scripts/sweep)")
    ap.add_argument("--hand-cases", type=int, default=HAND_CASES)
    ap.add_argument("--leg-cases", type=int, default=LEG_CASES)
    ap.add_argument("--extension-cases", type=int, default=EXT_CASES)
    ap.add_argument("--answers", action="store_true", help="run only the answer runs (Latin hypercubes)")
    ap.add_argument("--only", choices=sorted(STUDY_CASES), action="append", help="with --run: run only these studies")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    if a.run or a.answers:
        run_answers({k: v for k, v in ANSWER_CASES.items() if not a.only or k in a.only}, a.workers)
    if a.run:
        cases = {"hand_sensitivity": a.hand_cases, "leg_sensitivity": a.leg_cases, "leg_extension_sensitivity": a.extension_cases}
        run_studies({k: v for k, v in cases.items() if not a.only or k in a.only}, a.workers)
    text, headline = page()
    PAGE.write_text(text)
    (REPO / "docs" / "placeholders.md").write_text(placeholders.render(placeholders.load()))
    print(f"wrote {PAGE.relative_to(REPO)}, docs/placeholders.md")
    print(headline)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
