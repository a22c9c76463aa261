//! `rackdrill urdf [SCENARIO] [--out DIR]`: the scenario's rig and drillstring as URDF, with the
//! tooth meshes it names (`docs/urdf.md`).

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use super::CmdResult;
use crate::error::Error;
use crate::prototype::scenario_run::{Fidelity, params};
use crate::prototype::urdf_gen::{URDF_FILE, rig_meshes, rig_only_urdf, rig_urdf};
use crate::scenario::Scenario;
use crate::scenario::shipped as shipped_scenario;

/// Arguments of `urdf`.
#[derive(Debug, Args)]
pub struct UrdfArgs {
    /// Scenario TOML file [default: assets/scenarios/tripping_out.toml].
    scenario: Option<PathBuf>,
    /// The flexible mast (its nodes on prismatic joints from `derrick_base` up) instead of fixing
    /// the derrick to the world.
    #[arg(long)]
    flexible_derrick: bool,
    /// Write `rig.urdf` and the meshes it names (`meshes/pinion.obj`, `meshes/rack.obj`) into
    /// this folder instead of printing the URDF.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The rig alone, with the `<rackdrill>` element a scenario's `rig.urdf` reads (the gear,
    /// motors and derrick section of the scenario), instead of the rig and its drillstring.
    #[arg(long)]
    rig_only: bool,
}

/// Loads the scenario and prints its URDF, or writes it with its meshes.
pub fn run(args: &UrdfArgs) -> CmdResult {
    let path = args
        .scenario
        .clone()
        .unwrap_or_else(|| shipped_scenario("tripping_out.toml"));
    let scenario = Scenario::load(&path)?;
    let fidelity = Fidelity {
        flexible_derrick: args.flexible_derrick,
        ..Fidelity::VERIFICATION
    };
    let p = params(&scenario, fidelity)?;
    let text = if args.rig_only {
        rig_only_urdf(&p.rig, &scenario)?
    } else {
        rig_urdf(&p.rig, &p.string)?
    };
    if let Some(dir) = &args.out {
        let mut files = vec![(URDF_FILE, text)];
        files.extend(rig_meshes(&p.rig));
        for (name, text) in files {
            let file = dir.join(name);
            let output = |source| Error::Output {
                path: file.clone(),
                source,
            };
            if let Some(parent) = file.parent() {
                std::fs::create_dir_all(parent).map_err(output)?;
            }
            std::fs::write(&file, text).map_err(output)?;
        }
        return Ok(0);
    }
    // A closed pipe (`rackdrill urdf | head`) is not an error.
    match writeln!(std::io::stdout().lock(), "{text}") {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::Output {
            path: PathBuf::from("<stdout>"),
            source: e,
        }),
        _ => Ok(0),
    }
}
