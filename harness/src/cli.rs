//! The command line: every clap struct of `hygrobond` (parsed in `main.rs`,
//! whose `run` dispatches them to the library).

use crate::run::calibrate::{DEFAULT_MAX_ITERATIONS, DEFAULT_REL_TOL};
use crate::run::silo_sweep::SiloSweepKind;
use crate::run::sweep::{SweepKind, DEFAULT_SEEDS};
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

/// `hygrobond`.
#[derive(Parser)]
#[command(
    name = "hygrobond",
    version,
    about = "Hygroscopic solid-bridge DEM toolkit (Haber & Kartnig 2020)"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// `--method` of `hygrobond bond`.
#[derive(Clone, Copy, ValueEnum)]
pub enum Method {
    /// The paper's cubic (9)-(12), closed-form root
    Cubic,
    /// The exact toroidal isobar, bracketed root
    Exact,
}

/// The subcommands.
#[derive(Subcommand)]
pub enum Command {
    /// Liquid bridge of a bulk state: mean filling angle (2), pressure F_pK (8); with a gap, the exact and cubic bridges
    Bridge {
        /// Liquid saturation S (-), fraction of the pore volume
        #[arg(long, allow_hyphen_values = true, required_unless_present_any = ["f_pk", "volume_over_dp3"])]
        saturation: Option<f64>,
        /// Bulk porosity eps (-)
        #[arg(long, allow_hyphen_values = true, required_unless_present_any = ["f_pk", "volume_over_dp3"])]
        porosity: Option<f64>,
        /// Two-sphere bridge: laplace-young (exact) or toroid (for two radii); lengths over the larger diameter
        #[arg(long, value_enum)]
        geometry: Option<crate::bridge_cmd::Geometry>,
        /// Two-sphere bridge: Q = R_small / R_large (default 1)
        #[arg(long, allow_hyphen_values = true)]
        radius_ratio: Option<f64>,
        /// Two-sphere bridge: dimensionless capillary pressure F_pK = p_K dp / gamma
        #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["saturation", "porosity", "volume_over_dp3"])]
        f_pk: Option<f64>,
        /// Two-sphere bridge: liquid volume V / dp^3 (laplace-young)
        #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["saturation", "porosity"])]
        volume_over_dp3: Option<f64>,
        /// Surface gap over particle diameter a/dp (-), negative for overlap
        #[arg(long, allow_hyphen_values = true)]
        gap_ratio: Option<f64>,
        /// Contact angle delta (degrees); the cubic needs 0
        #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
        contact_angle_deg: f64,
        /// Compute outside the model's validity range, flagged as extrapolated
        #[arg(long)]
        permissive: bool,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// Bond radius of a pair at its gap after a storage time, (2)-(14)
    Bond {
        /// Liquid saturation S (-)
        #[arg(long, allow_hyphen_values = true)]
        saturation: f64,
        /// Bulk porosity eps (-)
        #[arg(long, allow_hyphen_values = true)]
        porosity: f64,
        /// Surface gap over particle diameter a/dp (-), negative for overlap
        #[arg(long, allow_hyphen_values = true)]
        gap_ratio: f64,
        /// Storage time t_storage (h)
        #[arg(long, allow_hyphen_values = true)]
        storage_time_h: f64,
        /// Crystallisation time t63 (h), at which 63 % of the bond has grown
        #[arg(long, allow_hyphen_values = true)]
        t63_h: f64,
        /// Solubility L of the solid in the liquid (g/g), equation (14); default 1, equation (13)
        #[arg(long, allow_hyphen_values = true, conflicts_with = "temperature_c")]
        solubility: Option<f64>,
        /// Temperature (°C) for the solubility of urea, Table 3 (0-100 °C)
        #[arg(long, allow_hyphen_values = true)]
        temperature_c: Option<f64>,
        /// Contact angle delta (degrees)
        #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
        contact_angle_deg: f64,
        /// How the local filling angle is found (the paper's route, without --geometry)
        #[arg(long, value_enum, default_value_t = Method::Cubic)]
        method: Method,
        /// Two unequal spheres: toroid (for two radii) or laplace-young; lengths over the larger diameter
        #[arg(long, value_enum)]
        geometry: Option<crate::bridge_cmd::Geometry>,
        /// Two unequal spheres: Q = R_small / R_large (default 1; alone it selects the toroid)
        #[arg(long, allow_hyphen_values = true)]
        radius_ratio: Option<f64>,
        /// Compute outside the model's validity range, flagged as extrapolated
        #[arg(long)]
        permissive: bool,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// Moisture content X of urea from relative humidity (Table 4, 25 °C) and saturation S (16)
    Moisture {
        /// Relative humidity RH (%), 12-97
        #[arg(long, allow_hyphen_values = true)]
        relative_humidity_pct: f64,
        /// Bulk porosity eps (-)
        #[arg(long, allow_hyphen_values = true)]
        porosity: f64,
        /// Particle density rho_particle (kg/m^3)
        #[arg(long, allow_hyphen_values = true)]
        particle_density: f64,
        /// Liquid density rho_liquid (kg/m^3); default: water at 25 °C (IAPWS), 997.0
        #[arg(long, allow_hyphen_values = true)]
        liquid_density: Option<f64>,
        /// Report saturations above 1 instead of rejecting them
        #[arg(long)]
        permissive: bool,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// The paper's uniaxial compression test (fill, settle, pre-compress, bond, crush)
    Uct {
        /// TOML configuration; without it the paper's case on the embedded defaults
        #[arg(long)]
        config: Option<PathBuf>,
        /// Override one key, e.g. --set moisture.saturation=0.2 (repeatable)
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Random seed of the fill (test.seed)
        #[arg(long, allow_hyphen_values = true)]
        seed: Option<u64>,
        /// Output directory (default out/uct-seed-N)
        #[arg(long)]
        out: Option<PathBuf>,
        /// Start from a checkpoint written after pre-compression (its packing, this run's moisture and bond keys)
        #[arg(long)]
        from_checkpoint: Option<PathBuf>,
        /// Also write the pre-compressed packing and bonds for the YADE script into DIR
        #[arg(long, value_name = "DIR")]
        export_yade: Option<PathBuf>,
        /// Print the default configuration (every key with its default) and exit
        #[arg(long)]
        print_config: bool,
        /// Replace the files of an earlier run in --out (only those the tool writes)
        #[arg(long)]
        overwrite: bool,
        /// No progress bars
        #[arg(long)]
        quiet: bool,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// Refit C(F_pK) of the cubic (12) against the exact toroid and print the error table
    FitCubic {
        /// Write the coefficients to this Rust file (kernel/src/cubic_fit.rs)
        #[arg(long)]
        write: Option<PathBuf>,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// Generate the Laplace-Young fast path's table, or measure its interpolation error
    LyTable {
        /// Write the table to this file (kernel/src/laplace_young/table.bin)
        #[arg(long)]
        write: Option<PathBuf>,
        /// Points of the error measurement (without --write), 1 to 10000000
        #[arg(long, default_value_t = 20000, value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
        samples: u64,
    },
    /// The silo: rain filling, storage (caking under the bulk's own weight), discharge through the outlet
    Silo(SiloCli),
    /// Sensitivity sweep of the compression test (paper, Figures 6-8): strength against one parameter
    Sweep(SweepCli),
    /// Calibrate sigma_max, tau_max and t63 from two compression tests (paper, section 4)
    Calibrate(CalibrateCli),
    /// Compare with the YADE references: capillary bridges, two-sphere bond, packing strength
    Compare {
        #[command(subcommand)]
        what: CompareWhat,
    },
    /// The committed reference data (reference-data/MANIFEST.toml)
    Reference {
        #[command(subcommand)]
        what: ReferenceWhat,
    },
    /// A compression-test checkpoint as a case for another engine
    Export {
        #[command(subcommand)]
        what: ExportWhat,
    },
}

/// `hygrobond export ...`.
#[derive(Subcommand)]
pub enum ExportWhat {
    /// LAMMPS data file, input script (unload + crush with the hygrobond plugin) and inputs note (docs/lammps.md)
    Lammps {
        /// Checkpoint written after pre-compression (checkpoint_precompressed.json)
        #[arg(long)]
        from_checkpoint: PathBuf,
        /// Output directory
        #[arg(long)]
        out: PathBuf,
        /// TOML configuration of the run (moisture, bond, crush keys; the packing's come from the checkpoint)
        #[arg(long)]
        config: Option<PathBuf>,
        /// Override one run key, e.g. --set moisture.saturation=0.2 (repeatable)
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
}

/// `hygrobond compare ...`.
#[derive(Subcommand)]
pub enum CompareWhat {
    /// Toroidal and cubic bridges against YADE's Laplace-Young solutions
    Capillary {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Directory of the PNG plots (default out/compare-capillary)
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Our two-sphere bond against YADE's cohesive-frictional law
    Bond {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Directory of the PNG plots (default out/compare-bond)
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Our packing strength against YADE's, per seed and on average
    Packing {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
}

/// `hygrobond reference ...`.
#[derive(Subcommand)]
pub enum ReferenceWhat {
    /// Rerun every script of the manifest and compare with the committed CSVs
    Regenerate {
        /// Run each script's quick command (a subset of rows, a few minutes)
        #[arg(long)]
        quick: bool,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Keep the regenerated files in DIR (default: a temporary directory, removed)
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

/// The arguments of `hygrobond silo sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SiloSweepCli {
    /// What is varied: silo.outlet_diameter_m, silo.fill_height_m, bond.storage_time_h or moisture.saturation
    #[arg(value_enum)]
    pub kind: SiloSweepKind,
    /// Comma-separated values in the unit of the key (m, m, h, -)
    #[arg(long, allow_hyphen_values = true)]
    pub values: String,
    /// Comma-separated seeds (silo.seed) of every value
    #[arg(long, default_value = "1,2")]
    pub seeds: String,
    /// TOML configuration of every run (passed to `hygrobond silo`)
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Override one key in every run, e.g. --set bond.enabled=false (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output directory (default out/silo_sweep_KIND); each run in OUT/runs/
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Runs side by side (each run also uses the engine's threads)
    #[arg(long, default_value_t = 1, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=64))]
    pub jobs: usize,
    /// No line per finished run
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object (the rows and the files)
    #[arg(long)]
    pub json: bool,
}

/// The arguments of `hygrobond sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepCli {
    /// What is varied: pre-compression pressure (Figure 6), saturation (Figure 7) or storage time (Figure 8)
    #[arg(value_enum)]
    pub kind: SweepKind,
    /// TOML configuration; without it the paper's case on the embedded defaults
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Override one key, e.g. --set moisture.saturation=0.2 (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Comma-separated values in the unit of the key (Pa, -, h); default: the sweep's range
    #[arg(long, allow_hyphen_values = true)]
    pub values: Option<String>,
    /// Seeds per value (test.seed, test.seed + 1, ...)
    #[arg(long, allow_hyphen_values = true, default_value_t = DEFAULT_SEEDS)]
    pub seeds: usize,
    /// Output directory (default out/sweep_KIND)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Threads for the independent runs (default: all cores)
    #[arg(long, allow_hyphen_values = true, conflicts_with = "serial")]
    pub threads: Option<usize>,
    /// Run one simulation after another
    #[arg(long)]
    pub serial: bool,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

/// The laboratory conditions of both tests.
#[derive(Debug, Clone, Copy, PartialEq, Default, clap::Args)]
pub struct Conditions {
    /// Liquid saturation S of both samples (-); default: moisture.saturation
    #[arg(
        long,
        allow_hyphen_values = true,
        conflicts_with = "relative_humidity_pct"
    )]
    pub saturation: Option<f64>,
    /// Relative humidity RH (%): S from the urea sorption isotherm (Table 4) and (16)
    #[arg(long, allow_hyphen_values = true)]
    pub relative_humidity_pct: Option<f64>,
    /// Temperature (°C): solubility L of Table 3 in (14), liquid density for (16)
    #[arg(long, allow_hyphen_values = true)]
    pub temperature_c: Option<f64>,
    /// Pre-compression pressure of both samples (Pa); default: test.precompression_pa
    #[arg(long, allow_hyphen_values = true)]
    pub precompression_pa: Option<f64>,
}

/// The arguments of `hygrobond calibrate`.
#[derive(Debug, Clone, clap::Args)]
pub struct CalibrateCli {
    /// Strength of test 1 (long storage, complete crystallisation) (Pa)
    #[arg(long, allow_hyphen_values = true)]
    pub sigma1_pa: f64,
    /// Storage time of test 1 (h)
    #[arg(long, allow_hyphen_values = true)]
    pub t1_h: f64,
    /// Strength of test 2 (storage of a few hours) (Pa)
    #[arg(long, allow_hyphen_values = true)]
    pub sigma2_pa: f64,
    /// Storage time of test 2 (h)
    #[arg(long, allow_hyphen_values = true)]
    pub t2_h: f64,
    /// tau_max / sigma_max
    #[arg(long, allow_hyphen_values = true, default_value_t = 1.0)]
    pub shear_to_normal_ratio: f64,
    #[command(flatten)]
    pub conditions: Conditions,
    /// TOML configuration of the material and the test; default: the embedded defaults
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Override one key (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Random seed of the fill (test.seed)
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<u64>,
    /// Relative tolerance on both simulated strengths
    #[arg(long, allow_hyphen_values = true, default_value_t = DEFAULT_REL_TOL)]
    pub rel_tol: f64,
    /// Limit of simulations per search
    #[arg(long, allow_hyphen_values = true, default_value_t = DEFAULT_MAX_ITERATIONS)]
    pub max_iterations: usize,
    /// Material file to write (default out/calibrated.toml)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No iteration lines on stderr
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

/// The arguments of `hygrobond silo` (docs/silo.md). Subcommands of the
/// silo (`hygrobond silo sweep`, added in their own files) go in
/// [`SiloWhat`]; without one, `silo` runs one case.
#[derive(Debug, Clone, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SiloCli {
    #[command(subcommand)]
    pub what: Option<SiloWhat>,
    /// TOML configuration; without it the embedded default silo
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Override one key, e.g. --set silo.outlet_diameter_m=0.05 (repeatable)
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Random seed of the rain (silo.seed)
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<u64>,
    /// Threads of the run (numerics.threads; 0 = all cores)
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<usize>,
    /// Output directory (default out/silo-seed-N)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Start from a checkpoint (checkpoint_filled.json: storage and discharge; checkpoint_stored.json: discharge)
    #[arg(long)]
    pub from_checkpoint: Option<PathBuf>,
    /// Print the configuration (every key with its value) and exit
    #[arg(long)]
    pub print_config: bool,
    /// Replace the files of an earlier run in --out (only those the tool writes)
    #[arg(long)]
    pub overwrite: bool,
    /// No progress bars
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

/// Subcommands of `hygrobond silo` (the sweep: `run/silo_sweep.rs`).
#[derive(Debug, Clone, Subcommand)]
pub enum SiloWhat {
    /// The silo's studies: `hygrobond silo` over the values of one key and seeds (docs/silo-validation.md)
    Sweep(SiloSweepCli),
}
