//! Rows, cases and the report, with their JSON form (`docs/validation.md`).

use serde::Serialize;

/// Attribution tolerance (`docs/validation.md`, "Attribution"): once its named causes are added to
/// the analytical model or removed from the prototype, a validation row's difference closes to 1 %.
pub const ATTRIBUTION_TOLERANCE: f64 = 0.01;

/// Which question a row answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// Same physics, two implementations.
    Verification,
    /// The seed's simplification against the full-fidelity prototype.
    Validation,
    /// Discretised model against the continuum.
    Convergence,
    /// A validation row's difference explained: the named causes added to the analytical model
    /// or removed from the prototype, and the difference closed to
    /// [`ATTRIBUTION_TOLERANCE`] (`docs/validation.md`, "Attribution").
    Attribution,
}

/// A row's values in the paper (000 Table 3): its analytical model, its ADAMS prototype and the
/// relative error it prints.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperValues {
    /// The paper's analytical model.
    pub model: f64,
    /// The paper's ADAMS virtual prototype.
    pub adams: f64,
    /// The relative error the paper prints.
    pub error: f64,
}

/// One metric compared between two models.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Metric name.
    pub name: String,
    /// SI unit.
    pub unit: String,
    /// Analytical (or discretised) value.
    pub analytical: Option<f64>,
    /// Prototype (or reference) value.
    pub prototype: Option<f64>,
    /// `|analytical - prototype| / |prototype|`.
    pub rel_error: Option<f64>,
    /// Pass bound on `rel_error`; `None`: reported only.
    pub tolerance: Option<f64>,
    /// `rel_error <= tolerance`; `None` (JSON `null`) for a row without a tolerance, which
    /// reports a difference and cannot pass or fail.
    pub pass: Option<bool>,
    /// Row kind.
    pub comparison: Comparison,
    /// What the difference means.
    pub remark: String,
    /// The same row in the paper, where it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper: Option<PaperValues>,
}

impl Row {
    /// Compares two values; a missing value fails a row that has a tolerance.
    pub fn new(
        name: &str,
        unit: &str,
        analytical: Option<f64>,
        prototype: Option<f64>,
        tolerance: Option<f64>,
        comparison: Comparison,
        remark: impl Into<String>,
    ) -> Self {
        let rel_error = match (analytical, prototype) {
            (Some(a), Some(p)) if p != 0.0 => Some((a - p).abs() / p.abs()),
            (Some(a), Some(_)) => Some(a.abs()),
            _ => None,
        };
        let pass = tolerance.map(|tol| rel_error.is_some_and(|e| e <= tol));
        Self {
            name: name.to_owned(),
            unit: unit.to_owned(),
            analytical,
            prototype,
            rel_error,
            tolerance,
            pass,
            comparison,
            remark: remark.into(),
            paper: None,
        }
    }
}

/// The rows of one validation case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseReport {
    /// Case name.
    pub case: String,
    /// Its rows.
    pub metrics: Vec<Row>,
}

/// All cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The cases run.
    pub cases: Vec<CaseReport>,
    /// Every row with a tolerance passed.
    pub all_pass: bool,
}

impl Report {
    /// Bundles cases and computes `all_pass`.
    pub fn new(cases: Vec<CaseReport>) -> Self {
        let all_pass = cases
            .iter()
            .all(|c| c.metrics.iter().all(|r| r.pass != Some(false)));
        Self { cases, all_pass }
    }

    /// The table of Tables 2 and 3 of 000, as Markdown.
    pub fn markdown(&self) -> String {
        let fmt = |v: Option<f64>| v.map_or_else(|| "n/a".to_owned(), |v| format!("{v:.6e}"));
        let pct =
            |v: Option<f64>| v.map_or_else(|| "n/a".to_owned(), |v| format!("{} %", percent(v)));
        let mut s = String::new();
        for c in &self.cases {
            s.push_str(&format!("\n### {}\n\n", c.case));
            s.push_str("| comparison | metric | unit | analytical | prototype | rel. error | tolerance | pass | remark |\n");
            s.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
            for r in &c.metrics {
                s.push_str(&format!(
                    "| {:?} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                    r.comparison,
                    r.name,
                    r.unit,
                    fmt(r.analytical),
                    fmt(r.prototype),
                    pct(r.rel_error),
                    pct(r.tolerance),
                    match r.pass {
                        None => "-",
                        Some(true) => "yes",
                        Some(false) => "NO",
                    },
                    r.remark
                ));
            }
        }
        s.push_str(&format!(
            "\nall rows with a tolerance pass: {}\n",
            self.all_pass
        ));
        s
    }
}

/// A relative error or tolerance `v` in per cent for the tables: three decimals, or two
/// significant digits in exponent form below 0.001 % (a tolerance of 1.9e-7, the Rayleigh-Ritz
/// bound of the convergence row, would read `0.000`).
///
/// ```
/// use rackdrill::validation::report::percent;
/// assert_eq!(percent(0.0125), "1.250");
/// assert_eq!(percent(1.8888e-7), "1.9e-5");
/// assert_eq!(percent(0.0), "0.000");
/// ```
pub fn percent(v: f64) -> String {
    let p = 100.0 * v;
    if p != 0.0 && p.abs() < 1e-3 {
        format!("{p:.1e}")
    } else {
        format!("{p:.3}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_pass_and_fail_by_tolerance() {
        let ok = Row::new(
            "f",
            "Hz",
            Some(1.004),
            Some(1.0),
            Some(0.005),
            Comparison::Verification,
            "",
        );
        assert_eq!(ok.pass, Some(true));
        assert!((ok.rel_error.unwrap() - 0.004).abs() < 1e-12);
        let bad = Row::new(
            "f",
            "Hz",
            Some(1.006),
            Some(1.0),
            Some(0.005),
            Comparison::Verification,
            "",
        );
        assert_eq!(bad.pass, Some(false));
        let missing = Row::new(
            "f",
            "Hz",
            None,
            Some(1.0),
            Some(0.005),
            Comparison::Verification,
            "",
        );
        assert_eq!(missing.pass, Some(false));
        let info = Row::new(
            "f",
            "Hz",
            Some(2.0),
            Some(1.0),
            None,
            Comparison::Validation,
            "",
        );
        assert_eq!(info.pass, None);
        let r = Report::new(vec![CaseReport {
            case: "x".into(),
            metrics: vec![ok, info],
        }]);
        assert!(r.all_pass);
        let j = serde_json::to_value(&r).unwrap();
        assert_eq!(j["cases"][0]["metrics"][0]["comparison"], "verification");
        assert!(j["cases"][0]["metrics"][1]["tolerance"].is_null());
        assert!(j["cases"][0]["metrics"][1]["pass"].is_null());
        assert_eq!(j["cases"][0]["metrics"][0]["pass"], true);
    }
}
