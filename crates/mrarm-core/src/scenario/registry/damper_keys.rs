//! The keys of a damper table (`[damper1]`, `[damper2]`, `[quarter_car.damper]`), listed once:
//! the model, the mounting (docs/model.md §5), each model's own parameters (section 6) and the
//! heating. Defaults are those of `[damper1]`; `table_default` in the parent module has the few
//! that differ per table.

use super::scenario_keys::damper_models;
use super::{Bound, DamperEntry, DefaultValue, Info, Kind};
use crate::damper::bingham::Bingham;
use crate::damper::bouc_wen::BoucWen;
use crate::damper::fluid::Fluid;
use crate::damper::maxwell::Maxwell;
use crate::damper::rotary_shear::RotaryShear;
use crate::damper::thermal::Thermal;
use crate::damper::{DamperKind, DamperModel, Viscous};
use crate::scenario::{DamperConfig, MountConfig};
use Bound::{Closed as C, None as U, Open as O};

const VALVE: &[DamperModel] = &[DamperModel::Bingham, DamperModel::Maxwell];
const MR: &[DamperModel] = &[
    DamperModel::Bingham,
    DamperModel::Maxwell,
    DamperModel::BoucWen,
    DamperModel::RotaryShear,
];
const RS: &[DamperModel] = &[DamperModel::RotaryShear];
const BW: &[DamperModel] = &[DamperModel::BoucWen];
const MX: &[DamperModel] = &[DamperModel::Maxwell];
const VI: &[DamperModel] = &[DamperModel::Viscous];
const ALL: &[DamperModel] = &[];

fn mount(d: &DamperConfig) -> Option<&MountConfig> {
    Some(&d.mount)
}
fn mount_mut(d: &mut DamperConfig) -> Option<&mut MountConfig> {
    Some(&mut d.mount)
}
fn thermal(d: &DamperConfig) -> Option<&Thermal> {
    Some(&d.damper.thermal)
}
fn thermal_mut(d: &mut DamperConfig) -> Option<&mut Thermal> {
    Some(&mut d.damper.thermal)
}
fn valve(d: &DamperConfig) -> Option<&Bingham> {
    d.damper.kind.bingham()
}
fn valve_mut(d: &mut DamperConfig) -> Option<&mut Bingham> {
    d.damper.kind.bingham_mut()
}
fn bw(d: &DamperConfig) -> Option<&BoucWen> {
    match &d.damper.kind {
        DamperKind::BoucWen(b) => Some(b),
        _ => None,
    }
}
fn bw_mut(d: &mut DamperConfig) -> Option<&mut BoucWen> {
    match &mut d.damper.kind {
        DamperKind::BoucWen(b) => Some(b),
        _ => None,
    }
}
fn mx(d: &DamperConfig) -> Option<&Maxwell> {
    match &d.damper.kind {
        DamperKind::Maxwell(m) => Some(m),
        _ => None,
    }
}
fn mx_mut(d: &mut DamperConfig) -> Option<&mut Maxwell> {
    match &mut d.damper.kind {
        DamperKind::Maxwell(m) => Some(m),
        _ => None,
    }
}
fn vi(d: &DamperConfig) -> Option<&Viscous> {
    match &d.damper.kind {
        DamperKind::Viscous(v) => Some(v),
        _ => None,
    }
}
fn vi_mut(d: &mut DamperConfig) -> Option<&mut Viscous> {
    match &mut d.damper.kind {
        DamperKind::Viscous(v) => Some(v),
        _ => None,
    }
}

fn rs(d: &DamperConfig) -> Option<&RotaryShear> {
    match &d.damper.kind {
        DamperKind::RotaryShear(r) => Some(r),
        _ => None,
    }
}
fn rs_mut(d: &mut DamperConfig) -> Option<&mut RotaryShear> {
    match &mut d.damper.kind {
        DamperKind::RotaryShear(r) => Some(r),
        _ => None,
    }
}
fn geometries() -> Vec<String> {
    vec!["drum".into(), "disc".into()]
}

fn fluids() -> Vec<String> {
    Fluid::names().into_iter().map(String::from).collect()
}

/// A real-valued key: models, name, unit, default, (min, max), doc, then the part that holds it
/// (a pair of accessor functions) and its field.
macro_rules! num {
    ($models:expr, $name:literal, $unit:literal, $d:expr, ($min:expr, $max:expr), $doc:literal,
     $get:ident / $get_mut:ident . $field:ident) => {
        DamperEntry {
            info: Info {
                name: $name,
                unit: $unit,
                kind: Kind::Number,
                default: DefaultValue::Num($d),
                min: $min,
                max: $max,
                doc: $doc,
                ui: None,
            },
            models: $models,
            get: Some(|d: &DamperConfig| $get(d).map(|p| p.$field)),
            set: Some(|d: &mut DamperConfig, v: f64| $get_mut(d).map(|p| p.$field = v).is_some()),
        }
    };
}

const fn choice(name: &'static str, kind: Kind, default: &'static str, doc: &'static str) -> Info {
    Info {
        name,
        unit: "",
        kind,
        default: DefaultValue::Text(default),
        min: U,
        max: U,
        doc,
        ui: None,
    }
}

pub(super) static ENTRIES: &[DamperEntry] = &[
    DamperEntry {
        info: Info {
            name: "model",
            unit: "",
            kind: Kind::Choice(damper_models),
            default: DefaultValue::Text("bingham"),
            min: U,
            max: U,
            doc: "Damper model; the table may hold only this model's own keys besides mounting and heating.",
            ui: None,
        },
        models: ALL,
        get: None,
        set: None,
    },
    num!(ALL, "mount_distance", "m", 0.25, (O(0.0), C(10.0)),
        "Rod end: distance d_i from the joint along the lever.", mount / mount_mut.mount_distance),
    num!(ALL, "mount_angle_deg", "deg", 75.0, (O(0.0), O(180.0)),
        "Angle phi_i between lever and damper axis at q = 0.", mount / mount_mut.mount_angle_deg),
    num!(ALL, "length", "m", 0.30, (O(0.0), C(10.0)),
        "Damper length L_i at q = 0.", mount / mount_mut.length),
    // bingham, and the inner damper of maxwell
    num!(VALVE, "piston_radius", "m", 0.010, (O(0.0), C(0.5)),
        "Piston radius r1.", valve / valve_mut.piston_radius),
    num!(VALVE, "rod_radius", "m", 0.004, (C(0.0), O(0.5)),
        "Rod radius; below piston_radius.", valve / valve_mut.rod_radius),
    num!(VALVE, "gap", "m", 0.001, (O(0.0), C(0.01)),
        "Annular gap h = r2 - r1.", valve / valve_mut.gap),
    num!(VALVE, "pole_length", "m", 0.006, (O(0.0), C(1.0)),
        "Active pole length Lg.", valve / valve_mut.pole_length),
    num!(VALVE, "turns", "", 150.0, (C(1.0), C(1e5)),
        "Coil turns N_coil; the gap field is H = N_coil I / (2 h).", valve / valve_mut.turns),
    num!(VALVE, "field_max", "A/m", 3.0e5, (O(0.0), C(1e7)),
        "Upper limit of the gap field.", valve / valve_mut.field_max),
    DamperEntry {
        info: choice("fluid", Kind::Choice(fluids), "MRF-132DG",
            "MR fluid by name: yield stress against field and viscosity."),
        models: VALVE,
        get: None,
        set: None,
    },
    num!(VALVE, "response_time", "s", 0.010, (C(0.0), C(0.040)),
        "Field response time constant (coil L/R and fluid); the paper bounds the response by 40 ms.",
        valve / valve_mut.response_time),
    num!(VALVE, "seal_friction", "N", 5.0, (C(0.0), C(1e4)),
        "Seal friction force.", valve / valve_mut.seal_friction),
    num!(VALVE, "smooth_velocity", "m/s", 0.001, (O(0.0), C(0.1)),
        "Velocity v_s that regularises sign(v) as tanh(v / v_s) when preyield_stiffness = 0.", valve / valve_mut.smooth_velocity),
    num!(VALVE, "preyield_stiffness", "N/m", 1.0e7, (C(0.0), C(1e10)),
        "Bingham: stiffness of the elastic-plastic pre-yield element, so that the damper holds below its yield force; 0 regularises the sign with smooth_velocity instead. Unused by maxwell (its series spring is its pre-yield element).", valve / valve_mut.preyield_stiffness),
    DamperEntry {
        info: Info {
            name: "coil_resistance",
            unit: "ohm",
            kind: Kind::Number,
            default: DefaultValue::Num(5.0),
            min: O(0.0),
            max: C(1e3),
            doc: "Coil resistance; sets the coil power I^2 R.",
            ui: None,
        },
        models: MR,
        get: Some(|d: &DamperConfig| match &d.damper.kind {
            DamperKind::BoucWen(b) => Some(b.coil_resistance),
            DamperKind::RotaryShear(r) => Some(r.coil_resistance),
            k => k.bingham().map(|b| b.coil_resistance),
        }),
        set: Some(|d: &mut DamperConfig, v: f64| match &mut d.damper.kind {
            DamperKind::BoucWen(b) => {
                b.coil_resistance = v;
                true
            }
            DamperKind::RotaryShear(r) => {
                r.coil_resistance = v;
                true
            }
            k => k.bingham_mut().map(|b| b.coil_resistance = v).is_some(),
        }),
    },
    // maxwell
    num!(MX, "series_stiffness", "N/m", 2.0e5, (O(0.0), C(1e10)),
        "Series spring c_s of the Maxwell model.", mx / mx_mut.series_stiffness),
    num!(MX, "parallel_stiffness", "N/m", 0.0, (C(0.0), C(1e8)),
        "Parallel spring c_p.", mx / mx_mut.parallel_stiffness),
    num!(MX, "preload", "N", 0.0, (C(-1e5), C(1e5)),
        "Preload F0 (gas spring).", mx / mx_mut.preload),
    // bouc-wen (Spencer et al. 1997, SI; defaults are the published prototype)
    num!(BW, "c0a", "N s/m", 2100.0, (C(0.0), C(1e12)), "Viscous damping c0 at 0 V.", bw / bw_mut.c0a),
    num!(BW, "c0b", "N s/(m V)", 350.0, (C(0.0), C(1e12)), "Growth of c0 per volt.", bw / bw_mut.c0b),
    num!(BW, "k0", "N/m", 4690.0, (C(0.0), C(1e12)), "Stiffness k0 at large velocities.", bw / bw_mut.k0),
    num!(BW, "c1a", "N s/m", 28300.0, (C(0.0), C(1e12)),
        "Viscous damping c1 at 0 V (roll-off at low velocities); c0a + c1a > 0.", bw / bw_mut.c1a),
    num!(BW, "c1b", "N s/(m V)", 295.0, (C(0.0), C(1e12)), "Growth of c1 per volt.", bw / bw_mut.c1b),
    num!(BW, "k1", "N/m", 500.0, (C(0.0), C(1e12)), "Accumulator stiffness k1.", bw / bw_mut.k1),
    num!(BW, "x0", "m", 0.143, (C(-10.0), C(10.0)),
        "Initial displacement of the accumulator spring.", bw / bw_mut.x0),
    num!(BW, "alpha_a", "N/m", 14000.0, (C(0.0), C(1e12)), "Evolutionary coefficient alpha at 0 V.", bw / bw_mut.alpha_a),
    num!(BW, "alpha_b", "N/(m V)", 69500.0, (C(0.0), C(1e12)), "Growth of alpha per volt.", bw / bw_mut.alpha_b),
    num!(BW, "gamma", "1/m^2", 3.63e6, (C(0.0), C(1e12)), "Hysteresis shape gamma.", bw / bw_mut.gamma),
    num!(BW, "beta", "1/m^2", 3.63e6, (C(0.0), C(1e12)), "Hysteresis shape beta.", bw / bw_mut.beta),
    num!(BW, "a", "", 301.0, (C(0.0), C(1e12)), "Hysteresis scale A.", bw / bw_mut.a),
    num!(BW, "n", "", 2.0, (C(1.0), C(10.0)), "Hysteresis exponent n.", bw / bw_mut.n),
    num!(BW, "eta", "1/s", 190.0, (O(0.0), C(1e5)), "Rate of the first-order voltage filter.", bw / bw_mut.eta),
    num!(BW, "force_scale", "", 1.0, (O(0.0), C(1e3)),
        "Scale of all Bouc-Wen forces, for dampers of other sizes.", bw / bw_mut.force_scale),
    num!(BW, "driver_gain", "V/A", 1.125, (C(0.0), C(1e3)),
        "Current driver: volts per ampere of commanded current (2 A gives 2.25 V).", bw / bw_mut.driver_gain),
    // rotary-shear (docs/design.md)
    DamperEntry {
        info: choice("shear_geometry", Kind::Choice(geometries), "drum",
            "Rotary shear-mode damper: \"drum\" (a cylinder in a bore) or \"disc\" (a flat disc)."),
        models: RS,
        get: None,
        set: None,
    },
    num!(RS, "shear_radius", "m", 0.035, (O(0.0), C(1.0)),
        "Drum radius, or the disc's outer sheared radius.", rs / rs_mut.shear_radius),
    num!(RS, "shear_inner_radius", "m", 0.015, (C(0.0), O(1.0)),
        "Inner sheared radius of a disc (below shear_radius); unused for a drum.",
        rs / rs_mut.shear_inner_radius),
    num!(RS, "shear_length", "m", 0.020, (O(0.0), C(1.0)),
        "Active (field-carrying) axial length of a drum; unused for a disc.", rs / rs_mut.shear_length),
    num!(RS, "shear_gap", "m", 0.001, (O(0.0), C(0.01)),
        "Fluid gap h between rotor and housing.", rs / rs_mut.shear_gap),
    num!(RS, "shear_faces", "", 1.0, (C(1.0), C(100.0)),
        "Number of sheared faces (a disc sheared on both sides has 2).", rs / rs_mut.shear_faces),
    num!(RS, "shear_turns", "", 150.0, (C(1.0), C(1e5)),
        "Coil turns N; the gap field is H = N I / (2 h).", rs / rs_mut.shear_turns),
    num!(RS, "shear_field_max", "A/m", 3.0e5, (O(0.0), C(1e7)),
        "Upper limit of the gap field.", rs / rs_mut.shear_field_max),
    DamperEntry {
        info: choice("shear_fluid", Kind::Choice(fluids), "MRF-132DG",
            "MR fluid of the rotary damper by name."),
        models: RS,
        get: None,
        set: None,
    },
    num!(RS, "shear_response_time", "s", 0.010, (C(0.0), C(0.040)),
        "Field response time constant (coil L/R and fluid); the paper bounds the response by 40 ms.",
        rs / rs_mut.shear_response_time),
    num!(RS, "friction_torque", "N m", 0.1, (C(0.0), C(1e4)),
        "Seal and bearing friction torque.", rs / rs_mut.friction_torque),
    num!(RS, "smooth_rate", "rad/s", 0.005, (O(0.0), C(1.0)),
        "Rate omega_s that regularises sign(omega) as tanh(omega / omega_s).", rs / rs_mut.smooth_rate),
    // viscous
    num!(VI, "damping", "N s/m", 300.0, (C(0.0), C(1e7)),
        "Damping coefficient at the reference temperature.", vi / vi_mut.damping),
    // heating (every model)
    num!(ALL, "heat_capacity", "J/K", 150.0, (O(0.0), C(1e7)),
        "Lumped heat capacity of the damper.", thermal / thermal_mut.heat_capacity),
    num!(ALL, "heat_transfer", "W/K", 0.5, (C(0.0), C(1e5)),
        "Heat transfer to ambient hA.", thermal / thermal_mut.heat_transfer),
    num!(ALL, "ambient_temperature", "degC", 20.0, (C(-60.0), C(150.0)),
        "Ambient and initial temperature.", thermal / thermal_mut.ambient),
    num!(ALL, "reference_temperature", "degC", 40.0, (C(-60.0), C(200.0)),
        "Temperature at which the viscosity (and a viscous damper's coefficient) is given.",
        thermal / thermal_mut.reference),
    num!(ALL, "viscosity_temperature_coefficient", "1/K", 0.025, (C(0.0), C(0.2)),
        "Viscosity falls as exp(-k (T - T_ref)); 0.025 for hydraulic oil, nearer 0.02 for MR fluids.",
        thermal / thermal_mut.viscosity_coefficient),
];
