//! Range checks of every scenario key. Each failure names the key, the value and what is allowed.

use super::types::*;
use crate::sim::error::{SimError, SimResult};

/// Checks that `v` is finite and in `[lo, hi]`; `lo_open`/`hi_open` exclude the bound.
fn check(
    key: &str,
    v: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
    hi_open: bool,
    unit: &str,
) -> SimResult<()> {
    let ok_lo = if lo_open { v > lo } else { v >= lo };
    let ok_hi = if hi_open { v < hi } else { v <= hi };
    if v.is_finite() && ok_lo && ok_hi {
        return Ok(());
    }
    let l = if lo_open { "<" } else { "<=" };
    let h = if hi_open { "<" } else { "<=" };
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    Err(SimError::invalid(
        key,
        v,
        format!("{lo} {l} value {h} {hi}{unit}"),
    ))
}

/// `(lo, hi]`: strictly positive up to `hi`.
fn pos(key: &str, v: f64, hi: f64, unit: &str) -> SimResult<()> {
    check(key, v, 0.0, hi, true, false, unit)
}

/// `[lo, hi]`.
fn within(key: &str, v: f64, lo: f64, hi: f64, unit: &str) -> SimResult<()> {
    check(key, v, lo, hi, false, false, unit)
}

/// Validates a whole scenario. `Ok` means a model can be built from it.
pub fn validate(s: &Scenario) -> SimResult<()> {
    validate_sim(&s.sim)?;
    validate_terrain(&s.terrain)?;
    let t = &s.terrain;
    let steps = matches!(t.profile, ProfileKind::Step | ProfileKind::Steps);
    if steps && s.model == ModelKind::Robot && t.height >= 0.95 * s.chassis.wheel_radius {
        return Err(SimError::invalid(
            "terrain.height",
            t.height,
            format!(
                "below 0.95 chassis.wheel_radius = {:.4} m: a road wheel meets a higher step as a wall",
                0.95 * s.chassis.wheel_radius
            ),
        ));
    }
    validate_chassis(&s.chassis)?;
    validate_arm(&s.arm)?;
    validate_damper("damper1", &s.damper1)?;
    validate_damper("damper2", &s.damper2)?;
    validate_control(&s.control)?;
    if s.chassis.motion.is_some() && s.sim.coupling == Some(Coupling::TwoWay) {
        return Err(SimError::invalid(
            "sim.coupling",
            "\"two-way\"",
            "\"one-way\" when chassis.motion prescribes the base motion",
        ));
    }
    validate_quarter_car(&s.quarter_car)?;
    Ok(())
}

fn validate_sim(s: &SimConfig) -> SimResult<()> {
    pos("sim.duration", s.duration, 3600.0, "s")?;
    if let Some(dt) = s.dt {
        within("sim.dt", dt, 1e-6, 2e-3, "s")?;
        if s.duration / dt > 2.0e8 {
            return Err(SimError::invalid(
                "sim.duration",
                s.duration,
                format!("at most 2e8 steps of sim.dt = {dt} s"),
            ));
        }
    }
    within("sim.output_rate", s.output_rate, 1.0, 1e5, "Hz")?;
    if s.duration * s.output_rate > 5.0e7 {
        return Err(SimError::invalid(
            "sim.output_rate",
            s.output_rate,
            format!(
                "at most 5e7 output samples in all (sim.duration = {} s)",
                s.duration
            ),
        ));
    }
    pos("sim.settle_band", s.settle_band, 1.0, "m")?;
    Ok(())
}

fn validate_terrain(t: &Terrain) -> SimResult<()> {
    within("terrain.start", t.start, -100.0, 1e4, "m")?;
    match t.profile {
        ProfileKind::Flat => {}
        ProfileKind::Step | ProfileKind::Steps => {
            pos("terrain.height", t.height, 0.5, "m")?;
            pos("terrain.length", t.length, 100.0, "m")?;
            if t.profile == ProfileKind::Steps {
                if !(1..=1000).contains(&t.count) {
                    return Err(SimError::invalid(
                        "terrain.count",
                        t.count,
                        "1 <= value <= 1000",
                    ));
                }
                if !(t.spacing.is_finite() && t.spacing > t.length && t.spacing <= 1e3) {
                    return Err(SimError::invalid(
                        "terrain.spacing",
                        t.spacing,
                        format!("terrain.length ({}) < value <= 1000 m", t.length),
                    ));
                }
            }
        }
        ProfileKind::Sine => {
            pos("terrain.amplitude", t.amplitude, 0.5, "m")?;
            within("terrain.wavelength", t.wavelength, 0.05, 1000.0, "m")?;
        }
        ProfileKind::Iso8608 => {
            if crate::sim::road::iso8608::class_roughness(&t.class).is_none() {
                return Err(SimError::invalid(
                    "terrain.class",
                    format!("\"{}\"", t.class),
                    "one of \"A\" to \"H\"",
                ));
            }
        }
        ProfileKind::File => {
            if t.path.trim().is_empty() {
                return Err(SimError::invalid(
                    "terrain.path",
                    "\"\"",
                    "a CSV file with header x,z when terrain.profile = \"file\"",
                ));
            }
        }
    }
    Ok(())
}

fn validate_chassis(c: &Chassis) -> SimResult<()> {
    within("chassis.speed", c.speed, 0.0, 20.0, "m/s")?;
    pos("chassis.mass", c.mass, 1e5, "kg")?;
    pos("chassis.pitch_inertia", c.pitch_inertia, 1e6, "kg m^2")?;
    let n = c.wheel_x.len();
    if !(2..=crate::sim::state::MAX_WHEELS).contains(&n) {
        return Err(SimError::invalid(
            "chassis.wheel_x",
            format!("{:?}", c.wheel_x),
            format!("a list of 2 to {} stations", crate::sim::state::MAX_WHEELS),
        ));
    }
    for (i, &x) in c.wheel_x.iter().enumerate() {
        within(&format!("chassis.wheel_x[{i}]"), x, -20.0, 20.0, "m")?;
    }
    let (lo, hi) = c
        .wheel_x
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    if hi - lo < 1e-3 {
        return Err(SimError::invalid(
            "chassis.wheel_x",
            format!("{:?}", c.wheel_x),
            "stations spread over at least 1 mm (otherwise pitch has no support)",
        ));
    }
    pos("chassis.wheel_radius", c.wheel_radius, 1.0, "m")?;
    pos("chassis.wheel_mass", c.wheel_mass, 1e3, "kg")?;
    pos(
        "chassis.suspension_stiffness",
        c.suspension_stiffness,
        1e8,
        "N/m",
    )?;
    within(
        "chassis.suspension_damping",
        c.suspension_damping,
        0.0,
        1e6,
        "N s/m",
    )?;
    pos("chassis.track_stiffness", c.track_stiffness, 1e9, "N/m")?;
    within("chassis.track_damping", c.track_damping, 0.0, 1e6, "N s/m")?;
    within("chassis.hinge[0]", c.hinge[0], -10.0, 10.0, "m")?;
    within("chassis.hinge[1]", c.hinge[1], -10.0, 10.0, "m")?;
    pos("chassis.cg_height", c.cg_height, 5.0, "m")?;
    if let Some(m) = &c.motion {
        if m.trim().is_empty() {
            return Err(SimError::invalid(
                "chassis.motion",
                "\"\"",
                "a CSV path with header t,z_A,theta[,x_A], or leave it out",
            ));
        }
    }
    Ok(())
}

fn validate_arm(a: &Arm) -> SimResult<()> {
    pos("arm.l1", a.l1, 10.0, "m")?;
    pos("arm.l2", a.l2, 10.0, "m")?;
    within("arm.alpha1_deg", a.alpha1_deg, -180.0, 180.0, "deg")?;
    within("arm.alpha2_deg", a.alpha2_deg, -180.0, 180.0, "deg")?;
    pos("arm.m_b", a.m_b, 1e4, "kg")?;
    pos("arm.m_c", a.m_c, 1e4, "kg")?;
    within("arm.payload", a.payload, 0.0, 1e4, "kg")?;
    pos("arm.c1", a.c1, 1e8, "N m/rad")?;
    pos("arm.c2", a.c2, 1e8, "N m/rad")?;
    within("arm.b1", a.b1, 0.0, 1e6, "N m s/rad")?;
    within("arm.b2", a.b2, 0.0, 1e6, "N m s/rad")?;
    Ok(())
}

/// Validates one damper table; `p` is its table name (`damper1`, `quarter_car.damper`).
pub fn validate_damper(p: &str, d: &DamperConfig) -> SimResult<()> {
    let k = |name: &str| format!("{p}.{name}");
    pos(&k("mount_distance"), d.mount_distance, 10.0, "m")?;
    check(
        &k("mount_angle_deg"),
        d.mount_angle_deg,
        0.0,
        180.0,
        true,
        true,
        "deg",
    )?;
    pos(&k("length"), d.length, 10.0, "m")?;
    pos(&k("heat_capacity"), d.heat_capacity, 1e7, "J/K")?;
    within(&k("heat_transfer"), d.heat_transfer, 0.0, 1e5, "W/K")?;
    within(
        &k("ambient_temperature"),
        d.ambient_temperature,
        -60.0,
        150.0,
        "degC",
    )?;
    within(
        &k("reference_temperature"),
        d.reference_temperature,
        -60.0,
        200.0,
        "degC",
    )?;
    within(
        &k("viscosity_temperature_coefficient"),
        d.viscosity_temperature_coefficient,
        0.0,
        0.2,
        "1/K",
    )?;
    pos(&k("coil_resistance"), d.coil_resistance, 1e3, "ohm")?;
    match d.model {
        DamperModel::None => {}
        DamperModel::Viscous => within(&k("damping"), d.damping, 0.0, 1e7, "N s/m")?,
        DamperModel::Bingham | DamperModel::Maxwell => {
            validate_bingham(p, d)?;
            if d.model == DamperModel::Maxwell {
                pos(&k("series_stiffness"), d.series_stiffness, 1e10, "N/m")?;
                within(
                    &k("parallel_stiffness"),
                    d.parallel_stiffness,
                    0.0,
                    1e8,
                    "N/m",
                )?;
                within(&k("preload"), d.preload, -1e5, 1e5, "N")?;
            }
        }
        DamperModel::BoucWen => {
            for (name, v) in [
                ("c0a", d.c0a),
                ("c0b", d.c0b),
                ("k0", d.k0),
                ("c1a", d.c1a),
                ("c1b", d.c1b),
                ("k1", d.k1),
                ("alpha_a", d.alpha_a),
                ("alpha_b", d.alpha_b),
                ("gamma", d.gamma),
                ("beta", d.beta),
                ("a", d.a),
            ] {
                within(&k(name), v, 0.0, 1e12, "")?;
            }
            if d.c0a + d.c1a <= 0.0 {
                return Err(SimError::invalid(
                    &k("c1a"),
                    d.c1a,
                    "c0a + c1a > 0 (the internal dashpots need damping)",
                ));
            }
            within(&k("x0"), d.x0, -10.0, 10.0, "m")?;
            within(&k("n"), d.n, 1.0, 10.0, "")?;
            pos(&k("eta"), d.eta, 1e5, "1/s")?;
            pos(&k("force_scale"), d.force_scale, 1e3, "")?;
            within(&k("driver_gain"), d.driver_gain, 0.0, 1e3, "V/A")?;
        }
    }
    Ok(())
}

fn validate_bingham(p: &str, d: &DamperConfig) -> SimResult<()> {
    let k = |name: &str| format!("{p}.{name}");
    pos(&k("piston_radius"), d.piston_radius, 0.5, "m")?;
    check(
        &k("rod_radius"),
        d.rod_radius,
        0.0,
        d.piston_radius,
        false,
        true,
        "m (below piston_radius)",
    )?;
    pos(&k("gap"), d.gap, 0.01, "m")?;
    pos(&k("pole_length"), d.pole_length, 1.0, "m")?;
    within(&k("turns"), d.turns, 1.0, 1e5, "")?;
    pos(&k("field_max"), d.field_max, 1e7, "A/m")?;
    within(
        &k("response_time"),
        d.response_time,
        0.0,
        0.040,
        "s (the paper bounds the response by 40 ms)",
    )?;
    within(&k("seal_friction"), d.seal_friction, 0.0, 1e4, "N")?;
    pos(&k("smooth_velocity"), d.smooth_velocity, 0.1, "m/s")?;
    if crate::sim::damper::fluid::Fluid::by_name(&d.fluid).is_none() {
        return Err(SimError::invalid(
            &k("fluid"),
            format!("\"{}\"", d.fluid),
            format!(
                "one of {}",
                crate::sim::damper::fluid::Fluid::names().join(", ")
            ),
        ));
    }
    Ok(())
}

fn validate_control(c: &Control) -> SimResult<()> {
    pos("control.i_max", c.i_max, 100.0, "A")?;
    within(
        "control.current1",
        c.current1,
        0.0,
        c.i_max,
        "A (0 to control.i_max)",
    )?;
    within(
        "control.current2",
        c.current2,
        0.0,
        c.i_max,
        "A (0 to control.i_max)",
    )?;
    within("control.sample_rate", c.sample_rate, 1.0, 1e5, "Hz")?;
    within(
        "control.skyhook_gain",
        c.skyhook_gain,
        0.0,
        1e7,
        "N m s/rad or N s/m",
    )?;
    within(
        "control.groundhook_gain",
        c.groundhook_gain,
        0.0,
        1e7,
        "N m s/rad or N s/m",
    )?;
    within("control.hybrid_alpha", c.hybrid_alpha, 0.0, 1.0, "")?;
    within("control.feedback_kp", c.feedback_kp, 0.0, 1e8, "N/m")?;
    within("control.feedback_kd", c.feedback_kd, 0.0, 1e7, "N s/m")?;
    within(
        "control.pulse_current",
        c.pulse_current,
        0.0,
        c.i_max,
        "A (0 to control.i_max)",
    )?;
    pos("control.pulse_period", c.pulse_period, 100.0, "s")?;
    within(
        "control.pulse_width",
        c.pulse_width,
        0.0,
        c.pulse_period,
        "s (0 to control.pulse_period)",
    )?;
    within("control.noise_angle", c.noise_angle, 0.0, 1.0, "rad")?;
    within("control.noise_rate", c.noise_rate, 0.0, 100.0, "rad/s")?;
    within("control.noise_accel", c.noise_accel, 0.0, 1000.0, "m/s^2")?;
    within("control.noise_force", c.noise_force, 0.0, 1e5, "N")?;
    within(
        "control.resolution_angle",
        c.resolution_angle,
        0.0,
        0.1,
        "rad",
    )?;
    within("control.delay", c.delay, 0.0, 0.1, "s")?;
    Ok(())
}

fn validate_quarter_car(q: &QuarterCar) -> SimResult<()> {
    pos("quarter_car.sprung_mass", q.sprung_mass, 1e5, "kg")?;
    pos("quarter_car.unsprung_mass", q.unsprung_mass, 1e5, "kg")?;
    pos("quarter_car.stiffness", q.stiffness, 1e9, "N/m")?;
    pos("quarter_car.tyre_stiffness", q.tyre_stiffness, 1e10, "N/m")?;
    validate_damper("quarter_car.damper", &q.damper)
}
