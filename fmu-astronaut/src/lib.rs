//! `Astronaut.fmu`: the astronaut's intent for the STAMAS leg.
//!
//! Three modes (parameter `mode`):
//!
//! 1. **Walking.** A gait pattern for hip flexion, knee flexion and ankle dorsiflexion, each a
//!    Fourier series fitted to Winter's gait data (coefficients in rad in the parameter file),
//!    ```text
//!    theta(phi) = a0 + sum_k [a_k cos(2 pi k phi) + b_k sin(2 pi k phi)],  phi = t / period
//!    ```
//!    mapped onto leg joints with a sign (`hip_joint`, `hip_sign`, ...), blended in from
//!    `hold_pose` over `ramp_time` with `s(t) = 3 x^2 - 2 x^3`, `x = min(t / ramp_time, 1)`:
//!    ```text
//!    q_ref = hold + s(t) (sign theta(t) - hold),  qd_ref = s'(t) (sign theta - hold) + s sign theta'
//!    ```
//!    Joints the gait does not drive track `hold_pose`. The human torque is PD control,
//!    saturated: `tau_human = clamp(kp (q_ref - q) + kd (qd_ref - qd), -tau_max, tau_max)`.
//! 2. **Constant torques**:
//!    ```text
//!    tau_human = s(t) tau_constant + r(t) tau_ramp + hold_kp (hold_pose - q) - hold_kd qd
//!    r(t) = clamp((t - tau_ramp_start) / tau_ramp_duration, 0, 1)
//!    ```
//!    (tunable), the constant torques ramped in with the same `s(t)` so that a large torque does
//!    not hit the leg as a step, a second torque `tau_ramp` ramped in linearly (the knee torque
//!    of the paper's Fig. 8, 0 to 14 N.m), plus the posture control the human keeps on the
//!    joints with non-zero `hold_kp`, `hold_kd` (default none: with Table I's axes, hip
//!    ab/adduction and rotation are an unstable saddle under gravity once the hip flexes past
//!    about 35 deg, see `fmu-leg/README.md`).
//! 3. **Compliant walking**: the gait of mode 1 driven mostly by a feed-forward torque pattern,
//!    with a fraction `compliant_gain` of the PD gains tracking the reference:
//!    ```text
//!    tau_human = clamp(s(t) tau_ff(t) + c (kp (q_ref - q) + kd (qd_ref - qd)), -tau_max, tau_max)
//!    tau_ff,j(t) = a0 + sum_k [a_k cos(2 pi k t / period) + b_k sin(2 pi k t / period)]
//!    ```
//!    on the hip, knee and ankle joints (`hip_torque_fourier`, `knee_torque_fourier`,
//!    `ankle_torque_fourier`, N.m in the leg joints' signs, 10 harmonics), 0 elsewhere. The
//!    shipped coefficients are the human torques of the device-off walk in mode 1, fitted by
//!    `scripts/experiments/leg_walking.py --fit-torque-pattern` (fmu-leg/README.md, *Walking*):
//!    replayed on the same leg they walk the same gait, and the low-gain tracking
//!    (`compliant_gain` 0.3 by default) lets a resisting device shift the curves, as in the
//!    paper's Fig. 10, instead of being absorbed by a stiff tracker.
//!
//! Outputs after `doStep(t, h)` use the reference at `t + h` and the leg's `q`, `qd` held
//! during the step (the one-step delay of the co-simulation). The time is the Astronaut's own
//! clock, the sum of its steps since the start (resynchronised to `t` if the master's time
//! differs by more than 1e-9 relative), so a restored FMU state continues bit for bit.
//!
//! ```
//! use fmi_core::{CollectCtx, Meta, Model};
//! use astronaut::Astronaut;
//! let meta = Meta::<Astronaut>::build().unwrap(); // declares once, parses astronaut.toml once
//! let mut v = meta.defaults.clone();
//! let mut a = meta.model(&v).unwrap();
//! a.initialize(&mut v, &mut CollectCtx::default()).unwrap();
//! // Gait reference of the knee after the ramp, at heel strike (phi = 0): 21.78 - 7.51 - 13.16
//! // + 0.11 - 1.07 = 0.15 deg of flexion, i.e. q[4] = -0.15 deg.
//! let q_ref = astronaut::reference(&a.params(&v), 10.0 * 0.987);
//! assert!((q_ref.0[3].to_degrees() + 0.15).abs() < 1e-9);
//! ```
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod fmu;
pub mod model;

pub use fmu::{Astronaut, Vars};
pub use model::{
    feed_forward, fourier_series, linear_ramp, outputs, ramp, reference, AstronautParams, Inputs,
    Mode, Outputs, ANKLE_TERMS, HIP_KNEE_TERMS, N, TORQUE_TERMS,
};

fmi2::export_fmi2!(Astronaut);
fmi3::export_fmi3!(Astronaut);
