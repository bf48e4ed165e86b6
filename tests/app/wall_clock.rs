//! The live run keeps to the wall clock at low frame rates (issue 9, item 9): through frames of up
//! to 0.25 s (4 frames per second) each frame advances its interval times the speed, stepping in
//! chunks within a CPU budget; below that frame rate, or when the computation overruns its share
//! of the frame, the run falls behind and says so, and why.

use mrarm_app::live::pace::{Limit, CPU_SHARE, MAX_FRAME_DT};
use mrarm_app::live::runner::LiveSim;

use crate::harness;

/// A clock that costs nothing: the computation takes no wall-clock time.
fn free_clock() -> impl FnMut() -> f64 {
    || 0.0
}

/// A clock that advances `cost` seconds at every look: the computation of a chunk costs `cost`.
fn costly_clock(cost: f64) -> impl FnMut() -> f64 {
    let mut t = 0.0;
    move || {
        t += cost;
        t
    }
}

fn live() -> LiveSim {
    let mut live = LiveSim::default_preset();
    live.loop_drive = true;
    live
}

/// Runs `frames` frames of `dt` seconds and returns the simulated time advanced.
fn run(live: &mut LiveSim, frames: usize, dt: f64, clock: &mut dyn FnMut() -> f64) -> f64 {
    let mut total = 0.0;
    for _ in 0..frames {
        live.frame(dt, clock);
        total += live.last_advance;
    }
    total
}

#[test]
fn down_to_four_frames_per_second_the_run_keeps_to_the_wall_clock() {
    for fps in [60.0, 20.0, 6.0, 4.0] {
        let mut live = live();
        let dt = 1.0 / fps;
        let frames = (3.0 * fps) as usize; // three seconds of wall-clock time
        let advanced = run(&mut live, frames, dt, &mut free_clock());
        let wall = frames as f64 * dt;
        assert!(
            (advanced - wall).abs() < 1e-6,
            "{fps} fps: {advanced} s simulated in {wall} s of wall-clock time"
        );
        assert!(
            live.pace.behind().is_none(),
            "{fps} fps: {:?}",
            live.pace.behind()
        );
        assert!((live.pace.ratio() - 1.0).abs() < 1e-9);
    }
}

#[test]
fn the_speed_scales_the_simulated_time_at_a_low_frame_rate() {
    let mut live = live();
    live.speed = 2.0;
    // 5 frames per second for 2 s: 4 s simulated, across no end of the 8 s run
    let advanced = run(&mut live, 10, 0.2, &mut free_clock());
    assert!((advanced - 4.0).abs() < 1e-6, "{advanced}");
    assert!((live.sim.time() - 4.0).abs() < 1e-6);
    assert!(live.pace.behind().is_none());
}

#[test]
fn below_four_frames_per_second_the_run_falls_behind_and_names_the_frame_rate() {
    let mut live = live();
    // 2 frames per second: each frame may advance at most 0.25 s of its 0.5 s
    let advanced = run(&mut live, 8, 0.5, &mut free_clock());
    assert!((advanced - 8.0 * MAX_FRAME_DT).abs() < 1e-6, "{advanced}");
    assert_eq!(live.pace.limit, Limit::FrameRate);
    let ratio = live.pace.ratio();
    assert!((ratio - 0.5).abs() < 1e-6, "ratio {ratio}");
    let note = live.pace.behind().expect("a note while behind");
    assert!(note.contains("0.50×"), "{note}");
    assert!(note.contains("frames per second"), "{note}");
}

#[test]
fn one_long_pause_at_a_good_frame_rate_is_named_as_a_pause() {
    let mut live = live();
    // 5 frames per second, one frame 0.6 s after the last (a hidden page, a pause of the
    // browser), then 5 frames per second again for 0.8 s
    run(&mut live, 10, 0.2, &mut free_clock());
    run(&mut live, 1, 0.6, &mut free_clock());
    run(&mut live, 4, 0.2, &mut free_clock());
    assert_eq!(live.pace.limit, Limit::FrameRate);
    assert!(live.pace.fps() >= 1.0 / MAX_FRAME_DT, "{}", live.pace.fps());
    let note = live.pace.behind().expect("a note while behind");
    assert!(note.contains("a pause of 0.60 s"), "{note}");
    assert!(!note.contains("frames per second"), "{note}");
    // and two seconds later it has caught up with the wall clock again
    run(&mut live, 10, 0.2, &mut free_clock());
    assert!(live.pace.behind().is_none(), "{:?}", live.pace.behind());
}

#[test]
fn a_computation_that_overruns_its_share_of_the_frame_stops_and_says_so() {
    let mut live = live();
    // every chunk costs 50 ms of wall-clock time: at 4 frames per second the budget is
    // CPU_SHARE * 0.25 s = 0.15 s, so a frame stops after a few chunks instead of freezing the UI
    let cost = 0.05;
    let budget = CPU_SHARE * 0.25;
    live.frame(0.25, &mut costly_clock(cost));
    let chunks = (budget / cost).ceil() as usize + 1;
    let most = chunks as f64 * mrarm_app::live::runner::CHUNK;
    assert!(
        live.last_advance > 0.0 && live.last_advance <= most + 1e-9,
        "advanced {} s, at most {most} s expected",
        live.last_advance
    );
    for _ in 0..10 {
        live.frame(0.25, &mut costly_clock(cost));
    }
    assert_eq!(live.pace.limit, Limit::Cpu);
    let note = live.pace.behind().expect("a note while behind");
    assert!(note.contains("of each frame"), "{note}");
}

#[test]
fn a_paused_or_ended_run_wants_nothing_and_is_not_behind() {
    let mut live = live();
    live.paused = true;
    assert_eq!(run(&mut live, 5, 0.5, &mut free_clock()), 0.0);
    assert!(live.pace.behind().is_none());
    // the last frames of a run without looping stop at its end without counting as behind
    let mut live = self::live();
    live.loop_drive = false;
    let duration = live.scenario.sim.duration;
    let advanced = run(&mut live, 100, 0.2, &mut free_clock());
    assert!((advanced - duration).abs() < 1e-6, "{advanced}");
    assert!(live.at_end());
    assert!(live.pace.behind().is_none(), "{:?}", live.pace.behind());
}

#[test]
fn a_looping_run_wraps_within_one_frame_and_keeps_the_pace() {
    let mut live = live();
    let duration = live.scenario.sim.duration;
    // 4 frames per second across the end of the run: the frame that reaches it goes on from 0
    let frames = (duration / 0.25) as usize + 3;
    let advanced = run(&mut live, frames, 0.25, &mut free_clock());
    assert!((advanced - frames as f64 * 0.25).abs() < 1e-6, "{advanced}");
    assert!(
        (live.sim.time() - 0.75).abs() < 1e-6,
        "t = {}",
        live.sim.time()
    );
    assert!(live.pace.behind().is_none());
}

#[test]
fn the_app_at_five_frames_per_second_runs_at_real_time() {
    // the whole app, frames 0.2 s apart: the simulated time follows the wall clock (before, the
    // frame interval was cut to 0.1 s and the run went at half speed)
    let mut h = harness::build(
        egui_kittest::Harness::builder()
            .with_size(eframe::egui::vec2(1280.0, 800.0))
            .with_step_dt(0.2),
        &[],
    );
    h.run_steps(15);
    // the harness's clock (egui may run more than one pass per step)
    let wall = h.ctx.input(|i| i.time);
    let t = h.state().live.sim.time();
    assert!(wall >= 3.0 - 1e-9, "{wall}");
    assert!(
        (t - wall).abs() <= 0.2 + 1e-9,
        "{t} s simulated in {wall} s of wall-clock time"
    );
    assert!(h.state().live.pace.behind().is_none());
}
