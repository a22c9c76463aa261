//! A rig of one's own (`docs/urdf.md`, "A rig of your own"): the three-pinion rig of
//! `urdf/three_pinions/` read through a scenario's `rig.urdf`, run with tooth contact on the
//! rapier rig, and the errors of a bad rig URDF.

use std::path::Path;

mod common;

use common::rackdrill;

use rackdrill::prototype::scenario_run::{Fidelity, params};
use rackdrill::prototype::urdf_gen::{URDF_FILE, rig_drawing, rig_meshes, rig_only_urdf};
use rackdrill::scenario::Scenario;

const SCENARIO: &str = "assets/scenarios/tripping_three_pinions.toml";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The scenario takes the rig's keys from the URDF's text: 3 pinions, the `<mimic>` multiplier
/// 0.27 m (module 30 mm x 18 teeth / 2), the `<rackdrill>` gear and the 30 m derrick; and the
/// travelling mass is the links' masses under `carriage_guide` (carriage and pinions), 30 t to
/// the URDF's decimal text (1e-12).
#[test]
fn the_scenario_reads_its_rig_from_the_urdf() {
    let s = Scenario::load(&root().join(SCENARIO)).unwrap();
    assert_eq!(s.rig.pinions, 3);
    assert!((s.rig.pitch_radius - 0.27).abs() < 1e-12);
    assert!((s.rig.top_drive_mass / 30_000.0 - 1.0).abs() < 1e-12);
    assert_eq!(s.rig.derrick.height, 30.0);
    let g = s.gear.as_ref().unwrap();
    assert_eq!((g.module, g.pinion_teeth, g.rack_length), (0.03, 18, 30.0));
    assert!(
        s.rig
            .urdf
            .as_ref()
            .unwrap()
            .ends_with("urdf/three_pinions/rig.urdf")
    );
}

/// `urdf/three_pinions/` is current: the rig written back from the scenario that reads it is
/// the shipped URDF, text for text, and its meshes are those of its gear (a round trip through
/// the scenario's keys). Regenerate: `RACKDRILL_WRITE_URDF=1 cargo test --test rig_urdf`.
#[test]
fn the_three_pinion_rig_round_trips_and_is_current() {
    let s = Scenario::load(&root().join(SCENARIO)).unwrap();
    let p = params(&s, Fidelity::VERIFICATION).unwrap();
    let mut files = vec![(URDF_FILE, rig_only_urdf(&p.rig, &s).unwrap())];
    files.extend(rig_meshes(&p.rig));
    common::shipped_files_are_current(&root().join("urdf/three_pinions"), files);
}

/// `run tripping_three_pinions.toml --model prototype --fidelity full` runs the URDF's rig with
/// tooth contact on the rapier rig: three pinions of the URDF's mass and inertia, no flank switch
/// of a loaded pinion in the monotonic hoist, and the measured contact ratio within 2 % of the
/// geometric one of module 30 mm, 18 teeth, 20 deg, h_a = 1 (closed form of
/// `GearGeometry::contact_ratio`, Niemann and Winter 21.3): over the 3.75 m rolled in 8 s (about 40
/// base pitches) the two-pair share errs by at most (eps - 1)(2 - eps)/40 = 0.5 %
/// (`docs/gears.md`, "Metrics").
#[test]
fn the_three_pinion_rig_runs_with_tooth_contact() {
    let out = rackdrill(&[
        "run",
        SCENARIO,
        "--model",
        "prototype",
        "--fidelity",
        "full",
        "--duration",
        "8",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (p, m) = (&j["parameters"], &j["metrics"]);
    assert_eq!(p["module"], 0.03);
    assert_eq!(p["pinion_teeth"], 18.0);
    assert_eq!(m["flank_switches"]["value"], 0.0);
    let (r, mm, a) = (0.27_f64, 0.03_f64, 20f64.to_radians());
    let (ra, rb) = (r + mm, r * a.cos());
    let eps = ((ra * ra - rb * rb).sqrt() - r * a.sin() + mm / a.sin())
        / (std::f64::consts::PI * mm * a.cos());
    let geometric = m["contact_ratio_geometric"]["value"].as_f64().unwrap();
    assert!((geometric - eps).abs() < 1e-9, "{geometric} vs {eps}");
    let measured = m["contact_ratio_measured"]["value"].as_f64().unwrap();
    assert!((measured - eps).abs() < 0.02 * eps, "{measured} vs {eps}");
}

fn scenario_with(dir: &Path, edit: impl Fn(String) -> String) -> std::path::PathBuf {
    let text = std::fs::read_to_string(root().join(SCENARIO)).unwrap();
    let urdf = root().join("urdf/three_pinions/rig.urdf");
    let text = text.replace(
        "urdf = \"../../urdf/three_pinions/rig.urdf\"",
        &format!("urdf = {:?}", urdf.display().to_string()),
    );
    let path = dir.join("s.toml");
    std::fs::write(&path, edit(text)).unwrap();
    path
}

/// The scenario with its `rig.urdf` on `file`.
fn scenario_naming(dir: &Path, file: &Path) -> std::path::PathBuf {
    scenario_with(dir, |t| {
        t.replace(
            &root()
                .join("urdf/three_pinions/rig.urdf")
                .display()
                .to_string(),
            &file.display().to_string(),
        )
    })
}

/// Writes the URDF `text` to `dir/name` with the three-pinion rig's meshes beside it, as a rig
/// of one's own is kept; returns its path.
fn own_rig(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let meshes = root().join("urdf/three_pinions/meshes");
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    for entry in std::fs::read_dir(&meshes).unwrap() {
        let from = entry.unwrap().path();
        std::fs::copy(&from, dir.join("meshes").join(from.file_name().unwrap())).unwrap();
    }
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    file
}

fn fails_naming(path: &Path, key: &str, words: &str) {
    let out = rackdrill(&["run", path.to_str().unwrap(), "--model", "analytical"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(key) && err.contains(words), "{err}");
}

/// Bad rig URDFs exit 2 naming the scenario key and the reason: a file that is not there, a
/// key the scenario sets against the URDF, a URDF without the `<rackdrill>` element, a
/// `<rackdrill>` value that is not a number, an attribute or a child element of `<rackdrill>`
/// that the build does not know (naming the element and the attribute).
#[test]
fn a_bad_rig_urdf_is_an_input_error() {
    let dir = tempfile::tempdir().unwrap();
    let missing = scenario_with(dir.path(), |t| {
        t.replace("urdf/three_pinions/rig.urdf", "urdf/nowhere/rig.urdf")
    });
    fails_naming(&missing, "rig.urdf", "cannot read");
    let clash = scenario_with(dir.path(), |t| {
        t.replace("engaged_motors = 3", "engaged_motors = 3\npinions = 8")
    });
    fails_naming(&clash, "rig.pinions", "set it in one place");
    let urdf = std::fs::read_to_string(root().join("urdf/three_pinions/rig.urdf")).unwrap();
    for (name, text, words) in [
        (
            "bare.urdf",
            urdf[..urdf.find("  <rackdrill").unwrap()].to_owned() + "</robot>\n",
            "no <rackdrill> element",
        ),
        (
            "nan.urdf",
            urdf.replace("module=\"0.03\"", "module=\"thirty\""),
            "not a finite number",
        ),
        (
            "unknown_attribute.urdf",
            urdf.replace("module=\"0.03\"", "module=\"0.03\" helix_angle_deg=\"10\""),
            "<rackdrill><gear> has the attribute `helix_angle_deg`",
        ),
        (
            "unknown_element.urdf",
            urdf.replace(
                "  <rackdrill version=\"1\">\n",
                "  <rackdrill version=\"1\">\n    <brakes torque=\"1e5\"/>\n",
            ),
            "brakes",
        ),
    ] {
        let file = own_rig(dir.path(), name, &text);
        let s = scenario_naming(dir.path(), &file);
        fails_naming(&s, "rig.urdf", words);
    }
}

/// A rig URDF the gear subsystem cannot take stops the run with exit 2 naming the file, the
/// joint and the reason: here pinion 3 heavier than pinion 1 (the gear subsystem takes identical
/// pinions, `docs/urdf.md`, "The rig's links"). The rigid coupling does not read the pinions and
/// runs.
#[test]
fn a_rig_the_gear_subsystem_cannot_take_names_the_joint() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = std::fs::read_to_string(root().join("urdf/three_pinions/rig.urdf")).unwrap();
    let at = urdf.find("<link name=\"pinion_3\">").unwrap();
    let heavy =
        urdf[..at].to_owned() + &urdf[at..].replacen("<mass value=\"349.", "<mass value=\"359.", 1);
    let file = own_rig(dir.path(), "heavy.urdf", &heavy);
    let s = scenario_naming(dir.path(), &file);
    let s = s.to_str().unwrap();
    let rigid = rackdrill(&["run", s, "--model", "prototype", "--duration", "1"]);
    assert!(
        rigid.status.success(),
        "{}",
        String::from_utf8_lossy(&rigid.stderr)
    );
    let full = rackdrill(&[
        "run",
        s,
        "--model",
        "prototype",
        "--fidelity",
        "full",
        "--duration",
        "1",
    ]);
    let err = String::from_utf8_lossy(&full.stderr);
    assert_eq!(full.status.code(), Some(2), "{err}");
    assert!(
        err.contains("heavy.urdf")
            && err.contains("pinion_3_joint")
            && err.contains("identical pinions"),
        "{err}"
    );
}

/// The viewer's drawing of a rig of one's own is the file's: its links and the bytes of the
/// meshes beside it, byte for byte. A mesh that is not there is an input error of the scenario's
/// load naming the URDF file, the link and the mesh: `run` exits 2 with it before it runs,
/// with the analytical model, the prototype, or a recording to save.
#[test]
fn the_drawing_of_an_own_rig_is_the_files() {
    let s = Scenario::load(&root().join(SCENARIO)).unwrap();
    let p = params(&s, Fidelity::VERIFICATION).unwrap();
    let d = rig_drawing(&p.rig).unwrap();
    assert_eq!(
        d.robot
            .links
            .iter()
            .filter(|l| l.name.starts_with("pinion_"))
            .count(),
        3
    );
    let dir = root().join("urdf/three_pinions");
    for name in ["meshes/pinion.obj", "meshes/rack.obj"] {
        let (_, bytes) = d.meshes.iter().find(|(f, _)| f == name).unwrap();
        assert_eq!(bytes, &std::fs::read(dir.join(name)).unwrap(), "{name}");
    }
    // The URDF alone in a folder without its meshes.
    let tmp = tempfile::tempdir().unwrap();
    let lone = tmp.path().join("rig.urdf");
    std::fs::copy(dir.join("rig.urdf"), &lone).unwrap();
    let path = scenario_naming(tmp.path(), &lone);
    let save = format!("save={}", tmp.path().join("r.rrd").display());
    let scenario = path.to_str().unwrap();
    for extra in [
        &[][..],
        &["--model", "prototype"][..],
        &["--rerun", save.as_str()][..],
    ] {
        let mut args = vec!["run", scenario, "--duration", "0.1"];
        args.extend_from_slice(extra);
        let out = rackdrill(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.contains(&lone.display().to_string())
                && err.contains("link `rack`")
                && err.contains("meshes/rack.obj"),
            "{extra:?}: {err}"
        );
    }
    assert!(!tmp.path().join("r.rrd").exists());
}
