//! FMI 3.0 variables from the FMI 2.0 variable table: one variable per scalar or array.
//!
//! The table declares arrays element by element, with FMI's structured names (`q[1]`..`q[8]`,
//! matrices `origin[1,1]`..`origin[8,3]` row-major, see [`fmi_core::vars`]). FMI 3.0 has array
//! variables, so the layer groups a run of elements into one variable (`q` with
//! `<Dimension start="8"/>`) when they are consecutive in the table, share base type,
//! causality, variability, `initial`, declared type and unit, have consecutive FMI 2.0 value
//! references and their indices run 1..n (or (1,1)..(n,m) row-major). Everything else stays
//! a scalar.
//!
//! Value references: 0 is `time` (causality `independent`), then 1, 2, ... one per FMI 3.0
//! variable in table order. A variable keeps the FMI 2.0 references of its elements
//! (`base..base + len`), so a get or set is a translation of references and nothing else:
//! the values live in the same [`fmi_core::Values`] and pass the same checks.
//!
//! Array sizes are constants of the models (joints, fingers, coordinates): no array size is
//! a parameter, so there are no `structuralParameter`s.

use fmi_core::vars::{Causality, Store, Table, VarType};

/// One FMI 3.0 variable: a scalar or an array of table elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Var3 {
    /// FMI 3.0 value reference.
    pub vr: u32,
    /// Name: the table's name for a scalar, the base name (`q`) for an array.
    pub name: String,
    /// Base type of the elements.
    pub vtype: VarType,
    /// Sizes of the dimensions (empty for a scalar; `[8]` for a vector, `[8, 3]` for a matrix).
    pub dims: Vec<usize>,
    /// Indices into `table.vars` of the elements, in storage (row-major) order.
    pub elems: Vec<usize>,
    /// FMI 2.0 value reference of the first element; element `i` is `base + i`.
    pub base: u32,
}

impl Var3 {
    /// Number of scalar values.
    pub fn len(&self) -> usize {
        self.elems.len()
    }
    /// Whether the variable has no elements (never: every variable has at least one).
    pub fn is_empty(&self) -> bool {
        self.elems.is_empty()
    }
    /// The value store of the elements.
    pub fn store(&self) -> Store {
        self.vtype.store()
    }
    /// `q` or `q[8]` / `origin[8,3]`, for messages.
    pub fn shown(&self) -> String {
        if self.dims.is_empty() {
            self.name.clone()
        } else {
            let d: Vec<String> = self.dims.iter().map(|n| n.to_string()).collect();
            format!("{}[{}]", self.name, d.join(","))
        }
    }
}

/// The FMI 3.0 variables of a table.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Variables in table order; `vars[i].vr == i + 1` (0 is `time`).
    pub vars: Vec<Var3>,
    /// For a model with Model Exchange and event indicators: the value reference and size of
    /// the Float64 local array [`EVENT_INDICATOR`] that FMI 3.0's `ModelStructure` names as
    /// the event indicators (the last value reference). It has no table element: a get
    /// computes it (`fmi3GetEventIndicators`'s values; 0 in Co-Simulation).
    pub event_indicators: Option<(u32, usize)>,
}

/// The name of the event-indicator array.
pub const EVENT_INDICATOR: &str = "event_indicator";

/// The value reference of `time`, the independent variable.
pub const TIME_VR: u32 = 0;

/// Splits `q[3]` into (`q`, [3]), `origin[2,1]` into (`origin`, [2, 1]) and a derivative
/// `der(qd[3])` into (`der(qd)`, [3]) (FMI 2.0 declares the derivative of each element,
/// FMI 3.0 one array `der(qd)` whose elements are those of `qd`).
fn split(name: &str) -> Option<(String, Vec<usize>)> {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        return split_plain(inner).map(|(b, ix)| (format!("der({b})"), ix));
    }
    split_plain(name).map(|(b, ix)| (b.to_string(), ix))
}

fn split_plain(name: &str) -> Option<(&str, Vec<usize>)> {
    let open = name.rfind('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    let idx: Option<Vec<usize>> = inner.split(',').map(|s| s.trim().parse().ok()).collect();
    let idx = idx?;
    if idx.is_empty() || idx.contains(&0) {
        return None;
    }
    Some((&name[..open], idx))
}

/// The row-major indices of an array of the given sizes, 1-based.
fn indices(dims: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![vec![]];
    for &n in dims {
        out = out
            .into_iter()
            .flat_map(|p| {
                (1..=n).map(move |i| {
                    let mut q = p.clone();
                    q.push(i);
                    q
                })
            })
            .collect();
    }
    out
}

impl Layout {
    /// Groups the table's elements into FMI 3.0 variables.
    pub fn new(table: &Table) -> Self {
        let vs = &table.vars;
        let mut vars: Vec<Var3> = Vec::new();
        let mut i = 0;
        while i < vs.len() {
            let v = &vs[i];
            let mut taken = 1;
            let mut dims = Vec::new();
            let mut name = v.name.clone();
            if let Some((base, first)) = split(&v.name) {
                // The run of elements with the same base name and compatible declarations.
                let same = |j: usize| {
                    let w = &vs[j];
                    let (a, b) = (&v.decl, &w.decl);
                    split(&w.name).is_some_and(|(bn, ix)| bn == base && ix.len() == first.len())
                        && b.derivative == a.derivative.map(|s| s + (j - i) as u32)
                        && w.vtype == v.vtype
                        && w.vr == v.vr + (j - i) as u32
                        && a.causality == b.causality
                        && a.variability == b.variability
                        && w.effective_initial() == v.effective_initial()
                        && a.declared_type == b.declared_type
                        && a.unit == b.unit
                        && a.display_unit == b.display_unit
                        && a.min.is_some() == b.min.is_some()
                        && a.max.is_some() == b.max.is_some()
                        && a.start.is_some() == b.start.is_some()
                };
                let mut end = i + 1;
                while end < vs.len() && same(end) {
                    end += 1;
                }
                let idx: Vec<Vec<usize>> = (i..end)
                    .map(|j| split(&vs[j].name).map(|s| s.1).unwrap_or_default())
                    .collect();
                // The sizes are the largest index in each dimension; the run must be exactly
                // the row-major enumeration of that box.
                let sizes: Vec<usize> = (0..first.len())
                    .map(|k| idx.iter().map(|x| x[k]).max().unwrap_or(0))
                    .collect();
                let whole_base_free = !vs[end..]
                    .iter()
                    .chain(vs[..i].iter())
                    .any(|w| w.name == base || split(&w.name).is_some_and(|(bn, _)| bn == base));
                if indices(&sizes) == idx && whole_base_free {
                    taken = end - i;
                    dims = sizes;
                    name = base.clone();
                }
            }
            vars.push(Var3 {
                vr: vars.len() as u32 + 1,
                name,
                vtype: v.vtype.clone(),
                dims,
                elems: (i..i + taken).collect(),
                base: v.vr,
            });
            i += taken;
        }
        let event_indicators = table
            .event_indicators
            .filter(|&n| n > 0)
            .map(|n| (vars.len() as u32 + 1, n));
        Layout {
            vars,
            event_indicators,
        }
    }

    /// The FMI 3.0 variable whose elements are the continuous states `v` is the derivative
    /// of (its `derivative` attribute), element by element.
    pub fn state_of(&self, table: &Table, v: &Var3) -> Option<&Var3> {
        let s = table.vars[v.elems[0]].decl.derivative?;
        let i = table
            .vars
            .iter()
            .position(|w| w.vtype == VarType::Real && w.vr == s)?;
        let (st, pos) = self.of_element(i)?;
        (pos == 0 && st.len() == v.len()).then_some(st)
    }

    /// The variable of an FMI 3.0 value reference (not `time`).
    pub fn var(&self, vr: u32) -> Option<&Var3> {
        (vr as usize).checked_sub(1).and_then(|i| self.vars.get(i))
    }

    /// The FMI 3.0 variable holding table element `i` (an index into `table.vars`), with the
    /// element's position in it.
    pub fn of_element(&self, i: usize) -> Option<(&Var3, usize)> {
        let k = self
            .vars
            .partition_point(|v| v.elems[0] <= i)
            .checked_sub(1)?;
        let v = &self.vars[k];
        let pos = i - v.elems[0];
        (pos < v.len()).then_some((v, pos))
    }

    /// Whether a variable is an output (for `ModelStructure`).
    pub fn is_output(&self, table: &Table, v: &Var3) -> bool {
        table.vars[v.elems[0]].decl.causality == Causality::Output
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::Decl;

    #[test]
    fn vectors_and_matrices_become_arrays_and_the_rest_stays_scalar() {
        let mut t = Table::new();
        let _ = t.real("k", Decl::parameter().start(1.0).desc("k"));
        let _ = t.real_array::<3>("q", |i| Decl::output().desc(format!("q {i}")));
        let _ = t.real_matrix::<2, 3>("origin", |_, _| Decl::output().desc("o"));
        let _ = t.boolean_array::<2>("hit", |_| Decl::discrete_output().desc("h"));
        // Elements with different causality do not group.
        let _ = t.real("u[1]", Decl::input(0.0).desc("u1"));
        let _ = t.real("u[2]", Decl::output().desc("u2"));
        let l = Layout::new(&t);
        let shown: Vec<String> = l.vars.iter().map(Var3::shown).collect();
        assert_eq!(
            shown,
            ["k", "q[3]", "origin[2,3]", "hit[2]", "u[1]", "u[2]"]
        );
        assert_eq!(l.vars[2].base, 4);
        assert_eq!(l.vars[3].store(), Store::Boolean);
        assert_eq!(l.var(2).map(|v| v.name.as_str()), Some("q"));
        assert_eq!(l.var(0), None);
        assert_eq!(l.var(7), None);
        assert_eq!(l.of_element(5).map(|(v, p)| (v.vr, p)), Some((3, 1)));
        assert_eq!(l.event_indicators, None);
    }

    #[test]
    fn element_derivatives_become_one_array_derivative() {
        let mut t = Table::new();
        let q = t.real_array::<3>("q", |_| Decl::output().desc("q"));
        let qd = t.real_array::<3>("qd", |_| Decl::output().desc("qd"));
        for i in 0..3 {
            t.set_derivative_of(qd.at(i).vr(), q.at(i).vr());
            let _ = t.real(
                format!("der(qd[{}])", i + 1),
                Decl::local().desc("a").derivative_of(qd.at(i).vr()),
            );
        }
        t.model_exchange(4);
        let l = Layout::new(&t);
        let shown: Vec<String> = l.vars.iter().map(Var3::shown).collect();
        assert_eq!(shown, ["q[3]", "qd[3]", "der(qd)[3]"]);
        assert_eq!(l.state_of(&t, &l.vars[2]).map(|v| v.vr), Some(2));
        assert_eq!(l.state_of(&t, &l.vars[1]).map(|v| v.vr), Some(1));
        assert_eq!(l.state_of(&t, &l.vars[0]), None);
        assert_eq!(l.event_indicators, Some((4, 4)));
        // Derivatives of elements out of order do not group.
        let mut t = Table::new();
        let q = t.real_array::<2>("q", |_| Decl::output().desc("q"));
        let _ = t.real(
            "der(q[1])",
            Decl::local().desc("a").derivative_of(q.at(1).vr()),
        );
        let _ = t.real(
            "der(q[2])",
            Decl::local().desc("a").derivative_of(q.at(0).vr()),
        );
        let l = Layout::new(&t);
        assert_eq!(l.vars.len(), 3);
    }
}
