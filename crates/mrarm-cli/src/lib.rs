//! The `mrarm` command line: batch runs, damper characterisation, preset listing.

mod choice;
pub mod commands;
pub mod files;
pub mod table;

use clap::{Parser, Subcommand};

/// Simulator of a tracked robot with a compliant two-link arm and controllable MR dampers.
#[derive(Parser, Debug)]
#[command(name = "mrarm", version, about, long_about = None)]
pub struct Cli {
    /// What to do; without a subcommand mrarm prints this help.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a scenario (a TOML file or a preset name) and write its time series and summary.
    Simulate(commands::simulate::SimulateArgs),
    /// Sinusoidal stroke test of one damper, as on a damper test rig (CSV columns t,x,v,F).
    Damper(commands::damper::DamperArgs),
    /// List the presets.
    Presets,
    /// Every scenario key with its unit, default, range and meaning (also as JSON or Markdown).
    Keys(commands::keys::KeysArgs),
    /// Every output column and summary metric with its unit and meaning (also JSON or Markdown).
    Outputs(commands::outputs::OutputsArgs),
    /// Natural frequencies, damping ratios and mode shapes of the linearised system.
    Modes(commands::modes::ModesArgs),
    /// Transmissibility from z_A, theta or the road to an output (linear, or stepped sines).
    Frf(commands::frf::FrfArgs),
    /// Dominant frequency and damping ratio of a recorded oscillation, with uncertainties.
    Identify(commands::identify::IdentifyArgs),
    /// A grid over scenario keys, in parallel, any metrics out.
    Sweep(commands::sweep::SweepArgs),
    /// The yield stress of an MR fluid against the field (paper Fig. 8).
    Fluid(commands::fluid::FluidArgs),
    /// Size an MR damper for force targets in a given space and write its [damperN] table.
    Design(commands::design::DesignArgs),
    /// Compare every control law with passive-off and passive-on on three bumps (Markdown).
    Laws(commands::laws::LawsArgs),
    /// Print a result table that the README or docs quote (paper, coupling, stiffness, laws,
    /// accuracy, step, design_inputs).
    Report(commands::report::ReportArgs),
}

/// Runs the command line; returns the process exit code.
pub fn main_with(cli: Cli) -> i32 {
    let result = match cli.command {
        Some(Command::Simulate(a)) => commands::simulate::run(&a),
        Some(Command::Damper(a)) => commands::damper::run(&a),
        Some(Command::Presets) => commands::presets::run(),
        Some(Command::Design(a)) => match commands::design::run(&a) {
            Ok(true) => Ok(()),
            Ok(false) => return 3,
            Err(e) => Err(e),
        },
        Some(Command::Keys(a)) => commands::keys::run(&a),
        Some(Command::Outputs(a)) => commands::outputs::run(&a),
        Some(Command::Laws(a)) => commands::laws::run_laws(&a),
        Some(Command::Report(a)) => commands::report::run_report(&a),
        Some(Command::Fluid(a)) => commands::fluid::run(&a),
        Some(Command::Sweep(a)) => match commands::sweep::run(&a) {
            Ok(0) => Ok(()),
            Ok(_) => return 4,
            Err(e) => Err(e),
        },
        Some(Command::Modes(a)) => commands::modes::run(&a),
        Some(Command::Frf(a)) => commands::frf::run(&a),
        Some(Command::Identify(a)) => commands::identify::run(&a),
        None => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            println!();
            Ok(())
        }
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}
