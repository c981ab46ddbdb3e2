//! The leg's physics, free of FMI: the parameters ([`LegParams`]), the inputs held over a
//! step ([`Inputs`]), the right-hand side of equation (1) with the device and the walls, and
//! the model with its state and its two integrators ([`LegModel`]).

use crate::devices::{Alas, BandLine, EapLine, Eapb, Interface, Sebs};
use crate::devices::{SHANK, THIGH};
use limb::{
    crba, effective_inertia, factor_mass_matrix_at_poses, forward_dynamics_at_poses_with,
    forward_kinematics, forward_kinematics_if_changed, grid_steps, kinetic_energy_at_poses,
    point_force_to_joint_torques, rk4_grid, Chain, Dopri5, Dopri5Options, Dopri5Outcome, JointWall,
    LinkForce, OdeSystem, SmaHistory, Workspace,
};
use nalgebra::{SVector, Vector3};

mod derivatives;
pub use derivatives::{
    input_vector, output_names, Jacobians, StateJacobians, INPUT_NAMES, NU, NY, STATE_NAMES,
};

/// Number of joints.
pub const N: usize = limb::leg::JOINTS;
/// Number of continuous states: `q` (8), `qd` (8), SEBS actuator state, ALAS torque, EAP
/// electrostatic force.
pub const S: usize = 19;
/// State index of the SEBS actuator state: the SMA wire temperature (K) with the phase-fraction
/// model, the band's SMA force `F_sma` (N) with the lag ([`crate::devices::SmaModel`]).
pub const I_SEBS: usize = 16;
/// State index of the ALAS torque.
pub const I_ALAS: usize = 17;
/// State index of the EAP band's electrostatic (Maxwell) force.
pub const I_EAP: usize = 18;

/// Wall damping as a fraction of the critical damping of the joint's effective inertia
/// `1 / (M^-1)_ii` at the current pose (`limb::JointWall`): critical.
pub const WALL_DAMPING_RATIO: f64 = 1.0;

/// Joint names in Table I order (`limb::leg::JOINT_NAMES`, the one copy).
pub use limb::leg::JOINT_NAMES;

/// Joint state vector.
pub type JointVector = SVector<f64, N>;
/// Full continuous state.
pub type State = SVector<f64, S>;

/// The integrator inside a step (parameter `solver`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Solver {
    /// 1: classical RK4 on the fixed grid of `max_step`.
    Rk4,
    /// 2: adaptive Dormand–Prince 5(4), relative tolerance given, steps up to `max_step`, wall
    /// contacts and breaks located as events.
    Dopri5(f64),
}

/// Most wall events (contacts, releases, breaks) solver 2 stops at within one communication
/// step before it gives up (a chattering contact).
const MAX_EVENTS_PER_STEP: usize = 100_000;

/// What the parameters describe: the chain (Table I/II), the passive joints, the walls, the
/// integrator and the device.
#[derive(Clone, Debug)]
pub struct LegParams {
    /// The kinematic chain with its inertias and limits (break torques in `max_torque`).
    pub chain: Chain<N>,
    /// Gravity in the hip base frame (m/s^2).
    pub gravity: Vector3<f64>,
    /// Passive joint stiffness `k_i` (N.m/rad).
    pub stiffness: JointVector,
    /// Passive damping as a fraction of critical, `zeta_i`.
    pub damping_ratio: JointVector,
    /// Rest angles of the passive springs (rad).
    pub q_relaxed: JointVector,
    /// Initial angles (rad).
    pub q_start: JointVector,
    /// Initial velocities (rad/s).
    pub qd_start: JointVector,
    /// Wall stiffness `K_i` (N.m/rad).
    pub wall_stiffness: JointVector,
    /// Lower end stops of the broken joints (rad; `<=` the walls' lower limits).
    pub end_stop_lower: JointVector,
    /// Upper end stops of the broken joints (rad; `>=` the walls' upper limits).
    pub end_stop_upper: JointVector,
    /// Residual damping of the broken joints (N.m.s/rad).
    pub broken_damping: JointVector,
    /// Whether a step ends at the first break ([`StepStop::Break`]).
    pub terminate_on_break: bool,
    /// Whether the walls act.
    pub limits_enabled: bool,
    /// Largest internal step (s).
    pub max_step: f64,
    /// The integrator.
    pub solver: Solver,
    /// The elastic band.
    pub sebs: Sebs,
    /// The ankle actuation.
    pub alas: Alas,
    /// The EAP band.
    pub eapb: Eapb,
}

/// Inputs held over a communication step.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    /// Human joint torques (N.m).
    pub tau_human: JointVector,
    /// Commanded band force (N).
    pub band_cmd: f64,
    /// Commanded ALAS torque (N.m).
    pub alas_cmd: f64,
    /// EAP band voltage (V).
    pub eapb_v: f64,
    /// Link (index) the external force acts on, if any.
    pub f_ext_link: Option<usize>,
    /// External force in the hip base frame (N).
    pub f_ext: Vector3<f64>,
    /// Its attack point in the frame of `f_ext_link` (m).
    pub f_ext_point: Vector3<f64>,
}

/// Everything one evaluation of the right-hand side computes besides the acceleration: the
/// joint torques by source and the device geometry.
#[derive(Clone, Copy, Debug, Default)]
pub struct Parts {
    /// Device torque (SEBS + ALAS + EAPB); from `Rhs::loads` the ALAS part only.
    pub device: JointVector,
    /// Passive spring-damper torque.
    pub passive: JointVector,
    /// Wall torque.
    pub wall: JointVector,
    /// Torque of the external force; zero from `Rhs::loads`.
    pub ext: JointVector,
    /// The SEBS band.
    pub band: BandLine,
    /// The EAPB band.
    pub eap: EapLine,
    /// Attack point of the external force in the hip base frame (zero without one).
    pub ext_point: Vector3<f64>,
}

/// The constant model data derived from the parameters.
#[derive(Clone, Debug)]
pub(crate) struct Constants {
    pub(crate) gravity: Vector3<f64>,
    mass_com: [(f64, Vector3<f64>); N],
    stiffness: JointVector,
    q_relaxed: JointVector,
    pub(crate) damping: JointVector,
    pub(crate) limits_enabled: bool,
    terminate_on_break: bool,
    max_step: f64,
    pub(crate) solver: Solver,
    pub(crate) sebs: Sebs,
    alas: Alas,
    eapb: Eapb,
}

/// The ODE right-hand side over one communication step.
pub(crate) struct Rhs<'a> {
    pub(crate) chain: &'a Chain<N>,
    pub(crate) ws: &'a mut Workspace<N>,
    pub(crate) p: &'a Constants,
    u: &'a Inputs,
    walls: &'a mut [JointWall; N],
    /// The SMA wire's transformation history: constant during a step, updated after it.
    sma: &'a mut SmaHistory,
}

/// The forces the leg's environment applies to its links at one state: the SEBS band on the
/// foot and its two guides, the EAPB band on shank and thigh (equal and opposite), the
/// external force.
#[derive(Clone, Copy, Debug, Default)]
struct LinkLoads {
    /// `[sebs on the foot, sebs on the shank guide, sebs on the thigh guide, eapb on the
    /// shank, eapb on the thigh, external]`; the last is used only when `count == 6`.
    forces: [LinkForce; 6],
    count: usize,
}

/// Number of device forces in [`LinkLoads`] (the external force comes after them).
const DEVICE_FORCES: usize = 5;

impl Rhs<'_> {
    /// Kinematics (into `self.ws`), the joint-space torques (human, ALAS, passive, wall), the
    /// forces on links and the [`Parts`] at state `x` (their `device` holds ALAS only and their
    /// `ext` is zero: [`Rhs::torques`] adds the link forces' torques). Inlined, so that the
    /// derivative, which drops the parts, does not store them.
    #[inline(always)]
    fn loads(&mut self, x: &State) -> (JointVector, LinkLoads, Parts) {
        let (p, u) = (self.p, self.u);
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        // (The first RK4 stage is the state the last outputs were computed at: its poses are
        // still in the workspace.)
        forward_kinematics_if_changed(self.chain, self.ws, &q);
        let ws = &*self.ws;
        let band = p.sebs.line(ws, p.sebs.sma_force(x[I_SEBS], self.sma));
        let eap = p.eapb.line(ws, x[I_EAP]);
        let mut loads = LinkLoads {
            forces: [
                LinkForce {
                    link: p.sebs.foot_link,
                    point: p.sebs.foot_anchor,
                    force: band.vector,
                },
                LinkForce {
                    link: SHANK,
                    point: p.sebs.shank_guide,
                    force: band.shank_vector,
                },
                LinkForce {
                    link: THIGH,
                    point: p.sebs.thigh_guide,
                    force: band.thigh_vector,
                },
                LinkForce {
                    link: p.eapb.shank_link,
                    point: p.eapb.shank_anchor,
                    force: eap.vector,
                },
                LinkForce {
                    link: p.eapb.thigh_link,
                    point: p.eapb.thigh_anchor,
                    force: -eap.vector,
                },
                LinkForce::default(),
            ],
            count: DEVICE_FORCES,
        };
        // External force.
        let mut ext_point = Vector3::zeros();
        if let Some(l) = u.f_ext_link {
            ext_point = ws.point_position(l, &u.f_ext_point).unwrap_or_default();
            loads.forces[DEVICE_FORCES] = LinkForce {
                link: l,
                point: u.f_ext_point,
                force: u.f_ext,
            };
            loads.count = DEVICE_FORCES + 1;
        }
        // Passive joints (the walls need the mass matrix: `Rhs::wall_torques`).
        let passive = -p.stiffness.component_mul(&(q - p.q_relaxed)) - p.damping.component_mul(&qd);
        // ALAS: torque across the ankle ab/adduction joint.
        let mut alas = JointVector::zeros();
        alas[p.alas.joint] = x[I_ALAS];
        // The broken joints' residual damping (no mass matrix needed): part of the wall torque.
        let mut residual = JointVector::zeros();
        if p.limits_enabled {
            for i in 0..N {
                residual[i] = self.walls[i].residual_torque(qd[i]);
            }
        }
        let parts = Parts {
            device: alas,
            passive,
            wall: residual,
            ext: JointVector::zeros(),
            band,
            eap,
            ext_point,
        };
        (u.tau_human + alas + passive + residual, loads, parts)
    }

    /// Whether any standing wall is penetrated at `q` (only then do the walls need the mass
    /// matrix).
    fn any_contact(&self, q: &JointVector) -> bool {
        self.p.limits_enabled && (0..N).any(|i| self.walls[i].penetration(q[i]) != 0.0)
    }

    /// Wall torques at `(q, qd)` (a broken joint's: its end stops'), each damped critically
    /// against its joint's effective inertia `1 / (M^-1)_ii` from the Cholesky factor in `ws`
    /// (computed only for joints in contact).
    fn wall_torques(
        walls: &[JointWall; N],
        ws: &Workspace<N>,
        q: &JointVector,
        qd: &JointVector,
    ) -> JointVector {
        let mut wall = JointVector::zeros();
        for i in 0..N {
            if walls[i].penetration(q[i]) != 0.0 {
                wall[i] = walls[i].torque(q[i], qd[i], effective_inertia(ws, i));
            }
        }
        wall
    }

    /// [`Rhs::loads`] with the link forces mapped to joint torques (`J^T f`, added to the
    /// parts' `device` and `ext`): the total joint torque and the parts.
    pub(crate) fn torques(&mut self, x: &State) -> (JointVector, Parts) {
        let (mut tau, loads, mut parts) = self.loads(x);
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        if self.any_contact(&q) && factor_mass_matrix_at_poses(self.chain, self.ws) {
            let wall = Rhs::wall_torques(self.walls, self.ws, &q, &qd);
            parts.wall += wall;
            tau += wall;
        }
        let ws = &*self.ws;
        let mut bands = JointVector::zeros();
        for f in &loads.forces[..DEVICE_FORCES] {
            point_force_to_joint_torques(self.chain, ws, f.link, &f.point, &f.force, &mut bands);
        }
        let mut ext = JointVector::zeros();
        if loads.count > DEVICE_FORCES {
            let f = &loads.forces[DEVICE_FORCES];
            point_force_to_joint_torques(self.chain, ws, f.link, &f.point, &f.force, &mut ext);
        }
        // `tau` holds ALAS already, as `parts.device` does.
        parts.device += bands;
        parts.ext = ext;
        (tau + bands + ext, parts)
    }
}

impl OdeSystem<S> for Rhs<'_> {
    /// Solver 2's events, three per joint: `break_torque - K |x|` (the wall breaks on its
    /// elastic torque; 1 once broken), `q - q_lower` and `q_upper - q` (contact begins or ends;
    /// once broken, at the end stops; 1 for an infinite limit).
    fn event_count(&self) -> usize {
        if self.p.limits_enabled {
            3 * N
        } else {
            0
        }
    }

    fn events(&mut self, _t: f64, x: &State, g: &mut [f64; limb::MAX_EVENTS]) {
        let finite_or_one = |d: f64| if d.is_finite() { d } else { 1.0 };
        for (i, w) in self.walls.iter().enumerate() {
            let q = x[i];
            let (lower, upper) = w.limits();
            g[3 * i] = finite_or_one(w.break_function(q));
            g[3 * i + 1] = finite_or_one(q - lower);
            g[3 * i + 2] = finite_or_one(upper - q);
        }
    }

    /// `qdd` by [`limb::forward_dynamics_at_poses_with`] with the link forces entering the
    /// RNEA directly and the wall torques formed once the mass matrix is factorised (the same
    /// as `M^-1 (tau_total - C qd - g)` with [`Rhs::torques`]; a unit test checks it).
    fn derivative(&mut self, _t: f64, x: &State, dx: &mut State) -> Result<(), &'static str> {
        let (tau, loads, _) = self.loads(x);
        let q: JointVector = x.fixed_rows::<N>(0).into_owned();
        let qd: JointVector = x.fixed_rows::<N>(N).into_owned();
        let contact = self.any_contact(&q);
        let walls: &[JointWall; N] = &*self.walls;
        let (qdd, _) = forward_dynamics_at_poses_with(
            self.chain,
            self.ws,
            &qd,
            &tau,
            &loads.forces[..loads.count],
            &self.p.gravity,
            |ws| {
                if contact {
                    Rhs::wall_torques(walls, ws, &q, &qd)
                } else {
                    JointVector::zeros()
                }
            },
        )
        .ok_or("mass matrix not positive-definite or accelerations not finite")?;
        dx.fixed_rows_mut::<N>(0).copy_from(&qd);
        dx.fixed_rows_mut::<N>(N).copy_from(&qdd);
        let (p, u) = (self.p, self.u);
        dx[I_SEBS] = p
            .sebs
            .actuator_rate(u.band_cmd, x[I_SEBS], self.sma)
            .ok_or("SMA wire temperature rate not finite")?;
        // The ALAS lag acts on the torque magnitude: heating while |tau| grows.
        dx[I_ALAS] = p.alas.rate(u.alas_cmd, x[I_ALAS]);
        dx[I_EAP] = p.eapb.eap.derivative_at(u.eapb_v, x[I_EAP]);
        Ok(())
    }
}

/// The leg: constant chain and model data, workspace, state, the live walls (the only
/// copy: a wall that breaks stays broken until the model is rebuilt or a state is loaded) with
/// the times they broke, and the SMA wire's transformation history (discrete state next to
/// the continuous `x`).
#[derive(Clone, Debug)]
pub struct LegModel {
    pub(crate) chain: Chain<N>,
    pub(crate) ws: Workspace<N>,
    pub(crate) p: Constants,
    pub(crate) x: State,
    pub(crate) walls: [JointWall; N],
    pub(crate) contact: [bool; N],
    /// When each wall broke (s); 0 while it stands.
    pub(crate) break_time: [f64; N],
    pub(crate) sma: SmaHistory,
}

/// Where a step of [`LegModel::step`] or [`LegModel::step_until_event`] ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepStop {
    /// At `t + h`.
    End,
    /// At a wall event inside the step (solver 2, [`LegModel::step_until_event`]).
    Event(f64),
    /// At the first break, with `terminate_on_break` (solver 2: located; solver 1: at the end of
    /// the internal step in which it broke).
    Break(f64),
}

impl LegModel {
    /// The model at its initial state `[q_start; qd_start; s_0; 0; 0]` (`s_0`: the SEBS
    /// actuator's start, a cold martensitic wire or zero force), walls standing: the damping
    /// `d_i = zeta_i 2 sqrt(k_i M_ii(q_start))` from the mass matrix at `q_start`; the walls
    /// are damped critically against the effective inertia at the current pose
    /// ([`WALL_DAMPING_RATIO`]).
    pub fn new(p: LegParams) -> Result<Self, String> {
        let chain = p.chain;
        let mut ws = Workspace::<N>::new();
        let m = crba(&chain, &mut ws, &p.q_start);
        let mut damping = JointVector::zeros();
        let mut walls = [JointWall::new(0.0, 0.0, 1.0, 0.0, 1.0).map_err(|e| e.to_string())?; N];
        for i in 0..N {
            let mii = m[(i, i)];
            damping[i] = limb::damping_from_ratio(p.damping_ratio[i], p.stiffness[i], mii)
                .map_err(|e| format!("damping of joint {}: {e}", i + 1))?;
            let k = p.wall_stiffness[i];
            let j = i + 1;
            walls[i] = JointWall::from_limits(&chain.all_limits()[i], k, WALL_DAMPING_RATIO)
                .map_err(|e| format!("wall_stiffness[{j}]: {e}"))?
                .with_broken_joint(
                    p.end_stop_lower[i],
                    p.end_stop_upper[i],
                    p.broken_damping[i],
                )
                .map_err(|e| match e.field {
                    "end_lower" => format!(
                        "end_stop_lower[{j}] = {} must be <= q_lower[{j}] = {}",
                        e.value,
                        chain.all_limits()[i].lower
                    ),
                    "end_upper" => format!(
                        "end_stop_upper[{j}] = {} must be >= q_upper[{j}] = {}",
                        e.value,
                        chain.all_limits()[i].upper
                    ),
                    _ => format!("broken_damping[{j}]: {e}"),
                })?;
        }
        let specs = chain.specs();
        let constants = Constants {
            gravity: p.gravity,
            mass_com: core::array::from_fn(|i| (specs[i].inertia.mass, specs[i].inertia.com)),
            stiffness: p.stiffness,
            q_relaxed: p.q_relaxed,
            damping,
            limits_enabled: p.limits_enabled,
            terminate_on_break: p.terminate_on_break,
            max_step: p.max_step,
            solver: p.solver,
            sebs: p.sebs,
            alas: p.alas,
            eapb: p.eapb,
        };
        let mut x = State::zeros();
        x.fixed_rows_mut::<N>(0).copy_from(&p.q_start);
        x.fixed_rows_mut::<N>(N).copy_from(&p.qd_start);
        x[I_SEBS] = constants.sebs.actuator_start();
        Ok(LegModel {
            chain,
            ws: Workspace::new(),
            p: constants,
            x,
            walls,
            contact: [false; N],
            break_time: [0.0; N],
            sma: SmaHistory::MARTENSITE,
        })
    }

    /// The chain built from the parameters.
    pub fn chain(&self) -> &Chain<N> {
        &self.chain
    }

    /// The workspace: the poses of the last evaluation.
    pub fn workspace(&self) -> &Workspace<N> {
        &self.ws
    }

    /// The continuous state `[q; qd; s_sebs; tau_alas; F_eap]` (`s_sebs`: see [`I_SEBS`]).
    pub fn state(&self) -> &State {
        &self.x
    }

    /// The SMA wire's transformation history (unused by the lag).
    pub fn sma_history(&self) -> &SmaHistory {
        &self.sma
    }

    /// The band's SMA force `F_sma` (N) at the current state.
    pub fn sma_force(&self) -> f64 {
        self.p.sebs.sma_force(self.x[I_SEBS], &self.sma)
    }

    /// The walls (with their broken flags).
    pub fn walls(&self) -> &[JointWall; N] {
        &self.walls
    }

    /// Whether each joint is against a wall (a broken joint: against an end stop), as of the
    /// last wall update.
    pub fn contact(&self) -> &[bool; N] {
        &self.contact
    }

    /// When each wall broke (s); 0 while it stands ([`JointWall::is_broken`] tells which).
    pub fn break_time(&self) -> &[f64; N] {
        &self.break_time
    }

    /// Whether the walls act (parameter `limits_enabled`).
    pub fn limits_enabled(&self) -> bool {
        self.p.limits_enabled
    }

    /// Passive damping `d_i` (N.m.s/rad).
    pub fn damping(&self) -> &JointVector {
        &self.p.damping
    }

    /// The elastic band's parameters.
    pub fn sebs(&self) -> &Sebs {
        &self.p.sebs
    }

    /// Replaces the state, the walls' broken flags, break times and contacts and the SMA
    /// history (a loaded FMU state).
    pub fn restore(
        &mut self,
        x: State,
        broken: [bool; N],
        break_time: [f64; N],
        contact: [bool; N],
        sma: SmaHistory,
    ) {
        self.x = x;
        self.sma = sma;
        for (w, b) in self.walls.iter_mut().zip(broken) {
            w.set_broken(b);
        }
        self.break_time = break_time;
        self.contact = contact;
    }

    pub(crate) fn rhs<'a>(&'a mut self, u: &'a Inputs) -> Rhs<'a> {
        Rhs {
            chain: &self.chain,
            ws: &mut self.ws,
            p: &self.p,
            u,
            walls: &mut self.walls,
            sma: &mut self.sma,
        }
    }

    /// The joint torques by source and the device geometry at the current state (runs the
    /// kinematics, so [`LegModel::workspace`] then holds the current poses).
    pub fn parts(&mut self, u: &Inputs) -> Parts {
        let x = self.x;
        self.rhs(u).torques(&x).1
    }

    /// The forces between the device and the leg ([`Interface`]) at the current state, from
    /// the device geometry in `parts` (those of [`LegModel::parts`] at the current state,
    /// whose kinematics the workspace still holds).
    pub fn interface(&self, parts: &Parts) -> Interface {
        let [sebs_waist_anchor, sebs_thigh_guide, sebs_shank_guide, sebs_foot_anchor] =
            self.p.sebs.contacts(&parts.band);
        let [eapb_thigh_anchor, eapb_shank_anchor] = self.p.eapb.contacts(&parts.eap);
        let (alas_shank_cuff, alas_foot_cuff) =
            self.p.alas.cuffs(&self.chain, &self.ws, self.x[I_ALAS]);
        Interface {
            sebs_waist_anchor,
            sebs_thigh_guide,
            sebs_shank_guide,
            sebs_foot_anchor,
            eapb_thigh_anchor,
            eapb_shank_anchor,
            alas_shank_cuff,
            alas_foot_cuff,
        }
    }

    /// Updates the walls at the current state and time `t`: breaks (with their time),
    /// contact changes; `event` gets a message naming the joint for each. Returns whether a
    /// wall broke.
    pub fn supervise(&mut self, t: f64, event: &mut dyn FnMut(&str)) -> bool {
        let mut sv = Supervisor {
            p: &self.p,
            walls: &mut self.walls,
            contact: &mut self.contact,
            break_time: &mut self.break_time,
        };
        sv.update(&self.x, t, event)
    }

    /// Advances the state over `[t, t + h]` with the inputs `u` held, by the parameters'
    /// solver; the walls are updated on the way (`event` gets their messages). With
    /// `terminate_on_break` the step ends at the first break ([`StepStop::Break`]), else at `t + h`.
    /// On `Err` the state, the walls and the contacts are where they were at `t`.
    pub fn step(
        &mut self,
        u: &Inputs,
        t: f64,
        h: f64,
        event: &mut dyn FnMut(&str),
    ) -> Result<StepStop, String> {
        self.step_impl(u, t, h, event, false)
    }

    /// As [`LegModel::step`], but with solver 2 the step ends at the first wall event inside
    /// `(t, t + h)` (a contact, a release or a break, located by Dopri5 to its event
    /// tolerance): returns [`StepStop::Event`] (a break with `terminate_on_break`:
    /// [`StepStop::Break`]) with the state, the walls and the SMA history those at the event;
    /// [`StepStop::End`] when the step reached `t + h`. Solver 1 takes the full step unless it
    /// stops at a break (its walls are updated on its grid, not located).
    pub fn step_until_event(
        &mut self,
        u: &Inputs,
        t: f64,
        h: f64,
        event: &mut dyn FnMut(&str),
    ) -> Result<StepStop, String> {
        self.step_impl(u, t, h, event, true)
    }

    fn step_impl(
        &mut self,
        u: &Inputs,
        t: f64,
        h: f64,
        event: &mut dyn FnMut(&str),
        stop_at_event: bool,
    ) -> Result<StepStop, String> {
        let mut stopped = StepStop::End;
        if h > 0.0 {
            // Either integrator leaves the state where it was at `t` if it fails.
            let saved = (self.x, self.walls, self.contact, self.break_time, self.sma);
            let res = match self.p.solver {
                Solver::Rk4 => self.step_rk4(u, t, h, event),
                Solver::Dopri5(rtol) => self.step_adaptive(u, t, h, rtol, event, stop_at_event),
            };
            match res {
                Ok(s) => stopped = s,
                Err(e) => {
                    (self.x, self.walls, self.contact, self.break_time, self.sma) = saved;
                    return Err(e);
                }
            }
        }
        Ok(stopped)
    }

    /// Solver 1 over `[t, t + h]`: [`limb::rk4_grid`] step by step on the grid of
    /// [`limb::grid_steps`] (`ceil(h / max_step)` equal steps up to a relative 1e-9; a
    /// non-finite step is refused), the walls and the SMA history updated after each step; with
    /// `terminate_on_break` it ends after the step in which a wall broke. On `Err` the caller
    /// restores the walls and the history.
    fn step_rk4(
        &mut self,
        u: &Inputs,
        t: f64,
        h: f64,
        event: &mut dyn FnMut(&str),
    ) -> Result<StepStop, String> {
        let n = grid_steps(h, self.p.max_step).map_err(|e| {
            format!(
                "communication step {h} s with max_step {} s: {e}",
                self.p.max_step
            )
        })?;
        let mut x = self.x;
        let (contact, break_time) = (&mut self.contact, &mut self.break_time);
        let mut rhs = Rhs {
            chain: &self.chain,
            ws: &mut self.ws,
            p: &self.p,
            u,
            walls: &mut self.walls,
            sma: &mut self.sma,
        };
        // One grid step at a time (the same grid and times as one rk4_grid call over all n), so
        // that a break can end the step.
        let dt = h / n.max(1) as f64;
        let mut stop = StepStop::End;
        for k in 0..n.max(1) {
            let tk = t + k as f64 * dt;
            let mut broke = false;
            rk4_grid(&mut rhs, tk, &mut x, dt, 1, |rhs, y| {
                rhs.p.sebs.settle(y[I_SEBS], rhs.sma);
                let mut sv = Supervisor {
                    p: rhs.p,
                    walls: rhs.walls,
                    contact,
                    break_time,
                };
                broke = sv.update(y, t + (k + 1) as f64 * dt, event);
            })
            .map_err(|e| format!("integration failed: {e}"))?;
            if broke && self.p.terminate_on_break {
                stop = StepStop::Break(t + (k + 1) as f64 * dt);
                break;
            }
        }
        self.x = x;
        Ok(stop)
    }

    /// Solver 2 over `[t, t + h]`: Dormand–Prince 5(4) from a fresh step-size estimate (no
    /// hidden integrator state carries over between steps), stopping at every wall event to
    /// update the walls (breaks, contact messages) and going on; the SMA history is updated at
    /// those stops and at the step's end (the kinetics is exact along a monotone temperature;
    /// a reversal inside one communication step is seen at its end). With `stop_at_event` it
    /// returns at the first event instead, with its time. On `Err` the caller restores the
    /// state.
    fn step_adaptive(
        &mut self,
        u: &Inputs,
        t: f64,
        h: f64,
        rtol: f64,
        event: &mut dyn FnMut(&str),
        stop_at_event: bool,
    ) -> Result<StepStop, String> {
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
        let mut dp = Dopri5::new(opts).map_err(|e| format!("solver 2: {e}"))?;
        let t_end = t + h;
        let (mut tt, mut x) = (t, self.x);
        for _ in 0..MAX_EVENTS_PER_STEP {
            let out = dp
                .integrate(&mut self.rhs(u), &mut tt, &mut x, t_end)
                .map_err(|e| format!("integration failed: {e}"))?;
            self.x = x;
            self.p.sebs.settle(self.x[I_SEBS], &mut self.sma);
            let broke = self.supervise(tt, event);
            if broke && self.p.terminate_on_break {
                return Ok(StepStop::Break(tt));
            }
            if out == Dopri5Outcome::Reached {
                return Ok(StepStop::End);
            }
            if stop_at_event {
                return Ok(StepStop::Event(tt));
            }
        }
        Err(format!(
            "solver 2 stopped at more than {MAX_EVENTS_PER_STEP} wall events in the step from {t} by {h}"
        ))
    }

    /// The right-hand side `dx/dt` of equation (1) with the devices and the walls at time `t`,
    /// the current state and the inputs `u` held: the function both integrators of
    /// [`LegModel::step`] integrate (and a Model Exchange master).
    pub fn derivative(&mut self, u: &Inputs, t: f64, dx: &mut State) -> Result<(), String> {
        let x = self.x;
        self.rhs(u)
            .derivative(t, &x, dx)
            .map_err(|e| format!("right-hand side: {e}"))
    }

    /// The walls' event functions at the current state, three per joint (solver 2's:
    /// `break_torque - K |x|`, `q - q_lower`, `q_upper - q`; for a broken joint 1, `q -
    /// end_stop_lower`, `end_stop_upper - q`; all 1 while the walls do not act), into
    /// `g[..3 N]`.
    pub fn event_functions(&mut self, u: &Inputs, t: f64, g: &mut [f64]) {
        if !self.p.limits_enabled {
            g.fill(1.0);
            return;
        }
        let x = self.x;
        let mut all = [0.0; limb::MAX_EVENTS];
        self.rhs(u).events(t, &x, &mut all);
        let n = g.len().min(3 * N);
        g[..n].copy_from_slice(&all[..n]);
    }

    /// Replaces the continuous state (a Model Exchange master's); refused, with nothing
    /// changed, if the SMA wire temperature is not positive.
    pub fn set_state(&mut self, x: State) -> Result<(), String> {
        if self.p.sebs.wire.is_some() && x[I_SEBS] <= 0.0 {
            return Err(format!(
                "SMA wire temperature {} K is not positive",
                x[I_SEBS]
            ));
        }
        self.x = x;
        Ok(())
    }

    /// The event update at the current state and time `t`: the SMA history settles, the walls
    /// break or change contact ([`LegModel::supervise`]). Returns whether the master should
    /// end the simulation: a wall broke and `terminate_on_break` is set.
    pub fn event_update(&mut self, t: f64, event: &mut dyn FnMut(&str)) -> bool {
        self.p.sebs.settle(self.x[I_SEBS], &mut self.sma);
        self.supervise(t, event) && self.p.terminate_on_break
    }

    /// After an accepted integrator step: the SMA history settles (as after each step of
    /// solver 1); returns whether a wall would break or change contact at the current state,
    /// which needs an event update (a master that located its event indicators' zeros finds
    /// none pending).
    pub fn completed_step(&mut self) -> bool {
        self.p.sebs.settle(self.x[I_SEBS], &mut self.sma);
        if !self.p.limits_enabled {
            return false;
        }
        (0..N).any(|i| {
            let w = &self.walls[i];
            let q = self.x[i];
            w.break_function(q) < 0.0 || (w.penetration(q) != 0.0) != self.contact[i]
        })
    }

    /// Kinetic and potential energy `(E_kin, E_pot)` at the current state (J); `E_pot` is
    /// gravity (zero at the hip origin) plus the joint springs plus the walls' springs (a
    /// broken joint's: its end stops') plus the EAP band's elastic energy.
    pub fn energies(&mut self) -> (f64, f64) {
        let q: JointVector = self.x.fixed_rows::<N>(0).into_owned();
        forward_kinematics(&self.chain, &mut self.ws, &q);
        self.energies_at_poses()
    }

    /// [`LegModel::energies`] using the link poses already in the workspace (those of the
    /// current `q`, e.g. after [`LegModel::parts`]): `E_pot` gravity part `-sum_i m_i g . c_i`
    /// with `c_i` the centre of mass in the hip frame.
    pub fn energies_at_poses(&mut self) -> (f64, f64) {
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
            if self.p.limits_enabled {
                e += 0.5 * self.walls[i].stiffness * self.walls[i].penetration(q[i]).powi(2);
            }
        }
        // The EAP band's elastic energy at its current electrostatic force F_M (conservative
        // while F_M is constant): 1/2 k max(0, L - L_0 - F_M / k)^2.
        let eapb = &self.p.eapb;
        if eapb.stiffness > 0.0 {
            let line = eapb.line(&self.ws, self.x[I_EAP]);
            let stretch = line.tension / eapb.stiffness;
            e += 0.5 * eapb.stiffness * stretch * stretch;
        }
        (k, e)
    }
}

/// The walls' bookkeeping at one state: what [`LegModel::supervise`] and solver 1's grid
/// update.
struct Supervisor<'a> {
    p: &'a Constants,
    walls: &'a mut [JointWall; N],
    contact: &'a mut [bool; N],
    break_time: &'a mut [f64; N],
}

impl Supervisor<'_> {
    /// Updates the walls and contacts at state `x`, time `t` (if the walls act): a wall whose
    /// elastic torque `K |x|` exceeds its break torque breaks (its time recorded), a joint
    /// beyond a limit (a broken one: beyond an end stop) is in contact; `event` gets a message
    /// naming the joint for each break and each new contact. Returns whether a wall broke.
    #[allow(clippy::needless_range_loop)] // indexes x, walls, contact and names together
    fn update(&mut self, x: &State, t: f64, event: &mut dyn FnMut(&str)) -> bool {
        if !self.p.limits_enabled {
            return false;
        }
        let mut any = false;
        for i in 0..N {
            let q = x[i];
            let wall = &mut self.walls[i];
            let torque = wall.elastic_torque(q);
            let out = wall.update(q);
            if out.broke {
                any = true;
                self.break_time[i] = t;
                event(&format!(
                    "joint {} ({}) broke: elastic wall torque {:.3} N.m exceeds its break torque {:.3} N.m at q = {:.2} deg, t = {t} s",
                    i + 1,
                    JOINT_NAMES[i],
                    torque,
                    wall.break_torque,
                    q.to_degrees()
                ));
            }
            if out.in_contact && !self.contact[i] {
                let (lower, upper) = wall.limits();
                let side = if q > upper { "upper" } else { "lower" };
                let what = if wall.is_broken() {
                    "end stop"
                } else {
                    "limit"
                };
                event(&format!(
                    "joint {} ({}) reached its {side} {what} {:.2} deg",
                    i + 1,
                    JOINT_NAMES[i],
                    if side == "upper" { upper } else { lower }.to_degrees()
                ));
            }
            self.contact[i] = out.in_contact;
        }
        any
    }
}
