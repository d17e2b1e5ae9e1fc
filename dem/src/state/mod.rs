//! Layer 0: the serialisable state of a simulation, no laws. Every store
//! indexed by particle implements [`Reindex`].

pub mod bonds;
pub mod contacts;
pub mod history;
pub mod material;
pub mod particles;
pub mod reindex;
pub mod walls;

pub use bonds::{Bond, BondCounts, BondState};
pub use contacts::{ContactStore, Pair};
pub use history::ContactHistory;
pub use material::Material;
pub use particles::{ParticleView, Particles};
pub use reindex::{Permutation, Reindex};
pub use walls::{Wall, WallContact, WallContacts, WallMotion, WallShape};
