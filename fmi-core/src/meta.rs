//! What is the same for every instance of a model: the variable table, the value references
//! the model's declaration returned, the start values, the XML and its GUID, and the parsed
//! parameter files.
//!
//! [`Meta::build`] has two halves. The first is independent of FMI 2.0 (a second export
//! layer can reuse it unchanged): [`Model::declare`] runs once and returns the model's
//! [`Model::Vars`]; the default parameter file (`M::PARAMETERS`, the text shipped as
//! `resources/<file>`) is parsed once into the start values of the parameters the table
//! declares without one. The second is FMI 2.0's: `modelDescription.xml` and its GUID.
//!
//! **Parameter files.** The file is the one source of the start values of the parameters
//! declared without a start value, and it sets only those: the shipped file must set exactly
//! them, and an instance's file (from its resource location, which a user may edit in an
//! unpacked FMU) must set all of them, so that a truncated file is refused rather than
//! half-applied. [`Meta::start_values`] parses each distinct file once (a file equal to the
//! shipped one not at all) and hands every instance a copy of the result.

use crate::model::{Model, Values};
use crate::vars::{store_index, Causality, Store, Table, Variable};
use std::sync::Mutex;

/// How many distinct instance parameter files [`Meta::start_values`] keeps parsed.
const PARSED_FILES: usize = 8;

/// A parameter file an instance was given, with what parsing it gave.
#[derive(Debug)]
struct ParsedFile {
    path: String,
    text: String,
    values: Result<Values, String>,
}

/// Everything about model `M` that is the same for all its instances.
pub struct Meta<M: Model> {
    /// The variable table; parameters carry their start values from the default parameter file.
    pub table: Table,
    /// The value references [`Model::declare`] returned; handed to [`Model::new`].
    pub vars: M::Vars,
    /// Index into `table.vars` per store and value reference.
    pub index: [Vec<usize>; 4],
    /// Start values of every variable (the default parameter file applied).
    pub defaults: Values,
    /// `modelDescription.xml`, as the face that built this data writes it.
    pub xml: String,
    /// The identifier in the XML (the FMI 2.0 GUID, the FMI 3.0 instantiation token): the
    /// instantiation and the FMU states check it.
    pub guid: String,
    /// Start values as declared in the table, before any parameter file.
    declared: Values,
    /// The variables (indices into `table.vars`) whose start value the parameter file gives.
    from_file: Vec<usize>,
    /// Instance parameter files parsed so far (most recent last).
    parsed: Mutex<Vec<ParsedFile>>,
}

impl<M: Model> std::fmt::Debug for Meta<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Meta")
            .field("model", &M::INFO.model_identifier)
            .field("variables", &self.table.vars.len())
            .field("guid", &self.guid)
            .finish()
    }
}

impl<M: Model> Meta<M> {
    /// Declares the model's variables (once), parses its default parameter file into the
    /// start values and generates the XML with the face's writer `describe` (which returns
    /// the XML and its identifier). An inconsistent table or parameter file is an error.
    pub fn build_with(
        describe: impl FnOnce(&crate::model::ModelInfo, &Table) -> (String, String),
    ) -> Result<Self, String> {
        Self::build_inner(describe, Structure::Shipped)
    }

    /// As [`Meta::build_with`], with the model's dependencies computed now
    /// ([`Model::dependencies`]) even where it ships them ([`Model::DEPENDENCIES`]): what the
    /// test of the checked-in files compares and blesses.
    pub fn build_with_computed_dependencies(
        describe: impl FnOnce(&crate::model::ModelInfo, &Table) -> (String, String),
    ) -> Result<Self, String> {
        Self::build_inner(describe, Structure::Computed)
    }

    fn build_inner(
        describe: impl FnOnce(&crate::model::ModelInfo, &Table) -> (String, String),
        structure: Structure,
    ) -> Result<Self, String> {
        let mut table = Table::new();
        let vars = M::declare(&mut table);
        crate::handle::check(&table, &vars)?;
        table.directional_derivatives = M::DIRECTIONAL_DERIVATIVES;
        let declared = Values::from_table(&table);
        let from_file: Vec<usize> = (0..table.vars.len())
            .filter(|&i| {
                let d = &table.vars[i].decl;
                d.causality == Causality::Parameter && d.start.is_none()
            })
            .collect();
        let mut defaults = declared.clone();
        if let Some(file) = M::INFO.parameter_file {
            let set;
            (defaults, set) = parse(&table, &declared, &from_file, M::PARAMETERS, file)?;
            if let Some(n) = set
                .iter()
                .find(|n| table.by_name(n).is_some_and(|v| v.decl.start.is_some()))
            {
                return Err(format!(
                    "{file}: {n}: has a start value in the variable table already (a start \
                     value has one source: the table or the file)"
                ));
            }
        }
        for var in &mut table.vars {
            if var.decl.causality == Causality::Parameter {
                let i = var.vr as usize;
                var.decl.start = Some(match var.vtype.store() {
                    Store::Real => defaults.real[i].into(),
                    Store::Integer => defaults.integer[i].into(),
                    Store::Boolean => defaults.boolean[i].into(),
                    Store::String => defaults.string[i].as_str().into(),
                });
            }
        }
        table.validate()?;
        if M::DIRECTIONAL_DERIVATIVES {
            table.jacobian_dependencies = match structure {
                Structure::None => None,
                Structure::Shipped if !M::DEPENDENCIES.is_empty() => {
                    Some(parse_dependencies(&table, M::DEPENDENCIES)?)
                }
                _ => Some(dependencies::<M>(&vars, &defaults)?),
            };
            if let Some(real) = &table.jacobian_dependencies {
                table.discrete_dependencies = discrete_dependencies::<M>(&table, &vars, real)?;
            }
        }
        let index = table.index_by_vr();
        let (xml, guid) = describe(&M::INFO, &table);
        Ok(Meta {
            table,
            vars,
            index,
            defaults,
            xml,
            guid,
            declared,
            from_file,
            parsed: Mutex::new(Vec::new()),
        })
    }

    /// As [`Meta::build_with`], without a model description (empty XML and identifier): the
    /// table, references and start values, for tests and tools that run a model in-process.
    pub fn build() -> Result<Self, String> {
        Self::build_inner(|_, _| (String::new(), String::new()), Structure::None)
    }

    /// The variable of a value reference in a store.
    pub fn var(&self, store: Store, vr: u32) -> Option<&Variable> {
        let i = *self.index[store_index(store)].get(vr as usize)?;
        self.table.vars.get(i)
    }

    /// Builds a model from start values `v` with the declared references.
    pub fn model(&self, v: &Values) -> Result<M, String> {
        M::new(&self.vars, v)
    }

    /// The start values of an instance given the parameter file `(path, text)`, or none (the
    /// built-in defaults). Each distinct file is parsed once; the shipped one is never parsed
    /// again. An error names the file, the variable and the problem.
    pub fn start_values(&self, file: Option<(&str, &str)>) -> Result<Values, String> {
        let Some((path, text)) = file else {
            return Ok(self.defaults.clone());
        };
        if text == M::PARAMETERS {
            return Ok(self.defaults.clone());
        }
        let mut parsed = self.parsed.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(p) = parsed.iter().find(|p| p.path == path && p.text == text) {
            return p.values.clone();
        }
        let values = parse(&self.table, &self.declared, &self.from_file, text, path).map(|r| r.0);
        if parsed.len() >= PARSED_FILES {
            parsed.remove(0);
        }
        parsed.push(ParsedFile {
            path: path.to_string(),
            text: text.to_string(),
            values: values.clone(),
        });
        values
    }
}

/// How many differing values [`Meta::differences_from_declared`] names one by one.
pub const MAX_NAMED_DIFFERENCES: usize = 20;

impl<M: Model> Meta<M> {
    /// The parameters whose value in `v` (an instance's start values, from its parameter file
    /// `file`) differs from the start value declared in `modelDescription.xml`, one message
    /// each (`resources/leg.toml: mass[3] = 12 differs from the declared start 10.34 in
    /// modelDescription.xml; tools show the declared start`), at most
    /// [`MAX_NAMED_DIFFERENCES`] and then one line with the count of the rest. Empty when the
    /// file gives the declared values.
    pub fn differences_from_declared(&self, v: &Values, file: &str) -> Vec<String> {
        let d = &self.defaults;
        let differing: Vec<(&Variable, String, String)> = self
            .table
            .vars
            .iter()
            .filter(|var| var.decl.causality == Causality::Parameter)
            .filter_map(|var| {
                let i = var.vr as usize;
                let (now, declared) = match var.vtype.store() {
                    Store::Real if v.real[i].to_bits() != d.real[i].to_bits() => {
                        (format!("{}", v.real[i]), format!("{}", d.real[i]))
                    }
                    Store::Integer if v.integer[i] != d.integer[i] => {
                        (v.integer[i].to_string(), d.integer[i].to_string())
                    }
                    Store::Boolean if v.boolean[i] != d.boolean[i] => {
                        (v.boolean[i].to_string(), d.boolean[i].to_string())
                    }
                    Store::String if v.string[i] != d.string[i] => {
                        (format!("{:?}", v.string[i]), format!("{:?}", d.string[i]))
                    }
                    _ => return None,
                };
                Some((var, now, declared))
            })
            .collect();
        let mut out: Vec<String> = differing
            .iter()
            .take(MAX_NAMED_DIFFERENCES)
            .map(|(var, now, declared)| {
                format!(
                    "{file}: {} = {now} differs from the declared start {declared} in \
                     modelDescription.xml; tools show the declared start (set parameters \
                     through FMI instead of editing the file)",
                    var.name
                )
            })
            .collect();
        if differing.len() > MAX_NAMED_DIFFERENCES {
            out.push(format!(
                "{file}: {} more values differ from their declared starts in modelDescription.xml",
                differing.len() - MAX_NAMED_DIFFERENCES
            ));
        }
        out
    }
}

/// Applies a parameter file to the declared start values; every parameter of `from_file`
/// must be set. Returns the values and the names the file set.
fn parse(
    table: &Table,
    declared: &Values,
    from_file: &[usize],
    text: &str,
    file: &str,
) -> Result<(Values, Vec<String>), String> {
    let mut values = declared.clone();
    let set = crate::params::apply_listing(table, &mut values, text, file)?;
    let names: std::collections::HashSet<&str> = set.iter().map(String::as_str).collect();
    let missing: Vec<&str> = from_file
        .iter()
        .map(|&i| table.vars[i].name.as_str())
        .filter(|n| !names.contains(n))
        .collect();
    if let Some(first) = missing.first() {
        return Err(format!(
            "{file}: {first}: missing ({} of the {} parameters whose start value the file \
             gives are not set: is the file truncated?)",
            missing.len(),
            from_file.len()
        ));
    }
    Ok((values, set))
}

/// Where [`Meta`] takes a model's `ModelStructure` dependencies from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Structure {
    /// Nowhere (no XML is written).
    None,
    /// [`Model::DEPENDENCIES`] where the model ships them, else computed.
    Shipped,
    /// Computed ([`Model::dependencies`]).
    Computed,
}

/// The text of [`Model::DEPENDENCIES`]: one line per unknown, `name: known known ...`, by
/// variable names, in value-reference order.
pub fn dependencies_text(
    table: &Table,
    deps: &std::collections::BTreeMap<u32, Vec<u32>>,
) -> String {
    let name = |vr: u32| {
        table
            .vars
            .iter()
            .find(|v| v.vtype.store() == Store::Real && v.vr == vr)
            .map_or_else(|| format!("#{vr}"), |v| v.name.clone())
    };
    let mut out = String::new();
    for (&u, knowns) in deps {
        out.push_str(&name(u));
        out.push(':');
        for &k in knowns {
            out.push(' ');
            out.push_str(&name(k));
        }
        out.push('\n');
    }
    out
}

/// Reads [`dependencies_text`]'s format back; a name the table does not have is an error.
fn parse_dependencies(
    table: &Table,
    text: &str,
) -> Result<std::collections::BTreeMap<u32, Vec<u32>>, String> {
    let reals: std::collections::HashMap<&str, u32> = table
        .vars
        .iter()
        .filter(|v| v.vtype.store() == Store::Real)
        .map(|v| (v.name.as_str(), v.vr))
        .collect();
    let vr = |n: &str| {
        reals
            .get(n)
            .copied()
            .ok_or_else(|| format!("dependencies: {n} is no Real variable of the model"))
    };
    let mut out = std::collections::BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let (u, knowns) = line
            .split_once(':')
            .ok_or_else(|| format!("dependencies: line {line:?} has no ':'"))?;
        let mut ks = knowns
            .split_whitespace()
            .map(vr)
            .collect::<Result<Vec<u32>, String>>()?;
        ks.sort_unstable();
        out.insert(vr(u.trim())?, ks);
    }
    Ok(out)
}

/// The model's structural dependencies ([`Model::dependencies`]) as, per unknown, its
/// knowns: the nonzero entries of each row (a row listed twice, the union).
fn dependencies<M: Model>(
    vars: &M::Vars,
    v: &Values,
) -> Result<std::collections::BTreeMap<u32, Vec<u32>>, String> {
    let pattern = M::dependencies(vars, v).map_err(|e| format!("dependencies: {e}"))?;
    if pattern.values.len() != pattern.unknowns.len() * pattern.knowns.len() {
        return Err("dependencies: the pattern has the wrong size".into());
    }
    let mut out: std::collections::BTreeMap<u32, Vec<u32>> = Default::default();
    for (r, &u) in pattern.unknowns.iter().enumerate() {
        let row = out.entry(u).or_default();
        for (c, &k) in pattern.knowns.iter().enumerate() {
            if pattern.at(r, c) != 0.0 && !row.contains(&k) {
                row.push(k);
            }
        }
        row.sort_unstable();
    }
    Ok(out)
}

/// [`Model::discrete_dependencies`] by table position: per unknown, the positions of the
/// non-Real inputs it depends on. Every non-Real input must be named once, and only those.
fn discrete_dependencies<M: Model>(
    table: &Table,
    vars: &M::Vars,
    real: &std::collections::BTreeMap<u32, Vec<u32>>,
) -> Result<std::collections::BTreeMap<u32, Vec<usize>>, String> {
    let inputs: Vec<usize> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.decl.causality == Causality::Input && v.vtype.store() != Store::Real)
        .map(|(i, _)| i)
        .collect();
    let mut named = Vec::new();
    let mut out: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for (name, unknowns) in M::discrete_dependencies(vars, real) {
        let pos = table
            .vars
            .iter()
            .position(|v| v.name == name)
            .filter(|p| inputs.contains(p))
            .ok_or_else(|| {
                format!("discrete dependencies: {name} is no non-Real input of the model")
            })?;
        if named.contains(&pos) {
            return Err(format!("discrete dependencies: {name} is named twice"));
        }
        named.push(pos);
        for u in unknowns {
            if !real.contains_key(&u) {
                return Err(format!(
                    "discrete dependencies: {name}: #{u} is no unknown of the dependencies"
                ));
            }
            let row = out.entry(u).or_default();
            row.push(pos);
            row.sort_unstable();
        }
    }
    if let Some(&p) = inputs.iter().find(|p| !named.contains(p)) {
        return Err(format!(
            "discrete dependencies: the input {} is not named (name it, with no unknowns if \
             none depends on it)",
            table.vars[p].name
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::handle::{Boolean, Enumeration, Real};
    use crate::model::{Ctx, ModelInfo, StateReader, StateWriter, StepError};
    use crate::Decl;

    /// The `Model` methods of a test model without state: `do_step`, `save` and `load` that
    /// do nothing (and `initialize`, with `initialize`).
    macro_rules! stateless {
        (initialize) => {
            fn initialize(&mut self, _: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
                Ok(())
            }
            stateless!();
        };
        () => {
            fn do_step(
                &mut self,
                _: &mut Values,
                _: f64,
                _: f64,
                _: &mut dyn Ctx,
            ) -> Result<(), StepError> {
                Ok(())
            }
            fn save(&self, _: &mut StateWriter) {}
            fn load(&mut self, _: &mut StateReader<'_>) -> Result<(), String> {
                Ok(())
            }
        };
    }

    #[test]
    fn dependencies_text_reads_back_and_refuses_unknown_names() {
        let mut t = Table::new();
        let x = t.real("x", Decl::output().desc("x")).vr();
        let u = t.real("u[1]", Decl::input(0.0).desc("u")).vr();
        let y = t.real("der(x)", Decl::local().desc("dx")).vr();
        let mut deps = std::collections::BTreeMap::new();
        deps.insert(x, vec![x]);
        deps.insert(y, vec![x, u]);
        deps.insert(u, vec![]);
        let text = dependencies_text(&t, &deps);
        assert_eq!(text, "x: x\nu[1]:\nder(x): x u[1]\n");
        assert_eq!(parse_dependencies(&t, &text), Ok(deps));
        let err = parse_dependencies(&t, "x: v\n").unwrap_err();
        assert!(err.contains("v is no Real variable"), "{err}");
        assert!(parse_dependencies(&t, "x x\n").is_err());
    }

    /// A model with a Boolean input `b` and a Real output `y`; `NAMED`: whether its
    /// [`Model::discrete_dependencies`] names `b` (as `y`'s).
    #[derive(Clone, Debug)]
    struct D<const NAMED: bool>;

    impl<const NAMED: bool> Model for D<NAMED> {
        const INFO: ModelInfo = ModelInfo {
            model_name: "D",
            model_identifier: "D",
            description: "discrete dependencies test model",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        const PARAMETERS: &'static str = "";
        type Vars = (Boolean, Real);
        fn declare(t: &mut Table) -> (Boolean, Real) {
            let b = t.boolean("b", Decl::discrete_input().desc("b"));
            let y = t.real("y", Decl::output().desc("y"));
            (b, y)
        }
        fn new(_: &(Boolean, Real), _: &Values) -> Result<Self, String> {
            Ok(D)
        }
        fn discrete_dependencies(
            vars: &(Boolean, Real),
            _: &std::collections::BTreeMap<u32, Vec<u32>>,
        ) -> Vec<(&'static str, Vec<u32>)> {
            if NAMED {
                vec![("b", vec![vars.1.vr()])]
            } else {
                vec![("y", vec![vars.1.vr()])]
            }
        }
        stateless!(initialize);
    }

    #[test]
    fn discrete_dependencies_are_by_position_and_every_non_real_input_is_named() {
        let mut t = Table::new();
        let (b, y) = D::<true>::declare(&mut t);
        let real = std::collections::BTreeMap::from([(y.vr(), vec![])]);
        let out = discrete_dependencies::<D<true>>(&t, &(b, y), &real).unwrap();
        let b_pos = t.vars.iter().position(|v| v.name == "b").unwrap();
        assert_eq!(
            out,
            std::collections::BTreeMap::from([(y.vr(), vec![b_pos])])
        );
        // `y` is no non-Real input, and `b` is then left unnamed.
        let err = discrete_dependencies::<D<false>>(&t, &(b, y), &real).unwrap_err();
        assert!(err.contains("y is no non-Real input"), "{err}");
        let err = discrete_dependencies::<D<true>>(&t, &(b, y), &Default::default()).unwrap_err();
        assert!(err.contains("no unknown"), "{err}");
    }

    crate::variables! {
        /// [`P`]'s variables.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        struct PVars;
        fn declare(t) {
            t.enumeration_type("Pick", &[("a", "the first"), ("b", "the second")]);
        } {
            k: Real = t.real("k", Decl::parameter().range(0.0, 10.0).desc("k")),
            pick: Enumeration = t.enumeration("pick", "Pick", Decl::parameter().desc("pick")),
            y: Real = t.real("y", Decl::output().desc("y")),
        }
    }

    #[derive(Clone, Debug)]
    struct P(PVars);

    impl Model for P {
        const INFO: ModelInfo = ModelInfo {
            model_name: "P",
            model_identifier: "P",
            description: "parameter file test model",
            version: "1",
            author: "t",
            parameter_file: Some("p.toml"),
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        const PARAMETERS: &'static str = "k = 2.5\npick = 2\n";
        type Vars = PVars;
        fn declare(t: &mut Table) -> PVars {
            PVars::declare(t)
        }
        fn new(vars: &PVars, _: &Values) -> Result<Self, String> {
            Ok(P(*vars))
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            self.0.y.set(v, self.0.k.get(v));
            Ok(())
        }
        stateless!();
    }

    /// A model that declares `x` and `stray` and keeps a handle on `x` only.
    #[derive(Clone, Debug)]
    struct Stray;

    impl Model for Stray {
        const INFO: ModelInfo = ModelInfo {
            parameter_file: None,
            model_name: "Stray",
            model_identifier: "Stray",
            description: "a variable without a handle",
            ..P::INFO
        };
        type Vars = Real;
        fn declare(t: &mut Table) -> Real {
            let x = t.real("x", Decl::output().desc("x"));
            let _ = t.real(
                "stray",
                Decl::output().desc("declared, but no handle holds it"),
            );
            x
        }
        fn new(_: &Real, _: &Values) -> Result<Self, String> {
            Ok(Stray)
        }
        stateless!(initialize);
    }

    #[test]
    fn a_variable_without_a_handle_stops_the_description() {
        let e = Meta::<Stray>::build().map(|_| ()).unwrap_err();
        assert!(
            e.contains("stray is declared but no handle holds it"),
            "{e}"
        );
    }

    #[test]
    fn declaring_returns_the_references_and_the_file_gives_the_starts() {
        let m = Meta::<P>::build().unwrap();
        assert_eq!((m.vars.k.vr(), m.vars.pick.vr(), m.vars.y.vr()), (0, 0, 1));
        assert_eq!((m.defaults.real[0], m.defaults.integer[0]), (2.5, 2));
        // The face's XML writer writes the declared start the file gave.
        assert_eq!(m.table.vars[1].decl.start, Some(2.into()));
    }

    #[test]
    fn each_distinct_file_is_parsed_once_and_errors_name_file_and_variable() {
        let m = Meta::<P>::build().unwrap();
        assert_eq!(
            m.start_values(Some(("/r/p.toml", P::PARAMETERS))).unwrap(),
            m.defaults
        );
        assert!(
            m.parsed.lock().unwrap().is_empty(),
            "the shipped text is never parsed again"
        );
        let v = m
            .start_values(Some(("/r/p.toml", "k = 3\npick = 1\n")))
            .unwrap();
        assert_eq!((v.real[0], v.integer[0]), (3.0, 1));
        let again = m
            .start_values(Some(("/r/p.toml", "k = 3\npick = 1\n")))
            .unwrap();
        assert_eq!(again, v);
        assert_eq!(m.parsed.lock().unwrap().len(), 1, "parsed once");
        for (text, expect) in [
            ("k = 3\n", "/r/p.toml: pick: missing (1 of the 2 parameters"),
            (
                "k = 30\npick = 1\n",
                "/r/p.toml: k: 30 is outside the allowed range [0, 10]",
            ),
            (
                "k = 3\npick = 3\n",
                "/r/p.toml: pick: 3 is outside the allowed range [1, 2]",
            ),
            ("k = [", "/r/p.toml: not valid TOML"),
        ] {
            for _ in 0..2 {
                let e = m.start_values(Some(("/r/p.toml", text))).unwrap_err();
                assert!(e.starts_with(expect), "{text}: {e}");
            }
        }
        for i in 0..2 * PARSED_FILES {
            let _ = m.start_values(Some(("/r/p.toml", &format!("k = {i}\npick = 1\n"))));
        }
        assert_eq!(m.parsed.lock().unwrap().len(), PARSED_FILES, "bounded");
    }

    #[test]
    fn an_edited_file_names_each_value_that_differs_from_the_declared_start() {
        let m = Meta::<P>::build().unwrap();
        assert!(m
            .differences_from_declared(&m.defaults, "p.toml")
            .is_empty());
        let v = m
            .start_values(Some(("/r/p.toml", "k = 3\npick = 1\n")))
            .unwrap();
        let d = m.differences_from_declared(&v, "/r/p.toml");
        assert_eq!(d.len(), 2, "{d:?}");
        assert!(
            d[0].starts_with(
                "/r/p.toml: k = 3 differs from the declared start 2.5 in modelDescription.xml; \
                 tools show the declared start"
            ),
            "{d:?}"
        );
        assert!(d[1].starts_with("/r/p.toml: pick = 1 differs from the declared start 2"));
        let same = m
            .start_values(Some(("/r/p.toml", "pick = 2\nk = 2.5\n")))
            .unwrap();
        assert!(m.differences_from_declared(&same, "/r/p.toml").is_empty());
    }

    /// P with a start value for `k` in the table: the shipped file may not set it again.
    #[derive(Clone, Debug)]
    struct Q;

    impl Model for Q {
        const INFO: ModelInfo = P::INFO;
        const PARAMETERS: &'static str = P::PARAMETERS;
        type Vars = ();
        fn declare(t: &mut Table) {
            t.enumeration_type("Pick", &[("a", "the first"), ("b", "the second")]);
            let _ = t.real("k", Decl::parameter().start(1.0).desc("k"));
            let _ = t.enumeration("pick", "Pick", Decl::parameter().desc("pick"));
        }
        fn new(_: &(), _: &Values) -> Result<Self, String> {
            Ok(Q)
        }
        stateless!(initialize);
    }

    #[test]
    fn a_start_value_has_one_source() {
        let e = Meta::<Q>::build().unwrap_err();
        assert!(
            e.starts_with("p.toml: k: has a start value in the variable table"),
            "{e}"
        );
    }
}
