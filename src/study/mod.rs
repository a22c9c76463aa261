//! Design studies: one scenario file run at many points, each point a value for each of a
//! set of dotted scenario keys, for any scenario (a rig scenario of 000 on the analytical
//! model or the prototype at any fidelity, a coupled-BHA scenario of 001) (`rackdrill
//! sweep`, the Python package's `sweep`; `docs/scale-out.md`).
//!
//! A point is run by editing the scenario's TOML ([`Design::apply`]) and handing the text to
//! [`crate::run::run_text`], the entry point of `rackdrill run`: the point's run is exactly the
//! run of a scenario file with those values, checked by the same validation and the same
//! run-size guards. A point whose run fails is a row with its diagnostic; the study goes on.
//!
//! ```
//! use std::path::Path;
//! use rackdrill::run::RunOptions;
//! use rackdrill::study::{AxisSpec, Design, Study, load_base};
//!
//! let path = Path::new("assets/scenarios/tripping_out.toml");
//! let base = load_base(path).unwrap();
//! let axes = [("operation.hoisting_speed".to_owned(), AxisSpec::parse("0.3:0.5:2").unwrap())];
//! let design = Design::grid(&base, path, &axes).unwrap();
//! let opts = RunOptions { duration: Some(5.0), ..RunOptions::default() };
//! let study = Study::new(path, base, design, opts, Some(vec!["bha_peak_accel".into()])).unwrap();
//! let rows = study.run(&[0, 1], |_| {});
//! let peak = |r: &rackdrill::study::Row| r.outcome.as_ref().unwrap()[0].value.unwrap();
//! // The same ramp time to a faster hoist: a larger acceleration (000 §2.2).
//! assert!(peak(&rows[1]) > peak(&rows[0]));
//! ```

pub mod design;
mod shard;
pub mod sheet;

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use toml::Table;

pub use design::{Axis, AxisSpec, Design};
pub use shard::Shard;
pub use sheet::{Sheet, SheetFile};

use crate::error::Error;
use crate::input::{InputError, read_text};
use crate::run::{FileRun, RunOptions, is_bha, run_text};

/// One metric of a point's run.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// Metric name; `MODEL.NAME` when the study runs both models (`--model both`).
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Value, `None` when the run has none (as `rackdrill run --json`'s `null`).
    pub value: Option<f64>,
}

/// A finished point: its index in the design and its metrics, or the diagnostic of its run.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Index of the point in the design.
    pub point: usize,
    /// The chosen metrics in report order, or why the run failed.
    pub outcome: Result<Vec<Cell>, String>,
}

/// The scenario file's TOML as a table, the base every point edits.
pub fn load_base(path: &Path) -> Result<Table, Error> {
    let text = read_text(path)?;
    Ok(crate::input::parse_toml::<Table>(&text, path)?)
}

/// A study: the scenario, its points and how each is run.
#[derive(Debug, Clone)]
pub struct Study {
    /// The scenario file (named in errors; the files it names are found as for `run`).
    pub scenario: PathBuf,
    base: Table,
    /// The points.
    pub design: Design,
    /// Model, fidelity, coupling, duration and guards of every point's run.
    pub opts: RunOptions,
    /// The metrics to keep, in this order (`None`: every metric of the run).
    pub metrics: Option<Vec<String>>,
}

impl Study {
    /// A study of `design` over the scenario `base` read from `scenario` ([`load_base`]).
    /// The base must be a valid scenario ([`crate::run::check_text`]): an error no point can
    /// escape stops the study before its first point. A coupled-BHA scenario with a `[well]`
    /// table derives `axial.applied_wob` from the hook load, so a design that sets it is
    /// rejected.
    pub fn new(
        scenario: &Path,
        base: Table,
        design: Design,
        opts: RunOptions,
        metrics: Option<Vec<String>>,
    ) -> Result<Self, Error> {
        if is_bha(&base)
            && base.contains_key("well")
            && design.keys.iter().any(|k| k == "axial.applied_wob")
        {
            return Err(InputError::invalid(
                scenario,
                "well",
                "the study sets axial.applied_wob, which the [well] table derives from well.hook_load",
            )
            .into());
        }
        if let Some(m) = &metrics
            && (m.is_empty() || m.iter().any(String::is_empty))
        {
            return Err(Error::Usage(
                "--metrics needs metric names, e.g. hook_load_max".into(),
            ));
        }
        let text = toml::to_string(&base)
            .map_err(|e| Error::Usage(format!("{}: {e}", scenario.display())))?;
        crate::run::check_text(&text, scenario)?;
        Ok(Self {
            scenario: scenario.to_owned(),
            base,
            design,
            opts,
            metrics,
        })
    }

    /// The scenario's TOML every point edits.
    pub fn base(&self) -> &Table {
        &self.base
    }

    /// Whether the scenario is a coupled-BHA scenario (`model = "bha"`).
    pub fn is_bha(&self) -> bool {
        is_bha(&self.base)
    }

    /// The runs of point `i`, as `rackdrill run` would give them for the edited file.
    pub fn run_file(&self, i: usize) -> Result<FileRun, Error> {
        let text = toml::to_string(&self.design.apply(&self.base, i))
            .map_err(|e| Error::Usage(format!("point {i}: the edited scenario: {e}")))?;
        run_text(&text, &self.scenario, &self.opts)
    }

    /// Runs point `i` into its row.
    pub fn run_point(&self, i: usize) -> Row {
        let outcome = self
            .run_file(i)
            .map_err(|e| e.to_string())
            .and_then(|done| self.cells(&done));
        Row { point: i, outcome }
    }

    /// The chosen metrics of a point's runs.
    fn cells(&self, done: &FileRun) -> Result<Vec<Cell>, String> {
        let outputs = done.runs.outputs();
        let prefix = outputs.len() > 1;
        let all: Vec<Cell> = outputs
            .iter()
            .flat_map(|out| {
                out.metrics.iter().map(move |(name, m)| Cell {
                    name: if prefix {
                        format!("{}.{name}", out.model)
                    } else {
                        (*name).to_owned()
                    },
                    unit: m.unit.to_owned(),
                    value: m.value,
                })
            })
            .collect();
        let Some(wanted) = &self.metrics else {
            return Ok(all);
        };
        wanted
            .iter()
            .map(|w| {
                all.iter().find(|c| &c.name == w).cloned().ok_or_else(|| {
                    let names: Vec<&str> = all.iter().map(|c| c.name.as_str()).collect();
                    format!(
                        "--metrics: the run has no metric `{w}`; it has {}",
                        names.join(", ")
                    )
                })
            })
            .collect()
    }

    /// Runs the points `todo` on rayon's pool (the calling thread's pool: a caller that wants
    /// one thread installs a pool of one), calling `on_row` as each finishes (from the worker
    /// threads, in completion order); the rows in `todo`'s order.
    pub fn run<F>(&self, todo: &[usize], on_row: F) -> Vec<Row>
    where
        F: Fn(&Row) + Sync,
    {
        todo.par_iter()
            .map(|&i| {
                let row = self.run_point(i);
                on_row(&row);
                row
            })
            .collect()
    }
}
