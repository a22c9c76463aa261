//! Stick-slip map (the seed's Figure 16 idea) in memory: `stick_fraction` over a grid of set
//! top speed and applied WOB, run in parallel with rayon, for studies in code (the tests,
//! `examples/stick_slip_map.rs`). `rackdrill sweep` runs the same map as a design study
//! (`crate::study`: `--speeds` and `--wobs` are its keys `drive.top_speed` and
//! `axial.applied_wob`), written to a file as it runs.

use rayon::prelude::*;

use super::params::BhaScenario;
use super::{BhaError, BhaMetrics, run_scenario};

/// One grid point of the map.
#[derive(Debug, Clone)]
pub struct SweepPoint {
    /// Set top speed (rad/s).
    pub top_speed: f64,
    /// Applied WOB F_0 (N).
    pub applied_wob: f64,
    /// Metrics, or the diagnostic of a run that stopped.
    pub outcome: Result<BhaMetrics, String>,
}

/// `n` evenly spaced values from `lo` to `hi` inclusive (`[lo]` when `n == 1`).
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// The scenario with another set top speed and applied WOB; `base` must have no `[well]`
/// table (whose hook load sets the WOB).
pub fn variant(base: &BhaScenario, top_speed: f64, applied_wob: f64) -> BhaScenario {
    let mut sc = base.clone();
    sc.drive.top_speed = top_speed;
    sc.axial.applied_wob = applied_wob;
    sc
}

/// The grid points `(top_speed, applied_wob)` in grid order: WOB outer, speed inner, so the
/// map's rows run through every speed at the first WOB, then the next. Point `i` of this list
/// is grid index `i` (0-based), the index [`Shard`] slices by.
pub fn grid(speeds: &[f64], wobs: &[f64]) -> Vec<(f64, f64)> {
    wobs.iter()
        .flat_map(|&w| speeds.iter().map(move |&s| (s, w)))
        .collect()
}

/// Runs the grid `speeds x wobs` in parallel; `on_done` is called once per finished point
/// (from worker threads) to drive a progress bar.
pub fn sweep<F>(base: &BhaScenario, speeds: &[f64], wobs: &[f64], on_done: F) -> Vec<SweepPoint>
where
    F: Fn() + Sync,
{
    sweep_points(base, &grid(speeds, wobs), on_done)
}

/// Runs the given `(top_speed, applied_wob)` points in parallel, results in their order;
/// `on_done` as for [`sweep`].
pub fn sweep_points<F>(base: &BhaScenario, points: &[(f64, f64)], on_done: F) -> Vec<SweepPoint>
where
    F: Fn() + Sync,
{
    points
        .par_iter()
        .map(|&(top_speed, applied_wob)| {
            let outcome = run_scenario(&variant(base, top_speed, applied_wob))
                .map(|(_, m)| m)
                .map_err(|e: BhaError| e.to_string());
            on_done();
            SweepPoint {
                top_speed,
                applied_wob,
                outcome,
            }
        })
        .collect()
}

/// The region of a map free of stick-slip: how many of its grid points ran to the end with
/// stick fraction exactly 0 (the bit never stuck in the metrics window, `BhaMetrics`), out of
/// all its points; a run that stopped counts as not free.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StickFree {
    /// Grid points with stick fraction 0.
    pub free: usize,
    /// Grid points whose run stopped (no metrics).
    pub failed: usize,
    /// All grid points of the map.
    pub points: usize,
}

impl StickFree {
    /// Counts the stick-free points of a map.
    pub fn of(points: &[SweepPoint]) -> Self {
        Self::count(points.iter().map(|p| match &p.outcome {
            Ok(m) => (Some(m.stick_fraction), false),
            Err(_) => (None, true),
        }))
    }

    /// Counts the stick-free points among `(stick fraction, failed)` of each point (a design
    /// study's `stick_fraction` column and its failed rows).
    pub fn count(points: impl IntoIterator<Item = (Option<f64>, bool)>) -> Self {
        let mut c = Self {
            free: 0,
            failed: 0,
            points: 0,
        };
        for (fraction, failed) in points {
            c.points += 1;
            c.failed += usize::from(failed);
            c.free += usize::from(!failed && fraction == Some(0.0));
        }
        c
    }

    /// The stick-slip-free share `free / points`, `None` for an empty map.
    pub fn share(&self) -> Option<f64> {
        (self.points > 0).then(|| self.free as f64 / self.points as f64)
    }
}
