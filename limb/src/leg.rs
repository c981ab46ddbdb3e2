//! The 8-joint leg of the paper: Table I (kinematics) and Table II (mass properties).
//!
//! # Kinematics (Table I)
//!
//! Table I's columns `alpha, a, theta, d` are Craig's *modified* DH parameters
//! (`alpha_{i-1}, a_{i-1}, theta_i, d_i`; Craig is the paper's reference \[5\]):
//!
//! | joint | name                  | alpha (deg) | a (m)  | theta (deg) | d (m) |
//! |-------|-----------------------|-------------|--------|-------------|-------|
//! | 1     | `hip_adduction`       | 0           | 0      | 0           | 0     |
//! | 2     | `hip_rotation`        | 90          | 0      | 90          | 0     |
//! | 3     | `hip_flexion`         | 90          | 0      | 90          | 0     |
//! | 4     | `knee_flexion`        | 0           | 0.393  | 0           | 0     |
//! | 5     | `ankle_adduction`     | -90         | 0.363  | 0           | 0     |
//! | 6     | `ankle_flexion`       | 90          | 0      | -90         | 0     |
//! | 7     | `ankle_rotation`      | -90         | 0      | 0           | 0     |
//! | 8     | `toe_flexion`         | 90          | -0.15  | 0           | 0     |
//!
//! Read this way, at `q = 0` the leg is straight: the hip axes 1-3 meet at the base origin,
//! the knee is 0.393 m from the hip along `x_3`, the ankle axes 5-7 meet 0.363 m further on,
//! and the toe joint is 0.15 m from the ankle along the foot. Axes 3, 4, 6, 8 (hip flexion,
//! knee, ankle flexion, toes) are parallel and axes 2 and 7 lie along the leg (the rotations),
//! matching "the hip flexion/extension is the third DoF" (section IV-A). The tests check all
//! of this. The joint names are our reading of that structure.
//!
//! # Mass properties (Table II)
//!
//! | link | segment | mass (kg) | centre of gravity (link frame, m) | inertia diag (link frame, kg·m²) |
//! |------|---------|-----------|-----------------------------------|----------------------------------|
//! | 3    | thigh   | 10.340    | (0.1815, 0, 0)                    | (0.04646, 0.16898, 0.17809)      |
//! | 4    | shank   | 4.040     | (0.1675, 0, 0)                    | (0.00720, 0.06181, 0.06271)      |
//! | 7    | foot    | 1.010     | (-0.070, 0, 0)                    | (0.00087, 0.00471, 0.00488)      |
//!
//! The table's inertia unit "kg·m^-2" is read as kg·m², and its row "Hip" as the thigh.
//! Axis mapping (the smallest moment is about the segment's long axis): for the thigh and the
//! shank the long axis is the link's `x` (pointing from the proximal joint to the distal one),
//! so the table's (X, Y, Z) map to the link's (y, z, x); for the foot the long axis is the
//! table's X and the link's `x` (the foot points along `-x_7`, towards the toe joint), so
//! (X, Y, Z) map to (x, y, z). Centres of gravity are the table's distances from the
//! proximal joint along the segment.
//!
//! Links 1, 2, 5, 6 lie between concurrent axes (the hip's three axes meet at the hip centre,
//! the ankle's at the ankle centre): no body segment moves with them alone, so they are
//! **massless frames** (mass 0, inertia 0). Link 8 is the toes, a real segment that Table II
//! does not list: [`toes_inertia`] takes it from the OpenSim gait2392 model's `toes` body
//! (Delp et al. 1990, IEEE Trans. Biomed. Eng. 37(8):757-767, with the anthropometry of
//! Anderson & Pandy 1999, Comput. Methods Biomech. Biomed. Eng. 2:201-231, for a 75 kg,
//! 1.8 m subject): 0.2166 kg, centre of mass 0.0346 m distal of the toe joint (along the
//! foot; the model's small vertical and lateral offsets are dropped), principal moments
//! 0.0001 (about the foot's long axis), 0.0002 (vertical), 0.0001 kg·m² (about the toe joint
//! axis). Table II's foot (1.01 kg) already includes the toes, so the toes' 0.2166 kg are
//! counted twice: 1.4 % of the leg's 15.61 kg; we keep Table II's foot as printed.
//!
//! With massless intermediate links alone the mass matrix would be singular at the gimbal
//! poses of the two spherical joints, where two of their three axes line up and the middle
//! link's motion moves nothing: the hip at `q_2 = ±90°`, the ankle at `q_6 = ±90°`, far
//! outside the ranges of motion (`q_2` in [-45°, 35°], `q_6` in [-35°, 20°]) but reachable
//! by a leg with broken walls or no walls. A real hip or ankle has no such pose: the
//! singularity belongs to the three-angle description, not to the joint. What holds the joint
//! there in the model is a **joint armature** ([`ARMATURE`], [`crate::JointSpec::armature`]):
//! an inertia on each hip and ankle joint's own diagonal of `M`, as MuJoCo's joint `armature`
//! ("armature inertia (or rotor inertia, or reflected inertia) ... added to the diagonal of
//! the inertia matrix in generalized coordinates", MuJoCo XML reference) and Pinocchio's
//! `Model::armature`. No anatomical source gives it, so it is a **placeholder**, sized by a
//! computation rather than a measurement: at a gimbal pose the two aligned joints `i, j` move
//! together in a mode of inertia `a_i + a_j` against their passive springs and dampers; the
//! 1 ms RK4 step resolves it when `h (d_i + d_j) / (a_i + a_j) < 2.78` (RK4's real stability
//! bound), i.e. `a > 2.7e-4` kg·m² for the hip (`d_1 = d_3 = 0.74` N·m·s/rad at the relaxed
//! pose) and `a > 2.9e-5` for the ankle (`d_5 + d_7 = 0.081`). Hence 1e-3 kg·m² on joints
//! 1-3 and 1e-4 on joints 5-7 (the knee and the toes carry real segments about their own
//! axes: 0). At the relaxed pose that adds 0.04 % to `M_11` and `M_33`, 1.4 % to `M_22` (hip
//! rotation), 4 % to `M_55` (ankle ab/adduction), 0.6 % to `M_66` and `M_77`. Plausible range
//! (a placeholder's): from the stability bound above to 1e-2 kg·m², the default joint
//! armature of the DeepMind Control Suite's legged models (`dm_control/suite/quadruped.xml`).
//!
//! # Ranges of motion (Table II)
//!
//! Signs (our reading, consistent with the paper's steady state `[0, 0, 47, -38, 0, -27, 0,
//! 0]` deg under a hip-flexion torque): hip flexion is `+q_3`, knee flexion `-q_4`, ankle
//! flexion `+q_6` (so the steady state's -27° is an extension within the 35° range); ab/adduction and rotation split as adduction/internal = `+`. Table II
//! gives no toe range: ±30° is a placeholder. The paper's relaxed pose
//! ([`RELAXED_POSE_DEG`], section IV-A) puts joint 7 (ankle rotation) at -18°, outside Table
//! II's ±10° rotation range; the paper does not resolve this, we keep Table II's range (a
//! model that uses -18° as a spring rest angle will rest against the wall).
//!
//! # Break torques ([`MAX_TORQUE`])
//!
//! A joint-limit wall breaks when its elastic torque exceeds the joint's maximum torque
//! ([`crate::JointWall`]). Knee: 134 N·m, the mean failure bending moment of the knee joint
//! (134 ± 7 N·m, three PMHS knees in dynamic bending to ligament failure or epiphysis
//! fracture; Kerrigan, Bhalla, Madeley, Funk, Bose, Crandall 2003, "Experiments for
//! establishing pedestrian-impact lower limb injury criteria", SAE 2003-01-0895). That
//! moment was measured in lateral (valgus) bending; no sagittal hyperextension failure moment
//! was found for this model, so the smallest measured knee failure moment stands for it (the
//! same paper reviews 284-351 N·m from earlier knee tests). It is below the 199.8 N·m the
//! knee's muscles produce (mean maximal voluntary extension torque of men, PMC10823066), as it
//! should be: muscles act through the flexed knee, the wall only at its end of range.
//!
//! Ankle: the mean failure moments of 32 cadaveric ankle-subtalar joints rotated
//! quasi-statically to failure (the first drop of moment; Parenteau, Viano, Petit 1998,
//! "Biomechanical properties of human cadaveric ankle-subtalar joints in quasi-static
//! loading", J. Biomech. Eng. 120(1):105-111, abstract): dorsiflexion 33.1 ± 16.5 N·m (9
//! specimens), plantarflexion 40.1 ± 9.2 (7), inversion 34.1 ± 14.5 (8), eversion
//! 48.1 ± 12.2 (8). A wall has one break torque for both ends of its range, so each joint
//! takes the smaller of its two directions, as the knee does: ankle flexion (joint 6)
//! 33.1 N·m (dorsiflexion), ankle ab/adduction about the foot's long axis (joint 5) 34.1 N·m
//! (inversion = adduction). Ankle rotation (joint 7): 69.5 N·m, the mean failure torque of ten
//! cadaver ankles externally rotated to gross injury at 0.5 and 2 Hz (69.5 ± 11.7 N·m at
//! 40.7 ± 7.3°; Wei et al. 2010, "A biomechanical investigation of ankle injury under
//! excessive external foot rotation in the human cadaver", J. Biomech. Eng. 132(9),
//! doi 10.1115/1.4002025, abstract); only external rotation is sourced, internal rotation
//! takes the same value. These are quasi-static or slow tests on isolated ankles: dynamic
//! loads and muscle (Achilles) tension raise the tolerance, so the thresholds are on the
//! safe (low) side. Hip 200 N·m and toes 30 N·m stay placeholders (no failure moment of the
//! hip joint or of the toe joint found).
use crate::chain::{Chain, ChainError, DhRow, JointLimits, JointSpec, LinkInertia};
use nalgebra::{Matrix3, Vector3};

/// Number of joints of the leg.
pub const JOINTS: usize = 8;

/// Joint names, in chain order.
pub const JOINT_NAMES: [&str; JOINTS] = [
    "hip_adduction",
    "hip_rotation",
    "hip_flexion",
    "knee_flexion",
    "ankle_adduction",
    "ankle_flexion",
    "ankle_rotation",
    "toe_flexion",
];

/// Table I rows `(alpha deg, a m, theta deg, d m)`, modified DH.
pub const TABLE_I: [[f64; 4]; JOINTS] = [
    [0.0, 0.0, 0.0, 0.0],
    [90.0, 0.0, 90.0, 0.0],
    [90.0, 0.0, 90.0, 0.0],
    [0.0, 0.393, 0.0, 0.0],
    [-90.0, 0.363, 0.0, 0.0],
    [90.0, 0.0, -90.0, 0.0],
    [-90.0, 0.0, 0.0, 0.0],
    [90.0, -0.15, 0.0, 0.0],
];

/// Mass of the toes (kg): the OpenSim gait2392 `toes` body (module docs).
pub const TOES_MASS: f64 = 0.2166;
/// Distance of the toes' centre of mass from the toe joint, along the foot (m).
pub const TOES_COM: f64 = 0.0346;
/// Principal moments of the toes about their centre of mass (kg·m²): about the foot's long
/// axis, the vertical, the toe joint axis (link 8's x, y, z).
pub const TOES_INERTIA: [f64; 3] = [0.0001, 0.0002, 0.0001];

/// Joint stiffnesses of section IV-A (N·m/rad) for joints 1-7, as printed; the paper lists
/// seven values for eight joints.
pub const PAPER_STIFFNESS: [f64; 7] = [15.0, 15.0, 15.0, 9.5, 11.0, 15.0, 15.0];

/// Damping of section IV-A as a fraction of critical damping.
pub const PAPER_DAMPING_RATIO: f64 = 0.06;

/// Relaxed pose of section IV-A (deg).
pub const RELAXED_POSE_DEG: [f64; JOINTS] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -18.0, 0.0];

/// Ranges of motion `(lower, upper)` in degrees, see the module docs.
pub const RANGE_DEG: [(f64, f64); JOINTS] = [
    (-30.0, 45.0),  // hip abduction 30 / adduction 45
    (-45.0, 35.0),  // hip rotation 45 / 35
    (-20.0, 120.0), // hip extension 20 / flexion 120
    (-140.0, 2.0),  // knee flexion 140 / extension 2
    (-10.0, 15.0),  // ankle abduction 10 / adduction 15
    (-35.0, 20.0),  // ankle extension 35 / flexion 20
    (-10.0, 10.0),  // ankle rotation
    (-30.0, 30.0),  // toes (placeholder)
];

/// Joint armatures (kg·m²): the hip's and the ankle's three joints, none on the knee and the
/// toes (module docs: a placeholder sized so that the gimbal poses of the spherical joints
/// stay resolved by the 1 ms RK4 step).
pub const ARMATURE: [f64; JOINTS] = [1e-3, 1e-3, 1e-3, 0.0, 1e-4, 1e-4, 1e-4, 0.0];

/// Maximum joint torques (N·m): break thresholds of the joint walls (module docs).
pub const MAX_TORQUE: [f64; JOINTS] = [200.0, 200.0, 200.0, 134.0, 34.1, 33.1, 69.5, 30.0];

/// Mass properties of the three segments of Table II, in their DH link frames
/// (thigh on link 3, shank on link 4, foot on link 7), with the axis mapping of the module
/// docs; the toes (link 8) get [`toes_inertia`], the other links are [`massless_frame`]s.
pub fn table_ii_inertia(link: usize) -> LinkInertia {
    match link {
        2 => LinkInertia::new(
            10.340,
            Vector3::new(0.1815, 0.0, 0.0),
            Matrix3::from_diagonal(&Vector3::new(0.04646, 0.16898, 0.17809)),
        ),
        3 => LinkInertia::new(
            4.040,
            Vector3::new(0.1675, 0.0, 0.0),
            Matrix3::from_diagonal(&Vector3::new(0.00720, 0.06181, 0.06271)),
        ),
        6 => LinkInertia::new(
            1.010,
            Vector3::new(-0.070, 0.0, 0.0),
            Matrix3::from_diagonal(&Vector3::new(0.00087, 0.00471, 0.00488)),
        ),
        7 => toes_inertia(),
        _ => massless_frame(),
    }
}

/// The toes, link 8 (module docs): [`TOES_MASS`] at [`TOES_COM`] along the foot (`-x_8`),
/// principal moments [`TOES_INERTIA`].
pub fn toes_inertia() -> LinkInertia {
    LinkInertia::new(
        TOES_MASS,
        Vector3::new(-TOES_COM, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::from(TOES_INERTIA)),
    )
}

/// A link with no mass of its own (links 1, 2, 5, 6 between concurrent axes).
pub fn massless_frame() -> LinkInertia {
    LinkInertia::new(0.0, Vector3::zeros(), Matrix3::zeros())
}

/// The joint specs of the Table I / Table II leg (what [`table_i_leg`] builds from).
pub fn table_i_specs() -> [JointSpec; JOINTS] {
    core::array::from_fn(|i| {
        let r = TABLE_I[i];
        let (lo, hi) = RANGE_DEG[i];
        JointSpec::modified_dh(
            JOINT_NAMES[i],
            i.checked_sub(1),
            DhRow::from_degrees(r[0], r[1], r[2], r[3]),
            table_ii_inertia(i),
        )
        .with_limits(
            JointLimits::new(lo.to_radians(), hi.to_radians()).with_max_torque(MAX_TORQUE[i]),
        )
        .with_armature(ARMATURE[i])
    })
}

/// The leg of Table I (modified DH) with the masses of Table II and the joint armatures
/// [`ARMATURE`] (module docs).
///
/// ```
/// let leg = limb::leg::table_i_leg().unwrap();
/// assert_eq!(leg.name(3), Some("knee_flexion"));
/// assert!((leg.total_mass() - (10.34 + 4.04 + 1.01 + 0.2166)).abs() < 1e-12);
/// ```
pub fn table_i_leg() -> Result<Chain<JOINTS>, ChainError> {
    Chain::new(&table_i_specs())
}
