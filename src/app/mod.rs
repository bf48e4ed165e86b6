//! The interactive simulator (desktop and browser): egui panels around a wgpu scene of the robot,
//! live plots and metrics. It drives the simulation core and nothing else.

pub mod controls;
pub mod perf;
pub mod plots;
pub mod render;
pub mod runner;
pub mod scene;
#[cfg(target_arch = "wasm32")]
pub mod web;

use crate::sim::Scenario;
use controls::Controls;
use eframe::egui;
use eframe::egui_wgpu;
use perf::FrameTimes;
use plots::Plots;
use runner::LiveSim;
use scene::ViewOptions;

/// How the scene is looked at.
#[derive(Clone, Debug)]
pub struct ViewState {
    /// Pixels (points) per metre.
    pub zoom: f32,
    /// Offset of the camera from the robot [m].
    pub pan: egui::Vec2,
    /// Deflection magnification of the arm.
    pub magnification: f64,
    /// Show the nominal arm as a ghost.
    pub ghost: bool,
    /// Show the frame-time overlay.
    pub debug: bool,
}

impl Default for ViewState {
    fn default() -> Self {
        ViewState {
            zoom: 220.0,
            pan: egui::Vec2::ZERO,
            magnification: 5.0,
            ghost: true,
            debug: true,
        }
    }
}

/// The app.
pub struct MrArmApp {
    /// The running simulation.
    pub live: LiveSim,
    /// Control panel state.
    pub controls: Controls,
    /// Scene view state.
    pub view: ViewState,
    /// CPU time of recent frames.
    pub frame_times: FrameTimes,
    /// Frames drawn.
    pub frames: u64,
    /// Whether the custom wgpu scene could be set up.
    pub wgpu_ready: bool,
    /// The graphics backend in use (e.g. `BrowserWebGpu`, `Gl`, `Vulkan`).
    pub backend: String,
}

impl MrArmApp {
    /// Creates the app with `overrides` (`key=value`) applied to the default preset.
    pub fn new(cc: &eframe::CreationContext<'_>, overrides: &[String]) -> MrArmApp {
        let (wgpu_ready, backend) = match &cc.wgpu_render_state {
            Some(rs) => {
                render::ScenePipeline::install(rs);
                (true, format!("{:?}", rs.adapter.get_info().backend))
            }
            None => (false, "none".to_string()),
        };
        cc.egui_ctx.set_visuals(egui::Visuals::dark());
        let mut live = LiveSim::default_preset();
        if !overrides.is_empty() {
            match live.scenario.with_overrides(overrides) {
                Ok(s) => live.load(s, vec![]),
                Err(e) => live.error = Some(e.to_string()),
            }
        }
        MrArmApp {
            live,
            controls: Controls {
                one_current: true,
                ..Controls::default()
            },
            view: ViewState::default(),
            frame_times: FrameTimes::default(),
            frames: 0,
            wgpu_ready,
            backend,
        }
    }

    /// Loads a scenario directly (tests, hooks).
    pub fn set_scenario(&mut self, s: Scenario) {
        self.live.apply(s);
    }

    fn scene_view(&mut self, ui: &mut egui::Ui) {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        if response.dragged() {
            self.view.pan -= response.drag_delta() / self.view.zoom * egui::vec2(1.0, -1.0);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.view.zoom = (self.view.zoom * (1.0 + scroll * 0.002)).clamp(30.0, 3000.0);
            }
        }
        if response.double_clicked() {
            self.view.pan = egui::Vec2::ZERO;
        }
        let sample = self.live.latest();
        let model = self.live.model();
        let half_w = rect.width() as f64 / self.view.zoom as f64 * 0.5;
        let focus = scene::focus(model, &sample);
        let center = [
            focus[0] + self.view.pan.x as f64,
            focus[1] + self.view.pan.y as f64,
        ];
        let opts = ViewOptions {
            magnification: self.view.magnification,
            ghost: self.view.ghost,
            force_scale: 150.0,
            x_range: [center[0] - half_w - 1.0, center[0] + half_w + 1.0],
        };
        let sc = scene::build(model, &sample, &opts);
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, egui::Color32::from_rgb(150, 180, 205));
        let ppp = ui.ctx().pixels_per_point();
        if self.wgpu_ready {
            let cam = render::Camera::new(
                [center[0] as f32, center[1] as f32],
                self.view.zoom * ppp,
                [rect.width() * ppp, rect.height() * ppp],
            );
            let instances = sc.prims.iter().map(render::Instance::from).collect();
            painter.add(egui_wgpu::Callback::new_paint_callback(
                rect,
                render::SceneCallback {
                    instances,
                    camera: cam,
                },
            ));
        } else {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "no wgpu renderer: scene unavailable",
                egui::FontId::proportional(16.0),
                egui::Color32::WHITE,
            );
        }
        let to_screen = |p: [f32; 2]| {
            egui::pos2(
                rect.center().x + (p[0] - center[0] as f32) * self.view.zoom,
                rect.center().y - (p[1] - center[1] as f32) * self.view.zoom,
            )
        };
        for l in &sc.labels {
            painter.text(
                to_screen(l.at),
                egui::Align2::LEFT_BOTTOM,
                &l.text,
                egui::FontId::proportional(15.0),
                egui::Color32::WHITE,
            );
        }
        // overlay: time, magnification, view controls
        let mut y = rect.top() + 8.0;
        let mut line = |text: String, color: egui::Color32| {
            painter.text(
                egui::pos2(rect.left() + 10.0, y),
                egui::Align2::LEFT_TOP,
                text,
                egui::FontId::monospace(13.0),
                color,
            );
            y += 17.0;
        };
        line(
            format!("t = {:6.2} s   x = {:5.2} m", sample.t, sample.x_a),
            egui::Color32::BLACK,
        );
        if (self.view.magnification - 1.0).abs() > 1e-9 {
            line(
                format!("arm deflections magnified ×{:.0}", self.view.magnification),
                egui::Color32::from_rgb(140, 20, 20),
            );
        }
        if self.view.debug {
            let (med, p95) = self.frame_times.median_p95();
            line(
                format!("frame CPU {med:4.2} ms median, {p95:4.2} ms p95"),
                egui::Color32::from_rgb(30, 30, 90),
            );
        }
        if let Some(e) = &self.live.error {
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                e,
                egui::FontId::proportional(15.0),
                egui::Color32::RED,
            );
        }
    }

    fn metrics_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading("metrics");
        let s = self.live.summary();
        let dt = ui.input(|i| i.stable_dt).max(1e-6) as f64;
        egui::Grid::new("metrics")
            .num_columns(2)
            .striped(true)
            .show(ui, |ui| {
                let mut row = |k: &str, v: String, tip: &str| {
                    ui.label(k).on_hover_text(tip);
                    ui.label(v);
                    ui.end_row();
                };
                if let Some(a) = s.rms_body_acc {
                    row(
                        "rms body acc.",
                        format!("{a:.3} m/s²"),
                        "RMS acceleration of the sprung mass",
                    );
                } else {
                    row(
                        "rms |dC|",
                        format!("{:.2} mm", s.rms_d_c * 1e3),
                        "RMS deviation of the gripper C from its nominal position (hull frame)",
                    );
                    row(
                        "peak |dC|",
                        format!("{:.2} mm", s.peak_d_c * 1e3),
                        "Largest deviation of C",
                    );
                    row(
                        "settling C",
                        format!("{:.2} s", s.settling_time_c),
                        "Last time |dC| left the 1 mm band",
                    );
                }
                row(
                    "F_zef",
                    s.f_zef.map_or("-".into(), |f| format!("{f:.1} N")),
                    "Effective track load fluctuation, paper eq. 1",
                );
                row(
                    "damper energy",
                    format!("{:.2} J", s.energy_1 + s.energy_2),
                    "Energy absorbed by both dampers",
                );
                row(
                    "coil power",
                    format!("{:.1} W", s.coil_power),
                    "Mean electrical power of the coils",
                );
                row(
                    "real-time factor",
                    format!("{:.2}", self.live.last_advance / dt),
                    "Simulated seconds per wall-clock second",
                );
            });
        ui.separator();
        ui.heading("view");
        ui.add(
            egui::Slider::new(&mut self.view.magnification, 1.0..=50.0)
                .logarithmic(true)
                .text("deflection ×"),
        )
        .on_hover_text("Magnification of the arm's joint deviations (millimetres at true scale)");
        ui.checkbox(&mut self.view.ghost, "ghost of the nominal arm");
        ui.checkbox(&mut self.view.debug, "frame-time overlay");
        ui.add(egui::Slider::new(&mut self.live.window, 2.0..=60.0).text("plot window [s]"));
        ui.label(egui::RichText::new("drag: pan · wheel: zoom · double-click: follow").small());
    }

    fn take_dropped_files(&mut self, ui: &egui::Ui) {
        let files = ui.input(|i| i.raw.dropped_files.clone());
        for f in files {
            #[cfg(not(target_arch = "wasm32"))]
            if let Ok(bytes) = f.bytes() {
                let name = f.path().display().to_string();
                controls::open_text(&mut self.live, &name, &String::from_utf8_lossy(&bytes));
            }
            #[cfg(target_arch = "wasm32")]
            let _ = f;
        }
    }
}

impl eframe::App for MrArmApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let start = web_time::Instant::now();
        self.take_dropped_files(ui);
        #[cfg(target_arch = "wasm32")]
        web::exchange(self);
        let dt = ui.input(|i| i.stable_dt).clamp(0.0, 0.1) as f64;
        self.live.frame(dt);
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(290.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls.ui(ui, &mut self.live));
            });
        egui::Panel::right("metrics")
            .resizable(true)
            .default_size(220.0)
            .show(ui, |ui| self.metrics_ui(ui));
        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(340.0)
            .min_size(240.0)
            .show(ui, |ui| Plots::ui(ui, &self.live));
        egui::CentralPanel::default().show(ui, |ui| self.scene_view(ui));
        if !self.live.paused {
            ui.ctx().request_repaint();
        }
        self.frames += 1;
        self.frame_times.push(start.elapsed().as_secs_f64() * 1e3);
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}
