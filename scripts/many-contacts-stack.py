#!/usr/bin/env python3
"""Writes a stack of N polygon contacts with V vertices each, for measuring
how time and memory grow with the contact geometry:

    scripts/many-contacts-stack.py 16 256 > /tmp/many.yaml
    /usr/bin/time -f '%M KB' build/bin/forcedist solve /tmp/many.yaml --out /tmp/many.jsonl

The contacts are 20 cm x 10 cm ellipses (V vertices) on a 1 m circle, all
facing up, mu = 0.7, ankle 8 cm above each; the objective is ankle effort
plus a small force norm; the series is the bundled reaching motion.
"""
import argparse
import math
import os

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("contacts", type=int, help="number of contacts (>= 1)")
parser.add_argument("vertices", type=int, help="vertices per polygon (3 to 256)")
parser.add_argument("--wrenches", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                                       "examples", "motions", "reaching.csv"),
                    help="the wrench series the stack names (default: the bundled reaching motion)")
args = parser.parse_args()
if args.contacts < 1 or not 3 <= args.vertices <= 256:
    parser.error("need at least 1 contact and 3 to 256 vertices")

print("reference_point: [0, 0, 0]")
print("contacts:")
for c in range(args.contacts):
    at = 2 * math.pi * c / args.contacts
    vertices = ", ".join("[%.6f, %.6f]" % (0.1 * math.cos(2 * math.pi * v / args.vertices),
                                           0.05 * math.sin(2 * math.pi * v / args.vertices))
                         for v in range(args.vertices))
    print("  - {name: c%d, type: polygon, position: [%.6f, %.6f, 0], friction: 0.7, "
          "effort_point: [0, 0, 0.08], vertices: [%s]}" % (c, math.cos(at), math.sin(at), vertices))
print("objectives:")
print("  - {type: ankle_effort, weight: 1}")
print("  - {type: force_norm, weight: 1e-3}")
print("solver: {type: interior_point}")
print("wrenches: %s" % os.path.abspath(args.wrenches))
