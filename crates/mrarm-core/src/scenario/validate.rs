//! Validation of a scenario: every numeric key against its bounds in the parameter registry,
//! then the few rules that join keys. Each failure names the key, the value and what is allowed.

use super::types::*;
use crate::damper::DamperKind;
use crate::error::{SimError, SimResult};
use crate::scenario::registry::{self, key, DAMPER_TABLES};
use crate::state::MAX_WHEELS;

use crate::budget::{MAX_SAMPLES, MAX_STEPS};

/// Validates a whole scenario. `Ok` means a model can be built from it.
pub fn validate(s: &Scenario) -> SimResult<()> {
    registry::check_bounds(s)?;
    run_length(s)?;
    step_below_wheel(s)?;
    steps_spacing(&s.terrain)?;
    named_choices(s)?;
    wheel_stations(&s.chassis)?;
    prescribed_motion(s)?;
    oscillator_keys(s)?;
    currents_within_limit(&s.control)?;
    pulse_within_period(&s.control)?;
    for (prefix, d) in DAMPER_TABLES
        .iter()
        .zip([&s.damper1, &s.damper2, &s.quarter_car.damper])
    {
        damper_rules(prefix, d)?;
    }
    Ok(())
}

/// Validates one damper table on its own; `p` is its table name (`damper1`, `damper`).
pub fn validate_damper(p: &str, d: &DamperConfig) -> SimResult<()> {
    let table = DAMPER_TABLES[0];
    let s = Scenario {
        damper1: d.clone(),
        ..Scenario::default()
    };
    for param in registry::all().iter().filter(|q| q.group == table) {
        if let Some(v) = param.get(&s) {
            param.check(v).map_err(|e| rename_table(e, table, p))?;
        }
    }
    damper_rules(p, d)
}

fn rename_table(e: SimError, from: &str, to: &str) -> SimError {
    match e {
        SimError::Invalid {
            key,
            value,
            allowed,
        } => SimError::Invalid {
            key: key.replacen(from, to, 1),
            value,
            allowed,
        },
        other => other,
    }
}

/// Work and memory bounds of one run.
fn run_length(s: &Scenario) -> SimResult<()> {
    if let Some(dt) = s.sim.dt {
        if s.sim.duration / dt > MAX_STEPS {
            return Err(SimError::invalid(
                key::SIM_DURATION,
                s.sim.duration,
                format!("at most {MAX_STEPS:e} steps of sim.dt = {dt} s"),
            ));
        }
    }
    if s.sim.duration * s.sim.output_rate > MAX_SAMPLES {
        return Err(SimError::invalid(
            key::SIM_OUTPUT_RATE,
            s.sim.output_rate,
            format!(
                "at most {MAX_SAMPLES:e} output samples in all (sim.duration = {} s)",
                s.sim.duration
            ),
        ));
    }
    Ok(())
}

/// A road wheel meets a step of at least 0.95 r as a wall.
fn step_below_wheel(s: &Scenario) -> SimResult<()> {
    let t = &s.terrain;
    let steps = matches!(t.profile, ProfileKind::Step | ProfileKind::Steps);
    if steps && s.model.has_chassis() && t.height >= 0.95 * s.chassis.wheel_radius {
        return Err(SimError::invalid(
            key::TERRAIN_HEIGHT,
            t.height,
            format!(
                "below 0.95 {} = {:.4} m: a road wheel meets a higher step as a wall",
                key::CHASSIS_WHEEL_RADIUS,
                0.95 * s.chassis.wheel_radius
            ),
        ));
    }
    Ok(())
}

fn steps_spacing(t: &Terrain) -> SimResult<()> {
    if t.profile == ProfileKind::Steps && t.spacing <= t.length {
        return Err(SimError::invalid(
            key::TERRAIN_SPACING,
            t.spacing,
            format!("{} ({}) < value <= 1000 m", key::TERRAIN_LENGTH, t.length),
        ));
    }
    Ok(())
}

/// Names that serde reads as plain text: the road class and the files the scenario needs.
fn named_choices(s: &Scenario) -> SimResult<()> {
    let t = &s.terrain;
    if crate::numerics::iso8608::class_roughness(&t.class).is_none() {
        return Err(SimError::invalid(
            key::TERRAIN_CLASS,
            format!("\"{}\"", t.class),
            "one of \"A\" to \"H\"",
        ));
    }
    if t.profile == ProfileKind::File && t.path.trim().is_empty() {
        return Err(SimError::invalid(
            key::TERRAIN_PATH,
            "\"\"",
            format!(
                "a CSV file with header x,z when {} = \"file\"",
                key::TERRAIN_PROFILE
            ),
        ));
    }
    if let Some(m) = &s.chassis.motion {
        if m.trim().is_empty() {
            return Err(SimError::invalid(
                key::CHASSIS_MOTION,
                "\"\"",
                "a CSV path with header t,z_A,theta[,x_A], or leave it out",
            ));
        }
    }
    Ok(())
}

fn wheel_stations(c: &Chassis) -> SimResult<()> {
    let k = key::CHASSIS_WHEEL_X;
    let n = c.wheel_x.len();
    if !(2..=MAX_WHEELS).contains(&n) {
        return Err(SimError::invalid(
            k,
            format!("{:?}", c.wheel_x),
            format!("a list of 2 to {MAX_WHEELS} stations"),
        ));
    }
    for (i, &x) in c.wheel_x.iter().enumerate() {
        if !(x.is_finite() && (-20.0..=20.0).contains(&x)) {
            return Err(SimError::invalid(
                &format!("{k}[{i}]"),
                x,
                "-20 <= value <= 20 m",
            ));
        }
    }
    let (lo, hi) = c
        .wheel_x
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    if hi - lo < 1e-3 {
        return Err(SimError::invalid(
            k,
            format!("{:?}", c.wheel_x),
            "stations spread over at least 1 mm (otherwise pitch has no support)",
        ));
    }
    let h = key::CHASSIS_HINGE;
    for (i, &x) in c.hinge.iter().enumerate() {
        if !(x.is_finite() && (-10.0..=10.0).contains(&x)) {
            return Err(SimError::invalid(
                &format!("{h}[{i}]"),
                x,
                "-10 <= value <= 10 m",
            ));
        }
    }
    Ok(())
}

fn prescribed_motion(s: &Scenario) -> SimResult<()> {
    if s.chassis.motion.is_some() && s.sim.coupling == Some(Coupling::TwoWay) {
        return Err(SimError::invalid(
            key::SIM_COUPLING,
            "\"two-way\"",
            format!(
                "\"one-way\" when {} prescribes the base motion",
                key::CHASSIS_MOTION
            ),
        ));
    }
    Ok(())
}

/// The two-mass oscillator has its own speed and wheel radius; the chassis keys that used to
/// set them are refused with a pointer to the new keys.
fn oscillator_keys(s: &Scenario) -> SimResult<()> {
    if s.model.has_chassis() {
        return Ok(());
    }
    let d = Chassis::default();
    for (old, new, v, dv) in [
        (
            key::CHASSIS_SPEED,
            key::QUARTER_CAR_SPEED,
            s.chassis.speed,
            d.speed,
        ),
        (
            key::CHASSIS_WHEEL_RADIUS,
            key::QUARTER_CAR_WHEEL_RADIUS,
            s.chassis.wheel_radius,
            d.wheel_radius,
        ),
    ] {
        if v != dv {
            return Err(SimError::invalid(
                old,
                v,
                format!(
                    "left out for model = \"quarter-car\": the two-mass oscillator has its own {}",
                    new
                ),
            ));
        }
    }
    Ok(())
}

fn currents_within_limit(c: &Control) -> SimResult<()> {
    for (k, v) in [
        (key::CONTROL_CURRENT1, c.current1),
        (key::CONTROL_CURRENT2, c.current2),
        (key::CONTROL_PULSE_CURRENT, c.pulse_current),
    ] {
        if v > c.i_max {
            return Err(SimError::invalid(
                k,
                v,
                format!("0 <= value <= {} = {} A", key::CONTROL_I_MAX, c.i_max),
            ));
        }
    }
    Ok(())
}

fn pulse_within_period(c: &Control) -> SimResult<()> {
    if c.pulse_width > c.pulse_period {
        return Err(SimError::invalid(
            key::CONTROL_PULSE_WIDTH,
            c.pulse_width,
            format!(
                "0 <= value <= {} = {} s",
                key::CONTROL_PULSE_PERIOD,
                c.pulse_period
            ),
        ));
    }
    Ok(())
}

fn damper_rules(p: &str, d: &DamperConfig) -> SimResult<()> {
    if let Some(b) = d.damper.kind.bingham() {
        if b.rod_radius >= b.piston_radius {
            return Err(SimError::invalid(
                &format!("{p}.rod_radius"),
                b.rod_radius,
                format!("0 <= value < {p}.piston_radius = {} m", b.piston_radius),
            ));
        }
    }
    if let DamperKind::RotaryShear(r) = &d.damper.kind {
        use crate::damper::rotary_shear::RotaryGeometry;
        if r.shear_geometry == RotaryGeometry::Disc && r.shear_inner_radius >= r.shear_radius {
            return Err(SimError::invalid(
                &format!("{p}.shear_inner_radius"),
                r.shear_inner_radius,
                format!("0 <= value < {p}.shear_radius = {} m", r.shear_radius),
            ));
        }
        if p.starts_with("quarter_car") {
            return Err(SimError::invalid(
                &format!("{p}.model"),
                "\"rotary-shear\"",
                "a linear damper model (rotary-shear acts on a joint of the robot)",
            ));
        }
    }
    if let DamperKind::BoucWen(bw) = &d.damper.kind {
        if bw.c0a + bw.c1a <= 0.0 {
            return Err(SimError::invalid(
                &format!("{p}.c1a"),
                bw.c1a,
                "c0a + c1a > 0 (the internal dashpots need damping)",
            ));
        }
    }
    Ok(())
}
