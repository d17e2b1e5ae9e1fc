//! The initial fill of the compression test, for the YADE whole job
//! (`yade-scripts/whole_job_yade.py`, `yade-scripts/whole_job_vs_yade.sh`;
//! docs/performance.md, "Whole job against YADE").
//!
//! `export_fill OUT.csv [--set key=value ...]`: the configuration of
//! `hygrobond uct` with the same `--set` keys, then exactly the fill of
//! `prepare_packing` (dem/src/experiment/checkpoint.rs): `particle_count`
//! spheres placed by `fill_cylinder` with the test's seed. Writes
//! `id,x_m,y_m,z_m,radius_m` (Rust's shortest round-trip floats, read back
//! as the same doubles) and prints one JSON line with the count and the
//! column top `height_m` (the settling plate sits at
//! `max(height_m, cylinder_height_m) + d`).

use hygrobond_dem::config::Config;
use hygrobond_dem::experiment::checkpoint::particle_count;
use hygrobond_dem::experiment::fill::fill_cylinder;
use std::fmt::Write as _;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(out) = args.first() else {
        eprintln!("usage: export_fill OUT.csv [--set key=value ...]");
        std::process::exit(2);
    };
    let mut sets = Vec::new();
    let mut rest = args[1..].iter();
    while let Some(a) = rest.next() {
        match (a.as_str(), rest.next()) {
            ("--set", Some(kv)) => sets.push(kv.clone()),
            _ => {
                eprintln!("export_fill: expected --set key=value, got {a}");
                std::process::exit(2);
            }
        }
    }
    let c = Config::load(None, &sets).unwrap_or_else(|e| {
        eprintln!("export_fill: {e}");
        std::process::exit(2);
    });
    let pk = &c.packing;
    let count = particle_count(pk);
    let rc = 0.5 * pk.test.cylinder_diameter_m;
    let fill = fill_cylinder(count, &pk.particles.number_sizes(), rc, pk.test.seed);
    let mut text = String::from("id,x_m,y_m,z_m,radius_m\n");
    for (k, (x, r)) in fill.centres.iter().zip(&fill.radii).enumerate() {
        writeln!(text, "{k},{:?},{:?},{:?},{r:?}", x.x, x.y, x.z).expect("a String");
    }
    std::fs::write(out, text).unwrap_or_else(|e| {
        eprintln!("export_fill: {out}: {e}");
        std::process::exit(2);
    });
    println!(
        "{{\"particles\": {count}, \"height_m\": {:?}, \"seed\": {}}}",
        fill.height, pk.test.seed
    );
}
