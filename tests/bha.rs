//! Coupled BHA model (seed 001 §5.1, §5.3, §6, §7.1; docs/bha.md): independent checks of
//! equations, impacts, bit laws and the reference scenario's stick-slip behaviour.

use std::f64::consts::PI;
use std::path::Path;

use proptest::prelude::*;
use rackdrill::bha::bit_rock::DetournayLaw;
use rackdrill::bha::equations::{BhaModel, polar, state};
use rackdrill::bha::impact::{Coefficients, ImpactMode, mason_wang, velocity_jumps};
use rackdrill::bha::metrics::crossing_frequency;
use rackdrill::bha::sweep::{linspace, sweep, variant};
use rackdrill::bha::{BhaScenario, SimError, WallContact, run_scenario, simulate_from};
use rackdrill::integrate::{Dopri5, OdeSystem, OutputClock};

const REFERENCE: &str = "assets/scenarios/vertical_stick_slip.toml";

fn reference() -> BhaScenario {
    BhaScenario::load(Path::new(REFERENCE)).expect("reference scenario loads")
}

/// Small deterministic generator (64-bit LCG, Knuth's MMIX constants) for random states.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The model with every dissipation, the bit contact and the motor drive switched off.
fn conservative(sc: &BhaScenario) -> BhaModel {
    let mut m = BhaModel::new(sc).expect("model builds");
    m.torsional_damping = 0.0;
    m.hydro_damping = 0.0;
    m.table_damping = 0.0;
    m.axial_damping = 0.0;
    m.resistance = 0.0;
    m.control_voltage = 0.0;
    m.formation_stiffness = 0.0;
    m
}

#[test]
fn derived_accelerations_satisfy_the_printed_polar_equations_plus_the_erratum_term() {
    // Seed 5.1 printed equations (F_r = F_theta = 0 between impacts), with the erratum
    // `+ e_0 k r sin(phi - theta)` in the torsional one. The model integrates Cartesian
    // equations derived separately (equations.rs), so agreement is an independent check.
    let sc = reference();
    let m = BhaModel::new(&sc).unwrap();
    let mut rng = Lcg(7);
    let mut dydt = [0.0; state::DIM];
    let mut max_erratum = 0.0_f64;
    for _ in 0..1000 {
        let mut y = [0.0; state::DIM];
        y[state::X] = rng.range(-0.02, 0.02);
        y[state::Y] = rng.range(-0.02, 0.02);
        y[state::PHI] = rng.range(-10.0, 10.0);
        y[state::AXIAL] = rng.range(-1e-4, 3e-4);
        y[state::PHI_RT] = rng.range(-10.0, 10.0);
        y[state::VX] = rng.range(-1.0, 1.0);
        y[state::VY] = rng.range(-1.0, 1.0);
        y[state::OMEGA] = rng.range(-5.0, 30.0);
        m.rhs(0.0, &y, &mut dydt);
        let p = polar(&y);
        let (r, th, rd, thd) = (p.r, p.theta(), p.r_dot, p.theta_dot);
        // Polar accelerations from the Cartesian ones: e_r . a = r'' - r theta'^2,
        // e_theta . a = r theta'' + 2 r' theta'.
        let (ax, ay) = (dydt[state::VX], dydt[state::VY]);
        let radial = (y[state::X] * ax + y[state::Y] * ay) / r;
        let tangential = (y[state::X] * ay - y[state::Y] * ax) / r;
        let (w, wd) = (y[state::OMEGA], dydt[state::OMEGA]);
        let psi = y[state::PHI] - th;
        let loads = m.loads(&y);
        let k = loads.lateral_stiffness;
        let v = rd.hypot(r * thd);
        let (mm, e0, ch) = (m.mass, m.eccentricity, m.hydro_damping);
        let scale_f =
            mm * (w * w * e0 + wd.abs() * e0 + radial.abs() + tangential.abs()) + k.abs() * r + 1.0;
        let eq_r =
            mm * radial + k * r + ch * v * rd - mm * e0 * (w * w * psi.cos() + wd * psi.sin());
        let eq_t =
            mm * tangential + ch * v * r * thd - mm * e0 * (w * w * psi.sin() - wd * psi.cos());
        let erratum = e0 * k * r * psi.sin();
        let eq_phi = m.inertia * wd
            + m.torsional_stiffness * (y[state::PHI] - y[state::PHI_RT])
            + m.torsional_damping * w
            + ch * v * rd * e0 * psi.sin()
            - ch * v * r * thd * e0 * psi.cos()
            + erratum
            + loads.tob;
        let scale_t = m.inertia * wd.abs() + m.torsional_stiffness * 20.0 + loads.tob.abs() + 1.0;
        // Residuals are rounding only: 1e-12 of the largest term.
        assert!(eq_r.abs() < 1e-12 * scale_f, "r-equation residual {eq_r}");
        assert!(
            eq_t.abs() < 1e-12 * scale_f,
            "theta-equation residual {eq_t}"
        );
        assert!(
            eq_phi.abs() < 1e-12 * scale_t,
            "phi-equation residual {eq_phi}"
        );
        max_erratum = max_erratum.max(erratum.abs());
    }
    // The erratum term is not negligible: the printed torsional equation alone fails.
    assert!(max_erratum > 1.0, "erratum term up to {max_erratum} N m");
}

#[test]
fn undamped_unforced_energy_is_conserved_over_100_periods() {
    let sc = reference();
    let m = conservative(&sc);
    // Slowest mode: the two-inertia torsional mode, omega^2 = k_T (1/J + 1/J_top).
    let w_t = (m.torsional_stiffness * (1.0 / m.inertia + 1.0 / m.top_inertia)).sqrt();
    let t_end = 100.0 * 2.0 * PI / w_t;
    let mut y = [0.0; state::DIM];
    y[state::X] = 3e-3;
    y[state::Y] = -1e-3;
    y[state::PHI] = 2.0;
    y[state::AXIAL] = 1e-3;
    y[state::VX] = 0.02;
    y[state::VY] = 0.05;
    y[state::OMEGA] = 4.0;
    y[state::V_AXIAL] = 0.01;
    y[state::OMEGA_RT] = -1.0;
    y[state::CURRENT] = 50.0;
    let e0 = m.energy(&y);
    let solver = Dopri5 {
        rtol: 1e-11,
        atol: 1e-13,
        ..Dopri5::default()
    };
    let mut clock = OutputClock::new(0.0, 0.1);
    let mut worst = 0.0_f64;
    let mut r_max = 0.0_f64;
    solver
        .solve(&m, 0.0, &mut y, t_end, &[], &mut clock, |_, s| {
            worst = worst.max(((m.energy(s) - e0) / e0).abs());
            r_max = r_max.max(s[state::X].hypot(s[state::Y]));
        })
        .unwrap();
    // The collar must stay clear of the wall (no impacts in this test).
    assert!(r_max < m.clearance, "r_max = {r_max}");
    // docs/bha.md, discrepancy 1: 1e-6 relative over 100 periods with the adaptive integrator.
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
}

/// Bit-speed oscillation frequency (Hz) of `m` released from a twist `twist`.
fn ringing_frequency(sc: &BhaScenario, m: &BhaModel, twist: f64, duration: f64) -> f64 {
    let mut sim = sc.simulation.clone();
    sim.duration = duration;
    sim.output_rate = 1000.0;
    sim.rtol = 1e-10;
    sim.atol = 1e-12;
    let mut y = [0.0; state::DIM];
    y[state::PHI] = twist;
    let run = simulate_from(m, &WallContact::new(sc), &sim, &y).unwrap();
    let rec = &run.record;
    crossing_frequency(&rec.time, rec.get("bit_speed").unwrap(), 1e-3).unwrap()
}

#[test]
fn torsional_pendulum_rings_at_sqrt_kt_over_j() {
    let sc = reference();
    let mut m = conservative(&sc);
    m.eccentricity = 0.0; // decouples the lateral motion
    m.motor_constant = 0.0; // decouples the motor
    m.top_inertia = 1e15; // the table is fixed: a single torsional pendulum
    let expected = (m.torsional_stiffness / m.inertia).sqrt() / (2.0 * PI);
    let f = ringing_frequency(&sc, &m, 1.0, 100.0);
    // Crossings are located to one 1 ms sample at each end over ~96 s: 2e-5 relative.
    assert!((f - expected).abs() < 1e-4 * expected, "{f} vs {expected}");
    // Free table: the two-inertia mode omega^2 = k_T (1/J + 1/J_top).
    m.top_inertia = 1715.0;
    let expected =
        (m.torsional_stiffness * (1.0 / m.inertia + 1.0 / m.top_inertia)).sqrt() / (2.0 * PI);
    let f = ringing_frequency(&sc, &m, 1.0, 100.0);
    assert!((f - expected).abs() < 1e-4 * expected, "{f} vs {expected}");
}

/// Impulse-space integration of the planar impact (Routh's method, Stronge, *Impact
/// Mechanics*, ch. 5): advance the normal impulse in small increments, the tangential impulse
/// following Coulomb's law with sticking when friction can hold `S = 0`, until the normal
/// impulse reaches `(1 + e)` times its value at the end of compression (Poisson). An
/// algorithm independent of the closed forms of Wang & Mason.
fn routh(k: &Coefficients, s0: f64, c0: f64, mu: f64, e: f64, steps: usize) -> (f64, f64) {
    // Rough scale of the total normal impulse, to size the increments.
    let p_scale = -(1.0 + e) * c0 / k.b2.min(k.b1) * 4.0;
    let dp = p_scale / steps as f64;
    let (mut p_r, mut p_t) = (0.0_f64, 0.0_f64);
    let mut p_c: Option<f64> = None;
    let mut stuck = false;
    loop {
        let c = c0 + k.b2 * p_r - k.b3 * p_t;
        let s = s0 + k.b1 * p_t - k.b3 * p_r;
        if p_c.is_none() && c >= 0.0 {
            p_c = Some(p_r);
        }
        if let Some(pc) = p_c
            && p_r >= (1.0 + e) * pc
        {
            return (p_r, p_t);
        }
        let stick_ratio = k.b3 / k.b1;
        let dpt = if stuck || s.abs() < 1e-14 {
            if mu >= stick_ratio.abs() {
                stuck = true;
                stick_ratio * dp
            } else {
                // Cannot stick: slide in the direction friction cannot prevent.
                stuck = false;
                -(stick_ratio.signum()) * mu * dp
            }
        } else {
            let ds_slide = -(s.signum() * mu * k.b1 + k.b3) * dp;
            if (s + ds_slide).signum() != s.signum() {
                // S reaches zero inside the increment: stop sliding there.
                let frac = -s / ds_slide;
                p_r += frac * dp;
                p_t += -s.signum() * mu * frac * dp;
                stuck = true;
                continue;
            }
            -s.signum() * mu * dp
        };
        p_r += dp;
        p_t += dpt;
    }
}

#[test]
fn each_impact_mode_matches_impulse_space_integration() {
    let mut rng = Lcg(11);
    let mut seen = std::collections::HashSet::new();
    let mut cases = 0;
    while cases < 3000 {
        let mass = rng.range(100.0, 2000.0);
        let inertia = rng.range(10.0, 1000.0);
        let radius = rng.range(0.05, 0.15);
        let e0 = rng.range(0.0, 0.5) * radius;
        let psi = rng.range(-PI, PI);
        let mu = rng.range(0.0, 0.8);
        let e = rng.range(0.0, 1.0);
        let k = Coefficients::new(mass, inertia, radius, e0, psi);
        // Sliding speeds from zero to several times the normal speed cover all five modes.
        let c0 = -rng.range(0.01, 1.0);
        let s0 = rng.range(-3.0, 3.0) * c0.abs() * rng.next().powi(3);
        let Ok(imp) = mason_wang(&k, s0, c0, mu, e) else {
            continue;
        };
        cases += 1;
        seen.insert(format!("{:?}", imp.mode));
        let (pr, pt) = routh(&k, s0, c0, mu, e, 20000);
        // Increment dP = 4 P_scale / 2e4: errors O(dP) against P ~ P_scale, so 1e-3 relative.
        let tol = 1e-3 * pr.abs().max(imp.normal.abs());
        assert!(
            (imp.normal - pr).abs() < tol,
            "{:?}: P_r {} vs {pr}",
            imp.mode,
            imp.normal
        );
        assert!(
            (imp.tangential - pt).abs() < tol,
            "{:?}: P_theta {} vs {pt}",
            imp.mode,
            imp.tangential
        );
    }
    for m in [
        ImpactMode::Sliding,
        ImpactMode::CSticking,
        ImpactMode::RSticking,
        ImpactMode::CReversed,
        ImpactMode::RReversed,
    ] {
        assert!(
            seen.contains(&format!("{m:?}")),
            "mode {m:?} never exercised: {seen:?}"
        );
    }
}

#[test]
fn hand_computed_sliding_and_c_sticking_impulses() {
    // e_0 = 0 (psi irrelevant): B_1 = 1/M + R^2/J, B_2 = 1/M, B_3 = 0.
    // M = 2 kg, J = 0.5 kg m^2, R = 0.5 m: B_1 = 0.5 + 0.5 = 1, B_2 = 0.5.
    let k = Coefficients::new(2.0, 0.5, 0.5, 0.0, 0.3);
    // Sliding: C_0 = -1, S_0 = 2, mu = 0.2, e = 0.5: P_r = 1.5 * 1 / 0.5 = 3,
    // P_theta = -0.2 * 3 = -0.6; check S_end = 2 - 0.6 = 1.4 > 0, so it slides throughout.
    let imp = mason_wang(&k, 2.0, -1.0, 0.2, 0.5).unwrap();
    assert_eq!(imp.mode, ImpactMode::Sliding);
    assert!((imp.normal - 3.0).abs() < 1e-12 && (imp.tangential + 0.6).abs() < 1e-12);
    // C-sticking: S_0 = 0.1: sticks at P = 0.1 / (mu B_1) = 0.5 < P_c = 2, mu > |mu_s| = 0.
    // P_r = -(1 + e) (B_1 C_0)/(B_1 B_2) = 1.5 * 2 = 3, P_theta = -S_0 / B_1 = -0.1.
    let imp = mason_wang(&k, 0.1, -1.0, 0.2, 0.5).unwrap();
    assert_eq!(imp.mode, ImpactMode::CSticking);
    assert!((imp.normal - 3.0).abs() < 1e-12 && (imp.tangential + 0.1).abs() < 1e-12);
}

/// Kinetic energy of the lateral-torsional BHA, `v^T M v / 2`, for polar velocities.
fn kinetic(mass: f64, inertia: f64, e0: f64, psi: f64, rd: f64, rtd: f64, w: f64) -> f64 {
    // Mass-centre velocity in the (e_r, e_theta) frame: v_g + e_0 w (-sin psi, cos psi).
    let vr = rd - e0 * w * psi.sin();
    let vt = rtd + e0 * w * psi.cos();
    0.5 * mass * (vr * vr + vt * vt) + 0.5 * inertia * w * w
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]
    #[test]
    fn impacts_never_gain_kinetic_energy(
        mass in 10.0..5000.0f64, inertia in 1.0..2000.0f64, radius in 0.02..0.3f64,
        ecc in 0.0..0.9f64, psi in -PI..PI, mu in 0.0..1.0f64, e in 0.0..=1.0f64,
        rd in 1e-4..2.0f64, rtd in -5.0..5.0f64, w in -40.0..40.0f64,
    ) {
        let e0 = ecc * radius;
        let k = Coefficients::new(mass, inertia, radius, e0, psi);
        let s0 = rtd + radius * w;
        let imp = mason_wang(&k, s0, -rd, mu, e);
        prop_assume!(imp.is_ok());
        let imp = imp.unwrap();
        let (d_r, d_t, d_w) = velocity_jumps(mass, inertia, &k, e0 * psi.cos(), &imp);
        let before = kinetic(mass, inertia, e0, psi, rd, rtd, w);
        let after = kinetic(mass, inertia, e0, psi, rd + d_r, rtd + d_t, w + d_w);
        // Rounding of the energy sum: 1e-12 relative.
        prop_assert!(after <= before * (1.0 + 1e-12), "{:?}: {before} -> {after}", imp.mode);
        // The normal impulse pushes inwards and the collar ends up not approaching the wall.
        prop_assert!(imp.normal >= 0.0);
        prop_assert!(rd + d_r <= 1e-12 * rd.max(1.0));
    }
}

fn detournay() -> DetournayLaw {
    DetournayLaw::new(reference().bit.detournay.as_ref().unwrap())
}

#[test]
fn detournay_forces_are_continuous_at_the_critical_depth() {
    let law = detournay();
    let p = law.p_star();
    let (lo, hi) = (
        law.cutter_forces(p * (1.0 - 1e-12)),
        law.cutter_forces(p * (1.0 + 1e-12)),
    );
    // The jump is the slope times 2e-12 p*: below 1e-9 relative.
    assert!((lo.0 - hi.0).abs() < 1e-9 * hi.0, "f_n {lo:?} {hi:?}");
    assert!((lo.1 - hi.1).abs() < 1e-9 * hi.1, "f_w {lo:?} {hi:?}");
    // And the inverse WOB -> depth of cut round-trips in both regimes.
    for delta in [0.3 * p * 6.0, 3.0 * p * 6.0] {
        let (w, _) = law.bit_forces(delta);
        assert!((law.depth_of_cut(w) - delta).abs() < 1e-12 * delta);
    }
}

#[test]
fn detournay_cutting_ratio_and_es_relation() {
    let sc = reference();
    let p = sc.bit.detournay.as_ref().unwrap();
    let law = detournay();
    // Pure cutting (Detournay & Defourny 1992): TOB_c / WOB_c = a / (2 zeta).
    let (wc, tc) = law.cutting_forces(1e-3);
    assert!((tc / wc - p.bit_radius / (2.0 * p.zeta)).abs() < 1e-14);
    // Regime II, E-S diagram (seed 5.3 with T^f read as T): E = (1 - mu gamma zeta) eps + mu gamma S,
    // E = 2 T / (a^2 delta), S = W / (a delta).
    let delta = 4.0 * law.p_star() * f64::from(p.blades);
    let (w, t) = law.bit_forces(delta);
    let e_spec = 2.0 * t / (p.bit_radius.powi(2) * delta);
    let s_spec = w / (p.bit_radius * delta);
    let expected = (1.0 - p.mu * p.gamma * p.zeta) * p.epsilon + p.mu * p.gamma * s_spec;
    assert!(
        (e_spec - expected).abs() < 1e-12 * expected,
        "{e_spec} vs {expected}"
    );
}

/// Shorter runs for the stick-slip tests: 40 s with the first 15 s discarded keeps 5-6
/// stick-slip cycles at 0.23 Hz.
fn short(mut sc: BhaScenario) -> BhaScenario {
    sc.simulation.duration = 40.0;
    sc.simulation.transient = 15.0;
    sc
}

/// Stick-slip counts as present when the bit is stuck more than 1 % of the time: near the
/// boundary single cycles graze zero speed and the indicator would flicker.
const STICK_SLIP: f64 = 0.01;

fn stick_fraction_at(base: &BhaScenario, speed: f64) -> f64 {
    run_scenario(&variant(base, speed, base.axial.applied_wob))
        .unwrap()
        .1
        .stick_fraction
}

#[test]
fn reference_scenario_sticks_and_slips_at_a_field_frequency() {
    let (run, m) = run_scenario(&reference()).unwrap();
    println!("reference metrics: {m:?}; impacts {}", run.impacts.len());
    // Seed 7.1 and 8: stick-slip near 0.25 Hz, WOB about 100 kN, TOB of order 4 kN m.
    assert!(m.stick_fraction > 0.02, "{m:?}");
    let f = m.stick_slip_frequency.expect("stick-slip");
    assert!((0.1..0.5).contains(&f), "{f} Hz");
    // Independent estimate: the FFT peak of the bit speed (crate::results::signal). Over the 40 s
    // window the bin is 0.025 Hz; parabolic interpolation is good to a fraction of it.
    let rec = &run.record;
    let f_fft =
        rackdrill::results::signal::frequency_fft(&rec.time, rec.get("bit_speed").unwrap(), 20.0)
            .unwrap();
    assert!(
        (f - f_fft).abs() < 0.0125,
        "crossings {f} Hz vs FFT {f_fft} Hz"
    );
    assert!(m.bit_speed_max_ratio > 1.5, "{m:?}");
    // The mean WOB equals F_0 in the mean (the axial equation has no net drift): 2 %.
    assert!((m.mean_wob - 1e5).abs() < 2e3, "{m:?}");
    assert!((2e3..6e3).contains(&m.mean_tob), "{m:?}");
    assert!(m.mean_wob.is_finite() && m.impacts_per_second.is_finite());
}

#[test]
fn stick_slip_vanishes_at_higher_speed_and_bisection_lands_in_the_sweep_bracket() {
    let base = short(reference());
    // Coarse sweep (the map's speed axis at the reference WOB).
    let speeds = linspace(10.0, 40.0, 7);
    let points = sweep(&base, &speeds, &[base.axial.applied_wob], || {});
    let fractions: Vec<f64> = points
        .iter()
        .map(|p| p.outcome.as_ref().unwrap().stick_fraction)
        .collect();
    println!("sweep {speeds:?} -> {fractions:?}");
    let sticks: Vec<bool> = fractions.iter().map(|f| *f > STICK_SLIP).collect();
    assert!(sticks[0], "stick-slip at 10 rad/s: {sticks:?}");
    assert!(
        !sticks[sticks.len() - 1],
        "no stick-slip at 40 rad/s: {sticks:?}"
    );
    let last_stick = sticks.iter().rposition(|s| *s).unwrap();
    let (lo_s, hi_s) = (speeds[last_stick], speeds[last_stick + 1]);
    // Bisection between the ends of the sweep, on "does the bit stick".
    let (mut lo, mut hi) = (speeds[0], speeds[speeds.len() - 1]);
    for _ in 0..6 {
        let mid = 0.5 * (lo + hi);
        let f = stick_fraction_at(&base, mid);
        println!("bisection {mid} -> {f}");
        if f > STICK_SLIP { lo = mid } else { hi = mid }
    }
    let transition = 0.5 * (lo + hi);
    // Bisection over 30 rad/s with 6 halvings: +-0.25 rad/s; the sweep step is 5 rad/s.
    assert!(
        transition > lo_s - 0.5 && transition < hi_s + 0.5,
        "transition {transition} rad/s outside the sweep bracket [{lo_s}, {hi_s}]"
    );
}

#[test]
fn unstable_run_stops_with_time_and_state() {
    let sc = short(reference());
    let mut m = BhaModel::new(&sc).unwrap();
    m.torsional_damping = -1e7; // strongly negative damping: blow-up at 1.5e4 1/s
    m.eccentricity = 0.0; // keeps the collar on the axis: no wall contact
    let mut yy = m.initial_state(0.0);
    yy[state::OMEGA] = 1.0;
    let err = simulate_from(&m, &WallContact::new(&sc), &sc.simulation, &yy).unwrap_err();
    let msg = err.to_string();
    println!("{msg}");
    assert!(matches!(err, SimError::Unstable { .. }), "{msg}");
    assert!(msg.contains("t = ") && msg.contains("phi' = "), "{msg}");
}

#[test]
fn bad_scenario_names_file_key_and_reason() {
    let text = std::fs::read_to_string(REFERENCE).unwrap();
    let bad = text.replace("torsional_stiffness = 728.03", "torsional_stiffness = -1.0");
    let err = BhaScenario::parse(&bad, Path::new("bad.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("bad.toml")
            && err.contains("bha.torsional_stiffness")
            && err.contains("positive"),
        "{err}"
    );
    // A buckling F_0 is in range for the scenario and rejected by the model build.
    let bad = text.replace("applied_wob = 100000.0", "applied_wob = 2.0e6");
    let sc = BhaScenario::parse(&bad, Path::new("bad.toml")).unwrap();
    let err = BhaModel::new(&sc).unwrap_err();
    assert!(matches!(err, rackdrill::bha::BhaError::Input(_)), "{err}");
    let err = err.to_string();
    assert!(
        err.contains("bad.toml") && err.contains("axial.applied_wob") && err.contains("buckles"),
        "{err}"
    );
    let bad = text.replace("span = 8.55", "span = \"long\"");
    let err = BhaScenario::parse(&bad, Path::new("bad.toml"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("bha.span"), "{err}");
    let bad = text.replace("[bit.detournay]", "[bit.detournay]\nfoo = 1");
    let err = BhaScenario::parse(&bad, Path::new("bad.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("bit.detournay") && err.contains("foo"),
        "{err}"
    );
}

#[test]
fn bha_run_json_has_the_stick_slip_metrics() {
    let sc = reference();
    let v = rackdrill::bha::run(&sc, sc.simulation.duration)
        .unwrap()
        .to_json();
    assert_eq!(v["model"], "bha");
    assert_eq!(v["scenario"], "vertical_stick_slip");
    for name in [
        "stick_slip_frequency",
        "bit_speed_max_ratio",
        "stick_fraction",
        "mean_wob",
        "mean_tob",
        "bounce_fraction",
        "impacts_per_second",
    ] {
        let m = &v["metrics"][name];
        assert!(
            m["value"].as_f64().is_some_and(f64::is_finite),
            "{name}: {m}"
        );
        assert!(m["unit"].is_string(), "{name}");
    }
    assert_eq!(v["parameters"]["drive.top_speed"], 11.5);
}

#[test]
fn detournay_law_drills_steadily_with_the_mean_torque_of_its_mean_weight() {
    // Detournay's law is rate independent: no velocity weakening, so no stick-slip from
    // the bit, and in regime II the torque is affine in the weight, so mean TOB = TOB(mean WOB).
    let mut sc = short(reference());
    sc.bit.law = rackdrill::bha::params::BitLawKind::Detournay;
    let (run, m) = run_scenario(&sc).unwrap();
    println!("detournay metrics: {m:?}; impacts {}", run.impacts.len());
    let law = detournay();
    let expected = law.bit_forces(law.depth_of_cut(m.mean_wob)).1;
    assert_eq!(m.stick_fraction, 0.0, "{m:?}");
    // tanh(w / 0.05 rad/s) differs from 1 by < 1e-9 above 0.6 rad/s; 1e-3 covers that and
    // samples where the WOB dips into regime I.
    assert!(
        (m.mean_tob - expected).abs() < 1e-3 * expected,
        "{} vs {expected}",
        m.mean_tob
    );
}

#[test]
fn sweep_command_writes_a_stick_slip_map() {
    use rackdrill::cli::ModelArgs;
    use rackdrill::cli::sweep::{SweepArgs, run_sweep};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("map.csv");
    let args = SweepArgs {
        scenario: REFERENCE.into(),
        speeds: Some("10:40:2".into()),
        wobs: Some("100000:100000:1".into()),
        out: out.clone(),
        run: ModelArgs {
            duration: Some(35.0),
            ..Default::default()
        },
        ..Default::default()
    };
    assert_eq!(run_sweep(&args).unwrap(), 2);
    let csv = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(
        rows[0].starts_with("point,axial.applied_wob,drive.top_speed,stick_fraction [-]"),
        "{}",
        rows[0]
    );
    assert_eq!(rows.len(), 3);
    let stick = |row: &str| row.split(',').nth(3).unwrap().parse::<f64>().unwrap();
    // Same physics as the bisection test: sticks at 10 rad/s, not at 40 rad/s.
    assert!(
        stick(rows[1]) > STICK_SLIP && stick(rows[2]) == 0.0,
        "{csv}"
    );
    // Bad ranges are rejected with the flag named.
    let bad = SweepArgs {
        speeds: Some("10:5:3".into()),
        ..args.clone()
    };
    let err = run_sweep(&bad).unwrap_err();
    assert_eq!(err.exit_code(), 2);
    assert!(err.to_string().contains("--speeds"), "{err}");
    // A scenario whose [well] table sets the WOB cannot be swept over WOB.
    let well = SweepArgs {
        scenario: "assets/scenarios/horizontal_stick_slip.toml".into(),
        ..args
    };
    let err = run_sweep(&well).unwrap_err();
    assert_eq!(err.exit_code(), 2);
    assert!(err.to_string().contains("well.hook_load"), "{err}");
}

#[test]
fn hand_computed_restitution_and_reversed_modes() {
    // B_1 = B_2 = 1, B_3 = 1/2 (B_1 B_2 - B_3^2 = 3/4 > 0), |mu_s| = 1/2; C_0 = -1, e = 1/2.
    let k = Coefficients {
        b1: 1.0,
        b2: 1.0,
        b3: 0.5,
        a: 0.0,
        b: 0.0,
    };
    let close = |x: f64, y: f64| (x - y).abs() < 1e-12;
    // R-sticking, mu = 0.6: P_q = 1.1, P_d = 1.3 S_0 = 1.3 in (1.1, 1.65).
    // P_r = 1.5 / 1.3 = 15/13, P_theta = B_3 P_r - S_0 = 15/26 - 1 = -11/26.
    let imp = mason_wang(&k, 1.0, -1.0, 0.6, 0.5).unwrap();
    assert_eq!(imp.mode, ImpactMode::RSticking);
    assert!(
        close(imp.normal, 15.0 / 13.0) && close(imp.tangential, -11.0 / 26.0),
        "{imp:?}"
    );
    // C-reversed, mu = 0.2, S_0 = 0.1: P_q = 0.7, P_d = 0.11 < P_q.
    // P_r = (1.5/0.9)(1 - 0.02/0.7) = 34/21, P_theta = 0.2 (34/21 - 0.2/0.7) = 4/15.
    let imp = mason_wang(&k, 0.1, -1.0, 0.2, 0.5).unwrap();
    assert_eq!(imp.mode, ImpactMode::CReversed);
    assert!(
        close(imp.normal, 34.0 / 21.0) && close(imp.tangential, 4.0 / 15.0),
        "{imp:?}"
    );
    // R-reversed, mu = 0.2, S_0 = 0.8: P_d = 0.88 in (0.7, 1.05).
    // P_r = 1.5 / 1.1 = 15/11, P_theta = 0.2 (15/11 - 1.6/0.7) = -71/385.
    let imp = mason_wang(&k, 0.8, -1.0, 0.2, 0.5).unwrap();
    assert_eq!(imp.mode, ImpactMode::RReversed);
    assert!(
        close(imp.normal, 15.0 / 11.0) && close(imp.tangential, -71.0 / 385.0),
        "{imp:?}"
    );
}
