//! # limb — kinematics and dynamics of the STAMAS leg and hand
//!
//! A plain Rust library (no FMI) implementing everything sections II and III-B of the
//! STAMAS simulator paper need: a kinematic tree of revolute joints described by DH rows
//! or explicit transforms, forward kinematics, geometric Jacobians, force/wrench to joint
//! torque mapping, recursive Newton–Euler inverse dynamics (RNEA), the composite rigid body
//! mass matrix (CRBA), forward dynamics, energies, passive joint models (spring-damper,
//! one-sided breakable joint-limit walls), actuator lags (SMA, EAP), an SMA wire model with
//! hysteresis (thermal model and Liang–Rogers phase kinetics) and integrators
//! (fixed-step RK4 and adaptive Dormand–Prince 5(4) with event location).
//!
//! The design follows Pinocchio's Model/Data split: a constant, validated [`Chain`] and a
//! mutable, preallocated [`Workspace`]; the algorithms are free functions. No per-step call
//! allocates on the heap.
//!
//! ```
//! use limb::{leg, Workspace, forward_kinematics, rnea, crba, forward_dynamics};
//! use nalgebra::{SVector, Vector3};
//!
//! let chain = leg::table_i_leg().unwrap();
//! let mut ws = Workspace::<8>::new();
//! let q = SVector::<f64, 8>::zeros();
//! let qd = SVector::<f64, 8>::zeros();
//! let g = Vector3::new(0.0, 0.0, -9.81);
//! forward_kinematics(&chain, &mut ws, &q);
//! let knee = ws.link_pose(3).unwrap();          // frame 4 (index 3): the knee
//! assert!((knee.translation.norm() - 0.393).abs() < 1e-12);
//! let tau_g = rnea(&chain, &mut ws, &q, &qd, &qd, &g); // gravity torques
//! let m = crba(&chain, &mut ws, &q);
//! let qdd = forward_dynamics(&chain, &mut ws, &q, &qd, &tau_g, &g).unwrap();
//! assert!(qdd.norm() < 1e-9);                   // gravity compensated: no motion
//! assert!((m - m.transpose()).norm() < 1e-14);
//! ```
//!
//! Conventions used throughout (see the module docs for formulas):
//! * joint `i` rotates about the local z axis of its *joint frame*; the joint angle entering
//!   the kinematics is `q[i] + offset[i]` (the DH `theta` column is part of the offset);
//! * all vectors returned in "base" coordinates are expressed in the chain's base frame
//!   (the frame that joints with `parent: None` attach to);
//! * Jacobian rows are `[linear velocity of the point (3); angular velocity (3)]` in the
//!   base frame.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod actuators;
pub mod anthropometry;
pub mod chain;
pub mod derivatives;
pub mod dual;
pub mod dynamics;
pub mod integrators;
pub mod joint_models;
pub mod kinematics;
pub mod leg;
pub mod rnea_derivatives;
pub mod sma;
pub mod spatial;
mod workspace;

pub use actuators::{Eap, FirstOrderLag};
pub use chain::{
    Chain, ChainError, ChainErrorKind, DhRow, JointLimits, JointSpec, LinkInertia, Placement,
};
pub use dynamics::{
    coriolis_matrix, crba, effective_inertia, factor_mass_matrix_at_poses, forward_dynamics,
    forward_dynamics_at_poses, forward_dynamics_at_poses_with, gravity_torques, kinetic_energy,
    kinetic_energy_at_poses, nonlinear_effects, potential_energy, rnea, LinkForce,
};
pub use integrators::{
    grid_steps, rk4_grid, rk4_step, Dopri5, Dopri5Options, Dopri5Outcome, EventHit, IntegrateError,
    OdeSystem, GRID_TOLERANCE, MAX_EVENTS, MAX_GRID_STEPS,
};
pub use joint_models::{
    damping_from_ratio, wall_damping_critical, wall_damping_discrete, JointWall, ParamError,
    SpringDamper, WallOutput,
};
pub use kinematics::{
    forward_kinematics, forward_kinematics_if_changed, link_jacobian, point_force_to_joint_torques,
    point_jacobian, point_jacobian_into, point_position, point_velocity, wrench_to_joint_torques,
    LinkJacobians,
};
pub use sma::{SmaHistory, SmaState, SmaWire, SmaWireSpec};
pub use spatial::Pose;
pub use workspace::Workspace;

/// The examples of `README.md`, compiled and run as doc-tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
