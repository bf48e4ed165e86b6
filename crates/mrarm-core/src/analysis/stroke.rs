//! A damper on a test rig: a sinusoidal stroke `x = A sin(2 pi f t)` imposed on one damper
//! (docs/model.md §10, "Damper characterisation"; Spencer et al. 1997 test conditions).

use crate::budget;
use crate::damper::{Damper, DamperKind, DAMPER_SLOTS, SLOT_ENERGY, SLOT_TEMPERATURE};
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use crate::run::integrator::rk4_finish_with;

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

impl Default for StrokeTest {
    /// The rig's defaults (`mrarm damper`, the damper lab, `mrarm.damper_loop`): a 15 mm stroke
    /// at 2.5 Hz (peak rod speed about 0.24 m/s), three cycles at 0 A, 400 points a cycle.
    fn default() -> Self {
        StrokeTest {
            amplitude: 0.015,
            frequency: 2.5,
            cycles: 3,
            current: 0.0,
            points_per_cycle: 400,
        }
    }
}

impl StrokeTest {
    /// Checks the amplitude (0 < A <= 1 m), the frequency (0 < f <= 1000 Hz) and the cycles
    /// (1 to 10000); the keys in errors are the command line's.
    pub fn check(&self) -> SimResult<()> {
        positive("--amplitude", self.amplitude, 1.0, "m")?;
        positive("--frequency", self.frequency, 1000.0, "Hz")?;
        if self.cycles == 0 || self.cycles > 10_000 {
            return Err(SimError::invalid(
                "--cycles",
                self.cycles,
                "1 <= value <= 10000",
            ));
        }
        Ok(())
    }
}

fn positive(key: &str, v: f64, hi: f64, unit: &str) -> SimResult<()> {
    if v.is_finite() && v > 0.0 && v <= hi {
        Ok(())
    } else {
        Err(SimError::invalid(
            key,
            v,
            format!("0 < value <= {hi} {unit}"),
        ))
    }
}

/// The coil current [A] of a rig test, given as a current [A] or, for a Bouc-Wen damper, as a
/// command voltage [V] (converted with its driver gain); neither gives 0 A.
pub fn rig_current(damper: &Damper, current: Option<f64>, voltage: Option<f64>) -> SimResult<f64> {
    match (current, voltage, &damper.kind) {
        (_, Some(v), DamperKind::BoucWen(bw)) => {
            if !(v.is_finite() && (0.0..=100.0).contains(&v)) {
                return Err(SimError::invalid("--voltage", v, "0 <= value <= 100 V"));
            }
            if bw.driver_gain <= 0.0 {
                return Err(SimError::invalid(
                    "damper.driver_gain",
                    bw.driver_gain,
                    "> 0 to convert --voltage",
                ));
            }
            Ok(v / bw.driver_gain)
        }
        (_, Some(v), _) => Err(SimError::invalid(
            "--voltage",
            v,
            "only with --model bouc-wen; use --current for the others",
        )),
        (Some(i), None, _) => {
            if !(i.is_finite() && (0.0..=100.0).contains(&i)) {
                return Err(SimError::invalid("--current", i, "0 <= value <= 100 A"));
            }
            Ok(i)
        }
        (None, None, _) => Ok(0.0),
    }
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
    /// Damper temperature [degC].
    pub temperature: f64,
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

/// Runs the test like [`stroke_test`], but first checks its work against
/// [`budget::MAX_RIG_STEPS`], and refines the step (up to 8 times smaller) until a passive
/// damper absorbs energy over every cycle; an explicit integration that stays unstable is an
/// error, never a negative energy per cycle.
pub fn checked_stroke_test(damper: &Damper, test: &StrokeTest) -> SimResult<Vec<StrokePoint>> {
    let out_dt = 1.0 / test.frequency / test.points_per_cycle as f64;
    let substeps = (out_dt / rig_step(damper, test.frequency)).ceil().max(1.0);
    let outputs = test.cycles as f64 * test.points_per_cycle as f64;
    budget::within(
        "--frequency",
        test.frequency,
        "rig steps",
        outputs * substeps,
        budget::MAX_RIG_STEPS,
        "raise --frequency or lower --cycles",
    )?;
    let per = test.points_per_cycle as usize;
    let (a, w, i) = (
        test.amplitude,
        std::f64::consts::TAU * test.frequency,
        test.current,
    );
    let mut refine = 1.0;
    loop {
        let n = (substeps * refine) as usize;
        let points = drive(
            damper,
            &|t| (a * (w * t).lsin(), a * w * (w * t).lcos(), i),
            outputs as usize,
            out_dt,
            n,
        );
        let finite = points.iter().all(|p| p.f.is_finite() && p.work.is_finite());
        let absorbs = points
            .chunks(per)
            .zip(points.iter().skip(per).step_by(per))
            .all(|(c, end)| end.work - c[0].work >= -1e-9 * (1.0 + c[0].work.abs()));
        if finite && absorbs {
            return Ok(points);
        }
        if refine >= 8.0 || outputs * substeps * refine * 2.0 > budget::MAX_RIG_STEPS {
            return Err(SimError::Physics {
                message: format!(
                    "the rig's explicit integration is unstable at {} m and {} Hz (a passive \
                     damper returned energy over a cycle even at {n} steps per output): lower \
                     --amplitude or --frequency",
                    test.amplitude, test.frequency
                ),
            });
        }
        refine *= 2.0;
    }
}

/// Runs the test and returns `cycles * points_per_cycle + 1` points.
pub fn stroke_test(damper: &Damper, test: &StrokeTest) -> Vec<StrokePoint> {
    let w = std::f64::consts::TAU * test.frequency;
    let out_dt = 1.0 / test.frequency / test.points_per_cycle as f64;
    let substeps = (out_dt / rig_step(damper, test.frequency)).ceil().max(1.0) as usize;
    let total = test.cycles as usize * test.points_per_cycle as usize;
    let (a, i) = (test.amplitude, test.current);
    drive(
        damper,
        &|t| (a * (w * t).lsin(), a * w * (w * t).lcos(), i),
        total,
        out_dt,
        substeps,
    )
}

/// Drives a damper along any path `t -> (x [m], v [m/s], current [A])` from its initial state,
/// with RK4 steps of `out_dt / substeps`; returns `outputs + 1` points spaced `out_dt` [s].
pub fn drive(
    damper: &Damper,
    path: &dyn Fn(f64) -> (f64, f64, f64),
    outputs: usize,
    out_dt: f64,
    substeps: usize,
) -> Vec<StrokePoint> {
    let h = out_dt / substeps as f64;
    let mut s = damper.initial_slots(path(0.0).2);
    let mut points = Vec::with_capacity(outputs + 1);
    let mut ds = [[0.0; DAMPER_SLOTS]; 4];
    let mut tmp = [0.0; DAMPER_SLOTS];
    let eval_at = |t: f64, s: &[f64; DAMPER_SLOTS], ds: &mut [f64; DAMPER_SLOTS]| {
        let (x, v, i) = path(t);
        damper.eval(x, v, i, s, ds)
    };
    let force_at =
        |t: f64, s: &[f64; DAMPER_SLOTS], ds: &mut [f64; DAMPER_SLOTS]| eval_at(t, s, ds).force;
    for j in 0..=outputs {
        let t0 = j as f64 * out_dt;
        let (x, v, _) = path(t0);
        let f = force_at(t0, &s, &mut ds[0]);
        points.push(StrokePoint {
            t: t0,
            x,
            v,
            f,
            work: s[SLOT_ENERGY],
            temperature: s[SLOT_TEMPERATURE],
        });
        if j == outputs {
            break;
        }
        for k in 0..substeps {
            let t = t0 + k as f64 * h;
            force_at(t, &s, &mut ds[0]);
            let mut last = Default::default();
            rk4_finish_with(
                &mut s,
                DAMPER_SLOTS,
                t,
                h,
                &mut ds,
                &mut tmp,
                &mut |t, y, dy| {
                    last = eval_at(t, y, dy);
                },
            );
            damper.project(&last, &mut s);
        }
    }
    points
}
