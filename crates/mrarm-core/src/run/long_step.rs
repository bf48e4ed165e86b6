//! The long step: while both dampers' sliders slip, one RK4 step spans two of the driver's steps.
//!
//! An elastic-plastic MR damper whose slider slips ([`crate::damper::Bingham`] with its
//! pre-yield deflection at its limit, the joint moving away from rest) has no pre-yield spring in
//! the loop: its force is the yield force plus the flow's smooth growth with the rod speed. With
//! both sliders slipping, the robot's fastest motion left is the wheel hop, and the step's error
//! comes from the kinks where a slider starts or stops slipping (docs/accuracy.md, "What limits
//! the step"), of which a slipping stretch has none. There the driver takes one RK4 step of up to
//! twice its step ([`Simulation::advance`](crate::run::Simulation::advance)), when:
//!
//! - the model allows it ([`eligible`]): the automatic step, the simulated chassis of the robot
//!   (not a recorded motion, whose samples' interpolation has kinks of its own), two
//!   elastic-plastic dampers, outputs no more often than once a step, and RK4 over the long step
//!   within [`LONG_STEP_ERROR`] of the exact decay of the wheel hop and of the slipping dampers'
//!   stiffest flow;
//! - a constant law holds its currents (no controller sample cuts the step);
//! - both sliders slip at the step's start and each joint's rate keeps its sign over the step by
//!   its acceleration there ([`slipping`]);
//! - the wheel hop is calm at the step's start and end ([`Limits::wheels_calm`]): RK4's error
//!   over the long step on that mode, times the force that drives each wheel, stays within
//!   [`LONG_STEP_LOAD_ERROR`] of the station's static load. A station landing after a lift-off,
//!   or a wheel meeting the step, rings the mode, and there the 2 ms steps are taken;
//! - both still slip the same way and the wheels are still calm at the step's end, and the
//!   sliders at the output instant inside it, or the step is taken again as the driver's usual
//!   step, from the same state; and no long step starts before the undone one's end, where what
//!   undid it lies (the one from its middle was undone too, 11 times of 11 on the default run).
//!
//! The output instant inside a long step is sampled from a full evaluation at the state of the
//! step's cubic Hermite interpolant (the states and rates at both ends, [`interpolate`]): an error
//! of the fourth order in the step, as RK4's own.

use crate::damper::bingham::Bingham;
use crate::damper::SLOT_ELASTIC;
use crate::numerics::lanes::by_lanes;
use crate::numerics::math::Libm;
use crate::plant::model::Model;
use crate::plant::Probe;
use crate::state::{MAX_STATES, MAX_WHEELS};

/// Largest error [-] of RK4's amplification over a long step, against the exact decay, of the
/// wheel hop's mode and of the slipping dampers' stiffest flow (per step, of the mode's amplitude
/// at its start). The default robot's wheel hop (262 rad/s, damping ratio 0.38) is at 0.0098 over
/// 4 ms (0.0003 over the 2 ms step); an undamped oscillation reaches it at `omega h = 1.04`.
pub const LONG_STEP_ERROR: f64 = 0.01;

/// Largest error [-] of a station's contact force from the wheel hop's mode over one long step,
/// of the station's static load: RK4's amplification error ([`LONG_STEP_ERROR`]) times the net
/// force on the wheel (mass times acceleration). On the default robot (4 kg wheels, 0.0098 over
/// 4 ms, static loads of 300 to 540 N) a wheel accelerating at up to 8 to 14 m/s^2 passes, by
/// its station's load; the transient after a station lands reaches 100 m/s^2 and more.
pub const LONG_STEP_LOAD_ERROR: f64 = 1e-3;

/// How much longer than the driver's step a long step is [-].
pub const LONG_STEP_FACTOR: f64 = 2.0;

/// What a model's long steps ask of its wheels: each station's largest wheel acceleration
/// [m/s^2] at a long step's start and end ([`LONG_STEP_LOAD_ERROR`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    wheel_acceleration: [f64; MAX_WHEELS],
}

impl Limits {
    /// The limits of a model that may take long steps at its step `model.dt`; `None` where it
    /// may not (see the module's text).
    pub fn of(model: &Model) -> Option<Limits> {
        let h = LONG_STEP_FACTOR * model.dt;
        let plant = model.plant.simulates_chassis(model.motion.is_some());
        let outputs = model.output_period >= model.dt * (1.0 - 1e-9);
        let [Some(b1), Some(b2)] = [0, 1].map(|k| model.dampers[k].elastic_plastic()) else {
            return None;
        };
        if !(model.adaptive && plant && outputs) {
            return None;
        }
        // the wheel hop: z'' + 2 zeta omega z' + omega^2 z = 0, its eigenvalue times the step
        let (omega, decay) = model.plant.fastest_rates(model);
        let re = -0.5 * decay;
        let wheel = rk4_error((re * h, (omega * omega - re * re).max(0.0).sqrt() * h));
        let flows = [(0, b1), (1, b2)].map(|(k, b)| rk4_error((-slip_rate(model, k, b) * h, 0.0)));
        if !std::iter::once(wheel)
            .chain(flows)
            .all(|e| e <= LONG_STEP_ERROR)
        {
            return None;
        }
        let ch = &model.chassis;
        let mut wheel_acceleration = [0.0; MAX_WHEELS];
        for (a, load) in wheel_acceleration.iter_mut().zip(ch.contact_static()) {
            *a = LONG_STEP_LOAD_ERROR * load / (wheel.max(1e-300) * ch.wheel_mass);
        }
        Some(Limits { wheel_acceleration })
    }

    /// Whether every wheel's acceleration in the state's `rates` is within its limit.
    pub fn wheels_calm(&self, model: &Model, rates: &[f64; MAX_STATES]) -> bool {
        let lay = &model.layout;
        let accelerations = &rates[lay.wheel_rate..lay.wheel_rate + lay.wheels];
        accelerations
            .iter()
            .zip(&self.wheel_acceleration)
            .all(|(a, limit)| a.abs() <= *limit)
    }
}

/// Whether the model may take long steps at its step `model.dt` ([`Limits::of`]).
pub fn eligible(model: &Model) -> bool {
    Limits::of(model).is_some()
}

/// The stiffest decay rate [1/s] of damper `k`'s joint while its slider slips, for its
/// elastic-plastic Bingham model `b`: the viscous coefficient and the flow's growth at zero
/// speed, `dF/dv = c_v + 12 A_p eta A_p Lg / (0.8 w h^2)` (at any yield stress), on the joint's
/// inertia through the lever; the fluid at its viscosity when cold, the stiffest.
fn slip_rate(model: &Model, k: usize, b: &Bingham) -> f64 {
    let g = &model.damper_geometry[k];
    let eta = b.fluid.viscosity_40 * model.dampers[k].thermal.cold_factor();
    let flow = 12.0 * g.area * eta * g.yield_quotient / g.plastic_width;
    let (lever2, inertia) = model.plant.damper_inertia(model, k);
    (eta * g.viscous_quotient + flow) * lever2 / inertia
}

/// `|R(z) - e^z|` for RK4's amplification `R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24` [-], of a
/// complex `z = (re, im)`.
pub fn rk4_error((re, im): (f64, f64)) -> f64 {
    // Horner's scheme in complex arithmetic: R = 1 + z (1 + z (1/2 + z (1/6 + z/24)))
    let times_z = |(a, b): (f64, f64)| (a * re - b * im, a * im + b * re);
    let mut r = (1.0 / 24.0, 0.0);
    for c in [1.0 / 6.0, 0.5, 1.0, 1.0] {
        let (a, b) = times_z(r);
        r = (a + c, b);
    }
    let (s, c) = im.lsin_cos();
    let e = re.lexp();
    (r.0 - e * c).lhypot(r.1 - e * s)
}

/// The directions in which both dampers' sliders slip (their rod speeds > 0), from the state `y`
/// and its evaluation `p`; `None` unless both slip. With `h` [s] given, each joint's rate must
/// also keep its sign over `h` by its acceleration in `p`.
pub fn slipping(model: &Model, y: &[f64; MAX_STATES], p: &Probe, h: f64) -> Option<[bool; 2]> {
    let mut signs = [false; 2];
    for (k, sign) in signs.iter_mut().enumerate() {
        let o = model.layout.damper[k];
        let (e, limit, v) = (
            y[o + SLOT_ELASTIC],
            p.damper[k].elastic_limit,
            p.damper_rate[k],
        );
        let at_limit = limit > 0.0 && e.abs() >= limit * (1.0 - 1e-9);
        let (dq, ddq) = (p.dq[k], p.ddq[k]);
        if !(at_limit && v * e > 0.0 && dq * (dq + h * ddq) > 0.0) {
            return None;
        }
        *sign = v > 0.0;
    }
    Some(signs)
}

/// The end [s] of a long step from `t` [s]: [`LONG_STEP_FACTOR`] steps of `dt` [s] at most, cut at the last output instant within them (outputs every `t_out`
/// [s], `done` of them taken) and at `t_end` [s]; with the output instant inside it, if any.
/// `None` where it would end no later than a step of `dt`.
pub fn span(t: f64, dt: f64, done: u64, t_out: f64, t_end: f64) -> Option<(f64, Option<f64>)> {
    let reach = t + LONG_STEP_FACTOR * dt * (1.0 + 1e-6);
    let (next, after) = (done as f64 * t_out, (done + 1) as f64 * t_out);
    let end = if after <= reach {
        after
    } else if next <= reach {
        next
    } else {
        t + LONG_STEP_FACTOR * dt
    }
    .min(t_end);
    if end <= t + dt * (1.0 + 1e-6) {
        return None;
    }
    Some((end, (next < end - 1e-6 * dt).then_some(next)))
}

/// Writes into `y` the cubic Hermite interpolant at `t0 + theta h` of a step of `h` [s] from `y0`
/// with rates `k0` to `y1` with rates `k1`, on the first `n` components and those up to the next
/// multiple of four (one vector operation each; the simulation's are zeros), the rest left as
/// they are.
pub fn interpolate(
    y: &mut [f64; MAX_STATES],
    n: usize,
    h: f64,
    theta: f64,
    (y0, k0): (&[f64; MAX_STATES], &[f64; MAX_STATES]),
    (y1, k1): (&[f64; MAX_STATES], &[f64; MAX_STATES]),
) {
    let s = 1.0 - theta;
    let (a0, b0) = ((1.0 + 2.0 * theta) * s * s, theta * s * s * h);
    let (a1, b1) = (theta * theta * (3.0 - 2.0 * theta), -theta * theta * s * h);
    by_lanes(n, MAX_STATES, |i| {
        y[i] = a0 * y0[i] + b0 * k0[i] + a1 * y1[i] + b1 * k1[i]
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rk4_error_matches_its_series_and_grows_with_the_step() {
        // undamped: R(ix) - e^(ix) starts at the fifth power, |.| ~ x^5 / 120
        let small = rk4_error((0.0, 0.01));
        assert!((small / (1e-10 / 120.0) - 1.0).abs() < 1e-3, "{small}");
        let at = |x: f64| rk4_error((0.0, x));
        assert!(at(0.5) < at(1.0) && at(1.0) < at(1.5));
        assert!(at(1.0) < LONG_STEP_ERROR && at(1.1) > LONG_STEP_ERROR);
        // a real decay of lambda h = 1: 1 - 1 + 1/2 - 1/6 + 1/24 against 1/e
        let r = 1.0 - 1.0 + 0.5 - 1.0 / 6.0 + 1.0 / 24.0;
        let e = rk4_error((-1.0, 0.0));
        assert!((e - (r - (-1.0f64).lexp()).abs()).abs() < 1e-15);
    }

    #[test]
    fn a_long_span_ends_on_an_output_instant_or_the_run_s_end() {
        let (dt, t_out) = (2e-3, 2e-3);
        // from the output instant 100: to instant 102, with 101 inside, each as the grid has it
        let t = 100.0 * t_out;
        assert_eq!(
            span(t, dt, 101, t_out, 8.0),
            Some((102.0 * t_out, Some(101.0 * t_out)))
        );
        // the run ends a step on: nothing longer than a step is left
        assert_eq!(span(t, dt, 101, t_out, 101.0 * t_out), None);
        // outputs every 4 ms: the step ends on the next one, none inside
        assert_eq!(span(t, dt, 51, 4e-3, 8.0), Some((51.0 * 4e-3, None)));
        // outputs every 10 ms: two steps' length, no output inside
        let (end, inside) = span(0.1, dt, 11, 1e-2, 8.0).unwrap();
        assert!((end - 0.104).abs() < 1e-15 && inside.is_none());
    }

    #[test]
    fn the_interpolant_is_exact_for_a_cubic() {
        // y = 1 + 2t - t^2 + 0.5 t^3 on [0.2, 0.7], and a second component y = t
        let f = |t: f64| 1.0 + 2.0 * t - t * t + 0.5 * t * t * t;
        let df = |t: f64| 2.0 - 2.0 * t + 1.5 * t * t;
        let (t0, h) = (0.2, 0.5);
        let mut y0 = [0.0; MAX_STATES];
        let mut k0 = [0.0; MAX_STATES];
        let (mut y1, mut k1) = (y0, k0);
        (y0[0], k0[0], y1[0], k1[0]) = (f(t0), df(t0), f(t0 + h), df(t0 + h));
        (y0[1], k0[1], y1[1], k1[1]) = (t0, 1.0, t0 + h, 1.0);
        for theta in [0.0, 0.25, 0.5, 0.9, 1.0] {
            let mut y = [7.0; MAX_STATES];
            interpolate(&mut y, 2, h, theta, (&y0, &k0), (&y1, &k1));
            assert!((y[0] - f(t0 + theta * h)).abs() < 1e-14, "{theta}");
            assert!((y[1] - (t0 + theta * h)).abs() < 1e-15, "{theta}");
            // up to the fourth component the interpolant of the zeros there, then as it was
            assert_eq!(y[2..5], [0.0, 0.0, 7.0]);
        }
    }
}
