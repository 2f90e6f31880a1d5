#!/usr/bin/env python3
"""Compares the plans of two vigil.solution/1 files (tests/planner/tools).

  compare_solutions.py same A B     x, u, P, costs and status identical, number for number
  compare_solutions.py differ A B   the state trajectories x differ
"""
import json
import sys

PLAN = ("x", "u", "P", "costs", "status", "iterations")


def main(argv):
    if len(argv) != 4 or argv[1] not in ("same", "differ"):
        sys.exit(__doc__)
    a, b = json.load(open(argv[2])), json.load(open(argv[3]))
    for f in (a, b):
        if "x" not in f:
            sys.exit(f"no trajectory in {f.get('scenario')} file (status {f.get('status')})")
    if argv[1] == "same":
        for k in PLAN:
            if a.get(k) != b.get(k):
                sys.exit(f"'{k}' differs between {argv[2]} and {argv[3]}")
        print(f"identical plans ({len(a['x'])} states)")
        return
    if a["x"] == b["x"]:
        sys.exit(f"the trajectories of {argv[2]} and {argv[3]} are identical")
    worst = max(abs(p - q) for ra, rb in zip(a["x"], b["x"]) for p, q in zip(ra, rb))
    print(f"trajectories differ (largest state difference {worst:.3g})")


if __name__ == "__main__":
    main(sys.argv)
