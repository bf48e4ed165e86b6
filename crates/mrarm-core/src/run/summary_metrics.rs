//! The registry of the summary's metrics (docs/model.md §9 and §12): each one's JSON name, unit,
//! meaning, which runs define it and its value in a [`Summary`]. The sweep, the app's metrics
//! panel and sweep view, `mrarm outputs`, the Python package and docs/outputs.md read this
//! table; the [`Summary`]'s serde names are its JSON spelling, and a test below checks that the
//! two agree.

use crate::run::metrics::Summary;

/// The metrics' JSON names, for the front ends that name one (a default, a test hook).
/// The JSON name of the metric `rms_dB`.
pub const RMS_D_B: &str = "rms_dB";
/// The JSON name of the metric `peak_dB`.
pub const PEAK_D_B: &str = "peak_dB";
/// The JSON name of the metric `rms_dC`.
pub const RMS_D_C: &str = "rms_dC";
/// The JSON name of the metric `peak_dC`.
pub const PEAK_D_C: &str = "peak_dC";
/// The JSON name of the metric `rms_dC_z`.
pub const RMS_D_C_Z: &str = "rms_dC_z";
/// The JSON name of the metric `peak_dC_z`.
pub const PEAK_D_C_Z: &str = "peak_dC_z";
/// The JSON name of the metric `residual_dC`.
pub const RESIDUAL_D_C: &str = "residual_dC";
/// The JSON name of the metric `settling_time_C`.
pub const SETTLING_TIME_C: &str = "settling_time_C";
/// The JSON name of the metric `F_zef`.
pub const F_ZEF: &str = "F_zef";
/// The JSON name of the metric `F_z_ref`.
pub const F_Z_REF: &str = "F_z_ref";
/// The JSON name of the metric `peak_R1`.
pub const PEAK_R1: &str = "peak_R1";
/// The JSON name of the metric `peak_R2`.
pub const PEAK_R2: &str = "peak_R2";
/// The JSON name of the metric `rms_R1`.
pub const RMS_R1: &str = "rms_R1";
/// The JSON name of the metric `rms_R2`.
pub const RMS_R2: &str = "rms_R2";
/// The JSON name of the metric `energy_1`.
pub const ENERGY_1: &str = "energy_1";
/// The JSON name of the metric `energy_2`.
pub const ENERGY_2: &str = "energy_2";
/// The JSON name of the metric `coil_power`.
pub const COIL_POWER: &str = "coil_power";
/// The JSON name of the metric `rms_body_acc`.
pub const RMS_BODY_ACC: &str = "rms_body_acc";

/// Which runs define a metric.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defined {
    /// Every run.
    Always,
    /// Runs with a simulated chassis or oscillator (not with prescribed base motion).
    WithoutPrescribedMotion,
    /// The two-mass oscillator's runs.
    Oscillator,
}

/// One summary metric.
#[derive(Clone, Copy, Debug)]
pub struct Metric {
    /// The JSON name in the summary (`--metric`, sweep tables).
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// What it measures, for listings and tooltips.
    pub meaning: &'static str,
    /// Which runs define it.
    pub defined: Defined,
    /// Its value in a summary (`None` where the run does not define it).
    pub get: fn(&Summary) -> Option<f64>,
}

/// Every summary metric, in the summary's order.
pub const METRICS: &[Metric] = &[
    Metric {
        name: RMS_D_B,
        unit: "m",
        meaning: "RMS of |dB|, the elbow B's deviation from its nominal place in the hull frame",
        defined: Defined::Always,
        get: |s| Some(s.rms_d_b),
    },
    Metric {
        name: PEAK_D_B,
        unit: "m",
        meaning: "peak of |dB|",
        defined: Defined::Always,
        get: |s| Some(s.peak_d_b),
    },
    Metric {
        name: RMS_D_C,
        unit: "m",
        meaning: "RMS of |dC|, the gripper C's deviation from its nominal place in the hull frame: the positioning accuracy",
        defined: Defined::Always,
        get: |s| Some(s.rms_d_c),
    },
    Metric {
        name: PEAK_D_C,
        unit: "m",
        meaning: "peak of |dC|",
        defined: Defined::Always,
        get: |s| Some(s.peak_d_c),
    },
    Metric {
        name: RMS_D_C_Z,
        unit: "m",
        meaning: "RMS of dC_z, C's deviation normal to the hull",
        defined: Defined::Always,
        get: |s| Some(s.rms_d_c_z),
    },
    Metric {
        name: PEAK_D_C_Z,
        unit: "m",
        meaning: "peak of |dC_z|",
        defined: Defined::Always,
        get: |s| Some(s.peak_d_c_z),
    },
    Metric {
        name: RESIDUAL_D_C,
        unit: "m",
        meaning: "mean |dC| over the run's last second: what dampers that hold leave behind",
        defined: Defined::Always,
        get: |s| Some(s.residual_d_c),
    },
    Metric {
        name: SETTLING_TIME_C,
        unit: "s",
        meaning: "last time |dC| is outside the settling band (sim.settle_band); the run's duration if it never settles",
        defined: Defined::Always,
        get: |s| Some(s.settling_time_c),
    },
    Metric {
        name: F_ZEF,
        unit: "N",
        meaning: "effective fluctuation of the total track load, paper eq. 1",
        defined: Defined::WithoutPrescribedMotion,
        get: |s| s.f_zef,
    },
    Metric {
        name: F_Z_REF,
        unit: "N",
        meaning: "static (reference) total track load",
        defined: Defined::Always,
        get: |s| Some(s.f_z_ref),
    },
    Metric {
        name: PEAK_R1,
        unit: "N",
        meaning: "peak of |R1|, damper 1's force",
        defined: Defined::Always,
        get: |s| Some(s.peak_r1),
    },
    Metric {
        name: PEAK_R2,
        unit: "N",
        meaning: "peak of |R2|, damper 2's force",
        defined: Defined::Always,
        get: |s| Some(s.peak_r2),
    },
    Metric {
        name: RMS_R1,
        unit: "N",
        meaning: "RMS of R1",
        defined: Defined::Always,
        get: |s| Some(s.rms_r1),
    },
    Metric {
        name: RMS_R2,
        unit: "N",
        meaning: "RMS of R2",
        defined: Defined::Always,
        get: |s| Some(s.rms_r2),
    },
    Metric {
        name: ENERGY_1,
        unit: "J",
        meaning: "energy absorbed by damper 1 over the run",
        defined: Defined::Always,
        get: |s| Some(s.energy_1),
    },
    Metric {
        name: ENERGY_2,
        unit: "J",
        meaning: "energy absorbed by damper 2 over the run",
        defined: Defined::Always,
        get: |s| Some(s.energy_2),
    },
    Metric {
        name: COIL_POWER,
        unit: "W",
        meaning: "mean electrical power of both coils",
        defined: Defined::Always,
        get: |s| Some(s.coil_power),
    },
    Metric {
        name: RMS_BODY_ACC,
        unit: "m/s^2",
        meaning: "RMS acceleration of the two-mass oscillator's sprung mass",
        defined: Defined::Oscillator,
        get: |s| s.rms_body_acc,
    },
];

/// The metric named `name`.
pub fn find(name: &str) -> Option<&'static Metric> {
    METRICS.iter().find(|m| m.name == name)
}

impl Metric {
    /// Whether runs of a model with (`oscillator`) or without the two-mass oscillator, with or
    /// without prescribed base motion (`prescribed`), define this metric.
    pub fn defined_for(&self, oscillator: bool, prescribed: bool) -> bool {
        match self.defined {
            Defined::Always => true,
            Defined::WithoutPrescribedMotion => !prescribed,
            Defined::Oscillator => oscillator,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The summary's fields that are not metrics: what the run was, and per-station or per-damper
    /// lists.
    const NOT_METRICS: &[&str] = &[
        "name",
        "F_zef_stations",
        "temperature_end",
        "duration",
        "samples",
        "dt",
        "one_way_arm_inertia_share",
        "warnings",
    ];

    #[test]
    fn the_registry_and_the_summarys_json_name_the_same_numbers() {
        let mut s = Summary {
            rms_body_acc: Some(0.0),
            f_zef: Some(0.0),
            one_way_arm_inertia_share: Some(0.0),
            warnings: vec!["w".into()],
            ..Default::default()
        };
        // a distinct value in every field, so that an accessor reading the wrong one is seen
        let json = serde_json::to_value(&s).unwrap();
        let mut k = 1.0;
        let mut fill = |x: &mut f64| {
            *x = k;
            k += 1.0;
        };
        for f in [
            &mut s.rms_d_b,
            &mut s.peak_d_b,
            &mut s.rms_d_c,
            &mut s.peak_d_c,
            &mut s.rms_d_c_z,
            &mut s.peak_d_c_z,
            &mut s.residual_d_c,
            &mut s.settling_time_c,
            &mut s.f_z_ref,
            &mut s.peak_r1,
            &mut s.peak_r2,
            &mut s.rms_r1,
            &mut s.rms_r2,
            &mut s.energy_1,
            &mut s.energy_2,
            &mut s.coil_power,
        ] {
            fill(f);
        }
        s.f_zef = Some(100.0);
        s.rms_body_acc = Some(200.0);
        let filled = serde_json::to_value(&s).unwrap();
        for m in METRICS {
            assert_eq!(
                filled[m.name].as_f64(),
                (m.get)(&s),
                "{}: the accessor and the JSON differ",
                m.name
            );
        }
        for key in json.as_object().unwrap().keys() {
            assert!(
                NOT_METRICS.contains(&key.as_str()) || find(key).is_some(),
                "the summary's {key} is in no registry entry"
            );
        }
    }

    #[test]
    fn names_are_unique() {
        for (i, m) in METRICS.iter().enumerate() {
            assert!(
                METRICS[i + 1..].iter().all(|o| o.name != m.name),
                "{}",
                m.name
            );
        }
    }
}
