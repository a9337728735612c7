//! Looking names up as glman on Windows does, the same way on disk and in
//! memory.

use std::path::{Path, PathBuf};

use shadelab_files::{DiskFiles, FileSource, Found, MemoryFiles, read_text};

fn course() -> MemoryFiles {
    MemoryFiles::new()
        .with("course/scene.glib", "Vertex shaders/light.vert\n")
        .with("course/Shaders/Light.vert", "void main() {}\n")
        .with("course/tex/wood.bmp", [1u8, 2, 3])
}

#[test]
fn an_exact_name_is_found_without_a_note() {
    let files = course();
    let found = files.find(Path::new("course"), "tex/wood.bmp");
    assert_eq!(found, Found { path: PathBuf::from("course/tex/wood.bmp"), note: None });
    assert_eq!(files.read(&found.path).unwrap(), [1, 2, 3]);
    assert_eq!(files.len(&found.path).unwrap(), 3);
}

#[test]
fn case_and_backslashes_are_forgiven_with_a_note() {
    let files = course();
    let found = files.find(Path::new("course"), "shaders\\light.vert");
    assert_eq!(found.path, Path::new("course/Shaders/Light.vert"));
    let note = found.note.unwrap();
    assert_eq!(
        note,
        "`shaders\\light.vert` found as `Shaders/Light.vert`, as Windows finds it \
         (`\\` separates folders, letter case differs)"
    );
    assert_eq!(read_text(&files, &found.path).unwrap(), "void main() {}\n");
}

#[test]
fn a_missing_name_comes_back_as_written() {
    let files = course();
    let found = files.find(Path::new("course"), "tex/oak.bmp");
    assert_eq!(found, Found { path: PathBuf::from("course/tex/oak.bmp"), note: None });
    assert_eq!(files.read(&found.path).unwrap_err().kind(), std::io::ErrorKind::NotFound);
}

#[test]
fn memory_paths_resolve_dots_and_list_folders() {
    let files = course();
    assert!(files.is_file(Path::new("course/./tex/../scene.glib")));
    let mut names = files.list(Path::new("course")).unwrap();
    names.sort();
    assert_eq!(names, ["Shaders", "scene.glib", "tex"]);
    assert!(files.list(Path::new("nowhere")).is_err());
    assert_eq!(files.read(Path::new("course/tex")).unwrap_err().kind(), std::io::ErrorKind::IsADirectory);
}

#[test]
fn the_disk_finds_what_memory_finds() {
    let dir = shadelab_testkit::scratch!("files-source", "disk");
    std::fs::create_dir_all(dir.join("Shaders")).unwrap();
    std::fs::write(dir.join("Shaders/Light.vert"), "void main() {}\n").unwrap();
    let found = DiskFiles.find(&dir, "shaders\\LIGHT.VERT");
    assert_eq!(found.path, dir.join("Shaders/Light.vert"));
    assert!(found.note.is_some());
    assert_eq!(read_text(&DiskFiles, &found.path).unwrap(), "void main() {}\n");
}
