//! Drilling with push-down (`assets/scenarios/drilling_push_down.toml`): the pinions push the top
//! drive down through the tooth contact, the rock resists `K_rock ROP` (000 "Discussion"), and the
//! string's top is in compression. Checked against the statics of the string, not against the
//! prototype's own output.

use std::path::Path;

use rackdrill::prototype::{self, Fidelity};
use rackdrill::results::signal::steady_value;
use rackdrill::scenario::{Operation, Scenario, StringProperties};

fn scenario() -> Scenario {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/drilling_push_down.toml"
    );
    Scenario::load(Path::new(path)).unwrap()
}

/// Steady drilling at the commanded rate `v` (down): every body moves down at `v` with no
/// acceleration, so the string below the first pipe element (nodes 1..n and the BHA) balances
/// `T_1 = W_below - K_rock v - c_below v`, `W_below` its buoyed weight (000 Table 1) and
/// `c_below v` the drag of the lowering (000 §2.2), which acts up; node 0 carries half an element
/// of pipe (lumped masses, `dl/2`). The carriage and node 0 (rigid top) then need the pinion force
/// `F_p = m_t g + W_0 - c_0 v + T_1` (up positive; node 0's drag acts up too): negative, a push.
///
/// Tolerance, from the one transient the steady window still holds. The ideal drive prescribes
/// the top's velocity exactly, so the rate is `v` and nothing else sets the forces but the slow
/// approach of the rock force to `K_rock v`: the bit's speed relaxes to the top's through the
/// string's spring `k_p = EA/L` against the rock's damper, a first-order mode of time constant
/// `tau = K_rock / k_p` = 15.3 s (the drag adds 4.7e3 to the 3.6e7 N s/m, the mesh's 1e10 N/m in
/// series with `k_p` a further 1e-4). Its force, at most the WOB at the start and decaying as
/// `e^(-t/tau)`, averages over the steady window `[t_0, t_1]` (the last 20 %, 160 to 200 s) to
/// `WOB tau/(t_1 - t_0) (e^(-t_0/tau) - e^(-t_1/tau))` = 6.1 N (1.0e-5 of the WOB), which bounds
/// both forces (the carriage and node 0 add no inertia at a prescribed constant velocity). It
/// makes both less negative than their steady values (the WOB not yet built up). In a 300 s
/// run, where the bound is 0.02 N, what is left is 0.5 N on `T_1` and 0.9 N on `F_p`: the
/// carriage's velocity ripple through the changing tooth pairs (1e-4 m/s) gives `m_t` times its
/// mean acceleration, under 0.2 N, the rest is not attributed.
#[test]
fn steady_top_force_is_buoyed_weight_minus_wob() {
    let s = scenario();
    let Operation::Drilling {
        top_drive_velocity: v,
        rock_resistance: k_rock,
        push_down_force,
        ..
    } = s.operation
    else {
        panic!("a drilling scenario")
    };
    assert_eq!(push_down_force, 0.0, "no force on the bit but the rock's");
    let p = StringProperties::of(&s);
    let g = s.simulation.gravity;
    let d = &s.drillstring;
    let n = d.elements as f64;
    let top = 1.0 / (2.0 * n); // node 0's share of the pipe
    let buoyed_pipe = p.pipe_mass * g - p.pipe_buoyancy;
    let w_below = buoyed_pipe * (1.0 - top) + d.bha_mass * g - p.bha_buoyancy;
    let c_below = p.pipe_drag * (1.0 - top) + p.bha_drag;
    let wob = k_rock * v;
    let t1 = w_below - wob - c_below * v;
    let f_p = s.rig.top_drive_mass * g + buoyed_pipe * top - p.pipe_drag * top * v + t1;
    assert!(wob > w_below + buoyed_pipe * top, "the string is too light");
    assert!(f_p < 0.0, "the pinions must push: {f_p}");

    let fidelity = Fidelity {
        coupling: None,
        ..Fidelity::VERIFICATION
    };
    let out = prototype::run(&s, s.simulation.duration, fidelity).unwrap();
    let tension = out
        .metric("pipe_top_tension_steady")
        .and_then(|m| m.value)
        .unwrap();
    let r = &out.record;
    let pinion = steady_value(&r.time, r.get("pinion_force").unwrap(), 0.2).unwrap();
    // The slow mode's mean over the steady window, its force at most the WOB at t = 0.
    let tau = k_rock / (d.elastic_modulus * p.area / d.length);
    let t_end = *r.time.last().unwrap();
    let (t0, t1_window) = (0.8 * t_end, t_end);
    let tol = wob * tau / (t1_window - t0) * ((-t0 / tau).exp() - (-t1_window / tau).exp());
    assert!(
        tol < 1e-4 * wob,
        "the window is past the transient: {tol} N"
    );
    assert!(tension < 0.0, "compression at the top: {tension}");
    assert!(
        (tension - t1).abs() <= tol,
        "T_1 {tension} against {t1}: {} N, bound {tol} N",
        tension - t1
    );
    assert!(
        (pinion - f_p).abs() <= tol,
        "F_p {pinion} against {f_p}: {} N, bound {tol} N",
        pinion - f_p
    );
    // Every engaged pinion pushes through its coast flanks all through the steady window.
    let from = 0.8 * r.time.last().unwrap();
    let mesh = r.get("mesh_force_per_pinion").unwrap();
    assert!(
        r.time.iter().zip(mesh).all(|(t, f)| *t < from || *f < 0.0),
        "a pinion pulls in the steady window"
    );
}
