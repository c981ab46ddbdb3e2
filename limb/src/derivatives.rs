//! The chain's kinematics and forward dynamics generic over the scalar ([`Real`]), for exact
//! derivatives by forward-mode automatic differentiation with [`crate::dual::Dual`].
//!
//! # Forward-mode AD beside the analytic derivatives
//!
//! Carpentier and Mansard's analytic derivatives of the rigid body (RSS 2018, "Analytical
//! derivatives of rigid body dynamics algorithms"; [`crate::rnea_derivatives`]) give
//! `d qdd / d(q, qd, tau)` of the rigid body alone, sharing the work between the columns:
//! they are what the leg's `A` and `B` are built on. The leg's right-hand side and outputs
//! are more than that: the SEBS band's path and clamp, the EAPB band, the walls damped
//! against the pose-dependent effective inertia `1 / (M^-1)_ii`, the SMA wire's phase
//! kinetics, the lags, the device points and forces and the energies all depend on the
//! state. This module differentiates any of it with one rule, exactly (no step size): the
//! derivative code is the equations themselves evaluated in another scalar, so a new term
//! gets its derivative by being written once. The leg uses it for the outputs (`C`, `D`),
//! for the directional derivatives, for the device terms the analytic path chains in (each
//! in dual numbers over only the tangents it needs), and as the reference the analytic path
//! is tested against. The rigid body here borrows the identity the analytic derivatives
//! rest on: at the solution of the forward dynamics, `d qdd = M^-1 (d tau - d ID)` with the
//! inverse dynamics `ID` differentiated at `qdd` held ([`forward_dynamics_at`]), so the
//! tangents pass through one RNEA and never through `M` or its factorisation, which are
//! formed in `f64`. With `K` tangents a pass costs about `K` times the inverse dynamics'
//! arithmetic (docs/derivatives.md has the figures of both routes).
//!
//! # Why a second implementation beside the `f64` one
//!
//! The `f64` algorithms ([`crate::forward_dynamics_at_poses_with`] and the rest) are tuned
//! for the step (nalgebra's SIMD-friendly types, poses cached between stages) and the golden
//! runs pin their results bit for bit. Making them generic would put those results and
//! that speed at risk for the sake of the derivative; these functions are instead the same
//! equations ([`crate::dynamics`]'s base-coordinate RNEA and CRBA, Cholesky, effective
//! inertia) on plain arrays of any [`Real`]. Evaluated in `f64` they agree with the step's
//! functions to rounding (tested), and in [`crate::dual::Dual`] they give the derivatives.
//!
//! Allocation-free: everything is on the stack.
// The matrix loops index several arrays together, as in `crate::dynamics`.
#![allow(clippy::needless_range_loop)]
use crate::chain::{Chain, NO_PARENT};
use crate::dual::Real;
use nalgebra::{Matrix3, Vector3};

/// A 3-vector of any [`Real`].
pub type V3<T> = [T; 3];
/// A 3x3 matrix of any [`Real`], rows first (`m[row][col]`).
pub type M3<T> = [[T; 3]; 3];

/// `a + b`.
#[inline(always)]
pub fn add<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b`.
#[inline(always)]
pub fn sub<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s a`.
#[inline(always)]
pub fn scale<T: Real>(a: &V3<T>, s: T) -> V3<T> {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `s a` for a constant `s`.
#[inline(always)]
pub fn scale_f<T: Real>(a: &V3<T>, s: f64) -> V3<T> {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `a . b`.
#[inline(always)]
pub fn dot<T: Real>(a: &V3<T>, b: &V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a x b`.
#[inline(always)]
pub fn cross<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|`.
#[inline(always)]
pub fn norm<T: Real>(a: &V3<T>) -> T {
    dot(a, a).sqrt()
}

/// A constant vector.
#[inline(always)]
pub fn v3<T: Real>(v: &Vector3<f64>) -> V3<T> {
    [T::cst(v.x), T::cst(v.y), T::cst(v.z)]
}

/// The real parts of `a`.
#[inline]
pub fn re3<T: Real>(a: &V3<T>) -> Vector3<f64> {
    Vector3::new(a[0].re(), a[1].re(), a[2].re())
}

/// `m v`.
#[inline(always)]
pub fn mul_mv<T: Real>(m: &M3<T>, v: &V3<T>) -> V3<T> {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

/// `m v` for a constant `m`.
#[inline(always)]
fn mul_cv<T: Real>(m: &Matrix3<f64>, v: &V3<T>) -> V3<T> {
    core::array::from_fn(|r| v[0] * m[(r, 0)] + v[1] * m[(r, 1)] + v[2] * m[(r, 2)])
}

/// `m^T v`.
#[inline(always)]
fn mul_tv<T: Real>(m: &M3<T>, v: &V3<T>) -> V3<T> {
    core::array::from_fn(|c| m[0][c] * v[0] + m[1][c] * v[1] + m[2][c] * v[2])
}

/// `a b`.
#[inline(always)]
fn mul_mm<T: Real>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    core::array::from_fn(|r| {
        core::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c])
    })
}

/// `a b` for a constant `b`.
#[inline(always)]
fn mul_mc<T: Real>(a: &M3<T>, b: &Matrix3<f64>) -> M3<T> {
    core::array::from_fn(|r| {
        core::array::from_fn(|c| a[r][0] * b[(0, c)] + a[r][1] * b[(1, c)] + a[r][2] * b[(2, c)])
    })
}

/// Column `c` of `m`.
#[inline(always)]
pub fn column<T: Real>(m: &M3<T>, c: usize) -> V3<T> {
    [m[0][c], m[1][c], m[2][c]]
}

/// The joint and link frames of a chain at one `q`, in the base frame (what
/// [`crate::forward_kinematics`] writes into the workspace).
#[derive(Clone, Copy, Debug)]
pub struct Poses<T, const N: usize> {
    /// Joint frame rotations.
    pub joint_rot: [M3<T>; N],
    /// Joint frame origins.
    pub joint_pos: [V3<T>; N],
    /// Link frame rotations.
    pub link_rot: [M3<T>; N],
    /// Link frame origins.
    pub link_pos: [V3<T>; N],
}

impl<T: Real, const N: usize> Poses<T, N> {
    /// Base coordinates of a point given in link frame `link` (`None` if `link >= N`).
    #[inline]
    pub fn point(&self, link: usize, p: &V3<T>) -> Option<V3<T>> {
        (link < N).then(|| add(&mul_mv(&self.link_rot[link], p), &self.link_pos[link]))
    }
}

/// Forward kinematics at `q` ([`crate::forward_kinematics`]'s recursion).
pub fn kinematics<T: Real, const N: usize>(chain: &Chain<N>, q: &[T; N]) -> Poses<T, N> {
    let z = [T::zero(); 3];
    let mut p = Poses {
        joint_rot: [[z; 3]; N],
        joint_pos: [z; N],
        link_rot: [[z; 3]; N],
        link_pos: [z; N],
    };
    for i in 0..N {
        let b = &chain.bodies[i];
        // rel = rot_tree RotZ(q + offset)
        let (s, c) = (q[i] + b.offset).sin_cos();
        let t = &b.rot_tree;
        let rel: M3<T> = core::array::from_fn(|r| {
            [
                c * t[(r, 0)] + s * t[(r, 1)],
                c * t[(r, 1)] - s * t[(r, 0)],
                T::cst(t[(r, 2)]),
            ]
        });
        let (rot, o) = if b.parent == NO_PARENT {
            (rel, v3(&b.pos_tree))
        } else {
            let pr = &p.joint_rot[b.parent];
            let o = add(&p.joint_pos[b.parent], &mul_cv_left(pr, &b.pos_tree));
            (mul_mm(pr, &rel), o)
        };
        p.joint_rot[i] = rot;
        p.joint_pos[i] = o;
        p.link_rot[i] = mul_mc(&rot, &b.link_rot);
        p.link_pos[i] = add(&o, &mul_cv_left(&rot, &b.link_pos));
    }
    p
}

/// `m v` for a constant `v`.
#[inline(always)]
fn mul_cv_left<T: Real>(m: &M3<T>, v: &Vector3<f64>) -> V3<T> {
    core::array::from_fn(|r| m[r][0] * v.x + m[r][1] * v.y + m[r][2] * v.z)
}

/// A force on a link ([`crate::LinkForce`] of any [`Real`]): `force` (base frame) at `point`
/// (link frame) of `link`.
#[derive(Clone, Copy, Debug)]
pub struct Force<T> {
    /// Link index (`< N`).
    pub link: usize,
    /// Point of attack, link frame (m).
    pub point: V3<T>,
    /// Force, base frame (N).
    pub force: V3<T>,
}

/// Body `b`'s spatial inertia about the base origin, its frame at rotation `r` and origin `o`:
/// `(m, h, I_O)` with the centre of mass `c = R c_b + o`, `h = m c` and
/// `I_O = R I_c R^T + m (|c|^2 1 - c c^T)` (the parallel-axis theorem).
#[inline(always)]
pub(crate) fn spatial_inertia<T: Real>(
    b: &crate::chain::Body,
    r: &M3<T>,
    o: &V3<T>,
) -> (f64, V3<T>, M3<T>) {
    let m = b.mass;
    let c = add(&mul_cv_left(r, &b.com), o);
    // R I_c R^T
    let ir: M3<T> = if b.isotropic {
        core::array::from_fn(|k| core::array::from_fn(|l| T::cst(b.inertia_c[(k, l)])))
    } else {
        let ri = mul_mc(r, &b.inertia_c);
        core::array::from_fn(|k| core::array::from_fn(|l| dot(&ri[k], &r[l])))
    };
    let cc = dot(&c, &c) * m;
    let io: M3<T> = core::array::from_fn(|k| {
        core::array::from_fn(|l| {
            let d = ir[k][l] - c[k] * c[l] * m;
            if k == l {
                d + cc
            } else {
                d
            }
        })
    });
    (m, scale_f(&c, m), io)
}

/// Spatial inertia `(m, h, I_O)` times the spatial motion `(w, v)`: `(I_O w + h x v, m v - h
/// x w)`.
#[inline(always)]
fn inertia_mul<T: Real>(m: f64, h: &V3<T>, io: &M3<T>, w: &V3<T>, v: &V3<T>) -> (V3<T>, V3<T>) {
    (
        add(&mul_mv(io, w), &cross(h, v)),
        sub(&scale_f(v, m), &cross(h, w)),
    )
}

/// `C(q, qd) qd + g(q) - sum J^T f` and `M(q)` at `poses` (the base-coordinate RNEA with
/// `qdd = 0` and CRBA of [`crate::forward_dynamics_at_poses`], Featherstone 2008 sec. 5.3 and
/// 6.2); `None` if a force names a link `>= N`.
pub fn bias_and_mass<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
    qd: &[T; N],
    forces: &[Force<T>],
    gravity: &Vector3<f64>,
) -> Option<([T; N], [[T; N]; N])> {
    let z3 = [T::zero(); 3];
    let mut sw = [z3; N];
    let mut sv = [z3; N];
    let mut omega = [z3; N];
    let mut vel = [z3; N];
    let mut domega = [z3; N];
    let mut dvel = [z3; N];
    let mut f_ang = [z3; N];
    let mut f_lin = [z3; N];
    let mut ic_m = [0.0; N];
    let mut ic_h = [z3; N];
    let mut ic_i = [[z3; 3]; N];
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = &poses.joint_rot[i];
        let o = poses.joint_pos[i];
        let z = column(r, 2);
        let oz = cross(&o, &z);
        sw[i] = z;
        sv[i] = oz;
        let (m, h, io) = spatial_inertia(b, r, &o);
        let (wp, vp, awp, avp) = if b.parent == NO_PARENT {
            (z3, z3, z3, v3(&-gravity))
        } else {
            let k = b.parent;
            (omega[k], vel[k], domega[k], dvel[k])
        };
        let (zq, ozq) = (scale(&z, qd[i]), scale(&oz, qd[i]));
        let w = add(&wp, &zq);
        let v = add(&vp, &ozq);
        let aw = add(&awp, &cross(&w, &zq));
        let av = add(&add(&avp, &cross(&w, &ozq)), &cross(&v, &zq));
        let (pw, pv) = inertia_mul(m, &h, &io, &w, &v);
        let (fw, fv) = inertia_mul(m, &h, &io, &aw, &av);
        f_ang[i] = add(&add(&fw, &cross(&w, &pw)), &cross(&v, &pv));
        f_lin[i] = add(&fv, &cross(&w, &pv));
        omega[i] = w;
        vel[i] = v;
        domega[i] = aw;
        dvel[i] = av;
        ic_m[i] = m;
        ic_h[i] = h;
        ic_i[i] = io;
    }
    for f in forces {
        let x = poses.point(f.link, &f.point)?;
        f_ang[f.link] = sub(&f_ang[f.link], &cross(&x, &f.force));
        f_lin[f.link] = sub(&f_lin[f.link], &f.force);
    }
    let mut tau = [T::zero(); N];
    for i in (0..N).rev() {
        tau[i] = dot(&sw[i], &f_ang[i]) + dot(&sv[i], &f_lin[i]);
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            let (fa, fl) = (f_ang[i], f_lin[i]);
            f_ang[k] = add(&f_ang[k], &fa);
            f_lin[k] = add(&f_lin[k], &fl);
            ic_m[k] += ic_m[i];
            ic_h[k] = add(&ic_h[k], &ic_h[i]);
            let ii = ic_i[i];
            for (row, add_row) in ic_i[k].iter_mut().zip(ii) {
                *row = add(row, &add_row);
            }
        }
    }
    let mut mm = [[T::zero(); N]; N];
    for i in 0..N {
        let (fw, fv) = inertia_mul(ic_m[i], &ic_h[i], &ic_i[i], &sw[i], &sv[i]);
        let mut j = i;
        while j != NO_PARENT {
            let mij = dot(&sw[j], &fw) + dot(&sv[j], &fv);
            mm[i][j] = mij;
            mm[j][i] = mij;
            j = chain.bodies[j].parent;
        }
        mm[i][i] += T::cst(chain.bodies[i].armature);
    }
    Some((tau, mm))
}

/// The lower Cholesky factor `L` of `M = L L^T`; `None` if `M` is not (numerically)
/// positive-definite.
pub fn cholesky<T: Real, const N: usize>(m: &[[T; N]; N]) -> Option<[[T; N]; N]> {
    let mut l = [[T::zero(); N]; N];
    for j in 0..N {
        let mut d = m[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d.re().is_nan() || d.re() <= 0.0 {
            return None;
        }
        let ljj = d.sqrt();
        l[j][j] = ljj;
        for i in (j + 1)..N {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / ljj;
        }
    }
    Some(l)
}

/// Solves `L L^T x = b` in place.
pub fn cholesky_solve<T: Real, const N: usize>(l: &[[T; N]; N], b: &mut [T; N]) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in (i + 1)..N {
            s -= l[k][i] * b[k];
        }
        b[i] = s / l[i][i];
    }
}

/// Effective inertia `1 / (M^-1)_ii` of joint `i` from the Cholesky factor `l`
/// ([`crate::effective_inertia`]).
pub fn effective_inertia<T: Real, const N: usize>(l: &[[T; N]; N], i: usize) -> T {
    let mut y = [T::zero(); N];
    y[i] = T::cst(1.0) / l[i][i];
    let mut s2 = y[i] * y[i];
    for j in (i + 1)..N {
        let mut s = T::zero();
        for k in i..j {
            s -= l[j][k] * y[k];
        }
        y[j] = s / l[j][j];
        s2 += y[j] * y[j];
    }
    T::cst(1.0) / s2
}

/// Inverse dynamics with link forces at `poses`: `M(q) qdd + C(q, qd) qd + g(q) - sum J^T f`
/// (the base-coordinate RNEA of [`bias_and_mass`] with accelerations, without `M`; the
/// armature adds `a_i qdd_i`). Massless links add no force. `None` if a force names a link
/// `>= N`.
pub fn inverse_dynamics<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
    qd: &[T; N],
    qdd: &[T; N],
    forces: &[Force<T>],
    gravity: &Vector3<f64>,
) -> Option<[T; N]> {
    let z3 = [T::zero(); 3];
    let mut sw = [z3; N];
    let mut sv = [z3; N];
    let mut omega = [z3; N];
    let mut vel = [z3; N];
    let mut domega = [z3; N];
    let mut dvel = [z3; N];
    let mut f_ang = [z3; N];
    let mut f_lin = [z3; N];
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = &poses.joint_rot[i];
        let o = poses.joint_pos[i];
        let z = column(r, 2);
        let oz = cross(&o, &z);
        sw[i] = z;
        sv[i] = oz;
        let (wp, vp, awp, avp) = if b.parent == NO_PARENT {
            (z3, z3, z3, v3(&-gravity))
        } else {
            let k = b.parent;
            (omega[k], vel[k], domega[k], dvel[k])
        };
        let (zq, ozq) = (scale(&z, qd[i]), scale(&oz, qd[i]));
        let w = add(&wp, &zq);
        let v = add(&vp, &ozq);
        // a_i = a_p + v_i x (S_i qd_i) + S_i qdd_i
        let aw = add(&add(&awp, &cross(&w, &zq)), &scale(&z, qdd[i]));
        let av = add(
            &add(&add(&avp, &cross(&w, &ozq)), &cross(&v, &zq)),
            &scale(&oz, qdd[i]),
        );
        omega[i] = w;
        vel[i] = v;
        domega[i] = aw;
        dvel[i] = av;
        if b.mass == 0.0 {
            // A massless frame (its inertia is zero too: `Chain::new` checks it).
            continue;
        }
        let (m, h, io) = spatial_inertia(b, r, &o);
        let (pw, pv) = inertia_mul(m, &h, &io, &w, &v);
        let (fw, fv) = inertia_mul(m, &h, &io, &aw, &av);
        f_ang[i] = add(&add(&fw, &cross(&w, &pw)), &cross(&v, &pv));
        f_lin[i] = add(&fv, &cross(&w, &pv));
    }
    for f in forces {
        let x = poses.point(f.link, &f.point)?;
        f_ang[f.link] = sub(&f_ang[f.link], &cross(&x, &f.force));
        f_lin[f.link] = sub(&f_lin[f.link], &f.force);
    }
    let mut tau = [T::zero(); N];
    for i in (0..N).rev() {
        tau[i] =
            dot(&sw[i], &f_ang[i]) + dot(&sv[i], &f_lin[i]) + qdd[i] * chain.bodies[i].armature;
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            let (fa, fl) = (f_ang[i], f_lin[i]);
            f_ang[k] = add(&f_ang[k], &fa);
            f_lin[k] = add(&f_lin[k], &fl);
        }
    }
    Some(tau)
}

/// Solves `L L^T x = b` in place for a constant factor `l` (the tangents of a [`Real`] `b`
/// are solved for too: the solve is linear).
pub fn cholesky_solve_const<T: Real, const N: usize>(l: &[[f64; N]; N], b: &mut [T; N]) {
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= b[k] * l[i][k];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in (i + 1)..N {
            s -= b[k] * l[k][i];
        }
        b[i] = s / l[i][i];
    }
}

/// The real parts of poses.
pub fn poses_re<T: Real, const N: usize>(p: &Poses<T, N>) -> Poses<f64, N> {
    let v = |a: &V3<T>| [a[0].re(), a[1].re(), a[2].re()];
    let m = |a: &M3<T>| [v(&a[0]), v(&a[1]), v(&a[2])];
    Poses {
        joint_rot: core::array::from_fn(|i| m(&p.joint_rot[i])),
        joint_pos: core::array::from_fn(|i| v(&p.joint_pos[i])),
        link_rot: core::array::from_fn(|i| m(&p.link_rot[i])),
        link_pos: core::array::from_fn(|i| v(&p.link_pos[i])),
    }
}

/// Most link forces [`forward_dynamics_at`] takes.
pub const MAX_FORCES: usize = 8;

/// Forward dynamics `qdd = M^-1 (tau + extra - C qd - g + sum J^T f)` at `poses` (of `q`) and
/// `qd`, with its derivatives when `T` carries them. `extra` gets the Cholesky factor of
/// `M(q)` (real parts) and returns a torque that needs it (the walls' damping against
/// [`effective_inertia_at`]); returns `qdd` and that torque. `None` if a force names a link
/// `>= N`, more than [`MAX_FORCES`] forces are given or `M` is not positive-definite.
///
/// The derivatives are those of the inverse dynamics `ID(q, qd, qdd) = tau` at the solution
/// (the identity Carpentier and Mansard's analytic derivatives rest on):
/// `d qdd = M^-1 (d tau - d ID |_(qdd fixed))`. So `M` and its factor are formed and
/// solved in `f64` on the real parts, and only the inverse dynamics, one RNEA pass, runs in
/// `T`: the tangents never pass through the mass matrix or the factorisation.
pub fn forward_dynamics_at<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
    qd: &[T; N],
    tau: &[T; N],
    forces: &[Force<T>],
    gravity: &Vector3<f64>,
    extra: impl FnOnce(&[[f64; N]; N]) -> [T; N],
) -> Option<([T; N], [T; N])> {
    if forces.len() > MAX_FORCES {
        return None;
    }
    let re_poses = poses_re(poses);
    let re = |a: &V3<T>| [a[0].re(), a[1].re(), a[2].re()];
    let mut re_forces = [Force {
        link: 0,
        point: [0.0; 3],
        force: [0.0; 3],
    }; MAX_FORCES];
    for (r, f) in re_forces.iter_mut().zip(forces) {
        *r = Force {
            link: f.link,
            point: re(&f.point),
            force: re(&f.force),
        };
    }
    let qd_re: [f64; N] = core::array::from_fn(|i| qd[i].re());
    let (bias, m) = bias_and_mass(
        chain,
        &re_poses,
        &qd_re,
        &re_forces[..forces.len()],
        gravity,
    )?;
    let l = cholesky(&m)?;
    let e = extra(&l);
    let mut a: [f64; N] = core::array::from_fn(|i| tau[i].re() + e[i].re() - bias[i]);
    cholesky_solve(&l, &mut a);
    let qdd: [T; N] = core::array::from_fn(|i| T::cst(a[i]));
    let id = inverse_dynamics(chain, poses, qd, &qdd, forces, gravity)?;
    let mut r: [T; N] = core::array::from_fn(|i| tau[i] + e[i] - id[i]);
    cholesky_solve_const(&l, &mut r);
    Some((core::array::from_fn(|i| qdd[i] + r[i]), e))
}

/// The lower Cholesky factor of `M(q)` at `poses` (real parts, [`bias_and_mass`]'s CRBA);
/// `None` if `M` is not positive-definite.
pub fn mass_cholesky<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
) -> Option<[[f64; N]; N]> {
    let (_, m) = bias_and_mass(chain, &poses_re(poses), &[0.0; N], &[], &Vector3::zeros())?;
    cholesky(&m)
}

/// Effective inertia `1 / (M^-1)_ii` of joint `i` at `poses`, with its derivative when `T`
/// carries one, from the Cholesky factor `l` of `M(q)` (real parts): with `y = M^-1 e_i`,
/// `d (M^-1)_ii = -y^T dM y`, and `y^T M(q) y` is the inverse dynamics at zero speed and
/// gravity with accelerations `y`, dotted with `y`.
pub fn effective_inertia_at<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
    l: &[[f64; N]; N],
    i: usize,
) -> T {
    let mut y = [0.0; N];
    y[i] = 1.0;
    cholesky_solve(l, &mut y);
    let s2 = y[i];
    let yt: [T; N] = core::array::from_fn(|k| T::cst(y[k]));
    let zero = [T::zero(); N];
    // (Without forces the inverse dynamics always succeeds.)
    let my = inverse_dynamics(chain, poses, &zero, &yt, &[], &Vector3::zeros()).unwrap_or(zero);
    let mut ymy = T::zero();
    for k in 0..N {
        ymy += my[k] * y[k];
    }
    T::cst(1.0) / (T::cst(s2) - (ymy - ymy.re()))
}

/// [`forward_dynamics_at`] at `q` with no extra torque.
pub fn forward_dynamics<T: Real, const N: usize>(
    chain: &Chain<N>,
    q: &[T; N],
    qd: &[T; N],
    tau: &[T; N],
    forces: &[Force<T>],
    gravity: &Vector3<f64>,
) -> Option<[T; N]> {
    let poses = kinematics(chain, q);
    forward_dynamics_at(chain, &poses, qd, tau, forces, gravity, |_| [T::zero(); N]).map(|(a, _)| a)
}

/// Adds the joint torques `J_p^T f` of the force `f` (base frame) at the point `x` (base
/// frame) fixed on link `link` to `tau`: `z_j . ((x - o_j) x f)` for every joint `j` from
/// `link` to the base ([`crate::point_force_to_joint_torques`]).
pub fn add_force_torques<T: Real, const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<T, N>,
    link: usize,
    x: &V3<T>,
    f: &V3<T>,
    tau: &mut [T; N],
) {
    let mut j = link;
    while j < N {
        let z = column(&poses.joint_rot[j], 2);
        tau[j] += dot(&z, &cross(&sub(x, &poses.joint_pos[j]), f));
        j = chain.bodies[j].parent;
    }
}

/// Transposed use of a rotation: `m^T v` (public for the device code).
#[inline(always)]
pub fn mul_transpose<T: Real>(m: &M3<T>, v: &V3<T>) -> V3<T> {
    mul_tv(m, v)
}

/// A constant 3x3 matrix applied to a vector.
#[inline(always)]
pub fn mul_const<T: Real>(m: &Matrix3<f64>, v: &V3<T>) -> V3<T> {
    mul_cv(m, v)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::dual::Dual;
    use crate::{forward_dynamics_at_poses, forward_kinematics, leg, LinkForce, Workspace};
    use nalgebra::SVector;

    /// A deterministic sample `(q, qd, tau)` of the leg, number `k` (shared with the
    /// analytic derivatives' tests).
    pub(crate) fn sample(k: usize) -> ([f64; 8], [f64; 8], [f64; 8]) {
        let f = |i: usize, a: f64| ((i * 7 + k * 13) as f64 * a).sin();
        (
            core::array::from_fn(|i| 0.8 * f(i, 0.37)),
            core::array::from_fn(|i| 2.0 * f(i, 0.91)),
            core::array::from_fn(|i| 5.0 * f(i, 1.3)),
        )
    }

    #[test]
    fn in_f64_it_agrees_with_the_step_functions() {
        let chain = leg::table_i_leg().unwrap();
        let mut ws = Workspace::<8>::new();
        let g = Vector3::new(0.0, -9.81, 0.0);
        for k in 0..20 {
            let (q, qd, tau) = sample(k);
            let push = LinkForce {
                link: 5,
                point: Vector3::new(0.05, 0.01, -0.02),
                force: Vector3::new(3.0, -20.0, 1.0),
            };
            forward_kinematics(&chain, &mut ws, &SVector::from(q));
            let want = forward_dynamics_at_poses(
                &chain,
                &mut ws,
                &SVector::from(qd),
                &SVector::from(tau),
                &[push],
                &g,
            )
            .unwrap();
            let f = Force {
                link: push.link,
                point: v3::<f64>(&push.point),
                force: v3(&push.force),
            };
            let got = forward_dynamics(&chain, &q, &qd, &tau, &[f], &g).unwrap();
            for i in 0..8 {
                assert!((got[i] - want[i]).abs() < 1e-10 * (1.0 + want[i].abs()));
            }
            let p = kinematics(&chain, &q);
            for i in 0..8 {
                let lp = ws.link_pose(i).unwrap();
                assert!((re3(&p.link_pos[i]) - lp.translation).norm() < 1e-14);
            }
        }
    }

    #[test]
    fn dual_derivatives_match_central_differences() {
        let chain = leg::table_i_leg().unwrap();
        let g = Vector3::new(0.0, -9.81, 0.0);
        let fd = |q: &[f64; 8], qd: &[f64; 8], tau: &[f64; 8]| {
            forward_dynamics(&chain, q, qd, tau, &[], &g).unwrap()
        };
        for k in 0..10 {
            let (q, qd, tau) = sample(k);
            type D = Dual<24>;
            let qq: [D; 8] = core::array::from_fn(|i| D::variable(q[i], i));
            let qqd: [D; 8] = core::array::from_fn(|i| D::variable(qd[i], 8 + i));
            let tt: [D; 8] = core::array::from_fn(|i| D::variable(tau[i], 16 + i));
            let a = forward_dynamics(&chain, &qq, &qqd, &tt, &[], &g).unwrap();
            // Fourth-order central differences (step 1e-3): the foot joints' accelerations are
            // ill-conditioned enough that a second-order difference's rounding shows at 1e-5.
            for j in 0..24 {
                let at = |h: f64| {
                    let (mut q, mut qd, mut tau) = (q, qd, tau);
                    match j / 8 {
                        0 => q[j % 8] += h,
                        1 => qd[j % 8] += h,
                        _ => tau[j % 8] += h,
                    }
                    fd(&q, &qd, &tau)
                };
                let h = 1e-3;
                let (p2, p1, m1, m2) = (at(2.0 * h), at(h), at(-h), at(-2.0 * h));
                for i in 0..8 {
                    let c = (-p2[i] + 8.0 * p1[i] - 8.0 * m1[i] + m2[i]) / (12.0 * h);
                    let e = a[i].eps[j];
                    assert!(
                        (c - e).abs() < 1e-6 * (1.0 + e.abs()),
                        "{k} {i} {j}: {e} vs {c}"
                    );
                }
            }
        }
    }
}
