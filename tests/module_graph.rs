//! The module graph of `src/sim` points one way (README, "Architecture"): every module uses only
//! modules of its own layer or of layers below it, and no two modules use each other, directly or
//! through others. The graph is read from the sources: a module is a top-level file or folder of
//! `src/sim`, and it uses another when its code (not its comments) names `crate::sim::<other>`,
//! or `super::<other>` from a top-level file.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

/// The layers, lowest first.
const LAYERS: [(&str, &[&str]); 6] = [
    (
        "primitives",
        &[
            "error",
            "math",
            "lanes",
            "phi",
            "budget",
            "spline",
            "random",
            "table_csv",
            "iso8608",
            "damper",
            "mount",
            "state",
        ],
    ),
    ("scenario", &["scenario"]),
    (
        "leaf models",
        &["road", "chassis", "arm", "motion", "control", "quarter_car"],
    ),
    ("plant", &["plant"]),
    (
        "pipelines",
        &[
            "rhs",
            "exponential",
            "integrator",
            "long_step",
            "step_limit",
            "outputs",
            "validity",
            "metrics",
            "run",
        ],
    ),
    (
        "analyses",
        &[
            "linear",
            "frf",
            "sweep",
            "identify",
            "decay_fit",
            "stroke",
            "design",
        ],
    ),
];

fn strip_comments(src: &str) -> String {
    src.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The identifiers that follow `prefix` in `src`, including the members of a `prefix{a, b}` group.
fn names_after(src: &str, prefix: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in src.match_indices(prefix) {
        let rest = &src[i + prefix.len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for part in group[..end].split(',') {
                let name = ident(part.trim());
                if !name.is_empty() && name != "self" {
                    out.insert(name);
                }
            }
        } else {
            let name = ident(rest);
            if !name.is_empty() {
                out.insert(name);
            }
        }
    }
    out
}

fn collect(dir: &Path, top: Option<&str>, graph: &mut BTreeMap<String, BTreeSet<String>>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if path.is_dir() {
            collect(&path, Some(top.unwrap_or(&name)), graph);
            continue;
        }
        let Some(stem) = name.strip_suffix(".rs") else {
            continue;
        };
        if top.is_none() && stem == "mod" {
            continue;
        }
        let module = top.unwrap_or(stem).to_string();
        let src = strip_comments(&fs::read_to_string(&path).unwrap());
        let mut uses = names_after(&src, "crate::sim::");
        if top.is_none() {
            uses.extend(names_after(&src, "super::"));
        }
        uses.remove(&module);
        graph.entry(module).or_default().extend(uses);
    }
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let mut g = BTreeMap::new();
    collect(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src/sim"),
        None,
        &mut g,
    );
    // Names that are not modules (re-exports at the root such as `Model`) are not edges.
    let modules: BTreeSet<String> = g.keys().cloned().collect();
    for uses in g.values_mut() {
        uses.retain(|u| modules.contains(u));
    }
    g
}

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|(_, mods)| mods.contains(&module))
}

#[test]
fn the_reader_sees_the_known_edges() {
    let g = graph();
    assert!(g["plant"].contains("scenario"), "{:?}", g["plant"]);
    assert!(g["run"].contains("integrator"), "{:?}", g["run"]);
    assert!(g["road"].contains("iso8608"), "{:?}", g["road"]);
    assert!(g["scenario"].contains("damper"), "{:?}", g["scenario"]);
}

#[test]
fn every_module_has_a_layer() {
    for m in graph().keys() {
        assert!(
            layer_of(m).is_some(),
            "src/sim/{m} is in no layer of this test (and of the README's architecture note)"
        );
    }
}

#[test]
fn dependencies_point_down_the_layers() {
    for (m, uses) in graph() {
        let own = layer_of(&m).unwrap_or(usize::MAX);
        for u in uses {
            let theirs = layer_of(&u).unwrap_or(usize::MAX);
            assert!(
                theirs <= own,
                "{m} ({}) uses {u} ({}), a higher layer",
                LAYERS[own].0,
                LAYERS[theirs].0
            );
        }
    }
}

#[test]
fn the_module_graph_has_no_cycle() {
    let g = graph();
    // Kahn's algorithm: repeatedly remove modules that use no remaining module.
    let mut left: BTreeMap<String, BTreeSet<String>> = g.clone();
    while !left.is_empty() {
        let free: Vec<String> = left
            .iter()
            .filter(|(_, uses)| uses.iter().all(|u| !left.contains_key(u)))
            .map(|(m, _)| m.clone())
            .collect();
        assert!(!free.is_empty(), "a cycle among {:?}", left.keys());
        for m in free {
            left.remove(&m);
        }
    }
}
