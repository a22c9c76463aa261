//! A study's results as a table, one row per point, and its CSV file: written a row at a time
//! as points finish (each row flushed to the operating system, so a killed study loses only
//! the points still running), read back by `--resume`, and rewritten in point order when the
//! study ends (`docs/scale-out.md`, "Resuming").
//!
//! The columns: `point` (the 0-based index in the design), the design's keys, one column per
//! metric written `name [unit]`, and `error` (empty, or the diagnostic of a point whose run
//! failed, on one line). Numbers are written as the shortest decimal that reads back as the
//! same `f64`, so a resumed study's file is byte for byte the uninterrupted one's.

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use serde_json::{Map, Value as Json, json};

use super::design::{Design, format_value};
use super::{Cell, Row};
use crate::error::Error;
use crate::input::InputError;

/// One point's row: a value per metric column (`None`: the run has no value, or failed) and
/// the run's diagnostic if it failed.
#[derive(Debug, Clone, PartialEq)]
pub struct SheetRow {
    /// Values in the sheet's metric column order.
    pub values: Vec<Option<f64>>,
    /// The diagnostic of a failed run.
    pub error: Option<String>,
}

/// The results of a study so far: the metric columns `(name, unit)` (known once a point has
/// run to the end) and the rows by point index.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sheet {
    /// Metric columns, `(name, unit)`, in the runs' report order.
    pub metrics: Vec<(String, String)>,
    /// Rows by point index.
    pub rows: BTreeMap<usize, SheetRow>,
}

impl Sheet {
    /// Adds a finished point; the first point that ran to the end sets the metric columns.
    pub fn add(&mut self, row: &Row) {
        if self.metrics.is_empty()
            && let Ok(cells) = &row.outcome
        {
            self.metrics = cells
                .iter()
                .map(|c| (c.name.clone(), c.unit.clone()))
                .collect();
        }
        let (values, error) = match &row.outcome {
            Ok(cells) => (self.values_of(cells), None),
            Err(e) => (vec![None; self.metrics.len()], Some(one_line(e))),
        };
        self.rows.insert(row.point, SheetRow { values, error });
    }

    fn values_of(&self, cells: &[Cell]) -> Vec<Option<f64>> {
        self.metrics
            .iter()
            .map(|(name, _)| cells.iter().find(|c| &c.name == name).and_then(|c| c.value))
            .collect()
    }

    /// The value of metric `name` at point `i` (`None`: no such row or metric, or no value).
    pub fn value(&self, i: usize, name: &str) -> Option<f64> {
        let k = self.metrics.iter().position(|(n, _)| n == name)?;
        self.rows.get(&i).and_then(|r| r.values[k])
    }

    /// Rows that failed.
    pub fn failed(&self) -> usize {
        self.rows.values().filter(|r| r.error.is_some()).count()
    }

    /// The header line's fields.
    fn header(&self, design: &Design) -> Vec<String> {
        let mut h = vec!["point".to_owned()];
        h.extend(design.keys.iter().cloned());
        h.extend(self.metrics.iter().map(|(n, u)| format!("{n} [{u}]")));
        h.push("error".to_owned());
        h
    }

    /// One row's fields.
    fn fields(&self, design: &Design, i: usize, r: &SheetRow) -> Vec<String> {
        let mut f = vec![i.to_string()];
        f.extend(design.points[i].iter().map(format_value));
        f.extend(
            r.values
                .iter()
                .map(|v| v.map_or_else(String::new, |v| v.to_string())),
        );
        f.push(r.error.clone().unwrap_or_default());
        f
    }

    /// The whole sheet as CSV, rows in point order.
    pub fn to_csv(&self, design: &Design) -> String {
        let mut s = csv_line(&self.header(design));
        for (&i, r) in &self.rows {
            s.push_str(&csv_line(&self.fields(design, i, r)));
        }
        s
    }

    /// The rows as JSON objects `{"point", KEY: value, ..., METRIC: value | null, "error"}`,
    /// in point order (the `rows` of `sweep --json` and of the Python package's result).
    pub fn rows_json(&self, design: &Design) -> Vec<Json> {
        self.rows
            .iter()
            .map(|(&i, r)| {
                let mut o = Map::new();
                o.insert("point".into(), json!(i));
                for (k, v) in design.keys.iter().zip(&design.points[i]) {
                    o.insert(k.clone(), toml_to_json(v));
                }
                for ((name, _), v) in self.metrics.iter().zip(&r.values) {
                    o.insert(name.clone(), json!(v));
                }
                o.insert("error".into(), json!(r.error));
                Json::Object(o)
            })
            .collect()
    }
}

fn toml_to_json(v: &toml::Value) -> Json {
    match v {
        toml::Value::Integer(i) => json!(i),
        toml::Value::Float(f) => json!(f),
        toml::Value::Boolean(b) => json!(b),
        other => json!(format_value(other)),
    }
}

/// The diagnostic on one line: line breaks replaced by spaces, so that every point is one
/// line of the file (a shard join sorts lines; a torn line is the last one).
fn one_line(e: &str) -> String {
    e.replace(['\n', '\r'], " ")
}

/// Fields as one CSV line (quoted where they hold a comma or a quote), ending in `\n`.
fn csv_line(fields: &[String]) -> String {
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    w.write_record(fields).expect("writing to memory");
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("fields are UTF-8")
}

/// The study's CSV file, appended a row at a time.
#[derive(Debug)]
pub struct SheetFile {
    path: PathBuf,
    file: Option<std::fs::File>,
    /// Metric columns of the header on disk (`None`: no header written yet).
    written: Option<Vec<(String, String)>>,
}

impl SheetFile {
    /// A new file at `path` (written when the first row is known), or, with `resume`, the
    /// study already in it: its rows, checked against `design` (the same keys, each row's
    /// values those of its point), a torn last line (no line end: the process was killed
    /// while writing it) dropped. A missing file starts a new study.
    pub fn open(path: &Path, design: &Design, resume: bool) -> Result<(Self, Sheet), Error> {
        let fresh = Self {
            path: path.to_owned(),
            file: None,
            written: None,
        };
        if !resume || !path.exists() {
            return Ok((fresh, Sheet::default()));
        }
        let text = crate::input::read_text(path)?;
        // A torn last line is dropped; the file is cut back to the last whole line.
        let whole = text.rfind('\n').map_or("", |k| &text[..=k]);
        let sheet = parse(whole, path, design)?;
        if whole.len() < text.len() {
            std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .and_then(|f| f.set_len(whole.len() as u64))
                .map_err(|source| fresh.io_error(source))?;
        }
        let written = (!whole.is_empty()).then(|| sheet.metrics.clone());
        Ok((Self { written, ..fresh }, sheet))
    }

    /// Writes point `i`'s row of `sheet` (which holds it), flushed. Before the first point that
    /// ran to the end, nothing is written (the metric columns are not known yet); when they
    /// become known, the file is rewritten with them and every row so far.
    pub fn write_row(&mut self, sheet: &Sheet, design: &Design, i: usize) -> Result<(), Error> {
        if sheet.metrics.is_empty() {
            return Ok(());
        }
        if self.written.as_ref() != Some(&sheet.metrics) {
            return self.rewrite(sheet, design);
        }
        let line = csv_line(&sheet.fields(design, i, &sheet.rows[&i]));
        self.append(line.as_bytes())
    }

    /// An I/O error on the file, as the CLI reports it.
    fn io_error(&self, source: std::io::Error) -> Error {
        Error::Output {
            path: self.path.clone(),
            source,
        }
    }

    fn append(&mut self, bytes: &[u8]) -> Result<(), Error> {
        let written = match &mut self.file {
            Some(f) => f.write_all(bytes).and_then(|()| f.flush()),
            None => std::fs::OpenOptions::new()
                .append(true)
                .open(&self.path)
                .and_then(|mut f| {
                    f.write_all(bytes).and_then(|()| f.flush())?;
                    self.file = Some(f);
                    Ok(())
                }),
        };
        written.map_err(|source| self.io_error(source))
    }

    /// Replaces the file with the whole sheet in point order: written beside it and renamed
    /// over it, so that a kill leaves either the old file or the new one. A path that is not a
    /// regular file (`/dev/stdout`, a pipe) is written in place: a rename would replace it.
    pub fn rewrite(&mut self, sheet: &Sheet, design: &Design) -> Result<(), Error> {
        let text = sheet.to_csv(design);
        let written = if std::fs::metadata(&self.path).is_ok_and(|m| !m.is_file()) {
            std::fs::write(&self.path, text)
        } else {
            let mut tmp = self.path.clone().into_os_string();
            tmp.push(".part");
            let tmp = PathBuf::from(tmp);
            std::fs::write(&tmp, text).and_then(|()| std::fs::rename(&tmp, &self.path))
        };
        written.map_err(|source| self.io_error(source))?;
        self.file = None;
        self.written = Some(sheet.metrics.clone());
        Ok(())
    }
}

/// Reads a study's CSV back (`--resume`), checking it against the design.
fn parse(text: &str, path: &Path, design: &Design) -> Result<Sheet, Error> {
    let bad = |key: String, reason: String| Error::from(InputError::invalid(path, key, reason));
    let mut sheet = Sheet::default();
    if text.is_empty() {
        return Ok(sheet);
    }
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let header = match records.next() {
        Some(Ok(h)) => h,
        Some(Err(e)) => return Err(bad("header".into(), e.to_string())),
        None => return Ok(sheet),
    };
    let header: Vec<&str> = header.iter().collect();
    let nk = design.keys.len();
    let keys_ok = header.len() >= nk + 2
        && header[0] == "point"
        && header[1..=nk] == design.keys.iter().map(String::as_str).collect::<Vec<_>>()[..]
        && header.last() == Some(&"error");
    if !keys_ok {
        return Err(bad(
            "header".into(),
            format!(
                "is `{}`; this study writes point,{},...,error (resume a study with the same --set or --points)",
                header.join(","),
                design.keys.join(",")
            ),
        ));
    }
    for col in &header[nk + 1..header.len() - 1] {
        let (name, unit) = col
            .strip_suffix(']')
            .and_then(|c| c.rsplit_once(" ["))
            .ok_or_else(|| {
                bad(
                    "header".into(),
                    format!("column `{col}` is not `name [unit]`"),
                )
            })?;
        sheet.metrics.push((name.to_owned(), unit.to_owned()));
    }
    for (n, record) in records.enumerate() {
        let line = format!("line {}", n + 2);
        let record = record.map_err(|e| bad(line.clone(), e.to_string()))?;
        if record.len() != header.len() {
            return Err(bad(
                line,
                format!("has {} fields, the header {}", record.len(), header.len()),
            ));
        }
        let i: usize = record[0]
            .parse()
            .ok()
            .filter(|i| *i < design.points.len())
            .ok_or_else(|| {
                bad(
                    line.clone(),
                    format!("point `{}` is not a point of this study", &record[0]),
                )
            })?;
        for (k, key) in design.keys.iter().enumerate() {
            let want = format_value(&design.points[i][k]);
            if record[k + 1] != want {
                return Err(bad(
                    line.clone(),
                    format!(
                        "point {i} has {key} = {}, this study {want} (resume a study with the same --set or --points)",
                        &record[k + 1]
                    ),
                ));
            }
        }
        let values = (nk + 1..header.len() - 1)
            .map(|c| match &record[c] {
                "" => Ok(None),
                s => s.parse::<f64>().map(Some).map_err(|_| {
                    bad(
                        line.clone(),
                        format!("`{s}` in column {} is not a number", header[c]),
                    )
                }),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let error = Some(&record[header.len() - 1])
            .filter(|e| !e.is_empty())
            .map(str::to_owned);
        sheet.rows.insert(i, SheetRow { values, error });
    }
    Ok(sheet)
}
