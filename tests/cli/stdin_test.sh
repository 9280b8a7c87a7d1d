#!/usr/bin/env bash
# `-` as the input is standard input, and `-o -` standard output:
#   stdin_test.sh PRISM SOURCE_DIR
# The report of a shader read from standard input is the report of the file,
# with <stdin> as its name; #includes are found from the current folder.
# reflect - reads a manifest or a SPIR-V module; generate - a shader; render -
# and collect - a scene, whose paths are then relative to the current folder;
# embed --header - prints the header.
set -euo pipefail
prism=$1
cd "$2/examples/tutorial"
shader="My First Lighting Shader.shader"
fail() { echo "stdin_test: $*" >&2; exit 1; }

from_file=$("$prism" variants "$shader")
from_stdin=$("$prism" variants - <"$shader")
[[ $from_stdin == "$from_file" ]] || fail "variants - differs from variants FILE:"$'\n'"$from_stdin"
json=$("$prism" variants --json - <"$shader")
grep -qF '"file": "<stdin>"' <<<"$json" || fail "variants --json - does not name <stdin>"
grep -qF '"variantCount": 5' <<<"$json" || fail "variants --json - lost the variants"
if "$prism" variants - - <"$shader" 2>"${TMPDIR:-/tmp}/stdin_test.$$"; then fail "two - were accepted"; fi
grep -qF "prism variants: standard input (-) can be read once" "${TMPDIR:-/tmp}/stdin_test.$$" || fail "no usage error for - -"
rm -f "${TMPDIR:-/tmp}/stdin_test.$$"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$prism" compile --no-cache -q "$shader" -o "$work/out"
manifest="$work/out/My First Lighting Shader.manifest.json"
# A manifest from standard input finds its blobs in the current folder.
manifest_dir=$(dirname "$manifest")
[[ $(cd "$manifest_dir" && "$prism" reflect - <"$manifest") == "$("$prism" reflect "$manifest")" ]] || fail "reflect - of a manifest differs"
reflected=$(cd "$manifest_dir" && "$prism" reflect --json - <"$manifest")
grep -qF '"file": "<stdin>"' <<<"$reflected" || fail "reflect --json - does not name <stdin>"
blob=$(ls "$work/out/blobs/"*.spv | head -n 1)
reflected=$("$prism" reflect - <"$blob")
grep -qF '<stdin> (' <<<"$reflected" || fail "reflect - of a .spv is not read as SPIR-V"

# embed --header - prints the header it would write.
"$prism" embed "$manifest" --header "$work/s.h" --function f
[[ $("$prism" embed "$manifest" --header - --function f) == "$(cat "$work/s.h")" ]] || fail "embed --header - differs from the header file"

# generate - prints what generate FILE prints (no file name is in the output).
surface=$(ls "$2"/tests/golden/surface/*.shader | head -n 1)
[[ $("$prism" generate - <"$surface") == "$("$prism" generate "$surface")" ]] || fail "generate - differs from generate FILE"

cd "$2/examples/scenes"
scene=batching-two-lights.scene.json
# collect - finds what collect FILE finds; the collection names the scene <stdin>.
"$prism" collect "$scene" -o "$work/from-file.collection.json" >/dev/null
"$prism" collect - -o - <"$scene" >"$work/from-stdin.collection.json"
[[ $(sed 's/"<stdin>"/"'"$scene"'"/' "$work/from-stdin.collection.json") == "$(cat "$work/from-file.collection.json")" ]] ||
  fail "collect - differs from collect FILE"
"$prism" render "$scene" -o "$work/from-file.png"
"$prism" render - -o - <"$scene" >"$work/from-stdin.png"
cmp -s "$work/from-file.png" "$work/from-stdin.png" || fail "render - -o - differs from render FILE -o FILE"
if "$prism" render "$scene" -o - --json >/dev/null 2>"$work/err"; then fail "-o - with --json was accepted"; fi
grep -qF "prism render: -o - writes the PNG to standard output" "$work/err" || fail "no usage error for -o - --json"
echo "stdin_test: passed"
