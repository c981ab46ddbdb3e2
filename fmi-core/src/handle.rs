//! Typed handles: what the [`Table`] hands back for each declared variable,
//! and the only way a model reads and writes its values.
//!
//! A handle knows its value store and its extent from its type: [`Real`], [`Integer`],
//! [`Enumeration`], [`Boolean`], [`Str`] for one variable, [`RealArray<N>`] for `name[1]` to
//! `name[N]`, [`RealMatrix<R, C>`] for `name[1,1]` to `name[R,C]` (row-major), and so on.
//! `get` and `set` move values between a handle and [`Values`]; no model code indexes the
//! stores by hand.
//!
//! A handle can only be made by declaring its variable: its fields are private and it has no
//! `Default`, so a model cannot hold a reference that was never assigned (it would silently
//! read value reference 0). A struct of handles declared with [`crate::variables!`] also
//! implements [`Handles`], and the model's description is only built when the handles cover
//! the table exactly: every variable by one handle, no handle twice ([`check`]).
//!
//! ```
//! use fmi_core::{Decl, Table, Values};
//! use fmi_core::handle::{Real, RealArray};
//!
//! let mut t = Table::new();
//! let mass: Real = t.real("mass", Decl::parameter().start(2.0).desc("Mass"));
//! let q: RealArray<3> = t.real_array("q", |i| Decl::output().desc(format!("Angle {i}")));
//! let mut v = Values::from_table(&t);
//! q.set(&mut v, [0.1, 0.2, 0.3]);
//! assert_eq!(mass.get(&v), 2.0);
//! assert_eq!(q.at(2).get(&v), 0.3);
//! assert_eq!(q.vrs(), [1, 2, 3]);
//! ```
//!
//! A handle does not exist without its declaration:
//!
//! ```compile_fail
//! let unassigned: fmi_core::handle::Real = Default::default();
//! ```
//!
//! ```compile_fail
//! let forged = fmi_core::handle::Real(0);
//! ```

use crate::vars::{store_index, Store, Table};
use crate::Values;

/// Where a handle points: `len` consecutive value references from `vr` in one store.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    /// The value store.
    pub store: Store,
    /// The first value reference.
    pub vr: u32,
    /// How many value references.
    pub len: u32,
}

/// Something made of handles, that can say where they point ([`check`] uses it).
pub trait Handles {
    /// `false` for `()`: a model that keeps no handles (test models); its table is not
    /// checked against them.
    const KEEPS_HANDLES: bool = true;
    /// Appends every handle's span, named by `path` (`"q"`, `"joints[3].q_lower"`).
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>);
}

impl Handles for () {
    const KEEPS_HANDLES: bool = false;
    fn spans(&self, _: &str, _: &mut Vec<(String, Span)>) {}
}

impl<H: Handles> Handles for [H] {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        for (i, h) in self.iter().enumerate() {
            h.spans(&format!("{path}[{i}]"), out);
        }
    }
}

impl<H: Handles, const N: usize> Handles for [H; N] {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        self.as_slice().spans(path, out);
    }
}

impl<H: Handles> Handles for Vec<H> {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        self.as_slice().spans(path, out);
    }
}

impl<H: Handles> Handles for Option<H> {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        if let Some(h) = self {
            h.spans(path, out);
        }
    }
}

impl<A: Handles, B: Handles> Handles for (A, B) {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        self.0.spans(&format!("{path}.0"), out);
        self.1.spans(&format!("{path}.1"), out);
    }
}

impl<A: Handles, B: Handles, C: Handles> Handles for (A, B, C) {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        self.0.spans(&format!("{path}.0"), out);
        self.1.spans(&format!("{path}.1"), out);
        self.2.spans(&format!("{path}.2"), out);
    }
}

/// Checks that the handles `h` cover the table `t` exactly: each handle points at declared
/// variables of its store, no value reference is held by two handles, and every declared
/// variable is held by one. `Err` names the first handle or variable that breaks it.
pub fn check<H: Handles>(t: &Table, h: &H) -> Result<(), String> {
    if !H::KEEPS_HANDLES {
        return Ok(());
    }
    let mut spans = Vec::new();
    h.spans("", &mut spans);
    let by_vr = t.index_by_vr();
    let mut held: [Vec<Option<usize>>; 4] = by_vr.clone().map(|v| vec![None; v.len()]);
    for (k, (path, s)) in spans.iter().enumerate() {
        let path = path.trim_start_matches('.');
        let store = store_index(s.store);
        for vr in s.vr..s.vr + s.len {
            let Some(slot) = held[store].get_mut(vr as usize) else {
                return Err(format!(
                    "handle {path}: {} value reference {vr} is not declared",
                    s.store.name()
                ));
            };
            if let Some(other) = *slot {
                return Err(format!(
                    "handles {} and {path} both hold {} variable {}",
                    spans[other].0.trim_start_matches('.'),
                    s.store.name(),
                    t.vars[by_vr[store][vr as usize]].name
                ));
            }
            *slot = Some(k);
        }
    }
    for (store, v) in held.iter().enumerate() {
        if let Some(vr) = v.iter().position(Option::is_none) {
            return Err(format!(
                "variable {} is declared but no handle holds it",
                t.vars[by_vr[store][vr]].name
            ));
        }
    }
    Ok(())
}

macro_rules! scalar_handle {
    ($(#[$m:meta])* $name:ident, $store:ident, $field:ident, $t:ty) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[must_use = "a handle is how the model reads and writes the variable it declared"]
        pub struct $name(u32);

        impl $name {
            pub(crate) fn new(vr: u32) -> Self {
                $name(vr)
            }
            /// The value reference.
            pub fn vr(self) -> u32 {
                self.0
            }
            /// The value in `v`.
            #[inline]
            pub fn get(self, v: &Values) -> $t {
                v.$field[self.0 as usize]
            }
            /// Writes `x` into `v`.
            #[inline]
            pub fn set(self, v: &mut Values, x: $t) {
                v.$field[self.0 as usize] = x;
            }
        }

        impl Handles for $name {
            fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
                out.push((path.to_string(), Span { store: Store::$store, vr: self.0, len: 1 }));
            }
        }
    };
}

scalar_handle!(
    /// A Real variable.
    Real, Real, real, f64
);
scalar_handle!(
    /// An Integer variable.
    Integer, Integer, integer, i32
);
scalar_handle!(
    /// An Enumeration variable (its value is the item's value; Integer store).
    Enumeration, Integer, integer, i32
);
scalar_handle!(
    /// A Boolean variable.
    Boolean, Boolean, boolean, bool
);

/// A String variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[must_use = "a handle is how the model reads and writes the variable it declared"]
pub struct Str(u32);

impl Str {
    pub(crate) fn new(vr: u32) -> Self {
        Str(vr)
    }
    /// The value reference.
    pub fn vr(self) -> u32 {
        self.0
    }
    /// The value in `v`.
    pub fn get(self, v: &Values) -> &str {
        &v.string[self.0 as usize]
    }
    /// Writes `x` into `v`.
    pub fn set(self, v: &mut Values, x: impl Into<String>) {
        v.string[self.0 as usize] = x.into();
    }
}

impl Handles for Str {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        let s = Span {
            store: Store::String,
            vr: self.0,
            len: 1,
        };
        out.push((path.to_string(), s));
    }
}

macro_rules! array_handle {
    ($(#[$m:meta])* $name:ident, $elem:ident, $store:ident, $field:ident, $t:ty) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[must_use = "a handle is how the model reads and writes the variables it declared"]
        pub struct $name<const N: usize>(u32);

        impl<const N: usize> $name<N> {
            pub(crate) fn new(base: u32) -> Self {
                $name(base)
            }
            /// The value reference of element 1 (`name[1]`).
            pub fn vr(self) -> u32 {
                self.0
            }
            /// The value references of `name[1]` to `name[N]`.
            pub fn vrs(self) -> [u32; N] {
                core::array::from_fn(|i| self.0 + i as u32)
            }
            /// Element `i` (0-based: `name[i + 1]`).
            ///
            /// # Panics
            /// If `i >= N` (a bug in the model, not a master's input).
            #[inline]
            pub fn at(self, i: usize) -> $elem {
                assert!(i < N, "{} element {i} of {N}", stringify!($name));
                $elem(self.0 + i as u32)
            }
            /// The values in `v`.
            #[inline]
            pub fn get(self, v: &Values) -> [$t; N] {
                core::array::from_fn(|i| v.$field[self.0 as usize + i])
            }
            /// The values in `v`, as a slice.
            #[inline]
            pub fn slice(self, v: &Values) -> &[$t] {
                &v.$field[self.0 as usize..self.0 as usize + N]
            }
            /// The values in `v`, mutable.
            #[inline]
            pub fn slice_mut(self, v: &mut Values) -> &mut [$t] {
                &mut v.$field[self.0 as usize..self.0 as usize + N]
            }
            /// Writes `x` into `v`.
            #[inline]
            pub fn set(self, v: &mut Values, x: impl Into<[$t; N]>) {
                self.slice_mut(v).copy_from_slice(&x.into());
            }
        }

        impl<const N: usize> Handles for $name<N> {
            fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
                let s = Span { store: Store::$store, vr: self.0, len: N as u32 };
                out.push((path.to_string(), s));
            }
        }
    };
}

array_handle!(
    /// Real variables `name[1]` to `name[N]`.
    RealArray, Real, Real, real, f64
);
array_handle!(
    /// Integer variables `name[1]` to `name[N]`.
    IntegerArray, Integer, Integer, integer, i32
);
array_handle!(
    /// Boolean variables `name[1]` to `name[N]`.
    BooleanArray, Boolean, Boolean, boolean, bool
);

/// Real variables `name[1,1]` to `name[R,C]`, row-major: `name[i,k]` has value reference
/// `vr + (i-1) C + (k-1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[must_use = "a handle is how the model reads and writes the variables it declared"]
pub struct RealMatrix<const R: usize, const C: usize>(u32);

impl<const R: usize, const C: usize> RealMatrix<R, C> {
    pub(crate) fn new(base: u32) -> Self {
        RealMatrix(base)
    }
    /// The value reference of `name[1,1]`.
    pub fn vr(self) -> u32 {
        self.0
    }
    /// Row `i` (0-based: `name[i + 1, 1]` to `name[i + 1, C]`).
    ///
    /// # Panics
    /// If `i >= R` (a bug in the model, not a master's input).
    #[inline]
    pub fn row(self, i: usize) -> RealArray<C> {
        assert!(i < R, "RealMatrix row {i} of {R}");
        RealArray(self.0 + (i * C) as u32)
    }
    /// Element `(i, k)` (0-based: `name[i + 1, k + 1]`).
    ///
    /// # Panics
    /// If `i >= R` or `k >= C`.
    #[inline]
    pub fn at(self, i: usize, k: usize) -> Real {
        self.row(i).at(k)
    }
    /// The rows in `v`.
    #[inline]
    pub fn get(self, v: &Values) -> [[f64; C]; R] {
        core::array::from_fn(|i| self.row(i).get(v))
    }
    /// Writes the rows `x` into `v`.
    #[inline]
    pub fn set(self, v: &mut Values, x: [[f64; C]; R]) {
        for (i, r) in x.into_iter().enumerate() {
            self.row(i).set(v, r);
        }
    }
    /// All `R C` values in `v`, row-major.
    #[inline]
    pub fn slice(self, v: &Values) -> &[f64] {
        &v.real[self.0 as usize..self.0 as usize + R * C]
    }
}

impl<const R: usize, const C: usize> Handles for RealMatrix<R, C> {
    fn spans(&self, path: &str, out: &mut Vec<(String, Span)>) {
        let s = Span {
            store: Store::Real,
            vr: self.0,
            len: (R * C) as u32,
        };
        out.push((path.to_string(), s));
    }
}

/// Declares a struct of handles and the function that declares its variables, each variable
/// once: `field: Type = declaration`. The declarations run in the order written (value
/// references follow it), after the statements of the function's body, which may define
/// helpers; a later declaration may use an earlier field by name (`derivative_of(x.vr())`).
/// The struct implements [`Handles`] (for [`check`]); a field may itself be such a struct,
/// an array, a `Vec` or an `Option` of handles.
///
/// ```
/// use fmi_core::handle::{Real, RealArray};
/// use fmi_core::{Decl, Table};
///
/// fmi_core::variables! {
///     /// The variables of a point mass.
///     #[derive(Clone, Copy, Debug)]
///     pub struct Vars;
///     /// Declares them.
///     pub fn declare(t) {
///         let len = || Decl::output().typ("Length");
///     } {
///         /// Mass.
///         mass: Real = t.real("mass", Decl::parameter().start(1.0).desc("Mass")),
///         /// Position.
///         x: RealArray<3> = t.real_array("x", |i| len().desc(format!("Position {i}"))),
///     }
/// }
///
/// let mut t = Table::new();
/// let v = Vars::declare(&mut t);
/// assert_eq!((v.mass.vr(), v.x.vrs()), (0, [1, 2, 3]));
/// fmi_core::handle::check(&t, &v).unwrap();
/// ```
#[macro_export]
macro_rules! variables {
    (
        $(#[$sm:meta])*
        $vis:vis struct $name:ident;
        $(#[$fm:meta])*
        $fvis:vis fn $declare:ident($t:ident $(, $arg:ident : $argty:ty)*) { $($body:tt)* }
        {
            $(
                $(#[$m:meta])*
                $field:ident : $ty:ty = $init:expr
            ),* $(,)?
        }
    ) => {
        $(#[$sm])*
        $vis struct $name {
            $(
                $(#[$m])*
                pub $field: $ty,
            )*
        }

        impl $name {
            $(#[$fm])*
            #[allow(clippy::redundant_closure_call, unused_variables)]
            $fvis fn $declare($t: &mut $crate::Table $(, $arg: $argty)*) -> Self {
                $($body)*
                $( let $field: $ty = $init; )*
                Self { $($field),* }
            }
        }

        impl $crate::handle::Handles for $name {
            fn spans(
                &self,
                path: &str,
                out: &mut ::std::vec::Vec<(::std::string::String, $crate::handle::Span)>,
            ) {
                $( $crate::handle::Handles::spans(
                    &self.$field,
                    &::std::format!("{path}.{}", ::core::stringify!($field)),
                    out,
                ); )*
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Decl;

    crate::variables! {
        #[derive(Clone, Debug)]
        struct Both;
        fn declare(t) {} {
            a: Real = t.real("a", Decl::output().desc("a")),
            b: RealMatrix<2, 3> = t.real_matrix("b", |i, k| Decl::output().desc(format!("b{i}{k}"))),
            on: BooleanArray<2> = t.boolean_array("on", |i| Decl::discrete_output().desc(format!("on{i}"))),
            label: Str = t.string("label", Decl::parameter().start("x").desc("label")),
        }
    }

    #[test]
    fn handles_cover_their_table_and_address_row_major() {
        let mut t = Table::new();
        let h = Both::declare(&mut t);
        check(&t, &h).unwrap();
        assert_eq!(h.b.at(1, 2).vr(), 1 + 3 + 2);
        assert_eq!(t.vars[h.b.at(1, 2).vr() as usize].name, "b[2,3]");
        let mut v = Values::from_table(&t);
        h.b.set(&mut v, [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert_eq!(h.b.row(1).get(&v), [4.0, 5.0, 6.0]);
        assert_eq!(h.b.slice(&v), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        h.on.at(1).set(&mut v, true);
        assert_eq!(h.on.get(&v), [false, true]);
        assert_eq!(h.label.get(&v), "x");
    }

    #[test]
    fn a_variable_without_a_handle_fails_the_check() {
        let mut t = Table::new();
        let h = Both::declare(&mut t);
        let _ = t.real("stray", Decl::output().desc("kept by no handle"));
        let e = check(&t, &h).unwrap_err();
        assert!(e.contains("stray") && e.contains("no handle"), "{e}");
    }

    #[test]
    fn two_handles_on_one_variable_fail_the_check() {
        let mut t = Table::new();
        let h = Both::declare(&mut t);
        let twice = (h.clone(), Real::new(h.b.at(0, 1).vr()));
        let e = check(&t, &twice).unwrap_err();
        assert!(
            e.contains("1") && e.contains("b[1,2]") && e.contains("both"),
            "{e}"
        );
    }

    #[test]
    fn a_handle_past_the_table_fails_the_check() {
        let mut t = Table::new();
        let h = Both::declare(&mut t);
        let past = (h, RealArray::<2>::new(7));
        let e = check(&t, &past).unwrap_err();
        assert!(e.contains("reference 7 is not declared"), "{e}");
    }

    #[test]
    fn a_model_without_handles_is_not_checked() {
        let mut t = Table::new();
        let _ = t.real("x", Decl::output().desc("x"));
        check(&t, &()).unwrap();
    }
}
