//! The sweep's result: a line plot of the metric against one key (egui_plot), or a heatmap of it
//! over two keys (drawn with egui's painter) with a colour scale and its legend. Hovering shows
//! a point's keys and value; a click picks the point, which the view loads as the setup.

use crate::widgets::palette::{heat, FAILED, HOVERED, NOT_RUN};
use eframe::egui::{self, Pos2, Rect, Sense, Stroke, Vec2};
use egui_plot::{Line, MarkerShape, Plot, PlotPoints, Points};
use mrarm_core::analysis::sweep::table::SweepTable;
use mrarm_core::numerics::format::significant;

/// How the metric is shown: its name, unit on screen and the factor from SI.
#[derive(Clone, Debug)]
pub struct MetricShown {
    /// The metric's summary name.
    pub name: String,
    /// MetricShown value = SI value times this.
    pub scale: f64,
    /// Unit on screen.
    pub unit: &'static str,
}

/// What the user did with the plot this frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Picked {
    /// The point under the pointer.
    pub hovered: Option<usize>,
    /// The point clicked.
    pub clicked: Option<usize>,
    /// Where the heatmap's cells lie on screen (two keys only).
    pub cells: Option<Rect>,
}

/// Significant digits of the sweep's numbers: the keys' values, the metric, the axes' ticks.
pub const DIGITS: usize = 4;

/// The text for point `i`: its keys and its value (or its error).
pub fn point_text(t: &SweepTable, i: usize, m: &MetricShown, units: &[&str]) -> String {
    let mut s: Vec<String> = t.points[i]
        .iter()
        .zip(units)
        .map(|((k, v), u)| format!("{k} = {} {u}", significant(*v, DIGITS)))
        .collect();
    s.push(match (t.value(i, 0), t.error(i)) {
        (Some(v), _) => format!(
            "{} = {} {}",
            m.name,
            significant(v * m.scale, DIGITS),
            m.unit
        ),
        (None, Some(e)) => format!("failed: {e}"),
        _ => "not run yet".into(),
    });
    s.push("click to load this point as the setup".into());
    s.join("\n")
}

/// The line plot of one key.
pub fn line(ui: &mut egui::Ui, t: &SweepTable, m: &MetricShown, units: &[&'static str]) -> Picked {
    let axis = &t.axes[0];
    let pts: Vec<[f64; 2]> = (0..t.len())
        .filter_map(|i| Some([axis.values[i], t.value(i, 0)? * m.scale]))
        .collect();
    let failed: Vec<[f64; 2]> = (0..t.len())
        .filter(|i| t.error(*i).is_some())
        .map(|i| [axis.values[i], 0.0])
        .collect();
    // the plot's hover text borrows the table for the frame: nothing is copied
    let xs = &axis.values;
    let nearest =
        |x: f64| (0..xs.len()).min_by(|a, b| (xs[*a] - x).abs().total_cmp(&(xs[*b] - x).abs()));
    let resp = Plot::new("sweep line")
        .height(ui.available_height().max(200.0))
        .x_axis_label(format!(
            "{} [{}]",
            axis.key,
            units.first().copied().unwrap_or("")
        ))
        .y_axis_label(format!("{} [{}]", m.name, m.unit))
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .label_formatter(move |h| {
            let x = match h {
                egui_plot::HoverPosition::NearDataPoint { position, .. } => position.x,
                egui_plot::HoverPosition::Elsewhere { position } => position.x,
            };
            Some(point_text(t, nearest(x)?, m, units))
        })
        .show(ui, |plot| {
            plot.line(Line::new(m.name.clone(), PlotPoints::from(pts.clone())));
            plot.points(
                Points::new("points", PlotPoints::from(pts))
                    .radius(4.0)
                    .filled(true),
            );
            if !failed.is_empty() {
                plot.points(
                    Points::new("failed", PlotPoints::from(failed))
                        .shape(MarkerShape::Cross)
                        .radius(6.0)
                        .color(FAILED),
                );
            }
        });
    let at = |p: Option<Pos2>| p.and_then(|p| nearest(resp.transform.value_from_position(p).x));
    Picked {
        hovered: at(resp.response.hover_pos()),
        clicked: if resp.response.clicked() {
            at(resp.response.interact_pointer_pos())
        } else {
            None
        },
        cells: None,
    }
}

/// The heatmap of two keys: the first along x, the second along y (upwards).
pub fn heatmap(ui: &mut egui::Ui, t: &SweepTable, m: &MetricShown, units: &[&str]) -> Picked {
    let size = Vec2::new(ui.available_width(), ui.available_height().max(220.0));
    let (rect, resp) = ui.allocate_exact_size(size, Sense::click());
    let pen = Pen {
        painter: ui.painter_at(rect),
        text: ui.style().visuals.text_color(),
        font: egui::FontId::proportional(12.0),
    };
    let cells = Rect::from_min_max(
        rect.min + Vec2::new(78.0, 8.0),
        rect.max - Vec2::new(120.0, 46.0),
    );
    if cells.width() < 20.0 || cells.height() < 20.0 {
        return Picked::default();
    }
    let grid = Grid::new(cells, t.axes[0].values.len(), t.axes[1].values.len());
    let range = t.range(0);
    paint_cells(&pen, &grid, t, range);
    axis_ticks(&pen, &grid, t);
    axis_labels(&pen, &grid, rect, t, units);
    colour_scale(&pen, &grid, t, m, range);
    let hovered = resp.hover_pos().and_then(|p| grid.index(p));
    if let Some(i) = hovered {
        let (a, b) = (i / grid.ny, i % grid.ny);
        pen.painter.rect_stroke(
            grid.cell(a, b),
            0.0,
            Stroke::new(2.0, HOVERED),
            egui::StrokeKind::Inside,
        );
    }
    let clicked = if resp.clicked() {
        resp.interact_pointer_pos().and_then(|p| grid.index(p))
    } else {
        None
    };
    if let Some(i) = hovered {
        resp.on_hover_ui_at_pointer(|ui| {
            ui.label(point_text(t, i, m, units));
        });
    }
    Picked {
        hovered,
        clicked,
        cells: Some(cells),
    }
}

/// What the heatmap draws with: its painter, the text's colour and font.
struct Pen {
    /// The painter, clipped to the heatmap's rectangle.
    painter: egui::Painter,
    /// Colour of the text, the ticks and the colour bar's frame.
    text: egui::Color32,
    /// Font of the text.
    font: egui::FontId,
}

impl Pen {
    /// `s` at `at` [points], anchored by `align`.
    fn text(&self, at: Pos2, align: egui::Align2, s: impl ToString) {
        self.painter
            .text(at, align, s, self.font.clone(), self.text);
    }

    /// A tick from `a` to `b` [points].
    fn tick(&self, a: Pos2, b: Pos2) {
        self.painter
            .line_segment([a, b], Stroke::new(1.0, self.text));
    }
}

/// Where the heatmap's cells lie on screen: `nx` columns by `ny` rows in `cells`, each `cw` by
/// `ch` [points].
struct Grid {
    /// The cells' rectangle.
    cells: Rect,
    /// Columns: the values of the first key.
    nx: usize,
    /// Rows: the values of the second key.
    ny: usize,
    /// A cell's width [points].
    cw: f32,
    /// A cell's height [points].
    ch: f32,
}

impl Grid {
    /// `nx` by `ny` cells over `cells`.
    fn new(cells: Rect, nx: usize, ny: usize) -> Grid {
        let (cw, ch) = (cells.width() / nx as f32, cells.height() / ny as f32);
        Grid {
            cells,
            nx,
            ny,
            cw,
            ch,
        }
    }

    /// The cell of the `a`-th value of the first key and the `b`-th of the second (upwards).
    fn cell(&self, a: usize, b: usize) -> Rect {
        let (cells, cw, ch) = (self.cells, self.cw, self.ch);
        Rect::from_min_size(
            Pos2::new(
                cells.min.x + a as f32 * cw,
                cells.max.y - (b + 1) as f32 * ch,
            ),
            Vec2::new(cw, ch),
        )
    }

    /// The point of the table under `p`, if a cell is.
    fn index(&self, p: Pos2) -> Option<usize> {
        let cells = self.cells;
        if !cells.contains(p) {
            return None;
        }
        let a = (((p.x - cells.min.x) / self.cw) as usize).min(self.nx - 1);
        let b = (((cells.max.y - p.y) / self.ch) as usize).min(self.ny - 1);
        Some(a * self.ny + b)
    }
}

/// Each point's cell in its value's colour over the metric's `range` (SI), or as failed or not
/// run yet.
fn paint_cells(pen: &Pen, grid: &Grid, t: &SweepTable, range: Option<(f64, f64)>) {
    let frac = |v: f64| match range {
        Some((lo, hi)) if hi > lo => (v - lo) / (hi - lo),
        _ => 0.5,
    };
    for a in 0..grid.nx {
        for b in 0..grid.ny {
            let i = a * grid.ny + b;
            let c = match (t.value(i, 0), t.error(i)) {
                (Some(v), _) => heat(frac(v)),
                (None, Some(_)) => FAILED,
                _ => NOT_RUN,
            };
            pen.painter.rect_filled(grid.cell(a, b), 0.0, c);
        }
    }
}

/// The keys' ticks below and left of the cells: every value when they fit, else every k-th.
fn axis_ticks(pen: &Pen, grid: &Grid, t: &SweepTable) {
    let (cells, cw, ch) = (grid.cells, grid.cw, grid.ch);
    let every = |n: usize, room: f32, need: f32| ((need * n as f32 / room).ceil() as usize).max(1);
    let kx = every(grid.nx, cells.width(), 56.0);
    for a in (0..grid.nx).step_by(kx) {
        let x = cells.min.x + (a as f32 + 0.5) * cw;
        pen.tick(Pos2::new(x, cells.max.y), Pos2::new(x, cells.max.y + 4.0));
        let at = Pos2::new(x, cells.max.y + 6.0);
        pen.text(
            at,
            egui::Align2::CENTER_TOP,
            significant(t.axes[0].values[a], DIGITS),
        );
    }
    let ky = every(grid.ny, cells.height(), 18.0);
    for b in (0..grid.ny).step_by(ky) {
        let y = cells.max.y - (b as f32 + 0.5) * ch;
        pen.tick(Pos2::new(cells.min.x - 4.0, y), Pos2::new(cells.min.x, y));
        let at = Pos2::new(cells.min.x - 6.0, y);
        pen.text(
            at,
            egui::Align2::RIGHT_CENTER,
            significant(t.axes[1].values[b], DIGITS),
        );
    }
}

/// The keys' names and units: the first under its ticks, the second turned up at the left
/// edge of `rect`.
fn axis_labels(pen: &Pen, grid: &Grid, rect: Rect, t: &SweepTable, units: &[&str]) {
    let (cells, text) = (grid.cells, pen.text);
    let x_unit = units.first().copied().unwrap_or("");
    pen.text(
        Pos2::new(cells.center().x, cells.max.y + 24.0),
        egui::Align2::CENTER_TOP,
        format!("{} [{}]", t.axes[0].key, x_unit),
    );
    let y_unit = units.get(1).copied().unwrap_or("");
    let ylabel = pen.painter.layout_no_wrap(
        format!("{} [{}]", t.axes[1].key, y_unit),
        pen.font.clone(),
        text,
    );
    let yl = Pos2::new(rect.min.x + 2.0, cells.center().y + ylabel.size().x / 2.0);
    pen.painter.add(
        egui::epaint::TextShape::new(yl, ylabel, text).with_angle(-std::f32::consts::FRAC_PI_2),
    );
}

/// The colour scale right of the cells and its legend: the metric's name and unit, its `range`
/// (SI) in five ticks, and a swatch for failed points if any failed.
fn colour_scale(
    pen: &Pen,
    grid: &Grid,
    t: &SweepTable,
    m: &MetricShown,
    range: Option<(f64, f64)>,
) {
    let cells = grid.cells;
    let bar = Rect::from_min_max(
        Pos2::new(cells.max.x + 16.0, cells.min.y + 18.0),
        Pos2::new(cells.max.x + 34.0, cells.max.y),
    );
    let strips = 64;
    for k in 0..strips {
        let f0 = k as f32 / strips as f32;
        let r = Rect::from_min_max(
            Pos2::new(
                bar.min.x,
                bar.max.y - (f0 + 1.0 / strips as f32) * bar.height(),
            ),
            Pos2::new(bar.max.x, bar.max.y - f0 * bar.height() + 0.5),
        );
        pen.painter
            .rect_filled(r, 0.0, heat((k as f64 + 0.5) / strips as f64));
    }
    let frame = Stroke::new(1.0, pen.text);
    pen.painter
        .rect_stroke(bar, 0.0, frame, egui::StrokeKind::Outside);
    let at = Pos2::new(bar.min.x - 4.0, cells.min.y);
    pen.text(
        at,
        egui::Align2::LEFT_TOP,
        format!("{} [{}]", m.name, m.unit),
    );
    if let Some((lo, hi)) = range {
        for k in 0..=4 {
            let f = k as f64 / 4.0;
            let y = bar.max.y - f as f32 * bar.height();
            pen.tick(Pos2::new(bar.max.x, y), Pos2::new(bar.max.x + 4.0, y));
            let at = Pos2::new(bar.max.x + 6.0, y);
            pen.text(
                at,
                egui::Align2::LEFT_CENTER,
                significant((lo + f * (hi - lo)) * m.scale, DIGITS),
            );
        }
    }
    if t.failed() > 0 {
        pen.painter.rect_filled(
            Rect::from_min_size(Pos2::new(bar.min.x, bar.max.y + 8.0), Vec2::splat(10.0)),
            0.0,
            FAILED,
        );
        let at = Pos2::new(bar.min.x + 14.0, bar.max.y + 13.0);
        pen.text(at, egui::Align2::LEFT_CENTER, "failed");
    }
}
