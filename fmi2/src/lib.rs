//! # fmi2: the FMI 2.0 Co-Simulation export layer
//!
//! A model implements the safe [`Model`] trait: it declares its variables once in a
//! [`Table`] and computes; this crate derives everything else from that table:
//! the C entry points (one macro, [`export_fmi2!`]), `modelDescription.xml`
//! ([`xml::model_description`]), and the documentation page ([`doc::documentation`]).
//!
//! This is the project's only crate with `unsafe` code: every raw pointer a master hands
//! in is checked and turned into a slice in one place ([`ffi`]).
#![deny(missing_docs)]

pub mod model;
pub mod params;
pub mod units;
pub mod vars;

pub use model::{
    Category, CollectCtx, Ctx, Model, ModelInfo, StateReader, StateWriter, StepError, Values,
};
pub use vars::{Causality, Decl, Initial, StartValue, Store, Table, VarType, Variability};
