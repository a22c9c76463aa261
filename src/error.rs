//! Errors that reach the user: each names the file, the key or item, and the reason.

use std::path::PathBuf;

/// Top-level error of a rackdrill command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input file: scenario, string or BHA TOML (exit code 2).
    #[error(transparent)]
    Input(#[from] crate::input::InputError),
    /// A simulation that went unstable or could not be integrated (exit code 1).
    #[error("simulation stopped: {0}")]
    Integration(#[from] crate::integrate::IntegrationError),
    /// Output could not be written (exit code 1).
    #[error("{path}: cannot write: {source}")]
    Output {
        /// The output file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Bad well survey, profile or string input (exit code 2).
    #[error(transparent)]
    Well(#[from] crate::well::WellError),
    /// A coupled-BHA scenario is bad (exit code 2) or its simulation stopped (exit code 1).
    #[error(transparent)]
    Bha(#[from] crate::bha::BhaError),
    /// A request that this scenario cannot answer (exit code 2).
    #[error("{0}")]
    Usage(String),
    /// The virtual prototype could not be built (exit code 2) or went unstable (exit code 1).
    #[error(transparent)]
    Prototype(#[from] crate::prototype::PrototypeError),
    /// A run whose estimated memory, steps or work passes the run-size bounds, refused before
    /// it starts (exit code 2; `docs/scenario.md`, "Run-size guards").
    #[error(transparent)]
    TooLarge(#[from] crate::budget::Overrun),
}

impl Error {
    /// Process exit code: 2 for bad input, 1 for failures while running.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(_) | Error::Well(_) | Error::Usage(_) | Error::TooLarge(_) => 2,
            Error::Integration(_) | Error::Output { .. } => 1,
            Error::Bha(e) => match e {
                crate::bha::BhaError::Simulation(_) => 1,
                crate::bha::BhaError::Input(_) | crate::bha::BhaError::Well(_) => 2,
            },
            Error::Prototype(e) => match e {
                crate::prototype::PrototypeError::Unstable { .. }
                | crate::prototype::PrototypeError::UrdfWrite(_) => 1,
                _ => 2,
            },
        }
    }
}

/// An error taken apart for callers that handle it in code rather than print it (the Python
/// binding's exceptions, `docs/python.md`): the input file, the key or item in it, and the
/// reason, each where the error has one. `Display` of [`Error`] gives the whole message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Detail {
    /// The file the error is about.
    pub file: Option<PathBuf>,
    /// The dotted key (`drillstring.pipe_od`), the line of a survey CSV (`line 4`), the
    /// station and field of a WITSML trajectory (`station 3 (md 60 m): incl`), or the
    /// parameter of a built model.
    pub key: Option<String>,
    /// Why the input is rejected or the run stopped.
    pub reason: String,
}

impl Detail {
    fn reason(reason: impl ToString) -> Self {
        Self {
            file: None,
            key: None,
            reason: reason.to_string(),
        }
    }
}

fn input_detail(e: &crate::input::InputError) -> Detail {
    use crate::input::InputError;
    match e {
        InputError::Io { file, source } => Detail {
            file: Some(file.clone()),
            key: None,
            reason: format!("cannot read: {source}"),
        },
        InputError::Invalid { file, key, reason } => Detail {
            // Input built in code has no file.
            file: (!file.as_os_str().is_empty()).then(|| file.clone()),
            key: Some(key.clone()),
            reason: reason.clone(),
        },
    }
}

fn well_detail(e: &crate::well::WellError) -> Detail {
    use crate::well::WellError;
    match e {
        WellError::Input(i) => input_detail(i),
        WellError::Survey { file, line, reason } => Detail {
            file: Some(file.clone()),
            key: Some(format!("line {line}")),
            reason: reason.clone(),
        },
        WellError::Trajectory {
            file,
            station,
            md,
            field,
            reason,
        } => {
            let place = crate::well::error::place(*station, *md, field.as_deref());
            let key = place.trim_end_matches(": ");
            Detail {
                file: Some(file.clone()),
                key: (!key.is_empty()).then(|| key.to_owned()),
                reason: reason.clone(),
            }
        }
        WellError::Mismatch(reason) => Detail::reason(reason),
    }
}

impl Error {
    /// The file, key and reason of the error ([`Detail`]).
    pub fn detail(&self) -> Detail {
        use crate::bha::BhaError;
        use crate::prototype::PrototypeError;
        match self {
            Error::Input(e) => input_detail(e),
            Error::Well(e) | Error::Bha(BhaError::Well(e)) => well_detail(e),
            Error::Bha(BhaError::Input(e)) => input_detail(e),
            Error::Output { path, source } => Detail {
                file: Some(path.clone()),
                key: None,
                reason: format!("cannot write: {source}"),
            },
            Error::Prototype(PrototypeError::Urdf(e)) => Detail {
                file: Some(e.file.clone()),
                key: None,
                reason: e.kind.to_string(),
            },
            Error::Prototype(PrototypeError::Parameter {
                name,
                value,
                reason,
            }) => Detail {
                file: None,
                key: Some((*name).to_owned()),
                reason: format!("{reason} (value {value})"),
            },
            Error::Prototype(PrototypeError::Gear(crate::gear::GearError::Geometry {
                field,
                reason,
            })) => Detail {
                file: None,
                key: Some(format!("gear.{field}")),
                reason: reason.clone(),
            },
            Error::TooLarge(o) => Detail {
                file: o.file.clone(),
                key: Some(o.key.clone()),
                reason: o.reason.clone(),
            },
            Error::Integration(_)
            | Error::Bha(BhaError::Simulation(_))
            | Error::Usage(_)
            | Error::Prototype(_) => Detail::reason(self),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::input::InputError;
    use crate::well::WellError;

    #[test]
    fn detail_names_file_key_and_reason_as_the_message_does() {
        let e = Error::from(InputError::invalid(
            Path::new("s.toml"),
            "drillstring.pipe_od",
            "must be positive",
        ));
        let d = e.detail();
        assert_eq!(d.file.as_deref(), Some(Path::new("s.toml")));
        assert_eq!(d.key.as_deref(), Some("drillstring.pipe_od"));
        assert_eq!(d.reason, "must be positive");
        assert_eq!(
            e.to_string(),
            "s.toml: key `drillstring.pipe_od`: must be positive"
        );

        let e = Error::from(WellError::Trajectory {
            file: "t.xml".into(),
            station: Some(3),
            md: Some(60.0),
            field: Some("incl".into()),
            reason: "not a number".into(),
        });
        let d = e.detail();
        assert_eq!(d.key.as_deref(), Some("station 3 (md 60 m): incl"));
        assert_eq!(
            e.to_string(),
            "t.xml: station 3 (md 60 m): incl: not a number"
        );

        let e = Error::from(WellError::Survey {
            file: "w.csv".into(),
            line: 4,
            reason: "md goes back".into(),
        });
        assert_eq!(e.detail().key.as_deref(), Some("line 4"));
        // A message without a file or key keeps the whole message as its reason.
        let e = Error::Usage("unknown case `x`".into());
        assert_eq!(e.detail(), Detail::reason("unknown case `x`"));
    }
}
