//! The validation cases of `rackdrill validate` (`docs/validation.md`).

use super::convergence;
use super::report::{ATTRIBUTION_TOLERANCE, CaseReport, Comparison, PaperValues, Row};
use crate::analytical::continuum::fundamental_omega;
use crate::analytical::derrick::DerrickParams;
use crate::analytical::driven::{self, VelocityLoop};
use crate::analytical::run as analytical;
use crate::error::Error;
use crate::prototype::model::PrototypeModel;
use crate::prototype::settings::GearRig;
use crate::prototype::urdf_gen::SPACING_PITCHES;
use crate::prototype::{self, Fidelity, PrototypeError};
use crate::results::RunOutput;
use crate::results::signal;
use crate::scenario::shipped as shipped_scenario;
use crate::scenario::{GearCoupling, MassModel, Operation, Scenario, StringProperties};

/// Case names, in report order.
pub const CASES: &[&str] = &[
    "derrick",
    "tripping_out",
    "paper_tripping",
    "drilling_start",
    "paper_drilling",
    "load_reversal",
    "gear_rig",
    "well_torque_drag",
];

/// Verification tolerance (`docs/validation.md`, "Sources of the tolerances"): the same physics in two codes agrees to 0.5 %.
pub const VERIFICATION_TOLERANCE: f64 = 0.005;

/// Elements of the verification runs: enough to be a real chain, cheap in CI.
pub const VERIFICATION_ELEMENTS: usize = 10;

/// Elements of the full-fidelity prototype (`docs/validation.md`: n >= 100).
pub const FULL_ELEMENTS: usize = 100;

/// Tolerance of the load-reversal case's `load_sharing_min` row (`docs/validation.md`, "Sources
/// of the tolerances", load share).
pub const LOAD_SHARE_TOLERANCE: f64 = 0.02;

/// Elements of the wave-delay check (`docs/validation.md`: n >= 300, so that `L/c` spans many steps).
pub const WAVE_ELEMENTS: usize = 300;

/// The shipped scenario a case runs (`assets/scenarios/`), where it runs one: the rig the Rerun
/// sink draws beside the case's runs.
pub fn scenario_file(case: &str) -> Option<&'static str> {
    match case {
        "tripping_out" => Some("tripping_out.toml"),
        "paper_tripping" => Some("paper_tripping.toml"),
        "drilling_start" | "paper_drilling" => Some("drilling_start.toml"),
        "load_reversal" | "gear_rig" => Some("load_reversal.toml"),
        _ => None,
    }
}

/// Runs one case by name; the runs it made are returned for the Rerun sink.
pub fn run_case(name: &str) -> Result<(CaseReport, Vec<RunOutput>), Error> {
    let (metrics, runs) = match name {
        "derrick" => (derrick(), Vec::new()),
        "tripping_out" => tripping()?,
        "paper_tripping" => paper_tripping()?,
        "drilling_start" => drilling()?,
        "paper_drilling" => paper_drilling()?,
        "load_reversal" => load_reversal()?,
        "gear_rig" => gear_rig()?,
        "well_torque_drag" => (super::well_torque_drag::rows()?, Vec::new()),
        other => return Err(Error::Usage(format!("unknown validation case `{other}`"))),
    };
    Ok((
        CaseReport {
            case: name.to_owned(),
            metrics,
        },
        runs,
    ))
}

fn load(name: &str) -> Result<Scenario, Error> {
    Ok(Scenario::load(&shipped_scenario(name))?)
}

fn value(out: &RunOutput, name: &str) -> Option<f64> {
    out.metric(name).and_then(|m| m.value)
}

/// Rows comparing the named metrics of two runs.
fn compare(
    a: &RunOutput,
    p: &RunOutput,
    names: &[(&str, Option<f64>, &str)],
    comparison: Comparison,
) -> Vec<Row> {
    names
        .iter()
        .map(|(name, tol, remark)| {
            let unit = a.metric(name).map_or("", |m| m.unit);
            Row::new(
                name,
                unit,
                value(a, name),
                value(p, name),
                *tol,
                comparison,
                *remark,
            )
        })
        .collect()
}

/// Validation rows: the paper's error for the same row is the bar to beat, reported in the
/// remark with the physical explanation (`why`) and what would close a gap; these rows carry
/// no pass tolerance (report the error and explain it, as 000 Table 3 does).
fn validate_rows(seed: &RunOutput, full: &RunOutput, rows: &[(&str, f64, &str)]) -> Vec<Row> {
    rows.iter()
        .map(|(name, paper, why)| {
            let mut row = Row::new(
                name,
                seed.metric(name).map_or("", |m| m.unit),
                value(seed, name),
                value(full, name),
                None,
                Comparison::Validation,
                "",
            );
            let verdict = match row.rel_error {
                Some(e) if e <= *paper => "beats",
                Some(_) => "does not beat",
                None => "cannot be compared with",
            };
            row.remark = format!("{verdict} the paper's {:.1} %: {why}", 100.0 * paper);
            row
        })
        .collect()
}

fn with_elements(s: &Scenario, n: usize, mass: MassModel) -> Scenario {
    let mut s = s.clone();
    s.drillstring.elements = n;
    s.drillstring.mass_model = mass;
    s
}

/// The derrick case (`docs/validation.md`, "The derrick case"): 000 §2.1's single-degree-of-
/// freedom derrick and the prototype's mast against the exact fixed-free bar (Timoshenko, Young
/// and Weaver, "Vibration Problems in Engineering", the longitudinal vibration of a bar with a
/// mass at its end; `beta = pi/2` bare), bare and with the carriage braked at the top (an end mass
/// `M = m_t`, `beta tan beta = m_d / M`).
/// - The SDOF is Rayleigh's quotient of the linear mode shape: `sqrt(3 k_d / m_d)` bare and
///   `sqrt(k_d / (m_d/3 + M))` with the end mass, an upper bound of the exact value
///   (`2 sqrt(3)/pi` = 1.103 times it bare). Validation rows, without a tolerance.
/// - The prototype's mast is the bar in N lumped links (`prototype::urdf_gen::DerrickParams`):
///   bare, the frequency of its free vibration in a run ([`prototype::scenario_run::mast_release`],
///   100 periods); braked, the first mode of the assembled chain with `M` on its top node
///   (`PrototypeModel::mast_mode`). Verification rows: the lumped chain's discretisation error
///   is `1 - sin(x)/x` at `x = pi/4N` bare (its first mode `2 N sqrt(k_d/m_d) sin(x)` against
///   `(pi/2) sqrt(k_d/m_d)`), and less with an end mass, which makes the mode shape more nearly
///   linear, where a lumped chain is exact; the tolerance is that bound plus 1e-3 for the run's
///   integration and measurement (`tests/prototype_verification.rs`).
fn derrick() -> Vec<Row> {
    let Ok(s) = load("tripping_out.toml") else {
        return Vec::new();
    };
    let der = &s.rig.derrick;
    let d = DerrickParams::of(der, s.simulation.gravity);
    let c = (der.elastic_modulus / (der.mass_factor * der.density)).sqrt();
    let hz = |omega: f64| omega / std::f64::consts::TAU;
    let exact = |tip: f64| hz(fundamental_omega(d.mass, tip, c, der.height));
    let m_t = s.rig.top_drive_mass;
    let mut rows = vec![
        Row::new(
            "frequency_bare",
            "Hz",
            Some(d.frequency()),
            Some(exact(0.0)),
            None,
            Comparison::Validation,
            "2.1's sqrt(3 k_d/m_d) (Rayleigh, linear mode shape) against the exact fixed-free bar, \
             (pi/2) c/L: an upper bound, 2 sqrt(3)/pi = 1.103 times it",
        ),
        Row::new(
            "frequency_braked_carriage",
            "Hz",
            Some(hz(d.omega_with_top_mass(m_t))),
            Some(exact(m_t)),
            None,
            Comparison::Validation,
            format!(
                "the carriage braked at the top ({m_t:.0} kg, the travelling assembly): 2.1 with the end \
                 mass, sqrt(k_d/(m_d/3 + M)), against the exact bar with an end mass, beta tan beta = m_d/M, \
                 beta c/L; the heavy end mass makes the linear mode shape nearly exact"
            ),
        ),
    ];
    let mast = || -> Result<(f64, f64, usize), PrototypeError> {
        let (_, bare) = prototype::scenario_run::mast_release(&s, 100.0)?;
        let p = prototype::scenario_run::params(&s, Fidelity::FULL)?;
        let links = p.rig.derrick.map_or(0, |d| d.links);
        let model = PrototypeModel::new(p)?;
        let braked = model.mast_mode(m_t).map_or(f64::NAN, hz);
        Ok((bare, braked, links))
    };
    let (bare, braked, links) = mast().unwrap_or((f64::NAN, f64::NAN, 0));
    let x = std::f64::consts::PI / (4.0 * links as f64);
    let bound = 1.0 - x.sin() / x + 1e-3;
    rows.extend([
        Row::new(
            "mast_frequency_bare",
            "Hz",
            Some(exact(0.0)),
            Some(bare),
            Some(bound),
            Comparison::Verification,
            format!(
                "the exact fixed-free bar against the prototype's mast of {links} lumped links released \
                 under a constant load (the carriage held by its motors): its free vibration in a run, \
                 100 periods; tolerance the lumped chain's bound 1 - sin(x)/x, x = pi/4N, plus 1e-3"
            ),
        ),
        Row::new(
            "mast_frequency_braked_carriage",
            "Hz",
            Some(exact(m_t)),
            Some(braked),
            Some(bound),
            Comparison::Verification,
            format!(
                "the exact bar with the end mass M = {m_t:.0} kg against the first mode of the prototype's \
                 assembled mast ({links} links) with M on its top node; an end mass lowers the \
                 discretisation error below the bare bound"
            ),
        ),
    ]);
    rows
}

/// Verification rows (n-element chain against the prototype, same physics) and the two runs
/// of the validation rows (the seed's model, the full-fidelity prototype).
fn verify_and_run(
    s: &Scenario,
    names: [&str; 4],
    remark: &str,
    full_fidelity: Fidelity,
) -> Result<(Vec<Row>, RunOutput, RunOutput), Error> {
    let duration = s.simulation.duration;
    let tol = Some(VERIFICATION_TOLERANCE);
    let sv = with_elements(s, VERIFICATION_ELEMENTS, MassModel::Lumped);
    let a_n = analytical::run(&sv, duration)?;
    let p_n = prototype::run(&sv, duration, Fidelity::VERIFICATION)?;
    let rows = compare(
        &a_n,
        &p_n,
        &names.map(|n| (n, tol, remark)),
        Comparison::Verification,
    );
    let seed = analytical::run(s, duration)?;
    let full = prototype::run(
        &with_elements(s, FULL_ELEMENTS, MassModel::Lumped),
        duration,
        full_fidelity,
    )?;
    Ok((rows, seed, full))
}

fn tripping() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    let s = load("tripping_out.toml")?;
    let (mut rows, seed, full) = verify_and_run(
        &s,
        [
            "bha_peak_accel",
            "time_to_steady_velocity",
            "steady_hook_load",
            "oscillation_frequency",
        ],
        "n = 10 lumped, rigid coupling, ideal drive: same physics, two codes",
        Fidelity::FULL,
    )?;
    rows.extend(validate_rows(
        &seed,
        &full,
        &[
            (
                "bha_peak_accel",
                0.076,
                "the seed's single consistent element (n = 1) against n = 100 lumped with the flexible mast, \
                 motors and tooth contact; its causes and their shares: the attribution row",
            ),
            (
                "time_to_steady_velocity",
                0.125,
                "where the decay envelope of the BHA velocity's error crosses 2 % of the hoisting speed \
                 (docs/paper_fit.md); its causes and their shares: the attribution row",
            ),
            ("steady_hook_load", 0.01, "static equilibrium, buoyed weight plus drag, is exact in both"),
            (
                "oscillation_frequency",
                0.05,
                "spectral peak of the string's stretch after the ramp; the one-element model is above the \
                 continuum by the convergence row n = 1; the causes and their shares: the attribution row",
            ),
        ],
    ));
    rows.extend(convergence::rows(&s));
    rows.push(wave_delay(&s)?);
    rows.extend(attribution(
        &s,
        (&seed, &full),
        Fidelity::FULL,
        &[
            "bha_peak_accel",
            "time_to_steady_velocity",
            "oscillation_frequency",
        ],
    )?);
    Ok((rows, vec![seed, full]))
}

/// 000 Table 3, "Model Validation - Tripping Out Dynamics", row by row (`docs/validation.md`,
/// "Paper rows"): the printed values of the analytical model and of ADAMS where the paper prints
/// numbers, the agreement in its words and our reading of them.
pub const TABLE_3: [(&str, PaperValues, Comparison); 4] = [
    (
        "bha_peak_accel",
        PaperValues {
            model: Some(super::paper_fit::PAPER_PEAK),
            adams: Some(0.79),
            error: 0.076,
            agreement: "~7.6%",
            reading: "the printed relative error, (0.85 - 0.79)/0.79; our prototype against ADAMS's value",
        },
        Comparison::Paper,
    ),
    (
        "time_to_steady_velocity",
        PaperValues {
            model: Some(super::paper_fit::PAPER_STEADY),
            adams: Some(1.35),
            error: 0.125,
            agreement: "~12.5%",
            reading: "the printed relative error (0.15/1.2, relative to the model); our prototype against \
                      ADAMS's value",
        },
        Comparison::Paper,
    ),
    (
        "steady_hook_load",
        PaperValues {
            model: None,
            adams: None,
            error: 0.01,
            agreement: "<1%",
            reading: "statics (\"expected submerged weight\"): our prototype against our model at 1 %, a \
                      verification row",
        },
        Comparison::Verification,
    ),
    (
        "oscillation_frequency",
        PaperValues {
            model: None,
            adams: None,
            error: 0.05,
            agreement: "<5%",
            reading: "\"closely matches calculated freq.\": our prototype against our model at 5 %",
        },
        Comparison::Paper,
    ),
];

/// 000 Table 2, "Comparison of Theoretical vs. Simulated Transient Response (Drilling Start)":
/// the paper prints no numbers, only its agreement in words, read here as relative errors of our
/// prototype against our model (`docs/validation.md`, "Paper rows").
pub const TABLE_2: [(&str, PaperValues, Comparison); 4] = [
    (
        "bit_peak_accel",
        PaperValues {
            model: None,
            adams: None,
            error: 0.5,
            agreement: "Good (Trend)",
            reading: "both \"high\", ADAMS's \"smoothed by actuator dynamics\": the same order, read as \
                      within 50 %",
        },
        Comparison::Paper,
    ),
    (
        "decay_time_constant",
        PaperValues {
            model: None,
            adams: None,
            error: 0.15,
            agreement: "Good (Within 15%)",
            reading: "the printed 15 %",
        },
        Comparison::Paper,
    ),
    (
        "steady_rop",
        PaperValues {
            model: None,
            adams: None,
            error: 0.01,
            agreement: "Excellent",
            reading: "\"equal to top drive velocity\" in both: kinematics, read as Table 3's agreement of \
                      statics (< 1 %), a verification row",
        },
        Comparison::Verification,
    ),
    (
        "steady_bit_displacement",
        PaperValues {
            model: None,
            adams: None,
            error: 0.01,
            agreement: "Excellent",
            reading: "the static deflection in both: statics, read as Table 3's < 1 %, a verification row",
        },
        Comparison::Verification,
    ),
];

/// The rows of one of 000's tables (`table`) for our model's run `model` and our prototype's
/// `prototype` in the paper's configuration: a [`Row::paper`] per row, of the kind the table
/// gives it (a verification row where our reading makes it statics, else
/// [`Comparison::Paper`]). The remark sets our errors beside the paper's.
fn paper_rows(
    table: &[(&str, PaperValues, Comparison)],
    model: &RunOutput,
    prototype: &RunOutput,
    configuration: &str,
) -> Vec<Row> {
    let pct =
        |v: Option<f64>| v.map_or_else(|| "n/a".to_owned(), |v| format!("{:.1} %", 100.0 * v));
    let rel = |x: Option<f64>, reference: Option<f64>| {
        x.zip(reference).map(|(x, r)| (x - r).abs() / r.abs())
    };
    table
        .iter()
        .map(|(name, paper, comparison)| {
            let (m, p) = (value(model, name), value(prototype, name));
            let ours = match paper.adams {
                Some(_) => format!(
                    "our prototype to ADAMS {}, our model to the paper's model {} (fitted to it: reported, \
                     not passed), our model to our prototype {}",
                    pct(rel(p, paper.adams)),
                    pct(rel(m, paper.model)),
                    pct(rel(m, p)),
                ),
                None => format!("our model to our prototype {}", pct(rel(m, p))),
            };
            Row::paper(
                name,
                model.metric(name).map_or("", |m| m.unit),
                (m, p),
                *paper,
                *comparison,
                format!(
                    "000 prints \"{}\" ({}); {ours}; prototype: {configuration}",
                    paper.agreement, paper.reading
                ),
            )
        })
        .collect()
}

/// The paper's own tripping case (`docs/validation.md`, "The paper's tripping case"): the
/// parameters of `paper_tripping.toml` put the seed's 3-DOF model on Table 3's model column
/// (`super::paper_fit`); the prototype in 000's ADAMS configuration stands where ADAMS stands
/// ([`paper_case`]).
fn paper_tripping() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    paper_case(
        "paper_tripping.toml",
        &TABLE_3,
        &[
            "bha_peak_accel",
            "time_to_steady_velocity",
            "oscillation_frequency",
        ],
    )
}

/// 000 Table 2 (`docs/validation.md`, "The paper's drilling case"): the seed's SDOF (000 §2.3)
/// on `drilling_start.toml` against the prototype in 000's ADAMS configuration, the motors
/// lowering the top drive through the tooth contact while `F_wob` pushes the bit
/// ([`paper_case`]).
fn paper_drilling() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    paper_case(
        "drilling_start.toml",
        &TABLE_2,
        &["bit_peak_accel", "decay_time_constant"],
    )
}

/// A case of one of 000's tables: the seed's model on the scenario `file` against the
/// prototype in the ADAMS configuration ([`Fidelity::ADAMS`], n = 100), the table's rows
/// ([`paper_rows`]), and the [`attribution`] of our model-to-prototype difference on the
/// metrics `transient` that can miss their figures.
fn paper_case(
    file: &str,
    table: &[(&str, PaperValues, Comparison)],
    transient: &[&str],
) -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    let s = load(file)?;
    let duration = s.simulation.duration;
    let seed = analytical::run(&s, duration)?;
    let adams = prototype::run(
        &with_elements(&s, FULL_ELEMENTS, MassModel::Lumped),
        duration,
        Fidelity::ADAMS,
    )?;
    let mut rows = paper_rows(table, &seed, &adams, ADAMS_CONFIGURATION);
    rows.extend(attribution(
        &s,
        (&seed, &adams),
        Fidelity::ADAMS,
        transient,
    )?);
    Ok((rows, vec![seed, adams]))
}

/// What the prototype in 000's ADAMS configuration is, for the paper rows' remarks.
const ADAMS_CONFIGURATION: &str = "000's ADAMS configuration (rigid derrick and fixed rack, the top drive's mass, \
     pinions on the motors' lag and PI loop, n = 100 lumped string, tooth contact, buoyancy and drag)";

/// Wave check (`docs/validation.md`): after a sharp start of the top drive, the BHA feels it after
/// `L / c`. Arrival: the first time `|a_bha|` exceeds 10 % of its peak over the first `2 L/c`.
fn wave_delay(s: &Scenario) -> Result<Row, Error> {
    let mut sw = with_elements(s, WAVE_ELEMENTS, MassModel::Lumped);
    let c = StringProperties::of(&sw).wave_speed;
    let expected = sw.drillstring.length / c;
    let ramp = 0.02;
    sw.operation = Operation::Tripping {
        hoisting_speed: 0.5,
        ramp_time: ramp,
    };
    sw.simulation.output_rate = 2000.0;
    let out = prototype::run(&sw, 2.0 * expected, Fidelity::VERIFICATION)?;
    let t = &out.record.time;
    let a = out.record.get("bha_accel").unwrap_or(&[]);
    let peak = signal::peak_abs(a);
    let arrival = t
        .iter()
        .zip(a)
        .find(|(_, ai)| ai.abs() >= 0.1 * peak)
        .map(|(ti, _)| *ti);
    Ok(Row::new(
        "wave_arrival_time",
        "s",
        Some(expected),
        arrival,
        Some(0.05),
        Comparison::Verification,
        format!(
            "model: L/c with c = sqrt(EA/w) = {c:.0} m/s; prototype n = {WAVE_ELEMENTS}, {ramp} s start: \
             first |a_bha| >= 10 % of its peak"
        ),
    ))
}

/// Drilling start (000 §2.3), verification: the n = 10 lumped chain lowered at `v_top` with the
/// step `F_wob` on the bit against the prototype with the same physics (ideal drive, rigid
/// coupling, rigid derrick). The validation against 000 Table 2 is the `paper_drilling` case.
fn drilling() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    let s = with_elements(
        &load("drilling_start.toml")?,
        VERIFICATION_ELEMENTS,
        MassModel::Lumped,
    );
    let duration = s.simulation.duration;
    let a = analytical::run(&s, duration)?;
    let p = prototype::run(&s, duration, Fidelity::VERIFICATION)?;
    let tol = Some(VERIFICATION_TOLERANCE);
    let remark =
        "n = 10 lumped chain lowered at v_top with F_wob on the bit: same physics, two codes";
    let rows = compare(
        &a,
        &p,
        &DRILLING_METRICS.map(|n| (n, tol, remark)),
        Comparison::Verification,
    );
    Ok((rows, vec![a, p]))
}

/// The drilling metrics of 000 Table 2, in its order.
const DRILLING_METRICS: [&str; 4] = [
    "bit_peak_accel",
    "decay_time_constant",
    "steady_rop",
    "steady_bit_displacement",
];

/// `load_sharing_min` if the engaged pinions shared the load by mesh stiffness, from the gear's
/// geometry alone: pinion `k` (from 0) meshes at the phase `phi + k s` (in pitches; `s` the
/// spacing in pitches, `frac(s)` = 1/8 on the generated rig, `prototype::urdf_gen`), and a mesh
/// at phase `phi` (from a pair's entry) has `floor(eps) + 1` pairs in contact while
/// `frac(phi) < eps - floor(eps)`, else `floor(eps)` (`eps` the contact ratio, ISO 21771's
/// transverse contact ratio: a pair enters every base pitch and stays `eps` of them). One pair's
/// stiffness being the same at every phase (`contact_exponent = 1`), the share of pinion `k` is
/// `n_k / mean n`; the least over every phase, which the carriage's travel over many pitches
/// meets. The pairs change only where a phase crosses 0 or `eps - floor(eps)`, so the least is
/// found exactly at the midpoints between those breakpoints.
fn stiffness_split_min(contact_ratio: f64, spacing_pitches: f64, engaged: u32) -> f64 {
    let whole = contact_ratio.floor();
    let extra = contact_ratio - whole;
    let offsets: Vec<f64> = (0..engaged)
        .map(|k| (f64::from(k) * spacing_pitches).rem_euclid(1.0))
        .collect();
    let mut breaks: Vec<f64> = offsets
        .iter()
        .flat_map(|o| [(1.0 - o).rem_euclid(1.0), (extra - o).rem_euclid(1.0)])
        .collect();
    breaks.sort_by(f64::total_cmp);
    breaks.push(breaks[0] + 1.0);
    breaks
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .map(|phi| {
            let pairs: Vec<f64> = offsets
                .iter()
                .map(|o| whole + f64::from(u8::from((phi + o).rem_euclid(1.0) < extra)))
                .collect();
            let mean = pairs.iter().sum::<f64>() / pairs.len() as f64;
            pairs.iter().fold(f64::INFINITY, |m, n| m.min(n / mean))
        })
        .fold(f64::INFINITY, f64::min)
}

/// The gear subsystem's two integrators on the load reversal (`docs/gears.md`, "In the
/// prototype"): the rapier rig, the carriage and the pinions as rapier bodies on the joints of
/// the rig URDF (the prototype's), against the planar rig, the same equations in `(s, theta_k)`
/// integrated by hand (its reduced model). The same physics in two codes: verification rows at
/// 0.5 %.
fn gear_rig() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    let s = load("load_reversal.toml")?;
    let duration = s.simulation.duration;
    let rapier = prototype::run(&s, duration, Fidelity::SCENARIO)?;
    let mut p = prototype::scenario_run::params(&s, Fidelity::SCENARIO)?;
    p.settings.gear_rig = GearRig::Planar;
    let mut planar = prototype::scenario_run::run_params(&s, p, duration)?;
    planar.model = "prototype_planar_rig".to_owned();
    let tol = Some(VERIFICATION_TOLERANCE);
    let rows = compare(
        &planar,
        &rapier,
        &[
            (
                "mesh_force_pull_max",
                tol,
                "largest pull per engaged pinion: planar rig (reference) against the rapier rig",
            ),
            (
                "mesh_force_push_max",
                tol,
                "largest push-down per engaged pinion, on the coast flanks",
            ),
            (
                "transmission_error_rms",
                tol,
                "RMS of s - r theta of the driven pinions: the mesh deflection and the backlash crossings",
            ),
            (
                "carriage_travel",
                tol,
                "the carriage's largest excursion along the rack: the string's stretch under the reversal",
            ),
        ],
        Comparison::Verification,
    );
    Ok((rows, vec![planar, rapier]))
}

/// Load reversal (`docs/gears.md`, "Load reversal"): the quasi-static mesh force of force control
/// (`analytical::force_control`: the lagged command shared equally by the engaged pinions)
/// against the prototype with the scenario's tooth contact, flexible mast and motors.
fn load_reversal() -> Result<(Vec<Row>, Vec<RunOutput>), Error> {
    let s = load("load_reversal.toml")?;
    let duration = s.simulation.duration;
    let a = analytical::run(&s, duration)?;
    let p = prototype::run(&s, duration, Fidelity::SCENARIO)?;
    // 1 %: a pinion's own inertia takes J theta''/r of its mesh force (under 1e-3 here, the
    // carriage moves at most 0.2 m/s^2) and the lightly damped mesh mode rings at about 1e-3
    // of the load (`prototype::gear_drive` tests).
    let force_tol = Some(0.01);
    let mut rows = compare(
        &a,
        &p,
        &[
            (
                "mesh_force_pull_max",
                force_tol,
                "largest pull per engaged pinion: the holding force at t = 0, m_t g + the buoyed string, over N_e",
            ),
            (
                "mesh_force_push_max",
                force_tol,
                "largest push-down per engaged pinion, through the backlash onto the coast flanks",
            ),
            (
                "load_reversals",
                Some(0.0),
                "sign changes of the mean mesh force of the engaged pinions (outside 1 % of its peak): one per reversal",
            ),
        ],
        Comparison::Validation,
    );
    rows.push(Row::new(
        "flank_switches",
        "1",
        a.parameter("reversals"),
        value(&p, "flank_switches"),
        Some(0.0),
        Comparison::Validation,
        "loaded-flank changes of the busiest driven pinion against the reversals the command asks for",
    ));
    // Torque sharing, quasi-static: each pinion turns on its own motor, so at rest (`J theta''`
    // negligible) `r F_k = T_k`, and every engaged motor gets the same command: equal shares
    // whatever the mesh stiffness (`docs/validation.md`, "Sources of the tolerances").
    let torque_sharing = 1.0;
    rows.push(Row::new(
        "load_sharing_min",
        "1",
        Some(torque_sharing),
        value(&p, "load_sharing_min"),
        Some(LOAD_SHARE_TOLERANCE),
        Comparison::Validation,
        "smallest share of an engaged pinion over the mean share against torque sharing: each pinion on \
         its own motor, all commanded alike, and its balance r F_k = T_k - J theta_k'' gives equal shares \
         at rest, different ones only through the pinions' angular accelerations (2 %: \
         docs/validation.md); no run here removes those, the pinions' inertia being the mesh's",
    ));
    // The second formulation the row must tell apart: pinions tied in position (one shaft, or a
    // rigid carriage on position-driven pinions) share by mesh stiffness, `F_k / F = k_k / sum k`,
    // with `k_k` the tooth pairs in contact at the measured phases times one pair's stiffness.
    let contact_ratio = s.rig_gear().contact_ratio();
    let split = Some(stiffness_split_min(
        contact_ratio,
        SPACING_PITCHES,
        s.rig.engaged_motors,
    ));
    rows.push(Row::new(
        "load_sharing_min_stiffness_split",
        "1",
        split,
        value(&p, "load_sharing_min"),
        None,
        Comparison::Validation,
        format!(
            "the same share if the pinions shared by mesh stiffness, from the geometry alone (contact ratio \
             {contact_ratio:.3}, pinions {SPACING_PITCHES} pitches apart, the least over every mesh phase): the \
             split a position-tied set of pinions would have, which the prototype's torque-driven pinions \
             must not follow"
        ),
    ));
    Ok((rows, vec![a, p]))
}

// Attribution rows (`docs/validation.md`, "Attribution"): each explains one validation row. Its
// analytical side is the seed's model with the named causes added, its prototype side the
// full-fidelity prototype with the named causes removed; the remark gives each cause's share,
// the difference of the two runs that differ by it alone, signed and relative to the full
// prototype's value, so that the shares and the row's own error add up to the validation
// row's signed error.

/// A cause of a validation difference and the two runs that differ by it alone.
struct Cause<'a> {
    what: &'a str,
    from: &'a RunOutput,
    to: &'a RunOutput,
}

/// One attribution row per metric: `model` (the seed's model with the causes added) against
/// `prototype` (the full prototype with the causes removed), at [`ATTRIBUTION_TOLERANCE`]; the
/// remark sets each cause's share, `(from - to) / full`, beside the validation row's
/// `(seed - full) / full`.
fn attribution_rows(
    (seed, full): (&RunOutput, &RunOutput),
    (model, prototype): (&RunOutput, &RunOutput),
    causes: &[Cause],
    names: &[&str],
    sides: &str,
) -> Vec<Row> {
    let pct =
        |v: Option<f64>| v.map_or_else(|| "n/a".to_owned(), |v| format!("{:+.2} %", 100.0 * v));
    names
        .iter()
        .map(|name| {
            let share = |a: &RunOutput, b: &RunOutput| {
                Some((value(a, name)? - value(b, name)?) / value(full, name)?)
            };
            let shares: Vec<String> = causes
                .iter()
                .map(|c| format!("{} {}", c.what, pct(share(c.from, c.to))))
                .collect();
            Row::new(
                name,
                seed.metric(name).map_or("", |m| m.unit),
                value(model, name),
                value(prototype, name),
                Some(ATTRIBUTION_TOLERANCE),
                Comparison::Attribution,
                format!(
                    "the seed's model against the prototype, {} (seed minus prototype, over the prototype), splits \
                     into {}, and this row's error; {sides}",
                    pct(share(seed, full)),
                    shares.join(", "),
                ),
            )
        })
        .collect()
}

/// The attribution rows of `names` for the seed's model `seed` and the prototype at
/// `fidelity`, `full`, on the scenario's operation (tripping or the drilling start). They
/// differ by the string's discretisation, the motors' drive, the mesh's compliance, the tooth
/// geometry and, where the fidelity has it, the mast's compliance, each shown by two runs that
/// differ by it alone. Added to the analytical side: the n = 100 lumped string
/// ([`analytical::run`]), then the motors' lag and PI velocity loop on the top drive with the
/// pinions' reflected inertia ([`driven`]). Removed from the prototype: the flexible mast (the
/// mast fixed to the ground, tooth contact kept: the derrick's path through the mesh goes with
/// it), then the tooth geometry (tooth contact against a linear mesh spring of ISO 6336-1's mean
/// mesh stiffness `c_gamma B`, with the backlash: the pairs in contact no longer change as the
/// teeth pass), then the mesh's compliance (that spring against a rigid mesh, whose pinions turn
/// with the carriage and keep their inertia, `PrototypeParams::mimic_mode`).
fn attribution(
    s: &Scenario,
    (seed, full): (&RunOutput, &RunOutput),
    fidelity: Fidelity,
    names: &[&str],
) -> Result<Vec<Row>, Error> {
    let duration = s.simulation.duration;
    let s100 = with_elements(s, FULL_ELEMENTS, MassModel::Lumped);
    let chain = analytical::run(&s100, duration)?;
    let driven = driven::run(&s100, VelocityLoop::rack_motors(s), duration)?;
    let on_ground = Fidelity {
        flexible_derrick: false,
        ..fidelity
    };
    let grounded = if fidelity.flexible_derrick {
        Some(prototype::run(&s100, duration, on_ground)?)
    } else {
        None
    };
    let meshed = grounded.as_ref().unwrap_or(full);
    let coupled = |coupling: GearCoupling| {
        prototype::run(
            &s100,
            duration,
            Fidelity {
                coupling: Some(coupling),
                ..on_ground
            },
        )
    };
    let (spring, rigid) = (
        coupled(GearCoupling::MeshSpring)?,
        coupled(GearCoupling::Rigid)?,
    );
    let mut causes = vec![
        Cause {
            what: "the string's discretisation (the seed's model against n = 100 lumped)",
            from: seed,
            to: &chain,
        },
        Cause {
            what: "the motors' drive (lag and PI velocity loop, with the pinions' reflected inertia, from \
                   rest, against the prescribed top)",
            from: &chain,
            to: &driven,
        },
        Cause {
            what: "the mesh's compliance (a rigid mesh that keeps the pinions' inertia against a linear mesh \
                   spring of ISO 6336's c_gamma B with the backlash)",
            from: &rigid,
            to: &spring,
        },
        Cause {
            what: "the tooth geometry (that spring against tooth contact, whose pairs in contact change as \
                   the teeth pass)",
            from: &spring,
            to: meshed,
        },
    ];
    if let Some(grounded) = &grounded {
        causes.push(Cause {
            what: "the mast's compliance (the flexible mast against the mast fixed to the ground, with tooth contact)",
            from: grounded,
            to: full,
        });
    }
    Ok(attribution_rows(
        (seed, full),
        (&driven, &rigid),
        &causes,
        names,
        "analytical: the n = 100 lumped chain on the motors' drive; prototype: a rigid derrick and a rigid \
         mesh",
    ))
}
