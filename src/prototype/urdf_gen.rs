//! Generates the rig URDF from the rig parameters and the scenario's drillstring (encoding in
//! `docs/urdf.md`), with the tooth meshes it names.
//!
//! Tree (z up, metres, the world frame at the derrick base):
//! `world -[derrick_base: fixed | prismatic z]- derrick -[rack_mount: fixed]- rack` (a flexible
//! derrick: `world -[derrick_base]- mast_node_1 -[mast_element_2]- ... - derrick`, the mast's
//! nodes on prismatic joints along z, [`DerrickParams`]), then `rack
//!  -[carriage_guide: prismatic z, mimic pinion_1_joint x pitch radius]- carriage
//!  -[pinion_k_joint: continuous x]- pinion_k (k = 1..N; k >= 2 mimic pinion_1_joint x 1)
//!  -[top_drive_mount: fixed]- top_drive -[pipe_top: fixed | prismatic z]- pipe_node_0
//!  -[pipe_element_k: prismatic z]- pipe_node_k (k = 1..n) -[bha_mount: fixed]- bha`.
//!
//! Every link has visual and collision geometry, and every link on a moving joint a mass: the
//! pinions are steel gears ([`GearGeometry::pinion_solid`]), the carriage carries the rest of
//! `m_t`. Pipe masses are lumped at the element end nodes (`m_e/2` at each end of each element,
//! `m_e = w dl`), the lumped mass model of the analytical n-element chain, so node 0 carries
//! `m_e/2 + m_top`, nodes 1..n-1 carry `m_e`, node n carries `m_e/2` and the BHA is its own link.
//! Compliance (EA/dl, GJ/dl, damping) and fluid are not URDF: they are scenario parameters
//! applied as force elements; a rig of one's own carries its gear, motors and derrick in a
//! `<rackdrill>` element ([`rig_only_urdf`]). The links' `izz` is the polar inertia the torsion
//! of the string uses (`docs/urdf.md`): `rho J_p l_k` for a pipe node of lumped length `l_k`,
//! the hollow cylinder of the BHA's mass, length and OD for the BHA.

use urdf_rs::{
    Axis, Collision, Color, Geometry, Inertia, Inertial, Joint, JointLimit, JointType, Link,
    LinkName, Mass, Material, Mimic, Pose, Robot, Vec3, Vec4, Visual,
};

use super::error::{PrototypeError, UrdfError, UrdfErrorKind};
use super::string::StringElements;
use super::urdf_loader::{KinematicTree, read_robot, tree_of};
use crate::gear::GearGeometry;
use crate::gear::solid::{PINION_DENSITY, PinionSolid};
use crate::scenario::{Derrick, Drillstring, MassModel, Scenario, TopConnection, named_meshes};

/// The flexible derrick: the mast as a fixed-free bar of `links` axial beam elements (the
/// legs in parallel, `docs/prototype.md`, "The mast"). Node k (k = 1..N, at `k L / N`) carries
/// the lumped mass `m_d / N`, the top node `m_d / 2N` and the rack (the `derrick` link); each
/// element is a spring `N k_d` with damping `c`. The lumped fixed-free chain's first mode is
/// `2 N sqrt(k_d/m_d) sin(pi/4N)`, the exact bar's `(pi/2) sqrt(k_d/m_d)` to within
/// `1 - sin(x)/x` at `x = pi/4N` (0.64 % for N = 4); the single-degree-of-freedom derrick of
/// 000 §2.1 (`m_d/3` on `k_d`) is its Rayleigh estimate, 10 % high (`validate --case derrick`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DerrickParams {
    /// Mast mass m_d (kg): `mass_factor rho n_legs A_leg L` (000 §2.1).
    pub mass: f64,
    /// Axial stiffness of the whole mast k_d (N/m): the legs in parallel, `n_legs E A_leg / L`
    /// (000 §2.1).
    pub stiffness: f64,
    /// Viscous damping of each element (N s/m) ([`DerrickParams::of`]).
    pub damping: f64,
    /// Links N the mast is cut into, at least 1 ([`MAST_LINKS`] by default).
    pub links: usize,
}

/// Links the mast is cut into by default: 4, the fewest the structure is to have. The lumped
/// chain's first mode is then 0.64 % under the exact bar's (`1 - sin(x)/x`, `x = pi/16`), against
/// the 10 % of the single-degree-of-freedom derrick; its highest mode, `2 N sqrt(k_d/m_d)` = 531
/// rad/s for the reference mast (45 m, four 0.012 m^2 legs, mass factor 3), leaves the string's
/// 1 ms substep cap in place ([`DerrickParams::omega_max`]). Why not more: the multirate
/// criterion (`tests/multirate.rs`). With 6 links the load reversal's least load share read
/// 0.969, 0.996 and 0.996 at coupling steps of 0.5, 0.25 and 0.125 ms: the mesh meets the rack's
/// lightest node (`m_d / 2N`, 4.2 t) there, and a lighter node stiffens its coupling to the mesh;
/// with 4 links it read 0.99616 at all three (`docs/prototype.md`, "The mast").
pub const MAST_LINKS: usize = 4;

/// Logarithmic decrement of the mast's structural damping in its first mode: 0.03, EN 1991-1-4
/// Table F.2's `delta_s` for lattice steel towers (the `b_1` of ENV 1991-2-4 Annex C for the
/// same type), a damping ratio `delta / 2 pi` = 0.48 %. An assumption: the code gives it for a
/// tower's flexural modes, the mast's first mode here is axial; the decrement of a bolted
/// lattice is set by its joints, which slip under either.
pub const MAST_LOG_DECREMENT: f64 = 0.03;

impl DerrickParams {
    /// The mast of the scenario's `[rig.derrick]` in [`MAST_LINKS`] links: 000 §2.1's mass and
    /// stiffness (`analytical::derrick::DerrickParams::of`), with the structural damping of
    /// [`MAST_LOG_DECREMENT`], stiffness-proportional (Rayleigh's `beta K`):
    /// each element's damping `c_e = beta k_e` with `beta = 2 zeta_1 / omega_1`, `zeta_1 =
    /// delta / 2 pi` and `omega_1 = (pi/2) sqrt(k_d / m_d)` the bar's first mode, so that mode j
    /// has `zeta_j = zeta_1 omega_j / omega_1` (Clough and Penzien, "Dynamics of Structures",
    /// Rayleigh damping): the first mode damped as the code says, the chain's higher modes,
    /// which its lumping gets least right, more.
    pub fn of(derrick: &Derrick) -> Self {
        // Gravity does not enter the mass and the stiffness.
        let sdof = crate::analytical::derrick::DerrickParams::of(derrick, 0.0);
        let (mass, stiffness, links) = (sdof.mass, sdof.stiffness, MAST_LINKS);
        let zeta = MAST_LOG_DECREMENT / std::f64::consts::TAU;
        let omega_1 = std::f64::consts::FRAC_PI_2 * (stiffness / mass).sqrt();
        Self {
            mass,
            stiffness,
            damping: 2.0 * zeta / omega_1 * links as f64 * stiffness,
            links,
        }
    }

    /// Lumped mass of mast node k (k = 1..N) (kg): `m_d / N`, the top node's `m_d / 2N`.
    pub fn node_mass(&self, k: usize) -> f64 {
        let n = self.links as f64;
        if k == self.links {
            self.mass / (2.0 * n)
        } else {
            self.mass / n
        }
    }

    /// Stiffness of one element `N k_d` (N/m).
    pub fn element_stiffness(&self) -> f64 {
        self.links as f64 * self.stiffness
    }

    /// An upper bound of the chain's highest natural frequency (rad/s): `2 sqrt(k_e / m_e)`
    /// with `k_e = N k_d` and `m_e = m_d / N`, the chain's antiphase limit (its modes are
    /// `2 sqrt(k_e/m_e) sin((2j - 1) pi / 4N)`); the substep bound `h <= 1 / omega_max` of
    /// [`super::settings::Settings::substep_for`] applies to it.
    pub fn omega_max(&self) -> f64 {
        2.0 * (self.element_stiffness() * self.links as f64 / self.mass).sqrt()
    }
}

/// The hoisting system (maps 1:1 to the scenario's `rig`, with its gear).
#[derive(Debug, Clone, PartialEq)]
pub struct RigParams {
    /// Travelling assembly mass m_t (carriage, top drive and pinions) (kg).
    pub top_drive_mass: f64,
    /// Number of pinions N.
    pub pinions: u32,
    /// Pinion pitch radius r (m): `gear`'s `m z / 2`.
    pub pitch_radius: f64,
    /// The pinions' and the rack's teeth: the URDF's tooth meshes and the steel pinions' mass
    /// properties ([`GearGeometry::pinion_solid`]).
    pub gear: GearGeometry,
    /// Distance between neighbouring pinion axes along the rack (m).
    pub pinion_spacing: f64,
    /// Rack length: the carriage travel (m).
    pub rack_length: f64,
    /// `None`: rigid derrick, fixed to the world.
    pub derrick: Option<DerrickParams>,
    /// The rig's own URDF (the scenario's `rig.urdf`, `docs/urdf.md`, "A rig of your own"):
    /// its links and joints replace the generated rig; `None`: generated from these fields.
    pub urdf: Option<std::path::PathBuf>,
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    reason: &'static str,
) -> Result<(), PrototypeError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(PrototypeError::Parameter {
            name,
            value,
            reason,
        })
    }
}

impl RigParams {
    fn validate(&self) -> Result<(), PrototypeError> {
        check(
            "rig.top_drive_mass",
            self.top_drive_mass,
            self.top_drive_mass > 0.0,
            "must be positive",
        )?;
        check(
            "rig.pinions",
            self.pinions as f64,
            self.pinions >= 1,
            "at least one pinion",
        )?;
        check(
            "rig.pitch_radius",
            self.pitch_radius,
            self.pitch_radius > 0.0,
            "must be positive",
        )?;
        self.gear.validate()?;
        check(
            "rig.pitch_radius",
            self.pitch_radius,
            (self.gear.pitch_radius() - self.pitch_radius).abs() <= 1e-6 * self.pitch_radius,
            "must equal the gear's m z / 2",
        )?;
        check(
            "rig.pinion_spacing",
            self.pinion_spacing,
            self.pinion_spacing > 2.0 * self.gear.tip_radius(),
            "must exceed the pinions' tip diameter",
        )?;
        check(
            "rig.top_drive_mass",
            self.top_drive_mass,
            self.carriage_mass() > 0.0,
            "the steel pinions outweigh the travelling assembly",
        )?;
        check(
            "rig.rack_length",
            self.rack_length,
            self.rack_length > 0.0,
            "must be positive",
        )?;
        if let Some(d) = &self.derrick {
            check("rig.derrick.mass", d.mass, d.mass > 0.0, "must be positive")?;
            check(
                "rig.derrick.stiffness",
                d.stiffness,
                d.stiffness > 0.0,
                "must be positive",
            )?;
            check(
                "rig.derrick.damping",
                d.damping,
                d.damping >= 0.0,
                "must be non-negative",
            )?;
        }
        Ok(())
    }
}

/// Checks the drillstring fields the generator and the prototype rely on (each error names the
/// scenario key).
fn validate_string(d: &Drillstring) -> Result<(), PrototypeError> {
    check(
        "drillstring.pipe_od",
        d.pipe_od,
        d.pipe_od > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.pipe_id",
        d.pipe_id,
        d.pipe_id >= 0.0 && d.pipe_id < d.pipe_od,
        "must be in [0, pipe_od)",
    )?;
    check(
        "drillstring.elastic_modulus",
        d.elastic_modulus,
        d.elastic_modulus > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.shear_modulus",
        d.shear_modulus,
        d.shear_modulus > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.density",
        d.density,
        d.density > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.linear_mass",
        d.linear_mass,
        d.linear_mass > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.length",
        d.length,
        d.length > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.bha_mass",
        d.bha_mass,
        d.bha_mass > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.bha_length",
        d.bha_length,
        d.bha_length > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.bha_od",
        d.bha_od,
        d.bha_od > 0.0,
        "must be positive",
    )?;
    check(
        "drillstring.bha_mass",
        d.bha_mass,
        4.0 * d.bha_mass / (std::f64::consts::PI * d.density * d.bha_length) <= d.bha_od.powi(2),
        "the BHA's steel does not fit in its OD over its length",
    )?;
    check(
        "drillstring.elements",
        d.elements as f64,
        d.elements >= 1,
        "at least one element",
    )?;
    check(
        "drillstring.top_lump_mass",
        d.top_lump_mass,
        d.top_lump_mass >= 0.0,
        "must be non-negative",
    )?;
    if let TopConnection::Compliant { stiffness, damping } = d.top_connection {
        check(
            "drillstring.top_connection.stiffness",
            stiffness,
            stiffness > 0.0,
            "must be positive",
        )?;
        check(
            "drillstring.top_connection.damping",
            damping,
            damping >= 0.0,
            "must be non-negative",
        )?;
    }
    Ok(())
}

fn xyz(x: f64, y: f64, z: f64) -> Pose {
    Pose {
        xyz: Vec3([x, y, z]),
        rpy: Vec3([0.0; 3]),
    }
}

fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Pose {
    Pose {
        xyz: Vec3(xyz),
        rpy: Vec3(rpy),
    }
}

/// Pinion spacing along the rack of a generated rig (pitches): eight and an eighth, so the
/// pinions mesh out of phase by an eighth of a pitch each (`docs/gears.md`, "In the prototype").
pub const SPACING_PITCHES: f64 = 8.125;

/// The turn that carries the mesh frame of `crate::gear::geometry` (and a pinion's gear frame)
/// into the rig frame: `X` (along the rack) to `+z`, `Y` (rack to pinion centre) to `+y`, `Z`
/// (the pinion axis) to `-x`, `R_y(-pi/2)` as URDF roll-pitch-yaw. A pinion's turn `theta`
/// about the mesh frame's `-Z` is then a turn about `+x`, the axis of `pinion_k_joint`.
pub const MESH_FRAME_RPY: [f64; 3] = [0.0, -std::f64::consts::FRAC_PI_2, 0.0];

/// Relative path of the pinion mesh from the URDF's folder.
pub const PINION_MESH: &str = "meshes/pinion.obj";
/// Relative path of the rack mesh from the URDF's folder.
pub const RACK_MESH: &str = "meshes/rack.obj";

/// Depth of the rack bar below its tooth roots, in modules (visual and collision geometry).
const RACK_BAR_MODULES: f64 = 4.0;

/// Colours of the rig's parts (RGBA).
const STEEL: [f64; 4] = [0.62, 0.64, 0.68, 1.0];
const MAST: [f64; 4] = [0.80, 0.32, 0.12, 1.0];
const CARRIAGE_PAINT: [f64; 4] = [0.90, 0.72, 0.10, 1.0];
const MOTOR_PAINT: [f64; 4] = [0.15, 0.35, 0.75, 1.0];
const DARK: [f64; 4] = [0.25, 0.25, 0.28, 1.0];

/// One shape of a link, drawn and collided alike: a visual and a collision element with the
/// same origin and geometry.
fn shape(link: &mut Link, name: &str, origin: Pose, geometry: Geometry, rgba: [f64; 4]) {
    link.visual.push(Visual {
        name: Some(name.to_owned()),
        origin: origin.clone(),
        geometry: geometry.clone(),
        material: Some(Material {
            name: name.to_owned(),
            color: Some(Color { rgba: Vec4(rgba) }),
            texture: None,
        }),
    });
    link.collision.push(Collision {
        name: Some(name.to_owned()),
        origin,
        geometry,
    });
}

fn cuboid(x: f64, y: f64, z: f64) -> Geometry {
    Geometry::Box {
        size: Vec3([x, y, z]),
    }
}

fn cylinder(radius: f64, length: f64) -> Geometry {
    Geometry::Cylinder { radius, length }
}

fn mesh(filename: &str) -> Geometry {
    Geometry::Mesh {
        filename: filename.to_owned(),
        scale: None,
    }
}

/// A link of mass `mass` with the diagonal inertia `[ixx, iyy, izz]` about its centre of mass
/// at `com`.
fn massive(name: &str, mass: f64, com: Pose, inertia: [f64; 3]) -> Link {
    Link {
        inertial: Inertial {
            origin: com,
            mass: Mass { value: mass },
            inertia: Inertia {
                ixx: inertia[0],
                ixy: 0.0,
                ixz: 0.0,
                iyy: inertia[1],
                iyz: 0.0,
                izz: inertia[2],
            },
        },
        ..frame(name)
    }
}

/// The inertia of a thick-walled cylinder along z about its centre:
/// `I_zz = m (r_o^2 + r_i^2)/2`, `I_xx = I_yy = m (3 (r_o^2 + r_i^2) + l^2)/12`.
///
/// Source: the inertia of a thick-walled cylinder (`docs/urdf.md`, "Tree").
fn tube_inertia(mass: f64, od: f64, id: f64, length: f64) -> [f64; 3] {
    let r2 = (od * od + id * id) / 4.0;
    let ixx = mass * (3.0 * r2 + length * length) / 12.0;
    [ixx, ixx, mass * r2 / 2.0]
}

/// The inertia of a solid box of edges `a, b, c` along x, y, z about its centre:
/// `I_xx = m (b^2 + c^2)/12` and cyclically.
///
/// Source: the inertia of a rectangular cuboid.
fn box_inertia(mass: f64, [a, b, c]: [f64; 3]) -> [f64; 3] {
    [
        mass * (b * b + c * c) / 12.0,
        mass * (a * a + c * c) / 12.0,
        mass * (a * a + b * b) / 12.0,
    ]
}

/// A massless frame (no `<inertial>`).
fn frame(name: &str) -> Link {
    Link {
        name: name.to_owned(),
        inertial: Inertial::default(),
        visual: Vec::new(),
        collision: Vec::new(),
    }
}

fn joint(
    name: &str,
    kind: JointType,
    parent: &str,
    child: &str,
    origin: Pose,
    axis: [f64; 3],
) -> Joint {
    Joint {
        name: name.to_owned(),
        joint_type: kind,
        origin,
        parent: LinkName {
            link: parent.to_owned(),
        },
        child: LinkName {
            link: child.to_owned(),
        },
        axis: Axis { xyz: Vec3(axis) },
        limit: JointLimit::default(),
        calibration: None,
        dynamics: None,
        mimic: None,
        safety_controller: None,
    }
}

fn limits(lower: f64, upper: f64) -> JointLimit {
    JointLimit {
        lower,
        upper,
        ..JointLimit::default()
    }
}

/// Link and joint names the model looks up.
pub mod names {
    /// The world link.
    pub const WORLD: &str = "world";
    /// The derrick link.
    pub const DERRICK: &str = "derrick";
    /// The derrick's joint to the world.
    pub const DERRICK_BASE: &str = "derrick_base";
    /// The rack link (part of the derrick).
    pub const RACK: &str = "rack";
    /// The carriage link.
    pub const CARRIAGE: &str = "carriage";
    /// The carriage's prismatic guide on the rack.
    pub const CARRIAGE_GUIDE: &str = "carriage_guide";
    /// The top drive link.
    pub const TOP_DRIVE: &str = "top_drive";
    /// The pipe-top joint to the top drive.
    pub const PIPE_TOP: &str = "pipe_top";
    /// The BHA link.
    pub const BHA: &str = "bha";

    /// Pipe node k (0 at the top drive, n at the BHA).
    pub fn pipe_node(k: usize) -> String {
        format!("pipe_node_{k}")
    }

    /// Pipe element k (1..=n), the prismatic joint from node k-1 to node k.
    pub fn pipe_element(k: usize) -> String {
        format!("pipe_element_{k}")
    }

    /// Mast node k (1..N-1) link; the top node N is the `derrick` link, which carries the rack.
    pub fn mast_node(k: usize) -> String {
        format!("mast_node_{k}")
    }

    /// Mast element k (2..=N), the prismatic joint from node k-1 to node k; element 1 is
    /// `derrick_base`, from the world.
    pub fn mast_element(k: usize) -> String {
        format!("mast_element_{k}")
    }

    /// Pinion k (1..=N) link.
    pub fn pinion(k: u32) -> String {
        format!("pinion_{k}")
    }

    /// Pinion k's continuous joint on the carriage.
    pub fn pinion_joint(k: u32) -> String {
        format!("pinion_{k}_joint")
    }
}

/// Where the drillstring hangs from the pinion axes' line (m, along `+y`): the well centre, clear
/// of the rack and the motors (geometry only: the prototype's string moves along z).
const WELL_OFFSET: f64 = 1.5;

/// The rig's links and joints down to the top drive (see the module doc), z up, the world frame
/// at the derrick base. The rack's pitch line lies at `y = -r` from the pinion axes; the pinion
/// axes point along `x`; pinion 1 is on the carriage's origin, pinion k at
/// `(k - 1) * pinion_spacing` above it.
fn rig_links(rig: &RigParams, links: &mut Vec<Link>, joints: &mut Vec<Joint>) {
    use names::*;
    let (r, h) = (rig.pitch_radius, rig.rack_length);
    let g = &rig.gear;
    let b = g.face_width;
    let span = f64::from(rig.pinions - 1) * rig.pinion_spacing;
    let mut world = frame(WORLD);
    shape(
        &mut world,
        "drill_floor",
        xyz(0.0, 0.0, -0.15),
        cuboid(8.0, 8.0, 0.3),
        DARK,
    );
    links.push(world);
    // The mast: four legs behind the rack.
    let mut derrick = Link {
        inertial: rig.derrick.map_or_else(Inertial::default, |d| {
            derrick_inertial(rig, d, xyz(0.0, -r - 1.4, h))
        }),
        ..frame(DERRICK)
    };
    for (i, (x, y)) in [(-1.0, -0.4), (1.0, -0.4), (-1.0, -2.4), (1.0, -2.4)]
        .into_iter()
        .enumerate()
    {
        shape(
            &mut derrick,
            &format!("mast_leg_{}", i + 1),
            xyz(x, y - r, h / 2.0),
            cuboid(0.3, 0.3, h),
            MAST,
        );
    }
    links.push(derrick);
    match rig.derrick {
        None => joints.push(joint(
            DERRICK_BASE,
            JointType::Fixed,
            WORLD,
            DERRICK,
            xyz(0.0, 0.0, 0.0),
            [0.0, 0.0, 1.0],
        )),
        Some(d) => mast(&d, DERRICK, [0.0, -r - 1.4], h, links, joints),
    }
    // The rack: its frame on the pitch line at the derrick base; its teeth (the mesh frame of
    // `gear::geometry`) centred at mid-height.
    let mut rack = frame(RACK);
    shape(
        &mut rack,
        "rack_teeth",
        pose([0.0, 0.0, h / 2.0], MESH_FRAME_RPY),
        mesh(RACK_MESH),
        STEEL,
    );
    links.push(rack);
    joints.push(joint(
        "rack_mount",
        JointType::Fixed,
        DERRICK,
        RACK,
        xyz(0.0, -r, 0.0),
        [0.0, 0.0, 1.0],
    ));
    // The carriage: the travelling mass less the pinions', its frame on pinion 1's axis.
    let plate = [0.1, 2.0 * r + 0.4, span + 2.0 * g.tip_radius() + 0.4];
    let plate_at = xyz(-(0.5 * b + 0.1), WELL_OFFSET / 2.0, span / 2.0);
    let mut carriage = massive(
        CARRIAGE,
        rig.carriage_mass(),
        plate_at.clone(),
        box_inertia(rig.carriage_mass(), plate),
    );
    shape(
        &mut carriage,
        "carriage_plate",
        plate_at,
        cuboid(plate[0], plate[1], plate[2]),
        CARRIAGE_PAINT,
    );
    // The hydraulic motors' housings, coaxial with their pinions on the other side.
    for k in 1..=rig.pinions {
        shape(
            &mut carriage,
            &format!("motor_{k}"),
            pose(
                [0.5 * b + 0.3, 0.0, f64::from(k - 1) * rig.pinion_spacing],
                [0.0, std::f64::consts::FRAC_PI_2, 0.0],
            ),
            cylinder(0.8 * g.root_radius(), 0.5),
            MOTOR_PAINT,
        );
    }
    links.push(carriage);
    joints.push(Joint {
        limit: limits(-h / 2.0, h / 2.0),
        mimic: Some(Mimic {
            joint: pinion_joint(1),
            multiplier: Some(r),
            offset: None,
        }),
        ..joint(
            CARRIAGE_GUIDE,
            JointType::Prismatic,
            RACK,
            CARRIAGE,
            xyz(0.0, r, h / 2.0),
            [0.0, 0.0, 1.0],
        )
    });
    let solid = rig.pinion_solid();
    for k in 1..=rig.pinions {
        let mut gear_link = massive(
            &pinion(k),
            solid.mass,
            xyz(0.0, 0.0, 0.0),
            [
                solid.axial_inertia,
                solid.transverse_inertia,
                solid.transverse_inertia,
            ],
        );
        shape(
            &mut gear_link,
            "pinion_teeth",
            pose([0.0; 3], MESH_FRAME_RPY),
            mesh(PINION_MESH),
            STEEL,
        );
        links.push(gear_link);
        joints.push(Joint {
            mimic: (k > 1).then(|| Mimic {
                joint: pinion_joint(1),
                multiplier: Some(1.0),
                offset: None,
            }),
            ..joint(
                &pinion_joint(k),
                JointType::Continuous,
                CARRIAGE,
                &pinion(k),
                xyz(0.0, 0.0, f64::from(k - 1) * rig.pinion_spacing),
                [1.0, 0.0, 0.0],
            )
        });
    }
    // The top drive hangs below the carriage over the well; its mass is part of the carriage's.
    let mut top_drive = frame(TOP_DRIVE);
    shape(
        &mut top_drive,
        "top_drive_housing",
        xyz(0.0, 0.0, 0.75),
        cuboid(1.0, 1.0, 1.5),
        DARK,
    );
    links.push(top_drive);
    joints.push(joint(
        "top_drive_mount",
        JointType::Fixed,
        CARRIAGE,
        TOP_DRIVE,
        xyz(0.0, WELL_OFFSET, -2.5),
        [0.0, 0.0, 1.0],
    ));
}

/// The rig as a urdf-rs [`Robot`] (see the module doc): the rig generated from the parameters,
/// or the links and joints of its own URDF ([`RigParams::urdf`]) with the derrick set by the
/// fidelity, and below its `top_drive` the drillstring.
pub fn rig_robot(rig: &RigParams, string: &Drillstring) -> Result<Robot, PrototypeError> {
    rig.validate()?;
    validate_string(string)?;
    let mut robot = match &rig.urdf {
        None => rig_only_robot(rig),
        Some(path) => {
            let mut robot = read_robot(path)?;
            set_derrick(&mut robot, rig).map_err(|kind| UrdfError {
                file: path.clone(),
                kind,
            })?;
            robot
        }
    };
    string_links(string, &mut robot.links, &mut robot.joints);
    Ok(robot)
}

/// The generated rig without a drillstring.
fn rig_only_robot(rig: &RigParams) -> Robot {
    let mut links = Vec::new();
    let mut joints = Vec::new();
    rig_links(rig, &mut links, &mut joints);
    Robot {
        name: "rackdrill_rig".to_owned(),
        version: None,
        links,
        joints,
        materials: Vec::new(),
    }
}

/// A rig URDF's derrick as the fidelity has it: `derrick_base` fixed for a rigid derrick, or the
/// mast as a chain of [`DerrickParams::links`] nodes on prismatic joints along z from the world
/// to the file's derrick link ([`mast`]), which becomes the top node. The derrick's model is the
/// fidelity's choice, not the file's.
fn set_derrick(robot: &mut Robot, rig: &RigParams) -> Result<(), UrdfErrorKind> {
    use names::*;
    let at = robot
        .joints
        .iter()
        .position(|j| j.name == DERRICK_BASE)
        .ok_or_else(|| UrdfErrorKind::NotARig {
            element: "joint",
            name: DERRICK_BASE.to_owned(),
            reason: "missing: the derrick's joint to the world".to_owned(),
        })?;
    match rig.derrick {
        None => robot.joints[at].joint_type = JointType::Fixed,
        Some(d) => {
            let base = robot.joints.remove(at);
            let top = base.child.link;
            let link = robot.links.iter_mut().find(|l| l.name == top);
            let mut xy = [0.0, 0.0];
            if let Some(l) = link {
                xy = [l.inertial.origin.xyz.0[0], l.inertial.origin.xyz.0[1]];
                l.inertial = derrick_inertial(rig, d, xyz(xy[0], xy[1], rig.rack_length));
            }
            let (mut links, mut joints) = (Vec::new(), Vec::new());
            mast(&d, &top, xy, rig.rack_length, &mut links, &mut joints);
            robot.links.extend(links);
            robot.joints.extend(joints);
        }
    }
    Ok(())
}

/// The mast's nodes below its top link `top` and their joints (`DerrickParams`): `mast_node_k`
/// (k = 1..N-1) of mass `m_d / N` at height `k L / N` over `(x, y) = xy`, each drawn as a bracing
/// frame of the 2.4 m square mast; `derrick_base` from the world to node 1 and `mast_element_k`
/// from node k-1 to node k (node N = `top`), prismatic along z with every frame at the base
/// (the elements' rest lengths are the force elements', `PrototypeModel`), limits of +-1 m that a
/// mast deflecting by millimetres never reaches.
fn mast(
    d: &DerrickParams,
    top: &str,
    xy: [f64; 2],
    height: f64,
    links: &mut Vec<Link>,
    joints: &mut Vec<Joint>,
) {
    use names::*;
    let n = d.links;
    let dl = height / n as f64;
    let name = |k: usize| {
        if k == n { top.to_owned() } else { mast_node(k) }
    };
    for k in 1..n {
        let m = d.node_mass(k);
        let z = k as f64 * dl;
        let mut node = massive(
            &mast_node(k),
            m,
            xyz(xy[0], xy[1], z),
            box_inertia(m, [2.4, 2.4, dl]),
        );
        shape(
            &mut node,
            &format!("mast_brace_{k}"),
            xyz(xy[0], xy[1], z),
            cuboid(2.4, 2.4, 0.1),
            MAST,
        );
        links.push(node);
    }
    for k in 1..=n {
        let (joint_name, parent) = if k == 1 {
            (DERRICK_BASE.to_owned(), WORLD.to_owned())
        } else {
            (mast_element(k), name(k - 1))
        };
        joints.push(Joint {
            limit: limits(-1.0, 1.0),
            ..joint(
                &joint_name,
                JointType::Prismatic,
                &parent,
                &name(k),
                xyz(0.0, 0.0, 0.0),
                [0.0, 0.0, 1.0],
            )
        });
    }
}

/// The derrick link's `<inertial>`: the mast's top node, mass `m_d / 2N` at `com`, with the
/// tensor of the mast's 2.4 m square envelope over one element's length (its rotations are locked
/// in the axial prototype, so the tensor does not enter).
fn derrick_inertial(rig: &RigParams, d: DerrickParams, com: Pose) -> Inertial {
    let m = d.node_mass(d.links);
    massive(
        names::DERRICK,
        m,
        com,
        box_inertia(m, [2.4, 2.4, rig.rack_length / d.links as f64]),
    )
    .inertial
}

/// The drillstring's links and joints below the rig's `top_drive` (see the module doc).
fn string_links(string: &Drillstring, links: &mut Vec<Link>, joints: &mut Vec<Joint>) {
    use names::*;
    let elements = StringElements::of(string);
    let dl = elements.element_length;
    let n = string.elements;
    // Node k: a tube of its lumped mass, with the pipe body's polar inertia `rho J_p l_k` as izz
    // (the tool joints' mass is axial mass only, `StringElements::element_polar_inertia`); drawn
    // as the pipe it lumps: the half elements on either side of it.
    let node = |k: usize| {
        let lump = elements.lumped_length(k);
        let mut inertia = tube_inertia(elements.node_mass(k), string.pipe_od, string.pipe_id, lump);
        inertia[2] = elements.element_polar_inertia * lump / dl;
        let mut l = massive(
            &pipe_node(k),
            elements.node_mass(k),
            xyz(0.0, 0.0, 0.0),
            inertia,
        );
        let (below, above) = (
            if k < n { dl / 2.0 } else { 0.0 },
            if k > 0 { dl / 2.0 } else { 0.0 },
        );
        shape(
            &mut l,
            "pipe",
            xyz(0.0, 0.0, (above - below) / 2.0),
            cylinder(string.pipe_od / 2.0, above + below),
            STEEL,
        );
        l
    };
    links.push(node(0));
    let top = xyz(0.0, 0.0, 0.0);
    joints.push(match string.top_connection {
        TopConnection::Rigid => joint(
            PIPE_TOP,
            JointType::Fixed,
            TOP_DRIVE,
            &pipe_node(0),
            top,
            [0.0, 0.0, 1.0],
        ),
        TopConnection::Compliant { .. } => Joint {
            limit: limits(-1.0, 1.0),
            ..joint(
                PIPE_TOP,
                JointType::Prismatic,
                TOP_DRIVE,
                &pipe_node(0),
                top,
                [0.0, 0.0, 1.0],
            )
        },
    });
    for k in 1..=n {
        links.push(node(k));
        joints.push(Joint {
            // Non-binding: an element can neither pass through its neighbour nor double in length.
            limit: limits(-dl, dl),
            ..joint(
                &pipe_element(k),
                JointType::Prismatic,
                &pipe_node(k - 1),
                &pipe_node(k),
                xyz(0.0, 0.0, -dl),
                [0.0, 0.0, 1.0],
            )
        });
    }
    let below_bha = xyz(0.0, 0.0, -string.bha_length / 2.0);
    let mut bha = massive(
        BHA,
        string.bha_mass,
        below_bha.clone(),
        tube_inertia(
            string.bha_mass,
            string.bha_od,
            elements.bha_id,
            string.bha_length,
        ),
    );
    shape(
        &mut bha,
        "bha_collars",
        below_bha,
        cylinder(string.bha_od / 2.0, string.bha_length),
        DARK,
    );
    links.push(bha);
    joints.push(joint(
        "bha_mount",
        JointType::Fixed,
        &pipe_node(n),
        BHA,
        xyz(0.0, 0.0, 0.0),
        [0.0, 0.0, 1.0],
    ));
}

/// The rig URDF text (urdf-rs's writer).
pub fn rig_urdf(rig: &RigParams, string: &Drillstring) -> Result<String, PrototypeError> {
    let robot = rig_robot(rig, string)?;
    urdf_rs::write_to_string(&robot).map_err(|e| PrototypeError::UrdfWrite(e.to_string()))
}

/// File name of the rig URDF in a folder written by [`rig_files`].
pub const URDF_FILE: &str = "rig.urdf";

/// The rig URDF and the meshes it names, as `(path relative to the folder, text)`: what
/// `rackdrill urdf --out DIR` writes and `urdf/` ships.
pub fn rig_files(
    rig: &RigParams,
    string: &Drillstring,
) -> Result<Vec<(&'static str, String)>, PrototypeError> {
    let mut files = vec![(URDF_FILE, rig_urdf(rig, string)?)];
    files.extend(rig_meshes(rig));
    Ok(files)
}

/// A rig of one's own as URDF (`docs/urdf.md`, "A rig of your own"): the rig generated from the
/// parameters, without a drillstring, and the `<rackdrill version="1">` element with what URDF
/// has no element for, taken from the scenario: its `[gear]` geometry, its motors and its
/// derrick's section. A scenario whose `rig.urdf` names the file reads them back.
pub fn rig_only_urdf(rig: &RigParams, s: &Scenario) -> Result<String, PrototypeError> {
    rig.validate()?;
    let g = s.gear.as_ref().ok_or(PrototypeError::Parameter {
        name: "gear",
        value: f64::NAN,
        reason: "a rig of one's own needs the scenario's [gear] table (the rig URDF's tooth geometry)",
    })?;
    let text = urdf_rs::write_to_string(&rig_only_robot(rig))
        .map_err(|e| PrototypeError::UrdfWrite(e.to_string()))?;
    let d = &s.rig.derrick;
    let extension = format!(
        "  <rackdrill version=\"1\">\n    <gear module=\"{}\" pinion_teeth=\"{}\" pressure_angle_deg=\"{}\" face_width=\"{}\" addendum_coeff=\"{}\" dedendum_coeff=\"{}\" backlash=\"{}\" rack_length=\"{}\"/>\n    <motors torque_max=\"{}\" time_constant=\"{}\"/>\n    <derrick height=\"{}\" legs=\"{}\" leg_area=\"{}\" elastic_modulus=\"{}\" density=\"{}\" mass_factor=\"{}\"/>\n  </rackdrill>\n",
        g.module,
        g.pinion_teeth,
        g.pressure_angle_deg,
        g.face_width,
        g.addendum_coeff,
        g.dedendum_coeff,
        g.backlash,
        g.rack_length,
        s.rig.motor_torque_max,
        s.rig.motor_time_constant,
        d.height,
        d.legs,
        d.leg_area,
        d.elastic_modulus,
        d.density,
        d.mass_factor,
    );
    let end = text
        .rfind("</robot>")
        .ok_or_else(|| PrototypeError::UrdfWrite("no </robot> in the written URDF".into()))?;
    Ok(format!("{}{extension}{}", &text[..end], &text[end..]))
}

/// The rig as the viewer draws it (`docs/viewer.md`, "The rig from its URDF"): the rig's URDF
/// without a drillstring, and the bytes of every mesh file it names, by the name it gives.
#[derive(Debug, Clone)]
pub struct RigDrawing {
    /// The rig's links and joints (the generated rig's, or those of the file `rig.urdf` names).
    pub robot: Robot,
    /// The same, validated: the kinematic tree the viewer poses the links on.
    pub tree: KinematicTree,
    /// `(filename as the URDF writes it, file contents)` for each mesh the robot names.
    pub meshes: Vec<(String, Vec<u8>)>,
    /// The gear the pinions and the rack are cut to.
    pub gear: GearGeometry,
}

/// The drawing of `rig`: the generated rig with the meshes [`rig_meshes`] writes, or the rig of
/// its own URDF with its mesh files read from beside it (a missing one is an error naming it).
pub fn rig_drawing(rig: &RigParams) -> Result<RigDrawing, PrototypeError> {
    let Some(path) = &rig.urdf else {
        let robot = rig_only_robot(rig);
        return Ok(RigDrawing {
            tree: tree_of(&robot, std::path::Path::new("the generated rig URDF"))?,
            robot,
            meshes: rig_meshes(rig)
                .into_iter()
                .map(|(name, text)| (name.to_owned(), text.into_bytes()))
                .collect(),
            gear: rig.gear,
        });
    };
    let robot = read_robot(path)?;
    let dir = path.parent().unwrap_or(std::path::Path::new(""));
    let meshes = named_meshes(&robot)
        .into_iter()
        .map(|(link, filename)| {
            let bytes = std::fs::read(dir.join(filename)).map_err(|e| UrdfError {
                file: path.clone(),
                kind: UrdfErrorKind::NotARig {
                    element: "link",
                    name: link.to_owned(),
                    reason: format!("its mesh `{filename}` cannot be read: {e}"),
                },
            })?;
            Ok((filename.to_owned(), bytes))
        })
        .collect::<Result<Vec<_>, UrdfError>>()?;
    Ok(RigDrawing {
        tree: tree_of(&robot, path)?,
        robot,
        meshes,
        gear: rig.gear,
    })
}

/// The meshes a rig URDF names, as `(relative path, OBJ text)`: the pinion in its gear frame and
/// the rack in its mesh frame ([`GearGeometry::pinion_mesh`], [`GearGeometry::rack_mesh`]).
pub fn rig_meshes(rig: &RigParams) -> Vec<(&'static str, String)> {
    let g = &rig.gear;
    let about = format!(
        "rackdrill: module {} m, {} teeth, pressure angle {} deg, face width {} m, backlash {} m",
        g.module,
        g.teeth,
        g.pressure_angle.to_degrees(),
        g.face_width,
        g.backlash
    );
    vec![
        (
            PINION_MESH,
            g.pinion_mesh()
                .to_obj(&format!("pinion, gear frame (axis z)\n{about}")),
        ),
        (
            RACK_MESH,
            g.rack_mesh(RACK_BAR_MODULES * g.module)
                .to_obj(&format!("rack, mesh frame (x along the rack)\n{about}")),
        ),
    ]
}

impl RigParams {
    /// The reference rig of `docs/prototype.md`: a 40 t travelling assembly (000 Table 1,
    /// 30-50 t) on 8 pinions of the reference gear (0.25 m pitch radius, `docs/gears.md`)
    /// 8 1/8 pitches apart, a 45 m rack and a rigid derrick.
    pub fn reference() -> Self {
        let gear = GearGeometry {
            rack_length: 45.0,
            ..GearGeometry::reference()
        };
        Self {
            top_drive_mass: 40_000.0,
            pinions: 8,
            pitch_radius: gear.pitch_radius(),
            pinion_spacing: SPACING_PITCHES * gear.pitch(),
            gear,
            rack_length: 45.0,
            derrick: None,
            urdf: None,
        }
    }

    /// One steel pinion's mass properties ([`GearGeometry::pinion_solid`] at
    /// [`PINION_DENSITY`]).
    pub fn pinion_solid(&self) -> PinionSolid {
        self.gear.pinion_solid(PINION_DENSITY)
    }

    /// The carriage link's mass: the travelling assembly less its pinions (kg).
    pub fn carriage_mass(&self) -> f64 {
        self.top_drive_mass - f64::from(self.pinions) * self.pinion_solid().mass
    }
}

/// The reference string of `docs/prototype.md` in `elements` elements: 3000 m of 5 in
/// 19.5 lb/ft drill pipe (OD 0.127 m, ID 0.1086 m, 33.6 kg/m with tool joints, E 207 GPa,
/// G 79.6 GPa as the shipped scenarios' `shear_modulus`, steel 7850 kg/m^3) and a 20 t BHA
/// (000 Table 1, 15-30 t), rigidly tied to the top drive, lumped masses.
pub fn reference_drillstring(elements: usize) -> Drillstring {
    Drillstring {
        pipe_od: 0.127,
        pipe_id: 0.1086,
        elastic_modulus: 207e9,
        shear_modulus: 7.96e10,
        density: 7850.0,
        linear_mass: 33.6,
        length: 3000.0,
        bha_mass: 20_000.0,
        bha_length: 200.0,
        bha_od: 0.2032,
        elements,
        mass_model: MassModel::Lumped,
        top_lump_mass: 0.0,
        top_connection: TopConnection::Rigid,
    }
}
