//! The paper's rheological model (Fig. 4, eq. 2-12): a series spring `c_s` and a nonlinear damper
//! in series, in parallel with a spring `c_p` and a preload `F0`:
//! `F = F0 + c_p x + F_s`, `F_s' = c_s (x' - Phi(F_s))`, where `Phi` is the inverse of the inner
//! Bingham characteristic (zero inside the yield band).

use super::bingham::Bingham;
use serde::{Deserialize, Serialize};

/// The Maxwell-type model around an MR (Bingham) inner damper: the `[damperN]` keys of
/// `model = "maxwell"` are the inner damper's (those of `"bingham"`) and the three below.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(default)]
pub struct Maxwell {
    /// The inner damper.
    #[serde(flatten)]
    pub inner: Bingham,
    /// Series spring `c_s` [N/m].
    pub series_stiffness: f64,
    /// Parallel spring `c_p` [N/m].
    pub parallel_stiffness: f64,
    /// Preload `F0` (gas spring) [N].
    pub preload: f64,
}

impl Default for Maxwell {
    fn default() -> Self {
        Maxwell {
            inner: Bingham::default(),
            series_stiffness: 2.0e5,
            parallel_stiffness: 0.0,
            preload: 0.0,
        }
    }
}

impl Maxwell {
    /// Total force [N] and `F_s'` [N/s] at stroke `x` [m], rod speed `v` [m/s], series force
    /// `f_s` [N], coil current `i` [A], viscosity `eta` [Pa s].
    pub fn rates(&self, x: f64, v: f64, f_s: f64, i: f64, eta: f64) -> (f64, f64) {
        let force = self.preload + self.parallel_stiffness * x + f_s;
        let dfs = self.series_stiffness * (v - self.inner.inverse(f_s, i, eta));
        (force, dfs)
    }
}
