//! `hygrobond compare bond`.

pub mod analyse;
