//! The controller, free of FMI: its parameters ([`CcuParams`]), the inputs it samples
//! ([`CcuInputs`]) and its internal state with the commands it holds ([`Ccu`]).

use crate::{FINGERS, JOINTS};

/// The controller's parameters (`gain` and `max_tendon_force` tunable).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CcuParams {
    /// Feedforward gain: tendon force command per newton of fingertip sensor force (1).
    pub gain: f64,
    /// Saturation of each tendon force command (N).
    pub max_tendon_force: f64,
    /// Latch a safety stop when any joint reaches its limit.
    pub stop_on_limit: bool,
}

/// The inputs the controller samples at the start of each step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CcuInputs {
    /// Controller enabled; false commands zero, a rising edge clears a safety stop.
    pub enable: bool,
    /// Fingertip force sensor readings (N), thumb to little.
    pub tip_sensor_force: [f64; FINGERS],
    /// Each joint (Table IV order) is at its limit.
    pub limit_active: [bool; JOINTS],
}

/// What a step changed in the safety latch, for the log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LatchEvents {
    /// A rising edge of `enable` cleared a latched stop.
    pub cleared: bool,
    /// The stop latched on this joint (0-based, Table IV order).
    pub stopped_at: Option<usize>,
}

/// The controller's internal state and the commands it holds over the current step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Ccu {
    /// Latched safety stop.
    pub stopped: bool,
    /// Joint (1-based, Table IV order) whose limit latched the stop; 0 for none.
    pub stop_joint: i32,
    /// `enable` as seen at the previous step (for the rising edge that clears the latch).
    pub enable_prev: bool,
    /// Commands held over the current step (N).
    pub command: [f64; FINGERS],
    /// Saturation flags of the held commands.
    pub saturated: [bool; FINGERS],
}

/// The feedforward law for one finger: `clamp(gain * max(s, 0), 0, max_tendon_force)` and whether
/// the clamp at `max_tendon_force` was active.
///
/// ```
/// assert_eq!(hand_ccu::feedforward(3.0, 250.0, 10.0), (30.0, false));
/// assert_eq!(hand_ccu::feedforward(3.0, 250.0, -5.0), (0.0, false));
/// assert_eq!(hand_ccu::feedforward(3.0, 250.0, 100.0), (250.0, true));
/// ```
pub fn feedforward(gain: f64, max_tendon_force: f64, sensor: f64) -> (f64, bool) {
    let raw = gain * sensor.max(0.0);
    if raw > max_tendon_force {
        (max_tendon_force, true)
    } else {
        (raw.max(0.0), false)
    }
}

impl Ccu {
    /// A controller with nothing latched that takes `enable` as its previous value.
    pub fn new(enable: bool) -> Self {
        Ccu {
            enable_prev: enable,
            ..Ccu::default()
        }
    }

    /// Computes the commands from the sampled inputs, updating the safety latch; returns what
    /// changed in the latch.
    pub fn update(&mut self, p: &CcuParams, u: &CcuInputs) -> LatchEvents {
        let mut events = LatchEvents::default();
        if u.enable && !self.enable_prev && self.stopped {
            self.stopped = false;
            self.stop_joint = 0;
            events.cleared = true;
        }
        self.enable_prev = u.enable;
        if p.stop_on_limit && !self.stopped {
            if let Some(j) = (0..JOINTS).find(|&j| u.limit_active[j]) {
                self.stopped = true;
                self.stop_joint = j as i32 + 1;
                events.stopped_at = Some(j);
            }
        }
        for f in 0..FINGERS {
            let (c, sat) = if self.stopped || !u.enable {
                (0.0, false)
            } else {
                feedforward(p.gain, p.max_tendon_force, u.tip_sensor_force[f])
            };
            self.command[f] = c;
            self.saturated[f] = sat;
        }
        events
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> CcuParams {
        CcuParams {
            gain: 3.0,
            max_tendon_force: 250.0,
            stop_on_limit: true,
        }
    }

    fn inputs() -> CcuInputs {
        CcuInputs {
            enable: true,
            tip_sensor_force: [0.0; FINGERS],
            limit_active: [false; JOINTS],
        }
    }

    #[test]
    fn a_rising_edge_clears_and_a_held_limit_latches_again_in_the_same_step() {
        let (p, mut u) = (params(), inputs());
        let mut c = Ccu::new(true);
        u.limit_active[4] = true;
        let e = c.update(&p, &u);
        assert_eq!(e.stopped_at, Some(4));
        assert_eq!(c.stop_joint, 5);
        u.enable = false;
        assert_eq!(c.update(&p, &u), LatchEvents::default());
        u.enable = true;
        let e = c.update(&p, &u);
        assert!(e.cleared);
        assert_eq!(e.stopped_at, Some(4));
        assert!(c.stopped);
        assert_eq!(c.command, [0.0; FINGERS]);
    }

    #[test]
    fn disabled_commands_zero_without_latching() {
        let (p, mut u) = (params(), inputs());
        let mut c = Ccu::new(true);
        u.enable = false;
        u.tip_sensor_force = [10.0; FINGERS];
        assert_eq!(c.update(&p, &u), LatchEvents::default());
        assert!(!c.stopped);
        assert_eq!(c.command, [0.0; FINGERS]);
    }
}
