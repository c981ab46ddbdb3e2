//! The FMI face of the leg: the variable table ([`Vars`]), reading the parameters and inputs
//! out of [`Values`] into the physics of [`crate::model`], writing the outputs back, and the
//! [`fmi_core::Model`] impl.

use crate::body::BodyVars;
use crate::devices::{Alas, Contact, Eapb, EapbSpec, Interface, Sebs, SebsSpec, SmaModel};
use crate::model::{
    Inputs, JointVector, LegModel, LegParams, Solver, State, StepStop, I_ALAS, I_EAP, I_SEBS,
    JOINT_NAMES, N, NU, NY, S,
};
use fmi_core::handle::{Boolean, BooleanArray, Enumeration, Handles, Real, RealArray, RealMatrix};
use fmi_core::{
    Ctx, Decl, DocRun, Model, ModelInfo, StateReader, StateWriter, StepEnd, StepError, Table,
    Values,
};
use limb::{
    Chain, ChainError, DhRow, JointLimits, JointSpec, LinkInertia, SmaHistory, SmaWire, SmaWireSpec,
};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

fmi_core::variables! {
    /// The Leg's variables, each declared once here (value references in this order): each
    /// field holds the variable of the same name (`sebs_*`, `alas_*` and `eapb_*` parameter
    /// fields the `sebs.*`, `alas.*`, `eapb.*` parameters, `e_kin` and `e_pot` the outputs
    /// `E_kin` and `E_pot`, `der_*` the derivatives `der(*)`); its declaration describes it.
    /// A new variable goes after all the others, so that no existing value reference moves.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    #[allow(missing_docs)] // one field per variable, described in its declaration
    pub struct Vars;
    /// Declares every variable and returns the handles (what [`Model::declare`] does).
    pub fn declare(t) {
        enumeration_types(t);
        let jn = |i: usize| JOINT_NAMES[i - 1];
        let par = || Decl::parameter();
        // A start or relaxed angle lies within the joint's range of motion (Table II); the
        // walls and DH angles anywhere on the circle; lengths within 1 m (a leg link: Table
        // I's longest is 0.393 m).
        let rom = |i: usize| (RANGE_OF_MOTION_LOWER[i - 1], RANGE_OF_MOTION_UPPER[i - 1]);
        const LINK: f64 = 1.0;
        use std::f64::consts::PI;
        // The SEBS SMA wire model's parameters (used by sebs.model 2 only).
        let wire = |d: Decl, what: &str| d.desc(format!("{what} (sebs.model 2)"));
        let temp = || par().typ("Temperature").range(1.0, 2000.0);
        // The Model Exchange derivatives: computing them costs a right-hand side per step,
        // outside the 1 kHz budget.
        const ME_ONLY: &str = " (computed in Model Exchange; 0 in Co-Simulation)";
    } {
        dh_alpha: RealArray<N> = t.real_array("dh_alpha", |i| {
            par().typ("Angle").range(-PI, PI).desc(format!(
                "Table I modified-DH twist alpha_(i-1) before joint {i} ({})",
                jn(i)
            ))
        }),
        dh_a: RealArray<N> = t.real_array("dh_a", |i| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Table I modified-DH length a_(i-1) before joint {i} ({}); at most 1 m (Table I's longest is 0.393 m)",
                jn(i)
            ))
        }),
        dh_theta: RealArray<N> = t.real_array("dh_theta", |i| {
            par().typ("Angle").range(-PI, PI).desc(format!(
                "Table I modified-DH angle offset theta of joint {i} ({})",
                jn(i)
            ))
        }),
        dh_d: RealArray<N> = t.real_array("dh_d", |i| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Table I modified-DH offset d of joint {i} ({}); at most 1 m",
                jn(i)
            ))
        }),
        mass: RealArray<N> = t.real_array("mass", |i| {
            par()
                .typ("Mass")
                .range(0.0, 50.0)
                .desc(format!(
                    "Mass of link {i} (moved by joint {i}, {}); 0 for a massless frame (its inertia 0 too); at most 50 kg (Table II's thigh: 10.34 kg)",
                    jn(i)
                ))
        }),
        com: RealMatrix<N, 3> = t.real_matrix("com", |i, k| {
            par().typ("Length").range(-LINK, LINK).desc(format!(
                "Centre of gravity of link {i}, {} in the link frame; at most 1 m (Table II's farthest: 0.1815 m)",
                XYZ[k - 1]
            ))
        }),
        inertia: RealMatrix<N, 3> = t.real_matrix("inertia", |i, k| {
            par().typ("Inertia").range(0.0, 5.0).desc(format!(
                "Principal moment of inertia of link {i} about its centre of gravity, link-frame {} axis; at most 5 kg.m2 (Table II's largest: 0.178 kg.m2)",
                XYZ[k - 1]
            ))
        }),
        gravity: RealArray<3> = t.real_array("gravity", |k| {
            par()
                .typ("Acceleration")
                .range(-100.0, 100.0)
                .desc(format!("Gravity, {} in the hip base frame", XYZ[k - 1]))
        }),
        stiffness: RealArray<N> = t.real_array("stiffness", |i| {
            par()
                .typ("RotationalStiffness")
                .range(0.0, 1e5)
                .desc(format!("Passive stiffness of joint {i} ({})", jn(i)))
        }),
        damping_ratio: RealArray<N> = t.real_array("damping_ratio", |i| {
            par().unit("1").range(0.0, 10.0).desc(format!(
                "Passive damping of joint {i} as a fraction of critical, 2 sqrt(k M_ii)"
            ))
        }),
        q_relaxed: RealArray<N> = t.real_array("q_relaxed", |i| {
            par()
                .typ("Angle")
                .range(rom(i).0, rom(i).1)
                .desc(format!("Relaxed pose: rest angle of joint {i}'s passive spring, within its range of motion (Table II)"))
        }),
        q_start: RealArray<N> = t.real_array("q_start", |i| {
            par()
                .typ("Angle")
                .range(rom(i).0, rom(i).1)
                .desc(format!("Initial angle of joint {i} ({}), within its range of motion (Table II)", jn(i)))
        }),
        qd_start: RealArray<N> = t.real_array("qd_start", |i| {
            par()
                .typ("AngularVelocity")
                .range(-1000.0, 1000.0)
                .desc(format!("Initial velocity of joint {i} ({})", jn(i)))
        }),
        q_lower: RealArray<N> = t.real_array("q_lower", |i| {
            par()
                .typ("Angle")
                .range(-PI, PI)
                .desc(format!("Lower range-of-motion limit of joint {i} (wall)"))
        }),
        q_upper: RealArray<N> = t.real_array("q_upper", |i| {
            par()
                .typ("Angle")
                .range(-PI, PI)
                .desc(format!("Upper range-of-motion limit of joint {i} (wall)"))
        }),
        wall_stiffness: RealArray<N> = t.real_array("wall_stiffness", |i| {
            par()
                .typ("RotationalStiffness")
                .range(1e-6, 1e7)
                .desc(format!("Stiffness of joint {i}'s limit walls"))
        }),
        break_torque: RealArray<N> = t.real_array("break_torque", |i| {
            par().typ("Torque").range(1e-6, 1e6).desc(format!(
                "Maximum torque of joint {i}: its wall breaks above it"
            ))
        }),
        max_step: Real = t.real(
            "max_step",
            par()
                .typ("Time")
                .range(1e-6, 0.1)
                .desc("Largest internal step: solver 1 splits a communication step into equal RK4 steps of at most this; solver 2 never steps further"),
        ),
        solver: Enumeration = t.enumeration(
            "solver",
            "Solver",
            par().desc(
                "Integrator inside doStep: rk4 (1), classical RK4 on a fixed grid of max_step (constant cost, for real time); \
                 dormand_prince (2), adaptive Dormand-Prince 5(4) with error control to solver_tolerance and located wall contacts and breaks \
                 (robust when broken joints let the leg reach stiff poses)",
            ),
        ),
        solver_tolerance: Real = t.real(
            "solver_tolerance",
            par().range(1e-12, 1e-3).desc(
                "Relative error tolerance of solver 2 per step; the absolute tolerance is 1 % of it (in rad, rad/s, N, N.m)",
            ),
        ),
        sebs_waist_anchor: RealArray<3> = t.real_array("sebs.waist_anchor", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's waist anchor, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        sebs_foot_anchor: RealArray<3> = t.real_array("sebs.foot_anchor", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's foot anchor, {} in the frame of link sebs.foot_link",
                XYZ[k - 1]
            ))
        }),
        sebs_thigh_guide: RealArray<3> = t.real_array("sebs.thigh_guide", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's guide behind the knee on the thigh, {} in the frame of link 3",
                XYZ[k - 1]
            ))
        }),
        sebs_shank_guide: RealArray<3> = t.real_array("sebs.shank_guide", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "Elastic band's guide behind the knee on the shank, {} in the frame of link 4",
                XYZ[k - 1]
            ))
        }),
        sebs_rest_length: Real = t.real(
            "sebs.rest_length",
            par()
                .typ("Length")
                .range(0.0, 5.0)
                .desc("Elastic band path length waist - guides - foot below which the band is slack"),
        ),
        sebs_full_length: Real = t.real(
            "sebs.full_length",
            par()
                .typ("Length")
                .range(1e-3, 5.0)
                .desc("Elastic band path length at full leg extension (commanded force reached)"),
        ),
        sebs_heating_time: Real = t.real(
            "sebs.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA lag time constant while the band force rises (heating; sebs.model 1)"),
        ),
        sebs_cooling_time: Real = t.real(
            "sebs.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("SMA lag time constant while the band force falls (cooling; sebs.model 1)"),
        ),
        sebs_max_force: Real = t.real(
            "sebs.max_force",
            par()
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Largest band force the SMA actuators produce (sebs.model 2: the force of fully austenitic wires)"),
        ),
        alas_heating_time: Real = t.real(
            "alas.heating_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque magnitude rises (heating)"),
        ),
        alas_cooling_time: Real = t.real(
            "alas.cooling_time",
            par()
                .typ("Time")
                .range(1e-4, 1000.0)
                .desc("ALAS SMA time constant while its torque falls (cooling)"),
        ),
        alas_max_torque: Real = t.real(
            "alas.max_torque",
            par()
                .typ("Torque")
                .range(0.0, 1e4)
                .desc("Largest ALAS torque magnitude"),
        ),
        eapb_thigh_anchor: RealArray<3> = t.real_array("eapb.thigh_anchor", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's proximal anchor, {} in the frame of link eapb.thigh_link",
                XYZ[k - 1]
            ))
        }),
        eapb_shank_anchor: RealArray<3> = t.real_array("eapb.shank_anchor", |k| {
            par().typ("Position").range(-2.0, 2.0).desc(format!(
                "EAP band's distal anchor, {} in the frame of link eapb.shank_link",
                XYZ[k - 1]
            ))
        }),
        eapb_stiffness: Real = t.real(
            "eapb.stiffness",
            par()
                .unit("N/m")
                .range(0.0, 1e6)
                .desc("Stiffness of the dielectric-elastomer band: tension k (L - rest_length) at 0 V"),
        ),
        eapb_rest_length: Real = t.real(
            "eapb.rest_length",
            par()
                .typ("Length")
                .range(0.0, 5.0)
                .desc("Rest length of the dielectric-elastomer band (slack below it at 0 V)"),
        ),
        eapb_gain: Real = t.real(
            "eapb.gain",
            par().unit("N/V2").range(1e-15, 1.0).desc(
                "Electrostatic (Maxwell) force per squared voltage, F_M = gain V^2 = n eps0 eps_r w V^2 / z; \
                 it lowers the band's tension",
            ),
        ),
        eapb_time_constant: Real = t.real(
            "eapb.time_constant",
            par()
                .typ("Time")
                .range(1e-5, 100.0)
                .desc("Time constant of the electrostatic force's first-order lag"),
        ),
        eapb_max_voltage: Real = t.real(
            "eapb.max_voltage",
            par()
                .typ("Voltage")
                .range(1e-3, 1e6)
                .desc("EAP voltage saturation"),
        ),
        tau_human: RealArray<N> = t.real_array("tau_human", |i| {
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc(format!("Human torque at joint {i} ({})", jn(i)))
        }),
        band_force_command: Real = t.real(
            "band_force_command",
            Decl::input(0.0)
                .typ("Force")
                .range(0.0, 1e4)
                .desc("Commanded elastic-band force (from the CCU)"),
        ),
        alas_command: Real = t.real(
            "alas_command",
            Decl::input(0.0)
                .typ("Torque")
                .range(-1e4, 1e4)
                .desc("Commanded ALAS torque on the ankle ab/adduction"),
        ),
        eapb_voltage: Real = t.real(
            "eapb_voltage",
            Decl::input(0.0)
                .typ("Voltage")
                .range(-1e6, 1e6)
                .desc("EAP band voltage"),
        ),
        f_ext: RealArray<3> = t.real_array("f_ext", |k| {
            Decl::input(0.0).typ("Force").range(-1e5, 1e5).desc(format!(
                "External force on link f_ext_link, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        f_ext_point: RealArray<3> = t.real_array("f_ext_point", |k| {
            Decl::input(0.0).typ("Position").range(-2.0, 2.0).desc(format!(
                "Attack point of the external force, {} in the frame of link f_ext_link",
                XYZ[k - 1]
            ))
        }),
        q: RealArray<N> = t.real_array("q", |i| {
            Decl::output()
                .typ("Angle")
                .desc(format!("Angle of joint {i} ({})", jn(i)))
        }),
        qd: RealArray<N> = t.real_array("qd", |i| {
            Decl::output()
                .typ("AngularVelocity")
                .desc(format!("Velocity of joint {i} ({})", jn(i)))
                .derivative_of(q.at(i - 1).vr())
        }),
        tau_device: RealArray<N> = t.real_array("tau_device", |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Device torque (SEBS + ALAS + EAPB) at joint {i}"))
        }),
        tau_passive: RealArray<N> = t.real_array("tau_passive", |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Passive spring-damper torque at joint {i}"))
        }),
        tau_wall: RealArray<N> = t.real_array("tau_wall", |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Limit-wall torque at joint {i}"))
        }),
        tau_wall_elastic: RealArray<N> = t.real_array("tau_wall_elastic", |i| {
            Decl::output().typ("Torque").desc(format!(
                "Elastic part -K x of the limit-wall torque at joint {i}: the wall breaks when its magnitude exceeds break_torque[{i}]"
            ))
        }),
        tau_ext: RealArray<N> = t.real_array("tau_ext", |i| {
            Decl::output()
                .typ("Torque")
                .desc(format!("Torque of the external force at joint {i}"))
        }),
        damping: RealArray<N> = t.real_array("damping", |i| {
            Decl::calculated_parameter().typ("RotationalDamping").desc(format!(
                "Passive damping of joint {i}, damping_ratio[{i}] 2 sqrt(k M_ii(q_start)): computed from the parameters at initialization"
            ))
        }),
        band_length: Real = t.real(
            "band_length",
            Decl::output()
                .typ("Length")
                .desc("Elastic band length, waist anchor to foot anchor"),
        ),
        band_extension: Real = t.real(
            "band_extension",
            Decl::output().unit("1").desc(
                "Band extension (L - rest_length) / (full_length - rest_length), in [0, 1]",
            ),
        ),
        band_force: Real = t.real(
            "band_force",
            Decl::output()
                .typ("Force")
                .desc("Elastic band tension force"),
        ),
        sma_force: Real = t.real(
            "sma_force",
            Decl::output()
                .typ("Force")
                .desc("SMA actuator force of the band: the band force at full extension"),
        ),
        alas_torque: Real = t.real(
            "alas_torque",
            Decl::output()
                .typ("Torque")
                .desc("ALAS SMA actuator state: torque on the ankle ab/adduction"),
        ),
        eapb_force: Real = t.real(
            "eapb_force",
            Decl::output().typ("Force").desc(
                "Tension of the EAP band, max(0, stiffness (L - rest_length) - eapb_electrostatic_force)",
            ),
        ),
        eapb_electrostatic_force: Real = t.real(
            "eapb_electrostatic_force",
            Decl::output().typ("Force").desc(
                "EAP actuator state: electrostatic (Maxwell) force by which the voltage lowers the band's tension",
            ),
        ),
        origin: RealMatrix<N, 3> = t.real_matrix("origin", |i, k| {
            Decl::output().typ("Position").desc(format!(
                "Origin of joint frame {i}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        orientation: RealMatrix<N, 4> = t.real_matrix("orientation", |i, k| {
            Decl::output().unit("1").desc(format!(
                "Orientation of link frame {i} in the hip base frame, unit quaternion {}",
                ["w", "x", "y", "z"][k - 1]
            ))
        }),
        sebs_waist: RealArray<3> = t.real_array("sebs_waist", |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band waist attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        sebs_foot: RealArray<3> = t.real_array("sebs_foot", |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band foot attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        sebs_thigh: RealArray<3> = t.real_array("sebs_thigh", |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band's thigh guide, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        sebs_shank: RealArray<3> = t.real_array("sebs_shank", |k| {
            Decl::output().typ("Position").desc(format!(
                "Elastic band's shank guide, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        eapb_thigh: RealArray<3> = t.real_array("eapb_thigh", |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band proximal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        eapb_shank: RealArray<3> = t.real_array("eapb_shank", |k| {
            Decl::output().typ("Position").desc(format!(
                "EAP band distal attachment point, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        f_ext_position: RealArray<3> = t.real_array("f_ext_position", |k| {
            Decl::output().typ("Position").desc(format!(
                "Attack point of the external force, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        e_kin: Real = t.real(
            "E_kin",
            Decl::output()
                .typ("Energy")
                .desc("Kinetic energy of the leg, 1/2 qd^T M(q) qd"),
        ),
        e_pot: Real = t.real(
            "E_pot",
            Decl::output().typ("Energy").desc(
                "Potential energy: gravity (zero at the hip) + joint springs + wall springs + the EAP band's elastic energy",
            ),
        ),
        sebs_foot_link: Enumeration = t.enumeration(
            "sebs.foot_link",
            "LegLink",
            par().desc("Link carrying the band's foot anchor; distal of the shank (links 5 to 8)"),
        ),
        alas_joint: Enumeration = t.enumeration(
            "alas.joint",
            "LegJoint",
            par().desc("Joint the ALAS torque acts on (ankle ab/adduction)"),
        ),
        eapb_thigh_link: Enumeration = t.enumeration(
            "eapb.thigh_link",
            "LegLink",
            par().desc("Link carrying the EAP band's proximal anchor"),
        ),
        eapb_shank_link: Enumeration = t.enumeration(
            "eapb.shank_link",
            "LegLink",
            par().desc("Link carrying the EAP band's distal anchor"),
        ),
        f_ext_link: Enumeration = t.enumeration(
            "f_ext_link",
            "ForceLink",
            Decl::discrete_input()
                .start(0)
                .desc("Link the external force acts on; none (0): no external force"),
        ),
        limits_enabled: Boolean = t.boolean(
            "limits_enabled",
            par().desc("Range-of-motion walls active (false: no walls, nothing breaks)"),
        ),
        limit_active: BooleanArray<N> = t.boolean_array("limit_active", |i| {
            Decl::discrete_output().desc(format!(
                "Joint {i} ({}) is beyond a range-of-motion limit, against its wall",
                jn(i)
            ))
        }),
        broken: BooleanArray<N> = t.boolean_array("broken", |i| {
            Decl::discrete_output().desc(format!(
                "Joint {i} ({}) is broken (its wall gave way)",
                jn(i)
            ))
        }),
        // The SEBS SMA wire model: its parameters, its outputs, then `sebs.model`.
        sebs_wire_diameter: Real = t.real(
            "sebs.wire_diameter",
            wire(par().typ("Length").range(1e-5, 1e-2), "SMA wire diameter d"),
        ),
        sebs_density: Real = t.real(
            "sebs.density",
            wire(par().unit("kg/m3").range(1.0, 1e5), "SMA wire density"),
        ),
        sebs_specific_heat: Real = t.real(
            "sebs.specific_heat",
            wire(par().unit("J/(kg.K)").range(1.0, 1e5), "SMA wire specific heat"),
        ),
        sebs_latent_heat: Real = t.real(
            "sebs.latent_heat",
            wire(
                par().unit("J/kg").range(0.0, 1e7),
                "Latent heat of the SMA transformation (0: none)",
            ),
        ),
        sebs_resistivity: Real = t.real(
            "sebs.resistivity",
            wire(
                par().unit("Ohm.m").range(1e-9, 1e-3),
                "SMA wire electrical resistivity",
            ),
        ),
        sebs_heat_transfer: Real = t.real(
            "sebs.heat_transfer",
            wire(
                par().unit("W/(m2.K)").range(1e-3, 1e6),
                "Convective heat transfer coefficient at the SMA wire's surface",
            ),
        ),
        sebs_ambient_temperature: Real = t.real(
            "sebs.ambient_temperature",
            wire(
                par().typ("Temperature").range(1.0, 1000.0),
                "Ambient temperature of the SMA wires (also their start temperature)",
            ),
        ),
        sebs_martensite_finish: Real = t.real(
            "sebs.martensite_finish",
            wire(
                temp(),
                "SMA martensite finish temperature Mf (at the rated stress)",
            ),
        ),
        sebs_martensite_start: Real = t.real(
            "sebs.martensite_start",
            wire(
                temp(),
                "SMA martensite start temperature Ms (at the rated stress; Mf < Ms < As)",
            ),
        ),
        sebs_austenite_start: Real = t.real(
            "sebs.austenite_start",
            wire(
                temp(),
                "SMA austenite start temperature As (at the rated stress; Ms < As < Af)",
            ),
        ),
        sebs_austenite_finish: Real = t.real(
            "sebs.austenite_finish",
            wire(
                temp(),
                "SMA austenite finish temperature Af (at the rated stress)",
            ),
        ),
        sebs_max_current: Real = t.real(
            "sebs.max_current",
            wire(
                par().unit("A").range(1e-6, 1e3),
                "SMA driver current limit per wire",
            ),
        ),
        sebs_force_band: Real = t.real(
            "sebs.force_band",
            wire(
                par().typ("Force").range(1e-6, 1e4),
                "SMA driver: force error below the command at which it heats with its full current",
            ),
        ),
        sma_temperature: Real = t.real(
            "sma_temperature",
            Decl::output()
                .typ("Temperature")
                .desc("SEBS SMA wire temperature (sebs.model 1: sebs.ambient_temperature)"),
        ),
        sma_martensite_fraction: Real = t.real(
            "sma_martensite_fraction",
            Decl::output().unit("1").desc(
                "SEBS SMA wire martensite fraction xi, austenite 1 - xi; sma_force = sebs.max_force (1 - xi) \
                 (sebs.model 1: the fraction that force implies)",
            ),
        ),
        sma_heating_power: Real = t.real(
            "sma_heating_power",
            Decl::output()
                .unit("W/m")
                .desc("SEBS SMA driver's heating power per metre of wire (sebs.model 1: 0)"),
        ),
        sebs_model: Enumeration = {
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
            t.enumeration(
                "sebs.model",
                "SebsModel",
                par().range(1.0, 2.0).desc(
                    "SEBS actuator model: lag (1), first-order lag of the force (sebs.heating_time, sebs.cooling_time); \
                     phase_fraction (2), SMA wire with hysteresis: lumped thermal model, Liang-Rogers phase fraction, \
                     force = sebs.max_force times the austenite fraction, current-limited force-loop driver",
                ),
            )
        },
        // The Model Exchange state derivatives not already variables (`der(q[i])` is
        // `qd[i]`), and the SEBS actuator state: the states in the order of
        // crate::model::State.
        der_qd: [Real; N] = core::array::from_fn(|i| {
            t.real(
                format!("der(qd[{}])", i + 1),
                Decl::local()
                    .unit("rad/s2")
                    .desc(format!(
                        "Acceleration of joint {} ({}){ME_ONLY}",
                        i + 1,
                        JOINT_NAMES[i]
                    ))
                    .derivative_of(qd.at(i).vr()),
            )
        }),
        sebs_actuator_state: Real = t.real(
            "sebs_actuator_state",
            Decl::local().desc(
                "SEBS actuator state: the band's SMA force F_sma in N (sebs.model 1, lag) or the SMA \
                 wire temperature in K (sebs.model 2, phase fraction)",
            ),
        ),
        der_sebs_actuator_state: Real = t.real(
            "der(sebs_actuator_state)",
            Decl::local()
                .desc(format!(
                    "Rate of the SEBS actuator state (N/s for sebs.model 1, K/s for sebs.model 2){ME_ONLY}"
                ))
                .derivative_of(sebs_actuator_state.vr()),
        ),
        der_alas_torque: Real = t.real(
            "der(alas_torque)",
            Decl::local()
                .unit("N.m/s")
                .desc(format!("Rate of the ALAS torque (its SMA lag){ME_ONLY}"))
                .derivative_of(alas_torque.vr()),
        ),
        der_eapb_electrostatic_force: Real = t.real(
            "der(eapb_electrostatic_force)",
            Decl::local()
                .unit("N/s")
                .desc(format!(
                    "Rate of the EAP band's electrostatic force (its charging lag){ME_ONLY}"
                ))
                .derivative_of(eapb_electrostatic_force.vr()),
        ),
        // The joints' armatures and what holds a broken joint.
        armature: RealArray<N> = t.real_array("armature", |i| {
            Decl::parameter().typ("Inertia").range(0.0, 1.0).desc(format!(
                "Armature of joint {i} ({}): inertia added to its own diagonal entry M_ii of the mass matrix \
                 (as MuJoCo's joint armature); it keeps M positive-definite where the hip's or the ankle's axes \
                 line up (massless links 1, 2, 5, 6). A placeholder: 1e-3 on the hip, 1e-4 on the ankle, 0 on \
                 knee and toes; plausible 3e-4..1e-2 (hip), 3e-5..1e-2 (ankle); at most 1 kg.m2",
                jn(i)
            ))
        }),
        end_stop_lower: RealArray<N> = t.real_array("end_stop_lower", |i| {
            Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
                "Lower end stop of joint {i} ({}) once its wall has broken (bone on bone beyond the torn \
                 structures; the wall's stiffness and damping, unbreakable); <= q_lower[{i}]. A placeholder: \
                 the range of motion widened by 20 deg",
                jn(i)
            ))
        }),
        end_stop_upper: RealArray<N> = t.real_array("end_stop_upper", |i| {
            Decl::parameter().typ("Angle").range(-PI, PI).desc(format!(
                "Upper end stop of joint {i} ({}) once its wall has broken; >= q_upper[{i}]. A placeholder: \
                 the range of motion widened by 20 deg",
                jn(i)
            ))
        }),
        broken_damping: RealArray<N> = t.real_array("broken_damping", |i| {
            Decl::parameter()
                .typ("RotationalDamping")
                .range(0.0, 1e4)
                .desc(format!(
                    "Residual damping of joint {i} ({}) once its wall has broken (the torn structures), \
                     tau = -broken_damping qd; a placeholder",
                    jn(i)
                ))
        }),
        break_time: RealArray<N> = t.real_array("break_time", |i| {
            Decl::output().typ("Time").desc(format!(
                "When joint {i} ({}) broke; 0 while broken[{i}] is false",
                jn(i)
            ))
        }),
        terminate_on_break: Boolean = t.boolean(
            "terminate_on_break",
            Decl::parameter().desc(
                "End the simulation at the first break: the step ends there with the outputs at the \
                 break and asks the master to stop (FMI 2.0 Co-Simulation: fmi2Discard with \
                 fmi2Terminated = true; FMI 3.0: terminateSimulation; Model Exchange: the event update's \
                 terminateSimulation). false: a broken joint goes on, held by its end stops",
            ),
        ),
        // The forces between device and limb.
        alas_lever_arm: Real = t.real(
            "alas.lever_arm",
            Decl::parameter().typ("Length").range(0.01, 0.5).desc(
                "Lever arm of each of the two ALAS cuffs: the distance between the two pads by \
                 which a cuff carries the ALAS torque onto its segment as a couple (pad force \
                 |alas_torque| / alas.lever_arm). A placeholder: 0.1 m, plausible 0.05..0.15 m",
            ),
        ),
        interface: InterfaceVars = InterfaceVars::declare(t),
        /// The parameter set (Integer store).
        parameter_set: Enumeration = fmi_core::parameter_set::declare(
            t,
            "The band routing and the toe's stiffness fitted to the paper's outcomes (Fig. 8's \
             steady state, the walking resistance x2 / x2.5 / x3 at 40 / 50 / 60 N)",
            "fmu-leg/README.md",
            PAPER_FIT,
            "paper_fit.toml",
        ),
        /// The body and what `scaling = from_body` derives from it.
        body: BodyVars = BodyVars::declare(t),
    }
}

fmi_core::variables! {
    /// The force of the leg device on the leg at one place where it acts, and its magnitude.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct PlaceVars;
    /// Declares `{name}_force[k]` and `{name}_force_magnitude`; `what` names the place.
    pub fn declare(t, name: &str, what: &str) {} {
        /// `{name}_force[k]`: the force on the limb, hip base frame (N).
        force: RealArray<3> = t.real_array(&format!("{name}_force"), |k| {
            Decl::output().typ("Force").desc(format!(
                "Force of the leg device on the leg at {what}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        /// `{name}_force_magnitude`: its magnitude (N).
        magnitude: Real = t.real(
            format!("{name}_force_magnitude"),
            Decl::output().typ("Force").desc(format!(
                "Magnitude of the leg device's force on the leg at {what}"
            )),
        ),
    }
}

fmi_core::variables! {
    /// One ALAS cuff: its two pads, the force on the limb at each, and their magnitude.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct CuffVars;
    /// Declares `{name}[p,k]`, `{name}_force[p,k]` and `{name}_force_magnitude`; `what`
    /// names the cuff.
    pub fn declare(t, name: &str, what: &str) {} {
        /// `{name}[p,k]`: pad p in the hip base frame (m).
        pads: RealMatrix<2, 3> = t.real_matrix(name, |p, k| {
            Decl::output().typ("Position").desc(format!(
                "Pad {p} of {what}, {} in the hip base frame",
                XYZ[k - 1]
            ))
        }),
        /// `{name}_force[p,k]`: the force on the limb at pad p, hip base frame (N).
        force: RealMatrix<2, 3> = t.real_matrix(&format!("{name}_force"), |p, k| {
            Decl::output().typ("Force").desc(format!(
                "Force of the leg device on the leg at pad {p} of {what}, {} in the hip base \
                 frame (the two pads' forces are opposite: a couple)",
                XYZ[k - 1]
            ))
        }),
        /// `{name}_force_magnitude`: the force at each pad (N).
        magnitude: Real = t.real(
            format!("{name}_force_magnitude"),
            Decl::output().typ("Force").desc(format!(
                "Magnitude of the leg device's force on the leg at each pad of {what}, \
                 |alas_torque| / alas.lever_arm"
            )),
        ),
    }
}

fmi_core::variables! {
    /// The forces between the device and the leg ([`crate::devices::Interface`]): per place
    /// where the device acts on the leg the force on the limb (hip base frame) and its
    /// magnitude, with the ALAS cuffs' pads (the other places' points are the outputs
    /// `sebs_waist`, `sebs_thigh`, `sebs_shank`, `sebs_foot`, `eapb_thigh`, `eapb_shank`).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct InterfaceVars;
    /// Declares them.
    pub fn declare(t) {} {
        /// The SEBS waist anchor.
        sebs_waist_anchor: PlaceVars = PlaceVars::declare(
            t,
            "sebs_waist_anchor",
            "the elastic band's waist anchor (on the pelvis; point sebs_waist)",
        ),
        /// The SEBS thigh guide.
        sebs_thigh_guide: PlaceVars = PlaceVars::declare(
            t,
            "sebs_thigh_guide",
            "the elastic band's thigh guide (the band on either side; point sebs_thigh)",
        ),
        /// The SEBS shank guide.
        sebs_shank_guide: PlaceVars = PlaceVars::declare(
            t,
            "sebs_shank_guide",
            "the elastic band's shank guide (the band on either side; point sebs_shank)",
        ),
        /// The SEBS foot anchor.
        sebs_foot_anchor: PlaceVars = PlaceVars::declare(
            t,
            "sebs_foot_anchor",
            "the elastic band's foot anchor (point sebs_foot)",
        ),
        /// The EAPB proximal anchor.
        eapb_thigh_anchor: PlaceVars = PlaceVars::declare(
            t,
            "eapb_thigh_anchor",
            "the EAP band's proximal anchor (point eapb_thigh)",
        ),
        /// The EAPB distal anchor.
        eapb_shank_anchor: PlaceVars = PlaceVars::declare(
            t,
            "eapb_shank_anchor",
            "the EAP band's distal anchor (point eapb_shank)",
        ),
        /// The ALAS cuff on the shank.
        alas_shank_cuff: CuffVars = CuffVars::declare(
            t,
            "alas_shank_cuff",
            "the ALAS cuff proximal of alas.joint (on the shank)",
        ),
        /// The ALAS cuff on the foot side.
        alas_foot_cuff: CuffVars = CuffVars::declare(
            t,
            "alas_foot_cuff",
            "the ALAS cuff distal of alas.joint (on the foot side)",
        ),
    }
}

impl PlaceVars {
    /// Writes the force of `c` and its magnitude.
    fn write(&self, v: &mut Values, c: &Contact) {
        self.force.set(v, c.force);
        self.magnitude.set(v, c.force.norm());
    }
}

impl InterfaceVars {
    /// Writes the forces between device and leg of `iface`.
    fn write(&self, v: &mut Values, iface: &Interface) {
        self.sebs_waist_anchor.write(v, &iface.sebs_waist_anchor);
        self.sebs_thigh_guide.write(v, &iface.sebs_thigh_guide);
        self.sebs_shank_guide.write(v, &iface.sebs_shank_guide);
        self.sebs_foot_anchor.write(v, &iface.sebs_foot_anchor);
        self.eapb_thigh_anchor.write(v, &iface.eapb_thigh_anchor);
        self.eapb_shank_anchor.write(v, &iface.eapb_shank_anchor);
        for (cuff, pads) in [
            (self.alas_shank_cuff, &iface.alas_shank_cuff),
            (self.alas_foot_cuff, &iface.alas_foot_cuff),
        ] {
            for (p, c) in pads.iter().enumerate() {
                cuff.pads.row(p).set(v, c.point);
                cuff.force.row(p).set(v, c.force);
            }
            cuff.magnitude.set(v, pads[0].force.norm());
        }
    }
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

/// The value references `h` holds, in declaration order (the Jacobian names its rows and
/// columns by reference).
fn refs<H: Handles>(h: &H) -> Vec<u32> {
    let mut spans = Vec::new();
    h.spans("", &mut spans);
    spans
        .into_iter()
        .flat_map(|(_, s)| s.vr..s.vr + s.len)
        .collect()
}

/// The value references of the rows and columns of the Leg's Jacobian
/// ([`Leg::jacobian`](fmi_core::Model::jacobian)): rows the state derivatives (`der(q[i])` is
/// `qd[i]`), the `NY` differentiated outputs in [`crate::model::output_names`] order and the
/// outputs with zero derivatives; columns the states and the Real inputs.
fn jacobian_references(r: &Vars) -> (Vec<u32>, Vec<u32>) {
    let f = &r.interface;
    let rows: Vec<u32> = [
        refs(&r.qd),
        refs(&r.der_qd),
        refs(&r.der_sebs_actuator_state),
        refs(&r.der_alas_torque),
        refs(&r.der_eapb_electrostatic_force),
        refs(&r.q),
        refs(&r.qd),
        refs(&r.tau_device),
        refs(&r.tau_passive),
        refs(&r.tau_wall),
        refs(&r.tau_wall_elastic),
        refs(&r.tau_ext),
        refs(&r.origin),
        refs(&r.orientation),
        refs(&r.band_length),
        refs(&r.band_extension),
        refs(&r.band_force),
        refs(&r.sma_force),
        refs(&r.sma_temperature),
        refs(&r.sma_martensite_fraction),
        refs(&r.sma_heating_power),
        refs(&r.sebs_actuator_state),
        refs(&r.alas_torque),
        refs(&r.eapb_force),
        refs(&r.eapb_electrostatic_force),
        refs(&r.sebs_foot),
        refs(&r.sebs_thigh),
        refs(&r.sebs_shank),
        refs(&r.eapb_thigh),
        refs(&r.eapb_shank),
        refs(&r.f_ext_position),
        refs(&r.e_kin),
        refs(&r.e_pot),
        // Each place's force, then its magnitude; each cuff's pads, forces, magnitude.
        refs(&f.sebs_waist_anchor),
        refs(&f.sebs_thigh_guide),
        refs(&f.sebs_shank_guide),
        refs(&f.sebs_foot_anchor),
        refs(&f.eapb_thigh_anchor),
        refs(&f.eapb_shank_anchor),
        refs(&f.alas_shank_cuff),
        refs(&f.alas_foot_cuff),
        refs(&r.sebs_waist),
        refs(&r.break_time),
    ]
    .concat();
    let cols: Vec<u32> = [
        refs(&r.q),
        refs(&r.qd),
        refs(&r.sebs_actuator_state),
        refs(&r.alas_torque),
        refs(&r.eapb_electrostatic_force),
        refs(&r.tau_human),
        refs(&r.band_force_command),
        refs(&r.alas_command),
        refs(&r.eapb_voltage),
        refs(&r.f_ext),
        refs(&r.f_ext_point),
    ]
    .concat();
    debug_assert_eq!(cols.len(), S + NU);
    (rows, cols)
}

/// The `paper_fit` parameter set: the band routing and the toe's stiffness fitted to the
/// paper's outcomes, written by
/// `scripts/paper_fit.py` (docs/paper_fit.md gives the fit, its command and its residuals).
pub const PAPER_FIT: &str = include_str!("../paper_fit.toml");

/// The fitted set, parsed once against the Leg's table and shipped defaults.
fn paper_fit() -> Result<&'static fmi_core::ParameterSet, String> {
    static SET: std::sync::OnceLock<Result<fmi_core::ParameterSet, String>> =
        std::sync::OnceLock::new();
    SET.get_or_init(|| {
        let mut t = Table::new();
        let _ = Vars::declare(&mut t);
        fmi_core::ParameterSet::parse(&t, Leg::PARAMETERS, "leg.toml", PAPER_FIT, "paper_fit.toml")
    })
    .as_ref()
    .map_err(Clone::clone)
}

fn v3(v: &Values, h: RealArray<3>) -> Vector3<f64> {
    h.get(v).into()
}

fn jv(v: &Values, h: RealArray<N>) -> JointVector {
    h.get(v).into()
}

/// The joint specs described by the parameters in `v` (no validation beyond limb's).
pub fn joint_specs(v: &Values, r: &Vars) -> [JointSpec; N] {
    core::array::from_fn(|i| {
        let inertia = LinkInertia::new(
            r.mass.at(i).get(v),
            v3(v, r.com.row(i)),
            Matrix3::from_diagonal(&v3(v, r.inertia.row(i))),
        );
        JointSpec::modified_dh(
            JOINT_NAMES[i],
            i.checked_sub(1),
            DhRow::new(
                r.dh_alpha.at(i).get(v),
                r.dh_a.at(i).get(v),
                r.dh_theta.at(i).get(v),
                r.dh_d.at(i).get(v),
            ),
            inertia,
        )
        .with_limits(
            JointLimits::new(r.q_lower.at(i).get(v), r.q_upper.at(i).get(v))
                .with_max_torque(r.break_torque.at(i).get(v)),
        )
        .with_armature(r.armature.at(i).get(v))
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
    vr: Vars,
    pub(crate) model: LegModel,
    pub(crate) inputs: Inputs,
    derived: crate::body::Derived,
}

impl Leg {
    /// The handles of the variables.
    pub fn vars(&self) -> &Vars {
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
    fn params(v: &Values, vr: &Vars) -> Result<(LegParams, crate::body::Derived), String> {
        let selected = fmi_core::parameter_set::select(v, vr.parameter_set, paper_fit)?;
        let scaled = crate::body::apply(&selected, vr)?;
        let v: &Values = &scaled;
        let derived = crate::body::Derived::read(v, vr);
        let specs = joint_specs(v, vr);
        let chain = Chain::<N>::new(&specs).map_err(|e| chain_error(&e))?;
        let link = |name: &str, h: Enumeration| -> Result<usize, String> {
            let l = h.get(v);
            if (1..=N as i32).contains(&l) {
                Ok(l as usize - 1)
            } else {
                Err(format!("{name}: {l} is outside the allowed range [1, {N}]"))
            }
        };
        let sebs = Sebs::new(&SebsSpec {
            waist_anchor: v3(v, vr.sebs_waist_anchor),
            thigh_guide: v3(v, vr.sebs_thigh_guide),
            shank_guide: v3(v, vr.sebs_shank_guide),
            foot_link: link("sebs.foot_link", vr.sebs_foot_link)?,
            foot_anchor: v3(v, vr.sebs_foot_anchor),
            rest_length: vr.sebs_rest_length.get(v),
            full_length: vr.sebs_full_length.get(v),
            heating_time: vr.sebs_heating_time.get(v),
            cooling_time: vr.sebs_cooling_time.get(v),
            max_force: vr.sebs_max_force.get(v),
        })?;
        let sebs = match vr.sebs_model.get(v) {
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
            vr.alas_heating_time.get(v),
            vr.alas_cooling_time.get(v),
            vr.alas_max_torque.get(v),
        )?
        .with_lever_arm(vr.alas_lever_arm.get(v))?;
        let eapb = Eapb::new(&EapbSpec {
            thigh_link: link("eapb.thigh_link", vr.eapb_thigh_link)?,
            thigh_anchor: v3(v, vr.eapb_thigh_anchor),
            shank_link: link("eapb.shank_link", vr.eapb_shank_link)?,
            shank_anchor: v3(v, vr.eapb_shank_anchor),
            stiffness: vr.eapb_stiffness.get(v),
            rest_length: vr.eapb_rest_length.get(v),
            gain: vr.eapb_gain.get(v),
            time_constant: vr.eapb_time_constant.get(v),
            max_voltage: vr.eapb_max_voltage.get(v),
        })?;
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
                terminate_on_break: vr.terminate_on_break.get(v),
                limits_enabled: vr.limits_enabled.get(v),
                max_step: vr.max_step.get(v),
                solver: if vr.solver.get(v) == SolverItem::DormandPrince as i32 {
                    Solver::Dopri5(vr.solver_tolerance.get(v))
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
    fn sma_wire(v: &Values, vr: &Vars) -> Result<SmaWire, String> {
        let spec = SmaWireSpec {
            diameter: vr.sebs_wire_diameter.get(v),
            density: vr.sebs_density.get(v),
            specific_heat: vr.sebs_specific_heat.get(v),
            latent_heat: vr.sebs_latent_heat.get(v),
            resistivity: vr.sebs_resistivity.get(v),
            heat_transfer: vr.sebs_heat_transfer.get(v),
            ambient_temperature: vr.sebs_ambient_temperature.get(v),
            martensite_finish: vr.sebs_martensite_finish.get(v),
            martensite_start: vr.sebs_martensite_start.get(v),
            austenite_start: vr.sebs_austenite_start.get(v),
            austenite_finish: vr.sebs_austenite_finish.get(v),
            max_current: vr.sebs_max_current.get(v),
            max_force: vr.sebs_max_force.get(v),
            force_band: vr.sebs_force_band.get(v),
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
        let l = r.f_ext_link.get(v);
        self.inputs = Inputs {
            tau_human: jv(v, r.tau_human),
            band_cmd: r.band_force_command.get(v),
            alas_cmd: r.alas_command.get(v),
            eapb_v: r.eapb_voltage.get(v),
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
        let r = *self.vars();
        for (i, der) in r.der_qd.iter().enumerate() {
            der.set(v, dx[N + i]);
        }
        r.der_sebs_actuator_state.set(v, dx[I_SEBS]);
        r.der_alas_torque.set(v, dx[I_ALAS]);
        r.der_eapb_electrostatic_force.set(v, dx[I_EAP]);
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
        r.q.set(v, q);
        r.qd.set(v, qd);
        r.tau_device.set(v, parts.device);
        r.tau_passive.set(v, parts.passive);
        r.tau_wall.set(v, parts.wall);
        r.tau_ext.set(v, parts.ext);
        r.damping.set(v, *damping);
        for i in 0..N {
            r.tau_wall_elastic.at(i).set(
                v,
                if self.model.limits_enabled() {
                    self.model.walls()[i].elastic_torque(q[i])
                } else {
                    0.0
                },
            );
            let jp = ws.joint_pose(i).unwrap_or(limb::Pose::identity());
            let lp = ws.link_pose(i).unwrap_or(limb::Pose::identity());
            r.origin.row(i).set(v, jp.translation);
            let quat = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                lp.rotation,
            ));
            r.orientation
                .row(i)
                .set(v, [quat.w, quat.i, quat.j, quat.k]);
        }
        r.band_length.set(v, parts.band.length);
        r.band_extension.set(v, parts.band.extension);
        r.band_force.set(v, parts.band.force);
        r.sma_force.set(v, self.model.sma_force());
        let sebs = self.model.sebs();
        let h = self.model.sma_history();
        let (temperature, martensite_fraction, heating_power) = match &sebs.wire {
            Some(w) => (
                x[I_SEBS],
                w.martensite_fraction(x[I_SEBS], h),
                w.heating_power(x[I_SEBS], h, self.inputs.band_cmd),
            ),
            None => {
                let max = r.sebs_max_force.get(v);
                let xi = if max > 0.0 {
                    1.0 - x[I_SEBS] / max
                } else {
                    1.0
                };
                (r.sebs_ambient_temperature.get(v), xi, 0.0)
            }
        };
        r.sma_temperature.set(v, temperature);
        r.sma_martensite_fraction.set(v, martensite_fraction);
        r.sma_heating_power.set(v, heating_power);
        r.alas_torque.set(v, x[I_ALAS]);
        r.sebs_actuator_state.set(v, x[I_SEBS]);
        r.eapb_force.set(v, parts.eap.tension);
        r.eapb_electrostatic_force.set(v, x[I_EAP]);
        r.sebs_waist.set(v, self.model.sebs().waist);
        r.sebs_foot.set(v, parts.band.foot);
        r.sebs_thigh.set(v, parts.band.thigh);
        r.sebs_shank.set(v, parts.band.shank);
        r.eapb_thigh.set(v, parts.eap.thigh);
        r.eapb_shank.set(v, parts.eap.shank);
        r.f_ext_position.set(v, parts.ext_point);

        r.interface.write(v, &self.model.interface(&parts));

        let (e_kin, e_pot) = self.model.energies_at_poses();
        r.e_kin.set(v, e_kin);
        r.e_pot.set(v, e_pot);
        for i in 0..N {
            r.limit_active.at(i).set(v, self.model.contact()[i]);
            r.broken.at(i).set(v, self.model.walls()[i].is_broken());
            r.break_time.at(i).set(v, self.model.break_time()[i]);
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

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        let vars = Vars::declare(t);
        // Per joint: break_torque - K |x| (the wall breaks), q - q_lower and q_upper - q
        // (contact begins or ends), the event functions of solver 2.
        t.model_exchange(3 * N);
        vars
    }

    fn new(vars: &Vars, v: &Values) -> Result<Self, String> {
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
            r.q.at(i).set(v, x[i]);
            r.qd.at(i).set(v, x[N + i]);
            r.broken.at(i).set(v, self.model.walls()[i].is_broken());
            r.break_time.at(i).set(v, self.model.break_time()[i]);
        }
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    /// [`Leg::dependencies`](Model::dependencies), computed by the test of the checked-in
    /// files (`STAMAS_BLESS=1 cargo test -p fmu-leg` writes it): the union over some 900
    /// Jacobians takes too long for every loaded library.
    const DEPENDENCIES: &'static str = include_str!("dependencies.txt");

    /// [`LegModel::jacobians`] (exact: `A` and `B` by the analytic rigid-body derivatives,
    /// `C` and `D` by forward-mode automatic differentiation) by value reference: rows the state derivatives in [`State`] order and the outputs in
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
        vars: &Vars,
        real: &std::collections::BTreeMap<u32, Vec<u32>>,
    ) -> Vec<(&'static str, Vec<u32>)> {
        let f_ext: Vec<u32> = (0..3)
            .flat_map(|k| [vars.f_ext.at(k).vr(), vars.f_ext_point.at(k).vr()])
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
    fn dependencies(vars: &Vars, v: &Values) -> Result<fmi_core::Jacobian, String> {
        let r = *vars;
        let mut configs = vec![v.clone()];
        for (h, values) in [
            (r.sebs_model, 1..=2),
            (r.alas_joint, 1..=N as i32),
            (r.sebs_foot_link, 1..=N as i32),
            (r.eapb_thigh_link, 1..=N as i32),
            (r.eapb_shank_link, 1..=N as i32),
        ] {
            for x in values {
                let mut c = v.clone();
                h.set(&mut c, x);
                configs.push(c);
            }
        }
        for on in [false, true] {
            let mut c = v.clone();
            r.limits_enabled.set(&mut c, on);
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
                    r.tau_human.at(i).set(&mut c, uniform(-5.0, 5.0));
                }
                r.band_force_command.set(&mut c, uniform(10.0, 150.0));
                r.alas_command.set(&mut c, uniform(-4.0, 4.0));
                r.eapb_voltage.set(&mut c, uniform(100.0, 5000.0));
                for i in 0..3 {
                    r.f_ext.at(i).set(&mut c, uniform(-30.0, 30.0));
                    r.f_ext_point.at(i).set(&mut c, uniform(-0.1, 0.1));
                }
                r.f_ext_link.set(&mut c, (link % (N + 1)) as i32);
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
