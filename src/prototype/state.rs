//! The prototype's state (after MuJoCo's `mjData` and Drake's context): everything a run
//! changes, made from a [`PrototypeModel`] and advanced by the stepper ([`super::step`]): the
//! rapier sets and pipeline, time, the controller and motor states, the gear subsystem's and
//! the string torsion's states, and the last substep's forces. Any number of states can be
//! made from one model.

use rapier3d_f64::prelude::PhysicsWorld;

use super::drawworks::Drum;
use super::error::PrototypeError;
use super::gear_drive::GearState;
use super::model::PrototypeModel;
use super::torsion::TorsionState;

/// The state of a prototype run.
pub struct PrototypeState {
    /// The rapier world (bodies, islands, pipeline).
    pub(crate) world: PhysicsWorld,
    /// Simulated time (s).
    pub(crate) time: f64,
    /// Torque of each engaged motor (N m).
    pub(crate) motor_torque: f64,
    /// Integral of the velocity loop's error `int (v_ref - v) dt` (m), held while the motors
    /// saturate (anti-windup).
    pub(crate) velocity_error_integral: f64,
    /// Pinion force on the carriage in the last substep (N).
    pub(crate) pinion_force: f64,
    /// Force of the carriage's stops (the guide's `<limit>`) on it in the last substep (N, up
    /// positive; 0 off them).
    pub(crate) stop_force: f64,
    /// The carriage's travel along the rack from its start, relative to the rack where it is
    /// (m), after the last substep.
    pub(crate) travel: f64,
    /// The last command exceeded the motor limit.
    pub(crate) saturated: bool,
    /// Total time spent saturated (s).
    pub(crate) saturated_time: f64,
    /// Hook load in the last substep (N).
    pub(crate) hook_load: f64,
    /// Positions, velocities, forces and accelerations over the last substep of the axial
    /// bodies (m, m/s, N, m/s^2).
    pub(crate) z: Vec<f64>,
    pub(crate) v: Vec<f64>,
    pub(crate) f: Vec<f64>,
    pub(crate) a: Vec<f64>,
    /// Body positions at the start of the run (m), the origin of the `*_position` channels.
    pub(crate) start_z: Vec<f64>,
    /// The gear subsystem of a compliant coupling.
    pub(crate) gear: Option<GearState>,
    /// The string's torsion.
    pub(crate) torsion: TorsionState,
    /// The drum of a drawworks drive.
    pub(crate) drum: Option<Drum>,
}

impl PrototypeState {
    /// The model at its start ([`super::model::Start`]), at rest, at t = 0.
    pub fn new(model: &PrototypeModel) -> Self {
        let n = model.bodies.len();
        Self {
            world: model.initial_world(),
            time: 0.0,
            motor_torque: 0.0,
            velocity_error_integral: 0.0,
            pinion_force: 0.0,
            stop_force: 0.0,
            travel: 0.0,
            saturated: false,
            saturated_time: 0.0,
            hook_load: 0.0,
            z: vec![0.0; n],
            v: vec![0.0; n],
            f: vec![0.0; n],
            a: vec![0.0; n],
            start_z: model.start_z.clone(),
            gear: model.gear.as_ref().map(|g| g.initial_state()),
            torsion: model.torsion.initial_state(),
            drum: model.drum_start(),
        }
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Torque of each engaged motor now (N m).
    pub fn motor_torque(&self) -> f64 {
        self.motor_torque
    }

    /// Time the motors spent saturated (s).
    pub fn saturated_time(&self) -> f64 {
        self.saturated_time
    }

    /// Hook load in the last substep (N): the force of the top drive on the pipe top
    /// (`docs/prototype.md`, "Hook load").
    pub fn hook_load(&self) -> f64 {
        self.hook_load
    }

    /// Twists the string at rest: pipe nodes 1..n turned to `angles` (rad, about +z), the top
    /// drive at 0. An initial condition, before the first step.
    pub fn set_twist(
        &mut self,
        model: &PrototypeModel,
        angles: &[f64],
    ) -> Result<(), PrototypeError> {
        model
            .torsion
            .set_angles(&mut self.torsion, &mut self.world.bodies, angles)
    }

    /// Puts the mast's nodes at their unloaded positions (deflection 0) at rest, everything else
    /// where it is: the release of 000 §2.1 under the rig's load. An initial condition, before the
    /// first step; an error for a rigid derrick.
    pub fn release_derrick(&mut self, model: &PrototypeModel) -> Result<(), PrototypeError> {
        if model.params.rig.derrick.is_none() {
            return Err(PrototypeError::Parameter {
                name: "rig.derrick",
                value: 0.0,
                reason: "the model's derrick is rigid: nothing to release",
            });
        }
        for &node in &model.mast {
            let b = &model.bodies[node];
            let rb = &mut self.world.bodies[b.handle];
            let mut tr = rb.translation();
            tr.z = b.z0;
            rb.set_translation(tr, true);
            rb.set_linvel(Default::default(), true);
        }
        Ok(())
    }

    /// Total twist of the string now, top-drive angle minus bit angle (rad).
    pub fn twist(&self) -> f64 {
        self.torsion.twist()
    }
}
