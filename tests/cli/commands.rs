//! The `mrarm` binary end to end: every preset, the CSV columns and JSON names of docs/model.md
//! section 12, overrides, the damper rig, and errors on bad input.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support;

fn mrarm(args: &[&str]) -> Output {
    support::mrarm().args(args).output().expect("runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mrarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

const COLUMNS: &str = "t,x_A,z_A,theta,q1,q2,B_x,B_z,C_x,C_z,dB_x,dB_z,dC_x,dC_z,R1,R2,R1_axial,R1_normal,R2_axial,R2_normal,I1,I2,T1,T2,F_z,F_z1";
const METRICS: &[&str] = &[
    "rms_dB",
    "peak_dB",
    "rms_dC",
    "peak_dC",
    "rms_dC_z",
    "peak_dC_z",
    "settling_time_C",
    "F_zef",
    "F_z_ref",
    "peak_R1",
    "peak_R2",
    "energy_1",
    "energy_2",
    "coil_power",
];

#[test]
fn every_preset_runs_and_writes_the_documented_outputs() {
    let list = mrarm(&["presets"]);
    assert!(list.status.success());
    let text = String::from_utf8(list.stdout).unwrap();
    let names: Vec<&str> = text
        .lines()
        .take_while(|l| !l.is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(names.len() >= 4 && names.contains(&"default"), "{names:?}");
    for name in names {
        let (csv, json) = (tmp(&format!("{name}.csv")), tmp(&format!("{name}.json")));
        let out = mrarm(&[
            "simulate",
            name,
            "--out",
            csv.to_str().unwrap(),
            "--summary",
            json.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let csv = std::fs::read_to_string(csv).unwrap();
        let header = csv.lines().next().unwrap();
        let quarter = name == "quarter-car";
        if quarter {
            assert_eq!(header, "t,x,z_road,z_s,z_u,a_s,R,I,T,F_z,E");
        } else {
            assert!(header.starts_with(COLUMNS), "{name}: header {header}");
        }
        let width = header.split(',').count();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert!(rows.len() > 100, "{name}: {} rows", rows.len());
        for r in &rows {
            let fields: Vec<f64> = r.split(',').map(|f| f.parse().expect("number")).collect();
            assert_eq!(fields.len(), width);
            assert!(
                fields.iter().all(|v| v.is_finite()),
                "{name}: non-finite value in {r}"
            );
        }
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        for m in METRICS {
            assert!(summary.get(m).is_some(), "{name}: summary lacks {m}");
        }
        if quarter {
            assert!(summary["rms_body_acc"].as_f64().unwrap() > 0.1);
            continue;
        }
        let rms = summary["rms_dC"].as_f64().unwrap();
        assert!(rms > 0.0 && rms < 0.2, "{name}: rms_dC {rms} m");
    }
}

#[test]
fn the_default_preset_makes_the_papers_point() {
    let rms = |current: &str| {
        let json = tmp(&format!("point-{current}.json"));
        let a = format!("control.current1={current}");
        let b = format!("control.current2={current}");
        let out = mrarm(&[
            "simulate",
            "default",
            "--set",
            &a,
            "--set",
            &b,
            "--summary",
            json.to_str().unwrap(),
        ]);
        assert!(out.status.success());
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        v["rms_dC"].as_f64().unwrap()
    };
    let (off, on) = (rms("0"), rms("2"));
    // millimetres to centimetres at C, and tens of percent between 0 A and full current
    assert!(off > 1e-3 && off < 0.1, "rms_dC at 0 A: {off} m");
    // (two-way coupling, the default: about 26 %; the one-way runs claimed about 60 %)
    assert!(on < 0.8 * off, "0 A: {off} m, 2 A: {on} m");
}

#[test]
fn simulate_without_outputs_prints_a_table() {
    let out = mrarm(&["simulate", "default", "--set", "sim.duration=1"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("rms |dC|") && text.contains("F_zef") && text.contains("mm"),
        "{text}"
    );
}

#[test]
fn overrides_change_the_run() {
    let run = |h: &str| {
        let json = tmp(&format!("h{h}.json"));
        let set = format!("terrain.height={h}");
        let out = mrarm(&[
            "simulate",
            "default",
            "--set",
            &set,
            "--summary",
            json.to_str().unwrap(),
        ]);
        assert!(out.status.success());
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        v["peak_dC"].as_f64().unwrap()
    };
    assert!(run("0.065") > run("0.03"));
}

#[test]
fn scenario_files_resolve_paths_relative_to_themselves() {
    let dir = tmp("relative");
    std::fs::create_dir_all(dir.join("data")).unwrap();
    std::fs::write(
        dir.join("data/road.csv"),
        "x,z\n-5,0\n2,0\n2.001,0.04\n2.3,0.04\n2.301,0\n50,0\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("s.toml"),
        "[terrain]\nprofile = \"file\"\npath = \"data/road.csv\"\n[sim]\nduration = 5\n",
    )
    .unwrap();
    let out = mrarm(&["simulate", dir.join("s.toml").to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn damper_rig_writes_a_loop() {
    let csv = tmp("loop.csv");
    let out = mrarm(&[
        "damper",
        "--model",
        "bouc-wen",
        "--voltage",
        "2.25",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(csv).unwrap();
    assert_eq!(text.lines().next().unwrap(), "t,x,v,F");
    let f: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap().parse().unwrap())
        .collect();
    assert_eq!(f.len(), 3 * 400 + 1);
    let peak = f.iter().cloned().fold(0.0, f64::max);
    assert!(peak > 1300.0 && peak < 1800.0, "peak {peak} N");
    // the MR damper of a scenario, with a table on the terminal
    let out = mrarm(&[
        "damper",
        "--scenario",
        "default",
        "--damper",
        "2",
        "--current",
        "1.5",
    ]);
    assert!(out.status.success());
    assert!(String::from_utf8(out.stdout).unwrap().contains("bingham"));
}

#[test]
fn bad_input_exits_with_a_message_naming_it() {
    for (args, needle) in [
        (vec!["simulate", "nowhere.toml"], "nowhere.toml"),
        (
            vec!["simulate", "default", "--set", "arm.m_c=-1"],
            "arm.m_c",
        ),
        (
            vec!["simulate", "default", "--set", "chassis.speeed=1"],
            "speeed",
        ),
        (
            vec!["damper", "--model", "bingham", "--voltage", "1"],
            "--voltage",
        ),
        (vec!["damper", "--model", "rubber"], "rubber"),
        (vec!["damper", "--frequency=-2"], "--frequency"),
    ] {
        let out = mrarm(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.starts_with("error: ") && err.contains(needle),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn help_everywhere() {
    for args in [
        vec!["--help"],
        vec!["simulate", "--help"],
        vec!["damper", "--help"],
        vec!["presets", "--help"],
    ] {
        let out = mrarm(&args);
        assert!(out.status.success(), "{args:?}");
        assert!(String::from_utf8(out.stdout).unwrap().contains("Usage"));
    }
    let listed = String::from_utf8(mrarm(&["--help"]).stdout).unwrap();
    for sub in [
        "simulate", "damper", "presets", "laws", "modes", "frf", "identify", "sweep", "fluid",
    ] {
        assert!(listed.contains(sub), "--help lacks {sub}");
    }
}

/// Without a subcommand mrarm opens the desktop app; with no display it says so and exits.
#[cfg(feature = "app")]
#[test]
fn bare_mrarm_without_a_display_explains_itself() {
    let out = support::mrarm()
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("cannot open the desktop app") && err.contains("DISPLAY"),
        "{err}"
    );
}

/// Without the app, mrarm without a subcommand prints its help.
#[cfg(not(feature = "app"))]
#[test]
fn bare_mrarm_prints_help() {
    let bare = mrarm(&[]);
    assert!(bare.status.success());
    assert!(String::from_utf8(bare.stdout).unwrap().contains("simulate"));
}

#[test]
fn a_negative_number_reaches_the_range_check() {
    for args in [
        &["damper", "--current", "-3"][..],
        &["frf", "default", "--fmin", "-1"][..],
        &["modes", "default", "--velocity", "-0.1"][..],
    ] {
        let out = mrarm(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("invalid value for") && err.contains("-"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
}

#[test]
fn keys_lists_every_key_as_json_with_the_documented_fields() {
    let out = mrarm(&["keys", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let list = v.as_array().unwrap();
    assert!(list.len() > 100, "{} keys", list.len());
    for e in list {
        for f in ["key", "unit", "default", "min", "max", "choices", "doc"] {
            assert!(e.get(f).is_some(), "{e} lacks {f}");
        }
    }
    let h = list.iter().find(|e| e["key"] == "terrain.height").unwrap();
    assert_eq!(
        (h["unit"].as_str(), h["min"].as_f64(), h["max"].as_f64()),
        (Some("m"), Some(0.0), Some(0.5))
    );
    assert_eq!(h["min_open"], true);
    let law = list.iter().find(|e| e["key"] == "control.law").unwrap();
    assert!(law["choices"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c == "skyhook"));
    let seed = list.iter().find(|e| e["key"] == "terrain.seed").unwrap();
    assert!(seed["max"].is_null());
}

/// An output path that is there and is not a regular file (a symbolic link, `/dev/null`) is
/// written in place: the temporary file and rename that protect a regular file from a killed run
/// would replace it with a plain file (a `--summary /dev/null` once turned the machine's
/// `/dev/null` into a file, and later builds read junk from it).
#[cfg(unix)]
#[test]
fn outputs_write_through_links_and_devices() {
    let real = tmp("summary-target.json");
    std::fs::write(&real, "old").unwrap();
    let link = tmp("summary-link.json");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&real, &link).unwrap();
    // a short run writing its summary and its CSV to the given paths, which must succeed
    let short_run = |summary: &str, csv: &str| {
        let out = mrarm(&[
            "simulate",
            "default",
            "--set",
            "sim.duration=0.5",
            "--summary",
            summary,
            "--out",
            csv,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    short_run(
        link.to_str().unwrap(),
        link.with_extension("csv").to_str().unwrap(),
    );
    let meta = std::fs::symlink_metadata(&link).unwrap();
    assert!(meta.file_type().is_symlink(), "the link was replaced");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&real).unwrap()).unwrap();
    assert!(json["rms_dC"].as_f64().unwrap() >= 0.0, "{json}");
    // a character device stays one (only where /dev/null is one to begin with)
    use std::os::unix::fs::FileTypeExt;
    let null = Path::new("/dev/null");
    if std::fs::metadata(null).is_ok_and(|m| m.file_type().is_char_device()) {
        short_run("/dev/null", "/dev/null");
        let m = std::fs::metadata(null).unwrap();
        assert!(m.file_type().is_char_device(), "/dev/null was replaced");
        assert!(!Path::new("/dev/null.tmp").exists());
    }
}
