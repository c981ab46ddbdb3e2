//! # fmi_core: the version-neutral core of the FMI export layer
//!
//! What is no one standard's: a model implements the safe [`Model`] trait (and
//! [`ModelExchange`] for Model Exchange), declares its variables once in a [`Table`] and
//! computes; the one [`Instance`] implements the FMI semantics in safe Rust (the state
//! machine of [`state`], argument and range checks, initialization, stepping, FMU states)
//! for both faces, the `fmi2` crate (FMI 2.0) and the `fmi3` crate (FMI 3.0), which are
//! siblings over this crate and do not depend on each other. A face supplies its words (the
//! C names of its functions, the names of its states and status codes: [`face::Face`]), its
//! C entry points, its `modelDescription.xml` writer and its test harness.
//!
//! Beside the instance: [`meta::Meta`] (what all instances of a model share: the table, the
//! value references [`Model::declare`] returned, the start values, the face's XML),
//! [`logger`] (the one path of every message to the master), [`snapshot`] (the FMU-state
//! format), [`params`], [`parameter_set`] and [`resources`] (the parameter file: its
//! meaning, and reading it from the resource location, [`uri`]), [`units`], [`registry`]
//! (the live instances a face's C side hands out), [`shared`] (the pointer checks and panic
//! handling both faces' C sides use), [`golden`] (golden runs), [`rng`] (the test RNG),
//! [`doc`] (the documentation page) and [`xml`] (what both XML writers share).
//!
//! With the two faces this is one of the FMI crates, the only crates with `unsafe` code:
//! here [`shared`] (building slices from the master's pointers) and [`registry`].
#![deny(missing_docs)]

pub mod doc;
pub mod exchange;
pub mod face;
pub mod golden;
pub mod handle;
pub mod instance;
pub mod logger;
pub mod meta;
pub mod model;
pub mod parameter_set;
pub mod params;
pub mod registry;
pub mod resources;
pub mod rng;
pub mod shared;
pub mod snapshot;
pub mod state;
pub mod units;
pub mod uri;
pub mod vars;
pub mod xml;

pub use exchange::{EventUpdate, ModelExchange};
pub use face::Face;
pub use instance::Instance;
pub use logger::{Logger, NullSink, Sink, Status, VecSink};
pub use meta::Meta;
pub use model::{
    Category, CollectCtx, Ctx, DocRun, Jacobian, Model, ModelInfo, StateReader, StateWriter,
    StepEnd, StepError, Values,
};
pub use parameter_set::ParameterSet;
pub use vars::{Causality, Decl, Initial, StartValue, Store, Table, VarType, Variability};
