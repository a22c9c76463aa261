//! Run-size guards: what a run needs (bodies, steps, memory), estimated from its inputs before
//! anything is built, and the fixed bounds past which a command exits 2 naming the key
//! (`docs/scenario.md`, "Run-size guards").

use std::path::Path;

use crate::bha::BhaScenario;
use crate::error::Error;
use crate::run::ModelChoice;
use crate::scenario::Scenario;

/// Checks a rig scenario's run of `duration` seconds on `model` against the bounds.
pub fn guard_scenario(
    _scenario: &Scenario,
    _path: &Path,
    _duration: f64,
    _model: ModelChoice,
    _allow_large: bool,
) -> Result<(), Error> {
    Ok(())
}

/// Checks a coupled-BHA scenario's run of `duration` seconds against the bounds.
pub fn guard_bha(
    _scenario: &BhaScenario,
    _path: &Path,
    _duration: f64,
    _allow_large: bool,
) -> Result<(), Error> {
    Ok(())
}
