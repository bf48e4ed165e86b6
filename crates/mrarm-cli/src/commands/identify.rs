//! `mrarm identify`: dominant frequency and damping ratio of a recorded oscillation.

use crate::files::load_scenario;
use crate::table::{format_table, DIGITS};
use clap::Args;
use mrarm_core::analysis::identify::{identify, joint_a_equivalent, JointEquivalent};
use mrarm_core::error::{SimError, SimResult};
use mrarm_core::numerics::format::significant;
use mrarm_core::numerics::table_csv::parse_numeric_csv;

/// Arguments of `mrarm identify`.
#[derive(Args, Debug)]
pub struct IdentifyArgs {
    /// CSV file with a `t` column (uniform sampling), e.g. the output of `mrarm simulate --out`.
    pub signal: String,
    /// The column to analyse (e.g. dC_z, q1).
    #[arg(long)]
    pub column: String,
    /// Only samples at or after this time [s] (e.g. after the bump).
    #[arg(allow_negative_numbers = true, long, default_value_t = f64::NEG_INFINITY)]
    pub from: f64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Also give the joint-A stiffness and resistance of this scenario's arm (elbow locked) that
    /// would produce the identified frequency and damping.
    #[arg(long)]
    pub scenario: Option<String>,
}

/// Runs the identification.
pub fn run(a: &IdentifyArgs) -> SimResult<()> {
    let text = std::fs::read_to_string(&a.signal).map_err(|e| SimError::Data {
        file: a.signal.clone(),
        line: None,
        message: format!("cannot read: {e}"),
    })?;
    let table = parse_numeric_csv(&text, &a.signal)?;
    let t = table.increasing(&a.signal, "t")?;
    let x = table.column(&a.signal, &a.column)?;
    let (t, x): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(x)
        .filter(|(t, _)| **t >= a.from)
        .map(|(t, x)| (*t, *x))
        .unzip();
    let id = identify(&t, &x).map_err(|e| match e {
        SimError::Data { message, .. } => SimError::Data {
            file: a.signal.clone(),
            line: None,
            message: format!("column `{}`: {message}", a.column),
        },
        e => e,
    })?;
    let equivalent = match &a.scenario {
        Some(s) => Some(joint_a_equivalent(&load_scenario(s, &[])?.0.arm, &id)),
        None => None,
    };
    if a.json {
        let mut v = serde_json::to_value(&id).unwrap_or_default();
        if let (Some(e), Some(obj)) = (equivalent, v.as_object_mut()) {
            if let Ok(serde_json::Value::Object(extra)) = serde_json::to_value(e) {
                obj.extend(extra);
            }
        }
        println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
        return Ok(());
    }
    let mut rows = vec![
        (
            "zeta, least-squares fit".to_string(),
            format!(
                "{} +- {}",
                significant(id.zeta, DIGITS),
                significant(id.zeta_sd, DIGITS)
            ),
            "one damped mode + offset (Levenberg-Marquardt), 1 sd".to_string(),
        ),
        (
            "damped frequency, fit".into(),
            format!(
                "{} +- {}",
                significant(id.frequency_hz, DIGITS),
                significant(id.frequency_sd_hz, DIGITS)
            ),
            "Hz".into(),
        ),
        (
            "natural frequency, fit".into(),
            format!(
                "{} +- {}",
                significant(id.natural_frequency_hz, DIGITS),
                significant(id.natural_frequency_sd_hz, DIGITS)
            ),
            "Hz".into(),
        ),
        (
            "residual rms".into(),
            significant(id.residual_rms, DIGITS),
            format!(
                "{}; lag-1 correlation {}, {} % of the variance explained, fit from t = {} s",
                a.column,
                significant(id.residual_correlation, DIGITS),
                significant(100.0 * id.explained_variance, DIGITS),
                significant(id.fit_from, DIGITS)
            ),
        ),
        (
            "FFT peak".to_string(),
            significant(id.fft_frequency_hz, DIGITS),
            "Hz (secondary)".to_string(),
        ),
        (
            "damped frequency, peaks".into(),
            format!(
                "{} +- {}",
                significant(id.damped_frequency_hz, DIGITS),
                significant(id.damped_frequency_sd_hz, DIGITS)
            ),
            "Hz (mean peak period, secondary)".into(),
        ),
        (
            "zeta, log decrement".into(),
            significant(id.zeta_log_decrement, DIGITS),
            format!("over {} peaks (secondary)", id.peaks),
        ),
        (
            "zeta, envelope fit".into(),
            format!(
                "{} +- {}",
                significant(id.zeta_envelope, DIGITS),
                significant(id.zeta_envelope_sd, DIGITS)
            ),
            "peaks only (secondary)".into(),
        ),
    ];
    if let Some(JointEquivalent {
        c1: c,
        b1: b,
        inertia: m,
    }) = equivalent
    {
        rows.push((
            "equivalent c1".into(),
            significant(c, DIGITS),
            format!(
                "N m/rad (elbow locked, M11 = {} kg m^2)",
                significant(m, DIGITS)
            ),
        ));
        rows.push((
            "equivalent b1".into(),
            significant(b, DIGITS),
            "N m s/rad".into(),
        ));
    }
    print!(
        "{}",
        format_table(&format!("{} in {}", a.column, a.signal), &rows)
    );
    if let Some(w) = &id.warning {
        eprintln!("warning: {w}");
    }
    Ok(())
}
