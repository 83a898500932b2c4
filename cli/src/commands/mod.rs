//! What the `oxotica` subcommands do; `main.rs` only parses the command line and dispatches.

pub mod bench;
pub mod bench_collision;
pub mod bench_ik;
pub mod experiments;
pub mod jacobians;
pub mod kinematics;
pub mod plugins;
pub mod solve;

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

/// A count flag that must be at least 1 (clap reports anything else, naming the flag).
pub fn at_least_one(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(e.to_string()),
    }
}

/// A count flag that must be at least 2.
pub fn at_least_two(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(n) if n >= 2 => Ok(n),
        Ok(_) => Err("must be at least 2".into()),
        Err(e) => Err(e.to_string()),
    }
}
