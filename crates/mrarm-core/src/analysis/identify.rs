//! Identification of a recorded oscillation (docs/model.md §10, the paper's "dynamic
//! characteristics according to the results of the oscillation analysis"): the dominant
//! frequency by FFT peak; frequency and damping ratio by a nonlinear least-squares fit of one
//! damped mode with an offset to the record ([`crate::analysis::decay_fit`], the primary estimate,
//! with covariance-based standard deviations), and as secondary estimates by logarithmic
//! decrement and by an exponential fit to the peaks (both biased once the decay runs into the
//! noise floor, which is why the full fit is primary).

use crate::analysis::decay_fit::{fit_decay, DecayFit};
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use rustfft::{num_complex::Complex, FftPlanner};
use serde::Serialize;

/// Fraction of the variance below which, with correlated residuals, a record is not taken for one
/// damped mode [-].
pub const MIN_EXPLAINED: f64 = 0.5;
/// Lag-1 residual correlation above which the fit reports that more than one mode (or a
/// non-exponential decay) is present [-].
pub const MAX_RESIDUAL_CORRELATION: f64 = 0.3;

/// What `identify` finds.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Identified {
    /// Damping ratio of the least-squares fit of one damped mode with offset [-] (primary).
    pub zeta: f64,
    /// Its standard deviation from the fit's covariance [-].
    pub zeta_sd: f64,
    /// Damped frequency of the fit [Hz].
    pub frequency_hz: f64,
    /// Its standard deviation [Hz].
    pub frequency_sd_hz: f64,
    /// Undamped natural frequency of the fit `sqrt(sigma^2 + w_d^2) / 2 pi` [Hz].
    pub natural_frequency_hz: f64,
    /// Its standard deviation [Hz].
    pub natural_frequency_sd_hz: f64,
    /// Initial amplitude of the fitted mode at the start of the fit window [signal unit].
    pub amplitude: f64,
    /// Fitted offset [signal unit].
    pub offset: f64,
    /// RMS of the fit's residuals [signal unit].
    pub residual_rms: f64,
    /// Lag-1 autocorrelation of the residuals [-]: about 0 when the residual is white noise; the
    /// standard deviations are widened by `(1 + r1) / (1 - r1)` when it is positive.
    pub residual_correlation: f64,
    /// Fraction of the window's variance the fitted mode explains [-].
    pub explained_variance: f64,
    /// Start of the fit window: the record's largest excursion [s].
    pub fit_from: f64,
    /// A note when the record holds more than the one mode fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub warning: Option<String>,
    /// Frequency of the FFT peak (Hann window, zero-padded, parabolic interpolation) [Hz].
    pub fft_frequency_hz: f64,
    /// Damped frequency from the mean period of the decay's peaks [Hz].
    pub damped_frequency_hz: f64,
    /// Its standard uncertainty [Hz].
    pub damped_frequency_sd_hz: f64,
    /// Damping ratio from the logarithmic decrement between the first and last peak used [-].
    pub zeta_log_decrement: f64,
    /// Damping ratio from a least-squares fit of ln(peak) against time, weighted by peak^2 [-].
    pub zeta_envelope: f64,
    /// Statistical standard uncertainty of `zeta_envelope` from the fit's residuals [-] (it does not
    /// include the bias that noise puts on the smallest peaks).
    pub zeta_envelope_sd: f64,
    /// Number of peaks used.
    pub peaks: usize,
}

/// The joint-A stiffness and resistance of an arm with its elbow locked that would give an
/// identified frequency and damping: `c1 = M11 w^2`, `b1 = 2 zeta M11 w` with `M11` the inertia
/// about A and `w = 2 pi f_n`.
#[derive(Clone, Copy, Debug, Serialize, PartialEq)]
pub struct JointEquivalent {
    /// Equivalent joint-A stiffness [N m/rad].
    #[serde(rename = "equivalent_c1_N_m_per_rad")]
    pub c1: f64,
    /// Equivalent joint-A resistance [N m s/rad].
    #[serde(rename = "equivalent_b1_N_m_s_per_rad")]
    pub b1: f64,
    /// Inertia of the arm about A with the elbow locked [kg m^2].
    #[serde(rename = "inertia_about_A_kg_m2")]
    pub inertia: f64,
}

/// The [`JointEquivalent`] of `arm` for an identified oscillation (envelope-fit damping).
pub fn joint_a_equivalent(arm: &crate::scenario::Arm, id: &Identified) -> JointEquivalent {
    let m11 = crate::parts::arm::ArmModel::from_config(arm, [0.0, 0.0]).mass_matrix(0.0)[0];
    let w = std::f64::consts::TAU * id.natural_frequency_hz;
    JointEquivalent {
        c1: m11 * w * w,
        b1: 2.0 * id.zeta_envelope * m11 * w,
        inertia: m11,
    }
}

/// Identifies the dominant oscillation of `x` sampled at times `t` (uniform spacing).
pub fn identify(t: &[f64], x: &[f64]) -> SimResult<Identified> {
    let dt = uniform_step(t, x)?;
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let y: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let fft_f = fft_peak(&y, dt);
    // the decay starts at the largest excursion
    let start = (0..n)
        .max_by(|&i, &j| y[i].abs().total_cmp(&y[j].abs()))
        .unwrap_or(0);
    let used = decay_peaks(t, &y, start, dt, fft_f)?;
    let periods = PeakPeriods::of(&used);
    let envelope = Envelope::of(&used, periods.wd);
    let (fit, warning) = fit_mode(t, x, start, envelope.sigma, fft_f)?;
    let (zeta, zeta_sd) = fit.zeta();
    let (f_fit, f_sd) = fit.damped_frequency();
    let (fn_fit, fn_sd) = fit.natural_frequency();
    Ok(Identified {
        zeta,
        zeta_sd,
        frequency_hz: f_fit,
        frequency_sd_hz: f_sd,
        natural_frequency_hz: fn_fit,
        natural_frequency_sd_hz: fn_sd,
        amplitude: fit.p[0].lhypot(fit.p[1]),
        offset: fit.p[2],
        residual_rms: fit.residual_rms,
        residual_correlation: fit.residual_correlation,
        explained_variance: fit.explained,
        fit_from: t[start],
        warning,
        fft_frequency_hz: fft_f,
        damped_frequency_hz: periods.fd,
        damped_frequency_sd_hz: periods.sd_tp / (periods.tp * periods.tp),
        zeta_log_decrement: periods.zeta_ld,
        zeta_envelope: envelope.zeta,
        zeta_envelope_sd: envelope.dzeta * envelope.sd_sigma,
        peaks: used.len(),
    })
}

/// The error of a record that cannot be identified, saying why.
fn signal_error(message: String) -> SimError {
    SimError::Data {
        file: "signal".into(),
        line: None,
        message,
    }
}

/// The sampling step [s] of a record of at least 16 samples `x` at the uniformly spaced,
/// increasing times `t` [s].
fn uniform_step(t: &[f64], x: &[f64]) -> SimResult<f64> {
    let n = x.len();
    if n < 16 || t.len() != n {
        return Err(signal_error(format!("need at least 16 samples, found {n}")));
    }
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    if dt.is_nan()
        || dt <= 0.0
        || t.windows(2)
            .any(|w| ((w[1] - w[0]) - dt).abs() > 1e-6 * dt.max(1e-12) + 1e-9)
    {
        return Err(signal_error(
            "the time column must be uniformly spaced and increasing".into(),
        ));
    }
    Ok(dt)
}

/// The frequency [Hz] of the FFT peak of the record `y` without its mean, sampled every `dt`
/// [s]: Hann window, zero-padded to at least four times its length, parabolic interpolation of
/// the log magnitude.
fn fft_peak(y: &[f64], dt: f64) -> f64 {
    let n = y.len();
    let m = (4 * n).next_power_of_two();
    let mut buf: Vec<Complex<f64>> = (0..m)
        .map(|i| {
            if i < n {
                let w = 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / (n - 1) as f64).lcos();
                Complex::new(y[i] * w, 0.0)
            } else {
                Complex::new(0.0, 0.0)
            }
        })
        .collect();
    FftPlanner::new().plan_fft_forward(m).process(&mut buf);
    let mag: Vec<f64> = buf[..m / 2].iter().map(|c| c.norm()).collect();
    let k = (1..m / 2 - 1)
        .max_by(|&a, &b| mag[a].total_cmp(&mag[b]))
        .unwrap_or(1);
    let (a, b, c) = (
        mag[k - 1].max(1e-300).lln(),
        mag[k].max(1e-300).lln(),
        mag[k + 1].max(1e-300).lln(),
    );
    let denom = a - 2.0 * b + c;
    let offset = if denom.abs() > 0.0 {
        0.5 * (a - c) / denom
    } else {
        0.0
    };
    (k as f64 + offset) / (m as f64 * dt)
}

/// The peaks `(time [s], height)` of the decay of `y` (the record at times `t` [s], without
/// its mean, sampled every `dt` [s]) after its largest excursion at sample `start`, down to
/// 5 % of the first, for the dominant frequency `fft_f` [Hz]; at least three.
fn decay_peaks(
    t: &[f64],
    y: &[f64],
    start: usize,
    dt: f64,
    fft_f: f64,
) -> SimResult<Vec<(f64, f64)>> {
    let n = y.len();
    // a peak is the largest sample within a quarter period either side (robust to noise)
    let half = ((0.25 / (fft_f * dt)).round() as usize).max(1);
    let mut peaks: Vec<(f64, f64)> = vec![];
    for i in start.max(1)..n - 1 {
        let (lo, hi) = (i.saturating_sub(half), (i + half).min(n - 1));
        if y[i] > 0.0 && y[lo..=hi].iter().all(|&v| v <= y[i]) && y[i] > y[i + 1] {
            let (p, q, r) = (y[i - 1], y[i], y[i + 1]);
            let d = p - 2.0 * q + r;
            let s = if d != 0.0 {
                (0.5 * (p - r) / d).clamp(-0.5, 0.5)
            } else {
                0.0
            };
            peaks.push((t[i] + s * dt, q - 0.25 * (p - r) * s));
        }
    }
    let first = peaks.first().map_or(0.0, |p| p.1);
    let used: Vec<(f64, f64)> = peaks
        .into_iter()
        .take_while(|p| p.1 > 0.05 * first)
        .collect();
    if used.len() < 3 {
        return Err(signal_error(format!(
            "found {} usable peaks of a decay; need at least 3",
            used.len()
        )));
    }
    Ok(used)
}

/// The decay's mean period and logarithmic decrement, from its peaks.
struct PeakPeriods {
    /// Mean period between the peaks [s].
    tp: f64,
    /// Its standard uncertainty [s].
    sd_tp: f64,
    /// Damped frequency [Hz].
    fd: f64,
    /// Damped angular frequency [rad/s].
    wd: f64,
    /// Damping ratio from the logarithmic decrement between the first and last peak [-].
    zeta_ld: f64,
}

impl PeakPeriods {
    /// The periods and the decrement of the peaks `used` (`(time [s], height)`, at least three).
    fn of(used: &[(f64, f64)]) -> PeakPeriods {
        let np = used.len();
        let periods: Vec<f64> = used.windows(2).map(|w| w[1].0 - w[0].0).collect();
        let tp = periods.iter().sum::<f64>() / periods.len() as f64;
        let sd_tp = if periods.len() > 1 {
            (periods.iter().map(|p| (p - tp).powi(2)).sum::<f64>() / (periods.len() - 1) as f64)
                .sqrt()
                / (periods.len() as f64).sqrt()
        } else {
            0.0
        };
        let fd = 1.0 / tp;
        let wd = std::f64::consts::TAU * fd;
        let delta = (used[0].1 / used[np - 1].1).lln() / (np - 1) as f64;
        let zeta_ld = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
        PeakPeriods {
            tp,
            sd_tp,
            fd,
            wd,
            zeta_ld,
        }
    }
}

/// The decay rate of the peaks' envelope and the damping ratio it gives.
struct Envelope {
    /// Decay rate sigma [1/s].
    sigma: f64,
    /// Its standard uncertainty from the fit's residuals [1/s].
    sd_sigma: f64,
    /// Damping ratio `sigma / sqrt(sigma^2 + w_d^2)` [-].
    zeta: f64,
    /// The damping ratio's derivative by sigma [s].
    dzeta: f64,
}

impl Envelope {
    /// A least-squares fit of `ln a = c0 - sigma t` to the peaks `used` (`(time [s], height
    /// a)`), weighted by `a^2` (the noise of `ln a` grows as `1/a`), at the damped angular
    /// frequency `wd` [rad/s].
    fn of(used: &[(f64, f64)], wd: f64) -> Envelope {
        let np = used.len();
        let wsum: f64 = used.iter().map(|p| p.1 * p.1).sum();
        let tm = used.iter().map(|p| p.1 * p.1 * p.0).sum::<f64>() / wsum;
        let lm = used.iter().map(|p| p.1 * p.1 * p.1.lln()).sum::<f64>() / wsum;
        let sxx: f64 = used.iter().map(|p| p.1 * p.1 * (p.0 - tm).powi(2)).sum();
        let sxy: f64 = used
            .iter()
            .map(|p| p.1 * p.1 * (p.0 - tm) * (p.1.lln() - lm))
            .sum();
        let sigma = -sxy / sxx;
        let resid: f64 = used
            .iter()
            .map(|p| p.1 * p.1 * (p.1.lln() - lm + sigma * (p.0 - tm)).powi(2))
            .sum();
        let sd_sigma = if np > 2 {
            (resid / (np - 2) as f64 / sxx).sqrt()
        } else {
            0.0
        };
        Envelope {
            sigma,
            sd_sigma,
            zeta: sigma / (sigma * sigma + wd * wd).sqrt(),
            dzeta: wd * wd / (sigma * sigma + wd * wd).lpowf(1.5),
        }
    }
}

/// The primary estimate: one damped mode with offset, fitted to every sample of the record `x`
/// at times `t` [s] from sample `start` on, started from the FFT peak `fft_f` [Hz] (robust to
/// noise peaks) and the envelope's decay rate `sigma` [1/s]; with a warning where the residual
/// is correlated, and an error where the mode also explains too little of the record.
fn fit_mode(
    t: &[f64],
    x: &[f64],
    start: usize,
    sigma: f64,
    fft_f: f64,
) -> SimResult<(DecayFit, Option<String>)> {
    let tau: Vec<f64> = t[start..].iter().map(|v| v - t[start]).collect();
    let w0 = std::f64::consts::TAU * fft_f;
    let fit = fit_decay(&tau, &x[start..], sigma.max(0.0), w0).ok_or_else(|| {
        signal_error("the least-squares fit of a damped mode did not converge".into())
    })?;
    let correlated = fit.residual_correlation > MAX_RESIDUAL_CORRELATION;
    if correlated && fit.explained < MIN_EXPLAINED {
        let (f_fit, _) = fit.damped_frequency();
        return Err(signal_error(format!(
            "the record is not one damped mode: the best single-mode fit ({f_fit:.3} Hz) explains only {:.0} % \
             of its variance and leaves a correlated residual (lag-1 correlation {:.2}); filter the record \
             around one mode first",
            100.0 * fit.explained,
            fit.residual_correlation
        )));
    }
    let warning = correlated.then(|| {
        format!(
            "the residual is correlated (lag-1 correlation {:.2}): the record holds more than the fitted \
             mode ({:.0} % of the variance explained); the standard deviations are widened for it",
            fit.residual_correlation,
            100.0 * fit.explained
        )
    });
    Ok((fit, warning))
}
