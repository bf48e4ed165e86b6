//! Compare (issue 9, item 1) in the real app (egui_kittest, headless wgpu): pinning runs the
//! setup once, complete, and names the reference by what differs from its preset; the table's
//! figures are the core's complete runs of the reference and of the current setup and their
//! difference in %; at most three are pinned; "back to it" restores a setup; the ghost arm is the
//! reference's pose at the live run's simulated time; the plot overlay keeps each column's
//! extremes within a bounded number of points.

use egui_kittest::kittest::Queryable;
use mrarm_app::live::compare::{percent, MAX_REFERENCES};
use mrarm_app::live::scene::{self, Prim};
use mrarm_core::{run, Scenario};

use crate::harness;
use crate::support;

fn complete_run_of(s: &Scenario) -> mrarm_core::run::metrics::Summary {
    run(support::model_of(s), false, &mut |_| {})
        .unwrap()
        .summary
}

#[test]
fn a_pinned_setup_is_its_complete_run_named_by_what_differs() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    h.get_by_label("Pin this setup").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.compare.references.len(), 1);
    let r = &app.compare.references[0];
    assert_eq!(r.name, "default preset");
    // every output sample of 0 .. duration, and the very summary of an independent run
    let s = &app.live.scenario;
    let n = (s.sim.duration * s.sim.output_rate).round() as usize + 1;
    assert_eq!(r.samples.len(), n);
    assert_eq!(r.samples[0].t, 0.0);
    assert!((r.samples[n - 1].t - s.sim.duration).abs() < 1e-9);
    let expected = complete_run_of(s);
    assert_eq!(r.summary.rms_d_c, expected.rms_d_c);
    assert_eq!(r.summary.peak_d_c, expected.peak_d_c);
    let rms_on = r.summary.rms_d_c;

    // a second reference with the dampers off, named by the keys that differ
    h.state_mut().apply_overrides(
        &["control.current1=0".into(), "control.current2=0".into()],
        "test",
    );
    h.run_steps(1);
    assert!(h.state_mut().pin_reference());
    h.run_steps(3);
    let app = h.state();
    let r2 = &app.compare.references[1];
    assert!(
        r2.name.contains("control.current1 = 0") && r2.name.contains("control.current2 = 0"),
        "{}",
        r2.name
    );
    // the dampers off let C deviate more: the references differ in the right direction
    assert!(r2.summary.rms_d_c > rms_on * 1.05);
    assert!(
        h.get_all_by_label("ref 2").count() >= 2,
        "ref 2 in the list and the table"
    );
    h.get_by_label_contains("control.current1 = 0");
}

#[test]
fn the_table_compares_the_current_setup_with_each_reference_in_percent() {
    let mut h = harness::large(&[]);
    h.run_steps(1);
    assert!(h.state_mut().pin_reference());
    h.state_mut()
        .apply_overrides(&["arm.c1=20000".into()], "test");
    // the changed setup runs for the table within a few frames (at most every 0.3 s)
    h.run_steps(4);
    let app = h.state();
    let now = complete_run_of(&app.live.scenario);
    let reference = &app.compare.references[0].summary;
    let expected = format!(
        "{} ({})",
        mrarm_core::analysis::design::report::short(reference.rms_d_c * 1e3),
        percent(now.rms_d_c * 1e3, reference.rms_d_c * 1e3)
    );
    h.get_by_label(&expected);
    // and the current column holds the changed setup's own complete run
    let value = mrarm_core::analysis::design::report::short(now.rms_d_c * 1e3);
    h.get_by_label(&value);
    assert_eq!(percent(110.0, 100.0), "+10.0 %");
    assert_eq!(percent(90.0, 100.0), "-10.0 %");
    assert_eq!(percent(1.0, 0.0), "-");
}

#[test]
fn at_most_three_are_pinned_and_back_to_it_restores_a_setup() {
    let mut h = harness::large(&[]);
    h.run_steps(1);
    for height in ["0.02", "0.04", "0.06"] {
        h.state_mut()
            .apply_overrides(&[format!("terrain.height={height}")], "test");
        assert!(h.state_mut().pin_reference());
    }
    assert!(!h.state_mut().pin_reference(), "a fourth is refused");
    assert_eq!(h.state().compare.references.len(), MAX_REFERENCES);
    h.run_steps(2);
    h.get_by_label_contains("at most 3 references");
    // unpin the last: two are left
    h.get_all_by_label("unpin").last().unwrap().click();
    h.run_steps(2);
    assert_eq!(h.state().compare.references.len(), 2);
    assert!((h.state().compare.references[1].scenario.terrain.height - 0.04).abs() < 1e-12);
    // back to the first: its setup runs again, from t = 0
    h.get_all_by_label("back to it").next().unwrap().click();
    h.run_steps(1);
    let app = h.state();
    assert_eq!(app.live.scenario, app.compare.references[0].scenario);
    assert!((app.live.scenario.terrain.height - 0.02).abs() < 1e-12);
    assert!(app.live.sim.time() <= 0.25 + 1e-9);
}

#[test]
fn the_ghost_is_the_reference_arm_at_the_live_time() {
    let mut h = harness::large(&[]);
    h.state_mut().apply_overrides(
        &["control.current1=0".into(), "control.current2=0".into()],
        "test",
    );
    assert!(h.state_mut().pin_reference());
    let app = h.state();
    let r = &app.compare.references[0];
    // on the bump, where the arm deviates
    let t = 2.9;
    let s = r.at(t).unwrap();
    assert!(s.t <= t && t - s.t < 1.0 / app.live.scenario.sim.output_rate + 1e-12);
    let k = 5.0;
    let [a, b, c] = scene::hinges(&r.model, s, k).unwrap();
    let prims = scene::reference_arm(&r.model, s, k, [1.0, 1.0, 1.0, 0.6]);
    let segments: Vec<([f32; 2], [f32; 2])> = prims
        .iter()
        .filter_map(|p| match p {
            Prim::Segment { a, b, .. } => Some((*a, *b)),
            _ => None,
        })
        .collect();
    let near = |p: [f32; 2], q: [f64; 2]| ((p[0] as f64 - q[0]).hypot(p[1] as f64 - q[1])) < 1e-5;
    assert_eq!(segments.len(), 2);
    assert!(near(segments[0].0, a) && near(segments[0].1, b) && near(segments[1].1, c));
    // the ghost moves with the reference's own deviations: not the nominal arm
    let [_, _, c0] = scene::hinges(&r.model, s, 0.0).unwrap();
    assert!((c[0] - c0[0]).hypot(c[1] - c0[1]) > 1e-3);
}

#[test]
fn the_running_setups_own_reference_draws_no_ghost_over_the_live_arm() {
    let mut h = harness::large(&[]);
    assert!(h.state_mut().pin_reference());
    let t = 2.9;
    // R1 is the running setup: its arm is the live arm
    assert!(h.state().compare.ghosts(&h.state().live, t, 5.0).is_empty());
    h.state_mut().apply_overrides(
        &["control.current1=0".into(), "control.current2=0".into()],
        "test",
    );
    assert!(h.state_mut().pin_reference());
    // now R2 runs: only R1's ghost is drawn, in R1's colour, where R1's arm is at t
    let app = h.state();
    let ghosts = app.compare.ghosts(&app.live, t, 5.0);
    let r1 = &app.compare.references[0];
    let want = scene::reference_arm(&r1.model, r1.at(t).unwrap(), 5.0, [0.0; 4]);
    assert_eq!(ghosts.len(), want.len());
    for (g, w) in ghosts.iter().zip(&want) {
        match (g, w) {
            (Prim::Segment { a, b, color, .. }, Prim::Segment { a: wa, b: wb, .. }) => {
                assert!(a == wa && b == wb);
                let c = mrarm_app::widgets::palette::REFERENCES[0].to_array();
                for k in 0..3 {
                    assert!((color[k] - c[k] as f32 / 255.0).abs() < 1e-6, "{color:?}");
                }
            }
            (Prim::Circle { c, .. }, Prim::Circle { c: wc, .. }) => assert_eq!(c, wc),
            _ => panic!("not R1's arm: {g:?}"),
        }
    }
}

#[test]
fn the_overlay_keeps_each_columns_extremes_in_bounded_points() {
    let mut h = harness::large(&[]);
    assert!(h.state_mut().pin_reference());
    let r = &h.state().compare.references[0];
    let f: fn(&mrarm_core::plant::Sample) -> f64 = |s| s.d_c_abs() * 1e3;
    let mut pts = Vec::new();
    for columns in [50, 300, 5000] {
        r.points(f, (0.0, 8.0), columns, &mut pts);
        assert!(
            pts.len() <= 2 * columns + 2,
            "{} points for {columns} columns",
            pts.len()
        );
        let peak = r.samples.iter().map(f).fold(0.0, f64::max);
        let shown = pts.iter().map(|p| p[1]).fold(0.0, f64::max);
        assert_eq!(
            shown, peak,
            "the peak survives decimation to {columns} columns"
        );
        assert!(pts.windows(2).all(|w| w[0][0] <= w[1][0]), "in time order");
    }
    r.points(f, (2.0, 3.0), 5000, &mut pts);
    assert!(pts.iter().all(|p| (2.0..=3.0).contains(&p[0])));
}
