//! `rackdrill run [SCENARIO] [--model analytical|prototype|both] [--fidelity F] [--coupling C]
//! [--duration S] [--csv FILE] [--json] [--allow-large] [--rerun MODE]`.

use std::path::PathBuf;

use clap::Args;

use super::CmdResult;
use crate::error::Error;
use crate::results::RunOutput;
use crate::run::{FileRun, run_file};
use crate::scenario::Scenario;
use crate::scenario::shipped as shipped_scenario;

/// Arguments of `run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario TOML file [default: assets/scenarios/tripping_out.toml].
    scenario: Option<PathBuf>,
    #[command(flatten)]
    choices: super::ModelArgs,
    /// Write the time series to this CSV file.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    rerun: super::RerunArgs,
}

/// Runs the scenario file ([`run_file`]), writes `--csv` (the prototype's series with
/// `--model both`), sends `--rerun`, and prints the JSON document or the tables.
pub fn run(args: &RunArgs) -> CmdResult {
    let path = args
        .scenario
        .clone()
        .unwrap_or_else(|| shipped_scenario("tripping_out.toml"));
    let opts = args.choices.options();
    let FileRun { scenario, runs } = run_file(&path, &opts)?;
    let outputs = runs.outputs();
    if let (Some(csv), Some(last)) = (&args.csv, outputs.last()) {
        write_csv(last, csv)?;
    }
    observe(args, scenario.as_ref(), outputs)?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&runs.to_json()).expect("JSON serialises")
        );
    } else {
        for out in outputs {
            print!("{}", out.table());
        }
    }
    Ok(0)
}

/// Sends the runs to the Rerun sink when `--rerun` is given (with the rig in 3D for a rig
/// scenario), with the run layout of its channels (`crate::viz::layout::run_tabs`).
fn observe(
    args: &RunArgs,
    scenario: Option<&Scenario>,
    runs: &[crate::results::RunOutput],
) -> Result<(), Error> {
    let mode = args.rerun.rerun.as_ref();
    let sink = super::open_sink(mode)?;
    let world = super::log_runs(sink.as_ref(), "", scenario, runs, args.rerun.rerun_rate)?;
    #[cfg(feature = "viz")]
    if let Some(s) = &sink {
        let tabs = crate::viz::layout::run_tabs(&super::channel_specs(runs));
        s.send_run_blueprint("", &tabs, world)
            .map_err(super::viz_err)?;
    }
    #[cfg(not(feature = "viz"))]
    let _ = world;
    super::finish_sink(sink, mode)
}

fn write_csv(out: &RunOutput, path: &std::path::Path) -> Result<(), Error> {
    out.write_csv(path).map_err(|source| Error::Output {
        path: path.to_owned(),
        source,
    })
}
