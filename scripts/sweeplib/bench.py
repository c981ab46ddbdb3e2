"""Cases per second of a study for 1 and 2 Dask workers, and the scaling ratio.

    PYTHONPATH=scripts .venv/bin/python -m sweeplib.bench [STUDY] [--cases N] [--repeat R] [--out DIR]

Runs the same cases serially (in this process), then on a LocalCluster of 1 and of 2
single-threaded workers (127.0.0.1), ``--repeat`` times each, and reports the best
cases-per-second of each (the clock starts after every worker has imported fmpy and unpacked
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

import pandas as pd

from .runner import execute
from .study import load

REPO_ROOT = Path(__file__).resolve().parents[2]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sweeplib.bench", description=__doc__.split("\n\n")[0])
    p.add_argument("study", nargs="?", type=Path, default=REPO_ROOT / "scripts" / "studies" / "leg_safety.toml")
    p.add_argument("--cases", type=int, default=16)
    p.add_argument("--repeat", type=int, default=2)
    p.add_argument("--root", type=Path, default=REPO_ROOT)
    p.add_argument("--out", type=Path, default=REPO_ROOT / "out" / "sweep-bench")
    args = p.parse_args(argv)
    study = load(args.study)
    results = []
    reference = None
    for mode, workers in (("serial", 0), ("1 worker", 1), ("2 workers", 2)):
        for r in range(args.repeat):
            t0 = time.perf_counter()
            df, _, info = execute(study, args.root, cases=args.cases, workers=workers)
            wall = time.perf_counter() - t0
            if reference is None:
                reference = df
            else:
                pd.testing.assert_frame_equal(reference, df, check_exact=True)
            rec = {"mode": mode, "workers": workers, "repeat": r + 1, "cases": info["cases"],
                   "failed": info["failed"], "seconds_cases": info["seconds_cases"],
                   "cases_per_second": info["cases_per_second"], "seconds_setup": info["seconds_setup"],
                   "seconds_wall": wall}
            print(f"{mode:10s} run {r + 1}: {info['cases']} cases in {info['seconds_cases']:.2f} s = "
                  f"{info['cases_per_second']:.3f} cases/s (+ {info['seconds_setup']:.1f} s set-up)", flush=True)
            results.append(rec)
    best = {m: max((r for r in results if r["mode"] == m), key=lambda r: r["cases_per_second"])
            for m in ("serial", "1 worker", "2 workers")}
    ratio = best["2 workers"]["cases_per_second"] / best["1 worker"]["cases_per_second"]
    load1 = os.getloadavg()[0]
    info = {
        "study": study.name, "cases": args.cases, "repeat": args.repeat,
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, load average {load1:.2f} at the end",
        "python": platform.python_version(), "runs": results,
        "best_cases_per_second": {m: r["cases_per_second"] for m, r in best.items()},
        "scaling_2_over_1": ratio,
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(info, indent=2) + "\n")
    lines = [
        f"# Sweep benchmark: `{study.name}`, {args.cases} cases, best of {args.repeat}",
        "",
        "| run | cases/s | seconds for the cases | set-up s |",
        "|---|---:|---:|---:|",
        *[f"| {m} | {r['cases_per_second']:.3f} | {r['seconds_cases']:.2f} | {r['seconds_setup']:.1f} |"
          for m, r in best.items()],
        "",
        f"Scaling 2 workers / 1 worker: {ratio:.2f}. Machine: {info['machine']}.",
        "",
    ]
    (args.out / "bench.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
