//! The core calls its elementary functions through `mrarm_core::numerics::math` (the `libm` crate), never the
//! standard library's `f64::sin`, `exp`, `powf`, ..., which call the platform's C library on
//! native and differ from wasm's in the last bits (docs/robustness.md, "Native = wasm"). This
//! reads the sources of `crates/mrarm-core` and names every such call; `scripts/wasm-check` shows the
//! effect on every preset's output.

use std::path::Path;

/// The `f64` methods whose results are not exactly rounded, and so differ between C libraries.
const STD_FUNCTIONS: &[&str] = &[
    "sin", "cos", "sin_cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "asinh", "acosh", "atanh", "exp", "exp2", "exp_m1", "ln", "log", "log2", "log10", "ln_1p",
    "powf", "cbrt", "hypot",
];

fn sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn the_core_uses_no_platform_elementary_functions() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/mrarm-core/src");
    let mut files = Vec::new();
    sources(&root, &mut files);
    files.sort();
    let mut found = Vec::new();
    for f in &files {
        if f.ends_with("math.rs") {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for name in STD_FUNCTIONS {
                if code.contains(&format!(".{name}(")) {
                    found.push(format!("{}:{}: .{name}(", f.display(), i + 1));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "use mrarm_core::numerics::math::Libm (x.lsin() for x.sin(), ...) instead:\n{}",
        found.join("\n")
    );
    assert!(files.len() > 30, "only {} sources found", files.len());
}
