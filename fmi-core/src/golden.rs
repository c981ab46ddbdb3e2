//! Golden runs: a model's outputs recorded at chosen times as exact bit patterns and compared
//! with a checked-in reference file, so a refactoring that must not change behaviour proves
//! it did not, bit for bit.
//!
//! A test builds a [`Recording`] from the model's [`Table`] (every variable of causality
//! `output` or `calculatedParameter`: Real, Integer/Enumeration and Boolean), calls
//! [`Recording::sample`] at the times it chooses and ends with [`Recording::check`]. The
//! reference file holds one line per variable, `name store v_1 v_2 ...`, each value the
//! hexadecimal bit pattern of the `f64` (Real), the decimal `i32` (Integer) or `0`/`1`
//! (Boolean), after a `time` line with the sample times' bit patterns, so a diff names the
//! variables that changed.
//!
//! With `STAMAS_BLESS=1` in the environment, `check` rewrites the file instead of comparing.
//! An intended output change re-blesses, with the reason in the commit message.

use crate::model::Values;
use crate::vars::{Causality, Store, Table};
use std::fmt::Write as _;
use std::path::Path;

/// Output samples of one run.
#[derive(Clone, Debug)]
pub struct Recording {
    title: String,
    vars: Vec<(String, Store, usize)>,
    times: Vec<f64>,
    /// `columns[k][i]`: variable `i` at time `k`, as the text written to the file.
    columns: Vec<Vec<String>>,
}

/// One value as the file spells it: the f64 bit pattern in hex, the integer in decimal, the
/// boolean as 0 or 1.
fn cell(v: &Values, store: Store, vr: usize) -> String {
    match store {
        Store::Real => format!("{:016x}", v.real[vr].to_bits()),
        Store::Integer => v.integer[vr].to_string(),
        Store::Boolean => u8::from(v.boolean[vr]).to_string(),
        Store::String => v.string[vr].clone(),
    }
}

/// The number a cell stands for, for messages.
fn readable(store: Store, text: &str) -> String {
    match store {
        Store::Real => u64::from_str_radix(text, 16)
            .map(|b| format!("{:e}", f64::from_bits(b)))
            .unwrap_or_else(|_| text.to_string()),
        _ => text.to_string(),
    }
}

impl Recording {
    /// A recording of every output of `t`; `title` goes into the file's first line.
    pub fn new(t: &Table, title: &str) -> Self {
        let vars = t
            .vars
            .iter()
            .filter(|v| {
                matches!(
                    v.decl.causality,
                    Causality::Output | Causality::CalculatedParameter
                )
            })
            .filter(|v| v.vtype.store() != Store::String)
            .map(|v| (v.name.clone(), v.vtype.store(), v.vr as usize))
            .collect();
        Recording {
            title: title.to_string(),
            vars,
            times: Vec::new(),
            columns: Vec::new(),
        }
    }

    /// Records every output at time `time`.
    pub fn sample(&mut self, time: f64, v: &Values) {
        self.times.push(time);
        self.columns.push(
            self.vars
                .iter()
                .map(|(_, s, vr)| cell(v, *s, *vr))
                .collect(),
        );
    }

    /// The file text.
    pub fn text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# golden run: {} ({} outputs at {} times; STAMAS_BLESS=1 rewrites this file)",
            self.title,
            self.vars.len(),
            self.times.len()
        );
        s.push_str("time -");
        for t in &self.times {
            let _ = write!(s, " {:016x}", t.to_bits());
        }
        s.push('\n');
        for (i, (name, store, _)) in self.vars.iter().enumerate() {
            let _ = write!(s, "{name} {}", store.name());
            for c in &self.columns {
                let _ = write!(s, " {}", c[i]);
            }
            s.push('\n');
        }
        s
    }

    /// Compares with the reference file at `path` (or rewrites it under `STAMAS_BLESS=1`).
    ///
    /// # Panics
    /// On any difference, naming the first differing variable and time with both values.
    pub fn check(&self, path: &Path) {
        let text = self.text();
        if std::env::var("STAMAS_BLESS").is_ok_and(|v| v == "1") {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
            }
            std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            return;
        }
        let on_disk = std::fs::read_to_string(path).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (create it with STAMAS_BLESS=1 cargo test)",
                path.display()
            )
        });
        if on_disk == text {
            return;
        }
        panic!(
            "{}: {}; if the change is intended, rerun with STAMAS_BLESS=1 and give the reason \
             in the commit message",
            path.display(),
            self.first_difference(&on_disk)
        );
    }

    /// Describes the first difference (earliest time, then table order) from `reference`.
    fn first_difference(&self, reference: &str) -> String {
        let mut lines = reference.lines().filter(|l| !l.starts_with('#'));
        let times: Vec<&str> = lines
            .next()
            .map(|l| l.split(' ').skip(2).collect())
            .unwrap_or_default();
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(' ').collect()).collect();
        let names: Vec<&str> = rows.iter().map(|r| r[0]).collect();
        let ours: Vec<&str> = self.vars.iter().map(|(n, _, _)| n.as_str()).collect();
        if names != ours {
            let i = names
                .iter()
                .zip(&ours)
                .position(|(a, b)| a != b)
                .unwrap_or(names.len().min(ours.len()));
            return format!(
                "the outputs differ: reference has {} variables, the model {}; first difference \
                 at position {i}: {:?} vs {:?}",
                names.len(),
                ours.len(),
                names.get(i),
                ours.get(i)
            );
        }
        for (k, t) in self.times.iter().enumerate() {
            let tk = format!("{:016x}", t.to_bits());
            if times.get(k) != Some(&tk.as_str()) {
                return format!(
                    "sample time {k} differs: reference {:?}, run {t}",
                    times.get(k)
                );
            }
            for (i, (name, store, _)) in self.vars.iter().enumerate() {
                let want = rows[i].get(k + 2).copied().unwrap_or("(missing)");
                let got = &self.columns[k][i];
                if want != got {
                    return format!(
                        "first difference: {name} at t = {t} s: reference {want} ({}), now {got} ({})",
                        readable(*store, want),
                        readable(*store, got)
                    );
                }
            }
        }
        format!(
            "the reference has {} sample times, the run {}",
            times.len(),
            self.times.len()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::Decl;

    fn table() -> Table {
        let mut t = Table::new();
        let _ = t.real("p", Decl::parameter().start(1.0));
        let _ = t.real("x", Decl::output());
        let _ = t.boolean("b", Decl::discrete_output());
        t
    }

    #[test]
    fn a_one_bit_change_is_found_and_named() {
        let t = table();
        let mut v = Values::from_table(&t);
        let mut r = Recording::new(&t, "test");
        let x = t.by_name("x").unwrap().vr as usize;
        v.real[x] = 0.1;
        r.sample(0.0, &v);
        r.sample(0.5, &v);
        let reference = r.text();
        assert!(!r.first_difference(&reference).contains("first difference"));
        let mut s = Recording::new(&t, "test");
        s.sample(0.0, &v);
        v.real[x] = f64::from_bits(0.1f64.to_bits() + 1);
        s.sample(0.5, &v);
        let d = s.first_difference(&reference);
        assert!(d.contains("first difference: x at t = 0.5 s"), "{d}");
        assert!(d.contains("3fb999999999999a"), "{d}");
        assert!(
            reference.lines().any(|l| l == "b Boolean 0 0"),
            "{reference}"
        );
        assert!(!reference.contains("\np "), "parameters are not recorded");
    }
}
