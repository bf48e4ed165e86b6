//! `mrarm keys`: every scenario key from the parameter registry, as a table, JSON or the
//! Markdown of docs/scenario.md.

use mrarm_core::error::SimResult;
use mrarm_core::scenario::registry::{self, Bound};

/// Options of `mrarm keys`.
#[derive(clap::Args, Debug)]
pub struct KeysArgs {
    /// Print a JSON array of objects with key, group, unit, kind, default, min, max (null where
    /// unbounded), min_open, max_open, choices, models, doc and ui.
    #[arg(long, conflicts_with = "markdown")]
    pub json: bool,
    /// Print docs/scenario.md (`mrarm keys --markdown > docs/scenario.md` regenerates it).
    #[arg(long)]
    pub markdown: bool,
    /// Only keys that start with this prefix (e.g. `arm.` or `damper1.`).
    pub prefix: Option<String>,
}

/// Prints the keys.
pub fn run(a: &KeysArgs) -> SimResult<()> {
    if a.markdown {
        print!("{}", registry::markdown());
        return Ok(());
    }
    let keep = |k: &str| a.prefix.as_deref().is_none_or(|p| k.starts_with(p));
    if a.json {
        let list: Vec<serde_json::Value> = registry::all()
            .iter()
            .filter(|p| keep(&p.key))
            .map(|p| p.to_json())
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&list).unwrap_or_else(|_| "[]".into())
        );
        return Ok(());
    }
    let rows: Vec<[String; 4]> = registry::all()
        .iter()
        .filter(|p| keep(&p.key))
        .map(|p| {
            let range = if !p.choices().is_empty() {
                p.choices().join(" | ")
            } else if matches!((p.info.min, p.info.max), (Bound::None, Bound::None)) {
                String::new()
            } else {
                p.range_text()
            };
            let default = p
                .to_json()
                .get("default")
                .map(|d| d.to_string())
                .unwrap_or_default();
            [p.key.clone(), default, range, p.info.doc.to_string()]
        })
        .collect();
    let w: Vec<usize> = (0..3)
        .map(|i| rows.iter().map(|r| r[i].len()).max().unwrap_or(0))
        .collect();
    println!(
        "{:w0$}  {:w1$}  {:w2$}  meaning",
        "key",
        "default",
        "range",
        w0 = w[0],
        w1 = w[1],
        w2 = w[2]
    );
    for r in rows {
        println!(
            "{:w0$}  {:w1$}  {:w2$}  {}",
            r[0],
            r[1],
            r[2],
            r[3],
            w0 = w[0],
            w1 = w[1],
            w2 = w[2]
        );
    }
    Ok(())
}
