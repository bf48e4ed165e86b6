//! The exponential step of a plant that moves linearly: a robot on level road whose dampers hold
//! (their sliders below yield, [`crate::damper::Damper::holds_linearly`]) and whose contacts
//! all carry load. Its mechanical states then follow `f(y) = f(y_a) + J (y - y_a)` but for terms
//! of second order in how far the state moved from the anchor `y_a` (the pitch and the joints
//! in their sines, the Coriolis terms), and the step `y(t + h) = y + h phi1(h J) f(y)`
//! ([`crate::run::phi`]) is exact for the linear part: no stability limit and no numerical
//! damping of the pre-yield springs and the wheel hop, which RK4 at 2 ms damps by 0.14 % of
//! their amplitude a step. It costs one evaluation of `f`, the one the outputs need anyway, and
//! a matrix-vector product, where RK4 costs four evaluations.
//!
//! The dampers' temperatures and absorbed energies, whose rates are quadratic in the motion (the
//! heat) and which the mechanics barely feel over a step (the viscosity's drift), are not in `J`.
//! A temperature advances by its rate at the step's start, `T + h T'`; an absorbed energy by the
//! heat at the step's start, `h (R v - F_e e')`, never negative, and by the change of the energy
//! its pre-yield spring stores, exactly (so the damper never gives back more than the spring
//! held). Both errors stay bounded over a lightly damped swing, whose part of the heat averages
//! out, rather than growing.
//!
//! `J` comes from central differences of the right-hand side at the anchor; it serves while the
//! state stays near the anchor ([`NEAR_ANGLE`], [`NEAR_RATE`], [`NEAR_PITCH`],
//! [`NEAR_PITCH_RATE`], [`NEAR_TEMPERATURE`]) and the command and the step stay the same (docs/accuracy.md, "The held arm's exponential step").

use crate::damper::{DAMPER_SLOTS, SLOT_ENERGY, SLOT_TEMPERATURE};
use crate::plant::model::Model;
use crate::plant::{stage_rates, Probe};
use crate::run::phi::{phi1, Square, MAX_STRIDE};
use crate::state::{State, MAX_STATES};

/// Farthest the joint deviations may move from the anchor [rad] before the Jacobian is taken
/// again. The arm's mass matrix and the dampers' levers change with the joints by about their
/// own size per radian, so `J` is then within about 1e-4 of the state's: over a 2.5 s swing of the
/// arm's 43 rad/s mode a phase error of 5e-3 rad at most (a held arm moves by micro-radians).
pub const NEAR_ANGLE: f64 = 1e-4;

/// Farthest the hull pitch may move from the anchor [rad]: the pitch turns the arm's weight and
/// the hinge's path in the hull frame, terms that change `J` by about `m g l = 90 N m` per radian
/// on the default robot, 2e-4 of the shoulder's rotary stiffness (4000 N m/rad) and 1.5e-6 of a
/// held joint's (`c + k_p lever^2`) at this bound.
pub const NEAR_PITCH: f64 = 1e-2;

/// Farthest the joint rates may move from the anchor [rad/s]: their Coriolis and centripetal
/// terms, quadratic in them, change the joints' damping entries of `J` by about
/// `2 m l1 l2 dq = 0.04 N m s/rad` at this bound, under 1 % of the joints' damping (a held arm
/// swings by a few milliradians per second).
pub const NEAR_RATE: f64 = 1e-2;

/// Farthest the pitch rate may move from the anchor [rad/s]: its centripetal terms move the
/// hinge's acceleration by `2 |A| dtheta`, 0.07 m/s^2 per rad/s at this bound, beside the
/// contacts' and the springs' entries of 1e3 to 1e5 per second squared.
pub const NEAR_PITCH_RATE: f64 = 1e-1;

/// Farthest a damper's temperature may move from the anchor's [K]: its viscosity, which the
/// viscous entries of `J` carry, changes by 2.5 % per kelvin by default (`thermal`), so by
/// 0.25 % at this bound.
pub const NEAR_TEMPERATURE: f64 = 0.1;

/// Relative size of the central differences' steps [-] (of the component, or of its floor).
const DIFFERENCE: f64 = 1e-6;

/// A state component with the index of its column among the central differences.
type Indexed = (usize, usize);

/// A linearisation of a model's right-hand side at an anchor, for steps of one length.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearisation {
    /// The state the Jacobian was taken at.
    anchor: State,
    /// Step [s] the matrix is for.
    h: f64,
    /// The components in `J`: the mechanical states and the dampers' own (their currents and
    /// deflections), less any that neither moves nor moves another.
    linear: Vec<usize>,
    /// `linear` as runs of consecutive components: (first component, length), in order.
    runs: Vec<(usize, usize)>,
    /// The components left out of `J` as moving nothing and moved by nothing (an unused damper
    /// slot): they advance by their rates, which are constant.
    fixed: Vec<usize>,
    /// `h phi1(h J)` column by column (`m x m`, `m = linear.len()`), each column padded with
    /// zeros to `stride` entries: the step adds each column times one rate into an accumulator
    /// of that fixed length, which the compiler keeps in vector registers.
    phi: Vec<f64>,
    /// Length of each stored column, `m` rounded up to one of [`crate::run::phi::STRIDES`].
    stride: usize,
}

impl Linearisation {
    /// The Jacobian at `state` by central differences, and `h phi1(h J)` for steps of `h` [s];
    /// `None` when a difference is not finite.
    pub fn at(model: &Model, state: &State, h: f64) -> Option<Linearisation> {
        let lay = &model.layout;
        let n = lay.len;
        let slow: Vec<usize> = lay
            .damper
            .iter()
            .flat_map(|&o| [o + SLOT_TEMPERATURE, o + SLOT_ENERGY])
            .collect();
        let candidates: Vec<usize> = (0..n).filter(|i| !slow.contains(i)).collect();
        // column j of J for every component (rows), by central differences
        let mut probe = Probe::default();
        let (mut up, mut down) = ([0.0; MAX_STATES], [0.0; MAX_STATES]);
        let floors = floors(model);
        let mut columns = Vec::with_capacity(candidates.len());
        for &j in &candidates {
            let d = DIFFERENCE * state.y[j].abs().max(floors[j]);
            let mut y = state.y;
            y[j] = state.y[j] + d;
            stage_rates(model, state.t, &y, state.command, &mut up, &mut probe);
            y[j] = state.y[j] - d;
            stage_rates(model, state.t, &y, state.command, &mut down, &mut probe);
            let column: Vec<f64> = (0..n).map(|i| (up[i] - down[i]) / (2.0 * d)).collect();
            columns.push(column);
        }
        // a component whose row and column are zero (an unused damper slot) stays out of J;
        // each component with the index of its column among the differences
        let moves = |c: usize, i: usize| {
            columns[c].iter().any(|v| *v != 0.0) || columns.iter().any(|column| column[i] != 0.0)
        };
        let (linear, fixed): (Vec<Indexed>, Vec<Indexed>) = candidates
            .iter()
            .copied()
            .enumerate()
            .partition(|&(c, i)| moves(c, i));
        let m = linear.len();
        let mut hj = Square::zeros(m);
        for (cj, &(c, _)) in linear.iter().enumerate() {
            for (ci, &(_, i)) in linear.iter().enumerate() {
                hj.set(ci, cj, h * columns[c][i]);
            }
        }
        let phi = phi1(&hj)?;
        // columns padded as J's rows are
        let stride = hj.stride;
        let phi = (0..m * stride)
            .map(|k| {
                let (i, j) = (k % stride, k / stride);
                if i < m {
                    h * phi.at(i, j)
                } else {
                    0.0
                }
            })
            .collect();
        let linear: Vec<usize> = linear.into_iter().map(|(_, i)| i).collect();
        let fixed: Vec<usize> = fixed.into_iter().map(|(_, i)| i).collect();
        let mut runs: Vec<(usize, usize)> = Vec::new();
        for &i in &linear {
            match runs.last_mut() {
                Some((first, len)) if *first + *len == i => *len += 1,
                _ => runs.push((i, 1)),
            }
        }
        Some(Linearisation {
            anchor: *state,
            h,
            linear,
            runs,
            fixed,
            phi,
            stride,
        })
    }

    /// Whether this linearisation serves a step of `h` [s] from `state`: the same command and
    /// step, and the pitch, the joints, their rates and the dampers' temperatures near the
    /// anchor.
    pub fn serves(&self, model: &Model, state: &State, h: f64) -> bool {
        if state.command != self.anchor.command || (h - self.h).abs() > 1e-9 * self.h {
            return false;
        }
        let lay = &model.layout;
        let near = |i: usize, by: f64| (state.y[i] - self.anchor.y[i]).abs() <= by;
        let joints = near(lay.arm, NEAR_ANGLE)
            && near(lay.arm + 1, NEAR_ANGLE)
            && near(lay.arm + 2, NEAR_RATE)
            && near(lay.arm + 3, NEAR_RATE);
        let hull = lay.wheels == 0
            || (near(lay.hull + 1, NEAR_PITCH) && near(lay.hull_rate + 1, NEAR_PITCH_RATE));
        let warmth = lay
            .damper
            .iter()
            .all(|&o| near(o + SLOT_TEMPERATURE, NEAR_TEMPERATURE));
        joints && hull && warmth
    }

    /// Advances `y` by this linearisation's step, given its rates `dy` there and the evaluation
    /// `p` that gave them.
    pub fn step(
        &self,
        model: &Model,
        y: &mut [f64; MAX_STATES],
        dy: &[f64; MAX_STATES],
        p: &Probe,
    ) {
        let m = self.linear.len();
        // the rates of the components in J, one run of consecutive components at a time
        let mut rates = [0.0; MAX_STATES];
        let mut at = 0;
        for &(first, len) in &self.runs {
            rates[at..at + len].copy_from_slice(&dy[first..first + len]);
            at += len;
        }
        let lay = &model.layout;
        let stored = |y: &[f64; MAX_STATES], k: usize| {
            let o = lay.damper[k];
            model.dampers[k].stored_energy(&y[o..o + DAMPER_SLOTS])
        };
        let stored_before = [stored(y, 0), stored(y, 1)];
        let rates = &rates[..m];
        match self.stride {
            8 => self.add_products::<8>(y, rates),
            16 => self.add_products::<16>(y, rates),
            24 => self.add_products::<24>(y, rates),
            32 => self.add_products::<32>(y, rates),
            _ => self.add_products::<MAX_STRIDE>(y, rates),
        }
        for &i in &self.fixed {
            y[i] += self.h * dy[i];
        }
        for (k, &o) in lay.damper.iter().enumerate() {
            // the heat by its rate at the step's start; the absorbed energy as that heat (never
            // negative) and what the pre-yield spring took or gave back, exactly
            y[o + SLOT_TEMPERATURE] += self.h * dy[o + SLOT_TEMPERATURE];
            y[o + SLOT_ENERGY] +=
                self.h * p.damper[k].dissipated + (stored(y, k) - stored_before[k]);
        }
    }

    /// Adds `h phi1(h J) rates` to the components of `y` in J, for columns of `P` entries.
    #[inline(always)]
    fn add_products<const P: usize>(&self, y: &mut [f64; MAX_STATES], rates: &[f64]) {
        let sum = accumulate::<P>(&self.phi, rates);
        let mut at = 0;
        for &(first, len) in &self.runs {
            for (yi, s) in y[first..first + len].iter_mut().zip(&sum[at..at + len]) {
                *yi += s;
            }
            at += len;
        }
    }

    /// How many components the Jacobian has (the rest advance by their rates).
    pub fn size(&self) -> usize {
        self.linear.len()
    }
}

/// `sum_j rates[j] phi[.., j]` for columns of `P` entries: the accumulator's fixed length lets
/// the compiler unroll the inner loop and keep it in registers (the same sums, term by term in
/// the same order, as a loop of any length).
#[inline(always)]
fn accumulate<const P: usize>(phi: &[f64], rates: &[f64]) -> [f64; P] {
    let mut sum = [0.0; P];
    for (column, &d) in phi.chunks_exact(P).zip(rates) {
        for (s, p) in sum.iter_mut().zip(column) {
            *s += p * d;
        }
    }
    sum
}

/// The smallest scale of each state component that its difference step is taken of: a
/// millimetre, a milliradian, a millimetre or milliradian per second for the mechanical states,
/// an ampere for a damper's current and a micrometre for its elastic deflection.
fn floors(model: &Model) -> [f64; MAX_STATES] {
    let lay = &model.layout;
    let mut f = [1e-3; MAX_STATES];
    for &o in &lay.damper {
        f[o..o + DAMPER_SLOTS].copy_from_slice(&[1.0, 1.0, 1.0, 1e-6, 1e-6]);
    }
    f
}
