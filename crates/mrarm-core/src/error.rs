//! Errors of the core: every bad input becomes one of these values, never a panic.

use std::fmt;

/// Everything that can go wrong while reading a scenario or running it.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// A scenario file (or preset) could not be read or parsed.
    Parse {
        /// The file (or preset name) that failed.
        file: String,
        /// What the parser said, including the line and key where known.
        message: String,
    },
    /// A key holds a value outside its allowed range or set.
    Invalid {
        /// The dotted key, e.g. `terrain.height`.
        key: String,
        /// The offending value as written.
        value: String,
        /// What is allowed, e.g. `0 < value <= 0.5 m`.
        allowed: String,
    },
    /// A `--set KEY=VALUE` override is malformed or names an unknown key.
    Override {
        /// The override as given.
        given: String,
        /// Why it was refused.
        reason: String,
    },
    /// A sweep axis `KEY=START:STOP:N` (`--param`) is malformed.
    Axis {
        /// The axis as given.
        given: String,
        /// Why it was refused.
        reason: String,
    },
    /// A data file (road profile, measured motion) is unreadable or malformed.
    Data {
        /// The file.
        file: String,
        /// The 1-based line, when the problem is in one line.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The physical set-up has no static equilibrium or is otherwise impossible.
    Physics {
        /// What is wrong and which keys to change.
        message: String,
    },
    /// The integration produced a non-finite value.
    Diverged {
        /// Simulated time [s] at which the state stopped being finite.
        t: f64,
        /// What went wrong, e.g. `q1 is not finite`.
        quantity: String,
    },
    /// The hull pitched past the limit of the run (`MAX_PITCH` of the run module) at the rate
    /// of a falling body: the robot tips over, which the pitch-plane model with vertical
    /// contacts does not cover (a physical end of the run, not a numerical one).
    TippedOver {
        /// Simulated time [s] at which the pitch passed the limit.
        t: f64,
        /// The pitch then [rad].
        pitch: f64,
        /// The limit [rad].
        limit: f64,
    },
    /// A joint of the arm left the small-oscillation model's range (`MAX_JOINT_DEVIATION` of the
    /// run module) at the rate of a swinging arm: a soft or heavily loaded joint without enough
    /// damping swings wider than the model covers (a physical end of the run, not a numerical
    /// one; an integration blowing up passes the range faster, `MAX_SWING_PER_STEP`, and is
    /// [`SimError::Diverged`]).
    ArmOutOfRange {
        /// Simulated time [s] at which the joint passed the range.
        t: f64,
        /// The joint, 1 (A, the shoulder) or 2 (B, the elbow).
        joint: usize,
        /// Its deviation then [rad].
        deviation: f64,
        /// The range [rad].
        limit: f64,
        /// The keys of the joint's stiffness and viscous resistance (`arm.c1`, `arm.b1` at A).
        keys: [&'static str; 2],
    },
    /// Writing an output failed.
    Io {
        /// The file.
        file: String,
        /// The system's message.
        message: String,
    },
}

impl SimError {
    /// Shorthand for [`SimError::Invalid`].
    pub fn invalid(key: &str, value: impl fmt::Display, allowed: impl Into<String>) -> Self {
        SimError::Invalid {
            key: key.to_string(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Parse { file, message } => write!(f, "{file}: {message}"),
            SimError::Invalid {
                key,
                value,
                allowed,
            } => write!(f, "invalid value for `{key}`: {value} (allowed: {allowed})"),
            SimError::Override { given, reason } => write!(f, "--set {given}: {reason}"),
            SimError::Axis { given, reason } => write!(f, "--param {given}: {reason}"),
            SimError::Data {
                file,
                line: Some(line),
                message,
            } => write!(f, "{file}, line {line}: {message}"),
            SimError::Data {
                file,
                line: None,
                message,
            } => write!(f, "{file}: {message}"),
            SimError::Physics { message } => write!(f, "{message}"),
            SimError::Diverged { t, quantity } => write!(
                f,
                "the simulation diverged at t = {t:.6} s ({quantity}); \
                 reduce sim.dt or check stiffnesses and masses"
            ),
            SimError::TippedOver { t, limit, .. } => write!(
                f,
                "the robot tips over at t = {t:.3} s: its hull pitched past {:.0} degrees, beyond what \
                 the pitch-plane model covers; lower terrain.height or chassis.speed, lighten the arm \
                 (arm.m_b, arm.m_c, arm.payload) or stiffen the suspension",
                limit.to_degrees()
            ),
            SimError::ArmOutOfRange {
                t,
                joint,
                limit,
                keys,
                ..
            } => write!(
                f,
                "the arm swings out of the model's range at t = {t:.3} s: joint q{joint} ({}) \
                 deviated more than {limit} rad from its nominal angle, beyond what the \
                 small-oscillation model covers; stiffen or damp that joint ({}, {}, the damper \
                 current) or lighten the arm (arm.m_b, arm.m_c, arm.payload)",
                joint_name(*joint),
                keys[0],
                keys[1],
            ),
            SimError::Io { file, message } => write!(f, "{file}: {message}"),
        }
    }
}

/// The arm's joint `k` (1 or 2) as the model card names it.
fn joint_name(k: usize) -> &'static str {
    if k == 1 {
        "A, the shoulder"
    } else {
        "B, the elbow"
    }
}

impl std::error::Error for SimError {}

/// Result type of the core.
pub type SimResult<T> = Result<T, SimError>;
