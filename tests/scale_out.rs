//! `rackdrill sweep --shard K/N` (docs/scale-out.md): shards run as separate processes of the
//! built binary, joined with the documented command, give the full study's CSV byte for byte.

use std::path::Path;
use std::process::{Command, Output};

const SCENARIO: &str = "assets/scenarios/vertical_stick_slip.toml";

/// The join of docs/scale-out.md: the header of one shard file, then every shard's rows sorted
/// by their point index (the first column: point order).
const JOIN: &str =
    "{ head -n 1 map_1.csv; tail -q -n +2 map_*.csv | LC_ALL=C sort -t, -k1,1n; } > map.csv";

/// A 4 x 2 grid (8 points: shards of 3, 3 and 2) of 22 s runs, the 20 s transient included.
fn sweep(dir: &Path, out: &str, shard: Option<&str>) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rackdrill"));
    c.args([
        "sweep",
        SCENARIO,
        "--speeds",
        "6:24:4",
        "--wobs",
        "60000:140000:2",
        "--duration",
        "22",
        "--out",
    ])
    .arg(dir.join(out))
    .current_dir(env!("CARGO_MANIFEST_DIR"))
    .env("RAYON_NUM_THREADS", "1");
    if let Some(s) = shard {
        c.args(["--shard", s]);
    }
    c
}

fn ok(out: Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn three_shard_processes_join_to_the_full_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let shards: Vec<_> = (1..=3)
        .map(|k| {
            sweep(dir.path(), &format!("map_{k}.csv"), Some(&format!("{k}/3")))
                .spawn()
                .unwrap()
        })
        .collect();
    for child in shards {
        ok(child.wait_with_output().unwrap());
    }
    ok(sweep(dir.path(), "full.csv", None).output().unwrap());

    let read = |f: &str| std::fs::read_to_string(dir.path().join(f)).unwrap();
    let full = read("full.csv");
    assert_eq!(full.lines().count(), 1 + 8, "{full}");
    for (k, rows) in [(1, 3), (2, 3), (3, 2)] {
        let shard = read(&format!("map_{k}.csv"));
        assert_eq!(shard.lines().next(), full.lines().next(), "header of {k}");
        assert_eq!(shard.lines().count(), 1 + rows, "shard {k}:\n{shard}");
    }
    let join = Command::new("sh")
        .args(["-c", JOIN])
        .current_dir(dir.path())
        .output()
        .unwrap();
    ok(join);
    assert_eq!(read("map.csv"), full);
}

#[test]
fn bad_shards_exit_2_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    for (shard, why) in [
        ("0/3", "K must be between 1 and N = 3"),
        ("4/3", "K must be between 1 and N = 3"),
        ("1/0", "N must be at least 1"),
        ("2", "is not K/N"),
    ] {
        let out = sweep(dir.path(), "unused.csv", Some(shard))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{shard}: {err}");
        assert!(
            err.contains("--shard") && err.contains(why),
            "{shard}: {err}"
        );
    }
    assert!(!dir.path().join("unused.csv").exists());
}
