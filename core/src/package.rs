//! Where a URDF's file names point: `package://NAME/rest` (ROS), `file://path`, absolute and
//! relative paths (relative to the URDF's folder).
//!
//! A package `NAME` is looked for in this order: the given search paths (a config's
//! `robot.package_paths`, the CLI's `--package-path`), the entries of `ROS_PACKAGE_PATH`, and
//! the folders above the URDF. In each folder `D` the candidates are `D/NAME/rest`, and
//! `D/rest` when `D` is the package itself (its name is `NAME`, or its `package.xml` names it).
//! The first file that exists wins; when none does, the error lists every place tried.

use std::path::{Path, PathBuf};

/// A file name that resolves to no existing file, or a `package://` name refused before any
/// search (one that would leave its package).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("'{filename}' {}", match .refused { Some(why) => format!("is refused: {why}"), None => format!("not found; searched: {}{}", searched_list(.searched), folders_note(.searched)) })]
pub struct Unresolved {
    pub filename: String,
    /// Every candidate path tried, in order.
    pub searched: Vec<PathBuf>,
    /// Why the name was refused without a search.
    pub refused: Option<&'static str>,
}

/// Why `package://name/inner` may not be looked for: a name that is no package's (empty, `.`,
/// `..`) or a path inside it that climbs out or starts anew (`..`, `/`, a drive).
fn escapes_package(name: &str, inner: &str) -> Option<&'static str> {
    use std::path::Component;
    if name.is_empty() || name == "." || name == ".." || name.contains('\\') {
        return Some("the package name must be a folder's name (not empty, '.' or '..')");
    }
    if inner.is_empty() {
        return Some("it names no file inside the package");
    }
    let inside = Path::new(inner).components().all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
    (!inside || inner.contains('\\')).then_some("its path must stay inside the package (no '..', no absolute part)")
}

/// The places searched that are folders, not files (a name that is a folder is no file).
fn folders_note(searched: &[PathBuf]) -> String {
    let folders: Vec<String> = searched.iter().filter(|p| p.is_dir()).map(|p| p.display().to_string()).collect();
    match folders.len() {
        0 => String::new(),
        _ => format!(" ({} is a folder, not a file)", folders.join(", ")),
    }
}

fn searched_list(searched: &[PathBuf]) -> String {
    if searched.is_empty() {
        return "(nowhere)".into();
    }
    searched.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
}

/// Resolves `filename` as a URDF at `urdf` names it, looking for packages in `search` first.
pub fn resolve(filename: &str, urdf: &Path, search: &[PathBuf]) -> Result<PathBuf, Unresolved> {
    let urdf_folder = urdf.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut searched = Vec::new();
    let mut found = |candidate: PathBuf| {
        let exists = candidate.is_file();
        searched.push(candidate.clone());
        exists.then_some(candidate)
    };
    let result = if let Some(rest) = filename.strip_prefix("package://") {
        let (name, inner) = rest.split_once('/').unwrap_or((rest, ""));
        if let Some(why) = escapes_package(name, inner) {
            return Err(Unresolved { filename: filename.to_string(), searched: Vec::new(), refused: Some(why) });
        }
        let ros = std::env::var_os("ROS_PACKAGE_PATH").map(|v| std::env::split_paths(&v).collect::<Vec<_>>());
        let above = urdf_folder.canonicalize().unwrap_or(urdf_folder.clone());
        let folders =
            search.iter().cloned().chain(ros.unwrap_or_default()).chain(above.ancestors().map(Path::to_path_buf));
        let mut hit = None;
        for folder in folders.filter(|f| !f.as_os_str().is_empty()) {
            if let Some(path) = found(folder.join(name).join(inner)) {
                hit = Some(path);
                break;
            }
            if is_package(&folder, name)
                && let Some(path) = found(folder.join(inner))
            {
                hit = Some(path);
                break;
            }
        }
        hit
    } else {
        let path = filename.strip_prefix("file://").unwrap_or(filename);
        let path = Path::new(path);
        found(if path.is_absolute() { path.to_path_buf() } else { urdf_folder.join(path) })
    };
    result.ok_or(Unresolved { filename: filename.to_string(), searched, refused: None })
}

/// Whether `folder` is the package `name`: it is called so, or its `package.xml` names it.
fn is_package(folder: &Path, name: &str) -> bool {
    if folder.file_name().is_some_and(|n| n == name) {
        return true;
    }
    let Ok(text) = std::fs::read_to_string(folder.join("package.xml")) else {
        return false;
    };
    crate::urdf_scan::check_depth(&text).is_ok()
        && roxmltree::Document::parse(&text).is_ok_and(|doc| {
            doc.root_element().children().any(|n| n.has_tag_name("name") && n.text().is_some_and(|t| t.trim() == name))
        })
}
