#!/usr/bin/env python3
"""Two batches of the same experiments side by side, from their summary.csv files.

    scripts/compare_batches.py BATCH_A BATCH_B [--names A B]

Each BATCH is a batch folder with a summary.csv (`leggen-cli report BATCH` writes it). Prints a
Markdown table: per experiment, the mean evolved D and F and the mean D at the reference steps of
each batch, and then the experiments ranked by mean D_ref in each (1 = furthest), so that one sees
which conclusions move from one batch to the other. Standard library only.
"""
import argparse
import csv
import os
import sys


def read_summary(batch):
    path = os.path.join(batch, "summary.csv")
    try:
        with open(path, newline="") as f:
            return {row["label"]: row for row in csv.DictReader(f)}
    except OSError as e:
        sys.exit(f"{path}: {e.strerror} (make it with `leggen-cli report {batch}`)")


def number(row, column):
    text = row.get(column, "") if row else ""
    return float(text) if text else None


def cell(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f}"


def ranks(rows, labels):
    """1 for the experiment with the largest mean D_ref, and so on; experiments without one get none."""
    scored = [(number(rows.get(l), "Dref_mean"), l) for l in labels]
    ordered = sorted((v, l) for v, l in scored if v is not None)[::-1]
    return {l: i + 1 for i, (_, l) in enumerate(ordered)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--names", nargs=2, default=None, help="column names of the two batches")
    args = parser.parse_args()
    name_a, name_b = args.names or (os.path.basename(args.a.rstrip("/")), os.path.basename(args.b.rstrip("/")))
    a, b = read_summary(args.a), read_summary(args.b)
    labels = [l for l in a if l in b]
    if not labels:
        sys.exit("the two batches have no experiment label in common")
    rank_a, rank_b = ranks(a, labels), ranks(b, labels)
    print(f"| Exp | Robot | Method | runs | D {name_a} | D_ref {name_a} | F {name_a} | "
          f"D {name_b} | D_ref {name_b} | F {name_b} | rank by D_ref |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for l in labels:
        ra, rb = a[l], b[l]
        print(f"| {l} | {ra['robot']} | {ra['method']} | {ra['runs']}+{rb['runs']} | "
              f"{cell(number(ra, 'D_mean'))} | {cell(number(ra, 'Dref_mean'))} | {cell(number(ra, 'F_mean'))} | "
              f"{cell(number(rb, 'D_mean'))} | {cell(number(rb, 'Dref_mean'))} | {cell(number(rb, 'F_mean'))} | "
              f"{rank_a.get(l, '–')} → {rank_b.get(l, '–')} |")


if __name__ == "__main__":
    main()
