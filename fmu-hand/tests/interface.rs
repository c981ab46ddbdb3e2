//! The forces between the HEMS and the hand, from Hand.fmu's outputs alone:
//! the tendons' forces at their attack points sum to the device's joint torques through the
//! point Jacobians, a finger's forces are zero while its tendon is off, and the magnitudes are
//! the vectors' norms.
#![allow(clippy::needless_range_loop)]

use fmi_core::{CollectCtx, Model, Table, Values};
use hand::geometry::{HandGeometry, ATTACK_POINTS, FINGERS, JOINTS, ROUTE_POINTS};
use hand::model::FIRST_ATTACK_POINT;
use hand::HandFmu;
use limb::{forward_kinematics, point_jacobian, Workspace};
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
}

fn vr(t: &Table, n: &str) -> usize {
    t.by_name(n).unwrap_or_else(|| panic!("{n}")).vr as usize
}

/// The hand from a random start pose within the ranges of motion, run for 0.1 s with the
/// tendon commands `command` (N) and random human torques; returns the table and the outputs.
fn run(rng: &mut Lcg, command: [f64; FINGERS]) -> (Table, Values) {
    let meta = fmi_core::Meta::<HandFmu>::build().unwrap();
    let t = meta.table.clone();
    let mut v = meta.defaults.clone();
    let g = HandGeometry::default_right_hand();
    for j in 0..JOINTS {
        // Inside the walls, so that the start is a pose the hand can hold.
        let (lo, hi) = (g.q_lower[j], g.q_upper[j]);
        v.real[vr(&t, &format!("q_start[{}]", j + 1))] = lo + (hi - lo) * rng.next();
        v.real[vr(&t, &format!("tau_human[{}]", j + 1))] = 0.2 * (rng.next() - 0.5);
    }
    for f in 0..FINGERS {
        v.real[vr(&t, &format!("tendon_force_command[{}]", f + 1))] = command[f];
    }
    let mut m = meta.model(&v).unwrap();
    let mut ctx = CollectCtx::default();
    m.initialize(&mut v, &mut ctx).unwrap();
    for k in 0..10 {
        m.do_step(&mut v, k as f64 * 0.01, 0.01, &mut ctx).unwrap();
    }
    (t, v)
}

fn attack_force(t: &Table, v: &Values, p: usize) -> Vector3<f64> {
    Vector3::from_fn(|k, _| v.real[vr(t, &format!("attack_force[{},{}]", p + 1, k + 1))])
}

fn magnitude(t: &Table, v: &Values, p: usize) -> f64 {
    v.real[vr(t, &format!("attack_force_magnitude[{}]", p + 1))]
}

#[test]
fn attack_forces_sum_to_the_device_torque_through_the_point_jacobians() {
    let g = HandGeometry::default_right_hand();
    let chain = g.chain().unwrap();
    let routes = g.routes();
    let mut ws = Workspace::<JOINTS>::new();
    let mut rng = Lcg(24);
    for _ in 0..20 {
        let command: [f64; FINGERS] = core::array::from_fn(|_| 20.0 + 200.0 * rng.next());
        let (t, v) = run(&mut rng, command);
        // The pose the outputs were computed at, and its kinematics from a chain of our own.
        let q = SVector::<f64, JOINTS>::from_fn(|j, _| v.real[vr(&t, &format!("q[{}]", j + 1))]);
        forward_kinematics(&chain, &mut ws, &q);
        let mut tau = SVector::<f64, JOINTS>::zeros();
        let mut on_links = 0;
        for f in 0..FINGERS {
            for (k, rp) in routes.points[f][..ROUTE_POINTS[f]].iter().enumerate() {
                let p = FIRST_ATTACK_POINT[f] + k;
                let force = attack_force(&t, &v, p);
                assert!(force.norm() > 0.0, "attack point {}", p + 1);
                // The outputs' point is this route point at this pose.
                let point = Vector3::from_fn(|c, _| {
                    v.real[vr(&t, &format!("attack_point[{},{}]", p + 1, c + 1))]
                });
                // (Palm bearings are fixed on the palm: they reach no joint.)
                if let Some(link) = rp.link {
                    let at = ws.point_position(link, &rp.local).unwrap();
                    assert!((at - point).norm() < 1e-12, "attack point {}", p + 1);
                    let jac = point_jacobian(&chain, &ws, link, &rp.local).unwrap();
                    tau += jac.fixed_rows::<3>(0).transpose() * force;
                    on_links += 1;
                } else {
                    assert_eq!(point, rp.local, "attack point {}", p + 1);
                }
            }
        }
        assert_eq!(on_links, ATTACK_POINTS - 3);
        let device = SVector::<f64, JOINTS>::from_fn(|j, _| {
            v.real[vr(&t, &format!("tau_device[{}]", j + 1))]
        });
        let err = (tau - device).amax();
        assert!(device.amax() > 0.0);
        assert!(
            err <= 1e-10 * device.amax(),
            "sum J^T F differs from tau_device by {err:e} of {}",
            device.amax()
        );
    }
}

#[test]
fn a_fingers_forces_are_zero_while_its_tendon_is_off_and_magnitudes_are_norms() {
    let mut rng = Lcg(5);
    for off in 0..FINGERS {
        let command: [f64; FINGERS] = core::array::from_fn(|f| if f == off { 0.0 } else { 120.0 });
        let (t, v) = run(&mut rng, command);
        for f in 0..FINGERS {
            for k in 0..ROUTE_POINTS[f] {
                let p = FIRST_ATTACK_POINT[f] + k;
                let (force, m) = (attack_force(&t, &v, p), magnitude(&t, &v, p));
                assert_eq!(m, force.norm(), "attack point {}", p + 1);
                if f == off {
                    assert_eq!(force, Vector3::zeros(), "attack point {}", p + 1);
                } else {
                    assert!(m > 0.0, "attack point {}: {m} N with its tendon on", p + 1);
                }
            }
        }
    }
    // At the defaults (no command) every force is zero.
    let (t, v) = run(&mut rng, [0.0; FINGERS]);
    for p in 0..ATTACK_POINTS {
        assert_eq!(magnitude(&t, &v, p), 0.0);
    }
}
