//! `hygrobond silo`: the silo scenario (fill, storage, discharge) with its
//! outputs in a [`RunDir`]: the discharge curve and the bonds against time
//! (CSV + PNG), the wall-stress profiles at the end of filling and of
//! storage (CSV + PNG), VTK moments, the two checkpoints, the effective
//! configuration and `result.json`. docs/silo.md describes the model.

use crate::error::CliError;
use crate::output::{self, RunDir, Status};
use crate::report::plot::{xy_chart, Series, Style};
use crate::report::progress::PhaseProgress;
use crate::run::threads::with_threads;
use hygrobond_dem::config::silo::SiloConfig;
use hygrobond_dem::experiment::silo::{
    self, discharge, fill, storage, ProfileRow, SiloCheckpoint, SiloObserver, SiloResult, Stage,
};
use hygrobond_dem::World;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::Instant;

/// The checkpoints.
pub const CHECKPOINT_FILLED: &str = "checkpoint_filled.json";
pub const CHECKPOINT_STORED: &str = "checkpoint_stored.json";
/// The discharge curve (mass and bonds against time).
pub const DISCHARGE_CSV: &str = "discharge.csv";
pub const DISCHARGE_PNG: &str = "discharge_mass.png";
pub const BONDS_PNG: &str = "bonds.png";
/// The stress profiles.
pub const PROFILE_FILLED_CSV: &str = "wall_stress_filled.csv";
pub const PROFILE_STORED_CSV: &str = "wall_stress_stored.csv";
pub const PROFILE_FILLED_PNG: &str = "wall_stress_filled.png";
pub const PROFILE_STORED_PNG: &str = "wall_stress_stored.png";
/// The effective configuration.
pub const CONFIG_FILE: &str = "config.toml";

/// Most VTK snapshots during the discharge.
pub const MAX_SNAPSHOTS: u64 = 9999;

/// Every file a run with `c` writes (relative paths): those `--overwrite` removes.
pub fn run_files(c: &SiloConfig) -> Vec<PathBuf> {
    let mut f: Vec<PathBuf> = [
        output::STATUS_FILE,
        CHECKPOINT_FILLED,
        CHECKPOINT_STORED,
        DISCHARGE_CSV,
        DISCHARGE_PNG,
        BONDS_PNG,
        PROFILE_FILLED_CSV,
        PROFILE_STORED_CSV,
        PROFILE_FILLED_PNG,
        PROFILE_STORED_PNG,
        CONFIG_FILE,
    ]
    .iter()
    .map(PathBuf::from)
    .collect();
    let mut moments: Vec<String> = ["filled", "stored", "end"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    if c.silo.vtk_every_s > 0.0 {
        let n =
            ((c.silo.discharge_time_s / c.silo.vtk_every_s).ceil() as u64 + 1).min(MAX_SNAPSHOTS);
        moments.extend((1..=n).map(|k| format!("discharge_{k:04}")));
    }
    for m in moments {
        for name in hygrobond_dem::io::vtk::file_names(&m) {
            f.push(Path::new("vtk").join(name));
        }
    }
    f
}

/// Options of `hygrobond silo`.
#[derive(Debug, Clone, Default)]
pub struct SiloOptions {
    pub config: Option<PathBuf>,
    pub set: Vec<String>,
    pub seed: Option<u64>,
    pub threads: Option<usize>,
    pub out: Option<PathBuf>,
    pub from_checkpoint: Option<PathBuf>,
    pub quiet: bool,
    pub overwrite: bool,
}

fn sources(o: &SiloOptions) -> Result<(Option<String>, Vec<String>), CliError> {
    let text = match &o.config {
        Some(p) => Some(crate::config_file::read_bounded("--config", p)?),
        None => None,
    };
    let mut overrides = o.set.clone();
    if let Some(s) = o.seed {
        overrides.push(format!("silo.seed={s}"));
    }
    if let Some(t) = o.threads {
        overrides.push(format!("numerics.threads={t}"));
    }
    Ok((text, overrides))
}

/// The configuration: file, then `--set`, then `--seed` and `--threads`.
pub fn load_config(o: &SiloOptions) -> Result<SiloConfig, CliError> {
    let (text, overrides) = sources(o)?;
    Ok(SiloConfig::load(text.as_deref(), &overrides)?)
}

/// Progress bars and the files of the run directory.
struct Outputs {
    dir: PathBuf,
    vtk: bool,
    progress: PhaseProgress,
    write_error: Option<CliError>,
}

impl Outputs {
    fn record(&mut self, r: Result<(), CliError>) {
        if let (Err(e), None) = (r, &self.write_error) {
            self.write_error = Some(e);
        }
    }
}

impl SiloObserver for Outputs {
    fn phase(&mut self, name: &str, budget: u64) {
        self.progress.start(name, budget);
    }

    fn progress(&mut self, steps: u64, status: &str) {
        self.progress.set(steps, status);
    }

    fn snapshot(&mut self, moment: &str, world: &World) {
        if self.vtk {
            let r = hygrobond_dem::io::vtk::write(world, &self.dir.join("vtk"), moment)
                .map_err(|e| CliError::new(e.to_string()));
            self.record(r);
        }
    }

    fn checkpoint(&mut self, cp: &SiloCheckpoint) {
        if self.progress.was_cut() {
            return; // an unfinished phase is no checkpoint
        }
        let name = match cp.stage {
            Stage::Filled => CHECKPOINT_FILLED,
            Stage::Stored => CHECKPOINT_STORED,
        };
        let r = output::write(&self.dir.join(name), cp.to_json().as_bytes());
        self.record(r);
        let (csv, png, title) = match cp.stage {
            Stage::Filled => (PROFILE_FILLED_CSV, PROFILE_FILLED_PNG, "end of filling"),
            Stage::Stored => (PROFILE_STORED_CSV, PROFILE_STORED_PNG, "end of storage"),
        };
        let rows = match (&cp.stage, &cp.storage) {
            (Stage::Stored, Some(s)) => &s.profile,
            _ => &cp.fill.profile,
        };
        let r = output::write_csv(&self.dir.join(csv), rows.iter());
        self.record(r);
        let r = plot_profile(&self.dir.join(png), rows, title);
        self.record(r);
    }

    fn stop(&self) -> bool {
        self.progress.stop()
    }
}

/// Stresses against height (kPa against m).
fn plot_profile(path: &Path, rows: &[ProfileRow], when: &str) -> Result<(), CliError> {
    let pick = |f: fn(&ProfileRow) -> f64| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.particles > 0)
            .map(|r| (r.z_m, f(r) / 1e3))
            .collect()
    };
    let series = [
        Series::new(
            "wall normal stress",
            pick(|r| r.wall_normal_stress_pa),
            Style::LineMarkers,
        ),
        Series::new(
            "vertical stress (bulk)",
            pick(|r| r.vertical_stress_pa),
            Style::LineMarkers,
        ),
        Series::new(
            "horizontal stress (bulk)",
            pick(|r| r.horizontal_stress_pa),
            Style::LineMarkers,
        ),
    ];
    if series.iter().all(|s| s.points.is_empty()) {
        return Ok(());
    }
    xy_chart(
        path,
        &format!("Stresses in the silo at the {when}"),
        "height above the outlet plane z (m)",
        "stress (kPa)",
        &series,
        false,
    )
}

/// The discharge curve and the bonds against time.
fn plot_discharge(dir: &Path, r: &SiloResult) -> Result<(), CliError> {
    let mass: Vec<(f64, f64)> = r
        .curve
        .iter()
        .map(|p| (p.time_s, p.discharged_mass_kg))
        .collect();
    xy_chart(
        &dir.join(DISCHARGE_PNG),
        &format!(
            "Discharged mass, outlet {:.0} mm ({})",
            r.outlet_diameter_m * 1e3,
            match r.mean_flow_rate_kg_s {
                Some(w) => format!("steady flow {w:.3} kg/s"),
                None => "no steady flow".into(),
            }
        ),
        "time since the slide opened (s)",
        "discharged mass (kg)",
        &[Series::new("discharged", mass, Style::Line)],
        false,
    )?;
    if r.bonds_created == 0 {
        return Ok(());
    }
    let s = |f: fn(&discharge::DischargePoint) -> u64, label: &str| {
        Series::new(
            label,
            r.curve.iter().map(|p| (p.time_s, f(p) as f64)).collect(),
            Style::Line,
        )
    };
    xy_chart(
        &dir.join(BONDS_PNG),
        "Bonds during the discharge",
        "time since the slide opened (s)",
        "bonds",
        &[
            s(|p| p.bonds_intact, "intact"),
            s(|p| p.bonds_broken_tensile, "broken in tension"),
            s(|p| p.bonds_broken_shear, "broken in shear"),
            s(|p| p.bonds_removed_with_particles, "left with a sphere"),
        ],
        false,
    )
}

/// A finished `hygrobond silo`.
#[derive(Debug)]
pub struct SiloRun {
    pub result: Option<SiloResult>,
    pub config: SiloConfig,
    pub out_dir: PathBuf,
    pub interrupted: Option<String>,
    pub write_error: Option<CliError>,
}

/// Run `hygrobond silo`. Errors of the configuration or the checkpoint
/// come before the output directory is touched.
pub fn execute(o: &SiloOptions) -> Result<SiloRun, CliError> {
    let started = Instant::now();
    let checkpoint =
        match &o.from_checkpoint {
            Some(path) => {
                let text = crate::config_file::read_checkpoint("--from-checkpoint", path)?;
                Some(SiloCheckpoint::from_json(&text).map_err(|e| {
                    CliError::new(format!("--from-checkpoint {}: {e}", path.display()))
                })?)
            }
            None => None,
        };
    let (text, overrides) = sources(o)?;
    let c = match &checkpoint {
        Some(cp) => {
            let made = SiloConfig {
                base: hygrobond_dem::config::Config {
                    packing: cp.packing,
                    run: Default::default(),
                },
                silo: cp.silo,
                bond_enabled: true,
            };
            SiloConfig::load_continuing(&made, text.as_deref(), &overrides)?
        }
        None => SiloConfig::load(text.as_deref(), &overrides)?,
    };
    if checkpoint.is_none() {
        let g = silo::geometry::Geometry::new(&c.silo, 0.0);
        fill::preflight(&c, &g)?;
    }
    let out_dir = o
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/silo-seed-{}", c.silo.seed)));
    let run_dir = RunDir::open(&out_dir, "silo", run_files(&c), o.overwrite)?;
    if c.base.run.output.vtk {
        std::fs::create_dir_all(out_dir.join("vtk"))
            .map_err(|e| CliError::new(format!("--out {}: {e}", out_dir.display())))?;
    }
    let flag = crate::run::uct::interrupt_flag()?;
    flag.store(false, Ordering::Relaxed);
    let mut progress = PhaseProgress::new(o.quiet, 10);
    progress.stop_on(flag);
    let mut outs = Outputs {
        dir: out_dir.clone(),
        vtk: c.base.run.output.vtk,
        progress,
        write_error: None,
    };
    let ran = with_threads(c.base.run.numerics.threads, || {
        let mut cp = match checkpoint {
            Some(cp) => cp,
            None => fill::run(&c, &mut outs)?,
        };
        if outs.progress.was_cut() {
            return Ok(None);
        }
        if cp.stage == Stage::Filled {
            cp = storage::run(&c, cp, &mut outs)?;
        }
        if outs.progress.was_cut() {
            return Ok(None);
        }
        Ok::<_, CliError>(Some(discharge::run(&c, cp, &mut outs, started)?))
    });
    let phase = outs.progress.phase.clone();
    let cut = outs.progress.was_cut();
    let mut write_error = outs.write_error.take();
    drop(outs);
    let result = match ran {
        Ok(r) => r,
        Err(e) if !cut => {
            let _ = run_dir.status(Status::Failed, Some(&e.to_string()), None);
            return Err(e);
        }
        Err(_) => None,
    };
    let keep = |e: &mut Option<CliError>, r: Result<(), CliError>| {
        if let (Err(x), None) = (r, &e) {
            *e = Some(x);
        }
    };
    if let Some(r) = &result {
        keep(
            &mut write_error,
            output::write_csv(&run_dir.path(DISCHARGE_CSV), r.curve.iter()),
        );
        keep(&mut write_error, plot_discharge(run_dir.dir(), r));
    }
    keep(
        &mut write_error,
        output::write(&run_dir.path(CONFIG_FILE), c.to_toml().as_bytes()),
    );
    if cut {
        let why = format!("SIGINT during the {phase} phase");
        let fields = serde_json::json!({ "phase": phase });
        keep(
            &mut write_error,
            run_dir.status(Status::Interrupted, Some(&why), Some(fields)),
        );
        return Ok(SiloRun {
            result,
            config: c,
            out_dir,
            interrupted: Some(why),
            write_error,
        });
    }
    let result = result.expect("not cut: the discharge ran");
    match &write_error {
        None => {
            let v = serde_json::to_value(&result).map_err(|e| CliError::new(e.to_string()))?;
            keep(
                &mut write_error,
                run_dir.status(Status::Complete, None, Some(v)),
            );
        }
        Some(e) => {
            let _ = run_dir.status(Status::Failed, Some(&e.to_string()), None);
        }
    }
    Ok(SiloRun {
        result: Some(result),
        config: c,
        out_dir,
        interrupted: None,
        write_error,
    })
}
