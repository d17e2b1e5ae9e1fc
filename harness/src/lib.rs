//! The `hygrobond` command's library: each subcommand's work as functions
//! that tests can call.

pub mod calibrate;
pub mod cli_error;
pub mod compare_bond;
pub mod compare_capillary;
pub mod compare_packing;
pub mod export;
pub mod fit_cubic;
pub mod kernel_cmds;
pub mod packing_replay;
pub mod packing_steps;
pub mod plot;
pub mod reference_cmd;
pub mod sweep;
pub mod uct_cmd;
