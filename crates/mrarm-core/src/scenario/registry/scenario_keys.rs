//! The keys of the scenario's own tables (docs/model.md §11), in file order. The damper tables'
//! keys are in `damper_keys`.

use super::{names_of, Bound, DefaultValue, Info, Kind, RootEntry, Ui};
use crate::damper::DamperModel;
use crate::numerics::iso8608::CLASSES;
use crate::scenario::{Coupling, Law, ModelKind, ProfileKind, Scenario, Switching};
use Bound::{Closed as C, None as U, Open as O};

/// The keys that code outside the registry names (in cross-field rules and messages); each is
/// spelled here once.
pub mod key {
    /// `quarter_car.damper.damping` (a damper-table key, generated from its table and name)
    pub const QUARTER_CAR_DAMPER_DAMPING: &str = "quarter_car.damper.damping";
    /// `control.feedback_kd`
    pub const CONTROL_FEEDBACK_KD: &str = "control.feedback_kd";
    /// `control.feedback_kp`
    pub const CONTROL_FEEDBACK_KP: &str = "control.feedback_kp";
    /// `control.hybrid_alpha`
    pub const CONTROL_HYBRID_ALPHA: &str = "control.hybrid_alpha";
    /// `control.groundhook_gain`
    pub const CONTROL_GROUNDHOOK_GAIN: &str = "control.groundhook_gain";
    /// `control.skyhook_gain`
    pub const CONTROL_SKYHOOK_GAIN: &str = "control.skyhook_gain";
    /// `arm.payload`
    pub const ARM_PAYLOAD: &str = "arm.payload";
    /// `arm.m_c`
    pub const ARM_M_C: &str = "arm.m_c";
    /// `arm.m_b`
    pub const ARM_M_B: &str = "arm.m_b";
    /// `arm.b2`
    pub const ARM_B2: &str = "arm.b2";
    /// `arm.b1`
    pub const ARM_B1: &str = "arm.b1";
    /// `arm.c2`
    pub const ARM_C2: &str = "arm.c2";
    /// `quarter_car.unsprung_mass`
    pub const QUARTER_CAR_UNSPRUNG_MASS: &str = "quarter_car.unsprung_mass";
    /// `chassis.wheel_mass`
    pub const CHASSIS_WHEEL_MASS: &str = "chassis.wheel_mass";
    /// `arm.c1`
    pub const ARM_C1: &str = "arm.c1";
    /// `chassis.hinge`
    pub const CHASSIS_HINGE: &str = "chassis.hinge";
    /// `chassis.motion`
    pub const CHASSIS_MOTION: &str = "chassis.motion";
    /// `chassis.speed`
    pub const CHASSIS_SPEED: &str = "chassis.speed";
    /// `chassis.wheel_radius`
    pub const CHASSIS_WHEEL_RADIUS: &str = "chassis.wheel_radius";
    /// `chassis.track_pad_length`
    pub const CHASSIS_TRACK_PAD_LENGTH: &str = "chassis.track_pad_length";
    /// `chassis.wheel_x`
    pub const CHASSIS_WHEEL_X: &str = "chassis.wheel_x";
    /// `control.current1`
    pub const CONTROL_CURRENT1: &str = "control.current1";
    /// `control.current2`
    pub const CONTROL_CURRENT2: &str = "control.current2";
    /// `control.i_max`
    pub const CONTROL_I_MAX: &str = "control.i_max";
    /// `control.pulse_current`
    pub const CONTROL_PULSE_CURRENT: &str = "control.pulse_current";
    /// `control.pulse_period`
    pub const CONTROL_PULSE_PERIOD: &str = "control.pulse_period";
    /// `control.pulse_width`
    pub const CONTROL_PULSE_WIDTH: &str = "control.pulse_width";
    /// `quarter_car.speed`
    pub const QUARTER_CAR_SPEED: &str = "quarter_car.speed";
    /// `quarter_car.wheel_radius`
    pub const QUARTER_CAR_WHEEL_RADIUS: &str = "quarter_car.wheel_radius";
    /// `sim.coupling`
    pub const SIM_COUPLING: &str = "sim.coupling";
    /// `sim.dt`
    pub const SIM_DT: &str = "sim.dt";
    /// `sim.duration`
    pub const SIM_DURATION: &str = "sim.duration";
    /// `sim.output_rate`
    pub const SIM_OUTPUT_RATE: &str = "sim.output_rate";
    /// `terrain.class`
    pub const TERRAIN_CLASS: &str = "terrain.class";
    /// `terrain.height`
    pub const TERRAIN_HEIGHT: &str = "terrain.height";
    /// `terrain.length`
    pub const TERRAIN_LENGTH: &str = "terrain.length";
    /// `terrain.path`
    pub const TERRAIN_PATH: &str = "terrain.path";
    /// `terrain.profile`
    pub const TERRAIN_PROFILE: &str = "terrain.profile";
    /// `terrain.spacing`
    pub const TERRAIN_SPACING: &str = "terrain.spacing";
    /// `terrain.start`
    pub const TERRAIN_START: &str = "terrain.start";
    /// `terrain.amplitude`
    pub const TERRAIN_AMPLITUDE: &str = "terrain.amplitude";
    /// `terrain.wavelength`
    pub const TERRAIN_WAVELENGTH: &str = "terrain.wavelength";
    /// `terrain.seed`
    pub const TERRAIN_SEED: &str = "terrain.seed";
    /// `terrain.count`
    pub const TERRAIN_COUNT: &str = "terrain.count";
    /// `quarter_car.stiffness`
    pub const QUARTER_CAR_STIFFNESS: &str = "quarter_car.stiffness";
}

const fn ui(lo: f64, hi: f64, step: f64) -> Option<Ui> {
    Some(Ui {
        lo,
        hi,
        step,
        log: false,
    })
}

const fn info(
    name: &'static str,
    unit: &'static str,
    kind: Kind,
    default: DefaultValue,
    (min, max): (Bound, Bound),
    ui: Option<Ui>,
    doc: &'static str,
) -> Info {
    Info {
        name,
        unit,
        kind,
        default,
        min,
        max,
        doc,
        ui,
    }
}

/// A real-valued key: name, unit, default, (min, max), slider, doc, then the field it reads.
macro_rules! num {
    ($name:expr, $unit:expr, $d:expr, $range:expr, $ui:expr, $doc:literal, |$s:ident| $f:expr) => {
        RootEntry {
            info: info(
                $name,
                $unit,
                Kind::Number,
                DefaultValue::Num($d),
                $range,
                $ui,
                $doc,
            ),
            get: Some(|$s: &Scenario| Some($f)),
            set: Some(|$s: &mut Scenario, v: f64| {
                $f = v;
                true
            }),
        }
    };
}

/// A whole-number key.
macro_rules! int {
    ($name:expr, $d:expr, $range:expr, $doc:literal, |$s:ident| $f:expr) => {
        RootEntry {
            info: info(
                $name,
                "",
                Kind::Integer,
                DefaultValue::Int($d),
                $range,
                None,
                $doc,
            ),
            get: Some(|$s: &Scenario| Some($f as f64)),
            set: Some(|$s: &mut Scenario, v: f64| {
                $f = v.round().max(0.0) as _;
                true
            }),
        }
    };
}

/// A key that is not a plain number (validated by its type and the cross-field rules).
macro_rules! other {
    ($name:expr, $unit:literal, $kind:expr, $d:expr, $doc:literal) => {
        RootEntry {
            info: info($name, $unit, $kind, $d, (U, U), None, $doc),
            get: None,
            set: None,
        }
    };
}

fn models() -> Vec<String> {
    names_of(&ModelKind::ALL)
}
fn couplings() -> Vec<String> {
    names_of(&Coupling::ALL)
}
fn profiles() -> Vec<String> {
    names_of(&ProfileKind::ALL)
}
fn classes() -> Vec<String> {
    CLASSES.iter().map(|c| c.to_string()).collect()
}
fn laws() -> Vec<String> {
    names_of(&Law::ALL)
}
fn switchings() -> Vec<String> {
    names_of(&Switching::ALL)
}
/// The damper models (used by the damper tables' `model` key).
pub(super) fn damper_models() -> Vec<String> {
    names_of(&DamperModel::ALL)
}

const GAIN: &str = "N m s/rad (N s/m for the two-mass oscillator)";

pub(super) static ENTRIES: &[RootEntry] = &[
    other!("name", "", Kind::Text, DefaultValue::Text("unnamed"), "Free text shown in listings."),
    other!("model", "", Kind::Choice(models), DefaultValue::Text("robot"),
        "What is simulated: the tracked robot with its arm, or the two-mass oscillator of paper Fig. 3."),
    // [sim]
    num!(key::SIM_DURATION, "s", 8.0, (O(0.0), C(3600.0)), ui(1.0, 60.0, 0.5),
        "Simulated time.", |s| s.sim.duration),
    num!(key::SIM_OUTPUT_RATE, "Hz", 500.0, (C(1.0), C(1e5)), None,
        "Output samples per second.", |s| s.sim.output_rate),
    other!(key::SIM_COUPLING, "", Kind::Choice(couplings), DefaultValue::Absent,
        "\"two-way\": the arm's reaction at A acts on the hull (the default for a simulated chassis); \"one-way\": the arm is rigid for the hull and the hull drives the arm (the paper's method, and the default with chassis.motion). A one-way run with a simulated chassis reports the arm's share of the pitch inertia and warns above 1 % (docs/model.md)."),
    RootEntry {
        info: info(key::SIM_DT, "s", Kind::Number, DefaultValue::Absent, (C(1e-6), C(2e-3)), None,
            "Largest RK4 step. Leave it out for the automatic step: 2e-3 s, reduced where the wheels or a damper need less for stability; with a Bouc-Wen damper each step also follows its relative velocity; where both elastic-plastic dampers' sliders slip and the wheels are calm, one step spans two. An explicit sim.dt is taken as given."),
        get: Some(|s: &Scenario| s.sim.dt),
        set: Some(|s: &mut Scenario, v: f64| {
            s.sim.dt = Some(v);
            true
        }),
    },
    num!("sim.settle_band", "m", 1e-3, (O(0.0), C(1.0)), None,
        "Half-width of the band that defines the settling time of C.", |s| s.sim.settle_band),
    // [terrain]
    other!(key::TERRAIN_PROFILE, "", Kind::Choice(profiles), DefaultValue::Text("step"),
        "Road profile: flat, one rectangular step, a series of steps, a sine, an ISO 8608 random road or a CSV file."),
    num!(key::TERRAIN_HEIGHT, "m", 0.06, (O(0.0), C(0.5)), ui(0.005, 0.065, 0.001),
        "Height of the rectangular protrusion; below 0.95 chassis.wheel_radius for the robot.", |s| s.terrain.height),
    num!(key::TERRAIN_LENGTH, "m", 0.25, (O(0.0), C(100.0)), ui(0.02, 2.0, 0.01),
        "Length of the protrusion along x.", |s| s.terrain.length),
    num!(key::TERRAIN_START, "m", 1.94, (C(-100.0), C(1e4)), None,
        "World x of the first leading edge, or where a sine or random road begins (x = 0 is the hull's CG at t = 0).", |s| s.terrain.start),
    int!(key::TERRAIN_COUNT, 3, (C(1.0), C(1000.0)),
        "Number of protrusions of \"steps\".", |s| s.terrain.count),
    num!(key::TERRAIN_SPACING, "m", 1.5, (O(0.0), C(1000.0)), None,
        "Leading edge to leading edge of \"steps\"; must exceed terrain.length.", |s| s.terrain.spacing),
    num!(key::TERRAIN_AMPLITUDE, "m", 0.02, (O(0.0), C(0.5)), None,
        "Amplitude of the sine road.", |s| s.terrain.amplitude),
    num!(key::TERRAIN_WAVELENGTH, "m", 1.0, (C(0.05), C(1000.0)), None,
        "Wavelength of the sine road.", |s| s.terrain.wavelength),
    other!(key::TERRAIN_CLASS, "", Kind::Choice(classes), DefaultValue::Text("C"),
        "ISO 8608 road class, A (best) to H."),
    int!(key::TERRAIN_SEED, 1, (C(0.0), U),
        "Seed of the random road; the same seed gives the same road everywhere.", |s| s.terrain.seed),
    other!(key::TERRAIN_PATH, "", Kind::Path, DefaultValue::Text(""),
        "CSV file with header x,z [m], for profile \"file\"."),
    // [chassis]
    num!(key::CHASSIS_SPEED, "m/s", 0.6, (C(0.0), C(20.0)), ui(0.1, 3.0, 0.05),
        "Forward speed (constant).", |s| s.chassis.speed),
    num!("chassis.mass", "kg", 180.0, (O(0.0), C(1e5)), None,
        "Hull mass without the arm.", |s| s.chassis.mass),
    num!("chassis.pitch_inertia", "kg m^2", 25.0, (O(0.0), C(1e6)), None,
        "Hull pitch inertia about its own CG, without the arm.", |s| s.chassis.pitch_inertia),
    other!(key::CHASSIS_WHEEL_X, "m", Kind::List, DefaultValue::List(&[-0.44, -0.22, 0.0, 0.22, 0.44]),
        "Road-wheel stations, x in the hull frame from the hull's CG: 2 to 12 values in [-20, 20], spread over at least 1 mm."),
    num!(key::CHASSIS_WHEEL_RADIUS, "m", 0.07, (O(0.0), C(1.0)), None,
        "Road-wheel radius (sets the envelope the wheel centre follows).", |s| s.chassis.wheel_radius),
    num!(key::CHASSIS_WHEEL_MASS, "kg", 4.0, (O(0.0), C(1e3)), None,
        "Unsprung mass per station.", |s| s.chassis.wheel_mass),
    num!("chassis.suspension_stiffness", "N/m", 2.5e4, (O(0.0), C(1e8)), None,
        "Suspension stiffness per station.", |s| s.chassis.suspension_stiffness),
    num!("chassis.suspension_damping", "N s/m", 600.0, (C(0.0), C(1e6)), None,
        "Suspension damping per station.", |s| s.chassis.suspension_damping),
    num!("chassis.track_stiffness", "N/m", 2.5e5, (O(0.0), C(1e9)), None,
        "Track/ground contact stiffness per station.", |s| s.chassis.track_stiffness),
    num!("chassis.track_damping", "N s/m", 200.0, (C(0.0), C(1e6)), None,
        "Track/ground contact damping per station.", |s| s.chassis.track_damping),
    num!(key::CHASSIS_TRACK_PAD_LENGTH, "m", 0.10, (C(0.0), C(1.0)), ui(0.0, 0.3, 0.005),
        "Track pad under each road wheel: the station feels the wheel's envelope averaged over it; 0 is a rigid wheel.", |s| s.chassis.track_pad_length),
    other!(key::CHASSIS_HINGE, "m", Kind::List, DefaultValue::List(&[0.30, 0.20]),
        "Hinge A in the hull frame from the hull's CG, [a_x, a_z], each in [-10, 10]."),
    num!("chassis.cg_height", "m", 0.30, (O(0.0), C(5.0)), None,
        "Height of the hull's CG above flat ground at rest; places the robot in world coordinates, does not change the dynamics.", |s| s.chassis.cg_height),
    other!(key::CHASSIS_MOTION, "", Kind::Path, DefaultValue::Absent,
        "Optional CSV t,z_A,theta[,x_A] of measured base motion; when set it replaces the chassis model (one-way coupling only)."),
    // [arm]
    num!("arm.l1", "m", 0.70, (O(0.0), C(10.0)), None, "Length of link AB.", |s| s.arm.l1),
    num!("arm.l2", "m", 0.60, (O(0.0), C(10.0)), None, "Length of link BC.", |s| s.arm.l2),
    num!("arm.alpha1_deg", "deg", 40.0, (C(-180.0), C(180.0)), None,
        "Nominal angle of AB relative to the hull, counter-clockwise from +x.", |s| s.arm.alpha1_deg),
    num!("arm.alpha2_deg", "deg", -70.0, (C(-180.0), C(180.0)), None,
        "Nominal angle of BC relative to AB.", |s| s.arm.alpha2_deg),
    num!(key::ARM_M_B, "kg", 8.0, (O(0.0), C(1e4)), ui(0.5, 40.0, 0.1),
        "Mass concentrated at hinge B (paper: m_B).", |s| s.arm.m_b),
    num!(key::ARM_M_C, "kg", 5.0, (O(0.0), C(1e4)), ui(0.5, 40.0, 0.1),
        "Mass of the gripper at C without payload (paper: m_C).", |s| s.arm.m_c),
    num!(key::ARM_PAYLOAD, "kg", 0.0, (C(0.0), C(1e4)), ui(0.0, 20.0, 0.1),
        "Payload held at C.", |s| s.arm.payload),
    num!(key::ARM_C1, "N m/rad", 4000.0, (O(0.0), C(1e8)), ui(500.0, 50_000.0, 100.0),
        "Torsional stiffness of the rotary assembly at A (paper: c1).", |s| s.arm.c1),
    num!(key::ARM_C2, "N m/rad", 1800.0, (O(0.0), C(1e8)), ui(200.0, 20_000.0, 50.0),
        "Torsional stiffness of the rotary assembly at B (paper: c2).", |s| s.arm.c2),
    num!(key::ARM_B1, "N m s/rad", 6.0, (C(0.0), C(1e6)), ui(0.0, 100.0, 0.5),
        "Viscous resistance of the assembly at A (paper: b1).", |s| s.arm.b1),
    num!(key::ARM_B2, "N m s/rad", 3.0, (C(0.0), C(1e6)), ui(0.0, 100.0, 0.5),
        "Viscous resistance of the assembly at B (paper: b2).", |s| s.arm.b2),
    // [control]
    other!("control.law", "", Kind::Choice(laws), DefaultValue::Text("constant"),
        "Control law of the damper currents."),
    num!(key::CONTROL_CURRENT1, "A", 1.0, (C(0.0), C(100.0)), ui(0.0, 2.0, 0.01),
        "Current of damper 1 for law \"constant\"; at most control.i_max.", |s| s.control.current1),
    num!(key::CONTROL_CURRENT2, "A", 1.0, (C(0.0), C(100.0)), ui(0.0, 2.0, 0.01),
        "Current of damper 2 for law \"constant\"; at most control.i_max.", |s| s.control.current2),
    num!(key::CONTROL_I_MAX, "A", 2.0, (O(0.0), C(100.0)), None,
        "Largest current the driver delivers.", |s| s.control.i_max),
    num!("control.sample_rate", "Hz", 1000.0, (C(1.0), C(1e5)), None,
        "Controller sample rate (zero-order hold between samples).", |s| s.control.sample_rate),
    other!("control.switching", "", Kind::Choice(switchings), DefaultValue::Text("on-off"),
        "On-off or continuous skyhook, groundhook and hybrid."),
    num!(key::CONTROL_SKYHOOK_GAIN, GAIN_UNIT, 40.0, (C(0.0), C(1e7)), ui(0.0, 5000.0, 10.0),
        "Skyhook damping of the body above each damper.", |s| s.control.skyhook_gain),
    num!(key::CONTROL_GROUNDHOOK_GAIN, GAIN_UNIT, 40.0, (C(0.0), C(1e7)), ui(0.0, 5000.0, 10.0),
        "Groundhook damping of the body below each damper.", |s| s.control.groundhook_gain),
    num!(key::CONTROL_HYBRID_ALPHA, "", 0.5, (C(0.0), C(1.0)), ui(0.0, 1.0, 0.01),
        "Skyhook share of the hybrid law.", |s| s.control.hybrid_alpha),
    num!(key::CONTROL_FEEDBACK_KP, "N/m", 2000.0, (C(0.0), C(1e8)), ui(0.0, 20_000.0, 100.0),
        "Stiffness of the clipped feedback on dC.", |s| s.control.feedback_kp),
    num!(key::CONTROL_FEEDBACK_KD, "N s/m", 400.0, (C(0.0), C(1e7)), ui(0.0, 5000.0, 10.0),
        "Damping of the clipped feedback on dC'.", |s| s.control.feedback_kd),
    num!(key::CONTROL_PULSE_CURRENT, "A", 2.0, (C(0.0), C(100.0)), ui(0.0, 2.0, 0.01),
        "Current during a pulse of law \"pulse\"; at most control.i_max.", |s| s.control.pulse_current),
    num!(key::CONTROL_PULSE_PERIOD, "s", 0.1, (O(0.0), C(100.0)), ui(0.01, 1.0, 0.01),
        "Pulse period.", |s| s.control.pulse_period),
    num!(key::CONTROL_PULSE_WIDTH, "s", 0.05, (C(0.0), C(100.0)), ui(0.0, 1.0, 0.005),
        "Pulse width; at most control.pulse_period.", |s| s.control.pulse_width),
    num!("control.noise_angle", "rad", 0.0, (C(0.0), C(1.0)), None,
        "Standard deviation of the joint-angle sensors' noise.", |s| s.control.noise_angle),
    num!("control.noise_rate", "rad/s", 0.0, (C(0.0), C(100.0)), None,
        "Standard deviation of the rate sensors' noise (joint rates, hull gyro).", |s| s.control.noise_rate),
    num!("control.noise_accel", "m/s^2", 0.0, (C(0.0), C(1000.0)), None,
        "Standard deviation of the accelerometer's noise.", |s| s.control.noise_accel),
    num!("control.noise_force", "N", 0.0, (C(0.0), C(1e5)), None,
        "Standard deviation of the damper force sensors' noise.", |s| s.control.noise_force),
    num!("control.resolution_angle", "rad", 0.0, (C(0.0), C(0.1)), None,
        "Resolution of the joint encoders (0: ideal).", |s| s.control.resolution_angle),
    num!("control.delay", "s", 0.0, (C(0.0), C(0.1)), None,
        "Sensor-to-command delay, rounded to whole controller samples.", |s| s.control.delay),
    int!("control.seed", 1, (C(0.0), U), "Seed of the sensor noise.", |s| s.control.seed),
    // [quarter_car]
    num!("quarter_car.sprung_mass", "kg", 50.0, (O(0.0), C(1e5)), None,
        "Sprung mass m_s of the two-mass oscillator.", |s| s.quarter_car.sprung_mass),
    num!(key::QUARTER_CAR_UNSPRUNG_MASS, "kg", 6.0, (O(0.0), C(1e5)), None,
        "Unsprung mass m_u.", |s| s.quarter_car.unsprung_mass),
    num!(key::QUARTER_CAR_STIFFNESS, "N/m", 2.5e4, (O(0.0), C(1e9)), None,
        "Suspension stiffness k.", |s| s.quarter_car.stiffness),
    num!("quarter_car.tyre_stiffness", "N/m", 2.5e5, (O(0.0), C(1e10)), None,
        "Tyre/track stiffness k_t (contact can only push).", |s| s.quarter_car.tyre_stiffness),
    num!(key::QUARTER_CAR_SPEED, "m/s", 0.6, (C(0.0), C(20.0)), ui(0.1, 3.0, 0.05),
        "Forward speed of the two-mass oscillator over the road.", |s| s.quarter_car.speed),
    num!(key::QUARTER_CAR_WHEEL_RADIUS, "m", 0.07, (O(0.0), C(1.0)), None,
        "Radius of its wheel, which rolls on the road's envelope.", |s| s.quarter_car.wheel_radius),
];

const GAIN_UNIT: &str = GAIN;
