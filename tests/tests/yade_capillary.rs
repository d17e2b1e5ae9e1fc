//! The kernel's exact toroid against YADE's exact Laplace-Young bridges
//! (`reference-data/capillary_laplace_young.csv`,
//! `capillary_rupture_laplace_young.csv`; docs/reference-capillary-laplace-young.md,
//! docs/verification.md).
//!
//! The toroid (circular meridian, Pietsch-Rumpf) and Laplace-Young (constant
//! mean curvature) are different models, so these tests assert the size of
//! their difference, not agreement:
//!
//! * where the two must agree exactly (the force at equal filling angle
//!   follows from the contact line alone), they do, to the digits of the CSV;
//! * the toroid converges to Laplace-Young as `eps = R1 (1 - sin beta)/R2`
//!   (the relative change of the azimuthal radius across the meniscus) goes
//!   to zero: the force error is exactly `eps^2/(1 - eps^2)`, the gap error
//!   is bounded by a measured multiple of `eps^2`;
//! * the rupture distance, the filling angle and the force at contact, and
//!   the largest gap and volume differences at equal filling angle within
//!   the DEM's gaps, are the documented deviations (docs/verification.md),
//!   guarded to the digits printed there.
//!
//! Small filling angles are NOT where the toroid is good on an isobar: on the
//! unstable branch (`beta -> 0` at fixed `F_pK`) the Laplace-Young neck thins
//! to a catenoid-like waist (`R2 -> 0`, `eps -> 1`) and the toroid's force is
//! off by a factor of up to 28 (F_pK = 0.1, beta = 1 deg). Small filling
//! angles are good only for bridges at contact at high pressure, where
//! `eps ~ beta/2`.
//!
//! The model side and the comparison are the harness's own
//! (`hygrobond::verify::capillary`, what `hygrobond compare capillary`
//! prints): these tests load the references with its loader and assert on
//! its model functions and its analysis.

use hygrobond::verify::capillary::analyse::{analyse, CapillaryComparison};
use hygrobond::verify::capillary::load::{load_reference, LyPoint, LyReference};
use hygrobond::verify::capillary::model::{
    ly_contact_line_force, model_at_angle, toroid_epsilon, Model,
};
use hygrobond_kernel::capillary;
use hygrobond_tests::reference_path;

fn reference() -> LyReference {
    let dir = reference_path("capillary_laplace_young.csv");
    load_reference(dir.parent().unwrap()).unwrap()
}

fn grid() -> Vec<LyPoint> {
    let rows = reference().points;
    assert_eq!(rows.len(), 720, "12 pressures x 60 filling angles");
    rows
}

/// The toroid at the reference row's `(F_pK, beta)`: gap, force, eps.
struct AtAngle {
    a: f64,
    force: f64,
    eps: f64,
}

fn toroid_at_angle(f_pk: f64, beta_deg: f64) -> AtAngle {
    let m = model_at_angle(Model::Toroidal, f_pk, beta_deg).unwrap();
    let beta = beta_deg.to_radians();
    let radii = capillary::radii(beta, m.a_over_dp, 0.0).unwrap();
    AtAngle {
        a: m.a_over_dp,
        force: m.force_over_pi_gamma_dp.unwrap(),
        eps: toroid_epsilon(radii, beta),
    }
}

/// The toroid's gorge force times `1 - eps^2` is the force on the contact
/// line, `sin^2(beta) (1 + F_pK/4)`, which is also the exact Laplace-Young
/// force (it depends only on the contact line's radius, its slope fixed by
/// the contact angle, and the pressure). YADE writes that force from the
/// same closed form (`cstC`), so this checks the kernel's radii and gorge
/// force, the reference's normalisation (`F/(pi gamma dp)`, `uStar = F_pK/2`)
/// and the exact size of the toroid's force error, `eps^2/(1 - eps^2)`.
///
/// Tolerance 1e-11 relative: the CSV carries 12 significant digits (rounding
/// up to 5e-12 relative); the kernel's own round-off is ~1e-15.
#[test]
fn toroid_force_error_is_exactly_eps_squared_over_one_minus_eps_squared() {
    let mut worst = 0.0f64;
    for r in &grid() {
        let (f, beta_deg) = (r.f_pk, r.beta_deg);
        let t = toroid_at_angle(f, beta_deg);
        let ly = r.force_over_pi_gamma_dp;
        let rel = t.force * (1.0 - t.eps * t.eps) / ly - 1.0;
        worst = worst.max(rel.abs());
        assert!(
            rel.abs() <= 1e-11,
            "F_pK {f}, beta {beta_deg}: gorge force x (1 - eps^2) = {:e}, Laplace-Young {ly:e}",
            t.force * (1.0 - t.eps * t.eps)
        );
        // The closed form of the contact-line force itself.
        let contact_line = ly_contact_line_force(f, beta_deg.to_radians());
        assert!(
            (contact_line / ly - 1.0).abs() <= 1e-11,
            "F_pK {f}, beta {beta_deg}"
        );
    }
    eprintln!("max |F_gorge (1 - eps^2) / F_LY - 1| = {worst:.2e}");
    // The comparison's own figure of the identity (through its percentages,
    // which add ~1e-16): the same bound.
    let c = analyse(&reference());
    assert!(
        c.toroidal_contact_line_identity_max_rel <= 1e-11,
        "{:e}",
        c.toroidal_contact_line_identity_max_rel
    );
}

/// Convergence of the gap: at equal filling angle the toroid's gap is
/// shorter than Laplace-Young's by at most `1.75 eps^2` dp wherever
/// `eps <= 0.3` (415 of the 720 rows, all on the stable branch). The
/// measured ratio `(a_LY - a_toroid)/eps^2` lies in 0.075 .. 1.668
/// (docs/verification.md); 1.75 leaves 5 % above the largest, so a change of
/// the kernel's isobar (or of the reference) that breaks the second-order
/// convergence fails. Above eps = 0.3 the difference stays bounded by
/// 0.054 dp (measured 0.0533 over the whole grid, near the rupture angle of
/// F_pK = 0.1).
#[test]
fn toroid_gap_converges_to_laplace_young_as_eps_squared() {
    let mut n = 0;
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for r in &grid() {
        let (f, beta_deg) = (r.f_pk, r.beta_deg);
        let t = toroid_at_angle(f, beta_deg);
        let diff = r.a_over_dp - t.a;
        assert!(
            diff.abs() <= 0.054,
            "F_pK {f}, beta {beta_deg}: a_LY - a_tor = {diff}"
        );
        if t.eps <= 0.3 {
            n += 1;
            assert!(r.stable, "eps <= 0.3 only on the stable branch");
            let k = diff / (t.eps * t.eps);
            lo = lo.min(k);
            hi = hi.max(k);
            assert!(
                diff > 0.0 && k <= 1.75,
                "F_pK {f}, beta {beta_deg}: eps {:.4}, (a_LY - a_tor)/eps^2 = {k:.4}",
                t.eps
            );
        }
    }
    assert_eq!(n, 415, "rows with eps <= 0.3");
    eprintln!("(a_LY - a_tor)/eps^2 over eps <= 0.3: {lo:.3} .. {hi:.3}");
}

/// One documented row per pressure (docs/verification.md, "Capillary
/// bridges"), each printed there to the digits given here:
/// rupture distance toroid/LY - 1 (%, 0.01); filling angle at contact a = 0,
/// toroid minus LY (deg, 0.001); force at contact toroid/LY - 1 (%, 0.01);
/// and at equal filling angle over the stable branch within the DEM's gaps
/// (a >= -0.01 dp) the signed largest gap difference a_tor - a_LY (dp,
/// 1e-6) and volume difference V_tor/V_LY - 1 (%, 0.01).
const DOCUMENTED: [(f64, f64, f64, f64, f64, f64); 12] = [
    (0.1, -22.36, -2.478, -2.22, -0.053277, -16.67),
    (0.5, -21.74, -2.348, -2.36, -0.047075, -15.88),
    (1.0, -21.05, -2.192, -2.48, -0.040972, -15.05),
    (2.0, -19.91, -1.918, -2.64, -0.032321, -13.88),
    (4.0, -18.19, -1.519, -2.76, -0.022348, -12.15),
    (6.0, -16.94, -1.251, -2.77, -0.016855, -10.98),
    (8.0, -15.96, -1.061, -2.75, -0.013418, -10.12),
    (10.0, -15.16, -0.920, -2.71, -0.011089, -9.37),
    (12.0, -14.50, -0.812, -2.66, -0.009409, -8.89),
    (14.0, -13.93, -0.726, -2.61, -0.008159, -8.35),
    (16.745, -13.27, -0.634, -2.54, -0.006866, -7.84),
    (18.0, -13.00, -0.599, -2.51, -0.006410, -7.74),
];

fn comparison() -> CapillaryComparison {
    analyse(&reference())
}

/// Equal filling angle within the DEM's gaps: the gap and volume
/// deviations are the documented ones, to half a unit of the printed digit.
/// (The force deviation there is eps^2/(1 - eps^2) by the identity above.)
/// They are the comparison's per-pressure maxima (signed, largest magnitude)
/// over the stable rows with `a/dp >= -0.01`.
#[test]
fn equal_angle_gap_and_volume_deviations_are_the_documented_ones() {
    let c = comparison();
    for &(f, _, _, _, gap_doc, vol_doc) in &DOCUMENTED {
        let p = c
            .pressures
            .iter()
            .find(|p| p.model == Model::Toroidal && p.f_pk == f)
            .unwrap_or_else(|| panic!("F_pK {f}: not in the comparison"));
        assert!(p.rows >= 14, "F_pK {f}: {} rows", p.rows);
        let gap = p.angle_gap_diff.unwrap();
        let vol = p.angle_volume_pct.unwrap();
        assert!(
            (gap - gap_doc).abs() <= 5e-7,
            "F_pK {f}: worst gap difference {gap:.7}, documented {gap_doc}"
        );
        assert!(
            (vol - vol_doc).abs() <= 0.005,
            "F_pK {f}: worst volume difference {vol:.4} %, documented {vol_doc} %"
        );
    }
}

/// The rupture distance, the filling angle and the force at contact: the
/// documented deviations, each within half a unit of its last printed digit
/// (a change that moves a printed value fails). The rupture reference itself
/// is converged to 7e-9 dp in a and 1.4e-3 deg in beta, and the contact
/// angle to 1e-4 deg, below these digits. The Laplace-Young force at
/// contact is the contact-line force at its contact angle (see the identity
/// test). The rupture-distance deviation and the contact-angle deviation
/// shrink monotonically with the pressure (smaller bridges at contact,
/// smaller eps).
#[test]
fn rupture_distance_and_contact_deviations_are_the_documented_ones() {
    let rows = comparison().rupture;
    assert_eq!(rows.len(), DOCUMENTED.len());
    let mut prev: Option<(f64, f64)> = None;
    for (r, &(f_doc, rup_pct, dbeta, force_pct, _, _)) in rows.iter().zip(&DOCUMENTED) {
        let f = r.f_pk;
        assert_eq!(f, f_doc);
        let pct = r.toroidal_pct.unwrap();
        assert!(
            (pct - rup_pct).abs() <= 0.005,
            "F_pK {f}: rupture distance toroid/LY - 1 = {pct:.4} %, documented {rup_pct} %"
        );
        // The toroid's rupture angle is below Laplace-Young's.
        assert!(r.toroidal_beta_deg.unwrap() < r.ly_beta_deg);
        let d = r.toroidal_contact_beta_deg.unwrap() - r.ly_contact_beta_deg;
        assert!(
            (d - dbeta).abs() <= 0.0005,
            "F_pK {f}: beta at contact toroid - LY = {d:.5} deg, documented {dbeta}"
        );
        let fp = r.toroidal_contact_force_pct.unwrap();
        assert!(
            (fp - force_pct).abs() <= 0.005,
            "F_pK {f}: force at contact toroid/LY - 1 = {fp:.4} %, documented {force_pct} %"
        );
        if let Some((p_rup, p_beta)) = prev {
            assert!(
                pct > p_rup && d > p_beta,
                "deviation must shrink with F_pK at {f}"
            );
        }
        prev = Some((pct, d));
    }
}

/// The other end: on the unstable branch at small filling angles the toroid
/// is far from Laplace-Young (the neck is catenoid-like), with eps > 0.9.
/// At beta = 1 deg the toroid's force is 5.69 (F_pK = 18) to 28.21 times
/// (F_pK = 0.1) Laplace-Young's and its gap 1.97 to 6.57 times (bounds
/// below rounded outwards). This guards the documented statement that the
/// toroid must not be trusted there (the DEM never uses that branch).
#[test]
fn toroid_is_far_from_laplace_young_on_the_unstable_branch_at_small_angles() {
    for r in grid().iter().filter(|r| r.beta_deg == 1.0) {
        let f = r.f_pk;
        assert!(!r.stable);
        let t = toroid_at_angle(f, 1.0);
        let force_ratio = t.force / r.force_over_pi_gamma_dp;
        let gap_ratio = t.a / r.a_over_dp;
        assert!(t.eps > 0.9, "F_pK {f}: eps {}", t.eps);
        assert!(
            (5.68..=28.22).contains(&force_ratio),
            "F_pK {f}: force ratio {force_ratio}"
        );
        assert!(
            (1.97..=6.57).contains(&gap_ratio),
            "F_pK {f}: gap ratio {gap_ratio}"
        );
    }
}
