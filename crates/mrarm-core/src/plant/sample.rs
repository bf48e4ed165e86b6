//! One output sample (docs/model.md §12) and the output columns that read it: what each plant
//! produces, and what the CSV, the plots and the analyses read.

use crate::column_names as col;
use crate::plant::model::Model;
use crate::plant::Probe;
use crate::state::{State, MAX_STATES, MAX_WHEELS};

/// One row of the output time series. All SI; temperatures in degC.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time [s].
    pub t: f64,
    /// World x of hinge A [m] (the two-mass oscillator: of its wheel).
    pub x_a: f64,
    /// Displacement of A from its static height [m] (the two-mass oscillator: the road height
    /// under its wheel).
    pub z_a: f64,
    /// Hull pitch [rad], > 0 nose-up.
    pub theta: f64,
    /// The plant's two coordinates: the robot's joint deviations `q1, q2` [rad]; the two-mass
    /// oscillator's sprung and unsprung displacements `z_s, z_u` from static equilibrium [m].
    pub q: [f64; 2],
    /// World position of B [m].
    pub b: [f64; 2],
    /// World position of C [m].
    pub c: [f64; 2],
    /// Deviation of B from its nominal position, hull frame (x along, z normal) [m].
    pub d_b: [f64; 2],
    /// Deviation of C from its nominal position, hull frame [m].
    pub d_c: [f64; 2],
    /// Damper forces `R1, R2` [N], > 0 resisting extension.
    pub r: [f64; 2],
    /// Force components along the lever `R_i cos phi_i` [N].
    pub r_axial: [f64; 2],
    /// Force components across the lever `R_i sin phi_i` [N].
    pub r_normal: [f64; 2],
    /// Effective coil currents [A].
    pub i: [f64; 2],
    /// Damper temperatures [degC].
    pub temperature: [f64; 2],
    /// Total vertical track load [N].
    pub f_z: f64,
    /// Contact load per station [N].
    pub f_zi: [f64; MAX_WHEELS],
    /// Number of stations.
    pub stations: usize,
    /// Energy absorbed by each damper since t = 0 [J].
    pub energy: [f64; 2],
    /// Hull heave [m] (0 with prescribed motion).
    pub z_hull: f64,
    /// Damper extension rates [m/s].
    pub damper_rate: [f64; 2],
    /// Hull pitch rate [rad/s].
    pub pitch_rate: f64,
    /// Rates of `q`: the robot's joint rates [rad/s]; the two-mass oscillator's `z_s', z_u'`
    /// [m/s].
    pub dq: [f64; 2],
    /// Acceleration of C in the hull frame (x along, z normal) [m/s^2].
    pub acc_c: [f64; 2],
    /// Quarter car: acceleration of the sprung mass [m/s^2].
    pub body_acc: f64,
    /// Road-wheel displacements from their static heights [m] (0 with prescribed motion).
    pub z_w: [f64; MAX_WHEELS],
}

/// One output column: its name in the CSV (docs/model.md §12), its unit, and where its value
/// comes from. The CSV, the plots and the analyses read the same table
/// ([`crate::plant::Plant::columns`]).
#[derive(Clone, Debug)]
pub struct Column {
    /// Name, as in the CSV header.
    pub name: String,
    /// Unit (SI; temperatures in degC).
    pub unit: &'static str,
    /// What it holds, for listings (`mrarm outputs`, docs/outputs.md) and tooltips.
    pub meaning: &'static str,
    get: Get,
}

#[derive(Clone, Copy, Debug)]
enum Get {
    Field(fn(&Sample) -> f64),
    Station(usize),
}

impl Column {
    /// A column read from the sample by `get`.
    pub fn new(
        name: &str,
        unit: &'static str,
        meaning: &'static str,
        get: fn(&Sample) -> f64,
    ) -> Column {
        Column {
            name: name.to_string(),
            unit,
            meaning,
            get: Get::Field(get),
        }
    }

    /// The contact load of station `i` (0-based), `F_z{i+1}` [N].
    pub fn station(i: usize) -> Column {
        Column {
            name: col::station(i),
            unit: "N",
            meaning: "contact load of road-wheel station i, in the order of chassis.wheel_x",
            get: Get::Station(i),
        }
    }

    /// Simulated time, the first column of every plant.
    pub fn time() -> Column {
        Column::new(col::T, "s", "simulated time", |s| s.t)
    }

    /// The column's value in sample `s`.
    pub fn value(&self, s: &Sample) -> f64 {
        match self.get {
            Get::Field(f) => f(s),
            Get::Station(i) => s.f_zi[i],
        }
    }
}

impl Sample {
    /// Builds the sample from an evaluation already made at `state`.
    pub fn from_probe(model: &Model, state: &State, p: &Probe) -> Sample {
        model.plant.sample(model, state, p)
    }

    /// Magnitude of `dB` [m] (a square root, exactly rounded: displacements are far from the
    /// overflow that `hypot` guards against).
    pub fn d_b_abs(&self) -> f64 {
        (self.d_b[0] * self.d_b[0] + self.d_b[1] * self.d_b[1]).sqrt()
    }

    /// Magnitude of `dC` [m].
    pub fn d_c_abs(&self) -> f64 {
        (self.d_c[0] * self.d_c[0] + self.d_c[1] * self.d_c[1]).sqrt()
    }

    /// The CSV column names of a model (see [`crate::plant::Plant::columns`]).
    pub fn columns_of(model: &Model) -> Vec<String> {
        model
            .plant
            .columns(model)
            .into_iter()
            .map(|c| c.name)
            .collect()
    }

    /// The values in the order of [`Sample::columns_of`].
    pub fn values_of(&self, columns: &[Column]) -> Vec<f64> {
        columns.iter().map(|c| c.value(self)).collect()
    }
}

impl Sample {
    /// Evaluates the outputs of `state` (one right-hand-side evaluation).
    pub fn of(model: &Model, state: &State) -> Sample {
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        crate::plant::rhs(model, state.t, &state.y, state.command, &mut dy, &mut p);
        Sample::from_probe(model, state, &p)
    }
}
