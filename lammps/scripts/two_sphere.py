"""Two-sphere cases of the parallel bond in LAMMPS with the hygrobond plugin.

    bash lammps/scripts/lmp_env.sh python lammps/scripts/two_sphere.py [--quick] [--out-dir DIR]

The manifest entries are not quick (`hygrobond reference regenerate --quick` skips them):
.ci/lammps.sh makes the LAMMPS venv, reruns this script and compares; a full
`hygrobond reference regenerate` runs it through lmp_env.sh, which needs that venv.

Writes (into reference-data/ by default, and records them in MANIFEST.toml there):
  lammps_two_sphere_cases.csv   one row per case: spheres, bond, kinematics, strengths, dt
  lammps_two_sphere.csv         per case and step: force and torque on both spheres, the
                                bond's normal force and state (0 intact, 1 tension, 2 shear)
  lammps_bond_creation.csv      bonds that fix hygrobond/create sized from a pair's gap
                                through the C ABI: R_B, k_N, k_T per pair, in three runs
                                (CREATION_RUNS): d_ref given (equal pairs on the paper's
                                route, unequal ones on the two-radius toroid), d_ref the
                                group's Sauter mean (every pair two-sphere), Laplace-Young

Kinematics are prescribed: `fix move linear` (x = x0 + v (k dt), LAMMPS's own formula),
constant angular velocities set with `set atom ... omega` and no integrator, so each
step's bond forces follow from the motion alone. tests/tests/lammps_two_sphere.rs drives
hygrobond's law (dem::law::bond_potyondy2004::apply) with the same kinematics and compares.
The bond of each case is given in the data file (R_B, k_N, k_T in the d2_hb_bond section),
so the law alone is compared; lammps_bond_creation.csv checks the sizing separately.
"""
import csv
import math
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "yade-scripts"))
import manifest  # noqa: E402

from lammps import lammps  # noqa: E402

SCRIPT_REL = "lammps/scripts/two_sphere.py"
COMMAND = "bash lammps/scripts/lmp_env.sh python " + SCRIPT_REL
QUICK_COMMAND = COMMAND + " --quick"
NV = 17  # doubles per bond slot (lammps/src/hygrobond_law.h)
COUNTS = 2

R = 0.003  # sphere radius (m)
RB = 0.0012  # bond radius (m)
E = 1.0e8  # Pa
DT = 1.0e-6  # s
STRENGTH = 1.0e6  # sigma_max = tau_max (Pa)


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def case(name, n, gap, v_i, v_j, w_i, w_j, steps):
    """Sphere i at the origin, j at (2R + gap) n."""
    n = unit(n)
    d = 2 * R + gap
    return dict(name=name, x_i=[0.0, 0.0, 0.0], x_j=[d * c for c in n], v_i=v_i, v_j=v_j,
                w_i=w_i, w_j=w_j, steps=steps)


def perp(n):
    n = unit(n)
    t = [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0]
    s = sum(a * b for a, b in zip(t, n))
    return unit([a - s * b for a, b in zip(t, n)])


OBL = unit([1.0, 2.0, -0.5])
CASES = [
    case("pull", [1, 0, 0], 1e-5, [0, 0, 0], [0.05, 0, 0], [0, 0, 0], [0, 0, 0], 2000),
    case("shear", [1, 0, 0], 1e-5, [0, 0, 0], [0, 0.02, 0], [0, 0, 0], [0, 0, 0], 2000),
    case("bend", [1, 0, 0], -1e-6, [0, 0, 0], [0, 0, 0], [0, 0, -20.0], [0, 0, 20.0], 2000),
    case("twist", [1, 0, 0], -1e-6, [0, 0, 0], [0, 0, 0], [-8.0, 0, 0], [8.0, 0, 0], 2000),
    case("oblique", OBL, 2e-6, [0.004, -0.002, 0.001], [0.03, 0.02, -0.01], [3.0, -2.0, 1.0],
         [-5.0, 4.0, 6.0], 2000),
    case("spin", OBL, -1e-6, [0, 0, 0], [0.005 * c for c in perp(OBL)], [800.0 * c for c in OBL],
         [800.0 * c for c in OBL], 2000),
]


def fmt(x):
    return repr(float(x))


def plugin():
    p = os.environ.get("HYGROBOND_LAMMPS_PLUGIN",
                       os.path.join(ROOT, "target", "lammps-plugin", "hygrobondplugin.so"))
    if not os.path.isfile(p):
        sys.exit("no plugin at %s: bash .ci/lammps.sh" % p)
    return p


def write_data(path, atoms, bonds, bond_per_atom, slots, extra):
    """atoms: (id, radius, x); bonds: (i, j); slots: {atom: [values of the d2 array]};
    bond_per_atom = the bonds listed at one atom + extra."""
    lo = min(min(a[2]) for a in atoms) - 0.02
    hi = max(max(a[2]) for a in atoms) + 0.02
    with open(path, "w") as f:
        f.write("hygrobond two-sphere case\n\n%d atoms\n1 atom types\n%d bonds\n1 bond types\n"
                "%d extra bond per atom\n\n" % (len(atoms), len(bonds), extra))
        for ax in "xyz":
            f.write("%s %s %slo %shi\n" % (fmt(lo), fmt(hi), ax, ax))
        f.write("\nAtoms # bpm/sphere\n\n")
        for (aid, r, x) in atoms:
            f.write("%d 1 1 %s 1500 %s %s %s\n" % (aid, fmt(2 * r), fmt(x[0]), fmt(x[1]), fmt(x[2])))
        if bonds:
            f.write("\nBonds\n\n")
            for k, (i, j) in enumerate(bonds):
                f.write("%d 1 %d %d\n" % (k + 1, i, j))
        f.write("\nHbBond\n\n")
        for (aid, _, _) in atoms:
            vals = slots.get(aid, [0.0] * (COUNTS + NV * bond_per_atom))
            f.write("%d %s\n" % (aid, " ".join(fmt(v) for v in vals)))


def header(lmp_cmds, workdir, cols):
    lmp_cmds += [
        "plugin load %s" % plugin(),
        "units si", "atom_style bpm/sphere", "boundary f f f", "newton on on",
        "fix hbs all property/atom d2_hb_bond %d" % cols,
    ]


def run_case(c, workdir):
    """Run one case; returns [(step, f_i, t_i, f_j, t_j, fn, state)]."""
    cols = COUNTS + NV
    slot = [0.0] * cols
    b = COUNTS
    slot[b + 13] = RB
    slot[b + 14] = E / (2 * R)  # k_N = E/dp (18)
    slot[b + 15] = E / (2 * RB)  # k_T = E/(2 R_B) (19)
    data = os.path.join(workdir, "data.%s" % c["name"])
    # LAMMPS's x = x0 + v (k dt): x0 is the position of step 0, whose forces (setup) are
    # evaluated without advancing the bond.
    write_data(data, [(1, R, c["x_i"]), (2, R, c["x_j"])], [(1, 2)], 1, {1: slot}, 0)
    dump = os.path.join(workdir, "dump.%s" % c["name"])
    cmds = []
    header(cmds, workdir, cols)
    cmds += [
        "read_data %s fix hbs NULL HbBond" % data,
        "bond_style hygrobond", "bond_coeff 1 %s %s" % (fmt(STRENGTH), fmt(STRENGTH)),
        "special_bonds lj/coul 1 1 1", "pair_style zero 0.02", "pair_coeff * *",
        "comm_modify vel yes cutoff 0.03", "timestep %s" % fmt(DT),
        "fix mi all move linear NULL NULL NULL",
        "group gi id 1", "group gj id 2", "unfix mi",
        "fix mi gi move linear %s %s %s" % tuple(fmt(v) for v in c["v_i"]),
        "fix mj gj move linear %s %s %s" % tuple(fmt(v) for v in c["v_j"]),
        "set atom 1 omega %s %s %s" % tuple(fmt(v) for v in c["w_i"]),
        "set atom 2 omega %s %s %s" % tuple(fmt(v) for v in c["w_j"]),
        "dump d all custom 1 %s id fx fy fz tqx tqy tqz d2_hb_bond[%d] d2_hb_bond[%d]"
        % (dump, b + 1, b + 17),
        "dump_modify d format float %.17g sort id",
        "thermo 0", "run %d" % c["steps"],
    ]
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    L.commands_list(cmds)
    L.close()
    return read_dump(dump)


def run_restart(c, workdir, split):
    """Case c run for `split` steps, written to a restart file, read back in a new LAMMPS
    (the plugin loaded, `fix property/atom` declared again with the same ID, which takes
    back its per-atom values) and run on to c["steps"]: the per-bond state must survive."""
    cols = COUNTS + NV
    slot = [0.0] * cols
    slot[COUNTS + 13] = RB
    slot[COUNTS + 14] = E / (2 * R)
    slot[COUNTS + 15] = E / (2 * RB)
    data = os.path.join(workdir, "data.restart")
    write_data(data, [(1, R, c["x_i"]), (2, R, c["x_j"])], [(1, 2)], 1, {1: slot}, 0)
    rest = os.path.join(workdir, "restart.bin")
    common = ["bond_coeff 1 %s %s" % (fmt(STRENGTH), fmt(STRENGTH)), "special_bonds lj/coul 1 1 1",
              "pair_style zero 0.02", "pair_coeff * *", "comm_modify vel yes cutoff 0.03",
              "timestep %s" % fmt(DT), "group gi id 1", "group gj id 2",
              "fix mi gi move linear %s %s %s" % tuple(fmt(v) for v in c["v_i"]),
              "fix mj gj move linear %s %s %s" % tuple(fmt(v) for v in c["v_j"])]
    dumps = [os.path.join(workdir, "dump.restart%d" % k) for k in (1, 2)]
    dump = lambda k: ["dump d all custom 1 %s id fx fy fz tqx tqy tqz d2_hb_bond[%d] d2_hb_bond[%d]"
                      % (dumps[k], COUNTS + 1, COUNTS + 17), "dump_modify d format float %.17g sort id"]
    cmds = []
    header(cmds, workdir, cols)
    cmds += ["read_data %s fix hbs NULL HbBond" % data, "bond_style hygrobond"] + common + [
        "set atom 1 omega %s %s %s" % tuple(fmt(v) for v in c["w_i"]),
        "set atom 2 omega %s %s %s" % tuple(fmt(v) for v in c["w_j"])] + dump(0) + [
        "run %d" % split, "write_restart %s" % rest]
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    L.commands_list(cmds)
    L.close()
    cmds = ["plugin load %s" % plugin(), "read_restart %s" % rest,
            "fix hbs all property/atom d2_hb_bond %d" % cols] + common + dump(1) + [
        "run %d" % (c["steps"] - split)]
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    L.commands_list(cmds)
    L.close()
    rows = []
    for path in dumps:
        rows += [r for r in read_dump(path) if r[0] != 0 and (path == dumps[0] or r[0] > split)]
    return rows


def read_dump(path):
    rows = []
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            k += 2
            while not lines[k].startswith("ITEM: ATOMS"):
                k += 1
            a = [float(v) for v in lines[k + 1].split()]
            bb = [float(v) for v in lines[k + 2].split()]
            rows.append((step, a[1:4], a[4:7], bb[1:4], bb[4:7], a[7], a[8]))
            k += 3
        else:
            k += 1
    return rows


# Bond creation: pairs (r_i, r_j, gap/dp-ish gap in m) sized by fix hygrobond/create.
CREATION = [(0.003, 0.003, g) for g in (-1e-5, 0.0, 1e-6, 3e-5, 1e-4, 2.9e-4, 3.1e-4)] + [
    (0.003, 0.0027, 5e-5), (0.0033, 0.003, -2e-6), (0.003, 0.0015, 2e-5), (0.0015, 0.003, 1e-4),
    (0.003, 0.001, 2.5e-4)]
# (run, extra fix keywords): the reference diameter given, the default (the group's Sauter
# mean), and the Laplace-Young bridge (every pair on the two-sphere route)
CREATION_RUNS = [("given", "reference_diameter_m 0.006"), ("sauter", ""),
                 ("laplace_young", "geometry laplace-young reference_diameter_m 0.006")]
MOISTURE = dict(saturation=0.3, porosity=0.42, contact_angle_deg=0.0, storage_time_h=12.0,
                t63_h=12.0, solubility=1.0, range_over_dp=0.05, youngs_modulus_pa=E)


def run_creation(workdir, run, extra):
    """Each pair alone along x, far from the others; returns the created bonds."""
    atoms, pairs = [], []
    for k, (ri, rj, gap) in enumerate(CREATION):
        y = 0.05 * k
        atoms.append((2 * k + 1, ri, [0.0, y, 0.0]))
        atoms.append((2 * k + 2, rj, [ri + rj + gap, y, 0.0]))
        pairs.append((2 * k + 1, 2 * k + 2))
    bpa = 1
    cols = COUNTS + NV * bpa
    data = os.path.join(workdir, "data.creation")
    write_data(data, atoms, [], bpa, {}, bpa)
    dump = os.path.join(workdir, "dump.creation")
    cmds = []
    header(cmds, workdir, cols)
    cmds += [
        "read_data %s fix hbs NULL HbBond" % data,
        "bond_style hygrobond", "bond_coeff 1 %s %s" % (fmt(STRENGTH), fmt(STRENGTH)),
        "special_bonds lj/coul 1 1 1", "pair_style zero 0.02", "pair_coeff * *",
        "comm_modify vel yes cutoff 0.03",
        "fix create all hygrobond/create " + " ".join("%s %s" % kv for kv in MOISTURE.items())
        + " " + extra,
        "dump d all custom 1 %s id d2_hb_bond[%d] d2_hb_bond[%d] d2_hb_bond[%d]"
        % (dump, COUNTS + 14, COUNTS + 15, COUNTS + 16),
        "dump_modify d format float %.17g sort id", "run 0",
    ]
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    L.commands_list(cmds)
    nb = L.get_natoms() and L.extract_global("nbonds")
    d_ref = L.extract_fix("create", 0, 0)  # global scalar: the reference diameter
    L.close()
    with open(dump) as f:
        lines = f.read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    vals = {}
    for l in lines[start:]:
        if l.strip():
            p = l.split()
            vals[int(p[0])] = [float(v) for v in p[1:]]
    rows = []
    for k, (ri, rj, gap) in enumerate(CREATION):
        rb, kn, kt = vals[2 * k + 1]
        xi, xj = atoms[2 * k][2], atoms[2 * k + 1][2]
        rows.append(dict(run=run, pair=k, reference_diameter_m=d_ref, r_i=ri, r_j=rj, gap=gap, x_i_x=xi[0], x_i_y=xi[1], x_i_z=xi[2],
                         x_j_x=xj[0], x_j_y=xj[1], x_j_z=xj[2], bonded=int(rb > 0), radius=rb,
                         kn_per_area=kn, kt_per_area=kt))
    return rows, nb


def main(argv):
    quick = "--quick" in argv
    out_dir = manifest.default_out_dir()
    if "--out-dir" in argv:
        out_dir = argv[argv.index("--out-dir") + 1]
    os.makedirs(out_dir, exist_ok=True)
    workdir = tempfile.mkdtemp(prefix="hygrobond-lammps-two-sphere-")
    version = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    lv = version.version()
    version.close()

    cases_path = os.path.join(out_dir, "lammps_two_sphere_cases.csv")
    hist_path = os.path.join(out_dir, "lammps_two_sphere.csv")
    create_path = os.path.join(out_dir, "lammps_bond_creation.csv")
    with open(cases_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case", "steps", "dt", "r", "bond_radius", "kn_per_area", "kt_per_area",
                    "sigma_max", "tau_max"] + ["%s_%s" % (q, ax) for q in
                    ("x_i", "x_j", "v_i", "v_j", "w_i", "w_j") for ax in "xyz"])
        for c in CASES:
            w.writerow([c["name"], c["steps"], fmt(DT), fmt(R), fmt(RB), fmt(E / (2 * R)),
                        fmt(E / (2 * RB)), fmt(STRENGTH), fmt(STRENGTH)]
                       + [fmt(v) for q in ("x_i", "x_j", "v_i", "v_j", "w_i", "w_j") for v in c[q]])
    with open(hist_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case", "step"] + ["%s_%s" % (q, ax) for q in ("f_i", "t_i", "f_j", "t_j")
                                       for ax in "xyz"] + ["normal_force", "state"])
        for c in CASES:
            for (step, fi, ti, fj, tj, fn, st) in run_case(c, workdir):
                if step == 0:
                    continue
                w.writerow([c["name"], step] + [fmt(v) for v in fi + ti + fj + tj]
                           + [fmt(fn), int(st)])
        # the oblique case again, through a restart file at step 300 of 600
        obl = dict([c for c in CASES if c["name"] == "oblique"][0], name="oblique_restart", steps=600)
        for (step, fi, ti, fj, tj, fn, st) in run_restart(obl, workdir, 300):
            w.writerow([obl["name"], step] + [fmt(v) for v in fi + ti + fj + tj] + [fmt(fn), int(st)])
    rows, nbonds = [], 0
    for run, extra in CREATION_RUNS:
        r, n = run_creation(workdir, run, extra)
        rows += r
        nbonds += n
    with open(create_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (fmt(v) if isinstance(v, float) else v) for k, v in r.items()})
    shutil.rmtree(workdir, ignore_errors=True)
    print("lammps %d: %d cases, %d creation pairs, %d bonds created" % (lv, len(CASES), len(rows), nbonds))
    if manifest.is_committed_dir(out_dir) and not quick:
        params = dict(lammps_version=lv, r=R, bond_radius=RB, youngs_modulus_pa=E, dt=DT,
                      strength_pa=STRENGTH, cases=[c["name"] for c in CASES])
        manifest.record(cases_path, SCRIPT_REL, "lammps", COMMAND, QUICK_COMMAND, ["case"],
                        0.0, 0.0, params, "The two-sphere cases run in LAMMPS (spheres, bond, prescribed velocities and angular velocities, strengths, dt).", quick=False)
        manifest.record(hist_path, SCRIPT_REL, "lammps", COMMAND, QUICK_COMMAND, ["case", "step"],
                        1e-12, 1e-18, params, "Force and torque on both spheres of a bonded pair in LAMMPS 22 Jul 2025 with bond_style hygrobond (the plugin in lammps/), every step, prescribed motion (fix move linear, constant omega): pull, shear, bend, twist, oblique, spin about the bond axis.", quick=False)
        cparams = dict(MOISTURE, lammps_version=lv, pairs=len(CREATION),
                       runs=[r for r, _ in CREATION_RUNS])
        manifest.record(create_path, SCRIPT_REL, "lammps", COMMAND, QUICK_COMMAND, ["run", "pair"],
                        0.0, 0.0, cparams, "Bonds created by fix hygrobond/create (the plugin, through libhygrobond_c) from each pair's gap: R_B, k_N, k_T; d_ref given (paper's route for equal pairs, two-radius toroid for unequal), the group's Sauter mean, and Laplace-Young.", quick=False)


if __name__ == "__main__":
    main(sys.argv[1:])
