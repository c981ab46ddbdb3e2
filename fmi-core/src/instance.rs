//! One FMU instance, in safe Rust: the FMI semantics (state machine, argument and range checks,
//! initialization, stepping, FMU states) without any raw pointer. Each face's C side (`fmi2::ffi`, `fmi3::ffi`) turns the C
//! calls into calls of these methods.

pub use crate::face::Face;
pub use crate::logger::{Logger, NullSink, Sink, Status, VecSink};
pub use crate::meta::Meta;
pub use crate::snapshot::Snapshot;

mod derivatives;
mod model_exchange;

use crate::exchange::Exchange;
use crate::logger::LogCtx;
use crate::model::{Category, Model, StepEnd, StepError, Values};
use crate::state::{Func, State};
use crate::vars::store_index;
use crate::vars::{Causality, Initial, Store, Variability, Variable};
use std::sync::Arc;

/// Relative tolerance when comparing the master's time with the instance's (relative to the
/// time), bounded by [`STEP_TOLERANCE`] times the step size.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Largest mismatch between the master's time and the instance's, and largest rounding of
/// `t + h`, as a fraction of the step size `h`: whatever the time's magnitude, a step that
/// starts elsewhere (a gap, a step back, a skipped step) or cannot advance the time by `h`
/// is refused.
pub const STEP_TOLERANCE: f64 = 1e-3;

/// The tolerance when comparing times near `t` for a step of size `h`.
pub fn time_tolerance(t: f64, h: f64) -> f64 {
    (TIME_TOLERANCE * t.abs().max(1.0)).min(STEP_TOLERANCE * h)
}

/// One instance of a model.
pub struct Instance<M: Model> {
    meta: Arc<Meta<M>>,
    /// The standard the master calls through: names in messages.
    face: &'static Face,
    /// The face's running function and the name of its state, when the face names them
    /// itself ([`Instance::call_as`]).
    shown: Option<(&'static str, &'static str)>,
    name: String,
    logger: Logger,
    state: State,
    /// The state the last error left (Error itself where unknown: a deserialized FMU state
    /// saved in Error).
    failed_in: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    no_set_prior: bool,
    dirty: bool,
    /// The last step ended with [`StepError::Terminate`].
    ended_by_model: bool,
    values: Values,
    /// Start values with the instance's parameter file applied (what `fmi2Reset` restores).
    initial_values: Values,
    model: M,
    /// FMU states handed out by `fmi2GetFMUstate`/`fmi2DeSerializeFMUstate`; the master holds
    /// their addresses. Owned here, so freeing the instance frees them.
    snapshots: Vec<Box<Snapshot<M>>>,
    serialized: Vec<u8>,
    /// The values before the running step, to roll a failed step back (allocated once).
    good_values: Values,
    /// The model's internal state before the running step ([`Model::save`]), likewise.
    good_model: crate::model::StateWriter,
    /// `Some` for an instance of Model Exchange (`fmi2Instantiate` with
    /// `fmi2ModelExchange`), `None` for Co-Simulation.
    exchange: Option<Exchange<M>>,
    /// Number of continuous states (the table's derivatives).
    nx: usize,
    /// Number of event indicators (the table's `model_exchange`).
    nz: usize,
    /// The last exact Jacobian and what it was computed from ([`Model::jacobian`]).
    jacobian: Option<Box<derivatives::Cache>>,
}

impl<M: Model> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("state", &self.state)
            .field("time", &self.time)
            .finish()
    }
}

/// Result of a call: the status, with the message already logged.
pub type Res<T = ()> = Result<T, Status>;

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate` after the pointer checks: `parameter_file` is the instance's
    /// parameter file (path, contents) if it has one; its start values come from
    /// [`Meta::start_values`] (each distinct file parsed once).
    pub fn new(
        meta: Arc<Meta<M>>,
        face: &'static Face,
        name: &str,
        logger: Logger,
        parameter_file: Option<(&str, &str)>,
    ) -> Result<Self, (Logger, String)> {
        let values = match meta.start_values(parameter_file) {
            Ok(v) => v,
            Err(e) => return Err((logger, e)),
        };
        let model = match meta.model(&values) {
            Ok(m) => m,
            Err(e) => return Err((logger, e)),
        };
        let (nx, nz) = (
            meta.table.states().len(),
            meta.table.event_indicators.unwrap_or(0),
        );
        Ok(Instance {
            meta,
            face,
            shown: None,
            exchange: None,
            nx,
            nz,
            name: name.to_string(),
            logger,
            state: State::Instantiated,
            failed_in: State::Instantiated,
            time: M::INFO.start_time,
            start_time: M::INFO.start_time,
            stop_time: None,
            last_successful_time: M::INFO.start_time,
            no_set_prior: false,
            dirty: true,
            ended_by_model: false,
            initial_values: values.clone(),
            good_values: values.clone(),
            values,
            model,
            snapshots: Vec::new(),
            serialized: Vec::new(),
            good_model: crate::model::StateWriter::default(),
            jacobian: None,
        })
    }

    /// Makes the instance one of Model Exchange (`Some`, right after [`Instance::new`]).
    pub fn set_exchange(&mut self, exchange: Option<Exchange<M>>) {
        self.exchange = exchange;
    }

    /// Whether the instance was instantiated for Model Exchange.
    pub fn is_model_exchange(&self) -> bool {
        self.exchange.is_some()
    }

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }
    /// The current time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The model's shared data.
    pub fn meta(&self) -> &Arc<Meta<M>> {
        &self.meta
    }
    /// All current values (read-only).
    pub fn values(&self) -> &Values {
        &self.values
    }
    /// The logger.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    /// The face the instance was created through.
    pub fn face(&self) -> &'static Face {
        self.face
    }

    /// Names the running call and its state for the messages of the calls that follow (until
    /// the next `call_as`): for a face whose function does more than one core operation, or
    /// whose states split one of the core's (see [`crate::face`]).
    pub fn call_as(&mut self, func: &'static str, state: &'static str) {
        self.shown = Some((func, state));
    }

    /// The C name of the running function for core operation `f`.
    pub fn fname(&self, f: Func) -> &'static str {
        match self.shown {
            Some((name, _)) => name,
            None => (self.face.func)(f),
        }
    }

    /// The name of state `s` in the face's standard (the running call's own, for the current
    /// state, when the face named it).
    pub fn state_name(&self, s: State) -> &'static str {
        match self.shown {
            Some((_, name)) if s == self.state => name,
            _ => (self.face.state)(s),
        }
    }

    /// Logs an error of function `f` and moves to the Error state.
    pub fn fail<T>(&mut self, f: Func, message: &str) -> Res<T> {
        self.logger
            .log(Category::Error, &format!("{}: {message}", self.fname(f)));
        self.record_error();
        Err(Status::Error)
    }

    /// Moves to the Error state (not out of Fatal), remembering the state it left.
    fn record_error(&mut self) {
        if !matches!(self.state, State::Error | State::Fatal) {
            self.failed_in = self.state;
        }
        if self.state != State::Fatal {
            self.state = State::Error;
        }
    }

    /// As [`Instance::fail`] for a function of another export layer (FMI 3.0), named by its
    /// C name: logs `name: message` and moves to the Error state.
    pub fn fail_as<T>(&mut self, name: &str, message: &str) -> Res<T> {
        self.logger
            .log(Category::Error, &format!("{name}: {message}"));
        self.record_error();
        Err(Status::Error)
    }

    /// As [`Instance::fatal`] for a function of another export layer, named by its C name.
    pub fn fatal_as(&mut self, name: &str, message: &str) -> Status {
        self.logger
            .log(Category::Fatal, &format!("{name}: {message}"));
        self.state = State::Fatal;
        Status::Fatal
    }

    /// Logs a fatal error (a panic inside the model) and moves to the Fatal state.
    pub fn fatal(&mut self, f: Func, message: &str) -> Status {
        self.logger
            .log(Category::Fatal, &format!("{}: {message}", self.fname(f)));
        self.state = State::Fatal;
        Status::Fatal
    }

    /// Logs the warning of a call that returns `fmi2Warning`: sent even with logging off, as
    /// FMI 2.0 (section 2.1.3) defines `fmi2Warning` as "the logger was called".
    pub fn warn(&self, f: Func, message: &str) {
        self.logger
            .always(Category::Warning, &format!("{}: {message}", self.fname(f)));
    }

    /// Checks the state table; logs every call in the `logAll` category.
    pub fn enter(&mut self, f: Func) -> Res {
        if self.logger.enabled(Category::Calls) {
            self.logger.log(
                Category::Calls,
                &format!(
                    "{} (state {}, time {})",
                    self.fname(f),
                    self.state_name(self.state),
                    self.time
                ),
            );
        }
        if f.allowed_in(self.state) {
            Ok(())
        } else if f == Func::CancelStep {
            let s = self.state_name(self.state);
            self.fail(
                f,
                &format!(
                    "illegal call in state {s} (this FMU steps synchronously: \
                     canRunAsynchronuously is false, so there is never a step to cancel)"
                ),
            )
        } else {
            let s = self.state_name(self.state);
            self.fail(f, &format!("illegal call in state {s}"))
        }
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Res<Status> {
        self.enter(Func::SetDebugLogging)?;
        let unknown = self.logger.set(on, categories);
        if unknown.is_empty() {
            Ok(Status::Ok)
        } else {
            let known: Vec<&str> = Category::ALL.iter().map(|c| c.1).collect();
            self.warn(
                Func::SetDebugLogging,
                &format!(
                    "unknown log categories {} ignored (known: {})",
                    unknown.join(", "),
                    known.join(", ")
                ),
            );
            Ok(Status::Warning)
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Res {
        let f = Func::SetupExperiment;
        self.enter(f)?;
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.fail(f, &format!("tolerance = {tol} must be a finite number > 0"));
            }
        }
        if !start.is_finite() {
            return self.fail(f, &format!("startTime = {start} is not a finite number"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.fail(
                    f,
                    &format!("stopTime = {stop} must be a finite number >= startTime = {start}"),
                );
            }
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Res {
        self.enter(Func::EnterInitializationMode)?;
        self.state = State::InitializationMode;
        self.dirty = true;
        Ok(())
    }

    fn initialize(&mut self, f: Func) -> Res {
        let mut values = self.values.clone();
        let r = {
            let mut ctx = LogCtx(&self.logger, self.time);
            self.model.initialize(&mut values, &mut ctx)
        };
        match r {
            Ok(()) => {}
            Err(e) => return self.fail(f, &format!("initialization failed: {e}")),
        }
        if let Some(msg) = self.non_finite_output(&values) {
            return self.fail(f, &format!("initialization produced {msg}"));
        }
        self.values = values;
        self.dirty = false;
        Ok(())
    }

    fn non_finite_output(&self, values: &Values) -> Option<String> {
        // A branch-free scan first (vectorised): most steps have nothing to report.
        const EXP: u64 = 0x7ff0_0000_0000_0000;
        if !values
            .real
            .iter()
            .fold(false, |bad, x| bad | (x.to_bits() & EXP == EXP))
        {
            return None;
        }
        values.real.iter().position(|x| !x.is_finite()).map(|i| {
            let name = self
                .meta
                .var(Store::Real, i as u32)
                .map(|v| v.name.as_str())
                .unwrap_or("?");
            format!("{name} = {}", values.real[i])
        })
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Res {
        let f = Func::ExitInitializationMode;
        self.enter(f)?;
        self.initialize(f)?;
        // Model Exchange goes on in event mode (FMI 2.0 section 3.2.3), Co-Simulation can step.
        self.state = if self.exchange.is_some() {
            State::EventMode
        } else {
            State::StepComplete
        };
        self.last_successful_time = self.time;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Res {
        self.enter(Func::Terminate)?;
        self.state = State::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state right after instantiation (FMU states are kept).
    pub fn reset(&mut self) -> Res {
        let f = Func::Reset;
        self.enter(f)?;
        let model = match self.meta.model(&self.initial_values) {
            Ok(m) => m,
            Err(e) => return self.fail(f, &format!("could not rebuild the model: {e}")),
        };
        self.model = model;
        self.values = self.initial_values.clone();
        self.state = State::Instantiated;
        self.time = M::INFO.start_time;
        self.start_time = M::INFO.start_time;
        self.stop_time = None;
        self.last_successful_time = self.time;
        self.no_set_prior = false;
        self.dirty = true;
        Ok(())
    }

    /// Checks a value reference; returns the variable's index in the table.
    fn lookup(&mut self, f: Func, store: Store, vr: u32) -> Res<usize> {
        match self.meta.index[store_index(store)].get(vr as usize) {
            Some(&i) => Ok(i),
            None => {
                let n = self.meta.table.count(store);
                let range = if n == 0 {
                    format!("this FMU has no {} variables", store.name())
                } else {
                    format!("{} references are 0..{}", store.name(), n - 1)
                };
                self.fail(f, &format!("unknown value reference {vr} ({range})"))
            }
        }
    }

    /// Before a get in initialization mode, recompute the outputs from what was set; in
    /// Model Exchange after initialization, from the time, states and inputs set since the
    /// last get ([`Instance::outputs_follow_states`]).
    fn prepare_get(&mut self, f: Func) -> Res {
        self.enter(f)?;
        self.refresh_for_get(f)
    }

    /// What [`Instance::prepare_get`] does after the state check.
    fn refresh_for_get(&mut self, f: Func) -> Res {
        if self.state == State::InitializationMode && self.dirty {
            self.initialize(f)?;
        }
        if self.dirty && self.outputs_follow_states() {
            self.refresh_outputs(f)?;
        }
        Ok(())
    }

    /// Model Exchange: whether the outputs are those of the current time and continuous
    /// states, computed at the first get after a change: in event and continuous-time mode,
    /// and in Terminated and Error when reached from them, so that a get after fmi2Terminate
    /// or a refused call never answers with the values of an earlier time.
    fn outputs_follow_states(&self) -> bool {
        let running = |s| matches!(s, State::EventMode | State::ContinuousTimeMode);
        self.exchange.is_some()
            && match self.state {
                State::Terminated => true,
                State::Error => running(self.failed_in),
                s => running(s),
            }
    }

    /// Model Exchange: writes the outputs at the current time and state
    /// ([`crate::ModelExchange::exchange_outputs`]); a failure or a non-finite output is an
    /// error and changes no value.
    fn refresh_outputs(&mut self, f: Func) -> Res {
        let Some(x) = self.exchange else {
            return Ok(());
        };
        let mut values = self.values.clone();
        if let Err(e) = (x.outputs)(&mut self.model, &mut values, self.time) {
            return self.fail(f, &format!("outputs at time {} failed: {e}", self.time));
        }
        if let Some(msg) = self.non_finite_output(&values) {
            return self.fail(f, &format!("the state at time {} gives {msg}", self.time));
        }
        self.values = values;
        self.dirty = false;
        Ok(())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Res {
        self.get(Func::GetReal, Store::Real, vrs, out, |v, i| v.real[i])
    }
    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Res {
        self.get(Func::GetInteger, Store::Integer, vrs, out, |v, i| {
            v.integer[i]
        })
    }
    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Res {
        self.get(Func::GetBoolean, Store::Boolean, vrs, out, |v, i| {
            v.boolean[i]
        })
    }
    /// `fmi2GetString`: the strings, borrowed from the instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Res<Vec<&str>> {
        let f = Func::GetString;
        self.prepare_get(f)?;
        for &vr in vrs {
            self.lookup(f, Store::String, vr)?;
        }
        Ok(vrs
            .iter()
            .map(|&vr| self.values.string[vr as usize].as_str())
            .collect())
    }

    fn get<T: Copy>(
        &mut self,
        f: Func,
        store: Store,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> T,
    ) -> Res {
        self.prepare_get(f)?;
        for &vr in vrs {
            self.lookup(f, store, vr)?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = read(&self.values, vr as usize);
        }
        Ok(())
    }

    /// Whether `var` may be set in the current state (the footnotes of the state table).
    fn settable(&self, var: &Variable) -> Result<(), String> {
        let d = &var.decl;
        let name = &var.name;
        let s = self.state;
        if d.variability == Variability::Constant {
            return Err(format!("{name} is a constant and cannot be set"));
        }
        match d.causality {
            Causality::Output => return Err(format!("{name} is an output and cannot be set")),
            Causality::CalculatedParameter => {
                return Err(format!(
                    "{name} is a calculated parameter and cannot be set"
                ))
            }
            Causality::Local => {
                return Err(format!("{name} is a local variable and cannot be set"))
            }
            // Model Exchange's continuous-time mode: only continuous inputs (section 3.2.3).
            Causality::Input
                if s == State::ContinuousTimeMode && d.variability != Variability::Continuous =>
            {
                return Err(format!(
                    "{name} is a discrete input: in state {} only continuous inputs can be set \
                     (call {} first)",
                    self.state_name(s),
                    (self.face.func)(Func::EnterEventMode)
                ))
            }
            Causality::Input => return Ok(()),
            Causality::Parameter => {}
        }
        let exact = var.effective_initial() == Some(Initial::Exact);
        let ok = match s {
            State::Instantiated | State::InitializationMode => exact,
            State::StepComplete | State::EventMode => d.variability == Variability::Tunable,
            _ => false,
        };
        if ok {
            Ok(())
        } else if d.variability == Variability::Fixed {
            Err(format!(
                "{name} is a fixed parameter and cannot be set in state {}",
                self.state_name(s)
            ))
        } else {
            Err(format!(
                "{name} cannot be set in state {}",
                self.state_name(s)
            ))
        }
    }

    fn check_all<T>(
        &mut self,
        f: Func,
        store: Store,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Meta<M>, &Variable, &T) -> Result<(), String>,
    ) -> Res {
        self.enter(f)?;
        let meta = Arc::clone(&self.meta);
        for (&vr, x) in vrs.iter().zip(values) {
            let var = &meta.table.vars[self.lookup(f, store, vr)?];
            if let Err(e) = self.settable(var).and_then(|()| check(&meta, var, x)) {
                return self.fail(f, &e);
            }
        }
        Ok(())
    }

    /// Marks the outputs as possibly stale: in initialization mode the next get recomputes
    /// them; after initialization the next step does (an FMU state saved before that step
    /// keeps the mark, so its outputs are not required to follow from its internal state).
    fn after_set(&mut self) {
        self.dirty = true;
    }

    /// `fmi2SetReal`: all values are checked before any is stored.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Res {
        self.check_all(Func::SetReal, Store::Real, vrs, values, |meta, var, &x| {
            meta.table
                .check_value(var, x)
                .map_err(|e| format!("{} = {e}", var.name))
        })?;
        for (&vr, &x) in vrs.iter().zip(values) {
            self.values.real[vr as usize] = x;
        }
        self.after_set();
        Ok(())
    }

    /// `fmi2SetInteger`: all values are checked before any is stored; an Enumeration takes
    /// only the values of its items.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Res {
        self.check_all(
            Func::SetInteger,
            Store::Integer,
            vrs,
            values,
            |meta, var, &x| {
                meta.table
                    .check_value(var, x as f64)
                    .map_err(|e| format!("{} = {e}", var.name))
            },
        )?;
        for (&vr, &x) in vrs.iter().zip(values) {
            self.values.integer[vr as usize] = x;
        }
        self.after_set();
        Ok(())
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Res {
        self.check_all(Func::SetBoolean, Store::Boolean, vrs, values, |_, _, _| {
            Ok(())
        })?;
        for (&vr, &x) in vrs.iter().zip(values) {
            self.values.boolean[vr as usize] = x;
        }
        self.after_set();
        Ok(())
    }

    /// `fmi2SetString`. A `None` element is a NULL pointer in the master's array.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Res {
        self.check_all(
            Func::SetString,
            Store::String,
            vrs,
            values,
            |_, var, x| match x {
                Some(_) => Ok(()),
                None => Err(format!("{} = NULL is not a string", var.name)),
            },
        )?;
        for (&vr, x) in vrs.iter().zip(values) {
            self.values.string[vr as usize] = x.unwrap_or_default().to_string();
        }
        self.after_set();
        Ok(())
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Res<Status> {
        self.step(t, h, no_set_prior, false).map(|r| r.0)
    }

    /// A step that may end early, at the first event the model meets
    /// ([`Model::do_step_until_event`]; FMI 3.0's early return). The same checks, roll-back
    /// and FMU-state rules as [`Instance::do_step`]; the time advances to where the step
    /// ended. Returns the status and whether the step stopped at an event before `t + h`.
    pub fn do_step_until_event(
        &mut self,
        t: f64,
        h: f64,
        no_set_prior: bool,
    ) -> Res<(Status, bool)> {
        self.step(t, h, no_set_prior, true)
    }

    fn step(&mut self, t: f64, h: f64, no_set_prior: bool, early: bool) -> Res<(Status, bool)> {
        let f = Func::DoStep;
        self.enter(f)?;
        if !(h.is_finite() && h > 0.0) {
            return self.fail(
                f,
                &format!(
                    "communicationStepSize = {} must be > 0",
                    crate::vars::fmt_num(h)
                ),
            );
        }
        let tol = time_tolerance(self.time, h);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return self.fail(
                f,
                &format!(
                    "currentCommunicationPoint = {} does not match the FMU's time {} (allowed \
                     difference {})",
                    crate::vars::fmt_num(t),
                    crate::vars::fmt_num(self.time),
                    crate::vars::fmt_num(tol)
                ),
            );
        }
        let end = t + h;
        // t and h are finite here, so end is never NaN (an overflow to inf is refused too).
        if end <= t || ((end - t) - h).abs() > STEP_TOLERANCE * h {
            return self.fail(
                f,
                &format!(
                    "communicationStepSize = {} cannot advance the time {}: t + h rounds to {} \
                     (the step would not be a step of size h)",
                    crate::vars::fmt_num(h),
                    crate::vars::fmt_num(t),
                    crate::vars::fmt_num(end)
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if end > stop + time_tolerance(stop, h) {
                return self.fail(
                    f,
                    &format!(
                        "a step from {t} by {h} ends after stopTime = {stop} set in {}",
                        (self.face.func)(Func::SetupExperiment)
                    ),
                );
            }
        }
        self.no_set_prior = no_set_prior;
        self.ended_by_model = false;
        // Keep what a failed step must leave behind: the values and the model's internal
        // state of the last good step (into buffers allocated once).
        self.keep_good();
        let r = {
            let mut ctx = LogCtx(&self.logger, t);
            if early {
                self.model
                    .do_step_until_event(&mut self.values, t, h, &mut ctx)
            } else {
                self.model
                    .do_step(&mut self.values, t, h, &mut ctx)
                    .map(|()| StepEnd::Full)
            }
        };
        match r {
            Ok(ended) => {
                if let Some(msg) = self.non_finite_output(&self.values) {
                    self.roll_back();
                    return self.fail(f, &format!("the step from {t} by {h} produced {msg}"));
                }
                let stopped = match ended {
                    StepEnd::Event(te) if te > t && te < end => Some(te),
                    _ => None,
                };
                self.time = stopped.unwrap_or(end);
                self.last_successful_time = self.time;
                self.dirty = false;
                Ok((Status::Ok, stopped.is_some()))
            }
            Err(StepError::Discard(msg)) => {
                self.roll_back();
                self.logger.discard(&format!(
                    "{}: step from {t} by {h} discarded: {msg}",
                    self.fname(f)
                ));
                self.state = State::StepFailed;
                Ok((Status::Discard, false))
            }
            Err(StepError::Error(msg)) => {
                self.roll_back();
                self.fail(f, &format!("step from {t} by {h} failed: {msg}"))
            }
            Err(StepError::Terminate(te, msg)) => {
                if let Some(bad) = self.non_finite_output(&self.values) {
                    self.roll_back();
                    return self.fail(f, &format!("the step from {t} by {h} produced {bad}"));
                }
                self.time = te.clamp(t, end);
                self.last_successful_time = self.time;
                self.dirty = false;
                self.ended_by_model = true;
                self.logger.discard(&format!(
                    "{}: the model ended the simulation at t = {}: {msg}",
                    self.fname(f),
                    self.time
                ));
                self.state = State::StepFailed;
                Ok((Status::Discard, self.time < end))
            }
        }
    }

    /// Whether the last step ended because the model ended the simulation
    /// ([`StepError::Terminate`]): FMI 3.0's `terminateSimulation`.
    pub fn ended_by_model(&self) -> bool {
        self.ended_by_model
    }

    fn keep_good(&mut self) {
        let (g, v) = (&mut self.good_values, &self.values);
        g.real.copy_from_slice(&v.real);
        g.integer.copy_from_slice(&v.integer);
        g.boolean.copy_from_slice(&v.boolean);
        for (a, b) in g.string.iter_mut().zip(&v.string) {
            a.clone_from(b);
        }
        self.good_model.buf.clear();
        self.model.save(&mut self.good_model);
    }

    /// Puts back the values and the model of the last good step (after a failed one).
    fn roll_back(&mut self) {
        std::mem::swap(&mut self.values, &mut self.good_values);
        let rebuilt = self.meta.model(&self.values).and_then(|mut m| {
            m.load(&mut crate::model::StateReader::new(&self.good_model.buf))
                .map(|()| m)
        });
        match rebuilt {
            Ok(m) => self.model = m,
            // Cannot happen for a model whose load reads what its save wrote; say so if it
            // does (the outputs are still the last good ones).
            Err(e) => self.logger.log(
                Category::Error,
                &format!(
                    "{}: the model could not be rolled back: {e}",
                    (self.face.func)(Func::DoStep)
                ),
            ),
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Res<f64> {
        self.enter(Func::GetRealStatus)?;
        Ok(self.last_successful_time)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: true once a step failed (the model cannot go on
    /// from there without a restored state).
    pub fn terminated_status(&mut self) -> Res<bool> {
        self.enter(Func::GetBooleanStatus)?;
        Ok(self.state == State::StepFailed)
    }

    /// Logs that a function is not supported by this FMU and fails.
    pub fn unsupported(&mut self, f: Func, why: &str) -> Res {
        self.enter(f)?;
        self.fail(f, &format!("not supported: {why}"))
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            failed_in: self.failed_in,
            time: self.time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            dirty: self.dirty,
            values: self.values.clone(),
            model: self.model.clone(),
        }
    }

    fn find_snapshot(&self, addr: usize) -> Option<usize> {
        self.snapshots
            .iter()
            .position(|s| std::ptr::from_ref::<Snapshot<M>>(s) as usize == addr)
    }

    /// `fmi2GetFMUstate`: `existing` is the address the master passed in `*FMUstate` (0 for
    /// NULL); an address this instance handed out is overwritten in place, anything else gets a
    /// new state. Returns the state's address.
    pub fn get_fmu_state(&mut self, existing: usize) -> Res<usize> {
        self.enter(Func::GetFMUstate)?;
        let snap = self.snapshot();
        if let Some(i) = self.find_snapshot(existing) {
            *self.snapshots[i] = snap;
            return Ok(existing);
        }
        self.snapshots.push(Box::new(snap));
        let last = self
            .snapshots
            .last()
            .map(|b| std::ptr::from_ref::<Snapshot<M>>(b) as usize);
        Ok(last.unwrap_or(0))
    }

    fn known_snapshot(&mut self, f: Func, addr: usize) -> Res<usize> {
        match self.find_snapshot(addr) {
            Some(i) => Ok(i),
            None if addr == 0 => self.fail(f, &format!("{} is NULL", self.face.fmu_state)),
            None => self.fail(
                f,
                &format!(
                    "{} {addr:#x} was not created by this instance (or was freed)",
                    self.face.fmu_state
                ),
            ),
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, addr: usize) -> Res<Status> {
        let f = Func::SetFMUstate;
        self.enter(f)?;
        let i = self.known_snapshot(f, addr)?;
        let me = self.exchange.is_some();
        if !self.snapshots[i].state.belongs_to(me) {
            // The master's mistake, and nothing changed: the instance stays usable (as for a
            // refused blob).
            let kind = |me: bool| {
                if me {
                    "Model Exchange"
                } else {
                    "Co-Simulation"
                }
            };
            self.logger.log(
                Category::Error,
                &format!(
                    "{}: the FMU state is in state {} of {}, this instance is one of {}",
                    self.fname(f),
                    (self.face.state)(self.snapshots[i].state),
                    kind(!me),
                    kind(me)
                ),
            );
            return Err(Status::Error);
        }
        let snap = (*self.snapshots[i]).clone();
        let mut status = Status::Ok;
        if self.no_set_prior && snap.time < self.time {
            self.warn(
                f,
                &format!(
                    "restoring time {} before the current time {} although the master \
                     promised not to (noSetFMUStatePriorToCurrentPoint)",
                    snap.time, self.time
                ),
            );
            status = Status::Warning;
        }
        self.restore(snap);
        Ok(status)
    }

    fn restore(&mut self, s: Snapshot<M>) {
        self.state = s.state;
        self.failed_in = s.failed_in;
        self.time = s.time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.dirty = s.dirty;
        self.values = s.values;
        self.model = s.model;
    }

    /// `fmi2FreeFMUstate`. NULL is accepted and does nothing.
    pub fn free_fmu_state(&mut self, addr: usize) -> Res {
        let f = Func::FreeFMUstate;
        self.enter(f)?;
        if addr == 0 {
            return Ok(());
        }
        let i = self.known_snapshot(f, addr)?;
        self.snapshots.remove(i);
        Ok(())
    }

    /// Number of FMU states this instance holds.
    pub fn fmu_state_count(&self) -> usize {
        self.snapshots.len()
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_size(&mut self, addr: usize) -> Res<usize> {
        let f = Func::SerializedFMUstateSize;
        self.enter(f)?;
        let i = self.known_snapshot(f, addr)?;
        self.serialized = crate::snapshot::serialize(&self.meta, &self.snapshots[i]);
        Ok(self.serialized.len())
    }

    /// `fmi2SerializeFMUstate` into `out`, whose length must be the serialized size.
    pub fn serialize_into(&mut self, addr: usize, out: &mut [u8]) -> Res {
        let f = Func::SerializeFMUstate;
        self.enter(f)?;
        let i = self.known_snapshot(f, addr)?;
        let bytes = crate::snapshot::serialize(&self.meta, &self.snapshots[i]);
        if out.len() != bytes.len() {
            let msg = format!(
                "size = {} but the state needs {} bytes (ask {})",
                out.len(),
                bytes.len(),
                (self.face.func)(Func::SerializedFMUstateSize)
            );
            // Like a refused blob in fmi2DeSerializeFMUstate: a bad buffer of the FMU-state
            // functions is the master's mistake and touched nothing, so the instance stays
            // usable (docs/hardening.md, "Decisions").
            self.logger
                .log(Category::Error, &format!("{}: {msg}", self.fname(f)));
            return Err(Status::Error);
        }
        out.copy_from_slice(&bytes);
        Ok(())
    }

    /// `fmi2DeSerializeFMUstate`: checks the blob completely, then registers it as a new FMU
    /// state and returns its address. A bad blob changes nothing.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Res<usize> {
        let f = Func::DeSerializeFMUstate;
        self.enter(f)?;
        match crate::snapshot::parse(&self.meta, bytes) {
            Ok(snap) => {
                self.snapshots.push(Box::new(snap));
                let last = self
                    .snapshots
                    .last()
                    .map(|b| std::ptr::from_ref::<Snapshot<M>>(b) as usize);
                Ok(last.unwrap_or(0))
            }
            Err(e) => {
                // A refused blob is the master's mistake, not the instance's: report the error
                // but keep the instance usable, so it "changes nothing".
                self.logger
                    .log(Category::Error, &format!("{}: {e}", self.fname(f)));
                Err(Status::Error)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Ctx, StateReader, StateWriter};
    use crate::Decl;

    #[derive(Clone, Debug, Default)]
    struct Counter {
        n: f64,
    }

    impl Model for Counter {
        const INFO: crate::ModelInfo = crate::ModelInfo {
            model_name: "Counter",
            model_identifier: "Counter",
            description: "counts",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        type Vars = ();
        fn declare(t: &mut crate::Table) {
            let _ = t.real(
                "rate",
                Decl::parameter().start(1.0).range(0.0, 10.0).desc("rate"),
            );
            let _ = t.real("gain", Decl::tunable().start(1.0).desc("gain"));
            let _ = t.real("u", Decl::input(0.0).range(-1.0, 1.0).desc("u"));
            let _ = t.real("n", Decl::output().desc("n"));
        }
        fn new(_: &(), _: &Values) -> Result<Self, String> {
            Ok(Counter::default())
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            self.n = 0.0;
            v.real[3] = 0.0;
            Ok(())
        }
        fn do_step(
            &mut self,
            v: &mut Values,
            _: f64,
            h: f64,
            _: &mut dyn Ctx,
        ) -> Result<(), StepError> {
            self.n += h * v.real[0] * v.real[1] + v.real[2];
            v.real[3] = self.n;
            Ok(())
        }
        fn save(&self, w: &mut StateWriter) {
            w.f64(self.n);
        }
        fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
            self.n = r.f64()?;
            Ok(())
        }
    }

    fn meta() -> Arc<Meta<Counter>> {
        Arc::new(Meta::build().unwrap())
    }

    fn instance() -> (Instance<Counter>, VecSink) {
        let sink = VecSink::default();
        let logger = Logger::new(Box::new(sink.clone()), true);
        (
            Instance::new(meta(), &crate::face::TEST, "c", logger, None).unwrap(),
            sink,
        )
    }

    fn last(sink: &VecSink) -> String {
        sink.0
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    fn ready() -> (Instance<Counter>, VecSink) {
        let (mut i, s) = instance();
        i.setup_experiment(None, 0.0, Some(1.0)).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        (i, s)
    }

    #[test]
    fn steps_and_checks_time_and_step_size() {
        let (mut i, s) = ready();
        assert_eq!(i.do_step(0.0, 0.5, false), Ok(Status::Ok));
        let mut out = [0.0];
        i.get_real(&[3], &mut out).unwrap();
        assert_eq!(out[0], 0.5);
        assert_eq!(i.do_step(0.4, 0.1, false), Err(Status::Error));
        assert!(
            last(&s).contains("does not match the FMU's time 0.5"),
            "{}",
            last(&s)
        );
        assert_eq!(i.state(), State::Error);
        let (mut i, s) = ready();
        assert_eq!(i.do_step(0.0, -0.1, false), Err(Status::Error));
        assert_eq!(
            last(&s),
            "fmi2DoStep: communicationStepSize = -0.1 must be > 0"
        );
        let (mut i, s) = ready();
        assert_eq!(i.do_step(0.0, 2.0, false), Err(Status::Error));
        assert!(last(&s).contains("stopTime"));
    }

    #[test]
    fn illegal_calls_are_refused_and_logged() {
        let (mut i, s) = instance();
        assert_eq!(i.do_step(0.0, 0.1, false), Err(Status::Error));
        assert_eq!(last(&s), "fmi2DoStep: illegal call in state Instantiated");
        assert_eq!(i.state(), State::Error);
        i.reset().unwrap();
        assert_eq!(i.state(), State::Instantiated);
    }

    #[test]
    fn sets_are_checked_and_all_or_nothing() {
        let (mut i, s) = ready();
        assert!(i.set_real(&[2, 2], &[0.5, 2.0]).is_err());
        assert!(last(&s).contains("u = 2 is outside the allowed range [-1, 1]"));
        let mut out = [9.0];
        i.get_real(&[2], &mut out).unwrap();
        assert_eq!(
            out[0], 0.0,
            "the first value of a refused set must not land"
        );
        let (mut i, s) = ready();
        assert!(i.set_real(&[0], &[2.0]).is_err());
        assert_eq!(
            last(&s),
            "fmi2SetReal: rate is a fixed parameter and cannot be set in state StepComplete"
        );
        let (mut i, _) = ready();
        assert!(
            i.set_real(&[1], &[3.0]).is_ok(),
            "tunable after initialization"
        );
        assert!(i.set_real(&[3], &[3.0]).is_err());
        let (mut i, s) = ready();
        assert!(i.set_real(&[2], &[f64::NAN]).is_err());
        assert!(last(&s).contains("u = NaN is not a finite number (allowed range [-1, 1])"));
        let (mut i, s) = ready();
        assert!(i.get_real(&[99], &mut [0.0]).is_err());
        assert!(last(&s).contains("unknown value reference 99 (Real references are 0..3)"));
    }

    #[test]
    fn fmu_states_round_trip_and_refuse_bad_blobs() {
        let (mut i, _) = ready();
        i.do_step(0.0, 0.1, false).unwrap();
        let a = i.get_fmu_state(0).unwrap();
        i.do_step(0.1, 0.1, false).unwrap();
        let mut x1 = [0.0];
        i.get_real(&[3], &mut x1).unwrap();
        i.set_fmu_state(a).unwrap();
        assert!((i.time() - 0.1).abs() < 1e-15);
        let n = i.serialized_size(a).unwrap();
        let mut blob = vec![0; n];
        i.serialize_into(a, &mut blob).unwrap();
        let (mut j, _) = instance();
        let b = j.deserialize(&blob).unwrap();
        j.set_fmu_state(b).unwrap();
        j.do_step(0.1, 0.1, false).unwrap();
        let mut x2 = [0.0];
        j.get_real(&[3], &mut x2).unwrap();
        assert_eq!(x1[0].to_bits(), x2[0].to_bits());
        for cut in [0, 7, 40, n - 1] {
            assert!(j.deserialize(&blob[..cut]).is_err(), "truncated at {cut}");
        }
        for bit in (0..n * 8).step_by(37) {
            let mut bad = blob.clone();
            bad[bit / 8] ^= 1 << (bit % 8);
            assert!(j.deserialize(&bad).is_err(), "bit {bit}");
        }
        assert_eq!(
            j.state(),
            State::StepComplete,
            "a refused blob changes nothing"
        );
        assert_eq!(j.fmu_state_count(), 1);
        assert!(j.set_fmu_state(12345).is_err());
    }

    #[test]
    fn a_model_exchange_machine_state_is_refused_by_an_fmu_without_it() {
        use sha2::{Digest, Sha256};
        let (mut i, _) = ready();
        i.do_step(0.0, 0.1, false).unwrap();
        let a = i.get_fmu_state(0).unwrap();
        let mut blob = vec![0; i.serialized_size(a).unwrap()];
        i.serialize_into(a, &mut blob).unwrap();
        // magic, version, GUID (u64 length + bytes), then the machine state's byte.
        let at = 24 + i.meta().guid.len();
        assert_eq!(blob[at], State::StepComplete.to_byte());
        for s in [State::EventMode, State::ContinuousTimeMode] {
            let mut forged = blob.clone();
            forged[at] = s.to_byte();
            let body = forged.len() - 32;
            let sum = Sha256::digest(&forged[..body]);
            forged[body..].copy_from_slice(&sum);
            let (mut j, sink) = instance();
            assert!(j.deserialize(&forged).is_err());
            assert_eq!(
                last(&sink),
                format!(
                    "fmi2DeSerializeFMUstate: state corrupt: machine state {} is one of Model \
                     Exchange, which this FMU does not offer",
                    s.name()
                )
            );
            assert_eq!(j.fmu_state_count(), 0);
        }
    }
}
