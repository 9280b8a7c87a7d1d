#!/usr/bin/env bash
# The compile benchmark, in one run (so every ratio comes from one run on one
# machine state):
#
#   (a) the by-hand baseline (baseline.sh) on the large set: sequential, and with xargs -P JOBS
#   (b) prism compile cold: --cache to a fresh empty folder, -j JOBS      (3 runs, median)
#   (c) warm no-op rebuild: same cache, same output                         (3 runs, median)
#   (c2) warm cache, new output folder: no stamp, the outputs from the build record (3 runs, median)
#   (c3) the same with the build records removed: every program a cache hit (3 runs, median)
#   (d) LargeSetCommon.cginc touched / given a comment (same lines, one more line) / a line of code:
#       the rebuild's --json stats (compiled vs cacheHits per shader)
#   (e) ideal = compileSeconds / JOBS against the cold wall time
#   (f) peak RSS of the cold run (/usr/bin/time -v)
#   (g) cold and warm for examples/tutorial/My First Lighting Shader.shader
#   (h) the remote cache, if nginx is installed (scripts/install-deps.sh): nginx with WebDAV
#       on a loopback port; a first machine's cold build that uploads, then a second
#       machine (a fresh local cache and output) that downloads every program
#
# usage: bench/compile/run.sh [--work DIR] [--jobs N] [--shaders N] [--no-parallel-baseline] [--wait-quiet S]
#   --work DIR   scratch folder (default /tmp/prism-compile-bench; emptied first)
#   --jobs N     prism -j and baseline -P (default 2: the benchmark machine's cores)
#   --shaders N  shaders in the large set (default 8 = 1088 variants; 2 of them standalone)
#   --wait-quiet S  first wait up to S seconds (default 600) for the 1-minute load average
#                to drop below 0.5; the load is sampled during the run and reported
# Environment: PRISM (default: the repository's build/bin/prism). It is copied into WORK
# first, so a rebuild of it during the run cannot mix two binaries into one table.
# Prints a Markdown table; it and the raw numbers are also written to WORK/results.md
# and WORK/raw/.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PRISM="${PRISM:-$repo/build/bin/prism}"
work=/tmp/prism-compile-bench
jobs=2
shaders=8
parallel_baseline=1
repeats=3
wait_quiet=600
while [[ $# -gt 0 ]]; do
  case "$1" in
    --work) work="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --shaders) shaders="$2"; shift 2 ;;
    --no-parallel-baseline) parallel_baseline=0; shift ;;
    --wait-quiet) wait_quiet="$2"; shift 2 ;;
    -h|--help) sed -n '2,28p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
for tool in "$PRISM" glslangValidator spirv-opt spirv-val spirv-cross jq python3 /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "run.sh: '$tool' not found" >&2; exit 2; }
done
command_line="bench/compile/run.sh"
[[ $work == /tmp/prism-compile-bench ]] || command_line+=" --work $work"
[[ $jobs == 2 ]] || command_line+=" --jobs $jobs"
[[ $shaders == 8 ]] || command_line+=" --shaders $shaders"
[[ $parallel_baseline == 1 ]] || command_line+=" --no-parallel-baseline"

rm -rf "$work"
mkdir -p "$work/raw" "$work/bin"
work="$(cd "$work" && pwd)"
raw="$work/raw"
prism_source="$PRISM"
cp "$PRISM" "$work/bin/prism"
PRISM="$work/bin/prism"
export PRISM
export PRISM_SHADERLIB="${PRISM_SHADERLIB:-$repo/shaderlib}"  # the copy finds the same library as baseline.sh
prism_sha=$(sha256sum "$PRISM" | cut -c1-12)
set_dir="$work/set"
log() { echo "[$(date +%T)] $*" >&2; }

# Timestamps in microseconds from bash itself (no fork: a process start costs ~5 ms here).
# usage: t0=${EPOCHREALTIME/./}; ...; t1=${EPOCHREALTIME/./}; seconds "$t0" "$t1"
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", (b - a) / 1e6 }'; }
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f%%", 100 * a / b }'; }

# CPU seconds the whole machine spent busy (user, nice, system, irq, softirq, steal), for
# telling how much of a measurement's time went to other processes.
tck=$(getconf CLK_TCK)
busy() { awk -v t="$tck" '/^cpu / { printf "%.2f", ($2 + $3 + $4 + $7 + $8 + $9) / t }' /proc/stat; }
others() { awk -v a="$1" -v b="$(busy)" -v own="$2" 'BEGIN { o = b - a - own; printf "%.1f", o < 0 ? 0 : o }'; }

# prism_run NAME CACHE OUT FILE... : one timed `prism compile --json`; sets WALL, RSS_KB,
# CPU_PCT, CPU_S (its user+sys) and OTHER_S (CPU seconds other processes used meanwhile).
prism_run() {
  local name="$1" cache="$2" out="$3"
  shift 3
  local t0 b0
  b0=$(busy)
  t0=${EPOCHREALTIME/./}
  if ! /usr/bin/time -v -o "$raw/$name.time" "$PRISM" compile -j "$jobs" --cache "$cache" --json -o "$out" "$@" \
      >"$raw/$name.json" 2>"$raw/$name.stderr"; then
    echo "run.sh: prism compile failed ($name):" >&2
    grep -v ': note: ' "$raw/$name.stderr" | head -n 20 >&2
    exit 1
  fi
  t1=${EPOCHREALTIME/./}
  WALL=$(seconds "$t0" "$t1")
  RSS_KB=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$raw/$name.time")
  CPU_PCT=$(awk -F': ' '/Percent of CPU this job got/ { print $2 }' "$raw/$name.time")
  CPU_S=$(awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' "$raw/$name.time")
  OTHER_S=$(others "$b0" "$CPU_S")
  echo "$name wall $WALL cpu $CPU_S ($CPU_PCT) others $OTHER_S" >>"$raw/runs.log"
  # the list of shaders, one entry per file
  jq '.shaders' "$raw/$name.json" >"$raw/$name.stats.json"
}
stat_sum() { jq "[.[].$1] | add" "$raw/$2.stats.json"; }

# ---------------------------------------------------------------------------
load1() { cut -d' ' -f1 /proc/loadavg; }
waited=0
while awk -v l="$(load1)" 'BEGIN { exit !(l >= 0.5) }' && [[ $waited -lt $wait_quiet ]]; do
  [[ $waited == 0 ]] && log "load average $(load1): waiting up to ${wait_quiet}s for a quiet machine"
  sleep 10
  waited=$((waited + 10))
done
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
# sample the load during the run: other work on the machine skews every number
( while sleep 5; do echo "$(date +%T) $(cut -d' ' -f1 /proc/loadavg)"; done ) >"$raw/load.log" &
sampler=$!
trap 'kill "$sampler" 2>/dev/null || true' EXIT
log "generating the large set ($shaders shaders) in $set_dir"
python3 "$here/make_large_set.py" "$set_dir" --shaders "$shaders" 2>"$raw/generate.log"
large=("$set_dir"/*.shader)
tutorial="$repo/examples/tutorial/My First Lighting Shader.shader"
tutorial_dir="$work/tutorial"
mkdir -p "$tutorial_dir"
cp "$tutorial" "$repo/examples/tutorial/My Lighting.cginc" "$tutorial_dir/"
tutorial_copy="$tutorial_dir/My First Lighting Shader.shader"

# ---------------------------------------------------------------------------
# (b) cold, (f) RSS, (e) compileSeconds; then (c) warm on the last cold run's cache and output.
cold_walls=() cold_rss=() cold_cs=() cold_cpu=() cold_cpus=() cold_other=()
for r in $(seq 1 "$repeats"); do
  log "prism cold run $r/$repeats"
  prism_run "large-cold-$r" "$work/cache-$r" "$work/out-$r" "${large[@]}"
  cold_walls+=("$WALL") cold_rss+=("$RSS_KB") cold_cs+=("$(stat_sum compileSeconds "large-cold-$r")") cold_cpu+=("$CPU_PCT") cold_cpus+=("$CPU_S") cold_other+=("$OTHER_S")
  [[ "$(stat_sum cacheHits "large-cold-$r")" == 0 ]] || { echo "run.sh: cold run had cache hits" >&2; exit 1; }
done
warm_walls=() warm_rss=() warm_cpus=() warm_other=()
for r in $(seq 1 "$repeats"); do
  log "prism warm no-op run $r/$repeats"
  prism_run "large-warm-$r" "$work/cache-$repeats" "$work/out-$repeats" "${large[@]}"
  warm_walls+=("$WALL") warm_rss+=("$RSS_KB") warm_cpus+=("$CPU_S") warm_other+=("$OTHER_S")
  [[ "$(stat_sum compiled "large-warm-$r")" == 0 ]] || { echo "run.sh: warm run compiled something" >&2; exit 1; }
done
wcache_walls=() wcache_cpus=() wcache_other=()
for r in $(seq 1 "$repeats"); do
  log "prism warm cache, new output folder, run $r/$repeats"
  prism_run "large-warmcache-$r" "$work/cache-$repeats" "$work/out-new-$r" "${large[@]}"
  wcache_walls+=("$WALL") wcache_cpus+=("$CPU_S") wcache_other+=("$OTHER_S")
  [[ "$(stat_sum compiled "large-warmcache-$r")" == 0 ]] || { echo "run.sh: warm-cache run compiled something" >&2; exit 1; }
  [[ "$(jq '[.[] | select(.fromRecord != true)] | length' "$raw/large-warmcache-$r.stats.json")" == 0 ]] ||
    { echo "run.sh: a warm-cache run did not write from the build record" >&2; exit 1; }
  [[ "$(stat_sum preprocessed "large-warmcache-$r")" == 0 ]] || { echo "run.sh: warm-cache run preprocessed something" >&2; exit 1; }
  diff -r "$work/out-$repeats" "$work/out-new-$r" >/dev/null || { echo "run.sh: the build record wrote other bytes" >&2; exit 1; }
done
nocord_walls=() nocord_cpus=() nocord_other=()
for r in $(seq 1 "$repeats"); do
  log "prism warm cache, new output folder, build records removed, run $r/$repeats"
  rm -rf "$work/cache-$repeats/records"
  prism_run "large-norecord-$r" "$work/cache-$repeats" "$work/out-norecord-$r" "${large[@]}"
  nocord_walls+=("$WALL") nocord_cpus+=("$CPU_S") nocord_other+=("$OTHER_S")
  [[ "$(stat_sum compiled "large-norecord-$r")" == 0 ]] || { echo "run.sh: a run without records compiled something" >&2; exit 1; }
done
variants=$(stat_sum variants large-cold-1)
stage_programs=$(stat_sum stagePrograms large-cold-1)
unique_programs=$(stat_sum uniqueStagePrograms large-cold-1)
blobs=$(stat_sum blobs large-cold-1)

# ---------------------------------------------------------------------------
# (a) baseline, sequential and -P jobs
cpu_of() { awk '{ printf "%.1f", $1 + $2 }' "$1"; }  # user + sys of a process tree, from time -f "%U %S"
log "baseline, sequential (this is the slow part)"
b0=$(busy)
t0=${EPOCHREALTIME/./}
/usr/bin/time -f "%U %S" -o "$raw/baseline-seq.cpu" "$here/baseline.sh" "$set_dir" "$work/baseline-seq" 2>"$raw/baseline-seq.log"
t1=${EPOCHREALTIME/./}
base_seq=$(seconds "$t0" "$t1")
base_seq_cpu=$(cpu_of "$raw/baseline-seq.cpu")
base_seq_other=$(others "$b0" "$base_seq_cpu")
base_stages=$(wc -l <"$work/baseline-seq/jobs.tsv")
base_par=""
if [[ $parallel_baseline == 1 ]]; then
  log "baseline, xargs -P $jobs"
  b0=$(busy)
  t0=${EPOCHREALTIME/./}
  /usr/bin/time -f "%U %S" -o "$raw/baseline-par.cpu" "$here/baseline.sh" -P "$jobs" "$set_dir" "$work/baseline-par" 2>"$raw/baseline-par.log"
  t1=${EPOCHREALTIME/./}
  base_par=$(seconds "$t0" "$t1")
  base_par_cpu=$(cpu_of "$raw/baseline-par.cpu")
  base_par_other=$(others "$b0" "$base_par_cpu")
fi

# The baseline must compile exactly Prism's variant set.
jq -r '.source as $s | .passes[] | .index as $p | (.variants // [])[] | [$s, ($p | tostring), (.keywords | join(" "))] | join("\t")' \
  "$work/out-1"/*.manifest.json | sort >"$raw/prism-variants.tsv"
sort "$work/baseline-seq/variants.tsv" >"$raw/baseline-variants.tsv"
if ! cmp -s "$raw/prism-variants.tsv" "$raw/baseline-variants.tsv" || [[ "$base_stages" != "$stage_programs" ]]; then
  echo "run.sh: the baseline's variant set differs from Prism's:" >&2
  diff "$raw/prism-variants.tsv" "$raw/baseline-variants.tsv" | head >&2
  exit 1
fi

# ---------------------------------------------------------------------------
# (d) edits to LargeSetCommon.cginc, one after the other, on the warm cache.
common="$set_dir/LargeSetCommon.cginc"
edit_rows=()
edit_test() {  # NAME DESCRIPTION COMMAND...
  local name="$1" description="$2"
  shift 2
  "$@"
  log "rebuild after: $description"
  prism_run "large-$name" "$work/cache-$repeats" "$work/out-$repeats" "${large[@]}"
  local including=0 including_compiled=0 standalone_compiled=0 detail
  detail=$(jq -r '.[] | "\(.file | split("/") | last): \(.compiled) compiled, \(.cacheHits) cached"' \
    "$raw/large-$name.stats.json" | paste -sd ';' | sed 's/;/; /g')
  while IFS=$'\t' read -r file compiled; do
    if grep -q '#include "LargeSetCommon.cginc"' "$file"; then
      including=$((including + 1)) including_compiled=$((including_compiled + compiled))
    else
      standalone_compiled=$((standalone_compiled + compiled))
    fi
  done < <(jq -r '.[] | [.file, .compiled] | @tsv' "$raw/large-$name.stats.json")
  local uptodate
  uptodate=$(jq '[.[] | select(.upToDate == true)] | length' "$raw/large-$name.stats.json")
  edit_rows+=("| $description | $WALL s | $uptodate of ${#large[@]} | $(stat_sum compiled "large-$name") | $(stat_sum cacheHits "large-$name") | $including_compiled | $standalone_compiled |")
  echo "$description: $detail" >>"$raw/edits.txt"
}
append() { printf '%s\n' "$1" >>"$common"; }
edit_test touch "\`touch LargeSetCommon.cginc\`" touch "$common"
edit_test inline-comment "a comment at the end of its first line (line count unchanged)" sed -i '1s|$| // benchmark edit|' "$common"
edit_test comment "append a comment line to it" append "// benchmark edit: a comment"
edit_test code "append a line of code to it" append "static const float LargeSetBenchmarkEdit = 1.0;"
includers=$(grep -l '#include "LargeSetCommon.cginc"' "${large[@]}" | wc -l)
python3 "$here/make_large_set.py" "$set_dir" --shaders "$shaders" 2>/dev/null  # restore

# ---------------------------------------------------------------------------
# (h) the remote cache against nginx on loopback (docs/REMOTE_CACHE.md)
remote_first=""
nginx_bin=$(command -v nginx || echo /usr/sbin/nginx)
if [[ -x $nginx_bin ]]; then
  ngx="$work/nginx"
  mkdir -p "$ngx/root"
  port=$((20000 + RANDOM % 20000))
  cat >"$ngx/nginx.conf" <<NGINX
daemon off; master_process off; error_log $ngx/error.log; pid $ngx/nginx.pid;
events { worker_connections 256; }
http { access_log off; client_body_temp_path $ngx/body;
  server { listen 127.0.0.1:$port; root $ngx/root; client_max_body_size 0;
    location / { dav_methods PUT; create_full_put_path on; } } }
NGINX
  "$nginx_bin" -p "$ngx" -c "$ngx/nginx.conf" -e "$ngx/error.log" &
  nginx_pid=$!
  sleep 1
  log "remote cache: first machine (cold, uploads)"
  prism_run large-remote-first "$work/remote-cache-a" "$work/remote-out-a" --remote-cache "http://127.0.0.1:$port" "${large[@]}"
  remote_first=$WALL
  log "remote cache: second machine (fresh local cache)"
  prism_run large-remote-second "$work/remote-cache-b" "$work/remote-out-b" --remote-cache "http://127.0.0.1:$port" "${large[@]}"
  remote_second=$WALL
  kill "$nginx_pid" && wait "$nginx_pid" 2>/dev/null || true
  [[ "$(stat_sum compiled large-remote-second)" == 0 ]] || { echo "run.sh: the second machine compiled something" >&2; exit 1; }
  diff -r "$work/remote-out-a" "$work/remote-out-b" >/dev/null || { echo "run.sh: the second machine wrote other bytes" >&2; exit 1; }
  uploads=$(jq '.remoteCache.uploads' "$raw/large-remote-first.json")
  hits=$(jq '.remoteCache.hits' "$raw/large-remote-second.json")
fi

# ---------------------------------------------------------------------------
# (g) the tutorial shader
log "tutorial shader"
t0=${EPOCHREALTIME/./}
/usr/bin/time -f "%U %S" -o "$raw/baseline-tutorial.cpu" "$here/baseline.sh" "$tutorial_dir" "$work/baseline-tutorial" 2>"$raw/baseline-tutorial.log"
t1=${EPOCHREALTIME/./}
tut_base=$(seconds "$t0" "$t1")
tut_cold=() tut_warm=() tut_wcache=() tut_rss=()
for r in $(seq 1 "$repeats"); do
  prism_run "tutorial-cold-$r" "$work/tutorial-cache-$r" "$work/tutorial-out-$r" "$tutorial_copy"
  tut_cold+=("$WALL") tut_rss+=("$RSS_KB")
done
for r in $(seq 1 "$repeats"); do
  prism_run "tutorial-warm-$r" "$work/tutorial-cache-$repeats" "$work/tutorial-out-$repeats" "$tutorial_copy"
  tut_warm+=("$WALL")
done
for r in $(seq 1 "$repeats"); do
  prism_run "tutorial-warmcache-$r" "$work/tutorial-cache-$repeats" "$work/tutorial-out-new-$r" "$tutorial_copy"
  tut_wcache+=("$WALL")
done
tut_variants=$(stat_sum variants tutorial-cold-1)
tut_unique=$(stat_sum uniqueStagePrograms tutorial-cold-1)
tut_cs=$(stat_sum compileSeconds tutorial-cold-1 | awk '{ printf "%.3f", $1 }')

# The floor of any prism measurement here: starting the process, through the same harness.
floor_walls=()
for r in $(seq 1 "$repeats"); do
  t0=${EPOCHREALTIME/./}
  /usr/bin/time -v -o "$raw/floor.time" "$PRISM" --help >/dev/null
  t1=${EPOCHREALTIME/./}
  floor_walls+=("$(seconds "$t0" "$t1")")
done
floor=$(median "${floor_walls[@]}")

# ---------------------------------------------------------------------------
cold=$(median "${cold_walls[@]}")
warm=$(median "${warm_walls[@]}")
cs=$(median "${cold_cs[@]}" | awk '{ printf "%.2f", $1 }')
wcache=$(median "${wcache_walls[@]}")
nocord=$(median "${nocord_walls[@]}")
ideal=$(awk -v c="$cs" -v j="$jobs" 'BEGIN { printf "%.2f", c / j }')
rss=$(median "${cold_rss[@]}")
wrss=$(median "${warm_rss[@]}")
tcold=$(median "${tut_cold[@]}")
twarm=$(median "${tut_warm[@]}")
twcache=$(median "${tut_wcache[@]}")
target_cold=$(awk -v b="$base_seq" -v c="$cold" 'BEGIN { print (b / c >= 20) ? "met" : "MISSED" }')
target_warm=$(awk -v w="$warm" -v c="$cold" 'BEGIN { print (w / c < 0.05) ? "met" : "MISSED" }')
target_wcache=$(awk -v w="$wcache" -v c="$cold" 'BEGIN { print (w / c <= 0.05) ? "met" : "MISSED" }')
load_end=$(cut -d' ' -f1-3 /proc/loadavg)
load_max=$(awk 'BEGIN { m = 0 } $2 > m { m = $2 } END { print m }' "$raw/load.log")
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')

{
  echo "## Compile benchmark"
  echo
  echo "Reproduce: \`$command_line\` (from the repository root; prism = \`${prism_source#"$repo/"}\`, sha256 $prism_sha…)."
  echo
  echo "Machine: $(nproc) cores ($cpu), $(date -u +%Y-%m-%d). Load average $load_start before the run, $load_end after,"
  echo "at most $load_max during it (the benchmark itself accounts for about $jobs); prism's CPU use in the cold runs: ${cold_cpu[*]}."
  echo "Prism runs with \`-j $jobs\`; times are wall-clock seconds,"
  echo "prism numbers the median of $repeats runs (all runs: cold ${cold_walls[*]}; warm ${warm_walls[*]}; warm cache ${wcache_walls[*]}; without records ${nocord_walls[*]})."
  echo
  echo "Large set: $shaders shaders ($includers of them include LargeSetCommon.cginc), $variants variants, $stage_programs stage programs,"
  echo "$unique_programs unique after dedupe, $blobs distinct SPIR-V blobs. The baseline compiles the same $variants variants"
  echo "($base_stages stage compiles; checked against Prism's manifests)."
  echo
  echo "| measurement | wall | CPU (user+sys) | other processes' CPU meanwhile | wall vs. cold prism |"
  echo "|---|---:|---:|---:|---:|"
  echo "| (a) baseline, sequential shell loop (4 processes per stage) | $base_seq s | $base_seq_cpu s | $base_seq_other s | $(ratio "$base_seq" "$cold")x slower |"
  [[ -n "$base_par" ]] && echo "| (a) baseline, \`xargs -P $jobs\` | $base_par s | $base_par_cpu s | $base_par_other s | $(ratio "$base_par" "$cold")x slower |"
  echo "| (b) \`prism compile\` cold (empty cache, -j $jobs) | $cold s | $(median "${cold_cpus[@]}") s | $(median "${cold_other[@]}") s | 1x |"
  echo "| (c) \`prism compile\` warm no-op (same cache, same output) | $warm s | $(median "${warm_cpus[@]}") s | $(median "${warm_other[@]}") s | $(pct "$warm" "$cold") of cold |"
  echo "| (c2) \`prism compile\` warm cache, new output folder (no stamp: from the build record, nothing preprocessed) | $wcache s | $(median "${wcache_cpus[@]}") s | $(median "${wcache_other[@]}") s | $(pct "$wcache" "$cold") of cold |"
  echo "| (c3) the same with the build records removed (every program a cache hit) | $nocord s | $(median "${nocord_cpus[@]}") s | $(median "${nocord_other[@]}") s | $(pct "$nocord" "$cold") of cold |"
  echo "| (e) ideal: compileSeconds $cs s / $jobs cores | $ideal s | | | cold is $(ratio "$cold" "$ideal")x the ideal |"
  echo "| floor: \`prism --help\` (process start, same timing harness) | $floor s | | | $(pct "$floor" "$cold") of cold |"
  echo "| (f) peak RSS, cold run | $((rss / 1024)) MiB | | | (warm no-op: $((wrss / 1024)) MiB) |"
  echo
  echo "compileSeconds sums each program's wall time on its thread, so time lost to other processes inflates it."
  echo "Other processes' CPU: the machine's busy CPU seconds (/proc/stat) during the command minus its own."
  echo
  echo "Targets: cold >= 20x faster than the sequential baseline: **$target_cold** ($(ratio "$base_seq" "$cold")x);"
  echo "warm no-op < 5% of cold: **$target_warm** ($(pct "$warm" "$cold"));"
  echo "warm cache, new output folder <= 5% of cold: **$target_wcache** ($(pct "$wcache" "$cold"))."
  echo
  echo "(d) Rebuilds after editing LargeSetCommon.cginc (warm cache and output; $includers shaders include it, $((shaders - includers)) do not):"
  echo
  echo "| edit | rebuild | shaders up to date | compiled | cacheHits | compiled in includers | compiled in the others |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  printf '%s\n' "${edit_rows[@]}"
  echo
  if [[ -n $remote_first ]]; then
    echo "(h) The remote cache (nginx with WebDAV on loopback; the large set, -j $jobs):"
    echo
    echo "| build | wall | vs. cold prism |"
    echo "|---|---:|---:|"
    echo "| first machine: cold build that uploads ($uploads programs) | $remote_first s | $(pct "$remote_first" "$cold") of cold |"
    echo "| second machine: fresh local cache, $hits remote hits, 0 compiled, byte-identical output | $remote_second s | $(pct "$remote_second" "$cold") of cold |"
    echo
  fi
  echo "(g) Tutorial shader (\`examples/tutorial/My First Lighting Shader.shader\`: $tut_variants variants, $tut_unique unique stage programs):"
  echo
  echo "| measurement | time |"
  echo "|---|---:|"
  echo "| baseline, sequential | $tut_base s |"
  echo "| \`prism compile\` cold | $tcold s ($(ratio "$tut_base" "$tcold")x faster than the baseline) |"
  echo "| \`prism compile\` warm no-op | $twarm s ($(pct "$twarm" "$tcold") of cold) |"
  echo "| \`prism compile\` warm cache, new output folder | $twcache s ($(pct "$twcache" "$tcold") of cold) |"
  echo "| floor: \`prism --help\` | $floor s |"
  echo "| ideal: compileSeconds $tut_cs s / $jobs | $(awk -v c="$tut_cs" -v j="$jobs" 'BEGIN { printf "%.3f", c / j }') s |"
  echo "| peak RSS, cold | $(( $(median "${tut_rss[@]}") / 1024 )) MiB |"
} | tee "$work/results.md"
log "per-shader edit details: $raw/edits.txt; raw data: $raw"
