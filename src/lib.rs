//! rackdrill: a multibody reference model of rack-and-pinion drilling rigs and drillstring
//! dynamics.
//!
//! Layout (`docs/architecture.md`): a validated [`scenario::Scenario`] is built once into a
//! model; the model's state is advanced by its stepper and recorded in a
//! [`results::Record`], from which [`results::metrics`] computes the same metrics for every
//! model. [`results::RunOutput`] bundles a run for the sinks: the CLI ([`cli`]) and Rerun
//! ([`viz`]).

// Numerical kernels index several arrays in lockstep (state, stages, matrix rows); index
// loops state that directly, iterator zips of four slices would not.
#![allow(clippy::needless_range_loop)]

pub mod analytical;
pub mod bha;
pub mod budget;
pub mod cli;
pub mod error;
pub mod gear;
pub mod input;
pub mod integrate;
pub mod linalg;
pub mod prototype;
pub mod results;
pub mod rigs;
pub mod run;
pub mod scenario;
pub mod string3d;
pub mod study;
pub mod validation;
pub mod viz;
pub mod well;
