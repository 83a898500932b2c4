//! What the `oxotica` subcommands do; `main.rs` only parses the command line and dispatches.

pub mod bench;
pub mod bench_collision;
pub mod bench_dynamics;
pub mod bench_ik;
pub mod bench_instructions;
pub mod bench_motionbenchmaker;
pub mod bench_planning;
pub mod bench_trajectory;
pub mod experiments;
pub mod jacobians;
pub mod kinematics;
pub mod mpc;
pub mod plan;
pub mod plan_then_optimise;
pub mod plugins;
pub mod solve;
pub mod solve_shooting;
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

/// Writes a file whole or not at all ([`oxotica::model::files::write_atomically`]); the error
/// names it.
pub fn write_file(path: &std::path::Path, contents: impl AsRef<[u8]>) -> anyhow::Result<()> {
    oxotica::model::files::write_atomically(path, contents.as_ref())
        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))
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

/// Whether `a` and `b` are one file: the same path once links are resolved, or (on Unix) the
/// same device and inode (a hard link). A path that does not exist yet is no existing file.
pub fn same_file(a: &std::path::Path, b: &std::path::Path) -> bool {
    let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) else {
        // One of them is not there yet: the same name (a new output named twice) is one file.
        return a == b || matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y);
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        ma.dev() == mb.dev() && ma.ino() == mb.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (ma, mb);
        matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y)
    }
}

/// Refuses outputs that are one of the inputs or each other: `(flag, path)` pairs.
pub fn check_outputs(inputs: &[(&str, &std::path::Path)], outputs: &[(&str, &std::path::Path)]) -> anyhow::Result<()> {
    for (k, &(flag, out)) in outputs.iter().enumerate() {
        if let Some((what, _)) = inputs.iter().find(|(_, input)| same_file(out, input)) {
            anyhow::bail!("{flag} '{}' is the {what}: it would be overwritten", out.display());
        }
        if let Some((other, _)) = outputs[..k].iter().find(|(_, earlier)| same_file(out, earlier)) {
            anyhow::bail!("{flag} '{}' is also {other}: one file cannot hold both", out.display());
        }
    }
    Ok(())
}
