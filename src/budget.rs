//! Run-size guards: what a run needs (bodies, steps, memory), estimated from its inputs before
//! anything is built, and the fixed bounds past which a command exits 2 naming the key
//! (`docs/scenario.md`, "Run-size guards").
//!
//! Each estimate is closed-form arithmetic on the inputs, O(1) in the element or segment count
//! (O(sections) for the 3D string): never a model build, so a guard answers at once even for
//! an input that would take hours or more memory than the machine has. The time steps are the
//! models' own rules, computed from the same shared functions where the model has one
//! ([`crate::prototype::settings::Settings::substep_for`], [`crate::string3d::model::WaveSpeeds`]);
//! the unit tests hold every estimate to the built model's step on the shipped cases.
//!
//! Memory is `bodies x bytes per body` (measured, `docs/scenario.md`) `+` the record
//! (`samples x (channels + 1) x 8` bytes, the time column included) `+` what a run holds beyond
//! its bodies (the dense matrices of `compare-rigs`, the viewer's frames of the 3D string).
//! Work is `bodies x steps` (body-steps, the cost of a run on one core) plus the dense eigen
//! solves of `compare-rigs`.
//!
//! Imports run one way: [`crate::run`] and the commands call the guards here, and
//! [`crate::error::Error`] wraps their [`Overrun`] (exit code 2); this file names neither (the
//! model choice arrives as [`Models`], which `crate::run::ModelChoice::models` gives).

use std::cmp::Ordering;
use std::f64::consts::PI;
use std::fmt;
use std::path::{Path, PathBuf};

use crate::analytical::chain::ChainParams;
use crate::analytical::drilling::DrillingParams;
use crate::bha::BhaScenario;
use crate::prototype::string::ElementConstants;
use crate::results::channels::{
    CHAIN_CHANNELS, DRILLING_CHANNELS, GEAR_CHANNELS, HOIST_CHANNELS, prototype_channels,
};
use crate::scenario::hoist::DrawworksHoist;
use crate::scenario::{MassModel, Operation, RigKind, Scenario, TopConnection};
use crate::string3d::model::{WaveSpeeds, section_segment_count, wall_omega};
use crate::well::string::{DrillString, PlacedSection};

/// One gibibyte (bytes).
pub const GIB: f64 = 1024.0 * 1024.0 * 1024.0;

/// The fixed bounds of a run (`docs/scenario.md`, "Run-size guards"); a run whose estimate
/// passes one exits 2 unless `--allow-large` is given.
///
/// Chosen against the machine the crate is developed and checked on (24 GiB of memory, two
/// cores) and the shipped cases, whose largest estimates sit far below every bound (the unit
/// tests hold each shipped scenario, model and fidelity, and each `rackdrill validate` run, to
/// at most a hundredth of each bound).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Memory (bytes); default 4 GiB: a sixth of the 24 GiB machine, so that the three
    /// concurrent runs of a sweep or the operations of the 3D string on their threads, a build
    /// beside them and the allocator's slack (a `Vec` doubles as it grows) still fit.
    /// The largest shipped run needs about 34 MiB (the 3D string on the shipped survey with the
    /// viewer's frames of `--rerun`).
    pub memory: f64,
    /// Integration steps of one command (all its runs); default 1e9, the bound that holds the
    /// one-body models (for them work is steps): a step of the drilling SDOF costs about 0.1 us,
    /// one of the coupled BHA model's Dormand-Prince about 5 us (dev build), so 1e9 steps is
    /// minutes to about an hour. The largest shipped command takes about 1.5e6
    /// (`compare-rigs --drilling`, four 240 s runs of the WOB loop).
    pub steps: f64,
    /// Work (body-steps: bodies x steps, summed over the runs); default 1e10. Measured per
    /// body-step on the development machine: 0.3 us for the analytical chain and the rig
    /// prototype (dev build), 0.7 us for the 3D string (release, `docs/string3d.md`, "Cost"),
    /// so 1e10 is one to two hours on one core. The largest shipped run needs about 3e7 (the
    /// 3D string on the shipped survey at its default 10 m segments).
    pub work: f64,
}

impl Bounds {
    /// The stated bounds.
    pub const FIXED: Self = Self {
        memory: 4.0 * GIB,
        steps: 1e9,
        work: 1e10,
    };
}

impl Default for Bounds {
    fn default() -> Self {
        Self::FIXED
    }
}

/// Measured memory per body (bytes), each the slope of a least-squares line through the peak
/// resident set (`/usr/bin/time -v`, "Maximum resident set size") of runs at several sizes,
/// dev build (`docs/scenario.md`, "Run-size guards", where the runs are listed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyBytes {
    /// One segment of the 3D string with its share of the relaxation's and the three
    /// operations' rapier worlds (the operations run side by side): fitted 7 436 B over full
    /// runs of 200 to 3 000 segments with three threads.
    pub string3d_segment: f64,
    /// One body of the rig prototype (its URDF text, the parsed tree, the rapier body and
    /// joint): fitted 35 247 B over 1 000 to 30 000 elements.
    pub prototype_body: f64,
    /// One node of the analytical chain (its tridiagonal matrices, factor, state and RK4
    /// stages): fitted 236 B over 1 000 to 100 000 elements.
    pub chain_node: f64,
    /// The dense matrices of `compare-rigs` per squared node count (its clamped and hoisted
    /// frequencies, the WOB loop's state matrix and eigenvalues): 88 B (tripping, 500 to 2 000
    /// elements) and 30 B per squared state (drilling, 100 to 400 elements, 120 B per squared
    /// node), rounded up to one bound for both.
    pub dense_node_squared: f64,
    /// One segment of one frame of the viewer's history (`--rerun`): its centre, tension and
    /// wall force, `3 x 8 + 8 + 3 x 8` bytes.
    pub frame_segment: f64,
}

impl BodyBytes {
    /// The measured values.
    pub const MEASURED: Self = Self {
        string3d_segment: 7.5e3,
        prototype_body: 36e3,
        chain_node: 240.0,
        dense_node_squared: 128.0,
        frame_segment: 56.0,
    };
}

/// Work of the dense eigen solves of `compare-rigs` per cubed node count, in body-steps: 184 s
/// at 2 000 elements (dev build; 23 ns per cubed node) against 0.3 us per body-step of the
/// chain.
pub const DENSE_WORK_PER_NODE_CUBED: f64 = 1.0 / 12.0;

/// What one run needs: bodies, steps, memory and work, with what they were derived from.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// The model, as the message names it (`the analytical chain`).
    pub model: &'static str,
    /// Bodies (nodes, segments, rigid bodies).
    pub bodies: f64,
    /// What a body is, plural (`nodes`, `segments`, `bodies`).
    pub body: &'static str,
    /// Bytes per body ([`BodyBytes`]).
    pub bytes_per_body: f64,
    /// Integration steps.
    pub steps: f64,
    /// The time step (s): the model's rule, or `simulation.time_step`.
    pub step: f64,
    /// Simulated time (s).
    pub duration: f64,
    /// Samples of the record.
    pub samples: f64,
    /// Channels of the record (the time column not counted).
    pub channels: f64,
    /// Memory beyond the bodies and the record (bytes), and what holds it.
    pub extra_bytes: (f64, &'static str),
    /// Work beyond the body-steps (body-steps), the dense eigen solves.
    pub extra_work: f64,
}

impl Estimate {
    /// The record's bytes, `samples x (channels + 1) x 8`.
    pub fn record_bytes(&self) -> f64 {
        self.samples * (self.channels + 1.0) * 8.0
    }

    /// Memory (bytes): bodies x bytes per body + record + extra.
    pub fn bytes(&self) -> f64 {
        self.bodies * self.bytes_per_body + self.record_bytes() + self.extra_bytes.0
    }

    /// Work (body-steps): bodies x steps + extra.
    pub fn work(&self) -> f64 {
        self.bodies * self.steps + self.extra_work
    }

    fn memory_detail(&self) -> String {
        let mut terms = Vec::new();
        if self.bytes_per_body > 0.0 {
            terms.push(format!(
                "{} {} x {}",
                count(self.bodies),
                self.body,
                bytes(self.bytes_per_body)
            ));
        }
        if self.samples > 0.0 {
            terms.push(format!(
                "a record of {} samples x {} channels x 8 B",
                count(self.samples),
                count(self.channels + 1.0)
            ));
        }
        if self.extra_bytes.0 > 0.0 {
            terms.push(format!(
                "{} of {}",
                bytes(self.extra_bytes.0),
                self.extra_bytes.1
            ));
        }
        terms.join(" + ")
    }

    fn steps_detail(&self) -> String {
        format!(
            "{} s simulated at a {} s step",
            number(self.duration),
            number(self.step)
        )
    }

    fn work_detail(&self) -> String {
        let mut s = format!(
            "{} steps x {} {}",
            count(self.steps),
            count(self.bodies),
            self.body
        );
        if self.extra_work > 0.0 {
            s += &format!(" + {} of dense eigen solves", count(self.extra_work));
        }
        s
    }
}

/// The runs of one command, in the order they run: their memory, steps and work add up (a
/// command keeps every run's record until it reports).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plan {
    /// The runs.
    pub runs: Vec<Estimate>,
}

/// One of the three bounded quantities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Memory (bytes).
    Memory,
    /// Integration steps.
    Steps,
    /// Body-steps.
    Work,
}

impl Quantity {
    const ALL: [Self; 3] = [Self::Memory, Self::Steps, Self::Work];

    fn bound(self, b: &Bounds) -> f64 {
        match self {
            Self::Memory => b.memory,
            Self::Steps => b.steps,
            Self::Work => b.work,
        }
    }

    fn of(self, e: &Estimate) -> f64 {
        match self {
            Self::Memory => e.bytes(),
            Self::Steps => e.steps,
            Self::Work => e.work(),
        }
    }

    fn show(self, v: f64) -> String {
        match self {
            Self::Memory => bytes(v),
            Self::Steps => format!("{} steps", count(v)),
            Self::Work => format!("{} body-steps", count(v)),
        }
    }

    fn detail(self, e: &Estimate) -> String {
        match self {
            Self::Memory => e.memory_detail(),
            Self::Steps => e.steps_detail(),
            Self::Work => e.work_detail(),
        }
    }
}

impl Plan {
    /// One run.
    pub fn one(e: Estimate) -> Self {
        Self { runs: vec![e] }
    }

    /// The plan's total of `q`.
    pub fn total(&self, q: Quantity) -> f64 {
        self.runs.iter().map(|e| q.of(e)).sum()
    }

    /// Memory (bytes) of all runs.
    pub fn bytes(&self) -> f64 {
        self.total(Quantity::Memory)
    }

    /// Steps of all runs.
    pub fn steps(&self) -> f64 {
        self.total(Quantity::Steps)
    }

    /// Work (body-steps) of all runs.
    pub fn work(&self) -> f64 {
        self.total(Quantity::Work)
    }

    /// The first quantity whose total passes its bound, in the order memory (what stops the
    /// machine), steps, work; a total that is not a number passes.
    pub fn exceeds(&self, bounds: &Bounds) -> Option<Quantity> {
        Quantity::ALL
            .into_iter()
            .find(|q| passes(self.total(*q), q.bound(bounds)))
    }

    /// "`model` needs about X (detail)" for `q`, each run's detail for several runs.
    fn needs(&self, q: Quantity) -> String {
        match self.runs.as_slice() {
            [e] => format!(
                "{} needs about {} ({})",
                e.model,
                q.show(q.of(e)),
                q.detail(e)
            ),
            runs => {
                let parts: Vec<String> = runs
                    .iter()
                    .map(|e| format!("{}: {}, {}", e.model, q.show(q.of(e)), q.detail(e)))
                    .collect();
                format!(
                    "the runs need about {} in all ({})",
                    q.show(self.total(q)),
                    parts.join("; ")
                )
            }
        }
    }
}

/// True when `total` passes `bound`: above it, or not a number.
fn passes(total: f64, bound: f64) -> bool {
    !matches!(
        total.partial_cmp(&bound),
        Some(Ordering::Less | Ordering::Equal)
    )
}

/// A run past a bound: the input file (when there is one), the key or flag whose value makes
/// it so, and the estimate against the bound (exit code 2).
#[derive(Debug, Clone, PartialEq)]
pub struct Overrun {
    /// The input file.
    pub file: Option<PathBuf>,
    /// The key or flag: `drillstring.elements`, `simulation.duration`, `--duration`,
    /// `--segment-length`.
    pub key: String,
    /// Which bound.
    pub quantity: Quantity,
    /// The estimate (bytes, steps or body-steps).
    pub estimate: f64,
    /// The bound.
    pub bound: f64,
    /// "the prototype needs about 3.4 GiB (...), above the bound of 4 GiB; --allow-large runs
    /// it anyway".
    pub reason: String,
}

impl fmt::Display for Overrun {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}: ", file.display())?;
        }
        write!(f, "{}: {}", self.key, self.reason)
    }
}

impl std::error::Error for Overrun {}

/// The flag that lifts the bounds, as the messages name it.
pub const ALLOW_LARGE: &str = "--allow-large";

/// The keys a message may name: the size (elements, segment length) and the simulated time.
#[derive(Debug, Clone, PartialEq)]
pub struct Keys {
    /// The key that sets the bodies and the step (`drillstring.elements`, `--segment-length`).
    pub size: Option<&'static str>,
    /// The key that sets the simulated time (`simulation.duration` or `--duration`).
    pub duration: Option<&'static str>,
}

/// Checks `plan` against `bounds`. The key named is the size key when the plan at the smallest
/// size (`baseline`: one element) passes the same bound, else the duration key: the input
/// that, changed back, brings the run within it.
pub fn check(
    plan: &Plan,
    baseline: Option<&Plan>,
    keys: &Keys,
    file: Option<&Path>,
    bounds: &Bounds,
) -> Result<(), Overrun> {
    let Some(q) = plan.exceeds(bounds) else {
        return Ok(());
    };
    let size_fits = baseline.is_some_and(|b| b.total(q) <= q.bound(bounds));
    let key = match (keys.size, keys.duration) {
        (Some(size), Some(duration)) => {
            if size_fits {
                size
            } else {
                duration
            }
        }
        (Some(k), None) | (None, Some(k)) => k,
        (None, None) => "input",
    };
    let bound = q.bound(bounds);
    Err(Overrun {
        file: file.map(Path::to_path_buf),
        key: key.to_owned(),
        quantity: q,
        estimate: plan.total(q),
        bound,
        reason: format!(
            "{}, above the bound of {}; {ALLOW_LARGE} runs it anyway",
            plan.needs(q),
            q.show(bound)
        ),
    })
}

/// `--duration` when the run's duration is not the file's, else `simulation.duration`.
fn duration_key(duration: f64, file_duration: f64) -> &'static str {
    if duration == file_duration {
        "simulation.duration"
    } else {
        "--duration"
    }
}

/// Which rig models a run builds (`crate::run::ModelChoice::models`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Models {
    /// The analytical model runs.
    pub analytical: bool,
    /// The prototype runs.
    pub prototype: bool,
}

/// Checks a rig scenario's run of `duration` seconds on `models` against [`Bounds::FIXED`];
/// the prototype at its largest fidelity (the mast's nodes, and the carriage and pinions of a
/// compliant gear), the bound holding whichever `--fidelity` runs.
pub fn guard_scenario(
    scenario: &Scenario,
    path: &Path,
    duration: f64,
    models: Models,
    allow_large: bool,
) -> Result<(), Overrun> {
    if allow_large {
        return Ok(());
    }
    let plan = scenario_plan(scenario, duration, models);
    let baseline = scenario_plan(&one_element(scenario), duration, models);
    let keys = Keys {
        size: Some("drillstring.elements"),
        duration: Some(duration_key(duration, scenario.simulation.duration)),
    };
    check(&plan, Some(&baseline), &keys, Some(path), &Bounds::FIXED)
}

/// Checks a coupled-BHA scenario's run of `duration` seconds against [`Bounds::FIXED`].
pub fn guard_bha(
    scenario: &BhaScenario,
    path: &Path,
    duration: f64,
    allow_large: bool,
) -> Result<(), Overrun> {
    if allow_large {
        return Ok(());
    }
    let keys = Keys {
        size: None,
        duration: Some(duration_key(duration, scenario.simulation.duration)),
    };
    check(
        &Plan::one(bha(scenario, duration)),
        None,
        &keys,
        Some(path),
        &Bounds::FIXED,
    )
}

/// Which comparison of `compare-rigs`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RigComparison {
    /// The same tripping run on both rigs (`--tripping`).
    Tripping,
    /// The WOB loop's two step runs on both rigs (`--drilling`).
    Drilling,
}

/// Checks `compare-rigs` on a scenario for `duration` seconds against [`Bounds::FIXED`].
pub fn guard_compare_rigs(
    scenario: &Scenario,
    path: &Path,
    duration: f64,
    comparison: RigComparison,
    allow_large: bool,
) -> Result<(), Overrun> {
    if allow_large {
        return Ok(());
    }
    let plan = |s: &Scenario| match comparison {
        RigComparison::Tripping => compare_tripping(s, duration),
        RigComparison::Drilling => compare_drilling(s, duration),
    };
    let keys = Keys {
        size: Some("drillstring.elements"),
        duration: Some(duration_key(duration, scenario.simulation.duration)),
    };
    check(
        &plan(scenario),
        Some(&plan(&one_element(scenario))),
        &keys,
        Some(path),
        &Bounds::FIXED,
    )
}

/// Checks the 3D string of `torque-drag --model prototype` against [`Bounds::FIXED`]: the
/// string file's sections placed in the well (`sections`), `settings` (its
/// `--segment-length`), the viewer's sampling interval when `--rerun` records the operations.
/// `file` is the survey or profile.
pub fn guard_string3d(
    sections: &[PlacedSection],
    string: &DrillString,
    settings: &crate::string3d::Settings,
    viewer_interval: Option<f64>,
    file: &Path,
    allow_large: bool,
) -> Result<(), Overrun> {
    if allow_large {
        return Ok(());
    }
    let keys = Keys {
        size: Some("--segment-length"),
        duration: None,
    };
    check(
        &Plan::one(string3d(sections, string, settings, viewer_interval)),
        None,
        &keys,
        Some(file),
        &Bounds::FIXED,
    )
}

/// The scenario with one pipe element: the baseline that tells the elements from the
/// simulated time as the cause of an estimate.
fn one_element(s: &Scenario) -> Scenario {
    let mut one = s.clone();
    one.drillstring.elements = 1;
    one
}

/// The runs of a rig scenario on `models`: the analytical model, then the prototype.
pub fn scenario_plan(s: &Scenario, duration: f64, models: Models) -> Plan {
    let mut plan = Plan::default();
    if models.analytical {
        plan.runs.push(analytical(s, duration));
    }
    if models.prototype {
        plan.runs.push(prototype(s, duration));
    }
    plan
}

/// Steps and samples of `crate::integrate::rk4` over `duration` at `rate` Hz with steps of at
/// most `dt`: every output interval `1/rate` is cut into `ceil(1 / (rate dt))` equal steps, so
/// `ceil(duration rate) ceil(1 / (rate dt))` steps and at most `ceil(duration rate) + 1`
/// samples.
pub fn rk4_counts(duration: f64, rate: f64, dt: f64) -> (f64, f64) {
    let intervals = (duration * rate - 1e-9).ceil().max(1.0);
    let substeps = (1.0 / (rate * dt)).ceil().max(1.0);
    (intervals * substeps, intervals + 1.0)
}

/// An RK4 run of `nodes` nodes at step `dt` with `channels` channels.
fn rk4_run(
    model: &'static str,
    nodes: f64,
    dt: f64,
    (duration, rate): (f64, f64),
    channels: usize,
) -> Estimate {
    let (steps, samples) = rk4_counts(duration, rate, dt);
    Estimate {
        model,
        bodies: nodes,
        body: "nodes",
        bytes_per_body: BodyBytes::MEASURED.chain_node,
        steps,
        step: dt,
        duration,
        samples,
        channels: channels as f64,
        extra_bytes: (0.0, ""),
        extra_work: 0.0,
    }
}

/// The RK4 step of the n-element tripping chain, `crate::analytical::tripping::default_time_step`
/// in closed form: a twentieth of the shortest period, `dt = 0.05 (2 pi) / omega_max` with
/// `omega_max^2 = f k_e / m_e = f n^2 k_p / m_pipe` (`f` = 12 consistent, 4 lumped; `k_e = n
/// k_p`, `m_e = m_pipe / n`), or with a compliant top `k_c / (m_e/3 + m_p1)` (`m_e/2` lumped)
/// where that is higher; `simulation.time_step` replaces it.
pub fn chain_time_step(s: &Scenario) -> f64 {
    if let Some(dt) = s.simulation.time_step {
        return dt;
    }
    let p = ChainParams::of(s);
    let n = p.elements as f64;
    let (k_e, m_e) = (p.stiffness * n, p.pipe_mass / n);
    let (factor, share) = match p.mass_model {
        MassModel::Consistent => (12.0, 3.0),
        MassModel::Lumped => (4.0, 2.0),
    };
    let mut omega2 = factor * k_e / m_e;
    if let TopConnection::Compliant { stiffness, .. } = s.drillstring.top_connection {
        omega2 = omega2.max(stiffness / (m_e / share + p.top_mass));
    }
    0.05 * 2.0 * PI / omega2.sqrt()
}

/// The driven chain's step on the rack motors (`crate::analytical::driven`) or the drawworks
/// chain's (`crate::analytical::drawworks`): a twentieth of the lumped chain's highest period,
/// `omega^2 = 4 n^2 k_p / m_pipe`, or of the block on the rope at the crown `k_r / m_top`
/// where that is higher, and at most a twentieth of the drive's lag `tau`.
fn driven_time_step(s: &Scenario, rope: Option<(f64, f64)>, tau: f64) -> f64 {
    let p = ChainParams::of(s);
    let ne = p.elements as f64;
    let mut omega2 = 4.0 * p.stiffness * ne / (p.pipe_mass / ne);
    if let Some((k_rope, m_top)) = rope {
        omega2 = omega2.max(k_rope / m_top);
    }
    (0.05 * 2.0 * PI / omega2.sqrt()).min(0.05 * tau)
}

/// The rope at the crown and the travelling mass `(k_r, m_top)` of a drawworks table.
fn rope_at_crown(s: &Scenario) -> Option<(f64, f64)> {
    let d = s.rig.drawworks.as_ref()?;
    let h = DrawworksHoist::of(d);
    Some((
        h.stiffness(h.crown_height),
        s.rig.top_drive_mass + d.block_mass,
    ))
}

/// The analytical run `crate::analytical::run::run` makes of `s`: the drawworks chain on a
/// drawworks rig; the n-element chain for tripping (and drilling with n > 1 and no rock or
/// pinion force); the drilling SDOF (`dt = min(T_n / 50, m / (c + K_rock))`); the force-control
/// lag (`dt = min(tau / 20, 1 / rate)`).
pub fn analytical(s: &Scenario, duration: f64) -> Estimate {
    let rate = s.simulation.output_rate;
    let nodes = s.drillstring.elements as f64 + 1.0;
    let hoist = HOIST_CHANNELS.len() + 1;
    if s.rig.kind == RigKind::Drawworks {
        let tau = s
            .rig
            .drawworks
            .as_ref()
            .map_or(s.rig.motor_time_constant, |d| d.motor_time_constant);
        let dt = driven_time_step(s, rope_at_crown(s), tau);
        return rk4_run("the drawworks chain", nodes, dt, (duration, rate), hoist);
    }
    let chain = |s: &Scenario| {
        rk4_run(
            "the analytical chain",
            nodes,
            chain_time_step(s),
            (duration, rate),
            HOIST_CHANNELS.len() + CHAIN_CHANNELS.len(),
        )
    };
    match s.operation {
        Operation::Tripping { .. } => chain(s),
        Operation::Drilling {
            pinion_force: None,
            rock_resistance,
            ..
        } if s.drillstring.elements > 1 && rock_resistance == 0.0 => chain(s),
        Operation::Drilling { .. } => {
            let p = DrillingParams::of(s).expect("a drilling operation");
            let dt = s.simulation.time_step.unwrap_or(
                (2.0 * PI / p.omega_n() / 50.0).min(p.mass / (p.damping + p.rock_resistance)),
            );
            let mut e = rk4_run(
                "the drilling model",
                1.0,
                dt,
                (duration, rate),
                DRILLING_CHANNELS.len(),
            );
            e.body = "body";
            e
        }
        Operation::ForceControl { .. } => {
            let dt = (s.rig.motor_time_constant / 20.0).min(1.0 / rate);
            let mut e = rk4_run("the force-control model", 1.0, dt, (duration, rate), 2);
            e.body = "body";
            e
        }
    }
}

/// The prototype's substep: `crate::prototype::settings::Settings::substep_for` on the
/// elements' constants (`min(max_substep, 1 / omega_max, 1 / omega_t)`, `omega_max = 2
/// sqrt(k_e / m_e) = (2 n / L) sqrt(E A / w)`), the block on the rope at the crown
/// (`omega h <= 0.1`) on a drawworks rig, the coupling step's bound where a `[gear]` meshes on
/// a rack-and-pinion rig (`Settings::derrick_mesh_max_substep`, which the full fidelity's
/// flexible mast and tooth contact need; an upper bound of the steps for the other
/// fidelities), the flexible mast's `1 / omega_max`, at most `simulation.time_step`: the rule of
/// `crate::prototype::scenario_run::params` at the full fidelity.
pub fn prototype_substep(s: &Scenario) -> f64 {
    let settings = crate::prototype::settings::Settings::default();
    let mut h = settings.substep_for(&ElementConstants::of(&s.drillstring), 0.0);
    if s.rig.kind == RigKind::Drawworks
        && let Some((k, m)) = rope_at_crown(s)
    {
        h = h.min(0.1 / (k / m).sqrt());
    }
    if s.gear.is_some() && s.rig.kind == RigKind::RackAndPinion {
        h = h.min(settings.derrick_mesh_max_substep);
    }
    // The flexible mast's highest mode (`DerrickParams::omega_max`), as the full fidelity has it.
    let mast = crate::prototype::urdf_gen::DerrickParams::of(&s.rig.derrick);
    h = h.min(1.0 / mast.omega_max());
    s.simulation.time_step.map_or(h, |dt| dt.min(h))
}

/// The prototype run of `s`: `n + 1` pipe nodes, the top drive, the flexible mast's nodes and, with a
/// `[gear]` table on a rack-and-pinion rig, the carriage and the pinions; `round(duration / h)`
/// substeps. It samples every `k = max(1, round(1 / (rate h)))` substeps, at most
/// `min(steps, 1.5 duration rate) + 1` samples (`k = 1` samples every step, and for `k >= 2`
/// `1 / (rate h k) <= 1.25`): an upper bound that grows with the elements and the duration,
/// as the rounded count need not. The gear channels count per pinion.
pub fn prototype(s: &Scenario, duration: f64) -> Estimate {
    let h = prototype_substep(s);
    let gear = s.gear.is_some() && s.rig.kind == RigKind::RackAndPinion;
    let pinions = f64::from(s.rig.pinions);
    let mast = crate::prototype::urdf_gen::MAST_LINKS as f64;
    let bodies =
        s.drillstring.elements as f64 + 2.0 + mast + if gear { pinions + 1.0 } else { 0.0 };
    let steps = (duration / h).round();
    let channels = prototype_channels().count() as f64
        + if gear {
            pinions * GEAR_CHANNELS.len() as f64
        } else {
            0.0
        };
    Estimate {
        model: "the prototype",
        bodies,
        body: "bodies",
        bytes_per_body: BodyBytes::MEASURED.prototype_body,
        steps,
        step: h,
        duration,
        samples: steps.min((1.5 * duration * s.simulation.output_rate).ceil()) + 1.0,
        channels,
        extra_bytes: (0.0, ""),
        extra_work: 0.0,
    }
}

/// The coupled BHA model's run: one body; Dormand-Prince never steps past `simulation.h_max`,
/// so it takes at least `ceil(duration / h_max)` steps (the tolerances may ask for more,
/// which no estimate can know before the run); `floor(duration rate) + 1` samples of its ten
/// channels.
pub fn bha(sc: &BhaScenario, duration: f64) -> Estimate {
    let sim = &sc.simulation;
    Estimate {
        model: "the coupled BHA model",
        bodies: 1.0,
        body: "body",
        bytes_per_body: 0.0,
        steps: (duration / sim.h_max).ceil(),
        step: sim.h_max,
        duration,
        samples: (duration * sim.output_rate).floor() + 1.0,
        channels: crate::bha::simulate::CHANNELS.len() as f64,
        extra_bytes: (0.0, ""),
        extra_work: 0.0,
    }
}

/// The dense matrices of `compare-rigs` over `nodes` nodes: memory and the eigen solves' work.
fn dense(nodes: f64) -> ((f64, &'static str), f64) {
    (
        (
            BodyBytes::MEASURED.dense_node_squared * nodes * nodes,
            "dense matrices",
        ),
        DENSE_WORK_PER_NODE_CUBED * nodes.powi(3),
    )
}

/// `compare-rigs --tripping`: the driven chain on the rack motors, then the drawworks chain,
/// with the dense frequency solves of both rigs (`crate::rigs::compare`).
pub fn compare_tripping(s: &Scenario, duration: f64) -> Plan {
    let nodes = s.drillstring.elements as f64 + 1.0;
    let rate = s.simulation.output_rate;
    let channels = HOIST_CHANNELS.len() + 1;
    let mut rack = rk4_run(
        "the rack-and-pinion chain",
        nodes,
        driven_time_step(s, None, s.rig.motor_time_constant),
        (duration, rate),
        channels,
    );
    (rack.extra_bytes, rack.extra_work) = dense(nodes);
    let tau = s
        .rig
        .drawworks
        .as_ref()
        .map_or(s.rig.motor_time_constant, |d| d.motor_time_constant);
    let drawworks = rk4_run(
        "the drawworks chain",
        nodes,
        driven_time_step(s, rope_at_crown(s), tau),
        (duration, rate),
        channels,
    );
    Plan {
        runs: vec![rack, drawworks],
    }
}

/// `compare-rigs --drilling`: on each rig the WOB loop's command-step and rock-step runs
/// (`crate::analytical::wob_control`), RK4 at `1 / |lambda|_max` of the closed loop, here
/// bounded by the lumped chain's highest mode `2 n sqrt(k_p / m_pipe)`, the bit's rock pole
/// `(K_rock + C_b) / m_n` (the harder of the two rocks) and the drive's lag `1 / tau`: an
/// estimate, not the solved spectrum, held to it on the shipped case by the unit tests.
pub fn compare_drilling(s: &Scenario, duration: f64) -> Plan {
    let p = ChainParams::of(s);
    let n = p.elements as f64;
    let nodes = n + 1.0;
    let rock = match s.operation {
        Operation::Drilling {
            rock_resistance, ..
        } => rock_resistance,
        _ => 0.0,
    };
    let rock = s
        .wob_control
        .map_or(rock, |w| rock.max(w.rock_resistance_after));
    let m_bit = p.bha_mass + 0.5 * p.pipe_mass / n;
    let tau = s.rig.motor_time_constant.min(
        s.rig
            .drawworks
            .as_ref()
            .map_or(f64::INFINITY, |d| d.motor_time_constant),
    );
    let radius = (2.0 * n * (p.stiffness / p.pipe_mass).sqrt())
        .max((rock + p.bha_drag) / m_bit)
        .max(1.0 / tau);
    let rate = s.simulation.output_rate;
    let runs = ["the rack-and-pinion WOB loop", "the drawworks WOB loop"].map(|model| {
        let mut e = rk4_run(
            model,
            nodes,
            1.0 / radius,
            (duration, rate),
            crate::analytical::wob_control::CHANNELS.len(),
        );
        e.steps *= 2.0;
        e.samples *= 2.0;
        (e.extra_bytes, e.extra_work) = dense(nodes);
        e
    });
    Plan {
        runs: runs.to_vec(),
    }
}

/// The 3D string's run (`crate::string3d::analyse_recorded`): each placed section cut into
/// `ceil(length / segment_length)` segments; the step `step_fraction 2 / omega_max`, the
/// highest of each section's element modes (`2 c / h`, `2 c_t / h`, the shear rocking) and
/// the wall's `sqrt(3 k_w / m')` (`docs/string3d.md`, "Time step"); the relaxation and the
/// three operations, each a multiple of the axial or torsional fundamental period
/// `4 sum h / c` (`crate::string3d::operation::Timing`). With `viewer_interval`, the three
/// operations' histories of a frame per interval.
pub fn string3d(
    sections: &[PlacedSection],
    string: &DrillString,
    settings: &crate::string3d::Settings,
    viewer_interval: Option<f64>,
) -> Estimate {
    let e = string.pipe.youngs_modulus;
    let (mut segments, mut omega_max, mut period_a, mut period_t) = (0.0, 0.0_f64, 0.0, 0.0);
    for (placed, section) in sections.iter().zip(&string.section) {
        let len = placed.bottom_md - placed.top_md;
        let n = section_segment_count(len, settings.segment_length);
        let h = len / n;
        let c = WaveSpeeds::of(section, e);
        omega_max = omega_max
            .max(c.element_omega(h))
            .max(wall_omega(settings.contact_stiffness, section.linear_mass));
        segments += n;
        period_a += 4.0 * len / c.axial;
        period_t += 4.0 * len / c.torsional;
    }
    let step = settings
        .time_step
        .unwrap_or(settings.step_fraction * 2.0 / omega_max);
    let span = settings.ramp_periods + settings.settle_periods + settings.window_periods;
    let (axial, torsional) = (span * period_a, span * period_t);
    let relax = settings.relax_periods * period_a;
    let steps = (relax / step).ceil() + 2.0 * (axial / step).ceil() + (torsional / step).ceil();
    let frames = viewer_interval.map_or(0.0, |dt| {
        2.0 * ((axial / dt).ceil() + 1.0) + (torsional / dt).ceil() + 1.0
    });
    Estimate {
        model: "the 3D string",
        bodies: segments,
        body: "segments",
        bytes_per_body: BodyBytes::MEASURED.string3d_segment,
        steps,
        step,
        duration: relax + 2.0 * axial + torsional,
        samples: 0.0,
        channels: 0.0,
        extra_bytes: (
            frames * segments * BodyBytes::MEASURED.frame_segment,
            "viewer frames",
        ),
        extra_work: 0.0,
    }
}

/// Bytes in binary units: `512 B`, `7.3 KiB`, `29.9 GiB`.
pub fn bytes(b: f64) -> String {
    const UNITS: [&str; 5] = ["KiB", "MiB", "GiB", "TiB", "PiB"];
    if b.is_nan() || b < 1024.0 {
        return format!("{b:.0} B");
    }
    let mut v = b;
    let mut unit = "B";
    for u in UNITS {
        if v < 1024.0 {
            break;
        }
        v /= 1024.0;
        unit = u;
    }
    let v = format!("{v:.1}");
    format!("{} {unit}", v.trim_end_matches(".0"))
}

/// A count: the integer below a million, else three significant digits (`4.28e6`).
pub fn count(x: f64) -> String {
    if x < 1e6 {
        format!("{x:.0}")
    } else {
        format!("{x:.2e}")
    }
}

/// A quantity: three significant digits (`0.0594`, `1.95e-4`, `60`).
fn number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        let s = format!("{x:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_owned()
    } else {
        format!("{x:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use std::path::{Path, PathBuf};

    use proptest::prelude::*;

    use super::*;
    use crate::analytical::run::chain_params;
    use crate::analytical::tripping::{TrippingModel, default_time_step};
    use crate::prototype::Fidelity;
    use crate::string3d::String3dModel;
    use crate::string3d::operation::Timing;
    use crate::well::WellError;
    use crate::well::min_curvature::WellPath;
    use crate::well::profile::read_profile;
    use crate::well::report::read_survey;
    use crate::well::string::read_string;

    const ALL: Models = Models {
        analytical: true,
        prototype: true,
    };
    const MODELS: [Models; 3] = [
        Models {
            analytical: true,
            prototype: false,
        },
        Models {
            analytical: false,
            prototype: true,
        },
        ALL,
    ];

    fn assets(dir: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets")
            .join(dir)
    }

    /// The shipped scenario files: the rig scenarios and the BHA scenarios.
    type Files<T> = Vec<(PathBuf, T)>;

    fn shipped() -> (Files<Scenario>, Files<BhaScenario>) {
        let mut files: Vec<PathBuf> = std::fs::read_dir(assets("scenarios"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        let (mut rigs, mut bhas) = (Vec::new(), Vec::new());
        for f in files {
            if std::fs::read_to_string(&f)
                .unwrap()
                .contains("model = \"bha\"")
            {
                bhas.push((f.clone(), BhaScenario::load(&f).unwrap()));
            } else {
                rigs.push((f.clone(), Scenario::load(&f).unwrap()));
            }
        }
        assert!(rigs.len() >= 8 && bhas.len() >= 2, "{rigs:?}");
        (rigs, bhas)
    }

    fn with_elements(s: &Scenario, n: usize) -> Scenario {
        let mut s = s.clone();
        s.drillstring.elements = n;
        s.drillstring.mass_model = MassModel::Lumped;
        s
    }

    /// The shipped wells of `torque-drag --model prototype` and `rackdrill validate`: the
    /// survey (CSV and WITSML) and the profile with the example string, the horizontal profile
    /// with its string.
    fn wells() -> Vec<(PathBuf, WellPath, DrillString)> {
        let w = assets("wells");
        let string = read_string(&w.join("example_string.toml")).unwrap();
        let horizontal = read_string(&w.join("horizontal_string.toml")).unwrap();
        let path = |stations: Result<Vec<_>, WellError>| {
            WellPath::from_survey(&stations.unwrap()).unwrap()
        };
        vec![
            (
                w.join("example_survey.csv"),
                path(read_survey(&w.join("example_survey.csv"), None)),
                string.clone(),
            ),
            (
                w.join("example_survey.xml"),
                path(read_survey(&w.join("example_survey.xml"), None)),
                string.clone(),
            ),
            (
                w.join("example_profile.toml"),
                path(read_profile(&w.join("example_profile.toml"))),
                string,
            ),
            (
                w.join("horizontal_profile.toml"),
                path(read_profile(&w.join("horizontal_profile.toml"))),
                horizontal,
            ),
        ]
    }

    fn string3d_of(path: &WellPath, string: &DrillString, segment_length: f64) -> Estimate {
        let settings = crate::string3d::Settings {
            segment_length,
            ..Default::default()
        };
        string3d(
            &string.place(path.total_md()).unwrap(),
            string,
            &settings,
            None,
        )
    }

    /// Every shipped case's plan: each rig scenario on each model; the validation runs
    /// (`crate::validation::cases`: the tripping, paper and drilling cases in 10 and 100 lumped
    /// elements over the scenario's duration on both models, the 300-element wave check at
    /// 2000 Hz over `2 L / c`); `compare-rigs` on
    /// the scenarios with a drawworks table; each BHA scenario over its own duration and
    /// `compare-wells`' 600 s; the 3D string on every shipped well, with the viewer's frames.
    fn shipped_plans() -> Vec<(String, Plan)> {
        let (rigs, bhas) = shipped();
        let mut plans = Vec::new();
        for (f, s) in &rigs {
            let name = f.file_name().unwrap().to_string_lossy().into_owned();
            let d = s.simulation.duration;
            for m in MODELS {
                plans.push((format!("{name} {m:?}"), scenario_plan(s, d, m)));
            }
            let validated = [
                "tripping_out.toml",
                "paper_tripping.toml",
                "drilling_start.toml",
            ];
            if validated.contains(&name.as_str()) {
                for n in [10, 100] {
                    plans.push((
                        format!("{name} n = {n}"),
                        scenario_plan(&with_elements(s, n), d, ALL),
                    ));
                }
            }
            if name == "tripping_out.toml" {
                let mut wave = with_elements(s, 300);
                wave.simulation.output_rate = 2000.0;
                let c = crate::scenario::StringProperties::of(&wave).wave_speed;
                let t = 2.0 * wave.drillstring.length / c;
                plans.push((format!("{name} wave"), Plan::one(prototype(&wave, t))));
            }
            if s.rig.drawworks.is_some() {
                if matches!(s.operation, Operation::Tripping { .. }) {
                    plans.push((format!("{name} compare-rigs"), compare_tripping(s, d)));
                }
                if s.wob_control.is_some() {
                    plans.push((format!("{name} compare-rigs"), compare_drilling(s, d)));
                }
            }
        }
        for (f, sc) in &bhas {
            let name = f.file_name().unwrap().to_string_lossy().into_owned();
            for d in [sc.simulation.duration, 600.0] {
                plans.push((format!("{name} {d} s"), Plan::one(bha(sc, d))));
            }
        }
        for (f, path, string) in wells() {
            let name = f.file_name().unwrap().to_string_lossy().into_owned();
            let sections = string.place(path.total_md()).unwrap();
            let settings = crate::string3d::Settings::default();
            // `torque-drag --rerun` samples every 0.05 s (`docs/string3d.md`, "In the Rerun viewer").
            for viewer in [None, Some(0.05)] {
                plans.push((
                    format!("{name} 3D string {viewer:?}"),
                    Plan::one(string3d(&sections, &string, &settings, viewer)),
                ));
            }
        }
        plans
    }

    /// The bounds leave the shipped cases a factor of a hundred at least (`Bounds` doc).
    #[test]
    fn shipped_cases_sit_a_hundredth_below_every_bound() {
        let b = Bounds::FIXED;
        let mut largest = [
            (0.0, String::new()),
            (0.0, String::new()),
            (0.0, String::new()),
        ];
        for (name, plan) in shipped_plans() {
            for (i, q) in Quantity::ALL.into_iter().enumerate() {
                let v = plan.total(q);
                assert!(
                    v <= q.bound(&b) / 100.0,
                    "{name}: {q:?} {} against the bound {}",
                    q.show(v),
                    q.show(q.bound(&b))
                );
                if v > largest[i].0 {
                    largest[i] = (v, name.clone());
                }
            }
        }
        for (q, (v, name)) in Quantity::ALL.into_iter().zip(&largest) {
            eprintln!("largest shipped {q:?}: {} ({name})", q.show(*v));
        }
    }

    /// The closed forms give the models' own steps and sizes.
    #[test]
    fn estimates_follow_the_models() {
        let (rigs, _) = shipped();
        for (f, s) in &rigs {
            for n in [1, 10, 300] {
                let s = &Scenario {
                    drillstring: crate::scenario::Drillstring {
                        elements: n,
                        ..s.drillstring.clone()
                    },
                    ..s.clone()
                };
                let model = TrippingModel::new(chain_params(s));
                if s.simulation.time_step.is_none() {
                    let (a, b) = (chain_time_step(s), default_time_step(&model));
                    assert!((a - b).abs() <= 1e-12 * b, "{f:?} n {n}: {a} {b}");
                }
                let p = crate::prototype::scenario_run::params(s, Fidelity::FULL).unwrap();
                assert_eq!(
                    p.settings.substep,
                    Some(prototype_substep(s)),
                    "{f:?} n {n}"
                );
                if n <= 10 {
                    let bodies = crate::prototype::model::PrototypeModel::new(p)
                        .unwrap()
                        .body_count() as f64;
                    let e = prototype(s, 1.0).bodies;
                    let pinions = f64::from(s.rig.pinions);
                    assert!(
                        e >= bodies && e <= bodies + pinions + 2.0,
                        "{f:?}: {e} {bodies}"
                    );
                }
            }
        }
        // The record lengths: RK4 of the analytical chain, the prototype's samples.
        let s = Scenario::load(&assets("scenarios").join("tripping_out.toml")).unwrap();
        let out = crate::analytical::run::run(&s, 2.0).unwrap();
        let e = analytical(&s, 2.0);
        assert!(
            (out.record.len() as f64) <= e.samples && e.samples <= out.record.len() as f64 + 1.0,
            "{} {}",
            out.record.len(),
            e.samples
        );
        assert_eq!(e.channels as usize, out.record.channels.len());
        let s10 = with_elements(&s, 10);
        let out = crate::prototype::run(&s10, 0.2, Fidelity::VERIFICATION).unwrap();
        let e = prototype(&s10, 0.2);
        assert!(out.record.len() as f64 <= e.samples, "{}", e.samples);
        assert!(out.record.channels.len() as f64 <= e.channels);
        // The 3D string: segments, step and steps of the built model.
        for (f, path, string) in wells() {
            for seg in [10.0, 30.0] {
                let settings = crate::string3d::Settings {
                    segment_length: seg,
                    ..Default::default()
                };
                let Ok(model) = String3dModel::new(&path, &string, 0.25, settings) else {
                    continue;
                };
                let e = string3d_of(&path, &string, seg);
                assert_eq!(e.bodies as usize, model.segments.len(), "{f:?} {seg}");
                assert!((e.step - model.step).abs() <= 1e-12 * model.step, "{f:?}");
                let steps = Timing::steps(&model) as f64;
                assert!((e.steps - steps).abs() <= 4.0, "{f:?}: {} {steps}", e.steps);
            }
        }
    }

    /// The WOB loop's step estimate is within a factor of two of the solved spectrum's.
    #[test]
    fn wob_loop_radius_is_near_the_spectrum() {
        use crate::analytical::wob_control::WobLoop;
        let s = Scenario::load(&assets("scenarios").join("drilling_start_drawworks.toml")).unwrap();
        for n in [s.drillstring.elements, 60] {
            let s = with_elements(&s, n);
            let d = s.simulation.duration;
            let plan = compare_drilling(&s, d);
            for (kind, e) in [RigKind::RackAndPinion, RigKind::Drawworks]
                .into_iter()
                .zip(&plan.runs)
            {
                let lp = WobLoop::of(&s, kind).unwrap().unwrap();
                let rock = s.wob_control.unwrap().rock_resistance_after.max(lp.rock);
                let radius = lp
                    .matrix(rock)
                    .complex_eigenvalues()
                    .iter()
                    .map(|l| l.norm())
                    .fold(0.0, f64::max);
                let ratio = radius * e.step;
                assert!((0.5..=2.0).contains(&ratio), "n {n} {kind:?}: {ratio}");
            }
        }
    }

    /// The torque-drag case of `docs/scenario.md`: the shipped survey at 1 mm segments.
    #[test]
    fn millimetre_segments_name_the_flag_and_the_memory() {
        let (f, path, string) = wells().remove(0);
        let settings = crate::string3d::Settings {
            segment_length: 0.001,
            ..Default::default()
        };
        let sections = string.place(path.total_md()).unwrap();
        let e = crate::error::Error::from(
            guard_string3d(&sections, &string, &settings, None, &f, false).unwrap_err(),
        );
        let text = e.to_string();
        assert_eq!(e.exit_code(), 2);
        for part in [
            "example_survey.csv: --segment-length: the 3D string needs about",
            "GiB",
            "segments x 7.3 KiB",
            "above the bound of 4 GiB",
            "--allow-large runs it anyway",
        ] {
            assert!(text.contains(part), "{part}: {text}");
        }
        let d = e.detail();
        assert_eq!(d.key.as_deref(), Some("--segment-length"));
        assert_eq!(d.file.as_deref(), Some(f.as_path()));
        // The flag lifts it; the default segments pass.
        assert!(guard_string3d(&sections, &string, &settings, None, &f, true).is_ok());
        let default = crate::string3d::Settings::default();
        assert!(guard_string3d(&sections, &string, &default, None, &f, false).is_ok());
    }

    /// The keys a rig scenario's message names, and the flag.
    #[test]
    fn rig_messages_name_the_key_that_made_the_run_large() {
        let path = assets("scenarios").join("tripping_out.toml");
        let s = Scenario::load(&path).unwrap();
        let d = s.simulation.duration;
        let big = with_elements(&s, 100_000);
        for model in MODELS {
            let e = crate::error::Error::from(
                guard_scenario(&big, &path, d, model, false).unwrap_err(),
            );
            assert_eq!(e.exit_code(), 2);
            assert_eq!(
                e.detail().key.as_deref(),
                Some("drillstring.elements"),
                "{e}"
            );
            assert!(
                e.to_string()
                    .contains("tripping_out.toml: drillstring.elements: ")
            );
            assert!(guard_scenario(&big, &path, d, model, true).is_ok());
            let e = guard_scenario(&s, &path, 1e9, model, false).unwrap_err();
            assert_eq!(Some(e.key.as_str()), Some("--duration"), "{e}");
            let mut long = s.clone();
            long.simulation.duration = 1e9;
            let e = guard_scenario(&long, &path, 1e9, model, false).unwrap_err();
            assert_eq!(Some(e.key.as_str()), Some("simulation.duration"), "{e}");
            assert!(guard_scenario(&s, &path, d, model, false).is_ok());
        }
        let bha_path = assets("scenarios").join("vertical_stick_slip.toml");
        let sc = BhaScenario::load(&bha_path).unwrap();
        let e = guard_bha(&sc, &bha_path, 1e8, false).unwrap_err();
        assert_eq!(Some(e.key.as_str()), Some("--duration"), "{e}");
        assert!(
            e.to_string().contains("coupled BHA model needs about"),
            "{e}"
        );
        assert!(guard_bha(&sc, &bha_path, 1e8, true).is_ok());
        assert!(guard_bha(&sc, &bha_path, sc.simulation.duration, false).is_ok());
    }

    #[test]
    fn units_read_as_written() {
        assert_eq!(bytes(512.0), "512 B");
        assert_eq!(bytes(7.5e3), "7.3 KiB");
        assert_eq!(bytes(4.0 * GIB), "4 GiB");
        assert_eq!(count(123.4), "123");
        assert_eq!(count(4.28e6), "4.28e6");
        assert_eq!(number(60.0), "60");
        assert_eq!(number(0.0594), "0.0594");
        assert_eq!(number(1.949e-4), "1.95e-4");
    }

    fn estimate() -> impl Strategy<Value = Estimate> {
        (
            0.0..1e7f64,
            0.0..1e5f64,
            0.0..1e9f64,
            0.0..1e8f64,
            0.0..100.0f64,
            0.0..1e9f64,
        )
            .prop_map(|(bodies, per, steps, samples, channels, extra)| Estimate {
                model: "the model",
                bodies,
                body: "bodies",
                bytes_per_body: per,
                steps,
                step: 1e-3,
                duration: 1.0,
                samples,
                channels: channels.floor(),
                extra_bytes: (extra, "extra"),
                extra_work: extra,
            })
    }

    fn tripping_out() -> (PathBuf, Scenario) {
        let path = assets("scenarios").join("tripping_out.toml");
        let s = Scenario::load(&path).unwrap();
        (path, s)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// More elements or a longer run never need less: memory, steps and work grow with
        /// both on every model and every shipped rig scenario.
        #[test]
        fn rig_estimates_grow_with_elements_and_duration(
            file in 0usize..8,
            n in 1usize..=100_000,
            dn in 0usize..50_000,
            d in 1e-3..1e7f64,
            dd in 0.0..1e7f64,
        ) {
            let (rigs, _) = shipped();
            let (_, s) = &rigs[file % rigs.len()];
            let small = with_elements(s, n);
            let large = with_elements(s, (n + dn).min(100_000));
            let mut plans = MODELS
                .map(|m| (scenario_plan(&small, d, m), scenario_plan(&large, d + dd, m)))
                .to_vec();
            if s.rig.drawworks.is_some() {
                plans.push((compare_tripping(&small, d), compare_tripping(&large, d + dd)));
                plans.push((compare_drilling(&small, d), compare_drilling(&large, d + dd)));
            }
            for (a, b) in plans {
                for q in Quantity::ALL {
                    prop_assert!(a.total(q) <= b.total(q), "{q:?}: {} > {}", a.total(q), b.total(q));
                }
            }
        }

        /// Shorter segments never need less; a longer BHA run never needs less.
        #[test]
        fn string_and_bha_estimates_grow(
            well in 0usize..4,
            seg in 1e-3..50.0f64,
            shrink in 1.0..100.0f64,
            d in 1e-3..1e7f64,
            dd in 0.0..1e7f64,
        ) {
            let (_, path, string) = wells().remove(well);
            let (a, b) = (string3d_of(&path, &string, seg), string3d_of(&path, &string, seg / shrink));
            for q in Quantity::ALL {
                prop_assert!(q.of(&a) <= q.of(&b), "{q:?} at {seg} m / {shrink}");
            }
            let (_, bhas) = shipped();
            for (_, sc) in &bhas {
                let (a, b) = (bha(sc, d), bha(sc, d + dd));
                for q in Quantity::ALL {
                    prop_assert!(q.of(&a) <= q.of(&b));
                }
            }
        }

        /// The guard errors exactly when a total passes its bound, and its message names the
        /// key, the estimate's bound and the flag.
        #[test]
        fn check_errs_exactly_past_a_bound(
            runs in proptest::collection::vec(estimate(), 1..3),
            memory in 1e3..1e13f64,
            steps in 1e3..1e10f64,
            work in 1e3..1e15f64,
        ) {
            let plan = Plan { runs };
            let bounds = Bounds { memory, steps, work };
            let keys = Keys { size: Some("drillstring.elements"), duration: Some("--duration") };
            let past = plan.bytes() > memory || plan.steps() > steps || plan.work() > work;
            let r = check(&plan, None, &keys, Some(Path::new("s.toml")), &bounds);
            prop_assert_eq!(r.is_err(), past);
            if let Err(e) = r {
                let text = e.to_string();
                prop_assert!(text.starts_with("s.toml: --duration: "), "{}", text);
                prop_assert!(e.estimate > e.bound);
                let bound = format!("above the bound of {}", e.quantity.show(e.bound));
                prop_assert!(text.contains(&bound), "{}", text);
                prop_assert!(text.ends_with("; --allow-large runs it anyway"), "{}", text);
            }
        }

        /// On a rig scenario the guard errs exactly when the plan passes a bound; it names
        /// `drillstring.elements` when one element would pass, else the duration's key; the
        /// flag lifts it.
        #[test]
        fn scenario_guard_names_elements_or_duration(
            n in 1usize..=100_000,
            d in 1e-2..1e9f64,
            model in 0usize..3,
        ) {
            let (path, s) = tripping_out();
            let s = with_elements(&s, n);
            let choice = MODELS[model];
            let plan = scenario_plan(&s, d, MODELS[model]);
            let r = guard_scenario(&s, &path, d, choice, false);
            prop_assert_eq!(r.is_err(), plan.exceeds(&Bounds::FIXED).is_some());
            if let Err(e) = r {
                let q = plan.exceeds(&Bounds::FIXED).unwrap();
                let baseline = scenario_plan(&one_element(&s), d, MODELS[model]);
                let key = if baseline.total(q) <= q.bound(&Bounds::FIXED) {
                    "drillstring.elements"
                } else {
                    "--duration"
                };
                prop_assert_eq!(e.key.as_str(), key);
                let named = format!("tripping_out.toml: {key}: ");
                prop_assert!(e.to_string().contains(&named), "{}", e);
            }
            prop_assert!(guard_scenario(&s, &path, d, choice, true).is_ok());
        }
    }
}
