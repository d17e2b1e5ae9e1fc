//! The configuration of the uniaxial compression test: TOML with documented
//! defaults (the paper's case), `--set key=value` overrides, and errors that
//! name the key, its value and the valid range.
//!
//! In Rust the configuration is split at the checkpoint boundary:
//! [`PackingConfig`] makes the packing (particles, walls, the sample's fill,
//! settling and pre-compression, the numerics stored in the packing's
//! world) and is stored in the checkpoint; [`RunConfig`] is what a run does
//! with a packing (moisture, bond, crush, contact law and time step, output,
//! threads). The TOML layout is the same for both: sections `[particles]`
//! `[walls]` `[moisture]` `[bond]` `[test]` `[numerics]` `[output]`, where
//! `[test]` and `[numerics]` hold keys of both sides.

mod keys;
pub mod limits;
mod sections;
pub mod silo;
pub mod size_distribution;
pub mod storage;
mod validate;

pub use keys::key;
pub use sections::*;
pub use storage::StorageConfig;
pub use validate::{rows, validate, Row};

use crate::error::DemError;
use serde::{Deserialize, Serialize};

/// What makes the packing: stored in the checkpoint.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PackingConfig {
    pub particles: ParticlesConfig,
    pub walls: WallsConfig,
    /// The packing's keys of `[test]`.
    pub test: SampleConfig,
    /// The packing's keys of `[numerics]`.
    pub numerics: PackingNumerics,
}

/// What a run does with a packing.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    pub moisture: MoistureConfig,
    pub bond: BondConfig,
    /// The run's keys of `[test]`.
    #[serde(rename = "test")]
    pub crush: CrushConfig,
    /// The run's keys of `[numerics]`.
    pub numerics: RunNumerics,
    pub output: OutputConfig,
    /// `[storage]`: a history of conditions and a spatial field (none by default).
    pub storage: StorageConfig,
}

impl RunConfig {
    /// The contact model of the run.
    pub fn contact_model(&self) -> crate::law::ContactModel {
        self.numerics.contact_model.model(self.bond.yade_ks_over_kn)
    }
}

/// The whole configuration.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Config {
    pub packing: PackingConfig,
    pub run: RunConfig,
}

fn table_of<T: Serialize>(t: &T) -> toml::Table {
    toml::Table::try_from(t).expect("the configuration serialises")
}

/// Parse `--set` values as TOML literals; bare words become strings.
fn parse_value(text: &str) -> toml::Value {
    let doc = format!("v = {text}");
    match doc.parse::<toml::Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(toml::Value::String(text.into())),
        Err(_) => toml::Value::String(text.into()),
    }
}

/// Merge `b`'s sections into `a`'s (keys of a section of both are joined).
fn merge(mut a: toml::Table, b: toml::Table) -> toml::Table {
    for (section, values) in b {
        match (a.get_mut(&section), values) {
            (Some(toml::Value::Table(x)), toml::Value::Table(y)) => x.extend(y),
            (_, v) => {
                a.insert(section, v);
            }
        }
    }
    a
}

/// True if `known` (a table of sections) has `section.key`.
fn has(known: &toml::Table, section: &str, key: &str) -> bool {
    known
        .get(section)
        .and_then(|s| s.as_table())
        .is_some_and(|s| s.contains_key(key))
}

/// The user's table: the TOML text, then the `--set` overrides; every
/// section and key checked against the known ones.
fn user_table(toml_text: Option<&str>, overrides: &[String]) -> Result<toml::Table, DemError> {
    let mut table = match toml_text {
        Some(t) => t.parse::<toml::Table>().map_err(|e| syntax_error(t, &e))?,
        None => toml::Table::new(),
    };
    for ov in overrides {
        let (key, value) = ov.split_once('=').ok_or_else(|| {
            DemError::config(
                ov.as_str(),
                format!("--set {ov}: expected key=value, e.g. moisture.saturation=0.2"),
            )
        })?;
        let (section, name) = key.trim().split_once('.').ok_or_else(|| {
            DemError::config(
                key.trim(),
                format!("--set {ov}: the key needs its section, e.g. test.seed"),
            )
        })?;
        let entry = table
            .entry(section.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let Some(t) = entry.as_table_mut() else {
            return Err(DemError::config(
                section,
                format!("{section} is not a section"),
            ));
        };
        t.insert(name.to_string(), parse_value(value.trim()));
    }
    let known = Config::default().to_table();
    for (section, value) in &table {
        let Some(known_section) = known.get(section).and_then(|v| v.as_table()) else {
            let names: Vec<&String> = known.keys().collect();
            return Err(DemError::config(
                section.as_str(),
                format!("unknown section [{section}]; known sections: {names:?}"),
            ));
        };
        let Some(t) = value.as_table() else {
            return Err(DemError::config(
                section.as_str(),
                format!("{section} must be a section ([{section}])"),
            ));
        };
        for key in t.keys() {
            if !known_section.contains_key(key) {
                let names: Vec<&String> = known_section.keys().collect();
                return Err(DemError::config(
                    format!("{section}.{key}"),
                    format!("unknown key {section}.{key}; known keys in [{section}]: {names:?}"),
                ));
            }
        }
    }
    Ok(table)
}

/// A TOML syntax error as one line: line and column (1-based) and the
/// parser's message.
fn syntax_error(text: &str, e: &toml::de::Error) -> DemError {
    let at = e.span().map(|s| s.start).unwrap_or(0).min(text.len());
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    let message = e.message().trim().replace('\n', "; ");
    DemError::config(
        "",
        format!("configuration is not valid TOML: line {line}, column {column}: {message}"),
    )
}

/// Split a user's table into the packing's keys and the run's.
fn split(table: toml::Table) -> (toml::Table, toml::Table) {
    let packing_known = table_of(&PackingConfig::default());
    let (mut packing, mut run) = (toml::Table::new(), toml::Table::new());
    for (section, values) in table {
        let toml::Value::Table(values) = values else {
            continue; // refused by user_table
        };
        for (key, value) in values {
            let side = if has(&packing_known, &section, &key) {
                &mut packing
            } else {
                &mut run
            };
            side.entry(section.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()))
                .as_table_mut()
                .expect("a section")
                .insert(key, value);
        }
    }
    (packing, run)
}

/// Deserialise one side; a value of the wrong type names its key.
fn side<T: Serialize + for<'de> Deserialize<'de> + Default>(
    table: toml::Table,
) -> Result<T, DemError> {
    toml::Value::Table(table.clone())
        .try_into()
        .map_err(|e: toml::de::Error| wrong_type::<T>(&table, e))
}

impl Config {
    /// Build from an optional TOML text and `key=value` overrides, then validate.
    pub fn load(toml_text: Option<&str>, overrides: &[String]) -> Result<Config, DemError> {
        let (packing, run) = split(user_table(toml_text, overrides)?);
        let config = Config {
            packing: side(packing)?,
            run: side(run)?,
        };
        config.validate()?;
        Ok(config)
    }

    /// The configuration of a run that continues from a checkpoint made
    /// with `packing`: the text and the overrides may set the run's keys
    /// only; a key of the packing is refused, naming it.
    pub fn load_continuing(
        packing: &PackingConfig,
        toml_text: Option<&str>,
        overrides: &[String],
    ) -> Result<Config, DemError> {
        let (set, run) = split(user_table(toml_text, overrides)?);
        let packing_known = table_of(packing);
        if let Some((section, values)) = set.iter().next() {
            let key = values
                .as_table()
                .and_then(|t| t.keys().next())
                .expect("split makes non-empty sections");
            return Err(DemError::PackingKey {
                key: format!("{section}.{key}"),
                packing_value: packing_known
                    .get(section)
                    .and_then(|s| s.get(key))
                    .map(|v| v.to_string())
                    .unwrap_or_default(),
            });
        }
        let config = Config {
            packing: *packing,
            run: side(run)?,
        };
        config.validate()?;
        Ok(config)
    }

    /// Every key with its value, as the sections of the TOML layout.
    pub fn to_table(&self) -> toml::Table {
        merge(table_of(&self.packing), table_of(&self.run))
    }

    /// The configuration as TOML (every key, with its value).
    pub fn to_toml(&self) -> String {
        toml::to_string(&self.to_table()).expect("serialisable")
    }

    /// Check every value against its range ([`rows`]).
    pub fn validate(&self) -> Result<(), DemError> {
        validate(self)
    }
}

/// The error of a value of the wrong type, naming its key: each key is
/// tried alone (the other keys at their defaults) until one fails.
fn wrong_type<T: Serialize + for<'de> Deserialize<'de> + Default>(
    table: &toml::Table,
    whole: toml::de::Error,
) -> DemError {
    let known = table_of(&T::default());
    for (section, values) in table {
        let Some(values) = values.as_table() else {
            continue;
        };
        for (key, value) in values {
            let mut one = toml::Table::new();
            let mut t = toml::Table::new();
            t.insert(key.clone(), value.clone());
            one.insert(section.clone(), toml::Value::Table(t));
            if let Err(e) = T::deserialize(toml::Value::Table(one)) {
                let default = known
                    .get(section)
                    .and_then(|s| s.get(key))
                    .map(|d| format!(" (default {d})"))
                    .unwrap_or_default();
                return DemError::config(
                    format!("{section}.{key}"),
                    format!("{section}.{key} = {value}: {}{default}", e.message()),
                );
            }
        }
    }
    DemError::config("", format!("configuration: {}", whole.message()))
}

#[cfg(test)]
mod tests;
