//! A damper on a test rig: a sinusoidal stroke `x = A sin(2 pi f t)` imposed on one damper
//! (MODEL.md section 10, "Damper characterisation"; Spencer et al. 1997 test conditions).

use crate::sim::damper::{Damper, DamperKind, DAMPER_SLOTS, SLOT_ENERGY};

/// Conditions of a stroke test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeTest {
    /// Stroke amplitude `A` [m].
    pub amplitude: f64,
    /// Frequency `f` [Hz].
    pub frequency: f64,
    /// Number of cycles.
    pub cycles: u32,
    /// Coil current held during the test [A].
    pub current: f64,
    /// Output points per cycle.
    pub points_per_cycle: u32,
}

/// One output point of a stroke test.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StrokePoint {
    /// Time [s].
    pub t: f64,
    /// Stroke [m].
    pub x: f64,
    /// Rod speed [m/s].
    pub v: f64,
    /// Force [N], > 0 resisting extension.
    pub f: f64,
    /// Work done on the damper since t = 0 [J].
    pub work: f64,
}

/// Integration step of the rig for a damper [s]: small against the period and the damper's
/// fastest internal rate.
pub fn rig_step(damper: &Damper, frequency: f64) -> f64 {
    let mut dt = (1.0 / frequency / 4000.0).min(1e-5);
    if let DamperKind::Maxwell(m) = &damper.kind {
        let eta = m.inner.fluid.viscosity_40
            * damper
                .thermal
                .viscosity_factor(damper.thermal.ambient + 60.0);
        dt = dt.min(1.0 / (m.series_stiffness / m.inner.viscous_coefficient(eta)));
    }
    dt
}

/// Runs the test and returns `cycles * points_per_cycle + 1` points.
pub fn stroke_test(damper: &Damper, test: &StrokeTest) -> Vec<StrokePoint> {
    let w = std::f64::consts::TAU * test.frequency;
    let period = 1.0 / test.frequency;
    let out_dt = period / test.points_per_cycle as f64;
    let substeps = (out_dt / rig_step(damper, test.frequency)).ceil().max(1.0) as usize;
    let h = out_dt / substeps as f64;
    let motion = |t: f64| {
        (
            test.amplitude * (w * t).sin(),
            test.amplitude * w * (w * t).cos(),
        )
    };
    let mut s = damper.initial_slots(test.current);
    let total = test.cycles as usize * test.points_per_cycle as usize;
    let mut points = Vec::with_capacity(total + 1);
    let mut ds = [[0.0; DAMPER_SLOTS]; 4];
    let mut tmp = [0.0; DAMPER_SLOTS];
    let force_at = |t: f64, s: &[f64; DAMPER_SLOTS], ds: &mut [f64; DAMPER_SLOTS]| {
        let (x, v) = motion(t);
        damper.eval(x, v, test.current, s, ds).force
    };
    for j in 0..=total {
        let t0 = j as f64 * out_dt;
        let (x, v) = motion(t0);
        let f = force_at(t0, &s, &mut ds[0]);
        points.push(StrokePoint {
            t: t0,
            x,
            v,
            f,
            work: s[SLOT_ENERGY],
        });
        if j == total {
            break;
        }
        for i in 0..substeps {
            let t = t0 + i as f64 * h;
            force_at(t, &s, &mut ds[0]);
            for (stage, frac) in [0.5, 0.5, 1.0].into_iter().enumerate() {
                for m in 0..DAMPER_SLOTS {
                    tmp[m] = s[m] + frac * h * ds[stage][m];
                }
                let (_, rest) = ds.split_at_mut(stage + 1);
                force_at(t + frac * h, &tmp, &mut rest[0]);
            }
            for m in 0..DAMPER_SLOTS {
                s[m] += h / 6.0 * (ds[0][m] + 2.0 * ds[1][m] + 2.0 * ds[2][m] + ds[3][m]);
            }
        }
    }
    points
}
