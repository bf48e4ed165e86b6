//! Plain aligned tables for the terminal.

/// Formats rows of `(label, value, unit)` as an aligned table.
pub fn format_table(title: &str, rows: &[(String, String, String)]) -> String {
    let w0 = rows.iter().map(|r| r.0.len()).max().unwrap_or(0);
    let w1 = rows.iter().map(|r| r.1.len()).max().unwrap_or(0);
    let mut out = format!("{title}\n");
    for (a, b, c) in rows {
        out.push_str(&format!("  {a:<w0$}  {b:>w1$}  {c}\n"));
    }
    out
}

/// Significant digits of the numbers in the command's tables (written by the core's
/// [`mrarm_core::numerics::format::significant`]).
pub const DIGITS: usize = 6;

/// Prints `rows` under `header` in columns as wide as their widest cell (the last column as it
/// is).
pub fn print_aligned<const N: usize>(header: &[&str; N], rows: &[[&str; N]]) {
    let mut w = [0usize; N];
    for r in std::iter::once(header).chain(rows.iter()) {
        for (i, c) in r.iter().enumerate() {
            w[i] = w[i].max(c.len());
        }
    }
    for r in std::iter::once(header).chain(rows.iter()) {
        let mut line = String::new();
        for (i, c) in r.iter().enumerate() {
            if i + 1 == N {
                line.push_str(c);
            } else {
                line.push_str(&format!("{c:<width$}  ", width = w[i]));
            }
        }
        println!("{}", line.trim_end());
    }
}
