//! `rackdrill compare-wells [--vertical FILE] [--horizontal FILE] [--duration S] [--json]
//! [--allow-large] [--rerun MODE]`: the vertical-versus-horizontal comparison of seed 001 section 7.3 (top and
//! bit speed, top torque and torque on bit of both cases), side by side; `--rerun` logs both
//! runs' series as `run --rerun` does for one BHA scenario, under `compare/vertical/` and
//! `compare/horizontal/`.
//!
//! Named for what it compares (two wells, the same BHA and drive), not `compare`, which the
//! analytical-versus-prototype comparison of `run --model both` could equally claim.

use std::path::PathBuf;

use serde_json::{Value, json};

use super::table;
use crate::bha::well_coupling::{WellLoads, resolve};
use crate::bha::{BhaError, BhaModel, BhaScenario, run_model};
use crate::error::Error;
use crate::results::RunOutput;
use crate::scenario::shipped as shipped_scenario;

/// Arguments of `compare-wells`.
#[derive(Debug, Clone, clap::Args)]
pub struct CompareWellsArgs {
    /// Vertical BHA scenario [default: assets/scenarios/vertical_stick_slip.toml].
    #[arg(long, value_name = "FILE")]
    pub vertical: Option<PathBuf>,
    /// Horizontal BHA scenario, with a `[well]` table
    /// [default: assets/scenarios/horizontal_stick_slip.toml].
    #[arg(long, value_name = "FILE")]
    pub horizontal: Option<PathBuf>,
    /// Simulated time of both runs (s), overriding their `simulation.duration` so that both
    /// are compared over the same window; must exceed their `simulation.transient`. The
    /// default, 600 s, is well past the 16 s after which the seed's horizontal model went
    /// unstable (001 §8; docs/bha.md).
    #[arg(long, value_name = "S", default_value_t = 600.0)]
    pub duration: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Run even when the estimated memory, steps or work passes the run-size bounds
    /// (`docs/scenario.md`, "Run-size guards").
    #[arg(long)]
    pub allow_large: bool,
    /// Both runs to Rerun, one plot per compared quantity.
    #[command(flatten)]
    pub rerun: super::RerunArgs,
}

/// The two cases, in the order of `compare`'s arrays.
const CASES: [&str; 2] = ["vertical", "horizontal"];

/// The series of seed 7.3's comparison, laid out one plot per quantity with both cases.
#[cfg(feature = "viz")]
const COMPARED: [&str; 4] = ["top_speed", "bit_speed", "top_torque", "tob"];

/// What the well passes to the BHA (empty for a vertical scenario without `[well]`).
fn well_json(sc: &BhaScenario, well: Option<&WellLoads>) -> Value {
    well.map_or_else(
        || json!({}),
        |w| {
            json!({
                "inclination_at_bit_deg": w.gravity.inclination.to_degrees(),
                "bit_md_m": w.bit_md,
                "hook_load_n": sc.well.as_ref().map(|p| p.hook_load),
                "off_bottom_hook_load_n": w.off_bottom_hook_load,
                "applied_wob_n": w.applied_wob,
                "lateral_weight_n": w.gravity.lateral_weight(),
                "string_friction_on_bit_nm": w.string_friction.bit,
                "string_friction_on_table_nm": w.string_friction.top,
                "surface_torque_soft_string_nm": w.surface_torque,
            })
        },
    )
}

/// One case: its file, scenario (with `--duration`), what its well passes to the BHA, and
/// the model built from them.
struct Case {
    file: PathBuf,
    scenario: BhaScenario,
    well: Option<WellLoads>,
    model: BhaModel,
}

impl Case {
    /// Loads a scenario, applies `--duration`, checks the run-size guards
    /// (`crate::budget::guard_bha`, unless `allow_large`) and builds its model.
    fn build(file: PathBuf, duration: f64, allow_large: bool) -> Result<Self, Error> {
        let mut scenario = BhaScenario::load(&file)?;
        if !(duration.is_finite() && duration > scenario.simulation.transient) {
            return Err(Error::Usage(format!(
                "--duration {duration}: must exceed simulation.transient = {} s of {}",
                scenario.simulation.transient,
                file.display()
            )));
        }
        crate::budget::guard_bha(&scenario, &file, duration, allow_large)?;
        scenario.simulation.duration = duration;
        let well = resolve(&scenario)?;
        let model = BhaModel::from_loads(&scenario, well.as_ref())?;
        Ok(Self {
            file,
            scenario,
            well,
            model,
        })
    }

    /// Runs the case as model `bha {name}` (so that the Rerun legends tell the cases apart)
    /// with the comparison metrics of seed 001 §7.3.
    fn run(&self, name: &str) -> Result<RunOutput, BhaError> {
        let sc = &self.scenario;
        let (run, metrics) = run_model(&self.model, sc)?;
        Ok(RunOutput::new(
            &sc.name,
            &format!("bha {name}"),
            Vec::<(String, f64)>::new(),
            metrics.comparison_set(sc.drive.top_speed),
            run.record,
        ))
    }

    /// `{"scenario", "file", "duration", "well": {...}, "metrics": {NAME: {"value","unit","note"?}}}`.
    fn json(&self, out: &RunOutput) -> Value {
        let sc = &self.scenario;
        json!({
            "scenario": sc.name,
            "file": self.file.display().to_string(),
            "duration": sc.simulation.duration,
            "well": well_json(sc, self.well.as_ref()),
            "metrics": out.to_json()["metrics"].take(),
        })
    }
}

/// Runs both cases (in parallel) and returns
/// `{"cases": {"vertical": CASE, "horizontal": CASE}}` ([`Case::json`]) and both runs
/// (vertical, horizontal), for the Rerun sink.
fn compare(args: &CompareWellsArgs) -> Result<(Value, [RunOutput; 2]), Error> {
    let file = |given: &Option<PathBuf>, shipped: &str| {
        given.clone().unwrap_or_else(|| shipped_scenario(shipped))
    };
    let cases = [
        Case::build(
            file(&args.vertical, "vertical_stick_slip.toml"),
            args.duration,
            args.allow_large,
        )?,
        Case::build(
            file(&args.horizontal, "horizontal_stick_slip.toml"),
            args.duration,
            args.allow_large,
        )?,
    ];
    let (v, h) = rayon::join(|| cases[0].run(CASES[0]), || cases[1].run(CASES[1]));
    let runs = [v?, h?];
    let v = json!({ "cases": {
        "vertical": cases[0].json(&runs[0]),
        "horizontal": cases[1].json(&runs[1]),
    } });
    Ok((v, runs))
}

/// Runs the subcommand: prints the JSON document or the side-by-side table on stdout.
pub fn run(args: &CompareWellsArgs) -> Result<(), Error> {
    let (v, runs) = compare(args)?;
    observe(&args.rerun, &runs)?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&v).expect("JSON serialises")
        );
    } else {
        let cases = &v["cases"];
        print!(
            "{}",
            table::columns_table(&CASES, &[&cases[CASES[0]], &cases[CASES[1]]])
        );
    }
    Ok(())
}

/// Sends both runs to the Rerun sink when `--rerun` is given: each case's series as
/// `run --rerun` logs a BHA run ([`super::log_runs`]) under `compare/{case}/`, with one plot
/// per compared quantity holding both cases.
fn observe(args: &super::RerunArgs, runs: &[RunOutput; 2]) -> Result<(), Error> {
    let (mode, rate) = (args.rerun.as_ref(), args.rerun_rate);
    let sink = super::open_sink(mode)?;
    #[cfg(feature = "viz")]
    if let Some(s) = &sink {
        s.send_compare_blueprint("compare/", &CASES, &COMPARED)
            .map_err(|e| Error::Usage(e.to_string()))?;
    }
    for (case, out) in CASES.iter().zip(runs) {
        super::log_runs(
            sink.as_ref(),
            &format!("compare/{case}/"),
            None,
            std::slice::from_ref(out),
            rate,
        )?;
    }
    super::finish_sink(sink, mode)
}

#[cfg(test)]
mod tests {
    use clap::{Args, Command, FromArgMatches};

    use super::*;

    #[test]
    fn arguments_parse() {
        let cmd = CompareWellsArgs::augment_args(Command::new("compare-wells"));
        cmd.clone().debug_assert();
        let m = cmd
            .try_get_matches_from([
                "compare-wells",
                "--horizontal",
                "h.toml",
                "--duration",
                "30",
                "--json",
            ])
            .unwrap();
        let a = CompareWellsArgs::from_arg_matches(&m).unwrap();
        assert_eq!(
            a.horizontal.as_deref(),
            Some(std::path::Path::new("h.toml"))
        );
        assert_eq!((a.vertical, a.duration, a.json), (None, 30.0, true));
    }
}
