# -*- coding: utf-8 -*-
"""YADE CohFrict bonds of a packing sized by the hygrobond Python package, inside YADE.

Runs inside YADE 2023.02a (Debian package `yade`, Debian's python3 3.11), headless, from the
repository root, with the package importable (a wheel built for /usr/bin/python3 unpacked into a
directory on PYTHONPATH; docs/embedding.md, .ci/embedding.sh):

    PYTHONPATH=DIR yade -n -x yade-scripts/embedding_cohfrict_bonds.py [--export EXPORT]
                         [--hygrobond BIN]

EXPORT (default reference-data/packing_exports/seed-1) is a packing export of
`hygrobond uct --export-yade` (docs/yade-packing-comparison.md): export.toml, particles.csv,
bonds.csv. The script

  1. builds the spheres in YADE with a CohFrictMat (no walls, no time steps: only the bonds);
  2. reads the bond model the export was made with from `BIN uct --print-config` (BIN defaults to
     $HYGROBOND or target/release/hygrobond; the export's moisture and bond keys are the
     defaults, and its porosity is export.toml's) and builds one `hygrobond.BondSizer`;
  3. for every pair of bonds.csv takes the gap from the YADE bodies (|x2 - x1| - r1 - r2, the
     formula of dem/src/uct.rs, on the bodies' positions and radii), the harmonic-mean diameter
     dp = 4 r1 r2 / (r1 + r2), and sizes all bonds in one array call (BondSizer.bond_radii);
  4. makes the YADE CohFrict interaction of each pair (utils.createInteraction) with
     normalAdhesion = sigma_max pi R_B^2 and shearAdhesion = tau_max pi R_B^2, as
     yade-scripts/packing_strength.py does with the export's numbers;
  5. checks, bit for bit, the gaps against bonds.csv's gap_m, the radii against its
     bond_radius_m and the adhesions against normal_adhesion_n / shear_adhesion_n (the Rust
     export), and YADE's own ScGeom gap (-penetrationDepth) against ours within 1e-12 m
     (YADE computes it in another order of operations; packing_strength.py's tolerance).

Prints one line `EMBEDDING {json}` (counts, maxima of the differences) and exits with status 1
if any check fails.
"""

import csv
import json
import math
import os
import subprocess
import sys
import tomllib

from yade import (O, CohFrictMat, CohFrictPhys, ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb,
                  InteractionLoop, Ig2_Sphere_Sphere_ScGeom6D, Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
                  Law2_ScGeom6D_CohFrictPhys_CohesionMoment, NewtonIntegrator, ScGeom6D, Vector3, utils)

import hygrobond

# yade -x sets sys.argv[0] to the script (its __file__ is not the script).
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
YADE_GAP_TOLERANCE_M = 1e-12  # as yade-scripts/packing_strength.py: rounding of r1 + r2 - |x2 - x1|


def parse_args(argv):
    opts = {"export": os.path.join(ROOT, "reference-data", "packing_exports", "seed-1"),
            "hygrobond": os.environ.get("HYGROBOND", os.path.join(ROOT, "target", "release", "hygrobond"))}
    k = 0
    while k < len(argv):
        if argv[k] in ("--export", "--hygrobond") and k + 1 < len(argv):
            opts[argv[k][2:]] = argv[k + 1]
            k += 2
        else:
            raise SystemExit("unknown argument %r; usage: see the docstring" % argv[k])
    return opts


def bond_model(binary, porosity):
    """The BondSizer of `hygrobond uct` for this export: its moisture and bond keys."""
    text = subprocess.run([binary, "uct", "--print-config"], check=True, capture_output=True,
                          text=True).stdout
    cfg = tomllib.loads(text)
    m, b = cfg["moisture"], cfg["bond"]
    kw = dict(saturation=m["saturation"], contact_angle_deg=m["contact_angle_deg"],
              porosity=m["porosity"] if m["porosity"] > 0 else porosity,
              storage_time_h=b["storage_time_h"], t63_h=b["t63_h"],
              method=b["filling_angle_method"], validity=b["validity"])
    if b["temperature_c"] >= 0:
        kw["temperature_c"] = b["temperature_c"]
    else:
        kw["solubility"] = b["solubility"]
    return hygrobond.BondSizer(**kw), b["sigma_max_pa"], b["tau_max_pa"]


def main(argv):
    opts = parse_args(argv)
    d = opts["export"]
    with open(os.path.join(d, "export.toml"), "rb") as f:
        export = tomllib.load(f)
    with open(os.path.join(d, "particles.csv"), newline="") as f:
        particles = [(float(r["x_m"]), float(r["y_m"]), float(r["z_m"]), float(r["radius_m"]))
                     for r in csv.DictReader(f)]
    with open(os.path.join(d, "bonds.csv"), newline="") as f:
        bonds = [(int(r["id1"]), int(r["id2"]), float(r["gap_m"]), float(r["bond_radius_m"]),
                  float(r["normal_adhesion_n"]), float(r["shear_adhesion_n"])) for r in csv.DictReader(f)]

    O.reset()
    mat = O.materials.append(CohFrictMat(young=export["material"]["youngs_modulus_pa"],
                                         poisson=export["material"]["ks_over_kn"],
                                         density=export["material"]["density_kg_m3"],
                                         frictionAngle=math.atan(export["material"]["friction"]),
                                         isCohesive=True, fragile=True, momentRotationLaw=False,
                                         normalCohesion=0.0, shearCohesion=0.0))
    for k, (x, y, z, r) in enumerate(particles):
        if O.bodies.append(utils.sphere(Vector3(x, y, z), r, material=mat)) != k:
            raise SystemExit("sphere %d got another YADE id" % k)
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D()],
                                 [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False,
                                                                           setCohesionOnNewContacts=False)],
                                 [Law2_ScGeom6D_CohFrictPhys_CohesionMoment()]),
                 NewtonIntegrator()]

    sizer, sigma_max, tau_max = bond_model(opts["hygrobond"], export["porosity"])
    gaps, dps = [], []
    for (a, b, *_rest) in bonds:
        pa, pb = O.bodies[a].state.pos, O.bodies[b].state.pos
        ra, rb = O.bodies[a].shape.radius, O.bodies[b].shape.radius
        dx, dy, dz = pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]
        gaps.append(math.sqrt(dx * dx + dy * dy + dz * dz) - ra - rb)  # dem/src/uct.rs
        dps.append(4.0 * ra * rb / (ra + rb))
    radius_over_dp = sizer.bond_radii([g / dp for g, dp in zip(gaps, dps)])

    checks = {"gap": 0, "bond_radius": 0, "normal_adhesion": 0, "shear_adhesion": 0, "yade_gap": 0}
    max_rel = {"bond_radius": 0.0, "yade_gap_m": 0.0}
    for k, (a, b, gap_m, rb_m, fn, fs) in enumerate(bonds):
        radius = float(radius_over_dp[k]) * dps[k]
        area = math.pi * radius * radius  # dem/src/bond/mod.rs: Bond::area
        i = utils.createInteraction(a, b)
        if not isinstance(i.geom, ScGeom6D) or not isinstance(i.phys, CohFrictPhys):
            raise SystemExit("bond %d-%d: no CohFrict interaction" % (a, b))
        p = i.phys
        p.cohesionBroken = False
        p.normalAdhesion = sigma_max * area
        p.shearAdhesion = tau_max * area
        p.fragile = True
        p.unp = min(float(i.geom.penetrationDepth), 0.0)
        checks["gap"] += gaps[k] != gap_m
        checks["bond_radius"] += radius != rb_m
        checks["normal_adhesion"] += p.normalAdhesion != fn
        checks["shear_adhesion"] += p.shearAdhesion != fs
        yade_dev = abs(-float(i.geom.penetrationDepth) - gaps[k])
        checks["yade_gap"] += yade_dev > YADE_GAP_TOLERANCE_M
        max_rel["yade_gap_m"] = max(max_rel["yade_gap_m"], yade_dev)
        max_rel["bond_radius"] = max(max_rel["bond_radius"], abs(radius - rb_m) / rb_m)
    summary = {"export": os.path.relpath(d, ROOT), "bonds": len(bonds),
               "interactions": sum(1 for i in O.interactions if isinstance(i.phys, CohFrictPhys)),
               "sum_bond_radius_m": sum(float(r) * dp for r, dp in zip(radius_over_dp, dps)),
               "differing": checks, "max_relative_bond_radius_difference": max_rel["bond_radius"],
               "max_yade_gap_difference_m": max_rel["yade_gap_m"],
               "hygrobond_abi": "%d.%d.%d" % hygrobond.ABI_VERSION}
    print("EMBEDDING " + json.dumps(summary, sort_keys=True))
    sys.stdout.flush()
    ok = not any(checks.values()) and summary["interactions"] == len(bonds)
    os._exit(0 if ok else 1)  # yade -x: leave without the interactive shell


main(sys.argv[1:])
