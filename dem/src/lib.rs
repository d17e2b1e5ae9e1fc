//! # hygrobond-dem
//!
//! A discrete element engine for spheres in which `hygrobond-kernel` sizes
//! the crystalline solid bridges of Haber & Kartnig (2020), and the paper's
//! uniaxial compression test.
//!
//! The engine is in layers; each imports only from those above it here:
//!
//! 0. [`math`], [`state`]: the vector type and the serialisable state
//!    (particles, materials, walls, the contact store, bonds, [`state::Reindex`]);
//! 1. [`law`]: the contact and bond laws, one file per law;
//! 2. [`step`]: the time step, [`step::step`]`(&mut World, &StepParams, &mut
//!    StepWorkspace)`; its order is documented once, in [`step`];
//! 3. [`config`], then the compression test ([`uct`], [`fill`]) and output
//!    ([`vtk`]).

pub mod config;
pub mod fill;
pub mod law;
pub mod math;
pub mod state;
pub mod step;
pub mod uct;
pub mod vtk;

pub use math::Vec3;
pub use step::{step, Par, StepParams, StepWorkspace, World};
