#!/usr/bin/env bash
# Frame rate of the steep-quality techniques against `none` (issue #6 target, spec/tradeoff.md
# "Steep quality"): per world and round, every method renders back to back at 800×600 with
# `bumpview render --stats`; the median frame of each run is printed with the percentage of
# `none`'s frame rate in the same round (= none ms / method ms) and the load average, then the
# medians over the rounds, of the wall-clock frame and of the process CPU time per frame
# (`median_frame_cpu`, all threads: what the other jobs of a shared machine distort least).
# Markdown to stdout.
#
#   bench/tradeoff/frame_rate.sh [BUMPVIEW] [ROUNDS] [FRAMES]
#
# BUMPVIEW defaults to build/apps/bumpview, ROUNDS to 3, FRAMES to 30. Worlds: worlds/demo.x3dv
# and the corpus world p04 ($BUMPVIEW_CORPUS_DIR, default /work/shared/corpus). Methods:
# $BUMPVIEW_FPS_METHODS (default "none steep steep-shadow steep-shadow:march relief castle-steep
# parallax"); METHOD:SHADOW renders METHOD with --shadow SHADOW.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
bumpview=${1:-$root/build/apps/bumpview}
rounds=${2:-3}
frames=${3:-30}
corpus=${BUMPVIEW_CORPUS_DIR:-/work/shared/corpus}
methods=(${BUMPVIEW_FPS_METHODS:-none steep steep-shadow steep-shadow:march relief castle-steep parallax})
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

declare -A worlds=([demo]="$root/worlds/demo.x3dv"
                   [p04]="$corpus/cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_on_primitives.wrl")
results=$out/results.tsv

for round in $(seq 1 "$rounds"); do
  for world in demo p04; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    for m in "${methods[@]}"; do
      shadow=()
      [[ $m == *:* ]] && shadow=(--shadow "${m#*:}")
      "$bumpview" render "${worlds[$world]}" -o "$out/frame.png" --size 800x600 --frames "$frames" --stats \
        --method "${m%%:*}" "${shadow[@]}" >"$out/stats.json" 2>/dev/null
      times=$(/usr/bin/python3 -c 'import json, sys; t = json.load(open(sys.argv[1]))["times_ms"]
print(t["median_frame"], t["median_frame_cpu"], sep="\t")' "$out/stats.json")
      printf '%s\t%s\t%s\t%s\t%s\n' "$world" "$round" "$load" "$m" "$times" >>"$results"
    done
  done
done

/usr/bin/python3 - "$results" "${methods[@]}" <<'EOF'
import statistics, sys
path, methods = sys.argv[1], sys.argv[2:]
rows = {}
cpu = {}
loads = {}
for line in open(path):
    world, round_, load, method, ms, cpu_ms = line.split('\t')
    rows.setdefault((world, round_), {})[method] = float(ms)
    cpu.setdefault((world, round_), {})[method] = float(cpu_ms)
    loads[(world, round_)] = load
others = [m for m in methods if m != 'none']
print('| world | round | load | none ms | ' + ' | '.join(others) + ' |')
print('|---|---|---:|---:|' + '---:|' * len(others))
percent = {}
cpu_percent = {}
for (world, round_), ms in rows.items():
    cells = []
    for m in others:
        p = 100.0 * ms['none'] / ms[m]
        percent.setdefault((world, m), []).append(p)
        cpu_percent.setdefault((world, m), []).append(100.0 * cpu[(world, round_)]['none'] / cpu[(world, round_)][m])
        cells.append(f'{ms[m]:.1f} ({p:.0f} %)')
    print(f'| {world} | {round_} | {loads[(world, round_)]} | {ms["none"]:.1f} | ' + ' | '.join(cells) + ' |')
print()
print('| world | ' + ' | '.join(others) + ' |')
print('|---|' + '---:|' * len(others))
for world in sorted({w for w, _ in rows}):
    print(f'| {world} (median %) | ' + ' | '.join(f'{statistics.median(percent[(world, m)]):.0f} %' for m in others) + ' |')
    print(f'| {world} (median CPU %) | ' + ' | '.join(f'{statistics.median(cpu_percent[(world, m)]):.0f} %' for m in others) + ' |')
EOF
