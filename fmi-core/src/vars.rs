//! The variable table: every model declares each variable exactly once here.
//!
//! Value references are assigned by the table, densely and per base type (Real,
//! Integer/Enumeration, Boolean, String), in declaration order, starting at 0. Declaring
//! returns a typed handle ([`crate::handle`]: `let q: RealArray<8> = t.real_array("q", ..)`),
//! through which the model reads and writes the variable's values in
//! [`Values`](crate::Values): `q.at(i).get(v)`.
//!
//! Arrays follow FMI's structured naming convention: `q[1]`..`q[n]`, and matrices
//! `origin[i,k]` stored row-major (`vr = base + (i-1)*m + (k-1)`).

use crate::handle::{
    Boolean, BooleanArray, Enumeration, Integer, IntegerArray, Real, RealArray, RealMatrix, Str,
};
use std::fmt;

/// Causality of a variable (FMI 2.0 and 3.0 alike).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the master before initialization (or while stepping, if tunable).
    Parameter,
    /// Computed by the model from parameters during initialization.
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Computed by the model, read by the master.
    Output,
    /// Internal variable, readable for inspection.
    Local,
}

impl Causality {
    /// The XML spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// Variability of a variable (FMI 2.0 and 3.0 alike).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May be changed by the master between steps (parameters only).
    Tunable,
    /// Changes only at communication points / events.
    Discrete,
    /// May change continuously in time.
    Continuous,
}

impl Variability {
    /// The XML spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The `initial` attribute (FMI 2.0 and 3.0 alike).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is used as given.
    Exact,
    /// The start value is a guess the model may change during initialization.
    Approx,
    /// Computed during initialization; no start value.
    Calculated,
}

impl Initial {
    /// The XML spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// Base type of a variable (Enumeration shares the Integer value store and references).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
    /// An Enumeration of the named type (declared with [`Table::enumeration_type`]).
    Enumeration(String),
}

impl VarType {
    /// Which value store (and value-reference space) the type uses.
    pub fn store(&self) -> Store {
        match self {
            VarType::Real => Store::Real,
            VarType::Integer | VarType::Enumeration(_) => Store::Integer,
            VarType::Boolean => Store::Boolean,
            VarType::String => Store::String,
        }
    }
}

/// One of the four value stores (the value-reference spaces of FMI 2.0; the FMI 3.0 face
/// maps its references onto them).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Store {
    /// Real values.
    Real,
    /// Integer and Enumeration values.
    Integer,
    /// Boolean values.
    Boolean,
    /// String values.
    String,
}

impl Store {
    /// The name used in `fmi2Get<Name>`.
    pub fn name(self) -> &'static str {
        match self {
            Store::Real => "Real",
            Store::Integer => "Integer",
            Store::Boolean => "Boolean",
            Store::String => "String",
        }
    }
}

/// A start value.
#[derive(Clone, Debug, PartialEq)]
pub enum StartValue {
    /// Real start.
    Real(f64),
    /// Integer or Enumeration start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
    /// String start.
    String(String),
}

impl fmt::Display for StartValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StartValue::Real(x) => write!(f, "{}", fmt_real(*x)),
            StartValue::Integer(i) => write!(f, "{i}"),
            StartValue::Boolean(b) => write!(f, "{b}"),
            StartValue::String(s) => write!(f, "{s}"),
        }
    }
}

/// Formats a real so that it parses back to the same f64 (Rust's shortest round-trip form).
pub fn fmt_real(x: f64) -> String {
    if x.is_finite() && x == x.trunc() && x.abs() < 1e15 {
        format!("{x:.1}")
    } else {
        format!("{x:e}").replace("e", "E")
    }
}

/// What an output depends on, for `ModelStructure/Outputs`.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum Dependencies {
    /// Computed inside `do_step` only: no direct feed-through (`dependencies=""`).
    #[default]
    None,
    /// Depends on all inputs directly (attribute omitted).
    All,
}

/// How a variable is declared: everything but its name and value reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Decl {
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` (None: the FMI default for the causality/variability pair).
    pub initial: Option<Initial>,
    /// Start value (None for calculated variables; filled in from the parameter file for
    /// parameters that are declared without one).
    pub start: Option<StartValue>,
    /// Name of a declared type (`Angle`, `Torque`, ...), see [`crate::units`].
    pub declared_type: Option<&'static str>,
    /// Unit (must be in [`crate::units::UNITS`]).
    pub unit: Option<&'static str>,
    /// Display unit (must be a display unit of `unit`).
    pub display_unit: Option<&'static str>,
    /// Lower bound (Real, Integer).
    pub min: Option<f64>,
    /// Upper bound (Real, Integer).
    pub max: Option<f64>,
    /// Human-readable description (required: every variable is described).
    pub description: String,
    /// For outputs: dependencies in `ModelStructure`.
    pub dependencies: Dependencies,
    /// For the time derivative of a continuous state (Model Exchange): the Real value
    /// reference of the state, written as `derivative="<index of the state>"`.
    pub derivative: Option<u32>,
}

impl Decl {
    fn new(causality: Causality, variability: Variability) -> Self {
        Decl {
            causality,
            variability,
            initial: None,
            start: None,
            declared_type: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: String::new(),
            dependencies: Dependencies::None,
            derivative: None,
        }
    }
    /// A fixed parameter; its start value comes from the model's parameter file unless
    /// given with [`Decl::start`].
    pub fn parameter() -> Self {
        let mut d = Decl::new(Causality::Parameter, Variability::Fixed);
        d.initial = Some(Initial::Exact);
        d
    }
    /// A tunable parameter (may change between steps).
    pub fn tunable() -> Self {
        let mut d = Decl::parameter();
        d.variability = Variability::Tunable;
        d
    }
    /// A continuous input with the given start value.
    pub fn input(start: f64) -> Self {
        let mut d = Decl::new(Causality::Input, Variability::Continuous);
        d.start = Some(StartValue::Real(start));
        d
    }
    /// A discrete input (Integer/Boolean/String inputs must be discrete); set the start with
    /// [`Decl::start`].
    pub fn discrete_input() -> Self {
        Decl::new(Causality::Input, Variability::Discrete)
    }
    /// A continuous output, computed by the model (`initial="calculated"`).
    pub fn output() -> Self {
        Decl::new(Causality::Output, Variability::Continuous)
    }
    /// A discrete output (Integer/Boolean outputs must be discrete).
    pub fn discrete_output() -> Self {
        Decl::new(Causality::Output, Variability::Discrete)
    }
    /// A fixed calculated parameter: computed by the model from parameters only, during
    /// initialization (`initial="calculated"`), constant afterwards. Tools list it with the
    /// parameters, read-only.
    pub fn calculated_parameter() -> Self {
        Decl::new(Causality::CalculatedParameter, Variability::Fixed)
    }
    /// A local variable computed by the model.
    pub fn local() -> Self {
        Decl::new(Causality::Local, Variability::Continuous)
    }
    /// A constant with the given start value.
    pub fn constant(start: StartValue) -> Self {
        let mut d = Decl::new(Causality::Output, Variability::Constant);
        d.initial = Some(Initial::Exact);
        d.start = Some(start);
        d
    }
    /// Sets the start value.
    pub fn start(mut self, v: impl Into<StartValue>) -> Self {
        self.start = Some(v.into());
        self
    }
    /// Sets the unit.
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// Sets the display unit.
    pub fn display(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }
    /// Sets the declared type and takes its unit and display unit.
    pub fn typ(mut self, name: &'static str) -> Self {
        self.declared_type = Some(name);
        if let Some(t) = crate::units::type_def(name) {
            self.unit = Some(t.unit);
            self.display_unit = t.display_unit;
        }
        self
    }
    /// Sets `[min, max]`.
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    /// Sets only the lower bound.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// Sets only the upper bound.
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// Sets the description.
    pub fn desc(mut self, d: impl Into<String>) -> Self {
        self.description = d.into();
        self
    }
    /// Sets the variability.
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }
    /// Sets `initial`.
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }
    /// Marks an output as directly depending on all inputs.
    pub fn feedthrough(mut self) -> Self {
        self.dependencies = Dependencies::All;
        self
    }
    /// Declares the variable the time derivative of the continuous state with Real value
    /// reference `state` (FMI 2.0 `derivative` attribute). The continuous-state vector of
    /// Model Exchange is the states of these declarations, in declaration order.
    pub fn derivative_of(mut self, state: u32) -> Self {
        self.derivative = Some(state);
        self
    }
}

impl From<f64> for StartValue {
    fn from(x: f64) -> Self {
        StartValue::Real(x)
    }
}
impl From<i32> for StartValue {
    fn from(x: i32) -> Self {
        StartValue::Integer(x)
    }
}
impl From<bool> for StartValue {
    fn from(x: bool) -> Self {
        StartValue::Boolean(x)
    }
}
impl From<&str> for StartValue {
    fn from(x: &str) -> Self {
        StartValue::String(x.to_string())
    }
}

/// A declared variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `q[3]`.
    pub name: String,
    /// Base type.
    pub vtype: VarType,
    /// Value reference (dense per store).
    pub vr: u32,
    /// Everything else.
    pub decl: Decl,
}

impl Variable {
    /// The effective `initial` (explicit or FMI's default for the causality/variability).
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.decl.initial {
            return Some(i);
        }
        match (self.decl.causality, self.decl.variability) {
            (Causality::Input, _) => None,
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) | (Causality::Output, _) => {
                Some(Initial::Calculated)
            }
            (Causality::Local, _) => Some(Initial::Calculated),
        }
    }

    /// A short human-readable range, e.g. `[0, 1.5]`.
    pub fn range_text(&self) -> String {
        let lo = self.decl.min.map(fmt_num).unwrap_or_else(|| "-inf".into());
        let hi = self.decl.max.map(fmt_num).unwrap_or_else(|| "inf".into());
        format!("[{lo}, {hi}]")
    }
}

/// Formats a number briefly for messages and docs.
pub fn fmt_num(x: f64) -> String {
    format!("{x}")
}

/// A declared Enumeration type.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    /// Type name.
    pub name: String,
    /// Items: (name, value, description), values 1, 2, ... by default.
    pub items: Vec<(String, i32, String)>,
}

/// The table of all variables of a model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Variables in declaration order (this is also the XML order; `index` = position + 1).
    pub vars: Vec<Variable>,
    /// Declared Enumeration types.
    pub enums: Vec<EnumType>,
    /// `Some(number of event indicators)` when the model offers Model Exchange
    /// ([`Table::model_exchange`]); `None` for a Co-Simulation-only model.
    pub event_indicators: Option<usize>,
    /// The model gives exact directional derivatives ([`crate::Model::DIRECTIONAL_DERIVATIVES`],
    /// copied here by [`crate::Meta::build_with`] for the XML writers).
    pub directional_derivatives: bool,
    /// The exact `ModelStructure` dependencies of a model with derivatives: for each unknown
    /// (a Real value reference: a state derivative or a Real output), the Real references of
    /// the knowns (continuous states, continuous Real inputs) it depends on, sorted; computed
    /// by the model ([`crate::Model::dependencies`]) when [`crate::Meta::build_with`] writes
    /// the XML. `None`: the declared [`Dependencies`].
    pub jacobian_dependencies: Option<std::collections::BTreeMap<u32, Vec<u32>>>,
    /// The non-Real inputs (Boolean, Integer, Enumeration) the unknowns of
    /// [`Table::jacobian_dependencies`] depend on: for each such unknown (a Real value
    /// reference), the positions in [`Table::vars`] (index - 1) of those inputs, sorted
    /// ([`crate::Model::discrete_dependencies`]). Empty without derivatives.
    pub discrete_dependencies: std::collections::BTreeMap<u32, Vec<usize>>,
    counts: [u32; 4],
}

/// Index of a store in per-store arrays (Real, Integer, Boolean, String).
pub(crate) fn store_index(s: Store) -> usize {
    match s {
        Store::Real => 0,
        Store::Integer => 1,
        Store::Boolean => 2,
        Store::String => 3,
    }
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of value references in a store.
    pub fn count(&self, s: Store) -> usize {
        self.counts[store_index(s)] as usize
    }

    /// Declares one variable; returns its value reference.
    pub fn add(&mut self, name: impl Into<String>, vtype: VarType, decl: Decl) -> u32 {
        let s = store_index(vtype.store());
        let vr = self.counts[s];
        self.counts[s] += 1;
        self.vars.push(Variable {
            name: name.into(),
            vtype,
            vr,
            decl,
        });
        vr
    }

    /// Declares that the model offers FMI Model Exchange with `event_indicators` event
    /// indicators (its continuous states are those of the [`Decl::derivative_of`]
    /// declarations). Only a model that implements [`crate::ModelExchange`] and is exported
    /// with `export_fmi2!(Model, ModelExchange)` may declare it (a test of the macro checks).
    pub fn model_exchange(&mut self, event_indicators: usize) {
        self.event_indicators = Some(event_indicators);
    }

    /// Declares the Real variable `der` (already declared) the time derivative of the Real
    /// variable `state`, as [`Decl::derivative_of`] does at declaration (for a derivative
    /// declared before its state's reference is known, e.g. in the same struct literal).
    pub fn set_derivative_of(&mut self, der: u32, state: u32) {
        if let Some(v) = self
            .vars
            .iter_mut()
            .find(|v| v.vtype.store() == Store::Real && v.vr == der)
        {
            v.decl.derivative = Some(state);
        }
    }

    /// The continuous states as `(state, derivative)` Real value references, in the order of
    /// the Model Exchange state vector (the declaration order of the derivatives).
    pub fn states(&self) -> Vec<(u32, u32)> {
        self.vars
            .iter()
            .filter_map(|v| v.decl.derivative.map(|s| (s, v.vr)))
            .collect()
    }

    /// The index (position + 1, as `ModelStructure` counts) of a Real value reference.
    pub fn real_index(&self, vr: u32) -> Option<usize> {
        self.vars
            .iter()
            .position(|v| v.vtype.store() == Store::Real && v.vr == vr)
            .map(|i| i + 1)
    }

    /// Declares an Enumeration type with items named in order (values 1, 2, ...).
    pub fn enumeration_type(&mut self, name: &str, items: &[(&str, &str)]) {
        let items: Vec<(&str, i32, &str)> = items
            .iter()
            .enumerate()
            .map(|(i, &(n, d))| (n, i as i32 + 1, d))
            .collect();
        self.enumeration_type_values(name, &items);
    }
    /// Declares an Enumeration type with items `(name, value, description)` of the given
    /// values (e.g. `0` for "none").
    pub fn enumeration_type_values(&mut self, name: &str, items: &[(&str, i32, &str)]) {
        self.enums.push(EnumType {
            name: name.to_string(),
            items: items
                .iter()
                .map(|&(n, v, d)| (n.to_string(), v, d.to_string()))
                .collect(),
        });
    }
    /// The declared Enumeration type of this name.
    pub fn enum_type(&self, name: &str) -> Option<&EnumType> {
        self.enums.iter().find(|e| e.name == name)
    }

    /// The one value check of the layer, for every value a master, a parameter file or a
    /// state blob gives to a Real, Integer or Enumeration variable: it must be finite, inside
    /// the variable's `[min, max]`, and for an Enumeration one of its items. The message
    /// starts with the value (callers prefix the variable's name).
    pub fn check_value(&self, var: &Variable, x: f64) -> Result<(), String> {
        let shown = fmt_num(x);
        if !x.is_finite() {
            return Err(format!(
                "{shown} is not a finite number (allowed range {})",
                var.range_text()
            ));
        }
        let d = &var.decl;
        if d.min.is_some_and(|lo| x < lo) || d.max.is_some_and(|hi| x > hi) {
            return Err(format!(
                "{shown} is outside the allowed range {}",
                var.range_text()
            ));
        }
        if let VarType::Enumeration(t) = &var.vtype {
            let Some(e) = self.enum_type(t) else {
                return Err(format!("{shown}: unknown enumeration type {t}"));
            };
            if !e.items.iter().any(|it| it.1 as f64 == x) {
                let allowed: Vec<String> = e
                    .items
                    .iter()
                    .map(|it| format!("{} ({})", it.1, it.0))
                    .collect();
                return Err(format!(
                    "{shown} is not an item of {t} (allowed: {})",
                    allowed.join(", ")
                ));
            }
        }
        Ok(())
    }
    /// [`Table::enumeration`], returning the value reference.
    fn enumeration_vr(&mut self, name: impl Into<String>, type_name: &str, mut decl: Decl) -> u32 {
        if let Some(e) = self.enum_type(type_name) {
            let values = e.items.iter().map(|it| it.1 as f64);
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
            if lo <= hi {
                decl.min = decl.min.or(Some(lo));
                decl.max = decl.max.or(Some(hi));
            }
        }
        self.add(name, VarType::Enumeration(type_name.to_string()), decl)
    }

    /// Declares `name[1]..name[n]` of type `t`, returning the value reference of element 1.
    fn array_vr(&mut self, name: &str, n: usize, t: VarType, f: impl Fn(usize) -> Decl) -> u32 {
        let base = self.counts[store_index(t.store())];
        for i in 1..=n {
            self.add(format!("{name}[{i}]"), t.clone(), f(i));
        }
        base
    }

    /// [`Table::real_matrix`] of `n` rows and `m` columns, returning the value reference of
    /// element (1, 1); element (i, k) has `base + (i-1)*m + (k-1)`.
    fn real_matrix_vr(
        &mut self,
        name: &str,
        n: usize,
        m: usize,
        f: impl Fn(usize, usize) -> Decl,
    ) -> u32 {
        let base = self.counts[0];
        for i in 1..=n {
            for k in 1..=m {
                self.add(format!("{name}[{i},{k}]"), VarType::Real, f(i, k));
            }
        }
        base
    }

    /// Declares a Real variable.
    pub fn real(&mut self, name: impl Into<String>, decl: Decl) -> Real {
        Real::new(self.add(name, VarType::Real, decl))
    }
    /// Declares an Integer variable.
    pub fn integer(&mut self, name: impl Into<String>, decl: Decl) -> Integer {
        Integer::new(self.add(name, VarType::Integer, decl))
    }
    /// Declares a Boolean variable.
    pub fn boolean(&mut self, name: impl Into<String>, decl: Decl) -> Boolean {
        Boolean::new(self.add(name, VarType::Boolean, decl))
    }
    /// Declares a String variable.
    pub fn string(&mut self, name: impl Into<String>, decl: Decl) -> Str {
        Str::new(self.add(name, VarType::String, decl))
    }
    /// Declares an Enumeration variable of a declared enumeration type. Unless given, its
    /// `[min, max]` is that of the type's item values (written to the XML, so a master that
    /// treats the variable as an Integer sees its range too).
    pub fn enumeration(
        &mut self,
        name: impl Into<String>,
        type_name: &str,
        decl: Decl,
    ) -> Enumeration {
        Enumeration::new(self.enumeration_vr(name, type_name, decl))
    }
    /// Declares `name[1]..name[N]` (Real); `f(i)` gives the declaration of element `i`
    /// (1-based). `N` is the handle's: usually the type of the field it is assigned to.
    pub fn real_array<const N: usize>(
        &mut self,
        name: &str,
        f: impl Fn(usize) -> Decl,
    ) -> RealArray<N> {
        RealArray::new(self.array_vr(name, N, VarType::Real, f))
    }
    /// As [`Table::real_array`] for Booleans.
    pub fn boolean_array<const N: usize>(
        &mut self,
        name: &str,
        f: impl Fn(usize) -> Decl,
    ) -> BooleanArray<N> {
        BooleanArray::new(self.array_vr(name, N, VarType::Boolean, f))
    }
    /// As [`Table::real_array`] for Integers.
    pub fn integer_array<const N: usize>(
        &mut self,
        name: &str,
        f: impl Fn(usize) -> Decl,
    ) -> IntegerArray<N> {
        IntegerArray::new(self.array_vr(name, N, VarType::Integer, f))
    }
    /// Declares `name[i,k]` for i in 1..=R, k in 1..=C (Real), row-major; `f(i, k)` gives the
    /// declaration of element `(i, k)` (1-based).
    pub fn real_matrix<const R: usize, const C: usize>(
        &mut self,
        name: &str,
        f: impl Fn(usize, usize) -> Decl,
    ) -> RealMatrix<R, C> {
        RealMatrix::new(self.real_matrix_vr(name, R, C, f))
    }

    /// Finds a variable by name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Index (into `vars`) of every variable, per store and value reference.
    pub fn index_by_vr(&self) -> [Vec<usize>; 4] {
        let mut idx: [Vec<usize>; 4] = Default::default();
        for (s, v) in idx.iter_mut().enumerate() {
            v.resize(self.counts[s] as usize, usize::MAX);
        }
        for (i, var) in self.vars.iter().enumerate() {
            idx[store_index(var.vtype.store())][var.vr as usize] = i;
        }
        idx
    }

    /// Checks the table for consistency: unique names, known units, types and display
    /// units, start values of the right type inside their range, a description for every
    /// variable, and causality/variability/initial combinations FMI 2.0 allows.
    pub fn validate(&self) -> Result<(), String> {
        for e in &self.enums {
            for (i, it) in e.items.iter().enumerate() {
                if e.items[..i].iter().any(|o| o.0 == it.0 || o.1 == it.1) {
                    return Err(format!(
                        "enumeration {}: item {} = {} repeats a name or value",
                        e.name, it.0, it.1
                    ));
                }
                if it.2.trim().is_empty() {
                    return Err(format!(
                        "enumeration {}: item {} has no description",
                        e.name, it.0
                    ));
                }
            }
        }
        let mut names = std::collections::HashSet::new();
        for v in &self.vars {
            let n = &v.name;
            if !names.insert(n.as_str()) {
                return Err(format!("variable {n}: declared twice"));
            }
            if v.decl.description.trim().is_empty() {
                return Err(format!("variable {n}: no description"));
            }
            if let Some(u) = v.decl.unit {
                let Some(unit) = crate::units::unit(u) else {
                    return Err(format!("variable {n}: unknown unit {u}"));
                };
                if let Some(d) = v.decl.display_unit {
                    if !unit.display.iter().any(|x| x.name == d) {
                        return Err(format!("variable {n}: unit {u} has no display unit {d}"));
                    }
                }
            } else if v.decl.display_unit.is_some() {
                return Err(format!("variable {n}: display unit without unit"));
            }
            if let Some(t) = v.decl.declared_type {
                if crate::units::type_def(t).is_none() {
                    return Err(format!("variable {n}: unknown declared type {t}"));
                }
            }
            if let VarType::Enumeration(t) = &v.vtype {
                if self.enum_type(t).is_none() {
                    return Err(format!("variable {n}: unknown enumeration type {t}"));
                }
            }
            if v.vtype.store() != Store::Real && v.decl.variability == Variability::Continuous {
                return Err(format!(
                    "variable {n}: only Real variables can be continuous"
                ));
            }
            if let (Some(lo), Some(hi)) = (v.decl.min, v.decl.max) {
                if lo > hi || lo.is_nan() || hi.is_nan() {
                    return Err(format!("variable {n}: min {lo} > max {hi}"));
                }
            }
            let init = v.effective_initial();
            let needs_start = v.decl.causality == Causality::Input
                || matches!(init, Some(Initial::Exact) | Some(Initial::Approx));
            match (&v.decl.start, needs_start) {
                (None, true) => return Err(format!("variable {n}: needs a start value")),
                (Some(_), false) => {
                    return Err(format!(
                        "variable {n}: calculated variable has a start value"
                    ))
                }
                _ => {}
            }
            if let Some(s) = &v.decl.start {
                let ok = matches!(
                    (s, v.vtype.store()),
                    (StartValue::Real(_), Store::Real)
                        | (StartValue::Integer(_), Store::Integer)
                        | (StartValue::Boolean(_), Store::Boolean)
                        | (StartValue::String(_), Store::String)
                );
                if !ok {
                    return Err(format!("variable {n}: start value {s} has the wrong type"));
                }
                let x = match s {
                    StartValue::Real(x) => Some(*x),
                    StartValue::Integer(i) => Some(*i as f64),
                    _ => None,
                };
                if let Some(x) = x {
                    self.check_value(v, x)
                        .map_err(|e| format!("variable {n}: start value {e}"))?;
                }
            }
            let parameter = matches!(
                v.decl.causality,
                Causality::Parameter | Causality::CalculatedParameter
            );
            if parameter
                && !matches!(
                    v.decl.variability,
                    Variability::Fixed | Variability::Tunable
                )
            {
                return Err(format!(
                    "variable {n}: a parameter must be fixed or tunable"
                ));
            }
            if v.decl.variability == Variability::Tunable && !parameter {
                return Err(format!("variable {n}: only parameters can be tunable"));
            }
            if let Some(state) = v.decl.derivative {
                let s = self
                    .vars
                    .iter()
                    .find(|x| x.vtype.store() == Store::Real && x.vr == state);
                let ok = v.vtype.store() == Store::Real
                    && v.decl.variability == Variability::Continuous
                    && s.is_some_and(|s| {
                        s.decl.variability == Variability::Continuous
                            && matches!(s.decl.causality, Causality::Output | Causality::Local)
                    });
                if !ok {
                    return Err(format!(
                        "variable {n}: a derivative must be a continuous Real of a continuous \
                         Real output or local state (Real reference {state})"
                    ));
                }
            }
        }
        let states = self.states();
        for (i, (s, _)) in states.iter().enumerate() {
            if states[..i].iter().any(|(o, _)| o == s) {
                return Err(format!(
                    "Real reference {s}: declared the state of two derivatives"
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_are_dense_per_store() {
        let mut t = Table::new();
        let a = t.real("a", Decl::input(0.0).desc("a"));
        let b = t.boolean("b", Decl::discrete_input().start(true).desc("b"));
        let q = t.real_array::<3>("q", |_| Decl::output().desc("q"));
        let o = t.real_matrix::<2, 3>("o", |_, _| Decl::output().desc("o"));
        assert_eq!((a.vr(), b.vr(), q.vr(), o.vr()), (0, 0, 1, 4));
        assert_eq!(t.vars[5].name, "o[1,1]");
        assert_eq!(t.by_name("o[2,3]").unwrap().vr, o.at(1, 2).vr());
        assert_eq!(t.count(Store::Real), 10);
        t.validate().unwrap();
    }

    #[test]
    fn validation_names_the_variable() {
        let mut t = Table::new();
        let _ = t.real("x", Decl::input(5.0).range(0.0, 1.0).desc("x"));
        let e = t.validate().unwrap_err();
        assert!(e.contains("variable x") && e.contains("outside"), "{e}");
        let mut t = Table::new();
        t.enumeration_type_values("Pick", &[("none", 0, "nothing"), ("two", 2, "the second")]);
        let _ = t.enumeration("p", "Pick", Decl::parameter().start(1).desc("p"));
        let e = t.validate().unwrap_err();
        assert_eq!(
            e,
            "variable p: start value 1 is not an item of Pick (allowed: 0 (none), 2 (two))"
        );
        let mut t = Table::new();
        let _ = t.real("y", Decl::output());
        assert!(t.validate().unwrap_err().contains("no description"));
    }

    #[test]
    fn reals_round_trip_in_text() {
        for x in [0.1, 1.0, -2.5e-300, 1e20, 57.29577951308232, -0.0] {
            assert_eq!(fmt_real(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }
}
