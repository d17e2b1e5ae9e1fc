//! The range table, the split at the checkpoint boundary and the law
//! selectors' TOML spellings.

use super::*;

/// A value outside `r`'s range, as a `--set` literal of the key's type.
fn outside(r: &Row, integer: bool) -> String {
    let v = if r.valid.max.is_finite() {
        2.0 * r.valid.max + 1.0
    } else if r.valid.min_inclusive {
        r.valid.min - 1.0
    } else {
        r.valid.min
    };
    if integer {
        format!("{}", v as i64)
    } else {
        format!("{v:?}")
    }
}

#[test]
fn a_value_outside_each_row_is_refused_naming_its_key() {
    let defaults = Config::default();
    let table = defaults.to_table();
    let rows = rows(&defaults);
    assert!(rows.len() > 40, "{} rows", rows.len());
    for r in &rows {
        let (section, name) = r.key.split_once('.').unwrap();
        let integer = table[section][name].is_integer();
        let set = format!("{}={}", r.key, outside(r, integer));
        match Config::load(None, std::slice::from_ref(&set)) {
            Err(e @ DemError::OutOfRange { key, .. }) => {
                assert_eq!(key, r.key, "{set}");
                let text = e.to_string();
                assert!(
                    text.starts_with(&format!("{} = ", r.key)) && text.contains("out of range"),
                    "{text}"
                );
            }
            other => panic!("{set}: {other:?}"),
        }
    }
}

#[test]
fn every_number_has_a_row_and_every_row_a_key() {
    let defaults = Config::default();
    let table = defaults.to_table();
    let keys: Vec<&str> = rows(&defaults).iter().map(|r| r.key).collect();
    for k in &keys {
        let (section, name) = k.split_once('.').unwrap();
        assert!(table[section].get(name).is_some(), "{k}");
    }
    // Numbers without a range: any value of their type is meaningful.
    let free = [
        "test.seed",
        "numerics.threads",
        "numerics.sort_every_steps",
        "numerics.parallel_min_particles",
    ];
    for (section, values) in &table {
        for (name, v) in values.as_table().unwrap() {
            let k = format!("{section}.{name}");
            if (v.is_float() || v.is_integer()) && !free.contains(&k.as_str()) {
                assert!(keys.contains(&k.as_str()), "{k} has no range");
            }
        }
    }
}

#[test]
fn sentinels_do_not_trip_their_ranges_and_nan_is_refused() {
    // Defaults use both sentinels: porosity 0 (measured), temperature -1 (unused).
    assert!(Config::load(None, &[]).is_ok());
    for set in ["moisture.porosity=nan", "bond.temperature_c=nan"] {
        assert!(
            matches!(
                Config::load(None, &[set.into()]),
                Err(DemError::OutOfRange { .. })
            ),
            "{set}"
        );
    }
}

#[test]
fn the_defaults_round_trip_through_toml() {
    let c = Config::default();
    assert_eq!(Config::load(Some(&c.to_toml()), &[]).unwrap(), c);
}

#[test]
fn law_selectors_keep_their_spellings_and_refuse_others() {
    let c = Config::load(
        None,
        &[
            "numerics.contact_model=yade-linear".into(),
            "bond.model=yade-cohesive".into(),
            "bond.filling_angle_method=exact".into(),
            "bond.validity=permissive".into(),
        ],
    )
    .unwrap();
    assert_eq!(c.run.numerics.contact_model, ContactModelKind::YadeLinear);
    assert_eq!(c.run.bond.model, BondModel::YadeCohesive);
    assert_eq!(c.run.bond.filling_angle_method, FillingAngleMethod::Exact);
    assert_eq!(c.run.bond.validity, Validity::Permissive);
    let e = Config::load(None, &["bond.model=glue".into()])
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("bond.model = \"glue\": unknown variant `glue`")
            && e.contains("`parallel`")
            && e.ends_with("(default \"parallel\")"),
        "{e}"
    );
}

#[test]
fn each_key_belongs_to_one_side() {
    let p = table_of(&PackingConfig::default());
    let r = table_of(&RunConfig::default());
    for (section, values) in &p {
        for name in values.as_table().unwrap().keys() {
            assert!(!has(&r, section, name), "{section}.{name} on both sides");
        }
    }
}

#[test]
fn a_continued_run_refuses_a_packing_key_and_takes_the_run_keys() {
    let packing = Config::load(None, &["test.seed=7".into()]).unwrap().packing;
    for set in [
        "test.seed=2",
        "particles.diameter_m=0.005",
        "numerics.skin_over_dp=0.3",
        "walls.restitution=0.4",
    ] {
        match Config::load_continuing(&packing, None, &[set.into()]) {
            Err(e @ DemError::PackingKey { .. }) => {
                let key = set.split_once('=').unwrap().0;
                assert_eq!(e.key(), Some(key));
                assert!(e.to_string().starts_with(key), "{e}");
            }
            other => panic!("{set}: {other:?}"),
        }
    }
    let e = Config::load_continuing(&packing, Some("[test]\nseed = 3\n"), &[]).unwrap_err();
    assert!(e.to_string().contains("test.seed = 7 there"), "{e}");
    let c = Config::load_continuing(
        &packing,
        Some("[test]\nmax_strain = 0.1\n"),
        &["moisture.saturation=0.2".into()],
    )
    .unwrap();
    assert_eq!(c.packing, packing);
    assert_eq!(c.run.crush.max_strain, 0.1);
    assert_eq!(c.run.moisture.saturation, 0.2);
}

/// `name()` is the spelling serde reads and writes.
#[test]
fn selector_names_are_their_serde_spellings() {
    fn check<T: Serialize + std::fmt::Display>(all: &[T]) {
        for v in all {
            let t = toml::Value::try_from(v).unwrap();
            assert_eq!(t.as_str(), Some(v.to_string().as_str()));
        }
    }
    check(BondModel::ALL);
    check(FillingAngleMethod::ALL);
    check(BridgeGeometry::ALL);
    check(Validity::ALL);
    check(ContactModelKind::ALL);
}

/// Numbers in messages are short: the shortest round trip, or `e` notation
/// for the very large and small (never a 500-digit decimal).
#[test]
fn numbers_in_messages_are_short() {
    use crate::error::Num;
    for (x, s) in [
        (0.3, "0.3"),
        (4000.0, "4000"),
        (5e-324, "5e-324"),
        (1e300, "1e300"),
        (-1e-5, "-1e-5"),
        (f64::NAN, "NaN"),
    ] {
        assert_eq!(Num(x).to_string(), s);
    }
    let e = Config::load(None, &["test.precompression_pa=5e-324".into()]);
    assert!(e.is_ok());
    let e = Config::load(None, &["test.precompression_pa=1e300".into()]).unwrap_err();
    assert!(e.to_string().len() < 200, "{e}");
}

/// A TOML syntax error is one line with its line and column.
#[test]
fn syntax_errors_give_line_and_column() {
    let e = Config::load(Some("[test]\nseed = 1\nfoo = = 2\n"), &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 3, column 7"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
}

/// NaN and infinities are refused for every number of the configuration,
/// also for keys the run does not use: each row of the table.
#[test]
fn nan_and_inf_are_refused_for_every_float_key() {
    let table = Config::default().to_table();
    let mut n = 0;
    for (section, keys) in &table {
        for (key, value) in keys.as_table().unwrap() {
            if !value.is_float() {
                continue;
            }
            for bad in ["nan", "inf", "-inf"] {
                let set = format!("{section}.{key}={bad}");
                let e = Config::load(None, std::slice::from_ref(&set));
                assert!(e.is_err(), "{set} accepted");
                n += 1;
            }
        }
    }
    assert!(n >= 3 * 42, "{n}");
}
