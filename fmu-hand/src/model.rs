//! The hand's physics, free of FMI: constant parameters ([`HandParams`]), the mutable
//! state ([`HandState`]) and the model with its preallocated workspace ([`Hand`]).

use crate::geometry::{
    HandGeometry, Routes, ATTACK_POINTS, FINGERS, FINGER_FIRST_JOINT, FINGER_JOINTS, JOINTS,
    JOINT_NAMES, ROUTE_POINTS,
};
use limb::{Chain, FirstOrderLag, JointWall, OdeSystem, Workspace};
use nalgebra::{SVector, Vector3};

/// Size of the integrated state: 22 joint angles and 5 tendon forces.
pub const STATE: usize = JOINTS + FINGERS;

/// Joint-space vector.
pub type JointVector = SVector<f64, JOINTS>;

/// Everything constant during a run (the tunable ones may change between steps).
#[derive(Clone, Debug, PartialEq)]
pub struct HandParams {
    /// Geometry, ranges of motion and tendon routes.
    pub geometry: HandGeometry,
    /// Relaxed pose of the glove (rad).
    pub q_relaxed: [f64; JOINTS],
    /// Glove stiffness per joint (N.m/rad), Table V.
    pub glove_stiffness: [f64; JOINTS],
    /// Glove damping per joint (N.m.s/rad, > 0), Table V.
    pub glove_damping: [f64; JOINTS],
    /// Opening torque per pascal of suit pressure (N.m/Pa).
    pub pressure_coefficient: [f64; JOINTS],
    /// Suit pressure (Pa).
    pub suit_pressure: f64,
    /// Joint-limit walls active.
    pub limits_enabled: bool,
    /// Wall stiffness (N.m/rad).
    pub wall_stiffness: f64,
    /// SMA heating (force rising) time constant (s).
    pub heating_time: f64,
    /// SMA cooling (force falling) time constant (s).
    pub cooling_time: f64,
    /// Largest tendon force (N).
    pub max_force: f64,
    /// Largest internal integration step (s).
    pub max_step: f64,
}

impl HandParams {
    /// The defaults of `resources/hand.toml`.
    pub fn defaults() -> Self {
        let deg = |x: f64| x.to_radians();
        let finger = [0.0, deg(14.0), deg(20.0), deg(20.0)];
        let mut q_relaxed = [0.0; JOINTS];
        q_relaxed[..5].copy_from_slice(&[deg(30.0), deg(10.0), 0.0, deg(10.0), deg(10.0)]);
        for f in 1..4 {
            let j = FINGER_FIRST_JOINT[f];
            q_relaxed[j..j + 4].copy_from_slice(&finger);
        }
        q_relaxed[18..22].copy_from_slice(&finger);
        let q_relaxed = q_relaxed.map(|x| (x * 1e4_f64).round() / 1e4);
        HandParams {
            geometry: HandGeometry::default_right_hand(),
            q_relaxed,
            glove_stiffness: [
                6.4, 6.4, 6.4, 5.2, 3.2, 6.4, 5.2, 3.2, 2.8, 6.4, 5.2, 3.2, 2.8, 6.4, 5.2, 3.2,
                2.8, 6.4, 6.4, 5.2, 3.2, 2.8,
            ],
            glove_damping: [1.0; JOINTS],
            pressure_coefficient: [
                0.0, 4.0e-6, 0.0, 6.0e-6, 4.0e-6, 0.0, 1.0e-5, 7.0e-6, 4.0e-6, 0.0, 1.0e-5, 7.0e-6,
                4.0e-6, 0.0, 1.0e-5, 7.0e-6, 4.0e-6, 0.0, 0.0, 1.0e-5, 7.0e-6, 4.0e-6,
            ],
            suit_pressure: 29600.0,
            limits_enabled: true,
            wall_stiffness: 200.0,
            heating_time: 0.3,
            cooling_time: 2.0,
            max_force: 300.0,
            max_step: 0.001,
        }
    }

    /// Checks the values a step relies on; errors name the parameter and the allowed range.
    pub fn check(&self) -> Result<(), String> {
        for j in 0..JOINTS {
            let d = self.glove_damping[j];
            if !(d.is_finite() && d > 0.0) {
                return Err(format!(
                    "glove_damping[{}] ({}): {d} must be > 0 (the quasi-static model divides by it)",
                    j + 1,
                    JOINT_NAMES[j]
                ));
            }
        }
        for (name, x, lo) in [
            ("tendon.heating_time", self.heating_time, 0.0),
            ("tendon.cooling_time", self.cooling_time, 0.0),
            ("max_step", self.max_step, 0.0),
        ] {
            if !(x.is_finite() && x > lo) {
                return Err(format!("{name}: {x} s must be > 0"));
            }
        }
        Ok(())
    }
}

/// The integrated state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandState {
    /// Joint angles (rad), Table IV order.
    pub q: JointVector,
    /// Actual tendon forces (N), thumb..little.
    pub tendon_force: [f64; FINGERS],
}

/// The inputs, held over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Joint torques applied by the astronaut (N.m).
    pub tau_human: JointVector,
    /// Force the astronaut presses on each fingertip sensor (N, >= 0 counts).
    pub tip_force: [f64; FINGERS],
    /// Tendon force command per finger (N).
    pub tendon_force_command: [f64; FINGERS],
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            tau_human: JointVector::zeros(),
            tip_force: [0.0; FINGERS],
            tendon_force_command: [0.0; FINGERS],
        }
    }
}

/// Joint torques by source at one instant (N.m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torques {
    /// Astronaut: the input torques plus the push on the tip sensors.
    pub human: JointVector,
    /// The part of `human` due to the push on the tip sensors.
    pub tip: JointVector,
    /// HEMS tendons (bearings and tips).
    pub device: JointVector,
    /// Glove: spring and damper, `-K (q - q_relaxed) - D qd`.
    pub glove: JointVector,
    /// Suit pressure, opening.
    pub pressure: JointVector,
    /// Joint-limit walls.
    pub wall: JointVector,
    /// Joint velocity solving the balance (rad/s).
    pub qd: JointVector,
}

impl Torques {
    /// All zero.
    pub fn zero() -> Self {
        let z = JointVector::zeros();
        Torques {
            human: z,
            tip: z,
            device: z,
            glove: z,
            pressure: z,
            wall: z,
            qd: z,
        }
    }

    /// `human + device + glove + pressure + wall`, zero by construction up to rounding.
    pub fn sum(&self) -> JointVector {
        self.human + self.device + self.glove + self.pressure + self.wall
    }
}

/// The hand: constant model data and a preallocated workspace (no allocation per step).
#[derive(Clone, Debug)]
pub struct Hand {
    /// Parameters.
    pub params: HandParams,
    chain: Chain<JOINTS>,
    routes: Routes,
    ws: Workspace<JOINTS>,
    /// Joint-limit walls (limb's one-sided spring-damper, undamped, unbreakable).
    walls: [JointWall; JOINTS],
    /// SMA actuator lags (only their rate law is used: the force is part of the RK4 state).
    lags: [FirstOrderLag; FINGERS],
    /// Scratch: attack points (palm frame) and their forces of the last evaluation.
    points: [Vector3<f64>; ATTACK_POINTS],
    forces: [Vector3<f64>; ATTACK_POINTS],
    /// Scratch: tendon lengths of the last evaluation.
    lengths: [f64; FINGERS],
    /// Fingertip of each finger: link and point in its frame.
    tips: [(usize, Vector3<f64>); FINGERS],
}

/// Unit vector from `a` to `b`, zero if they coincide.
fn unit(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let d = b - a;
    let n = d.norm();
    if n > 1e-12 {
        d / n
    } else {
        Vector3::zeros()
    }
}

/// First attack point (index into the hand's attack-point list) of each finger.
pub const FIRST_ATTACK_POINT: [usize; FINGERS] = [0, 3, 7, 11, 15];

impl Hand {
    /// Validates the parameters and builds the chain and the tendon routes.
    pub fn new(params: HandParams) -> Result<Self, String> {
        params.check()?;
        let chain = params.geometry.chain()?;
        let routes = params.geometry.routes();
        let mut walls = [JointWall::new(0.0, 0.0, 1.0, 0.0, f64::INFINITY)
            .map_err(|e| format!("wall: {e}"))?; JOINTS];
        for (j, w) in walls.iter_mut().enumerate() {
            let g = &params.geometry;
            *w = JointWall::new(
                g.q_lower[j],
                g.q_upper[j],
                params.wall_stiffness,
                0.0,
                f64::INFINITY,
            )
            .map_err(|e| format!("joint wall of {}: wall_stiffness: {e}", JOINT_NAMES[j]))?;
        }
        let lags = Self::lags(&params)?;
        let tips = core::array::from_fn(|f| params.geometry.tip(f));
        Ok(Hand {
            tips,
            params,
            chain,
            routes,
            ws: Workspace::new(),
            walls,
            lags,
            points: [Vector3::zeros(); ATTACK_POINTS],
            forces: [Vector3::zeros(); ATTACK_POINTS],
            lengths: [0.0; FINGERS],
        })
    }

    /// The SMA lags from the actuator parameters.
    fn lags(p: &HandParams) -> Result<[FirstOrderLag; FINGERS], String> {
        let lag = FirstOrderLag::new(p.heating_time, p.cooling_time, 0.0, p.max_force, 0.0)
            .map_err(|e| format!("tendon actuator: {e}"))?;
        Ok([lag; FINGERS])
    }

    /// Replaces the tunable parameters (glove, pressure, actuator) between steps; on error
    /// nothing changes.
    pub fn retune(&mut self, p: &HandParams) -> Result<(), String> {
        let mut next = self.params.clone();
        next.q_relaxed = p.q_relaxed;
        next.glove_stiffness = p.glove_stiffness;
        next.glove_damping = p.glove_damping;
        next.pressure_coefficient = p.pressure_coefficient;
        next.suit_pressure = p.suit_pressure;
        next.heating_time = p.heating_time;
        next.cooling_time = p.cooling_time;
        next.max_force = p.max_force;
        next.check()?;
        if next != self.params {
            self.lags = Self::lags(&next)?;
            self.params = next;
        }
        Ok(())
    }

    /// The chain (constant model).
    pub fn chain(&self) -> &Chain<JOINTS> {
        &self.chain
    }

    /// The workspace as of the last evaluation (poses at the last `q`).
    pub fn workspace(&self) -> &Workspace<JOINTS> {
        &self.ws
    }

    /// Attack points (palm frame, m) of the last evaluation: thumb MC1, PP1 bearings and
    /// tip; then per long finger its metacarpal, PP, PM bearings and tip.
    pub fn attack_points(&self) -> &[Vector3<f64>; ATTACK_POINTS] {
        &self.points
    }

    /// Forces (palm frame, N) the tendons apply at [`Hand::attack_points`].
    pub fn attack_forces(&self) -> &[Vector3<f64>; ATTACK_POINTS] {
        &self.forces
    }

    /// Tendon lengths (m) at the pose of the last [`Hand::device_torques`] or
    /// [`Hand::evaluate`] call.
    pub fn last_tendon_lengths(&self) -> &[f64; FINGERS] {
        &self.lengths
    }

    /// Runs forward kinematics at `q`.
    pub fn set_pose(&mut self, q: &JointVector) {
        limb::forward_kinematics(&self.chain, &mut self.ws, q);
    }

    /// A point fixed on a link (or the palm), in the palm frame, at the current pose.
    fn world(&self, link: Option<usize>, local: &Vector3<f64>) -> Vector3<f64> {
        link.and_then(|j| self.ws.point_position(j, local))
            .unwrap_or(*local)
    }

    /// Palm-frame route of finger `f` at the current pose: anchor then route points.
    fn route(&self, f: usize, out: &mut [Vector3<f64>; 5]) -> usize {
        out[0] = self.routes.anchor[f];
        let n = ROUTE_POINTS[f];
        for (k, p) in self.routes.points[f][..n].iter().enumerate() {
            out[k + 1] = self.world(p.link, &p.local);
        }
        n + 1
    }

    /// Tendon length of finger `f` at the current pose (m).
    pub fn tendon_length(&self, f: usize) -> f64 {
        let mut r = [Vector3::zeros(); 5];
        let n = self.route(f, &mut r);
        (1..n).map(|k| (r[k] - r[k - 1]).norm()).sum()
    }

    /// Fingertip of finger `f` in the palm frame at the current pose.
    pub fn tip_position(&self, f: usize) -> Vector3<f64> {
        let (j, p) = self.tips[f];
        self.world(Some(j), &p)
    }

    /// Adds `J^T F` of a force `force` (palm frame) at `local` on link `link` to `tau`.
    fn add_force(
        &self,
        link: usize,
        local: &Vector3<f64>,
        force: &Vector3<f64>,
        tau: &mut JointVector,
    ) {
        // Links come from the validated routes, so `link < JOINTS` and this never fails.
        let done =
            limb::point_force_to_joint_torques(&self.chain, &self.ws, link, local, force, tau);
        debug_assert!(done.is_some());
    }

    /// Joint torques of the tendons with forces `tendon` at the current pose; also fills the
    /// attack points and forces.
    pub fn device_torques(&mut self, tendon: &[f64; FINGERS], tau: &mut JointVector) {
        tau.fill(0.0);
        let mut r = [Vector3::zeros(); 5];
        for f in 0..FINGERS {
            let n = self.route(f, &mut r);
            let t = tendon[f];
            self.lengths[f] = (1..n).map(|k| (r[k] - r[k - 1]).norm()).sum();
            for k in 1..n {
                let back = unit(&r[k], &r[k - 1]);
                let fwd = if k + 1 < n {
                    unit(&r[k], &r[k + 1])
                } else {
                    Vector3::zeros()
                };
                let force = t * (back + fwd);
                let idx = FIRST_ATTACK_POINT[f] + k - 1;
                self.points[idx] = r[k];
                self.forces[idx] = force;
                let p = self.routes.points[f][k - 1];
                if let Some(j) = p.link {
                    if t != 0.0 {
                        self.add_force(j, &p.local, &force, tau);
                    }
                }
            }
        }
    }

    /// Joint torques of the astronaut pressing the tip sensors with `tip_force` (the force
    /// the pad exerts, along the distal phalanx's palmar normal) at the current pose.
    pub fn tip_torques(&self, tip_force: &[f64; FINGERS], tau: &mut JointVector) {
        tau.fill(0.0);
        for (f, &push) in tip_force.iter().enumerate() {
            let push = push.max(0.0);
            if push > 0.0 {
                let (j, p) = self.tips[f];
                if let Some(pose) = self.ws.link_pose(j) {
                    let normal = pose.rotation * Vector3::y();
                    self.add_force(j, &p, &(push * normal), tau);
                }
            }
        }
    }

    /// Wall torque of joint `j` at angle `q` and whether the joint is beyond a limit.
    pub fn wall(&self, j: usize, q: f64) -> (f64, bool) {
        if !self.params.limits_enabled {
            return (0.0, false);
        }
        let w = &self.walls[j];
        (w.torque(q, 0.0, 0.0), w.penetration(q) != 0.0)
    }

    /// All torques by source at state `(q, tendon)` with inputs `inp`, solving the balance
    /// for `qd`. Runs forward kinematics at `q`.
    pub fn evaluate(
        &mut self,
        q: &JointVector,
        tendon: &[f64; FINGERS],
        inp: &Inputs,
        out: &mut Torques,
    ) {
        self.set_pose(q);
        self.device_torques(tendon, &mut out.device);
        self.tip_torques(&inp.tip_force, &mut out.tip);
        let p = &self.params;
        for j in 0..JOINTS {
            let human = inp.tau_human[j] + out.tip[j];
            let spring = -p.glove_stiffness[j] * (q[j] - p.q_relaxed[j]);
            let pressure = -p.suit_pressure * p.pressure_coefficient[j];
            let (wall, _) = self.wall(j, q[j]);
            let qd = (human + out.device[j] + pressure + wall + spring) / p.glove_damping[j];
            out.human[j] = human;
            out.pressure[j] = pressure;
            out.wall[j] = wall;
            out.qd[j] = qd;
            out.glove[j] = spring - p.glove_damping[j] * qd;
        }
    }

    /// Time derivative of the state `x = (q, T)`.
    fn rhs(
        &mut self,
        x: &SVector<f64, STATE>,
        inp: &Inputs,
        scratch: &mut Torques,
    ) -> SVector<f64, STATE> {
        let q: JointVector = x.fixed_rows::<JOINTS>(0).into_owned();
        let tendon: [f64; FINGERS] = core::array::from_fn(|f| x[JOINTS + f]);
        self.evaluate(&q, &tendon, inp, scratch);
        let mut dx = SVector::<f64, STATE>::zeros();
        dx.fixed_rows_mut::<JOINTS>(0).copy_from(&scratch.qd);
        for f in 0..FINGERS {
            dx[JOINTS + f] = self.lags[f].derivative_at(inp.tendon_force_command[f], tendon[f]);
        }
        dx
    }

    /// Number of RK4 substeps a step of `h` seconds takes: [`limb::grid_steps`],
    /// `ceil(h / max_step)` up to a relative 1e-9, at least 1 (saturating at `usize::MAX`
    /// where the grid is refused).
    pub fn substeps(&self, h: f64) -> usize {
        limb::grid_steps(h, self.params.max_step).unwrap_or(usize::MAX)
    }

    /// Advances `state` by `h` seconds with the inputs held, in [`Hand::substeps`] equal RK4
    /// steps ([`limb::rk4_grid`], which refuses a non-finite step). On error the state is
    /// left unchanged.
    pub fn step(&mut self, state: &mut HandState, inp: &Inputs, h: f64) -> Result<(), String> {
        if !(h.is_finite() && h >= 0.0) {
            return Err(format!("step size {h} must be finite and >= 0"));
        }
        if h == 0.0 {
            return Ok(());
        }
        let n = limb::grid_steps(h, self.params.max_step).map_err(|e| {
            format!(
                "step size {h} s with max_step = {} s: {e}",
                self.params.max_step
            )
        })?;
        let mut x = SVector::<f64, STATE>::zeros();
        x.fixed_rows_mut::<JOINTS>(0).copy_from(&state.q);
        for f in 0..FINGERS {
            x[JOINTS + f] = state.tendon_force[f];
        }
        let mut sys = HandOde {
            hand: self,
            inp,
            scratch: Torques::zero(),
        };
        limb::rk4_grid(&mut sys, 0.0, &mut x, h, n, |_, _| {})
            .map_err(|e| format!("integration failed: {e}"))?;
        state.q = x.fixed_rows::<JOINTS>(0).into_owned();
        for f in 0..FINGERS {
            state.tendon_force[f] = x[JOINTS + f];
        }
        Ok(())
    }

    /// Joints of finger `f`.
    pub fn finger_joints(f: usize) -> core::ops::Range<usize> {
        FINGER_FIRST_JOINT[f]..FINGER_FIRST_JOINT[f] + FINGER_JOINTS[f]
    }
}

/// The quasi-static hand as limb's ODE system (inputs held).
struct HandOde<'a> {
    hand: &'a mut Hand,
    inp: &'a Inputs,
    scratch: Torques,
}

impl OdeSystem<STATE> for HandOde<'_> {
    fn derivative(
        &mut self,
        _t: f64,
        x: &SVector<f64, STATE>,
        dx: &mut SVector<f64, STATE>,
    ) -> Result<(), &'static str> {
        *dx = self.hand.rhs(x, self.inp, &mut self.scratch);
        Ok(())
    }
}
