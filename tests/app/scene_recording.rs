//! A recording without an `x_A` column counts the hinge's horizontal motion from where the level
//! hinge starts (docs/model.md §3, `x_A = v t + a_x (cos theta - 1) - a_z sin theta`); the
//! scene draws it where the chassis run it replays was on the road, so that the road's step
//! meets the tracks when the recorded pitch rises.

use crate::support as common;
use common::preset_model;
use mrarm_app::live::scene;
use mrarm_core::run;

#[test]
fn a_recording_is_drawn_where_its_chassis_run_was_on_the_road() {
    // the measured-motion preset's recording is of the default robot's chassis response
    let recorded = preset_model("measured-motion", &[]);
    let chassis = preset_model("default", &[]);
    let a = run(recorded.clone(), true, &mut |_| {}).unwrap().samples;
    let b = run(chassis.clone(), true, &mut |_| {}).unwrap().samples;
    let a_x = chassis.chassis.hinge[0];
    assert!(a[0].x_a.abs() < 1e-12, "the card's x_A starts at 0");
    assert!(
        (b[0].x_a - a_x).abs() < 1e-12,
        "a chassis run's hinge starts at a_x"
    );
    let (mut worst, mut drawn_off) = (0.0f64, 0.0f64);
    for (sa, sb) in a.iter().zip(&b).step_by(50) {
        let [ha, ..] = scene::hinges(&recorded, sa, 1.0).unwrap();
        let [hb, ..] = scene::hinges(&chassis, sb, 1.0).unwrap();
        worst = worst.max((ha[0] - hb[0]).abs());
        // the camera follows the drawn robot, shifted once
        let (fa, fb) = (scene::focus(&recorded, sa), scene::focus(&chassis, sb));
        worst = worst.max((fa[0] - fb[0]).abs());
        let opt = scene::ViewOptions {
            magnification: 1.0,
            ghost: false,
            force_scale: 150.0,
            x_range: [fa[0] - 2.0, fa[0] + 2.0],
        };
        let built = scene::build(&recorded, sa, &opt);
        assert_eq!(built.focus, fa, "the scene's focus is the camera's");
        // the scene's shift is exactly a_x; the CSV keeps the card's x_A
        drawn_off = drawn_off.max((ha[0] - sa.x_a - a_x).abs());
    }
    assert!(drawn_off < 1e-12, "drawn A is x_A + a_x: {drawn_off:e}");
    // the recording was taken of the default robot's chassis, whose pitch over the step has
    // since moved a little (drawn A and the focus then move by about a_z times that): within
    // 2 cm, where a recording drawn at its own x_A would be a_x = 0.3 m behind (and one
    // shifted twice 0.3 m ahead)
    assert!(
        worst < 0.02,
        "drawn A differs from the chassis run's by {worst:e} m"
    );
    // a chassis run is drawn where it is
    let [hb, ..] = scene::hinges(&chassis, &b[1000], 1.0).unwrap();
    assert_eq!(hb[0], b[1000].x_a);
}
