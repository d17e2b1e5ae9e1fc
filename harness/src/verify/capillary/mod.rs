//! `hygrobond compare capillary`.

pub mod analyse;
