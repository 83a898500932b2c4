//! What the `oxotica` subcommands do; `main.rs` only parses the command line and dispatches.

pub mod bench;
pub mod bench_collision;
pub mod bench_ik;
pub mod bench_trajectory;
pub mod experiments;
pub mod jacobians;
pub mod kinematics;
pub mod plugins;
pub mod solve;
pub mod view;

/// Prints one block of output; a closed pipe (`oxotica plugins | head`) ends quietly.
pub fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{text}")
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        eprintln!("error: cannot write output: {e}");
        std::process::exit(1);
    }
}

/// Writes a file; the error names it.
pub fn write_file(path: &std::path::Path, contents: impl AsRef<[u8]>) -> anyhow::Result<()> {
    std::fs::write(path, contents).map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))
}

/// Creates a folder and its parents; the error names it.
pub fn create_dir(path: &std::path::Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(path).map_err(|e| anyhow::anyhow!("cannot create '{}': {e}", path.display()))
}

/// A count flag in `MIN..=MAX` (clap reports anything else, naming the flag): counts decide
/// allocations and run times, so each has a stated ceiling instead of running out of memory or
/// for days.
pub fn count<const MIN: usize, const MAX: usize>(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(n) if (MIN..=MAX).contains(&n) => Ok(n),
        Ok(_) => Err(format!("must be in {MIN}..={MAX}")),
        Err(e) => Err(e.to_string()),
    }
}

/// A duration flag, seconds: positive, finite, at most an hour.
pub fn seconds(text: &str) -> Result<f64, String> {
    const MAX_SECONDS: f64 = 3600.0;
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= MAX_SECONDS => Ok(v),
        Ok(_) => Err(format!("must be a positive number of seconds, at most {MAX_SECONDS}")),
        Err(e) => Err(e.to_string()),
    }
}
