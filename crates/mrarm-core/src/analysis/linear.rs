//! Linearisation at the static equilibrium (docs/model.md §10): modes and frequency responses.
//!
//! Every damper is replaced by its equivalent viscous damper at a stated rod-speed amplitude `V`
//! (harmonic balance: the coefficient that absorbs the same energy per cycle,
//! `c_eq = (1 / (pi V)) int_0^2pi R(V cos phi) cos phi dphi` with the damper's steady
//! characteristic at ambient temperature); then the right-hand side is differentiated by central
//! differences around the equilibrium: `x'' = K x + C x' (+ inputs)`, `A = [[0, I], [K, C]]`.

use crate::damper::thermal::Thermal;
use crate::damper::{Damper, DamperKind, Viscous};
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use crate::plant::model::Model;
use crate::plant::{rhs, Probe};
use crate::scenario::registry::DAMPER_TABLES;
use crate::scenario::{DamperConfig, ProfileKind, Scenario};
use crate::state::MAX_STATES;
use nalgebra::{Complex, DMatrix, DVector};

/// Equivalent viscous coefficient [N s/m] of a damper at rod-speed amplitude `v` [m/s] and
/// current `i` [A].
pub fn equivalent_damping(d: &Damper, v: f64, i: f64) -> f64 {
    let n = 720;
    let t = d.thermal.ambient;
    let sum: f64 = (0..n)
        .map(|k| {
            let phi = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
            d.steady_force(v * phi.lcos(), i, t) * phi.lcos()
        })
        .sum();
    sum * std::f64::consts::TAU / n as f64 / (std::f64::consts::PI * v)
}

/// Equivalent viscous coefficient [N s/m] of a robot's damper at rod speed `v` [m/s]: a damper
/// that acts on its joint directly (rotary shear) is linearised at the joint rate `v / lever`
/// and referred to the mounting, so that the viscous damper that replaces it gives the same
/// joint torque.
fn joint_equivalent(cfg: &DamperConfig, v: f64, i: f64) -> f64 {
    if cfg.damper.acts_on_joint() {
        let lever = crate::damper::mount::Mount::from_config(&cfg.mount)
            .at(0.0)
            .lever;
        equivalent_damping(&cfg.damper, v / lever.abs(), i) / (lever * lever)
    } else {
        equivalent_damping(&cfg.damper, v, i)
    }
}

/// The equivalent viscous coefficients [N s/m] of a scenario's two dampers (for the quarter car
/// its suspension damper and none) at rod-speed amplitude `v` [m/s] and the scenario's currents.
pub fn scenario_equivalent_damping(s: &Scenario, v: f64) -> [f64; 2] {
    let [d1, d2] = crate::plant::Plant::of(s).dampers(s);
    [
        equivalent_damping(&d1, v, s.control.current1),
        equivalent_damping(&d2, v, s.control.current2),
    ]
}

fn as_viscous(cfg: &DamperConfig, c: f64) -> DamperConfig {
    let kind = if c > 0.0 {
        DamperKind::Viscous(Viscous { damping: c })
    } else {
        DamperKind::None
    };
    DamperConfig {
        mount: cfg.mount.clone(),
        damper: Damper {
            kind,
            thermal: Thermal {
                viscosity_coefficient: 0.0,
                ..cfg.damper.thermal.clone()
            },
        },
    }
}

/// The rod speed [m/s] at which the modes and the linear frequency response take an MR damper's
/// equivalent viscous coefficient unless told otherwise (`--velocity`).
pub const EQUIVALENT_VELOCITY: f64 = 0.02;

/// The scenario with every damper replaced by its equivalent viscous damper at rod speed `v`
/// [m/s], on a flat road; `fixed_hull` holds the hull still (the arm alone).
pub fn linear_scenario(s: &Scenario, v: f64, fixed_hull: bool) -> SimResult<Scenario> {
    if !(v.is_finite() && v > 0.0 && v <= 10.0) {
        return Err(SimError::invalid("--velocity", v, "0 < value <= 10 m/s"));
    }
    let mut l = s.clone();
    let currents = [s.control.current1, s.control.current2, s.control.current1];
    let tables = [&mut l.damper1, &mut l.damper2, &mut l.quarter_car.damper];
    for (t, ((table, name), i)) in tables
        .into_iter()
        .zip(DAMPER_TABLES)
        .zip(currents)
        .enumerate()
    {
        // the arm's dampers are referred to their joints (a rotary damper acts there directly)
        let c = if t < 2 {
            joint_equivalent(table, v, i)
        } else {
            equivalent_damping(&table.damper, v, i)
        };
        if !c.is_finite() {
            return Err(SimError::Physics {
                message: format!(
                    "{name} (model \"{}\") has no finite equivalent viscous damping at {v} m/s: \
                     check its parameters (a Bouc-Wen damper needs gamma + beta > 0)",
                    crate::scenario::model_name(table.model())
                ),
            });
        }
        *table = as_viscous(table, c);
    }
    l.terrain.profile = ProfileKind::Flat;
    l.chassis.motion = fixed_hull.then(|| FIXED.to_string());
    if fixed_hull {
        l.sim.coupling = Some(crate::scenario::Coupling::OneWay);
    }
    l.sim.duration = 1.0;
    l.sim.dt = None;
    Ok(l)
}

/// Name of the built-in still base motion used by `fixed_hull`.
pub const FIXED: &str = "(fixed hull)";

/// Resolves [`FIXED`] to a motion file of zeros.
pub fn read_fixed(path: &str) -> SimResult<String> {
    if path == FIXED {
        Ok("t,z_A,theta\n0,0,0\n1,0,0\n2,0,0\n3,0,0\n".into())
    } else {
        Err(SimError::Data {
            file: path.into(),
            line: None,
            message: "not available to the linearisation".into(),
        })
    }
}

/// A linearised model: the mechanical coordinates, their names, and `A`.
#[derive(Clone, Debug)]
pub struct Linear {
    /// Names of the coordinates (`z`, `theta`, `z_w1`, ..., `q1`, `q2`; `z_s`, `z_u`).
    pub names: Vec<String>,
    /// Position indices in the state vector.
    pub pos: Vec<usize>,
    /// Velocity indices in the state vector.
    pub vel: Vec<usize>,
    /// The state matrix `[[0, I], [K, C]]` (2n x 2n).
    pub a: DMatrix<f64>,
}

/// Linearises a model at its initial (equilibrium) state; a matrix that is not finite (a
/// degenerate damper model, for example) is an error naming the dampers.
pub fn linearize(model: &Model) -> SimResult<Linear> {
    let lay = model.layout;
    let dofs = model.plant.dofs(&lay);
    let names: Vec<String> = dofs.iter().map(|d| d.0.clone()).collect();
    let pos: Vec<usize> = dofs.iter().map(|d| d.1).collect();
    let vel: Vec<usize> = dofs.iter().map(|d| d.2).collect();
    let n = pos.len();
    let x0 = model.initial_state();
    let acc = |y: &[f64; MAX_STATES]| {
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        rhs(model, 0.0, y, x0.command, &mut dy, &mut p);
        vel.iter().map(|&j| dy[j]).collect::<Vec<f64>>()
    };
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    for (col, &j) in pos.iter().chain(vel.iter()).enumerate() {
        let h = 1e-7;
        let (mut yp, mut ym) = (x0.y, x0.y);
        yp[j] += h;
        ym[j] -= h;
        let (fp, fm) = (acc(&yp), acc(&ym));
        for i in 0..n {
            a[(n + i, col)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    if a.iter().any(|x| !x.is_finite()) {
        let dampers: Vec<String> = (0..2)
            .filter(|&k| model.dampers[k].kind.model() != crate::damper::DamperModel::None)
            .map(|k| {
                format!(
                    "{} (model \"{}\")",
                    crate::plant::damper_table(&model.scenario, k),
                    crate::scenario::model_name(model.dampers[k].kind.model())
                )
            })
            .collect();
        return Err(SimError::Physics {
            message: format!(
                "the linearised model is not finite (NaN or infinite stiffness or damping): check the \
                 parameters of {}; a Bouc-Wen damper needs gamma + beta > 0 and n >= 1 to have a \
                 linear equivalent",
                if dampers.is_empty() {
                    "the arm and chassis".to_string()
                } else {
                    dampers.join(" and ")
                }
            ),
        });
    }
    Ok(Linear { names, pos, vel, a })
}

/// Most QR iterations of the eigenvalue solver per eigenvalue.
const MAX_SCHUR_ITERATIONS_PER_ROW: usize = 200;

/// One mode of the linearised system.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Mode {
    /// Undamped natural frequency `|lambda| / 2 pi` [Hz].
    pub frequency_hz: f64,
    /// Damping ratio `-Re(lambda) / |lambda|` [-].
    pub damping_ratio: f64,
    /// Mode shape over the coordinates, largest component 1 (real part after aligning its phase).
    pub shape: Vec<f64>,
    /// Imaginary part of the same normalised shape (0 for the largest component): the mode moves
    /// the coordinates as `Re((shape + i shape_imag) e^(i w t)) = shape cos(w t) - shape_imag
    /// sin(w t)`; a damped mode's components lag one another.
    pub shape_imag: Vec<f64>,
}

/// The oscillatory modes, sorted by frequency; an eigenvalue solver that does not converge within
/// its bound of iterations is an error.
pub fn modes(lin: &Linear) -> SimResult<Vec<Mode>> {
    let n = lin.pos.len();
    let eig = nalgebra::linalg::Schur::try_new(
        lin.a.clone(),
        f64::EPSILON,
        MAX_SCHUR_ITERATIONS_PER_ROW * lin.a.nrows().max(1),
    )
    .ok_or_else(|| SimError::Physics {
        message: "the eigenvalue solver did not converge on the linearised model".into(),
    })?
    .complex_eigenvalues();
    let mut out: Vec<Mode> = eig
        .iter()
        .filter(|l| l.im > 1e-6)
        .map(|l| {
            let w = l.norm();
            let shape = shape_of(&lin.a, *l, n);
            Mode {
                frequency_hz: w / std::f64::consts::TAU,
                damping_ratio: -l.re / w,
                shape: shape.iter().map(|c| c.re).collect(),
                shape_imag: shape.iter().map(|c| c.im).collect(),
            }
        })
        .collect();
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(out)
}

/// The eigenvector of eigenvalue `l` by inverse iteration; its position part, normalised to its
/// largest component.
fn shape_of(a: &DMatrix<f64>, l: Complex<f64>, n: usize) -> Vec<Complex<f64>> {
    let m = a.map(|x| Complex::new(x, 0.0));
    let shift = l * Complex::new(1.0 + 1e-9, 1e-9);
    let sys = m - DMatrix::from_diagonal_element(2 * n, 2 * n, shift);
    let lu = sys.lu();
    let mut v = DVector::from_element(2 * n, Complex::new(1.0, 0.3));
    for _ in 0..4 {
        if let Some(w) = lu.solve(&v) {
            let norm = w.norm();
            v = w / Complex::new(norm, 0.0);
        }
    }
    let (imax, _) = (0..n)
        .map(|i| (i, v[i].norm()))
        .fold((0, 0.0), |b, x| if x.1 > b.1 { x } else { b });
    let r = v[imax];
    (0..n).map(|i| v[i] / r).collect()
}

/// The complex response `(j w I - A)^-1 b` [per unit input].
pub fn response(
    a: &DMatrix<f64>,
    b: &DVector<Complex<f64>>,
    w: f64,
) -> Option<DVector<Complex<f64>>> {
    let n = a.nrows();
    let m = DMatrix::from_diagonal_element(n, n, Complex::new(0.0, w))
        - a.map(|x| Complex::new(x, 0.0));
    m.lu().solve(b)
}

/// Builds the linear model of a scenario (see [`linear_scenario`]); `read` resolves its files.
pub fn linear_model(
    s: &Scenario,
    v: f64,
    fixed_hull: bool,
    read: crate::plant::model::ReadFile,
) -> SimResult<Model> {
    let l = linear_scenario(s, v, fixed_hull)?;
    Model::build(&l, &|p| if p == FIXED { read_fixed(p) } else { read(p) })
}
