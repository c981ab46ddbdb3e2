"""scripts/sweep: study files, designs, and Dask runs equal to serial runs.

The machinery is tested on Oscillator.fmu (``scripts/studies/oscillator.toml``); the leg
study is checked the same way when ``dist/Leg.fmu`` is built. One 2-worker LocalCluster
(bound to 127.0.0.1) is shared by the tests of this module.
"""

from __future__ import annotations

import copy
import doctest
import json
import os
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from stamas.sweeplib import expr as expr_mod
from stamas.sweeplib import runner, study as study_mod
from stamas.sweeplib.study import StudyError

REPO = Path(__file__).resolve().parent.parent

OSC_STUDY = REPO / "scripts" / "studies" / "oscillator.toml"


@pytest.fixture(scope="module")
def client(dist_dir):
    with runner.local_cluster(2) as c:
        yield c


def osc_raw() -> dict:
    """The oscillator study without its [worst] table (the tests here replace its outputs)."""
    raw = tomllib.loads(OSC_STUDY.read_text())
    raw.pop("worst", None)
    return raw


def run(study, client=None, transfer="upload", **kw):
    cases = study.generate(**kw)
    refs = runner.fmu_refs(study, REPO, transfer)
    if client is None:
        rows, _, _ = runner.run_serial(study, cases, refs, REPO)
    else:
        rows, _, _ = runner.run_dask(client, study, cases, refs, REPO, transfer)
    return runner.table(study, rows)


def test_expression_doctests():
    assert doctest.testmod(expr_mod).failed == 0


def test_lhs_is_stratified_and_seeded():
    s = study_mod.parse(osc_raw())
    a = pd.DataFrame(s.generate(cases=16, seed=7))
    # each uniform factor has exactly one sample in each of the 16 equal strata
    for name in ("amplitude", "frequency"):
        f = next(f for f in s.factors if f.name == name)
        strata = np.floor((a[name] - f.low) / (f.high - f.low) * 16).astype(int)
        assert sorted(strata) == list(range(16)), name
    d = next(f for f in s.factors if f.name == "damping")
    strata = np.floor(np.log(a["damping"] / d.low) / np.log(d.high / d.low) * 16).astype(int)
    assert sorted(strata) == list(range(16))
    pd.testing.assert_frame_equal(a, pd.DataFrame(s.generate(cases=16, seed=7)))
    assert not a.equals(pd.DataFrame(s.generate(cases=16, seed=8)))


def test_grid_and_montecarlo():
    raw = osc_raw()
    raw["study"]["design"] = "grid"
    raw["factors"] = {
        "damping": {"values": [0.1, 0.5]},
        "amplitude": {"low": 0.0, "high": 2.0, "levels": 3},
        "frequency": {"values": [0.5]},
    }
    s = study_mod.parse(raw)
    full = s.generate()
    assert len(full) == 6
    assert [c["amplitude"] for c in full] == [0.0, 1.0, 2.0, 0.0, 1.0, 2.0]
    sub = s.generate(cases=4, seed=3)
    assert len(sub) == 4 and all(c in full for c in sub) and sub == s.generate(cases=4, seed=3)
    raw = osc_raw()
    raw["study"]["design"] = "montecarlo"
    raw["factors"]["amplitude"] = {"distribution": "normal", "mean": 1.0, "sd": 0.1, "low": 0.9}
    s = study_mod.parse(raw)
    amp = np.array([c["amplitude"] for c in s.generate(cases=400, seed=1)])
    assert amp.min() >= 0.9 and abs(np.median(amp) - 1.0) < 0.03


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda r: r["study"].update(design="fast"),
            "study.design: 'fast' is not one of grid, lhs, montecarlo, morris, sobol",
        ),
        (
            lambda r: r["factors"]["damping"].update(low=3.0),
            "factors.damping: low (3.0) must not exceed high (2.0)",
        ),
        (lambda r: r["factors"]["damping"].pop("high"), "factors.damping: needs low and high"),
        (lambda r: r["set"].update({"osc.mass": "2 * weight"}), "set.osc.mass: unknown name(s) weight"),
        (lambda r: r["set"].update({"pend.mass": 1.0}), "set.pend.mass: instance 'pend'"),
        (lambda r: r["outputs"].update(bad="osc.x.__class__"), "outputs.bad"),
        (lambda r: r["outputs"].update(bad="open('f')"), "function 'open' is not allowed"),
        (lambda r: r["simulation"].update(step_size=0.0), "simulation.step_size: must be > 0"),
        (lambda r: r.update(extra={}), "study file: unknown key(s) extra"),
        (lambda r: r["study"].update(cases=0), "study.cases: must be an integer >= 1"),
    ],
)
def test_bad_study_is_refused_naming_the_key(edit, message):
    raw = osc_raw()
    edit(raw)
    with pytest.raises((StudyError, expr_mod.ExprError)) as e:
        study_mod.parse(raw)
    assert message in str(e.value)


def test_local_cluster_binds_to_loopback_only(client):
    info = client.scheduler_info()
    assert client.scheduler.address.startswith("tcp://127.0.0.1:")
    assert len(info["workers"]) == 2
    for addr, w in info["workers"].items():
        assert addr.startswith("tcp://127.0.0.1:"), addr
        assert w["nthreads"] == 1
        assert w.get("nanny", "tcp://127.0.0.1:").startswith("tcp://127.0.0.1:")


def test_dask_equals_serial_and_reruns_are_identical(client):
    s = study_mod.load(OSC_STUDY)
    serial = run(s)
    assert len(serial) == 8 and (serial["status"] == "ok").all(), serial["error"].tolist()
    # the outputs vary from case to case (the table is not trivially equal)
    assert serial["x_peak"].nunique() == 8
    on_dask = run(s, client)
    pd.testing.assert_frame_equal(serial, on_dask, check_exact=True)
    pd.testing.assert_frame_equal(serial, run(s, client, transfer="shared"), check_exact=True)
    pd.testing.assert_frame_equal(serial, run(s), check_exact=True)
    # --scheduler: a second client of the same (already running) cluster, through execute()
    remote, _, info = runner.execute(s, REPO, scheduler=client.scheduler.address)
    assert info["mode"].startswith("dask tcp://127.0.0.1:")
    pd.testing.assert_frame_equal(serial, remote, check_exact=True)
    other = run(s, client, seed=2027)
    assert not np.array_equal(other["x_peak"].to_numpy(), serial["x_peak"].to_numpy())


def test_results_match_a_direct_fmpy_run():
    """One case of the sweep against fmpy's own simulate_fmu with the same input table."""
    from fmpy import simulate_fmu

    s = study_mod.load(OSC_STUDY)
    case = s.generate()[3]
    row = run(s, cases=None).iloc[3]
    t = np.arange(0.0, 5.0 + 0.005, 0.01)
    sig = np.zeros(len(t), dtype=[("time", float), ("force", float)])
    sig["time"] = t
    sig["force"] = case["amplitude"] * np.sin(2 * np.pi * case["frequency"] * t)
    r = simulate_fmu(
        str(REPO / "dist" / "Oscillator.fmu"),
        start_values={"damping": case["damping"], "mass": 1.0, "x_start": 0.0, "substeps": 4},
        input=sig,
        output=["x", "energy"],
        step_size=0.01,
        stop_time=5.0,
    )
    # fmpy interpolates the input table linearly inside a step; the sweep holds it at the
    # communication point, as fmpy does at the table's sample points: same samples here.
    assert row["x_peak"] == pytest.approx(float(np.max(np.abs(r["x"]))), rel=1e-9)
    assert row["energy_final"] == pytest.approx(float(r["energy"][-1]), rel=1e-9)


def test_failing_case_is_recorded_and_the_rest_run(client):
    raw = osc_raw()
    raw["study"].update(design="grid")
    # damping -1 is outside the FMU's range [0, 1e6]; a mass of 0 is outside [1e-6, 1e6]
    raw["factors"] = {
        "damping": {"values": [0.5, -1.0, 1.0]},
        "amplitude": {"values": [1.0]},
        "frequency": {"values": [0.5]},
    }
    raw["set"]["osc.mass"] = "1.0 if damping < 0.9 else 0.0"
    s = study_mod.parse(raw)
    for df in (run(s), run(s, client)):
        assert df["status"].tolist() == ["ok", "error", "error"]
        assert "damping" in df["error"][1] and "-1" in df["error"][1]
        assert "mass" in df["error"][2]
        assert np.isfinite(df["x_peak"][0]) and np.isnan(df["x_peak"][1]) and np.isnan(df["x_peak"][2])


def test_scale_multiplies_current_values_and_refuses_what_does_not_exist():
    raw = osc_raw()
    raw["study"].update(design="grid")
    raw["factors"] = {
        "damping": {"values": [0.5]},
        "amplitude": {"values": [0.0]},
        "frequency": {"values": [0.5]},
    }
    raw["set"].update({"osc.stiffness": 4.0})
    raw["scale"] = {"osc.stiffness": "2 * damping", "osc.mass": 3.0}
    raw["outputs"] = {"k": "first(osc.stiffness)", "m": "first(osc.mass)"}
    df = run(study_mod.parse(raw))
    assert df["status"][0] == "ok", df["error"][0]
    assert df["k"][0] == 4.0 and df["m"][0] == 3.0
    raw["scale"] = {"osc.stif*": "damping"}
    assert run(study_mod.parse(raw))["k"][0] == 2.0
    raw["scale"] = {"osc.nothing*": "damping"}
    df = run(study_mod.parse(raw))
    assert df["status"][0] == "error" and "no variable of osc starts with 'nothing'" in df["error"][0]
    raw["scale"] = {"osc.substeps": "damping"}
    df = run(study_mod.parse(raw))
    assert df["status"][0] == "error" and "only Real variables scale" in df["error"][0]


def test_an_fmu_that_fails_mid_run_is_an_error_row(client):
    raw = copy.deepcopy(osc_raw())
    raw["study"].update(design="grid")
    raw["factors"] = {
        "damping": {"values": [0.5]},
        "amplitude": {"values": [1.0, 2e6]},
        "frequency": {"values": [0.5]},
    }
    # amplitude 2e6 drives the force input past its maximum 1e6 after a few steps
    s = study_mod.parse(raw)
    df = run(s, client)
    assert df["status"].tolist() == ["ok", "error"]
    assert "inputs.osc.force = " in df["error"][1] and "outside the allowed range" in df["error"][1]


def test_command_line_writes_parquet_and_csv(tmp_path, dist_dir):
    out = tmp_path / "osc"
    t0 = time.time()
    r = subprocess.run(
        [
            str(REPO / "scripts" / "sweep"),
            str(OSC_STUDY),
            "--workers",
            "2",
            "--out",
            str(out),
            "--no-progress",
        ],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "PYTHON": sys.executable},
    )
    wall = time.time() - t0
    assert r.returncode == 0, r.stderr
    assert "8 cases (8 ok, 0 failed)" in r.stdout
    # run.json accounts for the whole wall time, from the process's start to the report's end,
    # in parts that add up to it (the cases are a small part of a small study's time).
    w = json.loads((out / "run.json").read_text())["wall_seconds"]
    parts = ("start_up", "load_and_check", "cluster", "cases", "write", "worst", "report")
    assert all(w[k] >= 0 for k in parts), w
    assert w["total"] == pytest.approx(sum(w[k] for k in parts))
    assert 0.8 * wall <= w["total"] <= wall, (w, wall)
    assert w["start_up"] > 0.05 and w["cluster"] > 0.05 and w["load_and_check"] > 0.0, w
    assert f"{w['total']:.1f} s in all (start-up {w['start_up']:.1f} s" in r.stdout
    pq = pd.read_parquet(out / "results.parquet")
    csv = pd.read_csv(out / "results.csv", keep_default_na=False)
    assert list(pq.columns) == list(csv.columns)
    np.testing.assert_array_equal(pq["x_peak"].to_numpy(), csv["x_peak"].to_numpy())
    for f in ("timing.csv", "run.json", "summary.md"):
        assert (out / f).is_file()
    bad = subprocess.run(
        [str(REPO / "scripts" / "sweep"), str(OSC_STUDY), "--workers", "-1"],
        capture_output=True,
        text=True,
        timeout=60,
        env={**os.environ, "PYTHON": sys.executable},
    )
    assert bad.returncode == 2 and "--workers must be >= 0" in bad.stderr


LEG_STUDY = REPO / "scripts" / "studies" / "leg_safety.toml"


#: The places the leg device acts on the leg (Leg.fmu's ``<place>_force_magnitude`` outputs).
LEG_DEVICE_PLACES = [
    "sebs_waist_anchor", "sebs_thigh_guide", "sebs_shank_guide", "sebs_foot_anchor",
    "eapb_thigh_anchor", "eapb_shank_anchor", "alas_shank_cuff", "alas_foot_cuff",
]  # fmt: skip


def test_leg_study_reports_the_peak_forces_of_the_device_on_the_leg(tmp_path):
    """leg_safety has one output per place the device acts on the leg, the peak of that
    place's force magnitude (an output of Leg.fmu's model description), and its report gives
    each place's largest peak over the cases with the case it came from."""
    import xml.etree.ElementTree as ET

    from stamas.sweeplib import reports

    s = study_mod.parse(tomllib.loads(LEG_STUDY.read_text()))
    md = ET.parse(REPO / "modelDescription" / "Leg.xml").getroot()
    outputs = {v.get("name") for v in md.iter("ScalarVariable") if v.get("causality") == "output"}
    for place in LEG_DEVICE_PLACES:
        assert s.outputs[f"peak_{place}_force"] == f"max(leg.{place}_force_magnitude)"
        assert f"{place}_force_magnitude" in outputs
    rng = np.random.default_rng(3)
    df = pd.DataFrame({"case": range(6), "band_force": [0.0, 40, 80, 0, 40, 80], "period": 1.0, "body_height": 1.755})
    for place in LEG_DEVICE_PLACES:
        df[f"peak_{place}_force"] = rng.uniform(0, 100, 6)
    lines = reports.device_forces(s, df)
    table = [line for line in lines if line.startswith("| ") and not line.startswith("| place")]
    assert len(table) == len(LEG_DEVICE_PLACES)
    for place, line in zip(LEG_DEVICE_PLACES, table):
        k = int(df[f"peak_{place}_force"].idxmax())
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[0] == place and int(cells[2]) == k
        assert float(cells[1]) == pytest.approx(df.loc[k, f"peak_{place}_force"], rel=1e-3)
    # peak_band_force is the band's tension, not a place: not in the table
    assert not any("band" == line.split("|")[1].strip() for line in table)


def test_leg_study_on_dask_equals_serial(client, dist_dir):
    """8 cases of the leg safety study (shortened to 1.5 s of walking each) on 2 workers."""
    missing = [f for f in ("Leg", "Astronaut", "LegCCU") if not (dist_dir / f"{f}.fmu").is_file()]
    if missing:
        pytest.skip(f"dist has no {', '.join(missing)}.fmu yet")
    raw = tomllib.loads(LEG_STUDY.read_text())
    raw["simulation"]["stop_time"] = 1.5
    s = study_mod.parse(raw)
    serial = run(s, cases=8, seed=1)
    assert (serial["status"] == "ok").all(), serial["error"].tolist()
    assert len(serial) == 8 and serial["band_force"].nunique() > 1
    pd.testing.assert_frame_equal(serial, run(s, client, cases=8, seed=1), check_exact=True)
    # the band force reaches the leg through the CCU: its peak follows the factor
    # (SMA lag: below the command, never above it)
    assert (serial["peak_band_force"] <= serial["band_force"] + 1e-9).all()
    loaded = serial["band_force"] > 0
    assert (serial.loc[loaded, "peak_band_force"] > 0.3 * serial.loc[loaded, "band_force"]).all()
    # margins are the FMU's break torque minus the peak *elastic* wall torque K|x| (what
    # Leg.fmu breaks a wall on), per joint: not set by the damping term, which the total wall
    # torque includes
    from fmpy import read_model_description

    md = read_model_description(str(dist_dir / "Leg.fmu"))
    brk = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("break_torque[")}
    for j in range(1, 9):
        intact = ~serial[f"broken[{j}]"].astype(bool)
        np.testing.assert_allclose(
            (serial[f"break_margin[{j}]"] + serial[f"peak_tau_wall_elastic[{j}]"])[intact],
            brk[f"break_torque[{j}]"],
            rtol=1e-12,
        )
        assert (serial[f"break_margin[{j}]"][~intact] == 0.0).all()
    # the knee touches its extension wall at heel strike in every walking case; there the
    # damping term makes the total wall torque larger than its elastic part, which would have
    # set the margin before
    knee_touch = serial["limit_reached[4]"].astype(bool)
    assert knee_touch.any()
    assert (
        serial.loc[knee_touch, "peak_tau_wall[4]"] > serial.loc[knee_touch, "peak_tau_wall_elastic[4]"]
    ).any()


HAND_STUDY = REPO / "scripts" / "studies" / "hand_sizing.toml"


def test_hand_study_scales_the_geometry_and_ramps_the_tendons(dist_dir):
    """The hand study's [set], [scale] and [inputs] reach Hand.fmu (two short cases, serial):
    the body height gives the hand length (scaling = from_body), the glove's volume follows."""
    if not (dist_dir / "Hand.fmu").is_file():
        pytest.skip("dist has no Hand.fmu yet")
    from fmpy import read_model_description

    raw = tomllib.loads(HAND_STUDY.read_text())
    raw.pop("worst", None)  # the outputs are replaced below
    raw.pop("population")  # the two statures below stand for two people of it
    raw["simulation"]["stop_time"] = 0.5
    raw["study"].update(design="grid")
    raw["factors"] = {
        "body_height": {"values": [1.525, 1.870]},
        "bearing_height": {"values": [0.009]},
        "suit_pressure": {"values": [29600.0]},
        "glove": {"values": [1.5]},
    }
    raw["outputs"] = {
        "hl": "first(hand.derived.hand_length)",
        "bh": "first(hand.tendon.bearing_height)",
        "pp3": "first(hand.length.PP3)",
        "c_mcp3": "first(hand.pressure_coefficient[11])",
        "k_pip3": "first(hand.glove_stiffness[12])",
        "command_end": "last(hand.tendon_force_command[3])",
        "force_end": "last(hand.tendon_force)",
    }
    s = study_mod.parse(raw)
    df = run(s)
    assert (df["status"] == "ok").all(), df["error"].tolist()
    md = read_model_description(str(dist_dir / "Hand.fmu"))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    # body_height reaches the FMU, whose hand length is ANSUR II's line on it, and which scales
    # the lengths inside (the parameters stay those of the 0.193 m reference hand); the
    # pressure coefficient is scaled as a volume of that hand length
    np.testing.assert_allclose(df["hl"], 0.0225 + 0.097285 * df["body_height"], rtol=1e-12)
    assert df["hl"][0] < 0.175 < 0.2 < df["hl"][1]
    np.testing.assert_allclose(df["bh"], 0.009, rtol=0, atol=0)
    np.testing.assert_allclose(df["pp3"], start["length.PP3"], rtol=0, atol=0)
    np.testing.assert_allclose(
        df["c_mcp3"], start["pressure_coefficient[11]"] * (df["hl"] / 0.193) ** 3, rtol=1e-12
    )
    np.testing.assert_allclose(df["k_pip3"], start["glove_stiffness[12]"] * 1.5, rtol=1e-12)
    # the command is sampled at the start of the last step (30 N/s), the force lags behind it
    np.testing.assert_allclose(df["command_end"], 30.0 * 0.49, rtol=1e-9)
    for i in range(1, 6):
        assert (df[f"force_end[{i}]"] > 0).all() and (df[f"force_end[{i}]"] < 30.0 * 0.5).all()


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_existing_cluster_without_this_package(tmp_path, dist_dir):
    """--scheduler: a `dask scheduler` and `dask worker` started from the venv, whose workers
    cannot import the package `stamas` (a preload takes the venv's editable install of it out
    of their import system, as on a machine that has no copy of the project), run the study
    (code and FMUs travel with the tasks), with uploaded and with shared FMUs, and give the
    serial table. The two workers (named by their addresses) ran their libcosim executions
    on different CPUs (each claimed its own)."""
    import time

    dask_cli = Path(sys.executable).parent / "dask"
    if not dask_cli.is_file():
        pytest.skip(f"{dask_cli} not found")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    without = tmp_path / "without_stamas.py"
    without.write_text(
        "import importlib.util, sys\n"
        "sys.meta_path[:] = [f for f in sys.meta_path if not getattr(f, '__module__', '').startswith('__editable__')]\n"
        "for m in [m for m in sys.modules if m == 'stamas' or m.startswith('stamas.')]:\n"
        "    del sys.modules[m]\n"
        "if importlib.util.find_spec('stamas') is not None:\n"
        "    raise RuntimeError('this worker can still import stamas')\n"
    )
    (tmp_path / "tmp").mkdir()
    env["TMPDIR"] = str(tmp_path / "tmp")  # the workers' CPU claims, apart from other runs'
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = []
    try:
        procs.append(
            subprocess.Popen(
                [
                    str(dask_cli),
                    "scheduler",
                    "--host",
                    "127.0.0.1",
                    "--port",
                    str(port),
                    "--dashboard-address",
                    "127.0.0.1:0",
                    "--no-show",
                ],
                cwd=tmp_path,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
        procs.append(
            subprocess.Popen(
                [
                    str(dask_cli),
                    "worker",
                    addr,
                    "--nthreads",
                    "1",
                    "--nworkers",
                    "2",
                    "--host",
                    "127.0.0.1",
                    "--no-dashboard",
                    "--preload",
                    str(without),
                ],
                cwd=tmp_path,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
        from distributed import Client

        deadline = time.monotonic() + 60
        with Client(addr, timeout="30s") as c:
            while len(c.scheduler_info()["workers"]) < 2:
                assert time.monotonic() < deadline, "the dask workers did not start within 60 s"
                time.sleep(0.2)
            assert c.run(lambda: __import__("importlib").util.find_spec("stamas") is None) == {
                w: True for w in c.scheduler_info()["workers"]
            }
        s = study_mod.load(OSC_STUDY)
        serial = run(s)
        for transfer in ("upload", "shared"):
            remote, _, info = runner.execute(s, REPO, scheduler=addr, transfer=transfer)
            assert info["ok"] == 8, remote["error"].tolist()
            pd.testing.assert_frame_equal(serial, remote, check_exact=True)
        with Client(addr, timeout="30s") as c:
            claims = c.run(
                lambda: {k: v[0] for k, v in getattr(sys.modules.get("_stamas_sweep_cache"), "cpu_claims", {}).items()}
            )
        if len(os.sched_getaffinity(0)) >= 2:
            cpus = [set(x.values()) for x in claims.values()]
            assert [len(x) for x in cpus] == [1, 1] and not cpus[0] & cpus[1], claims
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_hand_ramp_force_holds_the_finger_at_90_percent(dist_dir):
    """The ramp's required force, applied as a constant command, settles each finger at 90 %
    closure (nominal hand: long fingers within 0.005, the thumb within 0.01)."""
    if not (dist_dir / "Hand.fmu").is_file():
        pytest.skip("dist has no Hand.fmu yet")
    raw = tomllib.loads(HAND_STUDY.read_text())
    raw.pop("worst", None)  # the outputs are replaced below
    # the nominal hand (0.193 m) as the explicit parameter, outside the population
    raw.pop("population")
    raw["set"].pop("hand.body_height")
    raw["set"].update({"hand.scaling": 1, "hand.hand_length": 0.193})
    raw["scale"]["hand.pressure_coefficient"] = "1.0"
    raw["study"].update(design="grid")
    raw["factors"] = {
        "bearing_height": {"values": [0.012]},
        "suit_pressure": {"values": [29600.0]},
        "glove": {"values": [1.0]},
    }
    ramp = run(study_mod.parse(raw))
    assert ramp["status"][0] == "ok", ramp["error"][0]
    forces = [float(ramp[f"required_force[{i}]"][0]) for i in range(1, 6)]
    assert all(100.0 < f < 1500.0 for f in forces), forces
    hold = copy.deepcopy(raw)
    hold["simulation"]["stop_time"] = 3.0
    hold["inputs"] = {"hand.tendon_force_command": f"array([{', '.join(map(repr, forces))}])"}
    hold["outputs"] = {"closure_final": "last(closure)", "force_final": "last(hand.tendon_force)"}
    held = run(study_mod.parse(hold))
    assert held["status"][0] == "ok", held["error"][0]
    for i, f in enumerate(forces, start=1):
        assert held[f"force_final[{i}]"][0] == pytest.approx(f, rel=1e-3)
        # measured: 0.9001 (little) to 0.9007 (index), thumb 0.9059; the pose at a given
        # tendon force depends slightly on the path that led there (ramp vs step from the
        # relaxed pose), most for the thumb with its five joints
        tol = 0.01 if i == 1 else 0.005
        assert held[f"closure_final[{i}]"][0] == pytest.approx(0.9, abs=tol)
