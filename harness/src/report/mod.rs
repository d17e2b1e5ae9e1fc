//! Reports: PNG plots and fixed-width text tables, shared by the
//! comparisons and the sweeps.

pub mod calibration;
pub mod plot;
pub mod progress;
pub mod sweep;
pub mod table;
