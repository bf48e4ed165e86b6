//! The paper's rheological model (Fig. 4, eq. 2-12): a series spring `c_s` and a nonlinear damper
//! in series, in parallel with a spring `c_p` and a preload `F0`:
//! `F = F0 + c_p x + F_s`, `F_s' = c_s (x' - Phi(F_s))`, where `Phi` is the inverse of the inner
//! Bingham characteristic (zero inside the yield band).

use super::bingham::Bingham;
use crate::sim::scenario::DamperConfig;

/// The Maxwell-type model around an MR (Bingham) inner damper.
#[derive(Clone, Debug, PartialEq)]
pub struct Maxwell {
    /// The inner damper.
    pub inner: Bingham,
    /// Series stiffness `c_s` [N/m].
    pub series_stiffness: f64,
    /// Parallel stiffness `c_p` [N/m].
    pub parallel_stiffness: f64,
    /// Preload `F0` [N].
    pub preload: f64,
}

impl Maxwell {
    /// From a scenario damper table.
    pub fn from_config(d: &DamperConfig) -> Maxwell {
        Maxwell {
            inner: Bingham::from_config(d),
            series_stiffness: d.series_stiffness,
            parallel_stiffness: d.parallel_stiffness,
            preload: d.preload,
        }
    }

    /// Total force [N] and `F_s'` [N/s] at stroke `x` [m], rod speed `v` [m/s], series force
    /// `f_s` [N], coil current `i` [A], viscosity `eta` [Pa s].
    pub fn rates(&self, x: f64, v: f64, f_s: f64, i: f64, eta: f64) -> (f64, f64) {
        let force = self.preload + self.parallel_stiffness * x + f_s;
        let dfs = self.series_stiffness * (v - self.inner.inverse(f_s, i, eta));
        (force, dfs)
    }
}
