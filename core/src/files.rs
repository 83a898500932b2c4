//! Reading a user's input file: a regular file of bounded size only, so that a path naming
//! `/dev/zero`, a FIFO or a folder is an error instead of a read that never ends or fills
//! the memory.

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

/// The file's text, as [`read_bytes`], UTF-8.
pub fn read_text(path: &Path) -> std::io::Result<String> {
    String::from_utf8(read_bytes(path)?).map_err(|e| Error::new(ErrorKind::InvalidData, e.utf8_error()))
}

#[cfg(test)]
mod tests {
    use super::*;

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
