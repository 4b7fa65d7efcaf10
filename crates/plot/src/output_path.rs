//! The rules every output path follows: it is not, and does not contain, an input; temporary
//! names are fresh (an existing file is never reused); a single output file replaces only a
//! regular file, never a device, a FIFO, a directory or a symbolic link.

use std::path::{Path, PathBuf};

use crate::PlotError;

/// `path` made absolute without requiring it to exist: the longest existing ancestor is
/// canonicalised (symbolic links resolved) and the rest appended.
fn resolved(path: &Path) -> PathBuf {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .map(|d| d.join(path))
            .unwrap_or_else(|_| path.to_path_buf())
    };
    // `.` and `..` lexically first, so that `new/../data` names `data` even while `new` does
    // not exist.
    let mut lexical = PathBuf::new();
    for part in absolute.components() {
        match part {
            std::path::Component::ParentDir => {
                lexical.pop();
            }
            std::path::Component::CurDir => {}
            other => lexical.push(other),
        }
    }
    let absolute = lexical;
    let mut head = absolute.clone();
    let mut tail = Vec::new();
    loop {
        if let Ok(c) = head.canonicalize() {
            return tail
                .iter()
                .rev()
                .fold(c, |acc: PathBuf, part| acc.join(part));
        }
        match (head.file_name().map(|n| n.to_os_string()), head.parent()) {
            (Some(name), Some(parent)) => {
                tail.push(name);
                head = parent.to_path_buf();
            }
            _ => return absolute,
        }
    }
}

/// Refuses `target` when it is one of `inputs` or an ancestor of one (inputs that do not
/// exist are skipped).
pub(crate) fn refuse_inputs(target: &Path, inputs: &[&Path]) -> Result<(), PlotError> {
    let out = resolved(target);
    for input in inputs {
        let Ok(input_path) = input.canonicalize() else {
            continue;
        };
        if input_path == out || input_path.starts_with(&out) {
            return Err(PlotError::OutputRefused {
                path: target.to_path_buf(),
                reason: format!(
                    "{} input {}; write the output elsewhere",
                    if input_path == out {
                        "is the"
                    } else {
                        "contains the"
                    },
                    input.display()
                ),
            });
        }
    }
    Ok(())
}

/// Creates `<parent>/.<name>.<tag>-<pid>-<n>` with `create`, for the first `n` whose path
/// `create` can make anew (it must fail with `AlreadyExists` on an existing path, as
/// `create_dir`, `rename` onto a non-empty directory name and `create_new` do).
pub(crate) fn unique_sibling(
    parent: &Path,
    name: &str,
    tag: &str,
    mut create: impl FnMut(&Path) -> std::io::Result<()>,
) -> Result<PathBuf, PlotError> {
    let pid = std::process::id();
    for n in 0..10_000u32 {
        let candidate = parent.join(format!(".{name}.{tag}-{pid}-{n}"));
        if std::fs::symlink_metadata(&candidate).is_ok() {
            continue;
        }
        match create(&candidate) {
            Ok(()) => return Ok(candidate),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(PlotError::io("creating", &candidate)(e)),
        }
    }
    Err(PlotError::OutputRefused {
        path: parent.join(name),
        reason: "no free temporary name beside it".to_owned(),
    })
}

/// Writes `bytes` to `path` atomically: into a fresh temporary sibling (created with
/// `create_new`, so no existing file is reused), then renamed over `path`. A failure never
/// leaves a half-written file and never touches an existing one.
///
/// # Errors
/// [`PlotError::OutputRefused`] when `path` is one of `inputs` (or holds one), or exists and
/// is not a regular file (a directory, a symbolic link, a device or a FIFO);
/// [`PlotError::Io`] when writing fails.
pub fn write_file_atomically(path: &Path, bytes: &[u8], inputs: &[&Path]) -> Result<(), PlotError> {
    use std::io::Write as _;
    refuse_inputs(path, inputs)?;
    let name = path
        .file_name()
        .ok_or_else(|| PlotError::OutputRefused {
            path: path.to_path_buf(),
            reason: "not a file name".to_owned(),
        })?
        .to_string_lossy()
        .into_owned();
    match std::fs::symlink_metadata(path) {
        Ok(m) if !m.file_type().is_file() => {
            return Err(PlotError::OutputRefused {
                path: path.to_path_buf(),
                reason: "exists and is not a regular file (a directory, link, device or FIFO); \
                         give a new path"
                    .to_owned(),
            });
        }
        Ok(_) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(PlotError::io("reading", path)(e)),
    }
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut file = None;
    let tmp = unique_sibling(parent, &name, "partial", |p| {
        file = Some(
            std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(p)?,
        );
        Ok(())
    })?;
    let written = file
        .take()
        .ok_or_else(|| std::io::Error::other("temporary file not opened"))
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()));
    if let Err(e) = written.and_then(|()| std::fs::rename(&tmp, path)) {
        let _ = std::fs::remove_file(&tmp);
        return Err(PlotError::io("writing", path)(e));
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A fresh, empty scratch directory for one test.
    pub(crate) fn scratch(tag: &str) -> PathBuf {
        let root = std::env::temp_dir().join(format!("pararoll-plot-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(&root).unwrap();
        root
    }

    #[test]
    fn a_file_is_written_and_replaced_whole() {
        let root = scratch("write");
        let path = root.join("slice.csv");
        write_file_atomically(&path, b"one", &[]).unwrap();
        write_file_atomically(&path, b"two", &[]).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(
            std::fs::read_dir(&root).unwrap().count(),
            1,
            "no temporary left"
        );
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn an_input_a_directory_and_a_device_are_refused() {
        let root = scratch("refuse");
        let mesh = root.join("hull.stl");
        std::fs::write(&mesh, "solid").unwrap();
        let e = write_file_atomically(&mesh, b"x", &[&mesh])
            .unwrap_err()
            .to_string();
        assert!(e.contains("input"), "{e}");
        assert_eq!(std::fs::read_to_string(&mesh).unwrap(), "solid");
        let e = write_file_atomically(&root, b"x", &[])
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a regular file"), "{e}");
        #[cfg(unix)]
        {
            let e = write_file_atomically(Path::new("/dev/full"), b"x", &[])
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a regular file"), "{e}");
            let link = root.join("link.csv");
            std::os::unix::fs::symlink(&mesh, &link).unwrap();
            let e = write_file_atomically(&link, b"x", &[])
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a regular file"), "{e}");
            assert_eq!(std::fs::read_to_string(&mesh).unwrap(), "solid");
        }
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn the_users_partial_file_is_not_used_as_the_temporary() {
        let root = scratch("partial");
        let keep = root.join("keep.partial");
        std::fs::write(&keep, "mine").unwrap();
        let squatter = root.join(format!(".keep.csv.partial-{}-0", std::process::id()));
        std::fs::write(&squatter, "mine too").unwrap();
        write_file_atomically(&root.join("keep.csv"), b"out", &[]).unwrap();
        assert_eq!(std::fs::read_to_string(&keep).unwrap(), "mine");
        assert_eq!(std::fs::read_to_string(&squatter).unwrap(), "mine too");
        assert_eq!(
            std::fs::read_to_string(root.join("keep.csv")).unwrap(),
            "out"
        );
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn relative_and_not_yet_existing_paths_resolve() {
        let root = scratch("resolve");
        let deep = root.join("a").join("b");
        assert_eq!(
            resolved(&deep),
            root.canonicalize().unwrap().join("a").join("b")
        );
        // Through a directory that does not exist yet and back out of it.
        let data = root.join("data");
        std::fs::create_dir(&data).unwrap();
        let roundabout = root.join("new").join("..").join("data");
        assert_eq!(resolved(&roundabout), data.canonicalize().unwrap());
        let e = refuse_inputs(&roundabout, &[&data])
            .unwrap_err()
            .to_string();
        assert!(e.contains("is the input"), "{e}");
        let _ = std::fs::remove_dir_all(root);
    }
}
