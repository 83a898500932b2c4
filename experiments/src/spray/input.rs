//! The human input of the spraying scenario: read from a file, or the bundled path generated.

use std::path::Path;

use anyhow::{Context, Result, bail};

/// Reads the human input: CSV rows `a,b` (a header line is allowed), or, for a `.json` file, an
/// array of `[a, b]` points.
pub fn read_input(file: &Path) -> Result<Vec<Vec<f64>>> {
    let text =
        oxotica_core::files::read_text(file).with_context(|| format!("cannot read input '{}'", file.display()))?;
    parse_input(&text, file)
}

/// [`read_input`] of text already read; `file` names it in errors and its extension picks
/// the format.
pub fn parse_input(text: &str, file: &Path) -> Result<Vec<Vec<f64>>> {
    if file.extension().is_some_and(|e| e == "json") {
        let points: Vec<[f64; 2]> = serde_json::from_str(text)
            .with_context(|| format!("'{}' must hold a JSON array of [a, b] points", file.display()))?;
        if let Some(i) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            bail!("'{}': point {i} is not finite", file.display());
        }
        if points.is_empty() {
            bail!("'{}' holds no input point", file.display());
        }
        return Ok(points.into_iter().map(|p| p.to_vec()).collect());
    }
    crate::files::parse_csv_rows(text, file, 2, "a,b")
}

/// Human input points as the CSV [`read_input`] reads (`a,b` per line, micrometres).
pub fn input_csv<'a>(points: impl IntoIterator<Item = &'a [f64]>) -> String {
    let mut text = String::from("a,b\n");
    for p in points {
        text += &format!("{:.6},{:.6}\n", p[0], p[1]);
    }
    text
}

/// The bundled human path, deterministic, shaped like the paper's Fig. 5: a coarse serpentine
/// whose strokes are too close together (two pairs much too close) and stop short of the top of
/// the target area, wobbling like a hand, then a diagonal stroke back across all of them;
/// `count` points equally spaced along it. Tracked directly it over-sprays the middle and leaves
/// the top bare (the paper's Fig. 6a).
pub fn generate_path(count: usize) -> Vec<Vec<f64>> {
    let strokes = [0.12, 0.19, 0.24, 0.33, 0.40, 0.44, 0.52];
    let (left, right) = (0.12, 0.88);
    // A dense polyline first, then resampled by arc length.
    let mut dense: Vec<[f64; 2]> = Vec::new();
    for (i, &b) in strokes.iter().enumerate() {
        let (from, to) = if i % 2 == 0 { (left, right) } else { (right, left) };
        for k in 0..=200 {
            let a = from + (to - from) * k as f64 / 200.0;
            dense.push([a, b + 0.012 * (2.0 * std::f64::consts::PI * a / 0.31 + i as f64).sin()]);
        }
    }
    let (start, end) = (*dense.last().expect("strokes"), [0.2, 0.14]);
    for k in 1..=300 {
        let s = k as f64 / 300.0;
        dense.push([start[0] + (end[0] - start[0]) * s, start[1] + (end[1] - start[1]) * s + 0.02 * (9.0 * s).sin()]);
    }
    resample(&dense, count)
}

fn resample(polyline: &[[f64; 2]], count: usize) -> Vec<Vec<f64>> {
    let mut length = vec![0.0];
    for w in polyline.windows(2) {
        let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        length.push(length.last().expect("non-empty") + d);
    }
    let total = *length.last().expect("non-empty");
    let mut out = Vec::with_capacity(count);
    let mut segment = 0;
    for i in 0..count {
        let s = total * i as f64 / (count - 1).max(1) as f64;
        while segment + 2 < length.len() && length[segment + 1] < s {
            segment += 1;
        }
        let span = (length[segment + 1] - length[segment]).max(1e-12);
        let f = ((s - length[segment]) / span).clamp(0.0, 1.0);
        let (p, q) = (polyline[segment], polyline[segment + 1]);
        out.push(vec![p[0] + (q[0] - p[0]) * f, p[1] + (q[1] - p[1]) * f]);
    }
    out
}
