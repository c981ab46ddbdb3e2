//! Rigid-body dynamics of a chain: the equation of motion (1) of the paper,
//!
//! ```text
//! tau + tau_ext = M(q) qdd + C(q, qd) qd + g(q)
//! ```
//!
//! * [`rnea`]: recursive Newton–Euler inverse dynamics `tau = M qdd + C qd + g` (Craig ch. 6;
//!   Luh, Walker, Paul 1980), outward pass in joint frames
//!   `w_i = R^T w_p + qd_i z`, `dw_i = R^T dw_p + qdd_i z + (R^T w_p) x qd_i z`,
//!   `a_i = R^T (a_p + dw_p x p_i + w_p x (w_p x p_i))` with `a_base = -gravity`,
//!   `f_i = m_i a_i + dw_i x h_i + w_i x (w_i x h_i)`,
//!   `n_i = I_i dw_i + w_i x I_i w_i + h_i x a_i` (`h = m c`, `I` about the joint origin),
//!   inward pass `tau_i = n_i . z`, `f_p += R f_i`, `n_p += R n_i + p_i x R f_i`;
//! * [`crba`]: composite rigid body algorithm for `M(q)` (Walker & Orin 1982; Featherstone,
//!   *Rigid Body Dynamics Algorithms*, 2008, ch. 6);
//! * [`forward_dynamics`]: `qdd = M^-1 (tau - C qd - g)` by CRBA and a Cholesky factorisation;
//! * [`coriolis_matrix`]: a `C(q, qd)` with `C qd` the velocity-product torques and
//!   `Mdot - 2 C` skew-symmetric:
//!   `C = sum_k J_k^T (I_k Jdot_k + v_k x* I_k J_k)` in spatial (Plücker) base coordinates,
//!   with `J_k` the spatial Jacobian of body `k`, `Jdot_k` columns `v_j x S_j`;
//! * [`kinetic_energy`] `T = 1/2 qd^T M qd`, summed link by link as
//!   `1/2 m v.v + v.(w x h) + 1/2 w.I w`, and [`potential_energy`] `V = -sum m_i g . c_i`.
//!
//! A joint's armature `a_i` ([`crate::JointSpec::armature`]) adds `a_i` to `M_ii`, hence
//! `a_i qdd_i` to `tau_i` and `1/2 a_i qd_i²` to `T`; it is constant, so it adds nothing to
//! `C` or `g` (the convention of Pinocchio's `Model::armature` and MuJoCo's joint `armature`).
//!
//! `gravity` is the gravitational acceleration in base coordinates (e.g. `(0, 0, -9.81)`
//! m/s², zero in microgravity). All functions are allocation-free.
use crate::chain::{Chain, NO_PARENT};
use crate::kinematics::forward_kinematics;
use crate::spatial::{mat3_mul, mat3_vec, rot_mul_z, skew};
use crate::workspace::Workspace;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

/// `true` if no element is NaN or infinite. Branch-free over the whole slice (an OR of
/// exponent tests, which the compiler vectorises), unlike an early-exit `all`.
#[inline]
pub(crate) fn all_finite(x: &[f64]) -> bool {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    !x.iter()
        .fold(false, |bad, v| bad | (v.to_bits() & EXP == EXP))
}

#[inline(always)]
fn z_cross(s: f64, v: &Vector3<f64>) -> Vector3<f64> {
    // (0, 0, s) x v
    Vector3::new(-s * v.y, s * v.x, 0.0)
}

/// Inverse dynamics by the recursive Newton–Euler algorithm:
/// `tau = M(q) qdd + C(q, qd) qd + g(q)` for the given `gravity` (base coordinates).
///
/// ```
/// use limb::{leg, rnea, Workspace};
/// use nalgebra::{SVector, Vector3};
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let z = SVector::<f64, 8>::zeros();
/// // In microgravity a leg at rest needs no torque:
/// assert_eq!(rnea(&chain, &mut ws, &z, &z, &z, &Vector3::zeros()).norm(), 0.0);
/// ```
pub fn rnea<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
    gravity: &Vector3<f64>,
) -> SVector<f64, N> {
    update_rot_rel(chain, ws, q);
    rnea_core(chain, ws, qd, Some(qdd), gravity)
}

/// `ws.rot_rel[i] = Rtree_i RotZ(q_i + offset_i)` for every joint.
#[inline]
fn update_rot_rel<const N: usize>(chain: &Chain<N>, ws: &mut Workspace<N>, q: &SVector<f64, N>) {
    // The relative rotations are pose fields: the workspace no longer holds one consistent
    // set of poses.
    ws.poses_of.0 = 0;
    for i in 0..N {
        let b = &chain.bodies[i];
        ws.rot_rel[i] = rot_mul_z(&b.rot_tree, q[i] + b.offset);
    }
}

/// RNEA on the relative rotations already in `ws.rot_rel`; `qdd = None` means zero.
#[inline]
fn rnea_core<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
    qdd: Option<&SVector<f64, N>>,
    gravity: &Vector3<f64>,
) -> SVector<f64, N> {
    rnea_outward(chain, ws, qd, qdd, gravity);
    let mut tau = rnea_inward(chain, ws);
    if let Some(a) = qdd {
        for i in 0..N {
            tau[i] += chain.bodies[i].armature * a[i];
        }
    }
    tau
}

/// Outward RNEA pass: velocities, accelerations and the link forces `(f_i, n_i)` (joint frame
/// `i`, about its origin) that produce them, into `ws`.
#[inline]
fn rnea_outward<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
    qdd: Option<&SVector<f64, N>>,
    gravity: &Vector3<f64>,
) {
    let a0 = -gravity;
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = ws.rot_rel[i];
        let p = b.pos_tree;
        let rt = r.transpose();
        let qdd_i = match qdd {
            Some(a) => a[i],
            None => 0.0,
        };
        let (w, dw, a) = if b.parent == NO_PARENT {
            (
                Vector3::new(0.0, 0.0, qd[i]),
                Vector3::new(0.0, 0.0, qdd_i),
                rt * a0,
            )
        } else {
            let k = b.parent;
            let (wp, dwp, ap) = (ws.omega[k], ws.domega[k], ws.dvel[k]);
            let wr = rt * wp;
            let w = Vector3::new(wr.x, wr.y, wr.z + qd[i]);
            let dw = rt * dwp + Vector3::new(0.0, 0.0, qdd_i) - z_cross(qd[i], &wr);
            let a = if b.has_offset {
                rt * (ap + dwp.cross(&p) + wp.cross(&wp.cross(&p)))
            } else {
                rt * ap
            };
            (w, dw, a)
        };
        let h = b.h;
        let f = b.mass * a + dw.cross(&h) + w.cross(&w.cross(&h));
        let n = b.inertia_o * dw + w.cross(&(b.inertia_o * w)) + h.cross(&a);
        ws.omega[i] = w;
        ws.domega[i] = dw;
        ws.dvel[i] = a;
        ws.f_lin[i] = f;
        ws.f_ang[i] = n;
    }
}

/// Inward RNEA pass: accumulates the link forces in `ws` towards the base and returns the
/// joint torques `tau_i = n_i . z`.
#[inline]
fn rnea_inward<const N: usize>(chain: &Chain<N>, ws: &mut Workspace<N>) -> SVector<f64, N> {
    let mut tau = SVector::<f64, N>::zeros();
    for i in (0..N).rev() {
        let n = ws.f_ang[i];
        tau[i] = n.z;
        let b = &chain.bodies[i];
        let k = b.parent;
        if k != NO_PARENT {
            let r = ws.rot_rel[i];
            let fr = r * ws.f_lin[i];
            let nr = if b.has_offset {
                r * n + b.pos_tree.cross(&fr)
            } else {
                r * n
            };
            ws.f_lin[k] += fr;
            ws.f_ang[k] += nr;
        }
    }
    tau
}

/// Velocity-product and gravity torques `C(q, qd) qd + g(q)` (RNEA with `qdd = 0`).
pub fn nonlinear_effects<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    gravity: &Vector3<f64>,
) -> SVector<f64, N> {
    rnea(chain, ws, q, qd, &SVector::zeros(), gravity)
}

/// Gravity torques `g(q)` (RNEA with `qd = qdd = 0`).
pub fn gravity_torques<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    gravity: &Vector3<f64>,
) -> SVector<f64, N> {
    let z = SVector::zeros();
    rnea(chain, ws, q, &z, &z, gravity)
}

/// Joint-space mass matrix `M(q)` by the composite rigid body algorithm; also stored in the
/// workspace ([`Workspace::mass_matrix`]).
///
/// Composite inertias `(m, h, I)` (mass, first moment, inertia about the joint origin) are
/// accumulated inward; moving a composite from frame `i` to its parent by `(R, p)` gives
/// `h' = R h + m p`, `I' = R I R^T + m(|p|² 1 - p p^T) + 2 (Rh . p) 1 - Rh p^T - p (Rh)^T`.
/// Then `M_ii = z . I_i z` and the spatial force `(I_i z, z x h_i)` carried inward to each
/// ancestor `j` gives `M_ij = M_ji`.
///
/// ```
/// use limb::{leg, crba, Workspace};
/// use nalgebra::SVector;
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let m = crba(&chain, &mut ws, &SVector::zeros());
/// assert!(m.cholesky().is_some()); // positive-definite
/// ```
pub fn crba<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    update_rot_rel(chain, ws, q);
    crba_core(chain, ws);
    ws.mass_matrix
}

/// CRBA on the relative rotations already in `ws.rot_rel`, result in `ws.mass_matrix`.
#[inline]
fn crba_core<const N: usize>(chain: &Chain<N>, ws: &mut Workspace<N>) {
    for i in 0..N {
        let b = &chain.bodies[i];
        ws.ic_m[i] = b.mass;
        ws.ic_h[i] = b.h;
        ws.ic_i[i] = b.inertia_o;
    }
    for i in (0..N).rev() {
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            let r = ws.rot_rel[i];
            let m = ws.ic_m[i];
            let hr = r * ws.ic_h[i];
            let ir = r * ws.ic_i[i] * r.transpose();
            ws.ic_m[k] += m;
            if chain.bodies[i].has_offset {
                let p = chain.bodies[i].pos_tree;
                let hp = hr.dot(&p);
                let pp = p.norm_squared();
                let outer = m * (p * p.transpose()) + hr * p.transpose() + p * hr.transpose();
                ws.ic_i[k] += ir + Matrix3::from_diagonal_element(m * pp + 2.0 * hp) - outer;
                ws.ic_h[k] += hr + m * p;
            } else {
                ws.ic_i[k] += ir;
                ws.ic_h[k] += hr;
            }
        }
    }
    // Off-diagonal entries: the spatial force (I_i z, z x h_i) of every composite i is carried
    // inward one frame at a time, all composites together (independent transforms, so they
    // pipeline), and read off at each ancestor j: M_ij = z . n_i (in frame j). The entries of
    // joints on different branches stay zero.
    let mm = &mut ws.mass_matrix;
    *mm = SMatrix::zeros();
    let mut cur = [NO_PARENT; N];
    for j in (0..N).rev() {
        let h = ws.ic_h[j];
        ws.f_ang[j] = ws.ic_i[j].column(2).into_owned();
        ws.f_lin[j] = Vector3::new(-h.y, h.x, 0.0);
        cur[j] = j;
        let k = chain.bodies[j].parent;
        let r = ws.rot_rel[j];
        let p = chain.bodies[j].pos_tree;
        let lever = chain.bodies[j].has_offset;
        for i in j..N {
            if cur[i] != j {
                continue;
            }
            let n = ws.f_ang[i];
            mm[(i, j)] = n.z;
            mm[(j, i)] = n.z;
            if i == j {
                mm[(i, i)] += chain.bodies[i].armature;
            }
            if k != NO_PARENT {
                let fr = r * ws.f_lin[i];
                ws.f_ang[i] = if lever { r * n + p.cross(&fr) } else { r * n };
                ws.f_lin[i] = fr;
                cur[i] = k;
            }
        }
    }
}

/// In-place Cholesky factorisation `M = L L^T` (lower triangle of `l` written); `false` if `M`
/// is not (numerically) positive-definite.
fn cholesky_into<const N: usize>(m: &SMatrix<f64, N, N>, l: &mut SMatrix<f64, N, N>) -> bool {
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let ljj = d.sqrt();
        l[(j, j)] = ljj;
        for i in (j + 1)..N {
            let mut s = m[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s / ljj;
        }
    }
    true
}

fn cholesky_solve<const N: usize>(l: &SMatrix<f64, N, N>, b: &mut SVector<f64, N>) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[(i, k)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in (i + 1)..N {
            s -= l[(k, i)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
}

/// Forward dynamics `qdd = M(q)^-1 (tau - C(q, qd) qd - g(q))` by RNEA, CRBA and Cholesky.
///
/// Returns `None` if the mass matrix is not positive-definite or a result is not finite.
/// Leaves `M` in [`Workspace::mass_matrix`].
pub fn forward_dynamics<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    gravity: &Vector3<f64>,
) -> Option<SVector<f64, N>> {
    update_rot_rel(chain, ws, q);
    let nle = rnea_core(chain, ws, qd, None, gravity);
    let mut rhs = tau - nle;
    crba_core(chain, ws);
    let m = ws.mass_matrix;
    if !cholesky_into(&m, &mut ws.chol) {
        return None;
    }
    cholesky_solve(&ws.chol, &mut rhs);
    all_finite(rhs.as_slice()).then_some(rhs)
}

/// A force acting on a link: `force` (N, base coordinates) applied at `point` (m, link-frame
/// coordinates) of link `link`, as an elastic band or a hand pushing on the limb. Its joint
/// torques are `J_p^T force` ([`crate::point_force_to_joint_torques`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinkForce {
    /// Index of the link the force acts on (`< N`).
    pub link: usize,
    /// Point of attack in the link frame (m).
    pub point: Vector3<f64>,
    /// Force in base coordinates (N).
    pub force: Vector3<f64>,
}

/// Forward dynamics with forces on the links, at the poses of the last
/// [`forward_kinematics`] call (which must be of the same `q`: the poses are not recomputed):
///
/// ```text
/// qdd = M(q)^-1 (tau + sum_f J_f^T f - C(q, qd) qd - g(q))
/// ```
///
/// Same result as [`forward_dynamics`] with the forces mapped by
/// [`crate::point_force_to_joint_torques`], computed differently: RNEA and CRBA run together
/// in base coordinates on the poses the kinematics already holds (no frame-to-frame
/// transforms, no sines and cosines), and the forces enter the RNEA's link forces directly,
/// so no Jacobian is formed. Returns `None` if a force names a link `>= N`, the mass matrix is not
/// positive-definite or a result is not finite. Leaves `M` in [`Workspace::mass_matrix`].
///
/// ```
/// use limb::{forward_dynamics, forward_dynamics_at_poses, forward_kinematics, leg,
///            point_force_to_joint_torques, LinkForce, Workspace};
/// use nalgebra::{SVector, Vector3};
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let q = SVector::<f64, 8>::from_fn(|i, _| 0.1 * i as f64);
/// let qd = SVector::<f64, 8>::from_element(0.5);
/// let tau = SVector::<f64, 8>::from_element(1.0);
/// let g = Vector3::new(0.0, -9.81, 0.0);
/// let push = LinkForce { link: 3, point: Vector3::new(0.2, 0.0, 0.0), force: Vector3::new(5.0, 0.0, 1.0) };
/// forward_kinematics(&chain, &mut ws, &q);
/// let a = forward_dynamics_at_poses(&chain, &mut ws, &qd, &tau, &[push], &g).unwrap();
/// let mut tau_push = tau;
/// point_force_to_joint_torques(&chain, &ws, push.link, &push.point, &push.force, &mut tau_push);
/// let b = forward_dynamics(&chain, &mut ws, &q, &qd, &tau_push, &g).unwrap();
/// assert!((a - b).norm() < 1e-12 * b.norm());
/// ```
pub fn forward_dynamics_at_poses<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    forces: &[LinkForce],
    gravity: &Vector3<f64>,
) -> Option<SVector<f64, N>> {
    let nle = rnea_crba_base(chain, ws, qd, forces, gravity)?;
    let mut rhs = tau - nle;
    if !cholesky_into(&ws.mass_matrix, &mut ws.chol) {
        return None;
    }
    cholesky_solve(&ws.chol, &mut rhs);
    all_finite(rhs.as_slice()).then_some(rhs)
}

/// [`forward_dynamics_at_poses`] with a second torque that needs the mass matrix:
///
/// ```text
/// qdd = M(q)^-1 (tau + extra(ws) + sum_f J_f^T f - C(q, qd) qd - g(q))
/// ```
///
/// `extra` is called after `M` is formed and factorised (`M = L L^T` in the workspace), so it
/// can ask for [`effective_inertia`], e.g. to damp joint-limit walls
/// ([`crate::JointWall::torque`]); it is called once, and the torque it returns is also what the
/// caller gets back as the second value. Returns `None` as [`forward_dynamics_at_poses`] does.
///
/// ```
/// use limb::{effective_inertia, forward_dynamics_at_poses, forward_dynamics_at_poses_with,
///            forward_kinematics, leg, Workspace};
/// use nalgebra::{SVector, Vector3};
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let q = SVector::<f64, 8>::from_fn(|i, _| 0.1 * i as f64);
/// let qd = SVector::<f64, 8>::from_element(0.5);
/// let g = Vector3::new(0.0, -9.81, 0.0);
/// forward_kinematics(&chain, &mut ws, &q);
/// let (a, extra) = forward_dynamics_at_poses_with(&chain, &mut ws, &qd, &SVector::zeros(), &[], &g,
///     |ws| SVector::<f64, 8>::from_fn(|i, _| effective_inertia(ws, i))).unwrap();
/// let b = forward_dynamics_at_poses(&chain, &mut ws, &qd, &extra, &[], &g).unwrap();
/// assert!((a - b).norm() < 1e-12 * b.norm());
/// ```
pub fn forward_dynamics_at_poses_with<const N: usize, F>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    forces: &[LinkForce],
    gravity: &Vector3<f64>,
    extra: F,
) -> Option<(SVector<f64, N>, SVector<f64, N>)>
where
    F: FnOnce(&Workspace<N>) -> SVector<f64, N>,
{
    let nle = rnea_crba_base(chain, ws, qd, forces, gravity)?;
    if !cholesky_into(&ws.mass_matrix, &mut ws.chol) {
        return None;
    }
    let e = extra(ws);
    let mut rhs = tau + e - nle;
    cholesky_solve(&ws.chol, &mut rhs);
    all_finite(rhs.as_slice()).then_some((rhs, e))
}

/// Forms `M(q)` at the poses of the last [`forward_kinematics`] and factorises it (`M = L
/// L^T`, in the workspace) without solving anything, for [`effective_inertia`] where no
/// forward dynamics is run (e.g. when reporting torques); `false` if `M` is not
/// positive-definite.
pub fn factor_mass_matrix_at_poses<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
) -> bool {
    if rnea_crba_base(chain, ws, &SVector::zeros(), &[], &Vector3::zeros()).is_none() {
        return false;
    }
    cholesky_into(&ws.mass_matrix, &mut ws.chol)
}

/// Effective inertia of joint `i`, `1 / (M^-1)_ii` (kg·m²): the inertia a torque on joint `i`
/// alone feels when every other joint is free to move (`qdd_i = (M^-1)_ii tau_i`). It is at
/// most `M_ii` (the inertia with every other joint locked), with equality when joint `i` is
/// dynamically decoupled.
///
/// Uses the Cholesky factor `L` of the last [`forward_dynamics`],
/// [`forward_dynamics_at_poses`], [`forward_dynamics_at_poses_with`] or
/// [`factor_mass_matrix_at_poses`] in the workspace: `(M^-1)_ii = |L^-1 e_i|²`, one forward
/// substitution from row `i` (about `(N - i)² / 2` multiplications). Returns 0 for `i >= N`.
///
/// ```
/// use limb::{crba, effective_inertia, factor_mass_matrix_at_poses, forward_kinematics, leg, Workspace};
/// use nalgebra::SVector;
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let q = SVector::<f64, 8>::from_element(0.3);
/// forward_kinematics(&chain, &mut ws, &q);
/// assert!(factor_mass_matrix_at_poses(&chain, &mut ws));
/// let m = crba(&chain, &mut ws, &q);
/// let minv = m.try_inverse().unwrap();
/// for i in 0..8 {
///     assert!((effective_inertia(&ws, i) * minv[(i, i)] - 1.0).abs() < 1e-9);
///     assert!(effective_inertia(&ws, i) <= m[(i, i)] * (1.0 + 1e-12));
/// }
/// ```
pub fn effective_inertia<const N: usize>(ws: &Workspace<N>, i: usize) -> f64 {
    if i >= N {
        return 0.0;
    }
    let l = &ws.chol;
    // y = L^-1 e_i: zero above row i.
    let mut y = [0.0; N];
    y[i] = 1.0 / l[(i, i)];
    let mut s2 = y[i] * y[i];
    for j in (i + 1)..N {
        let mut s = 0.0;
        for k in i..j {
            s -= l[(j, k)] * y[k];
        }
        y[j] = s / l[(j, j)];
        s2 += y[j] * y[j];
    }
    1.0 / s2
}

/// Spatial inertia `(m, h, I_O)` applied to a spatial motion `(w, v)` (angular; linear at
/// the base origin): the momentum `(I_O w + h x v, m v - h x w)`.
#[inline(always)]
fn inertia_mul(
    m: f64,
    h: &Vector3<f64>,
    i_o: &Matrix3<f64>,
    w: &Vector3<f64>,
    v: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (i_o * w + h.cross(v), m * v - h.cross(w))
}

/// RNEA (with `qdd = 0` and the given link forces) and CRBA together, in base coordinates
/// on the poses of the last [`forward_kinematics`]: returns `C qd + g - sum J^T f` and writes
/// `M` into `ws.mass_matrix`; `None` if a force names a link `>= N`.
///
/// Spatial vectors are (angular; linear at the base origin). With the joint axis
/// `S_i = (z_i, o_i x z_i)` and body inertia `I_i = (m_i, m_i c_i, R I_c R^T + m_i (|c|² 1 -
/// c c^T))` about the base origin (Featherstone 2008, sec. 5.3 and 6.2): outward
/// `v_i = v_p + S_i qd_i`, `a_i = a_p + v_i x S_i qd_i` (`a_0 = (0, -gravity)`),
/// `f_i = I_i a_i + v_i x* I_i v_i - f_ext`; inward `tau_i = S_i . f_i`, `f_p += f_i`,
/// composite `Ic_p += Ic_i`; then `M_ij = S_j . (Ic_i S_i)` for `j` on the path from `i` to
/// the base. No transform between frames is needed: the kinematics already holds them.
#[inline]
fn rnea_crba_base<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
    forces: &[LinkForce],
    gravity: &Vector3<f64>,
) -> Option<SVector<f64, N>> {
    // Outward: axes, body inertias in base coordinates, velocities, bias accelerations, forces.
    let mut sw = [Vector3::<f64>::zeros(); N];
    let mut sv = [Vector3::<f64>::zeros(); N];
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = ws.joint_rot[i];
        let o = ws.joint_pos[i];
        let z: Vector3<f64> = r.column(2).into_owned();
        let oz = o.cross(&z);
        sw[i] = z;
        sv[i] = oz;
        let m = b.mass;
        let c = mat3_vec(&r, &b.com) + o;
        let ir = if b.isotropic {
            b.inertia_c
        } else {
            mat3_mul(&mat3_mul(&r, &b.inertia_c), &r.transpose())
        };
        let i_o =
            ir + Matrix3::from_diagonal_element(m * c.norm_squared()) - m * (c * c.transpose());
        let h = m * c;
        let (wp, vp, awp, avp) = if b.parent == NO_PARENT {
            (
                Vector3::zeros(),
                Vector3::zeros(),
                Vector3::zeros(),
                -gravity,
            )
        } else {
            let k = b.parent;
            (ws.omega[k], ws.vel[k], ws.domega[k], ws.dvel[k])
        };
        let (zq, ozq) = (z * qd[i], oz * qd[i]);
        let w = wp + zq;
        let v = vp + ozq;
        // a_i = a_p + v_i x (S_i qd_i)  (spatial motion cross product)
        let aw = awp + w.cross(&zq);
        let av = avp + w.cross(&ozq) + v.cross(&zq);
        let (pw, pv) = inertia_mul(m, &h, &i_o, &w, &v);
        let (fw, fv) = inertia_mul(m, &h, &i_o, &aw, &av);
        // f = I a + v x* (I v)
        ws.f_ang[i] = fw + w.cross(&pw) + v.cross(&pv);
        ws.f_lin[i] = fv + w.cross(&pv);
        ws.omega[i] = w;
        ws.vel[i] = v;
        ws.domega[i] = aw;
        ws.dvel[i] = av;
        ws.ic_m[i] = m;
        ws.ic_h[i] = h;
        ws.ic_i[i] = i_o;
    }
    // Forces from the environment, as spatial forces (x x F, F) at the base origin.
    for f in forces {
        let x = ws.point_position(f.link, &f.point)?;
        ws.f_ang[f.link] -= x.cross(&f.force);
        ws.f_lin[f.link] -= f.force;
    }
    // Inward: joint torques and composite inertias.
    let mut tau = SVector::<f64, N>::zeros();
    for i in (0..N).rev() {
        tau[i] = sw[i].dot(&ws.f_ang[i]) + sv[i].dot(&ws.f_lin[i]);
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            let (fa, fl) = (ws.f_ang[i], ws.f_lin[i]);
            ws.f_ang[k] += fa;
            ws.f_lin[k] += fl;
            let (m, h, i_o) = (ws.ic_m[i], ws.ic_h[i], ws.ic_i[i]);
            ws.ic_m[k] += m;
            ws.ic_h[k] += h;
            ws.ic_i[k] += i_o;
        }
    }
    // Mass matrix: M_ij = S_j . (Ic_i S_i) along the path to the base.
    let mm = &mut ws.mass_matrix;
    *mm = SMatrix::zeros();
    for i in 0..N {
        let (fw, fv) = inertia_mul(ws.ic_m[i], &ws.ic_h[i], &ws.ic_i[i], &sw[i], &sv[i]);
        let mut j = i;
        while j != NO_PARENT {
            let mij = sw[j].dot(&fw) + sv[j].dot(&fv);
            mm[(i, j)] = mij;
            mm[(j, i)] = mij;
            j = chain.bodies[j].parent;
        }
        mm[(i, i)] += chain.bodies[i].armature;
    }
    Some(tau)
}

/// Kinetic energy `T = 1/2 qd^T M(q) qd` (J), summed over the links.
pub fn kinetic_energy<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> f64 {
    update_rot_rel(chain, ws, q);
    kinetic_energy_at_poses(chain, ws, qd)
}

/// [`kinetic_energy`] at the poses of the last [`forward_kinematics`] call (which must be of
/// the same `q`), without recomputing them.
///
/// ```
/// use limb::{forward_kinematics, kinetic_energy, kinetic_energy_at_poses, leg, Workspace};
/// use nalgebra::SVector;
/// let chain = leg::table_i_leg().unwrap();
/// let mut ws = Workspace::<8>::new();
/// let q = SVector::<f64, 8>::from_element(0.3);
/// let qd = SVector::<f64, 8>::from_element(-1.0);
/// forward_kinematics(&chain, &mut ws, &q);
/// let t = kinetic_energy_at_poses(&chain, &mut ws, &qd);
/// assert_eq!(t, kinetic_energy(&chain, &mut ws, &q, &qd));
/// ```
pub fn kinetic_energy_at_poses<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    qd: &SVector<f64, N>,
) -> f64 {
    let mut t = 0.0;
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = ws.rot_rel[i];
        let (wp, vp) = if b.parent == NO_PARENT {
            (Vector3::zeros(), Vector3::zeros())
        } else {
            (ws.omega[b.parent], ws.vel[b.parent])
        };
        let rt = r.transpose();
        let wr = rt * wp;
        let w = Vector3::new(wr.x, wr.y, wr.z + qd[i]);
        let v = rt * (vp + wp.cross(&b.pos_tree));
        ws.omega[i] = w;
        ws.vel[i] = v;
        t += 0.5 * b.mass * v.norm_squared()
            + v.dot(&w.cross(&b.h))
            + 0.5 * w.dot(&(b.inertia_o * w))
            + 0.5 * b.armature * qd[i] * qd[i];
    }
    t
}

/// Potential energy `V = -sum_i m_i gravity . c_i` (J) of the links in the gravity field,
/// zero at the base origin. Runs [`forward_kinematics`] (so `ws` holds the poses of `q`).
pub fn potential_energy<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    gravity: &Vector3<f64>,
) -> f64 {
    forward_kinematics(chain, ws, q);
    let mut v = 0.0;
    for i in 0..N {
        let b = &chain.bodies[i];
        let c = ws.joint_rot[i] * b.com + ws.joint_pos[i];
        v -= b.mass * gravity.dot(&c);
    }
    v
}

#[inline(always)]
fn motion_cross(v: &Vector6<f64>, s: &Vector6<f64>) -> Vector6<f64> {
    let w = v.fixed_rows::<3>(0);
    let u = v.fixed_rows::<3>(3);
    let a = s.fixed_rows::<3>(0);
    let b = s.fixed_rows::<3>(3);
    let top = w.cross(&a);
    let bot = u.cross(&a) + w.cross(&b);
    Vector6::new(top.x, top.y, top.z, bot.x, bot.y, bot.z)
}

#[inline(always)]
fn force_cross(v: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let w = v.fixed_rows::<3>(0);
    let u = v.fixed_rows::<3>(3);
    let n = f.fixed_rows::<3>(0);
    let l = f.fixed_rows::<3>(3);
    let top = w.cross(&n) + u.cross(&l);
    let bot = w.cross(&l);
    Vector6::new(top.x, top.y, top.z, bot.x, bot.y, bot.z)
}

/// Matrix `C(q, qd)` of centrifugal and Coriolis terms, with `C qd` equal to the
/// velocity-product torques of [`rnea`] and `Mdot - 2C` skew-symmetric (see the module docs
/// for the formula). Runs [`forward_kinematics`]. Cost `O(N · depth²)`; meant for analysis
/// and tests, not the inner loop.
pub fn coriolis_matrix<const N: usize>(
    chain: &Chain<N>,
    ws: &mut Workspace<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    forward_kinematics(chain, ws, q);
    // Spatial (angular; linear at base origin) joint axes and body velocities, base frame.
    let mut s = [Vector6::<f64>::zeros(); N];
    let mut v = [Vector6::<f64>::zeros(); N];
    for j in 0..N {
        let z = ws.joint_rot[j].column(2).into_owned();
        let oz = ws.joint_pos[j].cross(&z);
        s[j] = Vector6::new(z.x, z.y, z.z, oz.x, oz.y, oz.z);
        let p = chain.bodies[j].parent;
        v[j] = if p == NO_PARENT {
            s[j] * qd[j]
        } else {
            v[p] + s[j] * qd[j]
        };
    }
    let mut c = SMatrix::<f64, N, N>::zeros();
    for k in 0..N {
        let b = &chain.bodies[k];
        let r = ws.joint_rot[k];
        let ic = b.inertia_o
            - b.mass * (Matrix3::identity() * b.com.norm_squared() - b.com * b.com.transpose());
        let cw = r * b.com + ws.joint_pos[k];
        let io = r * ic * r.transpose()
            + b.mass * (Matrix3::identity() * cw.norm_squared() - cw * cw.transpose());
        let mc = skew(&(b.mass * cw));
        let inertia = |m: &Vector6<f64>| -> Vector6<f64> {
            let w = m.fixed_rows::<3>(0).into_owned();
            let u = m.fixed_rows::<3>(3).into_owned();
            let n = io * w + mc * u;
            let f = b.mass * u - mc * w;
            Vector6::new(n.x, n.y, n.z, f.x, f.y, f.z)
        };
        let mut j = k;
        while j != NO_PARENT {
            let sdot = motion_cross(&v[j], &s[j]);
            let fj = inertia(&sdot) + force_cross(&v[k], &inertia(&s[j]));
            let mut i = k;
            while i != NO_PARENT {
                c[(i, j)] += s[i].dot(&fj);
                i = chain.bodies[i].parent;
            }
            j = chain.bodies[j].parent;
        }
    }
    c
}
