//! The FMI face of the oscillator: variable table, reading `Values` into the model's
//! parameters and inputs, writing outputs, the [`fmi_core::Model`] and
//! [`fmi_core::ModelExchange`] impls.

use crate::model::{self, Inputs, Ode, OscillatorJacobians, OscillatorParams};
use fmi_core::handle::{Boolean, Integer, Real, Str};
use fmi_core::{
    Ctx, Decl, EventUpdate, Jacobian, Model, ModelExchange, ModelInfo, StateReader, StateWriter,
    StepError, Table, Values,
};
use limb::OdeSystem;
use nalgebra::Vector2;

fmi_core::variables! {
    /// The oscillator's variables, each declared once here (value references in this order).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Vars;
    /// Declares every variable and returns the handles (what [`Model::declare`] does).
    pub fn declare(t) {} {
        /// Mass m.
        mass: Real = t.real(
            "mass",
            Decl::parameter()
                .typ("Mass")
                .range(1e-6, 1e6)
                .desc("Mass m"),
        ),
        /// Spring stiffness k.
        stiffness: Real = t.real(
            "stiffness",
            Decl::tunable()
                .unit("N/m")
                .range(0.0, 1e9)
                .desc("Spring stiffness k"),
        ),
        /// Damping coefficient d.
        damping: Real = t.real(
            "damping",
            Decl::tunable()
                .unit("N.s/m")
                .range(0.0, 1e6)
                .desc("Damping coefficient d"),
        ),
        /// Initial position.
        x_start: Real = t.real(
            "x_start",
            Decl::parameter()
                .typ("Position")
                .range(-1e3, 1e3)
                .desc("Initial position"),
        ),
        /// Initial velocity.
        v_start: Real = t.real(
            "v_start",
            Decl::parameter()
                .unit("m/s")
                .range(-1e3, 1e3)
                .desc("Initial velocity"),
        ),
        /// External force F.
        force: Real = t.real(
            "force",
            Decl::input(0.0)
                .typ("Force")
                .range(-1e6, 1e6)
                .desc("External force F"),
        ),
        /// Position.
        x: Real = t.real("x", Decl::output().typ("Position").desc("Position")),
        /// Velocity.
        v: Real = t.real(
            "v",
            Decl::output().unit("m/s").desc("Velocity").derivative_of(x.vr()),
        ),
        /// Kinetic plus spring energy.
        energy: Real = t.real(
            "energy",
            Decl::output()
                .typ("Energy")
                .desc("Kinetic plus spring energy"),
        ),
        /// RK4 substeps per communication step.
        substeps: Integer = t.integer(
            "substeps",
            Decl::parameter()
                .range(1.0, 1000.0)
                .desc("RK4 substeps per communication step"),
        ),
        /// Number of communication steps taken.
        steps: Integer = t.integer(
            "steps",
            Decl::discrete_output().desc("Number of communication steps taken"),
        ),
        /// Multiplies the damping by 10 while true.
        brake: Boolean = t.boolean(
            "brake",
            Decl::discrete_input()
                .start(false)
                .desc("Multiplies the damping by 10 while true"),
        ),
        /// `|v| > 1e-6` m/s.
        moving: Boolean = t.boolean("moving", Decl::discrete_output().desc("|v| > 1e-6 m/s")),
        /// A free-form label.
        label: Str = t.string(
            "label",
            Decl::parameter().desc("A free-form label (exercises fmi2String)"),
        ),
        /// Acceleration (the Model Exchange state derivative); declared last, so that the
        /// value references before it are those of the Co-Simulation-only Oscillator.
        der_v: Real = t.real(
            "der(v)",
            Decl::local()
                .unit("m/s2")
                .desc("Acceleration dv/dt = (-k x - d v + F) / m (Model Exchange state derivative)")
                .derivative_of(v.vr()),
        ),
    }
}

/// The oscillator's internal state.
#[derive(Clone, Debug)]
pub struct Oscillator {
    vr: Vars,
    x: f64,
    v: f64,
    steps: i32,
    /// `moving` as last written: after every step in Co-Simulation, at events only in Model
    /// Exchange (between events it may differ from `|v| > 1e-6`).
    moving: bool,
}

impl Oscillator {
    /// The parameters in `v`.
    fn params(vr: &Vars, v: &Values) -> OscillatorParams {
        OscillatorParams {
            mass: vr.mass.get(v),
            stiffness: vr.stiffness.get(v),
            damping: vr.damping.get(v),
        }
    }

    /// The inputs in `v`.
    fn inputs(vr: &Vars, v: &Values) -> Inputs {
        Inputs {
            force: vr.force.get(v),
            brake: vr.brake.get(v),
        }
    }

    /// The continuous outputs and `der(v)` at the current state.
    fn continuous_outputs(&self, v: &mut Values) {
        let vr = &self.vr;
        let (p, u) = (Self::params(vr, v), Self::inputs(vr, v));
        vr.x.set(v, self.x);
        vr.v.set(v, self.v);
        vr.energy.set(v, model::energy(&p, self.x, self.v));
        vr.der_v.set(v, model::accel(&p, &u, self.x, self.v));
    }

    fn outputs(&mut self, v: &mut Values) {
        self.moving = self.v.abs() > 1e-6;
        self.continuous_outputs(v);
        self.vr.steps.set(v, self.steps);
        self.vr.moving.set(v, self.moving);
    }
}

impl Oscillator {
    /// The exact (analytic) Jacobians of the right-hand side and the Real outputs at the
    /// current state with the parameters and the input in `v`; `d` is the damping, times 10
    /// while `brake` is set (a discrete input, held).
    pub fn jacobians(&self, v: &Values) -> OscillatorJacobians {
        let (p, u) = (Self::params(&self.vr, v), Self::inputs(&self.vr, v));
        model::jacobians(&p, &u, self.x, self.v)
    }
}

impl Model for Oscillator {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Oscillator",
        model_identifier: "Oscillator",
        description: "Damped mass-spring oscillator (test model of the stamas-fmu export layer)",
        version: env!("CARGO_PKG_VERSION"),
        author: "stamas-fmu developers",
        parameter_file: Some("oscillator.toml"),
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.01,
        tolerance: 1e-6,
    };
    const PARAMETERS: &'static str = include_str!("../resources/oscillator.toml");
    const EQUATIONS_HTML: &'static str = "<p>m x'' = -k x - d x' + F, where d is multiplied by \
        10 while <code>brake</code> is true; integrated by classical Runge-Kutta (RK4) with \
        <code>substeps</code> equal substeps per communication step.</p>";

    type Vars = Vars;

    fn declare(t: &mut Table) -> Vars {
        let vars = Vars::declare(t);
        t.model_exchange(0);
        vars
    }

    fn new(vars: &Vars, _v: &Values) -> Result<Self, String> {
        Ok(Oscillator {
            vr: *vars,
            x: 0.0,
            v: 0.0,
            steps: 0,
            moving: false,
        })
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut dyn Ctx) -> Result<(), String> {
        self.x = self.vr.x_start.get(v);
        self.v = self.vr.v_start.get(v);
        self.steps = 0;
        self.outputs(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        _ctx: &mut dyn Ctx,
    ) -> Result<(), StepError> {
        let vr = self.vr;
        let n = vr.substeps.get(v).max(1) as usize;
        let (p, u) = (Self::params(&vr, v), Self::inputs(&vr, v));
        let mut x = Vector2::new(self.x, self.v);
        model::step(&p, &u, &mut x, t, h, n)
            .map_err(|e| StepError::Error(format!("state diverged: {e}")))?;
        (self.x, self.v) = (x[0], x[1]);
        self.steps = self.steps.saturating_add(1);
        self.outputs(v);
        Ok(())
    }

    /// Everything but `energy`, which also depends on the tunable `stiffness` (the master
    /// may set it after the step).
    fn state_outputs(&self, v: &mut Values) {
        let vr = &self.vr;
        vr.x.set(v, self.x);
        vr.v.set(v, self.v);
        vr.steps.set(v, self.steps);
        vr.moving.set(v, self.moving);
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    /// [`Oscillator::jacobians`] by value reference: rows `v` (the derivative of `x`, also an
    /// output), `der(v)`, `x`, `energy`; columns the states `x`, `v` and the input `force`.
    fn jacobian(&mut self, v: &Values, _t: f64) -> Result<Jacobian, String> {
        let vr = &self.vr;
        let j = self.jacobians(v);
        let mut out = Jacobian::zeros(
            vec![vr.v.vr(), vr.der_v.vr(), vr.x.vr(), vr.energy.vr()],
            vec![vr.x.vr(), vr.v.vr(), vr.force.vr()],
        );
        let rows = [
            ([j.a[0][0], j.a[0][1]], j.b[0]),
            ([j.a[1][0], j.a[1][1]], j.b[1]),
            ([j.c[0][0], j.c[0][1]], j.d[0]),
            ([j.c[2][0], j.c[2][1]], j.d[2]),
        ];
        for (r, (dx, du)) in rows.into_iter().enumerate() {
            out.set(r, 0, dx[0]);
            out.set(r, 1, dx[1]);
            out.set(r, 2, du);
        }
        Ok(out)
    }

    /// The pattern of [`Oscillator::jacobians`] where no term vanishes (`x`, `v` and the
    /// parameters nonzero, whatever the start values): `der(v)` on `x`, `v`, `force`;
    /// `energy` on `x`, `v`; `x` and `v` on themselves.
    fn dependencies(vars: &Vars, v: &Values) -> Result<Jacobian, String> {
        let mut v = v.clone();
        vars.mass.set(&mut v, 2.5);
        vars.stiffness.set(&mut v, 40.0);
        vars.damping.set(&mut v, 0.7);
        let mut o = Oscillator::new(vars, &v)?;
        (o.x, o.v) = (0.3, -1.2);
        o.jacobian(&v, 0.0)
    }

    /// `brake` multiplies the damping by 10 (see [`model::accel`]): `der(v)` alone
    /// depends on it.
    fn discrete_dependencies(
        vars: &Vars,
        _real: &std::collections::BTreeMap<u32, Vec<u32>>,
    ) -> Vec<(&'static str, Vec<u32>)> {
        vec![("brake", vec![vars.der_v.vr()])]
    }

    fn save(&self, w: &mut StateWriter) {
        w.bool(self.moving);
        w.f64(self.x);
        w.f64(self.v);
        w.u64(self.steps as u32 as u64);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
        let moving = r.bool()?;
        let (x, v) = (r.f64()?, r.f64()?);
        if !(x.is_finite() && v.is_finite()) {
            return Err(format!("state corrupt: x = {x}, v = {v} must be finite"));
        }
        (self.x, self.v, self.moving) = (x, v, moving);
        self.steps =
            i32::try_from(r.u64()?).map_err(|_| "state corrupt: step count".to_string())?;
        Ok(())
    }
}

/// Model Exchange: the states `(x, v)`, the right-hand side of [`model::Ode`], no events.
impl ModelExchange for Oscillator {
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.x, self.v]);
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        (self.x, self.v) = (x[0], x[1]);
        Ok(())
    }

    fn derivatives(&mut self, v: &Values, t: f64, dx: &mut [f64]) -> Result<(), String> {
        let mut d = Vector2::zeros();
        let (p, u) = (Self::params(&self.vr, v), Self::inputs(&self.vr, v));
        Ode(&p, &u)
            .derivative(t, &Vector2::new(self.x, self.v), &mut d)
            .map_err(str::to_string)?;
        dx.copy_from_slice(d.as_slice());
        Ok(())
    }

    fn exchange_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), String> {
        self.continuous_outputs(v);
        Ok(())
    }

    fn update_discrete_states(
        &mut self,
        v: &mut Values,
        _t: f64,
        _ctx: &mut dyn Ctx,
    ) -> Result<EventUpdate, String> {
        self.outputs(v);
        Ok(EventUpdate::default())
    }
}
