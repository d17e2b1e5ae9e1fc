//! `hygrobond compare packing`.

pub mod analyse;
