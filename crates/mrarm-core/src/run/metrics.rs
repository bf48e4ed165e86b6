//! Metrics of a run (docs/model.md §9), accumulated over the output samples.

use crate::numerics::math::at_least;
use crate::plant::model::Model;
use crate::plant::Sample;
use crate::state::MAX_WHEELS;
use serde::{Deserialize, Serialize};

/// The summary of a run; JSON names as in docs/model.md §12.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Scenario name.
    pub name: String,
    /// RMS of `|dB|` [m].
    #[serde(rename = "rms_dB")]
    pub rms_d_b: f64,
    /// Peak of `|dB|` [m].
    #[serde(rename = "peak_dB")]
    pub peak_d_b: f64,
    /// RMS of `|dC|` [m].
    #[serde(rename = "rms_dC")]
    pub rms_d_c: f64,
    /// Peak of `|dC|` [m].
    #[serde(rename = "peak_dC")]
    pub peak_d_c: f64,
    /// RMS of `dC_z` [m].
    #[serde(rename = "rms_dC_z")]
    pub rms_d_c_z: f64,
    /// Peak of `|dC_z|` [m].
    #[serde(rename = "peak_dC_z")]
    pub peak_d_c_z: f64,
    /// Residual deviation: mean of `|dC|` over the last second of the run (the whole run if it is
    /// shorter) [m]: what a damper that holds leaves behind after the bump.
    #[serde(rename = "residual_dC", default)]
    pub residual_d_c: f64,
    /// Last time `|dC|` is outside the settling band [s] (0 if it never leaves it).
    #[serde(rename = "settling_time_C")]
    pub settling_time_c: f64,
    /// Effective load fluctuation of the whole track, paper eq. 1 [N]; `null` with prescribed motion.
    #[serde(rename = "F_zef")]
    pub f_zef: Option<f64>,
    /// Static (reference) total track load [N].
    #[serde(rename = "F_z_ref")]
    pub f_z_ref: f64,
    /// `F_zef` of each station [N]; empty with prescribed motion.
    #[serde(rename = "F_zef_stations")]
    pub f_zef_stations: Vec<f64>,
    /// Peak of `|R1|` [N].
    #[serde(rename = "peak_R1")]
    pub peak_r1: f64,
    /// Peak of `|R2|` [N].
    #[serde(rename = "peak_R2")]
    pub peak_r2: f64,
    /// RMS of `R1` [N].
    #[serde(rename = "rms_R1")]
    pub rms_r1: f64,
    /// RMS of `R2` [N].
    #[serde(rename = "rms_R2")]
    pub rms_r2: f64,
    /// Energy absorbed by damper 1 over the run [J].
    pub energy_1: f64,
    /// Energy absorbed by damper 2 over the run [J].
    pub energy_2: f64,
    /// Mean electrical power of both coils [W].
    pub coil_power: f64,
    /// Damper temperatures at the end [degC].
    pub temperature_end: [f64; 2],
    /// Simulated time [s].
    pub duration: f64,
    /// Number of output samples.
    pub samples: usize,
    /// Largest integration step used [s].
    pub dt: f64,
    /// One-way coupling with a simulated chassis: the arm's share of the pitch inertia about O
    /// [-], the measure of the run's validity (absent otherwise; docs/model.md, "Coupling").
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub one_way_arm_inertia_share: Option<f64>,
    /// Warnings about the run's validity (empty when there are none).
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub warnings: Vec<String>,
    /// Quarter car: RMS acceleration of the sprung mass [m/s^2]; absent for the robot.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub rms_body_acc: Option<f64>,
}

/// Running sums behind a [`Summary`].
#[derive(Clone, Debug)]
pub struct Metrics {
    n: usize,
    quarter: bool,
    sum_acc2: f64,
    band: f64,
    f_ref: f64,
    f_ref_i: [f64; MAX_WHEELS],
    stations: usize,
    has_chassis: bool,
    coil_resistance: [f64; 2],
    s: Summary,
    sum_b2: f64,
    sum_c2: f64,
    sum_cz2: f64,
    sum_f2: f64,
    sum_fi2: [f64; MAX_WHEELS],
    sum_r2: [f64; 2],
    sum_power: f64,
    residual_from: f64,
    residual: (f64, usize),
}

impl Metrics {
    /// Empty accumulator for a model.
    pub fn new(model: &Model) -> Metrics {
        let loads = model.static_loads();
        let mut f_ref_i = [0.0; MAX_WHEELS];
        f_ref_i[..loads.len()].copy_from_slice(&loads);
        Metrics {
            n: 0,
            band: model.scenario.sim.settle_band,
            f_ref: loads.iter().sum(),
            f_ref_i,
            stations: loads.len(),
            quarter: model.plant.reports_body_acceleration(),
            has_chassis: model.motion.is_none(),
            coil_resistance: [
                if model.dampers[0].is_controllable() {
                    model.dampers[0].coil_resistance()
                } else {
                    0.0
                },
                if model.dampers[1].is_controllable() {
                    model.dampers[1].coil_resistance()
                } else {
                    0.0
                },
            ],
            s: {
                let v = crate::run::validity::validity(model);
                Summary {
                    name: model.scenario.name.clone(),
                    dt: model.dt,
                    one_way_arm_inertia_share: v.one_way_arm_inertia_share,
                    warnings: v.warnings,
                    ..Summary::default()
                }
            },
            sum_acc2: 0.0,
            sum_b2: 0.0,
            sum_c2: 0.0,
            sum_cz2: 0.0,
            sum_f2: 0.0,
            sum_fi2: [0.0; MAX_WHEELS],
            sum_r2: [0.0; 2],
            sum_power: 0.0,
            residual_from: model.scenario.sim.duration - 1.0 - 1e-9,
            residual: (0.0, 0),
        }
    }

    /// Adds one output sample.
    pub fn add(&mut self, x: &Sample) {
        self.n += 1;
        if x.t >= self.residual_from {
            self.residual.0 += x.d_c_abs();
            self.residual.1 += 1;
        }
        self.sum_acc2 += x.body_acc * x.body_acc;
        let s = &mut self.s;
        let (b, c) = (x.d_b_abs(), x.d_c_abs());
        self.sum_b2 += b * b;
        self.sum_c2 += c * c;
        self.sum_cz2 += x.d_c[1] * x.d_c[1];
        s.peak_d_b = at_least(b, s.peak_d_b);
        s.peak_d_c = at_least(c, s.peak_d_c);
        s.peak_d_c_z = at_least(x.d_c[1].abs(), s.peak_d_c_z);
        if c > self.band {
            s.settling_time_c = x.t;
        }
        let df = x.f_z - self.f_ref;
        self.sum_f2 += df * df;
        for i in 0..self.stations {
            let d = x.f_zi[i] - self.f_ref_i[i];
            self.sum_fi2[i] += d * d;
        }
        for k in 0..2 {
            self.sum_r2[k] += x.r[k] * x.r[k];
            self.sum_power += x.i[k] * x.i[k] * self.coil_resistance[k];
        }
        s.peak_r1 = at_least(x.r[0].abs(), s.peak_r1);
        s.peak_r2 = at_least(x.r[1].abs(), s.peak_r2);
        s.energy_1 = x.energy[0];
        s.energy_2 = x.energy[1];
        s.temperature_end = x.temperature;
        s.duration = x.t;
    }

    /// The summary so far.
    pub fn summary(&self) -> Summary {
        let n = self.n.max(1) as f64;
        let mut s = self.s.clone();
        s.samples = self.n;
        s.rms_d_b = (self.sum_b2 / n).sqrt();
        s.rms_d_c = (self.sum_c2 / n).sqrt();
        s.rms_d_c_z = (self.sum_cz2 / n).sqrt();
        s.f_z_ref = self.f_ref;
        s.f_zef = self.has_chassis.then(|| (self.sum_f2 / n).sqrt());
        s.f_zef_stations = if self.has_chassis {
            self.sum_fi2[..self.stations]
                .iter()
                .map(|v| (v / n).sqrt())
                .collect()
        } else {
            Vec::new()
        };
        s.rms_r1 = (self.sum_r2[0] / n).sqrt();
        s.rms_r2 = (self.sum_r2[1] / n).sqrt();
        s.coil_power = self.sum_power / n;
        s.rms_body_acc = self.quarter.then(|| (self.sum_acc2 / n).sqrt());
        s.residual_d_c = self.residual.0 / self.residual.1.max(1) as f64;
        s
    }
}
