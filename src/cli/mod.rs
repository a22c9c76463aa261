//! Command-line interface (clap). Exit codes: 0 success, 1 run failure, 2 bad input.

pub mod compare_rigs;
pub mod compare_wells;
mod run;
pub mod sweep;
mod table;
pub mod torque_drag;
mod urdf;
mod validate;

use clap::{Parser, Subcommand};

use crate::error::Error;

/// rackdrill: rack-and-pinion rig and drillstring dynamics, analytical models and virtual prototype.
#[derive(Debug, Parser)]
#[command(name = "rackdrill", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one scenario with a model and print its parameters and metrics.
    Run(run::RunArgs),
    /// Run the validation cases and print the agreement table (exit 1 if a row fails).
    Validate(validate::ValidateArgs),
    /// A design study: any scenario over any of its keys, on any model (CSV, resumable).
    Sweep(sweep::SweepArgs),
    /// Vertical versus horizontal BHA: both cases' stick-slip metrics side by side (001, 7.3).
    CompareWells(compare_wells::CompareWellsArgs),
    /// Rack-and-pinion versus drawworks rig: the same tripping run on both, side by side.
    CompareRigs(compare_rigs::CompareRigsArgs),
    /// Soft-string torque and drag along a surveyed well (001, 5.2).
    TorqueDrag(torque_drag::TorqueDragArgs),
    /// Print the scenario's rig and discretised drillstring as URDF.
    Urdf(urdf::UrdfArgs),
}

/// Parses the command line, runs the command, and returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run::run(args),
        Command::Validate(args) => validate::run(args),
        Command::Sweep(args) => sweep::run_sweep(args).map(|_| 0),
        Command::CompareWells(args) => compare_wells::run(args).map(|()| 0),
        Command::CompareRigs(args) => compare_rigs::run(args),
        Command::TorqueDrag(args) => torque_drag::run(args).map(|()| 0),
        Command::Urdf(args) => urdf::run(args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("rackdrill: error: {e}");
            e.exit_code()
        }
    }
}

/// Result of a command: its exit code on success.
pub type CmdResult = Result<i32, Error>;

/// A progress bar on stderr (hidden when stderr is not a terminal): items done of all, the time
/// so far and indicatif's estimate of the time left (its rate over the recent items).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} {msg} ({elapsed}, about {eta} left)",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.set_prefix(what.to_owned());
    bar
}

/// The choices of a scenario's run, shared by `run` and `sweep` (every point of a study is
/// such a run): model, fidelity, coupling, duration and the run-size guards.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ModelArgs {
    /// Model to run (a BHA scenario runs the coupled BHA model).
    #[arg(long, value_enum, default_value_t = crate::run::ModelChoice::Analytical)]
    pub model: crate::run::ModelChoice,
    /// Prototype fidelity.
    #[arg(long, value_enum, default_value_t = crate::run::FidelityChoice::Ideal)]
    pub fidelity: crate::run::FidelityChoice,
    /// Pinion-rack coupling replacing the scenario's `gear.coupling` (needs a `[gear]` table).
    #[arg(long, value_enum)]
    pub coupling: Option<crate::scenario::GearCoupling>,
    /// Simulated time (s), overriding `simulation.duration` (of every point of a sweep).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Run even when the estimated memory, steps or work passes the run-size bounds
    /// (`docs/scenario.md`, "Run-size guards").
    #[arg(long)]
    pub allow_large: bool,
}

impl ModelArgs {
    /// The library's options of these choices.
    pub fn options(&self) -> crate::run::RunOptions {
        crate::run::RunOptions {
            model: self.model,
            fidelity: self.fidelity,
            coupling: self.coupling,
            duration: self.duration,
            allow_large: self.allow_large,
        }
    }
}

/// `--rerun MODE` and `--rerun-rate HZ`, shared by the commands that log time series.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct RerunArgs {
    /// Stream to Rerun: spawn, connect[=URL] or save=FILE.rrd.
    #[arg(long)]
    pub rerun: Option<crate::viz::RerunMode>,
    /// Log at most HZ samples per second of simulated time to Rerun (default: every output
    /// sample); the metrics and the CSV keep every sample.
    #[arg(long, value_name = "HZ", requires = "rerun", value_parser = positive_rate)]
    pub rerun_rate: Option<f64>,
}

fn positive_rate(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 && v.is_finite() => Ok(v),
        _ => Err(format!(
            "`{s}`: expected a positive number of samples per second"
        )),
    }
}

#[cfg(feature = "viz")]
type Sink = crate::viz::RerunSink;
#[cfg(not(feature = "viz"))]
type Sink = ();

/// Opens the Rerun sink for `--rerun MODE`, if given; each command sends its own layout.
/// Without the `viz` feature, `--rerun` is a usage error (exit code 2).
pub fn open_sink(mode: Option<&crate::viz::RerunMode>) -> Result<Option<Sink>, Error> {
    let Some(mode) = mode else { return Ok(None) };
    #[cfg(feature = "viz")]
    {
        let sink = crate::viz::RerunSink::open(mode).map_err(|e| Error::Usage(e.to_string()))?;
        Ok(Some(sink))
    }
    #[cfg(not(feature = "viz"))]
    {
        Err(Error::Usage(format!(
            "--rerun {mode:?}: this binary was built without the `viz` feature"
        )))
    }
}

/// A sink error as the CLI reports it.
#[cfg(feature = "viz")]
pub fn viz_err(e: crate::viz::VizError) -> Error {
    Error::Usage(e.to_string())
}

/// The channels `(name, unit)` of `runs`, each once, in order of first appearance.
pub fn channel_specs(runs: &[crate::results::RunOutput]) -> Vec<(&str, &str)> {
    let mut specs: Vec<(&str, &str)> = Vec::new();
    for c in runs.iter().flat_map(|r| &r.record.channels) {
        if !specs.iter().any(|(n, _)| *n == c.name) {
            specs.push((c.name.as_str(), c.unit.as_str()));
        }
    }
    specs
}

/// The rig's view in a layout, when [`log_runs`] drew the rig.
#[cfg(feature = "viz")]
pub type WorldView = crate::viz::RigView;
/// Nothing is drawn without the `viz` feature.
#[cfg(not(feature = "viz"))]
pub type WorldView = ();

/// Logs runs under `prefix` (series, events, and the rig in 3D from its URDF when `scenario`
/// is given), the series and the rig decimated to `rate` (Hz) when given.
pub fn log_runs(
    sink: Option<&Sink>,
    prefix: &str,
    scenario: Option<&crate::scenario::Scenario>,
    runs: &[crate::results::RunOutput],
    rate: Option<f64>,
) -> Result<Option<WorldView>, Error> {
    #[cfg(feature = "viz")]
    if let Some(sink) = sink {
        use std::borrow::Cow;
        let logged = |out| match rate {
            Some(hz) => Cow::Owned(crate::viz::rate::decimate(out, hz)),
            None => Cow::Borrowed(out),
        };
        for out in runs {
            sink.log_series(prefix, &logged(out)).map_err(viz_err)?;
            // Events come from the full record: decimation must not move or drop them.
            for e in crate::viz::events::events(out) {
                sink.log_event(prefix, e.time, e.level, &e.text)
                    .map_err(viz_err)?;
            }
        }
        // The 3D rig follows the prototype's run where there is one (it has the positions).
        let world = runs
            .iter()
            .find(|r| r.model == "prototype")
            .or(runs.first());
        // A record without the rig's channels (a BHA run) has no rig to draw, and a drawworks
        // rig has no URDF: its runs are plotted, not drawn on the rack-and-pinion rig
        // (`docs/viewer.md`, "The rig from its URDF").
        if let (Some(s), Some(run)) = (scenario, world)
            && run.record.get("top_drive_position").is_some()
            && s.rig.kind == crate::scenario::RigKind::RackAndPinion
        {
            // The rig's URDF as the prototype builds it (the generated rig, or `rig.urdf`).
            let rig = crate::prototype::scenario_run::params(
                s,
                crate::prototype::Fidelity::VERIFICATION,
            )?
            .rig;
            let drawing = crate::prototype::urdf_gen::rig_drawing(&rig)?;
            return sink
                .log_world(prefix, s, &drawing, &logged(run), 30)
                .map_err(viz_err);
        }
    }
    #[cfg(not(feature = "viz"))]
    let _ = (sink, prefix, scenario, runs, rate);
    Ok(None)
}

/// Flushes the sink and, for `save=FILE`, tells how to open it.
pub fn finish_sink(sink: Option<Sink>, mode: Option<&crate::viz::RerunMode>) -> Result<(), Error> {
    #[cfg(feature = "viz")]
    if let Some(sink) = sink {
        sink.finish().map_err(viz_err)?;
        if let Some(crate::viz::RerunMode::Save(path)) = mode {
            eprintln!(
                "saved {}; open it with: rerun {}",
                path.display(),
                path.display()
            );
        }
    }
    #[cfg(not(feature = "viz"))]
    let _ = (sink, mode);
    Ok(())
}
