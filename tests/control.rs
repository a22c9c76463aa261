//! Top-drive controllers of the coupled BHA model (docs/control.md): the drive impedance and
//! the torsional-wave reflection coefficient of each controller, measured on the model's own
//! drive equations, against the transmission-line closed form; and what the soft-torque
//! (impedance) loop does to stick-slip on the reference scenario and its map.

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::Complex;
use rackdrill::bha::control::{TopControl, characteristic_impedance};
use rackdrill::bha::equations::{BhaModel, state};
use rackdrill::bha::params::{ControlKind, ImpedanceMethod};
use rackdrill::bha::sweep::{StickFree, linspace, sweep};
use rackdrill::bha::{BhaScenario, run_scenario};
use rackdrill::integrate::{OdeSystem, OutputClock, rk4};

const REFERENCE: &str = "assets/scenarios/vertical_stick_slip.toml";

fn with_control(kind: ControlKind) -> BhaScenario {
    let mut sc = BhaScenario::load(Path::new(REFERENCE)).expect("reference scenario loads");
    sc.drive.control = kind;
    sc.validate()
        .expect("the reference holds every controller's table");
    sc
}

/// `control = "impedance"` with `method = "soft_torque"`.
fn soft_torque() -> BhaScenario {
    let mut sc = with_control(ControlKind::Impedance);
    sc.drive.impedance.as_mut().unwrap().method = ImpedanceMethod::SoftTorque;
    sc.validate().unwrap();
    sc
}

/// The controllers compared: name and scenario.
fn controllers() -> [(&'static str, BhaScenario); 4] {
    [
        ("stiff", with_control(ControlKind::Stiff)),
        ("pi", with_control(ControlKind::Pi)),
        ("z_torque", with_control(ControlKind::Impedance)),
        ("soft_torque", soft_torque()),
    ]
}

/// The table, motor and controller of a built model, driven by a prescribed string torque:
/// the BHA angle is set at each instant so that the model's own `top_torque` is
/// `T_s + A sin(w t)`, `T_s` the steady one. States: `phi_rt`, `phi_rt'`, `I`.
struct TopDrive<'a> {
    model: &'a BhaModel,
    steady_torque: f64,
    amplitude: f64,
    omega: f64,
}

impl TopDrive<'_> {
    fn full_state(&self, t: f64, x: &[f64]) -> [f64; state::DIM] {
        let mut y = self.model.initial_state(0.0);
        let torque = self.steady_torque + self.amplitude * (self.omega * t).sin();
        y[state::PHI_RT] = x[0];
        y[state::OMEGA_RT] = x[1];
        y[state::CURRENT] = x[2];
        y[state::PHI] = x[0] - torque / self.model.torsional_stiffness;
        y
    }
}

impl OdeSystem for TopDrive<'_> {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let y = self.full_state(t, x);
        let mut dy = [0.0; state::DIM];
        self.model
            .axial_and_drive_rhs(t, &y, &self.model.loads(&y), &mut dy);
        dx[0] = dy[state::PHI_RT];
        dx[1] = dy[state::OMEGA_RT];
        dx[2] = dy[state::CURRENT];
    }
}

/// The drive impedance `Z_td = tau / dw` (complex amplitudes; `tau` the torque the string
/// applies to the table, `dw` the table's speed deviation) measured on the model at angular
/// frequency `omega`: integrated from the steady state until the start-up transient has
/// decayed (e^-20 at least: `settle` seconds), then `dw(t)` projected on sin and cos over 20
/// whole periods.
fn measured_impedance(model: &BhaModel, omega: f64, settle: f64) -> Complex<f64> {
    let nk = model.gear_ratio * model.motor_constant;
    let w_d = model.top_speed;
    let load = model.steady_load(w_d);
    let drive = TopDrive {
        model,
        steady_torque: load - model.table_damping * w_d,
        amplitude: 100.0,
        omega,
    };
    let period = 2.0 * PI / omega;
    let start = (settle / period).ceil() * period;
    let end = start + 20.0 * period;
    let dt = period / 4000.0;
    let mut x = [0.0, w_d, load / nk];
    let (mut a, mut b) = (0.0, 0.0);
    let mut clock = OutputClock::new(0.0, dt);
    rk4(&drive, 0.0, &mut x, end, dt, &mut clock, |t, x| {
        // Rectangle rule over whole periods: exact for the projection of a sinusoid.
        if t >= start - 0.5 * dt && t < end - 0.5 * dt {
            a += (x[1] - w_d) * (omega * t).sin() * dt;
            b += (x[1] - w_d) * (omega * t).cos() * dt;
        }
    })
    .expect("drive integrates");
    let span = end - start;
    let (a, b) = (2.0 * a / span, 2.0 * b / span);
    // dw = a sin + b cos = Re((b - i a) e^{i w t}); the string torque on the table is
    // -top_torque, whose varying part -A sin(w t) has the amplitude i A.
    Complex::new(0.0, drive.amplitude) / Complex::new(b, -a)
}

/// The closed form of the drive impedance, from the table equation `J w' = tau - c_rt w + T_m`
/// (001 §5.1) and the controller: the stiff motor `T_m = -G dw`, `G = (n K_m)^2 / (R_m + i w L)`;
/// the PI loop `T_m = -omega_c / (omega_c + i w) (k_p - i k_i / w) dw`; Z-torque
/// `T_m = -G (dw - tau / Z)`, so `Z_td = (i w J + c_rt + G) Z / (Z + G)` (docs/control.md).
fn closed_form_impedance(model: &BhaModel, omega: f64) -> Complex<f64> {
    let i = Complex::i();
    let mechanical = i * omega * model.top_inertia + model.table_damping;
    let nk = model.gear_ratio * model.motor_constant;
    let g = nk * nk / (model.resistance + i * omega * model.inductance);
    match model.control {
        TopControl::Stiff => mechanical + g,
        TopControl::Speed(s) => {
            let lag = s.current_bandwidth / (s.current_bandwidth + i * omega);
            mechanical + lag * (s.proportional_gain - i * s.integral_gain / omega)
        }
        TopControl::ZTorque(z) => (mechanical + g) * z.impedance / (z.impedance + g),
    }
}

/// Reflection coefficient of the angular velocity of a torsional wave arriving at a top of
/// impedance `z_top` along a pipe of impedance `z`: `r = (Z - Z_td) / (Z + Z_td)` (the
/// transmission-line boundary condition; docs/control.md).
fn reflection(z: f64, z_top: Complex<f64>) -> Complex<f64> {
    (z - z_top) / (z + z_top)
}

#[test]
fn pipe_impedance_is_the_hand_computed_value_and_sqrt_k_t_j_pipe() {
    let sc = with_control(ControlKind::Impedance);
    let p = sc.drive.impedance.as_ref().unwrap();
    // By hand: I_p = pi/32 (0.140^4 - 0.119^4) = pi/32 x 1.8362608e-4 = 1.8027448e-5 m^4,
    // sqrt(80.8e9 x 7850) = 2.5184916e7 kg/(m^2 s): Z = 454.020 N m s/rad.
    let z = characteristic_impedance(p);
    assert!((z - 454.020).abs() < 1e-3, "Z = {z}");
    // Second formulation, the lumped string: Z = sqrt(k_T J_pipe) with J_pipe = rho I_p L_p and
    // L_p = 2000 m, the pipe length behind bha.torsional_stiffness = G I_p / L_p. The file's
    // k_T = 728.03 N m/rad is 0.038 % below G I_p / L_p = 728.31 N m/rad, so the two agree
    // to half that, 1.9e-4: 3e-4 allows for it.
    let ip = PI / 32.0 * (0.14_f64.powi(4) - 0.119_f64.powi(4));
    let lumped = (sc.bha.torsional_stiffness * 7850.0 * ip * 2000.0).sqrt();
    assert!((z / lumped - 1.0).abs() < 3e-4, "{z} vs {lumped}");
}

#[test]
fn drive_impedance_and_reflection_on_the_model_match_the_closed_form() {
    let omega_s = 2.0
        * PI
        * BhaModel::new(&with_control(ControlKind::Stiff))
            .unwrap()
            .torsional_frequency();
    for (kind, sc) in controllers() {
        let model = BhaModel::new(&sc).unwrap();
        let z = characteristic_impedance(sc.drive.impedance.as_ref().unwrap());
        // Slowest decay rate of the drive's start-up transient: the impedance loop's
        // (k_p + c_rt) / (2 J_td) = 0.135 1/s, so 150 s leaves e^-20.
        for omega in [0.5 * omega_s, omega_s, 2.0 * omega_s] {
            let measured = measured_impedance(&model, omega, 150.0);
            let exact = closed_form_impedance(&model, omega);
            // RK4 at 4000 steps a period, phase error ~ (w h)^4 / 120 < 1e-14; the projection
            // over whole periods is exact for the sinusoid; the transient left is e^-20.
            // 1e-6 of |Z_td| covers the rounding of the ~1e6 steps.
            assert!(
                (measured - exact).norm() < 1e-6 * exact.norm(),
                "{kind} at {omega} rad/s: measured {measured}, closed form {exact}"
            );
            let (rm, re) = (reflection(z, measured), reflection(z, exact));
            assert!((rm - re).norm() < 1e-6, "{kind}: r {rm} vs {re}");
            println!(
                "{kind} w = {omega:.4} rad/s: Z_td = {measured:.2}, |r| = {:.4}",
                rm.norm()
            );
        }
        let r = |omega| reflection(z, measured_impedance(&model, omega, 150.0)).norm();
        let r_s = r(omega_s);
        match kind {
            // The seed's motor is nearly a fixed end: back-EMF damping (n K_m)^2 / R_m =
            // 145 800 N m s/rad is 321 Z.
            "stiff" => assert!(r_s > 0.99, "stiff |r| = {r_s}"),
            // k_p = 8575 N m s/rad = 18.9 Z: |r| about 0.9 with the reactance.
            "pi" => assert!(r_s > 0.85, "pi |r| = {r_s}"),
            // Z-torque: Z_td = Z (1 + O(w J / |G|, Z / |G|)), a few per cent at most below
            // 2 w_s: it absorbs at every frequency of the string.
            "z_torque" => {
                for omega in [0.5 * omega_s, omega_s, 2.0 * omega_s] {
                    assert!(r(omega) < 0.05, "z_torque |r| = {} at {omega}", r(omega));
                }
            }
            // SoftTorque: Z_td(w_s) = Z + c_rt up to the current-loop lag, r = -c_rt/(2Z + c_rt)
            // = -0.011 and a lag term of w_s / omega_c x k_i / w_s / (2 Z) ~ 0.03; narrow band:
            // away from w_s the reactance w J_td - k_i / w returns.
            _ => {
                assert!(r_s < 0.05, "soft_torque |r| = {r_s}");
                assert!(r(0.5 * omega_s) > 0.5, "soft_torque is narrow band");
            }
        }
    }
}

#[test]
fn impedance_control_ends_stick_slip_at_the_reference_operating_point() {
    let (_, stiff) = run_scenario(&with_control(ControlKind::Stiff)).unwrap();
    let (_, matched) = run_scenario(&with_control(ControlKind::Impedance)).unwrap();
    println!(
        "stick fraction at 11.5 rad/s, 100 kN: stiff {}, impedance (z_torque) {}",
        stiff.stick_fraction, matched.stick_fraction
    );
    assert!(
        stiff.stick_fraction > 0.0,
        "the reference sticks with the stiff loop"
    );
    assert_eq!(matched.stick_fraction, 0.0);
}

#[test]
fn impedance_control_at_least_doubles_the_stick_free_share_of_the_default_map() {
    // The default grid of `rackdrill sweep` (4:30:14 rad/s x 50:150:5 kN) with the scenario's
    // 60 s runs: the whole map, not a reduced one (its cost: docs/control.md).
    let speeds = linspace(4.0, 30.0, 14);
    let wobs = linspace(50_000.0, 150_000.0, 5);
    let share = |kind| {
        let free = StickFree::of(&sweep(&with_control(kind), &speeds, &wobs, || {}));
        println!("{kind}: {free:?}");
        assert_eq!(free.failed, 0, "{kind}: every point runs");
        free.share().unwrap()
    };
    let (stiff, soft) = (share(ControlKind::Stiff), share(ControlKind::Impedance));
    println!("stick-free share: stiff {stiff:.4}, impedance {soft:.4}");
    assert!(soft > stiff, "impedance {soft} vs stiff {stiff}");
    assert!(soft >= 2.0 * stiff, "impedance {soft} vs stiff {stiff}");
}

#[test]
fn bad_drive_tables_name_the_file_the_key_and_the_reason() {
    let text = std::fs::read_to_string(REFERENCE).unwrap();
    let file = Path::new("bad_drive.toml");
    let cases = [
        (
            r#"control = "stiff""#,
            r#"control = "soft""#,
            "drive.control",
        ),
        (
            "proportional_gain = 8575.0",
            "proportional_gain = -1.0",
            "drive.pi.proportional_gain",
        ),
        (
            "pipe_inner_diameter = 0.119",
            "pipe_inner_diameter = 0.150",
            "drive.impedance.pipe_inner_diameter",
        ),
        (
            r#"method = "z_torque""#,
            r#"method = "z""#,
            "drive.impedance.method",
        ),
        (
            "current_bandwidth = 200.0",
            "current_bandwidth = 0.0",
            "drive.current_bandwidth",
        ),
    ];
    for (from, to, key) in cases {
        assert!(text.contains(from), "{from}");
        // The ranges of a controller's table are checked when it is selected.
        let selected = match key {
            "drive.pi.proportional_gain" | "drive.current_bandwidth" => r#"control = "pi""#,
            "drive.impedance.pipe_inner_diameter" => r#"control = "impedance""#,
            _ => r#"control = "stiff""#,
        };
        let bad = text
            .replace(from, to)
            .replace(r#"control = "stiff""#, selected);
        let e = BhaScenario::parse(&bad, file).unwrap_err().to_string();
        assert!(
            e.contains("bad_drive.toml") && e.contains(key),
            "{key}: {e}"
        );
    }
    // A controller without its table.
    let pi_table = &text[text.find("[drive.pi]").unwrap()..text.find("[drive.impedance]").unwrap()];
    let no_pi = text
        .replace(pi_table, "")
        .replace(r#"control = "stiff""#, r#"control = "pi""#);
    let e = BhaScenario::parse(&no_pi, file).unwrap_err().to_string();
    assert!(
        e.contains("drive.pi") && e.contains("table required"),
        "{e}"
    );
}

#[test]
fn sweep_control_without_its_table_is_bad_input() {
    use rackdrill::cli::ModelArgs;
    use rackdrill::cli::sweep::{SweepArgs, run_sweep};
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(REFERENCE).unwrap();
    let cut = text.find("[drive.pi]").unwrap()..text.find("[axial]").unwrap();
    let scenario = dir.path().join("no_tables.toml");
    std::fs::write(&scenario, text.replace(&text[cut], "")).unwrap();
    let args = SweepArgs {
        scenario: scenario.clone(),
        speeds: Some("10:10:1".into()),
        wobs: Some("100000:100000:1".into()),
        out: dir.path().join("map.csv"),
        run: ModelArgs {
            duration: Some(25.0),
            ..Default::default()
        },
        control: Some(ControlKind::Impedance),
        json: true,
        ..Default::default()
    };
    let e = run_sweep(&args).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    let msg = e.to_string();
    assert!(
        msg.contains("no_tables.toml")
            && msg.contains("drive.impedance")
            && msg.contains("table required"),
        "{msg}"
    );
}
