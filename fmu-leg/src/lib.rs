//! `Leg.fmu`: the astronaut leg of the STAMAS simulator (section II-A of the paper) with the
//! leg exercise device of its Fig. 2.
//!
//! # Model
//!
//! An 8-joint serial chain (Table I as Craig's modified DH, Table II masses and inertias),
//! built by [`limb`] from the FMI parameters (defaults in `resources/leg.toml`). With
//! `q, qd` the joint angles and velocities, equation (1) of the paper,
//!
//! ```text
//! M(q) qdd + C(q, qd) qd + g(q) = tau_human + tau_device + tau_passive + tau_wall + tau_ext
//! ```
//!
//! * `tau_passive_i = -k_i (q_i - q_relaxed_i) - d_i qd_i`, `d_i = zeta_i 2 sqrt(k_i M_ii(q_start))`;
//! * `tau_wall_i`: one-sided spring-damper walls at `q_lower_i`, `q_upper_i`,
//!   `-K_i x - B_i qd_i` while the penetration `x != 0`, critically damped
//!   (`B_i = 2 sqrt(K_i M_ii(q_start))`); a wall whose torque exceeds `break_torque_i` breaks
//!   and no longer acts (a `logEvents` message names the joint);
//! * `tau_device = J_foot^T f_sebs + J_thigh^T f_eap + J_shank^T (-f_eap) + e_alas tau_alas`:
//!   the elastic band (SEBS) from a waist anchor to a foot anchor pulls with
//!   `F = F_sma clamp((L - L_rest) / (L_full - L_rest), 0, 1)` along the band; `F_sma`
//!   follows `band_force_command` through an SMA lag (fast heating, slow cooling); ALAS is an
//!   SMA-lagged torque on the ankle ab/adduction; EAPB is an EAP force `k V^2` (first-order
//!   lag) along a second band line behind the knee;
//! * `tau_ext = J_p^T f_ext` for the external force `f_ext` at a point of link `f_ext_link`.
//!
//! The state `x = [q; qd; F_sma; tau_alas; F_eap]` (19) is integrated inside `doStep` by
//! the integrator the parameter `solver` names. 1 (default): [`limb::rk4_step`] on a fixed
//! grid: a communication step `h` is split into `ceil(h / max_step)` equal steps, so
//! communication steps that are multiples of `max_step` give the same result; walls are
//! checked for breaking after every internal step. 2: [`limb::Dopri5`], adaptive, relative
//! tolerance `solver_tolerance`, steps up to `max_step`, with each wall's break
//! (`break_torque_i - |tau_wall_i|`), contact and release (`q_i - q_lower_i`,
//! `q_upper_i - q_i`) located as events at which the walls are updated.
//!
//! ```
//! use fmi2::{CollectCtx, Model, Table, Values};
//! use leg::Leg;
//! let mut t = Table::new();
//! Leg::declare(&mut t);
//! let mut v = Values::from_table(&t);
//! fmi2::params::apply(&t, &mut v, Leg::PARAMETERS, "leg.toml").unwrap();
//! let mut leg = Leg::new(&v).unwrap();
//! let mut ctx = CollectCtx::default();
//! leg.initialize(&mut v, &mut ctx).unwrap();
//! // Straight leg: the ankle (joint 5 origin) is 0.393 + 0.363 m below the hip, along -y.
//! let ankle_y = t.by_name("origin[5,2]").unwrap().vr as usize;
//! assert!((v.real[ankle_y] + 0.756).abs() < 1e-12);
//! leg.do_step(&mut v, 0.0, 0.01, &mut ctx).unwrap();
//! ```
#![deny(missing_docs)]
#![deny(unsafe_code)]

use fmi2::{Ctx, Decl, Model, ModelInfo, StateReader, StateWriter, StepError, Table, Values};
use limb::{
    crba, forward_dynamics_at_poses, forward_kinematics, forward_kinematics_if_changed,
    kinetic_energy_at_poses, point_force_to_joint_torques, rk4_step, Chain, ChainError, DhRow,
    Dopri5, Dopri5Options, Dopri5Outcome, Eap, FirstOrderLag, JointLimits, JointSpec, JointWall,
    LinkForce, LinkInertia, OdeSystem, Workspace,
};
use nalgebra::{Matrix3, Rotation3, SVector, UnitQuaternion, Vector3};

/// Number of joints.
pub const N: usize = 8;
/// Number of continuous states: `q` (8), `qd` (8), SMA band force, ALAS torque, EAP force.
pub const S: usize = 19;
const I_SEBS: usize = 16;
const I_ALAS: usize = 17;
const I_EAP: usize = 18;

/// Joint names in Table I order (the same as `limb::leg::JOINT_NAMES`).
pub const JOINT_NAMES: [&str; N] = [
    "hip_adduction",
    "hip_rotation",
    "hip_flexion",
    "knee_flexion",
    "ankle_adduction",
    "ankle_flexion",
    "ankle_rotation",
    "toe_flexion",
];

/// Joint state vector.
pub type JointVector = SVector<f64, N>;
/// Full continuous state.
pub type State = SVector<f64, S>;

/// Value references of the variables (bases of arrays; matrices are row-major).
///
/// Each field is the value reference of the variable of the same name (of element 1 for an
/// array, of element `[1,1]` for a matrix; `sebs_*`, `alas_*` and `eapb_*` parameter fields
/// name the `sebs.*`, `alas.*`, `eapb.*` parameters, `e_kin` and `e_pot` the outputs `E_kin`
/// and `E_pot`); the Integer and Boolean fields index those stores. See [`layout`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[allow(missing_docs)] // one field per variable, documented in the variable table
pub struct Vrs {
    // Real parameters.
    pub dh_alpha: usize,
    pub dh_a: usize,
    pub dh_theta: usize,
    pub dh_d: usize,
    pub mass: usize,
    pub com: usize,
    pub inertia: usize,
    pub gravity: usize,
    pub stiffness: usize,
    pub damping_ratio: usize,
    pub q_relaxed: usize,
    pub q_start: usize,
    pub qd_start: usize,
    pub q_lower: usize,
    pub q_upper: usize,
    pub wall_stiffness: usize,
    pub break_torque: usize,
    pub max_step: usize,
    pub solver: usize,
    pub solver_tolerance: usize,
    pub sebs_waist_anchor: usize,
    pub sebs_foot_anchor: usize,
    pub sebs_rest_length: usize,
    pub sebs_full_length: usize,
    pub sebs_heating_time: usize,
    pub sebs_cooling_time: usize,
    pub sebs_max_force: usize,
    pub alas_heating_time: usize,
    pub alas_cooling_time: usize,
    pub alas_max_torque: usize,
    pub eapb_thigh_anchor: usize,
    pub eapb_shank_anchor: usize,
    pub eapb_gain: usize,
    pub eapb_time_constant: usize,
    pub eapb_max_voltage: usize,
    // Real inputs.
    pub tau_human: usize,
    pub band_force_command: usize,
    pub alas_command: usize,
    pub eapb_voltage: usize,
    pub f_ext: usize,
    pub f_ext_point: usize,
    // Real outputs.
    pub q: usize,
    pub qd: usize,
    pub tau_device: usize,
    pub tau_passive: usize,
    pub tau_wall: usize,
    pub tau_ext: usize,
    pub damping: usize,
    pub band_length: usize,
    pub band_extension: usize,
    pub band_force: usize,
    pub sma_force: usize,
    pub alas_torque: usize,
    pub eapb_force: usize,
    pub origin: usize,
    pub orientation: usize,
    pub sebs_waist: usize,
    pub sebs_foot: usize,
    pub sebs_force_vector: usize,
    pub eapb_thigh: usize,
    pub eapb_shank: usize,
    pub eapb_force_vector: usize,
    pub f_ext_position: usize,
    pub e_kin: usize,
    pub e_pot: usize,
    // Integer.
    pub sebs_foot_link: usize,
    pub alas_joint: usize,
    pub eapb_thigh_link: usize,
    pub eapb_shank_link: usize,
    pub f_ext_link: usize,
    // Boolean.
    pub limits_enabled: usize,
    pub limit_active: usize,
    pub broken: usize,
}

const XYZ: [&str; 3] = ["x", "y", "z"];

/// Declares every variable and returns their value references.
pub fn layout(t: &mut Table) -> Vrs {
    let nf = N as f64;
    let jn = |i: usize| JOINT_NAMES[i - 1];
    let par = || Decl::parameter();
    let mut r = Vrs {
        dh_alpha: t.real_array("dh_alpha", N, |i| {
            par().typ("Angle").range(-7.0, 7.0).desc(format!(
                "Table I modified-DH twist alpha_(i-1) before joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        dh_a: t.real_array("dh_a", N, |i| {
            par().typ("Length").range(-10.0, 10.0).desc(format!(
                "Table I modified-DH length a_(i-1) before joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        dh_theta: t.real_array("dh_theta", N, |i| {
            par().typ("Angle").range(-7.0, 7.0).desc(format!(
                "Table I modified-DH angle offset theta of joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        dh_d: t.real_array("dh_d", N, |i| {
            par().typ("Length").range(-10.0, 10.0).desc(format!(
                "Table I modified-DH offset d of joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        mass: t.real_array("mass", N, |i| {
            par()
                .typ("Mass")
                .range(1e-6, 1000.0)
                .desc(format!("Mass of link {i} (moved by joint {i}, {})", jn(i)))
        }) as usize,
        com: t.real_matrix("com", N, 3, |i, k| {
            par().typ("Length").range(-10.0, 10.0).desc(format!(
                "Centre of gravity of link {i}, {} in the link frame",
                XYZ[k - 1]
            ))
        }) as usize,
        inertia: t.real_matrix("inertia", N, 3, |i, k| {
            par().typ("Inertia").range(1e-12, 1000.0).desc(format!(
                "Principal moment of inertia of link {i} about its centre of gravity, link-frame {} axis",
                XYZ[k - 1]
            ))
        }) as usize,
        gravity: t.real_array("gravity", 3, |k| {
            par()
                .typ("Acceleration")
                .range(-100.0, 100.0)
                .desc(format!("Gravity, {} in the hip base frame", XYZ[k - 1]))
        }) as usize,
        stiffness: t.real_array("stiffness", N, |i| {
            par()
                .typ("RotationalStiffness")
                .range(0.0, 1e5)
                .desc(format!("Passive stiffness of joint {i} ({})", jn(i)))
        }) as usize,
        damping_ratio: t.real_array("damping_ratio", N, |i| {
            par().unit("1").range(0.0, 10.0).desc(format!(
                "Passive damping of joint {i} as a fraction of critical, 2 sqrt(k M_ii)"
            ))
        }) as usize,
        q_relaxed: t.real_array("q_relaxed", N, |i| {
            par()
                .typ("Angle")
                .range(-7.0, 7.0)
                .desc(format!("Relaxed pose: rest angle of joint {i}'s passive spring"))
        }) as usize,
        q_start: t.real_array("q_start", N, |i| {
            par()
                .typ("Angle")
                .range(-7.0, 7.0)
                .desc(format!("Initial angle of joint {i} ({})", jn(i)))
        }) as usize,
        qd_start: t.real_array("qd_start", N, |i| {
            par()
                .typ("AngularVelocity")
                .range(-1000.0, 1000.0)
                .desc(format!("Initial velocity of joint {i} ({})", jn(i)))
        }) as usize,
        q_lower: t.real_array("q_lower", N, |i| {
            par()
                .typ("Angle")
                .range(-7.0, 7.0)
                .desc(format!("Lower range-of-motion limit of joint {i} (wall)"))
        }) as usize,
        q_upper: t.real_array("q_upper", N, |i| {
            par()
                .typ("Angle")
                .range(-7.0, 7.0)
                .desc(format!("Upper range-of-motion limit of joint {i} (wall)"))
        }) as usize,
        wall_stiffness: t.real_array("wall_stiffness", N, |i| {
            par()
                .typ("RotationalStiffness")
                .range(1e-6, 1e7)
                .desc(format!("Stiffness of joint {i}'s limit walls"))
        }) as usize,
        break_torque: t.real_array("break_torque", N, |i| {
            par().typ("Torque").range(1e-6, 1e6).desc(format!(
                "Maximum torque of joint {i}: its wall breaks above it"
            ))
        }) as usize,
        max_step: t.real(
            "max_step",
            par()
                .typ("Time")
                .range(1e-6, 0.1)
                .desc("Largest internal step: solver 1 splits a communication step into equal RK4 steps of at most this; solver 2 never steps further"),
        ) as usize,
        solver: t.integer(
            "solver",
            par().range(1.0, 2.0).desc(
                "Integrator inside doStep: 1 classical RK4 on a fixed grid of max_step (constant cost, for real time); \
                 2 adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks \
                 (robust when broken joints let the leg reach stiff poses)",
            ),
        ) as usize,
        solver_tolerance: t.real(
            "solver_tolerance",
            par().range(1e-12, 1e-3).desc(
                "Relative error tolerance of solver 2 per step; the absolute tolerance is 1 % of it (in rad, rad/s, N, N.m)",
            ),
        ) as usize,
        sebs_waist_anchor: t.real_array("sebs.waist_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's waist anchor, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_foot_anchor: t.real_array("sebs.foot_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's foot anchor, {} in the frame of link sebs.foot_link",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_rest_length: t.real(
            "sebs.rest_length",
            par()
                .typ("Length")
                .range(0.0, 5.0)
                .desc("Elastic band rest length (slack below it)"),
        ) as usize,
        sebs_full_length: t.real(
            "sebs.full_length",
            par()
                .typ("Length")
                .range(1e-3, 5.0)
                .desc("Elastic band length at full leg extension (commanded force reached)"),
        ) as usize,
        sebs_heating_time: t.real(
            "sebs.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA time constant while the band force rises (heating)"),
        ) as usize,
        sebs_cooling_time: t.real(
            "sebs.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA time constant while the band force falls (cooling)"),
        ) as usize,
        sebs_max_force: t.real(
            "sebs.max_force",
            par()
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Largest band force the SMA actuators produce"),
        ) as usize,
        alas_heating_time: t.real(
            "alas.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque magnitude rises (heating)"),
        ) as usize,
        alas_cooling_time: t.real(
            "alas.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque falls (cooling)"),
        ) as usize,
        alas_max_torque: t.real(
            "alas.max_torque",
            par()
                .typ("Torque")
                .range(0.0, 1e4)
                .desc("Largest ALAS torque magnitude"),
        ) as usize,
        eapb_thigh_anchor: t.real_array("eapb.thigh_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's proximal anchor, {} in the frame of link eapb.thigh_link",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_shank_anchor: t.real_array("eapb.shank_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's distal anchor, {} in the frame of link eapb.shank_link",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_gain: t.real(
            "eapb.gain",
            par()
                .unit("N/V2")
                .range(1e-15, 1.0)
                .desc("EAP force per squared voltage, F = gain V^2"),
        ) as usize,
        eapb_time_constant: t.real(
            "eapb.time_constant",
            par()
                .typ("Time")
                .range(1e-5, 100.0)
                .desc("EAP first-order time constant"),
        ) as usize,
        eapb_max_voltage: t.real(
            "eapb.max_voltage",
            par()
                .typ("Voltage")
                .range(1e-3, 1e6)
                .desc("EAP voltage saturation"),
        ) as usize,
        tau_human: t.real_array("tau_human", N, |i| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc(format!("Human torque at joint {i} ({})", jn(i)))
        }) as usize,
        band_force_command: t.real(
            "band_force_command",
            Decl::input(0.0)
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Commanded elastic-band force (from the CCU)"),
        ) as usize,
        alas_command: t.real(
            "alas_command",
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc("Commanded ALAS torque on the ankle ab/adduction"),
        ) as usize,
        eapb_voltage: t.real(
            "eapb_voltage",
            Decl::input(0.0)
                .typ("Voltage")
                .range(-1e6, 1e6)
                .desc("EAP band voltage"),
        ) as usize,
        f_ext: t.real_array("f_ext", 3, |k| {
            Decl::input(0.0).typ("Force").range(-1e5, 1e5).desc(format!(
                "External force on link f_ext_link, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        f_ext_point: t.real_array("f_ext_point", 3, |k| {
            Decl::input(0.0).typ("Position").range(-10.0, 10.0).desc(format!(
                "Attack point of the external force, {} in the frame of link f_ext_link",
                XYZ[k - 1]
            ))
        }) as usize,
        q: t.real_array("q", N, |i| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Angle of joint {i} ({})", jn(i)))
        }) as usize,
        qd: t.real_array("qd", N, |i| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Velocity of joint {i} ({})", jn(i)))
        }) as usize,
        tau_device: t.real_array("tau_device", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Device torque (SEBS + ALAS + EAPB) at joint {i}"))
        }) as usize,
        tau_passive: t.real_array("tau_passive", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Passive spring-damper torque at joint {i}"))
        }) as usize,
        tau_wall: t.real_array("tau_wall", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Limit-wall torque at joint {i}"))
        }) as usize,
        tau_ext: t.real_array("tau_ext", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Torque of the external force at joint {i}"))
        }) as usize,
        damping: t.real_array("damping", N, |i| {
            Decl::output().typ("RotationalDamping").desc(format!(
                "Passive damping of joint {i}, damping_ratio[{i}] 2 sqrt(k M_ii(q_start))"
            ))
        }) as usize,
        band_length: t.real(
            "band_length",
            Decl::output()
                .typ("Length")
                .desc("Elastic band length, waist anchor to foot anchor"),
        ) as usize,
        band_extension: t.real(
            "band_extension",
            Decl::output().unit("1").desc(
                "Band extension (L - rest_length) / (full_length - rest_length), in [0, 1]",
            ),
        ) as usize,
        band_force: t.real(
            "band_force",
            Decl::output()
                .typ("Force")
                .desc("Elastic band tension force"),
        ) as usize,
        sma_force: t.real(
            "sma_force",
            Decl::output()
                .typ("Force")
                .desc("SMA actuator state of the band: force reached at full extension"),
        ) as usize,
        alas_torque: t.real(
            "alas_torque",
            Decl::output()
                .typ("Torque")
                .desc("ALAS SMA actuator state: torque on the ankle ab/adduction"),
        ) as usize,
        eapb_force: t.real(
            "eapb_force",
            Decl::output()
                .typ("Force")
                .desc("EAP actuator state: tension of the EAP band"),
        ) as usize,
        origin: t.real_matrix("origin", N, 3, |i, k| {
            Decl::output().typ("Position").desc(format!(
                "Origin of joint frame {i}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        orientation: t.real_matrix("orientation", N, 4, |i, k| {
            Decl::output().unit("1").desc(format!(
                "Orientation of link frame {i} in the hip base frame, unit quaternion {}",
                ["w", "x", "y", "z"][k - 1]
            ))
        }) as usize,
        sebs_waist: t.real_array("sebs_waist", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band waist attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_foot: t.real_array("sebs_foot", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band foot attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_force_vector: t.real_array("sebs_force_vector", 3, |k| {
            Decl::output().typ("Force").desc(format!(
                "Band force on the foot attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_thigh: t.real_array("eapb_thigh", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band proximal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_shank: t.real_array("eapb_shank", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band distal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_force_vector: t.real_array("eapb_force_vector", 3, |k| {
            Decl::output().typ("Force").desc(format!(
                "EAP band force on the distal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        f_ext_position: t.real_array("f_ext_position", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Attack point of the external force, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        e_kin: t.real(
            "E_kin",
            Decl::output()
                .typ("Energy")
                .desc("Kinetic energy of the leg, 1/2 qd^T M(q) qd"),
        ) as usize,
        e_pot: t.real(
            "E_pot",
            Decl::output().typ("Energy").desc(
                "Potential energy: gravity (zero at the hip) + joint springs + wall springs",
            ),
        ) as usize,
        ..Vrs::default()
    };
    r.sebs_foot_link = t.integer(
        "sebs.foot_link",
        par()
            .range(1.0, nf)
            .desc("Link (1..8) carrying the band's foot anchor"),
    ) as usize;
    r.alas_joint = t.integer(
        "alas.joint",
        par()
            .range(1.0, nf)
            .desc("Joint (1..8) the ALAS torque acts on (ankle ab/adduction)"),
    ) as usize;
    r.eapb_thigh_link = t.integer(
        "eapb.thigh_link",
        par()
            .range(1.0, nf)
            .desc("Link (1..8) carrying the EAP band's proximal anchor"),
    ) as usize;
    r.eapb_shank_link = t.integer(
        "eapb.shank_link",
        par()
            .range(1.0, nf)
            .desc("Link (1..8) carrying the EAP band's distal anchor"),
    ) as usize;
    r.f_ext_link = t.integer(
        "f_ext_link",
        Decl::discrete_input()
            .start(0)
            .range(0.0, nf)
            .desc("Link (1..8) the external force acts on; 0: no external force"),
    ) as usize;
    r.limits_enabled = t.boolean(
        "limits_enabled",
        par().desc("Range-of-motion walls active (false: no walls, nothing breaks)"),
    ) as usize;
    r.limit_active = t.boolean_array("limit_active", N, |i| {
        Decl::discrete_output().desc(format!(
            "Joint {i} ({}) is beyond a range-of-motion limit, against its wall",
            jn(i)
        ))
    }) as usize;
    r.broken = t.boolean_array("broken", N, |i| {
        Decl::discrete_output().desc(format!(
            "Joint {i} ({}) is broken (its wall gave way)",
            jn(i)
        ))
    }) as usize;
    r
}

fn v3(v: &Values, base: usize) -> Vector3<f64> {
    Vector3::new(v.real[base], v.real[base + 1], v.real[base + 2])
}

fn jv(v: &Values, base: usize) -> JointVector {
    JointVector::from_column_slice(&v.real[base..base + N])
}

/// The joint specs described by the parameters in `v` (no validation beyond limb's).
pub fn joint_specs(v: &Values, r: &Vrs) -> [JointSpec; N] {
    core::array::from_fn(|i| {
        let re = &v.real;
        let inertia = LinkInertia::new(
            re[r.mass + i],
            v3(v, r.com + 3 * i),
            Matrix3::from_diagonal(&v3(v, r.inertia + 3 * i)),
        );
        JointSpec::modified_dh(
            JOINT_NAMES[i],
            i.checked_sub(1),
            DhRow::new(
                re[r.dh_alpha + i],
                re[r.dh_a + i],
                re[r.dh_theta + i],
                re[r.dh_d + i],
            ),
            inertia,
        )
        .with_limits(
            JointLimits::new(re[r.q_lower + i], re[r.q_upper + i])
                .with_max_torque(re[r.break_torque + i]),
        )
    })
}

/// Turns a limb chain error into a message naming the FMI parameter.
fn chain_error(e: &ChainError) -> String {
    let i = e.joint + 1;
    let param = match e.field {
        "mass" => format!("mass[{i}]"),
        "com" => format!("com[{i},1..3]"),
        "inertia" => format!("inertia[{i},1..3]"),
        "placement.alpha" => format!("dh_alpha[{i}]"),
        "placement.a" => format!("dh_a[{i}]"),
        "placement.theta" | "offset" => format!("dh_theta[{i}]"),
        "placement.d" => format!("dh_d[{i}]"),
        "limits.max_torque" => format!("break_torque[{i}]"),
        f if f.starts_with("limits") => format!("q_lower[{i}] / q_upper[{i}]"),
        f => f.to_string(),
    };
    format!("{param}: {e}")
}

/// The constant model data derived from the parameters.
#[derive(Clone, Debug)]
struct Params {
    gravity: Vector3<f64>,
    mass_com: [(f64, Vector3<f64>); N],
    stiffness: JointVector,
    q_relaxed: JointVector,
    damping: JointVector,
    limits_enabled: bool,
    walls: [JointWall; N],
    max_step: f64,
    solver: Solver,
    waist: Vector3<f64>,
    foot_link: usize,
    foot_anchor: Vector3<f64>,
    rest_length: f64,
    full_length: f64,
    sma: FirstOrderLag,
    alas_joint: usize,
    alas: FirstOrderLag,
    thigh_link: usize,
    thigh_anchor: Vector3<f64>,
    shank_link: usize,
    shank_anchor: Vector3<f64>,
    eap: Eap,
}

/// The integrator inside `doStep` (parameter `solver`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Solver {
    /// 1: classical RK4 on the fixed grid of `max_step`.
    Rk4,
    /// 2: adaptive Dormand–Prince 5(4), relative tolerance given, steps up to `max_step`, wall
    /// contacts and breaks located as events.
    Dopri5(f64),
}

/// Most wall events (contacts, releases, breaks) solver 2 stops at within one communication
/// step before it gives up (a chattering contact).
const MAX_EVENTS_PER_STEP: usize = 100_000;

/// Inputs held over a communication step.
#[derive(Clone, Copy, Debug, Default)]
struct Inputs {
    tau_human: JointVector,
    band_cmd: f64,
    alas_cmd: f64,
    eapb_v: f64,
    f_ext_link: Option<usize>,
    f_ext: Vector3<f64>,
    f_ext_point: Vector3<f64>,
}

/// Everything one evaluation of the right-hand side computes, for the outputs.
#[derive(Clone, Copy, Debug, Default)]
struct Parts {
    device: JointVector,
    passive: JointVector,
    wall: JointVector,
    ext: JointVector,
    band_length: f64,
    band_extension: f64,
    band_force: f64,
    foot_point: Vector3<f64>,
    band_vector: Vector3<f64>,
    thigh_point: Vector3<f64>,
    shank_point: Vector3<f64>,
    eap_vector: Vector3<f64>,
    ext_point: Vector3<f64>,
}

/// The ODE right-hand side over one communication step.
struct Rhs<'a> {
    chain: &'a Chain<N>,
    ws: &'a mut Workspace<N>,
    p: &'a Params,
    u: &'a Inputs,
    walls: &'a [JointWall; N],
    parts: Parts,
}

/// The forces the leg's environment applies to its links at one state: the SEBS band on the
/// foot, the EAPB band on shank and thigh (equal and opposite), the external force.
#[derive(Clone, Copy, Debug, Default)]
struct LinkLoads {
    /// `[sebs, eapb on the shank, eapb on the thigh, external]`; the last is used only when
    /// `count == 4`.
    forces: [LinkForce; 4],
    count: usize,
}

impl Rhs<'_> {
    /// Kinematics (into `self.ws`), the joint-space torques (human, ALAS, passive, wall) and
    /// the forces on links at state `x`; records the device geometry in `self.parts` (its
    /// `device` and `ext` joint torques are filled in by [`Rhs::torques`] only).
    fn loads(&mut self, x: &State) -> (JointVector, LinkLoads) {
        let (p, u) = (self.p, self.u);
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        // (The first RK4 stage is the state the last outputs were computed at: its poses are
        // still in the workspace.)
        forward_kinematics_if_changed(self.chain, self.ws, &q);
        let ws = &*self.ws;
        // SEBS band: tension F along the line waist -> foot, pulling the foot to the waist.
        let foot = ws
            .point_position(p.foot_link, &p.foot_anchor)
            .unwrap_or_default();
        let d = foot - p.waist;
        let len = d.norm();
        let ext = ((len - p.rest_length) / (p.full_length - p.rest_length)).clamp(0.0, 1.0);
        let force = x[I_SEBS] * ext;
        let band_vector = if len > 0.0 {
            d * (-force / len)
        } else {
            Vector3::zeros()
        };
        // EAPB: tension along thigh point -> shank point.
        let thigh = ws
            .point_position(p.thigh_link, &p.thigh_anchor)
            .unwrap_or_default();
        let shank = ws
            .point_position(p.shank_link, &p.shank_anchor)
            .unwrap_or_default();
        let e = shank - thigh;
        let el = e.norm();
        let eap_vector = if el > 0.0 {
            e * (-x[I_EAP] / el)
        } else {
            Vector3::zeros()
        };
        let mut loads = LinkLoads {
            forces: [
                LinkForce {
                    link: p.foot_link,
                    point: p.foot_anchor,
                    force: band_vector,
                },
                LinkForce {
                    link: p.shank_link,
                    point: p.shank_anchor,
                    force: eap_vector,
                },
                LinkForce {
                    link: p.thigh_link,
                    point: p.thigh_anchor,
                    force: -eap_vector,
                },
                LinkForce::default(),
            ],
            count: 3,
        };
        // External force.
        let mut ext_point = Vector3::zeros();
        if let Some(l) = u.f_ext_link {
            ext_point = ws.point_position(l, &u.f_ext_point).unwrap_or_default();
            loads.forces[3] = LinkForce {
                link: l,
                point: u.f_ext_point,
                force: u.f_ext,
            };
            loads.count = 4;
        }
        // Passive joints and walls.
        let passive = -p.stiffness.component_mul(&(q - p.q_relaxed)) - p.damping.component_mul(&qd);
        let mut wall = JointVector::zeros();
        if p.limits_enabled {
            for i in 0..N {
                wall[i] = self.walls[i].torque(q[i], qd[i]);
            }
        }
        // ALAS: torque across the ankle ab/adduction joint.
        let mut alas = JointVector::zeros();
        alas[p.alas_joint] = x[I_ALAS];
        self.parts = Parts {
            device: alas,
            passive,
            wall,
            ext: JointVector::zeros(),
            band_length: len,
            band_extension: ext,
            band_force: force,
            foot_point: foot,
            band_vector,
            thigh_point: thigh,
            shank_point: shank,
            eap_vector,
            ext_point,
        };
        (u.tau_human + alas + passive + wall, loads)
    }

    /// [`Rhs::loads`] with the link forces mapped to joint torques (`J^T f`, into
    /// `self.parts.device` and `self.parts.ext`); returns the total joint torque.
    fn torques(&mut self, x: &State) -> JointVector {
        let (tau, loads) = self.loads(x);
        let ws = &*self.ws;
        let mut bands = JointVector::zeros();
        for f in &loads.forces[..3] {
            point_force_to_joint_torques(self.chain, ws, f.link, &f.point, &f.force, &mut bands);
        }
        let mut ext = JointVector::zeros();
        if loads.count == 4 {
            let f = &loads.forces[3];
            point_force_to_joint_torques(self.chain, ws, f.link, &f.point, &f.force, &mut ext);
        }
        // `tau` holds ALAS already, as `parts.device` does.
        self.parts.device += bands;
        self.parts.ext = ext;
        tau + bands + ext
    }
}

impl OdeSystem<S> for Rhs<'_> {
    /// Solver 2's events, three per joint while its wall stands: `break_torque - |tau_wall|`
    /// (the wall breaks), `q - q_lower` and `q_upper - q` (contact begins or ends).
    fn event_count(&self) -> usize {
        if self.p.limits_enabled {
            3 * N
        } else {
            0
        }
    }

    fn events(&mut self, _t: f64, x: &State, g: &mut [f64; limb::MAX_EVENTS]) {
        for (i, w) in self.walls.iter().enumerate() {
            let (q, qd) = (x[i], x[N + i]);
            if w.is_broken() {
                (g[3 * i], g[3 * i + 1], g[3 * i + 2]) = (1.0, 1.0, 1.0);
            } else {
                g[3 * i] = w.break_torque - w.torque(q, qd).abs();
                g[3 * i + 1] = q - w.lower;
                g[3 * i + 2] = w.upper - q;
            }
        }
    }

    /// `qdd` by [`forward_dynamics_at_poses`] with the link forces entering the RNEA directly
    /// (the same as `M^-1 (tau_total - C qd - g)` with [`Rhs::torques`]; a unit test checks it).
    fn derivative(&mut self, _t: f64, x: &State, dx: &mut State) -> Result<(), &'static str> {
        let (tau, loads) = self.loads(x);
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        let qdd = forward_dynamics_at_poses(
            self.chain,
            self.ws,
            &qd,
            &tau,
            &loads.forces[..loads.count],
            &self.p.gravity,
        )
        .ok_or("mass matrix not positive-definite or accelerations not finite")?;
        dx.fixed_rows_mut::<N>(0).copy_from(&qd);
        dx.fixed_rows_mut::<N>(N).copy_from(&qdd);
        let (p, u) = (self.p, self.u);
        dx[I_SEBS] = p.sma.derivative_at(u.band_cmd, x[I_SEBS]);
        // The ALAS lag acts on the torque magnitude: heating while |tau| grows.
        dx[I_ALAS] = alas_rate(&p.alas, u.alas_cmd, x[I_ALAS]);
        dx[I_EAP] = p.eap.derivative_at(u.eapb_v, x[I_EAP]);
        Ok(())
    }
}

/// Rate of the ALAS torque: a first-order lag towards the saturated command whose time
/// constant is the heating one while the magnitude grows and the cooling one while it shrinks.
fn alas_rate(lag: &FirstOrderLag, cmd: f64, y: f64) -> f64 {
    let target = lag.target(cmd);
    // Mirror negative commands so that "rising" means "growing in magnitude".
    if target < 0.0 || (target == 0.0 && y < 0.0) {
        -lag.derivative_at(-target, -y)
    } else {
        lag.derivative_at(target, y)
    }
}

/// The Leg model: constant chain and parameters, workspace, state.
#[derive(Clone, Debug)]
pub struct Leg {
    vr: Vrs,
    chain: Chain<N>,
    ws: Workspace<N>,
    p: Params,
    x: State,
    walls: [JointWall; N],
    contact: [bool; N],
    inputs: Inputs,
}

impl Leg {
    /// The value references.
    pub fn vrs(&self) -> &Vrs {
        &self.vr
    }

    /// The chain built from the parameters.
    pub fn chain(&self) -> &Chain<N> {
        &self.chain
    }

    /// The continuous state `[q; qd; F_sma; tau_alas; F_eap]`.
    pub fn state(&self) -> &State {
        &self.x
    }

    fn build(v: &Values, vr: Vrs) -> Result<(Chain<N>, Params), String> {
        let re = &v.real;
        let specs = joint_specs(v, &vr);
        let chain = Chain::<N>::new(&specs).map_err(|e| chain_error(&e))?;
        let mut ws = Workspace::<N>::new();
        let q0 = jv(v, vr.q_start);
        let m = crba(&chain, &mut ws, &q0);
        let mut damping = JointVector::zeros();
        let mut walls = [JointWall::new(0.0, 0.0, 1.0, 0.0, 1.0).map_err(|e| e.to_string())?; N];
        for i in 0..N {
            let mii = m[(i, i)];
            damping[i] =
                limb::damping_from_ratio(re[vr.damping_ratio + i], re[vr.stiffness + i], mii)
                    .map_err(|e| format!("damping of joint {}: {e}", i + 1))?;
            let k = re[vr.wall_stiffness + i];
            let b = limb::wall_damping_critical(k, mii)
                .map_err(|e| format!("wall_stiffness[{}]: {e}", i + 1))?;
            walls[i] = JointWall::from_limits(&chain.all_limits()[i], k, b)
                .map_err(|e| format!("wall of joint {}: {e}", i + 1))?;
        }
        let link = |name: &str, vr: usize| -> Result<usize, String> {
            let l = v.integer[vr];
            if (1..=N as i32).contains(&l) {
                Ok(l as usize - 1)
            } else {
                Err(format!("{name}: {l} is outside the allowed range [1, {N}]"))
            }
        };
        let rest = re[vr.sebs_rest_length];
        let full = re[vr.sebs_full_length];
        if full <= rest {
            return Err(format!(
                "sebs.full_length: {full} must be greater than sebs.rest_length {rest}"
            ));
        }
        let sma = FirstOrderLag::new(
            re[vr.sebs_heating_time],
            re[vr.sebs_cooling_time],
            0.0,
            re[vr.sebs_max_force],
            0.0,
        )
        .map_err(|e| format!("sebs: {e}"))?;
        let amax = re[vr.alas_max_torque];
        let alas = FirstOrderLag::new(
            re[vr.alas_heating_time],
            re[vr.alas_cooling_time],
            -amax,
            amax,
            0.0,
        )
        .map_err(|e| format!("alas: {e}"))?;
        let eap = Eap::new(
            re[vr.eapb_gain],
            re[vr.eapb_time_constant],
            re[vr.eapb_max_voltage],
        )
        .map_err(|e| format!("eapb: {e}"))?;
        let p = Params {
            gravity: v3(v, vr.gravity),
            mass_com: core::array::from_fn(|i| (specs[i].inertia.mass, specs[i].inertia.com)),
            stiffness: jv(v, vr.stiffness),
            q_relaxed: jv(v, vr.q_relaxed),
            damping,
            limits_enabled: v.boolean[vr.limits_enabled],
            walls,
            max_step: re[vr.max_step],
            solver: if v.integer[vr.solver] == 2 {
                Solver::Dopri5(re[vr.solver_tolerance])
            } else {
                Solver::Rk4
            },
            waist: v3(v, vr.sebs_waist_anchor),
            foot_link: link("sebs.foot_link", vr.sebs_foot_link)?,
            foot_anchor: v3(v, vr.sebs_foot_anchor),
            rest_length: rest,
            full_length: full,
            sma,
            alas_joint: link("alas.joint", vr.alas_joint)?,
            alas,
            thigh_link: link("eapb.thigh_link", vr.eapb_thigh_link)?,
            thigh_anchor: v3(v, vr.eapb_thigh_anchor),
            shank_link: link("eapb.shank_link", vr.eapb_shank_link)?,
            shank_anchor: v3(v, vr.eapb_shank_anchor),
            eap,
        };
        Ok((chain, p))
    }

    fn read_inputs(&mut self, v: &Values) {
        let r = &self.vr;
        let l = v.integer[r.f_ext_link];
        self.inputs = Inputs {
            tau_human: jv(v, r.tau_human),
            band_cmd: v.real[r.band_force_command],
            alas_cmd: v.real[r.alas_command],
            eapb_v: v.real[r.eapb_voltage],
            f_ext_link: (1..=N as i32).contains(&l).then(|| l as usize - 1),
            f_ext: v3(v, r.f_ext),
            f_ext_point: v3(v, r.f_ext_point),
        };
    }

    /// Updates the walls at the current state: breaks, contact changes, with events.
    #[allow(clippy::needless_range_loop)] // indexes x, walls, contact and names together
    fn supervise(&mut self, ctx: &mut dyn Ctx) {
        if !self.p.limits_enabled {
            return;
        }
        for i in 0..N {
            let (q, qd) = (self.x[i], self.x[N + i]);
            let torque = self.walls[i].torque(q, qd);
            let out = self.walls[i].update(q, qd);
            if out.broke {
                ctx.event(&format!(
                    "joint {} ({}) broke: wall torque {:.3} N.m exceeds its break torque {:.3} N.m at q = {:.2} deg",
                    i + 1,
                    JOINT_NAMES[i],
                    torque,
                    self.walls[i].break_torque,
                    q.to_degrees()
                ));
            }
            if out.in_contact && !self.contact[i] {
                let side = if q > self.walls[i].upper {
                    "upper"
                } else {
                    "lower"
                };
                ctx.event(&format!(
                    "joint {} ({}) reached its {side} limit {:.2} deg",
                    i + 1,
                    JOINT_NAMES[i],
                    if side == "upper" {
                        self.walls[i].upper
                    } else {
                        self.walls[i].lower
                    }
                    .to_degrees()
                ));
            }
            self.contact[i] = out.in_contact;
        }
    }

    /// Solver 1 over `[t, t + h]`: `ceil(h / max_step)` equal RK4 steps (`rk4_step` refuses a
    /// non-finite result), the walls updated after each. On `Err` the caller restores the state.
    fn step_rk4(&mut self, t: f64, h: f64, ctx: &mut dyn Ctx) -> Result<(), StepError> {
        let n = (h / self.p.max_step - 1e-9).ceil().max(1.0);
        if n > 1e7 {
            return Err(StepError::Error(format!(
                "communication step {h} s needs {n} internal steps of max_step {} s (at most 1e7)",
                self.p.max_step
            )));
        }
        let n = n as usize;
        let dt = h / n as f64;
        for k in 0..n {
            let mut x = self.x;
            rk4_step(&mut self.rhs(), t + k as f64 * dt, &mut x, dt)
                .map_err(|e| StepError::Error(format!("integration failed: {e}")))?;
            self.x = x;
            self.supervise(ctx);
        }
        Ok(())
    }

    /// Solver 2 over `[t, t + h]`: Dormand–Prince 5(4) from a fresh step-size estimate (no
    /// hidden integrator state carries over between steps), stopping at every wall event to
    /// update the walls (breaks, contact messages) and going on. On `Err` the caller restores
    /// the state.
    fn step_adaptive(
        &mut self,
        t: f64,
        h: f64,
        rtol: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        let opts = Dopri5Options {
            rtol,
            atol: 0.01 * rtol,
            h_init: 0.0,
            h_max: self.p.max_step,
            h_min: 0.0,
            // At most 100 steps per max_step on average (a tenth of a percent of it), so an
            // absurdly stiff parameter set fails with a message instead of running for minutes.
            max_steps: (100.0 * (h / self.p.max_step).ceil()).min(1e7) as usize + 1000,
            event_tol: 1e-9,
        };
        let mut dp = Dopri5::new(opts).map_err(|e| StepError::Error(format!("solver 2: {e}")))?;
        let t_end = t + h;
        let (mut tt, mut x) = (t, self.x);
        for _ in 0..MAX_EVENTS_PER_STEP {
            let out = dp
                .integrate(&mut self.rhs(), &mut tt, &mut x, t_end)
                .map_err(|e| StepError::Error(format!("integration failed: {e}")))?;
            self.x = x;
            self.supervise(ctx);
            if out == Dopri5Outcome::Reached {
                return Ok(());
            }
        }
        Err(StepError::Error(format!(
            "solver 2 stopped at more than {MAX_EVENTS_PER_STEP} wall events in the step from {t} by {h}"
        )))
    }

    fn rhs(&mut self) -> Rhs<'_> {
        Rhs {
            chain: &self.chain,
            ws: &mut self.ws,
            p: &self.p,
            u: &self.inputs,
            walls: &self.walls,
            parts: Parts::default(),
        }
    }

    fn outputs(&mut self, v: &mut Values) {
        let x = self.x;
        let mut rhs = self.rhs();
        rhs.torques(&x);
        let parts = rhs.parts;
        let r = self.vr;
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        let re = &mut v.real;
        for i in 0..N {
            re[r.q + i] = q[i];
            re[r.qd + i] = qd[i];
            re[r.tau_device + i] = parts.device[i];
            re[r.tau_passive + i] = parts.passive[i];
            re[r.tau_wall + i] = parts.wall[i];
            re[r.tau_ext + i] = parts.ext[i];
            re[r.damping + i] = self.p.damping[i];
            let jp = self.ws.joint_pose(i).unwrap_or(limb::Pose::identity());
            let lp = self.ws.link_pose(i).unwrap_or(limb::Pose::identity());
            for k in 0..3 {
                re[r.origin + 3 * i + k] = jp.translation[k];
            }
            let quat = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                lp.rotation,
            ));
            re[r.orientation + 4 * i] = quat.w;
            re[r.orientation + 4 * i + 1] = quat.i;
            re[r.orientation + 4 * i + 2] = quat.j;
            re[r.orientation + 4 * i + 3] = quat.k;
        }
        re[r.band_length] = parts.band_length;
        re[r.band_extension] = parts.band_extension;
        re[r.band_force] = parts.band_force;
        re[r.sma_force] = x[I_SEBS];
        re[r.alas_torque] = x[I_ALAS];
        re[r.eapb_force] = x[I_EAP];
        for k in 0..3 {
            re[r.sebs_waist + k] = self.p.waist[k];
            re[r.sebs_foot + k] = parts.foot_point[k];
            re[r.sebs_force_vector + k] = parts.band_vector[k];
            re[r.eapb_thigh + k] = parts.thigh_point[k];
            re[r.eapb_shank + k] = parts.shank_point[k];
            re[r.eapb_force_vector + k] = parts.eap_vector[k];
            re[r.f_ext_position + k] = parts.ext_point[k];
        }

        let (e_kin, e_pot) = self.energies_at_poses();
        v.real[r.e_kin] = e_kin;
        v.real[r.e_pot] = e_pot;
        for i in 0..N {
            v.boolean[r.limit_active + i] = self.contact[i];
            v.boolean[r.broken + i] = self.walls[i].is_broken();
        }
    }

    /// Kinetic and potential energy `(E_kin, E_pot)` at the current state (J); `E_pot` is
    /// gravity (zero at the hip origin) plus the joint springs plus the unbroken walls' springs.
    pub fn energies(&mut self) -> (f64, f64) {
        let q: JointVector = self.x.fixed_rows::<N>(0).into_owned();
        forward_kinematics(&self.chain, &mut self.ws, &q);
        self.energies_at_poses()
    }

    /// [`Leg::energies`] using the link poses already in the workspace (those of the current
    /// `q`): `E_pot` gravity part `-sum_i m_i g . c_i` with `c_i` the centre of mass in the
    /// hip frame.
    fn energies_at_poses(&mut self) -> (f64, f64) {
        let q: JointVector = self.x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = self.x.fixed_rows::<N>(N).into_owned();
        let mut e = 0.0;
        for (i, (m, com)) in self.p.mass_com.iter().enumerate() {
            if let Some(c) = self.ws.point_position(i, com) {
                e -= m * self.p.gravity.dot(&c);
            }
        }
        // (kinetic_energy_at_poses writes only velocity scratch, not the poses used above.)
        let k = kinetic_energy_at_poses(&self.chain, &mut self.ws, &qd);
        for i in 0..N {
            e += 0.5 * self.p.stiffness[i] * (q[i] - self.p.q_relaxed[i]).powi(2);
            if self.p.limits_enabled && !self.walls[i].is_broken() {
                e += 0.5 * self.walls[i].stiffness * self.walls[i].penetration(q[i]).powi(2);
            }
        }
        (k, e)
    }
}

impl Model for Leg {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Leg",
        model_identifier: "Leg",
        description: "STAMAS astronaut leg (8 joints, Table I/II of the paper) with passive \
            joints, breakable range-of-motion walls and the leg exercise device: elastic bands \
            with SMA actuators (SEBS), ankle lateral actuation (ALAS) and electroactive polymer \
            bands (EAPB)",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("leg.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/leg.toml");
    const EQUATIONS_HTML: &'static str = include_str!("equations.html");

    fn declare(t: &mut Table) {
        layout(t);
    }

    fn new(v: &Values) -> Result<Self, String> {
        let mut t = Table::new();
        let vr = layout(&mut t);
        let (chain, p) = Leg::build(v, vr)?;
        let walls = p.walls;
        let mut leg = Leg {
            vr,
            chain,
            ws: Workspace::new(),
            p,
            x: State::zeros(),
            walls,
            contact: [false; N],
            inputs: Inputs::default(),
        };
        leg.reset_state(v);
        Ok(leg)
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        let (chain, p) = Leg::build(v, self.vr)?;
        self.chain = chain;
        self.p = p;
        self.reset_state(v);
        self.read_inputs(v);
        self.supervise(ctx);
        self.outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        self.read_inputs(v);
        if h > 0.0 {
            // Either integrator leaves the state where it was at `t` if it fails.
            let saved = (self.x, self.walls, self.contact);
            let res = match self.p.solver {
                Solver::Rk4 => self.step_rk4(t, h, ctx),
                Solver::Dopri5(rtol) => self.step_adaptive(t, h, rtol, ctx),
            };
            if let Err(e) = res {
                (self.x, self.walls, self.contact) = saved;
                return Err(e);
            }
        }
        self.outputs(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(self.x.as_slice());
        let broken: [bool; N] = core::array::from_fn(|i| self.walls[i].is_broken());
        w.bools(&broken);
        w.bools(&self.contact);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut x = [0.0; S];
        r.f64s_into(&mut x)?;
        if let Some(bad) = x.iter().position(|c| !c.is_finite()) {
            return Err(format!(
                "state corrupt: state component {bad} is not finite"
            ));
        }
        let mut broken = [false; N];
        r.bools_into(&mut broken)?;
        let mut contact = [false; N];
        r.bools_into(&mut contact)?;
        self.x = State::from_column_slice(&x);
        for (w, b) in self.walls.iter_mut().zip(broken) {
            w.set_broken(b);
        }
        self.contact = contact;
        Ok(())
    }
}

impl Leg {
    fn reset_state(&mut self, v: &Values) {
        let r = self.vr;
        let mut x = State::zeros();
        x.fixed_rows_mut::<N>(0).copy_from(&jv(v, r.q_start));
        x.fixed_rows_mut::<N>(N).copy_from(&jv(v, r.qd_start));
        self.x = x;
        self.walls = self.p.walls;
        self.contact = [false; N];
    }
}

#[cfg(test)]
mod tests;
fmi2::export_fmi2!(Leg);
