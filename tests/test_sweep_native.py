"""scripts/sweep on libcosim: both masters give the same table on every shipped
study, studies are checked against modelDescription.xml before any case runs, failed cases
make the command fail, the worst cases are kept for the viewer, a broken joint is reported
as broken, and the benchmark's C-ABI run steps the same co-simulation.

Cases are few and short (seconds per test); the study files are the shipped ones, shortened.
"""

from __future__ import annotations

import copy
import json
import math
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from stamas.sweeplib import check as check_mod
from stamas.sweeplib import reports, runner, study as study_mod
from stamas.sweeplib.study import StudyError

REPO = Path(__file__).resolve().parent.parent

STUDIES = REPO / "scripts" / "studies"
REL, ABS = 1e-9, 1e-12


def _raw(name: str) -> dict:
    return tomllib.loads((STUDIES / f"{name}.toml").read_text())


def _need(dist_dir: Path, *models: str) -> None:
    missing = [m for m in models if not (dist_dir / f"{m}.fmu").is_file()]
    if missing:
        pytest.skip(f"dist has no {', '.join(missing)}.fmu yet")


def _table(s, master: str, cases: int | None = None, batch: int = 1) -> pd.DataFrame:
    case_list = s.generate(cases=cases)
    refs = runner.fmu_refs(s, REPO, "upload")
    rows, _, _ = runner.run_serial(s, case_list, refs, REPO, master=master, batch=batch)
    return runner.table(s, rows)


def assert_tables_close(a: pd.DataFrame, b: pd.DataFrame) -> float:
    """Same columns, statuses and booleans; every number equal to REL relative (ABS absolute
    near zero). Returns the worst relative difference."""
    assert list(a.columns) == list(b.columns)
    assert a["status"].tolist() == b["status"].tolist(), (a["error"].tolist(), b["error"].tolist())
    worst = 0.0
    for c in a.columns:
        if c in ("status", "error"):
            continue
        x, y = a[c], b[c]
        if str(x.dtype) == "boolean":
            assert x.astype(object).tolist() == y.astype(object).tolist(), c
            continue
        x, y = x.to_numpy(dtype=float), y.to_numpy(dtype=float)
        assert np.array_equal(np.isnan(x), np.isnan(y)), c
        m = ~np.isnan(x)
        d = np.abs(x[m] - y[m])
        scale = np.maximum(np.abs(x[m]), np.abs(y[m]))
        assert (d <= np.maximum(ABS, REL * scale)).all(), (c, x[m][d > np.maximum(ABS, REL * scale)])
        big = scale > ABS
        if big.any():
            worst = max(worst, float((d[big] / scale[big]).max()))
    return worst


def _short(name: str) -> dict:
    raw = _raw(name)
    if name in ("leg_safety", "leg_population"):
        raw["simulation"]["stop_time"] = 1.3  # past the 1 s ramp: walking, heel strikes
    if name == "hand_sizing":
        raw["simulation"]["stop_time"] = 8.0  # a 240 N ramp: the thumb and index start closing
    return raw


@pytest.mark.parametrize(
    "name, models, cases",
    [
        ("oscillator", ["Oscillator"], 8),
        ("leg_safety", ["Leg", "LegCCU", "Astronaut"], 3),
        ("leg_population", ["Leg", "LegCCU", "Astronaut"], 3),
        ("hand_sizing", ["Hand"], 2),
    ],
)
def test_libcosim_and_fmpy_give_the_same_table(name, models, cases, dist_dir):
    """Each shipped study (shortened): libcosim's table equals fmpy's loop's to 1e-9 relative
    (1e-12 absolute near zero), statuses and booleans exactly; the outputs vary over cases."""
    _need(dist_dir, *models)
    s = study_mod.parse(_short(name))
    a = _table(s, "fmpy", cases)
    assert (a["status"] == "ok").all(), a["error"].tolist()
    b = _table(s, "libcosim", cases)
    assert_tables_close(a, b)
    first_out = next(c for c in a.columns if c not in ("case", *[f.name for f in s.factors], *s.population_columns()))
    assert a[first_out].nunique() > 1 or name == "hand_sizing"


def test_libcosim_batches_equal_single_cases_and_a_failing_case_stays_alone(dist_dir):
    """Cases of one libcosim execution are independent: a batch of 4 gives the bit-identical
    table of 4 single cases; a case failing inside a batch is an error row (with fmpy's
    message, naming the variable and its range) and the others are unchanged."""
    _need(dist_dir, "Oscillator")
    raw = _raw("oscillator")
    s = study_mod.parse(raw)
    single = _table(s, "libcosim", 8, batch=1)
    pd.testing.assert_frame_equal(single, _table(s, "libcosim", 8, batch=4), check_exact=True)
    # amplitude 2e6 drives the force past its maximum (1e6) mid-run: libcosim's step fails
    raw = copy.deepcopy(raw)
    raw["study"]["design"] = "grid"
    raw["factors"] = {
        "damping": {"values": [0.5]},
        "amplitude": {"values": [1.0, 2e6, 2.0]},
        "frequency": {"values": [0.5]},
    }
    s = study_mod.parse(raw)
    df = _table(s, "libcosim", batch=3)
    assert df["status"].tolist() == ["ok", "error", "ok"]
    assert "inputs.osc.force = " in df["error"][1] and "outside the allowed range" in df["error"][1]
    ok = _table(s, "fmpy")
    assert_tables_close(ok, df)


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda r: r["set"].update({"osc.dampin": r["set"].pop("osc.damping")}),
            "set.osc.dampin: osc has no variable 'dampin' (similar: damping)",
        ),
        (
            lambda r: r["set"].update({"osc.mass": -1.0}),
            "set.osc.mass: osc.mass = -1 is outside the allowed range [1e-06, 1e+06] kg",
        ),
        (
            lambda r: r["set"].update({"osc.x": 0.5}),
            "set.osc.x: osc.x is an output, not a parameter or an input: it cannot be set",
        ),
        (
            lambda r: r["set"].update({"osc.substeps": 2.5}),
            "set.osc.substeps: osc.substeps = 2.5 is not an integer",
        ),
        (
            lambda r: r["set"].update({"osc.mass": "1.0 - 2 * damping"}),
            "set.osc.mass: osc.mass = -1.19282 is outside the allowed range [1e-06, 1e+06] kg in case 3 (damping = 1.09641",
        ),
        (
            lambda r: r["inputs"].update({"osc.force": "2e6 * amplitude * t"}),
            "inputs.osc.force: osc.force = 1.0056e+06 at t = 0.45 s is outside the allowed range [-1e+06, 1e+06] N in case 0 (damping = 0.420359",
        ),
        (
            lambda r: r["inputs"].update({"osc.mass": "1 + t"}),
            "inputs.osc.mass: osc.mass is a parameter (fixed), not an input or a tunable parameter",
        ),
        (
            lambda r: r["outputs"].update({"e2": "max(osc.energi)"}),
            "outputs.e2: osc has no variable 'energi' (similar: energy)",
        ),
        (
            lambda r: r["scale"].update({"osc.damping": "1e7"}),
            "scale.osc.damping: osc.damping scaled by 1e+07 = ",
        ),
    ],
)
def test_study_is_refused_before_anything_runs(edit, message, tmp_path, dist_dir):
    """A bad key is refused from modelDescription.xml alone: the check names the key, the
    similar names or the allowed range (and the case, for a factor expression); through the
    command line, exit 2 and nothing is written."""
    _need(dist_dir, "Oscillator")
    raw = _raw("oscillator")
    raw.setdefault("scale", {})
    edit(raw)
    s = study_mod.parse(raw)
    with pytest.raises(StudyError) as e:
        check_mod.check(s, REPO, "libcosim")
    assert message in str(e.value), str(e.value)
    assert "refused before any case ran" in str(e.value)
    if "dampin" not in message and "-1 is outside" not in message and "is an output" not in message:
        return  # the command line is checked on the three examples
    study_file = tmp_path / "bad.toml"
    study_file.write_text(_toml(raw))
    out = tmp_path / "out"
    r = _sweep(study_file, "--workers", "0", "--out", str(out))
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert message in r.stderr
    assert not out.exists()


def test_shipped_studies_pass_the_check(dist_dir):
    _need(dist_dir, "Oscillator", "Leg", "LegCCU", "Astronaut", "Hand")
    for name in ("oscillator", "leg_safety", "leg_population", "hand_sizing"):
        s = study_mod.load(STUDIES / f"{name}.toml")
        check_mod.check(s, REPO, "libcosim", s.generate(cases=50 if name == "leg_population" else None))


def _toml(raw: dict) -> str:
    """A minimal TOML writer for study tables (strings, numbers, booleans, lists, tables)."""

    def val(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, list):
            return "[" + ", ".join(val(x) for x in v) + "]"
        return repr(v)

    lines = []

    def table(prefix, d):
        scalars = {k: v for k, v in d.items() if not isinstance(v, dict)}
        subs = {k: v for k, v in d.items() if isinstance(v, dict)}
        if prefix and (scalars or not subs):
            lines.append(f"[{prefix}]")
        for k, v in scalars.items():
            lines.append(f"{json.dumps(k)} = {val(v)}")
        for k, v in subs.items():
            table(f"{prefix}.{k}" if prefix else k, v)

    table("", raw)
    return "\n".join(lines) + "\n"


def _sweep(*args, timeout=180) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(REPO / "scripts" / "sweep"), *map(str, args), "--no-progress"],
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, "PYTHON": sys.executable},
    )


def test_failed_cases_make_the_command_fail_unless_allowed(tmp_path, dist_dir):
    """A case that fails while it runs (here: an output that cannot be evaluated for large
    amplitudes) makes scripts/sweep exit 1 with the count and the first messages; with
    --allow-failures it exits 0 and the table still has the error rows."""
    _need(dist_dir, "Oscillator")
    raw = _raw("oscillator")
    raw.pop("worst")
    raw["outputs"]["late"] = "t[argmax(abs(osc.x))] if amplitude < 1.5 else t[100000]"
    study_file = tmp_path / "fails.toml"
    study_file.write_text(_toml(raw))
    r = _sweep(study_file, "--workers", "0", "--out", tmp_path / "a")
    cases = pd.read_csv(tmp_path / "a" / "results.csv", keep_default_na=False)
    n_bad = int((cases["status"] == "error").sum())
    assert 0 < n_bad < 8, cases["status"].tolist()
    assert r.returncode == 1, r.stderr
    assert f"{n_bad} of 8 cases failed" in r.stderr and "IndexError" in r.stderr
    r = _sweep(study_file, "--workers", "0", "--out", tmp_path / "b", "--allow-failures")
    assert r.returncode == 0, r.stderr
    assert f"{n_bad} of 8 cases failed" in r.stderr


def test_worst_cases_are_kept_for_the_viewer_and_the_dashboard_is_announced(tmp_path, dist_dir):
    """The study's [worst] criterion picks the cases; their time series (every output) are
    written beside the table as CSV the viewer loads, they reproduce the table's row, and a
    LocalCluster run prints its dashboard's address."""
    _need(dist_dir, "Oscillator")
    import stamas_viewer

    out = tmp_path / "osc"
    r = _sweep(STUDIES / "oscillator.toml", "--workers", "2", "--out", out)
    assert r.returncode == 0, r.stderr
    assert "Dask dashboard: http://127.0.0.1:" in r.stderr
    df = pd.read_parquet(out / "results.parquet")
    want = df.sort_values("x_peak", ascending=False)["case"].head(2).tolist()
    index = pd.read_csv(out / "worst" / "index.csv")
    assert index["case"].tolist() == want
    for case in want:
        run = stamas_viewer.load_run(out / "worst" / f"case-{case:04d}.csv")
        cols = run["columns"]
        assert cols[0] == "time" and {"osc.x", "osc.v", "osc.energy", "osc.moving"} <= set(cols)
        x = np.array(run["values"][cols.index("osc.x")], dtype=float)
        row = df[df["case"] == case].iloc[0]
        assert np.max(np.abs(x)) == pytest.approx(row["x_peak"], rel=1e-9)
        factors = json.loads((out / "worst" / f"case-{case:04d}.params.json").read_text())
        assert factors == pytest.approx({k: row[k] for k in ("damping", "amplitude", "frequency")}, rel=1e-15)
        assert run["constants"] == pytest.approx(factors)
    r = _sweep(STUDIES / "oscillator.toml", "--workers", "0", "--out", out, "--keep-worst", "0")
    assert r.returncode == 0 and not list((out / "worst").glob("case-*"))


def test_a_broken_joint_is_reported_as_broken_not_as_keeping_a_margin(tmp_path, dist_dir):
    """The leg study with the knee's break torque lowered to 5 N.m: the knee breaks at heel
    strike; its row has margin 0 and the break time, and the summary says 'broke at t = ...'
    instead of a margin."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut")
    raw = _short("leg_safety")
    raw["set"]["leg.break_torque[4]"] = 5.0
    s = study_mod.parse(raw)
    df = _table(s, "libcosim", 2)
    assert (df["status"] == "ok").all(), df["error"].tolist()
    assert df["broken[4]"].astype(bool).all()
    assert (df["break_margin[4]"] == 0.0).all() and (df["min_margin_ratio"] == 0.0).all()
    t = df["break_time[4]"].to_numpy()
    assert np.isfinite(t).all() and (t > 0).all() and (t <= 1.3).all()
    assert df["break_time[1]"].isna().all()
    lines, _ = reports.leg_safety(s, df, tmp_path)
    text = "\n".join(lines)
    worst = df.loc[df["min_margin_ratio"].idxmin()]
    assert f"joint 4 (knee) broke at t = {worst['break_time[4]']:.3f} s" in text
    assert "keeps a margin" not in text.split("Worst case:")[1].split("\n")[0]
    # a vector element as the worst-case criterion: the case with the larger knee wall torque
    from stamas.sweeplib.worst import keep_worst

    s.worst.update(by="peak_tau_wall[4]", order="largest")
    files = keep_worst(s, df, tmp_path, REPO, 1)
    index = pd.read_csv(tmp_path / "worst" / "index.csv")
    assert index["case"].tolist() == [int(df.loc[df["peak_tau_wall[4]"].idxmax(), "case"])]
    series = pd.read_csv(tmp_path / "worst" / index["file"][0])
    assert {"time", "leg.origin[4,1]", "leg.broken[4]", "astronaut.tau_human[4]"} <= set(series.columns)
    assert series["leg.broken[4]"].iloc[-1] == 1.0 and len(files) == 3
    # an intact joint still gets its margin
    row = df.iloc[0].copy()
    row["broken[4]"] = False
    row["break_margin[4]"] = 100.0
    row["min_margin_ratio"] = 100.0 / 134.0
    assert reports.joint_verdict(row, 4, reports.LEG_JOINT_LABELS).startswith("joint 4 (knee) keeps a margin of 100.0 N.m")


def test_benchmark_times_the_same_steps_through_the_c_abi(dist_dir):
    """sweeplib.bench's C-ABI run (fmi2DoStep through ctypes, each call timed) is the same
    co-simulation: its row equals fmpy's loop's and libcosim's; the timer's own cost is
    measured and smaller than a doStep. Its calls, replayed from C by fmu_driver replay (the
    denominator of the ratios), make the same doSteps on every instance and end with the same
    values (checked inside, bit for bit), with the C timer's cost measured and subtracted."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut")
    from stamas.sweeplib import bench, cosim, native

    s = study_mod.parse(_short("leg_safety"))
    spec = s.spec(REPO)
    refs = runner.fmu_refs(s, REPO, "upload")
    f = s.generate(cases=1)[0]
    c = bench.cabi_case(spec, f, refs, c_runs=2)
    n = int(round(1.3 / 0.001))
    assert c["calls"] == 3 * n
    assert 0 < c["call_overhead_ns"] < c["dostep_seconds_ctypes_timed"] * 1e9 / c["calls"]
    assert 0 < c["dostep_seconds_ctypes"] < c["dostep_seconds_ctypes_timed"]
    assert sorted(c["c_instances"]) == sorted(spec["instances"])
    assert all(v["steps"] == n for v in c["c_instances"].values())
    assert 0 < c["c_clock_ns"] < c["dostep_seconds_c_timed"] * 1e9 / c["calls"]
    assert 0 < c["dostep_seconds_c"] < c["dostep_seconds_c_timed"]
    row_f, _ = cosim.run_case(spec, 0, f, refs)
    [(row_l, _)] = native.run_batch(spec, [(0, f)], refs)
    row_c = {"case": 0, **f, **c["row"], "status": "ok", "error": ""}
    assert row_f.keys() == row_c.keys() == row_l.keys()
    rows = runner.table(s, [row_f, row_c, row_l])
    for k in (1, 2):
        assert_tables_close(rows.iloc[[0]].reset_index(drop=True), rows.iloc[[k]].reset_index(drop=True))
    assert rows["error"].tolist() == ["", "", ""]
    assert not math.isnan(row_c["min_margin_ratio"])


def test_the_c_replay_refuses_a_trace_that_is_not_the_case(dist_dir):
    """bench.c_dostep checks the replay against the traced run: the leg's calls without its
    last doStep end elsewhere, and that is an error naming the instance, not a figure."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut")
    from stamas.sweeplib import bench, cosim

    s = study_mod.parse(_short("leg_safety"))
    spec = s.spec(REPO)
    spec["stop_time"] = 0.05
    refs = runner.fmu_refs(s, REPO, "upload")
    f = s.generate(cases=1)[0]
    trace: dict = {}
    cosim.simulate(spec, f, refs, [], timing={}, trace=trace)
    assert bench.c_dostep(trace, runs=1)["calls"] == 3 * 50
    calls = trace["leg"]["calls"]
    last = max(i for i, c in enumerate(calls) if c[0] == "step")
    del calls[last]
    with pytest.raises(RuntimeError, match="leg: the C replay ends with other values than the Python run"):
        bench.c_dostep(trace, runs=1)


def test_bulk_stepping_gives_the_per_step_recording_bit_for_bit(dist_dir):
    """native.Options.bulk: a batch without inputs (leg_safety, shortened; a batch of 2 cases) runs in
    one libcosim step call and reads its recording back from the time-series observer (Reals,
    Integers) and the file observer's CSV (Booleans): every recorded sample and every row are
    the per-step path's, bit for bit. A study with inputs (oscillator) steps from Python
    either way."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut", "Oscillator")
    from stamas.sweeplib import cosim, native

    s = study_mod.parse(_short("leg_safety"))
    spec = s.spec(REPO)
    refs = runner.fmu_refs(s, REPO, "upload")
    items = list(enumerate(s.generate(cases=2)))
    got = {}
    for bulk in (False, True):
        got[bulk] = native.run_batch(spec, items, refs, series=True, options=native.Options(bulk=bulk))
    assert [m["stepping"] for _, m in got[False]] == ["per step"] * 2
    assert [m["stepping"] for _, m in got[True]] == ["bulk"] * 2
    md = {i: cosim.Vars(cosim.unpacked(refs[i])[1]) for i in spec["instances"]}
    booleans = [f"{i}.{m.name}" for (i, kind), ms in cosim.Recording(spec, md).members.items() if kind == "Boolean" for m in ms]
    assert booleans  # the file observer's CSV path is exercised
    varied = set()
    for (row_p, meta_p), (row_b, meta_b) in zip(got[False], got[True], strict=True):
        assert row_p["status"] == "ok", row_p["error"]
        pd.testing.assert_frame_equal(pd.DataFrame([row_p]), pd.DataFrame([row_b]), check_exact=True)
        sp, sb = meta_p["series"], meta_b["series"]
        assert sp.keys() == sb.keys()
        for k in sp:
            a, b = np.asarray(sp[k]), np.asarray(sb[k])
            if a.min() != a.max():
                varied.add(k)
            assert a.shape == b.shape == (int(round(1.3 / 0.001)) + 1,), k
            assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), k
    assert varied & set(booleans), booleans  # a Boolean that changes during the run

    o = study_mod.parse(_raw("oscillator"))
    [(row, meta)] = native.run_batch(o.spec(REPO), [(0, o.generate(cases=1)[0])], runner.fmu_refs(o, REPO, "upload"))
    assert row["status"] == "ok" and meta["stepping"] == "per step"


def test_the_study_view_lists_only_the_named_variables_and_stays_valid(dist_dir, tmp_path):
    """native.study_view: the model description libcosim loads keeps the named variables
    with their own value references, in order; Outputs and InitialUnknowns point at the
    same variables after re-indexing; ModelExchange and its Derivatives are gone; fmpy's
    validation accepts the FMU; a name the FMU lacks is refused by name."""
    _need(dist_dir, "Leg")
    import zipfile

    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    from stamas.sweeplib import native

    src = dist_dir / "Leg.fmu"
    full = read_model_description(str(src))
    keep = frozenset({"q[1]", "qd[4]", "tau_human[1]", "broken[4]", "mass[3]", "tau_wall_elastic[4]"})
    with zipfile.ZipFile(src) as z:
        xml = z.read("modelDescription.xml")
        view = native.study_view(xml, keep)
        out = tmp_path / "Leg.fmu"
        with zipfile.ZipFile(out, "w") as w:
            for it in z.infolist():
                w.writestr(it.filename, view if it.filename == "modelDescription.xml" else z.read(it.filename))
    assert validate_fmu(str(out)) == []
    md = read_model_description(str(out))
    want = [(v.name, v.valueReference, v.causality) for v in full.modelVariables if v.name in keep]
    assert [(v.name, v.valueReference, v.causality) for v in md.modelVariables] == want
    full_outputs = {o.variable.name for o in full.outputs}
    assert {o.variable.name for o in md.outputs} == full_outputs & keep
    full_init = {u.variable.name for u in full.initialUnknowns}
    assert {u.variable.name for u in md.initialUnknowns} == full_init & keep
    assert full.modelExchange is not None and md.modelExchange is None
    assert md.derivatives == [] and md.coSimulation.modelIdentifier == "Leg"
    with pytest.raises(KeyError, match="q\\[9\\]"):
        native.study_view(xml, keep | {"q[9]"})


def test_the_view_and_the_pinned_cpu_change_no_number(dist_dir, monkeypatch, tmp_path):
    """native.Options' view and pin are speed only: leg_safety (shortened, a batch of 2) and
    the oscillator (inputs through the override manipulator) give the same rows and every
    recorded sample bit for bit with both off and both on; the thread's CPU mask is the same
    after a pinned batch as before, and pin_cpu picks an allowed CPU."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut", "Oscillator")
    from stamas.sweeplib import native

    for raw, n in ((_short("leg_safety"), 2), (_raw("oscillator"), 2)):
        s = study_mod.parse(raw)
        spec = s.spec(REPO)
        refs = runner.fmu_refs(s, REPO, "upload")
        items = list(enumerate(s.generate(cases=n)))
        got = {}
        for on in (False, True):
            before = os.sched_getaffinity(0)
            got[on] = native.run_batch(spec, items, refs, series=True, options=native.Options(view=on, pin=on))
            assert os.sched_getaffinity(0) == before
        for (row_a, meta_a), (row_b, meta_b) in zip(got[False], got[True], strict=True):
            assert row_a["status"] == "ok", row_a["error"]
            pd.testing.assert_frame_equal(pd.DataFrame([row_a]), pd.DataFrame([row_b]), check_exact=True)
            assert meta_a["series"].keys() == meta_b["series"].keys()
            for k in meta_a["series"]:
                a, b = np.asarray(meta_a["series"][k]), np.asarray(meta_b["series"][k])
                assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), k
    allowed = os.sched_getaffinity(0)
    assert native.pin_cpu(allowed) in allowed
    assert native.pin_cpu({min(allowed)}) == min(allowed)
    import threading

    import distributed

    class Worker:
        name = 3
        nthreads = 1

    monkeypatch.setattr(distributed, "get_worker", lambda: Worker())
    assert native.pin_cpu({4, 6}) == 6  # LocalCluster worker 3 of CPUs 4 and 6: the second
    # A worker named by its address (dask worker): each thread claims a CPU of its own, and
    # keeps it; when every CPU is claimed, the thread's current CPU.
    Worker.name = "tcp://127.0.0.1:40000"
    monkeypatch.setattr(native.tempfile, "gettempdir", lambda: str(tmp_path))
    got, lock = [], threading.Lock()
    done = threading.Barrier(3)

    def claim():
        with lock:  # one after the other, all three alive until each has claimed
            got.append((native.pin_cpu({0, 1}), native.pin_cpu({0, 1}), threading.get_ident()))
        done.wait()

    threads = [threading.Thread(target=claim) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [g[0] for g in got[:2]] == [g[1] for g in got[:2]]
    assert {got[0][0], got[1][0]} == {0, 1}
    assert got[2][0] in {0, 1}  # every CPU claimed: the current one
    # the first two threads hold their CPU's claim, the third holds none
    claims = native.worker_cache().cpu_claims
    assert {me: cpu for me, (cpu, _) in claims.items()} == {got[0][2]: got[0][0], got[1][2]: got[1][0]}
    # a claim is an exclusive lock on the CPU's file, which another worker process cannot take
    import fcntl

    for cpu in (0, 1):
        with open(tmp_path / f"stamas-sweep-cpu{cpu}.lock", "a") as fh:
            with pytest.raises(BlockingIOError):
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    for cpu, fh in native.worker_cache().cpu_claims.values():
        fh.close()
    native.worker_cache().cpu_claims.clear()
    monkeypatch.undo()
    if len(allowed) > 1:  # the execution runs on one CPU (its pool thread inherits the mask)
        seen = []
        lib = native.libcosimc()
        real = lib.step

        def spy(*a):
            seen.append(os.sched_getaffinity(0))
            return real(*a)

        monkeypatch.setattr(lib, "step", spy)
        [(row, _)] = native.run_batch(spec, items[:1], refs)
        assert row["status"] == "ok", row["error"]
        n = round((spec["stop_time"] - spec["start_time"]) / spec["step_size"])
        assert len(seen) == n and len(seen[0]) == 1 and seen[0] <= allowed and all(x == seen[0] for x in seen)
        assert os.sched_getaffinity(0) == allowed


def test_the_benchmark_reports_batches_and_what_each_measure_saves(dist_dir, tmp_path):
    """sweeplib.bench end to end on the oscillator study (inputs through the override
    manipulator): the per-case rows, a batch of 2 (its rows checked against fmpy's inside the
    bench), one case with view and pin in all four combinations (rows checked equal inside)
    and one run of libcosim alone on scripts/ssp/leg_coupling.ssd; bench.json and bench.md
    hold them."""
    _need(dist_dir, "Oscillator", "Leg", "LegCCU", "Astronaut")
    from stamas.sweeplib import bench, native

    out = tmp_path / "bench"
    args = [str(STUDIES / "oscillator.toml"), "--cases", "2", "--batch", "2", "--measures", "1",
            "--bare", "1", "--scaling-cases", "0", "--out", str(out)]
    assert bench.main(args) == 0
    info = json.loads((out / "bench.json").read_text())
    assert len(info["overhead"]) == 2 and all(r["ratio_libcosim_c"] > 0 for r in info["overhead"])
    for r in info["overhead"]:
        assert list(r["c_instances"]) == ["osc"] and r["c_instances"]["osc"]["steps"] == r["dostep_calls"]
        for m in ("libcosim", "fmpy"):
            for d in ("c", "ctypes"):
                assert r[f"ratio_{m}_{d}"] == r[f"{m}_seconds"] / r[f"dostep_seconds_{d}"] > 0
    [b] = info["batches"]
    assert b["cases"] == [0, 1] and b["ratio_c"] > 0 and b["ratio_ctypes"] > 0
    [m] = info["measures"]
    assert sorted(k for k in m if k.startswith("view")) == sorted(f"view={v},pin={p}" for v in (False, True) for p in (False, True))
    [b1] = info["bare"]
    assert b1["as is"] > 0 and b1["pinned"] > 0
    md = (out / "bench.md").read_text()
    assert "libcosim alone (1 run: scripts/ssp/leg_coupling.ssd, 4,000 steps in one call" in md
    assert "| libcosim, 2 cases an execution (1 batch) |" in md
    assert "own fmi2DoStep seconds, timed from C" in md and "| master | median case ms | median doStep ms, C |" in md
    assert "What each measure saves (1 case on" in md and md.count("| yes | yes |") == 1


def test_cache_folders_of_ended_processes_are_removed(tmp_path, monkeypatch):
    """A Dask worker terminated by its nanny skips atexit and leaves its cache folder
    (stamas-sweep-<pid>-*, the unpacked FMUs); the next process that makes one removes those
    of processes that no longer run, and nothing else."""
    from stamas.sweeplib import cosim

    ended = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True, check=True)
    dead = int(ended.stdout)
    monkeypatch.setattr(cosim.tempfile, "gettempdir", lambda: str(tmp_path))
    orphan = tmp_path / f"stamas-sweep-{dead}-abc123"
    (orphan / "x").mkdir(parents=True)
    mine = tmp_path / f"stamas-sweep-{os.getpid()}-def456"
    mine.mkdir()
    lock = tmp_path / "stamas-sweep-cpu0.lock"
    lock.write_text("")
    other = tmp_path / "stamas-sweep-notapid-x"
    other.mkdir()
    assert cosim.remove_orphans() == [str(orphan)]
    assert not orphan.exists() and mine.is_dir() and lock.is_file() and other.is_dir()


def test_an_enumeration_after_a_multi_line_array_is_found_in_the_parameter_file():
    """The Leg's top-level `scaling` follows arrays written over several lines, whose rows
    start with "[" as a table header does."""
    from stamas.parameter_file import set_parameter

    text = "com = [\n  [0.0, 0.0],\n  [1.0, 2.0],\n]\nscaling = 1\n\n[sebs]\nmodel = 2 # wire\n"
    out = set_parameter(set_parameter(text, "scaling", 2), "sebs.model", 1)
    assert tomllib.loads(out) == {"com": [[0.0, 0.0], [1.0, 2.0]], "scaling": 2, "sebs": {"model": 1}}
    with pytest.raises(KeyError, match="sebs.scaling is not in the FMU's parameter file"):
        set_parameter(text, "sebs.scaling", 2)


def _envelope_axes(monkeypatch, s, df, out):
    """Runs the leg_safety report and returns the axes of its envelope.png."""
    import matplotlib.figure

    figs = {}
    real = matplotlib.figure.Figure.savefig

    def keep(self, path, *a, **kw):
        figs[Path(path).name] = self
        return real(self, path, *a, **kw)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    reports.leg_safety(s, df, out)
    return [ax for ax in figs["envelope.png"].axes if ax.get_label() != "<colorbar>"]


def test_the_envelope_plots_the_studys_own_factors(tmp_path, dist_dir, monkeypatch):
    """A study over body height alone draws the margin against it; a study naming
    `plot = ["body_height", "band_force"]` gets its heat map over those two; a name that is no factor
    is refused."""
    _need(dist_dir, "Leg", "LegCCU", "Astronaut")
    raw = _short("leg_safety")
    raw["factors"] = {"body_height": raw["factors"]["body_height"]}
    raw["set"]["ccu.level_force"] = [40.0, 40.0, 40.0]
    raw["set"]["astronaut.period"] = 0.987
    s = study_mod.parse(raw)
    df = _table(s, "libcosim")
    assert (df["status"] == "ok").all(), df["error"].tolist()
    axes = _envelope_axes(monkeypatch, s, df, tmp_path)
    line = axes[0].lines[0]
    assert list(line.get_xdata()) == [1.525, 1.755, 1.870] and axes[0].get_xlabel() == "body_height [m]"
    assert np.allclose(line.get_ydata(), pd.read_csv(tmp_path / "envelope.csv")["min_margin_ratio"])
    assert axes[1].get_xlabel() == "body_height [m]"

    two = _short("leg_safety")
    two["study"]["plot"] = ["body_height", "band_force"]
    s2 = study_mod.parse(two)
    assert [f.name for f in s2.plotted()] == ["body_height", "band_force"]
    assert [f.name for f in study_mod.parse(_short("leg_safety")).plotted()] == ["band_force", "period"]
    fake = pd.concat([df.assign(band_force=b, period=0.987, case=df["case"] + 10 * k)
                      for k, b in enumerate((0.0, 40.0))], ignore_index=True)
    axes = _envelope_axes(monkeypatch, s2, fake, tmp_path)
    assert (axes[0].get_xlabel(), axes[0].get_ylabel()) == ("body_height [m]", "band_force [N]")
    assert list(pd.read_csv(tmp_path / "envelope.csv").columns[:2]) == ["body_height", "band_force"]
    for bad in (["body_heigt"], ["body_height", "body_height"], [], "body_height"):
        two["study"]["plot"] = bad
        if bad == []:
            assert study_mod.parse(two).plotted()[0].name == "band_force"
            continue
        with pytest.raises(StudyError, match="study.plot: one or two different factors"):
            study_mod.parse(two)
