//! Nonlinear least-squares fit of one damped mode with an offset to a recorded decay
//! (Levenberg-Marquardt, Marquardt's diagonal scaling; Nocedal & Wright, "Numerical
//! Optimization", 2nd ed., section 10.3).
//!
//! Model, with `tau = t - t_0`: `x(t) = exp(-sigma tau) (a cos(w tau) + b sin(w tau)) + c`.
//! The amplitude and phase enter through `a`, `b` (linear), so only `sigma` and `w` need a good
//! start; they come from the peak-based estimates of [`crate::analysis::identify`]. The standard
//! deviations are those of the covariance `s^2 (J^T J)^-1` (`s^2 = RSS / (n - 5)`), widened by
//! `(1 + r1) / (1 - r1)` when the residuals' lag-1 correlation `r1` is positive, the usual
//! effective-sample-size correction for correlated errors (a second mode, coloured noise).

use crate::numerics::math::Libm;
use nalgebra::{Matrix5, Vector5};

/// Result of [`fit_decay`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecayFit {
    /// Parameters `[a, b, c, sigma, w]` (`a`, `b`, `c` in the signal's unit, `sigma` [1/s],
    /// `w` [rad/s]).
    pub p: [f64; 5],
    /// Their covariance (after the correlation correction).
    pub cov: [[f64; 5]; 5],
    /// RMS of the residuals [signal unit].
    pub residual_rms: f64,
    /// Lag-1 autocorrelation of the residuals [-] (about 0 for white noise).
    pub residual_correlation: f64,
    /// Fraction of the record's variance (about its mean) that the fitted mode explains [-].
    pub explained: f64,
    /// Iterations taken.
    pub iterations: usize,
}

impl DecayFit {
    /// Damping ratio `sigma / sqrt(sigma^2 + w^2)` [-] and its standard deviation.
    pub fn zeta(&self) -> (f64, f64) {
        let (s, w) = (self.p[3], self.p[4]);
        let r2 = s * s + w * w;
        let g = [w * w / r2.lpowf(1.5), -s * w / r2.lpowf(1.5)];
        (s / r2.sqrt(), self.sd2(g))
    }

    /// Undamped natural frequency `sqrt(sigma^2 + w^2) / 2 pi` [Hz] and its standard deviation.
    pub fn natural_frequency(&self) -> (f64, f64) {
        let (s, w) = (self.p[3], self.p[4]);
        let r = (s * s + w * w).sqrt();
        let tau = std::f64::consts::TAU;
        (r / tau, self.sd2([s / r / tau, w / r / tau]))
    }

    /// Damped frequency `w / 2 pi` [Hz] and its standard deviation.
    pub fn damped_frequency(&self) -> (f64, f64) {
        let tau = std::f64::consts::TAU;
        (self.p[4] / tau, self.cov[4][4].max(0.0).sqrt() / tau)
    }

    /// Standard deviation of a function of `(sigma, w)` with gradient `g`.
    fn sd2(&self, g: [f64; 2]) -> f64 {
        let c = &self.cov;
        (g[0] * g[0] * c[3][3] + 2.0 * g[0] * g[1] * c[3][4] + g[1] * g[1] * c[4][4])
            .max(0.0)
            .sqrt()
    }
}

fn model_and_gradient(p: &Vector5<f64>, tau: f64) -> (f64, Vector5<f64>) {
    let (a, b, c, s, w) = (p[0], p[1], p[2], p[3], p[4]);
    let e = (-s * tau).lexp();
    let (sn, cs) = (w * tau).lsin_cos();
    let osc = a * cs + b * sn;
    (
        e * osc + c,
        Vector5::new(
            e * cs,
            e * sn,
            1.0,
            -tau * e * osc,
            tau * e * (b * cs - a * sn),
        ),
    )
}

fn normal_equations(t: &[f64], x: &[f64], p: &Vector5<f64>) -> (Matrix5<f64>, Vector5<f64>, f64) {
    let mut jtj = Matrix5::zeros();
    let mut jtr = Vector5::zeros();
    let mut rss = 0.0;
    for (&tau, &xi) in t.iter().zip(x) {
        let (m, g) = model_and_gradient(p, tau);
        let r = xi - m;
        jtj += g * g.transpose();
        jtr += g * r;
        rss += r * r;
    }
    (jtj, jtr, rss)
}

fn rss_of(t: &[f64], x: &[f64], p: &Vector5<f64>) -> f64 {
    t.iter()
        .zip(x)
        .map(|(&tau, &xi)| (xi - model_and_gradient(p, tau).0).powi(2))
        .sum()
}

/// Fits the damped mode to samples `x` at times `tau` (from the start of the fit window) from
/// the starting decay rate `sigma0` [1/s] and damped angular frequency `w0` [rad/s]; `None` when
/// the normal equations are singular or the fit does not converge.
pub fn fit_decay(tau: &[f64], x: &[f64], sigma0: f64, w0: f64) -> Option<DecayFit> {
    let n = x.len();
    if n < 10 || tau.len() != n {
        return None;
    }
    // linear start: a, b, c by least squares at the given sigma, w
    let mut p = Vector5::new(0.0, 0.0, 0.0, sigma0, w0);
    {
        let mut m3 = nalgebra::Matrix3::zeros();
        let mut r3 = nalgebra::Vector3::zeros();
        for (&t, &xi) in tau.iter().zip(x) {
            let e = (-sigma0 * t).lexp();
            let (sn, cs) = (w0 * t).lsin_cos();
            let g = nalgebra::Vector3::new(e * cs, e * sn, 1.0);
            m3 += g * g.transpose();
            r3 += g * xi;
        }
        let abc = m3.cholesky()?.solve(&r3);
        p[0] = abc[0];
        p[1] = abc[1];
        p[2] = abc[2];
    }
    let mut lambda = 1e-3;
    let (mut jtj, mut jtr, mut rss) = normal_equations(tau, x, &p);
    let mut iterations = 0;
    let mut converged = false;
    while iterations < 200 {
        iterations += 1;
        let mut a = jtj;
        for i in 0..5 {
            a[(i, i)] += lambda * jtj[(i, i)].max(1e-300);
        }
        let Some(ch) = a.cholesky() else {
            lambda *= 10.0;
            continue;
        };
        let step = ch.solve(&jtr);
        let trial = p + step;
        let trial_rss = if trial[3].is_finite() && trial[4] > 0.0 {
            rss_of(tau, x, &trial)
        } else {
            f64::INFINITY
        };
        if trial_rss <= rss {
            let small = (rss - trial_rss) <= 1e-14 * rss
                || (0..5).all(|i| step[i].abs() <= 1e-10 * (p[i].abs() + 1e-12));
            p = trial;
            (jtj, jtr, rss) = normal_equations(tau, x, &p);
            lambda = (lambda * 0.1).max(1e-12);
            if small {
                converged = true;
                break;
            }
        } else {
            lambda *= 10.0;
            if lambda > 1e12 {
                // no descent left: a minimum to the precision of the sums
                converged = true;
                break;
            }
        }
    }
    if !converged || p[4].is_nan() || p[4] <= 0.0 {
        return None;
    }
    let dof = (n - 5) as f64;
    let s2 = rss / dof;
    let inv = jtj.try_inverse()?;
    let resid: Vec<f64> = tau
        .iter()
        .zip(x)
        .map(|(&t, &xi)| xi - model_and_gradient(&p, t).0)
        .collect();
    let r0: f64 = resid.iter().map(|r| r * r).sum();
    let r1 = if r0 > 0.0 {
        resid.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / r0
    } else {
        0.0
    };
    let widen = if r1 > 0.0 {
        (1.0 + r1) / (1.0 - r1).max(1e-6)
    } else {
        1.0
    };
    let mean = x.iter().sum::<f64>() / n as f64;
    let tss: f64 = x.iter().map(|v| (v - mean).powi(2)).sum();
    let mut cov = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 {
            cov[i][j] = s2 * widen * inv[(i, j)];
        }
    }
    Some(DecayFit {
        p: [p[0], p[1], p[2], p[3], p[4]],
        cov,
        residual_rms: (rss / n as f64).sqrt(),
        residual_correlation: r1,
        explained: if tss > 0.0 { 1.0 - rss / tss } else { 0.0 },
        iterations,
    })
}
