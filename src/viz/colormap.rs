//! The diverging colour map of the sink's axial forces (the rig's string and the well path):
//! compression blue, zero white, tension red. A pure function, tested without Rerun.

/// Colour of `value` on a blue-white-red map scaled by `scale` (> 0, the largest `|value|`
/// shown): `x = value / scale` clamped to [-1, 1]; `x >= 0` fades white `(255, 255, 255)` to red
/// `(255, 0, 0)` as `(255, g, g)`, `g = 255 (1 - x)`; `x < 0` fades white to blue `(0, 0, 255)`
/// likewise. A non-positive or non-finite `scale` (an unloaded string) maps everything to white.
pub fn diverging_rgb(value: f64, scale: f64) -> [u8; 3] {
    if !(scale.is_finite() && scale > 0.0) {
        return [255; 3];
    }
    let x = (value / scale).clamp(-1.0, 1.0);
    // x in [-1, 1], so the product is in [0, 255]: the cast truncates, never saturates.
    let fade = (255.0 * (1.0 - x.abs())) as u8;
    if x >= 0.0 {
        [255, fade, fade]
    } else {
        [fade, fade, 255]
    }
}
