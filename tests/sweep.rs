//! Sweeps: the grid, metric names, and results equal to single runs.

mod common;
use mrarm::sim::sweep::{grid, metric, run_point, Axis};
use std::process::Command;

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
    let out = Command::new(env!("CARGO_BIN_EXE_mrarm"))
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
        "terrain.height,control.current2,rms_dC,F_zef"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 4);
    for r in rows {
        let h = format!("terrain.height={}", r[0]);
        let i = format!("control.current2={}", r[1]);
        let single = mrarm::sim::run(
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
    let base = mrarm::sim::Scenario::from_toml_str(
        mrarm::presets::find("default").unwrap().text,
        "default",
    )
    .unwrap();
    let e = run_point(
        &base,
        &[("terrain.heigth".to_string(), 0.1)],
        &mrarm::presets::read_data,
    )
    .unwrap_err();
    assert!(e.to_string().contains("heigth"));
}

#[test]
fn a_sweep_grid_too_large_is_refused_before_it_is_built() {
    use mrarm::sim::sweep::{check_size, Axis};
    let axes = vec![
        Axis::parse("arm.c1=1000:2000:2000").unwrap(),
        Axis::parse("arm.c2=1000:2000:2000").unwrap(),
    ];
    let e = check_size(&axes).unwrap_err().to_string();
    assert!(e.contains("sweep points") && e.contains("4.00e6"), "{e}");
    assert!(check_size(&axes[..1]).is_ok());
}
