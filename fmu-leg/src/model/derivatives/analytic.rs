//! `A` and `B` of the leg by the analytic derivatives of the rigid body
//! ([`limb::rnea_derivatives`]) with the device terms' own derivatives chained in.
//!
//! At the forward-dynamics solution `ID(q, qd, qdd) = tau(x, u) + w(x) + sum_m J_m^T f_m`
//! (`tau` the joint torques: human, passive, residual damping, ALAS; `w` the walls; `f_m`
//! the band forces and the external force, at points fixed on their links), so
//!
//! `d qdd = M^-1 (d tau + d w + sum_m J_m^T d f_m - d ID)`,
//!
//! with `d ID` the inverse dynamics' derivative with the forces held fixed in the base frame
//! (which carries the turning of their points and of `J_m`). Each term's derivative is
//! taken where it is cheapest, and exact:
//! * `d ID / d(q, qd)`: [`limb::rnea_derivatives::rnea_derivatives`], in `f64`;
//! * `tau`: affine in `tau_human` (`B`'s columns `M^-1`), in the ALAS torque (a column of
//!   `M^-1`) and, joint by joint, in `q` and `qd` (stiffness and damping): closed form;
//! * the external force: `M^-1 J^T` for `f_ext` and `M^-1 (f x z_j) . R_l` for its point;
//! * the band forces `f_m`: the bands' own equations ([`LegModel::bands`]) in `Dual<10>`
//!   seeded with the anchor points' derivatives along the 8 joint angles (the point
//!   Jacobians, `z_k x (p - o_k)`) and with the wire and EAP states, then `J_m^T d f_m`;
//! * a wall in contact ([`wall_torque`] in `Dual<3>` over its joint's angle, speed and the
//!   effective inertia `1 / (M^-1)_ii`), with `d (1 / (M^-1)_ii) / d q_k = (y^T (dM/dq_k) y) /
//!   (M^-1)_ii^2`, `y = M^-1 e_i`, and `y^T (dM/dq_k) y` twice the pose derivative of the
//!   kinetic energy at joint speeds `y` ([`limb::rnea_derivatives::mass_quadratic_gradient`],
//!   one pass out and back, only while a wall is in contact);
//! * the device states' rates ([`LegModel::device_rates`]) in `Dual<6>` over the three
//!   states and their three commands.
//!
//! Every branch (a clamp, a wall's contact and clip, a lag's switch) is taken by the same
//! code on the same real parts as the forward-mode path, so the kinks' sides are the module
//! docs' ones.
// The matrix loops index joints, states and tangents together.
#![allow(clippy::needless_range_loop)]
use super::{wall_torque, LegModel, StateJacobians, NU};
use crate::devices::{SHANK, THIGH};
use crate::model::{Inputs, I_ALAS, I_EAP, I_SEBS, N, S};
use limb::derivatives::{self as ad, bias_and_mass, cholesky, cholesky_solve, Force, Poses, V3};
use limb::dual::Dual;
use limb::rnea_derivatives::{inverse_from_cholesky, mass_quadratic_gradient, rnea_derivatives};
use nalgebra::{SMatrix, Vector3};

/// Tangents of the band forces: the 8 joint angles, then the wire state and the EAP force.
const KB: usize = N + 2;

/// Column `c` of a rotation (rows first).
#[inline(always)]
fn col(r: &[[f64; 3]; 3], c: usize) -> Vector3<f64> {
    Vector3::new(r[0][c], r[1][c], r[2][c])
}

/// The joints from `link` to the base.
fn ancestors(chain: &limb::Chain<N>, link: usize) -> impl Iterator<Item = usize> + '_ {
    core::iter::successors((link < N).then_some(link), move |&j| {
        chain.parent(j).flatten()
    })
}

impl LegModel {
    /// The point `pt` (frame of `link`) in the base frame with its derivatives along the
    /// joint angles as the first `N` tangents (zero beyond the chain, as `Poses::point`).
    fn lifted_point(&self, poses: &Poses<f64, N>, link: usize, pt: &Vector3<f64>) -> V3<Dual<KB>> {
        let x = poses.point(link, &ad::v3(pt)).unwrap_or([0.0; 3]);
        let mut out = x.map(Dual::<KB>::constant);
        let xv = Vector3::from(x);
        for k in ancestors(&self.chain, link) {
            let d = col(&poses.joint_rot[k], 2).cross(&(xv - Vector3::from(poses.joint_pos[k])));
            for c in 0..3 {
                out[c].eps[k] = d[c];
            }
        }
        out
    }

    /// The exact `A = df/dx` and `B = df/du` at the current state with the inputs `u`, by the
    /// analytic derivatives of the rigid body with the device terms chained in (the formulas
    /// of the `analytic` submodule's docs); `Err` where the right-hand side fails (a mass
    /// matrix not positive-definite, a non-finite SMA rate).
    pub fn state_jacobians(&self, u: &Inputs) -> Result<StateJacobians, String> {
        self.analytic(u).map_err(|e| format!("derivatives: {e}"))
    }

    fn analytic(&self, u: &Inputs) -> Result<StateJacobians, String> {
        let p = &self.p;
        let x = &self.x;
        let chain = &self.chain;
        let q: [f64; N] = core::array::from_fn(|i| x[i]);
        let qd: [f64; N] = core::array::from_fn(|i| x[N + i]);
        let poses: Poses<f64, N> = ad::kinematics(chain, &q);
        let z: [Vector3<f64>; N] = core::array::from_fn(|j| col(&poses.joint_rot[j], 2));
        let o: [Vector3<f64>; N] = core::array::from_fn(|j| Vector3::from(poses.joint_pos[j]));

        // The bands, differentiated along q and the wire and EAP states.
        let (sebs, eapb) = (&p.sebs, &p.eapb);
        let anchors = [
            (THIGH, sebs.thigh_guide),
            (SHANK, sebs.shank_guide),
            (sebs.foot_link, sebs.foot_anchor),
            (eapb.thigh_link, eapb.thigh_anchor),
            (eapb.shank_link, eapb.shank_anchor),
        ];
        let points = anchors.map(|(l, pt)| self.lifted_point(&poses, l, &pt));
        let bands = self.bands(
            Dual::variable(x[I_SEBS], N),
            Dual::variable(x[I_EAP], N + 1),
            points,
        );
        let neg = |v: &V3<Dual<KB>>| v.map(|e| -e);
        let band_forces = [
            (anchors[2], bands.foot_vector),
            (anchors[1], bands.shank_vector),
            (anchors[0], bands.thigh_vector),
            (anchors[4], bands.eap_vector),
            (anchors[3], neg(&bands.eap_vector)),
        ];
        let mut forces = [Force {
            link: 0,
            point: [0.0; 3],
            force: [0.0; 3],
        }; 6];
        for (f, ((l, pt), v)) in forces.iter_mut().zip(&band_forces) {
            *f = Force {
                link: *l,
                point: ad::v3(pt),
                force: v.map(|e| e.re),
            };
        }
        let count = match u.f_ext_link {
            Some(l) => {
                forces[5] = Force {
                    link: l,
                    point: ad::v3(&u.f_ext_point),
                    force: ad::v3(&u.f_ext),
                };
                6
            }
            None => 5,
        };
        let forces = &forces[..count];

        // Joint torques and their (diagonal) derivatives.
        let mut tau = [0.0; N];
        let mut dtau_dq = [0.0; N];
        let mut dtau_dqd = [0.0; N];
        for i in 0..N {
            // The joint damper and, on a broken joint, the residual damping.
            let broken = p.limits_enabled && self.walls[i].is_broken();
            let residual = if broken {
                -qd[i] * self.walls[i].broken_damping
            } else {
                0.0
            };
            let passive = -(q[i] - p.q_relaxed[i]) * p.stiffness[i] - qd[i] * p.damping[i];
            tau[i] = u.tau_human[i] + passive + residual;
            dtau_dq[i] = -p.stiffness[i];
            dtau_dqd[i] = -p.damping[i];
            if broken {
                dtau_dqd[i] -= self.walls[i].broken_damping;
            }
        }
        tau[p.alas.joint] += x[I_ALAS];

        let not_pd = "mass matrix not positive-definite";
        let (bias, m) = bias_and_mass(chain, &poses, &qd, forces, &p.gravity)
            .ok_or("force beyond the chain")?;
        let l = cholesky(&m).ok_or(not_pd)?;

        // Walls: torque and derivatives along q (all joints, through the effective inertia)
        // and qd (own joint).
        let mut wall = [0.0; N];
        let mut dwall_dq = [[0.0; N]; N];
        let mut dwall_dqd = [0.0; N];
        if p.limits_enabled {
            for i in 0..N {
                let mut y = [0.0; N];
                let mut s2 = 0.0;
                let inertia = || {
                    y[i] = 1.0;
                    cholesky_solve(&l, &mut y);
                    s2 = y[i];
                    Dual::<3>::variable(1.0 / s2, 2)
                };
                let hit = wall_torque(
                    &self.walls[i],
                    Dual::<3>::variable(q[i], 0),
                    Dual::<3>::variable(qd[i], 1),
                    inertia,
                );
                let Some((_, Some(t))) = hit else { continue };
                wall[i] = t.re;
                dwall_dq[i][i] += t.eps[0];
                dwall_dqd[i] = t.eps[1];
                if t.eps[2] != 0.0 {
                    let g = mass_quadratic_gradient(chain, &poses, &y);
                    for k in 0..N {
                        dwall_dq[i][k] += t.eps[2] * g[k] / (s2 * s2);
                    }
                }
            }
        }

        // The accelerations, and the inverse dynamics' derivatives there.
        let mut qdd: [f64; N] = core::array::from_fn(|i| tau[i] + wall[i] - bias[i]);
        cholesky_solve(&l, &mut qdd);
        let id = rnea_derivatives(chain, &poses, &qd, &qdd, forces, &p.gravity)
            .ok_or("force beyond the chain")?;

        // Right-hand sides of M d qdd = ...: the 19 state columns, then f_ext and its point.
        let mut rhs = [[0.0; S + 6]; N];
        for j in 0..N {
            for k in 0..N {
                rhs[j][k] = dwall_dq[j][k] - id.d_q[j][k];
                rhs[j][N + k] = -id.d_qd[j][k];
            }
            rhs[j][j] += dtau_dq[j];
            rhs[j][N + j] += dtau_dqd[j] + dwall_dqd[j];
        }
        rhs[p.alas.joint][I_ALAS] = 1.0;
        // J_m^T d f_m of the bands (tangents: q, wire state, EAP force).
        for ((link, pt), v) in &band_forces {
            let xm = Vector3::from(poses.point(*link, &ad::v3(pt)).unwrap_or([0.0; 3]));
            for j in ancestors(chain, *link) {
                let jac = z[j].cross(&(xm - o[j]));
                for t in 0..KB {
                    let df = jac.x * v[0].eps[t] + jac.y * v[1].eps[t] + jac.z * v[2].eps[t];
                    let c = match t {
                        _ if t < N => t,
                        _ if t == N => I_SEBS,
                        _ => I_EAP,
                    };
                    rhs[j][c] += df;
                }
            }
        }
        // The external force: J^T for f_ext, (f x z_j) . R_l e_c for its point.
        if let Some(link) = u.f_ext_link.filter(|&l| l < N) {
            let xe = Vector3::from(
                poses
                    .point(link, &ad::v3(&u.f_ext_point))
                    .unwrap_or([0.0; 3]),
            );
            for j in ancestors(chain, link) {
                let jac = z[j].cross(&(xe - o[j]));
                let fz = u.f_ext.cross(&z[j]);
                for c in 0..3 {
                    rhs[j][S + c] = jac[c];
                    rhs[j][S + 3 + c] = fz.dot(&col(&poses.link_rot[link], c));
                }
            }
        }

        let m_inv = inverse_from_cholesky(&l);
        let mut a = SMatrix::<f64, S, S>::zeros();
        let mut b = SMatrix::<f64, S, NU>::zeros();
        for i in 0..N {
            a[(i, N + i)] = 1.0;
        }
        for r in 0..N {
            for c in 0..S + 6 {
                let mut sum = 0.0;
                for k in 0..N {
                    sum += m_inv[r][k] * rhs[k][c];
                }
                if c < S {
                    a[(N + r, c)] = sum;
                } else {
                    b[(N + r, N + 3 + (c - S))] = sum;
                }
            }
            for c in 0..N {
                b[(N + r, c)] = m_inv[r][c];
            }
        }

        // The device states' rates over the states and their commands.
        let d6 = |v: f64, k: usize| Dual::<6>::variable(v, k);
        let rates = self.device_rates(
            [d6(x[I_SEBS], 0), d6(x[I_ALAS], 1), d6(x[I_EAP], 2)],
            [d6(u.band_cmd, 3), d6(u.alas_cmd, 4), d6(u.eapb_v, 5)],
        )?;
        for (r, rate) in rates.iter().enumerate() {
            for c in 0..3 {
                a[(I_SEBS + r, I_SEBS + c)] = rate.eps[c];
                b[(I_SEBS + r, N + c)] = rate.eps[3 + c];
            }
        }
        Ok(StateJacobians { a, b })
    }
}
