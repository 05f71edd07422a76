#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS seconds over its seeds (tests/fuzz/README.md).
#   tests/fuzz/run.sh BUILD/tests/fuzz/classic_fuzzer 600 [more libFuzzer flags]
# Seeds: tests/fuzz/seeds/<target>/, the hostile-input cases, tests/data and, when
# BUMPVIEW_CORPUS_DIR names it, the shared corpus, all copied into a temporary folder
# (corpus files are never written into the repository). New inputs go to
# BUMPVIEW_FUZZ_CORPUS when set (kept between runs), else to a temporary folder.
# Crash reproducers are written into the current folder (libFuzzer's default).
# SECONDS is wall time; "600cpu" instead stops the run after 600 seconds of CPU time
# (on a loaded machine wall time says little), sending SIGINT as Ctrl-C would.
set -euo pipefail
fuzzer=$1
seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
name=$(basename "$fuzzer")
corpus_dir=${BUMPVIEW_CORPUS_DIR:-}
# OpenImageIO's own leak (tests/lsan.supp) would otherwise end image_fuzzer on a corrupt PNG.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$repo/tests/lsan.supp}

work=$(mktemp -d "${TMPDIR:-/tmp}/bumpview-fuzz-$name.XXXXXX")
trap 'rm -rf "$work"' EXIT
seeds=$work/seeds
mkdir -p "$seeds"
[[ -d $here/seeds/$name ]] && cp "$here/seeds/$name"/* "$seeds"/

# Copies files matching the find(1) name patterns from the folders that exist, below a size.
copy_matching() {
  local max_bytes=$1
  shift
  local folders=("$repo/tests/data" "$repo/tests/hostile/data")
  [[ -n $corpus_dir && -d $corpus_dir ]] && folders+=("$corpus_dir")
  local i=0
  while IFS= read -r -d '' f; do
    cp "$f" "$seeds/seed$((i++))_$(basename "$f")"
  done < <(find "${folders[@]}" -type f -size -"$max_bytes"c \( "$@" \) -print0 2>/dev/null)
}
dict=()
case $name in
  classic_fuzzer)
    copy_matching 262144 -name '*.wrl' -o -name '*.x3dv'
    dict=(-dict="$here/x3d.dict") ;;
  xml_fuzzer)
    copy_matching 262144 -name '*.x3d'
    dict=(-dict="$here/x3d.dict") ;;
  gzip_fuzzer)
    copy_matching 262144 -name '*.gz' -o -name '*.x3dz' -o -name '*.wrz'
    # Compress a few plain worlds too, so the inflated text is a real world.
    for f in "$here"/seeds/classic_fuzzer/* "$here"/seeds/xml_fuzzer/*; do
      [[ -f $f ]] && gzip -9 -c "$f" >"$seeds/gz_$(basename "$f").gz"
    done ;;
  image_fuzzer)
    # Full malloc stacks, so the OpenImageIO suppression matches through libstdc++ frames.
    export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0
    copy_matching 65536 -name '*.png' -o -name '*.jpg' -o -name '*.gif' ;;
  normalmap_fuzzer) ;;
  load_mesh_fuzzer)
    copy_matching 262144 -name '*.wrl' -o -name '*.x3dv' -o -name '*.x3d' -o -name '*.gz' -o -name '*.x3dz'
    cp "$here"/seeds/classic_fuzzer/* "$here"/seeds/xml_fuzzer/* "$seeds"/
    dict=(-dict="$here/x3d.dict") ;;
  *) echo "run.sh: unknown fuzz target '$name'" >&2; exit 2 ;;
esac

grown=${BUMPVIEW_FUZZ_CORPUS:-$work/grown}
mkdir -p "$grown"
echo "run.sh: $name for $seconds seconds, $(ls "$seeds" | wc -l) seeds, new inputs in $grown"
flags=("$grown" "$seeds" "${dict[@]}" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1)
if [[ $seconds != *cpu ]]; then
  "$fuzzer" "${flags[@]}" -max_total_time="$seconds" "$@"
  exit
fi
cpu_limit=${seconds%cpu}
"$fuzzer" "${flags[@]}" "$@" &
pid=$!
ticks=$(getconf CLK_TCK)
while kill -0 "$pid" 2>/dev/null; do
  sleep 5
  read -r -a stat 2>/dev/null <"/proc/$pid/stat" || break
  # Fields 14 and 15 of /proc/PID/stat: user and system time in clock ticks.
  if (((stat[13] + stat[14]) / ticks >= cpu_limit)); then
    kill -INT "$pid"
    break
  fi
done
status=0
wait "$pid" || status=$?
# libFuzzer exits with 72 when interrupted: here that is the planned end of the run.
((status == 72)) && status=0
exit "$status"
