//! The FMI face of the CCU: variable table, reading `Values` into the model's parameters
//! and inputs, writing outputs, the [`fmi_core::Model`] impl.

use crate::model::{CcuParams, Inputs, Latch, StopReason, N};
use fmi_core::handle::{Boolean, BooleanArray, Enumeration, Integer, Real, RealArray};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values,
};

fmi_core::variables! {
    /// The CCU's variables, each declared once here (value references in this order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Vars;
    /// Declares the enumeration types and every variable and returns the handles (what
    /// [`Model::declare`] does).
    pub fn declare(t) {
        t.enumeration_type_values(
            "StopReason",
            &[
                ("none", StopReason::None as i32, "No safety stop"),
                (
                    "limit",
                    StopReason::Limit as i32,
                    "A joint reached its range-of-motion limit",
                ),
                ("break", StopReason::Break as i32, "A joint broke"),
                (
                    "torque",
                    StopReason::Torque as i32,
                    "A device torque exceeded its threshold",
                ),
            ],
        );
        let joints: Vec<String> = limb::leg::JOINT_NAMES
            .iter()
            .enumerate()
            .map(|(i, n)| format!("Leg joint {} ({n}, Table I order)", i + 1))
            .collect();
        let mut items = vec![("none", 0, "No joint")];
        items.extend(
            limb::leg::JOINT_NAMES
                .iter()
                .zip(&joints)
                .enumerate()
                .map(|(i, (n, d))| (*n, i as i32 + 1, d.as_str())),
        );
        t.enumeration_type_values("LegJoint", &items);
    } {
        /// Largest band force the CCU commands at any level.
        max_band_force: Real = t.real(
            "max_band_force",
            Decl::parameter()
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Largest band force the CCU commands at any level (the device's rating)"),
        ),
        /// Commanded band force at exercise levels 1..3.
        level_force: RealArray<3> = t.real_array("level_force", |k| {
            Decl::parameter()
                .typ("Force")
                .range(0.0, 500.0)
                .desc(format!("Commanded band force at exercise level {k}"))
        }),
        /// Safety stop threshold of each joint's device torque.
        torque_threshold: RealArray<N> = t.real_array("torque_threshold", |i| {
            Decl::tunable()
                .typ("Torque")
                .range(0.0, 1000.0)
                .desc(format!(
                    "Safety stop when |tau_device[{i}]| exceeds this torque (joint {i})"
                ))
        }),
        /// Device torque per joint, from the leg.
        tau_device: RealArray<N> = t.real_array("tau_device", |i| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e5, 1e5)
                .desc(format!("Device torque at joint {i}, from the leg"))
        }),
        /// Commanded compression force of the elastic band (to the leg).
        band_force_command: Real = t.real(
            "band_force_command",
            Decl::output()
                .typ("Force")
                .desc("Commanded compression force of the elastic band (SEBS)"),
        ),
        /// Exercise level 0..3.
        exercise_level: Integer = t.integer(
            "exercise_level",
            Decl::discrete_input()
                .start(0)
                .range(0.0, 3.0)
                .desc("Exercise level: 0 off, 1..3 (0 also releases a latched safety stop)"),
        ),
        /// Why the safety stop latched.
        stop_reason: Enumeration = t.enumeration(
            "stop_reason",
            "StopReason",
            Decl::discrete_output().desc("Why the safety stop latched"),
        ),
        /// Joint that caused the safety stop.
        stop_joint: Enumeration = t.enumeration(
            "stop_joint",
            "LegJoint",
            Decl::discrete_output().desc("Joint that caused the safety stop (none: no stop)"),
        ),
        /// Enables the safety stop.
        safety_enabled: Boolean = t.boolean(
            "safety_enabled",
            Decl::tunable().desc("Enables the safety stop"),
        ),
        /// Stop on a joint's range-of-motion limit.
        stop_on_limit: Boolean = t.boolean(
            "stop_on_limit",
            Decl::tunable().desc("Stop when a joint reports its range-of-motion limit"),
        ),
        /// Stop on a broken joint.
        stop_on_break: Boolean = t.boolean(
            "stop_on_break",
            Decl::tunable().desc("Stop when a joint reports broken"),
        ),
        /// Joint at its range-of-motion limit, from the leg.
        limit_active: BooleanArray<N> = t.boolean_array("limit_active", |i| {
            Decl::discrete_input().start(false).desc(format!(
                "Joint {i} is at its range-of-motion limit (from the leg)"
            ))
        }),
        /// Joint broken, from the leg.
        broken: BooleanArray<N> = t.boolean_array("broken", |i| {
            Decl::discrete_input()
                .start(false)
                .desc(format!("Joint {i} is broken (from the leg)"))
        }),
        /// The safety stop is latched.
        safety_stop: Boolean = t.boolean(
            "safety_stop",
            Decl::discrete_output().desc("The safety stop is latched: the band force command is 0"),
        ),
    }
}

/// The CCU instance: its handles and the latched safety stop.
#[derive(Clone, Debug, PartialEq)]
pub struct LegCcu {
    vr: Vars,
    latch: Latch,
}

impl LegCcu {
    /// The parameters in `v`.
    fn params(&self, v: &Values) -> CcuParams {
        let r = &self.vr;
        CcuParams {
            max_band_force: r.max_band_force.get(v),
            level_force: r.level_force.get(v),
            torque_threshold: r.torque_threshold.get(v),
            safety_enabled: r.safety_enabled.get(v),
            stop_on_limit: r.stop_on_limit.get(v),
            stop_on_break: r.stop_on_break.get(v),
        }
    }

    /// The inputs in `v`.
    fn inputs(&self, v: &Values) -> Inputs {
        let r = &self.vr;
        Inputs {
            exercise_level: r.exercise_level.get(v),
            tau_device: r.tau_device.get(v),
            limit_active: r.limit_active.get(v),
            broken: r.broken.get(v),
        }
    }

    /// Checks the inputs and latches the safety stop if needed; logs when it latches.
    fn supervise(&mut self, v: &Values, ctx: &mut dyn Ctx) {
        let (p, u) = (self.params(v), self.inputs(v));
        if let Some(message) = self.latch.supervise(&p, &u) {
            ctx.event(&message);
        }
    }

    fn outputs(&self, v: &mut Values) {
        let r = &self.vr;
        let o = self.latch.outputs(&self.params(v), r.exercise_level.get(v));
        r.band_force_command.set(v, o.band_force_command);
        r.stop_reason.set(v, o.stop_reason as i32);
        r.stop_joint.set(v, o.stop_joint);
        r.safety_stop.set(v, o.safety_stop);
    }
}

impl Model for LegCcu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "LegCCU",
        model_identifier: "LegCCU",
        description: "Central control unit of the STAMAS leg device: exercise level to \
            commanded elastic-band force, with a latched safety stop on joint limits, broken \
            joints and device torques over a threshold",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("leg_ccu.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/leg_ccu.toml");
    const EQUATIONS_HTML: &'static str = "<p>band_force_command = 0 if exercise_level = 0 or \
        the safety stop is latched, otherwise min(level_force[exercise_level], \
        max_band_force).</p>\
        <p>The safety stop latches when safety_enabled and, for some joint i, \
        (stop_on_break and broken[i]) or (stop_on_limit and limit_active[i]) or \
        |tau_device[i]| &gt; torque_threshold[i]; it is released when exercise_level = 0. \
        Outputs after a step are computed from the inputs held during the step.</p>";
    // The page's example run: the levels stepped up (each change in the middle of a 10 ms step,
    // so that fmpy's held inputs change where the in-process run's do); a device torque at the
    // knee ramped through its threshold (leg_ccu.toml: 99.9 N.m), which latches the stop; level
    // 0, which releases it, and level 1 again.
    const DOC_SIGNALS: &'static [(&'static str, &'static [(f64, f64)])] = &[
        (
            "exercise_level",
            &[
                (0.0, 0.0),
                (1.005, 1.0),
                (3.005, 2.0),
                (5.005, 3.0),
                (9.005, 0.0),
                (9.505, 1.0),
            ],
        ),
        (
            "tau_device[4]",
            &[(0.0, 0.0), (6.0, 0.0), (8.0, 120.0), (8.5, 0.0)],
        ),
    ];
    const DOC_RUN: DocRun = DocRun {
        set: &[],
        plot: &["band_force_command", "tau_device[4]"],
        caption: "The exercise level steps from 0 to 1, 2 and 3 (leg_ccu.toml's 40, 50, 60 N); \
            from 6 s the device torque at the knee ramps to 120 N.m, passes its 99.9 N.m \
            threshold at 7.7 s and the safety stop latches: the command drops to 0 and stays \
            there, though the torque falls back, until the level returns to 0 (at 9 s); at \
            level 1 again the command is 40 N.",
    };

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        Vars::declare(t)
    }

    fn new(vars: &Vars, _v: &Values) -> Result<Self, String> {
        Ok(LegCcu {
            vr: *vars,
            latch: Latch::default(),
        })
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        self.latch = Latch::default();
        // The safety stop applies from the first value a master reads: inputs set before
        // initialization (a joint already at its limit) latch it here, as HandCCU does.
        self.supervise(v, ctx);
        self.outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        _h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        self.supervise(v, ctx);
        self.outputs(v);
        Ok(())
    }

    /// Every output: the latch's, and `band_force_command` from the latch and the exercise
    /// level in `v` (the one of the step: the check runs only when nothing was set since).
    fn state_outputs(&self, v: &mut Values) {
        self.outputs(v);
    }

    fn save(&self, w: &mut StateWriter) {
        w.u64(self.latch.reason() as u64);
        w.u64(self.latch.joint() as u64);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let reason = StopReason::from_saved(r.u64()?)?;
        self.latch = Latch::new(reason, r.u64()?)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::CollectCtx;

    fn setup() -> (Table, Values, LegCcu, CollectCtx) {
        let meta = fmi_core::Meta::<LegCcu>::build().unwrap();
        let mut v = meta.defaults.clone();
        let mut m = meta.model(&v).unwrap();
        let mut ctx = CollectCtx::default();
        m.initialize(&mut v, &mut ctx).unwrap();
        (meta.table.clone(), v, m, ctx)
    }

    #[test]
    fn every_variable_has_one_handle() {
        let (t, _v, m, _ctx) = setup();
        fmi_core::handle::check(&t, &m.vr).unwrap();
    }

    #[test]
    fn levels_map_to_the_parameter_forces() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        for (level, f) in [(0, 0.0), (1, 40.0), (2, 50.0), (3, 60.0), (0, 0.0)] {
            r.exercise_level.set(&mut v, level);
            m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
            assert_eq!(r.band_force_command.get(&v), f, "level {level}");
        }
        r.level_force.at(2).set(&mut v, 80.0);
        r.exercise_level.set(&mut v, 3);
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(r.band_force_command.get(&v), 80.0);
        r.max_band_force.set(&mut v, 70.0);
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(r.band_force_command.get(&v), 70.0);
        assert!(ctx.messages.is_empty());
    }

    #[test]
    fn safety_stop_latches_names_the_joint_and_releases_at_level_zero() {
        for case in 0..3 {
            let (_t, mut v, mut m, mut ctx) = setup();
            let r = m.vr;
            r.exercise_level.set(&mut v, 2);
            m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
            assert_eq!(r.band_force_command.get(&v), 50.0);
            let (want, text) = match case {
                0 => {
                    r.limit_active.at(3).set(&mut v, true);
                    (StopReason::Limit, "joint 4 is at its range-of-motion limit")
                }
                1 => {
                    r.broken.at(3).set(&mut v, true);
                    (StopReason::Break, "joint 4 is broken")
                }
                _ => {
                    r.tau_device.at(3).set(&mut v, -120.0);
                    (
                        StopReason::Torque,
                        "joint 4 device torque -120.000 N.m exceeds",
                    )
                }
            };
            m.do_step(&mut v, 0.001, 0.001, &mut ctx).unwrap();
            assert_eq!(r.band_force_command.get(&v), 0.0);
            assert!(r.safety_stop.get(&v));
            assert_eq!(r.stop_reason.get(&v), want as i32);
            assert_eq!(r.stop_joint.get(&v), 4);
            assert_eq!(ctx.messages.len(), 1);
            assert!(ctx.messages[0].1.contains(text), "{:?}", ctx.messages);
            // Latched: the cause going away does not release it ...
            r.limit_active.at(3).set(&mut v, false);
            r.broken.at(3).set(&mut v, false);
            r.tau_device.at(3).set(&mut v, 0.0);
            m.do_step(&mut v, 0.002, 0.001, &mut ctx).unwrap();
            assert_eq!(r.band_force_command.get(&v), 0.0);
            // ... level 0 does.
            r.exercise_level.set(&mut v, 0);
            m.do_step(&mut v, 0.003, 0.001, &mut ctx).unwrap();
            assert!(!r.safety_stop.get(&v));
            r.exercise_level.set(&mut v, 2);
            m.do_step(&mut v, 0.004, 0.001, &mut ctx).unwrap();
            assert_eq!(r.band_force_command.get(&v), 50.0);
            assert_eq!(ctx.messages.len(), 1);
        }
    }

    #[test]
    fn disabled_safety_never_stops() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        r.safety_enabled.set(&mut v, false);
        r.exercise_level.set(&mut v, 1);
        r.broken.at(0).set(&mut v, true);
        r.tau_device.at(0).set(&mut v, 1e4);
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(r.band_force_command.get(&v), 40.0);
        assert!(ctx.messages.is_empty());
    }

    #[test]
    fn state_round_trips_and_corrupt_state_is_refused() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        r.exercise_level.set(&mut v, 1);
        r.broken.at(7).set(&mut v, true);
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        let mut w = StateWriter::default();
        m.save(&mut w);
        let mut fresh = LegCcu::new(&m.vr, &v).unwrap();
        fresh.load(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!(fresh, m);
        let mut bad = w.buf.clone();
        bad[0] = 9;
        let e = fresh.load(&mut StateReader::new(&bad)).unwrap_err();
        assert!(e.contains("stop reason 9"), "{e}");
        assert!(fresh.load(&mut StateReader::new(&w.buf[..5])).is_err());
        assert_eq!(fresh, m);
        // A latch without its joint, and a joint without a latch.
        for (reason, joint) in [(2u64, 0u64), (0, 3)] {
            let mut bad = reason.to_le_bytes().to_vec();
            bad.extend_from_slice(&joint.to_le_bytes());
            let e = fresh.load(&mut StateReader::new(&bad)).unwrap_err();
            assert!(e.contains("a stop names its joint"), "{e}");
            assert_eq!(fresh, m);
        }
        // Every output follows from the latch and the values of the step, the band force
        // command too.
        let mut want = v.clone();
        r.band_force_command.set(&mut want, 1e308);
        m.state_outputs(&mut want);
        assert_eq!(want.real, v.real);
        assert_eq!((&want.integer, &want.boolean), (&v.integer, &v.boolean));
    }
}
