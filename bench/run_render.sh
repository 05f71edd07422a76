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
# view3dscene is optional (BUMPVIEW_SETUP_EXTRA="libcoin-dev view3dscene xvfb xauth" scripts/setup.sh).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUMPVIEW_BENCH_BUILD_DIR:-$root/build-bench}
frames=${BUMPVIEW_BENCH_FRAMES:-30}
method=${BUMPVIEW_BENCH_METHOD:-normal}
timeout=${BUMPVIEW_BENCH_TIMEOUT:-300}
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

rows=()
castleFrames=$((frames + 1))
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  path=${entry#*|}
  slug=$(tr -c 'A-Za-z0-9\n' '_' <<<"$name")
  if [[ ! -f $path ]]; then
    rows+=("| $name | - | - | - | - | - | - | missing: $path |")
    continue
  fi

  # bumpview: one process per method with --stats; the whole process wall time is load-to-last-frame.
  for m in none $method steep-shadow; do
    log "bumpview $name ($m)"
    bvNote="$m, $frames frames"
    if "$measure" --stdout "$results/$slug.$m.json" --timeout "$timeout" -- \
      "$bumpview" render "$path" -o "$results/$slug.$m.bumpview.png" --size 800x600 --method "$m" \
      --frames "$frames" --stats 2>"$results/$slug.$m.bumpview.err"; then
      line=$(tail -n 1 "$results/$slug.$m.bumpview.err")
      bvProcess=$(field seconds <<<"$line")
      bvPeak=$(field peak_kib <<<"$line")
      firstFrame=$(json "$results/$slug.$m.json" \
        'round((d["times_ms"]["parse"] + d["times_ms"]["scene"] + d["times_ms"]["prepare_total"] + d["times_ms"]["first_frame"]) / 1000, 3)')
      medianFrame=$(json "$results/$slug.$m.json" 'round(d["times_ms"]["median_frame"], 2)')
    else
      bvProcess=- bvPeak=0 firstFrame=- medianFrame=-
      bvNote="$m failed (see $results/$slug.$m.bumpview.err)"
    fi
    rows+=("| $name | bumpview | $firstFrame | $medianFrame | $bvProcess | $(awk -v k="$bvPeak" 'BEGIN {printf "%.0f", k * 1024 / 1e6}') | $bvNote |")
  done

  # view3dscene, through Xvfb, with its default rendering options: one run that saves 1 frame, one that
  # saves 1 + $frames (BMP, cheap to write). Only whole-process times are visible from outside, so the
  # frame time is the difference over $frames; it includes reading back and writing each BMP, which
  # bumpview's median frame does not.
  v3Process=- v3Peak=0 v3Frame=- v3Note="not available: view3dscene or xvfb-run not installed"
  if command -v view3dscene >/dev/null && command -v xvfb-run >/dev/null; then
    log "view3dscene $name"
    shots=$results/$slug.view3dscene
    rm -rf "$shots" && mkdir -p "$shots"
    if "$measure" --stdout /dev/null --timeout "$timeout" -- xvfb-run -a view3dscene "$path" --geometry 800x600 \
      --screenshot-range 0 0.04 1 "$shots/one_@counter(4).bmp" 2>"$results/$slug.view3dscene.err" &&
      "$measure" --stdout /dev/null --timeout "$timeout" -- xvfb-run -a view3dscene "$path" --geometry 800x600 \
        --screenshot-range 0 0.04 "$castleFrames" "$shots/many_@counter(4).bmp" 2>"$results/$slug.view3dscene_many.err"; then
      line=$(tail -n 1 "$results/$slug.view3dscene.err")
      v3Process=$(field seconds <<<"$line")
      v3Peak=$(field peak_kib <<<"$line")
      many=$(tail -n 1 "$results/$slug.view3dscene_many.err" | field seconds)
      v3Frame=$(awk -v a="$v3Process" -v b="$many" -v n="$frames" 'BEGIN {printf "%.2f", (b - a) * 1000 / n}')
      v3Note="default options; process s includes Xvfb start; frame = (t($castleFrames frames) - t(1)) / $frames, with BMP writing"
    else
      v3Note="failed or timed out (see $results/$slug.view3dscene*.err)"
    fi
  fi
  rows+=("| $name | view3dscene | - | $v3Frame | $v3Process | $(awk -v k="$v3Peak" 'BEGIN {printf "%.0f", k * 1024 / 1e6}') | $v3Note |")
done

# Xvfb's own start-up, so view3dscene's numbers can be read net of it.
xvfbBaseline=-
if command -v xvfb-run >/dev/null; then
  "$measure" -- xvfb-run -a true 2>"$results/xvfb_baseline.err" || true
  xvfbBaseline=$(tail -n 1 "$results/xvfb_baseline.err" | field seconds)
fi

cpu=$(sed -n 's/^model name\s*:\s*//p' /proc/cpuinfo | head -n 1)
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo "unknown (not a git checkout)")
if [[ -n $(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null) ]]; then commit+=" + uncommitted changes"; fi
gl=$(json "$(ls "$results"/*.json | head -n 1)" 'd["gl_renderer"]' 2>/dev/null || echo unknown)
echo "Machine: $(nproc) cores, $cpu; GL: $gl; build type RelWithDebInfo."
echo "Run: $(date -u +%Y-%m-%dT%H:%MZ), commit $commit; load average before $loadBefore, after $(cut -d' ' -f1-3 /proc/loadavg)."
echo
echo "| world | tool | load to first frame s | median frame ms | process s | peak MB | note |"
echo "|---|---|---:|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
echo
echo "800x600. bumpview: load to first frame = parse + scene + prepare (geometry, upload, programs) + first frame, from"
echo "\`bumpview render --stats\`; median frame over $frames frames (glFinish after each). process s: whole process, wall,"
echo "for bumpview including PNG writing; rows for none, $method and steep-shadow. view3dscene: \`xvfb-run -a view3dscene"
echo "WORLD --geometry 800x600 --screenshot-range 0 0.04 N OUT_@counter(4).bmp\` with N = 1 (process s, peak) and"
echo "N = $castleFrames (frame ms = difference / $frames, including BMP writing); \`xvfb-run -a true\` alone takes $xvfbBaseline s"
echo "here. peak MB: peak RSS (ru_maxrss)."
