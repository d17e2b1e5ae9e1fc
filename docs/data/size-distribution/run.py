#!/usr/bin/env python3
"""Issue 14 part 6 (docs/size-distribution.md, "What it changes"): the
urea-like lognormal size distribution (urea-lognormal.toml: 1-4 mm, mass
median 2.5 mm, gsd 1.35) against the monodisperse sample of its Sauter
mean diameter (mono-d32.toml), both in the reduced 30 mm x 36 mm cylinder,
seeds 1-3 (each its own packing: the sizes are a key of the fill). Writes
strength.csv here and prints the summary.

usage: python3 docs/data/size-distribution/run.py [--summary-only]
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import uct_cases  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
CSV = HERE / "strength.csv"
REL = HERE.relative_to(uct_cases.ROOT)
CASES = [
    ("mono-d32", ["--config", str(REL / "mono-d32.toml"), "--seed", "{seed}"], False),
    ("urea-lognormal", ["--config", str(REL / "urea-lognormal.toml"), "--seed", "{seed}"], False),
]
if "--summary-only" not in sys.argv:
    uct_cases.run_cases(uct_cases.ROOT / "out" / "issue14-sizes", CASES, CSV)
print(uct_cases.summary(CSV, "mono-d32", ["urea-lognormal"]))
