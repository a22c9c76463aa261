//! Generated rig URDF: urdf-rs parses it back into the same links and joints, it holds the n
//! pipe elements, and it loads into the rapier model the encoding of `docs/urdf.md` promises.

use std::path::Path;

mod common;

use rackdrill::prototype::string::StringElements;
use rackdrill::prototype::urdf_gen::{
    RigParams, names, reference_drillstring, rig_files, rig_robot, rig_urdf,
};
use rackdrill::prototype::urdf_loader::{JointRealisation, MimicMode, build_rapier, parse_str};

fn round_trip(n: usize) {
    let rig = RigParams::reference();
    let string = reference_drillstring(n);
    let robot = rig_robot(&rig, &string).unwrap();
    let text = rig_urdf(&rig, &string).unwrap();
    let back = urdf_rs::read_from_string(&text).unwrap();
    assert_eq!(back.links.len(), robot.links.len());
    assert_eq!(back.joints.len(), robot.joints.len());
    for (a, b) in robot.links.iter().zip(&back.links) {
        assert_eq!(a.name, b.name);
        // Rust's float formatting round-trips exactly.
        assert_eq!(a.inertial.mass.value, b.inertial.mass.value, "{}", a.name);
        assert_eq!(a.inertial.origin.xyz, b.inertial.origin.xyz, "{}", a.name);
        let (i, j) = (&a.inertial.inertia, &b.inertial.inertia);
        assert_eq!(
            [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz],
            [j.ixx, j.ixy, j.ixz, j.iyy, j.iyz, j.izz]
        );
    }
    for (a, b) in robot.joints.iter().zip(&back.joints) {
        assert_eq!(a.name, b.name);
        assert_eq!(a.joint_type, b.joint_type, "{}", a.name);
        assert_eq!(
            (&a.parent.link, &a.child.link),
            (&b.parent.link, &b.child.link)
        );
        assert_eq!((a.origin.xyz, a.origin.rpy), (b.origin.xyz, b.origin.rpy));
        assert_eq!(a.axis.xyz, b.axis.xyz);
        if matches!(
            a.joint_type,
            urdf_rs::JointType::Prismatic | urdf_rs::JointType::Revolute
        ) {
            assert_eq!(
                (a.limit.lower, a.limit.upper),
                (b.limit.lower, b.limit.upper),
                "{}",
                a.name
            );
        }
        assert_eq!(
            a.mimic.as_ref().map(|m| (&m.joint, m.multiplier)),
            b.mimic.as_ref().map(|m| (&m.joint, m.multiplier))
        );
    }
    let elements = back
        .joints
        .iter()
        .filter(|j| j.name.starts_with("pipe_element_"))
        .count();
    assert_eq!(elements, n);
    // Mass bookkeeping against the parameters: m_t + w L + m_b.
    let total: f64 = back.links.iter().map(|l| l.inertial.mass.value).sum();
    let expected = rig.top_drive_mass + string.linear_mass * string.length + string.bha_mass;
    approx::assert_relative_eq!(total, expected, max_relative = 1e-12);
    // The carriage mimics pinion 1 with multiplier = pitch radius.
    let guide = back
        .joints
        .iter()
        .find(|j| j.name == names::CARRIAGE_GUIDE)
        .unwrap();
    let m = guide.mimic.as_ref().unwrap();
    assert_eq!(
        (m.joint.as_str(), m.multiplier),
        ("pinion_1_joint", Some(rig.pitch_radius))
    );
}

#[test]
fn round_trip_n_1_10_300() {
    for n in [1, 10, 300] {
        round_trip(n);
    }
}

/// The rigid mimic reduces the pinions to the carriage's prismatic joint: with
/// `MimicMode::Rigid` their turning reflects `J / r^2` each onto the carriage (Lagrange), with
/// `MimicMode::Translational` (000's travelling mass, the prototype's) nothing; both carry the
/// pinions' mass.
#[test]
fn loads_into_axis_locked_chain_with_rigid_mimic() {
    let n = 10;
    let rig = RigParams::reference();
    let text = rig_urdf(&rig, &reference_drillstring(n)).unwrap();
    let s = StringElements::of(&reference_drillstring(n));
    let j = rig.pinion_solid().axial_inertia;
    let r = rig.pitch_radius;
    for (mode, reflected) in [
        (MimicMode::Rigid, 8.0 * j / (r * r)),
        (MimicMode::Translational, 0.0),
    ] {
        let tree = parse_str(&text, Path::new("rig.urdf")).unwrap();
        let m = build_rapier(tree, mode, Path::new("rig.urdf")).unwrap();
        let guide = m.tree.joint(names::CARRIAGE_GUIDE).unwrap();
        assert_eq!(m.joints[guide].realisation, JointRealisation::AxisLocked);
        for k in 1..=n {
            let j = m.tree.joint(&names::pipe_element(k)).unwrap();
            assert_eq!(m.joints[j].realisation, JointRealisation::AxisLocked);
        }
        for k in 1..=rig.pinions {
            let j = m.tree.joint(&names::pinion_joint(k)).unwrap();
            // dtheta/dz = 1/r for every pinion.
            assert_eq!(
                m.joints[j].realisation,
                JointRealisation::Eliminated {
                    driver: guide,
                    ratio: 1.0 / r
                }
            );
        }
        // Carriage body: m_t (carriage, pinions, top drive) + pipe node 0 (rigid top) + the
        // reflected inertia.
        let carriage = m.link_body[m.tree.link(names::CARRIAGE).unwrap()];
        let expected = rig.top_drive_mass + s.node_mass(0) + reflected;
        approx::assert_relative_eq!(
            m.world.bodies[carriage].mass(),
            expected,
            max_relative = 1e-12
        );
    }
}

/// The rig URDF is complete: every link on a moving joint has a positive mass and positive
/// principal moments, every link has visual and collision geometry, and every mesh it names is
/// one of the files written beside it.
#[test]
fn every_link_has_mass_and_geometry() {
    let rig = RigParams {
        derrick: Some(rackdrill::prototype::urdf_gen::DerrickParams {
            mass: 30_000.0,
            stiffness: 1e9,
            damping: 1e6,
            links: 6,
        }),
        ..RigParams::reference()
    };
    let files = rig_files(&rig, &reference_drillstring(5)).unwrap();
    let robot = urdf_rs::read_from_string(&files[0].1).unwrap();
    let names: Vec<&str> = files.iter().map(|f| f.0).collect();
    for j in &robot.joints {
        if j.joint_type != urdf_rs::JointType::Fixed {
            let l = robot.links.iter().find(|l| l.name == j.child.link).unwrap();
            let i = &l.inertial.inertia;
            assert!(l.inertial.mass.value > 0.0, "{}", l.name);
            assert!(i.ixx > 0.0 && i.iyy > 0.0 && i.izz > 0.0, "{}", l.name);
        }
    }
    for l in &robot.links {
        assert!(
            !l.visual.is_empty() && !l.collision.is_empty(),
            "{}",
            l.name
        );
        for g in l
            .visual
            .iter()
            .map(|v| &v.geometry)
            .chain(l.collision.iter().map(|c| &c.geometry))
        {
            if let urdf_rs::Geometry::Mesh { filename, .. } = g {
                assert!(names.contains(&filename.as_str()), "{}: {filename}", l.name);
            }
        }
    }
    let meshes = |link: &str| {
        robot
            .links
            .iter()
            .find(|l| l.name == link)
            .unwrap()
            .visual
            .iter()
            .filter(|v| matches!(v.geometry, urdf_rs::Geometry::Mesh { .. }))
            .count()
    };
    assert_eq!(meshes("rack"), 1);
    for k in 1..=rig.pinions {
        assert_eq!(meshes(&names::pinion(k)), 1);
    }
}

/// `urdf/` holds the generator's output for the reference rig with 30 elements: the URDF and the
/// meshes it names.
#[test]
fn shipped_rig_urdf_is_current() {
    let files = rig_files(&RigParams::reference(), &reference_drillstring(30)).unwrap();
    common::shipped_files_are_current(&Path::new(env!("CARGO_MANIFEST_DIR")).join("urdf"), files);
}

/// `rackdrill urdf SCENARIO` prints a URDF that urdf-rs parses back into the generator's links
/// and joints, with the scenario's n elements.
#[test]
fn cli_urdf_round_trip_with_the_scenarios_elements() {
    use rackdrill::prototype::scenario_run::{Fidelity, params};
    use rackdrill::scenario::Scenario;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let toml = std::fs::read_to_string(root.join("assets/scenarios/tripping_out.toml"))
        .unwrap()
        .replace("elements = 1 ", "elements = 37 ");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tripping_37.toml");
    std::fs::write(&path, toml).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rackdrill"))
        .args(["urdf", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let back = urdf_rs::read_from_string(&String::from_utf8(out.stdout).unwrap()).unwrap();
    let s = Scenario::load(&path).unwrap();
    assert_eq!(s.drillstring.elements, 37);
    let p = params(&s, Fidelity::VERIFICATION).unwrap();
    let robot = rig_robot(&p.rig, &p.string).unwrap();
    let names = |r: &urdf_rs::Robot| -> (Vec<String>, Vec<(String, String, String)>) {
        (
            r.links.iter().map(|l| l.name.clone()).collect(),
            r.joints
                .iter()
                .map(|j| (j.name.clone(), j.parent.link.clone(), j.child.link.clone()))
                .collect(),
        )
    };
    assert_eq!(names(&back), names(&robot));
    let elements = back
        .joints
        .iter()
        .filter(|j| j.name.starts_with("pipe_element_"))
        .count();
    assert_eq!(elements, 37);
}

/// `rackdrill urdf SCENARIO --out DIR` writes the printed URDF and the meshes it names; a folder
/// that cannot be created is an output error (exit 1) naming the path.
#[test]
fn cli_urdf_out_writes_the_urdf_and_its_meshes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenario = root.join("assets/scenarios/tripping_out.toml");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rig");
    let bin = env!("CARGO_BIN_EXE_rackdrill");
    let run = |args: &[&str]| std::process::Command::new(bin).args(args).output().unwrap();
    let written = run(&[
        "urdf",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    let printed = run(&["urdf", scenario.to_str().unwrap()]);
    let urdf = std::fs::read_to_string(out.join("rig.urdf")).unwrap();
    assert_eq!(
        format!("{urdf}\n"),
        String::from_utf8(printed.stdout).unwrap()
    );
    for mesh in ["meshes/pinion.obj", "meshes/rack.obj"] {
        let text = std::fs::read_to_string(out.join(mesh)).unwrap();
        assert!(
            text.lines().filter(|l| l.starts_with("f ")).count() > 100,
            "{mesh}"
        );
        assert!(urdf.contains(mesh), "{mesh}");
    }
    let blocked = dir.path().join("file");
    std::fs::write(&blocked, "").unwrap();
    let failed = run(&[
        "urdf",
        scenario.to_str().unwrap(),
        "--out",
        blocked.join("x").to_str().unwrap(),
    ]);
    assert_eq!(failed.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&failed.stderr).contains("cannot write"));
}
