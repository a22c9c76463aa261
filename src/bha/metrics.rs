//! Metrics of a BHA [`Run`], over the window after the start-up transient: the statistics
//! ([`BhaMetrics`]) and the two metric sets reported from them, the run's
//! ([`BhaMetrics::run_set`]) and the vertical-versus-horizontal comparison's
//! ([`BhaMetrics::comparison_set`], seed 001 §7.3).

use super::simulate::Run;
use crate::results::signal::series_max;
use crate::results::{Metric, MetricSet};

/// The stick-slip metrics of seed 001 §7.1 and §8 (stick-slip frequency, bit-speed peaks, mean
/// WOB and TOB, bit bounce, wall impacts) and the channel statistics of the vertical-versus-
/// horizontal comparison (§7.3). Means and maxima are NaN when no sample follows the
/// transient (`samples == 0`).
#[derive(Debug, Clone, PartialEq)]
pub struct BhaMetrics {
    /// Samples in the metrics window (t >= transient).
    pub samples: usize,
    /// Stick-slip frequency (Hz): bit-speed oscillation frequency when the bit sticks;
    /// `None` when it never sticks.
    pub stick_slip_frequency: Option<f64>,
    /// Bit-speed oscillation frequency (Hz) whether or not the bit sticks; `None` when the
    /// bit speed does not oscillate by more than the hysteresis band.
    pub oscillation_frequency: Option<f64>,
    /// max bit speed / set top speed.
    pub bit_speed_max_ratio: f64,
    /// Time share with |bit speed| < 1 % of the set top speed.
    pub stick_fraction: f64,
    /// Mean weight on bit (N).
    pub mean_wob: f64,
    /// Mean torque on bit (N m).
    pub mean_tob: f64,
    /// Time share with WOB = 0 (bit off bottom: bit bounce).
    pub bounce_fraction: f64,
    /// Wall impacts per second.
    pub impacts_per_second: f64,
    /// Mean bit speed (rad/s).
    pub mean_bit_speed: f64,
    /// Mean rotary-table speed (rad/s).
    pub mean_top_speed: f64,
    /// Largest rotary-table speed (rad/s).
    pub max_top_speed: f64,
    /// Mean top torque (N m).
    pub mean_top_torque: f64,
    /// Largest top torque (N m).
    pub max_top_torque: f64,
    /// Largest torque on bit (N m).
    pub max_tob: f64,
    /// Mean lateral position toward the high side, Y (m): `-W/k` at rest in an inclined hole.
    pub mean_lateral_y: f64,
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// The largest sample, NaN for none.
fn max(x: &[f64]) -> f64 {
    series_max(x).unwrap_or(f64::NAN)
}

/// Mean-crossing frequency with hysteresis: upward passages from below `mean - band` to
/// above `mean + band`, `(n - 1) / (t_n - t_1)`. `None` with fewer than two passages.
///
/// Written here (not in `crate::results::signal`) because the hysteresis band suits
/// stick-slip signals, whose slip phases carry small high-frequency ripple that plain zero
/// crossings would count.
pub fn crossing_frequency(time: &[f64], x: &[f64], band: f64) -> Option<f64> {
    if x.is_empty() {
        return None;
    }
    let mean = mean(x);
    let mut below = false;
    let mut passages = Vec::new();
    for (t, v) in time.iter().zip(x) {
        if *v < mean - band {
            below = true;
        } else if below && *v > mean + band {
            below = false;
            passages.push(*t);
        }
    }
    match passages.as_slice() {
        [first, .., last] if passages.len() >= 2 => {
            Some((passages.len() - 1) as f64 / (last - first))
        }
        _ => None,
    }
}

/// The stick-slip statistics of a bit-speed series (seed 001 §7.1 and §8): the time share with
/// |bit speed| < 1 % of the set top speed, the bit-speed oscillation frequency
/// ([`crossing_frequency`] with a band of 5 % of the set speed, which separates real oscillation
/// from numerical ripple), and that frequency as the stick-slip frequency when the bit sticks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StickSlip {
    /// Time share with |bit speed| < 1 % of the set top speed.
    pub stick_fraction: f64,
    /// Bit-speed oscillation frequency (Hz); `None` without two passages.
    pub oscillation_frequency: Option<f64>,
    /// The oscillation frequency when the bit sticks (Hz); `None` when it never sticks.
    pub frequency: Option<f64>,
}

impl StickSlip {
    /// The statistics of `speed` (rad/s) sampled at `time` (s), for set top speed `top_speed`
    /// (rad/s). Every model's bit speed is measured by this one function.
    pub fn of(time: &[f64], speed: &[f64], top_speed: f64) -> Self {
        let stuck = speed.iter().filter(|w| w.abs() < 0.01 * top_speed).count();
        let stick_fraction = stuck as f64 / speed.len() as f64;
        let oscillation_frequency = crossing_frequency(time, speed, 0.05 * top_speed);
        Self {
            stick_fraction,
            oscillation_frequency,
            frequency: oscillation_frequency.filter(|_| stick_fraction > 0.0),
        }
    }
}

/// Note of the stick fraction.
const STICK_NOTE: &str = "time share with |bit speed| < 1 % of the set top speed";

impl BhaMetrics {
    /// Metrics of `run` over `t >= transient`, for set top speed `top_speed`.
    ///
    /// # Panics
    /// If the run's record lacks the channels of [`super::simulate::CHANNELS`] (a programming
    /// error).
    pub fn from_run(run: &Run, top_speed: f64, transient: f64) -> Self {
        let rec = &run.record;
        let start = rec.time.partition_point(|t| *t < transient);
        let time = &rec.time[start..];
        let ch = |name: &str| &rec.get(name).expect("BHA record channel")[start..];
        let (speed, wob, tob) = (ch("bit_speed"), ch("wob"), ch("tob"));
        let (top_speed_ch, top_torque) = (ch("top_speed"), ch("top_torque"));
        let n = time.len() as f64;
        let share =
            |pred: &dyn Fn(usize) -> bool| (0..time.len()).filter(|&i| pred(i)).count() as f64 / n;
        let stick = StickSlip::of(time, speed, top_speed);
        let span = time.last().map_or(0.0, |last| last - time[0]);
        let impacts = run.impacts.iter().filter(|i| i.t >= transient).count() as f64;
        Self {
            samples: time.len(),
            stick_slip_frequency: stick.frequency,
            oscillation_frequency: stick.oscillation_frequency,
            bit_speed_max_ratio: max(speed) / top_speed,
            stick_fraction: stick.stick_fraction,
            mean_wob: mean(wob),
            mean_tob: mean(tob),
            bounce_fraction: share(&|i| wob[i] == 0.0),
            impacts_per_second: if span > 0.0 { impacts / span } else { 0.0 },
            mean_bit_speed: mean(speed),
            mean_top_speed: mean(top_speed_ch),
            max_top_speed: max(top_speed_ch),
            mean_top_torque: mean(top_torque),
            max_top_torque: max(top_torque),
            max_tob: max(tob),
            mean_lateral_y: mean(ch("lateral_y")),
        }
    }

    /// `value` as a metric with `unit` and `note`; without samples, a metric without value
    /// that says why.
    fn metric(&self, value: Option<f64>, unit: &'static str, note: Option<&str>) -> Metric {
        let (value, note) = if self.samples == 0 {
            (
                None,
                Some(
                    "no sample after simulation.transient: the run ends before the metrics window",
                ),
            )
        } else {
            (value.filter(|v| v.is_finite()), note)
        };
        Metric {
            value,
            unit,
            note: note.map(str::to_owned),
        }
    }

    /// The metrics of a BHA run (`rackdrill run`, a study's default columns): stick fraction,
    /// bit-speed peak, stick-slip frequency, mean WOB and TOB, bit bounce and wall impacts (seed 001 §7.1, §8).
    pub fn run_set(&self) -> MetricSet {
        let f = self.stick_slip_frequency;
        vec![
            (
                "stick_fraction",
                self.metric(Some(self.stick_fraction), "-", Some(STICK_NOTE)),
            ),
            (
                "bit_speed_max_ratio",
                self.metric(Some(self.bit_speed_max_ratio), "-", None),
            ),
            (
                "stick_slip_frequency",
                self.metric(
                    f,
                    "Hz",
                    f.is_none()
                        .then_some("no stick-slip: the bit never sticks after the transient"),
                ),
            ),
            ("mean_wob", self.metric(Some(self.mean_wob), "N", None)),
            ("mean_tob", self.metric(Some(self.mean_tob), "N m", None)),
            (
                "bounce_fraction",
                self.metric(
                    Some(self.bounce_fraction),
                    "-",
                    Some("time share with WOB = 0 (bit off bottom)"),
                ),
            ),
            (
                "impacts_per_second",
                self.metric(Some(self.impacts_per_second), "1/s", None),
            ),
        ]
    }

    /// The metrics of one case of the vertical-versus-horizontal comparison (seed 001 §7.3:
    /// top and bit speed, top torque and torque on bit), for set top speed `top_speed`, in
    /// display order.
    pub fn comparison_set(&self, top_speed: f64) -> MetricSet {
        let f = self.stick_slip_frequency;
        let m = |value: f64, unit| self.metric(Some(value), unit, None);
        vec![
            ("top_speed_mean", m(self.mean_top_speed, "rad/s")),
            ("top_speed_max", m(self.max_top_speed, "rad/s")),
            ("bit_speed_mean", m(self.mean_bit_speed, "rad/s")),
            (
                "bit_speed_max",
                m(self.bit_speed_max_ratio * top_speed, "rad/s"),
            ),
            (
                "stick_fraction",
                self.metric(Some(self.stick_fraction), "-", Some(STICK_NOTE)),
            ),
            (
                "stick_slip_frequency",
                self.metric(f, "Hz", f.is_none().then_some("no stick-slip")),
            ),
            ("top_torque_mean", m(self.mean_top_torque, "N m")),
            ("top_torque_max", m(self.max_top_torque, "N m")),
            ("tob_mean", m(self.mean_tob, "N m")),
            ("tob_max", m(self.max_tob, "N m")),
            ("wob_mean", m(self.mean_wob, "N")),
            (
                "lateral_y_mean",
                self.metric(
                    Some(self.mean_lateral_y),
                    "m",
                    Some("collar centre toward the high side; -W/k at rest in an inclined hole"),
                ),
            ),
            ("impacts_per_second", m(self.impacts_per_second, "1/s")),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_frequency_of_a_sine() {
        // 0.25 Hz sine sampled at 100 Hz over 40 s: 10 periods, passages 4 s apart.
        let time: Vec<f64> = (0..4000).map(|k| k as f64 * 0.01).collect();
        let x: Vec<f64> = time
            .iter()
            .map(|t| (2.0 * std::f64::consts::PI * 0.25 * t).sin())
            .collect();
        let f = crossing_frequency(&time, &x, 0.1).unwrap();
        // Passages are located to one sample (0.01 s) over 36 s: relative error < 1e-3.
        assert!((f - 0.25).abs() < 0.25e-3, "{f}");
        assert!(crossing_frequency(&time, &vec![1.0; 4000], 0.1).is_none());
    }
}
