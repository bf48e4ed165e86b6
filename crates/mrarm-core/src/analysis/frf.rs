//! Frequency response (docs/model.md §10): transmissibility from `z_A`, `theta` or the road to
//! an output, from the linearised model or from stepped-sine runs of the full model.
//!
//! Inputs: `z_A` and `theta` move hinge A of an arm on an otherwise still hull (prescribed base
//! motion); `road` drives the chassis (or the quarter car), each wheel seeing the road later by
//! its distance behind the front wheel over the speed. Outputs are the linear combinations of the
//! coordinates named by [`output_names`], in the hull frame.

use crate::analysis::linear::{linear_model, linearize, response};
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use crate::plant::model::{Model, ReadFile};
use crate::plant::{rhs, Probe};
use crate::run::Simulation;
use crate::scenario::{ProfileKind, Scenario};
use crate::state::MAX_STATES;
use nalgebra::{Complex, DVector};

/// Where a frequency-response output exists.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Exists {
    /// On the robot's arm, on a still hull or a moving one.
    Arm,
    /// On the robot's hull, which only the road moves.
    MovingHull,
    /// On the two-mass oscillator.
    Oscillator,
}

/// One output a frequency response can have: a linear combination of the linear model's
/// coordinates (its name is the coordinate's or the output column's), and the output column
/// that the stepped-sine runs read (its unit is the response's numerator).
#[derive(Clone, Copy, Debug)]
struct FrfOutput {
    name: &'static str,
    column: &'static str,
    exists: Exists,
}

/// Every frequency-response output, in the order the command line and the app list them.
const FRF_OUTPUTS: &[FrfOutput] = &[
    FrfOutput {
        name: "dC_z",
        column: "dC_z",
        exists: Exists::Arm,
    },
    FrfOutput {
        name: "dC_x",
        column: "dC_x",
        exists: Exists::Arm,
    },
    FrfOutput {
        name: "dB_z",
        column: "dB_z",
        exists: Exists::Arm,
    },
    FrfOutput {
        name: "dB_x",
        column: "dB_x",
        exists: Exists::Arm,
    },
    FrfOutput {
        name: "q1",
        column: "q1",
        exists: Exists::Arm,
    },
    FrfOutput {
        name: "q2",
        column: "q2",
        exists: Exists::Arm,
    },
    // the hull's heave coordinate of the linear model is `z`; its output column `z_hull`
    FrfOutput {
        name: "z",
        column: "z_hull",
        exists: Exists::MovingHull,
    },
    FrfOutput {
        name: "theta",
        column: "theta",
        exists: Exists::MovingHull,
    },
    FrfOutput {
        name: "z_s",
        column: "z_s",
        exists: Exists::Oscillator,
    },
    FrfOutput {
        name: "z_u",
        column: "z_u",
        exists: Exists::Oscillator,
    },
];

/// The output names `frf --output` accepts, over every model.
pub fn output_names() -> Vec<&'static str> {
    FRF_OUTPUTS.iter().map(|o| o.name).collect()
}

fn frf_output(name: &str) -> SimResult<&'static FrfOutput> {
    FRF_OUTPUTS
        .iter()
        .find(|o| o.name == name)
        .ok_or_else(|| SimError::invalid("--output", name, output_names().join(", ")))
}

/// The outputs the scenario's model has for `input`, in [`output_names`]' order; none where the
/// model lacks the input (`z_A` and `theta` move hinge A of an arm).
pub fn outputs_for(s: &Scenario, input: Input) -> Vec<&'static str> {
    let has_arm = crate::plant::Plant::of(s).has_arm();
    if !has_arm && input.fixed_hull() {
        return Vec::new();
    }
    FRF_OUTPUTS
        .iter()
        .filter(|o| match o.exists {
            Exists::Arm => has_arm,
            Exists::MovingHull => has_arm && !input.fixed_hull(),
            Exists::Oscillator => !has_arm,
        })
        .map(|o| o.name)
        .collect()
}

/// The unit of the response from `input` to `output` (`"m/m"`, `"rad/m"`, ...): the output
/// column's unit over the input's.
pub fn transfer_unit(output: &str, input: Input) -> SimResult<String> {
    let o = frf_output(output)?;
    let unit = crate::plant::column_unit(o.column).unwrap_or("");
    Ok(format!("{unit}/{}", input.unit()))
}

/// Checks that the scenario's model has `input` and `output`: `z_A` and `theta` move hinge A of
/// an arm, which the two-mass oscillator does not have; each model has its own outputs. The error
/// names the input or output, the model, and what the model has.
pub fn check_input_output(s: &Scenario, input: Input, output: &str) -> SimResult<()> {
    let has_arm = crate::plant::Plant::of(s).has_arm();
    let model = crate::scenario::registry::names_of(&[s.model]).join("");
    let inputs: &[Input] = if has_arm { &Input::ALL } else { &[Input::Road] };
    if !inputs.contains(&input) {
        let names: Vec<&str> = inputs.iter().map(|i| i.name()).collect();
        return Err(SimError::invalid(
            "--input",
            input.name(),
            format!(
                "an input of the {model} model, which has only: {}",
                names.join(", ")
            ),
        ));
    }
    let outputs = outputs_for(s, input);
    if !outputs.contains(&output) {
        let hull = if has_arm && input.fixed_hull() {
            format!(" with input {} (the hull is held still)", input.name())
        } else {
            String::new()
        };
        return Err(SimError::invalid(
            "--output",
            output,
            format!(
                "an output of the {model} model{hull}, which has: {}",
                outputs.join(", ")
            ),
        ));
    }
    Ok(())
}

/// The frequency response's settings that `mrarm frf`, the app's FRF view and the Python
/// package default to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrfOptions {
    /// Lowest frequency [Hz].
    pub fmin: f64,
    /// Highest frequency [Hz].
    pub fmax: f64,
    /// Number of frequencies, log-spaced.
    pub points: usize,
    /// Excitation amplitude of the stepped sines [m, or rad for `theta`].
    pub amplitude: f64,
    /// Rod speed for the dampers' equivalent viscous coefficients of the linear response [m/s].
    pub velocity: f64,
}

impl Default for FrfOptions {
    fn default() -> Self {
        FrfOptions {
            fmin: 0.5,
            fmax: 30.0,
            points: 60,
            amplitude: 0.002,
            velocity: crate::analysis::linear::EQUIVALENT_VELOCITY,
        }
    }
}

/// Excitation of a frequency response.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Vertical motion of hinge A [m].
    ZA,
    /// Hull pitch [rad].
    Theta,
    /// Road height under the front wheel [m].
    Road,
}

impl Input {
    /// Every input.
    pub const ALL: [Input; 3] = [Input::ZA, Input::Theta, Input::Road];

    /// Its name: `z_A`, `theta` or `road`.
    pub fn name(self) -> &'static str {
        match self {
            Input::ZA => "z_A",
            Input::Theta => "theta",
            Input::Road => "road",
        }
    }

    /// Parses `z_A`, `theta` or `road`.
    pub fn parse(s: &str) -> SimResult<Input> {
        Input::ALL
            .into_iter()
            .find(|i| i.name() == s)
            .ok_or_else(|| SimError::invalid("--input", s, "z_A, theta or road"))
    }

    /// Its unit: `m` for `z_A` and the road, `rad` for `theta`.
    pub fn unit(self) -> &'static str {
        match self {
            Input::Theta => "rad",
            Input::ZA | Input::Road => "m",
        }
    }

    /// Whether the arm sits on a still hull for this input.
    pub fn fixed_hull(self) -> bool {
        self != Input::Road
    }
}

/// One point of a frequency response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrfPoint {
    /// Frequency [Hz].
    pub f: f64,
    /// Magnitude [output unit per input unit].
    pub magnitude: f64,
    /// Phase [deg], output relative to input.
    pub phase_deg: f64,
}

/// Output row `c` over the coordinates of a linear model (positions only).
fn output_row(model: &Model, names: &[String], output: &str) -> SimResult<Vec<f64>> {
    let mut c = vec![0.0; names.len()];
    let idx = |n: &str| names.iter().position(|x| x == n);
    let set = |c: &mut Vec<f64>, n: &str, v: f64| -> SimResult<()> {
        let i = idx(n).ok_or_else(|| {
            SimError::invalid(
                "--output",
                output,
                format!("one of the model's: {}", names.join(", ")),
            )
        })?;
        c[i] += v;
        Ok(())
    };
    match output {
        "q1" | "q2" | "z" | "theta" | "z_s" | "z_u" => set(&mut c, output, 1.0)?,
        "dC_z" | "dC_x" | "dB_z" | "dB_x" => {
            let arm = &model.arm;
            let p = arm.pose([0.0, 0.0], 0.0, [0.0, 0.0]);
            let point = if output.starts_with("dC") { p.c } else { p.b };
            let comp = if output.ends_with('z') { 1 } else { 0 };
            // hull-frame Jacobian at the nominal pose: d point / d q1 = perp(point - A), d C / d q2 = perp(C - B)
            let j1 = [-point[1], point[0]];
            set(&mut c, "q1", j1[comp])?;
            if output.starts_with("dC") {
                let j2 = [-(p.c[1] - p.b[1]), p.c[0] - p.b[0]];
                set(&mut c, "q2", j2[comp])?;
            }
        }
        _ => {
            return Err(SimError::invalid(
                "--output",
                output,
                output_names().join(", "),
            ))
        }
    }
    Ok(c)
}

/// `points` frequencies from `fmin` to `fmax` [Hz], evenly spaced on a log scale.
pub fn log_frequencies(fmin: f64, fmax: f64, points: usize) -> SimResult<Vec<f64>> {
    if !(fmin.is_finite() && fmin > 0.0 && fmax > fmin && fmax <= 1000.0) {
        return Err(SimError::invalid(
            "--fmin/--fmax",
            format!("{fmin} / {fmax}"),
            "0 < fmin < fmax <= 1000 Hz",
        ));
    }
    if !(2..=10_000).contains(&points) {
        return Err(SimError::invalid("--points", points, "2 to 10000"));
    }
    Ok((0..points)
        .map(|k| fmin * (fmax / fmin).lpowf(k as f64 / (points - 1) as f64))
        .collect())
}

/// The linear frequency response at the frequencies `fs` [Hz].
pub fn linear_frf(
    s: &Scenario,
    input: Input,
    output: &str,
    fs: &[f64],
    v_eq: f64,
    read: ReadFile,
) -> SimResult<Vec<FrfPoint>> {
    check_input_output(s, input, output)?;
    let model = linear_model(s, v_eq, input.fixed_hull(), read)?;
    let lin = linearize(&model)?;
    let n = lin.pos.len();
    let c = output_row(&model, &lin.names, output)?;
    // input columns: d(accelerations)/d(input and its derivatives)
    let x0 = model.initial_state();
    let acc_of = |y: &[f64; MAX_STATES], base: Option<(f64, f64, f64, f64)>| -> Vec<f64> {
        match base {
            Some((az, th, dth, ddth)) => {
                let lay = model.layout;
                let q = [y[lay.arm], y[lay.arm + 1]];
                let dq = [y[lay.arm + 2], y[lay.arm + 3]];
                let mut dy = [0.0; MAX_STATES];
                let mut p = Probe::default();
                rhs(&model, 0.0, y, x0.command, &mut dy, &mut p);
                // the damper torques at the equilibrium do not depend on the base input
                let tau = [
                    -p.damper[0].force * p.mount[0].lever,
                    -p.damper[1].force * p.mount[1].lever,
                ];
                model
                    .arm
                    .accelerations(th, dth, ddth, [0.0, az], q, dq, tau)
                    .to_vec()
            }
            None => vec![],
        }
    };
    let mut out = Vec::with_capacity(fs.len());
    for &f in fs {
        let w = std::f64::consts::TAU * f;
        let mut b = DVector::from_element(2 * n, Complex::new(0.0, 0.0));
        match input {
            Input::ZA | Input::Theta => {
                let h = 1e-6;
                let d = |k: usize| {
                    let mut p = [0.0; 4];
                    let mut m = [0.0; 4];
                    p[k] = h;
                    m[k] = -h;
                    let (ap, am) = (
                        acc_of(&x0.y, Some((p[0], p[1], p[2], p[3]))),
                        acc_of(&x0.y, Some((m[0], m[1], m[2], m[3]))),
                    );
                    [(ap[0] - am[0]) / (2.0 * h), (ap[1] - am[1]) / (2.0 * h)]
                };
                let jw = Complex::new(0.0, w);
                let col = if input == Input::ZA {
                    // z_A'' = -w^2 z_A
                    d(0).map(|x| Complex::new(x * -w * w, 0.0))
                } else {
                    let (a, bb, cc) = (d(1), d(2), d(3));
                    [0, 1].map(|i| Complex::new(a[i], 0.0) + jw * bb[i] + jw * jw * cc[i])
                };
                b[n] = col[0];
                b[n + 1] = col[1];
            }
            Input::Road => {
                for (dof, gain) in model.plant.road_input(&model, w) {
                    let j = lin.names.iter().position(|x| *x == dof).unwrap_or(0);
                    b[n + j] = gain;
                }
            }
        }
        let x = response(&lin.a, &b, w).ok_or_else(|| SimError::Physics {
            message: format!("the linear system is singular at {f} Hz"),
        })?;
        let y: Complex<f64> = (0..n).map(|i| x[i] * c[i]).sum();
        out.push(FrfPoint {
            f,
            magnitude: y.norm(),
            phase_deg: crate::parts::oscillator::wrap_deg(y.arg().to_degrees()),
        });
    }
    Ok(out)
}

/// The response from stepped-sine runs of the full model: for each frequency, `settle` s and then
/// 10 cycles of excitation with amplitude `amplitude` [m or rad]; the output's fundamental by a
/// single-frequency Fourier sum over the last 10 cycles.
pub fn nonlinear_frf(
    s: &Scenario,
    input: Input,
    output: &str,
    fs: &[f64],
    amplitude: f64,
    read: ReadFile,
) -> SimResult<Vec<FrfPoint>> {
    let column_name = frf_output(output)?.column;
    check_input_output(s, input, output)?;
    if !(amplitude.is_finite() && amplitude > 0.0 && amplitude <= 0.1) {
        return Err(SimError::invalid(
            "--amplitude",
            amplitude,
            "0 < value <= 0.1",
        ));
    }
    let run_length = |f: f64| (3.0f64).max(20.0 / f) + 10.0 / f;
    // the runs' work up front: their simulated time over the model's step
    let dt = Model::build(s, read)?.dt;
    let total: f64 = fs.iter().map(|&f| run_length(f) / dt).sum();
    crate::budget::within(
        "--fmin",
        fs.iter().cloned().fold(f64::INFINITY, f64::min),
        "integration steps over all stepped sines",
        total,
        crate::budget::MAX_RIG_STEPS,
        &format!("each frequency runs 20 periods to settle and 10 to measure at a step of {dt:.1e} s: raise --fmin or use fewer --points"),
    )?;
    let mut out = vec![];
    for &f in fs {
        let w = std::f64::consts::TAU * f;
        let settle = (3.0f64).max(20.0 / f);
        let duration = run_length(f);
        let mut sc = s.clone();
        sc.sim.duration = duration;
        sc.sim.output_rate = (f * 200.0).clamp(200.0, 20_000.0);
        let mut phase0 = 0.0;
        let motion_text;
        match input {
            Input::ZA | Input::Theta => {
                let pts = ((duration * f * 100.0).ceil() as usize).max(400);
                // an explicit x_A keeps hinge A still: theta turns the arm about A, as in the
                // linear response (without the column x_A would follow the hull's pitch about O)
                let mut t = String::from("t,z_A,theta,x_A\n");
                for k in 0..=pts {
                    let tk = duration * k as f64 / pts as f64;
                    let v = amplitude * (w * tk).lsin();
                    let (z, th) = if input == Input::ZA {
                        (v, 0.0)
                    } else {
                        (0.0, v)
                    };
                    t.push_str(&format!("{tk},{z},{th},0\n"));
                }
                motion_text = t;
                sc.chassis.motion = Some(crate::analysis::linear::FIXED.into());
                sc.terrain.profile = ProfileKind::Flat;
            }
            Input::Road => {
                let v = crate::plant::speed(&sc);
                if v <= 0.0 {
                    return Err(SimError::invalid(
                        crate::plant::speed_key(&sc),
                        v,
                        "> 0 for a road input",
                    ));
                }
                motion_text = String::new();
                sc.terrain.profile = ProfileKind::Sine;
                sc.terrain.amplitude = amplitude;
                sc.terrain.wavelength = v / f;
                sc.terrain.start = -100.0;
                let front = crate::plant::front_contact_x(&sc);
                // the road under the front wheel: amplitude sin(w t + 2 pi (front - start) / wavelength)
                phase0 = std::f64::consts::TAU * (front - sc.terrain.start) / sc.terrain.wavelength;
            }
        }
        let model = Model::build(&sc, &|p| {
            if p == crate::analysis::linear::FIXED {
                Ok(motion_text.clone())
            } else {
                read(p)
            }
        })?;
        let column = model
            .plant
            .columns(&model)
            .into_iter()
            .find(|c| c.name == column_name)
            .ok_or_else(|| SimError::invalid("--output", output, output_names().join(", ")))?;
        let mut sim = Simulation::new(model);
        let (mut re, mut im, mut n) = (0.0, 0.0, 0usize);
        sim.advance(duration, &mut |x| {
            if x.t >= settle - 1e-12 && x.t < duration - 1e-9 {
                let y = column.value(x);
                re += y * (w * x.t + phase0).lsin();
                im += y * (w * x.t + phase0).lcos();
                n += 1;
            }
        })?;
        // y = Y sin(w t + phase0 + p): sin-sum gives Y cos p / 2, cos-sum Y sin p / 2
        let (a, b) = (2.0 * re / n as f64, 2.0 * im / n as f64);
        out.push(FrfPoint {
            f,
            magnitude: a.lhypot(b) / amplitude,
            phase_deg: crate::parts::oscillator::wrap_deg(b.latan2(a).to_degrees()),
        });
    }
    Ok(out)
}
