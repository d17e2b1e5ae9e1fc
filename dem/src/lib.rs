//! # hygrobond-dem
//!
//! A discrete element engine for spheres in which `hygrobond-kernel` sizes
//! the crystalline solid bridges of Haber & Kartnig (2020), and the paper's
//! uniaxial compression test.
//!
//! The engine is in layers; each imports only from those above it here
//! (ARCHITECTURE.md at the repository root is the map):
//!
//! 0. [`math`], [`state`]: the vector type and the serialisable state
//!    (particles, materials, walls, the contact store, bonds, [`state::Reindex`]);
//! 1. [`law`]: the contact and bond laws, one file per law;
//! 2. [`step`]: the time step, [`step::step`]`(&mut World, &StepParams, &mut
//!    StepWorkspace)`; its order is described once, in ARCHITECTURE.md;
//! 3. [`error`], [`config`]: typed errors and the typed configuration;
//! 4. [`conditions`] (the local storage conditions of a pair and its bond
//!    radius after a history), [`bonding`]: the bond of one pair at
//!    `t_create`, through the kernel;
//! 5. [`experiment`] (the compression test, its checkpoint, the fill) and
//!    [`io`] (VTK).

pub mod bonding;
pub mod conditions;
pub mod config;
pub mod error;
pub mod experiment;
pub mod io;
pub mod law;
pub mod math;
pub mod state;
pub mod step;

pub use experiment::uct;
pub use math::Vec3;
pub use step::{step, Par, StepParams, StepWorkspace, World};
