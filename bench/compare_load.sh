#!/usr/bin/env bash
# Compares builds of bench_bumpview_load with Coin3D on one world, in one of the two protocols
# that bench/RESULTS.md uses (on this VM a load's time depends on what ran just before it:
# memory last used as 4 KiB pages, or left idle for a few seconds, is slow to fault in).
#
#   bench/compare_load.sh [--cold] FILE ROUNDS BINARY...
#
# Each round runs Coin's bench_coin_read and then every BINARY (a copy of some build's
# bench_bumpview_load), the order of the binaries rotated by one every round, so each follows
# Coin equally often ("alternating"); with --cold, Coin and the binaries run in a shuffled order,
# each after a 3 s pause. Prints the raw lines, then per binary the median wall and CPU seconds,
# the peak, and the median (range) of the per-round ratio Coin / binary; for the alternating
# protocol also the medians of the runs right after Coin and of the others.
#
# Environment: BUMPVIEW_BENCH_COIN (default build-bench/bench/bench_coin_read).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
coin=${BUMPVIEW_BENCH_COIN:-$root/build-bench/bench/bench_coin_read}
cold=0
if [ "${1:-}" = --cold ]; then
  cold=1
  shift
fi
if [ $# -lt 3 ]; then
  echo "usage: bench/compare_load.sh [--cold] FILE ROUNDS BINARY..." >&2
  exit 2
fi
file=$1
rounds=$2
shift 2
binaries=("$@")
[ -x "$coin" ] || { echo "compare_load: no Coin reader at $coin (see bench/README.md)" >&2; exit 1; }

raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
run() {  # round, name, command...
  local round=$1 name=$2
  shift 2
  echo "$round $name $("$@")" | tee -a "$raw"
}
for ((r = 0; r < rounds; ++r)); do
  if ((cold)); then
    for i in $(seq 0 ${#binaries[@]} | shuf); do
      sleep 3
      if ((i == ${#binaries[@]})); then run "$r" coin "$coin" "$file"; else run "$r" "b$i" "${binaries[$i]}" "$file"; fi
    done
  else
    run "$r" coin "$coin" "$file"
    for ((k = 0; k < ${#binaries[@]}; ++k)); do
      i=$(((k + r) % ${#binaries[@]}))
      run "$r" "b$i" "${binaries[$i]}" "$file"
    done
  fi
done

python3 - "$raw" "$cold" "${binaries[@]}" <<'EOF'
import re, statistics as st, sys
raw, cold, names = sys.argv[1], sys.argv[2] == "1", sys.argv[3:]
runs = {}    # name -> {round: (wall, cpu, peak)}
after = {}   # name -> walls of the runs right after Coin (alternating)
previous = None
for line in open(raw):
    r, name = line.split()[:2]
    wall = float(re.search(r" seconds=([\d.]+)", line).group(1))
    cpu = float(re.search(r"cpu_seconds=([\d.]+)", line).group(1))
    peak = int(re.search(r"peak_kib=(\d+)", line).group(1))
    runs.setdefault(name, {})[r] = (wall, cpu, peak)
    if previous == "coin" and name != "coin":
        after.setdefault(name, []).append(wall)
    previous = name
coin = runs["coin"]
print("\ncoin: wall %.4f s, cpu %.4f s, peak %.1f MB (medians)" % (
    st.median(v[0] for v in coin.values()), st.median(v[1] for v in coin.values()),
    max(v[2] for v in coin.values()) / 1024))
for i, path in enumerate(names):
    v = runs["b%d" % i]
    ratios = [coin[r][0] / v[r][0] for r in v if r in coin]
    line = "%s: wall %.4f s, cpu %.4f s, peak %.1f MB; Coin / it %.1fx (%.1f-%.1fx)" % (
        path, st.median(x[0] for x in v.values()), st.median(x[1] for x in v.values()),
        max(x[2] for x in v.values()) / 1024, st.median(ratios), min(ratios), max(ratios))
    if not cold and after.get("b%d" % i):
        rest = [x[0] for r, x in v.items()]
        for w in after["b%d" % i]:
            rest.remove(w)
        line += "; right after Coin %.4f s" % st.median(after["b%d" % i])
        if rest:
            line += ", the others %.4f s" % st.median(rest)
    print(line)
EOF
