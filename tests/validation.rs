//! The model-agreement suite (`docs/validation.md`): every validation case, each row with a tolerance must
//! pass, so `cargo test` fails when a change breaks agreement.

use rackdrill::scenario::Scenario;
use rackdrill::scenario::shipped as shipped_scenario;
use rackdrill::validation::{
    ATTRIBUTION_TOLERANCE, CASES, CaseReport, Comparison, convergence, run_case,
};

fn check(name: &str) -> CaseReport {
    let (case, _) = run_case(name).unwrap();
    assert!(!case.metrics.is_empty(), "{name}: no rows");
    for row in &case.metrics {
        assert_eq!(
            row.pass.is_some(),
            row.tolerance.is_some(),
            "{name}/{}: a row passes or fails exactly when it has a tolerance",
            row.name
        );
        assert!(
            row.pass != Some(false),
            "{name}/{}: {:?} vs {:?}, error {:?} > {:?}",
            row.name,
            row.analytical,
            row.prototype,
            row.rel_error,
            row.tolerance
        );
        if row.comparison == Comparison::Verification {
            // Verification rows are same-physics comparisons: 0.5 % (wave arrival: 5 %).
            assert!(
                row.tolerance.is_some_and(|t| t <= 0.05),
                "{name}/{}: verification rows carry a tolerance",
                row.name
            );
        }
    }
    case
}

/// Every validation row of a case that is more than 1 % from the prototype has an attribution
/// row of the same metric (`docs/validation.md`, "Attribution"): at the 1 % tolerance, passing
/// (its causes close the difference), and on a difference that needed them (the validation row
/// itself is outside 1 %, so the attribution row is not the validation row again).
fn attributed(case: &CaseReport, expected: &[&str]) {
    let find = |kind: Comparison, name: &str| {
        case.metrics
            .iter()
            .find(|r| r.comparison == kind && r.name == name)
    };
    let mut gaps: Vec<&str> = case
        .metrics
        .iter()
        .filter(|r| {
            r.comparison == Comparison::Validation
                && r.rel_error.is_some_and(|e| e > ATTRIBUTION_TOLERANCE)
        })
        .map(|r| r.name.as_str())
        .collect();
    gaps.sort_unstable();
    let mut want = expected.to_vec();
    want.sort_unstable();
    assert_eq!(gaps, want, "{}: the validation gaps above 1 %", case.case);
    for name in expected {
        let row = find(Comparison::Attribution, name)
            .unwrap_or_else(|| panic!("{}/{name}: no attribution row", case.case));
        assert_eq!(row.tolerance, Some(ATTRIBUTION_TOLERANCE));
        assert_eq!(
            row.pass,
            Some(true),
            "{}/{name}: {:?} vs {:?}, error {:?}",
            case.case,
            row.analytical,
            row.prototype,
            row.rel_error
        );
        assert!(
            !row.remark.is_empty() && row.remark.contains("splits into"),
            "{}/{name}: the remark names the causes",
            case.case
        );
    }
}

#[test]
fn derrick_agrees() {
    check("derrick");
}

#[test]
fn tripping_out_agrees() {
    let case = check("tripping_out");
    attributed(
        &case,
        &[
            "bha_peak_accel",
            "time_to_steady_velocity",
            "oscillation_frequency",
        ],
    );
}

/// 000 Table 3: the fitted parameters put the seed's 3-DOF model within 3 % of the paper's
/// model column on both rows (the bar `docs/validation.md`, "The paper's tripping case", sets
/// for the fit), and every row carries the paper's values.
#[test]
fn paper_tripping_puts_the_model_on_table_3() {
    let case = check("paper_tripping");
    attributed(&case, &["bha_peak_accel", "time_to_steady_velocity"]);
    let paper: Vec<_> = case
        .metrics
        .iter()
        .filter(|r| r.comparison == Comparison::Validation)
        .collect();
    assert_eq!(paper.len(), 2);
    for row in paper {
        let paper = row.paper.expect("paper values");
        let model = row.analytical.unwrap();
        let off = (model - paper.model).abs() / paper.model;
        assert!(
            off <= 0.03,
            "{}: model {model} against Table 3's {}",
            row.name,
            paper.model
        );
        assert!(row.pass.is_none(), "a validation row has no tolerance");
    }
}

/// What the paper's tripping fit did not fit (`docs/validation.md`, "The paper's tripping
/// case"): its premise and its optimality at the grid's resolution, not the closeness to Table 3
/// the fit minimised.
/// - The seed's 3-DOF model is linear from a static start, so the peak BHA acceleration is
///   proportional to the hoisting speed and the time to steady velocity (a 2 % band of that
///   speed) does not depend on it; the fit left the speed at 0.5 m/s on that ground. At 0.25 m/s
///   the peak halves to round-off (a few eps per step over the run's 1e4 steps and more: 1e-11;
///   measured 1.3e-14) and the time is the same sample.
/// - The shipped `L` = 565 m, `t_r` = 1.41 s is the refined grid's best cell: no neighbour one
///   step away (5 m, 0.01 s) has a smaller larger-of-the-two relative error (measured: 0.0064 at
///   the fit, 0.013 to 2.6 at the neighbours, the valley being narrow in `t_r`).
#[test]
fn paper_tripping_fit_is_linear_in_speed_and_a_grid_optimum() {
    let s = Scenario::load(&shipped_scenario("paper_tripping.toml")).unwrap();
    let with = |length: f64, ramp: f64, speed: f64| {
        let mut s = s.clone();
        s.drillstring.length = length;
        s.operation = rackdrill::scenario::Operation::Tripping {
            hoisting_speed: speed,
            ramp_time: ramp,
        };
        let out = rackdrill::analytical::run::run(&s, s.simulation.duration).unwrap();
        let m = |name: &str| out.metric(name).and_then(|m| m.value).unwrap();
        (m("bha_peak_accel"), m("time_to_steady_velocity"))
    };
    let (peak, steady) = with(565.0, 1.41, 0.5);
    let (half_peak, half_steady) = with(565.0, 1.41, 0.25);
    assert!(
        (2.0 * half_peak - peak).abs() <= 1e-11 * peak,
        "{half_peak} against {peak}"
    );
    assert_eq!(half_steady, steady);
    // 000 Table 3, model column.
    let off = |(a, t): (f64, f64)| ((a - 0.85).abs() / 0.85).max((t - 1.2).abs() / 1.2);
    let best = off((peak, steady));
    for dl in [-5.0, 0.0, 5.0] {
        for dt in [-0.01, 0.0, 0.01] {
            let o = off(with(565.0 + dl, 1.41 + dt, 0.5));
            assert!(
                o >= best,
                "L {dl:+} m, t_r {dt:+} s: {o} below the fit's {best}"
            );
        }
    }
}

#[test]
fn drilling_start_agrees() {
    let case = check("drilling_start");
    attributed(&case, &["bit_peak_accel", "decay_time_constant"]);
}

#[test]
fn convergence_is_second_order_and_within_the_rayleigh_ritz_bound_at_512() {
    // Linear elements: eigenvalue error O(h^2).
    let s = Scenario::load(&shipped_scenario("tripping_out.toml")).unwrap();
    let conv = convergence::rows(&s);
    assert!(conv.iter().all(|r| r.comparison == Comparison::Convergence));
    assert_eq!(conv.len(), 10, "n = 1 .. 512");
    // Consistent elements are Rayleigh-Ritz: the chain's frequency lies above the continuum's
    // (n = 1, 2, ..., 512) and, at n = 512, within the interpolation bound
    // `(kappa h)^2/24 P/(P + m_b sin^2 beta)` = 1.89e-7 (`convergence::error_bound`; by hand:
    // `(1.316/512)^2/24` = 2.75e-7 times the pipe's modal-mass share 0.687), the row's tolerance
    // with 1e-3 for the neglected `O((kappa h)^2)` terms (7e-6) and round-off.
    for r in &conv {
        assert!(
            r.analytical.unwrap() > r.prototype.unwrap(),
            "{}: {:?} not above the continuum {:?}",
            r.name,
            r.analytical,
            r.prototype
        );
    }
    let last = conv.last().unwrap();
    let bound = convergence::error_bound(&s, 512);
    assert!((bound - 1.89e-7).abs() < 0.01e-7, "{bound}");
    assert_eq!(last.tolerance, Some(convergence::BOUND_MARGIN * bound));
    assert!(
        last.rel_error.unwrap() <= convergence::BOUND_MARGIN * bound,
        "{:?} against the bound {bound}",
        last.rel_error
    );
    // Observed order between n = 64 and 128, far from round-off: 2 +- 0.05.
    let e = |i: usize| conv[i].rel_error.unwrap();
    let order = (e(6) / e(7)).log2();
    assert!((order - 2.0).abs() < 0.05, "{order}");
}

/// The load-sharing row tells torque sharing from stiffness sharing: the split by mesh stiffness
/// at the measured phases (one or two tooth pairs, contact ratio 1.77) is more than ten times
/// the row's 2 % tolerance from the measured shares, so a prototype whose pinions shared by
/// stiffness would fail the row.
#[test]
fn load_reversal_agrees() {
    let case = check("load_reversal");
    let row = |name: &str| case.metrics.iter().find(|r| r.name == name).unwrap();
    let torque = row("load_sharing_min");
    let split = row("load_sharing_min_stiffness_split");
    assert!(split.pass.is_none());
    assert!(
        split.rel_error.unwrap() > 10.0 * torque.tolerance.unwrap(),
        "stiffness split {:?} against the measured {:?}",
        split.analytical,
        split.prototype
    );
}

/// The 3D string's verification rows (closed forms, 0.1 % and 0.5 %), its validation rows
/// against the soft string (3 % and 5 % where no interval is buckled), and its torsion rows: the
/// stick-slip frequency against the coupled BHA model's on the vertical scenario within the
/// issue's 5 %, and the attribution row (the BHA model with the 3D string's differences against
/// the 3D string lumped to the BHA model's form) within the attribution tolerance.
#[test]
fn well_torque_drag_agrees() {
    let case = check("well_torque_drag");
    let torsion = |kind: Comparison| {
        case.metrics
            .iter()
            .find(|r| r.comparison == kind && r.name == "torsion_stick_slip_frequency")
            .unwrap_or_else(|| panic!("no {kind:?} torsion row"))
    };
    let validation = torsion(Comparison::Validation);
    assert_eq!(validation.tolerance, Some(0.05));
    assert_eq!(validation.pass, Some(true));
    // Its BHA side is the shipped scenario's own stick-slip frequency (docs/bha.md: 0.228 Hz).
    let sc = rackdrill::bha::BhaScenario::load(std::path::Path::new(
        "assets/scenarios/vertical_stick_slip.toml",
    ))
    .unwrap();
    let (_, bha) = rackdrill::bha::run_scenario(&sc).unwrap();
    assert_eq!(validation.analytical, bha.stick_slip_frequency);
    let attribution = torsion(Comparison::Attribution);
    assert_eq!(attribution.tolerance, Some(ATTRIBUTION_TOLERANCE));
    assert_eq!(attribution.pass, Some(true));
}

#[test]
fn every_case_is_listed() {
    assert_eq!(
        CASES,
        &[
            "derrick",
            "tripping_out",
            "paper_tripping",
            "drilling_start",
            "load_reversal",
            "gear_rig",
            "well_torque_drag"
        ]
    );
}
