//! The committed reference data of `reference-data/`: the one CSV reader
//! ([`csv`]), the manifest that indexes the files and says how a
//! regenerated file is compared ([`manifest`]), and the regeneration
//! ([`regenerate`]).

pub mod csv;
pub mod manifest;
pub mod regenerate;

use crate::error::CliError;
use std::path::{Path, PathBuf};

/// The repository root: the first directory upwards from the current one
/// that holds `reference-data/MANIFEST.toml`, else the workspace this binary
/// was built from.
pub fn repo_root() -> Result<PathBuf, CliError> {
    if let Ok(cwd) = std::env::current_dir() {
        for dir in cwd.ancestors() {
            if dir.join("reference-data").join("MANIFEST.toml").is_file() {
                return Ok(dir.to_path_buf());
            }
        }
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    if built.join("reference-data").join("MANIFEST.toml").is_file() {
        return Ok(built);
    }
    Err(CliError::new(
        "cannot find reference-data/MANIFEST.toml: run from the hygrobond repository",
    ))
}

/// `reference-data/` of the repository.
pub fn reference_dir() -> Result<PathBuf, CliError> {
    Ok(repo_root()?.join("reference-data"))
}
