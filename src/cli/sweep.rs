//! `mrarm sweep`: a grid over scenario keys, in parallel on all cores, with a progress bar.

use super::files::{csv_text, load_scenario, write_file};
use crate::sim::error::SimResult;
use crate::sim::sweep::{grid, metric, run_point, Axis};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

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
    #[arg(long, value_delimiter = ',', default_value = "rms_dC")]
    pub metric: Vec<String>,
    /// Write the results here (CSV: the keys, then the metrics); otherwise print them.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs the grid.
pub fn run(a: &SweepArgs) -> SimResult<()> {
    let (base, origin) = load_scenario(&a.scenario, &[])?;
    let axes: Vec<Axis> = a
        .params
        .iter()
        .map(|p| Axis::parse(p))
        .collect::<SimResult<_>>()?;
    let points = grid(&axes);
    // check every point's scenario and the metric names before the long work starts
    for p in &points {
        let o: Vec<String> = p.iter().map(|(k, v)| format!("{k}={v:?}")).collect();
        base.with_overrides(&o)?;
    }
    for m in &a.metric {
        metric(&Default::default(), m)?;
    }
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
    let results: Vec<SimResult<Vec<f64>>> = points
        .par_iter()
        .map(|p| {
            let s = run_point(&base, p, &read);
            bar.inc(1);
            let s = s?;
            a.metric.iter().map(|m| metric(&s, m)).collect()
        })
        .collect();
    bar.finish_and_clear();
    let header: Vec<String> = axes
        .iter()
        .map(|x| x.key.clone())
        .chain(a.metric.iter().cloned())
        .collect();
    let mut rows = Vec::with_capacity(points.len());
    for (p, r) in points.iter().zip(results) {
        let values: Vec<f64> = r?;
        rows.push(
            p.iter()
                .map(|(_, v)| *v)
                .chain(values)
                .collect::<Vec<f64>>(),
        );
    }
    let csv = csv_text(&header, rows);
    match &a.out {
        Some(path) => write_file(path, &csv),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}
