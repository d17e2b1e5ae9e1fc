//! Issue 14 through `hygrobond uct` on the reduced case (configs/small.toml,
//! about two seconds a run): one packing, then crushed from its checkpoint
//! with a storage history inline and from a CSV file (the same bits), a
//! height field of temperature (warmer at the top: larger bonds), the
//! Laplace-Young geometry with a contact angle (the cubic refuses it), and
//! a size distribution in the fill.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SMALL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/small.toml");

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hygrobond-i14-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn uct(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["uct", "--quiet", "--json", "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    Command::new(env!("CARGO_BIN_EXE_hygrobond"))
        .args(&args)
        .output()
        .expect("runs")
}

fn ok(o: &Output) -> Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"))
}

/// A history of two points, saturation held (S = 0.3; small.toml's
/// porosity of (2): its own packing's is past the sign change of F_pK).
const HISTORY: &str = "[moisture]\nporosity = 0.48\n[storage]\nmoisture = \"saturation\"\nhistory = [\n  { time_h = 0.0, rh_pct = 60.0, temperature_c = 20.0 },\n  { time_h = 6.0, rh_pct = 70.0, temperature_c = 30.0 },\n]\n";

#[test]
fn storage_geometry_and_sizes_work_through_uct() {
    let base = scratch("base");
    let packing = ok(&uct(&base, &["--config", SMALL]));
    assert!(f(&packing, "bonds_created") > 0.0);
    let ckpt = base.join("checkpoint_precompressed.json");
    let ckpt = ckpt.to_str().unwrap();
    let dir = scratch("files");
    std::fs::create_dir_all(&dir).unwrap();

    // The history inline and from a CSV file: the same run, bit for bit.
    let inline = dir.join("inline.toml");
    std::fs::write(&inline, HISTORY).unwrap();
    let csv = dir.join("history.csv");
    std::fs::write(
        &csv,
        "# two points\ntime_h,rh_pct,temperature_c\n0,60,20\n6,70,30\n",
    )
    .unwrap();
    let from_csv = dir.join("csv.toml");
    std::fs::write(
        &from_csv,
        format!(
            "[moisture]\nporosity = 0.48\n[storage]\nmoisture = \"saturation\"\nhistory_csv = {:?}\n",
            csv.to_str().unwrap()
        ),
    )
    .unwrap();
    let a = ok(&uct(
        &scratch("inline"),
        &[
            "--from-checkpoint",
            ckpt,
            "--config",
            inline.to_str().unwrap(),
        ],
    ));
    let b = ok(&uct(
        &scratch("csv"),
        &[
            "--from-checkpoint",
            ckpt,
            "--config",
            from_csv.to_str().unwrap(),
        ],
    ));
    for k in [
        "compressive_strength_pa",
        "mean_bond_radius_over_dp",
        "saturation_recovered",
    ] {
        assert_eq!(f(&a, k).to_bits(), f(&b, k).to_bits(), "{k}");
    }
    // The run keys of small.toml (its packing keys come from the checkpoint).
    let moist = dir.join("moisture.toml");
    std::fs::write(&moist, "[moisture]\nporosity = 0.48\n").unwrap();
    let moist = moist.to_str().unwrap();

    // Warmer than 20-30 °C (the history) at T = 20 °C constant: more
    // urea dissolves (Table 3), so larger bonds.
    let cold = ok(&uct(
        &scratch("cold"),
        &[
            "--from-checkpoint",
            ckpt,
            "--config",
            moist,
            "--set",
            "bond.temperature_c=20",
        ],
    ));
    assert!(f(&a, "mean_bond_radius_over_dp") > f(&cold, "mean_bond_radius_over_dp"));

    // A height field: +20 °C at the top of the 36 mm cylinder, none at the
    // floor; the bonds grow on average, the pairs stay the same.
    let field = dir.join("field.toml");
    std::fs::write(
        &field,
        format!(
            "{HISTORY}field = \"height\"\nfield_table = [\n  {{ coordinate_m = 0.0, amplitude = 1.0, rh_offset_pct = 0.0, temperature_offset_c = 0.0 }},\n  {{ coordinate_m = 0.036, amplitude = 1.0, rh_offset_pct = 0.0, temperature_offset_c = 20.0 }},\n]\n"
        ),
    )
    .unwrap();
    let c = ok(&uct(
        &scratch("field"),
        &[
            "--from-checkpoint",
            ckpt,
            "--config",
            field.to_str().unwrap(),
        ],
    ));
    assert_eq!(f(&c, "bonds_created"), f(&a, "bonds_created"));
    assert!(f(&c, "mean_bond_radius_over_dp") > f(&a, "mean_bond_radius_over_dp"));

    // A contact angle: the cubic refuses it (status 2, the key named),
    // Laplace-Young takes it: the bulk pressure F_pK of (6)-(8) at the
    // mean filling angle falls with the contact angle (at this porosity
    // the bridges grow: a lower pressure, a wider isobar).
    let refused = uct(
        &scratch("cubic"),
        &[
            "--from-checkpoint",
            ckpt,
            "--config",
            moist,
            "--set",
            "moisture.contact_angle_deg=10",
        ],
    );
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("moisture.contact_angle_deg"));
    let ly = |delta: &str, name: &str| {
        ok(&uct(
            &scratch(name),
            &[
                "--from-checkpoint",
                ckpt,
                "--config",
                moist,
                "--set",
                "bond.bridge_geometry=\"laplace-young\"",
                "--set",
                &format!("moisture.contact_angle_deg={delta}"),
            ],
        ))
    };
    let (ly0, ly10) = (ly("0", "ly0"), ly("10", "ly10"));
    assert!(f(&ly10, "f_pk") < f(&ly0, "f_pk"));
    assert_ne!(
        f(&ly10, "mean_bond_radius_over_dp"),
        f(&ly0, "mean_bond_radius_over_dp")
    );
    assert!(f(&ly0, "compressive_strength_pa") > 0.0);

    // A size distribution in the fill (5-7 mm uniform by number): its own
    // packing, with unequal spheres bonded by the two-sphere route.
    let sizes = ok(&uct(
        &scratch("sizes"),
        &[
            "--config",
            SMALL,
            "--set",
            "particles.size_distribution={kind=\"uniform\",min_m=0.005,max_m=0.007}",
        ],
    ));
    assert!(f(&sizes, "bonds_created") > 0.0);
    assert!(f(&sizes, "compressive_strength_pa") > 0.0);
    assert_ne!(f(&sizes, "particles"), f(&packing, "particles"));
}
