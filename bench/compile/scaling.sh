#!/usr/bin/env bash
# Thread scaling of a cold `prism compile` of the large set (make_large_set.py),
# in one run: -j 1, 2, 4, ... up to the core count, each with no cache, the
# median of 3 rounds over all counts; optionally the by-hand baseline with `xargs -P N` at the
# largest N (baseline.sh; needs glslangValidator, spirv-opt, spirv-val,
# spirv-cross and jq). Needs only bash, python3 and prism otherwise, so it runs
# on a machine where nothing can be installed.
#
# usage: bench/compile/scaling.sh [--work DIR] [--shaders N] [--max-jobs N] [--baseline]
# Environment: PRISM (default: the repository's build/bin/prism), PRISM_SHADERLIB.
# Prints a Markdown table: wall time, speed-up over -j1 and efficiency per thread count.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PRISM="${PRISM:-$repo/build/bin/prism}"
export PRISM_SHADERLIB="${PRISM_SHADERLIB:-$repo/shaderlib}"
work=/tmp/prism-scaling-bench
shaders=8
max_jobs=$(nproc)
baseline=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --work) work="$2"; shift 2 ;;
    --shaders) shaders="$2"; shift 2 ;;
    --max-jobs) max_jobs="$2"; shift 2 ;;
    --baseline) baseline=1; shift ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "scaling.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
rm -rf "$work"
mkdir -p "$work"
python3 "$here/make_large_set.py" "$work/set" --shaders "$shaders" 2>/dev/null
large=("$work"/set/*.shader)

seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", (b - a) / 1e6 }'; }
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

counts=()
for ((j = 1; j < max_jobs; j *= 2)); do counts+=("$j"); done
counts+=("$max_jobs")
# Rounds over every thread count rather than three runs of one count after
# another: a lent machine's speed drifts (a -j 1 run once varied by 20% within
# one session), and interleaving spreads the drift over all counts alike.
declare -A wall runs
for r in 1 2 3; do
  for j in "${counts[@]}"; do
    rm -rf "$work/out"
    t0=${EPOCHREALTIME/./}
    "$PRISM" compile -q --no-cache -j "$j" -o "$work/out" "${large[@]}"
    t1=${EPOCHREALTIME/./}
    runs[$j]+="$(seconds "$t0" "$t1") "
  done
done
for j in "${counts[@]}"; do
  # shellcheck disable=SC2086
  wall[$j]=$(median ${runs[$j]})
  echo "[scaling] -j $j: ${runs[$j]}" >&2
done
base_par=""
if [[ $baseline == 1 ]]; then
  t0=${EPOCHREALTIME/./}
  PRISM="$PRISM" "$here/baseline.sh" -P "$max_jobs" "$work/set" "$work/baseline" 2>"$work/baseline.log"
  t1=${EPOCHREALTIME/./}
  base_par=$(seconds "$t0" "$t1")
fi

variants=$("$PRISM" compile --no-cache --json -j "$max_jobs" -o "$work/out" "${large[@]}" |
  python3 -c 'import json,sys; print(sum(s["variants"] for s in json.load(sys.stdin)["shaders"]))')
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
echo "Thread scaling, cold (\`--no-cache\`), the large set: ${#large[@]} shaders, $variants variants."
echo "Machine: $(nproc) cores ($cpu), $(date -u +%Y-%m-%d). Median of 3 rounds over all thread counts."
echo
echo "| threads | wall | speed-up over -j1 | efficiency |"
echo "|---:|---:|---:|---:|"
for j in "${counts[@]}"; do
  awk -v j="$j" -v w="${wall[$j]}" -v one="${wall[1]}" \
    'BEGIN { printf "| %d | %.2f s | %.1fx | %.0f%% |\n", j, w, one / w, 100 * one / w / j }'
done
# Each round's own -j 1 against its own -j N: on a machine whose speed drifts
# between rounds, these ratios say more than the medians' ratio does.
read -ra ones <<<"${runs[1]}"
read -ra tops <<<"${runs[$max_jobs]}"
round_efficiency=()
for r in 0 1 2; do
  round_efficiency+=("$(awk -v a="${ones[$r]}" -v b="${tops[$r]}" -v n="$max_jobs" 'BEGIN { printf "%.0f%%", 100 * a / b / n }')")
done
echo
echo "Efficiency at $max_jobs threads within each round (its -j 1 over $max_jobs times its -j $max_jobs): ${round_efficiency[*]}."
if [[ -n $base_par ]]; then
  echo
  awk -v n="$max_jobs" -v b="$base_par" -v w="${wall[$max_jobs]}" \
    'BEGIN { printf "By-hand baseline with `xargs -P %d`: %.2f s; prism -j %d is %.1fx faster.\n", n, b, n, b / w }'
fi
