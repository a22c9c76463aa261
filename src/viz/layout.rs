//! What the viewer's default layout shows, as plain data (`docs/viewer.md`): the record's
//! channels grouped into tabs of plots, one unit per plot. Pure functions of the channel
//! names and units, tested without Rerun; the sink turns them into a Rerun blueprint.

/// One time-series plot: the channels it overlays (every model's series of each) and their
/// one unit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plot {
    /// Title shown on the plot, ending with the unit (`mesh force per pinion [N]`).
    pub title: String,
    /// The unit of every channel in the plot.
    pub unit: String,
    /// Record channel names, in record order.
    pub channels: Vec<String>,
}

/// A tab of plots under one quantity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tab {
    /// Tab name (`gear contact`, `kinematics`, ...).
    pub name: &'static str,
    /// Its plots.
    pub plots: Vec<Plot>,
}

/// The tabs, in the order the viewer shows them: the gear contact first (the mesh force of
/// each pinion, its largest tooth force and root stress: the loads a rig designer opens the
/// viewer for), then the two loaded tooth pairs of each pinion, the motion, the string
/// loads, the drive, the string's torsion, the energies and the coupled BHA model's channels.
const TABS: [&str; 8] = [
    "gear contact",
    "tooth pairs",
    "kinematics",
    "loads",
    "motors",
    "torsion",
    "energy",
    "bha",
];

/// Tab and plot title of a channel, from its name with a trailing pinion index `_k` removed
/// (`mesh_force_2` -> `mesh_force`, `tooth_force_a_1` -> `tooth_force_a`), and whether the
/// plot is one per pinion. Names from `crate::results::channels` and `crate::bha`'s record.
fn classify(base: &str) -> (&'static str, &'static str, bool) {
    match base {
        "mesh_force" | "mesh_force_per_pinion" => ("gear contact", "mesh force per pinion", false),
        "max_tooth_force" => ("gear contact", "largest tooth force per pinion", false),
        "root_stress" => ("gear contact", "tooth root stress per pinion", false),
        "tooth_pairs" => ("gear contact", "tooth pairs in contact per pinion", false),
        "tooth_force_a" | "tooth_force_b" => ("tooth pairs", "tooth pair forces", true),
        "transmission_error" | "penetration_a" | "penetration_b" => {
            ("tooth pairs", "transmission error and penetration", false)
        }
        "contact_along_a" | "contact_along_b" | "contact_off_a" | "contact_off_b" => {
            ("tooth pairs", "contact points in the mesh frame", false)
        }
        "top_drive_position" | "bha_position" | "bit_displacement" | "bit_position" => {
            ("kinematics", "position", false)
        }
        "top_drive_velocity" | "bha_velocity" | "bit_velocity" | "rop" => {
            ("kinematics", "velocity", false)
        }
        "top_drive_accel" | "bha_accel" | "bit_accel" => ("kinematics", "acceleration", false),
        "hook_load" | "pipe_top_tension" | "pinion_force" => {
            ("loads", "hook load and pipe-top force", false)
        }
        "derrick_deflection" => ("loads", "derrick deflection", false),
        "carriage_stop_force" => ("loads", "carriage stop force", false),
        "motor_torque" => ("motors", "motor torque", false),
        "motor_saturated" => ("motors", "motors at their torque limit", false),
        "string_twist" => ("torsion", "string twist", false),
        "bit_rotation_speed" => ("torsion", "bit rotation speed", false),
        "top_drive_torque" => ("torsion", "top-drive torque", false),
        "kinetic_energy" | "elastic_energy" => ("energy", "energy", false),
        "bit_speed" | "top_speed" => ("bha", "rotary speed", false),
        "wob" => ("bha", "weight on bit", false),
        "tob" | "top_torque" => ("bha", "torque", false),
        "lateral_displacement" | "axial_displacement" | "lateral_y" => {
            ("bha", "displacements", false)
        }
        "motor_current" => ("bha", "top-drive motor current", false),
        "wall_contact" => ("bha", "BHA in contact with the wall", false),
        _ => ("bha", "other", false),
    }
}

/// `name` without a trailing `_k` (k a whole number), and k.
pub fn split_pinion(name: &str) -> (&str, Option<u32>) {
    match name.rsplit_once('_') {
        Some((base, k)) if !base.is_empty() => match k.parse() {
            Ok(k) => (base, Some(k)),
            Err(_) => (name, None),
        },
        _ => (name, None),
    }
}

/// The tabs of a run's record with channels `(name, unit)`: every channel in exactly one
/// plot, every plot of one unit (a title whose channels carry several units is split by
/// unit), empty tabs left out.
pub fn run_tabs(channels: &[(&str, &str)]) -> Vec<Tab> {
    let mut tabs: Vec<Tab> = TABS
        .iter()
        .map(|&name| Tab {
            name,
            plots: Vec::new(),
        })
        .collect();
    for &(name, unit) in channels {
        let (base, pinion) = split_pinion(name);
        let (tab, title, per_pinion) = classify(base);
        let title = match pinion {
            Some(k) if per_pinion => format!("{title}, pinion {k} [{unit}]"),
            _ => format!("{title} [{unit}]"),
        };
        let plots = &mut tabs
            .iter_mut()
            .find(|t| t.name == tab)
            .expect("classify names a tab of TABS")
            .plots;
        match plots.iter_mut().find(|p| p.title == title) {
            Some(p) => p.channels.push(name.to_owned()),
            None => plots.push(Plot {
                title,
                unit: unit.to_owned(),
                channels: vec![name.to_owned()],
            }),
        }
    }
    tabs.retain(|t| !t.plots.is_empty());
    tabs
}

/// One plot per signal that the metrics `names` read, in order of first use, titled with
/// the metrics it shows. `signals_of` names a metric's signals as channel names or as
/// per-pinion bases (`mesh_force` stands for `mesh_force_1`, `mesh_force_2`, ...); a
/// signal's channels are those of `channels` (`(name, unit)`) it names, and a signal
/// without one in the record is skipped.
pub fn metric_plots(
    names: &[&str],
    channels: &[(&str, &str)],
    signals_of: impl Fn(&str) -> &'static [&'static str],
) -> Vec<Plot> {
    let mut plots: Vec<(&str, Plot, Vec<&str>)> = Vec::new();
    for &metric in names {
        for &signal in signals_of(metric) {
            if let Some((_, _, metrics)) = plots.iter_mut().find(|(s, _, _)| *s == signal) {
                if !metrics.contains(&metric) {
                    metrics.push(metric);
                }
                continue;
            }
            let matched: Vec<(&str, &str)> = channels
                .iter()
                .copied()
                .filter(|(c, _)| *c == signal || split_pinion(c).0 == signal)
                .collect();
            let Some(&(_, unit)) = matched.first() else {
                continue;
            };
            plots.push((
                signal,
                Plot {
                    title: String::new(),
                    unit: unit.to_owned(),
                    channels: matched.iter().map(|(c, _)| (*c).to_owned()).collect(),
                },
                vec![metric],
            ));
        }
    }
    plots
        .into_iter()
        .map(|(signal, mut p, metrics)| {
            p.title = format!("{signal} [{}]: {}", p.unit, metrics.join(", "));
            p
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The load-reversal prototype's record has two pinions with the compliant coupling.
    fn load_reversal_channels() -> Vec<(String, String)> {
        let mut c: Vec<(String, String)> = crate::results::channels::prototype_channels()
            .map(|(n, u)| (n.to_owned(), u.to_owned()))
            .collect();
        for k in 1..=2 {
            for (n, u) in crate::results::channels::GEAR_CHANNELS {
                c.push((format!("{n}_{k}"), u.to_owned()));
            }
        }
        c
    }

    #[test]
    fn every_channel_once_and_one_unit_per_plot() {
        let owned = load_reversal_channels();
        let channels: Vec<(&str, &str)> = owned
            .iter()
            .map(|(n, u)| (n.as_str(), u.as_str()))
            .collect();
        let tabs = run_tabs(&channels);
        let mut seen: Vec<&str> = Vec::new();
        for t in &tabs {
            for p in &t.plots {
                for c in &p.channels {
                    let unit = channels.iter().find(|(n, _)| n == c).unwrap().1;
                    assert_eq!(unit, p.unit, "{} in {}", c, p.title);
                    seen.push(c);
                }
                assert!(p.title.ends_with(&format!("[{}]", p.unit)), "{}", p.title);
            }
        }
        seen.sort_unstable();
        let mut all: Vec<&str> = channels.iter().map(|(n, _)| *n).collect();
        all.sort_unstable();
        assert_eq!(seen, all);
        // The gear contact opens first, with both pinions' mesh forces in one plot, then
        // the tooth pair forces one plot per pinion.
        assert_eq!(tabs[0].name, "gear contact");
        let mesh = &tabs[0].plots[0];
        assert_eq!(mesh.title, "mesh force per pinion [N]");
        assert_eq!(
            mesh.channels,
            ["mesh_force_per_pinion", "mesh_force_1", "mesh_force_2"]
        );
        assert_eq!(tabs[1].name, "tooth pairs");
        let tooth: Vec<&str> = tabs[1]
            .plots
            .iter()
            .map(|p| p.title.as_str())
            .filter(|t| t.starts_with("tooth pair forces"))
            .collect();
        assert_eq!(
            tooth,
            [
                "tooth pair forces, pinion 1 [N]",
                "tooth pair forces, pinion 2 [N]"
            ]
        );
    }

    /// The coupled BHA model's record: every channel named, none left as `other`.
    #[test]
    fn bha_channels_are_all_classified() {
        let tabs = run_tabs(&crate::bha::simulate::CHANNELS);
        assert_eq!(tabs.len(), 1);
        assert!(tabs[0].plots.iter().all(|p| !p.title.starts_with("other")));
    }

    #[test]
    fn a_title_with_two_units_is_split() {
        let tabs = run_tabs(&[("hook_load", "N"), ("pinion_force", "kN")]);
        assert_eq!(tabs.len(), 1);
        assert_eq!(tabs[0].plots.len(), 2);
    }

    #[test]
    fn pinion_suffix() {
        assert_eq!(split_pinion("mesh_force_12"), ("mesh_force", Some(12)));
        assert_eq!(split_pinion("tooth_force_a"), ("tooth_force_a", None));
        assert_eq!(split_pinion("_3"), ("_3", None));
    }

    #[test]
    fn metric_plots_share_a_signal() {
        let channels = [
            ("bha_accel", "m/s^2"),
            ("hook_load", "N"),
            ("mesh_force_1", "N"),
            ("mesh_force_2", "N"),
        ];
        let of = |m: &str| -> &'static [&'static str] {
            match m {
                "bha_peak_accel" | "oscillation_frequency" => &["bha_accel"],
                "steady_hook_load" => &["hook_load"],
                "flank_switches" => &["mesh_force"],
                _ => &["missing"],
            }
        };
        let plots = metric_plots(
            &[
                "bha_peak_accel",
                "steady_hook_load",
                "oscillation_frequency",
                "flank_switches",
                "x",
            ],
            &channels,
            of,
        );
        let titles: Vec<&str> = plots.iter().map(|p| p.title.as_str()).collect();
        assert_eq!(
            titles,
            [
                "bha_accel [m/s^2]: bha_peak_accel, oscillation_frequency",
                "hook_load [N]: steady_hook_load",
                "mesh_force [N]: flank_switches"
            ]
        );
        assert_eq!(plots[2].channels, ["mesh_force_1", "mesh_force_2"]);
    }
}
