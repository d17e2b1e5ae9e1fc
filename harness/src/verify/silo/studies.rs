//! The three validation checks of the silo on measured data (the sweep CSVs
//! and a wall-stress profile), with the tolerances and their reasons. The
//! cross-crate tests (`tests/tests/silo_checks.rs`) and the docs call these.

use super::beverloo::{self, BeverlooFit};
use super::height::{self, HeightIndependence, HeightRun};
use super::janssen::{self, Comparison, Janssen, ProfilePoint, Window};
use super::report::{discharges, G};
use crate::run::silo_sweep::SweepRow;

/// Largest accepted `|n - 5/2|` of the free-exponent fit. Fixed before the
/// measurement from the expected scatter: the steady rate of one run varies
/// by a few per cent between seeds, and over outlets of about 5-9 d the
/// free annulus `D0 - k d` spans a factor of about 2, so a 3 % error at
/// either end moves `n` by about 0.06 / ln 2 ~ 0.1; `k` and `n` are
/// correlated in the fit, which roughly doubles it: 0.25 (10 % of 5/2).
pub const EXPONENT_TOLERANCE: f64 = 0.25;

/// Largest accepted relative RMS deviation of the wall normal stress from
/// Janssen's. Fixed before the measurement: a slice of the profile is 2 d
/// high and touches the wall with some tens of particles, whose force
/// chains make the slice's wall stress fluctuate by 10-20 % about its mean
/// (force chains carry most of the load in a few contacts); 0.2.
pub const JANSSEN_TOLERANCE: f64 = 0.2;

/// Smallest accepted mobilised wall friction, as a fraction of the wall's
/// coefficient, for Janssen's fully mobilised state: when the bed slides
/// down the wall every wall contact sits at the Coulomb limit except the
/// few that roll or were just made, and the wall-area average of
/// `tau_w / sigma_w` then lies within some per cent of `mu_w`; 0.8 leaves
/// room for those, while a rain-filled bed (about 0, measured) fails it.
pub const MOBILISED_FRACTION: f64 = 0.8;

/// Largest accepted relative spread `(max - min) / mean` of the steady rate
/// over the fill heights of at least [`HEIGHT_MIN_RATIO`] silo diameters.
/// The seed-to-seed scatter of one rate is a few per cent; twice 5 %: 0.1.
pub const HEIGHT_TOLERANCE: f64 = 0.1;

/// Fills of at least this many silo diameters are compared (the issue:
/// "once the fill is more than about two diameters").
pub const HEIGHT_MIN_RATIO: f64 = 2.0;

/// The Beverloo fits of an outlet sweep without bonds: `(5/2 fixed, free
/// exponent)`; the free fit is `None` with fewer than three flowing outlets.
pub fn beverloo_fits(rows: &[SweepRow]) -> Option<(BeverlooFit, Option<BeverlooFit>)> {
    let data = discharges(rows);
    let fixed = beverloo::fit(&data, G)?;
    Some((fixed, beverloo::fit_free_exponent(&data, G)))
}

/// The window of the Janssen comparison for particles of diameter `d`: the
/// slices within 2 d of the floor (the flat floor orders the first layers
/// and carries part of the load by its own friction) and of the free
/// surface (a partly filled, loose top slice) are left out.
pub fn janssen_window(particle_diameter_m: f64) -> Window {
    Window {
        floor_clearance_m: 2.0 * particle_diameter_m,
        surface_clearance_m: 2.0 * particle_diameter_m,
    }
}

/// Janssen's solution for the run of `row` with the wall friction and the
/// lateral ratio both measured in the same run at the end of filling (the
/// mobilised friction `sum tau_w / sum sigma_w` and the mean `sigma_rr /
/// sigma_zz` over the middle of the fill), its bulk density, silo diameter
/// and fill height; `None` without both measurements.
pub fn janssen_measured_of(row: &SweepRow, bulk_density_kg_m3: f64) -> Option<Janssen> {
    let mu = row.wall_friction_mobilised.filter(|m| *m > 0.0)?;
    Some(Janssen {
        wall_friction: mu,
        ..janssen_of(row, bulk_density_kg_m3)?
    })
}

/// Janssen's solution for the run of `row` with the wall's friction
/// coefficient fully mobilised (its `wall_friction`), the lateral ratio at
/// the end of filling, bulk density, silo diameter and fill height; `None`
/// without a measured lateral ratio.
pub fn janssen_of(row: &SweepRow, bulk_density_kg_m3: f64) -> Option<Janssen> {
    Some(Janssen {
        bulk_density_kg_m3,
        gravity_m_s2: G,
        diameter_m: row.silo_diameter_m,
        wall_friction: row.wall_friction,
        lateral_ratio: row.lateral_pressure_ratio?,
        fill_height_m: row.fill_height_m,
    })
}

/// The comparison of a profile at the end of filling with Janssen's solution
/// for its run.
pub fn janssen_check(profile: &[ProfilePoint], j: Janssen, d: f64) -> Option<Comparison> {
    janssen::compare(profile, j, janssen_window(d))
}

/// The wall friction and the lateral ratio that would make Janssen fit the
/// profile (each with the other from `j`): the diagnostics of a mismatch.
pub fn janssen_fitted(profile: &[ProfilePoint], j: Janssen, d: f64) -> Option<(f64, f64)> {
    let w = janssen_window(d);
    Some((
        janssen::fit_wall_friction(profile, j, w)?,
        janssen::fit_lateral_ratio(profile, j, w)?,
    ))
}

/// The height-independence comparison of a fill-height sweep without bonds.
pub fn height_check(rows: &[SweepRow]) -> Option<HeightIndependence> {
    let runs: Vec<HeightRun> = rows
        .iter()
        .filter(|r| !r.flow_stopped && r.mean_flow_rate_kg_s > 0.0)
        .map(|r| HeightRun {
            fill_height_m: r.fill_height_m,
            flow_rate_kg_s: r.mean_flow_rate_kg_s,
        })
        .collect();
    let d = rows.first()?.silo_diameter_m;
    height::compare(&runs, d, HEIGHT_MIN_RATIO)
}
