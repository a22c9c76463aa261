//! The three pinion-rack coupling levels and their force laws.
//!
//! - `rigid`: the prototype's joint (mimic) coupling; here only the kinematic relation
//!   `s = r theta` ([`rigid_travel`]).
//! - `mesh_spring`: one linear spring-damper along the line of action with backlash
//!   ([`MeshSpring::normal_force`]).
//! - `tooth_contact`: parry3d-f64 contact queries between every pinion tooth and rack tooth near
//!   mesh, each contact loaded by the ADAMS IMPACT law ([`ImpactLaw::normal_force`]) and optional
//!   regularised Coulomb friction.
//!
//! Forces are returned on the pinion; the rack takes the equal and opposite force at the same
//! point ([`super::loads::MeshLoad`]).

use parry3d_f64::math::{Pose, Vector};

/// Which coupling a scenario uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coupling {
    /// Kinematic constraint `s = r theta` (realised by the prototype's joints).
    Rigid,
    /// Linear mesh stiffness and damping along the line of action, with backlash.
    MeshSpring(MeshSpring),
    /// Tooth-by-tooth contact with the IMPACT law.
    ToothContact(ImpactLaw),
}

/// Rigid rack and pinion: pinion-centre travel along the rack for a pinion angle `theta`,
/// `s = r theta` (rolling without slip on the pitch line).
///
/// Source: the kinematics of rolling on the pitch line (ISO 21771, rack and pinion;
/// `docs/gears.md`, "Coupling levels").
pub fn rigid_travel(pitch_radius: f64, theta: f64) -> f64 {
    pitch_radius * theta
}

/// Linear mesh spring with backlash.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSpring {
    /// Mesh stiffness k along the line of action (N/m).
    pub stiffness: f64,
    /// Mesh damping c along the line of action (N s/m).
    pub damping: f64,
}

impl MeshSpring {
    /// Normal mesh force for the approach `d` along the line of action (m) and its rate (m/s),
    /// with normal backlash `b_n`: `F = k (d - b_n/2) + c d'` for `d > b_n/2` (drive flank, F >= 0),
    /// `F = k (d + b_n/2) + c d'` for `d < -b_n/2` (coast flank, F <= 0), zero inside the backlash.
    /// The damping may not pull the flanks together: the force keeps the sign of its flank.
    ///
    /// Source: `docs/gears.md`, "Coupling levels" (the linear mesh spring with backlash, its
    /// damping clipped as in ADAMS IMPACT's `max(0, ...)`).
    pub fn normal_force(&self, d: f64, d_rate: f64, normal_backlash: f64) -> f64 {
        let h = 0.5 * normal_backlash;
        if d > h {
            (self.stiffness * (d - h) + self.damping * d_rate).max(0.0)
        } else if d < -h {
            (self.stiffness * (d + h) + self.damping * d_rate).min(0.0)
        } else {
            0.0
        }
    }
}

/// ADAMS IMPACT contact law with optional regularised Coulomb friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactLaw {
    /// Stiffness k (N/m^e).
    pub stiffness: f64,
    /// Force exponent e.
    pub exponent: f64,
    /// Largest damping coefficient c_max (N s/m).
    pub max_damping: f64,
    /// Penetration d_max at which the damping reaches c_max (m).
    pub damping_depth: f64,
    /// Coulomb friction coefficient mu (0: frictionless).
    pub friction: f64,
    /// Sliding speed at which the regularised friction reaches tanh(1) of mu F (m/s).
    pub friction_velocity: f64,
}

/// The ADAMS cubic STEP function: `h0` for `x <= x0`, `h1` for `x >= x1`, and
/// `h0 + (h1 - h0) u^2 (3 - 2 u)`, `u = (x - x0)/(x1 - x0)`, between (ADAMS/Solver function
/// reference, STEP).
pub fn step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    if x <= x0 {
        h0
    } else if x >= x1 {
        h1
    } else {
        let u = (x - x0) / (x1 - x0);
        h0 + (h1 - h0) * u * u * (3.0 - 2.0 * u)
    }
}

impl ImpactLaw {
    /// Normal force for penetration `d >= 0` (m) and penetration rate `d'` (m/s):
    /// `F = max(0, k d^e + STEP(d, 0, 0, d_max, c_max) d')`, the ADAMS IMPACT function
    /// `max(0, k (x1 - x)^e - STEP(x, x1 - d_max, c_max, x1, 0) x')` written in the penetration
    /// `d = x1 - x`; zero when not in contact (`d <= 0`).
    pub fn normal_force(&self, d: f64, d_rate: f64) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        let c = step(d, 0.0, 0.0, self.damping_depth, self.max_damping);
        // The linear law (e = 1, the reference) spares the `powf`, a tenth of the mesh's cost.
        let elastic = if self.exponent == 1.0 {
            d
        } else {
            d.powf(self.exponent)
        };
        (self.stiffness * elastic + c * d_rate).max(0.0)
    }

    /// Regularised Coulomb friction on the first body, `-mu F_n tanh(|v_t|/v_s) v_t/|v_t|`, for
    /// the sliding velocity `v_t` of the first body relative to the second in the tangent plane.
    ///
    /// Source: Coulomb's law regularised by `tanh` (as ADAMS's contact friction; `docs/gears.md`,
    /// "Coupling levels").
    pub fn friction_force(&self, normal_force: f64, sliding: Vector) -> Vector {
        if self.friction == 0.0 {
            return Vector::ZERO;
        }
        let speed = sliding.length();
        if speed == 0.0 {
            return Vector::ZERO;
        }
        -self.friction * normal_force * (speed / self.friction_velocity).tanh() / speed * sliding
    }
}

/// Pose, centre of mass and velocity of a rigid body (world frame), what the gear laws read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// World pose of the body frame.
    pub pose: Pose,
    /// World centre of mass (m).
    pub center_of_mass: Vector,
    /// Linear velocity of the centre of mass (m/s).
    pub linvel: Vector,
    /// Angular velocity (rad/s).
    pub angvel: Vector,
}

impl BodyState {
    /// A body at rest at `pose`.
    pub fn at_rest(pose: Pose) -> Self {
        BodyState {
            pose,
            center_of_mass: pose.translation,
            linvel: Vector::ZERO,
            angvel: Vector::ZERO,
        }
    }

    /// Velocity of the material point at world position `p`: `v + omega x (p - c)`.
    ///
    /// Source: rigid-body kinematics (Euler's velocity formula).
    pub fn velocity_at(&self, p: Vector) -> Vector {
        self.linvel + self.angvel.cross(p - self.center_of_mass)
    }
}
