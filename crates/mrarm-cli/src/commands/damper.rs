//! `mrarm damper`: a sinusoidal stroke test of one damper.

use crate::choice::ModelArg;
use crate::files::{csv_text, load_scenario, write_file};
use crate::table::{format_table, DIGITS};
use clap::Args;
use mrarm_core::analysis::stroke::{checked_stroke_test, rig_current, StrokePoint, StrokeTest};
use mrarm_core::damper::Damper;
use mrarm_core::error::{SimError, SimResult};
use mrarm_core::numerics::format::significant;
use mrarm_core::scenario::validate::validate_damper;
use mrarm_core::scenario::{DamperConfig, DamperModel};

use std::path::PathBuf;

/// Arguments of `mrarm damper`.
#[derive(Args, Debug)]
pub struct DamperArgs {
    /// Damper model (default: the scenario's, else bouc-wen).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// Coil current [A] (default 0).
    #[arg(allow_negative_numbers = true, long, conflicts_with = "voltage")]
    pub current: Option<f64>,
    /// Several coil currents [A], comma-separated: one loop each, in one CSV with a `current` column.
    #[arg(allow_negative_numbers = true, long, value_delimiter = ',', conflicts_with_all = ["current", "voltage"])]
    pub currents: Vec<f64>,
    /// Command voltage [V] (bouc-wen only; converted with the damper's driver gain).
    #[arg(allow_negative_numbers = true, long)]
    pub voltage: Option<f64>,
    /// Stroke amplitude [m].
    #[arg(allow_negative_numbers = true, long, default_value_t = StrokeTest::default().amplitude)]
    pub amplitude: f64,
    /// Stroke frequency [Hz].
    #[arg(allow_negative_numbers = true, long, default_value_t = StrokeTest::default().frequency)]
    pub frequency: f64,
    /// Number of cycles.
    #[arg(long, default_value_t = StrokeTest::default().cycles)]
    pub cycles: u32,
    /// Take the damper's parameters from this scenario (file or preset name).
    #[arg(long)]
    pub scenario: Option<String>,
    /// Which damper of the scenario: 1 (at A) or 2 (at B).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=2))]
    pub damper: u8,
    /// Write the loop here (CSV columns t,x,v,F).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs the stroke test.
pub fn run(a: &DamperArgs) -> SimResult<()> {
    let mut cfg: DamperConfig = match &a.scenario {
        Some(s) => {
            let (scenario, _) = load_scenario(s, &[])?;
            if a.damper == 1 {
                scenario.damper1
            } else {
                scenario.damper2
            }
        }
        None => DamperConfig {
            damper: Damper::of(DamperModel::BoucWen),
            ..DamperConfig::default()
        },
    };
    if let Some(ModelArg(m)) = a.model {
        cfg.damper.kind = cfg.damper.kind.switched_to(m);
    }
    validate_damper("damper", &cfg)?;
    let damper = cfg.damper.clone();
    let current = rig_current(&damper, a.current, a.voltage)?;
    let test = StrokeTest {
        amplitude: a.amplitude,
        frequency: a.frequency,
        cycles: a.cycles,
        current,
        ..StrokeTest::default()
    };
    test.check()?;
    if !a.currents.is_empty() {
        let mut table = Vec::new();
        let mut rows = vec![];
        for &i in &a.currents {
            if !(i.is_finite() && (0.0..=100.0).contains(&i)) {
                return Err(SimError::invalid(
                    "--currents",
                    i,
                    "each 0 <= value <= 100 A",
                ));
            }
            let points = checked_stroke_test(&damper, &StrokeTest { current: i, ..test })?;
            table.extend(points.iter().map(|p| [i, p.t, p.x, p.v, p.f]));
            let fmax = points.iter().map(|p| p.f.abs()).fold(0.0, f64::max);
            rows.push((
                format!("{i} A"),
                significant(fmax, DIGITS),
                "N peak".to_string(),
            ));
        }
        return match &a.out {
            Some(path) => write_file(path, &csv_text(&["current", "t", "x", "v", "F"], table)),
            None => {
                print!(
                    "{}",
                    format_table("stroke tests (write the loops with --out loops.csv)", &rows)
                );
                Ok(())
            }
        };
    }
    let points = checked_stroke_test(&damper, &test)?;
    match &a.out {
        Some(path) => write_file(path, &loop_csv(&points)),
        None => {
            print!("{}", loop_table(&cfg, &test, &points));
            Ok(())
        }
    }
}

/// CSV text `t,x,v,F` of a loop.
pub fn loop_csv(points: &[StrokePoint]) -> String {
    csv_text(
        &["t", "x", "v", "F"],
        points.iter().map(|p| [p.t, p.x, p.v, p.f]),
    )
}

/// A table of the last cycle's characteristics.
fn loop_table(cfg: &DamperConfig, t: &StrokeTest, points: &[StrokePoint]) -> String {
    let per = t.points_per_cycle as usize;
    let last = &points[points.len() - 1 - per..];
    let fmax = last.iter().map(|p| p.f).fold(f64::MIN, f64::max);
    let fmin = last.iter().map(|p| p.f).fold(f64::MAX, f64::min);
    let work = last[last.len() - 1].work - last[0].work;
    let w = std::f64::consts::TAU * t.frequency;
    let c_eq = work / (std::f64::consts::PI * w * t.amplitude * t.amplitude);
    let model = mrarm_core::scenario::model_name(cfg.model());
    let rows = vec![
        ("model".to_string(), model, String::new()),
        ("current".into(), significant(t.current, DIGITS), "A".into()),
        (
            "stroke".into(),
            format!(
                "{} at {}",
                significant(t.amplitude, DIGITS),
                significant(t.frequency, DIGITS)
            ),
            "m at Hz".into(),
        ),
        (
            "force range".into(),
            format!(
                "{} .. {}",
                significant(fmin, DIGITS),
                significant(fmax, DIGITS)
            ),
            "N (last cycle)".into(),
        ),
        (
            "energy per cycle".into(),
            significant(work, DIGITS),
            "J (absorbed)".into(),
        ),
        (
            "equivalent damping".into(),
            significant(c_eq, DIGITS),
            "N s/m (same energy per cycle)".into(),
        ),
    ];
    format_table("stroke test (write the loop with --out loop.csv)", &rows)
}
