//! The app's colours, by role, in one place (8-bit sRGB, as they show on screen): the live
//! traces that every plot cycles through, the pinned references (dashed in the plots, a ghost arm
//! in the scene), the frequency response's two curves, the damper lab's loops, the sweep
//! heatmap's colour scale, the message banners and the text drawn over the scene.
//!
//! A reference is never drawn in a live trace's colour: the test below keeps each reference at
//! least [`DISTINCT`] (summed over R, G and B) from every live trace and from the other
//! references. The scene's own shapes (hull, tracks, links, the dampers' force colours) are the
//! renderer's linear colours in `live/scene.rs`.

use eframe::egui::Color32;

/// The live traces of a plot, in order; a plot with more traces starts again at the first.
pub const TRACES: [Color32; 8] = [
    Color32::from_rgb(228, 87, 86),
    Color32::from_rgb(76, 145, 220),
    Color32::from_rgb(240, 175, 60),
    Color32::from_rgb(90, 185, 110),
    Color32::from_rgb(175, 120, 210),
    Color32::from_rgb(70, 190, 190),
    Color32::from_rgb(230, 130, 180),
    Color32::from_rgb(170, 170, 170),
];

/// The pinned references, one per reference (`live::compare::MAX_REFERENCES`): deep teal,
/// magenta and brown, readable on the plots' dark background and on the scene's sky, and
/// none of them near a live trace's colour.
pub const REFERENCES: [Color32; 3] = [
    Color32::from_rgb(0, 130, 150),
    Color32::from_rgb(200, 10, 200),
    Color32::from_rgb(120, 90, 20),
];

/// Least summed RGB distance between a reference's colour and a live trace's, or another
/// reference's.
pub const DISTINCT: u32 = 120;

const SKY_BLUE: Color32 = Color32::from_rgb(90, 160, 255);

/// The frequency response of the linearised model.
pub const LINEAR: Color32 = SKY_BLUE;
/// The frequency response measured by stepped sines of the full model.
pub const STEPPED: Color32 = Color32::from_rgb(250, 130, 60);

/// The damper lab's loops, one per current (the lab runs at most this many currents).
pub const LOOPS: [Color32; 6] = [
    SKY_BLUE,
    Color32::from_rgb(250, 170, 60),
    Color32::from_rgb(230, 80, 80),
    Color32::from_rgb(120, 210, 120),
    Color32::from_rgb(200, 120, 230),
    Color32::from_rgb(230, 230, 110),
];
/// The damper lab's yield stress against the field.
pub const FLUID_CURVE: Color32 = LOOPS[0];
/// The damper lab's mark of the field at the running current.
pub const FIELD_MARK: Color32 = LOOPS[2];

/// The heatmap's colour scale: viridis in five stops (perceptually even, readable by the
/// colour-blind), from low to high.
const HEAT_STOPS: [[f32; 3]; 5] = [
    [68.0, 1.0, 84.0],
    [59.0, 82.0, 139.0],
    [33.0, 145.0, 140.0],
    [94.0, 201.0, 98.0],
    [253.0, 231.0, 37.0],
];

/// The colour of `t` in [0, 1] on the heatmap's scale (clamped).
pub fn heat(t: f64) -> Color32 {
    let t = (t.clamp(0.0, 1.0) * (HEAT_STOPS.len() - 1) as f64) as f32;
    let i = (t.floor() as usize).min(HEAT_STOPS.len() - 2);
    let f = t - i as f32;
    let c = |k: usize| (HEAT_STOPS[i][k] * (1.0 - f) + HEAT_STOPS[i + 1][k] * f).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}
/// A heatmap cell whose point has not run yet.
pub const NOT_RUN: Color32 = Color32::from_rgb(45, 45, 48);
/// A heatmap cell whose point failed (and its swatch in the legend).
pub const FAILED: Color32 = Color32::from_rgb(150, 40, 40);
/// The outline of the heatmap cell under the pointer.
pub const HOVERED: Color32 = Color32::WHITE;

/// An error banner's background.
pub const ERROR_FILL: Color32 = Color32::from_rgb(70, 22, 22);
/// An error banner's frame.
pub const ERROR_STROKE: Color32 = Color32::from_rgb(255, 140, 120);
/// A note's (information's) background.
pub const NOTE_FILL: Color32 = Color32::from_rgb(25, 40, 65);
/// A note's frame.
pub const NOTE_STROKE: Color32 = Color32::from_rgb(150, 190, 255);

/// Text over the scene's sky: the time and place, the mode shown.
pub const ON_SKY: Color32 = Color32::BLACK;
/// A warning over the scene's sky (magnified deflections, not keeping up with real time).
pub const ON_SKY_WARNING: Color32 = Color32::from_rgb(140, 20, 20);
/// Information over the scene's sky (the frame times of the debug overlay).
pub const ON_SKY_INFO: Color32 = Color32::from_rgb(30, 30, 90);
/// The scene's labels at world positions (A, B, C) and its "no renderer" notice.
pub const SCENE_LABEL: Color32 = Color32::WHITE;
/// The background of the scene's key (what A, B, C are, the damper force scale).
pub const KEY_FILL: Color32 = Color32::from_black_alpha(150);
/// The text of the scene's key.
pub const KEY_TEXT: Color32 = Color32::WHITE;

/// Summed RGB distance between two colours.
pub fn distance(a: Color32, b: Color32) -> u32 {
    let d = |x: u8, y: u8| (x as i32 - y as i32).unsigned_abs();
    d(a.r(), b.r()) + d(a.g(), b.g()) + d(a.b(), b.b())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_reference_is_drawn_in_a_live_traces_colour() {
        for (i, r) in REFERENCES.iter().enumerate() {
            for (k, t) in TRACES.iter().enumerate() {
                assert!(
                    distance(*r, *t) >= DISTINCT,
                    "reference {i} {r:?} is {} from trace {k} {t:?}",
                    distance(*r, *t)
                );
            }
            for (k, o) in REFERENCES.iter().enumerate().filter(|(k, _)| *k != i) {
                assert!(distance(*r, *o) >= DISTINCT, "references {i} and {k}");
            }
        }
        // the clashes this replaced: the first reference's teal beside dB z's cyan (110), the
        // second's magenta beside dB x's lavender (105)
        assert!(distance(Color32::from_rgb(20, 150, 170), TRACES[5]) < DISTINCT);
        assert!(distance(Color32::from_rgb(200, 50, 200), TRACES[4]) < DISTINCT);
    }

    #[test]
    fn the_heat_scale_runs_from_dark_violet_to_yellow() {
        assert_eq!(heat(0.0), Color32::from_rgb(68, 1, 84));
        assert_eq!(heat(1.0), Color32::from_rgb(253, 231, 37));
        assert_eq!(heat(-1.0), heat(0.0));
        let l = |c: Color32| c.r() as u32 + c.g() as u32 + c.b() as u32;
        assert!((0..10).all(|k| l(heat(k as f64 / 10.0)) < l(heat((k + 1) as f64 / 10.0))));
    }

    #[test]
    fn a_failed_cell_reads_as_no_value_of_the_scale() {
        assert!((0..=100).all(|k| distance(heat(k as f64 / 100.0), FAILED) >= DISTINCT));
    }
}
