#!/usr/bin/env python3
"""Drift between two sets of golden files: the committed ones and a fresh run.

usage: compare.py COMMITTED_DIR FRESH_DIR

Every number must agree to 1e-9 relative to the larger magnitude (or 1e-12
absolute), every string (versions, settings, quirks, refusals) exactly, and the
structure must be the same. Prints each drift and exits 1 if there is any.
"""

import json
import sys
from pathlib import Path

RELATIVE, ABSOLUTE = 1e-9, 1e-12


def drift(a, b, where, out):
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        if a != b:
            out.append(f"{where}: {a!r} -> {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if abs(a - b) > max(RELATIVE * max(abs(a), abs(b)), ABSOLUTE):
            out.append(f"{where}: {a!r} -> {b!r}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{where}: {len(a)} entries -> {len(b)}")
        else:
            for i, (x, y) in enumerate(zip(a, b)):
                drift(x, y, f"{where}[{i}]", out)
    elif isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append(f"{where}.{k}: {'added' if k not in a else 'removed'}")
            else:
                drift(a[k], b[k], f"{where}.{k}", out)
    else:
        out.append(f"{where}: {type(a).__name__} -> {type(b).__name__}")


def main():
    committed, fresh = Path(sys.argv[1]), Path(sys.argv[2])
    names = sorted(p.name for p in committed.glob("*.json"))
    fresh_names = sorted(p.name for p in fresh.glob("*.json"))
    out = []
    if names != fresh_names:
        out.append(f"golden files {names} -> {fresh_names}")
    for n in names:
        if (fresh / n).exists():
            drift(json.loads((committed / n).read_text()), json.loads((fresh / n).read_text()), n, out)
    for line in out[:200]:
        print("drift:", line)
    if len(out) > 200:
        print(f"... and {len(out) - 200} more")
    print(f"{len(names)} golden files compared: {'no drift' if not out else f'{len(out)} drifts'}")
    sys.exit(1 if out else 0)


if __name__ == "__main__":
    main()
