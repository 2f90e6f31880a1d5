#!/usr/bin/python3
"""The telemetry link end to end, between processes, over the loopback
configuration (CYCLONEDDS_URI from ctest). Each case checks the monitor's
record itself, not the monitor's own verdict.

  check_link.py loopback  --domain N --monitor M --out DIR -- PUBLISHER ARGS...
      vigil-monitor records while the publisher runs: every PlannerStatus
      (seq 0..cycles-1, no gap, each with what ended its solve) and every
      Event arrives. --min-unsolved N: at least N statuses say their cycle
      did not solve (rejected inputs, SAFE_STOP).
  check_link.py late-join --domain N --monitor M --out DIR --after S -- PUBLISHER ARGS...
      the monitor joins S seconds into the run and still gets the newest
      statuses at once (transient-local), then every later one.
  check_link.py link-down --out DIR -- PUBLISHER ARGS...
      the publisher runs with DDS unable to start: it finishes its run,
      says the link is down, and its counters show it.
  check_link.py no-subscriber --out DIR -- PUBLISHER ARGS...
      nobody listens: the run is unaffected and nothing is dropped.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time


def fail(msg):
    print("check_link: FAIL: " + msg)
    sys.exit(1)


def run_publisher(cmd, timeout=120):
    print("check_link: running " + " ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    sys.stdout.write(p.stdout[-3000:])
    sys.stdout.write(p.stderr[-3000:])
    return p


def cycles_of(pub, out_dir):
    """Cycles the publisher ran: SIL's summary.json or the firmware's result line."""
    summary = os.path.join(out_dir, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
        return s["cycles"], s
    m = re.search(r"result mode=\S+ .* cycles=(\d+) ", pub.stdout)
    if not m:
        fail("no result line from the publisher")
    return int(m.group(1)), None


def events_written(pub):
    m = re.search(r"(\d+) status samples and (\d+) events written", pub.stderr)
    if not m:
        fail("the publisher did not report its telemetry accounts")
    return int(m.group(1)), int(m.group(2))


def read_record(path):
    lines = [json.loads(l) for l in open(path) if l.strip()]
    by = {}
    for l in lines:
        by.setdefault(l["topic"], []).append(l)
    return by


def start_monitor(args, record):
    cmd = [args.monitor, "--domain", str(args.domain), "--until-done", "--wait", "60",
           "--no-view", "--record", record]
    print("check_link: monitor " + " ".join(cmd), flush=True)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def finish_monitor(mon):
    try:
        out, _ = mon.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        mon.kill()
        fail("the monitor did not see the publisher leave within 60 s")
    sys.stdout.write(out)
    if mon.returncode != 0:
        fail("the monitor exited with %d" % mon.returncode)
    return out


def contiguous(seqs, first, last, what):
    if seqs != list(range(first, last + 1)):
        missing = sorted(set(range(first, last + 1)) - set(seqs))
        fail("%s seqs not contiguous %d..%d: %d received, missing %s" %
             (what, first, last, len(seqs), missing[:20]))


def case_loopback(args, cmd):
    record = os.path.join(args.out, "record.jsonl")
    mon = start_monitor(args, record)
    time.sleep(0.5)  # the monitor's reader exists before the run starts
    pub = run_publisher(cmd)
    if pub.returncode != 0:
        fail("publisher exited with %d" % pub.returncode)
    mon_out = finish_monitor(mon)
    cycles, summary = cycles_of(pub, args.out)
    status_n, events_n = events_written(pub)
    by = read_record(record)
    status = [s["seq"] for s in by.get("status", [])]
    events = [e["seq"] for e in by.get("event", [])]
    if status_n != cycles:
        fail("the publisher wrote %d statuses for %d cycles" % (status_n, cycles))
    contiguous(status, 0, cycles - 1, "status")
    contiguous(events, 0, events_n - 1, "event")
    if by.get("gap"):
        fail("the monitor recorded gaps: %s" % by["gap"][:3])
    # The monitor names a reason with planner::to_string, "unknown" outside the enum.
    bad = [s["seq"] for s in by["status"] if s.get("solve_stop") in (None, "unknown")]
    if bad:
        fail("statuses without a known solve_stop: seq %s" % bad[:5])
    if not any(s["solve_stop"] == "converged" for s in by["status"]):
        fail("no status says its solve converged")
    # A status says whether its cycle solved; the loop's solve counter agrees
    # (the first status is INIT's solve, which the counter leaves out).
    for prev, s in zip(by["status"], by["status"][1:]):
        if s.get("solved") != (s["counters"]["solves"] > prev["counters"]["solves"]):
            fail("status seq %d says solved=%s, its counters %d solves after %d" %
                 (s["seq"], s.get("solved"), s["counters"]["solves"], prev["counters"]["solves"]))
    unsolved = sum(1 for s in by["status"] if not s["solved"])
    if unsolved < args.min_unsolved:
        fail("%d statuses say their cycle did not solve, expected at least %d" %
             (unsolved, args.min_unsolved))
    # The monitor's exit line counts the same reasons as its record, each solve once.
    m = re.search(r"solves by stop: (.*)$", mon_out, re.M)
    counted = {}
    for s in by["status"]:
        if s["solved"]:
            counted[s["solve_stop"]] = counted.get(s["solve_stop"], 0) + 1
    said = dict((k, int(v)) for k, v in (p.rsplit(" ", 1) for p in m.group(1).split(", "))) if m else None
    if said != counted:
        fail("the monitor's exit line says %s, its record %s" % (m.group(1) if m else None, counted))
    last = by["status"][-1]["counters"]
    if last["telemetry_drops"] != 0 or last["telemetry_down_cycles"] != 0:
        fail("the loop counted drops or link-down cycles: %s" % last)
    if last["cycles"] != cycles:
        fail("last status counts %d cycles, the run %d" % (last["cycles"], cycles))
    if not by.get("plan") or not by.get("states"):
        fail("no plan or states samples (best-effort topics) arrived")
    print("check_link: OK: %d statuses (seq 0..%d) and %d events, no gap; %d plans, %d states" %
          (len(status), cycles - 1, len(events), len(by["plan"]), len(by["states"])))


def case_late_join(args, cmd):
    record = os.path.join(args.out, "record.jsonl")
    print("check_link: running " + " ".join(cmd), flush=True)
    pub = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(args.after)
    mon = start_monitor(args, record)
    out, err = pub.communicate(timeout=120)
    sys.stdout.write(out[-2000:] + err[-2000:])
    finish_monitor(mon)
    if pub.returncode != 0:
        fail("publisher exited with %d" % pub.returncode)
    cycles = int(re.search(r" cycles=(\d+) ", out).group(1))
    by = read_record(record)
    st = by.get("status", [])
    if not st:
        fail("the late monitor received no status")
    seqs = [s["seq"] for s in st]
    if seqs[0] == 0:
        fail("the monitor was not late (got seq 0): lengthen the run or --after")
    contiguous(seqs, seqs[0], cycles - 1, "status")
    # History arrives at once; live statuses 100 ms apart.
    burst = sum(1 for s in st if s["rx_s"] - st[0]["rx_s"] < 0.05)
    if burst < 10:
        fail("only %d statuses arrived with the first: no history for the late joiner" % burst)
    print("check_link: OK: joined at seq %d, %d historical statuses at once, then every one to %d" %
          (seqs[0], burst, cycles - 1))


def case_link_down(args, cmd):
    pub = run_publisher(cmd)
    if pub.returncode != 0:
        fail("the run did not finish (exit %d) with the link down" % pub.returncode)
    if "telemetry link DOWN" not in pub.stderr:
        fail("no 'telemetry link DOWN' message on stderr")
    cycles, summary = cycles_of(pub, args.out)
    m = re.search(r"(\d+) cycles with the link down, (\d+) frames dropped", pub.stderr)
    if not m or int(m.group(1)) != cycles or int(m.group(2)) < cycles:
        fail("the link-down counters do not cover the %d cycles" % cycles)
    if summary is not None and (summary["telemetry_down_cycles"] != cycles or
                                summary["telemetry_drops"] < cycles):
        fail("summary.json does not show the link down: %s" %
             {k: summary[k] for k in ("telemetry_down_cycles", "telemetry_drops")})
    print("check_link: OK: %d cycles ran with the link down, all counted" % cycles)


def case_no_subscriber(args, cmd):
    pub = run_publisher(cmd)
    if pub.returncode != 0:
        fail("publisher exited with %d" % pub.returncode)
    cycles, summary = cycles_of(pub, args.out)
    status_n, _ = events_written(pub)
    if "no subscriber ever matched" not in pub.stderr:
        fail("the publisher did not say nobody subscribed")
    if status_n != cycles or "the loop dropped 0 frames, 0 cycles with the link down" not in pub.stderr:
        fail("with nobody listening the loop should drop nothing")
    print("check_link: OK: %d cycles, every status written, nothing dropped, no subscriber" % cycles)


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        fail("usage: see the docstring")
    split = argv.index("--")
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=["loopback", "late-join", "link-down", "no-subscriber"])
    ap.add_argument("--domain", type=int, default=0)
    ap.add_argument("--monitor")
    ap.add_argument("--out", required=True)
    ap.add_argument("--after", type=float, default=5.0)
    ap.add_argument("--min-unsolved", type=int, default=0)
    args = ap.parse_args(argv[:split])
    cmd = argv[split + 1:]
    os.makedirs(args.out, exist_ok=True)
    {"loopback": case_loopback, "late-join": case_late_join, "link-down": case_link_down,
     "no-subscriber": case_no_subscriber}[args.case](args, cmd)


if __name__ == "__main__":
    main()
