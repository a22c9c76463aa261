//! The loads a rig designer inspects: per tooth and per pinion, the Lewis root stress
//! (`docs/gears.md`, "Loads").

use parry3d_f64::math::{Pose, Vector};

use super::geometry::GearGeometry;
use super::pairs::PairCache;

/// One tooth pair in contact (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothLoad {
    /// Pinion tooth index (0..z).
    pub pinion_tooth: u32,
    /// Rack tooth index (0 for the mesh spring, which has no teeth).
    pub rack_tooth: i64,
    /// Normal contact force magnitude (N).
    pub normal_force: f64,
    /// Force on the pinion (N); the rack takes `-force` at `point`.
    pub force: Vector,
    /// Application point (m).
    pub point: Vector,
    /// Penetration (m).
    pub penetration: f64,
    /// In conjugate contact: the point lies on the line of action, inside the path of contact
    /// (the involute flank on the rack flank). A tip corner pressed into a flank by the mesh's
    /// deflection, before or after the path of contact, is not (`docs/gears.md`, "Loads").
    pub conjugate: bool,
}

/// All contacts of one pinion at one instant, and their sums.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeshLoad {
    /// Tooth pairs in contact.
    pub teeth: Vec<ToothLoad>,
    /// Total force on the pinion (N).
    pub force: Vector,
    /// Its component along the rack (mesh `X`), signed: + drives the pinion toward +X (N).
    pub tangential_force: f64,
    /// Largest tooth normal force (N).
    pub max_tooth_force: f64,
    /// Largest Lewis root stress over the teeth in contact (Pa).
    pub max_root_stress: f64,
    /// Transmission error along the pitch line (m).
    pub transmission_error: f64,
    /// The tooth pairs near mesh of the last query (kept by [`Self::clear`]).
    pub(super) cache: PairCache,
}

impl MeshLoad {
    /// Empties the contacts (keeps the allocation).
    pub fn clear(&mut self) {
        self.teeth.clear();
        self.force = Vector::ZERO;
        self.tangential_force = 0.0;
        self.max_tooth_force = 0.0;
        self.max_root_stress = 0.0;
        self.transmission_error = 0.0;
    }

    /// Adds tooth pair `t` (world frame) to the sums; `root_stress_per_newton`: the Lewis root
    /// stress of 1 N of normal force ([`lewis_root_stress`], linear in it).
    pub(super) fn push(&mut self, root_stress_per_newton: f64, t: ToothLoad, mesh_frame: &Pose) {
        self.force += t.force;
        self.tangential_force += (mesh_frame.rotation * Vector::X).dot(t.force);
        self.max_tooth_force = self.max_tooth_force.max(t.normal_force);
        self.max_root_stress = self
            .max_root_stress
            .max(root_stress_per_newton * t.normal_force);
        self.teeth.push(t);
    }

    /// The `N` tooth pairs in contact with the largest normal forces, largest first; `None`
    /// past the pairs in contact.
    pub fn most_loaded<const N: usize>(&self) -> [Option<&ToothLoad>; N] {
        let mut best: [Option<&ToothLoad>; N] = [None; N];
        for t in &self.teeth {
            let mut t = t;
            for slot in best.iter_mut() {
                match slot {
                    Some(b) if b.normal_force >= t.normal_force => {}
                    Some(b) => {
                        let displaced = *b;
                        *slot = Some(t);
                        t = displaced;
                    }
                    None => {
                        *slot = Some(t);
                        break;
                    }
                }
            }
        }
        best
    }

    /// Tooth pairs in contact.
    pub fn pairs(&self) -> usize {
        self.teeth.len()
    }

    /// Tooth pairs in conjugate contact ([`ToothLoad::conjugate`]).
    pub fn conjugate_pairs(&self) -> usize {
        self.teeth.iter().filter(|t| t.conjugate).count()
    }

    /// Contacting flank: +1 drive (pinion pushed toward +X), -1 coast, 0 none (in the backlash).
    pub fn flank(&self) -> i8 {
        if self.teeth.is_empty() || self.tangential_force == 0.0 {
            0
        } else if self.tangential_force > 0.0 {
            1
        } else {
            -1
        }
    }
}

/// Lewis form factor Y (module form) of the generated tooth, load at the tip. Lewis (1892): the
/// tooth is a cantilever of uniform strength bounded by the parabola `w^2 = K (y_L - y)` with its
/// vertex where the tip load line (the profile normal at the tip, tangent to the base circle)
/// crosses the tooth centreline at `y_L`, inscribed in the tooth and tangent to it at the
/// critical section: `K = min_y w(y)^2 / (y_L - y)` over the profile half-width `w(y)`. With
/// `x = t^2/(4 l) = K` the stress `6 W l/(B t^2)` is `W/(B m Y)`, `Y = 2 x / (3 m)` (Shigley,
/// Mechanical Engineering Design, 14-1). The generated tooth has no root fillet (radial flank
/// below the base circle), so Y differs from tabulated values that include one (`docs/gears.md`).
pub fn lewis_form_factor(g: &GearGeometry) -> f64 {
    let outline = g.pinion_tooth_outline();
    let right = &outline[..outline.len() / 2];
    let (tip, prev) = (right[right.len() - 1], right[right.len() - 2]);
    // Profile normal at the tip (perpendicular to the last facet), its crossing of x = 0.
    let (tx, ty) = (tip[0] - prev[0], tip[1] - prev[1]);
    let (nx, ny) = (ty, -tx);
    let y_l = tip[1] - tip[0] * ny / nx;
    let k = right
        .iter()
        .filter(|p| p[1] < y_l)
        .map(|p| p[0] * p[0] / (y_l - p[1]))
        .fold(f64::INFINITY, f64::min);
    2.0 * k / (3.0 * g.module)
}

/// Lewis root bending stress `sigma = F_t / (B m Y)` for a tooth normal force `F_n`, with the
/// transmitted (pitch-line) component `F_t = F_n cos(alpha)` (Pa).
pub fn lewis_root_stress(g: &GearGeometry, lewis_y: f64, normal_force: f64) -> f64 {
    normal_force * g.pressure_angle.cos() / (g.face_width * g.module * lewis_y)
}
