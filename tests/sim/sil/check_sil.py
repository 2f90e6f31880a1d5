#!/usr/bin/env python3
"""Checks on vigil-sil output directories (tests/sim/sil).

  check_sil.py same RUN_A RUN_B         logs identical except wall-clock solve times
  check_sil.py differ RUN_A RUN_B       logs of equal length whose agents' states differ
  check_sil.py expect RUN KEY OP VALUE  a summary.json field compared (eq ne le ge lt gt in;
                                        words, so a shell line needs no quoting)
  check_sil.py finite RUN               every logged state and command is finite, and every
                                        number in summary.json (where a NaN is written null)
  check_sil.py separation RUN           each line's separation_m is its ego's distance to the
                                        nearest other agent it logs (the first line's too)
  check_sil.py solves RUN               each cycle solved unless it started in SAFE_STOP or its
                                        input was rejected; the summary counts each solve once
  check_sil.py campaign DIR RUNS        DIR/campaign.json holds RUNS runs and in none did the ego
                                        drive into another (contact with the ego standing, a car
                                        rammed by one aimed at it, is listed but allowed)
"""
import json
import math
import sys

STANDING_M_S = 0.2  # sim_mujoco/sil/sil_metrics.hpp, kStandingM_S


def load_log(run):
    rows = []
    for line in open(f"{run}/log.jsonl"):
        r = json.loads(line)
        r.pop("solve_ms", None)  # wall clock: the only field allowed to differ
        rows.append(r)
    return rows


def non_finite(value, path=""):
    """The paths in a JSON value holding null or a non-finite number."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return [path or "."]
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in non_finite(v, f"{path}.{k}")]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in non_finite(v, f"{path}[{i}]")]
    return []


def main(argv):
    if len(argv) >= 4 and argv[1] == "same":
        a, b = load_log(argv[2]), load_log(argv[3])
        if len(a) != len(b):
            sys.exit(f"logs differ in length: {len(a)} vs {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            if x != y:
                sys.exit(f"logs differ at line {i + 1}:\n{x}\n{y}")
        print(f"identical: {len(a)} lines")
        return
    if len(argv) >= 4 and argv[1] == "differ":
        a, b = load_log(argv[2]), load_log(argv[3])
        if len(a) != len(b):
            sys.exit(f"logs differ in length: {len(a)} vs {len(b)}")
        if all(x["agents"] == y["agents"] for x, y in zip(a, b)):
            sys.exit(f"the agents' states are identical in all {len(a)} lines")
        print(f"the agents' states differ ({len(a)} lines)")
        return
    if len(argv) == 6 and argv[1] == "expect":
        s = json.load(open(f"{argv[2]}/summary.json"))
        key, op, want = argv[3], argv[4], argv[5]
        have = s
        for part in key.split("."):
            have = have[int(part)] if isinstance(have, list) else have[part]
        if op == "in":
            ok = str(have) in want.split(",")
        else:
            w = json.loads(want)
            ok = {"eq": have == w, "ne": have != w, "le": have <= w, "ge": have >= w,
                  "lt": have < w, "gt": have > w}[op]
        print(f"{key} = {have} ({op} {want}: {'ok' if ok else 'FAILED'})")
        if not ok:
            sys.exit(1)
        return
    if len(argv) == 3 and argv[1] == "finite":
        for i, r in enumerate(load_log(argv[2])):
            values = [v for a in r["agents"] for v in a] + r["command"]
            if not all(v is not None and math.isfinite(v) for v in values):
                sys.exit(f"non-finite value at line {i + 1}: {r}")
        bad = non_finite(json.load(open(f"{argv[2]}/summary.json")))
        if bad:
            sys.exit(f"summary.json: null or non-finite at {', '.join(bad)}")
        print("all finite")
        return
    if len(argv) == 3 and argv[1] == "separation":
        for i, r in enumerate(load_log(argv[2])):
            ego, others = r["agents"][0], r["agents"][1:]
            want = min(math.hypot(a[0] - ego[0], a[1] - ego[1]) for a in others)
            if not math.isclose(r["separation_m"], want, rel_tol=1e-12, abs_tol=1e-12):
                sys.exit(f"line {i + 1} (t = {r['t']} s): separation_m {r['separation_m']},"
                         f" its agents are {want} m apart")
        print("every line's separation is its agents'")
        return
    if len(argv) == 3 and argv[1] == "solves":
        rows = [json.loads(line) for line in open(f"{argv[2]}/log.jsonl")]
        s = json.load(open(f"{argv[2]}/summary.json"))
        solve_keys = ("solve_ms", "iterations", "status", "stop", "max_violation")
        for i, r in enumerate(rows):
            if not r["solved"] and any(r[k] is not None for k in solve_keys):
                sys.exit(f"line {i + 1} did not solve but carries solve fields: {r}")
            if r["solved"] and any(r[k] is None for k in solve_keys):
                sys.exit(f"line {i + 1} solved but lacks solve fields: {r}")
        solved = sum(r["solved"] for r in rows)
        in_stop = sum(prev["mode"] == "SAFE_STOP" for prev in rows[:-1])
        stops = sum(s["solve_stops"].values())
        print(f"{len(rows)} cycles: {solved} solved, {s['rejected_inputs']} rejected, "
              f"{in_stop} started in SAFE_STOP; summary: {s['solves']} solves, {stops} by stop")
        if not (solved == s["solves"] == stops):
            sys.exit("the summary does not count each solve once")
        if solved + s["rejected_inputs"] + in_stop != len(rows):
            sys.exit("some cycle neither solved nor had a reason not to")
        return
    if len(argv) == 4 and argv[1] == "campaign":
        runs = json.load(open(f"{argv[2]}/campaign.json"))
        if len(runs) != int(argv[3]):
            sys.exit(f"{len(runs)} runs in {argv[2]}/campaign.json, expected {argv[3]}")
        hit = [r for r in runs if r["collision"]]
        moving = [r for r in hit if r["ego_speed_at_collision_m_s"] > STANDING_M_S]
        for r in hit:
            print(f"collision: {r['behavior']} T_adv {r['t_adv_s']} s seed {r['seed']}"
                  f" at {r['collision_time_s']:.2f} s, the ego at"
                  f" {r['ego_speed_at_collision_m_s']:.2f} m/s")
        print(f"{len(hit)} collisions in {len(runs)} runs, {len(moving)} with the ego moving", end="")
        if runs:
            closest = min(runs, key=lambda r: r["min_separation_m"])
            print(f"; closest {closest['min_separation_m']:.2f} m"
                  f" ({closest['behavior']}, T_adv {closest['t_adv_s']} s, seed {closest['seed']})",
                  end="")
        print()
        if moving:
            sys.exit(1)
        return
    sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
