//! `hygrobond uct`: the paper's compression test with its outputs (CSV
//! curve, VTK moments, checkpoint, effective configuration, JSON summary).

use crate::error::CliError;
use crate::run::threads::with_threads;
use hygrobond_dem::config::Config;
use hygrobond_dem::uct::{self, Checkpoint, Observer, UctResult};
use hygrobond_dem::world::World;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Name of the checkpoint file written after pre-compression.
pub const CHECKPOINT_FILE: &str = "checkpoint_precompressed.json";

/// Options of `hygrobond uct`.
#[derive(Debug, Clone, Default)]
pub struct UctOptions {
    pub config: Option<PathBuf>,
    pub set: Vec<String>,
    pub seed: Option<u64>,
    pub out: Option<PathBuf>,
    pub from_checkpoint: Option<PathBuf>,
    pub export_yade: Option<PathBuf>,
    pub quiet: bool,
}

/// Read the configuration: file, then `--set`, then `--seed`.
pub fn load_config(
    config: Option<&Path>,
    set: &[String],
    seed: Option<u64>,
) -> Result<Config, CliError> {
    let text = match config {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .map_err(|e| CliError::new(format!("--config {}: {e}", p.display())))?,
        ),
        None => None,
    };
    let mut overrides = set.to_vec();
    if let Some(s) = seed {
        overrides.push(format!("test.seed={s}"));
    }
    Config::load(text.as_deref(), &overrides).map_err(|e| CliError::new(e.0))
}

/// Progress bars on stderr and the files of the output directory.
pub struct Outputs {
    dir: Option<PathBuf>,
    vtk: bool,
    bar: Option<ProgressBar>,
    quiet: bool,
    started: Instant,
    pub checkpoint_path: Option<PathBuf>,
}

impl Outputs {
    pub fn new(dir: Option<PathBuf>, vtk: bool, quiet: bool) -> Result<Self, CliError> {
        if let Some(d) = &dir {
            std::fs::create_dir_all(d.join("vtk"))
                .map_err(|e| CliError::new(format!("--out {}: {e}", d.display())))?;
        }
        Ok(Self {
            dir,
            vtk,
            bar: None,
            quiet,
            started: Instant::now(),
            checkpoint_path: None,
        })
    }

    fn finish_bar(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

impl Observer for Outputs {
    fn phase(&mut self, name: &str, budget: u64) {
        self.finish_bar();
        if self.quiet {
            return;
        }
        let bar = ProgressBar::with_draw_target(Some(budget), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template(
                "{prefix:>12} [{elapsed_precise}] {bar:30} {pos}/{len} steps (limit) {msg}",
            )
            .expect("template")
            .progress_chars("=> "),
        );
        bar.set_prefix(name.to_string());
        self.bar = Some(bar);
    }

    fn progress(&mut self, steps: u64, status: &str) {
        if let Some(b) = &self.bar {
            b.set_position(steps);
            b.set_message(status.to_string());
        }
    }

    fn snapshot(&mut self, moment: &str, world: &World) {
        if let (Some(d), true) = (&self.dir, self.vtk) {
            let _ = hygrobond_dem::vtk::write(world, &d.join("vtk"), moment);
        }
    }

    fn checkpoint(&mut self, cp: &Checkpoint) {
        if let Some(d) = &self.dir {
            let path = d.join(CHECKPOINT_FILE);
            if std::fs::write(&path, cp.to_json()).is_ok() {
                self.checkpoint_path = Some(path);
            }
        }
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        self.finish_bar();
        let _ = self.started;
    }
}

/// The configuration of a run from a checkpoint: the packing's sections
/// (particles, walls, fill and geometry, time step) come from the
/// checkpoint; moisture, bond, output, the crushing keys, the contact
/// model and how to run (threads, orientations) from `c`, and its time step
/// if it sets one.
pub fn merge_with_checkpoint(c: &Config, cp: &Checkpoint) -> Config {
    let mut m = cp.config.clone();
    m.moisture = c.moisture;
    m.bond = c.bond.clone();
    m.output = c.output;
    m.test.plate_speed_m_s = c.test.plate_speed_m_s;
    m.test.max_strain = c.test.max_strain;
    m.test.stop_below_peak_fraction = c.test.stop_below_peak_fraction;
    m.numerics.local_damping_crush = c.numerics.local_damping_crush;
    m.numerics.threads = c.numerics.threads;
    m.numerics.track_orientation = c.numerics.track_orientation;
    m.numerics.parallel_min_particles = c.numerics.parallel_min_particles;
    // The YADE-comparable crush: its contact model and, if given, its time step.
    m.numerics.contact_model = c.numerics.contact_model.clone();
    if c.numerics.time_step_s > 0.0 {
        m.numerics.time_step_s = c.numerics.time_step_s;
    }
    m
}

/// Write the force-displacement curve as CSV.
pub fn write_curve(path: &Path, r: &UctResult) -> Result<(), CliError> {
    let err = |e: String| CliError::new(format!("{}: {e}", path.display()));
    let mut w = csv::Writer::from_path(path).map_err(|e| err(e.to_string()))?;
    for p in &r.curve {
        w.serialize(p).map_err(|e| err(e.to_string()))?;
    }
    w.flush().map_err(|e| err(e.to_string()))
}

/// Run `hygrobond uct`; returns the result (also written to the output dir).
pub fn run(opts: &UctOptions) -> Result<(UctResult, Config), CliError> {
    let c = load_config(opts.config.as_deref(), &opts.set, opts.seed)?;
    let out_dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/uct-seed-{}", c.test.seed)));
    let started = Instant::now();
    let (result, effective) = match &opts.from_checkpoint {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError::new(format!("--from-checkpoint {}: {e}", path.display())))?;
            let cp = Checkpoint::from_json(&text)
                .map_err(|e| CliError::new(format!("--from-checkpoint {}: {e}", path.display())))?;
            let effective = merge_with_checkpoint(&c, &cp);
            let mut outs = Outputs::new(Some(out_dir.clone()), effective.output.vtk, opts.quiet)?;
            let r = with_threads(effective.numerics.threads, || {
                if let Some(dir) = &opts.export_yade {
                    crate::export::write(dir, &effective, &cp)?;
                }
                uct::crush_from(&effective, cp, &mut outs, started).map_err(|e| CliError::new(e.0))
            })?;
            (r, effective)
        }
        None => {
            let mut outs = Outputs::new(Some(out_dir.clone()), c.output.vtk, opts.quiet)?;
            let r = with_threads(c.numerics.threads, || {
                let cp = uct::prepare_packing(&c, &mut outs).map_err(|e| CliError::new(e.0))?;
                if let Some(dir) = &opts.export_yade {
                    crate::export::write(dir, &c, &cp)?;
                }
                uct::crush_from(&c, cp, &mut outs, started).map_err(|e| CliError::new(e.0))
            })?;
            (r, c)
        }
    };
    write_curve(&out_dir.join("force_displacement.csv"), &result)?;
    std::fs::write(out_dir.join("config.toml"), effective.to_toml())
        .map_err(|e| CliError::new(e.to_string()))?;
    let summary =
        serde_json::to_string_pretty(&result).map_err(|e| CliError::new(e.to_string()))?;
    std::fs::write(out_dir.join("result.json"), summary)
        .map_err(|e| CliError::new(e.to_string()))?;
    Ok((result, effective))
}
