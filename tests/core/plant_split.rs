//! The plant split holds (docs/contributing.md §11): no module outside the plants
//! (`crates/mrarm-core/src/plant/`) branches on which plant it is. What differs between the robot
//! and the two-mass oscillator is a method of the plant (`Plant` in `plant/mod.rs`) or of the
//! model kind (`ModelKind`, whose methods live next to the enum in `scenario/types.rs`); so the
//! code (not the comments, not the text of string literals) of every other module of the core,
//! the app and the command line names neither enum's variants, nor imports them by a group or a
//! glob. `ModelKind::ALL` and the serde names are fine, and so are the registry's
//! `quarter_car.*` keys (data, not branches).

use std::fs;
use std::path::{Path, PathBuf};

/// The sources searched, relative to the workspace root.
const SOURCES: &[&str] = &[
    "crates/mrarm-core/src",
    "crates/mrarm-app/src",
    "crates/mrarm-cli/src",
];

/// Where the variants may be named: the plants, and the one place that defines the model
/// kind's own methods.
const ALLOWED: &[&str] = &[
    "crates/mrarm-core/src/plant/",
    "crates/mrarm-core/src/scenario/types.rs",
];

/// The enums whose variants are the plants.
const ENUMS: &[&str] = &["ModelKind", "Plant"];

/// Their variants.
const VARIANTS: &[&str] = &["Robot", "QuarterCar"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The source with its comments (line, block, doc) and the text of its string and character
/// literals blanked to spaces, lines kept, and no space left around a `::`.
fn code_only(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let blank = |ch: char| if ch == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < c.len() {
        let at = |k: usize| c.get(k).copied().unwrap_or('\0');
        if c[i] == '/' && at(i + 1) == '/' {
            while i < c.len() && c[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c[i] == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(c[i]));
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && (at(i + 1) == '"' || (at(i + 1) == '#' && matches!(at(i + 2), '"' | '#')))
            && !(i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // a raw string r"..." or r#"..."#
            let mut hashes = 0;
            let mut j = i + 1;
            while at(j) == '#' {
                hashes += 1;
                j += 1;
            }
            out.push('"');
            i = j + 1;
            while i < c.len() {
                if c[i] == '"' && (1..=hashes).all(|h| at(i + h) == '#') {
                    out.push('"');
                    i += 1 + hashes;
                    break;
                }
                out.push(blank(c[i]));
                i += 1;
            }
        } else if c[i] == '"' {
            out.push('"');
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < c.len() {
                    out.push(blank(c[i]));
                    i += 1;
                }
            }
            out.push('"');
            i += 1;
        } else if c[i] == '\'' && (at(i + 1) == '\\' || at(i + 2) == '\'') {
            // a character literal ('"', '\'', '\u{2019}'); a lifetime ('a) has no closing quote
            out.push('\'');
            i += 1;
            if at(i) == '\\' {
                out.push(' ');
                i += 1;
            }
            while i < c.len() && c[i] != '\'' {
                out.push(' ');
                i += 1;
            }
            out.push('\'');
            i += 1;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    // `ModelKind :: Robot` and `ModelKind::\n Robot` read as `ModelKind::Robot`
    let mut tight = String::with_capacity(out.len());
    let mut rest = out.as_str();
    while let Some(k) = rest.find("::") {
        tight.push_str(rest[..k].trim_end_matches([' ', '\t', '\n', '\r']));
        tight.push_str("::");
        rest = rest[k + 2..].trim_start_matches([' ', '\t', '\n', '\r']);
    }
    tight.push_str(rest);
    tight
}

fn ident_char(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// Each place in `code` (from [`code_only`]) that names a plant's variant, or imports an
/// enum's variants by a group or a glob: the text found.
fn variants_named(code: &str) -> Vec<String> {
    let mut found = Vec::new();
    for e in ENUMS {
        let head = format!("{e}::");
        let mut from = 0;
        while let Some(k) = code[from..].find(&head) {
            let start = from + k;
            from = start + head.len();
            if code[..start].chars().next_back().is_some_and(ident_char) {
                continue;
            }
            let tail = &code[from..];
            if tail.starts_with('*') || tail.starts_with('{') {
                found.push(format!("{head}{}", &tail[..1]));
                continue;
            }
            for v in VARIANTS {
                if tail.starts_with(v) && !tail[v.len()..].chars().next().is_some_and(ident_char) {
                    found.push(format!("{head}{v}"));
                }
            }
        }
    }
    found
}

#[test]
fn no_module_outside_the_plants_names_a_plant_variant() {
    let root = root();
    let mut files = Vec::new();
    for dir in SOURCES {
        rust_files(&root.join(dir), &mut files);
    }
    assert!(
        files.len() > 50,
        "the sources were found: {} files",
        files.len()
    );
    let mut bad = Vec::new();
    for f in &files {
        let rel = f
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if ALLOWED.iter().any(|a| rel.starts_with(a)) {
            continue;
        }
        let code = code_only(&fs::read_to_string(f).unwrap());
        for hit in variants_named(&code) {
            bad.push(format!("{rel}: {hit}"));
        }
    }
    assert!(
        bad.is_empty(),
        "these modules branch on which plant runs; ask a method of the plant (Plant in \
         crates/mrarm-core/src/plant/mod.rs) or of the model kind (ModelKind in \
         crates/mrarm-core/src/scenario/types.rs) that names what differs instead \
         (docs/contributing.md §11):\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_search_sees_code_and_not_comments_or_text() {
    let src = r##"
        // ModelKind::Robot in a line comment
        /// Plant::QuarterCar in a doc comment
        /* ModelKind::QuarterCar in a block /* nested Plant::Robot */ still a comment */
        let a = "ModelKind::Robot in a string";
        let b = r#"Plant::Robot in a raw "string""#;
        let q = '"'; let r: &'static str = "";
        let ok = [ModelKind::ALL.len(), MyPlant::Robot, Plant::RobotArm, Plant::of(s)];
    "##;
    assert_eq!(variants_named(&code_only(src)), Vec::<String>::new());
    let src = r#"
        let q = '"'; // a quote in a character literal does not open a string
        if s.model == ModelKind::QuarterCar { }
        matches!(model.plant, crate::plant::Plant::Robot)
        match k { ModelKind :: Robot => 1, _ => 0 }
        use crate::plant::Plant::*;
        use crate::scenario::ModelKind::{QuarterCar, Robot};
    "#;
    assert_eq!(
        variants_named(&code_only(src)),
        [
            "ModelKind::QuarterCar",
            "ModelKind::Robot",
            "ModelKind::{",
            "Plant::Robot",
            "Plant::*",
        ]
    );
}
