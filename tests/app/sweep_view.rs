//! The sweep view of the real app (egui_kittest, headless wgpu) on the desktop: it opens from the
//! top bar, runs a grid on threads without blocking the frames, and its values are the core's
//! for the same grid (the very numbers `mrarm sweep` prints); cancel stops a big sweep early and
//! no thread goes on after it; clicking a heatmap cell loads that point as the setup; the CSV
//! export writes the command line's columns.

use eframe::egui;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use mrarm_app::MrArmApp;
use mrarm_core::analysis::sweep::{grid, point_metrics, point_overrides, run_points, Axis};
use mrarm_core::presets;
use std::time::{Duration, Instant};

use crate::harness;
use crate::support;

fn open_sweep(h: &mut Harness<'_, MrArmApp>, axes: &str) {
    h.run_steps(2);
    h.get_by_label("sweep").click();
    h.run_steps(2);
    assert!(h.state().sweep.open, "the top bar opens the sweep view");
    h.state_mut().sweep.set_hook("sweep.axes", axes);
    h.state_mut().sweep.set_hook("sweep.metric", "rms_dC");
    h.run_steps(2);
    assert_eq!(h.state().sweep.error, None);
}

/// Steps frames until the sweep has ended (at most `limit`); returns the frames it took.
fn run_to_end(h: &mut Harness<'_, MrArmApp>, limit: Duration) -> usize {
    let t0 = Instant::now();
    let mut frames = 0;
    while h.state().sweep.running() {
        assert!(t0.elapsed() < limit, "the sweep ends within {limit:?}");
        h.run_steps(1);
        frames += 1;
        std::thread::sleep(Duration::from_millis(5));
    }
    h.run_steps(2);
    frames
}

fn click_at(h: &mut Harness<'_, MrArmApp>, pos: egui::Pos2) {
    h.input_mut().events.push(egui::Event::PointerMoved(pos));
    h.run_steps(1);
    for pressed in [true, false] {
        h.input_mut().events.push(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::default(),
        });
        h.run_steps(1);
    }
    h.run_steps(2);
}

const AXES: &str = "terrain.height=0.02:0.06:3,control.current1=0:2:3";

#[test]
fn a_sweep_on_threads_gives_the_cores_values_and_a_click_loads_a_cell() {
    let mut h = harness::page(&[]);
    open_sweep(&mut h, AXES);
    h.get_by_label("run sweep (9 runs)").click();
    h.run_steps(1);
    assert!(
        h.state().sweep.running(),
        "the sweep runs behind the frames"
    );
    let frames = run_to_end(&mut h, Duration::from_secs(120));
    assert!(frames >= 1, "the frames went on while it ran");
    let view = &h.state().sweep;
    let t = view.table.as_ref().expect("a result");
    assert!(view.workers >= 1 && !view.cancelled);
    assert_eq!((t.done(), t.failed(), t.len()), (9, 0, 9));
    // the core's grid, point by point, and its parallel sweep (what `mrarm sweep` runs)
    let axes: Vec<Axis> = AXES.split(',').map(|a| Axis::parse(a).unwrap()).collect();
    let base = support::preset_scenario("default", &[]);
    let overrides: Vec<Vec<String>> = grid(&axes).iter().map(|p| point_overrides(p)).collect();
    let metrics = vec!["rms_dC".to_string()];
    let parallel = run_points(&base, &overrides, &metrics, &presets::read_data, &|| {});
    for (i, o) in overrides.iter().enumerate() {
        let single = point_metrics(&base, o, &metrics, &presets::read_data).unwrap()[0];
        let swept = parallel[i].as_ref().unwrap()[0];
        assert_eq!(t.overrides(i), *o);
        assert_eq!(t.value(i, 0), Some(single), "point {o:?}");
        assert_eq!(single, swept, "point {o:?}");
    }
    // the metric changes over the grid: more current, less deviation at the highest bump
    assert!(t.value(8, 0).unwrap() < t.value(6, 0).unwrap());
    let (lo, hi) = t.range(0).unwrap();
    assert!(lo < hi && lo > 0.0);

    // a click on the cell of the highest bump (x: last column) at 0 A (y: bottom row)
    let cells = view.cells.expect("the heatmap was drawn");
    let pos = egui::pos2(
        cells.min.x + cells.width() * (2.5 / 3.0),
        cells.min.y + cells.height() * (2.5 / 3.0),
    );
    assert_eq!(h.state().live.scenario.terrain.height, 0.06);
    h.state_mut()
        .apply_overrides(&["terrain.height=0.04".to_string()], "test");
    h.run_steps(1);
    assert_eq!(h.state().live.scenario.terrain.height, 0.04);
    click_at(&mut h, pos);
    let app = h.state();
    assert_eq!(
        app.sweep.loaded.as_deref(),
        Some(
            &[
                "terrain.height=0.06".to_string(),
                "control.current1=0.0".to_string()
            ][..]
        ),
        "the clicked cell is the point loaded"
    );
    assert_eq!(app.live.scenario.terrain.height, 0.06);
    assert_eq!(app.live.scenario.control.current1, 0.0);
    assert!(app.live.messages.list.is_empty(), "loaded without an error");

    // the CSV export writes the command line's columns, one row per point
    let path = std::env::temp_dir().join(format!("mrarm-sweep-{}.csv", std::process::id()));
    h.state_mut().sweep.save_path = path.display().to_string();
    h.get_by_label("export CSV").click();
    h.run_steps(2);
    let csv = std::fs::read_to_string(&path).expect("the CSV was written");
    let _ = std::fs::remove_file(&path);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "terrain.height,control.current1,rms_dC,error");
    assert_eq!(lines.len(), 10);
    assert_eq!(
        lines[1],
        format!(
            "0.02,0,{},",
            h.state().sweep.table.as_ref().unwrap().value(0, 0).unwrap()
        )
    );
}

#[test]
fn cancel_stops_a_big_sweep_early_and_no_point_arrives_after_it() {
    let mut h = harness::page(&[]);
    open_sweep(
        &mut h,
        "terrain.height=0.02:0.06:40,control.current1=0:2:40",
    );
    h.get_by_label("run sweep (1600 runs)").click();
    h.run_steps(3);
    assert!(h.state().sweep.running());
    h.get_by_label("cancel").click();
    h.run_steps(2);
    let view = &h.state().sweep;
    assert!(!view.running() && view.cancelled);
    let done = view.table.as_ref().unwrap().done();
    assert!(done < 1600, "cancelled early: {done} of 1600 ran");
    std::thread::sleep(Duration::from_millis(300));
    h.run_steps(3);
    assert_eq!(
        h.state().sweep.table.as_ref().unwrap().done(),
        done,
        "no result arrives after cancel"
    );
    // the run button is back and starts a new sweep
    assert!(h.query_by_label("run sweep (1600 runs)").is_some());
}

#[test]
fn a_bad_range_is_refused_with_the_key_and_its_range() {
    let mut h = harness::page(&[]);
    open_sweep(&mut h, "terrain.height=-0.02:0.06:3");
    h.get_by_label("run sweep (3 runs)").click();
    h.run_steps(2);
    let view = &h.state().sweep;
    let e = view.error.clone().expect("refused");
    assert!(
        e.contains("terrain.height") && e.contains("-0.02") && !view.running(),
        "{e}"
    );
}

#[test]
fn a_malformed_axis_is_named_in_the_page_s_words() {
    let mut h = harness::page(&[]);
    open_sweep(&mut h, "terrain.height=0.02:0.06:3");
    h.state_mut()
        .sweep
        .set_hook("sweep.axes", "terrain.height=0:0.1:0");
    h.run_steps(2);
    let e = h.state().sweep.error.clone().expect("refused");
    assert!(
        e.starts_with("sweep axis `terrain.height=0:0.1:0`: N must be") && !e.contains("--param"),
        "{e}"
    );
}
