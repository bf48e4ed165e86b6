//! The scenario file's tables (docs/model.md §11). Every field documents its meaning and unit;
//! its default, valid range and description for users are its registry entry's
//! ([`super::registry`], listed by `mrarm keys` and docs/scenario.md), and [`super::validate`]
//! enforces the ranges.

pub use crate::damper::DamperModel;
use crate::damper::{Damper, DamperKind, Viscous};
use serde::{Deserialize, Serialize};

/// Which system is simulated.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// Tracked chassis with the two-link arm (docs/model.md §3-§5).
    #[default]
    Robot,
    /// Two-mass oscillator of paper Fig. 3 (docs/model.md §8).
    QuarterCar,
}

/// What each model is made of, asked of the scenario before a model exists: the one place outside
/// the plants (`crate::plant`) that names the variants (docs/contributing.md §11).
impl ModelKind {
    /// Every variant, in the order the docs list them.
    pub const ALL: [ModelKind; 2] = [ModelKind::Robot, ModelKind::QuarterCar];

    /// Whether the model has the two-link arm, and with it dampers 1 and 2 at A and B (the
    /// `arm`, `damper1` and `damper2` tables).
    pub fn has_arm(self) -> bool {
        match self {
            ModelKind::Robot => true,
            ModelKind::QuarterCar => false,
        }
    }

    /// Whether the model has the tracked chassis (the `chassis` table): its road wheels, its
    /// speed and wheel radius, and the measured base motion that may replace it
    /// (`chassis.motion`).
    pub fn has_chassis(self) -> bool {
        match self {
            ModelKind::Robot => true,
            ModelKind::QuarterCar => false,
        }
    }

    /// Whether a run's summary reports the body's acceleration (`rms_body_acc`).
    pub fn reports_body_acceleration(self) -> bool {
        match self {
            ModelKind::Robot => false,
            ModelKind::QuarterCar => true,
        }
    }

    /// Whether the keys of the scenario table `group` (a registry group: `arm`, `damper1`,
    /// `quarter_car.damper`, ...) act on the model: the robot reads every table but the two-mass
    /// oscillator's, the oscillator every table but the arm's, the chassis' and dampers 1 and 2.
    pub fn reads_table(self, group: &str) -> bool {
        let oscillator = group.starts_with("quarter_car");
        match self {
            ModelKind::Robot => !oscillator,
            ModelKind::QuarterCar => {
                oscillator || !(group == "arm" || group == "chassis" || group.starts_with("damper"))
            }
        }
    }
}

impl SimConfig {
    /// The coupling a run uses: the one set, else two-way for a simulated chassis and one-way
    /// when `motion` prescribes the base motion.
    pub fn coupling_for(&self, motion: bool) -> Coupling {
        self.coupling.unwrap_or(if motion {
            Coupling::OneWay
        } else {
            Coupling::TwoWay
        })
    }
}

/// How the arm and the hull interact.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Coupling {
    /// The paper's method: the arm is rigid for the hull, the hull drives the arm (the only one
    /// possible with measured base motion, `chassis.motion`).
    OneWay,
    /// The arm's reaction at A acts back on the hull (the default).
    #[default]
    TwoWay,
}

impl Coupling {
    /// Every variant, in the order the docs list them.
    pub const ALL: [Coupling; 2] = [Coupling::OneWay, Coupling::TwoWay];
}

/// A whole scenario: one TOML file.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// Free text shown in listings.
    pub name: String,
    /// `"robot"` or `"quarter-car"`.
    pub model: ModelKind,
    /// Integration and output settings.
    pub sim: SimConfig,
    /// The road.
    pub terrain: Terrain,
    /// The tracked chassis.
    pub chassis: Chassis,
    /// The two-link manipulator.
    pub arm: Arm,
    /// Damper in the rotary assembly at A (hull to link AB).
    pub damper1: DamperConfig,
    /// Damper in the rotary assembly at B (link AB to link BC).
    pub damper2: DamperConfig,
    /// The damper controller.
    pub control: Control,
    /// The two-mass oscillator (used when `model = "quarter-car"`).
    pub quarter_car: QuarterCar,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            name: "unnamed".into(),
            model: ModelKind::Robot,
            sim: SimConfig::default(),
            terrain: Terrain::default(),
            chassis: Chassis::default(),
            arm: Arm::default(),
            damper1: DamperConfig::default(),
            damper2: DamperConfig::damper2_default(),
            control: Control::default(),
            quarter_car: QuarterCar::default(),
        }
    }
}

/// `[sim]`: integration and output.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// Simulated time [s].
    pub duration: f64,
    /// Output samples per second [Hz].
    pub output_rate: f64,
    /// `"two-way"` or `"one-way"` (the paper's method). Default: two-way for a simulated chassis
    /// (the arm's reaction at A acts on the hull), one-way with `chassis.motion` (a recording
    /// cannot be pushed back; two-way is refused there). A one-way run with a simulated chassis
    /// reports its validity, see docs/model.md.
    pub coupling: Option<Coupling>,
    /// Largest RK4 time step [s] (range [1e-6, 2e-3]). Leave it out for the automatic choice:
    /// 5e-4 s, reduced where a damper or the wheels need less for stability and accuracy.
    pub dt: Option<f64>,
    /// Half-width of the band that defines the settling time of C [m].
    pub settle_band: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            duration: 8.0,
            output_rate: 500.0,
            coupling: None,
            dt: None,
            settle_band: 1e-3,
        }
    }
}

/// Road profile kinds (docs/model.md §2).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ProfileKind {
    /// Level road.
    Flat,
    /// One rectangular protrusion.
    #[default]
    Step,
    /// `count` rectangular protrusions, `spacing` apart (leading edge to leading edge).
    Steps,
    /// `amplitude * sin(2 pi (x - start) / wavelength)` for `x >= start`, 0 before.
    Sine,
    /// ISO 8608 random road of class `class`, seeded by `seed`, starting at `start`.
    Iso8608,
    /// Profile `x,z` read from the CSV file `path`.
    File,
}

impl ProfileKind {
    /// Every variant, in the order the docs list them.
    pub const ALL: [ProfileKind; 6] = [
        ProfileKind::Flat,
        ProfileKind::Step,
        ProfileKind::Steps,
        ProfileKind::Sine,
        ProfileKind::Iso8608,
        ProfileKind::File,
    ];
}

/// `[terrain]`: the road under the tracks. World x = 0 is the hull's centre of gravity at t = 0.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Terrain {
    /// Profile kind.
    pub profile: ProfileKind,
    /// Protrusion height [m].
    pub height: f64,
    /// Protrusion length along x [m].
    pub length: f64,
    /// World x of the first leading edge, or where sine/random roads begin [m].
    pub start: f64,
    /// Number of protrusions for `"steps"`.
    pub count: u32,
    /// Leading edge to leading edge of `"steps"` [m].
    pub spacing: f64,
    /// Sine amplitude [m].
    pub amplitude: f64,
    /// Sine wavelength [m].
    pub wavelength: f64,
    /// ISO 8608 road class, `"A"` (best) to `"H"`.
    pub class: String,
    /// Seed of the random road; the same seed gives the same road everywhere.
    pub seed: u64,
    /// CSV file with header `x,z` [m], relative to the scenario file (profile `"file"`).
    pub path: String,
}

impl Default for Terrain {
    fn default() -> Self {
        Terrain {
            profile: ProfileKind::Step,
            height: 0.06,
            length: 0.25,
            start: 1.94,
            count: 3,
            spacing: 1.5,
            amplitude: 0.02,
            wavelength: 1.0,
            class: "C".into(),
            seed: 1,
            path: String::new(),
        }
    }
}

/// `[chassis]`: the tracked hull (docs/model.md §3, table of §13).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Chassis {
    /// Forward speed [m/s].
    pub speed: f64,
    /// Hull mass without the arm [kg].
    pub mass: f64,
    /// Hull pitch inertia about its own centre of gravity, without the arm [kg m^2].
    pub pitch_inertia: f64,
    /// Road-wheel stations, x in the hull frame from the hull's CG [m].
    pub wheel_x: Vec<f64>,
    /// Road-wheel radius [m].
    pub wheel_radius: f64,
    /// Unsprung mass per station [kg].
    pub wheel_mass: f64,
    /// Suspension stiffness per station [N/m].
    pub suspension_stiffness: f64,
    /// Suspension damping per station [N s/m].
    pub suspension_damping: f64,
    /// Track/ground contact stiffness per station [N/m].
    pub track_stiffness: f64,
    /// Track/ground contact damping per station [N s/m].
    pub track_damping: f64,
    /// Length of the track pad under each road wheel over which the road is averaged [m]; 0 is a
    /// rigid wheel on the road's envelope (docs/model.md §3, "Track contact").
    pub track_pad_length: f64,
    /// Hinge A in the hull frame from the hull's CG, `[a_x, a_z]` [m].
    pub hinge: [f64; 2],
    /// Height of the hull's CG above the flat ground at rest [m]; it places
    /// the robot in world coordinates (outputs, drawing) and does not change the dynamics.
    pub cg_height: f64,
    /// Optional CSV `t,z_A,theta[,x_A]` of measured base motion, relative to the scenario file.
    /// When set, the chassis model is replaced by this prescribed motion.
    pub motion: Option<String>,
}

impl Default for Chassis {
    fn default() -> Self {
        Chassis {
            speed: 0.6,
            mass: 180.0,
            pitch_inertia: 25.0,
            wheel_x: vec![-0.44, -0.22, 0.0, 0.22, 0.44],
            wheel_radius: 0.07,
            wheel_mass: 4.0,
            suspension_stiffness: 2.5e4,
            suspension_damping: 600.0,
            track_stiffness: 2.5e5,
            track_damping: 200.0,
            track_pad_length: 0.10,
            hinge: [0.30, 0.20],
            cg_height: 0.30,
            motion: None,
        }
    }
}

/// `[arm]`: the two-link manipulator (docs/model.md §4, paper Fig. 1).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Arm {
    /// Length of link AB [m].
    pub l1: f64,
    /// Length of link BC [m].
    pub l2: f64,
    /// Nominal angle of AB relative to the hull, counter-clockwise from +x [deg].
    pub alpha1_deg: f64,
    /// Nominal angle of BC relative to AB [deg].
    pub alpha2_deg: f64,
    /// Mass concentrated at hinge B [kg].
    pub m_b: f64,
    /// Mass concentrated at C, gripper without payload [kg].
    pub m_c: f64,
    /// Payload held at C [kg].
    pub payload: f64,
    /// Torsional stiffness of the rotary assembly at A [N m/rad]; its default is decided from
    /// two-way runs (docs/model.md §13, "The joint stiffnesses").
    pub c1: f64,
    /// Torsional stiffness of the rotary assembly at B [N m/rad].
    pub c2: f64,
    /// Viscous resistance of the assembly at A [N m s/rad].
    pub b1: f64,
    /// Viscous resistance of the assembly at B [N m s/rad].
    pub b2: f64,
}

impl Default for Arm {
    fn default() -> Self {
        Arm {
            l1: 0.70,
            l2: 0.60,
            alpha1_deg: 40.0,
            alpha2_deg: -70.0,
            m_b: 8.0,
            m_c: 5.0,
            payload: 0.0,
            c1: 4000.0,
            c2: 1800.0,
            b1: 6.0,
            b2: 3.0,
        }
    }
}

/// `[damper1]`, `[damper2]`: mounting, model and the model's parameters, as one flat table.
/// `model` selects the damper model; the table then holds the mounting keys, the heating keys
/// and the selected model's own keys, read straight into the core's parameter struct
/// ([`crate::damper::bingham::Bingham`], [`crate::damper::bouc_wen::BoucWen`],
/// [`crate::damper::maxwell::Maxwell`], [`crate::damper::Viscous`]). A key of another
/// model is an error; `--set damperN.model=...` switches models (see `super::damper_table`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DamperConfig {
    /// Where the damper sits.
    pub mount: MountConfig,
    /// The damper itself: force law with its parameters, and heating.
    pub damper: Damper,
}

impl DamperConfig {
    /// The default of `[damper2]`: the same damper, mounted at the elbow (docs/model.md §13).
    pub fn damper2_default() -> Self {
        DamperConfig {
            mount: MountConfig {
                mount_distance: 0.15,
                mount_angle_deg: 60.0,
                length: 0.20,
            },
            ..DamperConfig::default()
        }
    }

    /// The selected model.
    pub fn model(&self) -> DamperModel {
        self.damper.kind.model()
    }
}

pub use crate::damper::mount::MountConfig;

/// Control laws (docs/model.md §7).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Law {
    /// Constant per-damper currents `current1`, `current2` (also the passive off/on cases).
    #[default]
    Constant,
    /// Karnopp's skyhook: damp when the absolute rate of the body above the damper and the
    /// damper's relative rate agree in sign.
    Skyhook,
    /// Groundhook: damp the body below the damper (the hull for joint A).
    Groundhook,
    /// Blend of skyhook and groundhook forces, `hybrid_alpha` skyhook.
    Hybrid,
    /// Clipped feedback on the end-effector deviation `dC`.
    Feedback,
    /// Current pulses of `pulse_current`, `pulse_width` long every `pulse_period`.
    Pulse,
}

impl Law {
    /// The controller crate's law (the scenario's `control.law` is its serialised form).
    pub fn to_control(self) -> mrarm_control::laws::Law {
        use mrarm_control::laws::Law as C;
        match self {
            Law::Constant => C::Constant,
            Law::Skyhook => C::Skyhook,
            Law::Groundhook => C::Groundhook,
            Law::Hybrid => C::Hybrid,
            Law::Feedback => C::Feedback,
            Law::Pulse => C::Pulse,
        }
    }

    /// Every variant, in the order the docs list them.
    pub const ALL: [Law; 6] = [
        Law::Constant,
        Law::Skyhook,
        Law::Groundhook,
        Law::Hybrid,
        Law::Feedback,
        Law::Pulse,
    ];
}

/// On-off or continuous semi-active laws.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Switching {
    /// Full current when the law asks for damping, none otherwise.
    #[default]
    OnOff,
    /// The current that brings the damper force closest to the law's force.
    Continuous,
}

impl Switching {
    /// The controller crate's switching (the scenario's `control.switching` is its serialised
    /// form).
    pub fn to_control(self) -> mrarm_control::laws::Switching {
        match self {
            Switching::OnOff => mrarm_control::laws::Switching::OnOff,
            Switching::Continuous => mrarm_control::laws::Switching::Continuous,
        }
    }

    /// Every variant, in the order the docs list them.
    pub const ALL: [Switching; 2] = [Switching::OnOff, Switching::Continuous];
}

/// `[control]`: the mechatronic controller and its sensors.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Control {
    /// Control law.
    pub law: Law,
    /// Current of damper 1 for `law = "constant"` [A].
    pub current1: f64,
    /// Current of damper 2 for `law = "constant"` [A].
    pub current2: f64,
    /// Largest current the driver delivers [A].
    pub i_max: f64,
    /// Controller sample rate [Hz].
    pub sample_rate: f64,
    /// `"on-off"` or `"continuous"` for skyhook, groundhook and hybrid.
    pub switching: Switching,
    /// Skyhook damping [N m s/rad for the arm's joints, N s/m for the quarter car].
    pub skyhook_gain: f64,
    /// Groundhook damping [same units].
    pub groundhook_gain: f64,
    /// Skyhook share of `hybrid` [-].
    pub hybrid_alpha: f64,
    /// Stiffness of the `feedback` law on dC [N/m].
    pub feedback_kp: f64,
    /// Damping of the `feedback` law on dC' [N s/m].
    pub feedback_kd: f64,
    /// Pulse current of `pulse` [A].
    pub pulse_current: f64,
    /// Pulse period [s].
    pub pulse_period: f64,
    /// Pulse width [s].
    pub pulse_width: f64,
    /// Standard deviation of the joint-angle sensors' noise [rad].
    pub noise_angle: f64,
    /// Standard deviation of the rate sensors' noise (joint rates, hull gyro) [rad/s].
    pub noise_rate: f64,
    /// Standard deviation of the accelerometer's noise [m/s^2].
    pub noise_accel: f64,
    /// Standard deviation of the damper force sensors' noise [N].
    pub noise_force: f64,
    /// Resolution of the joint encoders [rad].
    pub resolution_angle: f64,
    /// Sensor-to-command delay [s], rounded to whole samples.
    pub delay: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
}

impl Default for Control {
    fn default() -> Self {
        Control {
            law: Law::Constant,
            current1: 1.0,
            current2: 1.0,
            i_max: 2.0,
            sample_rate: 1000.0,
            switching: Switching::OnOff,
            skyhook_gain: 40.0,
            groundhook_gain: 40.0,
            hybrid_alpha: 0.5,
            feedback_kp: 2000.0,
            feedback_kd: 400.0,
            pulse_current: 2.0,
            pulse_period: 0.1,
            pulse_width: 0.05,
            noise_angle: 0.0,
            noise_rate: 0.0,
            noise_accel: 0.0,
            noise_force: 0.0,
            resolution_angle: 0.0,
            delay: 0.0,
            seed: 1,
        }
    }
}

/// `[quarter_car]`: the two-mass oscillator of paper Fig. 3.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct QuarterCar {
    /// Sprung mass `m_s` [kg].
    pub sprung_mass: f64,
    /// Unsprung mass `m_u` [kg].
    pub unsprung_mass: f64,
    /// Suspension stiffness `k` [N/m].
    pub stiffness: f64,
    /// Tyre/track stiffness `k_t` [N/m].
    pub tyre_stiffness: f64,
    /// Forward speed over the road [m/s].
    pub speed: f64,
    /// Radius of the wheel that rolls on the road's envelope [m].
    pub wheel_radius: f64,
    /// Suspension damper: a damper table as `[damper1]`, mounted straight (stroke = suspension travel).
    pub damper: DamperConfig,
}

impl Default for QuarterCar {
    fn default() -> Self {
        QuarterCar {
            sprung_mass: 50.0,
            unsprung_mass: 6.0,
            stiffness: 2.5e4,
            tyre_stiffness: 2.5e5,
            speed: 0.6,
            wheel_radius: 0.07,
            damper: DamperConfig {
                damper: Damper {
                    kind: DamperKind::Viscous(Viscous { damping: 600.0 }),
                    ..Damper::default()
                },
                ..DamperConfig::default()
            },
        }
    }
}
