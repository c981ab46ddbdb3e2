//! The FMI face of the Astronaut: variable table, reading `Values` into the model's
//! parameters and inputs, writing its outputs, and the [`fmi_core::Model`] impl.

use crate::model::{
    outputs, AstronautParams, Inputs, Mode, ANKLE_TERMS, HIP_KNEE_TERMS, N, TORQUE_TERMS,
};
use fmi_core::{Ctx, Decl, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values};
use std::f64::consts::PI;

/// Value references (bases of arrays) of every variable.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Vrs {
    /// `period` (Real).
    pub period: usize,
    /// `hip_flexion_fourier[1..9]`.
    pub hip_fourier: usize,
    /// `knee_flexion_fourier[1..9]`.
    pub knee_fourier: usize,
    /// `ankle_dorsiflexion_fourier[1..13]`.
    pub ankle_fourier: usize,
    /// `hip_sign`, `knee_sign`, `ankle_sign` (consecutive).
    pub signs: usize,
    /// `ramp_time`.
    pub ramp_time: usize,
    /// `hold_pose[1..8]`.
    pub hold_pose: usize,
    /// `kp[1..8]`.
    pub kp: usize,
    /// `kd[1..8]`.
    pub kd: usize,
    /// `tau_max[1..8]`.
    pub tau_max: usize,
    /// `tau_constant[1..8]`.
    pub tau_constant: usize,
    /// `hold_kp[1..8]`.
    pub hold_kp: usize,
    /// `hold_kd[1..8]`.
    pub hold_kd: usize,
    /// `q[1..8]` input.
    pub q: usize,
    /// `qd[1..8]` input.
    pub qd: usize,
    /// `tau_human[1..8]` output.
    pub tau_human: usize,
    /// `q_ref[1..8]` output.
    pub q_ref: usize,
    /// `qd_ref[1..8]` output.
    pub qd_ref: usize,
    /// `mode` (Integer store, Enumeration [`Mode`]).
    pub mode: usize,
    /// `hip_joint`, `knee_joint`, `ankle_joint` (Integer store, Enumeration `LegJoint`,
    /// consecutive).
    pub joints: usize,
    /// `hip_torque_fourier[1..21]`, then `knee_torque_fourier`, `ankle_torque_fourier`
    /// (consecutive, `TORQUE_TERMS` each).
    pub torque_fourier: usize,
    /// `compliant_gain` (Real).
    pub compliant_gain: usize,
    /// `tau_ramp[1..8]` (Real).
    pub tau_ramp: usize,
    /// `tau_ramp_start`, `tau_ramp_duration` (Real, consecutive).
    pub tau_ramp_time: usize,
}

/// Declares every variable and returns their value references (what [`Model::declare`]
/// does).
pub fn layout(t: &mut Table) -> Vrs {
    t.enumeration_type_values(
        "Mode",
        &[
            (
                "walking",
                Mode::Walking as i32,
                "Gait pattern (Fourier fit to Winter's data) tracked by PD control",
            ),
            (
                "constant_torques",
                Mode::ConstantTorques as i32,
                "Constant joint torques tau_constant, ramped in, plus the linear ramp tau_ramp \
                 and posture control",
            ),
            (
                "compliant_walking",
                Mode::CompliantWalking as i32,
                "The gait driven by the feed-forward torque pattern plus compliant_gain of the \
                 PD tracking",
            ),
        ],
    );
    let joint_desc: Vec<String> = limb::leg::JOINT_NAMES
        .iter()
        .enumerate()
        .map(|(i, n)| format!("Leg joint {} ({n}, Table I order)", i + 1))
        .collect();
    let items: Vec<(&str, i32, &str)> = limb::leg::JOINT_NAMES
        .iter()
        .zip(&joint_desc)
        .enumerate()
        .map(|(i, (n, d))| (*n, i as i32 + 1, d.as_str()))
        .collect();
    t.enumeration_type_values("LegJoint", &items);
    let period = t.real_vr(
        "period",
        Decl::tunable()
            .typ("Time")
            .range(0.1, 100.0)
            .desc("Gait period"),
    ) as usize;
    let fourier_decl = |what: &'static str| {
        move |k: usize| {
            Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
                "Fourier coefficient {k} of the {what}, order a0, a1, b1, a2, b2, ..."
            ))
        }
    };
    let hip_fourier = t.real_array_vr(
        "hip_flexion_fourier",
        HIP_KNEE_TERMS,
        fourier_decl("hip flexion gait angle"),
    ) as usize;
    let knee_fourier = t.real_array_vr(
        "knee_flexion_fourier",
        HIP_KNEE_TERMS,
        fourier_decl("knee flexion gait angle"),
    ) as usize;
    let ankle_fourier = t.real_array_vr(
        "ankle_dorsiflexion_fourier",
        ANKLE_TERMS,
        fourier_decl("ankle dorsiflexion gait angle"),
    ) as usize;
    let signs = t.real_vr(
        "hip_sign",
        Decl::parameter()
            .range(-1.0, 1.0)
            .desc("Sign from gait-lab hip flexion to the leg joint angle (+1 or -1)"),
    ) as usize;
    t.real_vr(
        "knee_sign",
        Decl::parameter()
            .range(-1.0, 1.0)
            .desc("Sign from gait-lab knee flexion to the leg joint angle (+1 or -1)"),
    );
    t.real_vr(
        "ankle_sign",
        Decl::parameter()
            .range(-1.0, 1.0)
            .desc("Sign from gait-lab ankle dorsiflexion to the leg joint angle (+1 or -1)"),
    );
    let ramp_time = t.real_vr(
        "ramp_time",
        Decl::parameter()
            .typ("Time")
            .range(0.0, 1000.0)
            .desc("Time over which the reference blends from hold_pose into the gait"),
    ) as usize;
    let hold_pose = t.real_array_vr("hold_pose", N, |i| {
        Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
            "Angle held by joint {i} when the gait does not drive it"
        ))
    }) as usize;
    let kp = t.real_array_vr("kp", N, |i| {
        Decl::tunable()
            .typ("RotationalStiffness")
            .range(0.0, 1e5)
            .desc(format!(
                "Proportional gain of the human's PD control of joint {i}"
            ))
    }) as usize;
    let kd = t.real_array_vr("kd", N, |i| {
        Decl::tunable()
            .typ("RotationalDamping")
            .range(0.0, 1e4)
            .desc(format!(
                "Derivative gain of the human's PD control of joint {i}"
            ))
    }) as usize;
    let tau_max = t.real_array_vr("tau_max", N, |i| {
        Decl::tunable()
            .typ("Torque")
            .range(0.0, 1e4)
            .desc(format!("Saturation of the human's PD torque at joint {i}"))
    }) as usize;
    let tau_constant = t.real_array_vr("tau_constant", N, |i| {
        Decl::tunable()
            .typ("Torque")
            .range(-1e4, 1e4)
            .desc(format!("Human torque at joint {i} in constant-torque mode"))
    }) as usize;
    let hold_kp = t.real_array_vr("hold_kp", N, |i| {
        Decl::tunable()
            .typ("RotationalStiffness")
            .range(0.0, 1e5)
            .desc(format!(
                "Constant-torque mode: posture stiffness holding joint {i} at hold_pose"
            ))
    }) as usize;
    let hold_kd = t.real_array_vr("hold_kd", N, |i| {
        Decl::tunable()
            .typ("RotationalDamping")
            .range(0.0, 1e4)
            .desc(format!(
                "Constant-torque mode: posture damping of joint {i}"
            ))
    }) as usize;
    let q = t.real_array_vr("q", N, |i| {
        Decl::input(0.0)
            .typ("Angle")
            .range(-2.0 * PI, 2.0 * PI)
            .desc(format!("Leg joint angle {i} (from the leg)"))
    }) as usize;
    let qd = t.real_array_vr("qd", N, |i| {
        Decl::input(0.0)
            .typ("AngularVelocity")
            .range(-1e4, 1e4)
            .desc(format!("Leg joint velocity {i} (from the leg)"))
    }) as usize;
    let tau_human = t.real_array_vr("tau_human", N, |i| {
        Decl::output()
            .typ("Torque")
            .desc(format!("Human joint torque at joint {i} (to the leg)"))
    }) as usize;
    let q_ref = t.real_array_vr("q_ref", N, |i| {
        Decl::output()
            .typ("Angle")
            .desc(format!("Reference angle of joint {i} (walking mode)"))
    }) as usize;
    let qd_ref = t.real_array_vr("qd_ref", N, |i| {
        Decl::output()
            .typ("AngularVelocity")
            .desc(format!("Reference velocity of joint {i} (walking mode)"))
    }) as usize;
    let mode = t.enumeration_vr(
        "mode",
        "Mode",
        Decl::tunable().desc(
            "walking (PD tracking of the gait), constant_torques, or compliant_walking \
             (feed-forward gait torques plus low-gain PD tracking)",
        ),
    ) as usize;
    let joints = t.enumeration_vr(
        "hip_joint",
        "LegJoint",
        Decl::parameter().desc("Leg joint driven by the hip flexion gait angle"),
    ) as usize;
    let knee = t.enumeration_vr(
        "knee_joint",
        "LegJoint",
        Decl::parameter().desc("Leg joint driven by the knee flexion gait angle"),
    ) as usize;
    let ankle = t.enumeration_vr(
        "ankle_joint",
        "LegJoint",
        Decl::parameter().desc("Leg joint driven by the ankle dorsiflexion gait angle"),
    ) as usize;
    debug_assert!(
        knee == joints + 1 && ankle == joints + 2,
        "hip_joint, knee_joint, ankle_joint are consecutive"
    );
    let torque_decl = |what: &'static str| {
        move |k: usize| {
            Decl::parameter()
                .typ("Torque")
                .range(-1000.0, 1000.0)
                .desc(format!(
                    "Compliant walking: Fourier coefficient {k} of the feed-forward {what} torque \
                 (leg joint sign), order a0, a1, b1, a2, b2, ..."
                ))
        }
    };
    let torque_fourier =
        t.real_array_vr("hip_torque_fourier", TORQUE_TERMS, torque_decl("hip")) as usize;
    t.real_array_vr("knee_torque_fourier", TORQUE_TERMS, torque_decl("knee"));
    t.real_array_vr("ankle_torque_fourier", TORQUE_TERMS, torque_decl("ankle"));
    let compliant_gain = t.real_vr(
        "compliant_gain",
        Decl::tunable().range(0.0, 1.0).desc(
            "Compliant walking: fraction of kp and kd used for tracking on top of the \
             feed-forward torques (1)",
        ),
    ) as usize;
    let tau_ramp = t.real_array_vr("tau_ramp", N, |i| {
        Decl::tunable().typ("Torque").range(-1e4, 1e4).desc(format!(
            "Constant-torque mode: torque at joint {i} reached by the linear ramp \
             (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)"
        ))
    }) as usize;
    let tau_ramp_time = t.real_vr(
        "tau_ramp_start",
        Decl::tunable()
            .typ("Time")
            .range(0.0, 1e6)
            .desc("Constant-torque mode: time at which the linear torque ramp tau_ramp starts"),
    ) as usize;
    t.real_vr(
        "tau_ramp_duration",
        Decl::tunable()
            .typ("Time")
            .range(0.0, 1e6)
            .desc("Constant-torque mode: duration of the linear torque ramp tau_ramp"),
    );
    Vrs {
        torque_fourier,
        compliant_gain,
        tau_ramp,
        tau_ramp_time,
        period,
        hip_fourier,
        knee_fourier,
        ankle_fourier,
        signs,
        ramp_time,
        hold_pose,
        kp,
        kd,
        tau_max,
        tau_constant,
        hold_kp,
        hold_kd,
        q,
        qd,
        tau_human,
        q_ref,
        qd_ref,
        mode,
        joints,
    }
}

/// The astronaut (no continuous state; it remembers the time of its outputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Astronaut {
    vr: Vrs,
    time: f64,
}

/// `K` consecutive Reals of `v` from `base`.
fn reals<const K: usize>(v: &Values, base: usize) -> [f64; K] {
    let mut x = [0.0; K];
    x.copy_from_slice(&v.real[base..base + K]);
    x
}

impl Astronaut {
    /// The value references.
    pub fn vrs(&self) -> &Vrs {
        &self.vr
    }

    /// The model's parameters, as now in `v`.
    pub fn params(&self, v: &Values) -> AstronautParams {
        let r = &self.vr;
        let tf = |k: usize| reals::<TORQUE_TERMS>(v, r.torque_fourier + k * TORQUE_TERMS);
        let mut joints = [0; 3];
        joints.copy_from_slice(&v.integer[r.joints..r.joints + 3]);
        AstronautParams {
            mode: Mode::from_value(v.integer[r.mode]),
            period: v.real[r.period],
            hip_flexion_fourier: reals(v, r.hip_fourier),
            knee_flexion_fourier: reals(v, r.knee_fourier),
            ankle_dorsiflexion_fourier: reals(v, r.ankle_fourier),
            signs: reals(v, r.signs),
            joints,
            ramp_time: v.real[r.ramp_time],
            hold_pose: reals(v, r.hold_pose),
            kp: reals(v, r.kp),
            kd: reals(v, r.kd),
            tau_max: reals(v, r.tau_max),
            tau_constant: reals(v, r.tau_constant),
            hold_kp: reals(v, r.hold_kp),
            hold_kd: reals(v, r.hold_kd),
            torque_fourier: [tf(0), tf(1), tf(2)],
            compliant_gain: v.real[r.compliant_gain],
            tau_ramp: reals(v, r.tau_ramp),
            tau_ramp_start: v.real[r.tau_ramp_time],
            tau_ramp_duration: v.real[r.tau_ramp_time + 1],
        }
    }

    fn check(&self, v: &Values) -> Result<(), String> {
        self.params(v).check()
    }

    fn outputs(&self, v: &mut Values, t: f64) {
        let r = self.vr;
        let u = Inputs {
            q: reals(v, r.q),
            qd: reals(v, r.qd),
        };
        let y = outputs(&self.params(v), &u, t);
        v.real[r.q_ref..r.q_ref + N].copy_from_slice(&y.q_ref);
        v.real[r.qd_ref..r.qd_ref + N].copy_from_slice(&y.qd_ref);
        v.real[r.tau_human..r.tau_human + N].copy_from_slice(&y.tau_human);
    }
}

impl Model for Astronaut {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Astronaut",
        model_identifier: "Astronaut",
        description: "The astronaut's intent for the STAMAS leg: a walking pattern (Fourier fit \
            to Winter's gait data) tracked by PD control, constant and ramped joint torques, or \
            compliant walking (feed-forward gait torques plus low-gain PD tracking)",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("astronaut.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/astronaut.toml");
    const EQUATIONS_HTML: &'static str = "<p>Walking (mode 1): theta(phi) = a0 + sum_k [a_k \
        cos(2 pi k phi) + b_k sin(2 pi k phi)], phi = t / period, for hip flexion, knee flexion \
        and ankle dorsiflexion (degrees); q_ref = hold + s(t) (sign theta - hold) with \
        s = 3x<sup>2</sup> - 2x<sup>3</sup>, x = min(t / ramp_time, 1); joints the gait does not \
        drive track hold_pose; tau_human = clamp(kp (q_ref - q) + kd (qd_ref - qd), -tau_max, \
        tau_max).</p><p>Constant torques (mode 2): tau_human = s(t) tau_constant + r(t) tau_ramp + \
        hold_kp (hold_pose - q) - hold_kd qd, r(t) = clamp((t - tau_ramp_start) / \
        tau_ramp_duration, 0, 1).</p><p>Compliant walking (mode 3): tau_human = clamp(s(t) \
        tau_ff(t) + compliant_gain (kp (q_ref - q) + kd (qd_ref - qd)), -tau_max, tau_max), \
        tau_ff a Fourier series in t / period (hip_torque_fourier, knee_torque_fourier, \
        ankle_torque_fourier, N.m) on hip_joint, knee_joint, ankle_joint.</p><p>Outputs after \
        doStep(t, h) use the reference at t + h and the inputs held during the step.</p>";

    type Vars = Vrs;

    fn declare(t: &mut Table) -> Vrs {
        layout(t)
    }

    fn new(vars: &Vrs, v: &Values) -> Result<Self, String> {
        let a = Astronaut {
            vr: *vars,
            time: 0.0,
        };
        a.check(v)?;
        Ok(a)
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        self.check(v)?;
        // The outputs at init are those of the start time of fmi2SetupExperiment.
        self.time = ctx.time();
        self.outputs(v, self.time);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        _ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        // The Astronaut keeps its own clock (the sum of the steps), so that a restored state
        // continues bit for bit whatever rounding the master's time carries; it follows the
        // master's time when that jumps (a first step from another start time).
        if (t - self.time).abs() > 1e-9 * t.abs().max(1.0) {
            self.time = t;
        }
        self.time += h;
        self.outputs(v, self.time);
        Ok(())
    }

    /// Every output, from the clock and the inputs and parameters in `v` (those of the step:
    /// the check runs only when nothing was set since), so that a restored clock must give
    /// the restored references and torques.
    fn state_outputs(&self, v: &mut Values) {
        self.outputs(v, self.time);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64(self.time);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let t = r.f64()?;
        if !t.is_finite() {
            return Err(format!("state corrupt: time {t} is not finite"));
        }
        self.time = t;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{feed_forward, reference};
    use fmi_core::CollectCtx;

    fn setup() -> (Table, Values, Astronaut) {
        let meta = fmi_core::Meta::<Astronaut>::build().unwrap();
        let mut v = meta.defaults.clone();
        let mut a = meta.model(&v).unwrap();
        a.initialize(&mut v, &mut CollectCtx::default()).unwrap();
        (meta.table.clone(), v, a)
    }

    #[test]
    fn the_gait_coefficients_are_angles_in_rad_winters_degrees_converted() {
        // Winter's (2009) fits in deg, as the parameter file's comments give them.
        let winter: [(&str, &[f64]); 3] = [
            (
                "hip_flexion_fourier",
                &[7.21, 10.64, -6.74, -3.89, -2.03, -0.89, 2.15, -0.17, -0.13],
            ),
            (
                "knee_flexion_fourier",
                &[21.78, -7.51, -19.35, -13.16, 9.15, 0.11, 3.86, -1.07, 1.02],
            ),
            (
                "ankle_dorsiflexion_fourier",
                &[
                    2.54, 0.89, 7.73, 3.63, -9.40, -3.04, 0.09, 3.25, -0.97, -0.60, -1.71, 1.16,
                    0.66,
                ],
            ),
        ];
        let (table, v, _) = setup();
        for (name, deg) in winter {
            for (k, d) in deg.iter().enumerate() {
                let var = table.by_name(&format!("{name}[{}]", k + 1)).unwrap();
                assert_eq!(var.decl.declared_type, Some("Angle"), "{}", var.name);
                assert_eq!(v.real[var.vr as usize], d.to_radians(), "{}", var.name);
            }
        }
    }

    #[test]
    fn the_outputs_of_a_restored_state_follow_from_its_clock() {
        let (_, mut v, mut a) = setup();
        for k in 0..5 {
            a.do_step(&mut v, k as f64 * 0.01, 0.01, &mut CollectCtx::default())
                .unwrap();
        }
        let mut want = v.clone();
        want.real[a.vr.tau_human] = 1e308;
        a.state_outputs(&mut want);
        assert_eq!(
            want.real.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            v.real.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        let mut w = StateWriter::default();
        StateWriter::f64(&mut w, 1e308);
        let mut b = Astronaut::new(&a.vr, &v).unwrap();
        b.load(&mut StateReader::new(&w.buf)).unwrap();
        let mut got = v.clone();
        b.state_outputs(&mut got);
        assert_ne!(got.real, v.real, "a forged clock gives other references");
    }

    #[test]
    fn gait_has_the_fitted_range_of_motion() {
        // Winter's normal gait: knee flexion about 0..65 deg, hip about -15..+25 deg.
        let (_t, v, a) = setup();
        let (mut kmin, mut kmax, mut hmin, mut hmax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for k in 0..1000 {
            let t = 2.0 + k as f64 * 0.987 / 1000.0;
            let (q, _) = reference(&a.params(&v), t);
            let knee = -q[3].to_degrees();
            let hip = q[2].to_degrees();
            kmin = kmin.min(knee);
            kmax = kmax.max(knee);
            hmin = hmin.min(hip);
            hmax = hmax.max(hip);
        }
        assert!(
            (-5.0..5.0).contains(&kmin) && (55.0..75.0).contains(&kmax),
            "{kmin} {kmax}"
        );
        assert!(
            (-20.0..-5.0).contains(&hmin) && (15.0..35.0).contains(&hmax),
            "{hmin} {hmax}"
        );
    }

    #[test]
    fn reference_velocity_is_the_derivative_of_the_reference() {
        let (_t, v, a) = setup();
        let r = a.vr;
        for t in [0.1, 0.5, 0.99, 1.7, 3.3] {
            let e = 1e-6;
            let (qp, _) = reference(&a.params(&v), t + e);
            let (qm, _) = reference(&a.params(&v), t - e);
            let (_, qd) = reference(&a.params(&v), t);
            for i in 0..N {
                let fd = (qp[i] - qm[i]) / (2.0 * e);
                assert!(
                    (fd - qd[i]).abs() < 1e-6 * (1.0 + qd[i].abs()),
                    "t {t} joint {i}"
                );
            }
        }
        // Before any ramp: the hold pose, at rest.
        let (q0, qd0) = reference(&a.params(&v), 0.0);
        assert_eq!(q0[6], -18f64.to_radians());
        assert!(q0.iter().zip(&v.real[r.hold_pose..]).all(|(a, b)| a == b));
        assert!(qd0.iter().all(|x| *x == 0.0));
    }

    #[test]
    fn pd_torque_pushes_toward_the_reference_and_saturates() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        let mut ctx = CollectCtx::default();
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        let (q_ref, _) = reference(&a.params(&v), 5.001);
        assert_eq!(v.real[r.q_ref..r.q_ref + N], q_ref);
        // knee lagging behind its reference by 0.01 rad -> restoring torque kp * 0.01.
        v.real[r.q + 3] = q_ref[3] - 0.01;
        v.real[r.qd + 3] = v.real[r.qd_ref + 3];
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        assert!((v.real[r.tau_human + 3] - 200.0 * 0.01).abs() < 1e-9);
        v.real[r.q + 3] = q_ref[3] - 10.0;
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        assert_eq!(v.real[r.tau_human + 3], 100.0);
    }

    #[test]
    fn constant_mode_outputs_the_constant_torques() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        v.integer[r.mode] = Mode::ConstantTorques as i32;
        v.real[r.q + 2] = 1.0;
        a.do_step(&mut v, 0.0, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(v.real[r.tau_human + 2], 25.0);
        a.do_step(&mut v, 0.5, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(
            v.real[r.tau_human..r.tau_human + N],
            [0., 0., 50., 0., 0., 0., 0., 0.]
        );
        // Posture hold on joint 1: restoring spring and damper.
        v.real[r.hold_kp] = 200.0;
        v.real[r.hold_kd] = 10.0;
        v.real[r.q] = 0.01;
        v.real[r.qd] = 0.1;
        a.do_step(&mut v, 1.0, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert!((v.real[r.tau_human] - (-2.0 - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn constant_mode_ramps_tau_ramp_in_linearly_and_holds_it() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        v.integer[r.mode] = 2;
        v.real[r.tau_constant + 2] = 0.0;
        v.real[r.tau_ramp + 3] = 14.0;
        v.real[r.tau_ramp_time] = 30.0;
        v.real[r.tau_ramp_time + 1] = 15.0;
        let mut ctx = CollectCtx::default();
        let mut knee_at = |a: &mut Astronaut, v: &mut Values, t: f64| {
            a.do_step(v, t - 0.5, 0.5, &mut ctx).unwrap();
            v.real[r.tau_human + 3]
        };
        assert_eq!(knee_at(&mut a, &mut v, 29.5), 0.0);
        assert!((knee_at(&mut a, &mut v, 37.5) - 7.0).abs() < 1e-12);
        assert_eq!(knee_at(&mut a, &mut v, 45.0), 14.0);
        assert_eq!(knee_at(&mut a, &mut v, 90.0), 14.0);
        // Only the knee.
        assert!(v.real[r.tau_human..r.tau_human + N]
            .iter()
            .enumerate()
            .all(|(i, x)| i == 3 || *x == 0.0));
    }

    #[test]
    fn compliant_walking_adds_the_feed_forward_pattern_to_scaled_pd() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        v.integer[r.mode] = 3;
        v.real[r.compliant_gain] = 0.3;
        // Knee pattern 2 + 3 cos(2 pi t / period); hip and ankle 0.
        for k in 0..3 * TORQUE_TERMS {
            v.real[r.torque_fourier + k] = 0.0;
        }
        v.real[r.torque_fourier + TORQUE_TERMS] = 2.0;
        v.real[r.torque_fourier + TORQUE_TERMS + 1] = 3.0;
        let period = v.real[r.period];
        let t = 10.0 * period; // after the ramp, phi = 0
        let (q_ref, qd_ref) = reference(&a.params(&v), t);
        for i in 0..N {
            v.real[r.q + i] = q_ref[i] - 0.01;
            v.real[r.qd + i] = qd_ref[i];
        }
        a.do_step(&mut v, t - 0.001, 0.001, &mut CollectCtx::default())
            .unwrap();
        let tau = &v.real[r.tau_human..r.tau_human + N];
        // knee: 5 N.m of pattern plus 0.3 * 200 * 0.01; hip: 0.3 * 300 * 0.01.
        assert!((tau[3] - (5.0 + 0.6)).abs() < 1e-9, "{}", tau[3]);
        assert!((tau[2] - 0.9).abs() < 1e-9, "{}", tau[2]);
        let ff = feed_forward(&a.params(&v), t);
        assert!((ff[3] - 5.0).abs() < 1e-12 && ff[2] == 0.0 && ff[5] == 0.0);
        // Saturation applies to the sum.
        v.real[r.torque_fourier + TORQUE_TERMS] = 500.0;
        a.do_step(&mut v, t, 0.001, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(v.real[r.tau_human + 3], v.real[r.tau_max + 3]);
    }

    #[test]
    fn shipped_torque_pattern_is_set_and_smooth() {
        // The shipped pattern (a fit to the device-off walk) is not all zeros, and its knee
        // torque stays within the PD saturation over a cycle.
        let (_t, v, a) = setup();
        let r = a.vr;
        let c = &v.real[r.torque_fourier..r.torque_fourier + 3 * TORQUE_TERMS];
        assert!(c.iter().any(|x| *x != 0.0));
        let period = v.real[r.period];
        for k in 0..200 {
            let ff = feed_forward(&a.params(&v), k as f64 * period / 200.0);
            for (j, x) in ff.iter().enumerate() {
                assert!(x.abs() <= v.real[r.tau_max + j], "joint {j}: {x}");
            }
        }
    }

    #[test]
    fn bad_joint_mapping_and_signs_are_refused_by_name() {
        let (_t, mut v, a) = setup();
        let r = a.vr;
        v.integer[r.joints + 1] = 3;
        let e = Astronaut::new(&r, &v).unwrap_err();
        assert!(e.contains("hip_joint, knee_joint, ankle_joint"), "{e}");
        v.integer[r.joints + 1] = 4;
        v.real[r.signs + 2] = 0.5;
        let e = Astronaut::new(&r, &v).unwrap_err();
        assert!(e.contains("ankle_sign must be +1 or -1, got 0.5"), "{e}");
    }

    #[test]
    fn state_round_trips() {
        let (_t, mut v, mut a) = setup();
        a.do_step(&mut v, 1.0, 0.25, &mut CollectCtx::default())
            .unwrap();
        let mut w = StateWriter::default();
        a.save(&mut w);
        let mut b = Astronaut::new(&a.vr, &v).unwrap();
        b.load(&mut StateReader::new(&w.buf)).unwrap();
        assert_eq!(a, b);
        let nan = f64::NAN.to_bits().to_le_bytes();
        assert!(b.load(&mut StateReader::new(&nan)).is_err());
        assert_eq!(a, b);
    }
}
