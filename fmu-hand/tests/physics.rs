//! Plausibility and physics tests of the hand model.
#![allow(clippy::needless_range_loop)]

use hand::geometry::*;
use hand::model::*;
use nalgebra::Vector3;

fn hand() -> Hand {
    Hand::new(HandParams::defaults()).unwrap()
}

/// A hand with a coarser internal step, for the long runs (debug builds are slow); the
/// equilibrium and the rest pose are fixed points of RK4 whatever the step.
fn coarse(max_step: f64) -> HandParams {
    let mut p = HandParams::defaults();
    p.max_step = max_step;
    p
}

fn rest() -> JointVector {
    JointVector::from_column_slice(&HandParams::defaults().q_relaxed)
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
    JointVector::from_fn(|j, _| g.q_lower[j] + rng.next() * (g.q_upper[j] - g.q_lower[j]))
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

/// Buchholz, Armstrong & Goldstein 1992 (Ergonomics 35(3):261-273), segment length / hand
/// length, joint centre to joint centre (as implemented by public hand models citing them).
const BUCHHOLZ: [(&str, f64); 15] = [
    ("MC1", 0.251),
    ("PP1", 0.196),
    ("PD1", 0.158),
    ("PP2", 0.245),
    ("PM2", 0.143),
    ("PD2", 0.097),
    ("PP3", 0.266),
    ("PM3", 0.170),
    ("PD3", 0.108),
    ("PP4", 0.244),
    ("PM4", 0.165),
    ("PD4", 0.107),
    ("PP5", 0.204),
    ("PM5", 0.117),
    ("PD5", 0.093),
];

/// Table III as printed (alpha deg, a mm, theta deg, d mm), rows of each finger from its base.
const TABLE_III: [(&str, &[[f64; 4]]); 5] = [
    (
        "thumb",
        &[
            [0.0, 0.0, 0.0, 0.0],
            [-90.0, 12.4830, -162.29, 45.2362],
            [42.96, 11.9745, 69.05, -51.4408],
            [-90.0, 0.0, 23.84, 79.5515],
            [12.11, 33.9902, 0.0, 0.0],
        ],
    ),
    (
        "index",
        &[
            [0.0, 0.0, 0.0, 0.0],
            [-90.0, 0.0, -30.25, -71.0328],
            [-31.63, 28.7613, 59.50, 42.2282],
            [18.57, 27.6220, 0.0, 0.0],
        ],
    ),
    (
        "middle",
        &[
            [0.0, 0.0, 0.0, 0.0],
            [90.0, 0.0, 173.98, 103.2374],
            [4.34, 51.4110, 11.96, -110.0265],
            [16.88, 33.3214, 0.0, 0.0],
        ],
    ),
    (
        "ring",
        &[
            [0.0, 0.0, 0.0, 0.0],
            [-90.0, 0.0, 22.16, 44.6171],
            [4.71, 48.0270, 87.45, 137.5695],
            [-10.12, 3.6451, 0.0, 0.0],
        ],
    ),
    (
        "little",
        &[
            [0.0, 0.0, 0.0, 0.0],
            [98.22, 29.7444, 56.13, -22.1891],
            [-90.0, 0.0, -10.03, 86.8373],
            [15.92, 31.4030, 41.14, -82.6863],
            [0.0, 24.9804, 0.0, 0.0],
        ],
    ),
];

/// Frames of a Table III finger in Craig's modified DH at zero joint angles:
/// `T_i = T_(i-1) RotX(alpha) TransX(a) RotZ(theta) TransZ(d)` (mm).
fn table_iii_frames(rows: &[[f64; 4]]) -> Vec<nalgebra::Isometry3<f64>> {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};
    let mut t = Isometry3::identity();
    rows.iter()
        .map(|r| {
            let (al, a, th, d) = (r[0].to_radians(), r[1], r[2].to_radians(), r[3]);
            t *= UnitQuaternion::from_axis_angle(&Vector3::x_axis(), al)
                * Translation3::new(a, 0.0, 0.0)
                * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), th)
                * Translation3::new(0.0, 0.0, d);
            t
        })
        .collect()
}

/// The point of frame `f`'s z axis closest to `p`.
fn closest_on_axis(f: &nalgebra::Isometry3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    let o = f.translation.vector;
    let z = f.rotation * Vector3::z();
    o + z * (p - o).dot(&z)
}

#[test]
fn table_iii_read_in_modified_dh_gives_the_phalanges() {
    // Joint centres: where two successive axes intersect (a = 0, the MCP pairs) the
    // intersection, i.e. the first frame's origin; else the point of the axis closest to the
    // previous centre. Bone length = distance between successive centres (mm).
    let mut got = std::collections::HashMap::new();
    for (finger, rows) in TABLE_III {
        let t = table_iii_frames(rows);
        // (MCP centre, PIP/IP frame, DIP frame) per finger.
        let (mcp, next) = match finger {
            "thumb" => (t[2].translation.vector, vec![4]),
            "little" => (t[1].translation.vector, vec![3, 4]),
            _ => (t[0].translation.vector, vec![2, 3]),
        };
        let mut c = mcp;
        for (k, &i) in next.iter().enumerate() {
            let n = closest_on_axis(&t[i], &c);
            got.insert(format!("{finger}{k}"), (n - c).norm());
            c = n;
        }
    }
    // As in fmu-hand/README.md: (segment, Table III joint-centre distance in mm).
    let expect = [
        ("thumb0", "PP1", 37.87),
        ("index0", "PP2", 47.06),
        ("index1", "PM2", 28.23),
        ("middle0", "PP3", 52.00),
        ("middle1", "PM3", 33.38),
        ("ring0", "PP4", 48.17),
        ("ring1", "PM4", 32.19),
        ("little0", "PP5", 39.41),
        ("little1", "PM5", 24.98),
    ];
    let g = HandGeometry::default_right_hand();
    let buchholz: std::collections::HashMap<&str, f64> = BUCHHOLZ.into_iter().collect();
    for (key, seg, mm) in expect {
        let l = got[key];
        assert!((l - mm).abs() < 0.005, "{seg}: {l} mm vs {mm}");
        // The model's length: Table III scaled from 195.0 mm to 193 mm, except PM5 (9.5 % off
        // Buchholz's proportion), which takes the proportion.
        let implied = l / buchholz[seg];
        let used = if seg == "PM5" {
            assert!(implied / 195.0 > 1.09, "{implied}");
            buchholz[seg] * 0.193
        } else {
            assert!(
                (implied / 195.0 - 1.0).abs() < 0.015,
                "{seg}: {implied} mm hand"
            );
            l * 1e-3 * 193.0 / 195.0
        };
        // (the parameter file rounds to 0.01 mm)
        assert!(
            (g.len(seg) - used).abs() < 1e-5,
            "{seg}: {} vs {used}",
            g.len(seg)
        );
    }
}

#[test]
fn every_phalanx_lies_within_the_adult_anthropometric_range() {
    // Adult range: Buchholz's proportion times the hand lengths of ANSUR II from the women's
    // 5th percentile (165 mm) to the men's 95th (210 mm); and within 5 % of the proportion at
    // the model's own hand length (193 mm, the men's median).
    let g = HandGeometry::default_right_hand();
    assert_eq!(g.hand_length, REFERENCE_HAND_LENGTH);
    for (name, ratio) in BUCHHOLZ {
        let l = g.len(name);
        assert!(
            (ratio * 0.165..=ratio * 0.210).contains(&l),
            "{name}: {l} m outside [{}, {}]",
            ratio * 0.165,
            ratio * 0.210
        );
        let dev = l / (ratio * g.hand_length) - 1.0;
        assert!(
            dev.abs() < 0.05,
            "{name}: {:.1} % off Buchholz",
            100.0 * dev
        );
    }
    // The proximal phalanges are no longer Table IV's design lengths (about half as long).
    for (name, table_iv) in [
        ("PP2", 0.0265),
        ("PP3", 0.0280),
        ("PP4", 0.0276),
        ("PP5", 0.0251),
    ] {
        assert!(g.len(name) > 1.5 * table_iv, "{name}");
    }
    // Straight fingers (all angles zero): the tip lies at the sum of the segment lengths from
    // the MCP (thumb: from CMC1).
    let mut h = hand();
    h.set_pose(&JointVector::zeros());
    for f in 0..FINGERS {
        let n = f + 1;
        let names: Vec<String> = if f == 0 {
            vec!["MC1".into(), "PP1".into(), "PD1".into()]
        } else {
            vec![format!("PP{n}"), format!("PM{n}"), format!("PD{n}")]
        };
        let sum: f64 = names.iter().map(|s| g.len(s)).sum();
        let base = [0, 6, 10, 14, 19][f];
        let o = h.workspace().joint_pose(base).unwrap().translation;
        let len = (h.tip_position(f) - o).norm();
        assert!(
            (len - sum).abs() < 1e-12,
            "{}: {len} vs {sum}",
            FINGER_NAMES[f]
        );
    }
}

#[test]
fn the_bearings_sit_at_table_iv_lengths_along_their_bones() {
    // Table IV's lengths are the exoskeleton's design lengths: each phalanx bearing sits
    // that far from its proximal joint, bearing_height on the flexion side.
    let g = HandGeometry::default_right_hand();
    let r = g.routes();
    let table_iv = [
        (0, 0, "MC1", 0.0280),
        (0, 1, "PP1", 0.0230),
        (1, 1, "PP2", 0.0265),
        (1, 2, "PM2", 0.0237),
        (2, 1, "PP3", 0.0280),
        (2, 2, "PM3", 0.0278),
        (3, 1, "PP4", 0.0276),
        (3, 2, "PM4", 0.0256),
        (4, 1, "PP5", 0.0251),
        (4, 2, "PM5", 0.0192),
    ];
    for (f, k, name, l) in table_iv {
        let p = r.points[f][k];
        assert!(p.link.is_some(), "{name}");
        assert_eq!(p.local.x, l, "{name}");
        assert_eq!(p.local.y, g.bearing_height, "{name}");
        assert!(l < g.len(name), "{name} bearing beyond its bone");
    }
}

#[test]
fn hand_length_scales_the_whole_hand() {
    let mut p = HandParams::defaults();
    let mut a = Hand::new(p.clone()).unwrap();
    let s = 0.210 / REFERENCE_HAND_LENGTH;
    p.geometry.hand_length = 0.210;
    let mut b = Hand::new(p.clone()).unwrap();
    let g = &p.geometry;
    assert!((g.len("PP3") - 0.05147 * s).abs() < 1e-15);
    assert!((g.bearing("PP3") - 0.0280 * s).abs() < 1e-15);
    let q = rest();
    a.set_pose(&q);
    b.set_pose(&q);
    for f in 0..FINGERS {
        let (ta, tb) = (a.tip_position(f), b.tip_position(f));
        assert!((tb - s * ta).norm() < 1e-12, "{}", FINGER_NAMES[f]);
    }
    for j in 0..JOINTS {
        let (oa, ob) = (
            a.workspace().joint_pose(j).unwrap().translation,
            b.workspace().joint_pose(j).unwrap().translation,
        );
        assert!((ob - s * oa).norm() < 1e-12, "{}", JOINT_NAMES[j]);
    }
    // The bearings keep their height above the bone (glove and bearing do not scale).
    assert_eq!(
        p.geometry.bearing_height,
        HandParams::defaults().geometry.bearing_height
    );
    // Out of range: refused, naming the parameter.
    p.geometry.hand_length = 0.5;
    let e = Hand::new(p).unwrap_err();
    assert!(e.starts_with("hand_length: 0.5 m is outside"), "{e}");
}

#[test]
fn the_knuckles_are_spread_across_a_plausible_palm() {
    let g = HandGeometry::default_right_hand();
    let mut h = hand();
    h.set_pose(&JointVector::zeros());
    let mcp: Vec<Vector3<f64>> = (1..FINGERS)
        .map(|f| {
            h.workspace()
                .joint_pose(FINGER_FIRST_JOINT[f] + usize::from(f == 4))
                .unwrap()
                .translation
        })
        .collect();
    // Side by side, radial to ulnar, 12-22 mm apart (finger widths), in the palm plane.
    for k in 0..3 {
        let gap = (mcp[k] - mcp[k + 1]).norm();
        assert!((0.012..0.022).contains(&gap), "MCP gap {k}: {gap}");
        assert!(mcp[k].y > mcp[k + 1].y);
        assert!(mcp[k].z.abs() < 1e-12);
    }
    // Index to little knuckle 40-60 mm (ANSUR II hand breadth across the metacarpals, men's
    // median 88 mm, includes the soft tissue outside the outer joint centres).
    let spread = (mcp[0] - mcp[3]).norm();
    assert!((0.040..0.060).contains(&spread), "{spread}");
    // The knuckle arc: middle most distal, little most proximal; the middle knuckle 0.40-0.50
    // hand lengths distal of the wrist (Buchholz: about 0.45).
    assert!(mcp[1].x > mcp[0].x && mcp[1].x > mcp[2].x && mcp[3].x < mcp[2].x);
    let r = mcp[1].x / g.hand_length;
    assert!((0.40..0.50).contains(&r), "{r}");
    // Straight, the middle fingertip lies about one hand length from the wrist.
    let reach = h.tip_position(2).x / g.hand_length;
    assert!((0.95..1.05).contains(&reach), "{reach}");
}

#[test]
fn fingertips_point_as_in_fig_4() {
    // Fig. 4: a right hand seen in the viewer, fingers side by side pointing distally and
    // curled toward the palm in the relaxed pose. Zero pose: every distal phalanx points
    // distally (x), the index fanned radially (+y) and the little finger ulnarly (-y).
    let mut h = hand();
    h.set_pose(&JointVector::zeros());
    let dir =
        |h: &Hand, f: usize| h.workspace().link_pose(TIP_LINK[f]).unwrap().rotation * Vector3::x();
    for f in 1..FINGERS {
        assert!(dir(&h, f).x > 0.95, "{}: {:?}", FINGER_NAMES[f], dir(&h, f));
    }
    assert!(dir(&h, 1).y > 0.0 && dir(&h, 4).y < 0.0);
    // Relaxed: distal phalanges point distally and palmar (the finger curls toward the palm).
    h.set_pose(&rest());
    for f in 1..FINGERS {
        let d = dir(&h, f);
        assert!(d.x > 0.3 && d.z < -0.5, "{}: {d:?}", FINGER_NAMES[f]);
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
            q[j] = 0.9 * HandGeometry::default_right_hand().q_upper[j];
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
        + JointVector::from_fn(|j, _| -p.glove_stiffness[j] * (s.q[j] - p.q_relaxed[j]));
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
    let q0 = JointVector::from_fn(|j, _| g.q_lower[j] + 0.7 * (g.q_upper[j] - g.q_lower[j]));
    let mut s = HandState {
        q: q0,
        tendon_force: [0.0; FINGERS],
    };
    h.step(&mut s, &Inputs::default(), 8.0).unwrap();
    let r = rest();
    assert!((s.q - r).amax() < 1e-6, "{}", (s.q - r).amax());
    // With the suit pressurised the glove settles where the pressure's opening torque
    // balances the spring: q_relaxed - p c / K.
    let p = coarse(0.005);
    let mut h = Hand::new(p.clone()).unwrap();
    let mut s = HandState {
        q: q0,
        tendon_force: [0.0; FINGERS],
    };
    h.step(&mut s, &Inputs::default(), 8.0).unwrap();
    for j in 0..JOINTS {
        let expect =
            p.q_relaxed[j] - p.suit_pressure * p.pressure_coefficient[j] / p.glove_stiffness[j];
        let expect = expect.clamp(p.geometry.q_lower[j] - 0.1, p.geometry.q_upper[j] + 0.1);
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
    p.max_step /= 2.0;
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
    // Commands are clamped to [0, max_force].
    h.step(&mut s, &middle_inputs(1e4), 5.0).unwrap();
    assert!((s.tendon_force[2] - p.max_force).abs() < 1e-3);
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
    // PIP3 reaches its limit (DIP3 does not at 300 N with the anatomical lengths).
    let pip = 11;
    let (w, active) = h.wall(pip, s.q[pip]);
    assert!(active && w < 0.0);
    // Penetration = the wall torque / wall stiffness, and it is small.
    let pen = s.q[pip] - p.geometry.q_upper[pip];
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
    assert!(s2.q[pip] > s.q[pip] + 0.05);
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
