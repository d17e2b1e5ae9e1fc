//! `hygrobond`: the command line of the hygrobond toolkit.

use clap::{Parser, Subcommand, ValueEnum};
use hygrobond::error::CliError;
use hygrobond::run::uct as uct_cmd;
use hygrobond::{fit_cubic, kernel_cmds};
use hygrobond_kernel::sizing::FillingAngleMethod;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "hygrobond",
    version,
    about = "Hygroscopic solid-bridge DEM toolkit (Haber & Kartnig 2020)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Method {
    /// The paper's cubic (9)-(12), closed-form root
    Cubic,
    /// The exact toroidal isobar, bracketed root
    Exact,
}

#[derive(Subcommand)]
enum Command {
    /// Liquid bridge of a bulk state: mean filling angle (2), pressure F_pK (8); with a gap, the exact and cubic bridges
    Bridge {
        /// Liquid saturation S (-), fraction of the pore volume
        #[arg(long, allow_negative_numbers = true)]
        saturation: f64,
        /// Bulk porosity eps (-)
        #[arg(long, allow_negative_numbers = true)]
        porosity: f64,
        /// Surface gap over particle diameter a/dp (-), negative for overlap
        #[arg(long, allow_negative_numbers = true)]
        gap_ratio: Option<f64>,
        /// Contact angle delta (degrees); the cubic needs 0
        #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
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
        #[arg(long, allow_negative_numbers = true)]
        saturation: f64,
        /// Bulk porosity eps (-)
        #[arg(long, allow_negative_numbers = true)]
        porosity: f64,
        /// Surface gap over particle diameter a/dp (-), negative for overlap
        #[arg(long, allow_negative_numbers = true)]
        gap_ratio: f64,
        /// Storage time t_storage (h)
        #[arg(long, allow_negative_numbers = true)]
        storage_time_h: f64,
        /// Crystallisation time t63 (h), at which 63 % of the bond has grown
        #[arg(long, allow_negative_numbers = true)]
        t63_h: f64,
        /// Solubility L of the solid in the liquid (g/g), equation (14); default 1, equation (13)
        #[arg(long, allow_negative_numbers = true, conflicts_with = "temperature_c")]
        solubility: Option<f64>,
        /// Temperature (°C) for the solubility of urea, Table 3 (0-100 °C)
        #[arg(long, allow_negative_numbers = true)]
        temperature_c: Option<f64>,
        /// Contact angle delta (degrees)
        #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
        contact_angle_deg: f64,
        /// How the local filling angle is found
        #[arg(long, value_enum, default_value_t = Method::Cubic)]
        method: Method,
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
        #[arg(long, allow_negative_numbers = true)]
        relative_humidity_pct: f64,
        /// Bulk porosity eps (-)
        #[arg(long, allow_negative_numbers = true)]
        porosity: f64,
        /// Particle density rho_particle (kg/m^3)
        #[arg(long, allow_negative_numbers = true)]
        particle_density: f64,
        /// Liquid density rho_liquid (kg/m^3); default: water at 25 °C (IAPWS), 997.0
        #[arg(long, allow_negative_numbers = true)]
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
        config: Option<std::path::PathBuf>,
        /// Override one key, e.g. --set moisture.saturation=0.2 (repeatable)
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Random seed of the fill (test.seed)
        #[arg(long)]
        seed: Option<u64>,
        /// Output directory (default out/uct-seed-N)
        #[arg(long)]
        out: Option<std::path::PathBuf>,
        /// Start from a checkpoint written after pre-compression (its packing, this run's moisture and bond keys)
        #[arg(long)]
        from_checkpoint: Option<std::path::PathBuf>,
        /// Also write the pre-compressed packing and bonds for the YADE script into DIR
        #[arg(long, value_name = "DIR")]
        export_yade: Option<std::path::PathBuf>,
        /// Print the default configuration (every key with its default) and exit
        #[arg(long)]
        print_config: bool,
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
        write: Option<std::path::PathBuf>,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
    /// Sensitivity sweep of the compression test (paper, Figures 6-8): strength against one parameter
    Sweep(hygrobond::run::sweep::SweepCli),
    /// Calibrate sigma_max, tau_max and t63 from two compression tests (paper, section 4)
    Calibrate(hygrobond::run::calibrate::CalibrateCli),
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
}

#[derive(Subcommand)]
enum CompareWhat {
    /// Toroidal and cubic bridges against YADE's Laplace-Young solutions
    Capillary {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Directory of the PNG plots (default out/compare-capillary)
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// Our two-sphere bond against YADE's cohesive-frictional law
    Bond {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Directory of the PNG plots (default out/compare-bond)
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// Our packing strength against YADE's, per seed and on average
    Packing {
        /// Print one JSON object
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand)]
enum ReferenceWhat {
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
        out: Option<std::path::PathBuf>,
    },
}

fn print(value: &serde_json::Value, json: bool) {
    if json {
        println!("{value}");
    } else if let Some(o) = value.as_object() {
        for (k, v) in o {
            println!("{k:<28} {v}");
        }
    }
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Bridge {
            saturation,
            porosity,
            gap_ratio,
            contact_angle_deg,
            permissive,
            json,
        } => print(
            &kernel_cmds::bridge(
                saturation,
                porosity,
                gap_ratio,
                contact_angle_deg,
                permissive,
            )?,
            json,
        ),
        Command::Bond {
            saturation,
            porosity,
            gap_ratio,
            storage_time_h,
            t63_h,
            solubility,
            temperature_c,
            contact_angle_deg,
            method,
            permissive,
            json,
        } => print(
            &kernel_cmds::bond(kernel_cmds::BondArgs {
                saturation,
                porosity,
                gap_ratio,
                storage_time_h,
                t63_h,
                solubility,
                temperature_c,
                contact_angle_deg,
                method: match method {
                    Method::Cubic => FillingAngleMethod::Cubic,
                    Method::Exact => FillingAngleMethod::ExactToroidal,
                },
                permissive,
            })?,
            json,
        ),
        Command::Moisture {
            relative_humidity_pct,
            porosity,
            particle_density,
            liquid_density,
            permissive,
            json,
        } => print(
            &kernel_cmds::moisture(
                relative_humidity_pct,
                porosity,
                particle_density,
                liquid_density,
                permissive,
            )?,
            json,
        ),
        Command::Uct {
            config,
            set,
            seed,
            out,
            from_checkpoint,
            export_yade,
            print_config,
            quiet,
            json,
        } => {
            if print_config {
                let c = uct_cmd::load_config(config.as_deref(), &set, seed)?;
                print!("{}", c.to_toml());
                return Ok(());
            }
            let opts = uct_cmd::UctOptions {
                config,
                set,
                seed,
                out,
                from_checkpoint,
                export_yade,
                quiet,
            };
            let (r, _) = uct_cmd::run(&opts)?;
            let v = serde_json::to_value(&r).map_err(|e| CliError::new(e.to_string()))?;
            print(&v, json);
        }
        Command::Compare { what } => match what {
            CompareWhat::Capillary { json, out } => {
                hygrobond::verify::capillary::analyse::run(
                    &hygrobond::verify::capillary::analyse::CapillaryCompareOptions { json, out },
                )?;
            }
            CompareWhat::Bond { json, out } => {
                hygrobond::verify::bond::analyse::run(
                    &hygrobond::verify::bond::analyse::BondCompareOptions { json, out },
                )?;
            }
            CompareWhat::Packing { json } => {
                // Prints its own tables or JSON, as the other comparisons do.
                hygrobond::verify::packing::analyse::run(
                    &hygrobond::verify::packing::analyse::PackingCompareOptions { json },
                )?;
            }
        },
        Command::Reference { what } => match what {
            ReferenceWhat::Regenerate { quick, json, out } => {
                hygrobond::reference::regenerate::regenerate(
                    &hygrobond::reference::regenerate::RegenerateOptions { quick, json, out },
                )?;
            }
        },
        Command::Sweep(cli) => {
            hygrobond::run::sweep::run_cli(&cli)?;
        }
        Command::Calibrate(cli) => {
            hygrobond::run::calibrate::run_cli(&cli)?;
        }
        Command::FitCubic { write, json } => {
            let fit = fit_cubic::fit();
            if let Some(path) = write {
                std::fs::write(&path, fit_cubic::render_source(&fit))
                    .map_err(|e| CliError::new(format!("--write {}: {e}", path.display())))?;
            }
            if json {
                println!("{}", serde_json::to_string(&fit).expect("serialisable"));
            } else {
                print!("{}", fit_cubic::render_table(&fit));
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            // One line: clap's first line, which names the flag and the value.
            let text = e.render().to_string();
            let line = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("error: invalid arguments");
            eprintln!("{}", line.trim());
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
