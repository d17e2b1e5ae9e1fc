//! `hygrobond silo sweep`: the silo's studies (issue 15): runs of
//! `hygrobond silo` over the values of one key and several seeds, one CSV row
//! per run, and the plots of the outcome (docs/silo-validation.md).
//!
//! * `outlet-diameter` (`silo.outlet_diameter_m`): the Beverloo check without
//!   bonds (`--set bond.enabled=false`), and the critical outlet diameter
//!   with bonds;
//! * `fill-height` (`silo.fill_height_m`): the rate's independence of the head;
//! * `storage-time` (`bond.storage_time_h`), `saturation` (`moisture.saturation`):
//!   the caking studies and the critical storage time.
//!
//! Each run is a child process of this same binary, `hygrobond silo --json
//! --quiet --overwrite --set KEY=VALUE --set silo.seed=SEED --out
//! OUT/runs/KEY-VALUE-seed-SEED` plus the sweep's `--config`/`--set`: a run
//! is exactly what a user gets from the command line, every run keeps its
//! own directory (profiles, VTK, result.json), and the runs of a sweep can go
//! side by side (`--jobs`).

use crate::cli::SiloSweepCli;
use crate::error::CliError;
use crate::output;
use crate::verify::silo::caking::{self, ArchesWhen, Outcome};
use crate::verify::silo::{janssen, load, report, studies};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

/// The profile at the end of filling that `hygrobond silo` writes into its run directory.
pub const PROFILE_FILLED_CSV: &str = "wall_stress_filled.csv";

/// Which key a silo sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum SiloSweepKind {
    OutletDiameter,
    FillHeight,
    StorageTime,
    Saturation,
}

impl SiloSweepKind {
    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::OutletDiameter => "outlet-diameter",
            Self::FillHeight => "fill-height",
            Self::StorageTime => "storage-time",
            Self::Saturation => "saturation",
        }
    }

    /// The configuration key varied (and the unit of `--values`).
    pub fn key(self) -> &'static str {
        match self {
            Self::OutletDiameter => "silo.outlet_diameter_m",
            Self::FillHeight => "silo.fill_height_m",
            Self::StorageTime => "bond.storage_time_h",
            Self::Saturation => "moisture.saturation",
        }
    }

    /// The plot's axis label.
    pub fn axis(self) -> &'static str {
        match self {
            Self::OutletDiameter => "outlet diameter D0 (m)",
            Self::FillHeight => "fill height H (m)",
            Self::StorageTime => "storage time (h)",
            Self::Saturation => "liquid saturation S (-)",
        }
    }

    /// In which direction arching grows with the value.
    pub fn arches_when(self) -> ArchesWhen {
        match self {
            Self::OutletDiameter => ArchesWhen::Below,
            _ => ArchesWhen::Above,
        }
    }

    /// Stem of the output files: `silo_sweep_outlet_diameter`, ...
    pub fn file_stem(self) -> String {
        format!("silo_sweep_{}", self.name().replace('-', "_"))
    }
}

/// One run of a sweep: the key's value, the seed and what `hygrobond silo
/// --json` reported (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    pub key: String,
    pub value: f64,
    pub seed: u64,
    pub particles: u64,
    pub particle_diameter_m: f64,
    pub silo_diameter_m: f64,
    /// Bulk density at the end of storage, kg/m^3.
    pub bulk_density_kg_m3: f64,
    /// Bulk density at the end of filling (Janssen's), kg/m^3.
    pub bulk_density_filled_kg_m3: Option<f64>,
    pub fill_height_m: f64,
    pub outlet_diameter_m: f64,
    pub bonds_created: u64,
    pub discharged_mass_kg: f64,
    pub residual_mass_kg: f64,
    /// `discharged / (discharged + residual)`.
    pub discharged_fraction: f64,
    pub flow_stopped: bool,
    /// Empty when no arch formed.
    pub arch_height_m: Option<f64>,
    pub mean_flow_rate_kg_s: f64,
    pub wall_friction: f64,
    pub lateral_pressure_ratio: Option<f64>,
    /// The wall friction mobilised at the end of filling (wall shear over
    /// wall normal stress, middle of the fill); empty in sweeps of before
    /// 2026-12-22.
    #[serde(default)]
    pub wall_friction_mobilised: Option<f64>,
    pub wall_time_s: f64,
    /// The run's directory, relative to the sweep's output directory.
    pub run_dir: String,
}

impl SweepRow {
    pub fn outcome(&self) -> Outcome {
        Outcome {
            value: self.value,
            seed: self.seed,
            discharged_fraction: self.discharged_fraction,
            flow_stopped: self.flow_stopped,
        }
    }
}

fn field<'a>(v: &'a serde_json::Value, name: &str) -> Result<&'a serde_json::Value, CliError> {
    v.get(name)
        .ok_or_else(|| CliError::new(format!("hygrobond silo --json: no key '{name}'")))
}

fn num(v: &serde_json::Value, name: &str) -> Result<f64, CliError> {
    field(v, name)?
        .as_f64()
        .ok_or_else(|| CliError::new(format!("hygrobond silo --json: '{name}' is not a number")))
}

fn opt_num(v: &serde_json::Value, name: &str) -> Result<Option<f64>, CliError> {
    match v.get(name) {
        None | Some(serde_json::Value::Null) => Ok(None),
        Some(x) => x.as_f64().map(Some).ok_or_else(|| {
            CliError::new(format!(
                "hygrobond silo --json: '{name}' is not a number or null"
            ))
        }),
    }
}

/// The row of one run from its `--json` object.
pub fn row_from_json(
    kind: SiloSweepKind,
    value: f64,
    seed: u64,
    run_dir: &str,
    v: &serde_json::Value,
) -> Result<SweepRow, CliError> {
    let discharged = num(v, "discharged_mass_kg")?;
    let residual = num(v, "residual_mass_kg")?;
    let total = discharged + residual;
    Ok(SweepRow {
        key: kind.key().to_string(),
        value,
        seed,
        particles: num(v, "particles")? as u64,
        particle_diameter_m: num(v, "particle_diameter_m")?,
        silo_diameter_m: num(v, "silo_diameter_m")?,
        bulk_density_kg_m3: num(v, "bulk_density_kg_m3")?,
        bulk_density_filled_kg_m3: opt_num(v, "bulk_density_filled_kg_m3")?,
        fill_height_m: num(v, "fill_height_m")?,
        outlet_diameter_m: num(v, "outlet_diameter_m")?,
        bonds_created: num(v, "bonds_created")? as u64,
        discharged_mass_kg: discharged,
        residual_mass_kg: residual,
        discharged_fraction: if total > 0.0 { discharged / total } else { 0.0 },
        flow_stopped: field(v, "flow_stopped")?.as_bool().ok_or_else(|| {
            CliError::new("hygrobond silo --json: 'flow_stopped' is not a boolean")
        })?,
        arch_height_m: opt_num(v, "arch_height_m")?,
        mean_flow_rate_kg_s: opt_num(v, "mean_flow_rate_kg_s")?.unwrap_or(0.0),
        wall_friction: num(v, "wall_friction")?,
        lateral_pressure_ratio: opt_num(v, "lateral_pressure_ratio")?,
        wall_friction_mobilised: opt_num(v, "wall_friction_mobilised")?,
        wall_time_s: num(v, "wall_time_s")?,
        run_dir: run_dir.to_string(),
    })
}

/// What runs one silo simulation: the real one spawns `hygrobond silo`; the
/// tests give synthetic answers.
pub trait SiloRunner: Sync {
    /// `hygrobond silo --json` with `args` (the sweep's and the run's own).
    fn run(&self, args: &[String]) -> Result<serde_json::Value, CliError>;
}

/// Runs `hygrobond silo` as a child process of this binary.
pub struct ChildProcess {
    pub exe: PathBuf,
}

impl ChildProcess {
    fn output(&self, args: &[String]) -> Result<String, CliError> {
        let out = Command::new(&self.exe)
            .arg("silo")
            .args(args)
            .output()
            .map_err(|e| CliError::new(format!("cannot start {}: {e}", self.exe.display())))?;
        if !out.status.success() {
            return Err(CliError::new(format!(
                "hygrobond silo {} failed ({}): {}",
                args.join(" "),
                out.status,
                String::from_utf8_lossy(&out.stderr).trim()
            )));
        }
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    }
}

impl SiloRunner for ChildProcess {
    fn run(&self, args: &[String]) -> Result<serde_json::Value, CliError> {
        let mut a = vec![
            "--json".to_string(),
            "--quiet".to_string(),
            "--overwrite".to_string(),
        ];
        a.extend_from_slice(args);
        let text = self.output(&a)?;
        serde_json::from_str(text.trim())
            .map_err(|e| CliError::new(format!("hygrobond silo --json: not one JSON object: {e}")))
    }
}

/// A sweep to run.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPlan {
    pub kind: SiloSweepKind,
    pub values: Vec<f64>,
    pub seeds: Vec<u64>,
    /// `--config FILE` and `--set K=V` of every run.
    pub base_args: Vec<String>,
    pub out: PathBuf,
    /// Runs side by side.
    pub jobs: usize,
}

/// The run directory of one (value, seed), relative to the sweep's `out`.
pub fn run_dir(kind: SiloSweepKind, value: f64, seed: u64) -> String {
    format!("runs/{}-{value}-seed-{seed}", kind.name())
}

/// Run every (value, seed) of `plan` (values outer, seeds inner; rows in
/// that order whatever `jobs`), with `progress` called after each run.
pub fn run_plan(
    plan: &SweepPlan,
    runner: &dyn SiloRunner,
    progress: &(dyn Fn(&SweepRow) + Sync),
) -> Result<Vec<SweepRow>, CliError> {
    let jobs: Vec<(f64, u64)> = plan
        .values
        .iter()
        .flat_map(|&v| plan.seeds.iter().map(move |&s| (v, s)))
        .collect();
    let results: Mutex<Vec<Option<Result<SweepRow, CliError>>>> =
        Mutex::new(vec![None; jobs.len()]);
    let next = Mutex::new(0usize);
    let work = || loop {
        let i = {
            let mut n = next.lock().expect("not poisoned");
            let i = *n;
            *n += 1;
            i
        };
        let Some(&(value, seed)) = jobs.get(i) else {
            break;
        };
        let dir = run_dir(plan.kind, value, seed);
        let mut a = plan.base_args.clone();
        a.extend([
            "--set".to_string(),
            format!("{}={value}", plan.kind.key()),
            "--set".to_string(),
            format!("silo.seed={seed}"),
            "--out".to_string(),
            plan.out.join(&dir).display().to_string(),
        ]);
        let r = runner
            .run(&a)
            .and_then(|j| row_from_json(plan.kind, value, seed, &dir, &j));
        if let Ok(row) = &r {
            progress(row);
        }
        results.lock().expect("not poisoned")[i] = Some(r);
    };
    std::thread::scope(|s| {
        for _ in 0..plan.jobs.max(1) {
            s.spawn(work);
        }
    });
    results
        .into_inner()
        .expect("not poisoned")
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}

/// Parse `--values`/`--seeds` lists: comma-separated numbers.
pub fn parse_list<T: std::str::FromStr>(text: &str, flag: &str) -> Result<Vec<T>, CliError> {
    text.split(',')
        .map(|s| {
            s.trim()
                .parse()
                .map_err(|_| CliError::new(format!("{flag}: '{s}' is not a number")))
        })
        .collect()
}

/// Write the sweep's CSV and plots into `out`; returns the files written.
pub fn write_outputs(
    kind: SiloSweepKind,
    rows: &[SweepRow],
    out: &Path,
) -> Result<Vec<PathBuf>, CliError> {
    std::fs::create_dir_all(out)
        .map_err(|e| CliError::new(format!("cannot create {}: {e}", out.display())))?;
    let stem = kind.file_stem();
    let csv = out.join(format!("{stem}.csv"));
    output::write_csv(&csv, rows)?;
    let mut files = vec![csv];
    files.extend(report::sweep_plots(kind, rows, out, &stem)?);
    // Janssen at the end of filling: the first seed of each value.
    let mut seen: Vec<f64> = Vec::new();
    for r in rows {
        if seen.contains(&r.value) {
            continue;
        }
        seen.push(r.value);
        if let Some((c, pts)) = janssen_of_run(r, out)? {
            let path = out.join(format!("{stem}_janssen_{}.png", r.value));
            report::janssen_plot(&path, &c, &pts)?;
            files.push(path);
        }
    }
    Ok(files)
}

/// A run's Janssen comparison and its measured `(z, wall normal stress)` points.
pub type JanssenOfRun = (janssen::Comparison, Vec<(f64, f64)>);

/// The wall-stress profile at the end of filling of `row`'s run
/// (`OUT/RUN_DIR/wall_stress_filled.csv`) compared with Janssen's solution;
/// `None` when the run wrote no profile or measured no lateral ratio.
pub fn janssen_of_run(row: &SweepRow, out: &Path) -> Result<Option<JanssenOfRun>, CliError> {
    let path = out.join(&row.run_dir).join(PROFILE_FILLED_CSV);
    if !path.is_file() {
        return Ok(None);
    }
    let profile = load::profile(&path)?;
    let rho = row
        .bulk_density_filled_kg_m3
        .unwrap_or(row.bulk_density_kg_m3);
    let Some(j) = studies::janssen_of(row, rho) else {
        return Ok(None);
    };
    let pts = profile
        .iter()
        .map(|p| (p.z_m, p.wall_normal_stress_pa))
        .collect();
    Ok(studies::janssen_check(&profile, j, row.particle_diameter_m).map(|c| (c, pts)))
}

/// One line per run with a profile: Janssen's comparison at the end of filling.
pub fn render_janssen(rows: &[SweepRow], out: &Path) -> Result<String, CliError> {
    let mut s = String::new();
    for r in rows {
        if let Some((c, _)) = janssen_of_run(r, out)? {
            let profile = load::profile(&out.join(&r.run_dir).join(PROFILE_FILLED_CSV))?;
            if let Some((mu, k)) =
                studies::janssen_fitted(&profile, c.janssen, r.particle_diameter_m)
            {
                s.push_str(&format!(
                    "  best-fitting mu_w = {mu:.3} (with the measured K), K = {k:.3} (with mu_w)\n"
                ));
            }
            s.push_str(&format!(
                "Janssen {}={} seed {}: mu_w = {:.3}, K = {:.3}, {} slices, relative RMS deviation {:.3}, level ratio {:.3}\n",
                r.key, r.value, r.seed, c.janssen.wall_friction, c.janssen.lateral_ratio, c.compared,
                c.relative_rms_error, c.level_ratio
            ));
        }
    }
    Ok(s)
}

/// The summary printed after a sweep: per value, seeds, discharged fraction
/// (mean, min-max), arched seeds, mean rate; the critical value if any.
pub fn render(kind: SiloSweepKind, rows: &[SweepRow]) -> String {
    let outcomes: Vec<Outcome> = rows.iter().map(SweepRow::outcome).collect();
    let pts = caking::points(&outcomes);
    let mut s = format!("silo sweep over {} ({} runs)\n", kind.key(), rows.len());
    s.push_str("      value  seeds  fraction mean [min, max]  arched  rate (kg/s)\n");
    for p in &pts {
        let rate: Vec<f64> = rows
            .iter()
            .filter(|r| r.value == p.value)
            .map(|r| r.mean_flow_rate_kg_s)
            .collect();
        s.push_str(&format!(
            "{:>11.5}  {:>5}  {:.3} [{:.3}, {:.3}]        {}/{}    {:.4}\n",
            p.value,
            p.runs,
            p.mean_fraction,
            p.min_fraction,
            p.max_fraction,
            p.arched,
            p.runs,
            rate.iter().sum::<f64>() / rate.len() as f64
        ));
    }
    match caking::critical(&pts, kind.arches_when()) {
        Some(c) => s.push_str(&format!(
            "critical {}: between {} (flows) and {} (arches), estimate {:.5}\n",
            kind.key(),
            c.flowing_value,
            c.arching_value,
            c.estimate
        )),
        None => s.push_str("no critical value in the swept range\n"),
    }
    s
}

/// `hygrobond silo sweep`: run the plan, write the CSV and plots, print the
/// summary (or one JSON object with the rows and files).
pub fn run_cli(cli: &SiloSweepCli) -> Result<(), CliError> {
    let values: Vec<f64> = parse_list(&cli.values, "--values")?;
    let seeds: Vec<u64> = parse_list(&cli.seeds, "--seeds")?;
    if values.is_empty() || seeds.is_empty() {
        return Err(CliError::new(
            "--values and --seeds need at least one number each",
        ));
    }
    let mut base_args = Vec::new();
    if let Some(c) = &cli.config {
        base_args.extend(["--config".to_string(), c.display().to_string()]);
    }
    for s in &cli.set {
        base_args.extend(["--set".to_string(), s.clone()]);
    }
    let out = cli
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(cli.kind.file_stem()));
    let plan = SweepPlan {
        kind: cli.kind,
        values,
        seeds,
        base_args,
        out: out.clone(),
        jobs: cli.jobs,
    };
    let exe = std::env::current_exe()
        .map_err(|e| CliError::new(format!("cannot find this executable: {e}")))?;
    let total = plan.values.len() * plan.seeds.len();
    let done = Mutex::new(0usize);
    let quiet = cli.quiet || cli.json;
    let rows = run_plan(&plan, &ChildProcess { exe }, &|r| {
        let mut n = done.lock().expect("not poisoned");
        *n += 1;
        if !quiet {
            eprintln!(
                "[{}/{total}] {}={} seed {}: fraction {:.3}, stopped {}, rate {:.4} kg/s, {:.0} s",
                *n,
                r.key,
                r.value,
                r.seed,
                r.discharged_fraction,
                r.flow_stopped,
                r.mean_flow_rate_kg_s,
                r.wall_time_s
            );
        }
    })?;
    let files = write_outputs(plan.kind, &rows, &out)?;
    if cli.json {
        let j = serde_json::json!({
            "kind": plan.kind,
            "key": plan.kind.key(),
            "rows": rows,
            "files": files,
        });
        println!("{j}");
    } else {
        print!("{}", render(plan.kind, &rows));
        print!("{}", render_janssen(&rows, &out)?);
        for f in &files {
            println!("wrote {}", f.display());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::verify::silo::beverloo::{self, Discharge};

    /// Synthetic silo: an exact Beverloo rate (C = 0.6, k = 1.5) and an
    /// arch when the outlet is below 5 d, read from the run's `--set`s.
    struct Synthetic;

    fn set_value(args: &[String], key: &str) -> Option<f64> {
        args.iter()
            .filter_map(|a| a.strip_prefix(&format!("{key}=")))
            .next_back()
            .and_then(|v| v.parse().ok())
    }

    impl SiloRunner for Synthetic {
        fn run(&self, args: &[String]) -> Result<serde_json::Value, CliError> {
            let d = 0.006;
            let d0 = set_value(args, "silo.outlet_diameter_m").unwrap_or(0.05);
            let seed = set_value(args, "silo.seed").unwrap();
            let rho = 800.0 + seed; // seeds pack a little differently
            let arch = d0 < 5.0 * d;
            let w = if arch {
                0.0
            } else {
                0.6 * rho * 9.81_f64.sqrt() * (d0 - 1.5 * d).powf(2.5)
            };
            Ok(serde_json::json!({
                "particles": 2000, "particle_diameter_m": d, "bulk_density_kg_m3": rho,
                "fill_height_m": 0.3, "silo_diameter_m": 0.15, "outlet_diameter_m": d0, "bonds_created": 0,
                "discharged_mass_kg": if arch { 0.01 } else { 1.0 }, "residual_mass_kg": if arch { 0.99 } else { 0.0 },
                "mean_flow_rate_kg_s": w, "flow_stopped": arch,
                "arch_height_m": if arch { serde_json::json!(0.01) } else { serde_json::Value::Null },
                "wall_time_s": 1.0, "wall_friction": 0.3, "lateral_pressure_ratio": 0.5,
            }))
        }
    }

    #[test]
    fn a_sweep_gives_ordered_rows_the_fit_and_the_critical_outlet() {
        let dir = std::env::temp_dir().join(format!("silo-sweep-test-{}", std::process::id()));
        let plan = SweepPlan {
            kind: SiloSweepKind::OutletDiameter,
            values: vec![0.024, 0.036, 0.048, 0.06],
            seeds: vec![1, 2],
            base_args: vec!["--set".into(), "bond.enabled=false".into()],
            out: dir.clone(),
            jobs: 3,
        };
        let rows = run_plan(&plan, &Synthetic, &|_| {}).unwrap();
        let order: Vec<(f64, u64)> = rows.iter().map(|r| (r.value, r.seed)).collect();
        assert_eq!(order[..3], [(0.024, 1), (0.024, 2), (0.036, 1)]);
        assert_eq!(rows[0].discharged_fraction, 0.01);
        assert_eq!(rows[0].arch_height_m, Some(0.01));
        assert_eq!(rows[2].arch_height_m, None);
        let flowing: Vec<Discharge> = rows
            .iter()
            .filter(|r| !r.flow_stopped)
            .map(|r| Discharge {
                outlet_diameter_m: r.outlet_diameter_m,
                particle_diameter_m: r.particle_diameter_m,
                bulk_density_kg_m3: r.bulk_density_kg_m3,
                flow_rate_kg_s: r.mean_flow_rate_kg_s,
            })
            .collect();
        let f = beverloo::fit(&flowing, 9.81).unwrap();
        assert!(
            (f.c - 0.6).abs() < 1e-9 && (f.k - 1.5).abs() < 1e-9,
            "{f:?}"
        );
        let text = render(plan.kind, &rows);
        assert!(
            text.contains("between 0.036 (flows) and 0.024 (arches)"),
            "{text}"
        );
        // An exact Janssen profile in the first run's directory (K = 0.5 and
        // mu_w = 0.3 of the synthetic JSON): its comparison is at round-off.
        let j = studies::janssen_of(&rows[0], rows[0].bulk_density_kg_m3).unwrap();
        let mut text = String::from("z_m,wall_normal_stress_pa\n");
        for i in 0..25 {
            let z = 0.012 * (f64::from(i) + 0.5);
            text.push_str(&format!("{z},{}\n", j.wall_normal_stress(z)));
        }
        let run = dir.join(&rows[0].run_dir);
        std::fs::create_dir_all(&run).unwrap();
        std::fs::write(run.join(PROFILE_FILLED_CSV), text).unwrap();
        let (c, pts) = janssen_of_run(&rows[0], &dir).unwrap().unwrap();
        assert_eq!(pts.len(), 25);
        assert!(c.relative_rms_error < 1e-14, "{c:?}");
        assert!(janssen_of_run(&rows[1], &dir).unwrap().is_none());
        let files = write_outputs(plan.kind, &rows, &dir).unwrap();
        assert!(files
            .iter()
            .any(|f| f.to_string_lossy().contains("janssen_0.024")));
        let back: Vec<SweepRow> = csv::Reader::from_path(&files[0])
            .unwrap()
            .deserialize()
            .collect::<Result<_, _>>()
            .unwrap();
        assert_eq!(back, rows);
        assert!(files.iter().all(|f| f.is_file()));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn lists_parse_and_name_the_flag() {
        assert_eq!(
            parse_list::<f64>("0.1, 0.2", "--values").unwrap(),
            vec![0.1, 0.2]
        );
        assert!(parse_list::<u64>("1,x", "--seeds")
            .unwrap_err()
            .0
            .contains("--seeds"));
    }
}
