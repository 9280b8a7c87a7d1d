#!/usr/bin/env bash
# `-` as the input of prism variants is standard input:
#   stdin_test.sh PRISM SOURCE_DIR
# The report of a shader read from standard input is the report of the file,
# with <stdin> as its name; #includes are found from the current folder.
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
echo "stdin_test: passed"
