//! The FMI face of the Astronaut: variable table, reading `Values` into the model's
//! parameters and inputs, writing its outputs, and the [`fmi_core::Model`] impl.

use crate::model::{
    outputs, AstronautParams, Inputs, Mode, ANKLE_TERMS, HIP_KNEE_TERMS, N, TORQUE_TERMS,
};
use fmi_core::handle::{Enumeration, Real, RealArray};
use fmi_core::{Ctx, Decl, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values};
use std::f64::consts::PI;

fmi_core::variables! {
    /// The Astronaut's variables, each declared once here (value references in this order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Vars;
    /// Declares the enumeration types `Mode` and `LegJoint` and every variable and returns
    /// the handles (what [`Model::declare`] does).
    pub fn declare(t) {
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
        let fourier_decl = |what: &'static str| {
            move |k: usize| {
                Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
                    "Fourier coefficient {k} of the {what}, order a0, a1, b1, a2, b2, ..."
                ))
            }
        };
        let sign_decl = |what: &str| {
            Decl::parameter()
                .range(-1.0, 1.0)
                .desc(format!("Sign from gait-lab {what} to the leg joint angle (+1 or -1)"))
        };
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
    } {
        /// Gait period.
        period: Real = t.real(
            "period",
            Decl::tunable()
                .typ("Time")
                .range(0.1, 100.0)
                .desc("Gait period"),
        ),
        /// Fourier coefficients of the hip flexion gait angle.
        hip_flexion_fourier: RealArray<HIP_KNEE_TERMS> =
            t.real_array("hip_flexion_fourier", fourier_decl("hip flexion gait angle")),
        /// Fourier coefficients of the knee flexion gait angle.
        knee_flexion_fourier: RealArray<HIP_KNEE_TERMS> =
            t.real_array("knee_flexion_fourier", fourier_decl("knee flexion gait angle")),
        /// Fourier coefficients of the ankle dorsiflexion gait angle.
        ankle_dorsiflexion_fourier: RealArray<ANKLE_TERMS> = t.real_array(
            "ankle_dorsiflexion_fourier",
            fourier_decl("ankle dorsiflexion gait angle"),
        ),
        /// Sign from gait-lab hip flexion to the leg joint angle.
        hip_sign: Real = t.real("hip_sign", sign_decl("hip flexion")),
        /// Sign from gait-lab knee flexion to the leg joint angle.
        knee_sign: Real = t.real("knee_sign", sign_decl("knee flexion")),
        /// Sign from gait-lab ankle dorsiflexion to the leg joint angle.
        ankle_sign: Real = t.real("ankle_sign", sign_decl("ankle dorsiflexion")),
        /// Time over which the reference blends from `hold_pose` into the gait.
        ramp_time: Real = t.real(
            "ramp_time",
            Decl::parameter()
                .typ("Time")
                .range(0.0, 1000.0)
                .desc("Time over which the reference blends from hold_pose into the gait"),
        ),
        /// Angle held by each joint the gait does not drive.
        hold_pose: RealArray<N> = t.real_array("hold_pose", |i| {
            Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
                "Angle held by joint {i} when the gait does not drive it"
            ))
        }),
        /// Proportional gains of the human's PD control.
        kp: RealArray<N> = t.real_array("kp", |i| {
            Decl::tunable()
                .typ("RotationalStiffness")
                .range(0.0, 1e5)
                .desc(format!(
                    "Proportional gain of the human's PD control of joint {i}"
                ))
        }),
        /// Derivative gains of the human's PD control.
        kd: RealArray<N> = t.real_array("kd", |i| {
            Decl::tunable()
                .typ("RotationalDamping")
                .range(0.0, 1e4)
                .desc(format!(
                    "Derivative gain of the human's PD control of joint {i}"
                ))
        }),
        /// Saturation of the human's PD torque.
        tau_max: RealArray<N> = t.real_array("tau_max", |i| {
            Decl::tunable()
                .typ("Torque")
                .range(0.0, 1e4)
                .desc(format!("Saturation of the human's PD torque at joint {i}"))
        }),
        /// Constant-torque mode: the constant torques.
        tau_constant: RealArray<N> = t.real_array("tau_constant", |i| {
            Decl::tunable()
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc(format!("Human torque at joint {i} in constant-torque mode"))
        }),
        /// Constant-torque mode: posture stiffness.
        hold_kp: RealArray<N> = t.real_array("hold_kp", |i| {
            Decl::tunable()
                .typ("RotationalStiffness")
                .range(0.0, 1e5)
                .desc(format!(
                    "Constant-torque mode: posture stiffness holding joint {i} at hold_pose"
                ))
        }),
        /// Constant-torque mode: posture damping.
        hold_kd: RealArray<N> = t.real_array("hold_kd", |i| {
            Decl::tunable()
                .typ("RotationalDamping")
                .range(0.0, 1e4)
                .desc(format!(
                    "Constant-torque mode: posture damping of joint {i}"
                ))
        }),
        /// Leg joint angles, from the leg.
        q: RealArray<N> = t.real_array("q", |i| {
            Decl::input(0.0)
                .typ("Angle")
                .range(-2.0 * PI, 2.0 * PI)
                .desc(format!("Leg joint angle {i} (from the leg)"))
        }),
        /// Leg joint velocities, from the leg.
        qd: RealArray<N> = t.real_array("qd", |i| {
            Decl::input(0.0)
                .typ("AngularVelocity")
                .range(-1e4, 1e4)
                .desc(format!("Leg joint velocity {i} (from the leg)"))
        }),
        /// Human joint torques, to the leg.
        tau_human: RealArray<N> = t.real_array("tau_human", |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Human joint torque at joint {i} (to the leg)"))
        }),
        /// Reference angles.
        q_ref: RealArray<N> = t.real_array("q_ref", |i| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Reference angle of joint {i} (walking mode)"))
        }),
        /// Reference velocities.
        qd_ref: RealArray<N> = t.real_array("qd_ref", |i| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Reference velocity of joint {i} (walking mode)"))
        }),
        /// Which of the three modes.
        mode: Enumeration = t.enumeration(
            "mode",
            "Mode",
            Decl::tunable().desc(
                "walking (PD tracking of the gait), constant_torques, or compliant_walking \
                 (feed-forward gait torques plus low-gain PD tracking)",
            ),
        ),
        /// Leg joint driven by the hip flexion gait angle.
        hip_joint: Enumeration = t.enumeration(
            "hip_joint",
            "LegJoint",
            Decl::parameter().desc("Leg joint driven by the hip flexion gait angle"),
        ),
        /// Leg joint driven by the knee flexion gait angle.
        knee_joint: Enumeration = t.enumeration(
            "knee_joint",
            "LegJoint",
            Decl::parameter().desc("Leg joint driven by the knee flexion gait angle"),
        ),
        /// Leg joint driven by the ankle dorsiflexion gait angle.
        ankle_joint: Enumeration = t.enumeration(
            "ankle_joint",
            "LegJoint",
            Decl::parameter().desc("Leg joint driven by the ankle dorsiflexion gait angle"),
        ),
        /// Compliant walking: feed-forward hip torque series.
        hip_torque_fourier: RealArray<TORQUE_TERMS> =
            t.real_array("hip_torque_fourier", torque_decl("hip")),
        /// Compliant walking: feed-forward knee torque series.
        knee_torque_fourier: RealArray<TORQUE_TERMS> =
            t.real_array("knee_torque_fourier", torque_decl("knee")),
        /// Compliant walking: feed-forward ankle torque series.
        ankle_torque_fourier: RealArray<TORQUE_TERMS> =
            t.real_array("ankle_torque_fourier", torque_decl("ankle")),
        /// Compliant walking: fraction of `kp` and `kd` used for tracking.
        compliant_gain: Real = t.real(
            "compliant_gain",
            Decl::tunable().range(0.0, 1.0).desc(
                "Compliant walking: fraction of kp and kd used for tracking on top of the \
                 feed-forward torques (1)",
            ),
        ),
        /// Constant-torque mode: torques reached by the linear ramp.
        tau_ramp: RealArray<N> = t.real_array("tau_ramp", |i| {
            Decl::tunable().typ("Torque").range(-1e4, 1e4).desc(format!(
                "Constant-torque mode: torque at joint {i} reached by the linear ramp \
                 (0 at tau_ramp_start, full at tau_ramp_start + tau_ramp_duration, then held)"
            ))
        }),
        /// Constant-torque mode: start of the linear torque ramp.
        tau_ramp_start: Real = t.real(
            "tau_ramp_start",
            Decl::tunable()
                .typ("Time")
                .range(0.0, 1e6)
                .desc("Constant-torque mode: time at which the linear torque ramp tau_ramp starts"),
        ),
        /// Constant-torque mode: duration of the linear torque ramp.
        tau_ramp_duration: Real = t.real(
            "tau_ramp_duration",
            Decl::tunable()
                .typ("Time")
                .range(0.0, 1e6)
                .desc("Constant-torque mode: duration of the linear torque ramp tau_ramp"),
        ),
    }
}

/// The astronaut (no continuous state; it remembers the time of its outputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Astronaut {
    vr: Vars,
    time: f64,
}

impl Astronaut {
    /// The handles.
    pub fn vars(&self) -> &Vars {
        &self.vr
    }

    /// The model's parameters, as now in `v`.
    pub fn params(&self, v: &Values) -> AstronautParams {
        let r = &self.vr;
        AstronautParams {
            mode: Mode::from_value(r.mode.get(v)),
            period: r.period.get(v),
            hip_flexion_fourier: r.hip_flexion_fourier.get(v),
            knee_flexion_fourier: r.knee_flexion_fourier.get(v),
            ankle_dorsiflexion_fourier: r.ankle_dorsiflexion_fourier.get(v),
            signs: [r.hip_sign.get(v), r.knee_sign.get(v), r.ankle_sign.get(v)],
            joints: [
                r.hip_joint.get(v),
                r.knee_joint.get(v),
                r.ankle_joint.get(v),
            ],
            ramp_time: r.ramp_time.get(v),
            hold_pose: r.hold_pose.get(v),
            kp: r.kp.get(v),
            kd: r.kd.get(v),
            tau_max: r.tau_max.get(v),
            tau_constant: r.tau_constant.get(v),
            hold_kp: r.hold_kp.get(v),
            hold_kd: r.hold_kd.get(v),
            torque_fourier: [
                r.hip_torque_fourier.get(v),
                r.knee_torque_fourier.get(v),
                r.ankle_torque_fourier.get(v),
            ],
            compliant_gain: r.compliant_gain.get(v),
            tau_ramp: r.tau_ramp.get(v),
            tau_ramp_start: r.tau_ramp_start.get(v),
            tau_ramp_duration: r.tau_ramp_duration.get(v),
        }
    }

    fn check(&self, v: &Values) -> Result<(), String> {
        self.params(v).check()
    }

    fn outputs(&self, v: &mut Values, t: f64) {
        let r = self.vr;
        let u = Inputs {
            q: r.q.get(v),
            qd: r.qd.get(v),
        };
        let y = outputs(&self.params(v), &u, t);
        r.q_ref.set(v, y.q_ref);
        r.qd_ref.set(v, y.qd_ref);
        r.tau_human.set(v, y.tau_human);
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

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        Vars::declare(t)
    }

    fn new(vars: &Vars, v: &Values) -> Result<Self, String> {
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
    fn the_gait_coefficients_are_angles_in_rad_winters_degrees_converted_and_handles_cover_the_table(
    ) {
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
        let (table, v, a) = setup();
        let r = a.vr;
        let handles = [
            (
                r.hip_flexion_fourier.vrs().to_vec(),
                r.hip_flexion_fourier.slice(&v),
            ),
            (
                r.knee_flexion_fourier.vrs().to_vec(),
                r.knee_flexion_fourier.slice(&v),
            ),
            (
                r.ankle_dorsiflexion_fourier.vrs().to_vec(),
                r.ankle_dorsiflexion_fourier.slice(&v),
            ),
        ];
        for ((name, deg), (vrs, got)) in winter.into_iter().zip(handles) {
            assert_eq!((vrs.len(), got.len()), (deg.len(), deg.len()), "{name}");
            for (k, d) in deg.iter().enumerate() {
                let var = table.by_name(&format!("{name}[{}]", k + 1)).unwrap();
                assert_eq!(var.vr, vrs[k], "{}", var.name);
                assert_eq!(var.decl.declared_type, Some("Angle"), "{}", var.name);
                assert_eq!(got[k], d.to_radians(), "{}", var.name);
            }
        }
        fmi_core::handle::check(&table, &r).unwrap();
    }

    #[test]
    fn the_outputs_of_a_restored_state_follow_from_its_clock() {
        let (_, mut v, mut a) = setup();
        for k in 0..5 {
            a.do_step(&mut v, k as f64 * 0.01, 0.01, &mut CollectCtx::default())
                .unwrap();
        }
        let mut want = v.clone();
        a.vr.tau_human.at(0).set(&mut want, 1e308);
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
        assert!(q0.iter().zip(r.hold_pose.slice(&v)).all(|(a, b)| a == b));
        assert!(qd0.iter().all(|x| *x == 0.0));
    }

    #[test]
    fn pd_torque_pushes_toward_the_reference_and_saturates() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        let mut ctx = CollectCtx::default();
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        let (q_ref, _) = reference(&a.params(&v), 5.001);
        assert_eq!(r.q_ref.get(&v), q_ref);
        // knee lagging behind its reference by 0.01 rad -> restoring torque kp * 0.01.
        r.q.at(3).set(&mut v, q_ref[3] - 0.01);
        let qd_ref = r.qd_ref.at(3).get(&v);
        r.qd.at(3).set(&mut v, qd_ref);
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        assert!((r.tau_human.at(3).get(&v) - 200.0 * 0.01).abs() < 1e-9);
        r.q.at(3).set(&mut v, q_ref[3] - 10.0);
        a.do_step(&mut v, 5.0, 0.001, &mut ctx).unwrap();
        assert_eq!(r.tau_human.at(3).get(&v), 100.0);
    }

    #[test]
    fn constant_mode_outputs_the_constant_torques() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        r.mode.set(&mut v, Mode::ConstantTorques as i32);
        r.q.at(2).set(&mut v, 1.0);
        a.do_step(&mut v, 0.0, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(r.tau_human.at(2).get(&v), 25.0);
        a.do_step(&mut v, 0.5, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(r.tau_human.get(&v), [0., 0., 50., 0., 0., 0., 0., 0.]);
        // Posture hold on joint 1: restoring spring and damper.
        r.hold_kp.at(0).set(&mut v, 200.0);
        r.hold_kd.at(0).set(&mut v, 10.0);
        r.q.at(0).set(&mut v, 0.01);
        r.qd.at(0).set(&mut v, 0.1);
        a.do_step(&mut v, 1.0, 0.5, &mut CollectCtx::default())
            .unwrap();
        assert!((r.tau_human.at(0).get(&v) - (-2.0 - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn constant_mode_ramps_tau_ramp_in_linearly_and_holds_it() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        r.mode.set(&mut v, 2);
        r.tau_constant.at(2).set(&mut v, 0.0);
        r.tau_ramp.at(3).set(&mut v, 14.0);
        r.tau_ramp_start.set(&mut v, 30.0);
        r.tau_ramp_duration.set(&mut v, 15.0);
        let mut ctx = CollectCtx::default();
        let mut knee_at = |a: &mut Astronaut, v: &mut Values, t: f64| {
            a.do_step(v, t - 0.5, 0.5, &mut ctx).unwrap();
            r.tau_human.at(3).get(v)
        };
        assert_eq!(knee_at(&mut a, &mut v, 29.5), 0.0);
        assert!((knee_at(&mut a, &mut v, 37.5) - 7.0).abs() < 1e-12);
        assert_eq!(knee_at(&mut a, &mut v, 45.0), 14.0);
        assert_eq!(knee_at(&mut a, &mut v, 90.0), 14.0);
        // Only the knee.
        assert!(r
            .tau_human
            .get(&v)
            .iter()
            .enumerate()
            .all(|(i, x)| i == 3 || *x == 0.0));
    }

    #[test]
    fn compliant_walking_adds_the_feed_forward_pattern_to_scaled_pd() {
        let (_t, mut v, mut a) = setup();
        let r = a.vr;
        r.mode.set(&mut v, 3);
        r.compliant_gain.set(&mut v, 0.3);
        // Knee pattern 2 + 3 cos(2 pi t / period); hip and ankle 0.
        for series in [
            r.hip_torque_fourier,
            r.knee_torque_fourier,
            r.ankle_torque_fourier,
        ] {
            series.set(&mut v, [0.0; TORQUE_TERMS]);
        }
        r.knee_torque_fourier.at(0).set(&mut v, 2.0);
        r.knee_torque_fourier.at(1).set(&mut v, 3.0);
        let period = r.period.get(&v);
        let t = 10.0 * period; // after the ramp, phi = 0
        let (q_ref, qd_ref) = reference(&a.params(&v), t);
        for i in 0..N {
            r.q.at(i).set(&mut v, q_ref[i] - 0.01);
            r.qd.at(i).set(&mut v, qd_ref[i]);
        }
        a.do_step(&mut v, t - 0.001, 0.001, &mut CollectCtx::default())
            .unwrap();
        let tau = r.tau_human.get(&v);
        // knee: 5 N.m of pattern plus 0.3 * 200 * 0.01; hip: 0.3 * 300 * 0.01.
        assert!((tau[3] - (5.0 + 0.6)).abs() < 1e-9, "{}", tau[3]);
        assert!((tau[2] - 0.9).abs() < 1e-9, "{}", tau[2]);
        let ff = feed_forward(&a.params(&v), t);
        assert!((ff[3] - 5.0).abs() < 1e-12 && ff[2] == 0.0 && ff[5] == 0.0);
        // Saturation applies to the sum.
        r.knee_torque_fourier.at(0).set(&mut v, 500.0);
        a.do_step(&mut v, t, 0.001, &mut CollectCtx::default())
            .unwrap();
        assert_eq!(r.tau_human.at(3).get(&v), r.tau_max.at(3).get(&v));
    }

    #[test]
    fn shipped_torque_pattern_is_set_and_smooth() {
        // The shipped pattern (a fit to the device-off walk) is not all zeros, and its knee
        // torque stays within the PD saturation over a cycle.
        let (_t, v, a) = setup();
        let r = a.vr;
        let series = [
            r.hip_torque_fourier,
            r.knee_torque_fourier,
            r.ankle_torque_fourier,
        ];
        assert!(series.iter().flat_map(|s| s.get(&v)).any(|x| x != 0.0));
        let period = r.period.get(&v);
        for k in 0..200 {
            let ff = feed_forward(&a.params(&v), k as f64 * period / 200.0);
            for (j, x) in ff.iter().enumerate() {
                assert!(x.abs() <= r.tau_max.at(j).get(&v), "joint {j}: {x}");
            }
        }
    }

    #[test]
    fn bad_joint_mapping_and_signs_are_refused_by_name() {
        let (_t, mut v, a) = setup();
        let r = a.vr;
        r.knee_joint.set(&mut v, 3);
        let e = Astronaut::new(&r, &v).unwrap_err();
        assert!(e.contains("hip_joint, knee_joint, ankle_joint"), "{e}");
        r.knee_joint.set(&mut v, 4);
        r.ankle_sign.set(&mut v, 0.5);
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
