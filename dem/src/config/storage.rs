//! `[storage]`: the conditions of storage between bond creation and the
//! crush, when they are not constant: a history of (time, RH, T), from the
//! configuration or a CSV file, an optional user sorption isotherm, and a
//! spatial field that makes the conditions depend on position (height, or
//! depth below the free surface of a silo). Without a history (the
//! default) the run keeps the constant conditions of `[moisture]` and
//! `[bond]`, bit for bit. The rule that integrates a history is
//! `hygrobond_kernel::history`; the engine's side is `crate::conditions`;
//! docs/humidity-history.md describes both.

use super::Config;
use crate::error::DemError;
use hygrobond_kernel::history::{self, HistoryPoint, Isotherm, TABLE_4};
use hygrobond_kernel::ValidRange;
use serde::{Deserialize, Serialize};

/// At most this many history points or table rows (a bound on work and
/// memory; a day-night cycle in one-hour pieces over a year is 8760).
pub const MAX_ROWS: usize = 100_000;
/// At most this many bytes of `storage.history_csv`.
pub const MAX_CSV_BYTES: u64 = 16 << 20;

/// One point of `storage.history`: the conditions from `time_h` to the next
/// point (the last: to `bond.storage_time_h`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryRow {
    /// Time from the start of storage (h); the first point is at 0.
    pub time_h: f64,
    /// Relative humidity (%), at most `storage.critical_rh_pct`.
    pub rh_pct: f64,
    /// Temperature (°C), 0-100 (Table 3).
    pub temperature_c: f64,
}

impl From<HistoryRow> for HistoryPoint {
    fn from(r: HistoryRow) -> Self {
        HistoryPoint {
            time_h: r.time_h,
            rh_pct: r.rh_pct,
            temperature_c: r.temperature_c,
        }
    }
}

/// `storage.moisture`: where the saturation of each piece comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StorageMoisture {
    /// The sorption isotherm at the piece's RH (Table 4, or
    /// `storage.isotherm`), then (16) with the porosity of `[moisture]`.
    #[default]
    Isotherm,
    /// `moisture.saturation` throughout: the RH only bounds the history
    /// (CRH); the temperature sets the solubility.
    Saturation,
}

/// `storage.field`: how the conditions vary with position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FieldKind {
    /// The same history everywhere.
    #[default]
    Uniform,
    /// `storage.field_table` by height `z` (m) of the pair's midpoint.
    Height,
    /// `storage.field_table` by depth (m) of the pair's midpoint below the
    /// free surface (`storage.surface_z_m`, or the top of the packing).
    Depth,
}

/// One row of `storage.field_table`: at `coordinate_m` (height or depth),
/// the local conditions are `mean + amplitude (history(t) - mean) + offset`,
/// `mean` the time-weighted mean of the history over the storage time.
/// Linear between rows, constant beyond the first and the last.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldRow {
    /// Height or depth (m), strictly increasing from row to row.
    pub coordinate_m: f64,
    /// Fraction of the history's swing about its mean felt here, 0-1 (0:
    /// the mean only, deep in a silo; 1: the whole cycle, at the surface).
    pub amplitude: f64,
    /// Added to the relative humidity (%).
    pub rh_offset_pct: f64,
    /// Added to the temperature (°C).
    pub temperature_offset_c: f64,
}

/// The storage conditions (see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StorageConfig {
    /// The history, e.g. `[{ time_h = 0, rh_pct = 60, temperature_c = 20 },
    /// { time_h = 12, rh_pct = 70, temperature_c = 30 }]`; empty = constant
    /// conditions (`[moisture]`, `[bond]`).
    pub history: Vec<HistoryRow>,
    /// A CSV file of the history instead (header `time_h,rh_pct,temperature_c`,
    /// then one point a line; path relative to the working directory);
    /// "" = not used.
    pub history_csv: String,
    /// "isotherm" (default) or "saturation": the saturation of each piece.
    pub moisture: StorageMoisture,
    /// A user sorption isotherm `[[rh_pct, x_pct], ...]`, RH increasing, X
    /// non-decreasing; empty = Table 4 (urea, 25 °C).
    pub isotherm: Vec<[f64; 2]>,
    /// Critical relative humidity (%): a history above it is refused
    /// (urea: 72.5 % at 30 °C).
    pub critical_rh_pct: f64,
    /// "uniform" (default), "height" or "depth".
    pub field: FieldKind,
    /// The spatial field's rows (see [`FieldRow`]); empty with "uniform".
    pub field_table: Vec<FieldRow>,
    /// The free surface's height (m) for "depth"; used only if
    /// `surface_from_packing` is false.
    pub surface_z_m: f64,
    /// For "depth": the free surface is the top of the highest sphere.
    pub surface_from_packing: bool,
}

impl Default for StorageConfig {
    fn default() -> Self {
        Self {
            history: Vec::new(),
            history_csv: String::new(),
            moisture: StorageMoisture::Isotherm,
            isotherm: Vec::new(),
            critical_rh_pct: history::UREA_CRH_PCT,
            field: FieldKind::Uniform,
            field_table: Vec::new(),
            surface_z_m: 0.0,
            surface_from_packing: true,
        }
    }
}

fn err(key: &str, message: String) -> DemError {
    DemError::config(key, format!("{key}: {message}"))
}

impl StorageConfig {
    /// True if a history is given (inline or CSV): bonds are then sized by
    /// `crate::conditions`.
    pub fn has_history(&self) -> bool {
        !self.history.is_empty() || !self.history_csv.is_empty()
    }

    /// The history's points: `storage.history`, or the CSV file read
    /// (bounded: [`MAX_CSV_BYTES`], [`MAX_ROWS`]; errors name the file
    /// and the line).
    pub fn points(&self) -> Result<Vec<HistoryPoint>, DemError> {
        if self.history_csv.is_empty() {
            return Ok(self.history.iter().map(|&r| r.into()).collect());
        }
        read_csv(&self.history_csv)
    }

    /// The isotherm's two columns (RH %, X %): the user's, or Table 4's.
    pub fn isotherm_columns(&self) -> (Vec<f64>, Vec<f64>) {
        if self.isotherm.is_empty() {
            (
                hygrobond_kernel::moisture::SORPTION_RH_PCT.to_vec(),
                hygrobond_kernel::moisture::SORPTION_X_PCT.to_vec(),
            )
        } else {
            self.isotherm.iter().map(|r| (r[0], r[1])).unzip()
        }
    }
}

/// The first point of `points` that [`history::check_history`] refuses,
/// as `"point k (time_h = .., rh_pct = .., temperature_c = ..): "` (`k`
/// from 1, in the order given: the inline list's, or the CSV's data rows).
/// A prefix that fails makes every longer one fail, so the shortest failing
/// prefix is found by bisection.
fn first_bad_point(points: &[HistoryPoint], t_end: f64, crh: f64) -> String {
    let fails = |n: usize| history::check_history(&points[..n], t_end, crh).is_err();
    if points.is_empty() || !fails(points.len()) {
        return String::new();
    }
    let (mut lo, mut hi) = (1, points.len()); // fails(hi); the answer is in [lo, hi]
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if fails(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let p = points[hi - 1];
    format!(
        "point {hi} (time_h = {}, rh_pct = {}, temperature_c = {}): ",
        p.time_h, p.rh_pct, p.temperature_c
    )
}

/// Read a history CSV: a header line `time_h,rh_pct,temperature_c`, then
/// three numbers a line; blank lines and lines starting with `#` skipped.
pub fn read_csv(path: &str) -> Result<Vec<HistoryPoint>, DemError> {
    use std::io::Read;
    let key = "storage.history_csv";
    let file = std::fs::File::open(path).map_err(|e| err(key, format!("{path}: {e}")))?;
    let mut text = String::new();
    file.take(MAX_CSV_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| err(key, format!("{path}: {e}")))?;
    if text.len() as u64 > MAX_CSV_BYTES {
        return Err(err(
            key,
            format!("{path}: larger than {MAX_CSV_BYTES} bytes"),
        ));
    }
    let mut points = Vec::new();
    let mut header = false;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        let at = |m: String| err(key, format!("{path} line {}: {m}", n + 1));
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split(',').map(str::trim).collect();
        if !header {
            if cols != ["time_h", "rh_pct", "temperature_c"] {
                return Err(at(format!(
                    "expected the header time_h,rh_pct,temperature_c, found {line:?}"
                )));
            }
            header = true;
            continue;
        }
        if cols.len() != 3 {
            return Err(at(format!("expected 3 columns, found {}", cols.len())));
        }
        let mut v = [0.0; 3];
        for (dst, c) in v.iter_mut().zip(&cols) {
            *dst = c
                .parse::<f64>()
                .map_err(|_| at(format!("{c:?} is not a number")))?;
        }
        if points.len() == MAX_ROWS {
            return Err(at(format!("more than {MAX_ROWS} points")));
        }
        points.push(HistoryPoint {
            time_h: v[0],
            rh_pct: v[1],
            temperature_c: v[2],
        });
    }
    if points.is_empty() {
        return Err(err(key, format!("{path}: no points")));
    }
    Ok(points)
}

/// The time-weighted mean (RH %, T °C) of a checked history over
/// `storage_time_h` (the first point's values if that is 0).
pub fn mean_conditions(points: &[HistoryPoint], storage_time_h: f64) -> (f64, f64) {
    if storage_time_h <= 0.0 {
        return (points[0].rh_pct, points[0].temperature_c);
    }
    let (mut rh, mut t) = (0.0, 0.0);
    for (d, p) in history::pieces(points, storage_time_h) {
        rh += d * p.rh_pct;
        t += d * p.temperature_c;
    }
    (rh / storage_time_h, t / storage_time_h)
}

/// The local conditions of history point `p` under field row `f`:
/// `mean + a (p - mean) + offset`, written `p + (a - 1)(p - mean) + offset`
/// so that the identity row (a = 1, no offset) returns `p` exactly.
pub fn local(p: &HistoryPoint, mean: (f64, f64), f: &FieldRow) -> HistoryPoint {
    let swing = f.amplitude - 1.0;
    HistoryPoint {
        time_h: p.time_h,
        rh_pct: p.rh_pct + swing * (p.rh_pct - mean.0) + f.rh_offset_pct,
        temperature_c: p.temperature_c
            + swing * (p.temperature_c - mean.1)
            + f.temperature_offset_c,
    }
}

/// The field row at `coordinate` (m): linear between rows, constant beyond.
pub fn field_at(table: &[FieldRow], coordinate: f64) -> FieldRow {
    let uniform = FieldRow {
        coordinate_m: coordinate,
        amplitude: 1.0,
        rh_offset_pct: 0.0,
        temperature_offset_c: 0.0,
    };
    let (Some(first), Some(last)) = (table.first(), table.last()) else {
        return uniform;
    };
    if coordinate <= first.coordinate_m {
        return *first;
    }
    if coordinate >= last.coordinate_m {
        return *last;
    }
    let k = table
        .windows(2)
        .position(|w| coordinate <= w[1].coordinate_m)
        .unwrap_or(0);
    let (a, b) = (table[k], table[k + 1]);
    let s = (coordinate - a.coordinate_m) / (b.coordinate_m - a.coordinate_m);
    let lerp = |x: f64, y: f64| x + s * (y - x);
    FieldRow {
        coordinate_m: coordinate,
        amplitude: lerp(a.amplitude, b.amplitude),
        rh_offset_pct: lerp(a.rh_offset_pct, b.rh_offset_pct),
        temperature_offset_c: lerp(a.temperature_offset_c, b.temperature_offset_c),
    }
}

/// Check `[storage]` before any work: the CSV read, the history (first at
/// 0, times strictly increasing and below `bond.storage_time_h`, RH at most
/// the CRH, T in 0-100 °C), the isotherm (monotone) and that it covers every
/// RH of the history, the field table (coordinates increasing, amplitude in
/// 0-1) and that the local conditions stay in range everywhere (they are
/// linear in the rows, so the rows' extremes are checked).
pub fn check(c: &Config) -> Result<(), DemError> {
    let s = &c.run.storage;
    if !s.history.is_empty() && !s.history_csv.is_empty() {
        return Err(err(
            "storage.history_csv",
            "give the history inline (storage.history) or as a file (storage.history_csv), not both"
                .into(),
        ));
    }
    let (rh, x) = s.isotherm_columns();
    if !s.isotherm.is_empty() {
        Isotherm::new(&rh, &x).map_err(|e| {
            err(
                "storage.isotherm",
                format!("{e} (RH strictly increasing in 0-100 %, X non-decreasing, >= 2 rows)"),
            )
        })?;
    }
    if s.field_table.len() > MAX_ROWS || s.isotherm.len() > MAX_ROWS || s.history.len() > MAX_ROWS {
        return Err(err(
            "storage",
            format!("a table has more than {MAX_ROWS} rows"),
        ));
    }
    match s.field {
        FieldKind::Uniform if !s.field_table.is_empty() => {
            return Err(err(
                "storage.field_table",
                "set storage.field = \"height\" or \"depth\" to use a field table".into(),
            ))
        }
        FieldKind::Height | FieldKind::Depth if s.field_table.is_empty() => {
            return Err(err(
                "storage.field_table",
                "a height or depth field needs at least one row".into(),
            ))
        }
        _ => {}
    }
    for (k, w) in s.field_table.windows(2).enumerate() {
        if w[1].coordinate_m.partial_cmp(&w[0].coordinate_m) != Some(std::cmp::Ordering::Greater) {
            return Err(err(
                "storage.field_table",
                format!(
                    "row {}: coordinate_m = {} must exceed the row before's {}",
                    k + 2,
                    w[1].coordinate_m,
                    w[0].coordinate_m
                ),
            ));
        }
    }
    for (k, f) in s.field_table.iter().enumerate() {
        let finite = [f.coordinate_m, f.rh_offset_pct, f.temperature_offset_c]
            .iter()
            .all(|v| v.is_finite());
        if !finite || !ValidRange::closed(0.0, 1.0).contains(f.amplitude) {
            return Err(err(
                "storage.field_table",
                format!(
                    "row {}: values must be finite and amplitude in 0-1: {f:?}",
                    k + 1
                ),
            ));
        }
    }
    if !s.has_history() {
        return Ok(());
    }
    let points = s.points()?;
    let key = if s.history_csv.is_empty() {
        "storage.history"
    } else {
        "storage.history_csv"
    };
    let t_end = c.run.bond.storage_time_h;
    let why = |e: hygrobond_kernel::KernelError, what: &str| {
        let hint = match e.param {
            hygrobond_kernel::Param::RelativeHumidityPct => format!(
                " (above the critical relative humidity storage.critical_rh_pct = {} % urea \
                 deliquesces: no rule of the model holds there, see docs/humidity-history.md)",
                s.critical_rh_pct
            ),
            hygrobond_kernel::Param::StorageTimeH => format!(
                " (the first point at time_h = 0, times strictly increasing, below \
                 bond.storage_time_h = {t_end})"
            ),
            _ => String::new(),
        };
        err(key, format!("{what}{e}{hint}"))
    };
    history::check_history(&points, t_end, s.critical_rh_pct)
        .map_err(|e| why(e, &first_bad_point(&points, t_end, s.critical_rh_pct)))?;
    let iso = Isotherm::new(&rh, &x).unwrap_or(TABLE_4);
    let mean = mean_conditions(&points, t_end);
    let rows: Vec<FieldRow> = if s.field_table.is_empty() {
        vec![field_at(&[], 0.0)]
    } else {
        s.field_table.clone()
    };
    for f in &rows {
        let local_points: Vec<HistoryPoint> = points.iter().map(|p| local(p, mean, f)).collect();
        let at = if s.field == FieldKind::Uniform {
            String::new()
        } else {
            format!(
                "local conditions at storage.field_table coordinate_m = {}: ",
                f.coordinate_m
            )
        };
        history::check_history(&local_points, t_end, s.critical_rh_pct).map_err(|e| why(e, &at))?;
        if s.moisture == StorageMoisture::Isotherm {
            for p in &local_points {
                iso.moisture_content(p.rh_pct).map_err(|e| {
                    err(
                        key,
                        format!(
                            "{at}t = {} h: {e} (the isotherm's range; storage.isotherm sets another)",
                            p.time_h
                        ),
                    )
                })?;
            }
        }
    }
    Ok(())
}
