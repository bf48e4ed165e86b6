//! `mrarm report step`: where the step's error comes from (docs/accuracy.md, "What limits the
//! step"). Each row runs one setup at fixed steps of 1, 2 and 4 ms and compares its peak and rms
//! |dC| with the same setup at 2.5e-5 s. The outputs are sampled at 250 Hz so that no output
//! instant cuts a 4 ms step, and the steps are set on the built model, past the registry's
//! bound on `sim.dt` (2 ms), since the point is to show what a longer step would cost.

use crate::files::load_model;
use mrarm_core::error::SimResult;
use mrarm_core::run::integrator::REFERENCE_DT;
use mrarm_core::run::metrics::Summary;
use mrarm_core::run::run;
use std::fmt::Write;

/// The compared steps [s].
pub const STEPS: [f64; 3] = [1e-3, 2e-3, 4e-3];

/// The setups: what the row says, the preset and its overrides.
pub const SETUPS: &[(&str, &str, &[&str])] = &[
    ("default (two Bingham dampers at 1 A)", "default", &[]),
    ("shoulder damper only", "default", &["damper2.model=none"]),
    ("elbow damper only", "default", &["damper1.model=none"]),
    ("no dampers", "no-dampers", &[]),
    ("viscous dampers", "viscous-baseline", &[]),
    (
        "rough road (the arm mostly held below yield)",
        "rough-road",
        &[],
    ),
];

/// The summary of `preset` with `set` at a fixed step `dt` [s], outputs at 250 Hz.
fn summary_at(preset: &str, set: &[&str], dt: f64) -> SimResult<Summary> {
    let mut o: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    o.push("sim.output_rate=250".into());
    let mut model = load_model(preset, &o)?;
    model.dt = dt;
    model.adaptive = false;
    // RK4's own limits: the exponential step, which would take the held arm's steps, is off
    model.exponential = false;
    Ok(run(model, false, &mut |_| {})?.summary)
}

/// One setup's relative errors against its reference, at each of [`STEPS`].
#[derive(Clone, Debug, PartialEq)]
pub struct StepErrors {
    /// What the row says.
    pub label: &'static str,
    /// Peak |dC| against the reference's, relative [-], at each step.
    pub peak: [f64; STEPS.len()],
    /// rms |dC| against the reference's, relative [-], at each step.
    pub rms: [f64; STEPS.len()],
}

/// The errors of every setup.
pub fn step_errors() -> SimResult<Vec<StepErrors>> {
    SETUPS
        .iter()
        .map(|(label, preset, set)| {
            let reference = summary_at(preset, set, REFERENCE_DT)?;
            let mut row = StepErrors {
                label,
                peak: [0.0; STEPS.len()],
                rms: [0.0; STEPS.len()],
            };
            for (j, dt) in STEPS.iter().enumerate() {
                let s = summary_at(preset, set, *dt)?;
                row.peak[j] = s.peak_d_c / reference.peak_d_c - 1.0;
                row.rms[j] = s.rms_d_c / reference.rms_d_c - 1.0;
            }
            Ok(row)
        })
        .collect()
}

/// The Markdown table.
pub fn step_table() -> SimResult<String> {
    let percent = |e: &f64| format!("{:+.3} %", 100.0 * e);
    let mut out = String::new();
    let head: Vec<String> = ["peak", "rms"]
        .iter()
        .flat_map(|m| {
            STEPS
                .iter()
                .map(move |dt| format!("{m}_dC at {} ms", dt * 1e3))
        })
        .collect();
    let _ = writeln!(out, "| setup (outputs at 250 Hz) | {} |", head.join(" | "));
    let _ = writeln!(out, "|{}", " --- |".repeat(head.len() + 1));
    for row in step_errors()? {
        let cells: Vec<String> = row.peak.iter().chain(&row.rms).map(percent).collect();
        let _ = writeln!(out, "| {} | {} |", row.label, cells.join(" | "));
    }
    Ok(out)
}
