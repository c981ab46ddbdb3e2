"""The rigid-body part of the Leg's exact Jacobians against Pinocchio's analytic derivatives.

`limb-oracle` returns, per configuration, `d qdd / d(q, qd, tau)` of the forward dynamics at
`q`, `qd` and the torques `rnea(q, qd, qdd)`, computed twice: by forward-mode automatic
differentiation (limb's `derivatives` module, on which the Leg's `C` and `D` and its
directional derivatives are built) and by the analytic recursion (limb's `rnea_derivatives`,
the rigid-body part of the Leg's `A` and `B`, `LegModel::state_jacobians`). Each must give the three matrices of Pinocchio's
`computeABADerivatives` (Carpentier and Mansard 2018, analytic derivatives of the
articulated-body algorithm) to 1e-9, relative to the
largest entry of each matrix, on the Table I/II leg (built in Pinocchio from the paper's
tables, as in test_limb_oracle.py) at 100 random configurations within the ranges of motion
and 100 anywhere on the circle.
"""
import math

import numpy as np
import pinocchio as pin
import pytest

from support.leg_oracle import limb_results, pinocchio_leg

TOL = 1e-9

# Table II's ranges of motion (deg), Table I order (as fmu-leg's RANGE_OF_MOTION_*).
ROM_LOWER = [-30, -45, -20, -140, -10, -35, -20, -30]
ROM_UPPER = [45, 35, 120, 2, 15, 20, 10, 30]


def configurations(seed, within_range):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(100):
        if within_range:
            q = np.radians(rng.uniform(ROM_LOWER, ROM_UPPER))
        else:
            q = rng.uniform(-math.pi, math.pi, 8)
        out.append((q, rng.uniform(-2, 2, 8), rng.uniform(-5, 5, 8)))
    return out


@pytest.mark.parametrize("path", ["aba_derivatives", "analytic_derivatives"], ids=["dual-numbers", "analytic"])
@pytest.mark.parametrize("within_range", [True, False], ids=["range-of-motion", "full-circle"])
def test_aba_derivatives_match_pinocchio(within_range, path):
    configs = configurations(2718 if within_range else 3141, within_range)
    results = limb_results(configs)
    model, data = pinocchio_leg()
    worst = {"dqdd_dq": 0.0, "dqdd_dqd": 0.0, "dqdd_dtau": 0.0}
    for (q, qd, _), res in zip(configs, results):
        tau = np.array(res["rnea"])
        pin.computeABADerivatives(model, data, q, qd, tau)
        minv = np.triu(data.Minv) + np.triu(data.Minv, 1).T
        ours = res[path]
        for key, theirs in (("dqdd_dq", data.ddq_dq), ("dqdd_dqd", data.ddq_dv), ("dqdd_dtau", minv)):
            mine = np.array(ours[key])
            rel = np.abs(mine - theirs).max() / np.abs(theirs).max()
            worst[key] = max(worst[key], rel)
    print(f"{path}: worst relative differences from Pinocchio:", worst)
    for key, v in worst.items():
        assert v < TOL, f"{path} {key} differs from Pinocchio's computeABADerivatives by {v:e}"


def test_the_comparison_can_fail():
    """A derivative off by one part in 1e8 in its largest entry is caught."""
    configs = configurations(1, True)[:1]
    res = limb_results(configs)[0]
    model, data = pinocchio_leg()
    q, qd, _ = configs[0]
    pin.computeABADerivatives(model, data, q, qd, np.array(res["rnea"]))
    mine = np.array(res["aba_derivatives"]["dqdd_dq"])
    mine[np.unravel_index(np.abs(mine).argmax(), mine.shape)] *= 1 + 1e-8
    assert np.abs(mine - data.ddq_dq).max() / np.abs(data.ddq_dq).max() > TOL
