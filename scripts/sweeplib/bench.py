"""How much a study's master costs on top of its FMUs, and how the cases scale over workers.

    PYTHONPATH=scripts .venv/bin/python -m sweeplib.bench [STUDY] [--cases N] [--repeat R]
        [--scaling-cases M] [--out DIR] [--bulk] [--calls K] [--batch B] [--measures K] [--bare K]

1. **Per-case overhead ratio.** For each of ``--cases`` cases, in this process and
   interleaved: the case on libcosim (the default master: load, initialize, step, record,
   extract its row; the whole case), the case on fmpy's loop, and the same case's FMUs stepped
   through their C ABI: fmpy's set-up, then every ``fmi2DoStep`` called through ctypes and
   timed on its own (the timer's and ctypes' own cost, measured right after around
   ``fmi2GetTypesPlatform``, is subtracted). The ratio of a case is its seconds over its
   FMUs' doStep seconds; the report gives the median over the cases for each master. Each
   master's row is checked against the others' (1e-9 relative).
   Then the same cases again on libcosim, ``--batch`` to an execution (default: the batch
   of ``scripts/sweep``): a batch's seconds over its cases, over their mean doStep seconds.
   With ``--measures K``, K cases each with :data:`sweeplib.native.VIEW` and
   :data:`sweeplib.native.PIN` off and on (four runs a case, interleaved): what each saves.
   With ``--bare K``, K runs of libcosim alone (``scripts/ssp/leg_coupling.ssd``, 4,000
   steps in one call, no observer), each as is and pinned: libcosim's own floor.
   With ``--bulk``, each case also runs on libcosim's bulk path (:data:`sweeplib.native.BULK`:
   all steps in one ``cosim_execution_step`` call, the recording read back afterwards),
   interleaved with the others, its row checked against fmpy's.
   With ``--calls K``, afterwards, K cases on each libcosim path with libcosimc's main calls
   timed one by one (loading, stepping, bulk reads, destroying; the timing wrapper costs
   about a microsecond per call): where a case's time goes.
2. **Scaling.** ``--scaling-cases`` cases on a LocalCluster of 1 and of 2 single-threaded
   workers (libcosim, ``scripts/sweep``'s default batch), ``--repeat`` interleaved times: best and median cases per second and
   the ratio 2 / 1 (the clock starts when every worker has loaded the FMUs).

Writes ``bench.json`` and ``bench.md`` into ``--out``, with the 1-minute load average before
and after each measurement (the machine may be shared).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .cosim import _CLOSING, run_case, simulate, warm_up
from . import native
from .native import run_batch, warm_up_native
from .runner import DEFAULT_BATCH, execute, fmu_refs
from .study import load

REPO_ROOT = Path(__file__).resolve().parents[2]


def cabi_case(spec, factors, fmus) -> dict:
    """The FMUs' own doStep time of one case (see the module doc), and its row."""
    timing: dict = {}
    log: list[str] = []
    t0 = time.perf_counter()
    try:
        row = simulate(spec, factors, fmus, log, timing=timing)
    finally:
        if _CLOSING in log:
            log.remove(_CLOSING)
    wall = time.perf_counter() - t0
    own = (timing["dostep_ns"] - timing["calls"] * timing["call_overhead_ns"]) * 1e-9
    return {
        "row": row,
        "dostep_seconds": own,
        "dostep_seconds_timed": timing["dostep_ns"] * 1e-9,
        "calls": timing["calls"],
        "call_overhead_ns": timing["call_overhead_ns"],
        "wall_seconds": wall,
    }


def _close(a: dict, b: dict) -> list[str]:
    bad = []
    for k, x in a.items():
        y = b.get(k)
        if isinstance(x, float) and isinstance(y, float):
            if math.isnan(x) and math.isnan(y):
                continue
            if abs(x - y) > max(1e-12, 1e-9 * max(abs(x), abs(y))):
                bad.append(k)
        elif x != y:
            bad.append(k)
    return bad


def _bulk_case(spec, i, f, refs):
    """The case on libcosim's bulk path (its seconds, row and the path taken)."""
    old, native.BULK = native.BULK, True
    try:
        t = time.perf_counter()
        [(row, meta)] = run_batch(spec, [(i, f)], refs)
        return time.perf_counter() - t, row, meta.get("stepping")
    finally:
        native.BULK = old


_TIMED = {
    "ssp": "load (cosim_ssp_fixed_step_execution_create)",
    "step": "cosim_execution_step",
    "get_real": "per-step reads (cosim_observer_slave_get_real)",
    "get_bool": "per-step reads (cosim_observer_slave_get_boolean)",
    "real_samples": "bulk reads (cosim_observer_slave_get_real_samples)",
    "observer_destroy": "cosim_observer_destroy",
    "destroy": "cosim_execution_destroy",
}


def calls(study, root: Path, cases: int) -> list[dict]:
    """``cases`` cases on each libcosim path (per step, bulk), libcosimc's calls timed."""
    spec = study.spec(root)
    refs = fmu_refs(study, root, "upload")
    warm_up_native(refs)
    lib = native._lib()
    acc: dict[str, list[float]] = {}
    saved = {k: getattr(lib, k) for k in _TIMED}

    def timed(name, fn):
        def call(*a):
            t = time.perf_counter()
            try:
                return fn(*a)
            finally:
                acc[name][0] += time.perf_counter() - t
                acc[name][1] += 1

        return call

    out = []
    try:
        for k in _TIMED:
            setattr(lib, k, timed(k, saved[k]))
        for i, f in enumerate(study.generate(cases=cases)):
            for bulk in (False, True):
                acc.clear()
                acc.update({k: [0.0, 0] for k in _TIMED})
                old, native.BULK = native.BULK, bulk
                try:
                    load0 = os.getloadavg()[0]
                    t = time.perf_counter()
                    [(row, meta)] = run_batch(spec, [(i, f)], refs)
                    wall = time.perf_counter() - t
                finally:
                    native.BULK = old
                if row["status"] != "ok":
                    raise RuntimeError(f"case {i} failed on libcosim: {row['error']}")
                r = {"case": i, "stepping": meta["stepping"], "seconds": wall, "load_before": load0,
                     "load_after": os.getloadavg()[0],
                     "calls": {k: {"seconds": v[0], "count": v[1]} for k, v in acc.items() if v[1]}}
                r["other_seconds"] = wall - sum(v["seconds"] for v in r["calls"].values())
                out.append(r)
                print(
                    f"case {i} ({r['stepping']}): {wall * 1e3:.1f} ms = "
                    + ", ".join(f"{k} {v['seconds'] * 1e3:.1f} ms/{v['count']}" for k, v in r["calls"].items())
                    + f", other {r['other_seconds'] * 1e3:.1f} ms; load {load0:.1f}",
                    flush=True,
                )
    finally:
        for k, fn in saved.items():
            setattr(lib, k, fn)
    return out


def batched(study, root: Path, per_case: list[dict], batch: int) -> list[dict]:
    """The cases of :func:`overhead` again on libcosim, ``batch`` to an execution (as
    ``scripts/sweep --batch``): per batch, its seconds over its cases and the ratio of that
    to the mean of its cases' doStep seconds measured there; rows checked against fmpy's."""
    spec = study.spec(root)
    refs = fmu_refs(study, root, "upload")
    case_list = study.generate(cases=len(per_case))
    out = []
    for k in range(0, len(case_list) - batch + 1, batch):
        items = [(i, case_list[i]) for i in range(k, k + batch)]
        load0 = os.getloadavg()[0]
        t = time.perf_counter()
        got = run_batch(spec, items, refs)
        s = (time.perf_counter() - t) / batch
        for (i, f), (row, _) in zip(items, got, strict=True):
            if row["status"] != "ok":
                raise RuntimeError(f"case {i} failed on libcosim (batch of {batch}): {row['error']}")
            bad = _close(run_case(spec, i, f, refs)[0], row)
            if bad:
                raise RuntimeError(f"case {i}: libcosim (batch of {batch}) differs from fmpy's loop in {', '.join(bad[:5])}")
        dostep = float(np.mean([per_case[i]["dostep_seconds"] for i, _ in items]))
        out.append({"cases": [i for i, _ in items], "seconds_per_case": s, "dostep_seconds": dostep,
                    "ratio": s / dostep, "load_before": load0, "load_after": os.getloadavg()[0]})
        print(f"cases {k} to {k + batch - 1} in one execution: {s * 1e3:.1f} ms a case, ratio {s / dostep:.2f}; load {load0:.1f}", flush=True)
    return out


def bare(root: Path, runs: int, steps: int = 4000) -> list[dict]:
    """libcosim alone: ``runs`` times, the coupling of ``scripts/ssp/leg_coupling.ssd``
    (Leg, LegCCU, Astronaut from ``dist/``) stepped ``steps`` 1 ms steps in one
    ``cosim_execution_step`` call, no observer and no Python between the steps; each run
    once on the thread as it is and once pinned to one CPU (:class:`sweeplib.native._OneCpu`),
    interleaved. Only the stepping is timed."""
    lib = native._lib()
    ssd = str(root / "scripts" / "ssp" / "leg_coupling.ssd").encode()
    out = []
    saved = native.PIN
    try:
        for r in range(runs):
            row = {"run": r, "load_before": os.getloadavg()[0]}
            for pin in (False, True):
                native.PIN = pin
                with native._OneCpu():
                    ex = lib.ssp(ssd, True, 0, 1_000_000)
                    if not ex:
                        raise native._err(lib, f"cannot load {ssd.decode()}")
                    try:
                        t = time.perf_counter()
                        if lib.step(ex, steps) != 0:
                            raise native._err(lib, "stepping")
                        row["pinned" if pin else "as is"] = time.perf_counter() - t
                    finally:
                        lib.destroy(ex)
            row["load_after"] = os.getloadavg()[0]
            out.append(row)
            print(f"libcosim alone, {steps} steps: {row['as is'] * 1e3:.1f} ms as is, {row['pinned'] * 1e3:.1f} ms pinned; load {row['load_before']:.1f}", flush=True)
    finally:
        native.PIN = saved
    return out


_MEASURES = [(False, False), (True, False), (False, True), (True, True)]


def _same(a: dict, b: dict) -> bool:
    """Equal rows, bit for bit (NaN equal to NaN)."""
    def eq(x, y):
        return x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))

    return a.keys() == b.keys() and all(eq(a[k], b[k]) for k in a)


def measures(study, root: Path, cases: int) -> list[dict]:
    """``cases`` cases on libcosim, one by one, each in the four combinations of
    :data:`sweeplib.native.VIEW` and :data:`sweeplib.native.PIN`, interleaved (case i starts
    with combination i mod 4): what each measure saves (the rows are checked to be equal)."""
    spec = study.spec(root)
    refs = fmu_refs(study, root, "upload")
    warm_up_native(refs)
    saved = native.VIEW, native.PIN
    out = []
    try:
        for i, f in enumerate(study.generate(cases=cases)):
            r = {"case": i, "load_before": os.getloadavg()[0]}
            first = None
            for view, pin in _MEASURES[i % 4 :] + _MEASURES[: i % 4]:  # each first in turn
                native.VIEW, native.PIN = view, pin
                t = time.perf_counter()
                [(row, _)] = run_batch(spec, [(i, f)], refs)
                r[f"view={view},pin={pin}"] = time.perf_counter() - t
                if row["status"] != "ok":
                    raise RuntimeError(f"case {i} failed on libcosim: {row['error']}")
                if first is None:
                    first = row
                elif not _same(row, first):
                    raise RuntimeError(f"case {i}: VIEW = {view}, PIN = {pin} changed the row")
            r["load_after"] = os.getloadavg()[0]
            out.append(r)
            print(f"case {i}: " + ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in r.items() if k.startswith("view")), flush=True)
    finally:
        native.VIEW, native.PIN = saved
    return out


def overhead(study, root: Path, cases: int, bulk: bool = False) -> list[dict]:
    spec = study.spec(root)
    refs = fmu_refs(study, root, "upload")
    warm_up(refs)
    warm_up_native(refs)
    out = []
    case_list = study.generate(cases=cases)
    # one untimed case first: the first libcosim execution and fmpy instance of a process
    # load the libraries
    run_batch(spec, [(0, case_list[0])], refs)
    if bulk:
        _bulk_case(spec, 0, case_list[0], refs)
    cabi_case(spec, case_list[0], refs)
    for i, f in enumerate(case_list):
        load0 = os.getloadavg()[0]
        t = time.perf_counter()
        [(row_l, meta_l)] = run_batch(spec, [(i, f)], refs)
        s_lib = time.perf_counter() - t
        if row_l["status"] != "ok":
            raise RuntimeError(f"case {i} failed on libcosim: {row_l['error']}")
        c = cabi_case(spec, f, refs)
        t = time.perf_counter()
        row_f, _ = run_case(spec, i, f, refs)
        s_fmpy = time.perf_counter() - t
        row_c = {"case": i, **f, **c["row"], "status": "ok", "error": ""}
        checks = [(row_f, row_l, "libcosim"), (row_f, row_c, "C ABI")]
        if bulk:
            s_bulk, row_b, path = _bulk_case(spec, i, f, refs)
            if path != "bulk":
                raise RuntimeError(f"case {i}: libcosim's bulk path was not taken ({path})")
            checks.append((row_f, row_b, "libcosim (bulk)"))
        for a, b, what in checks:
            bad = _close(a, b)
            if bad:
                raise RuntimeError(f"case {i}: {what} differs from fmpy's loop in {', '.join(bad[:5])}")
        out.append(
            {
                "case": i,
                "libcosim_seconds": s_lib,
                "fmpy_seconds": s_fmpy,
                "dostep_seconds": c["dostep_seconds"],
                "dostep_seconds_timed": c["dostep_seconds_timed"],
                "dostep_calls": c["calls"],
                "timer_overhead_ns_per_call": c["call_overhead_ns"],
                "ratio_libcosim": s_lib / c["dostep_seconds"],
                "ratio_fmpy": s_fmpy / c["dostep_seconds"],
                "load_before": load0,
                "load_after": os.getloadavg()[0],
            }
        )
        r = out[-1]
        if bulk:
            r["libcosim_bulk_seconds"] = s_bulk
            r["ratio_libcosim_bulk"] = s_bulk / c["dostep_seconds"]
        print(
            f"case {i}: libcosim {r['libcosim_seconds'] * 1e3:.1f} ms, fmpy {r['fmpy_seconds'] * 1e3:.1f} ms, "
            f"doStep {r['dostep_seconds'] * 1e3:.1f} ms ({r['dostep_calls']} calls): ratio "
            f"{r['ratio_libcosim']:.2f} (libcosim), {r['ratio_fmpy']:.2f} (fmpy)"
            + (f", {r['ratio_libcosim_bulk']:.2f} (libcosim bulk, {s_bulk * 1e3:.1f} ms)" if bulk else "")
            + f"; load {load0:.1f}",
            flush=True,
        )
    return out


def scaling(study, root: Path, cases: int, repeat: int) -> list[dict]:
    results, reference = [], None
    for r in range(repeat):
        for workers in (1, 2):
            load0 = os.getloadavg()[0]
            df, _, info = execute(study, root, cases=cases, workers=workers)
            if reference is None:
                reference = df
            else:
                pd.testing.assert_frame_equal(reference, df, check_exact=True)
            results.append(
                {
                    "workers": workers,
                    "repeat": r + 1,
                    "cases": info["cases"],
                    "failed": info["failed"],
                    "seconds_cases": info["seconds_cases"],
                    "cases_per_second": info["cases_per_second"],
                    "seconds_setup": info["seconds_setup"],
                    "load_before": load0,
                    "load_after": os.getloadavg()[0],
                }
            )
            x = results[-1]
            print(
                f"{workers} worker(s), run {r + 1}: {x['cases']} cases in {x['seconds_cases']:.2f} s = "
                f"{x['cases_per_second']:.2f} cases/s; load {load0:.1f} -> {x['load_after']:.1f}",
                flush=True,
            )
    return results


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sweeplib.bench", description=__doc__.split("\n\n")[0])
    p.add_argument("study", nargs="?", type=Path, default=REPO_ROOT / "scripts" / "studies" / "leg_safety.toml")
    p.add_argument("--cases", type=int, default=8, help="cases of the overhead measurement (serial)")
    p.add_argument("--scaling-cases", type=int, default=24, help="cases of each scaling run (0: skip)")
    p.add_argument("--repeat", type=int, default=2, help="interleaved repeats of the scaling runs")
    p.add_argument("--root", type=Path, default=REPO_ROOT)
    p.add_argument("--out", type=Path, default=REPO_ROOT / "out" / "sweep-bench")
    p.add_argument("--bulk", action="store_true", help="also time each case on libcosim's bulk path (sweeplib.native.BULK)")
    p.add_argument("--calls", type=int, default=0, help="cases with libcosimc's calls timed, on each libcosim path")
    p.add_argument("--batch", type=int, default=DEFAULT_BATCH,
                   help=f"also time the cases in libcosim executions of this many (default {DEFAULT_BATCH}, scripts/sweep's; 1: skip)")
    p.add_argument("--measures", type=int, default=0,
                   help="cases run with each combination of sweeplib.native.VIEW and PIN (what each saves)")
    p.add_argument("--bare", type=int, default=0,
                   help="runs of libcosim alone stepping scripts/ssp/leg_coupling.ssd 4,000 steps (no observer), as is and pinned")
    args = p.parse_args(argv)
    study = load(args.study)
    per_case = overhead(study, args.root, args.cases, bulk=args.bulk)
    batches = batched(study, args.root, per_case, args.batch) if args.batch > 1 else []
    ablation = measures(study, args.root, args.measures) if args.measures else []
    alone = bare(args.root, args.bare) if args.bare else []
    scal = scaling(study, args.root, args.scaling_cases, args.repeat) if args.scaling_cases else []
    timed = calls(study, args.root, args.calls) if args.calls else []
    keys = ["ratio_libcosim", "ratio_fmpy", "libcosim_seconds", "fmpy_seconds", "dostep_seconds"]
    keys += ["ratio_libcosim_bulk", "libcosim_bulk_seconds"] if args.bulk else []
    med = {k: float(np.median([r[k] for r in per_case])) for k in keys}
    loads = [x for r in per_case + batches + ablation + alone + scal + timed for x in (r["load_before"], r["load_after"])]
    info = {
        "study": study.name,
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "python": platform.python_version(),
        "load_average_1min_range": [min(loads), max(loads)],
        "overhead": per_case,
        "median": med,
        "batches": batches,
        "measures": ablation,
        "bare": alone,
        "scaling": scal,
        "libcosim_calls": timed,
    }
    lines = [
        f"# Sweep benchmark: `{study.name}`",
        "",
        f"Per-case overhead ratio (a case's seconds / its FMUs' own fmi2DoStep seconds through the C ABI, "
        f"same steps), median over {len(per_case)} cases:",
        "",
        "| master | median case ms | median doStep ms | median ratio | ratios (min to max) |",
        "|---|---:|---:|---:|---:|",
        f"| libcosim | {med['libcosim_seconds'] * 1e3:.1f} | {med['dostep_seconds'] * 1e3:.1f} | {med['ratio_libcosim']:.2f} | "
        f"{min(r['ratio_libcosim'] for r in per_case):.2f} to {max(r['ratio_libcosim'] for r in per_case):.2f} |",
        f"| fmpy | {med['fmpy_seconds'] * 1e3:.1f} | {med['dostep_seconds'] * 1e3:.1f} | {med['ratio_fmpy']:.2f} | "
        f"{min(r['ratio_fmpy'] for r in per_case):.2f} to {max(r['ratio_fmpy'] for r in per_case):.2f} |",
    ]
    if args.bulk:
        lines.append(
            f"| libcosim, bulk path | {med['libcosim_bulk_seconds'] * 1e3:.1f} | {med['dostep_seconds'] * 1e3:.1f} | "
            f"{med['ratio_libcosim_bulk']:.2f} | {min(r['ratio_libcosim_bulk'] for r in per_case):.2f} to "
            f"{max(r['ratio_libcosim_bulk'] for r in per_case):.2f} |"
        )
    if batches:
        rb = [b["ratio"] for b in batches]
        info["median_ratio_batched"] = float(np.median(rb))
        lines.append(
            f"| libcosim, {args.batch} cases an execution ({len(batches)} {'batch' if len(batches) == 1 else 'batches'}) | "
            f"{np.median([b['seconds_per_case'] for b in batches]) * 1e3:.1f} a case | "
            f"{np.median([b['dostep_seconds'] for b in batches]) * 1e3:.1f} | {np.median(rb):.2f} | {min(rb):.2f} to {max(rb):.2f} |"
        )
    lines.append("")
    if scal:
        by = {w: [r["cases_per_second"] for r in scal if r["workers"] == w] for w in (1, 2)}
        best = {w: max(v) for w, v in by.items()}
        medc = {w: float(np.median(v)) for w, v in by.items()}
        info["scaling_2_over_1_best"] = best[2] / best[1]
        info["scaling_2_over_1_median"] = medc[2] / medc[1]
        lines += [
            f"Scaling ({args.scaling_cases} cases, libcosim, batches of {DEFAULT_BATCH}, {args.repeat} interleaved repeats):",
            "",
            "| workers | best cases/s | median cases/s |",
            "|---|---:|---:|",
            *[f"| {w} | {best[w]:.2f} | {medc[w]:.2f} |" for w in (1, 2)],
            "",
            f"2 workers / 1 worker: {best[2] / best[1]:.2f} (best), {medc[2] / medc[1]:.2f} (median).",
            "",
        ]
    if ablation:
        lines += [
            f"What each measure saves ({len(ablation)} {'case' if len(ablation) == 1 else 'cases'} on libcosim, one by one, the four runs of a case interleaved, each first in turn; median ms):",
            "",
            "| study view (VIEW) | one CPU (PIN) | median case ms | range ms | median of the case's time over its time with both off |",
            "|---|---|---:|---:|---:|",
        ]
        for view, pin in _MEASURES:
            k = f"view={view},pin={pin}"
            xs = [r[k] for r in ablation]
            rel = float(np.median([r[k] / r["view=False,pin=False"] for r in ablation]))
            lines.append(
                f"| {'yes' if view else 'no'} | {'yes' if pin else 'no'} | {np.median(xs) * 1e3:.1f} | "
                f"{min(xs) * 1e3:.1f} to {max(xs) * 1e3:.1f} | {rel:.2f} |"
            )
        lines.append("")
    if alone:
        a, b = [r["as is"] for r in alone], [r["pinned"] for r in alone]
        lines += [
            f"libcosim alone ({len(alone)} {'run' if len(alone) == 1 else 'runs'}: scripts/ssp/leg_coupling.ssd, 4,000 steps in one call, no observer): "
            f"{np.median(a) * 1e3:.1f} ms as is ({min(a) * 1e3:.1f} to {max(a) * 1e3:.1f}), "
            f"{np.median(b) * 1e3:.1f} ms pinned to one CPU ({min(b) * 1e3:.1f} to {max(b) * 1e3:.1f}).",
            "",
        ]
    if timed:
        lines += [
            f"Where a libcosim case's time goes ({args.calls} cases per path, libcosimc's calls timed; median ms):",
            "",
            "| path | case | " + " | ".join(_TIMED) + " | other (Python) |",
            "|---|---:|" + "---:|" * (len(_TIMED) + 1),
        ]
        for path in ("per step", "bulk"):
            rs = [r for r in timed if r["stepping"] == path]
            cells = [float(np.median([r["calls"].get(k, {"seconds": 0.0})["seconds"] for r in rs])) * 1e3 for k in _TIMED]
            lines.append(
                f"| {path} | {np.median([r['seconds'] for r in rs]) * 1e3:.1f} | "
                + " | ".join(f"{x:.1f}" for x in cells)
                + f" | {np.median([r['other_seconds'] for r in rs]) * 1e3:.1f} |"
            )
        lines.append("")
    lines.append(
        f"Machine: {info['machine']}; 1-min load average {min(loads):.1f} to {max(loads):.1f} during the runs."
    )
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(info, indent=2) + "\n")
    (args.out / "bench.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
