//! The live simulation behind the app: a scenario, its model and state, stepped with the wall
//! clock within a CPU budget per frame ([`crate::live::pace`]), a rolling history for the plots, the
//! metrics of the run in progress and of the last complete run, and the messages for the user.

use crate::live::pace::{Limit, Pace, CPU_SHARE, MAX_FRAME_DT};
use crate::live::traces::Envelope;
use crate::widgets::messages::{Messages, Offer};
use crate::widgets::param_keys;
use mrarm_core::plant::Sample;
use mrarm_core::presets;
use mrarm_core::run::metrics::{Metrics, Summary};
use mrarm_core::{Model, Scenario, SimError, Simulation};
use std::collections::VecDeque;

/// Simulated seconds advanced between two looks at the clock in [`LiveSim::frame`].
pub const CHUNK: f64 = 1.0 / 120.0;

/// Simulated seconds per frame in "as fast as possible" mode.
pub const FAST_SIM_PER_FRAME: f64 = 0.2;

/// What the run is doing, as the run controls show it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunState {
    /// Advancing with the wall clock.
    Running,
    /// Paused by the user; frames only redraw.
    Paused,
    /// The run reached its duration and looping is off: Replay starts it again.
    Ended,
    /// An error (divergence) stopped the run: Reset recovers.
    Stopped,
}

impl RunState {
    /// The word the page shows.
    pub fn word(self) -> &'static str {
        match self {
            RunState::Running => "running",
            RunState::Paused => "paused",
            RunState::Ended => "ended",
            RunState::Stopped => "stopped by an error",
        }
    }
}

/// The metrics of one complete run.
#[derive(Clone, Debug, PartialEq)]
pub struct CompleteRun {
    /// Its summary.
    pub summary: Summary,
    /// The scenario it ran (to tell the user when the setup changed since).
    pub scenario: Scenario,
    /// Simulated time at which its metrics started [s] (0 unless a change restarted them).
    pub since: f64,
}

/// A running simulation with its history.
pub struct LiveSim {
    /// The scenario being simulated (what the controls edit); always valid.
    pub scenario: Scenario,
    /// The running simulation.
    pub sim: Simulation,
    /// Output samples of the last `window` seconds.
    pub history: VecDeque<Sample>,
    /// The traces' min/max envelope of the history, which the plots read.
    pub envelope: Envelope,
    /// Metrics since `metrics_since`.
    pub metrics: Metrics,
    /// Simulated time at which the live metrics started [s].
    pub metrics_since: f64,
    /// Why the live metrics restarted mid-run, if they did.
    pub metrics_note: Option<String>,
    /// The last complete run's metrics.
    pub last_run: Option<CompleteRun>,
    /// Plot window [s].
    pub window: f64,
    /// Paused: frames only redraw.
    pub paused: bool,
    /// Simulation speed relative to real time (0.1 to 4).
    pub speed: f64,
    /// Run as fast as the frame budget allows.
    pub fast: bool,
    /// Restart the drive when the run's duration is reached.
    pub loop_drive: bool,
    /// The error that stopped the run (divergence), if any; Reset clears it.
    pub stopped: Option<String>,
    /// Messages for the user (rejected values, skipped URL keys, notes, offers).
    pub messages: Messages,
    /// Simulated seconds advanced in the last frame.
    pub last_advance: f64,
    /// How the run keeps to the wall clock.
    pub pace: Pace,
    data: Vec<(String, String)>,
    /// The data files of the running model, by name (measured motion loaded by the user).
    pub data_names: Vec<String>,
}

impl LiveSim {
    /// Starts a scenario; `data` holds extra data files by name (loaded by the user).
    pub fn new(scenario: Scenario, data: Vec<(String, String)>) -> Result<LiveSim, SimError> {
        let model = build(&scenario, &data)?;
        let metrics = Metrics::new(&model);
        let envelope = Envelope::for_model(10.0, &model);
        Ok(LiveSim {
            scenario,
            sim: Simulation::new(model),
            history: VecDeque::new(),
            envelope,
            metrics,
            metrics_since: 0.0,
            metrics_note: None,
            last_run: None,
            window: 10.0,
            paused: false,
            speed: 1.0,
            fast: false,
            loop_drive: true,
            stopped: None,
            messages: Messages::default(),
            last_advance: 0.0,
            pace: Pace::default(),
            data_names: data.iter().map(|d| d.0.clone()).collect(),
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

    /// Reads a data file of the running setup by path: one the user loaded (by its file name),
    /// else a file of the presets (the analyses build their models with it).
    pub fn read_data(&self, path: &str) -> Result<String, SimError> {
        read_data(&self.data, path)
    }

    /// The data files of the running setup (measured motion loaded by the user), by name.
    pub fn data(&self) -> &[(String, String)] {
        &self.data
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

    /// The summary of the live metrics.
    pub fn summary(&self) -> Summary {
        self.metrics.summary()
    }

    /// Whether the run has reached its duration.
    pub fn at_end(&self) -> bool {
        self.sim.time() >= self.scenario.sim.duration - 1e-9
    }

    /// What the run is doing.
    pub fn run_state(&self) -> RunState {
        if self.stopped.is_some() {
            RunState::Stopped
        } else if self.at_end() && !self.loop_drive {
            RunState::Ended
        } else if self.paused {
            RunState::Paused
        } else {
            RunState::Running
        }
    }

    /// [`Self::apply`], with a refused setup reported in the messages: the run goes on with the
    /// last valid setup.
    pub fn apply_or_keep(&mut self, scenario: Scenario) {
        if let Err(e) = self.apply(scenario) {
            self.messages
                .error(&e, "not applied; the run goes on with the last valid setup");
        }
    }

    /// Tries a changed scenario. A valid one is applied: parameter changes keep the state and
    /// restart the metrics with a note; changes of structure (state layout, damper models, base
    /// motion, model kind) restart the run. An invalid one is refused and returned as the error;
    /// the run goes on with the last valid setup.
    pub fn apply(&mut self, scenario: Scenario) -> Result<(), SimError> {
        let model = build(&scenario, &self.data)?;
        let same = model.layout == self.sim.model.layout
            && model
                .dampers
                .iter()
                .zip(&self.sim.model.dampers)
                .all(|(a, b)| std::mem::discriminant(&a.kind) == std::mem::discriminant(&b.kind))
            && model.motion.is_some() == self.sim.model.motion.is_some()
            && scenario.model == self.scenario.model;
        let changed = changed_keys(&self.scenario, &scenario);
        let physics = changed.iter().any(|k| !NOT_PHYSICS.contains(&k.as_str()));
        self.scenario = scenario;
        if same && self.stopped.is_none() {
            let state = self.sim.state;
            let t = state.t;
            self.sim = Simulation::new(model);
            self.sim.state = state;
            self.sim.state.command = self.sim.model.controller.initial_command();
            self.sim.skip_outputs_before(t);
            if physics && t > 0.0 && !self.at_end() {
                self.metrics = Metrics::new(&self.sim.model);
                self.metrics_since = t;
                self.metrics_note = Some(format!(
                    "metrics restarted at t = {t:.2} s: {} changed",
                    changed.join(", ")
                ));
            }
        } else {
            self.restart_with(model);
        }
        Ok(())
    }

    /// Loads another scenario (a preset or a file) and restarts; an invalid one is refused and
    /// reported, and the running one stays.
    pub fn load(&mut self, scenario: Scenario, data: Vec<(String, String)>) -> bool {
        match build(&scenario, &data) {
            Ok(model) => {
                self.data_names = data.iter().map(|d| d.0.clone()).collect();
                self.data = data;
                self.scenario = scenario;
                self.last_run = None;
                self.messages.clear();
                self.restart_with(model);
                true
            }
            Err(e) => {
                self.messages
                    .error(&e, "not loaded; the current setup keeps running");
                false
            }
        }
    }

    /// Back to t = 0 at the static equilibrium of the running (last valid) setup; clears errors.
    pub fn reset(&mut self) {
        let model = self.sim.model.clone();
        self.messages.clear_errors();
        self.restart_with(model);
    }

    /// Acts on an offer the user accepted.
    pub fn accept(&mut self, offer: Offer) {
        match offer {
            Offer::LoadWithDuration { scenario, data, .. } => {
                self.load(*scenario, data);
            }
        }
    }

    fn restart_with(&mut self, model: Model) {
        self.metrics = Metrics::new(&model);
        self.metrics_since = 0.0;
        self.metrics_note = None;
        self.stopped = None;
        self.envelope = Envelope::for_model(self.window, &model);
        self.sim = Simulation::new(model);
        self.history.clear();
    }

    /// What the Play / Pause button (and the space key) does: pause, play, or replay an ended run.
    pub fn play_pause(&mut self) {
        match self.run_state() {
            RunState::Running => self.paused = true,
            RunState::Paused => self.paused = false,
            RunState::Ended => self.replay(),
            RunState::Stopped => {}
        }
    }

    /// What the Step button (and the → key) does: pause and advance `seconds` of simulated time,
    /// while the run is running or paused.
    pub fn step(&mut self, seconds: f64) {
        if matches!(self.run_state(), RunState::Running | RunState::Paused) {
            self.paused = true;
            self.advance(seconds);
        }
    }

    /// Starts the run again from t = 0 (the Replay button).
    pub fn replay(&mut self) {
        self.reset();
        self.paused = false;
    }

    /// Advances by a frame of `dt` seconds of wall-clock time, scaled by the speed: through frame
    /// intervals up to [`MAX_FRAME_DT`] the run keeps to the wall clock, stepping in chunks and
    /// looking at `now` (wall-clock seconds) between them so that it computes for at most
    /// [`CPU_SHARE`] of the interval. What it could not advance is recorded in [`LiveSim::pace`].
    pub fn frame(&mut self, dt: f64, now: &mut dyn FnMut() -> f64) {
        if self.paused || self.stopped.is_some() || self.run_state() == RunState::Ended {
            self.last_advance = 0.0;
            self.pace.clear();
            return;
        }
        let interval = dt.max(0.0);
        // simulated time the frame wants, and what it may advance (less after a long frame)
        let (wanted, allowed) = if self.fast {
            (FAST_SIM_PER_FRAME, FAST_SIM_PER_FRAME)
        } else {
            (
                interval * self.speed,
                interval.min(MAX_FRAME_DT) * self.speed,
            )
        };
        let budget = CPU_SHARE * interval.clamp(1.0 / 60.0, MAX_FRAME_DT);
        let start = now();
        let mut done = 0.0;
        let mut cpu_bound = false;
        while done < allowed - 1e-12 {
            self.advance((allowed - done).min(CHUNK));
            if self.last_advance <= 0.0 {
                break;
            }
            done += self.last_advance;
            if now() - start > budget {
                cpu_bound = done < allowed - 1e-12;
                break;
            }
        }
        self.last_advance = done;
        let limit = if !cpu_bound && allowed < wanted {
            Limit::FrameRate
        } else {
            Limit::Cpu
        };
        // a run that ends (looping off) wanted no more than it had left
        let wanted = if self.run_state() == RunState::Ended {
            done
        } else {
            wanted
        };
        self.pace.add(interval, wanted, done, limit);
    }

    /// Advances by `step` simulated seconds (also used for single steps while paused).
    pub fn advance(&mut self, step: f64) {
        if self.stopped.is_some() {
            self.last_advance = 0.0;
            return;
        }
        let duration = self.scenario.sim.duration;
        if self.at_end() {
            if !self.loop_drive {
                self.last_advance = 0.0;
                return;
            }
            let model = self.sim.model.clone();
            self.restart_with(model);
        }
        let target = (self.sim.time() + step.max(0.0)).min(duration);
        let window = self.window;
        if self.envelope.window() != window {
            self.envelope.rebuild(&self.history, window);
        }
        let history = &mut self.history;
        let envelope = &mut self.envelope;
        let metrics = &mut self.metrics;
        let before = self.sim.time();
        let result = self.sim.advance(target, &mut |s| {
            metrics.add(s);
            history.push_back(*s);
            envelope.push(s, window);
            while history.front().is_some_and(|f| f.t < s.t - window) {
                history.pop_front();
            }
        });
        self.last_advance = self.sim.time() - before;
        match result {
            Err(e) => {
                self.stopped = Some(e.to_string());
                self.messages
                    .error(&e, "the run stopped; Reset starts it again");
            }
            Ok(()) if self.at_end() => {
                self.last_run = Some(CompleteRun {
                    summary: self.metrics.summary(),
                    scenario: self.scenario.clone(),
                    since: self.metrics_since,
                });
            }
            Ok(()) => {}
        }
    }
}

/// Scenario keys whose change does not alter the physics of the run in progress.
const NOT_PHYSICS: &[&str] = &[
    param_keys::NAME,
    param_keys::DURATION,
    param_keys::OUTPUT_RATE,
];

/// The dotted keys whose values differ between two scenarios.
pub fn changed_keys(a: &Scenario, b: &Scenario) -> Vec<String> {
    let (Ok(ta), Ok(tb)) = (toml::Value::try_from(a), toml::Value::try_from(b)) else {
        return vec!["the setup".into()];
    };
    let mut out = Vec::new();
    diff("", &ta, &tb, &mut out);
    out
}

fn diff(prefix: &str, a: &toml::Value, b: &toml::Value, out: &mut Vec<String>) {
    match (a, b) {
        (toml::Value::Table(x), toml::Value::Table(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                match (x.get(k), y.get(k)) {
                    (Some(p), Some(q)) => diff(&name, p, q, out),
                    _ => out.push(name),
                }
            }
        }
        _ if a != b => out.push(prefix.to_string()),
        _ => {}
    }
}

/// A data file by path: one in `data` (loaded by the user, matched by its file name), else a
/// preset's embedded one.
pub fn read_data(data: &[(String, String)], path: &str) -> Result<String, SimError> {
    presets::read_data_from(data, path)
}

fn build(s: &Scenario, data: &[(String, String)]) -> Result<Model, SimError> {
    Model::build(s, &|path: &str| read_data(data, path))
}
