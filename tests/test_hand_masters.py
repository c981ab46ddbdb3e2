"""Hand.fmu and HandCCU.fmu: fmpy validation, and the two hand experiments run by a plain
fmpy master and by libcosimpy from their SSP files agree (short versions of
scripts/experiments/hand_closing.py and hand_feedforward.py)."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

EXPERIMENTS = Path(__file__).resolve().parent.parent / "scripts" / "experiments"


@pytest.fixture(scope="module")
def experiments(repo_root, dist_dir):
    sys.path.insert(0, str(EXPERIMENTS))
    try:
        yield importlib.import_module("hand_closing"), importlib.import_module("hand_feedforward")
    finally:
        sys.path.remove(str(EXPERIMENTS))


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
