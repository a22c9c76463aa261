//! `rackdrill sweep`: a design study of any scenario over any of its keys (`crate::study`,
//! `docs/scale-out.md`): a grid (`--set KEY=MIN:MAX:N`, `--set KEY=A,B`) or a table of points
//! (`--points FILE.csv`), on any model, each finished point written to the CSV as it
//! completes, resumable, shardable. On a coupled-BHA scenario, `--speeds` and `--wobs` are the
//! stick-slip map's spellings of `--set axial.applied_wob=...` and `--set drive.top_speed=...`.

use std::path::PathBuf;
use std::sync::Mutex;

use serde_json::json;

use crate::bha::params::ControlKind;
use crate::bha::sweep::StickFree;
use crate::error::Error;
use crate::study::{AxisSpec, Design, Shard, Sheet, SheetFile, Study, load_base};

/// The stick-slip map's keys and default ranges on a coupled-BHA scenario, for `--wobs` and
/// `--speeds` not given when there is no `--set` (the seed's Figure 16 ranges, `docs/bha.md`):
/// WOB in N, then set top speed in rad/s.
const BHA_MAP: [(&str, &str); 2] = [
    ("axial.applied_wob", "50000:150000:5"),
    ("drive.top_speed", "4:30:14"),
];

/// `rackdrill sweep`: a design study over scenario keys.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct SweepArgs {
    /// Scenario file (TOML): a rig scenario or a coupled-BHA scenario.
    pub scenario: PathBuf,
    /// A key and its values: `KEY=MIN:MAX:N` (N evenly spaced values) or `KEY=A,B,C`; KEY is
    /// a dotted scenario key (`rig.engaged_motors`); integer keys stay integers. Repeat for a
    /// grid: the first key outermost.
    #[arg(long = "set", value_name = "KEY=SPEC")]
    pub set: Vec<String>,
    /// A table of points instead of a grid: a CSV with one dotted key per column and one
    /// point per row (a design of experiments).
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["set", "speeds", "wobs"])]
    pub points: Option<PathBuf>,
    /// BHA map: set top speeds in rad/s as `MIN:MAX:N`, `--set drive.top_speed=MIN:MAX:N`
    /// [default without --set: 4:30:14].
    #[arg(long)]
    pub speeds: Option<String>,
    /// BHA map: applied WOB in N as `MIN:MAX:N`, `--set axial.applied_wob=MIN:MAX:N`
    /// [default without --set: 50000:150000:5].
    #[arg(long)]
    pub wobs: Option<String>,
    /// Model, fidelity, coupling, duration and guards of every point's run.
    #[command(flatten)]
    pub run: super::ModelArgs,
    /// The metrics to keep, comma-separated, in that order [default: every metric of the run].
    #[arg(long, value_name = "a,b,...", value_delimiter = ',')]
    pub metrics: Option<Vec<String>>,
    /// Output CSV file, one row per point, written as each point finishes.
    #[arg(long, default_value = "sweep.csv")]
    pub out: PathBuf,
    /// Resume the study in this CSV: its finished points are kept, the others run (a torn
    /// last line is dropped and redone); the rows go on being written to it.
    #[arg(long, value_name = "FILE.csv")]
    pub resume: Option<PathBuf>,
    /// Run only shard K of N (1 <= K <= N): the points whose index i has i mod N = K - 1.
    /// Joining the N files: docs/scale-out.md.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// BHA scenario: the top-drive controller, replacing `drive.control` (stiff, pi,
    /// impedance; docs/control.md); the scenario must hold the controller's table.
    #[arg(long, value_name = "stiff|pi|impedance")]
    pub control: Option<ControlKind>,
    /// Print the study (keys, metric columns, every row, the summary) as JSON.
    #[arg(long)]
    pub json: bool,
    /// Each metric over the first two keys as an image, and the time series of one point.
    #[command(flatten)]
    pub rerun: SweepRerunArgs,
}

/// `sweep`'s Rerun flags.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct SweepRerunArgs {
    #[command(flatten)]
    pub sink: super::RerunArgs,
    /// The point whose run `--rerun` logs, as the values of the first two keys `A,B` (the
    /// nearest grid point) [default: the point with the largest value of the first metric].
    #[arg(long, value_name = "A,B", requires = "rerun")]
    pub rerun_point: Option<String>,
}

/// The study `args` describe: the scenario (with `--control`), the design, the run options.
pub fn study(args: &SweepArgs) -> Result<Study, Error> {
    let path = &args.scenario;
    let mut base = load_base(path)?;
    let bha = crate::run::is_bha(&base);
    if let Some(c) = args.control {
        if !bha {
            return Err(Error::Usage(
                "--control is the coupled BHA model's top-drive controller; on a rig scenario use --set".into(),
            ));
        }
        crate::study::design::set(
            &mut base,
            "drive.control",
            toml::Value::String(c.name().into()),
        );
    }
    let design = match &args.points {
        Some(table) => Design::from_csv(&base, path, table)?,
        None => Design::grid(&base, path, &axes(args, bha)?)?,
    };
    Study::new(path, base, design, args.run.options(), args.metrics.clone())
}

/// The grid's axes: `--wobs` and `--speeds` (WOB outer, as the stick-slip map), then every
/// `--set`; on a BHA scenario given none of them, the map's default grid.
fn axes(args: &SweepArgs, bha: bool) -> Result<Vec<(String, AxisSpec)>, Error> {
    let mut axes = Vec::new();
    // A BHA map given no --set takes the default range of the flag it is not given.
    let map = bha && args.set.is_empty();
    for ((key, default), (flag, given)) in BHA_MAP
        .into_iter()
        .zip([("wobs", &args.wobs), ("speeds", &args.speeds)])
    {
        if let Some(spec) = given.as_deref().or(map.then_some(default)) {
            if !bha {
                return Err(Error::Usage(format!(
                    "--{flag} is the coupled BHA model's {key}; on a rig scenario use --set KEY=MIN:MAX:N"
                )));
            }
            let spec = AxisSpec::parse(spec)
                .map_err(|why| Error::Usage(format!("--{flag} {spec:?}: {why}")))?;
            if let AxisSpec::Range { lo, .. } = spec
                && lo <= 0.0
            {
                return Err(Error::Usage(format!(
                    "--{flag} {spec:?}: MIN must be positive"
                )));
            }
            axes.push((key.to_owned(), spec));
        }
    }
    for s in &args.set {
        let (key, spec) = s.split_once('=').ok_or_else(|| {
            Error::Usage(format!("--set {s:?}: expected KEY=MIN:MAX:N or KEY=A,B,C"))
        })?;
        let spec = AxisSpec::parse(spec.trim())
            .map_err(|why| Error::Usage(format!("--set {key}: {why}")))?;
        axes.push((key.trim().to_owned(), spec));
    }
    Ok(axes)
}

/// Runs the study (or its `--shard`, or what `--resume` leaves of it) with a progress bar,
/// writing each row as its point finishes; prints the summary or the JSON; returns the
/// number of points of the study (or shard).
pub fn run_sweep(args: &SweepArgs) -> Result<usize, Error> {
    let study = study(args)?;
    let out = match (&args.resume, args.out.as_os_str() == "sweep.csv") {
        (Some(r), true) => r.clone(),
        (Some(r), false) if *r == args.out => r.clone(),
        (Some(r), false) => {
            return Err(Error::Usage(format!(
                "--resume {} writes to that file; --out {} names another",
                r.display(),
                args.out.display()
            )));
        }
        (None, _) => args.out.clone(),
    };
    let mine: Vec<usize> = (0..study.design.points.len())
        .filter(|&i| args.shard.is_none_or(|s| s.contains(i)))
        .collect();
    let (file, sheet) = SheetFile::open(&out, &study.design, args.resume.is_some())?;
    let resumed = sheet.rows.len();
    if let Some(wanted) = &study.metrics
        && !sheet.metrics.is_empty()
        && sheet.metrics.iter().map(|(n, _)| n).ne(wanted.iter())
    {
        return Err(Error::Usage(format!(
            "--resume {}: its metric columns are not --metrics {}",
            out.display(),
            wanted.join(",")
        )));
    }
    let todo: Vec<usize> = mine
        .iter()
        .copied()
        .filter(|i| !sheet.rows.contains_key(i))
        .collect();
    // Opened before the study, so that an unreachable viewer fails at once.
    let sink = super::open_sink(args.rerun.sink.rerun.as_ref())?;
    let what = args
        .shard
        .map_or_else(|| "sweep".to_owned(), |s| format!("sweep {s}"));
    let bar = super::progress(todo.len() as u64, &what);
    // The sheet, its file and the first write error (after which nothing more is written;
    // the study still ends, and the error is reported).
    let state = Mutex::new((sheet, file, Ok(())));
    study.run(&todo, |row| {
        let mut guard = state.lock().unwrap_or_else(|p| p.into_inner());
        let (sheet, file, written) = &mut *guard;
        sheet.add(row);
        if written.is_ok() {
            *written = file.write_row(sheet, &study.design, row.point);
        }
        bar.inc(1);
    });
    bar.finish();
    let (sheet, mut file, written): (Sheet, SheetFile, Result<(), Error>) =
        state.into_inner().unwrap_or_else(|p| p.into_inner());
    written?;
    file.rewrite(&sheet, &study.design)?;
    println!("{}", summary(&study, &sheet, resumed, &out, args.json));
    if let Some(sink) = sink {
        observe(args, sink, &study, &sheet)?;
    }
    Ok(mine.len())
}

/// The study's summary: points, those read back by `--resume`, failures and the file; on a
/// BHA scenario also the controller and the stick-slip-free share of the points
/// (`StickFree`). With `json`, one JSON object with every row as well.
fn summary(
    study: &Study,
    sheet: &Sheet,
    resumed: usize,
    out: &std::path::Path,
    json: bool,
) -> String {
    let stick = study.is_bha().then(|| {
        let free = StickFree::count(
            sheet
                .rows
                .iter()
                .map(|(&i, r)| (sheet.value(i, "stick_fraction"), r.error.is_some())),
        );
        (bha_control(study), free)
    });
    let model = if study.is_bha() {
        "bha".to_owned()
    } else {
        clap::ValueEnum::to_possible_value(&study.opts.model)
            .map_or_else(String::new, |v| v.get_name().to_owned())
    };
    if json {
        let mut doc = json!({
            "scenario": study.scenario.display().to_string(),
            "model": model,
            "keys": study.design.keys,
            "metrics": sheet.metrics.iter().map(|(n, u)| json!({"name": n, "unit": u})).collect::<Vec<_>>(),
            "points": sheet.rows.len(),
            "resumed_points": resumed,
            "failed_points": sheet.failed(),
            "out": out.display().to_string(),
            "rows": sheet.rows_json(&study.design),
        });
        if let Some((control, free)) = &stick {
            doc["control"] = json!(control);
            doc["stick_free_points"] = json!(free.free);
            doc["stick_free_share"] = json!(free.share());
        }
        return doc.to_string();
    }
    let head = format!(
        "{} points ({resumed} resumed), {} failed: {}",
        sheet.rows.len(),
        sheet.failed(),
        out.display()
    );
    match stick {
        Some((control, free)) => {
            let share = free
                .share()
                .map_or_else(|| "-".to_owned(), |s| format!("{s:.4}"));
            format!(
                "{head}\ncontrol = {control}: stick-slip-free share {share} ({} of {} points with stick fraction 0, {} failed)",
                free.free, free.points, free.failed
            )
        }
        None => head,
    }
}

/// The controller of a BHA study (`drive.control` of its base scenario, `stiff` when unset;
/// `varies` when the design sets it).
fn bha_control(study: &Study) -> String {
    if study.design.keys.iter().any(|k| k == "drive.control") {
        return "varies".to_owned();
    }
    crate::study::design::lookup(study.base(), "drive.control")
        .and_then(|c| c.as_str())
        .unwrap_or("stiff")
        .to_owned()
}

/// A grid value as a map's tick label: a number to 4 significant digits (`116666.66...` is
/// `116667`, `11.428...` is `11.43`; the CSV keeps every digit), anything else as the CSV
/// writes it.
fn tick_label(v: &toml::Value) -> String {
    match v.as_float() {
        Some(x) if x != 0.0 && x.is_finite() => {
            let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
            let s = format!("{x:.digits$}");
            if s.contains('.') {
                s.trim_end_matches('0').trim_end_matches('.').to_owned()
            } else {
                s
            }
        }
        _ => crate::study::design::format_value(v),
    }
}

/// `A,B` of `--rerun-point`: the values of the first two keys.
fn parse_point(s: &str, keys: usize) -> Result<Vec<f64>, Error> {
    let bad = || {
        Error::Usage(format!(
            "--rerun-point {s:?}: expected the values of the first {keys} keys, comma-separated"
        ))
    };
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(bad)?;
    if v.len() != keys {
        return Err(bad());
    }
    Ok(v)
}

/// Logs the maps (each metric over the first two keys of a grid, the other keys at their first
/// value) and one point's run to the Rerun sink (`crate::viz::map`): the grid point nearest
/// `--rerun-point` (distance in grid steps), or the one with the largest value of the first
/// metric. A sharded or resumed study draws the cells it has; a table of points has no maps.
fn observe(args: &SweepArgs, sink: super::Sink, study: &Study, sheet: &Sheet) -> Result<(), Error> {
    use crate::viz::map::{Map, MapAxis};
    let design = &study.design;
    // The cells of the maps: the points whose keys after the first two are at their first
    // value (none for a table of points).
    let (cells, maps): (Vec<usize>, Vec<Map>) = match &design.axes {
        Some(axes) => {
            let inner: usize = axes.iter().skip(2).map(|a| a.values.len()).product();
            let n = axes
                .iter()
                .take(2)
                .map(|a| a.values.len())
                .product::<usize>();
            let cells: Vec<usize> = (0..n).map(|c| c * inner).collect();
            let axis = |k: usize| MapAxis {
                key: axes.get(k).map_or_else(String::new, |a| a.key.clone()),
                labels: axes.get(k).map_or_else(
                    || vec![String::new()],
                    |a| a.values.iter().map(tick_label).collect(),
                ),
            };
            let (rows, columns) = if axes.len() >= 2 {
                (axis(0), axis(1))
            } else {
                (
                    MapAxis {
                        key: String::new(),
                        labels: vec![String::new()],
                    },
                    axis(0),
                )
            };
            let maps = sheet
                .metrics
                .iter()
                .map(|(name, unit)| Map {
                    name: name.clone(),
                    title: format!("{name} [{unit}]"),
                    columns: columns.clone(),
                    rows: rows.clone(),
                    values: cells.iter().map(|&i| sheet.value(i, name)).collect(),
                })
                .collect();
            (cells, maps)
        }
        None => (Vec::new(), Vec::new()),
    };
    let numeric = |i: usize| -> Vec<f64> {
        design.points[i]
            .iter()
            .take(2)
            .map(|v| {
                v.as_float()
                    .or(v.as_integer().map(|x| x as f64))
                    .unwrap_or(0.0)
            })
            .collect()
    };
    let chosen = match &args.rerun.rerun_point {
        Some(p) => {
            let want = parse_point(p, design.keys.len().min(2))?;
            // A grid step of each key, the unit of the distance (computed once).
            let spans: Vec<f64> = (0..want.len())
                .map(|k| {
                    let (lo, hi) = cells
                        .iter()
                        .map(|&i| numeric(i)[k])
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                            (a.min(v), b.max(v))
                        });
                    ((hi - lo) / cells.len() as f64).max(f64::MIN_POSITIVE)
                })
                .collect();
            let d = |i: usize| {
                numeric(i)
                    .iter()
                    .zip(&want)
                    .zip(&spans)
                    .map(|((v, w), span)| ((v - w) / span).powi(2))
                    .sum::<f64>()
            };
            sheet
                .rows
                .keys()
                .copied()
                .min_by(|a, b| d(*a).total_cmp(&d(*b)))
        }
        None => {
            let first = sheet.metrics.first().map(|(n, _)| n.as_str()).unwrap_or("");
            let v = |i: usize| sheet.value(i, first).unwrap_or(f64::MIN);
            sheet
                .rows
                .keys()
                .copied()
                .max_by(|a, b| v(*a).total_cmp(&v(*b)))
        }
    };
    let runs = match chosen {
        Some(i) => study.run_file(i)?.runs.outputs().to_vec(),
        None => Vec::new(),
    };
    super::log_runs(
        Some(&sink),
        "sweep/point/",
        None,
        &runs,
        args.rerun.sink.rerun_rate,
    )?;
    #[cfg(feature = "viz")]
    {
        for m in &maps {
            sink.log_map(m).map_err(super::viz_err)?;
        }
        let tabs = crate::viz::layout::run_tabs(&super::channel_specs(&runs));
        sink.send_sweep_blueprint(&maps, &tabs)
            .map_err(super::viz_err)?;
    }
    #[cfg(not(feature = "viz"))]
    let _ = maps;
    super::finish_sink(Some(sink), args.rerun.sink.rerun.as_ref())
}

#[cfg(test)]
mod tests {
    use super::tick_label;
    use toml::Value;

    #[test]
    fn tick_labels_have_four_significant_digits() {
        for (v, want) in [
            (Value::Float(116_666.666_666_666_67), "116667"),
            (Value::Float(11.428_571_428_571_429), "11.43"),
            (Value::Float(0.2), "0.2"),
            (Value::Float(50_000.0), "50000"),
            (Value::Float(0.000_123_456), "0.0001235"),
            (Value::Integer(6), "6"),
            (Value::String("pi".into()), "pi"),
        ] {
            assert_eq!(tick_label(&v), want);
        }
    }
}
