//! The committed reference data of `reference-data/`.

pub mod regenerate;
