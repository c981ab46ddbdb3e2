//! The forces between the device and the leg: they sum to the device's
//! joint torques through the point Jacobians, each is zero when its device is off, and the
//! outputs carry them with their magnitudes.
use crate::devices::{Contact, Interface};
use crate::model::{I_ALAS, I_EAP, I_SEBS};
use crate::tests::{allocations, setup, start, vr};
use crate::{Leg, State, N, RANGE_OF_MOTION_LOWER, RANGE_OF_MOTION_UPPER};
use fmi_core::{Model, Table, Values};
use limb::point_jacobian;
use nalgebra::{SVector, Vector3};

/// A deterministic pseudo-random sequence in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The defaults with the SEBS on its lag model (its state is then the band's SMA force
/// itself) and the EAP band shorter, so that it pulls at most poses (at its default rest
/// length it is slack but near the straight knee).
fn acting() -> (Table, Values) {
    let (t, mut v) = setup();
    v.integer[vr(&t, "sebs.model")] = 1;
    v.real[vr(&t, "eapb.rest_length")] = 0.1;
    (t, v)
}

fn lag_leg() -> (Table, Values, Leg) {
    let (t, mut v) = acting();
    let (leg, _) = start(&mut v);
    (t, v, leg)
}

/// A random pose within the ranges of motion and zero velocity, with the SEBS force
/// `sebs` (N), the ALAS torque `alas` (N.m) and the EAPB's electrostatic force `eap` (N).
fn random_state(rng: &mut Lcg, sebs: f64, alas: f64, eap: f64) -> State {
    let mut x = State::zeros();
    for i in 0..N {
        x[i] = rng.range(RANGE_OF_MOTION_LOWER[i], RANGE_OF_MOTION_UPPER[i]);
    }
    x[I_SEBS] = sebs;
    x[I_ALAS] = alas;
    x[I_EAP] = eap;
    x
}

/// Sets the state, writes the outputs and returns the device torque and the interface forces.
fn at(leg: &mut Leg, v: &mut Values, x: State) -> (SVector<f64, N>, Interface) {
    leg.model.set_state(x).unwrap();
    leg.outputs(v);
    let parts = leg.model.parts(&leg.inputs);
    (parts.device, leg.model.interface(&parts))
}

/// `sum_i J_i(q)^T F_i` over the contacts on links (the hip base's reach no joint), each
/// point's Jacobian from limb's `point_jacobian` (not the force mapping the model uses).
fn jacobian_torques(leg: &Leg, iface: &Interface) -> SVector<f64, N> {
    let (chain, ws) = (leg.model.chain(), leg.model.workspace());
    let mut tau = SVector::<f64, N>::zeros();
    for c in iface.contacts() {
        if let Some(l) = c.link {
            let j = point_jacobian(chain, ws, l, &c.local).unwrap();
            tau += j.fixed_rows::<3>(0).transpose() * c.force;
        }
    }
    tau
}

fn out3(t: &Table, v: &Values, name: &str) -> Vector3<f64> {
    Vector3::from_fn(|k, _| v.real[vr(t, &format!("{name}[{}]", k + 1))])
}

fn out_pad(t: &Table, v: &Values, name: &str, p: usize) -> Vector3<f64> {
    Vector3::from_fn(|k, _| v.real[vr(t, &format!("{name}[{p},{}]", k + 1))])
}

/// The outputs' force vectors and magnitudes, by place, with the points the viewer draws.
fn outputs(t: &Table, v: &Values) -> Vec<(String, Vector3<f64>, Vector3<f64>, f64)> {
    let mut o = Vec::new();
    for (place, point) in [
        ("sebs_waist_anchor", "sebs_waist"),
        ("sebs_thigh_guide", "sebs_thigh"),
        ("sebs_shank_guide", "sebs_shank"),
        ("sebs_foot_anchor", "sebs_foot"),
        ("eapb_thigh_anchor", "eapb_thigh"),
        ("eapb_shank_anchor", "eapb_shank"),
    ] {
        o.push((
            place.to_string(),
            out3(t, v, point),
            out3(t, v, &format!("{place}_force")),
            v.real[vr(t, &format!("{place}_force_magnitude"))],
        ));
    }
    for cuff in ["alas_shank_cuff", "alas_foot_cuff"] {
        for p in 1..=2 {
            o.push((
                format!("{cuff}[{p}]"),
                out_pad(t, v, cuff, p),
                out_pad(t, v, &format!("{cuff}_force"), p),
                v.real[vr(t, &format!("{cuff}_force_magnitude"))],
            ));
        }
    }
    o
}

#[test]
fn interface_forces_sum_to_the_device_torque_through_the_point_jacobians() {
    let (t, mut v, mut leg) = lag_leg();
    let mut rng = Lcg(24);
    let mut checked = 0;
    for _ in 0..200 {
        let (sebs, alas, eap) = (
            rng.range(0.0, 150.0),
            rng.range(-10.0, 10.0),
            rng.range(0.0, 20.0),
        );
        let x = random_state(&mut rng, sebs, alas, eap);
        let (device, iface) = at(&mut leg, &mut v, x);
        let tau = jacobian_torques(&leg, &iface);
        let scale = device.amax();
        assert!(scale > 0.0);
        let err = (tau - device).amax();
        assert!(
            err <= 1e-10 * scale,
            "sum J^T F = {tau:?} against tau_device {device:?}: {err:e} of {scale}"
        );
        // The outputs are the interface's forces at its points, the magnitudes their norms.
        let ws = leg.model.workspace();
        let o = outputs(&t, &v);
        for ((name, point, force, magnitude), c) in o.iter().zip(iface.contacts()) {
            assert_eq!(*force, c.force, "{name}");
            assert_eq!(*point, c.point, "{name}");
            assert_eq!(*magnitude, force.norm(), "{name}");
            if let Some(l) = c.link {
                let p = ws.point_position(l, &c.local).unwrap();
                assert!((p - c.point).norm() < 1e-12, "{name}: {p} vs {}", c.point);
            }
        }
        // tau_device is the output too.
        for i in 0..N {
            assert_eq!(v.real[vr(&t, &format!("tau_device[{}]", i + 1))], device[i]);
        }
        if iface.eapb_shank_anchor.force.norm() > 0.0 && iface.sebs_foot_anchor.force.norm() > 0.0 {
            checked += 1;
        }
    }
    // Most poses have every device pulling.
    assert!(
        checked > 150,
        "{checked} of 200 poses with the SEBS and the EAPB pulling"
    );
}

#[test]
fn the_alas_cuffs_carry_exactly_the_alas_torque_on_its_joint() {
    let (t, mut v, mut leg) = lag_leg();
    let mut rng = Lcg(5);
    let joint = v.integer[vr(&t, "alas.joint")] as usize - 1;
    let lever = v.real[vr(&t, "alas.lever_arm")];
    for _ in 0..50 {
        let torque = rng.range(-10.0, 10.0);
        let (_, iface) = at(&mut leg, &mut v, random_state(&mut rng, 0.0, torque, 1e3));
        let alas = Interface {
            alas_shank_cuff: iface.alas_shank_cuff,
            alas_foot_cuff: iface.alas_foot_cuff,
            ..Interface::default()
        };
        let tau = jacobian_torques(&leg, &alas);
        for i in 0..N {
            let want = if i == joint { torque } else { 0.0 };
            assert!((tau[i] - want).abs() < 1e-12, "joint {}: {}", i + 1, tau[i]);
        }
        // Each pad presses |torque| / lever arm, the two pads of a cuff opposite.
        for cuff in [iface.alas_shank_cuff, iface.alas_foot_cuff] {
            assert!((cuff[0].force.norm() - torque.abs() / lever).abs() < 1e-12);
            assert_eq!(cuff[0].force, -cuff[1].force);
            assert!(((cuff[0].point - cuff[1].point).norm() - lever).abs() < 1e-12);
        }
    }
}

/// The places of the SEBS, the EAPB and the ALAS in `Interface::contacts` order.
const SEBS: std::ops::Range<usize> = 0..4;
const EAPB: std::ops::Range<usize> = 4..6;
const ALAS: std::ops::Range<usize> = 6..10;

#[test]
fn each_force_is_zero_when_its_device_is_off() {
    let (t, mut v, mut leg) = lag_leg();
    let mut rng = Lcg(7);
    // The knee within 60 deg of straight, where the EAP band pulls.
    let pose = |rng: &mut Lcg, sebs, alas, eap| {
        let mut x = random_state(rng, sebs, alas, eap);
        x[3] = rng.range(-1.0, 0.0);
        x
    };
    // Off: the SEBS with no SMA force, the EAPB with its electrostatic force beyond its
    // elastic one (slack), the ALAS with no torque.
    for (off, x) in [
        (SEBS, pose(&mut rng, 0.0, 5.0, 0.0)),
        (EAPB, pose(&mut rng, 100.0, 5.0, 1e3)),
        (ALAS, pose(&mut rng, 100.0, 0.0, 0.0)),
    ] {
        at(&mut leg, &mut v, x);
        for (i, (name, _, force, magnitude)) in outputs(&t, &v).iter().enumerate() {
            if off.contains(&i) {
                assert_eq!(*force, Vector3::zeros(), "{name}");
                assert_eq!(*magnitude, 0.0, "{name}");
            } else {
                assert!(*magnitude > 0.1, "{name}: {magnitude} N with its device on");
            }
        }
    }
    // At the defaults (relaxed leg, no command) no device acts: every force is zero.
    let (t, mut v) = setup();
    let (_leg, _) = start(&mut v);
    for (name, _, force, magnitude) in outputs(&t, &v) {
        assert_eq!(force, Vector3::zeros(), "{name}");
        assert_eq!(magnitude, 0.0, "{name}");
    }
}

#[test]
fn the_alas_lever_arm_sets_the_pad_force_and_is_checked() {
    let (t, mut v) = setup();
    v.integer[vr(&t, "sebs.model")] = 1;
    let mut x = State::zeros();
    x[I_ALAS] = 6.0;
    for (lever, want) in [(0.1, 60.0), (0.05, 120.0)] {
        v.real[vr(&t, "alas.lever_arm")] = lever;
        let (mut leg, _) = start(&mut v);
        leg.model.set_state(x).unwrap();
        leg.outputs(&mut v);
        for cuff in ["alas_shank_cuff", "alas_foot_cuff"] {
            let m = v.real[vr(&t, &format!("{cuff}_force_magnitude"))];
            assert!((m - want).abs() < 1e-12, "{cuff}: {m} N at {lever} m");
        }
    }
    for bad in [0.0, -0.1] {
        v.real[vr(&t, "alas.lever_arm")] = bad;
        let e = crate::tests::new_leg(&v).unwrap_err();
        assert!(e.starts_with("alas.lever_arm: "), "{e}");
    }
}

#[test]
fn do_step_with_every_device_acting_does_not_allocate() {
    let (t, mut v) = acting();
    v.real[vr(&t, "gravity[2]")] = -9.81;
    v.real[vr(&t, "band_force_command")] = 60.0;
    v.real[vr(&t, "alas_command")] = 3.0;
    v.real[vr(&t, "q_start[4]")] = -1.0;
    let (mut leg, mut ctx) = start(&mut v);
    leg.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
    let before = allocations();
    for k in 1..50 {
        leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
            .unwrap();
    }
    assert_eq!(allocations() - before, 0);
    let m = |n: &str| v.real[vr(&t, n)];
    assert!(m("sebs_foot_anchor_force_magnitude") > 0.0);
    assert!(m("alas_foot_cuff_force_magnitude") > 0.0);
    assert!(m("eapb_shank_anchor_force_magnitude") > 0.0);
}

/// A contact's force is on the limb: the band pulls its foot anchor towards the shank guide.
#[test]
fn the_band_pulls_its_anchors_along_the_band() {
    let (_t, mut v, mut leg) = lag_leg();
    let mut rng = Lcg(9);
    let (_, iface) = at(&mut leg, &mut v, random_state(&mut rng, 100.0, 0.0, 0.0));
    let along = |c: &Contact, towards: Vector3<f64>| {
        let d = towards - c.point;
        c.force.dot(&d) / (c.force.norm() * d.norm())
    };
    let (w, th, sh, ft) = (
        iface.sebs_waist_anchor,
        iface.sebs_thigh_guide,
        iface.sebs_shank_guide,
        iface.sebs_foot_anchor,
    );
    assert!((along(&w, th.point) - 1.0).abs() < 1e-12);
    assert!((along(&ft, sh.point) - 1.0).abs() < 1e-12);
    // The band is in equilibrium: its forces on the limb (on the base included) sum to zero.
    let sum = w.force + th.force + sh.force + ft.force;
    assert!(sum.norm() < 1e-12 * ft.force.norm(), "{sum}");
}

/// One name for one thing: with every device pulling (band, ALAS, EAP band), an external
/// force on the shank and gravity, no two Real outputs (arrays compared whole, element by
/// element) carry the same bits at every one of 300 steps, on both solvers. Outputs constant
/// over the run (a force never applied) are left out: equal zeros say nothing. The EAP band's
/// anchors are moved off the SEBS's guides, where the shipped parameters put them. Equal by
/// physics, not by name: the straight EAP band pulls its two anchors with one tension, so
/// their force magnitudes agree.
#[test]
fn no_two_outputs_are_one_thing() {
    use fmi_core::Causality;
    use std::collections::BTreeMap;
    for solver in [1, 2] {
        let (t, mut v) = acting();
        v.integer[vr(&t, "solver")] = solver;
        v.real[vr(&t, "gravity[2]")] = -9.81;
        v.real[vr(&t, "band_force_command")] = 60.0;
        v.real[vr(&t, "alas_command")] = 0.5;
        v.real[vr(&t, "eapb_voltage")] = 1000.0;
        v.real[vr(&t, "q_start[4]")] = -1.0;
        v.integer[vr(&t, "f_ext_link")] = 4;
        v.real[vr(&t, "f_ext[1]")] = 5.0;
        v.real[vr(&t, "eapb.shank_anchor[2]")] += 0.01;
        v.real[vr(&t, "eapb.thigh_anchor[2]")] += 0.01;
        let (mut leg, mut ctx) = start(&mut v);
        // Each output group (`name` of `name[k]` / `name[i,k]`) and its references.
        let mut groups: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for var in t
            .vars
            .iter()
            .filter(|x| x.decl.causality == Causality::Output)
        {
            if var.vtype == fmi_core::VarType::Real {
                let name = var.name.split('[').next().unwrap().to_string();
                groups.entry(name).or_default().push(var.vr as usize);
            }
        }
        let mut series: BTreeMap<&String, Vec<u64>> = BTreeMap::new();
        for k in 0..300 {
            leg.do_step(&mut v, k as f64 * 0.001, 0.001, &mut ctx)
                .unwrap();
            for (name, refs) in &groups {
                let s = series.entry(name).or_default();
                s.extend(refs.iter().map(|&r| v.real[r].to_bits()));
            }
        }
        let moving: Vec<_> = series
            .iter()
            .filter(|(name, s)| {
                let n = groups[name.as_str()].len();
                s.chunks(n).any(|c| c != &s[..n])
            })
            .collect();
        const BY_PHYSICS: &str =
            "eapb_shank_anchor_force_magnitude = eapb_thigh_anchor_force_magnitude";
        let mut same = Vec::new();
        for (a, (na, sa)) in moving.iter().enumerate() {
            for (nb, sb) in &moving[a + 1..] {
                let pair = format!("{na} = {nb}");
                if sa == sb && pair != BY_PHYSICS {
                    same.push(pair);
                }
            }
        }
        assert!(
            same.is_empty(),
            "solver {solver}: the same values: {same:?}"
        );
        assert!(moving.len() > 40, "{} outputs move", moving.len());
    }
}
