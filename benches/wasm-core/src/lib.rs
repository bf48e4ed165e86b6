//! One benchmark body for native and wasm32: [`Bench`] holds the default preset's model for a
//! given duration, and [`Bench::run`] runs it once from its static equilibrium, as
//! `cargo bench --bench realtime` does natively. The clock stays outside (the core has none):
//! the native binary times it with `std::time::Instant`, Node with `performance.now()`.

use mrarm_core::presets;
use mrarm_core::{run, Model, Scenario};
use wasm_bindgen::prelude::*;

/// The default preset, built once.
#[wasm_bindgen]
pub struct Bench {
    model: Model,
}

#[wasm_bindgen]
impl Bench {
    /// The default preset run for `seconds` of simulated time [s].
    #[wasm_bindgen(constructor)]
    pub fn new(seconds: f64) -> Result<Bench, String> {
        let text = presets::find("default").ok_or("no default preset")?.text;
        let o = [format!("sim.duration={seconds}")];
        let s =
            Scenario::from_toml_with_overrides(text, "default", &o).map_err(|e| e.to_string())?;
        let model = Model::build(&s, &presets::read_data).map_err(|e| e.to_string())?;
        Ok(Bench { model })
    }

    /// One whole run; returns its rms |dC| [m], which native and wasm must agree on (and which
    /// keeps the optimiser from dropping the run).
    pub fn run(&self) -> Result<f64, String> {
        run(self.model.clone(), false, &mut |_| {})
            .map(|r| r.summary.rms_d_c)
            .map_err(|e| e.to_string())
    }

    /// Simulated time of one run [s].
    pub fn seconds(&self) -> f64 {
        self.model.scenario.sim.duration
    }
}
