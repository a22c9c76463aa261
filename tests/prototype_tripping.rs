//! The prototype against closed forms: static equilibrium in mud, steady tripping, motor
//! velocity control and saturation.

use rackdrill::prototype::lumped_chain::fundamental_mode;
use rackdrill::prototype::model::{
    Drive, MotorParams, MudParams, PrototypeModel, PrototypeParams, Start,
};
use rackdrill::prototype::state::PrototypeState;
use rackdrill::prototype::string::StringElements;
use rackdrill::scenario::{ForceProfile, Operation};

const G: f64 = 9.81;

/// n = 10 reference string with stiffness-proportional element damping giving the fundamental
/// mode a damping ratio `zeta_1 = c_e omega_1 / (2 k_e)` of 0.3 (C = (c_e/k_e) K), so the
/// transient is gone (e^{-zeta omega t} < 1e-6) after 25 s.
fn damped(operation: Option<Operation>, drive: Drive) -> PrototypeParams {
    let mut p = PrototypeParams::reference_tripping(10);
    let s = &p.string;
    let e = StringElements::of(s);
    let n = s.elements;
    let k = vec![e.element_stiffness; n];
    let mut m: Vec<f64> = (1..=n).map(|i| e.node_mass(i)).collect();
    m[n - 1] += s.bha_mass;
    let (omega1, _) = fundamental_mode(&k, &m);
    p.element_damping = 0.3 * 2.0 * e.element_stiffness / omega1;
    p.operation = operation;
    p.drive = drive;
    p
}

fn last(r: &rackdrill::results::Record, name: &str) -> f64 {
    *r.get(name).unwrap().last().unwrap()
}

/// Buoyancy factor of steel in the reference mud, 1 - rho_mud / rho_steel (000 Table 1).
fn buoyancy_factor() -> f64 {
    1.0 - MudParams::reference().density / 7850.0
}

/// At rest the hook carries the buoyed weight `(w L + m_b) g (1 - rho_mud/rho_steel)`, and the
/// BHA sits lower by `sum_i T_i / k_e`, `T_i` the buoyed weight below element i. Tolerance 1e-6:
/// the transient has decayed below that after 25 s.
#[test]
fn static_hook_load_and_stretch_in_mud() {
    let mut params = damped(None, Drive::Prescribed);
    // Released unstretched: the damped dynamics must find the equilibrium themselves.
    params.start = Start::Unstretched;
    let s = params.string.clone();
    let e = StringElements::of(&s);
    let model = PrototypeModel::new(params).unwrap();
    let r = PrototypeState::new(&model).run(&model, 25.0, 10.0).unwrap();
    let buoyed = (s.linear_mass * s.length + s.bha_mass) * G * buoyancy_factor();
    approx::assert_relative_eq!(last(&r, "hook_load"), buoyed, max_relative = 1e-6);
    let n = s.elements;
    let stretch: f64 = (1..=n)
        .map(|i| {
            let below: f64 = (i..=n).map(|j| e.node_mass(j)).sum::<f64>() + s.bha_mass;
            below * G * buoyancy_factor() / e.element_stiffness
        })
        .sum();
    approx::assert_relative_eq!(-last(&r, "bha_position"), stretch, max_relative = 1e-6);
}

/// The record starts where the run starts: a string released in static equilibrium
/// (`Start::StaticEquilibrium`, the default) carries the buoyed weight on the hook at t = 0, before any
/// step, and still at the first sample. Before, the first sample read 0 N. Tolerance 1e-6: the
/// equilibrium start is exact but for rounding.
#[test]
fn the_first_sample_carries_the_static_hook_load() {
    let params = damped(None, Drive::Prescribed);
    assert_eq!(params.start, Start::StaticEquilibrium);
    let s = params.string.clone();
    let model = PrototypeModel::new(params).unwrap();
    let r = PrototypeState::new(&model).run(&model, 0.1, 100.0).unwrap();
    let buoyed = (s.linear_mass * s.length + s.bha_mass) * G * buoyancy_factor();
    let hook = r.get("hook_load").unwrap();
    approx::assert_relative_eq!(hook[0], buoyed, max_relative = 1e-6);
    approx::assert_relative_eq!(hook[1], buoyed, max_relative = 1e-6);
}

/// Steady tripping at v: the hook adds the drag `(c' L + C_b) v` to the buoyed weight, the
/// whole string moves at v; the prescribed top drive follows the profile exactly.
#[test]
fn steady_tripping_hook_load_is_buoyed_weight_plus_drag() {
    let v = 0.5;
    let params = damped(
        Some(Operation::Tripping {
            hoisting_speed: v,
            ramp_time: 1.0,
        }),
        Drive::Prescribed,
    );
    let s = params.string.clone();
    let mud = params.mud.unwrap();
    let model = PrototypeModel::new(params).unwrap();
    let r = PrototypeState::new(&model).run(&model, 30.0, 10.0).unwrap();
    let buoyed = (s.linear_mass * s.length + s.bha_mass) * G * buoyancy_factor();
    let drag = (mud.pipe_drag_per_length * s.length + mud.bha_drag) * v;
    approx::assert_relative_eq!(last(&r, "hook_load"), buoyed + drag, max_relative = 1e-6);
    approx::assert_relative_eq!(last(&r, "bha_velocity"), v, max_relative = 1e-6);
    // Prescribed: the top drive is at X(t) = v (t - t_r/2) to round-off.
    approx::assert_relative_eq!(
        last(&r, "top_drive_position"),
        v * (30.0 - 0.5),
        max_relative = 1e-9
    );
}

/// All 8 motors engaged (maximum pull): the velocity loop reaches v_max and the motor torque
/// settles at the static share `(hook load + m_t g) r / N_e` (000 "Precise Force Control": the
/// pinion force is the load), without saturating: the peak demand is
/// `((1.0 MN + 0.39 MN) + 160 t x 0.785 m/s^2) r / 8 = 48 kN m < 60 kN m`. 1e-4: the loop's
/// steady error is zero (inverse dynamics on the measured forces), what remains is the decayed
/// transient. With 6 engaged the same peak is 64 kN m > 60: saturation is reported.
#[test]
fn motors_follow_the_tripping_profile() {
    let v = 0.5;
    for (engaged, saturates) in [(8, false), (6, true)] {
        let m = MotorParams {
            engaged,
            ..MotorParams::reference()
        };
        let params = damped(
            Some(Operation::Tripping {
                hoisting_speed: v,
                ramp_time: 1.0,
            }),
            Drive::Motors(m),
        );
        let rig = params.rig.clone();
        let model = PrototypeModel::new(params).unwrap();
        let mut p = PrototypeState::new(&model);
        let r = p.run(&model, 25.0, 10.0).unwrap();
        approx::assert_relative_eq!(last(&r, "top_drive_velocity"), v, max_relative = 1e-4);
        let expected = (last(&r, "hook_load") + rig.top_drive_mass * G) * rig.pitch_radius
            / f64::from(engaged);
        approx::assert_relative_eq!(last(&r, "motor_torque"), expected, max_relative = 1e-4);
        assert_eq!(p.saturated_time() > 0.0, saturates, "engaged {engaged}");
        let flagged = r.get("motor_saturated").unwrap().contains(&1.0);
        assert_eq!(flagged, saturates);
    }
}

/// Anti-windup: 6 motors saturate on the ramp (previous test), the velocity error meanwhile
/// reaching `e_s`. Held at the limit, the integral starts from what it had before the
/// saturation, and the critically damped error dynamics `q'' + K_v q' + K_i q = 0` (`q` the
/// integral, `K_i = K_v^2/4`) released with `q' = e_s` overshoot by at most `e^-2` = 13.5 % of
/// `e_s` (the extremum of `(1 - a t) e^{-a t}`, `a = K_v/2`). So the top drive may pass `v_max`
/// by no more than 13.5 % of the largest lag `e_s` while saturated, plus the string's ringing
/// on the carriage, which the 8-motor run (no saturation) bounds.
#[test]
fn the_integral_does_not_wind_up_at_the_torque_limit() {
    let v = 0.5;
    let overshoot = |engaged: u32| {
        let params = damped(
            Some(Operation::Tripping {
                hoisting_speed: v,
                ramp_time: 1.0,
            }),
            Drive::Motors(MotorParams {
                engaged,
                ..MotorParams::reference()
            }),
        );
        let model = PrototypeModel::new(params).unwrap();
        let mut p = PrototypeState::new(&model);
        let r = p.run(&model, 10.0, 1000.0).unwrap();
        let (t, vel) = (&r.time, r.get("top_drive_velocity").unwrap());
        let sat = r.get("motor_saturated").unwrap();
        let lag = t
            .iter()
            .zip(vel)
            .zip(sat)
            .filter(|&(_, s)| *s == 1.0)
            .map(|((&ti, &vi), _)| rackdrill::scenario::hoist_profile(v, 1.0, ti).1 - vi)
            .fold(0.0, f64::max);
        let peak = vel.iter().copied().fold(f64::MIN, f64::max);
        (peak - v, lag)
    };
    let (ringing, no_lag) = overshoot(8);
    assert_eq!(no_lag, 0.0, "8 motors do not saturate");
    let (over, lag) = overshoot(6);
    assert!(lag > 0.0);
    assert!(
        over <= (-2.0f64).exp() * lag + ringing.max(0.0),
        "overshoot {over} m/s, lag {lag} m/s, ringing {ringing} m/s"
    );
}

/// One motor cannot hold the string (needs ~350 kN m, has 60): the command saturates, the
/// torque never exceeds the limit, and the carriage drops onto its lower stop (the
/// `carriage_guide` limit, `settings.stop_clearance` below its start) and rests there: over the
/// last second its travel is the stop's to 1e-6 m, and the stop carries what the motor cannot,
/// `W - T_max / r` with `W = m_t g + F_hook(0)` the hanging load, within 1 % of `W` (the string
/// still rings on its damped mode after the drop).
#[test]
fn one_motor_saturates_and_the_carriage_lands_on_its_stop() {
    let m = MotorParams {
        engaged: 1,
        ..MotorParams::reference()
    };
    let params = damped(
        Some(Operation::Tripping {
            hoisting_speed: 0.5,
            ramp_time: 1.0,
        }),
        Drive::Motors(m),
    );
    let (m_t, g, r) = (
        params.rig.top_drive_mass,
        params.gravity,
        params.rig.pitch_radius,
    );
    let clearance = params.settings.stop_clearance;
    let model = PrototypeModel::new(params).unwrap();
    let mut p = PrototypeState::new(&model);
    let rec = p.run(&model, 8.0, 100.0).unwrap();
    assert!(p.saturated_time() > 0.0);
    let torque = rec.get("motor_torque").unwrap();
    assert!(
        torque
            .iter()
            .all(|t| t.abs() <= m.torque_max * (1.0 + 1e-12)),
        "torque beyond the limit"
    );
    let w = m_t * g + rec.get("hook_load").unwrap()[0];
    let late = |name: &str| -> Vec<f64> {
        rec.time
            .iter()
            .zip(rec.get(name).unwrap())
            .filter(|(t, _)| **t >= 7.0)
            .map(|(_, v)| *v)
            .collect()
    };
    for x in late("top_drive_position") {
        assert!((x + clearance).abs() < 1e-6, "travel {x} m off the stop");
    }
    let stop = late("carriage_stop_force");
    let mean = stop.iter().sum::<f64>() / stop.len() as f64;
    let expected = w - m.torque_max / r;
    assert!(
        (mean - expected).abs() < 0.01 * w,
        "stop force {mean} N, expected {expected} N"
    );
}

#[test]
fn bad_parameters_are_rejected() {
    let mut params = PrototypeParams::reference_tripping(10);
    params.drive = Drive::Motors(MotorParams {
        engaged: 9,
        ..MotorParams::reference()
    });
    let e = PrototypeModel::new(params).err().unwrap();
    assert!(e.to_string().contains("motors.engaged"), "{e}");
    let mut params = PrototypeParams::reference_tripping(10);
    params.string.pipe_id = 0.2;
    let e = PrototypeModel::new(params).err().unwrap();
    assert!(e.to_string().contains("drillstring.pipe_id"), "{e}");
}

/// Started in static equilibrium, the undamped string held still does not move: the computed
/// initial stretch balances gravity and buoyancy at every node (velocities stay at round-off).
#[test]
fn static_start_is_at_rest() {
    let mut params = PrototypeParams::reference_tripping(100);
    params.operation = None;
    params.drive = Drive::Prescribed;
    let model = PrototypeModel::new(params).unwrap();
    let r = PrototypeState::new(&model).run(&model, 2.0, 100.0).unwrap();
    let vmax = r
        .get("bha_velocity")
        .unwrap()
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    // A 1 mm/s disturbance would be the velocity of a 1e-4 relative stretch error; round-off is
    // ~1e-12.
    assert!(vmax < 1e-9, "max BHA speed {vmax} m/s");
}

/// Force control against viscous rock (000 "Discussion": `F_pinion - ROP K_rock - W_sub`):
/// in steady state the whole string moves at one velocity and the forces balance,
/// `F_p - (m_t g + W_b) - (c' L + C_b + K_rock) v = 0` (v < 0, downward), so
/// `v = (F_p - m_t g - W_b) / (c' L + C_b + K_rock)`. The force step excites the top drive on
/// the string spring (bottom held by the rock dashpot): omega ~ sqrt(k_p / (m_t + m_p/3)) =
/// 1.8 rad/s, zeta ~ 0.26, velocity amplitude ~ 75 v; after 40 s it has decayed by
/// e^{-18.7}, which leaves ~1e-6 of v: tolerance 1e-5.
#[test]
fn push_down_reaches_the_force_balance_rate_of_penetration() {
    let k_rock = 1e7;
    let mut params = damped(
        Some(Operation::ForceControl {
            pinion_force: ForceProfile::Constant { value: 0.0 },
            rock_resistance: k_rock,
        }),
        Drive::Motors(MotorParams {
            engaged: 8,
            ..MotorParams::reference()
        }),
    );
    let s = params.string.clone();
    let mud = params.mud.unwrap();
    let weight = params.rig.top_drive_mass * G
        + (s.linear_mass * s.length + s.bha_mass) * G * buoyancy_factor();
    let f_p = 0.8 * weight;
    params.operation = Some(Operation::ForceControl {
        pinion_force: ForceProfile::Constant { value: f_p },
        rock_resistance: k_rock,
    });
    let model = PrototypeModel::new(params).unwrap();
    let r = PrototypeState::new(&model).run(&model, 40.0, 10.0).unwrap();
    let v = (f_p - weight) / (mud.pipe_drag_per_length * s.length + mud.bha_drag + k_rock);
    approx::assert_relative_eq!(last(&r, "bha_velocity"), v, max_relative = 1e-5);
    approx::assert_relative_eq!(last(&r, "top_drive_velocity"), v, max_relative = 1e-5);
    approx::assert_relative_eq!(last(&r, "pinion_force"), f_p, max_relative = 1e-9);
}

/// With the rigid coupling the flexible mast does not move the carriage (`docs/prototype.md`,
/// "Rigid coupling on the motors"): the motors are force sources on pinions whose reflected
/// inertia rides on the carriage's own travel, and the velocity loop reads the carriage's own
/// velocity, so the rack's motion never enters the carriage's equation and the
/// string's motion is the same with the derrick rigid or flexible. `tripping_out.toml` at
/// n = 10 with the motors: the BHA's velocity agrees at every sample to 1e-9 m/s (round-off in
/// the accumulated positions; the derrick itself moves by millimetres), and the derrick does move.
#[test]
fn with_the_rigid_coupling_the_derrick_does_not_move_the_string() {
    use rackdrill::prototype::{self, Fidelity};
    use rackdrill::scenario::{GearCoupling, Scenario, shipped};
    let mut s = Scenario::load(&shipped("tripping_out.toml")).unwrap();
    s.drillstring.elements = 10;
    let run = |flexible_derrick: bool| {
        let f = Fidelity {
            flexible_derrick,
            motors: true,
            coupling: Some(GearCoupling::Rigid),
        };
        prototype::run(&s, 10.0, f).unwrap().record
    };
    let (rigid, spring) = (run(false), run(true));
    let deflection = spring.get("derrick_deflection").unwrap();
    let moved = deflection
        .iter()
        .fold(0.0f64, |a, d| a.max((d - deflection[0]).abs()));
    assert!(moved > 1e-4, "the derrick moves: {moved} m");
    let (a, b) = (
        rigid.get("bha_velocity").unwrap(),
        spring.get("bha_velocity").unwrap(),
    );
    let worst = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(worst < 1e-9, "BHA velocity differs by {worst} m/s");
}
