"""Shared fixtures: the repository root, the `hygrobond` binary and the reference CSVs."""

import csv
import functools
import os
import pathlib
import subprocess
import json

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def hygrobond_binary():
    """$HYGROBOND, else target/release/hygrobond (built by .ci/embedding.sh)."""
    path = pathlib.Path(os.environ.get("HYGROBOND", ROOT / "target" / "release" / "hygrobond"))
    if not path.is_file():
        pytest.fail(f"{path} not found: build it with `cargo build --release -p hygrobond` "
                    "or set HYGROBOND")
    return str(path)


def run_cli(command, *args):
    """`hygrobond COMMAND --flag=value ... --json` as a dict, or None if it rejected the
    inputs (exit 2). ARGS alternate flags and values (a flag alone when followed by a
    flag); `--flag=value` keeps values such as -1e-213 from reading as flags."""
    argv, k = [hygrobond_binary(), command], 0
    while k < len(args):
        if k + 1 < len(args) and not args[k + 1].startswith("--"):
            argv.append(f"{args[k]}={args[k + 1]}")
            k += 2
        else:
            argv.append(args[k])
            k += 1
    p = subprocess.run(argv + ["--json"], capture_output=True, text=True)
    if p.returncode == 2:
        return None
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def reference_rows(name):
    """Rows of reference-data/NAME as dicts of floats (NaN for an empty cell)."""
    with open(ROOT / "reference-data" / name, newline="") as f:
        return [{k: float(v) if v != "" else float("nan") for k, v in row.items()}
                for row in csv.DictReader(f)]


@functools.lru_cache(maxsize=None)
def manifest_tolerance(name):
    """(rtol, atol) with which `hygrobond reference regenerate` compares NAME."""
    import tomllib

    with open(ROOT / "reference-data" / "MANIFEST.toml", "rb") as f:
        for ref in tomllib.load(f)["reference"]:
            if ref["file"] == name:
                return ref["rtol"], ref["atol"]
    raise KeyError(name)
