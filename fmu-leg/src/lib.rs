//! `Leg.fmu`: the astronaut leg of the STAMAS simulator (section II-A of the paper) with the
//! leg exercise device of its Fig. 2.
//!
//! # Model
//!
//! An 8-joint serial chain (Table I as Craig's modified DH, Table II masses and inertias),
//! built by [`limb`] from the FMI parameters (defaults in `resources/leg.toml`). With
//! `q, qd` the joint angles and velocities, equation (1) of the paper,
//!
//! ```text
//! M(q) qdd + C(q, qd) qd + g(q) = tau_human + tau_device + tau_passive + tau_wall + tau_ext
//! ```
//!
//! * `tau_passive_i = -k_i (q_i - q_relaxed_i) - d_i qd_i`, `d_i = zeta_i 2 sqrt(k_i M_ii(q_start))`;
//! * `tau_wall_i`: one-sided spring-damper walls at `q_lower_i`, `q_upper_i`,
//!   `-K_i x - B_i qd_i` while the penetration `x != 0`, clipped so that a wall never pulls,
//!   critically damped against the joint's effective inertia at the current pose
//!   (`B_i = 2 sqrt(K_i / (M^-1)_ii(q))`); a wall whose *elastic* torque `K_i |x|` exceeds
//!   `break_torque_i` breaks and no longer acts (a `logEvents` message names the joint);
//! * `tau_device`: the link forces of the device through the Jacobian transpose, plus ALAS.
//!   The elastic band (SEBS) runs from a waist anchor over two guides behind the knee (thigh,
//!   shank) to a foot anchor; its path length `L` gives the tension
//!   `F = F_sma clamp((L - L_rest) / (L_full - L_rest), 0, 1)`, at each guide the force is the
//!   vector sum of the band on either side; `F_sma` follows `band_force_command` through the
//!   SMA actuator model `sebs.model` chooses: 2 (default) SMA wires with hysteresis
//!   ([`limb::SmaWire`]: wire temperature, Liang–Rogers phase fraction, force-loop driver),
//!   1 a lag (fast heating, slow cooling). ALAS is an SMA-lagged torque on the ankle
//!   ab/adduction. EAPB is a dielectric-elastomer band behind the knee, tension
//!   `max(0, k (L_e - L_0) - F_M)`: the voltage's electrostatic force `F_M` (lag towards
//!   `gain V^2`) lowers it;
//! * `tau_ext = J_p^T f_ext` for the external force `f_ext` at a point of link `f_ext_link`.
//!
//! The state `x = [q; qd; s_sebs; tau_alas; F_eap]` (19; `s_sebs` the SEBS actuator's state, the
//! wire temperature or the lag's `F_sma`, plus the wire's transformation history as discrete
//! state) is integrated inside `doStep` by
//! the integrator the parameter `solver` names. 1 (default): [`limb::rk4_grid`] on a fixed
//! grid: a communication step `h` is split into `ceil(h / max_step)` equal steps
//! ([`limb::grid_steps`]: up to a relative 1e-9, so rounding never adds a step), so
//! communication steps that are multiples of `max_step` give the same result; walls are
//! checked for breaking after every internal step. 2: [`limb::Dopri5`], adaptive, relative
//! tolerance `solver_tolerance`, steps up to `max_step`, with each wall's break
//! (`break_torque_i - K_i |x_i|`), contact and release (`q_i - q_lower_i`,
//! `q_upper_i - q_i`) located as events at which the walls are updated.
//!
//! ```
//! use fmi_core::{CollectCtx, Meta, Model};
//! use leg::Leg;
//! let meta = Meta::<Leg>::build().unwrap(); // declares once, parses leg.toml once
//! let mut v = meta.defaults.clone();
//! let mut leg = meta.model(&v).unwrap();
//! let mut ctx = CollectCtx::default();
//! leg.initialize(&mut v, &mut ctx).unwrap();
//! // Straight leg: the ankle (joint 5 origin, `origin[5,2]`) is 0.393 + 0.363 m below the
//! // hip, along -y.
//! let ankle_y = meta.vars.origin.at(4, 1).get(&v);
//! assert!((ankle_y + 0.756).abs() < 1e-12);
//! leg.do_step(&mut v, 0.0, 0.01, &mut ctx).unwrap();
//! ```
//!
//! # Crate layout
//!
//! * [`model`]: the physics ([`LegModel`]: parameters, right-hand side, walls, state and the
//!   two integrators), free of FMI;
//! * [`devices`]: SEBS, ALAS and EAPB, their parameters and lines of action;
//! * [`fmu`]: the variable table ([`Vars`]), reading [`fmi_core::Values`] into the
//!   model's parameters and inputs, writing the outputs, and the [`fmi_core::Model`] impl
//!   ([`Leg`]).
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod body;
pub mod devices;
pub mod exchange;
pub mod fmu;
pub mod model;

pub use fmu::{joint_specs, Leg, SolverItem, Vars, RANGE_OF_MOTION_LOWER, RANGE_OF_MOTION_UPPER};
pub use model::{
    Inputs, JointVector, LegModel, LegParams, Parts, Solver, State, JOINT_NAMES, N, S,
};

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_broken;
#[cfg(test)]
mod tests_interface;
#[cfg(test)]
mod tests_sma;
fmi2::export_fmi2!(Leg, ModelExchange);
fmi3::export_fmi3!(Leg, ModelExchange);
