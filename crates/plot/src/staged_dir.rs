//! An output directory written atomically: everything goes into a sibling staging directory,
//! which replaces the target only when the run succeeds, so a failed run leaves the earlier
//! output untouched (and a half-written one never appears).

use std::path::{Path, PathBuf};

use crate::PlotError;

/// A staging directory beside `target`, created empty. Write into [`StagedDir::path`], then
/// call [`StagedDir::commit`]; dropped without a commit, it is removed.
#[derive(Debug)]
pub struct StagedDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl StagedDir {
    /// Creates `<parent>/.<name>.partial-<pid>` (emptied first if left by a crashed run).
    ///
    /// # Errors
    /// [`PlotError::NotADirectoryName`] for a target such as `/` or `..`;
    /// [`PlotError::Io`] when the staging directory cannot be created.
    pub fn new(target: &Path) -> Result<Self, PlotError> {
        let name = target
            .file_name()
            .ok_or_else(|| PlotError::NotADirectoryName {
                path: target.to_path_buf(),
            })?
            .to_string_lossy()
            .into_owned();
        let parent = target
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent).map_err(PlotError::io("creating", parent))?;
        let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(PlotError::io("clearing", &staging))?;
        }
        std::fs::create_dir_all(&staging).map_err(PlotError::io("creating", &staging))?;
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

    /// Replaces the target with the staged directory: the old target is moved aside, the
    /// staged one renamed into place, and the old one removed.
    ///
    /// # Errors
    /// [`PlotError::Io`] when a rename fails (the old output is then restored if it was
    /// moved).
    pub fn commit(mut self) -> Result<PathBuf, PlotError> {
        let old = self.staging.with_file_name(format!(
            "{}.old",
            self.staging
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
        ));
        let had_old = self.target.exists();
        if had_old {
            std::fs::rename(&self.target, &old)
                .map_err(PlotError::io("moving aside", &self.target))?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.target) {
            if had_old {
                let _ = std::fs::rename(&old, &self.target);
            }
            return Err(PlotError::io("writing", &self.target)(e));
        }
        if had_old {
            let _ = std::fs::remove_dir_all(&old);
        }
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for StagedDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_run_leaves_the_old_output_and_a_good_one_replaces_it() {
        let root = std::env::temp_dir().join(format!("pararoll-staged-{}", std::process::id()));
        let target = root.join("out");
        std::fs::create_dir_all(&target).unwrap();
        std::fs::write(target.join("old.txt"), "old").unwrap();
        {
            let staged = StagedDir::new(&target).unwrap();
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
        let staged = StagedDir::new(&target).unwrap();
        std::fs::write(staged.path().join("new.txt"), "new").unwrap();
        staged.commit().unwrap();
        assert!(!target.join("old.txt").exists());
        assert_eq!(
            std::fs::read_to_string(target.join("new.txt")).unwrap(),
            "new"
        );
        assert_eq!(std::fs::read_dir(&root).unwrap().count(), 1);
        let _ = std::fs::remove_dir_all(root);
    }

    #[test]
    fn a_target_without_a_name_is_refused() {
        for bad in ["/", ".."] {
            let e = StagedDir::new(Path::new(bad)).unwrap_err();
            assert!(
                matches!(e, PlotError::NotADirectoryName { .. }),
                "{bad}: {e}"
            );
        }
    }
}
