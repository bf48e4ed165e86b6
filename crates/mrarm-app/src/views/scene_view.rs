//! The scene in the middle of the window: the camera (framing the whole robot unless the user
//! zoomed or panned; the wheel zooms about the cursor; double-click or "Fit" frames it again),
//! the wgpu paint callback, the labels, the key and the optional debug overlay.

use crate::live::scene::{self, ViewOptions};
use crate::widgets::palette;
use crate::{views::render, MrArmApp};
use eframe::egui;
use eframe::egui_wgpu;

/// How the scene is looked at.
#[derive(Clone, Debug)]
pub struct ViewState {
    /// Points per metre set by the user; `None` frames the robot (fit).
    pub zoom: Option<f32>,
    /// Offset of the camera from the framed robot [m].
    pub pan: egui::Vec2,
    /// Deflection magnification of the arm.
    pub magnification: f64,
    /// Show the nominal arm as a ghost.
    pub ghost: bool,
    /// Show the debug overlay (frame time, real-time factor).
    pub debug: bool,
}

impl Default for ViewState {
    fn default() -> Self {
        ViewState {
            zoom: None,
            pan: egui::Vec2::ZERO,
            magnification: 5.0,
            ghost: true,
            debug: false,
        }
    }
}

impl ViewState {
    /// Frame the whole robot again.
    pub fn fit(&mut self) {
        self.zoom = None;
        self.pan = egui::Vec2::ZERO;
    }
}

/// Force at which the dampers' colour saturates [N] (robot; the oscillator uses its own).
pub const FORCE_SCALE: f64 = 150.0;

/// Force at which the oscillator's damper colour saturates [N].
pub const FORCE_SCALE_QUARTER_CAR: f64 = 500.0;

/// Where things were drawn in the last frame (for tests and the browser hooks), in points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneLayout {
    /// The scene's rectangle.
    pub rect: egui::Rect,
    /// Hinges A, B, C on screen (robot only).
    pub hinges: Option<[egui::Pos2; 3]>,
    /// Points per metre.
    pub zoom: f32,
}

impl Default for SceneLayout {
    fn default() -> Self {
        SceneLayout {
            rect: egui::Rect::NOTHING,
            hinges: None,
            zoom: 0.0,
        }
    }
}

impl MrArmApp {
    /// Draws the scene into the available rectangle.
    pub fn scene_view(&mut self, ui: &mut egui::Ui) {
        let sample = self.live.latest();
        self.scene_of(ui, None, sample);
    }

    /// Draws `sample` of `model` (the running model when `None`) into the available rectangle:
    /// the live run, or a pose made up by a view (a mode shape).
    pub fn scene_of(
        &mut self,
        ui: &mut egui::Ui,
        model: Option<&mrarm_core::Model>,
        sample: mrarm_core::plant::Sample,
    ) {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        // a made-up pose (a mode shape) is drawn without the references' arms
        let live_scene = model.is_none();
        let model = model.unwrap_or(self.live.model());
        let b = scene::bounds(model, &sample);
        let fit = ((rect.width() as f64 / (b[2] - b[0])).min(rect.height() as f64 / (b[3] - b[1]))
            as f32)
            .clamp(20.0, 4000.0);
        let base = [0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])];
        let mut zoom = self.view.zoom.unwrap_or(fit);
        let center_of = |pan: egui::Vec2| [base[0] + pan.x as f64, base[1] + pan.y as f64];
        if response.dragged() {
            self.view.zoom = Some(zoom);
            self.view.pan -= response.drag_delta() / zoom * egui::vec2(1.0, -1.0);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let new = (zoom * (1.0 + scroll * 0.002)).clamp(20.0, 4000.0);
                if let Some(cursor) = response.hover_pos() {
                    // keep the world point under the cursor where it is
                    let d = (cursor - rect.center()) * egui::vec2(1.0, -1.0);
                    self.view.pan += d / zoom - d / new;
                }
                zoom = new;
                self.view.zoom = Some(new);
            }
        }
        if response.double_clicked() {
            self.view.fit();
            zoom = fit;
        }
        let center = center_of(self.view.pan);
        let quarter = !model.plant.has_arm();
        let half_w = rect.width() as f64 / zoom as f64 * 0.5;
        let opts = ViewOptions {
            // a made-up pose (a mode shape) is at true scale: the same factor on every coordinate
            magnification: if quarter || !live_scene {
                1.0
            } else {
                self.view.magnification
            },
            ghost: self.view.ghost && !quarter,
            force_scale: if quarter {
                FORCE_SCALE_QUARTER_CAR
            } else {
                FORCE_SCALE
            },
            x_range: [center[0] - half_w - 1.0, center[0] + half_w + 1.0],
        };
        let mut sc = scene::build(model, &sample, &opts);
        // the pinned references' arms at the live run's simulated time
        if live_scene {
            sc.prims.extend(
                self.compare
                    .ghosts(&self.live, sample.t, opts.magnification),
            );
        }
        let painter = ui.painter_at(rect);
        let ppp = ui.ctx().pixels_per_point();
        if self.wgpu_ready {
            let half = [rect.width(), rect.height()].map(|x| (x / zoom * 0.5) as f64);
            sc.prims.insert(0, scene::sky(center, half));
            let cam = render::Camera::new(
                [center[0] as f32, center[1] as f32],
                zoom * ppp,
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
            let [r, g, b] = scene::SKY_RGB;
            painter.rect_filled(rect, 0.0, egui::Color32::from_rgb(r, g, b));
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "no wgpu renderer: scene unavailable",
                egui::FontId::proportional(16.0),
                palette::SCENE_LABEL,
            );
        }
        let to_screen = |p: [f32; 2]| {
            egui::pos2(
                rect.center().x + (p[0] - center[0] as f32) * zoom,
                rect.center().y - (p[1] - center[1] as f32) * zoom,
            )
        };
        for l in &sc.labels {
            painter.text(
                to_screen(l.at),
                egui::Align2::LEFT_BOTTOM,
                &l.text,
                egui::FontId::proportional(14.0),
                palette::SCENE_LABEL,
            );
        }
        self.scene_layout = SceneLayout {
            rect,
            hinges: scene::hinges(model, &sample, opts.magnification)
                .map(|h| h.map(|p| to_screen([p[0] as f32, p[1] as f32]))),
            zoom,
        };
        self.overlay(&painter, rect, &sample, opts.magnification);
        key(&painter, rect, quarter, opts.force_scale);
        // the Fit button, top right of the scene
        let fit_rect = egui::Rect::from_min_size(
            egui::pos2(rect.right() - 52.0, rect.top() + 6.0),
            egui::vec2(46.0, 22.0),
        );
        if ui
            .put(fit_rect, egui::Button::new("Fit"))
            .on_hover_text("Frame the whole robot (also: double-click the scene)")
            .clicked()
        {
            self.view.fit();
        }
    }

    fn overlay(
        &self,
        painter: &egui::Painter,
        rect: egui::Rect,
        sample: &mrarm_core::plant::Sample,
        magnification: f64,
    ) {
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
            palette::ON_SKY,
        );
        if (magnification - 1.0).abs() > 1e-9 {
            line(
                format!("arm deflections magnified ×{magnification:.0}"),
                palette::ON_SKY_WARNING,
            );
        }
        if self.live.pace.ratio() < crate::live::pace::KEEPING_UP {
            line(
                format!(
                    "{:.2}× real time: cannot keep up",
                    self.live.pace.ratio() * self.live.speed
                ),
                palette::ON_SKY_WARNING,
            );
        }
        if self.view.debug {
            let (med, p95) = self.frame_times.median_p95();
            line(
                format!("frame CPU {med:4.2} ms median, {p95:4.2} ms p95"),
                palette::ON_SKY_INFO,
            );
            line(
                format!("real-time factor {:.2}", self.realtime_factor),
                palette::ON_SKY_INFO,
            );
        }
    }
}

/// The key in the scene's lower left corner: what A, B, C are, and the damper force colours.
fn key(painter: &egui::Painter, rect: egui::Rect, quarter: bool, scale: f64) {
    let w = 190.0;
    let h = if quarter { 40.0 } else { 58.0 };
    let r = egui::Rect::from_min_size(
        egui::pos2(rect.left() + 8.0, rect.bottom() - h - 8.0),
        egui::vec2(w, h),
    );
    if rect.width() < w + 20.0 || rect.height() < h + 60.0 {
        return;
    }
    painter.rect_filled(r, 4.0, palette::KEY_FILL);
    let font = egui::FontId::proportional(12.0);
    let mut y = r.top() + 4.0;
    if !quarter {
        painter.text(
            egui::pos2(r.left() + 6.0, y),
            egui::Align2::LEFT_TOP,
            "A shoulder · B elbow · C gripper",
            font.clone(),
            palette::KEY_TEXT,
        );
        y += 17.0;
    }
    painter.text(
        egui::pos2(r.left() + 6.0, y),
        egui::Align2::LEFT_TOP,
        "damper force |R|",
        font.clone(),
        palette::KEY_TEXT,
    );
    y += 16.0;
    let bar = egui::Rect::from_min_size(egui::pos2(r.left() + 6.0, y), egui::vec2(110.0, 10.0));
    let n = 22;
    for i in 0..n {
        let f = (i as f64 + 0.5) / n as f64 * scale;
        let c = scene::damper_color(f, scale);
        // the scene's shader writes its colours unconverted, so do the same here
        let srgb = |x: f32| (x.clamp(0.0, 1.0) * 255.0) as u8;
        let x0 = bar.left() + bar.width() * i as f32 / n as f32;
        painter.rect_filled(
            egui::Rect::from_min_max(
                egui::pos2(x0, bar.top()),
                egui::pos2(x0 + bar.width() / n as f32 + 0.5, bar.bottom()),
            ),
            0.0,
            egui::Color32::from_rgb(srgb(c[0]), srgb(c[1]), srgb(c[2])),
        );
    }
    painter.text(
        egui::pos2(bar.right() + 6.0, bar.center().y),
        egui::Align2::LEFT_CENTER,
        format!("0 … {scale:.0} N"),
        font,
        palette::KEY_TEXT,
    );
}
