//! Reading a user's input file: a regular file of bounded size only, so that a path naming
//! `/dev/zero`, a FIFO or a folder is an error instead of a read that never ends or fills
//! the memory. Writing an output whole or not at all ([`write_atomically`]).

use std::io::{Error, ErrorKind, Read};
use std::path::Path;

/// The largest input file read, bytes (URDFs, configs, meshes, inputs): 1 GiB.
pub const MAX_FILE_BYTES: u64 = 1 << 30;

/// The file's bytes, if it is a regular file of at most [`MAX_FILE_BYTES`].
pub fn read_bytes(path: &Path) -> std::io::Result<Vec<u8>> {
    // Checked before opening: opening a FIFO blocks until someone writes to it.
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(Error::new(ErrorKind::InvalidInput, "not a regular file"));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("{} bytes; input files are at most {MAX_FILE_BYTES} bytes", meta.len()),
        ));
    }
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // Bounded even if the file grows while it is read.
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(Error::new(ErrorKind::InvalidInput, "the file grew past the input size limit while read"));
    }
    Ok(bytes)
}

/// Writes `contents` to `path` whole or not at all: to a temporary file beside it, flushed to
/// disk, then renamed over `path` (a rename within a folder is atomic). A crash, a full disk or
/// Ctrl-C midway leaves the old file as it was and no half-written one.
pub fn write_atomically(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let name = path.file_name().ok_or_else(|| Error::new(ErrorKind::InvalidInput, "not a file name"))?;
    let mut partial_name = std::ffi::OsString::from(".");
    partial_name.push(name);
    partial_name.push(format!(".{}.partial", std::process::id()));
    let partial = path.with_file_name(partial_name);
    let written = (|| {
        let mut file = std::fs::File::create(&partial)?;
        file.write_all(contents)?;
        file.sync_all()?;
        std::fs::rename(&partial, path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    written
}

/// [`write_atomically`] for what a function writes to a path of its own (a plotting back end):
/// it writes to a temporary path beside `path` and that is renamed over `path` if it succeeds.
pub fn write_through<T, E: From<std::io::Error>>(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<T, E>,
) -> Result<T, E> {
    let name = path.file_name().ok_or_else(|| Error::new(ErrorKind::InvalidInput, "not a file name"))?;
    // The extension kept last: back ends choose the format by it.
    let mut partial_name = std::ffi::OsString::from(format!(".partial-{}-", std::process::id()));
    partial_name.push(name);
    let partial = path.with_file_name(partial_name);
    match write(&partial) {
        Ok(value) => {
            std::fs::rename(&partial, path)?;
            Ok(value)
        }
        Err(e) => {
            let _ = std::fs::remove_file(&partial);
            Err(e)
        }
    }
}

/// The file's text, as [`read_bytes`], UTF-8.
pub fn read_text(path: &Path) -> std::io::Result<String> {
    String::from_utf8(read_bytes(path)?).map_err(|e| Error::new(ErrorKind::InvalidData, e.utf8_error()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_atomic_write_replaces_whole_or_leaves_the_old_file() {
        let folder = std::env::temp_dir().join(format!("oxotica-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        let path = folder.join("out.csv");
        write_atomically(&path, b"old").unwrap();
        write_atomically(&path, b"new contents").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new contents");
        // A failed write (into a folder that does not exist) leaves nothing behind.
        assert!(write_atomically(&folder.join("missing/out.csv"), b"x").is_err());
        // A writer that fails midway leaves the old file and no temporary one.
        let failed: Result<(), std::io::Error> = write_through(&path, |partial| {
            std::fs::write(partial, b"half")?;
            Err(Error::other("plotting failed"))
        });
        assert!(failed.is_err());
        assert_eq!(std::fs::read(&path).unwrap(), b"new contents");
        write_through(&path, |partial| std::fs::write(partial, b"plotted")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"plotted");
        let names: Vec<_> = std::fs::read_dir(&folder).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, vec![std::ffi::OsString::from("out.csv")], "no temporary file is left");
        std::fs::remove_dir_all(&folder).unwrap();
    }

    #[test]
    fn devices_and_folders_are_refused() {
        assert!(read_text(Path::new("/dev/zero")).unwrap_err().to_string().contains("not a regular file"));
        let fifo = std::env::temp_dir().join(format!("oxotica-fifo-{}", std::process::id()));
        if std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
            assert!(read_text(&fifo).unwrap_err().to_string().contains("not a regular file"));
            std::fs::remove_file(&fifo).ok();
        }
        assert!(read_text(Path::new(env!("CARGO_MANIFEST_DIR"))).is_err());
        assert!(
            read_text(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))).unwrap().contains("[package]")
        );
    }
}
