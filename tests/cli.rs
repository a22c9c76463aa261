//! The `rackdrill` binary: JSON schema, physically sensible values, and bad-input exit codes.

use std::path::{Path, PathBuf};

mod common;

use common::{rackdrill, rackdrill_json as json};

fn value(j: &serde_json::Value, name: &str) -> f64 {
    j["metrics"][name]["value"]
        .as_f64()
        .unwrap_or_else(|| panic!("metric {name}: {}", j["metrics"][name]))
}

#[test]
fn tripping_json_schema_and_hook_load() {
    let j = json(&[
        "run",
        "assets/scenarios/tripping_out.toml",
        "--model",
        "analytical",
        "--json",
    ]);
    assert_eq!(j["scenario"], "tripping_out");
    assert_eq!(j["model"], "analytical");
    for p in [
        "m_t", "m_p1", "m_p2", "m_b", "k_p", "c_p", "c_b", "f_b", "f_bha", "g", "v_hoist",
        "t_ramp", "duration",
    ] {
        assert!(j["parameters"][p].is_number(), "parameter {p}");
    }
    for m in [
        "bha_peak_accel",
        "time_to_steady_velocity",
        "steady_hook_load",
        "oscillation_frequency",
    ] {
        let metric = &j["metrics"][m];
        assert!(metric["unit"].is_string(), "{m}");
        assert!(
            metric["value"].is_number() || metric["note"].is_string(),
            "{m}: {metric}"
        );
    }
    // Hook load close to the buoyed string weight plus drag: weight (m_p2 + m_b) g - F_b - F_bha
    // plus (C_p + C_b) v; the residual BHA oscillation averages out over the last 20 %: 1 %.
    let p = &j["parameters"];
    let f = |k: &str| p[k].as_f64().unwrap();
    let expected = (f("m_p2") + f("m_b")) * f("g") - f("f_b") - f("f_bha")
        + (f("c_p") + f("c_b")) * f("v_hoist");
    let hook = value(&j, "steady_hook_load");
    assert!(
        (hook - expected).abs() < 0.01 * expected,
        "{hook} vs {expected}"
    );
    // k_p = EA/L for 5 in 19.5 lb/ft pipe over 3000 m: A = 3.40e-3 m^2, so about 2.35e5 N/m.
    assert!((f("k_p") - 2.07e11 * 3.4047e-3 / 3000.0).abs() < 1e-3 * f("k_p"));
}

#[test]
fn drilling_json_schema() {
    let j = json(&["run", "assets/scenarios/drilling_start.toml", "--json"]);
    for p in [
        "m_eq", "c_eq", "k_eq", "f_wob", "w_sub", "f_buoy", "v_top", "duration",
    ] {
        assert!(j["parameters"][p].is_number(), "parameter {p}");
    }
    let p = &j["parameters"];
    let f = |k: &str| p[k].as_f64().unwrap();
    // Steady ROP equals the commanded top-drive velocity (2.3); the residual relative
    // velocity averages to zero over the final 20 %: 2 % of v_top.
    let rop = value(&j, "steady_rop");
    assert!((rop - f("v_top")).abs() < 0.02 * f("v_top"), "{rop}");
    let z = value(&j, "steady_bit_displacement");
    let z_ss = (f("f_wob") + f("w_sub") - f("f_buoy")) / f("k_eq");
    assert!((z - z_ss).abs() < 0.01 * z_ss, "{z} vs {z_ss}");
    // Decay time constant tau = 1 / (zeta w_n) (2.3, Table 2) from the log-decrement fit of
    // the recorded extrema; sampling at 50 Hz shifts peaks by < 0.01 s each: 1 %.
    let tau = value(&j, "decay_time_constant");
    let expected = 1.0 / (f("zeta") * f("omega_n"));
    assert!(
        (tau - expected).abs() < 0.01 * expected,
        "{tau} vs {expected}"
    );
}

fn broken_scenario(edit: impl FnOnce(String) -> String) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out.toml"),
    )
    .unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, edit(text)).unwrap();
    (dir, path)
}

fn assert_rejected(edit: impl FnOnce(String) -> String, key: &str, reason: &str) {
    let (_dir, path) = broken_scenario(edit);
    let out = rackdrill(&["run", path.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("bad.toml"), "names the file: {err}");
    assert!(err.contains(key), "names `{key}`: {err}");
    assert!(err.contains(reason), "says `{reason}`: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_scenarios_exit_2_naming_the_key() {
    assert_rejected(
        |t| t.replace("bha_mass = 20000.0", "bha_mass = -20000.0"),
        "drillstring.bha_mass",
        "positive",
    );
    assert_rejected(
        |t| t.replace("pipe_od = 0.127", ""),
        "drillstring.pipe_od",
        "missing",
    );
    assert_rejected(
        |t| t.replace("length = 3000.0", "length = \"long\""),
        "drillstring.length",
        "invalid type",
    );
    assert_rejected(
        |t| t.replace("density = 1200.0", "density = nan"),
        "mud.density",
        "finite",
    );
    assert_rejected(
        |t| t.replace("pipe_id = 0.10861", "pipe_id = 0.2"),
        "drillstring.pipe_id",
        "smaller than pipe_od",
    );
    assert_rejected(
        |t| t.replace("engaged_motors = 4", "engaged_motors = 1"),
        "rig.engaged_motors",
        "static load",
    );
    assert_rejected(
        |t| t.replace("pinions = 8", "pinions = 8\ncolour = 3"),
        "rig",
        "unknown field",
    );
    assert_rejected(|t| t.replace("[mud]", "[mud"), "<document>", "line");
}

#[test]
fn unreadable_file_and_bad_flag() {
    let out = rackdrill(&["run", "no/such/file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/file.toml"));
    let out = rackdrill(&["run", "--duration", "-3"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn bha_scenario_runs_through_run() {
    // The coupled BHA reference scenario is dispatched by its `model = "bha"` key; the
    // stick-slip metrics (001 §7.1, §8; docs/bha.md) are present with units.
    let j = json(&["run", "assets/scenarios/vertical_stick_slip.toml", "--json"]);
    for m in [
        "stick_slip_frequency",
        "bit_speed_max_ratio",
        "stick_fraction",
        "mean_wob",
        "mean_tob",
        "bounce_fraction",
        "impacts_per_second",
    ] {
        assert!(
            j["metrics"][m]["unit"].is_string(),
            "{m}: {}",
            j["metrics"][m]
        );
    }
}

#[test]
fn bha_run_takes_duration() {
    // `--duration` replaces the scenario's 60 s: 2 s at 200 Hz are 401 samples, all inside
    // the 20 s start-up transient, so the metrics have no value and say why.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bha.csv");
    let j = json(&[
        "run",
        "assets/scenarios/vertical_stick_slip.toml",
        "--duration",
        "2",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(j["model"], "bha");
    assert_eq!(j["parameters"]["simulation.duration"], 2.0);
    for (name, m) in j["metrics"].as_object().unwrap() {
        assert!(m["value"].is_null(), "{name}: {m}");
        assert!(
            m["note"].as_str().unwrap().contains("simulation.transient"),
            "{name}: {m}"
        );
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let last = text.lines().last().unwrap();
    assert_eq!(text.lines().count(), 1 + 401, "{last}");
    assert!(last.starts_with("2,"), "{last}");
    // Past the transient the metrics have values: 25 s leave 5 s of window.
    let j = json(&[
        "run",
        "assets/scenarios/vertical_stick_slip.toml",
        "--duration",
        "25",
        "--json",
    ]);
    assert_eq!(j["parameters"]["simulation.duration"], 25.0);
    let wob = value(&j, "mean_wob");
    assert!((wob - 1e5).abs() < 5e3, "{wob}");
}

#[test]
fn bha_run_writes_its_channels_to_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bha.csv");
    let out = rackdrill(&[
        "run",
        "assets/scenarios/vertical_stick_slip.toml",
        "--duration",
        "21",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("model: bha") && stdout.contains("stick_fraction"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "time [s],bit_speed [rad/s],top_speed [rad/s],wob [N],tob [N m],\
         lateral_displacement [m],axial_displacement [m],motor_current [A],wall_contact [-],\
         top_torque [N m],lateral_y [m]"
    );
    // 21 s at 200 Hz: 4201 rows, the last at t = 21 s.
    assert_eq!(text.lines().count(), 1 + 4201);
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(last.len(), 11);
    assert!((last[0] - 21.0).abs() < 1e-9, "{last:?}");
    // The WOB against the axial equation `m_a x'' + c_a x' + k_a (x - x(0)) = F_0 - WOB`
    // (docs/bha.md), averaged over the run: `<WOB> = F_0 - k_a (<x> - x(0)) - c_a (x_end - x(0))/T
    // - m_a (v_end - v(0))/T`, every term but the last from the file's columns and the scenario's
    // numbers. The CSV has no axial velocity; the bit's axial motion is the contact mode's
    // ringing and the lobes' forcing below it, so `|v| <= omega_c max|x - <x>|`,
    // `omega_c = sqrt((k_c + k_a)/m_a)` (248 rad/s), which bounds the last term by 69 N (7e-4 of
    // F_0; measured: <WOB> 7.8 N below the other terms, 9.3 N below F_0). The single sample at
    // 21 s is not held to a bound: the lobes' forcing swings the WOB by up to 65 kN through a
    // stick-slip cycle.
    let sc: toml::Value = toml::from_str(
        &std::fs::read_to_string("assets/scenarios/vertical_stick_slip.toml").unwrap(),
    )
    .unwrap();
    let num = |v: &toml::Value| v.as_float().unwrap();
    let axial = &sc["axial"];
    let (m_a, c_a, k_a, f_0) = (
        num(&axial["mass"]),
        num(&axial["damping"]),
        num(&axial["stiffness"]),
        num(&axial["applied_wob"]),
    );
    let k_c = num(&sc["bit"]["formation_stiffness"]);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let n = rows.len() as f64;
    let span = rows.last().unwrap()[0] - rows[0][0];
    let x0 = rows[0][6];
    assert!((x0 - f_0 / k_c).abs() <= 1e-12, "x(0) = F_0/k_c: {x0}");
    let mean_wob = rows.iter().map(|r| r[3]).sum::<f64>() / n;
    let mean_x = rows.iter().map(|r| r[6]).sum::<f64>() / n;
    let balance = f_0 - k_a * (mean_x - x0) - c_a * (rows.last().unwrap()[6] - x0) / span;
    let swing = rows
        .iter()
        .map(|r| (r[6] - mean_x).abs())
        .fold(0.0, f64::max);
    let inertia = m_a * 2.0 * ((k_c + k_a) / m_a).sqrt() * swing / span;
    assert!(
        (mean_wob - balance).abs() <= inertia,
        "mean WOB {mean_wob} against the axial balance {balance}: beyond {inertia} N"
    );
}

/// Without the `viz` feature, `--rerun` on `run`, `torque-drag` and `compare-wells` is the same
/// usage error (exit 2, naming the feature), and no file is written.
#[cfg(not(feature = "viz"))]
#[test]
fn rerun_without_viz_is_a_usage_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("unused.rrd");
    let save = format!("save={}", file.display());
    let well = [
        "--survey",
        "assets/wells/example_survey.csv",
        "--string",
        "assets/wells/example_string.toml",
    ];
    let commands: [Vec<&str>; 3] = [
        vec!["run", "--rerun", save.as_str()],
        [
            &["torque-drag"][..],
            &well[..],
            &["--rerun", save.as_str()][..],
        ]
        .concat(),
        vec![
            "compare-wells",
            "--duration",
            "21",
            "--rerun",
            save.as_str(),
        ],
    ];
    for args in &commands {
        let out = rackdrill(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("built without the `viz` feature"),
            "{args:?}: {err}"
        );
        assert!(!file.exists(), "{args:?}");
    }
}

/// `torque-drag --survey FILE.xml` reads WITSML; a bad station exits 2 naming the file, the
/// station (index, md when read) and the element.
#[test]
fn witsml_survey_errors_exit_2_naming_station_and_field() {
    let shipped = std::fs::read_to_string("assets/wells/example_survey.xml").unwrap();
    let no_stations = format!(
        "{}</trajectory></trajectorys>\n",
        &shipped[..shipped.find("    <trajectoryStation").unwrap()]
    );
    let cases = [
        (
            shipped.replace("      <md uom=\"m\">60.00</md>\n", ""),
            "station 3: md: missing",
        ),
        (
            shipped.replace(">90.00</md>", ">9O.00</md>"),
            "station 4: md: `9O.00` is not a number",
        ),
        (
            shipped.replace(
                "120.00</md>\n      <incl uom=\"dega\">0.000",
                "120.00</md>\n      <incl uom=\"dega\">0,5",
            ),
            "station 5 (md 120 m): incl: `0,5` is not a number",
        ),
        (
            shipped.replacen("<azi uom=\"dega\">", "<azi uom=\"degree\">", 1),
            "station 1 (md 0 m): azi: unknown uom `degree`",
        ),
        (
            no_stations,
            "trajectoryStation: 0 station(s); a survey needs at least 2",
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad_survey.xml");
    let file_arg = file.to_str().unwrap();
    let string = "assets/wells/example_string.toml";
    for (text, why) in &cases {
        std::fs::write(&file, text).unwrap();
        let out = rackdrill(&["torque-drag", "--survey", file_arg, "--string", string]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{why}: {err}");
        assert!(err.contains(&format!("{file_arg}: {why}")), "{why}: {err}");
    }
    // The md unit of a WITSML file is its uom, not --depth-unit.
    let xml = "assets/wells/example_survey.xml";
    let out = rackdrill(&[
        "torque-drag",
        "--survey",
        xml,
        "--string",
        string,
        "--depth-unit",
        "ft",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--depth-unit is for CSV"));
    // The shipped file runs: JSON with one entry per node.
    let j = json(&["torque-drag", "--survey", xml, "--string", string, "--json"]);
    assert!(j["hook_load"]["hoisting"].as_f64().unwrap() > 0.0);
}

/// `torque-drag --model prototype`: the soft-string document's keys plus the run's cost, from
/// a short vertical well (300 m of drill pipe: its hook loads are its buoyed weight, checked
/// in the `well_torque_drag` validation case); bad inputs exit 2 naming the option or the string section.
#[test]
fn torque_drag_prototype_json_and_bad_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let survey = dir.path().join("vertical.csv");
    std::fs::write(&survey, "md_m,inc_deg,azi_deg\n0,0,0\n300,0,0\n").unwrap();
    let survey = survey.to_str().unwrap();
    let string = "assets/wells/horizontal_string.toml";
    let pipe = dir.path().join("pipe.toml");
    let text = std::fs::read_to_string(string).unwrap();
    // The drill pipe alone: the collars' 466 m do not fit the 300 m well.
    let cut = text.find("[[section]]").unwrap();
    let last = text.rfind("[[section]]").unwrap();
    std::fs::write(&pipe, format!("{}{}", &text[..cut], &text[last..])).unwrap();
    let pipe = pipe.to_str().unwrap();
    let base = [
        "torque-drag",
        "--survey",
        survey,
        "--string",
        pipe,
        "--model",
        "prototype",
    ];
    let j = json(&[&base[..], &["--json"]].concat());
    // The closed form, from the string file's numbers: in a vertical hole nothing touches the
    // wall, so the hook holds the buoyed weight `W = (1 - rho_mud/rho_steel) w g L` (equal muds
    // inside and out; the linear mass is the steel body's, 7850 pi (od^2 - id^2)/4).
    let file: toml::Value = toml::from_str(&text).unwrap();
    let num = |v: &toml::Value| v.as_float().unwrap();
    let section = file["section"].as_array().unwrap().last().unwrap().clone();
    let (rho_mud, rho_steel) = (
        num(&file["fluid"]["density_outside"]),
        num(&file["pipe"]["density"]),
    );
    assert_eq!(rho_mud, num(&file["fluid"]["density_inside"]));
    let (w, length) = (num(&section["linear_mass"]), 300.0);
    let g = rackdrill::well::string::G;
    let weight = (1.0 - rho_mud / rho_steel) * w * g * length;
    let hook = |key: &str| j["hook_load"][key].as_f64().unwrap();
    // Rotating moves nothing axially: the statics, to round-off (measured 3e-13).
    assert!(
        (hook("rotating") - weight).abs() <= 1e-9 * weight,
        "rotating {} against {weight}",
        hook("rotating")
    );
    // Hoisting and lowering are mirror images of one linear system (no wall contact), so their
    // dynamic terms cancel in the mean, to round-off.
    let mean = 0.5 * (hook("hoisting") + hook("lowering"));
    assert!(
        (mean - weight).abs() <= 1e-9 * weight,
        "{mean} against {weight}"
    );
    // The dynamic term (no mud drag in the model): the window mean over two fundamental periods
    // of each axial mode's ringing left by the ramp, which whole periods cancel but for its
    // decay, at most `zeta_k A_k` (the mean of `A e^(-zeta w t) cos(w t + phi)` over whole
    // periods is `zeta A cos phi`). Mode k of the fixed-free bar (`omega_k = (2k-1) pi c/(2L)`,
    // effective mass `8 m/((2k-1) pi)^2`) rings at the hook with `A_k = 4/pi Z v/(2k-1)` after a
    // velocity step, `Z = sqrt(EA w)`; the half-cosine ramp over two fundamental periods
    // multiplies that by `1/|1 - (2 f_k t_r)^2|` (the half-sine acceleration pulse's spectrum:
    // 1/15 at the fundamental); the Kelvin-Voigt damping gives `zeta_k = 0.2 omega_k / omega_max`,
    // `omega_max = 2 c/h` of the 10 m segments (`docs/string3d.md`). So
    // `|hook - W| <= 0.2 (pi h/(4L)) 4/pi Z v sum_k 1/(16 (2k-1)^2 - 1)` = 28.2 N, the
    // fundamental's share 23.1 N; measured 22.3 N (3e-4 of W).
    let (od, id) = (num(&section["od"]), num(&section["id"]));
    let ea =
        num(&file["pipe"]["youngs_modulus"]) * std::f64::consts::FRAC_PI_4 * (od * od - id * id);
    let (speed, segment) = (0.3, length / 30.0);
    let zeta_1 = 0.2 * std::f64::consts::PI * segment / (4.0 * length);
    let modes: f64 = (0..1000)
        .map(|k| 1.0 / (16.0 * f64::from(2 * k + 1).powi(2) - 1.0))
        .sum();
    let dynamic = zeta_1 * 4.0 / std::f64::consts::PI * (ea * w).sqrt() * speed * modes;
    assert!((dynamic - 28.2).abs() < 0.1, "{dynamic}");
    for key in ["hoisting", "lowering"] {
        assert!(
            (hook(key) - weight).abs() <= dynamic,
            "{key} {} against {weight}: beyond the ramp's residual ringing {dynamic} N",
            hook(key)
        );
    }
    assert!(j["surface_torque"].is_number());
    assert_eq!(j["segments"], 30);
    assert!(j["step"].as_f64().unwrap() > 0.0 && j["wall_time"].as_f64().unwrap() > 0.0);
    assert_eq!(j["stations"].as_array().unwrap().len(), 30);
    assert!(j["stations"][0]["tension"]["hoisting"].is_number());
    let fails = |extra: &[&str], needle: &str| {
        let out = rackdrill(&[&base[..], extra].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
    };
    fails(&["--segment-length", "0"], "--segment-length");
    fails(&["--segment-length=-3"], "--segment-length");
    fails(&["--speed=-1"], "--speed");
    // The whole string in the short well: the string does not fit; the error names the section.
    let out = rackdrill(&[
        "torque-drag",
        "--survey",
        survey,
        "--string",
        string,
        "--model",
        "prototype",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("section[1]"));
    // 40 m segments in the 3 deg/30 m builds leave the hole: sagitta 0.35 m > 38 mm clearance.
    let out = rackdrill(&[
        "torque-drag",
        "--profile",
        "assets/wells/horizontal_profile.toml",
        "--string",
        string,
        "--model",
        "prototype",
        "--segment-length",
        "40",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--segment-length") && err.contains("clearance"),
        "{err}"
    );
}
