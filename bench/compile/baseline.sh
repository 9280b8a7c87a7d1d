#!/usr/bin/env bash
# The "by hand" baseline for the compile benchmark: every variant of every
# pass of every .shader in SHADER_DIR, one stage at a time, each step its own
# process, the way a shell loop over the variant list does it:
#
#   glslangValidator (HLSL -> SPIR-V)  ->  spirv-opt -O  ->  spirv-val  ->  spirv-cross --reflect
#
# The variant list comes from `prism variants --json` (passes[].variants and
# the keywords' stages), so the baseline compiles exactly the variants Prism
# compiles, with the defines Prism puts in front of each stage: the stage's
# keywords (a `_fragment` keyword is not defined for the vertex stage),
# SHADER_API_VULKAN, SHADER_TARGET, UNITY_VERSION, UNITY_COLORSPACE_GAMMA,
# SHADER_STAGE_*, UNITY_PASS_<LIGHTMODE>. No dedupe, no cache.
#
# usage: baseline.sh [-P N] SHADER_DIR OUTDIR
#   -P N   run N jobs at once with xargs -P (default 1: a plain sequential loop)
#
# Writes OUTDIR/jobs.tsv (one line per variant and stage), OUTDIR/variants.tsv
# (file, pass index, keywords: for comparing with Prism's manifests),
# OUTDIR/spv/*.spv + *.json, OUTDIR/failures.log. Exits 1 if any step failed.
#
# Environment: PRISM (default: the repository's build/bin/prism),
#              SHADERLIB (default: the repository's shaderlib).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PRISM="${PRISM:-$repo/build/bin/prism}"
SHADERLIB="${SHADERLIB:-$repo/shaderlib}"

# One stage of one variant. Fields (tab-separated): stage entry source incdir out defines...
run_job() {
  local IFS=$'\t'
  # shellcheck disable=SC2206
  local f=($1)
  local stage="${f[0]}" entry="${f[1]}" src="${f[2]}" incdir="${f[3]}" out="${f[4]}"
  local defines=("${f[@]:5}")
  if ! glslangValidator -V -D --hlsl-dx9-compatible --auto-map-bindings --auto-map-locations \
      "-I$incdir" "-I$SHADERLIB" -S "$stage" -e "$entry" "${defines[@]}" -o "$out.spv" "$src" >"$out.log" 2>&1 ||
     ! spirv-opt -O "$out.spv" -o "$out.opt.spv" >>"$out.log" 2>&1 ||
     ! spirv-val --target-env vulkan1.0 "$out.opt.spv" >>"$out.log" 2>&1 ||
     ! spirv-cross "$out.opt.spv" --reflect --output "$out.json" >>"$out.log" 2>&1; then
    echo "FAILED: $out ($(tail -n 3 "$out.log" | tr '\n' ' '))" >>"$FAILURES"
    return 1
  fi
  rm -f "$out.log"
}

if [[ "${1:-}" == "--job" ]]; then  # xargs worker
  run_job "$2" || exit 0            # failures are counted from $FAILURES
  exit 0
fi

jobs=1
if [[ "${1:-}" == "-P" ]]; then
  jobs="$2"
  shift 2
fi
if [[ $# -ne 2 ]]; then
  echo "usage: baseline.sh [-P N] SHADER_DIR OUTDIR" >&2
  exit 2
fi
shader_dir="$(cd "$1" && pwd)"
outdir="$2"
rm -rf "$outdir"
mkdir -p "$outdir/src" "$outdir/spv"
outdir="$(cd "$outdir" && pwd)"
export FAILURES="$outdir/failures.log" SHADERLIB
: >"$FAILURES"
: >"$outdir/jobs.tsv"
: >"$outdir/variants.tsv"

# 1. The job list: variants from prism, program text from CGPROGRAM..ENDCG.
shopt -s nullglob
shaders=("$shader_dir"/*.shader)
[[ ${#shaders[@]} -gt 0 ]] || { echo "baseline.sh: no .shader files in $shader_dir" >&2; exit 2; }
n=0
for shader in "${shaders[@]}"; do
  n=$((n + 1))
  json="$outdir/src/$n.variants.json"
  "$PRISM" variants --json "$shader" >"$json"
  # Snippet k of the shader = the k-th CGPROGRAM..ENDCG block (no CGINCLUDE in the sets this is for).
  awk -v dir="$outdir/src" -v n="$n" '
    /^[ \t]*ENDCG/ { if (inblock) close(file); inblock = 0; next }
    inblock { print > file; next }
    /^[ \t]*CGPROGRAM/ { file = dir "/" n ".snippet" (k++) ".cg"; inblock = 1; printf "" > file }
  ' "$shader"
  jq -r --arg shader "$shader" '.shaders[0].passes[] | select(.hasProgram) |
      [.index, .snippet, (.lightMode // ""), (.variants | length)] | map(tostring) | join("\u001f")' "$json" |
  while IFS=$'\x1f' read -r pass snippet lightmode count; do
    src="$outdir/src/$n.snippet$snippet.cg"
    vertex="$(sed -n 's/^[ \t]*#pragma[ \t]\+vertex[ \t]\+\([A-Za-z0-9_]*\).*/\1/p' "$src" | head -n 1)"
    fragment="$(sed -n 's/^[ \t]*#pragma[ \t]\+fragment[ \t]\+\([A-Za-z0-9_]*\).*/\1/p' "$src" | head -n 1)"
    target="$(sed -n 's/^[ \t]*#pragma[ \t]\+target[ \t]\+\([0-9.]*\).*/\1/p' "$src" | head -n 1)"
    target="$(echo "${target:-2.5}" | tr -d . | cut -c1-2)"
    [[ ${#target} -eq 1 ]] && target="${target}0"
    common=("-DSHADER_API_VULKAN=1" "-DSHADER_TARGET=$target" "-DUNITY_VERSION=540" "-DUNITY_COLORSPACE_GAMMA=1")
    [[ -n "$lightmode" ]] && common+=("-DUNITY_PASS_${lightmode^^}=1")
    # One line per variant: vertex keywords, fragment keywords, all keywords; separated by
    # \x1f, not tabs: `read` would merge runs of tabs and lose empty fields.
    jq -r --argjson pass "$pass" '.shaders[0].passes[] | select(.index == $pass) |
        (.keywords | map({(.name): .stages}) | add // {}) as $stages |
        .variants[] |
        [ (map(select($stages[.] != "fragment")) | join(" ")),
          (map(select($stages[.] != "vertex")) | join(" ")),
          join(" ") ] | join("\u001f")' "$json" |
    {
      v=0
      while IFS=$'\x1f' read -r vkeys fkeys allkeys; do
        printf '%s\t%s\t%s\n' "$shader" "$pass" "$allkeys" >>"$outdir/variants.tsv"
        for stage in vert frag; do
          if [[ $stage == vert ]]; then entry="$vertex" keys="$vkeys" stagedef="-DSHADER_STAGE_VERTEX=1"
          else entry="$fragment" keys="$fkeys" stagedef="-DSHADER_STAGE_FRAGMENT=1"; fi
          line="$stage"$'\t'"$entry"$'\t'"$src"$'\t'"$shader_dir"$'\t'"$outdir/spv/$n.p$pass.v$v.$stage"
          for d in "${common[@]}" "$stagedef"; do line+=$'\t'"$d"; done
          for k in $keys; do line+=$'\t'"-D$k=1"; done
          printf '%s\n' "$line" >>"$outdir/jobs.tsv"
        done
        v=$((v + 1))
      done
    }
  done
done

# 2. Compile: a sequential loop, or xargs -P N.
if [[ "$jobs" -le 1 ]]; then
  while IFS= read -r line; do
    run_job "$line" || true
  done <"$outdir/jobs.tsv"
else
  xargs -P "$jobs" -d '\n' -n 1 "$here/baseline.sh" --job <"$outdir/jobs.tsv"
fi

stages=$(wc -l <"$outdir/jobs.tsv")
variants=$(wc -l <"$outdir/variants.tsv")
failures=$(wc -l <"$FAILURES")
echo "baseline: ${#shaders[@]} shaders, $variants variants, $stages stage compiles, $failures failed (-P $jobs)" >&2
[[ "$failures" -eq 0 ]] || { head -n 5 "$FAILURES" >&2; exit 1; }
