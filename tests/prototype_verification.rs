//! Code verification (`docs/prototype.md`, "Tests"; `docs/validation.md`): the prototype with n lumped elements and the
//! rigid rack and pinion against the analytical n-element chain with lumped masses, same
//! physics in two implementations (rapier symplectic Euler with force elements against RK4 on
//! the assembled tridiagonal system), on every tripping metric, for n = 1, 10 and 100.

use std::path::Path;

use rackdrill::analytical;
use rackdrill::prototype::{self, scenario_run::Fidelity};
use rackdrill::scenario::{MassModel, Scenario};

fn scenario(n: usize) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/tripping_out.toml");
    let mut s = Scenario::load(&path).unwrap();
    s.drillstring.elements = n;
    s.drillstring.mass_model = MassModel::Lumped;
    s
}

/// 0.5 % is the verification tolerance (`docs/validation.md`). The two integrators differ by their truncation errors:
/// symplectic Euler's phase error (omega h)^2/24 < 1e-6 on the fundamental at h <= 1 ms and
/// RK4's (omega h)^4/120 at a twentieth of the shortest period; the peak BHA acceleration also
/// samples the highest modes, which both resolve.
#[test]
fn prototype_matches_the_analytical_chain_on_tripping_metrics() {
    for n in [1, 10, 100] {
        let s = scenario(n);
        let duration = s.simulation.duration;
        let a = analytical::run::run(&s, duration).unwrap();
        let p = prototype::run(&s, duration, Fidelity::VERIFICATION).unwrap();
        for (name, ma) in &a.metrics {
            let mp = p
                .metric(name)
                .unwrap_or_else(|| panic!("prototype lacks {name}"));
            let (va, vp) = (ma.value.unwrap(), mp.value.unwrap());
            let rel = (vp - va).abs() / va.abs();
            println!(
                "n = {n:4} {name:26} analytical {va:14.6e} prototype {vp:14.6e} rel {rel:.2e}"
            );
            assert!(
                rel <= 5e-3,
                "n = {n}: {name}: analytical {va}, prototype {vp}, rel {rel}"
            );
        }
    }
}

/// The prototype's mast (`DerrickParams`: N = 4 lumped nodes on axial beam elements, assembled
/// from the URDF's mast links) against the closed forms of the chain it is and of the bar it
/// discretises. `tripping_out.toml` at n = 10 with the flexible derrick, the motors and the rigid
/// coupling, the carriage held (no operation), the string hanging in static equilibrium; the mast
/// released at rest from its unloaded position carries its weight and the pinion reaction, the
/// constant `F = m_t g + W_string` (buoyed):
/// - the top node oscillates about the static deflection `y_s = m_d g/(2 k_d) + F h/(L k_d)`,
///   `h` the height where the rack meets the mast at the carriage (the lumped chain's top
///   deflection under its lumped weights and the split load is the bar's exactly, 000 §2.1);
/// - at the lumped fixed-free chain's first mode, `2 N sqrt(k_d/m_d) sin(pi/4N) / 2 pi`;
/// - which is the exact bar's `(1/4) sqrt(k_d/m_d) ... = c / 4L` to within the discretisation
///   bound `1 - sin(x)/x`, `x = pi/4N` (0.64 %), plus the integration bound below.
///
/// Bounds: symplectic Euler's frequency error `(w h)^2/24` is 4.5e-4 at `h` = 1 ms (`w h` =
/// 0.104); the released shape also excites the chain's higher modes (the second at a ninth of the
/// first's amplitude at the top, the linear shape's `1/(2j - 1)^2`), which add no crossing but
/// shift one by up to `(1/9) / (2 pi f)` = 1.1 ms, so the first and last crossings bias the mean
/// period by up to 2.2 ms over the window: 3.6e-4 over 100 periods (a first run over 20 periods
/// measured +1.8e-3, this bias, and was lengthened). Together 1e-3 on the zero-crossing
/// frequency; the mean misses `y_s` by the unfinished part of a period, at most 2e-3.
#[test]
fn the_mast_vibrates_at_its_chains_first_mode() {
    use rackdrill::analytical::chain::ChainParams;
    use rackdrill::analytical::derrick::DerrickParams;
    use rackdrill::prototype::urdf_gen::MAST_LINKS;
    let s = scenario(10);
    let d = DerrickParams::of(&s.rig.derrick, s.simulation.gravity);
    let n = MAST_LINKS as f64;
    let rate = (d.stiffness / d.mass).sqrt();
    let x = std::f64::consts::PI / (4.0 * n);
    let chain = 2.0 * n * rate * x.sin() / std::f64::consts::TAU;
    let bar = rate / 4.0;
    let (record, freq) = prototype::scenario_run::mast_release(&s, 100.0).unwrap();
    let y = record.get("derrick_deflection").unwrap();
    let mean = -y.iter().sum::<f64>() / y.len() as f64;
    let load = s.rig.top_drive_mass * s.simulation.gravity + ChainParams::of(&s).buoyed_weight();
    // The load enters at the held carriage's pinion row (mid-rack plus half the row), where the
    // rack meets the mast: the bar's top deflects by `F h / (L k_d)` under it (and the lumped
    // chain's too, the load split between the element's nodes by its shape functions).
    let rig = prototype::scenario_run::params(&s, Fidelity::VERIFICATION)
        .unwrap()
        .rig;
    let height = rig.rack_length / 2.0 + f64::from(rig.pinions - 1) / 2.0 * rig.pinion_spacing;
    let y_s = d.static_deflection() + load * height / (rig.rack_length * d.stiffness);
    eprintln!("mean {mean} m against {y_s} m; frequency {freq} Hz, chain {chain} Hz, bar {bar} Hz");
    assert!(
        (mean - y_s).abs() <= 2e-3 * y_s,
        "mean deflection {mean} against {y_s}"
    );
    assert!(
        (freq - chain).abs() <= 1e-3 * chain,
        "frequency {freq} against the chain's {chain}"
    );
    let bound = 1.0 - x.sin() / x + 1e-3;
    assert!(
        (freq / bar - 1.0).abs() <= bound,
        "frequency {freq} against the bar's {bar}, bound {bound}"
    );
}
