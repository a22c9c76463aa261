//! The loads a rig designer inspects: per tooth and per pinion, the Lewis root stress, and the
//! metrics over time series (issue 4, item 5).

use parry3d_f64::math::{Pose, Vector};

use super::geometry::GearGeometry;
use super::mesh::{GearMesh, PairCache};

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

    pub(super) fn push(&mut self, mesh: &GearMesh, t: ToothLoad, mesh_frame: &Pose) {
        self.force += t.force;
        self.tangential_force += (mesh_frame.rotation * Vector::X).dot(t.force);
        self.max_tooth_force = self.max_tooth_force.max(t.normal_force);
        let stress = lewis_root_stress(&mesh.geometry, mesh.lewis_y, t.normal_force);
        self.max_root_stress = self.max_root_stress.max(stress);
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

/// Sign changes of a sequence, zeros skipped: `+ 0 0 -` is one change.
pub fn sign_changes(signs: impl IntoIterator<Item = f64>) -> usize {
    let mut last = 0.0;
    let mut n = 0;
    for s in signs {
        if s == 0.0 || s.is_nan() {
            continue;
        }
        if last != 0.0 && s.signum() != last {
            n += 1;
        }
        last = s.signum();
    }
    n
}

/// Changes of the loaded flank of a force series: the sign changes of `f`, the samples with
/// `|f| < threshold` skipped (a free-wheeling pinion's rattle through the backlash, a few
/// hundred newtons against a mesh load of 1e5 N, changes flank without carrying load).
pub fn loaded_sign_changes(f: &[f64], threshold: f64) -> usize {
    sign_changes(f.iter().map(|&x| if x.abs() < threshold { 0.0 } else { x }))
}

/// `flank_switches`: per pinion, the changes of the contacting flank (+1/-1, 0 ignored);
/// the largest over all pinions. `flanks[i]` is pinion i's flank series.
pub fn flank_switches(flanks: &[Vec<i8>]) -> usize {
    flanks
        .iter()
        .map(|f| sign_changes(f.iter().map(|&s| f64::from(s))))
        .max()
        .unwrap_or(0)
}

/// `max_tooth_force` / `max_root_stress`: the largest finite value of a series, `None` if empty.
pub fn series_max(series: &[f64]) -> Option<f64> {
    series
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(None, |m, v| Some(m.map_or(v, |m: f64| m.max(v))))
}

/// `load_sharing_min`: at every sample the smallest pinion share divided by the mean share,
/// `min_i F_i / mean_i F_i`, over the samples whose mean load is at least `min_load` (N) in
/// magnitude (inside the backlash a share is undefined); the minimum over time.
/// `forces[t][i]` is pinion i's signed mesh force at sample t.
pub fn load_sharing_min(forces: &[Vec<f64>], min_load: f64) -> Option<f64> {
    forces
        .iter()
        .filter_map(|f| {
            let mean = f.iter().sum::<f64>() / f.len() as f64;
            (!f.is_empty() && mean.abs() >= min_load)
                .then(|| f.iter().map(|&x| x / mean).fold(f64::INFINITY, f64::min))
        })
        .fold(None, |m, v| Some(m.map_or(v, |m: f64| m.min(v))))
}

/// `contact_ratio_measured`: `1 +` the share of time with two or more tooth pairs in contact,
/// over the samples with at least one (the caller passes a constant-speed window).
pub fn contact_ratio_measured(pairs: &[usize]) -> Option<f64> {
    let engaged = pairs.iter().filter(|&&n| n >= 1).count();
    let double = pairs.iter().filter(|&&n| n >= 2).count();
    (engaged > 0).then(|| 1.0 + double as f64 / engaged as f64)
}

/// `contact_ratio_geometric`: the contact ratio of the geometry (`GearGeometry::contact_ratio`).
pub fn contact_ratio_geometric(g: &GearGeometry) -> f64 {
    g.contact_ratio()
}

/// The gear metrics of issue 4 from a prototype record with per-pinion channels
/// `mesh_force_k`, `tooth_pairs_k`, `max_tooth_force_k`, `root_stress_k` (k = 1..`pinions`;
/// `crate::prototype::step::GEAR_CHANNELS`):
/// - `flank_switches`: per pinion the changes of its loaded flank ([`loaded_sign_changes`] at
///   1 % of the largest mesh force of any pinion), the most over all pinions;
/// - `max_tooth_force`, `max_root_stress`: over all pinions and samples;
/// - `load_sharing_min` over the `engaged` (driven) pinions, at samples whose mean load is at
///   least 25 % of the largest: a share is undefined while the pinions cross the backlash one
///   after the other at a load reversal;
/// - `contact_ratio_measured` from pinion 1's tooth pairs over the constant-speed samples
///   (`|a| < 0.01 m/s^2`, `|v| > 0.01 m/s` of the top drive), `None` without any;
/// - `contact_ratio_geometric`.
pub fn record_metrics(
    r: &crate::record::Record,
    g: &GearGeometry,
    pinions: u32,
    engaged: u32,
) -> crate::metrics::MetricSet {
    use crate::metrics::Metric;
    let series = |name: &str, k: u32| r.get(&format!("{name}_{k}")).unwrap_or(&[]);
    let forces: Vec<&[f64]> = (1..=pinions).map(|k| series("mesh_force", k)).collect();
    let largest = forces
        .iter()
        .map(|f| crate::metrics::peak_abs(f))
        .fold(0.0, f64::max);
    let switches = forces
        .iter()
        .map(|f| loaded_sign_changes(f, 0.01 * largest))
        .max()
        .unwrap_or(0);
    let all = |name: &str| -> Vec<f64> {
        (1..=pinions)
            .flat_map(|k| series(name, k).iter().copied())
            .collect()
    };
    let driven = &forces[..engaged as usize];
    let rows: Vec<Vec<f64>> = (0..r.len())
        .map(|t| driven.iter().map(|f| f[t]).collect())
        .collect();
    let peak = rows
        .iter()
        .map(|f| (f.iter().sum::<f64>() / f.len() as f64).abs())
        .fold(0.0, f64::max);
    let (v, a) = (
        r.get("top_drive_velocity").unwrap_or(&[]),
        r.get("top_drive_accel").unwrap_or(&[]),
    );
    let pairs: Vec<usize> = series("tooth_pairs", 1)
        .iter()
        .zip(v.iter().zip(a))
        .filter(|(_, (v, a))| v.abs() > 0.01 && a.abs() < 0.01)
        .map(|(&n, _)| n as usize)
        .collect();
    vec![
        ("flank_switches", Metric::of(switches as f64, "1")),
        (
            "max_tooth_force",
            Metric::maybe(series_max(&all("max_tooth_force")), "N", || {
                "empty run".into()
            }),
        ),
        (
            "max_root_stress",
            Metric::maybe(series_max(&all("root_stress")), "Pa", || "empty run".into()),
        ),
        (
            "load_sharing_min",
            Metric::maybe(load_sharing_min(&rows, 0.25 * peak), "1", || {
                "no sample with a mesh load".into()
            }),
        ),
        (
            "contact_ratio_measured",
            Metric::maybe(contact_ratio_measured(&pairs), "1", || {
                "no constant-speed motion of the top drive in the run".into()
            }),
        ),
        (
            "contact_ratio_geometric",
            Metric::of(contact_ratio_geometric(g), "1"),
        ),
    ]
}
