#!/usr/bin/env bash
# Render benchmark: bumpview's headless renderer (OSMesa) beside Castle's
# view3dscene (under Xvfb), on corpus worlds and the generated worlds, in the
# same run. Prints a Markdown table (and the machine) to stdout; raw JSON and
# screenshots go to $build/bench-results/render/.
#
#   bench/run_render.sh
#
# Environment:
#   BUMPVIEW_BENCH_BUILD_DIR   build directory (default: build-bench)
#   BUMPVIEW_BENCH_FRAMES      frames bumpview draws per world (default 30; the median is reported)
#   BUMPVIEW_BENCH_METHOD      bumpview technique measured beside none and steep-shadow (default normal)
#   BUMPVIEW_BENCH_TIMEOUT     seconds before one run is killed (default 300)
#   BUMPVIEW_BENCH_ROUNDS      rounds per world (default 3): each round runs every bumpview method, then
#                              view3dscene with 1 and with 1 + BUMPVIEW_BENCH_CASTLE_FRAMES screenshots;
#                              every figure is the median over the rounds
#   BUMPVIEW_BENCH_CASTLE_FRAMES  extra view3dscene screenshots its frame time is taken over (default 60)
#   BUMPVIEW_BENCH_SCENES      extended regular expression: only worlds whose name matches (default: all)
# view3dscene is optional (BUMPVIEW_SETUP_EXTRA="libcoin-dev view3dscene xvfb xauth" scripts/setup.sh).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUMPVIEW_BENCH_BUILD_DIR:-$root/build-bench}
frames=${BUMPVIEW_BENCH_FRAMES:-30}
method=${BUMPVIEW_BENCH_METHOD:-normal}
timeout=${BUMPVIEW_BENCH_TIMEOUT:-300}
rounds=${BUMPVIEW_BENCH_ROUNDS:-3}
castleExtra=${BUMPVIEW_BENCH_CASTLE_FRAMES:-60}
only=${BUMPVIEW_BENCH_SCENES:-}
corpus=${BUMPVIEW_CORPUS_DIR:-$root/../shared/corpus}

log() { echo "run_render: $*" >&2; }

mkdir -p "$build"
log "configuring $build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUMPVIEW_BUILD_TESTS=OFF \
  -DBUMPVIEW_BUILD_BENCHMARKS=ON >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  exit 1
}
log "building bumpview bench_world_generator bench_measure_process"
cmake --build "$build" --target bumpview bench_world_generator bench_measure_process -j2 >&2
bin=$build/bench
measure=$bin/bench_measure_process
bumpview=$build/apps/bumpview

worlds=$build/bench-worlds
mkdir -p "$worlds"
"$bin/bench_world_generator" mesh 1001 "$worlds/mesh_1001.wrl"
"$bin/bench_world_generator" nodes 10000 "$worlds/nodes_10k.wrl"

# name|path: corpus worlds with bump mapping (normal maps, parallax, MultiTexture), then the generated ones.
scenes=(
  "p04 primitives|$corpus/cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_on_primitives.wrl"
  "p09 leaf|$corpus/cge-demo-models/bump_mapping/bump_mapping_leaf_test.wrl"
  "p12 triangle sets|$corpus/cge-demo-models/x3d/triangle_quad_sets_bump_mapping.x3dv"
  "p13 cloth (gz)|$corpus/cge-demo-models/bump_mapping/cloth/cloth_anim.x3dv.gz"
  "p26 lights|$corpus/cge-demo-models/lights_materials/lights.x3dv"
  "mesh_1001|$worlds/mesh_1001.wrl"
  "nodes_10k|$worlds/nodes_10k.wrl"
)

results=$build/bench-results/render
mkdir -p "$results"
loadBefore=$(cut -d' ' -f1-3 /proc/loadavg)
field() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p"; }
json() { /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2], {}, {"d": d}))' "$@"; }

# The median of the numbers given as arguments ("-" when none; "-" entries, failed runs, are skipped).
median() {
  printf '%s\n' "$@" | grep -v '^-$' | sort -g | awk '{v[NR] = $1} END {
    if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
# All values, comma-separated, for the note column.
list() { local IFS=,; echo "$*"; }

# One bumpview run; sets bvProcess, bvCpu, bvPeak, firstFrame, medianFrame, medianFrameCpu ("-" when it failed).
runBumpview() {
  local path=$1 slug=$2 m=$3 round=$4
  local out=$results/$slug.$m.$round
  bvProcess=- bvCpu=- bvPeak=- firstFrame=- medianFrame=- medianFrameCpu=-
  if "$measure" --stdout "$out.json" --timeout "$timeout" -- \
    "$bumpview" render "$path" -o "$results/$slug.$m.bumpview.png" --size 800x600 --method "$m" \
    --frames "$frames" --stats 2>"$out.err"; then
    local line
    line=$(tail -n 1 "$out.err")
    bvProcess=$(field seconds <<<"$line")
    bvCpu=$(field cpu_seconds <<<"$line")
    bvPeak=$(field peak_kib <<<"$line")
    firstFrame=$(json "$out.json" \
      'round((d["times_ms"]["parse"] + d["times_ms"]["scene"] + d["times_ms"]["prepare_total"] + d["times_ms"]["first_frame"]) / 1000, 3)')
    medianFrame=$(json "$out.json" 'round(d["times_ms"]["median_frame"], 2)')
    medianFrameCpu=$(json "$out.json" 'round(d["times_ms"]["median_frame_cpu"], 2)')
  fi
}

# One view3dscene run through Xvfb saving $3 screenshots (BMP, cheap to write); prints its wall and CPU seconds
# (user + system of the whole process tree, Xvfb included), or "- -".
runCastle() {
  local path=$1 slug=$2 count=$3 round=$4
  local shots=$results/$slug.view3dscene
  rm -rf "$shots" && mkdir -p "$shots"
  if "$measure" --stdout /dev/null --timeout "$timeout" -- xvfb-run -a view3dscene "$path" --geometry 800x600 \
    --screenshot-range 0 0.04 "$count" "$shots/shot_@counter(4).bmp" 2>"$results/$slug.view3dscene.$count.$round.err"; then
    local line
    line=$(tail -n 1 "$results/$slug.view3dscene.$count.$round.err")
    echo "$(field seconds <<<"$line") $(field cpu_seconds <<<"$line")"
  else
    echo "- -"
  fi
}

haveCastle=false
if command -v view3dscene >/dev/null && command -v xvfb-run >/dev/null; then haveCastle=true; fi
rows=()
castleMany=$((castleExtra + 1))
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  path=${entry#*|}
  slug=$(tr -c 'A-Za-z0-9\n' '_' <<<"$name")
  if [[ -n $only ]] && ! grep -Eq -- "$only" <<<"$name"; then continue; fi
  if [[ ! -f $path ]]; then
    rows+=("| $name | - | - | - | - | - | - | - | missing: $path |")
    continue
  fi

  # Rounds interleave the tools, so a change in the machine's load hits both alike.
  declare -A first=() frame=() frameCpu=() process=() cpu=() peak=()
  castleOne=() castleManyTimes=() castleFrame=() castleFrameCpu=()
  for ((round = 1; round <= rounds; round++)); do
    # bumpview: one process per method with --stats; the whole process wall time is load-to-last-frame.
    for m in none $method steep-shadow; do
      log "bumpview $name ($m), round $round"
      runBumpview "$path" "$slug" "$m" "$round"
      first[$m]+="$firstFrame " frame[$m]+="$medianFrame " frameCpu[$m]+="$medianFrameCpu " process[$m]+="$bvProcess "
      cpu[$m]+="$bvCpu "
      peak[$m]+="$bvPeak "
    done
    if $haveCastle; then
      log "view3dscene $name, round $round"
      read -r one oneCpu <<<"$(runCastle "$path" "$slug" 1 "$round")"
      read -r many manyCpu <<<"$(runCastle "$path" "$slug" "$castleMany" "$round")"
      castleOne+=("$one") castleManyTimes+=("$many")
      if [[ $one != - && $many != - ]]; then
        castleFrame+=("$(awk -v a="$one" -v b="$many" -v n="$castleExtra" 'BEGIN {printf "%.2f", (b - a) * 1000 / n}')")
        castleFrameCpu+=("$(awk -v a="$oneCpu" -v b="$manyCpu" -v n="$castleExtra" 'BEGIN {printf "%.2f", (b - a) * 1000 / n}')")
      fi
    fi
  done
  for m in none $method steep-shadow; do
    # shellcheck disable=SC2086  # the per-round values are space-separated on purpose
    peakMB=$(median ${peak[$m]})
    [[ $peakMB != - ]] && peakMB=$(awk -v k="$peakMB" 'BEGIN {printf "%.0f", k * 1024 / 1e6}')
    # shellcheck disable=SC2086
    rows+=("| $name | bumpview | $(median ${first[$m]}) | $(median ${frame[$m]}) | $(median ${frameCpu[$m]}) | $(median ${process[$m]}) | $(median ${cpu[$m]}) | $peakMB | $m, $frames frames; load to first frame per round: $(list ${first[$m]}) |")
  done
  unset first frame frameCpu process cpu peak

  if $haveCastle; then
    rows+=("| $name | view3dscene | - | $(median "${castleFrame[@]}") | $(median "${castleFrameCpu[@]}") | $(median "${castleOne[@]}") | - | - | frame per round: $(list "${castleFrame[@]}"), CPU $(list "${castleFrameCpu[@]}"); process s (1 shot) per round: $(list "${castleOne[@]}"); ($castleMany shots): $(list "${castleManyTimes[@]}") |")
  else
    rows+=("| $name | view3dscene | - | - | - | - | - | - | not available: view3dscene or xvfb-run not installed |")
  fi
done

# Xvfb's own start-up, so view3dscene's numbers can be read net of it.
xvfbBaseline=-
if command -v xvfb-run >/dev/null; then
  "$measure" -- xvfb-run -a true 2>"$results/xvfb_baseline.err" || true
  xvfbBaseline=$(tail -n 1 "$results/xvfb_baseline.err" | field seconds)
fi

# What writing one 800x600 24-bit BMP costs on this machine, to read view3dscene's frame time net of it.
bmpMs=$(/usr/bin/python3 - "$results/bmp_probe.bmp" <<'PY'
import struct, sys, time
width, height = 800, 600
row = bytes(range(256)) * (width * 3 // 256) + bytes(width * 3 % 256)
header = b"BM" + struct.pack("<IHHI", 54 + len(row) * height, 0, 0, 54)
info = struct.pack("<IiiHHIIiiII", 40, width, height, 1, 24, 0, len(row) * height, 2835, 2835, 0, 0)
data = header + info + row * height
times = []
for _ in range(20):
    start = time.perf_counter()
    with open(sys.argv[1], "wb") as out:
        out.write(data)
    times.append(time.perf_counter() - start)
print(f"{sorted(times)[len(times) // 2] * 1000:.2f}")
PY
)
cpu=$(sed -n 's/^model name\s*:\s*//p' /proc/cpuinfo | head -n 1)
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo "unknown (not a git checkout)")
if [[ -n $(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null) ]]; then commit+=" + uncommitted changes"; fi
gl=$(json "$(ls "$results"/*.json | head -n 1)" 'd["gl_renderer"]' 2>/dev/null || echo unknown)
echo "Machine: $(nproc) cores, $cpu; GL: $gl; build type RelWithDebInfo."
echo "Run: $(date -u +%Y-%m-%dT%H:%MZ), commit $commit; load average before $loadBefore, after $(cut -d' ' -f1-3 /proc/loadavg)."
echo
echo "| world | tool | load to first frame s | median frame ms | median frame CPU ms | process s | process CPU s | peak MB | note |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
echo
echo "800x600; every figure is the median of $rounds interleaved rounds. bumpview: load to first frame = parse +"
echo "scene + prepare (geometry, upload, programs) + first frame, from \`bumpview render --stats\`; median frame over"
echo "$frames frames (glFinish after each); frame CPU: the process's CPU time over the same span (all threads). process s: whole process, wall, for bumpview including PNG writing; process"
echo "CPU s: its user + system time. view3dscene: \`xvfb-run -a view3dscene WORLD --geometry 800x600"
echo "--screenshot-range 0 0.04 N OUT_@counter(4).bmp\` with N = 1 (process s) and N = $castleMany (frame ms = difference /"
echo "$castleExtra, including reading back and writing each BMP; frame CPU likewise from the process tree's CPU times); \`xvfb-run -a true\` alone takes $xvfbBaseline s here;"
echo "writing one 800x600 BMP takes $bmpMs ms here (Python, same size). peak MB: peak RSS (ru_maxrss)."
