"""Times the Leg's derivatives beside Pinocchio's and MuJoCo's, in one run. Run by
scripts/bench-derivatives.

* ours: fmu-leg's `jacobian_timing` example (Rust, in-process): the rigid body's
  `d qdd / d(q, qd, tau)` by the analytic derivatives and by forward-mode AD, the full Leg's
  `A` (19 x 19) and `B` (19 x 17) with its devices and walls (analytic, and by forward-mode AD
  alone; analytic with the knee in wall contact), `A, B, C, D`, one directional derivative,
  one right-hand side;
* Pinocchio: `computeABADerivatives` (analytic, Carpentier and Mansard 2018) of the same
  chain, built from the paper's Table I/II (`stamas.leg_tables`, as the oracle tests);
* MuJoCo: `mjd_transitionFD` (finite differences of one discrete-time step, centred and
  forward) of the same chain written as MJCF from the same tables, and `mjd_inverseFD`.

Both libraries get the pose, speeds and torques the Rust side used, and both chains are
checked against limb's mass matrix (and Pinocchio's derivatives against ours) before timing,
so every figure is of the same mechanics. Python-side figures include one Python-to-C call.
"""
import argparse
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from stamas.leg_tables import ARMATURE, LINKS, TABLE_I

ROOT = Path(__file__).resolve().parents[1]
ORACLE = ROOT / "target" / "release" / "limb-oracle"
TIMING = ROOT / "target" / "release" / "examples" / "jacobian_timing"

# MuJoCo refuses massless moving bodies: the four massless frames get 1e-12 kg and 1e-12
# kg.m2, which changes M by about 1e-12 (checked below).
TINY_MASS, TINY_INERTIA = 1e-12, 1e-12


def pinocchio_leg(gravity):
    model = pin.Model()
    parent = 0
    for i, (alpha, a, theta, d) in enumerate(TABLE_I):
        rx = pin.SE3(pin.utils.rotate("x", math.radians(alpha)), np.zeros(3))
        tx = pin.SE3(np.eye(3), np.array([a, 0.0, 0.0]))
        rz = pin.SE3(pin.utils.rotate("z", math.radians(theta)), np.zeros(3))
        tz = pin.SE3(np.eye(3), np.array([0.0, 0.0, d]))
        jid = model.addJoint(parent, pin.JointModelRZ(), rx * tx * rz * tz, f"joint{i + 1}")
        m, com, inertia = LINKS[i]
        model.appendBodyToJoint(jid, pin.Inertia(m, com, inertia), pin.SE3.Identity())
        parent = jid
    model.armature = np.array(ARMATURE)
    model.gravity.linear = np.array(gravity)
    return model, model.createData()


def nums(values):
    return " ".join(repr(float(v)) for v in values)


def mjcf(gravity, timestep=1e-3):
    """The leg as MJCF: one body per joint frame (modified DH placement), a hinge about its z."""
    xml = [
        '<mujoco model="stamas_leg">',
        # (mjd_transitionFD does not support RK4: MuJoCo's default semi-implicit Euler.)
        f'  <option timestep="{timestep}" gravity="{nums(gravity)}"/>',
        "  <worldbody>",
    ]
    indent = "    "
    for i, (alpha, a, theta, d) in enumerate(TABLE_I):
        al, th = math.radians(alpha), math.radians(theta)
        # RotX(alpha) TransX(a) RotZ(theta) TransZ(d): origin (a, -sin(alpha) d, cos(alpha) d),
        # rotation RotX(alpha) RotZ(theta) as the quaternion product qx qz (w, x, y, z).
        pos = (a, -math.sin(al) * d, math.cos(al) * d)
        cx, sx, cz, sz = math.cos(al / 2), math.sin(al / 2), math.cos(th / 2), math.sin(th / 2)
        quat = (cx * cz, sx * cz, -sx * sz, cx * sz)
        m, com, inertia = LINKS[i]
        if m == 0.0:
            m, inertia = TINY_MASS, np.eye(3) * TINY_INERTIA
        full = (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])
        xml += [
            f'{indent}<body name="link{i + 1}" pos="{nums(pos)}" quat="{nums(quat)}">',
            f'{indent}  <joint name="joint{i + 1}" type="hinge" axis="0 0 1" armature="{ARMATURE[i]!r}" '
            'limited="false"/>',
            f'{indent}  <inertial pos="{nums(com)}" mass="{float(m)!r}" fullinertia="{nums(full)}"/>',
        ]
        indent += "  "
    for _ in TABLE_I:
        indent = indent[:-2]
        xml.append(f"{indent}</body>")
    xml += ["  </worldbody>", "  <actuator>"]
    xml += [f'    <motor joint="joint{i + 1}" gear="1"/>' for i in range(8)]
    xml += ["  </actuator>", "</mujoco>"]
    return "\n".join(xml)


def per_call_ns(fn, calls, repeats=7):
    fn()
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        for _ in range(calls):
            fn()
        samples.append((time.perf_counter_ns() - t0) / calls)
    return float(np.median(samples))


def limb_mass_matrix(q, qd, gravity):
    req = {"chain": "table_i_leg", "gravity": gravity,
           "configs": [{"q": list(q), "qd": list(qd), "qdd": [0.0] * 8}]}
    out = subprocess.run([str(ORACLE)], input=json.dumps(req), capture_output=True, text=True, check=True)
    return json.loads(out.stdout)["results"][0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--calls", type=int, default=2000, help="calls per timing sample")
    ap.add_argument("--write-mjcf", type=Path, help="also write the leg's MJCF to this file")
    args = ap.parse_args()

    ours = json.loads(subprocess.run([str(TIMING), str(args.calls)], capture_output=True, text=True,
                                     check=True).stdout)
    q, qd, tau, g = (np.array(ours[k]) for k in ("q", "qd", "tau", "gravity"))
    ref = limb_mass_matrix(q, qd, g.tolist())
    m_limb = np.array(ref["mass_matrix"])

    model, data = pinocchio_leg(g)
    m_pin = pin.crba(model, data, q)
    m_pin = np.triu(m_pin) + np.triu(m_pin, 1).T
    assert np.abs(m_pin - m_limb).max() < 1e-12, "Pinocchio's leg is not limb's"
    pin.computeABADerivatives(model, data, q, qd, tau)
    d_pin = 0.0
    for ours_key, theirs in (("ddq_dq", data.ddq_dq), ("ddq_dv", data.ddq_dv), ("minv", data.Minv)):
        theirs = np.triu(theirs) + np.triu(theirs, 1).T if ours_key == "minv" else theirs
        d = np.abs(np.array(ours[ours_key]) - theirs).max() / np.abs(theirs).max()
        assert d < 1e-9, f"our analytic {ours_key} differs from Pinocchio's by {d:e} (relative)"
        d_pin = max(d_pin, d)

    spec = mjcf(g)
    if args.write_mjcf:
        args.write_mjcf.write_text(spec + "\n")
    mm = mujoco.MjModel.from_xml_string(spec)
    md = mujoco.MjData(mm)
    md.qpos[:], md.qvel[:], md.ctrl[:] = q, qd, tau
    mujoco.mj_forward(mm, md)
    m_mj = np.zeros((8, 8))
    mujoco.mj_fullM(mm, md, m_mj)
    dm = np.abs(m_mj - m_limb).max()
    assert dm < 1e-9, f"MuJoCo's leg is not limb's: M differs by {dm:e}"
    qdd_mj = md.qacc.copy()
    qdd_pin = pin.aba(model, data, q, qd, tau)
    assert np.abs(qdd_mj - qdd_pin).max() < 1e-8 * (1 + np.abs(qdd_pin).max())

    def pin_derivatives():
        pin.computeABADerivatives(model, data, q, qd, tau)

    nx, nu = 2 * mm.nv + mm.na, mm.nu
    a_mj, b_mj = np.zeros((nx, nx)), np.zeros((nx, nu))

    def mj_transition(centered):
        def run():
            md.qpos[:], md.qvel[:], md.ctrl[:] = q, qd, tau
            mujoco.mjd_transitionFD(mm, md, 1e-6, centered, a_mj, b_mj, None, None)
        return run

    dfdq, dfdv, dfda = (np.zeros((8, 8)) for _ in range(3))
    md.qacc[:] = qdd_mj

    def mj_inverse():
        mujoco.mjd_inverseFD(mm, md, 1e-6, 0, dfdq, dfdv, dfda, None, None, None, None)

    calls = args.calls
    res = {
        "ours: rigid body d qdd/d(q, qd, tau) (Rust, analytic)": ours["rigid_body_analytic_ns"],
        "ours: rigid body d qdd/d(q, qd, tau) (Rust, dual numbers)": ours["rigid_body_ns"],
        "ours: Leg A (19x19) and B (19x17), devices and walls": ours["state_jacobians_ns"],
        "ours: Leg A and B by forward-mode AD alone": ours["state_jacobians_ad_ns"],
        "ours: Leg A and B, the knee pushed by its wall": ours["state_jacobians_wall_ns"],
        f"ours: Leg A, B, C, D ({ours['outputs']} outputs)": ours["jacobians_ns"],
        f"ours: one directional derivative (19 + {ours['outputs']} values)": ours["directional_ns"],
        "ours: one right-hand side (f64, the step's)": ours["derivative_ns"],
        "Pinocchio computeABADerivatives (rigid body)": per_call_ns(pin_derivatives, calls),
        "MuJoCo mjd_transitionFD centred (rigid body, 16x16 + 16x8)": per_call_ns(mj_transition(True), calls),
        "MuJoCo mjd_transitionFD forward (rigid body)": per_call_ns(mj_transition(False), calls),
        "MuJoCo mjd_inverseFD (rigid body, inverse dynamics)": per_call_ns(mj_inverse, calls),
        "Python call overhead (pin.SE3.Identity)": per_call_ns(pin.SE3.Identity, calls),
    }
    width = max(map(len, res))
    print(f"Leg derivatives, {calls} calls per sample, median of 7 samples (us per call):")
    for k, v in res.items():
        print(f"  {k:<{width}}  {v / 1000:9.2f}")
    print(f"  (MuJoCo {mujoco.__version__}, Pinocchio {pin.__version__}; MJCF M equals limb's to {dm:.1e};"
          f" our analytic d qdd/d(q, qd, tau) equals Pinocchio's to {d_pin:.1e} relative)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
