//! The channel vocabulary of every record: one schema, `(name, unit)` in row order, shared by
//! the analytical models and the prototype so that the same metric reads the same channel of
//! either ([`super::metrics`]).

/// The hoisting view of a run (upward positive, displacements from the start), SI: the first
/// channels of the chain's record and of the prototype's ([`prototype_channels`]).
pub const HOIST_CHANNELS: &[(&str, &str)] = &[
    ("top_drive_position", "m"),
    ("top_drive_velocity", "m/s"),
    ("top_drive_accel", "m/s^2"),
    ("bha_position", "m"),
    ("bha_velocity", "m/s"),
    ("bha_accel", "m/s^2"),
    ("hook_load", "N"),
];

/// Record channels of a chain run after [`HOIST_CHANNELS`]: the drive, the energies and the
/// drilling view of the bit (downward positive: `bit_displacement` z relative to the top drive
/// from the unstretched string, `bit_position` from the start, `bit_accel`, `rop`), SI.
pub const CHAIN_CHANNELS: &[(&str, &str)] = &[
    ("pinion_force", "N"),
    ("kinetic_energy", "J"),
    ("elastic_energy", "J"),
    ("bit_displacement", "m"),
    ("bit_position", "m"),
    ("bit_accel", "m/s^2"),
    ("rop", "m/s"),
];

/// Record channels of a drilling run (downward positive, SI).
pub const DRILLING_CHANNELS: &[(&str, &str)] = &[
    ("bit_displacement", "m"),
    ("bit_velocity", "m/s"),
    ("bit_accel", "m/s^2"),
    ("rop", "m/s"),
    ("bit_position", "m"),
    ("pinion_force", "N"),
];

/// Channels of the prototype's record, `(name, unit)`, in row order: the analytical chain's
/// hoisting channels ([`HOIST_CHANNELS`], upward positive, displacements from the start), the
/// drilling channels ([`DRILLING_CHANNELS`], downward positive: `bit_displacement` is the bit's
/// displacement relative to the top drive measured from the unstretched string, `bit_position`
/// its absolute downward displacement from the unstretched zero configuration, `rop` its
/// downward velocity), then the prototype's own ([`RIG_CHANNELS`]).
pub fn prototype_channels() -> impl Iterator<Item = (&'static str, &'static str)> {
    HOIST_CHANNELS
        .iter()
        .chain(DRILLING_CHANNELS)
        .chain(&RIG_CHANNELS)
        .copied()
}

/// The prototype's channels beyond the analytical models' (after [`DRILLING_CHANNELS`]); three
/// are the torsion's: the twist (top-drive angle minus bit angle), the bit's angular velocity
/// and the torque the top drive exerts on the string (`torsion.rs`); the last is the force of the
/// carriage's stops on it (the guide joint's `<limit>`, up positive, 0 off them).
pub const RIG_CHANNELS: [(&str, &str); 9] = [
    ("motor_torque", "N m"),
    ("motor_saturated", "1"),
    ("derrick_deflection", "m"),
    ("pipe_top_tension", "N"),
    ("mesh_force_per_pinion", "N"),
    ("string_twist", "rad"),
    ("bit_rotation_speed", "rad/s"),
    ("top_drive_torque", "N m"),
    ("carriage_stop_force", "N"),
];

/// Per-pinion channels of a compliant coupling, `{name}_{k}` for pinion k = 1..N: the mean
/// mesh force along the rack over the output interval (up positive; `mesh_force_per_pinion`
/// is the engaged pinions' mean of it), and from the last mesh subcycle
/// the tooth pairs in contact, those of them in conjugate contact (on the path of contact,
/// `docs/gears.md`, "Loads"), the largest tooth normal force, the largest Lewis root stress
/// and the transmission error; then the two most loaded tooth pairs in contact, `a` and `b`
/// (the contact ratio is below 2), each with its normal force, penetration and contact point
/// in the mesh frame (along the rack from the pinion centre, and off the rack's pitch line);
/// zeros for a pair not in contact.
pub const GEAR_CHANNELS: [(&str, &str); 14] = [
    ("mesh_force", "N"),
    ("tooth_pairs", "1"),
    ("conjugate_pairs", "1"),
    ("max_tooth_force", "N"),
    ("root_stress", "Pa"),
    ("transmission_error", "m"),
    ("tooth_force_a", "N"),
    ("penetration_a", "m"),
    ("contact_along_a", "m"),
    ("contact_off_a", "m"),
    ("tooth_force_b", "N"),
    ("penetration_b", "m"),
    ("contact_along_b", "m"),
    ("contact_off_b", "m"),
];
