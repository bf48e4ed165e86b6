//! The architecture of docs/architecture.md, read from the sources: the crates depend on each other
//! only as it says, and inside the core, the app and the command line every top-level module (a
//! file or folder of the crate's `src`) uses only modules of its own layer or of layers below
//! it. A module uses another when its code (not its comments) names `crate::<other>`; inside the
//! core no two modules of the second level (`parts::arm`, `run::metrics`, ...) use each other,
//! directly or through others.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The core's layers, lowest first (docs/architecture.md, "The core's layers").
const CORE_LAYERS: &[(&str, &[&str])] = &[
    (
        "foundation",
        &["error", "budget", "column_names", "numerics"],
    ),
    ("components", &["damper", "state"]),
    ("scenario", &["scenario", "presets"]),
    ("leaf models", &["road", "parts"]),
    ("plant", &["plant"]),
    ("run", &["run"]),
    ("analysis", &["analysis"]),
];

/// The app's layers, lowest first (docs/architecture.md, "The app's layers").
const APP_LAYERS: &[(&str, &[&str])] = &[
    ("widgets", &["widgets"]),
    ("live run", &["live"]),
    ("views", &["views"]),
    ("panels", &["panels"]),
    ("lessons", &["lessons"]),
    ("platform", &["platform"]),
];

/// The command line's layers, lowest first.
const CLI_LAYERS: &[(&str, &[&str])] = &[
    ("helpers", &["choice", "files", "table"]),
    ("commands", &["commands"]),
];

/// Each workspace crate and the workspace crates it may depend on.
const CRATES: &[(&str, &[&str])] = &[
    ("crates/mrarm-control", &[]),
    ("crates/mrarm-core", &["mrarm-control"]),
    ("crates/mrarm-cli", &["mrarm-core"]),
    ("crates/mrarm-app", &["mrarm-core"]),
    ("crates/mrarm-sweep-worker", &["mrarm-core"]),
    ("python", &["mrarm-core", "mrarm-cli"]),
    (".", &["mrarm-app", "mrarm-cli"]),
];

/// Crates the core must not depend on, unless through an optional feature.
const NOT_IN_CORE: &[&str] = &[
    "eframe",
    "egui",
    "egui_plot",
    "wgpu",
    "winit",
    "web-sys",
    "wasm-bindgen",
    "clap",
    "indicatif",
    "rayon",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn code_of(path: &Path) -> String {
    fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The paths of `depth` segments that follow `crate::` in `src`, including the members of a
/// `crate::{a::b, c}` group.
fn paths_used(src: &str, depth: usize) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let path_at = |s: &str| -> String {
        let p: String = s
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':')
            .collect();
        p.split("::")
            .filter(|x| !x.is_empty())
            .take(depth)
            .collect::<Vec<_>>()
            .join("::")
    };
    for (i, _) in src.match_indices("crate::") {
        if i > 0 && src[..i].ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &src[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for part in group[..end].split(',') {
                let p = path_at(part.trim());
                if !p.is_empty() {
                    out.insert(p);
                }
            }
        } else {
            let p = path_at(rest);
            if !p.is_empty() {
                out.insert(p);
            }
        }
    }
    out
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module of `file` (relative to `src`) at `depth` segments: `parts/arm.rs` is `parts`
/// at depth 1 and `parts::arm` at depth 2; `lib.rs` and a folder's `mod.rs` belong to the
/// folder.
fn module_of(rel: &Path, depth: usize) -> Option<String> {
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect();
    let file = parts.pop()?;
    let stem = file.strip_suffix(".rs")?.to_string();
    if stem != "mod" && stem != "lib" {
        parts.push(stem);
    }
    if parts.is_empty() {
        return None;
    }
    Some(parts.into_iter().take(depth).collect::<Vec<_>>().join("::"))
}

/// The module graph of the crate whose sources are in `src`, at `depth` segments. Names that
/// are not modules of that depth (items at the crate root such as `Model` or `MrArmApp`) are not
/// edges: the app's root struct has its panels' methods in their own modules.
fn graph(src: &str, depth: usize) -> BTreeMap<String, BTreeSet<String>> {
    let dir = root().join(src);
    let mut files = Vec::new();
    sources(&dir, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let rel = f.strip_prefix(&dir).unwrap();
        let Some(module) = module_of(rel, depth) else {
            continue;
        };
        let uses = paths_used(&code_of(f), depth);
        g.entry(module).or_default().extend(uses);
    }
    let modules: BTreeSet<String> = g.keys().cloned().collect();
    for (m, uses) in g.iter_mut() {
        uses.retain(|u| modules.contains(u) && u != m);
    }
    g
}

fn check_layers(src: &str, layers: &[(&str, &[&str])]) {
    let g = graph(src, 1);
    let layer_of = |m: &str| layers.iter().position(|(_, ms)| ms.contains(&m));
    let mut wrong = Vec::new();
    for (m, uses) in &g {
        let Some(own) = layer_of(m) else {
            wrong.push(format!("{src}/{m} is in no layer (docs/architecture.md)"));
            continue;
        };
        for u in uses {
            let theirs = layer_of(u).unwrap_or(usize::MAX);
            if theirs > own {
                wrong.push(format!(
                    "{src}: {m} ({}) uses {u} ({}), a higher layer",
                    layers[own].0,
                    layers.get(theirs).map_or("none", |l| l.0)
                ));
            }
        }
    }
    for (_, ms) in layers {
        for m in *ms {
            if !g.contains_key(*m) {
                wrong.push(format!("{src} has no module {m}, which a layer names"));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

fn assert_acyclic(g: &BTreeMap<String, BTreeSet<String>>) {
    // Kahn's algorithm: repeatedly remove modules that use no remaining module.
    let mut left = g.clone();
    while !left.is_empty() {
        let free: Vec<String> = left
            .iter()
            .filter(|(_, uses)| uses.iter().all(|u| !left.contains_key(u)))
            .map(|(m, _)| m.clone())
            .collect();
        assert!(!free.is_empty(), "a cycle among {:?}", left);
        for m in free {
            left.remove(&m);
        }
    }
}

#[test]
fn the_reader_sees_the_known_edges() {
    let g = graph("crates/mrarm-core/src", 1);
    assert!(g["plant"].contains("scenario"), "{:?}", g["plant"]);
    assert!(g["scenario"].contains("damper"), "{:?}", g["scenario"]);
    assert!(g["analysis"].contains("run"), "{:?}", g["analysis"]);
    let fine = graph("crates/mrarm-core/src", 2);
    assert!(fine["run"].contains("run::integrator"), "{:?}", fine["run"]);
    assert!(
        fine["road"].contains("numerics::iso8608"),
        "{:?}",
        fine["road"]
    );
    let app = graph("crates/mrarm-app/src", 1);
    assert!(app["panels"].contains("live"), "{:?}", app["panels"]);
}

#[test]
fn the_core_points_down_its_layers() {
    check_layers("crates/mrarm-core/src", CORE_LAYERS);
}

#[test]
fn the_app_points_down_its_layers() {
    check_layers("crates/mrarm-app/src", APP_LAYERS);
}

#[test]
fn the_command_line_points_down_its_layers() {
    check_layers("crates/mrarm-cli/src", CLI_LAYERS);
}

#[test]
fn the_cores_modules_have_no_cycle() {
    assert_acyclic(&graph("crates/mrarm-core/src", 1));
    assert_acyclic(&graph("crates/mrarm-core/src", 2));
}

/// The `[dependencies]` tables (plain and per target) of a Cargo.toml: name and whether it is
/// optional.
fn dependencies(manifest: &Path) -> Vec<(String, bool)> {
    let doc: toml::Table = fs::read_to_string(manifest).unwrap().parse().unwrap();
    let mut tables: Vec<&toml::Table> = Vec::new();
    if let Some(t) = doc.get("dependencies").and_then(|d| d.as_table()) {
        tables.push(t);
    }
    if let Some(targets) = doc.get("target").and_then(|t| t.as_table()) {
        for t in targets.values() {
            if let Some(d) = t.get("dependencies").and_then(|d| d.as_table()) {
                tables.push(d);
            }
        }
    }
    let mut out = Vec::new();
    for t in tables {
        for (name, spec) in t {
            let optional = spec
                .get("optional")
                .and_then(|o| o.as_bool())
                .unwrap_or(false);
            out.push((name.clone(), optional));
        }
    }
    out
}

#[test]
fn the_crates_depend_only_as_the_architecture_says() {
    let ours: BTreeSet<&str> = [
        "mrarm",
        "mrarm-control",
        "mrarm-core",
        "mrarm-cli",
        "mrarm-app",
        "mrarm-sweep-worker",
        "mrarm-python",
    ]
    .into();
    let mut wrong = Vec::new();
    for (dir, allowed) in CRATES {
        let manifest = root().join(dir).join("Cargo.toml");
        for (name, _) in dependencies(&manifest) {
            if ours.contains(name.as_str()) && !allowed.contains(&name.as_str()) {
                wrong.push(format!("{dir} depends on {name}"));
            }
        }
    }
    for (name, optional) in dependencies(&root().join("crates/mrarm-core/Cargo.toml")) {
        if NOT_IN_CORE.contains(&name.as_str()) && !optional {
            wrong.push(format!(
                "the core depends on {name} without a feature asking for it"
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn every_crate_of_the_workspace_is_in_the_architecture() {
    let dir = root().join("crates");
    for e in fs::read_dir(dir).unwrap() {
        let name = format!("crates/{}", e.unwrap().file_name().to_string_lossy());
        assert!(
            CRATES.iter().any(|(d, _)| *d == name),
            "{name} is not in this test's list (and docs/architecture.md)"
        );
    }
}
