//! The stable fuzz harness, for the three input kinds the cargo-fuzz targets cover (the scenario
//! loader with overrides, the CSV tables, URL query parsing) and through the same bodies
//! (`tests/core/fuzz_bodies/mod.rs`): proptest over raw bytes, structure-aware mutations of the
//! presets, tables and queries, and the committed corpus (`fuzz/corpus/`) replayed. Each input
//! must give a value or an error, never a panic.
//!
//! `long_run` (ignored here; `scripts/fuzz` runs it where cargo-fuzz is missing) mutates the
//! corpus for `MRARM_FUZZ_EXECS` executions in total and prints the figures.

use crate::fuzz_bodies;

use fuzz_bodies::{csv_tables, scenario, url_query, OVERRIDES};
use mrarm_core::numerics::random::{seeded, unit, Pcg64};
use mrarm_core::presets;
use mrarm_core::scenario::registry;
use proptest::prelude::*;
use std::path::PathBuf;

/// A fuzz target's body.
type Body = fn(&[u8]);

/// The targets, with their corpus directory names.
const TARGETS: [(&str, Body); 3] = [
    ("scenario", scenario),
    ("csv_tables", csv_tables),
    ("url_query", url_query),
];

fn corpus(target: &str) -> Vec<Vec<u8>> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files.iter().map(|f| std::fs::read(f).unwrap()).collect()
}

/// A preset with one line replaced, removed or duplicated, or one number changed.
fn mutate_lines(text: &str, line: usize, how: u8, value: f64) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    if lines.is_empty() {
        return String::new();
    }
    let i = line % lines.len();
    match how % 5 {
        0 => {
            lines.remove(i);
        }
        1 => {
            let l = lines[i].clone();
            lines.insert(i, l);
        }
        2 => {
            if let Some((k, _)) = lines[i].split_once('=') {
                lines[i] = format!("{k}= {value:e}");
            }
        }
        3 => {
            if let Some((k, _)) = lines[i].split_once('=') {
                lines[i] = format!("{k}= \"{value}\"");
            }
        }
        _ => {
            if let Some((a, _)) = lines[i].split_once(',') {
                lines[i] = format!("{a},{value}");
            }
        }
    }
    lines.join("\n")
}

fn numbers() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-1.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(1e300),
        Just(1e-300),
        -1e6f64..1e6
    ]
}

fn keys() -> impl Strategy<Value = String> {
    let all: Vec<String> = registry::all().iter().map(|p| p.key.clone()).collect();
    prop_oneof![proptest::sample::select(all), "[a-z_.\\[\\]0-9]{0,40}",]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn random_bytes_never_panic_any_target(
        bytes in proptest::collection::vec(any::<u8>(), 0..400),
    ) {
        for (_, body) in TARGETS {
            body(&bytes);
        }
    }

    #[test]
    fn mutated_presets_load_or_are_refused(
        preset in 0usize..8, line in 0usize..200, how in any::<u8>(), value in numbers(),
    ) {
        let p = &presets::PRESETS[preset % presets::PRESETS.len()];
        scenario(mutate_lines(p.text, line, how, value).as_bytes());
    }

    #[test]
    fn presets_with_random_overrides_load_or_are_refused(
        preset in 0usize..8,
        sets in proptest::collection::vec((keys(), "[ -~]{0,20}"), 1..4),
    ) {
        let p = &presets::PRESETS[preset % presets::PRESETS.len()];
        let o: Vec<String> = sets.iter().map(|(k, v)| format!("{k}={v}")).collect();
        scenario(format!("{}{OVERRIDES}{}", p.text, o.join("\n")).as_bytes());
    }

    #[test]
    fn mutated_tables_are_read_or_refused(
        seed in 0usize..100, line in 0usize..200, how in any::<u8>(), value in numbers(),
    ) {
        let seeds = corpus("csv_tables");
        let text = String::from_utf8_lossy(&seeds[seed % seeds.len()]).into_owned();
        csv_tables(mutate_lines(&text, line, how, value).as_bytes());
    }

    #[test]
    fn random_csv_never_panics_the_readers(text in "[0-9a-zA-Z_,.\\-+e# \\n\\r\"]{0,300}") {
        csv_tables(text.as_bytes());
    }

    #[test]
    fn queries_of_registry_keys_apply_or_are_refused(
        pairs in proptest::collection::vec((keys(), prop_oneof![
            "-?[0-9]{1,5}(\\.[0-9]{0,3})?(e-?[0-9]{1,3})?",
            "\\PC{0,12}",
            numbers().prop_map(|v| v.to_string()),
        ]), 0..6),
    ) {
        let q: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
        url_query(q.join("&").as_bytes());
    }
}

#[test]
fn the_corpus_replays_without_a_panic() {
    for (name, body) in TARGETS {
        let inputs = corpus(name);
        assert!(inputs.len() >= 3, "{name}: {} inputs", inputs.len());
        for input in &inputs {
            body(input);
        }
    }
}

#[test]
fn a_csv_malformed_halfway_names_the_line_and_gives_no_data() {
    let text = "t,z_A,theta\n0,0,0\n0.5,0.001,0\n1.0,abc,0\n";
    let e = mrarm_core::parts::motion::Motion::parse(text, "m.csv", 1.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("m.csv") && e.contains("line 4") && e.contains("abc"),
        "{e}"
    );
}

/// Random whole number below `n`.
fn below(rng: &mut Pcg64, n: usize) -> usize {
    ((unit(rng) * n as f64) as usize).min(n.saturating_sub(1))
}

/// Numbers that find edges: zero, signs, the extremes, non-finite words, malformed forms.
const INTERESTING: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1e308",
    "-1e308",
    "1e-308",
    "nan",
    "inf",
    "-inf",
    "1e",
    "..",
    "18446744073709551616",
    "0x10",
    "\"\"",
    "[]",
    "[1,2,3]",
    "true",
    "1_000",
    "+.5",
    "5.",
];

/// One structure-aware mutation of `input`, splicing from `others`.
fn mutate(rng: &mut Pcg64, input: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
    let mut v = input.to_vec();
    for _ in 0..1 + below(rng, 4) {
        let n = v.len();
        match below(rng, 9) {
            0 if n > 0 => {
                let i = below(rng, n);
                v[i] ^= 1 << below(rng, 8);
            }
            1 => {
                let i = below(rng, n + 1);
                v.insert(i, below(rng, 256) as u8);
            }
            2 if n > 0 => {
                let i = below(rng, n);
                let len = below(rng, 16).min(n - i);
                v.drain(i..i + len);
            }
            3 if n > 0 => {
                let i = below(rng, n);
                let len = below(rng, 64).min(n - i);
                let copy = v[i..i + len].to_vec();
                let at = below(rng, n + 1);
                v.splice(at..at, copy);
            }
            4 | 5 => {
                // replace a number (a run of digits, dots, signs, e) with an interesting one
                let starts: Vec<usize> = (0..n)
                    .filter(|&i| {
                        v[i].is_ascii_digit() && (i == 0 || !v[i - 1].is_ascii_alphanumeric())
                    })
                    .collect();
                if !starts.is_empty() {
                    let s = starts[below(rng, starts.len())];
                    let mut e = s;
                    while e < n && (v[e].is_ascii_digit() || b".eE+-_".contains(&v[e])) {
                        e += 1;
                    }
                    let with = INTERESTING[below(rng, INTERESTING.len())].as_bytes();
                    v.splice(s..e, with.iter().copied());
                }
            }
            6 => {
                // a line of another input (or a registry key) inserted at a line start
                let line: Vec<u8> = if below(rng, 2) == 0 && !others.is_empty() {
                    let o = &others[below(rng, others.len())];
                    let lines: Vec<&[u8]> = o.split(|&b| b == b'\n').collect();
                    lines[below(rng, lines.len())].to_vec()
                } else {
                    let keys = registry::all();
                    let k = &keys[below(rng, keys.len())].key;
                    let val = INTERESTING[below(rng, INTERESTING.len())];
                    format!("{k}={val}").into_bytes()
                };
                let starts: Vec<usize> = std::iter::once(0)
                    .chain((0..n).filter(|&i| v[i] == b'\n').map(|i| i + 1))
                    .collect();
                let at = starts[below(rng, starts.len())];
                let mut l = line;
                l.push(b'\n');
                v.splice(at..at, l);
            }
            7 if n > 0 => {
                // cut at a random point (a file ending halfway)
                v.truncate(below(rng, n));
            }
            _ => {
                // splice: the head of this input, the tail of another
                if !others.is_empty() {
                    let o = &others[below(rng, others.len())];
                    let a = below(rng, n + 1);
                    let b = below(rng, o.len() + 1);
                    v.truncate(a);
                    v.extend_from_slice(&o[b..]);
                }
            }
        }
    }
    v.truncate(64 * 1024);
    v
}

#[test]
#[ignore = "long: scripts/fuzz runs it (MRARM_FUZZ_EXECS executions in total)"]
fn long_run() {
    let total: usize = std::env::var("MRARM_FUZZ_EXECS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(30_000);
    let seed: u64 = std::env::var("MRARM_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let mut rng = seeded(seed);
    let t0 = std::time::Instant::now();
    for (k, (name, body)) in TARGETS.iter().enumerate() {
        let inputs = corpus(name);
        // the scenario target's executions are the slowest (a model build each): a third each
        let n = total / 3 + usize::from(k < total % 3);
        let t = std::time::Instant::now();
        let mut bytes = 0usize;
        for _ in 0..n {
            let base = &inputs[below(&mut rng, inputs.len())];
            let input = mutate(&mut rng, base, &inputs);
            bytes += input.len();
            body(&input);
        }
        let s = t.elapsed().as_secs_f64();
        println!(
            "fuzz (stable harness) {name}: {n} executions in {s:.1} s ({:.0}/s), mean input {} bytes, 0 crashes",
            n as f64 / s.max(1e-9),
            bytes / n.max(1)
        );
    }
    println!(
        "fuzz (stable harness): {total} executions in {:.1} s, seed {seed}, 0 crashes",
        t0.elapsed().as_secs_f64()
    );
}
