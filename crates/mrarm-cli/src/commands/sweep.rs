//! `mrarm sweep`: a grid over scenario keys, in parallel on all cores, with a progress bar.

use crate::files::{load_scenario, write_file};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use mrarm_core::analysis::sweep::{grid, metric, point_overrides, run_points, Axis};
use mrarm_core::error::{SimError, SimResult};
use mrarm_core::run::summary_metrics as metric_names;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Arguments of `mrarm sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Scenario TOML file or preset name.
    pub scenario: String,
    /// A swept key, `KEY=START:STOP:N`; repeat for a grid.
    #[arg(long = "param", required = true)]
    pub params: Vec<String>,
    /// Metrics to report, comma-separated summary names (e.g. rms_dC,F_zef).
    #[arg(long, value_delimiter = ',', default_value = metric_names::RMS_D_C)]
    pub metric: Vec<String>,
    /// Write the results here (CSV: the keys, the metrics, then `error`, empty where the point ran);
    /// otherwise print them.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs the grid and returns how many points failed. A failing point (a value out of range, a
/// model too stiff, a run that diverges) does not stop the others: its row holds its parameters,
/// empty metrics and the error in the `error` column, and stderr names it.
pub fn run(a: &SweepArgs) -> SimResult<usize> {
    let (base, origin) = load_scenario(&a.scenario, &[])?;
    let axes: Vec<Axis> = a
        .params
        .iter()
        .map(|p| Axis::parse(p))
        .collect::<SimResult<_>>()?;
    mrarm_core::analysis::sweep::check_size(&axes)?;
    // what every point shares is checked before the long work starts: the keys and the metrics
    for axis in &axes {
        check_key(&axis.key)?;
    }
    for m in &a.metric {
        metric(&Default::default(), m)?;
    }
    let points = grid(&axes);
    let overrides: Vec<Vec<String>> = points.iter().map(|p| point_overrides(p)).collect();
    let bar = if std::io::stderr().is_terminal() {
        let b = ProgressBar::new(points.len() as u64);
        b.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {eta} left")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b
    } else {
        ProgressBar::hidden()
    };
    let read = |p: &str| origin.read(p);
    let results = run_points(&base, &overrides, &a.metric, &read, &|| bar.inc(1));
    bar.finish_and_clear();
    let header: Vec<String> = axes
        .iter()
        .map(|x| x.key.clone())
        .chain(a.metric.iter().cloned())
        .chain(["error".to_string()])
        .collect();
    let mut rows = Vec::with_capacity(points.len());
    let mut failed = 0;
    for ((p, o), r) in points.iter().zip(&overrides).zip(results) {
        let mut row: Vec<String> = p.iter().map(|(_, v)| number(*v)).collect();
        match r {
            Ok(values) => {
                row.extend(values.into_iter().map(number));
                row.push(String::new());
            }
            Err(e) => {
                failed += 1;
                eprintln!("sweep point {} failed: {e}", o.join(" "));
                row.extend(a.metric.iter().map(|_| String::new()));
                row.push(e.to_string());
            }
        }
        rows.push(row);
    }
    let csv = text_csv(&header, &rows);
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None => print!("{csv}"),
    }
    if failed > 0 {
        eprintln!(
            "sweep: {failed} of {} points failed (their rows hold the error); the others completed",
            points.len()
        );
    }
    Ok(failed)
}

/// Refuses a swept key that the registry does not have (every point would fail alike).
fn check_key(key: &str) -> SimResult<()> {
    match mrarm_core::scenario::registry::find(key) {
        Some(_) => Ok(()),
        None => Err(SimError::invalid(
            "--param",
            key,
            "a scenario key (see mrarm keys)",
        )),
    }
}

/// A number in Rust's shortest round-trip form.
fn number(v: f64) -> String {
    format!("{v}")
}

/// CSV text of text fields, written with the `csv` crate (an error message with a comma is
/// quoted).
fn text_csv(header: &[String], rows: &[Vec<String>]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(header);
    for r in rows {
        let _ = w.write_record(r);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}
