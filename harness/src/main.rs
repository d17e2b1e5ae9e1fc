//! `hygrobond`: the command line of the hygrobond toolkit.

use clap::Parser;
use hygrobond::cli::{Cli, Command, CompareWhat, ExportWhat, Method, ReferenceWhat};
use hygrobond::error::CliError;
use hygrobond::run::uct as uct_cmd;
use hygrobond::{fit_cubic, kernel_cmds};
use hygrobond_kernel::sizing::FillingAngleMethod;
use std::process::ExitCode;

fn print(value: &serde_json::Value, json: bool) {
    if json {
        println!("{value}");
    } else if let Some(o) = value.as_object() {
        for (k, v) in o {
            println!("{k:<28} {v}");
        }
    }
}

/// Exit status of a run that completed without a result (no detected
/// peak): 1, apart from 2 (refused input) and 0 (a result).
const NO_RESULT: u8 = 1;

fn run(cli: Cli) -> Result<ExitCode, CliError> {
    match cli.command {
        Command::Bridge {
            saturation,
            porosity,
            geometry,
            radius_ratio,
            f_pk,
            volume_over_dp3,
            gap_ratio,
            contact_angle_deg,
            permissive,
            json,
        } => {
            let two_sphere = geometry.is_some()
                || radius_ratio.is_some()
                || f_pk.is_some()
                || volume_over_dp3.is_some();
            let value = match (two_sphere, saturation, porosity) {
                (false, Some(s), Some(e)) => {
                    kernel_cmds::bridge(s, e, gap_ratio, contact_angle_deg, permissive)?
                }
                _ => hygrobond::bridge_cmd::pair(hygrobond::bridge_cmd::PairArgs {
                    geometry: geometry.unwrap_or(hygrobond::bridge_cmd::Geometry::LaplaceYoung),
                    radius_ratio: radius_ratio.unwrap_or(1.0),
                    contact_angle_deg,
                    given: match (f_pk, volume_over_dp3, saturation, porosity) {
                        (Some(f), _, _, _) => hygrobond::bridge_cmd::Given::Pressure(f),
                        (_, Some(v), _, _) => hygrobond::bridge_cmd::Given::Volume(v),
                        (_, _, Some(saturation), Some(porosity)) => {
                            hygrobond::bridge_cmd::Given::Bulk {
                                saturation,
                                porosity,
                            }
                        }
                        _ => {
                            return Err(CliError::new(
                                "bridge: give --f-pk, --volume-over-dp3, or --saturation and --porosity",
                            ))
                        }
                    },
                    gap_ratio: gap_ratio.ok_or_else(|| {
                        CliError::new("bridge: --gap-ratio is required with --geometry, --radius-ratio, --f-pk or --volume-over-dp3")
                    })?,
                    permissive,
                })?,
            };
            print(&value, json)
        }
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
            geometry,
            radius_ratio,
            permissive,
            json,
        } => print(
            &kernel_cmds::bond(kernel_cmds::BondArgs {
                geometry,
                radius_ratio,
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
            overwrite,
        } => {
            if print_config {
                let c = uct_cmd::load_config(config.as_deref(), &set, seed)?;
                print!("{}", c.to_toml());
                return Ok(ExitCode::SUCCESS);
            }
            let opts = uct_cmd::UctOptions {
                config,
                set,
                seed,
                out,
                from_checkpoint,
                export_yade,
                quiet,
                overwrite,
            };
            let done = uct_cmd::execute(&opts)?;
            if let Some(why) = &done.interrupted {
                // What was done is in the output directory (status "interrupted").
                eprintln!(
                    "interrupted: {why}; {} holds what was done",
                    done.out_dir.display()
                );
                std::process::exit(130);
            }
            if let Some(r) = &done.result {
                if let Err(e) = r.strength() {
                    // The run completed, but its largest force is not a
                    // strength: no result is printed (result.json says
                    // "peak": false).
                    eprintln!("error: {e}");
                    return Ok(ExitCode::from(NO_RESULT));
                }
                let v = serde_json::to_value(r).map_err(|e| CliError::new(e.to_string()))?;
                print(&v, json);
            }
            if let Some(e) = done.write_error {
                return Err(e);
            }
        }
        Command::Compare { what } => match what {
            CompareWhat::Capillary { json, out } => {
                hygrobond::verify::capillary::run(
                    &hygrobond::verify::capillary::CapillaryCompareOptions { json, out },
                )?;
            }
            CompareWhat::Bond { json, out } => {
                hygrobond::verify::bond::run(&hygrobond::verify::bond::BondCompareOptions {
                    json,
                    out,
                })?;
            }
            CompareWhat::Packing { json } => {
                // Prints its own tables or JSON, as the other comparisons do.
                hygrobond::verify::packing::run(
                    &hygrobond::verify::packing::PackingCompareOptions { json },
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
        Command::Export { what } => match what {
            ExportWhat::Lammps {
                from_checkpoint,
                out,
                config,
                set,
            } => hygrobond::export_lammps::run(&from_checkpoint, &out, config.as_deref(), &set)?,
        },
        Command::Silo(cli) => return silo_command(cli),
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
        Command::LyTable { write, samples } => {
            if let Some(path) = write {
                let bytes = hygrobond::ly_table::generate().map_err(CliError::new)?;
                std::fs::write(&path, bytes)
                    .map_err(|e| CliError::new(format!("--write {}: {e}", path.display())))?;
            } else {
                let e = hygrobond::ly_table::measure(samples as usize).map_err(CliError::new)?;
                println!(
                    "{}",
                    serde_json::to_string_pretty(&e).expect("serialisable")
                );
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `hygrobond silo` (one case; its subcommands dispatch here too).
fn silo_command(cli: hygrobond::cli::SiloCli) -> Result<ExitCode, CliError> {
    use hygrobond::run::silo as silo_cmd;
    if let Some(what) = cli.what {
        match what {
            hygrobond::cli::SiloWhat::Sweep(sweep) => {
                hygrobond::run::silo_sweep::run_cli(&sweep)?;
                return Ok(ExitCode::SUCCESS);
            }
        }
    }
    let opts = silo_cmd::SiloOptions {
        config: cli.config,
        set: cli.set,
        seed: cli.seed,
        threads: cli.threads,
        out: cli.out,
        from_checkpoint: cli.from_checkpoint,
        quiet: cli.quiet,
        overwrite: cli.overwrite,
    };
    if cli.print_config {
        print!("{}", silo_cmd::load_config(&opts)?.to_toml());
        return Ok(ExitCode::SUCCESS);
    }
    let done = silo_cmd::execute(&opts)?;
    if let Some(why) = &done.interrupted {
        eprintln!(
            "interrupted: {why}; {} holds what was done",
            done.out_dir.display()
        );
        std::process::exit(130);
    }
    if let Some(r) = &done.result {
        let v = serde_json::to_value(r).map_err(|e| CliError::new(e.to_string()))?;
        print(&v, cli.json);
    }
    if let Some(e) = done.write_error {
        return Err(e);
    }
    Ok(ExitCode::SUCCESS)
}

/// Clap's error as one line: its lines before the usage, joined (so that
/// a missing required flag is named: clap lists them on the next lines).
fn one_line(text: &str) -> String {
    let parts: Vec<&str> = text
        .lines()
        .take_while(|l| !l.starts_with("Usage:"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    if parts.is_empty() {
        "error: invalid arguments".into()
    } else {
        parts.join(" ")
    }
}

fn main() -> ExitCode {
    // A closed pipe (`hygrobond ... | head`) ends the process as it ends
    // other Unix tools, instead of a panic in `println!` (Rust ignores
    // SIGPIPE by default).
    // SAFETY: at the start of main, before any thread exists; SIG_DFL is a
    // valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    let _ = e.print();
                    return ExitCode::SUCCESS;
                }
                // Bare `hygrobond` (or a bare group such as `compare`):
                // the help, but no command ran: exit 2.
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    return ExitCode::from(2);
                }
                _ => {}
            }
            eprintln!("{}", one_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
