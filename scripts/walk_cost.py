#!/usr/bin/env python3
"""CPU seconds per walk of evolved gaits, and what a batch's full budget would take here.

For every experiment of a batch folder (leggen-cli batch), the last generation's walks of each
run are walked again by `leggen-cli simulate` at the given walk time (default 60 s, the paper's)
and the CPU time of each walk is taken from its output (`cpu_seconds`: the walk alone). The full-budget
estimate is: runs × walks per run × mean CPU seconds per walk ÷ workers ÷ parallel efficiency.

  scripts/walk_cost.py runs/paper-small --walks 5 --seeds 10 --budget 5000 --workers 2 \
      --efficiency 0.95 [--cli build/release/app/leggen-cli] [--json OUT]

Prints a Markdown table (one row per experiment) and the estimate; --json writes the figures.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile


def last_generation_genomes(run_dir, count):
    with open(os.path.join(run_dir, "individuals.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    if not body:
        return []
    # The genes are the columns after "outcome" (docs/run-folder.md).
    first_gene = header.index("outcome") + 1
    generation = header.index("generation")
    last = max(int(r[generation]) for r in body)
    genes = header[first_gene:]
    picked = [r for r in body if int(r[generation]) == last][:count]
    return [dict(zip(genes, map(float, r[first_gene:]))) for r in picked]


def walk_cpu_seconds(cli, robot, genome_file, walk_time):
    # The walk's own CPU time as simulate measures it (without the process's start-up).
    done = subprocess.run([cli, "simulate", "--robot", robot, "--genome", genome_file,
                           "--walk-time", str(walk_time), "--json"], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{genome_file}: leggen-cli simulate failed: {done.stderr.strip()}")
    result = json.loads(done.stdout)
    return result["cpu_seconds"], result


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("batch")
    p.add_argument("--cli", default="build/release/app/leggen-cli")
    p.add_argument("--walk-time", type=float, default=60.0)
    p.add_argument("--walks", type=int, default=5, help="walks per run timed (default 5)")
    p.add_argument("--seeds", type=int, default=10, help="runs per experiment of the full budget")
    p.add_argument("--budget", type=int, default=5000, help="walks per run of the full budget")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--efficiency", type=float, default=1.0, help="parallel efficiency (bench)")
    p.add_argument("--json")
    a = p.parse_args()

    with open(os.path.join(a.batch, "batch.json")) as f:
        batch = json.load(f)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for e in batch["experiments"]:
            label = e["label"]
            exp_dir = os.path.join(a.batch, label)
            seconds, simulated = [], []
            for seed_dir in sorted(os.listdir(exp_dir)) if os.path.isdir(exp_dir) else []:
                run_dir = os.path.join(exp_dir, seed_dir)
                with open(os.path.join(run_dir, "config.json")) as f:
                    config = json.load(f)
                for i, genes in enumerate(last_generation_genomes(run_dir, a.walks)):
                    genome = os.path.join(tmp, f"{label}_{seed_dir}_{i}.json")
                    with open(genome, "w") as f:
                        json.dump({"schema": "leggen.genome/1", "method": config["method"],
                                   "pattern": config["pattern"], "genes": genes}, f)
                    cpu, result = walk_cpu_seconds(a.cli, config["robot_source"], genome, a.walk_time)
                    seconds.append(cpu)
                    simulated.append(result["simulated_time"])
            if not seconds:
                continue
            mean = sum(seconds) / len(seconds)
            rows.append({"label": label, "robot": os.path.basename(e["robot"]), "method": e["method"],
                         "pattern": e["pattern"], "walks_timed": len(seconds),
                         "cpu_seconds_per_walk": mean,
                         "mean_simulated_seconds": sum(simulated) / len(simulated)})
    total_cpu = sum(r["cpu_seconds_per_walk"] for r in rows) * a.seeds * a.budget
    hours = total_cpu / a.workers / a.efficiency / 3600.0
    print(f"| experiment | robot | method | walks timed | simulated s (mean) | CPU s per {a.walk_time:g} s walk |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['label']} | {r['robot']} | {r['method']} {r['pattern']} | {r['walks_timed']} | "
              f"{r['mean_simulated_seconds']:.1f} | {r['cpu_seconds_per_walk']:.3f} |")
    print(f"\nFull budget ({len(rows)} experiments × {a.seeds} runs × {a.budget} walks): "
          f"{total_cpu / 3600.0:.1f} CPU-hours, {hours:.1f} h on {a.workers} workers "
          f"at parallel efficiency {a.efficiency:g}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"experiments": rows, "cpu_hours": total_cpu / 3600.0, "hours": hours,
                       "workers": a.workers, "efficiency": a.efficiency, "seeds": a.seeds,
                       "budget": a.budget, "walk_time": a.walk_time}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
