#!/usr/bin/env bash
# Ten million points through seamline-cli and the workbench (docs/benchmarks.md,
# "Ten million points"): the detection's time and peak memory against the raw
# cloud, the workbench's peak memory through its window, and how long Ctrl+C
# takes to end a CLI run when it comes at different moments.
# Usage: scripts/bench-10m.sh [BUILD_DIR] [WORK_DIR]
set -euo pipefail
build=${1:-build}
work=${2:-/tmp/seamline-10m}
cli="$build/bin/seamline-cli"
mkdir -p "$work"
cloud="$work/tjoint-10m.pcd"
[ -f "$cloud" ] || "$cli" generate tjoint --resolution 4000x2500 --seed 1 -o "$cloud" >/dev/null

echo "cloud: $(stat -c %s "$cloud") bytes (binary PCD, x y z rgb: 16 bytes a point)"
/usr/bin/time -f "%e s wall, %M KiB peak resident" "$cli" detect-edges "$cloud" -o "$work/lines.txt" \
  --json "$work/report.json" 2>"$work/time.txt" >"$work/summary.txt"
cat "$work/summary.txt"
tail -n 1 "$work/time.txt"
python3 - "$work/report.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timings_ms"]
print("stages (ms):", ", ".join("%s %.0f" % (k, v) for k, v in t.items()))
PY

# The workbench on the same cloud through its real window under Xvfb: open,
# detect, render every drawn point, grab the window, exit (--detect
# --screenshot), against the empty program (--screenshot alone), median of 3
# runs each. time runs inside xvfb-run, so the peak is the workbench's, not
# Xvfb's. Issue 26's bound: at most 2.5x the raw cloud above the empty program.
app="$build/bin/seamline"
if [ -x "$app" ] && command -v xvfb-run >/dev/null; then
  peak() {  # peak resident KiB of one run of the workbench with the given arguments
    xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/time -f "%M" "$app" "$@" >"$work/app.out" 2>"$work/app.err" || {
      echo "workbench: failed" >&2; cat "$work/app.err" >&2; exit 1; }
    tail -n 1 "$work/app.err"
  }
  median3() { printf "%s\n" "$@" | sort -n | sed -n 2p; }
  # One assignment a run: under set -e a failed run ends the script here (inside
  # an argument list its failure would only end the subshell).
  e1=$(peak --screenshot "$work/empty.png")
  e2=$(peak --screenshot "$work/empty.png")
  e3=$(peak --screenshot "$work/empty.png")
  f1=$(peak "$cloud" --detect --screenshot "$work/workbench.png")
  f2=$(peak "$cloud" --detect --screenshot "$work/workbench.png")
  f3=$(peak "$cloud" --detect --screenshot "$work/workbench.png")
  empty=$(median3 "$e1" "$e2" "$e3")
  full=$(median3 "$f1" "$f2" "$f3")
  raw=$(stat -c %s "$cloud")
  python3 - "$empty" "$full" "$raw" <<'PY'
import sys
empty, full, raw = int(sys.argv[1]) / 1024, int(sys.argv[2]) / 1024, int(sys.argv[3]) / 2**20
above = full - empty
print("workbench, empty (--screenshot): %.1f MiB peak resident (median of 3)" % empty)
print("workbench, open + detect + draw + grab: %.1f MiB (median of 3)" % full)
print("above the empty program: %.1f MiB = %.2fx the raw cloud (%.1f MiB); bound 2.5x: %s"
      % (above, above / raw, raw, "met" if above <= 2.5 * raw else "NOT met"))
PY
fi

# Ctrl+C at 0.2, 0.4, ... s after the start (a run takes about 1 s on an idle
# machine, 5-20 s under load): the time from the signal to the exit.
for delay in 0.2 0.4 0.6 0.8 1 2 4 8; do
  "$cli" detect-edges "$cloud" -o "$work/lines.txt" 2>"$work/int.err" >/dev/null &
  pid=$!
  sleep "$delay"
  sent=$(date +%s.%N)
  kill -INT "$pid" 2>/dev/null || { wait "$pid" || true; echo "Ctrl+C at ${delay} s: the run had ended"; continue; }
  code=0
  wait "$pid" || code=$?
  done_at=$(date +%s.%N)
  stage=$(grep -o '[0-9]*% [a-z -]*' "$work/int.err" | tail -n 1 || true)
  printf "Ctrl+C at %s s (last progress: %s): exit %d after %.3f s\n" "$delay" "${stage:-none}" "$code" \
    "$(echo "$done_at - $sent" | bc)"
done
