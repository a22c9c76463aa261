//! The native module `rackdrill._rackdrill` of the Python package (`docs/python.md`): a thin
//! binding over the library's entry points, the same functions the CLI calls
//! (`rackdrill::run`, `rackdrill::validation`, `rackdrill::well::report`), so that both give
//! the same numbers. Results are the CLI's JSON documents as dicts (pythonize) with the series
//! as numpy arrays; errors are the package's `InputError` / `RunError` carrying the file, key
//! and reason of `rackdrill::error::Detail`.

use std::path::PathBuf;

use clap::ValueEnum;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use pythonize::pythonize;
use rackdrill::error::Error;
use rackdrill::results::Record;
use rackdrill::run::{FidelityChoice, ModelChoice, RunOptions, Runs};
use rackdrill::scenario::GearCoupling;
use rackdrill::study::{AxisSpec, Design, Shard, Study, load_base};
use rackdrill::well::report::{WellSource, from_files, to_json};
use rackdrill::well::survey::DepthUnit;
use rackdrill::well::torque_drag::{BitLoads, Formulation};

/// The package's exception for `e`: `InputError` for bad input (the CLI's exit code 2),
/// `RunError` for a run that failed (exit code 1), with the CLI's message and its parts. The
/// classes live in `rackdrill/__init__.py`, where they can derive from `ValueError` and
/// `RuntimeError` as well as the package's `Error`.
fn py_err(py: Python<'_>, e: &Error) -> PyErr {
    let code = e.exit_code();
    let d = e.detail();
    let class = if code == 2 { "InputError" } else { "RunError" };
    let file = d.file.map(|f| f.display().to_string());
    let raised = py
        .import("rackdrill")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1((e.to_string(), file, d.key, d.reason, code)));
    match raised {
        Ok(exc) => PyErr::from_value(exc),
        Err(import_failed) => import_failed,
    }
}

/// A bad argument of a function (no file): `InputError` with the argument as its key.
fn arg_err(py: Python<'_>, key: &str, reason: String) -> PyErr {
    let e = Error::from(rackdrill::input::InputError::invalid(
        std::path::Path::new(""),
        key,
        reason,
    ));
    py_err(py, &e)
}

/// The choice named `value` of a CLI value enum (the CLI's names, any case).
fn choice<T: ValueEnum>(py: Python<'_>, key: &str, value: &str) -> PyResult<T> {
    T::from_str(value, true).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value())
            .map(|p| p.get_name().to_owned())
            .collect();
        arg_err(
            py,
            key,
            format!("`{value}` is not one of {}", names.join(", ")),
        )
    })
}

/// The time series of a run: `{"time": array, CHANNEL: array, ...}` and the units
/// `{"time": "s", CHANNEL: unit, ...}`, the CSV's columns (`Record::write_csv`).
fn record<'py>(
    py: Python<'py>,
    rec: &Record,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let series = PyDict::new(py);
    let units = PyDict::new(py);
    series.set_item("time", PyArray1::from_slice(py, &rec.time))?;
    units.set_item("time", "s")?;
    for c in &rec.channels {
        series.set_item(&c.name, PyArray1::from_slice(py, &c.values))?;
        units.set_item(&c.name, &c.unit)?;
    }
    Ok((series, units))
}

/// The run choices of the CLI's `--model`, `--fidelity`, `--coupling`, `--duration` and
/// `--allow-large`, by their CLI names.
fn options(
    py: Python<'_>,
    model: &str,
    fidelity: &str,
    coupling: Option<&str>,
    duration: Option<f64>,
    allow_large: bool,
) -> PyResult<RunOptions> {
    Ok(RunOptions {
        model: choice::<ModelChoice>(py, "model", model)?,
        fidelity: choice::<FidelityChoice>(py, "fidelity", fidelity)?,
        coupling: coupling
            .map(|c| choice::<GearCoupling>(py, "coupling", c))
            .transpose()?,
        duration,
        allow_large,
    })
}

/// Runs a scenario file as `rackdrill run SCENARIO --json` does and returns its document
/// with the time series: `record` and `record_units` for one run; `records` and
/// `record_units` keyed by model for `model="both"`.
#[pyfunction]
#[pyo3(signature = (scenario_path, model = "analytical", *, fidelity = "ideal", coupling = None, duration = None, allow_large = false))]
fn run<'py>(
    py: Python<'py>,
    scenario_path: PathBuf,
    model: &str,
    fidelity: &str,
    coupling: Option<&str>,
    duration: Option<f64>,
    allow_large: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let opts = options(py, model, fidelity, coupling, duration, allow_large)?;
    let done = py
        .detach(|| rackdrill::run::run_file(&scenario_path, &opts))
        .map_err(|e| py_err(py, &e))?;
    let doc = pythonize(py, &done.runs.to_json())?;
    let dict = doc.cast::<PyDict>()?;
    match &done.runs {
        Runs::One(out) => {
            let (series, units) = record(py, &out.record)?;
            dict.set_item("record", series)?;
            dict.set_item("record_units", units)?;
        }
        Runs::Both(both) => {
            let records = PyDict::new(py);
            let units = PyDict::new(py);
            for out in both {
                let (s, u) = record(py, &out.record)?;
                records.set_item(&out.model, s)?;
                units.set_item(&out.model, u)?;
            }
            dict.set_item("records", records)?;
            dict.set_item("record_units", units)?;
        }
    }
    Ok(doc)
}

/// Runs the validation cases as `rackdrill validate --case CASE --json` does (on all cores)
/// and returns its report.
#[pyfunction]
#[pyo3(signature = (case = "all"))]
fn validate<'py>(py: Python<'py>, case: &str) -> PyResult<Bound<'py, PyAny>> {
    let names = rackdrill::validation::select(case).map_err(|e| py_err(py, &e))?;
    let (report, _runs) = py
        .detach(|| rackdrill::validation::run_cases(&names, || {}))
        .map_err(|e| py_err(py, &e))?;
    Ok(pythonize(py, &report)?)
}

/// The soft-string torque and drag of `rackdrill torque-drag --json`, its stations as
/// columns: `{"stations": {"md", "inc", "azi", "tvd": array, "tension": {"hoisting",
/// "lowering", "rotating": array}, "torque": {"rotating": array}, "buckling": [str]},
/// "hook_load": {...}, "surface_torque"}` (m, deg, N, N m). Give `survey` (CSV, or WITSML
/// 1.4.1 `.xml`) or `profile` (TOML).
#[pyfunction]
#[pyo3(signature = (survey, string, mu = None, *, wob = 0.0, tob = 0.0, formulation = "johancsik", depth_unit = None, profile = None))]
#[allow(clippy::too_many_arguments)] // the CLI's options, one keyword each
fn torque_drag<'py>(
    py: Python<'py>,
    survey: Option<PathBuf>,
    string: PathBuf,
    mu: Option<f64>,
    wob: f64,
    tob: f64,
    formulation: &str,
    depth_unit: Option<&str>,
    profile: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let formulation = choice::<Formulation>(py, "formulation", formulation)?;
    let depth_unit = depth_unit
        .map(|u| choice::<DepthUnit>(py, "depth_unit", u))
        .transpose()?;
    let well = match (survey, profile) {
        (Some(file), None) => WellSource::Survey(file, depth_unit),
        (None, Some(file)) => WellSource::Profile(file),
        _ => {
            return Err(arg_err(
                py,
                "survey",
                "give one of survey (CSV or WITSML .xml) and profile (TOML)".into(),
            ));
        }
    };
    let report = py
        .detach(|| from_files(&well, &string, mu, BitLoads { wob, tob }, formulation))
        .map_err(|e| py_err(py, &Error::from(e)))?;
    let doc = to_json(&report);
    let st = &doc.stations;
    let column = |f: fn(&rackdrill::well::report::JsonStation) -> f64| {
        PyArray1::from_vec(py, st.iter().map(f).collect())
    };
    let stations = PyDict::new(py);
    stations.set_item("md", column(|s| s.md))?;
    stations.set_item("inc", column(|s| s.inc))?;
    stations.set_item("azi", column(|s| s.azi))?;
    stations.set_item("tvd", column(|s| s.tvd))?;
    let tension = PyDict::new(py);
    tension.set_item("hoisting", column(|s| s.tension.hoisting))?;
    tension.set_item("lowering", column(|s| s.tension.lowering))?;
    tension.set_item("rotating", column(|s| s.tension.rotating))?;
    stations.set_item("tension", tension)?;
    let torque = PyDict::new(py);
    torque.set_item("rotating", column(|s| s.torque.rotating))?;
    stations.set_item("torque", torque)?;
    let buckling: Vec<&str> = st.iter().map(|s| s.buckling).collect();
    stations.set_item("buckling", buckling)?;
    let out = PyDict::new(py);
    out.set_item("stations", stations)?;
    out.set_item("hook_load", pythonize(py, &doc.hook_load)?)?;
    out.set_item("surface_torque", doc.surface_torque)?;
    Ok(out)
}

/// The study of `rackdrill sweep SCENARIO --set KEY=SPEC ...` (or `--points FILE`): its
/// design (`rackdrill::study::Design`) from `set`, pairs `(key, spec)` with the CLI's
/// `MIN:MAX:N` or `A,B,C` specs, or from the CSV `points`.
fn study_of(
    py: Python<'_>,
    scenario_path: &std::path::Path,
    set: &[(String, String)],
    points: Option<&std::path::Path>,
    opts: RunOptions,
    metrics: Option<Vec<String>>,
) -> PyResult<Study> {
    let err = |e: Error| py_err(py, &e);
    let base = load_base(scenario_path).map_err(err)?;
    let design = match points {
        Some(table) => Design::from_csv(&base, scenario_path, table).map_err(err)?,
        None => {
            let axes = set
                .iter()
                .map(|(key, spec)| {
                    AxisSpec::parse(spec)
                        .map(|a| (key.clone(), a))
                        .map_err(|why| arg_err(py, "grid", format!("{key}: {why}")))
                })
                .collect::<PyResult<Vec<_>>>()?;
            Design::grid(&base, scenario_path, &axes).map_err(err)?
        }
    };
    Study::new(scenario_path, base, design, opts, metrics).map_err(err)
}

/// The keys and the points of a study (`rackdrill.sweep`'s first step): `(keys, points,
/// indices)`, `points[i]` the values of the keys at point `i` (int, float, str or bool),
/// `indices` the points to run: all, or those of `shard` `"K/N"` (`rackdrill::study::Shard`).
#[pyfunction]
#[pyo3(signature = (scenario_path, set, points = None, shard = None))]
fn study_design<'py>(
    py: Python<'py>,
    scenario_path: PathBuf,
    set: Vec<(String, String)>,
    points: Option<PathBuf>,
    shard: Option<&str>,
) -> PyResult<(Vec<String>, Bound<'py, PyAny>, Vec<usize>)> {
    let shard = shard
        .map(|s| s.parse::<Shard>().map_err(|why| arg_err(py, "shard", why)))
        .transpose()?;
    let study = study_of(
        py,
        &scenario_path,
        &set,
        points.as_deref(),
        RunOptions::default(),
        None,
    )?;
    let indices = (0..study.design.points.len())
        .filter(|&i| shard.is_none_or(|s| s.contains(i)))
        .collect();
    let values = pythonize(py, &study.design.points)?;
    Ok((study.design.keys, values, indices))
}

/// Runs the points `indices` of the study and returns one dict per point, in `indices`'
/// order: `{"point": i, "metrics": {NAME: value or None}, "units": {NAME: unit}, "error": None
/// or the diagnostic}`, the row of `rackdrill sweep`'s CSV. `threads` sizes the pool the
/// points run on (`None`: all cores; a Dask worker passes 1 so that workers do not
/// oversubscribe the cores); `progress(done, total)` is called as each point finishes.
#[pyfunction]
#[pyo3(signature = (scenario_path, set, indices, *, points = None, model = "analytical", fidelity = "ideal", coupling = None, duration = None, metrics = None, allow_large = false, threads = None, progress = None))]
#[allow(clippy::too_many_arguments)] // the CLI's options, one keyword each
fn run_study<'py>(
    py: Python<'py>,
    scenario_path: PathBuf,
    set: Vec<(String, String)>,
    indices: Vec<usize>,
    points: Option<PathBuf>,
    model: &str,
    fidelity: &str,
    coupling: Option<&str>,
    duration: Option<f64>,
    metrics: Option<Vec<String>>,
    allow_large: bool,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyList>> {
    let opts = options(py, model, fidelity, coupling, duration, allow_large)?;
    let study = study_of(py, &scenario_path, &set, points.as_deref(), opts, metrics)?;
    let n = study.design.points.len();
    if let Some(i) = indices.iter().find(|&&i| i >= n) {
        return Err(arg_err(
            py,
            "indices",
            format!("{i} is not a point of the {n}"),
        ));
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(t) = threads {
        pool = pool.num_threads(t.max(1));
    }
    let pool = pool
        .build()
        .map_err(|e| arg_err(py, "threads", e.to_string()))?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = indices.len();
    let rows = py.detach(|| {
        pool.install(|| {
            study.run(&indices, |_| {
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if let Some(cb) = &progress {
                    // A failing callback does not stop the study; Python prints its error.
                    Python::attach(|py| {
                        if let Err(e) = cb.call1(py, (k, total)) {
                            e.print(py);
                        }
                    });
                }
            })
        })
    });
    let out = PyList::empty(py);
    for row in rows {
        let d = PyDict::new(py);
        d.set_item("point", row.point)?;
        let metrics = PyDict::new(py);
        let units = PyDict::new(py);
        match &row.outcome {
            Ok(cells) => {
                for c in cells {
                    metrics.set_item(&c.name, c.value)?;
                    units.set_item(&c.name, &c.unit)?;
                }
                d.set_item("error", py.None())?;
            }
            Err(e) => d.set_item("error", e)?,
        }
        d.set_item("metrics", metrics)?;
        d.set_item("units", units)?;
        out.append(d)?;
    }
    Ok(out)
}

/// `rackdrill._rackdrill`: run, validate, torque_drag, and a study's design and points
/// (`rackdrill.sweep` in `rackdrill/__init__.py` runs them locally or on Dask).
#[pymodule]
fn _rackdrill(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    m.add_function(wrap_pyfunction!(torque_drag, m)?)?;
    m.add_function(wrap_pyfunction!(study_design, m)?)?;
    m.add_function(wrap_pyfunction!(run_study, m)?)?;
    Ok(())
}
