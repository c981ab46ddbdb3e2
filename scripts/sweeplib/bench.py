"""Cases per second of a study for 1 and 2 Dask workers, and the scaling ratio.

    PYTHONPATH=scripts .venv/bin/python -m sweeplib.bench [STUDY] [--cases N] [--repeat R] [--out DIR]

Runs the same cases serially (in this process) and on a LocalCluster of 1 and of 2
single-threaded workers (127.0.0.1), interleaved, ``--repeat`` times each, and reports the
best and the median cases-per-second of each (the clock starts after every worker has imported fmpy and unpacked
the FMUs, and stops when the last result is in; cluster start-up is reported apart). Checks
that every run gives the same table. Writes ``bench.json`` and ``bench.md`` into ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .runner import execute
from .study import load

REPO_ROOT = Path(__file__).resolve().parents[2]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sweeplib.bench", description=__doc__.split("\n\n")[0])
    p.add_argument(
        "study", nargs="?", type=Path, default=REPO_ROOT / "scripts" / "studies" / "leg_safety.toml"
    )
    p.add_argument("--cases", type=int, default=16)
    p.add_argument("--repeat", type=int, default=2)
    p.add_argument("--root", type=Path, default=REPO_ROOT)
    p.add_argument("--out", type=Path, default=REPO_ROOT / "out" / "sweep-bench")
    args = p.parse_args(argv)
    study = load(args.study)
    results = []
    reference = None
    modes = (("serial", 0), ("1 worker", 1), ("2 workers", 2))
    # Interleaved (serial, 1, 2, serial, 1, 2, ...), so that a change of the machine's load
    # from other jobs falls on every mode alike; the load average is recorded with each run.
    for r in range(args.repeat):
        for mode, workers in modes:
            load_before = os.getloadavg()[0]
            t0 = time.perf_counter()
            df, _, info = execute(study, args.root, cases=args.cases, workers=workers)
            wall = time.perf_counter() - t0
            if reference is None:
                reference = df
            else:
                pd.testing.assert_frame_equal(reference, df, check_exact=True)
            rec = {
                "mode": mode,
                "workers": workers,
                "repeat": r + 1,
                "cases": info["cases"],
                "failed": info["failed"],
                "seconds_cases": info["seconds_cases"],
                "cases_per_second": info["cases_per_second"],
                "seconds_setup": info["seconds_setup"],
                "seconds_wall": wall,
                "load_before": load_before,
                "load_after": os.getloadavg()[0],
            }
            print(
                f"{mode:10s} run {r + 1}: {info['cases']} cases in {info['seconds_cases']:.2f} s = "
                f"{info['cases_per_second']:.3f} cases/s (+ {info['seconds_setup']:.1f} s set-up; "
                f"1-min load average {load_before:.1f} -> {rec['load_after']:.1f})",
                flush=True,
            )
            results.append(rec)
    per = {m: [r for r in results if r["mode"] == m] for m, _ in modes}
    best = {m: max(rs, key=lambda r: r["cases_per_second"]) for m, rs in per.items()}
    median = {m: float(np.median([r["cases_per_second"] for r in rs])) for m, rs in per.items()}
    ratio_best = best["2 workers"]["cases_per_second"] / best["1 worker"]["cases_per_second"]
    ratio_median = median["2 workers"] / median["1 worker"]
    loads = [r["load_before"] for r in results] + [r["load_after"] for r in results]
    info = {
        "study": study.name,
        "cases": args.cases,
        "repeat": args.repeat,
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "load_average_1min_range": [min(loads), max(loads)],
        "python": platform.python_version(),
        "runs": results,
        "best_cases_per_second": {m: r["cases_per_second"] for m, r in best.items()},
        "median_cases_per_second": median,
        "scaling_2_over_1_best": ratio_best,
        "scaling_2_over_1_median": ratio_median,
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(info, indent=2) + "\n")
    lines = [
        f"# Sweep benchmark: `{study.name}`, {args.cases} cases, {args.repeat} interleaved repeats",
        "",
        "| run | best cases/s | median cases/s | best: seconds for the cases | set-up s |",
        "|---|---:|---:|---:|---:|",
        *[
            f"| {m} | {r['cases_per_second']:.3f} | {median[m]:.3f} | {r['seconds_cases']:.2f} | "
            f"{r['seconds_setup']:.1f} |"
            for m, r in best.items()
        ],
        "",
        f"Scaling 2 workers / 1 worker: {ratio_best:.2f} (best), {ratio_median:.2f} (median). "
        f"Machine: {info['machine']}, 1-min load average {min(loads):.1f} to {max(loads):.1f} during the runs.",
        "",
    ]
    (args.out / "bench.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
