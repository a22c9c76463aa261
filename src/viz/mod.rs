//! Rerun output: a sink that observes finished results (physics code never calls it).
//!
//! Entity layout (time line `sim_time`, seconds):
//! - `plots/{channel}/{model}`: every record channel as a scalar series, analytical and
//!   prototype side by side under one quantity (`plots/hook_load/analytical`, ...);
//! - `world/...` (Z up): the rig from its URDF (`world/rig/visual_geometries/{link}/...` in
//!   the links' frames, `world/rig/joints/{joint}` moving them at the output rate), the tooth
//!   pairs' forces and the top of the string, its segments coloured by axial force ([`rig`]);
//! - `gear/load_share`: each pinion's share of the mesh load, a bar chart;
//! - `events`: text log of notable events (motor saturation, flank changes; [`events`]);
//! - `cases/{case}/...`: `validate`'s cases, each as above plus its `agreement` table;
//! - `well/...` (time line `md_mm`): the torque-and-drag well path and its series ([`well`]);
//! - `string3d/...`: the 3D string's operations in their borehole ([`string3d`]);
//! - `sweep/...`: the stick-slip maps as images and one grid point's run ([`map`]).
//!
//! What each command's default layout shows: [`layout`] and `docs/viewer.md`.

pub mod colormap;
#[cfg(feature = "viz")]
mod error;
pub mod events;
#[cfg(feature = "viz")]
mod eye;
pub mod layout;
pub mod map;
mod mode;
pub mod rate;
#[cfg(feature = "viz")]
mod rig;
#[cfg(feature = "viz")]
mod sink;
#[cfg(feature = "viz")]
pub mod string3d;
#[cfg(feature = "viz")]
mod sweep;
#[cfg(feature = "viz")]
pub mod well;

#[cfg(feature = "viz")]
pub use error::VizError;
#[cfg(feature = "viz")]
pub use eye::EyeFrame;
pub use mode::RerunMode;
#[cfg(feature = "viz")]
pub use sink::{CaseLayout, RerunSink, RigView, TIMELINE};
