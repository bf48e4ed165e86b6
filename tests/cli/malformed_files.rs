//! A file malformed halfway (a road profile, a measured motion, an identify input, a scenario)
//! gives an error naming the file's line, and nothing else: no output file, no table printed.
//! The files are real ones (the measured-motion asset, a recorded run, a preset) with one line
//! spoiled in the middle; comment lines before the data count in the line numbers.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support;

fn mrarm(dir: &Path, args: &[&str]) -> Output {
    support::mrarm()
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mrarm-malformed-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// How a line is spoilt.
type Spoil<'a> = &'a dyn Fn(&str) -> String;

/// `text` with its 1-based line `n` replaced by `with`.
fn spoil(text: &str, n: usize, with: Spoil) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == n { with(l) } else { l.to_string() })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The command failed with exit status 2 and a message naming `file` and `line N`, printed
/// nothing, and left no output file (nor its temporary) in `dir`.
fn assert_refused(out: &Output, dir: &Path, file: &str, line: usize, also: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(file) && stderr.contains(&format!("line {line}:")) && stderr.contains(also),
        "`{stderr}` does not name {file}, line {line} and `{also}`"
    );
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    for f in ["out.csv", "out.csv.tmp", "out.json"] {
        assert!(!dir.join(f).exists(), "{f} was written");
    }
}

#[test]
fn a_measured_motion_malformed_halfway() {
    let dir = temp_dir("motion");
    let good = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/measured_motion.csv"),
    )
    .unwrap();
    // line 1 is a comment, line 2 the header: line 800 holds t = 3.985 s
    assert!(good.lines().nth(799).unwrap().starts_with("3.985,"));
    std::fs::write(
        dir.join("m.toml"),
        "[chassis]\nmotion = \"m.csv\"\n[sim]\nduration = 8.0\n",
    )
    .unwrap();
    let spoilt: [(Spoil, &str); 4] = [
        (&|l| l.replacen(',', ",x", 1), "is not a number"),
        (
            &|l| l.rsplit_once(',').unwrap().0.to_string(),
            "malformed row",
        ),
        (&|l| l.replacen("3.985", "3.9", 1), "must increase strictly"),
        (&|_| "3.985,inf,0".to_string(), "not finite"),
    ];
    for (how, what) in spoilt {
        std::fs::write(dir.join("m.csv"), spoil(&good, 800, how)).unwrap();
        let out = mrarm(
            &dir,
            &[
                "simulate",
                "m.toml",
                "--out",
                "out.csv",
                "--summary",
                "out.json",
            ],
        );
        assert_refused(&out, &dir, "m.csv", 800, what);
    }
    // the file unspoilt runs
    std::fs::write(dir.join("m.csv"), &good).unwrap();
    let out = mrarm(&dir, &["simulate", "m.toml", "--out", "out.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_road_profile_malformed_halfway() {
    let dir = temp_dir("road");
    let mut good = String::from("# a gentle wave, 1 cm, every 5 mm\nx,z\n");
    for i in 0..=2000 {
        let x = -2.0 + i as f64 * 0.005;
        good += &format!("{x},{}\n", 0.01 * (x * 3.0).sin());
    }
    std::fs::write(
        dir.join("r.toml"),
        "[terrain]\nprofile = \"file\"\npath = \"road.csv\"\n[sim]\nduration = 2.0\n",
    )
    .unwrap();
    for (how, what) in [
        (&(|l: &str| format!("{l},0")) as Spoil, "malformed row"),
        (
            &|l| {
                l.replacen(',', ",1..2", 1)
                    .split_once(",1..2")
                    .map(|(a, _)| format!("{a},1..2"))
                    .unwrap()
            },
            "is not a number",
        ),
        (&|_| "-2.0,0".to_string(), "must increase strictly"),
    ] {
        std::fs::write(dir.join("road.csv"), spoil(&good, 1000, how)).unwrap();
        let out = mrarm(&dir, &["simulate", "r.toml", "--out", "out.csv"]);
        assert_refused(&out, &dir, "road.csv", 1000, what);
    }
    std::fs::write(dir.join("road.csv"), &good).unwrap();
    let out = mrarm(&dir, &["simulate", "r.toml", "--out", "out.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn an_identify_input_malformed_halfway() {
    let dir = temp_dir("identify");
    let out = mrarm(&dir, &["simulate", "no-dampers", "--out", "run.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let good = std::fs::read_to_string(dir.join("run.csv")).unwrap();
    let n = good.lines().count();
    assert!(n > 1000, "{n} lines");
    let half = n / 2;
    for (how, what) in [
        (
            &(|l: &str| {
                let mut f: Vec<&str> = l.split(',').collect();
                f[1] = "nan";
                f.join(",")
            }) as Spoil,
            "not finite",
        ),
        (&|l| format!("{l},1"), "malformed row"),
        (&|l| l.replacen(',', ",1e", 1), "is not a number"),
        (
            &|l| format!("0{}", &l[l.find(',').unwrap()..]),
            "must increase strictly",
        ),
    ] {
        std::fs::write(dir.join("bad.csv"), spoil(&good, half, how)).unwrap();
        let out = mrarm(
            &dir,
            &["identify", "bad.csv", "--column", "q1", "--from", "4"],
        );
        assert_refused(&out, &dir, "bad.csv", half, what);
    }
    let out = mrarm(
        &dir,
        &["identify", "run.csv", "--column", "q1", "--from", "4"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_scenario_malformed_halfway() {
    let dir = temp_dir("toml");
    let good = support::preset_text("default");
    let lines: Vec<&str> = good.lines().collect();
    // the first `key = value` line past the middle of the preset
    let n = (lines.len() / 2..lines.len())
        .find(|&i| lines[i].contains(" = ") && !lines[i].trim_start().starts_with('#'))
        .unwrap()
        + 1;
    for (how, what) in [
        (&(|l: &str| l.replacen(" = ", " = = ", 1)) as Spoil, "line"),
        (&|l| l.replacen(" = ", " 3 ", 1), "line"),
        (&|l| l.replacen(" = ", " = \"unterminated ", 1), "line"),
    ] {
        std::fs::write(dir.join("s.toml"), spoil(good, n, how)).unwrap();
        let out = mrarm(&dir, &["simulate", "s.toml", "--out", "out.csv"]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(2),
            "line {n} `{}` spoilt: {stderr}",
            spoil(good, n, how).lines().nth(n - 1).unwrap()
        );
        assert!(
            stderr.contains("s.toml")
                && stderr.contains(&format!("line {n}"))
                && stderr.contains(what),
            "`{stderr}` does not name s.toml, line {n}"
        );
        assert!(out.stdout.is_empty() && !dir.join("out.csv").exists());
    }
}
