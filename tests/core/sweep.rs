//! Sweeps: the grid, metric names, and results equal to single runs.

use crate::support as common;
use mrarm_core::analysis::sweep::{grid, metric, run_point, Axis};

#[test]
fn axis_parses_and_grid_varies_the_last_key_fastest() {
    let a = Axis::parse("terrain.height=0.02:0.06:3").unwrap();
    assert_eq!(a.values, vec![0.02, 0.04, 0.06]);
    let b = Axis::parse("control.current1=0:2:2").unwrap();
    let g = grid(&[a, b]);
    assert_eq!(g.len(), 6);
    assert_eq!(
        g[1],
        vec![
            ("terrain.height".to_string(), 0.02),
            ("control.current1".to_string(), 2.0)
        ]
    );
    assert!(Axis::parse("terrain.height=0.02:0.06")
        .unwrap_err()
        .to_string()
        .contains("START:STOP:N"));
    assert!(Axis::parse("terrain.height=a:0.06:3").is_err());
}

#[test]
fn sweep_results_equal_single_runs() {
    let csv = std::env::temp_dir().join(format!("mrarm-sweep-{}.csv", std::process::id()));
    let out = common::mrarm()
        .args([
            "sweep",
            "default",
            "--param",
            "terrain.height=0.02:0.05:2",
            "--param",
            "control.current2=0:2:2",
        ])
        .args(["--metric", "rms_dC,F_zef", "--out", csv.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "terrain.height,control.current2,rms_dC,F_zef,error"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            let (numbers, error) = l.rsplit_once(',').unwrap();
            assert_eq!(error, "", "{l}");
            numbers.split(',').map(|f| f.parse().unwrap()).collect()
        })
        .collect();
    assert_eq!(rows.len(), 4);
    for r in rows {
        let h = format!("terrain.height={}", r[0]);
        let i = format!("control.current2={}", r[1]);
        let single = mrarm_core::run(
            common::preset_model("default", &[&h, &i]),
            false,
            &mut |_| {},
        )
        .unwrap()
        .summary;
        assert_eq!(r[2], single.rms_d_c, "{h} {i}");
        assert_eq!(r[3], single.f_zef.unwrap());
    }
}

#[test]
fn unknown_metric_and_bad_keys_are_named() {
    assert!(metric(&Default::default(), "rms_dX")
        .unwrap_err()
        .to_string()
        .contains("rms_dX"));
    let base = common::preset_scenario("default", &[]);
    let e = run_point(
        &base,
        &[("terrain.heigth".to_string(), 0.1)],
        &mrarm_core::presets::read_data,
    )
    .unwrap_err();
    assert!(e.to_string().contains("heigth"));
}

#[test]
fn a_sweep_grid_too_large_is_refused_before_it_is_built() {
    use mrarm_core::analysis::sweep::{check_size, Axis};
    let axes = vec![
        Axis::parse("arm.c1=1000:2000:2000").unwrap(),
        Axis::parse("arm.c2=1000:2000:2000").unwrap(),
    ];
    let e = check_size(&axes).unwrap_err().to_string();
    assert!(e.contains("sweep points") && e.contains("4.00e6"), "{e}");
    assert!(check_size(&axes[..1]).is_ok());
}

/// The rows of a sweep CSV as text fields (the `csv` crate reads the quoted messages).
fn csv_rows(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn failing_points_are_reported_and_the_others_complete() {
    // on a Bouc-Wen robot at a fixed 1 ms step: arm.c1 = -1000 is out of range, a wheel of
    // 1e-5 kg is too stiff for the step, gamma = beta x 100 diverges in motion; the other points run
    let dir = std::env::temp_dir().join(format!("mrarm-sweep-fail-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base_text = "[sim]\ndt = 0.001\n\n[damper1]\nmodel = \"bouc-wen\"\n";
    let file = dir.join("bw.toml");
    std::fs::write(&file, base_text).unwrap();
    let csv = dir.join("out.csv");
    let out = common::mrarm()
        .arg("sweep")
        .arg(&file)
        .args(["--param", "arm.c1=-1000:9000:3"])
        .args(["--param", "damper1.gamma=3.63e6:3.63e8:2"])
        .args(["--param", "chassis.wheel_mass=1e-5:30:2"])
        .args(["--metric", "rms_dC,F_zef", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{stderr}");
    assert!(stderr.contains("10 of 12 points failed"), "{stderr}");
    assert!(
        stderr.contains(
            "sweep point arm.c1=-1000.0 damper1.gamma=3630000.0 chassis.wheel_mass=30.0 failed"
        ),
        "{stderr}"
    );
    let (header, rows) = csv_rows(&csv);
    assert_eq!(
        header,
        [
            "arm.c1",
            "damper1.gamma",
            "chassis.wheel_mass",
            "rms_dC",
            "F_zef",
            "error"
        ]
    );
    assert_eq!(rows.len(), 12);
    let base = mrarm_core::Scenario::from_toml_str(base_text, "bw.toml").unwrap();
    let mut ran = 0;
    for r in &rows {
        let (c1, gamma, wheel): (f64, f64, f64) = (
            r[0].parse().unwrap(),
            r[1].parse().unwrap(),
            r[2].parse().unwrap(),
        );
        let error = &r[5];
        if c1 < 0.0 {
            assert!(error.contains("arm.c1") && error.contains("-1000"), "{r:?}");
        } else if wheel < 1.0 {
            assert!(
                error.contains("sim.dt") && error.contains("at most"),
                "{r:?}"
            );
        } else if gamma > 1e8 {
            assert!(error.contains("diverged at t ="), "{r:?}");
        } else {
            // a point that ran gives the numbers of the same single run
            assert_eq!(error, "", "{r:?}");
            let single = run_point(
                &base,
                &[
                    ("arm.c1".to_string(), c1),
                    ("damper1.gamma".to_string(), gamma),
                    ("chassis.wheel_mass".to_string(), wheel),
                ],
                &mrarm_core::presets::read_data,
            )
            .unwrap();
            assert_eq!(r[3].parse::<f64>().unwrap(), single.rms_d_c, "{r:?}");
            assert_eq!(r[4].parse::<f64>().unwrap(), single.f_zef.unwrap());
            ran += 1;
            continue;
        }
        assert_eq!((r[3].as_str(), r[4].as_str()), ("", ""), "{r:?}");
    }
    assert_eq!(ran, 2);
}

#[test]
fn a_sweep_of_an_unknown_key_is_refused_before_any_run() {
    let out = common::mrarm()
        .args(["sweep", "default", "--param", "arm.c9=1:2:2"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("arm.c9") && stderr.contains("mrarm keys"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
}
