//! The bundled configs (scenarios, problems, robots, inputs), embedded in the binary so that
//! `oxotica spray` runs from any folder, and after `cargo install`.
//!
//! A command's default file is named as in the repository (`configs/scenarios/spray.yaml`).
//! [`resolve`] keeps a path that exists as the user gave it (relative to their folder: inside a
//! clone that is the clone's file, edits included); a `configs/...` path that does not exist is
//! the bundled file, written once into a cache folder (with the files it refers to beside it)
//! and read from there.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use include_dir::{Dir, include_dir};

static CONFIGS: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/../configs");

/// clap's value parser for an input file: [`resolve`]d (defaults go through it too).
pub fn parse(value: &str) -> Result<PathBuf, String> {
    resolve(Path::new(value)).map_err(|e| format!("{e:#}"))
}

/// `path` as given when it exists or is not a bundled name; else the bundled file's copy.
pub fn resolve(path: &Path) -> Result<PathBuf> {
    let Ok(inside) = path.strip_prefix("configs") else { return Ok(path.to_path_buf()) };
    if path.exists() || CONFIGS.get_entry(inside).is_none() {
        return Ok(path.to_path_buf()); // (a missing file's error then names the path given)
    }
    Ok(extract()?.join(inside))
}

/// Writes the bundled configs under the cache folder (files whose content differs only) and
/// returns that folder.
fn extract() -> Result<PathBuf> {
    let root = cache_folder().join(format!("bundled-configs-{}", env!("CARGO_PKG_VERSION")));
    write_dir(&CONFIGS, &root).with_context(|| format!("{}: cannot write the bundled configs", root.display()))?;
    Ok(root)
}

fn write_dir(dir: &Dir, root: &Path) -> std::io::Result<()> {
    fs::create_dir_all(root.join(dir.path()))?;
    for file in dir.files() {
        let target = root.join(file.path());
        if fs::read(&target).ok().as_deref() != Some(file.contents()) {
            // Written beside and renamed: a concurrent run never reads half a file.
            let partial = target.with_extension(format!("partial-{}", std::process::id()));
            fs::write(&partial, file.contents())?;
            fs::rename(&partial, &target)?;
        }
    }
    dir.dirs().try_for_each(|sub| write_dir(sub, root))
}

/// `$XDG_CACHE_HOME/oxotica`, `$HOME/.cache/oxotica`, or the temporary folder's.
fn cache_folder() -> PathBuf {
    let from = |var: &str| std::env::var_os(var).filter(|v| !v.is_empty()).map(PathBuf::from);
    from("XDG_CACHE_HOME")
        .or_else(|| from("HOME").map(|home| home.join(".cache")))
        .unwrap_or_else(std::env::temp_dir)
        .join("oxotica")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bundled_name_outside_the_repository_is_the_embedded_file() {
        let cache = std::env::temp_dir().join(format!("oxotica-bundled-test-{}", std::process::id()));
        // SAFETY: this test alone reads XDG_CACHE_HOME in this process's tests.
        unsafe { std::env::set_var("XDG_CACHE_HOME", &cache) };
        let missing = Path::new("configs/scenarios/no-such-scenario.yaml");
        assert_eq!(resolve(missing).unwrap(), missing, "an unknown name stays as given");
        let mine = Path::new("my/own/spray.yaml");
        assert_eq!(resolve(mine).unwrap(), mine, "a user's path stays relative to their folder");
        // The cwd of a test is the crate's folder, where configs/ does not exist.
        let resolved = resolve(Path::new("configs/scenarios/spray.yaml")).unwrap();
        assert!(resolved.starts_with(&cache), "{}", resolved.display());
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/scenarios/spray.yaml");
        assert_eq!(fs::read(&resolved).unwrap(), fs::read(repo).unwrap());
        // The files it names come along (the problem, the robot, the input path).
        assert!(resolved.parent().unwrap().join("../robots/kuka_lwr.urdf").exists());
        fs::remove_dir_all(&cache).unwrap();
    }
}
