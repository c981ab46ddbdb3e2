//! `Hand.fmu`: the astronaut's right hand (22 joints, Table IV) in the pressurised EVA glove,
//! with the HEMS tendon exoskeleton (section II-B, III-B and IV-B of the STAMAS paper).
//!
//! # Model
//!
//! Quasi-static, as the paper: the glove's forces dwarf the finger's inertia, so at every
//! instant the torques on each joint `j` balance,
//!
//! ```text
//! tau_human + tau_device + tau_glove + tau_pressure + tau_wall = 0,
//! tau_glove    = -K_j (q_j - q_relaxed,j) - D_j qd_j               (Table V)
//! tau_pressure = -p c_j                                            (opening; c_j = dV/dq)
//! tau_wall     = -K_w (q_j - q_upper,j) for q_j > q_upper,j,
//!                -K_w (q_j - q_lower,j) for q_j < q_lower,j
//! tau_human    = tau_human,j (input) + [J_tip^T (F_tip n_pad)]_j   (astronaut's push on the tip sensor)
//! tau_device   = sum over the tendon's attack points b of [J_b^T F_b]_j
//! ```
//!
//! which is solved for the joint velocity, a first-order system in `q`:
//!
//! ```text
//! qd_j = (tau_human + tau_device + tau_pressure + tau_wall - K_j (q_j - q_relaxed,j)) / D_j
//! ```
//!
//! **Tendons (HEMS), section III-B.** One tendon per finger runs from a fixed anchor on the
//! palm over roller bearings (one on the metacarpal or the palm, one on each phalanx but the
//! distal one) to the fingertip. With tendon force `T` and route points `p_0 .. p_n`, the tip
//! force acts along the tendon, `F_n = T u(p_n -> p_(n-1))`, and each bearing takes
//! `F_b = T (u(p_b -> p_(b-1)) + u(p_b -> p_(b+1)))`, `u` the unit direction. Each force
//! reaches the joints through the adjoint to its link frame and the Jacobian transpose
//! ([`limb::point_force_to_joint_torques`]). Their sum equals `-T dL/dq` with `L` the tendon
//! length (virtual work; tested).
//!
//! **SMA actuators.** The actual tendon force follows the command (clamped to
//! `[0, tendon.max_force]`) through a first-order lag, time constant `tendon.heating_time`
//! while rising and `tendon.cooling_time` while falling: `dT/dt = (u - T)/tau`.
//!
//! **Integration.** State `x = (q, T)` (27 values). Each `doStep(t, h)` takes
//! `n = ceil(h / max_step)` equal classical Runge-Kutta steps ([`limb::rk4_grid`] on the
//! grid of [`limb::grid_steps`]) with the inputs held; the result does not depend on the master's step beyond that (a 10 ms step
//! gives the same state as ten 1 ms steps).
//!
//! The full documentation (geometry, sources, placeholders) is the crate's `README.md`.
#![deny(missing_docs)]
#![deny(unsafe_code)]
// Joint loops index several parallel per-joint arrays at once; an index reads clearest.
#![allow(clippy::needless_range_loop)]

pub mod fmu;
pub mod geometry;
pub mod model;

pub use fmu::HandFmu;

pub use geometry::{HandGeometry, FINGERS, FINGER_NAMES, JOINTS, JOINT_NAMES};
pub use model::{Hand, HandParams, HandState, Torques};

fmi2::export_fmi2!(HandFmu);
fmi3::export_fmi3!(HandFmu);
