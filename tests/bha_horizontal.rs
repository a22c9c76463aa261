//! Horizontal BHA model (seed 001 §5.2 and §7.3; docs/bha.md): the vertical model's
//! equations with the lateral weight of an inclined hole and the soft-string friction of the
//! string, checked against the vertical model, closed-form statics and dynamics, beam
//! theory, energy conservation, a 600 s run, and the `compare-wells` command.

use std::f64::consts::PI;
use std::path::Path;

mod common;

use common::rackdrill;
use rackdrill::bha::equations::{BhaModel, StringFriction, state};
use rackdrill::bha::well_coupling::{WellLoads, resolve};
use rackdrill::bha::{BhaScenario, run_scenario};
use rackdrill::integrate::{Dopri5, OdeSystem, OutputClock};

const VERTICAL: &str = "assets/scenarios/vertical_stick_slip.toml";
const HORIZONTAL: &str = "assets/scenarios/horizontal_stick_slip.toml";
const STRING: &str = "assets/wells/horizontal_string.toml";

/// Standard gravity (m/s^2).
const G: f64 = 9.80665;
/// Buoyancy factor of steel (7850 kg/m^3) in 1500 kg/m^3 mud inside and out:
/// Archimedes, `1 - rho_mud / rho_steel`.
const BETA: f64 = 1.0 - 1500.0 / 7850.0;
/// Masses per length (kg/m) and lengths (m) of the string file's sections, bit first.
const SECTIONS: [(f64, f64); 3] = [(149.202, 294.9), (85.230, 171.3), (33.533, 2000.0)];

fn load(path: &str) -> BhaScenario {
    BhaScenario::load(Path::new(path)).expect("scenario loads")
}

fn model(sc: &BhaScenario) -> BhaModel {
    BhaModel::new(sc).expect("model builds")
}

/// What the scenario's `[well]` table passes to the BHA.
fn well_loads(sc: &BhaScenario) -> WellLoads {
    resolve(sc).expect("well resolves").expect("a [well] table")
}

fn manifest(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(rel)
        .display()
        .to_string()
}

/// The horizontal scenario's text with the `[well]` table replaced; paths absolute so the
/// text can be parsed from anywhere.
fn horizontal_with_well(well: &str) -> String {
    let text = std::fs::read_to_string(HORIZONTAL).unwrap();
    let start = text.find("[well]").expect("[well] table");
    format!("{}[well]\n{well}\n", &text[..start])
}

/// Small deterministic generator (64-bit LCG, Knuth's MMIX constants) for random states.
struct Lcg(u64);
impl Lcg {
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_state(rng: &mut Lcg) -> [f64; state::DIM] {
    let mut y = [0.0; state::DIM];
    y[state::X] = rng.range(-0.02, 0.02);
    y[state::Y] = rng.range(-0.02, 0.02);
    y[state::PHI] = rng.range(-10.0, 10.0);
    y[state::AXIAL] = rng.range(-1e-4, 3e-4);
    y[state::PHI_RT] = rng.range(-10.0, 10.0);
    y[state::VX] = rng.range(-1.0, 1.0);
    y[state::VY] = rng.range(-1.0, 1.0);
    y[state::OMEGA] = rng.range(-5.0, 30.0);
    y[state::V_AXIAL] = rng.range(-0.01, 0.01);
    y[state::OMEGA_RT] = rng.range(-5.0, 30.0);
    y[state::CURRENT] = rng.range(-100.0, 500.0);
    y
}

/// `max_i |a_i - b_i| / (|a_i| + |b_i| + 1)` over the state derivatives at 1000 random states.
fn rhs_difference(a: &BhaModel, b: &BhaModel) -> f64 {
    let mut rng = Lcg(11);
    let (mut da, mut db) = ([0.0; state::DIM], [0.0; state::DIM]);
    let mut worst = 0.0_f64;
    for _ in 0..1000 {
        let y = random_state(&mut rng);
        a.rhs(0.0, &y, &mut da);
        b.rhs(0.0, &y, &mut db);
        for (p, q) in da.iter().zip(&db) {
            worst = worst.max((p - q).abs() / (p.abs() + q.abs() + 1.0));
        }
    }
    worst
}

#[test]
fn inclination_zero_is_the_vertical_model() {
    let vertical = model(&load(VERTICAL));
    // 1. The horizontal scenario's model with its inclination parameter set to 0 and no
    //    string friction: the same equations, so the same derivatives. Rounding only: 1e-12.
    let mut m = model(&load(HORIZONTAL));
    assert!(m.gravity.lateral_weight() > 1000.0, "{:?}", m.gravity);
    m.gravity.inclination = 0.0;
    m.string_friction = StringFriction::default();
    m.applied_wob = vertical.applied_wob;
    m.x0 = vertical.x0;
    m.torque_law = vertical.torque_law;
    m.control_voltage = m.steady_voltage(m.top_speed);
    let d = rhs_difference(&m, &vertical);
    assert!(d < 1e-12, "relative rhs difference {d:e}");

    // 2. The whole pipeline with a vertical well of the same string: the soft-string model
    //    must give zero inclination, zero side force (so zero string friction) and WOB =
    //    hook load off bottom minus hook load, the closed form beta g sum(m L) - H.
    let dir = tempfile::tempdir().unwrap();
    let survey = dir.path().join("vertical.csv");
    std::fs::write(&survey, "md_m,inc_deg,azi_deg\n0,0,0\n2466.2,0,0\n").unwrap();
    let off_bottom: f64 = SECTIONS.iter().map(|(m, l)| BETA * G * m * l).sum();
    let hook_load = off_bottom - 1e5;
    let text = horizontal_with_well(&format!(
        "survey = {:?}\nstring = {:?}\nhook_load = {hook_load}\nfriction_speed = 0.02",
        survey.display().to_string(),
        manifest(STRING)
    ));
    let sc = BhaScenario::parse(&text, &dir.path().join("v.toml")).unwrap();
    let w = well_loads(&sc);
    assert_eq!(w.gravity.inclination, 0.0);
    assert_eq!((w.string_friction.bit, w.string_friction.top), (0.0, 0.0));
    // Sum of three products of ~1e5 N: rounding ~1e-10 N.
    assert!((w.applied_wob - 1e5).abs() < 1e-6, "{}", w.applied_wob);
    let m = model(&sc);
    let d = rhs_difference(&m, &vertical);
    // The WOB differs from 1e5 N by rounding (< 1e-11 relative), nothing else.
    assert!(d < 1e-12, "relative rhs difference {d:e}");
    assert!((m.control_voltage - vertical.control_voltage).abs() < 1e-9 * vertical.control_voltage);
}

/// The horizontal model with the bit off the rock, all dissipation and the drive removed.
fn conservative(sc: &BhaScenario) -> BhaModel {
    let mut m = model(sc);
    m.torsional_damping = 0.0;
    m.hydro_damping = 0.0;
    m.table_damping = 0.0;
    m.axial_damping = 0.0;
    m.resistance = 0.0;
    m.control_voltage = 0.0;
    m.formation_stiffness = 0.0;
    m.string_friction = StringFriction::default();
    m
}

#[test]
fn static_deflection_under_gravity_is_w_over_k_and_matches_beam_theory() {
    let sc = load(HORIZONTAL);
    let m = conservative(&sc);
    let k0 = m.lateral_stiffness(0.0, 0.0);
    let w = m.gravity.lateral_weight();
    // Horizontal hole, collar 0.171/0.071 m: buoyed weight per length beta g m.
    let w_b = BETA * G * SECTIONS[0].0;
    let (l, ei) = (m.span, m.bending_stiffness);
    assert!((m.gravity.inclination - PI / 2.0).abs() < 1e-9);
    // Modal projection of a uniform load on the first pinned-pinned mode: (2 L / pi) w_b.
    assert!((w - 2.0 * l / PI * w_b).abs() < 1e-9 * w, "{w}");
    let delta = w / k0;
    // Euler-Bernoulli, simply supported span under a uniform load: mid-span deflection
    // 5 q L^4 / (384 E I). The one-mode Galerkin value 4 q L^4 / (pi^5 E I) is 0.39 % larger
    // (1536 / (5 pi^5) = 1.0039; the modal series' next term, n = 3, is negative at mid-span):
    // tolerance 0.5 %.
    let beam = 5.0 * w_b * l.powi(4) / (384.0 * ei);
    assert!((delta / beam - 1.0).abs() < 5e-3, "{delta} vs beam {beam}");
    assert!(delta < m.clearance, "hangs clear of the wall: {delta}");

    // Static equilibrium: geometric centre at Y = -W/k, mass centre hanging below it
    // (phi = -pi/2), no twist, the axial spring carrying F_0 off bottom. All derivatives
    // vanish to rounding (1e-12 of the largest force term over its mass).
    let mut y = [0.0; state::DIM];
    y[state::Y] = -delta;
    y[state::PHI] = -PI / 2.0;
    y[state::PHI_RT] = -PI / 2.0;
    y[state::AXIAL] = m.x0 + m.applied_wob / m.axial_stiffness;
    let mut dydt = [0.0; state::DIM];
    m.rhs(0.0, &y, &mut dydt);
    for (i, d) in dydt.iter().enumerate() {
        assert!(d.abs() < 1e-12 * (w / m.mass), "{}: {d}", state::NAMES[i].0);
    }
    // Not every phi is an equilibrium: at phi = 0 the restoring force at the geometric
    // centre and the weight at the mass centre form a couple W e_0.
    y[state::PHI] = 0.0;
    y[state::PHI_RT] = 0.0;
    m.rhs(0.0, &y, &mut dydt);
    let couple = -w * m.eccentricity / m.inertia;
    assert!((dydt[state::OMEGA] - couple).abs() < 1e-9 * couple.abs());

    // Released at rest on the hole axis without eccentricity: the undamped oscillator
    // M Y'' + k Y = -W, Y(t) = -(W/k)(1 - cos(w_n t)), w_n = sqrt(k/M).
    let mut m = m;
    m.eccentricity = 0.0;
    let wn = (k0 / m.mass).sqrt();
    let mut y = [0.0; state::DIM];
    y[state::AXIAL] = m.x0 + m.applied_wob / m.axial_stiffness;
    let solver = Dopri5 {
        rtol: 1e-11,
        atol: 1e-14,
        ..Dopri5::default()
    };
    let mut clock = OutputClock::new(0.0, 0.01);
    let mut worst = 0.0_f64;
    solver
        .solve(&m, 0.0, &mut y, 10.0, &[], &mut clock, |t, s| {
            let exact = -delta * (1.0 - (wn * t).cos());
            worst = worst.max((s[state::Y] - exact).abs());
        })
        .unwrap();
    // Dopri5 at rtol 1e-11 over 40 periods: 1e-8 of the deflection.
    assert!(worst < 1e-8 * delta, "max error {worst:e} m");
}

#[test]
fn undamped_unforced_horizontal_energy_is_conserved_over_100_periods() {
    let sc = load(HORIZONTAL);
    let m = conservative(&sc);
    let w_t = (m.torsional_stiffness * (1.0 / m.inertia + 1.0 / m.top_inertia)).sqrt();
    let t_end = 100.0 * 2.0 * PI / w_t;
    let mut y = [0.0; state::DIM];
    // Near the gravity equilibrium, whirling and twisting.
    y[state::X] = 3e-3;
    y[state::Y] = -m.gravity.lateral_weight() / m.lateral_stiffness(0.0, 0.0) - 1e-3;
    y[state::PHI] = 2.0;
    y[state::AXIAL] = 1e-3;
    y[state::VX] = 0.02;
    y[state::VY] = 0.05;
    y[state::OMEGA] = 4.0;
    y[state::V_AXIAL] = 0.01;
    y[state::OMEGA_RT] = -1.0;
    y[state::CURRENT] = 50.0;
    let e0 = m.energy(&y);
    // The same energy without the gravity potential W (Y + e_0 sin phi), to show the test
    // would fail if gravity were not conservative as implemented.
    let w = m.gravity.lateral_weight();
    let no_gravity =
        |s: &[f64]| m.energy(s) - w * (s[state::Y] + m.eccentricity * s[state::PHI].sin());
    let g0 = no_gravity(&y);
    let solver = Dopri5 {
        rtol: 1e-11,
        atol: 1e-13,
        ..Dopri5::default()
    };
    let mut clock = OutputClock::new(0.0, 0.1);
    let (mut worst, mut worst_no_g, mut r_max) = (0.0_f64, 0.0_f64, 0.0_f64);
    solver
        .solve(&m, 0.0, &mut y, t_end, &[], &mut clock, |_, s| {
            worst = worst.max(((m.energy(s) - e0) / e0).abs());
            worst_no_g = worst_no_g.max(((no_gravity(s) - g0) / g0).abs());
            r_max = r_max.max(s[state::X].hypot(s[state::Y]));
        })
        .unwrap();
    assert!(
        r_max < m.clearance,
        "no wall contact in this test: r_max = {r_max}"
    );
    // docs/bha.md, "Derivation from the potential energy": 1e-6 relative over many periods.
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
    assert!(worst_no_g > 1e-4, "gravity work is visible: {worst_no_g:e}");
}

#[test]
fn horizontal_scenario_runs_600_s_stably_with_stick_slip() {
    let sc = load(HORIZONTAL);
    assert_eq!(sc.simulation.duration, 600.0);
    let model = model(&sc);
    let (run, m) = run_scenario(&sc).expect("600 s without instability");
    let rec = &run.record;
    assert!((rec.time[rec.time.len() - 1] - 600.0).abs() < 1e-9);
    for (name, _) in rackdrill::bha::simulate::CHANNELS {
        assert!(
            rec.get(name).unwrap().iter().all(|v| v.is_finite()),
            "{name} not finite"
        );
    }
    // Bounded energy (passivity): the rotational kinetic energy of BHA and table never
    // exceeds the work the voltage source has done, int V_c I dt (every other element
    // stores or dissipates). A blow-up like the seed's ("bit speed shoots up") breaks it.
    let (bit, top, current) = (
        rec.get("bit_speed").unwrap(),
        rec.get("top_speed").unwrap(),
        rec.get("motor_current").unwrap(),
    );
    let mut work = 0.0;
    for k in 1..rec.time.len() {
        let dt = rec.time[k] - rec.time[k - 1];
        work += 0.5 * dt * model.control_voltage * (current[k] + current[k - 1]);
        let kinetic =
            0.5 * model.inertia * bit[k] * bit[k] + 0.5 * model.top_inertia * top[k] * top[k];
        assert!(
            kinetic <= work.max(0.0) + 1.0,
            "t = {}: {kinetic} J > {work} J",
            rec.time[k]
        );
    }
    // Stick-slip, at a frequency below the torsional natural frequency sqrt(k_T/J)/2 pi
    // (the stick phases lengthen the period) and above half of it.
    let f_n = (model.torsional_stiffness / model.inertia).sqrt() / (2.0 * PI);
    println!("horizontal metrics over 580 s: {m:?}; f_n = {f_n} Hz");
    assert!(m.stick_fraction > 0.02, "{m:?}");
    let f = m.stick_slip_frequency.expect("stick-slip");
    assert!(f < f_n && f > 0.5 * f_n, "{f} Hz vs f_n {f_n} Hz");
    // The mean WOB is F_0 (no drift of the axial equation): 2 %.
    let w = well_loads(&sc);
    assert!((m.mean_wob / w.applied_wob - 1.0).abs() < 0.02, "{m:?}");
    // Gravity holds the collar on the low side, inside the clearance.
    let sag = w.gravity.lateral_weight() / model.lateral_stiffness(w.applied_wob, 0.0);
    assert!(
        m.mean_lateral_y < -0.5 * sag && m.mean_lateral_y > -model.clearance,
        "{} vs -W/k = {}",
        m.mean_lateral_y,
        -sag
    );
    // Mean top torque against the soft-string surface torque at the steady loads plus the
    // viscous torque c_v omega_d: the bit law's mean under stick-slip differs from its
    // steady value by a few per cent of TOB, a small share of the total: 5 %.
    let steady = w.surface_torque + model.torsional_damping * sc.drive.top_speed;
    assert!(
        (m.mean_top_torque / steady - 1.0).abs() < 0.05,
        "{} vs {steady}",
        m.mean_top_torque
    );
}

#[test]
fn horizontal_run_reports_the_weight_on_bit_derived_from_the_hook_load() {
    // The scenario leaves axial.applied_wob out; the run reports the F_0 the model was built
    // with, H_off - H (001 §5.2; docs/bha.md), and the derived quantities of that F_0.
    let sc = load(HORIZONTAL);
    assert!(sc.axial.applied_wob.is_nan());
    let w = well_loads(&sc);
    let out = rackdrill::bha::run(&sc, 21.0).unwrap();
    assert_eq!(out.model, "bha");
    assert_eq!(out.parameter("axial.applied_wob"), Some(w.applied_wob));
    assert_eq!(out.parameter("well.hook_load"), Some(284060.0));
    assert_eq!(out.parameter("simulation.duration"), Some(21.0));
    let m = model(&sc);
    assert_eq!(
        out.parameter("derived.static_penetration"),
        Some(w.applied_wob / sc.bit.formation_stiffness)
    );
    assert_eq!(
        out.parameter("derived.control_voltage"),
        Some(m.control_voltage)
    );
    assert_eq!(out.record.time.last(), Some(&21.0));
}

#[test]
fn compare_wells_json_has_both_cases_metrics() {
    let out = rackdrill(&["compare-wells", "--duration", "30", "--json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    for case in ["vertical", "horizontal"] {
        let c = &j["cases"][case];
        assert_eq!(c["duration"], 30.0);
        assert!(c["scenario"].is_string());
        for name in [
            "top_speed_mean",
            "top_speed_max",
            "bit_speed_mean",
            "bit_speed_max",
            "stick_fraction",
            "top_torque_mean",
            "top_torque_max",
            "tob_mean",
            "tob_max",
        ] {
            let m = &c["metrics"][name];
            assert!(
                m["value"].as_f64().is_some_and(f64::is_finite),
                "{case}.{name}: {m}"
            );
            assert!(m["unit"].is_string(), "{case}.{name}");
        }
        assert!(c["metrics"]["stick_slip_frequency"]["unit"] == "Hz");
    }
    let v = &j["cases"]["vertical"];
    let h = &j["cases"]["horizontal"];
    assert_eq!(v["well"], serde_json::json!({}));
    // The profile lands at 90 degrees (assets/wells/horizontal_profile.toml).
    let inc = h["well"]["inclination_at_bit_deg"].as_f64().unwrap();
    assert!((inc - 90.0).abs() < 1e-9, "{inc}");
    // The string's friction in the well reaches the surface: the horizontal top torque
    // exceeds the vertical one by more than the bit's share of it.
    let top = |c: &serde_json::Value| c["metrics"]["top_torque_mean"]["value"].as_f64().unwrap();
    let fb = h["well"]["string_friction_on_bit_nm"].as_f64().unwrap();
    assert!(top(h) - top(v) > 0.5 * fb, "{} vs {}", top(h), top(v));
    // Table output: one row per metric, both columns.
    let out = rackdrill(&["compare-wells", "--duration", "25"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(
        text.contains("vertical_stick_slip") && text.contains("horizontal_stick_slip"),
        "{text}"
    );
    assert!(text.contains("tob_max [N m]") && text.contains("inclination_at_bit_deg"));
}

fn expect_input_error(args: &[&str], needles: &[&str]) {
    let out = rackdrill(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    for n in needles {
        assert!(err.contains(n), "`{n}` missing from: {err}");
    }
}

#[test]
fn compare_wells_bad_input_exits_2_naming_file_and_field() {
    let dir = tempfile::tempdir().unwrap();
    // md not increasing on line 3 of the survey.
    let survey = dir.path().join("bad_survey.csv");
    std::fs::write(&survey, "md_m,inc_deg,azi_deg\n0,0,0\n0,10,0\n100,20,0\n").unwrap();
    let scenario = dir.path().join("bad_survey.toml");
    let text = horizontal_with_well(&format!(
        "survey = \"bad_survey.csv\"\nstring = {:?}\nhook_load = 284060.0\nfriction_speed = 0.02",
        manifest(STRING)
    ));
    std::fs::write(&scenario, text).unwrap();
    let s = scenario.display().to_string();
    expect_input_error(
        &["compare-wells", "--horizontal", &s, "--duration", "25"],
        &["bad_survey.csv", "line 3", "md"],
    );
    // A hook load above the rotating off-bottom hook load lifts the bit off bottom.
    let scenario = dir.path().join("bad_hook.toml");
    let text = std::fs::read_to_string(HORIZONTAL)
        .unwrap()
        .replace("hook_load = 284060.0", "hook_load = 5150000.0")
        .replace("\"../wells/", &format!("\"{}/", manifest("assets/wells")));
    std::fs::write(&scenario, text).unwrap();
    let s = scenario.display().to_string();
    expect_input_error(
        &["compare-wells", "--horizontal", &s, "--duration", "25"],
        &["bad_hook.toml", "well.hook_load", "off bottom"],
    );
    // A duration inside the start-up transient leaves nothing to measure.
    expect_input_error(
        &["compare-wells", "--duration", "10"],
        &["--duration", "simulation.transient"],
    );
}

#[test]
fn collar_resting_on_the_low_side_wall_carries_its_weight_less_the_spring() {
    use rackdrill::bha::sliding::OnWall;
    // Sustained contact (sliding.rs) with gravity: a collar without eccentricity at rest on
    // the low side (theta = -pi/2, r = c) presses the wall with F_r = W - k c, the weight
    // less the spring's pull toward the axis. The scenario's collar hangs clear of the wall
    // (W < k c), so the weight is doubled past the clearance: W = 2 k c, F_r = k c.
    let sc = load(HORIZONTAL);
    let mut m = conservative(&sc);
    m.eccentricity = 0.0;
    let k0 = m.lateral_stiffness(0.0, 0.0);
    let c = m.clearance;
    m.gravity.modal_weight = 2.0 * k0 * c / m.gravity.inclination.sin();
    let wall = OnWall {
        model: &m,
        friction: sc.contact.friction,
        slip_regularisation: sc.contact.slip_regularisation,
    };
    let at = |theta: f64| {
        let mut y = [0.0; state::DIM];
        y[state::X] = c * theta.cos();
        y[state::Y] = c * theta.sin();
        y[state::AXIAL] = m.x0 + m.applied_wob / m.axial_stiffness;
        wall.solve(&y)
    };
    let ws = at(-PI / 2.0);
    // Rounding of cos(-pi/2) ~ 6e-17 and of the force terms: 1e-12 relative.
    assert!((ws.normal_force - k0 * c).abs() < 1e-12 * k0 * c, "{ws:?}");
    assert!(
        ws.theta_dd.abs() < 1e-12 && ws.phi_dd.abs() < 1e-12,
        "{ws:?}"
    );
    // Displaced by eps along the wall, at rest: no slip, so no friction, and the weight's
    // tangential component pulls it back like a pendulum of length c:
    // M c theta'' = -W cos(theta), F_r = W (-sin theta) - k c.
    let eps = 0.1;
    let ws = at(-PI / 2.0 + eps);
    let w = m.gravity.lateral_weight();
    let expected = -w * eps.sin() / (m.mass * c);
    assert!(
        (ws.theta_dd - expected).abs() < 1e-12 * expected.abs(),
        "{ws:?}"
    );
    assert!((ws.normal_force - (w * eps.cos() - k0 * c)).abs() < 1e-9 * w);
}

#[test]
fn slant_well_loads_match_closed_forms() {
    // A straight hole at 30 degrees from the surface: every element has the side force
    // w_b dL sin(a) and no curvature, so the soft-string loads have closed forms
    // (seed 5.2, straight sections): H_off = cos(a) beta g sum(m L), friction torque
    // mu r w_b L sin(a) per section; the drill pipe's share splits linearly along it (half
    // to each end), the BHA's goes to the bit.
    let a = 30f64.to_radians();
    let dir = tempfile::tempdir().unwrap();
    let survey = dir.path().join("slant.csv");
    std::fs::write(
        &survey,
        "md_m,inc_deg,azi_deg\n0,30,45\n1000,30,45\n2466.2,30,45\n",
    )
    .unwrap();
    let hook_load = 3e5;
    let text = horizontal_with_well(&format!(
        "survey = {:?}\nstring = {:?}\nhook_load = {hook_load}\nfriction_speed = 0.02",
        survey.display().to_string(),
        manifest(STRING)
    ));
    let sc = BhaScenario::parse(&text, &dir.path().join("s.toml")).unwrap();
    let w = well_loads(&sc);
    let wb = |m: f64| BETA * G * m;
    let off_bottom: f64 = SECTIONS.iter().map(|(m, l)| wb(*m) * l).sum::<f64>() * a.cos();
    // Sums of ~100 terms of ~1e4 N: rounding ~1e-9 N; 1e-6 N is far below any physics.
    assert!((w.off_bottom_hook_load - off_bottom).abs() < 1e-6, "{w:?}");
    assert!((w.applied_wob - (off_bottom - hook_load)).abs() < 1e-6);
    assert!((w.gravity.inclination - a).abs() < 1e-12);
    let span = sc.bha.span;
    let lateral = 2.0 * span / PI * wb(SECTIONS[0].0) * a.sin();
    assert!((w.gravity.lateral_weight() - lateral).abs() < 1e-9 * lateral);
    // mu = 0.25; contact radii: collar ODs / 2, drill-pipe tool joint 0.1778 / 2.
    let mu = 0.25;
    let radii = [0.171 / 2.0, 0.140 / 2.0, 0.1778 / 2.0];
    let torque = |k: usize| mu * radii[k] * wb(SECTIONS[k].0) * SECTIONS[k].1 * a.sin();
    let on_bit = torque(0) + torque(1) + 0.5 * torque(2);
    let on_top = 0.5 * torque(2);
    let f = w.string_friction;
    assert!((f.bit - on_bit).abs() < 1e-9 * on_bit, "{f:?} vs {on_bit}");
    assert!((f.top - on_top).abs() < 1e-9 * on_top, "{f:?} vs {on_top}");
    assert!((w.surface_torque - (w.bit_torque + on_bit + on_top)).abs() < 1e-9 * w.surface_torque);
}
