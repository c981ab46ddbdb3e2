//! The FMI face of the HandCCU: variable table, reading `Values` into the controller's
//! parameters and inputs, writing its outputs, and the [`fmi_core::Model`] impl.

use crate::model::{Ccu, CcuInputs, CcuParams};
use crate::{FINGERS, FINGER_NAMES, JOINTS, JOINT_NAMES};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values,
};

/// The value references, as the declaration returned them (bases of arrays).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[allow(missing_docs)] // one field per variable of the same name
pub struct Vars {
    // Real store.
    pub gain: usize,
    pub force_max: usize,
    pub tip_sensor_force: usize,
    pub tendon_force_command: usize,
    // Boolean store.
    pub stop_on_limit: usize,
    pub enable: usize,
    pub limit_active: usize,
    pub safety_stop: usize,
    pub saturated: usize,
    // Integer store (Enumeration `HandJoint`).
    pub stopped_by: usize,
}

/// The HandCCU as an FMU: the value references and the controller.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HandCcu {
    /// The value references.
    vr: Vars,
    /// The controller.
    ccu: Ccu,
}

impl HandCcu {
    /// The controller's parameters, as now in `v`.
    fn params(&self, v: &Values) -> CcuParams {
        let vr = &self.vr;
        CcuParams {
            gain: v.real[vr.gain],
            force_max: v.real[vr.force_max],
            stop_on_limit: v.boolean[vr.stop_on_limit],
        }
    }

    /// The controller's inputs, as now in `v`.
    fn inputs(&self, v: &Values) -> CcuInputs {
        let vr = &self.vr;
        let mut u = CcuInputs {
            enable: v.boolean[vr.enable],
            tip_sensor_force: [0.0; FINGERS],
            limit_active: [false; JOINTS],
        };
        u.tip_sensor_force
            .copy_from_slice(&v.real[vr.tip_sensor_force..vr.tip_sensor_force + FINGERS]);
        u.limit_active
            .copy_from_slice(&v.boolean[vr.limit_active..vr.limit_active + JOINTS]);
        u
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
        let u = vr.tendon_force_command;
        v.real[u..u + FINGERS].copy_from_slice(&c.command);
        v.boolean[vr.safety_stop] = c.stopped;
        v.integer[vr.stopped_by] = c.stopped_by;
        v.boolean[vr.saturated..vr.saturated + FINGERS].copy_from_slice(&c.saturated);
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
        parameter_file: Some("handccu.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/handccu.toml");
    const EQUATIONS_HTML: &'static str = "<p>Per finger f: u<sub>f</sub> = clamp(gain &middot; \
        max(s<sub>f</sub>, 0), 0, force_max) while running, u<sub>f</sub> = 0 while stopped or \
        not enabled; s<sub>f</sub> = <code>tip_sensor_force[f]</code>, u<sub>f</sub> = \
        <code>tendon_force_command[f]</code>. With <code>stop_on_limit</code>, any \
        <code>limit_active[j]</code> latches <code>safety_stop</code> until a rising edge of \
        <code>enable</code>. Inputs are sampled at the start of each communication step and the \
        command is held over the step.</p>";
    // The page's example run: the middle finger's sensor force ramped past saturation (gain 3,
    // force_max 250 N in handccu.toml) and released; then the index finger's, cut by a joint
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
            command is three times it (gain 3) up to force_max, 250 N, from 4.3 s. From 6.5 s the \
            index finger's sensor force ramps up; at 8 s PIP3 reports its limit and the safety \
            stop latches: every command is 0, also once the limit clears (9 s), until enable \
            falls and rises again (9.5 s): then the index command is three times its sensor \
            force again.",
    };

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        let u = |vr: u32| vr as usize;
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
        let gain = u(t.real_vr(
            "gain",
            Decl::tunable().unit("1").range(0.0, 100.0).desc(
                "Feedforward gain: tendon force command per newton of fingertip sensor force",
            ),
        ));
        let force_max = u(t.real_vr(
            "force_max",
            Decl::tunable()
                .typ("Force")
                .range(0.0, 1000.0)
                .desc("Saturation of each tendon force command"),
        ));
        let tip_sensor_force = u(t.real_array_vr("tip_sensor_force", FINGERS, |f| {
            Decl::input(0.0).typ("Force").range(-1e4, 1e4).desc(format!(
                "Fingertip force sensor reading, {} (from Hand.fmu tip_sensor_force[{f}])",
                FINGER_NAMES[f - 1]
            ))
        }));
        let tendon_force_command = u(t.real_array_vr("tendon_force_command", FINGERS, |f| {
            Decl::output().typ("Force").desc(format!(
                "Tendon force command to the SMA actuator, {} (to Hand.fmu tendon_force_command[{f}])",
                FINGER_NAMES[f - 1]
            ))
        }));
        let stop_on_limit = u(t.boolean_vr(
            "stop_on_limit",
            Decl::parameter().desc("Latch a safety stop when any joint reaches its limit"),
        ));
        let enable = u(t.boolean_vr(
            "enable",
            Decl::discrete_input().start(true).desc(
                "Controller enabled; false commands zero, a rising edge clears a safety stop",
            ),
        ));
        let limit_active = u(t.boolean_array_vr("limit_active", JOINTS, |j| {
            Decl::discrete_input().start(false).desc(format!(
                "Joint {} is at its limit (from Hand.fmu limit_active[{j}])",
                JOINT_NAMES[j - 1]
            ))
        }));
        let safety_stop = u(t.boolean_vr(
            "safety_stop",
            Decl::discrete_output().desc("Safety stop latched: all tendon force commands are zero"),
        ));
        let stopped_by = u(t.enumeration_vr(
            "stopped_by",
            "HandJoint",
            Decl::discrete_output()
                .desc("Joint (Table IV order) whose limit latched the safety stop (none: no stop)"),
        ));
        let saturated = u(t.boolean_array_vr("saturated", FINGERS, |f| {
            Decl::discrete_output().desc(format!(
                "Command of the {} tendon is clamped at force_max",
                FINGER_NAMES[f - 1]
            ))
        }));
        Vars {
            gain,
            force_max,
            tip_sensor_force,
            tendon_force_command,
            stop_on_limit,
            enable,
            limit_active,
            safety_stop,
            stopped_by,
            saturated,
        }
    }

    fn new(vars: &Vars, _v: &Values) -> Result<Self, String> {
        Ok(HandCcu {
            vr: *vars,
            ..HandCcu::default()
        })
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        self.ccu = Ccu::new(v.boolean[self.vr.enable]);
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
        w.u64(c.stopped_by as u32 as u64);
        w.bool(c.enable_prev);
        w.f64s(&c.command);
        w.bools(&c.saturated);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let stopped = r.bool()?;
        let stopped_by = r.u64()?;
        if stopped_by > JOINTS as u64 {
            return Err(format!("state corrupt: stopped_by {stopped_by} > {JOINTS}"));
        }
        let mut s = Ccu {
            stopped,
            stopped_by: stopped_by as i32,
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
        fn vr(&self, name: &str) -> usize {
            self.t.by_name(name).unwrap().vr as usize
        }
        fn set(&mut self, name: &str, x: f64) {
            let i = self.vr(name);
            self.v.real[i] = x;
        }
        fn set_b(&mut self, name: &str, x: bool) {
            let i = self.vr(name);
            self.v.boolean[i] = x;
        }
        fn get(&self, name: &str) -> f64 {
            self.v.real[self.vr(name)]
        }
        fn get_b(&self, name: &str) -> bool {
            self.v.boolean[self.vr(name)]
        }
        fn step(&mut self) {
            self.ccu
                .do_step(&mut self.v, 0.0, 1e-3, &mut self.ctx)
                .unwrap();
        }
    }

    #[test]
    fn interface_names_match_the_hand() {
        let r = Rig::new();
        for f in 1..=FINGERS {
            r.vr(&format!("tip_sensor_force[{f}]"));
            r.vr(&format!("tendon_force_command[{f}]"));
        }
        for j in 1..=JOINTS {
            r.vr(&format!("limit_active[{j}]"));
        }
        assert_eq!(r.get("gain"), 3.0);
    }

    #[test]
    fn command_is_gain_times_sensor_per_finger_and_saturates() {
        let mut r = Rig::new();
        for f in 1..=FINGERS {
            r.set(&format!("tip_sensor_force[{f}]"), 10.0 * f as f64);
        }
        r.step();
        for f in 1..=FINGERS {
            assert_eq!(
                r.get(&format!("tendon_force_command[{f}]")),
                30.0 * f as f64
            );
            assert!(!r.get_b(&format!("saturated[{f}]")));
        }
        r.set("tip_sensor_force[2]", 200.0);
        r.set("tip_sensor_force[4]", -3.0);
        r.step();
        assert_eq!(r.get("tendon_force_command[2]"), 250.0);
        assert!(r.get_b("saturated[2]"));
        assert_eq!(r.get("tendon_force_command[4]"), 0.0);
        r.set("gain", 1.5);
        r.step();
        assert_eq!(r.get("tendon_force_command[1]"), 15.0);
    }

    #[test]
    fn a_limit_latches_the_safety_stop_until_enable_is_cycled() {
        let mut r = Rig::new();
        r.set("tip_sensor_force[3]", 20.0);
        r.step();
        assert_eq!(r.get("tendon_force_command[3]"), 60.0);
        r.set_b("limit_active[12]", true); // PIP3
        r.step();
        assert!(r.get_b("safety_stop"));
        assert_eq!(r.v.integer[r.vr("stopped_by")], 12);
        assert_eq!(r.get("tendon_force_command[3]"), 0.0);
        assert!(r
            .ctx
            .messages
            .iter()
            .any(|(c, m)| *c == Category::Events && m.contains("PIP3")));
        // The limit going away does not clear the latch.
        r.set_b("limit_active[12]", false);
        r.step();
        assert!(r.get_b("safety_stop"));
        assert_eq!(r.get("tendon_force_command[3]"), 0.0);
        // Enable false -> true clears it.
        r.set_b("enable", false);
        r.step();
        assert_eq!(r.get("tendon_force_command[3]"), 0.0);
        r.set_b("enable", true);
        r.step();
        assert!(!r.get_b("safety_stop"));
        assert_eq!(r.v.integer[r.vr("stopped_by")], 0);
        assert_eq!(r.get("tendon_force_command[3]"), 60.0);
    }

    #[test]
    fn without_stop_on_limit_a_limit_does_not_stop() {
        let mut r = Rig::new();
        r.set_b("stop_on_limit", false);
        r.set("tip_sensor_force[1]", 1.0);
        r.set_b("limit_active[1]", true);
        r.step();
        assert!(!r.get_b("safety_stop"));
        assert_eq!(r.get("tendon_force_command[1]"), 3.0);
    }

    #[test]
    fn state_round_trips_and_corrupt_state_is_refused() {
        let mut r = Rig::new();
        r.set("tip_sensor_force[5]", 7.0);
        r.set_b("limit_active[22]", true);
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
