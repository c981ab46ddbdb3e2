"""Times the chains of limb's `dynamics` bench in Pinocchio and prints them beside limb's
criterion medians (read from target/criterion), with the ratio. Run by scripts/bench-dynamics.

The chains are rebuilt in Pinocchio from limb-oracle's description (joint placements and
inertias), and checked against limb's RNEA and mass matrix before timing, so both sides time
the same mechanics. Pinocchio is called from Python: each figure includes the cost of one
Python-to-C++ call, which is measured separately (a trivial binding call) and printed.
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[1]
ORACLE = ROOT / "target" / "release" / "limb-oracle"
CRITERION = ROOT / "target" / "criterion"


def describe(chain, n):
    rng = np.random.default_rng(5)
    q, qd, qdd = (rng.uniform(-1, 1, n) for _ in range(3))
    req = {"chain": chain, "configs": [{"q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist()}]}
    out = subprocess.run([str(ORACLE)], input=json.dumps(req), capture_output=True, text=True, check=True)
    res = json.loads(out.stdout)
    return res["joints"], (q, qd, qdd), res["results"][0]


def build(joints):
    model = pin.Model()
    for j in joints:
        placement = np.array(j["placement"])
        se3 = pin.SE3(placement[:3, :3], placement[:3, 3])
        jid = model.addJoint(j["parent"] + 1, pin.JointModelRZ(), se3, j["name"])
        model.appendBodyToJoint(
            jid, pin.Inertia(j["mass"], np.array(j["com"]), np.array(j["inertia"])), pin.SE3.Identity()
        )
    # limb adds each joint's armature to M_ii and `armature qdd_i` to the RNEA, as Pinocchio's.
    model.armature = np.array([j.get("armature", 0.0) for j in joints])
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    return model, model.createData()


def per_call_ns(fn, calls=20000, repeats=7):
    fn()
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        for _ in range(calls):
            fn()
        samples.append((time.perf_counter_ns() - t0) / calls)
    return float(np.median(samples))


def limb_median_ns(name):
    f = CRITERION / name / "new" / "estimates.json"
    if not f.exists():
        return None
    return json.loads(f.read_text())["median"]["point_estimate"]


def main(argv=None):
    ap = argparse.ArgumentParser(description="the Pinocchio half of scripts/bench-dynamics")
    ap.add_argument("--calls", type=int, default=20000, help="calls per timing sample (default 20000)")
    calls = ap.parse_args(argv).calls
    if calls < 1:
        ap.error("--calls must be >= 1")
    leg_joints, (q, qd, qdd), leg_ref = describe("table_i_leg", 8)
    leg, leg_data = build(leg_joints)
    tau = pin.rnea(leg, leg_data, q, qd, qdd)
    m = pin.crba(leg, leg_data, q)
    m = np.triu(m) + np.triu(m, 1).T
    err = max(np.abs(tau - leg_ref["rnea"]).max(), np.abs(m - np.array(leg_ref["mass_matrix"])).max())
    assert err < 1e-10, f"Pinocchio leg differs from limb by {err:e}"

    hand_joints, (qh, _, _), hand_ref = describe("hand_tree", 22)
    hand, hand_data = build(hand_joints)
    pin.forwardKinematics(hand, hand_data, qh)
    perr = max(
        np.abs(hand_data.oMi[i + 1].homogeneous - np.array(hand_ref["joint_poses"][i])).max() for i in range(22)
    )
    assert perr < 1e-12, f"Pinocchio hand poses differ from limb by {perr:e}"

    overhead = per_call_ns(lambda: leg_data.oMi, calls)  # a trivial binding call
    rows = [
        ("leg forward dynamics (pin.aba)", lambda: pin.aba(leg, leg_data, q, qd, tau), "leg_forward_dynamics"),
        (
            "leg poses + forward dynamics at them (pin.aba)",
            lambda: pin.aba(leg, leg_data, q, qd, tau),
            "leg_kinematics_and_forward_dynamics_at_poses",
        ),
        ("leg RNEA (pin.rnea)", lambda: pin.rnea(leg, leg_data, q, qd, qdd), "leg_rnea"),
        ("leg CRBA (pin.crba)", lambda: pin.crba(leg, leg_data, q), "leg_crba"),
        ("leg poses (pin.forwardKinematics)", lambda: pin.forwardKinematics(leg, leg_data, q), "leg_forward_kinematics"),
        ("hand poses (pin.forwardKinematics)", lambda: pin.forwardKinematics(hand, hand_data, qh), "hand_poses"),
        (
            "hand poses + all Jacobians (pin.computeJointJacobians)",
            lambda: pin.computeJointJacobians(hand, hand_data, qh),
            "hand_poses_and_link_jacobians",
        ),
    ]
    print(f"Python binding call overhead (included in every Pinocchio figure): {overhead:.0f} ns\n")
    head = f"{'chain / algorithm':56s} {'pinocchio':>10s} {'limb wall':>10s} {'limb cpu':>10s} {'pin/limb':>9s}"
    print(head)
    print("-" * len(head))
    for label, fn, bench in rows:
        p = per_call_ns(fn, calls)
        lw = limb_median_ns(f"wall_{bench}")
        lc = limb_median_ns(f"cpu_{bench}")
        fmt = lambda v: f"{v:8.0f}ns" if v is not None else f"{'-':>10s}"
        ratio = f"{p / lw:8.2f}x" if lw else f"{'-':>9s}"
        print(f"{label:56s} {fmt(p)} {fmt(lw)} {fmt(lc)} {ratio}")
    print("\npin/limb = Pinocchio (from Python) / limb wall-clock median; > 1 means limb is faster.")
    print("limb cpu = thread CPU time (excludes time spent waiting for a core on a loaded machine).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
