//! The analysis views of the real app (egui_kittest, headless wgpu), opened from the top bar: the
//! modes view gives the natural frequencies and damping ratios `mrarm modes --json` prints for the
//! running setup and animates the chosen shape in the scene; the FRF view gives the linear
//! response `mrarm frf` writes and runs stepped sines with progress and a cancel; the damper lab
//! gives the loops of `mrarm damper --currents` and marks the running current's field on the
//! fluid's curve. Each recomputes when a parameter of the running setup changes.

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use mrarm_app::views::analysis::View;
use mrarm_app::MrArmApp;

use crate::harness;
use crate::support;

fn open(h: &mut Harness<'_, MrArmApp>, label: &str, view: View) {
    h.run_steps(2);
    h.get_by_label(label).click();
    h.run_steps(3);
    assert_eq!(
        h.state().analysis.open,
        Some(view),
        "the top bar opens {label}"
    );
    assert!(
        !h.state().shown.metrics,
        "the view takes the metrics panel's room"
    );
}

/// Runs the binary and returns its standard output.
fn cli(args: &[&str]) -> String {
    let out = support::mrarm().args(args).output().expect("runs mrarm");
    assert!(out.status.success(), "mrarm {args:?}: {out:?}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// `(f [Hz], zeta)` of every mode `mrarm modes ARGS --json` prints.
fn cli_modes(args: &[&str]) -> Vec<(f64, f64)> {
    let mut a = vec!["modes"];
    a.extend_from_slice(args);
    a.push("--json");
    let v: serde_json::Value = serde_json::from_str(&cli(&a)).expect("JSON");
    v["modes"]
        .as_array()
        .expect("modes")
        .iter()
        .map(|m| {
            (
                m["frequency_hz"].as_f64().unwrap(),
                m["damping_ratio"].as_f64().unwrap(),
            )
        })
        .collect()
}

fn view_modes(h: &Harness<'_, MrArmApp>) -> Vec<(f64, f64)> {
    h.state()
        .analysis
        .modes
        .result
        .clone()
        .expect("computed")
        .expect("the core's modes")
        .modes
        .iter()
        .map(|m| (m.frequency_hz, m.damping_ratio))
        .collect()
}

fn assert_same_modes(view: &[(f64, f64)], cli: &[(f64, f64)], what: &str) {
    assert_eq!(view.len(), cli.len(), "{what}: mode count");
    for (a, b) in view.iter().zip(cli) {
        assert!(
            (a.0 - b.0).abs() <= 1e-9 * b.0 && (a.1 - b.1).abs() <= 1e-9,
            "{what}: {a:?} against {b:?}"
        );
    }
}

fn save_shot(h: &mut Harness<'_, MrArmApp>, name: &str) {
    if let Ok(dir) = std::env::var("MRARM_KITTEST_SHOTS") {
        let img = h.render().expect("renders");
        let _ = std::fs::create_dir_all(&dir);
        img.save(format!("{dir}/{name}.png"))
            .expect("writes the screenshot");
    }
}

#[test]
fn modes_view_gives_the_cli_modes_animates_them_and_follows_a_change() {
    let mut h = harness::page(&[]);
    open(&mut h, "modes", View::Modes);
    let v = view_modes(&h);
    assert_same_modes(&v, &cli_modes(&["default"]), "default");
    // chassis and arm: the hull's pitch mode with the arm near 2.2 Hz (docs/model.md §13: "near 2.5 Hz"),
    // in Hz, not rad/s
    assert!(v.len() >= 3 && (1.5..3.0).contains(&v[0].0), "{v:?}");
    h.get_by_label_contains("8 modes; dampers as viscous 4759.2 / 4759.2 N s/m");

    // the scene shows the chosen mode moving: C is elsewhere a quarter of a period later
    h.get_by_label("1").click();
    h.run_steps(2);
    let c0 = h.state().scene_layout.hinges.expect("the arm is drawn")[2];
    let mut moved = 0.0f32;
    for _ in 0..12 {
        h.step();
        let c = h.state().scene_layout.hinges.unwrap()[2];
        moved = moved.max((c - c0).length());
    }
    assert!(moved > 3.0, "C moves by {moved} points in the animation");
    save_shot(&mut h, "modes-1280x800");

    // a changed parameter of the running setup: the modes are computed again, as the CLI has them
    let before = h.state().analysis.modes.computations;
    h.state_mut()
        .apply_overrides(&["arm.c1=8000".into()], "test");
    h.run_steps(2);
    assert!(h.state().analysis.modes.computations > before);
    let changed = view_modes(&h);
    assert_same_modes(
        &changed,
        &cli_modes(&["default", "--set", "arm.c1=8000"]),
        "c1 = 8000",
    );
    assert!(
        changed[0].0 > v[0].0 * 1.02,
        "a stiffer shoulder raises the first mode: {changed:?}"
    );

    // the arm on a fixed hull without dampers: the model card's 3.0 and 6.9 Hz, zeta 0.014 and
    // 0.035 (an error of units or of a factor 2 pi would be far off)
    h.state_mut().apply_overrides(
        &["damper1.model=none".into(), "damper2.model=none".into()],
        "test",
    );
    // a frame for the layout of the changed setup before clicking by position
    h.run_steps(2);
    h.get_by_label("arm on a fixed hull").click();
    h.run_steps(2);
    assert!(h.state().analysis.modes.fixed_hull);
    let fixed = view_modes(&h);
    assert_same_modes(
        &fixed,
        &cli_modes(&[
            "default",
            "--fixed-hull",
            "--set",
            "arm.c1=8000",
            "--set",
            "damper1.model=none",
            "--set",
            "damper2.model=none",
        ]),
        "fixed hull, no dampers",
    );
    h.state_mut()
        .apply_overrides(&["arm.c1=4000".into()], "test");
    h.run_steps(2);
    let card = view_modes(&h);
    assert_eq!(card.len(), 2, "{card:?}");
    assert!(
        (card[0].0 - 3.0).abs() < 0.15 && (card[1].0 - 6.9).abs() < 0.3,
        "{card:?}"
    );
    assert!(
        (card[0].1 - 0.014).abs() < 0.004 && (card[1].1 - 0.035).abs() < 0.008,
        "{card:?}"
    );
}

/// `(f, magnitude, phase)` rows of `mrarm frf ARGS` (CSV on stdout).
fn cli_frf(args: &[&str]) -> Vec<[f64; 3]> {
    let mut a = vec!["frf", "default"];
    a.extend_from_slice(args);
    cli(&a)
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

fn assert_same_frf(view: &[mrarm_core::analysis::frf::FrfPoint], cli: &[[f64; 3]], what: &str) {
    assert_eq!(view.len(), cli.len(), "{what}: point count");
    for (p, c) in view.iter().zip(cli) {
        assert!(
            (p.f - c[0]).abs() <= 1e-9 * c[0]
                && (p.magnitude - c[1]).abs() <= 1e-9 * c[1].abs().max(1e-12)
                && (p.phase_deg - c[2]).abs() <= 1e-6,
            "{what}: {p:?} against {c:?}"
        );
    }
}

#[test]
fn frf_view_gives_the_cli_response_and_runs_stepped_sines_with_progress() {
    let mut h = harness::page(&[]);
    open(&mut h, "FRF", View::Frf);
    let frf = |h: &Harness<'_, MrArmApp>| {
        h.state()
            .analysis
            .frf
            .result
            .clone()
            .expect("computed")
            .expect("the core's response")
    };
    let lin = frf(&h);
    assert_same_frf(&lin, &cli_frf(&[]), "z_A to dC_z");
    // z_A to dC_z: the deviation vanishes at low frequency (the arm follows A) and peaks near
    // the arm's modes, in Hz (the 60 points from 0.5 to 30 Hz)
    assert!(
        lin[0].magnitude < 0.1 && (lin[0].f - 0.5).abs() < 1e-12,
        "{:?}",
        lin[0]
    );
    let pk = mrarm_app::views::frf::peak(&lin).unwrap();
    assert!(pk.magnitude > 1.0 && (3.0..8.0).contains(&pk.f), "{pk:?}");
    h.get_by_label(&format!(
        "peak {:.1} dB ({:.3} m/m) at {:.2} Hz",
        mrarm_app::views::frf::db(pk.magnitude),
        pk.magnitude,
        pk.f
    ));
    save_shot(&mut h, "frf-1280x800");

    // another input: the road to the hull's pitch
    h.get_by_label("road").click();
    h.run_steps(2);
    h.state_mut().analysis.frf.output = "theta".into();
    h.run_steps(2);
    assert_same_frf(
        &frf(&h),
        &cli_frf(&["--input", "road", "--output", "theta"]),
        "road to theta",
    );

    // a changed parameter recomputes it
    let before = h.state().analysis.frf.computations;
    h.state_mut()
        .apply_overrides(&["chassis.speed=1.0".into()], "test");
    h.run_steps(2);
    assert!(h.state().analysis.frf.computations > before);
    assert_same_frf(
        &frf(&h),
        &cli_frf(&[
            "--input",
            "road",
            "--output",
            "theta",
            "--set",
            "chassis.speed=1.0",
        ]),
        "road to theta at 1 m/s",
    );

    // stepped sines, one frequency per frame: z_A to dC_z at 3 frequencies from 2 to 6 Hz
    h.get_by_label("z_A").click();
    h.run_steps(1);
    {
        let f = &mut h.state_mut().analysis.frf;
        f.output = "dC_z".into();
        f.fmin = 2.0;
        f.fmax = 6.0;
        f.stepped_points = 3;
    }
    h.run_steps(2);
    h.get_by_label("run stepped sines").click();
    h.step();
    h.step();
    let st = h.state().analysis.frf.stepped.clone().expect("started");
    assert!(
        st.running() && !st.points.is_empty() && st.points.len() < 3,
        "{st:?}"
    );
    h.get_by_label_contains("stepped sines: ");
    for _ in 0..5 {
        h.step();
    }
    let st = h.state().analysis.frf.stepped.clone().unwrap();
    assert!(
        !st.running() && st.points.len() == 3 && st.error.is_none(),
        "{st:?}"
    );
    let cli = cli_frf(&["--nonlinear", "--fmin", "2", "--fmax", "6", "--points", "3"]);
    assert_same_frf(&st.points, &cli, "stepped sines");
    // cancel stops them
    h.get_by_label("run stepped sines").click();
    h.run_steps(2);
    h.get_by_label("cancel").click_accesskit();
    h.run_steps(3);
    let st = h.state().analysis.frf.stepped.clone().unwrap();
    assert!(
        st.cancelled && !st.running() && st.points.len() < 3,
        "{st:?}"
    );
    h.get_by_label_contains("frequencies, cancelled");
}

/// Peak |F| per current of `mrarm damper --scenario default --damper N --currents ...`'s CSV,
/// and the number of points per current.
fn cli_loops(damper: &str, currents: &str) -> Vec<(f64, f64, usize)> {
    let dir = std::env::temp_dir().join(format!("mrarm-lab-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("loops-{damper}.csv"));
    cli(&[
        "damper",
        "--scenario",
        "default",
        "--damper",
        damper,
        "--currents",
        currents,
        "--out",
        path.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut out: Vec<(f64, f64, usize)> = vec![];
    for l in text.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        match out.last_mut() {
            Some(last) if last.0 == v[0] => {
                last.1 = last.1.max(v[4].abs());
                last.2 += 1;
            }
            _ => out.push((v[0], v[4].abs(), 1)),
        }
    }
    out
}

fn view_loops(h: &Harness<'_, MrArmApp>) -> Vec<(f64, f64, usize)> {
    h.state()
        .analysis
        .lab
        .result
        .clone()
        .expect("computed")
        .expect("the rig's loops")
        .loops
        .iter()
        .map(|l| (l.current, l.peak(), l.points.len()))
        .collect()
}

fn assert_same_loops(view: &[(f64, f64, usize)], cli: &[(f64, f64, usize)], what: &str) {
    assert_eq!(view.len(), cli.len(), "{what}");
    for (a, b) in view.iter().zip(cli) {
        // the CSV holds the forces to 17 significant digits
        assert!(
            a.0 == b.0 && (a.1 - b.1).abs() <= 1e-12 * b.1 && a.2 == b.2,
            "{what}: {a:?} against {b:?}"
        );
    }
}

#[test]
fn damper_lab_gives_the_cli_loops_and_marks_the_running_field() {
    let mut h = harness::page(&[]);
    // let the field settle to the running current (10 ms lag)
    h.run_steps(10);
    open(&mut h, "damper lab", View::DamperLab);
    let v = view_loops(&h);
    assert_same_loops(&v, &cli_loops("1", "0,1,2"), "damper 1 at 0, 1, 2 A");
    assert!(v.iter().all(|l| l.2 == 1201), "{v:?}");
    // the default damper: about 8.5 N s/m off (8 N at its 0.24 m/s peak speed with 5 N seal
    // friction) and up to 115-130 N of yield force at 2 A (docs/model.md §13)
    assert!(v[0].1 < 20.0 && (110.0..140.0).contains(&v[2].1), "{v:?}");
    // the field of the running current (1 A) on Carlson's curve: H = N I / (2 h) = 75 kA/m,
    // tau_y = 271700 phi^1.5239 tanh(6.33e-6 H), phi = 0.32
    let [i, field, tau] = h.state().analysis.lab.marked.expect("marked");
    let expect_tau = 271_700.0 * 0.32f64.powf(1.5239) * (6.33e-6 * 75e3f64).tanh();
    assert!((i - 1.0).abs() < 1e-3, "running current {i}");
    assert!(
        (field - 150.0 * i / 2e-3).abs() < 1e-6 && (tau - expect_tau).abs() < 1e-6 * expect_tau,
        "{field} A/m, {tau} Pa against {expect_tau} Pa"
    );
    h.get_by_label_contains("H = 75.0 kA/m");
    save_shot(&mut h, "damper-lab-1280x800");

    // the other damper, other currents
    h.get_by_label("2 (at B)").click();
    h.state_mut().analysis.lab.currents_text = "0.5, 2".into();
    h.run_steps(2);
    assert_same_loops(&view_loops(&h), &cli_loops("2", "0.5,2"), "damper 2");
    // a changed parameter of the running setup recomputes the loops: a longer pole, more force
    let before = h.state().analysis.lab.computations;
    let peak = view_loops(&h)[1].1;
    h.state_mut()
        .apply_overrides(&["damper2.pole_length=0.012".into()], "test");
    h.run_steps(2);
    assert!(h.state().analysis.lab.computations > before);
    let longer = view_loops(&h);
    assert!(longer[1].1 > 1.5 * peak, "{peak} N -> {longer:?}");
    // a bad current is refused in words, not a panic
    h.state_mut().analysis.lab.currents_text = "0, x".into();
    h.run_steps(2);
    h.get_by_label_contains("`x` is not a number");
}

#[test]
fn the_modes_and_frf_views_follow_the_two_mass_oscillator() {
    let mut h = harness::page(&[]);
    let s = support::preset_scenario("quarter-car", &[]);
    assert!(h.state_mut().live.load(s, vec![]));
    open(&mut h, "modes", View::Modes);
    assert!(
        h.query_by_label("arm on a fixed hull").is_none(),
        "no arm to hold still"
    );
    assert_same_modes(&view_modes(&h), &cli_modes(&["quarter-car"]), "quarter car");
    h.get_by_label("FRF").click();
    h.run_steps(3);
    let f = &h.state().analysis.frf;
    assert_eq!((f.input.name(), f.output.as_str()), ("road", "z_s"));
    let lin = f.result.clone().unwrap().unwrap();
    let csv = cli(&["frf", "quarter-car", "--input", "road", "--output", "z_s"]);
    let rows: Vec<[f64; 3]> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    assert_same_frf(&lin, &rows, "quarter car, road to z_s");
}
