"""Hand.fmu and HandCCU.fmu: fmpy validation, and the two hand experiments run by a plain
fmpy master and by libcosimpy from their SSP files agree (short versions of
scripts/experiments/hand_closing.py and hand_feedforward.py)."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="module")
def experiments(repo_root, dist_dir):
    from stamas.experiments import hand_closing, hand_feedforward

    return hand_closing, hand_feedforward


@pytest.mark.parametrize("name", ["Hand", "HandCCU"])
def test_fmpy_validation_is_clean(fmu_path, name):
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmu_path(name))) == []


def test_closing_agrees_between_fmpy_and_libcosim(experiments, repo_root, monkeypatch):
    hc, _ = experiments
    monkeypatch.chdir(repo_root)
    # 60 N/s: 180 N at t = 5 s.
    a = hc.run_fmpy(stop=5.5, rate=60.0)
    b = hc.run_cosim(stop=5.5, rate=60.0)
    assert np.allclose(a["time"], b["time"], rtol=0, atol=1e-12)
    for j in hc.MIDDLE:
        assert np.max(np.abs(a[f"q[{j}]"] - b[f"q[{j}]"])) < 1e-9, j
    assert np.max(np.abs(a["tendon_force[3]"] - b["tendon_force[3]"])) < 1e-9
    # The run does what the experiment is about: the finger closes under the tendon.
    assert a["tendon_force[3]"][-1] > 170.0
    assert np.degrees(a["q[12]"][-1]) > 60.0 and np.degrees(a["q[11]"][-1]) > 40.0
    assert np.max(a["torque_residual"]) < 1e-9


def test_feedforward_agrees_between_fmpy_and_libcosim(experiments, repo_root, monkeypatch):
    hc, ff = experiments
    monkeypatch.chdir(repo_root)
    a = ff.run_fmpy(stop=5.0, end=3.0)
    b = ff.run_cosim(stop=5.0, end=3.0)
    for k in [f"q[{j}]" for j in hc.MIDDLE] + ["tendon_force[3]", "tip_sensor_force[3]"]:
        assert np.max(np.abs(a[k] - b[k])) < 1e-9, k
    t = a["time"]
    # Gain 3 through the sampled controller and the SMA lag: the tendon force follows
    # three times the sensor force, and falls after the release.
    i = int(np.argmax(t >= 3.0)) - 1
    assert a["tendon_force_command[3]"][i] == pytest.approx(3.0 * a["tip_sensor_force[3]"][i - 1], rel=1e-12)
    assert a["tendon_force[3]"][-1] < a["tendon_force[3]"][i]
    assert np.degrees(a["q[12]"][-1]) < np.degrees(a["q[12]"][i])


def test_closing_plot_shows_the_paper_and_the_ledgers_verdicts(experiments, repo_root, monkeypatch, tmp_path):
    """closing.png: titled with the ledger's verdicts (from the rows it is given), no panel for
    MCP3.1 (nothing drives it: its torques are rounding noise), the paper's 180 N and our force for
    90 % closure drawn and labelled; bearings.png and feedforward.png carry their verdicts too."""
    from stamas import fidelity

    hc, ff = experiments
    monkeypatch.chdir(repo_root)
    monkeypatch.setattr(hc, "OUT", tmp_path)
    monkeypatch.setattr(ff, "OUT", tmp_path)
    r = hc.run_fmpy(stop=5.5, rate=60.0)
    lock = {"lock_force": 185.0, "pip_max_deg": 116.3, "before_limit": False, "fall_deg": 0.0}
    bearings = [{"bearing_height_mm": 12.0, "pip3_max_deg": 116.3, "pip3_lock_force_N": 185.0,
                 "pip3_locks_before_limit": False, "_force": r["tendon_force[3]"], "_pip": r["q[12]"]}]
    par = {f"glove_stiffness[{j}]": k for j, k in zip(hc.MIDDLE, [6.4, 5.2, 3.2, 2.8])}
    par |= {f"q_relaxed[{j}]": x for j, x in zip(hc.MIDDLE, [0.0, 0.2443, 0.3491, 0.3491])}
    par |= {"q_upper[11]": 1.483, "q_upper[12]": 2.017, "tendon.bearing_height": 0.012}
    rows = hc.fidelity_rows(0.80, 0.95, 288.0, {"MCP3.2": 0.67, "PIP3": 0.98, "DIP3": 0.80},
                            {"MCP3.2": 14.9, "PIP3": 2.9, "DIP3": 8.3}, lock, bearings,
                            {"thumb": 175.0, "middle": 392.0}, par, {"PIP3": 189.0})
    import matplotlib.pyplot as plt

    saved = {}
    real_save = fidelity.save_figure

    def keep(fig, path, **kw):
        saved[path.name] = fig
        real_save(fig, path, **kw)

    monkeypatch.setattr(fidelity, "save_figure", keep)
    monkeypatch.setattr(plt, "close", lambda fig=None: None)
    hc.plots(r, rows)
    hc.bearing_plot(bearings, rows)
    title = fidelity.figure_title(tmp_path / "closing.png")
    assert fidelity.verdict(rows, ["nearly-closed-180N", "no-change-above-180N", "pip-falls-fig12"], 120) in title
    assert "nearly-closed-180N differs: closure at 180 N 0.8 (band >= 0.85); force for 90 % closure +108.0 N (+60 %)" in title
    fig = saved["closing.png"]
    titles = [ax.get_title() for ax in fig.axes]
    assert not any("MCP3.1" in t for t in titles) and len(fig.axes) == 4, titles
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert "paper: nearly completely closed at 180 N" in texts and "ours: 90 % closed at 288 N" in texts
    assert sorted(x.get_xdata()[0] for x in fig.axes[0].lines if x.get_linestyle() in (":", "--")) == [180.0, 288.0]
    assert fidelity.verdict(rows, ["bearing-distance-locks-pip"], 90) in fidelity.figure_title(tmp_path / "bearings.png")
    ffr = ff.run_fmpy(stop=5.0, end=3.0)
    ff_rows = ff.fidelity_rows(ffr, 10, 200, 1.0, {})
    ff.plots(ffr, ff_rows)
    assert fidelity.verdict(ff_rows, ["fig13-resistance-grows", "fig13-opens"], 100) in fidelity.figure_title(
        tmp_path / "feedforward.png")
