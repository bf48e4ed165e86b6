//! `mrarm frf`: transmissibility (magnitude and phase) from the linearised model or from
//! stepped-sine runs of the full model.

use crate::choice::InputArg;
use crate::files::{csv_text, load_scenario, write_file};
use clap::Args;
use mrarm_core::analysis::frf::{linear_frf, log_frequencies, nonlinear_frf, FrfOptions, Input};
use mrarm_core::column_names as col;
use mrarm_core::error::SimResult;

use std::path::PathBuf;

/// Arguments of `mrarm frf`.
#[derive(Args, Debug)]
pub struct FrfArgs {
    /// Scenario TOML file or preset name.
    pub scenario: String,
    /// Excitation: z_A, theta or road.
    #[arg(long, value_enum, default_value = Input::ZA.name())]
    pub input: InputArg,
    /// Response: dC_z, dC_x, dB_z, dB_x, q1, q2, z, theta (robot); z_s, z_u (quarter car).
    #[arg(long, default_value = col::DC_Z)]
    pub output: String,
    /// Lowest frequency [Hz].
    #[arg(allow_negative_numbers = true, long, default_value_t = FrfOptions::default().fmin)]
    pub fmin: f64,
    /// Highest frequency [Hz].
    #[arg(allow_negative_numbers = true, long, default_value_t = FrfOptions::default().fmax)]
    pub fmax: f64,
    /// Number of frequencies (log-spaced).
    #[arg(long, default_value_t = FrfOptions::default().points)]
    pub points: usize,
    /// Stepped-sine runs of the full nonlinear model instead of the linearisation.
    #[arg(long)]
    pub nonlinear: bool,
    /// Excitation amplitude of the stepped sines [m, or rad for theta].
    #[arg(allow_negative_numbers = true, long, default_value_t = FrfOptions::default().amplitude)]
    pub amplitude: f64,
    /// Rod-speed amplitude for the dampers' equivalent viscous coefficients (linear) [m/s].
    #[arg(allow_negative_numbers = true, long, default_value_t = FrfOptions::default().velocity)]
    pub velocity: f64,
    /// Write `f,magnitude,phase_deg` here; otherwise print it.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Computes and writes the response.
pub fn run(a: &FrfArgs) -> SimResult<()> {
    let (s, origin) = load_scenario(&a.scenario, &a.set)?;
    let input = a.input.0;
    let fs = log_frequencies(a.fmin, a.fmax, a.points)?;
    let read = |p: &str| origin.read(p);
    let points = if a.nonlinear {
        nonlinear_frf(&s, input, &a.output, &fs, a.amplitude, &read)?
    } else {
        linear_frf(&s, input, &a.output, &fs, a.velocity, &read)?
    };
    let csv = csv_text(
        &["f", "magnitude", "phase_deg"],
        points.iter().map(|p| [p.f, p.magnitude, p.phase_deg]),
    );
    match &a.out {
        Some(path) => write_file(path, &csv),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}
