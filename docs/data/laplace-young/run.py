#!/usr/bin/env python3
"""Issue 14 part 6 (docs/laplace-young.md, "What it changes"): the default
compression test with bond.bridge_geometry = "laplace-young" against the
default "toroid" on the same packings, seeds 1-3. The toroid run makes the
packing and writes its checkpoint; the Laplace-Young run crushes that
checkpoint's packing (`--from-checkpoint`: the same spheres, only the bonds
differ). Writes strength.csv here and prints the summary.

usage: python3 docs/data/laplace-young/run.py [--summary-only]
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import uct_cases  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
CSV = HERE / "strength.csv"
CASES = [
    ("toroid", ["--seed", "{seed}"], True, "issue14-default"),
    ("laplace-young", ["--from-checkpoint", "{ckpt}", "--set", 'bond.bridge_geometry="laplace-young"'], False),
]
if "--summary-only" not in sys.argv:
    uct_cases.run_cases(uct_cases.ROOT / "out" / "issue14-ly", CASES, CSV)
print(uct_cases.summary(CSV, "toroid", ["laplace-young"]))
