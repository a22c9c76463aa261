//! Directional survey input: CSV with measured depth, inclination and azimuth.
//!
//! Format: one header row naming the columns, then one station per row. Columns are found
//! by name (case-insensitive, any order, extra columns ignored): `md` (also `md_m`, `md_ft`,
//! `md (m)`, `md [ft]`), `inc` (or `inclination`, `inc_deg`), `azi` (or `azimuth`, `az`,
//! `azi_deg`). Angles are in degrees; depth is in metres unless the md header or the caller
//! says feet. Blank lines and lines starting with `#` are skipped.
//!
//! Hand-parsed rather than with the `csv` crate: the columns are plain numbers (no quoting or
//! embedded commas to handle), every error must name the file line anyway, and the parser is
//! a few lines; a dependency would add nothing here.

use std::path::Path;

use super::error::{WellError, read_file};

/// Metres per international foot.
pub const METRES_PER_FOOT: f64 = 0.3048;

/// One survey station, SI: md in metres, angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurveyStation {
    /// Measured depth along the hole (m).
    pub md: f64,
    /// Inclination from vertical (rad), in `[0, pi]`.
    pub inc: f64,
    /// Azimuth clockwise from north (rad), in `[0, 2 pi]`.
    pub azi: f64,
}

impl SurveyStation {
    /// A station from md (m) and angles in degrees.
    pub fn from_degrees(md: f64, inc_deg: f64, azi_deg: f64) -> Self {
        Self {
            md,
            inc: inc_deg.to_radians(),
            azi: azi_deg.to_radians(),
        }
    }
}

/// Unit of the measured-depth column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DepthUnit {
    /// Metres.
    #[value(name = "m")]
    Metre,
    /// International feet (0.3048 m).
    #[value(name = "ft")]
    Foot,
}

impl DepthUnit {
    fn symbol(self) -> &'static str {
        match self {
            DepthUnit::Metre => "m",
            DepthUnit::Foot => "ft",
        }
    }

    fn metres(self) -> f64 {
        match self {
            DepthUnit::Metre => 1.0,
            DepthUnit::Foot => METRES_PER_FOOT,
        }
    }
}

/// Reads and validates a survey CSV file; see [`parse_survey_csv`].
pub fn read_survey_csv(
    file: &Path,
    unit: Option<DepthUnit>,
) -> Result<Vec<SurveyStation>, WellError> {
    parse_survey_csv(&read_file(file)?, file, unit)
}

/// Which column holds what, and the depth unit the md header declares.
struct Columns {
    md: usize,
    inc: usize,
    azi: usize,
    header_unit: Option<DepthUnit>,
}

/// Finds the md/inc/azi columns in a header row.
fn parse_header(header: &str) -> Result<Columns, String> {
    let (mut md, mut inc, mut azi, mut header_unit) = (None, None, None, None);
    for (i, raw) in header.split(',').enumerate() {
        let name: String = raw
            .trim()
            .to_ascii_lowercase()
            .chars()
            .filter(|c| !matches!(c, ' ' | '(' | ')' | '[' | ']' | '_'))
            .collect();
        let slot = match name.as_str() {
            "md" => &mut md,
            "mdm" => {
                header_unit = Some(DepthUnit::Metre);
                &mut md
            }
            "mdft" => {
                header_unit = Some(DepthUnit::Foot);
                &mut md
            }
            "inc" | "incdeg" | "inclination" | "inclinationdeg" => &mut inc,
            "azi" | "azideg" | "az" | "azimuth" | "azimuthdeg" => &mut azi,
            _ => continue,
        };
        if slot.replace(i).is_some() {
            return Err(format!("column `{}` appears twice", raw.trim()));
        }
    }
    let missing = |what: &str| format!("header has no `{what}` column (found `{header}`)");
    Ok(Columns {
        md: md.ok_or_else(|| missing("md"))?,
        inc: inc.ok_or_else(|| missing("inc"))?,
        azi: azi.ok_or_else(|| missing("azi"))?,
        header_unit,
    })
}

/// Parses survey CSV text (see the module doc). `unit` overrides a header without a unit and
/// must agree with a header that has one. Checks: at least two stations, the first at the
/// surface (md = 0), md strictly increasing, inclination within 0 to 180 degrees, azimuth
/// within 0 to 360 degrees; each error names the 1-based file line.
pub fn parse_survey_csv(
    text: &str,
    file: &Path,
    unit: Option<DepthUnit>,
) -> Result<Vec<SurveyStation>, WellError> {
    let err = |line: usize, reason: String| WellError::Survey {
        file: file.to_path_buf(),
        line,
        reason,
    };
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = rows
        .next()
        .ok_or_else(|| err(1, "empty survey: no header row".into()))?;
    let cols = parse_header(header).map_err(|r| err(header_line, r))?;
    let unit = match (unit, cols.header_unit) {
        (Some(a), Some(b)) if a != b => {
            return Err(err(
                header_line,
                format!(
                    "header declares md in {} but --depth-unit {} was given",
                    b.symbol(),
                    a.symbol()
                ),
            ));
        }
        (a, b) => a.or(b).unwrap_or(DepthUnit::Metre),
    };
    let n_cols = cols.md.max(cols.inc).max(cols.azi) + 1;

    // One station per remaining line at most: reserve once (a 10,000-station survey would
    // otherwise regrow the vector 14 times).
    let mut stations: Vec<SurveyStation> = Vec::with_capacity(text.lines().count());
    // Only the three used columns are kept (trimmed, parsed); the rest are counted.
    let wanted = [cols.md, cols.inc, cols.azi];
    for (line, row) in rows {
        let mut picked = [""; 3];
        let mut count = 0;
        for (i, field) in row.split(',').enumerate() {
            for (slot, &w) in picked.iter_mut().zip(&wanted) {
                if w == i {
                    *slot = field.trim();
                }
            }
            count = i + 1;
        }
        if count < n_cols {
            return Err(err(
                line,
                format!("{count} columns, the header needs {n_cols}"),
            ));
        }
        let num = |field: &str, name: &str| -> Result<f64, WellError> {
            let v: f64 = field
                .parse()
                .map_err(|_| err(line, format!("{name} `{field}` is not a number")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(err(line, format!("{name} is not finite")))
            }
        };
        let md = num(picked[0], "md")? * unit.metres();
        let inc = num(picked[1], "inc")?;
        let azi = num(picked[2], "azi")?;
        if !(0.0..=180.0).contains(&inc) {
            return Err(err(line, format!("inc {inc} deg is outside 0 to 180 deg")));
        }
        if !(0.0..=360.0).contains(&azi) {
            return Err(err(line, format!("azi {azi} deg is outside 0 to 360 deg")));
        }
        match stations.last() {
            None if md != 0.0 => {
                return Err(err(
                    line,
                    format!(
                        "the first station must be at the surface (md = 0), got {md} m; \
                         add a tie-in row"
                    ),
                ));
            }
            Some(prev) if md <= prev.md => {
                return Err(err(
                    line,
                    format!("md {md} m does not increase (previous {} m)", prev.md),
                ));
            }
            _ => {}
        }
        stations.push(SurveyStation::from_degrees(md, inc, azi));
    }
    if stations.len() < 2 {
        return Err(err(
            header_line,
            format!("{} station(s); a survey needs at least 2", stations.len()),
        ));
    }
    Ok(stations)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Vec<SurveyStation>, WellError> {
        parse_survey_csv(text, Path::new("s.csv"), None)
    }

    fn line_of(e: WellError) -> usize {
        match e {
            WellError::Survey { line, .. } => line,
            other => panic!("not a survey error: {other}"),
        }
    }

    #[test]
    fn reads_columns_in_any_order_and_feet() {
        let s = parse("# comment\nazimuth, Inc, MD (ft)\n0,0,0\n\n90,10,1000\n").unwrap();
        assert_eq!(s.len(), 2);
        // 1000 ft = 304.8 m exactly by definition of the international foot.
        assert_eq!(s[1].md, 304.8);
        assert_eq!(s[1].inc, 10f64.to_radians());
        assert_eq!(s[1].azi, 90f64.to_radians());
    }

    #[test]
    fn unit_flag_applies_to_bare_md_and_must_agree_with_header() {
        let t = "md,inc,azi\n0,0,0\n100,0,0\n";
        let s = parse_survey_csv(t, Path::new("s"), Some(DepthUnit::Foot)).unwrap();
        assert_eq!(s[1].md, 30.48);
        let t = "md_m,inc,azi\n0,0,0\n100,0,0\n";
        let e = parse_survey_csv(t, Path::new("s"), Some(DepthUnit::Foot)).unwrap_err();
        assert_eq!(line_of(e), 1);
    }

    #[test]
    fn bad_rows_name_their_line() {
        // md not increasing on line 4.
        assert_eq!(
            line_of(parse("md,inc,azi\n0,0,0\n10,1,0\n10,2,0\n").unwrap_err()),
            4
        );
        // inclination out of range on line 3.
        assert_eq!(
            line_of(parse("md,inc,azi\n0,0,0\n10,181,0\n").unwrap_err()),
            3
        );
        // missing column in the header.
        let e = parse("md,inc\n0,0\n10,1\n").unwrap_err();
        assert!(e.to_string().contains("no `azi` column"), "{e}");
        // short row, after a comment line that still counts in the numbering.
        assert_eq!(
            line_of(parse("md,inc,azi\n# x\n0,0,0\n10,1\n").unwrap_err()),
            4
        );
        // not a number.
        assert_eq!(
            line_of(parse("md,inc,azi\n0,0,0\n10,x,0\n").unwrap_err()),
            3
        );
        // first station below the surface.
        assert_eq!(
            line_of(parse("md,inc,azi\n5,0,0\n10,1,0\n").unwrap_err()),
            2
        );
        // a single station.
        assert_eq!(line_of(parse("md,inc,azi\n0,0,0\n").unwrap_err()), 1);
    }
}
