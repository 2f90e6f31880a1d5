#!/usr/bin/env bash
# The telemetry benchmark of issue 5 (never in ctest): the planner loop at
# 100 Hz status publishing for SECONDS (default 60) with telemetry off, then
# on with vigil-monitor recording over loopback in another process. Reports
# the worst cycle time of each and their ratio, and the samples lost.
# Both runs put the loop's thread at SCHED_FIFO priority VIGIL_BENCH_RT
# (default 50; 0 = normal policy, e.g. without root), as a Linux ECU would;
# DDS and the writer thread stay at normal priority.
#   toolchain/run-telemetry-bench.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
domain="${VIGIL_BENCH_DOMAIN:-140}"
rt="${VIGIL_BENCH_RT:-50}"
build=build/host-release
out="$build/telemetry-bench"
cmake --build --preset host-release -j2 --target vigil-telemetry-bench vigil-monitor >/dev/null
mkdir -p "$out"
export CYCLONEDDS_URI="file://$PWD/hal/dds/loopback.xml"
bench="$build/firmware/bench/vigil-telemetry-bench"

"$bench" --seconds "$seconds" --rt "$rt" | tee "$out/off.txt"
"$build/hal/dds/vigil-monitor" --domain "$domain" --until-done --wait 60 --no-view \
  --record "$out/record.jsonl" > "$out/monitor.txt" 2>&1 &
monitor=$!
sleep 1
"$bench" --seconds "$seconds" --rt "$rt" --telemetry --domain "$domain" 2> "$out/link.txt" | tee "$out/on.txt"
wait "$monitor"
cat "$out/link.txt" "$out/monitor.txt"
/usr/bin/python3 - "$out" <<'PY'
import json, re, sys
out = sys.argv[1]
def field(path, name):
    return float(re.search(name + r"=(\d+)", open(path).read()).group(1))
off, on = field(out + "/off.txt", "cycle_us_max"), field(out + "/on.txt", "cycle_us_max")
p99_off, p99_on = field(out + "/off.txt", "cycle_us_p99"), field(out + "/on.txt", "cycle_us_p99")
cycles = int(field(out + "/on.txt", "cycles"))
seqs = [json.loads(l)["seq"] for l in open(out + "/record.jsonl") if '"topic":"status"' in l]
gaps = sum(1 for l in open(out + "/record.jsonl") if '"topic":"gap"' in l)
# The INIT cycle's status (seq 0) is also sent: cycles + 1 in all.
lost = (max(seqs) + 1 - len(set(seqs))) if seqs else cycles + 1
print("telemetry bench: worst cycle %.0f us on / %.0f us off = %.3f; p99 %.0f / %.0f us = %.3f; "
      "status received %d of %d, lost %d, gap lines %d"
      % (on, off, on / off, p99_on, p99_off, p99_on / p99_off, len(seqs), cycles + 1, lost, gaps))
PY
