//! Analytic derivatives of the inverse dynamics and, through them, of the forward dynamics,
//! in `f64` (Carpentier and Mansard, RSS 2018, "Analytical derivatives of rigid body dynamics
//! algorithms"; Pinocchio's `computeRNEADerivatives` and `computeABADerivatives`), for
//! revolute chains and trees.
//!
//! # The formulas
//!
//! Everything is in the base frame, spatial vectors at the base origin: joint `k`'s motion
//! axis `S_k = (z_k, o_k x z_k)`, body velocities `v_i = v_p + S_i qd_i`, accelerations
//! `a_i = a_p + Sd_i qd_i + S_i qdd_i` from `a_base = (0, -g)`, with `Sd_k = v_p x S_k` (the
//! axis' rate, `p` the parent). Body `i`'s spatial inertia `I_i`, momentum `h_i = I_i v_i`
//! and force `f_i = I_i a_i + v_i x* h_i - phi_i`, `phi_i` the link forces on it (a force
//! `f` fixed in the base frame at a point `p` fixed on the link: `phi = (p x f, f)`); `F_j`,
//! `I^c_j`, `B^c_j` the sums of `f_i`, `I_i`, `B_i` over the subtree of `j`, and
//! `tau_j = S_j . F_j + a_j qdd_j` (armature `a_j`).
//!
//! A change `dq_k` turns the subtree of `k` rigidly about `S_k`; differentiating the
//! recursion gives, with `Sdd_k = a_p x S_k + v_p x Sd_k` and the bilinear
//! `B_i m = v_i x* (I_i m) - I_i (v_i x m) + m x* h_i`:
//!
//! * `k` an ancestor of `j` or `j` itself:
//!   `d tau_j / d q_k = S_j . (B^c_j Sd_k + I^c_j Sdd_k) + e_j . z_k` and
//!   `d tau_j / d qd_k = S_j . (B^c_j S_k + 2 I^c_j Sd_k)`;
//! * `j` an ancestor of `k`:
//!   `d tau_j / d q_k = S_j . (S_k x* F_k + B^c_k Sd_k + I^c_k Sdd_k + x_k)` and
//!   `d tau_j / d qd_k = S_j . (B^c_k S_k + 2 I^c_k Sd_k)`;
//! * zero between joints on different branches.
//!
//! The link forces' terms (their points turn with the links, their directions stay in the
//! base frame): with the subtree sums `F^e_j = sum f`, `P_j = sum f p^T`, `s_j = sum p . f`,
//! `e_j = s_j z_j - P_j^T z_j + F^e_j x (o_j x z_j)` and
//! `x_k = (s_k z_k - P_k z_k, z_k x F^e_k)`.
//! `B_i` acts on the angular part of a motion only:
//! `B_i m = (B11_i m_w, -2 h_i,lin x m_w)` with
//! `B11_i = [w]x J - J [w]x - c v^T - v c^T + 2 (c . v) 1 - [h_i,ang]x` for `v_i = (w, v)`,
//! `I_i = (m, c, J)` (mass, first moment, rotational inertia at the origin). So every
//! derivative is one or two 6-vector dot products per pair of joints.
//!
//! The forward dynamics follow from the identity `ID(q, qd, qdd(q, qd, tau)) = tau` at the
//! solution: `d qdd / d(q, qd) = -M^-1 d ID / d(q, qd)` and `d qdd / d tau = M^-1`
//! ([`forward_dynamics_derivatives`]).
//!
//! ```
//! use limb::{leg, derivatives::kinematics};
//! use limb::rnea_derivatives::{forward_dynamics_derivatives, rnea_derivatives};
//! use nalgebra::Vector3;
//!
//! let chain = leg::table_i_leg().unwrap();
//! let g = Vector3::new(0.0, 0.0, -9.81);
//! let q = [0.1, -0.2, 0.5, -0.8, 0.1, 0.2, -0.3, 0.1];
//! let qd = [0.3; 8];
//! let fd = forward_dynamics_derivatives(&chain, &q, &qd, &[1.0; 8], &[], &g).unwrap();
//! // At the solution the inverse dynamics give back the torques ...
//! let id = rnea_derivatives(&chain, &kinematics(&chain, &q), &qd, &fd.qdd, &[], &g).unwrap();
//! assert!(id.tau.iter().all(|t| (t - 1.0).abs() < 1e-9));
//! // ... and d qdd/dq = -M^-1 d ID/dq: M d qdd/dq + d ID/dq = 0.
//! let m = limb::crba(&chain, &mut limb::Workspace::new(), &q.into());
//! for j in 0..8 {
//!     for k in 0..8 {
//!         let r: f64 = (0..8).map(|l| m[(j, l)] * fd.d_q[l][k]).sum::<f64>() + id.d_q[j][k];
//!         assert!(r.abs() < 1e-9);
//!     }
//! }
//! ```
//!
//! Allocation-free: everything is on the stack.
// The matrix loops index several arrays together, as in `crate::dynamics`.
#![allow(clippy::needless_range_loop)]
use crate::chain::{Chain, NO_PARENT};
use crate::derivatives::{bias_and_mass, cholesky, cholesky_solve, kinematics, Force, Poses};
use nalgebra::{Matrix3, Vector3};

type V = Vector3<f64>;
type M = Matrix3<f64>;

/// A spatial motion `(w, v)` (angular, linear at the base origin).
#[derive(Clone, Copy)]
struct Motion {
    w: V,
    v: V,
}

/// A spatial force `(n, f)` (moment at the base origin, force).
#[derive(Clone, Copy)]
struct Wrench {
    n: V,
    f: V,
}

impl Motion {
    const ZERO: Motion = Motion {
        w: V::new(0.0, 0.0, 0.0),
        v: V::new(0.0, 0.0, 0.0),
    };
    /// `self x m`.
    #[inline(always)]
    fn cross(&self, m: &Motion) -> Motion {
        Motion {
            w: self.w.cross(&m.w),
            v: self.w.cross(&m.v) + self.v.cross(&m.w),
        }
    }
    /// `self x* f`.
    #[inline(always)]
    fn cross_f(&self, f: &Wrench) -> Wrench {
        Wrench {
            n: self.w.cross(&f.n) + self.v.cross(&f.f),
            f: self.w.cross(&f.f),
        }
    }
    #[inline(always)]
    fn dot(&self, f: &Wrench) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
    #[inline(always)]
    fn axpy(&self, s: f64, m: &Motion) -> Motion {
        Motion {
            w: self.w + m.w * s,
            v: self.v + m.v * s,
        }
    }
}

impl Wrench {
    const ZERO: Wrench = Wrench {
        n: V::new(0.0, 0.0, 0.0),
        f: V::new(0.0, 0.0, 0.0),
    };
    #[inline(always)]
    fn add(&self, o: &Wrench) -> Wrench {
        Wrench {
            n: self.n + o.n,
            f: self.f + o.f,
        }
    }
}

/// A spatial inertia at the base origin: mass, first moment `m c`, rotational inertia.
#[derive(Clone, Copy)]
struct Inertia {
    m: f64,
    c: V,
    j: M,
}

impl Inertia {
    const ZERO: Inertia = Inertia {
        m: 0.0,
        c: V::new(0.0, 0.0, 0.0),
        j: M::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };
    /// `I (w, v) = (J w + c x v, m v - c x w)`.
    #[inline(always)]
    fn mul(&self, m: &Motion) -> Wrench {
        Wrench {
            n: self.j * m.w + self.c.cross(&m.v),
            f: m.v * self.m - self.c.cross(&m.w),
        }
    }
}

/// `[a]x`, the cross-product matrix.
#[inline(always)]
fn skew(a: &V) -> M {
    M::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The inverse dynamics `tau = ID(q, qd, qdd)` with its partial derivatives (row `j`, column
/// `k`: `d tau_j / d q_k`, `d tau_j / d qd_k`); `d tau / d qdd` is the mass matrix.
#[derive(Clone, Copy, Debug)]
pub struct RneaDerivatives<const N: usize> {
    /// `ID(q, qd, qdd)` (N.m).
    pub tau: [f64; N],
    /// `d ID / d q`.
    pub d_q: [[f64; N]; N],
    /// `d ID / d qd`.
    pub d_qd: [[f64; N]; N],
}

/// The inverse dynamics at `poses` (of `q`), `qd`, `qdd` with the link forces `forces` (as
/// [`crate::derivatives::inverse_dynamics`]: `M qdd + C qd + g - sum J^T f`, each force fixed
/// in the base frame at a point fixed on its link) and their derivatives with respect to `q`
/// and `qd` (the module's formulas). `None` if a force names a link `>= N`.
pub fn rnea_derivatives<const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<f64, N>,
    qd: &[f64; N],
    qdd: &[f64; N],
    forces: &[Force<f64>],
    gravity: &Vector3<f64>,
) -> Option<RneaDerivatives<N>> {
    let mut s = [Motion::ZERO; N];
    let mut sd = [Motion::ZERO; N];
    let mut sdd = [Motion::ZERO; N];
    let mut vel = [Motion::ZERO; N];
    let mut acc = [Motion::ZERO; N];
    // Subtree sums: inertia, B11, linear momentum, net force, link forces (F^e, P, s).
    let mut ic = [Inertia::ZERO; N];
    let mut b11 = [M::zeros(); N];
    let mut mom = [V::zeros(); N];
    let mut force = [Wrench::ZERO; N];
    let mut fe = [V::zeros(); N];
    let mut pe = [M::zeros(); N];
    let mut se = [0.0; N];
    let base_acc = Motion {
        w: V::zeros(),
        v: -gravity,
    };
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = &poses.joint_rot[i];
        let z = V::new(r[0][2], r[1][2], r[2][2]);
        let o = V::from(poses.joint_pos[i]);
        let si = Motion {
            w: z,
            v: o.cross(&z),
        };
        let (vp, ap) = if b.parent == NO_PARENT {
            (Motion::ZERO, base_acc)
        } else {
            (vel[b.parent], acc[b.parent])
        };
        let sdi = vp.cross(&si);
        let v = vp.axpy(qd[i], &si);
        let a = ap.axpy(qd[i], &sdi).axpy(qdd[i], &si);
        let cross_a = ap.cross(&si);
        let cross_v = vp.cross(&sdi);
        sdd[i] = Motion {
            w: cross_a.w + cross_v.w,
            v: cross_a.v + cross_v.v,
        };
        s[i] = si;
        sd[i] = sdi;
        vel[i] = v;
        acc[i] = a;
        if b.mass == 0.0 {
            // A massless frame (its inertia is zero too: `Chain::new` checks it).
            continue;
        }
        let (m, c, j) = crate::derivatives::spatial_inertia(b, r, &poses.joint_pos[i]);
        let inertia = Inertia {
            m,
            c: V::from(c),
            j: M::from_fn(|k, l| j[k][l]),
        };
        let h = inertia.mul(&v);
        let f = inertia.mul(&a).add(&v.cross_f(&h));
        let cv = inertia.c * v.v.transpose();
        b11[i] = skew(&v.w) * inertia.j - inertia.j * skew(&v.w) - cv - cv.transpose()
            + M::from_diagonal_element(2.0 * inertia.c.dot(&v.v))
            - skew(&h.n);
        mom[i] = h.f;
        force[i] = f;
        ic[i] = inertia;
    }
    for lf in forces {
        let x = V::from(poses.point(lf.link, &lf.point)?);
        let f = V::from(lf.force);
        let l = lf.link;
        force[l].n -= x.cross(&f);
        force[l].f -= f;
        fe[l] += f;
        pe[l] += f * x.transpose();
        se[l] += x.dot(&f);
    }
    // Backward: the subtree sums.
    let mut out = RneaDerivatives {
        tau: [0.0; N],
        d_q: [[0.0; N]; N],
        d_qd: [[0.0; N]; N],
    };
    for i in (0..N).rev() {
        out.tau[i] = s[i].dot(&force[i]) + qdd[i] * chain.bodies[i].armature;
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            force[k] = force[k].add(&force[i]);
            ic[k] = Inertia {
                m: ic[k].m + ic[i].m,
                c: ic[k].c + ic[i].c,
                j: ic[k].j + ic[i].j,
            };
            b11[k] += b11[i];
            mom[k] += mom[i];
            fe[k] += fe[i];
            pe[k] += pe[i];
            se[k] += se[i];
        }
    }
    // Per joint: beta_j = B^c_j^T S_j (angular part; the linear part is zero), gamma_j =
    // I^c_j S_j, e_j; per joint k: Pi_k (q) and Omega_k (qd) for the ancestors of k.
    for j in 0..N {
        let (z, oz) = (s[j].w, s[j].v);
        let beta = b11[j].transpose() * z + mom[j].cross(&oz) * 2.0;
        let gamma = ic[j].mul(&s[j]);
        let e = z * se[j] - pe[j].transpose() * z + fe[j].cross(&oz);
        // Pi_j and Omega_j, for the ancestors of j.
        let bsd = Wrench {
            n: b11[j] * sd[j].w,
            f: mom[j].cross(&sd[j].w) * -2.0,
        };
        let isdd = ic[j].mul(&sdd[j]);
        let sf = s[j].cross_f(&force[j]);
        let pi = Wrench {
            n: sf.n + bsd.n + isdd.n + z * se[j] - pe[j] * z,
            f: sf.f + bsd.f + isdd.f + z.cross(&fe[j]),
        };
        let isd = ic[j].mul(&sd[j]);
        let omega = Wrench {
            n: b11[j] * z + isd.n * 2.0,
            f: mom[j].cross(&z) * -2.0 + isd.f * 2.0,
        };
        // k runs over j and its ancestors.
        let mut k = j;
        while k != NO_PARENT {
            out.d_q[j][k] = beta.dot(&sd[k].w) + s_dot(&gamma, &sdd[k]) + e.dot(&s[k].w);
            out.d_qd[j][k] = beta.dot(&s[k].w) + 2.0 * s_dot(&gamma, &sd[k]);
            if k != j {
                out.d_q[k][j] = s[k].dot(&pi);
                out.d_qd[k][j] = s[k].dot(&omega);
            }
            k = chain.bodies[k].parent;
        }
    }
    Some(out)
}

#[inline(always)]
fn s_dot(f: &Wrench, m: &Motion) -> f64 {
    m.dot(f)
}

/// The gradient along `q` of the quadratic form `y^T M(q) y` at `poses` (of `q`), `y` held:
/// twice the pose derivative of the kinetic energy at joint speeds `y`. With the body
/// speeds `u_i = u_p + S_i y_i` and the subtree sums `H_k` of the momenta `I_i u_i`, turning
/// the subtree of `k` gives `d (y^T M y) / d q_k = 2 (u_p x S_k) . H_k` (`p` the parent of
/// `k`, `u_p = 0` at the base): one pass out and one back, where the full
/// [`rnea_derivatives`] at zero speed and gravity with accelerations `y` gives the same as
/// `y^T d ID / d q` for a pass over every pair of joints. The armature adds `a_i y_i^2`,
/// which does not depend on `q`.
pub fn mass_quadratic_gradient<const N: usize>(
    chain: &Chain<N>,
    poses: &Poses<f64, N>,
    y: &[f64; N],
) -> [f64; N] {
    let mut s = [Motion::ZERO; N];
    let mut vel = [Motion::ZERO; N];
    let mut mom = [Wrench::ZERO; N];
    for i in 0..N {
        let b = &chain.bodies[i];
        let r = &poses.joint_rot[i];
        let z = V::new(r[0][2], r[1][2], r[2][2]);
        let o = V::from(poses.joint_pos[i]);
        s[i] = Motion {
            w: z,
            v: o.cross(&z),
        };
        let vp = if b.parent == NO_PARENT {
            Motion::ZERO
        } else {
            vel[b.parent]
        };
        vel[i] = vp.axpy(y[i], &s[i]);
        if b.mass != 0.0 {
            let (m, c, j) = crate::derivatives::spatial_inertia(b, r, &poses.joint_pos[i]);
            let inertia = Inertia {
                m,
                c: V::from(c),
                j: M::from_fn(|k, l| j[k][l]),
            };
            mom[i] = inertia.mul(&vel[i]);
        }
    }
    for i in (0..N).rev() {
        let k = chain.bodies[i].parent;
        if k != NO_PARENT {
            mom[k] = mom[k].add(&mom[i]);
        }
    }
    core::array::from_fn(|k| {
        let p = chain.bodies[k].parent;
        if p == NO_PARENT {
            0.0
        } else {
            2.0 * vel[p].cross(&s[k]).dot(&mom[k])
        }
    })
}

/// The forward dynamics with their derivatives ([`forward_dynamics_derivatives`]).
#[derive(Clone, Copy, Debug)]
pub struct ForwardDynamicsDerivatives<const N: usize> {
    /// `qdd = M^-1 (tau - C qd - g + sum J^T f)` (rad/s^2).
    pub qdd: [f64; N],
    /// `d qdd / d q` (row: joint of `qdd`, column: joint of `q`).
    pub d_q: [[f64; N]; N],
    /// `d qdd / d qd`.
    pub d_qd: [[f64; N]; N],
    /// `d qdd / d tau = M^-1`.
    pub m_inv: [[f64; N]; N],
}

/// `M^-1` from the Cholesky factor `l` of `M`.
pub fn inverse_from_cholesky<const N: usize>(l: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut inv = [[0.0; N]; N];
    for c in 0..N {
        let mut e = [0.0; N];
        e[c] = 1.0;
        cholesky_solve(l, &mut e);
        for r in 0..N {
            inv[r][c] = e[r];
        }
    }
    inv
}

/// The forward dynamics at `q`, `qd`, `tau` with the link forces `forces` (held fixed, as in
/// [`rnea_derivatives`]) and their derivatives with respect to `q`, `qd` and `tau` (what
/// Pinocchio's `computeABADerivatives` gives): `qdd` solved with the Cholesky factor of
/// `M(q)`, then `d qdd / d(q, qd) = -M^-1 d ID / d(q, qd)` at that `qdd`. `None` if a force
/// names a link `>= N` or `M` is not positive-definite.
pub fn forward_dynamics_derivatives<const N: usize>(
    chain: &Chain<N>,
    q: &[f64; N],
    qd: &[f64; N],
    tau: &[f64; N],
    forces: &[Force<f64>],
    gravity: &Vector3<f64>,
) -> Option<ForwardDynamicsDerivatives<N>> {
    let poses = kinematics(chain, q);
    let (bias, m) = bias_and_mass(chain, &poses, qd, forces, gravity)?;
    let l = cholesky(&m)?;
    let mut qdd: [f64; N] = core::array::from_fn(|i| tau[i] - bias[i]);
    cholesky_solve(&l, &mut qdd);
    let id = rnea_derivatives(chain, &poses, qd, &qdd, forces, gravity)?;
    let m_inv = inverse_from_cholesky(&l);
    let mut out = ForwardDynamicsDerivatives {
        qdd,
        d_q: [[0.0; N]; N],
        d_qd: [[0.0; N]; N],
        m_inv,
    };
    for r in 0..N {
        for c in 0..N {
            let (mut dq, mut dqd) = (0.0, 0.0);
            for k in 0..N {
                dq -= m_inv[r][k] * id.d_q[k][c];
                dqd -= m_inv[r][k] * id.d_qd[k][c];
            }
            out.d_q[r][c] = dq;
            out.d_qd[r][c] = dqd;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{DhRow, JointSpec, LinkInertia};
    use crate::derivatives::tests::sample;
    use crate::derivatives::{forward_dynamics, inverse_dynamics};
    use crate::dual::Dual;
    use crate::leg;
    use nalgebra::Matrix3;

    fn forces(k: usize) -> [Force<f64>; 3] {
        let f = |i: usize| ((i * 5 + k * 11) as f64 * 0.71).sin();
        core::array::from_fn(|m| Force {
            link: [7, 5, 2][m],
            point: [0.05 * f(m), 0.03 * f(m + 1), -0.1 * f(m + 2)],
            force: [20.0 * f(m + 3), -15.0 * f(m + 4), 10.0 * f(m + 5)],
        })
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
    }

    /// The inverse dynamics in `Dual<K>` (`K = 2 N`) seeded with `q` and `qd`, the forces
    /// held.
    fn dual_rnea<const N: usize, const K: usize>(
        chain: &Chain<N>,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
        fs: &[Force<f64>],
        g: &Vector3<f64>,
    ) -> [Dual<K>; N] {
        let qq: [Dual<K>; N] = core::array::from_fn(|i| Dual::variable(q[i], i));
        let vv: [Dual<K>; N] = core::array::from_fn(|i| Dual::variable(qd[i], N + i));
        let aa: [Dual<K>; N] = core::array::from_fn(|i| Dual::constant(qdd[i]));
        let df: Vec<Force<Dual<K>>> = fs
            .iter()
            .map(|f| Force {
                link: f.link,
                point: f.point.map(Dual::constant),
                force: f.force.map(Dual::constant),
            })
            .collect();
        let poses = kinematics(chain, &qq);
        inverse_dynamics(chain, &poses, &vv, &aa, &df, g).unwrap()
    }

    fn check<const N: usize, const K: usize>(
        chain: &Chain<N>,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
        fs: &[Force<f64>],
        g: &Vector3<f64>,
    ) {
        let want = dual_rnea::<N, K>(chain, q, qd, qdd, fs, g);
        let got = rnea_derivatives(chain, &kinematics(chain, q), qd, qdd, fs, g).unwrap();
        for j in 0..N {
            assert!(close(got.tau[j], want[j].re, 1e-12), "tau {j}");
            for c in 0..N {
                let (dq, dqd) = (want[j].eps[c], want[j].eps[N + c]);
                let (gq, gqd) = (got.d_q[j][c], got.d_qd[j][c]);
                assert!(close(gq, dq, 1e-12), "dq {j} {c}: {gq} vs {dq}");
                assert!(close(gqd, dqd, 1e-12), "dqd {j} {c}: {gqd} vs {dqd}");
            }
        }
    }

    #[test]
    fn rnea_derivatives_match_the_dual_numbers() {
        let chain = leg::table_i_leg().unwrap();
        for k in 0..40 {
            let g = if k % 2 == 0 {
                Vector3::new(0.0, -9.81, 0.0)
            } else {
                Vector3::zeros()
            };
            let (q, qd, qdd) = sample(k);
            let fs = forces(k);
            check::<8, 16>(&chain, &q, &qd, &qdd, &fs[..k % 4], &g);
        }
    }

    #[test]
    fn rnea_derivatives_of_a_tree_match_the_dual_numbers() {
        // Two branches on one root (0 -> 1 -> 2 and 0 -> 3 -> 4), with offsets and twists,
        // so the derivatives between the branches are zero and the others are not.
        let link = |m: f64, c: [f64; 3]| {
            LinkInertia::new(
                m,
                Vector3::from(c),
                Matrix3::new(0.03, 0.001, 0.0, 0.001, 0.04, 0.002, 0.0, 0.002, 0.05),
            )
        };
        let specs = [
            JointSpec::modified_dh(
                "a",
                None,
                DhRow::new(0.0, 0.0, 0.0, 0.1),
                link(2.0, [0.1, 0.0, 0.02]),
            ),
            JointSpec::modified_dh(
                "b",
                Some(0),
                DhRow::new(1.2, 0.3, 0.2, 0.0),
                link(1.5, [0.05, 0.1, 0.0]),
            ),
            JointSpec::modified_dh(
                "c",
                Some(1),
                DhRow::new(-0.5, 0.2, 0.0, 0.05),
                link(1.0, [0.0, 0.03, 0.1]),
            ),
            JointSpec::modified_dh(
                "d",
                Some(0),
                DhRow::new(0.7, 0.1, -0.4, 0.2),
                link(0.8, [0.02, 0.0, 0.05]),
            ),
            JointSpec::modified_dh(
                "e",
                Some(3),
                DhRow::new(-1.5, 0.25, 0.0, 0.0),
                link(0.5, [0.1, 0.02, 0.0]),
            ),
        ];
        let chain = Chain::<5>::new(&specs).unwrap();
        let fs = [
            Force {
                link: 2,
                point: [0.1, 0.0, 0.02],
                force: [3.0, -4.0, 1.0],
            },
            Force {
                link: 4,
                point: [0.0, 0.05, 0.0],
                force: [-2.0, 1.0, 5.0],
            },
        ];
        for k in 0..10 {
            let (q, qd, qdd) = sample(k);
            let (q, qd, qdd) = (
                core::array::from_fn(|i| q[i]),
                core::array::from_fn(|i| qd[i]),
                core::array::from_fn(|i| qdd[i]),
            );
            check::<5, 10>(&chain, &q, &qd, &qdd, &fs, &Vector3::new(0.0, 0.0, -9.81));
            let d = rnea_derivatives(
                &chain,
                &kinematics(&chain, &q),
                &qd,
                &qdd,
                &fs,
                &Vector3::zeros(),
            )
            .unwrap();
            assert_eq!(d.d_q[2][4], 0.0);
            assert_eq!(d.d_qd[4][1], 0.0);
            assert!(d.d_q[0][4] != 0.0 && d.d_q[4][0] != 0.0);
        }
    }

    #[test]
    fn the_mass_quadratic_gradient_is_y_times_the_zero_speed_derivative() {
        let chain = leg::table_i_leg().unwrap();
        for k in 0..20 {
            let (q, _, y) = sample(k);
            let poses = kinematics(&chain, &q);
            let got = mass_quadratic_gradient(&chain, &poses, &y);
            let d =
                rnea_derivatives(&chain, &poses, &[0.0; 8], &y, &[], &Vector3::zeros()).unwrap();
            let scale = got.iter().fold(1e-300f64, |a, g| a.max(g.abs()));
            for c in 0..8 {
                let want: f64 = (0..8).map(|r| y[r] * d.d_q[r][c]).sum();
                assert!(
                    (got[c] - want).abs() <= 1e-12 * scale,
                    "{k} {c}: {} vs {want}",
                    got[c]
                );
            }
            assert_eq!(
                got[0], 0.0,
                "the first joint turns the whole leg: M does not change"
            );
        }
    }

    #[test]
    fn forward_dynamics_derivatives_match_the_dual_numbers_and_differences() {
        let chain = leg::table_i_leg().unwrap();
        let g = Vector3::new(0.0, -9.81, 0.0);
        type D = Dual<24>;
        for k in 0..20 {
            let (q, qd, tau) = sample(k);
            let fs = forces(k);
            let nf = k % 4;
            let got = forward_dynamics_derivatives(&chain, &q, &qd, &tau, &fs[..nf], &g).unwrap();
            let qq: [D; 8] = core::array::from_fn(|i| D::variable(q[i], i));
            let vv: [D; 8] = core::array::from_fn(|i| D::variable(qd[i], 8 + i));
            let tt: [D; 8] = core::array::from_fn(|i| D::variable(tau[i], 16 + i));
            let df: Vec<Force<D>> = fs[..nf]
                .iter()
                .map(|f| Force {
                    link: f.link,
                    point: f.point.map(D::constant),
                    force: f.force.map(D::constant),
                })
                .collect();
            let want = forward_dynamics(&chain, &qq, &vv, &tt, &df, &g).unwrap();
            let scale = want
                .iter()
                .flat_map(|d| d.eps.iter())
                .fold(0.0f64, |a, e| a.max(e.abs()));
            for r in 0..8 {
                assert!(
                    close(got.qdd[r], want[r].re, 1e-9),
                    "{k} {r}: {} vs {}",
                    got.qdd[r],
                    want[r].re
                );
                for c in 0..8 {
                    for (g, w) in [
                        (got.d_q[r][c], want[r].eps[c]),
                        (got.d_qd[r][c], want[r].eps[8 + c]),
                        (got.m_inv[r][c], want[r].eps[16 + c]),
                    ] {
                        assert!((g - w).abs() <= 1e-12 * scale, "{k} {r} {c}: {g} vs {w}");
                    }
                }
            }
            // And against central differences of the f64 forward dynamics (fourth order, as
            // `crate::derivatives`' test: the foot joints' accelerations are ill-conditioned,
            // so the differences' own error is about 1e-6 at some states).
            if k >= 10 {
                continue;
            }
            let fd = |q: &[f64; 8], qd: &[f64; 8]| {
                let f: Vec<Force<f64>> = fs[..nf].to_vec();
                forward_dynamics(&chain, q, qd, &tau, &f, &g).unwrap()
            };
            let h = 1e-3;
            for c in 0..16 {
                let at = |d: f64| {
                    let (mut q, mut qd) = (q, qd);
                    if c < 8 {
                        q[c] += d;
                    } else {
                        qd[c - 8] += d;
                    }
                    fd(&q, &qd)
                };
                let (p2, p1, m1, m2) = (at(2.0 * h), at(h), at(-h), at(-2.0 * h));
                for r in 0..8 {
                    let diff = (-p2[r] + 8.0 * p1[r] - 8.0 * m1[r] + m2[r]) / (12.0 * h);
                    let e = if c < 8 {
                        got.d_q[r][c]
                    } else {
                        got.d_qd[r][c - 8]
                    };
                    assert!(
                        (diff - e).abs() < 1e-6 * (1.0 + e.abs()),
                        "{k} {r} {c}: {e} vs {diff}"
                    );
                }
            }
        }
    }
}
