//! The virtual prototype (issue 3): the rig and the discretised drillstring as rapier3d-f64
//! rigid bodies loaded from URDF, with fluid, pipe compliance and motors as force elements.
//! It plays the role ADAMS plays in 000, "Virtual Prototyping and Model Validation".
//!
//! - [`lumped_chain`]: the fundamental mode of a fixed-free lumped chain (the reference).
//! - [`model`]: URDF + parameters -> rapier world and force elements.
//! - [`scenario_run`]: a [`crate::scenario::Scenario`] -> parameters, [`build`], [`run`].
//! - [`step`]: substeps with the force elements and the drive, the record.
//! - [`torsion`]: the string's torsional degrees of freedom and `GJ/dl` elements.
//! - [`urdf_gen`]: rig and drillstring parameters -> URDF.
//! - [`urdf_loader`]: URDF text -> validated kinematic tree -> rapier bodies and joints.

pub mod error;
pub mod gear_drive;
pub mod lumped_chain;
pub mod model;
pub mod scenario_run;
pub mod step;
pub mod torsion;
pub mod urdf_gen;
pub mod urdf_loader;

pub use error::{PrototypeError, UrdfError, UrdfErrorKind};
pub use scenario_run::{Fidelity, build, run};
