//! Plausibility and physics tests of the hand model (issue 5).
#![allow(clippy::needless_range_loop)]

use hand::geometry::*;
use hand::model::*;
use nalgebra::Vector3;

fn hand() -> Hand {
    Hand::new(HandParams::defaults()).unwrap()
}

/// A hand with a coarser internal step, for the long runs (debug builds are slow); the
/// equilibrium and the rest pose are fixed points of RK4 whatever the step.
fn coarse(max_substep: f64) -> HandParams {
    let mut p = HandParams::defaults();
    p.max_substep = max_substep;
    p
}

fn rest() -> JointVector {
    JointVector::from_column_slice(&HandParams::defaults().q_rest)
}

/// Flexion joints (MCP flexion, PIP, DIP; thumb CMC1.2, MCP1.2, IP1).
const FLEXION: [usize; 15] = [1, 3, 4, 6, 7, 8, 10, 11, 12, 14, 15, 16, 19, 20, 21];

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

fn random_pose(rng: &mut Lcg) -> JointVector {
    let g = HandGeometry::default_right_hand();
    JointVector::from_fn(|j, _| g.q_min[j] + rng.next() * (g.q_max[j] - g.q_min[j]))
}

#[test]
fn fingertips_lie_side_by_side_with_the_thumb_opposed() {
    let mut h = hand();
    h.set_pose(&rest());
    let tip: Vec<Vector3<f64>> = (0..FINGERS).map(|f| h.tip_position(f)).collect();
    // The four fingers side by side: radial to ulnar, 12-30 mm apart, all distal of the
    // knuckles and in front of (palmar to) the palm plane.
    for f in 1..4 {
        let gap = tip[f].y - tip[f + 1].y;
        assert!(
            (0.012..0.030).contains(&gap),
            "{} -> {}: {gap}",
            FINGER_NAMES[f],
            FINGER_NAMES[f + 1]
        );
    }
    for f in 1..FINGERS {
        let mcp = h
            .workspace()
            .joint_pose(FINGER_FIRST_JOINT[f] + usize::from(f == 4))
            .unwrap();
        assert!(tip[f].x > mcp.translation.x + 0.03, "{}", FINGER_NAMES[f]);
        assert!(
            (-0.06..-0.02).contains(&tip[f].z),
            "{}: z {}",
            FINGER_NAMES[f],
            tip[f].z
        );
    }
    // Middle finger longest, little finger shortest reach.
    assert!(tip[2].x > tip[1].x && tip[2].x > tip[3].x && tip[4].x < tip[3].x);
    // Thumb opposed: in front of the palm, radial of the index, its pad facing the fingers.
    assert!(tip[0].z < -0.02, "thumb tip z {}", tip[0].z);
    assert!(tip[0].y > tip[1].y);
    let pad = h.workspace().link_pose(TIP_LINK[0]).unwrap().rotation * Vector3::y();
    for f in 1..FINGERS {
        let to_finger = (tip[f] - tip[0]).normalize();
        assert!(
            pad.dot(&to_finger) > 0.3,
            "thumb pad vs {}: {}",
            FINGER_NAMES[f],
            pad.dot(&to_finger)
        );
    }
}

#[test]
fn finger_lengths_match_table_iv_sums() {
    let g = HandGeometry::default_right_hand();
    let mut h = hand();
    // Straight fingers (all angles zero): the tip lies at the sum of the segment lengths
    // from the first flexion joint (thumb: from CMC1).
    h.set_pose(&JointVector::zeros());
    let sums = [
        g.len("MC1") + g.len("PP1") + g.len("PD1"),
        g.len("PP2") + g.len("PM2") + g.len("PD2"),
        g.len("PP3") + g.len("PM3") + g.len("PD3"),
        g.len("PP4") + g.len("PM4") + g.len("PD4"),
        g.len("PP5") + g.len("PM5") + g.len("PD5"),
    ];
    // Table IV as printed (m).
    let table_iv = [0.0750, 0.0734, 0.0818, 0.0761, 0.0639];
    for f in 0..FINGERS {
        let base = [0, 6, 10, 14, 19][f];
        let o = h.workspace().joint_pose(base).unwrap().translation;
        let len = (h.tip_position(f) - o).norm();
        assert!(
            (len / table_iv[f] - 1.0).abs() < 0.05,
            "{}: {len} vs {}",
            FINGER_NAMES[f],
            table_iv[f]
        );
        assert!((sums[f] - table_iv[f]).abs() < 1e-12);
    }
}

#[test]
fn flexing_any_joint_moves_its_tip_toward_the_palm() {
    let mut h = hand();
    let palm = Vector3::new(0.06, 0.0, -0.015);
    for &j in &FLEXION {
        let f = finger_of(j);
        let mut q = rest();
        h.set_pose(&q);
        let d0 = (h.tip_position(f) - palm).norm();
        q[j] += 0.3;
        h.set_pose(&q);
        let d1 = (h.tip_position(f) - palm).norm();
        assert!(d1 < d0 - 1e-3, "{}: {d0} -> {d1}", JOINT_NAMES[j]);
    }
    // Flexing a whole long finger brings its tip toward the palm.
    for f in 1..FINGERS {
        let mut q = rest();
        h.set_pose(&q);
        let d0 = (h.tip_position(f) - palm).norm();
        for j in Hand::finger_joints(f).filter(|j| FLEXION.contains(j)) {
            q[j] = 0.9 * HandGeometry::default_right_hand().q_max[j];
        }
        h.set_pose(&q);
        assert!(
            (h.tip_position(f) - palm).norm() < 0.6 * d0,
            "{}",
            FINGER_NAMES[f]
        );
    }
}

#[test]
fn flexion_axes_of_one_finger_are_near_parallel() {
    let mut h = hand();
    let mut rng = Lcg(7);
    for pose in 0..20 {
        let q = if pose == 0 {
            rest()
        } else {
            random_pose(&mut rng)
        };
        h.set_pose(&q);
        for f in 0..FINGERS {
            let axes: Vec<_> = Hand::finger_joints(f)
                .filter(|j| FLEXION.contains(j) && (f != 0 || *j >= 3))
                .map(|j| h.workspace().joint_axis(j).unwrap())
                .collect();
            for a in &axes[1..] {
                let angle = a.dot(&axes[0]).clamp(-1.0, 1.0).acos().to_degrees();
                assert!(angle < 5.0, "{}: {angle} deg", FINGER_NAMES[f]);
            }
        }
    }
}

#[test]
fn point_force_mapping_equals_axis_cross_lever_arm() {
    // J^T F through limb (adjoint + Jacobian transpose) against tau_j = z_j . ((p - o_j) x F).
    let mut h = hand();
    let mut rng = Lcg(3);
    for _ in 0..10 {
        let q = random_pose(&mut rng);
        let tendon = [80.0, 50.0, 120.0, 30.0, 10.0];
        h.set_pose(&q);
        let mut tau = JointVector::zeros();
        h.device_torques(&tendon, &mut tau);
        let mut manual = JointVector::zeros();
        let routes = HandGeometry::default_right_hand().routes();
        let mut k = 0;
        for f in 0..FINGERS {
            for rp in &routes.points[f][..ROUTE_POINTS[f]] {
                let (p, force) = (h.attack_points()[k], h.attack_forces()[k]);
                if let Some(link) = rp.link {
                    for j in 0..JOINTS {
                        if h.chain().supports(j, link) {
                            let pose = h.workspace().joint_pose(j).unwrap();
                            let z = pose.rotation.column(2).into_owned();
                            manual[j] += z.dot(&(p - pose.translation).cross(&force));
                        }
                    }
                }
                k += 1;
            }
        }
        assert!((tau - manual).amax() < 1e-12, "{}", (tau - manual).amax());
    }
}

#[test]
fn bearing_torques_equal_the_virtual_work_of_the_tendon() {
    // tau_device = -T dL/dq, by central finite differences of the tendon length.
    let mut h = hand();
    let mut rng = Lcg(11);
    for _ in 0..10 {
        let q = random_pose(&mut rng);
        let tendon: [f64; FINGERS] = core::array::from_fn(|_| 10.0 + 200.0 * rng.next());
        h.set_pose(&q);
        let mut tau = JointVector::zeros();
        h.device_torques(&tendon, &mut tau);
        let e = 1e-6;
        for j in 0..JOINTS {
            let f = finger_of(j);
            let (mut qp, mut qm) = (q, q);
            qp[j] += e;
            qm[j] -= e;
            h.set_pose(&qp);
            let lp = h.tendon_length(f);
            h.set_pose(&qm);
            let lm = h.tendon_length(f);
            let fd = -tendon[f] * (lp - lm) / (2.0 * e);
            assert!(
                (tau[j] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                "{}: {} vs {fd}",
                JOINT_NAMES[j],
                tau[j]
            );
        }
    }
}

fn middle_inputs(t: f64) -> Inputs {
    let mut inp = Inputs::default();
    inp.tau_human[10] = 1.5;
    inp.tau_human[11] = 1.0;
    inp.tau_human[12] = 0.8;
    inp.tendon_force_command[2] = t;
    inp
}

#[test]
fn at_equilibrium_the_torques_by_source_sum_to_zero() {
    let mut h = Hand::new(coarse(0.005)).unwrap();
    let inp = middle_inputs(100.0);
    let mut s = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let mut tq = Torques::zero();
    for _ in 0..40 {
        h.step(&mut s, &inp, 0.5).unwrap();
        h.evaluate(&s.q, &s.tendon_force, &inp, &mut tq);
        // Including the damper, the balance holds at every instant.
        assert!(tq.sum().amax() < 1e-12);
    }
    // At equilibrium the static torques alone balance: |D qd| is the residual.
    let p = HandParams::defaults();
    let static_sum = tq.human
        + tq.device
        + tq.pressure
        + tq.wall
        + JointVector::from_fn(|j, _| -p.glove_stiffness[j] * (s.q[j] - p.q_rest[j]));
    assert!(
        static_sum.amax() < 1e-9,
        "static residual {}",
        static_sum.amax()
    );
    assert!((s.tendon_force[2] - 100.0).abs() < 1e-9);
    // The finger closed under the tendon.
    assert!(s.q[11] > 1.0 && tq.device[11] > 1.0);
}

#[test]
fn zero_tendon_force_and_the_glove_alone_return_the_hand_to_rest() {
    let mut p = coarse(0.005);
    p.suit_pressure = 0.0;
    let mut h = Hand::new(p.clone()).unwrap();
    let g = &p.geometry;
    let q0 = JointVector::from_fn(|j, _| g.q_min[j] + 0.7 * (g.q_max[j] - g.q_min[j]));
    let mut s = HandState {
        q: q0,
        tendon_force: [0.0; FINGERS],
    };
    h.step(&mut s, &Inputs::default(), 8.0).unwrap();
    let r = rest();
    assert!((s.q - r).amax() < 1e-6, "{}", (s.q - r).amax());
    // With the suit pressurised the glove settles where the pressure's opening torque
    // balances the spring: q_rest - p c / K.
    let p = coarse(0.005);
    let mut h = Hand::new(p.clone()).unwrap();
    let mut s = HandState {
        q: q0,
        tendon_force: [0.0; FINGERS],
    };
    h.step(&mut s, &Inputs::default(), 8.0).unwrap();
    for j in 0..JOINTS {
        let expect =
            p.q_rest[j] - p.suit_pressure * p.pressure_coefficient[j] / p.glove_stiffness[j];
        let expect = expect.clamp(p.geometry.q_min[j] - 0.1, p.geometry.q_max[j] + 0.1);
        assert!(
            (s.q[j] - expect).abs() < 1e-6,
            "{}: {} vs {expect}",
            JOINT_NAMES[j],
            s.q[j]
        );
    }
}

#[test]
fn the_result_does_not_depend_on_the_masters_step() {
    let mut a = hand();
    let mut b = hand();
    let mut sa = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let mut sb = sa;
    for k in 0..100 {
        let inp = middle_inputs(if k < 50 { 150.0 } else { 0.0 });
        a.step(&mut sa, &inp, 0.010).unwrap();
        for _ in 0..10 {
            b.step(&mut sb, &inp, 0.001).unwrap();
        }
    }
    assert!((sa.q - sb.q).amax() < 1e-9, "{}", (sa.q - sb.q).amax());
    // And halving the internal step changes the result by less than 1e-6 rad.
    let mut p = HandParams::defaults();
    p.max_substep /= 2.0;
    let mut c = Hand::new(p).unwrap();
    let mut sc = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    for k in 0..100 {
        let inp = middle_inputs(if k < 50 { 150.0 } else { 0.0 });
        c.step(&mut sc, &inp, 0.010).unwrap();
    }
    assert!((sa.q - sc.q).amax() < 1e-6, "{}", (sa.q - sc.q).amax());
}

#[test]
fn sma_actuator_heats_fast_and_cools_slowly() {
    let p = coarse(0.002);
    let mut h = Hand::new(p.clone()).unwrap();
    let mut s = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let inp = middle_inputs(100.0);
    h.step(&mut s, &inp, p.heating_time).unwrap();
    let rise = 100.0 * (1.0 - (-1.0f64).exp());
    assert!(
        (s.tendon_force[2] - rise).abs() < 1e-6,
        "{}",
        s.tendon_force[2]
    );
    h.step(&mut s, &inp, 3.0).unwrap();
    let top = s.tendon_force[2];
    h.step(&mut s, &middle_inputs(0.0), p.cooling_time).unwrap();
    assert!((s.tendon_force[2] - top * (-1.0f64).exp()).abs() < 1e-6);
    // Commands are clamped to [0, force_max].
    h.step(&mut s, &middle_inputs(1e4), 5.0).unwrap();
    assert!((s.tendon_force[2] - p.force_max).abs() < 1e-3);
}

#[test]
fn a_strong_tendon_pushes_joints_into_their_walls_which_hold() {
    let p = coarse(0.002);
    let mut h = Hand::new(p.clone()).unwrap();
    let mut s = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let inp = middle_inputs(300.0);
    h.step(&mut s, &inp, 5.0).unwrap();
    let mut tq = Torques::zero();
    h.evaluate(&s.q, &s.tendon_force, &inp, &mut tq);
    let dip = 12;
    let (w, active) = h.wall(dip, s.q[dip]);
    assert!(active && w < 0.0);
    // Penetration = the wall torque / wall stiffness, and it is small.
    let pen = s.q[dip] - p.geometry.q_max[dip];
    assert!((pen * p.wall_stiffness + w).abs() < 1e-12);
    assert!(pen > 0.0 && pen < 0.05, "{pen}");
    // Without walls the same tendon force goes past the limit.
    let mut p2 = coarse(0.002);
    p2.limits_enabled = false;
    let mut h2 = Hand::new(p2).unwrap();
    let mut s2 = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    h2.step(&mut s2, &inp, 5.0).unwrap();
    assert!(s2.q[dip] > s.q[dip] + 0.05);
}

#[test]
fn the_tip_sensor_push_flexes_the_finger() {
    let mut h = hand();
    let mut s = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let mut inp = Inputs::default();
    inp.tip_force[1] = 20.0;
    let q0 = s.q;
    h.step(&mut s, &inp, 0.5).unwrap();
    let mut tq = Torques::zero();
    h.evaluate(&s.q, &s.tendon_force, &inp, &mut tq);
    for j in [6, 7, 8] {
        assert!(tq.tip[j] > 0.0 && s.q[j] > q0[j], "{}", JOINT_NAMES[j]);
    }
    // Only the pressing finger moves.
    assert_eq!(tq.tip[11], 0.0);
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    let mut p = HandParams::defaults();
    p.glove_damping[11] = 0.0;
    let e = Hand::new(p).unwrap_err();
    assert!(e.starts_with("glove_damping[12] (PIP3)"), "{e}");
    let mut h = hand();
    let mut s = HandState {
        q: rest(),
        tendon_force: [0.0; FINGERS],
    };
    let before = s;
    assert!(h.step(&mut s, &Inputs::default(), f64::NAN).is_err());
    assert_eq!(s, before);
}
