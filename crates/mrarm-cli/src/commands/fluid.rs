//! `mrarm fluid`: the yield stress of an MR fluid against the field (paper Fig. 8).

use crate::choice::FluidArg;
use crate::files::{csv_text, write_file};
use crate::table::{format_table, DIGITS};
use mrarm_core::damper::fluid::CURVE_H_MAX;
use mrarm_core::numerics::format::significant;

use clap::Args;
use mrarm_core::error::{SimError, SimResult};

use std::path::PathBuf;

/// Arguments of `mrarm fluid`.
#[derive(Args, Debug)]
pub struct FluidArgs {
    /// Fluid name.
    #[arg(long, value_enum, default_value = "MRF-132DG")]
    pub fluid: FluidArg,
    /// Highest field [A/m].
    #[arg(allow_negative_numbers = true, long, default_value_t = CURVE_H_MAX)]
    pub h_max: f64,
    /// Write the curve here (CSV columns H [A/m], tau_y [Pa]).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Prints or writes the curve.
pub fn run(a: &FluidArgs) -> SimResult<()> {
    let f = &a.fluid.0;
    if !(a.h_max.is_finite() && a.h_max > 0.0 && a.h_max <= 1e7) {
        return Err(SimError::invalid(
            "--h-max",
            a.h_max,
            "0 < value <= 1e7 A/m",
        ));
    }
    match &a.out {
        Some(path) => {
            let rows = (0..=300).map(|k| {
                let h = a.h_max * k as f64 / 300.0;
                [h, f.yield_stress(h)]
            });
            write_file(path, &csv_text(&["H", "tau_y"], rows))
        }
        None => {
            let rows: Vec<_> = (0..=6)
                .map(|k| {
                    let h = a.h_max * k as f64 / 6.0;
                    (
                        format!("{} kA/m", significant(h / 1e3, DIGITS)),
                        significant(f.yield_stress(h) / 1e3, DIGITS),
                        "kPa".to_string(),
                    )
                })
                .collect();
            let title = format!(
                "{}: tau_y(H) = {:.1} kPa tanh(6.33e-6 H), saturating near 200 kA/m (write it with --out)",
                f.name,
                f.tau_saturation() / 1e3
            );
            print!("{}", format_table(&title, &rows));
            Ok(())
        }
    }
}
