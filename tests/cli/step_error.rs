//! What limits the step (docs/accuracy.md): each setup at fixed steps of 1, 2 and 4 ms against
//! the same setup at 2.5e-5 s, as `mrarm report step` prints it. The claims the docs make of the
//! table are checked here, so that a change of the integrator or the dampers that moves them
//! fails rather than leaves the docs' reasoning behind.

use mrarm_cli::commands::report_step::{step_errors, StepErrors, STEPS};

fn row<'a>(rows: &'a [StepErrors], start: &str) -> &'a StepErrors {
    rows.iter()
        .find(|r| r.label.starts_with(start))
        .unwrap_or_else(|| panic!("no row {start}"))
}

#[test]
fn the_step_is_limited_by_the_dampers_kinks_and_the_held_arms_preyield_modes() {
    assert_eq!(STEPS, [1e-3, 2e-3, 4e-3]);
    let rows = step_errors().expect("the setups run");

    // smooth setups: 4 ms is as good as 1 ms
    for name in ["no dampers", "viscous dampers"] {
        let r = row(&rows, name);
        for e in r.peak.iter().chain(&r.rms) {
            assert!(e.abs() < 1e-4, "{name}: {r:?}");
        }
    }

    // the default preset meets the 0.1 % bound at its 2 ms step, not at 4 ms
    let d = row(&rows, "default");
    assert!(d.peak[1].abs() < 1e-3, "{d:?}");
    assert!(d.peak[2].abs() > 1e-3, "{d:?}");
    // the error falls about fourfold per halving of the step, as across kinks (second order);
    // RK4 on a smooth right-hand side would give sixteenfold
    for j in 0..2 {
        let ratio = d.rms[j + 1] / d.rms[j];
        assert!((2.0..8.0).contains(&ratio), "rms ratio {ratio}: {d:?}");
    }

    // the shoulder damper carries the 4 ms error, the elbow's pre-yield spring at
    // omega dt = 1.54 barely shows
    let shoulder = row(&rows, "shoulder damper only");
    let elbow = row(&rows, "elbow damper only");
    assert!(shoulder.peak[2].abs() > 1e-3, "{shoulder:?}");
    assert!(elbow.peak[2].abs() < 2e-4, "{elbow:?}");

    // the held arm's response is its pre-yield modes, which RK4 damps at long steps
    let rough = row(&rows, "rough road");
    assert!(
        rough.rms[0].abs() < 1e-3 && rough.peak[0].abs() < 1e-3,
        "{rough:?}"
    );
    assert!(rough.rms[1].abs() > 3e-3, "{rough:?}");
    assert!(rough.rms[2].abs() > 1e-2, "{rough:?}");
}
