//! Wheel-envelope geometry (docs/model.md §2).

use mrarm_core::road::Road;
use mrarm_core::scenario::{ProfileKind, Terrain};

fn step(h: f64, len: f64, x0: f64) -> Road {
    let t = Terrain {
        profile: ProfileKind::Step,
        height: h,
        length: len,
        start: x0,
        ..Terrain::default()
    };
    Road::build(
        &t,
        (0.07, "chassis.wheel_radius"),
        -1.0,
        10.0,
        &|_| unreachable!(),
    )
    .unwrap()
}

/// The definition, by brute force over 20001 contact points plus the two corners of the step
/// at `x0`, `x1` (where the maximum sits while the wheel climbs or descends).
fn brute_envelope(road: &Road, x: f64, r: f64, corners: [f64; 2]) -> f64 {
    (0..=20000)
        .map(|k| -r + 2.0 * r * k as f64 / 20000.0)
        .chain(corners.iter().map(|c| c - x).filter(|u| u.abs() <= r))
        .map(|u| road.ground(x + u) + (r * r - u * u).max(0.0).sqrt() - r)
        .fold(f64::MIN, f64::max)
}

#[test]
fn step_envelope_starts_where_the_wheel_first_touches_the_edge() {
    let (h, r, x0) = (0.06, 0.07, 2.0);
    let road = step(h, 0.25, x0);
    // the wheel touches the corner when its centre is sqrt(2 r h - h^2) before the edge
    let reach = (2.0 * r * h - h * h).sqrt();
    assert!((reach - 0.069282).abs() < 1e-6);
    assert_eq!(road.envelope(x0 - reach - 1e-6, r).0, 0.0);
    assert!(road.envelope(x0 - reach + 1e-3, r).0 > 0.0);
    // on the plateau the centre is h up, level
    assert_eq!(road.envelope(x0 + 0.1, r), (h, 0.0));
    // at the edge itself the centre has climbed the full height
    assert!((road.envelope(x0, r).0 - h).abs() < 1e-12);
    // climbing and descending are mirror images
    let up = road.envelope(x0 - 0.03, r);
    let down = road.envelope(x0 + 0.25 + 0.03, r);
    assert!((up.0 - down.0).abs() < 1e-12 && (up.1 + down.1).abs() < 1e-12);
    assert!(up.1 > 0.0, "climbing slope is positive");
}

#[test]
fn step_envelope_matches_its_definition_and_its_slope() {
    let road = step(0.06, 0.25, 2.0);
    let r = 0.07;
    for k in 0..400 {
        let x = 1.85 + k as f64 * 0.0015;
        let (z, slope) = road.envelope(x, r);
        let brute = brute_envelope(&road, x, r, [2.0, 2.25]);
        assert!((z - brute).abs() < 2e-6, "x = {x}: {z} vs {brute}");
        let e = 1e-7;
        let fd = (road.envelope(x + e, r).0 - road.envelope(x - e, r).0) / (2.0 * e);
        if (x - (2.0 - 0.069282)).abs() > 1e-5 && (x - (2.25 + 0.069282)).abs() > 1e-5 {
            assert!(
                (slope - fd).abs() < 1e-4 * (1.0 + fd.abs()),
                "x = {x}: slope {slope} vs {fd}"
            );
        }
    }
}

#[test]
fn a_bump_narrower_than_the_wheel_lifts_it_fully() {
    // a bump narrower than the wheel still lifts the centre to the full height over its top
    let road = step(0.03, 0.01, 1.0);
    let (z, _) = road.envelope(1.005, 0.07);
    assert!((z - 0.03).abs() < 1e-12);
}

#[test]
fn tabulated_profile_reproduces_the_closed_form_step() {
    let mut text = String::from("x,z\n");
    for &(x, z) in &[
        (-1.0, 0.0),
        (1.999999, 0.0),
        (2.0, 0.06),
        (2.25, 0.06),
        (2.250001, 0.0),
        (10.0, 0.0),
    ] {
        text.push_str(&format!("{x},{z}\n"));
    }
    let t = Terrain {
        profile: ProfileKind::File,
        path: "step.csv".into(),
        ..Terrain::default()
    };
    let grid = Road::build(&t, (0.07, "chassis.wheel_radius"), -0.5, 5.0, &|_| {
        Ok(text.clone())
    })
    .unwrap();
    let exact = step(0.06, 0.25, 2.0);
    for k in 0..300 {
        let x = 1.85 + k as f64 * 0.002;
        let (a, b) = (grid.envelope(x, 0.07).0, exact.envelope(x, 0.07).0);
        // the table has 1 mm nodes; the steepest part of the arc rises about 7 mm per mm
        assert!(
            (a - b).abs() < 8e-3,
            "x = {x}: table {a} vs closed form {b}"
        );
    }
}

#[test]
fn iso8608_roads_are_reproducible_and_scale_with_class() {
    let build = |class: &str, seed: u64| {
        let t = Terrain {
            profile: ProfileKind::Iso8608,
            class: class.into(),
            seed,
            start: 0.0,
            ..Terrain::default()
        };
        Road::build(
            &t,
            (0.07, "chassis.wheel_radius"),
            0.0,
            200.0,
            &|_| unreachable!(),
        )
        .unwrap()
    };
    let rms = |r: &Road| {
        ((0..190_000)
            .map(|i| r.ground(5.0 + i as f64 * 1e-3).powi(2))
            .sum::<f64>()
            / 190_000.0)
            .sqrt()
    };
    let (c1, c1b, c2, d1) = (build("C", 1), build("C", 1), build("C", 2), build("D", 1));
    assert_eq!(c1, c1b, "same seed, same road");
    assert_ne!(c1, c2, "another seed, another road");
    // one class up quadruples the PSD: twice the RMS height
    let ratio = rms(&d1) / rms(&c1);
    assert!((ratio - 2.0).abs() < 1e-9, "ratio {ratio}");
    // class C over 0.011..10 cycles/m: integral of Gd(n0) (n0/n)^2 dn gives about 15 mm RMS
    let expected = (256e-6_f64 * 0.01 * (1.0 / 0.011 - 1.0 / 10.0)).sqrt();
    let got = rms(&c1);
    assert!(
        (got / expected - 1.0).abs() < 0.35,
        "rms {got} vs {expected}"
    );
}
