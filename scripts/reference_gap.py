#!/usr/bin/python3
"""How far evolved champions' distances move when they are walked again at the reference steps.

For a batch folder (leggen-cli batch), or a folder of batch folders (scripts/physics_sweep.sh),
reads every champion.json that holds a reference check (written when a run ends, or by
`leggen-cli verify`) and prints, per batch:
  - the gap |D_ref / D - 1| of its champions: median, worst, and how many exceed 25 %;
  - whether the ranking of the experiments by mean D survives at the reference (Spearman's rho
    between the experiments' mean D and mean D_ref, 1 = the same order);
  - how far the reference walks disagree among themselves (the spread (max - min) / |median| of
    a champion's D over the reference steps, median over the champions): a chaotic gait's
    reference is itself uncertain;
  - the CPU cost is not here: see `leggen-cli bench`.
With --experiments, also one row per experiment (mean D, mean D_ref, median gap).

  scripts/reference_gap.py runs/physics-sweep [--experiments] [--csv OUT]
"""
import argparse
import csv
import json
import os
import statistics
import sys


def champions(batch_dir):
    """(label, seed, D, D_ref, F, F_ref, dt_ref) of every checked champion under batch_dir."""
    rows = []
    for root, _dirs, files in os.walk(batch_dir):
        if "champion.json" not in files:
            continue
        with open(os.path.join(root, "champion.json")) as f:
            c = json.load(f)
        if "reference" not in c:
            continue
        label = os.path.basename(os.path.dirname(root))
        ref = c["reference"]
        ds = [w["figures"]["distance"] for w in ref["walks"]]
        median = ref["figures"]["distance"]
        spread = (max(ds) - min(ds)) / abs(median) if median else float("inf")
        rows.append({
            "spread": spread,
            "label": label,
            "seed": c["seed"],
            "D": c["figures"]["distance"],
            "D_ref": ref["figures"]["distance"],
            "F": c["figures"]["fitness"],
            "F_ref": ref["figures"]["fitness"],
            "dt_ref": ref["time_step"],
        })
    return sorted(rows, key=lambda r: (r["label"], r["seed"]))


def gap(d, d_ref):
    if d == 0.0:
        return 0.0 if d_ref == 0.0 else float("inf")
    return abs(d_ref / d - 1.0)


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return r


def spearman(x, y):
    if len(x) < 2:
        return float("nan")
    rx, ry = ranks(x), ranks(y)
    mx, my = statistics.fmean(rx), statistics.fmean(ry)
    num = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    den = (sum((a - mx) ** 2 for a in rx) * sum((b - my) ** 2 for b in ry)) ** 0.5
    return num / den if den > 0 else float("nan")


def summarise(name, rows):
    gaps = [gap(r["D"], r["D_ref"]) for r in rows]
    by_label = {}
    for r in rows:
        by_label.setdefault(r["label"], []).append(r)
    labels = sorted(by_label)
    mean_d = [statistics.fmean(r["D"] for r in by_label[l]) for l in labels]
    mean_ref = [statistics.fmean(r["D_ref"] for r in by_label[l]) for l in labels]
    return {
        "batch": name,
        "champions": len(rows),
        "experiments": len(labels),
        "median_gap": statistics.median(gaps) if gaps else float("nan"),
        "worst_gap": max(gaps) if gaps else float("nan"),
        "over_25": sum(g > 0.25 for g in gaps),
        "mean_D": statistics.fmean(r["D"] for r in rows) if rows else float("nan"),
        "mean_D_ref": statistics.fmean(r["D_ref"] for r in rows) if rows else float("nan"),
        "rank_rho": spearman(mean_d, mean_ref),
        "ref_spread": statistics.median(r["spread"] for r in rows) if rows else float("nan"),
        "per_experiment": [
            {"label": l, "runs": len(by_label[l]), "mean_D": d, "mean_D_ref": dr,
             "median_gap": statistics.median(gap(r["D"], r["D_ref"]) for r in by_label[l])}
            for l, d, dr in zip(labels, mean_d, mean_ref)
        ],
    }


def batches(folder):
    if os.path.exists(os.path.join(folder, "batch.json")):
        return [(os.path.basename(os.path.normpath(folder)), folder)]
    found = []
    for entry in sorted(os.listdir(folder)):
        path = os.path.join(folder, entry)
        if os.path.exists(os.path.join(path, "batch.json")):
            found.append((entry, path))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="a batch folder, or a folder of batch folders")
    parser.add_argument("--experiments", action="store_true", help="one row per experiment too")
    parser.add_argument("--csv", help="write the per-champion figures to this CSV file")
    args = parser.parse_args()
    found = batches(args.folder)
    if not found:
        sys.exit(f"error: {args.folder}: no batch folder (batch.json) here or one level down")
    summaries, all_rows = [], []
    for name, path in found:
        rows = champions(path)
        for r in rows:
            all_rows.append(dict(batch=name, gap=gap(r["D"], r["D_ref"]), **r))
        if rows:
            summaries.append(summarise(name, rows))
    print("| batch | champions | median gap | worst gap | > 25 % | mean D (m) | mean D_ref (m) | rank rho | reference spread |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in summaries:
        print(f"| {s['batch']} | {s['champions']} | {100 * s['median_gap']:.1f} % | "
              f"{100 * s['worst_gap']:.1f} % | {s['over_25']} | {s['mean_D']:.3f} | "
              f"{s['mean_D_ref']:.3f} | {s['rank_rho']:.2f} | {100 * s['ref_spread']:.0f} % |")
    if args.experiments:
        for s in summaries:
            print(f"\n{s['batch']}:\n\n| exp | runs | mean D (m) | mean D_ref (m) | median gap |")
            print("|---|---|---|---|---|")
            for e in s["per_experiment"]:
                print(f"| {e['label']} | {e['runs']} | {e['mean_D']:.3f} | {e['mean_D_ref']:.3f} | "
                      f"{100 * e['median_gap']:.1f} % |")
    if args.csv:
        tmp = args.csv + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["batch", "label", "seed", "D", "D_ref", "gap", "F",
                                              "F_ref", "dt_ref", "spread"])
            w.writeheader()
            w.writerows(all_rows)
        os.replace(tmp, args.csv)


if __name__ == "__main__":
    main()
