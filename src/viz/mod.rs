//! Rerun output: a sink that observes finished results (physics code never calls it).
//!
//! Entity layout (time line `sim_time`, seconds):
//! - `plots/{channel}/{model}`: every record channel as a scalar series, analytical and
//!   prototype side by side under one quantity (`plots/hook_load/analytical`, ...);
//! - `world/...` (Z up): derrick, rack, carriage, pinions, top drive and the string segments,
//!   with transforms at the output rate and segments coloured by axial force;
//! - `events`: text log of notable events (motor saturation, flank changes; [`events`]);
//! - `well/...` (time line `md_mm`): the torque-and-drag well path and its series ([`well`]).

pub mod colormap;
pub mod events;
mod mode;
#[cfg(feature = "viz")]
mod sink;
#[cfg(feature = "viz")]
pub mod well;

pub use mode::RerunMode;
#[cfg(feature = "viz")]
pub use sink::{RerunSink, VizError};
