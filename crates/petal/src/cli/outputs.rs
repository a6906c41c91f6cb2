//! Output files, all or nothing.
//!
//! Every output is written under a temporary name in its own directory and
//! renamed into place only once all of them (and the run's check) have
//! succeeded: a run that fails leaves no output behind and never a
//! half-written one, and no output may be one of the run's inputs (`--svg
//! x.node x.node` would otherwise replace the input with a picture).

use std::path::{Path, PathBuf};

use petal_io::IoError;

use super::CliError;

/// Outputs staged under temporary names, renamed by [`Outputs::commit`];
/// dropped uncommitted, they are removed.
pub(crate) struct Outputs {
    inputs: Vec<PathBuf>,
    staged: Vec<(PathBuf, PathBuf)>,
}

/// The file's identity for comparison: its canonical path, or for a file
/// that does not exist yet its canonical directory and name.
fn identity(path: &Path) -> Option<PathBuf> {
    if let Ok(p) = std::fs::canonicalize(path) {
        return Some(p);
    }
    let name = path.file_name()?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::canonicalize(dir).ok().map(|d| d.join(name))
}

fn io_error(path: &Path, source: std::io::Error) -> CliError {
    IoError::Io {
        file: path.display().to_string(),
        source,
    }
    .into()
}

impl Outputs {
    /// Outputs of a run that reads `inputs`.
    pub(crate) fn new(inputs: &[&Path]) -> Outputs {
        Outputs {
            inputs: inputs.iter().filter_map(|p| identity(p)).collect(),
            staged: Vec::new(),
        }
    }

    /// Writes `text` for `path` under a temporary name beside it.
    ///
    /// # Errors
    /// `path` is an input of the run, a directory, or already staged; the
    /// temporary file cannot be written.
    pub(crate) fn stage(&mut self, path: &Path, text: &str) -> Result<(), CliError> {
        let shown = path.display();
        let id = identity(path);
        if id.as_ref().is_some_and(|id| self.inputs.contains(id)) {
            return Err(CliError::Usage(format!(
                "refusing to write {shown}: it is an input of this run"
            )));
        }
        if path.is_dir() {
            return Err(CliError::Usage(format!(
                "cannot write {shown}: it is a directory"
            )));
        }
        if self
            .staged
            .iter()
            .any(|(_, final_path)| identity(final_path) == id)
        {
            return Err(CliError::Usage(format!(
                "{shown} is named as two outputs of this run"
            )));
        }
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .ok_or_else(|| CliError::Usage(format!("{shown} names no file")))?;
        let temp = path.with_file_name(format!(".{name}.petal-{}.tmp", std::process::id()));
        if let Err(source) = std::fs::write(&temp, text) {
            let _ = std::fs::remove_file(&temp);
            return Err(io_error(path, source));
        }
        self.staged.push((temp, path.to_path_buf()));
        Ok(())
    }

    /// Renames every staged file into place; returns how many.
    pub(crate) fn commit(mut self) -> Result<usize, CliError> {
        let staged = std::mem::take(&mut self.staged);
        let count = staged.len();
        for (k, (temp, path)) in staged.iter().enumerate() {
            if let Err(source) = std::fs::rename(temp, path) {
                for (rest, _) in &staged[k..] {
                    let _ = std::fs::remove_file(rest);
                }
                return Err(io_error(path, source));
            }
        }
        Ok(count)
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        for (temp, _) in &self.staged {
            let _ = std::fs::remove_file(temp);
        }
    }
}
