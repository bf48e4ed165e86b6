//! `mrarm simulate`.

use crate::files::{load_model, write_file, CsvFile};
use crate::table::{format_table, DIGITS};
use clap::Args;
use mrarm_core::error::SimResult;
use mrarm_core::numerics::format::significant;
use mrarm_core::plant::Sample;
use mrarm_core::run as sim_run;
use mrarm_core::run::metrics::Summary;
use mrarm_core::run::summary_metrics as metric_names;

use std::path::PathBuf;

/// Arguments of `mrarm simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Scenario TOML file, or a preset name (see `mrarm presets`).
    pub scenario: String,
    /// Write the time series here (CSV, columns of docs/model.md §12).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the summary metrics here (JSON).
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Override a scenario key, e.g. `--set terrain.height=0.08 --set damper1.model=bingham`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Runs the scenario and writes what was asked for.
pub fn run(a: &SimulateArgs) -> SimResult<()> {
    let model = load_model(&a.scenario, &a.set)?;
    let columns = Sample::columns_of(&model);
    let table = model.plant.columns(&model);
    // indicatif draws only on a terminal; short runs finish before it would show
    let bar = indicatif::ProgressBar::new(1000);
    if model.scenario.sim.duration < 60.0 {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar.set_style(
        indicatif::ProgressStyle::with_template("simulating {bar:40} {percent:>3} % (eta {eta})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // the time series streams to disk: memory stays flat however long the run
    let mut csv = match &a.out {
        Some(path) => Some(CsvFile::create(path, &columns)?),
        None => None,
    };
    let mut failed = None;
    let result = sim_run::run_streaming(
        model,
        &mut |x| {
            if let (Some(w), None) = (csv.as_mut(), &failed) {
                if let Err(e) = w.row(table.iter().map(|c| c.value(x))) {
                    failed = Some(e);
                }
            }
        },
        &mut |f| bar.set_position((f * 1000.0) as u64),
    );
    bar.finish_and_clear();
    let summary = result?;
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(e) = failed {
        return Err(e);
    }
    if let Some(w) = csv {
        w.finish()?;
    }
    if let Some(path) = &a.summary {
        let json = serde_json::to_string_pretty(&summary).unwrap_or_default();
        write_file(path, &(json + "\n"))?;
    }
    if a.out.is_none() && a.summary.is_none() {
        print!("{}", summary_table(&summary));
    }
    Ok(())
}

/// The summary as a readable table.
pub fn summary_table(s: &Summary) -> String {
    if let Some(a) = s.rms_body_acc {
        let rows = vec![
            (
                "rms body acceleration".to_string(),
                significant(a, DIGITS),
                "m/s^2  (sprung mass)".to_string(),
            ),
            (
                metric_names::F_ZEF.into(),
                significant(s.f_zef.unwrap_or(0.0), DIGITS),
                "N  (tyre load fluctuation, eq. 1)".into(),
            ),
            (
                "F_z,ref".into(),
                significant(s.f_z_ref, DIGITS),
                "N  (static tyre load)".into(),
            ),
            (
                "peak R".into(),
                significant(s.peak_r1, DIGITS),
                "N  (suspension damper)".into(),
            ),
            (
                "energy".into(),
                significant(s.energy_1, DIGITS),
                "J  (absorbed)".into(),
            ),
            (
                "coil power".into(),
                significant(s.coil_power, DIGITS),
                "W  (mean)".into(),
            ),
            (
                "samples".into(),
                s.samples.to_string(),
                format!(
                    "over {} s, dt = {} s",
                    significant(s.duration, DIGITS),
                    significant(s.dt, DIGITS)
                ),
            ),
        ];
        return format_table(&s.name, &rows);
    }
    let mm = |v: f64| significant(v * 1000.0, DIGITS);
    let mut rows = vec![
        (
            "rms |dC|".to_string(),
            mm(s.rms_d_c),
            "mm  (end-effector deviation, hull frame)".to_string(),
        ),
        ("peak |dC|".into(), mm(s.peak_d_c), "mm".into()),
        ("rms dC_z".into(), mm(s.rms_d_c_z), "mm".into()),
        ("peak |dC_z|".into(), mm(s.peak_d_c_z), "mm".into()),
        ("rms |dB|".into(), mm(s.rms_d_b), "mm".into()),
        ("peak |dB|".into(), mm(s.peak_d_b), "mm".into()),
        (
            "residual |dC|".into(),
            mm(s.residual_d_c),
            "mm  (mean over the last second)".into(),
        ),
        (
            "settling time C".into(),
            significant(s.settling_time_c, DIGITS),
            "s  (last exit from the band)".into(),
        ),
    ];
    match s.f_zef {
        Some(f) => rows.push((
            metric_names::F_ZEF.into(),
            significant(f, DIGITS),
            "N  (track load fluctuation, eq. 1)".into(),
        )),
        None => rows.push((
            metric_names::F_ZEF.into(),
            "-".into(),
            "(prescribed motion: no chassis loads)".into(),
        )),
    }
    rows.extend([
        (
            "F_z,ref".to_string(),
            significant(s.f_z_ref, DIGITS),
            "N  (static track load)".to_string(),
        ),
        (
            "peak R1 / R2".into(),
            format!(
                "{} / {}",
                significant(s.peak_r1, DIGITS),
                significant(s.peak_r2, DIGITS)
            ),
            "N".into(),
        ),
        (
            "energy 1 / 2".into(),
            format!(
                "{} / {}",
                significant(s.energy_1, DIGITS),
                significant(s.energy_2, DIGITS)
            ),
            "J  (absorbed)".into(),
        ),
        (
            "coil power".into(),
            significant(s.coil_power, DIGITS),
            "W  (mean, both coils)".into(),
        ),
        (
            "T1 / T2 at end".into(),
            format!(
                "{} / {}",
                significant(s.temperature_end[0], DIGITS),
                significant(s.temperature_end[1], DIGITS)
            ),
            "degC".into(),
        ),
        (
            "samples".into(),
            s.samples.to_string(),
            format!(
                "over {} s, dt = {} s",
                significant(s.duration, DIGITS),
                significant(s.dt, DIGITS)
            ),
        ),
    ]);
    format_table(&s.name, &rows)
}
