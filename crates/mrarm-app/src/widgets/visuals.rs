//! The app's look: egui's dark visuals on either theme, with the panels' background painted by
//! the frame's clear instead of by a rectangle per panel.
//!
//! Every panel filling its own rectangle paints the whole window once more each frame. On a
//! GPU that is nothing; in a software renderer (SwiftShader, llvmpipe: a browser without GPU
//! acceleration) it was 40 % of the frame (docs/app.md, "Frame and first frame"). So the panels
//! are transparent and the clear colour is their colour: the same picture.
//!
//! Text is drawn unhinted. The app's font subsets carry no hinting instructions, so egui's
//! hinting runs skrifa's autohinter, which sets itself up again each time the size of the glyphs
//! it draws changes: on the page's first frame that doubled the cost of drawing the glyphs into
//! the atlas (about 30 ms of the first frame on the WebGL2 path; docs/app.md, "Frame and first
//! frame"). Unhinted text, as egui drew it before 0.33, differs from hinted text by a faint
//! softening of some stems at 100 %.

use eframe::egui::{self, Color32};

/// The panels' colour (egui's dark `panel_fill`), painted by the clear.
pub const PANEL: Color32 = Color32::from_gray(27);

/// The visuals of both themes: dark, with transparent panels.
pub fn install(ctx: &egui::Context) {
    for theme in [egui::Theme::Dark, egui::Theme::Light] {
        ctx.set_visuals_of(theme, visuals());
    }
}

/// egui's dark visuals with transparent panels and unhinted text (see the module's note).
pub fn visuals() -> egui::Visuals {
    let mut v = egui::Visuals::dark();
    debug_assert_eq!(
        v.panel_fill, PANEL,
        "the clear paints egui's own panel colour"
    );
    v.panel_fill = Color32::TRANSPARENT;
    v.text_options.font_hinting = false;
    v
}

/// The frame's clear colour, as eframe asks for it.
pub fn clear_color() -> [f32; 4] {
    PANEL.to_normalized_gamma_f32()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clear_paints_the_panels_colour() {
        assert_eq!(egui::Visuals::dark().panel_fill, PANEL);
        assert_eq!(visuals().panel_fill, Color32::TRANSPARENT);
        assert!(!visuals().text_options.font_hinting, "unhinted text");
        let [r, g, b, a] = clear_color();
        assert_eq!(a, 1.0, "an opaque clear: nothing of the page shows through");
        assert!((r - 27.0 / 255.0).abs() < 1e-6 && r == g && g == b);
    }
}
