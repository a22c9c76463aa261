//! Builds the virtual prototype: rig URDF + parameters -> rapier world and force elements.
//!
//! Every body of the rig and string translates along z only (the URDF's prismatic joints
//! along z are realised as locked axes, `docs/urdf.md`), so every force element is a scalar
//! force along z. The elements (`docs/prototype.md` for the equations and their sources):
//! gravity `-m g`; buoyancy `rho_mud g m_s / rho_steel` on the submerged steel mass `m_s`
//! (000 Table 1, `F_b = rho_mud g V_pipe`); linear viscous drag `-c v` per node (000 2.2,
//! `C_p`, `C_b`, lumped `c' dl` per node); axial spring-dampers between bodies
//! (`T = k e + c edot`, `k_e = E A / dl`); URDF `<dynamics damping>` on prismatic joints; the
//! pinion force of the motors on the carriage and its reaction on the rack. The pipe nodes below
//! the top also turn about z, with torsional elements `GJ/dl` between them ([`super::torsion`]).

use std::collections::HashMap;
use std::path::Path;

use rapier3d_f64::prelude::*;

use super::error::PrototypeError;
use super::gear_drive::{GearDrive, GearParams};
use super::step::StepState;
use super::torsion::{Torsion, TorsionParams, element_torsional_damping};
use super::urdf_gen::{DerrickParams, RigParams, StringParams, TopJoint, names, rig_urdf};
use super::urdf_loader::{JointRealisation, MimicMode, RapierModel, build_rapier, parse_str};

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

/// Hydraulic motors at the pinions (maps to the scenario's `rig` motor fields).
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
}

/// What the rig does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Operation {
    /// The carriage is held still (the string released from rest).
    Hold,
    /// Tripping out (000 2.2): `v(t) = v_max (1 - cos(pi t / t_ramp)) / 2` for `t < t_ramp`,
    /// then `v_max`, upward.
    Tripping {
        /// v_max (m/s).
        hoisting_speed: f64,
        /// t_ramp (s).
        ramp_time: f64,
    },
    /// Drilling start and forced bit (000 2.3 and "Discussion", as the analytical model): the
    /// top drive moves down at `v_top` (prescribed drive), the push-down force acts down on the
    /// bit and the rock resists with `K_rock ROP`, `ROP` the bit's downward velocity.
    Drilling {
        /// Push-down force F_wob (N, downward), a step at t = 0.
        push_down_force: f64,
        /// Commanded top-drive velocity (m/s, downward).
        top_drive_velocity: f64,
        /// Specific rock resistance K_rock (N s/m).
        rock_resistance: f64,
        /// `F_pinion(t)` replacing the step `F_wob`, if given.
        pinion_force: Option<crate::scenario::ForceProfile>,
    },
    /// Force control: the motors command a net pinion force `F_cmd(t)` on the carriage
    /// (negative = downward), reached along the motors' lag; the rock resists the bit's
    /// downward motion with `F = -K_rock v_bit` (000 "Discussion").
    PushDown {
        /// Commanded net pinion force on the carriage `F_cmd(t)` (N, up positive).
        pinion_force: crate::scenario::ForceProfile,
        /// Specific rock resistance K_rock (N s/m).
        rock_resistance: f64,
    },
}

impl Operation {
    /// Reference velocity and acceleration of the carriage at `t` (velocity-controlled cases).
    pub fn reference(&self, t: f64) -> (f64, f64) {
        use std::f64::consts::PI;
        match *self {
            Operation::Tripping {
                hoisting_speed: v,
                ramp_time: tr,
            } if t < tr => (
                0.5 * v * (1.0 - (PI * t / tr).cos()),
                0.5 * v * PI / tr * (PI * t / tr).sin(),
            ),
            Operation::Tripping { hoisting_speed, .. } => (hoisting_speed, 0.0),
            Operation::Drilling {
                top_drive_velocity, ..
            } => (-top_drive_velocity, 0.0),
            Operation::Hold | Operation::PushDown { .. } => (0.0, 0.0),
        }
    }
}

/// Everything the prototype needs, in SI units (the scenario maps 1:1 onto it).
#[derive(Debug, Clone, PartialEq)]
pub struct PrototypeParams {
    /// Hoisting system.
    pub rig: RigParams,
    /// Drillstring.
    pub string: StringParams,
    /// Axial damping of one pipe element c_e (N s/m); material damping, 0 for none.
    pub element_damping: f64,
    /// Drilling fluid; `None`: the string hangs in air.
    pub mud: Option<MudParams>,
    /// Drive.
    pub drive: Drive,
    /// Operation.
    pub operation: Operation,
    /// Gravity g (m/s^2).
    pub gravity: f64,
    /// Substep h (s); `None`: from the highest natural frequency (`substep_for`).
    pub substep: Option<f64>,
    /// Initial state of the string.
    pub start: Start,
    /// Compliant pinion-rack coupling (`mesh_spring` or `tooth_contact`); `None`: rigid (the
    /// URDF mimic). Needs the motor drive.
    pub gear: Option<GearParams>,
    /// Top-drive rotation and bit torque (default: none, the string does not turn).
    pub torsion: TorsionParams,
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

/// The built prototype.
pub struct Prototype {
    /// Parameters it was built from.
    pub params: PrototypeParams,
    /// The rapier model (URDF tree, world, joint realisations).
    pub rapier: RapierModel,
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
    /// Carriage travel allowed from its start position, from the `carriage_guide` limits (m).
    pub(crate) travel: [f64; 2],
    /// Stepping state.
    pub(crate) state: StepState,
    /// Body positions at the start of the run (m), the origin of the `*_position` channels.
    pub(crate) start_z: Vec<f64>,
    /// Substep (s).
    pub substep: f64,
    /// The gear subsystem of a compliant coupling, built at the first substep (it starts
    /// preloaded by the forces of that instant).
    pub(crate) gear: Option<GearDrive>,
    /// The string's torsion.
    pub(crate) torsion: Torsion,
}

/// Substep from the highest natural frequency of the lumped chain. Its highest mode (neighbours
/// in antiphase) obeys `x'' + beta x' + omega_max^2 x = 0` with `omega_max^2 = 4 k_e/m_e` and
/// `beta = 4 c_e/m_e`. Symplectic Euler (rapier's integrator) on it is stable for
/// `(omega h)^2 + 2 beta h < 4` (the Jury conditions of `l^2 - (2 - beta h - omega^2 h^2) l
/// + 1 - beta h`); `h = min(1 ms, 1/omega_max, 1/beta)` keeps it below 3, and the fundamental's
/// phase error `(omega_1 h)^2/24` below 1e-6 for the reference string. The torsional chain has
/// the same form with `omega_t,max = 2 sqrt(k_t/J_e)` and `beta_t = 4 c_t/J_e`; for steel
/// (`sqrt(G/rho)` = 3184 m/s against the axial `sqrt(EA/w)` = 4580 m/s) it is the slower one and
/// never sets `h`, but it is in the minimum for any other data.
pub fn substep_for(string: &StringParams, element_damping: f64) -> f64 {
    let me = string.linear_mass * string.element_length();
    let omega_max = 2.0 * (string.element_stiffness() / me).sqrt();
    let beta = 4.0 * element_damping / me;
    let je = string.element_polar_inertia();
    let omega_t_max = 2.0 * (string.element_torsional_stiffness() / je).sqrt();
    let beta_t = 4.0 * element_torsional_damping(string, element_damping) / je;
    [omega_max, beta, omega_t_max, beta_t]
        .into_iter()
        .fold(1e-3, |h, rate| h.min(1.0 / rate))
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
            if m.engaged == 0 || m.engaged > self.rig.pinions {
                return Err(PrototypeError::Parameter {
                    name: "motors.engaged",
                    value: f64::from(m.engaged),
                    reason: "must be between 1 and the number of pinions",
                });
            }
        }
        match self.operation {
            Operation::Tripping {
                hoisting_speed,
                ramp_time,
            } => {
                non_negative("operation.hoisting_speed", hoisting_speed)?;
                positive("operation.ramp_time", ramp_time)?;
            }
            Operation::PushDown {
                pinion_force,
                rock_resistance,
            } => {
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
            Operation::Drilling {
                push_down_force,
                top_drive_velocity,
                rock_resistance,
                ..
            } => {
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
            Operation::Hold => {}
        }
        if let Some(g) = &self.gear {
            if !matches!(self.drive, Drive::Motors(_)) {
                return Err(PrototypeError::Parameter {
                    name: "gear.coupling",
                    value: f64::NAN,
                    reason: "a compliant pinion-rack coupling needs the motor drive (the ideal drive moves the carriage itself)",
                });
            }
            positive("gear.pinion_mass", g.pinion_mass)?;
            positive("gear.pinion_inertia", g.pinion_inertia)?;
        }
        if let Some(h) = self.substep {
            positive("substep", h)?;
        }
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

impl Prototype {
    /// Generates the rig URDF from the parameters and builds it.
    pub fn new(params: PrototypeParams) -> Result<Self, PrototypeError> {
        let urdf = rig_urdf(&params.rig, &params.string)?;
        Self::from_urdf(&urdf, Path::new("<generated rig>"), params)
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
        let rapier = build_rapier(tree, MimicMode::Rigid, file)?;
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
        let s = &params.string;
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
        let dl = s.element_length();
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
        // The derrick's distributed weight acts on its coordinate with m_d g / 2 against the
        // inertia m_d / 3 of its URDF link (000 2.1).
        if let Some(d) = params.rig.derrick {
            bodies[rack].weight_mass += d.weight_mass - d.mass;
        }
        // Fluid on the pipe nodes and the BHA: submerged steel, lumped drag c' l_k.
        for (k, &b) in node_body.iter().enumerate() {
            let lumped_length = if k == 0 || k == n { dl / 2.0 } else { dl };
            // The top lump m_p1 is not pipe steel in the mud (as in the analytical chain).
            bodies[b].submerged_mass += s.node_mass(k) - if k == 0 { s.top_lump_mass } else { 0.0 };
            bodies[b].drag += pipe_drag * lumped_length;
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
                stiffness: s.element_stiffness(),
                damping: params.element_damping,
            });
        }
        let top_element = 0;
        if let TopJoint::Compliant { stiffness, damping } = s.top_connection {
            springs.push(AxialSpring {
                parent: carriage,
                child: pipe_top,
                rest: rest(carriage, pipe_top, &bodies),
                stiffness,
                damping,
            });
        }
        if let Some(DerrickParams {
            stiffness, damping, ..
        }) = params.rig.derrick
        {
            springs.push(AxialSpring {
                parent: ground,
                child: rack,
                rest: rest(ground, rack, &bodies),
                stiffness,
                damping,
            });
        }
        for (k, j) in rapier.tree.joints.iter().enumerate() {
            let built = &rapier.joints[k];
            if j.damping > 0.0 && built.realisation == JointRealisation::AxisLocked {
                springs.push(AxialSpring {
                    parent: index[&built.parent_body],
                    child: index[&built.child_body],
                    rest: 0.0,
                    stiffness: 0.0,
                    damping: j.damping,
                });
            }
        }
        let guide = joint(names::CARRIAGE_GUIDE)?;
        let [lo, hi] = rapier.tree.joints[guide]
            .limits
            .unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
        // The carriage starts at the rack end the operation moves away from (the dynamics do not
        // depend on where along the rack it is): the travel allowed from the start.
        let travel = match params.operation {
            Operation::Tripping { .. } => [0.0, hi - lo],
            Operation::Drilling { .. } | Operation::PushDown { .. } => [lo - hi, 0.0],
            Operation::Hold => [lo, hi],
        };
        let substep = params
            .substep
            .unwrap_or_else(|| substep_for(s, params.element_damping));
        let mut rapier = rapier;
        if params.start == Start::StaticEquilibrium {
            // Tension of a string spring = buoyed weight of the bodies below its child,
            // `(m - rho_mud m_s / rho_steel) g`; displacements accumulate downward from the
            // (held) carriage: d_child = d_parent - T / k.
            let rho = params.mud.map_or(0.0, |m| m.density) / s.density;
            let buoyed = |b: &AxialBody| (b.weight_mass - rho * b.submerged_mass) * params.gravity;
            let mut chain: Vec<usize> = Vec::new();
            if matches!(s.top_connection, TopJoint::Compliant { .. }) {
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
                let rb = &mut rapier.world.bodies[bodies[sp.child].handle];
                let mut tr = rb.translation();
                tr.z = bodies[sp.child].z0 + shift;
                rb.set_translation(tr, true);
                below -= buoyed(&bodies[sp.child]);
            }
            if let Some(d) = params.rig.derrick {
                // The derrick spring carries everything on the rack, its own body included:
                // every body but the ground sits lower by `sum buoyed / k_d` (000 2.1, the static
                // deflection).
                let load: f64 = (0..bodies.len())
                    .filter(|&i| i != ground)
                    .map(|i| buoyed(&bodies[i]))
                    .sum();
                let drop = load / d.stiffness;
                for (i, b) in bodies.iter().enumerate() {
                    if i != ground {
                        let rb = &mut rapier.world.bodies[b.handle];
                        let mut tr = rb.translation();
                        tr.z -= drop;
                        rb.set_translation(tr, true);
                    }
                }
            }
        }
        rapier.world.integration_parameters.dt = substep;
        // One rapier substep per step: the force elements are re-evaluated every substep.
        rapier.world.integration_parameters.num_solver_iterations = 1;
        // No colliders, hence nothing for continuous collision detection to do; turning it off
        // (`max_ccd_substeps = 0`, rapier's global switch) saves its per-body sweep tests,
        // about a quarter of the step (measured with perf at n = 300).
        rapier.world.integration_parameters.max_ccd_substeps = 0;
        if params.drive == Drive::Prescribed || params.gear.is_some() {
            // The ideal drive moves the carriage; so does the gear subsystem (`step.rs`).
            rapier.world.bodies[bodies[carriage].handle]
                .set_body_type(RigidBodyType::KinematicVelocityBased, true);
        }
        let torsion = Torsion::new(
            &mut rapier.world.bodies,
            node_body[1..].iter().map(|&b| bodies[b].handle).collect(),
            s,
            params.element_damping,
            params.torsion,
        );
        let pipe_top_mass = s.node_mass(0);
        let state = StepState::new(bodies.len());
        let start_z = bodies
            .iter()
            .map(|b| rapier.world.bodies[b.handle].translation().z)
            .collect();
        Ok(Self {
            params,
            rapier,
            bodies,
            springs,
            top_element,
            carriage,
            bha,
            pipe_top,
            rack,
            pipe_top_mass,
            travel,
            substep,
            state,
            start_z,
            gear: None,
            torsion,
        })
    }

    /// Number of rapier bodies in the model.
    pub fn body_count(&self) -> usize {
        self.rapier.world.bodies.len()
    }

    /// Twists the string at rest: pipe nodes 1..n turned to `angles` (rad, about +z), the top
    /// drive at 0. An initial condition, before the first step.
    pub fn set_twist(&mut self, angles: &[f64]) -> Result<(), PrototypeError> {
        self.torsion
            .set_angles(&mut self.rapier.world.bodies, angles)
    }

    /// Total twist of the string now, top-drive angle minus bit angle (rad).
    pub fn twist(&self) -> f64 {
        self.torsion.twist()
    }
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
    /// Reference hydraulic motors: 60 kN m per motor at the pinion, 50 ms lag, 6 of 8 engaged
    /// for normal hoisting (the reference hook load plus top drive, 1.4 MN, needs 44 kN m on
    /// each of 8 or 58 kN m on each of 6 at r = 0.25 m), velocity-loop gain 5 1/s (a quarter
    /// of the lag's corner frequency, so the loop stays well damped).
    pub fn reference() -> Self {
        Self {
            torque_max: 60_000.0,
            time_constant: 0.05,
            engaged: 6,
            velocity_gain: 5.0,
        }
    }
}

impl PrototypeParams {
    /// The reference rig tripping out at 0.5 m/s after a 1 s ramp, string in `n` elements,
    /// in the reference mud, driven by the reference motors.
    pub fn reference_tripping(n: usize) -> Self {
        Self {
            rig: RigParams::reference(),
            string: StringParams::reference(n),
            element_damping: 0.0,
            mud: Some(MudParams::reference()),
            drive: Drive::Motors(MotorParams::reference()),
            operation: Operation::Tripping {
                hoisting_speed: 0.5,
                ramp_time: 1.0,
            },
            gravity: 9.81,
            substep: None,
            start: Start::StaticEquilibrium,
            gear: None,
            torsion: TorsionParams::default(),
        }
    }
}
