//! Lessons: short guided experiments from the paper. Each loads a preset with a few keys set, pins
//! a reference run first where the lesson compares two setups, says what to watch and what to
//! change, and names the equation behind it (the "about the model" window has them all). The
//! figures quoted in the texts are checked against the core in `tests/app/lessons.rs`.

use crate::live::compare::Compare;
use crate::live::runner::LiveSim;
use eframe::egui;
use mrarm_core::presets;
use mrarm_core::{Scenario, SimError};

/// One guided experiment.
pub struct Lesson {
    /// Title.
    pub title: &'static str,
    /// The preset it starts from.
    pub preset: &'static str,
    /// Keys (`key=value`) set for both the reference and the setup.
    pub common: &'static [&'static str],
    /// Keys of the reference that is pinned first; empty: no reference.
    pub reference: &'static [&'static str],
    /// Keys of the setup that then runs.
    pub setup: &'static [&'static str],
    /// What to watch.
    pub watch: &'static str,
    /// What to change next.
    pub change: &'static str,
    /// The equation behind it (one line).
    pub equation: &'static str,
    /// The section of the "about the model" window that explains it.
    pub about: &'static str,
}

/// The sine road of the resonance lesson: 1 cm amplitude, 0.27 m wavelength from x = 1 m.
const SINE_ROAD: [&str; 4] = [
    "terrain.profile=sine",
    "terrain.amplitude=0.01",
    "terrain.wavelength=0.27",
    "terrain.start=1.0",
];

/// Sixteen steps with dampers that cool slowly.
const HOT_RUN: [&str; 6] = [
    "terrain.profile=steps",
    "terrain.count=16",
    "terrain.spacing=1.5",
    "sim.duration=45",
    "damper1.heat_transfer=0.05",
    "damper2.heat_transfer=0.05",
];

/// The lessons, in teaching order.
pub const LESSONS: &[Lesson] = &[
    Lesson {
        title: "1. Damping on and off",
        preset: "default",
        common: &[],
        reference: &["control.current1=0", "control.current2=0"],
        setup: &[],
        watch: "Ref 1 is the robot with both MR dampers off (0 A); the live run has them at 1 A. \
                Watch the dashed |dC| of ref 1 against the live |dC| after the bump, and the ghost \
                arm against the live one. The table gives rms |dC| 15.7 mm off against 12.7 mm \
                at 1 A: the dampers take the energy out of the arm's oscillation.",
        change: "Move the current slider from 0 to 2 A and watch rms |dC| in the table.",
        equation: "ΔP = 12 η Q L / (w h³) + c τ_y(H) L / h,   H = N I / (2 h)   (paper eq. 17-19)",
        about: "MR damper (valve mode)",
    },
    Lesson {
        title: "2. Resonance of the arm",
        preset: "default",
        common: &SINE_ROAD,
        reference: &["chassis.speed=0.4"],
        setup: &[],
        watch: "A 1 cm sine road of 0.27 m wavelength. At 0.6 m/s it shakes the robot at \
                0.6 / 0.27 = 2.2 Hz, the arm's first natural frequency: |dC| builds up to an \
                rms of about 39 mm. Ref 1 drives the same road at 0.4 m/s (1.5 Hz): about 4 mm.",
        change: "Try speeds of 0.5, 0.7 and 0.9 m/s, or a stiffer shoulder (c1) to move the \
                 arm's frequency away from the road's.",
        equation: "f = v / λ;   resonance where f meets a natural frequency of the linearised model",
        about: "Manipulator",
    },
    Lesson {
        title: "3. Current against deviation",
        preset: "default",
        common: &[],
        reference: &["control.current1=0", "control.current2=0"],
        setup: &["control.current1=2", "control.current2=2"],
        watch: "The same step at 0 A (ref 1) and at the driver's full 2 A. rms |dC| falls from \
                15.7 mm to 11.1 mm, while the coils draw 40 W: the yield stress grows with the \
                field and saturates near 200 kA/m, so each extra ampere buys less.",
        change: "Pin runs at 0.5 and 1 A too and compare the table's rms |dC| and coil power.",
        equation: "τ_y(H) = 271.7 kPa · φ^1.5239 · tanh(6.33e-6 H)   (Carlson's fit, paper Fig. 8)",
        about: "MR fluid",
    },
    Lesson {
        title: "4. Skyhook against a constant current",
        preset: "default",
        common: &[],
        reference: &["control.current1=2", "control.current2=2"],
        setup: &["control.law=skyhook"],
        watch: "Ref 1 holds both dampers at 2 A (rms |dC| 11.1 mm, 40 W). The live run switches \
                them by the skyhook law: current only while the damper's force opposes the \
                arm's absolute motion, and none while the arm stands still. It reaches \
                11.9 mm with 18 W.",
        change: "Try the continuous skyhook (control switching) and the feedback law.",
        equation: "I = I_max if ω_abs · ω_rel > 0, else 0   (Karnopp's on-off skyhook)",
        about: "Control",
    },
    Lesson {
        title: "5. Heating fade of a hydraulic damper",
        preset: "viscous-baseline",
        common: &HOT_RUN,
        reference: &["damper1.heat_capacity=150", "damper2.heat_capacity=150"],
        setup: &["damper1.heat_capacity=3", "damper2.heat_capacity=3"],
        watch: "Plain oil dampers over sixteen steps, 45 s. Live, they have a tiny heat \
                capacity and warm by 20 K: the oil thins and peak |dC| grows from bump to bump, \
                to 55.2 mm against 52.7 mm for ref 1, whose dampers stay cool. Tick \"as fast as \
                possible\" to see the whole drive.",
        change: "Set both dampers to \"bingham (MR)\": the yield stress hardly depends on \
                 temperature, which is the paper's case for MR fluid.",
        equation: "C_th T' = R v − hA (T − T_amb),   η(T) = η_40 exp(−k (T − 40 °C))",
        about: "Heating",
    },
    Lesson {
        title: "6. The two-mass oscillator",
        preset: "quarter-car",
        common: &[],
        reference: &["control.law=constant", "control.current1=2"],
        setup: &[],
        watch: "The paper's Fig. 3: a 50 kg body on an MR-damped suspension over a 6 kg track \
                segment. Ref 1 holds the damper at 2 A: rms body acceleration 6.9 m/s². The live \
                run's skyhook law gives 3.1 m/s²: more damping is not more comfort.",
        change: "Set the law to constant at 0 A (5.6 m/s²) and compare the body and wheel plots.",
        equation: "Z_s/Z_r = k_t (c s + k) / (m_s m_u s⁴ + (m_s+m_u) c s³ + (m_s (k+k_t) + m_u k) s² + c k_t s + k k_t)",
        about: "Two-mass oscillator",
    },
];

/// A lesson's scenario: its preset with its common keys and then `keys` set.
pub fn scenario(lesson: &Lesson, keys: &[&str]) -> Result<Scenario, SimError> {
    let preset = presets::find(lesson.preset).unwrap_or(&presets::PRESETS[0]);
    let keys: Vec<String> = lesson
        .common
        .iter()
        .chain(keys)
        .map(|k| k.to_string())
        .collect();
    Scenario::from_toml_with_overrides(preset.text, preset.name, &keys)
}

/// Starts a lesson: clears the references, pins its reference (if it has one, named by what
/// differs from the lesson's setup) and runs its setup.
pub fn start(lesson: &Lesson, live: &mut LiveSim, compare: &mut Compare) -> bool {
    compare.references.clear();
    let setup = match scenario(lesson, lesson.setup) {
        Ok(s) => s,
        Err(e) => {
            live.messages.error(&e, "the lesson could not start");
            return false;
        }
    };
    if !lesson.reference.is_empty() {
        let Ok(r) = scenario(lesson, lesson.reference) else {
            return false;
        };
        let name = crate::live::compare::differences(&setup, &r).join(", ");
        if !compare.pin_scenario(r, name) {
            return false;
        }
    }
    let ok = live.load(setup, vec![]);
    live.paused = false;
    ok
}

/// The lessons window's state.
#[derive(Default)]
pub struct Lessons {
    /// Whether the window is open.
    pub open: bool,
    /// The lesson last started.
    pub current: Option<usize>,
    /// Whether the "about the model" window is open.
    pub about_open: bool,
    /// The about section to scroll to.
    pub about_section: Option<&'static str>,
    /// Screen rectangles of the last frame's buttons, by name ("lessons.open", "lessons.start1",
    /// ...), for the test hooks' widgets.
    pub rects: Vec<(String, egui::Rect)>,
}

impl Lessons {
    /// The state the test hooks report: open or not, the lesson started and the about window (the
    /// buttons are among the hooks' widgets).
    pub fn hook_state(&self) -> serde_json::Value {
        serde_json::json!({
            "open": self.open,
            "count": LESSONS.len(),
            "current": self.current.map(|i| LESSONS[i].title),
            "about_open": self.about_open,
        })
    }

    /// Draws the lessons window (when open).
    pub fn ui(&mut self, ctx: &egui::Context, live: &mut LiveSim, compare: &mut Compare) {
        let mut open = self.open;
        egui::Window::new("lessons")
            .open(&mut open)
            .default_width(420.0)
            .default_pos(egui::pos2(320.0, 60.0))
            .vscroll(true)
            .show(ctx, |ui| {
                ui.label(
                    "Short experiments from the paper. Each loads a setup (and pins a \
                     reference to compare with), says what to watch and what to try next.",
                );
                for (i, l) in LESSONS.iter().enumerate() {
                    ui.separator();
                    ui.horizontal(|ui| {
                        ui.strong(l.title);
                        let b = ui.button("start");
                        self.rects.push((format!("lessons.start{}", i + 1), b.rect));
                        if b.clicked() && start(l, live, compare) {
                            self.current = Some(i);
                        }
                    });
                    if self.current == Some(i) {
                        ui.label(egui::RichText::new("watch").strong());
                        ui.label(l.watch);
                        ui.label(egui::RichText::new("then").strong());
                        ui.label(l.change);
                    }
                    ui.horizontal_wrapped(|ui| {
                        ui.label(egui::RichText::new(l.equation).monospace().small());
                        if ui.small_button("about").clicked() {
                            self.about_open = true;
                            self.about_section = Some(l.about);
                        }
                    });
                }
            });
        self.open = open;
        let mut about = self.about_open;
        crate::views::about::window(ctx, &mut about, &mut self.about_section);
        self.about_open = about;
    }
}
