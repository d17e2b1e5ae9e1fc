//! The `hygrobond` command's library: each subcommand's work as functions
//! that tests can call.

pub mod cli;
pub mod error;
pub mod export;
pub mod fit_cubic;
pub mod kernel_cmds;
pub mod reference;
pub mod report;
pub mod run;
pub mod verify;
