//! The run-size guards from the command line (`docs/scenario.md`, "Run-size guards"): an input
//! whose estimate passes a bound exits 2 before anything is built, naming the file, the key or
//! flag, the estimate and the bound, and the flag that lifts it.

mod common;

use std::path::Path;

use common::rackdrill;

/// Exit code and stderr of a run.
fn refused(args: &[&str]) -> (Option<i32>, String) {
    let out = rackdrill(args);
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Asserts exit code 2 and that stderr holds every part.
fn assert_refused(args: &[&str], parts: &[&str]) {
    let (code, err) = refused(args);
    assert_eq!(code, Some(2), "{args:?}: {err}");
    for part in parts {
        assert!(err.contains(part), "{args:?}: `{part}` not in: {err}");
    }
}

/// A copy of a shipped scenario with `drillstring.elements` set to `n`, in `dir`.
fn with_elements(dir: &Path, shipped: &str, n: usize) -> String {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets/scenarios")
            .join(shipped),
    )
    .unwrap();
    let mut done = false;
    let edited: Vec<String> = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("elements =") {
                done = true;
                format!("elements = {n}")
            } else {
                l.to_owned()
            }
        })
        .collect();
    assert!(done, "{shipped} has an elements line");
    let path = dir.join(shipped);
    std::fs::write(&path, edited.join("\n")).unwrap();
    path.display().to_string()
}

#[test]
fn millimetre_segments_of_the_shipped_survey_exit_2_with_the_memory() {
    assert_refused(
        &[
            "torque-drag",
            "--survey",
            "assets/wells/example_survey.csv",
            "--string",
            "assets/wells/example_string.toml",
            "--model",
            "prototype",
            "--segment-length",
            "0.001",
        ],
        &[
            "assets/wells/example_survey.csv: --segment-length: the 3D string needs about 29.9 GiB",
            "4.28e6 segments x 7.3 KiB",
            "above the bound of 4 GiB",
            "--allow-large runs it anyway",
        ],
    );
}

#[test]
fn elements_far_past_the_bound_exit_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let file = with_elements(dir.path(), "tripping_out.toml", 100_000);
    for model in ["analytical", "prototype", "both"] {
        assert_refused(
            &["run", &file, "--model", model],
            &[
                &format!("{file}: drillstring.elements: "),
                "need",
                "body-steps",
                "above the bound of 1.00e10 body-steps",
                "--allow-large runs it anyway",
            ],
        );
    }
    let file = with_elements(dir.path(), "tripping_out_drawworks.toml", 100_000);
    assert_refused(
        &["compare-rigs", "--tripping", &file],
        &[
            &format!("{file}: drillstring.elements: "),
            "dense matrices",
            "above the bound of 4 GiB",
        ],
    );
}

#[test]
fn a_duration_far_past_the_bound_exits_2_naming_the_flag() {
    assert_refused(
        &["run", "--duration", "1e9"],
        &[
            "assets/scenarios/tripping_out.toml: --duration: the analytical chain needs about",
            "TiB",
            "a record of 1.00e11 samples x 15 channels x 8 B",
            "above the bound of 4 GiB; --allow-large runs it anyway",
        ],
    );
    assert_refused(
        &["run", "--model", "prototype", "--duration", "1e9"],
        &["--duration: the prototype needs about", "above the bound"],
    );
    assert_refused(
        &[
            "run",
            "assets/scenarios/vertical_stick_slip.toml",
            "--duration",
            "1e8",
        ],
        &[
            "vertical_stick_slip.toml: --duration: the coupled BHA model needs about",
            "above the bound",
        ],
    );
    assert_refused(
        &["compare-wells", "--duration", "1e8"],
        &[
            "--duration: the coupled BHA model needs about",
            "--allow-large",
        ],
    );
}

/// `--allow-large` lifts the guard: the compare-rigs drilling run past the memory bound with a
/// duration short of its step time gets past the guard to the comparison's own check, which
/// answers at once.
#[test]
fn allow_large_lifts_the_guard() {
    let dir = tempfile::tempdir().unwrap();
    let file = with_elements(dir.path(), "drilling_start_drawworks.toml", 100_000);
    let args = ["compare-rigs", "--drilling", &file, "--duration", "10"];
    assert_refused(
        &args,
        &["drillstring.elements: ", "above the bound of 4 GiB"],
    );
    let (code, err) = refused(&[&args[..], &["--allow-large"]].concat());
    assert_eq!(code, Some(2), "{err}");
    assert!(!err.contains("above the bound"), "{err}");
    assert!(err.contains("must exceed wob_control.step_time"), "{err}");
    // The flag is accepted where the guards are and a run within the bounds is untouched.
    let ok = rackdrill(&["run", "--duration", "1", "--allow-large", "--json"]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
}
