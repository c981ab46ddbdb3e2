//! Exact derivatives of the leg: the Jacobians of the state derivative `dx/dt = f(x, u)` and
//! of the Real outputs `y = g(x, u)` with respect to every continuous state and every Real
//! input, `A = df/dx`, `B = df/du`, `C = dg/dx`, `D = dg/du` ([`LegModel::jacobians`]), and
//! their products with seed vectors ([`LegModel::directional_derivative`]).
//!
//! **Method.** `A` and `B` ([`LegModel::state_jacobians`], the `analytic` submodule): the
//! analytic derivatives of the rigid body's inverse dynamics ([`limb::rnea_derivatives`],
//! Carpentier and Mansard 2018) at the forward-dynamics solution,
//! `d qdd = M^-1 (d tau + d w + sum J^T d f - d ID)`, with every other term's exact
//! derivative chained in: closed form where the term is affine (the human torques, the ALAS
//! torque, the joint springs and dampers, a broken joint's residual damping, the external
//! force), dual numbers over only the tangents a term needs elsewhere (the SEBS and EAPB
//! bands over the joint angles and their two states; a wall in contact over its joint and
//! the effective inertia `1 / (M^-1)_ii`, whose pose derivative is the kinetic energy's,
//! [`limb::rnea_derivatives::mass_quadratic_gradient`]; the device states' rates over the
//! states and the commands). `C` and `D` (in [`LegModel::jacobians`]) and the directional
//! derivatives: forward-mode automatic differentiation, the outputs written once more here
//! in a generic scalar ([`limb::dual::Real`]) on limb's generic kinematics and dynamics
//! ([`limb::derivatives`]) and evaluated in [`limb::dual::Dual`] numbers seeded with the
//! states and inputs; the same route gives `A` and `B` too
//! ([`LegModel::state_jacobians_ad`]), which the tests hold the analytic ones to (1e-12 of
//! each row's scale). Both are exact to rounding: nothing is differenced. Every term of the
//! model contributes its own derivative: the rigid body with its armature, the joint
//! springs and dampers, the walls (their stiffness, and their damping through the
//! derivative of the effective inertia with the pose,
//! [`limb::derivatives::effective_inertia_at`] on this route), a broken joint's residual
//! damping, the SEBS band (path, clamp, SMA force of the wire's phase fraction or of the
//! lag), the EAPB band, the ALAS, SEBS and EAP lags and the external force. The `f64` step
//! is untouched: these functions are called only by a master that asks for derivatives.
//!
//! **Kinks.** Where the model switches branch the derivative is one-sided, that of the branch
//! the `f64` code takes at the state given:
//! * a wall at its limit (`q = q_upper` exactly, penetration zero): the inside, zero wall
//!   torque and zero derivative; just beyond it, the wall's `-K x - B qd`;
//! * a wall's clip (the wall never pulls, `-K x - B qd` clipped at 0): at the clip point itself
//!   the unclipped side, `-K dx - B dqd - qd dB`; beyond it zero;
//! * the SEBS extension `clamp((L - L_rest) / (L_full - L_rest), 0, 1)` and the EAPB tension
//!   `max(0, ...)`: at the ends the taut interior's slope;
//! * a lag whose time constant switches between rising and falling at `sat(u) = y`: the
//!   falling one; the saturation of a command at its ends: the interior's slope;
//! * the SMA wire ([`limb::SmaWire`]'s `_ad` functions): at `As`, `Ms` and where a branch meets
//!   the history's fraction, the untransformed side.
//!
//! The states are [`crate::model::State`]'s 19 in order ([`STATE_NAMES`]); the inputs the 17
//! Real inputs ([`INPUT_NAMES`]); the outputs the Real outputs that vary with the state or
//! the inputs ([`output_names`], the FMU's variable names; the others, parameters and
//! break times, have zero derivatives). The integer input `f_ext_link` chooses the link the
//! external force acts on and is held.
// The matrix loops index states, outputs and tangents together.
#![allow(clippy::needless_range_loop)]
use super::{Inputs, LegModel, State, I_ALAS, I_EAP, I_SEBS, N, S};
use crate::devices::{SHANK, THIGH};
use limb::derivatives::{self as ad, dot, norm, scale, sub, Force, Poses, M3, V3};
use limb::dual::{Dual, Real};
use nalgebra::{SMatrix, Vector3};

/// Number of Real inputs: `tau_human` (8), `band_force_command`, `alas_command`,
/// `eapb_voltage`, `f_ext` (3), `f_ext_point` (3).
pub const NU: usize = 17;

/// Number of differentiated Real outputs ([`output_names`]).
pub const NY: usize = 193;

/// The states in [`State`] order, by their FMU variable names.
pub const STATE_NAMES: [&str; S] = [
    "q[1]",
    "q[2]",
    "q[3]",
    "q[4]",
    "q[5]",
    "q[6]",
    "q[7]",
    "q[8]",
    "qd[1]",
    "qd[2]",
    "qd[3]",
    "qd[4]",
    "qd[5]",
    "qd[6]",
    "qd[7]",
    "qd[8]",
    "sebs_actuator_state",
    "alas_torque",
    "eapb_electrostatic_force",
];

/// The Real inputs in the order of the columns of `B` and `D`, by their FMU variable names.
pub const INPUT_NAMES: [&str; NU] = [
    "tau_human[1]",
    "tau_human[2]",
    "tau_human[3]",
    "tau_human[4]",
    "tau_human[5]",
    "tau_human[6]",
    "tau_human[7]",
    "tau_human[8]",
    "band_force_command",
    "alas_command",
    "eapb_voltage",
    "f_ext[1]",
    "f_ext[2]",
    "f_ext[3]",
    "f_ext_point[1]",
    "f_ext_point[2]",
    "f_ext_point[3]",
];

/// The output groups in the order of the rows of `C` and `D`: name, rows, columns (1 for a
/// vector, 0 for a scalar). The derivative outputs `der(qd[i])`, `der(sebs_actuator_state)`,
/// `der(alas_torque)`, `der(eapb_electrostatic_force)` are rows of `A` and `B`.
const OUTPUT_GROUPS: [(&str, usize, usize); 46] = [
    ("q", N, 1),
    ("qd", N, 1),
    ("tau_device", N, 1),
    ("tau_passive", N, 1),
    ("tau_wall", N, 1),
    ("tau_wall_elastic", N, 1),
    ("tau_ext", N, 1),
    ("origin", N, 3),
    ("orientation", N, 4),
    ("band_length", 1, 0),
    ("band_extension", 1, 0),
    ("band_force", 1, 0),
    ("sma_force", 1, 0),
    ("sma_temperature", 1, 0),
    ("sma_martensite_fraction", 1, 0),
    ("sma_heating_power", 1, 0),
    ("sebs_actuator_state", 1, 0),
    ("alas_torque", 1, 0),
    ("eapb_force", 1, 0),
    ("eapb_electrostatic_force", 1, 0),
    ("sebs_foot", 3, 1),
    ("sebs_thigh", 3, 1),
    ("sebs_shank", 3, 1),
    ("eapb_thigh", 3, 1),
    ("eapb_shank", 3, 1),
    ("f_ext_position", 3, 1),
    ("E_kin", 1, 0),
    ("E_pot", 1, 0),
    ("sebs_waist_anchor_force", 3, 1),
    ("sebs_waist_anchor_force_magnitude", 1, 0),
    ("sebs_thigh_guide_force", 3, 1),
    ("sebs_thigh_guide_force_magnitude", 1, 0),
    ("sebs_shank_guide_force", 3, 1),
    ("sebs_shank_guide_force_magnitude", 1, 0),
    ("sebs_foot_anchor_force", 3, 1),
    ("sebs_foot_anchor_force_magnitude", 1, 0),
    ("eapb_thigh_anchor_force", 3, 1),
    ("eapb_thigh_anchor_force_magnitude", 1, 0),
    ("eapb_shank_anchor_force", 3, 1),
    ("eapb_shank_anchor_force_magnitude", 1, 0),
    ("alas_shank_cuff", 2, 3),
    ("alas_shank_cuff_force", 2, 3),
    ("alas_shank_cuff_force_magnitude", 1, 0),
    ("alas_foot_cuff", 2, 3),
    ("alas_foot_cuff_force", 2, 3),
    ("alas_foot_cuff_force_magnitude", 1, 0),
];

/// The FMU variable names of the rows of `C` and `D` (`q[1]`, ..., `origin[1,1]`, ...,
/// `E_pot`).
pub fn output_names() -> Vec<String> {
    let mut names = Vec::with_capacity(NY);
    for &(name, rows, cols) in &OUTPUT_GROUPS {
        for i in 1..=rows {
            match cols {
                0 => names.push(name.to_string()),
                1 => names.push(format!("{name}[{i}]")),
                _ => (1..=cols).for_each(|k| names.push(format!("{name}[{i},{k}]"))),
            }
        }
    }
    names
}

/// The Jacobians of the leg at one state and input: `A = df/dx`, `B = df/du`, `C = dy/dx`,
/// `D = dy/du` (rows: [`STATE_NAMES`]'s derivatives and [`output_names`]; columns:
/// [`STATE_NAMES`] and [`INPUT_NAMES`]).
#[derive(Clone, Debug)]
pub struct Jacobians {
    /// `d(dx/dt)/dx`.
    pub a: SMatrix<f64, S, S>,
    /// `d(dx/dt)/du`.
    pub b: SMatrix<f64, S, NU>,
    /// `dy/dx`.
    pub c: SMatrix<f64, NY, S>,
    /// `dy/du`.
    pub d: SMatrix<f64, NY, NU>,
}

/// The linearisation of the state derivatives alone, `A = df/dx` and `B = df/du`
/// ([`LegModel::state_jacobians`]).
#[derive(Clone, Debug)]
pub struct StateJacobians {
    /// `d(dx/dt)/dx`.
    pub a: SMatrix<f64, S, S>,
    /// `d(dx/dt)/du`.
    pub b: SMatrix<f64, S, NU>,
}

/// The Real inputs of `u` in [`INPUT_NAMES`] order.
pub fn input_vector(u: &Inputs) -> [f64; NU] {
    let mut v = [0.0; NU];
    v[..N].copy_from_slice(u.tau_human.as_slice());
    v[N] = u.band_cmd;
    v[N + 1] = u.alas_cmd;
    v[N + 2] = u.eapb_v;
    v[N + 3..N + 6].copy_from_slice(u.f_ext.as_slice());
    v[N + 6..N + 9].copy_from_slice(u.f_ext_point.as_slice());
    v
}

/// Tangents per pass of [`LegModel::jacobians`]: the 36 states and inputs in three passes.
const K: usize = 12;

/// What a pass computes.
#[derive(Clone, Copy, PartialEq)]
enum Want {
    /// The state derivatives only.
    Derivative,
    /// The outputs only (the state derivatives' accelerations left at zero).
    Outputs,
    /// Both.
    All,
}

/// The unit vector along `d` and its length (zero for a zero `d`).
#[inline]
fn unit<T: Real>(d: &V3<T>) -> (T, V3<T>) {
    let n = norm(d);
    if n.re() > 0.0 {
        (n, scale(d, T::cst(1.0) / n))
    } else {
        (n, [T::zero(); 3])
    }
}

/// The length of `v`, as [`norm`], with the derivative zero where `v` is zero (the kink of
/// a force's magnitude at no force: the side of the zero force, which a slack band or an idle
/// ALAS holds over an interval).
#[inline]
fn magnitude<T: Real>(v: &V3<T>) -> T {
    if dot(v, v).re() > 0.0 {
        norm(v)
    } else {
        T::zero()
    }
}

/// Column `k` of a rotation matrix.
#[inline]
fn column<T: Real>(r: &M3<T>, k: usize) -> V3<T> {
    [r[0][k], r[1][k], r[2][k]]
}

/// A unit vector perpendicular to the unit axis `z` (`devices::perpendicular`): `x` with its
/// component along `z` removed, or `y` so treated where `x` is (nearly) parallel to `z`; the
/// branch chosen on the real parts.
fn perpendicular<T: Real>(z: &V3<T>, x: &V3<T>, y: &V3<T>) -> V3<T> {
    let e = sub(x, &scale(z, dot(z, x)));
    let n = norm(&e);
    if n.re() > 1e-6 {
        scale(&e, T::cst(1.0) / n)
    } else {
        let e = sub(y, &scale(z, dot(z, y)));
        scale(&e, T::cst(1.0) / norm(&e))
    }
}

/// The unit quaternion `(w, i, j, k)` of a rotation matrix by nalgebra's
/// `UnitQuaternion::from_rotation_matrix` (the branch on the trace and the diagonal chosen
/// on the real parts), which the FMU's `orientation` outputs use.
fn quaternion<T: Real>(r: &M3<T>) -> [T; 4] {
    let (r00, r11, r22) = (r[0][0], r[1][1], r[2][2]);
    let tr = r00 + r11 + r22;
    if tr.re() > 0.0 {
        let d = (tr + 1.0).sqrt() * 2.0;
        [
            d * 0.25,
            (r[2][1] - r[1][2]) / d,
            (r[0][2] - r[2][0]) / d,
            (r[1][0] - r[0][1]) / d,
        ]
    } else if r00.re() > r11.re() && r00.re() > r22.re() {
        let d = ((r00 - r11 - r22) + 1.0).sqrt() * 2.0;
        [
            (r[2][1] - r[1][2]) / d,
            d * 0.25,
            (r[0][1] + r[1][0]) / d,
            (r[0][2] + r[2][0]) / d,
        ]
    } else if r11.re() > r22.re() {
        let d = ((r11 - r00 - r22) + 1.0).sqrt() * 2.0;
        [
            (r[0][2] - r[2][0]) / d,
            (r[0][1] + r[1][0]) / d,
            d * 0.25,
            (r[1][2] + r[2][1]) / d,
        ]
    } else {
        let d = ((r22 - r00 - r11) + 1.0).sqrt() * 2.0;
        [
            (r[1][0] - r[0][1]) / d,
            (r[0][2] + r[2][0]) / d,
            (r[1][2] + r[2][1]) / d,
            d * 0.25,
        ]
    }
}

/// The SEBS and EAPB bands at their anchor points ([`LegModel::bands`]).
pub(crate) struct Bands<T> {
    /// The SMA's force (N).
    pub f_sma: T,
    /// The unit vector from the waist anchor to the thigh guide.
    pub u1: V3<T>,
    /// The band's path length (m).
    pub length: T,
    /// The clamped extension (1).
    pub extension: T,
    /// The band force (N).
    pub band_force: T,
    /// The forces on the thigh guide, the shank guide and the foot anchor (N).
    pub thigh_vector: V3<T>,
    /// See `thigh_vector`.
    pub shank_vector: V3<T>,
    /// See `thigh_vector`.
    pub foot_vector: V3<T>,
    /// The EAPB tension (N).
    pub tension: T,
    /// The EAPB force on its shank anchor (N).
    pub eap_vector: V3<T>,
}

/// Wall `w`'s elastic torque and its torque (`None` where the clip leaves it at zero) at
/// `q`, `qd`, damped against `inertia()` (`JointWall::torque`); `None` inside the limits.
/// The branches are taken on the real parts (the kinks of the module docs).
pub(crate) fn wall_torque<T: Real>(
    w: &limb::JointWall,
    q: T,
    qd: T,
    inertia: impl FnOnce() -> T,
) -> Option<(T, Option<T>)> {
    let (lower, upper) = w.limits();
    let pen = if q.re() > upper {
        q - upper
    } else if q.re() < lower {
        q - lower
    } else {
        return None;
    };
    let elastic = -pen * w.stiffness;
    let inertia = inertia();
    let damping = if inertia.re() > 0.0 {
        (inertia * w.stiffness).sqrt() * (2.0 * w.damping_ratio)
    } else {
        T::cst(0.0)
    };
    let t = elastic - damping * qd;
    let pushes = if pen.re() > 0.0 {
        t.re() <= 0.0
    } else {
        t.re() >= 0.0
    };
    Some((elastic, pushes.then_some(t)))
}

impl LegModel {
    /// The SEBS band (`Sebs::line`) and the EAPB band (`Eapb::line`) in any [`Real`], at the
    /// wire state (or lag force) `x_sebs`, the EAP force `x_eap` and the anchor points (base
    /// frame) `[thigh guide, shank guide, foot anchor, EAPB thigh, EAPB shank]`.
    pub(crate) fn bands<T: Real>(&self, x_sebs: T, x_eap: T, points: [V3<T>; 5]) -> Bands<T> {
        let c = |v: f64| T::cst(v);
        let [thigh, shank, foot, e_thigh, e_shank] = points;
        let sebs = &self.p.sebs;
        let f_sma = match &sebs.wire {
            Some(w) => w.force_ad(x_sebs, &self.sma),
            None => x_sebs,
        };
        let (l1, u1) = unit(&sub(&thigh, &ad::v3(&sebs.waist)));
        let (l2, u2) = unit(&sub(&shank, &thigh));
        let (l3, u3) = unit(&sub(&foot, &shank));
        let length = l1 + l2 + l3;
        let e = (length - sebs.rest_length) / (sebs.full_length - sebs.rest_length);
        let extension = if e.re() < 0.0 {
            c(0.0)
        } else if e.re() > 1.0 {
            c(1.0)
        } else {
            e
        };
        let band_force = f_sma * extension;
        let eapb = &self.p.eapb;
        let ev = sub(&e_shank, &e_thigh);
        let e_length = norm(&ev);
        let pull = (e_length - eapb.rest_length) * eapb.stiffness - x_eap;
        let tension = if pull.re() < 0.0 { c(0.0) } else { pull };
        let eap_vector = if e_length.re() > 0.0 {
            scale(&ev, -tension / e_length)
        } else {
            [T::zero(); 3]
        };
        Bands {
            f_sma,
            u1,
            length,
            extension,
            band_force,
            thigh_vector: scale(&sub(&u2, &u1), band_force),
            shank_vector: scale(&sub(&u3, &u2), band_force),
            foot_vector: scale(&u3, -band_force),
            tension,
            eap_vector,
        }
    }

    /// The rates of the device states `[sebs_actuator_state, alas_torque,
    /// eapb_electrostatic_force]` at those states and the commands `[band_force_command,
    /// alas_command, eapb_voltage]`, in any [`Real`]: the SMA wire's temperature rate (or the
    /// SEBS lag), the ALAS lag on the torque magnitude (`Alas::rate`) and the EAP lag.
    pub(crate) fn device_rates<T: Real>(&self, x: [T; 3], cmd: [T; 3]) -> Result<[T; 3], String> {
        let [x_sebs, x_alas, x_eap] = x;
        let [band_cmd, alas_cmd, volts] = cmd;
        let sebs = &self.p.sebs;
        let sebs_rate = match &sebs.wire {
            Some(w) => w
                .temperature_rate_ad(x_sebs, &self.sma, band_cmd)
                .ok_or("SMA wire temperature rate not finite")?,
            None => sebs.sma.derivative_at_ad(band_cmd, x_sebs),
        };
        let lag = &self.p.alas.lag;
        let target = lag.target_ad(alas_cmd);
        let alas_rate = if target.re() < 0.0 || (target.re() == 0.0 && x_alas.re() < 0.0) {
            -lag.derivative_at_ad(-target, -x_alas)
        } else {
            lag.derivative_at_ad(target, x_alas)
        };
        Ok([
            sebs_rate,
            alas_rate,
            self.p.eapb.eap.derivative_at_ad(volts, x_eap),
        ])
    }

    /// `f(x, u)` and (with `Want::All`) `y(x, u)` in any [`Real`]: the same equations as
    /// [`LegModel::derivative`] and the FMU's outputs, at state `x`, Real inputs `u`
    /// ([`INPUT_NAMES`] order) and the external force's link `link`, the walls and the SMA
    /// history as they are.
    fn evaluate<T: Real>(
        &self,
        x: &[T; S],
        u: &[T; NU],
        link: Option<usize>,
        want: Want,
        y: &mut [T; NY],
    ) -> Result<[T; S], String> {
        let p = &self.p;
        let c = |v: f64| T::cst(v);
        let q: [T; N] = core::array::from_fn(|i| x[i]);
        let qd: [T; N] = core::array::from_fn(|i| x[N + i]);
        let poses: Poses<T, N> = ad::kinematics(&self.chain, &q);
        let at = |l: usize, pt: &V3<T>| poses.point(l, pt).unwrap_or([T::zero(); 3]);
        let thigh = at(THIGH, &ad::v3(&p.sebs.thigh_guide));
        let shank = at(SHANK, &ad::v3(&p.sebs.shank_guide));
        let foot = at(p.sebs.foot_link, &ad::v3(&p.sebs.foot_anchor));
        let e_thigh = at(p.eapb.thigh_link, &ad::v3(&p.eapb.thigh_anchor));
        let e_shank = at(p.eapb.shank_link, &ad::v3(&p.eapb.shank_anchor));
        let Bands {
            f_sma,
            u1,
            length,
            extension,
            band_force,
            thigh_vector,
            shank_vector,
            foot_vector,
            tension,
            eap_vector,
        } = self.bands(x[I_SEBS], x[I_EAP], [thigh, shank, foot, e_thigh, e_shank]);
        let (sebs, eapb) = (&p.sebs, &p.eapb);
        // External force.
        let f_ext: V3<T> = [u[N + 3], u[N + 4], u[N + 5]];
        let f_point: V3<T> = [u[N + 6], u[N + 7], u[N + 8]];
        let ext_point = match link {
            Some(l) => at(l, &f_point),
            None => [T::zero(); 3],
        };
        // Joint-space torques (`Rhs::loads`).
        let mut passive = [T::zero(); N];
        let mut residual = [T::zero(); N];
        let mut tau = [T::zero(); N];
        for i in 0..N {
            passive[i] = -(q[i] - p.q_relaxed[i]) * p.stiffness[i] - qd[i] * p.damping[i];
            if p.limits_enabled && self.walls[i].is_broken() {
                residual[i] = -qd[i] * self.walls[i].broken_damping;
            }
            tau[i] = u[i] + passive[i] + residual[i];
        }
        tau[p.alas.joint] += x[I_ALAS];
        let device_forces = [
            (sebs.foot_link, ad::v3(&sebs.foot_anchor), foot_vector),
            (SHANK, ad::v3(&sebs.shank_guide), shank_vector),
            (THIGH, ad::v3(&sebs.thigh_guide), thigh_vector),
            (eapb.shank_link, ad::v3(&eapb.shank_anchor), eap_vector),
            (
                eapb.thigh_link,
                ad::v3(&eapb.thigh_anchor),
                scale(&eap_vector, c(-1.0)),
            ),
        ];
        let mut forces = [Force {
            link: 0,
            point: [T::zero(); 3],
            force: [T::zero(); 3],
        }; 6];
        for (f, (l, pt, v)) in forces.iter_mut().zip(device_forces) {
            *f = Force {
                link: l,
                point: pt,
                force: v,
            };
        }
        let count = if let Some(l) = link {
            forces[5] = Force {
                link: l,
                point: f_point,
                force: f_ext,
            };
            6
        } else {
            5
        };
        // Walls (`Rhs::wall_torques`, `JointWall::torque`), damped against the effective
        // inertia at the pose, formed once `M` is factorised.
        let mut elastic = [T::zero(); N];
        let mut walls = |l: &[[f64; N]; N]| {
            let mut wall = [T::zero(); N];
            if !p.limits_enabled {
                return wall;
            }
            for i in 0..N {
                let inertia = || ad::effective_inertia_at(&self.chain, &poses, l, i);
                if let Some((e, t)) = wall_torque(&self.walls[i], q[i], qd[i], inertia) {
                    elastic[i] = e;
                    if let Some(t) = t {
                        wall[i] = t;
                    }
                }
            }
            wall
        };
        let not_pd = "mass matrix not positive-definite";
        let mut dx = [T::zero(); S];
        let wall = if want == Want::Outputs {
            // The outputs need the walls (and so the factor of M) but not the accelerations.
            walls(&ad::mass_cholesky(&self.chain, &poses).ok_or(not_pd)?)
        } else {
            let (qdd, wall) = ad::forward_dynamics_at(
                &self.chain,
                &poses,
                &qd,
                &tau,
                &forces[..count],
                &p.gravity,
                walls,
            )
            .ok_or(not_pd)?;
            dx[N..2 * N].copy_from_slice(&qdd);
            wall
        };
        dx[..N].copy_from_slice(&qd);
        let (band_cmd, alas_cmd, volts) = (u[N], u[N + 1], u[N + 2]);
        let rates = self.device_rates(
            [x[I_SEBS], x[I_ALAS], x[I_EAP]],
            [band_cmd, alas_cmd, volts],
        )?;
        dx[I_SEBS..].copy_from_slice(&rates);
        if want == Want::Derivative {
            return Ok(dx);
        }

        // Outputs, in `OUTPUT_GROUPS` order.
        let mut device = [T::zero(); N];
        device[p.alas.joint] = x[I_ALAS];
        for f in &forces[..5] {
            let xf = at(f.link, &f.point);
            ad::add_force_torques(&self.chain, &poses, f.link, &xf, &f.force, &mut device);
        }
        let mut ext = [T::zero(); N];
        if let Some(l) = link {
            ad::add_force_torques(&self.chain, &poses, l, &ext_point, &f_ext, &mut ext);
        }
        let mut k = 0;
        let mut put = |v: T| {
            y[k] = v;
            k += 1;
        };
        q.iter().for_each(|&v| put(v));
        qd.iter().for_each(|&v| put(v));
        device.iter().for_each(|&v| put(v));
        passive.iter().for_each(|&v| put(v));
        (0..N).for_each(|i| put(wall[i] + residual[i]));
        elastic.iter().for_each(|&v| put(v));
        ext.iter().for_each(|&v| put(v));
        poses.joint_pos.iter().flatten().for_each(|&v| put(v));
        for r in &poses.link_rot {
            quaternion(r).iter().for_each(|&v| put(v));
        }
        put(length);
        put(extension);
        put(band_force);
        put(f_sma);
        let (temperature, fraction, power) = match &sebs.wire {
            Some(w) => (
                x[I_SEBS],
                w.martensite_fraction_ad(x[I_SEBS], &self.sma),
                w.heating_power_ad(x[I_SEBS], &self.sma, band_cmd),
            ),
            None => {
                let max = sebs.sma.limits().1;
                let xi = if max > 0.0 {
                    c(1.0) - x[I_SEBS] / max
                } else {
                    c(1.0)
                };
                // The temperature output is then the parameter `sebs.ambient_temperature`:
                // constant, its derivative zero (its value is not needed here).
                (c(0.0), xi, c(0.0))
            }
        };
        put(temperature);
        put(fraction);
        put(power);
        put(x[I_SEBS]);
        put(x[I_ALAS]);
        put(tension);
        put(x[I_EAP]);
        for v in [foot, thigh, shank, e_thigh, e_shank, ext_point] {
            v.iter().for_each(|&e| put(e));
        }
        // E_kin = 1/2 qd^T M qd (with the armature), E_pot (`LegModel::energies_at_poses`).
        // (M qd: the inverse dynamics at zero speed and gravity with accelerations qd.)
        let zero = [T::zero(); N];
        let m_qd = ad::inverse_dynamics(&self.chain, &poses, &zero, &qd, &[], &Vector3::zeros())
            .ok_or("a force names a link beyond the chain")?;
        let mut e_kin = T::zero();
        for i in 0..N {
            e_kin += m_qd[i] * qd[i] * 0.5;
        }
        let mut e_pot = T::zero();
        for (i, (mass, com)) in p.mass_com.iter().enumerate() {
            e_pot -= dot(&at(i, &ad::v3(com)), &ad::v3(&p.gravity)) * *mass;
        }
        for i in 0..N {
            let d = q[i] - p.q_relaxed[i];
            e_pot += d * d * (0.5 * p.stiffness[i]);
            if p.limits_enabled {
                // elastic = -K x: 1/2 K x^2 = elastic^2 / (2 K).
                let w = &self.walls[i];
                if w.stiffness > 0.0 {
                    e_pot += elastic[i] * elastic[i] * (0.5 / w.stiffness);
                }
            }
        }
        if eapb.stiffness > 0.0 {
            let stretch = tension / eapb.stiffness;
            e_pot += stretch * stretch * (0.5 * eapb.stiffness);
        }
        put(e_kin);
        put(e_pot);
        // The forces between the device and the leg (`LegModel::interface`): the SEBS's
        // waist anchor (pulled towards the thigh guide), guides and foot anchor, the EAPB's
        // two anchors, then the ALAS cuffs (`Alas::cuffs`), each two pads carrying the ALAS
        // torque as a couple.
        for f in [
            scale(&u1, band_force),
            thigh_vector,
            shank_vector,
            foot_vector,
            scale(&eap_vector, c(-1.0)),
            eap_vector,
        ] {
            f.iter().for_each(|&e| put(e));
            put(magnitude(&f));
        }
        let alas = &p.alas;
        let j = alas.joint;
        let z = column(&poses.joint_rot[j], 2);
        let centre = poses.joint_pos[j];
        let identity = [
            [c(1.0), c(0.0), c(0.0)],
            [c(0.0), c(1.0), c(0.0)],
            [c(0.0), c(0.0), c(1.0)],
        ];
        let parent_rot = match self.chain.parent(j).flatten() {
            Some(l) => poses.link_rot[l],
            None => identity,
        };
        let pad_force = x[I_ALAS] / alas.lever_arm;
        for (r, sign) in [(parent_rot, -1.0), (poses.link_rot[j], 1.0)] {
            let e = perpendicular(&z, &column(&r, 0), &column(&r, 1));
            let f = scale(&ad::cross(&z, &e), pad_force * sign);
            let half = scale(&e, c(0.5 * alas.lever_arm));
            for pt in [ad::add(&centre, &half), sub(&centre, &half)] {
                pt.iter().for_each(|&e| put(e));
            }
            for v in [f, scale(&f, c(-1.0))] {
                v.iter().for_each(|&e| put(e));
            }
            put(magnitude(&f));
        }
        debug_assert_eq!(k, NY);
        Ok(dx)
    }

    /// One forward-mode pass seeded with the states and inputs `first..first + K` (columns of
    /// `[A B]` and `[C D]`), written into `jac`.
    fn pass(
        &self,
        u: &Inputs,
        first: usize,
        want: Want,
        jac: &mut Jacobians,
    ) -> Result<(), String> {
        let (x, uv) = (self.x, input_vector(u));
        let seed = |v: f64, col: usize| {
            let mut d = Dual::<K>::constant(v);
            if (first..first + K).contains(&col) {
                d.eps[col - first] = 1.0;
            }
            d
        };
        let xs: [Dual<K>; S] = core::array::from_fn(|i| seed(x[i], i));
        let us: [Dual<K>; NU] = core::array::from_fn(|i| seed(uv[i], S + i));
        let mut y = [Dual::<K>::constant(0.0); NY];
        let dx = self.evaluate(&xs, &us, u.f_ext_link, want, &mut y)?;
        let (states, outputs) = (want != Want::Outputs, want != Want::Derivative);
        for t in 0..K {
            let col = first + t;
            if col < S {
                if states {
                    for r in 0..S {
                        jac.a[(r, col)] = dx[r].eps[t];
                    }
                }
                if outputs {
                    for r in 0..NY {
                        jac.c[(r, col)] = y[r].eps[t];
                    }
                }
            } else if col < S + NU {
                if states {
                    for r in 0..S {
                        jac.b[(r, col - S)] = dx[r].eps[t];
                    }
                }
                if outputs {
                    for r in 0..NY {
                        jac.d[(r, col - S)] = y[r].eps[t];
                    }
                }
            }
        }
        Ok(())
    }

    /// The passes over all states and inputs, 12 at a time, into `jac`.
    fn passes(&self, u: &Inputs, want: Want, jac: &mut Jacobians) -> Result<(), String> {
        for first in (0..S + NU).step_by(K) {
            self.pass(u, first, want, jac)
                .map_err(|e| format!("derivatives: {e}"))?;
        }
        Ok(())
    }

    /// The exact Jacobians `A`, `B`, `C`, `D` at the current state with the inputs `u`: `A`
    /// and `B` by [`LegModel::state_jacobians`], `C` and `D` by three forward-mode passes of
    /// 12 tangents through the outputs; `Err` where the right-hand side fails (a mass matrix
    /// not positive-definite, a non-finite SMA rate).
    pub fn jacobians(&self, u: &Inputs) -> Result<Box<Jacobians>, String> {
        let s = self.state_jacobians(u)?;
        let mut jac = Box::new(Jacobians {
            a: s.a,
            b: s.b,
            c: SMatrix::zeros(),
            d: SMatrix::zeros(),
        });
        self.passes(u, Want::Outputs, &mut jac)?;
        Ok(jac)
    }

    /// `A` and `B` by forward-mode AD alone: three passes of 12 tangents through the whole
    /// right-hand side. The same derivatives as [`LegModel::state_jacobians`] by another
    /// route, which the tests hold the analytic one to.
    pub fn state_jacobians_ad(&self, u: &Inputs) -> Result<StateJacobians, String> {
        let mut jac = Box::new(Jacobians {
            a: SMatrix::zeros(),
            b: SMatrix::zeros(),
            c: SMatrix::zeros(),
            d: SMatrix::zeros(),
        });
        self.passes(u, Want::Derivative, &mut jac)?;
        Ok(StateJacobians { a: jac.a, b: jac.b })
    }

    /// The directional derivative at the current state with the inputs `u`: `(A dx + B du,
    /// C dx + D du)` for the seeds `dx` (states) and `du` (Real inputs, [`INPUT_NAMES`]
    /// order), in one forward-mode pass with one tangent.
    pub fn directional_derivative(
        &self,
        u: &Inputs,
        dx: &State,
        du: &[f64; NU],
    ) -> Result<(State, [f64; NY]), String> {
        let (x, uv) = (self.x, input_vector(u));
        let xs: [Dual<1>; S] = core::array::from_fn(|i| Dual {
            re: x[i],
            eps: [dx[i]],
        });
        let us: [Dual<1>; NU] = core::array::from_fn(|i| Dual {
            re: uv[i],
            eps: [du[i]],
        });
        let mut y = [Dual::<1>::constant(0.0); NY];
        let f = self
            .evaluate(&xs, &us, u.f_ext_link, Want::All, &mut y)
            .map_err(|e| format!("derivatives: {e}"))?;
        Ok((
            State::from_fn(|i, _| f[i].eps[0]),
            core::array::from_fn(|i| y[i].eps[0]),
        ))
    }

    /// `f(x, u)` and `y(x, u)` at the current state evaluated by the derivative code in `f64`
    /// (what [`LegModel::jacobians`] differentiates; tests compare it with the step's).
    pub fn evaluate_f64(&self, u: &Inputs) -> Result<(State, [f64; NY]), String> {
        let x: [f64; S] = core::array::from_fn(|i| self.x[i]);
        let mut y = [0.0; NY];
        let f = self.evaluate(&x, &input_vector(u), u.f_ext_link, Want::All, &mut y)?;
        Ok((State::from_column_slice(&f), y))
    }
}

mod analytic;
#[cfg(test)]
mod tests;
