//! The paper's experiment: the uniaxial compression test ([`uct`]), its
//! packing and checkpoint ([`checkpoint`]) and the fill ([`fill`]).

pub mod checkpoint;
pub mod fill;
pub mod uct;
