//! The gear subsystem of [`super::rig`] integrated in its own coordinates: the carriage travel
//! `s` along the rack and the pinion angles `theta_k` about `-Z`. The prototype's gear drive runs
//! on it (`docs/gears.md`, "Cost in the prototype").
//!
//! Why by hand and not a rapier multibody: the pinions turn about their own centres of mass
//! on a carriage that only translates, so the mass matrix in `(s, theta_1..theta_N)` is diagonal,
//! `diag(m_c + N m_p, J, ..., J)`, and the equations of motion are
//! `(m_c + N m_p) s'' = F_c + sum_k F_x,k` and `J theta_k'' = T_k + M_k`
//! (`F_x,k` the mesh force along the rack, `M_k` its moment about `-Z`). A rapier multibody
//! step builds and LU-factors that 9 x 9 matrix every mesh subcycle (about 25 us); this is
//! 1 + N divisions. It takes rapier's own time stepping, symplectic Euler
//! (`v += h a`, then `q += h v`), and [`super::rig::TestRig`] is kept as its cross-check
//! (`tests/gear.rs`: the two agree to rounding on the same run).

use parry3d_f64::math::{Pose, Rotation, Vector};

use super::GearError;
use super::coupling::BodyState;
use super::loads::MeshLoad;
use super::mesh::CacheLimits;
use super::rig::{Carriage, RigSpec};

/// The gear subsystem in reduced coordinates.
pub struct PlanarRig {
    /// Parameters (`spec.substep` is the step).
    pub spec: RigSpec,
    /// Tooth-pair cache of `tooth_contact` (`None`: the pairs are queried every step).
    pub cache: Option<CacheLimits>,
    /// Last step's load of each pinion.
    pub loads: Vec<MeshLoad>,
    /// Motor torque on each pinion about `-Z` (N m): positive drives the carriage toward +X.
    pub torques: Vec<f64>,
    /// External force on the carriage along X (N).
    pub carriage_force: f64,
    /// Simulated time (s).
    pub time: f64,
    travel: f64,
    velocity: f64,
    /// Pinion angles about `-Z` from the mesh frame's X (rad, unwrapped) and their rates.
    angles: Vec<f64>,
    rates: Vec<f64>,
}

impl PlanarRig {
    /// The rig with pinion k turned by `angles[k]` from its centred alignment (as
    /// [`super::rig::TestRig::with_angles`]), at rest.
    pub fn new(
        spec: RigSpec,
        angles: &[f64],
        cache: Option<CacheLimits>,
    ) -> Result<Self, GearError> {
        spec.check_angles(angles)?;
        let angles: Vec<f64> = angles
            .iter()
            .enumerate()
            .map(|(k, a)| a + spec.alignment_angle(k))
            .collect();
        let n = spec.pinions;
        Ok(PlanarRig {
            spec,
            cache,
            loads: vec![MeshLoad::default(); n],
            torques: vec![0.0; n],
            carriage_force: 0.0,
            time: 0.0,
            travel: 0.0,
            velocity: 0.0,
            angles,
            rates: vec![0.0; n],
        })
    }

    /// Pinion k's centre in the mesh frame (m).
    fn centre(&self, k: usize) -> Vector {
        let r = self.spec.mesh.geometry.pitch_radius();
        Vector::new(
            self.spec.start_travel + self.spec.pinion_offset(k) + self.travel,
            r,
            0.0,
        )
    }

    /// Evaluates the mesh of every pinion from the current state into `self.loads`.
    pub fn evaluate_meshes(&mut self) {
        let rack = BodyState::at_rest(Pose::IDENTITY);
        for k in 0..self.spec.pinions {
            let c = self.centre(k);
            let mesh = &self.spec.mesh;
            let out = &mut self.loads[k];
            match self.cache {
                Some(limits) => mesh.evaluate_planar(
                    (c.x, self.angles[k]),
                    (self.velocity, self.rates[k]),
                    limits,
                    out,
                ),
                None => {
                    let pose = Pose::from_parts(c, Rotation::from_rotation_z(-self.angles[k]));
                    let pinion = BodyState {
                        pose,
                        center_of_mass: c,
                        linvel: Vector::new(self.velocity, 0.0, 0.0),
                        angvel: Vector::new(0.0, 0.0, -self.rates[k]),
                    };
                    mesh.evaluate(&Pose::IDENTITY, &rack, &pose, &pinion, out)
                }
            }
        }
    }

    /// One step: mesh forces, then symplectic Euler on `(s, theta_k)`.
    pub fn step(&mut self) -> Result<(), GearError> {
        self.evaluate_meshes();
        let h = self.spec.substep;
        let mut force = self.carriage_force;
        for k in 0..self.spec.pinions {
            let c = self.centre(k);
            let mut torque = self.torques[k];
            for t in &self.loads[k].teeth {
                force += t.force.x;
                // Moment about -Z of the tooth force.
                torque -= (t.point - c).cross(t.force).z;
            }
            self.rates[k] += h * torque / self.spec.pinion_inertia;
            self.angles[k] += h * self.rates[k];
        }
        if let Carriage::Free { mass } = self.spec.carriage {
            let total = mass + self.spec.pinions as f64 * self.spec.pinion_mass;
            self.velocity += h * force / total;
            self.travel += h * self.velocity;
        }
        self.time += h;
        if !(self.travel.is_finite() && self.angles.iter().all(|a| a.is_finite())) {
            return Err(GearError::Unstable {
                time: self.time,
                state: format!(
                    "carriage travel {} m, pinion angles {:?} rad",
                    self.travel, self.angles
                ),
            });
        }
        Ok(())
    }

    /// Carriage travel along X from its start (m); 0 when held.
    pub fn carriage_travel(&self) -> f64 {
        self.travel
    }

    /// Carriage velocity along X (m/s).
    pub fn carriage_velocity(&self) -> f64 {
        self.velocity
    }

    /// The first pinion's centre along X (m).
    pub fn first_pinion_x(&self) -> f64 {
        self.spec.start_travel + self.travel
    }

    /// Pinion k's angular velocity about -Z (rad/s).
    pub fn pinion_rate(&self, k: usize) -> f64 {
        self.rates[k]
    }
}
