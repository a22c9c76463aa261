//! The prototype's model: rig URDF + parameters compiled once into an immutable
//! [`PrototypeModel`] (after MuJoCo's `mjModel` and Drake's system): the kinematic tree, the
//! axial bodies and force-element constants, the body indices, the gear drive and the numerical
//! settings. A run advances a [`super::state::PrototypeState`] made from it (the rapier sets,
//! time, controller, motor and gear states); the stepper is [`super::step`].
//!
//! Every body of the rig and string translates along z only (the URDF's prismatic joints
//! along z are realised as locked axes, `docs/urdf.md`), so every force element is a scalar
//! force along z. The elements (`docs/prototype.md`, "Force elements", for the equations and
//! their sources): gravity `-m g`; buoyancy `rho_mud g m_s / rho_steel` on the submerged steel
//! mass `m_s` (000 Table 1, `F_b = rho_mud g V_pipe`); linear viscous drag `-c v` per node
//! (000 §2.2, `C_p`, `C_b`, lumped `c' dl` per node); axial spring-dampers between bodies
//! (`T = k e + c edot`, `k_e = E A / dl`); URDF `<dynamics damping>` on prismatic joints; the
//! pinion force of the motors on the carriage and its reaction on the rack. The pipe nodes below
//! the top also turn about z, with torsional elements `GJ/dl` between them ([`super::torsion`]).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use rapier3d_f64::prelude::*;

use super::drawworks::{DrawworksDrive, Drum};
use super::error::{PrototypeError, UrdfError};
use super::gear_drive::{CarriageStart, GearDrive, GearParams, PinionLayout, motor_senses};
use super::settings::Settings;
use super::string::StringElements;
use super::torsion::{Torsion, TorsionParams};
use super::urdf_gen::{RigParams, names, reference_drillstring, rig_urdf};
use super::urdf_loader::{JointRealisation, KinematicTree, MimicMode, build_rapier, parse_str};
use crate::analytical::driven::VelocityLoop;
use crate::scenario::{Drillstring, Operation, TopConnection};

/// Drilling fluid (maps to the scenario's `mud`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MudParams {
    /// Mud density (kg/m^3).
    pub density: f64,
    /// Axial drag per metre of pipe per unit velocity c' (N s/m^2).
    pub pipe_drag_per_length: f64,
    /// Axial drag on the BHA per unit velocity C_b (N s/m).
    pub bha_drag: f64,
}

/// Hydraulic motors at the pinions and their controller (maps to the scenario's `rig` motor
/// fields; the controller gains are [`MotorParams::VELOCITY_GAIN`] and
/// [`MotorParams::INTEGRAL_GAIN`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorParams {
    /// Largest torque of one motor at its pinion (N m).
    pub torque_max: f64,
    /// First-order lag of the torque (s).
    pub time_constant: f64,
    /// Motors engaged (1..=pinions).
    pub engaged: u32,
    /// Velocity-loop gain K_v (1/s) of the velocity controller.
    pub velocity_gain: f64,
    /// Integral gain K_i (1/s^2) of the velocity controller, on the integrated velocity error;
    /// 0: a proportional loop.
    pub integral_gain: f64,
}

/// How the carriage is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// Ideal actuator: the carriage follows the reference motion exactly (a kinematic body);
    /// the pinion force it takes is reported. This is the rigid, lossless drive of the
    /// analytical models.
    Prescribed,
    /// Hydraulic motors with a torque limit and a first-order lag, commanded by the controller.
    Motors(MotorParams),
    /// A drawworks (`docs/rigs.md`): the carriage hangs from the wire rope wound by the drum on
    /// its motors (`super::drawworks`).
    Drawworks(DrawworksDrive),
}

/// Everything the prototype needs, in SI units (the scenario maps 1:1 onto it).
#[derive(Debug, Clone, PartialEq)]
pub struct PrototypeParams {
    /// Hoisting system.
    pub rig: RigParams,
    /// Drillstring, the scenario's (built lumped whatever its `mass_model`).
    pub string: Drillstring,
    /// Axial damping of one pipe element c_e (N s/m); material damping, 0 for none.
    pub element_damping: f64,
    /// Drilling fluid; `None`: the string hangs in air.
    pub mud: Option<MudParams>,
    /// Drive.
    pub drive: Drive,
    /// What the rig does, the scenario's operation; `None`: the carriage is held still (the
    /// string released from rest).
    pub operation: Option<Operation>,
    /// Gravity g (m/s^2).
    pub gravity: f64,
    /// Initial state of the string.
    pub start: Start,
    /// Compliant pinion-rack coupling (`mesh_spring` or `tooth_contact`); `None`: rigid (the
    /// URDF mimic). Needs the motor drive.
    pub gear: Option<GearParams>,
    /// Top-drive rotation and bit torque (default: none, the string does not turn).
    pub torsion: TorsionParams,
    /// Numerical settings (substep, mesh subcycles, pair cache, tolerances).
    pub settings: Settings,
}

/// Initial state of the string (the rig starts at its zero configuration, at rest).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// Every element at its natural length, at rest: the string is then released.
    Unstretched,
    /// Hanging at rest in static equilibrium under gravity and buoyancy (the analytical models'
    /// initial state); motors start at the holding torque.
    StaticEquilibrium,
}

/// A body that translates along z.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxialBody {
    pub handle: RigidBodyHandle,
    /// z of the body origin at the zero configuration (m).
    pub z0: f64,
    /// Mass, reflected masses included (kg).
    pub mass: f64,
    /// Mass under gravity (reflected inertia has none) (kg).
    pub weight_mass: f64,
    /// Submerged steel mass (kg): buoyancy `rho_mud g m_s / rho_steel`.
    pub submerged_mass: f64,
    /// Viscous drag coefficient (N s/m).
    pub drag: f64,
}

/// Coulomb friction between two axial bodies (indices into the body list) on an axis-locked
/// joint, its `<dynamics friction>` (N).
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxialFriction {
    pub parent: usize,
    pub child: usize,
    pub force: f64,
}

/// A spring-damper between two axial bodies (indices into the body list), the parent above.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxialSpring {
    pub parent: usize,
    pub child: usize,
    /// Separation `z_parent - z_child` at which the tension is zero (m).
    pub rest: f64,
    /// Stiffness (N/m).
    pub stiffness: f64,
    /// Damping (N s/m).
    pub damping: f64,
}

/// The compiled prototype: everything that does not change while it runs (read-only once
/// built; [`PrototypeModel::params`], [`PrototypeModel::substep`]).
#[derive(Debug, Clone)]
pub struct PrototypeModel {
    /// Parameters it was built from.
    pub(crate) params: PrototypeParams,
    /// String substep h (s), from [`Settings::string_substep`].
    pub(crate) substep: f64,
    /// The string's element quantities.
    pub(crate) elements: StringElements,
    /// The validated kinematic tree and the file it came from: each state builds its rapier
    /// sets from it ([`PrototypeModel::initial_world`]).
    tree: KinematicTree,
    file: PathBuf,
    /// Rapier's integration parameters of every state's world.
    integration: IntegrationParameters,
    pub(crate) bodies: Vec<AxialBody>,
    pub(crate) springs: Vec<AxialSpring>,
    /// Index (into `springs`) of the element under the pipe top: its tension enters the hook load.
    pub(crate) top_element: usize,
    /// Body index of the carriage (top drive), the BHA, the pipe top (node 0), the derrick.
    pub(crate) carriage: usize,
    pub(crate) bha: usize,
    pub(crate) pipe_top: usize,
    pub(crate) rack: usize,
    /// Pipe mass lumped in node 0 (kg), for the hook load.
    pub(crate) pipe_top_mass: f64,
    /// Drag on node 0 (N s/m), for the hook load.
    pub(crate) pipe_top_drag: f64,
    /// Carriage travel allowed from its start position, from the `carriage_guide` limits (m):
    /// the carriage's stops (`step.rs`).
    pub(crate) travel: [f64; 2],
    /// z of each body at the start (m): the static equilibrium, or the zero configuration.
    pub(crate) start_z: Vec<f64>,
    /// The carriage is a kinematic body (the ideal drive or the gear subsystem moves it).
    pub(crate) kinematic_carriage: bool,
    /// `1 / m` of each body that the forces move, 0 for the fixed ground and a kinematic
    /// carriage (kg^-1).
    pub(crate) inverse_mass: Vec<f64>,
    /// Coulomb friction on the carriage's travel along the rack (N): `carriage_guide`'s and the
    /// rigidly eliminated pinions' joints' (`<dynamics friction>`); 0 where the gear subsystem
    /// carries them.
    pub(crate) guide_friction: f64,
    /// Coulomb friction of the other axis-locked joints.
    pub(crate) frictions: Vec<AxialFriction>,
    /// Body indices of the mast's nodes from the base up, the top node (the rack's body) last;
    /// empty for a rigid derrick.
    pub(crate) mast: Vec<usize>,
    /// Height along the mast of the pinion row's centre at the start (m): where the pinions'
    /// reaction enters the mast through the rack ([`PrototypeModel::rail`]).
    pub(crate) rail_start: f64,
    /// The sense of each pinion's motor, +1 or -1 (`gear_drive::motor_senses`, the URDF's joint
    /// axes); empty without motors.
    pub(crate) motor_senses: Vec<f64>,
    /// The gear subsystem of a compliant coupling, built preloaded by the forces at the start.
    pub(crate) gear: Option<GearDrive>,
    /// The string's torsion.
    pub(crate) torsion: Torsion,
}

fn positive(name: &'static str, value: f64) -> Result<(), PrototypeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PrototypeError::Parameter {
            name,
            value,
            reason: "must be positive",
        })
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<(), PrototypeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(PrototypeError::Parameter {
            name,
            value,
            reason: "must be non-negative",
        })
    }
}

impl PrototypeParams {
    /// The rigid coupling's realisation: where the motors drive the pinions through a rigid
    /// mesh ([`Drive::Motors`] without a gear subsystem) the pinions turn with the carriage and
    /// their rotary inertia is reflected onto its travel ([`MimicMode::Rigid`], `N J / r^2`);
    /// otherwise the carriage is moved kinematically or by the gear subsystem, and its pinions
    /// are mass that translates with it ([`MimicMode::Translational`], 000's travelling
    /// assembly).
    pub fn mimic_mode(&self) -> MimicMode {
        match self.drive {
            Drive::Motors(_) if self.gear.is_none() => MimicMode::Rigid,
            _ => MimicMode::Translational,
        }
    }

    fn validate(&self) -> Result<(), PrototypeError> {
        non_negative("element_damping", self.element_damping)?;
        non_negative("gravity", self.gravity)?;
        if let Some(m) = &self.mud {
            non_negative("mud.density", m.density)?;
            non_negative("mud.pipe_drag_per_length", m.pipe_drag_per_length)?;
            non_negative("mud.bha_drag", m.bha_drag)?;
        }
        if let Drive::Motors(m) = &self.drive {
            positive("motors.torque_max", m.torque_max)?;
            positive("motors.time_constant", m.time_constant)?;
            positive("motors.velocity_gain", m.velocity_gain)?;
            non_negative("motors.integral_gain", m.integral_gain)?;
            if m.engaged == 0 || m.engaged > self.rig.pinions {
                return Err(PrototypeError::Parameter {
                    name: "motors.engaged",
                    value: f64::from(m.engaged),
                    reason: "must be between 1 and the number of pinions",
                });
            }
        }
        match self.operation {
            Some(Operation::Tripping {
                hoisting_speed,
                ramp_time,
            }) => {
                non_negative("operation.hoisting_speed", hoisting_speed)?;
                positive("operation.ramp_time", ramp_time)?;
            }
            Some(Operation::ForceControl {
                pinion_force,
                rock_resistance,
            }) => {
                let f0 = pinion_force.at(0.0);
                if !f0.is_finite() {
                    return Err(PrototypeError::Parameter {
                        name: "operation.pinion_force",
                        value: f0,
                        reason: "must be finite",
                    });
                }
                non_negative("operation.rock_resistance", rock_resistance)?;
                if self.drive == Drive::Prescribed {
                    return Err(PrototypeError::Parameter {
                        name: "operation.pinion_force",
                        value: f0,
                        reason: "force control needs motors (drive = motors)",
                    });
                }
            }
            Some(Operation::Drilling {
                push_down_force,
                top_drive_velocity,
                rock_resistance,
                ..
            }) => {
                non_negative("operation.rock_resistance", rock_resistance)?;
                for (name, v) in [
                    ("operation.push_down_force", push_down_force),
                    ("operation.top_drive_velocity", top_drive_velocity),
                ] {
                    if !v.is_finite() {
                        return Err(PrototypeError::Parameter {
                            name,
                            value: v,
                            reason: "must be finite",
                        });
                    }
                }
            }
            None => {}
        }
        if self.gear.is_some() && !matches!(self.drive, Drive::Motors(_)) {
            return Err(PrototypeError::Parameter {
                name: "gear.coupling",
                value: f64::NAN,
                reason: "a compliant pinion-rack coupling needs the motor drive (the ideal drive moves the carriage itself)",
            });
        }
        let s = &self.settings;
        if let Some(h) = s.substep {
            positive("settings.substep", h)?;
        }
        positive("settings.max_substep", s.max_substep)?;
        if !(s.mesh_omega_h > 0.0 && s.mesh_omega_h < 2.0) {
            return Err(PrototypeError::Parameter {
                name: "settings.mesh_omega_h",
                value: s.mesh_omega_h,
                reason: "must be in (0, 2), symplectic Euler's stability limit",
            });
        }
        positive(
            "settings.mesh_linearisation_depth",
            s.mesh_linearisation_depth,
        )?;
        positive("settings.pair_cache.roll", s.pair_cache.roll)?;
        positive("settings.pair_cache.approach", s.pair_cache.approach)?;
        non_negative("settings.stop_clearance", s.stop_clearance)?;
        for (name, v) in [
            ("torsion.top_drive_speed", self.torsion.top_drive_speed),
            ("torsion.bit_torque", self.torsion.bit_torque),
        ] {
            if !v.is_finite() {
                return Err(PrototypeError::Parameter {
                    name,
                    value: v,
                    reason: "must be finite",
                });
            }
        }
        Ok(())
    }
}

impl PrototypeModel {
    /// Generates the rig URDF from the parameters and builds it.
    ///
    /// ```
    /// use rackdrill::prototype::model::{PrototypeModel, PrototypeParams};
    /// use rackdrill::prototype::state::PrototypeState;
    /// let model = PrototypeModel::new(PrototypeParams::reference_tripping(10)).unwrap();
    /// // Ground (world, derrick and rack), carriage (top drive, pinions and node 0 merged),
    /// // pipe nodes 1..10 (the BHA merged into node 10).
    /// assert_eq!(model.body_count(), 12);
    /// // In static equilibrium the hook carries the buoyed weight of pipe and BHA,
    /// // (w L + m_b) g (1 - rho_mud / rho_steel) = 1.004 MN (000 Table 1, `docs/prototype.md`).
    /// let mut state = PrototypeState::new(&model);
    /// state.step(&model).unwrap();
    /// let buoyed = (33.6 * 3000.0 + 20_000.0) * 9.81 * (1.0 - 1200.0 / 7850.0);
    /// assert!((state.hook_load() / buoyed - 1.0).abs() < 1e-6);
    /// ```
    pub fn new(params: PrototypeParams) -> Result<Self, PrototypeError> {
        let urdf = rig_urdf(&params.rig, &params.string)?;
        // Errors in the tree name the rig's own URDF, if it has one.
        let file = params
            .rig
            .urdf
            .clone()
            .unwrap_or_else(|| PathBuf::from("<generated rig>"));
        Self::from_urdf(&urdf, &file, params)
    }

    /// Builds from URDF text (which must hold the rig's named links and joints, see
    /// `docs/urdf.md`) and the parameters the URDF cannot hold.
    pub fn from_urdf(
        urdf: &str,
        file: &Path,
        params: PrototypeParams,
    ) -> Result<Self, PrototypeError> {
        params.validate()?;
        let tree = parse_str(urdf, file)?;
        let rapier = build_rapier(tree.clone(), params.mimic_mode(), file)?;
        let link = |name: &str| {
            rapier
                .tree
                .link(name)
                .ok_or_else(|| PrototypeError::MissingElement {
                    what: "link",
                    name: name.to_owned(),
                })
        };
        let joint = |name: &str| {
            rapier
                .tree
                .joint(name)
                .ok_or_else(|| PrototypeError::MissingElement {
                    what: "joint",
                    name: name.to_owned(),
                })
        };
        // Every moving body must translate along z only.
        for (k, j) in rapier.joints.iter().enumerate() {
            if let JointRealisation::Impulse(_) = j.realisation {
                return Err(PrototypeError::Parameter {
                    name: "urdf",
                    value: k as f64,
                    reason: "the axial prototype needs every moving joint on the z axis (or eliminated by a rigid mimic)",
                });
            }
        }
        let motor_senses = match params.drive {
            Drive::Motors(_) => motor_senses(&rapier.tree).map_err(|kind| UrdfError {
                file: file.to_owned(),
                kind,
            })?,
            Drive::Prescribed | Drive::Drawworks(_) => Vec::new(),
        };
        let s = &params.string;
        let elements = StringElements::of(s);
        let n = s.elements;
        // The axial bodies: every link's body once, in link order.
        let mut handles: Vec<RigidBodyHandle> = Vec::new();
        let mut index: HashMap<RigidBodyHandle, usize> = HashMap::new();
        for &h in &rapier.link_body {
            index.entry(h).or_insert_with(|| {
                handles.push(h);
                handles.len() - 1
            });
        }
        let body_of = |name: &str| -> Result<usize, PrototypeError> {
            Ok(index[&rapier.link_body[link(name)?]])
        };
        let ground = index[&rapier.link_body[rapier.tree.root]];
        let rack = body_of("rack")?;
        let carriage = body_of(names::CARRIAGE)?;
        let pipe_top = body_of(&names::pipe_node(0))?;
        let mut node_body = vec![pipe_top];
        for k in 1..=n {
            node_body.push(body_of(&names::pipe_node(k))?);
        }
        let bha = body_of(names::BHA)?;
        if bha != node_body[n] {
            return Err(PrototypeError::MissingElement {
                what: "fixed joint",
                name: "bha_mount".to_owned(),
            });
        }
        let (pipe_drag, bha_drag) = params
            .mud
            .map_or((0.0, 0.0), |m| (m.pipe_drag_per_length, m.bha_drag));
        let mut bodies: Vec<AxialBody> = handles
            .iter()
            .map(|&h| {
                let b = &rapier.world.bodies[h];
                AxialBody {
                    handle: h,
                    z0: b.translation().z,
                    mass: if b.is_dynamic() { b.mass() } else { 0.0 },
                    weight_mass: 0.0,
                    submerged_mass: 0.0,
                    drag: 0.0,
                }
            })
            .collect();
        // Weight: the URDF masses (reflected inertia has no weight).
        for (l, lk) in rapier.tree.links.iter().enumerate() {
            if let Some(i) = &lk.inertial {
                bodies[index[&rapier.link_body[l]]].weight_mass += i.mass;
            }
        }
        // Fluid on the pipe nodes and the BHA: submerged steel, lumped drag c' l_k.
        for (k, &b) in node_body.iter().enumerate() {
            // The top lump m_p1 is not pipe steel in the mud (as in the analytical chain).
            bodies[b].submerged_mass +=
                elements.node_mass(k) - if k == 0 { s.top_lump_mass } else { 0.0 };
            bodies[b].drag += pipe_drag * elements.lumped_length(k);
        }
        bodies[bha].submerged_mass += s.bha_mass;
        bodies[bha].drag += bha_drag;
        // Springs: the pipe elements, the compliant top, the derrick, and URDF joint damping.
        let mut springs = Vec::new();
        let rest = |a: usize, b: usize, bodies: &[AxialBody]| bodies[a].z0 - bodies[b].z0;
        for k in 1..=n {
            springs.push(AxialSpring {
                parent: node_body[k - 1],
                child: node_body[k],
                rest: rest(node_body[k - 1], node_body[k], &bodies),
                stiffness: elements.element_stiffness,
                damping: params.element_damping,
            });
        }
        let top_element = 0;
        if let TopConnection::Compliant { stiffness, damping } = s.top_connection {
            springs.push(AxialSpring {
                parent: carriage,
                child: pipe_top,
                rest: rest(carriage, pipe_top, &bodies),
                stiffness,
                damping,
            });
        }
        // The mast's beam elements (`DerrickParams`): node k-1 to node k, from the ground to the
        // top node, which carries the rack.
        let mast: Vec<usize> = match params.rig.derrick {
            None => Vec::new(),
            Some(d) => (1..=d.links)
                .map(|k| {
                    if k == d.links {
                        Ok(rack)
                    } else {
                        body_of(&names::mast_node(k))
                    }
                })
                .collect::<Result<_, _>>()?,
        };
        if let Some(d) = params.rig.derrick {
            for (k, &node) in mast.iter().enumerate() {
                let below = if k == 0 { ground } else { mast[k - 1] };
                springs.push(AxialSpring {
                    parent: below,
                    child: node,
                    rest: rest(below, node, &bodies),
                    stiffness: d.element_stiffness(),
                    damping: d.damping,
                });
            }
        }
        let guide_joint = joint(names::CARRIAGE_GUIDE)?;
        // Coulomb friction (`<dynamics friction>`, `gear::rig::friction_impulse`): the guide's on
        // the carriage's travel along the rack (`guide_friction`, with the rigidly eliminated
        // pinions' reflected onto it, `T_f |dq/dq_d|` by virtual work); every other axis-locked
        // joint's between its two bodies; the gear subsystem carries the guide's and the
        // pinions' where it runs.
        let mut guide_friction = 0.0;
        let mut frictions = Vec::new();
        let in_gear = params.gear.is_some();
        for (k, j) in rapier.tree.joints.iter().enumerate() {
            let built = &rapier.joints[k];
            if j.friction > 0.0 {
                match built.realisation {
                    JointRealisation::AxisLocked if k == guide_joint && !in_gear => {
                        guide_friction += j.friction;
                    }
                    JointRealisation::AxisLocked if k == guide_joint => {}
                    JointRealisation::AxisLocked => frictions.push(AxialFriction {
                        parent: index[&built.parent_body],
                        child: index[&built.child_body],
                        force: j.friction,
                    }),
                    JointRealisation::Eliminated { driver, ratio }
                        if driver == guide_joint && !in_gear =>
                    {
                        guide_friction += j.friction * ratio.abs();
                    }
                    _ => {}
                }
            }
            // A joint's damping on the degree of freedom that realises it: its own where it is
            // axis-locked; where a rigid mimic eliminated it, reflected onto the driver as
            // `c (dq/dq_d)^2` (Rayleigh's dissipation `1/2 c qdot^2` with `qdot = ratio qdot_d`,
            // as the inertia is, `docs/urdf.md`), unless the gear subsystem carries the pinions
            // (it damps their joints itself, `gear::rig`).
            let (joint, damping) = match built.realisation {
                JointRealisation::AxisLocked => (built, j.damping),
                JointRealisation::Eliminated { driver, ratio } if !in_gear => {
                    (&rapier.joints[driver], j.damping * ratio * ratio)
                }
                _ => continue,
            };
            if damping > 0.0 {
                springs.push(AxialSpring {
                    parent: index[&joint.parent_body],
                    child: index[&joint.child_body],
                    rest: 0.0,
                    stiffness: 0.0,
                    damping,
                });
            }
        }
        let [lo, hi] = rapier.tree.joints[guide_joint]
            .limits
            .unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
        // The carriage starts at the rack end the operation moves away from (the dynamics do not
        // depend on where along the rack it is), `stop_clearance` inside the stop: the travel
        // allowed from the start.
        let c = params.settings.stop_clearance;
        if c >= hi - lo {
            return Err(PrototypeError::Parameter {
                name: "settings.stop_clearance",
                value: c,
                reason: "must be shorter than the carriage_guide joint's travel (upper - lower)",
            });
        }
        let travel = match params.operation {
            Some(Operation::Tripping { .. }) => [-c, hi - lo - c],
            Some(Operation::Drilling { .. } | Operation::ForceControl { .. }) => [lo - hi + c, c],
            None => [lo, hi],
        };
        // Where along the rack the carriage starts: its frame's zero-configuration height moved
        // to the start the travel implies, plus the pinion row's centre above that frame.
        let poses = rapier.tree.zero_poses();
        let start_offset = match params.operation {
            Some(Operation::Tripping { .. }) => lo + c,
            Some(Operation::Drilling { .. } | Operation::ForceControl { .. }) => hi - c,
            None => 0.0,
        };
        let pinion_heights: Vec<f64> = (1..)
            .map_while(|k| rapier.tree.link(&names::pinion(k)))
            .map(|l| poses[l].translation.z)
            .collect();
        let carriage_z0 = poses[link(names::CARRIAGE)?].translation.z;
        let row_centre = if pinion_heights.is_empty() {
            carriage_z0
        } else {
            pinion_heights.iter().sum::<f64>() / pinion_heights.len() as f64
        };
        let rail_start = row_centre + start_offset;
        let substep = params
            .settings
            .string_substep(&elements, params.element_damping);
        let pipe_top_mass = elements.node_mass(0);
        let pipe_top_drag = pipe_drag * elements.element_length / 2.0;
        let mut start_z: Vec<f64> = bodies.iter().map(|b| b.z0).collect();
        if params.start == Start::StaticEquilibrium {
            // Tension of a string spring = buoyed weight of the bodies below its child,
            // `(m - rho_mud m_s / rho_steel) g`; displacements accumulate downward from the
            // (held) carriage: d_child = d_parent - T / k.
            let rho = params.mud.map_or(0.0, |m| m.density) / s.density;
            let buoyed = |b: &AxialBody| (b.weight_mass - rho * b.submerged_mass) * params.gravity;
            let mut chain: Vec<usize> = Vec::new();
            if matches!(s.top_connection, TopConnection::Compliant { .. }) {
                chain.push(n);
            }
            chain.extend(0..n);
            let mut below: f64 = node_body.iter().skip(1).map(|&b| buoyed(&bodies[b])).sum();
            if chain.len() > n {
                below += buoyed(&bodies[pipe_top]);
            }
            let mut shift = 0.0;
            for &k in &chain {
                let sp = springs[k];
                shift -= below / sp.stiffness;
                start_z[sp.child] = bodies[sp.child].z0 + shift;
                below -= buoyed(&bodies[sp.child]);
            }
            if let Some(d) = params.rig.derrick {
                // Mast element k carries everything on the rack and the nodes from k up: node k
                // sits lower by `sum_{j <= k} C_j / k_e`, and every body on the rack by the top
                // node's drop (the static deflection of the bar under its weight and the rig's
                // load; with N elements the top's is `(m_d g / 2 + F) / k_d`, 000 §2.1's).
                let on_rack: f64 = (0..bodies.len())
                    .filter(|i| *i != ground && !mast.contains(i))
                    .map(|i| buoyed(&bodies[i]))
                    .sum();
                // The rig's load enters at the rail (`rail_weights`, here over the nodes' places
                // in `mast`), shared by the two nodes of the element there: each node's load is
                // its weight and its share; mast element k carries the nodes' loads from k up.
                let places: Vec<usize> = (0..mast.len()).collect();
                let rail = rail_weights(&places, rail_start, params.rig.rack_length);
                let mut load: Vec<f64> = mast.iter().map(|&i| buoyed(&bodies[i])).collect();
                for &(k, w) in rail.iter() {
                    if let Some(k) = k {
                        load[k] += w * on_rack;
                    }
                }
                let mut drops = Vec::with_capacity(mast.len());
                let mut drop = 0.0;
                for (k, &node) in mast.iter().enumerate() {
                    drop += load[k..].iter().sum::<f64>() / d.element_stiffness();
                    drops.push(drop);
                    start_z[node] -= drop;
                }
                // Everything on the rack but the mast moves with the rail.
                let rail_drop = rail_sum(&rail, |k, w| w * drops[k]);
                for (i, z) in start_z.iter_mut().enumerate() {
                    if i != ground && !mast.contains(&i) {
                        *z -= rail_drop;
                    }
                }
            }
        }
        let mut integration = rapier.world.integration_parameters;
        integration.dt = substep;
        // One rapier substep per step: the force elements are re-evaluated every substep.
        integration.num_solver_iterations = 1;
        // No colliders, hence nothing for continuous collision detection to do; turning it off
        // (`max_ccd_substeps = 0`, rapier's global switch) saves its per-body sweep tests,
        // about a quarter of the step (measured with perf at n = 300).
        integration.max_ccd_substeps = 0;
        // The ideal drive moves the carriage; so does the gear subsystem (`step.rs`).
        let kinematic_carriage = params.drive == Drive::Prescribed || params.gear.is_some();
        let inverse_mass = bodies
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let moved = kinematic_carriage && i == carriage;
                if rapier.world.bodies[b.handle].is_dynamic() && !moved {
                    1.0 / b.mass
                } else {
                    0.0
                }
            })
            .collect();
        let torsion = Torsion::new(
            &rapier.world.bodies,
            node_body[1..].iter().map(|&b| bodies[b].handle).collect(),
            &elements,
            params.element_damping,
            params.torsion,
        );
        let mut model = Self {
            substep,
            elements,
            tree,
            file: file.to_owned(),
            integration,
            bodies,
            springs,
            top_element,
            carriage,
            bha,
            pipe_top,
            rack,
            pipe_top_mass,
            pipe_top_drag,
            travel,
            start_z,
            kinematic_carriage,
            inverse_mass,
            guide_friction,
            frictions,
            mast,
            rail_start,
            motor_senses,
            gear: None,
            torsion,
            params,
        };
        model.gear = model.gear_drive()?;
        Ok(model)
    }

    /// The drum of a drawworks drive at the start: with a static start its rope carries the
    /// force elements' resultant on the carriage `-F_c` (its weight and the string's tension),
    /// else nothing.
    pub(crate) fn drum_start(&self) -> Option<Drum> {
        let Drive::Drawworks(d) = self.params.drive else {
            return None;
        };
        let zero = vec![0.0; self.bodies.len()];
        let mut f = vec![0.0; self.bodies.len()];
        self.axial_forces(&self.start_z, &zero, &mut f);
        let w = match self.params.start {
            Start::StaticEquilibrium => -f[self.carriage],
            Start::Unstretched => 0.0,
        };
        Some(d.start(w))
    }

    /// The gear subsystem of a compliant coupling, preloaded by the forces on the carriage at
    /// the start: with a static start the engaged pinions carry `-F_c / N_e` each, `F_c` the
    /// force elements' resultant on the carriage (its weight and the string's tension).
    fn gear_drive(&self) -> Result<Option<GearDrive>, PrototypeError> {
        let (Some(gp), Drive::Motors(m)) = (&self.params.gear, self.params.drive) else {
            return Ok(None);
        };
        let preload = (self.params.start == Start::StaticEquilibrium).then(|| {
            let zero = vec![0.0; self.bodies.len()];
            let mut f = vec![0.0; self.bodies.len()];
            self.axial_forces(&self.start_z, &zero, &mut f);
            (-f[self.carriage] / f64::from(m.engaged), m.engaged)
        });
        let direction = match self.params.operation {
            Some(Operation::Tripping { .. }) => 1.0,
            Some(Operation::Drilling { .. } | Operation::ForceControl { .. }) => -1.0,
            None => 0.0,
        };
        let layout = PinionLayout::of(&self.tree, &gp.mesh.geometry).map_err(|kind| UrdfError {
            file: self.file.clone(),
            kind,
        })?;
        GearDrive::new(
            gp,
            layout,
            self.bodies[self.carriage].mass,
            self.substep,
            CarriageStart {
                preload,
                direction,
                stops: self.travel,
            },
            &self.params.settings,
        )
        .map(Some)
    }

    /// The force elements along z on every body, into `f` (N), for positions `z` (m) and
    /// velocities `v` (m/s): gravity, buoyancy and drag per body, then the spring-dampers
    /// `T = k e + c edot` (module doc, `docs/prototype.md` "Force elements"). Returns the
    /// tension of the element under the pipe top (N), the hook load's main term.
    ///
    /// Sources: 000 Table 1 (buoyancy), 000 §2.2 (drag `C_p`, `C_b`, element springs `EA/dl`), 000
    /// §2.1 (the mast's elements, `n_legs E A / L` over N links).
    pub(crate) fn axial_forces(&self, z: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        let g = self.params.gravity;
        let (rho_mud, rho_steel) = (
            self.params.mud.map_or(0.0, |m| m.density),
            self.params.string.density,
        );
        for (i, b) in self.bodies.iter().enumerate() {
            f[i] = -b.weight_mass * g + rho_mud * g * b.submerged_mass / rho_steel - b.drag * v[i];
        }
        let mut top = 0.0;
        for (k, s) in self.springs.iter().enumerate() {
            let e = (z[s.parent] - z[s.child]) - s.rest;
            let tension = s.stiffness * e + s.damping * (v[s.parent] - v[s.child]);
            f[s.child] += tension;
            f[s.parent] -= tension;
            if k == self.top_element {
                top = tension;
            }
        }
        top
    }

    /// A rapier world at the model's start: the sets built from the kinematic tree, the
    /// static-equilibrium positions, the integration parameters, the kinematic carriage and
    /// the string's free rotations. Every state owns one.
    pub(crate) fn initial_world(&self) -> PhysicsWorld {
        let mut world = build_rapier(self.tree.clone(), self.params.mimic_mode(), &self.file)
            .expect("the model's tree was built once already")
            .world;
        for (b, &z) in self.bodies.iter().zip(&self.start_z) {
            if z != b.z0 {
                let rb = &mut world.bodies[b.handle];
                let mut tr = rb.translation();
                tr.z = z;
                rb.set_translation(tr, true);
            }
        }
        world.integration_parameters = self.integration;
        if self.kinematic_carriage {
            world.bodies[self.bodies[self.carriage].handle]
                .set_body_type(RigidBodyType::KinematicVelocityBased, true);
        }
        self.torsion.free_rotations(&mut world.bodies);
        world
    }

    /// The parameters the model was built from.
    pub fn params(&self) -> &PrototypeParams {
        &self.params
    }

    /// String substep h (s), from [`Settings::string_substep`].
    pub fn substep(&self) -> f64 {
        self.substep
    }

    /// Number of rapier bodies in the model.
    pub fn body_count(&self) -> usize {
        self.bodies.len()
    }

    /// Where the rack meets the mast for the carriage at `travel` (m, from its start): the mast
    /// nodes of the element at the pinion row's height and their weights ([`rail_weights`]).
    pub(crate) fn rail(&self, travel: f64) -> Rail {
        if self.mast.is_empty() {
            return [(Some(self.rack), 1.0), (None, 0.0)];
        }
        rail_weights(
            &self.mast,
            self.rail_start + travel,
            self.params.rig.rack_length,
        )
    }

    /// The lowest natural angular frequency of the assembled mast with a mass `tip` (kg) fixed
    /// to its top node (rad/s): the fixed-free chain of its nodes' masses and its elements'
    /// springs as the model holds them (`lumped_chain::fundamental_mode`); `None` for a rigid
    /// derrick. The carriage braked at the top of the mast is such a mass.
    pub fn mast_mode(&self, tip: f64) -> Option<f64> {
        if self.mast.is_empty() {
            return None;
        }
        let k: Vec<f64> = self
            .mast
            .iter()
            .map(|&node| {
                self.springs
                    .iter()
                    .find(|s| s.child == node)
                    .map_or(0.0, |s| s.stiffness)
            })
            .collect();
        let mut m: Vec<f64> = self.mast.iter().map(|&i| self.bodies[i].mass).collect();
        *m.last_mut().expect("a mast node") += tip;
        Some(super::lumped_chain::fundamental_mode(&k, &m).0)
    }

    /// Engaged motors (all pinions for the ideal drive).
    pub fn engaged(&self) -> u32 {
        match self.params.drive {
            Drive::Motors(m) => m.engaged,
            Drive::Prescribed => self.params.rig.pinions,
            Drive::Drawworks(_) => 0,
        }
    }
}

/// Where the rack meets the mast: two body indices (`None`: the ground) and their weights
/// ([`rail_weights`]).
pub(crate) type Rail = [(Option<usize>, f64); 2];

/// `sum_k g(n_k, w_k)` over the rail's nodes `n_k` and weights `w_k`, the ground's left out: the
/// rail point's displacement, velocity or acceleration from the nodes', its mobility
/// `sum w_k^2 / m_k`.
pub(crate) fn rail_sum(rail: &Rail, g: impl Fn(usize, f64) -> f64) -> f64 {
    rail.iter().filter_map(|&(n, w)| n.map(|n| g(n, w))).sum()
}

/// The reaction on the rack of a force `force` on the carriage (N, up positive): `-w_k force`
/// into each rail node's force in `f` (the ground's share goes to the ground).
pub(crate) fn rail_react(rail: &Rail, f: &mut [f64], force: f64) {
    for &(n, w) in rail {
        if let Some(n) = n {
            f[n] -= w * force;
        }
    }
}

/// The rack fixed along the mast (`docs/prototype.md`, "The mast"): a point at `height` (m) on a
/// mast of `mast.len()` equal elements over `length` (m) moves with the element holding it, by
/// its linear shape functions, `u = (1 - xi) u_k + xi u_{k+1}` with `xi` the point's place along
/// the element, and a force there loads the two nodes with the same weights (virtual work).
/// Node 0 is the ground (`None`); a height outside the mast is clamped to it.
///
/// Source: the two-node bar element's shape functions (the mast's elements are bars, 000 §2.1's
/// legs in parallel).
pub(crate) fn rail_weights(mast: &[usize], height: f64, length: f64) -> Rail {
    let n = mast.len();
    let x = (height / length * n as f64).clamp(0.0, n as f64);
    let k = (x.floor() as usize).min(n - 1);
    let xi = x - k as f64;
    let node = |j: usize| if j == 0 { None } else { Some(mast[j - 1]) };
    [(node(k), 1.0 - xi), (node(k + 1), xi)]
}

impl MudParams {
    /// 1200 kg/m^3 mud of 0.03 Pa s plastic viscosity in an 8 1/2 in (0.2159 m) hole, with the
    /// laminar Couette drag of an axially moving cylinder, `c' = 2 pi mu / ln(r_h / r_o)`
    /// (pipe: 0.355 N s/m^2; BHA, OD 0.2032 m over its 200 m: 622 N s/m).
    pub fn reference() -> Self {
        let couette = |od: f64| 2.0 * std::f64::consts::PI * 0.03 / (0.2159f64 / od).ln();
        Self {
            density: 1200.0,
            pipe_drag_per_length: couette(0.127),
            bha_drag: couette(0.2032) * 200.0,
        }
    }
}

impl MotorParams {
    /// Velocity-loop gain K_v (1/s): [`VelocityLoop::VELOCITY_GAIN`].
    pub const VELOCITY_GAIN: f64 = VelocityLoop::VELOCITY_GAIN;

    /// Integral gain K_i (1/s^2): [`VelocityLoop::INTEGRAL_GAIN`].
    pub const INTEGRAL_GAIN: f64 = VelocityLoop::INTEGRAL_GAIN;

    /// Reference hydraulic motors: 60 kN m per motor at the pinion, 50 ms lag, 6 of 8 engaged
    /// for normal hoisting (the reference hook load plus top drive, 1.4 MN, needs 44 kN m on
    /// each of 8 or 58 kN m on each of 6 at r = 0.25 m), velocity-loop gain
    /// [`MotorParams::VELOCITY_GAIN`].
    pub fn reference() -> Self {
        Self {
            torque_max: 60_000.0,
            time_constant: 0.05,
            engaged: 6,
            velocity_gain: Self::VELOCITY_GAIN,
            integral_gain: Self::INTEGRAL_GAIN,
        }
    }
}

impl PrototypeParams {
    /// The reference rig tripping out at 0.5 m/s after a 1 s ramp, string in `n` elements,
    /// in the reference mud, driven by the reference motors.
    pub fn reference_tripping(n: usize) -> Self {
        Self {
            rig: RigParams::reference(),
            string: reference_drillstring(n),
            element_damping: 0.0,
            mud: Some(MudParams::reference()),
            drive: Drive::Motors(MotorParams::reference()),
            operation: Some(Operation::Tripping {
                hoisting_speed: 0.5,
                ramp_time: 1.0,
            }),
            gravity: 9.81,
            start: Start::StaticEquilibrium,
            gear: None,
            torsion: TorsionParams::default(),
            settings: Settings::default(),
        }
    }
}
