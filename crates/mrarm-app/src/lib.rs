//! The interactive simulator (desktop and browser): egui panels around a wgpu scene of the robot,
//! live plots and metrics. It drives the simulation core and nothing else.
//!
//! One struct or function per panel, registered in [`MrArmApp::ui`]: the top bar
//! ([`panels::layout`]), the damper designer ([`views::designer`]), the control panel ([`panels::controls`], [`panels::setup`], [`panels::parameters`]), the metrics
//! panel ([`panels::metrics`]), the plots ([`views::plots`]), the messages ([`widgets::messages`]) and the scene
//! ([`views::scene_view`], drawn by [`views::scene`] and [`views::render`]).

pub mod lessons;
pub mod live;
pub mod panels;
pub mod platform;
pub mod views;
pub mod widgets;

use eframe::egui;
use live::perf::FrameTimes;
use live::runner::LiveSim;
use panels::controls::Controls;
use panels::layout::PanelChoices;
use views::plots::Plots;
pub use views::scene_view::{SceneLayout, ViewState};

/// The app.
pub struct MrArmApp {
    /// The running simulation.
    pub live: LiveSim,
    /// Control panel state.
    pub controls: Controls,
    /// The pinned reference runs.
    pub compare: live::compare::Compare,
    /// The lessons and the "about the model" window.
    pub lessons: lessons::Lessons,
    /// The damper designer view (shown in place of the scene and the plots when open).
    pub designer: views::designer::Designer,
    /// The sweep view (shown in place of the scene and the plots when open).
    pub sweep: views::sweep::SweepView,
    /// The analysis views (modes, FRF, damper lab), shown in place of the plots when open.
    pub analysis: views::analysis::Analysis,
    /// Scene view state.
    pub view: ViewState,
    /// Which panels are shown.
    pub layout: PanelChoices,
    /// Where the scene was drawn in the last frame.
    pub scene_layout: SceneLayout,
    /// The panels shown in the last frame.
    pub shown: panels::layout::PanelsShown,
    /// Physical pixels per point in the last frame (browser zoom times the UI scale).
    pub pixels_per_point: f32,
    /// The window's size in points in the last frame.
    pub screen: egui::Vec2,
    /// CPU time of recent frames.
    pub frame_times: FrameTimes,
    /// Simulated seconds per wall-clock second in the last frame.
    pub realtime_factor: f64,
    /// Frames drawn.
    pub frames: u64,
    /// In the browser: when the first frame's ui was laid out, in milliseconds since the page's
    /// navigation started (`performance.now()`); its painting follows. The test hooks report it.
    pub first_frame_ms: Option<f64>,
    /// Whether the custom wgpu scene could be set up.
    pub wgpu_ready: bool,
    /// The graphics backend in use (e.g. `BrowserWebGpu`, `Gl`, `Vulkan`).
    pub backend: String,
    /// The plots' legend switch and added traces.
    pub plots: Plots,
    /// The share link, the exports and the imports.
    pub share: panels::share::Share,
    /// The keyboard shortcuts' help overlay is open.
    pub help_open: bool,
    /// Where the desktop remembers the UI state (`None`: nowhere, as in tests).
    pub persist_file: Option<std::path::PathBuf>,
    /// The remembered state as last read or written (JSON).
    pub saved_state: Option<String>,
    /// The egui context (for saving the UI scale when eframe asks).
    pub egui_ctx: Option<egui::Context>,
}

impl MrArmApp {
    /// Creates the app with `overrides` (`key=value`, e.g. from the URL) applied to the default
    /// preset one by one: a bad one is reported and skipped, the others apply.
    pub fn new(cc: &eframe::CreationContext<'_>, overrides: &[String]) -> MrArmApp {
        let (wgpu_ready, backend) = match &cc.wgpu_render_state {
            Some(rs) => {
                views::render::ScenePipeline::install(rs);
                (true, format!("{:?}", rs.adapter.get_info().backend))
            }
            None => (false, "none".to_string()),
        };
        widgets::visuals::install(&cc.egui_ctx);
        platform::fonts::install(&cc.egui_ctx);
        let mut app = MrArmApp {
            live: LiveSim::default_preset(),
            controls: Controls {
                one_current: true,
                ..Controls::default()
            },
            designer: views::designer::Designer::default(),
            compare: live::compare::Compare::default(),
            lessons: lessons::Lessons::default(),
            sweep: views::sweep::SweepView::default(),
            analysis: views::analysis::Analysis::default(),
            view: ViewState::default(),
            layout: PanelChoices::default(),
            scene_layout: SceneLayout::default(),
            shown: panels::layout::PanelsShown::default(),
            pixels_per_point: 1.0,
            screen: egui::Vec2::ZERO,
            frame_times: FrameTimes::default(),
            realtime_factor: 0.0,
            frames: 0,
            first_frame_ms: None,
            wgpu_ready,
            backend,
            plots: Plots::default(),
            share: panels::share::Share::default(),
            help_open: false,
            persist_file: None,
            saved_state: None,
            egui_ctx: Some(cc.egui_ctx.clone()),
        };
        app.apply_overrides(overrides, "URL parameter");
        app
    }

    /// Applies `key=value` overrides: all at once when together they make a valid setup (one
    /// model built instead of one per key), else one at a time, so that each refused one becomes
    /// a message naming it (`source` says where it came from) and the others apply.
    pub fn apply_overrides(&mut self, overrides: &[String], source: &str) {
        if overrides.len() > 1 {
            if let Ok(s) = self.live.scenario.with_overrides(overrides) {
                if self.live.apply(s).is_ok() {
                    for o in overrides {
                        self.live.messages.forget(override_key(o));
                    }
                    return;
                }
            }
        }
        for o in overrides {
            let result = self
                .live
                .scenario
                .with_overrides(std::slice::from_ref(o))
                .and_then(|s| self.live.apply(s));
            match result {
                Ok(()) => self.live.messages.forget(override_key(o)),
                Err(e) => self
                    .live
                    .messages
                    .error(&e, &format!("{source} `{o}` skipped; the others apply")),
            }
        }
    }

    /// Applies decoded URL query pairs: the core checks each against the registry and the
    /// scenario's rules ([`mrarm_core::scenario::query::apply_query`]); each refused pair becomes
    /// a message, the accepted ones apply together (or one by one, see
    /// [`MrArmApp::apply_overrides`]).
    pub fn apply_query(&mut self, pairs: &[(String, String)]) {
        let source = "URL parameter";
        let q = mrarm_core::scenario::query::apply_query(&self.live.scenario, pairs);
        for (given, e) in &q.refused {
            self.live
                .messages
                .error(e, &format!("{source} `{given}` skipped; the others apply"));
        }
        self.apply_overrides(&q.applied, source);
    }

    /// Pins the running setup as a reference (the Pin button and the p key).
    pub fn pin_reference(&mut self) -> bool {
        self.compare.pin(&self.live)
    }

    /// Opens files dropped on the window: read at once on the desktop; in the browser read
    /// asynchronously and opened at a later frame, as a picked file is.
    fn take_dropped_files(&mut self, ui: &egui::Ui) {
        let files = ui.input(|i| i.raw.dropped_files.clone());
        for f in files {
            let name = f.path().display().to_string();
            #[cfg(not(target_arch = "wasm32"))]
            match f.bytes() {
                Ok(b) => {
                    panels::setup::open_text(&mut self.live, &name, &String::from_utf8_lossy(&b))
                }
                Err(e) => self.live.messages.note(format!("cannot read {name}: {e}")),
            }
            #[cfg(target_arch = "wasm32")]
            platform::web::read_dropped(f, name);
        }
    }

    fn messages_ui(&mut self, ui: &mut egui::Ui) {
        if self.live.messages.list.is_empty() {
            return;
        }
        egui::ScrollArea::vertical()
            .id_salt("messages")
            .max_height((ui.available_height() * 0.3).max(60.0))
            .show(ui, |ui| {
                if let Some(offer) = self.live.messages.ui(ui) {
                    self.live.accept(offer);
                }
            });
        ui.add_space(4.0);
    }
}

/// The key of a `key=value` override.
fn override_key(o: &str) -> Option<&str> {
    o.split_once('=').map(|(k, _)| k.trim())
}

impl eframe::App for MrArmApp {
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        widgets::visuals::clear_color()
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        // the previous frame's whole CPU time (ui, tessellation and painting), as eframe measures it
        if let Some(cpu) = frame.info().cpu_usage {
            self.frame_times.push(cpu as f64 * 1e3);
        }
        self.take_dropped_files(ui);
        widgets::shortcuts::handle(self, ui.ctx());
        #[cfg(target_arch = "wasm32")]
        platform::web::exchange(self);
        // the frame's wall-clock interval; the runner caps it (live::pace::MAX_FRAME_DT) and keeps
        // within its share of it
        let dt = ui.input(|i| i.stable_dt) as f64;
        let clock = web_time::Instant::now();
        if self.sweep.running() || self.frames == 0 {
            // the run waits while a sweep runs: the sweep has the computer's cores. It starts
            // with the second frame: the first shows the robot at rest, and the page's first
            // frame does not wait for the browser to compile the core's step (docs/app.md,
            // "Frame and first frame")
            self.live.last_advance = 0.0;
        } else {
            self.live.frame(dt, &mut || clock.elapsed().as_secs_f64());
        }
        self.realtime_factor = self.live.last_advance / dt.max(1e-6);
        let screen = ui.max_rect().size();
        let mut shown = self.layout.shown(screen);
        // the designer takes the middle and the metrics panel's room (its run is not on screen)
        shown.metrics &= !self.designer.open && self.analysis.open.is_none();
        // so does the sweep view; its job collects results whether it is open or not
        shown.metrics &= !self.sweep.open;
        self.sweep.poll(ui.ctx());
        self.shown = shown;
        self.pixels_per_point = ui.ctx().pixels_per_point();
        self.screen = screen;
        egui::Panel::top("bar").show(ui, |ui| panels::layout::top_bar(self, ui, shown));
        if shown.controls {
            egui::Panel::left("controls")
                .resizable(true)
                .default_size(290.0)
                .max_size((screen.x * 0.45).max(200.0))
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .show(ui, |ui| self.controls.ui(ui, &mut self.live));
                });
        }
        if shown.metrics {
            egui::Panel::right("metrics")
                .resizable(true)
                .default_size(250.0)
                .max_size((screen.x * 0.35).max(200.0))
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        panels::metrics::ui(ui, &mut self.live, &mut self.view);
                        ui.separator();
                        let now = ui.input(|i| i.time);
                        panels::compare::ui(ui, &mut self.compare, &mut self.live, now);
                    });
                });
        }
        if self.sweep.open {
            let load = egui::CentralPanel::default()
                .show(ui, |ui| {
                    self.messages_ui(ui);
                    egui::ScrollArea::vertical()
                        .show(ui, |ui| self.sweep.ui(ui, &self.live))
                        .inner
                })
                .inner;
            if let Some(o) = load {
                self.apply_overrides(&o, "sweep point");
            }
        } else if self.designer.open {
            egui::CentralPanel::default().show(ui, |ui| {
                self.messages_ui(ui);
                self.designer.ui(ui, &mut self.live);
            });
        } else if self.analysis.open.is_some() {
            egui::CentralPanel::default().show(ui, |ui| {
                self.messages_ui(ui);
                self.analysis_ui(ui);
            });
        } else if self.layout.plots_maximised {
            egui::CentralPanel::default().show(ui, |ui| {
                self.messages_ui(ui);
                self.plots.ui(ui, &self.live, &self.compare);
            });
        } else {
            let h = ui.available_height();
            egui::Panel::bottom("plots")
                .resizable(true)
                .default_size((h * 0.38).max(100.0))
                .min_size(80.0)
                .max_size((h * 0.7).max(100.0))
                .show(ui, |ui| self.plots.ui(ui, &self.live, &self.compare));
            egui::CentralPanel::default().show(ui, |ui| {
                self.messages_ui(ui);
                self.scene_view(ui);
            });
        }
        // the lessons' buttons are collected anew each frame (the top bar's toggle first)
        self.lessons
            .ui(&ui.ctx().clone(), &mut self.live, &mut self.compare);
        widgets::shortcuts::help_ui(ui.ctx(), &mut self.help_open);
        self.share.save_window(ui.ctx(), &mut self.live);
        if self.live.run_state() == live::runner::RunState::Running && !self.sweep.running() {
            ui.ctx().request_repaint();
        }
        #[cfg(target_arch = "wasm32")]
        match self.frames {
            0 => self.first_frame_ms = platform::web::since_navigation_ms(),
            // the first frame was painted before this one's ui
            1 => platform::web::first_frame_shown(),
            _ => {}
        }
        self.frames += 1;
        #[cfg(not(target_arch = "wasm32"))]
        if self.frames.is_multiple_of(120) {
            platform::persist::save_native(self, ui.ctx());
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if let Some(ctx) = &self.egui_ctx {
            storage.set_string(platform::persist::KEY, self.ui_state_json(ctx));
        }
    }

    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(3)
    }

    fn on_exit(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(ctx) = self.egui_ctx.clone() {
            platform::persist::save_native(self, &ctx);
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
