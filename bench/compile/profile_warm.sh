#!/usr/bin/env bash
# Where the time of a warm `prism compile` goes, on the large set:
#   - `prism variants` on every file (parse + expand: the floor of any rebuild)
#   - the no-op rebuild (stamp current), the warm-cache rebuild into a new folder
#     (stamp missed: from the build record) and the same without the build records
#     (every program a cache hit), -j1 so the profile adds up
#   - with perf (if it works here): inclusive share of the pipeline's steps
#
# usage: bench/compile/profile_warm.sh [--work DIR] [--shaders N]
# Environment: PRISM (default: the repository's build/bin/prism).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PRISM="${PRISM:-$repo/build/bin/prism}"
work=/tmp/prism-compile-profile
shaders=8
while [[ $# -gt 0 ]]; do
  case "$1" in
    --work) work="$2"; shift 2 ;;
    --shaders) shaders="$2"; shift 2 ;;
    *) echo "usage: profile_warm.sh [--work DIR] [--shaders N]" >&2; exit 2 ;;
  esac
done
rm -rf "$work"
mkdir -p "$work/bin"
work="$(cd "$work" && pwd)"
cp "$PRISM" "$work/bin/prism"
P="$work/bin/prism"
export PRISM_SHADERLIB="${PRISM_SHADERLIB:-$repo/shaderlib}"
python3 "$here/make_large_set.py" "$work/set" --shaders "$shaders" 2>/dev/null
files=("$work/set"/*.shader)

t() {  # LABEL COMMAND... : wall seconds of one run, output discarded
  local label="$1" t0 t1
  shift
  t0=${EPOCHREALTIME/./}
  "$@" >/dev/null 2>&1
  t1=${EPOCHREALTIME/./}
  awk -v a="$t0" -v b="$t1" -v l="$label" 'BEGIN { printf "%-64s %8.3f s\n", l, (b - a) / 1e6 }'
}

echo "== timings (${#files[@]} shaders, $(nproc) cores)"
t "cold: prism compile -j2, empty cache" "$P" compile -j2 --cache "$work/cache" -o "$work/out" "${files[@]}"
t "prism variants (parse + expand + included pragmas)" "$P" variants "${files[@]}"
t "no-op: same cache and output (stamp current), -j2" "$P" compile -j2 --cache "$work/cache" -o "$work/out" "${files[@]}"
t "no-op, -j1" "$P" compile -j1 --cache "$work/cache" -o "$work/out" "${files[@]}"
t "warm cache, new output folder (from the build record), -j2" "$P" compile -j2 --cache "$work/cache" -o "$work/out-a" "${files[@]}"
t "warm cache, new output folder (from the build record), -j1" "$P" compile -j1 --cache "$work/cache" -o "$work/out-b" "${files[@]}"
t "the same, build records removed (every program a cache hit), -j2" \
  bash -c 'rm -rf "$1/cache/records" && "$2" compile -j2 --cache "$1/cache" -o "$1/out-d" "${@:3}"' _ "$work" "$P" "${files[@]}"
t "warm cache, same files spelled relative (cd set; *.shader), -j2" \
  bash -c 'cd "$1/set" && "$2" compile -j2 --cache "$1/cache" -o "$1/out-c" --json *.shader >"$1/relative.json" 2>/dev/null' _ "$work" "$P"
jq -r '"  (relative spelling: \([.shaders[].compiled] | add) compiled, \([.shaders[].cacheHits] | add) cache hits: the cache key holds the path as spelled)"' "$work/relative.json"

if ! perf record -o /dev/null true >/dev/null 2>&1; then
  echo "perf does not work here; timings only"
  exit 0
fi
profile() {  # TITLE OUTDIR
  echo
  echo "== $1: inclusive share of samples (perf, -j1)"
  perf record -q --call-graph dwarf,16384 -F 2000 -o "$work/perf.data" \
    "$P" compile -j1 --cache "$work/cache" -o "$2" "${files[@]}" >/dev/null 2>&1
  perf report -i "$work/perf.data" --children --sort symbol --stdio -g none 2>/dev/null |
    awk '!/^#/ && NF { sub(/^ +/, ""); sub(/[ \t]+-[ \t]+-[ \t]*$/, ""); total = $1; self = $2; $1 = $2 = $3 = ""; sub(/^ +/, ""); print total "\t" self "\t" $0 }' |
    grep -E $'\t(prism::compileShader$|prism::preprocessStage|glslang::TShader::preprocess|prism::CompileCache::load|prism::CompileCache::store|prism::Sha256::block|prism::writeCompiledShader$|prism::buildShader$|prism::writeFileAtomically|prism::IncludeResolver::resolve|prism::shaderlab::parseShaderLab|prism::expandShaderVariants|prism::manifestJson|prism::.*fileSha|prism::compileStage|prism::optimizeSpirv|nlohmann.*parser.*parse\\(|prism::reflectionFromJson)' |
    cut -c1-120 | awk -F'\t' '{ printf "%8s  %s\n", $1, $3 }' | sort -t% -k1 -gr | uniq
}
profile "warm cache, stamp missed (from the build record)" "$work/out-e"
profile "no-op, stamp current" "$work/out"
