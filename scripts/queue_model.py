#!/usr/bin/env python3
"""A discrete-event model of the batch queue on many cores, fed with measured walk costs.

    scripts/queue_model.py COSTS.csv [--cores 8 32 128 512] [--runs-per-experiment 10]
        [--generations 101] [--walks 50] [--coordinator-ms 1.0] [--seed 1]

COSTS.csv is what `leggen-cli batch ... --walk-costs COSTS.csv` writes: one row per walk with its
experiment's label and the CPU seconds its worker spent on it (falls, which end early, included).
The model builds a batch like the paper set (each experiment of the file × runs-per-experiment
seeds; each run `generations` generations of `walks` walks, every walk's cost drawn from the
measured costs of its experiment) and schedules it as core/src/run/batch_queue.cpp does:
- runs start in order while fewer walks wait than there are walkers;
- a run's next generation enters the queue when the last walk of its generation is in;
- free walkers take walks first in, first out; one walk at a time per walker;
- the coordinator (rank 0) handles the results one at a time, `coordinator-ms` each (what it
  does per walk: the message, the CSV rows and checkpoint of a generation shared over its walks);
  a walker gets its next walk when its result has been handled.
Prints a Markdown table: per core count (one walker a core, the coordinator on top: it needs
little CPU), the makespan, the ideal (total CPU ÷ cores), the efficiency (ideal ÷ makespan) and
how busy the coordinator was. The reference checks (a few walks per run) are left out.
Standard library only.
"""
import argparse
import collections
import csv
import heapq
import random
import sys


def read_costs(path):
    costs = collections.defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            cpu = float(row["cpu_s"])
            if cpu >= 0:
                costs[row["label"]].append(cpu)
    if not costs:
        sys.exit(f"{path}: no walk with a measured CPU time")
    return costs


def simulate(runs, walkers, coordinator_s):
    """runs: list of runs, each a list of generations, each a list of walk costs (s)."""
    waiting = collections.deque()  # (run, cost)
    next_run = 0
    generation_of = [0] * len(runs)
    outstanding = [0] * len(runs)
    in_flight = 0
    events = []  # (time a walk ends, walker id, run)
    coordinator_free = 0.0
    now = 0.0
    free_walkers = list(range(walkers))
    handled_total = 0.0

    def queue_generation(r):
        walks = runs[r][generation_of[r]]
        outstanding[r] = len(walks)
        for c in walks:
            waiting.append((r, c))

    def admit():
        nonlocal next_run, in_flight
        while next_run < len(runs) and (in_flight == 0 or len(waiting) < walkers):
            in_flight += 1
            queue_generation(next_run)
            next_run += 1

    def dispatch(t):
        while free_walkers and waiting:
            w = free_walkers.pop()
            r, c = waiting.popleft()
            heapq.heappush(events, (t + c, w, r))

    admit()
    dispatch(0.0)
    while events:
        end, w, r = heapq.heappop(events)
        # The coordinator handles the result when it is free, then the walker takes the next walk.
        handled = max(end, coordinator_free) + coordinator_s
        handled_total += coordinator_s
        coordinator_free = handled
        now = handled
        outstanding[r] -= 1
        if outstanding[r] == 0:
            generation_of[r] += 1
            if generation_of[r] < len(runs[r]):
                queue_generation(r)
            else:
                in_flight -= 1
        free_walkers.append(w)
        admit()
        dispatch(now)
    return now, handled_total


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("costs")
    parser.add_argument("--cores", type=int, nargs="+", default=[8, 32, 128, 512])
    parser.add_argument("--runs-per-experiment", type=int, default=10)
    parser.add_argument("--generations", type=int, default=101)
    parser.add_argument("--walks", type=int, default=50)
    parser.add_argument("--coordinator-ms", type=float, default=1.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    costs = read_costs(args.costs)
    rng = random.Random(args.seed)
    runs = []
    for label in sorted(costs):
        for _ in range(args.runs_per_experiment):
            runs.append([[rng.choice(costs[label]) for _ in range(args.walks)] for _ in range(args.generations)])
    total = sum(c for run in runs for g in run for c in g)
    walks = sum(len(g) for run in runs for g in run)
    print(f"{len(runs)} runs × {args.generations} generations × {args.walks} walks = {walks} walks, "
          f"{total / 3600:.1f} CPU-hours (costs of {sum(len(v) for v in costs.values())} measured walks, "
          f"{len(costs)} experiments); coordinator {args.coordinator_ms} ms a walk\n")
    print("| cores | makespan | ideal (CPU ÷ cores) | efficiency | coordinator busy |")
    print("|---|---|---|---|---|")
    for cores in args.cores:
        walkers = cores  # the coordinator shares a core: it sleeps while it waits (docs/cluster.md)
        makespan, busy = simulate(runs, walkers, args.coordinator_ms / 1000.0)
        ideal = total / cores
        print(f"| {cores} | {makespan / 3600:.2f} h ({makespan / 60:.0f} min) | "
              f"{ideal / 3600:.2f} h ({ideal / 60:.0f} min) | {ideal / makespan:.2f} | {busy / makespan:.0%} |")


if __name__ == "__main__":
    main()
