//! `mrarm report TABLE`: prints the result tables that the README and the docs quote, so that
//! they are regenerated rather than typed. Each committed table sits between the markers
//! `<!-- report TABLE -->` and `<!-- /report -->`; `tests/cli/tables.rs` fails when a committed table
//! differs from what this command prints now.

use crate::commands::laws::laws_markdown;
use crate::files::load_model;
use clap::Args;
use mrarm_core::error::{SimError, SimResult};
use mrarm_core::plant::Sample;
use mrarm_core::run::integrator::REFERENCE_DT;
use mrarm_core::run::run;
use std::fmt::Write;

/// The tables `mrarm report` prints, and where each is committed.
pub const TABLES: &[(&str, &str)] = &[
    ("paper", "README.md"),
    ("coupling", "docs/model.md"),
    ("stiffness", "docs/model.md"),
    ("laws", "docs/control.md"),
    ("accuracy", "docs/accuracy.md"),
    ("step", "docs/accuracy.md"),
    ("design_inputs", "docs/design.md"),
];

/// Arguments of `mrarm report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// Which table: paper (README), coupling and stiffness (docs/model.md), laws
    /// (docs/control.md), accuracy and step (docs/accuracy.md), design_inputs (docs/design.md).
    pub table: String,
}

/// Prints the table.
pub fn run_report(a: &ReportArgs) -> SimResult<()> {
    print!("{}", table(&a.table)?);
    Ok(())
}

/// The Markdown text of table `name`.
pub fn table(name: &str) -> SimResult<String> {
    match name {
        "paper" => paper(),
        "coupling" => coupling(),
        "stiffness" => stiffness(),
        "laws" => laws_markdown("default"),
        "accuracy" => accuracy(),
        "step" => crate::commands::report_step::step_table(),
        "design_inputs" => Ok(design_inputs()),
        _ => Err(SimError::invalid(
            "report",
            name,
            TABLES.iter().map(|t| t.0).collect::<Vec<_>>().join(", "),
        )),
    }
}

/// The designer's numeric inputs from their registry: flag, meaning, unit, range and the
/// defaults of both modes (docs/design.md, "Inputs").
fn design_inputs() -> String {
    use mrarm_core::analysis::design::{DesignInputs, DesignMode, FIELDS};
    use mrarm_core::numerics::format::significant;
    let (valve, rotary) = (
        DesignInputs::for_mode(DesignMode::Valve),
        DesignInputs::for_mode(DesignMode::RotaryShear),
    );
    let value = |i: &DesignInputs, f: &mrarm_core::analysis::design::Field, mode| match (f.get)(i) {
        Some(v) => format!("{} {}", significant(v, 4), f.unit.of(mode))
            .trim_end()
            .to_string(),
        None => "the design speed".into(),
    };
    let mut s = String::from(
        "| flag | meaning | range | default, valve | default, rotary shear |\n| --- | --- | --- | --- | --- |\n",
    );
    for f in FIELDS {
        let flag = f.flag.map_or_else(
            || format!("`{}` (no flag)", f.name()),
            |x| format!("`--{x}`"),
        );
        let rotary_default = if f.valve_only {
            "unused".to_string()
        } else {
            value(&rotary, f, DesignMode::RotaryShear)
        };
        let _ = writeln!(
            s,
            "| {flag} | {} | {} | {} | {} |",
            f.doc,
            f.range_text(DesignMode::Valve),
            value(&valve, f, DesignMode::Valve),
            rotary_default
        );
    }
    s
}

fn summary_of(scenario: &str, set: &[&str]) -> SimResult<mrarm_core::run::metrics::Summary> {
    let o: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Ok(run(load_model(scenario, &o)?, false, &mut |_| {})?.summary)
}

fn settling(s: &mrarm_core::run::metrics::Summary) -> String {
    if s.settling_time_c >= s.duration - 1e-9 {
        format!("not settled in {} s", s.duration)
    } else {
        format!("{:.2}", s.settling_time_c)
    }
}

/// The paper's point on the default robot (two-way coupling), with the one-way figures beside.
fn paper() -> SimResult<String> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| preset | rms \\|dC\\| [mm] | peak \\|dC\\| [mm] | settling time of C [s] | residual \\|dC\\| [mm] | rms \\|dC\\| one-way [mm] |"
    );
    let _ = writeln!(out, "| --- | --- | --- | --- | --- | --- |");
    for (preset, label) in [
        ("no-dampers", "no-dampers"),
        ("viscous-baseline", "viscous-baseline"),
        ("default", "default (MR, 1 A)"),
        ("full-current", "full-current (MR, 2 A)"),
    ] {
        let s = summary_of(preset, &["sim.coupling=two-way"])?;
        let one = summary_of(preset, &["sim.coupling=one-way"])?;
        let _ = writeln!(
            out,
            "| {label} | {:.2} | {:.1} | {} | {:.2} | {:.2} |",
            s.rms_d_c * 1e3,
            s.peak_d_c * 1e3,
            settling(&s),
            s.residual_d_c * 1e3,
            one.rms_d_c * 1e3
        );
    }
    Ok(out)
}

/// One-way against two-way as the hull grows (chassis scaled by k), and the arm's share.
fn coupling() -> SimResult<String> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| hull scale k | arm's share of J_O | rms \\|dC\\| two-way [mm] | rms \\|dC\\| one-way [mm] | one-way error |"
    );
    let _ = writeln!(out, "| --- | --- | --- | --- | --- |");
    for k in [1.0, 2.0, 4.0, 10.0, 30.0, 100.0] {
        let o = mrarm_core::run::validity::scaled_chassis(k);
        let mut two = o.clone();
        two.push("sim.coupling=two-way".into());
        let mut one = o;
        one.push("sim.coupling=one-way".into());
        let t = run(load_model("default", &two)?, false, &mut |_| {})?.summary;
        let w = run(load_model("default", &one)?, false, &mut |_| {})?.summary;
        let share = w.one_way_arm_inertia_share.unwrap_or(0.0);
        let _ = writeln!(
            out,
            "| {k} | {:.1} % | {:.2} | {:.2} | {:+.0} % |",
            100.0 * share,
            t.rms_d_c * 1e3,
            w.rms_d_c * 1e3,
            100.0 * (w.rms_d_c / t.rms_d_c - 1.0)
        );
    }
    Ok(out)
}

/// The default joint stiffnesses decided again from two-way runs.
fn stiffness() -> SimResult<String> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| joints c1 / c2 [N m/rad] | coupling | no dampers: rms / peak \\|dC\\| [mm] | MR 1 A | MR 2 A | rms gain 0 -> 2 A |"
    );
    let _ = writeln!(out, "| --- | --- | --- | --- | --- | --- |");
    for (c1, c2) in [(4000.0, 1800.0), (10000.0, 4500.0)] {
        for coupling in ["two-way", "one-way"] {
            let base = [
                format!("arm.c1={c1}"),
                format!("arm.c2={c2}"),
                format!("sim.coupling={coupling}"),
            ];
            let with = |extra: &[&str]| -> SimResult<mrarm_core::run::metrics::Summary> {
                let mut o: Vec<String> = base.to_vec();
                o.extend(extra.iter().map(|s| s.to_string()));
                Ok(run(load_model("default", &o)?, false, &mut |_| {})?.summary)
            };
            let none = with(&["damper1.model=none", "damper2.model=none"])?;
            let one = with(&["control.current1=1", "control.current2=1"])?;
            let two = with(&["control.current1=2", "control.current2=2"])?;
            let cell = |s: &mrarm_core::run::metrics::Summary| {
                format!("{:.1} / {:.1}", s.rms_d_c * 1e3, s.peak_d_c * 1e3)
            };
            let _ = writeln!(
                out,
                "| {c1} / {c2} | {coupling} | {} | {} | {} | {:.0} % |",
                cell(&none),
                cell(&one),
                cell(&two),
                100.0 * (1.0 - two.rms_d_c / none.rms_d_c)
            );
        }
    }
    Ok(out)
}

/// Convergence in the step on the default preset, sample by sample against a 2.5e-5 s reference.
fn accuracy() -> SimResult<String> {
    let runs =
        |dt: Option<f64>| -> SimResult<(Vec<Sample>, mrarm_core::run::metrics::Summary, f64)> {
            let o: Vec<String> = dt.map(|d| format!("sim.dt={d}")).into_iter().collect();
            let mut model = load_model("default", &o)?;
            // the reference is RK4 throughout, independent of the exponential step
            model.exponential = dt != Some(REFERENCE_DT);
            let step = model.dt;
            let r = run(model, true, &mut |_| {})?;
            Ok((r.samples, r.summary, step))
        };
    let auto_2a = load_model(
        "default",
        &["control.current1=2".into(), "control.current2=2".into()],
    )?
    .dt;
    let (reference, rs, _) = runs(Some(REFERENCE_DT))?;
    let (auto_samples, auto_summary, auto) = runs(None)?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| sim.dt | rms_dC [m] | peak_dC [m] | peak_dC vs reference | max abs dC error [m] | relative to peak |"
    );
    let _ = writeln!(out, "| --- | --- | --- | --- | --- | --- |");
    let _ = writeln!(
        out,
        "| 2.5e-5 (reference) | {:.6e} | {:.6e} | - | - | - |",
        rs.rms_d_c, rs.peak_d_c
    );
    let mut row = |label: String, samples: &[Sample], s: &mrarm_core::run::metrics::Summary| {
        let err = samples
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a.d_c[0] - b.d_c[0]).hypot(a.d_c[1] - b.d_c[1]))
            .fold(0.0, f64::max);
        let _ = writeln!(
            out,
            "| {label} | {:.6e} | {:.6e} | {:+.3} % | {:.1e} | {:.1e} |",
            s.rms_d_c,
            s.peak_d_c,
            100.0 * (s.peak_d_c / rs.peak_d_c - 1.0),
            err,
            err / rs.peak_d_c
        );
    };
    for dt in [1e-4, 2.5e-4, 5e-4, 1e-3, 2e-3] {
        let (samples, s, _) = runs(Some(dt))?;
        let mut label = format!("{dt:e}");
        let mut notes = vec![];
        if (dt - auto).abs() < 1e-12 {
            notes.push("the automatic step at 1 A");
        }
        if (dt - auto_2a).abs() < 1e-12 {
            notes.push("at 2 A");
        }
        if !notes.is_empty() {
            label = format!("{label} ({})", notes.join(", "));
        }
        row(label, &samples, &s);
    }
    // the automatic step also takes long steps where both sliders slip (sim::long_step)
    let label = format!("automatic ({auto:e}, one step across two where both sliders slip)");
    row(label, &auto_samples, &auto_summary);
    Ok(out)
}
