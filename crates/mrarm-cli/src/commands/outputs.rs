//! `mrarm outputs`: every output column and summary metric from the output registries, as a
//! table, JSON or the Markdown of docs/outputs.md.

use mrarm_core::error::SimResult;
use mrarm_core::run::output_docs;

/// Options of `mrarm outputs`.
#[derive(clap::Args, Debug)]
pub struct OutputsArgs {
    /// Print a JSON array of objects with table, name, unit and meaning.
    #[arg(long, conflicts_with = "markdown")]
    pub json: bool,
    /// Print docs/outputs.md (`mrarm outputs --markdown > docs/outputs.md` regenerates it).
    #[arg(long)]
    pub markdown: bool,
}

/// Prints the outputs.
pub fn run(a: &OutputsArgs) -> SimResult<()> {
    if a.markdown {
        print!("{}", output_docs::markdown());
        return Ok(());
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&output_docs::to_json()).unwrap_or_else(|_| "[]".into())
        );
        return Ok(());
    }
    let all = output_docs::all();
    let rows: Vec<[&str; 4]> = all
        .iter()
        .map(|o| [o.table, o.name.as_str(), o.unit, o.meaning.as_str()])
        .collect();
    crate::table::print_aligned(&["table", "name", "unit", "meaning"], &rows);
    Ok(())
}
