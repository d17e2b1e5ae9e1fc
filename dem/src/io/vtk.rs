//! VTK legacy files that ParaView opens: particles as points (radius,
//! velocity, id; show them with the Glyph filter, scale by radius) and bonds
//! as lines between the centres (radius, state, normal force).

use crate::step::World;
use std::fmt::Write as _;
use std::io;
use std::path::Path;

/// The particles of `world` as a VTK POLYDATA text.
pub fn particles(world: &World) -> String {
    let p = &world.particles;
    let n = p.len();
    let mut s = String::with_capacity(n * 120);
    s.push_str("# vtk DataFile Version 3.0\nhygrobond particles\nASCII\nDATASET POLYDATA\n");
    let _ = writeln!(s, "POINTS {n} double");
    for x in &p.pos {
        let _ = writeln!(s, "{:e} {:e} {:e}", x.x, x.y, x.z);
    }
    let _ = writeln!(s, "VERTICES {n} {}", 2 * n);
    for i in 0..n {
        let _ = writeln!(s, "1 {i}");
    }
    let _ = writeln!(
        s,
        "POINT_DATA {n}\nSCALARS radius double 1\nLOOKUP_TABLE default"
    );
    for r in &p.radius {
        let _ = writeln!(s, "{r:e}");
    }
    s.push_str("SCALARS id int 1\nLOOKUP_TABLE default\n");
    for id in &p.id {
        let _ = writeln!(s, "{id}");
    }
    s.push_str("VECTORS velocity double\n");
    for v in &p.vel {
        let _ = writeln!(s, "{:e} {:e} {:e}", v.x, v.y, v.z);
    }
    s.push_str("VECTORS angular_velocity double\n");
    for w in &p.omega {
        let _ = writeln!(s, "{:e} {:e} {:e}", w.x, w.y, w.z);
    }
    s
}

/// The bonds of `world` as VTK POLYDATA lines between particle centres.
pub fn bonds(world: &World) -> String {
    let p = &world.particles;
    let n = p.len();
    let nb = world.bonds().len();
    let mut s = String::with_capacity(n * 80 + nb * 60);
    s.push_str("# vtk DataFile Version 3.0\nhygrobond bonds\nASCII\nDATASET POLYDATA\n");
    let _ = writeln!(s, "POINTS {n} double");
    for x in &p.pos {
        let _ = writeln!(s, "{:e} {:e} {:e}", x.x, x.y, x.z);
    }
    let _ = writeln!(s, "LINES {nb} {}", 3 * nb);
    for b in world.bonds() {
        let _ = writeln!(s, "2 {} {}", b.i, b.j);
    }
    let _ = writeln!(
        s,
        "CELL_DATA {nb}\nSCALARS bond_radius double 1\nLOOKUP_TABLE default"
    );
    for b in world.bonds() {
        let _ = writeln!(s, "{:e}", b.radius);
    }
    s.push_str("SCALARS state int 1\nLOOKUP_TABLE default\n");
    for b in world.bonds() {
        let _ = writeln!(s, "{}", b.state.code());
    }
    s.push_str("SCALARS normal_force double 1\nLOOKUP_TABLE default\n");
    for b in world.bonds() {
        let _ = writeln!(s, "{:e}", b.normal_force);
    }
    s
}

/// Write `<dir>/<stem>_particles.vtk` and, if there are bonds, `<stem>_bonds.vtk`.
pub fn write(world: &World, dir: &Path, stem: &str) -> io::Result<()> {
    std::fs::write(dir.join(format!("{stem}_particles.vtk")), particles(world))?;
    if !world.bonds().is_empty() {
        std::fs::write(dir.join(format!("{stem}_bonds.vtk")), bonds(world))?;
    }
    Ok(())
}
