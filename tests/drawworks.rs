//! The drawworks rig (`docs/rigs.md`): the analytical drawworks chain against closed forms and
//! the rack-and-pinion rig, the prototype against the analytical model, and bad tables.

use std::path::{Path, PathBuf};

mod common;

use common::{rackdrill, rackdrill_json};
use rackdrill::analytical::chain::ChainParams;
use rackdrill::analytical::wob_control::WobLoop;
use rackdrill::scenario::{Operation, RigKind, STANDARD_GRAVITY, Scenario};

fn scenario() -> Scenario {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out_drawworks.toml");
    Scenario::load(&path).unwrap()
}

/// The lower natural frequency (Hz) of the block on the rope (`k_r`, to a held drum) carrying the
/// one-element lumped string (`k_p`): masses `M_0` (top drive, block, hook, half the pipe) and
/// `M_1` (BHA, half the pipe), from the characteristic equation
/// `M_0 M_1 w^4 - (M_0 k_p + M_1 (k_r + k_p)) w^2 + k_r k_p = 0`.
fn two_dof_frequency(k_r: f64, k_p: f64, m0: f64, m1: f64) -> f64 {
    let b = m0 * k_p + m1 * (k_r + k_p);
    let w2 = (b - (b * b - 4.0 * m0 * m1 * k_r * k_p).sqrt()) / (2.0 * m0 * m1);
    w2.sqrt() / (2.0 * std::f64::consts::PI)
}

/// The run's ring-down frequency lies between the two-degree-of-freedom closed form with the rope
/// as long as at the start and as short as at the end of the hoist (the rope stiffens as the
/// block rises), less 0.5 % below for the damping (`sqrt(1 - zeta^2)`, 0.1 % at 5 %) and the
/// FFT peak's interpolation; the held-drum closed form ignores the drum, whose reduced mass is
/// 15 times the top's and whose loop holds its speed.
#[test]
fn frequency_between_the_closed_forms_of_start_and_end() {
    let s = scenario();
    let out = rackdrill::analytical::run::run(&s, s.simulation.duration).unwrap();
    let f = out.metric("oscillation_frequency").unwrap().value.unwrap();
    let d = s.rig.drawworks.as_ref().unwrap();
    let c = ChainParams::of(&s);
    let m0 = s.rig.top_drive_mass + d.block_mass + c.pipe_mass / 2.0;
    let m1 = c.bha_mass + c.pipe_mass / 2.0;
    let ea = d.rope_elastic_modulus * d.rope_metallic_area;
    let n = f64::from(d.lines);
    let k_rope = |z_b: f64| {
        n * n * ea / (n * (d.crown_height - z_b) + d.fast_line_length + d.deadline_length)
    };
    let rise = rackdrill::scenario::hoist_profile(0.5, 2.0, s.simulation.duration).0;
    let lo = two_dof_frequency(k_rope(d.block_height), c.stiffness, m0, m1);
    let hi = two_dof_frequency(k_rope(d.block_height + rise), c.stiffness, m0, m1);
    assert!(
        f >= lo * (1.0 - 0.005) && f <= hi,
        "{f} Hz not in [{lo}, {hi}]"
    );
    // The rope lowers the string's frequency below the clamped top's sqrt(k_p / M_1).
    let clamped = (c.stiffness / m1).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(f < clamped, "{f} vs {clamped}");
}

/// At rest the rope carries the buoyed string, the top drive, the block and the hook, to
/// rounding (1e-9). Hoisting steadily at `v`, the hook load (on the pipe top) is the buoyed
/// string weight plus the drag `(C_p + C_b) v`, to 1e-4: the steady value averages the last 20 %
/// of the run, where the ring-down (time constant about 10 s) has left under a percent of its
/// first swing (about 0.1 MN), and its cycles average out further.
#[test]
fn static_rope_force_and_steady_hook_load() {
    let s = scenario();
    let out = rackdrill::analytical::run::run(&s, s.simulation.duration).unwrap();
    let d = s.rig.drawworks.as_ref().unwrap();
    let c = ChainParams::of(&s);
    let w0 = out.record.get("pinion_force").unwrap()[0];
    let expected = c.buoyed_weight() + (s.rig.top_drive_mass + d.block_mass) * STANDARD_GRAVITY;
    assert!(
        (w0 - expected).abs() < 1e-9 * expected,
        "{w0} vs {expected}"
    );
    let steady = out.metric("steady_hook_load").unwrap().value.unwrap();
    let moving = c.buoyed_weight() + (c.pipe_drag + c.bha_drag) * 0.5;
    assert!(
        (steady - moving).abs() < 1e-4 * moving,
        "{steady} vs {moving}"
    );
}

/// `run --model both --json` on the shipped drawworks scenario: every tripping metric of the
/// prototype within 0.5 % of the analytical model's (the verification tolerance of the
/// rack-and-pinion rig, `docs/validation.md`).
#[test]
fn prototype_agrees_with_the_analytical_model() {
    let j = rackdrill_json(&[
        "run",
        "assets/scenarios/tripping_out_drawworks.toml",
        "--model",
        "both",
        "--json",
    ]);
    for m in [
        "bha_peak_accel",
        "time_to_steady_velocity",
        "steady_hook_load",
        "oscillation_frequency",
    ] {
        let d = j["metrics"][m]["rel_diff"].as_f64().unwrap_or(f64::NAN);
        assert!(d.abs() < 0.005, "{m}: {}", j["metrics"][m]);
    }
    assert_eq!(j["parameters"]["lines"], 10.0);
}

fn broken(edit: impl FnOnce(String) -> String) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out_drawworks.toml"),
    )
    .unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, edit(text)).unwrap();
    (dir, path)
}

/// An edit of the shipped file, the key the error must name and a phrase of its reason.
type BadCase = (fn(String) -> String, &'static str, &'static str);

/// Bad drawworks tables exit 2 naming the file, the key and the reason, without a panic.
#[test]
fn bad_drawworks_tables_exit_2_naming_the_key() {
    let cases: [BadCase; 5] = [
        (
            |t| t.replace("sheave_efficiency = 0.9615", "sheave_efficiency = 1.2"),
            "rig.drawworks.sheave_efficiency",
            "at most 1",
        ),
        (
            |t| t.replace("lines = 10 ", "lines = 0 "),
            "rig.drawworks.lines",
            "at least 1",
        ),
        (
            |t| t.replace("block_height = 3.0", "block_height = 20.0"),
            "rig.drawworks.block_height",
            "not below the crown",
        ),
        (
            |t| t.replace("motor_torque_max = 150000.0", "motor_torque_max = 50000.0"),
            "rig.drawworks.motor_torque_max",
            "less than the static load",
        ),
        (
            |t| {
                let a = t.find("[rig.drawworks]").unwrap();
                let b = t.find("[drillstring]").unwrap();
                format!("{}{}", &t[..a], &t[b..])
            },
            "rig.drawworks",
            "needs a [rig.drawworks] table",
        ),
    ];
    for (edit, key, reason) in cases {
        let (_dir, path) = broken(edit);
        let out = rackdrill(&["run", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{key}: {err}");
        assert!(
            err.contains("bad.toml") && err.contains(key) && err.contains(reason),
            "{err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// `compare-rigs --json`: both rigs' rows; the lowest axial frequencies are the closed forms of
/// the one-element lumped string, `sqrt(k_p / M_1)` clamped at the top (rack and pinion) and the
/// two-DOF form on the rope at the start's length (drawworks), to 1e-9 (an eigen solver against
/// a quadratic formula); only the rack-and-pinion rig pushes down.
#[test]
fn compare_rigs_rows_and_closed_form_frequencies() {
    let j = rackdrill_json(&["compare-rigs", "--json"]);
    // Without a file both shipped pairs run.
    assert!(j["drilling"]["rigs"].is_array(), "{j}");
    let rigs = j["tripping"]["rigs"].as_array().unwrap();
    assert_eq!(rigs.len(), 2);
    assert_eq!(rigs[0]["rig"], "rack_and_pinion");
    assert_eq!(rigs[1]["rig"], "drawworks");
    let v = |r: &serde_json::Value, m: &str| r["metrics"][m]["value"].as_f64().unwrap();
    let s = scenario();
    let d = s.rig.drawworks.as_ref().unwrap();
    let c = ChainParams::of(&s);
    let m0 = s.rig.top_drive_mass + d.block_mass + c.pipe_mass / 2.0;
    let m1 = c.bha_mass + c.pipe_mass / 2.0;
    let n = f64::from(d.lines);
    let k_r = n * n * d.rope_elastic_modulus * d.rope_metallic_area
        / (n * (d.crown_height - d.block_height) + d.fast_line_length + d.deadline_length);
    let clamped = (c.stiffness / m1).sqrt() / (2.0 * std::f64::consts::PI);
    let on_rope = two_dof_frequency(k_r, c.stiffness, m0, m1);
    for (got, want) in [
        (v(&rigs[0], "lowest_axial_frequency"), clamped),
        (v(&rigs[1], "lowest_axial_frequency"), on_rope),
    ] {
        assert!((got - want).abs() < 1e-9 * want, "{got} vs {want}");
    }
    assert_eq!(v(&rigs[0], "push_down"), 1.0);
    assert_eq!(v(&rigs[1], "push_down"), 0.0);
    for r in rigs {
        assert!(v(r, "dynamic_hook_ratio") > 1.0, "{r}");
    }
}

fn drilling() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/drilling_start_drawworks.toml");
    Scenario::load(&path).unwrap()
}

const RIGS: [RigKind; 2] = [RigKind::RackAndPinion, RigKind::Drawworks];

/// The steady drilling state built from the closed-form balance (every node at
/// `v = W_c / (K_rock + C)`, the strains from `K y = f`, the loop's states at rest) is a
/// solution of the assembled closed loop: the positions move at `v` (the drum pays out at `v`)
/// and every other rate vanishes to 1e-9 of the largest term of its row (a direct solve of a
/// 20 x 20 well-conditioned system leaves round-off of about 1e-13 of the loads).
#[test]
fn wob_loop_steady_state_solves_the_assembled_loop() {
    let s = drilling();
    let w_c = s.wob_control.unwrap().command;
    for kind in RIGS {
        let lp = WobLoop::of(&s, kind).unwrap().unwrap();
        let x = lp.steady_state(w_c, lp.rock);
        let v = w_c / (lp.rock + lp.drag);
        let n = lp.nodes();
        let mut dx = vec![0.0; x.len()];
        lp.rate_into(&x, w_c, lp.rock, &mut dx);
        let mut b = vec![0.0; x.len()];
        lp.rate_into(&vec![0.0; x.len()], w_c, lp.rock, &mut b);
        let a = lp.matrix(lp.rock);
        for i in 0..x.len() {
            let expected = if i < n {
                v
            } else if kind == RigKind::Drawworks && i == 2 * n {
                -v
            } else {
                0.0
            };
            let scale = b[i].abs() + (0..x.len()).map(|j| (a[(i, j)] * x[j]).abs()).sum::<f64>();
            assert!(
                (dx[i] - expected).abs() <= 1e-9 * scale.max(v),
                "{kind:?} row {i}: {} vs {expected} (scale {scale})",
                dx[i]
            );
        }
    }
}

/// The closed loop's gain at low frequency is the static balance's `K_rock / (K_rock + C)` (the
/// surface estimate does not see the drag on the moving string), to 1e-6 at 1e-7 Hz, where the
/// slowest closed-loop pole (above 1e-3 1/s) leaves a magnitude error of order `(omega / p)^2`.
#[test]
fn wob_loop_low_frequency_gain_is_the_static_balance() {
    let s = drilling();
    for kind in RIGS {
        let lp = WobLoop::of(&s, kind).unwrap().unwrap();
        let want = lp.rock / (lp.rock + lp.drag);
        let got = lp.response(1e-7).norm();
        assert!(
            (got - want).abs() < 1e-6 * want,
            "{kind:?}: {got} vs {want}"
        );
    }
}

/// The -3 dB bandwidth from the frequency response `c (j omega I - A)^-1 b` is the frequency at
/// which a time run (RK4, a sine of 5 % of the command) passes `1/sqrt 2` of the low-frequency
/// gain, to 1 %: the transient is left to decay for eight of the slowest time constants
/// (`e^-8` = 3e-4 of its size), the fit over four periods absorbs a linear drift, and RK4 at
/// `dt = 1 / max |lambda|` errs by far less than 1e-3 on the first harmonic.
#[test]
fn wob_bandwidth_agrees_with_a_time_run_at_that_frequency() {
    let s = drilling();
    let w_c = s.wob_control.unwrap().command;
    for kind in RIGS {
        let lp = WobLoop::of(&s, kind).unwrap().unwrap();
        let (bw, peak) = lp.bandwidth();
        let f = bw.expect("a bandwidth below 20 Hz");
        assert!(peak >= 1.0, "{kind:?}: peak {peak}");
        let g = rackdrill::analytical::wob_control::sine_gain(&lp, w_c, f).unwrap();
        let want = std::f64::consts::FRAC_1_SQRT_2;
        assert!((g - want).abs() < 0.01 * want, "{kind:?}: {g} at {f} Hz");
    }
}

/// `settling` on a sampled first-order step `1 - e^{-t/T}`: the 5 % band is left for good at
/// `T ln 20`, to one sample, and the integral error is `T` to the rectangle rule's `dt / 2`.
#[test]
fn settling_of_a_first_order_step() {
    use rackdrill::results::Record;
    let (tc, dt) = (2.0, 1e-3);
    let mut r = Record::new(&[("wob_at_bit", "N")]);
    for k in 0..=40_000 {
        let t = k as f64 * dt;
        r.push(t, &[1.0 - (-t / tc).exp()]);
    }
    let (settled, iae) = rackdrill::analytical::wob_control::settling(&r, 0.0, 1.0, 0.05);
    let settled = settled.unwrap();
    assert!((settled - tc * 20f64.ln()).abs() <= dt, "{settled}");
    assert!((iae - tc).abs() <= dt, "{iae}");
}

/// `compare-rigs --drilling FILE --json`: both rigs' WOB rows; the top force the command needs is
/// `W_c - W_tot` with the buoyed weight of the string and each rig's travelling assembly computed
/// here, the steady WOB shortfall is `C / (K_rock + C)`, and only the rack-and-pinion rig could
/// push the string down.
#[test]
fn compare_rigs_drilling_rows() {
    let j = rackdrill_json(&[
        "compare-rigs",
        "--drilling",
        "assets/scenarios/drilling_start_drawworks.toml",
        "--json",
    ]);
    assert!(j.get("tripping").is_none(), "{j}");
    let rigs = j["drilling"]["rigs"].as_array().unwrap();
    assert_eq!(rigs[0]["rig"], "rack_and_pinion");
    assert_eq!(rigs[1]["rig"], "drawworks");
    let v = |r: &serde_json::Value, m: &str| r["metrics"][m]["value"].as_f64().unwrap();
    let s = drilling();
    let w = s.wob_control.unwrap();
    let c = ChainParams::of(&s);
    let g = STANDARD_GRAVITY;
    let tops = [
        s.rig.top_drive_mass,
        s.rig.top_drive_mass + s.rig.drawworks.as_ref().unwrap().block_mass,
    ];
    let Operation::Drilling {
        rock_resistance, ..
    } = s.operation
    else {
        panic!("a drilling scenario")
    };
    let shortfall = (c.pipe_drag + c.bha_drag) / (rock_resistance + c.pipe_drag + c.bha_drag);
    for (r, top) in rigs.iter().zip(tops) {
        let want = w.command - (c.buoyed_weight() + top * g);
        let got = v(r, "top_force_required");
        assert!((got - want).abs() < 1e-9 * want.abs(), "{got} vs {want}");
        let got = v(r, "steady_wob_error");
        assert!((got - shortfall).abs() < 1e-12, "{got} vs {shortfall}");
        assert!(v(r, "wob_bandwidth") > 0.0);
        assert_eq!(v(r, "command_reachable"), 1.0);
    }
    assert!(v(&rigs[0], "push_down_capacity") > v(&rigs[1], "push_down_capacity"));
}

/// Bad WOB-control tables exit 2 naming the key and the reason, without a panic.
#[test]
fn bad_wob_control_tables_exit_2_naming_the_key() {
    // The tripping file runs 60 s.
    let table = "\n[wob_control]\ncommand = 100000.0\ncommand_step = 20000.0\n\
                 rock_resistance_after = 3.6e7\nstep_time = 30.0\n";
    let cases: [(String, &str, &str); 2] = [
        // On the tripping file: no rock under the bit.
        (table.to_owned(), "wob_control", "needs the bit on rock"),
        (
            table.replace("step_time = 30.0", "step_time = 60.0"),
            "wob_control.step_time",
            "not inside simulation.duration",
        ),
    ];
    for (extra, key, reason) in cases {
        let (_dir, path) = broken(|t| {
            let at = t.find("[simulation]").unwrap();
            format!("{}{extra}\n{}", &t[..at], &t[at..])
        });
        let out = rackdrill(&["run", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{key}: {err}");
        assert!(err.contains(key) && err.contains(reason), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// The state-space frequency response of the WOB loop against a second formulation written
/// here from the equations of `docs/rigs.md`, "WOB control": the second-order chain
/// `(-w^2 M + j w C + K) Y = F` in the frequency domain with the rig's equations beside it
/// (rack and pinion: lag, damper and trim; drawworks: rope, drum, velocity loop and
/// autodriller), solved for the WOB at the bit. Both are direct solves of the same linear model,
/// so they agree to round-off: 1e-8 relative, from 1e-3 to 3 Hz.
#[test]
fn wob_response_matches_a_second_order_formulation() {
    use nalgebra::{Complex, DMatrix, DVector};
    use rackdrill::analytical::chain::Chain;
    use rackdrill::analytical::driven::VelocityLoop;
    use rackdrill::analytical::wob_control::Gains;
    use rackdrill::scenario::MassModel;
    let s = drilling();
    let mut p = ChainParams::of(&s);
    p.mass_model = MassModel::Lumped;
    let chain = Chain::assemble(&p);
    let (m, c, k) = (
        chain.mass.to_dense(),
        chain.damping.to_dense(),
        chain.stiffness.to_dense(),
    );
    let nodes = m.nrows();
    let bit = nodes - 1;
    let d = s.rig.drawworks.as_ref().unwrap();
    let tau = s.rig.motor_time_constant;
    let lines = f64::from(d.lines);
    let rope_ea = d.rope_elastic_modulus * d.rope_metallic_area;
    let k_r = lines * lines * rope_ea
        / (lines * (d.crown_height - d.block_height) + d.fast_line_length + d.deadline_length);
    let m_d = d.drum_inertia * (lines / d.drum_radius).powi(2);
    let (k_v, k_i) = (VelocityLoop::VELOCITY_GAIN, VelocityLoop::INTEGRAL_GAIN);
    let j = Complex::new(0.0, 1.0);
    for kind in RIGS {
        let lp = WobLoop::of(&s, kind).unwrap().unwrap();
        let top = match kind {
            RigKind::RackAndPinion => s.rig.top_drive_mass,
            RigKind::Drawworks => s.rig.top_drive_mass + d.block_mass,
        };
        for f in [1e-3, 1e-2, 0.05, 0.1, 0.3, 1.0, 3.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let extra = if kind == RigKind::Drawworks { 4 } else { 2 };
            let dim = nodes + extra;
            let mut a = DMatrix::<Complex<f64>>::zeros(dim, dim);
            let mut b = DVector::<Complex<f64>>::zeros(dim);
            for r in 0..nodes {
                for q in 0..nodes {
                    a[(r, q)] = Complex::from(-w * w * m[(r, q)] + k[(r, q)]) + j * w * c[(r, q)];
                }
            }
            a[(0, 0)] -= Complex::from(w * w * top);
            a[(bit, bit)] += j * w * lp.rock;
            match lp.gains {
                Gains::RackAndPinion { damping, trim } => {
                    let (fp, q) = (nodes, nodes + 1);
                    a[(0, fp)] = Complex::from(-1.0);
                    // (j w tau + 1) F_p + c_a j w Y_0 - Q = W_c
                    a[(fp, fp)] = j * w * tau + 1.0;
                    a[(fp, 0)] = j * w * damping;
                    a[(fp, q)] = Complex::from(-1.0);
                    b[fp] = Complex::from(1.0);
                    // j w Q + K_I F_p = K_I W_c
                    a[(q, q)] = j * w;
                    a[(q, fp)] = Complex::from(trim);
                    b[q] = Complex::from(trim);
                }
                Gains::Drawworks {
                    proportional,
                    integral,
                    ..
                } => {
                    let (xd, fm, iv, iw) = (nodes, nodes + 1, nodes + 2, nodes + 3);
                    a[(0, 0)] += Complex::from(k_r);
                    a[(0, xd)] += Complex::from(k_r);
                    // -w^2 m_d X_d = F_m - k_r (Y_0 + X_d)
                    a[(xd, xd)] = Complex::from(-w * w * m_d + k_r);
                    a[(xd, fm)] = Complex::from(-1.0);
                    a[(xd, 0)] = Complex::from(k_r);
                    // j w I_w = e = W_c + k_r (Y_0 + X_d)
                    a[(iw, iw)] = j * w;
                    a[(iw, 0)] = Complex::from(-k_r);
                    a[(iw, xd)] = Complex::from(-k_r);
                    b[iw] = Complex::from(1.0);
                    // j w I_v = v_ref - j w X_d, v_ref = -K_P e - K_I I_w
                    a[(iv, iv)] = j * w;
                    a[(iv, iw)] = Complex::from(integral);
                    a[(iv, xd)] = j * w + proportional * k_r;
                    a[(iv, 0)] = Complex::from(proportional * k_r);
                    b[iv] = Complex::from(-proportional);
                    // (j w tau + 1) F_m = m_d (K_v j w I_v + K_i I_v) + k_r (Y_0 + X_d)
                    a[(fm, fm)] = j * w * tau + 1.0;
                    a[(fm, iv)] = -(j * w * k_v + k_i) * m_d;
                    a[(fm, 0)] = Complex::from(-k_r);
                    a[(fm, xd)] = Complex::from(-k_r);
                }
            }
            let x = a.lu().solve(&b).unwrap();
            let want = x[bit] * j * w * lp.rock;
            let got = lp.response(f);
            assert!(
                (got - want).norm() < 1e-8 * want.norm(),
                "{kind:?} at {f} Hz: {got} vs {want}"
            );
        }
    }
}
