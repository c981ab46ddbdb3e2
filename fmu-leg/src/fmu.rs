//! The FMI face of the leg: the variable table ([`layout`], [`Vrs`]), reading the parameters
//! and inputs out of [`Values`] into the physics of [`crate::model`], writing the outputs
//! back, and the [`fmi_core::Model`] impl.

use crate::devices::{Alas, Contact, Eapb, Interface, Sebs, SmaModel};
use crate::model::{
    Inputs, JointVector, LegModel, LegParams, Solver, State, StepStop, I_ALAS, I_EAP, I_SEBS,
    JOINT_NAMES, N, NU, NY, S,
};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepEnd, StepError, Table,
    Values,
};
use limb::{
    Chain, ChainError, DhRow, JointLimits, JointSpec, LinkInertia, SmaHistory, SmaWire, SmaWireSpec,
};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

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
    pub sebs_thigh_guide: usize,
    pub sebs_shank_guide: usize,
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
    pub eapb_stiffness: usize,
    pub eapb_rest_length: usize,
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
    pub tau_wall_elastic: usize,
    pub tau_ext: usize,
    pub damping: usize,
    pub band_length: usize,
    pub band_extension: usize,
    pub band_force: usize,
    pub sma_force: usize,
    pub alas_torque: usize,
    pub eapb_force: usize,
    pub eapb_electrostatic_force: usize,
    pub origin: usize,
    pub orientation: usize,
    pub sebs_waist: usize,
    pub sebs_foot: usize,
    pub sebs_thigh: usize,
    pub sebs_shank: usize,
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
    // SEBS SMA wire model (Real parameters and outputs, then the Integer `sebs.model`).
    pub sebs_wire_diameter: usize,
    pub sebs_density: usize,
    pub sebs_specific_heat: usize,
    pub sebs_latent_heat: usize,
    pub sebs_resistivity: usize,
    pub sebs_heat_transfer: usize,
    pub sebs_ambient_temperature: usize,
    pub sebs_martensite_finish: usize,
    pub sebs_martensite_start: usize,
    pub sebs_austenite_start: usize,
    pub sebs_austenite_finish: usize,
    pub sebs_max_current: usize,
    pub sebs_force_band: usize,
    pub sma_temperature: usize,
    pub sma_martensite_fraction: usize,
    pub sma_heating_power: usize,
    pub sebs_model: usize,
    // Model Exchange (Real locals): the state derivatives not already variables, and the SEBS
    // actuator state.
    pub der_qd: usize,
    pub sebs_actuator_state: usize,
    pub der_sebs_actuator_state: usize,
    pub der_alas_torque: usize,
    pub der_eapb_electrostatic_force: usize,
    // Joint armatures and the broken joints (declared after everything above).
    pub armature: usize,
    pub end_stop_lower: usize,
    pub end_stop_upper: usize,
    pub broken_damping: usize,
    pub break_time: usize,
    pub terminate_on_break: usize,
    // The forces between device and limb (declared after the joints' block).
    pub alas_lever_arm: usize,
    pub sebs_waist_anchor_force: usize,
    pub sebs_waist_anchor_force_magnitude: usize,
    pub sebs_thigh_guide_force: usize,
    pub sebs_thigh_guide_force_magnitude: usize,
    pub sebs_shank_guide_force: usize,
    pub sebs_shank_guide_force_magnitude: usize,
    pub sebs_foot_anchor_force: usize,
    pub sebs_foot_anchor_force_magnitude: usize,
    pub eapb_thigh_anchor_force: usize,
    pub eapb_thigh_anchor_force_magnitude: usize,
    pub eapb_shank_anchor_force: usize,
    pub eapb_shank_anchor_force_magnitude: usize,
    pub alas_shank_cuff: usize,
    pub alas_shank_cuff_force: usize,
    pub alas_shank_cuff_force_magnitude: usize,
    pub alas_foot_cuff: usize,
    pub alas_foot_cuff_force: usize,
    pub alas_foot_cuff_force_magnitude: usize,
    // The parameter set (Integer store, declared last).
    pub parameter_set: usize,
    // The body and what scaling = from_body derives from it (declared after parameter_set:
    // crate::body::layout).
    pub body_height: usize,
    pub body_mass: usize,
    pub scaling: usize,
    pub derived_dh_a: usize,
    pub derived_mass: usize,
    pub derived_com: usize,
    pub derived_inertia: usize,
    pub derived_sebs_waist_anchor: usize,
    pub derived_sebs_thigh_guide: usize,
    pub derived_sebs_shank_guide: usize,
    pub derived_sebs_foot_anchor: usize,
    pub derived_sebs_rest_length: usize,
    pub derived_sebs_full_length: usize,
    pub derived_eapb_thigh_anchor: usize,
    pub derived_eapb_shank_anchor: usize,
    pub derived_eapb_rest_length: usize,
    pub derived_alas_lever_arm: usize,
}

const XYZ: [&str; 3] = ["x", "y", "z"];

/// The items of the `solver` parameter (Enumeration `Solver`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverItem {
    /// Classical RK4 on a fixed grid of `max_step`.
    Rk4 = 1,
    /// Adaptive Dormand-Prince 5(4) with located wall contacts and breaks.
    DormandPrince = 2,
}

/// Declares the Enumeration types: `Solver`, `LegJoint` (joints 1..8), `LegLink` (links
/// 1..8, link i moved by joint i) and `ForceLink` (`none` = 0 or a link).
fn enumeration_types(t: &mut Table) {
    t.enumeration_type_values(
        "Solver",
        &[
            (
                "rk4",
                SolverItem::Rk4 as i32,
                "Classical RK4 on a fixed grid of max_step (constant cost, for real time)",
            ),
            (
                "dormand_prince",
                SolverItem::DormandPrince as i32,
                "Adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located \
                 wall contacts and breaks (robust when broken joints let the leg reach stiff poses)",
            ),
        ],
    );
    let joint: Vec<String> = (1..=N)
        .map(|i| format!("Joint {i} ({}, Table I order)", JOINT_NAMES[i - 1]))
        .collect();
    let link_names: Vec<String> = (1..=N).map(|i| format!("link{i}")).collect();
    let link: Vec<String> = (1..=N)
        .map(|i| format!("Link {i}, moved by joint {i} ({})", JOINT_NAMES[i - 1]))
        .collect();
    let joints: Vec<(&str, i32, &str)> = (0..N)
        .map(|i| (JOINT_NAMES[i], i as i32 + 1, joint[i].as_str()))
        .collect();
    let links: Vec<(&str, i32, &str)> = (0..N)
        .map(|i| (link_names[i].as_str(), i as i32 + 1, link[i].as_str()))
        .collect();
    t.enumeration_type_values("LegJoint", &joints);
    t.enumeration_type_values("LegLink", &links);
    let mut force_links = vec![("none", 0, "No external force")];
    force_links.extend(links.iter().copied());
    t.enumeration_type_values("ForceLink", &force_links);
}

/// Lower ends of the joints' ranges of motion (rad), Table I order: Table II of the paper
/// (hip abduction 30, external rotation 45, extension 20; knee flexion 140; ankle adduction
/// 10, plantarflexion 35; ankle rotation 10 widened to 20 externally for the relaxed pose's
/// -18 deg; toes 30, a placeholder), in the model's joint coordinates. The shipped walls
/// `q_lower` are these (a test checks resources/leg.toml), and a start or relaxed angle must lie
/// within them.
pub const RANGE_OF_MOTION_LOWER: [f64; N] =
    deg([-30.0, -45.0, -20.0, -140.0, -10.0, -35.0, -20.0, -30.0]);
/// Upper ends of the joints' ranges of motion (rad), Table I order: Table II of the paper (hip
/// adduction 45, internal rotation 35, flexion 120; knee extension 2; ankle abduction 15,
/// dorsiflexion 20, rotation 10; toes 30, a placeholder). The shipped walls `q_upper`.
pub const RANGE_OF_MOTION_UPPER: [f64; N] = deg([45.0, 35.0, 120.0, 2.0, 15.0, 20.0, 10.0, 30.0]);

/// Degrees to radians, element by element (as `f64::to_radians`).
const fn deg(d: [f64; N]) -> [f64; N] {
    let mut r = [0.0; N];
    let mut i = 0;
    while i < N {
        r[i] = d[i].to_radians();
        i += 1;
    }
    r
}

/// Declares every variable and returns their value references (what [`Model::declare`]
/// does).
pub fn layout(t: &mut Table) -> Vrs {
    enumeration_types(t);
    let jn = |i: usize| JOINT_NAMES[i - 1];
    let par = || Decl::parameter();
    // A start or relaxed angle lies within the joint's range of motion (Table II); the walls
    // and DH angles anywhere on the circle; lengths within 1 m (a leg link: Table I's longest
    // is 0.393 m).
    let rom = |i: usize| (RANGE_OF_MOTION_LOWER[i - 1], RANGE_OF_MOTION_UPPER[i - 1]);
    const LINK: f64 = 1.0;
    use std::f64::consts::PI;
    let mut r = Vrs {
        dh_alpha: t.real_array_vr("dh_alpha", N, |i| {
            par().typ("Angle").range(-PI, PI).desc(format!(
                "Table I modified-DH twist alpha_(i-1) before joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        dh_a: t.real_array_vr("dh_a", N, |i| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Table I modified-DH length a_(i-1) before joint {i} ({}); at most 1 m (Table I's longest is 0.393 m)",
                jn(i)
            ))
        }) as usize,
        dh_theta: t.real_array_vr("dh_theta", N, |i| {
            par().typ("Angle").range(-PI, PI).desc(format!(
                "Table I modified-DH angle offset theta of joint {i} ({})",
                jn(i)
            ))
        }) as usize,
        dh_d: t.real_array_vr("dh_d", N, |i| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Table I modified-DH offset d of joint {i} ({}); at most 1 m",
                jn(i)
            ))
        }) as usize,
        mass: t.real_array_vr("mass", N, |i| {
            par()
                .typ("Mass")
                .range(0.0, 50.0)
                .desc(format!(
                    "Mass of link {i} (moved by joint {i}, {}); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II's thigh: 10.34 kg)",
                    jn(i)
                ))
        }) as usize,
        com: t.real_matrix_vr("com", N, 3, |i, k| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Centre of gravity of link {i}, {} in the link frame; at most 1 m (Table II's farthest: 0.1815 m)",
                XYZ[k - 1]
            ))
        }) as usize,
        inertia: t.real_matrix_vr("inertia", N, 3, |i, k| {
            par().typ("Inertia").range(0.0, 5.0).desc(format!(
                "Principal moment of inertia of link {i} about its centre of gravity, link-frame {} axis; at most 5 kg.m2 (Table II's largest: 0.178 kg.m2)",
                XYZ[k - 1]
            ))
        }) as usize,
        gravity: t.real_array_vr("gravity", 3, |k| {
            par()
                .typ("Acceleration")
                .range(-100.0, 100.0)
                .desc(format!("Gravity, {} in the hip base frame", XYZ[k - 1]))
        }) as usize,
        stiffness: t.real_array_vr("stiffness", N, |i| {
            par()
                .typ("RotationalStiffness")
                .range(0.0, 1e5)
                .desc(format!("Passive stiffness of joint {i} ({})", jn(i)))
        }) as usize,
        damping_ratio: t.real_array_vr("damping_ratio", N, |i| {
            par().unit("1").range(0.0, 10.0).desc(format!(
                "Passive damping of joint {i} as a fraction of critical, 2 sqrt(k M_ii)"
            ))
        }) as usize,
        q_relaxed: t.real_array_vr("q_relaxed", N, |i| {
            par()
                .typ("Angle")
                .range(rom(i).0, rom(i).1)
                .desc(format!("Relaxed pose: rest angle of joint {i}'s passive spring, within its range of motion (Table II)"))
        }) as usize,
        q_start: t.real_array_vr("q_start", N, |i| {
            par()
                .typ("Angle")
                .range(rom(i).0, rom(i).1)
                .desc(format!("Initial angle of joint {i} ({}), within its range of motion (Table II)", jn(i)))
        }) as usize,
        qd_start: t.real_array_vr("qd_start", N, |i| {
            par()
                .typ("AngularVelocity")
                .range(-1000.0, 1000.0)
                .desc(format!("Initial velocity of joint {i} ({})", jn(i)))
        }) as usize,
        q_lower: t.real_array_vr("q_lower", N, |i| {
            par()
                .typ("Angle")
                .range(-PI, PI)
                .desc(format!("Lower range-of-motion limit of joint {i} (wall)"))
        }) as usize,
        q_upper: t.real_array_vr("q_upper", N, |i| {
            par()
                .typ("Angle")
                .range(-PI, PI)
                .desc(format!("Upper range-of-motion limit of joint {i} (wall)"))
        }) as usize,
        wall_stiffness: t.real_array_vr("wall_stiffness", N, |i| {
            par()
                .typ("RotationalStiffness")
                .range(1e-6, 1e7)
                .desc(format!("Stiffness of joint {i}'s limit walls"))
        }) as usize,
        break_torque: t.real_array_vr("break_torque", N, |i| {
            par().typ("Torque").range(1e-6, 1e6).desc(format!(
                "Maximum torque of joint {i}: its wall breaks above it"
            ))
        }) as usize,
        max_step: t.real_vr(
            "max_step",
            par()
                .typ("Time")
                .range(1e-6, 0.1)
                .desc("Largest internal step: solver 1 splits a communication step into equal RK4 steps of at most this; solver 2 never steps further"),
        ) as usize,
        solver: t.enumeration_vr(
            "solver",
            "Solver",
            par().desc(
                "Integrator inside doStep: rk4 (1), classical RK4 on a fixed grid of max_step (constant cost, for real time); \
                 dormand_prince (2), adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks \
                 (robust when broken joints let the leg reach stiff poses)",
            ),
        ) as usize,
        solver_tolerance: t.real_vr(
            "solver_tolerance",
            par().range(1e-12, 1e-3).desc(
                "Relative error tolerance of solver 2 per step; the absolute tolerance is 1 % of it (in rad, rad/s, N, N.m)",
            ),
        ) as usize,
        sebs_waist_anchor: t.real_array_vr("sebs.waist_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's waist anchor, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_foot_anchor: t.real_array_vr("sebs.foot_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's foot anchor, {} in the frame of link sebs.foot_link",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_thigh_guide: t.real_array_vr("sebs.thigh_guide", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's guide behind the knee on the thigh, {} in the frame of link 3",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_shank_guide: t.real_array_vr("sebs.shank_guide", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's guide behind the knee on the shank, {} in the frame of link 4",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_rest_length: t.real_vr(
            "sebs.rest_length",
            par()
                .typ("Length")
                .range(0.0, 5.0)
                .desc("Elastic band path length waist - guides - foot below which the band is slack"),
        ) as usize,
        sebs_full_length: t.real_vr(
            "sebs.full_length",
            par()
                .typ("Length")
                .range(1e-3, 5.0)
                .desc("Elastic band path length at full leg extension (commanded force reached)"),
        ) as usize,
        sebs_heating_time: t.real_vr(
            "sebs.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA lag time constant while the band force rises (heating; sebs.model 1)"),
        ) as usize,
        sebs_cooling_time: t.real_vr(
            "sebs.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA lag time constant while the band force falls (cooling; sebs.model 1)"),
        ) as usize,
        sebs_max_force: t.real_vr(
            "sebs.max_force",
            par()
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Largest band force the SMA actuators produce (sebs.model 2: the force of fully austenitic wires)"),
        ) as usize,
        alas_heating_time: t.real_vr(
            "alas.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque magnitude rises (heating)"),
        ) as usize,
        alas_cooling_time: t.real_vr(
            "alas.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque falls (cooling)"),
        ) as usize,
        alas_max_torque: t.real_vr(
            "alas.max_torque",
            par()
                .typ("Torque")
                .range(0.0, 1e4)
                .desc("Largest ALAS torque magnitude"),
        ) as usize,
        eapb_thigh_anchor: t.real_array_vr("eapb.thigh_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's proximal anchor, {} in the frame of link eapb.thigh_link",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_shank_anchor: t.real_array_vr("eapb.shank_anchor", 3, |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's distal anchor, {} in the frame of link eapb.shank_link",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_stiffness: t.real_vr(
            "eapb.stiffness",
            par()
                .unit("N/m")
                .range(0.0, 1e6)
                .desc("Stiffness of the dielectric-elastomer band: tension k (L - rest_length) at 0 V"),
        ) as usize,
        eapb_rest_length: t.real_vr(
            "eapb.rest_length",
            par()
                .typ("Length")
                .range(0.0, 5.0)
                .desc("Rest length of the dielectric-elastomer band (slack below it at 0 V)"),
        ) as usize,
        eapb_gain: t.real_vr(
            "eapb.gain",
            par().unit("N/V2").range(1e-15, 1.0).desc(
                "Electrostatic (Maxwell) force per squared voltage, F_M = gain V^2 = n eps0 eps_r w V^2 / z; \
                 it lowers the band's tension",
            ),
        ) as usize,
        eapb_time_constant: t.real_vr(
            "eapb.time_constant",
            par()
                .typ("Time")
                .range(1e-5, 100.0)
                .desc("Time constant of the electrostatic force's first-order lag"),
        ) as usize,
        eapb_max_voltage: t.real_vr(
            "eapb.max_voltage",
            par()
                .typ("Voltage")
                .range(1e-3, 1e6)
                .desc("EAP voltage saturation"),
        ) as usize,
        tau_human: t.real_array_vr("tau_human", N, |i| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc(format!("Human torque at joint {i} ({})", jn(i)))
        }) as usize,
        band_force_command: t.real_vr(
            "band_force_command",
            Decl::input(0.0)
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Commanded elastic-band force (from the CCU)"),
        ) as usize,
        alas_command: t.real_vr(
            "alas_command",
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc("Commanded ALAS torque on the ankle ab/adduction"),
        ) as usize,
        eapb_voltage: t.real_vr(
            "eapb_voltage",
            Decl::input(0.0)
                .typ("Voltage")
                .range(-1e6, 1e6)
                .desc("EAP band voltage"),
        ) as usize,
        f_ext: t.real_array_vr("f_ext", 3, |k| {
            Decl::input(0.0).typ("Force").range(-1e5, 1e5).desc(format!(
                "External force on link f_ext_link, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        f_ext_point: t.real_array_vr("f_ext_point", 3, |k| {
            Decl::input(0.0).typ("Position").range(-2.0, 2.0).desc(format!(
                "Attack point of the external force, {} in the frame of link f_ext_link",
                XYZ[k - 1]
            ))
        }) as usize,
        q: t.real_array_vr("q", N, |i| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Angle of joint {i} ({})", jn(i)))
        }) as usize,
        qd: t.real_array_vr("qd", N, |i| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Velocity of joint {i} ({})", jn(i)))
        }) as usize,
        tau_device: t.real_array_vr("tau_device", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Device torque (SEBS + ALAS + EAPB) at joint {i}"))
        }) as usize,
        tau_passive: t.real_array_vr("tau_passive", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Passive spring-damper torque at joint {i}"))
        }) as usize,
        tau_wall: t.real_array_vr("tau_wall", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Limit-wall torque at joint {i}"))
        }) as usize,
        tau_wall_elastic: t.real_array_vr("tau_wall_elastic", N, |i| {
            Decl::output().typ("Torque").desc(format!(
                "Elastic part -K x of the limit-wall torque at joint {i}: the wall breaks when its magnitude exceeds break_torque[{i}]"
            ))
        }) as usize,
        tau_ext: t.real_array_vr("tau_ext", N, |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Torque of the external force at joint {i}"))
        }) as usize,
        damping: t.real_array_vr("damping", N, |i| {
            Decl::calculated_parameter().typ("RotationalDamping").desc(format!(
                "Passive damping of joint {i}, damping_ratio[{i}] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization"
            ))
        }) as usize,
        band_length: t.real_vr(
            "band_length",
            Decl::output()
                .typ("Length")
                .desc("Elastic band length, waist anchor to foot anchor"),
        ) as usize,
        band_extension: t.real_vr(
            "band_extension",
            Decl::output().unit("1").desc(
                "Band extension (L - rest_length) / (full_length - rest_length), in [0, 1]",
            ),
        ) as usize,
        band_force: t.real_vr(
            "band_force",
            Decl::output()
                .typ("Force")
                .desc("Elastic band tension force"),
        ) as usize,
        sma_force: t.real_vr(
            "sma_force",
            Decl::output()
                .typ("Force")
                .desc("SMA actuator force of the band: the band force at full extension"),
        ) as usize,
        alas_torque: t.real_vr(
            "alas_torque",
            Decl::output()
                .typ("Torque")
                .desc("ALAS SMA actuator state: torque on the ankle ab/adduction"),
        ) as usize,
        eapb_force: t.real_vr(
            "eapb_force",
            Decl::output().typ("Force").desc(
                "Tension of the EAP band, max(0, stiffness (L - rest_length) - eapb_electrostatic_force)",
            ),
        ) as usize,
        eapb_electrostatic_force: t.real_vr(
            "eapb_electrostatic_force",
            Decl::output().typ("Force").desc(
                "EAP actuator state: electrostatic (Maxwell) force by which the voltage lowers the band's tension",
            ),
        ) as usize,
        origin: t.real_matrix_vr("origin", N, 3, |i, k| {
            Decl::output().typ("Position").desc(format!(
                "Origin of joint frame {i}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        orientation: t.real_matrix_vr("orientation", N, 4, |i, k| {
            Decl::output().unit("1").desc(format!(
                "Orientation of link frame {i} in the hip base frame, unit quaternion {}",
                ["w", "x", "y", "z"][k - 1]
            ))
        }) as usize,
        sebs_waist: t.real_array_vr("sebs_waist", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band waist attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_foot: t.real_array_vr("sebs_foot", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band foot attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_thigh: t.real_array_vr("sebs_thigh", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band's thigh guide, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_shank: t.real_array_vr("sebs_shank", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band's shank guide, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        sebs_force_vector: t.real_array_vr("sebs_force_vector", 3, |k| {
            Decl::output().typ("Force").desc(format!(
                "Band force on the foot attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_thigh: t.real_array_vr("eapb_thigh", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band proximal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_shank: t.real_array_vr("eapb_shank", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band distal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        eapb_force_vector: t.real_array_vr("eapb_force_vector", 3, |k| {
            Decl::output().typ("Force").desc(format!(
                "EAP band force on the distal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        f_ext_position: t.real_array_vr("f_ext_position", 3, |k| {
            Decl::output().typ("Position").desc(format!(
                "Attack point of the external force, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize,
        e_kin: t.real_vr(
            "E_kin",
            Decl::output()
                .typ("Energy")
                .desc("Kinetic energy of the leg, 1/2 qd^T M(q) qd"),
        ) as usize,
        e_pot: t.real_vr(
            "E_pot",
            Decl::output().typ("Energy").desc(
                "Potential energy: gravity (zero at the hip) + joint springs + wall springs + the EAP band's elastic energy",
            ),
        ) as usize,
        ..Vrs::default()
    };
    r.sebs_foot_link = t.enumeration_vr(
        "sebs.foot_link",
        "LegLink",
        par().desc("Link carrying the band's foot anchor; distal of the shank (links 5 to 8)"),
    ) as usize;
    r.alas_joint = t.enumeration_vr(
        "alas.joint",
        "LegJoint",
        par().desc("Joint the ALAS torque acts on (ankle ab/adduction)"),
    ) as usize;
    r.eapb_thigh_link = t.enumeration_vr(
        "eapb.thigh_link",
        "LegLink",
        par().desc("Link carrying the EAP band's proximal anchor"),
    ) as usize;
    r.eapb_shank_link = t.enumeration_vr(
        "eapb.shank_link",
        "LegLink",
        par().desc("Link carrying the EAP band's distal anchor"),
    ) as usize;
    r.f_ext_link = t.enumeration_vr(
        "f_ext_link",
        "ForceLink",
        Decl::discrete_input()
            .start(0)
            .desc("Link the external force acts on; none (0): no external force"),
    ) as usize;
    r.limits_enabled = t.boolean_vr(
        "limits_enabled",
        par().desc("Range-of-motion walls active (false: no walls, nothing breaks)"),
    ) as usize;
    r.limit_active = t.boolean_array_vr("limit_active", N, |i| {
        Decl::discrete_output().desc(format!(
            "Joint {i} ({}) is beyond a range-of-motion limit, against its wall",
            jn(i)
        ))
    }) as usize;
    r.broken = t.boolean_array_vr("broken", N, |i| {
        Decl::discrete_output().desc(format!(
            "Joint {i} ({}) is broken (its wall gave way)",
            jn(i)
        ))
    }) as usize;
    sma_layout(t, &mut r);
    exchange_layout(t, &mut r);
    joint_layout(t, &mut r);
    interface_layout(t, &mut r);
    r.parameter_set = parameter_set_layout(t);
    crate::body::layout(t, &mut r);
    r
}

/// The joints' armatures and what holds a broken joint (declared after the Model Exchange
/// variables, so that every value reference before them stays what it was).
fn joint_layout(t: &mut Table, r: &mut Vrs) {
    use std::f64::consts::PI;
    let jn = |i: usize| JOINT_NAMES[i - 1];
    r.armature = t.real_array_vr("armature", N, |i| {
        Decl::parameter().typ("Inertia").range(0.0, 1.0).desc(format!(
            "Armature of joint {i} ({}): inertia added to its own diagonal entry M_ii of the mass matrix \
             (as MuJoCo's joint armature); it keeps M positive-definite where the hip's or the ankle's axes \
             line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on \
             knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2",
            JOINT_NAMES[i - 1]
        ))
    }) as usize;
    r.end_stop_lower = t.real_array_vr("end_stop_lower", N, |i| {
        Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
            "Lower end stop of joint {i} ({}) once its wall has broken (bone on bone beyond the torn \
             structures; the wall's stiffness and damping, unbreakable); <= q_lower[{i}]. A placeholder: \
             the range of motion widened by 20 deg",
            jn(i)
        ))
    }) as usize;
    r.end_stop_upper = t.real_array_vr("end_stop_upper", N, |i| {
        Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
            "Upper end stop of joint {i} ({}) once its wall has broken; >= q_upper[{i}]. A placeholder: \
             the range of motion widened by 20 deg",
            jn(i)
        ))
    }) as usize;
    r.broken_damping = t.real_array_vr("broken_damping", N, |i| {
        Decl::parameter()
            .typ("RotationalDamping")
            .range(0.0, 1e4)
            .desc(format!(
            "Residual damping of joint {i} ({}) once its wall has broken (the torn structures), \
             tau = -broken_damping qd; a placeholder",
            jn(i)
        ))
    }) as usize;
    r.break_time = t.real_array_vr("break_time", N, |i| {
        Decl::output().typ("Time").desc(format!(
            "When joint {i} ({}) broke; 0 while broken[{i}] is false",
            jn(i)
        ))
    }) as usize;
    r.terminate_on_break = t.boolean_vr(
        "terminate_on_break",
        Decl::parameter().desc(
            "End the simulation at the first break: the step ends there with the outputs at the \
             break and asks the master to stop (FMI 2.0 Co-Simulation: fmi2Discard with \
             fmi2Terminated = true; FMI 3.0: terminateSimulation; Model Exchange: the event update's \
             terminateSimulation). false: a broken joint goes on, held by its end stops",
        ),
    ) as usize;
}

/// The forces between the device and the leg ([`crate::devices::Interface`]): the ALAS
/// cuffs' lever arm, and per place where the device acts on the leg the force on the limb
/// (hip base frame) and its magnitude, with the ALAS cuffs' pads (the other places' points are
/// the outputs `sebs_waist`, `sebs_thigh`, `sebs_shank`, `sebs_foot`, `eapb_thigh`,
/// `eapb_shank`). Declared after the joints' block (Real store), so that every value
/// reference before them stays what it was.
fn interface_layout(t: &mut Table, r: &mut Vrs) {
    r.alas_lever_arm = t.real_vr(
        "alas.lever_arm",
        Decl::parameter().typ("Length").range(0.01, 0.5).desc(
            "Lever arm of each of the two ALAS cuffs: the distance between the two pads by \
             which a cuff carries the ALAS torque onto its segment as a couple (pad force \
             |alas_torque| / alas.lever_arm). A placeholder: 0.1 m, plausible 0.05..0.15 m",
        ),
    ) as usize;
    let mut place = |name: &str, what: &str| -> (usize, usize) {
        let force = t.real_array_vr(&format!("{name}_force"), 3, |k| {
            Decl::output().typ("Force").desc(format!(
                "Force of the leg device on the leg at {what}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize;
        let magnitude = t.real_vr(
            format!("{name}_force_magnitude"),
            Decl::output().typ("Force").desc(format!(
                "Magnitude of the leg device's force on the leg at {what}"
            )),
        ) as usize;
        (force, magnitude)
    };
    (
        r.sebs_waist_anchor_force,
        r.sebs_waist_anchor_force_magnitude,
    ) = place(
        "sebs_waist_anchor",
        "the elastic band's waist anchor (on the pelvis; point sebs_waist)",
    );
    (r.sebs_thigh_guide_force, r.sebs_thigh_guide_force_magnitude) = place(
        "sebs_thigh_guide",
        "the elastic band's thigh guide (the band on either side; point sebs_thigh)",
    );
    (r.sebs_shank_guide_force, r.sebs_shank_guide_force_magnitude) = place(
        "sebs_shank_guide",
        "the elastic band's shank guide (the band on either side; point sebs_shank)",
    );
    (r.sebs_foot_anchor_force, r.sebs_foot_anchor_force_magnitude) = place(
        "sebs_foot_anchor",
        "the elastic band's foot anchor (point sebs_foot)",
    );
    (
        r.eapb_thigh_anchor_force,
        r.eapb_thigh_anchor_force_magnitude,
    ) = place(
        "eapb_thigh_anchor",
        "the EAP band's proximal anchor (point eapb_thigh)",
    );
    (
        r.eapb_shank_anchor_force,
        r.eapb_shank_anchor_force_magnitude,
    ) = place(
        "eapb_shank_anchor",
        "the EAP band's distal anchor (point eapb_shank)",
    );
    for (name, what, shank) in [
        (
            "alas_shank_cuff",
            "the ALAS cuff proximal of alas.joint (on the shank)",
            true,
        ),
        (
            "alas_foot_cuff",
            "the ALAS cuff distal of alas.joint (on the foot side)",
            false,
        ),
    ] {
        let point = t.real_matrix_vr(name, 2, 3, |p, k| {
            Decl::output().typ("Position").desc(format!(
                "Pad {p} of {what}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }) as usize;
        let force = t.real_matrix_vr(&format!("{name}_force"), 2, 3, |p, k| {
            Decl::output().typ("Force").desc(format!(
                "Force of the leg device on the leg at pad {p} of {what}, {} in the hip base \
                 frame (the two pads' forces are opposite: a couple)",
                XYZ[k - 1]
            ))
        }) as usize;
        let magnitude = t.real_vr(
            format!("{name}_force_magnitude"),
            Decl::output().typ("Force").desc(format!(
                "Magnitude of the leg device's force on the leg at each pad of {what}, \
                 |alas_torque| / alas.lever_arm"
            )),
        ) as usize;
        if shank {
            (r.alas_shank_cuff, r.alas_shank_cuff_force) = (point, force);
            r.alas_shank_cuff_force_magnitude = magnitude;
        } else {
            (r.alas_foot_cuff, r.alas_foot_cuff_force) = (point, force);
            r.alas_foot_cuff_force_magnitude = magnitude;
        }
    }
}

/// Writes the forces between device and leg of `iface` (see [`interface_layout`]).
fn interface_outputs(re: &mut [f64], r: &Vrs, iface: &Interface) {
    let mut put = |force: usize, magnitude: usize, c: &Contact| {
        re[force..force + 3].copy_from_slice(c.force.as_slice());
        re[magnitude] = c.force.norm();
    };
    put(
        r.sebs_waist_anchor_force,
        r.sebs_waist_anchor_force_magnitude,
        &iface.sebs_waist_anchor,
    );
    put(
        r.sebs_thigh_guide_force,
        r.sebs_thigh_guide_force_magnitude,
        &iface.sebs_thigh_guide,
    );
    put(
        r.sebs_shank_guide_force,
        r.sebs_shank_guide_force_magnitude,
        &iface.sebs_shank_guide,
    );
    put(
        r.sebs_foot_anchor_force,
        r.sebs_foot_anchor_force_magnitude,
        &iface.sebs_foot_anchor,
    );
    put(
        r.eapb_thigh_anchor_force,
        r.eapb_thigh_anchor_force_magnitude,
        &iface.eapb_thigh_anchor,
    );
    put(
        r.eapb_shank_anchor_force,
        r.eapb_shank_anchor_force_magnitude,
        &iface.eapb_shank_anchor,
    );
    for (point, force, magnitude, pads) in [
        (
            r.alas_shank_cuff,
            r.alas_shank_cuff_force,
            r.alas_shank_cuff_force_magnitude,
            &iface.alas_shank_cuff,
        ),
        (
            r.alas_foot_cuff,
            r.alas_foot_cuff_force,
            r.alas_foot_cuff_force_magnitude,
            &iface.alas_foot_cuff,
        ),
    ] {
        for (p, c) in pads.iter().enumerate() {
            re[point + 3 * p..point + 3 * p + 3].copy_from_slice(c.point.as_slice());
            re[force + 3 * p..force + 3 * p + 3].copy_from_slice(c.force.as_slice());
        }
        re[magnitude] = pads[0].force.norm();
    }
}

/// The value references of the rows and columns of the Leg's Jacobian
/// ([`Leg::jacobian`](fmi_core::Model::jacobian)): rows the state derivatives (`der(q[i])` is
/// `qd[i]`), the `NY` differentiated outputs in [`crate::model::output_names`] order and the
/// outputs with zero derivatives; columns the states and the Real inputs.
fn jacobian_references(r: &Vrs) -> (Vec<u32>, Vec<u32>) {
    let run = |base: usize, n: usize| (base..base + n).map(|i| i as u32);
    let mut rows: Vec<u32> = Vec::with_capacity(S + NY + 11);
    rows.extend(run(r.qd, N));
    rows.extend(run(r.der_qd, N));
    rows.extend([
        r.der_sebs_actuator_state as u32,
        r.der_alas_torque as u32,
        r.der_eapb_electrostatic_force as u32,
    ]);
    for (base, n) in [
        (r.q, N),
        (r.qd, N),
        (r.tau_device, N),
        (r.tau_passive, N),
        (r.tau_wall, N),
        (r.tau_wall_elastic, N),
        (r.tau_ext, N),
        (r.origin, 3 * N),
        (r.orientation, 4 * N),
        (r.band_length, 1),
        (r.band_extension, 1),
        (r.band_force, 1),
        (r.sma_force, 1),
        (r.sma_temperature, 1),
        (r.sma_martensite_fraction, 1),
        (r.sma_heating_power, 1),
        (r.sebs_actuator_state, 1),
        (r.alas_torque, 1),
        (r.eapb_force, 1),
        (r.eapb_electrostatic_force, 1),
        (r.sebs_foot, 3),
        (r.sebs_thigh, 3),
        (r.sebs_shank, 3),
        (r.sebs_force_vector, 3),
        (r.eapb_thigh, 3),
        (r.eapb_shank, 3),
        (r.eapb_force_vector, 3),
        (r.f_ext_position, 3),
        (r.e_kin, 1),
        (r.e_pot, 1),
        (r.sebs_waist_anchor_force, 3),
        (r.sebs_waist_anchor_force_magnitude, 1),
        (r.sebs_thigh_guide_force, 3),
        (r.sebs_thigh_guide_force_magnitude, 1),
        (r.sebs_shank_guide_force, 3),
        (r.sebs_shank_guide_force_magnitude, 1),
        (r.sebs_foot_anchor_force, 3),
        (r.sebs_foot_anchor_force_magnitude, 1),
        (r.eapb_thigh_anchor_force, 3),
        (r.eapb_thigh_anchor_force_magnitude, 1),
        (r.eapb_shank_anchor_force, 3),
        (r.eapb_shank_anchor_force_magnitude, 1),
        (r.alas_shank_cuff, 6),
        (r.alas_shank_cuff_force, 6),
        (r.alas_shank_cuff_force_magnitude, 1),
        (r.alas_foot_cuff, 6),
        (r.alas_foot_cuff_force, 6),
        (r.alas_foot_cuff_force_magnitude, 1),
        (r.sebs_waist, 3),
        (r.break_time, N),
    ] {
        rows.extend(run(base, n));
    }
    let mut cols: Vec<u32> = Vec::with_capacity(S + NU);
    cols.extend(run(r.q, N));
    cols.extend(run(r.qd, N));
    cols.extend([
        r.sebs_actuator_state as u32,
        r.alas_torque as u32,
        r.eapb_electrostatic_force as u32,
    ]);
    cols.extend(run(r.tau_human, N));
    cols.extend([
        r.band_force_command as u32,
        r.alas_command as u32,
        r.eapb_voltage as u32,
    ]);
    cols.extend(run(r.f_ext, 3));
    cols.extend(run(r.f_ext_point, 3));
    (rows, cols)
}

/// The `paper_fit` parameter set: the band routing and the toe's stiffness fitted to the
/// paper's outcomes, written by
/// `scripts/paper_fit.py` (docs/paper_fit.md gives the fit, its command and its residuals).
pub const PAPER_FIT: &str = include_str!("../paper_fit.toml");

/// Declares `parameter_set` (last, so that every value reference before it stays as it was).
fn parameter_set_layout(t: &mut Table) -> usize {
    fmi_core::parameter_set::declare(
        t,
        "The band routing and the toe's stiffness fitted to the paper's outcomes (Fig. 8's \
         steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N)",
        "fmu-leg/README.md",
        PAPER_FIT,
        "paper_fit.toml",
    )
    .vr() as usize
}

/// The fitted set, parsed once against the Leg's table and shipped defaults.
fn paper_fit() -> Result<&'static fmi_core::ParameterSet, String> {
    static SET: std::sync::OnceLock<Result<fmi_core::ParameterSet, String>> =
        std::sync::OnceLock::new();
    SET.get_or_init(|| {
        let mut t = Table::new();
        layout(&mut t);
        fmi_core::ParameterSet::parse(&t, Leg::PARAMETERS, "leg.toml", PAPER_FIT, "paper_fit.toml")
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// The continuous states of Model Exchange and their derivatives, in the order of
/// [`crate::model::State`]: `q` (derivative `qd`), `qd` (`der(qd[i])`), the SEBS actuator
/// state (a new local, `sebs_actuator_state`), `alas_torque`, `eapb_electrostatic_force`;
/// and the 3 N event indicators of the walls. Declared last, so that the value references
/// before them are those of the Co-Simulation-only Leg.
fn exchange_layout(t: &mut Table, r: &mut Vrs) {
    // (Computing them costs a right-hand side per step, outside the 1 kHz budget.)
    const ME_ONLY: &str = " (computed in Model Exchange; 0 in Co-Simulation)";
    for i in 0..N {
        t.set_derivative_of((r.qd + i) as u32, (r.q + i) as u32);
    }
    r.der_qd = t.real_vr(
        "der(qd[1])",
        Decl::local()
            .unit("rad/s2")
            .desc(format!(
                "Acceleration of joint 1 ({}){ME_ONLY}",
                JOINT_NAMES[0]
            ))
            .derivative_of(r.qd as u32),
    ) as usize;
    for (i, name) in JOINT_NAMES.iter().enumerate().skip(1) {
        t.real_vr(
            format!("der(qd[{}])", i + 1),
            Decl::local()
                .unit("rad/s2")
                .desc(format!("Acceleration of joint {} ({name}){ME_ONLY}", i + 1))
                .derivative_of((r.qd + i) as u32),
        );
    }
    r.sebs_actuator_state = t.real_vr(
        "sebs_actuator_state",
        Decl::local().desc(
            "SEBS actuator state: the band's SMA force F_sma in N (sebs.model 1, lag) or the SMA \
             wire temperature in K (sebs.model 2, phase fraction)",
        ),
    ) as usize;
    r.der_sebs_actuator_state = t.real_vr(
        "der(sebs_actuator_state)",
        Decl::local()
            .desc(format!(
                "Rate of the SEBS actuator state (N/s for sebs.model 1, K/s for sebs.model 2){ME_ONLY}"
            ))
            .derivative_of(r.sebs_actuator_state as u32),
    ) as usize;
    r.der_alas_torque = t.real_vr(
        "der(alas_torque)",
        Decl::local()
            .unit("N.m/s")
            .desc(format!("Rate of the ALAS torque (its SMA lag){ME_ONLY}"))
            .derivative_of(r.alas_torque as u32),
    ) as usize;
    r.der_eapb_electrostatic_force = t.real_vr(
        "der(eapb_electrostatic_force)",
        Decl::local()
            .unit("N/s")
            .desc(format!(
                "Rate of the EAP band's electrostatic force (its charging lag){ME_ONLY}"
            ))
            .derivative_of(r.eapb_electrostatic_force as u32),
    ) as usize;
    // Per joint: break_torque - K |x| (the wall breaks), q - q_lower and q_upper - q (contact
    // begins or ends), the event functions of solver 2.
    t.model_exchange(3 * N);
}

/// The SEBS SMA wire model's variables (declared last, so that the value references of the
/// variables before them are those of the Leg before the wire model).
fn sma_layout(t: &mut Table, r: &mut Vrs) {
    let par = || Decl::parameter();
    let model2 = " (sebs.model 2)";
    let mut real = |name: &str, d: Decl, what: &str| -> usize {
        t.real_vr(name, d.desc(format!("{what}{model2}"))) as usize
    };
    r.sebs_wire_diameter = real(
        "sebs.wire_diameter",
        par().typ("Length").range(1e-5, 1e-2),
        "SMA wire diameter d",
    );
    r.sebs_density = real(
        "sebs.density",
        par().unit("kg/m3").range(1.0, 1e5),
        "SMA wire density",
    );
    r.sebs_specific_heat = real(
        "sebs.specific_heat",
        par().unit("J/(kg.K)").range(1.0, 1e5),
        "SMA wire specific heat",
    );
    r.sebs_latent_heat = real(
        "sebs.latent_heat",
        par().unit("J/kg").range(0.0, 1e7),
        "Latent heat of the SMA transformation (0: none)",
    );
    r.sebs_resistivity = real(
        "sebs.resistivity",
        par().unit("Ohm.m").range(1e-9, 1e-3),
        "SMA wire electrical resistivity",
    );
    r.sebs_heat_transfer = real(
        "sebs.heat_transfer",
        par().unit("W/(m2.K)").range(1e-3, 1e6),
        "Convective heat transfer coefficient at the SMA wire's surface",
    );
    r.sebs_ambient_temperature = real(
        "sebs.ambient_temperature",
        par().typ("Temperature").range(1.0, 1000.0),
        "Ambient temperature of the SMA wires (also their start temperature)",
    );
    let temp = || par().typ("Temperature").range(1.0, 2000.0);
    r.sebs_martensite_finish = real(
        "sebs.martensite_finish",
        temp(),
        "SMA martensite finish temperature Mf (at the rated stress)",
    );
    r.sebs_martensite_start = real(
        "sebs.martensite_start",
        temp(),
        "SMA martensite start temperature Ms (at the rated stress; Mf < Ms < As)",
    );
    r.sebs_austenite_start = real(
        "sebs.austenite_start",
        temp(),
        "SMA austenite start temperature As (at the rated stress; Ms < As < Af)",
    );
    r.sebs_austenite_finish = real(
        "sebs.austenite_finish",
        temp(),
        "SMA austenite finish temperature Af (at the rated stress)",
    );
    r.sebs_max_current = real(
        "sebs.max_current",
        par().unit("A").range(1e-6, 1e3),
        "SMA driver current limit per wire",
    );
    r.sebs_force_band = real(
        "sebs.force_band",
        par().typ("Force").range(1e-6, 1e4),
        "SMA driver: force error below the command at which it heats with its full current",
    );
    let mut out = |name: &str, d: Decl, what: &str| -> usize {
        t.real_vr(name, d.desc(what.to_string())) as usize
    };
    r.sma_temperature = out(
        "sma_temperature",
        Decl::output().typ("Temperature"),
        "SEBS SMA wire temperature (sebs.model 1: sebs.ambient_temperature)",
    );
    r.sma_martensite_fraction = out(
        "sma_martensite_fraction",
        Decl::output().unit("1"),
        "SEBS SMA wire martensite fraction xi, austenite 1 - xi; sma_force = sebs.max_force (1 - xi) \
         (sebs.model 1: the fraction that force implies)",
    );
    r.sma_heating_power = out(
        "sma_heating_power",
        Decl::output().unit("W/m"),
        "SEBS SMA driver's heating power per metre of wire (sebs.model 1: 0)",
    );
    t.enumeration_type(
        "SebsModel",
        &[
            ("lag", "first-order lag of the SMA force"),
            (
                "phase_fraction",
                "SMA wire with hysteresis (thermal model, Liang-Rogers phase fraction)",
            ),
        ],
    );
    r.sebs_model = t.enumeration_vr(
        "sebs.model",
        "SebsModel",
        par().range(1.0, 2.0).desc(
            "SEBS actuator model: lag (1), first-order lag of the force (sebs.heating_time, sebs.cooling_time); \
             phase_fraction (2), SMA wire with hysteresis: lumped thermal model, Liang-Rogers phase fraction, \
             force = sebs.max_force times the austenite fraction, current-limited force-loop driver",
        ),
    ) as usize;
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
        .with_armature(re[r.armature + i])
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
        "armature" => format!("armature[{i}]"),
        f if f.starts_with("limits") => format!("q_lower[{i}] / q_upper[{i}]"),
        f => f.to_string(),
    };
    format!("{param}: {e}")
}

/// `Leg.fmu`: the FMI model (parameters, inputs and outputs around [`LegModel`]).
#[derive(Clone, Debug)]
pub struct Leg {
    vr: Vrs,
    pub(crate) model: LegModel,
    pub(crate) inputs: Inputs,
    derived: crate::body::Derived,
}

impl Leg {
    /// The value references.
    pub fn vrs(&self) -> &Vrs {
        &self.vr
    }

    /// The chain built from the parameters.
    pub fn chain(&self) -> &Chain<N> {
        self.model.chain()
    }

    /// The continuous state `[q; qd; s_sebs; tau_alas; F_eap]` (`s_sebs`: see [`crate::model::I_SEBS`]).
    pub fn state(&self) -> &State {
        self.model.state()
    }

    /// The physics model.
    pub fn model(&self) -> &LegModel {
        &self.model
    }

    /// Kinetic and potential energy `(E_kin, E_pot)` at the current state (J), see
    /// [`LegModel::energies`].
    pub fn energies(&mut self) -> (f64, f64) {
        self.model.energies()
    }

    /// The physics parameters described by the FMI parameters in `v` (the parameter set
    /// applied, then the scaling: [`crate::body::apply`]) and the values of `derived.*`;
    /// errors name the FMI parameter.
    fn params(v: &Values, vr: &Vrs) -> Result<(LegParams, crate::body::Derived), String> {
        let selected = fmi_core::parameter_set::select(v, vr.parameter_set, paper_fit)?;
        let scaled = crate::body::apply(&selected, vr)?;
        let v: &Values = &scaled;
        let derived = crate::body::Derived::read(v, vr);
        let re = &v.real;
        let specs = joint_specs(v, vr);
        let chain = Chain::<N>::new(&specs).map_err(|e| chain_error(&e))?;
        let link = |name: &str, vr: usize| -> Result<usize, String> {
            let l = v.integer[vr];
            if (1..=N as i32).contains(&l) {
                Ok(l as usize - 1)
            } else {
                Err(format!("{name}: {l} is outside the allowed range [1, {N}]"))
            }
        };
        let sebs = Sebs::new(
            v3(v, vr.sebs_waist_anchor),
            v3(v, vr.sebs_thigh_guide),
            v3(v, vr.sebs_shank_guide),
            link("sebs.foot_link", vr.sebs_foot_link)?,
            v3(v, vr.sebs_foot_anchor),
            re[vr.sebs_rest_length],
            re[vr.sebs_full_length],
            re[vr.sebs_heating_time],
            re[vr.sebs_cooling_time],
            re[vr.sebs_max_force],
        )?;
        let sebs = match v.integer[vr.sebs_model] {
            m if m == SmaModel::Lag as i32 => sebs,
            m if m == SmaModel::PhaseFraction as i32 => sebs.with_wire(Self::sma_wire(v, vr)?),
            m => {
                return Err(format!(
                    "sebs.model: {m} is outside the allowed range [1, 2]"
                ))
            }
        };
        let alas = Alas::new(
            link("alas.joint", vr.alas_joint)?,
            re[vr.alas_heating_time],
            re[vr.alas_cooling_time],
            re[vr.alas_max_torque],
        )?
        .with_lever_arm(re[vr.alas_lever_arm])?;
        let eapb = Eapb::new(
            link("eapb.thigh_link", vr.eapb_thigh_link)?,
            v3(v, vr.eapb_thigh_anchor),
            link("eapb.shank_link", vr.eapb_shank_link)?,
            v3(v, vr.eapb_shank_anchor),
            re[vr.eapb_stiffness],
            re[vr.eapb_rest_length],
            re[vr.eapb_gain],
            re[vr.eapb_time_constant],
            re[vr.eapb_max_voltage],
        )?;
        Ok((
            LegParams {
                chain,
                gravity: v3(v, vr.gravity),
                stiffness: jv(v, vr.stiffness),
                damping_ratio: jv(v, vr.damping_ratio),
                q_relaxed: jv(v, vr.q_relaxed),
                q_start: jv(v, vr.q_start),
                qd_start: jv(v, vr.qd_start),
                wall_stiffness: jv(v, vr.wall_stiffness),
                end_stop_lower: jv(v, vr.end_stop_lower),
                end_stop_upper: jv(v, vr.end_stop_upper),
                broken_damping: jv(v, vr.broken_damping),
                terminate_on_break: v.boolean[vr.terminate_on_break],
                limits_enabled: v.boolean[vr.limits_enabled],
                max_step: re[vr.max_step],
                solver: if v.integer[vr.solver] == SolverItem::DormandPrince as i32 {
                    Solver::Dopri5(re[vr.solver_tolerance])
                } else {
                    Solver::Rk4
                },
                sebs,
                alas,
                eapb,
            },
            derived,
        ))
    }

    /// The SEBS SMA wire described by the `sebs.*` wire parameters; errors name the parameter.
    fn sma_wire(v: &Values, vr: &Vrs) -> Result<SmaWire, String> {
        let re = &v.real;
        let spec = SmaWireSpec {
            diameter: re[vr.sebs_wire_diameter],
            density: re[vr.sebs_density],
            specific_heat: re[vr.sebs_specific_heat],
            latent_heat: re[vr.sebs_latent_heat],
            resistivity: re[vr.sebs_resistivity],
            heat_transfer: re[vr.sebs_heat_transfer],
            ambient_temperature: re[vr.sebs_ambient_temperature],
            martensite_finish: re[vr.sebs_martensite_finish],
            martensite_start: re[vr.sebs_martensite_start],
            austenite_start: re[vr.sebs_austenite_start],
            austenite_finish: re[vr.sebs_austenite_finish],
            max_current: re[vr.sebs_max_current],
            max_force: re[vr.sebs_max_force],
            force_band: re[vr.sebs_force_band],
        };
        SmaWire::new(&spec).map_err(|e| {
            let name = match e.field {
                "diameter" => "wire_diameter",
                f => f,
            };
            format!(
                "sebs.{name} = {} is out of range: must be {}",
                e.value, e.allowed
            )
        })
    }

    pub(crate) fn read_inputs(&mut self, v: &Values) {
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

    /// Writes the derivative variables (`der(qd[i])`, `der(sebs_actuator_state)`,
    /// `der(alas_torque)`, `der(eapb_electrostatic_force)`; `qd` is the state itself) at the
    /// current state and inputs.
    pub(crate) fn derivative_outputs(&mut self, v: &mut Values, t: f64) -> Result<(), String> {
        let mut dx = State::zeros();
        self.model.derivative(&self.inputs, t, &mut dx)?;
        let r = *self.vrs();
        for i in 0..N {
            v.real[r.der_qd + i] = dx[N + i];
        }
        v.real[r.der_sebs_actuator_state] = dx[I_SEBS];
        v.real[r.der_alas_torque] = dx[I_ALAS];
        v.real[r.der_eapb_electrostatic_force] = dx[I_EAP];
        Ok(())
    }

    pub(crate) fn outputs(&mut self, v: &mut Values) {
        let parts = self.model.parts(&self.inputs);
        let x = *self.model.state();
        let r = self.vr;
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        let ws = self.model.workspace();
        let damping = self.model.damping();
        let re = &mut v.real;
        for i in 0..N {
            re[r.q + i] = q[i];
            re[r.qd + i] = qd[i];
            re[r.tau_device + i] = parts.device[i];
            re[r.tau_passive + i] = parts.passive[i];
            re[r.tau_wall + i] = parts.wall[i];
            re[r.tau_wall_elastic + i] = if self.model.limits_enabled() {
                self.model.walls()[i].elastic_torque(q[i])
            } else {
                0.0
            };
            re[r.tau_ext + i] = parts.ext[i];
            re[r.damping + i] = damping[i];
            let jp = ws.joint_pose(i).unwrap_or(limb::Pose::identity());
            let lp = ws.link_pose(i).unwrap_or(limb::Pose::identity());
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
        re[r.band_length] = parts.band.length;
        re[r.band_extension] = parts.band.extension;
        re[r.band_force] = parts.band.force;
        re[r.sma_force] = self.model.sma_force();
        let sebs = self.model.sebs();
        let h = self.model.sma_history();
        (
            re[r.sma_temperature],
            re[r.sma_martensite_fraction],
            re[r.sma_heating_power],
        ) = match &sebs.wire {
            Some(w) => (
                x[I_SEBS],
                w.martensite_fraction(x[I_SEBS], h),
                w.heating_power(x[I_SEBS], h, self.inputs.band_cmd),
            ),
            None => {
                let max = re[r.sebs_max_force];
                let xi = if max > 0.0 {
                    1.0 - x[I_SEBS] / max
                } else {
                    1.0
                };
                (re[r.sebs_ambient_temperature], xi, 0.0)
            }
        };
        re[r.alas_torque] = x[I_ALAS];
        re[r.sebs_actuator_state] = x[I_SEBS];
        re[r.eapb_force] = parts.eap.tension;
        re[r.eapb_electrostatic_force] = x[I_EAP];
        let waist = self.model.sebs().waist;
        for k in 0..3 {
            re[r.sebs_waist + k] = waist[k];
            re[r.sebs_foot + k] = parts.band.foot[k];
            re[r.sebs_thigh + k] = parts.band.thigh[k];
            re[r.sebs_shank + k] = parts.band.shank[k];
            re[r.sebs_force_vector + k] = parts.band.vector[k];
            re[r.eapb_thigh + k] = parts.eap.thigh[k];
            re[r.eapb_shank + k] = parts.eap.shank[k];
            re[r.eapb_force_vector + k] = parts.eap.vector[k];
            re[r.f_ext_position + k] = parts.ext_point[k];
        }

        interface_outputs(re, &r, &self.model.interface(&parts));

        let (e_kin, e_pot) = self.model.energies_at_poses();
        v.real[r.e_kin] = e_kin;
        v.real[r.e_pot] = e_pot;
        for i in 0..N {
            v.boolean[r.limit_active + i] = self.model.contact()[i];
            v.boolean[r.broken + i] = self.model.walls()[i].is_broken();
            v.real[r.break_time + i] = self.model.break_time()[i];
        }
    }

    /// The message of a step that `terminate_on_break` ended at `tb`.
    fn break_stop(&self, tb: f64) -> StepError {
        let joints: Vec<String> = (0..N)
            .filter(|&i| self.model.walls()[i].is_broken() && self.model.break_time()[i] == tb)
            .map(|i| format!("joint {} ({})", i + 1, JOINT_NAMES[i]))
            .collect();
        StepError::Terminate(
            tb,
            format!(
                "{} broke at t = {tb} s and terminate_on_break is set",
                joints.join(", ")
            ),
        )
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
    /// The documentation page's run: with the defaults alone (microgravity, the relaxed pose,
    /// no input) nothing moves, so the page's run sets earth gravity, a flexed hip and a band
    /// command (the defaults stay as they are).
    const DOC_RUN: DocRun = DocRun {
        set: &[
            ("gravity[2]", -9.81),
            ("q_start[3]", std::f64::consts::FRAC_PI_3),
            ("band_force_command", 100.0),
        ],
        plot: &["q[3]", "q[4]", "q[6]"],
        caption: "Earth gravity along the hanging leg, the hip released from 60 deg of \
            flexion and a 100 N band command: the leg swings down, the hip touches its extension \
            wall (-20 deg) at 0.43 s and the knee whips to 76 deg of flexion at 0.63 s; the \
            band's SMA wires pull from 0.77 s on and keep the knee flexed, at 31 deg at 10 s, \
            where the band, gravity and the knee's passive spring balance. Nothing breaks.",
    };

    type Vars = Vrs;

    fn declare(t: &mut Table) -> Vrs {
        layout(t)
    }

    fn new(vars: &Vrs, v: &Values) -> Result<Self, String> {
        let vr = *vars;
        let (params, derived) = Leg::params(v, &vr)?;
        let model = LegModel::new(params)?;
        Ok(Leg {
            vr,
            model,
            inputs: Inputs::default(),
            derived,
        })
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String> {
        let (params, derived) = Leg::params(v, &self.vr)?;
        self.model = LegModel::new(params)?;
        self.derived = derived;
        self.derived.write(v, &self.vr);
        self.read_inputs(v);
        self.model.supervise(ctx.time(), &mut |m| ctx.event(m));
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
        let stop = self
            .model
            .step(&self.inputs, t, h, &mut |m| ctx.event(m))
            .map_err(StepError::Error)?;
        self.outputs(v);
        match stop {
            StepStop::Break(tb) => Err(self.break_stop(tb)),
            _ => Ok(()),
        }
    }

    /// FMI 3.0's early return: with solver 2 a step ends at the first wall event (contact,
    /// release or break), located by Dopri5 to its event tolerance (1e-9 s); a break with
    /// `terminate_on_break` ends the simulation there with either solver.
    const STOPS_AT_EVENTS: bool = true;

    fn do_step_until_event(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<StepEnd, StepError> {
        self.read_inputs(v);
        let stopped = self
            .model
            .step_until_event(&self.inputs, t, h, &mut |m| ctx.event(m))
            .map_err(StepError::Error)?;
        self.outputs(v);
        match stopped {
            StepStop::End => Ok(StepEnd::Full),
            StepStop::Event(te) => Ok(StepEnd::Event(te)),
            StepStop::Break(tb) => Err(self.break_stop(tb)),
        }
    }

    /// The joint angles and velocities are the state itself, `broken[i]` and `break_time[i]`
    /// the walls' state; everything else also depends on inputs, kinematics or tunable
    /// parameters.
    fn state_outputs(&self, v: &mut Values) {
        let (x, r) = (self.model.state(), &self.vr);
        for i in 0..N {
            v.real[r.q + i] = x[i];
            v.real[r.qd + i] = x[N + i];
            v.boolean[r.broken + i] = self.model.walls()[i].is_broken();
            v.real[r.break_time + i] = self.model.break_time()[i];
        }
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    /// [`Leg::dependencies`](Model::dependencies), computed by the test of the checked-in
    /// files (`STAMAS_BLESS=1 cargo test -p fmu-leg` writes it): the union over some 900
    /// Jacobians takes too long for every loaded library.
    const DEPENDENCIES: &'static str = include_str!("dependencies.txt");

    /// [`LegModel::jacobians`] (forward-mode automatic differentiation, exact) by value
    /// reference: rows the state derivatives in [`State`] order and the outputs in
    /// [`crate::model::output_names`] order, then the outputs whose derivatives are zero
    /// (the waist anchor, fixed to the hip base; the break times, which change only at a
    /// break); columns the states and the Real inputs in [`crate::model::INPUT_NAMES`] order.
    fn jacobian(&mut self, v: &Values, _t: f64) -> Result<fmi_core::Jacobian, String> {
        self.read_inputs(v);
        let jac = self.model.jacobians(&self.inputs)?;
        let (rows, cols) = jacobian_references(&self.vr);
        let mut out = fmi_core::Jacobian::zeros(rows, cols);
        for c in 0..S + NU {
            for r in 0..S + NY {
                let x = match (r < S, c < S) {
                    (true, true) => jac.a[(r, c)],
                    (true, false) => jac.b[(r, c - S)],
                    (false, true) => jac.c[(r - S, c)],
                    (false, false) => jac.d[(r - S, c - S)],
                };
                out.set(r, c, x);
            }
        }
        Ok(out)
    }

    /// `f_ext_link` chooses the link that `f_ext` acts on and that `f_ext_point` is fixed
    /// in: every unknown that depends on either depends on it, and nothing else does.
    fn discrete_dependencies(
        vars: &Vrs,
        real: &std::collections::BTreeMap<u32, Vec<u32>>,
    ) -> Vec<(&'static str, Vec<u32>)> {
        let f_ext: Vec<u32> = (0..3)
            .flat_map(|k| [vars.f_ext + k, vars.f_ext_point + k])
            .map(|vr| vr as u32)
            .collect();
        let unknowns = real
            .iter()
            .filter(|(_, knowns)| knowns.iter().any(|k| f_ext.contains(k)))
            .map(|(&u, _)| u)
            .collect();
        vec![("f_ext_link", unknowns)]
    }

    /// The union of the nonzero patterns of [`Leg::jacobian`](Model::jacobian) over sample
    /// points: for the start values and for every value of each discrete parameter that moves
    /// a device or switches a part of the model (`sebs.model`, `alas.joint`,
    /// `sebs.foot_link`, `eapb.thigh_link`, `eapb.shank_link`, `limits_enabled`; one at a
    /// time, the combinations the model refuses left out), 24 states each (joint angles
    /// within the ranges of motion, or every joint beyond its upper or its lower wall, speeds,
    /// actuator states and inputs random and nonzero) with `f_ext_link` taking every value
    /// in turn.
    fn dependencies(vars: &Vrs, v: &Values) -> Result<fmi_core::Jacobian, String> {
        let r = *vars;
        let mut configs = vec![v.clone()];
        for (vr, values) in [
            (r.sebs_model, 1..=2),
            (r.alas_joint, 1..=N as i32),
            (r.sebs_foot_link, 1..=N as i32),
            (r.eapb_thigh_link, 1..=N as i32),
            (r.eapb_shank_link, 1..=N as i32),
        ] {
            for x in values {
                let mut c = v.clone();
                c.integer[vr] = x;
                configs.push(c);
            }
        }
        for on in [false, true] {
            let mut c = v.clone();
            c.boolean[r.limits_enabled] = on;
            configs.push(c);
        }
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = |lo: f64, hi: f64| {
            seed ^= seed >> 12;
            seed ^= seed << 25;
            seed ^= seed >> 27;
            let u = (seed.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
            lo + (hi - lo) * u
        };
        let mut union: Option<fmi_core::Jacobian> = None;
        let mut link = 0;
        for (k, mut c) in configs.into_iter().enumerate() {
            let Ok(mut leg) = Leg::new(vars, &c) else {
                continue;
            };
            if leg
                .initialize(&mut c, &mut fmi_core::CollectCtx::default())
                .is_err()
            {
                continue;
            }
            let x0 = *leg.model.state();
            let wire = leg.model.sebs().wire.is_some();
            for sample in 0..24 {
                let mut x = x0;
                for i in 0..N {
                    let (lo, hi) = leg.model.walls()[i].limits();
                    x[i] = match sample % 4 {
                        1 => hi + uniform(0.01, 0.05),
                        2 => lo - uniform(0.01, 0.05),
                        _ => uniform(RANGE_OF_MOTION_LOWER[i], RANGE_OF_MOTION_UPPER[i]),
                    };
                    x[N + i] = uniform(-2.0, 2.0);
                }
                x[I_SEBS] = if wire {
                    x0[I_SEBS] + uniform(1.0, 70.0)
                } else {
                    uniform(1.0, 50.0)
                };
                x[I_ALAS] = uniform(-3.0, 3.0);
                x[I_EAP] = uniform(1.0, 20.0);
                if leg.model.set_state(x).is_err() {
                    continue;
                }
                for i in 0..N {
                    c.real[r.tau_human + i] = uniform(-5.0, 5.0);
                }
                c.real[r.band_force_command] = uniform(10.0, 150.0);
                c.real[r.alas_command] = uniform(-4.0, 4.0);
                c.real[r.eapb_voltage] = uniform(100.0, 5000.0);
                for i in 0..3 {
                    c.real[r.f_ext + i] = uniform(-30.0, 30.0);
                    c.real[r.f_ext_point + i] = uniform(-0.1, 0.1);
                }
                c.integer[r.f_ext_link] = (link % (N + 1)) as i32;
                link += 1 + k % 2;
                let Ok(j) = leg.jacobian(&c, 0.0) else {
                    continue;
                };
                let u = union.get_or_insert_with(|| {
                    fmi_core::Jacobian::zeros(j.unknowns.clone(), j.knowns.clone())
                });
                // An entry below 1e-12 of its row's largest is the rounding of terms that
                // cancel (a point on a joint's axis moves with no angle of it), not a
                // dependency.
                let n = j.knowns.len();
                for (row, into) in j.values.chunks(n).zip(u.values.chunks_mut(n)) {
                    let largest = row.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    for (x, a) in row.iter().zip(into) {
                        if x.abs() > 1e-12 * largest {
                            *a = 1.0;
                        }
                    }
                }
            }
        }
        union.ok_or_else(|| "no sample of the leg could be evaluated".to_string())
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(self.model.state().as_slice());
        let broken: [bool; N] = core::array::from_fn(|i| self.model.walls()[i].is_broken());
        w.bools(&broken);
        w.bools(self.model.contact());
        w.f64s(self.model.break_time());
        w.f64s(&self.model.sma_history().to_array());
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let mut x = [0.0; S];
        r.f64s_into(&mut x)?;
        if let Some(bad) = x.iter().position(|c| !c.is_finite()) {
            return Err(format!(
                "state corrupt: state component {bad} is not finite"
            ));
        }
        if self.model.sebs().wire.is_some() && x[I_SEBS] <= 0.0 {
            return Err(format!(
                "state corrupt: SMA wire temperature {} K is not positive",
                x[I_SEBS]
            ));
        }
        let mut broken = [false; N];
        r.bools_into(&mut broken)?;
        let mut contact = [false; N];
        r.bools_into(&mut contact)?;
        let mut break_time = [0.0; N];
        r.f64s_into(&mut break_time)?;
        for i in 0..N {
            let bt = break_time[i];
            if !bt.is_finite() || (!broken[i] && bt != 0.0) {
                return Err(format!(
                    "state corrupt: break time {bt} of joint {} (broken = {})",
                    i + 1,
                    broken[i]
                ));
            }
        }
        let mut h = [0.0; 3];
        r.f64s_into(&mut h)?;
        let sma = SmaHistory::from_array(h).ok_or_else(|| {
            format!("state corrupt: SMA martensite fractions {h:?} are not all in [0, 1]")
        })?;
        self.model.restore(
            State::from_column_slice(&x),
            broken,
            break_time,
            contact,
            sma,
        );
        Ok(())
    }
}
