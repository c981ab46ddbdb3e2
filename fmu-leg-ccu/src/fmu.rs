//! The FMI face of the CCU: variable table, reading `Values` into the model's parameters
//! and inputs, writing outputs, the [`fmi_core::Model`] impl.

use crate::model::{CcuParams, Inputs, Latch, StopReason, N};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values,
};

/// Value references of every variable (bases of arrays), in declaration order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Vrs {
    /// `max_band_force` (Real).
    pub max_band_force: usize,
    /// `level_force[1..3]` (Real).
    pub level_force: usize,
    /// `torque_threshold[1..8]` (Real).
    pub torque_threshold: usize,
    /// `tau_device[1..8]` input (Real).
    pub tau_device: usize,
    /// `band_force_command` output (Real).
    pub band_force_command: usize,
    /// `exercise_level` input (Integer).
    pub exercise_level: usize,
    /// `stop_reason` output (Integer).
    pub stop_reason: usize,
    /// `stop_joint` output (Integer).
    pub stop_joint: usize,
    /// `safety_enabled` (Boolean).
    pub safety_enabled: usize,
    /// `stop_on_limit` (Boolean).
    pub stop_on_limit: usize,
    /// `stop_on_break` (Boolean).
    pub stop_on_break: usize,
    /// `limit_active[1..8]` input (Boolean).
    pub limit_active: usize,
    /// `broken[1..8]` input (Boolean).
    pub broken: usize,
    /// `safety_stop` output (Boolean).
    pub safety_stop: usize,
}

/// Declares every variable and returns their value references (what [`Model::declare`]
/// does).
pub fn layout(t: &mut Table) -> Vrs {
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
    let max_band_force = t.real_vr(
        "max_band_force",
        Decl::parameter()
            .typ("Force")
            .range(0.0, 1e4)
            .desc("Largest band force the CCU commands at any level (the device's rating)"),
    ) as usize;
    let level_force = t.real_array_vr("level_force", 3, |k| {
        Decl::parameter()
            .typ("Force")
            .range(0.0, 500.0)
            .desc(format!("Commanded band force at exercise level {k}"))
    }) as usize;
    let torque_threshold = t.real_array_vr("torque_threshold", N, |i| {
        Decl::tunable()
            .typ("Torque")
            .range(0.0, 1000.0)
            .desc(format!(
                "Safety stop when |tau_device[{i}]| exceeds this torque (joint {i})"
            ))
    }) as usize;
    let tau_device = t.real_array_vr("tau_device", N, |i| {
        Decl::input(0.0)
            .typ("Torque")
            .range(-1e5, 1e5)
            .desc(format!("Device torque at joint {i}, from the leg"))
    }) as usize;
    let band_force_command = t.real_vr(
        "band_force_command",
        Decl::output()
            .typ("Force")
            .desc("Commanded compression force of the elastic band (SEBS)"),
    ) as usize;
    let exercise_level = t.integer_vr(
        "exercise_level",
        Decl::discrete_input()
            .start(0)
            .range(0.0, 3.0)
            .desc("Exercise level: 0 off, 1..3 (0 also releases a latched safety stop)"),
    ) as usize;
    let stop_reason = t.enumeration_vr(
        "stop_reason",
        "StopReason",
        Decl::discrete_output().desc("Why the safety stop latched"),
    ) as usize;
    let stop_joint = t.enumeration_vr(
        "stop_joint",
        "LegJoint",
        Decl::discrete_output().desc("Joint that caused the safety stop (none: no stop)"),
    ) as usize;
    let safety_enabled = t.boolean_vr(
        "safety_enabled",
        Decl::tunable().desc("Enables the safety stop"),
    ) as usize;
    let stop_on_limit = t.boolean_vr(
        "stop_on_limit",
        Decl::tunable().desc("Stop when a joint reports its range-of-motion limit"),
    ) as usize;
    let stop_on_break = t.boolean_vr(
        "stop_on_break",
        Decl::tunable().desc("Stop when a joint reports broken"),
    ) as usize;
    let limit_active = t.boolean_array_vr("limit_active", N, |i| {
        Decl::discrete_input().start(false).desc(format!(
            "Joint {i} is at its range-of-motion limit (from the leg)"
        ))
    }) as usize;
    let broken = t.boolean_array_vr("broken", N, |i| {
        Decl::discrete_input()
            .start(false)
            .desc(format!("Joint {i} is broken (from the leg)"))
    }) as usize;
    let safety_stop = t.boolean_vr(
        "safety_stop",
        Decl::discrete_output().desc("The safety stop is latched: the band force command is 0"),
    ) as usize;
    Vrs {
        max_band_force,
        level_force,
        torque_threshold,
        tau_device,
        band_force_command,
        exercise_level,
        stop_reason,
        stop_joint,
        safety_enabled,
        stop_on_limit,
        stop_on_break,
        limit_active,
        broken,
        safety_stop,
    }
}

/// The CCU instance: its value references and the latched safety stop.
#[derive(Clone, Debug, PartialEq)]
pub struct LegCcu {
    vr: Vrs,
    latch: Latch,
}

impl LegCcu {
    /// The parameters in `v`.
    fn params(&self, v: &Values) -> CcuParams {
        let r = &self.vr;
        CcuParams {
            max_band_force: v.real[r.max_band_force],
            level_force: std::array::from_fn(|k| v.real[r.level_force + k]),
            torque_threshold: std::array::from_fn(|i| v.real[r.torque_threshold + i]),
            safety_enabled: v.boolean[r.safety_enabled],
            stop_on_limit: v.boolean[r.stop_on_limit],
            stop_on_break: v.boolean[r.stop_on_break],
        }
    }

    /// The inputs in `v`.
    fn inputs(&self, v: &Values) -> Inputs {
        let r = &self.vr;
        Inputs {
            exercise_level: v.integer[r.exercise_level],
            tau_device: std::array::from_fn(|i| v.real[r.tau_device + i]),
            limit_active: std::array::from_fn(|i| v.boolean[r.limit_active + i]),
            broken: std::array::from_fn(|i| v.boolean[r.broken + i]),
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
        let o = self
            .latch
            .outputs(&self.params(v), v.integer[r.exercise_level]);
        v.real[r.band_force_command] = o.band_force_command;
        v.integer[r.stop_reason] = o.stop_reason as i32;
        v.integer[r.stop_joint] = o.stop_joint;
        v.boolean[r.safety_stop] = o.safety_stop;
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

    type Vars = Vrs;

    fn declare(t: &mut Table) -> Vrs {
        layout(t)
    }

    fn new(vars: &Vrs, _v: &Values) -> Result<Self, String> {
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
    fn levels_map_to_the_parameter_forces() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        for (level, f) in [(0, 0.0), (1, 40.0), (2, 50.0), (3, 60.0), (0, 0.0)] {
            v.integer[r.exercise_level] = level;
            m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
            assert_eq!(v.real[r.band_force_command], f, "level {level}");
        }
        v.real[r.level_force + 2] = 80.0;
        v.integer[r.exercise_level] = 3;
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(v.real[r.band_force_command], 80.0);
        v.real[r.max_band_force] = 70.0;
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(v.real[r.band_force_command], 70.0);
        assert!(ctx.messages.is_empty());
    }

    #[test]
    fn safety_stop_latches_names_the_joint_and_releases_at_level_zero() {
        for case in 0..3 {
            let (_t, mut v, mut m, mut ctx) = setup();
            let r = m.vr;
            v.integer[r.exercise_level] = 2;
            m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
            assert_eq!(v.real[r.band_force_command], 50.0);
            let (want, text) = match case {
                0 => {
                    v.boolean[r.limit_active + 3] = true;
                    (StopReason::Limit, "joint 4 is at its range-of-motion limit")
                }
                1 => {
                    v.boolean[r.broken + 3] = true;
                    (StopReason::Break, "joint 4 is broken")
                }
                _ => {
                    v.real[r.tau_device + 3] = -120.0;
                    (
                        StopReason::Torque,
                        "joint 4 device torque -120.000 N.m exceeds",
                    )
                }
            };
            m.do_step(&mut v, 0.001, 0.001, &mut ctx).unwrap();
            assert_eq!(v.real[r.band_force_command], 0.0);
            assert!(v.boolean[r.safety_stop]);
            assert_eq!(v.integer[r.stop_reason], want as i32);
            assert_eq!(v.integer[r.stop_joint], 4);
            assert_eq!(ctx.messages.len(), 1);
            assert!(ctx.messages[0].1.contains(text), "{:?}", ctx.messages);
            // Latched: the cause going away does not release it ...
            v.boolean[r.limit_active + 3] = false;
            v.boolean[r.broken + 3] = false;
            v.real[r.tau_device + 3] = 0.0;
            m.do_step(&mut v, 0.002, 0.001, &mut ctx).unwrap();
            assert_eq!(v.real[r.band_force_command], 0.0);
            // ... level 0 does.
            v.integer[r.exercise_level] = 0;
            m.do_step(&mut v, 0.003, 0.001, &mut ctx).unwrap();
            assert!(!v.boolean[r.safety_stop]);
            v.integer[r.exercise_level] = 2;
            m.do_step(&mut v, 0.004, 0.001, &mut ctx).unwrap();
            assert_eq!(v.real[r.band_force_command], 50.0);
            assert_eq!(ctx.messages.len(), 1);
        }
    }

    #[test]
    fn disabled_safety_never_stops() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        v.boolean[r.safety_enabled] = false;
        v.integer[r.exercise_level] = 1;
        v.boolean[r.broken] = true;
        v.real[r.tau_device] = 1e4;
        m.do_step(&mut v, 0.0, 0.001, &mut ctx).unwrap();
        assert_eq!(v.real[r.band_force_command], 40.0);
        assert!(ctx.messages.is_empty());
    }

    #[test]
    fn state_round_trips_and_corrupt_state_is_refused() {
        let (_t, mut v, mut m, mut ctx) = setup();
        let r = m.vr;
        v.integer[r.exercise_level] = 1;
        v.boolean[r.broken + 7] = true;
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
        want.real[r.band_force_command] = 1e308;
        m.state_outputs(&mut want);
        assert_eq!(want.real, v.real);
        assert_eq!((&want.integer, &want.boolean), (&v.integer, &v.boolean));
    }
}
