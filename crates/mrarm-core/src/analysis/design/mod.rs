//! The damper designer (issue 12, the paper's method): from the forces the arm needs, the space
//! and the electrical limits, the geometry, coil and magnetic circuit of an MR damper, written as
//! a `[damperN]` table for a scenario. docs/design.md derives every step.
//!
//! One entry point for every front end: [`design`] takes a [`DesignInputs`] and returns a
//! [`DesignResult`] that holds either the [`Design`] (outputs, checks, force-velocity curves and
//! the TOML table) or the [`Infeasible`] verdict naming the binding constraint and by how much.

pub mod fields;
pub mod inputs;
pub mod magnetic;
pub mod report;
pub mod sizing;

pub use fields::{Field, FIELDS};
pub use inputs::{DesignInputs, DesignMode};
pub use report::{Check, Curve, Output, Status};
pub use sizing::{Candidate, Constraint};

use crate::error::SimResult;
use crate::scenario::DamperConfig;
use sizing::Context;

/// A damper that meets the targets in the space given.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    /// The sized candidate.
    pub candidate: Candidate,
    /// The damper table (what the TOML holds).
    pub config: DamperConfig,
    /// The `[damperN]` table as TOML text, with comments.
    pub table: String,
    /// The outputs: name, value and unit.
    pub outputs: Vec<Output>,
    /// The checks: pass or warn.
    pub checks: Vec<Check>,
    /// Steady force (or torque) against speed at 0, 25, 50, 75 and 100 % of the current limit.
    pub curves: Vec<Curve>,
    /// Predicted force at the design speed and full current [N or N m].
    pub on_force: f64,
    /// Predicted force at the design speed and 0 A [N or N m].
    pub off_force: f64,
}

/// Why no damper meets the targets.
#[derive(Clone, Debug, PartialEq)]
pub struct Infeasible {
    /// The constraint that binds: the largest excess of the candidate that comes closest.
    pub binding: Constraint,
    /// By how much it is exceeded, as a fraction (0.12 = 12 % over).
    pub excess: f64,
    /// What that candidate needs, and what is allowed (in the constraint's unit).
    pub needed: f64,
    /// The limit.
    pub allowed: f64,
    /// The unit of `needed` and `allowed`.
    pub unit: &'static str,
    /// Every constraint exceeded by that candidate, with its excess.
    pub exceeded: Vec<(Constraint, f64)>,
    /// The candidate that comes closest (for context).
    pub closest: Candidate,
}

impl Infeasible {
    /// One sentence: which constraint binds and by how much.
    pub fn message(&self) -> String {
        let others: Vec<String> = self
            .exceeded
            .iter()
            .filter(|(c, _)| *c != self.binding)
            .map(|(c, e)| {
                if e.is_finite() {
                    format!("{} {:+.1} %", c.name(), 100.0 * e)
                } else {
                    format!("{} (no finite size)", c.name())
                }
            })
            .collect();
        let mut s = if self.needed.is_finite() && self.excess.is_finite() {
            format!(
                "no damper meets the targets in the space given: {} binds, {} needed against {} allowed ({:+.1} %)",
                self.binding.name(),
                report::fmt_unit(self.needed, self.unit),
                report::fmt_unit(self.allowed, self.unit),
                100.0 * self.excess
            )
        } else {
            // the targets are out of reach of every size in this range, not just beyond a limit
            format!(
                "no damper meets the targets in the space given: {} binds, and no finite size meets them ({} allowed)",
                self.binding.name(),
                report::fmt_unit(self.allowed, self.unit),
            )
        };
        if !others.is_empty() {
            s.push_str(&format!("; also exceeded: {}", others.join(", ")));
        }
        s
    }
}

/// What [`design`] returns.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignResult {
    /// The inputs it was given.
    pub inputs: DesignInputs,
    /// The design, or why there is none.
    pub outcome: Result<Design, Infeasible>,
}

/// Sizes a damper. Bad inputs are errors naming the key; targets that cannot be met give an
/// [`Infeasible`] outcome, never a damper that misses them.
pub fn design(inputs: &DesignInputs) -> SimResult<DesignResult> {
    inputs.validate()?;
    let ctx = Context::new(inputs);
    let mut best: Option<Candidate> = None;
    let mut closest: Option<(f64, Candidate)> = None;
    for r in ctx.radii() {
        for h in ctx.fields() {
            let c = ctx.candidate(r, h);
            if c.feasible() {
                let better = match &best {
                    None => true,
                    Some(b) => {
                        let (vc, vb) = (c.volume(), b.volume());
                        vc < vb * (1.0 - 1e-9)
                            || (vc <= vb * (1.0 + 1e-9) && c.resistance < b.resistance)
                    }
                };
                if better {
                    best = Some(c);
                }
            } else if best.is_none() {
                let w = c.worst().1;
                if closest.as_ref().is_none_or(|(cw, _)| w < *cw) {
                    closest = Some((w, c));
                }
            }
        }
    }
    let outcome = match best {
        Some(c) => Ok(report::build(&ctx, c)),
        None => {
            let (_, c) = closest.expect("at least one candidate");
            let (binding, excess) = c.worst();
            let k = Constraint::ALL
                .iter()
                .position(|x| *x == binding)
                .expect("listed");
            let unit = match binding {
                Constraint::GapField => "A/m",
                Constraint::SteelSaturation => "T",
                Constraint::Diameter | Constraint::Length => "m",
                Constraint::TimeConstant => "s",
                Constraint::OffForce => inputs.force_unit(),
            };
            let exceeded = Constraint::ALL
                .iter()
                .zip(c.limits.iter())
                .filter(|(_, l)| l.excess() > 0.0)
                .map(|(k, l)| (*k, l.excess()))
                .collect();
            Err(Infeasible {
                binding,
                excess,
                needed: c.limits[k].value,
                allowed: c.limits[k].limit,
                unit,
                exceeded,
                closest: c,
            })
        }
    };
    Ok(DesignResult {
        inputs: inputs.clone(),
        outcome,
    })
}
