#!/usr/bin/env python3
"""Whether two batch (or run) folders hold the same results, byte for byte.

    scripts/same_batch_folders.py EXPECTED ACTUAL

Every file under EXPECTED must be under ACTUAL and the other way round, with the same bytes;
only what records wall-clock time is left out: the last column of generations.csv (elapsed
seconds) and, in checkpoint.json, elapsed_s and the size and hash of generations.csv. The
report's files (summary.*, figures/) are compared like the rest. Exit status 0 when the same, 1
otherwise (each difference printed). Standard library only.
"""
import json
import os
import sys


def files_under(root):
    found = set()
    for folder, _, names in os.walk(root):
        for name in names:
            found.add(os.path.relpath(os.path.join(folder, name), root))
    return found


def comparable(path):
    name = os.path.basename(path)
    with open(path, "rb") as f:
        data = f.read()
    if name == "generations.csv":
        return [line.rsplit(b",", 1)[0] for line in data.splitlines()]
    if name == "checkpoint.json":
        j = json.loads(data)
        j.pop("elapsed_s", None)
        for key in ("files", "sha256"):
            j.get(key, {}).pop("generations.csv", None)
        return j
    return data


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    expected, actual = sys.argv[1], sys.argv[2]
    a, b = files_under(expected), files_under(actual)
    problems = [f"only in {expected}: {f}" for f in sorted(a - b)]
    problems += [f"only in {actual}: {f}" for f in sorted(b - a)]
    for f in sorted(a & b):
        if comparable(os.path.join(expected, f)) != comparable(os.path.join(actual, f)):
            problems.append(f"differs: {f}")
    for p in problems:
        print(p)
    if not a:
        print(f"{expected}: no files")
        return 1
    print(f"{len(a & b)} files compared, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
