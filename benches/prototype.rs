//! Prototype speed (`docs/prototype.md`): simulated seconds per wall second for the reference tripping case
//! (motors, mud, rigid rack and pinion) at n = 100, 300 and 1000 pipe elements. Target at
//! n = 300: at least 5 (five times faster than real time) on one core.
//!
//! Gear cost (`docs/gears.md`, "Cost in the prototype"): the same n = 300 case with the reference gear's `mesh_spring` and
//! `tooth_contact` couplings on its 8 pinions (multirate mesh, `prototype::gear_drive`); the
//! target is at most twice the rigid case's wall time.
//!
//! The floor under the string world: rapier's `PhysicsWorld::step` on as many awake, unconstrained
//! bodies as the n = 300 model has, each given a new force every step and nothing else (no force
//! elements, no drive, no gear), at the model's substep: what rapier's pipeline costs per
//! simulated second before the prototype computes anything.
//!
//! Torsion cost (`docs/prototype.md`, "Torsion"): the same n = 300 rigid case with the top drive turning the string at
//! 10 rad/s against a 10 kN m bit torque (`prototype::torsion`); the plain cases do not turn the
//! string and skip its elements.

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use rackdrill::gear::iso6336::iso6336_stiffness;
use rackdrill::gear::{Coupling, GearGeometry, GearMesh, ImpactLaw, MeshSpring};
use rackdrill::prototype::gear_drive::GearParams;
use rackdrill::prototype::model::{PrototypeModel, PrototypeParams};
use rackdrill::prototype::settings::GearRig;
use rackdrill::prototype::state::PrototypeState;
use rackdrill::prototype::torsion::TorsionParams;
use rapier3d_f64::prelude::*;

/// The reference gear at a coupling level (`None`: rigid).
fn gear(coupling: Option<Coupling>) -> Option<GearParams> {
    coupling.map(|c| {
        let mut g = GearGeometry::reference();
        g.rack_length = 45.0;
        GearParams {
            mesh: GearMesh::new(g, c).expect("reference gear"),
        }
    })
}

/// Steps one simulated second of a freshly built, already started (1 s) tripping run, the gear
/// subsystem (if any) on the rapier rig.
fn one_simulated_second(n: usize, coupling: Option<Coupling>, iters: u64) -> Duration {
    one_simulated_second_on(
        n,
        coupling,
        GearRig::Rapier,
        TorsionParams::default(),
        iters,
    )
}

/// [`one_simulated_second`] with the gear subsystem on `rig` and the string's torsion driven by
/// `torsion`.
fn one_simulated_second_on(
    n: usize,
    coupling: Option<Coupling>,
    rig: GearRig,
    torsion: TorsionParams,
    iters: u64,
) -> Duration {
    let mut total = Duration::ZERO;
    for _ in 0..iters {
        let mut params = PrototypeParams::reference_tripping(n);
        params.gear = gear(coupling);
        params.torsion = torsion;
        params.settings.gear_rig = rig;
        let model = PrototypeModel::new(params).expect("reference builds");
        let mut p = PrototypeState::new(&model);
        let steps = (1.0 / model.substep()).round() as usize;
        for _ in 0..steps {
            p.step(&model).expect("stable");
        }
        let start = Instant::now();
        for _ in 0..steps {
            p.step(&model).expect("stable");
        }
        total += start.elapsed();
    }
    total
}

fn tripping(c: &mut Criterion) {
    let mut g = c.benchmark_group("prototype_tripping_one_simulated_second");
    g.sample_size(10);
    for n in [100, 300, 1000] {
        g.bench_function(format!("n={n}"), |b| {
            b.iter_custom(|iters| one_simulated_second(n, None, iters))
        });
        let wall = one_simulated_second(n, None, 3).as_secs_f64() / 3.0;
        println!(
            "prototype tripping n = {n}: {:.2} simulated s per wall s",
            1.0 / wall
        );
    }
    let turning = TorsionParams {
        top_drive_speed: 10.0,
        bit_torque: -10_000.0,
    };
    g.bench_function("n=300 turning", |b| {
        b.iter_custom(|iters| one_simulated_second_on(300, None, GearRig::Rapier, turning, iters))
    });
    let wall = one_simulated_second_on(300, None, GearRig::Rapier, turning, 3).as_secs_f64() / 3.0;
    println!(
        "prototype tripping n = 300, string turning at 10 rad/s: {:.2} simulated s per wall s",
        1.0 / wall
    );
    g.finish();
}

/// One simulated second of rapier's pipeline alone on the bodies of the n = 300 model (module
/// doc): dynamic bodies that translate along z only and never sleep, as the loader builds them,
/// each pushed by a force that changes every step.
fn rapier_floor(c: &mut Criterion) {
    let model = PrototypeModel::new(PrototypeParams::reference_tripping(300)).expect("reference");
    let (n, h) = (model.body_count(), model.substep());
    let steps = (1.0 / h).round() as usize;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = h;
    world.integration_parameters.num_solver_iterations = 1;
    world.integration_parameters.max_ccd_substeps = 0;
    let locks = LockedAxes::ROTATION_LOCKED
        | LockedAxes::TRANSLATION_LOCKED_X
        | LockedAxes::TRANSLATION_LOCKED_Y;
    let bodies: Vec<RigidBodyHandle> = (0..n)
        .map(|i| {
            world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(0.0, 0.0, -(i as f64)))
                    .additional_mass(100.0)
                    .locked_axes(locks)
                    .can_sleep(false),
            )
        })
        .collect();
    let mut g = c.benchmark_group("prototype_tripping_one_simulated_second");
    g.sample_size(10);
    g.bench_function(format!("rapier_pipeline_alone_{n}_bodies"), |b| {
        b.iter(|| {
            for s in 0..steps {
                for &b in &bodies {
                    let rb = &mut world.bodies[b];
                    rb.reset_forces(false);
                    rb.add_force(Vector::new(0.0, 0.0, (s % 7) as f64), false);
                }
                world.step();
            }
        })
    });
    g.finish();
}

/// The wall-time ratio `run() / reference()` from 7 interleaved pairs (reference first): its
/// median, least and largest, so that a change of machine load between two separate
/// measurements does not enter it.
fn interleaved_ratio(run: impl Fn() -> Duration, reference: impl Fn() -> Duration) -> [f64; 3] {
    let mut ratios: Vec<f64> = (0..7)
        .map(|_| {
            let r = reference().as_secs_f64();
            run().as_secs_f64() / r
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    [ratios[3], ratios[0], ratios[6]]
}

fn gear_cost(c: &mut Criterion) {
    let iso = iso6336_stiffness(&GearGeometry::reference());
    let couplings = [
        (
            "mesh_spring",
            Coupling::MeshSpring(MeshSpring {
                stiffness: iso.mesh_total,
                damping: 2.0e5,
            }),
        ),
        (
            "tooth_contact",
            Coupling::ToothContact(ImpactLaw {
                stiffness: iso.single_total,
                exponent: 1.0,
                max_damping: 2.0e5,
                damping_depth: 1.0e-5,
                friction: 0.0,
                friction_velocity: 0.01,
            }),
        ),
    ];
    let mut g = c.benchmark_group("prototype_tripping_n300_gear_one_simulated_second");
    g.sample_size(10);
    for (name, coupling) in couplings {
        g.bench_function(name, |b| {
            b.iter_custom(|iters| one_simulated_second(300, Some(coupling), iters))
        });
        let [median, lo, hi] = interleaved_ratio(
            || one_simulated_second(300, Some(coupling), 1),
            || one_simulated_second(300, None, 1),
        );
        println!(
            "prototype tripping n = 300, {name}: {median:.2} x the rigid wall time (median of 7 interleaved pairs, range {lo:.2} to {hi:.2})"
        );
    }
    // The same tooth contact on the planar rig, the reduced model: the rapier rig's cost over it.
    let (_, tooth) = couplings[1];
    let planar = |iters| {
        one_simulated_second_on(
            300,
            Some(tooth),
            GearRig::Planar,
            TorsionParams::default(),
            iters,
        )
    };
    g.bench_function("tooth_contact_planar_rig", |b| b.iter_custom(planar));
    let [median, lo, hi] =
        interleaved_ratio(|| one_simulated_second(300, Some(tooth), 1), || planar(1));
    println!(
        "prototype tripping n = 300, tooth_contact: the rapier rig takes {median:.2} x the planar rig's wall time (median of 7 interleaved pairs, range {lo:.2} to {hi:.2})"
    );
    g.finish();
}

criterion_group!(benches, tripping, rapier_floor, gear_cost);
criterion_main!(benches);
