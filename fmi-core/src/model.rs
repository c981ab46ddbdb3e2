//! The safe model trait that every FMU implements.

use crate::face::Face;
use crate::logger::Status;
use crate::state::Func;
use crate::vars::{Store, Table};

/// Static facts about a model that go into `modelDescription.xml`.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the name of the shared library (`binaries/linux64/<id>.so`).
    pub model_identifier: &'static str,
    /// One-paragraph description.
    pub description: &'static str,
    /// Model version.
    pub version: &'static str,
    /// Author.
    pub author: &'static str,
    /// File name of the parameter file in `resources/` (TOML), or None.
    pub parameter_file: Option<&'static str>,
    /// DefaultExperiment start time.
    pub start_time: f64,
    /// DefaultExperiment stop time.
    pub stop_time: f64,
    /// DefaultExperiment step size (the master's communication step).
    pub step_size: f64,
    /// DefaultExperiment tolerance.
    pub tolerance: f64,
}

/// All variable values of an instance, one vector per store, indexed by value reference.
///
/// The export layer does every range and causality check before a value lands here; a model
/// reads its parameters and inputs from it and writes its outputs into it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Values {
    /// Real values by value reference.
    pub real: Vec<f64>,
    /// Integer and Enumeration values by value reference.
    pub integer: Vec<i32>,
    /// Boolean values by value reference.
    pub boolean: Vec<bool>,
    /// String values by value reference.
    pub string: Vec<String>,
}

impl Values {
    /// Values holding every start value of the table (zero / false / empty elsewhere).
    pub fn from_table(t: &Table) -> Self {
        use crate::vars::StartValue as S;
        let mut v = Values {
            real: vec![0.0; t.count(Store::Real)],
            integer: vec![0; t.count(Store::Integer)],
            boolean: vec![false; t.count(Store::Boolean)],
            string: vec![String::new(); t.count(Store::String)],
        };
        for var in &t.vars {
            let i = var.vr as usize;
            match &var.decl.start {
                Some(S::Real(x)) => v.real[i] = *x,
                Some(S::Integer(x)) => v.integer[i] = *x,
                Some(S::Boolean(x)) => v.boolean[i] = *x,
                Some(S::String(x)) => v.string[i] = x.clone(),
                None => {}
            }
        }
        v
    }
}

/// Why a step failed.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The step could not be completed; the master may retry from a saved state
    /// (`fmi2Discard`/`fmi3Discard`; state StepFailed in FMI 2.0, StepDiscarded in FMI 3.0).
    Discard(String),
    /// The model cannot go on (`fmi2Error`/`fmi3Error`).
    Error(String),
    /// The model ended the simulation at this time inside the step (a stop condition it was
    /// asked to watch, e.g. a joint that broke): its outputs and internal state are those at
    /// that time, which becomes the FMU's time. The step returns Discard with the standard's
    /// "terminate" flag set (FMI 2.0: `fmi2Terminated` true and `fmi2LastSuccessfulTime` that
    /// time; FMI 3.0: `terminateSimulation` and `lastSuccessfulTime`); the master then
    /// terminates.
    Terminate(f64, String),
}

/// Where a step of [`Model::do_step_until_event`] ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepEnd {
    /// At `t + h`, as asked.
    Full,
    /// Early, at this time (inside `(t, t + h)`), where the model met an event (a wall's
    /// contact, release or break): the outputs and the internal state are those at that time.
    Event(f64),
}

/// Log categories declared in `modelDescription.xml`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Model events: a limit reached, a joint broken, a safety stop.
    Events,
    /// Warnings.
    Warning,
    /// Errors.
    Error,
    /// Fatal errors.
    Fatal,
    /// Every FMI call, for debugging.
    Calls,
}

impl Category {
    /// All categories with their XML names.
    pub const ALL: [(Category, &'static str); 5] = [
        (Category::Events, "logEvents"),
        (Category::Warning, "logStatusWarning"),
        (Category::Error, "logStatusError"),
        (Category::Fatal, "logStatusFatal"),
        (Category::Calls, "logAll"),
    ];

    /// The description in `modelDescription.xml`, in the words of `face`'s standard.
    pub fn description(self, face: &Face) -> String {
        let status = face.status;
        match self {
            Category::Events => "Model events: limits reached, joints broken, safety stops".into(),
            Category::Warning => format!("Calls that return {}", status(Status::Warning)),
            Category::Error => format!(
                "Calls that return {} or {}",
                status(Status::Error),
                status(Status::Discard)
            ),
            Category::Fatal => format!("Calls that return {}", status(Status::Fatal)),
            Category::Calls => format!(
                "Every FMI function call: a call trace, sent only while named in {}",
                (face.func)(Func::SetDebugLogging)
            ),
        }
    }

    /// The XML name.
    pub fn name(self) -> &'static str {
        Category::ALL
            .iter()
            .find(|(c, _)| *c == self)
            .map(|x| x.1)
            .unwrap_or("logAll")
    }
}

/// What a model may do during a call: log, and learn the time of the call.
pub trait Ctx {
    /// Sends a message in the given category (filtered by the master's SetDebugLogging).
    fn log(&mut self, category: Category, message: &str);
    /// The time of the call: in [`Model::initialize`] the start time the master set
    /// (`fmi2SetupExperiment`, `fmi3EnterInitializationMode`; so that time-driven outputs are
    /// right from the first value a master reads), in [`Model::do_step`] the communication
    /// point `t`. 0 outside an FMU.
    fn time(&self) -> f64 {
        0.0
    }
    /// Shorthand for a `logEvents` message.
    fn event(&mut self, message: &str) {
        self.log(Category::Events, message)
    }
    /// Shorthand for a `logStatusWarning` message.
    fn warn(&mut self, message: &str) {
        self.log(Category::Warning, message)
    }
}

/// A context that collects messages, for tests and in-process runs.
#[derive(Debug, Default)]
pub struct CollectCtx {
    /// Messages received.
    pub messages: Vec<(Category, String)>,
}

impl Ctx for CollectCtx {
    fn log(&mut self, category: Category, message: &str) {
        self.messages.push((category, message.to_string()));
    }
}

/// The example run of a model's documentation page ([`Model::DOC_RUN`]): the default
/// experiment (`ModelInfo` start, stop and step) with Real parameters and inputs set by name
/// in initialization mode (inputs held), so that the plot shows the model doing something
/// without changing its defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DocRun {
    /// (name, value) of Real parameters and inputs to set, in SI units.
    pub set: &'static [(&'static str, f64)],
    /// Names of the Real variables to plot (empty: the first Real outputs).
    pub plot: &'static [&'static str],
    /// One or two sentences: what the run shows (text, escaped on the page).
    pub caption: &'static str,
}

/// The exact Jacobian of a model at one instant ([`Model::jacobian`]): the partial
/// derivatives of its unknowns (the continuous-state derivatives and the Real outputs) with
/// respect to its knowns (the continuous states and the Real inputs), each named by its Real
/// value reference, dense and row-major. The layer answers the FMI directional and adjoint
/// derivative calls of both faces from it; an unknown the model does not list has no
/// derivative the layer could give, and a call naming it is refused.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Jacobian {
    /// The Real value references of the rows. A reference listed twice (a state's
    /// derivative that is also an output, as `qd` is `der(q)`) has the same row twice.
    pub unknowns: Vec<u32>,
    /// The Real value references of the columns.
    pub knowns: Vec<u32>,
    /// `values[row * knowns.len() + column]`.
    pub values: Vec<f64>,
}

impl Jacobian {
    /// All-zero, with these rows and columns.
    pub fn zeros(unknowns: Vec<u32>, knowns: Vec<u32>) -> Self {
        let values = vec![0.0; unknowns.len() * knowns.len()];
        Jacobian {
            unknowns,
            knowns,
            values,
        }
    }

    /// The derivative of row `row` with respect to column `col`.
    pub fn at(&self, row: usize, col: usize) -> f64 {
        self.values[row * self.knowns.len() + col]
    }

    /// Sets the derivative of row `row` with respect to column `col`.
    pub fn set(&mut self, row: usize, col: usize, x: f64) {
        let n = self.knowns.len();
        self.values[row * n + col] = x;
    }
}

/// A model that can be exported as an FMI 2.0 and an FMI 3.0 Co-Simulation FMU (and, with
/// [`crate::ModelExchange`], Model Exchange), by the `fmi2` and `fmi3` faces.
///
/// The export layer owns the [`Values`] and does all the FMI bookkeeping (state machine,
/// argument checks, range checks, logging, FMU state); the model only computes.
///
/// Life cycle: [`Model::declare`] once (when the first instance is created; see
/// [`crate::Meta`]), which returns the model's value references ([`Model::Vars`]); the
/// layer keeps them and hands them to [`Model::new`], which builds the model at
/// instantiation (`fmi2Instantiate`, `fmi3InstantiateCoSimulation`, ...) from the start values
/// (the parameter file applied) and again at reset and for every deserialized FMU state; the
/// end of initialization mode calls [`Model::initialize`]; every step (`fmi2DoStep`,
/// `fmi3DoStep`) calls [`Model::do_step`].
///
/// Nothing in the declaration side ([`Table`], [`Model::Vars`], [`Values`], the parameter
/// file) is specific to one standard: each face builds its own description and C entry
/// points from the same table.
pub trait Model: Clone + Send + Sized + 'static {
    /// The model's handles, as [`Model::declare`] returned them: a struct declared with
    /// [`crate::variables!`], one typed handle per variable or array ([`crate::handle`]:
    /// `vars.q.at(i).get(v)`). The only way a model learns its references: no fixed numbers,
    /// no second declaration, no lookup by name. The description is built only when the
    /// handles cover the table exactly ([`crate::handle::check`]); `()` keeps none (test
    /// models) and is not checked.
    type Vars: crate::handle::Handles + Clone + Send + Sync + std::fmt::Debug + 'static;
    /// Static facts for the XML.
    const INFO: ModelInfo;
    /// The contents of the default parameter file (shipped as
    /// `resources/<INFO.parameter_file>`; the start values of the parameters come from it).
    const PARAMETERS: &'static str = "";
    /// HTML fragment with the model's equations, for `documentation/index.html`.
    const EQUATIONS_HTML: &'static str = "";
    /// The documentation page's run: the default experiment with these values set, and these
    /// variables plotted. The default sets nothing and plots the first Real outputs (the page
    /// calls it "Default run", what a tool runs); with values set it is an "Example run", and
    /// the page gives the fmpy call that makes it again.
    const DOC_RUN: DocRun = DocRun {
        set: &[],
        plot: &[],
        caption: "",
    };
    /// Input signals of the documentation page's run, (input, points (time in s, value in SI
    /// units; Boolean 0 or 1)): a continuous Real input is linear between its points, a
    /// discrete one has the value of its last point before the time; the first value before the
    /// first point, the last after the last. That is what fmpy's `input=` makes of the same
    /// points, which the page's fmpy call passes. A run with signals is an example run.
    const DOC_SIGNALS: &'static [(&'static str, &'static [(f64, f64)])] = &[];

    /// Declares every variable, once, and returns their value references.
    fn declare(t: &mut Table) -> Self::Vars;

    /// Builds the model; `vars` are the references [`Model::declare`] returned, `v` holds the
    /// start values with the parameter file applied. An error makes the instantiation return
    /// NULL with the message logged.
    fn new(vars: &Self::Vars, v: &Values) -> Result<Self, String>;

    /// Initializes from the parameters and start values in `v` and writes every output into
    /// `v`. Called when initialization mode ends, and in initialization mode before a get
    /// when values were set since the last call, so it must be repeatable.
    fn initialize(&mut self, v: &mut Values, ctx: &mut dyn Ctx) -> Result<(), String>;

    /// Advances from `t` to `t + h`, reading inputs and tunable parameters from `v` and
    /// writing outputs to `v`.
    fn do_step(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<(), StepError>;

    /// Whether [`Model::do_step_until_event`] can end a step at an event (FMI 3.0's
    /// `mightReturnEarlyFromDoStep`). False unless the model overrides that method.
    const STOPS_AT_EVENTS: bool = false;

    /// As [`Model::do_step`], but the step may end early, at the first event inside
    /// `(t, t + h)` (FMI 3.0's early return): the model then leaves its state and outputs at
    /// the event's time and returns [`StepEnd::Event`]. The default takes the full step.
    /// FMI 2.0 never calls this: its steps are [`Model::do_step`]'s.
    fn do_step_until_event(
        &mut self,
        v: &mut Values,
        t: f64,
        h: f64,
        ctx: &mut dyn Ctx,
    ) -> Result<StepEnd, StepError> {
        self.do_step(v, t, h, ctx).map(|()| StepEnd::Full)
    }

    /// Writes into `v` the outputs that follow from the internal state alone (with the fixed
    /// parameters), exactly as [`Model::do_step`] and [`Model::initialize`] write them. Used
    /// when an FMU state is restored: a state whose outputs differ from these is refused as
    /// forged or corrupt. The check runs only when nothing was set since the outputs were
    /// computed (the snapshot's `dirty` mark), so `v` holds the inputs and parameters they
    /// were computed from: an output that also depends on them may be written too, if it is
    /// computed bit for bit as the step computed it. In Model Exchange the state is
    /// also saved between events, where a discrete output still has the value of the last
    /// event: such an output is written from internal state the event update keeps, never
    /// recomputed from the continuous states. The default writes nothing.
    fn state_outputs(&self, v: &mut Values) {
        let _ = v;
    }

    /// Whether the model gives its exact Jacobian ([`Model::jacobian`]): the faces then
    /// answer `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative` and
    /// `fmi3GetAdjointDerivative` and their XML says `providesDirectionalDerivative(s)` and
    /// `providesAdjointDerivatives`. Default: not provided.
    const DIRECTIONAL_DERIVATIVES: bool = false;

    /// The exact Jacobian at the current internal state, with the parameters and inputs in
    /// `v`, at time `t` (called only when [`Model::DIRECTIONAL_DERIVATIVES`] is set; the
    /// layer keeps the result while nothing changes). Its rows must name every
    /// continuous-state derivative and every Real output, its columns every continuous state
    /// and every continuous Real input. `Err` where the model cannot evaluate its right-hand
    /// side; nothing of the model changes.
    fn jacobian(&mut self, v: &Values, t: f64) -> Result<Jacobian, String> {
        let _ = (v, t);
        Err("this model gives no derivatives".into())
    }

    /// The structural dependencies of [`Model::jacobian`], for `ModelStructure`: a
    /// [`Jacobian`] with the same rows and columns whose nonzero entries mark every known
    /// an unknown depends on at some state, input and parameter value (a model computes it,
    /// for example as the union of the nonzero patterns of its Jacobian over sample states,
    /// inputs and discrete parameters). `vars` and `v` are the declaration's references and
    /// the start values. Called once per library by the XML writers' [`crate::Meta::build_with`]
    /// when [`Model::DIRECTIONAL_DERIVATIVES`] is set; `Err` fails the build.
    fn dependencies(vars: &Self::Vars, v: &Values) -> Result<Jacobian, String> {
        let _ = (vars, v);
        Err("this model gives no dependencies".into())
    }

    /// The non-Real inputs (Boolean, Integer, Enumeration: knowns the Jacobian has no
    /// column for) each unknown depends on, for `ModelStructure`: `(input name, the Real
    /// value references of the unknowns that depend on it)`, given the Real dependencies
    /// `real` ([`Model::dependencies`], per unknown its knowns). Every non-Real input of a
    /// model with [`Model::DIRECTIONAL_DERIVATIVES`] must be named, with an empty list where
    /// nothing depends on it, so that none is left out unnoticed.
    fn discrete_dependencies(
        vars: &Self::Vars,
        real: &std::collections::BTreeMap<u32, Vec<u32>>,
    ) -> Vec<(&'static str, Vec<u32>)> {
        let _ = (vars, real);
        Vec::new()
    }

    /// What [`Model::dependencies`] computes, computed once and shipped (the text of
    /// [`crate::meta::dependencies_text`], `include_str!` of the crate's
    /// `src/dependencies.txt`, which `STAMAS_BLESS=1 cargo test -p <crate>` writes and the
    /// test of the checked-in files compares with a fresh computation), for a model whose
    /// computation is too slow for every loaded library. Empty: computed when the XML is
    /// built.
    const DEPENDENCIES: &'static str = "";

    /// Writes the model's internal state (everything not in [`Values`]) for FMU state
    /// serialization. Also used before every step to roll a failed step back.
    fn save(&self, w: &mut StateWriter);

    /// Restores what [`Model::save`] wrote. `self` is a fresh model built by [`Model::new`]
    /// from the restored values; on error nothing of the instance changes.
    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String>;
}

/// Little-endian, pointer-free writer for model state.
#[derive(Debug, Default)]
pub struct StateWriter {
    /// The bytes written so far.
    pub buf: Vec<u8>,
}

impl StateWriter {
    /// Writes a u64.
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// Writes an f64 (bit pattern).
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    /// Writes a byte.
    pub fn byte(&mut self, x: u8) {
        self.buf.push(x);
    }
    /// Writes a bool.
    pub fn bool(&mut self, x: bool) {
        self.buf.push(x as u8);
    }
    /// Writes a length-prefixed slice of f64.
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
    }
    /// Writes a length-prefixed slice of bools.
    pub fn bools(&mut self, xs: &[bool]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.bool(x);
        }
    }
    /// Writes a length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }
}

/// Reader for what [`StateWriter`] wrote; every read checks the length.
#[derive(Debug)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// Reads from `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }
    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.remaining() < n {
            return Err(format!(
                "state truncated: needed {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            ));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    /// Reads a u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }
    /// Reads an f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// Reads a byte.
    pub fn byte(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// Reads a bool (only 0 or 1 accepted).
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "state corrupt: boolean byte {b} at offset {}",
                self.pos - 1
            )),
        }
    }
    fn len(&mut self, elem: usize) -> Result<usize, String> {
        let n = self.u64()?;
        if n > (self.remaining() / elem.max(1)) as u64 {
            return Err(format!("state corrupt: length {n} exceeds the data left"));
        }
        Ok(n as usize)
    }
    /// Reads a length-prefixed f64 slice into `out`, which must have exactly that length.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        let n = self.len(8)?;
        if n != out.len() {
            return Err(format!(
                "state corrupt: {n} reals where {} expected",
                out.len()
            ));
        }
        for x in out.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
    /// Reads a length-prefixed f64 vector.
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Reads a length-prefixed bool slice into `out`, which must have exactly that length.
    pub fn bools_into(&mut self, out: &mut [bool]) -> Result<(), String> {
        let n = self.len(1)?;
        if n != out.len() {
            return Err(format!(
                "state corrupt: {n} booleans where {} expected",
                out.len()
            ));
        }
        for x in out.iter_mut() {
            *x = self.bool()?;
        }
        Ok(())
    }
    /// Reads a length-prefixed bool vector.
    pub fn bools(&mut self) -> Result<Vec<bool>, String> {
        let n = self.len(1)?;
        (0..n).map(|_| self.bool()).collect()
    }
    /// Reads a length-prefixed UTF-8 string.
    pub fn str(&mut self) -> Result<String, String> {
        let n = self.len(1)?;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| "state corrupt: invalid UTF-8".to_string())
    }
}
