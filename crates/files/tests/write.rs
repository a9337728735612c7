//! Writing output files: atomically over a regular file, through a
//! symbolic link, directly into what cannot be replaced (a pipe), and never
//! over a folder.

use std::path::PathBuf;

use shadelab_files::{check_png_name, write_atomic};

fn scratch(name: &str) -> PathBuf {
    shadelab_testkit::scratch!("files-write", name)
}

#[test]
fn a_regular_file_is_replaced_and_no_temporary_is_left() {
    let dir = scratch("regular");
    let path = dir.join("out.png");
    std::fs::write(&path, b"old").unwrap();
    write_atomic(&path, b"new").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"new");
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["out.png"]);
}

#[cfg(unix)]
#[test]
fn a_symbolic_link_is_written_through() {
    let dir = scratch("link");
    std::fs::create_dir(dir.join("real")).unwrap();
    std::os::unix::fs::symlink("real/target.png", dir.join("link.png")).unwrap();
    // The link's file does not exist yet, then it does.
    for bytes in [&b"first"[..], b"second"] {
        write_atomic(&dir.join("link.png"), bytes).unwrap();
        assert!(std::fs::symlink_metadata(dir.join("link.png")).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(dir.join("real/target.png")).unwrap(), bytes);
    }
}

#[cfg(unix)]
#[test]
fn a_pipe_is_written_into_not_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let dir = scratch("pipe");
    let fifo = dir.join("fifo");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    write_atomic(&fifo, b"through the pipe").unwrap();
    assert_eq!(reader.join().unwrap(), b"through the pipe");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "the pipe is still a pipe");
}

#[test]
fn a_folder_is_refused() {
    let dir = scratch("folder");
    let error = write_atomic(&dir, b"x").unwrap_err().to_string();
    assert!(error.contains("it is a folder"), "{error}");
    assert!(dir.is_dir());
}

#[test]
fn a_png_is_written_only_under_a_png_name() {
    let error = check_png_name(std::path::Path::new("out.jpg")).unwrap_err().to_string();
    assert!(error.contains("name the file .png, not .jpg"), "{error}");
    for fine in ["out.PNG", "out.png", "/dev/stdout"] {
        assert!(check_png_name(std::path::Path::new(fine)).is_ok(), "{fine}");
    }
}

#[cfg(unix)]
#[test]
fn a_replaced_file_keeps_its_mode_and_a_new_one_gets_the_umasks() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("mode");
    let path = dir.join("scene.glib");
    std::fs::write(&path, b"old").unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
    write_atomic(&path, b"new").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"new");
    assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o640);
    // A new file is created as File::create creates one.
    let plain = dir.join("plain");
    std::fs::write(&plain, b"x").unwrap();
    let fresh = dir.join("fresh.png");
    write_atomic(&fresh, b"x").unwrap();
    let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&fresh), mode(&plain));
}

#[cfg(unix)]
#[test]
fn a_write_into_a_read_only_folder_fails_clearly_and_leaves_the_file() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("read-only");
    let path = dir.join("out.png");
    std::fs::write(&path, b"old").unwrap();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root may write anywhere: then there is nothing to see.
    let probe = std::fs::File::create(dir.join("probe")).is_ok();
    let result = write_atomic(&path, b"new");
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
    if probe {
        eprintln!("SKIP: this user writes into read-only folders (root)");
        return;
    }
    let error = result.unwrap_err().to_string();
    assert!(error.contains("out.png"), "{error}");
    assert_eq!(std::fs::read(&path).unwrap(), b"old");
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["out.png"]);
}
