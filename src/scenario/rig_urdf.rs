//! `[rig] urdf = "PATH"`: a scenario's rig read from its URDF (`docs/urdf.md`, "A rig of your
//! own"). The URDF's tree gives the number of pinions (`pinion_k_joint`, k = 1..N), the pitch
//! radius (the `<mimic>` multiplier of `carriage_guide`, `z = r theta_1`) and the travelling mass
//! (every link carried by `carriage_guide`); its `<rackdrill version="1">` element gives what
//! URDF has no element for: the gear (`<gear>`), the motors (`<motors>`) and the derrick's
//! section (`<derrick>`). They fill the scenario's keys; a key the scenario sets as well must
//! agree with the URDF, else the load fails naming both.
//!
//! Read here with urdf-rs and quick-xml rather than through `prototype::urdf_loader`: the
//! scenario sits below the prototype in the imports (the prototype reads scenarios), and these
//! few values need no kinematic tree.

use std::path::Path;

use serde::Deserialize;
use toml::{Table, Value};

use crate::input::InputError;

/// The `<rackdrill>` element of a rig URDF (attributes in SI units, the scenario's key names). A
/// child element it does not know is an error (`deny_unknown_fields`), as is an attribute
/// ([`fill`]): the file would say something the model ignores.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Extension {
    #[serde(rename = "@version")]
    version: u32,
    gear: Attributes,
    motors: Attributes,
    derrick: Attributes,
}

/// The attributes of one child element, in file order.
#[derive(Debug, Deserialize)]
struct Attributes(#[serde(with = "attributes")] Vec<(String, String)>);

mod attributes {
    use serde::Deserialize;
    use std::collections::BTreeMap;

    pub fn deserialize<'de, D: serde::Deserializer<'de>>(
        d: D,
    ) -> Result<Vec<(String, String)>, D::Error> {
        let map = BTreeMap::<String, String>::deserialize(d)?;
        Ok(map
            .into_iter()
            .filter_map(|(k, v)| k.strip_prefix('@').map(|k| (k.to_owned(), v)))
            .collect())
    }
}

#[derive(Debug, Deserialize)]
struct Document {
    rackdrill: Option<Extension>,
}

/// Scenario keys each `<rackdrill>` child fills: `(attribute, table path, key, integer)`.
const GEAR_KEYS: &[(&str, &[&str], &str, bool)] = &[
    ("module", &["gear"], "module", false),
    ("pinion_teeth", &["gear"], "pinion_teeth", true),
    ("pressure_angle_deg", &["gear"], "pressure_angle_deg", false),
    ("face_width", &["gear"], "face_width", false),
    ("addendum_coeff", &["gear"], "addendum_coeff", false),
    ("dedendum_coeff", &["gear"], "dedendum_coeff", false),
    ("backlash", &["gear"], "backlash", false),
    ("rack_length", &["gear"], "rack_length", false),
];
const MOTOR_KEYS: &[(&str, &[&str], &str, bool)] = &[
    ("torque_max", &["rig"], "motor_torque_max", false),
    ("time_constant", &["rig"], "motor_time_constant", false),
];
const DERRICK_KEYS: &[(&str, &[&str], &str, bool)] = &[
    ("height", &["rig", "derrick"], "height", false),
    ("legs", &["rig", "derrick"], "legs", true),
    ("leg_area", &["rig", "derrick"], "leg_area", false),
    (
        "elastic_modulus",
        &["rig", "derrick"],
        "elastic_modulus",
        false,
    ),
    ("density", &["rig", "derrick"], "density", false),
    ("mass_factor", &["rig", "derrick"], "mass_factor", false),
];

/// Each mesh file the links of `robot` name (visual and collision geometry), once, as
/// `(the first link naming it, filename as written, relative to the URDF's folder)`.
pub fn named_meshes(robot: &urdf_rs::Robot) -> Vec<(&str, &str)> {
    let mut out: Vec<(&str, &str)> = Vec::new();
    for link in &robot.links {
        let geometries = link.visual.iter().map(|v| &v.geometry);
        for g in geometries.chain(link.collision.iter().map(|c| &c.geometry)) {
            if let urdf_rs::Geometry::Mesh { filename, .. } = g
                && !out.iter().any(|(_, f)| f == filename)
            {
                out.push((link.name.as_str(), filename.as_str()));
            }
        }
    }
    out
}

/// If the scenario's `rig.urdf` is set, fills `table` from that URDF (module doc) and sets
/// `rig.urdf` to its path from the working directory. `file` is the scenario (relative paths
/// are from its folder).
pub(super) fn fill(table: &mut Table, file: &Path) -> Result<(), InputError> {
    let Some(Value::String(given)) = table.get("rig").and_then(|r| r.get("urdf")) else {
        return Ok(());
    };
    let path = file.parent().unwrap_or(Path::new("")).join(given);
    let bad = |reason: String| {
        InputError::invalid(file, "rig.urdf", format!("{}: {reason}", path.display()))
    };
    let text = std::fs::read_to_string(&path).map_err(|e| bad(format!("cannot read: {e}")))?;
    let robot = urdf_rs::read_from_string(&text).map_err(|e| bad(format!("not a URDF: {e}")))?;
    let doc: Document =
        quick_xml::de::from_str(&text).map_err(|e| bad(format!("malformed XML: {e}")))?;
    let ext = doc
        .rackdrill
        .ok_or_else(|| bad("no <rackdrill> element (the gear, motors and derrick)".into()))?;
    if ext.version != 1 {
        return Err(bad(format!(
            "<rackdrill version=\"{}\">: this build reads version 1",
            ext.version
        )));
    }
    // The meshes the URDF names, checked here so that a missing one stops the load, not the
    // recording at the end of a run (`docs/urdf.md`, "A rig of your own").
    let dir = path.parent().unwrap_or(Path::new(""));
    for (link, mesh) in named_meshes(&robot) {
        let reason = match std::fs::metadata(dir.join(mesh)) {
            Ok(m) if m.is_file() => continue,
            Ok(_) => "is not a file".to_owned(),
            Err(e) => format!("cannot be read: {e}"),
        };
        return Err(bad(format!(
            "link `{link}` names the mesh `{mesh}`, which {reason}"
        )));
    }
    let (pinions, pitch_radius, mass) = tree_values(&robot).map_err(bad)?;
    let mut values: Vec<(&[&str], &str, Value, String)> = vec![
        (
            &["rig"],
            "pinions",
            Value::Integer(pinions),
            "the pinion_k_joint count".into(),
        ),
        (
            &["rig"],
            "pitch_radius",
            Value::Float(pitch_radius),
            "the carriage_guide <mimic> multiplier".into(),
        ),
        (
            &["rig"],
            "top_drive_mass",
            Value::Float(mass),
            "the masses carried by carriage_guide".into(),
        ),
    ];
    for (element, attrs, keys) in [
        ("gear", &ext.gear, GEAR_KEYS),
        ("motors", &ext.motors, MOTOR_KEYS),
        ("derrick", &ext.derrick, DERRICK_KEYS),
    ] {
        if let Some((unknown, _)) = attrs.0.iter().find(|(a, _)| !keys.iter().any(|k| k.0 == a)) {
            return Err(bad(format!(
                "<rackdrill><{element}> has the attribute `{unknown}`, which this build does not know (it reads {})",
                keys.iter().map(|k| k.0).collect::<Vec<_>>().join(", ")
            )));
        }
        for &(attr, tables, key, integer) in keys {
            let text = attrs
                .0
                .iter()
                .find(|(k, _)| k == attr)
                .map(|(_, v)| v.trim())
                .ok_or_else(|| bad(format!("<rackdrill><{element}> lacks `{attr}`")))?;
            let value = if integer {
                text.parse::<i64>().map(Value::Integer).ok()
            } else {
                text.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .map(Value::Float)
            }
            .ok_or_else(|| {
                bad(format!(
                    "<rackdrill><{element} {attr}=\"{text}\">: not {}",
                    if integer {
                        "an integer"
                    } else {
                        "a finite number"
                    }
                ))
            })?;
            values.push((tables, key, value, format!("<rackdrill><{element} {attr}>")));
        }
    }
    for (tables, key, value, source) in values {
        let mut t = &mut *table;
        for name in tables {
            t = t
                .entry(*name)
                .or_insert_with(|| Value::Table(Table::new()))
                .as_table_mut()
                .ok_or_else(|| InputError::invalid(file, *name, "must be a table"))?;
        }
        let full = format!("{}.{key}", tables.join("."));
        match t.get(key) {
            None => {
                t.insert(key.to_owned(), value);
            }
            Some(set) if agrees(set, &value) => {}
            Some(set) => {
                return Err(InputError::invalid(
                    file,
                    full,
                    format!(
                        "the scenario says {set}, the rig URDF {} ({source}) says {value}: set it in one place",
                        path.display()
                    ),
                ));
            }
        }
    }
    table["rig"]
        .as_table_mut()
        .expect("filled above")
        .insert("urdf".into(), Value::String(path.display().to_string()));
    Ok(())
}

/// A scenario value against the URDF's: integers exactly, numbers to 1e-9 relative (the
/// URDF's decimal text).
fn agrees(set: &Value, urdf: &Value) -> bool {
    match (set, urdf) {
        (Value::Integer(a), Value::Integer(b)) => a == b,
        (a, Value::Float(b)) => a
            .as_float()
            .or_else(|| a.as_integer().map(|i| i as f64))
            .is_some_and(|a| (a - b).abs() <= 1e-9 * b.abs().max(f64::MIN_POSITIVE)),
        _ => false,
    }
}

/// From the tree: the number of pinions, the pitch radius and the travelling mass (kg).
fn tree_values(robot: &urdf_rs::Robot) -> Result<(i64, f64, f64), String> {
    let joint = |name: &str| robot.joints.iter().find(|j| j.name == name);
    let guide = joint("carriage_guide").ok_or("no joint `carriage_guide`")?;
    let pitch_radius = guide
        .mimic
        .as_ref()
        .and_then(|m| m.multiplier)
        .ok_or("joint `carriage_guide`: no <mimic> multiplier (the pitch radius)")?;
    let pinions = (1..)
        .take_while(|k| joint(&format!("pinion_{k}_joint")).is_some())
        .count() as i64;
    if pinions == 0 {
        return Err("no joint `pinion_1_joint`".into());
    }
    // Every link below carriage_guide's child moves with the carriage.
    let mut carried = vec![guide.child.link.clone()];
    let mut i = 0;
    while i < carried.len() {
        let parent = carried[i].clone();
        carried.extend(
            robot
                .joints
                .iter()
                .filter(|j| j.parent.link == parent)
                .map(|j| j.child.link.clone()),
        );
        i += 1;
        if carried.len() > robot.links.len() {
            return Err("the joints below carriage_guide form a cycle".into());
        }
    }
    let mass = robot
        .links
        .iter()
        .filter(|l| carried.contains(&l.name))
        .map(|l| l.inertial.mass.value)
        .sum();
    Ok((pinions, pitch_radius, mass))
}
