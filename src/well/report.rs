//! The torque-and-drag report of a survey (or planned profile) and a string file: the model,
//! its result, and the document `rackdrill torque-drag --json` prints, shared by the CLI and
//! the Python binding so that both give the same numbers (`docs/torque_drag.md`).

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::WellError;
use super::min_curvature::WellPath;
use super::profile::read_profile;
use super::string::{DrillString, read_string};
use super::survey::{DepthUnit, SurveyStation, read_survey_csv};
use super::torque_drag::{BitLoads, Formulation, StringModel, TorqueDrag, analyse};
use super::witsml::read_survey_witsml;

/// Friction coefficient when neither `--mu` nor the string file gives one: the low end of
/// Johancsik et al.'s (1984) field range for water-base mud, 0.25 to 0.40.
pub const DEFAULT_MU: f64 = 0.25;

/// The model and its result, ready to print.
pub struct Report {
    /// String in the well.
    pub model: StringModel,
    /// Tension, torque and buckling.
    pub result: TorqueDrag,
}

/// Builds the model from parsed inputs and runs it. Rejects a negative or non-finite `mu`,
/// `wob` or `tob`.
pub fn compute(
    survey: &[SurveyStation],
    string: &DrillString,
    mu: Option<f64>,
    bit: BitLoads,
    formulation: Formulation,
) -> Result<Report, WellError> {
    let mu = friction(mu, string)?;
    check_bit(bit)?;
    let path = WellPath::from_survey(survey)?;
    let sections = string.place(path.total_md())?;
    let model = StringModel::new(&path, sections);
    let result = analyse(&model, mu, bit, formulation);
    Ok(Report { model, result })
}

/// The friction coefficient of a run: `mu` when given, else the string file's `friction.mu`,
/// else [`DEFAULT_MU`]; a negative or non-finite value is rejected, naming `--mu`.
pub fn friction(mu: Option<f64>, string: &DrillString) -> Result<f64, WellError> {
    let mu = mu.or(string.friction.map(|f| f.mu)).unwrap_or(DEFAULT_MU);
    if mu.is_finite() && mu >= 0.0 {
        Ok(mu)
    } else {
        Err(WellError::Mismatch(format!(
            "--mu {mu}: must be zero or positive"
        )))
    }
}

/// Rejects a non-finite WOB or TOB, naming `--wob` or `--tob`.
pub fn check_bit(bit: BitLoads) -> Result<(), WellError> {
    for (name, v) in [("--wob", bit.wob), ("--tob", bit.tob)] {
        if !v.is_finite() {
            return Err(WellError::Mismatch(format!("{name} {v}: not a number")));
        }
    }
    Ok(())
}

/// Whether a survey file is WITSML: its extension is `xml` (any case).
pub fn is_witsml(file: &Path) -> bool {
    file.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
}

/// Reads a survey in the format its extension names ([`is_witsml`]), else CSV; `unit` is the
/// CSV md unit and an error with a WITSML file, whose measures carry their own.
pub fn read_survey(file: &Path, unit: Option<DepthUnit>) -> Result<Vec<SurveyStation>, WellError> {
    match (is_witsml(file), unit) {
        (false, _) => read_survey_csv(file, unit),
        (true, None) => read_survey_witsml(file),
        (true, Some(_)) => Err(WellError::Mismatch(format!(
            "{}: --depth-unit is for CSV surveys; a WITSML file gives each md its uom",
            file.display()
        ))),
    }
}

/// Where the well comes from: a surveyed trajectory or a planned profile.
#[derive(Debug, Clone, PartialEq)]
pub enum WellSource {
    /// A survey file ([`read_survey`]) and the md unit of a CSV survey whose header does not
    /// say it.
    Survey(PathBuf, Option<DepthUnit>),
    /// A planned profile TOML ([`read_profile`]).
    Profile(PathBuf),
}

impl WellSource {
    /// The survey or profile file.
    pub fn file(&self) -> &std::path::Path {
        match self {
            Self::Survey(file, _) | Self::Profile(file) => file,
        }
    }

    /// Reads the stations of the survey or of the planned profile.
    pub fn read(&self) -> Result<Vec<SurveyStation>, WellError> {
        match self {
            Self::Survey(file, unit) => read_survey(file, *unit),
            Self::Profile(file) => read_profile(file),
        }
    }
}

/// Reads the well and the string file and computes the report ([`compute`]).
pub fn from_files(
    well: &WellSource,
    string: &Path,
    mu: Option<f64>,
    bit: BitLoads,
    formulation: Formulation,
) -> Result<Report, WellError> {
    compute(&well.read()?, &read_string(string)?, mu, bit, formulation)
}

/// Tension in the three operations (N).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CaseLoads {
    /// Pick-up.
    pub hoisting: f64,
    /// Slack-off.
    pub lowering: f64,
    /// Rotating (drilling when WOB/TOB are given).
    pub rotating: f64,
}

/// Torque while rotating (N m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RotatingTorque {
    /// Rotating (drilling when WOB/TOB are given).
    pub rotating: f64,
}

/// One station of the `--json` document (m, deg, N, N m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JsonStation {
    /// Measured depth (m).
    pub md: f64,
    /// Inclination (deg).
    pub inc: f64,
    /// Azimuth (deg).
    pub azi: f64,
    /// True vertical depth (m).
    pub tvd: f64,
    /// Effective tension (N).
    pub tension: CaseLoads,
    /// Torque (N m).
    pub torque: RotatingTorque,
    /// Worst buckling state of the three operations.
    pub buckling: &'static str,
}

/// The `--json` document, shape documented in `docs/torque_drag.md`: `{"stations": [{"md", "inc", "azi",
/// "tvd", "tension": {"hoisting", "lowering", "rotating"}, "torque": {"rotating"},
/// "buckling"}], "hook_load": {...}, "surface_torque"}`. A typed struct rather than a
/// `serde_json::Value`: building a `Value` tree for 10,000 stations cost ~40x more than the
/// torque-and-drag solution itself.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JsonReport {
    /// From the surface to the bit.
    pub stations: Vec<JsonStation>,
    /// Tension at the surface (N).
    pub hook_load: CaseLoads,
    /// Rotating torque at the surface (N m).
    pub surface_torque: f64,
}

/// Builds the `--json` document.
pub fn to_json(report: &Report) -> JsonReport {
    let r = &report.result;
    let loads = |k: usize| CaseLoads {
        hoisting: r.hoisting.tension[k],
        lowering: r.lowering.tension[k],
        rotating: r.rotating.tension[k],
    };
    let stations = report
        .model
        .nodes
        .iter()
        .enumerate()
        .map(|(k, n)| JsonStation {
            md: n.md,
            inc: n.inc.to_degrees(),
            azi: n.azi.to_degrees(),
            tvd: n.pos.z,
            tension: loads(k),
            torque: RotatingTorque {
                rotating: r.rotating.torque[k],
            },
            buckling: r.buckling[k].as_str(),
        })
        .collect();
    JsonReport {
        stations,
        hook_load: loads(0),
        surface_torque: r.rotating.torque[0],
    }
}
