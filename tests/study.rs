//! Design studies (`rackdrill sweep`, `crate::study`, docs/scale-out.md): any key of a rig
//! scenario, integer keys kept whole, a failing point as a row, and a study killed with
//! SIGKILL part-way and resumed giving the uninterrupted study's file byte for byte.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use common::{rackdrill, rackdrill_json};

/// The stick-slip map of the reference BHA scenario on a 4 x 2 grid of 30 s runs (the 20 s
/// transient included), one thread: eight points run one after another.
fn bha_study(out: &Path, resume: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rackdrill"));
    c.args([
        "sweep",
        "assets/scenarios/vertical_stick_slip.toml",
        "--speeds",
        "6:24:4",
        "--wobs",
        "60000:140000:2",
        "--duration",
        "30",
    ])
    .arg(if resume { "--resume" } else { "--out" })
    .arg(out)
    .current_dir(env!("CARGO_MANIFEST_DIR"))
    .env("RAYON_NUM_THREADS", "1");
    c
}

/// `rackdrill sweep` of the shipped tripping scenario with `args`, its CSV in `dir/out`: the
/// `--json` document.
fn rig_study(dir: &Path, out: &str, args: &[&str]) -> serde_json::Value {
    let out = dir.join(out);
    let mut all = vec![
        "sweep",
        "assets/scenarios/tripping_out.toml",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ];
    all.extend(args);
    rackdrill_json(&all)
}

#[test]
fn a_study_killed_part_way_resumes_to_the_uninterrupted_file() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole.csv");
    let done = bha_study(&whole, false).output().unwrap();
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let whole = std::fs::read_to_string(&whole).unwrap();
    assert_eq!(whole.lines().count(), 1 + 8, "{whole}");

    // Killed once two points are on disk: the header and at least two whole rows.
    let killed = dir.path().join("killed.csv");
    let mut child = bha_study(&killed, false).spawn().unwrap();
    let start = Instant::now();
    let rows = |p: &Path| std::fs::read_to_string(p).map_or(0, |t| t.lines().count());
    while rows(&killed) < 3 {
        assert!(
            start.elapsed() < Duration::from_secs(300),
            "no rows written"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    let before = std::fs::read_to_string(&killed).unwrap();
    let kept = before.lines().count() - 1;
    assert!(
        kept < 8,
        "the study finished before it was killed; the test needs longer points"
    );
    // Every row on disk is a row of the uninterrupted file.
    for line in before.lines() {
        assert!(whole.lines().any(|l| l == line), "{line} not in\n{whole}");
    }
    // A torn last line, as a kill in the middle of a write leaves it: dropped and redone.
    let torn = whole.lines().last().unwrap();
    let torn = &torn[..torn.len() / 2];
    std::fs::write(&killed, format!("{before}{torn}")).unwrap();

    let resumed = bha_study(&killed, true).output().unwrap();
    let say = String::from_utf8_lossy(&resumed.stdout);
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert!(say.contains(&format!("({kept} resumed)")), "{say}");
    assert_eq!(std::fs::read_to_string(&killed).unwrap(), whole);
}

/// The example grid on the analytical model: 3 x 5 points, the engaged motors whole
/// numbers, every point's hook load that of `rackdrill run` on the edited file.
#[test]
fn a_rig_study_over_two_keys_gives_a_row_per_point_with_its_keys() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rig.csv");
    let doc = rig_study(
        dir.path(),
        "rig.csv",
        &[
            "--set",
            "rig.engaged_motors=4:8:3",
            "--set",
            "operation.hoisting_speed=0.2:0.6:5",
            "--model",
            "analytical",
            "--duration",
            "8",
        ],
    );
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 15);
    assert_eq!(doc["failed_points"], 0);
    assert_eq!(rows[0]["rig.engaged_motors"], 4);
    assert!(rows[0]["rig.engaged_motors"].is_i64());
    assert_eq!(rows[14]["rig.engaged_motors"], 8);
    assert_eq!(rows[1]["operation.hoisting_speed"], 0.3);
    // Point 7 (6 motors, 0.4 m/s) against the same scenario edited by hand and run.
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out.toml"),
    )
    .unwrap()
    .replace("engaged_motors = 4 ", "engaged_motors = 6 ")
    .replace("hoisting_speed = 0.5 ", "hoisting_speed = 0.4 ");
    let edited = dir.path().join("edited.toml");
    std::fs::write(&edited, text).unwrap();
    let one = rackdrill_json(&["run", edited.to_str().unwrap(), "--duration", "8", "--json"]);
    let metrics = one["metrics"].as_object().unwrap();
    assert!(metrics.len() >= 3);
    for (name, m) in metrics {
        assert_eq!(rows[7][name], m["value"], "{name}");
    }
    // The CSV: a header, then a row per point in point order.
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].starts_with("point,rig.engaged_motors,operation.hoisting_speed,"),
        "{}",
        lines[0]
    );
    assert_eq!(lines.len(), 16);
    assert!(lines[8].starts_with("7,6,0.4,"), "{}", lines[8]);
}

/// A point whose values the scenario rejects is a row with the diagnostic; the others run.
#[test]
fn a_failing_point_is_a_row_and_the_study_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let doc = rig_study(
        dir.path(),
        "bad.csv",
        &[
            "--set",
            "drillstring.length=-100,2000",
            "--duration",
            "4",
            "--metrics",
            "steady_hook_load",
        ],
    );
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(doc["failed_points"], 1);
    let e = rows[0]["error"].as_str().unwrap();
    assert!(e.contains("drillstring.length"), "{e}");
    assert!(rows[0]["steady_hook_load"].is_null());
    assert!(rows[1]["error"].is_null() && rows[1]["steady_hook_load"].as_f64().unwrap() > 0.0);
    assert_eq!(doc["metrics"][0]["name"], "steady_hook_load");
}

#[test]
fn bad_study_input_exits_2_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let unused = dir.path().join("unused.csv");
    for (args, why) in [
        (
            vec!["--set", "rig.engaged_motors=4:8:4"],
            "rig.engaged_motors",
        ),
        (vec!["--set", "rig.pinions.count=1,2"], "not a table"),
        (vec!["--set", "operation.hoisting_speed"], "KEY=MIN:MAX:N"),
        (vec!["--speeds", "4:30:3"], "--speeds"),
        (
            vec!["--set", "operation.hoisting_speed=0.3", "--metrics", ""],
            "--metrics",
        ),
    ] {
        let mut all = vec![
            "sweep",
            "assets/scenarios/tripping_out.toml",
            "--out",
            "/dev/null",
        ];
        all.extend(args.iter().copied());
        let out = rackdrill(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(why), "{args:?}: {err}");
    }
    assert!(!unused.exists());
}

/// A table of points (`--points`) runs each row as the grid runs the same values.
#[test]
fn a_table_of_points_gives_the_grid_rows_of_the_same_values() {
    let dir = tempfile::tempdir().unwrap();
    let table = dir.path().join("doe.csv");
    std::fs::write(
        &table,
        "operation.hoisting_speed,rig.engaged_motors\n0.4,8\n0.2,4\n",
    )
    .unwrap();
    let run = |design: &[&str], out: &str| {
        let mut args = vec!["--duration", "4"];
        args.extend(design);
        rig_study(dir.path(), out, &args)
    };
    let doe = run(&["--points", table.to_str().unwrap()], "doe_out.csv");
    let grid = run(
        &[
            "--set",
            "rig.engaged_motors=4,8",
            "--set",
            "operation.hoisting_speed=0.2,0.4",
        ],
        "grid_out.csv",
    );
    let (doe, grid) = (
        doe["rows"].as_array().unwrap(),
        grid["rows"].as_array().unwrap(),
    );
    assert_eq!(doe.len(), 2);
    assert!(doe[0]["rig.engaged_motors"].is_i64());
    for (d, g) in [(&doe[0], &grid[3]), (&doe[1], &grid[0])] {
        for (name, v) in g.as_object().unwrap() {
            if name != "point" {
                assert_eq!(&d[name], v, "{name}");
            }
        }
    }
}

/// The run-size guards check every point as `rackdrill run` checks a file: a point past a
/// bound is a row naming the key and the flag that lifts the bound, before anything is built.
#[test]
fn a_point_past_the_run_size_bounds_is_a_row_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let doc = rig_study(
        dir.path(),
        "large.csv",
        &[
            "--set",
            "drillstring.elements=1,100000",
            "--duration",
            "4",
            "--metrics",
            "steady_hook_load",
        ],
    );
    let rows = doc["rows"].as_array().unwrap();
    assert!(rows[0]["error"].is_null());
    let e = rows[1]["error"].as_str().unwrap();
    assert!(
        e.contains("drillstring.elements") && e.contains("--allow-large"),
        "{e}"
    );
}
