//! The sizing itself: for each candidate radius (piston or drum) and gap field, the gap that
//! keeps the off-state force within its target, the pole length that gives the on-state force,
//! then the magnetic circuit, the coil and the envelope; every constraint's excess is kept, so
//! that the best feasible candidate can be chosen, or the binding constraint named.
//!
//! The force laws are the simulator's own ([`Bingham`], [`RotaryShear`]), so a designed damper
//! behaves on the rig exactly as sized.

use super::inputs::{DesignInputs, DesignMode};
use super::magnetic::{BhCurve, Circuit, CircuitState};
use crate::damper::bingham::Bingham;
use crate::damper::fluid::Fluid;
use crate::damper::rotary_shear::RotaryShear;
use crate::damper::thermal::Thermal;
use crate::numerics::math::Libm;
use std::f64::consts::PI;

/// Resistivity of copper at 20 degC [ohm m] and its temperature coefficient [1/K].
const COPPER: (f64, f64) = (1.72e-8, 0.00393);
/// Smallest coil depth, coil width and wall thickness [m].
const MIN_DEPTH: f64 = 1e-3;
/// Smallest pole length (both poles) [m].
const MIN_POLES: f64 = 2e-3;
/// Allowed hoop stress of the cylinder wall [Pa] (low-carbon steel with a safety factor).
const WALL_STRESS: f64 = 100e6;
/// Grid step of the radius [m]; gaps and pole lengths are rounded up to [`ROUND`].
const RADIUS_STEP: f64 = 1e-4;
/// Rounding of gaps and pole lengths [m].
const ROUND: f64 = 1e-5;
/// The off-state force is aimed this far below its target, so that rounding cannot cross it.
const OFF_MARGIN: f64 = 0.995;
/// Regularisation of sign(v) used in the written table ([m/s] valve, [rad/s] rotary).
pub const SMOOTH: [f64; 2] = [0.001, 0.005];

/// A constraint that can bind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Constraint {
    /// The gap field needed exceeds the field limit (the fluid's saturation).
    GapField,
    /// The steel (core) cannot carry the flux below its saturation limit in the space left.
    SteelSaturation,
    /// The body is wider than the outer diameter allows.
    Diameter,
    /// The body is longer than the length allows.
    Length,
    /// The coil's time constant L/R exceeds the response limit.
    TimeConstant,
    /// Even the largest gap leaves the off-state force above its target (dynamic range).
    OffForce,
}

impl Constraint {
    /// All constraints, in report order.
    pub const ALL: [Constraint; 6] = [
        Constraint::GapField,
        Constraint::SteelSaturation,
        Constraint::Diameter,
        Constraint::Length,
        Constraint::TimeConstant,
        Constraint::OffForce,
    ];

    /// Human name.
    pub fn name(self) -> &'static str {
        match self {
            Constraint::GapField => "gap field saturation",
            Constraint::SteelSaturation => "steel saturation",
            Constraint::Diameter => "space: outer diameter",
            Constraint::Length => "space: length",
            Constraint::TimeConstant => "coil time constant",
            Constraint::OffForce => "off-state force (largest gap)",
        }
    }
}

/// Value and limit of one constraint at a candidate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// What the candidate needs.
    pub value: f64,
    /// What is allowed.
    pub limit: f64,
}

impl Limit {
    /// Relative excess `value / limit - 1`, 0 when within.
    pub fn excess(&self) -> f64 {
        (self.value / self.limit - 1.0).max(0.0)
    }
}

/// One sized candidate.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// Piston or drum radius `r1` [m].
    pub radius: f64,
    /// Rod radius [m] (0 for rotary).
    pub rod_radius: f64,
    /// Gap `h` [m].
    pub gap: f64,
    /// Active pole length (both poles) `L_g` [m].
    pub pole_length: f64,
    /// Gap field at full current [A/m].
    pub field: f64,
    /// Effective turns of the model's field law `H = N I / (2 h)` [-].
    pub effective_turns: f64,
    /// Turns of the coil, with the steel's share of the mmf [-].
    pub coil_turns: f64,
    /// Core radius [m].
    pub core_radius: f64,
    /// Coil width [m].
    pub coil_width: f64,
    /// Copper wire diameter [m].
    pub wire_diameter: f64,
    /// Coil resistance at the design temperature [ohm].
    pub resistance: f64,
    /// Secant inductance at full current `N Phi / I` [H].
    pub inductance: f64,
    /// Wall (housing) thickness [m].
    pub wall: f64,
    /// Outer diameter of the body [m].
    pub outer_diameter: f64,
    /// Length of the body [m].
    pub body_length: f64,
    /// Current density in the copper [A/m^2].
    pub current_density: f64,
    /// Magnetic circuit at full current.
    pub circuit: CircuitState,
    /// Constraints, in [`Constraint::ALL`] order.
    pub limits: [Limit; 6],
}

impl Candidate {
    /// Whether every constraint holds.
    pub fn feasible(&self) -> bool {
        self.limits.iter().all(|l| l.excess() == 0.0)
    }

    /// The largest relative excess and its constraint.
    pub fn worst(&self) -> (Constraint, f64) {
        let mut worst = (Constraint::ALL[0], self.limits[0].excess());
        for (k, l) in self.limits.iter().enumerate() {
            if l.excess() > worst.1 {
                worst = (Constraint::ALL[k], l.excess());
            }
        }
        worst
    }

    /// Time constant `L / R` [s].
    pub fn time_constant(&self) -> f64 {
        self.inductance / self.resistance
    }

    /// Envelope volume [m^3] (what the choice minimises).
    pub fn volume(&self) -> f64 {
        PI * (0.5 * self.outer_diameter).powi(2) * self.body_length
    }
}

/// What does not change between candidates.
pub struct Context<'a> {
    /// The inputs.
    pub inputs: &'a DesignInputs,
    /// The fluid.
    pub fluid: Fluid,
    /// Fluid viscosity at the design temperature [Pa s].
    pub eta: f64,
    /// Magnetisation of the fluid and of the steel.
    pub curves: (BhCurve, BhCurve),
    /// Copper resistivity at the design temperature [ohm m].
    pub resistivity: f64,
}

impl<'a> Context<'a> {
    /// From validated inputs.
    pub fn new(inputs: &'a DesignInputs) -> Context<'a> {
        let fluid = Fluid::by_name(&inputs.fluid).expect("validated fluid");
        let eta = fluid.viscosity_40 * Thermal::default().viscosity_factor(inputs.temperature);
        Context {
            inputs,
            eta,
            curves: (BhCurve::fluid(fluid.volume_fraction), BhCurve::steel()),
            fluid,
            resistivity: COPPER.0 * (1.0 + COPPER.1 * (inputs.temperature - 20.0)),
        }
    }

    fn smooth(&self) -> f64 {
        match self.inputs.mode {
            DesignMode::Valve => SMOOTH[0],
            DesignMode::RotaryShear => SMOOTH[1],
        }
    }

    /// The simulator's force law per metre of pole length at radius `r`, rod `rod`, gap `h` and
    /// field `field`: `(viscous part at the design speed, yield part at the design speed)` [N/m
    /// or N m/m]; both scale with the pole length.
    pub fn unit_forces(&self, r: f64, rod: f64, h: f64, field: f64) -> (f64, f64) {
        let v = self.inputs.design_speed;
        let tau = self.fluid.yield_stress(field);
        match self.inputs.mode {
            DesignMode::Valve => {
                let b = self.bingham(r, rod, h, 1.0, 1.0);
                (
                    b.viscous_coefficient(self.eta) * v,
                    b.yield_force(v, self.eta, tau) * (v / self.smooth()).ltanh(),
                )
            }
            DesignMode::RotaryShear => {
                let rs = self.rotary(r, h, 1.0, 1.0);
                (
                    rs.viscous_coefficient(self.eta) * v,
                    rs.yield_arm() * tau * (v / self.smooth()).ltanh(),
                )
            }
        }
    }

    /// A valve-mode damper of this geometry (the simulator's struct).
    pub fn bingham(&self, r: f64, rod: f64, h: f64, poles: f64, turns: f64) -> Bingham {
        Bingham {
            piston_radius: r,
            rod_radius: rod,
            gap: h,
            pole_length: poles,
            turns,
            field_max: 3.0e5_f64.max(self.inputs.field_limit * 1.5),
            fluid: self.fluid.clone(),
            seal_friction: self.inputs.seal_friction,
            smooth_velocity: SMOOTH[0],
            preyield_stiffness: crate::damper::bingham::PREYIELD_STIFFNESS,
            response_time: 0.0,
            coil_resistance: 1.0,
        }
    }

    /// A rotary drum damper of this geometry (the simulator's struct).
    pub fn rotary(&self, r: f64, h: f64, length: f64, turns: f64) -> RotaryShear {
        RotaryShear {
            shear_geometry: crate::damper::rotary_shear::RotaryGeometry::Drum,
            shear_radius: r,
            shear_inner_radius: 0.0,
            shear_length: length,
            shear_gap: h,
            shear_faces: 1.0,
            shear_turns: turns,
            shear_field_max: 3.0e5_f64.max(self.inputs.field_limit * 1.5),
            shear_fluid: self.fluid.clone(),
            shear_response_time: 0.0,
            friction_torque: self.inputs.seal_friction,
            smooth_rate: SMOOTH[1],
            coil_resistance: 1.0,
        }
    }

    /// Pole length [m] that gives the on-state target, and the off-state force [N or N m], for
    /// radius `r`, gap `h` and field `field`.
    fn poles_and_off(&self, r: f64, rod: f64, h: f64, field: f64) -> (f64, f64) {
        let inp = self.inputs;
        let friction = inp.seal_friction * (inp.design_speed / self.smooth()).ltanh();
        let (visc, yld) = self.unit_forces(r, rod, h, field);
        let poles = (inp.on_force - friction) / (visc + yld);
        (poles, self.off_force(poles, visc))
    }

    /// Off-state force [N or N m] at the off-state speed, for pole length `poles` and viscous
    /// force per metre of pole at the design speed `visc` (the viscous force is linear in speed).
    fn off_force(&self, poles: f64, visc: f64) -> f64 {
        let inp = self.inputs;
        let v = inp.off_speed.unwrap_or(inp.design_speed);
        poles * visc * v / inp.design_speed + inp.seal_friction * (v / self.smooth()).ltanh()
    }

    /// Sizes one candidate at radius `r` [m] and gap field `field` [A/m].
    pub fn candidate(&self, r: f64, field: f64) -> Candidate {
        let inp = self.inputs;
        let valve = inp.mode == DesignMode::Valve;
        let rod = if valve { inp.rod_ratio * r } else { 0.0 };
        // the gap: the smallest one whose off-state force is within the target (the off-state
        // force falls as the gap grows, with the poles lengthened to keep the on-state force)
        let target = OFF_MARGIN * inp.off_force;
        let off_at = |h: f64| self.poles_and_off(r, rod, h, field).1;
        let mut h = if off_at(inp.gap_min) <= target {
            inp.gap_min
        } else if off_at(inp.gap_max) > target {
            inp.gap_max
        } else {
            let (mut lo, mut hi) = (inp.gap_min, inp.gap_max);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if off_at(mid) > target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            hi
        };
        h = ((h / ROUND).ceil() * ROUND).min(inp.gap_max);
        // effective turns rounded down to 0.1, then the field they give
        let effective_turns = ((2.0 * h * field / inp.i_max) * 10.0).floor() / 10.0;
        let field = effective_turns * inp.i_max / (2.0 * h);
        let (poles, _) = self.poles_and_off(r, rod, h, field);
        let poles = ((poles.max(MIN_POLES) / ROUND).ceil()) * ROUND;
        let off = self.off_force(poles, self.unit_forces(r, rod, h, field).0);

        // magnetic circuit: core sized for the flux at the steel limit, coil in the groove
        let (fluid_bh, steel_bh) = self.curves;
        let gap_radius = r + 0.5 * h;
        let pole = 0.5 * poles;
        let b_gap = fluid_bh.flux_density(field);
        let flux = b_gap * 2.0 * PI * gap_radius * pole;
        let b_max = inp.steel_flux_max;
        let core_needed = (flux / (PI * b_max)).sqrt().max(b_gap * gap_radius / b_max);
        let core_radius = core_needed.min(r - MIN_DEPTH).max(0.2 * r);
        let depth = r - core_radius;
        let bore = r + h;
        let pressure = if valve {
            inp.on_force / (PI * (r * r - rod * rod))
        } else {
            0.0
        };
        let wall = ((bore * bore + flux / (PI * b_max)).sqrt() - bore)
            .max(pressure * bore / WALL_STRESS)
            .max(MIN_DEPTH);
        let return_area = PI * ((bore + wall).powi(2) - bore * bore);
        let turn_length = PI * (r + core_radius);
        let mut coil_width = MIN_DEPTH;
        let mut circuit;
        let mut turns;
        let mut area;
        let mut iterations = 0;
        loop {
            circuit = Circuit {
                gap_radius,
                gap: h,
                pole,
                core_radius,
                groove_radius: r,
                coil_width,
                return_area,
            }
            .at(field, &fluid_bh, &steel_bh);
            turns = ((circuit.mmf_gap + circuit.mmf_steel) / inp.i_max).ceil();
            // winding window: the supply must drive i_max (R <= U / I) within the current density
            area = (self.resistivity * turns * turns * turn_length * inp.i_max
                / (inp.fill_factor * inp.supply_voltage))
                .max(turns * inp.i_max / (inp.fill_factor * inp.current_density_max));
            let width = (area / depth).max(MIN_DEPTH);
            iterations += 1;
            if (width - coil_width).abs() <= 1e-7 || iterations >= 30 {
                coil_width = width;
                break;
            }
            coil_width = width;
        }
        let copper = inp.fill_factor * area;
        let wire_diameter = (4.0 * copper / (PI * turns)).sqrt();
        let resistance = self.resistivity * turns * turns * turn_length / copper;
        let inductance = turns * circuit.flux / inp.i_max;
        let outer_diameter = 2.0 * (bore + wall);
        let body_length =
            poles + coil_width + inp.end_length + if valve { inp.stroke } else { 0.0 };
        let limits = [
            Limit {
                value: field,
                limit: inp.field_limit,
            },
            Limit {
                value: circuit.steel_max(),
                limit: b_max * (1.0 + 1e-9),
            },
            Limit {
                value: outer_diameter,
                limit: inp.outer_diameter,
            },
            Limit {
                value: body_length,
                limit: inp.length,
            },
            Limit {
                value: inductance / resistance,
                limit: inp.response_max,
            },
            Limit {
                value: off,
                limit: inp.off_force,
            },
        ];
        Candidate {
            radius: r,
            rod_radius: rod,
            gap: h,
            pole_length: poles,
            field,
            effective_turns,
            coil_turns: turns,
            core_radius,
            coil_width,
            wire_diameter,
            resistance,
            inductance,
            wall,
            outer_diameter,
            body_length,
            current_density: turns * inp.i_max / copper,
            circuit,
            limits,
        }
    }

    /// Candidate radii [m]: from 3 mm (valve) or 5 mm (rotary) to what the outer diameter allows
    /// with the smallest gap and wall, on a 0.1 mm grid (at most 400 of them).
    pub fn radii(&self) -> Vec<f64> {
        let inp = self.inputs;
        let lo = if inp.mode == DesignMode::Valve {
            3e-3
        } else {
            5e-3
        };
        // a little beyond the space, so that an infeasible diameter can be measured
        let hi = (0.5 * inp.outer_diameter - inp.gap_min - MIN_DEPTH).max(lo) * 1.25;
        let n = ((hi - lo) / RADIUS_STEP).ceil().max(1.0);
        let step = ((hi - lo) / n.min(400.0) / RADIUS_STEP).ceil() * RADIUS_STEP;
        let mut out = vec![];
        let mut r = lo;
        while r <= hi + 1e-12 {
            out.push((r / RADIUS_STEP).round() * RADIUS_STEP);
            r += step;
        }
        out
    }

    /// Candidate gap fields [A/m]: 25 % to 150 % of the field limit in 5 % steps (those above the
    /// limit only measure by how much the field would have to exceed it).
    pub fn fields(&self) -> Vec<f64> {
        (5..=30)
            .map(|k| self.inputs.field_limit * k as f64 / 20.0)
            .collect()
    }
}
