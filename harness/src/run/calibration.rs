//! The inputs and the result of a calibration (`run::calibrate`), and the
//! area law behind its first guesses: strength proportional to the bond
//! area, `R_B^2`, with `R_B ∝ 1 - exp(-t/t63)` (13)/(14).

use crate::cli::Conditions;
use crate::run::calibrate::{DEFAULT_MAX_ITERATIONS, DEFAULT_REL_TOL};
use hygrobond_dem::config::Config;
use serde::Serialize;

/// Inputs of a calibration.
#[derive(Debug, Clone)]
pub struct CalibrateOptions {
    /// Base configuration (material, geometry, numerics, seed).
    pub config: Config,
    pub sigma1_pa: f64,
    pub t1_h: f64,
    pub sigma2_pa: f64,
    pub t2_h: f64,
    /// `tau_max / sigma_max`.
    pub shear_to_normal_ratio: f64,
    pub conditions: Conditions,
    pub rel_tol: f64,
    pub max_iterations: usize,
    /// Print each iteration on stderr as it is done.
    pub verbose: bool,
}

impl CalibrateOptions {
    /// Options with the defaults for tolerance, iterations and ratio.
    pub fn new(config: Config, sigma1_pa: f64, t1_h: f64, sigma2_pa: f64, t2_h: f64) -> Self {
        Self {
            config,
            sigma1_pa,
            t1_h,
            sigma2_pa,
            t2_h,
            shear_to_normal_ratio: 1.0,
            conditions: Conditions::default(),
            rel_tol: DEFAULT_REL_TOL,
            max_iterations: DEFAULT_MAX_ITERATIONS,
            verbose: false,
        }
    }
}

/// One simulated compression test of the inversion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Iteration {
    /// Simulation number (1-based).
    pub simulation: usize,
    /// "test 1: sigma_max", "test 2: t63" or "test 1: check".
    pub stage: &'static str,
    /// The parameter searched in this stage.
    pub parameter: &'static str,
    pub value: f64,
    pub sigma_max_pa: f64,
    pub tau_max_pa: f64,
    pub t63_h: f64,
    pub storage_time_h: f64,
    pub simulated_strength_pa: f64,
    pub target_pa: f64,
    /// `simulated / target - 1`.
    pub rel_error: f64,
    pub wall_time_s: f64,
}

/// The closed-form first guesses and their distance from the result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FirstGuesses {
    /// `sigma_ref * sigma1 / sigma_c(sigma_ref)` after the reference run.
    pub sigma_max_pa: f64,
    pub sigma_max_reference_pa: f64,
    pub sigma_max_rel_distance: f64,
    /// `-t2 / ln(1 - sqrt(sigma2/sigma1))`.
    pub t63_h: f64,
    pub t63_rel_distance: f64,
}

/// Result of a calibration.
#[derive(Debug, Clone, Serialize)]
pub struct Calibration {
    pub sigma_max_pa: f64,
    pub tau_max_pa: f64,
    pub t63_h: f64,
    pub shear_to_normal_ratio: f64,
    pub sigma1_pa: f64,
    pub t1_h: f64,
    pub sigma2_pa: f64,
    pub t2_h: f64,
    /// Simulated strengths at the result.
    pub simulated_sigma1_pa: f64,
    pub simulated_sigma2_pa: f64,
    pub saturation: f64,
    /// "given" or "sorption isotherm (Table 4) and (16)".
    pub saturation_source: String,
    pub moisture_content: Option<f64>,
    pub temperature_c: Option<f64>,
    /// L of (14); 1: equation (13).
    pub solubility: f64,
    pub porosity: f64,
    pub precompression_pa: f64,
    /// `1 - exp(-t/t63)` at t1 and t2 with the result.
    pub progress_at_t1: f64,
    pub progress_at_t2: f64,
    /// Effective exponent n of `sigma_c ∝ (1 - exp(-t/t63))^n` between the two tests.
    pub strength_exponent: f64,
    pub first_guess: FirstGuesses,
    pub rel_tol: f64,
    pub iterations: Vec<Iteration>,
    pub simulations: usize,
    pub packing_wall_time_s: f64,
    pub wall_time_s: f64,
    pub notes: Vec<String>,
    /// The calibrated configuration (storage time t1).
    #[serde(skip)]
    pub config: Config,
}

/// `1 - exp(-t/t63)`.
pub fn progress(t_h: f64, t63_h: f64) -> f64 {
    -(-t_h / t63_h).exp_m1()
}

/// Closed-form first guess of `t63` from the area law (see module docs).
pub fn t63_first_guess(sigma1: f64, sigma2: f64, t2_h: f64) -> f64 {
    -t2_h / (1.0 - (sigma2 / sigma1).sqrt()).ln()
}

/// The area law's `d ln sigma_c / d ln t63` at storage `t_h`.
pub fn area_law_slope(t_h: f64, t63_h: f64) -> f64 {
    let x = t_h / t63_h;
    -2.0 * x * (-x).exp() / progress(t_h, t63_h)
}
