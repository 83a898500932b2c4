//! The paper's experiments as scenarios, and what their files have in common.

pub mod grasp;
pub mod spray;

use std::path::Path;

use anyhow::{Context, Result, bail};
use serde::de::DeserializeOwned;

/// A scenario file; errors name the file and the YAML path.
pub fn read_yaml<T: DeserializeOwned>(file: &Path) -> Result<T> {
    let text = std::fs::read_to_string(file).with_context(|| format!("cannot read '{}'", file.display()))?;
    let document = serde_yaml_ng::Deserializer::from_str(&text);
    serde_path_to_error::deserialize(document).map_err(|e| {
        let path = e.path().to_string();
        anyhow::anyhow!("{}: {path}: {}", file.display(), e.into_inner())
    })
}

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

/// Mean and (population) standard deviation.
pub fn mean_sd(values: &[f64]) -> (f64, f64) {
    let n = values.len().max(1) as f64;
    let mean = values.iter().sum::<f64>() / n;
    (mean, (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt())
}
