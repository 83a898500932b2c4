//! Reading the experiments' input files.

use std::path::Path;

use anyhow::{Context, Result, bail};

/// CSV rows of `columns` finite numbers (`header` names them in errors); a first line with
/// letters is a header and is skipped, as are blank and `#` lines.
pub fn read_csv_rows(file: &Path, columns: usize, header: &str) -> Result<Vec<Vec<f64>>> {
    let text = std::fs::read_to_string(file).with_context(|| format!("cannot read '{}'", file.display()))?;
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || (n == 0 && line.chars().any(|c| c.is_alphabetic())) {
            continue;
        }
        let values: Vec<f64> = line
            .split(',')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .with_context(|| format!("{}:{}: expected '{header}'", file.display(), n + 1))?;
        if values.len() != columns || !values.iter().all(|v| v.is_finite()) {
            bail!("{}:{}: expected {columns} finite numbers '{header}', got '{line}'", file.display(), n + 1);
        }
        rows.push(values);
    }
    if rows.is_empty() {
        bail!("'{}' holds no row", file.display());
    }
    Ok(rows)
}
