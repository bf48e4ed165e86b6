//! `mrarm modes`: natural frequencies, damping ratios and mode shapes of the linearised system.

use crate::files::load_scenario;
use clap::Args;
use mrarm_core::analysis::linear::EQUIVALENT_VELOCITY;
use mrarm_core::analysis::linear::{linear_model, linearize, modes, scenario_equivalent_damping};
use mrarm_core::error::SimResult;

/// Arguments of `mrarm modes`.
#[derive(Args, Debug)]
pub struct ModesArgs {
    /// Scenario TOML file or preset name.
    pub scenario: String,
    /// The arm alone on a hull held still (otherwise chassis and arm).
    #[arg(long)]
    pub fixed_hull: bool,
    /// Rod-speed amplitude at which MR dampers are replaced by equivalent viscous ones [m/s].
    #[arg(allow_negative_numbers = true, long, default_value_t = EQUIVALENT_VELOCITY)]
    pub velocity: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Prints the modes.
pub fn run(a: &ModesArgs) -> SimResult<()> {
    let (s, origin) = load_scenario(&a.scenario, &a.set)?;
    let model = linear_model(&s, a.velocity, a.fixed_hull, &|p| origin.read(p))?;
    let lin = linearize(&model)?;
    let ms = modes(&lin)?;
    let c_eq = scenario_equivalent_damping(&s, a.velocity);
    if a.json {
        let v = serde_json::json!({
            "coordinates": lin.names,
            "equivalent_damping_N_s_per_m": c_eq,
            "velocity_amplitude_m_per_s": a.velocity,
            "modes": ms,
        });
        println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
        return Ok(());
    }
    println!(
        "{} modes of {} ({}); dampers as viscous {:.1} / {:.1} N s/m (equivalent at {} m/s rod speed, currents {} / {} A)",
        ms.len(),
        s.name,
        if !model.plant.has_arm() {
            "two-mass oscillator; overdamped modes are not listed"
        } else if a.fixed_hull {
            "arm on a fixed hull"
        } else {
            "chassis and arm"
        },
        c_eq[0],
        c_eq[1],
        a.velocity,
        s.control.current1,
        s.control.current2
    );
    print!("  mode  f [Hz]    zeta    ");
    for n in &lin.names {
        print!("{n:>8}");
    }
    println!();
    for (k, m) in ms.iter().enumerate() {
        print!(
            "  {:>4}  {:>7.3}  {:>6.4}  ",
            k + 1,
            m.frequency_hz,
            m.damping_ratio
        );
        for x in &m.shape {
            print!("{x:>8.3}");
        }
        println!();
    }
    Ok(())
}
