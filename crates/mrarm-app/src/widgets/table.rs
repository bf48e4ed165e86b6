//! A striped table laid out in one pass: each column is as wide as its widest cell, measured from
//! the cells' laid-out text before anything is drawn.
//!
//! `egui::Grid` learns its columns' widths by drawing itself hidden the first time it is shown and
//! asking egui to lay the whole frame out again. The metrics table is on the page's first frame,
//! where that second pass of every panel cost about 50 ms on the WebGL2 path (docs/app.md, "Frame
//! and first frame"); this table draws the same rows at once.

use eframe::egui::{self, Align, Layout, TextStyle, TextWrapMode};

/// One cell: its text and what hovering it tells, if anything.
pub struct Cell<'a> {
    /// The text, as it is drawn.
    pub text: egui::WidgetText,
    /// The tooltip.
    pub tip: Option<&'a str>,
}

impl<'a> Cell<'a> {
    /// A cell without a tooltip.
    pub fn new(text: impl Into<egui::WidgetText>) -> Cell<'a> {
        Cell {
            text: text.into(),
            tip: None,
        }
    }

    /// A cell that tells `tip` when hovered.
    pub fn tip(text: impl Into<egui::WidgetText>, tip: &'a str) -> Cell<'a> {
        Cell {
            text: text.into(),
            tip: Some(tip),
        }
    }
}

/// The widths of the columns (points): the widest cell of each, over rows of any length.
pub fn column_widths(rows: &[Vec<f32>]) -> Vec<f32> {
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    (0..columns)
        .map(|k| {
            rows.iter()
                .filter_map(|r| r.get(k).copied())
                .fold(0.0, f32::max)
        })
        .collect()
}

/// Draws `rows` as a table, every other row on the faint background (as a striped `egui::Grid`),
/// the cells' text unwrapped and aligned left, the rows at least the interactive height.
pub fn show(ui: &mut egui::Ui, rows: Vec<Vec<Cell<'_>>>) {
    let spacing = ui.spacing().item_spacing;
    let min_height = ui.spacing().interact_size.y;
    let laid: Vec<Vec<_>> = rows
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|c| {
                    let galley = c.text.into_galley(
                        ui,
                        Some(TextWrapMode::Extend),
                        f32::INFINITY,
                        TextStyle::Body,
                    );
                    (galley, c.tip)
                })
                .collect()
        })
        .collect();
    let sizes: Vec<Vec<f32>> = laid
        .iter()
        .map(|row| row.iter().map(|(g, _)| g.size().x).collect())
        .collect();
    let widths = column_widths(&sizes);
    let total = widths.iter().sum::<f32>() + spacing.x * widths.len().saturating_sub(1) as f32;
    for (r, row) in laid.into_iter().enumerate() {
        let height = row
            .iter()
            .map(|(g, _)| g.size().y)
            .fold(min_height, f32::max);
        if r % 2 == 1 {
            let stripe = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(total, height));
            ui.painter().rect_filled(
                stripe.expand2(egui::vec2(2.0, 0.5 * spacing.y)),
                0.0,
                ui.visuals().faint_bg_color,
            );
        }
        ui.horizontal(|ui| {
            for ((galley, tip), width) in row.into_iter().zip(&widths) {
                ui.allocate_ui_with_layout(
                    egui::vec2(*width, height),
                    Layout::left_to_right(Align::Center),
                    |ui| {
                        ui.set_min_size(egui::vec2(*width, height));
                        let label = ui.add(egui::Label::new(galley));
                        if let Some(tip) = tip {
                            label.on_hover_text(tip);
                        }
                    },
                );
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::column_widths;

    #[test]
    fn a_column_is_as_wide_as_its_widest_cell() {
        let rows = vec![vec![10.0, 40.0, 5.0], vec![30.0, 20.0], vec![]];
        assert_eq!(column_widths(&rows), vec![30.0, 40.0, 5.0]);
        assert!(column_widths(&[]).is_empty());
    }
}
