//! One FMI 3.0 instance, in safe Rust: the core instance ([`fmi_core::Instance`]: the same
//! model, values, checks, stepping and FMU states as FMI 2.0's face drives) with FMI 3.0's
//! words ([`crate::state::FACE`]), FMI 3.0's refinement of its state machine (Event Mode and
//! Step Mode, [`crate::state`]), value references and array arguments.
//!
//! Every get and set translates the FMI 3.0 references (one per variable or array) into the
//! core's references of their elements, after checking each reference, its type and that
//! `nValues` is the sum of the variables' sizes; the core instance then does what it does
//! for every face: causality, variability and state rules, `Table::check_value` on every
//! value, all values checked before any is stored. `fmi3DoStep` is the core's step, so both
//! faces compute the same numbers, bit for bit.
//!
//! Each call names itself and its FMI 3.0 state to the core instance
//! ([`fmi_core::Instance::call_as`], in [`Instance3::enter`]), so that the core's messages
//! name the FMI 3.0 function that was called and its state.

use crate::layout::{Layout, Var3, TIME_VR};
use crate::state::{State3, F3, FACE};
use crate::xml::Capabilities;
use fmi_core::instance::Res;
use fmi_core::state::State;
use fmi_core::vars::VarType;
use fmi_core::{EventUpdate, Instance, Logger, Meta, Model, ModelExchange, Status};
use std::sync::Arc;

/// What all FMI 3.0 instances of a model share: the core's [`Meta`] (table, references,
/// start values, the FMI 3.0 XML and its instantiation token) and the FMI 3.0 variables.
pub struct Meta3<M: Model> {
    /// The core's shared data.
    pub meta: Arc<Meta<M>>,
    /// The FMI 3.0 variables.
    pub layout: Layout,
    /// `modelDescription.xml` for FMI 3.0.
    pub xml: String,
    /// Its `instantiationToken`.
    pub token: String,
}

impl<M: Model> std::fmt::Debug for Meta3<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Meta3")
            .field("model", &M::INFO.model_identifier)
            .field("variables", &self.layout.vars.len())
            .field("token", &self.token)
            .finish()
    }
}

impl<M: Model> Meta3<M> {
    /// Builds the core's data ([`Meta::build_with`]) with the FMI 3.0 variables and XML.
    pub fn build() -> Result<Self, String> {
        Self::build_from(false)
    }

    /// As [`Meta3::build`], with the model's dependencies computed now
    /// ([`Meta::build_with_computed_dependencies`]), for the test of the checked-in files.
    pub fn build_with_computed_dependencies() -> Result<Self, String> {
        Self::build_from(true)
    }

    fn build_from(computed: bool) -> Result<Self, String> {
        let caps = Capabilities {
            early_return: M::STOPS_AT_EVENTS,
        };
        let describe = |info: &fmi_core::ModelInfo, table: &fmi_core::Table| {
            crate::xml::model_description(info, table, &Layout::new(table), caps)
        };
        let meta = Arc::new(if computed {
            Meta::<M>::build_with_computed_dependencies(describe)?
        } else {
            Meta::<M>::build_with(describe)?
        });
        let layout = Layout::new(&meta.table);
        Ok(Meta3 {
            xml: meta.xml.clone(),
            token: meta.guid.clone(),
            meta,
            layout,
        })
    }
}

/// What `fmi3DoStep` returns besides its status.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepOut {
    /// `eventHandlingNeeded`: the step stopped at an event the master should handle in
    /// Event Mode.
    pub event_handling_needed: bool,
    /// `terminateSimulation`.
    pub terminate_simulation: bool,
    /// `earlyReturn`: the step ended before `t + h`.
    pub early_return: bool,
    /// `lastSuccessfulTime`.
    pub last_successful_time: f64,
}

/// The kind of value a get or set function moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `fmi3Get/SetFloat64`: Real variables (and `time`, read only).
    Float64,
    /// `fmi3Get/SetInt32`: Integer variables.
    Int32,
    /// `fmi3Get/SetInt64`: Enumeration variables (FMI 3.0 enumerations are Int64).
    Int64,
    /// `fmi3Get/SetBoolean`.
    Boolean,
    /// `fmi3Get/SetString`.
    String,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Float64 => "Float64",
            Kind::Int32 => "Int32",
            Kind::Int64 => "Enumeration (Int64)",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
    fn matches(self, t: &VarType) -> bool {
        matches!(
            (self, t),
            (Kind::Float64, VarType::Real)
                | (Kind::Int32, VarType::Integer)
                | (Kind::Int64, VarType::Enumeration(_))
                | (Kind::Boolean, VarType::Boolean)
                | (Kind::String, VarType::String)
        )
    }
}

fn type_name(t: &VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration(_) => "Enumeration",
    }
}

/// `fmi_core::Instance::new_model_exchange`.
type NewMe<M> = fn(
    Arc<Meta<M>>,
    &'static fmi_core::Face,
    &str,
    Logger,
    Option<(&str, &str)>,
) -> Result<Instance<M>, (Logger, String)>;

/// What `fmi3CompletedIntegratorStep` returns: `(enterEventMode, terminateSimulation)`.
pub type IntegratorStep = (bool, bool);

/// The Model Exchange operations of the core instance underneath, for a model that has
/// them ([`ModelExchange`]): built by [`MeFns::of`] (in [`crate::export_fmi3!`]'s
/// `ModelExchange` form), so that the layer's generic code, written for any [`Model`], can
/// instantiate and drive a Model Exchange instance. An [`Instance3`] holding one was
/// instantiated with `fmi3InstantiateModelExchange`.
pub struct MeFns<M: Model> {
    new: NewMe<M>,
    count: fn(&Instance<M>) -> (usize, usize),
    set_time: fn(&mut Instance<M>, f64) -> Res,
    set_states: fn(&mut Instance<M>, &[f64]) -> Res<Status>,
    get_states: fn(&mut Instance<M>, &mut [f64]) -> Res,
    nominals: fn(&mut Instance<M>, &mut [f64]) -> Res,
    derivatives: fn(&mut Instance<M>, &mut [f64]) -> Res<Status>,
    indicators: fn(&mut Instance<M>, &mut [f64]) -> Res<Status>,
    enter_event_mode: fn(&mut Instance<M>) -> Res,
    update: fn(&mut Instance<M>) -> Res<EventUpdate>,
    enter_continuous_time_mode: fn(&mut Instance<M>) -> Res,
    completed: fn(&mut Instance<M>, bool) -> Res<IntegratorStep>,
}

impl<M: Model> Clone for MeFns<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M: Model> Copy for MeFns<M> {}

impl<M: ModelExchange> MeFns<M> {
    /// The Model Exchange functions of model `M`.
    pub fn of() -> Self {
        MeFns {
            new: Instance::<M>::new_model_exchange,
            count: |i| (i.state_count(), i.event_indicator_count()),
            set_time: Instance::<M>::set_time,
            set_states: Instance::<M>::set_continuous_states,
            get_states: Instance::<M>::get_continuous_states,
            nominals: Instance::<M>::get_nominals,
            derivatives: Instance::<M>::get_derivatives,
            indicators: Instance::<M>::get_event_indicators,
            enter_event_mode: Instance::<M>::enter_event_mode,
            update: Instance::<M>::new_discrete_states,
            enter_continuous_time_mode: Instance::<M>::enter_continuous_time_mode,
            completed: Instance::<M>::completed_integrator_step,
        }
    }
}

/// One FMI 3.0 instance: Co-Simulation, or Model Exchange when `me` is set.
pub struct Instance3<M: Model> {
    inner: Instance<M>,
    /// The Model Exchange functions, for an instance of `fmi3InstantiateModelExchange`.
    me: Option<MeFns<M>>,
    meta3: Arc<Meta3<M>>,
    event_mode_used: bool,
    early_return_allowed: bool,
    /// In Event Mode (the core instance is in StepComplete then).
    event_mode: bool,
    /// The core references of the running get or set (allocated once, reused).
    scratch: Vec<u32>,
    /// Positions of `time` in the running `fmi3GetFloat64`.
    time_at: Vec<usize>,
    /// Positions of the event-indicator array in the running `fmi3GetFloat64`.
    indicators_at: Vec<usize>,
}

impl<M: Model> std::fmt::Debug for Instance3<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance3")
            .field("inner", &self.inner)
            .field("event_mode", &self.event_mode)
            .finish()
    }
}

impl<M: Model> Instance3<M> {
    /// `fmi3InstantiateCoSimulation` after the pointer checks.
    pub fn new(
        meta3: Arc<Meta3<M>>,
        name: &str,
        logger: Logger,
        parameter_file: Option<(&str, &str)>,
        event_mode_used: bool,
        early_return_allowed: bool,
    ) -> Result<Self, (Logger, String)> {
        let mut inner =
            Instance::new(Arc::clone(&meta3.meta), &FACE, name, logger, parameter_file)?;
        inner.call_as("fmi3InstantiateCoSimulation", State3::Instantiated.name());
        Ok(Instance3 {
            inner,
            me: None,
            meta3,
            event_mode_used,
            early_return_allowed,
            event_mode: false,
            scratch: Vec::new(),
            time_at: Vec::new(),
            indicators_at: Vec::new(),
        })
    }

    /// `fmi3InstantiateModelExchange` after the pointer checks: a core Model Exchange
    /// instance underneath (its state machine and checks), under FMI 3.0's.
    pub fn new_model_exchange(
        meta3: Arc<Meta3<M>>,
        me: MeFns<M>,
        name: &str,
        logger: Logger,
        parameter_file: Option<(&str, &str)>,
    ) -> Result<Self, (Logger, String)> {
        let mut inner = (me.new)(Arc::clone(&meta3.meta), &FACE, name, logger, parameter_file)?;
        inner.call_as("fmi3InstantiateModelExchange", State3::Instantiated.name());
        Ok(Instance3 {
            inner,
            me: Some(me),
            meta3,
            event_mode_used: true,
            early_return_allowed: false,
            event_mode: false,
            scratch: Vec::new(),
            time_at: Vec::new(),
            indicators_at: Vec::new(),
        })
    }

    /// Whether the instance is one of Model Exchange.
    pub fn is_model_exchange(&self) -> bool {
        self.me.is_some()
    }

    /// The core instance underneath (read-only).
    pub fn inner(&self) -> &Instance<M> {
        &self.inner
    }

    /// The FMI 3.0 state.
    pub fn state(&self) -> State3 {
        match self.inner.state() {
            State::Instantiated => State3::Instantiated,
            State::InitializationMode => State3::InitializationMode,
            State::StepComplete | State::StepCanceled if self.event_mode => State3::EventMode,
            State::StepComplete | State::StepCanceled => State3::StepMode,
            State::StepFailed => State3::StepDiscarded,
            State::EventMode => State3::EventMode,
            State::ContinuousTimeMode => State3::ContinuousTimeMode,
            State::Terminated => State3::Terminated,
            State::Error => State3::Error,
            State::Fatal => State3::Fatal,
        }
    }

    /// Logs an error of `f` and moves to the Error state.
    pub fn fail<T>(&mut self, f: F3, message: &str) -> Res<T> {
        self.inner.fail_as(f.c_name(), message)
    }

    /// Logs a fatal error of `f` (a panic) and moves to the Fatal state.
    pub fn fatal(&mut self, f: F3, message: &str) -> Status {
        self.inner.fatal_as(f.c_name(), message)
    }

    /// Checks the FMI 3.0 state table, and names `f` and its state for the core instance's
    /// messages.
    pub fn enter(&mut self, f: F3) -> Res {
        let s = self.state();
        self.inner.call_as(f.c_name(), s.name());
        if let F3::Unsupported(_) = f {
            return Ok(());
        }
        if f.model_exchange_only() && self.me.is_none() {
            return self.fail(
                f,
                "a Model Exchange function: this instance was created with \
                 fmi3InstantiateCoSimulation",
            );
        }
        if f.co_simulation_only() && self.me.is_some() {
            return self.fail(
                f,
                "a Co-Simulation function: this instance was created with \
                 fmi3InstantiateModelExchange",
            );
        }
        if f.allowed_in(s) {
            Ok(())
        } else {
            self.fail(f, &format!("illegal call in state {}", s.name()))
        }
    }

    /// An unsupported function: refused with the reason.
    pub fn unsupported(&mut self, f: F3, why: &str) -> Res<Status> {
        self.enter(f)?;
        self.fail(f, &format!("not supported: {why}"))
    }

    /// `fmi3SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Res<Status> {
        self.enter(F3::SetDebugLogging)?;
        self.inner.set_debug_logging(on, categories)
    }

    /// `fmi3EnterInitializationMode`: the core's `SetupExperiment` and
    /// `EnterInitializationMode` in one.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Res {
        self.enter(F3::EnterInitializationMode)?;
        self.inner.setup_experiment(tolerance, start, stop)?;
        self.inner.enter_initialization_mode()
    }

    /// `fmi3ExitInitializationMode`: to Event Mode with `eventModeUsed`, else Step Mode.
    pub fn exit_initialization_mode(&mut self) -> Res {
        self.enter(F3::ExitInitializationMode)?;
        self.inner.exit_initialization_mode()?;
        self.event_mode = self.event_mode_used;
        Ok(())
    }

    /// `fmi3EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> Res {
        let f = F3::EnterEventMode;
        self.enter(f)?;
        if let Some(me) = self.me {
            return (me.enter_event_mode)(&mut self.inner);
        }
        if !self.event_mode_used {
            return self.fail(
                f,
                "the instance was created with eventModeUsed = false, so it has no Event Mode",
            );
        }
        self.event_mode = true;
        Ok(())
    }

    /// `fmi3EnterStepMode`.
    pub fn enter_step_mode(&mut self) -> Res {
        self.enter(F3::EnterStepMode)?;
        self.event_mode = false;
        Ok(())
    }

    /// `fmi3UpdateDiscreteStates`. Co-Simulation: the models have no discrete states that
    /// change in Event Mode (a wall's contact or break happens inside the step that locates
    /// it), so nothing needs a further update and no event time is announced. Model
    /// Exchange: the model's event update ([`ModelExchange::update_discrete_states`], as
    /// `fmi2NewDiscreteStates`).
    pub fn update_discrete_states(&mut self) -> Res<EventUpdate> {
        self.enter(F3::UpdateDiscreteStates)?;
        match self.me {
            Some(me) => (me.update)(&mut self.inner),
            None => Ok(EventUpdate::default()),
        }
    }

    /// The Model Exchange functions (checked by [`Instance3::enter`] to be set).
    fn me(&self) -> MeFns<M> {
        self.me
            .expect("checked by enter: a Model Exchange instance")
    }

    /// Refuses an array of the wrong length: `what` names the C argument.
    fn check_len(&mut self, f: F3, what: &str, n: usize, states: bool) -> Res {
        let (nx, nz) = (self.me().count)(&self.inner);
        let (want, kind) = if states {
            (nx, "continuous states")
        } else {
            (nz, "event indicators")
        };
        if n == want {
            Ok(())
        } else {
            self.fail(f, &format!("{what} = {n} but this FMU has {want} {kind}"))
        }
    }

    /// `fmi3SetTime`.
    pub fn set_time(&mut self, t: f64) -> Res {
        self.enter(F3::SetTime)?;
        (self.me().set_time)(&mut self.inner, t)
    }

    /// `fmi3SetContinuousStates`: all are checked before any is used.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Res<Status> {
        let f = F3::SetContinuousStates;
        self.enter(f)?;
        self.check_len(f, "nContinuousStates", x.len(), true)?;
        (self.me().set_states)(&mut self.inner, x)
    }

    /// `fmi3GetContinuousStates`.
    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Res {
        let f = F3::GetContinuousStates;
        self.enter(f)?;
        self.check_len(f, "nContinuousStates", out.len(), true)?;
        (self.me().get_states)(&mut self.inner, out)
    }

    /// `fmi3GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Res {
        let f = F3::GetNominalsOfContinuousStates;
        self.enter(f)?;
        self.check_len(f, "nContinuousStates", out.len(), true)?;
        (self.me().nominals)(&mut self.inner, out)
    }

    /// `fmi3GetContinuousStateDerivatives`: a failed or non-finite evaluation is
    /// `fmi3Discard` and changes nothing.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Res<Status> {
        let f = F3::GetContinuousStateDerivatives;
        self.enter(f)?;
        self.check_len(f, "nContinuousStates", out.len(), true)?;
        (self.me().derivatives)(&mut self.inner, out)
    }

    /// `fmi3GetEventIndicators`.
    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Res<Status> {
        let f = F3::GetEventIndicators;
        self.enter(f)?;
        self.check_len(f, "nEventIndicators", out.len(), false)?;
        (self.me().indicators)(&mut self.inner, out)
    }

    /// `fmi3EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Res {
        self.enter(F3::EnterContinuousTimeMode)?;
        (self.me().enter_continuous_time_mode)(&mut self.inner)
    }

    /// `fmi3CompletedIntegratorStep`: `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&mut self, no_set_prior: bool) -> Res<IntegratorStep> {
        self.enter(F3::CompletedIntegratorStep)?;
        (self.me().completed)(&mut self.inner, no_set_prior)
    }

    /// `fmi3Terminate`.
    pub fn terminate(&mut self) -> Res {
        self.enter(F3::Terminate)?;
        self.inner.terminate()?;
        self.event_mode = false;
        Ok(())
    }

    /// `fmi3Reset`.
    pub fn reset(&mut self) -> Res {
        self.enter(F3::Reset)?;
        self.inner.reset()?;
        self.event_mode = false;
        Ok(())
    }

    /// Checks the references of a get or set of `kind` and collects their core references
    /// into `self.scratch` (and the positions of `time` into `self.time_at`). `n_values` must
    /// be the sum of the variables' sizes.
    fn expand(&mut self, f: F3, kind: Kind, vrs: &[u32], n_values: usize, set: bool) -> Res {
        self.scratch.clear();
        self.time_at.clear();
        self.indicators_at.clear();
        let meta3 = Arc::clone(&self.meta3);
        let layout = &meta3.layout;
        let mut total = 0usize;
        for &vr in vrs {
            if let Some((ei, n)) = layout.event_indicators.filter(|e| e.0 == vr) {
                let name = crate::layout::EVENT_INDICATOR;
                if kind != Kind::Float64 {
                    return self.fail(
                        f,
                        &format!(
                            "value reference {ei} is {name}[{n}] (Float64), not a {} variable",
                            kind.name()
                        ),
                    );
                }
                if set {
                    return self.fail(
                        f,
                        &format!(
                            "value reference {ei} is {name}[{n}], a local variable: it cannot \
                             be set"
                        ),
                    );
                }
                self.indicators_at.push(total);
                total += n;
                continue;
            }
            if vr == TIME_VR {
                if kind != Kind::Float64 {
                    return self.fail(
                        f,
                        &format!(
                            "value reference {vr} is time (Float64), not a {} variable",
                            kind.name()
                        ),
                    );
                }
                if set {
                    return self.fail(
                        f,
                        "value reference 0 is time, the independent variable: it cannot be set",
                    );
                }
                self.time_at.push(total);
                total += 1;
                continue;
            }
            let Some(v) = layout.var(vr) else {
                return self.fail(
                    f,
                    &format!(
                        "unknown value reference {vr} (this FMU's value references are 0..{})",
                        layout.vars.len() + layout.event_indicators.map_or(0, |_| 1)
                    ),
                );
            };
            if !kind.matches(&v.vtype) {
                return self.fail(
                    f,
                    &format!(
                        "value reference {vr} is {} ({}), not a {} variable",
                        v.shown(),
                        type_name(&v.vtype),
                        kind.name()
                    ),
                );
            }
            total += v.len();
            self.scratch.extend((0..v.len() as u32).map(|i| v.base + i));
        }
        if total != n_values {
            let listed: Vec<String> = vrs
                .iter()
                .take(6)
                .map(|&vr| match (layout.var(vr), layout.event_indicators) {
                    (Some(v), _) => format!("{} ({} values)", v.shown(), v.len()),
                    (None, Some((ei, n))) if ei == vr => {
                        format!("{}[{n}] ({n} values)", crate::layout::EVENT_INDICATOR)
                    }
                    _ => "time (1 value)".to_string(),
                })
                .collect();
            let more = if vrs.len() > 6 { ", ..." } else { "" };
            return self.fail(
                f,
                &format!(
                    "nValues = {n_values} does not match the {total} values of {}{more}",
                    listed.join(", ")
                ),
            );
        }
        Ok(())
    }

    /// `fmi3GetFloat64`.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Res {
        let f = F3::GetFloat64;
        self.enter(f)?;
        self.expand(f, Kind::Float64, vrs, out.len(), false)?;
        let scratch = std::mem::take(&mut self.scratch);
        let r = if self.time_at.is_empty() && self.indicators_at.is_empty() {
            self.inner.get_real(&scratch, out)
        } else {
            self.get_float64_with_extras(&scratch, out)
        };
        self.scratch = scratch;
        r
    }

    /// `fmi3GetFloat64` of a list with `time` or the event-indicator array in it: the table
    /// elements from the core instance, the rest inserted at their positions (the event
    /// indicators are those of `fmi3GetEventIndicators` in Model Exchange, 0 in
    /// Co-Simulation).
    fn get_float64_with_extras(&mut self, scratch: &[u32], out: &mut [f64]) -> Res {
        let mut tmp = vec![0.0; scratch.len()];
        self.inner.get_real(scratch, &mut tmp)?;
        let n = self.meta3.layout.event_indicators.map_or(0, |e| e.1);
        let mut z = vec![0.0; n];
        if let (Some(me), false) = (self.me, self.indicators_at.is_empty()) {
            if (me.indicators)(&mut self.inner, &mut z)? != Status::Ok {
                return Err(Status::Discard);
            }
        }
        let t = self.inner.time();
        let mut src = tmp.into_iter();
        let mut k = 0;
        while k < out.len() {
            if self.time_at.contains(&k) {
                out[k] = t;
                k += 1;
            } else if self.indicators_at.contains(&k) {
                out[k..k + n].copy_from_slice(&z);
                k += n;
            } else {
                out[k] = src.next().unwrap_or(0.0);
                k += 1;
            }
        }
        Ok(())
    }

    /// `fmi3GetDirectionalDerivative` (`f` = [`F3::GetDirectionalDerivative`]:
    /// `sensitivity = J seed`, `nSeed` the knowns' values, `nSensitivity` the unknowns') and
    /// `fmi3GetAdjointDerivative` ([`F3::GetAdjointDerivative`]: `sensitivity = seed^T J`,
    /// the other way round), over the core's one implementation.
    pub fn get_derivative(
        &mut self,
        f: F3,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Res {
        self.enter(f)?;
        let u = self.elements(f, "unknowns", unknowns)?;
        let k = self.elements(f, "knowns", knowns)?;
        let adjoint = f == F3::GetAdjointDerivative;
        let (want_seed, seed_of, want_sens, sens_of) = if adjoint {
            (u.len(), "unknowns", k.len(), "knowns")
        } else {
            (k.len(), "knowns", u.len(), "unknowns")
        };
        if seed.len() != want_seed {
            return self.fail(
                f,
                &format!(
                    "nSeed = {} does not match the {want_seed} values of the {seed_of}",
                    seed.len()
                ),
            );
        }
        if sensitivity.len() != want_sens {
            return self.fail(
                f,
                &format!(
                    "nSensitivity = {} does not match the {want_sens} values of the {sens_of}",
                    sensitivity.len()
                ),
            );
        }
        if adjoint {
            self.inner.get_adjoint_derivative(&u, &k, seed, sensitivity)
        } else {
            self.inner
                .get_directional_derivative(&u, &k, seed, sensitivity)
        }
    }

    /// The core references of the elements of the Float64 variables `vrs` (`what`: unknowns
    /// or knowns, for messages); `time` and the event indicators are neither.
    fn elements(&mut self, f: F3, what: &str, vrs: &[u32]) -> Res<Vec<u32>> {
        let meta3 = Arc::clone(&self.meta3);
        let layout = &meta3.layout;
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            if vr == TIME_VR {
                return self.fail(
                    f,
                    &format!("{what}: value reference 0 is time, the independent variable"),
                );
            }
            if let Some((ei, n)) = layout.event_indicators.filter(|e| e.0 == vr) {
                let name = crate::layout::EVENT_INDICATOR;
                return self.fail(
                    f,
                    &format!("{what}: value reference {ei} is {name}[{n}], a local variable"),
                );
            }
            let Some(v) = layout.var(vr) else {
                return self.fail(
                    f,
                    &format!(
                        "{what}: unknown value reference {vr} (this FMU's value references \
                         are 0..{})",
                        layout.vars.len() + layout.event_indicators.map_or(0, |_| 1)
                    ),
                );
            };
            if !Kind::Float64.matches(&v.vtype) {
                return self.fail(
                    f,
                    &format!(
                        "{what}: value reference {vr} is {} ({}), not a Float64 variable",
                        v.shown(),
                        type_name(&v.vtype)
                    ),
                );
            }
            out.extend((0..v.len() as u32).map(|i| v.base + i));
        }
        Ok(out)
    }

    /// `fmi3GetInt32`.
    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Res {
        let f = F3::GetInt32;
        self.enter(f)?;
        self.expand(f, Kind::Int32, vrs, out.len(), false)?;
        let scratch = std::mem::take(&mut self.scratch);
        let r = self.inner.get_integer(&scratch, out);
        self.scratch = scratch;
        r
    }

    /// `fmi3GetInt64` (Enumerations).
    pub fn get_int64(&mut self, vrs: &[u32], out: &mut [i64]) -> Res {
        let f = F3::GetInt64;
        self.enter(f)?;
        self.expand(f, Kind::Int64, vrs, out.len(), false)?;
        let scratch = std::mem::take(&mut self.scratch);
        let mut tmp = vec![0i32; scratch.len()];
        let r = self.inner.get_integer(&scratch, &mut tmp);
        self.scratch = scratch;
        r?;
        for (o, x) in out.iter_mut().zip(tmp) {
            *o = x.into();
        }
        Ok(())
    }

    /// `fmi3GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Res {
        let f = F3::GetBoolean;
        self.enter(f)?;
        self.expand(f, Kind::Boolean, vrs, out.len(), false)?;
        let scratch = std::mem::take(&mut self.scratch);
        let r = self.inner.get_boolean(&scratch, out);
        self.scratch = scratch;
        r
    }

    /// `fmi3GetString`: the strings, copied.
    pub fn get_string(&mut self, vrs: &[u32], n_values: usize) -> Res<Vec<String>> {
        let f = F3::GetString;
        self.enter(f)?;
        self.expand(f, Kind::String, vrs, n_values, false)?;
        let scratch = std::mem::take(&mut self.scratch);
        let r = self
            .inner
            .get_string(&scratch)
            .map(|v| v.into_iter().map(str::to_string).collect());
        self.scratch = scratch;
        r
    }

    fn set_with<T>(
        &mut self,
        f: F3,
        kind: Kind,
        vrs: &[u32],
        values: &[T],
        apply: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Res,
    ) -> Res {
        self.enter(f)?;
        self.expand(f, kind, vrs, values.len(), true)?;
        let scratch = std::mem::take(&mut self.scratch);
        let r = apply(&mut self.inner, &scratch, values);
        self.scratch = scratch;
        r
    }

    /// `fmi3SetFloat64`.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Res {
        self.set_with(F3::SetFloat64, Kind::Float64, vrs, values, |i, v, x| {
            i.set_real(v, x)
        })
    }

    /// `fmi3SetInt32`.
    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Res {
        self.set_with(F3::SetInt32, Kind::Int32, vrs, values, |i, v, x| {
            i.set_integer(v, x)
        })
    }

    /// `fmi3SetInt64` (Enumerations): a value outside the 32-bit range of the value store is
    /// refused like any value that is no item of its Enumeration.
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Res {
        let f = F3::SetInt64;
        let narrow: Vec<i32> = values
            .iter()
            .map(|&x| x.clamp(i32::MIN as i64, i32::MAX as i64) as i32)
            .collect();
        if let Some(k) = values.iter().position(|&x| i32::try_from(x).is_err()) {
            self.enter(f)?;
            self.expand(f, Kind::Int64, vrs, values.len(), true)?;
            let name = self
                .scratch
                .get(k)
                .and_then(|&vr| self.inner.meta().var(fmi_core::Store::Integer, vr))
                .map(|v| v.name.clone())
                .unwrap_or_default();
            return self.fail(
                f,
                &format!("{name} = {} is not an item of its Enumeration", values[k]),
            );
        }
        self.set_with(f, Kind::Int64, vrs, &narrow, |i, v, x| i.set_integer(v, x))
    }

    /// `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Res {
        self.set_with(F3::SetBoolean, Kind::Boolean, vrs, values, |i, v, x| {
            i.set_boolean(v, x)
        })
    }

    /// `fmi3SetString`: a `None` element is a NULL pointer in the master's array.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Res {
        self.set_with(F3::SetString, Kind::String, vrs, values, |i, v, x| {
            i.set_string(v, x)
        })
    }

    /// `fmi3DoStep`: the core's step, as `fmi2DoStep`; with `earlyReturnAllowed` a model that
    /// stops at its events ([`Model::STOPS_AT_EVENTS`]) ends the step at the first event
    /// (`earlyReturn`, and with `eventModeUsed` `eventHandlingNeeded`).
    pub fn do_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Res<(Status, StepOut)> {
        self.enter(F3::DoStep)?;
        let early = self.early_return_allowed && M::STOPS_AT_EVENTS;
        let (status, stopped) = if early {
            self.inner.do_step_until_event(t, h, no_set_prior)?
        } else {
            (self.inner.do_step(t, h, no_set_prior)?, false)
        };
        // A model that ended the simulation inside the step (fmi_core::StepError::Terminate)
        // returns fmi3Discard with terminateSimulation and the time it ended at.
        let ended = self.inner.ended_by_model();
        let out = StepOut {
            event_handling_needed: stopped && self.event_mode_used && !ended,
            terminate_simulation: ended,
            early_return: stopped && !ended,
            last_successful_time: self.inner.time(),
        };
        Ok((status, out))
    }

    /// `fmi3GetFMUState`.
    pub fn get_fmu_state(&mut self, existing: usize) -> Res<usize> {
        self.enter(F3::GetFMUState)?;
        self.inner.get_fmu_state(existing)
    }

    /// `fmi3SetFMUState`: a state saved in Event Mode is restored in Step Mode (the FMU state
    /// format is the core's, which has no Event Mode of Co-Simulation).
    pub fn set_fmu_state(&mut self, addr: usize) -> Res<Status> {
        self.enter(F3::SetFMUState)?;
        let s = self.inner.set_fmu_state(addr)?;
        self.event_mode = false;
        Ok(s)
    }

    /// `fmi3FreeFMUState`.
    pub fn free_fmu_state(&mut self, addr: usize) -> Res {
        self.enter(F3::FreeFMUState)?;
        self.inner.free_fmu_state(addr)
    }

    /// `fmi3SerializedFMUStateSize`.
    pub fn serialized_size(&mut self, addr: usize) -> Res<usize> {
        self.enter(F3::SerializedFMUStateSize)?;
        self.inner.serialized_size(addr)
    }

    /// `fmi3SerializeFMUState`.
    pub fn serialize_into(&mut self, addr: usize, out: &mut [u8]) -> Res {
        self.enter(F3::SerializeFMUState)?;
        self.inner.serialize_into(addr, out)
    }

    /// `fmi3DeserializeFMUState`.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Res<usize> {
        self.enter(F3::DeserializeFMUState)?;
        self.inner.deserialize(bytes)
    }

    /// `fmi3GetNumberOfEventIndicators` and `fmi3GetNumberOfContinuousStates`: the model's
    /// numbers for a Model Exchange instance, 0 for a Co-Simulation one (it has no continuous
    /// states or event indicators the master sees).
    pub fn count(&mut self, f: F3) -> Res<usize> {
        self.enter(f)?;
        let Some(me) = self.me else { return Ok(0) };
        let (nx, nz) = (me.count)(&self.inner);
        Ok(if f == F3::GetNumberOfContinuousStates {
            nx
        } else {
            nz
        })
    }

    /// The FMI 3.0 variable and element of a core (FMI 2.0) value reference, for messages.
    pub fn var3_of(&self, store: fmi_core::Store, vr: u32) -> Option<(&Var3, usize)> {
        let i = *self.inner.meta().index[store_index(store)].get(vr as usize)?;
        self.meta3.layout.of_element(i)
    }
}

fn store_index(s: fmi_core::Store) -> usize {
    match s {
        fmi_core::Store::Real => 0,
        fmi_core::Store::Integer => 1,
        fmi_core::Store::Boolean => 2,
        fmi_core::Store::String => 3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::handle::{Real, RealArray};
    use fmi_core::{
        Ctx, Decl, ModelInfo, StateReader, StateWriter, StepError, Table, Values, VecSink,
    };
    use fmi_core::{EventUpdate, ModelExchange};

    /// `y[i] += u[i] * h` per step, with a gain parameter.
    #[derive(Clone, Debug)]
    struct Acc {
        u: RealArray<3>,
        y: RealArray<3>,
    }

    impl Model for Acc {
        const INFO: ModelInfo = ModelInfo {
            model_name: "Acc",
            model_identifier: "Acc",
            description: "accumulator",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        type Vars = (Real, RealArray<3>, RealArray<3>);
        fn declare(t: &mut Table) -> (Real, RealArray<3>, RealArray<3>) {
            let k = t.real("k", Decl::parameter().start(1.0).range(0.0, 2.0).desc("k"));
            let u = t.real_array("u", |i| Decl::input(0.0).range(-1.0, i as f64).desc("u"));
            let y = t.real_array("y", |_| Decl::output().desc("y"));
            (k, u, y)
        }
        fn new(v: &(Real, RealArray<3>, RealArray<3>), _: &Values) -> Result<Self, String> {
            Ok(Acc { u: v.1, y: v.2 })
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            self.y.set(v, [0.0; 3]);
            Ok(())
        }
        fn do_step(
            &mut self,
            v: &mut Values,
            t: f64,
            h: f64,
            _: &mut dyn Ctx,
        ) -> Result<(), StepError> {
            // k (the first Real) above 1.5 ends the simulation half way through the step.
            let end = v.real[0] > 1.5;
            let h = if end { h / 2.0 } else { h };
            for i in 0..3 {
                let y = self.y.at(i);
                y.set(v, y.get(v) + self.u.at(i).get(v) * h);
            }
            if end {
                return Err(StepError::Terminate(t + h, "k > 1.5".into()));
            }
            Ok(())
        }
        fn save(&self, _: &mut StateWriter) {}
        fn load(&mut self, _: &mut StateReader<'_>) -> Result<(), String> {
            Ok(())
        }
    }

    fn instance(event_mode: bool) -> (Instance3<Acc>, VecSink) {
        let sink = VecSink::default();
        let meta = Arc::new(Meta3::<Acc>::build().unwrap());
        let logger = Logger::new(Box::new(sink.clone()), true);
        let i = Instance3::new(meta, "t", logger, None, event_mode, false).unwrap();
        (i, sink)
    }

    #[test]
    fn arrays_are_one_reference_and_n_values_is_checked() {
        let (mut i, sink) = instance(false);
        // References: 0 time, 1 k, 2 u[3], 3 y[3].
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.set_float64(&[2], &[0.5, 1.0, 2.0]).unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.state(), State3::StepMode);
        let (s, out) = i.do_step(0.0, 0.5, false).unwrap();
        assert_eq!(
            (s, out.early_return, out.last_successful_time),
            (Status::Ok, false, 0.5)
        );
        let mut y = [0.0; 5];
        i.get_float64(&[0, 3, 0], &mut y).unwrap();
        assert_eq!(y, [0.5, 0.25, 0.5, 1.0, 0.5]);
        let mut short = [0.0; 2];
        assert_eq!(i.get_float64(&[3], &mut short), Err(Status::Error));
        let msgs = sink.0.lock().unwrap();
        assert_eq!(
            msgs.last().unwrap().2,
            "fmi3GetFloat64: nValues = 2 does not match the 3 values of y[3] (3 values)"
        );
    }

    #[test]
    fn a_model_that_ends_the_simulation_sets_terminate_simulation() {
        let (mut i, _sink) = instance(false);
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.set_float64(&[1], &[1.8]).unwrap();
        i.set_float64(&[2], &[1.0, 1.0, 1.0]).unwrap();
        i.exit_initialization_mode().unwrap();
        let (s, out) = i.do_step(0.0, 0.5, false).unwrap();
        assert_eq!(
            (
                s,
                out.terminate_simulation,
                out.early_return,
                out.last_successful_time
            ),
            (Status::Discard, true, false, 0.25)
        );
        assert_eq!(i.state(), State3::StepDiscarded);
        // The outputs at the end: y = u t.
        let mut y = [0.0; 3];
        i.get_float64(&[3], &mut y).unwrap();
        assert_eq!(y, [0.25; 3]);
        assert!(i.terminate().is_ok());
    }

    #[test]
    fn out_of_range_elements_are_named_and_nothing_is_stored() {
        let (mut i, sink) = instance(false);
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        // u[1]'s range is [-1, 1], u[3]'s [-1, 3]: 2.5 is fine for u[3] only.
        assert!(i.set_float64(&[2], &[0.0, 0.0, 2.5]).is_ok());
        assert_eq!(i.set_float64(&[2], &[2.5, 0.0, 0.0]), Err(Status::Error));
        let msgs = sink.0.lock().unwrap();
        assert_eq!(
            msgs.last().unwrap().2,
            "fmi3SetFloat64: u[1] = 2.5 is outside the allowed range [-1, 1]"
        );
    }

    #[test]
    fn the_core_s_messages_name_the_fmi3_function_and_state() {
        // k is a fixed parameter: the core refuses it after initialization, in the words of
        // FMI 3.0 (the function called, Step Mode or Event Mode, not FMI 2.0's StepComplete).
        for (event_mode, state) in [(false, "StepMode"), (true, "EventMode")] {
            let (mut i, sink) = instance(event_mode);
            i.enter_initialization_mode(None, 0.0, None).unwrap();
            i.exit_initialization_mode().unwrap();
            i.set_debug_logging(true, &["logAll", "logStatusError"])
                .unwrap();
            assert_eq!(i.set_float64(&[1], &[1.0]), Err(Status::Error));
            let msgs = sink.0.lock().unwrap();
            let texts: Vec<&str> = msgs.iter().map(|m| m.2.as_str()).collect();
            assert_eq!(
                texts[texts.len() - 2..],
                [
                    format!("fmi3SetFloat64 (state {state}, time 0)"),
                    format!(
                        "fmi3SetFloat64: k is a fixed parameter and cannot be set in state {state}"
                    ),
                ]
            );
            assert!(texts.iter().all(|t| !t.contains("fmi2")), "{texts:?}");
        }
    }

    #[test]
    fn event_mode_comes_after_initialization_with_event_mode_used() {
        let (mut i, _) = instance(true);
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.state(), State3::EventMode);
        assert_eq!(i.do_step(0.0, 0.1, false).map(|r| r.0), Err(Status::Error));
        let (mut i, _) = instance(true);
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        i.update_discrete_states().unwrap();
        i.enter_step_mode().unwrap();
        i.do_step(0.0, 0.1, false).unwrap();
        i.enter_event_mode().unwrap();
        assert_eq!(i.state(), State3::EventMode);
        i.enter_step_mode().unwrap();
        i.terminate().unwrap();
        assert_eq!(i.state(), State3::Terminated);
    }

    /// `x' = -x` on a 2-vector `x[1..2]` (derivatives `der(x[1])`, `der(x[2])`), one event
    /// indicator `x[1] - 0.5`.
    #[derive(Clone, Debug, Default)]
    struct Decay2 {
        x: [f64; 2],
    }

    impl Model for Decay2 {
        const INFO: ModelInfo = ModelInfo {
            model_name: "Decay2",
            model_identifier: "Decay2",
            description: "decays",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        type Vars = ();
        fn declare(t: &mut Table) {
            let x = t.real_array::<2>("x", |_| Decl::output().desc("x"));
            for i in 0..2 {
                let _ = t.real(
                    format!("der(x[{}])", i + 1),
                    Decl::local().desc("dx/dt").derivative_of(x.at(i).vr()),
                );
            }
            t.model_exchange(1);
        }
        fn new(_: &(), _: &Values) -> Result<Self, String> {
            Ok(Decay2::default())
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            self.x = [1.0, 2.0];
            v.real[0] = 1.0;
            v.real[1] = 2.0;
            Ok(())
        }
        fn do_step(
            &mut self,
            _: &mut Values,
            _: f64,
            _: f64,
            _: &mut dyn Ctx,
        ) -> Result<(), StepError> {
            Err(StepError::Error("Model Exchange only".into()))
        }
        fn save(&self, w: &mut StateWriter) {
            w.f64(self.x[0]);
            w.f64(self.x[1]);
        }
        fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
            self.x = [r.f64()?, r.f64()?];
            Ok(())
        }
    }

    impl ModelExchange for Decay2 {
        fn continuous_states(&self, x: &mut [f64]) {
            x.copy_from_slice(&self.x);
        }
        fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
            self.x = [x[0], x[1]];
            Ok(())
        }
        fn derivatives(&mut self, _: &Values, _: f64, dx: &mut [f64]) -> Result<(), String> {
            dx[0] = -self.x[0];
            dx[1] = -self.x[1];
            Ok(())
        }
        fn event_indicators(&mut self, _: &Values, _: f64, z: &mut [f64]) -> Result<(), String> {
            z[0] = self.x[0] - 0.5;
            Ok(())
        }
        fn exchange_outputs(&mut self, v: &mut Values, _: f64) -> Result<(), String> {
            v.real[..2].copy_from_slice(&self.x);
            v.real[2] = -self.x[0];
            v.real[3] = -self.x[1];
            Ok(())
        }
        fn update_discrete_states(
            &mut self,
            v: &mut Values,
            t: f64,
            _: &mut dyn Ctx,
        ) -> Result<EventUpdate, String> {
            self.exchange_outputs(v, t)?;
            Ok(EventUpdate::default())
        }
    }

    fn me_instance() -> (Instance3<Decay2>, VecSink) {
        let sink = VecSink::default();
        let meta = Arc::new(Meta3::<Decay2>::build().unwrap());
        let logger = Logger::new(Box::new(sink.clone()), true);
        let i = Instance3::new_model_exchange(meta, MeFns::of(), "t", logger, None).unwrap();
        (i, sink)
    }

    fn last(s: &VecSink) -> String {
        s.0.lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    #[test]
    fn model_exchange_runs_fmi3_s_state_machine_over_the_core_instance() {
        let (mut i, s) = me_instance();
        let mut dx = [0.0; 2];
        assert_eq!(i.get_derivatives(&mut dx), Err(Status::Error));
        assert_eq!(
            last(&s),
            "fmi3GetContinuousStateDerivatives: illegal call in state Instantiated"
        );
        let (mut i, s) = me_instance();
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.state(), State3::EventMode);
        assert_eq!(i.set_continuous_states(&[0.0, 0.0]), Err(Status::Error));
        assert_eq!(
            last(&s),
            "fmi3SetContinuousStates: illegal call in state EventMode"
        );
        let (mut i, s) = me_instance();
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.update_discrete_states(), Ok(EventUpdate::default()));
        assert_eq!(i.do_step(0.0, 0.1, false).map(|r| r.0), Err(Status::Error));
        assert!(last(&s).starts_with("fmi3DoStep: a Co-Simulation function"));
        let (mut i, s) = me_instance();
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        i.update_discrete_states().unwrap();
        i.enter_continuous_time_mode().unwrap();
        assert_eq!(i.state(), State3::ContinuousTimeMode);
        assert_eq!(
            (
                i.count(F3::GetNumberOfContinuousStates),
                i.count(F3::GetNumberOfEventIndicators)
            ),
            (Ok(2), Ok(1))
        );
        assert_eq!(i.get_derivatives(&mut dx), Ok(Status::Ok));
        assert_eq!(dx, [-1.0, -2.0]);
        i.set_time(0.5).unwrap();
        i.set_continuous_states(&[0.25, 1.0]).unwrap();
        // The derivatives as the array der(x) (reference 2) and the event indicators as the
        // array event_indicator (reference 3), beside time.
        let mut out = [0.0; 4];
        i.get_float64(&[0, 2, 3], &mut out).unwrap();
        assert_eq!(out, [0.5, -0.25, -1.0, 0.25 - 0.5]);
        assert_eq!(i.get_event_indicators(&mut [0.0; 2]), Err(Status::Error));
        assert_eq!(
            last(&s),
            "fmi3GetEventIndicators: nEventIndicators = 2 but this FMU has 1 event indicators"
        );
    }
}
