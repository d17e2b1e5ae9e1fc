#!/usr/bin/env python3
"""Shared runner of the issue-14 "what it changes" measurements
(docs/data/laplace-young/run.py, docs/data/size-distribution/run.py,
docs/data/humidity-history/run.py): runs `hygrobond uct` cases over seeds,
one run at a time under `nice -n 5`, and writes one CSV row per run.

Each case is (name, args, makes_checkpoint[, out_name]) with `{seed}` and
`{ckpt}` (the seed's checkpoint, written by the case marked
makes_checkpoint) substituted. A run whose output directory already holds
the result of the same command (cmd.txt) is read, not rerun: the scripts
share the default runs (out/issue14-default) that make the packings.
The binary: $HYGROBOND, else target/release/hygrobond of the repository.
"""
import csv
import json
import os
import pathlib
import statistics
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("HYGROBOND", str(ROOT / "target" / "release" / "hygrobond"))
SEEDS = [1, 2, 3]
FIELDS = [
    "case", "seed", "compressive_strength_pa", "peak", "particles", "bonds_created",
    "mean_bond_radius_over_dp", "porosity", "saturation_recovered", "f_pk",
    "steps", "wall_time_s", "load_1min",
]


def load1():
    return float(pathlib.Path("/proc/loadavg").read_text().split()[0])


def run_cases(out_dir, cases, csv_path, seeds=SEEDS):
    """cases: list of (name, args, makes_checkpoint). Runs every seed's
    cases in order; returns the rows."""
    out_dir = pathlib.Path(out_dir)
    rows = []
    for seed in seeds:
        ckpt = None
        for case in cases:
            name, args, makes_checkpoint = case[:3]
            run_out = (ROOT / "out" / case[3] if len(case) > 3 else out_dir) / f"{name}-{seed}"
            subst = [a.format(seed=seed, ckpt=ckpt) for a in args]
            cmd = ["nice", "-n", "5", BIN, "uct", *subst, "--set", "output.vtk=false",
                   "--out", str(run_out), "--overwrite", "--quiet", "--json"]
            load = load1()
            print(" ".join(cmd), flush=True)
            done = run_out / "cmd.txt"
            if done.exists() and done.read_text() == " ".join(cmd[3:]):
                r = json.loads((run_out / "result.json").read_text())
                load = float((run_out / "load.txt").read_text())
                print("  (read from the earlier run)")
            else:
                p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
                if p.returncode != 0:
                    raise SystemExit(f"{name} seed {seed} failed:\n{p.stderr}")
                r = json.loads(p.stdout)
                (run_out / "load.txt").write_text(repr(load))
                done.write_text(" ".join(cmd[3:]))
            if makes_checkpoint:
                ckpt = str(run_out / "checkpoint_precompressed.json")
            row = {k: r.get(k) for k in FIELDS}
            row.update(case=name, seed=seed, load_1min=load)
            rows.append(row)
            print(f"  {r['compressive_strength_pa']:.2f} Pa, {r['bonds_created']} bonds, "
                  f"{r['wall_time_s']:.0f} s, load {load}", flush=True)
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
        w.writeheader()
        for row in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    return rows


def read_csv(csv_path):
    with open(csv_path) as f:
        return list(csv.DictReader(f))


def summary(csv_path, base, against):
    """A markdown table per case (strength per seed, mean, sample sd) and
    each case in `against` relative to `base`, per seed."""
    rows = read_csv(csv_path)
    by = {}
    for r in rows:
        by.setdefault(r["case"], {})[int(r["seed"])] = r
    out = ["| case | strength per seed (kPa) | mean (kPa) | sd (kPa) | particles | bonds | mean R_B/dp | porosity | S recovered |",
           "|---|---|---|---|---|---|---|---|---|"]
    for case, per in by.items():
        seeds = sorted(per)
        st = [float(per[s]["compressive_strength_pa"]) / 1e3 for s in seeds]
        m = lambda k: statistics.mean(float(per[s][k]) for s in seeds)
        sd = statistics.stdev(st) if len(st) > 1 else float("nan")
        out.append(f"| {case} | {', '.join(f'{x:.2f}' for x in st)} | {statistics.mean(st):.2f} | {sd:.2f} "
                   f"| {m('particles'):.0f} | {m('bonds_created'):.0f} | {m('mean_bond_radius_over_dp'):.4f} "
                   f"| {m('porosity'):.4f} | {m('saturation_recovered'):.4f} |")
    out.append("")
    for case in against:
        d = [100 * (float(by[case][s]["compressive_strength_pa"]) / float(by[base][s]["compressive_strength_pa"]) - 1)
             for s in sorted(by.get(case, {})) if s in by.get(base, {})]
        if d:
            sd = statistics.stdev(d) if len(d) > 1 else float("nan")
            out.append(f"- {case} against {base}, per seed: {', '.join(f'{x:+.1f} %' for x in d)}; "
                       f"mean {statistics.mean(d):+.1f} %, sd {sd:.1f} %")
    loads = [float(r["load_1min"]) for r in rows]
    walls = [float(r["wall_time_s"]) for r in rows]
    out.append(f"- {len(rows)} runs, wall time {min(walls):.0f}-{max(walls):.0f} s each "
               f"(total {sum(walls) / 60:.1f} min), 1-minute load {min(loads):.1f}-{max(loads):.1f}")
    return "\n".join(out)
