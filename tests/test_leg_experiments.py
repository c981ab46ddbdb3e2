"""The leg co-simulation (Leg + LegCCU + Astronaut) gives the same results under fmpy's
master loop and under libcosimpy loaded from the SSD of the coupling.

Both masters delay every connection by one communication step, so they must agree to within
what one step changes (in practice to rounding). Short versions of the two experiments keep
this fast; ``scripts/demo`` runs the full ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts" / "experiments"))

import fmi2c  # noqa: E402
import leg_cosim as lc  # noqa: E402
import leg_extension  # noqa: E402
import leg_walking  # noqa: E402


def test_checked_in_ssd_is_the_coupling():
    assert lc.SSD.read_text() == lc.ssd_text(), "regenerate scripts/ssp/leg_coupling.ssd"
    # Every connector names a variable of its FMU, with the right causality.
    import zipfile

    mds = {}
    for inst, model in lc.INSTANCES.items():
        with zipfile.ZipFile(lc.DIST / f"{model}.fmu") as z:
            mds[inst] = fmi2c.parse_model_description(z.read("modelDescription.xml"))
    for typ, si, sv, ti, tv in lc.connections():
        assert mds[si].var(sv).causality == "output", (si, sv)
        assert mds[ti].var(tv).causality == "input", (ti, tv)
        assert mds[si].var(sv).type == mds[ti].var(tv).type == typ


def compare(a, b):
    ta, tb = np.round(a["time"], 9), np.round(b["time"], 9)
    common = np.intersect1d(ta, tb)
    assert len(common) >= 0.9 * len(tb)
    ia, ib = np.searchsorted(ta, common), np.searchsorted(tb, common)
    worst = 0.0
    for k in a:
        if k == "time":
            continue
        x, y = a[k][ia], b[k][ib]
        # What one communication step changes, around each sample.
        step = np.abs(np.diff(a[k]))
        bound = np.maximum(np.r_[step, 0.0], np.r_[0.0, step])[ia] + 1e-9 * (1 + np.abs(x))
        bad = np.abs(x - y) > bound
        assert not bad.any(), f"{k}: differs by {np.max(np.abs(x - y)):.3g} at t = {common[bad][0]}"
        worst = max(worst, float(np.max(np.abs(x - y))))
    return worst


@pytest.mark.parametrize("which", ["extension", "walking"])
def test_fmpy_and_libcosim_agree(which):
    if which == "extension":
        sc = leg_extension.scenario(t_end=3.0, every=10)
        # A device phase inside the short run, so the CCU and the SMA take part.
        sc.schedule = [(1.5, "ccu", "exercise_level", 3)]
    else:
        sc = leg_walking.scenario(level=2, t_end=2.0, every=10)
    a = lc.run_fmpy(sc)
    b = lc.run_libcosim(sc)
    worst = compare(a, b)
    assert worst < 1e-9, f"the masters differ by {worst:.3g}"
    # The scenario did something.
    assert np.ptp(a["leg.q[4]"]) > 0.05
    if which == "extension":
        assert np.max(a["leg.band_force"]) > 1.0
