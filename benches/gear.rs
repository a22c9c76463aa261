//! Cost of the gear coupling per substep for the 8 pinions of the reference rig (`docs/gears.md`,
//! "Cost in the prototype": at most a factor 2 on the n = 300 tripping prototype). Reported per substep, in microseconds;
//! with the floor under the rapier rig's step: its multibody step alone, its world's step through rapier's pipeline,
//! the same bodies on impulse joints, an empty world (`docs/decisions.md`, "The rig's multibody is stepped through
//! rapier's multibody API").

use std::f64::consts::PI;

use criterion::{Criterion, criterion_group, criterion_main};
use parry3d_f64::math::{Pose, Rotation, Vector};
use rackdrill::gear::iso6336::static_contact;
use rackdrill::gear::rig::{Carriage, RapierRig, RigSpec};
use rackdrill::gear::{
    BodyState, Coupling, GearGeometry, GearMesh, ImpactLaw, MeshLoad, MeshSpring,
};
use rapier3d_f64::prelude::{
    PhysicsWorld, PrismaticJointBuilder, RevoluteJointBuilder, RigidBodyBuilder,
};

const PINIONS: usize = 8;

fn law() -> ImpactLaw {
    ImpactLaw {
        stiffness: 2.8e9,
        exponent: 1.0,
        max_damping: 2e5,
        damping_depth: 1e-5,
        friction: 0.0,
        friction_velocity: 0.01,
    }
}

/// Eight pinions at staggered mesh phases, each loaded to 30 kN on the drive flank.
fn loaded_frames(mesh: &GearMesh) -> Vec<Pose> {
    let g = &mesh.geometry;
    (0..PINIONS)
        .map(|k| {
            let theta = 2.0 * PI / f64::from(g.teeth) * k as f64 / PINIONS as f64;
            let (s, _) = static_contact(mesh, theta, 3e4);
            Pose::from_parts(
                Vector::new(s, g.pitch_radius(), 0.0),
                Rotation::from_rotation_z(-theta),
            )
        })
        .collect()
}

fn evaluate_all(c: &mut Criterion) {
    let g = GearGeometry::reference();
    let rack = BodyState::at_rest(Pose::IDENTITY);
    for (name, coupling) in [
        ("tooth_contact", Coupling::ToothContact(law())),
        (
            "mesh_spring",
            Coupling::MeshSpring(MeshSpring {
                stiffness: 4.95e9,
                damping: 2e5,
            }),
        ),
    ] {
        let mesh = GearMesh::new(g, coupling).unwrap();
        let frames = loaded_frames(&GearMesh::new(g, Coupling::ToothContact(law())).unwrap());
        let states: Vec<BodyState> = frames.iter().map(|f| BodyState::at_rest(*f)).collect();
        let mut loads = vec![MeshLoad::default(); PINIONS];
        c.bench_function(&format!("{name}_8_pinions_evaluate"), |b| {
            b.iter(|| {
                for ((frame, state), load) in frames.iter().zip(&states).zip(loads.iter_mut()) {
                    mesh.evaluate(&Pose::IDENTITY, &rack, frame, state, load);
                }
                std::hint::black_box(&loads);
            })
        });
    }
}

fn rig_step(c: &mut Criterion) {
    let g = GearGeometry::reference();
    let mesh = GearMesh::new(g, Coupling::ToothContact(law())).unwrap();
    let mut rig = RapierRig::new(RigSpec {
        mesh,
        pinions: PINIONS,
        spacing_pitches: 13.0,
        start_travel: 0.0,
        pinion_mass: 200.0,
        pinion_inertia: 6.25,
        pinion_damping: 0.0,
        pinion_friction: 0.0,
        carriage: Carriage::free(40000.0),
        substep: 1e-4,
    })
    .unwrap();
    for t in rig.torques.iter_mut() {
        *t = 2e4;
    }
    c.bench_function("tooth_contact_8_pinions_rapier_rig_step", |b| {
        b.iter(|| rig.step().unwrap())
    });
    // The floor under the rig's step: the rig's own multibody step alone (`RapierRig::integrate`),
    // the forward kinematics into the bodies the prototype runs once per string substep
    // (`RapierRig::sync_bodies`), and rapier's `PhysicsWorld::step` alone, on the rig's world (no
    // mesh forces evaluated; the forces of one rig step applied, rapier keeps them, so the bodies
    // stay awake) and on an empty world with the rig's integration parameters.
    rig.step().unwrap();
    c.bench_function("rapier_rig_multibody_step_alone", |b| {
        b.iter(|| rig.integrate())
    });
    c.bench_function("rapier_rig_sync_bodies", |b| b.iter(|| rig.sync_bodies()));
    c.bench_function("rapier_rig_world_step_alone", |b| {
        b.iter(|| rig.world.step())
    });
    let mut empty = PhysicsWorld::new();
    empty.integration_parameters = rig.world.integration_parameters;
    c.bench_function("rapier_empty_world_step", |b| b.iter(|| empty.step()));
    // The alternative to the multibody joints: the same bodies on impulse joints, solved
    // iteratively with the rig's one solver pass (so the joints hold only approximately).
    let mut impulse = impulse_joint_rig(&rig);
    c.bench_function("rapier_rig_world_step_impulse_joints", |b| {
        b.iter(|| impulse.step())
    });
}

/// The bodies of `rig`'s world (same positions and mass properties, unturned) on impulse joints: the
/// carriage on a prismatic joint to the rack, each pinion on a revolute joint to the carriage.
fn impulse_joint_rig(rig: &RapierRig) -> PhysicsWorld {
    let mut w = PhysicsWorld::new();
    w.gravity = Vector::ZERO;
    w.integration_parameters = rig.world.integration_parameters;
    let mut bodies = rig.world.bodies.iter().map(|(_, rb)| rb);
    let rack = w.insert_body(RigidBodyBuilder::fixed());
    bodies.next();
    let carriage_rb = bodies.next().unwrap();
    let at = carriage_rb.translation();
    let carriage = w.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .translation(at)
            .additional_mass_properties(carriage_rb.mass_properties().local_mprops),
    );
    w.insert_impulse_joint(
        rack,
        carriage,
        PrismaticJointBuilder::new(Vector::X).local_anchor1(at),
    );
    for rb in bodies {
        // Awake and driven, as the rig's pinions are: the motor torque of `rig_step`.
        let h = w.insert_body(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .translation(rb.translation())
                .additional_mass_properties(rb.mass_properties().local_mprops),
        );
        w.bodies[h].add_torque(Vector::new(0.0, 0.0, -2e4), true);
        w.insert_impulse_joint(
            carriage,
            h,
            RevoluteJointBuilder::new(Vector::Z).local_anchor1(rb.translation() - at),
        );
    }
    w
}

criterion_group!(benches, evaluate_all, rig_step);
criterion_main!(benches);
