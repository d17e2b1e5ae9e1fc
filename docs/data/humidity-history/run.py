#!/usr/bin/env python3
"""Issue 14 part 6 (docs/humidity-history.md, "Measurement"): the default
compression test after a 48 h day-night history (make_configs.py writes the
configurations) against constant conditions of the history's mean, seeds
1-3, every case on the same packing per seed: the default run makes the
packing and its checkpoint, every storage case crushes that checkpoint's
packing (`--from-checkpoint`; [storage] and [bond] are run keys). Writes
strength.csv here and prints the summary.

usage: python3 docs/data/humidity-history/run.py [--summary-only]
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import uct_cases  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
CSV = HERE / "strength.csv"
REL = HERE.relative_to(uct_cases.ROOT)
STORAGE = ["saturation-mean", "saturation-cycle", "isotherm-mean", "isotherm-cycle",
           "isotherm-rh-only-cycle", "isotherm-t-only-cycle"]
CASES = [("toroid", ["--seed", "{seed}"], True, "issue14-default")] + [
    (c, ["--from-checkpoint", "{ckpt}", "--config", str(REL / f"{c}.toml")], False) for c in STORAGE
]
if "--summary-only" not in sys.argv:
    uct_cases.run_cases(uct_cases.ROOT / "out" / "issue14-history", CASES, CSV)
print(uct_cases.summary(CSV, "saturation-mean", ["saturation-cycle"]))
print(uct_cases.summary(CSV, "isotherm-mean", ["isotherm-cycle", "isotherm-rh-only-cycle", "isotherm-t-only-cycle"]).split("\n\n", 1)[1])
