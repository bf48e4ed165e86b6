//! Compare: up to three pinned reference runs beside the current setup. Pinning runs the current
//! setup once from t = 0 to its duration and keeps the samples; the plots overlay a reference's
//! |dB| and |dC| dashed, the scene draws its arm as a ghost at the live run's simulated time, and
//! a table gives each metric of the current setup's complete run, of each reference and the
//! difference in %. "Back to it" restores a reference's setup.

use crate::live::runner::{changed_keys, LiveSim};
use crate::live::scene::{self, Prim};
use crate::widgets::palette;
use eframe::egui;
use mrarm_core::plant::Sample;
use mrarm_core::presets;
use mrarm_core::run::metrics::Summary;
use mrarm_core::run::summary_metrics as metric_names;
use mrarm_core::{run, Model, Scenario};

/// Most references pinned at once.
pub const MAX_REFERENCES: usize = 3;

/// Wall-clock seconds between two runs of the changed current setup for the table: dragging a
/// slider does not run it at every frame.
const RECOMPUTE_AFTER: f64 = 0.3;

// each reference has its colour in the palette
const _: () = assert!(palette::REFERENCES.len() == MAX_REFERENCES);

/// One pinned run.
#[derive(Clone)]
pub struct Reference {
    /// What differs from the preset it started from ("the preset" when nothing does).
    pub name: String,
    /// Its setup.
    pub scenario: Scenario,
    /// The data files it ran with (measured motion), by name.
    pub data: Vec<(String, String)>,
    /// Its model (the arm's geometry for the ghost).
    pub model: Model,
    /// Every output sample of the complete run, in time order.
    pub samples: Vec<Sample>,
    /// The complete run's metrics.
    pub summary: Summary,
}

impl Reference {
    /// The points of trace `f` within `range` [s] for a plot `columns` pixels wide: every sample
    /// while there are at most two per column, else each column's minimum and maximum in time
    /// order. The work is bounded by the reference's length, not by the live history.
    pub fn points(
        &self,
        f: fn(&Sample) -> f64,
        range: (f64, f64),
        columns: usize,
        out: &mut Vec<[f64; 2]>,
    ) {
        out.clear();
        let lo = self.samples.partition_point(|s| s.t < range.0);
        let hi = self.samples.partition_point(|s| s.t <= range.1);
        let inside = &self.samples[lo..hi.max(lo)];
        let columns = columns.max(1);
        if inside.len() <= 2 * columns {
            out.extend(inside.iter().map(|s| [s.t, f(s)]));
            return;
        }
        let width = (range.1 - range.0) / columns as f64;
        let mut k = 0;
        while k < inside.len() {
            let column = ((inside[k].t - range.0) / width).floor();
            let mut min = (inside[k].t, f(&inside[k]));
            let mut max = min;
            while k < inside.len() && ((inside[k].t - range.0) / width).floor() == column {
                let v = f(&inside[k]);
                if v < min.1 {
                    min = (inside[k].t, v);
                }
                if v > max.1 {
                    max = (inside[k].t, v);
                }
                k += 1;
            }
            let (a, b) = if min.0 <= max.0 {
                (min, max)
            } else {
                (max, min)
            };
            out.push([a.0, a.1]);
            if b != a {
                out.push([b.0, b.1]);
            }
        }
    }

    /// The sample at simulated time `t` [s]: the last one at or before it (the first before the
    /// run starts, the last after it ends).
    pub fn at(&self, t: f64) -> Option<&Sample> {
        let i = self.samples.partition_point(|s| s.t <= t);
        self.samples.get(i.saturating_sub(1))
    }
}

/// The compare state of the app.
#[derive(Default)]
pub struct Compare {
    /// The pinned references, oldest first.
    pub references: Vec<Reference>,
    /// The current setup's complete run, for the table, with the setup it is for.
    current: Option<(Scenario, Summary)>,
    /// Wall-clock time of the last run for the table [s].
    computed_at: f64,
    /// Why the last pin was refused, if it was.
    pub refused: Option<String>,
    /// Screen rectangles of the last frame's buttons, by name ("compare.pin", "compare.back1",
    /// "compare.unpin1", ...), for the test hooks' widgets.
    pub rects: Vec<(String, egui::Rect)>,
}

/// The keys of `s` that differ from `base`, with their values in `s` ("arm.c1 = 9000").
pub fn differences(base: &Scenario, s: &Scenario) -> Vec<String> {
    let value = toml::Value::try_from(s).ok();
    changed_keys(base, s)
        .into_iter()
        .filter(|k| k != "name")
        .map(|k| {
            let v = value.as_ref().and_then(|root| {
                k.split('.')
                    .try_fold(root, |node, part| node.get(part))
                    .map(short_value)
            });
            match v {
                Some(v) => format!("{k} = {v}"),
                None => format!("{k} (none)"),
            }
        })
        .collect()
}

fn short_value(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The preset a setup started from (the one whose scenario has its name, else the default), with
/// its short name.
fn base_of(s: &Scenario) -> (Scenario, &'static str) {
    let parsed = |p: &presets::Preset| Scenario::from_toml_str(p.text, p.name).ok();
    presets::PRESETS
        .iter()
        .find_map(|p| parsed(p).filter(|b| b.name == s.name).map(|b| (b, p.name)))
        .unwrap_or_else(|| {
            let p = &presets::PRESETS[0];
            (parsed(p).unwrap_or_default(), p.name)
        })
}

/// A reference's name: what differs from its preset, at most three keys.
pub fn name_of(s: &Scenario) -> String {
    let (base, preset) = base_of(s);
    let d = differences(&base, s);
    match d.len() {
        0 => format!("{preset} preset"),
        1..=3 => d.join(", "),
        n => format!("{}, +{} more", d[..2].join(", "), n - 2),
    }
}

/// Runs `model` from t = 0 to its duration, keeping the samples.
fn complete_run(model: Model) -> Result<(Vec<Sample>, Summary), String> {
    run(model, true, &mut |_| {})
        .map(|r| (r.samples, r.summary))
        .map_err(|e| e.to_string())
}

/// The name of the `i`-th pinned reference (from 0) in the list, the table and the plot legend:
/// "ref 1", not "R1", which names a damper force.
pub fn label(i: usize) -> String {
    format!("ref {}", i + 1)
}

impl Compare {
    /// The pinned references' arms at the live run's simulated time `t` [s] as ghosts in their
    /// colours, with the deviations magnified by `magnification`. None for a reference whose
    /// setup is the running one: its arm is the live arm, and its ghost over it would hide the
    /// live arm's colours and the other references' ghosts under it.
    pub fn ghosts(&self, live: &LiveSim, t: f64, magnification: f64) -> Vec<Prim> {
        let mut out = Vec::new();
        for (i, r) in self.references.iter().enumerate() {
            if r.scenario == live.scenario && r.data == live.data() {
                continue;
            }
            if let Some(s) = r.at(t) {
                // the scene's colours are given as they show on screen (see scene.rs)
                let c = palette::REFERENCES[i].to_array().map(|x| x as f32 / 255.0);
                out.extend(scene::reference_arm(
                    &r.model,
                    s,
                    magnification,
                    [c[0], c[1], c[2], 0.85],
                ));
            }
        }
        out
    }

    /// Pins the running setup as a reference (runs it once, complete). Refused, with the reason
    /// in [`Compare::refused`], when three are pinned or the run fails.
    pub fn pin(&mut self, live: &LiveSim) -> bool {
        let reference = (
            name_of(&live.scenario),
            live.scenario.clone(),
            live.data().to_vec(),
        );
        self.push(reference, Ok(live.model().clone()), "not pinned")
    }

    /// Pins `scenario` (a setup that reads no user file) as a reference named `name`: its model is
    /// built and run once, complete (a lesson's reference, the remembered references of the last
    /// visit). `false`, with the reason in [`Compare::refused`], when three are pinned or it does
    /// not build or run.
    pub fn pin_scenario(&mut self, scenario: Scenario, name: String) -> bool {
        let model = Model::build(&scenario, &presets::read_data).map_err(|e| e.to_string());
        self.push(
            (name, scenario, Vec::new()),
            model,
            "a reference was not pinned",
        )
    }

    /// Runs `model` complete and keeps it as the reference `(name, scenario, data files)`; a
    /// refusal is kept in [`Compare::refused`] after `context`.
    fn push(
        &mut self,
        (name, scenario, data): (String, Scenario, Vec<(String, String)>),
        model: Result<Model, String>,
        context: &str,
    ) -> bool {
        if self.references.len() >= MAX_REFERENCES {
            self.refused = Some(format!(
                "at most {MAX_REFERENCES} references: unpin one first"
            ));
            return false;
        }
        match model.and_then(|m| complete_run(m.clone()).map(|run| (m, run))) {
            Ok((model, (samples, summary))) => {
                self.references.push(Reference {
                    name,
                    scenario,
                    data,
                    model,
                    samples,
                    summary,
                });
                self.refused = None;
                true
            }
            Err(e) => {
                self.refused = Some(format!("{context}: {e}"));
                false
            }
        }
    }

    /// Removes reference `i`.
    pub fn unpin(&mut self, i: usize) {
        if i < self.references.len() {
            self.references.remove(i);
        }
    }

    /// Restores reference `i`'s setup as the running one (the run restarts).
    pub fn restore(&self, i: usize, live: &mut LiveSim) -> bool {
        match self.references.get(i) {
            Some(r) => live.load(r.scenario.clone(), r.data.clone()),
            None => false,
        }
    }

    /// The current setup's complete-run metrics, run again when the setup changed (at most every
    /// [`RECOMPUTE_AFTER`] seconds of wall-clock time `now`). `None` until the first run or when
    /// it failed.
    pub fn current(&mut self, live: &LiveSim, now: f64) -> Option<&Summary> {
        if self.references.is_empty() {
            return None;
        }
        let stale = self
            .current
            .as_ref()
            .is_none_or(|(s, _)| *s != live.scenario);
        if stale && (now - self.computed_at >= RECOMPUTE_AFTER || self.current.is_none()) {
            self.computed_at = now;
            // the table needs the summary only: no samples kept
            self.current = run(live.model().clone(), false, &mut |_| {})
                .ok()
                .map(|r| (live.scenario.clone(), r.summary));
        }
        self.current.as_ref().map(|(_, s)| s)
    }

    /// The state the test hooks report: the references (name, rms and peak |dC| [m]) and the
    /// current setup's complete run if computed (the buttons are among the hooks' widgets).
    pub fn hook_state(&self) -> serde_json::Value {
        serde_json::json!({
            "references": self.references.iter().map(|r| serde_json::json!({
                "name": r.name,
                "samples": r.samples.len(),
                metric_names::RMS_D_C: r.summary.rms_d_c,
                metric_names::PEAK_D_C: r.summary.peak_d_c,
            })).collect::<Vec<_>>(),
            "current_rms_dC": self.current.as_ref().map(|(_, s)| s.rms_d_c),
            "refused": self.refused,
        })
    }

    /// Whether the table's current-setup column is for the running setup.
    pub fn current_is_fresh(&self, live: &LiveSim) -> bool {
        self.current
            .as_ref()
            .is_some_and(|(s, _)| *s == live.scenario)
    }
}

/// The difference of `value` from `reference` in % ("+12.3 %"), or "-" when the reference is 0.
pub fn percent(value: f64, reference: f64) -> String {
    if reference.abs() < 1e-300 || !value.is_finite() || !reference.is_finite() {
        "-".into()
    } else {
        format!("{:+.1} %", (value - reference) / reference.abs() * 100.0)
    }
}
