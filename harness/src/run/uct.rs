//! `hygrobond uct`: the paper's compression test with its outputs (CSV
//! curve, VTK moments, checkpoint, effective configuration, JSON summary).
//!
//! The output directory is a [`RunDir`]: `result.json` says `running`
//! from the start and `complete` (with the results, written last),
//! `interrupted` or `failed` at the end; an earlier run's directory is
//! refused without `--overwrite`. Every file is written atomically, and a
//! write error names the file while the result is still printed. SIGINT
//! stops the run between two steps: the curve so far is written, the
//! status is `interrupted`, the exit status 130 (a second SIGINT exits at
//! once).

use crate::error::CliError;
use crate::output::{self, RunDir, Status};
use crate::report::progress::PhaseProgress;
use crate::run::threads::with_threads;
use hygrobond_dem::config::Config;
use hygrobond_dem::experiment::uct::{self, Checkpoint, Observer, UctResult};
use hygrobond_dem::World;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Instant;

/// Name of the checkpoint file written after pre-compression.
pub const CHECKPOINT_FILE: &str = "checkpoint_precompressed.json";

/// The curve of the crush.
pub const CURVE_FILE: &str = "force_displacement.csv";

/// The effective configuration.
pub const CONFIG_FILE: &str = "config.toml";

/// The moments of the test written as VTK files (`vtk/<moment>_*.vtk`).
pub const MOMENTS: [&str; 5] = ["settled", "precompressed", "bonded", "peak", "end"];

/// Every file a run writes into its directory (relative paths): those an
/// `--overwrite` removes.
pub fn run_files() -> Vec<PathBuf> {
    let mut f: Vec<PathBuf> = [
        output::STATUS_FILE,
        CURVE_FILE,
        CONFIG_FILE,
        CHECKPOINT_FILE,
    ]
    .iter()
    .map(PathBuf::from)
    .collect();
    for m in MOMENTS {
        for name in hygrobond_dem::io::vtk::file_names(m) {
            f.push(Path::new("vtk").join(name));
        }
    }
    f
}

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
    /// Replace the files of an earlier run in `out` (`--overwrite`).
    pub overwrite: bool,
}

/// The text of `--config` and the overrides of `--set` and `--seed`.
fn sources(
    config: Option<&Path>,
    set: &[String],
    seed: Option<u64>,
) -> Result<(Option<String>, Vec<String>), CliError> {
    let text = match config {
        Some(p) => Some(crate::config_file::read_bounded("--config", p)?),
        None => None,
    };
    let mut overrides = set.to_vec();
    if let Some(s) = seed {
        overrides.push(format!("test.seed={s}"));
    }
    Ok((text, overrides))
}

/// Read the configuration: file, then `--set`, then `--seed`.
pub fn load_config(
    config: Option<&Path>,
    set: &[String],
    seed: Option<u64>,
) -> Result<Config, CliError> {
    let (text, overrides) = sources(config, set, seed)?;
    Ok(Config::load(text.as_deref(), &overrides)?)
}

/// The flag SIGINT sets (registered once per process; a second SIGINT
/// while it is set exits at once with 130).
pub(crate) fn interrupt_flag() -> Result<Arc<AtomicBool>, CliError> {
    static FLAG: OnceLock<Result<Arc<AtomicBool>, String>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let sig = signal_hook::consts::SIGINT;
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&flag))
            .and_then(|_| signal_hook::flag::register(sig, Arc::clone(&flag)))
            .map_err(|e| format!("cannot handle SIGINT: {e}"))?;
        Ok(flag)
    })
    .clone()
    .map_err(CliError::new)
}

/// Progress bars on stderr and the files of the output directory.
pub struct Outputs {
    dir: Option<PathBuf>,
    vtk: bool,
    progress: PhaseProgress,
    /// The first write error (the run goes on; the error is reported at the end).
    pub write_error: Option<CliError>,
    pub checkpoint_path: Option<PathBuf>,
}

impl Outputs {
    /// Outputs into `dir` (which must exist; `vtk/` is made here if VTK
    /// files are written).
    pub fn new(dir: Option<PathBuf>, vtk: bool, quiet: bool) -> Result<Self, CliError> {
        if let (Some(d), true) = (&dir, vtk) {
            std::fs::create_dir_all(d.join("vtk"))
                .map_err(|e| CliError::new(format!("--out {}: {e}", d.display())))?;
        }
        Ok(Self {
            dir,
            vtk,
            progress: PhaseProgress::new(quiet, 12),
            write_error: None,
            checkpoint_path: None,
        })
    }

    /// Stop at the next step once `flag` is set.
    pub fn stop_on(mut self, flag: Arc<AtomicBool>) -> Self {
        self.progress.stop_on(flag);
        self
    }

    /// True if a phase ended early because of [`Observer::stop`].
    pub fn was_cut(&self) -> bool {
        self.progress.was_cut()
    }

    fn record(&mut self, r: Result<(), CliError>) {
        if let Err(e) = r {
            if self.write_error.is_none() {
                self.write_error = Some(e);
            }
        }
    }
}

impl Observer for Outputs {
    fn phase(&mut self, name: &str, budget: u64) {
        self.progress.start(name, budget);
    }

    fn progress(&mut self, steps: u64, status: &str) {
        self.progress.set(steps, status);
    }

    fn snapshot(&mut self, moment: &str, world: &World) {
        if let (Some(d), true) = (&self.dir, self.vtk) {
            let r = hygrobond_dem::io::vtk::write(world, &d.join("vtk"), moment)
                .map_err(|e| CliError::new(e.to_string()));
            self.record(r);
        }
    }

    fn checkpoint(&mut self, cp: &Checkpoint) {
        if self.was_cut() {
            return; // an unfinished packing is no checkpoint
        }
        if let Some(d) = &self.dir {
            let path = d.join(CHECKPOINT_FILE);
            let r = output::write(&path, cp.to_json().as_bytes());
            if r.is_ok() {
                self.checkpoint_path = Some(path);
            }
            self.record(r);
        }
    }

    fn stop(&self) -> bool {
        self.progress.stop()
    }
}

/// Write the force-displacement curve as CSV (atomically).
pub fn write_curve(path: &Path, r: &UctResult) -> Result<(), CliError> {
    output::write_csv(path, &r.curve)
}

/// R1: the checks of `hygrobond uct` before anything is written or
/// allocated: the configuration's derived sizes, budgets, time step and
/// model (`experiment::preflight`), and the `--export-yade` directory.
fn preflight(opts: &UctOptions, c: &Config, cp: Option<&Checkpoint>) -> Result<(), CliError> {
    match cp {
        None => hygrobond_dem::experiment::preflight::check(c)?,
        Some(cp) => {
            hygrobond_dem::experiment::preflight::check_model(c)?;
            hygrobond_dem::experiment::preflight::check_run(
                c,
                cp.sample_height_m,
                Some(cp.time_step_s),
            )?;
        }
    }
    if let Some(dir) = opts
        .export_yade
        .as_deref()
        .filter(|d| d.exists() && !d.is_dir())
    {
        return Err(CliError::new(format!(
            "--export-yade {}: is an existing file, not a directory",
            dir.display()
        )));
    }
    Ok(())
}

/// A finished `hygrobond uct`: the result (none if interrupted before the
/// crush), and how it ended.
#[derive(Debug)]
pub struct UctRun {
    pub result: Option<UctResult>,
    pub config: Config,
    pub out_dir: PathBuf,
    /// Why the run stopped early (SIGINT), if it did.
    pub interrupted: Option<String>,
    /// The first output file that could not be written (the result is
    /// complete; print it, then report this).
    pub write_error: Option<CliError>,
}

/// Run `hygrobond uct`; the result is also written to the output dir.
/// Errors of the configuration or the checkpoint come before the output
/// directory is touched. From a checkpoint, the packing's keys come from
/// the checkpoint and setting one (`--config`, `--set`, `--seed`) is an
/// error naming it.
pub fn execute(opts: &UctOptions) -> Result<UctRun, CliError> {
    let started = Instant::now();
    let checkpoint = match &opts.from_checkpoint {
        Some(path) => {
            let at =
                |e: String| CliError::new(format!("--from-checkpoint {}: {e}", path.display()));
            let text = crate::config_file::read_checkpoint("--from-checkpoint", path)?;
            Some(Checkpoint::from_json(&text).map_err(|e| at(e.to_string()))?)
        }
        None => None,
    };
    let (text, overrides) = sources(opts.config.as_deref(), &opts.set, opts.seed)?;
    let c = match &checkpoint {
        Some(cp) => Config::load_continuing(&cp.packing, text.as_deref(), &overrides)?,
        None => Config::load(text.as_deref(), &overrides)?,
    };
    // R1: every check that needs no packing, before any file or allocation.
    preflight(opts, &c, checkpoint.as_ref())?;
    let out_dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/uct-seed-{}", c.packing.test.seed)));
    let run_dir = RunDir::open(&out_dir, "uct", run_files(), opts.overwrite)?;
    if opts.overwrite {
        let _ = std::fs::remove_dir(run_dir.path("vtk")); // only if empty
    }
    let flag = interrupt_flag()?;
    flag.store(false, Ordering::Relaxed);
    let mut outs = Outputs::new(Some(out_dir.clone()), c.run.output.vtk, opts.quiet)?.stop_on(flag);
    let ran = with_threads(c.run.numerics.threads, || {
        let cp = match checkpoint {
            Some(cp) => cp,
            None => uct::prepare_packing(&c, &mut outs)?,
        };
        if outs.was_cut() {
            return Ok(None);
        }
        if let Some(dir) = &opts.export_yade {
            crate::export::write(dir, &c, &cp)?;
        }
        Ok::<_, CliError>(Some(uct::crush_from(&c.run, cp, &mut outs, started)?))
    });
    let phase = outs.progress.phase.clone();
    let cut = outs.was_cut();
    let mut write_error = outs.write_error.take();
    drop(outs);
    let result = match ran {
        Ok(r) => r,
        Err(e) if !cut => {
            let _ = run_dir.status(Status::Failed, Some(&e.to_string()), None);
            return Err(e);
        }
        Err(_) => None, // stopped, and what was left undone failed: interrupted
    };
    let keep = |e: &mut Option<CliError>, r: Result<(), CliError>| {
        if let (Err(x), None) = (r, &e) {
            *e = Some(x);
        }
    };
    if cut {
        let why = format!("SIGINT during the {phase} phase");
        let mut fields = serde_json::json!({ "phase": phase });
        if let Some(r) = &result {
            keep(&mut write_error, write_curve(&run_dir.path(CURVE_FILE), r));
            fields["curve_rows"] = serde_json::json!(r.curve.len());
            fields["steps"] = serde_json::json!(r.steps);
        }
        keep(
            &mut write_error,
            run_dir.status(Status::Interrupted, Some(&why), Some(fields)),
        );
        return Ok(UctRun {
            result,
            config: c,
            out_dir,
            interrupted: Some(why),
            write_error,
        });
    }
    let result = result.expect("not cut: the crush ran");
    keep(
        &mut write_error,
        write_curve(&run_dir.path(CURVE_FILE), &result),
    );
    keep(
        &mut write_error,
        output::write(&run_dir.path(CONFIG_FILE), c.to_toml().as_bytes()),
    );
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
    Ok(UctRun {
        result: Some(result),
        config: c,
        out_dir,
        interrupted: None,
        write_error,
    })
}

/// Run `hygrobond uct` to its end; an interruption or a write error is an
/// error (see [`execute`] to keep the result beside them).
pub fn run(opts: &UctOptions) -> Result<(UctResult, Config), CliError> {
    let r = execute(opts)?;
    if let Some(why) = r.interrupted {
        return Err(CliError::new(format!("interrupted: {why}")));
    }
    if let Some(e) = r.write_error {
        return Err(e);
    }
    Ok((r.result.expect("complete"), r.config))
}
