//! The two models compared with Laplace-Young, the kernel's exact toroid
//! and the paper's cubic, at a filling angle, at a gap and at rupture; and
//! the closed forms that relate the toroid's force to Laplace-Young's.

use hygrobond_kernel::{capillary, cubic, toroidal, Validity};
use serde::Serialize;

/// The two models compared with Laplace-Young.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The kernel's exact toroid (`toroidal`).
    Toroidal,
    /// The paper's cubic (9)-(12) with the refitted C (`cubic`).
    Cubic,
}

impl Model {
    pub const ALL: [Model; 2] = [Model::Toroidal, Model::Cubic];
    pub fn name(self) -> &'static str {
        match self {
            Model::Toroidal => "toroidal",
            Model::Cubic => "cubic",
        }
    }
}

/// A model's bridge: filling angle, gap, volume and force (`None` where the
/// geometry (6)-(7) has no bridge, e.g. `R2 <= 0`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelBridge {
    pub beta_deg: f64,
    pub a_over_dp: f64,
    pub volume_over_dp3: Option<f64>,
    pub force_over_pi_gamma_dp: Option<f64>,
}

fn bridge_at(beta_rad: f64, a: f64) -> ModelBridge {
    let (volume, force) = match capillary::radii(beta_rad, a, 0.0) {
        Ok(r) => (
            toroidal::bridge_volume(beta_rad, a, 0.0).ok(),
            Some(toroidal::gorge_force_over_pi_gamma_dp(r)),
        ),
        Err(_) => (None, None),
    };
    ModelBridge {
        beta_deg: beta_rad.to_degrees(),
        a_over_dp: a,
        volume_over_dp3: volume,
        force_over_pi_gamma_dp: force,
    }
}

/// The model's gap at filling angle `beta_deg` on the isobar `F_pK`, and
/// its bridge there.
pub fn model_at_angle(model: Model, f_pk: f64, beta_deg: f64) -> Option<ModelBridge> {
    let beta = beta_deg.to_radians();
    let a = match model {
        Model::Toroidal => toroidal::isobar_gap_ratio(f_pk, beta, 0.0).ok()?,
        Model::Cubic => cubic::coefficients(f_pk, Validity::Strict)
            .ok()?
            .value
            .gap_ratio(beta_deg),
    };
    Some(bridge_at(beta, a))
}

/// The model's stable bridge at gap `a/dp`; `None` past its rupture distance
/// (or below the end of the cubic's stable branch).
pub fn model_at_gap(model: Model, f_pk: f64, a: f64) -> Option<ModelBridge> {
    let beta = match model {
        Model::Toroidal => toroidal::filling_angle(f_pk, a, 0.0).ok()??,
        Model::Cubic => {
            cubic::filling_angle(f_pk, a, 0.0, Validity::Strict)
                .ok()?
                .value
                .filling_angle_rad?
        }
    };
    Some(bridge_at(beta, a))
}

/// The model's rupture distance `a/dp` and its filling angle (deg).
pub fn model_rupture(model: Model, f_pk: f64) -> Option<(f64, f64)> {
    match model {
        Model::Toroidal => {
            let r = toroidal::rupture(f_pk, 0.0).ok()?;
            Some((r.gap_ratio, r.filling_angle_rad.to_degrees()))
        }
        Model::Cubic => {
            let k = cubic::coefficients(f_pk, Validity::Strict).ok()?.value;
            let (beta_max, _) = k.stable_branch_deg()?;
            Some((k.gap_ratio(beta_max), beta_max))
        }
    }
}

/// The exact capillary force of a Laplace-Young bridge with filling angle
/// `beta` (contact angle 0) at pressure `F_pK`, over `pi gamma dp`: surface
/// tension on the contact line plus suction on its disc,
/// `sin^2(beta) + (F_pK/4) sin^2(beta)`. This is YADE's `cstC`
/// (`sin d1 sin(d1 + theta) + uStar/2 sin^2 d1` with `uStar = F_pK/2`), the
/// force column of the reference; it depends on the contact line only.
pub fn ly_contact_line_force(f_pk: f64, beta_rad: f64) -> f64 {
    let s = beta_rad.sin();
    s * s * (1.0 + 0.25 * f_pk)
}

/// `eps = R1 (1 - sin beta) / R2`: the relative change of the azimuthal
/// radius across the toroidal meniscus, from the neck (`R2`) to the contact
/// line (`dp/2 sin beta = R2 + R1 (1 - sin beta)`), for contact angle 0.
/// The toroid's gorge force is the exact (contact-line) force times
/// `1/(1 - eps^2)`: with `u = 1 - sin beta`, the contact-line force of the
/// toroid is `2 rho_c sin beta + rho_c^2 F_pK` with `rho_c = R2 + R1 u`,
/// which reduces to the gorge force `R2 (R1 + R2)/R1` minus
/// `R1 u^2 (R1 + R2)/R2` (all over `dp`).
pub fn toroid_epsilon(radii: capillary::Radii, beta_rad: f64) -> f64 {
    radii.r1 * (1.0 - beta_rad.sin()) / radii.r2
}
