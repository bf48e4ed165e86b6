//! `mrarm presets`.

use mrarm_core::error::SimResult;
use mrarm_core::presets::{description, PRESETS};

/// Lists the presets, one line each.
pub fn run() -> SimResult<()> {
    let width = PRESETS.iter().map(|p| p.name.len()).max().unwrap_or(0);
    for p in PRESETS {
        println!("{:width$}  {}", p.name, description(p));
    }
    println!("\nRun one with `mrarm simulate NAME`; the files are in assets/presets/.");
    Ok(())
}
