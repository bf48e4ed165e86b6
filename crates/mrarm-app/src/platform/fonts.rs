//! The app's fonts: subsets of egui's Ubuntu-Light for text and of Hack for monospaced text
//! (`assets/fonts/`, with their licences and the commands that made them), and egui's icon font.
//! egui's built-in set holds both whole (670 KB); the subsets keep the page small (docs/app.md,
//! "Page size").

use eframe::egui::{self, FontData, FontDefinitions, FontFamily, FontTweak};
use std::sync::Arc;

/// Latin, Greek, Cyrillic and common symbols of Ubuntu Light, without hinting instructions.
const UBUNTU_LIGHT: &[u8] = include_bytes!("../../../../assets/fonts/Ubuntu-Light-subset.ttf");
/// Latin-1 and a few punctuation marks of Hack Regular, without hinting.
const HACK: &[u8] = include_bytes!("../../../../assets/fonts/Hack-Regular-subset.ttf");

/// The font set of the app.
pub fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    defs.font_data.insert(
        "Ubuntu-Light".into(),
        Arc::new(FontData::from_static(UBUNTU_LIGHT)),
    );
    defs.font_data
        .insert("Hack".into(), Arc::new(FontData::from_static(HACK)));
    defs.font_data.insert(
        "egui-icons".into(),
        Arc::new(
            FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    defs.families.insert(
        FontFamily::Proportional,
        vec!["Ubuntu-Light".into(), "egui-icons".into()],
    );
    defs.families.insert(
        FontFamily::Monospace,
        vec!["Hack".into(), "Ubuntu-Light".into(), "egui-icons".into()],
    );
    defs
}

/// Installs the app's fonts in `ctx`.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
