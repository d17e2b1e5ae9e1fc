//! Storage under changing humidity and temperature: the bond radius (14)
//! integrated across piecewise-constant conditions, the moisture content
//! from a sorption isotherm (Table 4 or the user's), the saturation (16) and
//! the solubility (Table 3) of each piece, and the critical relative
//! humidity above which the model does not hold.
//!
//! # The rule (equivalent time)
//!
//! Equation (14), `R_B = L R2 (1 - exp(-t/t63))` (Tomas, cited by the
//! paper for (13)), is the solution from `R_B(0) = 0` of the first-order
//! kinetics `dR_B/dt = (R_inf - R_B)/t63` with the final radius
//! `R_inf = L R2` held constant. Under a history of pieces `k` of constant
//! conditions (duration `dt_k`, final radius `R_inf,k = L(T_k) R2(S_k)`,
//! time constant `t63_k`) the bond continues at each change from the radius
//! it has reached: the equivalent time `t_eq = -t63_k ln(1 - R_B/R_inf,k)` is
//! the time the new conditions would have needed to reach it, and the piece
//! adds `dt_k` to it. In closed form
//!
//! `R_B,k+1 = R_B,k + (R_inf,k - R_B,k) (1 - exp(-dt_k/t63_k))`,
//!
//! the exact solution of the kinetics with piecewise-constant coefficients
//! ([`continue_growth`]). The idea is that of the equivalent age of the
//! maturity method for concrete (Freiesleben Hansen & Pedersen 1977): a
//! state variable, not the clock, carries the history. Its consequences:
//!
//! - `R_B` is continuous in time: a change of conditions changes the rate,
//!   never the radius reached (no jump at a change);
//! - a constant history in any number of pieces gives (14) (the
//!   exponentials compose: `(1 - g_1)(1 - g_2) = exp(-(t_1 + t_2)/t63)`);
//!   a single piece from `R_B = 0` is computed as the constant path is,
//!   `(L (1 - exp(-t/t63))) R2`, and equals it to the last bit.
//!
//! Assumptions, each a choice where the paper is silent:
//!
//! 1. **No dissolution below the CRH.** When the new final radius is below
//!    the radius reached (a drier or colder piece: smaller `R2` or `L`), the
//!    bond keeps its radius; the kinetics would shrink it, but solid urea
//!    does not dissolve while the air is below the critical relative
//!    humidity, where urea takes up no water (definition of the CRH).
//! 2. **Above the CRH: refused.** Above the CRH urea deliquesces: it takes
//!    up water until it has dissolved into a saturated solution, and Table 4
//!    jumps from X = 0.67 % at 76 % RH to 49.37 % at 92 %, a saturation far
//!    beyond the pendular range `S <= 0.3` of (2)-(12). The paper gives no
//!    dissolution kinetics, and no rate for the bonds' re-growth on drying,
//!    so there is no defensible rule: [`check_below_crh`] refuses such a
//!    piece, naming the CRH. The CRH of urea is 72.5 % at 30 °C (the
//!    fertiliser tables of pure salts at 30 °C, as compiled in the article
//!    "Critical relative humidity" of Wikipedia, Table 1); the increase of
//!    Table 4 between 53 % and 76 % brackets it at 25 °C. The CRH of most
//!    salts falls with temperature; with no table for urea the caller gives
//!    one value ([`UREA_CRH_PCT`] by default).
//! 3. **The liquid of a piece is the isotherm's.** The moisture content is
//!    the equilibrium value of the isotherm at the piece's RH (sorption
//!    equilibrium within a piece; no sorption kinetics), converted to `S`
//!    by (16) with the density of water at the piece's temperature. Table 4
//!    is for 25 °C and is used at every temperature (the paper has no other).
//! 4. **`t63` is the caller's per piece** (the paper calibrates one value;
//!    no temperature law is given).
//!
//! Every function checks its inputs and returns a [`Result`]; nothing
//! allocates.

use crate::error::{check, ErrorKind, KernelError, Result, ValidRange};
use crate::moisture::{saturation_from_moisture, SORPTION_RH_PCT, SORPTION_X_PCT};
use crate::param::Param;

/// Critical relative humidity of urea (%), 72.5 % at 30 °C (fertiliser
/// tables, see the module documentation); the default upper bound of a history's RH.
pub const UREA_CRH_PCT: f64 = 72.5;

/// Conditions from `time_h` (h, from the start of storage) to the next
/// point's time, or to the end of storage for the last point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistoryPoint {
    pub time_h: f64,
    /// Relative humidity (%).
    pub rh_pct: f64,
    /// Temperature (°C).
    pub temperature_c: f64,
}

/// One piece of constant conditions as a bond sees it: its duration, and
/// the final radius `R_inf = L R2` as its two factors (kept apart so that a
/// single piece is computed as the constant path is).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Duration (h), >= 0.
    pub duration_h: f64,
    /// Crystallisation time `t63` (h), > 0.
    pub t63_h: f64,
    /// Solubility `L` (g/g) of (14) at the piece's temperature, > 0.
    pub solubility: f64,
    /// Liquid-bridge radius `R2` (any unit, e.g. `R2/dp`) at the piece's
    /// saturation, >= 0 (0: no bridge at this pair in this piece).
    pub liquid_bridge_radius: f64,
}

/// One step of the equivalent-time rule: the bond radius after `piece`,
/// from the radius `radius` reached before it (same unit as
/// `piece.liquid_bridge_radius`). See the module documentation.
pub fn continue_growth(radius: f64, piece: &Piece) -> Result<f64> {
    check(Param::BondRadius, radius, ValidRange::non_negative())?;
    check(
        Param::LiquidBridgeRadius,
        piece.liquid_bridge_radius,
        ValidRange::non_negative(),
    )?;
    check(Param::Solubility, piece.solubility, ValidRange::positive())?;
    let g = crate::bond::crystallisation_progress(piece.duration_h, piece.t63_h)?;
    let final_radius = crate::moisture::finite(
        Param::BondRadius,
        piece.solubility * piece.liquid_bridge_radius,
    )?;
    if radius == 0.0 {
        // The constant path's order of operations: (L g) R2 (BondSizer).
        return crate::moisture::finite(
            Param::BondRadius,
            (piece.solubility * g) * piece.liquid_bridge_radius,
        );
    }
    if radius >= final_radius {
        return Ok(radius); // assumption 1: no dissolution below the CRH
    }
    Ok(radius + (final_radius - radius) * g)
}

/// The bond radius after all `pieces`, from `R_B = 0`.
pub fn bond_radius<I: IntoIterator<Item = Piece>>(pieces: I) -> Result<f64> {
    let mut r = 0.0;
    for p in pieces {
        r = continue_growth(r, &p)?;
    }
    Ok(r)
}

/// The equivalent time (h) of radius `radius` under final radius
/// `final_radius` and `t63_h`: `-t63 ln(1 - R_B/R_inf)`, the storage time
/// at constant conditions that gives `radius`; infinite when
/// `radius >= final_radius > 0`.
pub fn equivalent_time_h(radius: f64, final_radius: f64, t63_h: f64) -> Result<f64> {
    check(Param::BondRadius, radius, ValidRange::non_negative())?;
    check(
        Param::LiquidBridgeRadius,
        final_radius,
        ValidRange::positive(),
    )?;
    check(Param::T63H, t63_h, ValidRange::positive())?;
    if radius >= final_radius {
        return Ok(f64::INFINITY);
    }
    Ok(-t63_h * libm::log1p(-radius / final_radius))
}

/// Check a history: at least one point, the first at `time_h = 0`, times
/// strictly increasing and below `storage_time_h`, every RH in
/// `[0, crh_pct]` ([`check_below_crh`]) and every temperature in 0-100 °C
/// (Table 3). The error names the first offending value.
pub fn check_history(points: &[HistoryPoint], storage_time_h: f64, crh_pct: f64) -> Result<()> {
    check(
        Param::StorageTimeH,
        storage_time_h,
        ValidRange::non_negative(),
    )?;
    let Some(first) = points.first() else {
        return Err(KernelError {
            param: Param::StorageTimeH,
            value: 0.0,
            valid: ValidRange::closed(1.0, f64::INFINITY),
            kind: ErrorKind::OutOfRange,
        });
    };
    check(
        Param::StorageTimeH,
        first.time_h,
        ValidRange::closed(0.0, 0.0),
    )?;
    for (k, p) in points.iter().enumerate() {
        if k > 0 {
            let after = ValidRange::open(points[k - 1].time_h, storage_time_h);
            check(Param::StorageTimeH, p.time_h, after)?;
        }
        check_below_crh(p.rh_pct, crh_pct)?;
        check(
            Param::TemperatureC,
            p.temperature_c,
            ValidRange::closed(0.0, 100.0),
        )?;
    }
    Ok(())
}

/// Refuse a relative humidity above the critical one (assumption 2 of the
/// module documentation): `0 <= rh_pct <= crh_pct`, `crh_pct` in (0, 100].
pub fn check_below_crh(rh_pct: f64, crh_pct: f64) -> Result<f64> {
    check(
        Param::RelativeHumidityPct,
        crh_pct,
        ValidRange::open_closed(0.0, 100.0),
    )?;
    check(
        Param::RelativeHumidityPct,
        rh_pct,
        ValidRange::closed(0.0, crh_pct),
    )
}

/// The pieces of a checked history ([`check_history`]) up to
/// `storage_time_h`: (duration in h, the point whose conditions hold).
pub fn pieces(
    points: &[HistoryPoint],
    storage_time_h: f64,
) -> impl Iterator<Item = (f64, HistoryPoint)> + '_ {
    points.iter().enumerate().map(move |(k, p)| {
        let end = points.get(k + 1).map_or(storage_time_h, |q| q.time_h);
        ((end - p.time_h).max(0.0), *p)
    })
}

/// A sorption isotherm: moisture content `X` (%) against relative humidity
/// (%), interpolated linearly between its points (exact at them), refused
/// outside them. RH strictly increasing, X non-decreasing (a sorption
/// isotherm is monotone), at least two points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isotherm<'a> {
    rh_pct: &'a [f64],
    x_pct: &'a [f64],
}

/// Table 4: urea at 25 °C.
pub const TABLE_4: Isotherm<'static> = Isotherm {
    rh_pct: &SORPTION_RH_PCT,
    x_pct: &SORPTION_X_PCT,
};

impl<'a> Isotherm<'a> {
    /// Check a user's table (the error names the first bad value:
    /// `relative_humidity_pct` for RH not increasing or outside 0-100 %,
    /// `moisture_content` for X decreasing or negative).
    pub fn new(rh_pct: &'a [f64], x_pct: &'a [f64]) -> Result<Self> {
        if rh_pct.len() < 2 || rh_pct.len() != x_pct.len() {
            return Err(KernelError {
                param: Param::RelativeHumidityPct,
                value: rh_pct.len() as f64,
                valid: ValidRange::closed(2.0, f64::INFINITY),
                kind: ErrorKind::OutOfRange,
            });
        }
        let (mut rh_prev, mut x_prev) = (f64::NEG_INFINITY, 0.0);
        for (&rh, &x) in rh_pct.iter().zip(x_pct) {
            check(
                Param::RelativeHumidityPct,
                rh,
                ValidRange::closed(0.0, 100.0),
            )?;
            check(
                Param::RelativeHumidityPct,
                rh,
                ValidRange::open(rh_prev, f64::INFINITY),
            )?;
            check(
                Param::MoistureContent,
                x,
                ValidRange::closed_open(x_prev, f64::INFINITY),
            )?;
            (rh_prev, x_prev) = (rh, x);
        }
        Ok(Self { rh_pct, x_pct })
    }

    /// The moisture content `X` (fraction, 0.0067 for 0.67 %) at `rh_pct`.
    pub fn moisture_content(&self, rh_pct: f64) -> Result<f64> {
        let n = self.rh_pct.len();
        let valid = ValidRange::closed(self.rh_pct[0], self.rh_pct[n - 1]);
        check(Param::RelativeHumidityPct, rh_pct, valid)?;
        let mut i = 0;
        while i + 2 < n && rh_pct > self.rh_pct[i + 1] {
            i += 1;
        }
        let (x0, x1) = (self.rh_pct[i], self.rh_pct[i + 1]);
        let t = (rh_pct - x0) / (x1 - x0);
        let (y0, y1) = (self.x_pct[i], self.x_pct[i + 1]);
        Ok((y0 + t * (y1 - y0)) / 100.0)
    }

    /// The saturation (16) at `rh_pct` and `temperature_c`: `X` from the
    /// isotherm, the density of water at `temperature_c`
    /// ([`crate::water::liquid_density_kg_m3`]).
    pub fn saturation(
        &self,
        rh_pct: f64,
        temperature_c: f64,
        porosity: f64,
        particle_density_kg_m3: f64,
    ) -> Result<f64> {
        let x = self.moisture_content(rh_pct)?;
        let rho_l = crate::water::liquid_density_kg_m3(temperature_c)?;
        saturation_from_moisture(x, porosity, particle_density_kg_m3, rho_l)
    }
}
