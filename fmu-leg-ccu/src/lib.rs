//! `LegCCU.fmu`: the central control unit (CCU) of the STAMAS leg device.
//!
//! The CCU turns the exercise level chosen by the astronaut into the commanded compression
//! force of the elastic band (SEBS) and stops the device when the leg is in danger:
//!
//! ```text
//! F_cmd = 0                       if level = 0 or the safety stop is latched
//!       = min(level_force[level], max_band_force)   otherwise (level = 1, 2, 3)
//! ```
//!
//! The safety stop latches (and logs a `logEvents` message naming the joint) when, with
//! `safety_enabled`, any joint reports `limit_active[i]` (with `stop_on_limit`), `broken[i]`
//! (with `stop_on_break`) or `|tau_device[i]| > torque_threshold[i]`. It is released when the
//! exercise level is set back to 0.
//!
//! The CCU has no continuous state: outputs after `doStep(t, h)` are computed from the inputs
//! held during the step (the usual one-step delay of a co-simulation).
//!
//! ```
//! use fmi_core::{CollectCtx, Meta, Model};
//! use leg_ccu::LegCcu;
//! let meta = Meta::<LegCcu>::build().unwrap(); // declares once, parses leg_ccu.toml once
//! let mut v = meta.defaults.clone();
//! let mut ccu = meta.model(&v).unwrap();
//! let mut ctx = CollectCtx::default();
//! ccu.initialize(&mut v, &mut ctx).unwrap();
//! meta.vars.exercise_level.set(&mut v, 2);
//! ccu.do_step(&mut v, 0.0, 0.01, &mut ctx).unwrap();
//! assert_eq!(meta.vars.band_force_command.get(&v), 50.0);
//! ```
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod fmu;
pub mod model;

pub use fmu::{LegCcu, Vars};
pub use model::{CcuParams, Inputs, Latch, Outputs, StopReason, N};

fmi2::export_fmi2!(LegCcu);
fmi3::export_fmi3!(LegCcu);
