//! Parameter sets: a named alternative to the defaults of some parameters, selected through
//! an Enumeration parameter of the model (e.g. the Leg's and the Hand's `parameter_set`).
//!
//! A set is a TOML text in the parameter file's syntax ([`crate::params`]) naming fixed Real
//! parameters and their values. Applied to an instance's values, each parameter it covers
//! takes the set's value **unless the master (or the instance's parameter file) gave that
//! parameter a value other than its shipped default**: the set replaces defaults, never what
//! a user chose. (A value set equal, bit for bit, to the shipped default counts as not
//! changed.) Only fixed parameters may be covered, so that a model applies the set once, when
//! it builds its physics from the parameters, and never in a step.

use crate::handle::Enumeration;
use crate::model::Values;
use crate::params;
use crate::vars::{Decl, Store, Table, Variability};
use std::borrow::Cow;

/// The items of a model's `parameter_set` Enumeration parameter (type `ParameterSet`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetItem {
    /// The shipped defaults: the paper's values and, where it gives none, our placeholders.
    Anatomical = 1,
    /// The placeholders fitted to the paper's outcomes (`scripts/paper_fit.py`).
    PaperFit = 2,
}

/// Declares the Enumeration type `ParameterSet` and the fixed parameter `parameter_set`
/// (items `anatomical`, `paper_fit`) and returns its handle. `fitted` says what the
/// fit set and to which of the paper's outcomes ("The band routing ... fitted to the paper's
/// outcomes (...)"), `readme` where the shipped defaults are documented; the `paper_fit`
/// item's description lists the values of the set `text` (file `file`).
pub fn declare(t: &mut Table, fitted: &str, readme: &str, text: &str, file: &str) -> Enumeration {
    let values =
        ParameterSet::describe(t, text, file).unwrap_or_else(|e| format!("(invalid: {e})"));
    let fit = format!(
        "{fitted} within the placeholders' plausible ranges (scripts/studies/placeholders.toml) by \
         scripts/paper_fit.py (docs/paper_fit.md, with the residual of each outcome); source \
         of every value: that fit. Values: {values}"
    );
    let anatomical = format!(
        "The shipped defaults: the paper's values and our sourced or placeholder values ({readme})"
    );
    t.enumeration_type_values(
        "ParameterSet",
        &[
            ("anatomical", SetItem::Anatomical as i32, &anatomical),
            ("paper_fit", SetItem::PaperFit as i32, &fit),
        ],
    );
    t.enumeration(
        "parameter_set",
        "ParameterSet",
        Decl::parameter().desc(format!(
            "Parameter set: anatomical (1), the shipped defaults; paper_fit (2): {fit}. With \
             paper_fit, a covered parameter still at its anatomical start value takes the fitted \
             value; one set to any other value keeps it"
        )),
    )
}

/// The values a model builds its physics from: `v` itself when `parameter_set` (the handle
/// [`declare`] returned) is `anatomical`, `v` with the set `paper_fit()` applied when it is
/// `paper_fit`; any other item is an error naming the parameter and its range.
pub fn select<'a>(
    v: &'a Values,
    parameter_set: Enumeration,
    paper_fit: impl FnOnce() -> Result<&'static ParameterSet, String>,
) -> Result<Cow<'a, Values>, String> {
    match parameter_set.get(v) {
        s if s == SetItem::Anatomical as i32 => Ok(Cow::Borrowed(v)),
        s if s == SetItem::PaperFit as i32 => Ok(Cow::Owned(paper_fit()?.applied(v))),
        s => Err(format!(
            "parameter_set: {s} is outside the allowed range [1, 2]"
        )),
    }
}

/// One covered parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The parameter's name, e.g. `sebs.waist_anchor[2]`.
    pub name: String,
    /// Its value reference (Real store).
    pub vr: usize,
    /// Its shipped default (the default parameter file's value).
    pub default: f64,
    /// The set's value.
    pub value: f64,
}

/// A parameter set, parsed against a model's table.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    entries: Vec<Entry>,
}

impl ParameterSet {
    /// Parses the set `text` (file name `file`, for messages) against `table` (a model's
    /// table as declared) whose shipped defaults are the parameter file `defaults`
    /// (`defaults_file`). Every key must name a fixed Real parameter, and its value pass the
    /// variable's range check; the error names the file and the key.
    pub fn parse(
        table: &Table,
        defaults: &str,
        defaults_file: &str,
        text: &str,
        file: &str,
    ) -> Result<Self, String> {
        let mut shipped = Values::from_table(table);
        params::apply(table, &mut shipped, defaults, defaults_file)?;
        let mut set = shipped.clone();
        let names = params::apply_listing(table, &mut set, text, file)?;
        let entries = names
            .into_iter()
            .map(|name| {
                let var = table
                    .by_name(&name)
                    .ok_or_else(|| format!("{file}: {name}: no such parameter"))?;
                if var.vtype.store() != Store::Real || var.decl.variability != Variability::Fixed {
                    return Err(format!(
                        "{file}: {name}: a parameter set covers fixed Real parameters only"
                    ));
                }
                let vr = var.vr as usize;
                Ok(Entry {
                    name,
                    vr,
                    default: shipped.real[vr],
                    value: set.real[vr],
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(ParameterSet { entries })
    }

    /// `name = value` of every parameter the set `text` covers, checked against `table` alone
    /// (no defaults needed: for a description written while the table is being declared).
    pub fn describe(table: &Table, text: &str, file: &str) -> Result<String, String> {
        let mut v = Values::from_table(table);
        let names = params::apply_listing(table, &mut v, text, file)?;
        Ok(names
            .iter()
            .map(|n| {
                let vr = table.by_name(n).map_or(0, |x| x.vr as usize);
                format!("{n} = {}", crate::vars::fmt_num(v.real[vr]))
            })
            .collect::<Vec<_>>()
            .join(", "))
    }

    /// The covered parameters, in the set's file order.
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// `v` with the set applied: every covered parameter still at its shipped default takes
    /// the set's value; the others keep theirs.
    pub fn applied(&self, v: &Values) -> Values {
        let mut out = v.clone();
        for e in &self.entries {
            if out.real[e.vr].to_bits() == e.default.to_bits() {
                out.real[e.vr] = e.value;
            }
        }
        out
    }

    /// `name = value` of every covered parameter, for a description.
    pub fn listing(&self) -> String {
        self.entries
            .iter()
            .map(|e| format!("{} = {}", e.name, crate::vars::fmt_num(e.value)))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::Decl;

    fn table() -> Table {
        let mut t = Table::new();
        let _ = t.real_array::<2>("a", |_| Decl::parameter().range(0.0, 10.0).desc("a"));
        let _ = t.real("k", Decl::tunable().desc("k"));
        t
    }

    const DEFAULTS: &str = "a = [1, 2]\nk = 3\n";

    #[test]
    fn replaces_defaults_but_not_values_the_user_changed() {
        let t = table();
        let s = ParameterSet::parse(&t, DEFAULTS, "d.toml", "a = [5, 6]", "s.toml").unwrap();
        assert_eq!(s.listing(), "a[1] = 5, a[2] = 6");
        assert_eq!(
            ParameterSet::describe(&t, "a = [5, 6]", "s.toml").unwrap(),
            s.listing()
        );
        let mut v = Values::from_table(&t);
        params::apply(&t, &mut v, DEFAULTS, "d.toml").unwrap();
        assert_eq!(s.applied(&v).real, [5.0, 6.0, 3.0]);
        v.real[1] = 7.0;
        assert_eq!(s.applied(&v).real, [5.0, 7.0, 3.0]);
    }

    #[test]
    fn refuses_tunable_and_unknown_parameters_and_bad_values() {
        let t = table();
        for (text, expect) in [
            (
                "k = 1",
                "s.toml: k: a parameter set covers fixed Real parameters only",
            ),
            ("b = 1", "s.toml: b: no such parameter"),
            (
                "a = [1, 11]",
                "s.toml: a[2]: 11 is outside the allowed range [0, 10]",
            ),
        ] {
            let e = ParameterSet::parse(&t, DEFAULTS, "d.toml", text, "s.toml").unwrap_err();
            assert_eq!(e, expect);
        }
    }
}
