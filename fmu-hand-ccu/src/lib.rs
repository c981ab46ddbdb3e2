//! `HandCCU.fmu`: the central control unit (CCU) of the HEMS hand exoskeleton.
//!
//! Force feedforward (the paper's section IV-B, refs. [15], [16]): per finger `f`
//!
//! ```text
//! u_f = clamp(gain * max(s_f, 0), 0, max_tendon_force)      while running
//! u_f = 0                                             while stopped
//! ```
//!
//! where `s_f` is the fingertip sensor reading (`tip_sensor_force[f]`, N) and `u_f` the tendon
//! force command (`tendon_force_command[f]`, N). A tendon can only pull, so a negative reading
//! commands nothing. `saturated[f]` is true while the unclamped command exceeds `max_tendon_force`.
//!
//! **Safety stop.** With `stop_on_limit` true, the first step that sees any
//! `limit_active[j]` (j = 1..22, Table IV order, from `Hand.fmu`) latches `safety_stop`: all
//! commands go to zero and stay there until the master sets `enable` to false and back to true
//! (a rising edge of `enable` clears the latch). `enable = false` also commands zero.
//!
//! The controller is sampled: at each `doStep(t, h)` it reads its inputs (as set at `t`) and
//! holds the resulting command over the step, as a digital CCU would.
//!
//! ```
//! use fmi_core::{CollectCtx, Meta, Model};
//! use hand_ccu::HandCcu;
//!
//! let meta = Meta::<HandCcu>::build().unwrap(); // declares once, parses hand_ccu.toml once
//! let mut v = meta.defaults.clone();
//! let mut ccu = meta.model(&v).unwrap();
//! let mut ctx = CollectCtx::default();
//! ccu.initialize(&mut v, &mut ctx).unwrap();
//! let s = meta.vars.tip_sensor_force.at(2);     // tip_sensor_force[3]
//! let u = meta.vars.tendon_force_command.at(2); // tendon_force_command[3]
//! s.set(&mut v, 10.0); // the astronaut pushes the middle tip sensor
//! ccu.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
//! assert_eq!(u.get(&v), 30.0); // gain 3
//! ```
#![deny(missing_docs)]
#![deny(unsafe_code)]

pub mod fmu;
pub mod model;

pub use fmu::{HandCcu, Vars};
pub use model::{feedforward, Ccu, CcuInputs, CcuParams, LatchEvents};

/// Number of fingers (thumb, index, middle, ring, little).
pub const FINGERS: usize = 5;
/// Number of hand joints (Table IV).
pub const JOINTS: usize = 22;

/// Finger names, in the order of the `[f]` index.
pub const FINGER_NAMES: [&str; FINGERS] = ["thumb", "index", "middle", "ring", "little"];

/// Joint names of Table IV, in the order of the `[j]` index.
pub const JOINT_NAMES: [&str; JOINTS] = [
    "CMC1.1", "CMC1.2", "MCP1.1", "MCP1.2", "IP1", "MCP2.1", "MCP2.2", "PIP2", "DIP2", "MCP3.1",
    "MCP3.2", "PIP3", "DIP3", "MCP4.1", "MCP4.2", "PIP4", "DIP4", "IMC45", "MCP5.1", "MCP5.2",
    "PIP5", "DIP5",
];

fmi2::export_fmi2!(HandCcu);
fmi3::export_fmi3!(HandCcu);
