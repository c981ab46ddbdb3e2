"""Plots and summaries of a finished study (``[study] report = "<name>"``).

Every study gets ``summary.md`` (design, counts, failures, the table's first rows); a study
naming a report here also gets that report's plots and tables.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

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
        "Factors: " + ", ".join(
            f"`{f.name}`" + (f" [{f.unit}]" if f.unit else "") + (f" ({f.description})" if f.description else "")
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
    out.mkdir(parents=True, exist_ok=True)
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
