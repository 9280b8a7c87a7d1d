#!/usr/bin/env bash
# The module graph of docs/ARCHITECTURE.md, enforced on the sources: a module
# includes headers only of itself and of the modules it depends on, so none
# reaches around another (the runtime never sees the compiler, the reference
# never sees GPU code). Usage: module_graph_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"

# module: the modules it may include (besides itself)
declare -A allowed=(
  [diagnostics]=""
  [io]="diagnostics"
  [variants]="diagnostics"
  [manifest]="scene variants io diagnostics"
  [compiler]="manifest scene variants io diagnostics"
  [scene]="io diagnostics"
  [runtime]="manifest variants scene io diagnostics"
  [reference]="scene io diagnostics"
  [tools]="compiler runtime manifest variants scene io diagnostics"
  [validation]="tools reference compiler runtime manifest variants scene io diagnostics"
)

failures=0
for module in "${!allowed[@]}"; do
  [[ -d $module ]] || continue
  while IFS= read -r hit; do
    file=${hit%%:*}
    included=$(sed -E 's/.*#include "prism\/([a-z_]+)\/.*/\1/' <<<"$hit")
    [[ $included == "$module" ]] && continue
    if [[ " ${allowed[$module]} " != *" $included "* ]]; then
      echo "$file: error: module '$module' includes prism/$included/ (allowed: ${allowed[$module]:-nothing})"
      failures=$((failures + 1))
    fi
  done < <(grep -rn --include='*.h' --include='*.cpp' --include='*.in' '#include "prism/' "$module" || true)
done
# Every folder with public headers is in the table.
for dir in */include/prism/*/; do
  module=${dir%%/*}
  if [[ -z ${allowed[$module]+set} && $module != cli ]]; then
    echo "$dir: error: module '$module' is not in the module graph"
    failures=$((failures + 1))
  fi
done
if [[ $failures -ne 0 ]]; then
  echo "$failures include(s) outside the module graph"
  exit 1
fi
echo "module graph: every include follows it"
