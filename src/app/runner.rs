//! The live simulation behind the app: a scenario, its model and state, stepped by a fixed-dt
//! accumulator with a cap on simulated time per frame, and a rolling history for the plots.

use crate::presets;
use crate::sim::metrics::{Metrics, Summary};
use crate::sim::outputs::Sample;
use crate::sim::{Model, Scenario, SimError, Simulation};
use std::collections::VecDeque;

/// Most simulated seconds one frame may advance (keeps a slow machine responsive).
pub const MAX_SIM_PER_FRAME: f64 = 0.25;

/// Simulated seconds per frame in "as fast as possible" mode.
pub const FAST_SIM_PER_FRAME: f64 = 0.2;

/// A running simulation with its history.
pub struct LiveSim {
    /// The scenario being simulated (what the controls edit).
    pub scenario: Scenario,
    /// The running simulation.
    pub sim: Simulation,
    /// Output samples of the last `window` seconds.
    pub history: VecDeque<Sample>,
    /// Metrics since the last reset.
    pub metrics: Metrics,
    /// Plot window [s].
    pub window: f64,
    /// Paused: frames only redraw.
    pub paused: bool,
    /// Simulation speed relative to real time (0.1 to 4).
    pub speed: f64,
    /// Run as fast as the frame budget allows.
    pub fast: bool,
    /// Restart the drive when the robot has passed the obstacle.
    pub loop_drive: bool,
    /// The last error (bad parameter, divergence), shown to the user.
    pub error: Option<String>,
    /// Simulated seconds advanced in the last frame.
    pub last_advance: f64,
    data: Vec<(String, String)>,
}

impl LiveSim {
    /// Starts a scenario; `data` holds extra data files by name (loaded by the user).
    pub fn new(scenario: Scenario, data: Vec<(String, String)>) -> Result<LiveSim, SimError> {
        let model = build(&scenario, &data)?;
        let metrics = Metrics::new(&model);
        Ok(LiveSim {
            scenario,
            sim: Simulation::new(model),
            history: VecDeque::new(),
            metrics,
            window: 10.0,
            paused: false,
            speed: 1.0,
            fast: false,
            loop_drive: true,
            error: None,
            last_advance: 0.0,
            data,
        })
    }

    /// The default preset.
    pub fn default_preset() -> LiveSim {
        let s = Scenario::from_toml_str(presets::PRESETS[0].text, "default").unwrap_or_default();
        LiveSim::new(s, vec![]).unwrap_or_else(|_| {
            LiveSim::new(Scenario::default(), vec![]).expect("the built-in defaults build")
        })
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.sim.model
    }

    /// The newest sample (or the state's, before the first output).
    pub fn latest(&self) -> Sample {
        self.history
            .back()
            .copied()
            .unwrap_or_else(|| self.sim.sample())
    }

    /// The summary since the last reset.
    pub fn summary(&self) -> Summary {
        self.metrics.summary()
    }

    /// Applies a changed scenario. Parameter changes keep the state; changes of structure (state
    /// layout, damper models, base motion, model kind) reset the run.
    pub fn apply(&mut self, scenario: Scenario) {
        match build(&scenario, &self.data) {
            Ok(model) => {
                let same = model.layout == self.sim.model.layout
                    && model
                        .dampers
                        .iter()
                        .zip(&self.sim.model.dampers)
                        .all(|(a, b)| {
                            std::mem::discriminant(&a.kind) == std::mem::discriminant(&b.kind)
                        })
                    && model.motion.is_some() == self.sim.model.motion.is_some()
                    && scenario.model == self.scenario.model;
                self.scenario = scenario;
                self.error = None;
                if same {
                    let state = self.sim.state;
                    let t = state.t;
                    self.sim = Simulation::new(model);
                    self.sim.state = state;
                    self.sim.state.command = self.sim.model.controller.initial_command();
                    self.sim.skip_outputs_before(t);
                } else {
                    self.restart_with(model);
                }
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Loads another scenario (a preset or a file) and restarts.
    pub fn load(&mut self, scenario: Scenario, data: Vec<(String, String)>) {
        self.data = data;
        match build(&scenario, &self.data) {
            Ok(model) => {
                self.scenario = scenario;
                self.error = None;
                self.restart_with(model);
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Back to t = 0 at the static equilibrium.
    pub fn reset(&mut self) {
        let model = self.sim.model.clone();
        self.restart_with(model);
    }

    fn restart_with(&mut self, model: Model) {
        self.metrics = Metrics::new(&model);
        self.sim = Simulation::new(model);
        self.history.clear();
    }

    /// Advances by `dt` seconds of wall-clock time (scaled by the speed, capped per frame).
    pub fn frame(&mut self, dt: f64) {
        if self.paused || self.error.is_some() {
            self.last_advance = 0.0;
            return;
        }
        let step = if self.fast {
            FAST_SIM_PER_FRAME
        } else {
            (dt * self.speed).min(MAX_SIM_PER_FRAME)
        };
        self.advance(step);
    }

    /// Advances by `step` simulated seconds (also used for single steps while paused).
    pub fn advance(&mut self, step: f64) {
        let duration = self.scenario.sim.duration;
        if self.sim.time() >= duration - 1e-9 {
            if !self.loop_drive {
                self.last_advance = 0.0;
                return;
            }
            self.reset();
        }
        let target = (self.sim.time() + step.max(0.0)).min(duration);
        let window = self.window;
        let history = &mut self.history;
        let metrics = &mut self.metrics;
        let before = self.sim.time();
        let result = self.sim.advance(target, &mut |s| {
            metrics.add(s);
            history.push_back(*s);
            while history.front().is_some_and(|f| f.t < s.t - window) {
                history.pop_front();
            }
        });
        self.last_advance = self.sim.time() - before;
        if let Err(e) = result {
            self.error = Some(e.to_string());
        }
    }
}

fn build(s: &Scenario, data: &[(String, String)]) -> Result<Model, SimError> {
    let read = |path: &str| {
        let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
        match data.iter().find(|(n, _)| n == name) {
            Some((_, text)) => Ok(text.clone()),
            None => presets::read_data(path),
        }
    };
    Model::build(s, &read)
}
