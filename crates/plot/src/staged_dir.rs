//! An output directory written atomically and never at the cost of the user's files.
//!
//! Everything goes into a fresh sibling staging directory, which replaces the target only when
//! the run commits, so a failed run leaves the earlier output untouched (and a half-written one
//! never appears). The target is replaced only when this crate owns it: it does not exist, it
//! is an empty directory, or it is a directory an earlier run wrote, whose manifest
//! ([`MANIFEST_NAME`]) lists every entry it holds. Anything else is refused before any work:
//! a file, a symbolic link, a device, a directory holding a file no run wrote, and a target
//! that is, or contains, one of the run's inputs.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::PlotError;
use crate::output_path::{refuse_inputs, unique_sibling};

/// The manifest a committed output directory holds: one relative path per line, every file and
/// directory the run wrote. A later run replaces the directory only if nothing else is in it.
pub const MANIFEST_NAME: &str = ".pararoll-output";

/// A staging directory beside `target`, created empty under a name no other file has. Write
/// into [`StagedDir::path`], then call [`StagedDir::commit`]; dropped without a commit, it is
/// removed (it is the run's own).
#[derive(Debug)]
pub struct StagedDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl StagedDir {
    /// Checks that `target` may be written and that it is not, and does not contain, any of
    /// `inputs` (files the run reads; those that do not exist are skipped), then creates the
    /// staging directory `<parent>/.<name>.partial-<pid>-<n>`, with `n` chosen so that the name
    /// is new: an existing file is never reused or removed.
    ///
    /// # Errors
    /// [`PlotError::NotADirectoryName`] for a target such as `/` or `..`;
    /// [`PlotError::OutputRefused`] for a target that is an input or holds one, is not a
    /// directory (a file, a symbolic link, a device), or holds entries no earlier run wrote;
    /// [`PlotError::Io`] when the staging directory cannot be created.
    pub fn new(target: &Path, inputs: &[&Path]) -> Result<Self, PlotError> {
        // `link/` would follow the link: the components drop a trailing slash. `.` or
        // `dir/..` name their directory only once resolved.
        let normalised: PathBuf = target.components().collect();
        let target = normalised.as_path();
        let resolved;
        let target = if target.file_name().is_none() {
            resolved = target
                .canonicalize()
                .unwrap_or_else(|_| target.to_path_buf());
            resolved.as_path()
        } else {
            target
        };
        let name = target
            .file_name()
            .ok_or_else(|| PlotError::NotADirectoryName {
                path: target.to_path_buf(),
            })?
            .to_string_lossy()
            .into_owned();
        refuse_inputs(target, inputs)?;
        check_replaceable(target)?;
        let parent = target
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent).map_err(PlotError::io("creating", parent))?;
        let staging = unique_sibling(parent, &name, "partial", |p| std::fs::create_dir(p))?;
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            committed: false,
        })
    }

    /// Where to write.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// Writes the manifest and puts the staged output in place of the target:
    /// - no target: the staged directory is renamed to it;
    /// - an empty directory (the user's, e.g. a mounted volume): the staged entries are moved
    ///   into it, so the directory itself, its owner and its mode stay;
    /// - an earlier run's output (checked again: nothing in it beyond its manifest): it is
    ///   renamed to a fresh sibling name, the staged one renamed into place, and the old one
    ///   removed only if it still holds nothing beyond its manifest (else it is kept, and
    ///   said so).
    ///
    /// Whatever fails, the run's output is never thrown away: the error names the staging
    /// directory that holds it.
    ///
    /// # Errors
    /// [`PlotError::OutputKept`], naming where this run's output is kept, around
    /// [`PlotError::OutputRefused`] when the target gained foreign entries during the run, or
    /// [`PlotError::Io`] when a rename fails (the old output is then restored if it was
    /// moved).
    pub fn commit(mut self) -> Result<PathBuf, PlotError> {
        // From here on the staging directory is kept whatever happens.
        self.committed = true;
        let kept = |e: PlotError, staging: &Path| PlotError::OutputKept {
            staging: staging.to_path_buf(),
            source: Box::new(e),
        };
        write_manifest(&self.staging).map_err(|e| kept(e, &self.staging))?;
        check_replaceable(&self.target).map_err(|e| kept(e, &self.staging))?;
        let placed = match std::fs::symlink_metadata(&self.target) {
            Err(_) => std::fs::rename(&self.staging, &self.target)
                .map_err(PlotError::io("writing", &self.target)),
            Ok(_) if entries(&self.target).is_ok_and(|e| e.is_empty()) => self.fill_empty_target(),
            Ok(_) => self.swap_with_earlier_output(),
        };
        placed.map_err(|e| kept(e, &self.staging))?;
        Ok(self.target.clone())
    }

    /// Moves the staged entries into the empty target directory, then removes the staging
    /// directory.
    fn fill_empty_target(&self) -> Result<(), PlotError> {
        for entry in
            std::fs::read_dir(&self.staging).map_err(PlotError::io("reading", &self.staging))?
        {
            let entry = entry.map_err(PlotError::io("reading", &self.staging))?;
            let to = self.target.join(entry.file_name());
            std::fs::rename(entry.path(), &to).map_err(PlotError::io("moving into", &to))?;
        }
        std::fs::remove_dir(&self.staging).map_err(PlotError::io("removing", &self.staging))
    }

    /// Swaps an earlier run's output for the staged one, and removes the earlier one if it
    /// still holds only what its manifest lists.
    fn swap_with_earlier_output(&self) -> Result<(), PlotError> {
        let parent = self.staging.parent().unwrap_or(Path::new("."));
        let name = self
            .target
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let old = unique_sibling(parent, &name, "old", |p| std::fs::rename(&self.target, p))
            .map_err(|e| PlotError::OutputRefused {
                path: self.target.clone(),
                reason: format!("could not move the earlier output aside: {e}"),
            })?;
        if let Err(e) = std::fs::rename(&self.staging, &self.target) {
            let _ = std::fs::rename(&old, &self.target);
            return Err(PlotError::io("writing", &self.target)(e));
        }
        match check_replaceable(&old) {
            Ok(()) => {
                let _ = std::fs::remove_dir_all(&old);
                Ok(())
            }
            // Something was written into the old output while it was being swapped: keep it.
            Err(_) => Err(PlotError::OutputRefused {
                path: old.clone(),
                reason: format!(
                    "the new output is in {}, but the earlier one gained files during the swap \
                     and is kept here",
                    self.target.display()
                ),
            }),
        }
    }
}

impl Drop for StagedDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// `Ok` when `target` does not exist, is an empty directory, or is a directory whose every
/// entry its manifest lists.
fn check_replaceable(target: &Path) -> Result<(), PlotError> {
    let refuse = |reason: String| PlotError::OutputRefused {
        path: target.to_path_buf(),
        reason,
    };
    let meta = match std::fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(PlotError::io("reading", target)(e)),
        Ok(m) => m,
    };
    if meta.file_type().is_symlink() {
        return Err(refuse(
            "is a symbolic link; give the directory itself or a new path".to_owned(),
        ));
    }
    if !meta.is_dir() {
        return Err(refuse(
            "exists and is not a directory; give a new path or an output directory of an earlier run"
                .to_owned(),
        ));
    }
    let present = entries(target)?;
    if present.is_empty() {
        return Ok(());
    }
    let listed: BTreeSet<String> = match std::fs::read_to_string(target.join(MANIFEST_NAME)) {
        Ok(text) => text.lines().map(str::to_owned).collect(),
        Err(_) => {
            return Err(refuse(format!(
                "is a directory that no pararoll run wrote (it holds `{}`); give a new or empty \
                 directory",
                present.iter().next().map_or("", String::as_str)
            )));
        }
    };
    if let Some(foreign) = present
        .iter()
        .find(|p| p.as_str() != MANIFEST_NAME && !listed.contains(*p))
    {
        return Err(refuse(format!(
            "holds `{foreign}`, which the earlier run did not write; move it away or give \
             another directory"
        )));
    }
    Ok(())
}

/// Every file and directory below `root`, as relative paths with `/` separators (symbolic
/// links are listed, not followed).
fn entries(root: &Path) -> Result<BTreeSet<String>, PlotError> {
    let mut found = BTreeSet::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        let dir = root.join(&rel);
        for entry in std::fs::read_dir(&dir).map_err(PlotError::io("reading", &dir))? {
            let entry = entry.map_err(PlotError::io("reading", &dir))?;
            let rel_path = rel.join(entry.file_name());
            let kind = entry
                .file_type()
                .map_err(PlotError::io("reading", &entry.path()))?;
            found.insert(rel_path.to_string_lossy().replace('\\', "/"));
            if kind.is_dir() {
                stack.push(rel_path);
            }
        }
    }
    Ok(found)
}

fn write_manifest(staging: &Path) -> Result<(), PlotError> {
    let mut listed = entries(staging)?;
    listed.insert(MANIFEST_NAME.to_owned());
    let text: String = listed.into_iter().map(|p| p + "\n").collect();
    let path = staging.join(MANIFEST_NAME);
    std::fs::write(&path, text).map_err(PlotError::io("writing", &path))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output_path::tests::scratch;

    #[test]
    fn a_failed_run_leaves_the_old_output_and_a_good_one_replaces_it() {
        let root = scratch("replace");
        let target = root.join("out");
        let staged = StagedDir::new(&target, &[]).unwrap();
        std::fs::write(staged.path().join("old.txt"), "old").unwrap();
        staged.commit().unwrap();
        {
            let staged = StagedDir::new(&target, &[]).unwrap();
            std::fs::write(staged.path().join("new.txt"), "half").unwrap();
            // Dropped without commit: the run failed.
        }
        assert_eq!(
            std::fs::read_to_string(target.join("old.txt")).unwrap(),
            "old"
        );
        assert!(!target.join("new.txt").exists());
        assert_eq!(
            std::fs::read_dir(&root).unwrap().count(),
            1,
            "no staging left behind"
        );
        let staged = StagedDir::new(&target, &[]).unwrap();
        std::fs::create_dir(staged.path().join("fig")).unwrap();
        std::fs::write(staged.path().join("fig").join("new.txt"), "new").unwrap();
        staged.commit().unwrap();
        assert!(!target.join("old.txt").exists());
        assert_eq!(
            std::fs::read_to_string(target.join("fig").join("new.txt")).unwrap(),
            "new"
        );
        assert_eq!(std::fs::read_dir(&root).unwrap().count(), 1);
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn the_users_files_are_never_deleted() {
        let root = scratch("foreign");
        // A directory no run wrote.
        let theirs = root.join("theirs");
        std::fs::create_dir_all(&theirs).unwrap();
        std::fs::write(theirs.join("notes.txt"), "mine").unwrap();
        let e = StagedDir::new(&theirs, &[]).unwrap_err().to_string();
        assert!(e.contains("no pararoll run wrote"), "{e}");
        // A file the user added to an earlier run's output.
        let ours = root.join("ours");
        let staged = StagedDir::new(&ours, &[]).unwrap();
        std::fs::write(staged.path().join("result.json"), "{}").unwrap();
        staged.commit().unwrap();
        std::fs::write(ours.join("my-notes.md"), "mine").unwrap();
        let e = StagedDir::new(&ours, &[]).unwrap_err().to_string();
        assert!(e.contains("my-notes.md"), "{e}");
        // ... or added while the run was going: the run's output is kept beside it.
        std::fs::remove_file(ours.join("my-notes.md")).unwrap();
        let staged = StagedDir::new(&ours, &[]).unwrap();
        let staging = staged.path().to_path_buf();
        std::fs::write(ours.join("late.md"), "mine").unwrap();
        let e = staged.commit().unwrap_err().to_string();
        assert!(e.contains("late.md") && e.contains("kept"), "{e}");
        assert!(staging.is_dir() && ours.join("late.md").is_file());
        assert_eq!(
            std::fs::read_to_string(theirs.join("notes.txt")).unwrap(),
            "mine"
        );
        // An empty directory is the user's invitation.
        // It is filled in place (a mounted volume cannot be renamed): the same directory.
        let empty = root.join("empty");
        std::fs::create_dir(&empty).unwrap();
        let before = std::fs::metadata(&empty).unwrap();
        let staged = StagedDir::new(&empty, &[]).unwrap();
        std::fs::write(staged.path().join("result.json"), "{}").unwrap();
        staged.commit().unwrap();
        assert!(empty.join(MANIFEST_NAME).is_file() && empty.join("result.json").is_file());
        #[cfg(unix)]
        {
            use std::os::unix::fs::MetadataExt as _;
            assert_eq!(std::fs::metadata(&empty).unwrap().ino(), before.ino());
        }
        let _ = before;
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn inputs_files_and_links_are_refused() {
        let root = scratch("inputs");
        let config = root.join("ship.toml");
        std::fs::write(&config, "x").unwrap();
        // The directory that holds an input, and the input itself.
        for target in [root.clone(), config.clone()] {
            let e = StagedDir::new(&target, &[&config]).unwrap_err().to_string();
            assert!(e.contains("input"), "{e}");
        }
        // `dir/..` is its directory once resolved.
        std::fs::create_dir_all(root.join("sub")).unwrap();
        let e = StagedDir::new(&root.join("sub").join(".."), &[&config])
            .unwrap_err()
            .to_string();
        assert!(e.contains("contains the input"), "{e}");
        assert_eq!(std::fs::read_to_string(&config).unwrap(), "x");
        // A plain file that is not an input.
        let file = root.join("file.txt");
        std::fs::write(&file, "x").unwrap();
        let e = StagedDir::new(&file, &[]).unwrap_err().to_string();
        assert!(e.contains("not a directory"), "{e}");
        #[cfg(unix)]
        {
            let link = root.join("link");
            std::os::unix::fs::symlink(&file, &link).unwrap();
            let e = StagedDir::new(&link, &[]).unwrap_err().to_string();
            assert!(e.contains("symbolic link"), "{e}");
            // A device.
            let e = StagedDir::new(Path::new("/dev/null"), &[])
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a directory"), "{e}");
        }
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn a_staging_name_the_user_owns_is_not_touched() {
        let root = scratch("names");
        let target = root.join("out");
        let squatter = root.join(format!(".out.partial-{}-0", std::process::id()));
        std::fs::create_dir(&squatter).unwrap();
        std::fs::write(squatter.join("keep"), "mine").unwrap();
        let staged = StagedDir::new(&target, &[]).unwrap();
        assert_ne!(staged.path(), squatter);
        staged.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(squatter.join("keep")).unwrap(),
            "mine"
        );
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn a_target_without_a_name_is_refused() {
        let e = StagedDir::new(Path::new("/"), &[]).unwrap_err();
        assert!(matches!(e, PlotError::NotADirectoryName { .. }), "{e}");
    }
}
