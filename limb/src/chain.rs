//! Chain description: a constant, validated tree of revolute joints and rigid links.
//!
//! # Frames
//!
//! Every joint `i` has a *joint frame* `J_i` whose z axis is the joint axis, and a *link
//! frame* `L_i` rigidly attached to it (in which the user gives the link's centre of mass and
//! inertia, and in which points on the link are given). With `P(i)` the parent's link frame
//! (or the base frame when `parent` is `None`) and `theta_i = q_i + offset_i`:
//!
//! ```text
//! L_i = P(i) * Pre_i * RotZ(theta_i) * Post_i
//! ```
//!
//! * [`Placement::ModifiedDh`] (Craig's modified convention, the one Table I of the paper
//!   uses, row `alpha_{i-1}, a_{i-1}, theta_i, d_i`):
//!   `Pre = RotX(alpha) TransX(a) TransZ(d)`, `Post = I`, so `L_i = J_i`; the DH `theta` is
//!   added to the joint offset. (`TransZ(d)` commutes with `RotZ(theta)`.)
//! * [`Placement::StandardDh`] (classic Denavit–Hartenberg, row `theta_i, d_i, a_i, alpha_i`):
//!   `Pre = I`, `Post = TransZ(d) TransX(a) RotX(alpha)`, i.e. the joint turns about the z
//!   axis of the *parent* link frame and the link frame sits at the far end of the link.
//! * [`Placement::Transform`]: `Pre` given explicitly, `Post = I`.
//!
//! Joints must be listed parents first (`parent < index`), so that a single forward pass and a
//! single backward pass visit every joint after (resp. before) its parent.
//!
//! # Building from plain data
//!
//! ```
//! use limb::{Chain, JointSpec, DhRow, LinkInertia, JointLimits};
//! use nalgebra::{Matrix3, Vector3};
//!
//! let link = LinkInertia::new(1.0, Vector3::new(0.25, 0.0, 0.0),
//!                             Matrix3::from_diagonal(&Vector3::new(0.001, 0.02, 0.02)));
//! let specs = [
//!     JointSpec::modified_dh("shoulder", None, DhRow::new(0.0, 0.0, 0.0, 0.0), link),
//!     JointSpec::modified_dh("elbow", Some(0), DhRow::new(0.0, 0.5, 0.0, 0.0), link)
//!         .with_limits(JointLimits::new(-2.0, 2.0)),
//! ];
//! let chain = Chain::<2>::new(&specs).unwrap();
//! assert_eq!(chain.name(1), Some("elbow"));
//!
//! // Bad data is reported with the joint and the field:
//! let mut bad = specs.clone();
//! bad[1].inertia.mass = -1.0;
//! let err = Chain::<2>::new(&bad).unwrap_err();
//! // (messages count joints from 1, as the paper's tables and the FMUs' variables do)
//! assert_eq!(err.to_string(), "joint 2 (elbow): mass must be >= 0 (0 only for a massless frame, with zero inertia), got -1");
//! ```
use crate::spatial::{rot_mul_z, rot_x, Pose};
use core::fmt;
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

/// One row of Denavit–Hartenberg parameters (angles in radians, lengths in metres).
///
/// The meaning of the row depends on the convention chosen in [`Placement`]; in both, `theta`
/// is the constant joint-angle offset of the row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// Link twist alpha (rad): `alpha_{i-1}` (modified) or `alpha_i` (standard).
    pub alpha: f64,
    /// Link length a (m): `a_{i-1}` (modified) or `a_i` (standard).
    pub a: f64,
    /// Joint angle offset theta (rad).
    pub theta: f64,
    /// Link offset d (m) along the joint axis.
    pub d: f64,
}

impl DhRow {
    /// A DH row in the column order of the paper's tables: `alpha, a, theta, d`
    /// (radians and metres).
    pub const fn new(alpha: f64, a: f64, theta: f64, d: f64) -> Self {
        DhRow { alpha, a, theta, d }
    }

    /// A DH row from degrees for the angles (`alpha`, `theta`) and metres for the lengths.
    pub fn from_degrees(alpha_deg: f64, a: f64, theta_deg: f64, d: f64) -> Self {
        DhRow::new(alpha_deg.to_radians(), a, theta_deg.to_radians(), d)
    }
}

/// The fixed placement of a joint relative to its parent's link frame (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Placement {
    /// Craig's modified DH: `RotX(alpha) TransX(a) RotZ(theta + q) TransZ(d)`.
    ModifiedDh(DhRow),
    /// Standard DH: `RotZ(theta + q) TransZ(d) TransX(a) RotX(alpha)`.
    StandardDh(DhRow),
    /// Explicit parent-link-frame to joint-frame transform; the joint turns about its local z.
    Transform(Isometry3<f64>),
}

/// Mass properties of a link, in the link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkInertia {
    /// Mass (kg), must be > 0, or 0 for a massless frame (then `inertia` must be zero too):
    /// a link that only carries the next joint, such as the links between the concurrent
    /// axes of a spherical joint.
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, axes of the link frame (kg·m²); must be
    /// symmetric positive-definite and satisfy the triangle inequality
    /// (each principal moment <= sum of the other two); zero for a massless frame.
    pub inertia: Matrix3<f64>,
}

impl LinkInertia {
    /// Mass, centre of mass and inertia about the centre of mass (link frame).
    pub fn new(mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        LinkInertia { mass, com, inertia }
    }

    /// A uniform solid sphere of radius `r` centred at `com` (handy for small housing links).
    pub fn sphere(mass: f64, com: Vector3<f64>, r: f64) -> Self {
        let i = 0.4 * mass * r * r;
        LinkInertia::new(mass, com, Matrix3::from_diagonal_element(i))
    }
}

/// Range of motion and strength of a joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower limit of `q` (rad); may be `-inf`.
    pub lower: f64,
    /// Upper limit of `q` (rad); may be `+inf`.
    pub upper: f64,
    /// Maximum torque the joint bears (N·m, > 0; `+inf` for unbreakable). Used as the default
    /// break threshold of a [`crate::JointWall`].
    pub max_torque: f64,
}

impl JointLimits {
    /// Limits `lower..=upper` with an unbreakable joint.
    pub const fn new(lower: f64, upper: f64) -> Self {
        JointLimits {
            lower,
            upper,
            max_torque: f64::INFINITY,
        }
    }

    /// No limits at all.
    pub const fn unlimited() -> Self {
        JointLimits::new(f64::NEG_INFINITY, f64::INFINITY)
    }

    /// Sets the maximum torque (builder style).
    pub const fn with_max_torque(mut self, max_torque: f64) -> Self {
        self.max_torque = max_torque;
        self
    }
}

impl Default for JointLimits {
    fn default() -> Self {
        JointLimits::unlimited()
    }
}

/// Plain-data description of one joint and the link it moves; what a data-file loader fills.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Joint name (used in error messages and lookups).
    pub name: String,
    /// Index of the parent joint (must be smaller than this joint's index), or `None` for the
    /// base frame.
    pub parent: Option<usize>,
    /// Fixed placement from the parent link frame.
    pub placement: Placement,
    /// Extra angle offset (rad), added to `q` (and to the DH `theta`).
    pub offset: f64,
    /// Mass properties of the link, in the link frame.
    pub inertia: LinkInertia,
    /// Range of motion and maximum torque.
    pub limits: JointLimits,
    /// Joint armature (kg·m², >= 0): an inertia added to the joint's own diagonal entry of the
    /// mass matrix, `M_ii + armature`, and its torque `armature * qdd_i` to the inverse
    /// dynamics, as MuJoCo's joint `armature` and Pinocchio's `Model::armature` do. It stands
    /// for inertia that turns with the joint alone and that no link carries (a motor's rotor
    /// behind a gear, or tissue that moves with one joint coordinate), and it keeps `M`
    /// positive-definite where massless frames would leave it singular.
    pub armature: f64,
}

impl JointSpec {
    /// A joint placed by a modified-DH row, zero extra offset, no limits.
    pub fn modified_dh(
        name: impl Into<String>,
        parent: Option<usize>,
        row: DhRow,
        inertia: LinkInertia,
    ) -> Self {
        JointSpec {
            name: name.into(),
            parent,
            placement: Placement::ModifiedDh(row),
            offset: 0.0,
            inertia,
            limits: JointLimits::unlimited(),
            armature: 0.0,
        }
    }

    /// A joint placed by a standard-DH row, zero extra offset, no limits.
    pub fn standard_dh(
        name: impl Into<String>,
        parent: Option<usize>,
        row: DhRow,
        inertia: LinkInertia,
    ) -> Self {
        JointSpec {
            placement: Placement::StandardDh(row),
            ..JointSpec::modified_dh(name, parent, row, inertia)
        }
    }

    /// A joint placed by an explicit transform, zero extra offset, no limits.
    pub fn transform(
        name: impl Into<String>,
        parent: Option<usize>,
        placement: Isometry3<f64>,
        inertia: LinkInertia,
    ) -> Self {
        JointSpec {
            name: name.into(),
            parent,
            placement: Placement::Transform(placement),
            offset: 0.0,
            inertia,
            limits: JointLimits::unlimited(),
            armature: 0.0,
        }
    }

    /// Sets the limits (builder style).
    pub fn with_limits(mut self, limits: JointLimits) -> Self {
        self.limits = limits;
        self
    }

    /// Sets the extra angle offset (builder style).
    pub fn with_offset(mut self, offset: f64) -> Self {
        self.offset = offset;
        self
    }

    /// Sets the joint armature (kg·m², builder style).
    pub fn with_armature(mut self, armature: f64) -> Self {
        self.armature = armature;
        self
    }
}

/// What is wrong with a field of a joint.
#[derive(Clone, Debug, PartialEq)]
pub enum ChainErrorKind {
    /// The number of specs differs from the chain size `N`.
    WrongJointCount {
        /// `N`.
        expected: usize,
        /// Number of specs given.
        got: usize,
    },
    /// A value is NaN (or infinite where that is not allowed).
    NotFinite,
    /// Mass is negative.
    NonPositiveMass(f64),
    /// Armature is negative.
    NegativeArmature(f64),
    /// A massless frame (mass 0) with a non-zero inertia tensor (its largest entry given).
    MasslessWithInertia(f64),
    /// Inertia tensor not symmetric (largest asymmetry given).
    InertiaNotSymmetric(f64),
    /// Inertia tensor not positive-definite (smallest eigenvalue given).
    InertiaNotPositiveDefinite(f64),
    /// Principal moments break the triangle inequality `I_a <= I_b + I_c`.
    TriangleInequality([f64; 3]),
    /// `lower > upper`.
    LimitsReversed {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// `max_torque` is not > 0.
    NonPositiveMaxTorque(f64),
    /// Parent index is not smaller than the joint's own index.
    BadParent(usize),
}

/// Error building a [`Chain`]: names the joint (number and name) and the field.
///
/// The message counts joints from 1 (`joint 4 (knee_flexion)` for index 3), as the paper's
/// tables and the FMUs' variables (`mass[4]`) do; [`ChainError::joint`] is the 0-based index.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainError {
    /// Joint index (0-based; the message shows `joint + 1`).
    pub joint: usize,
    /// Joint name.
    pub name: String,
    /// Field at fault (e.g. `"mass"`, `"inertia"`, `"limits"`, `"placement.a"`).
    pub field: &'static str,
    /// What is wrong.
    pub kind: ChainErrorKind,
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let ChainErrorKind::WrongJointCount { expected, got } = self.kind {
            return write!(f, "chain needs {expected} joints, got {got}");
        }
        write!(f, "joint {} ({}): ", self.joint + 1, self.name)?;
        let field = self.field;
        match &self.kind {
            ChainErrorKind::WrongJointCount { .. } => Ok(()),
            ChainErrorKind::NotFinite => write!(f, "{field} must be finite, got NaN or infinity"),
            ChainErrorKind::NonPositiveMass(m) => write!(
                f,
                "{field} must be >= 0 (0 only for a massless frame, with zero inertia), got {m}"
            ),
            ChainErrorKind::NegativeArmature(a) => write!(f, "{field} must be >= 0, got {a}"),
            ChainErrorKind::MasslessWithInertia(i) => write!(
                f,
                "{field} must be zero for a massless frame (mass 0), largest entry {i:e}"
            ),
            ChainErrorKind::InertiaNotSymmetric(d) => {
                write!(f, "{field} must be symmetric, asymmetry {d:e}")
            }
            ChainErrorKind::InertiaNotPositiveDefinite(e) => {
                write!(
                    f,
                    "{field} must be positive-definite, smallest eigenvalue {e:e}"
                )
            }
            ChainErrorKind::TriangleInequality(p) => write!(
                f,
                "{field} principal moments {:e}, {:e}, {:e} break the triangle inequality",
                p[0], p[1], p[2]
            ),
            ChainErrorKind::LimitsReversed { lower, upper } => {
                write!(f, "{field}: lower {lower} must be <= upper {upper}")
            }
            ChainErrorKind::NonPositiveMaxTorque(t) => write!(f, "{field} must be > 0, got {t}"),
            ChainErrorKind::BadParent(p) => write!(
                f,
                "{field} {p} must be the index of an earlier joint (parents come first)"
            ),
        }
    }
}

impl std::error::Error for ChainError {}

/// Internal per-joint constant data, all in the *joint* frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Body {
    /// Parent index or `usize::MAX` for the base.
    pub parent: usize,
    /// Rotation parent joint frame -> this joint frame at theta = 0.
    pub rot_tree: Matrix3<f64>,
    /// Origin of this joint frame in the parent joint frame.
    pub pos_tree: Vector3<f64>,
    /// Constant angle offset (extra offset + DH theta).
    pub offset: f64,
    /// Mass.
    pub mass: f64,
    /// Joint armature (added to `M_ii`).
    pub armature: f64,
    /// First moment of mass `m c` (joint frame).
    pub h: Vector3<f64>,
    /// Centre of mass (joint frame).
    pub com: Vector3<f64>,
    /// Rotational inertia about the joint-frame origin (joint frame).
    pub inertia_o: Matrix3<f64>,
    /// Rotational inertia about the centre of mass (joint-frame axes).
    pub inertia_c: Matrix3<f64>,
    /// `true` when `inertia_c` is a multiple of the identity (a sphere): it is then the same
    /// in every frame and the algorithms skip rotating it.
    pub isotropic: bool,
    /// Link frame in joint frame: rotation.
    pub link_rot: Matrix3<f64>,
    /// Link frame in joint frame: origin.
    pub link_pos: Vector3<f64>,
    /// `true` when the link frame is the joint frame.
    pub link_identity: bool,
    /// `false` when `pos_tree` is exactly zero (concurrent axes): the algorithms then skip
    /// the lever-arm terms.
    pub has_offset: bool,
}

pub(crate) const NO_PARENT: usize = usize::MAX;

/// A validated kinematic tree of `N` revolute joints (the constant "model").
#[derive(Clone, Debug)]
pub struct Chain<const N: usize> {
    pub(crate) bodies: [Body; N],
    limits: [JointLimits; N],
    specs: Vec<JointSpec>,
    /// Unique per [`Chain::new`] call (clones share it: they are equal), so a workspace can
    /// tell whose poses it holds.
    pub(crate) id: u64,
}

/// Source of [`Chain`] ids; 0 is never handed out (a fresh workspace holds no poses).
static NEXT_CHAIN_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

fn iso_parts(iso: &Isometry3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        *iso.rotation.to_rotation_matrix().matrix(),
        iso.translation.vector,
    )
}

fn is_finite_iso(iso: &Isometry3<f64>) -> bool {
    iso.translation.vector.iter().all(|x| x.is_finite())
        && iso.rotation.coords.iter().all(|x| x.is_finite())
}

impl<const N: usize> Chain<N> {
    /// Validates `specs` (exactly `N` of them) and builds the chain.
    ///
    /// Errors name the joint and field: non-finite values, mass < 0 (0 is a massless frame,
    /// whose inertia must be zero), an inertia that is not
    /// symmetric positive-definite or breaks the triangle inequality, `lower > upper`,
    /// `max_torque <= 0`, a parent that does not come before its child.
    pub fn new(specs: &[JointSpec]) -> Result<Self, ChainError> {
        if specs.len() != N {
            return Err(ChainError {
                joint: specs.len().min(N),
                name: String::from("-"),
                field: "joints",
                kind: ChainErrorKind::WrongJointCount {
                    expected: N,
                    got: specs.len(),
                },
            });
        }
        for (i, s) in specs.iter().enumerate() {
            validate(i, s)?;
        }
        // Precompute bodies.
        let mut bodies = [Body {
            parent: NO_PARENT,
            rot_tree: Matrix3::identity(),
            pos_tree: Vector3::zeros(),
            offset: 0.0,
            mass: 0.0,
            armature: 0.0,
            h: Vector3::zeros(),
            com: Vector3::zeros(),
            inertia_o: Matrix3::zeros(),
            inertia_c: Matrix3::zeros(),
            isotropic: true,
            link_rot: Matrix3::identity(),
            link_pos: Vector3::zeros(),
            link_identity: true,
            has_offset: false,
        }; N];
        for (i, s) in specs.iter().enumerate() {
            let (pre_r, pre_p, post_r, post_p, dh_theta, ident) = match s.placement {
                Placement::ModifiedDh(r) => (
                    rot_x(r.alpha),
                    Vector3::new(r.a, -r.alpha.sin() * r.d, r.alpha.cos() * r.d),
                    Matrix3::identity(),
                    Vector3::zeros(),
                    r.theta,
                    true,
                ),
                Placement::StandardDh(r) => (
                    Matrix3::identity(),
                    Vector3::zeros(),
                    rot_x(r.alpha),
                    Vector3::new(r.a, 0.0, r.d),
                    r.theta,
                    false,
                ),
                Placement::Transform(iso) => {
                    let (r, p) = iso_parts(&iso);
                    (r, p, Matrix3::identity(), Vector3::zeros(), 0.0, true)
                }
            };
            // Parent link frame -> parent joint frame: P_joint = P_link_in_joint * pre.
            let (rot_tree, pos_tree, parent) = match s.parent {
                None => (pre_r, pre_p, NO_PARENT),
                Some(p) => {
                    let pb = &bodies[p];
                    (pb.link_rot * pre_r, pb.link_rot * pre_p + pb.link_pos, p)
                }
            };
            let li = &s.inertia;
            let com = post_r * li.com + post_p;
            let ic = post_r * li.inertia * post_r.transpose();
            let m = li.mass;
            let inertia_o =
                ic + m * (Matrix3::identity() * com.norm_squared() - com * com.transpose());
            let inertia_o = 0.5 * (inertia_o + inertia_o.transpose());
            bodies[i] = Body {
                parent,
                rot_tree,
                pos_tree,
                offset: s.offset + dh_theta,
                mass: m,
                armature: s.armature,
                h: m * com,
                com,
                inertia_o,
                inertia_c: 0.5 * (ic + ic.transpose()),
                isotropic: li.inertia == Matrix3::from_diagonal_element(li.inertia[(0, 0)]),
                link_rot: post_r,
                link_pos: post_p,
                link_identity: ident,
                has_offset: pos_tree != Vector3::zeros(),
            };
        }
        let limits = core::array::from_fn(|i| specs[i].limits);
        Ok(Chain {
            bodies,
            limits,
            specs: specs.to_vec(),
            id: NEXT_CHAIN_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        })
    }

    /// Number of joints `N`.
    pub const fn len(&self) -> usize {
        N
    }

    /// `true` when `N == 0`.
    pub const fn is_empty(&self) -> bool {
        N == 0
    }

    /// The specs the chain was built from.
    pub fn specs(&self) -> &[JointSpec] {
        &self.specs
    }

    /// Name of joint `i`.
    pub fn name(&self, i: usize) -> Option<&str> {
        self.specs.get(i).map(|s| s.name.as_str())
    }

    /// Index of the joint called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.specs.iter().position(|s| s.name == name)
    }

    /// Parent of joint `i`: `Some(None)` for the base, `None` when `i` is out of range.
    pub fn parent(&self, i: usize) -> Option<Option<usize>> {
        self.bodies.get(i).map(|b| {
            if b.parent == NO_PARENT {
                None
            } else {
                Some(b.parent)
            }
        })
    }

    /// Limits of joint `i`.
    pub fn limits(&self, i: usize) -> Option<&JointLimits> {
        self.limits.get(i)
    }

    /// All joint limits.
    pub fn all_limits(&self) -> &[JointLimits; N] {
        &self.limits
    }

    /// Armature of joint `i` (kg·m²).
    pub fn armature(&self, i: usize) -> Option<f64> {
        self.bodies.get(i).map(|b| b.armature)
    }

    /// Mass of link `i`.
    pub fn mass(&self, i: usize) -> Option<f64> {
        self.bodies.get(i).map(|b| b.mass)
    }

    /// Total mass of all links.
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// `true` if joint `j` is `i` or one of its ancestors (i.e. joint `j` moves link `i`).
    pub fn supports(&self, j: usize, i: usize) -> bool {
        let mut k = i;
        while k != NO_PARENT && k < N {
            if k == j {
                return true;
            }
            k = self.bodies[k].parent;
        }
        false
    }

    /// Fixed transform from the parent's *joint* frame (or the base) to joint frame `i` at
    /// `q_i = 0`, the constant angle offset included: `J_i(q) = J_p(i) * placement * RotZ(q_i)`.
    /// This is what a Pinocchio `addJoint(parent, JointModelRZ(), placement)` takes.
    pub fn joint_placement(&self, i: usize) -> Option<Pose> {
        self.bodies.get(i).map(|b| Pose {
            rotation: rot_mul_z(&b.rot_tree, b.offset),
            translation: b.pos_tree,
        })
    }

    /// Mass properties of link `i` expressed in its *joint* frame (centre of mass and inertia
    /// about it); equal to the spec's except for standard-DH joints.
    pub fn joint_frame_inertia(&self, i: usize) -> Option<LinkInertia> {
        self.bodies.get(i).map(|b| {
            let c = b.com;
            let ic =
                b.inertia_o - b.mass * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
            LinkInertia::new(b.mass, c, 0.5 * (ic + ic.transpose()))
        })
    }

    /// Fixed pose of link frame `i` relative to its own joint frame (identity for modified DH
    /// and explicit transforms).
    pub fn link_in_joint(&self, i: usize) -> Option<Isometry3<f64>> {
        self.bodies.get(i).map(|b| {
            let rot = nalgebra::Rotation3::from_matrix_unchecked(b.link_rot);
            Isometry3::from_parts(
                Translation3::from(b.link_pos),
                UnitQuaternion::from_rotation_matrix(&rot),
            )
        })
    }
}

fn check_finite(i: usize, s: &JointSpec, field: &'static str, v: f64) -> Result<(), ChainError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(err(i, s, field, ChainErrorKind::NotFinite))
    }
}

fn err(i: usize, s: &JointSpec, field: &'static str, kind: ChainErrorKind) -> ChainError {
    ChainError {
        joint: i,
        name: s.name.clone(),
        field,
        kind,
    }
}

fn validate(i: usize, s: &JointSpec) -> Result<(), ChainError> {
    if let Some(p) = s.parent {
        if p >= i {
            return Err(err(i, s, "parent", ChainErrorKind::BadParent(p)));
        }
    }
    match &s.placement {
        Placement::ModifiedDh(r) | Placement::StandardDh(r) => {
            check_finite(i, s, "placement.alpha", r.alpha)?;
            check_finite(i, s, "placement.a", r.a)?;
            check_finite(i, s, "placement.theta", r.theta)?;
            check_finite(i, s, "placement.d", r.d)?;
        }
        Placement::Transform(iso) => {
            if !is_finite_iso(iso) {
                return Err(err(i, s, "placement", ChainErrorKind::NotFinite));
            }
        }
    }
    check_finite(i, s, "offset", s.offset)?;
    check_finite(i, s, "armature", s.armature)?;
    if s.armature < 0.0 {
        return Err(err(
            i,
            s,
            "armature",
            ChainErrorKind::NegativeArmature(s.armature),
        ));
    }
    let li = &s.inertia;
    if li.mass.is_nan() {
        return Err(err(i, s, "mass", ChainErrorKind::NotFinite));
    }
    check_finite(i, s, "mass", li.mass)?;
    if li.mass < 0.0 {
        return Err(err(i, s, "mass", ChainErrorKind::NonPositiveMass(li.mass)));
    }
    if li.com.iter().any(|x| !x.is_finite()) {
        return Err(err(i, s, "com", ChainErrorKind::NotFinite));
    }
    if li.inertia.iter().any(|x| !x.is_finite()) {
        return Err(err(i, s, "inertia", ChainErrorKind::NotFinite));
    }
    if li.mass == 0.0 {
        let largest = li.inertia.amax();
        if largest != 0.0 {
            return Err(err(
                i,
                s,
                "inertia",
                ChainErrorKind::MasslessWithInertia(largest),
            ));
        }
        return check_limits(i, s);
    }
    let asym = (li.inertia - li.inertia.transpose()).amax();
    let scale = li.inertia.amax().max(f64::MIN_POSITIVE);
    if asym > 1e-12 * scale {
        return Err(err(
            i,
            s,
            "inertia",
            ChainErrorKind::InertiaNotSymmetric(asym),
        ));
    }
    let eig = li.inertia.symmetric_eigenvalues();
    let mut p = [eig[0], eig[1], eig[2]];
    p.sort_by(|a, b| a.total_cmp(b));
    if p[0] <= 0.0 {
        return Err(err(
            i,
            s,
            "inertia",
            ChainErrorKind::InertiaNotPositiveDefinite(p[0]),
        ));
    }
    if p[2] > (p[0] + p[1]) * (1.0 + 1e-12) {
        return Err(err(i, s, "inertia", ChainErrorKind::TriangleInequality(p)));
    }
    check_limits(i, s)
}

fn check_limits(i: usize, s: &JointSpec) -> Result<(), ChainError> {
    let l = &s.limits;
    if l.lower.is_nan() {
        return Err(err(i, s, "limits.lower", ChainErrorKind::NotFinite));
    }
    if l.upper.is_nan() {
        return Err(err(i, s, "limits.upper", ChainErrorKind::NotFinite));
    }
    if l.lower > l.upper {
        return Err(err(
            i,
            s,
            "limits",
            ChainErrorKind::LimitsReversed {
                lower: l.lower,
                upper: l.upper,
            },
        ));
    }
    if l.max_torque.is_nan() {
        return Err(err(i, s, "limits.max_torque", ChainErrorKind::NotFinite));
    }
    if l.max_torque <= 0.0 {
        return Err(err(
            i,
            s,
            "limits.max_torque",
            ChainErrorKind::NonPositiveMaxTorque(l.max_torque),
        ));
    }
    Ok(())
}
