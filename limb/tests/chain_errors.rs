//! Building a chain from bad data returns an error naming the joint and the field, and the
//! conventions (standard DH, explicit transforms, offsets) place the joints as documented.
use limb::*;
use nalgebra::{Isometry3, Matrix3, SVector, Translation3, UnitQuaternion, Vector3};

fn good() -> Vec<JointSpec> {
    let link = LinkInertia::new(
        1.0,
        Vector3::new(0.2, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(0.001, 0.02, 0.02)),
    );
    vec![
        JointSpec::modified_dh("hip", None, DhRow::new(0.0, 0.0, 0.0, 0.0), link),
        JointSpec::modified_dh("knee", Some(0), DhRow::new(0.0, 0.4, 0.0, 0.0), link)
            .with_limits(JointLimits::new(-2.0, 0.1).with_max_torque(200.0)),
    ]
}

fn err_of(f: impl FnOnce(&mut Vec<JointSpec>)) -> ChainError {
    let mut s = good();
    f(&mut s);
    Chain::<2>::new(&s).unwrap_err()
}

#[test]
fn good_data_builds() {
    let c = Chain::<2>::new(&good()).unwrap();
    assert_eq!(c.index_of("knee"), Some(1));
    assert_eq!(c.parent(1), Some(Some(0)));
    assert_eq!(c.parent(0), Some(None));
    assert!(c.supports(0, 1) && !c.supports(1, 0));
}

#[test]
fn every_bad_field_is_named() {
    let cases: Vec<(ChainError, &str, &str)> = vec![
        (
            err_of(|s| s[1].inertia.mass = -0.5),
            "mass",
            "mass must be >= 0 (0 only for a massless frame, with zero inertia), got -0.5",
        ),
        (
            err_of(|s| s[1].inertia.mass = 0.0),
            "inertia",
            "inertia must be zero for a massless frame (mass 0)",
        ),
        (
            err_of(|s| s[1].inertia.mass = f64::NAN),
            "mass",
            "must be finite",
        ),
        (
            err_of(|s| s[1].inertia.com.x = f64::NAN),
            "com",
            "must be finite",
        ),
        (
            err_of(|s| s[1].inertia.inertia[(0, 1)] = 0.001),
            "inertia",
            "symmetric",
        ),
        (
            err_of(|s| s[1].inertia.inertia[(0, 0)] = -0.001),
            "inertia",
            "positive-definite",
        ),
        (
            err_of(|s| {
                s[1].inertia.inertia = Matrix3::from_diagonal(&Vector3::new(0.001, 0.001, 0.02))
            }),
            "inertia",
            "triangle inequality",
        ),
        (
            err_of(|s| s[1].limits = JointLimits::new(1.0, -1.0)),
            "limits",
            "lower 1 must be <= upper -1",
        ),
        (
            err_of(|s| s[1].limits.lower = f64::NAN),
            "limits.lower",
            "finite",
        ),
        (
            err_of(|s| s[1].limits.max_torque = 0.0),
            "limits.max_torque",
            "> 0",
        ),
        (
            err_of(|s| s[1].placement = Placement::ModifiedDh(DhRow::new(0.0, f64::NAN, 0.0, 0.0))),
            "placement.a",
            "finite",
        ),
        (err_of(|s| s[1].offset = f64::INFINITY), "offset", "finite"),
        (err_of(|s| s[1].parent = Some(1)), "parent", "earlier joint"),
    ];
    for (e, field, text) in cases {
        assert_eq!(e.joint, 1, "{e}");
        assert_eq!(e.name, "knee");
        assert_eq!(e.field, field, "{e}");
        let msg = e.to_string();
        assert!(msg.starts_with("joint 2 (knee): "), "{msg}");
        assert!(msg.contains(text), "{msg} lacks {text:?}");
    }
    let e = Chain::<3>::new(&good()).unwrap_err();
    assert!(matches!(
        e.kind,
        ChainErrorKind::WrongJointCount {
            expected: 3,
            got: 2
        }
    ));
}

#[test]
fn placements_and_offsets() {
    let link = LinkInertia::sphere(1.0, Vector3::zeros(), 0.05);
    // Standard DH: the joint turns about the parent's z and the link frame sits at the far end.
    let s = [
        JointSpec::standard_dh("a", None, DhRow::new(0.0, 0.5, 0.0, 0.0), link),
        JointSpec::standard_dh("b", Some(0), DhRow::new(0.0, 0.3, 0.0, 0.0), link),
    ];
    let c = Chain::<2>::new(&s).unwrap();
    let mut ws = Workspace::<2>::new();
    let q = SVector::<f64, 2>::new(core::f64::consts::FRAC_PI_2, 0.0);
    forward_kinematics(&c, &mut ws, &q);
    assert!((ws.link_pose(0).unwrap().translation - Vector3::new(0.0, 0.5, 0.0)).norm() < 1e-15);
    assert!((ws.link_pose(1).unwrap().translation - Vector3::new(0.0, 0.8, 0.0)).norm() < 1e-15);
    assert!((ws.joint_pose(1).unwrap().translation - Vector3::new(0.0, 0.5, 0.0)).norm() < 1e-15);
    assert!(c.link_in_joint(0).unwrap().translation.vector.x == 0.5);
    // The same planar arm in modified DH with an offset on the first joint.
    let m = [
        JointSpec::modified_dh("a", None, DhRow::new(0.0, 0.0, 0.0, 0.0), link)
            .with_offset(core::f64::consts::FRAC_PI_2),
        JointSpec::modified_dh("b", Some(0), DhRow::new(0.0, 0.5, 0.0, 0.0), link),
    ];
    let c = Chain::<2>::new(&m).unwrap();
    forward_kinematics(&c, &mut ws, &SVector::zeros());
    assert!((ws.link_pose(1).unwrap().translation - Vector3::new(0.0, 0.5, 0.0)).norm() < 1e-15);
    // Explicit transform: the joint frame of "b" is 0.5 along x, tilted so its axis is +y.
    let tr = Isometry3::from_parts(
        Translation3::new(0.5, 0.0, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -core::f64::consts::FRAC_PI_2),
    );
    let t = [
        JointSpec::modified_dh("a", None, DhRow::new(0.0, 0.0, 0.0, 0.0), link),
        JointSpec::transform("b", Some(0), tr, link),
    ];
    let c = Chain::<2>::new(&t).unwrap();
    forward_kinematics(&c, &mut ws, &SVector::zeros());
    assert!((ws.joint_axis(1).unwrap() - Vector3::y()).norm() < 1e-15);
    let p = ws.link_pose(1).unwrap();
    assert!((p.to_isometry().translation.vector - Vector3::new(0.5, 0.0, 0.0)).norm() < 1e-15);
    assert!((p.to_homogeneous()[(0, 3)] - 0.5).abs() < 1e-15);
}
