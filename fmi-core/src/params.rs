//! The model parameter file (TOML) in `resources/`, mapped onto FMI parameters.
//!
//! Every key names a parameter of the variable table:
//!
//! - a scalar: `limits_enabled = true`, `rest_length = 0.5`;
//! - an array `name = [x1, x2, ...]` sets `name[1]`, `name[2]`, ... and must have exactly as
//!   many elements as the table declares;
//! - a matrix `name = [[..], [..]]` sets `name[i,k]`;
//! - a TOML table `[sebs]` prefixes its keys with `sebs.` (FMI's structured names).
//!
//! A key that names no parameter, a value of the wrong type, a non-finite number, one outside
//! the variable's `[min, max]` or an Enumeration value that is none of its items is an error
//! naming the file, the key and the problem ([`Table::check_value`], the layer's one value
//! check).

use crate::model::Values;
use crate::vars::{Causality, Store, Table};
use toml::Value;

/// Applies a parameter file's text to `values`. On error `values` is unchanged.
pub fn apply(table: &Table, values: &mut Values, text: &str, file: &str) -> Result<(), String> {
    apply_listing(table, values, text, file).map(|_| ())
}

/// As [`apply`]; returns the names of the variables the file set, in file order.
pub fn apply_listing(
    table: &Table,
    values: &mut Values,
    text: &str,
    file: &str,
) -> Result<Vec<String>, String> {
    let doc: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        format!("{file}: not valid TOML: {}", one_line(&e.to_string()))
    })?;
    let mut out = values.clone();
    let mut set = Vec::new();
    apply_table(table, &mut out, &doc, "", file, &mut set)?;
    *values = out;
    Ok(set)
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn apply_table(
    table: &Table,
    out: &mut Values,
    doc: &toml::Table,
    prefix: &str,
    file: &str,
    set: &mut Vec<String>,
) -> Result<(), String> {
    for (key, value) in doc {
        let name = format!("{prefix}{key}");
        match value {
            Value::Table(t) => apply_table(table, out, t, &format!("{name}."), file, set)?,
            Value::Array(items) => {
                let nested = items.iter().any(|x| matches!(x, Value::Array(_)));
                let expected = table
                    .vars
                    .iter()
                    .filter(|v| v.name.starts_with(&format!("{name}[")))
                    .count();
                if expected == 0 {
                    return Err(format!("{file}: {name}: no such array parameter"));
                }
                if nested {
                    let mut count = 0;
                    for (i, row) in items.iter().enumerate() {
                        let Value::Array(row) = row else {
                            return Err(format!("{file}: {name}: row {} is not an array", i + 1));
                        };
                        for (k, x) in row.iter().enumerate() {
                            set_one(
                                table,
                                out,
                                &format!("{name}[{},{}]", i + 1, k + 1),
                                x,
                                file,
                                set,
                            )?;
                            count += 1;
                        }
                    }
                    if count != expected {
                        return Err(format!(
                            "{file}: {name}: {count} values given, {expected} expected"
                        ));
                    }
                } else {
                    if items.len() != expected {
                        return Err(format!(
                            "{file}: {name}: {} values given, {expected} expected",
                            items.len()
                        ));
                    }
                    for (i, x) in items.iter().enumerate() {
                        set_one(table, out, &format!("{name}[{}]", i + 1), x, file, set)?;
                    }
                }
            }
            x => set_one(table, out, &name, x, file, set)?,
        }
    }
    Ok(())
}

fn set_one(
    table: &Table,
    out: &mut Values,
    name: &str,
    x: &Value,
    file: &str,
    set: &mut Vec<String>,
) -> Result<(), String> {
    set.push(name.to_string());
    let Some(var) = table.by_name(name) else {
        return Err(format!("{file}: {name}: no such parameter"));
    };
    if var.decl.causality != Causality::Parameter {
        return Err(format!("{file}: {name}: is not a parameter"));
    }
    let i = var.vr as usize;
    let check = |v: f64| -> Result<(), String> {
        table
            .check_value(var, v)
            .map_err(|e| format!("{file}: {name}: {e}"))
    };
    match (var.vtype.store(), x) {
        (Store::Real, Value::Float(v)) => {
            check(*v)?;
            out.real[i] = *v;
        }
        (Store::Real, Value::Integer(v)) => {
            let v = *v as f64;
            check(v)?;
            out.real[i] = v;
        }
        (Store::Integer, Value::Integer(v)) => {
            let Ok(v32) = i32::try_from(*v) else {
                return Err(format!("{file}: {name}: {v} does not fit a 32-bit integer"));
            };
            check(v32 as f64)?;
            out.integer[i] = v32;
        }
        (Store::Boolean, Value::Boolean(b)) => out.boolean[i] = *b,
        (Store::String, Value::String(s)) => out.string[i] = s.clone(),
        (s, v) => {
            return Err(format!(
                "{file}: {name}: expected a {} value, got {}",
                s.name(),
                v.type_str()
            ))
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::Decl;

    fn table() -> Table {
        let mut t = Table::new();
        let _ = t.real("k", Decl::parameter().start(1.0).range(0.0, 10.0).desc("k"));
        let _ = t.real_array::<3>("s", |_| Decl::parameter().start(0.0).desc("s"));
        let _ = t.real_matrix::<2, 2>("o", |_, _| Decl::parameter().start(0.0).desc("o"));
        let _ = t.boolean("on", Decl::parameter().start(false).desc("on"));
        let _ = t.real("band.rest_length", Decl::parameter().start(0.5).desc("l"));
        let _ = t.real("y", Decl::output().desc("y"));
        t
    }

    #[test]
    fn applies_scalars_arrays_matrices_and_tables() {
        let t = table();
        let mut v = Values::from_table(&t);
        let text =
            "k = 2\ns = [1, 2.5, 3]\no = [[1, 2], [3, 4]]\non = true\n[band]\nrest_length = 0.4\n";
        apply(&t, &mut v, text, "p.toml").unwrap();
        assert_eq!(v.real[..9], [2.0, 1.0, 2.5, 3.0, 1.0, 2.0, 3.0, 4.0, 0.4]);
        assert!(v.boolean[0]);
    }

    #[test]
    fn errors_name_file_key_and_problem_and_change_nothing() {
        let t = table();
        let v0 = Values::from_table(&t);
        for (text, expect) in [
            (
                "k = 11",
                "p.toml: k: 11 is outside the allowed range [0, 10]",
            ),
            ("s = [1, 2]", "p.toml: s: 2 values given, 3 expected"),
            ("kk = 1", "p.toml: kk: no such parameter"),
            ("y = 1", "p.toml: y: is not a parameter"),
            (
                "on = 1",
                "p.toml: on: expected a Boolean value, got integer",
            ),
            ("k = nan", "p.toml: k: NaN is not a finite number"),
            ("k = [", "p.toml: not valid TOML"),
            ("s = [1, 2, 3]\nk = -1", "p.toml: k: -1 is outside"),
        ] {
            let mut v = v0.clone();
            let e = apply(&t, &mut v, text, "p.toml").unwrap_err();
            assert!(e.starts_with(expect), "{text}: {e}");
            assert_eq!(v, v0);
        }
    }
}
