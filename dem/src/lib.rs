//! # hygrobond-dem
//!
//! A discrete element engine for spheres in which `hygrobond-kernel` sizes
//! the crystalline solid bridges of Haber & Kartnig (2020), and the paper's
//! uniaxial compression test.
//!
//! One time step ([`world::World::step`]): neighbour search, then contact
//! and bond forces (per pair, then a deterministic gather), then wall
//! forces, then leap-frog integration.

pub mod bond;
pub mod bonding;
pub mod config;
pub mod contact;
pub mod curve;
pub mod error;
pub mod experiment;
pub mod forces;
pub mod gather;
pub mod io;
pub mod material;
pub mod neighbour;
pub mod packing;
pub mod particles;
pub mod timestep;
pub mod walls;
pub mod world;

/// The compression test at its former path, for `packing.rs` until it calls
/// [`bonding`] directly.
pub use experiment::uct;

pub use particles::Vec3;
