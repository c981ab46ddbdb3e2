//! The Table I leg read as modified DH: straight relaxed leg, lengths and axis directions
//! (reference notes: physics.md, "Reading the paper's tables").
use limb::{forward_kinematics, leg, Workspace};
use nalgebra::{SVector, Vector3};

fn parallel(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    a.cross(b).norm() < 1e-12
}

#[test]
fn straight_relaxed_leg() {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    forward_kinematics(&chain, &mut ws, &SVector::zeros());
    let o = |i: usize| ws.joint_pose(i).unwrap().translation;
    let z = |i: usize| ws.joint_axis(i).unwrap();
    // Hip joints 1-3 concurrent at the base origin.
    for i in 0..3 {
        assert!(o(i).norm() < 1e-15, "hip joint {} not at the hip", i + 1);
    }
    // Knee 0.393 m from the hip; ankle joints 5-7 concurrent 0.363 m below the knee.
    assert!((o(3).norm() - 0.393).abs() < 1e-12);
    for i in 4..7 {
        assert!((o(i) - o(4)).norm() < 1e-15);
    }
    assert!(((o(4) - o(3)).norm() - 0.363).abs() < 1e-12);
    // Straight: hip, knee, ankle collinear.
    let leg_dir = o(3).normalize();
    assert!(parallel(&(o(4) - o(3)), &leg_dir));
    // Toe joint 0.15 m from the ankle, perpendicular to the leg (along the foot).
    let foot = o(7) - o(4);
    assert!((foot.norm() - 0.15).abs() < 1e-12);
    assert!(foot.dot(&leg_dir).abs() < 1e-12);
    // Axes 3, 4, 6, 8 parallel (hip flexion, knee, ankle flexion, toes).
    for i in [3, 5, 7] {
        assert!(
            parallel(&z(2), &z(i)),
            "axis {} not parallel to axis 3",
            i + 1
        );
    }
    // Axes 2 and 7 along the leg (the rotations).
    assert!(parallel(&z(1), &leg_dir));
    assert!(parallel(&z(6), &leg_dir));
    // Flexion axis perpendicular to the leg and to the foot; 1 and 5 perpendicular to 3.
    assert!(z(2).dot(&leg_dir).abs() < 1e-12);
    assert!(z(2).dot(&foot).abs() < 1e-12);
    assert!(z(0).dot(&z(2)).abs() < 1e-12);
    assert!(z(4).dot(&z(5)).abs() < 1e-12);
    // The foot's centre of gravity (link 7) lies on the foot, towards the toes.
    let foot_cg = ws.point_position(6, &chain.specs()[6].inertia.com).unwrap();
    assert!(((foot_cg - o(4)).normalize() - foot.normalize()).norm() < 1e-12);
    assert!(((foot_cg - o(4)).norm() - 0.07).abs() < 1e-12);
    // Thigh and shank centres of gravity on the segments.
    let thigh_cg = ws.point_position(2, &chain.specs()[2].inertia.com).unwrap();
    assert!((thigh_cg - leg_dir * 0.1815).norm() < 1e-12);
    let shank_cg = ws.point_position(3, &chain.specs()[3].inertia.com).unwrap();
    assert!((shank_cg - (o(3) + leg_dir * 0.1675)).norm() < 1e-12);
}

#[test]
fn long_axis_moments_lie_along_the_segments() {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    forward_kinematics(&chain, &mut ws, &SVector::zeros());
    let leg_dir = ws.joint_pose(3).unwrap().translation.normalize();
    let foot_dir =
        (ws.joint_pose(7).unwrap().translation - ws.joint_pose(4).unwrap().translation).normalize();
    for (link, dir, smallest) in [
        (2, leg_dir, 0.04646),
        (3, leg_dir, 0.00720),
        (6, foot_dir, 0.00087),
    ] {
        let r = ws.link_rotation(link).unwrap();
        let i_base = r * chain.specs()[link].inertia.inertia * r.transpose();
        let along = dir.dot(&(i_base * dir));
        assert!(
            (along - smallest).abs() < 1e-15,
            "link {link}: moment along segment {along}"
        );
    }
}

#[test]
fn relaxed_and_limits() {
    let chain = leg::table_i_leg().unwrap();
    for i in 0..8 {
        let l = chain.limits(i).unwrap();
        let q = leg::RELAXED_POSE_DEG[i].to_radians();
        let inside = l.lower <= q && q <= l.upper;
        // The paper's relaxed pose puts the ankle rotation (joint 7) at -18 deg, outside its
        // own +-10 deg range (documented in limb::leg); every other joint is inside.
        assert_eq!(inside, i != 6, "relaxed pose vs range of joint {}", i + 1);
        assert!(l.max_torque > 0.0 && l.max_torque.is_finite());
    }
    // The paper's steady state under a hip-flexion torque lies inside the ranges.
    let steady = [0.0, 0.0, 47.0, -38.0, 0.0, -27.0, 0.0, 0.0f64];
    for (i, s) in steady.iter().enumerate() {
        let l = chain.limits(i).unwrap();
        assert!(
            l.lower <= s.to_radians() && s.to_radians() <= l.upper,
            "joint {}",
            i + 1
        );
    }
}

/// Links 1, 2, 5, 6 are massless frames, link 8 the toes (OpenSim gait2392's toes body).
#[test]
fn massless_frames_and_sourced_toes() {
    let chain = leg::table_i_leg().unwrap();
    for i in [0, 1, 4, 5] {
        let li = chain.specs()[i].inertia;
        assert_eq!(li.mass, 0.0, "link {} not massless", i + 1);
        assert_eq!(li.inertia, nalgebra::Matrix3::zeros());
    }
    let toes = chain.specs()[7].inertia;
    assert_eq!(toes.mass, 0.2166);
    // The toes' centre of mass lies beyond the toe joint, along the foot.
    let mut ws = Workspace::<8>::new();
    forward_kinematics(&chain, &mut ws, &SVector::zeros());
    let o = |i: usize| ws.joint_pose(i).unwrap().translation;
    let c = ws.point_position(7, &toes.com).unwrap();
    let foot = (o(7) - o(4)).normalize();
    assert!(((c - o(7)) - foot * 0.0346).norm() < 1e-12);
    assert!((chain.total_mass() - 15.6066).abs() < 1e-12);
}

/// The mass matrix is positive-definite over the ranges of motion (random poses) and, with the
/// joint armatures, at the gimbal poles of the hip (`q_2 = ±90°`) and the ankle (`q_6 =
/// ±90°`) too, where the two aligned joints' mode has the inertia of their armatures; without
/// them (massless intermediate links alone) it is singular there.
#[test]
fn mass_matrix_positive_definite_over_the_ranges_and_at_the_gimbal_poles() {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut smallest = f64::INFINITY;
    for _ in 0..2000 {
        let q = SVector::<f64, 8>::from_fn(|i, _| {
            let (lo, hi) = leg::RANGE_DEG[i];
            (lo + (hi - lo) * rnd()).to_radians()
        });
        let m = limb::crba(&chain, &mut ws, &q);
        let e = m.symmetric_eigenvalues().min();
        smallest = smallest.min(e);
        assert!(m.cholesky().is_some(), "not positive-definite at {q:?}");
    }
    eprintln!("smallest eigenvalue of M over the ranges: {smallest:e} kg.m2");
    assert!(smallest > 1e-5);
    let bare = limb::Chain::<8>::new(&leg::table_i_specs().map(|s| s.with_armature(0.0))).unwrap();
    for (j, name) in [(1, "hip rotation"), (5, "ankle flexion")] {
        for pole in [-90.0f64, 90.0] {
            let mut q = SVector::<f64, 8>::zeros();
            q[j] = pole.to_radians();
            let m = limb::crba(&chain, &mut ws, &q);
            let e = m.symmetric_eigenvalues().min();
            assert!(
                e > 1e-5 && m.cholesky().is_some(),
                "{name} at {pole} deg: smallest eigenvalue {e:e}"
            );
            let e0 = limb::crba(&bare, &mut ws, &q).symmetric_eigenvalues().min();
            assert!(
                e0.abs() < 1e-12,
                "{name} at {pole} deg without armature: smallest eigenvalue {e0:e}"
            );
        }
    }
}

/// The effective inertia `1 / (M^-1)_ii` the walls are damped with, against a full inverse,
/// and how much smaller it is than `M_ii` at the relaxed pose.
#[test]
fn effective_inertia_is_the_inverse_of_the_inverse_mass_diagonal() {
    let chain = leg::table_i_leg().unwrap();
    let mut ws = Workspace::<8>::new();
    let mut q = SVector::<f64, 8>::zeros();
    q[6] = (-18.0f64).to_radians();
    forward_kinematics(&chain, &mut ws, &q);
    assert!(limb::factor_mass_matrix_at_poses(&chain, &mut ws));
    let m = limb::crba(&chain, &mut ws, &q);
    let minv = m.try_inverse().unwrap();
    for i in 0..8 {
        let me = limb::effective_inertia(&ws, i);
        assert!((me * minv[(i, i)] - 1.0).abs() < 1e-10, "joint {}", i + 1);
        eprintln!(
            "joint {}: M_ii {:.5} kg.m2, effective {:.5} kg.m2, ratio {:.2}",
            i + 1,
            m[(i, i)],
            me,
            m[(i, i)] / me
        );
    }
}
