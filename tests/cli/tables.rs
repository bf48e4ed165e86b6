//! Result tables cannot go stale (issue 7, item 2): every table the README and the docs quote
//! between `<!-- report NAME -->` and `<!-- /report -->` is exactly what `mrarm report NAME`
//! prints now.

use mrarm_cli::commands::report::{table, TABLES};

fn committed(file: &str, name: &str) -> String {
    let path = format!("{}/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let open = format!("<!-- report {name} -->\n");
    let start = text
        .find(&open)
        .unwrap_or_else(|| panic!("{file} has no `{}` marker", open.trim()))
        + open.len();
    let end = text[start..]
        .find("<!-- /report -->")
        .unwrap_or_else(|| panic!("{file}: report {name} is not closed"))
        + start;
    text[start..end].to_string()
}

#[test]
fn committed_tables_are_what_report_prints() {
    let mut stale = vec![];
    for (name, file) in TABLES {
        let now = table(name).unwrap();
        if committed(file, name) != now {
            stale.push(format!(
                "{file}: table `{name}` differs from `mrarm report {name}`, which prints now:\n{now}"
            ));
        }
    }
    assert!(stale.is_empty(), "{}", stale.join("\n"));
}

#[test]
fn an_unknown_table_is_refused_with_the_list() {
    let e = table("nonsense").unwrap_err().to_string();
    assert!(
        e.contains("nonsense") && e.contains("paper") && e.contains("accuracy"),
        "{e}"
    );
}
