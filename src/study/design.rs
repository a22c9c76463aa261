//! The points of a design study: which scenario keys vary and the value of each at every
//! point, from a grid (`--set KEY=MIN:MAX:N`, `--set KEY=A,B,C`) or from a table of points
//! (`--points FILE.csv`, a design of experiments), and how a point's values are written into
//! the scenario's TOML (`docs/scale-out.md`, "Design studies").

use std::path::Path;

use toml::{Table, Value};

use crate::error::Error;
use crate::input::InputError;

/// How one key varies over a grid.
#[derive(Debug, Clone, PartialEq)]
pub enum AxisSpec {
    /// `n` evenly spaced numbers from `lo` to `hi`, both included (`[lo]` when `n == 1`).
    Range {
        /// First value.
        lo: f64,
        /// Last value.
        hi: f64,
        /// Number of values.
        n: usize,
    },
    /// These values, in this order (numbers, strings or booleans, as TOML reads them).
    List(Vec<Value>),
}

impl AxisSpec {
    /// Parses the right-hand side of `--set KEY=SPEC`: `MIN:MAX:N`, or a comma-separated list
    /// whose items are TOML values (`4`, `0.25`, `true`) or, when they do not read as TOML,
    /// strings (`pi`, `tooth_contact`).
    pub fn parse(spec: &str) -> Result<Self, String> {
        if spec.contains(':') {
            let parts: Vec<&str> = spec.split(':').collect();
            let [lo, hi, n] = parts.as_slice() else {
                return Err(format!("`{spec}`: a range is MIN:MAX:N, e.g. 0.2:0.6:5"));
            };
            let num = |what: &str, v: &str| {
                v.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("`{spec}`: {what} `{v}` is not a finite number"))
            };
            let (lo, hi) = (num("MIN", lo)?, num("MAX", hi)?);
            let n: usize = n
                .trim()
                .parse()
                .map_err(|_| format!("`{spec}`: N `{n}` is not a whole number"))?;
            if n == 0 {
                return Err(format!("`{spec}`: N must be at least 1"));
            }
            if hi < lo {
                return Err(format!("`{spec}`: MAX is below MIN"));
            }
            return Ok(AxisSpec::Range { lo, hi, n });
        }
        let items: Vec<Value> = spec.split(',').map(|s| cell_value(s.trim())).collect();
        if items
            .iter()
            .any(|v| matches!(v, Value::String(s) if s.is_empty()))
        {
            return Err(format!("`{spec}`: an empty value in the list"));
        }
        Ok(AxisSpec::List(items))
    }
}

/// One text cell (a `--set` list item, a `--points` cell, a CSV key column) as a TOML value:
/// an integer, a float, a boolean, or else the text as a string.
pub fn cell_value(text: &str) -> Value {
    toml::from_str::<Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .filter(|v| !matches!(v, Value::Table(_) | Value::Array(_) | Value::Datetime(_)))
        .unwrap_or_else(|| Value::String(text.to_owned()))
}

/// A value as a study's CSV writes it: integers and floats as the shortest decimal that reads
/// back as the same number (Rust's `Display`), strings and booleans as they are.
pub fn format_value(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Integer(i) => i.to_string(),
        Value::Float(f) => f.to_string(),
        Value::Boolean(b) => b.to_string(),
        other => other.to_string(),
    }
}

/// One key of a grid and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted scenario key (`rig.engaged_motors`).
    pub key: String,
    /// Its values, in grid order.
    pub values: Vec<Value>,
}

/// The points of a study: `points[i][k]` is key `k`'s value at point `i` (0-based, the
/// `point` column of the output). A grid keeps its axes, for the maps of `--rerun`.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// Dotted scenario keys, in column order.
    pub keys: Vec<String>,
    /// The values at each point, in point order.
    pub points: Vec<Vec<Value>>,
    /// The axes, when the design is a grid (`None` for a table of points).
    pub axes: Option<Vec<Axis>>,
}

impl Design {
    /// The grid of `axes` over the scenario `base` (its parsed TOML): every combination, the
    /// first axis outermost, the last varying fastest. Each value takes the type of the key
    /// in `base` ([`typed`]: integers stay integers). `file` names the scenario in errors.
    pub fn grid(base: &Table, file: &Path, axes: &[(String, AxisSpec)]) -> Result<Self, Error> {
        if axes.is_empty() {
            return Err(Error::Usage(
                "a study needs at least one --set KEY=MIN:MAX:N (or --points FILE.csv)".into(),
            ));
        }
        let axes = axes
            .iter()
            .map(|(key, spec)| {
                check_key(base, file, key)?;
                let values = match spec {
                    AxisSpec::Range { lo, hi, n } => range_values(base, file, key, *lo, *hi, *n)?,
                    AxisSpec::List(items) => items
                        .iter()
                        .map(|v| typed(base, file, key, v.clone()))
                        .collect::<Result<Vec<_>, _>>()?,
                };
                Ok(Axis {
                    key: key.clone(),
                    values,
                })
            })
            .collect::<Result<Vec<Axis>, Error>>()?;
        let mut points: Vec<Vec<Value>> = vec![Vec::new()];
        for axis in &axes {
            points = points
                .into_iter()
                .flat_map(|p| {
                    axis.values.iter().map(move |v| {
                        let mut q = p.clone();
                        q.push(v.clone());
                        q
                    })
                })
                .collect();
        }
        Ok(Self {
            keys: axes.iter().map(|a| a.key.clone()).collect(),
            points,
            axes: Some(axes),
        })
    }

    /// The design of a table of points (`--points FILE.csv`): a header of dotted keys, then
    /// one row per point, each cell a value of its column's key ([`cell_value`], typed as the
    /// key in `base`). `table` names the CSV in errors, `scenario` the scenario file.
    pub fn from_csv(base: &Table, scenario: &Path, table: &Path) -> Result<Self, Error> {
        let bad =
            |key: String, reason: String| Error::from(InputError::invalid(table, key, reason));
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_path(table)
            .map_err(|e| bad("header".into(), e.to_string()))?;
        let keys: Vec<String> = reader
            .headers()
            .map_err(|e| bad("header".into(), e.to_string()))?
            .iter()
            .map(str::to_owned)
            .collect();
        if keys.is_empty() || keys.iter().any(String::is_empty) {
            return Err(bad(
                "header".into(),
                "needs one dotted scenario key per column".into(),
            ));
        }
        for key in &keys {
            check_key(base, scenario, key)?;
        }
        let mut points = Vec::new();
        for (i, record) in reader.records().enumerate() {
            let line = format!("line {}", i + 2);
            let record = record.map_err(|e| bad(line.clone(), e.to_string()))?;
            if record.len() != keys.len() {
                return Err(bad(
                    line,
                    format!("has {} cells, the header {}", record.len(), keys.len()),
                ));
            }
            let values = keys
                .iter()
                .zip(record.iter())
                .map(|(key, cell)| {
                    if cell.is_empty() {
                        return Err(bad(line.clone(), format!("no value of {key}")));
                    }
                    typed(base, scenario, key, cell_value(cell))
                })
                .collect::<Result<Vec<_>, _>>()?;
            points.push(values);
        }
        if points.is_empty() {
            return Err(bad("rows".into(), "no point after the header".into()));
        }
        Ok(Self {
            keys,
            points,
            axes: None,
        })
    }

    /// The scenario of point `i`: `base` with each key set to the point's value.
    pub fn apply(&self, base: &Table, i: usize) -> Table {
        let mut t = base.clone();
        for (key, v) in self.keys.iter().zip(&self.points[i]) {
            set(&mut t, key, v.clone());
        }
        t
    }
}

/// The value at a dotted key of a TOML table, if it is there.
pub fn lookup<'a>(t: &'a Table, key: &str) -> Option<&'a Value> {
    let mut parts = key.split('.');
    let mut v = t.get(parts.next()?)?;
    for p in parts {
        v = v.as_table()?.get(p)?;
    }
    Some(v)
}

/// A key is usable when it is dotted words and none of its parents in `base` is a value
/// other than a table (`rig.pinions.count` under `pinions = 8` is rejected).
fn check_key(base: &Table, file: &Path, key: &str) -> Result<(), Error> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(bad_key(
            file,
            key,
            "is not a dotted scenario key (rig.engaged_motors)".into(),
        ));
    }
    for n in 1..parts.len() {
        let parent = parts[..n].join(".");
        if let Some(v) = lookup(base, &parent)
            && !v.is_table()
        {
            return Err(bad_key(
                file,
                key,
                format!("{parent} is a {}, not a table", v.type_str()),
            ));
        }
    }
    if let Some(v) = lookup(base, key)
        && v.is_table()
    {
        return Err(bad_key(
            file,
            key,
            "is a table; give one of its keys".into(),
        ));
    }
    Ok(())
}

/// `v` in the type of `key` in `base`: an integral float for an integer key becomes an
/// integer (a fractional one is an error), an integer for a float key a float; a key that
/// `base` does not set keeps `v`'s own type.
pub fn typed(base: &Table, file: &Path, key: &str, v: Value) -> Result<Value, Error> {
    Ok(match (lookup(base, key), v) {
        (Some(Value::Integer(_)), Value::Float(f)) => {
            if !is_whole(f) {
                return Err(bad_key(file, key, format!("is a whole number, got {f}")));
            }
            Value::Integer(f.round() as i64)
        }
        (Some(Value::Float(_)), Value::Integer(i)) => Value::Float(i as f64),
        (_, v) => v,
    })
}

/// The values of `KEY=lo:hi:n`: integers when the key is an integer in `base`, or is not in
/// it and every value is whole; else floats. A fractional value of an integer key is an error
/// naming the key and the range.
fn range_values(
    base: &Table,
    file: &Path,
    key: &str,
    lo: f64,
    hi: f64,
    n: usize,
) -> Result<Vec<Value>, Error> {
    let xs = crate::bha::sweep::linspace(lo, hi, n);
    let integer = match lookup(base, key) {
        Some(Value::Integer(_)) => true,
        Some(_) => false,
        None => xs.iter().all(|x| is_whole(*x)),
    };
    if !integer {
        return Ok(xs.into_iter().map(Value::Float).collect());
    }
    if let Some(x) = xs.iter().find(|x| !is_whole(**x)) {
        return Err(bad_key(
            file,
            key,
            format!(
                "is a whole number, and {lo}:{hi}:{n} gives {x}; choose N so that the step is whole"
            ),
        ));
    }
    Ok(xs
        .iter()
        .map(|x| Value::Integer(x.round() as i64))
        .collect())
}

/// Whether `x` is a whole number to rounding (1e-9 of its size): the integral values of a
/// range such as `4:8:3`, computed in floating point.
fn is_whole(x: f64) -> bool {
    (x - x.round()).abs() <= 1e-9 * x.abs().max(1.0)
}

/// Sets a dotted key, creating the tables on its path (a design's keys are checked first by
/// [`check_key`]).
pub fn set(t: &mut Table, key: &str, v: Value) {
    let (parents, last) = key
        .rsplit_once('.')
        .map_or((None, key), |(p, l)| (Some(p), l));
    let mut at = t;
    for p in parents.into_iter().flat_map(|p| p.split('.')) {
        let entry = at
            .entry(p.to_owned())
            .or_insert_with(|| Value::Table(Table::new()));
        if !entry.is_table() {
            *entry = Value::Table(Table::new());
        }
        at = entry.as_table_mut().expect("made a table above");
    }
    at.insert(last.to_owned(), v);
}

fn bad_key(file: &Path, key: &str, reason: String) -> Error {
    InputError::invalid(file, key, reason).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Table {
        toml::from_str("[rig]\nengaged_motors = 4\n[operation]\nhoisting_speed = 0.5\n").unwrap()
    }

    #[test]
    fn integers_stay_integers_and_the_first_key_is_outermost() {
        let axes = [
            (
                "rig.engaged_motors".to_owned(),
                AxisSpec::parse("4:8:3").unwrap(),
            ),
            (
                "operation.hoisting_speed".to_owned(),
                AxisSpec::parse("0.2:0.6:2").unwrap(),
            ),
        ];
        let d = Design::grid(&base(), Path::new("s.toml"), &axes).unwrap();
        assert_eq!(d.points.len(), 6);
        assert_eq!(d.points[0], [Value::Integer(4), Value::Float(0.2)]);
        assert_eq!(d.points[1], [Value::Integer(4), Value::Float(0.6)]);
        assert_eq!(d.points[5], [Value::Integer(8), Value::Float(0.6)]);
        let t = d.apply(&base(), 3);
        assert_eq!(lookup(&t, "rig.engaged_motors"), Some(&Value::Integer(6)));
        assert_eq!(
            lookup(&t, "operation.hoisting_speed"),
            Some(&Value::Float(0.6))
        );
    }

    #[test]
    fn bad_specs_and_keys_say_why() {
        let e = Design::grid(
            &base(),
            Path::new("s.toml"),
            &[(
                "rig.engaged_motors".into(),
                AxisSpec::parse("4:8:4").unwrap(),
            )],
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("s.toml") && e.contains("rig.engaged_motors") && e.contains("whole"),
            "{e}"
        );
        let e = Design::grid(
            &base(),
            Path::new("s.toml"),
            &[(
                "rig.engaged_motors.x".into(),
                AxisSpec::parse("1,2").unwrap(),
            )],
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("rig.engaged_motors is a integer") || e.contains("not a table"),
            "{e}"
        );
        for (spec, why) in [
            ("1:2", "MIN:MAX:N"),
            ("1:x:3", "MAX"),
            ("2:1:3", "below"),
            ("1:2:0", "at least 1"),
        ] {
            assert!(AxisSpec::parse(spec).unwrap_err().contains(why), "{spec}");
        }
        assert_eq!(
            AxisSpec::parse("pi,stiff").unwrap(),
            AxisSpec::List(vec![
                Value::String("pi".into()),
                Value::String("stiff".into())
            ])
        );
    }
}
