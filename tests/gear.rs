//! Gear subsystem (`docs/gears.md`): geometry, laws, and the acceptance tests in the rapier rig.

use std::f64::consts::PI;

use parry3d_f64::math::{Pose, Rotation, Vector};
use rackdrill::gear::coupling::step;
use rackdrill::gear::iso6336::{iso6336_stiffness, measured_mesh_stiffness, static_contact};
use rackdrill::gear::planar_rig::PlanarRig;
use rackdrill::gear::rig::{Carriage, RapierRig, RigSpec};
use rackdrill::gear::{
    BodyState, CacheLimits, Coupling, GearGeometry, GearMesh, ImpactLaw, MeshLoad, MeshSpring,
};
use rackdrill::results::metrics::gear::{contact_ratio_measured, flank_switches};
use rackdrill::results::signal::sign_changes;

/// Reference contact law: linear (e = 1) with the ISO 6336 single-pair stiffness of the reference
/// gear, c' B = 14.2 N/(mm um) x 200 mm (docs/gears.md), light damping.
fn law(stiffness: f64) -> ImpactLaw {
    ImpactLaw {
        stiffness,
        exponent: 1.0,
        max_damping: 2e5,
        damping_depth: 1e-5,
        friction: 0.0,
        friction_velocity: 0.01,
    }
}

fn tooth_mesh(g: GearGeometry, k: f64) -> GearMesh {
    GearMesh::new(g, Coupling::ToothContact(law(k))).unwrap()
}

#[test]
fn contact_ratio_of_the_reference_gear_matches_hand_computation() {
    // Hand computation (m = 25 mm, z = 20, alpha = 20 deg, h_a = 1): r = 0.25, r_b = 0.2349232,
    // r_a = 0.275; sqrt(r_a^2 - r_b^2) = 0.1429549, r sin(alpha) = 0.0855050,
    // h_a m / sin(alpha) = 0.0730951; p_b = 0.0738033; eps = 0.1305450 / 0.0738033 = 1.768824.
    let g = GearGeometry::reference();
    assert!(
        (g.contact_ratio() - 1.768824).abs() < 1e-5,
        "{}",
        g.contact_ratio()
    );
}

#[test]
fn cubic_step_matches_the_adams_definition() {
    // ADAMS STEP: h0 below x0, h1 above x1, the mean at the midpoint, zero slope at both ends.
    assert_eq!(step(-1.0, 0.0, 0.0, 2.0, 5.0), 0.0);
    assert_eq!(step(3.0, 0.0, 0.0, 2.0, 5.0), 5.0);
    assert!((step(1.0, 0.0, 0.0, 2.0, 5.0) - 2.5).abs() < 1e-12);
    let e = 1e-6;
    assert!((step(e, 0.0, 0.0, 2.0, 5.0) / e).abs() < 1e-4);
    // u = 1/4: 3u^2 - 2u^3 = 0.15625.
    assert!((step(0.5, 0.0, 0.0, 2.0, 5.0) - 5.0 * 0.15625).abs() < 1e-12);
}

#[test]
fn impact_law_has_no_damping_at_first_contact_and_never_pulls() {
    let l = law(1e9);
    // At first contact the damping coefficient is STEP(0) = 0: a fast approach gives no force.
    assert_eq!(l.normal_force(0.0, 10.0), 0.0);
    assert!((l.normal_force(1e-9, 0.0) - 1.0).abs() < 1e-9);
    // Fully damped beyond d_max: k d + c_max d'.
    assert!((l.normal_force(2e-5, 0.1) - (2e4 + 2e4)).abs() < 1e-6);
    // Fast separation would pull: clamped to zero (ADAMS max(0, ...)).
    assert_eq!(l.normal_force(2e-5, -1.0), 0.0);
}

#[test]
fn mesh_spring_has_a_dead_band_of_the_normal_backlash() {
    let s = MeshSpring {
        stiffness: 1e9,
        damping: 0.0,
    };
    let b = 1e-4;
    assert_eq!(s.normal_force(0.4e-4, 0.0, b), 0.0);
    assert_eq!(s.normal_force(-0.4e-4, 0.0, b), 0.0);
    assert!((s.normal_force(1e-4, 0.0, b) - 5e4).abs() < 1e-6);
    assert!((s.normal_force(-1e-4, 0.0, b) + 5e4).abs() < 1e-6);
}

#[test]
fn lewis_form_factor_of_the_generated_tooth_is_near_the_tabulated_value() {
    // Hand computation for the generated (fillet-free) reference tooth: psi = s/(2r) = 0.0780398,
    // beta_0 = psi + inv(20 deg) = 0.0929442; tip point (0.0085471, 0.2748671); the tip normal,
    // tangent to the base circle, crosses the centreline at y_L = 0.2700235; the parabola is
    // tightest at the root corner (r_f sin beta_0, r_f cos beta_0): K = 0.0078935, Y = 2K/(3m)
    // = 0.21049. The code takes the tip normal from the last facet: 0.5 %.
    let y = GearMesh::new(GearGeometry::reference(), Coupling::Rigid)
        .unwrap()
        .lewis_y;
    assert!((y - 0.21049).abs() < 0.005 * 0.21049, "Y = {y}");
    // Shigley's Table 14-2 gives 0.322 for 20 teeth with the generated root fillet, which widens
    // the critical section: the fillet-free tooth must come out weaker (docs/gears.md).
    assert!(y < 0.322);
}

/// Pinion gear frame in the mesh frame at travel s and angle theta.
fn pinion_frame(g: &GearGeometry, s: f64, theta: f64) -> Pose {
    Pose::from_parts(
        Vector::new(s, g.pitch_radius(), 0.0),
        Rotation::from_rotation_z(-theta),
    )
}

/// At constant speed on the fixed rack, the pinion pressed on its drive flank by a constant
/// approach `delta` beyond the backlash (kinematic sweep over five tooth periods, uniform in
/// roll): per sample, the pairs in contact and those in conjugate contact.
fn pair_counts_at_approach(delta: f64) -> Vec<(usize, usize)> {
    let g = GearGeometry::reference();
    let mesh = tooth_mesh(g, 2.8e9);
    let rack = BodyState::at_rest(Pose::IDENTITY);
    let approach = delta / g.pressure_angle.cos();
    let mut load = MeshLoad::default();
    let steps = 20_000;
    (0..steps)
        .map(|i| {
            let theta = 5.0 * 2.0 * PI / f64::from(g.teeth) * i as f64 / steps as f64;
            let s = g.pitch_radius() * theta - 0.5 * g.backlash - approach;
            let f = pinion_frame(&g, s, theta);
            mesh.evaluate(
                &Pose::IDENTITY,
                &rack,
                &f,
                &BodyState::at_rest(f),
                &mut load,
            );
            assert!(
                load.teeth.iter().all(|t| t.force.x > 0.0),
                "coast flank touched"
            );
            (load.pairs(), load.conjugate_pairs())
        })
        .collect()
}

#[test]
fn conjugate_two_pair_share_equals_contact_ratio_minus_one_at_every_load() {
    // The pairs on the path of contact (the line of action between the rack tip line and the
    // pinion tip circle) give the geometric contact ratio whatever the deflection: in the
    // sweep, eps - 1 = 0.7688 to 0.5 %. The budget: the 20 000 samples resolve each of the ten
    // contact starts and ends to 2.5e-4 of a period, and the 10 um line-of-action tolerance
    // misclassifies at most 30 um of corner roll per end, 4e-4 of a base pitch: together under
    // 0.2 %. The tip corners that the deflection presses into the flanks lengthen each contact
    // by O(sqrt(delta)) (a corner leaving a flank separates quadratically in the roll angle), so
    // the share of all pairs grows with the load (docs/gears.md, "Loads").
    let g = GearGeometry::reference();
    let expected = g.contact_ratio() - 1.0;
    let mut loaded_before = 0.0;
    for delta in [1e-7, 1e-6, 1e-5] {
        let counts = pair_counts_at_approach(delta);
        assert!(
            counts.iter().all(|&(n, c)| (1..=2).contains(&n) && c <= n),
            "lost contact or 3 pairs"
        );
        let share = |pick: fn(&(usize, usize)) -> usize| {
            let samples: Vec<(usize, f64)> = counts.iter().map(|p| (pick(p), 1.0)).collect();
            contact_ratio_measured(&samples).unwrap() - 1.0
        };
        let (conjugate, loaded) = (share(|p| p.1), share(|p| p.0));
        eprintln!(
            "delta {delta}: conjugate share {conjugate}, all pairs {loaded}, eps - 1 = {expected}"
        );
        assert!(
            (conjugate - expected).abs() < 5e-3 * expected,
            "conjugate share {conjugate} at {delta} m"
        );
        assert!(loaded > conjugate && loaded > loaded_before);
        loaded_before = loaded;
    }
}

#[test]
fn measured_mesh_stiffness_of_a_linear_law_is_k_in_single_and_2k_in_double_contact() {
    // With F = k d per pair and every pair's normal the rack flank normal, a pinion displacement
    // delta along the line of action penetrates each pair in contact by delta: the mesh
    // stiffness is k in single contact, 2 k in double, and its mean over a mesh cycle is
    // k (1 + (eps - 1)) = k eps. Reported beside the ISO 6336-1 estimate (docs/gears.md).
    let g = GearGeometry::reference();
    let k = 2.8e9;
    let mesh = tooth_mesh(g, k);
    // Light load, 1 kN (0.4 um deflection), where the contact is not yet lengthened by the
    // deflection (see the contact-ratio test); at the reference load of 240 kN the mean is higher
    // (reported in docs/gears.md).
    let (mean, min, max) = measured_mesh_stiffness(&mesh, 1e3, 200);
    let (loaded, _, _) = measured_mesh_stiffness(&mesh, 2.4e5, 50);
    let iso = iso6336_stiffness(&g);
    eprintln!(
        "mean {mean:.4e} min {min:.4e} max {max:.4e} loaded {loaded:.4e} N/m; ISO c'B {:.4e}, \
         c_gamma B {:.4e}",
        iso.single_total, iso.mesh_total
    );
    // Exact involute support: the single/double boundaries sampled at 200 points (0.5 % of the
    // cycle each) and the 0.6 % light-load lengthening: 1 %.
    assert!((min - k).abs() < 0.01 * k);
    assert!((max - 2.0 * k).abs() < 0.01 * 2.0 * k);
    assert!((mean - k * g.contact_ratio()).abs() < 0.01 * k * g.contact_ratio());
    // The mesh_spring law with k gives k exactly, by construction of the law: check the path.
    let spring = GearMesh::new(
        g,
        Coupling::MeshSpring(MeshSpring {
            stiffness: k,
            damping: 0.0,
        }),
    )
    .unwrap();
    let (ms, _, _) = measured_mesh_stiffness(&spring, 2.4e5, 10);
    assert!((ms - k).abs() < 1e-6 * k);
}

fn rig(mesh: GearMesh, pinions: usize, carriage: Carriage) -> RapierRig {
    RapierRig::new(RigSpec {
        mesh,
        pinions,
        spacing_pitches: 13.0,
        start_travel: 0.0,
        pinion_mass: 200.0,
        pinion_inertia: 6.25,
        pinion_damping: 0.0,
        pinion_friction: 0.0,
        carriage,
        substep: 1e-4,
    })
    .unwrap()
}

#[test]
fn quasi_static_tooth_force_balances_the_torque_along_the_line_of_action() {
    let g = GearGeometry::reference();
    let mut r = rig(tooth_mesh(g, 2.8e9), 1, Carriage::Held);
    let torque = 6e4;
    r.torques[0] = torque;
    for _ in 0..3000 {
        r.step().unwrap();
    }
    r.evaluate_meshes();
    let load = &r.loads[0];
    let f = load.force;
    let expected = torque / g.pitch_radius();
    let dir = f.y.atan2(f.x).to_degrees();
    eprintln!(
        "F = {f:?}, expected Fx {expected}, direction {dir} deg, pairs {}",
        load.pairs()
    );
    // Equilibrium: 1 % (the residual vibration after 0.3 s is far below it).
    assert!(
        (f.x - expected).abs() < 0.01 * expected,
        "{} vs {expected}",
        f.x
    );
    assert!((dir - 20.0).abs() < 0.5);
    for t in &load.teeth {
        let a = t.force.y.atan2(t.force.x).to_degrees();
        assert!((a - 20.0).abs() < 0.5, "tooth force at {a} deg");
    }
    // The static solution found independently of rapier (bisection on the fixed mesh) agrees.
    let (_, st) = static_contact(&r.spec.mesh, r.pinion_angle(0), expected);
    assert!((st.force.x - f.x).abs() < 0.01 * expected);
}

/// Pull up, push down, pull: a torque `T0 cos(2 pi f t)` on every pinion against a carriage on
/// a spring-damper to ground (the string), returns the flank series of pinion 0 and its mesh force.
fn reversal_run(mesh: GearMesh, pinions: usize) -> (Vec<i8>, Vec<f64>, Vec<Vec<i8>>) {
    let mut r = rig(mesh, pinions, Carriage::free(4000.0));
    let (t0, f, ks, cs) = (2e4, 2.0, 1e8, 2e5);
    let steps = 5000; // 0.5 s: one period, reversals at 0.125 s and 0.375 s
    let mut flank = Vec::new();
    let mut force = Vec::new();
    let mut all = vec![Vec::new(); pinions];
    for _ in 0..steps {
        let t = r.time;
        for tq in r.torques.iter_mut() {
            *tq = t0 * (2.0 * PI * f * t).cos();
        }
        r.carriage_force = -ks * r.carriage_travel() - cs * r.carriage_velocity();
        r.step().unwrap();
        flank.push(r.loads[0].flank());
        force.push(r.loads[0].tangential_force);
        for (k, l) in r.loads.iter().enumerate() {
            all[k].push(l.flank());
        }
    }
    (flank, force, all)
}

#[test]
fn load_reversal_switches_the_flank_and_the_force_sign_once_per_reversal() {
    let g = GearGeometry::reference();
    let spring = GearMesh::new(
        g,
        Coupling::MeshSpring(MeshSpring {
            stiffness: 2.8e9 * g.contact_ratio(),
            damping: 2e5,
        }),
    )
    .unwrap();
    for mesh in [spring, tooth_mesh(g, 2.8e9)] {
        let (flank, force, all) = reversal_run(mesh, 2);
        assert_eq!(flank_switches(&all), 2);
        assert_eq!(sign_changes(force.iter().copied()), 2);
        assert_eq!(sign_changes(flank.iter().map(|&s| f64::from(s))), 2);
    }
}

#[test]
fn exact_involute_support_contains_the_faceted_tooth() {
    use parry3d_f64::shape::SupportMap;
    // The polyhedron's vertices lie on the exact tooth, so its support is never larger; the gap
    // is at most the chordal error, largest at the tip arc, r_a (1 - cos(beta_a)) = 0.13 mm.
    let g = GearGeometry::reference();
    let exact = g.involute_tooth();
    let poly = g.pinion_tooth_shape().unwrap();
    let beta_a = g.tooth_half_angle_at(g.tip_radius());
    let sag = g.tip_radius() * (1.0 - beta_a.cos());
    for i in 0..3600 {
        let a = (i as f64 * 0.1).to_radians();
        let d = Vector::new(a.cos(), a.sin(), 0.3);
        let gap = exact.local_support_point(d).dot(d) - poly.local_support_point(d).dot(d);
        assert!(
            (-1e-12..=sag * 1.001).contains(&gap),
            "direction {a}: gap {gap}"
        );
    }
}

/// Largest |x(t) - x_rigid(t)| of the carriage driven from rest by a constant torque, where the
/// rigid rack and pinion gives `x = a t^2 / 2`, `a = (T/r) / (M + m_p + J/r^2)`, here in rapier's
/// symplectic Euler (`v_n = n a h`, `x_n = a h^2 n (n + 1) / 2`, exact for constant `a`), so that
/// its O(h) offset `a h t / 2` (93 um at 0.1 s) does not mask the mesh compliance.
fn deviation_from_rigid(mesh: GearMesh) -> f64 {
    let r = mesh.geometry.pitch_radius();
    let mut rig = rig(mesh, 1, Carriage::free(4000.0));
    let torque = 2e4;
    rig.torques[0] = torque;
    let a = torque / r / (4000.0 + 200.0 + 6.25 / (r * r));
    let mut worst: f64 = 0.0;
    let h = rig.spec.substep;
    for n in 1..=1000 {
        rig.step().unwrap();
        let x_rigid = a * h * h * (n * (n + 1)) as f64 / 2.0;
        worst = worst.max((rig.carriage_travel() - x_rigid).abs());
    }
    worst
}

#[test]
fn mesh_spring_and_tooth_contact_converge_to_rigid_as_stiffness_grows() {
    // Zero backlash, so that the rigid limit has no lost motion; 0.1 s covers about four tooth
    // periods. The deviation is the mesh deflection F/k and its transient, both O(1/k): a decade
    // in k must cut it by at least 3 (10 expected; the damping ratio changes with k).
    let g = GearGeometry {
        backlash: 0.0,
        ..GearGeometry::reference()
    };
    for make in [
        |k: f64, g: GearGeometry| GearMesh::new(g, Coupling::ToothContact(law(k))).unwrap(),
        |k: f64, g: GearGeometry| {
            GearMesh::new(
                g,
                Coupling::MeshSpring(MeshSpring {
                    stiffness: k * g.contact_ratio(),
                    damping: 2e5,
                }),
            )
            .unwrap()
        },
    ] {
        let e: Vec<f64> = [2.8e7, 2.8e8, 2.8e9]
            .iter()
            .map(|&k| deviation_from_rigid(make(k, g)))
            .collect();
        eprintln!("deviation from rigid: {e:?}");
        assert!(e[1] < e[0] / 3.0 && e[2] < e[1] / 3.0, "{e:?}");
    }
}

fn scenario_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/load_reversal.toml"
    ))
    .unwrap()
}

#[test]
fn load_reversal_scenario_loads_and_reverses_twice() {
    use rackdrill::scenario::{Operation, load_str};
    let s = load_str(&scenario_text(), std::path::Path::new("load_reversal.toml")).unwrap();
    let gear = s.gear.as_ref().unwrap();
    let mesh = GearMesh::new(gear.geometry(), gear.coupling()).unwrap();
    assert!((mesh.geometry.pitch_radius() - s.rig.pitch_radius).abs() < 1e-12);
    let Operation::ForceControl {
        pinion_force: f, ..
    } = s.operation
    else {
        panic!("load_reversal is force-controlled");
    };
    // It starts holding the hanging string: m_t g plus the buoyed weight of pipe and BHA,
    // computed here from the scenario's masses (1 N: the TOML gives whole newtons).
    let p = rackdrill::scenario::StringProperties::of(&s);
    let g = s.simulation.gravity;
    let hold = (s.rig.top_drive_mass + p.pipe_mass + s.drillstring.bha_mass) * g
        - p.pipe_buoyancy
        - p.bha_buoyancy;
    assert!((f.at(0.0) - hold).abs() < 1.0, "{} vs {hold}", f.at(0.0));
    let n = 12_500;
    let command = (0..=n).map(|i| f.at(s.simulation.duration * i as f64 / n as f64));
    assert_eq!(sign_changes(command), 2);
}

#[test]
fn bad_gear_input_names_the_key() {
    use rackdrill::input::InputError;
    use rackdrill::scenario::load_str;
    let cases = [
        ("module = 0.025", "module = 0.02", "gear.module"),
        (
            "pinion_teeth = 20",
            "pinion_teeth = 12",
            "gear.pinion_teeth",
        ),
        ("backlash = 0.0005", "backlash = -0.001", "gear.backlash"),
        (
            "dedendum_coeff = 1.25",
            "dedendum_coeff = 0.9",
            "gear.dedendum_coeff",
        ),
        ("friction = 0.0", "friction = 0.0\nfrction = 0.1", "gear"),
        (
            "coupling = \"tooth_contact\"",
            "coupling = \"gears\"",
            "gear.coupling",
        ),
    ];
    for (from, to, key) in cases {
        let text = scenario_text().replace(from, to);
        match load_str(&text, std::path::Path::new("x.toml")) {
            Err(InputError::Invalid { key: k, reason, .. }) => {
                assert!(k.starts_with(key), "{to}: key {k} ({reason})")
            }
            other => panic!("{to}: expected an error naming {key}, got {other:?}"),
        }
    }
}

#[test]
fn series_metrics_on_hand_made_series() {
    use rackdrill::results::metrics::gear::load_sharing_min;
    use rackdrill::results::signal::series_max;
    // Shares: sample 1 min 1 / mean 2 = 0.5, sample 2 equal (1.0); sample 3 below min_load.
    let f = vec![vec![1.0, 3.0], vec![2.0, 2.0], vec![0.0, 0.1]];
    assert_eq!(load_sharing_min(&f, 0.5), Some(0.5));
    assert_eq!(
        flank_switches(&[vec![1, 0, 0, -1, -1, 1], vec![1, 1, 1]]),
        2
    );
    let unit = |n: &[usize]| n.iter().map(|&n| (n, 1.0)).collect::<Vec<_>>();
    assert_eq!(contact_ratio_measured(&unit(&[0, 1, 2, 2, 1])), Some(1.5));
    // Weighted by roll: 3 m in one pair, 1 m in two.
    assert_eq!(
        contact_ratio_measured(&[(1, 3.0), (2, 1.0), (0, 5.0)]),
        Some(1.25)
    );
    assert_eq!(contact_ratio_measured(&[(0, 1.0)]), None);
    assert_eq!(series_max(&[1.0, f64::NAN, 3.0]), Some(3.0));
    assert_eq!(series_max(&[]), None);
}

#[test]
fn regularised_friction_opposes_sliding() {
    // At the regularisation speed the friction is mu F tanh(1), against the sliding velocity.
    let l = ImpactLaw {
        friction: 0.1,
        ..law(1e9)
    };
    let f = l.friction_force(1e4, Vector::new(0.0, 0.01, 0.0));
    assert!((f.y + 0.1 * 1e4 * 1f64.tanh()).abs() < 1e-9 && f.x == 0.0);
    assert_eq!(law(1e9).friction_force(1e4, Vector::X), Vector::ZERO);
}

#[test]
fn pinions_in_phase_share_the_load_equally() {
    // Two pinions 13 pitches apart mesh in phase, so by symmetry each carries half; the
    // load-sharing ratio is 1 up to the residual vibration (1 %).
    use rackdrill::results::metrics::gear::load_sharing_min;
    let g = GearGeometry::reference();
    let mut r = rig(tooth_mesh(g, 2.8e9), 2, Carriage::free(4000.0));
    r.torques = vec![2e4, 2e4];
    let mut forces = Vec::new();
    for i in 0..3000 {
        r.carriage_force = -1e8 * r.carriage_travel() - 2e5 * r.carriage_velocity();
        r.step().unwrap();
        if i >= 2000 {
            forces.push(
                r.loads
                    .iter()
                    .map(|l| l.tangential_force)
                    .collect::<Vec<_>>(),
            );
        }
    }
    let share = load_sharing_min(&forces, 1e3).unwrap();
    assert!(share > 0.99, "{share}");
}

/// The pair cache of `tooth_contact` (`docs/gears.md`, "Cost in the prototype") gives the loads of fresh parry queries:
/// from a loaded mesh (80 kN) at 400 phases of a mesh cycle, pure rolls up to the prototype's
/// refresh limit (0.5 mm) plus approach changes, through the corner-contact phases (asserted to
/// occur). Between queries the cache follows each pair in closed form (flank on flank, rack
/// corner in the involute, pinion tip on the rack flank: `GearMesh::evaluate_cached`), where
/// the fresh query near a corner runs parry's GJK/EPA to its tolerance: 1e-4 of the load
/// (measured 4.3 N, 1.5 nm of penetration).
#[test]
fn cached_tooth_pairs_load_like_fresh_queries() {
    let g = GearGeometry::reference();
    let mesh = tooth_mesh(g, 2.8e9);
    let rack = BodyState::at_rest(Pose::IDENTITY);
    let limits = CacheLimits {
        roll: 0.5e-3,
        approach: 0.1e-3,
    };
    let r = g.pitch_radius();
    let force = 8e4;
    let mut worst: f64 = 0.0;
    let mut corner_phases = 0;
    for i in 0..400 {
        let theta = 2.0 * PI / f64::from(g.teeth) * i as f64 / 400.0;
        let (s, _) = static_contact(&mesh, theta, force);
        let f0 = pinion_frame(&g, s, theta);
        let mut cached = MeshLoad::default();
        let at_rest = |f: Pose| BodyState::at_rest(f);
        mesh.evaluate_cached(
            &Pose::IDENTITY,
            &rack,
            &f0,
            &at_rest(f0),
            limits,
            &mut cached,
        );
        for (ds, approach) in [
            (1e-5, 0.0),
            (0.0, 1e-5),
            (2e-4, 0.0),
            (4.9e-4, 5e-6),
            (4.9e-4, -5e-6),
        ] {
            let (s1, t1) = (s + ds, theta + (ds + approach) / r);
            let f = pinion_frame(&g, s1, t1);
            let mut fresh = MeshLoad::default();
            mesh.evaluate(&Pose::IDENTITY, &rack, &f, &at_rest(f), &mut fresh);
            mesh.evaluate_cached(&Pose::IDENTITY, &rack, &f, &at_rest(f), limits, &mut cached);
            assert_eq!(cached.pairs(), fresh.pairs(), "theta {theta}, ds {ds}");
            // A contact at a corner: at the rack tip line or the pinion's tip circle (within
            // the 20 um of the midpoint convention).
            let centre = Vector::new(s1, r, 0.0);
            corner_phases += usize::from(fresh.teeth.iter().any(|t| {
                (t.point.y - g.addendum_coeff * g.module).abs() < 2e-5
                    || ((t.point - centre).length() - g.tip_radius()).abs() < 2e-5
            }));
            worst = worst.max((cached.tangential_force - fresh.tangential_force).abs());
        }
    }
    eprintln!("worst {worst} N; {corner_phases} of 2000 states touch at a corner");
    assert!(worst < 1e-4 * force, "{worst} N");
    // The corner phases were exercised (under 80 kN the contact runs past the tip corners).
    assert!(corner_phases > 100);
}

/// Two pinions of the reference gear (a 2.8e9 N/m tooth contact) 13 1/8 pitches apart on a free
/// 4 t carriage, at a 0.1 ms substep: the rig of the two cross-checks below.
fn two_pinion_spec() -> RigSpec {
    RigSpec {
        mesh: tooth_mesh(GearGeometry::reference(), 2.8e9),
        pinions: 2,
        spacing_pitches: 13.125,
        start_travel: 0.0,
        pinion_mass: 200.0,
        pinion_inertia: 6.25,
        pinion_damping: 0.0,
        pinion_friction: 0.0,
        carriage: Carriage::free(4000.0),
        substep: 1e-4,
    }
}

/// The hand-integrated gear subsystem (`PlanarRig`, the prototype's) against the rapier
/// multibody rig: two pinions on a free carriage driven from rest by a constant torque through
/// the backlash into contact and on for 0.1 s (four tooth periods, with the impacts of taking
/// up the backlash). Both are symplectic Euler on the same mesh law at the same coordinates and
/// differ by the order of the floating-point operations (rapier's mass matrix, its Jacobians and
/// its joint coordinates against the diagonal matrix and the closed-form lever arms), which the
/// impacts amplify: final travel and velocity within 1e-6 (measured 3.4e-8 and 4.1e-8). Stepped
/// through rapier's pipeline, the rapier rig was 2.3e-5 and 1.0e-3 off: the pipeline leaves its
/// bodies the velocity of the step's start, and rapier gives every angular multibody freedom a
/// damping of 0.1 N m s/rad (`gear::rig`).
/// The pair cache against fresh queries on the same run: 1e-8 m (measured 5.6e-9) and 1e-3 of
/// the peak force (measured 1.5e-4: the re-queried corner phases carry EPA's tolerance).
#[test]
fn planar_rig_reproduces_the_rapier_rig() {
    let g = GearGeometry::reference();
    let spec = two_pinion_spec();
    let limits = CacheLimits {
        roll: 0.5e-3,
        approach: 0.1e-3,
    };
    let mut rapier = RapierRig::new(spec.clone()).unwrap();
    let planar_rig = PlanarRig::new(spec.clone(), None);
    let cached_rig = PlanarRig::new(spec, Some(limits));
    let mut planar = planar_rig.initial_state(&[0.0, 0.0]).unwrap();
    let mut cached = cached_rig.initial_state(&[0.0, 0.0]).unwrap();
    let torque = 2e4;
    rapier.torques.fill(torque);
    planar.torques.fill(torque);
    cached.torques.fill(torque);
    let (mut dx, mut df, mut peak): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for _ in 0..1000 {
        rapier.step().unwrap();
        planar_rig.step(&mut planar).unwrap();
        cached_rig.step(&mut cached).unwrap();
        dx = dx.max((cached.carriage_travel() - planar.carriage_travel()).abs());
        for (a, b) in cached.loads.iter().zip(&planar.loads) {
            df = df.max((a.tangential_force - b.tangential_force).abs());
            peak = peak.max(b.tangential_force.abs());
        }
    }
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let (ex, ev) = (
        rel(planar.carriage_travel(), rapier.carriage_travel()),
        rel(planar.carriage_velocity(), rapier.carriage_velocity()),
    );
    eprintln!(
        "against rapier: travel {ex:.2e}, velocity {ev:.2e}; cache: {dx} m, {df} N of {peak} N"
    );
    assert!(peak > torque / g.pitch_radius());
    assert!(ex < 1e-6 && ev < 1e-6, "{ex} {ev}");
    assert!(dx < 1e-8, "{dx} m");
    assert!(df < 1e-3 * peak, "{df} N");
}

/// The rapier rig's readout of its joint coordinates (`gear::rig`, module doc: body `i` has moved
/// by `J_i q`) against rapier's forward kinematics of the same coordinates: after 0.1 s of the rig
/// of `planar_rig_reproduces_the_rapier_rig` driven by the same torque, its pinions started
/// turned off their centred alignment, the pinions' poses and velocities that
/// `RapierRig::sync_bodies` puts into the bodies give the same mesh kinematics, and the mesh
/// evaluated at those poses (`GearMesh::evaluate`, parry's queries on the posed teeth) the same
/// loads as at the coordinates. Both sides are the same quantities computed two ways (pose
/// composition against a dot product), so they agree to rounding: 1e-12 m and rad, 1e-12 of the
/// rates, 1e-9 of the force (a 1e-15 m pose difference times the 2.8e9 N/m contact stiffness is
/// 3e-6 N of about 1e5 N). A wrong offset, sign or joint frame in the readout is 1e-4 or more.
#[test]
fn joint_coordinates_put_the_pinions_where_rapier_forward_kinematics_does() {
    let mut rig = RapierRig::with_angles(two_pinion_spec(), &[1e-3, -2e-3]).unwrap();
    rig.torques.fill(2e4);
    for _ in 0..1000 {
        rig.step().unwrap();
    }
    rig.sync_bodies();
    rig.evaluate_meshes();
    let rack = BodyState::at_rest(Pose::IDENTITY);
    let mesh = &rig.spec.mesh;
    for k in 0..2 {
        let body = rig.pinion_body(k);
        let posed = mesh.kinematics(&Pose::IDENTITY, &rack, &body.pose, &body);
        let x = rig.carriage_travel() + rig.spec.pinion_offset(k);
        let read = mesh.kinematics_at(
            x,
            rig.pinion_angle(k),
            rig.carriage_velocity(),
            rig.pinion_rate(k),
        );
        eprintln!("pinion {k}: posed {posed:?}, read {read:?}");
        assert!((posed.travel - read.travel).abs() < 1e-12);
        assert!((posed.angle - read.angle).abs() < 1e-12);
        assert!(
            (posed.approach_rate - read.approach_rate).abs()
                < 1e-12 * read.approach_rate.abs().max(1e-3)
        );
        assert!(
            (body.linvel.x - rig.carriage_velocity()).abs() < 1e-12 * rig.carriage_velocity().abs()
        );
        assert!((-body.angvel.z - rig.pinion_rate(k)).abs() < 1e-12 * rig.pinion_rate(k).abs());
        let mut at_pose = MeshLoad::default();
        mesh.evaluate(&Pose::IDENTITY, &rack, &body.pose, &body, &mut at_pose);
        let f = rig.loads[k].tangential_force;
        eprintln!(
            "pinion {k}: {} N at the pose, {f} N at the coordinates",
            at_pose.tangential_force
        );
        assert!(f.abs() > 1e3, "pinion {k} is not loaded: {f} N");
        assert!((at_pose.tangential_force - f).abs() < 1e-9 * f.abs());
    }
}

#[test]
fn most_loaded_pairs_come_largest_first() {
    use rackdrill::gear::ToothLoad;
    let tooth = |f: f64| ToothLoad {
        pinion_tooth: 0,
        rack_tooth: 0,
        normal_force: f,
        force: Vector::ZERO,
        point: Vector::ZERO,
        penetration: 0.0,
        conjugate: true,
    };
    let mut load = MeshLoad::default();
    assert_eq!(load.most_loaded::<2>(), [None, None]);
    load.teeth.push(tooth(5.0));
    assert_eq!(
        load.most_loaded::<2>().map(|t| t.map(|t| t.normal_force)),
        [Some(5.0), None]
    );
    load.teeth.extend([tooth(9.0), tooth(7.0), tooth(1.0)]);
    assert_eq!(
        load.most_loaded::<2>().map(|t| t.map(|t| t.normal_force)),
        [Some(9.0), Some(7.0)]
    );
}

/// The hobbed root fillet built numerically: the basic rack's fillet circle (radius
/// `rho_fP = c/(1 - sin a)`, centre `(h_f m - rho_fP)` below the reference line and
/// `pi m/4 + (h_f m - rho_fP) tan a + rho_fP / cos a` from the tooth's centreline) rolls with the
/// rack on the pitch circle; the fillet is the envelope of the circle, the point `C + rho n` with
/// `n` normal to the centre's path `C(phi)` (the pinion's frame, tooth centreline along +y). The
/// 30 degree tangent of ISO 6336-3 is found on it by bisection, and its chord, height and
/// radius of curvature (three-point circle) must match the closed forms of
/// `iso6336_root_factors`: a second formulation of the same geometry. Tolerances: 1e-9
/// relative on the chord and height (the bisection and the 1e-7 central differences of the
/// path), 1e-5 on the curvature radius (a three-point circle over 1e-4 rad of roll).
#[test]
fn iso6336_critical_section_matches_the_hobbed_fillet() {
    use rackdrill::gear::tooth_root::{iso6336_root_factors, rack_fillet_radius};
    let g = GearGeometry::reference();
    let f = iso6336_root_factors(&g);
    let (m, a) = (g.module, g.pressure_angle);
    let r = g.pitch_radius();
    let rho = rack_fillet_radius(&g);
    let depth = g.dedendum_coeff * m - rho;
    let uc = 0.25 * PI * m + depth * a.tan() + rho / a.cos();
    let yc = r - depth;
    let centre = |p: f64| {
        let (s, c) = (-p).sin_cos();
        let u = uc - r * p;
        (c * u - s * yc, s * u + c * yc)
    };
    let envelope = |p: f64| {
        let h = 1e-7;
        let (c0, c1, cm) = (centre(p), centre(p + h), centre(p - h));
        let d = (c1.0 - cm.0, c1.1 - cm.1);
        let n = d.0.hypot(d.1);
        let mut nu = (-d.1 / n, d.0 / n);
        if nu.0 * c0.0 + nu.1 * c0.1 > 0.0 {
            nu = (-nu.0, -nu.1);
        }
        (c0.0 + rho * nu.0, c0.1 + rho * nu.1)
    };
    // The deepest point, on the root circle, at phi0 = u_c / r.
    let p0 = uc / r;
    let root = envelope(p0);
    assert!((root.0.hypot(root.1) - (r - g.dedendum_coeff * m)).abs() < 1e-9);
    // Angle of the fillet's tangent to the tooth centreline, 81 deg at the root, falling as the
    // fillet rises to the flank.
    let tangent = |p: f64| {
        let (e1, e0) = (envelope(p + 1e-6), envelope(p - 1e-6));
        (e1.0 - e0.0).abs().atan2((e1.1 - e0.1).abs())
    };
    let (mut lo, mut hi) = (p0, p0 + 0.1);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if tangent(mid) > PI / 6.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    let point = envelope(p);
    let chord = 2.0 * point.0;
    assert!(
        (chord - f.chord).abs() < 1e-9 * f.chord,
        "{chord} vs {}",
        f.chord
    );
    assert!((point.1 - f.critical_height).abs() < 1e-9 * f.critical_height);
    let (pa, pb, pc) = (envelope(p - 1e-4), point, envelope(p + 1e-4));
    let d = 2.0 * (pa.0 * (pb.1 - pc.1) + pb.0 * (pc.1 - pa.1) + pc.0 * (pa.1 - pb.1));
    let sq = |q: (f64, f64)| q.0 * q.0 + q.1 * q.1;
    let ux = (sq(pa) * (pb.1 - pc.1) + sq(pb) * (pc.1 - pa.1) + sq(pc) * (pa.1 - pb.1)) / d;
    let uy = (sq(pa) * (pc.0 - pb.0) + sq(pb) * (pa.0 - pc.0) + sq(pc) * (pb.0 - pa.0)) / d;
    let curvature_radius = (pb.0 - ux).hypot(pb.1 - uy);
    assert!(
        (curvature_radius - f.fillet_radius).abs() < 1e-5 * f.fillet_radius,
        "{curvature_radius} vs {}",
        f.fillet_radius
    );
    // The load at the outer point of single pair contact, (eps - 1) p_b inside the tip along the
    // line of action: radius r_en on the right flank's involute, whose half-angle from the
    // centreline is the tooth thickness law `pi/(2z) + inv(a) - inv(a_R)` (ISO 21771). The load
    // acts along the flank normal (found from the curve by central differences), and its line
    // crosses the centreline at the bending arm's top, `h_Fe` above the critical section.
    let rb = g.base_radius();
    let t_e =
        (g.tip_radius().powi(2) - rb * rb).sqrt() - (g.contact_ratio() - 1.0) * g.base_pitch();
    let r_e = rb.hypot(t_e);
    let inv = |x: f64| x.tan() - x;
    let flank = |rr: f64| {
        let psi = PI / (2.0 * f64::from(g.teeth)) + inv(a) - inv((rb / rr).acos());
        (rr * psi.sin(), rr * psi.cos())
    };
    let (q1, q0) = (flank(r_e + 1e-7), flank(r_e - 1e-7));
    // The flank rises to the left (toward the centreline) at pi/2 + alpha_Fen from the
    // horizontal, so its normal lies alpha_Fen from it.
    let load_angle = (q1.1 - q0.1).atan2(q1.0 - q0.0) - 0.5 * PI;
    assert!(
        (load_angle - f.load_angle).abs() < 1e-7,
        "{load_angle} vs {}",
        f.load_angle
    );
    let pe = flank(r_e);
    let top = pe.1 - pe.0 * f.load_angle.tan();
    assert!((top - f.critical_height - f.bending_arm).abs() < 1e-9 * top);
    eprintln!(
        "Y_F {}, Y_S {}, s_Fn {} m, h_Fe {} m, rho_F {} m",
        f.form_factor, f.stress_correction, f.chord, f.bending_arm, f.fillet_radius
    );
}

/// The rig's step through rapier's multibody API (`gear::rig`, module doc) against symplectic
/// Euler in closed form: a pinion driven by a constant torque `T` in its backlash, on a carriage
/// pushed by a constant force `F` (the pinion's centre of mass on its axis, so the two do not
/// couple). After `n` steps `v_n = n h a` and `x_n = h^2 a n (n + 1) / 2`, with `a = T / J` for
/// the pinion and `F / (m_c + m_p)` for the carriage: rapier's mass matrix, the Jacobians and the
/// scheme, to 1e-12 (arithmetic only). The bodies' velocities are the step's end velocities.
/// rapier's own pipeline step of the same rig (`PhysicsWorld::step`) reaches the same positions:
/// its step of this multibody is the same symplectic Euler (its bodies' velocities are the
/// step's start velocities, so only the positions are compared).
#[test]
fn multibody_step_is_symplectic_euler_in_closed_form() {
    let g = GearGeometry::reference();
    let mc = 4000.0;
    let build = || rig(tooth_mesh(g, 2.8e9), 1, Carriage::free(mc));
    let (mut r, mut pipeline) = (build(), build());
    let (mp, j, h) = (r.spec.pinion_mass, r.spec.pinion_inertia, r.spec.substep);
    let (torque, force) = (2e4, 1e4);
    for rig in [&mut r, &mut pipeline] {
        rig.torques[0] = torque;
        rig.carriage_force = force;
    }
    let (ap, ac) = (torque / j, force / (mc + mp));
    let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * want.abs();
    for n in 1..=5 {
        r.step().unwrap();
        pipeline.apply_loads();
        pipeline.world.step();
        assert_eq!(r.loads[0].pairs(), 0, "the pinion touched a flank");
        let n = f64::from(n);
        let x = h * h * n * (n + 1.0) / 2.0;
        assert!(
            close(pipeline.pinion_angle(0), x * ap),
            "{}",
            pipeline.pinion_angle(0)
        );
        assert!(
            close(pipeline.carriage_travel(), x * ac),
            "{}",
            pipeline.carriage_travel()
        );
        assert!(close(r.pinion_rate(0), n * h * ap), "{}", r.pinion_rate(0));
        assert!(
            close(r.carriage_velocity(), n * h * ac),
            "{}",
            r.carriage_velocity()
        );
        assert!(close(r.pinion_angle(0), x * ap), "{}", r.pinion_angle(0));
        assert!(
            close(r.carriage_travel(), x * ac),
            "{}",
            r.carriage_travel()
        );
    }
}
