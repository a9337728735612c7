//! [`write_atomic`]: an output file written whole or not at all.

use std::path::Path;

/// Writes `bytes` to `path` atomically: into a new temporary file of a
/// unique name beside it (`tempfile`, so two writers never meet), synced,
/// given the mode of the file it replaces, then renamed over it, and the
/// folder synced, so that a crash or an interruption at any moment leaves
/// either the old file or the new one, never a half-written one (the
/// temporary is removed on failure). A new file gets the mode a plain
/// `create` gives it (0666 less the umask).
///
/// A symbolic link is written through (the file it names is replaced, the
/// link stays). A path that is not a regular file (a device such as
/// `/dev/stdout`, a pipe) is written to directly, as it cannot be replaced;
/// a folder is an error.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), crate::WriteError> {
    use std::io::Write as _;
    let error = |source: std::io::Error| crate::WriteError { path: path.to_path_buf(), source };
    let target = link_target(path).map_err(error)?;
    let replaced = match std::fs::metadata(&target) {
        Ok(m) if m.is_dir() => return Err(error(std::io::Error::other("it is a folder"))),
        Ok(m) if !m.is_file() => {
            let mut file = std::fs::OpenOptions::new().write(true).open(&target).map_err(error)?;
            return file.write_all(bytes).and_then(|()| file.flush()).map_err(error);
        }
        Ok(m) => Some(m.permissions()),
        Err(_) => None,
    };
    let dir = target.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = target.file_name().ok_or_else(|| error(std::io::Error::other("not a file name")))?;
    let prefix = format!(".{}.", name.to_string_lossy());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    // tempfile's own default is 0600; ask for what the file would get.
    #[cfg(unix)]
    builder.permissions(replaced.clone().unwrap_or_else(|| std::os::unix::fs::PermissionsExt::from_mode(0o666)));
    let mut temporary = builder.tempfile_in(dir).map_err(error)?;
    temporary.write_all(bytes).and_then(|()| temporary.as_file().sync_all()).map_err(error)?;
    if let Some(permissions) = replaced {
        // The requested mode was narrowed by the umask: give the exact one.
        temporary.as_file().set_permissions(permissions).map_err(error)?;
    }
    temporary.persist(&target).map_err(|e| error(e.error))?;
    sync_folder(dir).map_err(error)
}

/// Makes a rename in `dir` durable (POSIX: the folder entry is data of the
/// folder). Elsewhere the rename is already durable when it returns.
fn sync_folder(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        std::fs::File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// The file `path` names after following symbolic links (which need not
/// exist yet); `path` itself when it is no link.
fn link_target(path: &Path) -> std::io::Result<std::path::PathBuf> {
    let mut target = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&target) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&target)?;
                target = match target.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            _ => return Ok(target),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}
