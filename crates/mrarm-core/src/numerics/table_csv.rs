//! Reading small numeric CSV tables (road profiles, measured motion) with errors that name the
//! file, the line and the value, and writing CSV text (the command line and the apps' exports).

use crate::error::{SimError, SimResult};

/// A numeric table: named columns of equal length.
#[derive(Clone, Debug, PartialEq)]
pub struct NumTable {
    /// Column names from the header, trimmed.
    pub names: Vec<String>,
    /// `columns[j][i]`: value of column j in data row i.
    pub columns: Vec<Vec<f64>>,
    /// `lines[i]`: the file's 1-based line of data row i (comment lines counted).
    pub lines: Vec<usize>,
}

impl NumTable {
    /// Index of the column `name`, if present.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The column `name`, or an error naming the file and the columns found.
    pub fn column(&self, file: &str, name: &str) -> SimResult<&[f64]> {
        self.index(name)
            .map(|j| self.columns[j].as_slice())
            .ok_or_else(|| SimError::Data {
                file: file.to_string(),
                line: Some(1),
                message: format!(
                    "missing column `{name}` (header has: {})",
                    self.names.join(",")
                ),
            })
    }

    /// The column `name`, which must increase strictly (an abscissa); the error names the
    /// file's line of the first offending row.
    pub fn increasing(&self, file: &str, name: &str) -> SimResult<&[f64]> {
        let values = self.column(file, name)?;
        for i in 1..values.len() {
            if values[i] <= values[i - 1] {
                return Err(SimError::Data {
                    file: file.to_string(),
                    line: self.lines.get(i).copied(),
                    message: format!(
                        "column `{name}` must increase strictly: {} follows {}",
                        values[i],
                        values[i - 1]
                    ),
                });
            }
        }
        Ok(values)
    }

    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }
}

/// Parses CSV text with a header line; every field must be a finite number. Lines starting with
/// `#` are comments.
pub fn parse_numeric_csv(text: &str, file: &str) -> SimResult<NumTable> {
    let err = |line: Option<usize>, message: String| SimError::Data {
        file: file.to_string(),
        line,
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(false)
        .from_reader(text.as_bytes());
    let names: Vec<String> = reader
        .headers()
        .map_err(|e| err(Some(1), format!("unreadable header: {e}")))?
        .iter()
        .map(|s| s.trim().to_string())
        .collect();
    if names.iter().all(|n| n.is_empty()) {
        return Err(err(Some(1), "the file is empty or has no header".into()));
    }
    let mut columns = vec![Vec::new(); names.len()];
    let mut lines = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map(|p| p.line() as usize);
            err(line, format!("malformed row: {e}"))
        })?;
        let line = record.position().map(|p| p.line() as usize);
        for (j, field) in record.iter().enumerate() {
            let v: f64 = field.parse().map_err(|_| {
                err(
                    line,
                    format!("`{field}` in column `{}` is not a number", names[j]),
                )
            })?;
            if !v.is_finite() {
                return Err(err(
                    line,
                    format!("`{field}` in column `{}` is not finite", names[j]),
                ));
            }
            columns[j].push(v);
        }
        lines.push(line.unwrap_or(0));
    }
    Ok(NumTable {
        names,
        columns,
        lines,
    })
}

/// CSV text written with the `csv` crate: the header, then one row per value list (numbers in
/// Rust's shortest round-trip form, so reading them back gives the same bits).
pub fn csv_text<H, R>(header: &[H], rows: impl IntoIterator<Item = R>) -> String
where
    H: AsRef<str>,
    R: IntoIterator<Item = f64>,
{
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(header.iter().map(|h| h.as_ref()));
    let mut field = String::new();
    for row in rows {
        for v in row {
            use std::fmt::Write as _;
            field.clear();
            let _ = write!(field, "{v}");
            let _ = w.write_field(&field);
        }
        let _ = w.write_record(None::<&[u8]>);
    }
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}
