//! Reports: plots.

pub mod plot;
