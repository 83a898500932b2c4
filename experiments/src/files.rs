//! Reading the experiments' input files.

use std::path::Path;

use anyhow::{Context, Result, bail};
use oxotica_core::ParamError;

/// CSV rows of `columns` finite numbers (`header` names them in errors); a first line with
/// letters is a header and is skipped, as are blank and `#` lines.
pub fn read_csv_rows(file: &Path, columns: usize, header: &str) -> Result<Vec<Vec<f64>>> {
    let text = oxotica_core::files::read_text(file).with_context(|| format!("cannot read '{}'", file.display()))?;
    parse_csv_rows(&text, file, columns, header)
}

/// [`read_csv_rows`] of text already read; `file` names it in errors.
pub fn parse_csv_rows(text: &str, file: &Path, columns: usize, header: &str) -> Result<Vec<Vec<f64>>> {
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || (n == 0 && line.chars().any(|c| c.is_alphabetic())) {
            continue;
        }
        let values: Option<Vec<f64>> = line.split(',').map(|v| v.trim().parse::<f64>().ok()).collect();
        match values {
            Some(values) if values.len() == columns && values.iter().all(|v| v.is_finite()) => rows.push(values),
            _ => bail!("{}:{}: expected {columns} finite numbers '{header}', got '{line}'", file.display(), n + 1),
        }
    }
    if rows.is_empty() {
        bail!("'{}' holds no row", file.display());
    }
    Ok(rows)
}

/// Names of modes become file names (`<mode>_cycles.json`): letters, digits, `_` and `-` only,
/// each name once, at least one mode.
pub fn check_mode_names<'a>(names: impl Iterator<Item = &'a str>) -> Result<(), ParamError> {
    let mut seen = Vec::new();
    for (i, name) in names.enumerate() {
        let safe = !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !safe {
            return Err(ParamError::at(
                format!("modes[{i}].name"),
                format!("'{name}' must be letters, digits, _ or - (it names files)"),
            ));
        }
        if seen.contains(&name) {
            return Err(ParamError::at(format!("modes[{i}].name"), format!("mode '{name}' is given twice")));
        }
        seen.push(name);
    }
    if seen.is_empty() {
        return Err(ParamError::at("modes", "give at least one mode"));
    }
    Ok(())
}

/// A scenario file's value error: `file: key: what`.
pub fn in_file(file: &Path) -> impl Fn(ParamError) -> anyhow::Error + '_ {
    move |e| anyhow::anyhow!("{}: {e}", file.display())
}
