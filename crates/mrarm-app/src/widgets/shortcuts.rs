//! Keyboard shortcuts and their help overlay: space plays or pauses, the right arrow steps, r
//! resets, p pins the running setup as a reference (the compare view's Pin), ? shows or hides
//! the list. They act only while no text field has the keyboard (a typed space or r stays in
//! the field).

use crate::MrArmApp;
use eframe::egui::{self, Key, Modifiers};

/// The shortcuts as the help overlay lists them: (key, what it does).
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("space", "play / pause (replay once the run has ended)"),
    (
        "right arrow",
        "pause and step (by the step size of the run controls)",
    ),
    ("r", "reset: back to t = 0 with the last valid setup"),
    ("p", "pin the running setup as a reference (up to three)"),
    ("?", "show or hide this list"),
];

/// Acts on the shortcuts pressed this frame.
pub fn handle(app: &mut MrArmApp, ctx: &egui::Context) {
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let (space, right, r, pin, help) = ctx.input_mut(|i| {
        (
            i.consume_key(Modifiers::NONE, Key::Space),
            i.consume_key(Modifiers::NONE, Key::ArrowRight),
            i.consume_key(Modifiers::NONE, Key::R),
            i.consume_key(Modifiers::NONE, Key::P),
            i.consume_key(Modifiers::NONE, Key::Questionmark),
        )
    });
    if pin {
        app.pin_reference();
    }
    let live = &mut app.live;
    if space {
        live.play_pause();
    }
    if right {
        live.step(app.controls.step.seconds());
    }
    if r {
        app.controls.reset(live);
    }
    if help {
        app.help_open = !app.help_open;
    }
}

/// The help overlay, while open.
pub fn help_ui(ctx: &egui::Context, open: &mut bool) {
    if !*open {
        return;
    }
    egui::Window::new("keyboard shortcuts")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                for (k, what) in SHORTCUTS {
                    ui.strong(*k);
                    ui.label(*what);
                    ui.end_row();
                }
            });
            ui.label(egui::RichText::new("They act while no text field is being edited.").small());
        });
}
