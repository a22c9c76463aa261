//! `rackdrill compare-rigs [--tripping FILE] [--drilling FILE] [--duration S] [--json]
//! [--allow-large] [--rerun MODE]`: the same string, mud and operation on the rack-and-pinion rig and on the
//! drawworks rig, side by side ([`crate::rigs::compare`] for tripping,
//! [`crate::rigs::compare_drilling`] for the WOB loop while drilling; `docs/rigs.md`). Without
//! a file it runs the shipped pair; with one, only that one. `--rerun` logs every run's series
//! under `compare/{operation}/{rig}/`, one plot per compared quantity holding both rigs.

use std::path::PathBuf;

use serde_json::{Map, Value, json};

use super::{CmdResult, table};
use crate::budget::RigComparison;
use crate::results::RunOutput;
use crate::rigs::kind_name;
use crate::scenario::{RigKind, Scenario, shipped as shipped_scenario};

/// Arguments of `compare-rigs`.
#[derive(Debug, Clone, clap::Args)]
pub struct CompareRigsArgs {
    /// Tripping scenario with a `[rig.drawworks]` table
    /// [default, with no --drilling: assets/scenarios/tripping_out_drawworks.toml].
    #[arg(long, value_name = "FILE")]
    pub tripping: Option<PathBuf>,
    /// Drilling scenario with the bit on rock, a `[rig.drawworks]` and a `[wob_control]` table
    /// [default, with no --tripping: assets/scenarios/drilling_start_drawworks.toml].
    #[arg(long, value_name = "FILE")]
    pub drilling: Option<PathBuf>,
    /// Simulated time (s), overriding `simulation.duration`.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Run even when the estimated memory, steps or work passes the run-size bounds
    /// (`docs/scenario.md`, "Run-size guards").
    #[arg(long)]
    pub allow_large: bool,
    /// Both rigs' runs to Rerun, one plot per compared quantity.
    #[command(flatten)]
    pub rerun: super::RerunArgs,
}

/// Series laid out one plot per quantity with both rigs: the tripping runs' hook load and
/// BHA motion, the drilling runs' WOB at the bit, rate of penetration and top force.
#[cfg(feature = "viz")]
const COMPARED: [&str; 6] = [
    "hook_load",
    "bha_velocity",
    "bha_accel",
    "wob_at_bit",
    "rate_of_penetration",
    "top_force",
];

/// Runs both rigs on the chosen operations and prints the rows.
pub fn run(args: &CompareRigsArgs) -> CmdResult {
    let both = args.tripping.is_none() && args.drilling.is_none();
    let pick = |given: &Option<PathBuf>, shipped: &str| match given {
        Some(p) => Some(p.clone()),
        None if both => Some(shipped_scenario(shipped)),
        None => None,
    };
    let mut doc = Map::new();
    let mut runs: Vec<(String, Vec<RunOutput>)> = Vec::new();
    if let Some(path) = pick(&args.tripping, "tripping_out_drawworks.toml") {
        let s = Scenario::load(&path)?;
        let duration = crate::run::duration(args.duration, s.simulation.duration)?;
        guard(
            &s,
            &path,
            duration,
            RigComparison::Tripping,
            args.allow_large,
        )?;
        let rows = crate::rigs::compare(&s, &path, duration)?;
        doc.insert(
            "tripping".into(),
            section(&s, duration, rows.iter().map(|r| r.to_json()).collect()),
        );
        for mut r in rows {
            // The series' labels name the rig (both runs are analytical models).
            r.run.model = format!("{}_tripping", kind_name(r.kind));
            runs.push((format!("tripping/{}", kind_name(r.kind)), vec![r.run]));
        }
    }
    if let Some(path) = pick(&args.drilling, "drilling_start_drawworks.toml") {
        let s = Scenario::load(&path)?;
        let duration = crate::run::duration(args.duration, s.simulation.duration)?;
        guard(
            &s,
            &path,
            duration,
            RigComparison::Drilling,
            args.allow_large,
        )?;
        let rows = crate::rigs::compare_drilling(&s, &path, duration)?;
        doc.insert(
            "drilling".into(),
            section(&s, duration, rows.iter().map(|r| r.to_json()).collect()),
        );
        for r in rows {
            runs.push((
                format!("drilling/{}", kind_name(r.kind)),
                vec![r.run, r.rock_run],
            ));
        }
    }
    observe(&args.rerun, &runs)?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&Value::Object(doc)).expect("JSON serialises")
        );
    } else {
        let headers = [RigKind::RackAndPinion, RigKind::Drawworks].map(kind_name);
        for (operation, sec) in &doc {
            println!(
                "compare-rigs, {operation}: {} ({} s)",
                sec["scenario"].as_str().unwrap_or(""),
                sec["duration"]
            );
            let rows: Vec<&Value> = sec["rigs"].as_array().into_iter().flatten().collect();
            print!("{}", table::columns_table(&headers, &rows));
        }
    }
    Ok(0)
}

/// The run-size guards of one comparison (`crate::budget::guard_compare_rigs`).
fn guard(
    s: &Scenario,
    path: &std::path::Path,
    duration: f64,
    comparison: RigComparison,
    allow_large: bool,
) -> Result<(), crate::error::Error> {
    Ok(crate::budget::guard_compare_rigs(
        s,
        path,
        duration,
        comparison,
        allow_large,
    )?)
}

/// One operation's part of the JSON document.
fn section(s: &Scenario, duration: f64, rigs: Vec<Value>) -> Value {
    json!({"scenario": s.name, "duration": duration, "rigs": rigs})
}

/// Sends every run to the Rerun sink when `--rerun` is given, each under
/// `compare/{operation}/{rig}/` as `run --rerun` logs a run ([`super::log_runs`]), with one plot
/// per compared quantity holding both rigs.
fn observe(
    args: &super::RerunArgs,
    runs: &[(String, Vec<RunOutput>)],
) -> Result<(), crate::error::Error> {
    let (mode, rate) = (args.rerun.as_ref(), args.rerun_rate);
    let sink = super::open_sink(mode)?;
    #[cfg(feature = "viz")]
    if let Some(s) = &sink {
        let cases: Vec<&str> = runs.iter().map(|(c, _)| c.as_str()).collect();
        s.send_compare_blueprint("compare/", &cases, &COMPARED)
            .map_err(super::viz_err)?;
    }
    for (case, outs) in runs {
        super::log_runs(sink.as_ref(), &format!("compare/{case}/"), None, outs, rate)?;
    }
    super::finish_sink(sink, mode)
}
