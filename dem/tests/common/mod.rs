//! Shared set-up for the engine's tests.
#![allow(dead_code)]

#[path = "../../benches/common/packing.rs"]
pub mod packing;

use hygrobond_dem::law::{ContactModel, NormalLaw, RollingLaw, TangentialLaw};
use hygrobond_dem::state::Material;
use hygrobond_dem::{StepParams, Vec3, World};
pub use packing::Sim;

pub const R: f64 = 0.003;

pub fn material(restitution: f64, mu: f64, mu_r: f64) -> Material {
    Material {
        density: 1330.0,
        youngs_modulus: 1.0e8,
        poisson_ratio: 0.25,
        restitution,
        sliding_friction: mu,
        rolling_friction: mu_r,
        rolling_damping: 0.3,
    }
}

/// An empty world (skin `0.2 R`) stepped at `dt` under `gravity`, no damping.
pub fn world(m: Material, model: ContactModel, dt: f64, gravity: Vec3) -> Sim {
    Sim::new(
        World::new(vec![m], model, 0.2 * R),
        StepParams {
            gravity,
            ..StepParams::new(dt)
        },
    )
}

pub fn hertz_only() -> ContactModel {
    ContactModel {
        normal: NormalLaw::Hertz,
        tangential: TangentialLaw::None,
        rolling: RollingLaw::None,
    }
}
