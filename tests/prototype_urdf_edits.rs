//! The prototype runs the URDF it is given (`docs/urdf.md`, "Editing a rig's URDF"): a rig
//! written by `rackdrill urdf SCENARIO --rig-only --out DIR`, edited as a user would edit it, and
//! run through the scenario's `rig.urdf`. Each edit changes the run as the edit implies, in closed
//! form: a carriage limit inside the hoist stops the carriage there with the force balance of
//! saturated motors; a reversed pinion axis is a motor pushing against the others.

use std::path::{Path, PathBuf};

mod common;

use common::rackdrill;

use rackdrill::prototype::model::Drive;
use rackdrill::prototype::scenario_run::{Fidelity, params, run, run_params};
use rackdrill::prototype::settings::Settings;
use rackdrill::results::RunOutput;
use rackdrill::scenario::{GearCoupling, Scenario};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh scratch folder for one test, removed when dropped.
fn scratch() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

/// The rig of the shipped scenario `name` written by `rackdrill urdf --rig-only --out`, its URDF
/// text edited by `edit`, and the scenario (its text edited by `scenario_edit`) naming it as its
/// `rig.urdf`: the path of the scenario file.
fn edited_rig(
    dir: &Path,
    name: &str,
    edit: impl Fn(&str) -> String,
    scenario_edit: impl Fn(&str) -> String,
) -> PathBuf {
    let shipped = root().join("assets/scenarios").join(name);
    let rig = dir.join("rig");
    let out = rackdrill(&[
        "urdf",
        shipped.to_str().unwrap(),
        "--rig-only",
        "--out",
        rig.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let urdf = rig.join("rig.urdf");
    let text = std::fs::read_to_string(&urdf).unwrap();
    let changed = edit(&text);
    assert_ne!(changed, text, "the edit changed nothing");
    std::fs::write(&urdf, changed).unwrap();
    let scenario = std::fs::read_to_string(&shipped).unwrap();
    // The rig from the file: drop a `rig.urdf` the scenario names, then name the edited one.
    let scenario: String = scenario
        .lines()
        .filter(|l| !l.trim_start().starts_with("urdf ="))
        .map(|l| format!("{l}\n"))
        .collect();
    let scenario = scenario.replacen(
        "[rig]\n",
        &format!("[rig]\nurdf = {:?}\n", urdf.display().to_string()),
        1,
    );
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario_edit(&scenario)).unwrap();
    path
}

/// An edit of a URDF's text.
type Edit = dyn Fn(&str) -> String;

/// The three-pinion rig (`tripping_three_pinions.toml`) written under `dir` with the first `from`
/// after `anchor` in its URDF replaced by `to`: the scenario's path.
fn three_pinion_rig(dir: &Path, anchor: &str, from: &str, to: &str) -> PathBuf {
    edited_rig(
        dir,
        "tripping_three_pinions.toml",
        |t| replace_after(t, anchor, from, to),
        |s| s.to_owned(),
    )
}

/// The reference rig (`tripping_out.toml`) with all 8 motors engaged, written under `dir` twice:
/// unedited (its URDF text rewritten as it is, with a trailing newline) and with `edit` made to
/// its URDF. The two scenarios' paths.
fn reference_pair(dir: &Path, edit: impl Fn(&str) -> String) -> (PathBuf, PathBuf) {
    let engage_all = |s: &str| s.replace("engaged_motors = 4 ", "engaged_motors = 8 ");
    let plain = |t: &str| format!("{t}\n");
    (
        edited_rig(
            &dir.join("unedited"),
            "tripping_out.toml",
            plain,
            engage_all,
        ),
        edited_rig(&dir.join("edited"), "tripping_out.toml", edit, engage_all),
    )
}

/// `text` with the first occurrence of `from` after `anchor` replaced by `to`.
fn replace_after(text: &str, anchor: &str, from: &str, to: &str) -> String {
    let start = text.find(anchor).expect("anchor in the URDF");
    let at = start + text[start..].find(from).expect("text after the anchor");
    format!("{}{to}{}", &text[..at], &text[at + from.len()..])
}

/// Motors with a rigid derrick and the given coupling.
fn motors(coupling: GearCoupling) -> Fidelity {
    Fidelity {
        flexible_derrick: false,
        motors: true,
        coupling: Some(coupling),
    }
}

fn channel<'a>(out: &'a RunOutput, name: &str) -> &'a [f64] {
    out.record
        .get(name)
        .unwrap_or_else(|| panic!("no channel {name}"))
}

/// The mean of channel `name` over `t >= from`.
fn mean_after(out: &RunOutput, name: &str, from: f64) -> f64 {
    let v: Vec<f64> = out
        .record
        .time
        .iter()
        .zip(channel(out, name))
        .filter(|(t, _)| **t >= from)
        .map(|(_, v)| *v)
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// The three-pinion rig with its `carriage_guide` limit moved from `[-15, 15]` m to `[-15, -12]`
/// m: 3 m of travel, inside the 0.5 m/s hoist, which reaches it at about 7 s. On the rigid and on
/// the `mesh_spring` coupling (rigid derrick, the three motors):
/// - the carriage's travel never passes the limit (to 1e-6 m) and reaches it: 3 m less the
///   clearance the carriage starts with above its lower stop (`Settings::stop_clearance`);
/// - the stop's force is zero before it (t < 5 s): the stop is one-sided;
/// - the velocity loop, its error held at the hoist speed, saturates the motors at the stop, so
///   over 15..20 s the motor torque is `T_max` (120 kN m, to 1e-6) and the stop carries the
///   difference between the motors' `3 T_max / r` (r = 0.27 m) and the hanging load
///   `W = m_t g + F_hook(0)`, the travelling mass's weight and the static hook load: the mean
///   stop force is `-(3 T_max / r - W)` within 1 % of `W` (the string still rings after the
///   stop: its mean over the window is what the tolerance covers);
/// - the run reports it: `carriage_stop_force_max` at least the mean's magnitude.
#[test]
fn a_carriage_limit_inside_the_hoist_stops_the_carriage() {
    let dir = scratch();
    let scenario = three_pinion_rig(
        dir.path(),
        "name=\"carriage_guide\"",
        "upper=\"15\"",
        "upper=\"-12\"",
    );
    let s = Scenario::load(&scenario).unwrap();
    let (t_max, r, m_t, g) = (120_000.0, 0.27, s.rig.top_drive_mass, 9.81);
    for coupling in [GearCoupling::Rigid, GearCoupling::MeshSpring] {
        let out = run(&s, 20.0, motors(coupling)).unwrap();
        let travel = channel(&out, "top_drive_position");
        let top = travel.iter().copied().fold(f64::MIN, f64::max);
        let limit = 3.0 - Settings::default().stop_clearance;
        assert!(
            top <= limit + 1e-6 && top >= limit - 1e-6,
            "{coupling:?}: largest travel {top} m, limit {limit} m"
        );
        let stop = channel(&out, "carriage_stop_force");
        for (t, f) in out.record.time.iter().zip(stop) {
            if *t < 5.0 {
                assert_eq!(
                    *f, 0.0,
                    "{coupling:?}: stop force {f} N at {t} s, off the stop"
                );
            }
        }
        let torque = mean_after(&out, "motor_torque", 15.0);
        assert!(
            (torque / t_max - 1.0).abs() < 1e-6,
            "{coupling:?}: motor torque {torque} N m at the stop"
        );
        let w = m_t * g + channel(&out, "hook_load")[0];
        let expected = -(3.0 * t_max / r - w);
        let mean = mean_after(&out, "carriage_stop_force", 15.0);
        eprintln!("{coupling:?}: travel {top} m, stop force {mean} N, closed form {expected} N");
        assert!(
            (mean - expected).abs() < 0.01 * w,
            "{coupling:?}: mean stop force {mean} N, expected {expected} N (W = {w} N)"
        );
        let reported = out
            .metrics
            .iter()
            .find(|(n, _)| *n == "carriage_stop_force_max")
            .and_then(|(_, m)| m.value)
            .unwrap();
        assert!(
            reported >= mean.abs(),
            "{coupling:?}: reported {reported} N"
        );
    }
}

/// The reference rig (8 pinions, all engaged) with `pinion_1_joint`'s axis reversed: its motor
/// turns the other way, so the pinions' net push is `6 T / r` where it was `8 T / r`. The
/// controller, which shares its command equally among the engaged motors, does not know: the
/// static start's holding torque holds 6/8 of the load and the carriage sags until the loop
/// catches it, so both runs start 2 m above the lower stop (`Settings::stop_clearance`). The velocity
/// loop brings the hoist to the same steady motion, so over 8..12 s the motors' mean torque is
/// 8/6 of the unedited rig's, within 0.5 % (what is left of the start-up transient, which the
/// weaker net drive makes different). On the `mesh_spring` coupling the reversed pinion carries
/// the negative of an unreversed one's mesh force (within 1 %).
#[test]
fn a_reversed_pinion_axis_is_a_motor_pushing_the_other_way() {
    let dir = scratch();
    let (unedited, reversed) = reference_pair(dir.path(), |t| {
        replace_after(
            t,
            "name=\"pinion_1_joint\"",
            "<axis xyz=\"1 0 0\"/>",
            "<axis xyz=\"-1 0 0\"/>",
        )
    });
    for coupling in [GearCoupling::Rigid, GearCoupling::MeshSpring] {
        let go = |path: &Path| {
            let s = Scenario::load(path).unwrap();
            let mut p = params(&s, motors(coupling)).unwrap();
            p.settings.stop_clearance = 2.0;
            run_params(&s, p, 12.0).unwrap()
        };
        let (a, b) = (go(&unedited), go(&reversed));
        let ratio = mean_after(&b, "motor_torque", 8.0) / mean_after(&a, "motor_torque", 8.0);
        eprintln!("{coupling:?}: torque ratio {ratio} (8/6 = 1.3333)");
        assert!(
            (ratio / (8.0 / 6.0) - 1.0).abs() < 5e-3,
            "{coupling:?}: torque ratio {ratio}, expected 8/6"
        );
        if coupling == GearCoupling::MeshSpring {
            let (f1, f2) = (
                mean_after(&b, "mesh_force_1", 8.0),
                mean_after(&b, "mesh_force_2", 8.0),
            );
            eprintln!("reversed pinion {f1} N, pinion 2 {f2} N");
            assert!(
                (f1 + f2).abs() < 0.01 * f2.abs(),
                "reversed pinion {f1} N against {f2} N"
            );
        }
    }
}

/// A pinion moved off the rack's pitch line (its joint origin 1 cm further from the rack) is an
/// input error naming the joint and the distance: the mesh takes its centre distance from the
/// gear table, so the file may not say another.
#[test]
fn a_pinion_off_the_pitch_line_is_an_input_error() {
    let dir = scratch();
    let scenario = three_pinion_rig(
        dir.path(),
        "name=\"pinion_2_joint\"",
        "<origin xyz=\"0 0 ",
        "<origin xyz=\"0 0.01 ",
    );
    let out = rackdrill(&[
        "run",
        scenario.to_str().unwrap(),
        "--model",
        "prototype",
        "--fidelity",
        "full",
        "--duration",
        "0.1",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("pinion_2_joint") && err.contains("pitch line"),
        "{err}"
    );
}

/// The steady hoist's mean motor torque over 10..30 s on the rigid and the `mesh_spring` coupling,
/// for the reference rig with all 8 motors engaged, unedited and with `edit` made to its URDF:
/// the rise, per coupling, less what the rise of the mean hook load takes (`r / N_e` of it). The
/// motors carry the hook load and what the joints take (the carriage's balance; its mean
/// acceleration over the window is nil at a steady hoist), and the hook load's mean over the
/// window differs between the two runs by the string's ringing after the ramp, which the edit
/// changes. A first version compared the torques alone over 8..12 s and the guide friction's rise
/// read 1.4 % and 4.7 % low; over 10..30 s (six periods of the string's 0.30 Hz mode) the
/// `mesh_spring` one still read 3.6 % low, with its mean hook load 7.3 kN lower: this
/// correction.
fn torque_rise(edit: impl Fn(&str) -> String) -> Vec<(GearCoupling, f64)> {
    let dir = scratch();
    let (plain, edited) = reference_pair(dir.path(), edit);
    [GearCoupling::Rigid, GearCoupling::MeshSpring]
        .into_iter()
        .map(|coupling| {
            let go =
                |path: &Path| run(&Scenario::load(path).unwrap(), 30.0, motors(coupling)).unwrap();
            let (a, b) = (go(&plain), go(&edited));
            let rise = |name: &str| mean_after(&b, name, 10.0) - mean_after(&a, name, 10.0);
            (
                coupling,
                rise("motor_torque") - rise("hook_load") * 0.25 / 8.0,
            )
        })
        .collect()
}

/// `<dynamics>` on a joint the motors drive through, in the steady hoist at v = 0.5 m/s
/// (r = 0.25 m, 8 motors engaged): the motors' mean torque rises by what the joint takes, within
/// 2 % (what is left of the string's ringing in the window's mean, [`torque_rise`]), on both
/// couplings. On the rigid coupling the pinions' joints are reflected onto the carriage's travel
/// (`c / r^2` and `T_f / r` per pinion), which the `N_e = N` motors share: the same rise.
/// - `damping="5000"` (N m s/rad) on every pinion joint: each pinion at `w = v / r` takes `c w`
///   more, a rise of `c v / r` = 10 kN m;
/// - `friction="2000"` (N m) on every pinion joint: each motor overcomes its pinion's friction,
///   a rise of `T_f` = 2 kN m;
/// - `friction="200000"` (N) on `carriage_guide`: the motors together overcome the guide's
///   friction, a rise of `F_f r / N_e` = 6.25 kN m.
#[test]
fn joint_dynamics_are_taken_from_the_motors() {
    let pinions = |dynamics: &'static str| {
        move |t: &str| {
            t.replace(
                "<axis xyz=\"1 0 0\"/>",
                &format!("<axis xyz=\"1 0 0\"/>\n    {dynamics}"),
            )
        }
    };
    let guide = |t: &str| {
        replace_after(
            t,
            "name=\"carriage_guide\"",
            "<axis xyz=\"0 0 1\"/>",
            "<axis xyz=\"0 0 1\"/>\n    <dynamics damping=\"0\" friction=\"200000\"/>",
        )
    };
    let cases: [(&str, Box<Edit>, f64); 3] = [
        (
            "pinion-damping",
            Box::new(pinions("<dynamics damping=\"5000\" friction=\"0\"/>")),
            5000.0 * 0.5 / 0.25,
        ),
        (
            "pinion-friction",
            Box::new(pinions("<dynamics damping=\"0\" friction=\"2000\"/>")),
            2000.0,
        ),
        ("guide-friction", Box::new(guide), 200_000.0 * 0.25 / 8.0),
    ];
    for (name, edit, expected) in cases {
        for (coupling, rise) in torque_rise(edit) {
            eprintln!("{name}, {coupling:?}: torque rise {rise} N m (closed form {expected} N m)");
            assert!(
                (rise / expected - 1.0).abs() < 0.02,
                "{name}, {coupling:?}: torque rise {rise} N m, expected {expected}"
            );
        }
    }
}

/// Coulomb friction sticks as well as slides (`gear::rig::friction_impulse`): the three-pinion
/// rig with one motor engaged, which cannot hold the load (`T_max / r` = 444 kN against the
/// 838 kN hanging), and `carriage_guide` friction either side of the deficit `W - T_max / r`.
/// Above it (600 kN) the carriage never moves (its travel stays within 1e-6 m of its start over
/// 5 s); below it (200 kN) it slides down onto its lower stop, 1 cm below the start. On both
/// couplings.
#[test]
fn guide_friction_holds_what_it_can() {
    for (friction, holds) in [(600_000.0, true), (200_000.0, false)] {
        let dir = scratch();
        let scenario = three_pinion_rig(
            dir.path(),
            "name=\"carriage_guide\"",
            "<axis xyz=\"0 0 1\"/>",
            &format!(
                "<axis xyz=\"0 0 1\"/>\n    <dynamics damping=\"0\" friction=\"{friction}\"/>"
            ),
        );
        let s = Scenario::load(&scenario).unwrap();
        for coupling in [GearCoupling::Rigid, GearCoupling::MeshSpring] {
            // One motor engaged, past the scenario's check that the motors can hold the load.
            let mut p = params(&s, motors(coupling)).unwrap();
            if let Drive::Motors(m) = &mut p.drive {
                m.engaged = 1;
            }
            let out = run_params(&s, p, 5.0).unwrap();
            let travel = channel(&out, "top_drive_position");
            let low = travel.iter().copied().fold(f64::MAX, f64::min);
            eprintln!("friction {friction} N, {coupling:?}: lowest travel {low} m");
            if holds {
                assert!(low.abs() < 1e-6, "{coupling:?}: slid to {low} m");
            } else {
                let stop = -Settings::default().stop_clearance;
                assert!(
                    (low - stop).abs() < 1e-6,
                    "{coupling:?}: lowest {low} m, stop {stop} m"
                );
            }
        }
    }
}
