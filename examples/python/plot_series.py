#!/usr/bin/env python3
"""Solve a stack's wrench series from Python and plot it with matplotlib: each
polygon contact's CoP over time (local x and y) and every contact's normal
force.

    PYTHONPATH=build/python python3 examples/python/plot_series.py \\
        examples/stacks/hands_and_feet.yaml --out hands_and_feet.png

The series defaults to examples/motions/reaching.csv; `--wrenches` gives
another CSV with t,fx,fy,fz,nx,ny,nz columns (and NAME.active columns for the
stack's switchable contacts, as `forcedist solve` reads them).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import forcedist  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REACHING = os.path.normpath(os.path.join(HERE, "..", "motions", "reaching.csv"))


def main():
    parser = argparse.ArgumentParser(description="Solve a series and plot CoPs and normal forces.")
    parser.add_argument("stack", help="stack config (YAML)")
    parser.add_argument("--wrenches", default=REACHING, help="wrench series CSV")
    parser.add_argument("--out", default="series.png", help="image to write (.png, .svg, .pdf)")
    args = parser.parse_args()

    stack = forcedist.Stack(args.stack)
    with open(args.wrenches) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    wrenches = np.array([[float(r[k]) for k in ("fx", "fy", "fz", "nx", "ny", "nz")] for r in rows])
    active = {}
    for name in stack.contacts:
        if rows and f"{name}.active" in rows[0]:
            active[name] = np.array([r[f"{name}.active"] in ("1", "true") for r in rows])
    out = stack.solve_series(wrenches, t=t, active=active)
    solved = np.array([s in ("optimal", "suboptimal") for s in out["status"]])
    print(f"{len(rows)} rows, {solved.sum()} solved; median solve {np.median(out['solve_us']):.1f} us")

    fig, (cop_axes, force_axes) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for name in stack.contacts:
        contact = out["contacts"][name]
        cop = np.where(solved[:, None], contact["cop"], np.nan)
        if np.isfinite(cop).any():
            cop_axes.plot(t, cop[:, 0] * 1000, label=f"{name} x")
            cop_axes.plot(t, cop[:, 1] * 1000, "--", label=f"{name} y")
        force_axes.plot(t, np.where(solved, contact["normal_force"], np.nan), label=name)
    cop_axes.set_ylabel("CoP, local frame (mm)")
    cop_axes.legend(fontsize="small", ncol=2)
    force_axes.set_ylabel("normal force (N)")
    force_axes.set_xlabel("t (s)")
    force_axes.legend(fontsize="small")
    fig.suptitle(os.path.basename(args.stack))
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"plot: {args.out}")


if __name__ == "__main__":
    main()
