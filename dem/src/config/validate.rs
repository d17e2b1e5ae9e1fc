//! The ranges of the configuration's numbers: one table of
//! `(key, value, ValidRange)` rows, checked in order, each refusal naming
//! the key, the value (short), its unit and the range. Every number of the
//! configuration has a row, so NaN and infinities are refused for every
//! key, also for keys the run does not use. What derives from several
//! keys (particle count, memory, step budgets, the stable time step) is
//! checked by `experiment::preflight`, before the fill.

use super::Config;
use crate::error::DemError;
use hygrobond_kernel::ValidRange;

/// One row of the table: the key, its value and its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub key: &'static str,
    pub value: f64,
    pub valid: ValidRange,
    /// False where the key's value means "not used" (a sentinel that the
    /// key's documentation gives), so that the range does not apply.
    pub applies: bool,
}

const fn row(key: &'static str, value: f64, valid: ValidRange) -> Row {
    Row {
        key,
        value,
        valid,
        applies: true,
    }
}

const fn open(lo: f64, hi: f64) -> ValidRange {
    ValidRange::open(lo, hi)
}

const fn closed(lo: f64, hi: f64) -> ValidRange {
    ValidRange::closed(lo, hi)
}

/// Every range of the configuration, in the order of the sections.
pub fn rows(c: &Config) -> Vec<Row> {
    let p = &c.packing.particles;
    let w = &c.packing.walls;
    let t = &c.packing.test;
    let pn = &c.packing.numerics;
    let m = &c.run.moisture;
    let b = &c.run.bond;
    let k = &c.run.crush;
    let n = &c.run.numerics;
    let o = &c.run.output;
    let st = &c.run.storage;
    let inf = f64::INFINITY;
    let mut rows = vec![
        row("particles.diameter_m", p.diameter_m, open(0.0, 1.0)),
        row("particles.size_spread", p.size_spread, closed(0.0, 0.5)),
        row("particles.density_kg_m3", p.density_kg_m3, open(0.0, 1e5)),
        row(
            "particles.youngs_modulus_pa",
            p.youngs_modulus_pa,
            open(0.0, 1e13),
        ),
        row("particles.poisson_ratio", p.poisson_ratio, open(-1.0, 0.5)),
        row("particles.restitution", p.restitution, closed(0.01, 1.0)),
        row(
            "particles.sliding_friction",
            p.sliding_friction,
            closed(0.0, 10.0),
        ),
        row(
            "particles.rolling_friction",
            p.rolling_friction,
            closed(0.0, 10.0),
        ),
        row(
            "particles.rolling_damping",
            p.rolling_damping,
            closed(0.0, 10.0),
        ),
        row(
            "particles.count",
            p.count as f64,
            closed(0.0, super::limits::MAX_PARTICLES),
        ),
        row(
            "walls.youngs_modulus_pa",
            w.youngs_modulus_pa,
            open(0.0, 1e13),
        ),
        row("walls.poisson_ratio", w.poisson_ratio, open(-1.0, 0.5)),
        row("walls.restitution", w.restitution, closed(0.01, 1.0)),
        row(
            "walls.sliding_friction",
            w.sliding_friction,
            closed(0.0, 10.0),
        ),
        row(
            "walls.rolling_friction",
            w.rolling_friction,
            closed(0.0, 10.0),
        ),
        row("moisture.saturation", m.saturation, open(0.0, 1.0)),
        row(
            "moisture.contact_angle_deg",
            m.contact_angle_deg,
            closed(0.0, 89.0),
        ),
        // 0 = measured from the packing.
        Row {
            applies: m.porosity != 0.0,
            ..row("moisture.porosity", m.porosity, open(0.0, 1.0))
        },
        row("bond.range_over_dp", b.range_over_dp, closed(0.0, 0.5)),
        row("bond.storage_time_h", b.storage_time_h, closed(0.0, 1e7)),
        row("bond.t63_h", b.t63_h, open(0.0, 1e7)),
        row("bond.solubility", b.solubility, open(0.0, 100.0)),
        // Negative = not used; NaN and -inf are refused (not a number of
        // degrees, found by the NaN/inf test of every key).
        Row {
            applies: b.temperature_c >= 0.0 || !b.temperature_c.is_finite(),
            ..row("bond.temperature_c", b.temperature_c, closed(0.0, 100.0))
        },
        row("bond.sigma_max_pa", b.sigma_max_pa, open(0.0, inf)),
        row("bond.tau_max_pa", b.tau_max_pa, open(0.0, inf)),
        row(
            "bond.kn_per_area_n_m3",
            b.kn_per_area_n_m3,
            closed(0.0, 1e20),
        ),
        row(
            "bond.kt_per_area_n_m3",
            b.kt_per_area_n_m3,
            closed(0.0, 1e20),
        ),
        row("bond.yade_ks_over_kn", b.yade_ks_over_kn, closed(0.0, 10.0)),
        row(
            "test.cylinder_diameter_m",
            t.cylinder_diameter_m,
            open(2.0 * p.diameter_m, 100.0),
        ),
        row(
            "test.cylinder_height_m",
            t.cylinder_height_m,
            open(2.0 * p.diameter_m, 100.0),
        ),
        row(
            "test.precompression_pa",
            t.precompression_pa,
            open(0.0, 1e9),
        ),
        row("test.plate_speed_m_s", k.plate_speed_m_s, open(0.0, 100.0)),
        row(
            "test.fill_solid_fraction",
            t.fill_solid_fraction,
            closed(0.05, 0.74),
        ),
        row("test.max_strain", k.max_strain, open(0.0, 0.9)),
        row(
            "test.stop_below_peak_fraction",
            k.stop_below_peak_fraction,
            closed(0.0, 1.0),
        ),
        row("test.rest_speed_m_s", t.rest_speed_m_s, open(0.0, 10.0)),
        row("test.servo_tolerance", t.servo_tolerance, open(0.0, 0.5)),
        row(
            "numerics.time_step_safety",
            n.time_step_safety,
            open(0.0, 1.0),
        ),
        row(
            "numerics.spring_time_step_safety",
            n.spring_time_step_safety,
            open(0.0, 1.0),
        ),
        row("numerics.time_step_s", n.time_step_s, closed(0.0, 1.0)),
        row(
            "numerics.local_damping_settle",
            pn.local_damping_settle,
            closed(0.0, 0.99),
        ),
        row(
            "numerics.local_damping_crush",
            n.local_damping_crush,
            closed(0.0, 0.99),
        ),
        row("numerics.skin_over_dp", pn.skin_over_dp, open(0.0, 2.0)),
        row(
            "numerics.preparation_time_step_factor",
            pn.preparation_time_step_factor,
            closed(1.0, 10.0),
        ),
        row(
            "numerics.threads",
            n.threads as f64,
            closed(0.0, super::limits::max_threads() as f64),
        ),
        row(
            "output.record_every_steps",
            o.record_every_steps as f64,
            ValidRange::closed_open(1.0, inf),
        ),
        row(
            "storage.critical_rh_pct",
            st.critical_rh_pct,
            ValidRange::open_closed(0.0, 100.0),
        ),
        row("storage.surface_z_m", st.surface_z_m, open(-1e6, 1e6)),
    ];
    rows.extend(p.size_distribution.rows());
    rows
}

/// Refuse the first value outside its row's range.
pub fn validate(c: &Config) -> Result<(), DemError> {
    for r in rows(c) {
        if r.applies && !r.valid.contains(r.value) {
            return Err(DemError::OutOfRange {
                key: r.key,
                value: r.value,
                valid: r.valid,
            });
        }
    }
    let p = &c.packing.particles;
    if p.size_spread != 0.0
        && p.size_distribution != super::size_distribution::SizeDistribution::Spread
    {
        return Err(DemError::config(
            "particles.size_spread",
            format!(
                "particles.size_spread = {} applies to particles.size_distribution.kind = \"spread\" \
                 only: set it to 0 or use one of the two",
                p.size_spread
            ),
        ));
    }
    p.size_distribution.check()?;
    super::storage::check(c)
}
