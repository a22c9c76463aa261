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
use pyo3::types::PyDict;
use pythonize::pythonize;
use rackdrill::bha::sweep::{COLUMNS, Shard, axis};
use rackdrill::error::Error;
use rackdrill::results::Record;
use rackdrill::run::{FidelityChoice, ModelChoice, RunOptions, Runs, SweepGrid};
use rackdrill::scenario::GearCoupling;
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

/// Runs a scenario file as `rackdrill run SCENARIO --json` does and returns its document
/// with the time series: `record` and `record_units` for one run; `records` and
/// `record_units` keyed by model for `model="both"`.
#[pyfunction]
#[pyo3(signature = (scenario_path, model = "analytical", *, fidelity = "ideal", coupling = None, duration = None))]
fn run<'py>(
    py: Python<'py>,
    scenario_path: PathBuf,
    model: &str,
    fidelity: &str,
    coupling: Option<&str>,
    duration: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let opts = RunOptions {
        model: choice::<ModelChoice>(py, "model", model)?,
        fidelity: choice::<FidelityChoice>(py, "fidelity", fidelity)?,
        coupling: coupling
            .map(|c| choice::<GearCoupling>(py, "coupling", c))
            .transpose()?,
        duration,
        allow_large: false,
    };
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

/// The stick-slip map of `rackdrill sweep SCENARIO --speeds MIN:MAX:N --wobs MIN:MAX:N`
/// (`speeds` and `wobs` as `(min, max, n)`; `shard` as `"K/N"`; `control` as `sweep --control`):
/// one array per CSV column (NaN where the CSV cell is empty), `error` (None or the diagnostic
/// of a run that stopped) and `units`.
#[pyfunction]
#[pyo3(signature = (scenario_path, speeds, wobs, *, duration = None, shard = None, control = None))]
fn sweep<'py>(
    py: Python<'py>,
    scenario_path: PathBuf,
    speeds: (f64, f64, usize),
    wobs: (f64, f64, usize),
    duration: Option<f64>,
    shard: Option<&str>,
    control: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let axis_of = |key: &str, (lo, hi, n): (f64, f64, usize)| {
        axis(lo, hi, n).map_err(|why| arg_err(py, key, format!("({lo}, {hi}, {n}): {why}")))
    };
    let spec = SweepGrid {
        speeds: axis_of("speeds", speeds)?,
        wobs: axis_of("wobs", wobs)?,
        duration,
        shard: shard
            .map(|s| s.parse::<Shard>().map_err(|why| arg_err(py, "shard", why)))
            .transpose()?,
        control: control
            .map(|s| s.parse().map_err(|why| arg_err(py, "control", why)))
            .transpose()?,
    };
    let points = py
        .detach(|| rackdrill::run::sweep_file(&scenario_path, &spec, || {}))
        .map_err(|e| py_err(py, &e))?;
    let rows: Vec<[Option<f64>; 9]> = points.iter().map(|p| p.values()).collect();
    let out = PyDict::new(py);
    let units = PyDict::new(py);
    for (k, (name, unit)) in COLUMNS.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[k].unwrap_or(f64::NAN)).collect();
        out.set_item(*name, PyArray1::from_vec(py, col))?;
        units.set_item(*name, *unit)?;
    }
    let errors: Vec<Option<&str>> = points
        .iter()
        .map(|p| p.outcome.as_ref().err().map(String::as_str))
        .collect();
    out.set_item("error", errors)?;
    out.set_item("units", units)?;
    Ok(out)
}

/// `rackdrill._rackdrill`: run, validate, torque_drag, sweep.
#[pymodule]
fn _rackdrill(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    m.add_function(wrap_pyfunction!(torque_drag, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    Ok(())
}
