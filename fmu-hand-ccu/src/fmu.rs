//! The FMI face of the HandCCU: variable table, reading `Values` into the controller's
//! parameters and inputs, writing its outputs, and the [`fmi_core::Model`] impl.

use crate::model::{Ccu, CcuInputs, CcuParams};
use crate::{FINGERS, FINGER_NAMES, JOINTS, JOINT_NAMES};
use fmi_core::handle::{Boolean, BooleanArray, Enumeration, Real, RealArray};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values,
};

fmi_core::variables! {
    /// The HandCCU's variables, each declared once here (value references in this order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Vars;
    /// Declares the enumeration type `HandJoint` and every variable and returns the handles
    /// (what [`Model::declare`] does).
    pub fn declare(t) {
        let mut items = vec![("none", 0, "No joint: no safety stop latched".to_string())];
        items.extend(JOINT_NAMES.iter().enumerate().map(|(j, n)| {
            (
                *n,
                j as i32 + 1,
                format!("Joint {n} (Table IV order {})", j + 1),
            )
        }));
        let items: Vec<(&str, i32, &str)> =
            items.iter().map(|(n, v, d)| (*n, *v, d.as_str())).collect();
        t.enumeration_type_values("HandJoint", &items);
    } {
        /// Feedforward gain.
        gain: Real = t.real(
            "gain",
            Decl::tunable().unit("1").range(0.0, 100.0).desc(
                "Feedforward gain: tendon force command per newton of fingertip sensor force",
            ),
        ),
        /// Saturation of each tendon force command.
        max_tendon_force: Real = t.real(
            "max_tendon_force",
            Decl::tunable()
                .typ("Force")
                .range(0.0, 1000.0)
                .desc("Saturation of each tendon force command"),
        ),
        /// Fingertip force sensor readings, from the hand.
        tip_sensor_force: RealArray<FINGERS> = t.real_array("tip_sensor_force", |f| {
            Decl::input(0.0).typ("Force").range(-1e4, 1e4).desc(format!(
                "Fingertip force sensor reading, {} (from Hand.fmu tip_sensor_force[{f}])",
                FINGER_NAMES[f - 1]
            ))
        }),
        /// Tendon force commands, to the hand.
        tendon_force_command: RealArray<FINGERS> = t.real_array("tendon_force_command", |f| {
            Decl::output().typ("Force").desc(format!(
                "Tendon force command to the SMA actuator, {} (to Hand.fmu tendon_force_command[{f}])",
                FINGER_NAMES[f - 1]
            ))
        }),
        /// Latch a safety stop on a joint limit.
        stop_on_limit: Boolean = t.boolean(
            "stop_on_limit",
            Decl::tunable().desc("Latch a safety stop when any joint reaches its limit"),
        ),
        /// Controller enabled.
        enable: Boolean = t.boolean(
            "enable",
            Decl::discrete_input().start(true).desc(
                "Controller enabled; false commands zero, a rising edge clears a safety stop",
            ),
        ),
        /// Each joint at its limit, from the hand.
        limit_active: BooleanArray<JOINTS> = t.boolean_array("limit_active", |j| {
            Decl::discrete_input().start(false).desc(format!(
                "Joint {} is at its limit (from Hand.fmu limit_active[{j}])",
                JOINT_NAMES[j - 1]
            ))
        }),
        /// Safety stop latched.
        safety_stop: Boolean = t.boolean(
            "safety_stop",
            Decl::discrete_output().desc("Safety stop latched: all tendon force commands are zero"),
        ),
        /// Joint whose limit latched the safety stop.
        stop_joint: Enumeration = t.enumeration(
            "stop_joint",
            "HandJoint",
            Decl::discrete_output()
                .desc("Joint (Table IV order) whose limit latched the safety stop (none: no stop)"),
        ),
        /// Command clamped at `max_tendon_force`, per finger.
        saturated: BooleanArray<FINGERS> = t.boolean_array("saturated", |f| {
            Decl::discrete_output().desc(format!(
                "Command of the {} tendon is clamped at max_tendon_force",
                FINGER_NAMES[f - 1]
            ))
        }),
    }
}

/// The HandCCU as an FMU: the handles and the controller.
#[derive(Clone, Debug, PartialEq)]
pub struct HandCcu {
    /// The handles.
    vr: Vars,
    /// The controller.
    ccu: Ccu,
}

impl HandCcu {
    /// The controller's parameters, as now in `v`.
    fn params(&self, v: &Values) -> CcuParams {
        let vr = &self.vr;
        CcuParams {
            gain: vr.gain.get(v),
            max_tendon_force: vr.max_tendon_force.get(v),
            stop_on_limit: vr.stop_on_limit.get(v),
        }
    }

    /// The controller's inputs, as now in `v`.
    fn inputs(&self, v: &Values) -> CcuInputs {
        let vr = &self.vr;
        CcuInputs {
            enable: vr.enable.get(v),
            tip_sensor_force: vr.tip_sensor_force.get(v),
            limit_active: vr.limit_active.get(v),
        }
    }

    /// Computes the commands from the inputs now in `v`, logging what changed in the latch.
    fn update(&mut self, v: &Values, ctx: &mut dyn Ctx, t: f64) {
        let (p, u) = (self.params(v), self.inputs(v));
        let events = self.ccu.update(&p, &u);
        if events.cleared {
            ctx.event(&format!("t = {t} s: safety stop cleared by enable"));
        }
        if let Some(j) = events.stopped_at {
            ctx.event(&format!(
                "t = {t} s: safety stop: joint {} (limit_active[{}]) reached its limit; \
                 all tendon force commands set to 0",
                JOINT_NAMES[j],
                j + 1
            ));
        }
    }

    fn outputs(&self, v: &mut Values) {
        let (vr, c) = (&self.vr, &self.ccu);
        vr.tendon_force_command.set(v, c.command);
        vr.safety_stop.set(v, c.stopped);
        vr.stop_joint.set(v, c.stop_joint);
        vr.saturated.set(v, c.saturated);
    }
}

impl Model for HandCcu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "HandCCU",
        model_identifier: "HandCCU",
        description: "Central control unit of the HEMS hand exoskeleton: force feedforward from \
                      the fingertip sensors to the tendon force commands, with saturation and a \
                      latched safety stop on a joint limit",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("hand_ccu.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/hand_ccu.toml");
    const EQUATIONS_HTML: &'static str = "<p>Per finger f: u<sub>f</sub> = clamp(gain &middot; \
        max(s<sub>f</sub>, 0), 0, max_tendon_force) while running, u<sub>f</sub> = 0 while stopped or \
        not enabled; s<sub>f</sub> = <code>tip_sensor_force[f]</code>, u<sub>f</sub> = \
        <code>tendon_force_command[f]</code>. With <code>stop_on_limit</code>, any \
        <code>limit_active[j]</code> latches <code>safety_stop</code> until a rising edge of \
        <code>enable</code>. Inputs are sampled at the start of each communication step and the \
        command is held over the step.</p>";
    // The page's example run: the middle finger's sensor force ramped past saturation (gain 3,
    // max_tendon_force 250 N in hand_ccu.toml) and released; then the index finger's, cut by a joint
    // limit (PIP3) and restored by a rising edge of enable once the limit is clear. Each
    // discrete change in the middle of a 10 ms step, where fmpy's held inputs change too.
    const DOC_SIGNALS: &'static [(&'static str, &'static [(f64, f64)])] = &[
        (
            "tip_sensor_force[3]",
            &[(0.0, 0.0), (1.0, 0.0), (5.0, 100.0), (6.0, 0.0)],
        ),
        (
            "tip_sensor_force[2]",
            &[(0.0, 0.0), (6.5, 0.0), (9.5, 30.0)],
        ),
        (
            "limit_active[12]",
            &[(0.0, 0.0), (8.005, 1.0), (9.005, 0.0)],
        ),
        ("enable", &[(0.0, 1.0), (9.255, 0.0), (9.505, 1.0)]),
    ];
    const DOC_RUN: DocRun = DocRun {
        set: &[],
        plot: &[
            "tip_sensor_force[3]",
            "tendon_force_command[3]",
            "tip_sensor_force[2]",
            "tendon_force_command[2]",
        ],
        caption: "The middle finger's tip sensor force ramps to 100 N and back: its tendon force \
            command is three times it (gain 3) up to max_tendon_force, 250 N, from 4.3 s. From 6.5 s the \
            index finger's sensor force ramps up; at 8 s PIP3 reports its limit and the safety \
            stop latches: every command is 0, also once the limit clears (9 s), until enable \
            falls and rises again (9.5 s): then the index command is three times its sensor \
            force again.",
    };

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        Vars::declare(t)
    }

    fn new(vars: &Vars, _v: &Values) -> Result<Self, String> {
        Ok(HandCcu {
            vr: *vars,
            ccu: Ccu::default(),
        })
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        self.ccu = Ccu::new(self.vr.enable.get(v));
        let t = ctx.time();
        self.update(v, ctx, t);
        self.outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        _h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        self.update(v, ctx, t);
        self.outputs(v);
        Ok(())
    }

    /// Every output: all follow from the held commands and the latch.
    fn state_outputs(&self, v: &mut Values) {
        self.outputs(v);
    }

    fn save(&self, w: &mut StateWriter) {
        let c = &self.ccu;
        w.bool(c.stopped);
        w.u64(c.stop_joint as u32 as u64);
        w.bool(c.enable_prev);
        w.f64s(&c.command);
        w.bools(&c.saturated);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let stopped = r.bool()?;
        let stop_joint = r.u64()?;
        if stop_joint > JOINTS as u64 {
            return Err(format!("state corrupt: stop_joint {stop_joint} > {JOINTS}"));
        }
        let mut s = Ccu {
            stopped,
            stop_joint: stop_joint as i32,
            enable_prev: r.bool()?,
            ..Ccu::default()
        };
        r.f64s_into(&mut s.command)?;
        r.bools_into(&mut s.saturated)?;
        if let Some(x) = s.command.iter().find(|x| !x.is_finite() || **x < 0.0) {
            return Err(format!("state corrupt: tendon force command {x}"));
        }
        self.ccu = s;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::{Category, CollectCtx};

    struct Rig {
        t: Table,
        v: Values,
        ccu: HandCcu,
        ctx: CollectCtx,
    }

    impl Rig {
        fn new() -> Rig {
            let meta = fmi_core::Meta::<HandCcu>::build().unwrap();
            let mut v = meta.defaults.clone();
            let mut ccu = meta.model(&v).unwrap();
            let mut ctx = CollectCtx::default();
            ccu.initialize(&mut v, &mut ctx).unwrap();
            Rig {
                t: meta.table.clone(),
                v,
                ccu,
                ctx,
            }
        }
        /// The handles.
        fn h(&self) -> Vars {
            self.ccu.vr
        }
        fn step(&mut self) {
            self.ccu
                .do_step(&mut self.v, 0.0, 1e-3, &mut self.ctx)
                .unwrap();
        }
    }

    #[test]
    fn interface_names_match_the_hand_and_every_variable_has_one_handle() {
        let r = Rig::new();
        let vr = |name: String| r.t.by_name(&name).unwrap().vr;
        let h = r.h();
        for f in 1..=FINGERS {
            let sensor = vr(format!("tip_sensor_force[{f}]"));
            assert_eq!(sensor, h.tip_sensor_force.at(f - 1).vr());
            let command = vr(format!("tendon_force_command[{f}]"));
            assert_eq!(command, h.tendon_force_command.at(f - 1).vr());
        }
        for j in 1..=JOINTS {
            let limit = vr(format!("limit_active[{j}]"));
            assert_eq!(limit, h.limit_active.at(j - 1).vr());
        }
        assert_eq!(h.gain.get(&r.v), 3.0);
        fmi_core::handle::check(&r.t, &h).unwrap();
    }

    #[test]
    fn command_is_gain_times_sensor_per_finger_and_saturates() {
        let mut r = Rig::new();
        for f in 1..=FINGERS {
            r.h()
                .tip_sensor_force
                .at(f - 1)
                .set(&mut r.v, 10.0 * f as f64);
        }
        r.step();
        for f in 1..=FINGERS {
            assert_eq!(
                r.h().tendon_force_command.at(f - 1).get(&r.v),
                30.0 * f as f64
            );
            assert!(!r.h().saturated.at(f - 1).get(&r.v));
        }
        r.h().tip_sensor_force.at(1).set(&mut r.v, 200.0);
        r.h().tip_sensor_force.at(3).set(&mut r.v, -3.0);
        r.step();
        assert_eq!(r.h().tendon_force_command.at(1).get(&r.v), 250.0);
        assert!(r.h().saturated.at(1).get(&r.v));
        assert_eq!(r.h().tendon_force_command.at(3).get(&r.v), 0.0);
        r.h().gain.set(&mut r.v, 1.5);
        r.step();
        assert_eq!(r.h().tendon_force_command.at(0).get(&r.v), 15.0);
    }

    #[test]
    fn a_limit_latches_the_safety_stop_until_enable_is_cycled() {
        let mut r = Rig::new();
        r.h().tip_sensor_force.at(2).set(&mut r.v, 20.0);
        r.step();
        assert_eq!(r.h().tendon_force_command.at(2).get(&r.v), 60.0);
        r.h().limit_active.at(11).set(&mut r.v, true); // PIP3
        r.step();
        assert!(r.h().safety_stop.get(&r.v));
        assert_eq!(r.h().stop_joint.get(&r.v), 12);
        assert_eq!(r.h().tendon_force_command.at(2).get(&r.v), 0.0);
        assert!(r
            .ctx
            .messages
            .iter()
            .any(|(c, m)| *c == Category::Events && m.contains("PIP3")));
        // The limit going away does not clear the latch.
        r.h().limit_active.at(11).set(&mut r.v, false);
        r.step();
        assert!(r.h().safety_stop.get(&r.v));
        assert_eq!(r.h().tendon_force_command.at(2).get(&r.v), 0.0);
        // Enable false -> true clears it.
        r.h().enable.set(&mut r.v, false);
        r.step();
        assert_eq!(r.h().tendon_force_command.at(2).get(&r.v), 0.0);
        r.h().enable.set(&mut r.v, true);
        r.step();
        assert!(!r.h().safety_stop.get(&r.v));
        assert_eq!(r.h().stop_joint.get(&r.v), 0);
        assert_eq!(r.h().tendon_force_command.at(2).get(&r.v), 60.0);
    }

    #[test]
    fn without_stop_on_limit_a_limit_does_not_stop() {
        let mut r = Rig::new();
        r.h().stop_on_limit.set(&mut r.v, false);
        r.h().tip_sensor_force.at(0).set(&mut r.v, 1.0);
        r.h().limit_active.at(0).set(&mut r.v, true);
        r.step();
        assert!(!r.h().safety_stop.get(&r.v));
        assert_eq!(r.h().tendon_force_command.at(0).get(&r.v), 3.0);
        // Tunable: set between steps, it takes effect at the next one.
        r.h().stop_on_limit.set(&mut r.v, true);
        r.step();
        assert!(r.h().safety_stop.get(&r.v));
        assert_eq!(r.h().tendon_force_command.at(0).get(&r.v), 0.0);
        let stop_on_limit = r.t.by_name("stop_on_limit").unwrap();
        assert_eq!(
            stop_on_limit.decl.variability,
            fmi_core::Variability::Tunable
        );
    }

    #[test]
    fn state_round_trips_and_corrupt_state_is_refused() {
        let mut r = Rig::new();
        r.h().tip_sensor_force.at(4).set(&mut r.v, 7.0);
        r.h().limit_active.at(21).set(&mut r.v, true);
        r.step();
        let mut w = StateWriter::default();
        r.ccu.save(&mut w);
        let mut fresh = HandCcu::new(&r.ccu.vr, &r.v).unwrap();
        fresh.load(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!(fresh, r.ccu);
        let before = fresh.clone();
        for cut in 0..w.buf.len() {
            assert!(fresh.load(&mut StateReader::new(&w.buf[..cut])).is_err());
            assert_eq!(fresh, before);
        }
        let mut bad = w.buf.clone();
        bad[2 + 16..2 + 24].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
        assert!(fresh.load(&mut StateReader::new(&bad)).is_err());
        assert_eq!(fresh, before);
    }
}
