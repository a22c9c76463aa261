//! Soft-string torque and drag: effective tension, torque and side force along the string,
//! stepped element by element from the bit to the surface.
//!
//! Two formulations (selectable, cross-checked in `tests/torque_drag.rs`):
//!
//! - [`Formulation::Johancsik`], Johancsik, Friesen and Dawson (1984, "Torque and drag in
//!   directional wells - prediction and measurement", JPT June, SPE-11380), in vector form:
//!   for an element of length `dL` with end tangents `t1` (top) and `t2` (bottom), mid-arc
//!   tangent `t = (t1 + t2)/|t1 + t2|`, buoyed weight `w` per length and tension `F` at its
//!   bottom, the side force is `N = |F (t2 - t1) + w dL (z - (z.t) t)|` (`z` down), and
//!   `F_top = F + w dL (z.t) +- mu N` (`+` hoisting, `-` lowering, no axial friction when
//!   rotating), `M_top = M + mu N r` when rotating. Johancsik's component form
//!   `N = [(F dphi sin a)^2 + (F da + w dL sin a)^2]^(1/2)` is this expression to first order
//!   in the element's angles; the vector form needs no azimuth differences, so it is the same
//!   on either side of north.
//! - [`Formulation::Seed`], the section formulas of seed 001 section 5.2 (its `1` is the
//!   bottom and `2` the top of an element, `theta` the dogleg angle):
//!   curved, `F2 = F1 e^(+-mu |theta|) + beta w dL (sin a2 - sin a1)/(a2 - a1)`,
//!   `T = mu r F1 |theta|`; straight, `F2 = F1 + beta w dL (cos a +- mu sin a)`,
//!   `T = mu r beta w dL sin a` (the printed torque sum omits `mu`: an erratum, the torque of
//!   a friction force `mu N` at radius `r` is `mu N r`). The seed assigns a formula per
//!   section type and is silent on how to classify a surveyed element, whose dogleg is never
//!   exactly zero; we use the curved formula where the curvature normal force `|F1| theta`
//!   exceeds the weight normal force `beta w dL sin a` and the straight one otherwise, so the
//!   friction term is continuous (to first order) at the switch. In compression the capstan
//!   factor is applied to `|F1|` (`F2 = F1 e^(+-sign(F1) mu theta)`), which the seed, writing
//!   only for tension, does not state.
//!
//! Signs: tension positive, compression negative; md grows downhole; node 0 is the surface.
//! Drilling: rotating with `F = -WOB` and `M = TOB` at the bit; hoisting and lowering are off
//! bottom.

use nalgebra::Vector3;
use rayon::prelude::*;

use super::buckling::{self, Buckling};
use super::min_curvature::{PathStation, WellPath};
use super::string::PlacedSection;

/// Which soft-string formulation steps the elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Formulation {
    /// Johancsik et al. (1984) vector normal-force stepping.
    Johancsik,
    /// Seed 001 section 5.2 straight and curved section formulas.
    Seed,
}

/// Pipe movement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operation {
    /// Pulling out (pick-up): friction opposes upward motion.
    Hoisting,
    /// Running in (slack-off): friction opposes downward motion.
    Lowering,
    /// Rotating without axial motion: all friction is circumferential.
    Rotating,
}

/// Loads applied by the rock on the bit (drilling), SI.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BitLoads {
    /// Weight on bit (N), compressive at the bit.
    pub wob: f64,
    /// Torque on bit (N m).
    pub tob: f64,
}

/// A string element: the hole between two nodes, one string section, with the terms of
/// both formulations that do not depend on the tension (computed once, used by all cases).
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Length `dL` (m).
    pub length: f64,
    /// Dogleg angle `theta` across the element (rad).
    pub dogleg: f64,
    /// Contact radius for friction torque (m).
    pub contact_radius: f64,
    /// Index of its string section.
    pub section: usize,
    /// Johancsik: change of tangent `t2 - t1` (bottom minus top).
    pub tangent_change: Vector3<f64>,
    /// Johancsik: weight component normal to the mid-arc tangent, `w dL (z - (z.t) t)` (N).
    pub weight_normal: Vector3<f64>,
    /// Johancsik: weight component along the mid-arc tangent, `w dL (z.t)` (N).
    pub weight_axial_mid: f64,
    /// Seed: `beta w dL (sin a2 - sin a1)/(a2 - a1)` (N).
    pub weight_axial_arc: f64,
    /// Seed: straight-section normal force `beta w dL sin a`, `a` the mean inclination (N).
    pub weight_normal_straight: f64,
}

impl Element {
    /// The element from node `a` (top) to node `b` (bottom) in a section of buoyed weight
    /// `w` (N/m).
    fn new(a: &PathStation, b: &PathStation, w: f64, contact_radius: f64, section: usize) -> Self {
        let wdl = w * (b.md - a.md);
        let t_mid = (a.tangent + b.tangent).normalize();
        let (sin_mean, _, mean_cos) = mean_inclination(b.inc, a.inc);
        Self {
            length: b.md - a.md,
            dogleg: b.dogleg,
            contact_radius,
            section,
            tangent_change: b.tangent - a.tangent,
            weight_normal: (Vector3::z() - t_mid * t_mid.z) * wdl,
            weight_axial_mid: wdl * t_mid.z,
            weight_axial_arc: wdl * mean_cos,
            weight_normal_straight: wdl * sin_mean.abs(),
        }
    }
}

/// The string placed in the well: nodes at every survey station and section boundary.
#[derive(Debug, Clone, PartialEq)]
pub struct StringModel {
    /// Nodes from the surface (index 0) to the bit.
    pub nodes: Vec<PathStation>,
    /// `elements[k]` joins `nodes[k]` (top) and `nodes[k + 1]` (bottom).
    pub elements: Vec<Element>,
    /// The string sections, bit first.
    pub sections: Vec<PlacedSection>,
}

impl StringModel {
    /// Discretises the string on the path: nodes at the surveyed stations above the bit
    /// (the bit is at the section stack's bottom, `sections[0].bottom_md`) and at section
    /// boundaries, positions by minimum-curvature interpolation. `sections` as
    /// [`super::string::DrillString::place`] returns them: non-empty, contiguous from the bit
    /// to the surface.
    pub fn new(path: &WellPath, sections: Vec<PlacedSection>) -> Self {
        let bit_md = sections.first().map_or(path.total_md(), |s| s.bottom_md);
        let boundaries: Vec<f64> = sections.iter().map(|s| s.top_md).collect();
        let nodes = path.resample(bit_md, &boundaries);
        // Each element from its two nodes alone: built in parallel.
        let elements = nodes
            .par_windows(2)
            .map(|pair| {
                let (a, b) = (&pair[0], &pair[1]);
                let mid = 0.5 * (a.md + b.md);
                let section = sections
                    .iter()
                    .position(|s| mid >= s.top_md && mid <= s.bottom_md)
                    .unwrap_or(sections.len() - 1);
                let s = &sections[section];
                Element::new(a, b, s.weight_buoyed, s.contact_radius, section)
            })
            .collect();
        Self {
            nodes,
            elements,
            sections,
        }
    }
}

/// Tension, torque and side force of one operation.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// Effective tension at each node (N); `tension[0]` is the hook load (string only).
    pub tension: Vec<f64>,
    /// Torque at each node (N m); zero unless rotating.
    pub torque: Vec<f64>,
    /// Side (normal) force of each element (N).
    pub side_force: Vec<f64>,
}

/// `sin(h)/h`; below `|h| = 0.01` its series to `h^6` (next term `h^8/9!` < 3e-22), which
/// spares a `sin` on the small angles of finely surveyed builds.
fn sinc(h: f64) -> f64 {
    if h.abs() < 0.01 {
        let h2 = h * h;
        1.0 - h2 / 6.0 * (1.0 - h2 / 20.0 * (1.0 - h2 / 42.0))
    } else {
        h.sin() / h
    }
}

/// Mean inclination `am = (a1 + a2)/2` of an element as `(sin am, cos am)`, and
/// `(sin a2 - sin a1)/(a2 - a1) = cos(am) sinc(h)`, `h = (a2 - a1)/2`: the mean of `cos a`
/// over an arc of constant build rate, without the 0/0 of the quotient at `a1 = a2`.
fn mean_inclination(a1: f64, a2: f64) -> (f64, f64, f64) {
    let (s, c) = (0.5 * (a1 + a2)).sin_cos();
    (s, c, c * sinc(0.5 * (a2 - a1)))
}

/// One element stepped from bottom to top: returns (tension at top, torque increment, side force).
type Step = fn(&Element, f64, f64, Operation) -> (f64, f64, f64);

/// Johancsik vector step (module doc).
fn johancsik_step(e: &Element, mu: f64, f: f64, op: Operation) -> (f64, f64, f64) {
    let n = (e.tangent_change * f + e.weight_normal).norm();
    let axial = f + e.weight_axial_mid;
    match op {
        Operation::Hoisting => (axial + mu * n, 0.0, n),
        Operation::Lowering => (axial - mu * n, 0.0, n),
        Operation::Rotating => (axial, mu * n * e.contact_radius, n),
    }
}

/// Seed 001 section 5.2 step (module doc).
fn seed_step(e: &Element, mu: f64, f: f64, op: Operation) -> (f64, f64, f64) {
    let n_curved = f.abs() * e.dogleg;
    let curved = n_curved >= e.weight_normal_straight;
    let n = if curved {
        n_curved
    } else {
        e.weight_normal_straight
    };
    let sign = match op {
        Operation::Hoisting => 1.0,
        Operation::Lowering => -1.0,
        Operation::Rotating => {
            return (f + e.weight_axial_arc, mu * e.contact_radius * n, n);
        }
    };
    let f_top = if curved {
        f * (sign * f.signum() * mu * e.dogleg).exp() + e.weight_axial_arc
    } else {
        f + e.weight_axial_arc + sign * mu * n
    };
    (f_top, 0.0, n)
}

/// Tension and torque from the bit to the surface for one operation, given the effective
/// tension (N, negative in compression: `-WOB` when drilling) and torque (N m) at the bit.
pub fn solve_case(
    model: &StringModel,
    mu: f64,
    op: Operation,
    bit_tension: f64,
    bit_torque: f64,
    formulation: Formulation,
) -> CaseResult {
    let step: Step = match formulation {
        Formulation::Johancsik => johancsik_step,
        Formulation::Seed => seed_step,
    };
    let n = model.nodes.len();
    let mut tension = vec![0.0; n];
    let mut torque = vec![0.0; n];
    let mut side_force = vec![0.0; model.elements.len()];
    tension[n - 1] = bit_tension;
    torque[n - 1] = bit_torque;
    for k in (0..model.elements.len()).rev() {
        let (f_top, dm, side) = step(&model.elements[k], mu, tension[k + 1], op);
        tension[k] = f_top;
        torque[k] = torque[k + 1] + dm;
        side_force[k] = side;
    }
    CaseResult {
        tension,
        torque,
        side_force,
    }
}

/// All three operations and the buckling state along the string.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueDrag {
    /// Pick-up.
    pub hoisting: CaseResult,
    /// Slack-off.
    pub lowering: CaseResult,
    /// Rotating, with the bit loads (off bottom when they are zero).
    pub rotating: CaseResult,
    /// Worst buckling state of the three operations at each node.
    pub buckling: Vec<Buckling>,
}

/// Runs hoisting and lowering off bottom (free bit), rotating with the bit loads, and flags
/// buckling at each node (section properties of the element below the node; the bit node
/// takes those of the element above).
pub fn analyse(
    model: &StringModel,
    mu: f64,
    bit: BitLoads,
    formulation: Formulation,
) -> TorqueDrag {
    let off_bottom = |op| solve_case(model, mu, op, 0.0, 0.0, formulation);
    // The three operations are independent sweeps of the same model: run side by side.
    let ((hoisting, lowering), rotating) = rayon::join(
        || {
            rayon::join(
                || off_bottom(Operation::Hoisting),
                || off_bottom(Operation::Lowering),
            )
        },
        || {
            solve_case(
                model,
                mu,
                Operation::Rotating,
                -bit.wob,
                bit.tob,
                formulation,
            )
        },
    );
    let last = model.elements.len().saturating_sub(1);
    let buckling = model
        .nodes
        .iter()
        .enumerate()
        .map(|(k, node)| {
            let tension = hoisting.tension[k]
                .min(lowering.tension[k])
                .min(rotating.tension[k]);
            let s = &model.sections[model.elements[k.min(last)].section];
            // The most compressive case decides: the state is monotone in compression.
            buckling::classify(
                tension,
                s.bending_stiffness,
                s.weight_buoyed,
                node.inc,
                s.clearance,
            )
        })
        .collect();
    TorqueDrag {
        hoisting,
        lowering,
        rotating,
        buckling,
    }
}

/// Per-node values for plotting (e.g. the Rerun sink): position, tensions, torque and side
/// force per length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationSample {
    /// Measured depth (m).
    pub md: f64,
    /// North (m).
    pub north: f64,
    /// East (m).
    pub east: f64,
    /// True vertical depth (m).
    pub tvd: f64,
    /// Effective tension hoisting, lowering, rotating (N).
    pub tension: [f64; 3],
    /// Torque while rotating (N m).
    pub torque: f64,
    /// Side force per length while rotating (N/m), of the element below the node (the bit
    /// node: the element above).
    pub side_force: f64,
}

/// Flattens a model and its result into one [`StationSample`] per node.
pub fn station_samples(model: &StringModel, result: &TorqueDrag) -> Vec<StationSample> {
    let last = model.elements.len().saturating_sub(1);
    model
        .nodes
        .iter()
        .enumerate()
        .map(|(k, node)| {
            let e = k.min(last);
            StationSample {
                md: node.md,
                north: node.pos.x,
                east: node.pos.y,
                tvd: node.pos.z,
                tension: [
                    result.hoisting.tension[k],
                    result.lowering.tension[k],
                    result.rotating.tension[k],
                ],
                torque: result.rotating.torque[k],
                side_force: result.rotating.side_force[e] / model.elements[e].length,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_cos_is_the_arc_average_of_cos() {
        let mean_cos = |a1, a2| mean_inclination(a1, a2).2;
        // (sin a2 - sin a1)/(a2 - a1) computed directly, well away from a1 = a2.
        let (a1, a2) = (0.3, 1.1);
        assert!((mean_cos(a1, a2) - (a2.sin() - a1.sin()) / (a2 - a1)).abs() < 1e-15);
        // The series branch joins the limit cos(a) at a1 = a2.
        assert!((mean_cos(0.7, 0.7) - 0.7f64.cos()).abs() < 1e-16);
        // Just inside the series branch (h = 0.0099): the direct quotient loses
        // ~1e-16/0.02 = 5e-15 to cancellation; the series error is ~1e-22. 1e-13 bounds both.
        let (b1, b2) = (0.7, 0.7 + 0.0198);
        assert!((mean_cos(b1, b2) - (b2.sin() - b1.sin()) / (b2 - b1)).abs() < 1e-13);
        // Both sides of the switch agree with sin(h)/h.
        for h in [0.0099999, 0.0100001] {
            assert!((sinc(h) - f64::sin(h) / h).abs() < 1e-16);
        }
    }
}
