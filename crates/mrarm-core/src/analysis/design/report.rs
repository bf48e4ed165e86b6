//! From a sized candidate to what the user reads: the damper table (and its TOML), the outputs
//! with their units, the checks and the force-velocity curves.

use super::inputs::DesignMode;
use super::sizing::{Candidate, Context, SMOOTH};
use super::Design;
use crate::damper::bingham::Bingham;
use crate::damper::rotary_shear::{RotaryGeometry, RotaryShear};
use crate::damper::thermal::Thermal;
use crate::damper::{Damper, DamperKind};
use crate::numerics::format::significant;
use crate::numerics::math::round_sig;
use crate::scenario::DamperConfig;
use serde::Serialize;
use std::fmt::Write as _;

/// One output of the design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Output {
    /// What it is.
    pub name: &'static str,
    /// Its value, in `unit`.
    pub value: f64,
    /// Unit of `value` (display units: mm, mH, ms, kA/m where that reads better).
    pub unit: &'static str,
}

/// Outcome of a check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Within its limit with margin.
    Pass,
    /// Within the hard limit, but worth a look.
    Warn,
}

/// One check of the design against a limit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// What is checked.
    pub name: &'static str,
    /// Pass or warn.
    pub status: Status,
    /// The numbers: value against limit.
    pub detail: String,
}

/// Steady force (or torque) against speed at one current.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Coil current [A].
    pub current: f64,
    /// `[speed, force]` pairs [m/s, N] or [rad/s, N m].
    pub points: Vec<[f64; 2]>,
}

/// Significant digits of the designer's figures (its outputs and its messages).
pub const DIGITS: usize = 4;

/// A figure as the designer prints it: [`DIGITS`] significant digits ([`significant`]).
pub fn short(v: f64) -> String {
    significant(v, DIGITS)
}

/// A number in the SI unit `unit`, for messages: lengths in mm, fields in kA/m, times in ms, the
/// rest as given, in [`DIGITS`] significant digits.
pub fn fmt_unit(v: f64, unit: &str) -> String {
    let (v, unit) = match unit {
        "m" => (v * 1e3, "mm"),
        "A/m" => (v / 1e3, "kA/m"),
        "s" => (v * 1e3, "ms"),
        _ => (v, unit),
    };
    format!("{} {unit}", short(v))
}

/// The damper table of a candidate.
pub fn config(ctx: &Context, c: &Candidate) -> DamperConfig {
    let inp = ctx.inputs;
    let base = if inp.damper == 2 {
        DamperConfig::damper2_default()
    } else {
        DamperConfig::default()
    };
    let field_max = 3.0e5_f64.max(round_sig(1.5 * inp.field_limit, 3));
    let response_time = round_sig(c.time_constant(), 4).min(0.040);
    let coil_resistance = round_sig(c.resistance, 4);
    let clean = |x: f64| round_sig(x, 6);
    let kind = match inp.mode {
        DesignMode::Valve => DamperKind::Bingham(Bingham {
            piston_radius: clean(c.radius),
            rod_radius: clean(c.rod_radius),
            gap: clean(c.gap),
            pole_length: clean(c.pole_length),
            turns: clean(c.effective_turns),
            field_max,
            fluid: ctx.fluid.clone(),
            response_time,
            seal_friction: inp.seal_friction,
            smooth_velocity: SMOOTH[0],
            preyield_stiffness: crate::damper::bingham::PREYIELD_STIFFNESS,
            coil_resistance,
        }),
        DesignMode::RotaryShear => DamperKind::RotaryShear(RotaryShear {
            shear_geometry: RotaryGeometry::Drum,
            shear_radius: clean(c.radius),
            shear_inner_radius: 0.0,
            shear_length: clean(c.pole_length),
            shear_gap: clean(c.gap),
            shear_faces: 1.0,
            shear_turns: clean(c.effective_turns),
            shear_field_max: field_max,
            shear_fluid: ctx.fluid.clone(),
            shear_response_time: response_time,
            friction_torque: inp.seal_friction,
            smooth_rate: SMOOTH[1],
            coil_resistance,
        }),
    };
    DamperConfig {
        mount: base.mount,
        damper: Damper {
            kind,
            thermal: Thermal {
                ambient: inp.temperature,
                ..base.damper.thermal
            },
        },
    }
}

/// The `[damperN]` table as TOML, with a comment that says what it was sized for.
pub fn table(ctx: &Context, d: &DamperConfig, c: &Candidate) -> String {
    let inp = ctx.inputs;
    let (f, s) = (inp.force_unit(), inp.speed_unit());
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Sized by `mrarm design`: at least {} {f} at {} A and at most {} {f} at 0 A, at {} {s} \
         and {} degC.",
        inp.on_force, inp.i_max, inp.off_force, inp.design_speed, inp.temperature
    );
    let _ = writeln!(
        t,
        "# Coil: {} turns of {:.3} mm copper wire; the table's turns are the effective number of \
         the model's H = N I / (2 h) (the steel takes the rest of the ampere-turns).",
        c.coil_turns,
        c.wire_diameter * 1e3
    );
    if inp.mode == DesignMode::RotaryShear {
        let _ = writeln!(
            t,
            "# A rotary damper acts on the joint itself: the mounting keys are unused."
        );
    }
    // the model first, then the other keys in the order the table writer gives them
    let mut keys = d.to_table();
    let model = keys.remove("model");
    let _ = writeln!(t, "[damper{}]", inp.damper);
    if let Some(m) = model {
        let _ = writeln!(t, "model = {m}");
    }
    t.push_str(&toml::to_string(&keys).unwrap_or_default());
    t
}

/// Builds the design from the chosen candidate.
pub fn build(ctx: &Context, c: Candidate) -> Design {
    let cfg = config(ctx, &c);
    let damper = cfg.damper.clone();
    let fig = Figures::of(ctx, &c, &damper);
    let table = table(ctx, &cfg, &c);
    let mut outputs = geometry_outputs(ctx, &c);
    outputs.extend(coil_outputs(ctx, &c, &cfg));
    outputs.extend(field_and_force_outputs(ctx, &c, &fig));
    let regime = yang_regime(&damper, ctx.inputs.design_speed, fig.t, fig.tau_y);
    outputs.extend(regime.iter().flat_map(Regime::outputs));
    let checks = checks(ctx, &c, &fig, regime.as_ref());
    let curves = curves(&damper, ctx.inputs.design_speed, fig.t, ctx.inputs.i_max);
    Design {
        candidate: c,
        config: cfg,
        table,
        outputs,
        checks,
        curves,
        on_force: fig.on,
        off_force: fig.off,
    }
}

/// The forces and fluid figures of a sized damper that its outputs and checks both read.
struct Figures {
    /// Design temperature [degC].
    t: f64,
    /// Force at the design speed and full current [N or N m].
    on: f64,
    /// Force at the off-state speed and 0 A [N or N m].
    off: f64,
    /// Force at full current over the force at 0 A, both at the design speed [-].
    range: f64,
    /// Yield stress at full current [Pa].
    tau_y: f64,
    /// The steel's share of the ampere-turns [-].
    share: f64,
}

impl Figures {
    /// The figures of candidate `c`, built as `damper`.
    fn of(ctx: &Context, c: &Candidate, damper: &Damper) -> Figures {
        let inp = ctx.inputs;
        let (v, t) = (inp.design_speed, inp.temperature);
        let on = damper.steady_force(v, inp.i_max, t);
        let v_off = inp.off_speed.unwrap_or(v);
        Figures {
            t,
            on,
            off: damper.steady_force(v_off, 0.0, t),
            range: on / damper.steady_force(v, 0.0, t),
            tau_y: ctx.fluid.yield_stress(c.field),
            share: c.circuit.mmf_steel / (c.circuit.mmf_steel + c.circuit.mmf_gap),
        }
    }
}

/// An output named `name`, of `value` in `unit`.
fn output(name: &'static str, value: f64, unit: &'static str) -> Output {
    Output { name, value, unit }
}

/// The body's dimensions [mm]: the piston (or drum), the gap, the poles, the rod of a valve,
/// the core, the coil, the wall and the whole body.
fn geometry_outputs(ctx: &Context, c: &Candidate) -> Vec<Output> {
    let valve = ctx.inputs.mode == DesignMode::Valve;
    let (radius_name, length_name) = if valve {
        ("piston radius r1", "pole length Lg (both poles)")
    } else {
        ("drum radius R", "active drum length (both poles)")
    };
    let mut outputs = vec![
        output(radius_name, c.radius * 1e3, "mm"),
        output("gap h", c.gap * 1e3, "mm"),
        output(length_name, c.pole_length * 1e3, "mm"),
    ];
    if valve {
        outputs.push(output("rod radius", c.rod_radius * 1e3, "mm"));
    }
    outputs.extend([
        output("core radius", c.core_radius * 1e3, "mm"),
        output("coil width", c.coil_width * 1e3, "mm"),
        output("wall thickness", c.wall * 1e3, "mm"),
        output("outer diameter", c.outer_diameter * 1e3, "mm"),
        output("body length", c.body_length * 1e3, "mm"),
    ]);
    outputs
}

/// The coil: its turns (wound and in the table), wire, resistance, inductance, time constant,
/// power at full current and current density.
fn coil_outputs(ctx: &Context, c: &Candidate, cfg: &DamperConfig) -> [Output; 8] {
    let i_max = ctx.inputs.i_max;
    [
        output("coil turns", c.coil_turns, ""),
        output("effective turns (table)", cfg_turns(cfg), ""),
        output("wire diameter (bare copper)", c.wire_diameter * 1e3, "mm"),
        output("coil resistance", c.resistance, "ohm"),
        output("coil inductance (N Phi / I)", c.inductance * 1e3, "mH"),
        output("coil time constant L/R", c.time_constant() * 1e3, "ms"),
        output(
            "coil power at full current",
            c.resistance * i_max * i_max,
            "W",
        ),
        output("current density", c.current_density / 1e6, "A/mm^2"),
    ]
}

/// The gap's field, the fluid's yield stress and the flux densities at full current, and the
/// forces on and off with their ratio.
fn field_and_force_outputs(ctx: &Context, c: &Candidate, fig: &Figures) -> [Output; 7] {
    let f = ctx.inputs.force_unit();
    [
        output("gap field at full current", c.field / 1e3, "kA/m"),
        output("yield stress at full current", fig.tau_y / 1e3, "kPa"),
        output("gap flux density", c.circuit.gap_flux_density, "T"),
        output("steel flux density (highest)", c.circuit.steel_max(), "T"),
        output("force at full current", fig.on, f),
        output("force at 0 A (off-state speed)", fig.off, f),
        output(
            "dynamic range (on / off at the design speed)",
            fig.range,
            "",
        ),
    ]
}

/// The regime of the Yang coefficient (eq. 18) of a valve at its design speed and temperature.
struct Regime {
    /// The Yang coefficient c [-].
    c_coef: f64,
    /// The plastic pressure drop over the viscous one [-].
    ratio: f64,
}

/// The regime of the Yang coefficient (eq. 18) of a valve `damper` at the design speed `v`
/// [m/s] and temperature `t` [degC], with the yield stress `tau_y` [Pa] at full current (none
/// for a rotary damper): the physical limits are c -> 3 when the viscous drop dominates and
/// c -> 2 when the plastic drop dominates (Buckingham-Reiner slot flow).
fn yang_regime(damper: &Damper, v: f64, t: f64, tau_y: f64) -> Option<Regime> {
    let DamperKind::Bingham(b) = &damper.kind else {
        return None;
    };
    let eta = b.fluid.viscosity_40 * damper.thermal.viscosity_factor(t);
    let q = b.area() * v;
    let dp_eta = b.viscous_coefficient(eta) * v / b.area();
    let c_coef = b.yang_coefficient(q, eta, tau_y);
    let dp_tau = c_coef * tau_y * b.pole_length / b.gap;
    Some(Regime {
        c_coef,
        ratio: dp_tau / dp_eta,
    })
}

impl Regime {
    /// The coefficient and the ratio of the pressure drops, as outputs.
    fn outputs(&self) -> [Output; 2] {
        [
            output("Yang coefficient c (eq. 18)", self.c_coef, ""),
            output("dP_tau / dP_eta", self.ratio, ""),
        ]
    }

    /// What the check says: the ratio of the drops, which limit it is near, and c.
    fn detail(&self) -> String {
        let (ratio, c_coef) = (self.ratio, self.c_coef);
        let word = if ratio >= 10.0 {
            "plastic drop dominates, c near 2"
        } else if ratio <= 0.1 {
            "viscous drop dominates, c near 3"
        } else {
            "between the limits"
        };
        format!("dP_tau / dP_eta = {ratio:.1}: {word} (c = {c_coef:.3})")
    }
}

/// A check named `name` that passes, or warns where `warn`, with the numbers in `detail`.
fn check(name: &'static str, warn: bool, detail: String) -> Check {
    Check {
        name,
        status: if warn { Status::Warn } else { Status::Pass },
        detail,
    }
}

/// The checks of candidate `c` against the targets and limits, in the order the designer
/// prints them: the forces, the magnetic circuit, the coil, the space, the dynamic range and,
/// for a valve, the `regime` of the Yang coefficient.
fn checks(ctx: &Context, c: &Candidate, fig: &Figures, regime: Option<&Regime>) -> Vec<Check> {
    let inp = ctx.inputs;
    let f = inp.force_unit();
    let (on, off, range) = (fig.on, fig.off, fig.range);
    let mut checks = vec![
        check(
            "force at full current >= target",
            false,
            format!("{on:.2} {f} >= {} {f}", inp.on_force),
        ),
        check(
            "force at 0 A <= target",
            false,
            format!("{off:.2} {f} <= {} {f}", inp.off_force),
        ),
    ];
    checks.extend(magnetic_checks(ctx, c, fig));
    checks.extend(coil_checks(ctx, c));
    checks.push(check(
        "fits the space",
        false,
        format!(
            "diameter {:.1} mm <= {:.1} mm, length {:.1} mm <= {:.1} mm",
            c.outer_diameter * 1e3,
            inp.outer_diameter * 1e3,
            c.body_length * 1e3,
            inp.length * 1e3
        ),
    ));
    checks.push(check(
        "dynamic range",
        range < 3.0,
        format!("{range:.1} (on / off at the design speed)"),
    ));
    if let Some(r) = regime {
        checks.push(check("regime of c (eq. 18)", false, r.detail()));
    }
    checks
}

/// The magnetic circuit's checks: the gap's field against the fluid's saturation, the steel's
/// flux density and the steel's share of the ampere-turns.
fn magnetic_checks(ctx: &Context, c: &Candidate, fig: &Figures) -> [Check; 3] {
    let inp = ctx.inputs;
    let (tau_y, share) = (fig.tau_y, fig.share);
    let steel = c.circuit.steel_max();
    [
        check(
            "gap field against the fluid's saturation",
            tau_y > 0.95 * ctx.fluid.tau_saturation(),
            format!(
                "{:.0} kA/m <= {:.0} kA/m; tau_y {:.1} kPa = {:.0} % of saturation",
                c.field / 1e3,
                inp.field_limit / 1e3,
                tau_y / 1e3,
                100.0 * tau_y / ctx.fluid.tau_saturation()
            ),
        ),
        check(
            "steel flux density",
            steel > 1.6,
            format!(
                "{steel:.2} T <= {} T (low-carbon steel saturates above about 1.6 T)",
                inp.steel_flux_max
            ),
        ),
        check(
            "steel's share of the ampere-turns",
            share > 0.3,
            format!(
                "{:.0} % (the model's field law H = N I / (2 h) uses the effective turns; above about 30 % the field at part current is less linear in I)",
                100.0 * share
            ),
        ),
    ]
}

/// The coil's checks: its time constant against the paper's response time, the supply
/// voltage against what full current needs, and the current density.
fn coil_checks(ctx: &Context, c: &Candidate) -> [Check; 3] {
    let inp = ctx.inputs;
    [
        check(
            "coil time constant against the paper's 40 ms",
            c.time_constant() > 0.8 * inp.response_max,
            format!(
                "{:.1} ms <= {:.1} ms",
                c.time_constant() * 1e3,
                inp.response_max * 1e3
            ),
        ),
        check(
            "supply voltage drives full current",
            false,
            format!(
                "{:.2} V <= {} V",
                c.resistance * inp.i_max,
                inp.supply_voltage
            ),
        ),
        check(
            "current density",
            c.current_density > 6.001e6,
            format!(
                "{:.1} A/mm^2 <= {:.1} A/mm^2 (continuous duty above about 6 A/mm^2 heats the coil)",
                c.current_density / 1e6,
                inp.current_density_max / 1e6
            ),
        ),
    ]
}

/// Steady force (or torque) against speed, from 0 to twice the design speed `v` [m/s or
/// rad/s] at the temperature `t` [degC], at 0, 25, 50, 75 and 100 % of `i_max` [A].
fn curves(damper: &Damper, v: f64, t: f64, i_max: f64) -> Vec<Curve> {
    let currents = [0.0, 0.25, 0.5, 0.75, 1.0].map(|k| k * i_max);
    currents
        .iter()
        .map(|&i| Curve {
            current: i,
            points: (0..=40)
                .map(|j| {
                    let s = 2.0 * v * j as f64 / 40.0;
                    [s, damper.steady_force(s, i, t)]
                })
                .collect(),
        })
        .collect()
}

fn cfg_turns(d: &DamperConfig) -> f64 {
    match &d.damper.kind {
        DamperKind::RotaryShear(r) => r.shear_turns,
        k => k.bingham().map_or(0.0, |b| b.turns),
    }
}
