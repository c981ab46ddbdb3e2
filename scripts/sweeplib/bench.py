"""How much a study's master costs on top of its FMUs, and how the cases scale over workers.

    "$(scripts/lib/venv-python)" -m stamas.sweeplib.bench [STUDY] [--cases N]
        [--repeat R] [--scaling-cases M] [--out DIR] [--bulk] [--calls K] [--batch B]
        [--measures K] [--bare K] [--c-runs R]

1. **Per-case overhead ratio.** For each of ``--cases`` cases, in this process and
   interleaved: the case on libcosim (the default master: load, initialize, step, record,
   extract its row; the whole case), the case on fmpy's loop, and the FMUs' own doStep time
   of the same case, twice:

   - **from C** (the denominator of the ratios): every call the case makes on each instance
     (set-up, start values, initialization, the inputs and connections of every step, the
     steps) recorded and replayed by ``scripts/harness/fmu_driver.c`` (``replay``), in a
     process of its own per instance, ``--c-runs`` times (the first warms the caches and is
     not counted), every ``fmi2DoStep`` timed with ``CLOCK_MONOTONIC`` and the cost of that
     timing (measured right after) subtracted; the median over the runs, summed over the
     instances (:func:`c_dostep`). The replay's last values of every Real the case records
     are checked against the Python run's bit for bit;
   - **through ctypes** (for comparison): fmpy's set-up, then every ``fmi2DoStep`` called
     through ctypes and timed on its own (the timer's and ctypes' own cost, measured right
     after around ``fmi2GetTypesPlatform``, is subtracted). It comes out at 1.6 to 1.9 times
     the time from C (docs/sweep.md, "Speed"), for reasons not measured apart.

   The ratio of a case is its seconds over its FMUs' doStep seconds; the report gives the
   median over the cases for each master and each denominator. Each master's row is checked
   against the others' (1e-9 relative).
   Then the same cases again on libcosim, ``--batch`` to an execution (default: the batch
   of ``scripts/sweep``): a batch's seconds over its cases, over their mean doStep seconds.
   With ``--measures K``, K cases each with :attr:`sweeplib.native.Options.view` and
   :attr:`~sweeplib.native.Options.pin` off and on (four runs a case, interleaved): what each saves.
   With ``--bare K``, K runs of libcosim alone (``scripts/ssp/leg_coupling.ssd``, 4,000
   steps in one call, no observer), each as is and pinned: libcosim's own floor.
   With ``--bulk``, each case also runs on libcosim's bulk path (:attr:`sweeplib.native.Options.bulk`:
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
import atexit
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .cosim import CLOSING, run_case, simulate, warm_up
from . import native
from .native import run_batch, warm_up_native
from .runner import DEFAULT_BATCH, execute, fmu_refs
from .study import load

REPO_ROOT = Path(__file__).resolve().parents[2]


DRIVER_SRC = REPO_ROOT / "scripts" / "harness" / "fmu_driver.c"
#: Replays of a case's calls from C (the first is not counted: it warms the caches).
C_RUNS = 4
_driver_exe: list[str] = []


def driver() -> str:
    """``scripts/harness/fmu_driver.c`` compiled once per process, into a temporary folder
    (``$CC``, default ``cc``; -O2 as :mod:`stamas.harness.hardening` builds it)."""
    if not _driver_exe:
        d = tempfile.mkdtemp(prefix="stamas-bench-")
        atexit.register(shutil.rmtree, d, True)
        exe = os.path.join(d, "fmu_driver")
        cc = os.environ.get("CC", "cc")
        r = subprocess.run([cc, "-O2", "-Wall", "-Wextra", "-o", exe, str(DRIVER_SRC), "-ldl"], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"cannot compile {DRIVER_SRC.relative_to(REPO_ROOT)} with {cc}: {r.stderr.strip()}")
        _driver_exe.append(exe)
    return _driver_exe[0]


def trace_text(calls: list, get_vrs: list[int]) -> str:
    """One instance's recorded calls (:func:`sweeplib.cosim.simulate`'s ``trace``) in the
    format of ``fmu_driver replay``; floats as ``repr``, which ``strtod`` reads back exactly."""
    lines = []
    for c in calls:
        kind = c[0]
        if kind in ("r", "i", "b"):
            lines.append(f"{kind} {len(c[1])} " + " ".join(f"{vr} {v!r}" for vr, v in zip(c[1], c[2], strict=True)))
        elif kind == "setup":
            lines.append("setup " + " ".join(repr(float(x)) for x in c[1:]))
        elif kind == "step":
            lines.append(f"step {c[1]!r} {c[2]!r}")
        else:
            lines.append(kind)
    lines.append(f"get {len(get_vrs)} " + " ".join(str(v) for v in get_vrs))
    return "\n".join(lines) + "\n"


def _bits_equal(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


def c_dostep(trace: dict, runs: int = C_RUNS) -> dict:
    """The FMUs' own doStep seconds of a traced case, timed from C: each instance's calls
    replayed ``runs`` times by ``fmu_driver replay`` (a fresh instance each run, in a process
    of its own per instance). Per instance, the median over the runs after the first of its
    timed doStep time minus its steps times the timing's own cost; the case's figure is their
    sum. Raises when a replay ends with other values than the traced run, bit for bit."""
    per: dict[str, dict] = {}
    with tempfile.TemporaryDirectory(prefix="stamas-replay-") as d:
        for name, tr in trace.items():
            vrs, want = tr["get"]
            path = os.path.join(d, f"{name}.trace")
            with open(path, "w") as f:
                f.write(trace_text(tr["calls"], vrs))
            p = subprocess.run([driver(), "replay", tr["so"], tr["guid"], tr["uri"], str(runs), path],
                               capture_output=True, text=True, timeout=600)
            if p.returncode != 0:
                raise RuntimeError(f"{name}: fmu_driver replay failed (exit {p.returncode}): {p.stderr.strip()[-2000:]}")
            rows, got = [], None
            for line in p.stdout.splitlines():
                w = line.split()
                if w and w[0] == "run":
                    rows.append({"steps": int(w[3]), "dostep_ns": int(w[5]), "clock_ns": float(w[7])})
                elif w and w[0] == "values":
                    got = [float(x) for x in w[1:]]
            if len(rows) != runs or got is None or len(got) != len(want):
                raise RuntimeError(f"{name}: fmu_driver replay printed {len(rows)} runs and {len(got or [])} values:\n{p.stdout[-2000:]}")
            bad = [vr for vr, x, y in zip(vrs, got, want, strict=True) if not _bits_equal(x, y)]
            if bad:
                raise RuntimeError(f"{name}: the C replay ends with other values than the Python run (value references {bad[:5]})")
            counted = rows[1:] if len(rows) > 1 else rows
            per[name] = {
                "steps": rows[0]["steps"],
                "seconds": float(np.median([r["dostep_ns"] - r["steps"] * r["clock_ns"] for r in counted])) * 1e-9,
                "seconds_timed": float(np.median([r["dostep_ns"] for r in counted])) * 1e-9,
                "clock_ns": float(np.median([r["clock_ns"] for r in counted])),
                "runs": rows,
            }
    return {
        "seconds": sum(v["seconds"] for v in per.values()),
        "seconds_timed": sum(v["seconds_timed"] for v in per.values()),
        "calls": sum(v["steps"] for v in per.values()),
        "clock_ns": float(np.median([v["clock_ns"] for v in per.values()])),
        "instances": per,
    }


def cabi_case(spec, factors, fmus, c_runs: int = C_RUNS) -> dict:
    """The FMUs' own doStep time of one case through ctypes and from C (see the module doc),
    and its row."""
    timing: dict = {}
    trace: dict = {}
    log: list[str] = []
    t0 = time.perf_counter()
    try:
        row = simulate(spec, factors, fmus, log, timing=timing, trace=trace)
    finally:
        if CLOSING in log:
            log.remove(CLOSING)
    wall = time.perf_counter() - t0
    own = (timing["dostep_ns"] - timing["calls"] * timing["call_overhead_ns"]) * 1e-9
    c = c_dostep(trace, c_runs)
    if c["calls"] != timing["calls"]:
        raise RuntimeError(f"the C replay made {c['calls']} doSteps, the Python run {timing['calls']}")
    return {
        "row": row,
        "dostep_seconds_c": c["seconds"],
        "dostep_seconds_c_timed": c["seconds_timed"],
        "c_clock_ns": c["clock_ns"],
        "c_instances": {k: {x: v[x] for x in ("steps", "seconds", "seconds_timed", "clock_ns")} for k, v in c["instances"].items()},
        "dostep_seconds_ctypes": own,
        "dostep_seconds_ctypes_timed": timing["dostep_ns"] * 1e-9,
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
    t = time.perf_counter()
    [(row, meta)] = run_batch(spec, [(i, f)], refs, options=native.Options(bulk=True))
    return time.perf_counter() - t, row, meta.get("stepping")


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
    lib = native.libcosimc()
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
                load0 = os.getloadavg()[0]
                t = time.perf_counter()
                [(row, meta)] = run_batch(spec, [(i, f)], refs, options=native.Options(bulk=bulk))
                wall = time.perf_counter() - t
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
    to the mean of its cases' doStep seconds measured there (from C and through ctypes); rows
    checked against fmpy's."""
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
        dostep = float(np.mean([per_case[i]["dostep_seconds_c"] for i, _ in items]))
        dostep_ct = float(np.mean([per_case[i]["dostep_seconds_ctypes"] for i, _ in items]))
        out.append({"cases": [i for i, _ in items], "seconds_per_case": s, "dostep_seconds_c": dostep,
                    "dostep_seconds_ctypes": dostep_ct, "ratio_c": s / dostep, "ratio_ctypes": s / dostep_ct,
                    "load_before": load0, "load_after": os.getloadavg()[0]})
        print(f"cases {k} to {k + batch - 1} in one execution: {s * 1e3:.1f} ms a case, ratio {s / dostep:.2f} "
              f"(C), {s / dostep_ct:.2f} (ctypes); load {load0:.1f}", flush=True)
    return out


def bare(root: Path, runs: int, steps: int = 4000) -> list[dict]:
    """libcosim alone: ``runs`` times, the coupling of ``scripts/ssp/leg_coupling.ssd``
    (Leg, LegCCU, Astronaut from ``dist/``) stepped ``steps`` 1 ms steps in one
    ``cosim_execution_step`` call, no observer and no Python between the steps; each run
    once on the thread as it is and once pinned to one CPU (:class:`sweeplib.native.OneCpu`),
    interleaved. Only the stepping is timed."""
    lib = native.libcosimc()
    ssd = str(root / "scripts" / "ssp" / "leg_coupling.ssd").encode()
    out = []
    for r in range(runs):
        row = {"run": r, "load_before": os.getloadavg()[0]}
        for pin in (False, True):
            with native.OneCpu(pin):
                ex = lib.ssp(ssd, True, 0, 1_000_000)
                if not ex:
                    raise native.batch_error(lib, f"cannot load {ssd.decode()}")
                try:
                    t = time.perf_counter()
                    if lib.step(ex, steps) != 0:
                        raise native.batch_error(lib, "stepping")
                    row["pinned" if pin else "as is"] = time.perf_counter() - t
                finally:
                    lib.destroy(ex)
        row["load_after"] = os.getloadavg()[0]
        out.append(row)
        print(f"libcosim alone, {steps} steps: {row['as is'] * 1e3:.1f} ms as is, {row['pinned'] * 1e3:.1f} ms pinned; load {row['load_before']:.1f}", flush=True)
    return out


_MEASURES = [(False, False), (True, False), (False, True), (True, True)]


def _same(a: dict, b: dict) -> bool:
    """Equal rows, bit for bit (NaN equal to NaN)."""
    def eq(x, y):
        return x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))

    return a.keys() == b.keys() and all(eq(a[k], b[k]) for k in a)


def measures(study, root: Path, cases: int) -> list[dict]:
    """``cases`` cases on libcosim, one by one, each in the four combinations of
    :attr:`sweeplib.native.Options.view` and :attr:`~sweeplib.native.Options.pin`, interleaved (case i starts
    with combination i mod 4): what each measure saves (the rows are checked to be equal)."""
    spec = study.spec(root)
    refs = fmu_refs(study, root, "upload")
    warm_up_native(refs)
    out = []
    for i, f in enumerate(study.generate(cases=cases)):
        r = {"case": i, "load_before": os.getloadavg()[0]}
        first = None
        for view, pin in _MEASURES[i % 4 :] + _MEASURES[: i % 4]:  # each first in turn
            t = time.perf_counter()
            [(row, _)] = run_batch(spec, [(i, f)], refs, options=native.Options(view=view, pin=pin))
            r[f"view={view},pin={pin}"] = time.perf_counter() - t
            if row["status"] != "ok":
                raise RuntimeError(f"case {i} failed on libcosim: {row['error']}")
            if first is None:
                first = row
            elif not _same(row, first):
                raise RuntimeError(f"case {i}: view = {view}, pin = {pin} changed the row")
        r["load_after"] = os.getloadavg()[0]
        out.append(r)
        print(f"case {i}: " + ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in r.items() if k.startswith("view")), flush=True)
    return out


def overhead(study, root: Path, cases: int, bulk: bool = False, c_runs: int = C_RUNS) -> list[dict]:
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
    cabi_case(spec, case_list[0], refs, c_runs)
    for i, f in enumerate(case_list):
        load0 = os.getloadavg()[0]
        t = time.perf_counter()
        [(row_l, meta_l)] = run_batch(spec, [(i, f)], refs)
        s_lib = time.perf_counter() - t
        if row_l["status"] != "ok":
            raise RuntimeError(f"case {i} failed on libcosim: {row_l['error']}")
        c = cabi_case(spec, f, refs, c_runs)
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
                "dostep_seconds_c": c["dostep_seconds_c"],
                "dostep_seconds_c_timed": c["dostep_seconds_c_timed"],
                "c_clock_ns_per_call": c["c_clock_ns"],
                "c_instances": c["c_instances"],
                "dostep_seconds_ctypes": c["dostep_seconds_ctypes"],
                "dostep_seconds_ctypes_timed": c["dostep_seconds_ctypes_timed"],
                "dostep_calls": c["calls"],
                "ctypes_timer_overhead_ns_per_call": c["call_overhead_ns"],
                "load_before": load0,
                "load_after": os.getloadavg()[0],
            }
        )
        r = out[-1]
        seconds = [("libcosim", s_lib), ("fmpy", s_fmpy)] + ([("libcosim_bulk", s_bulk)] if bulk else [])
        for master, sec in seconds:
            if master == "libcosim_bulk":
                r["libcosim_bulk_seconds"] = sec
            r[f"ratio_{master}_c"] = sec / c["dostep_seconds_c"]
            r[f"ratio_{master}_ctypes"] = sec / c["dostep_seconds_ctypes"]
        print(
            f"case {i}: libcosim {r['libcosim_seconds'] * 1e3:.1f} ms, fmpy {r['fmpy_seconds'] * 1e3:.1f} ms, "
            f"doStep {r['dostep_seconds_c'] * 1e3:.1f} ms from C, {r['dostep_seconds_ctypes'] * 1e3:.1f} ms through "
            f"ctypes ({r['dostep_calls']} calls): ratio {r['ratio_libcosim_c']:.2f} / {r['ratio_libcosim_ctypes']:.2f} "
            f"(libcosim, C / ctypes), {r['ratio_fmpy_c']:.2f} / {r['ratio_fmpy_ctypes']:.2f} (fmpy)"
            + (f", {r['ratio_libcosim_bulk_c']:.2f} / {r['ratio_libcosim_bulk_ctypes']:.2f} (libcosim bulk, {s_bulk * 1e3:.1f} ms)" if bulk else "")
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


def _parser() -> argparse.ArgumentParser:
    """The command line of `"$(scripts/lib/venv-python)" -m stamas.sweeplib.bench`."""
    p = argparse.ArgumentParser(prog="stamas.sweeplib.bench", description=__doc__.split("\n\n")[0])
    p.add_argument("study", nargs="?", type=Path, default=REPO_ROOT / "scripts" / "studies" / "leg_safety.toml")
    p.add_argument("--cases", type=int, default=8, help="cases of the overhead measurement (serial)")
    p.add_argument("--scaling-cases", type=int, default=24, help="cases of each scaling run (0: skip)")
    p.add_argument("--repeat", type=int, default=2, help="interleaved repeats of the scaling runs")
    p.add_argument("--root", type=Path, default=REPO_ROOT)
    p.add_argument("--out", type=Path, default=REPO_ROOT / "out" / "sweep-bench")
    p.add_argument("--bulk", action="store_true", help="also time each case on libcosim's bulk path (sweeplib.native.Options.bulk)")
    p.add_argument("--calls", type=int, default=0, help="cases with libcosimc's calls timed, on each libcosim path")
    p.add_argument("--batch", type=int, default=DEFAULT_BATCH,
                   help=f"also time the cases in libcosim executions of this many (default {DEFAULT_BATCH}, scripts/sweep's; 1: skip)")
    p.add_argument("--measures", type=int, default=0,
                   help="cases run with each combination of sweeplib.native.Options' view and pin (what each saves)")
    p.add_argument("--bare", type=int, default=0,
                   help="runs of libcosim alone stepping scripts/ssp/leg_coupling.ssd 4,000 steps (no observer), as is and pinned")
    p.add_argument("--c-runs", type=int, default=C_RUNS,
                   help=f"replays of each case's calls from C for its FMUs' own doStep time (default {C_RUNS}; the first is not counted)")
    return p


def main(argv: list[str] | None = None) -> int:
    """Runs the measurements the command line asks for, writes ``bench.json`` and ``bench.md``
    into ``--out`` and prints the latter."""
    p = _parser()
    args = p.parse_args(argv)
    if args.c_runs < 1:
        p.error("--c-runs: at least 1")
    study = load(args.study)
    per_case = overhead(study, args.root, args.cases, bulk=args.bulk, c_runs=args.c_runs)
    batches = batched(study, args.root, per_case, args.batch) if args.batch > 1 else []
    ablation = measures(study, args.root, args.measures) if args.measures else []
    alone = bare(args.root, args.bare) if args.bare else []
    scal = scaling(study, args.root, args.scaling_cases, args.repeat) if args.scaling_cases else []
    timed = calls(study, args.root, args.calls) if args.calls else []
    masters = ["libcosim", "fmpy"] + (["libcosim_bulk"] if args.bulk else [])
    keys = [f"ratio_{m}_{d}" for m in masters for d in ("c", "ctypes")] + [f"{m}_seconds" for m in masters]
    keys += ["dostep_seconds_c", "dostep_seconds_ctypes"]
    med = {k: float(np.median([r[k] for r in per_case])) for k in keys}
    loads = [x for r in per_case + batches + ablation + alone + scal + timed for x in (r["load_before"], r["load_after"])]
    info = {
        "study": study.name,
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "python": platform.python_version(),
        "load_average_1min_range": [min(loads), max(loads)],
        "c_runs": args.c_runs,
        "overhead": per_case,
        "median": med,
        "batches": batches,
        "measures": ablation,
        "bare": alone,
        "scaling": scal,
        "libcosim_calls": timed,
    }
    lines = [
        *_overhead_lines(study, args, per_case, batches, masters, med, info),
        *_scaling_lines(args, scal, info),
        *_measures_lines(ablation),
        *_bare_lines(alone),
        *_calls_lines(args, timed),
        f"Machine: {info['machine']}; 1-min load average {min(loads):.1f} to {max(loads):.1f} during the runs.",
    ]
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench.json").write_text(json.dumps(info, indent=2) + "\n")
    (args.out / "bench.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


def _cells(xs: list[float]) -> str:
    """A table cell: the median of ``xs`` and their range."""
    return f"{np.median(xs):.2f} ({min(xs):.2f} to {max(xs):.2f})"


def _overhead_lines(study, args, per_case: list[dict], batches: list[dict], masters: list[str], med: dict[str, float], info: dict) -> list[str]:
    """bench.md's title and per-case overhead table (one row per master, one for the
    batches), then the ctypes-over-C doStep ratio; their medians go into ``info``."""
    label = {"libcosim": "libcosim", "fmpy": "fmpy", "libcosim_bulk": "libcosim, bulk path"}
    lines = [
        f"# Sweep benchmark: `{study.name}`",
        "",
        f"Per-case overhead ratio: a case's seconds over its FMUs' own fmi2DoStep seconds, timed from C "
        f"(the case's calls replayed by scripts/harness/fmu_driver.c, median of {max(args.c_runs - 1, 1)} "
        f"{'run' if args.c_runs <= 2 else 'runs'}) and, for comparison, through ctypes from the Python loop; "
        f"median (min to max) over {len(per_case)} cases:",
        "",
        "| master | median case ms | median doStep ms, C | **ratio, C** | median doStep ms, ctypes | ratio, ctypes |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for m in masters:
        lines.append(
            f"| {label[m]} | {med[f'{m}_seconds'] * 1e3:.1f} | {med['dostep_seconds_c'] * 1e3:.1f} | "
            f"**{_cells([r[f'ratio_{m}_c'] for r in per_case])}** | {med['dostep_seconds_ctypes'] * 1e3:.1f} | "
            f"{_cells([r[f'ratio_{m}_ctypes'] for r in per_case])} |"
        )
    if batches:
        rb, rt = [b["ratio_c"] for b in batches], [b["ratio_ctypes"] for b in batches]
        info["median_ratio_batched_c"] = float(np.median(rb))
        info["median_ratio_batched_ctypes"] = float(np.median(rt))
        lines.append(
            f"| libcosim, {args.batch} cases an execution ({len(batches)} {'batch' if len(batches) == 1 else 'batches'}) | "
            f"{np.median([b['seconds_per_case'] for b in batches]) * 1e3:.1f} a case | "
            f"{np.median([b['dostep_seconds_c'] for b in batches]) * 1e3:.1f} | **{_cells(rb)}** | "
            f"{np.median([b['dostep_seconds_ctypes'] for b in batches]) * 1e3:.1f} | {_cells(rt)} |"
        )
    ratio_dc = [r["dostep_seconds_ctypes"] / r["dostep_seconds_c"] for r in per_case]
    info["median_dostep_ctypes_over_c"] = float(np.median(ratio_dc))
    lines += [
        "",
        f"The FMUs' doStep time through ctypes over their time from C: {_cells(ratio_dc)} "
        f"(timing cost subtracted: {np.median([r['c_clock_ns_per_call'] for r in per_case]):.0f} ns a call from C, "
        f"{np.median([r['ctypes_timer_overhead_ns_per_call'] for r in per_case]):.0f} ns through ctypes).",
    ]
    lines.append("")
    return lines


def _scaling_lines(args, scal: list[dict], info: dict) -> list[str]:
    """bench.md's scaling table (1 and 2 workers); the ratios go into ``info``."""
    if not scal:
        return []
    by = {w: [r["cases_per_second"] for r in scal if r["workers"] == w] for w in (1, 2)}
    best = {w: max(v) for w, v in by.items()}
    medc = {w: float(np.median(v)) for w, v in by.items()}
    info["scaling_2_over_1_best"] = best[2] / best[1]
    info["scaling_2_over_1_median"] = medc[2] / medc[1]
    return [
        f"Scaling ({args.scaling_cases} cases, libcosim, batches of {DEFAULT_BATCH}, {args.repeat} interleaved repeats):",
        "",
        "| workers | best cases/s | median cases/s |",
        "|---|---:|---:|",
        *[f"| {w} | {best[w]:.2f} | {medc[w]:.2f} |" for w in (1, 2)],
        "",
        f"2 workers / 1 worker: {best[2] / best[1]:.2f} (best), {medc[2] / medc[1]:.2f} (median).",
        "",
    ]


def _measures_lines(ablation: list[dict]) -> list[str]:
    """bench.md's table of what the study view and the pinned CPU each save."""
    if not ablation:
        return []
    lines = [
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
    return lines


def _bare_lines(alone: list[dict]) -> list[str]:
    """bench.md's line on libcosim alone, as is and pinned."""
    if not alone:
        return []
    a, b = [r["as is"] for r in alone], [r["pinned"] for r in alone]
    return [
        f"libcosim alone ({len(alone)} {'run' if len(alone) == 1 else 'runs'}: scripts/ssp/leg_coupling.ssd, 4,000 steps in one call, no observer): "
        f"{np.median(a) * 1e3:.1f} ms as is ({min(a) * 1e3:.1f} to {max(a) * 1e3:.1f}), "
        f"{np.median(b) * 1e3:.1f} ms pinned to one CPU ({min(b) * 1e3:.1f} to {max(b) * 1e3:.1f}).",
        "",
    ]


def _calls_lines(args, timed: list[dict]) -> list[str]:
    """bench.md's table of where a libcosim case's time goes, per path and libcosimc call."""
    if not timed:
        return []
    lines = [
        f"Where a libcosim case's time goes ({args.calls} cases per path, libcosimc's calls timed; median ms):",
        "",
        "| path | case | " + " | ".join(_TIMED) + " | other (Python) |",
        "|---|---:|" + "---:|" * (len(_TIMED) + 1),
    ]
    for path in ("per step", "bulk"):
        rs = [r for r in timed if r["stepping"] == path]
        ms = [float(np.median([r["calls"].get(k, {"seconds": 0.0})["seconds"] for r in rs])) * 1e3 for k in _TIMED]
        lines.append(
            f"| {path} | {np.median([r['seconds'] for r in rs]) * 1e3:.1f} | "
            + " | ".join(f"{x:.1f}" for x in ms)
            + f" | {np.median([r['other_seconds'] for r in rs]) * 1e3:.1f} |"
        )
    lines.append("")
    return lines


if __name__ == "__main__":
    sys.exit(main())
