//! `mrarm._core`: the mrarm core seen from Python. Thin: each function loads a scenario the way
//! the command line does, calls the core's public API with the GIL released, and hands back
//! plain values (JSON text, lists, little-endian f64 bytes) that the Python package `mrarm`
//! turns into dicts and numpy arrays.

use mrarm_cli::files::{load_scenario, Origin};
use mrarm_core::analysis::frf::{linear_frf, log_frequencies, nonlinear_frf, Input};
use mrarm_core::analysis::identify::{identify as identify_signal, joint_a_equivalent};
use mrarm_core::analysis::linear::scenario_equivalent_damping;
use mrarm_core::analysis::linear::{linear_model, linearize, modes as linear_modes};
use mrarm_core::analysis::stroke::{checked_stroke_test, rig_current, StrokePoint, StrokeTest};
use mrarm_core::analysis::sweep::{metric, run_overrides, run_points as core_run_points};
use mrarm_core::damper::Damper;
use mrarm_core::error::{SimError, SimResult};
use mrarm_core::plant::Sample;
use mrarm_core::scenario::validate::validate_damper;
use mrarm_core::scenario::{model_name, DamperConfig, DamperModel};
use mrarm_core::{Model, Scenario};
use pyo3::create_exception;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyFloat, PyInt, PyString};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

create_exception!(
    mrarm,
    ScenarioError,
    PyValueError,
    "A scenario, an override or an argument was refused by the mrarm core; the message names the key, the value and what is allowed."
);

/// The core's error as a Python `mrarm.ScenarioError`.
fn py_err(e: SimError) -> PyErr {
    ScenarioError::new_err(e.to_string())
}

/// A scenario argument: a preset name, a TOML file, or TOML text. `source` (a file path) says
/// that `scenario` is the text of that file, read elsewhere (a Dask client): its label in
/// messages and the directory its data files resolve in.
fn load(
    scenario: &str,
    source: Option<&str>,
    overrides: &[String],
) -> SimResult<(Scenario, Origin)> {
    if let Some(src) = source {
        let dir = Path::new(src)
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        let s = Scenario::from_toml_with_overrides(scenario, src, overrides)?;
        return Ok((s, Origin::Dir(dir)));
    }
    let is_text =
        !Path::new(scenario).is_file() && (scenario.contains('\n') || scenario.contains('='));
    if is_text {
        let s = Scenario::from_toml_with_overrides(scenario, "scenario text", overrides)?;
        return Ok((s, Origin::Dir(PathBuf::new())));
    }
    load_scenario(scenario, overrides)
}

/// A Python value as a TOML literal for a `KEY=VALUE` override: bool, int, float (shortest
/// round-trip digits, as the command line writes them), str, or a list of these.
fn literal(key: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    if v.is_instance_of::<PyBool>() {
        return Ok(v.extract::<bool>()?.to_string());
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(v.extract::<i64>()?.to_string());
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(format!("{:?}", v.extract::<f64>()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract::<String>()?).to_string());
    }
    if let Ok(items) = v.extract::<Vec<Bound<'_, PyAny>>>() {
        let parts = items
            .iter()
            .map(|x| literal(key, x))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(format!("[{}]", parts.join(", ")));
    }
    // numpy scalars and other numbers
    if let Ok(x) = v.extract::<f64>() {
        return Ok(format!("{x:?}"));
    }
    Err(PyTypeError::new_err(format!(
        "value of `{key}`: expected bool, int, float, str or a list of these, got {}",
        v.get_type().name()?
    )))
}

/// A dict of key -> value as `KEY=VALUE` overrides, in the dict's order.
fn overrides_of(d: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let Some(d) = d else { return Ok(vec![]) };
    d.iter()
        .map(|(k, v)| {
            let key: String = k.extract()?;
            Ok(format!("{key}={}", literal(&key, &v)?))
        })
        .collect()
}

/// A damper model by its scenario name (`bouc-wen`, ...), as the command line's `--model`.
fn damper_model_named(name: &str) -> SimResult<DamperModel> {
    let names = || DamperModel::ALL.iter().map(|m| model_name(*m));
    DamperModel::ALL
        .iter()
        .find(|m| model_name(**m) == name)
        .copied()
        .ok_or_else(|| {
            SimError::invalid(
                "model",
                format!("\"{name}\""),
                format!("one of {}", names().collect::<Vec<_>>().join(", ")),
            )
        })
}

/// Little-endian f64 bytes of columns laid one after the other.
fn column_bytes<'py>(py: Python<'py>, columns: &[Vec<f64>]) -> Bound<'py, PyBytes> {
    let mut buf = Vec::with_capacity(columns.iter().map(|c| c.len() * 8).sum());
    for c in columns {
        for v in c {
            buf.extend_from_slice(&v.to_le_bytes());
        }
    }
    PyBytes::new(py, &buf)
}

/// Runs a scenario: `(summary JSON, column names, rows, column-major f64 bytes)`.
#[pyfunction]
#[pyo3(signature = (scenario, overrides=None, source=None))]
fn simulate<'py>(
    py: Python<'py>,
    scenario: &str,
    overrides: Option<&Bound<'py, PyDict>>,
    source: Option<&str>,
) -> PyResult<(String, Vec<String>, usize, Bound<'py, PyBytes>)> {
    let o = overrides_of(overrides)?;
    let (summary, names, columns) = py
        .detach(|| -> SimResult<_> {
            let (s, origin) = load(scenario, source, &o)?;
            let model = Model::build(&s, &|p| origin.read(p))?;
            let names = Sample::columns_of(&model);
            let table = model.plant.columns(&model);
            let result = mrarm_core::run(model, true, &mut |_| {})?;
            let mut columns = vec![Vec::with_capacity(result.samples.len()); names.len()];
            for sample in &result.samples {
                for (c, v) in columns.iter_mut().zip(sample.values_of(&table)) {
                    c.push(v);
                }
            }
            let summary =
                serde_json::to_string(&result.summary).map_err(|e| SimError::Physics {
                    message: e.to_string(),
                })?;
            Ok((summary, names, columns))
        })
        .map_err(py_err)?;
    let rows = columns.first().map_or(0, Vec::len);
    Ok((summary, names, rows, column_bytes(py, &columns)))
}

/// Checks a sweep before it starts: the scenario, the metric names and every point's overrides.
#[pyfunction]
#[pyo3(signature = (scenario, points, metrics, overrides=None, source=None))]
fn check_points(
    py: Python<'_>,
    scenario: &str,
    points: Vec<Bound<'_, PyDict>>,
    metrics: Vec<String>,
    overrides: Option<&Bound<'_, PyDict>>,
    source: Option<&str>,
) -> PyResult<()> {
    let o = overrides_of(overrides)?;
    let points = points
        .iter()
        .map(|p| overrides_of(Some(p)))
        .collect::<PyResult<Vec<_>>>()?;
    py.detach(|| -> SimResult<()> {
        let (base, _) = load(scenario, source, &o)?;
        for m in &metrics {
            metric(&Default::default(), m)?;
        }
        // on every core; the first bad point in grid order is the one reported
        match points
            .par_iter()
            .find_map_first(|p| base.with_overrides(p).err())
        {
            Some(e) => Err(e),
            None => Ok(()),
        }
    })
    .map_err(py_err)
}

/// Runs sweep points (dicts of key -> value over the base scenario), in parallel on the core's
/// thread pool or (`parallel` false: a Dask task, whose worker runs tasks side by side) one after
/// the other; returns each point's metrics, in order.
#[pyfunction]
#[pyo3(signature = (scenario, points, metrics, overrides=None, source=None, parallel=true))]
#[allow(clippy::too_many_arguments)]
fn run_points(
    py: Python<'_>,
    scenario: &str,
    points: Vec<Bound<'_, PyDict>>,
    metrics: Vec<String>,
    overrides: Option<&Bound<'_, PyDict>>,
    source: Option<&str>,
    parallel: bool,
) -> PyResult<Vec<Vec<f64>>> {
    let o = overrides_of(overrides)?;
    let points = points
        .iter()
        .map(|p| overrides_of(Some(p)))
        .collect::<PyResult<Vec<_>>>()?;
    py.detach(|| -> SimResult<Vec<Vec<f64>>> {
        let (base, origin) = load(scenario, source, &o)?;
        let read = |p: &str| origin.read(p);
        if parallel {
            return core_run_points(&base, &points, &metrics, &read, &|| {})
                .into_iter()
                .collect();
        }
        points
            .iter()
            .map(|p| {
                let s = run_overrides(&base, p, &read)?;
                metrics.iter().map(|m| metric(&s, m)).collect()
            })
            .collect()
    })
    .map_err(py_err)
}

/// Modes of the linearised system as JSON (as `mrarm modes --json`).
#[pyfunction]
#[pyo3(signature = (scenario, overrides=None, fixed_hull=false, velocity=mrarm_core::analysis::linear::EQUIVALENT_VELOCITY, source=None))]
fn modes(
    py: Python<'_>,
    scenario: &str,
    overrides: Option<&Bound<'_, PyDict>>,
    fixed_hull: bool,
    velocity: f64,
    source: Option<&str>,
) -> PyResult<String> {
    let o = overrides_of(overrides)?;
    py.detach(|| -> SimResult<String> {
        let (s, origin) = load(scenario, source, &o)?;
        let model = linear_model(&s, velocity, fixed_hull, &|p| origin.read(p))?;
        let lin = linearize(&model)?;
        let v = serde_json::json!({
            "coordinates": lin.names,
            "equivalent_damping_N_s_per_m": scenario_equivalent_damping(&s, velocity),
            "velocity_amplitude_m_per_s": velocity,
            "modes": linear_modes(&lin)?,
        });
        Ok(v.to_string())
    })
    .map_err(py_err)
}

/// A frequency response (as `mrarm frf`): `(f, magnitude, phase_deg)`.
#[pyfunction]
#[pyo3(signature = (scenario, input, output, fmin, fmax, points, nonlinear, amplitude, velocity, overrides=None, source=None))]
#[allow(clippy::too_many_arguments)]
fn frf(
    py: Python<'_>,
    scenario: &str,
    input: &str,
    output: &str,
    fmin: f64,
    fmax: f64,
    points: usize,
    nonlinear: bool,
    amplitude: f64,
    velocity: f64,
    overrides: Option<&Bound<'_, PyDict>>,
    source: Option<&str>,
) -> PyResult<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let o = overrides_of(overrides)?;
    py.detach(|| -> SimResult<_> {
        let (s, origin) = load(scenario, source, &o)?;
        let input = Input::parse(input)?;
        let fs = log_frequencies(fmin, fmax, points)?;
        let read = |p: &str| origin.read(p);
        let pts = if nonlinear {
            nonlinear_frf(&s, input, output, &fs, amplitude, &read)?
        } else {
            linear_frf(&s, input, output, &fs, velocity, &read)?
        };
        Ok((
            pts.iter().map(|p| p.f).collect(),
            pts.iter().map(|p| p.magnitude).collect(),
            pts.iter().map(|p| p.phase_deg).collect(),
        ))
    })
    .map_err(py_err)
}

/// A damper's stroke test (as `mrarm damper`): column-major bytes of `t, x, v, F, work,
/// temperature`, their row count, and the current used [A].
#[pyfunction]
#[pyo3(signature = (model, current, voltage, amplitude, frequency, cycles, scenario, damper, overrides=None, source=None))]
#[allow(clippy::too_many_arguments)]
fn damper_loop<'py>(
    py: Python<'py>,
    model: Option<&str>,
    current: Option<f64>,
    voltage: Option<f64>,
    amplitude: f64,
    frequency: f64,
    cycles: u32,
    scenario: Option<&str>,
    damper: u8,
    overrides: Option<&Bound<'py, PyDict>>,
    source: Option<&str>,
) -> PyResult<(usize, f64, Bound<'py, PyBytes>)> {
    let o = overrides_of(overrides)?;
    let (current, columns) = py
        .detach(|| -> SimResult<_> {
            if damper != 1 && damper != 2 {
                return Err(SimError::invalid("damper", damper, "1 (at A) or 2 (at B)"));
            }
            let mut cfg: DamperConfig = match scenario {
                Some(s) => {
                    let (sc, _) = load(s, source, &o)?;
                    if damper == 1 {
                        sc.damper1
                    } else {
                        sc.damper2
                    }
                }
                None => DamperConfig {
                    damper: Damper::of(DamperModel::BoucWen),
                    ..DamperConfig::default()
                },
            };
            if let Some(m) = model {
                cfg.damper.kind = cfg.damper.kind.switched_to(damper_model_named(m)?);
            }
            validate_damper("damper", &cfg)?;
            let d = cfg.damper.clone();
            let current = rig_current(&d, current, voltage)?;
            let test = StrokeTest {
                amplitude,
                frequency,
                cycles,
                current,
                ..StrokeTest::default()
            };
            test.check()?;
            let pts = checked_stroke_test(&d, &test)?;
            let col = |f: fn(&StrokePoint) -> f64| pts.iter().map(f).collect::<Vec<f64>>();
            Ok((
                current,
                vec![
                    col(|p| p.t),
                    col(|p| p.x),
                    col(|p| p.v),
                    col(|p| p.f),
                    col(|p| p.work),
                    col(|p| p.temperature),
                ],
            ))
        })
        .map_err(py_err)?;
    Ok((columns[0].len(), current, column_bytes(py, &columns)))
}

/// Identification of a recorded oscillation (as `mrarm identify --json`), optionally with the
/// joint-A equivalent of a scenario's arm.
#[pyfunction]
#[pyo3(signature = (t, x, scenario=None, source=None))]
fn identify(
    py: Python<'_>,
    t: Vec<f64>,
    x: Vec<f64>,
    scenario: Option<&str>,
    source: Option<&str>,
) -> PyResult<String> {
    py.detach(|| -> SimResult<String> {
        let id = identify_signal(&t, &x)?;
        let mut v = serde_json::to_value(&id).unwrap_or_default();
        if let Some(s) = scenario {
            let (sc, _) = load(s, source, &[])?;
            let e = joint_a_equivalent(&sc.arm, &id);
            if let (Some(obj), Ok(serde_json::Value::Object(extra))) =
                (v.as_object_mut(), serde_json::to_value(e))
            {
                obj.extend(extra);
            }
        }
        Ok(v.to_string())
    })
    .map_err(py_err)
}

/// Every scenario key of the parameter registry as a JSON array (as `mrarm keys --json`).
#[pyfunction]
fn keys() -> String {
    mrarm_core::scenario::registry::to_json().to_string()
}

/// The core's defaults of the analyses, as JSON: the frequency response's (`frf`: input, output,
/// fmin, fmax, points, amplitude, velocity), the equivalent damping's rod speed
/// (`equivalent_velocity`) and the damper rig's (`stroke`: amplitude, frequency, cycles,
/// points_per_cycle); the package's signatures take their defaults from it.
#[pyfunction]
fn defaults() -> String {
    use mrarm_core::analysis::frf::{FrfOptions, Input};
    let f = FrfOptions::default();
    let r = StrokeTest::default();
    serde_json::json!({
        "frf": {
            "input": Input::ZA.name(),
            "output": mrarm_core::column_names::DC_Z,
            "fmin": f.fmin, "fmax": f.fmax, "points": f.points,
            "amplitude": f.amplitude, "velocity": f.velocity,
        },
        "equivalent_velocity": mrarm_core::analysis::linear::EQUIVALENT_VELOCITY,
        "stroke": {
            "amplitude": r.amplitude, "frequency": r.frequency, "cycles": r.cycles,
            "points_per_cycle": r.points_per_cycle,
        },
    })
    .to_string()
}

/// Every output column and summary metric as a JSON array (as `mrarm outputs --json`).
#[pyfunction]
fn outputs() -> String {
    mrarm_core::run::output_docs::to_json().to_string()
}

/// The presets: `(name, one-line description)`.
#[pyfunction]
fn presets() -> Vec<(String, String)> {
    mrarm_core::presets::PRESETS
        .iter()
        .map(|p| {
            (
                p.name.to_string(),
                mrarm_core::presets::description(p).to_string(),
            )
        })
        .collect()
}

/// The Rust core of the `mrarm` Python package.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(check_points, m)?)?;
    m.add_function(wrap_pyfunction!(run_points, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(frf, m)?)?;
    m.add_function(wrap_pyfunction!(damper_loop, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(keys, m)?)?;
    m.add_function(wrap_pyfunction!(outputs, m)?)?;
    m.add_function(wrap_pyfunction!(defaults, m)?)?;
    Ok(())
}
