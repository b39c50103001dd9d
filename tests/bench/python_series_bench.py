#!/usr/bin/env python3
"""What solving a series from Python costs per row (docs/python.md).

In one process, in alternating rounds: `Stack.solve_series` (the loop in C++,
the GIL released) against a Python loop of `set_wrench` + `solve`, with the
solver's own time per row (`solve_us`) as the baseline both include. Prints
median / p99 / max per row and the ratios. For reference, `forcedist solve`'s
cost per row (its wall time minus `forcedist check`'s, another process) too.

    PYTHONPATH=build/python python3 tests/bench/python_series_bench.py [--rounds 10]
"""
import argparse
import csv
import os
import subprocess
import time

import numpy as np

import forcedist

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
STACKS = ["examples/stacks/double_support.yaml", "examples/stacks/hands_and_feet.yaml"]


def stats(values_us):
    v = np.asarray(values_us)
    return f"median {np.median(v):7.2f}  p99 {np.percentile(v, 99):7.2f}  max {v.max():8.2f} us"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--cli", default=os.path.join(SOURCE, "build/bin/forcedist"))
    args = parser.parse_args()
    with open(os.path.join(SOURCE, "examples/motions/reaching.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    w = np.array([[float(r[k]) for k in ("fx", "fy", "fz", "nx", "ny", "nz")] for r in rows])
    n = len(rows)
    for relative in STACKS:
        path = os.path.join(SOURCE, relative)
        stack = forcedist.Stack(path)
        series_wall, loop_calls, solver = [], [], []
        for _ in range(args.rounds):
            stack.restart()
            start = time.perf_counter()
            out = stack.solve_series(w, t=t)
            series_wall.append((time.perf_counter() - start) / n * 1e6)
            solver.extend(out["solve_us"])
            stack.restart()
            for i in range(n):
                start = time.perf_counter()
                stack.set_wrench(w[i, :3], w[i, 3:])
                stack.solve(t[i])
                loop_calls.append((time.perf_counter() - start) * 1e6)
        cli = []
        if os.path.exists(args.cli):
            for _ in range(3):
                start = time.perf_counter()
                subprocess.run([args.cli, "solve", path, "--quiet", "--out", os.devnull], check=True, capture_output=True)
                solve_s = time.perf_counter() - start
                start = time.perf_counter()
                subprocess.run([args.cli, "check", path], check=True, capture_output=True)
                cli.append((solve_s - (time.perf_counter() - start)) / n * 1e6)
        series = np.median(series_wall)
        print(f"{relative}: {n} rows x {args.rounds} rounds")
        print(f"  solver (solve_us)          {stats(solver)}, mean {np.mean(solver):.2f} us")
        print(f"  solve_series, per row      median of rounds {series:7.2f} us (of rounds {min(series_wall):.2f}-{max(series_wall):.2f})")
        print(f"  Python loop, per call      {stats(loop_calls)}")
        print(f"  ratios: solve_series / the solver's mean {series / np.mean(solver):.2f}, "
              f"Python loop's median / solve_series {np.median(loop_calls) / series:.2f}")
        if cli:
            print(f"  forcedist solve, per row   median {np.median(cli):7.2f} us (wall minus check, another process); "
                  f"solve_series / forcedist solve {series / np.median(cli):.2f}")


if __name__ == "__main__":
    main()
