//! Which scenario keys a sweep offers, with a starting range, and the checked axis of a chosen
//! key (the app's sweep view reads these; the command line takes any key).
//!
//! A key makes sense to sweep when it is a real number of the registry that acts on the model
//! the scenario runs: no whole numbers (seeds, counts), no numerical settings (`sim.*`: step,
//! output rate, duration, settling band), no keys of a damper model the table does not select,
//! no road keys of another profile, no arm or chassis keys for the two-mass oscillator and no
//! two-mass oscillator keys for the robot.

use super::Axis;
use crate::error::{SimError, SimResult};
use crate::run::summary_metrics::METRICS;
use crate::scenario::registry::key::*;
use crate::scenario::registry::{self, Bound, Kind, Param};
use crate::scenario::{ProfileKind, Scenario};

/// The most values along one axis of a sweep chosen in the app.
pub const MAX_AXIS_POINTS: usize = 100;

/// A key that can be swept, with the range a sweep starts from.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepKey {
    /// The dotted key (`terrain.height`).
    pub key: String,
    /// Its SI unit (`""` for dimensionless).
    pub unit: &'static str,
    /// The key's value in the scenario [unit].
    pub value: f64,
    /// Suggested start of the range [unit]: the slider's range, or half the value.
    pub lo: f64,
    /// Suggested end of the range [unit]: the slider's range, or twice the value.
    pub hi: f64,
    /// The valid range in words (`0 <= value <= 0.3 m`).
    pub range: String,
    /// One-line meaning.
    pub doc: &'static str,
}

/// Road keys that each profile reads (the others do nothing for it).
fn road_keys(p: ProfileKind) -> &'static [&'static str] {
    match p {
        ProfileKind::Flat | ProfileKind::File => &[],
        ProfileKind::Step => &[TERRAIN_HEIGHT, TERRAIN_LENGTH, TERRAIN_START],
        ProfileKind::Steps => &[
            TERRAIN_HEIGHT,
            TERRAIN_LENGTH,
            TERRAIN_START,
            TERRAIN_SPACING,
        ],
        ProfileKind::Sine => &[TERRAIN_AMPLITUDE, TERRAIN_WAVELENGTH, TERRAIN_START],
        ProfileKind::Iso8608 => &[TERRAIN_START],
    }
}

/// Whether `p` acts on the model that `s` runs (see the module's doc).
fn acts_on(p: &Param, s: &Scenario) -> bool {
    if !matches!(p.info.kind, Kind::Number) || !p.is_numeric() || p.get(s).is_none() {
        return false;
    }
    let group = p.group;
    if group.is_empty() || group == "sim" {
        return false;
    }
    if group == "terrain" {
        return road_keys(s.terrain.profile).contains(&p.key.as_str());
    }
    s.model.reads_table(group)
}

/// The keys a sweep of `s` offers, in the order of a scenario file.
pub fn sweep_keys(s: &Scenario) -> Vec<SweepKey> {
    registry::all()
        .iter()
        .filter(|p| acts_on(p, s))
        .filter_map(|p| {
            let value = p.get(s)?;
            let (lo, hi) = match p.info.ui {
                Some(u) if u.hi > u.lo => (u.lo, u.hi),
                _ if value != 0.0 => (0.5 * value, 2.0 * value),
                _ => (0.0, 1.0),
            };
            let (lo, hi) = (inside(p, lo.min(hi)), inside(p, lo.max(hi)));
            Some(SweepKey {
                key: p.key.clone(),
                unit: p.info.unit,
                value,
                lo,
                hi,
                range: p.range_text(),
                doc: p.info.doc,
            })
        })
        .collect()
}

/// `v` moved inside the key's valid range (a hair inside an open bound).
fn inside(p: &Param, v: f64) -> f64 {
    let nudge = |b: f64, up: bool| {
        let d = (b.abs() * 1e-6).max(1e-9);
        if up {
            b + d
        } else {
            b - d
        }
    };
    let v = match p.info.min {
        Bound::Closed(lo) if v < lo => lo,
        Bound::Open(lo) if v <= lo => nudge(lo, true),
        _ => v,
    };
    match p.info.max {
        Bound::Closed(hi) if v > hi => hi,
        Bound::Open(hi) if v >= hi => nudge(hi, false),
        _ => v,
    }
}

/// The summary metrics a sweep of `s` offers (name, unit): those its runs define (the body
/// acceleration is the two-mass oscillator's, `F_zef` needs a simulated chassis).
pub fn sweep_metrics(s: &Scenario) -> Vec<(&'static str, &'static str)> {
    let body = s.model.reports_body_acceleration();
    let measured = s.model.has_chassis() && s.chassis.motion.is_some();
    METRICS
        .iter()
        .filter(|m| m.defined_for(body, measured))
        .map(|m| (m.name, m.unit))
        .collect()
}

/// The axis of `key` from `start` to `stop` in `n` values, checked before any point runs: the key
/// must be one [`sweep_keys`] offers for `s`, both ends inside its valid range and `n` from 1 to
/// [`MAX_AXIS_POINTS`]. The error names the key, the value and what is allowed.
pub fn axis(s: &Scenario, key: &str, start: f64, stop: f64, n: usize) -> SimResult<Axis> {
    let Some(p) = registry::find(key) else {
        return Err(SimError::invalid(
            "sweep key",
            key,
            "a scenario key (see mrarm keys)",
        ));
    };
    if !acts_on(p, s) {
        return Err(SimError::invalid(
            "sweep key",
            key,
            "a real-valued key that acts on the model this scenario runs",
        ));
    }
    if !(1..=MAX_AXIS_POINTS).contains(&n) {
        return Err(SimError::invalid(
            &format!("number of values of {key}"),
            n,
            format!("1 to {MAX_AXIS_POINTS}"),
        ));
    }
    p.check(start)?;
    p.check(stop)?;
    Axis::new(key, start, stop, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default() -> Scenario {
        Scenario::from_toml_str(crate::presets::find("default").unwrap().text, "default").unwrap()
    }

    #[test]
    fn default_robot_offers_the_bump_the_currents_and_the_arm_but_no_numerics() {
        let keys: Vec<String> = sweep_keys(&default()).into_iter().map(|k| k.key).collect();
        for k in [TERRAIN_HEIGHT, CONTROL_CURRENT1, ARM_C1, CHASSIS_SPEED] {
            assert!(keys.contains(&k.to_string()), "{k} in {keys:?}");
        }
        for k in [
            SIM_DT,
            SIM_DURATION,
            TERRAIN_SEED,
            TERRAIN_AMPLITUDE,
            QUARTER_CAR_STIFFNESS,
            TERRAIN_COUNT,
        ] {
            assert!(!keys.contains(&k.to_string()), "{k} not offered");
        }
    }

    #[test]
    fn suggested_ranges_lie_inside_the_valid_ranges() {
        let s = default();
        for k in sweep_keys(&s) {
            let p = registry::find(&k.key).unwrap();
            assert!(k.lo < k.hi, "{}: {} < {}", k.key, k.lo, k.hi);
            p.check(k.lo).unwrap_or_else(|e| panic!("{}: {e}", k.key));
            p.check(k.hi).unwrap_or_else(|e| panic!("{}: {e}", k.key));
            assert!(axis(&s, &k.key, k.lo, k.hi, 5).is_ok(), "{}", k.key);
        }
    }

    #[test]
    fn metrics_offered_are_those_the_runs_define() {
        let names =
            |s: &Scenario| -> Vec<&str> { sweep_metrics(s).into_iter().map(|m| m.0).collect() };
        let robot = names(&default());
        use crate::run::summary_metrics::{F_ZEF, RMS_BODY_ACC, RMS_D_C};
        assert!(robot.contains(&RMS_D_C) && robot.contains(&F_ZEF));
        assert!(!robot.contains(&RMS_BODY_ACC));
        let q = Scenario::from_toml_str(crate::presets::find("quarter-car").unwrap().text, "q")
            .unwrap();
        assert!(names(&q).contains(&RMS_BODY_ACC));
        let m = Scenario::from_toml_str(crate::presets::find("measured-motion").unwrap().text, "m")
            .unwrap();
        assert!(!names(&m).contains(&F_ZEF));
    }

    #[test]
    fn quarter_car_offers_its_own_keys_and_not_the_arms() {
        let q = Scenario::from_toml_str(crate::presets::find("quarter-car").unwrap().text, "q")
            .unwrap();
        let keys: Vec<String> = sweep_keys(&q).into_iter().map(|k| k.key).collect();
        assert!(
            keys.contains(&QUARTER_CAR_STIFFNESS.to_string()),
            "{keys:?}"
        );
        assert!(!keys.iter().any(|k| k.starts_with("arm.")), "{keys:?}");
    }

    #[test]
    fn an_axis_out_of_range_names_the_key_and_the_value() {
        let s = default();
        let e = axis(&s, TERRAIN_HEIGHT, -0.01, 0.05, 5)
            .unwrap_err()
            .to_string();
        assert!(e.contains(TERRAIN_HEIGHT) && e.contains("-0.01"), "{e}");
        let e = axis(&s, SIM_DT, 1e-4, 1e-3, 5).unwrap_err().to_string();
        assert!(e.contains(SIM_DT), "{e}");
        let e = axis(&s, "nonsense", 0.0, 1.0, 5).unwrap_err().to_string();
        assert!(e.contains("nonsense"), "{e}");
        let e = axis(&s, ARM_C1, 1000.0, 2000.0, 0).unwrap_err().to_string();
        assert!(e.contains(ARM_C1) && e.contains('0'), "{e}");
        let a = axis(&s, CONTROL_CURRENT1, 0.0, 2.0, 5).unwrap();
        assert_eq!(a.values, vec![0.0, 0.5, 1.0, 1.5, 2.0]);
    }
}
