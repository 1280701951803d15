#!/usr/bin/python3
"""The champions' designs and figures of a co-design batch, as Markdown tables and a CSV.

Usage: docs/results/codesign/designs.py BATCH_DIR [OUT_CSV]
Reads every BATCH_DIR/<experiment>/seed-N/champion.json and, for co-design runs,
champion_robot.json (the evolved robot). Standard library only.
"""
import csv
import json
import pathlib
import statistics
import sys


def robot_figures(robot):
    legs = robot["legs"]
    leg_mass = legs["thigh"]["mass"] + legs["shin"]["mass"] + legs.get("paw", {}).get("mass", 0.0)
    return {
        "body_length": robot["body"]["size"][0],
        "thigh_length": legs["thigh"]["size"][1],
        "shin_length": legs["shin"]["size"][1],
        "mass": robot["body"]["mass"] + legs["count"] * leg_mass,
    }


def main():
    batch = pathlib.Path(sys.argv[1])
    rows = []
    for champion_file in sorted(batch.glob("*/seed-*/champion.json")):
        run = champion_file.parent
        champion = json.loads(champion_file.read_text())
        robot_file = run / "champion_robot.json"
        robot = json.loads(robot_file.read_text()) if robot_file.exists() else champion["robot"]
        figures = champion["figures"]
        rows.append({"experiment": run.parent.name, "seed": int(run.name.split("-")[1]),
                     "fitness": figures["fitness"], "distance": figures["distance"],
                     "instability": figures["instability"], "contacts": figures["contacts"],
                     **robot_figures(robot)})
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=list(rows[0].keys()))
            writer.writeheader()
            writer.writerows(rows)
    columns = ["fitness", "distance", "instability", "contacts", "body_length", "thigh_length",
               "shin_length", "mass"]
    print("| experiment | runs | " + " | ".join(f"{c} median [min, max]" for c in columns) + " |")
    print("|---|---|" + "---|" * len(columns))
    for experiment in sorted({r["experiment"] for r in rows}):
        group = [r for r in rows if r["experiment"] == experiment]
        cells = []
        for c in columns:
            values = [r[c] for r in group]
            cells.append(f"{statistics.median(values):.3f} [{min(values):.3f}, {max(values):.3f}]")
        print(f"| {experiment} | {len(group)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
