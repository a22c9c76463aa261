//! The gear subsystem of [`super::rig`] integrated in its own coordinates: the carriage travel
//! `s` along the rack and the pinion angles `theta_k` about `-Z`. It is the reduced model of the
//! prototype's rapier rig (the `gear_rig` validation case runs both, `docs/gears.md`, "In the
//! prototype").
//!
//! The reduction: the pinions turn about their own centres of mass on a carriage that only
//! translates, so the mass matrix in `(s, theta_1..theta_N)` is diagonal,
//! `diag(m_c + N m_p, J, ..., J)`, and the equations of motion are
//! `(m_c + N m_p) s'' = F_c + sum_k F_x,k` and `J theta_k'' = T_k + M_k`
//! (`F_x,k` the mesh force along the rack, `M_k` its moment about `-Z`): 1 + N divisions where
//! the rapier multibody solves with rapier's factorised 9 x 9 matrix and maps the loads through
//! its body Jacobians. It takes rapier's own time stepping, symplectic Euler (`v += h a`, then
//! `q += h v`); `tests/gear.rs` checks that the two agree on the same run.

use parry3d_f64::math::Vector;

use super::GearError;
use super::loads::MeshLoad;
use super::mesh::CacheLimits;
use super::rig::{Carriage, RigSpec, friction_impulse, stop_velocity};

/// The gear subsystem in reduced coordinates: its constants. The state it advances is a
/// [`PlanarState`] ([`PlanarRig::initial_state`]).
#[derive(Debug, Clone)]
pub struct PlanarRig {
    /// Parameters (`spec.substep` is the step).
    pub spec: RigSpec,
    /// Tooth-pair cache of `tooth_contact` (`None`: the pairs are queried every step).
    pub cache: Option<CacheLimits>,
}

/// The state of a [`PlanarRig`]: the coordinates `(s, theta_k)`, their rates, the inputs of the
/// coming step and the loads (with their tooth-pair caches) of the last one.
#[derive(Debug, Clone)]
pub struct PlanarState {
    /// Last step's load of each pinion.
    pub loads: Vec<MeshLoad>,
    /// Motor torque on each pinion about `-Z` (N m): positive drives the carriage toward +X.
    pub torques: Vec<f64>,
    /// External force on the carriage along X (N).
    pub carriage_force: f64,
    /// The force of the carriage's stops on it along X over the last step (N, 0 off them).
    pub stop_force: f64,
    /// Simulated time (s).
    pub time: f64,
    travel: f64,
    velocity: f64,
    /// Pinion angles about `-Z` from the mesh frame's X (rad, unwrapped) and their rates.
    angles: Vec<f64>,
    rates: Vec<f64>,
}

impl PlanarRig {
    /// The rig of `spec`, its tooth pairs cached within `cache` (`None`: queried every step).
    pub fn new(spec: RigSpec, cache: Option<CacheLimits>) -> Self {
        PlanarRig { spec, cache }
    }

    /// The rig at rest with pinion k turned by `angles[k]` from its centred alignment (as
    /// [`super::rig::RapierRig::with_angles`]).
    pub fn initial_state(&self, angles: &[f64]) -> Result<PlanarState, GearError> {
        let spec = &self.spec;
        spec.check_angles(angles)?;
        let angles: Vec<f64> = angles
            .iter()
            .enumerate()
            .map(|(k, a)| a + spec.alignment_angle(k))
            .collect();
        let n = spec.pinions;
        Ok(PlanarState {
            loads: vec![MeshLoad::default(); n],
            torques: vec![0.0; n],
            carriage_force: 0.0,
            stop_force: 0.0,
            time: 0.0,
            travel: 0.0,
            velocity: 0.0,
            angles,
            rates: vec![0.0; n],
        })
    }

    /// Pinion k's centre in the mesh frame (m).
    fn centre(&self, st: &PlanarState, k: usize) -> Vector {
        let r = self.spec.mesh.geometry.pitch_radius();
        Vector::new(
            self.spec.start_travel + self.spec.pinion_offset(k) + st.travel,
            r,
            0.0,
        )
    }

    /// Evaluates the mesh of every pinion from the state into `st.loads` (`docs/gears.md`:
    /// the coupling law of each tooth pair).
    pub fn evaluate_meshes(&self, st: &mut PlanarState) {
        for k in 0..self.spec.pinions {
            let c = self.centre(st, k);
            self.spec.mesh.evaluate_pinion(
                (c.x, st.angles[k]),
                (st.velocity, st.rates[k]),
                self.cache,
                &mut st.loads[k],
            );
        }
    }

    /// One step: mesh forces, then symplectic Euler on `(s, theta_k)` (module doc).
    ///
    /// Source: Lagrange's equations in `(s, theta_k)` with a diagonal mass matrix (module doc) and
    /// rapier's symplectic Euler (`docs/gears.md`, "Cost in the prototype", change 1).
    pub fn step(&self, st: &mut PlanarState) -> Result<(), GearError> {
        self.evaluate_meshes(st);
        let h = self.spec.substep;
        let mut force = st.carriage_force;
        for k in 0..self.spec.pinions {
            let c = self.centre(st, k);
            let mut torque = st.torques[k] - self.spec.pinion_damping * st.rates[k];
            for t in &st.loads[k].teeth {
                force += t.force.x;
                // Moment about -Z of the tooth force.
                torque -= (t.point - c).cross(t.force).z;
            }
            st.rates[k] += h * torque / self.spec.pinion_inertia;
            // The joint's friction as the rapier rig's (`super::rig::friction_impulse`), the
            // mobility `1 / J`.
            let j = self.spec.pinion_inertia;
            st.rates[k] +=
                friction_impulse(st.rates[k], 1.0 / j, h * self.spec.pinion_friction) / j;
            st.angles[k] += h * st.rates[k];
        }
        st.stop_force = 0.0;
        if let Carriage::Free {
            mass,
            stops,
            friction,
        } = self.spec.carriage
        {
            let total = mass + self.spec.pinions as f64 * self.spec.pinion_mass;
            st.velocity += h * force / total;
            st.velocity += friction_impulse(st.velocity, 1.0 / total, h * friction) / total;
            // The carriage's stops, as the rapier rig's (`super::rig::stop_velocity`): the mass
            // matrix is diagonal, so the stop's impulse is `(m_c + N m_p) (w_stop - w)`.
            if let Some(w) = stop_velocity(st.travel, st.velocity, stops, h) {
                st.stop_force = total * (w - st.velocity) / h;
                st.velocity = w;
            }
            st.travel += h * st.velocity;
        }
        st.time += h;
        if !(st.travel.is_finite() && st.angles.iter().all(|a| a.is_finite())) {
            return Err(GearError::Unstable {
                time: st.time,
                state: format!(
                    "carriage travel {} m, pinion angles {:?} rad",
                    st.travel, st.angles
                ),
            });
        }
        Ok(())
    }

    /// The first pinion's centre along X (m).
    pub fn first_pinion_x(&self, st: &PlanarState) -> f64 {
        self.spec.start_travel + st.travel
    }
}

impl PlanarState {
    /// Carriage travel along X from its start (m); 0 when held.
    pub fn carriage_travel(&self) -> f64 {
        self.travel
    }

    /// Carriage velocity along X (m/s).
    pub fn carriage_velocity(&self) -> f64 {
        self.velocity
    }

    /// Pinion k's angular velocity about -Z (rad/s).
    pub fn pinion_rate(&self, k: usize) -> f64 {
        self.rates[k]
    }
}
