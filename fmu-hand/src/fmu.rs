//! The FMI face of the hand: variable table, parameter mapping and the [`fmi_core::Model`] impl.

use crate::geometry::{
    HandGeometry, ATTACK_POINTS, BEARING_SEGMENTS, FINGERS, FINGER_NAMES, HAND_LENGTH_RANGE,
    JOINTS, JOINT_NAMES, SEGMENT_NAMES, TABLE_IV_Q_MAX, TABLE_IV_Q_MIN,
};
use crate::model::{Hand, HandParams, HandState, Inputs, JointVector, Torques};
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

/// Value references of every variable group (Real store unless noted; the base of an array
/// or matrix), as the declaration returned them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vr {
    q_start: usize,
    q_rest: usize,
    q_min: usize,
    q_max: usize,
    glove_stiffness: usize,
    glove_damping: usize,
    pressure_coefficient: usize,
    suit_pressure: usize,
    wall_stiffness: usize,
    max_substep: usize,
    hand_length: usize,
    length: usize,
    base: usize,
    angle: usize,
    bearing_height: usize,
    bearing_distance: usize,
    metacarpal_fraction: usize,
    tip_height: usize,
    anchor: usize,
    heating_time: usize,
    cooling_time: usize,
    force_max: usize,
    tau_human: usize,
    tip_force: usize,
    command: usize,
    q: usize,
    qd: usize,
    tau_human_total: usize,
    tau_tip: usize,
    tau_device: usize,
    tau_glove: usize,
    tau_pressure: usize,
    tau_wall: usize,
    tendon_force: usize,
    tendon_length: usize,
    tip_sensor: usize,
    tip_position: usize,
    attack_point: usize,
    attack_force: usize,
    origin: usize,
    orientation: usize,
    residual: usize,
    attack_force_magnitude: usize,
    /// Integer store.
    substeps: usize,
    /// Boolean store.
    limits_enabled: usize,
    /// Boolean store.
    limit_active: usize,
    /// Integer store: the parameter set (declared last).
    parameter_set: usize,
    /// The body (after the parameter set: [`body_layout`]).
    body_height: usize,
    /// Integer store.
    scaling: usize,
    derived_hand_length: usize,
}

/// The `paper_fit` parameter set: the tendon geometry fitted to the paper's outcomes, written
/// by `scripts/paper_fit.py` (docs/paper_fit.md gives the fit, its command and its residuals).
pub const PAPER_FIT: &str = include_str!("../paper_fit.toml");

/// Declares `parameter_set` (last, so that every value reference before it stays as it was).
fn parameter_set_layout(t: &mut Table) -> usize {
    fmi_core::parameter_set::declare(
        t,
        "The tendon geometry fitted to the paper's outcomes (section IV-B and Fig. 12: the hand \
         nearly closed at 180 N, no further change above it, the PIP falling back)",
        "fmu-hand/README.md",
        PAPER_FIT,
        "paper_fit.toml",
    )
    .vr() as usize
}

/// Declares `body_height`, `scaling` (Enumeration `Scaling`, as the Leg's) and the calculated
/// parameter `derived.hand_length` (after `parameter_set`, so that every value reference
/// before them stays as it was).
fn body_layout(t: &mut Table, r: &mut Vr) {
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
    r.body_height = t.real_vr(
        "body_height",
        Decl::parameter().typ("Length").range(lo, hi).desc(format!(
            "Body height (stature), used with scaling = from_body; default {HAND_BODY_HEIGHT} m, \
                 where the ANSUR II line gives the default hand_length 0.193 m; allowed: every \
                 stature of ANSUR II (1.409-1.993 m) with a margin"
        )),
    ) as usize;
    r.scaling = t.enumeration_vr(
        "scaling",
        "Scaling",
        Decl::parameter().desc(
            "Where hand_length comes from: explicit (1), the parameter hand_length; from_body \
             (2), body_height by the least-squares line of hand length on stature over the 6068 \
             subjects of ANSUR II (Gordon et al. 2014, NATICK/TR-15/007), hand_length = \
             0.0225 m + 0.097285 body_height. derived.hand_length shows the value used",
        ),
    ) as usize;
    r.derived_hand_length = t.real_vr(
        "derived.hand_length",
        Decl::calculated_parameter().typ("Length").desc(
            "Hand length as the model uses it: hand_length with scaling = explicit, from \
             body_height with from_body; scales every length",
        ),
    ) as usize;
}

/// The default `body_height` of the Hand (m): where the ANSUR II line
/// ([`limb::anthropometry::hand_length`]) gives the default `hand_length`, 0.193 m (0.19304 m
/// at 1.753 m).
pub const HAND_BODY_HEIGHT: f64 = 1.753;

/// The hand length the model uses: `hand_length`, or with `scaling = from_body` the ANSUR II
/// line at `body_height` (an unknown item or a body height out of range is refused by
/// [`check_body`] when the physics is built).
fn hand_length_used(vr: &Vr, v: &Values) -> f64 {
    if v.integer[vr.scaling] == Scaling::FromBody as i32 {
        limb::anthropometry::hand_length(v.real[vr.body_height])
    } else {
        v.real[vr.hand_length]
    }
}

/// Checks `scaling` and, with `from_body`, `body_height`; errors name the parameter and its
/// range.
fn check_body(vr: &Vr, v: &Values) -> Result<(), String> {
    match v.integer[vr.scaling] {
        s if s == Scaling::Explicit as i32 => Ok(()),
        s if s == Scaling::FromBody as i32 => {
            limb::anthropometry::check_height(v.real[vr.body_height])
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

fn arr<const N: usize>(v: &[f64], base: usize) -> [f64; N] {
    core::array::from_fn(|i| v[base + i])
}

fn jv(v: &[f64], base: usize) -> JointVector {
    JointVector::from_fn(|i, _| v[base + i])
}

/// `Hand.fmu`: the FMI model (parameters, inputs and outputs around [`Hand`]).
#[derive(Clone, Debug)]
pub struct HandFmu {
    vr: Vr,
    hand: Hand,
    state: HandState,
    torques: Torques,
}

impl HandFmu {
    /// Reads the tunable and fixed parameters from `v`.
    fn params(vr: &Vr, v: &Values) -> HandParams {
        let r = &v.real;
        let geometry = HandGeometry {
            hand_length: hand_length_used(vr, v),
            length: arr(r, vr.length),
            metacarpal_base: core::array::from_fn(|f| arr(r, vr.base + 3 * f)),
            metacarpal_angle: arr(r, vr.angle),
            q_min: arr(r, vr.q_min),
            q_max: arr(r, vr.q_max),
            bearing_height: r[vr.bearing_height],
            bearing_distance: arr(r, vr.bearing_distance),
            metacarpal_fraction: r[vr.metacarpal_fraction],
            tip_height: r[vr.tip_height],
            anchor: core::array::from_fn(|f| arr(r, vr.anchor + 3 * f)),
        };
        HandParams {
            geometry,
            q_rest: arr(r, vr.q_rest),
            glove_stiffness: arr(r, vr.glove_stiffness),
            glove_damping: arr(r, vr.glove_damping),
            pressure_coefficient: arr(r, vr.pressure_coefficient),
            suit_pressure: r[vr.suit_pressure],
            limits_enabled: v.boolean[vr.limits_enabled],
            wall_stiffness: r[vr.wall_stiffness],
            heating_time: r[vr.heating_time],
            cooling_time: r[vr.cooling_time],
            force_max: r[vr.force_max],
            max_substep: r[vr.max_substep],
        }
    }

    fn inputs(&self, v: &Values) -> Inputs {
        let r = &v.real;
        Inputs {
            tau_human: jv(r, self.vr.tau_human),
            tip_force: arr(r, self.vr.tip_force),
            tendon_force_command: arr(r, self.vr.command),
        }
    }

    /// Re-reads the tunable parameters (glove, pressure, actuator) before a step.
    fn tune(&mut self, v: &Values) -> Result<(), String> {
        self.hand.retune(&Self::params(&self.vr, v))
    }

    /// Evaluates the torques at the current state and writes every output.
    fn outputs(&mut self, v: &mut Values) {
        let inp = self.inputs(v);
        let s = self.state;
        self.hand
            .evaluate(&s.q, &s.tendon_force, &inp, &mut self.torques);
        let vr = self.vr;
        let t = &self.torques;
        let r = &mut v.real;
        for j in 0..JOINTS {
            r[vr.q + j] = s.q[j];
            r[vr.qd + j] = t.qd[j];
            r[vr.tau_human_total + j] = t.human[j];
            r[vr.tau_tip + j] = t.tip[j];
            r[vr.tau_device + j] = t.device[j];
            r[vr.tau_glove + j] = t.glove[j];
            r[vr.tau_pressure + j] = t.pressure[j];
            r[vr.tau_wall + j] = t.wall[j];
            v.boolean[vr.limit_active + j] = self.hand.wall(j, s.q[j]).1;
        }
        r[vr.residual] = t.sum().amax();
        for f in 0..FINGERS {
            r[vr.tendon_force + f] = s.tendon_force[f];
            r[vr.tendon_length + f] = self.hand.last_tendon_lengths()[f];
            r[vr.tip_sensor + f] = inp.tip_force[f].max(0.0);
            let p = self.hand.tip_position(f);
            r[vr.tip_position + 3 * f..vr.tip_position + 3 * f + 3].copy_from_slice(p.as_slice());
        }
        for i in 0..ATTACK_POINTS {
            let (p, f) = (self.hand.attack_points()[i], self.hand.attack_forces()[i]);
            r[vr.attack_point + 3 * i..vr.attack_point + 3 * i + 3].copy_from_slice(p.as_slice());
            r[vr.attack_force + 3 * i..vr.attack_force + 3 * i + 3].copy_from_slice(f.as_slice());
            r[vr.attack_force_magnitude + i] = f.norm();
        }
        for j in 0..JOINTS {
            if let Some(pose) = self.hand.workspace().link_pose(j) {
                let o = vr.origin + 3 * j;
                r[o..o + 3].copy_from_slice(pose.translation.as_slice());
                let quat = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                    pose.rotation,
                ));
                let o = vr.orientation + 4 * j;
                r[o..o + 4].copy_from_slice(&[quat.w, quat.i, quat.j, quat.k]);
            }
        }
    }

    /// The physics model (for tests and benchmarks).
    pub fn hand(&self) -> &Hand {
        &self.hand
    }
}

fn finger(f: usize) -> &'static str {
    FINGER_NAMES[f - 1]
}

fn joint(j: usize) -> &'static str {
    JOINT_NAMES[j - 1]
}

const XYZ: [&str; 3] = ["x", "y", "z"];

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

    type Vars = Vr;

    fn declare(t: &mut Table) -> Vr {
        let u = |vr: u32| vr as usize;
        let mut r = Vr::default();
        let pi = std::f64::consts::PI;
        // ---- joint parameters
        // A start or relaxed pose lies within the joint's range of motion (Table IV); the
        // limits themselves may be moved anywhere on the circle.
        let rom = |j: usize| (TABLE_IV_Q_MIN[j - 1], TABLE_IV_Q_MAX[j - 1]);
        r.q_start = u(t.real_array_vr("q_start", JOINTS, |j| {
            Decl::parameter()
                .typ("Angle")
                .range(rom(j).0, rom(j).1)
                .desc(format!(
                    "Initial angle of {}, within its range of motion (Table IV)",
                    joint(j)
                ))
        }));
        r.q_rest = u(t.real_array_vr("q_rest", JOINTS, |j| {
            Decl::tunable()
                .typ("Angle")
                .range(rom(j).0, rom(j).1)
                .desc(format!(
                    "Relaxed angle of the glove at {}, within its range of motion (Table IV)",
                    joint(j)
                ))
        }));
        r.q_min = u(t.real_array_vr("q_min", JOINTS, |j| {
            Decl::parameter()
                .typ("Angle")
                .range(-pi, pi)
                .desc(format!("Lower limit of {} (Table IV)", joint(j)))
        }));
        r.q_max = u(t.real_array_vr("q_max", JOINTS, |j| {
            Decl::parameter()
                .typ("Angle")
                .range(-pi, pi)
                .desc(format!("Upper limit of {} (Table IV)", joint(j)))
        }));
        r.glove_stiffness = u(t.real_array_vr("glove_stiffness", JOINTS, |j| {
            Decl::tunable()
                .typ("RotationalStiffness")
                .range(0.0, 1000.0)
                .desc(format!("EVA glove stiffness K at {} (Table V)", joint(j)))
        }));
        r.glove_damping = u(t.real_array_vr("glove_damping", JOINTS, |j| {
            Decl::tunable()
                .typ("RotationalDamping")
                .range(1e-3, 1000.0)
                .desc(format!("EVA glove damping D at {} (Table V)", joint(j)))
        }));
        r.pressure_coefficient = u(t.real_array_vr("pressure_coefficient", JOINTS, |j| {
            Decl::tunable()
                .unit("N.m/Pa")
                .range(0.0, 1e-3)
                .desc(format!(
                    "Opening torque per pascal of suit pressure at {} (dV/dq of the glove; placeholder)",
                    joint(j)
                ))
        }));
        r.suit_pressure = u(t.real_vr(
            "suit_pressure",
            Decl::tunable()
                .typ("Pressure")
                .range(0.0, 1e5)
                .desc("Suit pressure (29.6 kPa for the EVA suit)"),
        ));
        r.limits_enabled = u(t.boolean_vr(
            "limits_enabled",
            Decl::parameter().desc("Joint-limit walls (Table IV ranges) active"),
        ));
        r.wall_stiffness = u(t.real_vr(
            "wall_stiffness",
            Decl::parameter()
                .typ("RotationalStiffness")
                .range(1.0, 1e4)
                .desc("Stiffness of the one-sided joint-limit walls (placeholder)"),
        ));
        r.max_substep = u(t.real_vr(
            "max_substep",
            Decl::parameter()
                .typ("Time")
                .range(1e-6, 0.01)
                .desc("Largest internal RK4 step"),
        ));
        // ---- geometry
        r.hand_length = u(t.real_vr(
            "hand_length",
            Decl::parameter()
                .typ("Length")
                .range(HAND_LENGTH_RANGE.0, HAND_LENGTH_RANGE.1)
                .desc(
                    "Hand length, wrist crease to the middle fingertip: scales every length.* \
                     geometry.metacarpal_base, tendon.anchor and tendon.bearing_distance.* \
                     (given for 0.193 m, the 50th-percentile man of ANSUR II)",
                ),
        ));
        for (i, s) in SEGMENT_NAMES.iter().enumerate() {
            let src = match *s {
                "PP1" | "PP2" | "PM2" | "PP3" | "PM3" | "PP4" | "PM4" | "PP5" => "Table III",
                "MC2" | "MC3" | "MC4" | "MC5" => "palm placement, see README",
                _ => "Buchholz et al. 1992 proportion",
            };
            let vr = t.real_vr(
                format!("length.{s}"),
                Decl::parameter()
                    .typ("Length")
                    .range(0.001, 0.2)
                    .desc(format!(
                        "Length of segment {s}, joint centre to joint centre (tip), for a \
                         0.193 m hand ({src})"
                    )),
            );
            if i == 0 {
                r.length = vr as usize;
            }
        }
        r.base = u(
            t.real_matrix_vr("geometry.metacarpal_base", FINGERS, 3, |f, k| {
                Decl::parameter()
                    .typ("Position")
                    .range(-0.2, 0.2)
                    .desc(format!(
                    "{} of the {} metacarpal's base in the palm frame (thumb: CMC1), 0.193 m hand",
                    XYZ[k - 1],
                    finger(f)
                ))
            }),
        );
        r.angle = u(t.real_array_vr("geometry.metacarpal_angle", FINGERS, |f| {
            Decl::parameter().typ("Angle").range(-pi, pi).desc(format!(
                "Direction of the {} metacarpal in the palm plane, from +x toward +y",
                finger(f)
            ))
        }));
        // ---- tendons
        r.bearing_height = u(t.real_vr(
            "tendon.bearing_height",
            Decl::parameter().typ("Length").range(0.0, 0.05).desc(
                "Distance of the roller bearings from the bone axis, flexion side (not scaled)",
            ),
        ));
        for (i, s) in BEARING_SEGMENTS.iter().enumerate() {
            let vr = t.real_vr(
                format!("tendon.bearing_distance.{s}"),
                Decl::parameter()
                    .typ("Length")
                    .range(0.0, 0.2)
                    .desc(format!(
                        "Distance of the bearing on {s} from its proximal joint, along the \
                         bone, for a 0.193 m hand (Table IV's length of {s})"
                    )),
            );
            if i == 0 {
                r.bearing_distance = u(vr);
            }
        }
        r.metacarpal_fraction = u(t.real_vr(
            "tendon.metacarpal_fraction",
            Decl::parameter().unit("1").range(0.0, 1.0).desc(
                "Position of the long fingers' palm bearings along their metacarpal (fraction)",
            ),
        ));
        r.tip_height = u(t.real_vr(
            "tendon.tip_height",
            Decl::parameter()
                .typ("Length")
                .range(0.0, 0.05)
                .desc("Distance of the tendon's end from the distal phalanx's axis"),
        ));
        r.anchor = u(t.real_matrix_vr("tendon.anchor", FINGERS, 3, |f, k| {
            Decl::parameter()
                .typ("Position")
                .range(-0.2, 0.2)
                .desc(format!(
                    "{} of the {} tendon's anchor on the palm, palm frame, 0.193 m hand",
                    XYZ[k - 1],
                    finger(f)
                ))
        }));
        r.heating_time = u(t.real_vr(
            "tendon.heating_time",
            Decl::tunable()
                .typ("Time")
                .range(1e-3, 100.0)
                .desc("SMA actuator time constant while the force rises (heating)"),
        ));
        r.cooling_time = u(t.real_vr(
            "tendon.cooling_time",
            Decl::tunable()
                .typ("Time")
                .range(1e-3, 100.0)
                .desc("SMA actuator time constant while the force falls (cooling)"),
        ));
        r.force_max = u(t.real_vr(
            "tendon.force_max",
            Decl::tunable()
                .typ("Force")
                .range(0.0, 2000.0)
                .desc("Largest tendon force the actuator delivers"),
        ));
        // ---- inputs
        r.tau_human = u(t.real_array_vr("tau_human", JOINTS, |j| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-50.0, 50.0)
                .desc(format!("Torque the astronaut applies at {}", joint(j)))
        }));
        r.tip_force = u(t.real_array_vr("tip_force", FINGERS, |f| {
            Decl::input(0.0)
                .typ("Force")
                .range(0.0, 500.0)
                .desc(format!(
                    "Force the astronaut presses on the {} fingertip sensor",
                    finger(f)
                ))
        }));
        r.command = u(t.real_array_vr("tendon_force_command", FINGERS, |f| {
            Decl::input(0.0).typ("Force").range(0.0, 1e4).desc(format!(
                "Tendon force command of the {} SMA actuator (clamped to tendon.force_max)",
                finger(f)
            ))
        }));
        // ---- outputs
        r.q = u(t.real_array_vr("q", JOINTS, |j| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Angle of {}", joint(j)))
        }));
        r.qd = u(t.real_array_vr("qd", JOINTS, |j| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Angular velocity of {}", joint(j)))
        }));
        let torque = |what: &'static str| {
            move |j: usize| {
                Decl::output()
                    .typ("Torque")
                    .desc(format!("{what} at {}", joint(j)))
            }
        };
        r.tau_human_total = u(t.real_array_vr(
            "tau_human_total",
            JOINTS,
            torque("astronaut torque: tau_human plus the tip-sensor push"),
        ));
        r.tau_tip = u(t.real_array_vr(
            "tau_tip",
            JOINTS,
            torque("part of tau_human_total from the tip-sensor push"),
        ));
        r.tau_device = u(t.real_array_vr("tau_device", JOINTS, torque("HEMS tendon torque")));
        r.tau_glove = u(t.real_array_vr(
            "tau_glove",
            JOINTS,
            torque("EVA glove torque -K (q - q_rest) - D qd"),
        ));
        r.tau_pressure = u(t.real_array_vr("tau_pressure", JOINTS, torque("suit pressure torque")));
        r.tau_wall = u(t.real_array_vr("tau_wall", JOINTS, torque("joint-limit wall torque")));
        r.residual = u(t.real_vr(
            "torque_residual",
            Decl::output()
                .typ("Torque")
                .desc("max over joints of |tau_human_total + tau_device + tau_glove + tau_pressure + tau_wall|"),
        ));
        r.tendon_force = u(t.real_array_vr("tendon_force", FINGERS, |f| {
            Decl::output().typ("Force").desc(format!(
                "Actual {} tendon force (after the SMA actuator)",
                finger(f)
            ))
        }));
        r.tendon_length = u(t.real_array_vr("tendon_length", FINGERS, |f| {
            Decl::output().typ("Length").desc(format!(
                "Length of the {} tendon from its anchor to the tip",
                finger(f)
            ))
        }));
        r.tip_sensor = u(t.real_array_vr("tip_sensor_force", FINGERS, |f| {
            Decl::output().typ("Force").desc(format!(
                "Reading of the {} fingertip force sensor (tip_force sampled at the step)",
                finger(f)
            ))
        }));
        r.tip_position = u(t.real_matrix_vr("tip_position", FINGERS, 3, |f, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of the {} fingertip, palm frame",
                XYZ[k - 1],
                finger(f)
            ))
        }));
        r.attack_point = u(t.real_matrix_vr("attack_point", ATTACK_POINTS, 3, |p, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of tendon attack point {p} ({}), palm frame",
                XYZ[k - 1],
                ATTACK_POINT_NAMES[p - 1]
            ))
        }));
        r.attack_force = u(t.real_matrix_vr("attack_force", ATTACK_POINTS, 3, |p, k| {
            Decl::output().typ("Force").desc(format!(
                "{} of the tendon force at attack point {p} ({}), palm frame",
                XYZ[k - 1],
                ATTACK_POINT_NAMES[p - 1]
            ))
        }));
        r.origin = u(t.real_matrix_vr("origin", JOINTS, 3, |j, k| {
            Decl::output().typ("Position").desc(format!(
                "{} of the origin of link frame {} (joint axis = its z), palm frame",
                XYZ[k - 1],
                joint(j)
            ))
        }));
        r.orientation = u(t.real_matrix_vr("orientation", JOINTS, 4, |j, k| {
            Decl::output().unit("1").desc(format!(
                "Unit quaternion ({}) of link frame {} in the palm frame",
                ["w", "x", "y", "z"][k - 1],
                joint(j)
            ))
        }));
        // The forces between device and hand: the magnitude of each attack point's force
        // (after the last Real, so that every Real value reference before it stays).
        r.attack_force_magnitude =
            u(
                t.real_array_vr("attack_force_magnitude", ATTACK_POINTS, |p| {
                    Decl::output().typ("Force").desc(format!(
                "Magnitude of the tendon's force on the hand at attack point {p} ({}), the norm \
                 of attack_force[{p},1..3]",
                ATTACK_POINT_NAMES[p - 1]
            ))
                }),
            );
        r.substeps = u(t.integer_vr(
            "substeps",
            Decl::discrete_output().desc("Number of RK4 substeps the last doStep took"),
        ));
        r.limit_active = u(t.boolean_array_vr("limit_active", JOINTS, |j| {
            Decl::discrete_output().desc(format!("{} is beyond a limit (the wall acts)", joint(j)))
        }));
        r.parameter_set = parameter_set_layout(t);
        body_layout(t, &mut r);
        r
    }

    fn new(vars: &Vr, v: &Values) -> Result<Self, String> {
        let vr = *vars;
        // The set covers fixed parameters only (fmi_core::ParameterSet), so applying it here, where
        // the physics is built, is enough: the steps re-read tunable parameters alone.
        let selected = fmi_core::parameter_set::select(v, vr.parameter_set, paper_fit)?;
        let v: &Values = &selected;
        check_body(&vr, v)?;
        let hand = Hand::new(Self::params(&vr, v))?;
        let state = HandState {
            q: jv(&v.real, vr.q_start),
            tendon_force: [0.0; FINGERS],
        };
        let torques = Torques::zero();
        Ok(HandFmu {
            vr,
            hand,
            state,
            torques,
        })
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut dyn Ctx) -> Result<(), String> {
        *self = Self::new(&self.vr, v)?;
        self.outputs(v);
        v.real[self.vr.derived_hand_length] = hand_length_used(&self.vr, v);
        v.integer[self.vr.substeps] = 0;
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
        let before: [bool; JOINTS] = core::array::from_fn(|j| v.boolean[self.vr.limit_active + j]);
        self.hand
            .step(&mut self.state, &inp, h)
            .map_err(|e| StepError::Discard(format!("t = {t} s: {e}")))?;
        self.outputs(v);
        v.integer[self.vr.substeps] = i32::try_from(self.hand.substeps(h)).unwrap_or(i32::MAX);
        for (j, was) in before.iter().enumerate() {
            let now = v.boolean[self.vr.limit_active + j];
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
        for j in 0..JOINTS {
            v.real[self.vr.q + j] = self.state.q[j];
        }
        for f in 0..FINGERS {
            v.real[self.vr.tendon_force + f] = self.state.tendon_force[f];
        }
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
