//! The FMI face of the hand: variable table, parameter mapping and the [`fmi_core::Model`] impl.

use crate::geometry::{
    HandGeometry, ATTACK_POINTS, BEARING_SEGMENTS, FINGERS, FINGER_NAMES, HAND_LENGTH_RANGE,
    JOINTS, JOINT_NAMES, SEGMENT_NAMES, TABLE_IV_Q_LOWER, TABLE_IV_Q_UPPER,
};
use crate::model::{Hand, HandParams, HandState, Inputs, JointVector, Torques};
use fmi_core::handle::{Boolean, BooleanArray, Enumeration, Integer, Real, RealArray, RealMatrix};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values,
};
use limb::anthropometry::Scaling;
use nalgebra::{Rotation3, UnitQuaternion};

/// What each attack point is, in the order of `attack_point[p,k]`.
pub const ATTACK_POINT_NAMES: [&str; ATTACK_POINTS] = [
    "thumb MC1 bearing",
    "thumb PP1 bearing",
    "thumb tip",
    "index palm bearing",
    "index PP2 bearing",
    "index PM2 bearing",
    "index tip",
    "middle palm bearing",
    "middle PP3 bearing",
    "middle PM3 bearing",
    "middle tip",
    "ring palm bearing",
    "ring PP4 bearing",
    "ring PM4 bearing",
    "ring tip",
    "little MC5 bearing",
    "little PP5 bearing",
    "little PM5 bearing",
    "little tip",
];

/// Number of segments with a `length.S` parameter.
const SEGMENTS: usize = SEGMENT_NAMES.len();
/// Number of bearings with a `tendon.bearing_distance.S` parameter.
const BEARINGS: usize = BEARING_SEGMENTS.len();

/// The `paper_fit` parameter set: the tendon geometry fitted to the paper's outcomes, written
/// by `scripts/paper_fit.py` (docs/paper_fit.md gives the fit, its command and its residuals).
pub const PAPER_FIT: &str = include_str!("../paper_fit.toml");

/// The default `body_height` of the Hand (m): where the ANSUR II line
/// ([`limb::anthropometry::hand_length`]) gives the default `hand_length`, 0.193 m (0.19304 m
/// at 1.753 m).
pub const HAND_BODY_HEIGHT: f64 = 1.753;

fn finger(f: usize) -> &'static str {
    FINGER_NAMES[f - 1]
}

fn joint(j: usize) -> &'static str {
    JOINT_NAMES[j - 1]
}

const XYZ: [&str; 3] = ["x", "y", "z"];

fmi_core::variables! {
    /// The body and the hand length it gives: `body_height`, `scaling` (Enumeration
    /// `Scaling`, as the Leg's) and the calculated parameter `derived.hand_length`, declared
    /// after `parameter_set`, so that every value reference before them stays as it was.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Body;
    /// Declares the type `Scaling` and the body's variables.
    pub fn declare(t) {
        let (lo, hi) = limb::anthropometry::BODY_HEIGHT_RANGE;
        t.enumeration_type_values(
            "Scaling",
            &[
                (
                    "explicit",
                    Scaling::Explicit as i32,
                    "The segments as their parameters give them (the Hand: hand_length)",
                ),
                (
                    "from_body",
                    Scaling::FromBody as i32,
                    "The segments from the body (the Hand: hand_length from body_height by the \
                     ANSUR II line)",
                ),
            ],
        );
    } {
        /// Body height (stature), used with `scaling = from_body`.
        body_height: Real = t.real(
            "body_height",
            Decl::parameter().typ("Length").range(lo, hi).desc(format!(
                "Body height (stature), used with scaling = from_body; default {HAND_BODY_HEIGHT} m, \
                     where the ANSUR II line gives the default hand_length 0.193 m; allowed: every \
                     stature of ANSUR II (1.409-1.993 m) with a margin"
            )),
        ),
        /// Where `hand_length` comes from.
        scaling: Enumeration = t.enumeration(
            "scaling",
            "Scaling",
            Decl::parameter().desc(
                "Where hand_length comes from: explicit (1), the parameter hand_length; from_body \
                 (2), body_height by the least-squares line of hand length on stature over the 6068 \
                 subjects of ANSUR II (Gordon et al. 2014, NATICK/TR-15/007), hand_length = \
                 0.0225 m + 0.097285 body_height. derived.hand_length shows the value used",
            ),
        ),
        /// The hand length the model uses.
        derived_hand_length: Real = t.real(
            "derived.hand_length",
            Decl::calculated_parameter().typ("Length").desc(
                "Hand length as the model uses it: hand_length with scaling = explicit, from \
                 body_height with from_body; scales every length",
            ),
        ),
    }
}

fmi_core::variables! {
    /// The Hand's variables, each declared once here (value references in this order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Vars;
    /// Declares every variable and returns the handles (what [`Model::declare`] does).
    pub fn declare(t) {
        let pi = std::f64::consts::PI;
        // A start or relaxed pose lies within the joint's range of motion (Table IV); the
        // limits themselves may be moved anywhere on the circle.
        let rom = |j: usize| (TABLE_IV_Q_LOWER[j - 1], TABLE_IV_Q_UPPER[j - 1]);
        let torque = |what: &'static str| {
            move |j: usize| {
                Decl::output()
                    .typ("Torque")
                    .desc(format!("{what} at {}", joint(j)))
            }
        };
    } {
        // ---- joint parameters
        /// Initial joint angles.
        q_start: RealArray<JOINTS> = t.real_array("q_start", |j| {
            Decl::parameter()
                .typ("Angle")
                .range(rom(j).0, rom(j).1)
                .desc(format!(
                    "Initial angle of {}, within its range of motion (Table IV)",
                    joint(j)
                ))
        }),
        /// Relaxed angles of the glove.
        q_relaxed: RealArray<JOINTS> = t.real_array("q_relaxed", |j| {
            Decl::tunable()
                .typ("Angle")
                .range(rom(j).0, rom(j).1)
                .desc(format!(
                    "Relaxed angle of the glove at {}, within its range of motion (Table IV)",
                    joint(j)
                ))
        }),
        /// Lower joint limits.
        q_lower: RealArray<JOINTS> = t.real_array("q_lower", |j| {
            Decl::parameter()
                .typ("Angle")
                .range(-pi, pi)
                .desc(format!("Lower range-of-motion limit of {} (wall; Table IV)", joint(j)))
        }),
        /// Upper joint limits.
        q_upper: RealArray<JOINTS> = t.real_array("q_upper", |j| {
            Decl::parameter()
                .typ("Angle")
                .range(-pi, pi)
                .desc(format!("Upper range-of-motion limit of {} (wall; Table IV)", joint(j)))
        }),
        /// Glove stiffness K per joint.
        glove_stiffness: RealArray<JOINTS> = t.real_array("glove_stiffness", |j| {
            Decl::tunable()
                .typ("RotationalStiffness")
                .range(0.0, 1000.0)
                .desc(format!("EVA glove stiffness K at {} (Table V)", joint(j)))
        }),
        /// Glove damping D per joint.
        glove_damping: RealArray<JOINTS> = t.real_array("glove_damping", |j| {
            Decl::tunable()
                .typ("RotationalDamping")
                .range(1e-3, 1000.0)
                .desc(format!("EVA glove damping D at {} (Table V)", joint(j)))
        }),
        /// Opening torque per pascal of suit pressure per joint.
        pressure_coefficient: RealArray<JOINTS> = t.real_array("pressure_coefficient", |j| {
            Decl::tunable()
                .unit("N.m/Pa")
                .range(0.0, 1e-3)
                .desc(format!(
                    "Opening torque per pascal of suit pressure at {} (dV/dq of the glove; placeholder)",
                    joint(j)
                ))
        }),
        /// Suit pressure.
        suit_pressure: Real = t.real(
            "suit_pressure",
            Decl::tunable()
                .typ("Pressure")
                .range(0.0, 1e5)
                .desc("Suit pressure (29.6 kPa for the EVA suit)"),
        ),
        /// Joint-limit walls active (Boolean store).
        limits_enabled: Boolean = t.boolean(
            "limits_enabled",
            Decl::parameter().desc("Joint-limit walls (Table IV ranges) active"),
        ),
        /// Stiffness of the joint-limit walls.
        wall_stiffness: Real = t.real(
            "wall_stiffness",
            Decl::parameter()
                .typ("RotationalStiffness")
                .range(1.0, 1e4)
                .desc("Stiffness of the one-sided joint-limit walls (placeholder)"),
        ),
        /// Largest internal step: the equal RK4 steps a communication step is split into.
        max_step: Real = t.real(
            "max_step",
            Decl::parameter()
                .typ("Time")
                .range(1e-6, 0.01)
                .desc(
                    "Largest internal step: a communication step is split into equal RK4 steps \
                     of at most this",
                ),
        ),
        // ---- geometry
        /// Hand length, the scale of every length.
        hand_length: Real = t.real(
            "hand_length",
            Decl::parameter()
                .typ("Length")
                .range(HAND_LENGTH_RANGE.0, HAND_LENGTH_RANGE.1)
                .desc(
                    "Hand length, wrist crease to the middle fingertip: scales every length.* \
                     geometry.metacarpal_base, tendon.anchor and tendon.bearing_distance.* \
                     (given for 0.193 m, the 50th-percentile man of ANSUR II)",
                ),
        ),
        /// `length.S` for each segment `S` of [`SEGMENT_NAMES`].
        length: [Real; SEGMENTS] = core::array::from_fn(|i| {
            let s = SEGMENT_NAMES[i];
            let src = match s {
                "PP1" | "PP2" | "PM2" | "PP3" | "PM3" | "PP4" | "PM4" | "PP5" => "Table III",
                "MC2" | "MC3" | "MC4" | "MC5" => "palm placement, see README",
                _ => "Buchholz et al. 1992 proportion",
            };
            t.real(
                format!("length.{s}"),
                Decl::parameter()
                    .typ("Length")
                    .range(0.001, 0.2)
                    .desc(format!(
                        "Length of segment {s}, joint centre to joint centre (tip), for a \
                         0.193 m hand ({src})"
                    )),
            )
        }),
        /// Metacarpal base per finger (x, y, z).
        metacarpal_base: RealMatrix<FINGERS, 3> =
            t.real_matrix("geometry.metacarpal_base", |f, k| {
                Decl::parameter()
                    .typ("Position")
                    .range(-0.2, 0.2)
                    .desc(format!(
                    "{} of the {} metacarpal's base in the palm frame (thumb: CMC1), 0.193 m hand",
                    XYZ[k - 1],
                    finger(f)
                ))
            }),
        /// Metacarpal direction per finger.
        metacarpal_angle: RealArray<FINGERS> = t.real_array("geometry.metacarpal_angle", |f| {
            Decl::parameter().typ("Angle").range(-pi, pi).desc(format!(
                "Direction of the {} metacarpal in the palm plane, from +x toward +y",
                finger(f)
            ))
        }),
        // ---- tendons
        /// Height of the roller bearings above the bone axis.
        bearing_height: Real = t.real(
            "tendon.bearing_height",
            Decl::parameter().typ("Length").range(0.0, 0.05).desc(
                "Distance of the roller bearings from the bone axis, flexion side (not scaled)",
            ),
        ),
        /// `tendon.bearing_distance.S` for each segment `S` of [`BEARING_SEGMENTS`].
        bearing_distance: [Real; BEARINGS] = core::array::from_fn(|i| {
            let s = BEARING_SEGMENTS[i];
            t.real(
                format!("tendon.bearing_distance.{s}"),
                Decl::parameter()
                    .typ("Length")
                    .range(0.0, 0.2)
                    .desc(format!(
                        "Distance of the bearing on {s} from its proximal joint, along the \
                         bone, for a 0.193 m hand (Table IV's length of {s})"
                    )),
            )
        }),
        /// Position of the long fingers' palm bearings along their metacarpal.
        metacarpal_fraction: Real = t.real(
            "tendon.metacarpal_fraction",
            Decl::parameter().unit("1").range(0.0, 1.0).desc(
                "Position of the long fingers' palm bearings along their metacarpal (fraction)",
            ),
        ),
        /// Height of the tendon's end above the distal phalanx's axis.
        tip_height: Real = t.real(
            "tendon.tip_height",
            Decl::parameter()
                .typ("Length")
                .range(0.0, 0.05)
                .desc("Distance of the tendon's end from the distal phalanx's axis"),
        ),
        /// Tendon anchor per finger (x, y, z).
        anchor: RealMatrix<FINGERS, 3> = t.real_matrix("tendon.anchor", |f, k| {
            Decl::parameter()
                .typ("Position")
                .range(-0.2, 0.2)
                .desc(format!(
                    "{} of the {} tendon's anchor on the palm, palm frame, 0.193 m hand",
                    XYZ[k - 1],
                    finger(f)
                ))
        }),
        /// SMA time constant while the force rises.
        heating_time: Real = t.real(
            "tendon.heating_time",
            Decl::tunable()
                .typ("Time")
                .range(1e-3, 100.0)
                .desc("SMA actuator time constant while the force rises (heating)"),
        ),
        /// SMA time constant while the force falls.
        cooling_time: Real = t.real(
            "tendon.cooling_time",
            Decl::tunable()
                .typ("Time")
                .range(1e-3, 100.0)
                .desc("SMA actuator time constant while the force falls (cooling)"),
        ),
        /// Largest tendon force.
        max_force: Real = t.real(
            "tendon.max_force",
            Decl::tunable()
                .typ("Force")
                .range(0.0, 2000.0)
                .desc("Largest tendon force the actuator delivers"),
        ),
        // ---- inputs
        /// Torque the astronaut applies per joint.
        tau_human: RealArray<JOINTS> = t.real_array("tau_human", |j| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-50.0, 50.0)
                .desc(format!("Torque the astronaut applies at {}", joint(j)))
        }),
        /// Force on each fingertip sensor.
        tip_force: RealArray<FINGERS> = t.real_array("tip_force", |f| {
            Decl::input(0.0)
                .typ("Force")
                .range(0.0, 500.0)
                .desc(format!(
                    "Force the astronaut presses on the {} fingertip sensor",
                    finger(f)
                ))
        }),
        /// Tendon force command per finger.
        tendon_force_command: RealArray<FINGERS> = t.real_array("tendon_force_command", |f| {
            Decl::input(0.0).typ("Force").range(0.0, 1e4).desc(format!(
                "Tendon force command of the {} SMA actuator (clamped to tendon.max_force)",
                finger(f)
            ))
        }),
        // ---- outputs
        /// Joint angles.
        q: RealArray<JOINTS> = t.real_array("q", |j| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Angle of {}", joint(j)))
        }),
        /// Joint velocities.
        qd: RealArray<JOINTS> = t.real_array("qd", |j| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Angular velocity of {}", joint(j)))
        }),
        /// Astronaut torque: `tau_human` plus the tip-sensor push.
        tau_human_total: RealArray<JOINTS> = t.real_array(
            "tau_human_total",
            torque("astronaut torque: tau_human plus the tip-sensor push"),
        ),
        /// The tip-sensor push's part of `tau_human_total`.
        tau_tip: RealArray<JOINTS> = t.real_array(
            "tau_tip",
            torque("part of tau_human_total from the tip-sensor push"),
        ),
        /// HEMS tendon torque.
        tau_device: RealArray<JOINTS> = t.real_array("tau_device", torque("HEMS tendon torque")),
        /// EVA glove torque.
        tau_glove: RealArray<JOINTS> = t.real_array(
            "tau_glove",
            torque("EVA glove torque -K (q - q_relaxed) - D qd"),
        ),
        /// Suit pressure torque.
        tau_pressure: RealArray<JOINTS> =
            t.real_array("tau_pressure", torque("suit pressure torque")),
        /// Joint-limit wall torque.
        tau_wall: RealArray<JOINTS> = t.real_array("tau_wall", torque("joint-limit wall torque")),
        /// Largest residual of the torque balance.
        torque_residual: Real = t.real(
            "torque_residual",
            Decl::output()
                .typ("Torque")
                .desc("max over joints of |tau_human_total + tau_device + tau_glove + tau_pressure + tau_wall|"),
        ),
        /// Actual tendon forces.
        tendon_force: RealArray<FINGERS> = t.real_array("tendon_force", |f| {
            Decl::output().typ("Force").desc(format!(
                "Actual {} tendon force (after the SMA actuator)",
                finger(f)
            ))
        }),
        /// Tendon lengths.
        tendon_length: RealArray<FINGERS> = t.real_array("tendon_length", |f| {
            Decl::output().typ("Length").desc(format!(
                "Length of the {} tendon from its anchor to the tip",
                finger(f)
            ))
        }),
        /// Fingertip sensor readings.
        tip_sensor_force: RealArray<FINGERS> = t.real_array("tip_sensor_force", |f| {
            Decl::output().typ("Force").desc(format!(
                "Reading of the {} fingertip force sensor (tip_force sampled at the step)",
                finger(f)
            ))
        }),
        /// Fingertip positions.
        tip_position: RealMatrix<FINGERS, 3> = t.real_matrix("tip_position", |f, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of the {} fingertip, palm frame",
                XYZ[k - 1],
                finger(f)
            ))
        }),
        /// Tendon attack points.
        attack_point: RealMatrix<ATTACK_POINTS, 3> = t.real_matrix("attack_point", |p, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of tendon attack point {p} ({}), palm frame",
                XYZ[k - 1],
                ATTACK_POINT_NAMES[p - 1]
            ))
        }),
        /// Tendon forces at the attack points.
        attack_force: RealMatrix<ATTACK_POINTS, 3> = t.real_matrix("attack_force", |p, k| {
            Decl::output().typ("Force").desc(format!(
                "{} of the tendon force at attack point {p} ({}), palm frame",
                XYZ[k - 1],
                ATTACK_POINT_NAMES[p - 1]
            ))
        }),
        /// Link frame origins.
        origin: RealMatrix<JOINTS, 3> = t.real_matrix("origin", |j, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of the origin of link frame {} (joint axis = its z), palm frame",
                XYZ[k - 1],
                joint(j)
            ))
        }),
        /// Link frame orientations (unit quaternions w, x, y, z).
        orientation: RealMatrix<JOINTS, 4> = t.real_matrix("orientation", |j, k| {
            Decl::output().unit("1").desc(format!(
                "Unit quaternion ({}) of link frame {} in the palm frame",
                ["w", "x", "y", "z"][k - 1],
                joint(j)
            ))
        }),
        /// The forces between device and hand: the magnitude of each attack point's force
        /// (after the last Real, so that every Real value reference before it stays).
        attack_force_magnitude: RealArray<ATTACK_POINTS> =
            t.real_array("attack_force_magnitude", |p| {
                Decl::output().typ("Force").desc(format!(
                    "Magnitude of the tendon's force on the hand at attack point {p} ({}), the \
                     norm of attack_force[{p},1..3]",
                    ATTACK_POINT_NAMES[p - 1]
                ))
            }),
        /// RK4 substeps of the last doStep (Integer store).
        substeps: Integer = t.integer(
            "substeps",
            Decl::discrete_output().desc("Number of RK4 substeps the last doStep took"),
        ),
        /// Joints beyond a limit (Boolean store).
        limit_active: BooleanArray<JOINTS> = t.boolean_array("limit_active", |j| {
            Decl::discrete_output().desc(format!("{} is beyond a limit (the wall acts)", joint(j)))
        }),
        /// The parameter set (after every variable above, so that their value references
        /// stay as they were).
        parameter_set: Enumeration = fmi_core::parameter_set::declare(
            t,
            "The tendon geometry fitted to the paper's outcomes (section IV-B and Fig. 12: the \
             hand nearly closed at 180 N, no further change above it, the PIP falling back)",
            "fmu-hand/README.md",
            PAPER_FIT,
            "paper_fit.toml",
        ),
        /// The body (after the parameter set).
        body: Body = Body::declare(t),
    }
}

/// The hand length the model uses: `hand_length`, or with `scaling = from_body` the ANSUR II
/// line at `body_height` (an unknown item or a body height out of range is refused by
/// [`check_body`] when the physics is built).
fn hand_length_used(vars: &Vars, v: &Values) -> f64 {
    if vars.body.scaling.get(v) == Scaling::FromBody as i32 {
        limb::anthropometry::hand_length(vars.body.body_height.get(v))
    } else {
        vars.hand_length.get(v)
    }
}

/// Checks `scaling` and, with `from_body`, `body_height`; errors name the parameter and its
/// range.
fn check_body(vars: &Vars, v: &Values) -> Result<(), String> {
    match vars.body.scaling.get(v) {
        s if s == Scaling::Explicit as i32 => Ok(()),
        s if s == Scaling::FromBody as i32 => {
            limb::anthropometry::check_height(vars.body.body_height.get(v))
        }
        s => Err(format!("scaling: {s} is outside the allowed range [1, 2]")),
    }
}

/// The fitted set, parsed once against the Hand's table and shipped defaults.
fn paper_fit() -> Result<&'static fmi_core::ParameterSet, String> {
    static SET: std::sync::OnceLock<Result<fmi_core::ParameterSet, String>> =
        std::sync::OnceLock::new();
    SET.get_or_init(|| {
        let mut t = Table::new();
        HandFmu::declare(&mut t);
        fmi_core::ParameterSet::parse(
            &t,
            HandFmu::PARAMETERS,
            "hand.toml",
            PAPER_FIT,
            "paper_fit.toml",
        )
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// `Hand.fmu`: the FMI model (parameters, inputs and outputs around [`Hand`]).
#[derive(Clone, Debug)]
pub struct HandFmu {
    vars: Vars,
    hand: Hand,
    state: HandState,
    torques: Torques,
}

impl HandFmu {
    /// Reads the tunable and fixed parameters from `v`.
    fn params(vars: &Vars, v: &Values) -> HandParams {
        let geometry = HandGeometry {
            hand_length: hand_length_used(vars, v),
            length: vars.length.map(|h| h.get(v)),
            metacarpal_base: vars.metacarpal_base.get(v),
            metacarpal_angle: vars.metacarpal_angle.get(v),
            q_lower: vars.q_lower.get(v),
            q_upper: vars.q_upper.get(v),
            bearing_height: vars.bearing_height.get(v),
            bearing_distance: vars.bearing_distance.map(|h| h.get(v)),
            metacarpal_fraction: vars.metacarpal_fraction.get(v),
            tip_height: vars.tip_height.get(v),
            anchor: vars.anchor.get(v),
        };
        HandParams {
            geometry,
            q_relaxed: vars.q_relaxed.get(v),
            glove_stiffness: vars.glove_stiffness.get(v),
            glove_damping: vars.glove_damping.get(v),
            pressure_coefficient: vars.pressure_coefficient.get(v),
            suit_pressure: vars.suit_pressure.get(v),
            limits_enabled: vars.limits_enabled.get(v),
            wall_stiffness: vars.wall_stiffness.get(v),
            heating_time: vars.heating_time.get(v),
            cooling_time: vars.cooling_time.get(v),
            max_force: vars.max_force.get(v),
            max_step: vars.max_step.get(v),
        }
    }

    fn inputs(&self, v: &Values) -> Inputs {
        Inputs {
            tau_human: self.vars.tau_human.get(v).into(),
            tip_force: self.vars.tip_force.get(v),
            tendon_force_command: self.vars.tendon_force_command.get(v),
        }
    }

    /// Re-reads the tunable parameters (glove, pressure, actuator) before a step.
    fn tune(&mut self, v: &Values) -> Result<(), String> {
        self.hand.retune(&Self::params(&self.vars, v))
    }

    /// Evaluates the torques at the current state and writes every output.
    fn outputs(&mut self, v: &mut Values) {
        let inp = self.inputs(v);
        let s = self.state;
        self.hand
            .evaluate(&s.q, &s.tendon_force, &inp, &mut self.torques);
        let vars = self.vars;
        let t = &self.torques;
        vars.q.set(v, s.q);
        vars.qd.set(v, t.qd);
        vars.tau_human_total.set(v, t.human);
        vars.tau_tip.set(v, t.tip);
        vars.tau_device.set(v, t.device);
        vars.tau_glove.set(v, t.glove);
        vars.tau_pressure.set(v, t.pressure);
        vars.tau_wall.set(v, t.wall);
        for j in 0..JOINTS {
            vars.limit_active.at(j).set(v, self.hand.wall(j, s.q[j]).1);
        }
        vars.torque_residual.set(v, t.sum().amax());
        vars.tendon_force.set(v, s.tendon_force);
        vars.tendon_length.set(v, *self.hand.last_tendon_lengths());
        vars.tip_sensor_force
            .set(v, inp.tip_force.map(|x| x.max(0.0)));
        for f in 0..FINGERS {
            vars.tip_position.row(f).set(v, self.hand.tip_position(f));
        }
        for i in 0..ATTACK_POINTS {
            let (p, f) = (self.hand.attack_points()[i], self.hand.attack_forces()[i]);
            vars.attack_point.row(i).set(v, p);
            vars.attack_force.row(i).set(v, f);
            vars.attack_force_magnitude.at(i).set(v, f.norm());
        }
        for j in 0..JOINTS {
            if let Some(pose) = self.hand.workspace().link_pose(j) {
                vars.origin.row(j).set(v, pose.translation);
                let quat = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                    pose.rotation,
                ));
                vars.orientation
                    .row(j)
                    .set(v, [quat.w, quat.i, quat.j, quat.k]);
            }
        }
    }

    /// The physics model (for tests and benchmarks).
    pub fn hand(&self) -> &Hand {
        &self.hand
    }
}

impl Model for HandFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Hand",
        model_identifier: "Hand",
        description: "Astronaut right hand (22 joints, Stillfried structure, Table IV) in the \
                      pressurised EVA glove with the HEMS tendon exoskeleton; quasi-static \
                      joint-torque balance integrated by RK4",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("hand.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/hand.toml");
    const EQUATIONS_HTML: &'static str = include_str!("equations.html");
    /// The documentation page's run: with no tendon command the fingers only relax, so the
    /// page's run commands 100 N on every tendon (the defaults stay as they are).
    const DOC_RUN: DocRun = DocRun {
        set: &[
            ("tendon_force_command[1]", 100.0),
            ("tendon_force_command[2]", 100.0),
            ("tendon_force_command[3]", 100.0),
            ("tendon_force_command[4]", 100.0),
            ("tendon_force_command[5]", 100.0),
        ],
        plot: &["q[5]", "q[8]", "q[11]", "q[12]", "q[13]"],
        caption: "100 N commanded on all five tendons: the tendon forces follow the command \
            within about 2 s and close the fingers against the glove, the middle finger's PIP \
            (q[12]) from 20 deg to 57 deg, where the tendons' torques and the glove's stiffness \
            balance.",
    };

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        Vars::declare(t)
    }

    fn new(vars: &Vars, v: &Values) -> Result<Self, String> {
        let vars = *vars;
        // The set covers fixed parameters only (fmi_core::ParameterSet), so applying it here, where
        // the physics is built, is enough: the steps re-read tunable parameters alone.
        let selected = fmi_core::parameter_set::select(v, vars.parameter_set, paper_fit)?;
        let v: &Values = &selected;
        check_body(&vars, v)?;
        let hand = Hand::new(Self::params(&vars, v))?;
        let state = HandState {
            q: vars.q_start.get(v).into(),
            tendon_force: [0.0; FINGERS],
        };
        let torques = Torques::zero();
        Ok(HandFmu {
            vars,
            hand,
            state,
            torques,
        })
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut dyn Ctx) -> Result<(), String> {
        *self = Self::new(&self.vars, v)?;
        self.outputs(v);
        let vars = self.vars;
        vars.body
            .derived_hand_length
            .set(v, hand_length_used(&vars, v));
        vars.substeps.set(v, 0);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        self.tune(v).map_err(StepError::Error)?;
        let inp = self.inputs(v);
        let before = self.vars.limit_active.get(v);
        self.hand
            .step(&mut self.state, &inp, h)
            .map_err(|e| StepError::Discard(format!("t = {t} s: {e}")))?;
        self.outputs(v);
        let substeps = i32::try_from(self.hand.substeps(h)).unwrap_or(i32::MAX);
        self.vars.substeps.set(v, substeps);
        let after = self.vars.limit_active.get(v);
        for (j, (was, now)) in before.iter().zip(after).enumerate() {
            if now && !was {
                ctx.event(&format!(
                    "t = {} s: {} reached its limit (q = {:.4} rad)",
                    t + h,
                    JOINT_NAMES[j],
                    self.state.q[j]
                ));
            }
        }
        Ok(())
    }

    /// The joint angles and tendon forces are the state itself; everything else also depends
    /// on inputs or tunable parameters.
    fn state_outputs(&self, v: &mut Values) {
        self.vars.q.set(v, self.state.q);
        self.vars.tendon_force.set(v, self.state.tendon_force);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(self.state.q.as_slice());
        w.f64s(&self.state.tendon_force);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut q = [0.0; JOINTS];
        let mut f = [0.0; FINGERS];
        r.f64s_into(&mut q)?;
        r.f64s_into(&mut f)?;
        if let Some(x) = q.iter().chain(f.iter()).find(|x| !x.is_finite()) {
            return Err(format!("state corrupt: non-finite value {x}"));
        }
        self.state.q = JointVector::from_column_slice(&q);
        self.state.tendon_force = f;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_handles_cover_the_table_exactly() {
        let mut t = Table::new();
        let vars = HandFmu::declare(&mut t);
        fmi_core::handle::check(&t, &vars).unwrap();
    }
}
