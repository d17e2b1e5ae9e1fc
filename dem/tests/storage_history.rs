//! `[storage]`: a history of conditions and a spatial field, through
//! `create_bonds`: the constant history is the constant path bit for bit,
//! each bond gets the kernel's radius of its local conditions, and the
//! configuration refuses what the rule cannot take, before any work.

mod common;
use common::*;
use hygrobond_dem::bonding::create_bonds;
use hygrobond_dem::config::Config;
use hygrobond_dem::state::Bond;
use hygrobond_dem::{Vec3, World};
use hygrobond_kernel::history::{self, Piece, TABLE_4};
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::{bond, Validity};

const EPS: f64 = 0.42;
const DP: f64 = 2.0 * R;
const GAP_RATIO: f64 = 0.004;
const HEIGHTS: [f64; 2] = [0.01, 0.07];

/// Two pairs of equal spheres, at midpoint heights `HEIGHTS` (m), far apart
/// sideways (no pair across them), each at surface gap `GAP_RATIO dp`.
fn two_pairs() -> World {
    let mut w = World::new(vec![material(0.5, 0.5, 0.0)], hertz_only(), 0.2 * R);
    let half = R + 0.5 * GAP_RATIO * DP;
    for (k, z) in HEIGHTS.iter().enumerate() {
        let x = 0.05 * k as f64;
        w.add_sphere(Vec3::new(x - half, 0.0, *z), R, 0);
        w.add_sphere(Vec3::new(x + half, 0.0, *z), R, 0);
    }
    w
}

fn bonds(toml: &str) -> Vec<Bond> {
    let c = Config::load(Some(toml), &[]).unwrap();
    let mut b = create_bonds(&c, &two_pairs(), EPS).unwrap().bonds;
    b.sort_by_key(|b| b.i);
    b
}

fn same(a: &[Bond], b: &[Bond]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert_eq!((x.i, x.j), (y.i, y.j));
        assert_eq!(x.radius.to_bits(), y.radius.to_bits());
        assert_eq!(x.kn_per_area.to_bits(), y.kn_per_area.to_bits());
        assert_eq!(x.ks_per_area.to_bits(), y.ks_per_area.to_bits());
        assert_eq!(x.liquid_volume.to_bits(), y.liquid_volume.to_bits());
    }
}

/// The kernel's R_B/dp of one pair under constant conditions (14):
/// the sizer at `s`, `L` at `t_c`, 12 h at t63 = 12 h (the defaults).
fn constant_rb(s: f64, t_c: f64, method: FillingAngleMethod, validity: Validity) -> f64 {
    let sizer = BondSizer::new(
        BondInputs {
            saturation: s,
            porosity: EPS,
            contact_angle_rad: 0.0,
            storage_time_h: 12.0,
            t63_h: 12.0,
            solubility: bond::solubility(t_c).unwrap(),
            method,
        },
        validity,
    )
    .unwrap();
    sizer.pair(GAP_RATIO).unwrap().unwrap().bond_radius_over_dp
}

/// A constant history is the constant path (14) at its temperature, to
/// the last bit, for every bond; with the saturation held.
#[test]
fn a_constant_history_is_the_constant_path_bit_for_bit() {
    let constant = bonds("[bond]\ntemperature_c = 20\n");
    assert_eq!(constant.len(), 2);
    let one = bonds(
        "[bond]\ntemperature_c = 20\n[storage]\nmoisture = \"saturation\"\n\
         history = [{ time_h = 0, rh_pct = 60, temperature_c = 20 }]\n",
    );
    same(&constant, &one);
    // Also when bond.temperature_c is not set: the history's T sets L.
    let unset = bonds(
        "[storage]\nmoisture = \"saturation\"\n\
         history = [{ time_h = 0, rh_pct = 60, temperature_c = 20 }]\n",
    );
    same(&constant, &unset);
}

/// The default configuration has no history; `[storage]` alone changes nothing.
#[test]
fn no_history_keeps_the_constant_conditions() {
    let c = Config::load(None, &[]).unwrap();
    assert!(!c.run.storage.has_history());
    same(
        &bonds(""),
        &bonds("[storage]\ncritical_rh_pct = 70\nmoisture = \"saturation\"\n"),
    );
}

/// A height field of temperature: each pair is sized at its own T, as the
/// kernel's constant path at that T gives; the two differ.
#[test]
fn bonds_at_two_heights_get_their_local_temperature() {
    let b = bonds(
        "[storage]\nmoisture = \"saturation\"\nfield = \"height\"\n\
         history = [{ time_h = 0, rh_pct = 60, temperature_c = 20 }]\n\
         field_table = [{ coordinate_m = 0.0, amplitude = 1.0, rh_offset_pct = 0.0, temperature_offset_c = 0.0 },\n\
         { coordinate_m = 0.1, amplitude = 1.0, rh_offset_pct = 0.0, temperature_offset_c = 50.0 }]\n",
    );
    assert_eq!(b.len(), 2);
    for (bond, z) in b.iter().zip(HEIGHTS) {
        // 20 °C + 500 °C/m z, exact in binary for these heights up to one rounding.
        let t_local = 20.0 + (z / 0.1) * 50.0;
        let rb = constant_rb(0.3, t_local, FillingAngleMethod::Cubic, Validity::Strict);
        approx::assert_relative_eq!(bond.radius, rb * DP, max_relative = 1e-12);
        // T rounding only
    }
    assert!(b[1].radius > 1.5 * b[0].radius, "{b:?}");
}

/// A depth field of humidity with the isotherm: the pair near the top (the
/// free surface is the top of the highest sphere) sees the history's RH,
/// the deep one 15 % less; each gets the kernel's (16) and (14) at its RH.
#[test]
fn bonds_at_two_depths_get_their_local_humidity() {
    let b = bonds(
        "[bond]\nfilling_angle_method = \"exact\"\nvalidity = \"permissive\"\n\
         [storage]\nfield = \"depth\"\n\
         history = [{ time_h = 0, rh_pct = 70, temperature_c = 25 }]\n\
         field_table = [{ coordinate_m = 0.0, amplitude = 1.0, rh_offset_pct = 0.0, temperature_offset_c = 0.0 },\n\
         { coordinate_m = 0.06, amplitude = 1.0, rh_offset_pct = -15.0, temperature_offset_c = 0.0 }]\n",
    );
    assert_eq!(b.len(), 2);
    let top = HEIGHTS[1] + R;
    for (bond, z) in b.iter().zip(HEIGHTS) {
        let depth = top - z;
        let rh = 70.0 - 15.0 * (depth / 0.06).min(1.0);
        let s = TABLE_4.saturation(rh, 25.0, EPS, 1330.0).unwrap();
        let rb = constant_rb(
            s,
            25.0,
            FillingAngleMethod::ExactToroidal,
            Validity::Permissive,
        );
        // The field interpolates RH with its own roundings.
        approx::assert_relative_eq!(bond.radius, rb * DP, max_relative = 1e-9);
    }
    assert!(b[0].radius < b[1].radius, "the deep, drier pair is thinner");
}

/// A step change of humidity and temperature: the engine's bonds are the
/// kernel's equivalent-time composition of the two pieces at their S and L.
#[test]
fn a_two_piece_history_is_the_kernels_composition() {
    let b = bonds(
        "[bond]\nfilling_angle_method = \"exact\"\nvalidity = \"permissive\"\n\
         [storage]\nhistory = [{ time_h = 0, rh_pct = 55, temperature_c = 15 },\n\
         { time_h = 5, rh_pct = 70, temperature_c = 35 }]\n",
    );
    // Each pair at its gap as the engine measured it from the positions.
    let r2 = |rh: f64, t: f64, gap_ratio: f64| {
        let s = TABLE_4.saturation(rh, t, EPS, 1330.0).unwrap();
        let sizer = BondSizer::new(
            BondInputs {
                saturation: s,
                porosity: EPS,
                contact_angle_rad: 0.0,
                storage_time_h: 12.0,
                t63_h: 12.0,
                solubility: 1.0,
                method: FillingAngleMethod::ExactToroidal,
            },
            Validity::Permissive,
        )
        .unwrap();
        sizer
            .pair(gap_ratio)
            .unwrap()
            .unwrap()
            .liquid_bridge_radius_over_dp
    };
    let piece = |d, rh, t, g| Piece {
        duration_h: d,
        t63_h: 12.0,
        solubility: bond::solubility(t).unwrap(),
        liquid_bridge_radius: r2(rh, t, g),
    };
    assert_eq!(b.len(), 2);
    let mut rb = 0.0;
    for bond in &b {
        let g = bond.gap_at_creation / DP;
        rb = history::bond_radius([piece(5.0, 55.0, 15.0, g), piece(7.0, 70.0, 35.0, g)]).unwrap();
        // The same operations in the same order: equal to the last bit.
        assert_eq!(bond.radius, rb * DP);
    }
    let piece = |d, rh, t| piece(d, rh, t, b[1].gap_at_creation / DP);
    // And it lies between the two constant histories' radii.
    let lo = history::bond_radius([piece(12.0, 55.0, 15.0)]).unwrap();
    let hi = history::bond_radius([piece(12.0, 70.0, 35.0)]).unwrap();
    assert!(lo < rb && rb < hi, "{lo} {rb} {hi}");
}

fn load_err(toml: &str) -> String {
    Config::load(Some(toml), &[]).unwrap_err().to_string()
}

const H: &str = "[storage]\nhistory = ";

#[test]
fn bad_histories_are_refused_before_any_work() {
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 50, temperature_c = 20 }}, {{ time_h = 6, rh_pct = 50, temperature_c = 20 }}, {{ time_h = 4, rh_pct = 50, temperature_c = 20 }}]"
    ));
    assert!(
        e.starts_with("storage.history: point 3 (time_h = 4, rh_pct = 50, temperature_c = 20): storage_time_h = 4")
            && e.contains("strictly increasing"),
        "{e}"
    );
    let e = load_err(&format!(
        "{H}[{{ time_h = 2, rh_pct = 50, temperature_c = 20 }}]"
    ));
    assert!(
        e.contains("storage_time_h = 2") && e.contains("time_h = 0"),
        "{e}"
    );
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 50, temperature_c = 20 }}, {{ time_h = 12, rh_pct = 50, temperature_c = 20 }}]"
    ));
    assert!(e.contains("storage_time_h = 12"), "{e}"); // at the end of storage
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 80, temperature_c = 20 }}]"
    ));
    assert!(
        e.starts_with("storage.history: point 1 (time_h = 0, rh_pct = 80")
            && e.contains("relative_humidity_pct = 80")
            && e.contains("deliquesces"),
        "{e}"
    );
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 50, temperature_c = 120 }}]"
    ));
    assert!(e.contains("temperature_c = 120"), "{e}");
    // Below Table 4's lowest RH with the isotherm; allowed with the saturation held.
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 5, temperature_c = 20 }}]"
    ));
    assert!(e.contains("isotherm"), "{e}");
    assert!(Config::load(
        Some(&format!(
            "{H}[{{ time_h = 0, rh_pct = 5, temperature_c = 20 }}]\nmoisture = \"saturation\""
        )),
        &[]
    )
    .is_ok());
    // A key of a point misspelt.
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh = 50, temperature_c = 20 }}]"
    ));
    assert!(e.contains("storage.history"), "{e}");
    // The CRH's own range.
    let e = load_err("[storage]\ncritical_rh_pct = 120");
    assert!(e.starts_with("storage.critical_rh_pct"), "{e}");
}

#[test]
fn bad_isotherms_and_fields_are_refused() {
    let e = load_err("[storage]\nisotherm = [[10, 0.1], [50, 0.05]]");
    assert!(
        e.starts_with("storage.isotherm: moisture_content = 0.05"),
        "{e}"
    );
    let e = load_err("[storage]\nisotherm = [[10, 0.1], [10, 0.2]]");
    assert!(
        e.starts_with("storage.isotherm: relative_humidity_pct = 10"),
        "{e}"
    );
    let row = |c: f64, a: f64, d: f64| {
        format!("{{ coordinate_m = {c}, amplitude = {a}, rh_offset_pct = {d}, temperature_offset_c = 0.0 }}")
    };
    let e = load_err(&format!(
        "[storage]\nfield = \"height\"\nfield_table = [{}, {}]",
        row(0.1, 1.0, 0.0),
        row(0.1, 1.0, 0.0)
    ));
    assert!(e.contains("row 2: coordinate_m = 0.1 must exceed"), "{e}");
    let e = load_err(&format!(
        "[storage]\nfield = \"height\"\nfield_table = [{}]",
        row(0.1, 1.5, 0.0)
    ));
    assert!(e.contains("amplitude in 0-1"), "{e}");
    let e = load_err(&format!(
        "[storage]\nfield_table = [{}]",
        row(0.1, 1.0, 0.0)
    ));
    assert!(e.contains("storage.field = \"height\""), "{e}");
    assert!(load_err("[storage]\nfield = \"depth\"").contains("at least one row"));
    // A field that lifts the local RH above the CRH somewhere: refused,
    // naming where.
    let e = load_err(&format!(
        "{H}[{{ time_h = 0, rh_pct = 65, temperature_c = 20 }}]\nfield = \"height\"\nfield_table = [{}, {}]",
        row(0.0, 1.0, 0.0),
        row(0.5, 1.0, 10.0)
    ));
    assert!(
        e.contains("coordinate_m = 0.5") && e.contains("relative_humidity_pct = 75"),
        "{e}"
    );
}

#[test]
fn a_csv_history_is_the_inline_one_and_its_errors_name_the_line() {
    let dir = std::env::temp_dir().join(format!("hygrobond-storage-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.csv");
    std::fs::write(
        &good,
        "# a day\ntime_h,rh_pct,temperature_c\n0,55,15\n\n5,70,35\n",
    )
    .unwrap();
    let csv = Config::load(
        Some(&format!(
            "[storage]\nhistory_csv = {:?}",
            good.to_str().unwrap()
        )),
        &[],
    )
    .unwrap();
    let inline = Config::load(
        Some("[storage]\nhistory = [{ time_h = 0, rh_pct = 55, temperature_c = 15 }, { time_h = 5, rh_pct = 70, temperature_c = 35 }]"),
        &[],
    )
    .unwrap();
    assert_eq!(
        csv.run.storage.points().unwrap(),
        inline.run.storage.points().unwrap()
    );
    let bad = dir.join("bad.csv");
    let cases = [
        (
            "time_h,rh_pct,temperature_c\n0,55,15\n5,70\n",
            "line 3: expected 3 columns",
        ),
        (
            "time_h,rh_pct,temperature_c\n0,55,15\n5,x,35\n",
            "line 3: \"x\" is not a number",
        ),
        ("t,rh,T\n0,55,15\n", "line 1: expected the header"),
        ("time_h,rh_pct,temperature_c\n", "no points"),
        (
            "time_h,rh_pct,temperature_c\n0,55,15\n5,90,35\n",
            "deliquesces",
        ),
        (
            "time_h,rh_pct,temperature_c\n0,55,15\n# a repeat\n0,60,20\n",
            "point 2 (time_h = 0, rh_pct = 60, temperature_c = 20): storage_time_h = 0",
        ),
    ];
    for (text, expected) in cases {
        std::fs::write(&bad, text).unwrap();
        let e = load_err(&format!(
            "[storage]\nhistory_csv = {:?}",
            bad.to_str().unwrap()
        ));
        assert!(
            e.starts_with("storage.history_csv: ") && e.contains(expected),
            "{e}"
        );
    }
    let e = load_err("[storage]\nhistory_csv = \"/nonexistent/h.csv\"");
    assert!(e.contains("/nonexistent/h.csv"), "{e}");
    let e = load_err(&format!(
        "[storage]\nhistory_csv = {:?}\nhistory = [{{ time_h = 0, rh_pct = 55, temperature_c = 15 }}]",
        good.to_str().unwrap()
    ));
    assert!(e.contains("not both"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The isotherm's saturation below the CRH is outside the paper's range:
/// under the strict policy the error names the piece, its local conditions
/// and where S came from.
#[test]
fn an_isotherm_saturation_outside_the_model_names_the_piece() {
    let c = Config::load(
        Some("[storage]\nhistory = [{ time_h = 0, rh_pct = 60, temperature_c = 20 }]"),
        &[],
    )
    .unwrap();
    let e = create_bonds(&c, &two_pairs(), EPS)
        .err()
        .expect("S from Table 4 at 60 % is below 0.05")
        .to_string();
    assert!(
        e.starts_with("storage.history (at t = 0 h, RH = 60 %, T = 20 °C")
            && e.contains("S from the isotherm")
            && e.contains("saturation = 0.00"),
        "{e}"
    );
}
