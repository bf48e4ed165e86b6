//! The `mrarm` binary: a subcommand runs batch work; without one it prints help.

use clap::Parser;

fn main() {
    let cli = mrarm::cli::Cli::parse();
    std::process::exit(mrarm::cli::main_with(cli));
}
